#pragma once
/// \file device_line.h
/// The lines AccelCal's firmware (firmware/, docs/firmware.md) prints besides its samples, and
/// the `# device ...` comment a recording keeps of them. Qt-free.
///
///   #accelcal-id part=mpu6050 range_g=2 lsb_per_g=16384 odr_hz=100 filter=dlpf2_94hz fw=1.0.0
///                columns=t_us,ex,ey,ez,temp_c
///   #accelcal-error <one sentence: what the firmware found wrong, and what to check>
///   #accelcal-dropped total=N
///
/// The identification is space-separated key=value pairs after its tag. `part`, `lsb_per_g`
/// (counts per g, > 0) and `odr_hz` (Hz, > 0) are required; `range_g` (± full scale, g),
/// `filter`, `fw` and `columns` are optional; unknown keys are ignored (a later firmware may add
/// some), a repeated key is refused. A recording keeps it as `# device <the same pairs>`.

#include <cstdint>
#include <string>
#include <string_view>

namespace accelcal::parse {

/// What the device says it is.
struct DeviceIdentity
{
    std::string part;     ///< the part's name in AccelCal's catalogue, e.g. "mpu6050"
    double rangeG = 0.0;  ///< ± full scale, g (0: not stated)
    double lsbPerG = 0.0; ///< nominal sensitivity, counts per g
    double odrHz = 0.0;   ///< output data rate, Hz
    std::string filter;   ///< the part's filter setting as the firmware names it ("" if none)
    std::string firmware; ///< firmware version ("" if not stated)
    std::string columns;  ///< the sample line's columns, e.g. "t_us,ex,ey,ez,temp_c"

    /// The canonical key=value pairs, as the id line and a recording's `# device` comment hold
    /// them: "part=mpu6050 range_g=2 lsb_per_g=16384 odr_hz=100 filter=dlpf2_94hz fw=1.0.0 ...".
    std::string pairs() const;
    /// For people: "mpu6050, ±2 g, 16384 counts/g, 100 Hz, filter dlpf2_94hz, firmware 1.0.0".
    std::string describe() const;
    bool operator==(const DeviceIdentity &o) const;
    bool operator!=(const DeviceIdentity &o) const { return !(*this == o); }
};

/// Reads key=value pairs (the part after the tag, or after `# device`) into `out`. False with
/// `why` ("lsb_per_g: must be a number above 0, got 'abc'") if a required key is missing or a
/// value is not valid.
bool parseDevicePairs(std::string_view pairs, DeviceIdentity &out, std::string &why);

enum class DeviceLineKind {
    None,      ///< not a device line: the caller parses it as data
    Identity,  ///< `#accelcal-id` read into `identity`
    Error,     ///< `#accelcal-error`: `text` holds the sentence
    Dropped,   ///< `#accelcal-dropped`: `dropped` holds the total
    Malformed, ///< a device line that could not be read: `text` says why
};

struct DeviceLine
{
    DeviceLineKind kind = DeviceLineKind::None;
    DeviceIdentity identity;
    std::string text;
    std::uint64_t dropped = 0;
};

/// Longest error sentence kept, bytes; a longer one is cut (and marked with "...").
constexpr std::size_t kMaxDeviceTextBytes = 300;

/// True if `line` starts with the device lines' tag `#accelcal-`.
bool isDeviceLine(std::string_view line);
/// Reads one line (without its line end). Control characters in an error sentence become
/// spaces; it is cut at kMaxDeviceTextBytes.
DeviceLine parseDeviceLine(std::string_view line);

/// What the stream has said about its device so far (ParserHealth::device).
struct DeviceStatus
{
    bool identified = false;
    DeviceIdentity identity;                ///< the latest identification
    std::uint64_t identityLines = 0;        ///< identification lines read (one per device start)
    std::uint64_t errorLines = 0;           ///< error lines read
    std::uint64_t errorLinesAtIdentity = 0; ///< errorLines when the latest identification came
    std::string lastError;                  ///< the latest error sentence
    std::uint64_t droppedTotal = 0;         ///< the firmware's count of samples it could not send
    std::uint64_t malformedLines = 0;       ///< device lines that could not be read
    std::string lastMalformed;              ///< why the latest one could not
};

} // namespace accelcal::parse
