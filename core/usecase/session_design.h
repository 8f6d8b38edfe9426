#pragma once
/// \file session_design.h
/// A session that stops at a stated accuracy (docs/physics.md §9, "Sequential design"): after each
/// accepted trial the session is refitted (runSessionFit()), and this says where it stands against
/// the user's target, the expanded uncertainty U (k as the fit states it, about 95 %) of the
/// calibrated output at 1 g in its worst orientation, in mg (1e-3 × the session's g):
///  - not determined yet: the next trial is the one that adds most information (D-optimal gain);
///  - inconsistent: nothing is proposed but the fit's own advice (redo the trials it names);
///  - U ≤ target and consistent: reached, stop;
///  - the target is below what this fixture can give within the trial budget: unreachable, stop,
///    naming the floor and what would lower it;
///  - otherwise: the candidate (slide or static hold, any placement the fixture offers) after
///    which U is predicted lowest, with that prediction (UncertaintyPredictor, planner.h).
/// `accelcal fit --target-u`, `accelcal plan --session --target-u` and the wizard's trial page
/// all call assessSession().

#include "core/calib/plan.h"
#include "core/calib/planner.h"
#include "core/usecase/session_fit.h"

#include <limits>
#include <string>
#include <vector>

namespace accelcal {

/// What one trial costs at the bench, s: the sensor remounted in the fixture (every trial is a
/// fresh mount), its recorded window, and for a slide the caliper read and typed. Assumed figures,
/// not measured ones; the default is a careful ("gentle") technician: a remount takes 15–30 s by
/// hand. The sequential design weighs what a trial buys by what it costs (benchCostS()).
struct BenchTimeline
{
    double remountS = 20.0;
    double caliperEntryS = 8.0;
    double slideWindowS = 6.0; ///< rest, slide, rest, as the wizard asks (≥ 1 s rests)
    double holdWindowS = 3.0;  ///< a static hold
};
/// remount + window (+ caliper for a slide), s.
double benchCostS(const PlannedTrial &t, const BenchTimeline &timeline);

/// What the user asks of the session.
struct SessionTarget
{
    /// U (k = 2 or the fit's k), worst orientation at 1 g, mg. ≤ 0: the part's default
    /// (defaultTargetUMg()).
    double targetUMg = 0.0;
    /// The most trials the session may take (the fixed recommended plan's 84): the budget the
    /// floor is judged against.
    int maxTrials = 84;
    /// What a trial costs: candidates are ranked by what they buy per second of bench time.
    BenchTimeline timeline;
};

/// The default target of a part: a tenth of its smallest datasheet zero-g tolerance (5 mg for an
/// MPU-6050's ±50 mg), so that the calibration resolves the offset the datasheet leaves open to
/// a tenth; 5 mg for a part the catalogue does not hold.
double defaultTargetUMg(const std::string &part);
/// The part's smallest zero-g tolerance, mg (0 when the part is unknown).
double zeroGToleranceMg(const std::string &part);

/// Every trial the fixture offers for the sequential design: the slides of
/// candidatePlacements() (faces and the 45° wedge), and static holds of the six faces and of the
/// wedge leaning forward, backward and sideways (the recommended plan's holds).
std::vector<PlannedTrial> sequentialCandidates();

enum class SessionState { Undetermined, Inconsistent, Continue, Reached, Unreachable };
/// "undetermined", "inconsistent", "continue", "reached", "unreachable".
std::string stateKey(SessionState s);

struct SessionProgress
{
    SessionState state = SessionState::Undetermined;
    double targetUMg = 0.0; ///< the target used (the part's default when none was given)
    double uMg = std::numeric_limits<double>::infinity(); ///< U now (inf: none yet)
    /// U predicted with the rest of the trial budget spent on the recommended plan's mix of
    /// trials, mg (inf: not known yet): the best this fixture gives within maxTrials.
    double floorMg = std::numeric_limits<double>::infinity();
    double modelFloorMg = 0.0;        ///< what no number of trials lowers (the model terms), mg
    double fixturePrecisionDeg = 0.0; ///< the fit's (estimated or given), deg
    int trials = 0;                   ///< trials in the session
    double recordedS = 0.0;           ///< the recording's span, first to last sample, s
    /// Continue or Undetermined: the candidates, best first: by the fall of U² per second of
    /// bench time (benchCostS()) they are predicted to give, or while the model the session
    /// needs is not determined yet (uMps2 = +inf) by information gain.
    std::vector<PredictedPlacement> ranked;
    std::string summary; ///< one line, e.g. "target reached: U = 4.1 mg after 23 trials (9 min)"
    std::string advice;  ///< Unreachable: what would lower the floor; Inconsistent: the fit's
};

/// Where a session stands: `o` its fit (runSessionFit()), `info` and `samples` the session.
/// `candidates` empty: sequentialCandidates().
SessionProgress assessSession(const SessionFitOutcome &o, const SessionInfo &info,
                              const SampleSeries &samples, const SessionTarget &target,
                              const std::vector<PlannedTrial> &candidates = {});

} // namespace accelcal
