#include "ui/train_runner.h"

#include <QMetaObject>

namespace accelcal::ui {

TrainRunner::TrainRunner(QObject *parent)
    : QObject(parent), m_cancel(std::make_shared<std::atomic<bool>>(false)),
      m_result(std::make_shared<nn::TrainResult>()), m_job(this)
{
    m_job.setCancel([this] { m_cancel->store(true); });
}

void TrainRunner::cancel()
{
    m_cancel->store(true);
}

bool TrainRunner::start(const nn::MatrixXd &inputs, const nn::MatrixXd &targets,
                        const nn::TrainOptions &options)
{
    if (isRunning())
        return false;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    auto result = std::make_shared<nn::TrainResult>();
    nn::TrainOptions opt = options;
    opt.cancel = m_cancel.get();
    // The runner outlives the thread (its job waits); reports still queued when it is
    // destroyed are dropped with it.
    opt.progress = [this](const nn::EpochReport &e) {
        QMetaObject::invokeMethod(
            this, [this, e] { Q_EMIT epochDone(e); }, Qt::QueuedConnection);
        return true;
    };
    auto cancelFlag = m_cancel; // keeps the flag alive for the thread
    return m_job.start(
        [inputs, targets, opt, result, cancelFlag] { *result = nn::train(inputs, targets, opt); },
        [this, result](double seconds) {
            m_result = result;
            m_seconds = seconds;
            Q_EMIT finished();
        });
}

} // namespace accelcal::ui
