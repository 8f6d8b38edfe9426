#include "core/calib/interval_edit.h"

#include <algorithm>

namespace accelcal {

SpanCheck checkSpan(const SampleSeries &samples, const std::vector<StaticInterval> &intervals,
                    double tBegin, double tEnd, std::optional<std::size_t> ignore)
{
    SpanCheck c;
    if (!(tBegin < tEnd)) {
        c.problem = SpanProblem::EndNotAfterBegin;
        return c;
    }
    const auto &t = samples.t;
    c.begin = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), tBegin) - t.begin());
    c.end = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tEnd) - t.begin());
    if (c.end < c.begin + 2) {
        c.problem = SpanProblem::FewerThanTwoSamples;
        return c;
    }
    for (std::size_t k = 0; k < intervals.size(); ++k)
        if (k != ignore && c.begin < intervals[k].end && intervals[k].begin < c.end) {
            c.problem = SpanProblem::Overlaps;
            c.overlapped = k;
            return c;
        }
    return c;
}

SpanCheck moveIntervalEdges(const SampleSeries &samples, std::vector<StaticInterval> &intervals,
                            std::size_t index, double tBegin, double tEnd)
{
    if (index >= intervals.size()) {
        SpanCheck c;
        c.problem = SpanProblem::NoInterval;
        return c;
    }
    const SpanCheck c = checkSpan(samples, intervals, tBegin, tEnd, index);
    if (!c.ok())
        return c;
    StaticInterval &iv = intervals[index];
    const bool rest = iv.initialRest;
    iv = makeInterval(samples, c.begin, c.end);
    iv.initialRest = rest;
    return c;
}

SpanCheck insertInterval(const SampleSeries &samples, std::vector<StaticInterval> &intervals,
                         double tBegin, double tEnd, std::size_t &index)
{
    const SpanCheck c = checkSpan(samples, intervals, tBegin, tEnd);
    if (!c.ok())
        return c;
    const auto at = std::find_if(intervals.begin(), intervals.end(),
                                 [&](const StaticInterval &o) { return o.begin > c.begin; });
    index = static_cast<std::size_t>(at - intervals.begin());
    intervals.insert(at, makeInterval(samples, c.begin, c.end));
    return c;
}

} // namespace accelcal
