#pragma once
// A main window streaming the in-process simulator (faster than real time) and the calibration
// wizard on a new session, driven through its pages as a user would (the simulator performs the
// placements and slides; the test types what its caliper reads).
#include "support/gui_support.h"

#include "adapters/acquire/sim_source.h"
#include "ui/acquisition.h"
#include "ui/connection_panel.h"
#include "ui/main_window.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/fit_page.h"
#include "ui/wizard/session_page.h"
#include "ui/wizard/trial_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>

#include <gtest/gtest.h>

namespace accelcal::guitest {

struct WizardRig
{
    /// Connects the simulator at `speed` × real time and opens the wizard's session page filled
    /// in: sensor `sensorId`, folder `dir`/session, plan `plan`.
    WizardRig(const QString &dir, const QString &sensorId, const QString &plan, double speed = 20.0)
        : app(&guiApp()), settings(dir + QStringLiteral("/settings.ini"), QSettings::IniFormat),
          w(&settings)
    {
        w.connectionPanel()->setKind(ui::ConnectionPanel::Kind::Simulator);
        w.connectionPanel()->setSimulatorSpeed(speed);
        w.show();
        EXPECT_TRUE(w.connectSource());
        EXPECT_TRUE(
            QTest::qWaitFor([&] { return w.acquisition()->history().size() > 100; }, 10000));
        wiz = w.openWizard();
        wiz->sessionPage()->sensorId()->setText(sensorId);
        wiz->sessionPage()->folder()->setText(dir + QStringLiteral("/session"));
        QComboBox *box = wiz->sessionPage()->planBox();
        box->setCurrentIndex(box->findData(plan));
    }

    /// Next page; true if the wizard is on `page` then.
    bool next(ui::CalibrationWizard::PageId page)
    {
        wiz->next();
        return wiz->currentId() == page;
    }

    /// Runs every planned trial (Start, the simulator holds or slides, the caliper typed).
    bool runAllTrials()
    {
        ui::TrialPage *tp = wiz->trialPage();
        for (int guard = 0; tp->step() != ui::TrialPage::Step::AllDone; ++guard) {
            // A target-driven session refits before it proposes the next trial.
            if (!QTest::qWaitFor([&] { return tp->step() != ui::TrialPage::Step::Choosing; },
                                 60000)) {
                ADD_FAILURE() << "no next trial proposed: " << tp->title()->text().toStdString();
                return false;
            }
            if (tp->step() == ui::TrialPage::Step::AllDone)
                break;
            if (guard > 100 || tp->step() != ui::TrialPage::Step::Ready) {
                ADD_FAILURE() << "trial page: " << tp->message()->text().toStdString();
                return false;
            }
            if (!runTrial())
                return false;
        }
        return true;
    }

    /// Runs the current trial until it is saved.
    bool runTrial()
    {
        ui::TrialPage *tp = wiz->trialPage();
        const std::size_t before = wiz->context().store.info().trials.size();
        const bool slide = tp->current()->kind == TrialKind::Slide;
        tp->startButton()->click();
        if (slide) {
            if (!QTest::qWaitFor([&] { return tp->step() == ui::TrialPage::Step::Caliper; },
                                 30000)) {
                ADD_FAILURE() << "no caliper step: " << tp->message()->text().toStdString();
                return false;
            }
            tp->caliper()->setFocus();
            tp->caliper()->selectAll();
            const double mm = w.acquisition()->simulator()->lastCaliperMm();
            QTest::keyClicks(tp->caliper(), QLocale().toString(mm, 'f', 2));
            QTest::keyClick(tp->caliper(), Qt::Key_Return);
        }
        const bool saved = QTest::qWaitFor(
            [&] { return wiz->context().store.info().trials.size() > before; }, 30000);
        if (!saved)
            ADD_FAILURE() << "trial not saved: " << tp->message()->text().toStdString();
        return saved;
    }

    /// From the trial page (all done) to the fit page, waiting for the fit.
    /// From the session page: the plan, every trial, and the fit page with its first fit done.
    bool recordAllAndFit()
    {
        return next(ui::CalibrationWizard::Plan) && next(ui::CalibrationWizard::Trials) &&
               runAllTrials() && toFit();
    }

    bool toFit()
    {
        if (!next(ui::CalibrationWizard::Fit))
            return false;
        return QTest::qWaitFor([&] { return !wiz->fitPage()->isRunning() && wiz->context().fit; },
                               60000);
    }

    QApplication *app;
    QSettings settings;
    ui::MainWindow w;
    ui::CalibrationWizard *wiz = nullptr;
};

} // namespace accelcal::guitest
