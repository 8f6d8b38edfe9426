#pragma once
/// \file source_worker.h
/// Internal to adapters/acquire: the part of a SampleSource that lives on its worker thread.
/// Every method runs on the worker thread (see the threading rule in sample_source.h).

#include "adapters/acquire/sample_source.h"

#include <QObject>

#include <chrono>
#include <memory>

class QTimer;

namespace accelcal::acquire {

class SourceWorker : public QObject
{
    Q_OBJECT
public:
    SourceWorker(SampleSource &source, Recorder *recorder);
    ~SourceWorker() override;

    /// Starts streaming (opens the port or file, starts timers).
    virtual void begin() = 0;
    /// Releases timers, ports and files; called before the thread quits.
    virtual void end() = 0;

protected:
    /// Hands a batch to the recorder, then to the ring; clears it.
    void deliver(std::vector<Sample> &batch);
    /// Publishes the counters; rates are updated once per second of host time.
    void publish(const parse::ParserHealth &parser);
    void setState(SourceState state, const QString &message = {});
    void reportFault(const QString &message);
    void flushRecorder(bool sync);
    /// After feeding a parser: what the device's own lines said since the last call. A new (or
    /// changed) identification goes into the recording as `# device <pairs>` and into a state
    /// message
    /// ("device: mpu6050, ±2 g, ..."); a new error sentence, or a device line that cannot be
    /// read, is reported as a fault once (the firmware repeats its error every few seconds).
    void noteDevice(const parse::DeviceStatus &device);
    std::size_t ringRoom() const;

    SampleSource &m_source;
    Recorder *m_recorder;
    SourceHealth m_health; ///< worker's copy, published as snapshots

private:
    std::chrono::steady_clock::time_point m_windowStart;
    std::uint64_t m_windowBytes = 0;
    std::uint64_t m_windowSamples = 0;
    bool m_windowStarted = false;
    std::uint64_t m_seenIdentities = 0;
    parse::DeviceIdentity m_announced;
    std::string m_lastDeviceError;
    std::string m_lastMalformed;
    std::uint64_t m_seenErrorLines = 0;
    std::uint64_t m_seenMalformedLines = 0;
};

/// A worker that drives itself from a periodic timer (replay, simulator).
class TimedWorker : public SourceWorker
{
    Q_OBJECT
public:
    TimedWorker(SampleSource &source, Recorder *recorder, int periodMs);
    ~TimedWorker() override;
    void begin() override;
    void end() override;

protected:
    /// First call on the worker thread; return false (after setState(Failed)) to give up.
    virtual bool prepare() = 0;
    /// Every timer period. Return false when the source has ended.
    virtual bool step() = 0;

private:
    std::unique_ptr<QTimer> m_timer;
    int m_periodMs;
};

} // namespace accelcal::acquire
