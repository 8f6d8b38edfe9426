#include "core/signal/segment.h"

#include "core/io/strformat.h"
#include "core/signal/window_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace accelcal {

namespace {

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

Vec3 pooledSigma(const WindowStats &ws, Span a, Span b)
{
    Vec3 ss = Vec3::Zero();
    double dof = 0.0;
    for (const Span &s : {a, b})
        if (s.size() >= 2) {
            ss += ws.variance(s.begin, s.end) * static_cast<double>(s.size() - 1);
            dof += static_cast<double>(s.size() - 1);
        }
    return dof > 0.0 ? Vec3((ss / dof).cwiseSqrt()) : Vec3::Zero();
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
        v += (samples.e[i0 + k] - rest) * (samples.t[i0 + k + 1] - samples.t[i0 + k]);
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
        seg.reason = "the window holds only " + std::to_string(n) + " samples";
        return seg;
    }
    const double dt = (samples.t[i1 - 1] - samples.t[i0]) / static_cast<double>(n - 1);
    auto samplesFor = [dt](double seconds) {
        return static_cast<std::size_t>(std::max(1.0, std::round(seconds / dt)));
    };
    const std::size_t h = std::max<std::size_t>(2, samplesFor(opt.varianceWindowS / 2.0));

    const std::vector<Vec3> local(samples.e.begin() + static_cast<std::ptrdiff_t>(i0),
                                  samples.e.begin() + static_cast<std::ptrdiff_t>(i1));
    const WindowStats ws(local);
    const std::vector<double> mv = movingTotalVariance(ws, h);

    // Rest level: a low percentile of the moving variance (rests fill well over a quarter of
    // any valid window), floored for noise-free or heavily quantised data.
    std::vector<double> sorted(mv);
    const std::size_t q = sorted.size() / 4;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(q), sorted.end());
    const double scale2 = ws.mean(0, n).squaredNorm() + 1.0;
    seg.restLevel = sorted[q];
    seg.threshold = std::max(opt.thresholdFactor * seg.restLevel, 1e-18 * scale2);

    std::vector<char> mask(n);
    for (std::size_t k = 0; k < n; ++k)
        mask[k] = mv[k] > seg.threshold ? 1 : 0;
    std::vector<Span> runs = findRuns(mask, samplesFor(opt.mergeGapS));
    auto tl = [&](std::size_t k) { return samples.t[i0 + std::min(k, n - 1)]; };

    if (trial.kind == TrialKind::Static) {
        for (const Span &r : runs)
            if (r.size() >= 3) {
                seg.reason =
                    strformat("not still: motion at t = %.2f–%.2f s (a static trial must be "
                              "still throughout)",
                              tl(r.begin), tl(r.end - 1));
                return seg;
            }
        seg.restBefore = {i0, i1};
        seg.motion = seg.restAfter = {i1, i1};
        seg.restSigma = pooledSigma(ws, {0, n}, {0, 0});
        seg.ok = true;
        return seg;
    }

    const std::size_t minBurst = samplesFor(opt.minBurstS);
    runs.erase(std::remove_if(runs.begin(), runs.end(),
                              [&](const Span &r) { return r.size() < minBurst; }),
               runs.end());
    if (runs.empty()) {
        seg.reason =
            strformat("no motion found between t = %.2f and %.2f s: the variance never rises "
                      "above %.0f× the rest noise",
                      trial.tBegin, trial.tEnd, opt.thresholdFactor);
        return seg;
    }
    // Less than a quarter second of stillness at an edge: the motion runs into it.
    const std::size_t edge = std::max(h, samplesFor(0.25));
    if (runs.front().begin <= edge) {
        seg.reason = strformat("the motion touches the start of the window (t = %.2f s): the "
                               "trial must begin at rest",
                               trial.tBegin);
        return seg;
    }
    if (runs.back().end + edge >= n) {
        seg.reason = strformat("the motion touches the end of the window (t = %.2f s): the trial "
                               "must end at rest",
                               trial.tEnd);
        return seg;
    }
    mergeCruises(samples, i0, runs);
    if (runs.size() > 1) {
        seg.reason = strformat(
            "two separate motion bursts, at t = %.2f–%.2f s and %.2f–%.2f s: one "
            "slide per trial",
            tl(runs[0].begin), tl(runs[0].end - 1), tl(runs[1].begin), tl(runs[1].end - 1));
        return seg;
    }
    const Span burst = runs.front();
    const std::size_t pad = samplesFor(opt.padS);
    const std::size_t mb = burst.begin > pad ? burst.begin - pad : 0;
    const std::size_t me = std::min(n, burst.end + pad);
    const std::size_t minRest = samplesFor(opt.minRestS);
    if (mb < minRest) {
        seg.reason =
            strformat("no rest before the slide: only %.2f s of stillness before t = %.2f s "
                      "(at least %.1f s needed)",
                      static_cast<double>(mb) * dt, tl(burst.begin), opt.minRestS);
        return seg;
    }
    if (n - me < minRest) {
        seg.reason = strformat("no rest after the slide: only %.2f s of stillness after t = %.2f s "
                               "(at least %.1f s needed)",
                               static_cast<double>(n - me) * dt, tl(burst.end - 1), opt.minRestS);
        return seg;
    }
    seg.restBefore = {i0, i0 + mb};
    seg.motion = {i0 + mb, i0 + me};
    seg.restAfter = {i0 + me, i1};
    seg.restSigma = pooledSigma(ws, {0, mb}, {me, n});
    seg.ok = true;
    return seg;
}

} // namespace accelcal
