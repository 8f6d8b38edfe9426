#pragma once
/// \file fit_runner.h
/// Runs loadSession() + fitSession() — or fitJoint() in joint mode — (and, when the fit leaves
/// something undetermined, the next-placement ranking) on a worker thread, exactly as
/// `accelcal fit [--joint --fixture-precision DEG]` does on the same manifest, and reports back
/// on the GUI thread. One run at a time; the destructor waits.

#include "core/calib/estimator.h"
#include "core/calib/joint.h"
#include "core/calib/planner.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QThread;

namespace accelcal::ui {

struct FitOutcome
{
    bool loaded = false;
    QString error;                    ///< the manifest or samples could not be read
    FitResult fit;                    ///< the plain fit, or joint->fit in joint mode
    std::optional<JointResult> joint; ///< set in joint mode
    std::vector<RankedPlacement> next;
    std::vector<std::string> overlaps; ///< checkTrialOverlaps(): trials that share samples
    double seconds = 0.0;
};

class FitRunner : public QObject
{
    Q_OBJECT
public:
    explicit FitRunner(QObject *parent = nullptr);
    ~FitRunner() override;
    /// Starts a fit of `manifest` (joint mode when `joint` is given); ignored while one runs.
    void start(const QString &manifest, const FitOptions &options,
               const std::optional<JointOptions> &joint = std::nullopt);
    bool isRunning() const;
    const FitOutcome &outcome() const { return *m_outcome; }

Q_SIGNALS:
    void finished();

private:
    QThread *m_thread = nullptr;
    std::shared_ptr<FitOutcome> m_outcome;
};

} // namespace accelcal::ui
