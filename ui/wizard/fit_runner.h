#pragma once
/// \file fit_runner.h
/// Runs loadSession() + fitSession() (and, when the fit leaves something undetermined, the
/// next-placement ranking) on a worker thread, exactly as `accelcal fit` does on the same
/// manifest, and reports back on the GUI thread. One run at a time; the destructor waits.

#include "core/calib/estimator.h"
#include "core/calib/planner.h"

#include <QObject>
#include <QString>

#include <memory>

class QThread;

namespace accelcal::ui {

struct FitOutcome
{
    bool loaded = false;
    QString error; ///< the manifest or samples could not be read
    FitResult fit;
    std::vector<RankedPlacement> next;
    double seconds = 0.0;
};

class FitRunner : public QObject
{
    Q_OBJECT
public:
    explicit FitRunner(QObject *parent = nullptr);
    ~FitRunner() override;
    /// Starts a fit of `manifest`; ignored while one runs.
    void start(const QString &manifest, const FitOptions &options);
    bool isRunning() const;
    const FitOutcome &outcome() const { return *m_outcome; }

Q_SIGNALS:
    void finished();

private:
    QThread *m_thread = nullptr;
    std::shared_ptr<FitOutcome> m_outcome;
};

} // namespace accelcal::ui
