#include "ui/background_job.h"

#include <QElapsedTimer>
#include <QThread>

#include <memory>

namespace accelcal::ui {

BackgroundJob::BackgroundJob(QObject *parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob()
{
    if (m_thread && m_thread->isRunning() && m_cancel)
        m_cancel();
    reap();
}

void BackgroundJob::reap()
{
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
        m_thread = nullptr;
    }
}

bool BackgroundJob::start(std::function<void()> work, std::function<void(double)> done)
{
    if (m_running)
        return false;
    reap(); // the last run's thread has finished: its `done` has run
    m_running = true;
    auto seconds = std::make_shared<double>(0.0);
    m_thread = QThread::create([work = std::move(work), seconds] {
        QElapsedTimer clock;
        clock.start();
        work();
        *seconds = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    });
    // Queued to this object's (the GUI) thread; dropped with this object.
    connect(m_thread, &QThread::finished, this, [this, done = std::move(done), seconds] {
        m_running = false;
        done(*seconds);
    });
    m_thread->start();
    return true;
}

} // namespace accelcal::ui
