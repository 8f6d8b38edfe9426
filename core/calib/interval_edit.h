#pragma once
/// \file interval_edit.h
/// Hand edits of the static intervals of one recording (the static page's add, move and remove):
/// the rules, Qt-free, so that they are tested without widgets and any other editor keeps them.
///
/// The intervals are time-ordered and disjoint (as detectStaticIntervals() gives them). An edit
/// names a span by its edge times (s, on the recording's clock); the span snaps to the samples
/// inside [tBegin, tEnd] and its mean and variance are those samples' (makeInterval()). An edit
/// that would break the order, hold fewer than 2 samples or overlap another interval changes
/// nothing and says why.

#include "core/calib/static_intervals.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace accelcal {

/// Why a span cannot become an interval.
enum class SpanProblem {
    None,
    EndNotAfterBegin,    ///< !(tBegin < tEnd), NaN included
    FewerThanTwoSamples, ///< the span holds 0 or 1 samples
    Overlaps,            ///< it shares samples with interval `overlapped`
    NoInterval,          ///< the edit names an interval that does not exist
};

struct SpanCheck
{
    SpanProblem problem = SpanProblem::None;
    std::size_t begin = 0, end = 0; ///< the samples [begin, end) inside the span
    std::size_t overlapped = 0;     ///< the interval overlapped (problem == Overlaps)
    bool ok() const { return problem == SpanProblem::None; }
};

/// The samples of `samples` inside [tBegin, tEnd] (s), checked against `intervals` except the
/// one at index `ignore` (the interval being moved).
SpanCheck checkSpan(const SampleSeries &samples, const std::vector<StaticInterval> &intervals,
                    double tBegin, double tEnd, std::optional<std::size_t> ignore = std::nullopt);

/// Moves the edges of intervals[index] to the samples inside [tBegin, tEnd] (s). It keeps its
/// place in the order (it cannot cross a neighbour: that would overlap it) and its initialRest
/// mark. On a problem, `intervals` is unchanged.
SpanCheck moveIntervalEdges(const SampleSeries &samples, std::vector<StaticInterval> &intervals,
                            std::size_t index, double tBegin, double tEnd);

/// Inserts the interval over [tBegin, tEnd] (s) in time order; `index` is where it went.
/// On a problem, `intervals` and `index` are unchanged.
SpanCheck insertInterval(const SampleSeries &samples, std::vector<StaticInterval> &intervals,
                         double tBegin, double tEnd, std::size_t &index);

} // namespace accelcal
