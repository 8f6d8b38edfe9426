#pragma once
/// \file background_job.h
/// The one helper for the GUI's long work (the fit, the MLP training, the certificate's refit):
/// runs a function on a worker thread, then a completion on the GUI thread with the work's wall
/// time, so that a window stays responsive and shows progress meanwhile.
/// Threading: start(), isRunning() and the destructor are GUI-thread calls. `work` runs on the
/// worker thread and must not touch widgets; `done` runs on the GUI thread after `work` has
/// returned. One run at a time: isRunning() is true from start() until `done` has returned. The
/// destructor calls the cancel hook, if there is one, and waits for the worker; a `done` not yet
/// delivered then is dropped.

#include <QObject>

#include <functional>

class QThread;

namespace accelcal::ui {

class BackgroundJob : public QObject
{
public:
    explicit BackgroundJob(QObject *parent = nullptr);
    ~BackgroundJob() override;

    /// Starts `work` on a worker thread and `done(seconds)` on the GUI thread after it, seconds
    /// being the wall time `work` took. False, and nothing started, while a run is in progress.
    bool start(std::function<void()> work, std::function<void(double seconds)> done);
    bool isRunning() const { return m_running; }
    /// What the destructor calls before it waits for a running worker (to ask it to stop).
    void setCancel(std::function<void()> cancel) { m_cancel = std::move(cancel); }

private:
    void reap();

    QThread *m_thread = nullptr;
    bool m_running = false;
    std::function<void()> m_cancel;
};

} // namespace accelcal::ui
