#include "core/calib/joint.h"

#include "core/model/constants.h"

#include "core/base/strformat.h"
#include "core/calib/consistency.h"
#include "core/calib/gravity_norm.h"
#include "core/calib/lsq.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace accelcal {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Rows [n̂ᵀ; e₁ᵀ; e₂ᵀ]: an orthonormal basis with n̂ first.
Mat3 basisAlong(const Vec3 &n)
{
    Index k = 0;
    n.cwiseAbs().minCoeff(&k);
    const Vec3 e1 = n.cross(Vec3::Unit(k)).normalized();
    Mat3 Q;
    Q.row(0) = n.transpose();
    Q.row(1) = e1.transpose();
    Q.row(2) = n.cross(e1).transpose();
    return Q;
}

RowBlock selectRows(const RowBlock &rb, const std::vector<Index> &keep)
{
    const Index m = static_cast<Index>(keep.size());
    RowBlock out;
    out.X.resize(m, rb.X.cols());
    out.y.resize(m);
    out.C.resize(m, m);
    for (Index i = 0; i < m; ++i) {
        out.X.row(i) = rb.X.row(keep[static_cast<std::size_t>(i)]);
        out.y[i] = rb.y[keep[static_cast<std::size_t>(i)]];
        for (Index j = 0; j < m; ++j)
            out.C(i, j) =
                rb.C(keep[static_cast<std::size_t>(i)], keep[static_cast<std::size_t>(j)]);
    }
    return out;
}

/// A trial's rows of observations.h (noise only), rotated into [n̂, e₁, e₂] per 3-block, with
/// the linearised norm / magnitude targets and the prior on the orientation rows (joint.h).
RowBlock jointRows(const TrialObservation &o, RowNoise nm, const Theta &thetaU, double priorRad,
                   bool orientation)
{
    const double g = nm.gravity;
    nm.placementSigmaRad = 0.0;
    RowBlock rb = buildRows(o, nm);
    const Index m = rb.X.rows();
    const Vec3 n = (thetaU * o.phiBar).normalized();
    MatrixXd Q = MatrixXd::Identity(m, m);
    MatrixXd G = MatrixXd::Zero(m, 3); // ∂(rotated residual)/∂δ
    Q.block<3, 3>(0, 0) = basisAlong(n);
    G.block<3, 3>(0, 0) = basisAlong(n) * skew(g * n);
    if (o.slide) {
        const Vec3 d = (thetaU * o.D).normalized();
        Q.block<3, 3>(6, 6) = basisAlong(d);
        G.block<3, 3>(6, 0) = basisAlong(d) * skew(o.distanceM * d);
    }
    rb.X = Q * rb.X;
    rb.y = Q * rb.y;
    rb.C = Q * rb.C * Q.transpose() + priorRad * priorRad * G * G.transpose();
    rb.y[0] = g;
    if (o.slide)
        rb.y[6] = o.distanceM;
    if (orientation)
        return rb;
    return selectRows(rb, o.slide ? std::vector<Index>{0, 3, 4, 5, 6} : std::vector<Index>{0});
}

/// Orthonormal basis (30 × 3) of the infinitesimal rotations of the output frame at Θ_u.
MatrixXd rotationBasis(const Theta &thetaU)
{
    MatrixXd G(30, 3);
    for (int k = 0; k < 3; ++k)
        G.col(k) = lsq::vec(skew(Vec3::Unit(k)) * thetaU);
    const Eigen::HouseholderQR<MatrixXd> qr(G);
    return qr.householderQ() * MatrixXd::Identity(30, 3);
}

/// Everything one joint solve needs.
struct Context
{
    const SessionInfo *info = nullptr;
    const JointOptions *opt = nullptr;
    lsq::PreparedTrials prep;
    std::vector<TrialObservation> poses; ///< norm rows only
    bool anySlide = false;
};

struct Setting
{
    double priorRad = 0.0;
    bool orientation = true;
    std::optional<ModelVariant> variant; ///< fixed variant (sensitivity refits)
    std::optional<Theta> gaugeFrom;      ///< pin the 3 rotations to this Θ_u
};

std::vector<RowNoise> rowNoise(const Context &c, const std::vector<TrialObservation> &obs,
                               const SensorModel &current)
{
    std::vector<RowNoise> nm(obs.size());
    for (std::size_t k = 0; k < obs.size(); ++k) {
        nm[k].jacobian = current.jacobian(obs[k].restMeanRaw);
        nm[k].caliperSigmaM = std::max(c.opt->fit.caliperSigmaMm, 1e-3) * 1e-3;
        nm[k].gravity = c.info->gravity;
        nm[k].rawSigmaFloor = lsq::kRawSigmaFloorG * c.prep.norm.scale;
    }
    return nm;
}

lsq::Design buildDesign(const Context &c, const Setting &s, const Theta &thetaU,
                        const std::vector<double> &weight)
{
    SensorModel current;
    current.kind = ModelKind::Quadratic;
    current.theta = c.prep.norm.toRaw(thetaU);
    std::vector<RowBlock> blocks;
    const std::vector<RowNoise> nt = rowNoise(c, c.prep.obs, current);
    for (std::size_t k = 0; k < c.prep.obs.size(); ++k)
        blocks.push_back(jointRows(c.prep.obs[k], nt[k], thetaU, s.priorRad, s.orientation));
    const std::vector<RowNoise> np = rowNoise(c, c.poses, current);
    std::vector<double> w = weight;
    for (std::size_t k = 0; k < c.poses.size(); ++k) {
        blocks.push_back(jointRows(c.poses[k], np[k], thetaU, 0.0, false));
        w.push_back(1.0);
    }
    lsq::Design d = lsq::whiten(blocks, w);
    if (s.gaugeFrom) {
        // Convention for a fit without orientation rows: the output frame is the stated fit's.
        const MatrixXd Rb = rotationBasis(*s.gaugeFrom);
        const double pin = 1e-9 * c.info->gravity;
        lsq::appendRows(d, Rb.transpose() / pin, Rb.transpose() * lsq::vec(*s.gaugeFrom) / pin);
    }
    return d;
}

/// Names what a joint design leaves undetermined: the frame's rotations (without orientation
/// rows), the norm-preserving deformations (norm rows only), then the estimator's words.
lsq::Describer jointDescriber(const Context &c, const Setting &s, const Theta &thetaU)
{
    const bool normOnly = !s.orientation && !c.anySlide;
    const bool rotationsFree = !s.orientation && !s.gaugeFrom;
    return [=](const MatrixXd &U0, const std::vector<double> &sig) {
        std::vector<Undetermined> out;
        MatrixXd U = U0;
        if (rotationsFree) {
            const MatrixXd Rb = rotationBasis(thetaU);
            out.push_back({{DiagnosisCode::FrameRotationWhat, {}, {}},
                           {DiagnosisCode::FrameRotationWhy, {}, {}},
                           {DiagnosisCode::FrameRotationAdvice, {}, {}},
                           sig.front()});
            U -= Rb * (Rb.transpose() * U);
            const Eigen::JacobiSVD<MatrixXd> svd(U, Eigen::ComputeThinU);
            Index r = 0;
            while (r < svd.singularValues().size() && svd.singularValues()[r] > 0.5)
                ++r;
            U = svd.matrixU().leftCols(r);
        }
        if (U.cols() == 0)
            return out;
        if (normOnly) {
            // What norms cannot see beyond the frame: the quadratic model's norm-preserving
            // deformations (Q(E) − 1 = 0 on the 1 g surface is itself a combination of φ).
            out.insert(out.begin(), {{DiagnosisCode::NormDeformationWhat, {}, {}},
                                     {DiagnosisCode::NormQuadraticNotDetermined, {}, {}},
                                     {DiagnosisCode::NormDeformationAdvice, {}, {}},
                                     sig.front()});
            return out;
        }
        for (const Undetermined &u : lsq::describeUndetermined(U, sig))
            out.push_back(u);
        return out;
    };
}

/// With orientation rows, the output frame's 3 rotations are set by the stated prior, not by
/// noise: σ_rot ≈ σ_p/√(placements), at most one placement's σ_p. They count as determined when
/// they are all that is left above the tolerance and no worse than one placement
/// (unit direction in vec(Θ_u) ≈ rotation by 1/(g√2): 1σ ≤ √2·g·σ_p).
lsq::Acceptor rotationAcceptor(const Setting &s, const Theta &thetaU, double g)
{
    if (!s.orientation)
        return nullptr;
    const double limit = std::sqrt(2.0) * g * std::max(s.priorRad, 1e-6);
    return [=](const MatrixXd &U, const std::vector<double> &sig) {
        if (U.cols() > 3 || *std::max_element(sig.begin(), sig.end()) > limit)
            return false;
        const MatrixXd Rb = rotationBasis(thetaU);
        const MatrixXd rest = U - Rb * (Rb.transpose() * U);
        const Eigen::JacobiSVD<MatrixXd> svd(rest);
        return svd.singularValues().size() == 0 || svd.singularValues()[0] < 0.5;
    };
}

bool variantDetermined(const lsq::Design &d, ModelVariant v, const lsq::Acceptor &accept,
                       FitResult &res)
{
    std::vector<double> sig;
    const double tol = res.toleranceMps2;
    const MatrixXd U = lsq::undeterminedDirections(d, variantMap(v), tol, sig);
    if (U.cols() == 0 || (accept && accept(U, sig)))
        return true;
    res.refusal = {DiagnosisCode::JointModelNotDetermined,
                   {DiagnosisArg::word(describe(v)),
                    DiagnosisArg::integer(static_cast<long long>(sig.size())),
                    DiagnosisArg::number(tol, 'g', 3)},
                   {}};
    return false;
}

Theta nominalThetaU(double g)
{
    Theta t = Theta::Zero();
    t.block<3, 3>(0, theta_cols::T) = g * Mat3::Identity();
    return t;
}

struct Solved
{
    FitResult res;
    int iterations = 0;
    bool converged = false;
    Theta thetaU = Theta::Zero();
};

void updateTrialResiduals(const Context &c, const lsq::Design &d, const VectorXd &theta30,
                          const std::vector<double> &weight, FitResult &res)
{
    const VectorXd r = d.A * theta30 - d.y;
    for (std::size_t k = 0; k < c.prep.obs.size(); ++k) {
        TrialFit &tf = res.trials[c.prep.used[k]];
        tf.normalisedResidual = std::sqrt(r.segment(d.start[k], d.count[k]).squaredNorm() /
                                          static_cast<double>(d.count[k]) / weight[k]);
    }
}

/// Gauss–Newton on the joint rows for one setting (see joint.h).
Solved solveSetting(const Context &c, const Setting &s, FitResult base)
{
    Solved out;
    out.res = std::move(base);
    FitResult &res = out.res;
    const FitOptions &fo = c.opt->fit;
    Theta thetaU = nominalThetaU(c.info->gravity);
    std::vector<double> weight(c.prep.obs.size(), 1.0);
    lsq::Design d = buildDesign(c, s, thetaU, weight);
    if (s.variant) {
        res.toleranceMps2 = lsq::determinationTolerance(d, fo);
        res.variant = *s.variant;
        if (!variantDetermined(d, *s.variant, rotationAcceptor(s, thetaU, c.info->gravity), res))
            return out;
    } else if (!lsq::chooseVariant(d, fo, res, jointDescriber(c, s, thetaU),
                                   rotationAcceptor(s, thetaU, c.info->gravity))) {
        return out;
    }
    const MatrixXd P = variantMap(res.variant);
    lsq::Solution sol;
    for (int it = 1; it <= c.opt->maxIterations; ++it) {
        sol = lsq::solve(d, P);
        const Theta next = lsq::unvec(sol.theta30);
        const double step = (next - thetaU).cwiseAbs().maxCoeff();
        out.iterations = it;
        if (!next.allFinite())
            break;
        thetaU = next;
        updateTrialResiduals(c, d, sol.theta30, weight, res);
        if (fo.robust) {
            const double sc = lsq::robustScale(res.trials);
            for (std::size_t k = 0; k < weight.size(); ++k) {
                const double z = res.trials[c.prep.used[k]].normalisedResidual / sc;
                weight[k] = z > 2.0 ? 4.0 / (z * z) : 1.0;
            }
        }
        d = buildDesign(c, s, thetaU, weight);
        if (step < 1e-12 * c.info->gravity && (!fo.robust || it > 8)) {
            out.converged = true;
            break;
        }
    }
    sol = lsq::solve(d, P);
    thetaU = lsq::unvec(sol.theta30);
    out.thetaU = thetaU;
    res.model.kind = res.variant == ModelVariant::Linear ? ModelKind::Linear : ModelKind::Quadratic;
    res.model.theta = c.prep.norm.toRaw(thetaU);
    lsq::finishCovariance(res, sol, d, P, c.prep.norm);
    res.information = d.A.transpose() * d.A;
    for (std::size_t k = 0; k < weight.size(); ++k)
        res.trials[c.prep.used[k]].weight = weight[k];
    res.determined = true;
    return out;
}

/// What the orientation rows' residuals say about the fixture: a tilt δ moves the static row by
/// g·δ across n̂ (2 components), so √(mean |r⊥|² / 2)/g estimates the placement 1σ. Noted when
/// it disagrees with the stated prior by more than 2× (the stated one is still used).
void noteImpliedPrecision(const Context &c, const Solved &sv, JointResult &jr)
{
    if (!c.opt->orientationRows || c.prep.obs.size() < 3)
        return;
    const double g = c.info->gravity;
    double sum = 0.0;
    for (const TrialObservation &o : c.prep.obs) {
        const Vec3 f = sv.thetaU * o.phiBar;
        const Vec3 n = f.normalized();
        const Vec3 r = f - o.R.transpose() * Vec3(0.0, 0.0, g);
        sum += (r - n * n.dot(r)).squaredNorm();
    }
    const double implied =
        std::sqrt(sum / (2.0 * static_cast<double>(c.prep.obs.size()))) / g / kDegToRad;
    const double stated = c.opt->fixturePrecisionDeg;
    if (implied > 2.0 * stated || implied < 0.5 * stated)
        jr.fit.notes.push_back(
            {DiagnosisCode::JointNoteImpliedPrecision,
             {DiagnosisArg::number(implied, 'g', 2), DiagnosisArg::number(stated, 'g', 2)},
             {}});
}

/// Residuals, rms and notes of the stated fit (as the slide + static estimator reports them).
void reportResiduals(const Context &c, const Solved &sv, JointResult &jr)
{
    FitResult &res = jr.fit;
    const double g = c.info->gravity;
    const double scale = lsq::robustScale(res.trials);
    double ss = 0.0, sd = 0.0, sn = 0.0;
    int nd = 0;
    for (std::size_t k = 0; k < c.prep.obs.size(); ++k) {
        TrialFit &tf = res.trials[c.prep.used[k]];
        const TrialObservation &o = c.prep.obs[k];
        tf.staticResidual = sv.thetaU * o.phiBar - o.R.transpose() * Vec3(0.0, 0.0, g);
        ss += tf.staticResidual.squaredNorm();
        const double rn = (sv.thetaU * o.phiBar).norm() - g;
        sn += rn * rn;
        if (o.slide) {
            tf.velocityResidualMmps = 1e3 * (o.R * (sv.thetaU * o.V));
            tf.displacementResidualMm =
                1e3 * (o.R * (sv.thetaU * o.D)) - Vec3(o.distanceM * 1e3, 0.0, 0.0);
            sd += tf.displacementResidualMm.squaredNorm();
            ++nd;
        }
        tf.flagged = tf.normalisedResidual / scale > c.opt->fit.flagThreshold;
    }
    for (const TrialObservation &p : c.poses) {
        const double rn = (sv.thetaU * p.phiBar).norm() - g;
        sn += rn * rn;
    }
    const std::size_t rests = c.prep.obs.size() + c.poses.size();
    noteImpliedPrecision(c, sv, jr);
    res.rmsStaticMps2 = std::sqrt(ss / static_cast<double>(c.prep.obs.size()));
    res.rmsDisplacementMm = nd > 0 ? std::sqrt(sd / nd) : 0.0;
    jr.rmsNormMps2 = std::sqrt(sn / static_cast<double>(rests));
    using A = DiagnosisArg;
    res.notes.push_back(
        {jr.converged ? DiagnosisCode::JointNoteSummary
                      : DiagnosisCode::JointNoteSummaryNotConverged,
         {A::integer(jr.normRows), A::integer(static_cast<long long>(c.prep.obs.size())),
          A::integer(static_cast<long long>(c.poses.size())), A::integer(jr.orientationRows),
          A::number(c.opt->fixturePrecisionDeg, 'g', 3), A::integer(jr.slideRows),
          A::number(jr.rmsNormMps2, 'g', 3), A::integer(jr.iterations)},
         {}});
}

PriorSensitivityRow compare(const Solved &ref, const Solved &alt, PriorSensitivityRow row, double g)
{
    row.determined = alt.res.determined;
    if (!row.determined) {
        row.note = alt.res.refusal.english();
        row.refusal = alt.res.refusal;
        return row;
    }
    row.maxOutputChangeMps2 = maxChangeOnSphere(alt.res.model, ref.res.model, g);
    // In units of the σ that the stated noise model and prior imply (not χ²-scaled): a prior
    // that is wrong shows as changes beyond what it claims.
    const double unscale =
        ref.res.covarianceScaled && ref.res.dof > 0 ? std::sqrt(ref.res.dof / ref.res.chi2) : 1.0;
    for (int j = 0; j < 10; ++j)
        for (int r = 0; r < 3; ++r) {
            const double sigma = ref.res.sigma(r, j) * unscale;
            if (!(sigma > 0.0))
                continue;
            const double z =
                std::abs(alt.res.model.theta(r, j) - ref.res.model.theta(r, j)) / sigma;
            if (z > row.maxParameterChangeSigma) {
                row.maxParameterChangeSigma = z;
                row.worstParameter = parameterName(3 * j + r);
            }
        }
    return row;
}

Diagnosis sentence(const PriorSensitivity &s)
{
    using A = DiagnosisArg;
    double out = 0.0, par = 0.0;
    std::string worst;
    for (const PriorSensitivityRow &r : s.rows)
        if (r.determined && r.scale > 0.0) {
            out = std::max(out, r.maxOutputChangeMps2);
            if (r.maxParameterChangeSigma >= par) {
                par = r.maxParameterChangeSigma;
                worst = r.worstParameter;
            }
        }
    // What the refit without orientation rows gives (sensitivityStudy makes one such row).
    Diagnosis without;
    for (const PriorSensitivityRow &r : s.rows)
        if (r.scale == 0.0)
            without = r.determined
                          ? Diagnosis{DiagnosisCode::JointSensitivityNoOrientationRows,
                                      {A::number(r.maxOutputChangeMps2, 'g', 2),
                                       A::number(r.maxParameterChangeSigma, 'g', 2)},
                                      {}}
                          : Diagnosis{DiagnosisCode::JointSensitivityNoOrientationRowsUndetermined,
                                      {},
                                      {}};
    return {s.strong ? DiagnosisCode::JointSensitivityStrong : DiagnosisCode::JointSensitivityWeak,
            {A::number(out, 'g', 2), A::number(par, 'g', 2), A::name(worst), A::cite(without)},
            {}};
}

PriorSensitivity sensitivityStudy(const Context &c, const Solved &ref)
{
    PriorSensitivity s;
    const double prior = c.opt->fixturePrecisionDeg;
    for (double k : c.opt->sensitivityScales) {
        Setting st{prior * k * kDegToRad, true, ref.res.variant, std::nullopt};
        FitResult base;
        base.trials = ref.res.trials;
        const Solved alt = solveSetting(c, st, base);
        s.rows.push_back(compare(ref, alt,
                                 {strformat("×%g", k), k, prior * k, false, {}, 0.0, 0.0, {}, {}},
                                 c.info->gravity));
    }
    {
        Setting st{0.0, false, ref.res.variant, ref.thetaU};
        FitResult base;
        base.trials = ref.res.trials;
        const Solved alt = solveSetting(c, st, base);
        PriorSensitivityRow row{"no orientation rows", 0.0, 0.0, false, {}, 0, 0, {}, {}};
        row = compare(ref, alt, row, c.info->gravity);
        if (row.determined)
            row.note = "output frame pinned to the stated fit's (norm rows do not see it)";
        s.rows.push_back(row);
    }
    for (const PriorSensitivityRow &r : s.rows)
        if (r.determined && r.scale > 0.0 && r.maxParameterChangeSigma > 1.0)
            s.strong = true;
    s.sentence = sentence(s);
    return s;
}

} // namespace

JointResult fitJoint(const SessionInfo &info, const SampleSeries &samples,
                     const std::vector<RestPose> &poses, const JointOptions &opt)
{
    JointResult jr;
    Context c;
    c.info = &info;
    c.opt = &opt;
    FitResult base;
    base.gravity = info.gravity;
    std::vector<Vec3> poseMeans;
    for (const RestPose &p : poses)
        poseMeans.push_back(p.meanRaw);
    if (!lsq::prepareTrials(info, samples, opt.fit, base, c.prep, poseMeans)) {
        jr.fit = base;
        jr.fit.options = opt.fit;
        jr.fit.gravity = info.gravity;
        return jr;
    }
    for (const RestPose &p : poses) {
        TrialObservation o;
        o.phiBar = c.prep.norm.phi(p.meanRaw);
        o.restMeanRaw = p.meanRaw;
        o.restCount = std::max(p.count, 1.0);
        o.restSigmaRaw = p.sigmaRaw;
        if (opt.fit.noise && p.rateHz > 0.0) {
            o.restSigmaRaw = opt.fit.noise->sampleSigma(p.rateHz);
            o.restMeanFloorRaw = opt.fit.noise->meanFloor();
        }
        c.poses.push_back(o);
    }
    for (const TrialObservation &o : c.prep.obs)
        c.anySlide = c.anySlide || o.slide;
    const Setting stated{opt.fixturePrecisionDeg * kDegToRad, opt.orientationRows, std::nullopt,
                         std::nullopt};
    Solved sv = solveSetting(c, stated, base);
    jr.fit = sv.res;
    jr.fit.options = opt.fit;
    jr.fit.gravity = info.gravity;
    jr.fit.noiseG = lsq::medianNoiseG(c.prep.obs, c.prep.norm);
    jr.fit.fixturePrecisionDeg = opt.fixturePrecisionDeg;
    jr.fit.fixturePrecisionEstimated = false;
    jr.iterations = sv.iterations;
    jr.converged = sv.converged;
    jr.poses = static_cast<int>(c.poses.size());
    for (const TrialObservation &o : c.prep.obs) {
        jr.normRows += 1;
        jr.orientationRows += opt.orientationRows ? (o.slide ? 4 : 2) : 0;
        jr.slideRows += o.slide ? 4 : 0;
    }
    jr.normRows += jr.poses;
    if (!jr.fit.determined)
        return jr;
    reportResiduals(c, sv, jr);
    jr.fit.converged = jr.converged;
    jr.fit.iterations = jr.iterations;
    if (!jr.converged)
        jr.fit.notes.push_back({DiagnosisCode::JointNoteNotConverged, {}, {}});
    // The fixture precision is a prior here, and each trial's orientation is estimated: the
    // plain fit's limit on it (docs/physics.md, "Validity of the stated σ") does not apply.
    ConsistencyLimits limits = opt.fit.consistency;
    limits.maxFixturePrecisionDeg = std::numeric_limits<double>::infinity();
    assessConsistency(jr.fit, info, limits);
    checkPrecisionTarget(jr.fit, opt.fit.requireUMg);
    if (opt.sensitivity && opt.orientationRows)
        jr.sensitivity = sensitivityStudy(c, sv);
    return jr;
}

std::string formatSensitivityTable(const PriorSensitivity &s)
{
    // Widths in characters (the labels and headers hold "×", "Δ", "σ", "²").
    const auto row = [](const std::string &label, const std::string &deg, const std::string &df,
                        const std::string &dtheta, const std::string &parameter) {
        return "  " + padRight(label, 20) + padLeft(deg, 6) + padLeft(df, 26) +
               padLeft(dtheta, 13) + "   " + parameter + "\n";
    };
    std::string t = row("prior", "deg", "max |Δf| on 1 g [m/s²]", "max |Δθ|/σ", "parameter");
    for (const PriorSensitivityRow &r : s.rows) {
        const std::string deg = r.scale > 0.0 ? strformat("%.3g", r.priorDeg) : "-";
        if (!r.determined)
            t += "  " + padRight(r.label, 20) + padLeft(deg, 6) + "   not determined: " + r.note +
                 "\n";
        else
            t += row(r.label, deg, strformat("%.3g", r.maxOutputChangeMps2),
                     strformat("%.3g", r.maxParameterChangeSigma), r.worstParameter);
    }
    return t + s.sentence.english() + "\n";
}

std::vector<RestPose> posesFromIntervals(const std::vector<StaticInterval> &intervals,
                                         double samplePeriod)
{
    std::vector<RestPose> out;
    for (const StaticInterval &iv : intervals)
        out.push_back({iv.mean, iv.variance.cwiseMax(0.0).cwiseSqrt(),
                       static_cast<double>(iv.count()),
                       samplePeriod > 0.0 ? 1.0 / samplePeriod : 0.0});
    return out;
}

double maxChangeOnSphere(const SensorModel &a, const SensorModel &b, double gravity, int n)
{
    // Fibonacci lattice: n nearly uniform directions.
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n;
        const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        const Vec3 u(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
        Vec3 e;
        if (!invertModel(b, gravity * u, e, 1e-9))
            continue;
        worst = std::max(worst, (a.apply(e) - b.apply(e)).norm());
    }
    return worst;
}

} // namespace accelcal
