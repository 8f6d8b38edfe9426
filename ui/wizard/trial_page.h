#pragma once
/// \file trial_page.h
/// Step 3: the trials, one after the other: instructions for the placement → "hold still"
/// (green after ≥ 1 s of rest detected from the data) → "slide now" (motion start and end
/// detected; the sequence is core/signal/trial_sequencer.h's) → "hold still" → caliper entry (0.01
/// mm, 1–2000 mm, checked against the displacement integrated with the nominal scale). Static
/// trials are held still for their duration. Every accepted trial is written to the session at once
/// and shows its quality; any trial can be redone or deleted. Timeouts only ever add a hint;
/// nothing waits blocking, so Cancel works at once.

#include "core/calib/plan.h"
#include "core/signal/segment.h"
#include "core/signal/trial_sequencer.h"
#include "core/usecase/session_design.h"

#include <QWizardPage>

#include <optional>

class QChartView;
class QCheckBox;
class QDoubleSpinBox;
class QElapsedTimer;
class QLabel;
class QPushButton;
class QTableWidget;

namespace accelcal::ui {

struct WizardContext;
struct TrialQuality;
class PlacementView;

class TrialPage : public QWizardPage
{
    Q_OBJECT
public:
    /// Choosing: a target-driven session is refitted to propose the next trial.
    enum class Step {
        Ready,
        WaitStill,
        SlideNow,
        Sliding,
        HoldStill,
        Caliper,
        Confirm,
        AllDone,
        Choosing
    };
    Q_ENUM(Step)

    explicit TrialPage(WizardContext &ctx, QWidget *parent = nullptr);

    void initializePage() override;
    bool isComplete() const override;

    Step step() const { return m_step; }
    /// The planned trial in progress (nullptr when all are done).
    const PlannedTrial *current() const;
    void redoTrial(const std::string &id);
    void deleteTrial(const std::string &id);

    // For keyboard users and tests.
    QPushButton *startButton() const { return m_start; }
    QPushButton *acceptButton() const { return m_accept; }
    QPushButton *useAnywayButton() const { return m_useAnyway; }
    QPushButton *redoButton() const { return m_redo; }
    QDoubleSpinBox *caliper() const { return m_caliper; }
    QTableWidget *table() const { return m_table; }
    /// The last slide as segmented: acceleration along the rail with its rests, detected motion
    /// and integration window shaded (empty before the first slide).
    QChartView *trialChart() const { return m_trialChart; }
    QLabel *message() const { return m_message; }
    QLabel *faultLabel() const { return m_fault; }
    QLabel *title() const { return m_title; }
    /// A target-driven session: U (mg) against the trials, with the target line.
    QChartView *uChart() const { return m_uChart; }
    /// A target-driven session: the design's last word (progress, the expected U, the stop).
    QLabel *designLabel() const { return m_design; }
    double integratedMm() const { return m_integratedMm; }

    /// Tolerance of the last plausibility check (caliper vs integrated), mm:
    /// caliperToleranceMm() of core/signal/rail_displacement.h.
    double plausibleToleranceMm() const { return m_plausibleTolMm; }

Q_SIGNALS:
    void stepChanged(accelcal::ui::TrialPage::Step step);
    void trialAccepted(const QString &id);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void build();
    void setStep(Step step, const QString &text);
    void pickNext();
    void startTrial();
    void onSamples();
    void onState();
    /// The trial being recorded: the planned one's id, kind and placement over the window.
    Trial windowTrial() const;
    void finishWindow();
    void acceptCaliper(bool confirmed);
    void acceptStatic();
    bool commit(Trial trial, const TrialQuality &q);
    void abortTrial(const QString &why);
    void refreshTable();
    /// Target-driven: refits (in the background) and proposes the next trial, or stops.
    void requestDesign();
    void designDone(const SessionProgress &p);
    void showUChart();
    void checkTimeouts();
    void showTrialChart(const SampleSeries &series, const Segmentation &seg, const Trial &t,
                        double k);
    std::optional<Segmentation> segmentWindow(const Trial &t, double &integratedMm,
                                              TrialQuality &q);

    WizardContext &m_ctx;
    Step m_step = Step::Ready;
    std::string m_currentId;
    std::string m_redoId;
    TrialSequencer m_seq; ///< rest → slide → rest (or the static hold) from the stillness
    double m_integratedMm = 0.0;
    double m_plausibleTolMm = 0.0;
    int m_poseToken = -1; ///< simulator: poses applied before this trial's (−1: not waiting)
    QString m_pendingQuality;
    PlacementView *m_view = nullptr;
    QLabel *m_title = nullptr;
    QLabel *m_instruction = nullptr;
    QLabel *m_lamp = nullptr;
    QLabel *m_message = nullptr;
    QLabel *m_fault = nullptr;
    QLabel *m_simHint = nullptr;
    QCheckBox *m_simulate = nullptr;
    QPushButton *m_start = nullptr;
    QDoubleSpinBox *m_caliper = nullptr;
    QPushButton *m_accept = nullptr;
    QPushButton *m_useAnyway = nullptr;
    QPushButton *m_redo = nullptr;
    QTableWidget *m_table = nullptr;
    QChartView *m_trialChart = nullptr;
    QChartView *m_uChart = nullptr;
    QLabel *m_design = nullptr;
    class FitRunner *m_designRunner = nullptr;
    QPushButton *m_redoSelected = nullptr;
    QPushButton *m_deleteSelected = nullptr;
    QLabel *m_progress = nullptr;
    std::unique_ptr<QElapsedTimer> m_noData;
};

} // namespace accelcal::ui
