#include "core/calib/expanded_uncertainty.h"

#include "core/base/strformat.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace accelcal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGoldenAngle = 2.39996322972865332; // π·(3 − √5), rad

int index(UncertaintySource s)
{
    return static_cast<int>(s);
}

/// φᵀ·C_r·φ: the variance of output r of Θ·φ when vec(Θ) (column-major) has covariance C.
double outputVariance(const Mat30 &c, const Regressor &phi, int r)
{
    double v = 0.0;
    for (int a = 0; a < 10; ++a)
        for (int b = 0; b < 10; ++b)
            v += phi[a] * phi[b] * c(3 * a + r, 3 * b + r);
    return v;
}

/// Accumulates the points of one shell.
struct ShellSum
{
    std::array<std::array<double, kUncertaintySourceCount>, 3> sum{};
    Vec3 worst = Vec3::Zero();
    int points = 0;

    void add(const OutputBudget &b, double k)
    {
        const Vec3 total = b.total();
        for (int r = 0; r < 3; ++r) {
            for (int s = 0; s < kUncertaintySourceCount; ++s)
                sum[r][s] += b.variance[s][r];
            worst[r] = std::max(worst[r], k * std::sqrt(std::max(0.0, total[r])));
        }
        ++points;
    }

    UncertaintyShell finish(double minG, double maxG, double k) const
    {
        UncertaintyShell out;
        out.minG = minG;
        out.maxG = maxG;
        out.points = points;
        for (int r = 0; r < 3; ++r) {
            AxisUncertainty &a = out.axis[r];
            double total = 0.0;
            for (int s = 0; s < kUncertaintySourceCount; ++s) {
                a.budget[s] = sum[r][s] / points;
                total += a.budget[s];
            }
            a.worstMps2 = worst[r];
            a.rmsMps2 = k * std::sqrt(std::max(0.0, total));
        }
        return out;
    }
};

/// The session's range of calibrated magnitudes, in g (see ExpandedUncertaintyOptions).
bool sessionRange(const FitResult &fit, const SampleSeries &samples, double smoothingS, double &lo,
                  double &hi)
{
    lo = hi = 1.0;
    bool measured = false;
    const auto take = [&](const Vec3 &raw) {
        const double m = fit.model.apply(raw).norm() / fit.gravity;
        if (std::isfinite(m)) {
            lo = std::min(lo, m);
            hi = std::max(hi, m);
            measured = true;
        }
    };
    for (const TrialFit &t : fit.trials) {
        if (!t.used)
            continue;
        const Segmentation &seg = t.segmentation;
        take(seg.restMean);
        const Span &w = seg.motion;
        if (t.kind != TrialKind::Slide || w.size() < 2 || w.end > samples.size())
            continue;
        const double dt = medianTimeStep(samples.t, w.begin, w.end);
        if (!(dt > 0.0))
            continue;
        const std::size_t n = std::max<std::size_t>(
            1, static_cast<std::size_t>(std::lround(std::max(0.0, smoothingS) / dt)));
        if (w.size() < n)
            continue;
        Vec3 sum = Vec3::Zero();
        for (std::size_t i = w.begin; i < w.end; ++i) {
            sum += samples.e[i];
            if (i >= w.begin + n)
                sum -= samples.e[i - n];
            if (i + 1 >= w.begin + n)
                take(sum / static_cast<double>(n));
        }
    }
    return measured;
}

/// Median over the used trials of each rest's per-sample σ, raw units per axis.
Vec3 sampleSigmaRaw(const FitResult &fit)
{
    std::array<std::vector<double>, 3> v;
    for (const TrialFit &t : fit.trials)
        if (t.used)
            for (int r = 0; r < 3; ++r)
                v[r].push_back(t.segmentation.restSigma[r]);
    Vec3 out = Vec3::Zero();
    for (int r = 0; r < 3; ++r)
        if (!v[r].empty()) {
            std::vector<double> &x = v[r];
            std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2),
                             x.end());
            out[r] = x[x.size() / 2];
        }
    return out;
}

std::string mg(double mps2, double g)
{
    const double v = mps2 / (1e-3 * g);
    return v < 10.0 ? strformat("%.2f mg", v) : strformat("%.1f mg", v);
}

std::string percent(double fraction)
{
    if (fraction > 0.0 && fraction < 0.005)
        return "<1 %";
    return strformat("%.0f %%", 100.0 * fraction);
}

} // namespace

Vec3 fibonacciDirection(int i, int n)
{
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double a = kGoldenAngle * i;
    return Vec3(rho * std::cos(a), rho * std::sin(a), z);
}

std::vector<UncertaintySource> statedSources(const ExpandedUncertainty &u)
{
    if (u.budgetSplit)
        return {UncertaintySource::Noise,   UncertaintySource::Fixture,
                UncertaintySource::Caliper, UncertaintySource::Integration,
                UncertaintySource::Model,   UncertaintySource::Excess};
    return {UncertaintySource::Parameters, UncertaintySource::Model};
}

std::string sourceKey(UncertaintySource s)
{
    switch (s) {
    case UncertaintySource::Noise:
        return "noise";
    case UncertaintySource::Fixture:
        return "fixture";
    case UncertaintySource::Caliper:
        return "caliper";
    case UncertaintySource::Integration:
        return "integration";
    case UncertaintySource::Model:
        return "model";
    case UncertaintySource::Excess:
        return "excess";
    case UncertaintySource::Parameters:
        break;
    }
    return "parameters";
}

std::string describe(UncertaintySource s)
{
    switch (s) {
    case UncertaintySource::Noise:
        return "sensor noise";
    case UncertaintySource::Fixture:
        return "fixture placement";
    case UncertaintySource::Caliper:
        return "caliper";
    case UncertaintySource::Integration:
        return "slide integration";
    case UncertaintySource::Model:
        return "model error";
    case UncertaintySource::Excess:
        return "unexplained scatter (χ²/dof scaling)";
    case UncertaintySource::Parameters:
        break;
    }
    return "parameters (not split by source)";
}

OutputBudget::OutputBudget()
{
    for (Vec3 &v : variance)
        v.setZero();
}

Vec3 OutputBudget::total() const
{
    Vec3 t = Vec3::Zero();
    for (const Vec3 &v : variance)
        t += v;
    return t;
}

double AxisUncertainty::share(UncertaintySource s) const
{
    double total = 0.0;
    for (double v : budget)
        total += v;
    return total > 0.0 ? budget[index(s)] / total : 0.0;
}

OutputBudget outputBudget(const FitResult &fit, const Vec3 &raw)
{
    // The terms of FitResult::outputSigma, one by one (docs/physics.md §7).
    OutputBudget b;
    const Regressor phi = regressor(raw);
    const Vec3 u = fit.normalization.normalise(raw);
    const double magnitude2 = (fit.model.apply(raw) / fit.gravity).squaredNorm();
    const double off = fit.sphereConventionSigma * std::abs(magnitude2 - 1.0);
    const Vec3 quad2 = fit.unmodelledQuadraticVariance(u);
    const double direct = fit.staticModelErrorMps2 * fit.staticModelErrorMps2 + off * off;
    const CovarianceBySource &c = fit.covarianceBySource;
    for (int r = 0; r < 3; ++r) {
        b.variance[index(UncertaintySource::Model)][r] = direct + quad2[r];
        if (!c.available) {
            b.variance[index(UncertaintySource::Parameters)][r] =
                outputVariance(fit.covariance, phi, r);
            continue;
        }
        b.variance[index(UncertaintySource::Noise)][r] = outputVariance(c.noise, phi, r);
        b.variance[index(UncertaintySource::Fixture)][r] = outputVariance(c.fixture, phi, r);
        b.variance[index(UncertaintySource::Caliper)][r] = outputVariance(c.caliper, phi, r);
        b.variance[index(UncertaintySource::Integration)][r] =
            outputVariance(c.integration, phi, r);
        b.variance[index(UncertaintySource::Model)][r] += outputVariance(c.modelError, phi, r);
        b.variance[index(UncertaintySource::Excess)][r] = outputVariance(c.excess, phi, r);
    }
    return b;
}

double effectiveDegreesOfFreedom(const FitResult &fit)
{
    if (!fit.fixturePrecisionEstimated || !(fit.fixturePrecisionDof > 0.0) ||
        !fit.covarianceBySource.available)
        return kInf;
    // Welch–Satterthwaite (JCGM 100:2008 G.4.1) with every source but the estimated fixture
    // precision known to many degrees of freedom; the worst axis over the 1 g directions decides.
    constexpr int n = 500;
    Vec3 total = Vec3::Zero(), fixture = Vec3::Zero();
    Vec3 e;
    for (int i = 0; i < n; ++i) {
        if (!invertModel(fit.model, fit.gravity * fibonacciDirection(i, n), e, 1e-9 * fit.gravity))
            continue;
        const OutputBudget b = outputBudget(fit, e);
        total += b.total();
        fixture += b.variance[static_cast<std::size_t>(UncertaintySource::Fixture)];
    }
    double dof = kInf;
    for (int r = 0; r < 3; ++r)
        if (fixture[r] > 0.0)
            dof = std::min(dof, fit.fixturePrecisionDof * (total[r] / fixture[r]) *
                                    (total[r] / fixture[r]));
    return dof;
}

Vec3 expandedUncertaintyAt(const FitResult &fit, const Vec3 &raw)
{
    if (!fit.determined || !fit.covariance.allFinite())
        return Vec3::Constant(kInf);
    const Vec3 v = outputBudget(fit, raw).total();
    return coverageFactorFor(fit.effectiveDof) * v.cwiseMax(0.0).cwiseSqrt();
}

Diagnosis uncertaintyRefusal(const FitResult &fit)
{
    if (!fit.determined)
        return fit.refusal.empty() ? Diagnosis{DiagnosisCode::UncertaintyFitNotDetermined, {}, {}}
                                   : Diagnosis{DiagnosisCode::UncertaintyFitNotDeterminedBecause,
                                               {DiagnosisArg::cite(fit.refusal)},
                                               {}};
    if (!fit.covariance.allFinite() || !fit.model.theta.allFinite())
        return {DiagnosisCode::UncertaintyNotFinite, {}, {}};
    if (fit.information.rows() == 30 && fit.information.cols() == 30) {
        // As lsq::directionSigmas: an eigenvalue below 1e-13 of the largest is a combination the
        // data do not see at all; the solver's pseudo-inverse gives it zero covariance.
        const Eigen::MatrixXd P = variantMap(fit.variant);
        const Eigen::MatrixXd F = P.transpose() * fit.information * P;
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(F, Eigen::EigenvaluesOnly);
        const double top = es.eigenvalues().maxCoeff();
        if (!(top > 0.0) || !(es.eigenvalues().minCoeff() > 1e-13 * top))
            return {DiagnosisCode::UncertaintyUnseenCombination,
                    {DiagnosisArg::word(describe(fit.variant))},
                    {}};
    }
    return {};
}

double coverageFactorFor(double dof)
{
    // JCGM 100:2008 Table G.2, p = 95.45 % (k = 2 for a normal distribution), interpolated
    // linearly in 1/ν.
    static const double nu[] = {1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13,
                                14, 15, 16, 17, 18, 19, 20, 25, 30, 35, 40, 45, 50};
    static const double t[] = {13.97, 4.53, 3.31, 2.87, 2.65, 2.52, 2.43, 2.37, 2.32,
                               2.28,  2.25, 2.23, 2.21, 2.20, 2.18, 2.17, 2.16, 2.15,
                               2.14,  2.13, 2.11, 2.09, 2.07, 2.06, 2.06, 2.05};
    if (!(dof > 0.0))
        return 2.0;
    if (dof <= nu[0])
        return t[0];
    // From 50 degrees of freedom on, k = 2 (t is then within 2.5 % of it: JCGM 100:2008 G.6.6
    // allows k = 2 when ν_eff is large).
    if (dof >= 50.0)
        return 2.0;
    int i = 1;
    while (nu[i] < dof)
        ++i;
    const double a = 1.0 / nu[i - 1], b = 1.0 / nu[i], x = 1.0 / dof;
    return t[i - 1] + (t[i] - t[i - 1]) * (x - a) / (b - a);
}

ExpandedUncertainty expandedUncertainty(const FitResult &fit, const SampleSeries &samples,
                                        const ExpandedUncertaintyOptions &opt)
{
    ExpandedUncertainty out;
    out.gravity = fit.gravity;
    out.budgetSplit = fit.covarianceBySource.available;
    // A refusal states nothing but why: every U stays +inf.
    const auto refuse = [&out](const Diagnosis &why) {
        ExpandedUncertainty r;
        r.gravity = out.gravity;
        r.budgetSplit = out.budgetSplit;
        r.refusal = why;
        return r;
    };
    if (const Diagnosis why = uncertaintyRefusal(fit); !why.empty())
        return refuse(why);
    out.effectiveDof = fit.effectiveDof;
    out.coverageFactor = coverageFactorFor(out.effectiveDof);
    const double k = out.coverageFactor;
    const double g = fit.gravity;
    const int n = std::max(opt.directions, 500);
    out.directions = n;

    // 1 g: the directions, with the sample noise at the same raw readings.
    const Vec3 sigmaRaw = sampleSigmaRaw(fit);
    ShellSum one;
    Vec3 noise2 = Vec3::Zero();
    Vec3 single = Vec3::Zero();
    Vec3 e;
    for (int i = 0; i < n; ++i) {
        const Vec3 f = g * fibonacciDirection(i, n);
        if (!invertModel(fit.model, f, e, 1e-9 * g))
            return refuse(
                {DiagnosisCode::UncertaintyNotInvertible,
                 {DiagnosisArg::number(f.x() / g, 'f', 3), DiagnosisArg::number(f.y() / g, 'f', 3),
                  DiagnosisArg::number(f.z() / g, 'f', 3)},
                 {}});
        const OutputBudget b = outputBudget(fit, e);
        one.add(b, k);
        const Mat3 J = fit.model.jacobian(e);
        const Vec3 s2 = J.cwiseAbs2() * sigmaRaw.cwiseAbs2();
        noise2 += s2;
        single = single.cwiseMax(k * (b.total() + s2).cwiseMax(0.0).cwiseSqrt());
    }
    out.oneG = one.finish(1.0, 1.0, k);
    out.sampleNoiseSigma = (noise2 / n).cwiseSqrt();
    out.sampleExpandedWorst = single;

    // The session's range of magnitudes.
    double lo = 1.0, hi = 1.0;
    out.sessionRangeMeasured = sessionRange(fit, samples, opt.smoothingS, lo, hi);
    if (hi - lo <= 1e-12) {
        out.session = out.oneG;
    } else {
        const int levels = std::max(opt.magnitudes, 2);
        ShellSum sum;
        for (int m = 0; m < levels; ++m) {
            const double level = lo + (hi - lo) * m / (levels - 1);
            for (int i = 0; i < n; ++i) {
                const Vec3 f = level * g * fibonacciDirection(i, n);
                if (!invertModel(fit.model, f, e, 1e-9 * g))
                    return refuse({DiagnosisCode::UncertaintyNotInvertibleInRange,
                                   {DiagnosisArg::number(level, 'f', 3)},
                                   {}});
                sum.add(outputBudget(fit, e), k);
            }
        }
        out.session = sum.finish(lo, hi, k);
    }
    out.exportable = fit.exportable();
    out.notExportable = fit.whyNotExportable();
    out.valid = true;
    return out;
}

std::vector<std::string> describeExpandedUncertainty(const ExpandedUncertainty &u)
{
    if (!u.valid)
        return {"No expanded uncertainty can be stated: " + u.refusal.english() + "."};
    const double g = u.gravity;
    std::vector<std::string> lines;
    lines.push_back(strformat(
        "Expanded uncertainty of the calibrated output, U = %g u_c (GUM, k = %g, about 95 %% "
        "coverage), per fixture axis; mg = 1e-3 g with g = %.5f m/s². U covers the calibration "
        "(parameters and model error), not the noise of the reading itself.",
        u.coverageFactor, u.coverageFactor, g));
    if (u.coverageFactor != 2.0)
        lines.push_back(strformat(
            "k = %.3g, not 2: the fixture precision is estimated from few mounts, and u_c has "
            "%.1f effective degrees of freedom (Welch–Satterthwaite; k is Student's t for 95.45 "
            "%%)",
            u.coverageFactor, u.effectiveDof));
    if (!u.exportable)
        lines.push_back("Not a valid calibration: " + u.notExportable +
                        ". The figures below are for information only.");
    const std::string range =
        u.sessionRangeMeasured
            ? strformat("over the session's %.3f-%.3f g", u.session.minG, u.session.maxG)
            : std::string("over the session's range (no trial data: 1 g only)");
    const std::vector<UncertaintySource> sources = statedSources(u);
    for (int r = 0; r < 3; ++r) {
        const AxisUncertainty &a = u.oneG.axis[r], &s = u.session.axis[r];
        lines.push_back(strformat("%s: U(k=%g) at 1 g = %s worst, %s RMS over %d orientations; "
                                  "%s: %s worst, %s RMS",
                                  kAxisName[r], u.coverageFactor, mg(a.worstMps2, g).c_str(),
                                  mg(a.rmsMps2, g).c_str(), u.oneG.points, range.c_str(),
                                  mg(s.worstMps2, g).c_str(), mg(s.rmsMps2, g).c_str()));
        std::string budget;
        for (UncertaintySource src : sources) {
            if ((src == UncertaintySource::Excess || src == UncertaintySource::Integration) &&
                !(a.budget[index(src)] > 0.0))
                continue;
            budget += (budget.empty() ? "" : ", ") + describe(src) + " " + percent(a.share(src));
        }
        lines.push_back(strformat("%s budget (share of u_c² at 1 g): ", kAxisName[r]) + budget);
        lines.push_back(strformat("%s: one raw sample also has %s of noise (1σ, not in U); "
                                  "a single-sample reading: U(k=%g) = %s worst",
                                  kAxisName[r], mg(u.sampleNoiseSigma[r], g).c_str(),
                                  u.coverageFactor, mg(u.sampleExpandedWorst[r], g).c_str()));
    }
    return lines;
}

std::vector<ExpandedUncertaintyRecord> expandedUncertaintyRecords(const ExpandedUncertainty &u)
{
    std::vector<ExpandedUncertaintyRecord> out;
    if (!u.valid)
        return out;
    const std::vector<UncertaintySource> sources = statedSources(u);
    const double mgUnit = 1e-3 * u.gravity;
    const std::pair<const char *, const UncertaintyShell *> shells[2] = {{"1g", &u.oneG},
                                                                         {"session", &u.session}};
    for (const auto &[name, shell] : shells)
        for (int r = 0; r < 3; ++r) {
            const AxisUncertainty &a = shell->axis[r];
            ExpandedUncertaintyRecord rec;
            rec.range = name;
            rec.axis = kAxisName[r];
            rec.minG = shell->minG;
            rec.maxG = shell->maxG;
            rec.coverageFactor = u.coverageFactor;
            rec.points = shell->points;
            rec.worstMps2 = a.worstMps2;
            rec.rmsMps2 = a.rmsMps2;
            rec.worstMg = a.worstMps2 / mgUnit;
            rec.rmsMg = a.rmsMps2 / mgUnit;
            rec.sampleNoiseSigmaMps2 = u.sampleNoiseSigma[r];
            rec.sampleExpandedWorstMps2 = u.sampleExpandedWorst[r];
            for (UncertaintySource s : sources)
                rec.budget.push_back({sourceKey(s), a.budget[index(s)], a.share(s)});
            out.push_back(rec);
        }
    return out;
}

} // namespace accelcal
