#include "adapters/formats/coefficients_json.h"
#include "core/io/samples_csv.h"
#include "support/cli_runner.h"
#include "support/static_sim.h"
#include "support/test_data.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_static_fit_cli {

using namespace accelcal;

const std::string kXsens = test::xsensFile();

bool has(const std::string &text, const std::string &part)
{
    return text.find(part) != std::string::npos;
}

/// A small simulated recording with the initial rest and then a hold in each of `rotations`,
/// written as CSV.
std::string simulatedFile(const std::vector<Mat3> &rotations, std::mt19937 &rng)
{
    test::RecordingPlan plan;
    plan.restSeconds = 5.0;
    plan.holdSeconds = 3.0;
    plan.moveSeconds = 1.0;
    std::vector<std::pair<double, double>> holds;
    const SampleSeries s =
        test::simulateRecording(test::typicalTruth(9.80665), rotations, 9.80665, plan, rng, holds);
    const std::string path =
        test::scratchDir() + "/sim" + std::to_string(rotations.size()) + ".csv";
    std::string error;
    EXPECT_TRUE(writeSamplesCsv(path, s, error)) << error;
    return path;
}

/// The same with `poses` random poses.
std::string simulatedFile(int poses, unsigned seed)
{
    std::mt19937 rng(seed);
    return simulatedFile(test::randomRotations(poses, rng), rng);
}

TEST(StaticFitCli, FitsTheXsensRecordingAndWritesCoefficients)
{
    ASSERT_TRUE(test::dataFileReadable(kXsens));
    const std::string out = test::scratchDir() + "/c.json";
    const auto r = test::runCli({"static-fit", kXsens, "--gravity", "9.81744", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(has(r.out, "static intervals: 40")) << r.out;
    EXPECT_TRUE(has(r.out, "gravity-norm residual RMS")) << r.out;
    EXPECT_TRUE(has(r.out, "<- chosen")) << r.out;
    EXPECT_TRUE(has(r.out, "model: linear")) << r.out;
    const CoefficientsFile c = readCoefficientsFile(QString::fromStdString(out));
    EXPECT_EQ(c.fit.value(QStringLiteral("method")).toString(), QStringLiteral("gravity-norm"));
    EXPECT_LT(c.fit.value(QStringLiteral("rms_static_mps2")).toDouble(), 0.003);
    EXPECT_EQ(c.model.kind, ModelKind::Linear);
    ASSERT_TRUE(c.sigma.has_value());
    // The written model maps the first pose (the initial rest) to |f| = g.
    const Vec3 rest(33102.2223, 33330.5525, 36433.7367);
    EXPECT_NEAR(c.model.apply(rest).norm(), 9.81744, 0.005);
}

TEST(StaticFitCli, LatitudeGivesWgs84Gravity)
{
    ASSERT_TRUE(test::dataFileReadable(kXsens));
    const auto r = test::runCli(
        {"static-fit", kXsens, "--latitude", "45", "--altitude", "100", "--model", "scale-bias"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(has(r.out, "gravity: 9.8058892")) << r.out;
    EXPECT_TRUE(has(r.out, "WGS-84")) << r.out;
    EXPECT_FALSE(has(r.out, "model selection")) << r.out;
}

TEST(StaticFitCli, RobustOptionRuns)
{
    ASSERT_TRUE(test::dataFileReadable(kXsens));
    const auto r = test::runCli(
        {"static-fit", kXsens, "--gravity", "9.81744", "--robust", "--model", "linear"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(has(r.out, "model: linear"));
}

TEST(StaticFitCli, QuadraticIsRefusedWithTheReason)
{
    ASSERT_TRUE(test::dataFileReadable(kXsens));
    const auto r = test::runCli({"static-fit", kXsens, "--model", "quadratic"});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_TRUE(has(r.err, "accelcal static-fit: the quadratic model is not determined by gravity "
                           "norms alone"))
        << r.err;
}

TEST(StaticFitCli, TooFewPosesSaysWhatToAdd)
{
    const auto r = test::runCli(
        {"static-fit", simulatedFile(4, 3), "--init-static", "5", "--model", "linear"});
    EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
    EXPECT_TRUE(has(r.err, "Add 5 more poses")) << r.err;
}

TEST(StaticFitCli, SimulatedRecordingIsFitted)
{
    const auto r = test::runCli({"static-fit", simulatedFile(16, 4), "--init-static", "5"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(has(r.out, "static intervals: 17")) << r.out;
}

TEST(StaticFitCli, BadInputIsRefusedClearly)
{
    ASSERT_TRUE(test::dataFileReadable(kXsens));
    const std::string dir = test::scratchDir();
    test::writeText(dir + "/garbage.csv", std::string("\x01\x02\xff garbage\n", 13));
    struct Case
    {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"static-fit"}, "expected one SAMPLES file"},
        {{"static-fit", dir + "/missing.csv"}, "missing.csv"},
        {{"static-fit", dir + "/garbage.csv"}, "garbage.csv"},
        {{"static-fit", kXsens, "--gravity", "abc"}, "--gravity: expected a number"},
        {{"static-fit", kXsens, "--gravity", "98.1"}, "not a gravity on the Earth"},
        {{"static-fit", kXsens, "--latitude", "95"}, "latitude 95"},
        {{"static-fit", kXsens, "--altitude", "10"}, "--altitude needs --latitude"},
        {{"static-fit", kXsens, "--gravity", "9.8", "--latitude", "4"}, "not both"},
        {{"static-fit", kXsens, "--init-static", "5000"}, "less than the 5000"},
        {{"static-fit", kXsens, "--threshold-factor", "0.5"}, "threshold factor must be above 1"},
        {{"static-fit", kXsens, "--model", "cubic"}, "unknown model \"cubic\""},
        {{"static-fit", kXsens, "--criterion", "vibes"}, "--criterion"},
        {{"static-fit", kXsens, "--loss", "l7"}, "--loss"},
    };
    for (const Case &c : cases) {
        const auto r = test::runCli(c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args.back() << ": " << r.err;
        EXPECT_TRUE(has(r.err, "accelcal static-fit: ")) << r.err;
        EXPECT_TRUE(has(r.err, c.message)) << c.message << " / " << r.err;
    }
}

/// The Xsens recording with the first value of the sample at t = 300 s replaced by `value`;
/// `line` is set to that sample's line number.
static std::string xsensWithGlitch(const std::string &value, int &line)
{
    std::istringstream in(test::readText(kXsens));
    std::string text, l;
    line = 0;
    for (int n = 1; std::getline(in, l); ++n) {
        std::istringstream fields(l);
        double t = 0.0;
        std::string ex;
        if (line == 0 && fields >> t >> ex && t >= 300.0) {
            l.replace(l.find(ex), ex.size(), value);
            line = n;
        }
        text += l + "\n";
    }
    const std::string path = test::scratchDir() + "/xsens_glitch.txt";
    test::writeText(path, text);
    return path;
}

TEST(StaticFitCli, OneGlitchDoesNotHideThePoses)
{
    ASSERT_TRUE(test::dataFileReadable(kXsens));
    // Two fields run together (33108 and 33329) and an absurd but readable value: the moving
    // variance used to carry them forward for the rest of the recording, and poses were lost.
    for (const char *glitch : {"3310833329", "1e11"}) {
        int line = 0;
        const std::string path = xsensWithGlitch(glitch, line);
        ASSERT_GT(line, 0);
        const auto r = test::runCli({"static-fit", path, "--gravity", "9.81744"});
        EXPECT_EQ(r.exitCode, 0) << glitch << ": " << r.err;
        EXPECT_TRUE(has(r.out, "static intervals: 40")) << glitch << ": " << r.out;
    }
    // Beyond what any sensor produces: refused when read, naming file, line and column.
    int line = 0;
    const std::string path = xsensWithGlitch("1e160", line);
    const auto r = test::runCli({"static-fit", path, "--gravity", "9.81744"});
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_TRUE(has(r.err, path + ":" + std::to_string(line) +
                               ": column ex: value 1e+160 is beyond ±1e+12"))
        << r.err;
    EXPECT_EQ(r.out, "");
}

TEST(StaticFitCli, AOneLineFileIsRefusedNamingIt)
{
    const std::string dir = test::scratchDir();
    for (const std::string &text : {std::string("t,ex,ey,ez\n0,1,2,3\n"), std::string("0 1 2 3\n"),
                                    std::string("t,ex,ey,ez\n0,1,2,3\n0.01,1,2,3\n")}) {
        test::writeText(dir + "/short.csv", text);
        const auto r = test::runCli({"static-fit", dir + "/short.csv"});
        EXPECT_EQ(r.exitCode, 2) << text << r.out;
        EXPECT_TRUE(has(r.err, "accelcal static-fit: " + dir + "/short.csv: ")) << text << r.err;
        EXPECT_EQ(r.out, "") << text;
    }
}

TEST(StaticFitCli, TenPosesSayWhatTheLinearModelNeedsOnStderrAndInJson)
{
    // The initial rest and 9 holds: 10 static poses, one short of cross-validating linear.
    std::mt19937 rng(3);
    const std::string in = simulatedFile(test::spreadRotations(9), rng);
    const std::string out = test::scratchDir() + "/c10.json";
    auto r = test::runCli({"static-fit", in, "--init-static", "5", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(has(r.out, "static intervals: 10")) << r.out;
    EXPECT_FALSE(has(r.out, "model: linear")) << r.out;
    EXPECT_TRUE(has(r.err, "static-fit: note: The linear model (9 unknowns) fits these 10 poses"))
        << r.err;
    EXPECT_TRUE(has(r.err, "Add 1 more pose with a new orientation")) << r.err;
    const CoefficientsFile c = readCoefficientsFile(QString::fromStdString(out));
    const QJsonObject advice = c.fit.value(QStringLiteral("cross_validation_advice")).toObject();
    EXPECT_EQ(advice.value(QStringLiteral("more_poses")).toInt(), 1);
    EXPECT_EQ(advice.value(QStringLiteral("model")).toString(), QStringLiteral("linear"));

    r = test::runCli({"static-fit", in, "--init-static", "5", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QJsonObject j = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    ASSERT_FALSE(j.isEmpty()) << r.out;
    const QJsonObject a = j.value(QStringLiteral("cross_validation_advice")).toObject();
    EXPECT_EQ(a.value(QStringLiteral("more_poses")).toInt(), 1);
    EXPECT_EQ(a.value(QStringLiteral("poses")).toInt(), 10);
    EXPECT_TRUE(a.value(QStringLiteral("message"))
                    .toString()
                    .contains(QStringLiteral("Add 1 more pose with a new orientation")));
    EXPECT_EQ(j.value(QStringLiteral("model_selection")).toArray().size(), 4);
    EXPECT_TRUE(has(r.err, "Add 1 more pose")) << r.err;

    // Enough poses: linear is cross-validated and chosen, and nothing is said.
    const std::string many = simulatedFile(test::spreadRotations(16), rng);
    r = test::runCli({"static-fit", many, "--init-static", "5", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(has(r.err, "more pose")) << r.err;
    const QJsonObject jm = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    EXPECT_EQ(jm.value(QStringLiteral("norm_model")).toString(), QStringLiteral("linear"));
    EXPECT_FALSE(jm.contains(QStringLiteral("cross_validation_advice")));
}

/// simulatedFile(16, 4)'s recording with the raw output of hold `corrupt` (0: none) scaled by
/// `factor` (×0.8: a sensor that read 20 % low during that pose) about the zero-g output. (Much
/// larger factors drag the poses' centre estimate so far that the poses are refused as not
/// determined instead.)
std::string corruptedFile(int corrupt, const std::string &name, double factor = 0.8)
{
    std::mt19937 rng(4);
    const std::vector<Mat3> rotations = test::randomRotations(16, rng);
    test::RecordingPlan plan;
    plan.restSeconds = 5.0;
    plan.holdSeconds = 3.0;
    plan.moveSeconds = 1.0;
    std::vector<std::pair<double, double>> holds;
    const SensorModel truth = test::typicalTruth(9.80665);
    SampleSeries s = test::simulateRecording(truth, rotations, 9.80665, plan, rng, holds);
    if (corrupt > 0) {
        const Vec3 zeroG = test::rawFor(truth, Vec3::Zero());
        for (std::size_t i = 0; i < s.size(); ++i)
            if (s.t[i] >= holds[static_cast<std::size_t>(corrupt)].first &&
                s.t[i] <= holds[static_cast<std::size_t>(corrupt)].second)
                s.e[i] = zeroG + factor * (s.e[i] - zeroG);
    }
    const std::string path = test::scratchDir() + "/" + name + ".csv";
    std::string error;
    EXPECT_TRUE(writeSamplesCsv(path, s, error)) << error;
    return path;
}

TEST(StaticFitCli, AWrongCalibrationIsRefusedUnlessForcedAndThenMarked)
{
    const std::string dir = test::scratchDir();
    // A good recording still fits, with or without the nominal scale (~4000 counts per g).
    const std::string good = corruptedFile(0, "good");
    auto r = test::runCli({"static-fit", good, "--init-static", "5", "-o", dir + "/good.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_TRUE(readCoefficientsFile(QString::fromStdString(dir + "/good.json")).forced.isEmpty());
    r = test::runCli({"static-fit", good, "--init-static", "5", "--scale", "4096"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    // A stated nominal scale twice the real one: every sensitivity is about 100 % off.
    r = test::runCli(
        {"static-fit", good, "--init-static", "5", "--scale", "8192", "-o", dir + "/scale.json"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_TRUE(has(r.err, "accelcal static-fit: refused: not a valid calibration: ")) << r.err;
    EXPECT_TRUE(has(r.err, "sensitivity of x")) << r.err;
    EXPECT_TRUE(has(r.err, "from the nominal 8192 counts per g")) << r.err;
    EXPECT_TRUE(has(r.err, "(nothing was written")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/scale.json"));
    r = test::runCli({"static-fit", good, "--init-static", "5", "--scale", "0"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_TRUE(has(r.err, "--scale")) << r.err;

    // One pose read ×0.8: the norms disagree far beyond noise; the diagnosis names that pose.
    const std::string bad = corruptedFile(5, "bad");
    const std::string out = dir + "/bad.json";
    r = test::runCli({"static-fit", bad, "--init-static", "5", "--model", "linear", "-o", out});
    EXPECT_EQ(r.exitCode, 3) << r.err << r.out;
    EXPECT_TRUE(has(r.err, "refused: not a valid calibration: pose 5 disagrees with the others"))
        << r.err;
    EXPECT_TRUE(has(r.err, "the gravity-norm residual RMS")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    // One pose 10 % low (or 5 % high) hides in the RMS of the 16 (under 3 % of g) but not from
    // the others' spread.
    for (const double factor : {0.9, 1.05}) {
        const std::string tenth = corruptedFile(9, "tenth", factor);
        r = test::runCli(
            {"static-fit", tenth, "--init-static", "5", "--model", "linear", "-o", out});
        EXPECT_EQ(r.exitCode, 3) << factor << r.err << r.out;
        EXPECT_TRUE(has(r.err, "pose 9 disagrees with the others")) << r.err;
        EXPECT_FALSE(has(r.err, "residual RMS")) << r.err;
        EXPECT_FALSE(std::filesystem::exists(out));
    }
    r = test::runCli(
        {"static-fit", bad, "--init-static", "5", "--model", "linear", "--json", "-o", out});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    // --force writes it, and the file says so on its first line.
    r = test::runCli(
        {"static-fit", bad, "--init-static", "5", "--model", "linear", "--force", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(has(r.err, "warning: NOT A VALID CALIBRATION")) << r.err;
    const std::string file = test::readText(out);
    EXPECT_EQ(file.rfind("{ \"forced\": \"NOT A VALID CALIBRATION: exported with --force although "
                         "pose 5 disagrees with the others",
                         0),
              0u)
        << file.substr(0, 300);
    const CoefficientsFile c = readCoefficientsFile(QString::fromStdString(out));
    EXPECT_TRUE(c.forced.startsWith(QStringLiteral("pose 5 disagrees with the others")))
        << c.forced.toStdString();
    // ...and export-c then refuses it as any forced file.
    r = test::runCli({"export-c", out});
    EXPECT_EQ(r.exitCode, 3) << r.err;
}

} // namespace tst_static_fit_cli
