// The thermal path a user runs (docs/physics.md §8): `simulate --soak` → `fit` → `thermal-fit` →
// `apply` and `export-c`, checked against the simulator's truth; the refusals and the
// temperature-range warnings.
#include "adapters/formats/coefficients_json.h"
#include "core/io/samples_csv.h"
#include "core/model/constants.h"
#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_thermal_cli {

using namespace accelcal;
using namespace accelcal::test;

int shell(const std::string &cmd)
{
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

/// Simulates seed's session and soak into dir, fits the session (c.json) and the soak (ct.json).
void simulateAndFit(const std::string &dir, const std::string &soak, const std::string &seed)
{
    CliResult r = runCli({"simulate", "--out", dir, "--seed", seed, "--soak", soak});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runCli({"fit", dir + "/session.json", "-o", dir + "/c.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("temperature 25.0–25.0 °C (mean 25.0 °C) over the rests used"),
              std::string::npos)
        << r.out;
}

/// Mean of column `axis` of a `t,fx,fy,fz[,temp_c]` file over each block of n samples.
std::vector<double> blockMeans(const std::string &path, int axis, std::size_t n)
{
    const SampleSeries s = readSamplesCsv(path, kCalibratedColumns).samples;
    std::vector<double> out;
    for (std::size_t i = 0; i + n <= s.size(); i += n) {
        double sum = 0.0;
        for (std::size_t k = i; k < i + n; ++k)
            sum += s.e[k][axis];
        out.push_back(sum / static_cast<double>(n));
    }
    return out;
}

double spread(const std::vector<double> &v)
{
    return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}

TEST(ThermalCli, SoakThroughThermalFitAndApplyReproducesTheTruth)
{
    const std::string dir = scratchDir();
    simulateAndFit(dir, "15:45", "3");
    const CliResult r =
        runCli({"thermal-fit", dir + "/c.json", dir + "/soak.csv", "-o", dir + "/ct.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("reference temperature 25.00 °C"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("(chosen)"), std::string::npos) << r.out;
    const CoefficientsFile fitted = readCoefficientsFile(QString::fromStdString(dir + "/ct.json"));
    const CoefficientsFile truth =
        readCoefficientsFile(QString::fromStdString(dir + "/truth.json"));
    ASSERT_TRUE(fitted.thermal && truth.thermal);
    ASSERT_GE(fitted.thermal->order(), 2);
    EXPECT_NEAR(fitted.thermal->refC, 25.0, 1e-9);
    EXPECT_NEAR(fitted.thermal->minC, 15.0, 0.5);
    EXPECT_NEAR(fitted.thermal->maxC, truth.thermal->maxC, 0.5);
    // One pose, z up: each axis shows d1 + s·f there (f the calibrated gravity of the pose).
    const Vec3 f = fitted.calibrate(readSamplesCsv(dir + "/soak.csv").samples.e[0], 25.0);
    for (int a = 0; a < 3; ++a) {
        const double d1 = truth.thermal->offset(a, 0) + truth.thermal->sensitivity(a, 0) * f[a];
        const double d2 = truth.thermal->offset(a, 1);
        EXPECT_NEAR(fitted.thermal->offset(a, 0), d1, 4.0 * fitted.thermal->offsetSigma(a, 0))
            << "axis " << a;
        EXPECT_NEAR(fitted.thermal->offset(a, 1), d2, 4.0 * fitted.thermal->offsetSigma(a, 1))
            << "axis " << a;
    }
    // apply: compensated, the still part's 10 s means stay within the noise of a block mean;
    // uncompensated they wander by the drift, and the range warning names the samples.
    CliResult a = runCli({"apply", dir + "/ct.json", dir + "/soak.csv", "-o", dir + "/fc.csv"});
    ASSERT_EQ(a.exitCode, 0) << a.err;
    EXPECT_EQ(a.err.find("warning"), std::string::npos) << a.err;
    EXPECT_EQ(readText(dir + "/fc.csv").substr(0, 18), "t,fx,fy,fz,temp_c\n");
    a = runCli({"apply", dir + "/c.json", dir + "/soak.csv", "-o", dir + "/f0.csv"});
    ASSERT_EQ(a.exitCode, 0) << a.err;
    EXPECT_NE(a.err.find("outside the 25.0–25.0 °C the calibration holds over by more than 5 °C"),
              std::string::npos)
        << a.err;
    double worstBefore = 0.0, worstAfter = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
        worstAfter = std::max(worstAfter, spread(blockMeans(dir + "/fc.csv", axis, 1000)));
        worstBefore = std::max(worstBefore, spread(blockMeans(dir + "/f0.csv", axis, 1000)));
    }
    std::printf("10 s means over the soak, largest spread of an axis: %.3f mg uncompensated, "
                "%.3f mg compensated\n",
                1e3 * worstBefore / kStandardGravity, 1e3 * worstAfter / kStandardGravity);
    // A block mean's noise is 4 mg/√1000 = 0.13 mg: 240 of them span about 0.7 mg.
    EXPECT_LT(worstAfter, 1.2e-3 * kStandardGravity);
    EXPECT_GT(worstBefore, 2.0 * worstAfter);
}

TEST(ThermalCli, HeaderWithTemperatureArgumentMatchesApplyAndClamps)
{
    const std::string dir = scratchDir();
    simulateAndFit(dir, "15:45", "5");
    ASSERT_EQ(runCli({"thermal-fit", dir + "/c.json", dir + "/soak.csv", "-o", dir + "/ct.json"})
                  .exitCode,
              0);
    // Samples at temperatures inside, below and above the fitted range (clamped there).
    const SampleSeries soak = readSamplesCsv(dir + "/soak.csv").samples;
    SampleSeries probe;
    const double temps[] = {-20.0, 5.0, 15.5, 20.0, 25.0, 31.25, 40.0, 44.0, 60.0, 85.0};
    // The same raw output at −20 and 5 °C (both below the range), and at 44, 60 and 85 °C.
    const std::size_t rawOf[] = {0, 0, 2, 3, 4, 5, 6, 7, 7, 7};
    for (std::size_t i = 0; i < 10; ++i)
        probe.push(0.01 * static_cast<double>(i), soak.e[rawOf[i] * 1000], temps[i]);
    std::string error;
    ASSERT_TRUE(writeSamplesCsv(dir + "/probe.csv", probe, error)) << error;
    CliResult r = runCli({"apply", dir + "/ct.json", dir + "/probe.csv", "-o", dir + "/pf.csv"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("4 of 10 samples"), std::string::npos) << r.err; // −20, 5, 60, 85
    EXPECT_NE(r.err.find("clamped"), std::string::npos) << r.err;
    const SampleSeries applied = readSamplesCsv(dir + "/pf.csv", kCalibratedColumns).samples;
    r = runCli({"export-c", dir + "/ct.json", "-o", dir + "/cal.h"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string header = readText(dir + "/cal.h");
    EXPECT_NE(header.find("#define ACCELCAL_THERMAL 1"), std::string::npos);
    EXPECT_NE(header.find("ACCELCAL_REAL temp_c, ACCELCAL_REAL f[3]"), std::string::npos);
    std::ostringstream c;
    c << "#include <stdio.h>\n#include \"cal.h\"\nint main(void)\n{\n"
      << "    static const double raw[][4] = {\n";
    for (std::size_t i = 0; i < probe.size(); ++i)
        c << "        {" << probe.e[i].x() << ", " << probe.e[i].y() << ", " << probe.e[i].z()
          << ", " << probe.temp[i] << "},\n";
    c << "    };\n    double f[3];\n    unsigned k;\n"
      << "    for (k = 0; k < sizeof raw / sizeof raw[0]; ++k) {\n"
      << "        accelcal_apply(raw[k], raw[k][3], f);\n"
      << "        printf(\"%.17g %.17g %.17g %d\\n\", f[0], f[1], f[2], "
         "accelcal_temperature_ok(raw[k][3]));\n"
      << "    }\n    return 0;\n}\n";
    writeText(dir + "/main.c", c.str());
    ASSERT_EQ(shell("cc -std=c99 -pedantic -Wall -Wextra -Werror -Wshadow -I'" + dir + "' -o '" +
                    dir + "/main' '" + dir + "/main.c' -lm 2>'" + dir + "/cc.log'"),
              0)
        << readText(dir + "/cc.log");
    ASSERT_EQ(shell("'" + dir + "/main' > '" + dir + "/main.out'"), 0);
    std::istringstream in(readText(dir + "/main.out"));
    for (std::size_t i = 0; i < probe.size(); ++i) {
        Vec3 f;
        int ok = -1;
        ASSERT_TRUE(in >> f.x() >> f.y() >> f.z() >> ok) << "line " << i;
        EXPECT_LE((f - applied.e[i]).cwiseAbs().maxCoeff(), 1e-12 * kStandardGravity)
            << "at " << temps[i] << " °C: C " << f.transpose() << ", apply "
            << applied.e[i].transpose();
        const bool inside = temps[i] >= 15.0 - 5.0 && temps[i] <= 44.5 + 5.0;
        EXPECT_EQ(ok, inside ? 1 : 0) << temps[i];
    }
    // Clamped: beyond either end as at that end, and not extrapolated.
    EXPECT_EQ(applied.e[0], applied.e[1]);
    EXPECT_EQ(applied.e[8], applied.e[9]);
    EXPECT_NE(applied.e[7], applied.e[8]);
}

TEST(ThermalCli, NarrowSwingAndMissingTemperatureAreRefusedAndNothingIsWritten)
{
    const std::string dir = scratchDir();
    simulateAndFit(dir, "24:26", "7");
    CliResult r =
        runCli({"thermal-fit", dir + "/c.json", dir + "/soak.csv", "-o", dir + "/ct.json"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("covers only"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing was written"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/ct.json"));
    // A soak without temp_c.
    writeText(dir + "/plain.csv", "t,ex,ey,ez\n0,1,2,16384\n0.01,1,2,16384\n");
    r = runCli({"thermal-fit", dir + "/c.json", dir + "/plain.csv", "-o", dir + "/ct.json"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("no temperature (no temp_c column)"), std::string::npos) << r.err;
    // Impossible temperatures in the file are refused by the reader, naming line and column.
    writeText(dir + "/hot.csv", "t,ex,ey,ez,temp_c\n0,1,2,16384,25\n0.01,1,2,16384,900\n");
    r = runCli({"thermal-fit", dir + "/c.json", dir + "/hot.csv", "-o", dir + "/ct.json"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("hot.csv:3: column temp_c: 900 °C is outside"), std::string::npos)
        << r.err;
    // Bad options.
    for (const char *soak : {"15:x", "900:20", "15", "15:45:600"}) {
        r = runCli({"simulate", "--out", dir + "/bad", "--soak", soak});
        EXPECT_EQ(r.exitCode, 2) << soak;
        EXPECT_NE(r.err.find("--soak: expected FROM:TO in °C such as 15:45"), std::string::npos)
            << r.err;
    }
    r = runCli({"simulate", "--out", dir + "/bad", "--soak-poses", "6"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("need --soak FROM:TO"), std::string::npos) << r.err;
    r = runCli({"thermal-fit", dir + "/c.json", dir + "/soak.csv", "-o", dir + "/ct.json",
                "--order", "4"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/ct.json"));
}

TEST(ThermalCli, AReferenceOrASoakOutsideWhatWasMeasuredIsRefused)
{
    // The drift is pinned to zero at the reference: at -40 °C, 60 °C below a 20–45 °C soak, the
    // result moved the 25 °C output by up to 29 mg, with exit 0 and no warning.
    const std::string dir = scratchDir();
    simulateAndFit(dir, "20:45", "5");
    CliResult r = runCli({"thermal-fit", dir + "/c.json", dir + "/soak.csv", "-o", dir + "/ct.json",
                          "--reference", "-40"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("the reference temperature -40.0 °C is outside the soak's"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/ct.json"));
    // Within the soak it is fitted.
    r = runCli({"thermal-fit", dir + "/c.json", dir + "/soak.csv", "-o", dir + "/ct.json",
                "--reference", "30"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    // A soak no supported part operates at (the MPU-6050's datasheet: −40…85 °C).
    for (const char *soak : {"120:145", "-60:-35"}) {
        const std::string hot = dir + "/" + soak;
        r = runCli({"simulate", "--out", hot, "--seed", "5", "--soak", soak});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        r = runCli({"thermal-fit", dir + "/c.json", hot + "/soak.csv", "-o", hot + "/ct.json",
                    "--reference", soak[0] == '-' ? "-50" : "130"});
        EXPECT_EQ(r.exitCode, 3) << soak << r.err;
        EXPECT_NE(r.err.find("is outside -40…125 °C, the widest operating range"),
                  std::string::npos)
            << r.err;
        EXPECT_FALSE(std::filesystem::exists(hot + "/ct.json"));
    }
}

} // namespace tst_thermal_cli
