// The calibration certificate: rendered through the CLI as a user does (English and Persian),
// checked page by page with pdftotext against `accelcal fit --json`, rasterised with pdftoppm;
// the verification section from given metrics; the chart builders; the language choice; and
// every bad input of `accelcal report`.
#include "accelcal_version.h"
#include "adapters/formats/json_util.h"
#include "adapters/formats/session_json.h"
#include "core/calib/expanded_uncertainty.h"
#include "core/calib/thermal.h"
#include "core/io/samples_csv.h"
#include "support/cli_runner.h"
#include "support/pdf_text.h"
#include "support/shared_folder.h"
#include "support/store_environment.h"
#include "ui/charts/charts.h"
#include "ui/i18n/language.h"
#include "ui/report/certificate.h"
#include "ui/report/result_table.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QBarCategoryAxis>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineSeries>
#include <QRegularExpression>
#include <QSettings>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_report {

using namespace accelcal;
using namespace accelcal::test;

int pdfPages(const std::string &pdf)
{
    const QString text = pdfText(pdf);
    return static_cast<int>(text.count(QLatin1Char('\f')));
}

/// `text` without any white space: pdftotext puts a table's cells on lines of their own and
/// sometimes drops the space before a narrow glyph ("4%"), so rows are compared without it.
QString compact(const QString &text)
{
    QString s = text;
    s.remove(QRegularExpression(QStringLiteral("\\s")));
    return s;
}

/// The 1-based page of `pdf` whose text contains `s` (0: none), lines joined.
int pageWith(const std::string &pdf, const QString &s)
{
    const QStringList pages = pdfText(pdf).split(QLatin1Char('\f'));
    for (int i = 0; i < pages.size(); ++i)
        if (pdfHas(pages[i].simplified(), s))
            return i + 1;
    return 0;
}

/// mg as the certificate prints them (English): 2 decimals below 10 mg, else 1.
QString mgCell(double mps2, double g)
{
    const double v = mps2 / (1e-3 * g);
    return QString::number(v, 'f', v < 10.0 ? 2 : 1);
}

/// A share as the certificate prints it (English): whole percent, "<1 %" for a small one.
QString shareCell(double fraction)
{
    if (fraction > 0.0 && fraction < 0.005)
        return QStringLiteral("<1 %");
    return QStringLiteral("%1 %").arg(QString::number(100.0 * fraction, 'f', 0));
}

struct Campaign
{
    std::string dir, session, coefficients;
    QJsonObject fit; ///< accelcal fit --json (its output, kept as fit.json)
};

const Campaign &campaign()
{
    static Campaign c = [] {
        Campaign k;
        k.dir = sharedFolder("report-campaign", [](const std::string &d) {
            const bool simulated = runCli({"simulate", "--out", d, "--seed", "5"}).exitCode == 0;
            EXPECT_TRUE(simulated);
            const bool fitted =
                runCli({"fit", d + "/session.json", "-o", d + "/C.json"}).exitCode == 0;
            EXPECT_TRUE(fitted);
            const CliResult j = runCli({"fit", d + "/session.json", "--json"});
            EXPECT_EQ(j.exitCode, 0) << j.err;
            writeText(d + "/fit.json", j.out);
            return simulated && fitted && j.exitCode == 0;
        });
        k.session = k.dir + "/session.json";
        k.coefficients = k.dir + "/C.json";
        k.fit = QJsonDocument::fromJson(QByteArray::fromStdString(readText(k.dir + "/fit.json")))
                    .object();
        return k;
    }();
    return c;
}

TEST(Report, EnglishCertificateHasEverySectionAndTheFitsNumbers)
{
    const Campaign &c = campaign();
    const std::string pdf = scratchDir() + "/report.pdf";
    const CliResult r =
        runCli({"report", c.session, "--coefficients", c.coefficients, "-o", pdf, "--lang", "en"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QString text = pdfText(pdf);
    const int pages = pdfPages(pdf);
    EXPECT_GE(pages, 4);
    EXPECT_LE(pages, 8);
    for (const char *s :
         {"Accelerometer calibration certificate", "SIM-0001", "accelcal " ACCELCAL_VERSION,
          "Calibration", "9.80665 m/s²", "25.0 °C", "Method", "slide+static", "A.3 Trials",
          "Coefficients (raw units → m/s², fixture frame), ± 1σ",
          "What the trials do not determine", "Verification against the table",
          "Normalised residual per trial", "page 1 of", "session.json", "C.json",
          "Annex A — trial data"})
        EXPECT_TRUE(pdfHas(text, QString::fromUtf8(s))) << s;
    // Every trial, with the normalised residual `fit --json` reports, to the 2 decimals printed.
    const QJsonArray trials = c.fit.value(QStringLiteral("trials")).toArray();
    ASSERT_GT(trials.size(), 10);
    for (const QJsonValue &v : trials) {
        const QJsonObject t = v.toObject();
        EXPECT_TRUE(text.contains(t.value(QStringLiteral("id")).toString()));
        const QString norm =
            QString::number(t.value(QStringLiteral("normalised_residual")).toDouble(), 'f', 2);
        EXPECT_TRUE(text.contains(norm)) << norm.toStdString();
    }
    // T[x,x] ± σ as in the coefficients file, 6 and 2 significant digits.
    const QJsonObject coeffs = c.fit.value(QStringLiteral("coefficients")).toObject();
    const double txx = coeffs.value(QStringLiteral("T")).toArray()[0].toArray()[0].toDouble();
    const double sxx = coeffs.value(QStringLiteral("sigma"))
                           .toObject()
                           .value(QStringLiteral("T"))
                           .toArray()[0]
                           .toArray()[0]
                           .toDouble();
    const QString cell =
        QStringLiteral("%1 ± %2").arg(QLocale(QLocale::English).toString(txx, 'g', 6),
                                      QLocale(QLocale::English).toString(sxx, 'g', 2));
    EXPECT_TRUE(pdfHas(text, cell)) << cell.toStdString();
    // The datasheet figures ± 1σ of the annex: each axis's sensitivity ± σ as `fit --json` gives
    // it (the same function; tst_cli_fit checks it against the model), to the σ's second digit.
    EXPECT_TRUE(pdfHas(text, QStringLiteral("A.2 Datasheet figures, ± 1σ")));
    EXPECT_TRUE(pdfHas(text, QStringLiteral("limits of the mpu6050 datasheet")));
    EXPECT_TRUE(
        pdfHas(text, QStringLiteral("Every figure is inside the mpu6050 datasheet's limits.")));
    const QJsonArray axes = c.fit.value(QStringLiteral("datasheet_figures"))
                                .toObject()
                                .value(QStringLiteral("axes"))
                                .toArray();
    ASSERT_EQ(axes.size(), 3);
    for (const QJsonValue &a : axes) {
        const QJsonObject s =
            a.toObject().value(QStringLiteral("sensitivity_lsb_per_g")).toObject();
        const double v = s.value(QStringLiteral("value")).toDouble();
        const double sd = s.value(QStringLiteral("sigma")).toDouble();
        const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(sd))), 0, 3);
        const QString sens =
            QStringLiteral("%1 ± %2").arg(v, 0, 'f', decimals).arg(sd, 0, 'f', decimals);
        EXPECT_TRUE(pdfHas(text, sens)) << sens.toStdString();
    }
    // What the estimator says is undetermined appears in words.
    for (const QJsonValue &u : c.fit.value(QStringLiteral("undetermined")).toArray())
        EXPECT_TRUE(pdfHas(text, u.toObject().value(QStringLiteral("what")).toString().left(12)));

    // The expanded uncertainty (k = 2): each row of the table as expandedUncertainty() gives it
    // for the same fit, made here from the session (the coefficients were fitted with the
    // default options), to the digits printed; and the same as `fit --json` states it.
    const LoadedSession session = loadSession(QString::fromStdString(c.session));
    const FitResult fit = fitSession(session.info, session.samples, FitOptions{});
    ASSERT_TRUE(fit.determined) << fit.refusal;
    const ExpandedUncertainty u = expandedUncertainty(fit, session.samples);
    ASSERT_TRUE(u.valid) << u.refusal;
    ASSERT_TRUE(u.budgetSplit);
    ASSERT_TRUE(u.sessionRangeMeasured);
    const double g = session.info.gravity;
    const QString flat = compact(text);
    EXPECT_TRUE(pdfHas(text, QStringLiteral("Expanded uncertainty and its budget")));
    EXPECT_TRUE(pdfHas(text.simplified(),
                       QStringLiteral("U = 2·u_c (GUM, k = 2, about 95 % coverage), from the "
                                      "parameter covariance and the model error, worst and RMS "
                                      "over 1000 orientations")));
    const QString range = QStringLiteral("over the session's %1–%2 g")
                              .arg(u.session.minG, 0, 'f', 3)
                              .arg(u.session.maxG, 0, 'f', 3);
    auto row = [&](const QString &name, const std::function<QString(int)> &value) {
        QString cells = name;
        for (int a = 0; a < 3; ++a)
            cells += value(a);
        EXPECT_TRUE(pdfHas(flat, compact(cells))) << cells.toStdString();
    };
    auto axis = [](const UncertaintyShell &s, int a) -> const AxisUncertainty & {
        return s.axis[static_cast<std::size_t>(a)];
    };
    row(QStringLiteral("U (k = 2) at 1 g, worst"),
        [&](int a) { return mgCell(axis(u.oneG, a).worstMps2, g); });
    row(QStringLiteral("U (k = 2) at 1 g, RMS"),
        [&](int a) { return mgCell(axis(u.oneG, a).rmsMps2, g); });
    row(QStringLiteral("U (k = 2) %1, worst").arg(range),
        [&](int a) { return mgCell(axis(u.session, a).worstMps2, g); });
    row(QStringLiteral("U (k = 2) %1, RMS").arg(range),
        [&](int a) { return mgCell(axis(u.session, a).rmsMps2, g); });
    for (const auto &[source, name] : {std::pair{UncertaintySource::Noise, "sensor noise"},
                                       std::pair{UncertaintySource::Fixture, "fixture placement"},
                                       std::pair{UncertaintySource::Caliper, "caliper"},
                                       std::pair{UncertaintySource::Model, "model error"}})
        row(QStringLiteral("Budget at 1 g: %1").arg(QLatin1String(name)),
            [&, src = source](int a) { return shareCell(axis(u.oneG, a).share(src)); });
    row(QStringLiteral("One raw sample's noise, 1σ (not in U)"),
        [&](int a) { return mgCell(u.sampleNoiseSigma[a], g); });
    // `fit --json` (another process, the fit `accelcal fit` made the file with) agrees.
    const QJsonArray records = c.fit.value(QStringLiteral("expanded_uncertainty")).toArray();
    ASSERT_EQ(records.size(), 6);
    for (int k = 0; k < 6; ++k) {
        const QJsonObject rec = records[k].toObject();
        const UncertaintyShell &sh = k < 3 ? u.oneG : u.session;
        EXPECT_NEAR(rec.value(QStringLiteral("worst_mps2")).toDouble(), axis(sh, k % 3).worstMps2,
                    1e-9);
        EXPECT_NEAR(rec.value(QStringLiteral("rms_mps2")).toDouble(), axis(sh, k % 3).rmsMps2,
                    1e-9);
    }
    // The temperature of the rests used (the session records one), over which U holds, as in
    // `fit --json`; and the range covered, without a thermal compensation.
    const QJsonObject temp = c.fit.value(QStringLiteral("temperature")).toObject();
    ASSERT_TRUE(temp.value(QStringLiteral("recorded")).toBool());
    const std::optional<TemperatureSpan> rests = fitTemperatureSpan(fit, session.samples);
    ASSERT_TRUE(rests.has_value());
    EXPECT_DOUBLE_EQ(rests->minC, temp.value(QStringLiteral("min_c")).toDouble());
    EXPECT_DOUBLE_EQ(rests->maxC, temp.value(QStringLiteral("max_c")).toDouble());
    EXPECT_TRUE(pdfHas(text.simplified(),
                       QStringLiteral("Temperature of the rests used: %1–%2 °C (mean %3 °C); U "
                                      "holds over this range.")
                           .arg(rests->minC, 0, 'f', 1)
                           .arg(rests->maxC, 0, 'f', 1)
                           .arg(rests->meanC, 0, 'f', 1)))
        << text.toStdString();
    EXPECT_TRUE(pdfHas(text, QStringLiteral("Temperature range")));
    EXPECT_TRUE(pdfHas(text.simplified(),
                       QStringLiteral("Range covered: %1–%2 °C, the temperature of the rests "
                                      "used. The coefficients file has no thermal compensation.")
                           .arg(rests->minC, 0, 'f', 1)
                           .arg(rests->maxC, 0, 'f', 1)));
    EXPECT_FALSE(pdfHas(text, QStringLiteral("temperature not recorded")));
    // The page with the section, rasterised for a look (scratch folder, uncertainty-N.png).
    const int uPage = pageWith(pdf, QStringLiteral("Expanded uncertainty and its budget"));
    ASSERT_GT(uPage, 0);
    ASSERT_EQ(shell("pdftoppm -r 80 -png -f " + std::to_string(uPage) + " -l " +
                    std::to_string(uPage) + " '" + pdf + "' '" + scratchDir() + "/uncertainty'"),
              0);

    // A rasterised page: A4 at 50 dpi, with ink on it (text and the residual chart's bars).
    ASSERT_EQ(shell("pdftoppm -r 50 -png -f 1 -l 1 '" + pdf + "' '" + scratchDir() + "/page'"), 0);
    QImage page(QString::fromStdString(scratchDir() + "/page-1.png"));
    ASSERT_FALSE(page.isNull());
    EXPECT_NEAR(page.width(), 413, 2); // 210 mm
    EXPECT_NEAR(page.height(), 585, 2);
    long dark = 0;
    for (int y = 0; y < page.height(); ++y)
        for (int x = 0; x < page.width(); ++x)
            dark += qGray(page.pixel(x, y)) < 128;
    EXPECT_GT(dark, 2000);
}

ui::CertificateInput certificateInput(); // the campaign's, issued 2026-12-12 10:00 UTC

/// "value ± U" as page 1 prints it in `loc`: U = 2σ, both to U's second significant digit, at
/// most `maxDecimals` decimals.
QString valueU(const QJsonObject &figure, int maxDecimals, const QLocale &loc)
{
    const double v = figure.value(QStringLiteral("value")).toDouble();
    const double u = 2.0 * figure.value(QStringLiteral("sigma")).toDouble();
    const int decimals =
        std::clamp(1 - static_cast<int>(std::floor(std::log10(u))), 0, maxDecimals);
    QLocale plain = loc; // as the certificate prints them: 16384, not 16,384
    plain.setNumberOptions(plain.numberOptions() | QLocale::OmitGroupSeparator);
    // Without the left-to-right mark of the Persian minus sign, which pdfText() takes out.
    return QStringLiteral("%1 ± %2")
        .arg(plain.toString(v, 'f', decimals), plain.toString(u, 'f', decimals))
        .remove(QChar(0x200E));
}

/// The page-1 cells of one sensor axis from `fit --json`'s datasheet figures: sensitivity,
/// deviation from nominal, zero-g offset (mg), the two cross-axis figures and the nonlinearity.
QStringList pageOneCells(const QJsonObject &axis, const QLocale &loc)
{
    QStringList cells{
        valueU(axis.value(QStringLiteral("sensitivity_lsb_per_g")).toObject(), 2, loc),
        valueU(axis.value(QStringLiteral("sensitivity_deviation_pct")).toObject(), 4, loc),
        valueU(axis.value(QStringLiteral("zero_g_offset_mg")).toObject(), 3, loc)};
    for (const QJsonValue &c : axis.value(QStringLiteral("cross_axis")).toArray())
        cells << valueU(c.toObject().value(QStringLiteral("pct")).toObject(), 3, loc);
    cells << valueU(axis.value(QStringLiteral("nonlinearity_ug_per_g2")).toObject(), 0, loc);
    return cells;
}

TEST(Report, PageOneIsTheCertificateInEnglishAndPersian)
{
    // As a user makes it: simulate, fit, report with the names of who calibrated, who approves
    // and where; in a calibration store of this case's own.
    const std::string dir = scratchDir();
    const test::StoreEnvironment store(QString::fromStdString(dir + "/store"));
    ASSERT_EQ(runCli({"simulate", "--out", dir + "/S", "--seed", "5"}).exitCode, 0);
    const std::string session = dir + "/S/session.json", coeffs = dir + "/S/c.json";
    ASSERT_EQ(runCli({"fit", session, "-o", coeffs}).exitCode, 0);
    const CliResult json = runCli({"fit", session, "--json"});
    ASSERT_EQ(json.exitCode, 0) << json.err;
    const QJsonObject fit = QJsonDocument::fromJson(QByteArray::fromStdString(json.out)).object();
    const QJsonArray axes = fit.value(QStringLiteral("datasheet_figures"))
                                .toObject()
                                .value(QStringLiteral("axes"))
                                .toArray();
    ASSERT_EQ(axes.size(), 3);
    const QJsonArray u = fit.value(QStringLiteral("expanded_uncertainty")).toArray();
    ASSERT_EQ(u.size(), 6);

    const std::string en = dir + "/cert.pdf";
    CliResult r =
        runCli({"report", session, "--coefficients", coeffs, "-o", en, "--lang", "en", "--operator",
                "Sara Rahimi", "--approver", "K. Amini", "--laboratory", "Bench Lab 3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QString all = pdfText(en);
    const QStringList pages = all.split(QLatin1Char('\f'), Qt::SkipEmptyParts);
    const int count = pdfPages(en);
    EXPECT_LE(count, 5); // 6 when the 84 trials came first
    const QString page1 = pdfText(en, 1);
    const QString flat1 = page1.simplified();
    const QString rows1 = pdfLayoutText(en, 1).simplified(); // each key beside its value
    // The certificate number, of the sensor and the issue time, on every page with "page N of M".
    const QRegularExpressionMatch number =
        QRegularExpression(QStringLiteral("SIM-0001-\\d{8}T\\d{6}Z")).match(page1);
    ASSERT_TRUE(number.hasMatch()) << page1.toStdString();
    ASSERT_EQ(pages.size(), count);
    for (int p = 0; p < count; ++p)
        EXPECT_TRUE(pdfHas(pages[p].simplified(),
                           QStringLiteral("Calibration certificate %1 · page %2 of %3")
                               .arg(number.captured(0))
                               .arg(p + 1)
                               .arg(count)))
            << "page " << p + 1;
    // The item, the laboratory, the date and conditions.
    for (const char *s :
         {"Accelerometer calibration certificate", "Certificate number", "Item calibrated",
          "Sensor SIM-0001", "Part mpu6050", "Raw output units counts",
          "Nominal scale 16384 counts per g", "Laboratory Bench Lab 3", "Calibrated 20",
          "Local gravity 9.80665 m/s²",
          "Temperature 25.0–25.0 °C measured by the sensor over the rests used (mean 25.0 °C); "
          "25.0 °C stated for the session",
          "slide+static fit of the quadratic (1 g sphere pinned) model to 84 of 84 trials"})
        EXPECT_TRUE(pdfHas(rows1, QString::fromUtf8(s))) << s << "\n" << rows1.toStdString();
    // The result ± U (k = 2) per axis, as `fit --json` gives the figures (another process).
    EXPECT_TRUE(pdfHas(flat1, QStringLiteral("Result (k = 2)")));
    const QLocale c(QLocale::English);
    for (const QJsonValue &a : axes)
        for (const QString &cell : pageOneCells(a.toObject(), c))
            EXPECT_TRUE(pdfHas(page1, cell)) << cell.toStdString();
    // U of the calibrated output at 1 g, worst and RMS, per axis in mg.
    const double g = 9.80665;
    const QString flatCompact = compact(page1);
    for (const auto &[label, key] : {std::pair{"U (k = 2) at 1 g, worst", "worst_mps2"},
                                     std::pair{"U (k = 2) at 1 g, RMS", "rms_mps2"}}) {
        QString row = QLatin1String(label);
        for (int k = 0; k < 3; ++k)
            row += mgCell(u[k].toObject().value(QLatin1String(key)).toDouble(), g);
        EXPECT_TRUE(pdfHas(flatCompact, compact(row))) << row.toStdString();
    }
    // The statement of conformity with its decision rule, and who stands behind it.
    EXPECT_TRUE(pdfHas(flat1, QStringLiteral("Statement of conformity Conforms to the mpu6050 "
                                             "datasheet: for all 15 figures with a datasheet "
                                             "limit, the value ± U lies inside the limit.")))
        << page1.toStdString();
    EXPECT_TRUE(pdfHas(flat1, QStringLiteral("Decision rule: a statement with a guard band equal "
                                             "to U (ILAC-G8:09/2019, 4.2.3; JCGM 106:2012).")));
    EXPECT_TRUE(pdfHas(flat1, QStringLiteral("otherwise it is indeterminate")));
    EXPECT_TRUE(pdfHas(flat1, QStringLiteral("The calibration history holds no earlier "
                                             "calibration of SIM-0001.")));
    for (const char *s :
         {"Performed by", "Sara Rahimi", "Approved by", "K. Amini", "Name, signature and date"})
        EXPECT_TRUE(pdfHas(page1, QLatin1String(s))) << s;
    // Page 1 is the certificate alone: the trials, the coefficients and the model selection's
    // notes are in the annex, after the method.
    for (const char *s :
         {"Caliper (mm)", "A.1 Coefficients", "Note: ", "Annex A", "Method The sensor"})
        EXPECT_FALSE(pdfHas(flat1, QLatin1String(s))) << s;
    const int annex = pageWith(en, QStringLiteral("Annex A — trial data"));
    ASSERT_GT(annex, 2);
    EXPECT_EQ(pageWith(en, QStringLiteral("The sensor was mounted in a fixture")), 2);
    EXPECT_GE(pageWith(en, QStringLiteral("A.3 Trials")), annex);
    // The fit's notes on its model selection (the refit's are the same): in the annex only.
    const QJsonArray notes = fit.value(QStringLiteral("notes")).toArray();
    ASSERT_FALSE(notes.isEmpty());
    EXPECT_GE(pageWith(en, QStringLiteral("A.4 Notes of the model selection")), annex);
    for (const QJsonValue &n : notes)
        EXPECT_GE(pageWith(en, n.toString().left(40)), annex) << n.toString().toStdString();
    EXPECT_TRUE(pdfHas(pages.back().simplified(),
                       QStringLiteral("End of certificate %1.").arg(number.captured(0))));
    ASSERT_EQ(shell("pdftoppm -f 1 -l 1 -png -r 60 '" + en + "' '" + dir + "/en'"), 0);

    // Without names, the lines are left to sign and the laboratory is "not stated".
    const std::string blank = dir + "/blank.pdf";
    r = runCli({"report", session, "--coefficients", coeffs, "-o", blank, "--lang", "en"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QString blank1 = pdfLayoutText(blank, 1).simplified();
    EXPECT_TRUE(pdfHas(blank1, QStringLiteral("Laboratory not stated")));
    EXPECT_TRUE(pdfHas(blank1, QStringLiteral("Performed by Approved by"))) << blank1.toStdString();
    EXPECT_FALSE(pdfHas(blank1, QStringLiteral("Sara Rahimi")));
    // The session's own laboratory and operator (what the wizard's session page records) fill
    // them; --operator still decides.
    QJsonObject manifest =
        QJsonDocument::fromJson(QByteArray::fromStdString(readText(session))).object();
    manifest[QStringLiteral("laboratory")] = QStringLiteral("Lab of the session");
    manifest[QStringLiteral("operator")] = QStringLiteral("Operator of the session");
    const std::string named = dir + "/S/named.json";
    writeText(named, QJsonDocument(manifest).toJson().toStdString());
    r = runCli({"report", named, "--coefficients", coeffs, "-o", blank, "--lang", "en"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    QString named1 = pdfLayoutText(blank, 1).simplified();
    EXPECT_TRUE(pdfHas(named1, QStringLiteral("Laboratory Lab of the session")));
    EXPECT_TRUE(pdfHas(named1, QStringLiteral("Operator of the session")));
    r = runCli({"report", named, "--coefficients", coeffs, "-o", blank, "--lang", "en",
                "--operator", "Someone Else"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    named1 = pdfLayoutText(blank, 1).simplified();
    EXPECT_TRUE(pdfHas(named1, QStringLiteral("Someone Else")));
    EXPECT_FALSE(pdfHas(named1, QStringLiteral("Operator of the session")));
    EXPECT_TRUE(pdfHas(named1, QStringLiteral("Lab of the session")));

    // Persian: the same page 1, right to left, every number in Persian digits; the names as
    // given, the certificate number and the sensor id as they are.
    const std::string fa = dir + "/cert-fa.pdf";
    r = runCli({"report", session, "--coefficients", coeffs, "-o", fa, "--lang", "fa", "--operator",
                "سارا رحیمی", "--approver", "K. Amini", "--laboratory", "آزمایشگاه ۳"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(pdfPages(fa), count);
    const QString fa1 = pdfText(fa, 1);
    const QString faFlat = compact(fa1);
    for (const char *s :
         {"گواهی کالیبراسیون", "شمارهٔ گواهی", "وسیلهٔ کالیبره‌شده", "آزمایشگاه",
          "نتیجه", "بیانیهٔ انطباق", "منطبق است", "قاعدهٔ تصمیم", "انجام‌دهنده",
          "تأییدکننده", "سارا", "رحیمی"})
        EXPECT_TRUE(pdfHas(faFlat, compact(QString::fromUtf8(s)).remove(QChar(0x200C)).left(4)))
            << s;
    EXPECT_TRUE(fa1.contains(number.captured(0).left(9))) << fa1.toStdString(); // SIM-0001-…
    const QLocale persian(QLocale::Persian, QLocale::Iran);
    for (const QJsonValue &a : axes) {
        const QStringList latin = pageOneCells(a.toObject(), c);
        const QStringList local = pageOneCells(a.toObject(), persian);
        for (int k = 0; k < local.size(); ++k) {
            // Each number of the cell in Persian digits; none in Latin ones.
            for (const QString &n : local[k].split(QStringLiteral(" ± ")))
                EXPECT_TRUE(fa1.contains(n)) << n.toStdString();
            EXPECT_FALSE(fa1.contains(latin[k].split(QStringLiteral(" ± ")).front()))
                << latin[k].toStdString();
        }
    }
    // No Latin digit is left on page 1 but in identifiers: the certificate number, the sensor
    // id, the part, the documents the decision rule cites, units (m/s², µg/g², "2" once NFKC
    // has normalised them) and the model's name as the coefficients file gives it.
    QString rest = fa1;
    rest.remove(QRegularExpression(QStringLiteral("SIM-0001-\\d{8}T\\d{6}Z"))); // issued anew
    for (const QString &id :
         {QStringLiteral("SIM-0001"), QStringLiteral("mpu6050"), QStringLiteral("ILAC-G8:09/2019"),
          QStringLiteral("JCGM 106:2012"), QStringLiteral("m/s²"), QString::fromUtf8("µg/g²"),
          QStringLiteral("1 g sphere pinned")})
        rest.remove(id.normalized(QString::NormalizationForm_KC));
    const QRegularExpressionMatch latin =
        QRegularExpression(QStringLiteral(".{0,30}[0-9].{0,30}")).match(rest);
    EXPECT_FALSE(latin.hasMatch()) << latin.captured(0).toStdString();
    EXPECT_TRUE(fa1.contains(persian.toString(9.80665, 'g', 7))) << "gravity";
    EXPECT_TRUE(fa1.contains(QString::fromUtf8("۱۶۳۸۴"))) << "nominal scale";
    EXPECT_FALSE(fa1.contains(QStringLiteral("9.80665")));
    EXPECT_FALSE(fa1.contains(QStringLiteral("Conforms")));
    ASSERT_EQ(shell("pdftoppm -f 1 -l 1 -png -r 60 '" + fa + "' '" + dir + "/fa'"), 0);
    // The model selection's notes (annex A.4) are worded in Persian too (issue 30): each is there
    // after its "Note:", and none is left in English.
    const QString faAll = compact(pdfText(fa));
    EXPECT_TRUE(pdfHas(faAll, compact(QString::fromUtf8("توجه:")).left(4)));
    for (const QJsonValue &n : notes)
        EXPECT_FALSE(pdfHas(faAll, compact(n.toString().left(40)))) << n.toString().toStdString();

    // A second calibration of the same id in the store: page 1 gives the change since it.
    ASSERT_EQ(runCli({"simulate", "--out", dir + "/T", "--seed", "6"}).exitCode, 0);
    ASSERT_EQ(runCli({"fit", dir + "/T/session.json", "-o", dir + "/T/c.json"}).exitCode, 0);
    r = runCli({"report", session, "--coefficients", coeffs, "-o", blank, "--lang", "en"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QString again = pdfText(blank, 1).simplified();
    EXPECT_TRUE(pdfHas(again, QStringLiteral("Against the previous calibration of SIM-0001, "
                                             "made 20")))
        << again.toStdString();
    EXPECT_TRUE(
        QRegularExpression(QStringLiteral("\\d+ figures: \\d+ not significant, \\d+ possibly "
                                          "changed, \\d+ changed\\."))
            .match(again)
            .hasMatch())
        << again.toStdString();
    EXPECT_FALSE(pdfHas(again, QStringLiteral("holds no earlier calibration")));
}

TEST(Report, ResultTableWordsEachOutcomeOfTheDecisionRule)
{
    ui::installLanguage(QStringLiteral("en"));
    // The campaign's figures against the ADXL355's tighter limits (±1 % sensitivity and
    // cross-axis): several lie wholly outside them.
    ui::CertificateInput in = certificateInput();
    in.session.part = "adxl355";
    const DatasheetFigures d =
        datasheetFigures(in.coefficients.model, figuresCovariance(in.refit), in.session);
    ASSERT_TRUE(d.valid);
    const QLocale en(QLocale::English);
    ui::ResultTable t = ui::resultTable(d, {}, en);
    ASSERT_TRUE(t.stated);
    EXPECT_EQ(t.overall, Conformity::DoesNotConform);
    EXPECT_TRUE(t.statement.startsWith(QStringLiteral("Does not conform to the adxl355 "
                                                      "datasheet: for ")))
        << t.statement.toStdString();
    EXPECT_TRUE(t.statement.contains(QStringLiteral("the value ∓ U lies outside the limit (")));
    EXPECT_TRUE(t.statement.contains(QStringLiteral("sensitivity deviation, axis x")));
    ASSERT_GE(t.rows.size(), 7u);
    EXPECT_EQ(t.rows[1][5], QStringLiteral("does not conform")); // deviation, every axis
    // The same part through the certificate: page 1 says it, with the rule.
    const std::string pdf = scratchDir() + "/adxl355.pdf";
    QString error;
    ASSERT_TRUE(ui::writeCertificatePdf(in, QString::fromStdString(pdf), error))
        << error.toStdString();
    EXPECT_TRUE(pdfHas(pdfText(pdf, 1).simplified(), t.statement));

    // Made-up figures for the other outcomes: one offset whose interval reaches over ±50 mg.
    DatasheetFigures m = datasheetFigures(in.coefficients.model, figuresCovariance(in.refit),
                                          certificateInput().session);
    ASSERT_TRUE(m.limits.has_value());
    t = ui::resultTable(m, {}, en);
    EXPECT_EQ(t.overall, Conformity::Conforms);
    EXPECT_EQ(t.rows[2][5], QStringLiteral("conforms"));
    m.axis[1].offsetMg.value = -49.5;
    m.axis[1].offsetMg.sigma = 1.0;
    t = ui::resultTable(m, {}, en);
    EXPECT_EQ(t.overall, Conformity::Indeterminate);
    EXPECT_EQ(t.statement,
              QStringLiteral("Indeterminate against the mpu6050 datasheet: no figure lies outside "
                             "its limit, but for 1 of 15 figures the interval value ± U reaches "
                             "over the limit (zero-g offset, axis y), so conformity can be neither "
                             "stated nor denied."));
    EXPECT_EQ(t.rows[2][5], QStringLiteral("x: conforms; y: indeterminate; z: conforms"));
    EXPECT_TRUE(t.rows[2][2].startsWith(QStringLiteral("-49.5 ± 2.0")))
        << t.rows[2][2].toStdString();
    // Not a valid calibration, no uncertainties, no part: no statement, each saying why.
    ui::ResultOptions invalid;
    invalid.validCalibration = false;
    t = ui::resultTable(m, invalid, en);
    EXPECT_FALSE(t.stated);
    EXPECT_EQ(t.statement, QStringLiteral("Not a valid calibration: no conformity statement."));
    EXPECT_TRUE(t.rule.isEmpty());
    EXPECT_EQ(t.rows[2][5], QStringLiteral("—"));
    ui::ResultOptions noU;
    noU.withUncertainty = false;
    t = ui::resultTable(m, noU, en);
    EXPECT_FALSE(t.stated);
    EXPECT_TRUE(t.statement.contains(QStringLiteral("gives no uncertainties")));
    EXPECT_FALSE(t.rows[0][1].contains(QStringLiteral("±"))); // values alone
    m.limits.reset();
    t = ui::resultTable(m, {}, en);
    EXPECT_FALSE(t.stated);
    EXPECT_TRUE(t.statement.contains(QStringLiteral("names no known part")));
}

TEST(Report, CertificateNumberIsTheSensorAndTheIssueTime)
{
    const QDateTime t(QDate(2026, 12, 12), QTime(10, 0, 7), Qt::UTC);
    EXPECT_EQ(ui::certificateNumber(QStringLiteral("SIM-0001"), t),
              QStringLiteral("SIM-0001-20261212T100007Z"));
    // Another second, another sensor: another number; the same in any time zone.
    EXPECT_NE(ui::certificateNumber(QStringLiteral("SIM-0001"), t.addSecs(1)),
              ui::certificateNumber(QStringLiteral("SIM-0001"), t));
    EXPECT_EQ(ui::certificateNumber(QStringLiteral("SIM-0001"), t.toOffsetFromUtc(3600 * 3 + 1800)),
              ui::certificateNumber(QStringLiteral("SIM-0001"), t));
    // Ids that differ only in characters a number cannot carry still give two numbers.
    const QString a = ui::certificateNumber(QStringLiteral("lab/7 A"), t);
    const QString b = ui::certificateNumber(QStringLiteral("lab_7_A"), t);
    EXPECT_NE(a, b);
    EXPECT_TRUE(QRegularExpression(QStringLiteral("^[A-Za-z0-9._-]+$")).match(a).hasMatch())
        << a.toStdString();
}

TEST(Report, FirstPageImageIsPageOneOfThePdf)
{
    ui::installLanguage(QStringLiteral("en"));
    const ui::CertificateInput in = certificateInput();
    const std::string dir = scratchDir(), pdf = dir + "/cert.pdf";
    QString error;
    ASSERT_TRUE(ui::writeCertificatePdf(in, QString::fromStdString(pdf), error))
        << error.toStdString();
    const QImage image = ui::certificateFirstPage(in, 60.0);
    ASSERT_FALSE(image.isNull());
    // Page 1 holds the signature lines, with this sensor's earlier calibrations in the store
    // (the change since the previous one takes room) too.
    EXPECT_TRUE(pdfHas(pdfText(pdf, 1), QStringLiteral("Approved by")));
    EXPECT_NEAR(image.width(), 496, 2); // A4 at 60 dpi
    EXPECT_NEAR(image.height(), 702, 2);
    image.save(QString::fromStdString(dir + "/preview.png"));
    // pdftoppm's page 1 and page 2 at the same resolution: the image's ink, row by row, follows
    // page 1 (the same lines at the same heights) and not page 2.
    ASSERT_EQ(shell("pdftoppm -f 1 -l 2 -png -r 60 '" + pdf + "' '" + dir + "/pdf'"), 0);
    auto profile = [](const QImage &img) { // ink per band of 6 rows (a line of text is ~7)
        std::vector<double> rows(static_cast<std::size_t>(img.height() / 6 + 1), 0.0);
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x)
                rows[static_cast<std::size_t>(y / 6)] += qGray(img.pixel(x, y)) < 160;
        return rows;
    };
    auto correlation = [](const std::vector<double> &a, const std::vector<double> &b) {
        const std::size_t n = std::min(a.size(), b.size());
        double ma = 0, mb = 0;
        for (std::size_t i = 0; i < n; ++i) {
            ma += a[i] / static_cast<double>(n);
            mb += b[i] / static_cast<double>(n);
        }
        double sab = 0, saa = 0, sbb = 0;
        for (std::size_t i = 0; i < n; ++i) {
            sab += (a[i] - ma) * (b[i] - mb);
            saa += (a[i] - ma) * (a[i] - ma);
            sbb += (b[i] - mb) * (b[i] - mb);
        }
        return sab / std::sqrt(saa * sbb);
    };
    const QImage one(QString::fromStdString(dir + "/pdf-1.png"));
    const QImage two(QString::fromStdString(dir + "/pdf-2.png"));
    ASSERT_FALSE(one.isNull());
    ASSERT_FALSE(two.isNull());
    const std::vector<double> mine = profile(image);
    const double same = correlation(mine, profile(one)), other = correlation(mine, profile(two));
    EXPECT_GT(same, 0.8) << "page 2: " << other;
    EXPECT_LT(other, same - 0.3);
    // A forced certificate's image starts with its warning, in red.
    ui::CertificateInput forced = in;
    forced.coefficients.forced = QStringLiteral("the fit is refused");
    const QImage warned = ui::certificateFirstPage(forced, 60.0);
    auto redRows = [](const QImage &img) {
        int rows = 0;
        for (int y = 0; y < img.height() / 8; ++y) {
            bool red = false;
            for (int x = 0; x < img.width() && !red; ++x) {
                const QColor c = img.pixelColor(x, y);
                red = c.red() > 140 && c.green() < 90 && c.blue() < 90;
            }
            rows += red;
        }
        return rows;
    };
    EXPECT_GT(redRows(warned), 3);
    EXPECT_EQ(redRows(image), 0);
}

TEST(Report, WithoutTemperaturesItSaysSoAndAThermalCompensationIsPrintedWithItsRange)
{
    // The campaign's session with its temp_c column taken out, fitted again.
    const Campaign &c = campaign();
    const std::string dir = scratchDir();
    std::filesystem::copy_file(c.session, dir + "/session.json");
    SampleSeries samples = readSamplesCsv(c.dir + "/samples.csv").samples;
    ASSERT_TRUE(samples.hasTemperature());
    samples.temp.clear();
    std::string error;
    ASSERT_TRUE(writeSamplesCsv(dir + "/samples.csv", samples, error)) << error;
    const std::string session = dir + "/session.json", plain = dir + "/C.json";
    ASSERT_EQ(runCli({"fit", session, "-o", plain}).exitCode, 0);
    std::string pdf = dir + "/plain.pdf";
    CliResult r = runCli({"report", session, "--coefficients", plain, "-o", pdf, "--lang", "en"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    QString text = pdfText(pdf).simplified();
    EXPECT_TRUE(pdfHas(text, QStringLiteral("Expanded uncertainty and its budget")));
    EXPECT_TRUE(pdfHas(text, QStringLiteral("Temperature of the rests used: temperature not "
                                            "recorded (the samples have no temp_c column), so "
                                            "the range of temperature over which U holds is not "
                                            "known.")))
        << text.toStdString();
    EXPECT_TRUE(pdfHas(text, QStringLiteral("Range covered: not known (temperature not "
                                            "recorded). The coefficients file has no thermal "
                                            "compensation.")));
    EXPECT_FALSE(pdfHas(text, QStringLiteral("U holds over this range")));

    // The same coefficients with a thermal compensation (as `thermal-fit` adds it): order 2 with
    // sensitivity drift, fitted over 15–40 °C about 25 °C. Its coefficients are given here in mg
    // and ppm per °Cᵏ and printed ± 1σ to the σ's second digit.
    const double g = 9.80665, mg = 1e-3 * g; // the session's gravity
    const double d[3][2] = {{0.300, 0.0040}, {-0.125, -0.0021}, {0.064, 0.0008}}; // mg/°Cᵏ
    const double ds[3][2] = {{0.012, 0.0011}, {0.012, 0.0011}, {0.015, 0.0012}};  // 1σ
    const double sp[3][2] = {{120.0, 1.50}, {-45.0, -0.80}, {30.0, 0.40}};        // ppm/°Cᵏ
    const double ss[3][2] = {{8.5, 0.60}, {8.5, 0.60}, {9.0, 0.70}};              // 1σ
    auto rows = [](const double(&v)[3][2], double unit) {
        QJsonArray a;
        for (const auto &axisRow : v)
            a.append(QJsonArray{axisRow[0] * unit, axisRow[1] * unit});
        return a;
    };
    QJsonObject o = json::readObjectFile(QString::fromStdString(plain));
    o[QStringLiteral("thermal")] =
        QJsonObject{{QStringLiteral("model"), QStringLiteral("f = (f_ref - d(dT)) / (1 + s(dT))")},
                    {QStringLiteral("reference_c"), 25.0},
                    {QStringLiteral("min_c"), 15.0},
                    {QStringLiteral("max_c"), 40.0},
                    {QStringLiteral("order"), 2},
                    {QStringLiteral("offset_mps2"), rows(d, mg)},
                    {QStringLiteral("offset_sigma_mps2"), rows(ds, mg)},
                    {QStringLiteral("sensitivity"), rows(sp, 1e-6)},
                    {QStringLiteral("sensitivity_sigma"), rows(ss, 1e-6)}};
    const std::string thermal = dir + "/thermal.json";
    QString qerror;
    ASSERT_TRUE(json::writeObjectFile(QString::fromStdString(thermal), o, qerror));
    pdf = dir + "/thermal.pdf";
    r = runCli({"report", session, "--coefficients", thermal, "-o", pdf, "--lang", "en"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    text = pdfText(pdf).simplified();
    EXPECT_TRUE(pdfHas(text, QStringLiteral("Range covered: 15.0–40.0 °C, with the thermal "
                                            "compensation of the coefficients file (order 2, "
                                            "reference temperature 25.0 °C)")))
        << text.toStdString();
    EXPECT_TRUE(pdfHas(text, QStringLiteral("ΔT = clamp(T, 15.0 °C, 40.0 °C) − 25.0 °C")));
    EXPECT_TRUE(pdfHas(text, QStringLiteral("Outside the range it was fitted over, the "
                                            "compensation is clamped to its ends.")));
    const QString flat = compact(text);
    for (const char *row :
         {"Zero-g drift d1 (mg/°C) 0.300 ± 0.012 -0.125 ± 0.012 0.064 ± 0.015",
          "Zero-g drift d2 (mg/°C²) 0.0040 ± 0.0011 -0.0021 ± 0.0011 0.0008 ± 0.0012",
          "Sensitivity drift s1 (ppm/°C) 120.0 ± 8.5 -45.0 ± 8.5 30.0 ± 9.0",
          "Sensitivity drift s2 (ppm/°C²) 1.50 ± 0.60 -0.80 ± 0.60 0.40 ± 0.70"})
        EXPECT_TRUE(pdfHas(flat, compact(QString::fromUtf8(row)))) << row << "\n"
                                                                   << text.toStdString();
    // The rests' temperature is still not recorded: the U statement says so.
    EXPECT_TRUE(pdfHas(text, QStringLiteral("Temperature of the rests used: temperature not "
                                            "recorded")));
    const int page = pageWith(pdf, QStringLiteral("Temperature range"));
    ASSERT_GT(page, 0);
    ASSERT_EQ(shell("pdftoppm -r 80 -png -f " + std::to_string(page) + " -l " +
                    std::to_string(page) + " '" + pdf + "' '" + dir + "/thermal'"),
              0);
}

TEST(Report, PersianCertificateIsTranslatedWithPersianDigits)
{
    const Campaign &c = campaign();
    const std::string pdf = scratchDir() + "/fa.pdf";
    const CliResult r =
        runCli({"report", c.session, "--coefficients", c.coefficients, "-o", pdf, "--lang", "fa"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QString text = pdfText(pdf);
    for (const char *s : {"گواهی", "کالیبراسیون", "حسگر", "پیوست", "آزمون‌ها", "ضرایب",
                          "راستی‌آزمایی", "لغزش", "ایستا"})
        EXPECT_TRUE(pdfHas(text, QString::fromUtf8(s).remove(QChar(0x200C)).left(4))) << s;
    EXPECT_FALSE(text.contains(QStringLiteral("Accelerometer calibration certificate")));
    // The expanded uncertainty's section and its table (UncertaintyText) are translated too.
    for (const char *s : {"بسط‌یافته", "بودجه", "جای‌گذاری"})
        EXPECT_TRUE(pdfHas(text, QString::fromUtf8(s).remove(QChar(0x200C)).left(4))) << s;
    for (const char *s : {"Expanded uncertainty", "Budget at 1 g", "Temperature of the rests used",
                          "Range covered"})
        EXPECT_FALSE(text.contains(QLatin1String(s))) << s;
    // Numbers through QLocale: the 60 trials used are "۶۰", the temperature "۲۵٫۰".
    EXPECT_TRUE(text.contains(QString::fromUtf8("۲۵٫۰"))) << text.left(400).toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("25.0 °C")));
}

TEST(Report, BadInputIsRefusedWithTheReason)
{
    const Campaign &c = campaign();
    const std::string dir = scratchDir();
    CliResult r = runCli({"report", c.session, "-o", dir + "/x.pdf"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("accelcal report: --coefficients C.json is required"), std::string::npos)
        << r.err;
    r = runCli({"report", c.session, "--coefficients", c.coefficients});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("-o report.pdf is required"), std::string::npos) << r.err;
    r = runCli(
        {"report", dir + "/none.json", "--coefficients", c.coefficients, "-o", dir + "/x.pdf"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("none.json"), std::string::npos) << r.err;
    writeText(dir + "/torn.json", "{\"format\": \"accelcal-coefficients\", \"vers");
    r = runCli({"report", c.session, "--coefficients", dir + "/torn.json", "-o", dir + "/x.pdf"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("torn.json:1:"), std::string::npos) << r.err;
    // Coefficients of another sensor do not certify this one.
    QJsonObject other =
        QJsonDocument::fromJson(QByteArray::fromStdString(readText(c.coefficients))).object();
    QJsonObject sensor = other.value(QStringLiteral("sensor")).toObject();
    sensor[QStringLiteral("id")] = QStringLiteral("OTHER-7");
    other[QStringLiteral("sensor")] = sensor;
    writeText(dir + "/other.json", QJsonDocument(other).toJson().toStdString());
    r = runCli({"report", c.session, "--coefficients", dir + "/other.json", "-o", dir + "/x.pdf"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("other.json: sensor.id: these coefficients are for sensor 'OTHER-7' but "
                         "the session is of 'SIM-0001'"),
              std::string::npos)
        << r.err;
    r = runCli({"report", c.session, "--coefficients", c.coefficients, "-o", dir + "/x.pdf",
                "--lang", "xx"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--lang 'xx': no such translation (available: en, fa)"), std::string::npos)
        << r.err;
    r = runCli(
        {"report", c.session, "--coefficients", c.coefficients, "-o", dir + "/no/such/dir/x.pdf"});
    EXPECT_EQ(r.exitCode, 2); // the user named a folder that does not exist
    EXPECT_NE(r.err.find("its folder"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no/such/dir/x.pdf"), std::string::npos) << r.err;
}

TEST(Report, AnInvalidCalibrationIsRefusedUnlessForcedAndThenSaysSoFirst)
{
    // Six faces at MPU-6050 noise against a precision target they do not reach: `fit` refuses
    // it, and `fit --force` writes it marked "forced".
    const std::string dir = scratchDir();
    ASSERT_EQ(runCli({"simulate", "--out", dir, "--plan", "faces", "--seed", "3"}).exitCode, 0);
    const std::string session = dir + "/session.json", forced = dir + "/forced.json";
    ASSERT_EQ(runCli({"fit", session, "--require-u", "0.5", "--force", "-o", forced}).exitCode, 0);
    const std::string pdf = dir + "/report.pdf";
    CliResult r = runCli({"report", session, "--coefficients", forced, "-o", pdf, "--lang", "en"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("accelcal report: refused: not a valid calibration: forced.json was "
                         "exported with --force"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("(nothing was written"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(pdf));
    // The same coefficients with the mark removed: the refit of the session says why.
    QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(readText(forced))).object();
    ASSERT_TRUE(o.contains(QStringLiteral("forced")));
    o.remove(QStringLiteral("forced"));
    const std::string unmarked = dir + "/unmarked.json";
    writeText(unmarked, QJsonDocument(o).toJson().toStdString());
    r = runCli({"report", session, "--coefficients", unmarked, "-o", pdf, "--lang", "en"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("refused: not a valid calibration: refitting session.json"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(pdf));
    // --force writes it, and the first line of page 1 says it is not a valid calibration.
    for (const std::string &c : {forced, unmarked}) {
        r = runCli({"report", session, "--coefficients", c, "-o", pdf, "--lang", "en", "--force"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_NE(r.err.find("warning: NOT A VALID CALIBRATION"), std::string::npos) << r.err;
        const QString text = pdfText(pdf).trimmed();
        EXPECT_TRUE(
            text.startsWith(QStringLiteral("NOT A VALID CALIBRATION: exported with --force")))
            << text.left(300).toStdString();
        EXPECT_TRUE(pdfHas(text, QStringLiteral("Accelerometer calibration certificate")));
        // Page 1 makes no statement of conformity for it, in so many words.
        const QString page1 = pdfText(pdf, 1).simplified();
        EXPECT_TRUE(pdfHas(page1, QStringLiteral("Statement of conformity Not a valid "
                                                 "calibration: no conformity statement.")))
            << page1.toStdString();
        EXPECT_FALSE(pdfHas(page1, QStringLiteral("Decision rule")));
        EXPECT_FALSE(pdfHas(page1, QStringLiteral("Conforms to")));
        std::filesystem::remove(pdf);
    }
    // A valid calibration is still certified without a word of it.
    const Campaign &good = campaign();
    r = runCli(
        {"report", good.session, "--coefficients", good.coefficients, "-o", pdf, "--lang", "en"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(pdfHas(pdfText(pdf), QStringLiteral("NOT A VALID CALIBRATION")));
    EXPECT_FALSE(pdfHas(pdfText(pdf), QStringLiteral("no conformity statement")));
}

TEST(Report, APartOutsideItsDatasheetIsFlaggedWithTheAdvice)
{
    // The manifest says 8192 LSB/g (the ±4 g range) for an MPU-6050 read at ±2 g: the fit refuses
    // the scale, and the forced certificate says which figures are outside the datasheet, in red,
    // with what that usually means.
    const std::string dir = scratchDir();
    ASSERT_EQ(runCli({"simulate", "--out", dir, "--seed", "5"}).exitCode, 0);
    QJsonObject o =
        QJsonDocument::fromJson(QByteArray::fromStdString(readText(dir + "/session.json")))
            .object();
    QJsonObject sensor = o.value(QStringLiteral("sensor")).toObject();
    EXPECT_EQ(sensor.value(QStringLiteral("part")).toString(), QStringLiteral("mpu6050"));
    sensor[QStringLiteral("nominal_scale")] = 8192.0;
    o[QStringLiteral("sensor")] = sensor;
    const std::string session = dir + "/range.json", coeffs = dir + "/C.json", pdf = dir + "/r.pdf";
    writeText(session, QJsonDocument(o).toJson().toStdString());
    ASSERT_EQ(runCli({"fit", session, "--force", "-o", coeffs}).exitCode, 0);
    const CliResult r =
        runCli({"report", session, "--coefficients", coeffs, "-o", pdf, "--lang", "en", "--force"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QString text = pdfText(pdf);
    // pdftotext breaks the paragraphs into lines: compared with the lines joined.
    const QString flat = text.simplified();
    EXPECT_TRUE(pdfHas(flat, QStringLiteral("OUTSIDE THE mpu6050 DATASHEET: Deviation from nominal "
                                            "8192 (%), axis x; Deviation from nominal 8192 (%), "
                                            "axis y; Deviation from nominal 8192 (%), axis z.")))
        << text.toStdString();
    EXPECT_TRUE(pdfHas(flat, QStringLiteral("A part far outside its datasheet usually means a "
                                            "wiring or range-setting mistake.")));
    EXPECT_TRUE(pdfHas(text, QStringLiteral("(outside)")));
    EXPECT_FALSE(pdfHas(text, QStringLiteral("Every figure is inside")));
}

TEST(Report, TableVerificationMatchesAccelcalVerify)
{
    const std::string d = std::string(ACCELCAL_TEST_TMP) + "/report-table";
    ASSERT_EQ(runCli({"simulate", "--out", d, "--seed", "2", "--table"}).exitCode, 0);
    ASSERT_EQ(runCli({"fit", d + "/session.json", "-o", d + "/C.json"}).exitCode, 0);
    const CliResult t = runCli({"train-nn", d + "/session.json", "--hidden", "6,6", "--epochs",
                                "60", "--max-samples", "300", "--quiet", "-o", d + "/NN.json"});
    ASSERT_EQ(t.exitCode, 0) << t.err;
    const CliResult v = runCli({"verify", d + "/session.json", "--coefficients", d + "/C.json",
                                "--nn", d + "/NN.json", "--json"});
    ASSERT_EQ(v.exitCode, 0) << v.err;
    const QJsonObject cmp = QJsonDocument::fromJson(QByteArray::fromStdString(v.out))
                                .object()
                                .value(QStringLiteral("comparisons"))
                                .toObject();
    const std::string pdf = scratchDir() + "/table.pdf";
    const CliResult r = runCli({"report", d + "/session.json", "--coefficients", d + "/C.json",
                                "--nn", d + "/NN.json", "-o", pdf, "--lang", "en"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QString text = pdfText(pdf);
    EXPECT_TRUE(pdfHas(text, QStringLiteral("MLP model: NN.json")));
    EXPECT_FALSE(pdfHas(text, QStringLiteral("has no verification run")));
    const QLocale en(QLocale::English);
    // Each comparison's numbers as `verify` computes them, to the digits the certificate prints.
    for (const auto &[key, label] : {std::pair{"slide_vs_reference", "slide calibration vs table"},
                                     std::pair{"mlp_vs_reference", "MLP vs table"},
                                     std::pair{"slide_vs_mlp", "slide calibration vs MLP"}}) {
        EXPECT_TRUE(pdfHas(text, QLatin1String(label))) << label;
        const QJsonObject m = cmp.value(QLatin1String(key)).toObject();
        ASSERT_FALSE(m.isEmpty()) << key;
        for (int k = 0; k < 3; ++k) {
            const QString mse = en.toString(m.value(QStringLiteral("mse"))[k].toDouble(), 'g', 3);
            const QString rms = en.toString(m.value(QStringLiteral("rms"))[k].toDouble(), 'g', 3);
            EXPECT_TRUE(pdfHas(text, mse)) << key << " mse " << mse.toStdString();
            EXPECT_TRUE(pdfHas(text, rms)) << key << " rms " << rms.toStdString();
        }
    }
    for (const char *s : {"Verification run, axis x", "Verification run, axis y",
                          "Verification run, axis z", "table reference"})
        EXPECT_TRUE(pdfHas(text, QLatin1String(s))) << s;
    // The noise floor of `verify`, measured on the same static trials, printed beside the MSE.
    EXPECT_TRUE(pdfHas(text, QStringLiteral("static trials")));
    for (const char *key : {"slide_vs_reference", "mlp_vs_reference"}) {
        const QJsonObject m = cmp.value(QLatin1String(key)).toObject();
        ASSERT_TRUE(m.contains(QStringLiteral("noise_floor"))) << key;
        for (int k = 0; k < 3; ++k) {
            const QString floor =
                en.toString(m.value(QStringLiteral("noise_floor"))[k].toDouble(), 'g', 3);
            EXPECT_TRUE(pdfHas(text, floor)) << key << " floor " << floor.toStdString();
        }
    }

    // The recommended model is the one `verify` recommends, in the same words' sense: this 6-6
    // network trained for 60 epochs is not the better model on every axis, or it is.
    const QString recommended = QJsonDocument::fromJson(QByteArray::fromStdString(v.out))
                                    .object()
                                    .value(QStringLiteral("recommended"))
                                    .toString();
    ASSERT_TRUE(recommended == QLatin1String("slide") || recommended == QLatin1String("mlp"))
        << v.out;
    EXPECT_TRUE(pdfHas(text, recommended == QLatin1String("mlp")
                                 ? QStringLiteral("Recommended model: the MLP.")
                                 : QStringLiteral("Recommended model: the slide calibration (30 "
                                                  "parameters).")))
        << recommended.toStdString();

    // --nn without a verification run to use it on, and an MLP file that is not one.
    const Campaign &c = campaign();
    CliResult bad = runCli({"report", c.session, "--coefficients", c.coefficients, "--nn",
                            d + "/NN.json", "-o", scratchDir() + "/x.pdf"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("the session has no verification run to compare the MLP on"),
              std::string::npos)
        << bad.err;
    bad = runCli({"report", d + "/session.json", "--coefficients", d + "/C.json", "--nn",
                  d + "/C.json", "-o", scratchDir() + "/x.pdf"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("C.json"), std::string::npos) << bad.err;
}

ui::CertificateInput certificateInput()
{
    const Campaign &c = campaign();
    ui::CertificateInput in = ui::loadCertificateInput(QString::fromStdString(c.session),
                                                       QString::fromStdString(c.coefficients));
    EXPECT_EQ(in.sessionFile, QStringLiteral("session.json"));
    EXPECT_TRUE(in.refit.determined);
    in.issuedUtc = QDateTime(QDate(2026, 12, 12), QTime(10, 0), Qt::UTC);
    return in;
}

TEST(Report, VerificationSectionShowsTheMetricsAndOverlays)
{
    ui::installLanguage(QStringLiteral("en"));
    ui::CertificateInput in = certificateInput();
    ui::CertificateVerification v;
    v.reference = QStringLiteral("verification_reference.csv");
    v.samples = 3000;
    v.tBegin = 200.0;
    v.tEnd = 230.0;
    ui::VerificationRow row{QStringLiteral("slide_vs_reference"),
                            Vec3(0.00145, 0.00576, 0.0315),
                            Vec3(0.0381, 0.0759, 0.177),
                            Vec3(0.9991, 0.9972, 0.98),
                            0.979,
                            NoiseFloor{Vec3(0.00131, 0.00142, 0.00153),
                                       Vec3(0.00014, 0.00434, 0.02997),
                                       Vec3(0.0000412, 0.0000523, 0.0000634)}};
    v.rows.push_back(row);
    RawNoise noise;
    noise.covariance = Vec3(61.5, 65.5, 70.5).cwiseAbs2().asDiagonal();
    noise.windows = 12;
    noise.samples = 3600;
    v.noise = noise;
    for (int i = 0; i < 3000; ++i)
        v.t.push_back(200.0 + i * 0.01);
    for (std::size_t a = 0; a < 3; ++a) {
        ui::OverlayCurve ref{QStringLiteral("table reference"), {}},
            cal{QStringLiteral("slide"), {}};
        for (double t : v.t) {
            ref.values.push_back(std::sin(t) + (a == 2 ? 9.8 : 0.0));
            cal.values.push_back(ref.values.back() + 0.01 * std::cos(7 * t));
        }
        v.axes[a] = {ref, cal};
    }
    in.verification = v;
    const std::string pdf = scratchDir() + "/verified.pdf";
    QString error;
    ASSERT_TRUE(ui::writeCertificatePdf(in, QString::fromStdString(pdf), error))
        << error.toStdString();
    const QString text = pdfText(pdf);
    for (const char *s :
         {"verification_reference.csv", "3,000 samples from 200.00 s to 230.00 s",
          "slide_vs_reference", "0.00145", "0.00576", "0.0315", "0.0381", "0.9991", "0.979000",
          "Verification run, axis x", "Verification run, axis z", "table reference",
          // The noise floor next to the MSE: the rests it comes from, its σ, F and MSE − F ± 1σ.
          "Noise floor", "12 static trials (3,600 samples)", "61.5", "70.5", "0.00131", "0.00153",
          "0.00014 ± 4E-05", "0.03 ± 6E-05", "MSE − floor x"})
        EXPECT_TRUE(pdfHas(text, QString::fromUtf8(s))) << s;
    EXPECT_FALSE(text.contains(QStringLiteral("has no verification run")));
    EXPECT_DOUBLE_EQ(ui::refitDeviationSigma(in), 0.0); // the file is this session's fit
}

TEST(Report, RefitsTheSessionWithTheOptionsItWasFittedWith)
{
    // A file fitted with --caliper-resolution, --fixture-precision and --robust records them
    // (fit.options), and the certificate's refit uses them: it reproduces the file exactly.
    const Campaign &c = campaign();
    const std::string file = scratchDir() + "/options.json";
    ASSERT_EQ(runCli({"fit", c.session, "-o", file, "--caliper-resolution", "1",
                      "--fixture-precision", "0.2", "--robust"})
                  .exitCode,
              0);
    ui::CertificateInput in =
        ui::loadCertificateInput(QString::fromStdString(c.session), QString::fromStdString(file));
    ASSERT_TRUE(in.refit.determined);
    EXPECT_EQ(in.refit.options.caliperSigmaMm, 1.0);
    EXPECT_EQ(in.refit.options.fixturePrecisionDeg, 0.2);
    EXPECT_TRUE(in.refit.options.robust);
    EXPECT_FALSE(in.refit.fixturePrecisionEstimated);
    EXPECT_DOUBLE_EQ(in.refit.fixturePrecisionDeg, 0.2);
    EXPECT_DOUBLE_EQ(ui::refitDeviationSigma(in), 0.0);

    // The same file without its options (as written before they were recorded) is refitted
    // with the defaults, which do not reproduce it.
    QJsonObject o = json::readObjectFile(QString::fromStdString(file));
    QJsonObject fit = o.value(QStringLiteral("fit")).toObject();
    fit.remove(QStringLiteral("options"));
    o[QStringLiteral("fit")] = fit;
    const std::string bare = scratchDir() + "/no-options.json";
    QString error;
    ASSERT_TRUE(json::writeObjectFile(QString::fromStdString(bare), o, error));
    in = ui::loadCertificateInput(QString::fromStdString(c.session), QString::fromStdString(bare));
    EXPECT_EQ(in.refit.options.caliperSigmaMm, FitOptions{}.caliperSigmaMm);
    EXPECT_GT(ui::refitDeviationSigma(in), 0.0);
}

TEST(Report, RefitDeviationIsMeasuredInSigma)
{
    ui::CertificateInput in = certificateInput();
    ASSERT_TRUE(in.coefficients.sigma.has_value());
    in.coefficients.model.theta(1, theta_cols::b) +=
        2.5 * (*in.coefficients.sigma)(1, theta_cols::b);
    EXPECT_NEAR(ui::refitDeviationSigma(in), 2.5, 1e-9);
    in.refit.determined = false;
    EXPECT_TRUE(std::isinf(ui::refitDeviationSigma(in)));
}

TEST(Charts, MinMaxDecimationKeepsPeaksAndOrder)
{
    std::vector<double> v(10000, 0.0);
    v[1234] = 5.0;
    v[8765] = -7.0;
    const auto keep = ui::minMaxDecimation(v, 200);
    EXPECT_LE(keep.size(), 200u);
    EXPECT_TRUE(std::is_sorted(keep.begin(), keep.end()));
    EXPECT_NE(std::find(keep.begin(), keep.end(), 1234u), keep.end());
    EXPECT_NE(std::find(keep.begin(), keep.end(), 8765u), keep.end());
    EXPECT_EQ(ui::minMaxDecimation(std::vector<double>(50, 1.0), 200).size(), 50u);
    EXPECT_TRUE(ui::minMaxDecimation({}, 200).empty());
}

TEST(Charts, ResidualChartHasOneCategoryPerUsedTrial)
{
    const std::vector<ui::TrialResidualBar> bars{{QStringLiteral("s01"), true, false, 0.8},
                                                 {QStringLiteral("p01"), false, false, 1.1},
                                                 {QStringLiteral("s02"), true, true, 4.2}};
    auto chart = ui::trialResidualChart(bars, 3.0);
    const auto axes = chart->axes(Qt::Horizontal);
    ASSERT_EQ(axes.size(), 1);
    auto *x = qobject_cast<QBarCategoryAxis *>(axes.front());
    ASSERT_NE(x, nullptr);
    EXPECT_EQ(x->categories(), (QStringList{"s01", "p01", "s02"}));
    EXPECT_EQ(chart->layoutDirection(), Qt::LeftToRight);
    auto empty = ui::trialResidualChart({}, 3.0);
    EXPECT_TRUE(empty->title().contains(QStringLiteral("no trial")));
    // The fit's bars are its used trials, in order.
    const auto fromFit = ui::trialResidualBars(certificateInput().refit);
    EXPECT_EQ(fromFit.size(), static_cast<std::size_t>(certificateInput().refit.usedTrials));
}

TEST(Charts, OverlayChartIsDecimatedPerCurve)
{
    std::vector<double> t(5000);
    std::vector<double> a(5000), b(5000);
    for (int i = 0; i < 5000; ++i) {
        t[static_cast<std::size_t>(i)] = i * 0.01;
        a[static_cast<std::size_t>(i)] = std::sin(i * 0.01);
        b[static_cast<std::size_t>(i)] = std::cos(i * 0.01);
    }
    auto chart = ui::verificationOverlayChart(
        1, t, {{QStringLiteral("ref"), a}, {QStringLiteral("cal"), b}}, 400);
    ASSERT_EQ(chart->series().size(), 2);
    for (QAbstractSeries *s : chart->series()) {
        const auto *line = qobject_cast<QLineSeries *>(s);
        ASSERT_NE(line, nullptr);
        EXPECT_LE(line->count(), 400);
        EXPECT_GE(line->count(), 300);
    }
    EXPECT_TRUE(chart->title().endsWith(QStringLiteral("axis y")));
}

TEST(Language, ChoiceFromEnvironmentAndInstall)
{
    EXPECT_EQ(ui::availableLanguages(), (QStringList{"en", "fa"}));
    // The "language" setting is read from this test's folder, not from the user's settings, so
    // only the system locale is outside the test; what it gives is taken first.
    const QString dir = QString::fromStdString(scratchDir());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                       dir + QStringLiteral("/user"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::SystemScope,
                       dir + QStringLiteral("/system"));
    qunsetenv("ACCELCAL_LANG");
    const QString fromSystem = ui::chosenLanguage();
    ASSERT_TRUE(ui::availableLanguages().contains(fromSystem)) << fromSystem.toStdString();
    const QString other =
        fromSystem == QStringLiteral("en") ? QStringLiteral("fa") : QStringLiteral("en");

    qputenv("ACCELCAL_LANG", "fa_IR.UTF-8");
    EXPECT_EQ(ui::chosenLanguage(), QStringLiteral("fa"));
    // A language without a translation is reported and skipped: the system locale decides, as
    // if ACCELCAL_LANG were not set...
    qputenv("ACCELCAL_LANG", "de");
    QString note;
    EXPECT_EQ(ui::chosenLanguage(&note), fromSystem);
    EXPECT_TRUE(note.contains(QStringLiteral("ACCELCAL_LANG asks for 'de'"))) << note.toStdString();
    // ... or the setting, when there is one (here the language the system locale does not give).
    QSettings(QStringLiteral("AccelCal"), QStringLiteral("accelcal"))
        .setValue(QStringLiteral("language"), other);
    note.clear();
    EXPECT_EQ(ui::chosenLanguage(&note), other);
    EXPECT_TRUE(note.contains(QStringLiteral("ACCELCAL_LANG asks for 'de'"))) << note.toStdString();
    qunsetenv("ACCELCAL_LANG");
    EXPECT_EQ(ui::chosenLanguage(), other);

    ASSERT_TRUE(ui::installLanguage(QStringLiteral("fa")));
    EXPECT_EQ(QGuiApplication::layoutDirection(), Qt::RightToLeft);
    EXPECT_EQ(QLocale().toString(23), QString::fromUtf8("۲۳"));
    EXPECT_EQ(QCoreApplication::translate("Certificate", "Sensor"), QString::fromUtf8("حسگر"));
    EXPECT_FALSE(ui::installLanguage(QStringLiteral("xx")));
    EXPECT_EQ(ui::currentLanguage(), QStringLiteral("fa"));
    ASSERT_TRUE(ui::installLanguage(QStringLiteral("en")));
    EXPECT_EQ(QGuiApplication::layoutDirection(), Qt::LeftToRight);
    EXPECT_EQ(QCoreApplication::translate("Certificate", "Sensor"), QStringLiteral("Sensor"));
    EXPECT_EQ(QLocale().toString(23), QStringLiteral("23"));
}

} // namespace tst_report

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
