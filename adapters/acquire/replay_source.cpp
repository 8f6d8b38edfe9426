#include "adapters/acquire/recorder.h"
#include "adapters/acquire/sample_source.h"
#include "adapters/acquire/source_worker.h"

#include "core/io/samples_csv.h"

#include <QElapsedTimer>

#include <algorithm>

namespace accelcal::acquire {

namespace {

class ReplayWorker final : public TimedWorker
{
public:
    ReplayWorker(SampleSource &source, Recorder *recorder, const ReplaySettings &settings)
        : TimedWorker(source, recorder, 5), m_settings(settings)
    {
    }

protected:
    bool prepare() override
    {
        try {
            m_series = readSamplesCsv(m_settings.path.toStdString()).samples;
        } catch (const InputError &e) {
            const QString why = QString::fromStdString(e.where() + ": " + e.what());
            reportFault(why);
            setState(SourceState::Failed, why);
            return false;
        }
        std::sort(m_series.gaps.begin(), m_series.gaps.end());
        m_parser.periodS = estimatePeriod();
        m_batch.reserve(8192);
        m_clock.start();
        return true;
    }

    bool step() override
    {
        const std::size_t n = m_series.size();
        std::size_t stop = n;
        if (m_settings.speed > 0.0) {
            const double now = m_series.t.front() + static_cast<double>(m_clock.nsecsElapsed()) *
                                                        1e-9 * m_settings.speed;
            stop = static_cast<std::size_t>(
                std::upper_bound(m_series.t.begin() + static_cast<std::ptrdiff_t>(m_next),
                                 m_series.t.end(), now) -
                m_series.t.begin());
        } else {
            stop = std::min(n, m_next + std::min<std::size_t>(ringRoom(), 16384));
        }
        for (; m_next < stop; ++m_next)
            m_batch.push_back(sampleAt(m_next));
        deliver(m_batch);
        flushRecorder(false);
        publish(m_parser);
        return m_next < n;
    }

private:
    Sample sampleAt(std::size_t i)
    {
        Sample s;
        s.t = m_series.t[i];
        s.e = m_series.e[i];
        if (m_series.hasTemperature())
            s.temp = m_series.temp[i];
        // A marker "gap after t" belongs before the first sample later than t.
        while (m_gap < m_series.gaps.size() && m_series.gaps[m_gap] < s.t) {
            if (i > 0 && m_series.gaps[m_gap] >= m_series.t[i - 1])
                s.gap = parse::GapReason::Interval;
            ++m_gap;
        }
        ++m_parser.samples;
        if (s.gap != parse::GapReason::None)
            ++m_parser.gaps;
        return s;
    }

    double estimatePeriod() const
    {
        if (m_series.size() < 2)
            return 0.0;
        return (m_series.t.back() - m_series.t.front()) / static_cast<double>(m_series.size() - 1);
    }

    ReplaySettings m_settings;
    SampleSeries m_series;
    parse::ParserHealth m_parser;
    std::vector<Sample> m_batch;
    QElapsedTimer m_clock;
    std::size_t m_next = 0;
    std::size_t m_gap = 0;
};

} // namespace

ReplaySource::ReplaySource(const ReplaySettings &settings, QObject *parent,
                           std::size_t ringCapacity)
    : SampleSource(ringCapacity, parent), m_settings(settings)
{
}

ReplaySource::~ReplaySource()
{
    stop();
}

QString ReplaySource::describe() const
{
    if (m_settings.speed > 0.0)
        return tr("replay of %1 at %2× real time").arg(m_settings.path).arg(m_settings.speed);
    return tr("replay of %1 as fast as possible").arg(m_settings.path);
}

std::unique_ptr<SourceWorker> ReplaySource::makeWorker()
{
    return std::make_unique<ReplayWorker>(*this, recorder(), m_settings);
}

} // namespace accelcal::acquire
