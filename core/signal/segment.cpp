#include "core/signal/segment.h"

#include "core/signal/window_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

namespace accelcal {

namespace {

/// A time in a rejection's reason, as "%.2f" printed it.
DiagnosisArg segmentTime(double t)
{
    return DiagnosisArg::number(t, 'f', 2);
}

/// Runs of `mask` (indices local to the window), with short gaps merged.
std::vector<Span> findRuns(const std::vector<char> &mask, std::size_t mergeGap)
{
    std::vector<Span> runs;
    for (std::size_t k = 0; k < mask.size();) {
        if (!mask[k]) {
            ++k;
            continue;
        }
        std::size_t e = k;
        while (e < mask.size() && mask[e])
            ++e;
        if (!runs.empty() && k - runs.back().end < mergeGap)
            runs.back().end = e;
        else
            runs.push_back({k, e});
        k = e;
    }
    return runs;
}

struct RestEstimate
{
    Vec3 mean = Vec3::Zero();
    Vec3 sigma = Vec3::Zero(); ///< per sample, pooled within each rest (a tilt between the two
                               ///< rests does not count as noise)
    double count = 0.0;
};

RestEstimate restFrom(const WindowStats &ws, Span a, Span b)
{
    RestEstimate r;
    Vec3 ss = Vec3::Zero(), sum = Vec3::Zero();
    double dof = 0.0;
    for (const Span &s : {a, b}) {
        if (s.size() == 0)
            continue;
        sum += ws.mean(s.begin, s.end) * static_cast<double>(s.size());
        r.count += static_cast<double>(s.size());
        if (s.size() >= 2) {
            ss += ws.variance(s.begin, s.end) * static_cast<double>(s.size() - 1);
            dof += static_cast<double>(s.size() - 1);
        }
    }
    if (r.count > 0.0)
        r.mean = sum / r.count;
    if (dof > 0.0)
        r.sigma = (ss / dof).cwiseSqrt();
    // Noise-free or heavily quantised data: a floor far below any sensor's noise, so that the
    // statistic stays finite and any real deviation counts.
    for (int i = 0; i < 3; ++i)
        r.sigma[i] = std::max(r.sigma[i], 1e-9 * (std::abs(r.mean[i]) + 1.0));
    return r;
}

/// The deviation statistic z_k (segment.h) with a centred window of 2·half + 1 samples.
std::vector<double> deviationChi2(const WindowStats &ws, std::size_t half, const RestEstimate &r)
{
    const std::size_t n = ws.size();
    std::vector<double> z(n, 0.0);
    const Vec3 var = r.sigma.cwiseProduct(r.sigma);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t b = k > half ? k - half : 0;
        const std::size_t e = std::min(n, k + half + 1);
        const double nw = static_cast<double>(e - b);
        const Vec3 d = ws.mean(b, e) - r.mean;
        const double f = 1.0 / nw + (r.count > 0.0 ? 1.0 / r.count : 0.0);
        z[k] = (d.cwiseProduct(d).array() / (var.array() * f)).sum();
    }
    return z;
}

/// χ²₃ of the summed deviation Σ(e − μ) over [b, e) (zero velocity change when the span holds a
/// whole motion): each axis has variance σ²·(m + m²/N_r) for m samples.
double netDeviationChi2(const WindowStats &ws, const RestEstimate &r, std::size_t b, std::size_t e)
{
    const double m = static_cast<double>(e - b);
    const Vec3 sum = (ws.mean(b, e) - r.mean) * m;
    const double f = m + (r.count > 0.0 ? m * m / r.count : 0.0);
    return (sum.cwiseAbs2().array() / (r.sigma.cwiseAbs2().array() * f)).sum();
}

void extendToZeroVelocity(const WindowStats &ws, const RestEstimate &r, double chi2,
                          std::size_t keep, std::size_t &s, std::size_t &e)
{
    const std::size_t n = ws.size();
    if (netDeviationChi2(ws, r, s, e) <= chi2)
        return;
    std::size_t back = 0, fwd = 0;
    for (std::size_t s2 = s; s2 > keep; --s2)
        if (netDeviationChi2(ws, r, s2 - 1, e) <= chi2) {
            back = s - (s2 - 1);
            break;
        }
    for (std::size_t e2 = e + 1; e2 + keep <= n; ++e2)
        if (netDeviationChi2(ws, r, s, e2) <= chi2) {
            fwd = e2 - e;
            break;
        }
    if (back > 0 && (fwd == 0 || back <= fwd))
        s -= back;
    else if (fwd > 0)
        e += fwd;
}

/// Merges bursts separated by a spell of constant speed (a cruise): the carriage is still
/// moving when, integrated from the rest before, the velocity in the gap stays above a fifth of
/// its peak. Velocity in raw units × s, from the mean of the samples outside every burst, which
/// is good enough to tell moving from stopped.
void mergeCruises(const SampleSeries &samples, std::size_t i0, std::vector<Span> &runs)
{
    if (runs.size() < 2)
        return;
    const std::size_t first = runs.front().begin, last = runs.back().end;
    Vec3 rest = Vec3::Zero();
    std::size_t count = 0;
    for (std::size_t k = 0; k < first; ++k, ++count)
        rest += samples.e[i0 + k];
    if (count == 0)
        return;
    rest /= static_cast<double>(count);
    std::vector<double> speed(last - first + 1, 0.0);
    Vec3 v = Vec3::Zero();
    for (std::size_t k = first; k < last; ++k) {
        // Each sample over the step to the next; the recording's last (a window that ends there
        // in motion) over the step before it: there is no t[i + 1].
        const std::size_t i = i0 + k;
        const double dt = i + 1 < samples.size() ? samples.t[i + 1] - samples.t[i]
                                                 : samples.t[i] - samples.t[i - 1];
        v += (samples.e[i] - rest) * dt;
        speed[k - first] = v.norm();
    }
    const double peak = *std::max_element(speed.begin(), speed.end());
    std::vector<Span> merged{runs.front()};
    for (std::size_t r = 1; r < runs.size(); ++r) {
        double slowest = peak;
        for (std::size_t k = merged.back().end; k < runs[r].begin; ++k)
            slowest = std::min(slowest, speed[k - first]);
        if (slowest > 0.2 * peak)
            merged.back().end = runs[r].end;
        else
            merged.push_back(runs[r]);
    }
    runs = merged;
}

/// Merges the two lobes of one gentle slide seen as two bursts (its acceleration crosses zero in
/// mid-slide for longer than mergeGapS): after the first burst the carriage still moves (the
/// summed deviation over it, the velocity, is far from zero: χ²₃ > chi2), and the next burst
/// brings the velocity back towards zero. A bump or a second slide has no net velocity of its
/// own, so it is never merged.
void mergeLobes(const WindowStats &ws, const RestEstimate &rest, double chi2,
                std::vector<Span> &runs)
{
    if (runs.size() < 2)
        return;
    std::vector<Span> merged{runs.front()};
    for (std::size_t k = 1; k < runs.size(); ++k) {
        Span &a = merged.back();
        const double alone = netDeviationChi2(ws, rest, a.begin, a.end);
        if (alone > chi2 && netDeviationChi2(ws, rest, a.begin, runs[k].end) < alone)
            a.end = runs[k].end;
        else
            merged.push_back(runs[k]);
    }
    runs = merged;
}

} // namespace

namespace {

Segmentation segmentStatic(const WindowStats &ws, Segmentation seg, const SegmentOptions &opt,
                           std::size_t hMean, std::size_t hVar,
                           const std::function<double(std::size_t)> &tl)
{
    const std::size_t n = ws.size();
    const std::vector<double> mv = movingTotalVariance(ws, hVar);
    // Rest level: a low percentile of the moving variance (robust to a short disturbance).
    std::vector<double> sorted(mv);
    const std::size_t q = sorted.size() / 4;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(q), sorted.end());
    const RestEstimate rest = restFrom(ws, {0, n}, {0, 0});
    seg.restLevel = std::max(sorted[q], rest.sigma.squaredNorm() * 1e-6);
    seg.threshold = opt.thresholdFactor * seg.restLevel;
    const std::vector<double> z = deviationChi2(ws, hMean, rest);
    std::vector<char> mask(n);
    for (std::size_t k = 0; k < n; ++k) {
        mask[k] = mv[k] > seg.threshold || z[k] > opt.detectChi2 ? 1 : 0;
        seg.peakChi2 = std::max(seg.peakChi2, z[k]);
    }
    for (const Span &r : findRuns(mask, 1))
        if (r.size() >= 3) {
            seg.reason = {DiagnosisCode::SegmentNotStill,
                          {segmentTime(tl(r.begin)), segmentTime(tl(r.end - 1))},
                          {}};
            return seg;
        }
    const std::size_t i0 = seg.window.begin, i1 = seg.window.end;
    seg.restBefore = {i0, i1};
    seg.motion = seg.restAfter = seg.detected = {i1, i1};
    seg.restMean = rest.mean;
    seg.restSigma = rest.sigma;
    seg.ok = true;
    return seg;
}

} // namespace

Segmentation segmentTrial(const SampleSeries &samples, const Trial &trial,
                          const SegmentOptions &opt)
{
    Segmentation seg;
    const std::size_t i0 = samples.lowerBound(trial.tBegin);
    const std::size_t i1 = static_cast<std::size_t>(
        std::upper_bound(samples.t.begin(), samples.t.end(), trial.tEnd) - samples.t.begin());
    seg.window = {i0, i1};
    const std::size_t n = i1 > i0 ? i1 - i0 : 0;
    if (n < 20) {
        seg.reason = {DiagnosisCode::SegmentTooFewSamples,
                      {DiagnosisArg::integer(static_cast<long long>(n))},
                      {}};
        return seg;
    }
    const double dt = (samples.t[i1 - 1] - samples.t[i0]) / static_cast<double>(n - 1);
    auto samplesFor = [dt](double seconds) {
        return static_cast<std::size_t>(std::max(1.0, std::round(seconds / dt)));
    };
    const std::size_t hMean = std::max<std::size_t>(2, samplesFor(opt.meanWindowS / 2.0));
    const std::size_t hVar = std::max<std::size_t>(2, samplesFor(opt.varianceWindowS / 2.0));
    const std::vector<Vec3> local(samples.e.begin() + static_cast<std::ptrdiff_t>(i0),
                                  samples.e.begin() + static_cast<std::ptrdiff_t>(i1));
    const WindowStats ws(local);
    const std::function<double(std::size_t)> tl = [&](std::size_t k) {
        return samples.t[i0 + std::min(k, n - 1)];
    };
    if (trial.kind == TrialKind::Static)
        return segmentStatic(ws, seg, opt, hMean, hVar, tl);

    const std::vector<double> mv = movingTotalVariance(ws, hVar);
    const std::size_t edge = std::max(hVar, samplesFor(opt.edgeS));
    const std::size_t minRest = samplesFor(opt.minRestS);
    const std::size_t minPad = samplesFor(opt.padS);
    // First guess of the rest: the window's ends. Then the rests outside the padded motion, twice.
    const std::size_t e0 = std::max<std::size_t>(3, std::min(samplesFor(0.4), n / 5));
    Span rb{0, e0}, ra{n - e0, n};
    {
        // Ends that disagree (a window that starts or ends in motion): start from the quieter.
        const RestEstimate b = restFrom(ws, rb, {0, 0}), a = restFrom(ws, ra, {0, 0});
        const Vec3 d = b.mean - a.mean;
        const Vec3 v = (b.sigma.cwiseAbs2() + a.sigma.cwiseAbs2()) / static_cast<double>(e0);
        if ((d.cwiseAbs2().array() / v.array()).sum() > opt.detectChi2) {
            if (b.sigma.squaredNorm() <= a.sigma.squaredNorm())
                ra = {n, n};
            else
                rb = {0, 0};
        }
    }
    RestEstimate rest;
    for (int iter = 0; iter < 3; ++iter) {
        rest = restFrom(ws, rb, ra);
        seg.restLevel = rest.sigma.squaredNorm();
        seg.threshold = opt.thresholdFactor * seg.restLevel;
        const std::vector<double> z = deviationChi2(ws, hMean, rest);
        std::vector<char> mask(n);
        seg.peakChi2 = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            mask[k] = mv[k] > seg.threshold || z[k] > opt.detectChi2 ? 1 : 0;
            seg.peakChi2 = std::max(seg.peakChi2, z[k]);
        }
        const std::size_t minBurst = samplesFor(opt.minBurstS);
        auto bursts = [&] {
            std::vector<Span> r = findRuns(mask, samplesFor(opt.mergeGapS));
            r.erase(std::remove_if(r.begin(), r.end(),
                                   [&](const Span &b) { return b.size() < minBurst; }),
                    r.end());
            return r;
        };
        std::vector<Span> runs = bursts();
        if (runs.empty()) {
            // The slowest slides (50 mm in 3 s is 3 mg at its peak): a longer mean, matched to
            // an acceleration lobe, sees them; only then, since it blurs the motion's bounds.
            const std::vector<double> zLong =
                deviationChi2(ws, std::max(hMean, samplesFor(opt.longMeanWindowS / 2.0)), rest);
            for (std::size_t k = 0; k < n; ++k) {
                mask[k] = mask[k] || zLong[k] > opt.detectChi2 ? 1 : 0;
                seg.peakChi2 = std::max(seg.peakChi2, zLong[k]);
            }
            runs = bursts();
        }
        if (runs.empty()) {
            seg.reason = {DiagnosisCode::SegmentNoMotion,
                          {segmentTime(trial.tBegin), segmentTime(trial.tEnd),
                           DiagnosisArg::number(std::sqrt(seg.peakChi2 / 3.0), 'f', 1),
                           DiagnosisArg::number(seg.peakChi2, 'f', 0),
                           DiagnosisArg::number(opt.detectChi2, 'f', 0),
                           DiagnosisArg::number(opt.thresholdFactor, 'f', 0)},
                          {}};
            return seg;
        }
        mergeCruises(samples, i0, runs);
        mergeLobes(ws, rest, opt.extendChi2, runs);
        if (runs.size() > 1) {
            seg.reason = {DiagnosisCode::SegmentTwoBursts,
                          {segmentTime(tl(runs[0].begin)), segmentTime(tl(runs[0].end - 1)),
                           segmentTime(tl(runs[1].begin)), segmentTime(tl(runs[1].end - 1))},
                          {}};
            return seg;
        }
        // Hysteresis: the slow start and end of a smooth slide belong to it.
        std::size_t s = runs.front().begin, e = runs.front().end;
        while (s > 0 && z[s - 1] > opt.extendChi2)
            --s;
        while (e < n && z[e] > opt.extendChi2)
            ++e;
        // The carriage starts and ends at rest, so over the whole motion the deviation sums to
        // zero (the velocity returns to zero). A gentle slide's acceleration crosses zero in
        // mid-slide: when only one lobe was seen, the sum over it is far from zero, and the
        // motion is extended to the nearer side where it returns within the noise.
        extendToZeroVelocity(ws, rest, opt.extendChi2, minRest + minPad, s, e);
        if (s <= edge) {
            seg.reason = {DiagnosisCode::SegmentMotionAtStart, {segmentTime(trial.tBegin)}, {}};
            return seg;
        }
        if (e + edge >= n) {
            seg.reason = {DiagnosisCode::SegmentMotionAtEnd, {segmentTime(trial.tEnd)}, {}};
            return seg;
        }
        if (s < minRest + minPad) {
            seg.reason = {DiagnosisCode::SegmentNoRestBefore,
                          {segmentTime(static_cast<double>(s) * dt), segmentTime(tl(s)),
                           segmentTime(opt.minRestS + opt.padS)},
                          {}};
            return seg;
        }
        if (n - e < minRest + minPad) {
            seg.reason = {DiagnosisCode::SegmentNoRestAfter,
                          {segmentTime(static_cast<double>(n - e) * dt), segmentTime(tl(e - 1)),
                           segmentTime(opt.minRestS + opt.padS)},
                          {}};
            return seg;
        }
        const std::size_t pad =
            samplesFor(opt.padS + opt.padFraction * static_cast<double>(e - s) * dt);
        const std::size_t mb = s - std::min(pad, s - minRest);
        const std::size_t me = e + std::min(pad, n - e - minRest);
        seg.detected = {i0 + s, i0 + e};
        seg.motion = {i0 + mb, i0 + me};
        rb = {0, mb};
        ra = {me, n};
    }
    rest = restFrom(ws, rb, ra);
    seg.restBefore = {i0 + rb.begin, i0 + rb.end};
    seg.restAfter = {i0 + ra.begin, i0 + ra.end};
    seg.restMean = rest.mean;
    seg.restSigma = rest.sigma;
    seg.restLevel = rest.sigma.squaredNorm();
    seg.ok = true;
    return seg;
}

} // namespace accelcal
