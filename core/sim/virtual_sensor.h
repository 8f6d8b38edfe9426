#pragma once
/// \file virtual_sensor.h
/// A simulated accelerometer with known truth: the true model f = Θ·φ(E) (docs/physics.md §1) is
/// inverted to turn the specific force acting on the sensor (m/s², fixture frame) into raw
/// output E, then white noise and quantisation are added in raw units.
///
/// The parts' figures come from their datasheets (sensor_presets.cpp cites each one). A drawn
/// part lies anywhere inside the datasheet's tolerances (uniform draws), so a calibration that
/// works on the simulator works on the worst part the datasheet allows, not on a typical one.

#include "core/model/constants.h"
#include "core/model/sensor_model.h"

#include <cstdint>
#include <random>
#include <string>

namespace accelcal::sim {

struct SensorTruth
{
    SensorModel model;          ///< true calibration, raw units → m/s² (quadratic in general)
    double unitsPerG = 16384.0; ///< nominal scale (raw units per g)
    Vec3 noiseSigma = Vec3::Zero(); ///< white noise, raw units, per axis
    double quantum = 0.0;           ///< output resolution in raw units (1 for counts), 0 = none
};

/// A part's datasheet figures, from which a random part is drawn. The defaults are the
/// MPU-6050 at ±2 g with its 100 Hz low-pass filter (sensorPreset("mpu6050")): the sensor class
/// AccelCal is for.
struct TruthOptions
{
    std::string part = "mpu6050"; ///< preset name, for the record
    double unitsPerG = 16384.0;   ///< nominal sensitivity, raw units per g
    /// Zero-g offset tolerance per axis, g: the drawn offset is uniform in ±offsetTolG.
    Vec3 offsetTolG = Vec3(0.050, 0.050, 0.080);
    double sensitivityTol = 0.03; ///< relative sensitivity tolerance: uniform in ±
    double crossAxisTol = 0.02;   ///< cross-axis sensitivity (off-diagonal of T / scale): ±
    /// Largest quadratic coefficient (A and S), m/s² per g²: uniform in ±. From the datasheet's
    /// best-fit-straight-line nonlinearity N (fraction of the full scale F in g): a term c·u²
    /// over ±F departs from its best line by c·F²/2, so c = 2·N·F/F²·g = 2·N·g/F.
    double nonlinearityMps2PerG2 = 0.049;
    double noise = 65.5;      ///< white-noise σ of x and y per sample, raw units
    double noiseZRatio = 1.0; ///< z-axis noise / x-axis noise
    double quantum = 1.0;     ///< raw resolution; 0 = none
    double gravity = kStandardGravity;
    bool quadratic = true; ///< false: A = S = 0
};

/// Draws a true sensor from `opt`, deterministic per seed.
SensorTruth randomTruth(const TruthOptions &opt, std::uint64_t seed);

class VirtualSensor
{
public:
    VirtualSensor(SensorTruth truth, std::uint64_t seed);

    /// Raw output for specific force `f` (m/s², fixture frame), with noise and quantisation.
    Vec3 raw(const Vec3 &f);
    /// Raw output without noise or quantisation (the model's exact inverse).
    Vec3 rawExact(const Vec3 &f) const;

    const SensorTruth &truth() const { return m_truth; }

private:
    SensorTruth m_truth;
    std::mt19937_64 m_rng;
    std::normal_distribution<double> m_normal{0.0, 1.0};
};

} // namespace accelcal::sim
