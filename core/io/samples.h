#pragma once
/// \file samples.h
/// A recorded stream: device time in seconds (strictly increasing) and raw output E in the
/// sensor's own units (counts, volts, g: whatever the device prints).

#include "core/model/sensor_model.h"

#include <string>
#include <vector>

namespace accelcal {

/// No sensor reports a value beyond ±1e12 in its raw units (a 32-bit counter is 4.3e9): such a
/// value is a glitch or fields that ran together, and the readers refuse it (samples files) or
/// skip and count it (device streams) rather than let it into a recording.
constexpr double kMaxRawValue = 1e12;

struct SampleSeries
{
    std::vector<double> t;    ///< s, device clock, strictly increasing
    std::vector<Vec3> e;      ///< raw output, device units
    std::vector<double> gaps; ///< device times (s) after which the recorder marked a gap

    std::size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
    void reserve(std::size_t n)
    {
        t.reserve(n);
        e.reserve(n);
    }
    void push(double time, const Vec3 &raw)
    {
        t.push_back(time);
        e.push_back(raw);
    }
    /// Index of the first sample with t >= time (size() if none).
    std::size_t lowerBound(double time) const;
};

/// Median time step (s) of the samples [begin, end) of `t`: robust to the odd gap or jitter.
/// 0 with fewer than two samples.
double medianTimeStep(const std::vector<double> &t, std::size_t begin, std::size_t end);

/// Mean sample rate (Hz) of the whole series, (n − 1) / (t_last − t_first); `fallback` with
/// fewer than two samples.
double meanSampleRateHz(const SampleSeries &s, double fallback = 100.0);

} // namespace accelcal
