#include "ui/wizard/fit_runner.h"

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

void FitRunner::start(const QString &manifest, const SessionFitRequest &request)
{
    if (isRunning())
        return;
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
    }
    auto outcome = std::make_shared<FitOutcome>();
    m_thread = QThread::create([outcome, manifest, request] {
        QElapsedTimer clock;
        clock.start();
        try {
            const LoadedSession s = loadSession(manifest);
            static_cast<SessionFitOutcome &>(*outcome) =
                runSessionFit(s, manifest.toStdString(), request);
            if (outcome->fit.determined)
                outcome->uncertainty = expandedUncertainty(outcome->fit, s.samples);
            outcome->loaded = true;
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
