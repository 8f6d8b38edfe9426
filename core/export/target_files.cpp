#include "core/export/target_files.h"

#include "core/base/strformat.h"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace accelcal {

namespace {

const char kAxisUpper[3] = {'X', 'Y', 'Z'};

/// The header's lines, each after `prefix` ("# "), forced first.
std::string exportCommentLines(const ExportHeader &h, const char *prefix)
{
    std::string t;
    for (const std::string &f : h.forced)
        t += prefix + f + "\n";
    t += std::string(prefix) + "from " + h.source + " (sensor " + h.sensorId + ", created " +
         h.createdUtc + ") by " + h.software + "\n";
    for (const std::string &n : h.notes)
        t += prefix + n + "\n";
    return t;
}

/// A number as JSON and the parameter files hold it: shortest round trip of a double.
std::string exportNumber(double v)
{
    return strformat("%.17g", v);
}

/// A float parameter: float precision is all the target keeps.
std::string exportFloatParam(double v)
{
    return strformat("%.9g", v);
}

void requireExportForm(const ReducedCorrection &c, GainForm form, const char *who)
{
    if (c.form != form)
        throw std::invalid_argument(std::string(who) + ": the correction has the wrong form");
}

std::string exportJsonRow(const Vec3 &v)
{
    return "[" + exportNumber(v[0]) + ", " + exportNumber(v[1]) + ", " + exportNumber(v[2]) + "]";
}

std::string exportJsonMatrix(const Mat3 &m)
{
    std::string t = "[";
    for (int r = 0; r < 3; ++r)
        t += (r ? ", " : "") + exportJsonRow(m.row(r).transpose());
    return t + "]";
}

std::string exportJsonString(const std::string &s)
{
    std::string t = "\"";
    for (const char ch : s) {
        if (ch == '"' || ch == '\\')
            t += '\\';
        if (ch == '\n') {
            t += "\\n";
            continue;
        }
        if (static_cast<unsigned char>(ch) < 0x20) {
            t += strformat("\\u%04x", static_cast<unsigned>(ch));
            continue;
        }
        t += ch;
    }
    return t + "\"";
}

} // namespace

std::string ardupilotParams(const ReducedCorrection &c, const ExportHeader &h)
{
    requireExportForm(c, GainForm::Diagonal, "ardupilotParams");
    std::string t = exportCommentLines(h, "# ");
    for (int i = 0; i < 3; ++i)
        t += strformat("INS_ACCOFFS_%c,%s\n", kAxisUpper[i], exportFloatParam(c.offset[i]).c_str());
    for (int i = 0; i < 3; ++i)
        t +=
            strformat("INS_ACCSCAL_%c,%s\n", kAxisUpper[i], exportFloatParam(c.gain(i, i)).c_str());
    if (c.thermalOffset) {
        // ArduPilot subtracts P(T − 35) − P(T_cal − 35): P is q re-expanded about 35 °C.
        const Eigen::Matrix<double, 3, 3> p =
            reexpandPolynomial(*c.thermalOffset, kArduPilotTcalReferenceC - c.thermalRefC);
        t += "INS_TCAL1_ENABLE,1\n";
        t += "INS_TCAL1_TMIN," + exportFloatParam(c.thermalMinC) + "\n";
        t += "INS_TCAL1_TMAX," + exportFloatParam(c.thermalMaxC) + "\n";
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < 3; ++i)
                t += strformat("INS_TCAL1_ACC%d_%c,%s\n", k + 1, kAxisUpper[i],
                               exportFloatParam(kArduPilotTcalScale * p(i, k)).c_str());
        t += "INS_ACC1_CALTEMP," + exportFloatParam(c.thermalRefC) + "\n";
    }
    return t;
}

std::string px4Params(const ReducedCorrection &c, std::optional<std::uint32_t> deviceId,
                      const ExportHeader &h)
{
    requireExportForm(c, GainForm::Diagonal, "px4Params");
    std::string t = exportCommentLines(h, "# ");
    t += "# Onboard parameters for Vehicle 1\n# MAV ID\tCOMPONENT ID\tPARAM NAME\tVALUE (TYPE)\n";
    const auto real = [&t](const std::string &name, double v) {
        t += "1\t1\t" + name + "\t" + exportFloatParam(v) + "\t9\n";
    };
    const auto integer = [&t](const std::string &name, long long v) {
        t += "1\t1\t" + name + "\t" + std::to_string(v) + "\t6\n";
    };
    if (deviceId)
        integer("CAL_ACC0_ID", static_cast<long long>(*deviceId));
    for (int i = 0; i < 3; ++i)
        real(strformat("CAL_ACC0_%cOFF", kAxisUpper[i]), c.offset[i]);
    for (int i = 0; i < 3; ++i)
        real(strformat("CAL_ACC0_%cSCALE", kAxisUpper[i]), c.gain(i, i));
    if (c.thermalOffset) {
        integer("TC_A_ENABLE", 1);
        if (deviceId)
            integer("TC_A0_ID", static_cast<long long>(*deviceId));
        real("TC_A0_TREF", c.thermalRefC);
        real("TC_A0_TMIN", c.thermalMinC);
        real("TC_A0_TMAX", c.thermalMaxC);
        for (int i = 0; i < 3; ++i)
            real(strformat("TC_A0_X0_%d", i), 0.0);
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < 3; ++i)
                real(strformat("TC_A0_X%d_%d", k + 1, i), (*c.thermalOffset)(i, k));
    }
    return t;
}

long roundedTrim(double offset)
{
    return std::lround(offset);
}

long inavGain(double scale)
{
    return std::lround(4096.0 * scale);
}

std::string betaflightCli(const std::array<long, 3> &trims, const ExportHeader &h)
{
    std::string t = exportCommentLines(h, "# ");
    t += strformat("set acc_calibration = %ld,%ld,%ld,1\n", trims[0], trims[1], trims[2]);
    t += "# then: save\n";
    return t;
}

std::string inavCli(const std::array<long, 3> &zero, const std::array<long, 3> &gain,
                    const ExportHeader &h)
{
    std::string t = exportCommentLines(h, "# ");
    const char axis[3] = {'x', 'y', 'z'};
    for (int i = 0; i < 3; ++i)
        t += strformat("set acczero_%c = %ld\n", axis[i], zero[static_cast<std::size_t>(i)]);
    for (int i = 0; i < 3; ++i)
        t += strformat("set accgain_%c = %ld\n", axis[i], gain[static_cast<std::size_t>(i)]);
    t += "# then: save\n";
    return t;
}

std::string kalibrImuYaml(const KalibrNoise &n, const ExportHeader &h)
{
    std::string t = exportCommentLines(h, "# ");
    t += "#Accelerometers\n";
    t += "accelerometer_noise_density: " + exportNumber(n.accelNoiseDensity) +
         "   #m/s^2/sqrt(Hz), continuous-time white noise\n";
    t += "accelerometer_random_walk: " + exportNumber(n.accelRandomWalk) +
         "   #m/s^3/sqrt(Hz), bias random walk\n";
    t += "#Gyroscopes\n";
    t += "gyroscope_noise_density: " + exportNumber(n.gyroNoiseDensity) + "   #rad/s/sqrt(Hz)\n";
    t += "gyroscope_random_walk: " + exportNumber(n.gyroRandomWalk) + "   #rad/s^2/sqrt(Hz)\n";
    t += "rostopic: " + n.rostopic + "\n";
    t += "update_rate: " + exportNumber(n.updateRateHz) + "   #Hz\n";
    return t;
}

std::string rosCovarianceYaml(const Mat3 &covariance, const ExportHeader &h)
{
    std::string t = exportCommentLines(h, "# ");
    t += "# sensor_msgs/Imu linear_acceleration_covariance, row-major x, y, z, (m/s^2)^2\n";
    t += "linear_acceleration_covariance: [";
    for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col)
            t += (r || col ? ", " : "") + exportNumber(covariance(r, col));
    return t + "]\n";
}

void imucalScaleAndRotation(const Mat3 &gain, Mat3 &k, Mat3 &r)
{
    const Mat3 inv = gain.inverse(); // raw units per m/s²: K·R
    k = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
        k(i, i) = inv.row(i).norm();
    r = k.inverse() * inv;
}

std::string imucalJson(const ReducedCorrection &c, const std::string &rawUnits,
                       const ExportHeader &h)
{
    requireExportForm(c, GainForm::Full, "imucalJson");
    Mat3 k, r;
    imucalScaleAndRotation(c.gain, k, r);
    std::string comment = exportCommentLines(h, "");
    while (!comment.empty() && comment.back() == '\n')
        comment.pop_back();
    std::string t = "{\n";
    t += "    \"acc_unit\": \"m/s^2\",\n";
    t += "    \"gyr_unit\": \"deg/s\",\n";
    t += "    \"from_acc_unit\": " + exportJsonString(rawUnits) + ",\n";
    t += "    \"from_gyr_unit\": \"deg/s\",\n";
    t += "    \"comment\": " + exportJsonString(comment) + ",\n";
    t += "    \"K_a\": " + exportJsonMatrix(k) + ",\n";
    t += "    \"R_a\": " + exportJsonMatrix(r) + ",\n";
    t += "    \"b_a\": " + exportJsonRow(c.offset) + ",\n";
    t += "    \"K_g\": " + exportJsonMatrix(Mat3::Identity()) + ",\n";
    t += "    \"R_g\": " + exportJsonMatrix(Mat3::Identity()) + ",\n";
    t += "    \"K_ga\": " + exportJsonMatrix(Mat3::Zero()) + ",\n";
    t += "    \"b_g\": " + exportJsonRow(Vec3::Zero()) + ",\n";
    t += "    \"cal_type\": \"Ferraris\",\n";
    t += "    \"_format_version\": \"2.0.0\"\n";
    return t + "}\n";
}

} // namespace accelcal
