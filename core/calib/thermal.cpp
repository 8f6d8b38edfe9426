#include "core/calib/thermal.h"

#include "core/base/input_error.h"
#include "core/base/strformat.h"
#include "core/calib/static_intervals.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace accelcal {

// ---- the span a fit was made over -----------------------------------------------------------

namespace {

std::optional<TemperatureSpan> spanOf(const std::vector<double> &means)
{
    if (means.empty())
        return std::nullopt;
    TemperatureSpan span;
    span.minC = *std::min_element(means.begin(), means.end());
    span.maxC = *std::max_element(means.begin(), means.end());
    span.meanC =
        std::accumulate(means.begin(), means.end(), 0.0) / static_cast<double>(means.size());
    return span;
}

} // namespace

std::optional<TemperatureSpan> intervalsTemperatureSpan(const std::vector<StaticInterval> &poses)
{
    std::vector<double> means;
    for (const StaticInterval &iv : poses)
        if (std::isfinite(iv.meanTempC))
            means.push_back(iv.meanTempC);
    return spanOf(means);
}

std::vector<double> restTemperatures(const TrialFit &trial, const SampleSeries &samples)
{
    std::vector<double> out;
    const auto add = [&](const Span &s) {
        if (s.size() == 0)
            return;
        const double m = meanTemperature(samples, s.begin, s.end);
        if (std::isfinite(m))
            out.push_back(m);
    };
    if (trial.kind == TrialKind::Static) {
        add(trial.segmentation.window);
    } else {
        add(trial.segmentation.restBefore);
        add(trial.segmentation.restAfter);
    }
    return out;
}

double trialTemperature(const TrialFit &trial, const SampleSeries &samples)
{
    const std::vector<double> m = restTemperatures(trial, samples);
    return m.empty() ? std::numeric_limits<double>::quiet_NaN()
                     : std::accumulate(m.begin(), m.end(), 0.0) / static_cast<double>(m.size());
}

std::optional<TemperatureSpan> fitTemperatureSpan(const FitResult &fit, const SampleSeries &samples)
{
    if (!samples.hasTemperature())
        return std::nullopt;
    std::vector<double> means;
    for (const TrialFit &t : fit.trials)
        if (t.used)
            for (const double m : restTemperatures(t, samples))
                means.push_back(m);
    return spanOf(means);
}

std::string temperatureSpanText(const std::optional<TemperatureSpan> &span, const std::string &over)
{
    if (!span)
        return "temperature not recorded";
    return strformat("temperature %.1f–%.1f °C (mean %.1f °C) over %s", span->minC, span->maxC,
                     span->meanC, over.c_str());
}

// ---- range check ----------------------------------------------------------------------------

bool TemperatureRangeCheck::add(double t, double c)
{
    ++m_seen;
    if (!std::isfinite(c)) {
        ++m_missing;
        return false;
    }
    if (!m_range || m_range->contains(c, m_margin))
        return false;
    if (m_outside == 0) {
        m_tFirst = t;
        m_cMin = m_cMax = c;
    }
    m_tLast = t;
    m_cMin = std::min(m_cMin, c);
    m_cMax = std::max(m_cMax, c);
    ++m_outside;
    return true;
}

std::string TemperatureRangeCheck::warning(bool compensated) const
{
    if (m_outside == 0)
        return {};
    return strformat(
        "%zu of %zu samples (t %.3f–%.3f s) were at %.1f–%.1f °C, outside the %.1f–%.1f °C the "
        "calibration holds over by more than %g °C: %s",
        m_outside, m_seen, m_tFirst, m_tLast, m_cMin, m_cMax, m_range->minC, m_range->maxC,
        m_margin,
        compensated ? "the thermal compensation was clamped at the end of its range, so they may "
                      "be off by the drift beyond it; extend the soak to cover them"
                    : "they may be off by the sensor's drift (mg per °C); calibrate near that "
                      "temperature, or learn the drift with thermal-fit");
}

// ---- the fit ----------------------------------------------------------------------------------

namespace {

/// One block mean of a still stretch: the base calibration's output and the temperature.
struct Block
{
    int pose = 0;
    double tempC = 0.0;
    Vec3 f = Vec3::Zero();     ///< mean of f_ref over the block, m/s²
    Vec3 sigma = Vec3::Zero(); ///< its 1σ (scatter / √n), m/s²
};

std::vector<Block> blockMeans(const SensorModel &base, const SampleSeries &soak,
                              const std::vector<StaticInterval> &intervals, double blockSeconds,
                              int &poses)
{
    std::vector<Block> out;
    poses = 0;
    for (const StaticInterval &iv : intervals) {
        if (iv.duration() < 2.0 * blockSeconds)
            continue; // too short to hold two blocks: its level would be a parameter per block
        std::size_t i = iv.begin;
        const std::size_t before = out.size();
        while (i < iv.end) {
            const std::size_t j = std::min(iv.end, soak.lowerBound(soak.t[i] + blockSeconds));
            if (j - i < 8)
                break;
            Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero();
            double tsum = 0.0;
            std::size_t nt = 0;
            const Vec3 f0 = base.apply(soak.e[i]);
            for (std::size_t k = i; k < j; ++k) {
                const Vec3 d = base.apply(soak.e[k]) - f0;
                sum += d;
                sum2 += d.cwiseAbs2();
                if (std::isfinite(soak.temp[k])) {
                    tsum += soak.temp[k];
                    ++nt;
                }
            }
            const double n = static_cast<double>(j - i);
            if (nt > 0) {
                Block b;
                b.pose = poses;
                b.tempC = tsum / static_cast<double>(nt);
                b.f = f0 + sum / n;
                const Vec3 var = ((sum2 - sum.cwiseAbs2() / n) / (n - 1.0)).cwiseMax(0.0);
                b.sigma = (var / n).cwiseSqrt().cwiseMax(1e-9);
                out.push_back(b);
            }
            i = j;
        }
        if (out.size() > before)
            ++poses;
    }
    return out;
}

/// The weighted least-squares solution of one axis: levels per pose, then dₖ, then sₖ (scaled
/// temperature x = ΔT / h, so columns are of order 1).
struct AxisFit
{
    Eigen::VectorXd theta;
    Eigen::MatrixXd covariance;
    double chi2 = 0.0;
    int dof = 0;
};

struct Design
{
    int poses = 0;
    int order = 1;
    bool sensitivity = false;
    double refC = 25.0;
    double h = 1.0; ///< temperature scale, °C

    int columns() const { return poses + order * (sensitivity ? 2 : 1); }
    /// The row of block b on axis `axis`, with `level` the pose's level estimate for sₖ.
    Eigen::RowVectorXd row(const Block &b, double level) const
    {
        Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(columns());
        r(b.pose) = 1.0;
        const double x = (b.tempC - refC) / h;
        double p = 1.0;
        for (int k = 0; k < order; ++k) {
            p *= x;
            r(poses + k) = p;
            if (sensitivity)
                r(poses + order + k) = level * p;
        }
        return r;
    }
};

bool solveAxis(const Design &d, const std::vector<Block> &blocks, const std::vector<bool> &use,
               int axis, const Eigen::VectorXd &levels, AxisFit &out)
{
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < blocks.size(); ++i)
        if (use[i])
            rows.push_back(i);
    const int n = static_cast<int>(rows.size());
    const int m = d.columns();
    if (n <= m)
        return false;
    Eigen::MatrixXd H(n, m);
    Eigen::VectorXd y(n);
    for (int r = 0; r < n; ++r) {
        const Block &b = blocks[rows[static_cast<std::size_t>(r)]];
        const double w = 1.0 / b.sigma[axis];
        H.row(r) = w * d.row(b, levels(b.pose));
        y(r) = w * b.f[axis];
    }
    // Every pose needs a row of its own in the training set, or its level is free.
    for (int p = 0; p < d.poses; ++p)
        if (H.col(p).cwiseAbs().maxCoeff() == 0.0)
            return false;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(H);
    if (qr.rank() < m)
        return false;
    out.theta = qr.solve(y);
    const Eigen::MatrixXd N = H.transpose() * H;
    out.covariance = N.inverse();
    out.chi2 = (H * out.theta - y).squaredNorm();
    out.dof = n - m;
    return true;
}

/// The whole fit of every axis for `use`; levels are refined for the sₖ terms.
bool solveAll(const Design &d, const std::vector<Block> &blocks, const std::vector<bool> &use,
              AxisFit fits[3])
{
    for (int a = 0; a < 3; ++a) {
        Eigen::VectorXd levels = Eigen::VectorXd::Zero(d.poses);
        Design first = d;
        first.sensitivity = false;
        AxisFit f;
        if (!solveAxis(first, blocks, use, a, levels, f))
            return false;
        if (d.sensitivity) {
            // The product level·sₖ is linear once the level is known; two refinements settle
            // it to far below its σ (sₖ·ΔT is of order 1e-3).
            for (int it = 0; it < 3; ++it) {
                levels = f.theta.head(d.poses);
                if (!solveAxis(d, blocks, use, a, levels, f))
                    return false;
            }
        }
        fits[a] = f;
    }
    return true;
}

/// Prediction of block b on axis a from a fit.
double predict(const Design &d, const AxisFit &f, const Block &b)
{
    return d.row(b, f.theta(b.pose)).dot(f.theta);
}

} // namespace

ThermalFitOutcome fitThermal(const SensorModel &base, const SampleSeries &soak,
                             const ThermalFitOptions &opt)
{
    ThermalFitOutcome out;
    if (!soak.hasTemperature()) {
        out.refusal = {DiagnosisCode::ThermalNoTemperature, {}, {}};
        return out;
    }
    if (opt.order < 0 || opt.order > 3) {
        out.refusal = {DiagnosisCode::ThermalBadOrder, {DiagnosisArg::integer(opt.order)}, {}};
        return out;
    }
    StaticDetectionSettings sd;
    sd.initStaticSeconds = opt.initialRestSeconds;
    sd.minDurationSeconds = std::max(2.0 * opt.blockSeconds, sd.windowSeconds);
    StaticDetection det;
    try {
        det = detectStaticIntervals(soak, sd);
    } catch (const InputError &e) {
        out.refusal = {DiagnosisCode::ThermalNoStillStretches, {DiagnosisArg::name(e.what())}, {}};
        return out;
    }
    int poses = 0;
    const std::vector<Block> blocks =
        blockMeans(base, soak, det.intervals, opt.blockSeconds, poses);
    out.poses = poses;
    out.blocks = blocks.size();
    if (blocks.size() < 12) {
        out.refusal = {DiagnosisCode::ThermalTooFewBlocks,
                       {DiagnosisArg::integer(static_cast<long long>(blocks.size())),
                        DiagnosisArg::number(opt.blockSeconds, 'f', 0)},
                       {}};
        return out;
    }
    double lo = blocks[0].tempC, hi = lo, sum = 0.0;
    for (const Block &b : blocks) {
        lo = std::min(lo, b.tempC);
        hi = std::max(hi, b.tempC);
        sum += b.tempC;
    }
    out.swingC = hi - lo;
    const int allowed =
        std::min(3, static_cast<int>(std::floor(out.swingC / opt.minSwingPerOrderC)));
    if (allowed < 1 || opt.order > allowed) {
        const int want = std::max(1, opt.order);
        out.refusal = {DiagnosisCode::ThermalSwingTooSmall,
                       {DiagnosisArg::number(out.swingC, 'f', 1), DiagnosisArg::number(lo, 'f', 1),
                        DiagnosisArg::number(hi, 'f', 1), DiagnosisArg::integer(want),
                        DiagnosisArg::number(want * opt.minSwingPerOrderC, 'f', 0)},
                       {}};
        return out;
    }

    // A soak no supported part survives, or a reference where nothing was measured: the drift
    // would be extrapolated (and pinned to zero at the reference) far from the data.
    if (lo < kSoakOperatingMinC || hi > kSoakOperatingMaxC) {
        out.refusal = {DiagnosisCode::ThermalOutsideOperatingRange,
                       {DiagnosisArg::number(lo, 'f', 1), DiagnosisArg::number(hi, 'f', 1),
                        DiagnosisArg::number(kSoakOperatingMinC, 'f', 0),
                        DiagnosisArg::number(kSoakOperatingMaxC, 'f', 0)},
                       {}};
        return out;
    }
    if (std::isfinite(opt.refC) &&
        (opt.refC < lo - kTemperatureMarginC || opt.refC > hi + kTemperatureMarginC)) {
        out.refusal = {DiagnosisCode::ThermalReferenceOutsideSoak,
                       {DiagnosisArg::number(opt.refC, 'f', 1), DiagnosisArg::number(lo, 'f', 1),
                        DiagnosisArg::number(hi, 'f', 1),
                        DiagnosisArg::number(kTemperatureMarginC, 'f', 0)},
                       {}};
        return out;
    }

    Design d;
    d.poses = poses;
    d.sensitivity = opt.sensitivity;
    d.refC = std::isfinite(opt.refC) ? opt.refC : sum / static_cast<double>(blocks.size());
    d.h = std::max(1.0, 0.5 * out.swingC);
    if (opt.sensitivity) {
        // sₖ is seen only through poses whose level on the axis differs.
        std::vector<Vec3> level(static_cast<std::size_t>(poses), Vec3::Zero());
        std::vector<int> count(static_cast<std::size_t>(poses), 0);
        for (const Block &b : blocks) {
            level[static_cast<std::size_t>(b.pose)] += b.f;
            ++count[static_cast<std::size_t>(b.pose)];
        }
        for (int a = 0; a < 3; ++a) {
            double mn = 1e300, mx = -1e300;
            for (int p = 0; p < poses; ++p) {
                const double v =
                    level[static_cast<std::size_t>(p)][a] / count[static_cast<std::size_t>(p)];
                mn = std::min(mn, v);
                mx = std::max(mx, v);
            }
            if (mx - mn < 0.5 * kStandardGravity) {
                const DiagnosisArg axis = DiagnosisArg::name(std::string(1, "xyz"[a]));
                const DiagnosisArg span =
                    DiagnosisArg::number((mx - mn) / kStandardGravity, 'f', 2);
                out.refusal =
                    poses == 1
                        ? Diagnosis{DiagnosisCode::ThermalSensitivityOnePose, {axis, span}, {}}
                        : Diagnosis{DiagnosisCode::ThermalSensitivityPoses,
                                    {axis, span, DiagnosisArg::integer(poses)},
                                    {}};
                return out;
            }
        }
    }

    // Cross-validation: folds contiguous in temperature, so an order that only fits the noise
    // (and would extrapolate wildly) predicts the held-out range badly.
    std::vector<std::size_t> byTemp(blocks.size());
    std::iota(byTemp.begin(), byTemp.end(), 0);
    std::sort(byTemp.begin(), byTemp.end(),
              [&](std::size_t a, std::size_t b) { return blocks[a].tempC < blocks[b].tempC; });
    constexpr int kFolds = 5;
    std::vector<int> fold(blocks.size());
    for (std::size_t r = 0; r < byTemp.size(); ++r)
        fold[byTemp[r]] = static_cast<int>(r * kFolds / byTemp.size());
    const int lowest = opt.order > 0 ? opt.order : 1;
    const int highest = opt.order > 0 ? opt.order : allowed;
    for (int order = lowest; order <= highest; ++order) {
        Design dk = d;
        dk.order = order;
        double ss = 0.0;
        std::size_t n = 0;
        for (int k = 0; k < kFolds; ++k) {
            std::vector<bool> use(blocks.size());
            for (std::size_t i = 0; i < blocks.size(); ++i)
                use[i] = fold[i] != k;
            AxisFit fits[3];
            if (!solveAll(dk, blocks, use, fits))
                continue; // a pose lies wholly in this fold: nothing to predict it from
            for (std::size_t i = 0; i < blocks.size(); ++i)
                if (!use[i]) {
                    for (int a = 0; a < 3; ++a) {
                        const double r = blocks[i].f[a] - predict(dk, fits[a], blocks[i]);
                        ss += r * r;
                    }
                    ++n;
                }
        }
        out.cvRms.push_back(n > 0 ? std::sqrt(ss / (3.0 * static_cast<double>(n)))
                                  : std::numeric_limits<double>::infinity());
    }
    // The lowest order within 5 % of the best: a higher one must earn its coefficients.
    int chosen = lowest;
    const double best = *std::min_element(out.cvRms.begin(), out.cvRms.end());
    if (!std::isfinite(best)) {
        out.refusal = {DiagnosisCode::ThermalNotCrossValidated, {}, {}};
        return out;
    }
    for (int order = lowest; order <= highest; ++order)
        if (out.cvRms[static_cast<std::size_t>(order - lowest)] <= 1.05 * best) {
            chosen = order;
            break;
        }
    if (opt.order == 0)
        for (int order = lowest; order <= highest; ++order)
            out.notes.push_back(
                {order == chosen ? DiagnosisCode::ThermalNoteOrderCvChosen
                                 : DiagnosisCode::ThermalNoteOrderCv,
                 {DiagnosisArg::integer(order),
                  DiagnosisArg::number(1e3 * out.cvRms[static_cast<std::size_t>(order - lowest)] /
                                           kStandardGravity,
                                       'g', 3)},
                 {}});

    d.order = chosen;
    AxisFit fits[3];
    if (!solveAll(d, blocks, std::vector<bool>(blocks.size(), true), fits)) {
        out.refusal = {DiagnosisCode::ThermalRankDeficient, {}, {}};
        return out;
    }
    double chi2 = 0.0;
    int dof = 0;
    for (const AxisFit &f : fits) {
        chi2 += f.chi2;
        dof += f.dof;
    }
    out.chi2PerDof = chi2 / std::max(1, dof);
    // Block means are not independent at the level of the sensor's slow noise and of the
    // lag between die and sensor temperature: what the scatter shows beyond their σ widens the σ.
    const double scale = std::sqrt(std::max(1.0, out.chi2PerDof));

    ThermalModel &m = out.model;
    m.refC = d.refC;
    m.minC = lo;
    m.maxC = hi;
    m.offset.setZero(3, chosen);
    m.offsetSigma.setZero(3, chosen);
    if (opt.sensitivity) {
        m.sensitivity.setZero(3, chosen);
        m.sensitivitySigma.setZero(3, chosen);
    }
    for (int a = 0; a < 3; ++a)
        for (int k = 0; k < chosen; ++k) {
            const double unit = std::pow(d.h, k + 1); // x = ΔT / h
            const int c = poses + k;
            m.offset(a, k) = fits[a].theta(c) / unit;
            m.offsetSigma(a, k) = scale * std::sqrt(fits[a].covariance(c, c)) / unit;
            if (opt.sensitivity) {
                const int cs = poses + chosen + k;
                m.sensitivity(a, k) = fits[a].theta(cs) / unit;
                m.sensitivitySigma(a, k) = scale * std::sqrt(fits[a].covariance(cs, cs)) / unit;
            }
        }
    Vec3 drift = Vec3::Zero(), resid = Vec3::Zero();
    for (const Block &b : blocks) {
        ThermalFitOutcome::Point pt;
        pt.tempC = b.tempC;
        for (int a = 0; a < 3; ++a) {
            const double level = fits[a].theta(b.pose);
            const double predicted = predict(d, fits[a], b);
            drift[a] += (predicted - level) * (predicted - level);
            resid[a] += (b.f[a] - predicted) * (b.f[a] - predicted);
            pt.drift[a] = b.f[a] - level;
            pt.fitted[a] = predicted - level;
        }
        out.points.push_back(pt);
    }
    const double nb = static_cast<double>(blocks.size());
    out.driftRms = (drift / nb).cwiseSqrt();
    out.residualRms = (resid / nb).cwiseSqrt();
    if (det.intervals.size() > static_cast<std::size_t>(poses))
        out.notes.push_back({DiagnosisCode::ThermalNoteShortStretches,
                             {DiagnosisArg::integer(static_cast<long long>(
                                 det.intervals.size() - static_cast<std::size_t>(poses)))},
                             {}});
    out.ok = true;
    return out;
}

} // namespace accelcal
