#include "ui/train_runner.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QThread>

namespace accelcal::ui {

TrainRunner::TrainRunner(QObject *parent)
    : QObject(parent), m_cancel(std::make_shared<std::atomic<bool>>(false)),
      m_result(std::make_shared<nn::TrainResult>())
{
}

TrainRunner::~TrainRunner()
{
    if (m_thread) {
        m_cancel->store(true);
        m_thread->wait();
        delete m_thread;
    }
}

bool TrainRunner::isRunning() const
{
    return m_thread && m_thread->isRunning();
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
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
    }
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    auto result = std::make_shared<nn::TrainResult>();
    auto seconds = std::make_shared<double>(0.0);
    nn::TrainOptions opt = options;
    opt.cancel = m_cancel.get();
    // The runner outlives the thread (the destructor waits); reports still queued when it is
    // destroyed are dropped with it.
    opt.progress = [this](const nn::EpochReport &e) {
        QMetaObject::invokeMethod(
            this, [this, e] { Q_EMIT epochDone(e); }, Qt::QueuedConnection);
        return true;
    };
    auto cancelFlag = m_cancel; // keeps the flag alive for the thread
    m_thread = QThread::create([inputs, targets, opt, result, seconds, cancelFlag] {
        QElapsedTimer clock;
        clock.start();
        *result = nn::train(inputs, targets, opt);
        *seconds = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    });
    connect(m_thread, &QThread::finished, this, [this, result, seconds] {
        m_result = result;
        m_seconds = *seconds;
        Q_EMIT finished();
    });
    m_thread->start();
    return true;
}

} // namespace accelcal::ui
