#include "ui/wizard/plan_page.h"

#include "ui/i18n/diagnosis_text.h"
#include "ui/i18n/language.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/fit_runner.h"
#include "ui/wizard/placement_view.h"

#include <QGridLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>

namespace accelcal::ui {

PlanPage::PlanPage(WizardContext &ctx, QWidget *parent) : QWizardPage(parent), m_ctx(ctx)
{
    setTitle(tr("Plan"));
    setSubTitle(tr("The trials AccelCal recommends, in order. Select one to see how the "
                   "fixture is mounted."));
    m_list = new QListWidget;
    m_list->setToolTip(tr("Planned trials; ✔ marks the ones recorded"));
    m_view = new PlacementView;
    m_progress = new QProgressBar;
    // Qt 6.4's Fusion style draws no text on a partly filled right-to-left bar.
    m_progress->setLayoutDirection(Qt::LeftToRight);
    m_progress->setFormat(tr("%v of %m trials recorded"));
    m_ranking = new QListWidget;
    m_ranking->setToolTip(tr("Placements that would add the most information now"));
    m_rankingNote = new QLabel(tr("Next best placements (appears once trials are recorded):"));
    m_rankingNote->setWordWrap(true);
    m_runner = new FitRunner(this);
    auto *grid = new QGridLayout(this);
    grid->addWidget(m_list, 0, 0, 3, 1);
    grid->addWidget(m_view, 0, 1);
    grid->addWidget(m_rankingNote, 1, 1);
    grid->addWidget(m_ranking, 2, 1);
    grid->addWidget(m_progress, 3, 0, 1, 2);
    grid->setColumnStretch(0, 2);
    grid->setColumnStretch(1, 3);
    grid->setRowStretch(0, 3);
    grid->setRowStretch(2, 1);
    connect(m_list, &QListWidget::currentRowChanged, this, [this] { showSelected(); });
    connect(m_runner, &FitRunner::finished, this, &PlanPage::rankingDone);
}

void PlanPage::initializePage()
{
    m_list->clear();
    for (const PlannedTrial &t : m_ctx.plan) {
        const bool done = m_ctx.done(t.id);
        m_list->addItem(QStringLiteral("%1 %2  %3")
                            .arg(done ? QStringLiteral("✔") : QStringLiteral("  "),
                                 QString::fromStdString(t.id), diagnosisText(t.instruction)));
    }
    m_progress->setRange(0, static_cast<int>(m_ctx.plan.size()));
    m_progress->setValue(m_ctx.doneCount());
    m_list->setCurrentRow(0);
    m_ranking->clear();
    if (m_ctx.store.info().trials.size() >= 2) {
        m_rankingNote->setText(tr("Next best placements (computing…):"));
        m_runner->start(m_ctx.store.manifestPath(), SessionFitRequest{});
    }
}

void PlanPage::showSelected()
{
    const int row = m_list->currentRow();
    if (row < 0 || row >= static_cast<int>(m_ctx.plan.size()))
        return;
    const PlannedTrial &t = m_ctx.plan[static_cast<std::size_t>(row)];
    m_view->setPlacement(t.placement, t.kind);
}

void PlanPage::rankingDone()
{
    const FitOutcome &o = m_runner->outcome();
    m_ranking->clear();
    if (!o.error.isEmpty()) {
        m_rankingNote->setText(tr("Next best placements: %1").arg(o.error));
        return;
    }
    if (o.next.empty()) {
        m_rankingNote->setText(tr("Next best placements: the trials so far determine the "
                                  "model; continue with the plan."));
        return;
    }
    m_rankingNote->setText(tr("Next best placements:"));
    for (std::size_t i = 0; i < 5 && i < o.next.size(); ++i)
        m_ranking->addItem(tr("%1. %2 (gain %3)")
                               .arg(i + 1)
                               .arg(diagnosisText(o.next[i].trial.instruction))
                               .arg(o.next[i].gain, 0, 'f', 1));
}

} // namespace accelcal::ui
