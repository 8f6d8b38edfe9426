#include "core/calib/gravity_norm.h"

#include "core/model/constants.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace accelcal {

const char *const kQuadraticNormRefusal =
    "the quadratic model is not determined by gravity norms alone: every static pose lies on the "
    "1 g surface, an ellipsoid Q(E) = 1 in raw output space, and Q(E) - 1 is itself a "
    "combination of the squared, cross-product, linear and constant regressors. Adding "
    "c*(Q(E) - 1) to any output axis leaves the output at every pose, and so every norm, "
    "unchanged while changing it arbitrarily away from 1 g (and rotations of the quadratic terms "
    "are invisible too), so such a fit is set by noise. Use the linear model, or add "
    "known-orientation rows and slide displacements (accelcal fit) or data at other magnitudes";

std::string toString(NormModel m)
{
    switch (m) {
    case NormModel::Bias:
        return "bias";
    case NormModel::ScaleBias:
        return "scale-bias";
    case NormModel::Linear:
        return "linear";
    case NormModel::Quadratic:
        return "quadratic";
    }
    return "?";
}

bool parseNormModel(const std::string &text, NormModel &out)
{
    for (NormModel m :
         {NormModel::Bias, NormModel::ScaleBias, NormModel::Linear, NormModel::Quadratic}) {
        if (text == toString(m)) {
            out = m;
            return true;
        }
    }
    return false;
}

int parameterCount(NormModel m)
{
    switch (m) {
    case NormModel::Bias:
        return 4;
    case NormModel::ScaleBias:
        return 6;
    case NormModel::Linear:
        return 9;
    case NormModel::Quadratic:
        return 27; // 30 minus the rotation gauge; still not determined (see the refusal)
    }
    return 0;
}

std::vector<std::string> parameterNames(NormModel model)
{
    std::vector<std::string> n;
    if (model == NormModel::Bias)
        n = {"s"};
    else if (model == NormModel::ScaleBias)
        n = {"Rxx", "Ryy", "Rzz"};
    else
        n = {"Rxx", "Rxy", "Rxz", "Ryy", "Ryz", "Rzz"};
    for (const char *b : {"bx", "by", "bz"})
        n.emplace_back(b);
    return n;
}

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// vec(R) (row-major, 9) = P·θ_R for the model's structure of R.
MatrixXd structureOfR(NormModel model)
{
    if (model == NormModel::Bias) {
        MatrixXd p = MatrixXd::Zero(9, 1);
        p(0, 0) = p(4, 0) = p(8, 0) = 1.0;
        return p;
    }
    if (model == NormModel::ScaleBias) {
        MatrixXd p = MatrixXd::Zero(9, 3);
        p(0, 0) = p(4, 1) = p(8, 2) = 1.0;
        return p;
    }
    MatrixXd p = MatrixXd::Zero(9, 6);
    const int upper[6] = {0, 1, 2, 4, 5, 8}; // xx xy xz yy yz zz
    for (int j = 0; j < 6; ++j)
        p(upper[j], j) = 1.0;
    return p;
}

struct Problem
{
    std::vector<Vec3> u; ///< normalised pose outputs
    MatrixXd P;          ///< structure of R
    double g = kStandardGravity;

    int dim() const { return static_cast<int>(P.cols()) + 3; }
    Mat3 R(const VectorXd &th) const
    {
        const VectorXd v = P * th.head(P.cols());
        return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.data());
    }
    Vec3 b(const VectorXd &th) const { return th.tail<3>(); }

    /// Residuals r_i = ‖R u_i + b‖ − g and Jacobian rows ∂r_i/∂θ.
    void evaluate(const VectorXd &th, VectorXd &r, MatrixXd &J) const
    {
        const Mat3 Rm = R(th);
        const Vec3 bv = b(th);
        const auto n = static_cast<Eigen::Index>(u.size());
        r.resize(n);
        J.resize(n, dim());
        for (Eigen::Index i = 0; i < n; ++i) {
            const Vec3 f = Rm * u[static_cast<std::size_t>(i)] + bv;
            const double nf = f.norm();
            r(i) = nf - g;
            const Vec3 dir = nf > 0.0 ? Vec3(f / nf) : Vec3::Zero();
            Eigen::Matrix<double, 1, 9> dvecR;
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k)
                    dvecR(3 * j + k) = dir(j) * u[static_cast<std::size_t>(i)](k);
            J.row(i).head(P.cols()) = dvecR * P;
            J.row(i).tail<3>() = dir.transpose();
        }
    }
};

/// Closed-form algebraic ellipsoid fit uᵀMu + qᵀu + r = 0 (10 unknowns, SVD null vector), turned
/// into R (upper Cholesky factor of λM) and b = −R·u0. False if not an ellipsoid.
bool algebraicInit(const Problem &pb, Mat3 &R, Vec3 &b)
{
    const auto n = static_cast<Eigen::Index>(pb.u.size());
    if (n < 10)
        return false;
    MatrixXd D(n, 10);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Vec3 &x = pb.u[static_cast<std::size_t>(i)];
        D.row(i) << x(0) * x(0), x(1) * x(1), x(2) * x(2), 2 * x(0) * x(1), 2 * x(0) * x(2),
            2 * x(1) * x(2), x(0), x(1), x(2), 1.0;
    }
    const Eigen::JacobiSVD<MatrixXd> svd(D, Eigen::ComputeFullV);
    const VectorXd v = svd.matrixV().col(9);
    Mat3 M;
    M << v(0), v(3), v(4), v(3), v(1), v(5), v(4), v(5), v(2);
    const Vec3 q = v.segment<3>(6);
    const Eigen::FullPivLU<Mat3> lu(M);
    if (!lu.isInvertible())
        return false;
    const Vec3 u0 = -0.5 * lu.solve(q);
    const double lambda = pb.g * pb.g / (u0.dot(M * u0) - v(9));
    const Eigen::LLT<Mat3> llt(lambda * M);
    if (!std::isfinite(lambda) || llt.info() != Eigen::Success)
        return false;
    R = llt.matrixU();
    b = -R * u0;
    return R.allFinite() && b.allFinite();
}

VectorXd initialParameters(const Problem &pb, NormModel model)
{
    Mat3 R = pb.g * Mat3::Identity();
    Vec3 b = Vec3::Zero();
    algebraicInit(pb, R, b);
    VectorXd th(pb.dim());
    if (model == NormModel::Bias)
        th(0) = R.diagonal().mean();
    else if (model == NormModel::ScaleBias)
        th.head<3>() = R.diagonal();
    else
        th.head<6>() << R(0, 0), R(0, 1), R(0, 2), R(1, 1), R(1, 2), R(2, 2);
    th.tail<3>() = b;
    return th;
}

double weightedCost(const VectorXd &r, const VectorXd &w)
{
    return (w.array() * r.array().square()).sum();
}

/// Levenberg–Marquardt (Marquardt's diagonal scaling) on Σ w_i r_i² with fixed weights.
/// Returns the number of iterations, or −1 if it hit the limit.
int levenbergMarquardt(const Problem &pb, const VectorXd &w, VectorXd &th, int maxIterations)
{
    VectorXd r;
    MatrixXd J;
    pb.evaluate(th, r, J);
    double cost = weightedCost(r, w);
    double lambda = 1e-3;
    for (int it = 1; it <= maxIterations; ++it) {
        const MatrixXd A = J.transpose() * w.asDiagonal() * J;
        const VectorXd grad = J.transpose() * (w.asDiagonal() * r);
        MatrixXd Ad = A;
        Ad.diagonal() += lambda * A.diagonal().cwiseMax(1e-12 * A.diagonal().maxCoeff());
        const VectorXd step = Ad.ldlt().solve(-grad);
        const VectorXd trial = th + step;
        VectorXd rt;
        MatrixXd Jt;
        pb.evaluate(trial, rt, Jt);
        const double costTrial = weightedCost(rt, w);
        if (std::isfinite(costTrial) && costTrial <= cost) {
            const bool converged =
                step.norm() <= 1e-12 * (th.norm() + 1e-12) || cost - costTrial <= 1e-15 * cost;
            th = trial;
            r = rt;
            J = Jt;
            cost = costTrial;
            lambda = std::max(lambda / 3.0, 1e-12);
            if (converged)
                return it;
        } else {
            lambda *= 4.0;
            if (lambda > 1e12)
                return it; // no descent left: at a minimum to machine precision
        }
    }
    return -1;
}

double medianAbsDeviation(const VectorXd &r)
{
    std::vector<double> a(r.data(), r.data() + r.size());
    const auto mid = a.begin() + static_cast<long>(a.size() / 2);
    std::nth_element(a.begin(), mid, a.end());
    const double med = *mid;
    for (double &x : a)
        x = std::abs(x - med);
    std::nth_element(a.begin(), mid, a.end());
    return *mid;
}

/// IRLS weights of a robust loss for residuals r, scale from the MAD (tuning constants for 95 %
/// efficiency at the normal: Huber 1.345, Cauchy 2.385).
VectorXd robustWeights(RobustLoss loss, const VectorXd &r, double sigmaFloor)
{
    VectorXd w = VectorXd::Ones(r.size());
    if (loss == RobustLoss::None)
        return w;
    const double sigma = std::max(1.4826 * medianAbsDeviation(r), sigmaFloor);
    const double c = (loss == RobustLoss::Huber ? 1.345 : 2.385) * sigma;
    for (Eigen::Index i = 0; i < r.size(); ++i) {
        const double a = std::abs(r(i)) / c;
        w(i) = loss == RobustLoss::Huber ? (a <= 1.0 ? 1.0 : 1.0 / a) : 1.0 / (1.0 + a * a);
    }
    return w;
}

/// Raw Θ from normalised (R, b): T = R/s, b_raw = b − R·c/s.
Theta rawTheta(const Mat3 &R, const Vec3 &b, const RawNormalisation &nz)
{
    Theta th = Theta::Zero();
    th.block<3, 3>(0, theta_cols::T) = R / nz.scale;
    th.col(theta_cols::b) = b - R * nz.centre / nz.scale;
    return th;
}

/// Positive diagonal (the sign gauge): flipping an output row leaves every norm unchanged.
void fixSigns(const Problem &pb, VectorXd &th)
{
    Mat3 R = pb.R(th);
    Vec3 b = pb.b(th);
    for (int j = 0; j < 3; ++j) {
        if (R(j, j) < 0.0) {
            R.row(j) *= -1.0;
            b(j) *= -1.0;
        }
    }
    Eigen::Matrix<double, 9, 1> rowMajor;
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
            rowMajor(3 * j + k) = R(j, k);
    // θ_R = (PᵀP)⁻¹Pᵀ·vec(R): exact, as the flipped R keeps the model's structure.
    const MatrixXd PtP = pb.P.transpose() * pb.P;
    th.head(pb.P.cols()) = PtP.ldlt().solve(pb.P.transpose() * rowMajor);
    th.tail<3>() = b;
}

void fillCovariance(const Problem &pb, const VectorXd &w, GravityNormFit &fit, double tol,
                    bool weighted)
{
    VectorXd r;
    MatrixXd J;
    pb.evaluate(fit.params, r, J);
    const MatrixXd WJ = w.cwiseSqrt().asDiagonal() * J;
    const VectorXd colNorm = WJ.colwise().norm().transpose().cwiseMax(1e-300);
    const Eigen::JacobiSVD<MatrixXd> svd(WJ * colNorm.cwiseInverse().asDiagonal());
    const VectorXd sv = svd.singularValues();
    fit.condition = sv(0) / sv(sv.size() - 1);
    if (!(sv(sv.size() - 1) > tol * sv(0))) {
        fit.status = GravityNormFit::Status::NotDetermined;
        fit.message = "the Jacobian at the solution is rank deficient (relative singular value " +
                      std::to_string(sv(sv.size() - 1) / sv(0)) + "): " + fit.diagnosis.message;
        return;
    }
    const auto n = static_cast<double>(r.size());
    const double dof = n - static_cast<double>(pb.dim());
    double s2 = weightedCost(r, w) / std::max(dof, 1.0);
    if (weighted) {
        // σ from the noise model; scaled only when the residuals exceed what it predicts.
        fit.chi2PerDof = s2;
        const double tolRatio = 1.0 + 3.0 * std::sqrt(2.0 / std::max(dof, 1.0));
        if (s2 > tolRatio) {
            char note[200];
            std::snprintf(note, sizeof note,
                          "residuals are %.2fx larger than the noise model predicts "
                          "(chi2/dof = %.2f): uncertainties scaled by sqrt(chi2/dof)",
                          std::sqrt(s2), s2);
            fit.notes.emplace_back(note);
        } else {
            s2 = 1.0;
        }
    }
    fit.covariance = s2 * (WJ.transpose() * WJ).inverse();
    fit.paramSigma = fit.covariance.diagonal().cwiseSqrt();
}

/// σ of raw Θ: Θ is linear in θ for fixed normalisation, so Cov_Θ = A·Cov_θ·Aᵀ exactly.
void fillRawSigma(const Problem &pb, GravityNormFit &fit)
{
    const int k = pb.dim();
    MatrixXd A(30, k);
    for (int j = 0; j < k; ++j) {
        VectorXd e = VectorXd::Zero(k);
        e(j) = 1.0;
        const Theta t = rawTheta(pb.R(e), pb.b(e), fit.normalisation);
        A.col(j) = Eigen::Map<const VectorXd>(t.data(), 30);
    }
    const VectorXd var = (A * fit.covariance * A.transpose()).diagonal();
    fit.sigma = Eigen::Map<const Theta>(var.cwiseMax(0.0).cwiseSqrt().eval().data());
}

double rawSpread(const std::vector<Vec3> &poses, const RawNormalisation &nz, double g)
{
    double sum = 0.0;
    double sum2 = 0.0;
    for (const Vec3 &m : poses) {
        const double n = (m - nz.centre).norm();
        sum += n;
        sum2 += n * n;
    }
    const double count = static_cast<double>(poses.size());
    const double mean = sum / count;
    return g * std::sqrt(std::max(0.0, sum2 / count - mean * mean)) / mean;
}

/// Runs LM, reweighting for a robust loss until the weights settle.
int solve(const Problem &pb, RobustLoss loss, int maxIterations, const VectorXd &base, VectorXd &th,
          VectorXd &w)
{
    w = base;
    int total = 0;
    for (int outer = 0; outer < (loss == RobustLoss::None ? 1 : 30); ++outer) {
        const int it = levenbergMarquardt(pb, w, th, maxIterations);
        if (it < 0)
            return -1;
        total += it;
        VectorXd r;
        MatrixXd J;
        pb.evaluate(th, r, J);
        const VectorXd sq = base.cwiseSqrt();
        const VectorXd wNew =
            base.cwiseProduct(robustWeights(loss, r.cwiseProduct(sq), 1e-9 * pb.g * sq.minCoeff()));
        const double change = (wNew - w).cwiseAbs().maxCoeff();
        w = wNew;
        if (change < 1e-6)
            break;
    }
    return total;
}

} // namespace

std::vector<double> poseNormSigmas(const std::vector<Vec3> &poseMeans,
                                   const std::vector<double> &counts, const NoiseModel &noise,
                                   double rateHz, double gravity)
{
    const RawNormalisation nz = RawNormalisation::fromPoses(poseMeans);
    std::vector<double> out;
    for (std::size_t i = 0; i < poseMeans.size(); ++i) {
        const Vec3 n = (poseMeans[i] - nz.centre).normalized();
        const Vec3 sm = noise.restMeanSigma(std::max(counts[i], 1.0), rateHz);
        out.push_back(gravity / nz.scale * sm.cwiseProduct(n).norm());
    }
    return out;
}

GravityNormFit fitGravityNorm(const std::vector<Vec3> &poseMeans,
                              const GravityNormSettings &settings)
{
    GravityNormFit fit;
    fit.model = settings.model;
    fit.diagnosis = diagnosePoses(poseMeans, parameterCount(settings.model));
    if (settings.model == NormModel::Quadratic) {
        fit.message = kQuadraticNormRefusal;
        return fit;
    }
    if (!fit.diagnosis.sufficient) {
        fit.message = fit.diagnosis.message;
        return fit;
    }
    fit.normalisation = RawNormalisation::fromPoses(poseMeans);
    Problem pb;
    pb.P = structureOfR(settings.model);
    pb.g = settings.gravity;
    for (const Vec3 &m : poseMeans)
        pb.u.push_back(fit.normalisation.toUnit(m));
    VectorXd th = initialParameters(pb, settings.model);
    VectorXd base = VectorXd::Ones(static_cast<Eigen::Index>(pb.u.size()));
    const bool weighted = !settings.poseSigma.empty();
    if (weighted) {
        if (settings.poseSigma.size() != poseMeans.size()) {
            fit.message = "gravity-norm fit: " + std::to_string(settings.poseSigma.size()) +
                          " pose σ for " + std::to_string(poseMeans.size()) + " poses";
            return fit;
        }
        for (std::size_t i = 0; i < poseMeans.size(); ++i)
            base(static_cast<Eigen::Index>(i)) =
                1.0 / std::pow(std::max(settings.poseSigma[i], 1e-12), 2);
    }
    VectorXd w;
    fit.iterations = solve(pb, settings.loss, settings.maxIterations, base, th, w);
    fixSigns(pb, th);
    fit.params = th;
    fit.weights.assign(w.data(), w.data() + w.size());
    VectorXd r;
    MatrixXd J;
    pb.evaluate(th, r, J);
    fit.residuals.assign(r.data(), r.data() + r.size());
    fit.rms = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
    fit.rawNormSpread = rawSpread(poseMeans, fit.normalisation, pb.g);
    fit.sensor.kind = ModelKind::Linear;
    fit.sensor.theta = rawTheta(pb.R(th), pb.b(th), fit.normalisation);
    fit.status = GravityNormFit::Status::Ok;
    fillCovariance(pb, w, fit, settings.rankTolerance, weighted);
    if (fit.ok())
        fillRawSigma(pb, fit);
    if (fit.ok() && fit.iterations < 0) {
        fit.status = GravityNormFit::Status::NotConverged;
        fit.message = "Levenberg-Marquardt did not converge in " +
                      std::to_string(settings.maxIterations) + " iterations";
    }
    return fit;
}

namespace {

double leaveOneOutRms(const std::vector<Vec3> &poses, const GravityNormSettings &s, bool &ok)
{
    double sum = 0.0;
    ok = true;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        std::vector<Vec3> rest;
        GravityNormSettings si = s;
        si.poseSigma.clear();
        rest.reserve(poses.size() - 1);
        for (std::size_t j = 0; j < poses.size(); ++j)
            if (j != i) {
                rest.push_back(poses[j]);
                if (!s.poseSigma.empty())
                    si.poseSigma.push_back(s.poseSigma[j]);
            }
        const GravityNormFit f = fitGravityNorm(rest, si);
        if (!f.ok()) {
            ok = false;
            return 0.0;
        }
        const double r = calibratedNorm(f.sensor, poses[i]) - s.gravity;
        sum += r * r;
    }
    return std::sqrt(sum / static_cast<double>(poses.size()));
}

const char *axisLetter(const Vec3 &a)
{
    Eigen::Index k = 0;
    a.cwiseAbs().maxCoeff(&k);
    return k == 0 ? "X" : (k == 1 ? "Y" : "Z");
}

double criterionValue(const ModelSelectionRow &row, SelectionCriterion c)
{
    return c == SelectionCriterion::Aic ? row.aic
                                        : (c == SelectionCriterion::Bic ? row.bic : row.cvRms);
}

} // namespace

CrossValidationAdvice crossValidationAdvice(const std::vector<Vec3> &poseMeans, NormModel model,
                                            bool looFailed)
{
    CrossValidationAdvice a;
    a.model = model;
    a.parameters = parameterCount(model);
    a.poses = static_cast<int>(poseMeans.size());
    a.required = a.parameters + 2;
    const PoseDiagnosis all = diagnosePoses(poseMeans, a.parameters);
    a.distinctOrientations = all.distinctOrientations;
    bool looShort = looFailed || !all.sufficient;
    for (std::size_t i = 0; i < poseMeans.size() && !looShort; ++i) {
        std::vector<Vec3> rest = poseMeans;
        rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
        looShort = !diagnosePoses(rest, a.parameters).sufficient;
    }
    if (!looShort)
        return a;
    a.needed = true;
    const bool planar = all.planarity < 0.01;
    a.morePoses = std::max(1, a.required - a.distinctOrientations);
    if (planar)
        a.morePoses = std::max(a.morePoses, 2);
    std::ostringstream m;
    m << "The " << toString(model) << " model (" << a.parameters << " unknowns) ";
    if (all.sufficient)
        m << "fits these " << a.poses << " poses in " << a.distinctOrientations
          << " distinct orientations but cannot be cross-validated: each leave-one-out fit keeps "
          << a.poses - 1 << " poses and needs " << a.parameters + 1
          << " distinct orientations, so the poses need " << a.required << ". ";
    else
        m << "needs " << a.parameters + 1 << " distinct orientations to be fitted and "
          << a.required << " to be cross-validated; these " << a.poses << " poses have "
          << a.distinctOrientations << ". ";
    if (planar)
        m << "All poses lie near one plane (rotations about sensor axis "
          << axisLetter(all.weakAxis) << "): add " << a.morePoses
          << " more poses with the sensor's " << axisLetter(all.weakAxis)
          << " axis pointing up or down, or tilted 30 deg or more out of that plane";
    else
        m << "Add " << a.morePoses
          << (a.morePoses == 1 ? " more pose with a new orientation"
                               : " more poses with new orientations")
          << " (other faces up: +X, -X, +Y, -Y, +Z, -Z, or tilts of about 45 deg between them), "
             "each held still for a few seconds";
    m << "; until then the model selection cannot compare the " << toString(model)
      << " model with the simpler ones and uses the best one it can cross-validate.";
    a.message = m.str();
    return a;
}

ModelSelection selectNormModel(const std::vector<Vec3> &poseMeans, const GravityNormSettings &base,
                               SelectionCriterion criterion)
{
    ModelSelection sel;
    sel.criterion = criterion;
    double best = std::numeric_limits<double>::infinity();
    for (NormModel m :
         {NormModel::Bias, NormModel::ScaleBias, NormModel::Linear, NormModel::Quadratic}) {
        ModelSelectionRow row;
        row.model = m;
        row.parameters = parameterCount(m);
        GravityNormSettings s = base;
        s.model = m;
        const GravityNormFit f = fitGravityNorm(poseMeans, s);
        row.determined = f.ok();
        if (!row.determined) {
            row.note =
                m == NormModel::Quadratic ? "refused: not determined by norms" : "not determined";
            sel.rows.push_back(row);
            continue;
        }
        const double n = static_cast<double>(poseMeans.size());
        const double rss = std::max(f.rms * f.rms * n, 1e-300);
        row.rms = f.rms;
        row.aic = n * std::log(rss / n) + 2.0 * row.parameters;
        row.bic = n * std::log(rss / n) + row.parameters * std::log(n);
        bool cvOk = false;
        row.cvRms = leaveOneOutRms(poseMeans, s, cvOk);
        if (!cvOk) {
            row.cvRms = std::numeric_limits<double>::quiet_NaN();
            row.note = "a leave-one-out fit was not determined";
        }
        const double v = criterionValue(row, criterion);
        if (std::isfinite(v) && v < best) {
            best = v;
            sel.chosen = m;
            sel.anyDetermined = true;
        }
        sel.rows.push_back(row);
    }
    for (const ModelSelectionRow &row : sel.rows)
        if (row.model == NormModel::Linear && !(row.determined && std::isfinite(row.cvRms)))
            sel.advice = crossValidationAdvice(poseMeans, NormModel::Linear, row.determined);
    return sel;
}

std::string formatSelectionTable(const ModelSelection &selection)
{
    const char *crit = selection.criterion == SelectionCriterion::Aic
                           ? "AIC"
                           : (selection.criterion == SelectionCriterion::Bic ? "BIC" : "CV");
    std::ostringstream out;
    char line[200];
    std::snprintf(line, sizeof line, "%-11s %3s %13s %10s %10s %13s  %s\n", "model", "k",
                  "rms [m/s^2]", "AIC", "BIC", "LOO-CV [m/s^2]", "");
    out << line;
    for (const ModelSelectionRow &r : selection.rows) {
        const bool chosen = selection.anyDetermined && r.model == selection.chosen;
        if (r.determined)
            std::snprintf(line, sizeof line, "%-11s %3d %13.6g %10.2f %10.2f %13.6g  %s\n",
                          toString(r.model).c_str(), r.parameters, r.rms, r.aic, r.bic, r.cvRms,
                          chosen ? "<- chosen" : r.note.c_str());
        else
            std::snprintf(line, sizeof line, "%-11s %3d %13s %10s %10s %13s  %s\n",
                          toString(r.model).c_str(), r.parameters, "-", "-", "-", "-",
                          r.note.c_str());
        out << line;
    }
    out << "criterion: " << crit << " (smallest wins)\n";
    return out.str();
}

PoseOutlier outlyingPose(const std::vector<Vec3> &poseMeans, const GravityNormSettings &settings,
                         const GravityNormFit &fit, const GravityNormLimits &limits)
{
    PoseOutlier worst;
    const std::size_t n = poseMeans.size();
    // The fit without a pose must keep enough poses beyond its parameters for its residuals to
    // say how well the others agree.
    const std::size_t k = static_cast<std::size_t>(parameterCount(settings.model));
    if (fit.status == GravityNormFit::Status::NotDetermined || n < limits.minPosesForOutlierTest ||
        n < k + 1 + limits.minSparePoses || fit.residuals.size() != n)
        return worst;
    // σ of one pose's residual from the others' RMS, with their degrees of freedom.
    const double dofScale = std::sqrt(static_cast<double>(n - 1) / static_cast<double>(n - 1 - k));
    const double floor = limits.outlierFloorG * settings.gravity;
    double worstRatio = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i < fit.weights.size() && fit.weights[i] < 0.5)
            continue; // the robust loss already set it aside
        std::vector<Vec3> others;
        GravityNormSettings s = settings;
        s.poseSigma.clear();
        for (std::size_t j = 0; j < n; ++j)
            if (j != i) {
                others.push_back(poseMeans[j]);
                if (j < settings.poseSigma.size())
                    s.poseSigma.push_back(settings.poseSigma[j]);
            }
        if (s.poseSigma.size() != others.size())
            s.poseSigma.clear();
        const GravityNormFit loo = fitGravityNorm(others, s);
        if (!loo.ok())
            continue;
        const double error = calibratedNorm(loo.sensor, poseMeans[i]) - settings.gravity;
        const double sigma = loo.rms * dofScale;
        const double ratio = std::abs(error) / std::max(sigma, 1e-300);
        if (std::abs(error) > floor && ratio > limits.outlierRatio && ratio > worstRatio) {
            worstRatio = ratio;
            worst = {true, i, error, sigma};
        }
    }
    return worst;
}

std::vector<std::string> gravityNormInconsistencies(const GravityNormFit &fit, double gravity,
                                                    double nominalScale, const std::string &units,
                                                    const GravityNormLimits &limits,
                                                    const std::vector<Vec3> *poseMeans,
                                                    const GravityNormSettings *settings)
{
    std::vector<std::string> why;
    char buf[400];
    if (fit.status == GravityNormFit::Status::NotConverged)
        why.push_back(fit.message.empty() ? "the gravity-norm fit did not converge" : fit.message);
    const bool given = nominalScale > 0.0;
    const double nominal = given ? nominalScale : fit.normalisation.scale;
    const Mat3 T = fit.sensor.T();
    const char *const axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const double ratio = T(k, k) * nominal / gravity;
        if (std::isfinite(ratio) && std::abs(ratio - 1.0) <= limits.maxScaleDeviation)
            continue;
        std::snprintf(buf, sizeof buf,
                      "the sensitivity of %s (T_%s%s x nominal / g = %.3g) is %.0f %% from the "
                      "%s %.6g %s per g (limit %.0f %%)",
                      axes[k], axes[k], axes[k], ratio, 100.0 * std::abs(ratio - 1.0),
                      given ? "nominal" : "poses' own scale, about", nominal, units.c_str(),
                      100.0 * limits.maxScaleDeviation);
        why.emplace_back(buf);
    }
    double sw = 0.0, swr2 = 0.0;
    for (std::size_t i = 0; i < fit.residuals.size(); ++i) {
        const double w = i < fit.weights.size() ? fit.weights[i] : 1.0;
        sw += w;
        swr2 += w * fit.residuals[i] * fit.residuals[i];
    }
    const double rms = sw > 0.0 ? std::sqrt(swr2 / sw) : 0.0;
    if (poseMeans && settings) {
        const PoseOutlier odd = outlyingPose(*poseMeans, *settings, fit, limits);
        if (odd.found) {
            std::snprintf(
                buf, sizeof buf,
                "pose %zu disagrees with the others: fitted without it, the others "
                "agree to %.2g m/s^2 (1 sigma) but predict its norm %+.3g m/s^2 off "
                "(%.0f times that, limit %.0f times and %.1f %% of g); redo that pose, held "
                "still, and check that the sensor was not touched during it",
                odd.pose, odd.othersSigma, odd.predictionError,
                std::abs(odd.predictionError) / std::max(odd.othersSigma, 1e-300),
                limits.outlierRatio, 100.0 * limits.outlierFloorG);
            why.emplace_back(buf);
        }
    }
    if (!(rms <= limits.maxRmsG * gravity)) {
        std::vector<std::size_t> order(fit.residuals.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = i;
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return std::abs(fit.residuals[a]) > std::abs(fit.residuals[b]);
        });
        std::string worst;
        for (std::size_t j = 0; j < std::min<std::size_t>(3, order.size()); ++j) {
            std::snprintf(buf, sizeof buf, "%spose %zu (%+.3g m/s^2)", j ? ", " : "", order[j],
                          fit.residuals[order[j]]);
            worst += buf;
        }
        std::snprintf(buf, sizeof buf,
                      "the gravity-norm residual RMS %.3g m/s^2 is %.1f %% of g (limit %.0f %%): "
                      "the poses do not agree on one calibration; largest residuals: %s; redo "
                      "those poses, held still, and check the recording",
                      rms, 100.0 * rms / gravity, 100.0 * limits.maxRmsG, worst.c_str());
        why.emplace_back(buf);
    }
    return why;
}

} // namespace accelcal
