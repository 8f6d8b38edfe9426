#pragma once
/// \file table_pairs.h
/// Matching recorded raw output with a table reference (docs/formats.md: reference CSVs give the
/// applied specific force, fixture frame, m/s², on the samples' clock) inside time windows.

#include "core/io/samples.h"
#include "core/verify/metrics.h"

#include <string>
#include <vector>

namespace accelcal {

struct TimeWindow
{
    std::string id;
    double tBegin = 0.0, tEnd = 0.0; ///< s, samples' clock
};

/// One row per sample inside a window: its time, raw output and the reference at that time.
struct PairedSeries
{
    std::vector<double> t;
    Eigen::Matrix<double, Eigen::Dynamic, 3> raw; ///< device units
    ForceSeries reference;                        ///< m/s², fixture frame
    Eigen::Index size() const { return raw.rows(); }
};

/// For every sample with t in [tBegin, tEnd] of a window, the reference at t: the row with the
/// same time (within 1 µs) if there is one, otherwise linear interpolation between the two
/// neighbouring rows if they are at most `maxGapS` apart. Throws InputError (where:
/// `referenceName`, or `referenceName` + window id) if a window has no samples, reaches outside
/// the reference, or falls in a gap of the reference longer than `maxGapS`.
PairedSeries pairWithReference(const SampleSeries &samples, const SampleSeries &reference,
                               const std::vector<TimeWindow> &windows,
                               const std::string &referenceName, double maxGapS = 0.05);

/// Every k-th pair of `all`, k = ⌈n / maxSamples⌉ (≥ 1), so that at most `maxSamples` (> 0)
/// remain (the windows hold many near-repeats): x the raw outputs (3 × N, device units), t the
/// references (3 × N, m/s²), as the MLP trainer takes them.
void decimatePairs(const PairedSeries &all, Eigen::Index maxSamples, Eigen::MatrixXd &x,
                   Eigen::MatrixXd &t);

} // namespace accelcal
