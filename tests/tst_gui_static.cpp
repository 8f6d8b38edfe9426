// The "Static calibration" page driven as a user would, offscreen, on the Xsens recording of
// imu_tk's test data: detection, fit and export must agree with the core and with
// `accelcal static-fit`; moved, added and removed edges give the means makeInterval gives and
// refuse overlaps; too few poses are diagnosed and the fit refused; the Allan deviation of a
// span matches the core; bad files give a message. Screenshots go to the build folder.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/latin_words.h"
#include "support/screenshot.h"
#include "support/static_sim.h"
#include "support/test_data.h"

#include "adapters/formats/coefficients_json.h"
#include "core/io/samples_csv.h"
#include "ui/i18n/diagnosis_text.h"
#include "ui/i18n/language.h"
#include "ui/main_window.h"
#include "ui/static_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_static {

using namespace accelcal;
using namespace accelcal::ui;

namespace fs = std::filesystem;

constexpr double kXsensGravity = 9.81744; // m/s², from the recording's README
const char *const kXsensFile = test::xsensFile();

const SampleSeries &xsens()
{
    static const SampleSeries s = readSamplesCsv(kXsensFile).samples;
    return s;
}

/// A loaded page with the README's gravity and the linear model. Call it as
/// ASSERT_NO_FATAL_FAILURE(loadXsens(page)): without the file the test stops there.
void loadXsens(StaticPage &page)
{
    ASSERT_TRUE(test::dataFileReadable(kXsensFile));
    page.gravitySpin()->setValue(kXsensGravity);
    ASSERT_TRUE(page.load(QString::fromLatin1(kXsensFile))) << page.message().toStdString();
}

std::size_t firstAtOrAfter(double t)
{
    return static_cast<std::size_t>(std::lower_bound(xsens().t.begin(), xsens().t.end(), t) -
                                    xsens().t.begin());
}

std::size_t firstAfter(double t)
{
    return static_cast<std::size_t>(std::upper_bound(xsens().t.begin(), xsens().t.end(), t) -
                                    xsens().t.begin());
}

QPushButton *button(QWidget &page, const QString &text)
{
    for (QPushButton *b : page.findChildren<QPushButton *>())
        if (b->text() == text)
            return b;
    ADD_FAILURE() << "no button " << text.toStdString();
    return nullptr;
}

TEST(GuiStatic, XsensDetectFitAndExportMatchTheCoreAndTheCli)
{
    guitest::guiApp();
    StaticPage page;
    page.resize(1250, 860);
    page.show();
    ASSERT_NO_FATAL_FAILURE(loadXsens(page));

    const StaticDetection det = detectStaticIntervals(xsens(), StaticDetectionSettings{});
    ASSERT_EQ(page.intervals().size(), det.intervals.size());
    ASSERT_GT(det.intervals.size(), 20u);
    for (std::size_t k = 0; k < det.intervals.size(); ++k) {
        EXPECT_EQ(page.intervals()[k].begin, det.intervals[k].begin) << k;
        EXPECT_EQ(page.intervals()[k].end, det.intervals[k].end) << k;
        EXPECT_EQ(page.intervals()[k].mean, det.intervals[k].mean) << k;
    }
    EXPECT_EQ(page.intervalTable()->model()->rowCount(), static_cast<int>(det.intervals.size()));
    EXPECT_TRUE(page.diagnosis().sufficient);

    QTest::mouseClick(page.fitButton(), Qt::LeftButton);
    ASSERT_NE(page.fitResult(), nullptr) << page.message().toStdString();
    std::vector<Vec3> means;
    for (const StaticInterval &iv : det.intervals)
        means.push_back(iv.mean);
    GravityNormSettings s;
    s.gravity = kXsensGravity;
    const GravityNormFit core = fitGravityNorm(means, s);
    ASSERT_TRUE(core.ok());
    EXPECT_EQ(page.fitResult()->sensor.theta, core.sensor.theta);
    EXPECT_EQ(page.fitResult()->rms, core.rms);
    EXPECT_EQ(page.parameterTable()->rowCount(), 9); // 6 upper-triangular T entries and 3 b
    EXPECT_FALSE(
        page.intervalTable()->model()->index(1, 8).data().toString().isEmpty()); // residual per
                                                                                 // pose
    EXPECT_TRUE(page.fitLabel()->text().contains(QStringLiteral("residual RMS")));

    // The export reads back as the fitted model, and is the file static-fit writes, byte for
    // byte (but for the time it was made).
    const std::string dir = test::scratchDir();
    ASSERT_TRUE(page.exportCoefficients(QString::fromStdString(dir + "/gui.json")))
        << page.message().toStdString();
    const CoefficientsFile gui = readCoefficientsFile(QString::fromStdString(dir + "/gui.json"));
    EXPECT_EQ(gui.model.theta, core.sensor.theta);
    const test::CliResult r = test::runCli({"static-fit", kXsensFile, "--model", "linear",
                                            "--gravity", "9.81744", "-o", dir + "/cli.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(test::textWithoutCreationTime(dir + "/gui.json"),
              test::textWithoutCreationTime(dir + "/cli.json"));
    page.selectInterval(3);
    guitest::screenshot(&page, QStringLiteral("static_fit"));

    // Every fit option the page offers reaches the file as static-fit's does: the robust loss
    // (the GUI's file had none), the model and the gravity.
    page.lossCombo()->setCurrentIndex(
        page.lossCombo()->findData(static_cast<int>(RobustLoss::Cauchy)));
    page.modelCombo()->setCurrentIndex(
        page.modelCombo()->findData(static_cast<int>(NormModel::ScaleBias)));
    QTest::mouseClick(page.fitButton(), Qt::LeftButton);
    ASSERT_NE(page.fitResult(), nullptr) << page.message().toStdString();
    ASSERT_TRUE(page.exportCoefficients(QString::fromStdString(dir + "/gui2.json")))
        << page.message().toStdString();
    ASSERT_EQ(test::runCli({"static-fit", kXsensFile, "--model", "scale-bias", "--loss", "cauchy",
                            "--gravity", "9.81744", "-o", dir + "/cli2.json"})
                  .exitCode,
              0);
    const std::string gui2 = test::textWithoutCreationTime(dir + "/gui2.json");
    EXPECT_NE(gui2.find("\"robust_loss\": \"cauchy\""), std::string::npos) << gui2;
    EXPECT_NE(gui2.find("\"norm_model\": \"scale-bias\""), std::string::npos) << gui2;
    EXPECT_EQ(gui2, test::textWithoutCreationTime(dir + "/cli2.json"));
}

TEST(GuiStatic, EdgesMoveAddAndRemoveLikeMakeInterval)
{
    guitest::guiApp();
    StaticPage page;
    ASSERT_NO_FATAL_FAILURE(loadXsens(page));
    const std::size_t n = page.intervals().size();
    page.selectInterval(4);
    const StaticInterval before = page.intervals()[4];
    EXPECT_DOUBLE_EQ(page.beginSpin()->value(), std::round(before.tBegin * 1000.0) / 1000.0);

    // Move both edges 0.5 s inwards with the spin boxes and the button.
    const double b = before.tBegin + 0.5, e = before.tEnd - 0.5;
    page.beginSpin()->setValue(b);
    page.endSpin()->setValue(e);
    const double bs = page.beginSpin()->value(), es = page.endSpin()->value(); // as shown
    QTest::mouseClick(button(page, QStringLiteral("&Move edges")), Qt::LeftButton);
    ASSERT_EQ(page.intervals().size(), n);
    const StaticInterval expected = makeInterval(xsens(), firstAtOrAfter(bs), firstAfter(es));
    EXPECT_EQ(page.intervals()[4].begin, expected.begin);
    EXPECT_EQ(page.intervals()[4].end, expected.end);
    EXPECT_EQ(page.intervals()[4].mean, expected.mean);
    EXPECT_EQ(page.fitResult(), nullptr); // the old fit no longer applies

    // Overlapping a neighbour, an empty span and a reversed span are refused with a message.
    EXPECT_FALSE(page.moveSelectedEdges(bs, page.intervals()[5].tBegin + 0.1));
    EXPECT_TRUE(page.message().contains(QStringLiteral("overlaps interval 5")))
        << page.message().toStdString();
    EXPECT_FALSE(page.moveSelectedEdges(es, bs));
    EXPECT_FALSE(page.addInterval(bs + 0.1, es - 0.1));
    EXPECT_EQ(page.intervals()[4].mean, expected.mean);

    // Add a span in the gap after interval 4 (the motion there is not static, but the user
    // decides), then remove it again.
    const double gapBegin = page.intervals()[4].tEnd + 0.05;
    const double gapEnd = page.intervals()[5].tBegin - 0.05;
    ASSERT_GT(gapEnd - gapBegin, 0.05);
    ASSERT_TRUE(page.addInterval(gapBegin, gapEnd)) << page.message().toStdString();
    ASSERT_EQ(page.intervals().size(), n + 1);
    EXPECT_EQ(page.selectedInterval(), 5);
    EXPECT_EQ(page.intervals()[5].mean,
              makeInterval(xsens(), firstAtOrAfter(gapBegin), firstAfter(gapEnd)).mean);
    QTest::mouseClick(button(page, QStringLiteral("&Remove")), Qt::LeftButton);
    EXPECT_EQ(page.intervals().size(), n);

    // The table is the intervals' model: a click on row 2 selects interval 2 (its edges go to the
    // spin boxes), the page's own selection shows in the table, and an edit updates the row.
    page.show();
    QTableView *table = page.intervalTable();
    ASSERT_EQ(table->model()->rowCount(), static_cast<int>(n));
    const QRect cell = table->visualRect(table->model()->index(2, 1));
    ASSERT_TRUE(cell.isValid());
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    EXPECT_EQ(page.selectedInterval(), 2);
    EXPECT_DOUBLE_EQ(page.beginSpin()->value(),
                     std::round(page.intervals()[2].tBegin * 1000.0) / 1000.0);
    page.selectInterval(3);
    EXPECT_EQ(table->selectionModel()->currentIndex().row(), 3);
    ASSERT_TRUE(page.moveSelectedEdges(page.intervals()[3].tBegin + 0.2, page.intervals()[3].tEnd))
        << page.message().toStdString();
    EXPECT_EQ(table->model()->index(3, 1).data().toString(),
              QLocale().toString(page.intervals()[3].tBegin, 'f', 3));
    EXPECT_EQ(table->model()->index(3, 4).data().toString(),
              QString::number(page.intervals()[3].count()));
    EXPECT_EQ(table->selectionModel()->currentIndex().row(), 3);
    page.hide();

    // Remove the last pose while the linear model (9 unknowns) is determined: the first pose
    // that makes it undetermined leaves 9 distinct orientations, which still determine the
    // bias model (4 unknowns, 5 orientations needed).
    // On the way, while the poses fit the linear model but cannot cross-validate it (10
    // orientations), the label says what to add: static-fit's diagnosis, worded.
    bool sawAdvice = false;
    while (page.diagnosis().sufficient) {
        const CrossValidationAdvice advice =
            crossValidationAdvice(page.poseMeans(), NormModel::Linear);
        const QString label = page.diagnosisLabel()->text();
        EXPECT_EQ(label.contains(QStringLiteral("cannot be cross-validated yet")), advice.needed)
            << label.toStdString();
        if (advice.needed) {
            sawAdvice = true;
            EXPECT_TRUE(label.contains(diagnosisText(advice.message))) << label.toStdString();
            EXPECT_TRUE(label.contains(QStringLiteral("Add 1 more pose"))) << label.toStdString();
            page.resize(1250, 860);
            page.show();
            guitest::screenshot(&page, QStringLiteral("static_cross_validation"));
        }
        page.selectInterval(static_cast<int>(page.intervals().size()) - 1);
        ASSERT_TRUE(page.removeSelected());
    }
    EXPECT_TRUE(sawAdvice);
    EXPECT_FALSE(diagnosePoses(page.poseMeans(), 9).sufficient);
    EXPECT_EQ(page.diagnosis().distinctOrientations,
              diagnosePoses(page.poseMeans(), 9).distinctOrientations);
    EXPECT_GE(page.diagnosis().distinctOrientations, 5);
    EXPECT_TRUE(page.diagnosisLabel()->text().contains(QStringLiteral("Not enough poses")))
        << page.diagnosisLabel()->text().toStdString();
    EXPECT_FALSE(page.fit());
    EXPECT_TRUE(page.message().contains(QStringLiteral("refused"))) << page.message().toStdString();
    EXPECT_FALSE(page.exportCoefficients(QString::fromStdString(test::scratchDir() + "/c.json")));
    page.modelCombo()->setCurrentIndex(0);
    EXPECT_TRUE(page.diagnosis().sufficient) << page.diagnosis().message;
    EXPECT_TRUE(page.fit()) << page.message().toStdString();
    // The quadratic model is refused with the reason.
    page.modelCombo()->setCurrentIndex(3);
    EXPECT_FALSE(page.fit());
    EXPECT_TRUE(page.message().contains(QStringLiteral("quadratic")))
        << page.message().toStdString();
    page.resize(1250, 860);
    page.show();
    guitest::screenshot(&page, QStringLiteral("static_too_few"));
}

TEST(GuiStatic, AllanDeviationOfTheInitialRestMatchesTheCore)
{
    guitest::guiApp();
    StaticPage page;
    page.resize(1250, 860);
    page.show();
    ASSERT_NO_FATAL_FAILURE(loadXsens(page));
    EXPECT_FALSE(page.computeAllan()); // nothing selected
    page.selectInterval(0);
    ASSERT_TRUE(page.computeAllan()) << page.message().toStdString();
    const StaticInterval &rest = page.intervals()[0];
    const std::vector<Vec3> y(xsens().e.begin() + static_cast<long>(rest.begin),
                              xsens().e.begin() + static_cast<long>(rest.end));
    const AllanResult core = allanDeviation(y, 0.01); // the recording's 100 Hz
    ASSERT_TRUE(page.allan().has_value());
    ASSERT_EQ(page.allan()->points.size(), core.points.size());
    EXPECT_NEAR(page.allan()->samplePeriod, 0.01, 1e-4);
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(page.allan()->whiteNoiseDensity(a), core.whiteNoiseDensity(a),
                    0.01 * core.whiteNoiseDensity(a));
    EXPECT_TRUE(page.allanLabel()->text().contains(QStringLiteral("white-noise density")));
    EXPECT_EQ(page.chartTabs()->currentIndex(), 1);
    guitest::screenshot(&page, QStringLiteral("static_allan"));
    page.chartTabs()->setCurrentIndex(0);
    guitest::screenshot(&page, QStringLiteral("static_recording"));
}

TEST(GuiStatic, BadFilesGiveAMessageAndKeepTheRecording)
{
    guitest::guiApp();
    StaticPage page;
    ASSERT_NO_FATAL_FAILURE(loadXsens(page));
    const std::size_t n = page.intervals().size();
    const std::string dir = test::scratchDir();
    test::writeText(dir + "/garbage.txt",
                    std::string("\x7f\x45\x4c\x46\x02\x01\x01\x00\xff\xfe", 10));
    EXPECT_FALSE(page.load(QString::fromStdString(dir + "/garbage.txt")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("garbage.txt")))
        << page.message().toStdString();
    test::writeText(dir + "/nan.csv", "t,ex,ey,ez\n0,1,2,3\n0.01,nan,2,3\n0.02,1,2,3\n");
    EXPECT_FALSE(page.load(QString::fromStdString(dir + "/nan.csv")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("nan.csv"))) << page.message().toStdString();
    EXPECT_FALSE(page.load(QString::fromStdString(dir + "/missing.csv")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("missing.csv")));
    EXPECT_EQ(page.intervals().size(), n);
    EXPECT_EQ(page.samples().size(), xsens().size());

    // Shorter than the initial rest: loaded, but detection says why it found nothing.
    std::string text = "t,ex,ey,ez\n";
    for (int i = 0; i < 500; ++i)
        text += formatSampleLine(0.01 * i, Vec3(1.0, 2.0, 3.0 + 0.001 * (i % 3))) + "\n";
    test::writeText(dir + "/short.csv", text);
    EXPECT_FALSE(page.load(QString::fromStdString(dir + "/short.csv")));
    EXPECT_TRUE(page.message().contains(QStringLiteral("static detection")))
        << page.message().toStdString();
    EXPECT_TRUE(page.intervals().empty());
    EXPECT_FALSE(page.fitButton()->isEnabled());
    // A shorter initial rest makes it usable.
    page.initStaticSpin()->setValue(2.0);
    EXPECT_TRUE(page.detect()) << page.message().toStdString();
}

TEST(GuiStatic, MainWindowHasBothPages)
{
    guitest::guiApp();
    const std::string dir = test::scratchDir();
    QSettings settings(QString::fromStdString(dir + "/settings.ini"), QSettings::IniFormat);
    MainWindow w(&settings);
    auto *tabs = w.findChild<QTabWidget *>();
    ASSERT_NE(tabs, nullptr);
    QStringList titles;
    for (int i = 0; i < tabs->count(); ++i)
        titles << tabs->tabText(i);
    EXPECT_TRUE(titles.contains(QStringLiteral("&Table verification")))
        << titles.join(',').toStdString();
    EXPECT_TRUE(titles.contains(QStringLiteral("&Static calibration")));
}

/// A recording of `poses` random orientations (seed `seed`) in `dir`/`name`; the pose `bad`
/// (−1: none) read 20 % low.
std::string recording(const std::string &dir, const char *name, int poses, unsigned seed,
                      int bad = -1)
{
    std::mt19937 rng(seed);
    const std::vector<Mat3> rotations = test::randomRotations(static_cast<std::size_t>(poses), rng);
    test::RecordingPlan plan;
    plan.restSeconds = 5.0;
    plan.holdSeconds = 3.0;
    plan.moveSeconds = 1.0;
    std::vector<std::pair<double, double>> holds;
    const SensorModel truth = test::typicalTruth(9.80665);
    SampleSeries s = test::simulateRecording(truth, rotations, 9.80665, plan, rng, holds);
    const Vec3 zeroG = test::rawFor(truth, Vec3::Zero());
    if (bad >= 0)
        for (std::size_t i = 0; i < s.size(); ++i)
            if (s.t[i] >= holds[static_cast<std::size_t>(bad)].first &&
                s.t[i] <= holds[static_cast<std::size_t>(bad)].second)
                s.e[i] = zeroG + 0.8 * (s.e[i] - zeroG);
    const std::string file = dir + "/" + name;
    std::string error;
    EXPECT_TRUE(writeSamplesCsv(file, s, error)) << error;
    return file;
}

TEST(GuiStatic, AWrongCalibrationIsRefusedUnlessExportedAnywayAndThenMarked)
{
    guitest::guiApp();
    // 16 poses, of which one was read 20 % low (a glitching sensor): the poses disagree.
    const std::string dir = test::scratchDir();
    ASSERT_NO_FATAL_FAILURE(recording(dir, "glitch.csv", 16, 4, 5));

    StaticPage page;
    page.resize(1250, 860);
    page.show();
    page.initStaticSpin()->setValue(5.0);
    ASSERT_TRUE(page.load(QString::fromStdString(dir + "/glitch.csv")))
        << page.message().toStdString();
    ASSERT_EQ(page.intervals().size(), 17u);
    EXPECT_FALSE(page.fit());
    ASSERT_NE(page.fitResult(), nullptr); // shown, but not a valid calibration
    EXPECT_TRUE(page.message().startsWith(QStringLiteral("Not a valid calibration: pose 5 "
                                                         "disagrees with the others")))
        << page.message().toStdString();
    EXPECT_TRUE(page.message().contains(QStringLiteral("pose 5"))) << page.message().toStdString();
    EXPECT_FALSE(page.notValid().isEmpty());
    EXPECT_TRUE(page.forceBox()->isVisible());
    EXPECT_FALSE(page.forceBox()->isChecked());
    const QString out = QString::fromStdString(dir + "/c.json");
    EXPECT_FALSE(page.exportCoefficients(out));
    EXPECT_TRUE(page.message().startsWith(QStringLiteral("Refused: not a valid calibration")))
        << page.message().toStdString();
    EXPECT_FALSE(fs::exists(out.toStdString()));
    guitest::screenshot(&page, QStringLiteral("static_refused"));
    page.forceBox()->setChecked(true);
    ASSERT_TRUE(page.exportCoefficients(out)) << page.message().toStdString();
    EXPECT_TRUE(readCoefficientsFile(out).forced.startsWith(
        QStringLiteral("pose 5 disagrees with the others")));
    EXPECT_EQ(test::readText(out.toStdString()).rfind("{ \"forced\": \"NOT A VALID CALIBRATION", 0),
              0u);
    // A refit of the same poses without the bad one is valid again, and the box goes away.
    page.selectInterval(5);
    ASSERT_TRUE(page.removeSelected());
    EXPECT_TRUE(page.fit()) << page.message().toStdString();
    EXPECT_TRUE(page.notValid().isEmpty());
    EXPECT_FALSE(page.forceBox()->isVisible());
}

/// No Latin-script word left in `text` (support/latin_words.h), said with the text.
void expectPersian(const QString &text)
{
    const QStringList left = guitest::latinWordsLeft(text);
    EXPECT_TRUE(left.isEmpty()) << left.join(QLatin1Char(' ')).toStdString() << "\n"
                                << text.toStdString();
    EXPECT_TRUE(text.contains(QRegularExpression(QStringLiteral("[\\x{06F0}-\\x{06F9}]"))))
        << text.toStdString();
}

TEST(GuiStatic, RefusalsAndAdviceAreInPersianWithNoEnglishSentence)
{
    guitest::guiApp();
    const std::string dir = test::scratchDir();
    const std::string glitch = recording(dir, "glitch.csv", 16, 4, 5);
    const std::string six = recording(dir, "six.csv", 6, 22);
    const std::string ten = recording(dir, "twelve.csv", 12, 7);
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    {
        StaticPage page;
        page.resize(1250, 860);
        page.show();
        page.initStaticSpin()->setValue(5.0);
        // One pose read wrong: not a valid calibration, which pose and what to do, in Persian.
        ASSERT_TRUE(page.load(QString::fromStdString(glitch))) << page.message().toStdString();
        EXPECT_FALSE(page.fit());
        ASSERT_NE(page.fitResult(), nullptr);
        expectPersian(page.message());
        expectPersian(page.fitLabel()->text()); // the model's name too
        EXPECT_TRUE(page.fitLabel()->text().contains(diagnosisWord("linear")));
        guitest::screenshot(&page, QStringLiteral("static_refused_fa"));

        // Six poses: not enough for the linear model; the label says why, the fit is refused.
        ASSERT_TRUE(page.load(QString::fromStdString(six))) << page.message().toStdString();
        ASSERT_FALSE(page.diagnosis().sufficient);
        expectPersian(page.diagnosisLabel()->text());
        EXPECT_TRUE(
            page.diagnosisLabel()->text().contains(diagnosisText(page.diagnosis().message)));
        EXPECT_FALSE(page.fit());
        expectPersian(page.message());
        guitest::screenshot(&page, QStringLiteral("static_too_few_fa"));

        // Poses removed until they fit the linear model but cannot cross-validate it.
        ASSERT_TRUE(page.load(QString::fromStdString(ten))) << page.message().toStdString();
        CrossValidationAdvice advice;
        while (page.diagnosis().sufficient &&
               !(advice = crossValidationAdvice(page.poseMeans(), NormModel::Linear)).needed) {
            page.selectInterval(static_cast<int>(page.intervals().size()) - 1);
            ASSERT_TRUE(page.removeSelected());
        }
        ASSERT_TRUE(page.diagnosis().sufficient);
        ASSERT_TRUE(advice.needed);
        const QString label = page.diagnosisLabel()->text();
        EXPECT_TRUE(label.contains(diagnosisText(advice.message))) << label.toStdString();
        expectPersian(label);
        guitest::screenshot(&page, QStringLiteral("static_cross_validation_fa"));
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

/// `text` without Latin-script words once `names` (file names, paths) are taken out.
void expectNoLatinWords(const QString &text, const QStringList &names)
{
    const QStringList left = guitest::latinWordsLeft(text, names);
    EXPECT_TRUE(left.isEmpty()) << left.join(QLatin1Char(' ')).toStdString() << "\n"
                                << text.toStdString();
}

TEST(GuiStatic, ARecordingsNotesAndErrorsAreInPersian)
{
    guitest::guiApp();
    const std::string dir = test::scratchDir();
    const std::string file = recording(dir, "rec.csv", 12, 7);
    // The recorder killed mid-write: the last line has no line end.
    {
        std::ofstream out(file, std::ios::app);
        out << "999.5,1";
    }
    const CsvReadResult csv = readSamplesCsv(file);
    ASSERT_EQ(csv.notes.size(), 1u);
    ASSERT_EQ(csv.notes[0].code, DiagnosisCode::SamplesTornLastLine);
    const QString where = QString::fromStdString(csv.notes[0].args[0].text); // file:line
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    {
        StaticPage page;
        page.resize(1250, 860);
        page.show();
        page.initStaticSpin()->setValue(5.0);
        // Loaded with its note, worded in Persian; the file and line stay as they are.
        ASSERT_TRUE(page.load(QString::fromStdString(file))) << page.message().toStdString();
        const QString message = page.message();
        EXPECT_TRUE(message.contains(diagnosisText(csv.notes[0]))) << message.toStdString();
        EXPECT_TRUE(message.contains(where)) << message.toStdString();
        EXPECT_FALSE(message.contains(QStringLiteral("torn write"))) << message.toStdString();
        expectNoLatinWords(message, {where});
        guitest::screenshot(&page, QStringLiteral("static_torn_note_fa"));

        // A folder where a recording was expected: a Persian error naming it.
        EXPECT_FALSE(page.load(QString::fromStdString(dir)));
        EXPECT_TRUE(page.message().contains(QString::fromStdString(dir)))
            << page.message().toStdString();
        EXPECT_TRUE(page.message().contains(diagnosisWord("samples file")))
            << page.message().toStdString();
        expectNoLatinWords(page.message(), {QString::fromStdString(dir)});

        // t going back: the numbers, and the line, in Persian digits.
        const std::string back = dir + "/back.csv";
        test::writeText(back, "t,ex,ey,ez\n0.5,1,2,3\n0.25,1,2,3\n0.75,1,2,3\n");
        EXPECT_FALSE(page.load(QString::fromStdString(back)));
        const QString error = page.message();
        expectNoLatinWords(error, {QString::fromStdString(back) + QStringLiteral(":3")});
        for (const DiagnosisArg &a : {DiagnosisArg::number(0.25, 'g', 9),
                                      DiagnosisArg::number(0.5, 'g', 9), DiagnosisArg::integer(2)})
            EXPECT_TRUE(error.contains(diagnosisArgText(a))) << error.toStdString();
        EXPECT_TRUE(error.contains(QString::fromUtf8("۰٫۲۵"))) << error.toStdString();
        // A bad line: which column and what is wrong, in Persian.
        const std::string nan = dir + "/nan.csv";
        test::writeText(nan, "t,ex,ey,ez\n0,1,2,3\n0.01,1,nan,3\n");
        EXPECT_FALSE(page.load(QString::fromStdString(nan)));
        EXPECT_TRUE(page.message().contains(
            diagnosisText({DiagnosisCode::SamplesValueNaN, {DiagnosisArg::name("ey")}, {}})))
            << page.message().toStdString();
        expectNoLatinWords(page.message(), {QString::fromStdString(nan) + QStringLiteral(":3"),
                                            QStringLiteral("ey")});
        guitest::screenshot(&page, QStringLiteral("static_bad_file_fa"));
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

} // namespace tst_gui_static
