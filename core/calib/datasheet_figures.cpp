// Datasheet figures from the fitted model (docs/physics.md §6).
#include "core/calib/datasheet_figures.h"

#include "core/base/strformat.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace accelcal {

const char *const kDatasheetAdvice =
    "a part far outside its datasheet usually means a wiring or range-setting mistake";

namespace {

const char *const kPair[3] = {"xy", "yz", "zx"};

/// "value ± σ", both to the σ's second significant digit (at most 9 decimals).
std::string pm(const Figure &f)
{
    int decimals = 3;
    if (f.sigma > 0.0 && std::isfinite(f.sigma))
        decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(f.sigma))), 0, 9);
    return strformat("%.*f ± %.*f", decimals, f.value, decimals, f.sigma);
}

/// The figures as one flat vector, so that one Jacobian propagates them all.
namespace idx {
constexpr int kPerAxis = 9;
constexpr int sens = 0, dev = 1, offCounts = 2, offMg = 3, crossMrad = 4, crossPct = 6, quad = 8;
constexpr int nonOrth = 3 * kPerAxis; // + pair
constexpr int count = nonOrth + 3;
} // namespace idx

using Values = Eigen::Matrix<double, idx::count, 1>;

/// The other two axes of i, in x, y, z order.
std::array<int, 2> others(int i)
{
    return i == 0 ? std::array<int, 2>{1, 2}
                  : (i == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1});
}

/// Q(δ) = A·δ12 + S·δ2: the second-order part of f(E₀ + δ) − f(E₀) (exact for this model).
Vec3 quadraticPart(const SensorModel &m, const Vec3 &d)
{
    const Vec3 d12(d.x() * d.y(), d.y() * d.z(), d.z() * d.x());
    const Vec3 d2 = d.cwiseProduct(d);
    return m.A() * d12 + m.S() * d2;
}

bool compute(const SensorModel &m, double g, double nominal, Values &v, Diagnosis &why)
{
    const Mat3 T = m.T();
    if (!T.allFinite() || std::abs(T.determinant()) <= 1e-12 * std::pow(T.norm(), 3)) {
        why = {DiagnosisCode::DatasheetTSingular, {}, {}};
        return false;
    }
    Vec3 e0;
    if (!invertModel(m, Vec3::Zero(), e0, 1e-10 * g)) {
        why = {DiagnosisCode::DatasheetNoZeroReading, {}, {}};
        return false;
    }
    // One more Newton step: invertModel stops at its tolerance, and the Jacobian of the figures
    // takes differences of E₀ between models 10⁻³σ apart.
    e0 -= m.jacobian(e0).partialPivLu().solve(m.apply(e0));
    const Mat3 J = m.jacobian(e0);
    const Eigen::PartialPivLU<Mat3> lu(J);
    const Mat3 M = g * lu.inverse();
    if (!M.allFinite() || M.diagonal().cwiseAbs().minCoeff() <= 0.0) {
        why = {DiagnosisCode::DatasheetZeroDiagonal, {}, {}};
        return false;
    }
    v.setZero();
    for (int i = 0; i < 3; ++i) {
        double *a = v.data() + i * idx::kPerAxis;
        const double s = M(i, i);
        a[idx::sens] = s;
        a[idx::dev] = nominal > 0.0 ? 100.0 * (s / nominal - 1.0) : 0.0;
        a[idx::offCounts] = e0[i];
        a[idx::offMg] = 1000.0 * e0[i] / s;
        const auto o = others(i);
        for (int k = 0; k < 2; ++k) {
            const double c = M(i, o[k]) / s;
            a[idx::crossMrad + k] = 1000.0 * std::atan(c);
            a[idx::crossPct + k] = 100.0 * c;
        }
        if (m.kind == ModelKind::Quadratic) {
            const Vec3 q = lu.solve(quadraticPart(m, M.col(i))); // LSB per g²
            a[idx::quad] = 1e6 * q[i] / s;                       // µg/g²
        }
    }
    for (int p = 0; p < 3; ++p) {
        const int i = p, j = (p + 1) % 3;
        v[idx::nonOrth + p] =
            1000.0 * nonOrthogonalityRad(M.row(i).transpose(), M.row(j).transpose());
    }
    return v.allFinite();
}

Figure figure(const Values &v, const Values &s, int k)
{
    Figure f;
    f.value = v[k];
    f.sigma = s[k];
    return f;
}

void check(Figure &f, double limit)
{
    if (!(limit > 0.0))
        return;
    f.limit = limit;
    f.outside = std::abs(f.value) > limit;
}

} // namespace

double nonOrthogonalityRad(const Vec3 &a, const Vec3 &b)
{
    return std::asin(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

DatasheetFigures datasheetFigures(const SensorModel &model, const Mat30 &covariance, double gravity,
                                  double nominalScale, const std::optional<DatasheetLimits> &limits)
{
    DatasheetFigures d;
    d.gravity = gravity;
    d.nominalScale = nominalScale;
    d.hasNominal = nominalScale > 0.0;
    d.quadratic = model.kind == ModelKind::Quadratic;
    d.limits = limits;
    Values v;
    if (!compute(model, gravity, nominalScale, v, d.problem))
        return d;

    // First-order propagation: D = ∂figures/∂vec(Θ) by central differences over the model's
    // free parameters (the linear model's A and S are fixed at 0), σ² = diag(D·Σ·Dᵀ).
    Eigen::Matrix<double, idx::count, 30> D = Eigen::Matrix<double, idx::count, 30>::Zero();
    for (int k = 0; k < 30; ++k) {
        const int col = k / 3;
        if (!d.quadratic && col >= theta_cols::A && col < theta_cols::b)
            continue;
        const double var = covariance(k, k);
        if (!(var > 0.0))
            continue;
        const double h = 1e-3 * std::sqrt(var);
        SensorModel plus = model, minus = model;
        plus.theta.data()[k] += h;
        minus.theta.data()[k] -= h;
        Values vp, vm;
        Diagnosis ignored;
        if (!compute(plus, gravity, nominalScale, vp, ignored) ||
            !compute(minus, gravity, nominalScale, vm, ignored)) {
            d.problem = {DiagnosisCode::DatasheetNotPropagated, {}, {}};
            return d;
        }
        D.col(k) = (vp - vm) / (2.0 * h);
    }
    const Values sigma = (D * covariance * D.transpose()).diagonal().cwiseMax(0.0).cwiseSqrt();

    for (int i = 0; i < 3; ++i) {
        AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        const int base = i * idx::kPerAxis;
        a.sensitivity = figure(v, sigma, base + idx::sens);
        a.deviationPct = figure(v, sigma, base + idx::dev);
        a.offsetCounts = figure(v, sigma, base + idx::offCounts);
        a.offsetMg = figure(v, sigma, base + idx::offMg);
        a.crossTo = others(i);
        for (std::size_t k = 0; k < 2; ++k) {
            a.crossMrad[k] = figure(v, sigma, base + idx::crossMrad + static_cast<int>(k));
            a.crossPct[k] = figure(v, sigma, base + idx::crossPct + static_cast<int>(k));
        }
        a.nonlinearityUgPerG2 = figure(v, sigma, base + idx::quad);
    }
    for (int p = 0; p < 3; ++p)
        d.nonOrthogonalityMrad[static_cast<std::size_t>(p)] = figure(v, sigma, idx::nonOrth + p);
    d.valid = true;

    if (!limits)
        return d;
    const DatasheetLimits &l = *limits;
    for (int i = 0; i < 3; ++i) {
        AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        if (d.hasNominal) {
            check(a.deviationPct, 100.0 * l.sensitivityTol);
            if (a.deviationPct.outside)
                d.outside.push_back(strformat(
                    "%s sensitivity %.6g LSB/g is %+.1f %% from the nominal %.6g LSB/g, outside "
                    "the %s datasheet's ±%.3g %%",
                    kAxisName[i], a.sensitivity.value, a.deviationPct.value, nominalScale,
                    l.part.c_str(), 100.0 * l.sensitivityTol));
        }
        check(a.offsetMg, l.offsetTolMg[i]);
        if (a.offsetMg.outside)
            d.outside.push_back(strformat("%s zero-g offset %.1f mg is outside the %s datasheet's "
                                          "±%.3g mg",
                                          kAxisName[i], a.offsetMg.value, l.part.c_str(),
                                          l.offsetTolMg[i]));
        for (std::size_t k = 0; k < 2; ++k) {
            check(a.crossPct[k], 100.0 * l.crossAxisTol);
            if (a.crossPct[k].outside)
                d.outside.push_back(strformat(
                    "%s cross-axis sensitivity to %s %.2f %% is outside the %s datasheet's "
                    "±%.3g %%",
                    kAxisName[i], kAxisName[a.crossTo[k]], a.crossPct[k].value, l.part.c_str(),
                    100.0 * l.crossAxisTol));
        }
        if (d.quadratic) {
            check(a.nonlinearityUgPerG2, 1e6 * l.quadraticTolPerG);
            if (a.nonlinearityUgPerG2.outside)
                d.outside.push_back(strformat(
                    "%s nonlinearity %.0f µg/g² is outside the %s datasheet's ±%.0f µg/g²",
                    kAxisName[i], a.nonlinearityUgPerG2.value, l.part.c_str(),
                    1e6 * l.quadraticTolPerG));
        }
    }
    return d;
}

Mat30 figuresCovariance(const FitResult &fit)
{
    Mat30 cov = fit.covariance;
    if (fit.variant != ModelVariant::QuadraticSpherePinned || !(fit.sphereConventionSigma > 0.0))
        return cov;
    // |f(E)/g|² − 1 (the calibrated magnitude, as FitResult::outputSigma takes it), with the
    // fitted linear part f ≈ T·E + b, in raw-unit coefficients of φ(E): E2 (TᵀT)_jj/g², E12
    // 2(TᵀT)_xy/g², 2(TᵀT)_yz/g², 2(TᵀT)_zx/g², E 2(Tᵀb)/g², 1 |b|²/g² − 1.
    const Mat3 T = fit.model.T();
    const Vec3 b = fit.model.b();
    const Mat3 G = T.transpose() * T;
    const Vec3 Gb = T.transpose() * b;
    const double g2 = fit.gravity * fit.gravity;
    const int cross[3][2] = {{0, 1}, {1, 2}, {2, 0}}; // E12 = [ExEy, EyEz, EzEx]
    for (int r = 0; r < 3; ++r) {
        Eigen::Matrix<double, 30, 1> v = Eigen::Matrix<double, 30, 1>::Zero();
        for (int j = 0; j < 3; ++j) {
            v[3 * (theta_cols::S + j) + r] = G(j, j) / g2;
            v[3 * (theta_cols::A + j) + r] = 2.0 * G(cross[j][0], cross[j][1]) / g2;
            v[3 * (theta_cols::T + j) + r] = 2.0 * Gb[j] / g2;
        }
        v[3 * theta_cols::b + r] = b.squaredNorm() / g2 - 1.0;
        cov += fit.sphereConventionSigma * fit.sphereConventionSigma * v * v.transpose();
    }
    return cov;
}

DatasheetFigures datasheetFigures(const SensorModel &model, const Mat30 &covariance,
                                  const SessionInfo &session)
{
    return datasheetFigures(model, covariance, session.gravity, session.nominalScale,
                            datasheetLimits(session.part));
}

std::string formatDatasheetFigures(const DatasheetFigures &d)
{
    if (!d.valid)
        return strformat("datasheet figures: not available: %s\n", d.problem.english().c_str());
    auto lim = [](const Figure &f, const char *unit) {
        if (!(f.limit > 0.0))
            return std::string();
        return strformat(" [±%g %s%s]", f.limit, unit, f.outside ? ", OUTSIDE" : "");
    };
    std::string t = "datasheet figures (per sensor axis, ± 1σ";
    t += d.limits ? strformat("; %s datasheet limits in brackets):\n", d.limits->part.c_str())
                  : std::string("):\n");
    for (int i = 0; i < 3; ++i) {
        const AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        t += strformat("  %s sensitivity %s LSB/g", kAxisName[i], pm(a.sensitivity).c_str());
        if (d.hasNominal)
            t += strformat(", %s %% from the nominal %g", pm(a.deviationPct).c_str(),
                           d.nominalScale) +
                 lim(a.deviationPct, "%");
        t += "\n";
        t += strformat("  %s zero-g offset %s counts = %s mg", kAxisName[i],
                       pm(a.offsetCounts).c_str(), pm(a.offsetMg).c_str()) +
             lim(a.offsetMg, "mg") + "\n";
        t += strformat("  %s cross-axis", kAxisName[i]);
        for (std::size_t k = 0; k < 2; ++k)
            t += strformat("%s to %s %s mrad (%.3f %%)", k ? "," : "", kAxisName[a.crossTo[k]],
                           pm(a.crossMrad[k]).c_str(), a.crossPct[k].value) +
                 lim(a.crossPct[k], "%");
        t += "\n";
        if (d.quadratic)
            t += strformat("  %s nonlinearity %s µg/g²", kAxisName[i],
                           pm(a.nonlinearityUgPerG2).c_str()) +
                 lim(a.nonlinearityUgPerG2, "µg/g²") + "\n";
    }
    t += "  non-orthogonality (90° − angle between sensor axes):";
    for (int p = 0; p < 3; ++p)
        t += strformat("%s %s %s mrad", p ? "," : "", kPair[p],
                       pm(d.nonOrthogonalityMrad[static_cast<std::size_t>(p)]).c_str());
    t += "\n";
    for (const std::string &o : d.outside)
        t += "  OUTSIDE THE DATASHEET: " + o + "\n";
    if (!d.outside.empty())
        t += strformat("  %s\n", kDatasheetAdvice);
    return t;
}

} // namespace accelcal
