// accelcal export --to TARGET, run as a user runs it: for each target the numbers written are
// checked by applying that target's own documented correction (written out here, from its
// project's code, not from core/export) to the raw output of known orientations and comparing
// with the true specific force; a calibration with cross-axis terms is refused unless --force; a
// forced coefficients file, and bad input, are refused as the other verbs refuse them.
#include "adapters/formats/coefficients_json.h"
#include "core/model/constants.h"
#include "support/cli_runner.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_export_targets {

using namespace accelcal;
using namespace accelcal::test;

constexpr double kG = kStandardGravity; // the firmwares' 1 g (GRAVITY_MSS, CONSTANTS_ONE_G)
constexpr double kNominal = 16384.0;    // raw counts per g of the simulated part
const double kNoTemp = std::numeric_limits<double>::quiet_NaN(); // no temperature

/// The orientations checked: the six faces up and down, and tilted ones (unit vectors).
std::vector<Vec3> orientations()
{
    std::vector<Vec3> u = {Vec3::UnitX(),  -Vec3::UnitX(),    Vec3::UnitY(),
                           -Vec3::UnitY(), Vec3::UnitZ(),     -Vec3::UnitZ(),
                           Vec3(1, 1, 1),  Vec3(-1, 2, -0.5), Vec3(0.3, -1, 2)};
    for (Vec3 &v : u)
        v.normalize();
    return u;
}

/// A latitude-longitude grid of directions, for the worst case over orientations (not the
/// Fibonacci sphere the export uses).
std::vector<Vec3> gridDirections()
{
    std::vector<Vec3> u;
    for (int i = 0; i <= 60; ++i) {
        const double lat = -M_PI / 2 + M_PI * i / 60.0;
        for (int j = 0; j < 120; ++j) {
            const double lon = 2 * M_PI * j / 120.0;
            u.emplace_back(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                           std::sin(lat));
        }
    }
    return u;
}

/// The raw output E the true linear calibration maps to f: T·E + b = f.
Vec3 rawOf(const SensorModel &m, const Vec3 &f)
{
    return m.T().inverse() * (f - m.b());
}

/// fit.expanded_uncertainty records at 1 g: worst U `uMg` on each axis, k = 2, one sample's
/// noise `sampleSigma` (m/s²) on each axis; the axes' U differ a little (x, y, z: 1, 1.1, 1.2).
/// imucal's Ferraris JSON as imucal applies it (ferraris_calibration_info.py):
/// acc_out = inv(R_a) @ inv(K_a) @ (acc − b_a).
struct ImucalFile
{
    Mat3 k, r;   ///< K_a, R_a
    Vec3 b;      ///< b_a
    Mat3 accMat; ///< R_a⁻¹·K_a⁻¹
    Vec3 apply(const Vec3 &acc) const { return accMat * (acc - b); }
};

ImucalFile readImucal(const QJsonObject &o)
{
    const auto mat = [&](const char *key) {
        Mat3 x;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                x(i, j) = o[QLatin1String(key)].toArray()[i].toArray()[j].toDouble();
        return x;
    };
    ImucalFile f;
    f.k = mat("K_a");
    f.r = mat("R_a");
    for (int i = 0; i < 3; ++i)
        f.b[i] = o["b_a"].toArray()[i].toDouble();
    f.accMat = f.r.inverse() * f.k.inverse();
    return f;
}

QJsonArray uncertaintyRecords(double uMg, double sampleSigma)
{
    QJsonArray records;
    const char *axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        const double mg = uMg * (1.0 + 0.1 * i);
        records.append(
            QJsonObject{{QStringLiteral("range"), QStringLiteral("1g")},
                        {QStringLiteral("axis"), QLatin1String(axes[i])},
                        {QStringLiteral("coverage_factor"), 2.0},
                        {QStringLiteral("worst_mg"), mg},
                        {QStringLiteral("worst_mps2"), mg * 1e-3 * kG},
                        {QStringLiteral("sample_noise_sigma_mps2"), sampleSigma * (1.0 + i)}});
    }
    return records;
}

struct Coefficients
{
    Coefficients(const SensorModel &m) : model(m) {} // NOLINT: {model} reads as the model
    SensorModel model;
    std::optional<ThermalModel> thermal;
    double uMg = 1.0;       ///< the worst U it states (negative: none)
    QString forced;         ///< exported with --force
    QJsonObject noiseModel; ///< fit.noise_model, when not empty
};

std::string writeCoefficients(const Coefficients &in, const std::string &name)
{
    CoefficientsFile c;
    c.sensorId = QStringLiteral("TEST-0001");
    c.units = QStringLiteral("counts");
    c.model = in.model;
    c.thermal = in.thermal;
    c.forced = in.forced;
    c.createdUtc = QStringLiteral("2026-12-12T10:00:00Z");
    c.software = QStringLiteral("accelcal 0.1.0");
    if (in.uMg >= 0.0)
        c.fit[QStringLiteral("expanded_uncertainty")] = uncertaintyRecords(in.uMg, 0.01);
    if (!in.noiseModel.isEmpty())
        c.fit[QStringLiteral("noise_model")] = in.noiseModel;
    const std::string path = scratchDir() + "/" + name;
    QString error;
    EXPECT_TRUE(writeCoefficientsFile(QString::fromStdString(path), c, error))
        << error.toStdString();
    return path;
}

/// Pure offset + diagonal scale about the nominal: exactly what ArduPilot and PX4 carry.
SensorModel offsetAndScale()
{
    const Mat3 T = (kG / kNominal) * Vec3(1.012, 0.991, 1.004).asDiagonal().toDenseMatrix();
    return SensorModel::fromBlocks(ModelKind::Linear, T, Mat3::Zero(), Mat3::Zero(),
                                   Vec3(0.21, -0.35, 0.48));
}

/// The same with 6 mrad of cross-axis coupling: several mg an offset + scale model cannot carry.
SensorModel crossAxis()
{
    Mat3 T = offsetAndScale().T();
    T(0, 1) = 6e-3 * T(0, 0);
    T(1, 2) = -5e-3 * T(1, 1);
    T(2, 0) = 4e-3 * T(2, 2);
    return SensorModel::fromBlocks(ModelKind::Linear, T, Mat3::Zero(), Mat3::Zero(),
                                   offsetAndScale().b());
}

/// "NAME,VALUE" / "1 1 NAME VALUE TYPE" / "set NAME = VALUE" lines of a written file, by name.
std::map<std::string, double> parameters(const std::string &text)
{
    std::map<std::string, double> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        if (line.rfind("set ", 0) == 0) {
            const auto eq = line.find(" = ");
            out[line.substr(4, eq - 4)] = std::stod(line.substr(eq + 3));
            continue;
        }
        if (line.find('\t') != std::string::npos) { // QGC: vehicle, component, name, value, type
            std::istringstream f(line);
            std::string vehicle, component, name, value;
            std::getline(f, vehicle, '\t');
            std::getline(f, component, '\t');
            std::getline(f, name, '\t');
            std::getline(f, value, '\t');
            out[name] = std::stod(value);
            continue;
        }
        const auto comma = line.find(',');
        if (comma != std::string::npos)
            out[line.substr(0, comma)] = std::stod(line.substr(comma + 1));
    }
    return out;
}

Vec3 vec(const std::map<std::string, double> &p, const std::string &pre, const std::string &post,
         const char *axes = "XYZ")
{
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
        const std::string name = pre + axes[i] + post;
        EXPECT_EQ(p.count(name), 1u) << name;
        v[i] = p.count(name) ? p.at(name) : kNoTemp;
    }
    return v;
}

/// ArduPilot's correction (AP_InertialSensor_Backend::_rotate_and_correct_accel and
/// AP_InertialSensor_tempcal.cpp): accel = E·g/nominal, minus the temperature polynomial's
/// P(T − 35) − P(T_cal − 35) (coefficients 10⁶ × per °C^k), minus INS_ACCOFFS, times INS_ACCSCAL.
Vec3 ardupilotCorrect(const std::map<std::string, double> &p, const Vec3 &e, double tempC)
{
    Vec3 a = e * (kG / kNominal);
    if (p.count("INS_TCAL1_ENABLE") && p.at("INS_TCAL1_ENABLE") == 1.0) {
        const double lo = p.at("INS_TCAL1_TMIN"), hi = p.at("INS_TCAL1_TMAX");
        const auto poly = [&](double t) {
            const double u = std::min(std::max(t, lo), hi) - 35.0;
            Vec3 s = Vec3::Zero();
            for (int k = 1; k <= 3; ++k)
                s += vec(p, "INS_TCAL1_ACC" + std::to_string(k) + "_", "") * 1e-6 * std::pow(u, k);
            return s;
        };
        a -= poly(tempC) - poly(p.at("INS_ACC1_CALTEMP"));
    }
    return (a - vec(p, "INS_ACCOFFS_", "")).cwiseProduct(vec(p, "INS_ACCSCAL_", ""));
}

/// PX4's (sensor_calibration/Accelerometer.hpp Correct(), TemperatureCompensation.cpp):
/// (data − thermal − CAL_ACC0_OFF)⊙CAL_ACC0_SCALE, thermal = Σ X_k·dT^k, dT = clamp(T) − TREF.
Vec3 px4Correct(const std::map<std::string, double> &p, const Vec3 &e, double tempC)
{
    const Vec3 a = e * (kG / kNominal);
    Vec3 thermal = Vec3::Zero();
    if (p.count("TC_A_ENABLE") && p.at("TC_A_ENABLE") == 1.0) {
        const double dt =
            std::min(std::max(tempC, p.at("TC_A0_TMIN")), p.at("TC_A0_TMAX")) - p.at("TC_A0_TREF");
        for (int k = 0; k <= 3; ++k)
            thermal += vec(p, "TC_A0_X" + std::to_string(k) + "_", "", "012") * std::pow(dt, k);
    }
    Vec3 off, scale;
    for (int i = 0; i < 3; ++i) {
        off[i] = p.at(std::string("CAL_ACC0_") + "XYZ"[i] + "OFF");
        scale[i] = p.at(std::string("CAL_ACC0_") + "XYZ"[i] + "SCALE");
    }
    return (a - thermal - off).cwiseProduct(scale);
}

CliResult exportTo(const std::string &target, const std::string &coeffs, const std::string &out,
                   std::vector<std::string> extra = {})
{
    std::vector<std::string> args = {"export", "--to", target, coeffs, "-o", out};
    args.insert(args.end(), extra.begin(), extra.end());
    return runCli(args);
}

/// The printed residual, mg: "... leaves 3.4 mg (worst, 1 g) ...".
double printedResidualMg(const std::string &err)
{
    const auto at = err.find(" leaves ");
    EXPECT_NE(at, std::string::npos) << err;
    return at == std::string::npos ? kNoTemp : std::stod(err.substr(at + 8));
}

TEST(ExportTargets, ArduPilotOffsetAndScaleAreExactForAnOffsetAndScaleCalibration)
{
    const SensorModel m = offsetAndScale();
    const std::string c = writeCoefficients({m}, "c.json");
    const std::string out = scratchDir() + "/ap.param";
    const CliResult r = exportTo("ardupilot", c, out, {"--nominal-scale", "16384"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_LT(printedResidualMg(r.err), 0.01) << r.err;
    const auto p = parameters(readText(out));
    for (const Vec3 &u : orientations()) {
        const Vec3 f = kG * u;
        EXPECT_LT((ardupilotCorrect(p, rawOf(m, f), kNoTemp) - f).norm(), 1e-5) << u.transpose();
    }
    // The scale is ArduPilot's ratio (about 1), the offset in m/s² of the driver's output.
    EXPECT_NEAR(p.at("INS_ACCSCAL_X"), 1.012, 1e-6);
    EXPECT_NEAR(p.at("INS_ACCOFFS_X"), -0.21 / 1.012, 1e-6);
}

TEST(ExportTargets, Px4OffsetAndScaleAreExactAndTheDeviceIdIsWritten)
{
    const SensorModel m = offsetAndScale();
    const std::string c = writeCoefficients({m}, "c.json");
    const std::string out = scratchDir() + "/px4.params";
    const CliResult r =
        exportTo("px4", c, out, {"--nominal-scale", "16384", "--px4-device-id", "1310988"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto p = parameters(readText(out));
    EXPECT_EQ(p.at("CAL_ACC0_ID"), 1310988.0);
    for (const Vec3 &u : orientations()) {
        const Vec3 f = kG * u;
        EXPECT_LT((px4Correct(p, rawOf(m, f), kNoTemp) - f).norm(), 1e-5) << u.transpose();
    }
    // QGroundControl's line: vehicle 1, component 1, name, value, type 9 (float).
    EXPECT_NE(readText(out).find("1\t1\tCAL_ACC0_XSCALE\t"), std::string::npos);
}

/// An offset + scale calibration with a quadratic offset drift over 10…50 °C about 25 °C.
Coefficients withThermal()
{
    Coefficients c{offsetAndScale()};
    ThermalModel t;
    t.refC = 25.0;
    t.minC = 10.0;
    t.maxC = 50.0;
    t.offset.resize(3, 2);
    t.offset << 2e-3, 3e-5, -1.5e-3, -2e-5, 4e-3, 1e-5;
    t.offsetSigma = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, 2);
    c.thermal = t;
    return c;
}

/// The true specific force's raw output at temperature T (docs/physics.md §8: the model's
/// output is f + d(ΔT_c) when there is no sensitivity drift).
Vec3 rawAt(const Coefficients &c, const Vec3 &f, double tempC)
{
    const double dt = std::min(std::max(tempC, c.thermal->minC), c.thermal->maxC) - c.thermal->refC;
    const Vec3 d = c.thermal->offset.col(0) * dt + c.thermal->offset.col(1) * dt * dt;
    return rawOf(c.model, f + d);
}

TEST(ExportTargets, ArduPilotAndPx4CarryTheOffsetDriftOverTemperature)
{
    const Coefficients in = withThermal();
    const std::string c = writeCoefficients(in, "thermal.json");
    const std::string dir = scratchDir();
    ASSERT_EQ(exportTo("ardupilot", c, dir + "/ap.param", {"--nominal-scale", "16384"}).exitCode,
              0);
    ASSERT_EQ(exportTo("px4", c, dir + "/px4.params", {"--nominal-scale", "16384"}).exitCode, 0);
    const auto ap = parameters(readText(dir + "/ap.param"));
    const auto px4 = parameters(readText(dir + "/px4.params"));
    EXPECT_EQ(ap.at("INS_TCAL1_ENABLE"), 1.0);
    EXPECT_EQ(ap.at("INS_ACC1_CALTEMP"), 25.0);
    EXPECT_EQ(px4.at("TC_A0_TREF"), 25.0);
    for (const double tempC : {0.0, 10.0, 18.0, 25.0, 37.5, 50.0, 60.0}) // clamped outside
        for (const Vec3 &u : orientations()) {
            const Vec3 f = kG * u;
            const Vec3 e = rawAt(in, f, tempC);
            EXPECT_LT((ardupilotCorrect(ap, e, tempC) - f).norm(), 2e-5) << tempC;
            EXPECT_LT((px4Correct(px4, e, tempC) - f).norm(), 2e-5) << tempC;
        }
}

TEST(ExportTargets, ASensitivityDriftIsNotCarriedAndCountsInTheResidual)
{
    // ArduPilot and PX4 have offset polynomials only: 1e-4/°C of sensitivity drift over the
    // 10…50 °C range moves 1 g by up to 2.5 mg at 50 °C, above the 1.2 mg U.
    Coefficients in = withThermal();
    in.thermal->sensitivity = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, 2);
    in.thermal->sensitivity(2, 0) = 1e-4;
    in.thermal->sensitivitySigma = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, 2);
    const std::string c = writeCoefficients(in, "sensitivity.json");
    const std::string out = scratchDir() + "/ap.param";
    const CliResult r = exportTo("ardupilot", c, out, {"--nominal-scale", "16384"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("over 10.0 to 50.0 °C"), std::string::npos) << r.err;
    // 1 g along z at 50 °C: the offset drift removed, (1 + 25e-4)·g is read: 2.5 mg left.
    EXPECT_NEAR(printedResidualMg(r.err), 2.5, 0.005) << r.err;
    ASSERT_EQ(exportTo("ardupilot", c, out, {"--nominal-scale", "16384", "--force"}).exitCode, 0);
    EXPECT_NE(readText(out).find("its sensitivity drift is not"), std::string::npos);
}

TEST(ExportTargets, BetaflightTrimsAreExactWhenTheScaleIsNominal)
{
    // Betaflight corrects offsets only, in its driver's LSB (acc_1G = 2048 here): a sensor at
    // exactly its nominal scale with whole-LSB offsets is carried exactly.
    const Vec3 trims(12, -7, 30);
    const double lsb = 2048.0;
    const Mat3 T = (kG / kNominal) * Mat3::Identity();
    const SensorModel m = SensorModel::fromBlocks(ModelKind::Linear, T, Mat3::Zero(), Mat3::Zero(),
                                                  -(kG / lsb) * trims);
    const std::string c = writeCoefficients({m}, "c.json");
    const std::string out = scratchDir() + "/bf.txt";
    const CliResult r =
        exportTo("betaflight", c, out, {"--nominal-scale", "16384", "--lsb-per-g", "2048"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(readText(out).find("set acc_calibration = 12,-7,30,1\n"), std::string::npos)
        << readText(out);
    // accelerometer.c applyAccelerationTrims(): accADC − trim, read as accADC / acc_1G g.
    for (const Vec3 &u : orientations()) {
        const Vec3 f = kG * u;
        const Vec3 adc = rawOf(m, f) * (lsb / kNominal);
        EXPECT_LT(((adc - trims) * (kG / lsb) - f).norm(), 1e-9);
    }
    // Any scale error is left: 1 % on x is refused against a 1 mg U.
    Mat3 T2 = T;
    T2(0, 0) *= 1.01;
    const std::string c2 = writeCoefficients(
        {SensorModel::fromBlocks(ModelKind::Linear, T2, Mat3::Zero(), Mat3::Zero(), m.b())},
        "scaled.json");
    const CliResult r2 = exportTo("betaflight", c2, scratchDir() + "/bf2.txt",
                                  {"--nominal-scale", "16384", "--lsb-per-g", "2048"});
    EXPECT_EQ(r2.exitCode, 3) << r2.err;
    EXPECT_GT(printedResidualMg(r2.err), 5.0);
}

TEST(ExportTargets, InavZeroAndGainAreExactForWholeLsbOffsetsAndGains)
{
    // iNav: accADC = (raw − acczero)·accgain/4096, read as accADC / acc_1G g (acceleration.c).
    const Vec3 zero(-40, 25, 113);
    const Vec3 gain(4110, 4081, 4100);
    const double lsb = 4096.0;
    Mat3 T = Mat3::Zero();
    Vec3 b;
    for (int i = 0; i < 3; ++i) {
        const double s = kG / lsb * gain[i] / 4096.0; // m/s² per driver LSB
        T(i, i) = s * lsb / kNominal;
        b[i] = -s * zero[i];
    }
    const SensorModel m =
        SensorModel::fromBlocks(ModelKind::Linear, T, Mat3::Zero(), Mat3::Zero(), b);
    const std::string c = writeCoefficients({m}, "c.json");
    const std::string out = scratchDir() + "/inav.txt";
    const CliResult r =
        exportTo("inav", c, out, {"--nominal-scale", "16384", "--lsb-per-g", "4096"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto p = parameters(readText(out));
    const Vec3 z = vec(p, "acczero_", "", "xyz"), g = vec(p, "accgain_", "", "xyz");
    EXPECT_EQ(z, zero);
    EXPECT_EQ(g, gain);
    for (const Vec3 &u : orientations()) {
        const Vec3 f = kG * u;
        const Vec3 adc = rawOf(m, f) * (lsb / kNominal);
        const Vec3 corrected = (adc - z).cwiseProduct(g) / 4096.0;
        EXPECT_LT((corrected * (kG / lsb) - f).norm(), 1e-9);
    }
}

TEST(ExportTargets, ImucalCarriesTheWholeLinearPartInItsOwnEquation)
{
    const SensorModel m = crossAxis(); // cross-axis: imucal's R_a carries it
    const std::string c = writeCoefficients({m}, "c.json");
    const std::string out = scratchDir() + "/imucal.json";
    const CliResult r = exportTo("imucal", c, out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_LT(printedResidualMg(r.err), 0.01);
    const QJsonObject o =
        QJsonDocument::fromJson(QByteArray::fromStdString(readText(out))).object();
    EXPECT_EQ(o["cal_type"].toString(), QStringLiteral("Ferraris"));
    EXPECT_EQ(o["_format_version"].toString(), QStringLiteral("2.0.0"));
    EXPECT_EQ(o["from_acc_unit"].toString(), QStringLiteral("counts"));
    const ImucalFile imucal = readImucal(o);
    for (const Vec3 &u : orientations()) {
        const Vec3 f = kG * u;
        EXPECT_LT((imucal.apply(rawOf(m, f)) - f).norm(), 1e-9);
    }
    // K_a is diagonal, R_a's rows are unit vectors (the sensitive axes).
    EXPECT_NEAR(imucal.k(0, 1), 0.0, 0.0);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(imucal.r.row(i).norm(), 1.0, 1e-12);
}

TEST(ExportTargets, ImucalsOwnExampleRoundTripsThroughTheExportToImucalsOutput)
{
    // imucal's Ferraris example (tests/data/imucal: a real IMU, six static poses, and imucal's
    // own calibrated output for the first 50 samples): fitted by AccelCal, exported to imucal's
    // JSON, read back here and applied as imucal applies it, acc = R_a⁻¹·K_a⁻¹·(acc − b_a),
    // it reproduces imucal's expected.csv.
    const std::string dir = test::imucalDir();
    ASSERT_TRUE(test::dataFileReadable(dir + "/samples.csv"));
    const std::string out = scratchDir();
    CliResult r = runCli(
        {"fit", dir + "/session.json", "--model", "linear", "--no-history", "-o", out + "/c.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = exportTo("imucal", out + "/c.json", out + "/imucal.json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_LT(printedResidualMg(r.err), 0.01); // a linear fit: imucal's form carries all of it
    const QJsonObject o =
        QJsonDocument::fromJson(QByteArray::fromStdString(readText(out + "/imucal.json"))).object();
    EXPECT_EQ(o["from_acc_unit"].toString(), QStringLiteral("m/s^2"));
    const ImucalFile imucal = readImucal(o);
    std::vector<std::array<double, 3>> calibrated;
    for (const std::vector<double> &row : test::numericCsvRows(readText(dir + "/samples.csv"))) {
        ASSERT_GE(row.size(), 4u);
        const Vec3 f = imucal.apply(Vec3(row[1], row[2], row[3]));
        calibrated.push_back({f.x(), f.y(), f.z()});
    }
    int n = 0;
    EXPECT_LT(test::imucalExpectedRms(calibrated, readText(dir + "/expected.csv"), n), 1e-3);
    EXPECT_EQ(n, 150);
}

TEST(ExportTargets, ImucalLeavesTheQuadraticTermsAndSaysHowMuch)
{
    // A quadratic calibration: imucal's affine correction cannot follow S·E², and the residual
    // printed is what its own equation leaves on a grid of orientations.
    Mat3 S = Mat3::Zero();
    S(0, 0) = 3e-10;
    S(2, 1) = -4e-10;
    const SensorModel lin = crossAxis();
    const SensorModel m =
        SensorModel::fromBlocks(ModelKind::Quadratic, lin.T(), Mat3::Zero(), S, lin.b());
    const std::string c = writeCoefficients({m}, "quadratic.json");
    const std::string out = scratchDir() + "/imucal.json";
    const CliResult refused = exportTo("imucal", c, out);
    EXPECT_EQ(refused.exitCode, 3) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    const CliResult r = exportTo("imucal", c, out, {"--force"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QJsonObject o =
        QJsonDocument::fromJson(QByteArray::fromStdString(readText(out))).object();
    EXPECT_EQ(o["comment"].toString().indexOf(QStringLiteral("FORCED (--force): imucal's")), 0);
    const ImucalFile imucal = readImucal(o);
    double worst = 0.0;
    for (const Vec3 &u : gridDirections()) {
        const Vec3 f = kG * u;
        Vec3 e;
        ASSERT_TRUE(invertModel(m, f, e));
        worst = std::max(worst, (imucal.apply(e) - f).norm());
    }
    const double mg = worst / (1e-3 * kG);
    EXPECT_GT(mg, 1.2); // above the U the file states
    EXPECT_NEAR(printedResidualMg(r.err), mg, 0.03 * mg) << r.err;
}

TEST(ExportTargets, CrossAxisIsRefusedUnlessForcedAndThenTheFileSaysSo)
{
    const std::string c = writeCoefficients({crossAxis()}, "c.json");
    const std::string out = scratchDir() + "/ap.param";
    const CliResult refused = exportTo("ardupilot", c, out, {"--nominal-scale", "16384"});
    EXPECT_EQ(refused.exitCode, 3) << refused.err;
    EXPECT_NE(refused.err.find("accelcal export: refused: ArduPilot's offset + scale model "
                               "leaves "),
              std::string::npos)
        << refused.err;
    EXPECT_NE(refused.err.find("(nothing was written; give --force to write it anyway)"),
              std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(out));

    const CliResult forced = exportTo("ardupilot", c, out, {"--nominal-scale", "16384", "--force"});
    ASSERT_EQ(forced.exitCode, 0) << forced.err;
    const std::string text = readText(out);
    EXPECT_EQ(text.rfind("# FORCED (--force): ArduPilot's offset + scale model leaves ", 0), 0u)
        << text;
    // The printed residual is what the written parameters leave: ArduPilot's formula over a
    // grid of orientations (not the export's own directions) gives the same worst case.
    const auto p = parameters(text);
    double worst = 0.0;
    for (const Vec3 &u : gridDirections()) {
        const Vec3 f = kG * u;
        worst = std::max(worst, (ardupilotCorrect(p, rawOf(crossAxis(), f), kNoTemp) - f).norm());
    }
    const double mg = worst / (1e-3 * kG);
    EXPECT_GT(mg, 2.0); // more than the 1.2 mg U the file states
    EXPECT_NEAR(printedResidualMg(forced.err), mg, 0.03 * mg) << forced.err;
}

TEST(ExportTargets, AFileWithoutUIsRefusedUnlessForced)
{
    Coefficients in{offsetAndScale()};
    in.uMg = -1.0;
    const std::string c = writeCoefficients(in, "c.json");
    const CliResult r =
        exportTo("px4", c, scratchDir() + "/px4.params", {"--nominal-scale", "16384"});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("states no expanded uncertainty U"), std::string::npos) << r.err;
}

TEST(ExportTargets, AForcedCoefficientsFileIsRefusedAsEveryVerbRefusesIt)
{
    Coefficients in{offsetAndScale()};
    in.forced = QStringLiteral("chi2/dof 9.1 > 3");
    const std::string c = writeCoefficients(in, "forced.json");
    const std::string out = scratchDir() + "/ap.param";
    const CliResult r = exportTo("ardupilot", c, out, {"--nominal-scale", "16384"});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("accelcal export: refused: not a valid calibration: forced.json was "
                         "exported with --force"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    const CliResult f = exportTo("ardupilot", c, out, {"--nominal-scale", "16384", "--force"});
    ASSERT_EQ(f.exitCode, 0) << f.err;
    EXPECT_NE(f.err.find("warning: NOT A VALID CALIBRATION"), std::string::npos) << f.err;
    EXPECT_EQ(readText(out).rfind("# NOT A VALID CALIBRATION: exported with --force although "
                                  "chi2/dof 9.1 > 3",
                                  0),
              0u);
}

TEST(ExportTargets, RosCovarianceIsSampleNoisePlusTheCalibrationsStandardUncertainty)
{
    const std::string c = writeCoefficients({offsetAndScale()}, "c.json");
    const std::string out = scratchDir() + "/imu_cov.yaml";
    ASSERT_EQ(exportTo("ros", c, out).exitCode, 0);
    const std::string text = readText(out);
    const auto at = text.find("linear_acceleration_covariance: [");
    ASSERT_NE(at, std::string::npos) << text;
    std::string list = text.substr(at + 33);
    for (char &ch : list)
        if (ch == ',' || ch == ']')
            ch = ' ';
    std::istringstream in(list);
    double v[9];
    for (double &x : v)
        ASSERT_TRUE(in >> x);
    for (int i = 0; i < 3; ++i) {
        const double sample = 0.01 * (1.0 + i);                   // as written above
        const double u = 1.0 * (1.0 + 0.1 * i) * 1e-3 * kG / 2.0; // U / k
        EXPECT_NEAR(v[4 * i], sample * sample + u * u, 1e-15);
        for (int j = 0; j < 3; ++j) {
            if (j != i) {
                EXPECT_EQ(v[3 * i + j], 0.0);
            }
        }
    }
}

TEST(ExportTargets, KalibrDensityIsTheCalibratedWhiteNoiseAndTheRestIsTheUsers)
{
    const SensorModel m = offsetAndScale();
    const std::string c = writeCoefficients({m}, "c.json");
    const std::string dir = scratchDir();
    writeText(dir + "/noise.json",
              R"({"format": "accelcal-noise", "version": 1, "units": "raw units",
                  "sample_period_s": 0.005, "white_noise_density": [4.0, 5.0, 3.0],
                  "bias_instability": [0.5, 0.5, 0.5]})");
    const std::vector<std::string> user = {"--noise",
                                           dir + "/noise.json",
                                           "--accel-random-walk",
                                           "0.0002",
                                           "--gyro-noise-density",
                                           "0.005",
                                           "--gyro-random-walk",
                                           "4e-6"};
    const CliResult missing =
        exportTo("kalibr", c, dir + "/imu.yaml", {"--noise", dir + "/noise.json"});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("--accel-random-walk"), std::string::npos) << missing.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/imu.yaml"));
    ASSERT_EQ(exportTo("kalibr", c, dir + "/imu.yaml", user).exitCode, 0);
    const std::string text = readText(dir + "/imu.yaml");
    const auto value = [&](const std::string &key) {
        const auto at = text.find("\n" + key + ": ");
        EXPECT_NE(at, std::string::npos) << key << "\n" << text;
        return std::stod(text.substr(at + key.size() + 3));
    };
    // raw counts/√Hz × (m/s² per count), the largest axis: y, 5 × 0.991·g/16384.
    EXPECT_NEAR(value("accelerometer_noise_density"), 5.0 * 0.991 * kG / kNominal, 1e-12);
    EXPECT_EQ(value("accelerometer_random_walk"), 0.0002);
    EXPECT_EQ(value("gyroscope_noise_density"), 0.005);
    EXPECT_EQ(value("gyroscope_random_walk"), 4e-6);
    EXPECT_NEAR(value("update_rate"), 200.0, 1e-9);
    EXPECT_NE(text.find("\nrostopic: /imu0\n"), std::string::npos);
}

TEST(ExportTargets, KalibrTakesTheFitsNoiseModelWhenNoNoiseFileIsGiven)
{
    Coefficients in{offsetAndScale()};
    in.noiseModel = QJsonObject{{QStringLiteral("units"), QStringLiteral("raw units")},
                                {QStringLiteral("white_noise_density"), QJsonArray{2.0, 1.0, 6.0}},
                                {QStringLiteral("bias_instability"), QJsonArray{0.1, 0.1, 0.1}}};
    const std::string c = writeCoefficients(in, "c.json");
    const std::string out = scratchDir() + "/imu.yaml";
    const std::vector<std::string> user = {"--accel-random-walk",  "1e-4",
                                           "--gyro-noise-density", "1e-3",
                                           "--gyro-random-walk",   "1e-5"};
    const CliResult noRate = exportTo("kalibr", c, out, user);
    EXPECT_EQ(noRate.exitCode, 2);
    EXPECT_NE(noRate.err.find("--rate HZ"), std::string::npos) << noRate.err;
    std::vector<std::string> withRate = user;
    withRate.insert(withRate.end(), {"--rate", "100", "--rostopic", "/fc/imu"});
    ASSERT_EQ(exportTo("kalibr", c, out, withRate).exitCode, 0);
    const std::string text = readText(out);
    // z is the noisiest: 6 counts/√Hz × 1.004·g/16384.
    const auto at = text.find("\naccelerometer_noise_density: ");
    ASSERT_NE(at, std::string::npos) << text;
    EXPECT_NEAR(std::stod(text.substr(at + 30)), 6.0 * 1.004 * kG / kNominal, 1e-12);
    EXPECT_NE(text.find("\nupdate_rate: 100 "), std::string::npos) << text;
    EXPECT_NE(text.find("\nrostopic: /fc/imu\n"), std::string::npos) << text;
}

TEST(ExportTargets, BadInputIsRefusedWithTheReason)
{
    const std::string dir = scratchDir();
    const std::string c = writeCoefficients({offsetAndScale()}, "c.json");
    writeText(dir + "/broken.json", "{\"format\": \"accelcal-coefficients\", ");
    std::filesystem::create_directories(dir + "/folder");
    const struct
    {
        std::vector<std::string> args;
        std::string says;
    } cases[] = {
        {{"export", "--to", "ardupilot", dir + "/missing.json"}, "missing.json"},
        {{"export", "--to", "ardupilot", dir + "/folder"}, "folder"},
        {{"export", "--to", "ardupilot", dir + "/broken.json"}, "broken.json"},
        {{"export", "--to", "mavlink", c}, "unknown --to 'mavlink'"},
        {{"export", c}, "--to TARGET is required"},
        {{"export", "--to", "px4", c, "-o", dir + "/folder"}, "folder"},
        {{"export", "--to", "ardupilot", c}, "states no nominal scale"},
        {{"export", "--to", "betaflight", c, "--nominal-scale", "16384"}, "--lsb-per-g"},
        {{"export", "--to", "kalibr", c}, "--noise NOISE.json"},
        {{"export", "--to", "px4", c, "--nominal-scale", "-3"}, "--nominal-scale"},
    };
    for (const auto &k : cases) {
        const CliResult r = runCli(k.args);
        EXPECT_EQ(r.exitCode, 2) << k.says << "\n" << r.err;
        EXPECT_NE(r.err.find("accelcal export: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(k.says), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

} // namespace tst_export_targets
