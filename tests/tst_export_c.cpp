// accelcal export-c: the header compiles with the system C compiler (cc) as C99 with warnings as
// errors, and its function reproduces SensorModel::apply on raw vectors, in double and float,
// for quadratic and linear models, with two prefixes in one program; bad input is refused.
#include "adapters/formats/coefficients_json.h"
#include "core/firmware/c_header.h"
#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_export_c {

using namespace accelcal;
using namespace accelcal::test;

/// A plausible MPU6050-like calibration (16384 counts per g) with every term non-zero.
SensorModel trueModel(ModelKind kind, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    Mat3 T, A, S;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            T(r, c) = (r == c ? 9.80665 / 16384.0 : 0.0) * (1.0 + 0.02 * n(rng)) + 3e-6 * n(rng);
            A(r, c) = 4e-11 * n(rng);
            S(r, c) = 4e-11 * n(rng);
        }
    const Vec3 b(0.1 * n(rng), 0.1 * n(rng), 0.1 * n(rng));
    if (kind == ModelKind::Linear)
        A = S = Mat3::Zero();
    return SensorModel::fromBlocks(kind, T, A, S, b);
}

std::vector<Vec3> rawVectors()
{
    return {Vec3(0, 0, 16384),          Vec3(-16000, 250, -900), Vec3(11585, -11585, 3),
            Vec3(32767, -32768, 32767), Vec3(0, 0, 0),           Vec3(-1.5, 2.25, 1e-3)};
}

std::string writeCoefficients(const SensorModel &m, const std::string &name,
                              const QString &sensorId = QStringLiteral("MPU6050-0042"),
                              const QString &forced = {})
{
    CoefficientsFile c;
    c.forced = forced;
    c.sensorId = sensorId;
    c.units = QStringLiteral("counts");
    c.model = m;
    c.createdUtc = QStringLiteral("2026-12-12T10:00:00Z");
    c.software = QStringLiteral("accelcal 0.1.0");
    const std::string path = scratchDir() + "/" + name;
    QString error;
    EXPECT_TRUE(writeCoefficientsFile(QString::fromStdString(path), c, error))
        << error.toStdString();
    return path;
}

int shell(const std::string &cmd)
{
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

/// A C program including `headers` (with `real` as the precision) that prints `<prefix>_apply`
/// of every raw vector, one "fx fy fz" line each; compiled with cc and run. Returns its stdout.
std::string compileAndRun(const std::vector<std::pair<std::string, std::string>> &headers,
                          const std::string &real, const std::string &tag,
                          const std::string &compiler = "cc -std=c99")
{
    const std::string dir = scratchDir();
    std::ostringstream c;
    c << "#include <stdio.h>\n";
    for (const auto &[header, prefix] : headers) {
        std::string upper = prefix;
        for (char &ch : upper)
            ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        c << "#define " << upper << "_REAL " << real << "\n#include \"" << header << "\"\n";
    }
    c << "int main(void)\n{\n    static const " << real << " raw[][3] = {\n";
    for (const Vec3 &e : rawVectors())
        c << "        {" << e.x() << ", " << e.y() << ", " << e.z() << "},\n";
    c << "    };\n    " << real << " f[3];\n    unsigned k;\n";
    c << "    for (k = 0; k < sizeof raw / sizeof raw[0]; ++k) {\n";
    for (const auto &[header, prefix] : headers)
        c << "        " << prefix << "_apply(raw[k], f);\n"
          << "        printf(\"%.17g %.17g %.17g\\n\", (double)f[0], (double)f[1], "
             "(double)f[2]);\n";
    c << "    }\n    return 0;\n}\n";
    const std::string src = dir + "/" + tag + ".c", exe = dir + "/" + tag, out = exe + ".out";
    writeText(src, c.str());
    const std::string flags = " -pedantic -Wall -Wextra -Werror -Wshadow -Wcast-qual";
    EXPECT_EQ(shell(compiler + flags + " -I'" + dir + "' -o '" + exe + "' '" + src + "' -lm 2>'" +
                    exe + ".log'"),
              0)
        << readText(exe + ".log");
    EXPECT_EQ(shell("'" + exe + "' >'" + out + "'"), 0);
    return readText(out);
}

/// Checks the program's lines against SensorModel::apply, `models[j]` for the j-th header.
void expectMatches(const std::string &output, const std::vector<SensorModel> &models, double relTol)
{
    std::istringstream in(output);
    const auto raw = rawVectors();
    for (std::size_t k = 0; k < raw.size(); ++k)
        for (const SensorModel &m : models) {
            Vec3 f;
            ASSERT_TRUE(in >> f.x() >> f.y() >> f.z()) << "line " << k << " of\n" << output;
            const Vec3 expected = m.apply(raw[k]);
            const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
            EXPECT_LE((f - expected).cwiseAbs().maxCoeff(), relTol * scale)
                << "raw " << raw[k].transpose() << ": C " << f.transpose() << ", C++ "
                << expected.transpose();
        }
    std::string rest;
    EXPECT_FALSE(in >> rest) << "unexpected extra output: " << rest;
}

TEST(ExportC, QuadraticHeaderMatchesSensorModelInDoubleAndFloat)
{
    const SensorModel m = trueModel(ModelKind::Quadratic, 7);
    const std::string coeffs = writeCoefficients(m, "C.json");
    const CliResult r = runCli({"export-c", coeffs, "-o", scratchDir() + "/coeffs.h"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string header = readText(scratchDir() + "/coeffs.h");
    EXPECT_NE(header.find("#define ACCELCAL_MODEL_QUADRATIC 1"), std::string::npos);
    EXPECT_NE(header.find("accelcal_A[3][3]"), std::string::npos);
    EXPECT_NE(header.find("MPU6050-0042"), std::string::npos);
    // 17 significant digits: double arithmetic in the same order agrees to rounding.
    expectMatches(compileAndRun({{"coeffs.h", "accelcal"}}, "double", "dbl"), {m}, 1e-13);
    // float: 24-bit mantissa, the E² terms reach 1e9 counts², the sum ~10 m/s².
    expectMatches(compileAndRun({{"coeffs.h", "accelcal"}}, "float", "flt"), {m}, 2e-6);
    // Arduino and other firmware builds compile it as C++.
    expectMatches(
        compileAndRun({{"coeffs.h", "accelcal"}}, "float", "cxx", "c++ -x c++ -std=c++11"), {m},
        2e-6);
}

TEST(ExportC, LinearHeaderLeavesOutAAndS)
{
    const SensorModel m = trueModel(ModelKind::Linear, 8);
    const CliResult r = runCli({"export-c", writeCoefficients(m, "L.json")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("#define ACCELCAL_MODEL_QUADRATIC 0"), std::string::npos);
    EXPECT_EQ(r.out.find("accelcal_A"), std::string::npos);
    EXPECT_EQ(r.out.find("e12"), std::string::npos);
    writeText(scratchDir() + "/linear.h", r.out);
    expectMatches(compileAndRun({{"linear.h", "accelcal"}}, "double", "lin"), {m}, 1e-13);
}

TEST(ExportC, TwoSensorsWithTheirOwnPrefixesInOneProgram)
{
    const SensorModel a = trueModel(ModelKind::Quadratic, 9);
    const SensorModel b = trueModel(ModelKind::Linear, 10);
    ASSERT_EQ(runCli({"export-c", writeCoefficients(a, "a.json"), "--prefix", "imu0", "-o",
                      scratchDir() + "/imu0.h"})
                  .exitCode,
              0);
    ASSERT_EQ(runCli({"export-c", writeCoefficients(b, "b.json"), "--prefix", "Imu_1", "-o",
                      scratchDir() + "/imu1.h"})
                  .exitCode,
              0);
    expectMatches(compileAndRun({{"imu0.h", "imu0"}, {"imu1.h", "Imu_1"}}, "double", "two"), {a, b},
                  1e-13);
}

TEST(ExportC, HostileSensorIdCannotBreakTheComment)
{
    const SensorModel m = trueModel(ModelKind::Linear, 11);
    const std::string coeffs =
        writeCoefficients(m, "h.json", QStringLiteral("x */ #error boom /* \n#error line\tü"));
    ASSERT_EQ(runCli({"export-c", coeffs, "-o", scratchDir() + "/h.h"}).exitCode, 0);
    const std::string header = readText(scratchDir() + "/h.h");
    const std::string firstComment = header.substr(0, header.find("*/") + 2);
    EXPECT_EQ(firstComment.find("/*", 2), std::string::npos) << firstComment;
    EXPECT_NE(firstComment.find("x *_ #error boom /_ ?#error line??"), std::string::npos)
        << firstComment;
    expectMatches(compileAndRun({{"h.h", "accelcal"}}, "double", "hostile"), {m}, 1e-13);
}

TEST(ExportC, AForcedCalibrationIsRefusedUnlessForcedAndThenTheHeaderSaysSo)
{
    const SensorModel m = trueModel(ModelKind::Linear, 12);
    const std::string dir = scratchDir();
    // As `fit --force` writes it; the reason may hold anything, even "*/".
    const std::string coeffs = writeCoefficients(
        m, "F.json", QStringLiteral("MPU6050-0042"),
        QString::fromUtf8("χ²/dof 1e6 */ #error boom; What to do: redo trials s3, d7"));
    CliResult r = runCli({"export-c", coeffs, "-o", dir + "/f.h"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("accelcal export-c: refused: not a valid calibration: F.json was "
                         "exported with --force although"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("redo trials s3, d7"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/f.h"));
    r = runCli({"export-c", coeffs});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;

    r = runCli({"export-c", coeffs, "--force", "-o", dir + "/f.h"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning: NOT A VALID CALIBRATION"), std::string::npos) << r.err;
    const std::string header = readText(dir + "/f.h");
    const std::string first = header.substr(0, header.find('\n'));
    EXPECT_EQ(first.rfind("/* NOT A VALID CALIBRATION: exported with --force although", 0), 0u)
        << first;
    EXPECT_EQ(first.substr(first.size() - 2), "*/") << first;
    EXPECT_EQ(first.find("*/"), first.size() - 2) << first; // the reason cannot end it early
    EXPECT_NE(first.find("redo trials s3, d7"), std::string::npos) << first;
    EXPECT_NE(first.find("although chi^2/dof 1e6 *_ #error boom"), std::string::npos) << first;
    EXPECT_NE(header.find("\n#define ACCELCAL_CALIBRATION_NOT_VALID 1\n"), std::string::npos);
    EXPECT_EQ(header.find("#warning"), std::string::npos);
    // It still compiles warning-free and applies the coefficients...
    writeText(scratchDir() + "/forced.h", header);
    expectMatches(compileAndRun({{"forced.h", "accelcal"}}, "double", "forced"), {m}, 1e-13);
    // ...and firmware can refuse to build with it, while a valid header passes the same check.
    const std::string valid = writeCoefficients(m, "V.json");
    ASSERT_EQ(runCli({"export-c", valid, "-o", dir + "/valid.h"}).exitCode, 0);
    EXPECT_NE(readText(dir + "/valid.h").find("\n#define ACCELCAL_CALIBRATION_NOT_VALID 0\n"),
              std::string::npos);
    for (const auto &[h, compiles] : {std::pair<std::string, bool>{"forced.h", false},
                                      std::pair<std::string, bool>{"valid.h", true}}) {
        const std::string src = dir + "/assert_" + h + ".c";
        writeText(src, "#include \"" + h +
                           "\"\n_Static_assert(!ACCELCAL_CALIBRATION_NOT_VALID, \"not valid\");\n"
                           "int main(void) { return 0; }\n");
        EXPECT_EQ(shell("cc -std=c11 -Wall -Werror -I'" + dir + "' -o '" + src + ".exe' '" + src +
                        "' 2>'" + src + ".log'") == 0,
                  compiles)
            << h << ": " << readText(src + ".log");
    }
}

TEST(ExportC, PrefixValidation)
{
    EXPECT_TRUE(isCPrefix("accelcal"));
    EXPECT_TRUE(isCPrefix("imu_0"));
    EXPECT_FALSE(isCPrefix(""));
    EXPECT_FALSE(isCPrefix("0imu"));
    EXPECT_FALSE(isCPrefix("_imu"));
    EXPECT_FALSE(isCPrefix("imu-0"));
    EXPECT_FALSE(isCPrefix("imu 0"));
    EXPECT_FALSE(isCPrefix(std::string(41, 'a')));
}

TEST(ExportC, NumbersAreAlwaysFloatingPointLiterals)
{
    const SensorModel m = SensorModel::fromBlocks(ModelKind::Linear, Mat3::Identity(), Mat3::Zero(),
                                                  Mat3::Zero(), Vec3(-0.0, 2.0, 1e300));
    CHeaderInfo info;
    const std::string h = cHeader(m, info);
    EXPECT_NE(h.find("{1.0, 0.0, 0.0}"), std::string::npos) << h;
    EXPECT_NE(h.find("_b[3] = {-0.0, 2.0, 1.0000000000000001e+300}"), std::string::npos) << h;
}

TEST(ExportC, BadInputIsRefusedWithTheReason)
{
    const std::string dir = scratchDir();
    CliResult r = runCli({"export-c"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("accelcal export-c: expected one C.json"), std::string::npos) << r.err;

    r = runCli({"export-c", dir + "/missing.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;

    writeText(dir + "/torn.json",
              "{\"format\": \"accelcal-coefficients\", \"version\": 1, \"T\": [[");
    r = runCli({"export-c", dir + "/torn.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("torn.json:1:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("malformed JSON"), std::string::npos) << r.err;

    writeText(dir + "/garbage.json", std::string("\x00\xff\xfe garbage", 11));
    r = runCli({"export-c", dir + "/garbage.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("garbage.json"), std::string::npos) << r.err;

    const std::string good = writeCoefficients(trueModel(ModelKind::Linear, 1), "good.json");
    r = runCli({"export-c", good, "--prefix", "9lives"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--prefix '9lives' is not a C identifier"), std::string::npos) << r.err;

    r = runCli({"export-c", good, "-o", dir + "/no/such/folder/c.h"});
    EXPECT_EQ(r.exitCode, 2); // the user named a folder that does not exist
    EXPECT_NE(r.err.find("no/such/folder/c.h"), std::string::npos) << r.err;

    r = runCli({"export-c", good, "--bogus"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
}

} // namespace tst_export_c
