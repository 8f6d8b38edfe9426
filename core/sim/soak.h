#pragma once
/// \file soak.h
/// A simulated thermal soak with known truth (docs/physics.md §9): the drawn part lies still in
/// one or a few poses on the bench while its temperature follows a warm-up profile, each pose
/// held for an equal share of the time. What `accelcal simulate --soak` writes and the thermal
/// tests and benchmark fit.

#include "core/sim/bench.h"

#include <vector>

namespace accelcal::sim {

struct SoakOptions
{
    TruthOptions truth; ///< the part: an MPU-6050 by default
    double rateHz = 100.0;
    double durationS = 2400.0; ///< s
    /// A part powered up cold in a 45 °C box: from 15 °C towards 45 °C with a 10-minute time
    /// constant (it is within 1 °C of the box after 34 minutes).
    TemperatureProfile temperature{15.0, 45.0, 600.0, 0.0};
    /// Nominal fixture → rail poses, held in turn; empty: one pose, z up.
    std::vector<Mat3> poses;
    double placementErrorDeg = 0.3; ///< 1σ per axis, as on the hand-built bench
};

struct SimulatedSoak
{
    SampleSeries samples; ///< raw output with the temperature the part reports
    SensorTruth truth;
    std::vector<Mat3> trueR; ///< the true pose of each nominal pose
};

/// Runs the soak; deterministic per seed (the part as randomTruth(opt.truth, seed)).
SimulatedSoak simulateSoak(const SoakOptions &opt, std::uint64_t seed);

/// The six poses with each axis up and down in turn (+z, −z, +x, −x, +y, −y up): what a
/// sensitivity drift needs.
std::vector<Mat3> sixUpDownPoses();

} // namespace accelcal::sim
