#include "core/signal/window_stats.h"

#include <algorithm>

namespace accelcal {

WindowStats::WindowStats(const std::vector<Vec3> &e) : m_n(e.size())
{
    if (!e.empty())
        m_origin = e.front();
    m_s1.resize(m_n + 1, Vec3::Zero());
    m_s2.resize(m_n + 1, Vec3::Zero());
    for (std::size_t i = 0; i < m_n; ++i) {
        const Vec3 d = e[i] - m_origin;
        m_s1[i + 1] = m_s1[i] + d;
        m_s2[i + 1] = m_s2[i] + d.cwiseProduct(d);
    }
}

Vec3 WindowStats::mean(std::size_t begin, std::size_t end) const
{
    const double n = static_cast<double>(end - begin);
    return m_origin + (m_s1[end] - m_s1[begin]) / n;
}

Vec3 WindowStats::variance(std::size_t begin, std::size_t end) const
{
    const double n = static_cast<double>(end - begin);
    const Vec3 s1 = m_s1[end] - m_s1[begin];
    const Vec3 s2 = m_s2[end] - m_s2[begin];
    const Vec3 v = (s2 - s1.cwiseProduct(s1) / n) / (n - 1.0);
    return v.cwiseMax(0.0);
}

std::vector<double> movingTotalVariance(const WindowStats &stats, std::size_t halfWidth)
{
    const std::size_t n = stats.size();
    std::vector<double> out(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t b = i > halfWidth ? i - halfWidth : 0;
        const std::size_t e = std::min(n, i + halfWidth + 1);
        out[i] = e - b >= 2 ? stats.totalVariance(b, e) : 0.0;
    }
    return out;
}

} // namespace accelcal
