// accelcal simulate / fit / apply / plan driven through the command line, as a user would,
// including every kind of bad input with its message and exit code.
#include "accelcal_version.h"
#include "adapters/formats/coefficients_json.h"
#include "core/io/samples_csv.h"
#include "core/usecase/session_fit.h"
#include "core/usecase/trial_overlap.h"
#include "support/cli_runner.h"
#include "support/coefficients_files.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_cli_fit {

using namespace accelcal::test;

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

TEST(CliFit, SimulateFitApplyRoundTrip)
{
    const std::string dir = simulate();
    const CliResult fit = runCli({"fit", dir + "/session.json", "-o", dir + "/c.json"});
    ASSERT_EQ(fit.exitCode, 0) << fit.err;
    EXPECT_NE(fit.out.find("model: quadratic (1 g sphere pinned), 84 trials used"),
              std::string::npos)
        << fit.out;
    EXPECT_NE(fit.out.find("undetermined: S·E2 + b: the '1 g sphere'"), std::string::npos);
    const QJsonObject c = readJson(dir + "/c.json");
    EXPECT_EQ(c["format"].toString(), "accelcal-coefficients");
    EXPECT_EQ(c["model"].toString(), "quadratic");
    EXPECT_EQ(c["fit"].toObject()["trials"].toInt(), 84);
    // apply, checked against the model evaluated independently here.
    const CliResult ap =
        runCli({"apply", dir + "/c.json", dir + "/samples.csv", "-o", dir + "/f.csv"});
    ASSERT_EQ(ap.exitCode, 0) << ap.err;
    std::ifstream raw(dir + "/samples.csv"), cal(dir + "/f.csv");
    std::string lr, lc;
    while (std::getline(raw, lr) && lr[0] == '#') {
    }
    std::getline(cal, lc);
    EXPECT_EQ(lc, "t,fx,fy,fz,temp_c"); // the simulated MPU-6050 reports its temperature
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

TEST(CliFit, AnImpreciseFixtureIsExportedWithItsUncertaintyAndWithoutBlamingATrial)
{
    // At 0.8° placement error the calibration is less precise, not wrong: it is exported with
    // its U and a note about the fixture, and no trial is blamed.
    const std::string dir = scratchDir() + "/sim-imprecise";
    CliResult r = runCli({"simulate", "--out", dir, "--seed", "5", "--operator", "brisk",
                          "--placement-error", "0.8"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runCli({"fit", dir + "/session.json", "-o", dir + "/c.json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("note: the fixture places the sensor to 0.7"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(1σ, estimated from the rests)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("U(k=2) at 1 g = "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("redo them"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("INCONSISTENT"), std::string::npos) << r.out;
    EXPECT_TRUE(std::filesystem::exists(dir + "/c.json"));
    // A precision target it does not reach is a gate: refused, with what would reach it.
    r = runCli({"fit", dir + "/session.json", "--require-u", "1", "-o", dir + "/c1.json"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("precision target not reached: U(k=2) = "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("above the 1 mg required (--require-u)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("mounts in all (now 84)"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("IMPRECISE: "), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("redo them"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/c1.json"));
    // One it reaches is no obstacle.
    r = runCli({"fit", dir + "/session.json", "--require-u", "50", "-o", dir + "/c50.json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir + "/c50.json"));
    for (const char *bad : {"0", "-1", "abc", "nan"}) {
        r = runCli({"fit", dir + "/session.json", "--require-u", bad});
        EXPECT_EQ(r.exitCode, 2) << bad;
        EXPECT_NE(r.err.find("--require-u"), std::string::npos) << r.err;
    }
    // Told the fixture's precision, 0.8°, the gentle operator's session is exported too: the
    // linear model is determined (each combination to better than 0.1 m/s²), and its U says how
    // well.
    const std::string gentle = scratchDir() + "/sim-imprecise-gentle";
    ASSERT_EQ(
        runCli({"simulate", "--out", gentle, "--seed", "1", "--placement-error", "0.8"}).exitCode,
        0);
    r = runCli(
        {"fit", gentle + "/session.json", "--fixture-precision", "0.8", "-o", gentle + "/c.json"});
    EXPECT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("note: the fixture places the sensor to 0.80° (1σ)"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("U(k=2) at 1 g = "), std::string::npos) << r.out;
    EXPECT_TRUE(std::filesystem::exists(gentle + "/c.json"));
}

TEST(CliFit, ImucalExampleExportsWithItsUncertaintyAndMatchesImucal)
{
    // A real IMU in six static poses (tests/data/imucal): the linear calibration is exported with
    // its U and a line comparing it with the paper's Table 1; applied to the first 50 samples it
    // reproduces imucal's own calibrated output.
    const std::string dir = imucalDir();
    ASSERT_TRUE(dataFileReadable(dir + "/samples.csv"));
    const std::string out = scratchDir() + "/imucal";
    std::filesystem::create_directories(out);
    CliResult r =
        runCli({"fit", dir + "/session.json", "--model", "linear", "-o", out + "/c.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("accuracy: predicted MSE x / y / z"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the paper's Table 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("x: U(k="), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("redo them"), std::string::npos) << r.out;
    r = runCli({"apply", out + "/c.json", dir + "/samples.csv", "-o", out + "/cal.csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::array<double, 3>> calibrated;
    for (const std::vector<double> &row : numericCsvRows(readText(out + "/cal.csv"))) {
        ASSERT_GE(row.size(), 4u);
        calibrated.push_back({row[1], row[2], row[3]});
    }
    int n = 0;
    EXPECT_LT(imucalExpectedRms(calibrated, readText(dir + "/expected.csv"), n), 1e-3);
    EXPECT_EQ(n, 150);
}

TEST(CliFit, JsonOutputAndExitCodesForUndeterminedModels)
{
    const std::string faces = simulate("faces");
    CliResult r = runCli({"fit", faces + "/session.json", "--model", "quadratic"});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.out.find("NOT DETERMINED"), std::string::npos);
    EXPECT_NE(r.out.find("A (cross-product terms)"), std::string::npos);
    // Six faces at MPU-6050 noise and 0.3° placement error: the linear model is determined and
    // consistent, only less precise than the paper's Table 1: exported with its U, and the
    // comparison is a line of the output. --force marks even such a file on its first line.
    r = runCli({"fit", faces + "/session.json", "--json", "-o", faces + "/c.json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(faces + "/c.json"));
    {
        const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
        EXPECT_TRUE(o["exportable"].toBool());
        EXPECT_NE(o["table_1_comparison"].toString().indexOf("the paper's Table 1"), -1);
        EXPECT_FALSE(o["expanded_uncertainty"].toArray().isEmpty());
    }
    r = runCli(
        {"fit", faces + "/session.json", "--json", "--require-u", "0.5", "-o", faces + "/c2.json"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("refused: not a valid calibration"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(nothing was written)"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(faces + "/c2.json"));
    r = runCli({"fit", faces + "/session.json", "--json", "--require-u", "0.5", "--force", "-o",
                faces + "/c2.json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning: NOT A VALID CALIBRATION"), std::string::npos) << r.err;
    const std::string file = readText(faces + "/c2.json");
    EXPECT_EQ(file.substr(0, file.find('\n')).find("{ \"forced\": \"NOT A VALID CALIBRATION"), 0u)
        << file.substr(0, 200);
    EXPECT_FALSE(accelcal::readCoefficientsFile(QString::fromStdString(faces + "/c2.json"))
                     .forced.isEmpty());
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    EXPECT_TRUE(o["determined"].toBool());
    EXPECT_FALSE(o["exportable"].toBool());
    EXPECT_NE(o["precision_shortfall"].toString().indexOf("precision target not reached"), -1);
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
    EXPECT_NE(r.err.find("missing.json: cannot open the JSON file for reading"), std::string::npos)
        << r.err;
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
    EXPECT_NE(r.out.find("82 trials used (2 rejected)"), std::string::npos);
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
    EXPECT_NE(r.out.find("84 trials"), std::string::npos);
}

/// Rewrites the session manifest at `path` with `change` applied to its trials array.
void editTrials(const std::string &path, const std::function<void(QJsonArray &)> &change)
{
    QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(readText(path))).object();
    QJsonArray trials = o["trials"].toArray();
    change(trials);
    o["trials"] = trials;
    writeText(path, QJsonDocument(o).toJson().toStdString());
}

TEST(CliFit, ASessionThatContradictsItsDevicesOwnIdentificationIsRefused)
{
    // The recording keeps what the firmware said it is (`record` writes it); a session whose
    // sensor says otherwise has the wrong units or the wrong range: refused, naming both.
    const std::string dir = simulate("faces", "4", "device-says");
    const std::string samples = readText(dir + "/samples.csv");
    writeText(dir + "/samples.csv",
              "# device part=mpu6050 range_g=2 lsb_per_g=16384 odr_hz=100\n" + samples);
    CliResult ok = runCli({"fit", dir + "/session.json", "--force", "-o", dir + "/c.json"});
    EXPECT_EQ(ok.err.find("identification"), std::string::npos) << ok.err;
    EXPECT_TRUE(dataFileReadable(dir + "/c.json")) << ok.err;
    writeText(dir + "/samples.csv",
              "# device part=adxl345 range_g=16 lsb_per_g=256 odr_hz=100\n" + samples);
    const CliResult r = runCli({"fit", dir + "/session.json", "-o", dir + "/wrong.json"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("sensor.nominal_scale: 16384 counts per g, but the recording "
                         "'samples.csv' holds the device's own identification: adxl345, ±16 g, "
                         "256 counts/g, 100 Hz; correct the session's sensor to match the "
                         "device"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/wrong.json"));
    // The same scale with another part.
    writeText(dir + "/samples.csv",
              "# device part=icm20602 lsb_per_g=16384 odr_hz=100\n" + samples);
    const CliResult part = runCli({"fit", dir + "/session.json", "-o", dir + "/wrong.json"});
    EXPECT_EQ(part.exitCode, 2) << part.err;
    EXPECT_NE(part.err.find("sensor.part: 'mpu6050' but the recording"), std::string::npos)
        << part.err;
    // A device comment that cannot be read is a note, not a refusal.
    writeText(dir + "/samples.csv", "# device part=mpu6050 lsb_per_g=x odr_hz=100\n" + samples);
    const CliResult note = runCli({"fit", dir + "/session.json", "--force", "-o", dir + "/n.json"});
    EXPECT_NE(note.err.find("samples.csv:1: the device comment could not be read (lsb_per_g: must "
                            "be a number above 0"),
              std::string::npos)
        << note.err << note.out;
}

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

TEST(CliFit, ApplyWarnsAboutOutputBeyondAnySupportedPartsRange)
{
    // A valid model for a sensor whose raw unit is 0.6 m/s², applied to counts: finite, absurd.
    using namespace accelcal;
    const std::string dir = scratchDir();
    CoefficientsFile c;
    c.sensorId = QStringLiteral("test");
    c.units = QStringLiteral("counts");
    c.model = SensorModel::fromBlocks(ModelKind::Linear, Mat3::Identity() * 0.6, Mat3::Zero(),
                                      Mat3::Zero(), Vec3::Zero());
    QString error;
    ASSERT_TRUE(writeCoefficientsFile(QString::fromStdString(dir + "/c.json"), c, error));
    writeText(dir + "/s.csv", "t,ex,ey,ez\n0,0,0,10\n0.01,0,0,16384\n0.02,0,0,16384\n");
    const CliResult r = runCli({"apply", dir + "/c.json", dir + "/s.csv", "-o", dir + "/f.csv"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning: 2 of 3 samples calibrate to more than 32 g (the first at t = "
                         "0.010 s, the largest 9.83e+03 m/s²)"),
              std::string::npos)
        << r.err;
}

TEST(CliFit, ApplyNeverWritesInfOrNan)
{
    const std::string dir = scratchDir();
    const std::string coefficients = writeOverflowingCoefficients(dir + "/c.json");
    writeText(dir + "/s.csv", "t,ex,ey,ez\n0,0,0,0\n0.01,1,2,3\n0.02,40000,2,3\n");
    const CliResult r = runCli({"apply", coefficients, dir + "/s.csv", "-o", dir + "/f.csv"});
    EXPECT_EQ(r.exitCode, 2) << r.out;
    // Refused when read, by the one validator every verb uses (a raw unit worth 1e305 m/s²).
    EXPECT_NE(r.err.find("accelcal apply: " + coefficients + ": T: T's scale"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("is that of no sensor"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/f.csv")) << "a file with inf was written";
    EXPECT_EQ(r.out, "");
}

/// Appends a copy of trial 0 under the id `id`, its window moved by `shiftS` at the start.
std::string appendCopyOfFirstTrial(const std::string &manifest, const std::string &id,
                                   double shiftS)
{
    std::string first;
    editTrials(manifest, [&](QJsonArray &t) {
        QJsonObject copy = t[0].toObject();
        first = copy["id"].toString().toStdString();
        copy["id"] = QString::fromStdString(id);
        copy["t_begin"] = copy["t_begin"].toDouble() + shiftS;
        t.append(copy);
    });
    return first;
}

double firstTrialLength(const std::string &manifest)
{
    const QJsonObject t = readJson(manifest)["trials"].toArray()[0].toObject();
    return t["t_end"].toDouble() - t["t_begin"].toDouble();
}

TEST(CliFit, TheSameWindowUnderTwoTrialIdsIsRefusedByEveryVerbUnlessAllowed)
{
    const std::string dir = simulate("recommended", "3", "duplicate");
    const std::string session = dir + "/session.json";
    // Coefficients of the clean session, for `report`.
    CliResult r = runCli({"fit", session, "-o", dir + "/clean.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const double length = firstTrialLength(session);
    const std::string first = appendCopyOfFirstTrial(session, "again", 0.0);
    const std::string pair = "trials '" + first + "' and 'again'";
    const std::vector<std::vector<std::string>> verbs = {
        {"fit", session, "-o", dir + "/c.json"},
        {"fit", "--joint", session, "-o", dir + "/c.json"},
        {"plan", "--session", session},
        {"report", session, "--coefficients", dir + "/clean.json", "-o", dir + "/r.pdf"},
    };
    for (const std::vector<std::string> &args : verbs) {
        r = runCli(args);
        const std::string verb = args[0] + " " + args[1];
        EXPECT_EQ(r.exitCode, 2) << verb << "\n" << r.err << r.out;
        EXPECT_NE(r.err.find(pair + " use the same samples window"), std::string::npos)
            << verb << "\n"
            << r.err;
        EXPECT_NE(r.err.find("--allow-overlap"), std::string::npos) << verb << "\n" << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/c.json"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/r.pdf"));
    // Allowed, it is fitted (joint mode then finds the doubled trial inconsistent: exit 3) and
    // still named, with the overlap in seconds.
    char overlap[64];
    std::snprintf(overlap, sizeof overlap, "overlap by %.3f s", length);
    for (std::vector<std::string> args : verbs) {
        args.push_back("--allow-overlap");
        r = runCli(args);
        const std::string verb = args[0] + " " + args[1];
        EXPECT_EQ(r.exitCode, args[1] == "--joint" ? 3 : 0) << verb << "\n" << r.err << r.out;
        EXPECT_NE(r.err.find("warning: " + pair + " " + overlap), std::string::npos) << verb << "\n"
                                                                                     << r.err;
    }
    EXPECT_TRUE(std::filesystem::exists(dir + "/c.json"));
    EXPECT_TRUE(std::filesystem::exists(dir + "/r.pdf"));
}

TEST(CliFit, OverlappingTrialWindowsAreWarnedAboutWithBothIdsAndTheOverlap)
{
    const std::string dir = simulate("recommended", "3", "overlap");
    const std::string session = dir + "/session.json";
    const double length = firstTrialLength(session);
    const std::string first = appendCopyOfFirstTrial(session, "late", 1.0);
    const CliResult r = runCli({"fit", session});
    EXPECT_NE(r.exitCode, 2) << r.err;
    char expected[160];
    std::snprintf(expected, sizeof expected, "warning: trials '%s' and 'late' overlap by %.3f s",
                  first.c_str(), length - 1.0);
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    // Exactly one pair overlaps: the simulated trials themselves only touch.
    EXPECT_EQ(r.err.find("overlap by"), r.err.rfind("overlap by")) << r.err;
}

/// A samples file of `n` lines (more than apply's block of samples), with a gap marker.
std::string bigSamplesText(std::size_t n)
{
    std::string text = "# big\nt,ex,ey,ez\n";
    for (std::size_t i = 0; i < n; ++i) {
        if (i == n / 2)
            text += "# gap after t=1 reconnect\n";
        const double k = static_cast<double>(i);
        text += accelcal::formatSampleLine(
                    0.001 * k, accelcal::Vec3(0.5 * k - 3000.0, std::fmod(k * 7.3, 211.0),
                                              16384.0 - std::fmod(k, 97.0))) +
                "\n";
    }
    return text;
}

/// What apply must write: the header, then each sample as formatSampleLine of the model.
std::string applyReference(const std::string &coefficients, const std::string &samples)
{
    const accelcal::CoefficientsFile c =
        accelcal::readCoefficientsFile(QString::fromStdString(coefficients));
    const accelcal::CsvReadResult r = accelcal::readSamplesCsv(samples);
    std::string text = "t,fx,fy,fz\n";
    for (std::size_t i = 0; i < r.samples.size(); ++i)
        text += accelcal::formatSampleLine(r.samples.t[i], c.model.apply(r.samples.e[i])) + "\n";
    return text;
}

std::vector<std::string> filesIn(const std::string &dir)
{
    std::vector<std::string> names;
    for (const auto &e : std::filesystem::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(CliApply, AFileOfManyBlocksGivesTheSameBytesAsTheModel)
{
    const std::string dir = simulate("recommended", "3", "apply-big");
    ASSERT_EQ(runCli({"fit", dir + "/session.json", "-o", dir + "/c.json"}).exitCode, 0);
    const std::string in = dir + "/big.csv";
    writeText(in, bigSamplesText(200000));
    const CliResult r = runCli({"apply", dir + "/c.json", in, "-o", dir + "/f.csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "wrote 200000 samples to " + dir + "/f.csv\n");
    const std::string got = readText(dir + "/f.csv");
    const std::string want = applyReference(dir + "/c.json", in);
    EXPECT_EQ(got.size(), want.size());
    EXPECT_TRUE(got == want) << "output differs from the model's lines";
}

TEST(CliApply, ABadLineInALaterBlockIsNamedAndLeavesNoHalfWrittenOutput)
{
    const std::string dir = simulate("recommended", "3", "apply-bad");
    ASSERT_EQ(runCli({"fit", dir + "/session.json", "-o", dir + "/c.json"}).exitCode, 0);
    std::string text = bigSamplesText(200000);
    // Line 180003 of the file: sample 180000 (2 lines before the data, 1 marker).
    std::size_t pos = 0;
    for (int line = 1; line < 180003; ++line)
        pos = text.find('\n', pos) + 1;
    text.replace(pos, text.find('\n', pos) - pos, "0.5,1,2,oops");
    const std::string in = dir + "/bad.csv";
    writeText(in, text);
    const std::string outDir = dir + "/out";
    writeText(outDir + "/f.csv", "an earlier result\n");
    const CliResult r = runCli({"apply", dir + "/c.json", in, "-o", outDir + "/f.csv"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("bad.csv:180003: column ez: 'oops' is not a number"), std::string::npos)
        << r.err;
    // Nothing of this run is left: the earlier file is as it was, and no temporary beside it.
    EXPECT_EQ(readText(outDir + "/f.csv"), "an earlier result\n");
    EXPECT_EQ(filesIn(outDir), std::vector<std::string>{"f.csv"});
    // Without an earlier file, none is made.
    const CliResult fresh = runCli({"apply", dir + "/c.json", in, "-o", outDir + "/new.csv"});
    EXPECT_EQ(fresh.exitCode, 2) << fresh.err;
    EXPECT_EQ(filesIn(outDir), std::vector<std::string>{"f.csv"});
}

/// Raw reading for input `a` (g) along fixture axis `axis` of the model in `c`, by Newton on
/// the model itself (independent of the datasheet figures' own algebra).
accelcal::Vec3 rawAtG(const accelcal::SensorModel &m, int axis, double a, double g)
{
    accelcal::Vec3 e;
    EXPECT_TRUE(accelcal::invertModel(m, g * a * accelcal::Vec3::Unit(axis), e, 1e-11));
    return e;
}

TEST(CliFit, DatasheetFiguresArePrintedAndInTheJsonAndMatchTheModel)
{
    using namespace accelcal;
    const std::string dir = simulate("recommended", "3", "datasheet");
    const CliResult fit = runCli({"fit", dir + "/session.json", "-o", dir + "/c.json"});
    ASSERT_EQ(fit.exitCode, 0) << fit.err;
    for (const char *s : {"datasheet figures (per sensor axis, ± 1σ; mpu6050 datasheet limits in "
                          "brackets):",
                          "  x sensitivity ", "LSB/g, ", "% from the nominal 16384 [±3 %]",
                          "  z zero-g offset ", "counts = ", "mg [±80 mg]", "  y cross-axis to x ",
                          "mrad (", "[±2 %]", "  x nonlinearity ", "µg/g²",
                          "  non-orthogonality (90° − angle between sensor axes): xy "})
        EXPECT_NE(fit.out.find(s), std::string::npos) << s << "\n" << fit.out;
    // Next to the raw matrices: after b, before the residuals.
    EXPECT_LT(fit.out.find("  b = "), fit.out.find("datasheet figures"));
    EXPECT_LT(fit.out.find("datasheet figures"), fit.out.find("residuals: static rms"));

    const CliResult js = runCli({"fit", dir + "/session.json", "--json"});
    ASSERT_EQ(js.exitCode, 0) << js.err;
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(js.out)).object();
    const QJsonObject d = o["datasheet_figures"].toObject();
    ASSERT_TRUE(d["available"].toBool()) << js.out.substr(0, 400);
    EXPECT_EQ(d["part"].toString(), "mpu6050");
    EXPECT_EQ(d["nominal_scale"].toDouble(), 16384.0);
    const QJsonArray axes = d["axes"].toArray();
    ASSERT_EQ(axes.size(), 3);
    const SensorModel m = readCoefficientsFile(QString::fromStdString(dir + "/c.json")).model;
    const double g = 9.80665;
    Vec3 e0;
    ASSERT_TRUE(invertModel(m, Vec3::Zero(), e0));
    for (int i = 0; i < 3; ++i) {
        const QJsonObject a = axes[i].toObject();
        auto value = [&](const char *k) {
            return a[QLatin1String(k)].toObject()["value"].toDouble();
        };
        auto sigma = [&](const char *k) {
            return a[QLatin1String(k)].toObject()["sigma"].toDouble();
        };
        // Sensitivity: the slope of the model's inverse along fixture axis i, by differences.
        const double h = 1e-4;
        const Vec3 ep = rawAtG(m, i, h, g), em = rawAtG(m, i, -h, g);
        const double slope = (ep[i] - em[i]) / (2 * h);
        EXPECT_NEAR(value("sensitivity_lsb_per_g"), slope, 1e-5 * slope);
        EXPECT_GT(sigma("sensitivity_lsb_per_g"), 0.0);
        EXPECT_NEAR(value("sensitivity_deviation_pct"), 100.0 * (slope / 16384.0 - 1.0), 1e-3);
        EXPECT_DOUBLE_EQ(a["sensitivity_deviation_pct"].toObject()["limit"].toDouble(), 3.0);
        EXPECT_NEAR(value("zero_g_offset_counts"), e0[i], 1e-3);
        EXPECT_NEAR(value("zero_g_offset_mg"), 1000.0 * e0[i] / slope, 1e-3);
        EXPECT_GT(sigma("zero_g_offset_mg"), 0.0);
        // Cross-axis: what axis i reads per g along the other fixture axes, over its slope.
        for (const QJsonValue &cv : a["cross_axis"].toArray()) {
            const QJsonObject c = cv.toObject();
            const int j = c["to"].toString() == "x" ? 0 : (c["to"].toString() == "y" ? 1 : 2);
            ASSERT_NE(j, i);
            const double cross = (rawAtG(m, j, h, g)[i] - rawAtG(m, j, -h, g)[i]) / (2 * h) / slope;
            EXPECT_NEAR(c["pct"].toObject()["value"].toDouble(), 100.0 * cross, 1e-4);
            EXPECT_NEAR(c["mrad"].toObject()["value"].toDouble(), 1000.0 * std::atan(cross), 1e-3);
        }
        EXPECT_TRUE(a.contains("nonlinearity_ug_per_g2"));
    }
    EXPECT_TRUE(d["non_orthogonality_mrad"].toObject().contains("zx"));
}

TEST(CliFit, ARangeSettingMistakeIsFlaggedAgainstTheDatasheet)
{
    // The manifest says 8192 LSB/g (±4 g) but the part is at ±2 g (16384): every sensitivity is
    // +100 % from nominal, outside the MPU-6050's ±3 %. The fit itself refuses the scale too.
    const std::string dir = simulate("recommended", "3", "range");
    const CliResult r = fitEdited(dir, [](QJsonObject &o) {
        QJsonObject s = o["sensor"].toObject();
        s["nominal_scale"] = 8192.0;
        o["sensor"] = s;
    });
    EXPECT_NE(r.out.find("x sensitivity"), std::string::npos) << r.out << r.err;
    EXPECT_NE(r.out.find("% from the nominal 8192 [±3 %, OUTSIDE]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("OUTSIDE THE DATASHEET: x sensitivity"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("a part far outside its datasheet usually means a wiring or "
                         "range-setting mistake"),
              std::string::npos)
        << r.out;
    // Without the part there are no limits and no flags, but still the figures.
    const CliResult n = fitEdited(dir, [](QJsonObject &o) {
        QJsonObject s = o["sensor"].toObject();
        s.remove("part");
        o["sensor"] = s;
    });
    EXPECT_EQ(n.exitCode, 0) << n.err;
    EXPECT_NE(n.out.find("datasheet figures (per sensor axis, ± 1σ):"), std::string::npos) << n.out;
    EXPECT_EQ(n.out.find("OUTSIDE"), std::string::npos);
}

/// The line of `text` that starts with `prefix` (empty when none does).
std::string lineStartingWith(const std::string &text, const std::string &prefix)
{
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0)
            return line;
    return {};
}

/// mg as the fit output prints them: 2 decimals below 10 mg, else 1.
std::string mgText(double mg)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, mg < 10.0 ? "%.2f mg" : "%.1f mg", mg);
    return buf;
}

/// Rewrites the temp_c column of `dir`/samples.csv: `temp(t)` (°C) for every sample, or no
/// column at all (a four-column file) when `temp` is empty.
void rewriteTemperatures(const std::string &dir, const std::function<double(double)> &temp)
{
    accelcal::SampleSeries s = accelcal::readSamplesCsv(dir + "/samples.csv").samples;
    ASSERT_TRUE(s.hasTemperature()); // `simulate` writes one
    s.temp.clear();
    if (temp)
        for (double t : s.t)
            s.temp.push_back(temp(t));
    std::string error;
    ASSERT_TRUE(accelcal::writeSamplesCsv(dir + "/samples.csv", s, error)) << error;
}

TEST(CliFit, TheExpandedUncertaintyIsStatedPerAxisWithItsBudgetAndTheTemperatureItHoldsOver)
{
    const std::string dir = simulate("recommended", "3", "uncertainty");
    // The rests at 24–26.4 °C: the sensor warms by 0.5 °C a minute of the ~5 min session.
    rewriteTemperatures(dir, [](double t) { return 24.0 + t / 120.0; });
    const CliResult text = runCli({"fit", dir + "/session.json"});
    ASSERT_EQ(text.exitCode, 0) << text.err;
    const CliResult js = runCli({"fit", dir + "/session.json", "--json"});
    ASSERT_EQ(js.exitCode, 0) << js.err;
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(js.out)).object();
    EXPECT_NE(text.out.find("Expanded uncertainty of the calibrated output, U = 2 u_c (GUM, k = 2, "
                            "about 95 % coverage), per fixture axis"),
              std::string::npos)
        << text.out;
    // Six records, 1 g then the session's range, x, y, z, every number finite and positive.
    const QJsonArray records = o["expanded_uncertainty"].toArray();
    ASSERT_EQ(records.size(), 6) << js.out.substr(0, 400);
    const double g = 9.80665; // the simulated session's
    const char *const axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 6; ++k) {
        const QJsonObject r = records[k].toObject();
        const std::string axis = axes[k % 3];
        SCOPED_TRACE(r["range"].toString().toStdString() + " " + axis);
        EXPECT_EQ(r["range"].toString(), k < 3 ? "1g" : "session");
        EXPECT_EQ(r["axis"].toString().toStdString(), axis);
        EXPECT_EQ(r["coverage_factor"].toDouble(), 2.0);
        EXPECT_GE(r["points"].toInt(), 1000);
        for (const char *key : {"worst_mps2", "rms_mps2", "worst_mg", "rms_mg", "min_g", "max_g",
                                "sample_noise_sigma_mps2", "sample_expanded_worst_mps2"}) {
            const double v = r[QLatin1String(key)].toDouble(-1.0);
            EXPECT_TRUE(std::isfinite(v) && v > 0.0) << key << " " << v;
        }
        const double worst = r["worst_mps2"].toDouble(), rms = r["rms_mps2"].toDouble();
        EXPECT_GE(worst, rms);
        EXPECT_NEAR(r["worst_mg"].toDouble(), worst / (1e-3 * g), 1e-9);
        EXPECT_NEAR(r["rms_mg"].toDouble(), rms / (1e-3 * g), 1e-9);
        // An MPU-6050 on the recommended plan: about 3 mg (docs/physics.md §7).
        EXPECT_GT(r["worst_mg"].toDouble(), 1.0);
        EXPECT_LT(r["worst_mg"].toDouble(), 10.0);
        EXPECT_LE(r["min_g"].toDouble(), 1.0);
        EXPECT_GE(r["max_g"].toDouble(), 1.0);
        // The budget: the split sources, whose variances add up to (RMS U / k)², fractions to 1.
        double variance = 0.0, fraction = 0.0;
        std::vector<std::string> sources;
        for (const QJsonValue &bv : r["budget"].toArray()) {
            const QJsonObject b = bv.toObject();
            sources.push_back(b["source"].toString().toStdString());
            EXPECT_GE(b["variance_mps2_squared"].toDouble(-1.0), 0.0);
            variance += b["variance_mps2_squared"].toDouble();
            fraction += b["fraction"].toDouble();
        }
        EXPECT_EQ(sources, (std::vector<std::string>{"noise", "fixture", "caliper", "integration",
                                                     "model", "excess"}));
        EXPECT_NEAR(variance, rms * rms / 4.0, 1e-9 * variance);
        EXPECT_NEAR(fraction, 1.0, 1e-9);
    }
    // The text says the same, to the digits printed.
    for (int a = 0; a < 3; ++a) {
        const QJsonObject one = records[a].toObject(), ses = records[a + 3].toObject();
        const std::string line =
            lineStartingWith(text.out, std::string(axes[a]) + ": U(k=2) at 1 g");
        ASSERT_FALSE(line.empty()) << axes[a] << "\n" << text.out;
        char range[64];
        std::snprintf(range, sizeof range,
                      "over the session's %.3f-%.3f g: ", ses["min_g"].toDouble(),
                      ses["max_g"].toDouble());
        const std::string expected = std::string(axes[a]) +
                                     ": U(k=2) at 1 g = " + mgText(one["worst_mg"].toDouble()) +
                                     " worst, " + mgText(one["rms_mg"].toDouble()) + " RMS over " +
                                     std::to_string(one["points"].toInt()) + " orientations; " +
                                     range + mgText(ses["worst_mg"].toDouble()) + " worst, " +
                                     mgText(ses["rms_mg"].toDouble()) + " RMS";
        EXPECT_EQ(line, expected);
        const std::string budget =
            lineStartingWith(text.out, std::string(axes[a]) + " budget (share of u_c² at 1 g): ");
        ASSERT_FALSE(budget.empty()) << text.out;
        for (const char *s : {"sensor noise ", "fixture placement ", "caliper ", "model error "})
            EXPECT_NE(budget.find(s), std::string::npos) << s << " in " << budget;
        // The fixture's share, as a whole percent (it dominates at a hand-built fixture).
        for (const QJsonValue &bv : one["budget"].toArray())
            if (bv.toObject()["source"].toString() == "fixture") {
                const std::string share = "fixture placement " +
                                          std::to_string(static_cast<int>(std::lround(
                                              100.0 * bv.toObject()["fraction"].toDouble()))) +
                                          " %";
                EXPECT_NE(budget.find(share), std::string::npos) << share << " in " << budget;
            }
        EXPECT_FALSE(lineStartingWith(text.out, std::string(axes[a]) + ": one raw sample also has ")
                         .empty());
    }
    // The temperature the statement holds over: the rests', as in the JSON.
    const QJsonObject temp = o["temperature"].toObject();
    ASSERT_TRUE(temp["recorded"].toBool());
    const double lo = temp["min_c"].toDouble(), hi = temp["max_c"].toDouble();
    EXPECT_GE(lo, 24.0);
    EXPECT_LE(hi, 24.0 + 600.0 / 120.0);
    EXPECT_GT(hi - lo, 1.0);
    char holds[160];
    std::snprintf(holds, sizeof holds,
                  "U(k=2) holds over temperature %.1f–%.1f °C (mean %.1f °C) over the rests used",
                  lo, hi, temp["mean_c"].toDouble());
    EXPECT_EQ(lineStartingWith(text.out, "U(k=2) holds "), holds) << text.out;
    // After the residuals, before the per-trial table.
    EXPECT_LT(text.out.find("residuals: static rms"), text.out.find("x: U(k=2) at 1 g"));
    EXPECT_LT(text.out.find(holds), text.out.find("per trial ("));

    // Without a temp_c column: the same U, and "temperature not recorded".
    rewriteTemperatures(dir, {});
    ASSERT_EQ(readText(dir + "/samples.csv").find("temp_c"), std::string::npos);
    const CliResult none = runCli({"fit", dir + "/session.json"});
    ASSERT_EQ(none.exitCode, 0) << none.err;
    EXPECT_EQ(lineStartingWith(none.out, "U(k=2) holds "),
              "U(k=2) holds at the temperature of the calibration, which is not known: "
              "temperature not recorded")
        << none.out;
    EXPECT_EQ(lineStartingWith(none.out, "x: U(k=2) at 1 g"),
              lineStartingWith(text.out, "x: U(k=2) at 1 g"));
    const CliResult noneJs = runCli({"fit", dir + "/session.json", "--json"});
    ASSERT_EQ(noneJs.exitCode, 0) << noneJs.err;
    const QJsonObject n = QJsonDocument::fromJson(QByteArray::fromStdString(noneJs.out)).object();
    EXPECT_FALSE(n["temperature"].toObject()["recorded"].toBool(true));
    EXPECT_EQ(n["expanded_uncertainty"].toArray().size(), 6);

    // An undetermined fit states no U (and the JSON has no records).
    const std::string one = simulate("one-rail", "3", "uncertainty-one-rail");
    const CliResult und = runCli({"fit", one + "/session.json", "--json"});
    EXPECT_EQ(und.exitCode, 3);
    const QJsonObject u = QJsonDocument::fromJson(QByteArray::fromStdString(und.out)).object();
    EXPECT_FALSE(u["determined"].toBool(true));
    EXPECT_FALSE(u.contains("expanded_uncertainty"));
}

TEST(CliFit, SlidesOnOneMountShareItsPlacementErrorStatedOrInferred)
{
    // simulate --slides-per-mount 2: each planned slide twice without remounting; every trial
    // names its mount, and the fit gives a mount one placement error.
    const std::string dir = scratchDir() + "/sim-two-per-mount";
    CliResult r = runCli({"simulate", "--out", dir, "--seed", "3", "--slides-per-mount", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    QJsonObject session = readJson(dir + "/session.json");
    const QJsonArray trials = session["trials"].toArray();
    ASSERT_EQ(trials.size(), 132); // 48 slides twice, 36 static holds once
    EXPECT_EQ(trials[0].toObject()["mount"].toString(), "s01");
    EXPECT_EQ(trials[1].toObject()["id"].toString(), "s01-2");
    EXPECT_EQ(trials[1].toObject()["mount"].toString(), "s01");
    r = runCli({"fit", dir + "/session.json", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QJsonObject stated = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    EXPECT_EQ(stated["mounts"].toInt(), 84);
    EXPECT_GT(stated["fixture_precision_dof"].toDouble(), 100.0);
    EXPECT_LT(stated["fixture_precision_dof"].toDouble(), 2.0 * 84);

    // Without mount ids (a version-1 file of another program) the mounts are inferred from the
    // recording: the same 84, said in a note, and the same stated U.
    QJsonArray bare;
    for (const QJsonValue &t : trials) {
        QJsonObject o = t.toObject();
        o.remove("mount");
        bare.append(o);
    }
    QJsonObject unstated = session;
    unstated["trials"] = bare;
    writeJson(dir + "/bare.json", unstated);
    r = runCli({"fit", dir + "/bare.json", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QJsonObject inferred = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    EXPECT_EQ(inferred["mounts"].toInt(), 84);
    bool said = false;
    for (const QJsonValue &n : inferred["notes"].toArray())
        said =
            said || n.toString().contains("84 mounts for 132 trials, inferred from the recording");
    EXPECT_TRUE(said);
    const auto uRms = [](const QJsonObject &o) {
        for (const QJsonValue &e : o["expanded_uncertainty"].toArray())
            if (e.toObject()["range"].toString() == "1g" && e.toObject()["axis"].toString() == "x")
                return e.toObject()["rms_mps2"].toDouble();
        return 0.0;
    };
    EXPECT_GT(uRms(stated), 0.0);
    EXPECT_NEAR(uRms(inferred), uRms(stated), 1e-3 * uRms(stated));

    // Told that every trial was remounted, the same data state a U about √2 too small at the
    // fixture's share: the mount is what makes it honest.
    QJsonArray own;
    for (const QJsonValue &t : trials) {
        QJsonObject o = t.toObject();
        o["mount"] = o["id"];
        own.append(o);
    }
    QJsonObject independent = session;
    independent["trials"] = own;
    writeJson(dir + "/own.json", independent);
    r = runCli({"fit", dir + "/own.json", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QJsonObject each = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    EXPECT_EQ(each["mounts"].toInt(), 132);
    EXPECT_LT(uRms(each), 0.9 * uRms(stated));
}

TEST(CliFit, BadMountsAreRefusedWithPathAndReason)
{
    const std::string dir = simulate("recommended", "3", "mounts");
    struct Case
    {
        std::function<void(QJsonObject &)> edit;
        std::string message;
    };
    const std::vector<Case> cases = {
        {[](QJsonObject &o) { o = setTrialKey(o, 0, "mount", ""); },
         "trials[0].mount: must not be empty"},
        {[](QJsonObject &o) { o = setTrialKey(o, 0, "mount", 7); }, "trials[0].mount"},
        // s01 and s02 lie on different faces: one mount cannot hold both.
        {[](QJsonObject &o) { o = setTrialKey(o, 1, "mount", "s01"); },
         "trials[1].mount: mount 's01' is placed differently in trial 's01'"},
    };
    for (const Case &c : cases) {
        const CliResult r = fitEdited(dir, c.edit);
        EXPECT_EQ(r.exitCode, 2) << c.message << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    }
}

TEST(TrialOverlapCheck, ManyOverlappingTrialsCostNLogNAndAreCountedNotAllListed)
{
    using namespace accelcal;
    // 100,000 trials: the pairwise check took 20 s and 2.3 GB before its refusal.
    SampleSeries samples;
    for (int i = 0; i < 2000; ++i)
        samples.push(0.01 * i, Vec3(0, 0, 16384));
    SessionInfo s;
    const std::size_t n = 100000;
    for (std::size_t i = 0; i < n; ++i) {
        Trial t;
        t.id = "t" + std::to_string(i);
        t.tBegin = 1.0 + 1e-5 * static_cast<double>(i % 7); // all overlap, few are duplicates
        t.tEnd = 10.0 + 0.01 * static_cast<double>(i % 5);
        s.trials.push_back(t);
    }
    try {
        checkTrialOverlaps(s, samples, "s.json", false);
        ADD_FAILURE() << "duplicates accepted";
    } catch (const InputError &e) {
        // The lowest pair with the same samples: t0 and t35 (i ≡ 0 mod 7 and mod 5).
        EXPECT_NE(std::string(e.what()).find("s.json: trials[35]: trials 't0' and 't35' use the "
                                             "same samples window"),
                  std::string::npos)
            << e.what();
    }
    const std::vector<std::string> w = checkTrialOverlaps(s, samples, "s.json", true);
    ASSERT_EQ(w.size(), kMaxDescribedOverlaps + 1);
    const std::size_t pairs = n * (n - 1) / 2;
    EXPECT_EQ(w.back(), "... and " + std::to_string(pairs - kMaxDescribedOverlaps) +
                            " more overlapping pairs of trials");
    // Windows that only touch share nothing, and an empty window overlaps nothing.
    SessionInfo touching;
    for (int i = 0; i < 10; ++i) {
        Trial t;
        t.id = "a" + std::to_string(i);
        t.tBegin = 1.0 + i;
        t.tEnd = 2.0 + i;
        touching.trials.push_back(t);
    }
    Trial empty;
    empty.id = "empty";
    empty.tBegin = empty.tEnd = 3.5;
    touching.trials.push_back(empty);
    EXPECT_TRUE(checkTrialOverlaps(touching, samples, "s.json", false).empty());
}

TEST(SessionFitRequest, ValidateNamesTheFirstChoiceOutsideTheRangesTheCliAndTheWizardTake)
{
    using namespace accelcal;
    SessionFitRequest r;
    EXPECT_EQ(r.validate(), ""); // the defaults: caliper 0.02 mm, no target, precision estimated
    r.fit.caliperSigmaMm = 10.0;
    EXPECT_EQ(r.validate(), "the caliper resolution 10 mm must be a number above 0 and below 10");
    r.fit.caliperSigmaMm = std::nan("");
    EXPECT_NE(r.validate().find("caliper resolution"), std::string::npos);
    r = {};
    r.fit.requireUMg = -1.0;
    EXPECT_EQ(r.validate(), "the precision target -1 mg must be a number above 0 and below "
                            "10000 (or 0: none)");
    r = {};
    r.fit.fixturePrecisionDeg = 12.0;
    EXPECT_NE(r.validate().find("fixture precision 12°"), std::string::npos) << r.validate();
    r.fit.fixturePrecisionDeg = 0.0; // a perfect fixture stated: allowed outside the joint mode
    EXPECT_EQ(r.validate(), "");
    r.jointPriorDeg = 0.0; // but not as the joint mode's prior
    EXPECT_EQ(r.validate(), "the fixture prior 0° must be a number above 0 and below 10");
    r.jointPriorDeg = 0.3;
    EXPECT_EQ(r.validate(), "");
    // The command line takes the same ranges, in the same words.
    const CliResult cli = runCli({"fit", "x.json", "--caliper-resolution", "10"});
    EXPECT_EQ(cli.exitCode, 2);
    EXPECT_NE(cli.err.find("--caliper-resolution '10' must be a number " +
                           fit_ranges::caliperMm.describe()),
              std::string::npos)
        << cli.err;
}

} // namespace tst_cli_fit
