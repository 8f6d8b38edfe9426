#include "adapters/formats/session_json.h"

#include "core/model/constants.h"

#include "core/base/strformat.h"

#include "adapters/formats/json_util.h"

#include <QDir>

#include <QFileInfo>
#include <QJsonArray>
#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include <cmath>
#include <map>
#include <set>

namespace accelcal {

using namespace json;

namespace {

QJsonObject placementToJson(const Placement &p)
{
    if (!p.up.empty() && !p.along.empty())
        return QJsonObject{{QStringLiteral("up"), QString::fromStdString(p.up)},
                           {QStringLiteral("along"), QString::fromStdString(p.along)}};
    return QJsonObject{{QStringLiteral("R_fixture_to_rail"), json::toJson(p.R)}};
}

Placement placementFromJson(const QJsonObject &o, const Path &p)
{
    Placement pl;
    if (o.contains(QStringLiteral("R_fixture_to_rail"))) {
        pl.R = requireMat3(o, QStringLiteral("R_fixture_to_rail"), p);
        if (!isRotation(pl.R, 2e-3))
            p.key(QStringLiteral("R_fixture_to_rail"))
                .fail("not a rotation matrix (rows must be orthonormal, determinant +1)");
        // Re-orthonormalise the printed matrix (4-digit entries) so the fit sees a rotation.
        Eigen::JacobiSVD<Mat3> svd(pl.R, Eigen::ComputeFullU | Eigen::ComputeFullV);
        pl.R = svd.matrixU() * svd.matrixV().transpose();
        return pl;
    }
    if (!o.contains(QStringLiteral("up")) || !o.contains(QStringLiteral("along")))
        p.fail("needs either 'up' and 'along' or 'R_fixture_to_rail'");
    pl.up = requireString(o, QStringLiteral("up"), p).toStdString();
    pl.along = requireString(o, QStringLiteral("along"), p).toStdString();
    std::string why;
    if (!placementFromUpAlong(pl.up, pl.along, pl.R, why))
        p.fail(why);
    return pl;
}

void checkWindow(double b, double e, const Path &p)
{
    if (b < 0.0)
        p.key(QStringLiteral("t_begin")).fail("must not be negative");
    if (!(e > b))
        p.key(QStringLiteral("t_end")).fail("must be after t_begin (" + std::to_string(b) + " s)");
}

Trial trialFromJson(const QJsonObject &o, const Path &p)
{
    Trial t;
    t.id = requireString(o, QStringLiteral("id"), p).toStdString();
    if (t.id.empty())
        p.key(QStringLiteral("id")).fail("must not be empty");
    const QString kind = requireString(o, QStringLiteral("kind"), p);
    if (kind == QLatin1String("slide"))
        t.kind = TrialKind::Slide;
    else if (kind == QLatin1String("static"))
        t.kind = TrialKind::Static;
    else
        p.key(QStringLiteral("kind"))
            .fail("unknown kind " + quoteInput(kind.toStdString()) + " (expected slide or static)");
    t.placement = placementFromJson(requireObject(o, QStringLiteral("placement"), p),
                                    p.key(QStringLiteral("placement")));
    t.tBegin = requireNumber(o, QStringLiteral("t_begin"), p);
    t.tEnd = requireNumber(o, QStringLiteral("t_end"), p);
    checkWindow(t.tBegin, t.tEnd, p);
    if (t.kind == TrialKind::Slide) {
        t.distanceMm = requireNumber(o, QStringLiteral("distance_mm"), p);
        if (t.distanceMm < kMinDistanceMm || t.distanceMm > kMaxDistanceMm)
            p.key(QStringLiteral("distance_mm"))
                .fail("caliper reading " + std::to_string(t.distanceMm) +
                      " mm is impossible: slides are between 1 and 2000 mm");
    }
    if (o.contains(QStringLiteral("mount"))) {
        t.mount = requireString(o, QStringLiteral("mount"), p).toStdString();
        if (t.mount.empty())
            p.key(QStringLiteral("mount")).fail("must not be empty (leave the key out instead)");
    }
    return t;
}

} // namespace

QJsonObject toJson(const SessionInfo &s)
{
    QJsonObject sensor{{QStringLiteral("id"), QString::fromStdString(s.sensorId)},
                       {QStringLiteral("units"), QString::fromStdString(s.units)}};
    if (s.nominalScale > 0.0)
        sensor[QStringLiteral("nominal_scale")] = s.nominalScale;
    if (!s.part.empty())
        sensor[QStringLiteral("part")] = QString::fromStdString(s.part);
    QJsonArray trials;
    for (const Trial &t : s.trials) {
        QJsonObject o{{QStringLiteral("id"), QString::fromStdString(t.id)},
                      {QStringLiteral("kind"), t.kind == TrialKind::Slide
                                                   ? QStringLiteral("slide")
                                                   : QStringLiteral("static")},
                      {QStringLiteral("placement"), placementToJson(t.placement)},
                      {QStringLiteral("t_begin"), t.tBegin},
                      {QStringLiteral("t_end"), t.tEnd}};
        if (t.kind == TrialKind::Slide)
            o[QStringLiteral("distance_mm")] = t.distanceMm;
        if (!t.mount.empty())
            o[QStringLiteral("mount")] = QString::fromStdString(t.mount);
        trials.append(o);
    }
    QJsonObject o{{QStringLiteral("format"), QStringLiteral("accelcal-session")},
                  {QStringLiteral("version"), kSessionVersion},
                  {QStringLiteral("sensor"), sensor},
                  {QStringLiteral("environment"),
                   QJsonObject{{QStringLiteral("gravity_mps2"), s.gravity},
                               {QStringLiteral("temperature_c"), s.temperatureC}}},
                  {QStringLiteral("samples"), QString::fromStdString(s.samples)},
                  {QStringLiteral("trials"), trials}};
    if (!s.laboratory.empty())
        o[QStringLiteral("laboratory")] = QString::fromStdString(s.laboratory);
    if (!s.operatorName.empty())
        o[QStringLiteral("operator")] = QString::fromStdString(s.operatorName);
    if (s.table) {
        QJsonArray ex;
        for (const TableExperiment &e : s.table->experiments)
            ex.append(QJsonObject{{QStringLiteral("id"), QString::fromStdString(e.id)},
                                  {QStringLiteral("t_begin"), e.tBegin},
                                  {QStringLiteral("t_end"), e.tEnd}});
        o[QStringLiteral("table")] =
            QJsonObject{{QStringLiteral("reference"), QString::fromStdString(s.table->reference)},
                        {QStringLiteral("experiments"), ex}};
    }
    if (s.verification)
        o[QStringLiteral("verification")] = QJsonObject{
            {QStringLiteral("reference"), QString::fromStdString(s.verification->reference)},
            {QStringLiteral("t_begin"), s.verification->tBegin},
            {QStringLiteral("t_end"), s.verification->tEnd}};
    return o;
}

SessionInfo sessionFromJson(const QJsonObject &o, const std::string &fileName)
{
    const Path p(fileName);
    checkFormat(o, QStringLiteral("accelcal-session"), kSessionVersion, p);
    SessionInfo s;
    const QJsonObject sensor = requireObject(o, QStringLiteral("sensor"), p);
    const Path ps = p.key(QStringLiteral("sensor"));
    s.sensorId = requireString(sensor, QStringLiteral("id"), ps).toStdString();
    if (sensor.contains(QStringLiteral("units")))
        s.units = requireString(sensor, QStringLiteral("units"), ps).toStdString();
    s.nominalScale = optionalNumber(sensor, QStringLiteral("nominal_scale"), ps, 0.0);
    if (sensor.contains(QStringLiteral("nominal_scale")) && !(s.nominalScale > 0.0))
        ps.key(QStringLiteral("nominal_scale")).fail("must be positive (raw units per g)");
    if (sensor.contains(QStringLiteral("part")))
        s.part = requireString(sensor, QStringLiteral("part"), ps).toStdString();
    if (o.contains(QStringLiteral("environment"))) {
        const QJsonObject env = requireObject(o, QStringLiteral("environment"), p);
        const Path pe = p.key(QStringLiteral("environment"));
        s.gravity = optionalNumber(env, QStringLiteral("gravity_mps2"), pe, kStandardGravity);
        if (s.gravity < 9.7 || s.gravity > 9.9)
            pe.key(QStringLiteral("gravity_mps2"))
                .fail("local gravity " + std::to_string(s.gravity) +
                      " m/s² is impossible on Earth's surface (expected 9.7 to 9.9)");
        s.temperatureC = optionalNumber(env, QStringLiteral("temperature_c"), pe, 23.0);
    }
    if (o.contains(QStringLiteral("laboratory")))
        s.laboratory = requireString(o, QStringLiteral("laboratory"), p).trimmed().toStdString();
    if (o.contains(QStringLiteral("operator")))
        s.operatorName = requireString(o, QStringLiteral("operator"), p).trimmed().toStdString();
    s.samples = requireString(o, QStringLiteral("samples"), p).toStdString();
    const QJsonArray trials = requireArray(o, QStringLiteral("trials"), p);
    std::set<std::string> ids;
    std::map<std::string, std::size_t> mountFirst; // mount id → its first trial
    for (qsizetype i = 0; i < trials.size(); ++i) {
        const Path pt = p.key(QStringLiteral("trials")).index(i);
        if (!trials.at(i).isObject())
            pt.fail("expected an object, found " + typeName(trials.at(i)).toStdString());
        Trial t = trialFromJson(trials.at(i).toObject(), pt);
        if (!ids.insert(t.id).second)
            pt.key(QStringLiteral("id")).fail("duplicate trial id " + quoteInput(t.id));
        // One mount is one placement: a trial of it placed otherwise was remounted.
        if (!t.mount.empty()) {
            const auto first = mountFirst.emplace(t.mount, s.trials.size()).first->second;
            const Trial &other = first < s.trials.size() ? s.trials[first] : t;
            if (!(other.placement.R - t.placement.R).isZero(1e-6))
                pt.key(QStringLiteral("mount"))
                    .fail("mount " + quoteInput(t.mount) + " is placed differently in trial " +
                          quoteInput(other.id) +
                          ": the trials of one mount share its placement (give the remounted "
                          "trial a mount id of its own)");
        }
        s.trials.push_back(std::move(t));
    }
    if (o.contains(QStringLiteral("table"))) {
        const QJsonObject tb = requireObject(o, QStringLiteral("table"), p);
        const Path pt = p.key(QStringLiteral("table"));
        TableSection sec;
        sec.reference = requireString(tb, QStringLiteral("reference"), pt).toStdString();
        const QJsonArray ex = requireArray(tb, QStringLiteral("experiments"), pt);
        for (qsizetype i = 0; i < ex.size(); ++i) {
            const Path pi = pt.key(QStringLiteral("experiments")).index(i);
            const QJsonObject eo = ex.at(i).toObject();
            TableExperiment e;
            e.id = requireString(eo, QStringLiteral("id"), pi).toStdString();
            if (e.id.empty())
                pi.key(QStringLiteral("id")).fail("must not be empty");
            for (const TableExperiment &earlier : sec.experiments)
                if (earlier.id == e.id)
                    pi.key(QStringLiteral("id"))
                        .fail("duplicate table experiment id " + quoteInput(e.id) +
                              ": each experiment needs its own id");
            e.tBegin = requireNumber(eo, QStringLiteral("t_begin"), pi);
            e.tEnd = requireNumber(eo, QStringLiteral("t_end"), pi);
            checkWindow(e.tBegin, e.tEnd, pi);
            sec.experiments.push_back(e);
        }
        s.table = sec;
    }
    if (o.contains(QStringLiteral("verification"))) {
        const QJsonObject vo = requireObject(o, QStringLiteral("verification"), p);
        const Path pv = p.key(QStringLiteral("verification"));
        VerificationSection v;
        v.reference = requireString(vo, QStringLiteral("reference"), pv).toStdString();
        v.tBegin = requireNumber(vo, QStringLiteral("t_begin"), pv);
        v.tEnd = requireNumber(vo, QStringLiteral("t_end"), pv);
        checkWindow(v.tBegin, v.tEnd, pv);
        s.verification = v;
    }
    return s;
}

SessionInfo readSessionFile(const QString &fileName)
{
    return sessionFromJson(readObjectFile(fileName), fileName.toStdString());
}

bool writeSessionFile(const QString &fileName, const SessionInfo &s, QString &error)
{
    return writeObjectFile(fileName, toJson(s), error);
}

void validateTrialsAgainstSamples(SessionInfo &s, const SampleSeries &samples,
                                  const std::string &fileName, std::vector<Diagnosis> *notes)
{
    const double first = samples.t.front(), last = samples.t.back();
    // One sample period (the recording's mean): a window end rounded to a whole millisecond or
    // microsecond may land a hair past the recording's first or last sample.
    const double period =
        samples.size() > 1 ? (last - first) / static_cast<double>(samples.size() - 1) : 0.0;
    for (std::size_t i = 0; i < s.trials.size(); ++i) {
        Trial &t = s.trials[i];
        const Path p =
            Path(fileName).key(QStringLiteral("trials")).index(static_cast<qsizetype>(i));
        for (double *end : {&t.tBegin, &t.tEnd}) {
            const double clipped = std::clamp(*end, first, last);
            if (clipped != *end && std::abs(clipped - *end) <= period) {
                if (notes)
                    notes->push_back(
                        {clipped == first ? DiagnosisCode::SessionWindowClippedFirst
                                          : DiagnosisCode::SessionWindowClippedLast,
                         {DiagnosisArg::name(quoteInput(t.id)), DiagnosisArg::number(*end, 'f', 6),
                          DiagnosisArg::number(clipped, 'f', 6)},
                         {}});
                *end = clipped;
            }
        }
        if (t.tBegin < first || t.tEnd > last) {
            p.fail(strformat("trial %s window [%.3f, %.3f] s lies outside the recording "
                             "[%.3f, %.3f] s",
                             quoteInput(t.id).c_str(), t.tBegin, t.tEnd, first, last));
        }
        const std::size_t n = samples.lowerBound(t.tEnd) - samples.lowerBound(t.tBegin);
        if (n < 20)
            p.fail("trial " + quoteInput(t.id) + " window holds only " + std::to_string(n) +
                   " samples; a trial needs at least 20");
    }
}

void checkSessionAgainstDevice(const SessionInfo &s, const parse::DeviceIdentity &device,
                               const std::string &fileName, const std::string &samplesName)
{
    const Path sensor = Path(fileName).key(QStringLiteral("sensor"));
    const std::string said = " but the recording " + quoteInput(samplesName) +
                             " holds the device's own identification: " + device.describe() +
                             "; correct the session's sensor to match the device";
    // 1 %: a datasheet's typical sensitivity is exact; a wrong range or part is a factor of 2+.
    if (s.nominalScale > 0.0 && std::abs(s.nominalScale / device.lsbPerG - 1.0) > 0.01)
        sensor.key(QStringLiteral("nominal_scale"))
            .fail(strformat("%g counts per g,", s.nominalScale) + said);
    if (!s.part.empty() && s.part != device.part)
        sensor.key(QStringLiteral("part")).fail(quoteInput(s.part) + said);
}

QString LoadedSession::resolve(const std::string &relative) const
{
    return QDir(folder).filePath(QString::fromStdString(relative));
}

LoadedSession loadSession(const QString &manifestPath)
{
    LoadedSession ls;
    ls.info = readSessionFile(manifestPath);
    ls.folder = QFileInfo(manifestPath).absolutePath();
    CsvReadResult r = readSamplesCsv(ls.resolve(ls.info.samples).toStdString());
    ls.samples = std::move(r.samples);
    ls.notes = std::move(r.notes);
    if (r.device)
        checkSessionAgainstDevice(ls.info, *r.device, manifestPath.toStdString(), ls.info.samples);
    validateTrialsAgainstSamples(ls.info, ls.samples, manifestPath.toStdString(), &ls.notes);
    return ls;
}

} // namespace accelcal
