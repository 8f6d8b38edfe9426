#pragma once
/// \file recorder.h
/// Crash-safe samples CSV writer (docs/formats.md). `# comment` lines are written on open,
/// the header with the first sample: `t,ex,ey,ez,temp_c` when it carries a temperature (then a
/// later sample without one gets an empty temp_c field), else `t,ex,ey,ez` (later temperatures
/// are not recorded), or on close if none came. Every sample becomes one line as writeSamplesCsv()
/// would write it; a gap before a sample becomes the comment line `# gap after t=<seconds>
/// <reason>` (which readSamplesCsv() parses into SampleSeries::gaps). Buffered lines reach the
/// kernel at the first append() or flushIfDue() once flushInterval (default 0.25 s) has passed
/// since the last write, and whenever the buffer reaches kFlushBytes; the source workers call
/// flushIfDue() periodically (the serial one every 100 ms), so a kill -9 loses about the last
/// interval. sync() also fsyncs them to the disk and is meant for every completed trial. Lines are
/// only ever written whole, so the file is readable at any moment except possibly for a torn last
/// line, which the reader ignores with a note. The interval is measured on an injectable clock
/// (setClock; std::chrono::steady_clock by default), so the policy can be checked without waiting.
/// Thread-safe: the worker appends while the owner calls sync(). Plain POSIX I/O, no Qt.

#include "core/parse/stream_parser.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace accelcal::acquire {

class Recorder
{
public:
    /// Buffered bytes that are written at once, whether the interval has passed or not.
    static constexpr std::size_t kFlushBytes = 192 * 1024;
    using Clock = std::function<std::chrono::steady_clock::time_point()>;

    Recorder() = default;
    ~Recorder();
    Recorder(const Recorder &) = delete;
    Recorder &operator=(const Recorder &) = delete;

    /// Creates (truncates) `path` and writes `# comment` lines and the header. `mode` ≥ 0: the
    /// file gets these permission bits (those of the recording it will replace); else 0644 less
    /// the umask. Returns false with `error` ("path: what") if it cannot.
    bool open(const std::string &path, std::string &error,
              const std::vector<std::string> &comments = {}, int mode = -1);
    bool isOpen() const;
    /// Renames the open file to `path` (in the same folder rename() is atomic); appending goes
    /// on into the same file. `record` writes beside its output and moves the file into place
    /// once the first sample is in, so a failed start never replaces an earlier recording.
    /// False with `error` ("path: what") if it cannot.
    bool moveTo(const std::string &path, std::string &error);

    /// Appends samples (strictly increasing t, as the parser delivers them); writes a gap marker
    /// before each sample with a gap reason. Flushes when due.
    void append(const parse::Sample *samples, std::size_t n);
    /// Appends the comment line `# text` in its place among the samples (line ends in `text`
    /// become spaces), e.g. the device's identification (`# device part=...`, device_line.h).
    void appendComment(const std::string &text);
    /// Writes buffered lines if the flush interval has passed since the last write.
    void flushIfDue();
    /// Writes buffered lines now. False once a write has failed (see errorText()).
    bool flush();
    /// flush() and fsync(): call at every completed trial. False on failure.
    bool sync();
    /// sync() and close. Safe to call twice.
    void close();

    /// Resuming a session after a restart: the device clock may have restarted, yet t must keep
    /// increasing within the file. From now on, if the next appended sample is not later than
    /// the last one written, it and every later sample are shifted by the same offset so that
    /// they start one second after it, behind a `clock-reset` gap marker. Call after the
    /// previous run's samples have been appended.
    void beginContinuation();
    /// The shift applied to samples since beginContinuation(), s (0 until decided or if none).
    double timeOffset() const;

    void setFlushInterval(double seconds); ///< clamped to [0, 0.5]
    /// The clock the flush interval is measured on; the interval starts again from its now().
    /// Empty: std::chrono::steady_clock. Tests inject one to check the policy deterministically.
    void setClock(Clock clock);
    bool failed() const;
    std::string errorText() const;
    std::uint64_t samplesWritten() const;
    std::uint64_t gapsWritten() const;
    const std::string &path() const { return m_path; }

private:
    bool flushLocked();
    std::chrono::steady_clock::time_point nowLocked() const;
    void appendLine(const parse::Sample &s);
    void appendGap(const parse::Sample &s);
    void appendHeader(bool temperature);

    mutable std::mutex m_mutex;
    std::string m_path;
    int m_fd = -1;
    std::string m_buf;
    std::string m_error;
    std::chrono::steady_clock::time_point m_lastFlush;
    std::chrono::steady_clock::duration m_interval = std::chrono::milliseconds(250);
    Clock m_clock;
    std::uint64_t m_samples = 0;
    std::uint64_t m_gaps = 0;
    bool m_haveLast = false;
    bool m_headerWritten = false;
    bool m_temperature = false; ///< the header has temp_c
    double m_lastT = 0.0;
    bool m_continuationPending = false;
    double m_offset = 0.0;
};

} // namespace accelcal::acquire
