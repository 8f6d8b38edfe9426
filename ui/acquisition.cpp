#include "ui/acquisition.h"

#include "adapters/acquire/recorder.h"
#include "adapters/acquire/sim_source.h"

namespace accelcal::ui {

Acquisition::Acquisition(QObject *parent) : QObject(parent)
{
    m_timer.setInterval(33);
    connect(&m_timer, &QTimer::timeout, this, &Acquisition::poll);
    m_batch.reserve(1u << 16);
}

Acquisition::~Acquisition()
{
    disconnectSource();
}

void Acquisition::connectSource(std::unique_ptr<acquire::SampleSource> source)
{
    disconnectSource();
    m_source = std::move(source);
    m_seenIdentities = 0;
    if (!m_source)
        return;
    connect(m_source.get(), &acquire::SampleSource::stateChanged, this, &Acquisition::stateChanged);
    connect(m_source.get(), &acquire::SampleSource::faultReported, this,
            &Acquisition::faultReported);
    attach();
    m_timer.start();
    Q_EMIT sourceChanged();
}

void Acquisition::attach()
{
    m_source->setRecorder(m_recorder);
    m_source->start();
}

void Acquisition::disconnectSource()
{
    if (!m_source)
        return;
    m_timer.stop();
    m_source->stop();
    poll();
    m_source.reset();
    Q_EMIT sourceChanged();
}

acquire::SimSource *Acquisition::simulator() const
{
    return qobject_cast<acquire::SimSource *>(m_source.get());
}

void Acquisition::setRecorder(acquire::Recorder *recorder)
{
    if (recorder == m_recorder)
        return;
    m_recorder = recorder;
    if (!m_source)
        return;
    m_source->stop();
    poll();
    attach();
}

acquire::SourceHealth Acquisition::health() const
{
    return m_source ? m_source->health() : acquire::SourceHealth{};
}

std::optional<parse::DeviceIdentity> Acquisition::device() const
{
    const acquire::SourceHealth h = health();
    if (!h.parser.device.identified)
        return std::nullopt;
    return h.parser.device.identity;
}

void Acquisition::poll()
{
    if (!m_source)
        return;
    if (const std::uint64_t ids = m_source->health().parser.device.identityLines;
        ids != m_seenIdentities) {
        m_seenIdentities = ids;
        if (ids > 0)
            Q_EMIT deviceIdentified();
    }
    m_batch.clear();
    m_source->pull(m_batch);
    if (m_batch.empty())
        return;
    // Samples reach the recorder before the ring, so its clock offset is already decided.
    const double offset = m_recorder ? m_recorder->timeOffset() : 0.0;
    for (const acquire::Sample &s : m_batch) {
        const double t = s.t + offset;
        if (s.gap != parse::GapReason::None && !m_history.empty())
            m_gaps.push_back(m_history.lastT());
        m_history.append(t, s.e, s.temp);
    }
    m_still.update(m_history);
    Q_EMIT samplesArrived();
}

} // namespace accelcal::ui
