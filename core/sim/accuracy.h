#pragma once
/// \file accuracy.h
/// The accuracy matrix (docs/physics.md, "Accuracy matrix"): simulated sessions of the
/// recommended plan, fitted exactly as `accelcal fit` does, judged against the simulator's truth.
/// Per session: the fraction of trials accepted; the per-axis MSE of the calibrated output against
/// the truth over the 0.9–1.1 g shell (m/s², fixture frame); the coverage of the reported 1σ
/// (the fraction of |error|/σ within 1 and 2, σ from the parameter covariance); whether the fit
/// refused to export; and whether an exported fit is wrong (an error over 5σ somewhere on the
/// shell, or an MSE above the paper's Table 1, 0.00145, 0.00576, 0.0315 (m/s²)², that is also
/// over 4 times the MSE the fit predicted: a fit less precise than the paper that says so is
/// imprecise, not wrong).

#include "core/calib/estimator.h"
#include "core/sim/operator.h"

#include <cstdint>
#include <string>
#include <vector>

namespace accelcal::sim {

struct AccuracyCase
{
    std::string sensor = "mpu6050";
    OperatorKind op = OperatorKind::Gentle;
    double placementErrorDeg = 0.3;
    std::uint64_t seed = 1;
};

struct AccuracyOutcome
{
    int trials = 0, accepted = 0;
    bool determined = false, exported = false, wrong = false;
    std::string why;                     ///< refusal or the reason the export is wrong
    Vec3 mse = Vec3::Zero();             ///< (m/s²)² per axis over the shell (exported fits)
    double within1 = 0.0, within2 = 0.0; ///< coverage fractions (exported fits)
    double worstZ = 0.0;                 ///< largest |error|/σ on the shell
};

/// The paper's Table 1 MSE per axis, (m/s²)².
Vec3 paperTable1Mse();

/// Simulates and fits one case (recommended plan; bench defaults of `accelcal simulate`).
AccuracyOutcome runAccuracyCase(const AccuracyCase &c, const FitOptions &opt = {});

/// Error statistics of `fit` against `truth` over `points` random points of the 0.9–1.1 g shell.
AccuracyOutcome judgeAgainstTruth(const FitResult &fit, const SensorModel &truth, double gravity,
                                  std::uint64_t seed, int points = 600);

/// The fraction of (orientation, output axis) pairs over `points` random orientations at 1 g
/// (`gravity`, m/s²) whose true error |f̂(E) − f| exceeds the U the fit states there
/// (expandedUncertaintyAt(), k as stated), E the true sensor's raw reading for f.
double fractionOutsideU(const FitResult &fit, const SensorModel &truth, double gravity,
                        std::uint64_t seed, int points = 300);

} // namespace accelcal::sim
