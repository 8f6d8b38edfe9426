#pragma once
/// \file planner.h
/// Which placement to add next: each candidate's predicted information (an ideal sensor with the
/// session's noise, observations.h) is added to the current Fisher information, and candidates
/// are ranked by the D-optimal gain log det(F + F_c + λI) − log det(F + λI), λ = 1/tol², so that
/// gains on undetermined combinations count most.

#include "core/calib/estimator.h"
#include "core/calib/plan.h"

#include <vector>

namespace accelcal {

struct RankedPlacement
{
    PlannedTrial trial;
    double gain = 0.0; ///< information gain, nats
};

/// Ranks `candidates` given the current fit (which may be undetermined). Highest gain first.
/// `gravity` in m/s², `rateHz` the sample rate the predicted trials assume.
std::vector<RankedPlacement> rankNextPlacements(const FitResult &current,
                                                const std::vector<PlannedTrial> &candidates,
                                                double gravity, double rateHz);

/// Information of vec(Θ_u) that one predicted trial adds (30×30, normalised units).
Eigen::MatrixXd predictedInformation(const PlannedTrial &t, double noiseG, double placementDeg,
                                     double gravity, double rateHz);

} // namespace accelcal
