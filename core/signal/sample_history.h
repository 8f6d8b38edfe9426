#pragma once
/// \file sample_history.h
/// The live view's memory of the stream: device time plus channels (raw x y z, and the
/// calibrated x y z when a model is loaded), each with prefix sums (O(1) mean and σ over any
/// range) and a min/max pyramid (blocks of 16, 32, 64, ... samples), so that drawing any time
/// range at one point pair per pixel column costs O(columns), never O(history).
/// Qt-free; not thread-safe (the GUI feeds it from its own thread).

#include "core/model/sensor_model.h"
#include "core/model/thermal_model.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace accelcal {

/// One decimated point: device time (s) and value.
struct ChartPoint
{
    double t = 0.0;
    double v = 0.0;
};

struct RangeStats
{
    std::size_t n = 0;
    double mean = 0.0, sigma = 0.0, min = 0.0, max = 0.0;
};

/// One channel's values with prefix sums and the min/max pyramid.
class MinMaxChannel
{
public:
    static constexpr int kFirstLevel = 4; ///< finest pyramid blocks: 2^4 samples

    void append(double v);
    void clear();
    std::size_t size() const { return m_v.size(); }
    double value(std::size_t i) const { return m_v[i]; }
    /// Mean and σ over [i0, i1) from the prefix sums, min/max from the pyramid.
    RangeStats stats(std::size_t i0, std::size_t i1) const;
    /// Appends min/max pairs (in sample order, at the times of the extremes) covering [i0, i1)
    /// with about `columns` pairs; `t` is the time of every sample.
    void decimate(const std::vector<double> &t, std::size_t i0, std::size_t i1, int columns,
                  std::vector<ChartPoint> &out) const;
    /// Rebuilds from `values` (after dropping old samples).
    void assign(const std::vector<double> &values);

private:
    struct Block
    {
        double lo, hi;
        std::uint32_t iLo, iHi;
    };
    void buildBlocks(std::size_t newSize);
    /// Visits, in order, the blocks and raw samples that cover [i0, i1) with blocks no finer
    /// than level `level`, calling leaf(i) for raw samples and node(block) for blocks.
    template <class Leaf, class Node>
    void cover(std::size_t i0, std::size_t i1, int level, Leaf leaf, Node node) const;

    std::vector<double> m_v;
    std::vector<double> m_s1, m_s2; ///< prefix sums of (v − origin), (v − origin)²; [0] = 0
    double m_origin = 0.0;
    std::vector<std::vector<Block>> m_levels; ///< m_levels[k]: blocks of 2^(k+kFirstLevel)
};

class SampleHistory
{
public:
    /// Holds up to `capacity` samples (default 2^21: 35 min at 1 kHz, about 207 MB with the
    /// calibrated channels and the temperatures); beyond that the oldest half is dropped. The
    /// recording on disk is complete regardless.
    explicit SampleHistory(std::size_t capacity = std::size_t(1) << 21);

    /// Appends one sample (t strictly increasing; an earlier t clears the history first: a new
    /// timeline, e.g. another device).
    void append(double t, const Vec3 &raw, double tempC = std::numeric_limits<double>::quiet_NaN());
    void clear();
    std::size_t size() const { return m_t.size(); }
    bool empty() const { return m_t.empty(); }
    double t(std::size_t i) const { return m_t[i]; }
    const std::vector<double> &times() const { return m_t; }
    Vec3 raw(std::size_t i) const;
    double lastT() const { return m_t.empty() ? 0.0 : m_t.back(); }
    std::size_t lowerBound(double t) const;
    /// Number of samples dropped from the front since construction (for index bookkeeping).
    std::uint64_t dropped() const { return m_dropped; }

    /// Loads a model: channels 3..5 hold f(E) in m/s² for the whole history from now on, with
    /// the thermal compensation at each sample's temperature when `thermal` is given.
    void setModel(const std::optional<SensorModel> &model,
                  const std::optional<ThermalModel> &thermal = std::nullopt);
    /// Sensor temperature of sample i, °C (NaN: none reported).
    double temperature(std::size_t i) const { return m_temp[i]; }
    /// The newest sample's temperature, °C (NaN: none).
    double lastTemperature() const;
    bool hasModel() const { return m_model.has_value(); }
    const std::optional<SensorModel> &model() const { return m_model; }

    /// Channel 0..2: raw x y z; 3..5: calibrated x y z (m/s², only with a model).
    const MinMaxChannel &channel(int c) const { return m_ch[static_cast<std::size_t>(c)]; }

private:
    void dropOldest();

    std::size_t m_capacity;
    std::vector<double> m_t;
    MinMaxChannel m_ch[6];
    Vec3 calibrated(const Vec3 &raw, double tempC) const;

    std::optional<SensorModel> m_model;
    std::optional<ThermalModel> m_thermal;
    std::vector<double> m_temp; ///< °C per sample, NaN when none was reported
    std::uint64_t m_dropped = 0;
};

} // namespace accelcal
