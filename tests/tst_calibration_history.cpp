// The calibration store (adapters/usecase/calibration_history.h) and the readers of the `fit`
// keys a comparison needs (adapters/formats/fit_coefficients.h): adding, listing oldest first,
// the index rebuilt from the files when deleted or corrupt, a bad entry skipped with a note, a
// failed write leaving the index as it was, and sensor ids that cannot leave the store's folder.
#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/fit_coefficients.h"
#include "adapters/usecase/calibration_history.h"
#include "core/base/input_error.h"
#include "core/calib/datasheet_figures.h"
#include "core/model/constants.h"
#include "support/read_only_folder.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_calibration_history {

using namespace accelcal;

/// A linear calibration of `sensorId` (an MPU-6050 at ±2 g) made at `created`, its fit object
/// stating U at 1 g of `worstMg` (k = 2) on axis y and a fixture precision of 0.05°.
CoefficientsFile calibration(const QString &sensorId, const QString &created, double worstMg,
                             double offset = 0.0)
{
    CoefficientsFile c;
    c.sensorId = sensorId;
    c.units = QStringLiteral("counts");
    const Mat3 T = Mat3::Identity() * (kStandardGravity / 16384.0);
    c.model = SensorModel::fromBlocks(ModelKind::Linear, T, Mat3::Zero(), Mat3::Zero(),
                                      Vec3(offset, 0.0, 0.0));
    QJsonArray u;
    for (const char *axis : {"x", "y", "z"})
        u.append(QJsonObject{
            {"range", "1g"},
            {"axis", axis},
            {"coverage_factor", 2.0},
            {"worst_mg", QLatin1String(axis) == QLatin1String("y") ? worstMg : worstMg / 2}});
    u.append(QJsonObject{{"range", "session"},
                         {"axis", "x"},
                         {"coverage_factor", 2.0},
                         {"worst_mg", 100.0}}); // not at 1 g: not the worst at 1 g
    c.fit = QJsonObject{
        {"method", "slide+static"}, {"fixture_precision_deg", 0.05}, {"expanded_uncertainty", u}};
    c.createdUtc = created;
    c.software = QStringLiteral("accelcal test");
    c.temperature = TemperatureSpan{24.0, 25.5, 24.8};
    c.temperatureRecorded = true;
    return c;
}

QByteArray readBytes(const QString &path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return f.readAll();
}

void writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
    f.write(bytes);
}

bool anyNoteHas(const std::vector<std::string> &notes, const std::string &text)
{
    for (const std::string &n : notes)
        if (n.find(text) != std::string::npos)
            return true;
    return false;
}

std::string joined(const std::vector<std::string> &notes)
{
    std::string t;
    for (const std::string &n : notes)
        t += n + "\n";
    return t;
}

TEST(CalibrationHistory, AddedCalibrationsAreListedOldestFirstWithTheirFigures)
{
    QTemporaryDir store;
    ASSERT_TRUE(store.isValid());
    const QString id = QStringLiteral("MPU-1");
    const CoefficientsFile later = calibration(id, QStringLiteral("2026-03-02T10:00:00Z"), 4.0);
    const CoefficientsFile earlier = calibration(id, QStringLiteral("2026-03-01T09:30:00Z"), 3.0);
    HistoryAddition a =
        addToCalibrationHistory(later, QStringLiteral("/bench/later.json"), store.path());
    ASSERT_TRUE(a.ok) << a.error.toStdString();
    EXPECT_EQ(a.count, 1);
    EXPECT_EQ(a.storedPath, store.path() + QStringLiteral("/MPU-1/20260302T100000Z-") +
                                QFileInfo(a.storedPath).fileName().mid(17));
    EXPECT_EQ(a.note().toStdString(), "kept in the calibration history of MPU-1 (1 calibration): " +
                                          a.storedPath.toStdString());
    // The copy is the file writeCoefficientsFile() writes, byte for byte.
    EXPECT_EQ(readBytes(a.storedPath), coefficientsFileBytes(later));
    a = addToCalibrationHistory(earlier, QStringLiteral("/bench/earlier.json"), store.path());
    ASSERT_TRUE(a.ok) << a.error.toStdString();
    EXPECT_EQ(a.count, 2);
    EXPECT_TRUE(a.notes.empty()) << joined(a.notes);
    // The same file again is kept once.
    a = addToCalibrationHistory(earlier, QStringLiteral("/bench/again.json"), store.path());
    ASSERT_TRUE(a.ok);
    EXPECT_TRUE(a.alreadyKept);
    EXPECT_EQ(a.count, 2);

    const std::optional<CalibrationHistory> h = readCalibrationHistory(store.path(), id);
    ASSERT_TRUE(h.has_value());
    EXPECT_FALSE(h->indexRebuilt); // the index the last add wrote is up to date
    ASSERT_EQ(h->entries.size(), 2u);
    const CalibrationEntry &first = h->entries[0];
    EXPECT_EQ(first.createdUtc, QStringLiteral("2026-03-01T09:30:00Z"));
    EXPECT_EQ(first.source, QStringLiteral("/bench/again.json")); // the latest export of it
    ASSERT_TRUE(first.worstU.has_value());
    EXPECT_EQ(first.worstU->mg, 3.0); // the worst at 1 g, not the session range's 100 mg
    EXPECT_EQ(first.worstU->coverageFactor, 2.0);
    EXPECT_EQ(first.worstU->axis, "y");
    ASSERT_TRUE(first.fixturePrecisionDeg.has_value());
    EXPECT_EQ(*first.fixturePrecisionDeg, 0.05);
    ASSERT_TRUE(first.temperature.has_value());
    EXPECT_EQ(first.temperature->minC, 24.0);
    EXPECT_EQ(first.temperature->maxC, 25.5);
    EXPECT_FALSE(first.forced);
    EXPECT_EQ(first.method, QStringLiteral("slide+static"));
    EXPECT_EQ(h->entries[1].createdUtc, QStringLiteral("2026-03-02T10:00:00Z"));
    EXPECT_EQ(h->entries[1].source, QStringLiteral("/bench/later.json"));
    EXPECT_EQ(h->entries[1].worstU->mg, 4.0);
    EXPECT_EQ(storedSensorIds(store.path()), QStringList{id});
    EXPECT_FALSE(readCalibrationHistory(store.path(), QStringLiteral("MPU-2")).has_value());

    // The index's keys (docs/formats.md).
    const QJsonObject index =
        QJsonDocument::fromJson(readBytes(h->folder + QStringLiteral("/index.json"))).object();
    EXPECT_EQ(index["format"].toString(), QStringLiteral("accelcal-calibration-index"));
    EXPECT_EQ(index["sensor_id"].toString(), id);
    const QJsonObject e = index["calibrations"].toArray()[0].toObject();
    for (const char *key :
         {"file", "bytes", "created_utc", "temperature", "fixture_precision_deg", "worst_u_1g_mg",
          "coverage_factor", "worst_u_axis", "forced", "method", "source"})
        EXPECT_TRUE(e.contains(QLatin1String(key))) << key;
}

TEST(CalibrationHistory, TheIndexIsRebuiltFromTheFilesWhenDeletedCorruptOrAskedTo)
{
    QTemporaryDir store;
    const QString id = QStringLiteral("MPU-1");
    CoefficientsFile forced = calibration(id, QStringLiteral("2026-03-02T10:00:00Z"), 4.0);
    forced.forced = QStringLiteral("the fit disagrees with its own data");
    ASSERT_TRUE(
        addToCalibrationHistory(calibration(id, QStringLiteral("2026-03-01T09:30:00Z"), 3.0),
                                QStringLiteral("/a.json"), store.path())
            .ok);
    ASSERT_TRUE(addToCalibrationHistory(forced, QStringLiteral("/b.json"), store.path()).ok);
    const QString folder = store.path() + QStringLiteral("/MPU-1");
    const QString indexPath = folder + QStringLiteral("/index.json");
    const auto files = [](const CalibrationHistory &h) {
        QStringList f;
        for (const CalibrationEntry &e : h.entries)
            f << e.file + (e.forced ? QStringLiteral(" forced") : QString());
        return f;
    };
    const QStringList expected = files(*readCalibrationHistory(store.path(), id));
    ASSERT_EQ(expected.size(), 2);
    EXPECT_TRUE(expected[1].endsWith(QStringLiteral(" forced")));

    // Deleted: rebuilt from the files, written again; only the export paths are not in them.
    ASSERT_TRUE(QFile::remove(indexPath));
    std::optional<CalibrationHistory> h = readCalibrationHistory(store.path(), id);
    ASSERT_TRUE(h.has_value());
    EXPECT_TRUE(h->indexRebuilt);
    EXPECT_EQ(files(*h), expected);
    EXPECT_TRUE(h->entries[0].source.isEmpty());
    EXPECT_EQ(h->entries[0].worstU->mg, 3.0);
    EXPECT_TRUE(h->notes.empty()) << joined(h->notes);
    EXPECT_TRUE(QFileInfo::exists(indexPath));
    EXPECT_FALSE(readCalibrationHistory(store.path(), id)->indexRebuilt);

    // Corrupt, or cut short: rebuilt, with a note naming it.
    for (const QByteArray &bad : {QByteArray("{\"format\": \"accelcal-calibration-index\", \"ver"),
                                  QByteArray("[1, 2]"), QByteArray("")}) {
        writeBytes(indexPath, bad);
        h = readCalibrationHistory(store.path(), id);
        ASSERT_TRUE(h.has_value());
        EXPECT_TRUE(h->indexRebuilt);
        EXPECT_EQ(files(*h), expected);
        EXPECT_TRUE(anyNoteHas(h->notes, indexPath.toStdString())) << joined(h->notes);
        EXPECT_TRUE(anyNoteHas(h->notes, "the index is rebuilt from the files"));
        EXPECT_FALSE(readCalibrationHistory(store.path(), id)->indexRebuilt);
    }

    // Out of date (a file removed by hand): rebuilt.
    ASSERT_TRUE(QFile::remove(folder + QLatin1Char('/') + expected[0]));
    h = readCalibrationHistory(store.path(), id);
    EXPECT_TRUE(h->indexRebuilt);
    EXPECT_EQ(files(*h), QStringList{expected[1]});

    // Asked to: rebuilt although it is up to date.
    EXPECT_FALSE(readCalibrationHistory(store.path(), id)->indexRebuilt);
    EXPECT_TRUE(readCalibrationHistory(store.path(), id, true)->indexRebuilt);
}

TEST(CalibrationHistory, AnUnreadableEntryIsSkippedWithANoteNamingIt)
{
    QTemporaryDir store;
    const QString id = QStringLiteral("MPU-1");
    const HistoryAddition a = addToCalibrationHistory(
        calibration(id, QStringLiteral("2026-03-01T09:30:00Z"), 3.0), QString(), store.path());
    ASSERT_TRUE(a.ok);
    const QString folder = store.path() + QStringLiteral("/MPU-1/");
    const QByteArray good = readBytes(a.storedPath);
    writeBytes(folder + QStringLiteral("bad.json"), "{not json");
    writeBytes(folder + QStringLiteral("cut.json"), good.left(good.size() / 2));
    writeBytes(folder + QStringLiteral("other.json"),
               coefficientsFileBytes(calibration(QStringLiteral("ADXL-9"),
                                                 QStringLiteral("2026-01-01T00:00:00Z"), 1)));
    // Larger than the store reads: refused at its size, not read whole.
    writeBytes(folder + QStringLiteral("huge.json"), QByteArray(17 << 20, ' '));
    for (int pass = 0; pass < 2; ++pass) { // rebuilt, then from the index
        const std::optional<CalibrationHistory> h = readCalibrationHistory(store.path(), id);
        ASSERT_TRUE(h.has_value());
        EXPECT_EQ(h->indexRebuilt, pass == 0);
        ASSERT_EQ(h->entries.size(), 1u);
        EXPECT_EQ(h->path(h->entries[0]), a.storedPath);
        ASSERT_EQ(h->notes.size(), 4u) << joined(h->notes);
        const std::string notes = joined(h->notes);
        EXPECT_NE(notes.find(folder.toStdString() + "bad.json:1:3: malformed JSON"),
                  std::string::npos)
            << notes;
        EXPECT_NE(notes.find(folder.toStdString() + "cut.json:"), std::string::npos) << notes;
        EXPECT_NE(notes.find(folder.toStdString() +
                             "other.json: is a calibration of sensor 'ADXL-9', not of 'MPU-1'"),
                  std::string::npos)
            << notes;
        EXPECT_NE(notes.find(folder.toStdString() + "huge.json: is larger than 16 MB"),
                  std::string::npos)
            << notes;
        EXPECT_NE(notes.find("(skipped)"), std::string::npos);
    }
    // Adding goes on beside them.
    const HistoryAddition b = addToCalibrationHistory(
        calibration(id, QStringLiteral("2026-03-05T09:30:00Z"), 3.5), QString(), store.path());
    ASSERT_TRUE(b.ok);
    EXPECT_EQ(b.count, 2);
    EXPECT_EQ(b.notes.size(), 4u);
}

TEST(CalibrationHistory, AFailedWriteLeavesTheStoreAndItsIndexAsTheyWere)
{
    QTemporaryDir store;
    const QString id = QStringLiteral("MPU-1");
    ASSERT_TRUE(
        addToCalibrationHistory(calibration(id, QStringLiteral("2026-03-01T09:30:00Z"), 3.0),
                                QStringLiteral("/a.json"), store.path())
            .ok);
    const QString folder = store.path() + QStringLiteral("/MPU-1");
    const QString indexPath = folder + QStringLiteral("/index.json");
    const QByteArray index = readBytes(indexPath);
    const QStringList before =
        QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
    {
        const test::ReadOnlyFolder readOnly(folder);
        ASSERT_TRUE(readOnly.isReadOnly());
        const HistoryAddition a = addToCalibrationHistory(
            calibration(id, QStringLiteral("2026-03-02T09:30:00Z"), 3.0), QString(), store.path());
        EXPECT_FALSE(a.ok);
        EXPECT_NE(a.error.indexOf(folder), -1) << a.error.toStdString();
        // A rebuild that cannot write its index lists from the files and says so.
        const std::optional<CalibrationHistory> h = readCalibrationHistory(store.path(), id, true);
        ASSERT_TRUE(h.has_value());
        EXPECT_EQ(h->entries.size(), 1u);
        EXPECT_TRUE(anyNoteHas(h->notes, "the index could not be rewritten")) << joined(h->notes);
    }
    EXPECT_EQ(readBytes(indexPath), index);
    EXPECT_EQ(QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
              before);
    // A store that is not a folder: refused, nothing written.
    const QString notAFolder = store.path() + QStringLiteral("/file");
    writeBytes(notAFolder, "x");
    const HistoryAddition a = addToCalibrationHistory(
        calibration(id, QStringLiteral("2026-03-02T09:30:00Z"), 3.0), QString(), notAFolder);
    EXPECT_FALSE(a.ok);
    EXPECT_NE(a.error.indexOf(QStringLiteral("cannot create the folder")), -1)
        << a.error.toStdString();
}

TEST(CalibrationHistory, SensorIdsAreSanitisedIntoAFolderOfTheirOwnInsideTheStore)
{
    EXPECT_EQ(sensorFolderName(QStringLiteral("MPU-6050_a.1")), QStringLiteral("MPU-6050_a.1"));
    const QStringList ids{QStringLiteral("../x"), QStringLiteral("a b"), QStringLiteral("a/b"),
                          QStringLiteral("a_b"),  QStringLiteral(".."),  QStringLiteral("ü")};
    QStringList folders;
    for (const QString &id : ids) {
        const QString f = sensorFolderName(id);
        EXPECT_FALSE(f.contains(QLatin1Char('/'))) << f.toStdString();
        EXPECT_FALSE(f.startsWith(QLatin1Char('.'))) << f.toStdString();
        EXPECT_FALSE(folders.contains(f)) << f.toStdString();
        folders << f;
    }
    EXPECT_TRUE(folders[0].startsWith(QStringLiteral("_._x-")));
    EXPECT_TRUE(folders[1].startsWith(QStringLiteral("a_b-")));
    EXPECT_EQ(folders[3], QStringLiteral("a_b"));
    EXPECT_LE(sensorFolderName(QString(300, QLatin1Char('s'))).size(), 64 + 9);

    QTemporaryDir outer;
    const QString root = outer.path() + QStringLiteral("/store");
    for (const QString &id : ids) {
        const HistoryAddition a = addToCalibrationHistory(
            calibration(id, QStringLiteral("2026-03-01T09:30:00Z"), 3.0), QString(), root);
        ASSERT_TRUE(a.ok) << a.error.toStdString();
        EXPECT_EQ(QFileInfo(a.storedPath).absolutePath(),
                  QDir(root).absoluteFilePath(sensorFolderName(id)));
        const std::optional<CalibrationHistory> h = readCalibrationHistory(root, id);
        ASSERT_TRUE(h.has_value());
        EXPECT_EQ(h->entries.size(), 1u) << id.toStdString();
    }
    // Nothing beside the store (../x did not climb out of it).
    EXPECT_EQ(QDir(outer.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot),
              QStringList{QStringLiteral("store")});
    QStringList sorted = ids;
    sorted.sort();
    EXPECT_EQ(storedSensorIds(root), sorted);
    const HistoryAddition none = addToCalibrationHistory(
        calibration(QString(), QStringLiteral("2026-03-01T09:30:00Z"), 3.0), QString(), root);
    EXPECT_FALSE(none.ok);
    EXPECT_EQ(none.error, QStringLiteral("the calibration names no sensor id"));
}

TEST(CalibrationHistory, TheComparisonKeysOfTheFitObjectAreReadBackStrictly)
{
    // Figures of a quadratic model with a nominal scale, written and read back.
    const Mat3 T = Mat3::Identity() * (kStandardGravity / 16384.0);
    Mat3 A = Mat3::Zero(), S = Mat3::Zero();
    S.diagonal() = Vec3::Constant(1e-11);
    const SensorModel model =
        SensorModel::fromBlocks(ModelKind::Quadratic, T, A, S, Vec3(0.01, -0.02, 0.03));
    Mat30 cov = Mat30::Zero();
    for (int i = 0; i < 30; ++i)
        cov(i, i) = std::pow(1e-3 * (std::abs(model.theta(i % 3, i / 3)) + 1e-12), 2);
    const DatasheetFigures d = datasheetFigures(model, cov, kStandardGravity, 16384.0);
    ASSERT_TRUE(d.valid) << d.problem;
    const QJsonObject fit{{"datasheet_figures", datasheetFiguresJson(d)}};
    const std::optional<DatasheetFigures> r = datasheetFiguresFromJson(fit, "c.json");
    ASSERT_TRUE(r.has_value());
    EXPECT_TRUE(r->valid);
    EXPECT_TRUE(r->quadratic);
    EXPECT_TRUE(r->hasNominal);
    EXPECT_EQ(r->nominalScale, 16384.0);
    for (std::size_t i = 0; i < 3; ++i) {
        const AxisFigures &x = d.axis[i], &y = r->axis[i];
        EXPECT_EQ(y.sensitivity.value, x.sensitivity.value);
        EXPECT_EQ(y.sensitivity.sigma, x.sensitivity.sigma);
        EXPECT_EQ(y.offsetMg.value, x.offsetMg.value);
        EXPECT_EQ(y.deviationPct.sigma, x.deviationPct.sigma);
        EXPECT_EQ(y.crossTo, x.crossTo);
        EXPECT_EQ(y.crossPct[1].value, x.crossPct[1].value);
        EXPECT_EQ(y.nonlinearityUgPerG2.value, x.nonlinearityUgPerG2.value);
    }
    EXPECT_EQ(r->nonOrthogonalityMrad[2].value, d.nonOrthogonalityMrad[2].value);
    // None in a file from before; a refusal is read as one.
    EXPECT_FALSE(datasheetFiguresFromJson(QJsonObject{}, "c.json").has_value());
    DatasheetFigures singular;
    singular.problem = {DiagnosisCode::DatasheetTSingular, {}, {}};
    const auto none =
        datasheetFiguresFromJson({{"datasheet_figures", datasheetFiguresJson(singular)}}, "c.json");
    ASSERT_TRUE(none.has_value());
    EXPECT_FALSE(none->valid);
    EXPECT_EQ(none->problem.code, DiagnosisCode::DatasheetTSingular);
    // A problem in other words (a file from before the codes) is kept as the file has it.
    QJsonObject older = datasheetFiguresJson(singular);
    older["problem"] = "T is singular";
    const auto old = datasheetFiguresFromJson({{"datasheet_figures", older}}, "c.json");
    ASSERT_TRUE(old.has_value());
    EXPECT_EQ(old->problem.code, DiagnosisCode::DatasheetAsRecorded);
    EXPECT_EQ(old->problem.english(), "T is singular");

    // Strict: the file and the JSON path of what is wrong.
    const auto message = [](const QJsonObject &f) {
        try {
            datasheetFiguresFromJson(f, "c.json");
        } catch (const InputError &e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    QJsonObject figures = datasheetFiguresJson(d);
    QJsonArray axes = figures["axes"].toArray();
    QJsonObject y = axes[1].toObject();
    y["zero_g_offset_mg"] = QJsonObject{{"value", 1.0}, {"sigma", "small"}};
    axes[1] = y;
    figures["axes"] = axes;
    EXPECT_EQ(message({{"datasheet_figures", figures}}),
              "c.json: fit.datasheet_figures.axes[1].zero_g_offset_mg.sigma: expected a number, "
              "found a string");
    y.remove("nonlinearity_ug_per_g2");
    y["zero_g_offset_mg"] = QJsonObject{{"value", 1.0}, {"sigma", 0.1}};
    axes[1] = y;
    figures["axes"] = axes;
    EXPECT_EQ(message({{"datasheet_figures", figures}}),
              "c.json: fit.datasheet_figures.axes[1]: no nonlinearity_ug_per_g2 here but one on "
              "axis x");
    figures["axes"] = QJsonArray{axes[0], axes[1]};
    EXPECT_EQ(message({{"datasheet_figures", figures}}),
              "c.json: fit.datasheet_figures.axes: expected 3 axes (x, y, z), found 2");
    EXPECT_EQ(message({{"datasheet_figures", 3}}),
              "c.json: fit.datasheet_figures: expected an object, found a number");

    // The worst U at 1 g.
    const CoefficientsFile c = calibration(QStringLiteral("X"), QString(), 3.25);
    const std::optional<WorstUncertainty> u = worstUncertaintyFromJson(c.fit, "c.json");
    ASSERT_TRUE(u.has_value());
    EXPECT_EQ(u->mg, 3.25);
    EXPECT_EQ(u->axis, "y");
    EXPECT_FALSE(worstUncertaintyFromJson(QJsonObject{}, "c.json").has_value());
    EXPECT_FALSE(
        worstUncertaintyFromJson(QJsonObject{{"expanded_uncertainty", QJsonArray{}}}, "c.json")
            .has_value());
    try {
        worstUncertaintyFromJson(
            QJsonObject{
                {"expanded_uncertainty",
                 QJsonArray{QJsonObject{{"range", "1g"}, {"axis", "x"}, {"worst_mg", 1.0}}}}},
            "c.json");
        ADD_FAILURE() << "no error";
    } catch (const InputError &e) {
        EXPECT_STREQ(e.what(), "c.json: fit.expanded_uncertainty[0].coverage_factor: required key "
                               "is missing");
    }
}

} // namespace tst_calibration_history
