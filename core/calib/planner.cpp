#include "core/calib/planner.h"

#include "core/model/constants.h"

#include "core/calib/observations.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace accelcal {

namespace {

double logDet(const Eigen::MatrixXd &m)
{
    const Eigen::LLT<Eigen::MatrixXd> llt(m);
    const Eigen::MatrixXd L = llt.matrixL();
    return 2.0 * L.diagonal().array().log().sum();
}

} // namespace

Eigen::MatrixXd predictedInformation(const PlannedTrial &t, double noiseG, double placementDeg,
                                     double gravity, double rateHz)
{
    const TrialObservation o =
        syntheticObservation(t.placement.R, t.kind == TrialKind::Slide, t.distanceMm, t.durationS,
                             rateHz, noiseG, gravity);
    RowNoise nm;
    nm.jacobian = Mat3::Identity() * gravity; // ideal sensor in normalised units: f = g·u
    nm.placementSigmaRad = std::max(placementDeg, 1e-3) * kDegToRad;
    nm.gravity = gravity;
    const RowBlock rb = buildRows(o, nm);
    const Eigen::LLT<Eigen::MatrixXd> llt(rb.C);
    const Eigen::MatrixXd W = llt.matrixL().solve(rb.X);
    return W.transpose() * W;
}

std::vector<RankedPlacement> rankNextPlacements(const FitResult &current,
                                                const std::vector<PlannedTrial> &candidates,
                                                double gravity, double rateHz)
{
    const double tol = current.toleranceMps2 > 0.0 ? current.toleranceMps2 : 0.01;
    Eigen::MatrixXd F =
        current.information.size() == 900 ? current.information : Eigen::MatrixXd::Zero(30, 30);
    F.diagonal().array() += 1.0 / (tol * tol);
    const double base = logDet(F);
    const double noise = current.noiseG > 0.0 ? current.noiseG : 3e-4;
    const double placement = current.fixturePrecisionDeg > 0.0 ? current.fixturePrecisionDeg : 0.1;
    std::vector<RankedPlacement> out;
    for (const PlannedTrial &c : candidates) {
        const Eigen::MatrixXd Fc = predictedInformation(c, noise, placement, gravity, rateHz);
        out.push_back({c, logDet(F + Fc) - base});
    }
    std::stable_sort(
        out.begin(), out.end(),
        [](const RankedPlacement &a, const RankedPlacement &b) { return a.gain > b.gain; });
    return out;
}

} // namespace accelcal
