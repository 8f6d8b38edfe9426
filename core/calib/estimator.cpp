#include "core/calib/estimator.h"

#include "core/model/constants.h"

#include "core/base/strformat.h"
#include "core/calib/consistency.h"
#include "core/calib/expanded_uncertainty.h"
#include "core/calib/lsq.h"
#include "core/calib/observations.h"
#include "core/parts/parts.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace accelcal {

namespace {
// Floors of the noise model, so that noise-free or heavily quantised data do not make
// combinations look determined that a real bench could never resolve: 1e-4 g per sample and
// 0.001° of placement error are better than any MEMS sensor and fixture.
constexpr double kRawSigmaFloor = lsq::kRawSigmaFloorG;
constexpr double kMinPlacementRad = 1e-3 * kDegToRad;
/// Beyond 3° (1σ per axis) the fixture is not a fixture: an estimate that runs into this bound
/// means wrong placements (consistency.h).
constexpr double kMaxPlacementRad = 3.0 * kDegToRad;
/// Upper bound of the static model error, m/s² (half a g: far beyond any consistent fit).
constexpr double kMaxModelErrorMps2 = 4.9;
/// Largest leverage a rest's residual is corrected for (r²/(1 − h)): a rest the fit takes almost
/// wholly tells almost nothing about the variance components.
constexpr double kMaxLeverage = 0.95;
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

/// The whitened design with one block per mount (lsq::mergeMounts): a mount's trials share
/// their placement error.
Design whiten(const std::vector<TrialObservation> &obs, const std::vector<RowNoise> &noise,
              const std::vector<double> &weight, const std::vector<int> &mountOf)
{
    const double sp = noise.empty() ? 0.0 : noise.front().placementSigmaRad;
    const std::vector<RowBlock> merged =
        lsq::mergeMounts(rowBlocks(obs, noise), mountOf, sp * sp, weight);
    return lsq::whiten(merged, std::vector<double>(merged.size(), 1.0));
}

/// √(χ²/rows) of each trial's own rows at vec(Θ_u) = theta30, whitened by the trial's own
/// covariance (its marginal one: what it shares with its mount's other trials included).
std::vector<double> normalisedResiduals(const std::vector<TrialObservation> &obs,
                                        const std::vector<RowNoise> &noise, const VectorXd &theta30)
{
    std::vector<double> out;
    for (std::size_t k = 0; k < obs.size(); ++k) {
        const RowBlock rb = buildRows(obs[k], noise[k]);
        const Eigen::LLT<MatrixXd> llt(rb.C);
        const VectorXd z = llt.matrixL().solve(rb.y - rb.X * theta30);
        out.push_back(std::sqrt(z.squaredNorm() / static_cast<double>(z.size())));
    }
    return out;
}

using lsq::undeterminedDirections;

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

std::string toString(ModelChoice m)
{
    switch (m) {
    case ModelChoice::Linear:
        return "linear";
    case ModelChoice::Quadratic:
        return "quadratic";
    case ModelChoice::Auto:
        break;
    }
    return "auto";
}

bool parseModelChoice(const std::string &text, ModelChoice &out)
{
    for (ModelChoice m : {ModelChoice::Auto, ModelChoice::Linear, ModelChoice::Quadratic})
        if (text == toString(m)) {
            out = m;
            return true;
        }
    return false;
}

std::string parameterName(int i)
{
    const int col = i / 3, row = i % 3;
    if (col < 3)
        return strformat("T[%s,%s]", kAxisName[row], kTerm[col]);
    if (col < 6)
        return strformat("A[%s,%s]", kAxisName[row], kTerm[col]);
    if (col < 9)
        return strformat("S[%s,%s]", kAxisName[row], kTerm[col]);
    return strformat("b[%s]", kAxisName[row]);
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

Vec3 FitResult::unmodelledQuadraticVariance(const Vec3 &u) const
{
    if (unmodelledSigmas.size() != 18)
        return Vec3::Zero();
    const Regressor phi = regressor(u);
    const bool leak = unmodelledLeak.rows() == 30 && unmodelledLeak.cols() == 18;
    Vec3 v;
    for (int r = 0; r < 3; ++r) {
        Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(18);
        if (leak)
            for (int a = 0; a < 10; ++a)
                g += phi[a] * unmodelledLeak.row(3 * a + r);
        else
            for (int j = 0; j < 18; ++j)
                g[j] = (9 + j) % 3 == r ? phi[(9 + j) / 3] : 0.0;
        v[r] = g.cwiseProduct(unmodelledSigmas.transpose()).squaredNorm();
    }
    return v;
}

Vec3 FitResult::outputSigma(const Vec3 &e) const
{
    const Regressor phi = regressor(e);
    const Vec3 u = normalization.normalise(e);
    const double magnitude2 = (model.apply(e) / gravity).squaredNorm();
    const double off = sphereConventionSigma * std::abs(magnitude2 - 1.0);
    const Vec3 quad2 = unmodelledQuadraticVariance(u);
    Vec3 out;
    for (int r = 0; r < 3; ++r) {
        double v = staticModelErrorMps2 * staticModelErrorMps2 + off * off + quad2[r];
        for (int a = 0; a < 10; ++a)
            for (int b = 0; b < 10; ++b)
                v += phi[a] * phi[b] * covariance(3 * a + r, 3 * b + r);
        out[r] = std::sqrt(std::max(0.0, v));
    }
    return out;
}

std::string FitResult::whyNotExportable() const
{
    if (!determined)
        return refusal.english();
    std::string why;
    if (!converged)
        why = notConvergedDiagnosis().english();
    for (const Diagnosis &i : inconsistencies)
        why += (why.empty() ? "" : "; ") + i.english();
    if (!why.empty() && !advice.empty())
        why += ". What to do: " + adviceText();
    if (precisionShortfall)
        why += (why.empty() ? "" : ". ") + precisionShortfall->english();
    return why;
}

namespace {

/// The noise of every trial's rows for the current state of the iteration.
struct NoiseState
{
    double sp = 0.1 * kDegToRad; ///< placement precision, rad
    double sm = 0.0;             ///< static model error, m/s²
};

std::vector<RowNoise> rowNoise(const std::vector<TrialObservation> &obs, const SensorModel &model,
                               const NoiseState &st, const FitOptions &opt,
                               const Normalization &norm, double g)
{
    std::vector<RowNoise> nm(obs.size());
    for (std::size_t k = 0; k < obs.size(); ++k) {
        nm[k].jacobian = model.jacobian(obs[k].restMeanRaw);
        nm[k].placementSigmaRad = std::max(st.sp, kMinPlacementRad);
        nm[k].caliperSigmaM = std::max(opt.caliperSigmaMm, 1e-3) * 1e-3;
        nm[k].gravity = g;
        nm[k].rawSigmaFloor = kRawSigmaFloor * norm.scale;
        nm[k].staticModelSigma = st.sm;
        // The static rows in the magnitude basis, along f as the current model reads it.
        const Vec3 f = model.apply(obs[k].restMeanRaw);
        if (f.allFinite() && f.norm() > 0.0)
            nm[k].measuredDirection = f / f.norm();
    }
    return nm;
}

/// Moment estimates of the variance components from the static residuals (docs/physics.md,
/// "Variance components"): the magnitude |f| − g shows what the model cannot explain (σ_m²,
/// isotropic), as a rotation leaves it unchanged; across gravity they show that plus the
/// placement error (2·g²·σ_p² for two tilt axes). Each residual's expected square is its rows'
/// variance less what the fit takes of it, E[r·rᵀ] = C − X·Σ·Xᵀ (Σ = `cov30`, the solution's
/// covariance of vec(Θ_u)): each squared residual is divided by 1 − h, h its leverage (the share
/// of its variance the fit takes, per rest, along and across gravity), so that the estimates are
/// unbiased on any plan (a global rows/(rows − params) factor is not: the rests carry more of the
/// fit's leverage than the slides' rows). Sets `dofSp` to the degrees of freedom of σ_p².
NoiseState varianceComponents(const std::vector<TrialObservation> &obs,
                              const std::vector<RowNoise> &nm, const std::vector<double> &weight,
                              const Theta &thetaU, const MatrixXd &cov30,
                              const std::vector<int> &mountOf, double g, bool estimateSp,
                              const NoiseState &current, double *dofSp = nullptr)
{
    double numPar = 0.0, numPerp = 0.0, wsum = 0.0;
    const int mounts = mountOf.empty() ? 0 : *std::max_element(mountOf.begin(), mountOf.end()) + 1;
    std::vector<double> kept(static_cast<std::size_t>(mounts), 0.0), members(kept);
    const double sp2 = current.sp * current.sp, sm2 = current.sm * current.sm;
    for (std::size_t k = 0; k < obs.size(); ++k) {
        const Vec3 fk = thetaU * obs[k].phiBar;
        const Vec3 rs = fk - obs[k].R.transpose() * Vec3(0.0, 0.0, g);
        const Vec3 up = obs[k].R.transpose() * Vec3::UnitZ();
        const Mat3 perp = Mat3::Identity() - up * up.transpose();
        const Vec3 sig = obs[k].restSigmaRaw.cwiseMax(nm[k].rawSigmaFloor);
        const Vec3 fl = obs[k].restMeanFloorRaw;
        const Vec3 meanVar = sig.cwiseProduct(sig) / obs[k].restCount + fl.cwiseProduct(fl);
        const Mat3 sn = nm[k].jacobian * meanVar.asDiagonal() * nm[k].jacobian.transpose();
        // X·Σ·Xᵀ of the rest's three rows Θ·φ̄ (nominal frame).
        Mat3 V = Mat3::Zero();
        for (int a = 0; a < 10; ++a)
            for (int b = 0; b < 10; ++b)
                V += obs[k].phiBar[a] * obs[k].phiBar[b] * cov30.block<3, 3>(3 * a, 3 * b);
        const double par = fk.norm() - g;
        const Vec3 along = fk.normalized();
        // The leverage of the rest's rows along and across gravity: the share of their variance
        // the fit takes, h = (X·Σ·Xᵀ) / C projected; the residual keeps 1 − h of it.
        const double parC = along.dot(sn * along) + sm2;
        const double perpC = (perp * sn).trace() + 2.0 * g * g * sp2 + 2.0 * sm2;
        const double hPar =
            parC > 0.0 ? std::clamp(along.dot(V * along) / parC, 0.0, kMaxLeverage) : 0.0;
        const double hPerp =
            perpC > 0.0 ? std::clamp((perp * V * perp).trace() / perpC, 0.0, kMaxLeverage) : 0.0;
        numPar += weight[k] * (par * par / (1.0 - hPar) - along.dot(sn * along));
        numPerp += weight[k] * ((perp * rs).squaredNorm() / (1.0 - hPerp) - (perp * sn).trace());
        wsum += weight[k];
        const std::size_t m = static_cast<std::size_t>(mountOf[k]);
        kept[m] += 1.0 - hPerp;
        members[m] += 1.0;
    }
    const double sm2Next = std::max(0.0, numPar / wsum);
    NoiseState next = current;
    next.sm = std::min(std::sqrt(sm2Next), kMaxModelErrorMps2);
    if (estimateSp) {
        const double sp2Next = std::max(0.0, (numPerp / wsum - 2.0 * sm2Next) / (2.0 * g * g));
        next.sp = std::clamp(std::sqrt(sp2Next), kMinPlacementRad, kMaxPlacementRad);
    }
    if (dofSp) {
        // Two components across gravity per mount (its trials repeat one δ), less the leverage.
        *dofSp = 0.0;
        for (std::size_t m = 0; m < kept.size(); ++m)
            if (members[m] > 0.0)
                *dofSp += 2.0 * kept[m] / members[m];
    }
    return next;
}

/// Largest 1σ (m/s²) of the outputs of a fit with covariance `cov30` (normalised units) over
/// directions of the 1 g sphere.
double sphereSigma(const MatrixXd &cov30)
{
    double worst = 0.0;
    constexpr int n = 100;
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n;
        const double rho = std::sqrt(1.0 - z * z);
        const Regressor phi =
            regressor(Vec3(rho * std::cos(2.399963 * i), rho * std::sin(2.399963 * i), z));
        for (int r = 0; r < 3; ++r) {
            double v = 0.0;
            for (int a = 0; a < 10; ++a)
                for (int b = 0; b < 10; ++b)
                    v += phi[a] * phi[b] * cov30(3 * a + r, 3 * b + r);
            worst = std::max(worst, std::sqrt(std::max(0.0, v)));
        }
    }
    return worst;
}

/// FitResult::covarianceBySource (docs/physics.md §7): each mount's row covariance C (its trials'
/// rows, lsq::mergeMounts) is split by source by building its rows again with that source off (C
/// is a sum of one term per source, so the difference is that term, exactly); the sensor noise is
/// what remains. `cov30` is the solution's covariance of vec(Θ_u) (normalised, unscaled), `nm`,
/// `weight` and `mountOf` those of the solve; `scale` the χ²/dof factor applied to the covariance
/// (1: none).
CovarianceBySource splitCovariance(const std::vector<TrialObservation> &obs,
                                   const std::vector<RowNoise> &nm,
                                   const std::vector<double> &weight,
                                   const std::vector<int> &mountOf, const MatrixXd &cov30,
                                   const Normalization &norm, double scale)
{
    enum { Fixture, Caliper, Integration, Model, Noise, Count };
    const double sp2 =
        nm.empty() ? 0.0 : nm.front().placementSigmaRad * nm.front().placementSigmaRad;
    // Every mount's rows with source `off` switched off (Count: none).
    const auto mountRows = [&](int off) {
        std::vector<RowBlock> blocks;
        for (std::size_t k = 0; k < obs.size(); ++k) {
            RowNoise n = nm[k];
            TrialObservation o = obs[k];
            if (off == Fixture)
                n.placementSigmaRad = 0.0;
            if (off == Caliper)
                n.caliperSigmaM = 0.0;
            if (off == Model)
                n.staticModelSigma = 0.0;
            if (off == Integration) {
                o.quadratureV.setZero();
                o.quadratureD.setZero();
            }
            blocks.push_back(buildRows(o, n));
        }
        return lsq::mergeMounts(blocks, mountOf, off == Fixture ? 0.0 : sp2, weight);
    };
    const std::vector<RowBlock> full = mountRows(Count);
    std::vector<std::vector<RowBlock>> without(Noise);
    for (int s = 0; s < Noise; ++s)
        without[static_cast<std::size_t>(s)] = mountRows(s);
    std::vector<MatrixXd> H(Count, MatrixXd::Zero(30, 30));
    for (std::size_t m = 0; m < full.size(); ++m) {
        std::vector<MatrixXd> part(Count);
        part[Noise] = full[m].C;
        for (int s = 0; s < Noise; ++s) {
            part[static_cast<std::size_t>(s)] =
                full[m].C - without[static_cast<std::size_t>(s)][m].C;
            part[Noise] -= part[static_cast<std::size_t>(s)];
        }
        // As lsq::whiten: Z = L⁻¹X with C = LLᵀ; then Xᵀ C⁻¹ C_s C⁻¹ X = Zᵀ (L⁻¹ C_s L⁻ᵀ) Z (the
        // rows carry √weight already).
        const Eigen::LLT<MatrixXd> llt(full[m].C);
        const MatrixXd Z = llt.matrixL().solve(full[m].X);
        for (int s = 0; s < Count; ++s) {
            const MatrixXd LiC = llt.matrixL().solve(part[static_cast<std::size_t>(s)]);
            const MatrixXd W = llt.matrixL().solve(LiC.transpose()); // L⁻¹ C_s L⁻ᵀ (symmetric)
            H[static_cast<std::size_t>(s)].noalias() += Z.transpose() * W * Z;
        }
    }
    const Mat30 K = norm.vecMap();
    const auto raw = [&](const MatrixXd &h) {
        const Mat30 c = K * (cov30 * h * cov30) * K.transpose();
        return Mat30((c + c.transpose()) / 2.0);
    };
    CovarianceBySource out;
    out.available = true;
    out.noise = raw(H[Noise]);
    out.fixture = raw(H[Fixture]);
    out.caliper = raw(H[Caliper]);
    out.integration = raw(H[Integration]);
    out.modelError = raw(H[Model]);
    if (scale != 1.0)
        out.excess = (scale - 1.0) *
                     (out.noise + out.fixture + out.caliper + out.integration + out.modelError);
    return out;
}

/// The part's nonlinearity as the Type B prior of the quadratic terms (FitOptions): the own-axis
/// bound q (m/s² per g² at the session's range) and the cross fraction.
struct NonlinearityPrior
{
    double ownQ = 0.049, cross = 0.02;
};

NonlinearityPrior nonlinearityPrior(const SessionInfo &info, const FitOptions &opt)
{
    NonlinearityPrior p;
    const PartDatasheet *part = info.part.empty() ? nullptr : findPart(info.part);
    if (opt.nonlinearityBoundMps2PerG2 >= 0.0)
        p.ownQ = opt.nonlinearityBoundMps2PerG2;
    else if (part)
        // N % of a full scale that the nominal scale sets: q ∝ 1/F ∝ the scale (raw per g).
        p.ownQ = part->nonlinearityMps2PerG2 *
                 (info.nominalScale > 0.0 ? info.nominalScale / part->unitsPerG : 1.0);
    if (opt.crossNonlinearityFraction >= 0.0)
        p.cross = opt.crossNonlinearityFraction;
    else if (part)
        p.cross = part->crossAxisTol;
    return p;
}

/// FitResult::unmodelledLeak from the information F of vec(Θ_u) (normalised units).
MatrixXd unmodelledLeak(const MatrixXd &F)
{
    const MatrixXd L = variantMap(ModelVariant::Linear);
    MatrixXd Q = MatrixXd::Zero(30, 18);
    for (int k = 0; k < 18; ++k)
        Q(9 + k, k) = 1.0; // A and S: vec(Θ_u) entries 9 … 26
    const MatrixXd LFL = L.transpose() * F * L;
    const Eigen::LDLT<MatrixXd> ldlt(LFL);
    if (ldlt.info() != Eigen::Success)
        return {};
    return Q - L * ldlt.solve(L.transpose() * F * Q);
}

/// The linear model from the rests alone, at known orientations: the iteration's start and the
/// reference the final fit is compared with. False when the rests do not determine it.
bool restsOnlyLinear(const std::vector<TrialObservation> &obs, const std::vector<int> &mountOf,
                     const FitOptions &opt, const Normalization &norm, double g, SensorModel &model,
                     double &sigma, double &modelError)
{
    std::vector<TrialObservation> rests(obs);
    for (TrialObservation &o : rests)
        o.slide = false;
    const SensorModel nominal =
        SensorModel::fromBlocks(ModelKind::Linear, Mat3::Identity() * (g / norm.scale),
                                Mat3::Zero(), Mat3::Zero(), -(g / norm.scale) * norm.centre);
    NoiseState st;
    st.sp = (opt.fixturePrecisionDeg < 0.0 ? 0.1 : opt.fixturePrecisionDeg) * kDegToRad;
    const std::vector<double> weight(rests.size(), 1.0);
    const MatrixXd P = variantMap(ModelVariant::Linear);
    SensorModel current = nominal;
    Solution sol;
    for (int iter = 0; iter < 2; ++iter) {
        const Design d = whiten(rests, rowNoise(rests, current, st, opt, norm, g), weight, mountOf);
        std::vector<double> sig;
        if (undeterminedDirections(d, P, opt.determinationTolMps2, sig).cols() > 0)
            return false;
        sol = lsq::solve(d, P);
        current.kind = ModelKind::Linear;
        current.theta = norm.toRaw(unvec(sol.theta30));
        if (!current.theta.allFinite())
            return false;
    }
    // Placement error is the main error of a rests-only fit: scale its covariance by χ²/dof so
    // the comparison allows what the fixture really does.
    const Design d = whiten(rests, rowNoise(rests, current, st, opt, norm, g), weight, mountOf);
    const double dof = static_cast<double>(d.A.rows()) - 12.0;
    const double chi2 = (d.A * sol.theta30 - d.y).squaredNorm();
    const double scale = dof > 0.0 ? std::max(1.0, chi2 / dof) : 1.0;
    model = current;
    sigma = sphereSigma(sol.cov30 * scale);
    modelError = varianceComponents(rests, rowNoise(rests, current, st, opt, norm, g), weight,
                                    unvec(sol.theta30), sol.cov30, mountOf, g, true, st)
                     .sm;
    return true;
}

FitResult fitWith(const SessionInfo &info, const SampleSeries &samples, const FitOptions &opt)
{
    FitResult res;
    res.gravity = info.gravity;
    lsq::PreparedTrials prep;
    if (!lsq::prepareTrials(info, samples, opt, res, prep))
        return res;
    const std::vector<std::size_t> &used = prep.used;
    const std::vector<TrialObservation> &obs = prep.obs;
    const Normalization &norm = prep.norm;
    const double g = info.gravity;

    // Start from the rests alone (the linear model at known orientations), or from the nominal
    // sensor f ≈ (g/s)·(E − c) when the rests do not determine it.
    SensorModel current =
        SensorModel::fromBlocks(ModelKind::Linear, Mat3::Identity() * (g / norm.scale),
                                Mat3::Zero(), Mat3::Zero(), -(g / norm.scale) * norm.centre);
    SensorModel start;
    double startSigma = 0.0, linearModelError = 0.0;
    const std::vector<int> &mountOf = prep.mountOf;
    res.mounts = prep.mounts;
    const bool haveStart =
        restsOnlyLinear(obs, mountOf, opt, norm, g, start, startSigma, linearModelError);
    if (haveStart)
        current = start;
    // A combination is worth fitting when its noise is below the error that leaving it out
    // causes (docs/physics.md, "Model choice"): the rests show the linear model's error along
    // gravity only (σ_m); across gravity it is absorbed into the placement estimate, so the
    // output vector is off by about √3·σ_m. Within the ceiling of determinationTolMps2.
    FitOptions chooseOpt = opt;
    const double leftOut = std::sqrt(3.0) * linearModelError;
    if (opt.model == ModelChoice::Auto && leftOut > opt.determinationFloorMps2)
        chooseOpt.determinationFloorMps2 = std::min(leftOut, opt.determinationTolMps2);
    const bool estimateSp = opt.fixturePrecisionDeg < 0.0;
    NoiseState st;
    st.sp = (estimateSp ? 0.1 : opt.fixturePrecisionDeg) * kDegToRad;
    std::vector<double> weight(obs.size(), 1.0);

    // Choose the model: the richest that the trials determine (or the one asked for).
    Design design = whiten(obs, rowNoise(obs, current, st, opt, norm, g), weight, mountOf);
    const bool chosen = lsq::chooseVariant(design, chooseOpt, res);
    res.noiseG = lsq::medianNoiseG(obs, norm);
    if (!chosen) {
        // At a fixture precision beyond what the stated σ was checked at, even a full plan may
        // leave combinations undetermined: the fixture, not the placements, is what is missing.
        if (!estimateSp && opt.fixturePrecisionDeg > opt.consistency.maxFixturePrecisionDeg)
            res.refusal = {DiagnosisCode::ModelNotDeterminedCoarseFixture,
                           {DiagnosisArg::cite(res.refusal),
                            DiagnosisArg::number(opt.fixturePrecisionDeg, 'f', 2)},
                           {}};
        return res;
    }
    if (chooseOpt.determinationFloorMps2 > opt.determinationFloorMps2)
        res.notes.push_back(
            {DiagnosisCode::FitNoteLinearModelError, {DiagnosisArg::number(leftOut, 'g', 3)}, {}});

    // Iteratively reweighted solution: noise mapped through the current model, the variance
    // components re-estimated from the static residuals (a bounded fixed point), robust trial
    // weights; until nothing changes by more than 1e-4 relative.
    const MatrixXd P = variantMap(res.variant);
    Solution sol;
    std::vector<RowNoise> solvedNoise; // the rows' noise and weights of the last solve
    std::vector<double> solvedWeight;
    res.converged = false;
    for (int iter = 0; iter < opt.maxIterations; ++iter) {
        res.iterations = iter + 1;
        const std::vector<RowNoise> nm = rowNoise(obs, current, st, opt, norm, g);
        design = whiten(obs, nm, weight, mountOf);
        sol = lsq::solve(design, P);
        solvedNoise = nm;
        solvedWeight = weight;
        SensorModel next;
        next.kind = res.variant == ModelVariant::Linear ? ModelKind::Linear : ModelKind::Quadratic;
        next.theta = norm.toRaw(unvec(sol.theta30));
        if (!next.theta.allFinite() || !(std::abs(next.T().determinant()) > 0.0))
            break; // not converged: refused below
        const double thetaChange = (next.theta - current.theta).norm() / current.theta.norm();
        current = next;
        const std::vector<double> zk = normalisedResiduals(obs, nm, sol.theta30);
        for (std::size_t k = 0; k < obs.size(); ++k)
            res.trials[used[k]].normalisedResidual = zk[k];
        const NoiseState ns =
            varianceComponents(obs, nm, weight, unvec(sol.theta30), sol.cov30, mountOf, g,
                               estimateSp, st, &res.fixturePrecisionDof);
        double change = thetaChange;
        change = std::max(change, std::abs(ns.sp - st.sp) / std::max(st.sp, kMinPlacementRad));
        change = std::max(change, std::abs(ns.sm - st.sm) / std::max(st.sm, 1e-4));
        st = ns;
        if (opt.robust) {
            const double s = lsq::robustScale(res.trials);
            for (std::size_t k = 0; k < obs.size(); ++k) {
                const double z = res.trials[used[k]].normalisedResidual / s;
                const double w = z > 2.0 ? 4.0 / (z * z) : 1.0;
                change = std::max(change, std::abs(w - weight[k]));
                weight[k] = w;
            }
        }
        if (iter > 0 && change < 1e-4) {
            res.converged = true;
            break;
        }
    }
    res.fixturePrecisionDeg = st.sp / kDegToRad;
    res.fixturePrecisionEstimated = estimateSp;
    if (!estimateSp)
        res.fixturePrecisionDof = 0.0;
    res.fixturePrecisionAtBound = estimateSp && st.sp >= kMaxPlacementRad * (1.0 - 1e-9);
    res.staticModelErrorMps2 = st.sm;
    const NonlinearityPrior nl = nonlinearityPrior(info, opt);
    if (res.variant == ModelVariant::QuadraticSpherePinned) // the mean of S[k,·]: 3 uniform ±q
        res.sphereConventionSigma =
            nl.ownQ / 3.0 * std::sqrt((1.0 + 2.0 * nl.cross * nl.cross) / 3.0);
    if (res.variant == ModelVariant::Linear) {
        res.unmodelledQuadraticSigma = nl.ownQ / std::sqrt(3.0);
        res.unmodelledSigmas.resize(18);
        for (int j = 0; j < 18; ++j) {
            const int a = (9 + j) / 3, r = (9 + j) % 3; // regressor 3 … 8, output
            res.unmodelledSigmas[j] = res.unmodelledQuadraticSigma * (a == 6 + r ? 1.0 : nl.cross);
        }
    }
    if (st.sm > 10.0 * kRawSigmaFloor * g)
        res.notes.push_back(
            {DiagnosisCode::FitNoteStaticModelError, {DiagnosisArg::number(st.sm, 'g', 3)}, {}});
    if (!res.converged)
        res.notes.push_back(
            {DiagnosisCode::FitNoteNotConverged, {DiagnosisArg::integer(res.iterations)}, {}});

    // Results, residuals, flags.
    const Theta thetaU = unvec(sol.theta30);
    res.model = current;
    res.model.kind = res.variant == ModelVariant::Linear ? ModelKind::Linear : ModelKind::Quadratic;
    res.model.theta = norm.toRaw(thetaU);
    lsq::finishCovariance(res, sol, design, P, norm);
    if (!solvedNoise.empty())
        res.covarianceBySource =
            splitCovariance(obs, solvedNoise, solvedWeight, mountOf, sol.cov30, norm,
                            res.covarianceScaled ? res.chi2 / static_cast<double>(res.dof) : 1.0);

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
            tf.integratedMm = 1e3 * (o.R * (thetaU * o.D)).x();
            tf.displacementResidualMm =
                1e3 * (o.R * (thetaU * o.D)) - Vec3(o.distanceM * 1e3, 0.0, 0.0);
            sd += tf.displacementResidualMm.squaredNorm();
            ++nd;
        }
        tf.flagged = tf.normalisedResidual / scale > opt.flagThreshold;
    }
    res.information = design.A.transpose() * design.A;
    if (res.variant == ModelVariant::Linear)
        res.unmodelledLeak = unmodelledLeak(res.information);
    res.rmsStaticMps2 = std::sqrt(ss / static_cast<double>(obs.size()));
    res.rmsDisplacementMm = nd > 0 ? std::sqrt(sd / nd) : 0.0;
    res.determined = true;
    // The rests-only fit is linear: it differs from a richer final fit by the model error too.
    assessConsistency(
        res, info, opt.consistency, haveStart ? &start : nullptr,
        std::sqrt(startSigma * startSigma + 3.0 * linearModelError * linearModelError),
        opt.flagThreshold);
    return res;
}

} // namespace

void checkPrecisionTarget(FitResult &res, double requireUMg)
{
    res.precisionShortfall.reset();
    using A = DiagnosisArg;
    if (!(requireUMg > 0.0) || !res.determined)
        return;
    const ExpandedUncertainty u = expandedUncertainty(res, SampleSeries{});
    if (!u.valid) {
        res.precisionShortfall = Diagnosis{DiagnosisCode::PrecisionUnchecked,
                                           {A::number(requireUMg, 'g', 3), A::cite(u.refusal)},
                                           {}};
        return;
    }
    int worst = 0;
    for (int r = 1; r < 3; ++r)
        if (u.oneG.axis[r].worstMps2 > u.oneG.axis[worst].worstMps2)
            worst = r;
    const AxisUncertainty &ax = u.oneG.axis[worst];
    const double mg = 1e-3 * u.gravity;
    const double reached = ax.worstMps2 / mg;
    if (reached <= requireUMg)
        return;
    // From the fit's own budget: U² falls about as 1/mounts with more mounts of the kinds made;
    // the fixture's share of u_c² falls as σ_p².
    const double ratio2 = (reached / requireUMg) * (reached / requireUMg);
    const int mountsNeeded = static_cast<int>(std::ceil(std::max(1, res.mounts) * ratio2));
    Diagnosis shortfall{
        DiagnosisCode::PrecisionShortfall,
        {A::number(u.coverageFactor, 'g', 2), A::number(reached, 'g', 3), A::name(kAxisName[worst]),
         A::number(requireUMg, 'g', 3)},
        {{DiagnosisCode::MoreMounts, {A::integer(mountsNeeded), A::integer(res.mounts)}, {}}}};
    const double f = ax.share(UncertaintySource::Fixture);
    const double rest2 = (1.0 - f) * reached * reached, target2 = requireUMg * requireUMg;
    if (f > 0.0 && rest2 < target2)
        shortfall.items.push_back(
            {DiagnosisCode::BetterFixture,
             {A::number(res.fixturePrecisionDeg *
                            std::sqrt((target2 - rest2) / (f * reached * reached)),
                        'f', 2),
              A::number(res.fixturePrecisionDeg, 'f', 2), A::number(100.0 * f, 'f', 0)},
             {}});
    else if (f > 0.0)
        shortfall.items.push_back(
            {DiagnosisCode::FixtureCannotReach, {A::number(100.0 * f, 'f', 0)}, {}});
    res.precisionShortfall = std::move(shortfall);
}

FitResult fitSession(const SessionInfo &info, const SampleSeries &samples, const FitOptions &opt)
{
    FitResult res = fitWith(info, samples, opt);
    res.options = opt;
    if (res.determined && uncertaintyRefusal(res).empty())
        res.effectiveDof = effectiveDegreesOfFreedom(res);
    checkPrecisionTarget(res, opt.requireUMg);
    return res;
}

} // namespace accelcal
