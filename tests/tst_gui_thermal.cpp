// The Thermal page drives the same thermal fit as `accelcal thermal-fit`: the file it saves is
// the command line's byte for byte (but the creation time), a narrow soak is refused in words
// with nothing to save, bad files are named, and the chart shows each axis's drift. Offscreen.
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/latin_words.h"
#include "support/screenshot.h"

#include "ui/i18n/diagnosis_text.h"
#include "ui/i18n/language.h"
#include "ui/thermal_page.h"

#include <QChart>
#include <QChartView>
#include <QPushButton>

#include <gtest/gtest.h>

#include <filesystem>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_thermal {

using namespace accelcal;
using namespace accelcal::ui;

/// A simulated session fitted at 25 °C and its part's soak (FROM:TO °C) in `dir`.
void prepare(const std::string &dir, const std::string &soak)
{
    test::CliResult r = test::runCli({"simulate", "--out", dir, "--seed", "3", "--soak", soak});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = test::runCli({"fit", dir + "/session.json", "-o", dir + "/c.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
}

TEST(GuiThermal, FitsAsTheCommandLineDoesAndSavesTheSameFile)
{
    guitest::guiApp();
    const std::string dir = test::scratchDir();
    prepare(dir, "15:45");
    const test::CliResult cli =
        test::runCli({"thermal-fit", dir + "/c.json", dir + "/soak.csv", "-o", dir + "/cli.json"});
    ASSERT_EQ(cli.exitCode, 0) << cli.err;

    ThermalPage page;
    page.resize(1000, 760);
    page.show();
    auto *save = page.findChild<QPushButton *>(QString(), Qt::FindChildrenRecursively);
    ASSERT_NE(save, nullptr);
    EXPECT_FALSE(page.fit()) << "nothing opened yet";
    EXPECT_TRUE(page.message().contains("Open a calibration"));
    ASSERT_TRUE(page.loadCoefficients(QString::fromStdString(dir + "/c.json")))
        << page.message().toStdString();
    EXPECT_TRUE(page.message().contains("calibrated at 25.0–25.0 °C"));
    ASSERT_TRUE(page.loadSoak(QString::fromStdString(dir + "/soak.csv")));
    ASSERT_TRUE(page.fit()) << page.message().toStdString();
    EXPECT_TRUE(page.resultText().contains("thermal model: order 2 about 25.00 °C"))
        << page.resultText().toStdString();
    EXPECT_TRUE(page.resultText().contains("z: offset drift +0.05996 ± 0.0025 mg/°C"))
        << page.resultText().toStdString();
    const QString out = QString::fromStdString(dir + "/gui.json");
    ASSERT_TRUE(page.save(out)) << page.message().toStdString();
    EXPECT_EQ(test::textWithoutCreationTime(out.toStdString()),
              test::textWithoutCreationTime(dir + "/cli.json"));
    // The chart: per axis the block means and the fitted curve.
    const QChart *chart = page.findChild<QChartView *>()->chart();
    ASSERT_NE(chart, nullptr);
    EXPECT_EQ(chart->series().size(), 6);
    guitest::screenshot(&page, QStringLiteral("thermal_fit"));

    // Sensitivity from one pose is refused in words; nothing to save.
    page.setSensitivity(true);
    EXPECT_FALSE(page.fit());
    EXPECT_TRUE(page.message().contains("sensitivity drift on axis x needs poses"))
        << page.message().toStdString();
    EXPECT_FALSE(page.save(QString::fromStdString(dir + "/none.json")));
    EXPECT_FALSE(std::filesystem::exists(dir + "/none.json"));
}

TEST(GuiThermal, NarrowSoakAndBadFilesAreRefusedInWords)
{
    guitest::guiApp();
    const std::string dir = test::scratchDir();
    prepare(dir, "24:26");
    ThermalPage page;
    ASSERT_TRUE(page.loadCoefficients(QString::fromStdString(dir + "/c.json")));
    ASSERT_TRUE(page.loadSoak(QString::fromStdString(dir + "/soak.csv")));
    EXPECT_FALSE(page.fit());
    EXPECT_TRUE(page.message().contains("covers only")) << page.message().toStdString();
    EXPECT_TRUE(page.message().contains("warm up from cold")) << page.message().toStdString();

    test::writeText(dir + "/bad.json", "{\"format\": \"accelcal-coefficients\"");
    EXPECT_FALSE(page.loadCoefficients(QString::fromStdString(dir + "/bad.json")));
    EXPECT_TRUE(page.message().contains("bad.json")) << page.message().toStdString();
    EXPECT_FALSE(page.loadSoak(QString::fromStdString(dir)));
    EXPECT_TRUE(page.message().contains("is a folder")) << page.message().toStdString();
    test::writeText(dir + "/plain.csv", "t,ex,ey,ez\n0,1,2,3\n");
    EXPECT_TRUE(page.loadSoak(QString::fromStdString(dir + "/plain.csv")));
    EXPECT_TRUE(page.message().contains("has no temperature column"));
}

TEST(GuiThermal, ARefusedSoakIsExplainedInPersianWithNoEnglishSentence)
{
    guitest::guiApp();
    const std::string dir = test::scratchDir() + "/narrow";
    prepare(dir, "24:26");
    const std::string wide = test::scratchDir() + "/wide";
    prepare(wide, "15:45");
    ASSERT_TRUE(installLanguage(QStringLiteral("fa")));
    {
        ThermalPage page;
        page.resize(1000, 760);
        page.show();
        ASSERT_TRUE(page.loadCoefficients(QString::fromStdString(dir + "/c.json")));
        ASSERT_TRUE(page.loadSoak(QString::fromStdString(dir + "/soak.csv")));
        // Too narrow a swing: why, and how to record a soak that is not.
        EXPECT_FALSE(page.fit());
        const QString why = page.message();
        EXPECT_TRUE(guitest::latinWordsLeft(why).isEmpty())
            << guitest::latinWordsLeft(why).join(QLatin1Char(' ')).toStdString() << "\n"
            << why.toStdString();
        // Its numbers are in Persian digits.
        EXPECT_TRUE(why.contains(QRegularExpression(QStringLiteral("[\\x{06F0}-\\x{06F9}]"))))
            << why.toStdString();
        guitest::screenshot(&page, QStringLiteral("thermal_refused_fa"));
        // The sensitivity drift from one pose: the axis stays x, the rest is Persian.
        ASSERT_TRUE(page.loadSoak(QString::fromStdString(wide + "/soak.csv")));
        page.setSensitivity(true);
        EXPECT_FALSE(page.fit());
        const QString pose = page.message();
        EXPECT_TRUE(guitest::latinWordsLeft(pose).isEmpty())
            << guitest::latinWordsLeft(pose).join(QLatin1Char(' ')).toStdString() << "\n"
            << pose.toStdString();
        EXPECT_NE(pose, why);
        // A soak wide enough: the model and its drifts in Persian, in Persian digits (the
        // units stay SI symbols).
        page.setSensitivity(false);
        ASSERT_TRUE(page.fit()) << page.message().toStdString();
        const QString model = page.resultText();
        const QStringList units{QStringLiteral("mg/°C²"), QStringLiteral("mg/°C")};
        EXPECT_TRUE(guitest::latinWordsLeft(model, units).isEmpty())
            << guitest::latinWordsLeft(model, units).join(QLatin1Char(' ')).toStdString() << "\n"
            << model.toStdString();
        EXPECT_TRUE(guitest::latinDigitsLeft(model).isEmpty())
            << guitest::latinDigitsLeft(model).join(QStringLiteral(" | ")).toStdString();
        // Its terms joined as Persian joins a list.
        EXPECT_TRUE(model.contains(QString::fromUtf8("mg/°C، "))) << model.toStdString();
        guitest::screenshot(&page, QStringLiteral("thermal_fit_fa"));
    }
    ASSERT_TRUE(installLanguage(QStringLiteral("en")));
}

} // namespace tst_gui_thermal
