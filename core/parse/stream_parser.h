#pragma once
/// \file stream_parser.h
/// The tolerant device-stream parser: turns the bytes a microcontroller sketch prints
/// into timestamped raw samples, skipping and counting everything that is not a valid sample.
/// Qt-free; one parser per stream; not thread-safe (the acquisition worker owns it).
///
/// Text protocol: lines end in CR, LF or CRLF; fields are separated by any run of commas,
/// semicolons, tabs or spaces; Arduino `label:value` tokens and `label:` tokens are accepted
/// (the label is ignored, the numbers are taken in order); integers or decimals.
/// Which numeric field is t, ex, ey, ez (and the temperature) is configurable, or auto-detected:
/// 5 fields are `t ex ey ez temp_c` (°C), 4 fields are `t ex ey ez`, 3 fields are `ex ey ez`
/// without a timestamp. A temperature outside kMinTempC…kMaxTempC skips the line as NonFinite. The
/// field count is locked once two consecutive lines agree; later lines with fewer fields are torn,
/// with more a column error.
///
/// Binary framed mode: sync word (2 bytes, first byte first), three int16 ex ey ez, optional u32
/// timestamp, optional int16 temperature register (°C = raw·scale + offset: the MPU-6050's
/// raw/340 + 36.53 by default), optional checksum over everything after the sync word (sum mod 256:
/// 1 byte; CRC-16/CCITT-FALSE, poly 0x1021, init 0xFFFF: 2 bytes). Multi-byte fields use the
/// configured byte order. After a bad frame the parser resynchronises on the next sync word.
///
/// Timestamps (both modes): device time in s, ms or µs; 32-bit `millis()`/`micros()` counters
/// are unwrapped. A sample whose time goes backwards or jumps forward by more than maxJumpS is
/// skipped and counted; if the next sample continues the new timeline, the device clock really
/// changed (a reset) and the parser follows it, keeping output time strictly increasing and
/// marking a gap; given the bytes' host arrival times, the new timeline starts as much later as
/// the host saw pass (feed() with hostTimeS), so outages keep their length. Without a timestamp
/// column, t = n / nominalRateHz: host arrival time is not a clock, so none is used
/// (health().hostClock tells the user).

#include "core/io/device_line.h"
#include "core/io/samples.h"
#include "core/model/sensor_model.h"

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace accelcal::parse {

/// Why a gap precedes a sample.
enum class GapReason : std::uint8_t {
    None,
    Interval,   ///< dt > gapFactor × nominal period (lost samples on the link or the device)
    Reconnect,  ///< the port was closed and reopened (reconnect() was called)
    ClockReset, ///< the device clock jumped or restarted and the parser followed it
};
const char *toString(GapReason reason);

struct Sample
{
    double t = 0.0;                  ///< s, device clock (unwrapped), strictly increasing
    Vec3 e = Vec3::Zero();           ///< raw output, device units
    GapReason gap = GapReason::None; ///< a gap lies between the previous sample and this one
    /// Sensor temperature, °C; NaN when the stream carries none.
    double temp = std::numeric_limits<double>::quiet_NaN();
};

/// Everything the parser skips, by kind. Each skipped line or frame counts exactly once.
enum class ErrorKind : int {
    PartialFirstLine, ///< the first (possibly partial) line after opening or reconnecting
    Blank,            ///< empty line (or separators only)
    Banner,           ///< text without numbers: banners, label-only header lines
    Overlong,         ///< longer than maxLineBytes
    NonNumeric,       ///< a field that is neither a number nor an Arduino label
    NonFinite,        ///< NaN, Inf, out of double range, or a value beyond ±maxAbsValue
    TornLine,         ///< fewer fields than the locked column count (a line cut short)
    ColumnCount,      ///< more fields than locked, or a count the column map cannot use
    TimeBackwards,    ///< timestamp not after the previous sample's
    TimeJump,         ///< timestamp more than maxJumpS after the previous sample's
    BadFrame,         ///< binary frame with a wrong checksum
    Count
};
constexpr int kErrorKindCount = static_cast<int>(ErrorKind::Count);
/// Short lower-case name for messages and summaries, e.g. "torn line".
const char *toString(ErrorKind kind);

enum class WireFormat { Text, Binary };
enum class TimeUnit { Seconds, Milliseconds, Microseconds };
enum class Checksum { None, Sum8, Crc16Ccitt };
enum class ByteOrder { Little, Big };

/// Seconds per device time unit.
double secondsPerUnit(TimeUnit unit);
/// The unit a device identification's `columns` names for its time column: the first column
/// `t_s`, `t_ms` or `t_us` (device_line.h). False for any other (or none).
bool timeUnitOfColumns(const std::string &columns, TimeUnit &out);

struct ParserOptions
{
    WireFormat format = WireFormat::Text;

    // Text columns: indices among the numeric fields of a line.
    bool autoColumns = true; ///< 5: t ex ey ez temp_c; 4: t ex ey ez; 3: ex ey ez (no timestamp)
    int colT = 0;            ///< -1: no timestamp column (only when !autoColumns)
    int colEx = 1, colEy = 2, colEz = 3;
    int colTemp = -1; ///< temperature (°C) column, -1: none (only when !autoColumns)
    std::size_t maxLineBytes = 4096; ///< longer lines are skipped as Overlong
    /// Lines with an ex, ey or ez beyond ± this (no sensor produces it: a glitch, or fields that
    /// ran together) are skipped as NonFinite. Device time is not limited by it.
    double maxAbsValue = kMaxRawValue;
    bool skipFirstLine = true; ///< the first line after opening may be a fragment

    // Time (both formats).
    TimeUnit timeUnit = TimeUnit::Seconds;
    bool unwrap32 = true;       ///< unwrap 2^32-unit counter wraps (meaningful for ms / µs)
    double nominalRateHz = 0.0; ///< 0: estimated from the first timestamps; required without t
    double gapFactor = 1.5;     ///< dt > gapFactor × period is a gap
    double maxJumpS = 1.0;      ///< larger forward steps are suspect (at least 10 periods)

    // Binary frames.
    std::uint8_t sync0 = 0xA5, sync1 = 0x5A;
    ByteOrder byteOrder = ByteOrder::Little;
    bool binaryTimestamp = true;          ///< u32 device time after the three int16
    bool binaryTemperature = false;       ///< int16 temperature register after the time
    double binaryTempScale = 1.0 / 340.0; ///< °C per LSB of that register (MPU-6050)
    double binaryTempOffsetC = 36.53;     ///< °C at register value 0 (MPU-6050)
    Checksum checksum = Checksum::Crc16Ccitt;

    /// True if the stream carries device time (text: resolved after the column lock).
    bool hasTimeColumn() const
    {
        return format == WireFormat::Binary ? binaryTimestamp : colT >= 0;
    }
};

/// Counters for the status bar; rates per second are computed by the acquisition layer.
struct ParserHealth
{
    std::uint64_t bytes = 0;        ///< fed
    std::uint64_t lines = 0;        ///< text lines seen (including skipped ones)
    std::uint64_t frames = 0;       ///< binary frames with a valid checksum
    std::uint64_t samples = 0;      ///< accepted
    std::uint64_t gaps = 0;         ///< samples with a gap before them
    std::uint64_t clockResets = 0;  ///< device clock re-anchored
    std::uint64_t skippedBytes = 0; ///< binary: bytes dropped while hunting for a sync word
    std::array<std::uint64_t, kErrorKindCount> errors{};
    bool hostClock = false; ///< no device timestamps: t comes from the nominal rate
    double periodS = 0.0;   ///< nominal sample period in use, 0 until known
    int columns = 0;        ///< locked numeric field count (text), 0 until locked
    /// What AccelCal's firmware said in its `#accelcal-` lines (text mode; device_line.h). They
    /// are neither samples nor errors; the first line after opening is read when it is one.
    DeviceStatus device;

    std::uint64_t count(ErrorKind k) const { return errors[static_cast<std::size_t>(k)]; }
    std::uint64_t errorTotal() const;
    /// "3 torn line, 1 non-numeric" (kinds with a zero count omitted), "none" if clean.
    std::string errorSummary() const;
};

class StreamParser
{
public:
    explicit StreamParser(const ParserOptions &options = {});

    /// Parses `bytes` (any chunking; a line or frame may straddle calls) and appends the
    /// samples completed by them to `out`. Never throws; allocates only when `out` grows.
    void feed(std::string_view bytes, std::vector<Sample> &out);
    /// The same, with the host's arrival time of `bytes` (s, a steady clock). When the device
    /// clock restarts (a reset; a reconnect after which device time went back, or moved on by
    /// more than maxJumpS more or less than the host's) or jumps, output time then goes on by the
    /// host time that passed since the last sample, so the marked gap is as long as the outage.
    /// Without arrival times a reset goes on by one period and a jump is kept.
    void feed(std::string_view bytes, std::vector<Sample> &out, double hostTimeS);

    /// End of stream: an unterminated last line counts as torn; a sample held back while the
    /// column count was being locked is released.
    void finish(std::vector<Sample> &out);

    /// The stream was interrupted (port closed and reopened): drops partial input, treats the
    /// next line as a fragment again and marks a Reconnect gap before the next sample.
    void reconnect();

    const ParserHealth &health() const { return m_health; }
    const ParserOptions &options() const { return m_opt; }

private:
    static constexpr int kMaxFields = 16;
    struct Held
    {
        double v[kMaxFields];
        int n = 0;
        bool valid = false;
    };

    void feedText(const char *p, const char *end, std::vector<Sample> &out);
    void feedBinary(const char *p, const char *end, std::vector<Sample> &out);
    void endLine(const char *p, const char *end, std::vector<Sample> &out);
    void parseLine(const char *p, const char *end, std::vector<Sample> &out);
    bool startsDeviceLine(const char *p, const char *end) const;
    void readDeviceLine(std::string_view line);
    void acceptFields(const double *v, int n, std::vector<Sample> &out);
    void lockColumns(int n);
    bool countUsable(int n) const;
    void emitFields(const double *v, std::vector<Sample> &out);
    void emit(double rawT, bool hasT, const Vec3 &e, double tempC, std::vector<Sample> &out);
    bool placeInTime(double rawT, bool hasT, Sample &s);
    double unwrap(double rawT);
    void learnPeriod(double dt);
    void error(ErrorKind k) { ++m_health.errors[static_cast<std::size_t>(k)]; }

    ParserOptions m_opt;
    ParserHealth m_health;

    // Text line assembly.
    std::string m_carry; ///< a line straddling feed() calls (capacity maxLineBytes)
    bool m_overlong = false;
    bool m_lastWasCr = false;
    bool m_skipNext = true; ///< next line is a possible fragment
    Held m_held;            ///< first line of a not yet locked column count
    int m_lockedFields = 0;

    // Binary frame assembly.
    std::vector<std::uint8_t> m_bin;

    // Timeline.
    bool m_haveTime = false;
    bool m_reconnected = false;
    double m_lastRaw = 0.0;    ///< unwrapped raw device time of the last accepted sample
    double m_wrapOffset = 0.0; ///< raw units added by counter wraps
    double m_offsetS = 0.0;    ///< added after clock resets to keep t increasing
    double m_lastT = 0.0;
    double m_hostNow = std::numeric_limits<double>::quiet_NaN();  ///< arrival time of the bytes fed
    double m_lastHost = std::numeric_limits<double>::quiet_NaN(); ///< ...of the last sample
    bool m_haveCandidate = false;
    double m_candidateT = 0.0;
    std::uint64_t m_index = 0; ///< sample count, for host-clock-free time
    std::array<double, 15> m_dts{};
    int m_nDts = 0;
};

/// Bytes per binary frame for `options`.
std::size_t binaryFrameSize(const ParserOptions &options);

/// Encodes one binary frame into `out` (binaryFrameSize() bytes); for the simulator and tests.
/// `tempRaw` is written when options.binaryTemperature is set.
void encodeBinaryFrame(const ParserOptions &options, const std::int16_t e[3], std::uint32_t t,
                       std::uint8_t *out, std::int16_t tempRaw = 0);

/// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor).
std::uint16_t crc16Ccitt(const std::uint8_t *data, std::size_t n);

} // namespace accelcal::parse
