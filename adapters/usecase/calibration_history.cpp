#include "adapters/usecase/calibration_history.h"

#include "adapters/formats/fit_coefficients.h"
#include "adapters/formats/json_util.h"
#include "core/base/input_error.h"
#include "core/io/input_file.h"
#include "core/io/output_file.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QStandardPaths>

#include <algorithm>
#include <cmath>
#include <map>

namespace accelcal {

namespace {

const QString kIndex = QStringLiteral("index.json");
const QString kIndexFormat = QStringLiteral("accelcal-calibration-index");
constexpr int kIndexVersion = 1;

QString shortHash(const QByteArray &bytes, int hexDigits)
{
    return QString::fromLatin1(
        QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex().left(hexDigits));
}

std::string readStored(const QString &path, const char *what)
{
    return readSmallTextFile(path.toStdString(), kMaxStoredFileBytes, what);
}

QByteArray bytesOf(const std::string &s)
{
    return QByteArray(s.data(), static_cast<qsizetype>(s.size()));
}

/// A stored calibration file, read within kMaxStoredFileBytes, and its size in bytes. Throws
/// InputError naming the file.
CoefficientsFile readStoredCoefficients(const QString &path, qint64 *bytes = nullptr)
{
    const std::string name = path.toStdString();
    const std::string text = readStored(path, "calibration file");
    if (bytes)
        *bytes = static_cast<qint64>(text.size());
    return coefficientsFromJson(json::parseObject(bytesOf(text), name), name);
}

/// The entry of one stored file, from its contents. Throws InputError naming the file.
CalibrationEntry entryOf(const QString &path, const QString &sensorId)
{
    const std::string name = path.toStdString();
    qint64 bytes = 0;
    const CoefficientsFile c = readStoredCoefficients(path, &bytes);
    if (c.sensorId != sensorId)
        throw InputError(name, "is a calibration of sensor " +
                                   quoteInput(c.sensorId.toStdString()) + ", not of " +
                                   quoteInput(sensorId.toStdString()) +
                                   " (a file put in another sensor's folder)");
    CalibrationEntry e;
    e.file = QFileInfo(path).fileName();
    e.bytes = bytes;
    e.createdUtc = c.createdUtc;
    e.temperature = c.temperature;
    const json::Path pfit = json::Path(name).key(QStringLiteral("fit"));
    if (c.fit.contains(QStringLiteral("fixture_precision_deg")))
        e.fixturePrecisionDeg =
            json::requireNumber(c.fit, QStringLiteral("fixture_precision_deg"), pfit);
    e.worstU = worstUncertaintyFromJson(c.fit, name);
    e.forced = !c.forced.isEmpty();
    e.method = c.fit.value(QStringLiteral("method")).toString();
    return e;
}

} // namespace

QJsonObject calibrationEntryJson(const CalibrationEntry &e)
{
    QJsonObject o{{QStringLiteral("file"), e.file},
                  {QStringLiteral("bytes"), e.bytes},
                  {QStringLiteral("created_utc"), e.createdUtc},
                  {QStringLiteral("temperature"), temperatureJson(e.temperature)},
                  {QStringLiteral("forced"), e.forced},
                  {QStringLiteral("method"), e.method},
                  {QStringLiteral("source"), e.source}};
    if (e.fixturePrecisionDeg)
        o[QStringLiteral("fixture_precision_deg")] = *e.fixturePrecisionDeg;
    if (e.worstU) {
        o[QStringLiteral("worst_u_1g_mg")] = e.worstU->mg;
        o[QStringLiteral("coverage_factor")] = e.worstU->coverageFactor;
        o[QStringLiteral("worst_u_axis")] = QString::fromStdString(e.worstU->axis);
    }
    return o;
}

namespace {

CalibrationEntry entryFromJson(const QJsonObject &o, const json::Path &p)
{
    CalibrationEntry e;
    e.file = json::requireString(o, QStringLiteral("file"), p);
    e.bytes = static_cast<qint64>(json::requireNumber(o, QStringLiteral("bytes"), p));
    e.createdUtc = json::requireString(o, QStringLiteral("created_utc"), p);
    e.temperature = temperatureFromJson(json::requireObject(o, QStringLiteral("temperature"), p),
                                        p.key(QStringLiteral("temperature")));
    if (o.contains(QStringLiteral("fixture_precision_deg")))
        e.fixturePrecisionDeg = json::requireNumber(o, QStringLiteral("fixture_precision_deg"), p);
    if (o.contains(QStringLiteral("worst_u_1g_mg")))
        e.worstU = WorstUncertainty{
            json::requireNumber(o, QStringLiteral("worst_u_1g_mg"), p),
            json::requireNumber(o, QStringLiteral("coverage_factor"), p),
            json::requireString(o, QStringLiteral("worst_u_axis"), p).toStdString()};
    e.forced = json::requireBool(o, QStringLiteral("forced"), p);
    e.method = json::requireString(o, QStringLiteral("method"), p);
    e.source = json::requireString(o, QStringLiteral("source"), p);
    return e;
}

/// `text` with every character but A–Z, a–z, 0–9, '.', '_' and '-' replaced by '_', a leading
/// '.' too (no hidden name, no "." or ".."), cut to 64 characters.
QString plainName(const QString &text)
{
    QString name;
    for (const QChar ch : text) {
        const char16_t u = ch.unicode();
        const bool plain = (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') ||
                           (u >= '0' && u <= '9') || u == '.' || u == '_' || u == '-';
        name += plain ? ch : QLatin1Char('_');
    }
    if (name.startsWith(QLatin1Char('.')))
        name[0] = QLatin1Char('_');
    name.truncate(64);
    return name;
}

/// A file the index skips, with why.
struct Skipped
{
    qint64 bytes = 0;
    std::string problem;
};

/// The index as read: its entries and skipped files by name. Throws InputError.
struct Index
{
    QString sensorId;
    std::map<QString, CalibrationEntry> entries;
    std::map<QString, Skipped> skipped;
};

Index readIndex(const QString &path)
{
    const std::string name = path.toStdString();
    const QJsonObject o = json::parseObject(bytesOf(readStored(path, "calibration index")), name);
    const json::Path p(name);
    json::checkFormat(o, kIndexFormat, kIndexVersion, p);
    Index index;
    index.sensorId = json::requireString(o, QStringLiteral("sensor_id"), p);
    const QJsonArray list = json::requireArray(o, QStringLiteral("calibrations"), p);
    for (qsizetype i = 0; i < list.size(); ++i) {
        const json::Path pi = p.key(QStringLiteral("calibrations")).index(i);
        if (!list.at(i).isObject())
            pi.fail("expected an object");
        CalibrationEntry e = entryFromJson(list.at(i).toObject(), pi);
        index.entries[e.file] = e;
    }
    const QJsonArray skipped = json::requireArray(o, QStringLiteral("skipped"), p);
    for (qsizetype i = 0; i < skipped.size(); ++i) {
        const json::Path pi = p.key(QStringLiteral("skipped")).index(i);
        if (!skipped.at(i).isObject())
            pi.fail("expected an object");
        const QJsonObject s = skipped.at(i).toObject();
        index.skipped[json::requireString(s, QStringLiteral("file"), pi)] =
            Skipped{static_cast<qint64>(json::requireNumber(s, QStringLiteral("bytes"), pi)),
                    json::requireString(s, QStringLiteral("problem"), pi).toStdString()};
    }
    return index;
}

QByteArray indexBytes(const QString &sensorId, const std::vector<CalibrationEntry> &entries,
                      const std::map<QString, Skipped> &skipped)
{
    QJsonArray list;
    for (const CalibrationEntry &e : entries)
        list.append(calibrationEntryJson(e));
    QJsonArray skippedList;
    for (const auto &[file, s] : skipped)
        skippedList.append(
            QJsonObject{{QStringLiteral("file"), file},
                        {QStringLiteral("bytes"), s.bytes},
                        {QStringLiteral("problem"), QString::fromStdString(s.problem)}});
    const QJsonObject o{
        {QStringLiteral("format"), kIndexFormat},
        {QStringLiteral("version"), kIndexVersion},
        {QStringLiteral("note"),
         QStringLiteral("a cache of the calibration files beside it, rebuilt from them when it "
                        "is missing, unreadable or out of date (accelcal history --rebuild)")},
        {QStringLiteral("sensor_id"), sensorId},
        {QStringLiteral("calibrations"), list},
        {QStringLiteral("skipped"), skippedList}};
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

bool writeFile(const QString &path, const QByteArray &bytes, std::string &error)
{
    return writeOutputFile(
        path.toStdString(),
        std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), error);
}

/// The stored files of a sensor's folder (not the index, not a temporary), by name, with sizes.
std::map<QString, qint64> storedFiles(const QDir &dir)
{
    std::map<QString, qint64> files;
    for (const QFileInfo &f : dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files))
        if (f.fileName() != kIndex)
            files[f.fileName()] = f.size();
    return files;
}

/// Reads the folder of `sensorId`, keeping the index up to date; `sources` are the export paths
/// of files just added (the one thing the files do not hold).
CalibrationHistory loadFolder(const QString &folder, const QString &sensorId, bool rebuild,
                              const std::map<QString, QString> &sources)
{
    CalibrationHistory h;
    h.sensorId = sensorId;
    h.folder = QDir(folder).absolutePath();
    const QDir dir(h.folder);
    const std::map<QString, qint64> files = storedFiles(dir);
    const QString indexPath = dir.filePath(kIndex);
    std::optional<Index> index;
    if (QFileInfo::exists(indexPath)) {
        try {
            index = readIndex(indexPath);
            if (index->sensorId != sensorId)
                throw InputError(indexPath.toStdString(),
                                 "sensor_id: " + quoteInput(index->sensorId.toStdString()) +
                                     " is not this folder's sensor");
        } catch (const InputError &e) {
            h.notes.push_back(std::string(e.what()) + " (the index is rebuilt from the files)");
            index.reset();
        }
    }
    // Up to date: the index names exactly the files there are, at their sizes.
    bool upToDate = index && !rebuild && sources.empty() &&
                    index->entries.size() + index->skipped.size() == files.size();
    if (upToDate)
        for (const auto &[file, bytes] : files) {
            const auto e = index->entries.find(file);
            const auto s = index->skipped.find(file);
            if (!(e != index->entries.end() && e->second.bytes == bytes) &&
                !(s != index->skipped.end() && s->second.bytes == bytes)) {
                upToDate = false;
                break;
            }
        }
    std::map<QString, Skipped> skipped;
    if (upToDate) {
        for (const auto &[file, e] : index->entries)
            h.entries.push_back(e);
        skipped = index->skipped;
    } else {
        for (const auto &[file, bytes] : files) {
            const CalibrationEntry *known = nullptr;
            if (index)
                if (const auto it = index->entries.find(file); it != index->entries.end())
                    known = &it->second;
            try {
                CalibrationEntry e = known && !rebuild && known->bytes == bytes
                                         ? *known
                                         : entryOf(dir.filePath(file), sensorId);
                // The export path is not in the file: keep what the index knew.
                if (const auto s = sources.find(file); s != sources.end())
                    e.source = s->second;
                else if (known)
                    e.source = known->source;
                h.entries.push_back(e);
            } catch (const InputError &err) {
                skipped[file] = Skipped{bytes, err.what()};
            }
        }
        h.indexRebuilt = true;
    }
    std::sort(h.entries.begin(), h.entries.end(),
              [](const CalibrationEntry &a, const CalibrationEntry &b) {
                  return a.createdUtc != b.createdUtc ? a.createdUtc < b.createdUtc
                                                      : a.file < b.file;
              });
    for (const auto &[file, s] : skipped)
        h.notes.push_back(s.problem + " (skipped)");
    if (h.indexRebuilt) {
        std::string error;
        if (!writeFile(indexPath, indexBytes(sensorId, h.entries, skipped), error))
            h.notes.push_back("the index could not be rewritten: " + error +
                              " (the list is read from the files)");
    }
    return h;
}

} // namespace

QString CalibrationHistory::path(const CalibrationEntry &e) const
{
    return QDir(folder).filePath(e.file);
}

QString calibrationStoreRoot(const QString &explicitRoot)
{
    if (!explicitRoot.isEmpty())
        return explicitRoot;
    const QString env = qEnvironmentVariable("ACCELCAL_STORE");
    if (!env.isEmpty())
        return env;
    return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
           QStringLiteral("/accelcal/calibrations");
}

QString sensorFolderName(const QString &sensorId)
{
    QString name = plainName(sensorId);
    if (name != sensorId || name.isEmpty())
        name += QLatin1Char('-') + shortHash(sensorId.toUtf8(), 8);
    return name;
}

std::optional<CalibrationHistory> readCalibrationHistory(const QString &root,
                                                         const QString &sensorId, bool rebuild)
{
    const QString folder = QDir(root).filePath(sensorFolderName(sensorId));
    if (!QFileInfo(folder).isDir())
        return std::nullopt;
    return loadFolder(folder, sensorId, rebuild, {});
}

QStringList storedSensorIds(const QString &root)
{
    QStringList ids;
    const QDir dir(root);
    for (const QFileInfo &f : dir.entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QDir folder(f.absoluteFilePath());
        QString id;
        try {
            id = readIndex(folder.filePath(kIndex)).sensorId;
        } catch (const InputError &) {
            // No index: the first stored file that reads says whose folder it is.
            for (const auto &[file, bytes] : storedFiles(folder)) {
                try {
                    id = readStoredCoefficients(folder.filePath(file)).sensorId;
                    break;
                } catch (const InputError &) {
                }
            }
        }
        // Only a folder that is this id's (not one a user made by hand).
        if (!id.isEmpty() && sensorFolderName(id) == f.fileName() && !ids.contains(id))
            ids << id;
    }
    ids.sort();
    return ids;
}

QString HistoryAddition::note() const
{
    return QStringLiteral("kept in the calibration history of %1 (%2 calibration%3): %4")
        .arg(sensorId)
        .arg(count)
        .arg(count == 1 ? QString() : QStringLiteral("s"))
        .arg(storedPath);
}

HistoryAddition addToCalibrationHistory(const CoefficientsFile &c, const QString &exportedTo,
                                        const QString &root)
{
    HistoryAddition a;
    a.sensorId = c.sensorId;
    if (c.sensorId.isEmpty()) {
        a.error = QStringLiteral("the calibration names no sensor id");
        return a;
    }
    const QString folder = QDir(calibrationStoreRoot(root)).filePath(sensorFolderName(c.sensorId));
    if (!QDir().mkpath(folder)) {
        a.error = QStringLiteral("%1: cannot create the folder").arg(folder);
        return a;
    }
    const QByteArray bytes = coefficientsFileBytes(c);
    // <created, UTC, without separators>-<the first hex digits of the SHA-256 of the bytes>.
    QString stamp = c.createdUtc;
    stamp.remove(QLatin1Char('-')).remove(QLatin1Char(':'));
    stamp = stamp.isEmpty() ? QStringLiteral("undated") : plainName(stamp);
    QString name;
    for (const int digits : {8, 16, 64}) {
        name = stamp + QLatin1Char('-') + shortHash(bytes, digits) + QStringLiteral(".json");
        const QString path = QDir(folder).filePath(name);
        if (!QFileInfo::exists(path))
            break;
        try {
            if (bytesOf(readStored(path, "calibration file")) == bytes) {
                a.alreadyKept = true;
                break;
            }
        } catch (const InputError &) {
        }
    }
    const QString path = QDir(folder).filePath(name);
    if (!a.alreadyKept) {
        std::string error;
        if (!writeFile(path, bytes, error)) {
            a.error = QString::fromStdString(error);
            return a;
        }
    }
    const CalibrationHistory h = loadFolder(folder, c.sensorId, false, {{name, exportedTo}});
    a.ok = true;
    a.storedPath = QDir(folder).absoluteFilePath(name);
    a.count = static_cast<int>(h.entries.size());
    a.notes = h.notes;
    return a;
}

CalibrationRecord readCalibrationRecord(const QString &fileName, const QString &shownName)
{
    return calibrationRecordOf(readCoefficientsFile(fileName), shownName);
}

CalibrationRecord calibrationRecordOf(const CoefficientsFile &c, const QString &shownName)
{
    const std::string name = shownName.toStdString();
    CalibrationRecord r;
    r.name = name;
    r.sensorId = c.sensorId.toStdString();
    r.units = c.units.toStdString();
    r.forced = !c.forced.isEmpty();
    r.figures = datasheetFiguresFromJson(c.fit, name);
    r.worstU = worstUncertaintyFromJson(c.fit, name);
    return r;
}

std::optional<PreviousComparison> compareWithPrevious(const CoefficientsFile &c,
                                                      const QString &root)
{
    const std::optional<CalibrationHistory> h =
        readCalibrationHistory(calibrationStoreRoot(root), c.sensorId);
    if (!h)
        return std::nullopt;
    for (auto it = h->entries.rbegin(); it != h->entries.rend(); ++it) {
        if (!c.createdUtc.isEmpty() && it->createdUtc == c.createdUtc)
            continue; // this calibration itself, already kept
        PreviousComparison p;
        p.previous = *it;
        p.previousPath = h->path(*it);
        try {
            p.a = readCalibrationRecord(p.previousPath, it->file);
            p.b = calibrationRecordOf(c, QStringLiteral("this calibration"));
            p.why = whyNotComparable(p.a, p.b);
            if (p.why.empty())
                p.change = compareCalibrations(p.a, p.b);
        } catch (const InputError &e) {
            p.why = e.what();
        }
        return p;
    }
    return std::nullopt;
}

namespace {

QJsonValue finiteOrNull(double x)
{
    return std::isfinite(x) ? QJsonValue(x) : QJsonValue(QJsonValue::Null);
}

} // namespace

QJsonObject calibrationChangeJson(const CalibrationChange &c, const CalibrationRecord &a,
                                  const CalibrationRecord &b)
{
    QJsonArray figures;
    for (const FigureChange &f : c.figures)
        figures.append(QJsonObject{
            {QStringLiteral("figure"), QString::fromStdString(f.figure)},
            {QStringLiteral("key"), QString::fromStdString(f.key)},
            {QStringLiteral("axis"), QString::fromStdString(f.axis)},
            {QStringLiteral("unit"), QString::fromStdString(f.unit)},
            {QStringLiteral("a"), f.a.value},
            {QStringLiteral("sigma_a"), f.a.sigma},
            {QStringLiteral("b"), f.b.value},
            {QStringLiteral("sigma_b"), f.b.sigma},
            {QStringLiteral("change"), f.delta},
            {QStringLiteral("sigma"), f.sigma},
            {QStringLiteral("z"), finiteOrNull(f.z)},
            {QStringLiteral("verdict"), QString::fromStdString(verdictKey(f.verdict))},
            {QStringLiteral("verdict_text"), QString::fromStdString(describe(f.verdict))}});
    const auto side = [](const CalibrationRecord &r) {
        return QJsonObject{{QStringLiteral("file"), QString::fromStdString(r.name)},
                           {QStringLiteral("forced"), r.forced}};
    };
    QJsonObject o{
        {QStringLiteral("sensor_id"), QString::fromStdString(a.sensorId)},
        {QStringLiteral("units"), QString::fromStdString(a.units)},
        {QStringLiteral("a"), side(a)},
        {QStringLiteral("b"), side(b)},
        {QStringLiteral("sigma"),
         QStringLiteral("change = b - a; sigma = sqrt(sigma_a^2 + sigma_b^2), the 1 sigma of the "
                        "change from the files' 1 sigma; z = |change| / sigma")},
        {QStringLiteral("figures"), figures},
        {QStringLiteral("nonlinearity_compared"), c.nonlinearityCompared},
        {QStringLiteral("counts"),
         QJsonObject{{QStringLiteral("not_significant"), c.count(ChangeVerdict::NotSignificant)},
                     {QStringLiteral("possibly_changed"), c.count(ChangeVerdict::PossiblyChanged)},
                     {QStringLiteral("changed"), c.count(ChangeVerdict::Changed)}}}};
    if (c.worstA && c.worstB)
        o[QStringLiteral("worst_u_1g")] =
            QJsonObject{{QStringLiteral("a_mg"), c.worstA->mg},
                        {QStringLiteral("b_mg"), c.worstB->mg},
                        {QStringLiteral("change_mg"), c.worstB->mg - c.worstA->mg},
                        {QStringLiteral("coverage_factor_a"), c.worstA->coverageFactor},
                        {QStringLiteral("coverage_factor_b"), c.worstB->coverageFactor}};
    return o;
}

} // namespace accelcal
