#include "core/signal/stillness.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

namespace {
constexpr std::size_t kMinWindowSamples = 4; ///< fewest samples in a mean or variance window
} // namespace

StillnessDetector::StillnessDetector(const StillnessOptions &options) : m_opt(options) {}

void StillnessDetector::reset()
{
    *this = StillnessDetector(m_opt);
}

void StillnessDetector::restart(double t)
{
    m_known = false;
    m_still = false;
    m_dataStart = t;
    m_refBegin = m_refEnd = m_candBegin = t;
    m_refLive = false;
}

void StillnessDetector::update(const SampleHistory &h)
{
    const std::size_t n = h.size();
    if (n < 8)
        return;
    const bool evaluated = m_now > -1e299;
    if (evaluated && h.lastT() < m_now) // a new timeline
        reset();
    if (m_now > -1e299 && h.lastT() <= m_now)
        return; // nothing new
    if (m_now <= -1e299)
        restart(h.t(0));
    // Evaluate every window ending in the new samples (stride a quarter of the mean window), so
    // that a fast stream or a slow GUI tick never hides a short motion.
    const double period = (h.lastT() - h.t(0)) / static_cast<double>(n - 1);
    const std::size_t stride = std::max<std::size_t>(
        1, static_cast<std::size_t>(m_opt.segment.meanWindowS / 4.0 / period));
    const std::size_t next = m_now > -1e299 ? h.lowerBound(m_now) + 1 : 1;
    std::size_t prev = next;
    for (std::size_t end = std::min(n - 1, next + stride - 1);;
         end = std::min(n - 1, end + stride)) {
        // A hole in the data (a pulled cable, a restarted device): rest starts again after it.
        for (std::size_t i = std::max<std::size_t>(prev, 1); i <= end; ++i)
            if (h.t(i) - h.t(i - 1) > m_opt.segment.varianceWindowS)
                restart(h.t(i));
        prev = end + 1;
        evaluate(h, end + 1);
        if (end == n - 1)
            break;
    }
}

void StillnessDetector::evaluate(const SampleHistory &h, std::size_t i1)
{
    const SegmentOptions &so = m_opt.segment;
    const double now = h.t(i1 - 1);
    m_now = now;
    if (now - m_dataStart < 2.0 * so.meanWindowS || i1 < 2 * kMinWindowSamples) {
        m_known = false;
        m_still = false;
        return;
    }
    const std::size_t w0 = std::min(h.lowerBound(now - so.meanWindowS), i1 - kMinWindowSamples);
    const double recentBegin = h.t(w0);
    if (!m_known) {
        m_known = true;
        m_refBegin = m_dataStart;
        m_refEnd = recentBegin;
        m_refLive = true;
        m_still = true;
        m_stillSince = m_dataStart;
    }
    // The reference rest's mean and per-sample noise, per axis.
    const std::size_t r0 = h.lowerBound(m_refBegin), r1 = std::max(r0 + 1, h.lowerBound(m_refEnd));
    Vec3 mu, var;
    for (int a = 0; a < 3; ++a) {
        const RangeStats r = h.channel(a).stats(r0, r1);
        mu[a] = r.mean;
        var[a] = std::max(m_opt.floor, r.sigma * r.sigma);
    }
    const double nRef = static_cast<double>(r1 - r0);
    m_restLevel = var.sum();
    // The newest windows: mean deviation and variance.
    const std::size_t v0 = std::min(h.lowerBound(now - so.varianceWindowS), i1 - kMinWindowSamples);
    const double nW = static_cast<double>(i1 - w0);
    Vec3 m;
    double v = 0.0;
    for (int a = 0; a < 3; ++a) {
        m[a] = h.channel(a).stats(w0, i1).mean;
        const double s = h.channel(a).stats(v0, i1).sigma;
        v += s * s;
    }
    auto deviation = [&](const Vec3 &mean, double n) {
        double z = 0.0;
        for (int a = 0; a < 3; ++a)
            z += (m[a] - mean[a]) * (m[a] - mean[a]) / (var[a] * (1.0 / nW + 1.0 / n));
        return z;
    };
    m_variance = v;
    m_deviation = deviation(mu, nRef);
    // The slowest slides show only in a longer mean (segment.h longMeanWindowS): it starts motion
    // and holds it, never ends it early.
    const std::size_t l0 = std::min(h.lowerBound(now - so.longMeanWindowS), i1 - kMinWindowSamples);
    double zLong = 0.0;
    {
        const double nL = static_cast<double>(i1 - l0);
        for (int a = 0; a < 3; ++a) {
            const double d = h.channel(a).stats(l0, i1).mean - mu[a];
            zLong += d * d / (var[a] * (1.0 / nL + 1.0 / nRef));
        }
    }
    const bool varMotion = v > so.thresholdFactor * m_restLevel;
    // Data far quieter than the reference: the reference was not a rest (data began moving).
    const bool refNotRest = m_restLevel > 3.0 * m_opt.floor * so.thresholdFactor &&
                            v * so.thresholdFactor < m_restLevel;
    const bool moving = varMotion || refNotRest || zLong > so.detectChi2 ||
                        m_deviation > (m_still ? so.detectChi2 : so.extendChi2);
    if (!moving) {
        if (!m_still) { // back at the reference level: a new rest begins after the motion
            m_still = true;
            m_stillSince = now;
            m_refLive = false;
            m_candBegin = recentBegin;
        }
        if (m_refLive) {
            m_refEnd = recentBegin;
        } else if (recentBegin - m_candBegin >= m_opt.adoptS) {
            m_refBegin = m_candBegin;
            m_refEnd = recentBegin;
            m_refLive = true;
        }
        m_refBegin = std::max(m_refBegin, m_refEnd - m_opt.maxReferenceS);
        return;
    }
    m_lastMotion = now;
    if (m_still) { // motion starts: a candidate rest can only begin after this window
        m_still = false;
        m_refLive = false;
        m_candBegin = now;
        return;
    }
    if (varMotion) {
        m_candBegin = now;
        return;
    }
    // Moving against the reference but quiet: has the data settled at a new level (a new pose)?
    const std::size_t c0 = h.lowerBound(m_candBegin);
    if (c0 + kMinWindowSamples > w0)
        return; // the candidate is too short to test yet
    Vec3 muC;
    for (int a = 0; a < 3; ++a)
        muC[a] = h.channel(a).stats(c0, w0).mean;
    if (deviation(muC, static_cast<double>(w0 - c0)) > so.detectChi2) {
        m_candBegin = recentBegin; // still changing: the candidate starts again
    } else if (recentBegin - m_candBegin >= m_opt.adoptS) {
        m_refBegin = m_candBegin;
        m_refEnd = recentBegin;
        m_refLive = true;
        m_still = true;
        m_stillSince = now; // counted from here: a slow slide must never pass for a rest
    }
}

} // namespace accelcal
