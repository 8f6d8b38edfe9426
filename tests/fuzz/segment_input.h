#pragma once
// The series and trial that fuzz_segment decodes from its bytes, shared with tst_segment so that
// the inputs the fuzzer found can be replayed as regression tests: byte 0 picks the trial kind
// and a value scale (up to the readers' ±kMaxRawValue), byte 1 the window; then 7 bytes per
// sample: three int16 values and a time step of 1 to 256 ms.

#include "core/io/samples.h"
#include "core/model/session.h"

#include <cstdint>
#include <cstring>

namespace accelcal::fuzz {

/// False if `size` is too small to hold a mode and a window.
inline bool decodeSegmentInput(const std::uint8_t *data, std::size_t size, SampleSeries &s,
                               Trial &trial)
{
    if (size < 2)
        return false;
    const std::uint8_t mode = data[0];
    static const double scales[4] = {1.0, 1e-3, 1e4, 3e7}; // 32767 × 3e7 ≈ 1e12
    const double scale = scales[(mode >> 1) & 3];
    double t = 0.0;
    for (std::size_t i = 2; i + 7 <= size; i += 7) {
        std::int16_t v[3];
        std::memcpy(v, data + i, sizeof v);
        t += (1.0 + data[i + 6]) * 1e-3;
        s.push(t, Vec3(v[0], v[1], v[2]) * scale);
    }
    trial.id = "fuzz";
    trial.kind = (mode & 1) ? TrialKind::Static : TrialKind::Slide;
    // Window: all of it, or a part starting and ending at fractions set by byte 1.
    trial.tBegin = t * (data[1] & 15) / 32.0;
    trial.tEnd = t * (1.0 - (data[1] >> 4) / 32.0);
    return true;
}

} // namespace accelcal::fuzz
