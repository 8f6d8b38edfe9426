#pragma once
/// \file window_stats.h
/// Per-axis mean and variance of any span of a raw stream, and the centred moving variance used to
/// tell rest from motion. Units: those of the raw samples (variance in units²).
///
/// The statistics of a span depend only on the samples in it: they are merged (Chan et al.'s
/// pairwise update of count, mean and sum of squared deviations) from a tree of per-block moments
/// and the samples at the span's ends, never taken as differences of running sums. So one absurd
/// sample (a glitch of 1e160, or two fields that ran together) spoils only the windows that hold
/// it, not the rest of the recording. O(block + log n) per span.

#include "core/io/samples.h"

#include <vector>

namespace accelcal {

class WindowStats
{
public:
    explicit WindowStats(const std::vector<Vec3> &e);

    std::size_t size() const { return m_e.size(); }
    /// Mean of samples [begin, end) (end > begin).
    Vec3 mean(std::size_t begin, std::size_t end) const;
    /// Unbiased variance per axis of samples [begin, end) (end - begin >= 2).
    Vec3 variance(std::size_t begin, std::size_t end) const;
    /// Sum over axes of the variance: a rotation-invariant motion statistic.
    double totalVariance(std::size_t begin, std::size_t end) const
    {
        return variance(begin, end).sum();
    }

    /// Count, mean and sum of squared deviations from the mean (per axis) of some samples.
    struct Moments
    {
        double n = 0.0;
        Vec3 mean = Vec3::Zero();
        Vec3 m2 = Vec3::Zero();
        void add(const Vec3 &x);
        void add(const Moments &o);
    };

private:
    Moments span(std::size_t begin, std::size_t end) const;

    static constexpr std::size_t kBlock = 16; ///< samples per tree leaf
    std::vector<Vec3> m_e;
    std::size_t m_blocks = 0;    ///< leaves: the whole blocks
    std::vector<Moments> m_tree; ///< bottom-up segment tree, leaves at [m_blocks, 2·m_blocks)
};

/// Centred moving total variance with a window of `halfWidth` samples each side (clipped at the
/// ends), one value per sample. Used to tell rest from motion.
std::vector<double> movingTotalVariance(const WindowStats &stats, std::size_t halfWidth);

} // namespace accelcal
