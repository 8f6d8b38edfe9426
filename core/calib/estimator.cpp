#include "core/calib/estimator.h"

#include "core/calib/lsq.h"
#include "core/calib/observations.h"
#include "core/io/strformat.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace accelcal {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRad = kPi / 180.0;
const char *const kAxis[3] = {"x", "y", "z"};
// Floors of the noise model, so that noise-free or heavily quantised data do not make
// combinations look determined that a real bench could never resolve: 1e-4 g per sample and
// 0.001° of placement error are better than any MEMS sensor and fixture.
constexpr double kRawSigmaFloor = lsq::kRawSigmaFloorG;
constexpr double kMinPlacementRad = 1e-3 * kRad;
constexpr double kMaxPlacementRad = 1.0 * kRad; ///< beyond a degree the fixture is not a fixture
const char *const kTerm[10] = {"x", "y", "z", "xy", "yz", "zx", "xx", "yy", "zz", ""};

using Eigen::MatrixXd;
using Eigen::VectorXd;
using lsq::Design;
using lsq::Solution;
using lsq::unvec;

std::vector<RowBlock> rowBlocks(const std::vector<TrialObservation> &obs,
                                const std::vector<RowNoise> &noise)
{
    std::vector<RowBlock> blocks;
    for (std::size_t k = 0; k < obs.size(); ++k)
        blocks.push_back(buildRows(obs[k], noise[k]));
    return blocks;
}

Design whiten(const std::vector<TrialObservation> &obs, const std::vector<RowNoise> &noise,
              const std::vector<double> &weight)
{
    return lsq::whiten(rowBlocks(obs, noise), weight);
}

} // namespace

std::string describe(ModelVariant v)
{
    switch (v) {
    case ModelVariant::Linear:
        return "linear";
    case ModelVariant::Quadratic:
        return "quadratic";
    case ModelVariant::QuadraticSpherePinned:
        return "quadratic (1 g sphere pinned)";
    }
    return {};
}

std::string parameterName(int i)
{
    const int col = i / 3, row = i % 3;
    if (col < 3)
        return strformat("T[%s,%s]", kAxis[row], kTerm[col]);
    if (col < 6)
        return strformat("A[%s,%s]", kAxis[row], kTerm[col]);
    if (col < 9)
        return strformat("S[%s,%s]", kAxis[row], kTerm[col]);
    return strformat("b[%s]", kAxis[row]);
}

MatrixXd variantMap(ModelVariant v)
{
    switch (v) {
    case ModelVariant::Quadratic:
        return MatrixXd::Identity(30, 30);
    case ModelVariant::Linear: {
        MatrixXd P = MatrixXd::Zero(30, 12);
        for (int k = 0; k < 9; ++k)
            P(k, k) = 1.0; // T
        for (int r = 0; r < 3; ++r)
            P(27 + r, 9 + r) = 1.0; // b
        return P;
    }
    case ModelVariant::QuadraticSpherePinned: {
        // Convention: Σ_i S_u[k,i] = 0 for every output k (normalised units), i.e. the
        // undeterminable isotropic part of S is zero; S_u[k,zz] = −S_u[k,xx] − S_u[k,yy].
        MatrixXd P = MatrixXd::Zero(30, 27);
        for (int k = 0; k < 24; ++k)
            P(k, k) = 1.0; // T, A, S[·,xx], S[·,yy]
        for (int r = 0; r < 3; ++r) {
            P(24 + r, 18 + r) = -1.0;
            P(24 + r, 21 + r) = -1.0;
            P(27 + r, 24 + r) = 1.0; // b
        }
        return P;
    }
    }
    return {};
}

FitResult fitSession(const SessionInfo &info, const SampleSeries &samples, const FitOptions &opt)
{
    FitResult res;
    lsq::PreparedTrials prep;
    if (!lsq::prepareTrials(info, samples, opt, res, prep))
        return res;
    const std::vector<std::size_t> &used = prep.used;
    const std::vector<TrialObservation> &obs = prep.obs;
    const Normalization &norm = prep.norm;

    // Start from the nominal sensor: f ≈ (g/s)·(E − c).
    const double g = info.gravity;
    SensorModel current =
        SensorModel::fromBlocks(ModelKind::Linear, Mat3::Identity() * (g / norm.scale),
                                Mat3::Zero(), Mat3::Zero(), -(g / norm.scale) * norm.centre);
    const bool estimateSp = opt.fixturePrecisionDeg < 0.0;
    double sp = (estimateSp ? 0.1 : opt.fixturePrecisionDeg) * kRad;
    double sm = 0.0; // static model error (m/s², isotropic), estimated from the residuals
    std::vector<double> weight(obs.size(), 1.0);
    auto noiseModels = [&]() {
        std::vector<RowNoise> nm(obs.size());
        for (std::size_t k = 0; k < obs.size(); ++k) {
            nm[k].jacobian = current.jacobian(obs[k].restMeanRaw);
            nm[k].placementSigmaRad = std::max(sp, kMinPlacementRad);
            nm[k].caliperSigmaM = std::max(opt.caliperSigmaMm, 1e-3) * 1e-3;
            nm[k].gravity = g;
            nm[k].rawSigmaFloor = kRawSigmaFloor * norm.scale;
            nm[k].staticModelSigma = sm;
        }
        return nm;
    };

    // Choose the model: the richest that the trials determine (or the one asked for).
    Design design = whiten(obs, noiseModels(), weight);
    const bool chosen = lsq::chooseVariant(design, opt, res);
    res.noiseG = lsq::medianNoiseG(obs, norm);
    if (!chosen)
        return res;

    // Iteratively reweighted solution: noise mapped through the current model, placement
    // precision re-estimated from the static residuals, robust trial weights.
    const MatrixXd P = variantMap(res.variant);
    Solution sol;
    for (int iter = 0; iter < 8; ++iter) {
        const std::vector<RowNoise> nm = noiseModels();
        design = whiten(obs, nm, weight);
        sol = lsq::solve(design, P);
        SensorModel next;
        next.kind = res.variant == ModelVariant::Linear ? ModelKind::Linear : ModelKind::Quadratic;
        next.theta = norm.toRaw(unvec(sol.theta30));
        if (std::abs(next.T().determinant()) > 0.0 && next.theta.allFinite())
            current = next;
        const VectorXd r = design.A * sol.theta30 - design.y;
        for (std::size_t k = 0; k < obs.size(); ++k) {
            TrialFit &tf = res.trials[used[k]];
            tf.normalisedResidual =
                std::sqrt(r.segment(design.start[k], design.count[k]).squaredNorm() /
                          static_cast<double>(design.count[k]) / weight[k]);
        }
        // Variance components from the static residuals: along gravity they show what the
        // model cannot explain (σ_m, isotropic); across it, that plus the placement error.
        {
            double numPar = 0.0, numPerp = 0.0, wsum = 0.0;
            for (std::size_t k = 0; k < obs.size(); ++k) {
                const Vec3 rs =
                    (unvec(sol.theta30) * obs[k].phiBar) - obs[k].R.transpose() * Vec3(0.0, 0.0, g);
                const Vec3 up = obs[k].R.transpose() * Vec3::UnitZ();
                const Mat3 perp = Mat3::Identity() - up * up.transpose();
                const Vec3 sig = obs[k].restSigmaRaw.cwiseMax(nm[k].rawSigmaFloor);
                const Vec3 fl = obs[k].restMeanFloorRaw;
                const Vec3 meanVar = sig.cwiseProduct(sig) / obs[k].restCount + fl.cwiseProduct(fl);
                const Mat3 sn = nm[k].jacobian * meanVar.asDiagonal() * nm[k].jacobian.transpose();
                const double par = up.dot(rs);
                numPar += weight[k] * (par * par - up.dot(sn * up));
                numPerp += weight[k] * ((perp * rs).squaredNorm() - (perp * sn).trace());
                wsum += weight[k];
            }
            const double rows = static_cast<double>(design.A.rows());
            const double p = static_cast<double>(P.cols());
            const double dofCorrection = rows / std::max(1.0, rows - p);
            const double sm2 = std::max(0.0, numPar / wsum * dofCorrection);
            // Damped updates: a model that cannot fit (or a bad start) must not talk itself into
            // a sloppy fixture, which would free the rotation and feed on itself.
            sm = iter == 0 ? std::min(std::sqrt(sm2), 1.0)
                           : std::clamp(std::sqrt(sm2), sm / 4.0, std::max(sm * 4.0, 1e-6));
            if (estimateSp) {
                const double sp2 =
                    std::max(0.0, (numPerp / wsum * dofCorrection - 2.0 * sm2) / (2.0 * g * g));
                sp = std::clamp(std::sqrt(sp2), std::max(kMinPlacementRad, sp / 2.0),
                                std::min(kMaxPlacementRad, sp * 2.0));
            }
        }
        if (opt.robust) {
            const double s = lsq::robustScale(res.trials);
            for (std::size_t k = 0; k < obs.size(); ++k) {
                const double z = res.trials[used[k]].normalisedResidual / s;
                weight[k] = z > 2.0 ? 4.0 / (z * z) : 1.0;
            }
        }
    }
    res.fixturePrecisionDeg = sp / kRad;
    res.fixturePrecisionEstimated = estimateSp;
    res.staticModelErrorMps2 = sm;
    if (sm > 10.0 * kRawSigmaFloor * g)
        res.notes.push_back(strformat("the static poses disagree with the model by %.3g m/s² "
                                      "(1σ) beyond their noise: weighted accordingly",
                                      sm));

    // Results, residuals, flags.
    const Theta thetaU = unvec(sol.theta30);
    res.model = current;
    res.model.kind = res.variant == ModelVariant::Linear ? ModelKind::Linear : ModelKind::Quadratic;
    res.model.theta = norm.toRaw(thetaU);
    lsq::finishCovariance(res, sol, design, P, norm);

    const double scale = lsq::robustScale(res.trials);
    double ss = 0.0, sd = 0.0;
    int nd = 0;
    for (std::size_t k = 0; k < obs.size(); ++k) {
        TrialFit &tf = res.trials[used[k]];
        const TrialObservation &o = obs[k];
        tf.weight = weight[k];
        tf.staticResidual = thetaU * o.phiBar - o.R.transpose() * Vec3(0.0, 0.0, g);
        ss += tf.staticResidual.squaredNorm();
        if (o.slide) {
            tf.velocityResidualMmps = 1e3 * (o.R * (thetaU * o.V));
            tf.displacementResidualMm =
                1e3 * (o.R * (thetaU * o.D)) - Vec3(o.distanceM * 1e3, 0.0, 0.0);
            sd += tf.displacementResidualMm.squaredNorm();
            ++nd;
        }
        tf.flagged = tf.normalisedResidual / scale > opt.flagThreshold;
    }
    res.information = design.A.transpose() * design.A;
    res.rmsStaticMps2 = std::sqrt(ss / static_cast<double>(obs.size()));
    res.rmsDisplacementMm = nd > 0 ? std::sqrt(sd / nd) : 0.0;
    res.determined = true;
    return res;
}

} // namespace accelcal
