#include "ui/train_runner.h"

#include <QMetaObject>

namespace accelcal::ui {

TrainRunner::TrainRunner(QObject *parent)
    : QObject(parent), m_cancel(std::make_shared<std::atomic<bool>>(false)),
      m_result(std::make_shared<NetworkTrainingOutcome>()), m_job(this)
{
    m_job.setCancel([this] { m_cancel->store(true); });
}

void TrainRunner::cancel()
{
    m_cancel->store(true);
}

bool TrainRunner::start(const NetworkTrainingRequest &request)
{
    if (isRunning())
        return false;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    auto result = std::make_shared<NetworkTrainingOutcome>();
    NetworkTrainingRequest rq = request;
    rq.options.cancel = m_cancel.get();
    // The runner outlives the thread (its job waits); reports still queued when it is
    // destroyed are dropped with it.
    rq.options.progress = [this](const nn::EpochReport &e) {
        QMetaObject::invokeMethod(
            this, [this, e] { Q_EMIT epochDone(e); }, Qt::QueuedConnection);
        return true;
    };
    rq.starting = [this](const std::string &kind) {
        const QString k = QString::fromStdString(kind);
        QMetaObject::invokeMethod(
            this, [this, k] { Q_EMIT candidateStarted(k); }, Qt::QueuedConnection);
    };
    rq.uncertaintyFold = [this](int fold, int folds) {
        QMetaObject::invokeMethod(
            this, [this, fold, folds] { Q_EMIT uncertaintyFoldStarted(fold, folds); },
            Qt::QueuedConnection);
    };
    auto cancelFlag = m_cancel; // keeps the flag alive for the thread
    return m_job.start([rq, result, cancelFlag] { *result = trainCalibrationNetwork(rq); },
                       [this, result](double seconds) {
                           m_result = result;
                           m_seconds = seconds;
                           Q_EMIT finished();
                       });
}

} // namespace accelcal::ui
