#pragma once
/// \file window_stats.h
/// Rolling (centred) per-axis mean and variance of a raw stream in O(1) per sample, from prefix
/// sums with the stream's first sample subtracted (so offset-binary counts near 32768 keep their
/// precision). Units: those of the raw samples (variance in units²).

#include "core/io/samples.h"

#include <vector>

namespace accelcal {

class WindowStats
{
public:
    explicit WindowStats(const std::vector<Vec3> &e);

    std::size_t size() const { return m_n; }
    /// Mean of samples [begin, end) (end > begin).
    Vec3 mean(std::size_t begin, std::size_t end) const;
    /// Unbiased variance per axis of samples [begin, end) (end - begin >= 2).
    Vec3 variance(std::size_t begin, std::size_t end) const;
    /// Sum over axes of the variance: a rotation-invariant motion statistic.
    double totalVariance(std::size_t begin, std::size_t end) const
    {
        return variance(begin, end).sum();
    }

private:
    std::size_t m_n = 0;
    Vec3 m_origin = Vec3::Zero();
    std::vector<Vec3> m_s1; ///< prefix sums of (e − origin), m_s1[0] = 0
    std::vector<Vec3> m_s2; ///< prefix sums of (e − origin)², per axis
};

/// Centred moving total variance with a window of `halfWidth` samples each side (clipped at the
/// ends), one value per sample. Used to tell rest from motion.
std::vector<double> movingTotalVariance(const WindowStats &stats, std::size_t halfWidth);

} // namespace accelcal
