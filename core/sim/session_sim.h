#pragma once
/// \file session_sim.h
/// A whole simulated calibration session with known truth: the plan's trials performed on the
/// simulated bench (rest, slide, rest; or a static hold), with the manifest's windows.

#include "core/calib/plan.h"
#include "core/model/session.h"
#include "core/sim/bench.h"

namespace accelcal::sim {

struct SessionSimOptions
{
    TruthOptions truth;
    BenchOptions bench;
    double restBeforeS = 2.0; ///< rest before each slide (≥ 1 s)
    double restAfterS = 2.0;  ///< rest after each slide
    double handlingS = 1.0;   ///< time between trials (re-mounting), outside every window
    std::string sensorId = "SIM-0001";
};

struct SimulatedSession
{
    SessionInfo info;        ///< manifest content (samples file name "samples.csv")
    SampleSeries samples;    ///< raw device stream
    SensorTruth truth;       ///< the true sensor
    std::vector<Mat3> trueR; ///< true placement of each trial (nominal × placement error)
};

/// Runs `plan` on a fresh bench; deterministic per seed.
SimulatedSession simulateSession(const std::vector<PlannedTrial> &plan,
                                 const SessionSimOptions &opt, std::uint64_t seed);

/// Options with every error source off (no noise, quantisation, jitter, placement error,
/// wobble, caliper error, hand wiggle): the data are exactly consistent with the model.
SessionSimOptions noiseFreeOptions();

} // namespace accelcal::sim
