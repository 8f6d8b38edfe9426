#pragma once
/// \file samples_csv.h
/// Samples files (docs/formats.md): optional `#` comment lines, a header `t,ex,ey,ez`, then one
/// sample per line with t in seconds, strictly increasing. Also accepted: whitespace-separated
/// `t x y z` files without a header (as imu_tk and many loggers write them).
/// A torn last line (no newline, unparsable: the recorder was killed mid-write) is ignored with a
/// note; anything else malformed is refused with an InputError naming file, line and problem,
/// including NaN, infinities and any value (t too) beyond ±kMaxRawValue. A UTF-8 byte-order mark
/// at the start is skipped.

#include "core/base/input_error.h"
#include "core/io/device_line.h"
#include "core/io/samples.h"

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace accelcal {

struct CsvReadResult
{
    SampleSeries samples;
    std::vector<Diagnosis> notes; ///< non-fatal remarks (samples.*: torn last line, ...)
    bool headerless = false;      ///< the file had no `t,ex,ey,ez` header (whitespace import)
    /// The device's identification as `record` kept it (`# device part=...`, device_line.h):
    /// the last such comment; none if the file has none (or none that could be read: a note).
    std::optional<parse::DeviceIdentity> device;
};

/// The four column names of a file: {"t","ex","ey","ez"} for samples, {"t","fx","fy","fz"} for
/// table reference files (specific force, m/s², fixture frame). Same rules for both. Samples
/// files may have a fifth column `temp_c` (the sensor's temperature, °C, within
/// kMinTempC…kMaxTempC): named in the header, or as the fifth field of a headerless file. An
/// empty fifth field (`t,ex,ey,ez,`) is a sample without temperature (NaN).
struct CsvColumns
{
    const char *names[4];
    const char *optional = nullptr; ///< the optional fifth column, nullptr: none
};
constexpr CsvColumns kSampleColumns{{"t", "ex", "ey", "ez"}, "temp_c"};
constexpr CsvColumns kReferenceColumns{{"t", "fx", "fy", "fz"}, nullptr};
/// What `accelcal apply` writes: calibrated specific force (m/s², fixture frame), and temp_c.
constexpr CsvColumns kCalibratedColumns{{"t", "fx", "fy", "fz"}, "temp_c"};

/// The longest line a samples file may have, bytes (a samples line is under 200; comments are
/// longer). Longer lines, and NUL bytes, are refused at once: memory stays bounded whatever the
/// input (a device, /dev/zero, a binary file).
constexpr std::size_t kMaxLineBytes = 4096;

/// Parses a whole samples file held in memory. `name` is used in messages.
/// Throws InputError on malformed content.
CsvReadResult parseSamplesCsv(std::string_view text, const std::string &name,
                              const CsvColumns &columns = kSampleColumns);

/// Reads and parses a samples file. Throws InputError (also for unreadable files).
CsvReadResult readSamplesCsv(const std::string &path, const CsvColumns &columns = kSampleColumns);

/// The same rules and messages, in bounded memory: `onBlock` gets the samples in file order, at
/// most `blockSamples` at a time (with the gap markers among them), so memory does not grow
/// with the file. Returns the notes. An InputError may come after earlier blocks were handed on:
/// callers that write must not let a half result pass for a whole one.
std::vector<Diagnosis>
readSamplesCsvBlocks(const std::string &path, std::size_t blockSamples,
                     const std::function<void(const SampleSeries &)> &onBlock,
                     const CsvColumns &columns = kSampleColumns);

/// Writes `t,ex,ey,ez` (and `temp_c` when the series has temperatures) with full precision (17
/// significant digits for t, shortest round-trip for the values). Returns false with `error` set
/// if the file cannot be written.
bool writeSamplesCsv(const std::string &path, const SampleSeries &samples, std::string &error,
                     const std::vector<std::string> &comments = {});

/// Formats one sample line (no newline) exactly as writeSamplesCsv does.
std::string formatSampleLine(double t, const Vec3 &e);
/// The same with the fifth field `temp_c` (°C), empty when tempC is NaN.
std::string formatSampleLine(double t, const Vec3 &e, double tempC);

} // namespace accelcal
