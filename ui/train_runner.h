#pragma once
/// \file train_runner.h
/// Runs nn::train() on a worker thread for the table verification page, with progress and
/// cancel. Threading: start(), cancel() and the accessors are GUI-thread calls; every epoch
/// report is posted to the GUI thread (signal epochDone), and finished() is emitted there once
/// the thread has ended. Cancelling keeps the best weights so far. The destructor cancels and
/// waits. One run at a time.

#include "core/nn/train.h"
#include "ui/background_job.h"

#include <QObject>

#include <atomic>
#include <memory>

namespace accelcal::ui {

class TrainRunner : public QObject
{
    Q_OBJECT
public:
    explicit TrainRunner(QObject *parent = nullptr);

    /// Trains on `inputs` → `targets` (raw units, one sample per column) with `options`
    /// (its progress and cancel members are replaced). False if a run is in progress.
    bool start(const nn::MatrixXd &inputs, const nn::MatrixXd &targets,
               const nn::TrainOptions &options);
    /// Asks the running training to stop after the current epoch.
    void cancel();
    bool isRunning() const { return m_job.isRunning(); }
    /// The last finished run (valid after finished()).
    const nn::TrainResult &result() const { return *m_result; }
    double seconds() const { return m_seconds; }

Q_SIGNALS:
    void epochDone(const accelcal::nn::EpochReport &report);
    void finished();

private:
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::shared_ptr<nn::TrainResult> m_result;
    double m_seconds = 0.0;
    BackgroundJob m_job; // last: destroyed (cancelled and waited for) first
};

} // namespace accelcal::ui
