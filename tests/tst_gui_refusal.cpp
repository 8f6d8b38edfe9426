// Never export a wrong calibration, in the GUI: a session whose manifest was corrupted
// (placements shuffled between trials) resumed in the wizard. The fit page shows why it is not a
// valid calibration and which trials to redo, in red; the export page refuses to write the
// coefficients or the certificate; "Export anyway (not a valid calibration)" writes both,
// marked on their first line. The certificate runner refuses a forced file by itself too.
// Screenshots: wizard_fit_refused.png, wizard_export_refused.png.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/latin_words.h"
#include "support/pdf_text.h"
#include "support/screenshot.h"

#include "adapters/formats/coefficients_json.h"
#include "ui/acquisition.h"
#include "ui/certificate_runner.h"
#include "ui/connection_panel.h"
#include "ui/i18n/diagnosis_text.h"
#include "ui/i18n/language.h"
#include "ui/main_window.h"
#include "ui/report/uncertainty_table.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/fit_page.h"

#include <QCheckBox>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_refusal {

using namespace accelcal;
using namespace accelcal::ui;

/// `accelcal simulate` into `folder`, then placements swapped between trials i and i + 7.
void corruptedSession(const std::string &folder)
{
    const test::CliResult r =
        test::runCli({"simulate", "--out", folder, "--plan", "recommended", "--seed", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string manifest = folder + "/session.json";
    QJsonObject o =
        QJsonDocument::fromJson(QByteArray::fromStdString(test::readText(manifest))).object();
    QJsonArray t = o[QStringLiteral("trials")].toArray();
    for (qsizetype i = 0; i + 7 < t.size(); i += 2) {
        QJsonObject a = t[i].toObject(), b = t[i + 7].toObject();
        const QJsonValue pa = a[QStringLiteral("placement")];
        a[QStringLiteral("placement")] = b[QStringLiteral("placement")];
        b[QStringLiteral("placement")] = pa;
        t[i] = a;
        t[i + 7] = b;
    }
    o[QStringLiteral("trials")] = t;
    test::writeText(manifest, QJsonDocument(o).toJson().toStdString());
    // The command line refuses it (the premise of this test).
    const test::CliResult fit = test::runCli({"fit", manifest});
    ASSERT_EQ(fit.exitCode, 3) << fit.err << fit.out;
    ASSERT_NE(fit.err.find("refused: not a valid calibration"), std::string::npos) << fit.err;
}

/// The session the window's settings name as open, resumed in `w`'s wizard with the simulator
/// connected, on its trial page and sized for the screenshots.
void resumeInWizard(MainWindow &w, CalibrationWizard *&wiz)
{
    w.connectionPanel()->setKind(ConnectionPanel::Kind::Simulator);
    w.connectionPanel()->setSimulatorSpeed(20.0);
    w.show();
    ASSERT_TRUE(w.connectSource());
    ASSERT_TRUE(QTest::qWaitFor([&] { return w.acquisition()->history().size() > 100; }, 10000));
    wiz = w.offerResume([](const QString &) { return true; });
    ASSERT_NE(wiz, nullptr);
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::Trials);
    wiz->resize(1100, 860);
}

/// resumeInWizard(), then on to the fit page until its fit has run.
void fitInWizard(MainWindow &w, CalibrationWizard *&wiz)
{
    ASSERT_NO_FATAL_FAILURE(resumeInWizard(w, wiz));
    wiz->next();
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::Fit);
    ASSERT_TRUE(QTest::qWaitFor([&] { return !wiz->fitPage()->isRunning() && wiz->context().fit; },
                                120000));
}

class ChooserReset
{
public:
    ~ChooserReset() { setCertificateFileChooser({}); }
};

TEST(GuiRefusal, ACorruptedSessionIsRefusedInTheWizardAndExportedAnywayOnlyWhenTicked)
{
    guitest::guiApp();
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
    const std::string dir = test::scratchDir();
    const std::string folder = dir + "/session";
    ASSERT_NO_FATAL_FAILURE(corruptedSession(folder));

    QSettings settings(QString::fromStdString(dir + "/settings.ini"), QSettings::IniFormat);
    settings.setValue(QStringLiteral("session/open"), QString::fromStdString(folder));
    MainWindow w(&settings);
    CalibrationWizard *wiz = nullptr;
    // The fit page: determined, but not a valid calibration; why and what to redo, in red.
    ASSERT_NO_FATAL_FAILURE(fitInWizard(w, wiz));
    const FitResult &f = *wiz->context().fit;
    ASSERT_TRUE(f.determined) << f.refusal;
    ASSERT_FALSE(f.exportable());
    QLabel *why = wiz->fitPage()->refusal();
    EXPECT_TRUE(why->isVisible());
    EXPECT_TRUE(why->text().startsWith(QStringLiteral("NOT A VALID CALIBRATION: ")))
        << why->text().toStdString();
    // Each reason in the words the command line prints (they did not change), then what to do.
    ASSERT_FALSE(f.inconsistencies.empty());
    for (const Diagnosis &d : f.inconsistencies)
        EXPECT_TRUE(why->text().contains(QString::fromStdString(d.english())))
            << d.english() << "\n"
            << why->text().toStdString();
    EXPECT_TRUE(why->text().contains(QStringLiteral("\nWhat to do: check that the session's")))
        << why->text().toStdString();
    EXPECT_TRUE(why->styleSheet().contains(QStringLiteral("#a4161a")));
    ASSERT_FALSE(f.redo.empty());
    EXPECT_TRUE(why->text().contains(
        QStringLiteral("Redo first: %1").arg(QString::fromStdString(f.redo.front()))))
        << why->text().toStdString();
    bool listed = false; // the first trial to redo can be redone from the list
    for (int i = 0; i < wiz->fitPage()->flagged()->count(); ++i)
        listed = listed || wiz->fitPage()->flagged()->item(i)->data(Qt::UserRole).toString() ==
                               QString::fromStdString(f.redo.front());
    EXPECT_TRUE(listed);
    guitest::screenshot(wiz, QStringLiteral("wizard_fit_refused"));

    // The export page refuses to write it, and so does its certificate button.
    wiz->next();
    ASSERT_EQ(wiz->currentId(), CalibrationWizard::Export);
    ExportPage *page = wiz->exportPage();
    EXPECT_TRUE(page->refusal()->isVisible());
    EXPECT_TRUE(page->refusal()->text().startsWith(QStringLiteral("Not a valid calibration: ")));
    ASSERT_TRUE(page->forceBox()->isVisible());
    EXPECT_FALSE(page->forceBox()->isChecked());
    const QString coefficients = page->path()->text();
    QString error;
    EXPECT_FALSE(page->exportNow(error));
    EXPECT_TRUE(error.startsWith(QStringLiteral("refused: not a valid calibration: ")))
        << error.toStdString();
    EXPECT_TRUE(error.contains(QStringLiteral("Nothing was written to coefficients.json")))
        << error.toStdString();
    EXPECT_TRUE(page->status()->text().startsWith(QStringLiteral("Export refused: ")));
    EXPECT_FALSE(QFile::exists(coefficients));
    const ChooserReset reset;
    const QString pdf = QString::fromStdString(folder + "/cert.pdf");
    bool asked = false;
    setCertificateFileChooser([&](QWidget *, const QString &) {
        asked = true;
        return pdf;
    });
    EXPECT_FALSE(page->writeCertificate());
    EXPECT_FALSE(asked);
    EXPECT_FALSE(QFile::exists(coefficients));
    EXPECT_FALSE(QFile::exists(pdf));
    QTest::keyClick(wiz, Qt::Key_Return); // Finish: refused as well, the wizard stays
    EXPECT_EQ(wiz->currentId(), CalibrationWizard::Export);
    EXPECT_FALSE(QFile::exists(coefficients));
    guitest::screenshot(wiz, QStringLiteral("wizard_export_refused"));

    // Ticked: the coefficients and the certificate are written, each marked on its first line.
    page->forceBox()->setChecked(true);
    ASSERT_TRUE(page->exportNow(error)) << error.toStdString();
    EXPECT_TRUE(page->status()->text().startsWith(QStringLiteral("NOT A VALID CALIBRATION")));
    const std::string file = test::readText(coefficients.toStdString());
    EXPECT_EQ(
        file.rfind("{ \"forced\": \"NOT A VALID CALIBRATION: exported with --force although ", 0),
        0u)
        << file.substr(0, 200);
    EXPECT_EQ(readCoefficientsFile(coefficients).forced,
              QString::fromStdString(f.whyNotExportable()));
    ASSERT_TRUE(page->writeCertificate());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !page->certificateRunning(); }, 60000));
    ASSERT_TRUE(QFile::exists(pdf)) << page->status()->text().toStdString();
    const QString text = test::pdfText(pdf.toStdString()).trimmed();
    EXPECT_TRUE(text.startsWith(QStringLiteral("NOT A VALID CALIBRATION: exported with --force")))
        << text.left(200).toStdString();

    // The runner (File menu) refuses the forced file unless asked to force it.
    CertificateRunner runner;
    CertificateRequest request;
    request.manifest = wiz->context().store.manifestPath();
    request.coefficients = coefficients;
    request.output = QString::fromStdString(dir + "/menu.pdf");
    ASSERT_TRUE(runner.start(request));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !runner.isRunning(); }, 60000));
    EXPECT_FALSE(runner.ok());
    EXPECT_TRUE(runner.error().contains(QStringLiteral(
        "refused: not a valid calibration: coefficients.json was exported with --force")))
        << runner.error().toStdString();
    EXPECT_FALSE(QFile::exists(request.output));
}

/// What is left of Latin script in `text`, the trial ids of `f` aside (support/latin_words.h).
QStringList latinWordsLeft(const QString &text, const FitResult &f)
{
    QStringList ids;
    for (const TrialFit &t : f.trials)
        ids << QString::fromStdString(t.id);
    return guitest::latinWordsLeft(text, ids);
}

TEST(GuiRefusal, ARefusedFitIsExplainedInPersianWithNoEnglishSentence)
{
    guitest::guiApp();
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    const std::string dir = test::scratchDir();
    const std::string folder = dir + "/session";
    ASSERT_NO_FATAL_FAILURE(corruptedSession(folder));
    QSettings settings(QString::fromStdString(dir + "/settings.ini"), QSettings::IniFormat);
    settings.setValue(QStringLiteral("session/open"), QString::fromStdString(folder));
    {
        MainWindow w(&settings);
        CalibrationWizard *wiz = nullptr;
        ASSERT_NO_FATAL_FAILURE(fitInWizard(w, wiz));
        const FitResult &f = *wiz->context().fit;
        ASSERT_TRUE(f.determined && !f.exportable());
        const QString why = wiz->fitPage()->refusal()->text();
        EXPECT_TRUE(latinWordsLeft(why, f).isEmpty())
            << latinWordsLeft(why, f).join(QLatin1Char(' ')).toStdString() << "\n"
            << why.toStdString();
        // Its numbers are in Persian digits: the first reason's first number, as the locale
        // writes it.
        const DiagnosisArg &first = f.inconsistencies.front().args.front();
        EXPECT_TRUE(why.contains(diagnosisArgText(first))) << why.toStdString();
        EXPECT_TRUE(why.contains(QRegularExpression(QStringLiteral("[\\x{06F0}-\\x{06F9}]"))));
        // The summary names the model in Persian.
        const QString summary = wiz->fitPage()->summary()->text();
        EXPECT_TRUE(summary.contains(diagnosisWord(describe(f.variant)))) << summary.toStdString();
        EXPECT_FALSE(summary.contains(QString::fromStdString(describe(f.variant))))
            << summary.toStdString();
        guitest::screenshot(wiz, QStringLiteral("wizard_4_fit_refused_fa"));
        wiz->next();
        ASSERT_EQ(wiz->currentId(), CalibrationWizard::Export);
        const QString refused = wiz->exportPage()->refusal()->text();
        EXPECT_TRUE(latinWordsLeft(refused, f).isEmpty())
            << latinWordsLeft(refused, f).join(QLatin1Char(' ')).toStdString() << "\n"
            << refused.toStdString();
        wiz->reject();
        w.disconnectSource();
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

TEST(GuiRefusal, AnUndeterminedFitIsExplainedInPersianWithNoEnglishSentence)
{
    // One placement on the rail: not even the linear model is determined (T and b).
    guitest::guiApp();
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    const std::string dir = test::scratchDir();
    const std::string folder = dir + "/session";
    const test::CliResult r =
        test::runCli({"simulate", "--out", folder, "--plan", "one-rail", "--seed", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    QSettings settings(QString::fromStdString(dir + "/settings.ini"), QSettings::IniFormat);
    settings.setValue(QStringLiteral("session/open"), QString::fromStdString(folder));
    {
        MainWindow w(&settings);
        w.connectionPanel()->setKind(ConnectionPanel::Kind::Simulator);
        w.connectionPanel()->setSimulatorSpeed(20.0);
        w.show();
        ASSERT_TRUE(w.connectSource());
        CalibrationWizard *wiz = w.offerResume([](const QString &) { return true; });
        ASSERT_NE(wiz, nullptr);
        wiz->resize(1100, 860);
        wiz->next();
        ASSERT_EQ(wiz->currentId(), CalibrationWizard::Fit);
        ASSERT_TRUE(QTest::qWaitFor(
            [&] { return !wiz->fitPage()->isRunning() && wiz->context().fit; }, 120000));
        const FitResult &f = *wiz->context().fit;
        ASSERT_FALSE(f.determined);
        ASSERT_EQ(f.refusal.code, DiagnosisCode::ModelNotDetermined);
        ASSERT_FALSE(f.undetermined.empty());
        // The summary says why in Persian: the model's name and what is missing, translated.
        const QString summary = wiz->fitPage()->summary()->text();
        EXPECT_TRUE(latinWordsLeft(summary, f).isEmpty())
            << latinWordsLeft(summary, f).join(QLatin1Char(' ')).toStdString() << "\n"
            << summary.toStdString();
        EXPECT_TRUE(summary.contains(diagnosisText(f.refusal))) << summary.toStdString();
        EXPECT_TRUE(summary.contains(diagnosisWord("linear"))) << summary.toStdString();
        EXPECT_TRUE(summary.contains(diagnosisText(f.undetermined.front().what)));
        // So does each "Undetermined:" line, and each "Add next" placement.
        const QString addNext =
            QCoreApplication::translate("accelcal::ui::FitPage", "Add next (%1): %2\n")
                .section(QRegularExpression(QStringLiteral("\\(%L?1\\)")), 0, 0);
        int lines = 0, placements = 0;
        for (const QString &line :
             wiz->fitPage()->undetermined()->text().split(QLatin1Char('\n'))) {
            ++(line.startsWith(addNext) ? placements : lines);
            EXPECT_TRUE(latinWordsLeft(line, f).isEmpty())
                << latinWordsLeft(line, f).join(QLatin1Char(' ')).toStdString() << "\n"
                << line.toStdString();
        }
        EXPECT_EQ(lines, static_cast<int>(f.undetermined.size()));
        EXPECT_GT(placements, 0);
        const QString instruction = QCoreApplication::translate(
            "DiagnosisText", "fixture face %1 up, axis %2 along the rail");
        EXPECT_TRUE(wiz->fitPage()->undetermined()->text().contains(
            instruction.section(QStringLiteral("%1"), 0, 0)))
            << wiz->fitPage()->undetermined()->text().toStdString();
        guitest::screenshot(wiz, QStringLiteral("wizard_4_fit_not_determined_fa"));
        wiz->reject();
        w.disconnectSource();
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

TEST(GuiRefusal, ARejectedTrialsReasonIsInPersianWithItsTimes)
{
    // A slide entered as a static hold: segmentation rejects it, naming when it moved.
    guitest::guiApp();
    const std::string dir = test::scratchDir();
    const std::string folder = dir + "/session";
    const test::CliResult r =
        test::runCli({"simulate", "--out", folder, "--plan", "recommended", "--seed", "5"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string manifest = folder + "/session.json";
    QJsonObject o =
        QJsonDocument::fromJson(QByteArray::fromStdString(test::readText(manifest))).object();
    QJsonArray trials = o[QStringLiteral("trials")].toArray();
    QJsonObject first = trials[0].toObject();
    const QString id = first[QStringLiteral("id")].toString();
    first[QStringLiteral("kind")] = QStringLiteral("static");
    trials[0] = first;
    o[QStringLiteral("trials")] = trials;
    test::writeText(manifest, QJsonDocument(o).toJson().toStdString());
    // The command line prints the reason in English, as before.
    const test::CliResult fit = test::runCli({"fit", manifest});
    const std::string printed = fit.out + fit.err;
    EXPECT_NE(printed.find("rejected trial " + id.toStdString() + ": not still: motion at t = "),
              std::string::npos)
        << printed;

    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    QSettings settings(QString::fromStdString(dir + "/settings.ini"), QSettings::IniFormat);
    settings.setValue(QStringLiteral("session/open"), QString::fromStdString(folder));
    {
        MainWindow w(&settings);
        CalibrationWizard *wiz = nullptr;
        ASSERT_NO_FATAL_FAILURE(fitInWizard(w, wiz));
        const FitResult &f = *wiz->context().fit;
        ASSERT_FALSE(f.trials.empty());
        const TrialFit &t = f.trials.front();
        ASSERT_EQ(QString::fromStdString(t.id), id);
        ASSERT_FALSE(t.used);
        ASSERT_EQ(t.rejectReason.code, DiagnosisCode::SegmentNotStill);
        EXPECT_NE(printed.find(t.rejectReason.english()), std::string::npos) << printed;
        // The summary's line for it: Persian words, the trial's id, its times in Persian digits.
        const QString reason = diagnosisText(t.rejectReason);
        QString line;
        for (const QString &l : wiz->fitPage()->summary()->text().split(QLatin1Char('\n')))
            if (l.contains(reason))
                line = l;
        ASSERT_FALSE(line.isEmpty()) << wiz->fitPage()->summary()->text().toStdString();
        EXPECT_TRUE(line.contains(id));
        EXPECT_TRUE(latinWordsLeft(line, f).isEmpty())
            << latinWordsLeft(line, f).join(QLatin1Char(' ')).toStdString() << "\n"
            << line.toStdString();
        for (const DiagnosisArg &a : t.rejectReason.args) {
            EXPECT_TRUE(line.contains(diagnosisArgText(a))) << line.toStdString();
            EXPECT_FALSE(line.contains(QString::fromStdString(a.english()))) << line.toStdString();
        }
        guitest::screenshot(wiz, QStringLiteral("wizard_4_fit_rejected_trial_fa"));
        wiz->reject();
        w.disconnectSource();
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

/// The numbers of `d` and of what it cites and lists, as the locale writes them.
void localNumbers(const Diagnosis &d, QStringList &out)
{
    for (const DiagnosisArg &a : d.args) {
        if (a.kind == DiagnosisArg::Kind::Number)
            out << diagnosisArgText(a);
        for (const Diagnosis &cited : a.sentence)
            localNumbers(cited, out);
    }
    for (const Diagnosis &item : d.items)
        localNumbers(item, out);
}

TEST(GuiRefusal, TheFitsNotesAndTheUncertaintysRefusalAreWordedInPersian)
{
    // The notes of the fit, the joint mode and thermal-fit, and why no expanded uncertainty can
    // be stated, as the certificate, the fit page and the thermal page word them in Persian: no
    // English sentence is left, and every number is there in Persian digits.
    guitest::guiApp();
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    using C = DiagnosisCode;
    using A = DiagnosisArg;
    const Diagnosis refusal{C::TooFewUsableTrials, {A::integer(1), A::integer(6)}, {}};
    const std::vector<Diagnosis> notes = {
        {C::FitNoteModelNotDetermined,
         {A::word("quadratic"), A::integer(3), A::number(0.0123456, 'g', 3)},
         {}},
        {C::FitNoteSpherePinned, {}, {}},
        {C::FitNoteStoppedAtLinear, {}, {}},
        {C::FitNoteMountsStated, {A::integer(12), A::integer(24)}, {}},
        {C::FitNoteMountsInferred, {A::integer(26), A::integer(52)}, {}},
        {C::FitNoteAllanNoise, {}, {}},
        {C::FitNoteResidualsScaled, {A::number(2.67, 'f', 2), A::number(7.12, 'f', 2)}, {}},
        {C::FitNoteLinearModelError, {A::number(0.004567, 'g', 3)}, {}},
        {C::FitNoteStaticModelError, {A::number(0.01987, 'g', 3)}, {}},
        {C::FitNoteNotConverged, {A::integer(50)}, {}},
        {C::FitNoteFixtureBeyondChecked, {A::number(1.23, 'f', 2), A::number(1.0, 'f', 2)}, {}},
        {C::FitNoteFixtureBeyondCheckedEstimated,
         {A::number(1.23, 'f', 2), A::number(1.0, 'f', 2)},
         {}},
        {C::JointNoteImpliedPrecision, {A::number(0.49, 'g', 2), A::number(0.05, 'g', 2)}, {}},
        {C::JointNoteSummary,
         {A::integer(30), A::integer(24), A::integer(6), A::integer(48), A::number(0.2, 'g', 3),
          A::integer(40), A::number(0.003456, 'g', 3), A::integer(7)},
         {}},
        {C::JointNoteSummaryNotConverged,
         {A::integer(30), A::integer(24), A::integer(6), A::integer(48), A::number(0.2, 'g', 3),
          A::integer(40), A::number(0.003456, 'g', 3), A::integer(7)},
         {}},
        {C::JointNoteNotConverged, {}, {}},
        {C::JointSensitivityWeak,
         {A::number(0.039, 'g', 2), A::number(0.45, 'g', 2), A::name("A[y,zx]"),
          A::cite({C::JointSensitivityNoOrientationRows,
                   {A::number(0.012, 'g', 2), A::number(1.6, 'g', 2)},
                   {}})},
         {}},
        {C::JointSensitivityStrong,
         {A::number(0.039, 'g', 2), A::number(23.0, 'g', 2), A::name("T[y,y]"),
          A::cite({C::JointSensitivityNoOrientationRowsUndetermined, {}, {}})},
         {}},
        {C::UncertaintyFitNotDetermined, {}, {}},
        {C::UncertaintyFitNotDeterminedBecause, {A::cite(refusal)}, {}},
        {C::UncertaintyNotFinite, {}, {}},
        {C::UncertaintyUnseenCombination, {A::word("linear")}, {}},
        {C::UncertaintyNotInvertible,
         {A::number(0.577, 'f', 3), A::number(-0.577, 'f', 3), A::number(0.577, 'f', 3)},
         {}},
        {C::UncertaintyNotInvertibleInRange, {A::number(1.234, 'f', 3)}, {}},
        {C::PrecisionUnchecked,
         {A::number(5.0, 'g', 3),
          A::cite({C::UncertaintyFitNotDeterminedBecause, {A::cite(refusal)}, {}})},
         {}},
        {C::ThermalNoteOrderCv, {A::integer(1), A::number(0.345, 'g', 3)}, {}},
        {C::ThermalNoteOrderCvChosen, {A::integer(2), A::number(0.123, 'g', 3)}, {}},
        {C::ThermalNoteShortStretches, {A::integer(3)}, {}},
        {C::ThermalNoteReferenceFromBase, {A::number(23.46, 'f', 2)}, {}},
        {C::ThermalNoteReferenceSoakMean, {}, {}},
    };
    const QStringList names = {QStringLiteral("A[y,zx]"), QStringLiteral("T[y,y]")};
    for (const Diagnosis &d : notes) {
        const QString fa = diagnosisText(d);
        const char *name = diagnosisInfo(d.code).name;
        EXPECT_TRUE(guitest::latinWordsLeft(fa, names).isEmpty())
            << name << ": "
            << guitest::latinWordsLeft(fa, names).join(QLatin1Char(' ')).toStdString() << "\n"
            << fa.toStdString();
        QStringList numbers;
        localNumbers(d, numbers);
        for (const QString &n : numbers) {
            EXPECT_TRUE(fa.contains(n)) << name << ": " << n.toStdString() << "\n"
                                        << fa.toStdString();
            EXPECT_FALSE(n.contains(QRegularExpression(QStringLiteral("[0-9]"))))
                << name << ": " << n.toStdString();
        }
    }
    // The uncertainty table of a fit that is not determined says why, in Persian.
    FitResult f;
    f.determined = false;
    f.refusal = refusal;
    const ExpandedUncertainty u = expandedUncertainty(f, SampleSeries{});
    ASSERT_FALSE(u.valid);
    ASSERT_EQ(u.refusal.code, C::UncertaintyFitNotDeterminedBecause);
    const QString caption = uncertaintyTable(u, std::nullopt, QLocale()).caption;
    EXPECT_TRUE(caption.contains(diagnosisText(u.refusal))) << caption.toStdString();
    EXPECT_TRUE(guitest::latinWordsLeft(caption).isEmpty()) << caption.toStdString();
    EXPECT_TRUE(caption.contains(QString::fromUtf8("۶"))) << caption.toStdString();
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
    EXPECT_EQ(uncertaintyTable(u, std::nullopt, QLocale()).caption,
              QStringLiteral("No expanded uncertainty can be stated: %1.")
                  .arg(QString::fromStdString(u.refusal.english())));
}

TEST(GuiRefusal, EveryDiagnosisCodeHasAPersianWordingWithTheSameNumbers)
{
    guitest::guiApp();
    const auto placeholders = [](const QString &s) {
        std::set<QString> out;
        for (const QRegularExpressionMatch &m :
             QRegularExpression(QStringLiteral("%[1-9L]")).globalMatch(s))
            out.insert(m.captured(0));
        return out;
    };
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
    std::map<DiagnosisCode, QString> english;
    for (const DiagnosisInfo &c : diagnosisCodes()) {
        if (c.code == DiagnosisCode::None) { // says nothing in every language
            EXPECT_TRUE(diagnosisTemplate(c.code).isEmpty());
            EXPECT_TRUE(diagnosisText(Diagnosis{}).isEmpty());
            continue;
        }
        english[c.code] = diagnosisTemplate(c.code);
        EXPECT_FALSE(english[c.code].isEmpty()) << c.name;
        EXPECT_EQ(placeholders(english[c.code]), placeholders(QString::fromUtf8(c.english)))
            << c.name;
    }
    for (const std::string &w : diagnosisWords())
        EXPECT_EQ(diagnosisWord(w), QString::fromStdString(w));
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    // The models' names are words the sentences cite: each has its Persian.
    for (const std::string &w : diagnosisWords()) {
        EXPECT_NE(diagnosisWord(w), QString::fromStdString(w)) << w << ": not translated";
        EXPECT_EQ(diagnosisArgText(DiagnosisArg::word(w)), diagnosisWord(w));
    }
    for (const DiagnosisInfo &c : diagnosisCodes()) {
        if (c.code == DiagnosisCode::None)
            continue;
        const QString fa = diagnosisTemplate(c.code);
        EXPECT_EQ(placeholders(fa), placeholders(english[c.code])) << c.name;
        if (c.code != DiagnosisCode::RedoTrialItem) { // "%1 (%2σ)" is the same in both
            EXPECT_NE(fa, english[c.code]) << c.name << ": not translated";
        }
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

} // namespace tst_gui_refusal
