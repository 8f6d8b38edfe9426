#include "core/usecase/trial_overlap.h"

#include "core/base/input_error.h"
#include "core/base/strformat.h"

#include <algorithm>
#include <numeric>

namespace accelcal {

TrialOverlaps findTrialOverlaps(const SessionInfo &s, const SampleSeries &samples,
                                std::size_t maxPairs)
{
    const std::size_t n = s.trials.size();
    std::vector<std::size_t> lo(n), hi(n), order(n);
    for (std::size_t i = 0; i < n; ++i) {
        lo[i] = samples.lowerBound(s.trials[i].tBegin);
        hi[i] = samples.lowerBound(s.trials[i].tEnd);
    }
    // Sorted by the first sample (then the last, then the index): the windows that can share
    // samples with one are the ones after it that start before it ends, and exact duplicates are
    // neighbours. Counting uses a binary search, so even n² overlapping pairs cost n log n; only
    // the first maxPairs (in (first, second) order of the sweep) are described.
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return lo[a] != lo[b] ? lo[a] < lo[b] : hi[a] != hi[b] ? hi[a] < hi[b] : a < b;
    });
    TrialOverlaps out;
    std::vector<std::size_t> sortedLo(n), emptyBefore(n + 1, 0);
    for (std::size_t k = 0; k < n; ++k) {
        sortedLo[k] = lo[order[k]];
        emptyBefore[k + 1] = emptyBefore[k] + (lo[order[k]] >= hi[order[k]] ? 1 : 0);
    }
    const auto describe = [&](std::size_t a, std::size_t b) {
        const Trial &ta = s.trials[a], &tb = s.trials[b];
        TrialOverlap o;
        o.first = std::min(a, b);
        o.second = std::max(a, b);
        o.seconds = std::min(ta.tEnd, tb.tEnd) - std::max(ta.tBegin, tb.tBegin);
        o.duplicate = lo[a] == lo[b] && hi[a] == hi[b];
        return o;
    };
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const std::size_t a = order[k];
        if (lo[a] >= hi[a])
            continue; // an empty window shares nothing
        // Neighbours with the same window: the first duplicate pair, in index order.
        const std::size_t b = order[k + 1];
        if (lo[b] == lo[a] && hi[b] == hi[a]) {
            const TrialOverlap d = describe(a, b);
            if (!out.firstDuplicate || d.first < out.firstDuplicate->first ||
                (d.first == out.firstDuplicate->first && d.second < out.firstDuplicate->second))
                out.firstDuplicate = d;
        }
        const std::size_t end = static_cast<std::size_t>(
            std::lower_bound(sortedLo.begin() + static_cast<std::ptrdiff_t>(k + 1), sortedLo.end(),
                             hi[a]) -
            sortedLo.begin());
        out.total += (end - k - 1) - (emptyBefore[end] - emptyBefore[k + 1]);
        for (std::size_t m = k + 1; m < end && out.pairs.size() < maxPairs; ++m)
            if (lo[order[m]] < hi[order[m]])
                out.pairs.push_back(describe(a, order[m]));
    }
    std::sort(out.pairs.begin(), out.pairs.end(), [](const TrialOverlap &x, const TrialOverlap &y) {
        return x.first != y.first ? x.first < y.first : x.second < y.second;
    });
    return out;
}

std::vector<std::string> checkTrialOverlaps(const SessionInfo &s, const SampleSeries &samples,
                                            const std::string &fileName, bool allowOverlap)
{
    const TrialOverlaps found = findTrialOverlaps(s, samples);
    if (found.firstDuplicate && !allowOverlap) {
        const TrialOverlap &o = *found.firstDuplicate;
        const Trial &a = s.trials[o.first], &b = s.trials[o.second];
        throw InputError(
            fileName + ": trials[" + std::to_string(o.second) + "]",
            strformat("trials '%s' and '%s' use the same samples window [%.3f, %.3f] s: its "
                      "data would be counted twice (remove one, or give --allow-overlap to "
                      "use it twice anyway)",
                      a.id.c_str(), b.id.c_str(), b.tBegin, b.tEnd));
    }
    std::vector<std::string> warnings;
    for (const TrialOverlap &o : found.pairs) {
        const Trial &a = s.trials[o.first], &b = s.trials[o.second];
        warnings.push_back(strformat("trials '%s' and '%s' overlap by %.3f s (windows [%.3f, "
                                     "%.3f] and [%.3f, %.3f] s): %s",
                                     a.id.c_str(), b.id.c_str(), o.seconds, a.tBegin, a.tEnd,
                                     b.tBegin, b.tEnd,
                                     o.duplicate ? "the same samples are used twice"
                                                 : "the samples in the overlap are used twice"));
    }
    if (found.total > found.pairs.size())
        warnings.push_back(strformat("... and %zu more overlapping pairs of trials",
                                     found.total - found.pairs.size()));
    return warnings;
}

} // namespace accelcal
