#pragma once
/// \file train_runner.h
/// Runs trainCalibrationNetwork() (adapters/usecase/mlp_training.h: the plain and/or residual
/// network, the choice and the uncertainty, as `accelcal train-nn` does) on a worker thread for
/// the table verification page, with progress and cancel. Threading: start(), cancel() and the
/// accessors are GUI-thread calls; every epoch report and the start of each candidate are posted
/// to the GUI thread (signals epochDone, candidateStarted), and finished() is emitted there once
/// the thread has ended. Cancelling keeps the best weights so far. The destructor cancels and
/// waits. One run at a time.

#include "adapters/usecase/mlp_training.h"
#include "core/nn/train.h"
#include "ui/background_job.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace accelcal::ui {

class TrainRunner : public QObject
{
    Q_OBJECT
public:
    explicit TrainRunner(QObject *parent = nullptr);

    /// Runs `request` (its options' progress and cancel, and its `starting`, are replaced).
    /// False if a run is in progress.
    bool start(const NetworkTrainingRequest &request);
    /// Asks the running training to stop after the current epoch.
    void cancel();
    bool isRunning() const { return m_job.isRunning(); }
    /// The last finished run (valid after finished()).
    const NetworkTrainingOutcome &result() const { return *m_result; }
    double seconds() const { return m_seconds; }

Q_SIGNALS:
    void candidateStarted(const QString &kind); ///< "plain" or "residual"
    /// Eq. 3.5's training `fold` of `folds`, after the candidates (the uncertainty).
    void uncertaintyFoldStarted(int fold, int folds);
    void epochDone(const accelcal::nn::EpochReport &report);
    void finished();

private:
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::shared_ptr<NetworkTrainingOutcome> m_result;
    double m_seconds = 0.0;
    BackgroundJob m_job; // last: destroyed (cancelled and waited for) first
};

} // namespace accelcal::ui
