#include "core/calib/planner.h"

#include "core/model/constants.h"

#include "core/calib/observations.h"

#include "core/calib/expanded_uncertainty.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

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

namespace {

/// The current information regularised as the D-optimal gain judges it, and the noise and
/// fixture precision the predicted trials assume.
struct RankingBasis
{
    Eigen::MatrixXd F; ///< F + λI, λ = 1/tol²
    double base = 0.0; ///< log det of it
    double noise = 3e-4, placementDeg = 0.1;
};

RankingBasis rankingBasis(const FitResult &current)
{
    RankingBasis b;
    const double tol = current.toleranceMps2 > 0.0 ? current.toleranceMps2 : 0.01;
    b.F = current.information.size() == 900 ? current.information : Eigen::MatrixXd::Zero(30, 30);
    b.F.diagonal().array() += 1.0 / (tol * tol);
    b.base = logDet(b.F);
    if (current.noiseG > 0.0)
        b.noise = current.noiseG;
    if (current.fixturePrecisionDeg > 0.0)
        b.placementDeg = current.fixturePrecisionDeg;
    return b;
}

/// (PᵀXP)⁺ by its eigen-decomposition (eigenvalues below 1e-12 of the largest dropped).
Eigen::MatrixXd projectedPseudoInverse(const Eigen::MatrixXd &P, const Eigen::MatrixXd &X)
{
    const Eigen::MatrixXd M = P.transpose() * X * P;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es((M + M.transpose()) / 2.0);
    const Eigen::VectorXd &l = es.eigenvalues();
    const double top = l.cwiseAbs().maxCoeff();
    Eigen::VectorXd inv(l.size());
    for (Eigen::Index i = 0; i < l.size(); ++i)
        inv[i] = l[i] > 1e-12 * top ? 1.0 / l[i] : 0.0;
    return es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

} // namespace

std::vector<RankedPlacement> rankNextPlacements(const FitResult &current,
                                                const std::vector<PlannedTrial> &candidates,
                                                double gravity, double rateHz)
{
    const RankingBasis b = rankingBasis(current);
    std::vector<RankedPlacement> out;
    for (const PlannedTrial &c : candidates) {
        const Eigen::MatrixXd Fc =
            predictedInformation(c, b.noise, b.placementDeg, gravity, rateHz);
        out.push_back({c, logDet(b.F + Fc) - b.base});
    }
    std::stable_sort(
        out.begin(), out.end(),
        [](const RankedPlacement &x, const RankedPlacement &y) { return x.gain > y.gain; });
    return out;
}

UncertaintyPredictor::UncertaintyPredictor(const FitResult &fit, int directions)
{
    if (!fit.determined || !fit.covariance.allFinite() || fit.information.size() != 900 ||
        !fit.information.allFinite())
        return;
    m_P = variantMap(fit.variant);
    m_F = fit.information;
    const Mat30 K = fit.normalization.vecMap();
    const Eigen::MatrixXd Minv = projectedPseudoInverse(m_P, m_F);
    const Eigen::MatrixXd PK = m_P.transpose() * K.transpose(); // p × 30
    const int n = std::max(50, directions);
    m_Z.resize(m_P.cols(), 3 * n);
    m_paramVar.resize(3 * n);
    m_modelVar.resize(3 * n);
    int used = 0;
    const double g = fit.gravity;
    for (int i = 0; i < n; ++i) {
        Vec3 e;
        if (!invertModel(fit.model, g * fibonacciDirection(i, n), e, 1e-9 * g))
            return; // the fit's own U is refused there too (expanded_uncertainty.h)
        const Regressor phi = regressor(e);
        const Vec3 u = fit.normalization.normalise(e);
        const double off =
            fit.sphereConventionSigma * std::abs((fit.model.apply(e) / g).squaredNorm() - 1.0);
        const Vec3 quad2 = fit.unmodelledQuadraticVariance(u);
        for (int r = 0; r < 3; ++r) {
            Eigen::Matrix<double, 30, 1> w = Eigen::Matrix<double, 30, 1>::Zero();
            double v = 0.0;
            for (int a = 0; a < 10; ++a) {
                w[3 * a + r] = phi[a];
                for (int b = 0; b < 10; ++b)
                    v += phi[a] * phi[b] * fit.covariance(3 * a + r, 3 * b + r);
            }
            m_Z.col(used) = PK * w;
            m_paramVar[used] = std::max(0.0, v);
            m_modelVar[used] =
                fit.staticModelErrorMps2 * fit.staticModelErrorMps2 + off * off + quad2[r];
            ++used;
        }
    }
    m_currentQ = (m_Z.cwiseProduct(Minv * m_Z)).colwise().sum().transpose();
    m_dof = fit.effectiveDof;
    m_mounts = std::max(1, fit.mounts);
    m_valid = true;
    m_current = coverageFactorFor(m_dof) * std::sqrt((m_paramVar + m_modelVar).maxCoeff());
    m_modelFloor = coverageFactorFor(std::numeric_limits<double>::infinity()) *
                   std::sqrt(m_modelVar.maxCoeff());
}

double UncertaintyPredictor::worstMps2(const Eigen::MatrixXd &added, int addedMounts) const
{
    if (!m_valid)
        return std::numeric_limits<double>::infinity();
    const Eigen::MatrixXd Minv = projectedPseudoInverse(m_P, m_F + added);
    const Eigen::VectorXd q = (m_Z.cwiseProduct(Minv * m_Z)).colwise().sum().transpose();
    double worst = 0.0;
    for (Eigen::Index j = 0; j < q.size(); ++j) {
        const double ratio = m_currentQ[j] > 0.0 ? std::min(1.0, q[j] / m_currentQ[j]) : 1.0;
        worst = std::max(worst, m_modelVar[j] + m_paramVar[j] * ratio);
    }
    const double dof = m_dof * static_cast<double>(m_mounts + std::max(0, addedMounts)) / m_mounts;
    return coverageFactorFor(dof) * std::sqrt(worst);
}

std::vector<PredictedPlacement> rankByPredictedU(const FitResult &fit,
                                                 const UncertaintyPredictor &predictor,
                                                 const std::vector<PlannedTrial> &candidates,
                                                 double gravity, double rateHz)
{
    const RankingBasis b = rankingBasis(fit);
    std::vector<PredictedPlacement> out;
    for (const PlannedTrial &c : candidates) {
        const Eigen::MatrixXd Fc =
            predictedInformation(c, b.noise, b.placementDeg, gravity, rateHz);
        out.push_back({c, predictor.worstMps2(Fc, 1), logDet(b.F + Fc) - b.base});
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const PredictedPlacement &x, const PredictedPlacement &y) {
                         if (x.uMps2 != y.uMps2)
                             return x.uMps2 < y.uMps2;
                         return x.gain > y.gain;
                     });
    return out;
}

} // namespace accelcal
