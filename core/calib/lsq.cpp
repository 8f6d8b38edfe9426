#include "core/calib/lsq.h"

#include "core/calib/mounts.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace accelcal::lsq {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
} // namespace

Design whiten(const std::vector<RowBlock> &blocks, const std::vector<double> &weight)
{
    Design d;
    Index rows = 0;
    for (const RowBlock &rb : blocks)
        rows += rb.X.rows();
    d.A.resize(rows, 30);
    d.y.resize(rows);
    Index r = 0;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
        const RowBlock &rb = blocks[k];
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

std::vector<RowBlock> mergeMounts(const std::vector<RowBlock> &blocks,
                                  const std::vector<int> &mountOf, double sp2,
                                  const std::vector<double> &weight,
                                  std::vector<std::pair<Index, Index>> *rowsOf)
{
    const int mounts = mountOf.empty() ? 0 : *std::max_element(mountOf.begin(), mountOf.end()) + 1;
    std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(mounts));
    for (std::size_t k = 0; k < blocks.size(); ++k)
        members[static_cast<std::size_t>(mountOf[k])].push_back(k);
    if (rowsOf)
        rowsOf->assign(blocks.size(), {0, 0});
    std::vector<RowBlock> out;
    Index first = 0; // of the mount's rows in the whitened design
    for (const std::vector<std::size_t> &ks : members) {
        if (ks.empty())
            continue;
        Index rows = 0;
        for (std::size_t k : ks)
            rows += blocks[k].X.rows();
        RowBlock m;
        m.X.resize(rows, 30);
        m.y.resize(rows);
        m.C.setZero(rows, rows);
        m.G.resize(rows, 3);
        Index r = 0;
        std::vector<Index> at;
        for (std::size_t k : ks) {
            const RowBlock &b = blocks[k];
            const double w = std::sqrt(weight[k]);
            const Index n = b.X.rows();
            m.X.middleRows(r, n) = w * b.X;
            m.y.segment(r, n) = w * b.y;
            m.C.block(r, r, n, n) = b.C;
            m.G.middleRows(r, n) = b.G;
            if (rowsOf)
                (*rowsOf)[k] = {first + r, n};
            at.push_back(r);
            r += n;
        }
        for (std::size_t i = 0; i < ks.size(); ++i)
            for (std::size_t j = i + 1; j < ks.size(); ++j) {
                const RowBlock &a = blocks[ks[i]], &b = blocks[ks[j]];
                const MatrixXd c = sp2 * a.G * b.G.transpose();
                m.C.block(at[i], at[j], c.rows(), c.cols()) = c;
                m.C.block(at[j], at[i], c.cols(), c.rows()) = c.transpose();
            }
        first += rows;
        out.push_back(std::move(m));
    }
    return out;
}

void appendRows(Design &d, const MatrixXd &A, const VectorXd &y)
{
    const Index r = d.A.rows();
    d.A.conservativeResize(r + A.rows(), Eigen::NoChange);
    d.y.conservativeResize(r + A.rows());
    d.A.bottomRows(A.rows()) = A;
    d.y.tail(A.rows()) = y;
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
    // JacobiSVD (QR first, then one-sided Jacobi on ≤ 30 columns): as accurate as BDCSVD, which
    // only pays off for hundreds of columns, and half the compile time of this file.
    const Eigen::JacobiSVD<MatrixXd> svd(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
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

// The tolerance is relative to how well this data set determines the linear model (so a
// faintly seen combination is not fitted from noise), between a floor and a ceiling.
double determinationTolerance(const Design &d, const FitOptions &opt)
{
    MatrixXd vectors;
    const double typical = median(directionSigmas(d, variantMap(ModelVariant::Linear), vectors));
    return std::min(opt.determinationTolMps2,
                    std::max(opt.determinationFloorMps2, opt.determinationRatio * typical));
}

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

namespace {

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

} // namespace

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
            outputs += outputs.empty() ? kAxisName[k] : std::string(", ") + kAxisName[k];
            // Remove that direction from the basis before naming the rest.
            const VectorXd proj = U * c;
            const VectorXd zn = proj.normalized();
            U -= zn * (zn.transpose() * U);
        }
    }
    using C = DiagnosisCode;
    const auto said = [](C code) { return Diagnosis{code, {}, {}}; };
    if (!outputs.empty())
        out.push_back({{C::SphereWhat, {DiagnosisArg::name(outputs)}, {}},
                       said(C::SphereWhy),
                       said(C::SphereAdvice),
                       worst});
    // What is left, by block.
    const double left = U.squaredNorm();
    if (left < 0.5)
        return out;
    const double eT = blockEnergy(U, 0, 2), eA = blockEnergy(U, 3, 5);
    const double eS = blockEnergy(U, 6, 8), eB = blockEnergy(U, 9, 9);
    if (eA > 0.25 * left)
        out.push_back(
            {said(C::CrossTermsWhat), said(C::CrossTermsWhy), said(C::CrossTermsAdvice), worst});
    if (eT + eB > 0.25 * left)
        out.push_back(
            {said(C::ScaleBiasWhat), said(C::ScaleBiasWhy), said(C::ScaleBiasAdvice), worst});
    if (eS > 0.25 * left && eA <= 0.25 * left)
        out.push_back({said(C::QuadraticTermsWhat), said(C::QuadraticTermsWhy),
                       said(C::QuadraticTermsAdvice), worst});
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

VectorXd vec(const Theta &t)
{
    VectorXd v(30);
    for (int j = 0; j < 10; ++j)
        for (int r = 0; r < 3; ++r)
            v[3 * j + r] = t(r, j);
    return v;
}

bool chooseVariant(const Design &d, const FitOptions &opt, FitResult &res,
                   const Describer &describeFn, const Acceptor &accept)
{
    std::vector<ModelVariant> ladder;
    if (opt.model == ModelChoice::Quadratic)
        ladder = {ModelVariant::Quadratic};
    else if (opt.model == ModelChoice::Linear)
        ladder = {ModelVariant::Linear};
    else
        ladder = {ModelVariant::Quadratic, ModelVariant::QuadraticSpherePinned,
                  ModelVariant::Linear};
    const double tol = determinationTolerance(d, opt);
    bool chosen = false;
    std::vector<Undetermined> simplestMissing;
    for (ModelVariant v : ladder) {
        std::vector<double> sig;
        // The relative tolerance keeps faint terms out of a richer model; the linear model is
        // the simplest there is, and determined when each combination is known to the ceiling:
        // its U then says how precisely (more poses that sharpen some combinations must not
        // make the others count as undetermined).
        const double tolV = v == ModelVariant::Linear ? opt.determinationTolMps2 : tol;
        const MatrixXd U = undeterminedDirections(d, variantMap(v), tolV, sig);
        if (U.cols() == 0 || (accept && accept(U, sig))) {
            res.variant = v;
            chosen = true;
            break;
        }
        std::vector<Undetermined> missing = describeFn(U, sig);
        if (missing.empty())
            missing.push_back({{DiagnosisCode::CombinationWhat, {}, {}},
                               {DiagnosisCode::CombinationWhy, {}, {}},
                               {DiagnosisCode::CombinationAdvice, {}, {}},
                               sig.front()});
        // Report what the richest model misses (why the ladder went down) — or, when nothing
        // is determined, what even the simplest one misses.
        if (res.undetermined.empty())
            res.undetermined = missing;
        simplestMissing = missing;
        res.notes.push_back({DiagnosisCode::FitNoteModelNotDetermined,
                             {DiagnosisArg::word(describe(v)),
                              DiagnosisArg::integer(static_cast<long long>(sig.size())),
                              DiagnosisArg::number(tolV, 'g', 3)},
                             {}});
    }
    res.information = d.A.transpose() * d.A;
    res.toleranceMps2 = tol;
    if (!chosen) {
        res.undetermined = simplestMissing;
        res.refusal = {DiagnosisCode::ModelNotDetermined,
                       {DiagnosisArg::word(describe(ladder.back())),
                        DiagnosisArg::cite(res.undetermined.front().what),
                        DiagnosisArg::cite(res.undetermined.front().advice)},
                       {}};
        return false;
    }
    if (res.variant == ModelVariant::QuadraticSpherePinned)
        res.notes.push_back({DiagnosisCode::FitNoteSpherePinned, {}, {}});
    if (res.variant == ModelVariant::Linear && opt.model == ModelChoice::Auto)
        res.notes.push_back({DiagnosisCode::FitNoteStoppedAtLinear, {}, {}});
    return true;
}

namespace {

double trialRateHz(const SampleSeries &samples, const Span &w)
{
    if (w.size() < 2)
        return 0.0;
    return static_cast<double>(w.size() - 1) / (samples.t[w.end - 1] - samples.t[w.begin]);
}

} // namespace

bool prepareTrials(const SessionInfo &info, const SampleSeries &samples, const FitOptions &opt,
                   FitResult &res, PreparedTrials &out, const std::vector<Vec3> &extraMeans)
{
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
        out.used.push_back(k);
        Vec3 m = Vec3::Zero();
        const Segmentation &s = tf.segmentation;
        for (const Span &sp : {s.restBefore, s.restAfter})
            for (std::size_t i = sp.begin; i < sp.end; ++i)
                m += samples.e[i];
        restMeans.push_back(m / static_cast<double>(s.restBefore.size() + s.restAfter.size()));
    }
    res.usedTrials = static_cast<int>(out.used.size());
    if (out.used.size() < 2) {
        res.refusal = {DiagnosisCode::TooFewUsableTrials,
                       {DiagnosisArg::integer(static_cast<long long>(out.used.size())),
                        DiagnosisArg::integer(static_cast<long long>(info.trials.size()))},
                       {}};
        return false;
    }
    {
        std::vector<const Trial *> trials;
        std::vector<const Segmentation *> seg;
        for (std::size_t k : out.used) {
            trials.push_back(&info.trials[k]);
            seg.push_back(&res.trials[k].segmentation);
        }
        const MountAssignment mounts = assignMounts(trials, seg, samples);
        out.mountOf = mounts.mountOf;
        out.mounts = mounts.count;
        if (!mounts.note.empty())
            res.notes.push_back(mounts.note);
    }
    restMeans.insert(restMeans.end(), extraMeans.begin(), extraMeans.end());
    out.norm = Normalization::fromPoseMeans(restMeans, info.nominalScale);
    res.normalization = out.norm;
    for (std::size_t k : out.used) {
        const Segmentation &seg = res.trials[k].segmentation;
        TrialObservation o = observeTrial(samples, seg, info.trials[k], out.norm);
        if (opt.noise) {
            o.restSigmaRaw = opt.noise->sampleSigma(trialRateHz(samples, seg.window));
            o.restMeanFloorRaw = opt.noise->meanFloor();
        }
        out.obs.push_back(o);
    }
    if (opt.noise)
        res.notes.push_back({DiagnosisCode::FitNoteAllanNoise, {}, {}});
    return true;
}

double medianNoiseG(const std::vector<TrialObservation> &obs, const Normalization &norm)
{
    std::vector<double> noise;
    for (const TrialObservation &o : obs)
        noise.push_back((o.restSigmaRaw / norm.scale).maxCoeff());
    return std::max(median(noise), kRawSigmaFloorG);
}

void finishCovariance(FitResult &res, const Solution &sol, const Design &d, const MatrixXd &P,
                      const Normalization &norm)
{
    const VectorXd r = d.A * sol.theta30 - d.y;
    res.chi2 = r.squaredNorm();
    res.dof = static_cast<int>(d.A.rows() - P.cols());
    res.condition = sol.condition;
    const Mat30 K = norm.vecMap();
    res.covariance = K * sol.cov30 * K.transpose();
    const double ratio = res.dof > 0 ? res.chi2 / res.dof : 1.0;
    const double tolRatio = res.dof > 0 ? 1.0 + 3.0 * std::sqrt(2.0 / res.dof) : 1.0;
    if (ratio > tolRatio) {
        res.covarianceScaled = true;
        res.covariance *= ratio;
        res.notes.push_back(
            {DiagnosisCode::FitNoteResidualsScaled,
             {DiagnosisArg::number(std::sqrt(ratio), 'f', 2), DiagnosisArg::number(ratio, 'f', 2)},
             {}});
    }
    for (int j = 0; j < 10; ++j)
        for (int rr = 0; rr < 3; ++rr)
            res.sigma(rr, j) = std::sqrt(std::max(0.0, res.covariance(3 * j + rr, 3 * j + rr)));
}

} // namespace accelcal::lsq
