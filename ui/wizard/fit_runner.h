#pragma once
/// \file fit_runner.h
/// Runs loadSession() + runSessionFit() (core/usecase/session_fit.h: the fit, its expanded
/// uncertainty and datasheet figures) and coefficientsOf() on a worker thread, the functions
/// `accelcal fit` calls on the same manifest, and reports back on the GUI thread. One run at a
/// time; the destructor waits.

#include "adapters/formats/fit_coefficients.h"
#include "core/usecase/session_design.h"
#include "core/usecase/session_fit.h"

#include "ui/background_job.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

namespace accelcal::ui {

struct FitOutcome : SessionFitOutcome
{
    bool loaded = false; ///< the session was read and runSessionFit() returned
    /// The file the export page writes (coefficientsOf()): set when the fit is determined.
    std::optional<CoefficientsFile> coefficients;
    /// Where the session stands against its target (assessSession()), when one was given.
    std::optional<SessionProgress> progress;
    QString error; ///< the manifest or samples could not be read, or two trials are one
    double seconds = 0.0;
};

class FitRunner : public QObject
{
    Q_OBJECT
public:
    explicit FitRunner(QObject *parent = nullptr);
    /// Starts a fit of `manifest`; ignored while one runs. With `target`, the outcome also says
    /// where the session stands against it (what `accelcal fit --target-u` prints).
    void start(const QString &manifest, const SessionFitRequest &request,
               const std::optional<SessionTarget> &target = std::nullopt);
    bool isRunning() const { return m_job.isRunning(); }
    const FitOutcome &outcome() const { return *m_outcome; }

Q_SIGNALS:
    void finished();

private:
    BackgroundJob m_job;
    std::shared_ptr<FitOutcome> m_outcome;
};

} // namespace accelcal::ui
