// `accelcal fit -o` keeps each export in the sensor's calibration history; `accelcal history`
// lists them and compares the last two; `accelcal compare` compares two files and refuses an
// incompatible pair naming the difference. Run as a user would, on simulated sessions.
#include "adapters/formats/coefficients_json.h"
#include "support/cli_runner.h"
#include "support/pdf_text.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <chrono>
#include <thread>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_cli_history {

using namespace accelcal::test;

/// A simulated session of the default sensor (id SIM-0001), seed `seed`.
std::string simulate(const std::string &seed)
{
    const std::string dir = scratchDir() + "/sim-" + seed;
    const CliResult r = runCli({"simulate", "--out", dir, "--seed", seed});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return dir;
}

QJsonObject parse(const std::string &text)
{
    QJsonParseError error;
    const QJsonDocument d = QJsonDocument::fromJson(QByteArray::fromStdString(text), &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << text;
    return d.object();
}

QJsonObject readJson(const std::string &path)
{
    return parse(readText(path));
}

void writeJson(const std::string &path, const QJsonObject &o)
{
    writeText(path, QJsonDocument(o).toJson().toStdString());
}

std::size_t count(const std::string &text, const std::string &what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

/// Two sessions of SIM-0001 fitted with -o into `store` (the second through ACCELCAL_STORE):
/// the paths of the two files.
std::pair<std::string, std::string> twoFits(const std::string &store)
{
    const std::string one = simulate("1"), two = simulate("2");
    const CliResult a =
        runCli({"fit", one + "/session.json", "-o", one + "/c.json", "--store", store});
    EXPECT_EQ(a.exitCode, 0) << a.err;
    EXPECT_NE(a.err.find("note: kept in the calibration history of SIM-0001 (1 calibration): " +
                         store + "/SIM-0001/"),
              std::string::npos)
        << a.err;
    // created_utc has whole seconds: the second is made in a later one, so the order is known.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    const CliResult b = runCommand("env", {"ACCELCAL_STORE=" + store, ACCELCAL_EXE, "fit",
                                           two + "/session.json", "-o", two + "/c.json"});
    EXPECT_EQ(b.exitCode, 0) << b.err;
    EXPECT_NE(b.err.find("note: kept in the calibration history of SIM-0001 (2 calibrations): " +
                         store + "/SIM-0001/"),
              std::string::npos)
        << b.err;
    return {one + "/c.json", two + "/c.json"};
}

TEST(CliHistory, TwoFitsOfOneSensorAreListedOldestFirstAndTheLastTwoCompared)
{
    QTemporaryDir tmp;
    const std::string store = tmp.path().toStdString() + "/store";
    const auto [a, b] = twoFits(store);
    // The file carries what a comparison needs: the figures and U that fit --json prints.
    const QJsonObject fit = readJson(a)["fit"].toObject();
    const std::string session = QFileInfo(QString::fromStdString(a)).absolutePath().toStdString();
    const CliResult json = runCli({"fit", session + "/session.json", "--json", "--no-history"});
    ASSERT_EQ(json.exitCode, 0) << json.err;
    const QJsonObject printed = parse(json.out);
    EXPECT_EQ(fit["datasheet_figures"].toObject(), printed["datasheet_figures"].toObject());
    EXPECT_EQ(fit["expanded_uncertainty"].toArray(), printed["expanded_uncertainty"].toArray());
    EXPECT_EQ(fit["expanded_uncertainty"].toArray().size(), 6);

    const CliResult h = runCli({"history", "SIM-0001", "--store", store});
    ASSERT_EQ(h.exitCode, 0) << h.err;
    EXPECT_NE(h.out.find("calibration history of SIM-0001: 2 calibrations in " + store +
                         "/SIM-0001, oldest first\n"),
              std::string::npos)
        << h.out;
    EXPECT_NE(h.out.find("created (UTC)"), std::string::npos);
    EXPECT_EQ(count(h.out, " mg (k=2)"), 2u) << h.out;
    EXPECT_EQ(count(h.out, " slide+static "), 2u) << h.out;
    EXPECT_NE(h.out.find("change from "), std::string::npos) << h.out;
    EXPECT_NE(h.out.find("B − A ± the 1σ of the change"), std::string::npos);
    EXPECT_NE(h.out.find("  zero-g x moved "), std::string::npos) << h.out;
    EXPECT_NE(h.out.find("  U(k=2) worst at 1 g: "), std::string::npos) << h.out;

    const QJsonObject hj = parse(runCli({"history", "SIM-0001", "--store", store, "--json"}).out);
    const QJsonArray list = hj["calibrations"].toArray();
    ASSERT_EQ(list.size(), 2);
    EXPECT_LT(list[0].toObject()["created_utc"].toString(),
              list[1].toObject()["created_utc"].toString());
    EXPECT_EQ(list[0].toObject()["source"].toString().toStdString(), a);
    EXPECT_EQ(list[1].toObject()["source"].toString().toStdString(), b);
    EXPECT_EQ(list[0].toObject()["method"].toString(), QStringLiteral("slide+static"));
    EXPECT_GT(list[0].toObject()["worst_u_1g_mg"].toDouble(), 0.0);
    EXPECT_EQ(list[0].toObject()["coverage_factor"].toDouble(), 2.0);
    // The stored copies are the exported files, byte for byte.
    EXPECT_EQ(readText(list[0].toObject()["path"].toString().toStdString()), readText(a));
    EXPECT_EQ(readText(list[1].toObject()["path"].toString().toStdString()), readText(b));
    const QJsonObject change = hj["change"].toObject();
    EXPECT_EQ(change["figures"].toArray().size(), 18); // quadratic models, nominal scale

    // compare: one line per figure, with its verdict.
    const CliResult c = runCli({"compare", a, b});
    ASSERT_EQ(c.exitCode, 0) << c.err;
    EXPECT_EQ(c.out.rfind("sensor SIM-0001 (counts)\nchange from " + a + " to " + b +
                              " (B − A ± the 1σ of the change, √(σ_A² + σ_B²) from the files' 1σ",
                          0),
              0u)
        << c.out;
    EXPECT_EQ(count(c.out, " moved "), 18u) << c.out;
    EXPECT_EQ(count(c.out, "σ): not significant\n") + count(c.out, "σ): possibly changed\n") +
                  count(c.out, "σ): the part has changed\n"),
              18u)
        << c.out;
    for (const char *line :
         {"  sensitivity x moved ", "  sensitivity deviation y moved ", "  zero-g z moved ",
          "  cross-axis x→y moved ", "  nonlinearity z moved ", "  U(k=2) worst at 1 g: "})
        EXPECT_NE(c.out.find(line), std::string::npos) << line;
    const QJsonObject cj = parse(runCli({"compare", a, b, "--json"}).out);
    const QJsonArray figures = cj["figures"].toArray();
    ASSERT_EQ(figures.size(), 18);
    for (const QJsonValue &v : figures) {
        const QJsonObject f = v.toObject();
        EXPECT_DOUBLE_EQ(f["change"].toDouble(), f["b"].toDouble() - f["a"].toDouble());
        EXPECT_DOUBLE_EQ(f["sigma"].toDouble(),
                         std::hypot(f["sigma_a"].toDouble(), f["sigma_b"].toDouble()));
        EXPECT_NEAR(f["z"].toDouble(), std::abs(f["change"].toDouble()) / f["sigma"].toDouble(),
                    1e-12 * (1 + f["z"].toDouble()));
    }
    EXPECT_EQ(cj["sensor_id"].toString(), QStringLiteral("SIM-0001"));
    EXPECT_TRUE(cj.contains("worst_u_1g"));
    // history compares the same pair the same way.
    EXPECT_EQ(change["figures"].toArray(), figures);
}

TEST(CliHistory, AnUnknownSensorIsRefusedListingTheSensorsTheStoreHolds)
{
    QTemporaryDir tmp;
    const std::string store = tmp.path().toStdString() + "/store";
    CliResult r = runCli({"history", "SIM-0001", "--store", store});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no calibrations of sensor 'SIM-0001' in the calibration history; it "
                         "holds none yet"),
              std::string::npos)
        << r.err;
    const std::string dir = simulate("1");
    ASSERT_EQ(
        runCli({"fit", dir + "/session.json", "-o", dir + "/c.json", "--store", store}).exitCode,
        0);
    r = runCli({"history", "MPU-9", "--store", store});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("accelcal history: " + store +
                         ": no calibrations of sensor 'MPU-9' in the calibration history; it "
                         "holds the sensors SIM-0001"),
              std::string::npos)
        << r.err;
    // One calibration: listed, nothing to compare.
    r = runCli({"history", "SIM-0001", "--store", store, "--rebuild"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("1 calibration in"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("change from"), std::string::npos);
}

TEST(CliHistory, NoHistoryKeepsNothingAndAStoreThatFailsOnlyWarns)
{
    QTemporaryDir tmp;
    const std::string dir = simulate("1");
    const std::string store = tmp.path().toStdString() + "/store";
    CliResult r = runCli(
        {"fit", dir + "/session.json", "-o", dir + "/c.json", "--store", store, "--no-history"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("calibration history"), std::string::npos) << r.err;
    EXPECT_FALSE(QFileInfo::exists(QString::fromStdString(store)));
    // A store that cannot be made (a file in the way): the export stands, with a warning.
    writeText(store, "not a folder");
    r = runCli({"fit", dir + "/session.json", "-o", dir + "/d.json", "--store", store});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning: not kept in the calibration history: " + store +
                         "/SIM-0001: cannot create the folder"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(QFileInfo::exists(QString::fromStdString(dir + "/d.json")));
}

TEST(CliCompare, AnIncompatiblePairIsRefusedNamingTheDifference)
{
    const std::string dir = simulate("1");
    const std::string a = dir + "/a.json";
    ASSERT_EQ(runCli({"fit", dir + "/session.json", "-o", a, "--no-history"}).exitCode, 0);
    const QJsonObject c = readJson(a);
    const auto edited = [&](const std::string &name, auto edit) {
        QJsonObject o = c;
        edit(o);
        writeJson(dir + "/" + name, o);
        return dir + "/" + name;
    };
    const std::string other = edited("other.json", [](QJsonObject &o) {
        QJsonObject s = o["sensor"].toObject();
        s["id"] = "ADXL-2";
        o["sensor"] = s;
    });
    CliResult r = runCli({"compare", a, other});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "accelcal compare: refused: " + a + " is of sensor 'SIM-0001' and " + other +
                         " of sensor 'ADXL-2': only calibrations of one sensor are compared\n");
    const std::string units = edited("units.json", [](QJsonObject &o) {
        QJsonObject s = o["sensor"].toObject();
        s["units"] = "mV";
        o["sensor"] = s;
    });
    r = runCli({"compare", a, units, "--json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find(a + " is in raw units 'counts' and " + units + " in 'mV'"),
              std::string::npos)
        << r.err;
    const std::string old = edited("old.json", [](QJsonObject &o) {
        QJsonObject f = o["fit"].toObject();
        f.remove("datasheet_figures");
        f.remove("expanded_uncertainty");
        o["fit"] = f;
    });
    r = runCli({"compare", old, a});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(old + " has no datasheet figures (it was exported before they were kept "
                               "in the file): re-export it with this version's fit"),
              std::string::npos)
        << r.err;
    const std::string broken = edited("broken.json", [](QJsonObject &o) {
        QJsonObject f = o["fit"].toObject();
        f["datasheet_figures"] = QJsonObject{{"available", "yes"}};
        o["fit"] = f;
    });
    r = runCli({"compare", a, broken});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(broken + ": fit.datasheet_figures.available: expected true or false"),
              std::string::npos)
        << r.err;
    r = runCli({"compare", a});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("expected two coefficients files"), std::string::npos);
    // A file compared with itself: nothing moved, nothing significant.
    r = runCli({"compare", a, a});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(count(r.out, "σ): not significant\n"), 18u) << r.out;
    EXPECT_NE(r.out.find("18 figures: 18 not significant, 0 possibly changed, 0 changed"),
              std::string::npos);
}

} // namespace tst_cli_history

namespace tst_cli_history {

TEST(CliHistory, TheCertificateStatesTheChangeSinceThePreviousCalibration)
{
    // The second calibration's certificate compares it with the first, figure by figure; the
    // first's says the history holds none before it.
    QTemporaryDir tmp;
    const std::string store = tmp.path().toStdString() + "/store";
    const auto [a, b] = twoFits(store);
    const std::string second = QFileInfo(QString::fromStdString(b)).absolutePath().toStdString();
    const std::string pdf = second + "/cert.pdf";
    const CliResult r =
        runCommand("env", {"ACCELCAL_STORE=" + store, ACCELCAL_EXE, "report",
                           second + "/session.json", "--coefficients", b, "-o", pdf});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const QString text = accelcal::test::pdfText(pdf);
    EXPECT_TRUE(
        accelcal::test::pdfHas(text, QStringLiteral("Change since the previous calibration")));
    EXPECT_TRUE(accelcal::test::pdfHas(text, QStringLiteral("Compared with the previous")))
        << text.toStdString();
    EXPECT_TRUE(accelcal::test::pdfHas(text, QStringLiteral("zero-g offset x: ")))
        << text.toStdString();
    const std::string first = QFileInfo(QString::fromStdString(a)).absolutePath().toStdString();
    const std::string empty = tmp.path().toStdString() + "/empty-store";
    const CliResult r1 = runCommand("env", {"ACCELCAL_STORE=" + empty, ACCELCAL_EXE, "report",
                                            first + "/session.json", "--coefficients", a, "-o",
                                            first + "/cert.pdf"});
    ASSERT_EQ(r1.exitCode, 0) << r1.err;
    EXPECT_TRUE(accelcal::test::pdfHas(accelcal::test::pdfText(first + "/cert.pdf"),
                                       QStringLiteral("holds no earlier")));
}

} // namespace tst_cli_history
