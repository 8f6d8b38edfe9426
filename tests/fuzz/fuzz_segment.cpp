// libFuzzer target for the rest / motion segmentation (core/signal/segment.h) on an arbitrary
// series decoded from the bytes (segment_input.h). Invariants: no crash, no undefined behaviour; an
// accepted trial has spans inside its window, in order, and a finite rest mean and noise.
#include "core/signal/segment.h"
#include "fuzz/segment_input.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>

using namespace accelcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    SampleSeries s;
    Trial trial;
    if (!fuzz::decodeSegmentInput(data, size, s, trial))
        return 0;
    const Segmentation seg = segmentTrial(s, trial);
    if (!seg.ok) {
        if (seg.reason.empty())
            std::abort();
        return 0;
    }
    const Span w = seg.window;
    for (const Span &sp : {seg.restBefore, seg.motion, seg.restAfter, seg.detected})
        if (sp.begin > sp.end || sp.begin < w.begin || sp.end > w.end)
            std::abort();
    if (seg.restBefore.end > seg.motion.begin || seg.motion.end > seg.restAfter.begin)
        std::abort();
    if (!seg.restMean.allFinite() || !seg.restSigma.allFinite() || !std::isfinite(seg.threshold))
        std::abort();
    return 0;
}
