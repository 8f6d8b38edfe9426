#pragma once
/// \file sim_source.h
/// The in-process simulator source: the core bench (core/sim) with a randomly drawn sensor of
/// known truth, paced against the host clock (optionally faster than real time, for tests and
/// demonstrations). It is the default source when no serial port is present.
///
/// Threading: as every SampleSource (sample_source.h). In addition, the commands setPose(),
/// startSlide() and unplug() may be called from any thread at any time: they are queued under
/// a mutex and applied by the worker at its next step (every 5 ms of host time), so they take
/// effect at the device time of that step. slideFinished() is emitted from the worker thread.

#include "adapters/acquire/sample_source.h"
#include "core/sim/bench.h"

#include <QElapsedTimer>

#include <atomic>

namespace accelcal::acquire {

struct SimSourceSettings
{
    double rateHz = 100.0;       ///< device sample rate
    double speed = 1.0;          ///< device seconds per host second (> 0)
    std::uint64_t seed = 1;      ///< the drawn sensor and the noise
    double startTimeS = 0.0;     ///< device time of the first sample
    double slideDurationS = 2.0; ///< default duration of startSlide() (plan operator only)
    sim::TruthOptions truth;     ///< the drawn sensor: an MPU-6050 by default (sensor_presets.h)
    sim::OperatorKind op = sim::OperatorKind::Gentle; ///< who performs the slides (operator.h)
    /// rateHz, gravity, startTime are taken from above / truth
    sim::BenchOptions bench = sim::handBuiltBench();
};

class SimSource : public SampleSource
{
    Q_OBJECT
public:
    explicit SimSource(const SimSourceSettings &settings, QObject *parent = nullptr,
                       std::size_t ringCapacity = kDefaultRingCapacity);
    ~SimSource() override;

    QString describe() const override;
    const SimSourceSettings &settings() const { return m_settings; }
    /// The true sensor (drawn at construction; constant).
    const sim::SensorTruth &truth() const { return m_truth; }

    /// Mounts the fixture in nominal pose R (fixture → rail). Any thread.
    void setPose(const Mat3 &R);
    /// Slides by `distanceMm`, performed by the settings' operator (sim::liveSlide: `durationS`,
    /// <= 0 for the default, is kept by the plan operator only; a hand takes its own time).
    /// Ignored while a slide is under way. Any thread.
    void startSlide(double distanceMm, double durationS = 0.0);
    /// Simulates a pulled cable for `seconds` of device time: a fault is reported once, the
    /// state goes to Reconnecting, samples are lost, then streaming resumes with a gap.
    void unplug(double seconds);
    /// The caliper reading of the last finished slide, mm (0 before the first). Any thread.
    double lastCaliperMm() const { return m_lastCaliper.load(); }
    /// How many setPose() commands the worker has applied, and the device time of the last
    /// (s). A consumer that must not mix two poses waits for the count to move. Any thread.
    int posesApplied() const { return m_posesApplied.load(); }
    double lastPoseT() const { return m_lastPoseT.load(); }

Q_SIGNALS:
    /// A slide has finished; `caliperMm` is what the caliper reads (rounded to 0.01 mm).
    void slideFinished(double caliperMm);

protected:
    std::unique_ptr<SourceWorker> makeWorker() override;

private:
    friend class SimWorker;
    struct Command
    {
        enum class Kind { Pose, Slide, Unplug } kind;
        Mat3 R = Mat3::Identity();
        double a = 0.0, b = 0.0;
    };
    std::vector<Command> takeCommands();
    void reportSlide(double mm);

    SimSourceSettings m_settings;
    sim::SensorTruth m_truth;
    /// The bench runs on across stop()/start(), like a device whose cable was pulled: touched
    /// only by the worker while running, by nobody otherwise.
    std::unique_ptr<sim::Bench> m_bench;
    QElapsedTimer m_hostClock; ///< started at the first start(); device time follows it
    std::mutex m_commandMutex;
    std::vector<Command> m_commands;
    std::atomic<double> m_lastCaliper{0.0};
    std::atomic<int> m_posesApplied{0};
    std::atomic<double> m_lastPoseT{0.0};
};

} // namespace accelcal::acquire
