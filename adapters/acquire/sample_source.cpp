#include "adapters/acquire/sample_source.h"

#include "adapters/acquire/recorder.h"
#include "adapters/acquire/source_worker.h"

#include <QMetaObject>
#include <QThread>
#include <QTimer>

#include <algorithm>

namespace accelcal::acquire {

QString toString(SourceState state)
{
    switch (state) {
    case SourceState::Stopped:
        return QObject::tr("stopped");
    case SourceState::Connecting:
        return QObject::tr("connecting");
    case SourceState::Streaming:
        return QObject::tr("streaming");
    case SourceState::Reconnecting:
        return QObject::tr("reconnecting");
    case SourceState::Finished:
        return QObject::tr("finished");
    case SourceState::Failed:
        return QObject::tr("failed");
    }
    return QString();
}

// ---- SampleRing ---------------------------------------------------------------------------

SampleRing::SampleRing(std::size_t capacity) : m_buf(std::max<std::size_t>(capacity, 1)) {}

std::size_t SampleRing::push(const Sample *samples, std::size_t n)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    const std::size_t cap = m_buf.size();
    const std::size_t take = std::min(n, cap - m_count);
    std::size_t tail = (m_head + m_count) % cap;
    for (std::size_t i = 0; i < take; ++i) {
        m_buf[tail] = samples[i];
        tail = tail + 1 == cap ? 0 : tail + 1;
    }
    m_count += take;
    return take;
}

std::size_t SampleRing::pop(std::vector<Sample> &out, std::size_t max)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    const std::size_t cap = m_buf.size();
    const std::size_t take = std::min(max, m_count);
    for (std::size_t i = 0; i < take; ++i) {
        out.push_back(m_buf[m_head]);
        m_head = m_head + 1 == cap ? 0 : m_head + 1;
    }
    m_count -= take;
    return take;
}

std::size_t SampleRing::size() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_count;
}

// ---- SampleSource -------------------------------------------------------------------------

SampleSource::SampleSource(std::size_t ringCapacity, QObject *parent)
    : QObject(parent), m_ring(ringCapacity)
{
    qRegisterMetaType<accelcal::acquire::SourceState>();
}

SampleSource::~SampleSource()
{
    stop();
}

void SampleSource::start()
{
    if (m_thread)
        return;
    {
        std::lock_guard<std::mutex> lock(m_healthMutex);
        m_health = SourceHealth{};
        m_health.state = SourceState::Connecting;
    }
    m_worker = makeWorker();
    m_thread = new QThread;
    m_thread->setObjectName(QStringLiteral("accelcal-acquire"));
    m_worker->moveToThread(m_thread);
    SourceWorker *worker = m_worker.get();
    connect(m_thread, &QThread::started, worker, [worker] { worker->begin(); });
    m_thread->start();
}

void SampleSource::stop()
{
    if (!m_thread)
        return;
    SourceWorker *worker = m_worker.get();
    QMetaObject::invokeMethod(
        worker, [worker] { worker->end(); }, Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    m_worker.reset();
    if (m_recorder)
        m_recorder->sync();
    std::lock_guard<std::mutex> lock(m_healthMutex);
    if (m_health.state != SourceState::Failed && m_health.state != SourceState::Finished)
        m_health.state = SourceState::Stopped;
}

bool SampleSource::isRunning() const
{
    return m_thread != nullptr;
}

std::size_t SampleSource::pull(std::vector<Sample> &out, std::size_t max)
{
    return m_ring.pop(out, max);
}

SourceHealth SampleSource::health() const
{
    std::lock_guard<std::mutex> lock(m_healthMutex);
    return m_health;
}

SourceState SampleSource::state() const
{
    std::lock_guard<std::mutex> lock(m_healthMutex);
    return m_health.state;
}

void SampleSource::setRecorder(Recorder *recorder)
{
    m_recorder = recorder;
}

void SampleSource::deliver(const std::vector<Sample> &batch)
{
    const std::size_t pushed = m_ring.push(batch.data(), batch.size());
    if (pushed < batch.size()) {
        std::lock_guard<std::mutex> lock(m_healthMutex);
        m_health.ringDropped += batch.size() - pushed;
    }
}

void SampleSource::publishHealth(const SourceHealth &h)
{
    std::lock_guard<std::mutex> lock(m_healthMutex);
    const std::uint64_t dropped = m_health.ringDropped;
    const SourceState state = m_health.state;
    m_health = h;
    m_health.ringDropped = dropped;
    m_health.state = state;
}

std::uint64_t refusedSampleLines(const parse::ParserHealth &h)
{
    using K = parse::ErrorKind;
    std::uint64_t n = 0;
    for (K k : {K::TornLine, K::ColumnCount, K::NonNumeric, K::NonFinite, K::TimeBackwards,
                K::TimeJump, K::BadFrame})
        n += h.count(k);
    return n;
}

std::uint64_t refusedTimeLines(const parse::ParserHealth &h)
{
    return h.count(parse::ErrorKind::TimeJump) + h.count(parse::ErrorKind::TimeBackwards);
}

bool keepsTooFewSamples(const parse::ParserHealth &h, std::uint64_t minimum)
{
    const std::uint64_t delivered = h.samples + refusedSampleLines(h);
    return delivered >= minimum && 2 * h.samples < delivered;
}

void SampleSource::publishState(SourceState s, const QString &message)
{
    {
        std::lock_guard<std::mutex> lock(m_healthMutex);
        m_health.state = s;
    }
    Q_EMIT stateChanged(s, message);
    if (s == SourceState::Finished || s == SourceState::Failed)
        Q_EMIT finished();
}

void SampleSource::publishFault(const QString &message)
{
    Q_EMIT faultReported(message);
}

// ---- SourceWorker -------------------------------------------------------------------------

SourceWorker::SourceWorker(SampleSource &source, Recorder *recorder)
    : m_source(source), m_recorder(recorder)
{
}

SourceWorker::~SourceWorker() = default;

void SourceWorker::deliver(std::vector<Sample> &batch)
{
    if (batch.empty())
        return;
    if (m_recorder)
        m_recorder->append(batch.data(), batch.size());
    m_health.lastT = batch.back().t;
    m_source.deliver(batch);
    batch.clear();
}

void SourceWorker::publish(const parse::ParserHealth &parser)
{
    const auto now = std::chrono::steady_clock::now();
    if (!m_windowStarted) {
        m_windowStarted = true;
        m_windowStart = now;
        m_windowBytes = parser.bytes;
        m_windowSamples = parser.samples;
    }
    const double span = std::chrono::duration<double>(now - m_windowStart).count();
    if (span >= 1.0) {
        m_health.bytesPerSecond = static_cast<double>(parser.bytes - m_windowBytes) / span;
        m_health.samplesPerSecond = static_cast<double>(parser.samples - m_windowSamples) / span;
        m_health.nearLinkLimit = m_health.linkBytesPerSecond > 0.0 &&
                                 m_health.bytesPerSecond > 0.9 * m_health.linkBytesPerSecond;
        m_windowStart = now;
        m_windowBytes = parser.bytes;
        m_windowSamples = parser.samples;
    }
    m_health.parser = parser;
    m_source.publishHealth(m_health);
}

void SourceWorker::setState(SourceState state, const QString &message)
{
    m_health.state = state;
    m_source.publishState(state, message);
}

void SourceWorker::reportFault(const QString &message)
{
    m_source.publishFault(message);
}

void SourceWorker::flushRecorder(bool sync)
{
    if (!m_recorder)
        return;
    if (sync)
        m_recorder->sync();
    else
        m_recorder->flushIfDue();
}

void SourceWorker::noteDevice(const parse::DeviceStatus &device)
{
    // Error lines are new by count (a parser that reads again what another read, as after the
    // clock unit's detection, says nothing twice) and reported when their sentence differs from
    // the last reported. They are judged before an identification read in the same chunk: the
    // errors a firmware repeats until its part answers come before its start line, and are said
    // once however the reads split them.
    const bool newErrors = device.errorLines > m_seenErrorLines;
    // Announced when it is new or differs from the last one (a firmware may repeat its line for
    // a port opened after its start; a restarted device announces itself the same).
    const bool newIdentity = device.identityLines > m_seenIdentities &&
                             (m_seenIdentities == 0 || device.identity != m_announced);
    // A device that recovered and fails again says so again: an error read after a new
    // identification is said even when its sentence is the last one said.
    const bool errorSinceIdentity = device.errorLines > device.errorLinesAtIdentity;
    if (newErrors &&
        (device.lastError != m_lastDeviceError || (newIdentity && errorSinceIdentity))) {
        m_lastDeviceError = device.lastError;
        reportFault(tr("the device says: %1").arg(QString::fromStdString(device.lastError)));
    }
    m_seenErrorLines = std::max(m_seenErrorLines, device.errorLines);
    if (newIdentity) {
        m_announced = device.identity;
        if (m_recorder)
            m_recorder->appendComment("device " + device.identity.pairs());
        setState(m_health.state,
                 tr("device: %1").arg(QString::fromStdString(device.identity.describe())));
        // The memory keeps only an error read after this identification.
        m_lastDeviceError = errorSinceIdentity ? device.lastError : std::string();
    }
    m_seenIdentities = std::max(m_seenIdentities, device.identityLines);
    if (device.malformedLines > m_seenMalformedLines && device.lastMalformed != m_lastMalformed) {
        m_lastMalformed = device.lastMalformed;
        reportFault(tr("a line from the device could not be read: %1")
                        .arg(QString::fromStdString(device.lastMalformed)));
    }
    m_seenMalformedLines = std::max(m_seenMalformedLines, device.malformedLines);
}

std::size_t SourceWorker::ringRoom() const
{
    return m_source.m_ring.capacity() - m_source.m_ring.size();
}

// ---- TimedWorker --------------------------------------------------------------------------

TimedWorker::TimedWorker(SampleSource &source, Recorder *recorder, int periodMs)
    : SourceWorker(source, recorder), m_periodMs(periodMs)
{
}

TimedWorker::~TimedWorker() = default;

void TimedWorker::begin()
{
    setState(SourceState::Connecting);
    if (!prepare())
        return;
    setState(SourceState::Streaming);
    m_timer = std::make_unique<QTimer>();
    m_timer->setTimerType(Qt::PreciseTimer);
    m_timer->setInterval(m_periodMs);
    connect(m_timer.get(), &QTimer::timeout, this, [this] {
        if (step())
            return;
        m_timer->stop();
        flushRecorder(true);
        setState(SourceState::Finished);
    });
    m_timer->start();
}

void TimedWorker::end()
{
    m_timer.reset();
    flushRecorder(true);
}

} // namespace accelcal::acquire
