#include "core/calib/estimator.h"

#include "core/calib/observations.h"
#include "core/io/strformat.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace accelcal {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRad = kPi / 180.0;
const char *const kAxis[3] = {"x", "y", "z"};
// Floors of the noise model, so that noise-free or heavily quantised data do not make
// combinations look determined that a real bench could never resolve: 1e-4 g per sample and
// 0.001° of placement error are better than any MEMS sensor and fixture.
constexpr double kRawSigmaFloor = 1e-4;
constexpr double kMinPlacementRad = 1e-3 * kRad;
constexpr double kMaxPlacementRad = 1.0 * kRad; ///< beyond a degree the fixture is not a fixture
const char *const kTerm[10] = {"x", "y", "z", "xy", "yz", "zx", "xx", "yy", "zz", ""};

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Design
{
    MatrixXd A; ///< whitened rows × 30
    VectorXd y;
    std::vector<Index> start, count; ///< rows of each used trial
};

struct Solution
{
    VectorXd theta30; ///< vec(Θ_u)
    MatrixXd cov30;   ///< of vec(Θ_u), from the noise model (not χ²-scaled)
    double condition = 0.0;
};

Design whiten(const std::vector<TrialObservation> &obs, const std::vector<NoiseModel> &noise,
              const std::vector<double> &weight)
{
    Design d;
    Index rows = 0;
    for (const TrialObservation &o : obs)
        rows += o.slide ? 9 : 3;
    d.A.resize(rows, 30);
    d.y.resize(rows);
    Index r = 0;
    for (std::size_t k = 0; k < obs.size(); ++k) {
        const RowBlock rb = buildRows(obs[k], noise[k]);
        const Eigen::LLT<MatrixXd> llt(rb.C);
        const double w = std::sqrt(weight[k]);
        const Index m = rb.X.rows();
        d.A.middleRows(r, m) = w * llt.matrixL().solve(rb.X);
        d.y.segment(r, m) = w * llt.matrixL().solve(rb.y);
        d.start.push_back(r);
        d.count.push_back(m);
        r += m;
    }
    return d;
}

Solution solve(const Design &d, const MatrixXd &P)
{
    const MatrixXd Ap = d.A * P;
    VectorXd scale(Ap.cols());
    for (Index j = 0; j < Ap.cols(); ++j) {
        const double n = Ap.col(j).norm();
        scale[j] = n > 0.0 ? 1.0 / n : 1.0;
    }
    const MatrixXd As = Ap * scale.asDiagonal();
    const Eigen::BDCSVD<MatrixXd> svd(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const VectorXd &s = svd.singularValues();
    VectorXd inv(s.size());
    for (Index i = 0; i < s.size(); ++i)
        inv[i] = s[i] > s[0] * 1e-15 ? 1.0 / s[i] : 0.0;
    Solution sol;
    const VectorXd thetaS = svd.matrixV() * (inv.asDiagonal() * (svd.matrixU().transpose() * d.y));
    const VectorXd thetaP = scale.asDiagonal() * thetaS;
    sol.theta30 = P * thetaP;
    const MatrixXd VS = svd.matrixV() * inv.asDiagonal();
    const MatrixXd covS = VS * VS.transpose();
    const MatrixXd covP = scale.asDiagonal() * covS * scale.asDiagonal();
    sol.cov30 = P * covP * P.transpose();
    sol.condition =
        s[s.size() - 1] > 0.0 ? s[0] / s[s.size() - 1] : std::numeric_limits<double>::infinity();
    return sol;
}

Theta unvec(const VectorXd &v)
{
    Theta t;
    for (int j = 0; j < 10; ++j)
        for (int r = 0; r < 3; ++r)
            t(r, j) = v[3 * j + r];
    return t;
}

/// Orthonormal basis (30 × r) of the directions of vec(Θ_u) that `P`'s parameters do not
/// determine, with their 1σ (m/s² at 1 g).
/// 1σ (m/s² at 1 g) of every eigen-direction of the information of `P`'s parameters, with the
/// eigenvectors.
std::vector<double> directionSigmas(const Design &d, const MatrixXd &P, MatrixXd &vectors)
{
    const MatrixXd Ap = d.A * P;
    const Eigen::SelfAdjointEigenSolver<MatrixXd> es(Ap.transpose() * Ap);
    const double muMax = std::max(es.eigenvalues().maxCoeff(), 1e-300);
    std::vector<double> sig;
    for (Index i = 0; i < es.eigenvalues().size(); ++i) {
        const double mu = es.eigenvalues()[i];
        sig.push_back(mu > 1e-13 * muMax ? 1.0 / std::sqrt(mu)
                                         : std::numeric_limits<double>::infinity());
    }
    vectors = es.eigenvectors();
    return sig;
}

double median(std::vector<double> v)
{
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

/// The tolerance above which a combination counts as undetermined: relative to how well this
/// data set determines the linear model (so a faintly seen combination is not fitted from
/// noise), between a floor and a ceiling.
double determinationTolerance(const Design &d, const FitOptions &opt)
{
    MatrixXd vectors;
    const double typical = median(directionSigmas(d, variantMap(ModelVariant::Linear), vectors));
    return std::min(opt.determinationTolMps2,
                    std::max(opt.determinationFloorMps2, opt.determinationRatio * typical));
}

/// Orthonormal basis (30 × r) of the directions of vec(Θ_u) that `P`'s parameters do not
/// determine to `tol`, with their 1σ.
MatrixXd undeterminedDirections(const Design &d, const MatrixXd &P, double tol,
                                std::vector<double> &sigmas)
{
    MatrixXd vectors;
    const std::vector<double> all = directionSigmas(d, P, vectors);
    if (std::getenv("ACCELCAL_DEBUG_OBSERVABILITY")) {
        for (std::size_t i = 0; i < std::min<std::size_t>(all.size(), 8); ++i)
            std::fprintf(stderr, "%.3g ", all[i]);
        std::fprintf(stderr, " (largest 1σ of %zu parameters; tolerance %.3g)\n", all.size(), tol);
    }
    std::vector<Index> cols;
    sigmas.clear();
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i] > tol) {
            cols.push_back(static_cast<Index>(i));
            sigmas.push_back(all[i]);
        }
    MatrixXd U(30, static_cast<Index>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k)
        U.col(static_cast<Index>(k)) = P * vectors.col(cols[k]);
    if (U.cols() > 0) {
        const Eigen::HouseholderQR<MatrixXd> qr(U);
        U = qr.householderQ() * MatrixXd::Identity(30, U.cols());
    }
    return U;
}

VectorXd sphereDirection(int output)
{
    VectorXd z = VectorXd::Zero(30);
    for (int i = 6; i < 9; ++i)
        z[3 * i + output] = 0.5;
    z[3 * 9 + output] = -0.5;
    return z;
}

double blockEnergy(const MatrixXd &U, int firstCol, int lastCol)
{
    double e = 0.0;
    for (int j = firstCol; j <= lastCol; ++j)
        for (int r = 0; r < 3; ++r)
            e += U.row(3 * j + r).squaredNorm();
    return e;
}

std::vector<Undetermined> describeUndetermined(MatrixXd U, const std::vector<double> &sigmas)
{
    std::vector<Undetermined> out;
    if (U.cols() == 0)
        return out;
    const double worst = *std::max_element(sigmas.begin(), sigmas.end());
    std::string outputs;
    for (int k = 0; k < 3; ++k) {
        const VectorXd z = sphereDirection(k);
        const VectorXd c = U.transpose() * z;
        if (c.norm() > 0.95) {
            outputs += outputs.empty() ? kAxis[k] : std::string(", ") + kAxis[k];
            // Remove that direction from the basis before naming the rest.
            const VectorXd proj = U * c;
            const VectorXd zn = proj.normalized();
            U -= zn * (zn.transpose() * U);
        }
    }
    if (!outputs.empty())
        out.push_back({"S·E2 + b: the '1 g sphere' combination of outputs " + outputs,
                       "every static pose sits on the 1 g surface, where Ex²+Ey²+Ez² is nearly "
                       "constant, so adding c·(Ex²+Ey²+Ez²) and subtracting c from b changes "
                       "nothing there; rail slides (a few per cent of g, perpendicular to "
                       "gravity) see it only faintly",
                       "add data at other magnitudes: faster slides (≈0.3 g) or the table's "
                       "rotation experiments",
                       worst});
    // What is left, by block.
    const double left = U.squaredNorm();
    if (left < 0.5)
        return out;
    const double eT = blockEnergy(U, 0, 2), eA = blockEnergy(U, 3, 5);
    const double eS = blockEnergy(U, 6, 8), eB = blockEnergy(U, 9, 9);
    if (eA > 0.25 * left)
        out.push_back({"A (cross-product terms)",
                       "no static pose has gravity shared between two fixture axes, so Ex·Ey, "
                       "Ey·Ez and Ez·Ex never differ from zero enough to be told apart",
                       "add tilted poses on the 45° wedge (gravity split between two axes)",
                       worst});
    if (eT + eB > 0.25 * left)
        out.push_back({"T and b (scale, misalignment and bias)",
                       "gravity was seen along too few fixture directions to separate the "
                       "scale of each axis from its bias",
                       "add placements with other faces up (each of ±x, ±y, ±z once)", worst});
    if (eS > 0.25 * left && eA <= 0.25 * left)
        out.push_back({"S (quadratic terms)",
                       "the poses do not separate the squares Ex², Ey², Ez² from the linear "
                       "terms",
                       "add the opposite faces (−x, −y, −z up) and wedge poses", worst});
    return out;
}

double robustScale(const std::vector<TrialFit> &trials)
{
    std::vector<double> z2;
    for (const TrialFit &t : trials)
        if (t.used)
            z2.push_back(t.normalisedResidual * t.normalisedResidual);
    if (z2.empty())
        return 1.0;
    std::nth_element(z2.begin(), z2.begin() + static_cast<std::ptrdiff_t>(z2.size() / 2), z2.end());
    // The median of χ²_m/m is a little below 1 (≈0.9 for 3–9 rows).
    return std::sqrt(std::max(1.0, z2[z2.size() / 2] / 0.9));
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
    std::vector<std::size_t> used;
    std::vector<Vec3> restMeans;
    for (std::size_t k = 0; k < info.trials.size(); ++k) {
        const Trial &t = info.trials[k];
        TrialFit tf;
        tf.id = t.id;
        tf.kind = t.kind;
        tf.segmentation = segmentTrial(samples, t, opt.segment);
        tf.used = tf.segmentation.ok;
        tf.rejectReason = tf.segmentation.reason;
        res.trials.push_back(tf);
        if (!tf.used)
            continue;
        used.push_back(k);
        Vec3 m = Vec3::Zero();
        const Segmentation &s = tf.segmentation;
        for (const Span &sp : {s.restBefore, s.restAfter})
            for (std::size_t i = sp.begin; i < sp.end; ++i)
                m += samples.e[i];
        restMeans.push_back(m / static_cast<double>(s.restBefore.size() + s.restAfter.size()));
    }
    res.usedTrials = static_cast<int>(used.size());
    if (used.size() < 2) {
        res.refusal = strformat("only %zu usable trial(s) of %zu: nothing can be determined",
                                used.size(), info.trials.size());
        return res;
    }
    const Normalization norm = Normalization::fromPoseMeans(restMeans, info.nominalScale);
    res.normalization = norm;
    std::vector<TrialObservation> obs;
    for (std::size_t k : used)
        obs.push_back(observeTrial(samples, res.trials[k].segmentation, info.trials[k], norm));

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
        std::vector<NoiseModel> nm(obs.size());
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
    std::vector<ModelVariant> ladder;
    if (opt.model == ModelChoice::Quadratic)
        ladder = {ModelVariant::Quadratic};
    else if (opt.model == ModelChoice::Linear)
        ladder = {ModelVariant::Linear};
    else
        ladder = {ModelVariant::Quadratic, ModelVariant::QuadraticSpherePinned,
                  ModelVariant::Linear};
    const double tol = determinationTolerance(design, opt);
    bool chosen = false;
    std::vector<Undetermined> simplestMissing;
    for (ModelVariant v : ladder) {
        std::vector<double> sig;
        const MatrixXd U = undeterminedDirections(design, variantMap(v), tol, sig);
        if (U.cols() == 0) {
            res.variant = v;
            chosen = true;
            break;
        }
        std::vector<Undetermined> missing = describeUndetermined(U, sig);
        if (missing.empty())
            missing.push_back({"a combination of the parameters", "the trials do not constrain it",
                               "add more placements", sig.front()});
        // Report what the richest model misses (why the ladder went down) — or, when nothing
        // is determined, what even the simplest one misses.
        if (res.undetermined.empty())
            res.undetermined = missing;
        simplestMissing = missing;
        res.notes.push_back(strformat("%s model not determined: %zu parameter combination(s) "
                                      "with 1σ above %.3g m/s²",
                                      describe(v).c_str(), sig.size(), tol));
    }
    res.information = design.A.transpose() * design.A;
    res.toleranceMps2 = tol;
    {
        std::vector<double> noise;
        for (const TrialObservation &o : obs)
            noise.push_back((o.restSigmaRaw / norm.scale).maxCoeff());
        res.noiseG = std::max(median(noise), kRawSigmaFloor);
    }
    if (!chosen) {
        res.undetermined = simplestMissing;
        res.refusal = "the " + describe(ladder.back()) +
                      " model is not determined by these trials: " + res.undetermined.front().what +
                      " (" + res.undetermined.front().advice + ")";
        return res;
    }
    if (res.variant == ModelVariant::QuadraticSpherePinned)
        res.notes.push_back("the '1 g sphere' combination of S and b is pinned by convention: the "
                            "isotropic part of S is zero (trace of S = 0 in normalised units); "
                            "outputs away from 1 g carry that convention");
    if (res.variant == ModelVariant::Linear && opt.model == ModelChoice::Auto)
        res.notes.push_back("stopped at the linear model: the quadratic terms are not determined");

    // Iteratively reweighted solution: noise mapped through the current model, placement
    // precision re-estimated from the static residuals, robust trial weights.
    const MatrixXd P = variantMap(res.variant);
    Solution sol;
    for (int iter = 0; iter < 8; ++iter) {
        const std::vector<NoiseModel> nm = noiseModels();
        design = whiten(obs, nm, weight);
        sol = solve(design, P);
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
                const Mat3 sn = nm[k].jacobian * sig.cwiseProduct(sig).asDiagonal() *
                                nm[k].jacobian.transpose() / obs[k].restCount;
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
            const double s = robustScale(res.trials);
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
    const VectorXd r = design.A * sol.theta30 - design.y;
    res.chi2 = r.squaredNorm();
    res.dof = static_cast<int>(design.A.rows() - P.cols());
    res.condition = sol.condition;
    const Mat30 K = norm.vecMap();
    res.covariance = K * sol.cov30 * K.transpose();
    const double ratio = res.dof > 0 ? res.chi2 / res.dof : 1.0;
    const double tolRatio = res.dof > 0 ? 1.0 + 3.0 * std::sqrt(2.0 / res.dof) : 1.0;
    if (ratio > tolRatio) {
        res.covarianceScaled = true;
        res.covariance *= ratio;
        res.notes.push_back(strformat("residuals are %.2f× larger than the noise model predicts "
                                      "(χ²/dof = %.2f): uncertainties scaled by √(χ²/dof)",
                                      std::sqrt(ratio), ratio));
    }
    for (int j = 0; j < 10; ++j)
        for (int rr = 0; rr < 3; ++rr)
            res.sigma(rr, j) = std::sqrt(std::max(0.0, res.covariance(3 * j + rr, 3 * j + rr)));

    const double scale = robustScale(res.trials);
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
