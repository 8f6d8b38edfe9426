#include "core/signal/sample_history.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

// ---- MinMaxChannel --------------------------------------------------------------------------

void MinMaxChannel::clear()
{
    m_v.clear();
    m_s1.clear();
    m_s2.clear();
    m_levels.clear();
}

void MinMaxChannel::append(double v)
{
    if (m_v.empty()) {
        m_origin = v;
        m_s1.assign(1, 0.0);
        m_s2.assign(1, 0.0);
    }
    m_v.push_back(v);
    const double d = v - m_origin;
    m_s1.push_back(m_s1.back() + d);
    m_s2.push_back(m_s2.back() + d * d);
    buildBlocks(m_v.size());
}

void MinMaxChannel::assign(const std::vector<double> &values)
{
    clear();
    m_v.reserve(values.size());
    for (double v : values)
        append(v);
}

void MinMaxChannel::buildBlocks(std::size_t n)
{
    // A block of level k completes when n is a multiple of its size.
    constexpr std::size_t first = std::size_t(1) << kFirstLevel;
    if (n % first != 0)
        return;
    Block b{m_v[n - first], m_v[n - first], static_cast<std::uint32_t>(n - first),
            static_cast<std::uint32_t>(n - first)};
    for (std::size_t i = n - first + 1; i < n; ++i) {
        if (m_v[i] < b.lo) {
            b.lo = m_v[i];
            b.iLo = static_cast<std::uint32_t>(i);
        }
        if (m_v[i] > b.hi) {
            b.hi = m_v[i];
            b.iHi = static_cast<std::uint32_t>(i);
        }
    }
    if (m_levels.empty())
        m_levels.emplace_back();
    m_levels[0].push_back(b);
    for (std::size_t k = 0; m_levels[k].size() % 2 == 0; ++k) {
        const Block &l = m_levels[k][m_levels[k].size() - 2];
        const Block &r = m_levels[k].back();
        Block up = l;
        if (r.lo < up.lo) {
            up.lo = r.lo;
            up.iLo = r.iLo;
        }
        if (r.hi > up.hi) {
            up.hi = r.hi;
            up.iHi = r.iHi;
        }
        if (m_levels.size() == k + 1)
            m_levels.emplace_back();
        m_levels[k + 1].push_back(up);
    }
}

template <class Leaf, class Node>
void MinMaxChannel::cover(std::size_t i0, std::size_t i1, int level, Leaf leaf, Node node) const
{
    // Walk left to right: at position i use the coarsest block (<= level) that starts at i and
    // ends by i1; fall back to raw samples below the finest level.
    std::size_t i = i0;
    while (i < i1) {
        int k = std::min<int>(level, static_cast<int>(m_levels.size()) - 1 + kFirstLevel);
        bool used = false;
        for (; k >= kFirstLevel; --k) {
            const std::size_t size = std::size_t(1) << k;
            const std::vector<Block> &lv = m_levels[static_cast<std::size_t>(k - kFirstLevel)];
            if (i % size == 0 && i + size <= i1 && i / size < lv.size()) {
                node(lv[i / size]);
                i += size;
                used = true;
                break;
            }
        }
        if (!used)
            leaf(i++);
    }
}

void MinMaxChannel::decimate(const std::vector<double> &t, std::size_t i0, std::size_t i1,
                             int columns, std::vector<ChartPoint> &out) const
{
    i1 = std::min(i1, m_v.size());
    if (i0 >= i1 || columns < 1)
        return;
    const double perColumn = static_cast<double>(i1 - i0) / columns;
    if (perColumn <= 2.0) { // fewer samples than pixels: draw them all
        for (std::size_t i = i0; i < i1; ++i)
            out.push_back({t[i], m_v[i]});
        return;
    }
    // Blocks of at most one column; edges not aligned to a block are covered by finer blocks
    // or (below 16 samples) raw samples, so the work is O(columns + log n).
    const int level = static_cast<int>(std::floor(std::log2(perColumn)));
    if (level < kFirstLevel) {
        // Fewer than 16 samples per column: bucket the raw samples (≤ 16 × columns of them).
        const std::size_t per = static_cast<std::size_t>(std::ceil(perColumn));
        for (std::size_t b = i0; b < i1; b += per) {
            const std::size_t e = std::min(i1, b + per);
            std::size_t lo = b, hi = b;
            for (std::size_t i = b + 1; i < e; ++i) {
                if (m_v[i] < m_v[lo])
                    lo = i;
                if (m_v[i] > m_v[hi])
                    hi = i;
            }
            const std::size_t a = std::min(lo, hi), z = std::max(lo, hi);
            out.push_back({t[a], m_v[a]});
            if (z != a)
                out.push_back({t[z], m_v[z]});
        }
        return;
    }
    cover(
        i0, i1, level,
        [&](std::size_t i) {
            out.push_back({t[i], m_v[i]});
        },
        [&](const Block &b) {
            const std::uint32_t a = std::min(b.iLo, b.iHi), z = std::max(b.iLo, b.iHi);
            out.push_back({t[a], m_v[a]});
            if (z != a)
                out.push_back({t[z], m_v[z]});
        });
}

RangeStats MinMaxChannel::stats(std::size_t i0, std::size_t i1) const
{
    RangeStats s;
    i1 = std::min(i1, m_v.size());
    if (i0 >= i1)
        return s;
    s.n = i1 - i0;
    const double n = static_cast<double>(s.n);
    const double sum = m_s1[i1] - m_s1[i0];
    const double sq = m_s2[i1] - m_s2[i0];
    const double meanD = sum / n;
    s.mean = m_origin + meanD;
    s.sigma = s.n > 1 ? std::sqrt(std::max(0.0, (sq - n * meanD * meanD) / (n - 1.0))) : 0.0;
    s.min = s.max = m_v[i0];
    cover(
        i0, i1, 62,
        [&](std::size_t i) {
            s.min = std::min(s.min, m_v[i]);
            s.max = std::max(s.max, m_v[i]);
        },
        [&](const Block &b) {
            s.min = std::min(s.min, b.lo);
            s.max = std::max(s.max, b.hi);
        });
    return s;
}

// ---- SampleHistory --------------------------------------------------------------------------

SampleHistory::SampleHistory(std::size_t capacity)
    : m_capacity(std::clamp<std::size_t>(capacity, 1024, std::size_t(1) << 31))
{
}

void SampleHistory::clear()
{
    m_t.clear();
    m_temp.clear();
    for (MinMaxChannel &c : m_ch)
        c.clear();
}

Vec3 SampleHistory::calibrated(const Vec3 &raw, double tempC) const
{
    const Vec3 f = m_model->apply(raw);
    return m_thermal && std::isfinite(tempC) ? m_thermal->compensate(f, tempC) : f;
}

double SampleHistory::lastTemperature() const
{
    return m_temp.empty() ? std::numeric_limits<double>::quiet_NaN() : m_temp.back();
}

void SampleHistory::append(double t, const Vec3 &raw, double tempC)
{
    if (!m_t.empty() && !(t > m_t.back()))
        clear();
    if (m_t.size() >= m_capacity)
        dropOldest();
    m_t.push_back(t);
    m_temp.push_back(tempC);
    for (int k = 0; k < 3; ++k)
        m_ch[k].append(raw[k]);
    if (m_model) {
        const Vec3 f = calibrated(raw, tempC);
        for (int k = 0; k < 3; ++k)
            m_ch[3 + k].append(f[k]);
    }
}

Vec3 SampleHistory::raw(std::size_t i) const
{
    return Vec3(m_ch[0].value(i), m_ch[1].value(i), m_ch[2].value(i));
}

std::size_t SampleHistory::lowerBound(double t) const
{
    return static_cast<std::size_t>(std::lower_bound(m_t.begin(), m_t.end(), t) - m_t.begin());
}

void SampleHistory::setModel(const std::optional<SensorModel> &model,
                             const std::optional<ThermalModel> &thermal)
{
    m_model = model;
    m_thermal = model ? thermal : std::nullopt;
    for (int k = 3; k < 6; ++k)
        m_ch[k].clear();
    if (!m_model)
        return;
    for (std::size_t i = 0; i < m_t.size(); ++i) {
        const Vec3 f = calibrated(raw(i), m_temp[i]);
        for (int k = 0; k < 3; ++k)
            m_ch[3 + k].append(f[k]);
    }
}

void SampleHistory::dropOldest()
{
    const std::size_t drop = m_t.size() / 2;
    m_t.erase(m_t.begin(), m_t.begin() + static_cast<std::ptrdiff_t>(drop));
    m_temp.erase(m_temp.begin(), m_temp.begin() + static_cast<std::ptrdiff_t>(drop));
    const int channels = m_model ? 6 : 3;
    std::vector<double> keep;
    for (int k = 0; k < channels; ++k) {
        keep.clear();
        for (std::size_t i = drop; i < m_ch[k].size(); ++i)
            keep.push_back(m_ch[k].value(i));
        m_ch[k].assign(keep);
    }
    m_dropped += drop;
}

} // namespace accelcal
