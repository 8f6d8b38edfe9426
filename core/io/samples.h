#pragma once
/// \file samples.h
/// A recorded stream: device time in seconds (strictly increasing), raw output E in the
/// sensor's own units (counts, volts, g: whatever the device prints) and, when the device reports
/// it, the sensor's temperature in °C (the `temp_c` column of docs/formats.md).

#include "core/model/sensor_model.h"

#include <string>
#include <vector>

namespace accelcal {

/// No sensor reports a value beyond ±1e12 in its raw units (a 32-bit counter is 4.3e9): such a
/// value is a glitch or fields that ran together, and the readers refuse it (samples files) or
/// skip and count it (device streams) rather than let it into a recording.
constexpr double kMaxRawValue = 1e12;

/// Temperatures (°C) a sensor can report and survive: MEMS accelerometers are specified over
/// −40…85 °C (MPU-6050, ADXL345, LIS3DH) or −40…125 °C (ADXL355). A reading outside
/// [kMinTempC, kMaxTempC] is a glitch or a wrong column, and the readers refuse or skip it.
constexpr double kMinTempC = -60.0;
constexpr double kMaxTempC = 150.0;
inline bool plausibleTemperature(double c)
{
    return c >= kMinTempC && c <= kMaxTempC;
}

struct SampleSeries
{
    std::vector<double> t;    ///< s, device clock, strictly increasing
    std::vector<Vec3> e;      ///< raw output, device units
    std::vector<double> gaps; ///< device times (s) after which the recorder marked a gap
    /// Sensor temperature per sample, °C; empty when the recording has none ("temperature not
    /// recorded"). Otherwise the same length as t, NaN for a sample the device sent without one
    /// (an empty `temp_c` field).
    std::vector<double> temp;

    std::size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
    bool hasTemperature() const { return !temp.empty() && temp.size() == t.size(); }
    void reserve(std::size_t n)
    {
        t.reserve(n);
        e.reserve(n);
    }
    /// Empties the series (samples, temperatures and gap markers).
    void clear()
    {
        t.clear();
        e.clear();
        temp.clear();
        gaps.clear();
    }
    /// Appends a sample without temperature. Precondition: the series has none.
    void push(double time, const Vec3 &raw)
    {
        t.push_back(time);
        e.push_back(raw);
    }
    /// Appends a sample with its temperature (°C). Precondition: every earlier sample has one.
    void push(double time, const Vec3 &raw, double tempC)
    {
        t.push_back(time);
        e.push_back(raw);
        temp.push_back(tempC);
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

/// Temperature over some samples, °C.
struct TemperatureSpan
{
    double minC = 0.0;
    double maxC = 0.0;
    double meanC = 0.0;
    bool contains(double c, double marginC = 0.0) const
    {
        return c >= minC - marginC && c <= maxC + marginC;
    }
};

/// Mean temperature (°C) of the samples [begin, end) that have one; NaN when none has.
double meanTemperature(const SampleSeries &s, std::size_t begin, std::size_t end);

} // namespace accelcal
