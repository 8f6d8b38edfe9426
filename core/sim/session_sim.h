#pragma once
/// \file session_sim.h
/// A whole simulated calibration session with known truth: the plan's trials performed on the
/// simulated bench (rest, slide, rest; or a static hold), with the manifest's windows.

#include "core/calib/plan.h"
#include "core/model/session.h"
#include "core/sim/bench.h"
#include "core/sim/operator.h"

#include <memory>
#include <random>

namespace accelcal::sim {

struct SessionSimOptions
{
    TruthOptions truth;
    BenchOptions bench;
    /// How the trials are performed (operator.h); gentle is what the wizard asks for. With
    /// OperatorKind::Plan the plan's distance and duration are slid with the bump profile and
    /// restBeforeS / restAfterS.
    OperatorKind op = OperatorKind::Gentle;
    double restBeforeS = 2.0; ///< rest before each slide (≥ 1 s), OperatorKind::Plan only
    double restAfterS = 2.0;  ///< rest after each slide, OperatorKind::Plan only
    double handlingS = 1.0;   ///< time between trials (re-mounting), outside every window
    /// Slides made on each mount (≥ 1): each planned slide is slid this many times without
    /// remounting (the same placement error), as trials "<id>", "<id>-2", ...; static holds stay
    /// one per mount. Every trial names its mount (the planned trial's id).
    int slidesPerMount = 1;
    std::string sensorId = "SIM-0001";
};

struct SimulatedSession
{
    SessionInfo info;        ///< manifest content (samples file name "samples.csv")
    SampleSeries samples;    ///< raw device stream
    SensorTruth truth;       ///< the true sensor
    std::vector<Mat3> trueR; ///< true placement of each trial (nominal × placement error)
    /// Per trial: the true slide distance (mm, 0 for static) and the motion's device-time span
    /// (begin = end for static trials).
    std::vector<double> trueDistanceMm;
    std::vector<std::pair<double, double>> trueMotion;
};

/// Runs `plan` on a fresh bench; deterministic per seed. The same as a SessionSimulator given
/// the plan's trials one by one, then finish().
SimulatedSession simulateSession(const std::vector<PlannedTrial> &plan,
                                 const SessionSimOptions &opt, std::uint64_t seed);

/// A session performed one trial at a time, as a sequential design chooses them: the trials so
/// far are a SimulatedSession at every step (the samples end with the last trial's window).
/// Deterministic per seed and order: the first n trials' data do not depend on what follows.
class SessionSimulator
{
public:
    SessionSimulator(const SessionSimOptions &opt, std::uint64_t seed);
    ~SessionSimulator();
    SessionSimulator(const SessionSimulator &) = delete;
    SessionSimulator &operator=(const SessionSimulator &) = delete;

    /// Mounts `p.placement` (a fresh placement error) and performs it: one static hold, or
    /// SessionSimOptions::slidesPerMount slides.
    void perform(const PlannedTrial &p);
    /// The session so far.
    const SimulatedSession &session() const { return m_s; }
    /// Ends the recording with a short rest (simulateSession's last step) and returns it.
    SimulatedSession finish();

private:
    SessionSimOptions m_opt;
    SimulatedSession m_s;
    std::unique_ptr<Bench> m_bench;
    std::mt19937_64 m_opRng;
    double m_t = 0.0;
};

/// Options with every error source off (no noise, quantisation, jitter, placement error,
/// wobble, caliper error, hand wiggle) and the exactly integrable plan operator: the data are
/// exactly consistent with the model.
SessionSimOptions noiseFreeOptions();

} // namespace accelcal::sim
