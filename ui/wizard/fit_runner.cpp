#include "ui/wizard/fit_runner.h"

#include "core/calib/plan.h"
#include "core/formats/session_json.h"
#include "core/formats/trial_overlap.h"

#include <QElapsedTimer>
#include <QThread>

namespace accelcal::ui {

FitRunner::FitRunner(QObject *parent) : QObject(parent), m_outcome(std::make_shared<FitOutcome>())
{
}

FitRunner::~FitRunner()
{
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
    }
}

bool FitRunner::isRunning() const
{
    return m_thread && m_thread->isRunning();
}

void FitRunner::start(const QString &manifest, const FitOptions &options,
                      const std::optional<JointOptions> &joint)
{
    if (isRunning())
        return;
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
    }
    auto outcome = std::make_shared<FitOutcome>();
    m_thread = QThread::create([outcome, manifest, options, joint] {
        QElapsedTimer clock;
        clock.start();
        try {
            const LoadedSession s = loadSession(manifest);
            // As `accelcal fit` without --allow-overlap: a window used twice is refused.
            outcome->overlaps =
                checkTrialOverlaps(s.info, s.samples, manifest.toStdString(), false);
            outcome->loaded = true;
            if (joint) {
                outcome->joint = fitJoint(s.info, s.samples, {}, *joint);
                outcome->fit = outcome->joint->fit;
            } else {
                outcome->fit = fitSession(s.info, s.samples, options);
            }
            if (!outcome->fit.undetermined.empty() && outcome->fit.usedTrials >= 2 &&
                outcome->fit.information.size() > 0) {
                const double rate = s.samples.size() > 1
                                        ? static_cast<double>(s.samples.size() - 1) /
                                              (s.samples.t.back() - s.samples.t.front())
                                        : 100.0;
                outcome->next =
                    rankNextPlacements(outcome->fit, candidatePlacements(), s.info.gravity, rate);
            }
        } catch (const InputError &e) {
            outcome->error = QString::fromStdString(e.what());
        }
        outcome->seconds = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    });
    connect(m_thread, &QThread::finished, this, [this, outcome] {
        m_outcome = outcome;
        Q_EMIT finished();
    });
    m_thread->start();
}

} // namespace accelcal::ui
