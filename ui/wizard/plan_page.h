#pragma once
/// \file plan_page.h
/// Step 2: the plan, each placement drawn, progress over it, and (once trials exist) the
/// "next best placement" ranking from the planner.

#include <QWizardPage>

class QLabel;
class QListWidget;
class QProgressBar;

namespace accelcal::ui {

struct WizardContext;
class FitRunner;
class PlacementView;

class PlanPage : public QWizardPage
{
    Q_OBJECT
public:
    explicit PlanPage(WizardContext &ctx, QWidget *parent = nullptr);
    void initializePage() override;
    QListWidget *list() const { return m_list; }
    QListWidget *ranking() const { return m_ranking; }

private:
    void showSelected();
    void rankingDone();

    WizardContext &m_ctx;
    QListWidget *m_list;
    PlacementView *m_view;
    QProgressBar *m_progress;
    QListWidget *m_ranking;
    QLabel *m_rankingNote;
    FitRunner *m_runner;
};

} // namespace accelcal::ui
