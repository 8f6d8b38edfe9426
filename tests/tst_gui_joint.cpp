// The fit page's joint mode for an uncertain fixture, driven as a user would: tick "Uncertain
// fixture", state the fixture's precision, Refit; the coefficients, the prior-sensitivity table
// and the exported file are those of `accelcal fit --joint --fixture-precision` on the same
// session, and the choice is remembered.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/screenshot.h"
#include "support/wizard_rig.h"
#include "ui/wizard/export_page.h"

#include "core/formats/coefficients_json.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QJsonObject>
#include <QLabel>
#include <QPushButton>

#include <gtest/gtest.h>

using namespace accelcal;
using namespace accelcal::ui;

TEST(GuiJoint, JointModeOnTheFitPageMatchesTheCliAndIsExportedWithItsPrior)
{
    const QString scratch = QString::fromStdString(test::scratchDir());
    guitest::WizardRig rig(scratch, QStringLiteral("JOINT-1"), QStringLiteral("faces"));
    CalibrationWizard *wiz = rig.wiz;
    ASSERT_TRUE(rig.next(CalibrationWizard::Plan));
    ASSERT_TRUE(rig.next(CalibrationWizard::Trials));
    ASSERT_TRUE(rig.runAllTrials());
    ASSERT_TRUE(rig.toFit());
    FitPage *page = wiz->fitPage();

    // First the plain fit: joint mode is off by default and no sensitivity is shown.
    EXPECT_FALSE(page->jointBox()->isChecked());
    EXPECT_FALSE(page->priorSpin()->isEnabled());
    EXPECT_FALSE(wiz->context().joint.has_value());
    EXPECT_TRUE(page->sensitivity()->isHidden());
    const FitResult plain = *wiz->context().fit;
    ASSERT_TRUE(plain.determined) << plain.refusal;

    // The user ticks the box, states 0.2°, and refits.
    QTest::mouseClick(page->jointBox(), Qt::LeftButton);
    ASSERT_TRUE(page->jointBox()->isChecked());
    EXPECT_TRUE(page->priorSpin()->isEnabled());
    page->priorSpin()->selectAll();
    QTest::keyClicks(page->priorSpin(), QLocale().toString(0.2, 'f', 2));
    ASSERT_DOUBLE_EQ(page->priorSpin()->value(), 0.2);
    QTest::mouseClick(page->refitButton(), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return !page->isRunning() && wiz->context().fit.has_value(); }, 60000));
    ASSERT_TRUE(wiz->context().joint.has_value());
    const JointResult &joint = *wiz->context().joint;
    ASSERT_TRUE(joint.fit.determined) << joint.fit.refusal;
    EXPECT_EQ(joint.normRows, 6);
    EXPECT_DOUBLE_EQ(joint.fit.fixturePrecisionDeg, 0.2);
    EXPECT_FALSE(joint.fit.model.theta == plain.model.theta); // another estimator ran
    EXPECT_FALSE(page->sensitivity()->isHidden());
    const QString shown = page->sensitivity()->text();
    EXPECT_TRUE(shown.contains(QStringLiteral("fixture prior 0.2°"))) << shown.toStdString();
    EXPECT_TRUE(shown.contains(QString::fromStdString(joint.sensitivity.sentence).toHtmlEscaped()))
        << shown.toStdString();
    EXPECT_TRUE(page->isComplete());
    guitest::screenshot(wiz, QStringLiteral("wizard_4_fit_joint"));

    // Export: the file is the joint one, and `accelcal fit --joint` gives it bit for bit.
    ASSERT_TRUE(rig.next(CalibrationWizard::Export));
    const auto saysJointCommand = [&] {
        for (const QLabel *l : wiz->exportPage()->findChildren<QLabel *>())
            if (l->text().contains(QStringLiteral("--joint --fixture-precision 0.2 -o")))
                return true;
        return false;
    };
    EXPECT_TRUE(saysJointCommand()); // how to reproduce it from the files
    QString error;
    // Six faces at this sensor's noise are not a valid calibration (`fit --joint` refuses them
    // too, hence its --force below): the page refuses until "Export anyway" is ticked.
    const bool valid = joint.fit.exportable();
    if (!valid) {
        EXPECT_TRUE(wiz->exportPage()->forceBox()->isVisible());
        EXPECT_FALSE(wiz->exportPage()->exportNow(error));
        EXPECT_FALSE(QFile::exists(wiz->exportPage()->path()->text()));
        wiz->exportPage()->forceBox()->setChecked(true);
    }
    ASSERT_TRUE(wiz->exportPage()->exportNow(error)) << error.toStdString();
    const CoefficientsFile gui = readCoefficientsFile(wiz->exportPage()->path()->text());
    EXPECT_EQ(gui.forced.isEmpty(), valid);
    EXPECT_EQ(gui.fit.value(QStringLiteral("method")).toString(), QStringLiteral("joint"));
    EXPECT_DOUBLE_EQ(gui.fit.value(QStringLiteral("fixture_prior_deg")).toDouble(), 0.2);
    const QString manifest = wiz->context().store.manifestPath();
    const std::string cliOut = test::scratchDir() + "/cli.json";
    const test::CliResult cli =
        test::runCli({"fit", manifest.toStdString(), "--joint", "--fixture-precision", "0.2",
                      "--force", "-o", cliOut});
    ASSERT_EQ(cli.exitCode, 0) << cli.err;
    const CoefficientsFile c = readCoefficientsFile(QString::fromStdString(cliOut));
    EXPECT_TRUE(c.model.theta == gui.model.theta);
    EXPECT_EQ(c.forced, gui.forced); // the same diagnosis, when forced
    ASSERT_TRUE(c.sigma && gui.sigma);
    EXPECT_TRUE(*c.sigma == *gui.sigma);
    EXPECT_EQ(c.fit.value(QStringLiteral("prior_dependence")),
              gui.fit.value(QStringLiteral("prior_dependence")));

    // The choice is remembered for the next session.
    EXPECT_TRUE(rig.settings.value(QStringLiteral("fit/joint")).toBool());
    EXPECT_DOUBLE_EQ(rig.settings.value(QStringLiteral("fit/fixturePrecisionDeg")).toDouble(), 0.2);
}
