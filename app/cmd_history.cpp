// accelcal history: a sensor's calibrations in the calibration store
// (adapters/usecase/calibration_history.h), oldest first, and what changed between the last two.
#include "adapters/usecase/calibration_history.h"
#include "app/cli.h"
#include "core/base/input_error.h"
#include "core/base/strformat.h"
#include "core/calib/calibration_change.h"
#include "core/calib/thermal.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("history");

std::string uText(const CalibrationEntry &e)
{
    return e.worstU ? strformat("%.2f mg (k=%.3g)", e.worstU->mg, e.worstU->coverageFactor) : "-";
}

std::string temperatureText(const CalibrationEntry &e)
{
    return e.temperature ? strformat("%.1f–%.1f °C", e.temperature->minC, e.temperature->maxC)
                         : "not recorded";
}

std::string fixtureText(const CalibrationEntry &e)
{
    return e.fixturePrecisionDeg ? strformat("%.2g°", *e.fixturePrecisionDeg) : "-";
}

/// One line per calibration, in columns.
QString table(const CalibrationHistory &h)
{
    const std::vector<std::string> head = {"created (UTC)", "U worst at 1 g", "temperature",
                                           "fixture",       "method",         "file"};
    std::vector<std::vector<std::string>> rows{head};
    for (const CalibrationEntry &e : h.entries)
        rows.push_back(
            {e.createdUtc.isEmpty() ? "-" : e.createdUtc.toStdString(), uText(e),
             temperatureText(e), fixtureText(e), e.method.isEmpty() ? "-" : e.method.toStdString(),
             e.file.toStdString() + (e.forced ? "  FORCED (not a valid calibration)" : "")});
    std::vector<std::size_t> width(head.size(), 0);
    for (const auto &r : rows)
        for (std::size_t c = 0; c + 1 < r.size(); ++c)
            width[c] = std::max(width[c], displayWidth(r[c]));
    QString t;
    for (const auto &r : rows) {
        std::string line;
        for (std::size_t c = 0; c < r.size(); ++c)
            line += "  " + (c + 1 < r.size() ? padRight(r[c], width[c]) : r[c]);
        t += QString::fromStdString(line) + QLatin1Char('\n');
    }
    return t;
}

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        QStringLiteral("List a sensor's calibrations kept in the calibration history (every "
                       "accelcal fit -o and wizard export), oldest first, and what changed "
                       "between the last two."));
    p.addPositionalArgument(QStringLiteral("SENSOR_ID"), QStringLiteral("The sensor's id."));
    p.addOptions({
        {QStringLiteral("json"), QStringLiteral("Print the history as JSON instead of text.")},
        {QStringLiteral("store"),
         QStringLiteral("The calibration history's folder (default: $ACCELCAL_STORE, else "
                        "accelcal/calibrations in the user's data folder)."),
         QStringLiteral("DIR")},
        {QStringLiteral("rebuild"),
         QStringLiteral("Rebuild the sensor's index.json from its calibration files (it is "
                        "rebuilt by itself when missing, unreadable or out of date).")},
    });
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    if (!cli::checkArgs(p, kVerb, QStringLiteral("SENSOR_ID"), {}, code))
        return code;
    const QString id = p.positionalArguments().front();
    const QString root = calibrationStoreRoot(p.value(QStringLiteral("store")));
    const std::optional<CalibrationHistory> h =
        readCalibrationHistory(root, id, p.isSet(QStringLiteral("rebuild")));
    if (!h || h->entries.empty()) {
        if (h)
            for (const std::string &n : h->notes)
                cli::err(QStringLiteral("note: %1\n").arg(QString::fromStdString(n)));
        const QStringList ids = storedSensorIds(root);
        return cli::fail(
            kVerb,
            QStringLiteral("%1: no calibrations of sensor '%2' in the calibration history; %3")
                .arg(QDir(root).absolutePath(), id,
                     ids.isEmpty() ? QStringLiteral("it holds none yet (accelcal fit -o and the "
                                                    "wizard's export keep each calibration there)")
                                   : QStringLiteral("it holds the sensors %1")
                                         .arg(ids.join(QStringLiteral(", ")))),
            cli::BadInput);
    }
    for (const std::string &n : h->notes)
        cli::err(QStringLiteral("note: %1\n").arg(QString::fromStdString(n)));

    // The change between the last two, when they can be compared.
    std::optional<CalibrationChange> change;
    std::optional<CalibrationRecord> a, b;
    QString refused;
    if (h->entries.size() >= 2) {
        const CalibrationEntry &ea = h->entries[h->entries.size() - 2], &eb = h->entries.back();
        try {
            a = readCalibrationRecord(h->path(ea), ea.file);
            b = readCalibrationRecord(h->path(eb), eb.file);
            const std::string why = whyNotComparable(*a, *b);
            if (why.empty())
                change = compareCalibrations(*a, *b);
            else
                refused = QString::fromStdString(why);
        } catch (const InputError &e) {
            refused = QString::fromStdString(e.what());
        }
    }

    if (p.isSet(QStringLiteral("json"))) {
        QJsonArray list;
        for (const CalibrationEntry &e : h->entries) {
            QJsonObject o = calibrationEntryJson(e);
            o[QStringLiteral("path")] = h->path(e);
            list.append(o);
        }
        QJsonArray notes;
        for (const std::string &n : h->notes)
            notes.append(QString::fromStdString(n));
        QJsonObject o{{QStringLiteral("sensor_id"), id},
                      {QStringLiteral("store"), QDir(root).absolutePath()},
                      {QStringLiteral("folder"), h->folder},
                      {QStringLiteral("index_rebuilt"), h->indexRebuilt},
                      {QStringLiteral("calibrations"), list},
                      {QStringLiteral("notes"), notes}};
        if (change)
            o[QStringLiteral("change")] = calibrationChangeJson(*change, *a, *b);
        else if (!refused.isEmpty())
            o[QStringLiteral("change_refused")] = refused;
        cli::out(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
        return cli::Ok;
    }
    QString t = QStringLiteral("calibration history of %1: %2 calibration%3 in %4, oldest first\n")
                    .arg(id)
                    .arg(h->entries.size())
                    .arg(h->entries.size() == 1 ? QString() : QStringLiteral("s"))
                    .arg(h->folder);
    t += table(*h);
    if (change)
        t += QString::fromStdString(formatCalibrationChange(*change, *a, *b));
    else if (!refused.isEmpty())
        t += QStringLiteral("the last two are not compared: %1\n").arg(refused);
    cli::out(t);
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(history, "history",
              "list a sensor's calibrations kept in the calibration history, and what changed",
              run);
