// The wizard's trial page and the session folder, with the in-process simulator (faster than
// real time): caliper field validation and the plausibility check, redo and delete, Cancel in
// the middle of a trial, a pulled cable during a trial (banner, reconnect, the trial redone,
// nothing else lost), and a crash (kill -9 of a child process mid-session) followed by resume.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/screenshot.h"

#include "adapters/acquire/session_store.h"
#include "adapters/acquire/sim_source.h"
#include "adapters/formats/session_json.h"
#include "ui/acquisition.h"
#include "ui/connection_panel.h"
#include "ui/main_window.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/session_page.h"
#include "ui/wizard/trial_page.h"

#include <QAreaSeries>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_session {

using namespace accelcal;
using namespace accelcal::ui;

constexpr double kSpeed = 20.0;

/// A main window streaming the simulator, with the wizard on the trial page of a one-rail plan.
struct Rig
{
    explicit Rig(const QString &dir, bool startSession = true)
        : app(&guitest::guiApp()),
          settings(dir + QStringLiteral("/settings.ini"), QSettings::IniFormat), w(&settings)
    {
        w.connectionPanel()->setKind(ConnectionPanel::Kind::Simulator);
        w.connectionPanel()->setSimulatorSpeed(kSpeed);
        w.show();
        EXPECT_TRUE(w.connectSource());
        EXPECT_TRUE(
            QTest::qWaitFor([&] { return w.acquisition()->history().size() > 100; }, 10000));
        if (!startSession)
            return;
        wiz = w.openWizard();
        wiz->sessionPage()->sensorId()->setText(QStringLiteral("SIM-T"));
        wiz->sessionPage()->folder()->setText(dir + QStringLiteral("/session"));
        QComboBox *plan = wiz->sessionPage()->planBox();
        plan->setCurrentIndex(plan->findData(QStringLiteral("one-rail")));
        wiz->next();
        wiz->next();
        EXPECT_EQ(wiz->currentId(), CalibrationWizard::Trials);
        tp = wiz->trialPage();
    }

    /// Runs the current trial up to the caliper step.
    bool toCaliper()
    {
        if (tp->step() != TrialPage::Step::Ready)
            return false;
        tp->startButton()->click();
        return QTest::qWaitFor([&] { return tp->step() == TrialPage::Step::Caliper; }, 20000);
    }
    double simCaliper() const { return w.acquisition()->simulator()->lastCaliperMm(); }
    void type(double mm)
    {
        tp->caliper()->setFocus();
        tp->caliper()->selectAll();
        QTest::keyClicks(tp->caliper(), QString::number(mm, 'f', 2));
        QTest::keyClick(tp->caliper(), Qt::Key_Return);
    }
    bool doTrial()
    {
        const std::size_t before = wiz->context().store.info().trials.size();
        if (!toCaliper()) {
            ADD_FAILURE() << "step " << static_cast<int>(tp->step()) << ": "
                          << tp->message()->text().toStdString();
            return false;
        }
        type(simCaliper());
        return QTest::qWaitFor([&] { return wiz->context().store.info().trials.size() > before; },
                               5000);
    }
    SessionInfo manifest() const { return readSessionFile(wiz->context().store.manifestPath()); }

    QApplication *app;
    QSettings settings;
    MainWindow w;
    CalibrationWizard *wiz = nullptr;
    TrialPage *tp = nullptr;
};

TEST(GuiSession, CaliperFieldIsRangeCheckedAndFarOffReadingsAskToConfirm)
{
    Rig rig(QString::fromStdString(test::scratchDir()));
    ASSERT_TRUE(rig.toCaliper()) << rig.tp->message()->text().toStdString();
    // Below 1 mm (or nothing typed): refused with a message, still asking.
    rig.type(0.5);
    EXPECT_EQ(rig.tp->step(), TrialPage::Step::Caliper);
    EXPECT_TRUE(rig.tp->message()->text().contains(QStringLiteral("from 1 to 2000")));
    // Above the range cannot even be typed.
    rig.tp->caliper()->selectAll();
    QTest::keyClicks(rig.tp->caliper(), QStringLiteral("5000"));
    rig.tp->caliper()->interpretText();
    EXPECT_LE(rig.tp->caliper()->value(), 2000.0);
    // 0.01 mm resolution.
    EXPECT_EQ(rig.tp->caliper()->decimals(), 2);
    // The trial chart shows the slide as the fit sees it: rests, detected motion inside the
    // integrated window, the acceleration along the rail.
    QChart *chart = rig.tp->trialChart()->chart();
    ASSERT_NE(chart, nullptr);
    EXPECT_TRUE(chart->title().contains(QStringLiteral("r01"))) << chart->title().toStdString();
    QStringList names;
    for (QAbstractSeries *series : chart->series())
        names << series->name();
    EXPECT_EQ(names,
              (QStringList{QStringLiteral("rest"), QStringLiteral("integrated"),
                           QStringLiteral("motion detected"), QStringLiteral("along the rail")}));
    auto spanOf = [&](int k) {
        const auto *area = static_cast<QAreaSeries *>(chart->series()[k]);
        const QList<QPointF> p = area->upperSeries()->points();
        return std::make_pair(p[1].x(), p[p.size() - 2].x()); // first band's begin, last's end
    };
    const auto integrated = spanOf(1), detected = spanOf(2), rests = spanOf(0);
    EXPECT_LT(rests.first, integrated.first);
    EXPECT_LE(integrated.first, detected.first);
    EXPECT_GE(integrated.second, detected.second);
    EXPECT_GT(rests.second, integrated.second);
    guitest::screenshot(rig.w.wizard(), QStringLiteral("wizard_3_trial_chart"));
    // Far from the integrated displacement (≈150 mm, within the check's own tolerance of the
    // true distance): confirm or redo, nothing saved yet.
    EXPECT_NEAR(rig.tp->integratedMm(), rig.simCaliper(), rig.tp->plausibleToleranceMm());
    EXPECT_LT(rig.tp->plausibleToleranceMm(), 250.0 - rig.simCaliper());
    rig.type(400.0);
    EXPECT_EQ(rig.tp->step(), TrialPage::Step::Confirm);
    EXPECT_TRUE(rig.manifest().trials.empty());
    rig.tp->redoButton()->click();
    EXPECT_EQ(rig.tp->step(), TrialPage::Step::Ready);
    EXPECT_EQ(rig.tp->current()->id, "r01");
    // Done properly it is saved, with its quality shown.
    ASSERT_TRUE(rig.doTrial());
    const SessionInfo s = rig.manifest();
    ASSERT_EQ(s.trials.size(), 1u);
    EXPECT_EQ(s.trials[0].id, "r01");
    EXPECT_NEAR(s.trials[0].distanceMm, rig.simCaliper(), 1e-9);
    EXPECT_FALSE(rig.tp->table()->item(0, 4)->text().isEmpty());
    // "Use anyway" keeps a confirmed mismatch.
    ASSERT_TRUE(rig.toCaliper());
    rig.type(rig.simCaliper() * 2.0);
    ASSERT_EQ(rig.tp->step(), TrialPage::Step::Confirm);
    rig.tp->useAnywayButton()->click();
    ASSERT_EQ(rig.manifest().trials.size(), 2u);
    EXPECT_NEAR(rig.manifest().trials[1].distanceMm, rig.simCaliper() * 2.0, 0.01);
}

TEST(GuiSession, RedoReplacesATrialAndDeleteRemovesIt)
{
    Rig rig(QString::fromStdString(test::scratchDir()));
    ASSERT_TRUE(rig.doTrial());
    ASSERT_TRUE(rig.doTrial());
    const SessionInfo before = rig.manifest();
    ASSERT_EQ(before.trials.size(), 2u);
    rig.tp->redoTrial("r01");
    EXPECT_EQ(rig.tp->current()->id, "r01");
    ASSERT_TRUE(rig.toCaliper());
    rig.type(rig.simCaliper());
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return rig.manifest().trials[0].tBegin > before.trials[1].tEnd; }, 5000));
    SessionInfo after = rig.manifest();
    ASSERT_EQ(after.trials.size(), 2u);
    EXPECT_EQ(after.trials[1].tBegin, before.trials[1].tBegin); // r02 untouched
    EXPECT_EQ(rig.tp->current()->id, "r03");                    // back to the plan
    // Delete from the table.
    rig.tp->table()->selectRow(1);
    rig.tp->deleteTrial("r02");
    after = rig.manifest();
    ASSERT_EQ(after.trials.size(), 1u);
    EXPECT_EQ(after.trials[0].id, "r01");
    EXPECT_EQ(rig.tp->table()->rowCount(), 1);
    // The session on disk is a valid session the CLI can read.
    EXPECT_NO_THROW(loadSession(rig.wiz->context().store.manifestPath()));
}

TEST(GuiSession, CancelMidTrialClosesAtOnceAndLeavesAResumableSession)
{
    const QString dir = QString::fromStdString(test::scratchDir());
    Rig rig(dir);
    ASSERT_TRUE(rig.doTrial());
    rig.tp->startButton()->click();
    ASSERT_EQ(rig.tp->step(), TrialPage::Step::WaitStill);
    rig.wiz->reject(); // Cancel
    EXPECT_FALSE(rig.wiz->isVisible());
    EXPECT_EQ(rig.w.acquisition()->recorder(), nullptr);
    EXPECT_TRUE(acquire::SessionStore::isUnfinished(dir + QStringLiteral("/session")));
    EXPECT_EQ(rig.settings.value(QStringLiteral("session/open")).toString(),
              QDir(dir + QStringLiteral("/session")).absolutePath());
    EXPECT_TRUE(QTest::qWaitFor([&] { return rig.w.wizard() == nullptr; }, 2000));
    EXPECT_EQ(readSessionFile(dir + QStringLiteral("/session/session.json")).trials.size(), 1u);
}

TEST(GuiSession, UnplugDuringATrialShowsTheBannerReconnectsAndRedoesOnlyThatTrial)
{
    Rig rig(QString::fromStdString(test::scratchDir()));
    ASSERT_TRUE(rig.doTrial());
    const Trial first = rig.manifest().trials.at(0);
    rig.tp->startButton()->click();
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.tp->step() == TrialPage::Step::SlideNow; }, 20000))
        << static_cast<int>(rig.tp->step()) << ": " << rig.tp->message()->text().toStdString();
    // 20 s of device time (1 s here): long enough that the banner is seen before the reconnect
    // on a loaded machine.
    rig.w.acquisition()->simulator()->unplug(20.0);
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.w.banner()->isVisible(); }, 5000));
    EXPECT_TRUE(rig.w.banner()->text().contains(QStringLiteral("reconnecting")));
    EXPECT_TRUE(rig.tp->faultLabel()->isVisible());
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.tp->step() == TrialPage::Step::Ready; }, 5000));
    EXPECT_EQ(rig.tp->current()->id, "r02"); // to be redone
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return rig.w.banner()->text().contains(QStringLiteral("Reconnected")); }, 10000));
    ASSERT_TRUE(rig.doTrial());
    const SessionInfo s = rig.manifest();
    ASSERT_EQ(s.trials.size(), 2u);
    EXPECT_EQ(s.trials[0].tBegin, first.tBegin);
    EXPECT_EQ(s.trials[0].distanceMm, first.distanceMm);
    EXPECT_EQ(s.trials[1].id, "r02");
    // The recording carries the gap; both trials load and segment.
    const LoadedSession ls = loadSession(rig.wiz->context().store.manifestPath());
    EXPECT_GE(ls.samples.gaps.size(), 1u);
}

// The child half of the crash test: records two trials, reports, and waits to be killed.
TEST(GuiSession, CrashChild)
{
    const char *dir = std::getenv("ACCELCAL_CRASH_DIR");
    if (!dir)
        GTEST_SKIP() << "run by CrashThenResumeKeepsEveryCompletedTrial";
    Rig rig(QString::fromLocal8Bit(dir));
    ASSERT_TRUE(rig.doTrial());
    ASSERT_TRUE(rig.doTrial());
    rig.tp->startButton()->click(); // mid-trial when killed
    std::printf("READY\n");
    std::fflush(stdout);
    QTest::qWait(60000); // until killed
}

TEST(GuiSession, CrashThenResumeKeepsEveryCompletedTrial)
{
    guitest::guiApp(); // applicationFilePath() and the event loop, whichever case runs first
    const QString dir = QString::fromStdString(test::scratchDir());
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("ACCELCAL_CRASH_DIR"), dir);
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(),
                {QStringLiteral("--gtest_filter=GuiSession.CrashChild")});
    ASSERT_TRUE(child.waitForStarted());
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            child.waitForReadyRead(10);
            return child.readAllStandardOutput().contains("READY") ||
                   child.state() == QProcess::NotRunning;
        },
        60000));
    ASSERT_EQ(child.state(), QProcess::Running);
    QTest::qWait(300); // more samples reach the disk, then the power goes
    child.kill();      // SIGKILL: no clean-up at all
    child.waitForFinished();

    const QString folder = dir + QStringLiteral("/session");
    ASSERT_TRUE(acquire::SessionStore::isUnfinished(folder));
    const SessionInfo crashed = readSessionFile(folder + QStringLiteral("/session.json"));
    ASSERT_EQ(crashed.trials.size(), 2u);

    Rig rig(dir, false);
    QString offered;
    CalibrationWizard *wiz = rig.w.offerResume([&](const QString &f) {
        offered = f;
        return true;
    });
    ASSERT_NE(wiz, nullptr);
    EXPECT_EQ(offered, QDir(folder).absolutePath());
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::Trials);
    rig.wiz = wiz;
    rig.tp = wiz->trialPage();
    EXPECT_EQ(rig.tp->current()->id, "r03");
    EXPECT_EQ(rig.tp->table()->rowCount(), 2);
    ASSERT_TRUE(rig.doTrial());
    const LoadedSession s = loadSession(wiz->context().store.manifestPath());
    ASSERT_EQ(s.info.trials.size(), 3u);
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(s.info.trials[i].tBegin, crashed.trials[i].tBegin);
        EXPECT_EQ(s.info.trials[i].distanceMm, crashed.trials[i].distanceMm);
    }
    // The new stream continues after the old one on one clock; the old file is kept.
    EXPECT_GT(s.info.trials[2].tBegin, crashed.trials[1].tEnd);
    EXPECT_TRUE(QFile::exists(folder + QStringLiteral("/samples.run-1.csv")));
    // All three trials segment as slides in the recovered recording (the CLI can fit it).
    for (const Trial &t : s.info.trials)
        EXPECT_TRUE(segmentTrial(s.samples, t).ok) << t.id;
}

} // namespace tst_gui_session
