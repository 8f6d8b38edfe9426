#pragma once
/// \file target_files.h
/// The files `accelcal export --to TARGET` writes, in each target's own names, units and signs
/// (docs/formats.md, "Exports to other tools"): ArduPilot's .param, PX4's QGroundControl
/// parameter file, Betaflight's and iNav's CLI lines, Kalibr's imu.yaml, a ROS sensor_msgs/Imu
/// covariance and imucal's Ferraris JSON. Frames: every target reads the specific force along
/// the sensor's own axes (f of docs/physics.md §1: +g on the axis that points up at rest); the
/// files assume those are the board's axes (no sensor rotation), so no sign changes.

#include "core/export/reduced_model.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace accelcal {

/// Written as comment lines at the top of every file (in the file's comment syntax; imucal's
/// `comment` member): where it comes from, what it carries and, when forced, that it is not a
/// valid calibration.
struct ExportHeader
{
    std::string sensorId, source, software, createdUtc;
    /// First lines, each a sentence: "NOT A VALID CALIBRATION: …" of a forced coefficients file,
    /// and what --force let through (a residual above U). Empty when nothing was forced.
    std::vector<std::string> forced;
    std::vector<std::string> notes; ///< one sentence per line
};

/// ArduPilot 4.1–4.6 parameters, one "NAME,VALUE" a line as Mission Planner and MAVProxy load
/// them: INS_ACCOFFS_X/Y/Z = o (m/s²) and INS_ACCSCAL_X/Y/Z = diag(M) (ratio) of a diagonal
/// correction with k = g/nominal (ArduPilot applies (a − o)·s, AP_InertialSensor_Backend.cpp);
/// with a temperature polynomial, INS_TCAL1_ENABLE, _TMIN, _TMAX, _ACCk_X/Y/Z (10⁶ × the
/// coefficients re-expanded about ArduPilot's fixed 35 °C reference, docs/physics.md eq. 10.5)
/// and INS_ACC1_CALTEMP = T_ref. Requires c.form == Diagonal.
std::string ardupilotParams(const ReducedCorrection &c, const ExportHeader &h);

/// ArduPilot's fixed reference of its temperature polynomials, °C (AP_InertialSensor_tempcal.cpp
/// TEMP_REFERENCE) and the factor its parameters hold them scaled by (SCALE_FACTOR).
constexpr double kArduPilotTcalReferenceC = 35.0;
constexpr double kArduPilotTcalScale = 1.0e6;

/// PX4 parameters in QGroundControl's file format ("1<TAB>1<TAB>NAME<TAB>VALUE<TAB>TYPE", type 9 a
/// float, 6 an int32): CAL_ACC0_XOFF/YOFF/ZOFF = o (m/s²), CAL_ACC0_XSCALE/… = diag(M) (PX4
/// applies (a − thermal − o)⊙s, Accelerometer.hpp Correct()); CAL_ACC0_ID when `deviceId` is
/// given; with a temperature polynomial TC_A_ENABLE, TC_A0_TREF, _TMIN, _TMAX and TC_A0_Xk_i (the
/// coefficient of ΔT^k, m/s²·°C⁻ᵏ, X0 = 0). Requires c.form == Diagonal.
std::string px4Params(const ReducedCorrection &c, std::optional<std::uint32_t> deviceId,
                      const ExportHeader &h);

/// Betaflight's trims: "set acc_calibration = X,Y,Z,1" (raw LSB of the driver at its acc_1G,
/// rounded; the fourth value marks the calibration done, Betaflight 4.3 and later). Requires
/// c.form == Fixed. `trims` are the rounded offsets.
std::string betaflightCli(const std::array<long, 3> &trims, const ExportHeader &h);

/// iNav's zero and gain: "set acczero_x = N" (LSB of the driver) and "set accgain_x = N" (4096
/// = 1.0), iNav applying (a − zero)·gain/4096 (acceleration.c applyAccelerationZero()).
std::string inavCli(const std::array<long, 3> &zero, const std::array<long, 3> &gain,
                    const ExportHeader &h);

/// iNav's gain for scale s (ratio): round(4096·s).
long inavGain(double scale);
/// The rounded offset o (LSB) that Betaflight and iNav store.
long roundedTrim(double offset);

/// Kalibr's IMU noise (imu.yaml): densities of the continuous-time white noise and random walks
/// of the bias, SI units.
struct KalibrNoise
{
    double accelNoiseDensity = 0.0; ///< m/s²/√Hz
    double accelRandomWalk = 0.0;   ///< m/s³/√Hz
    double gyroNoiseDensity = 0.0;  ///< rad/s/√Hz
    double gyroRandomWalk = 0.0;    ///< rad/s²/√Hz
    double updateRateHz = 0.0;
    std::string rostopic;
};
std::string kalibrImuYaml(const KalibrNoise &n, const ExportHeader &h);

/// sensor_msgs/Imu linear_acceleration_covariance: the row-major 3×3 in (m/s²)², as a YAML
/// snippet (`linear_acceleration_covariance: [..9 numbers..]`).
std::string rosCovarianceYaml(const Mat3 &covariance, const ExportHeader &h);

/// imucal (mad-lab-fau) Ferraris calibration JSON, format 2.0.0: acc_cal = R_a⁻¹·K_a⁻¹·(acc −
/// b_a) (ferraris_calibration_info.py), from the full linear correction f = M·(E − o) (k = 1,
/// raw units in): K_a = diag of the row norms of M⁻¹, R_a = K_a⁻¹·M⁻¹ (rows of unit length, the
/// sensitive axes), b_a = o; the gyroscope part is the identity (AccelCal calibrates no
/// gyroscope). `rawUnits` is from_acc_unit. Requires c.form == Full.
std::string imucalJson(const ReducedCorrection &c, const std::string &rawUnits,
                       const ExportHeader &h);
/// K_a and R_a of imucalJson() for gain M (m/s² per raw unit): K·R = M⁻¹.
void imucalScaleAndRotation(const Mat3 &gain, Mat3 &k, Mat3 &r);

} // namespace accelcal
