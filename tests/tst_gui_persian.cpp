// The wizard in Persian, offscreen: the language chosen through ACCELCAL_LANG as the GUI does,
// right-to-left layout, and every page (session, plan, a trial, fit, export) checked against the
// translation file: each page's title appears translated (from the installed .qm), and no
// visible label or button still shows an English source text that has a Persian translation.
// Screenshots wizard_*_fa.png go to the build folder.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/latin_words.h"
#include "support/screenshot.h"
#include "support/wizard_rig.h"

#include "adapters/acquire/session_store.h"
#include "adapters/acquire/sim_source.h"
#include "ui/i18n/diagnosis_text.h"
#include "ui/i18n/language.h"
#include "ui/main_window.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/plan_page.h"

#include <QAbstractButton>
#include <QDir>
#include <QFile>
#include <QHash>
#include <QLabel>
#include <QListWidget>
#include <QSettings>
#include <QXmlStreamReader>

#include <gtest/gtest.h>

#include <set>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_persian {

using namespace accelcal;
using namespace accelcal::ui;

/// translations/accelcal_fa.ts: source → Persian, and "context|source" → Persian.
struct Catalogue
{
    QHash<QString, QString> bySource, byContext;
};

Catalogue persianCatalogue()
{
    Catalogue out;
    QFile f(QStringLiteral(ACCELCAL_SOURCE_DIR "/translations/accelcal_fa.ts"));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&f);
    QString context, source;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == QLatin1String("name"))
            context = xml.readElementText();
        else if (xml.name() == QLatin1String("source"))
            source = xml.readElementText();
        else if (xml.name() == QLatin1String("translation")) {
            const QString t = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            out.bySource.insert(source, t);
            out.byContext.insert(context + QLatin1Char('|') + source, t);
        }
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_GT(out.bySource.size(), 500);
    return out;
}

/// Checks the current page of `wiz` in Persian and saves its screenshot as `name`.
void checkPage(CalibrationWizard *wiz, const Catalogue &fa, const QString &title,
               const QString &name)
{
    // The context tr() uses for the page's strings: its class name.
    const char *context = wiz->currentPage()->metaObject()->className();
    SCOPED_TRACE(name.toStdString());
    guitest::screenshot(wiz, name);
    EXPECT_EQ(wiz->layoutDirection(), Qt::RightToLeft);
    EXPECT_EQ(wiz->currentPage()->layoutDirection(), Qt::RightToLeft);
    const QStringList texts = guitest::visibleTexts(wiz);
    // The title as the installed translator gives it, different from the English source.
    const QString translated = QCoreApplication::translate(context, title.toUtf8().constData());
    EXPECT_NE(translated, title);
    EXPECT_EQ(translated, fa.byContext.value(QLatin1String(context) + QLatin1Char('|') + title));
    EXPECT_TRUE(texts.contains(translated)) << texts.join(QStringLiteral(" | ")).toStdString();
    // The wizard's own buttons are ours (translated), not Qt's English defaults.
    const QString next =
        QCoreApplication::translate(CalibrationWizard::staticMetaObject.className(), "&Next >");
    EXPECT_NE(next, QStringLiteral("&Next >"));
    EXPECT_EQ(wiz->buttonText(QWizard::NextButton), next);
    for (const QString &t : texts) {
        const auto it = fa.bySource.constFind(t);
        EXPECT_FALSE(it != fa.bySource.constEnd() && *it != t)
            << "untranslated: " << t.toStdString();
    }
    // Every number in Persian digits: what is left of 0-9 once the names are out (the sensor
    // id, the trial ids, the files and the device).
    QStringList names{wiz->context().store.info().sensorId.c_str()};
    for (const auto &trial : wiz->context().store.info().trials)
        names << QString::fromStdString(trial.id);
    for (const QString &t : texts) {
        const QStringList left = guitest::latinDigitsLeft(t, names);
        EXPECT_TRUE(left.isEmpty())
            << left.join(QStringLiteral(" | ")).toStdString() << "\n  in: " << t.toStdString();
    }
}

TEST(GuiPersian, WizardPagesAreTranslatedAndRightToLeft)
{
    guitest::guiApp();
    qputenv("ACCELCAL_LANG", "fa");
    const QString lang = chosenLanguage();
    qunsetenv("ACCELCAL_LANG");
    ASSERT_EQ(lang, QStringLiteral("fa"));
    ASSERT_TRUE(installLanguage(lang));
    ASSERT_EQ(QGuiApplication::layoutDirection(), Qt::RightToLeft);
    const Catalogue fa = persianCatalogue();

    guitest::WizardRig rig(QString::fromStdString(test::scratchDir()), QStringLiteral("FA-SIM-1"),
                           QStringLiteral("faces"));
    CalibrationWizard *wiz = rig.wiz;
    checkPage(wiz, fa, QStringLiteral("Session"), QStringLiteral("wizard_1_session_fa"));
    ASSERT_TRUE(rig.next(CalibrationWizard::Plan));
    checkPage(wiz, fa, QStringLiteral("Plan"), QStringLiteral("wizard_2_plan_fa"));
    ASSERT_TRUE(rig.next(CalibrationWizard::Trials));
    checkPage(wiz, fa, QStringLiteral("Trials"), QStringLiteral("wizard_3_trial_fa"));
    ASSERT_TRUE(rig.runTrial());
    ASSERT_TRUE(rig.runAllTrials());
    checkPage(wiz, fa, QStringLiteral("Trials"), QStringLiteral("wizard_3_trial_all_done_fa"));
    ASSERT_TRUE(rig.toFit());
    ASSERT_TRUE(wiz->context().fit->determined);
    checkPage(wiz, fa, QStringLiteral("Fit"), QStringLiteral("wizard_4_fit_fa"));
    ASSERT_TRUE(rig.next(CalibrationWizard::Export));
    checkPage(wiz, fa, QStringLiteral("Export"), QStringLiteral("wizard_5_export_fa"));
    // Persian digits where Qt's locale formats numbers.
    EXPECT_EQ(QLocale().toString(60), QString::fromUtf8("۶۰"));
    installLanguage(QStringLiteral("en"));
}

// The messages of the QtCore layer (adapters/acquire: the sources, the session store) reach the
// Persian GUI translated: lupdate reads adapters/acquire, and each class's context is the one its
// tr() looks up. Before, the sources' status texts were English in a Persian window.
TEST(GuiPersian, MessagesOfTheSourcesAndTheSessionStoreAreTranslated)
{
    guitest::guiApp();
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    const Catalogue fa = persianCatalogue();

    acquire::SimSourceSettings settings;
    settings.rateHz = 200;
    const acquire::SimSource sim(settings);
    const QString expected = fa.byContext.value(
        QStringLiteral("accelcal::acquire::SimSource|simulated sensor at %1 Hz"));
    ASSERT_FALSE(expected.isEmpty());
    EXPECT_EQ(sim.describe(), expected.arg(settings.rateHz)) << sim.describe().toStdString();

    const QString dir = QString::fromStdString(test::scratchDir());
    acquire::SessionStore first, second;
    QString error;
    SessionInfo info;
    info.sensorId = "FA-STORE-1";
    ASSERT_TRUE(first.create(dir, info, QStringLiteral("faces"), error)) << error.toStdString();
    first.close();
    ASSERT_FALSE(second.create(dir, info, QStringLiteral("faces"), error));
    const QString refusal = fa.byContext.value(QStringLiteral(
        "accelcal::acquire::SessionStore|%1 already holds a session; choose an empty folder or "
        "resume it"));
    ASSERT_FALSE(refusal.isEmpty());
    EXPECT_EQ(error, refusal.arg(QDir(dir).absolutePath())) << error.toStdString();
    installLanguage(QStringLiteral("en"));
}

TEST(GuiPersian, ThePlansInstructionsAreInPersian)
{
    // The dynamic plan: face-up slides, wedge slides leaning left and right, wedge holds leaning
    // three ways, each slide "a brisk push".
    guitest::guiApp();
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    {
        guitest::WizardRig rig(QString::fromStdString(test::scratchDir()),
                               QStringLiteral("FA-SIM-2"), QStringLiteral("dynamic"));
        CalibrationWizard *wiz = rig.wiz;
        ASSERT_TRUE(rig.next(CalibrationWizard::Plan));
        const std::vector<PlannedTrial> &plan = wiz->context().plan;
        QListWidget *list = wiz->planPage()->list();
        ASSERT_EQ(list->count(), static_cast<int>(plan.size()));
        std::set<DiagnosisCode> codes;
        for (int i = 0; i < list->count(); ++i) {
            const PlannedTrial &t = plan[static_cast<std::size_t>(i)];
            const QString item = list->item(i)->text();
            codes.insert(t.instruction.code);
            EXPECT_TRUE(item.contains(diagnosisText(t.instruction))) << item.toStdString();
            EXPECT_FALSE(item.contains(QStringLiteral("fixture"))) << item.toStdString();
            // Only the trial's id and the faces (+z, -x: one letter each) stay Latin.
            const QStringList left = guitest::latinWordsLeft(item, {QString::fromStdString(t.id)});
            EXPECT_TRUE(left.isEmpty()) << left.join(QLatin1Char(' ')).toStdString() << "\n"
                                        << item.toStdString();
        }
        EXPECT_EQ(codes.size(), 4u); // the brisk slide, and the three holds
        // The slides cite their placement, worded too.
        EXPECT_EQ(plan.front().instruction.code, DiagnosisCode::PlanBriskPush);
        EXPECT_TRUE(list->item(0)->text().contains(
            diagnosisText(plan.front().instruction.args.front().sentence.front())));
        guitest::screenshot(wiz, QStringLiteral("wizard_2_plan_instructions_fa"));
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

TEST(GuiPersian, ASessionThatCannotBeReadIsRefusedInPersian)
{
    // The session's manifest is a folder: resuming it says so, in Persian, naming the file.
    guitest::guiApp();
    const QString dir = QString::fromStdString(test::scratchDir());
    const QString folder = QDir(dir + QStringLiteral("/session")).absolutePath();
    const QString manifest = folder + QStringLiteral("/session.json");
    ASSERT_TRUE(QDir().mkpath(manifest));
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    {
        QSettings settings(dir + QStringLiteral("/settings.ini"), QSettings::IniFormat);
        settings.setValue(QStringLiteral("session/open"), folder);
        MainWindow w(&settings);
        w.show();
        EXPECT_EQ(w.offerResume([](const QString &) { return true; }), nullptr);
        const QString banner = w.banner()->text();
        EXPECT_TRUE(banner.contains(manifest)) << banner.toStdString();
        EXPECT_TRUE(banner.contains(diagnosisWord("JSON file"))) << banner.toStdString();
        const QStringList left = guitest::latinWordsLeft(banner, {manifest, folder});
        EXPECT_TRUE(left.isEmpty()) << left.join(QLatin1Char(' ')).toStdString() << "\n"
                                    << banner.toStdString();
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

} // namespace tst_gui_persian
