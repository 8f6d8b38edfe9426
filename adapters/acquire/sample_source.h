#pragma once
/// \file sample_source.h
/// Live sample sources: one SampleSource abstraction, usable from the GUI and from the
/// command line without Widgets, with a serial, a file-replay and (sim_source.h) a simulator
/// implementation.
///
/// Threading rule (the one rule every consumer must follow):
///  - A SampleSource object lives in its owner thread (the GUI thread or the CLI main thread).
///    start(), stop(), pull(), health(), state() and the destructor are called from there only.
///  - Reading and parsing run on a worker thread that the source owns (started by start(),
///    joined by stop()). The worker pushes samples into a bounded ring (capacity fixed at
///    construction); the owner pulls them with pull(), at any pace (the GUI at <= 30 Hz).
///    The worker never blocks on the ring: when it is full, samples are dropped for the *live
///    view only* and counted in SourceHealth::ringDropped. Replay without real-time pacing is
///    the exception: it waits for room, since a file has no deadline.
///  - A Recorder attached with setRecorder() is written on the worker thread, before the ring,
///    so the recording never depends on anyone pulling (pausing the live view loses nothing).
///  - Signals are emitted from the worker thread; with the default (auto) connection they run
///    queued in the receiver's thread. stateChanged() and faultReported() fire once per change,
///    never in floods.

#include "core/parse/stream_parser.h"

#include <QObject>
#include <QSerialPort>
#include <QString>

#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

class QThread;

namespace accelcal::acquire {

using parse::Sample;
class Recorder;
class SourceWorker;

enum class SourceState {
    Stopped,      ///< not started, or stop() was called
    Connecting,   ///< opening the port or file
    Streaming,    ///< samples are arriving
    Reconnecting, ///< the port faulted; it is closed and reopened every retry interval
    Finished,     ///< end of a finite source (replay reached the end of the file)
    Failed,       ///< could not start (message says why); the worker has stopped
};
QString toString(SourceState state);

/// What the status bar shows. Rates are over the last whole second of host time.
struct SourceHealth
{
    parse::ParserHealth parser;
    SourceState state = SourceState::Stopped;
    double samplesPerSecond = 0.0;
    double bytesPerSecond = 0.0;
    double linkBytesPerSecond = 0.0; ///< serial: baud / bits per character; 0 if unlimited
    bool nearLinkLimit = false;      ///< bytesPerSecond above 90 % of linkBytesPerSecond
    std::uint64_t ringDropped = 0;   ///< live-view samples dropped because nobody pulled
    std::uint64_t faults = 0;        ///< port faults (each reported once)
    std::uint64_t reconnects = 0;    ///< successful reopenings after a fault
    double lastT = 0.0;              ///< device time of the newest sample, s
    /// Serial: device clock ticks per second of arrival time, measured over the first samples
    /// (parse::ClockUnitProbe); 0 until measured or without device timestamps.
    double clockTicksPerSecond = 0.0;
    parse::TimeUnit timeUnit = parse::TimeUnit::Seconds; ///< the unit in use
    bool timeUnitDetected = false; ///< timeUnit was detected (SerialSettings::detectTimeUnit)
    bool timeUnitPlausible = true; ///< the measured rate is near one of s, ms, µs
};

/// Lines or frames that looked like samples but were refused: torn, wrong column count,
/// non-numeric, non-finite, time backwards or jumping, bad checksum. Banners, blank lines and
/// the first fragment after opening do not count.
std::uint64_t refusedSampleLines(const parse::ParserHealth &h);
/// Time backwards or jumping, of those.
std::uint64_t refusedTimeLines(const parse::ParserHealth &h);
/// Fewer than half of what the link delivered as samples was kept (once `minimum` arrived).
bool keepsTooFewSamples(const parse::ParserHealth &h, std::uint64_t minimum = 20);

/// Bounded multi-sample FIFO between one producer (worker) and one consumer (owner). Mutex
/// based: both sides move whole batches, so the lock is taken once per batch, not per sample.
class SampleRing
{
public:
    explicit SampleRing(std::size_t capacity);
    /// Appends as many of `n` samples as fit; returns how many (the rest are the caller's).
    std::size_t push(const Sample *samples, std::size_t n);
    /// Moves up to `max` oldest samples to the end of `out`; returns how many.
    std::size_t pop(std::vector<Sample> &out, std::size_t max);
    std::size_t size() const;
    std::size_t capacity() const { return m_buf.size(); }

private:
    mutable std::mutex m_mutex;
    std::vector<Sample> m_buf;
    std::size_t m_head = 0; ///< index of the oldest sample
    std::size_t m_count = 0;
};

class SampleSource : public QObject
{
    Q_OBJECT
public:
    static constexpr std::size_t kDefaultRingCapacity = 1u << 17; ///< > 2 min at 1 kHz

    ~SampleSource() override;

    /// Starts the worker thread. No-op if already running.
    void start();
    /// Stops and joins the worker (flushing an attached recorder). Safe to call twice.
    void stop();
    bool isRunning() const;

    /// Moves up to `max` buffered samples (oldest first) to the end of `out`; returns how many.
    std::size_t pull(std::vector<Sample> &out,
                     std::size_t max = std::numeric_limits<std::size_t>::max());

    /// A consistent snapshot of the counters, callable at any time.
    SourceHealth health() const;
    SourceState state() const;

    /// The recorder the worker writes every accepted sample to (with gap markers). Call before
    /// start(); the recorder must outlive stop(). nullptr detaches.
    void setRecorder(Recorder *recorder);

    /// One line for the user, e.g. "serial /dev/ttyUSB0 at 115200 baud".
    virtual QString describe() const = 0;

Q_SIGNALS:
    void stateChanged(accelcal::acquire::SourceState state, const QString &message);
    /// A port fault or open failure, once per outage, in words the user can act on.
    void faultReported(const QString &message);
    /// The worker has ended by itself (Finished or Failed); stop() is still needed to join it.
    void finished();

protected:
    explicit SampleSource(std::size_t ringCapacity, QObject *parent);
    /// Creates the worker; called from start() in the owner thread, then moved to the thread.
    virtual std::unique_ptr<SourceWorker> makeWorker() = 0;
    Recorder *recorder() const { return m_recorder; }
    SourceWorker *worker() const { return m_worker.get(); }

private:
    friend class SourceWorker;
    // Called by the worker (worker thread).
    void deliver(const std::vector<Sample> &batch);
    void publishHealth(const SourceHealth &h);
    void publishState(SourceState s, const QString &message);
    void publishFault(const QString &message);

    SampleRing m_ring;
    Recorder *m_recorder = nullptr;
    QThread *m_thread = nullptr;
    std::unique_ptr<SourceWorker> m_worker;
    mutable std::mutex m_healthMutex;
    SourceHealth m_health;
};

// ---------------------------------------------------------------------------------------------
// Serial

/// A port the system lists. Ptys and symlinks are never listed: type their path instead.
struct PortInfo
{
    QString name;        ///< e.g. "ttyUSB0"
    QString path;        ///< e.g. "/dev/ttyUSB0"
    QString description; ///< e.g. "CP2102 USB to UART Bridge Controller"
    QString manufacturer;
    QString serialNumber;
    bool hasVidPid = false;
    quint16 vid = 0, pid = 0;
    /// "ttyUSB0 — CP2102 USB to UART Bridge Controller [10c4:ea60]"
    QString label() const;
};
std::vector<PortInfo> availablePorts();

/// Standard rates for a combo box; any other positive rate is accepted too (custom baud).
std::vector<qint32> standardBaudRates();

enum class LineSignal { Leave, On, Off };

struct SerialSettings
{
    QString port; ///< a listed name ("ttyUSB0") or any path ("/dev/pts/3", a symlink)
    qint32 baud = 115200;
    QSerialPort::DataBits dataBits = QSerialPort::Data8;
    QSerialPort::Parity parity = QSerialPort::NoParity;
    QSerialPort::StopBits stopBits = QSerialPort::OneStop;
    LineSignal dtr = LineSignal::On; ///< failure to set (ptys: ENOTTY) is not an error
    LineSignal rts = LineSignal::Leave;
    int retryIntervalMs = 1000; ///< reopen period after a fault
    /// Detect the timestamp unit (s, ms, µs) from the first samples against their arrival
    /// rate, instead of parser.timeUnit. Samples arriving meanwhile (≈ 0.5 s) are held back,
    /// then parsed with the detected unit: none is lost.
    bool detectTimeUnit = false;
    parse::ParserOptions parser;

    /// Bits on the wire per character: start + data + parity + stop.
    double bitsPerCharacter() const;
};

/// The user-facing text for a failed open: names the path and, for permission denied, how to
/// fix it (membership of the `dialout` group).
QString openFailureMessage(const QString &path, QSerialPort::SerialPortError error,
                           const QString &systemText);

class SerialSource : public SampleSource
{
    Q_OBJECT
public:
    explicit SerialSource(const SerialSettings &settings, QObject *parent = nullptr,
                          std::size_t ringCapacity = kDefaultRingCapacity);
    ~SerialSource() override;
    const SerialSettings &settings() const { return m_settings; }
    QString describe() const override;
    /// Writes `bytes` to the device (e.g. commands for `accelcal sim-device`), on the worker
    /// thread; dropped while the port is closed. Owner thread only, while running.
    void sendToDevice(const QByteArray &bytes);

protected:
    std::unique_ptr<SourceWorker> makeWorker() override;

private:
    SerialSettings m_settings;
};

// ---------------------------------------------------------------------------------------------
// Replay

struct ReplaySettings
{
    QString path;       ///< a samples CSV (docs/formats.md)
    double speed = 1.0; ///< real time × speed; 0 = as fast as the consumer takes them
};

class ReplaySource : public SampleSource
{
    Q_OBJECT
public:
    explicit ReplaySource(const ReplaySettings &settings, QObject *parent = nullptr,
                          std::size_t ringCapacity = kDefaultRingCapacity);
    ~ReplaySource() override;
    const ReplaySettings &settings() const { return m_settings; }
    QString describe() const override;

protected:
    std::unique_ptr<SourceWorker> makeWorker() override;

private:
    ReplaySettings m_settings;
};

} // namespace accelcal::acquire
