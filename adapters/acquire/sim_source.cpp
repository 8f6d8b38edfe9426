#include "adapters/acquire/sim_source.h"

#include "adapters/acquire/source_worker.h"

#include <algorithm>

namespace accelcal::acquire {

/// Runs on the worker thread; owns nothing but the scratch buffers (the bench is the source's).
class SimWorker final : public TimedWorker
{
public:
    SimWorker(SimSource &source, Recorder *recorder)
        : TimedWorker(source, recorder, 5), m_sim(source)
    {
    }

protected:
    bool prepare() override
    {
        if (!m_sim.m_hostClock.isValid())
            m_sim.m_hostClock.start();
        m_parser.periodS = 1.0 / m_sim.m_settings.rateHz;
        m_sim.m_bench->generate(deviceNow(), m_scratch); // the device ran on while stopped
        m_scratch = SampleSeries{};
        m_gapNext = m_health.parser.samples > 0;
        return true;
    }

    bool step() override
    {
        for (const SimSource::Command &c : m_sim.takeCommands())
            apply(c);
        const double now = deviceNow();
        sim::Bench &bench = *m_sim.m_bench;
        bench.generate(now, m_scratch);
        if (m_unpluggedUntil > 0.0) {
            m_scratch = SampleSeries{};
            if (now < m_unpluggedUntil)
                return true;
            m_unpluggedUntil = 0.0;
            m_gapNext = true;
            setState(SourceState::Streaming, SimSource::tr("simulated sensor plugged in again"));
        }
        for (std::size_t i = 0; i < m_scratch.size(); ++i) {
            Sample s;
            s.t = m_scratch.t[i];
            s.e = m_scratch.e[i];
            if (m_scratch.hasTemperature())
                s.temp = m_scratch.temp[i];
            if (m_gapNext) {
                s.gap = parse::GapReason::Reconnect;
                ++m_parser.gaps;
                m_gapNext = false;
            }
            m_batch.push_back(s);
        }
        m_parser.samples += m_scratch.size();
        m_scratch.clear();
        deliver(m_batch);
        flushRecorder(false);
        publish(m_parser);
        if (m_slideRunning && !bench.moving()) {
            m_slideRunning = false;
            m_sim.reportSlide(bench.lastCaliperMm());
        }
        return true;
    }

private:
    double deviceNow() const
    {
        return m_sim.m_settings.startTimeS + static_cast<double>(m_sim.m_hostClock.nsecsElapsed()) *
                                                 1e-9 * m_sim.m_settings.speed;
    }

    void apply(const SimSource::Command &c)
    {
        sim::Bench &bench = *m_sim.m_bench;
        switch (c.kind) {
        case SimSource::Command::Kind::Pose:
            bench.setPose(c.R);
            m_sim.m_lastPoseT.store(bench.now());
            ++m_sim.m_posesApplied;
            break;
        case SimSource::Command::Kind::Slide:
            if (!bench.moving()) {
                bench.startSlide(m_sim.m_settings.op, c.a,
                                 c.b > 0.0 ? c.b : m_sim.m_settings.slideDurationS);
                m_slideRunning = true;
            }
            break;
        case SimSource::Command::Kind::Unplug:
            if (m_unpluggedUntil <= 0.0) {
                m_unpluggedUntil = deviceNow() + c.a;
                ++m_health.faults;
                reportFault(SimSource::tr("simulated sensor unplugged: no data for %1 s")
                                .arg(c.a, 0, 'f', 1));
                setState(SourceState::Reconnecting,
                         SimSource::tr("waiting for the simulated sensor"));
            }
            break;
        }
    }

    SimSource &m_sim;
    parse::ParserHealth m_parser;
    SampleSeries m_scratch;
    std::vector<Sample> m_batch;
    double m_unpluggedUntil = 0.0;
    bool m_gapNext = false;
    bool m_slideRunning = false;
};

SimSource::SimSource(const SimSourceSettings &settings, QObject *parent, std::size_t ringCapacity)
    : SampleSource(ringCapacity, parent), m_settings(settings)
{
    m_settings.rateHz = std::clamp(m_settings.rateHz, 1.0, 10000.0);
    if (!(m_settings.speed > 0.0))
        m_settings.speed = 1.0;
    sim::DrawnBench d = sim::drawBench(m_settings.truth, m_settings.bench, m_settings.rateHz,
                                       m_settings.startTimeS, m_settings.seed);
    m_truth = d.truth;
    m_bench = std::move(d.bench);
}

SimSource::~SimSource()
{
    stop();
}

QString SimSource::describe() const
{
    if (m_settings.speed != 1.0)
        return tr("simulated sensor at %1 Hz, %2× real time")
            .arg(m_settings.rateHz)
            .arg(m_settings.speed);
    return tr("simulated sensor at %1 Hz").arg(m_settings.rateHz);
}

void SimSource::setPose(const Mat3 &R)
{
    std::lock_guard<std::mutex> lock(m_commandMutex);
    m_commands.push_back({Command::Kind::Pose, R, 0.0, 0.0});
}

void SimSource::startSlide(double distanceMm, double durationS)
{
    std::lock_guard<std::mutex> lock(m_commandMutex);
    m_commands.push_back({Command::Kind::Slide, Mat3::Identity(), distanceMm, durationS});
}

void SimSource::unplug(double seconds)
{
    std::lock_guard<std::mutex> lock(m_commandMutex);
    m_commands.push_back({Command::Kind::Unplug, Mat3::Identity(), seconds, 0.0});
}

std::vector<SimSource::Command> SimSource::takeCommands()
{
    std::lock_guard<std::mutex> lock(m_commandMutex);
    std::vector<Command> out;
    out.swap(m_commands);
    return out;
}

void SimSource::reportSlide(double mm)
{
    m_lastCaliper.store(mm);
    Q_EMIT slideFinished(mm);
}

std::unique_ptr<SourceWorker> SimSource::makeWorker()
{
    return std::make_unique<SimWorker>(*this, recorder());
}

} // namespace accelcal::acquire
