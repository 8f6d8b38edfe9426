#pragma once
/// \file robust_lm.h
/// The nonlinear least-squares solver of the gravity-norm fit (docs/physics.md §4 and "Two
/// Levenberg–Marquardt loops, on purpose"): Levenberg–Marquardt with Marquardt's diagonal
/// scaling on Σ w_i r_i(θ)² for fixed weights, and iteratively reweighted least squares around
/// it for a robust loss (Huber or Cauchy, scale from the residuals' MAD). Qt-free; the residual
/// function's units are the caller's (m/s² for the gravity-norm fit).

#include <Eigen/Core>

#include <functional>

namespace accelcal {

enum class RobustLoss { None, Huber, Cauchy };

/// r(θ) (n) and its Jacobian ∂r/∂θ (n × dim θ) at θ.
using ResidualFunction =
    std::function<void(const Eigen::VectorXd &theta, Eigen::VectorXd &r, Eigen::MatrixXd &J)>;

/// Σ w_i r_i², the cost both minimise.
double weightedCost(const Eigen::VectorXd &r, const Eigen::VectorXd &w);

/// Levenberg–Marquardt on Σ w_i r_i² with fixed weights w, from θ = `theta` (updated in place).
/// Steps solve (JᵀWJ + λ·diag(JᵀWJ)) δ = −JᵀWr; λ ÷ 3 on an accepted step, × 4 on a rejected
/// one. Returns the iterations used, or −1 if it hit `maxIterations`.
int levenbergMarquardt(const ResidualFunction &f, const Eigen::VectorXd &w, Eigen::VectorXd &theta,
                       int maxIterations);

/// Median absolute deviation from the median of r.
double medianAbsDeviation(const Eigen::VectorXd &r);

/// IRLS weights of `loss` for residuals r: scale σ = max(1.4826·MAD, sigmaFloor), tuning
/// constants for 95 % efficiency at the normal (Huber 1.345σ, Cauchy 2.385σ). All ones for
/// RobustLoss::None.
Eigen::VectorXd robustWeights(RobustLoss loss, const Eigen::VectorXd &r, double sigmaFloor);

/// Levenberg–Marquardt with weights `base`, reweighted for `loss` (w = base·robustWeights of the
/// standardised residuals √base·r, σ floor sigmaFloor) until no weight moves by 1e-6 (at most 30
/// rounds; one for RobustLoss::None). `w` is the final weights. Returns the LM iterations in all,
/// or −1 if one round did not converge.
int solveRobust(const ResidualFunction &f, RobustLoss loss, int maxIterations,
                const Eigen::VectorXd &base, double sigmaFloor, Eigen::VectorXd &theta,
                Eigen::VectorXd &w);

} // namespace accelcal
