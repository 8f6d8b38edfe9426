#include "ui/stillness.h"

#include <algorithm>
#include <cmath>

namespace accelcal::ui {

StillnessDetector::StillnessDetector(const StillnessOptions &options) : m_opt(options) {}

void StillnessDetector::reset()
{
    *this = StillnessDetector(m_opt);
}

void StillnessDetector::update(const SampleHistory &h)
{
    if (h.size() < 8)
        return;
    if (m_known && h.lastT() < m_now) // a new timeline
        reset();
    // Evaluate every window ending in the new samples (stride a quarter window), so that a
    // fast stream or a slow GUI tick never hides a short motion.
    std::size_t from = h.lowerBound(m_known ? m_now : h.t(0));
    const std::size_t n = h.size();
    const double period = (h.lastT() - h.t(0)) / static_cast<double>(n - 1);
    const std::size_t stride =
        std::max<std::size_t>(1, static_cast<std::size_t>(m_opt.windowS / 4.0 / period));
    from = std::min(n - 1, from + stride);
    std::size_t prev = from > stride ? from - stride : 0;
    for (std::size_t end = from;; end = std::min(n - 1, end + stride)) {
        // A hole in the data (a pulled cable, a restarted device): rest starts again after it.
        for (std::size_t i = std::max<std::size_t>(prev, 1); i <= end; ++i)
            if (h.t(i) - h.t(i - 1) > m_opt.windowS)
                m_still = false;
        prev = end + 1;
        evaluate(h, end + 1);
        if (end == n - 1)
            break;
    }
}

void StillnessDetector::evaluate(const SampleHistory &h, std::size_t i1)
{
    const double now = h.t(i1 - 1);
    const std::size_t i0 =
        std::min(h.lowerBound(now - m_opt.windowS), i1 - std::min<std::size_t>(i1, 4));
    double v = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double s = h.channel(k).stats(i0, i1).sigma;
        v += s * s;
    }
    m_variance = v;
    if (!m_known) {
        m_known = true;
        m_restLevel = std::max(v, m_opt.floor);
        m_levelT = now;
        m_stillSince = now;
    }
    // Forget slowly, then take the lower one.
    m_restLevel *= std::exp(std::max(0.0, now - m_levelT) / m_opt.forgetS);
    m_levelT = now;
    m_restLevel = std::max(m_opt.floor, std::min(m_restLevel, v));
    const bool still = v <= m_opt.thresholdFactor * m_restLevel;
    if (still && !m_still)
        m_stillSince = now;
    if (!still)
        m_lastMotion = now;
    m_still = still;
    m_now = now;
}

} // namespace accelcal::ui
