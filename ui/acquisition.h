#pragma once
/// \file acquisition.h
/// The GUI side of acquisition: owns the current SampleSource, pulls it on a ~30 Hz timer into
/// the SampleHistory (whatever the live chart does: pausing the chart never stops this), keeps
/// the stillness indicator current, and passes the source's state and faults on. A Recorder can
/// be attached; the source is restarted for that (SampleSource takes it before start()).
/// GUI thread only.

#include "adapters/acquire/sample_source.h"
#include "core/signal/sample_history.h"
#include "core/signal/stillness.h"

#include <QObject>
#include <QTimer>

#include <memory>
#include <optional>

namespace accelcal::acquire {
class Recorder;
class SimSource;
} // namespace accelcal::acquire

namespace accelcal::ui {

class Acquisition : public QObject
{
    Q_OBJECT
public:
    explicit Acquisition(QObject *parent = nullptr);
    ~Acquisition() override;

    /// Replaces the current source (stopping it) and starts `source`.
    void connectSource(std::unique_ptr<acquire::SampleSource> source);
    void disconnectSource();
    acquire::SampleSource *source() const { return m_source.get(); }
    /// The source as a simulator, or nullptr.
    acquire::SimSource *simulator() const;
    bool isConnected() const { return m_source != nullptr; }

    /// Attaches (or with nullptr detaches) the recorder; restarts a running source so that its
    /// worker writes to it. The recorder must outlive the attachment.
    void setRecorder(acquire::Recorder *recorder);
    acquire::Recorder *recorder() const { return m_recorder; }

    SampleHistory &history() { return m_history; }
    const SampleHistory &history() const { return m_history; }
    const StillnessDetector &stillness() const { return m_still; }
    /// Device time of the newest sample on the recording's clock (s).
    double now() const { return m_history.lastT(); }
    /// Device times (recording clock) of gaps seen since the source was connected.
    const std::vector<double> &gapTimes() const { return m_gaps; }
    acquire::SourceHealth health() const;
    /// What the device said it is (its firmware's identification line); none until it has.
    std::optional<parse::DeviceIdentity> device() const;

    /// Pulls now (the timer does this every 33 ms); for tests that want no wait.
    void poll();

Q_SIGNALS:
    void samplesArrived();
    void sourceChanged();
    void stateChanged(accelcal::acquire::SourceState state, const QString &message);
    void faultReported(const QString &message);
    /// The device identified itself (again, after a restart): device() holds what it said.
    void deviceIdentified();

private:
    void attach();

    std::unique_ptr<acquire::SampleSource> m_source;
    acquire::Recorder *m_recorder = nullptr;
    SampleHistory m_history;
    StillnessDetector m_still;
    QTimer m_timer;
    std::vector<acquire::Sample> m_batch;
    std::vector<double> m_gaps;
    std::uint64_t m_seenIdentities = 0;
};

} // namespace accelcal::ui
