#include "core/io/samples_csv.h"
#include "support/cli_runner.h"
#include "support/coefficients_files.h"
#include "support/test_data.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <gtest/gtest.h>

#include <functional>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_noise_cli {

using namespace accelcal;

std::string whiteNoiseFile(std::size_t n, double sd)
{
    std::mt19937 rng(8);
    std::normal_distribution<double> g(0.0, sd);
    SampleSeries s;
    for (std::size_t i = 0; i < n; ++i)
        s.push(0.01 * static_cast<double>(i), Vec3(32768.0 + g(rng), g(rng), 4000.0 + g(rng)));
    const std::string path = test::scratchDir() + "/rest.csv";
    std::string error;
    EXPECT_TRUE(writeSamplesCsv(path, s, error)) << error;
    return path;
}

TEST(NoiseCli, JsonHoldsTheCurveAndTheNoiseTerms)
{
    const auto r = test::runCli({"noise", whiteNoiseFile(20000, 2.0), "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    EXPECT_EQ(o.value(QStringLiteral("format")).toString(), QStringLiteral("accelcal-noise"));
    EXPECT_NEAR(o.value(QStringLiteral("sample_period_s")).toDouble(), 0.01, 1e-9);
    const QJsonArray n = o.value(QStringLiteral("white_noise_density")).toArray();
    ASSERT_EQ(n.size(), 3);
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(n.at(a).toDouble(), 0.2, 0.01); // σ·sqrt(τ0)
    const QJsonArray tau = o.value(QStringLiteral("tau_s")).toArray();
    EXPECT_EQ(
        tau.size(),
        o.value(QStringLiteral("adev")).toObject().value(QStringLiteral("x")).toArray().size());
}

TEST(NoiseCli, TableOnTheXsensRest)
{
    ASSERT_TRUE(test::dataFileReadable(test::xsensFile()));
    const auto r = test::runCli({"noise", test::xsensFile(), "--end", "50"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("white-noise density [raw units/sqrt(Hz)]"), std::string::npos);
    EXPECT_NE(r.out.find("bias instability"), std::string::npos);
}

TEST(NoiseCli, BadInputIsRefusedClearly)
{
    const std::string f = whiteNoiseFile(100, 1.0);
    struct Case
    {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"noise"}, "expected one SAMPLES file"},
        {{"noise", test::scratchDir() + "/none.csv"}, "none.csv"},
        {{"noise", f, "--begin", "x"}, "--begin: expected a time"},
        {{"noise", f, "--begin", "5", "--end", "1"}, "--begin must be before --end"},
        {{"noise", f, "--begin", "0.5", "--end", "0.53"}, "only 4 samples"},
        {{"noise", f, "--coefficients", f}, "rest.csv"},
    };
    for (const Case &c : cases) {
        const auto r = test::runCli(c.args);
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_NE(r.err.find("accelcal noise: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.message << " / " << r.err;
    }
}

/// `n` samples at 100 Hz, each axis from `axis(i, a)`.
std::string seriesFile(const std::string &name, std::size_t n,
                       const std::function<double(std::size_t, int)> &axis)
{
    SampleSeries s;
    for (std::size_t i = 0; i < n; ++i)
        s.push(0.01 * static_cast<double>(i), Vec3(axis(i, 0), axis(i, 1), axis(i, 2)));
    const std::string path = test::scratchDir() + "/" + name;
    std::string error;
    EXPECT_TRUE(writeSamplesCsv(path, s, error)) << error;
    return path;
}

TEST(NoiseCli, NoNoiseToMeasureIsRefusedNotPrintedAsZeroOrNull)
{
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0.0, 2.0);
    const std::vector<std::pair<std::string, std::string>> cases = {
        // A stuck sensor: every axis constant.
        {seriesFile("stuck.csv", 2000, [](std::size_t, int a) { return 100.0 * (a + 1); }),
         "axis x does not vary (every sample is 100): there is no noise to measure"},
        // One saturated axis among noisy ones.
        {seriesFile("saturated.csv", 2000,
                    [&](std::size_t, int a) { return a == 2 ? 32767.0 : g(rng); }),
         "axis z does not vary (every sample is 32767): there is no noise to measure"},
    };
    for (const auto &[file, message] : cases) {
        for (const bool json : {false, true}) {
            std::vector<std::string> args = {"noise", file};
            if (json)
                args.push_back("--json");
            const auto r = test::runCli(args);
            EXPECT_EQ(r.exitCode, 2) << file << r.out;
            EXPECT_NE(r.err.find("accelcal noise: " + file + ": " + message), std::string::npos)
                << r.err;
            EXPECT_EQ(r.out, "") << file;
        }
    }
}

TEST(NoiseCli, CalibratedValuesThatOverflowAreRefusedNotPrintedAsNull)
{
    // Coefficients absurd for this sensor: the calibrated samples overflow to inf, and the
    // Allan deviation of inf is NaN, which QJsonDocument writes as null.
    const std::string dir = test::scratchDir();
    const std::string coefficients = test::writeOverflowingCoefficients(dir + "/c.json");
    const std::string file = whiteNoiseFile(2000, 2.0);
    for (const bool json : {false, true}) {
        std::vector<std::string> args = {"noise", file, "--coefficients", coefficients};
        if (json)
            args.push_back("--json");
        const auto r = test::runCli(args);
        EXPECT_EQ(r.exitCode, 2) << r.out;
        EXPECT_EQ(r.out, "");
        EXPECT_NE(r.err.find("accelcal noise: " + coefficients + ": T: T's scale"),
                  std::string::npos)
            << r.err;
    }
}

} // namespace tst_noise_cli
