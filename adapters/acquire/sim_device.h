#pragma once
/// \file sim_device.h
/// The simulated microcontroller behind `accelcal sim-device` and the in-process simulator
/// source: the core bench (core/sim) sampled at its own rate, printed as a sketch would print
/// it, and scripted with text commands. No Qt, no I/O: callers move the bytes.
///
/// Output formats (device time is a 32-bit `micros()` counter, so it wraps after 71.6 min):
///   csv      `t_us,ex,ey,ez,temp_c`            (record with --time-unit us)
///   arduino  `t:t_us ax:ex ay:ey az:ez temp:C` (Arduino serial-plotter pairs)
///   binary   sync A5 5A, int16 ex ey ez, u32 t_us, int16 TEMP_OUT (°C = raw/340 + 36.53),
///            CRC-16/CCITT, little-endian (record with --binary-temp)
/// The temperature (°C, two decimals) is left out when the part has no temperature sensor
/// (the ADXL345).
/// Commands (one per line): `pose up=+z along=+x`, `slide MM [SECONDS]` (SECONDS is kept by the
/// plan operator only: a hand takes its own time), `still`, `unplug S`.

#include "core/parse/stream_parser.h"
#include "core/sim/bench.h"

#include <memory>
#include <string>
#include <string_view>

namespace accelcal::acquire {

enum class SimFormat { Csv, Arduino, Binary };
bool parseSimFormat(std::string_view text, SimFormat &out);

struct SimDeviceOptions
{
    double rateHz = 100.0;
    SimFormat format = SimFormat::Csv;
    std::uint64_t seed = 1;
    double slideDurationS = 2.0; ///< default duration of `slide MM` (plan operator only)
    double startTimeS = 0.0;     ///< device time at power-up
    sim::TruthOptions truth;     ///< the drawn sensor: an MPU-6050 by default (sensor_presets.h)
    sim::OperatorKind op = sim::OperatorKind::Gentle; ///< who performs `slide` (operator.h)
    sim::BenchOptions bench = sim::handBuiltBench();  ///< rateHz is overwritten by rateHz above
};

/// Parser options that read `format` back (for `record` and the tests); `temperature`: binary
/// frames carry the temperature register (a part with a temperature sensor).
parse::ParserOptions parserOptionsFor(SimFormat format, double rateHz, bool temperature = true);

class SimDevice
{
public:
    explicit SimDevice(const SimDeviceOptions &options);

    /// Appends the bytes for every sample up to device time `untilS` to `out`.
    void produce(double untilS, std::string &out);
    /// Advances the bench to `untilS` without output (the cable is out; the device runs on).
    void discard(double untilS);

    struct Reply
    {
        bool ok = true;
        std::string text;     ///< for the operator, e.g. "pose up=+z along=+x"
        double unplugS = 0.0; ///< > 0: close the port for this long
    };
    /// Executes one command line.
    Reply command(std::string_view line);
    /// Mounts the fixture in nominal pose R (fixture → rail), e.g. a wedge pose that the `pose`
    /// command cannot name.
    void setPose(const Mat3 &R) { m_bench->setPose(R); }
    /// After a slide has finished: "caliper 150.02 mm" once, else empty.
    std::string takeEvent();

    double now() const { return m_bench->now(); }
    const sim::SensorTruth &truth() const { return m_truth; }
    const SimDeviceOptions &options() const { return m_opt; }

private:
    void format(std::string &out);

    SimDeviceOptions m_opt;
    sim::SensorTruth m_truth;
    std::unique_ptr<sim::Bench> m_bench;
    parse::ParserOptions m_binary;
    SampleSeries m_scratch;
    bool m_slideReported = true;
};

} // namespace accelcal::acquire
