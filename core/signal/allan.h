#pragma once
/// \file allan.h
/// Overlapping Allan deviation of a static recording, per axis, and the noise terms read off it
/// (IEEE Std 952-1997 annex C; W. J. Riley, NIST SP 1065 (2008) eq. 12).
///
/// For samples y_k (uniform period τ0) and cluster size m, τ = m·τ0, with X_j = Σ_{k<j} y_k:
///     σ²(τ) = Σ_{j=0}^{N−2m} (X_{j+2m} − 2X_{j+m} + X_j)² / (2·m²·(N − 2m + 1))
/// Units: those of y (raw units, or m/s² after calibration); τ in s.

#include "core/model/sensor_model.h"

#include <map>
#include <vector>

namespace accelcal {

struct AllanPoint
{
    double tau = 0.0;              ///< s
    Vec3 deviation = Vec3::Zero(); ///< σ(τ) per axis, units of y
    std::size_t clusters = 0;      ///< N − 2m + 1 overlapping terms
};

struct AllanResult
{
    std::vector<AllanPoint> points;
    double samplePeriod = 0.0; ///< s, τ0
    /// White-noise density N per axis (units·√s, i.e. units/√Hz): the −½-slope line through
    /// the short-τ points, σ(τ) = N/√τ, fitted in log space where the local slope is −½ ± ¼.
    Vec3 whiteNoiseDensity = Vec3::Zero();
    /// Bias instability B per axis: the flat minimum of σ(τ) divided by sqrt(2·ln2/π) ≈ 0.664.
    Vec3 biasInstability = Vec3::Zero();
    Vec3 biasInstabilityTau = Vec3::Zero(); ///< s, τ at that minimum
};

/// Overlapping Allan deviation at about `perDecade` log-spaced cluster sizes from m = 1 up to
/// N/4 (larger τ has too few independent clusters to trust). Preconditions: samples uniform in
/// time with period `samplePeriod` > 0, y.size() ≥ 8; throws std::invalid_argument otherwise.
AllanResult allanDeviation(const std::vector<Vec3> &y, double samplePeriod, int perDecade = 10);
/// The same result, in no memory beyond `y`, which it overwrites with its cumulative sums (one
/// element longer: reserve y.size() + 1 to keep it from growing). For files of 1e7 samples.
AllanResult allanDeviationInPlace(std::vector<Vec3> &y, double samplePeriod, int perDecade = 10);

/// The median of the intervals between consecutive times: element size/2 of them sorted (as
/// std::nth_element over all of them gives), in memory that grows with the number of distinct
/// intervals only, as long as there are at most `maxDistinct` (a device clock's intervals take
/// a few dozen values); intervals beyond those are kept one by one.
class IntervalMedian
{
public:
    explicit IntervalMedian(std::size_t maxDistinct = 4096) : m_maxDistinct(maxDistinct) {}
    void add(double t);
    std::size_t intervals() const { return m_intervals; }
    /// Requires intervals() >= 1.
    double median();
    /// Intervals kept one by one because there were more than maxDistinct distinct values.
    std::size_t distinctOverflow() const { return m_rest.size(); }

private:
    std::size_t m_maxDistinct;
    std::map<double, std::size_t> m_counts;
    std::vector<double> m_rest;
    std::size_t m_intervals = 0;
    bool m_havePrevious = false;
    double m_previous = 0.0;
};

} // namespace accelcal
