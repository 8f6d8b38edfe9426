// The fit page's joint mode for an uncertain fixture, driven as a user would: tick "Uncertain
// fixture", state the fixture's precision, Refit; the coefficients, the prior-sensitivity table
// and the exported file are those of `accelcal fit --joint --fixture-precision` on the same
// session, and the choice is remembered.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/screenshot.h"
#include "support/wizard_rig.h"
#include "ui/i18n/diagnosis_text.h"
#include "ui/wizard/export_page.h"

#include "adapters/formats/coefficients_json.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include <gtest/gtest.h>

#include <algorithm>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_joint {

using namespace accelcal;
using namespace accelcal::ui;

TEST(GuiJoint, JointModeOnTheFitPageMatchesTheCliAndIsExportedWithItsPrior)
{
    const QString scratch = QString::fromStdString(test::scratchDir());
    guitest::WizardRig rig(scratch, QStringLiteral("JOINT-1"), QStringLiteral("faces"));
    CalibrationWizard *wiz = rig.wiz;
    ASSERT_TRUE(rig.recordAllAndFit());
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
    EXPECT_TRUE(shown.contains(diagnosisText(joint.sensitivity.sentence).toHtmlEscaped()))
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

TEST(GuiFit, EveryOptionOfTheFitPageReachesTheFileTheCliWritesWithTheSameOptions)
{
    const QString scratch = QString::fromStdString(test::scratchDir());
    guitest::WizardRig rig(scratch, QStringLiteral("OPTIONS-1"), QStringLiteral("faces"));
    CalibrationWizard *wiz = rig.wiz;
    ASSERT_TRUE(rig.recordAllAndFit());
    FitPage *page = wiz->fitPage();
    const FitResult plain = *wiz->context().fit;
    ASSERT_TRUE(plain.determined) << plain.refusal;
    // The defaults are `accelcal fit`'s.
    EXPECT_EQ(page->modelBox()->currentData().toString(), QStringLiteral("auto"));
    EXPECT_FALSE(page->robustBox()->isChecked());
    EXPECT_DOUBLE_EQ(page->caliperSpin()->value(), 0.02);
    EXPECT_DOUBLE_EQ(page->targetSpin()->value(), 0.0); // no precision target
    EXPECT_TRUE(page->noiseFile()->text().isEmpty());
    // The ranges are `accelcal fit`'s (fit_ranges): its open ends one shown decimal inside.
    EXPECT_DOUBLE_EQ(page->caliperSpin()->minimum(), 0.001);
    EXPECT_DOUBLE_EQ(page->caliperSpin()->maximum(), 9.999);
    EXPECT_DOUBLE_EQ(page->targetSpin()->minimum(), 0.0); // "none"
    EXPECT_DOUBLE_EQ(page->targetSpin()->maximum(), 9999.99);
    EXPECT_DOUBLE_EQ(page->priorSpin()->minimum(), 0.01);
    EXPECT_DOUBLE_EQ(page->priorSpin()->maximum(), 9.99);
    for (const double v : {page->caliperSpin()->minimum(), page->caliperSpin()->maximum()})
        EXPECT_TRUE(fit_ranges::caliperMm.contains(v)) << v;
    for (const double v : {page->priorSpin()->minimum(), page->priorSpin()->maximum()})
        EXPECT_TRUE(fit_ranges::jointPriorDeg.contains(v)) << v;
    EXPECT_TRUE(fit_ranges::requireUMg.contains(page->targetSpin()->maximum()));

    // A noise file that is not one: the page says which file and what is wrong, and fits
    // nothing with options it cannot read.
    const QString noise = scratch + QStringLiteral("/noise.json");
    {
        QFile f(noise);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"accelcal-noise\", \"version\": 1, \"units\": \"raw units\"}");
    }
    page->noiseFile()->setText(noise);
    QTest::mouseClick(page->refitButton(), Qt::LeftButton);
    EXPECT_FALSE(page->isRunning());
    EXPECT_TRUE(page->summary()->text().contains(QStringLiteral("noise.json")))
        << page->summary()->text().toStdString();
    EXPECT_TRUE(page->summary()->text().contains(QStringLiteral("white_noise_density")))
        << page->summary()->text().toStdString();

    // Every option set away from its default, and refitted.
    {
        QFile f(noise);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write("{\"format\": \"accelcal-noise\", \"version\": 1, \"units\": \"raw units\", "
                "\"white_noise_density\": [6.5, 6.5, 6.5], \"bias_instability\": [0.5, 0.5, 0.5]}");
    }
    page->modelBox()->setCurrentIndex(page->modelBox()->findData(QStringLiteral("linear")));
    QTest::mouseClick(page->robustBox(), Qt::LeftButton);
    page->caliperSpin()->selectAll();
    QTest::keyClicks(page->caliperSpin(), QLocale().toString(0.05, 'f', 3));
    ASSERT_DOUBLE_EQ(page->caliperSpin()->value(), 0.05);
    // A precision target the six faces cannot reach: refused, saying what would reach it.
    page->targetSpin()->selectAll();
    QTest::keyClicks(page->targetSpin(), QLocale().toString(0.5, 'f', 2));
    ASSERT_DOUBLE_EQ(page->targetSpin()->value(), 0.5);
    QTest::mouseClick(page->refitButton(), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return !page->isRunning() && wiz->context().fit.has_value(); }, 60000));
    EXPECT_FALSE(wiz->context().fit->exportable());
    ASSERT_TRUE(wiz->context().fit->precisionShortfall.has_value());
    EXPECT_NE(wiz->context().fit->precisionShortfall->english().find("above the 0.5 mg required"),
              std::string::npos)
        << wiz->context().fit->precisionShortfall->english();
    guitest::screenshot(wiz, QStringLiteral("wizard_4_fit_target"));
    // One it reaches.
    page->targetSpin()->selectAll();
    QTest::keyClicks(page->targetSpin(), QLocale().toString(50.0, 'f', 2));
    ASSERT_DOUBLE_EQ(page->targetSpin()->value(), 50.0);
    QTest::mouseClick(page->refitButton(), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return !page->isRunning() && wiz->context().fit.has_value(); }, 60000));
    const FitResult &f = *wiz->context().fit;
    ASSERT_TRUE(f.determined) << f.refusal;
    EXPECT_EQ(f.variant, ModelVariant::Linear);
    EXPECT_FALSE(f.model.theta == plain.model.theta);
    guitest::screenshot(wiz, QStringLiteral("wizard_4_fit_options"));

    ASSERT_TRUE(rig.next(CalibrationWizard::Export));
    QString error;
    const bool valid = f.exportable();
    if (!valid)
        wiz->exportPage()->forceBox()->setChecked(true);
    ASSERT_TRUE(wiz->exportPage()->exportNow(error)) << error.toStdString();
    const QString manifest = wiz->context().store.manifestPath();
    const QString expectedCommand =
        QStringLiteral("accelcal fit \"%1\" --model linear --robust --caliper-resolution 0.05 "
                       "--require-u 50 --noise \"%2\" -o coefficients.json")
            .arg(manifest, noise);
    // The command the page shows (in its status line, after the export).
    const QString shown = wiz->exportPage()->reproduceCommand();
    bool commandShown = false;
    for (const QLabel *l : wiz->exportPage()->findChildren<QLabel *>())
        commandShown = commandShown || l->text().contains(shown);
    EXPECT_TRUE(commandShown) << shown.toStdString();
    EXPECT_TRUE(shown.startsWith(expectedCommand)) << shown.toStdString();

    // The command the page shows, run as shown (words split as a shell splits them, -o pointed
    // into the scratch folder), writes the same file byte for byte.
    const std::string cliOut = test::scratchDir() + "/cli.json";
    std::vector<std::string> args;
    {
        std::string word;
        bool quoted = false, inWord = false;
        for (const QChar c : shown) {
            if (c == QLatin1Char('"')) {
                quoted = !quoted;
                inWord = true;
            } else if (c == QLatin1Char(' ') && !quoted) {
                if (inWord)
                    args.push_back(word);
                word.clear();
                inWord = false;
            } else {
                word += QString(c).toStdString();
                inWord = true;
            }
        }
        if (inWord)
            args.push_back(word);
    }
    ASSERT_GE(args.size(), 4u);
    ASSERT_EQ(args.front(), "accelcal");
    args.erase(args.begin());
    const auto o = std::find(args.begin(), args.end(), "-o");
    ASSERT_NE(o, args.end());
    ASSERT_NE(o + 1, args.end());
    EXPECT_EQ(*(o + 1), "coefficients.json");
    *(o + 1) = cliOut;
    EXPECT_EQ(std::count(args.begin(), args.end(), "--force"), valid ? 0 : 1);
    std::string argsText;
    for (const std::string &a : args)
        argsText += " [" + a + "]";
    const test::CliResult cli = test::runCli(args);
    ASSERT_EQ(cli.exitCode, 0) << cli.err << "\nthe words:" << argsText;
    const std::string gui =
        test::textWithoutCreationTime(wiz->exportPage()->path()->text().toStdString());
    EXPECT_NE(gui.find("\"robust\": true"), std::string::npos) << gui;
    EXPECT_NE(gui.find("\"noise_model\""), std::string::npos) << gui;
    EXPECT_EQ(gui, test::textWithoutCreationTime(cliOut));

    // The options are remembered for the next session.
    EXPECT_EQ(rig.settings.value(QStringLiteral("fit/model")).toString(), QStringLiteral("linear"));
    EXPECT_TRUE(rig.settings.value(QStringLiteral("fit/robust")).toBool());
    EXPECT_DOUBLE_EQ(rig.settings.value(QStringLiteral("fit/caliperMm")).toDouble(), 0.05);
    EXPECT_DOUBLE_EQ(rig.settings.value(QStringLiteral("fit/requireUMg")).toDouble(), 50.0);
    EXPECT_EQ(rig.settings.value(QStringLiteral("fit/noiseModel")).toString(), noise);
}

} // namespace tst_gui_joint
