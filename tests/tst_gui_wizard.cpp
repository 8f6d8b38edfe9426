// The whole wizard driven by QTest through the full recommended plan against the virtual
// serial device on an in-process pty (faster than real time): the simulator performs the
// slides and reports the caliper value, the test types it. The exported coefficients must
// match the simulator's truth within the reported uncertainty, and `accelcal fit` on the
// exported session must give the same coefficients. Screenshots of every page are written to
// the build folder.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/screenshot.h"

#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/session_json.h"
#include "ui/acquisition.h"
#include "ui/connection_panel.h"
#include "ui/live_chart.h"
#include "ui/main_window.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/fit_page.h"
#include "ui/wizard/fit_runner.h"
#include "ui/wizard/session_page.h"
#include "ui/wizard/trial_page.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QTabWidget>
#include <QTableWidget>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <map>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_wizard {

using namespace accelcal;
using namespace accelcal::ui;

/// σ of f_r(E) from the covariance of vec(Θ) (column-major: index = col·3 + row).
double outputSigma(const FitResult &f, const Vec3 &e, int r)
{
    const Regressor phi = regressor(e);
    double v = 0.0;
    for (int j = 0; j < 10; ++j)
        for (int k = 0; k < 10; ++k)
            v += phi[j] * phi[k] * f.covariance(j * 3 + r, k * 3 + r);
    return std::sqrt(std::max(0.0, v));
}

TEST(GuiWizard, FullRecommendedPlanOverPtyMatchesTruthAndTheCli)
{
    guitest::guiApp();
    acquire::SimDeviceOptions dopt;
    dopt.rateHz = 100.0;
    dopt.seed = 7;
    // The real part and hand: an MPU-6050 at its datasheet noise (65.5 counts at 100 Hz), slid
    // by the gentle operator (smooth slides of 0.8–3 s that the variance alone cannot see).
    ASSERT_EQ(dopt.truth.noise, 65.5);
    ASSERT_EQ(dopt.op, sim::OperatorKind::Gentle);
    // A linear truth satisfies the fit's "1 g sphere" convention (trace S = 0), so every one of
    // the 30 coefficients can be compared with the truth; the poses check the outputs too.
    dopt.truth.quadratic = false;
    guitest::PtyDevice dev(dopt, 25.0);
    ASSERT_TRUE(dev.ok()) << dev.error();

    const QString scratch = QString::fromStdString(test::scratchDir());
    QSettings settings(scratch + QStringLiteral("/settings.ini"), QSettings::IniFormat);
    MainWindow w(&settings);
    w.show();
    w.connectionPanel()->setKind(ConnectionPanel::Kind::Serial);
    w.connectionPanel()->setSerialPort(QString::fromStdString(dev.path()));
    ASSERT_TRUE(w.connectSource());
    ASSERT_TRUE(QTest::qWaitFor([&] { return w.acquisition()->history().size() > 300; }, 20000));
    QTest::qWait(1200); // a full second of rates in the status bar
    guitest::screenshot(&w, QStringLiteral("main_window"));

    CalibrationWizard *wiz = w.openWizard();
    SessionPage *sp = wiz->sessionPage();
    sp->sensorId()->setText(QStringLiteral("PTY-SIM-7"));
    sp->folder()->setText(scratch + QStringLiteral("/session"));
    sp->planBox()->setCurrentIndex(sp->planBox()->findData(QStringLiteral("recommended")));
    // A serial device says nothing of its part: the technician names it.
    ASSERT_EQ(sp->part()->currentData().toString(), QString());
    sp->part()->setCurrentIndex(sp->part()->findData(QStringLiteral("mpu6050")));
    ASSERT_GT(sp->part()->currentIndex(), 0);
    guitest::screenshot(wiz, QStringLiteral("wizard_1_session"));
    wiz->next();
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::Plan);
    guitest::screenshot(wiz, QStringLiteral("wizard_2_plan"));
    wiz->next();
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::Trials);

    TrialPage *tp = wiz->trialPage();
    // The simulator follows the prompts: it slides when told to slide now.
    QObject::connect(tp, &TrialPage::stepChanged, tp, [&](TrialPage::Step s) {
        const PlannedTrial *t = tp->current();
        if (!t)
            return;
        if (s == TrialPage::Step::SlideNow)
            dev.slide(t->distanceMm, t->durationS);
    });
    int trials = 0, redos = 0;
    bool shotTrial = false;
    while (tp->step() != TrialPage::Step::AllDone) {
        ASSERT_EQ(tp->step(), TrialPage::Step::Ready) << tp->message()->text().toStdString();
        const std::string id = tp->current()->id;
        const bool slide = tp->current()->kind == TrialKind::Slide;
        const int slidesBefore = dev.slidesFinished();
        // The technician mounts the fixture, then presses Start: wait until the new pose is in
        // the data the application has seen.
        dev.pose(tp->current()->placement.R);
        ASSERT_TRUE(QTest::qWaitFor(
            [&] { return dev.poseT() >= 0.0 && w.acquisition()->now() > dev.poseT() + 0.2; },
            10000));
        QTest::keyClick(wiz, Qt::Key_Return); // keyboard only: Enter starts the trial
        ASSERT_NE(tp->step(), TrialPage::Step::Ready);
        // A trial the segmentation rejects (at MPU-6050 noise a χ² excursion in a rest now and
        // then splits a slide in two) goes back to Ready with the same id: the technician reads
        // the reason and redoes it. A few in 84 are a bench's life; more would be a defect.
        auto aborted = [&] {
            return tp->step() == TrialPage::Step::Ready && tp->current() && tp->current()->id == id;
        };
        auto redo = [&] {
            ++redos;
            std::cout << id << " redone: " << tp->message()->text().toStdString() << "\n";
        };
        if (slide) {
            ASSERT_TRUE(QTest::qWaitFor(
                [&] { return tp->step() == TrialPage::Step::Caliper || aborted(); }, 30000))
                << id << ": " << tp->message()->text().toStdString()
                << " / device: " << dev.lastReply() << " rest "
                << w.acquisition()->stillness().restLevel() << " var "
                << w.acquisition()->stillness().lastVariance() << " hist "
                << w.acquisition()->history().size() << " t " << w.acquisition()->now();
            if (aborted()) {
                redo();
                ASSERT_LE(redos, 3);
                continue;
            }
            ASSERT_TRUE(QTest::qWaitFor([&] { return dev.slidesFinished() > slidesBefore; }, 5000));
            if (!shotTrial) {
                guitest::screenshot(wiz, QStringLiteral("wizard_3_trial_caliper"));
                shotTrial = true;
            }
            tp->caliper()->setFocus();
            tp->caliper()->selectAll();
            QTest::keyClicks(tp->caliper(), QString::number(dev.caliper(), 'f', 2));
            QTest::keyClick(tp->caliper(), Qt::Key_Return);
        }
        ASSERT_TRUE(QTest::qWaitFor(
            [&] {
                return tp->step() == TrialPage::Step::AllDone || aborted() ||
                       (tp->step() == TrialPage::Step::Ready && tp->current()->id != id);
            },
            30000))
            << id << ": " << tp->message()->text().toStdString() << " step "
            << static_cast<int>(tp->step());
        if (aborted()) {
            redo();
            ASSERT_LE(redos, 3);
            continue;
        }
        ++trials;
        ASSERT_LT(trials, 100);
    }
    EXPECT_EQ(trials, 84);
    guitest::screenshot(wiz, QStringLiteral("wizard_3_trial_all_done"));

    wiz->next();
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::Fit);
    ASSERT_TRUE(QTest::qWaitFor([&] { return !wiz->fitPage()->isRunning(); }, 60000));
    QTest::qWait(50);
    const FitResult fit = *wiz->context().fit;
    ASSERT_TRUE(fit.determined) << fit.refusal;
    guitest::screenshot(wiz, QStringLiteral("wizard_4_fit"));
    // The datasheet figures, the first tab: the sensitivity of each axis against the truth's,
    // g·T⁻¹ of the simulated linear part (computed here), within 4σ of what the page prints.
    FitPage *fp = wiz->fitPage();
    EXPECT_EQ(fp->resultTabs()->currentIndex(), 0);
    QTableWidget *ds = fp->datasheet();
    ASSERT_GE(ds->rowCount(), 7);
    ASSERT_EQ(ds->columnCount(), 5);
    EXPECT_EQ(ds->item(0, 0)->text(), QStringLiteral("Sensitivity (LSB/g)"));
    EXPECT_EQ(ds->item(1, 0)->text(), QStringLiteral("Deviation from nominal 16384 (%)"));
    EXPECT_EQ(ds->item(1, 4)->text(), QStringLiteral("±3 %"));
    EXPECT_EQ(ds->item(3, 0)->text(), QStringLiteral("Zero-g offset (mg)"));
    const Mat3 sensTrue = 9.80665 * dev.truth().model.T().inverse();
    const Vec3 e0True = -dev.truth().model.T().inverse() * dev.truth().model.b();
    for (int i = 0; i < 3; ++i) {
        const QStringList s = ds->item(0, i + 1)->text().split(QStringLiteral(" ± "));
        ASSERT_EQ(s.size(), 2) << ds->item(0, i + 1)->text().toStdString();
        const double value = s[0].toDouble(), sigma = s[1].toDouble();
        EXPECT_GT(sigma, 0.0);
        EXPECT_NEAR(value, sensTrue(i, i), 4.0 * sigma + 0.1) << "axis " << i;
        const QStringList o = ds->item(2, i + 1)->text().split(QStringLiteral(" ± "));
        ASSERT_EQ(o.size(), 2);
        EXPECT_NEAR(o[0].toDouble(), e0True[i], 4.0 * o[1].toDouble() + 0.1) << "axis " << i;
    }
    EXPECT_TRUE(fp->datasheetNotes()->text().contains(QStringLiteral("mpu6050 datasheet")))
        << fp->datasheetNotes()->text().toStdString();
    EXPECT_TRUE(fp->datasheetNotes()->text().contains(QStringLiteral("Non-orthogonality")));
    // The raw matrices are one tab away.
    fp->resultTabs()->setCurrentIndex(1);
    guitest::screenshot(wiz, QStringLiteral("wizard_4_fit_raw"));
    EXPECT_EQ(fp->coefficients()->item(0, 0)->text().split(QStringLiteral(" ± ")).size(), 2);
    // The expanded uncertainty (k = 2), the third tab: per axis at 1 g and over the session's
    // range, its budget by source and the temperature it holds over; checked below against
    // `accelcal fit --json` on the exported session. The worst at 1 g heads the summary too.
    fp->resultTabs()->setCurrentIndex(2);
    guitest::screenshot(wiz, QStringLiteral("wizard_4_fit_uncertainty"));
    const QTableWidget *ut = fp->uncertainty();
    ASSERT_EQ(ut->columnCount(), 4);
    ASSERT_GE(ut->rowCount(), 9);
    EXPECT_TRUE(ut->isVisible());
    auto cell = [&](int r, int c) { return ut->item(r, c) ? ut->item(r, c)->text() : QString(); };
    EXPECT_EQ(cell(0, 0), QStringLiteral("U (k = 2) at 1 g, worst"));
    EXPECT_EQ(cell(1, 0), QStringLiteral("U (k = 2) at 1 g, RMS"));
    EXPECT_TRUE(cell(2, 0).startsWith(QStringLiteral("U (k = 2) over the session's ")))
        << cell(2, 0).toStdString();
    EXPECT_TRUE(cell(2, 0).endsWith(QStringLiteral(" g, worst")));
    std::map<QString, int> budgetRow;
    for (int r = 0; r < ut->rowCount(); ++r)
        if (cell(r, 0).startsWith(QStringLiteral("Budget at 1 g: ")))
            budgetRow[cell(r, 0).mid(15)] = r;
    for (const char *source : {"sensor noise", "fixture placement", "caliper", "model error"})
        EXPECT_TRUE(budgetRow.count(QLatin1String(source))) << source;
    const QString summaryText = fp->summary()->text();
    const QString uncertaintyNotes = fp->uncertaintyNotes()->text();
    EXPECT_FALSE(fp->uncertaintyWarning()->isVisible()); // a valid calibration
    EXPECT_TRUE(summaryText.contains(
        QStringLiteral("Expanded uncertainty U (k = 2) at 1 g, worst: x %1 mg, y %2 mg, z %3 mg. ")
            .arg(cell(0, 1), cell(0, 2), cell(0, 3))))
        << summaryText.toStdString();
    EXPECT_TRUE(summaryText.contains(QStringLiteral("Temperature of the rests used: ")));
    EXPECT_TRUE(uncertaintyNotes.contains(
        QStringLiteral("Expanded uncertainty of the calibrated output per fixture axis")));
    EXPECT_TRUE(uncertaintyNotes.contains(QStringLiteral("Temperature of the rests used: ")));
    // What the page shows, to compare with `fit --json` once the session is exported.
    std::vector<std::array<QString, 3>> shownRows;
    for (int r = 0; r < 4; ++r)
        shownRows.push_back({cell(r, 1), cell(r, 2), cell(r, 3)});
    std::array<QString, 3> shownFixture{};
    if (budgetRow.count(QStringLiteral("fixture placement")))
        for (int a = 0; a < 3; ++a)
            shownFixture[static_cast<std::size_t>(a)] =
                cell(budgetRow[QStringLiteral("fixture placement")], a + 1);
    fp->resultTabs()->setCurrentIndex(0);
    wiz->next();
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::Export);
    guitest::screenshot(wiz, QStringLiteral("wizard_5_export"));
    const QString coeffPath = wiz->exportPage()->path()->text();
    const QString manifest = wiz->context().store.manifestPath();
    QTest::keyClick(wiz, Qt::Key_Return); // Finish
    ASSERT_TRUE(QTest::qWaitFor([&] { return w.wizard() == nullptr; }, 5000));
    EXPECT_FALSE(acquire::SessionStore::isUnfinished(scratch + QStringLiteral("/session")));

    // Against the truth: every coefficient within 4σ, and f on every rest pose within 4σ.
    const CoefficientsFile c = readCoefficientsFile(coeffPath);
    const sim::SensorTruth &truth = dev.truth();
    ASSERT_TRUE(c.sigma.has_value());
    Eigen::Matrix<double, 30, 1> d;
    for (int r = 0; r < 3; ++r)
        for (int j = 0; j < 10; ++j) {
            const double err = c.model.theta(r, j) - truth.model.theta(r, j);
            const double sd = (*c.sigma)(r, j);
            EXPECT_LE(std::abs(err), 4.0 * sd + 1e-12 * std::abs(truth.model.theta(r, j)))
                << "Θ(" << r << "," << j << ") " << parameterName(j * 3 + r);
            EXPECT_NEAR(sd, std::sqrt(fit.covariance(j * 3 + r, j * 3 + r)), 1e-9 * sd);
            d[j * 3 + r] = err;
        }
    // Jointly: the error's χ² against the full covariance, over the directions the fit
    // determines (the pinned model's convention removes one). The coefficients are strongly
    // correlated (T with b), so a count of those beyond 2σ has a far wider spread than a
    // binomial's; this session's timing is set by the real-time pty, so no count is fixed.
    // The bound is χ²(k) at p = 1e-5 (Wilson–Hilferty), with the coverage the accuracy matrix
    // measures for this cell (94 % within 2σ: σ about 10 % optimistic) still passing.
    // In units of each coefficient's σ (raw units span ten decades between b and A).
    const Eigen::Matrix<double, 30, 1> sd = fit.covariance.diagonal().cwiseSqrt();
    const Mat30 corr =
        sd.cwiseInverse().asDiagonal() * fit.covariance * sd.cwiseInverse().asDiagonal();
    const Eigen::Matrix<double, 30, 1> z = d.cwiseQuotient(sd);
    const Eigen::SelfAdjointEigenSolver<Mat30> eig(corr);
    const double lmax = eig.eigenvalues().maxCoeff();
    double chi2 = 0.0;
    int k = 0;
    for (int i = 0; i < 30; ++i)
        if (eig.eigenvalues()[i] > 1e-10 * lmax) {
            const double p = eig.eigenvectors().col(i).dot(z);
            chi2 += p * p / eig.eigenvalues()[i];
            ++k;
        }
    // The pinned model's convention fixes one combination per output axis (S·E2 + b on the 1 g
    // sphere); the others are all determined.
    EXPECT_EQ(k, fit.variant == ModelVariant::QuadraticSpherePinned ? 27 : 30);
    const double h = 2.0 / (9.0 * k), q = 4.265; // one-sided normal quantile at 1e-5
    const double chi2Bound = k * std::pow(1.0 - h + q * std::sqrt(h), 3);
    EXPECT_LE(chi2, chi2Bound) << "k " << k;
    std::cout << "coefficient error chi2 " << chi2 << " over " << k << " directions (bound "
              << chi2Bound << ")\n";
    const LoadedSession s = loadSession(manifest);
    ASSERT_EQ(s.info.trials.size(), 84u);
    int checked = 0;
    for (const Trial &t : s.info.trials) {
        const std::size_t i0 = s.samples.lowerBound(t.tBegin), i1 = i0 + 30;
        Vec3 e = Vec3::Zero();
        for (std::size_t i = i0; i < i1; ++i)
            e += s.samples.e[i];
        e /= 30.0;
        const Vec3 df = c.model.apply(e) - truth.model.apply(e);
        for (int r = 0; r < 3; ++r)
            EXPECT_LE(std::abs(df[r]), 4.0 * outputSigma(fit, e, r) + 2e-3)
                << t.id << " axis " << r;
        ++checked;
    }
    EXPECT_EQ(checked, 84);

    // `accelcal fit` on the exported session reproduces the coefficients exactly.
    const QString cliOut = scratch + QStringLiteral("/cli_coefficients.json");
    const test::CliResult cli =
        test::runCli({"fit", manifest.toStdString(), "-o", cliOut.toStdString()});
    ASSERT_EQ(cli.exitCode, 0) << cli.err;
    const CoefficientsFile cc = readCoefficientsFile(cliOut);
    EXPECT_EQ(cc.model.kind, c.model.kind);
    EXPECT_TRUE(cc.model.theta == c.model.theta);
    EXPECT_TRUE(*cc.sigma == *c.sigma);

    // The expanded uncertainty the fit page showed is the one `accelcal fit --json` states, to
    // the digits shown; and so is the temperature of the rests.
    const test::CliResult js = test::runCli({"fit", manifest.toStdString(), "--json"});
    ASSERT_EQ(js.exitCode, 0) << js.err;
    const QJsonObject jo = QJsonDocument::fromJson(QByteArray::fromStdString(js.out)).object();
    const QJsonArray records = jo[QStringLiteral("expanded_uncertainty")].toArray();
    ASSERT_EQ(records.size(), 6);
    const char *const keys[4][2] = {
        {"1g", "worst_mg"}, {"1g", "rms_mg"}, {"session", "worst_mg"}, {"session", "rms_mg"}};
    for (int row = 0; row < 4; ++row)
        for (int a = 0; a < 3; ++a) {
            const QJsonObject rec = records[(row < 2 ? 0 : 3) + a].toObject();
            ASSERT_EQ(rec[QStringLiteral("range")].toString(), QLatin1String(keys[row][0]));
            const double mg = rec[QLatin1String(keys[row][1])].toDouble();
            EXPECT_EQ(shownRows[static_cast<std::size_t>(row)][static_cast<std::size_t>(a)],
                      QString::number(mg, 'f', mg < 10.0 ? 2 : 1))
                << "row " << row << " axis " << a;
            if (row != 0)
                continue;
            for (const QJsonValue &b : rec[QStringLiteral("budget")].toArray())
                if (b[QStringLiteral("source")].toString() == QStringLiteral("fixture")) {
                    const double share = b[QStringLiteral("fraction")].toDouble();
                    EXPECT_EQ(shownFixture[static_cast<std::size_t>(a)],
                              share < 0.005
                                  ? QStringLiteral("<1 %")
                                  : QStringLiteral("%1 %").arg(std::lround(100.0 * share)))
                        << "axis " << a;
                }
        }
    const QJsonObject temp = jo[QStringLiteral("temperature")].toObject();
    const QString expectedTemperature =
        temp[QStringLiteral("recorded")].toBool()
            ? QStringLiteral("Temperature of the rests used: %1–%2 °C (mean %3 °C); U holds over "
                             "this range.")
                  .arg(temp[QStringLiteral("min_c")].toDouble(), 0, 'f', 1)
                  .arg(temp[QStringLiteral("max_c")].toDouble(), 0, 'f', 1)
                  .arg(temp[QStringLiteral("mean_c")].toDouble(), 0, 'f', 1)
            : QStringLiteral("Temperature of the rests used: temperature not recorded");
    EXPECT_TRUE(summaryText.contains(expectedTemperature)) << summaryText.toStdString();
    EXPECT_TRUE(uncertaintyNotes.contains(expectedTemperature.toHtmlEscaped()))
        << uncertaintyNotes.toStdString();
}

/// The wizard's fit of `manifest`, as the fit page starts it.
FitOutcome runFit(const QString &manifest)
{
    FitRunner runner;
    bool done = false;
    QObject::connect(&runner, &FitRunner::finished, [&] { done = true; });
    runner.start(manifest, SessionFitRequest{});
    EXPECT_TRUE(QTest::qWaitFor([&] { return done; }, 60000));
    return runner.outcome();
}

TEST(GuiWizard, TheFitRefusesAWindowUnderTwoTrialIdsAndNamesOverlaps)
{
    guitest::guiApp();
    const std::string dir = test::scratchDir() + "/sim";
    ASSERT_EQ(test::runCli({"simulate", "--out", dir, "--seed", "3"}).exitCode, 0);
    const QString manifest = QString::fromStdString(dir + "/session.json");
    SessionInfo s = readSessionFile(manifest);
    const std::string first = s.trials[0].id;
    Trial copy = s.trials[0];
    copy.id = "late";
    copy.tBegin += 1.0;
    s.trials.push_back(copy);
    QString error;
    ASSERT_TRUE(writeSessionFile(manifest, s, error)) << error.toStdString();
    FitOutcome o = runFit(manifest);
    ASSERT_TRUE(o.loaded) << o.error.toStdString();
    ASSERT_EQ(o.warnings.size(), 1u);
    EXPECT_EQ(o.warnings[0].rfind("trials '" + first + "' and 'late' overlap by", 0), 0u)
        << o.warnings[0];
    s.trials.back().tBegin = s.trials[0].tBegin;
    ASSERT_TRUE(writeSessionFile(manifest, s, error)) << error.toStdString();
    o = runFit(manifest);
    EXPECT_FALSE(o.loaded);
    EXPECT_NE(o.error.toStdString().find("trials '" + first + "' and 'late' use the same samples"),
              std::string::npos)
        << o.error.toStdString();
}

} // namespace tst_gui_wizard
