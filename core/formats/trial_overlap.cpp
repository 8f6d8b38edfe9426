#include "core/formats/trial_overlap.h"

#include "core/io/input_error.h"
#include "core/io/strformat.h"

#include <algorithm>
#include <numeric>

namespace accelcal {

std::vector<TrialOverlap> findTrialOverlaps(const SessionInfo &s, const SampleSeries &samples)
{
    const std::size_t n = s.trials.size();
    std::vector<std::size_t> lo(n), hi(n), order(n);
    for (std::size_t i = 0; i < n; ++i) {
        lo[i] = samples.lowerBound(s.trials[i].tBegin);
        hi[i] = samples.lowerBound(s.trials[i].tEnd);
    }
    // Sweep in order of the first sample: only the windows that start before one ends can
    // share samples with it.
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return lo[a] != lo[b] ? lo[a] < lo[b] : a < b; });
    std::vector<TrialOverlap> out;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t a = order[k];
        for (std::size_t m = k + 1; m < n && lo[order[m]] < hi[a]; ++m) {
            const std::size_t b = order[m];
            if (lo[b] >= hi[b])
                continue; // an empty window shares nothing
            const Trial &ta = s.trials[a], &tb = s.trials[b];
            TrialOverlap o;
            o.first = std::min(a, b);
            o.second = std::max(a, b);
            o.seconds = std::min(ta.tEnd, tb.tEnd) - std::max(ta.tBegin, tb.tBegin);
            o.duplicate = lo[a] == lo[b] && hi[a] == hi[b];
            out.push_back(o);
        }
    }
    std::sort(out.begin(), out.end(), [](const TrialOverlap &x, const TrialOverlap &y) {
        return x.first != y.first ? x.first < y.first : x.second < y.second;
    });
    return out;
}

std::vector<std::string> checkTrialOverlaps(const SessionInfo &s, const SampleSeries &samples,
                                            const std::string &fileName, bool allowOverlap)
{
    std::vector<std::string> warnings;
    for (const TrialOverlap &o : findTrialOverlaps(s, samples)) {
        const Trial &a = s.trials[o.first], &b = s.trials[o.second];
        if (o.duplicate && !allowOverlap)
            throw InputError(
                fileName + ": trials[" + std::to_string(o.second) + "]",
                strformat("trials '%s' and '%s' use the same samples window [%.3f, %.3f] s: its "
                          "data would be counted twice (remove one, or give --allow-overlap to "
                          "use it twice anyway)",
                          a.id.c_str(), b.id.c_str(), b.tBegin, b.tEnd));
        warnings.push_back(strformat("trials '%s' and '%s' overlap by %.3f s (windows [%.3f, "
                                     "%.3f] and [%.3f, %.3f] s): %s",
                                     a.id.c_str(), b.id.c_str(), o.seconds, a.tBegin, a.tEnd,
                                     b.tBegin, b.tEnd,
                                     o.duplicate ? "the same samples are used twice"
                                                 : "the samples in the overlap are used twice"));
    }
    return warnings;
}

} // namespace accelcal
