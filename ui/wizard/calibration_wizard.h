#pragma once
/// \file calibration_wizard.h
/// The slide-trial wizard: session → plan → trials → fit → export, one QWizardPage
/// class per step, all sharing a WizardContext (the acquisition, the session folder, the plan,
/// the fit). Cancel closes at once; the session stays on disk, unfinished, to be resumed.

#include "adapters/acquire/session_store.h"
#include "adapters/formats/coefficients_json.h"
#include "core/calib/estimator.h"
#include "core/calib/joint.h"
#include "core/calib/plan.h"
#include "core/usecase/session_design.h"
#include "core/usecase/session_fit.h"

#include <QWizard>

#include <map>
#include <optional>
#include <set>

class QSettings;

namespace accelcal::ui {

class Acquisition;
class SessionPage;
class PlanPage;
class TrialPage;
class FitPage;
class ExportPage;

/// What a trial's data looked like when it was accepted.
struct TrialQuality
{
    QString grade; ///< "good", "fair", "poor"
    QString text;  ///< one line for the table
    double integratedMm = 0.0;
};

/// The session store's plan name of a target-driven session.
inline constexpr const char *kTargetPlan = "target";

struct WizardContext
{
    Acquisition *acq = nullptr;
    QSettings *settings = nullptr;
    acquire::SessionStore store;
    std::vector<PlannedTrial> plan;
    std::set<std::string> skipped; ///< planned trials the user deleted
    std::map<std::string, TrialQuality> quality;
    std::optional<FitResult> fit;
    std::optional<JointResult> joint; ///< set when `fit` came from the joint mode
    /// The file the export page writes: runSessionFit()'s, `forced` set when not exportable.
    std::optional<CoefficientsFile> coefficients;
    SessionFitRequest request; ///< the options the last fit was started with
    QString noiseFile;         ///< the noise model file request.fit.noise was read from, or empty
    /// A target-driven session (plan "target", core/usecase/session_design.h): the plan grows by
    /// the trial proposed after each accepted one, until the target is reached or found out of
    /// this fixture's reach.
    bool targetDriven = false;
    SessionTarget target;
    std::optional<SessionProgress> progress;       ///< the last assessment
    std::vector<std::pair<int, double>> uByTrials; ///< (trials, U in mg) of each assessment

    void clearFit()
    {
        fit.reset();
        joint.reset();
        coefficients.reset();
    }

    const PlannedTrial *planned(const std::string &id) const;
    bool done(const std::string &id) const { return store.trial(id) != nullptr; }
    int doneCount() const;
};

class CalibrationWizard : public QWizard
{
    Q_OBJECT
public:
    enum PageId { Session, Plan, Trials, Fit, Export };

    CalibrationWizard(Acquisition *acq, QSettings *settings, QWidget *parent = nullptr);
    ~CalibrationWizard() override;

    /// Continues the unfinished session in `folder` at the trial page. False with `error`.
    bool resume(const QString &folder, QString &error);

    WizardContext &context() { return m_ctx; }
    SessionPage *sessionPage() const { return m_session; }
    PlanPage *planPage() const { return m_planPage; }
    TrialPage *trialPage() const { return m_trials; }
    FitPage *fitPage() const { return m_fit; }
    ExportPage *exportPage() const { return m_export; }

    /// Goes back to the trial page and redoes trial `id` (from the fit page's flagged list).
    void redoFromFit(const std::string &id);
    /// Starts recording into the store (attaches its recorder to the acquisition).
    void attachRecording();

    void done(int result) override;

private:
    WizardContext m_ctx;
    SessionPage *m_session;
    PlanPage *m_planPage;
    TrialPage *m_trials;
    FitPage *m_fit;
    ExportPage *m_export;
};

} // namespace accelcal::ui
