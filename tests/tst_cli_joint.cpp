// accelcal fit --joint, --poses and --noise (fit, static-fit) through the command line, as a
// user would, including bad input with its message and exit code.
#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <filesystem>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_cli_joint {

using namespace accelcal::test;

std::string simulate(const std::string &name, const std::vector<std::string> &extra)
{
    const std::string dir = scratchDir() + "/" + name;
    std::vector<std::string> args{"simulate", "--out", dir};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return dir;
}

QJsonObject readJson(const std::string &path)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(readText(path))).object();
}

bool contains(const std::string &text, const std::string &what)
{
    return text.find(what) != std::string::npos;
}

const char *const kWhiteNoise = R"({"format": "accelcal-noise", "version": 1,
  "units": "raw units", "white_noise_density": [0.4, 0.4, 0.4], "bias_instability": [0, 0, 0]})";

TEST(CliJoint, UnderStatedPriorShowsStrongDependenceAndTheFileRecordsIt)
{
    const std::string dir =
        simulate("s", {"--seed", "4", "--placement-error", "0.5", "--linear-truth"});
    // The under-stated prior makes the rows disagree (χ²/dof far above 1): refused, nothing
    // written. --force exports it, marked, with the study of the prior that shows why.
    const CliResult refused =
        runCli({"fit", dir + "/session.json", "--joint", "--fixture-precision", "0.05", "--model",
                "linear", "-o", dir + "/c.json"});
    EXPECT_EQ(refused.exitCode, 3) << refused.err;
    EXPECT_TRUE(contains(refused.err, "the trials disagree with each other")) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/c.json"));
    const CliResult r = runCli({"fit", dir + "/session.json", "--joint", "--fixture-precision",
                                "0.05", "--model", "linear", "--force", "-o", dir + "/c.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "dependence on the fixture prior")) << r.out;
    EXPECT_TRUE(contains(r.out, "no orientation rows")) << r.out;
    EXPECT_TRUE(contains(r.out, "the result depends strongly on the fixture prior")) << r.out;
    const QJsonObject fit = readJson(dir + "/c.json")["fit"].toObject();
    EXPECT_EQ(fit["method"].toString(), "joint");
    EXPECT_DOUBLE_EQ(fit["fixture_prior_deg"].toDouble(), 0.05);
    EXPECT_EQ(fit["prior_dependence"].toString(), "strong");
    EXPECT_EQ(fit["prior_sensitivity"].toArray().size(), 5);
    EXPECT_EQ(fit["norm_rows"].toInt(), 84);
    // The v1 keys a reader relies on are all still there.
    for (const char *k : {"trials", "condition", "rms_static_mps2", "rms_displacement_mm"})
        EXPECT_TRUE(fit.contains(QLatin1String(k))) << k;

    const CliResult right = runCli({"fit", dir + "/session.json", "--joint", "--fixture-precision",
                                    "0.5", "--model", "linear", "--json"});
    ASSERT_EQ(right.exitCode, 0) << right.err;
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(right.out)).object();
    EXPECT_EQ(o["joint"].toObject()["prior_dependence"].toString(), "weak") << right.out;
    EXPECT_EQ(o["coefficients"].toObject()["fit"].toObject()["method"].toString(), "joint");
}

TEST(CliJoint, PosesFromAnotherRecordingDetermineAOnePlacementSession)
{
    // Same seed, same simulated sensor: the recommended session's recording supplies poses.
    // A quiet sensor (4 counts): this checks that --poses feeds the fit, not the noise.
    const std::string one = simulate("one", {"--seed", "6", "--plan", "one-rail", "--noise", "4",
                                             "--operator", "plan", "--placement-error", "0.1"});
    const std::string rec = simulate(
        "rec", {"--seed", "6", "--noise", "4", "--operator", "plan", "--placement-error", "0.1"});
    const CliResult without =
        runCli({"fit", one + "/session.json", "--joint", "--model", "linear"});
    EXPECT_EQ(without.exitCode, 3) << without.out << without.err;
    EXPECT_TRUE(contains(without.out, "NOT DETERMINED")) << without.out;
    EXPECT_TRUE(contains(without.err, "a prior of 0.1° assumed")) << without.err;
    // The poses determine the model, but this sensor is quadratic (0.5 % nonlinearity) and the
    // model asked for is linear: against 107 poses known to 4 counts the misfit is χ²/dof ≈ 5e3,
    // and the fit is refused unless forced (the linear-truth case below is accepted).
    const std::vector<std::string> args{"fit",
                                        one + "/session.json",
                                        "--joint",
                                        "--model",
                                        "linear",
                                        "--poses",
                                        rec + "/samples.csv",
                                        "--poses-init-static",
                                        "2.5",
                                        "-o",
                                        one + "/c.json"};
    const CliResult refused = runCli(args);
    EXPECT_EQ(refused.exitCode, 3) << refused.out << refused.err;
    std::vector<std::string> forced = args;
    forced.push_back("--force");
    const CliResult with = runCli(forced);
    ASSERT_EQ(with.exitCode, 0) << with.out << with.err;
    EXPECT_TRUE(contains(with.err, "static poses found")) << with.err;
    EXPECT_GT(readJson(one + "/c.json")["fit"].toObject()["poses"].toInt(), 20);

    // The same with a linear sensor: the linear model describes it, and the poses from the other
    // recording agree with the one-placement session (χ²/dof near 1): exported.
    const std::string oneLinear =
        simulate("one-linear", {"--seed", "6", "--plan", "one-rail", "--noise", "4", "--operator",
                                "plan", "--placement-error", "0.1", "--linear-truth"});
    const std::string recLinear =
        simulate("rec-linear", {"--seed", "6", "--noise", "4", "--operator", "plan",
                                "--placement-error", "0.1", "--linear-truth"});
    const CliResult linear =
        runCli({"fit", oneLinear + "/session.json", "--joint", "--model", "linear", "--poses",
                recLinear + "/samples.csv", "--poses-init-static", "2.5", "--json", "-o",
                oneLinear + "/c.json"});
    ASSERT_EQ(linear.exitCode, 0) << linear.err;
    const QJsonObject fit = readJson(oneLinear + "/c.json")["fit"].toObject();
    EXPECT_GT(fit["poses"].toInt(), 20);
    EXPECT_LT(fit["chi2"].toDouble() / fit["dof"].toDouble(), 2.0) << linear.out;
}

TEST(CliJoint, NoiseModelFeedsFitJointAndStaticFit)
{
    // The noise model below (0.4 raw units/√Hz: 4 counts at 100 Hz) must describe the sensor:
    // on the default MPU-6050 it would be 16× too small, and the fit rightly refuses.
    const std::string dir = simulate("s", {"--seed", "7", "--linear-truth", "--noise", "4"});
    writeText(dir + "/noise.json", kWhiteNoise);
    for (const std::vector<std::string> &mode :
         {std::vector<std::string>{}, std::vector<std::string>{"--joint"}}) {
        // The simulated bench places to 0.3°: the joint fit is told so (its 0.1° default prior
        // is too tight for 36 static holds).
        std::vector<std::string> args{"fit",
                                      dir + "/session.json",
                                      "--model",
                                      "linear",
                                      "--noise",
                                      dir + "/noise.json",
                                      "-o",
                                      dir + "/c.json",
                                      "--fixture-precision",
                                      "0.3"};
        args.insert(args.end(), mode.begin(), mode.end());
        const CliResult r = runCli(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(contains(r.out, "Allan noise model")) << r.out;
        const QJsonObject nm =
            readJson(dir + "/c.json")["fit"].toObject()["noise_model"].toObject();
        EXPECT_DOUBLE_EQ(nm["white_noise_density"].toArray()[1].toDouble(), 0.4);
    }
    // The chain a user runs: accelcal noise on a rest, then static-fit with it.
    const CliResult n = runCli({"noise", dir + "/samples.csv", "--end", "2.5", "--json"});
    ASSERT_EQ(n.exitCode, 0) << n.err;
    writeText(dir + "/measured.json", n.out);
    const CliResult sf =
        runCli({"static-fit", dir + "/samples.csv", "--init-static", "2.5", "--model", "linear",
                "--noise", dir + "/measured.json", "-o", dir + "/s.json"});
    ASSERT_EQ(sf.exitCode, 0) << sf.out << sf.err;
    EXPECT_TRUE(contains(sf.out, "chi2/dof against the noise model")) << sf.out;
    EXPECT_TRUE(readJson(dir + "/s.json")["fit"].toObject().contains("noise_model"));
}

TEST(CliJoint, BadInputIsRefusedClearly)
{
    const std::string dir = simulate("s", {"--seed", "8", "--plan", "faces"});
    const std::string session = dir + "/session.json";
    writeText(dir + "/garbage.csv", "t,ex,ey,ez\n0,1,2,3\n0.01,1,2\n\x01\x02garbage\n");
    writeText(dir + "/torn.json", R"({"format": "accelcal-noise", "version": 1, "units": )");
    writeText(dir + "/units.json", R"({"format": "accelcal-noise", "version": 1,
      "units": "m/s^2", "white_noise_density": [1, 1, 1], "bias_instability": [0, 0, 0]})");
    writeText(dir + "/negative.json", R"({"format": "accelcal-noise", "version": 1,
      "units": "raw units", "white_noise_density": [1, -1, 1], "bias_instability": [0, 0, 0]})");
    writeText(dir + "/short.json", R"({"format": "accelcal-noise", "version": 1,
      "units": "raw units", "white_noise_density": [1, 1], "bias_instability": [0, 0, 0]})");
    writeText(dir + "/other.json", R"({"format": "accelcal-session", "version": 1})");
    struct Case
    {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"--joint", "--fixture-precision", "-1"},
         "--fixture-precision '-1' must be a number above 0 and below 10"},
        {{"--joint", "--fixture-precision", "0"},
         "--fixture-precision '0' must be a number above 0 and below 10"},
        {{"--joint", "--fixture-precision", "nan"},
         "--fixture-precision 'nan' must be a number above 0 and below 10"},
        {{"--joint", "--fixture-precision", "1e300"},
         "--fixture-precision '1e300' must be a number above 0 and below 10"},
        {{"--joint", "--fixture-precision", "abc"}, "--fixture-precision 'abc' must be a number"},
        {{"--fixture-precision", "inf"},
         "--fixture-precision 'inf' must be a number from 0 to below 10"},
        {{"--poses", dir + "/samples.csv"}, "--poses needs --joint"},
        {{"--joint", "--poses", dir + "/missing.csv"}, "missing.csv: cannot open"},
        {{"--joint", "--poses", dir + "/garbage.csv"}, "garbage.csv:3"},
        {{"--joint", "--poses", dir + "/samples.csv", "--poses-init-static", "-2"},
         "--poses-init-static '-2' must be a number above 0"},
        {{"--joint", "--poses", dir + "/samples.csv", "--poses-init-static", "1e5"},
         "static detection"},
        {{"--noise", dir + "/missing.json"}, "missing.json"},
        {{"--noise", dir + "/torn.json"}, "torn.json"},
        {{"--noise", dir + "/units.json"}, "units: the estimators need the noise in raw units"},
        {{"--joint", "--noise", dir + "/negative.json"},
         "white_noise_density[1]: expected a positive number"},
        {{"--noise", dir + "/short.json"}, "white_noise_density: expected 3 numbers"},
        {{"--noise", dir + "/other.json"}, "unknown format 'accelcal-session'"},
    };
    for (const Case &c : cases) {
        std::vector<std::string> args{"fit", session};
        args.insert(args.end(), c.args.begin(), c.args.end());
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << c.message << " / " << r.err;
        EXPECT_TRUE(contains(r.err, "accelcal fit: ")) << r.err;
        EXPECT_TRUE(contains(r.err, c.message)) << c.message << " / " << r.err;
    }
    const CliResult sf = runCli({"static-fit", dir + "/samples.csv", "--init-static", "2.5",
                                 "--noise", dir + "/negative.json"});
    EXPECT_EQ(sf.exitCode, 2);
    EXPECT_TRUE(contains(sf.err, "white_noise_density[1]")) << sf.err;
}

} // namespace tst_cli_joint
