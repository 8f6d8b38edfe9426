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

/// The expanded uncertainty a fit would state with more information (docs/physics.md §9,
/// "Sequential design"): the worst U = k·u_c over Fibonacci directions at 1 g, m/s², of the
/// calibrated output, if the Fisher information of vec(Θ_u) (normalised units,
/// FitResult::information) grew from F to F + ΔF. At each direction and output axis the
/// parameter part of u_c² is scaled by the ratio of the predicted to the current variance of
/// the output, zᵀ(Pᵀ(F + ΔF)P)⁺z / zᵀ(PᵀFP)⁺z (z = PᵀKᵀ(φ(E) ⊗ e_r), P the variant's map, K the
/// map to raw units), and the model-error terms (σ_m, the '1 g sphere' convention, the linear
/// model's left-out quadratic terms) stay as they are: more trials do not make the model better.
/// So the prediction with ΔF = 0 is the fit's own U (to the direction sampling), and it cannot
/// fall below the model floor. The coverage factor is the fit's k for its effective degrees of
/// freedom scaled with the mounts (ν·(mounts + added)/mounts).
class UncertaintyPredictor
{
public:
    /// `fit` must be determined with a finite covariance (else valid() is false).
    explicit UncertaintyPredictor(const FitResult &fit, int directions = 300);
    bool valid() const { return m_valid; }
    /// Worst U at 1 g, m/s², with `added` (30×30) more information from `addedMounts` new mounts.
    double worstMps2(const Eigen::MatrixXd &added, int addedMounts) const;
    /// The same with no added information: the fit's own U (parameter and model terms).
    double currentMps2() const { return m_current; }
    /// The model terms alone, m/s²: the floor that no number of trials lowers.
    double modelFloorMps2() const { return m_modelFloor; }

private:
    bool m_valid = false;
    Eigen::MatrixXd m_P, m_F;   ///< variant map (30 × p), information (30 × 30)
    Eigen::MatrixXd m_Z;        ///< z of each point and axis, p × (3·directions)
    Eigen::VectorXd m_paramVar; ///< the fit's parameter variance at each point and axis, (m/s²)²
    Eigen::VectorXd m_currentQ; ///< zᵀ(PᵀFP)⁺z at each
    Eigen::VectorXd m_modelVar; ///< model terms at each, (m/s²)²
    double m_dof = 0.0;         ///< the fit's effective degrees of freedom (+inf: k = 2)
    int m_mounts = 1;
    double m_current = 0.0, m_modelFloor = 0.0;
};

/// A candidate next trial with the worst U at 1 g (m/s², k as the fit would state it) predicted
/// after it, and its information gain (nats).
struct PredictedPlacement
{
    PlannedTrial trial;
    double uMps2 = 0.0;
    double gain = 0.0;
};

/// Ranks `candidates` by the U predicted after each (lowest first; ties by gain), for a
/// determined `fit` (`predictor` made from it), with the fit's noise and fixture precision.
std::vector<PredictedPlacement> rankByPredictedU(const FitResult &fit,
                                                 const UncertaintyPredictor &predictor,
                                                 const std::vector<PlannedTrial> &candidates,
                                                 double gravity, double rateHz);

} // namespace accelcal
