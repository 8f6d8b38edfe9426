#pragma once
/// \file sequential_session.h
/// A target-driven session on the simulated bench (docs/physics.md §9, "Sequential design"): the
/// trials chosen one at a time by assessSession() (core/usecase/session_design.h) and performed
/// by the simulated operator, refitted after each, until the target is reached, found
/// unreachable, or the trial budget is spent; with the bench time each trial costs the operator
/// (OperatorTimeline). What the target-session tests and benchmark run.

#include "core/sim/session_sim.h"
#include "core/usecase/session_design.h"

#include <functional>

namespace accelcal::sim {

/// The bench timeline (core/usecase/session_design.h) of each operator: assumed figures, not
/// measured ones (a remount takes 15–30 s by hand): gentle 20 s remount + 8 s caliper entry, brisk
/// 12 s + 5 s, rough 25 s + 10 s, plan 15 s + 6 s.
BenchTimeline operatorTimeline(OperatorKind kind);

/// Modelled bench time of the session's trials, s: per trial the remount, its recorded window
/// (tEnd − tBegin: rests, slide or hold) and, for a slide, the caliper entry.
double benchTimeS(const SessionInfo &info, OperatorKind kind);

struct SequentialOptions
{
    SessionSimOptions sim;
    /// target.timeline is set from the operator (operatorTimeline(sim.op)).
    SessionTarget target;
    SessionFitRequest request;
};

/// One step: the state after the trials so far.
struct SequentialStep
{
    int trials = 0;
    double uMg = 0.0;         ///< U now (inf: not determined)
    double expectedUMg = 0.0; ///< U predicted after the proposed trial (inf: none)
    double benchS = 0.0;      ///< modelled bench time so far
    SessionState state = SessionState::Undetermined;
};

struct SequentialOutcome
{
    SimulatedSession session; ///< the trials performed (no closing rest)
    SessionFitOutcome fit;    ///< the last fit
    SessionProgress progress; ///< where it stopped
    std::vector<SequentialStep> steps;
    double benchS = 0.0;
};

/// Called after each refit; return false to stop there.
using StepObserver = std::function<bool(const SimulatedSession &, const SessionFitOutcome &,
                                        const SessionProgress &)>;

/// Runs the session with `seed` until it is Reached or Unreachable, or target.maxTrials
/// trials are done (an Inconsistent session redoes nothing: its next trial is the best
/// candidate, as a technician who carries on would add one).
SequentialOutcome runSequentialSession(const SequentialOptions &opt, std::uint64_t seed,
                                       const StepObserver &observe = {});

} // namespace accelcal::sim
