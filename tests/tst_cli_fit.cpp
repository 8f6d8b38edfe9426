// accelcal simulate / fit / apply / plan driven through the command line, as a user would,
// including every kind of bad input with its message and exit code.
#include "core/formats/coefficients_json.h"
#include "support/cli_runner.h"
#include "support/coefficients_files.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

using namespace accelcal::test;

namespace {

std::string simulate(const std::string &plan = "recommended", const std::string &seed = "3",
                     const std::string &name = "")
{
    const std::string dir = scratchDir() + "/sim-" + (name.empty() ? plan : name);
    const CliResult r = runCli({"simulate", "--out", dir, "--plan", plan, "--seed", seed});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return dir;
}

QJsonObject readJson(const std::string &path)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(readText(path))).object();
}

void writeJson(const std::string &path, const QJsonObject &o)
{
    writeText(path, QJsonDocument(o).toJson().toStdString());
}

/// Rewrites the session manifest with `edit` and runs fit on it.
template <typename Edit> CliResult fitEdited(const std::string &dir, Edit edit)
{
    QJsonObject o = readJson(dir + "/session.json");
    edit(o);
    writeJson(dir + "/edited.json", o);
    return runCli({"fit", dir + "/edited.json"});
}

QJsonObject setTrialKey(QJsonObject o, int index, const char *key, const QJsonValue &v)
{
    QJsonArray trials = o["trials"].toArray();
    QJsonObject t = trials[index].toObject();
    t[QLatin1String(key)] = v;
    trials[index] = t;
    o["trials"] = trials;
    return o;
}

} // namespace

TEST(CliFit, SimulateFitApplyRoundTrip)
{
    const std::string dir = simulate();
    const CliResult fit = runCli({"fit", dir + "/session.json", "-o", dir + "/c.json"});
    ASSERT_EQ(fit.exitCode, 0) << fit.err;
    EXPECT_NE(fit.out.find("model: quadratic (1 g sphere pinned), 60 trials used"),
              std::string::npos)
        << fit.out;
    EXPECT_NE(fit.out.find("undetermined: S·E2 + b: the '1 g sphere'"), std::string::npos);
    const QJsonObject c = readJson(dir + "/c.json");
    EXPECT_EQ(c["format"].toString(), "accelcal-coefficients");
    EXPECT_EQ(c["model"].toString(), "quadratic");
    EXPECT_EQ(c["fit"].toObject()["trials"].toInt(), 60);
    // apply, checked against the model evaluated independently here.
    const CliResult ap =
        runCli({"apply", dir + "/c.json", dir + "/samples.csv", "-o", dir + "/f.csv"});
    ASSERT_EQ(ap.exitCode, 0) << ap.err;
    std::ifstream raw(dir + "/samples.csv"), cal(dir + "/f.csv");
    std::string lr, lc;
    while (std::getline(raw, lr) && lr[0] == '#') {
    }
    std::getline(cal, lc);
    EXPECT_EQ(lc, "t,fx,fy,fz");
    auto row = [](const std::string &line) {
        std::vector<double> v;
        std::stringstream ss(line);
        std::string f;
        while (std::getline(ss, f, ','))
            v.push_back(std::stod(f));
        return v;
    };
    auto mat = [&](const char *k, int r, int col) {
        return c[k].toArray()[r].toArray()[col].toDouble();
    };
    for (int n = 0; n < 500 && std::getline(raw, lr) && std::getline(cal, lc); ++n) {
        const auto e = row(lr), f = row(lc);
        ASSERT_EQ(e[0], f[0]);
        const double E[3] = {e[1], e[2], e[3]};
        const double E12[3] = {E[0] * E[1], E[1] * E[2], E[2] * E[0]};
        for (int k = 0; k < 3; ++k) {
            double v = c["b"].toArray()[k].toDouble();
            for (int j = 0; j < 3; ++j)
                v += mat("T", k, j) * E[j] + mat("A", k, j) * E12[j] + mat("S", k, j) * E[j] * E[j];
            EXPECT_NEAR(f[1 + k], v, 1e-9 * (1 + std::abs(v)));
        }
    }
}

TEST(CliFit, JsonOutputAndExitCodesForUndeterminedModels)
{
    const std::string faces = simulate("faces");
    CliResult r = runCli({"fit", faces + "/session.json", "--model", "quadratic"});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.out.find("NOT DETERMINED"), std::string::npos);
    EXPECT_NE(r.out.find("A (cross-product terms)"), std::string::npos);
    // Six faces at MPU-6050 noise and 0.3° placement error: the linear model is determined, but
    // its own uncertainty is above what the method promises, so it is refused and nothing is
    // written; --force writes it, marked on the file's first line. (Readings ×10 are refused
    // already by the manifest reader: over 2000 mm is no slide.)
    r = runCli({"fit", faces + "/session.json", "--json", "-o", faces + "/c.json"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("refused: not a valid calibration"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(nothing was written)"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(faces + "/c.json"));
    r = runCli({"fit", faces + "/session.json", "--json", "--force", "-o", faces + "/c.json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning: NOT A VALID CALIBRATION"), std::string::npos) << r.err;
    const std::string file = readText(faces + "/c.json");
    EXPECT_EQ(file.substr(0, file.find('\n')).find("{ \"forced\": \"NOT A VALID CALIBRATION"), 0u)
        << file.substr(0, 200);
    EXPECT_FALSE(
        accelcal::readCoefficientsFile(QString::fromStdString(faces + "/c.json")).forced.isEmpty());
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    EXPECT_TRUE(o["determined"].toBool());
    EXPECT_FALSE(o["exportable"].toBool());
    EXPECT_EQ(o["coefficients"].toObject()["model"].toString(), "linear");
    EXPECT_FALSE(o["undetermined"].toArray().isEmpty());
    const std::string one = simulate("one-rail");
    r = runCli({"fit", one + "/session.json", "-o", one + "/c.json"});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.out.find("T and b (scale, misalignment and bias)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("next best placements:"), std::string::npos);
    EXPECT_FALSE(std::ifstream(one + "/c.json").good())
        << "an undetermined fit must not be exported";
}

TEST(CliFit, BadManifestsAreRefusedWithPathAndReason)
{
    const std::string dir = simulate();
    struct Case
    {
        std::function<void(QJsonObject &)> edit;
        std::string message;
    };
    const std::vector<Case> cases = {
        {[](QJsonObject &o) { o["format"] = "other"; }, "format: unknown format 'other'"},
        {[](QJsonObject &o) { o["version"] = 2; },
         "version: version 2 is newer than this AccelCal understands"},
        {[](QJsonObject &o) { o.remove("samples"); }, "samples: required key is missing"},
        {[](QJsonObject &o) { o = setTrialKey(o, 2, "distance_mm", 0.5); },
         "trials[2].distance_mm: caliper reading 0.500000 mm is impossible: slides are between 1 "
         "and 2000 mm"},
        {[](QJsonObject &o) { o = setTrialKey(o, 2, "distance_mm", -150.0); },
         "trials[2].distance_mm: caliper reading -150"},
        {[](QJsonObject &o) { o = setTrialKey(o, 2, "distance_mm", 5000.0); },
         "trials[2].distance_mm: caliper reading 5000"},
        {[](QJsonObject &o) { o = setTrialKey(o, 2, "distance_mm", "150"); },
         "trials[2].distance_mm: expected a number, found a string"},
        {[](QJsonObject &o) { o = setTrialKey(o, 1, "t_end", 1e6); },
         "trials[1]: trial 's02' window"},
        {[](QJsonObject &o) { o = setTrialKey(o, 1, "t_end", 0.5); },
         "trials[1].t_end: must be after t_begin"},
        {[](QJsonObject &o) { o = setTrialKey(o, 0, "kind", "wiggle"); },
         "trials[0].kind: unknown kind 'wiggle'"},
        {[](QJsonObject &o) { o = setTrialKey(o, 0, "id", "s02"); },
         "trials[1].id: duplicate trial id 's02'"},
        {[](QJsonObject &o) {
             o = setTrialKey(o, 0, "placement", QJsonObject{{"up", "+z"}, {"along", "+z"}});
         },
         "trials[0].placement: up '+z' and along '+z' must be perpendicular fixture axes"},
        {[](QJsonObject &o) {
             o = setTrialKey(o, 0, "placement",
                             QJsonObject{{"R_fixture_to_rail",
                                          QJsonArray{QJsonArray{1, 0, 0}, QJsonArray{0, 1, 0},
                                                     QJsonArray{0, 0, 2}}}});
         },
         "trials[0].placement.R_fixture_to_rail: not a rotation matrix"},
        {[](QJsonObject &o) {
             QJsonObject env = o["environment"].toObject();
             env["gravity_mps2"] = 98.0665;
             o["environment"] = env;
         },
         "environment.gravity_mps2: local gravity 98.066500 m/s² is impossible"},
    };
    for (const Case &c : cases) {
        const CliResult r = fitEdited(dir, c.edit);
        EXPECT_EQ(r.exitCode, 2) << c.message << "\n" << r.err;
        EXPECT_NE(r.err.find("edited.json"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos)
            << "expected: " << c.message << "\ngot: " << r.err;
    }
}

TEST(CliFit, BadSampleFilesAndJsonAreRefusedWithFileAndLine)
{
    const std::string dir = simulate();
    const std::string samples = readText(dir + "/samples.csv");
    auto withSamples = [&](const std::string &text) {
        writeText(dir + "/bad.csv", text);
        QJsonObject o = readJson(dir + "/session.json");
        o["samples"] = "bad.csv";
        writeJson(dir + "/bad.json", o);
        return runCli({"fit", dir + "/bad.json"});
    };
    std::string nan = samples;
    nan.replace(nan.find("\n", nan.find("t,ex,ey,ez") + 200) + 1, 0, "5.0001,1,nan,3\n");
    CliResult r = withSamples(nan);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bad.csv:"), std::string::npos);
    EXPECT_NE(r.err.find("value is NaN"), std::string::npos) << r.err;
    r = withSamples("t,ex,ey,ez\n0,1,2,3\n0,1,2,3\n");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bad.csv:3: t = 0 repeats"), std::string::npos) << r.err;
    r = withSamples("t,ex,ey\n0,1,2\n");
    EXPECT_NE(r.err.find("bad.csv:1: expected the header 't,ex,ey,ez'"), std::string::npos)
        << r.err;
    std::string garbage = "t,ex,ey,ez\n0,1,2,3\n";
    for (int i = 0; i < 64; ++i)
        garbage += static_cast<char>((i * 37) & 0xff);
    garbage += "\n";
    r = withSamples(garbage);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bad.csv:3: "), std::string::npos) << r.err;
    writeText(dir + "/broken.json",
              "{\"format\": \"accelcal-session\", \"version\": 1,\n  \"trials\": [}\n");
    r = runCli({"fit", dir + "/broken.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("broken.json:2:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("malformed JSON"), std::string::npos);
    r = runCli({"fit", dir + "/missing.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("missing.json: cannot open for reading"), std::string::npos) << r.err;
}

TEST(CliFit, TrialsThatBreakTheProtocolAreRejectedWithTheReason)
{
    const std::string dir = simulate();
    QJsonObject o = readJson(dir + "/session.json");
    QJsonArray trials = o["trials"].toArray();
    const double b0 = trials[0].toObject()["t_begin"].toDouble();
    o = setTrialKey(o, 0, "t_end", b0 + 1.5); // rest only
    o = setTrialKey(o, 1, "t_begin",
                    trials[1].toObject()["t_begin"].toDouble() + 2.4); // starts mid-slide
    writeJson(dir + "/p.json", o);
    const CliResult r = runCli({"fit", dir + "/p.json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("rejected trial s01: no motion found"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rejected trial s02: the motion touches the start of the window"),
              std::string::npos);
    EXPECT_NE(r.out.find("58 trials used (2 rejected)"), std::string::npos);
}

TEST(CliFit, HelpVersionAndUsageErrors)
{
    CliResult r = runCli({"--help"});
    EXPECT_EQ(r.exitCode, 0);
    for (const char *verb : {"fit", "apply", "simulate", "plan"})
        EXPECT_NE(r.out.find(std::string("  ") + verb), std::string::npos) << verb;
    r = runCli({"--version"});
    EXPECT_EQ(r.out, "accelcal " ACCELCAL_VERSION "\n");
    for (const char *verb : {"fit", "apply", "simulate", "plan"}) {
        r = runCli({verb, "--help"});
        EXPECT_EQ(r.exitCode, 0) << verb;
        EXPECT_NE(r.out.find("Usage: accelcal"), std::string::npos) << verb;
    }
    r = runCli({"fit"});
    EXPECT_EQ(r.exitCode, 2);
    r = runCli({"fit", "x.json", "--model", "cubic"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("unknown --model 'cubic'"), std::string::npos);
    // Numeric options: the value, its range and whether an end is included, named.
    const std::string out = scratchDir() + "/never";
    for (const auto &[args, message] :
         std::vector<std::pair<std::vector<std::string>, std::string>>{
             {{"--seed", "1.5"}, "--seed '1.5' must be a whole number from 0 to 4294967295"},
             {{"--noise", "nan"}, "--noise 'nan' must be a number from 0 to 10000"},
             {{"--rate", "5"}, "--rate '5' must be a number from 10 to 10000"},
             {{"--wobble", "ten"}, "--wobble 'ten' must be a number from 0 to 10"}}) {
        std::vector<std::string> full{"simulate", "--out", out};
        full.insert(full.end(), args.begin(), args.end());
        r = runCli(full);
        EXPECT_EQ(r.exitCode, 2) << message;
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(out));
    }
    r = runCli({"frobnicate"});
    EXPECT_EQ(r.exitCode, 2);
    r = runCli({"plan"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("60 trials"), std::string::npos);
}

namespace {

/// Rewrites the session manifest at `path` with `change` applied to its trials array.
void editTrials(const std::string &path, const std::function<void(QJsonArray &)> &change)
{
    QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(readText(path))).object();
    QJsonArray trials = o["trials"].toArray();
    change(trials);
    o["trials"] = trials;
    writeText(path, QJsonDocument(o).toJson().toStdString());
}

} // namespace

TEST(CliFit, GarbageSessionsAreRefusedAndNothingIsWritten)
{
    // A realistic session (the default MPU-6050 and gentle operator) fits and exports...
    const std::string dir = simulate("recommended", "3", "garbage");
    CliResult r = runCli({"fit", dir + "/session.json", "-o", dir + "/good.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    // ...but placements shuffled between trials, caliper readings ×10, or a different
    // session's windows on these samples are refused with a diagnosis, and no file is written.
    const std::vector<std::pair<std::string, std::function<void(QJsonArray &)>>> cases = {
        {"shuffled placements",
         [](QJsonArray &t) {
             for (qsizetype i = 0; i + 7 < t.size(); i += 2) {
                 QJsonObject a = t[i].toObject(), b = t[i + 7].toObject();
                 const QJsonValue pa = a["placement"];
                 a["placement"] = b["placement"];
                 b["placement"] = pa;
                 t[i] = a;
                 t[i + 7] = b;
             }
         }},
        {"caliper x3",
         [](QJsonArray &t) {
             for (qsizetype i = 0; i < t.size(); ++i) {
                 QJsonObject a = t[i].toObject();
                 if (a.contains("distance_mm"))
                     a["distance_mm"] = a["distance_mm"].toDouble() * 3.0;
                 t[i] = a;
             }
         }},
        {"windows shifted by half a trial",
         [](QJsonArray &t) {
             for (qsizetype i = 0; i + 1 < t.size(); ++i) { // the last would leave the recording
                 QJsonObject a = t[i].toObject();
                 a["t_begin"] = a["t_begin"].toDouble() + 3.0;
                 a["t_end"] = a["t_end"].toDouble() + 3.0;
                 t[i] = a;
             }
         }},
    };
    for (const auto &[name, change] : cases) {
        const std::string d =
            simulate("recommended", "3", "garbage-" + std::to_string(&name - &cases[0].first));
        editTrials(d + "/session.json", change);
        r = runCli({"fit", d + "/session.json", "-o", d + "/c.json"});
        EXPECT_EQ(r.exitCode, 3) << name << "\n" << r.err << r.out;
        EXPECT_FALSE(std::filesystem::exists(d + "/c.json")) << name;
        EXPECT_TRUE(r.err.find("refused") != std::string::npos ||
                    r.out.find("NOT DETERMINED") != std::string::npos)
            << name << "\n"
            << r.err;
    }
}

TEST(CliFit, ASessionWithoutTrialsSaysSoOnStderrAndNothingOnStdout)
{
    const std::string dir = simulate("recommended", "3", "no-trials");
    for (const char *flag : {"", "--json"}) {
        QJsonObject o = readJson(dir + "/session.json");
        o["trials"] = QJsonArray();
        writeJson(dir + "/edited.json", o);
        std::vector<std::string> args = {"fit", dir + "/edited.json", "-o", dir + "/c.json"};
        if (*flag)
            args.push_back(flag);
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << flag;
        EXPECT_EQ(r.out, "") << flag;
        EXPECT_NE(r.err.find("accelcal fit: " + dir +
                             "/edited.json: trials: the session has no "
                             "trials"),
                  std::string::npos)
            << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir + "/c.json"));
    }
}

TEST(CliFit, ApplyNeverWritesInfOrNan)
{
    const std::string dir = scratchDir();
    const std::string coefficients = writeOverflowingCoefficients(dir + "/c.json");
    writeText(dir + "/s.csv", "t,ex,ey,ez\n0,0,0,0\n0.01,1,2,3\n0.02,40000,2,3\n");
    const CliResult r = runCli({"apply", coefficients, dir + "/s.csv", "-o", dir + "/f.csv"});
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_NE(r.err.find("accelcal apply: " + dir +
                         "/s.csv: the sample at t = 0.02 s calibrates "
                         "to a value that is not finite (" +
                         coefficients + " does not fit this sensor's output)"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/f.csv")) << "a file with inf was written";
    EXPECT_EQ(r.out, "");
}
