#include "ui/wizard/calibration_wizard.h"

#include "ui/acquisition.h"
#include "ui/i18n/diagnosis_text.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/fit_page.h"
#include "ui/wizard/plan_page.h"
#include "ui/wizard/session_page.h"
#include "ui/wizard/trial_page.h"

#include <QSettings>

namespace accelcal::ui {

const PlannedTrial *WizardContext::planned(const std::string &id) const
{
    for (const PlannedTrial &t : plan)
        if (t.id == id)
            return &t;
    return nullptr;
}

int WizardContext::doneCount() const
{
    int n = 0;
    for (const PlannedTrial &t : plan)
        n += done(t.id);
    return n;
}

CalibrationWizard::CalibrationWizard(Acquisition *acq, QSettings *settings, QWidget *parent)
    : QWizard(parent)
{
    m_ctx.acq = acq;
    m_ctx.settings = settings;
    setWindowTitle(tr("AccelCal — calibrate a sensor"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnStartPage);
    setOption(QWizard::HaveHelpButton, false);
    // Our own texts, so the buttons follow AccelCal's translation even where Qt's is missing.
    setButtonText(QWizard::BackButton, tr("< &Back"));
    setButtonText(QWizard::NextButton, tr("&Next >"));
    setButtonText(QWizard::CancelButton, tr("Cancel"));
    setButtonText(QWizard::FinishButton, tr("&Finish"));
    m_session = new SessionPage(m_ctx);
    m_planPage = new PlanPage(m_ctx);
    m_trials = new TrialPage(m_ctx);
    m_fit = new FitPage(m_ctx);
    m_export = new ExportPage(m_ctx);
    setPage(Session, m_session);
    setPage(Plan, m_planPage);
    setPage(Trials, m_trials);
    setPage(Fit, m_fit);
    setPage(Export, m_export);
    resize(1100, 760);
}

CalibrationWizard::~CalibrationWizard()
{
    if (m_ctx.acq && m_ctx.acq->recorder() == m_ctx.store.recorder())
        m_ctx.acq->setRecorder(nullptr);
    m_ctx.store.close();
}

void CalibrationWizard::attachRecording()
{
    m_ctx.acq->setRecorder(m_ctx.store.recorder());
    m_ctx.settings->setValue(QStringLiteral("session/open"), m_ctx.store.folder());
}

bool CalibrationWizard::resume(const QString &folder, QString &error)
{
    if (!m_ctx.store.resume(folder, error)) {
        if (m_ctx.store.inputError()) // the reader's words, in the user's language
            error = inputErrorText(*m_ctx.store.inputError());
        return false;
    }
    if (m_ctx.store.planName() == QLatin1String(kTargetPlan)) {
        // The trials so far are the plan; the next is proposed on the trial page.
        m_ctx.targetDriven = true;
        m_ctx.plan.clear();
        for (const Trial &t : m_ctx.store.info().trials) {
            PlannedTrial p;
            p.id = t.id;
            p.kind = t.kind;
            p.placement = t.placement;
            p.instruction = t.placement.up.empty()
                                ? Diagnosis{DiagnosisCode::PlanAsRecorded, {}, {}}
                                : Diagnosis{DiagnosisCode::PlanFaceSlide,
                                            {DiagnosisArg::name(t.placement.up),
                                             DiagnosisArg::name(t.placement.along)},
                                            {}};
            m_ctx.plan.push_back(p);
        }
    } else if (!planByName(m_ctx.store.planName().toStdString(), m_ctx.plan)) {
        m_ctx.plan = recommendedPlan();
    }
    attachRecording();
    m_session->showResumed();
    setStartId(Trials);
    return true;
}

void CalibrationWizard::redoFromFit(const std::string &id)
{
    while (currentId() != Trials && currentId() > Trials)
        back();
    m_trials->redoTrial(id);
}

void CalibrationWizard::done(int result)
{
    // Cancel (or Finish): stop recording at once; an unfinished session stays resumable.
    if (m_ctx.acq && m_ctx.acq->recorder() == m_ctx.store.recorder())
        m_ctx.acq->setRecorder(nullptr);
    m_ctx.store.close();
    QWizard::done(result);
}

} // namespace accelcal::ui
