#pragma once
/// \file consistency.h
/// Never export a wrong calibration: the checks a fit must pass before it may be written
/// (docs/physics.md, "Consistency"). A fit is inconsistent when any of
///  - most trials were rejected;
///  - χ²/dof of the final weighted fit is far above 1 (the rows disagree with each other by more
///    than noise, placement precision and model error explain);
///  - a sensitivity departs from the session's nominal scale by more than maxScaleDeviation;
///  - the static residual RMS exceeds maxStaticRmsG·g, or the estimated static model error
///    exceeds maxModelErrorG·g;
///  - the estimated fixture precision ran into its upper bound;
///  - the fit moved further from the rests-only linear solution than that solution's own
///    uncertainty allows (the slides pull the scale away from what gravity says).
/// Each finding is a sentence; `redo` names the trials to redo first: only those whose
/// normalised residual exceeds `blameSigma` (none: the advice says no single trial disagrees).
/// Imprecision is not inconsistency: the predicted MSE against the paper's Table 1 becomes
/// res.tableOneComparison, and a fixture beyond ConsistencyLimits::maxFixturePrecisionDeg a note.

#include "core/calib/estimator.h"

namespace accelcal {

/// Appends the findings to res.inconsistencies and fills res.redo and res.advice.
/// `startModel` / `startSphereSigmaMps2`: the rests-only linear solution and its largest 1σ on the
/// 1 g sphere (skip the comparison with sigma ≤ 0).
void assessConsistency(FitResult &res, const SessionInfo &info, const ConsistencyLimits &lim,
                       const SensorModel *startModel = nullptr, double startSphereSigmaMps2 = 0.0,
                       double blameSigma = 3.0);

} // namespace accelcal
