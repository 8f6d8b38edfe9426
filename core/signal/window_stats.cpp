#include "core/signal/window_stats.h"

#include <algorithm>

namespace accelcal {

void WindowStats::Moments::add(const Vec3 &x)
{
    n += 1.0;
    const Vec3 d = x - mean;
    mean += d / n;
    m2 += d.cwiseProduct(x - mean);
}

void WindowStats::Moments::add(const Moments &o)
{
    if (o.n == 0.0)
        return;
    if (n == 0.0) {
        *this = o;
        return;
    }
    const double total = n + o.n;
    const Vec3 d = o.mean - mean;
    // d·(o.n/total), not (d·o.n)/total: a glitch of 1e300 must not overflow the mean.
    mean += d * (o.n / total);
    m2 += o.m2 + d.cwiseProduct(d) * (n * (o.n / total));
    n = total;
}

WindowStats::WindowStats(const std::vector<Vec3> &e) : m_e(e), m_blocks(e.size() / kBlock)
{
    m_tree.resize(2 * m_blocks);
    for (std::size_t b = 0; b < m_blocks; ++b)
        for (std::size_t i = b * kBlock; i < (b + 1) * kBlock; ++i)
            m_tree[m_blocks + b].add(m_e[i]);
    for (std::size_t k = m_blocks; k-- > 1;) {
        m_tree[k] = m_tree[2 * k];
        m_tree[k].add(m_tree[2 * k + 1]);
    }
}

WindowStats::Moments WindowStats::span(std::size_t begin, std::size_t end) const
{
    Moments m;
    // Whole blocks [bb, be) from the tree; the samples before and after them one by one.
    const std::size_t bb = (begin + kBlock - 1) / kBlock, be = end / kBlock;
    if (bb >= be) {
        for (std::size_t i = begin; i < end; ++i)
            m.add(m_e[i]);
        return m;
    }
    for (std::size_t i = begin; i < bb * kBlock; ++i)
        m.add(m_e[i]);
    for (std::size_t l = bb + m_blocks, r = be + m_blocks; l < r; l /= 2, r /= 2) {
        if (l & 1)
            m.add(m_tree[l++]);
        if (r & 1)
            m.add(m_tree[--r]);
    }
    for (std::size_t i = be * kBlock; i < end; ++i)
        m.add(m_e[i]);
    return m;
}

Vec3 WindowStats::mean(std::size_t begin, std::size_t end) const
{
    return span(begin, end).mean;
}

Vec3 WindowStats::variance(std::size_t begin, std::size_t end) const
{
    const Moments m = span(begin, end);
    return (m.m2 / (m.n - 1.0)).cwiseMax(0.0);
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
