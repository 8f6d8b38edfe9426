#include "core/formats/coefficients_json.h"

#include "core/formats/json_util.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <Eigen/LU>

namespace accelcal {

using namespace json;

QJsonObject toJson(const CoefficientsFile &c)
{
    QJsonObject o;
    o[QStringLiteral("format")] = QStringLiteral("accelcal-coefficients");
    o[QStringLiteral("version")] = kCoefficientsVersion;
    o[QStringLiteral("sensor")] =
        QJsonObject{{QStringLiteral("id"), c.sensorId}, {QStringLiteral("units"), c.units}};
    o[QStringLiteral("model")] = QString::fromStdString(toString(c.model.kind));
    o[QStringLiteral("output")] = QStringLiteral("specific force, fixture frame, m/s^2");
    o[QStringLiteral("T")] = json::toJson(c.model.T());
    o[QStringLiteral("A")] = json::toJson(c.model.A());
    o[QStringLiteral("S")] = json::toJson(c.model.S());
    o[QStringLiteral("b")] = json::toJson(c.model.b());
    if (c.sigma) {
        const SensorModel s{c.model.kind, *c.sigma};
        o[QStringLiteral("sigma")] = QJsonObject{{QStringLiteral("T"), json::toJson(s.T())},
                                                 {QStringLiteral("A"), json::toJson(s.A())},
                                                 {QStringLiteral("S"), json::toJson(s.S())},
                                                 {QStringLiteral("b"), json::toJson(s.b())}};
    }
    if (!c.fit.isEmpty())
        o[QStringLiteral("fit")] = c.fit;
    o[QStringLiteral("created_utc")] = c.createdUtc;
    o[QStringLiteral("software")] = c.software;
    if (!c.forced.isEmpty())
        o[QStringLiteral("forced")] = c.forced;
    return o;
}

QString forcedBanner(const QString &reason)
{
    return QStringLiteral("NOT A VALID CALIBRATION: exported with --force although ") + reason;
}

CoefficientsFile coefficientsFromJson(const QJsonObject &o, const std::string &fileName)
{
    const Path p(fileName);
    checkFormat(o, QStringLiteral("accelcal-coefficients"), kCoefficientsVersion, p);
    CoefficientsFile c;
    if (o.contains(QStringLiteral("sensor"))) {
        const QJsonObject s = requireObject(o, QStringLiteral("sensor"), p);
        c.sensorId = s.value(QStringLiteral("id")).toString();
        c.units = s.value(QStringLiteral("units")).toString();
    }
    const QString model = requireString(o, QStringLiteral("model"), p);
    if (!parseModelKind(model.toStdString(), c.model.kind))
        p.key(QStringLiteral("model"))
            .fail("unknown model " + quoteInput(model.toStdString()) +
                  " (expected linear or quadratic)");
    const Mat3 T = requireMat3(o, QStringLiteral("T"), p);
    const Mat3 A = requireMat3(o, QStringLiteral("A"), p);
    const Mat3 S = requireMat3(o, QStringLiteral("S"), p);
    const Vec3 b = requireVec3(o, QStringLiteral("b"), p);
    if (c.model.kind == ModelKind::Linear && (!A.isZero(0.0) || !S.isZero(0.0)))
        p.key(QStringLiteral("A"))
            .fail("a linear model must have zero A and S; this file has non-zero terms");
    if (std::abs(T.determinant()) < 1e-300)
        p.key(QStringLiteral("T")).fail("T is singular: no sensor can be calibrated with it");
    c.model = SensorModel::fromBlocks(c.model.kind, T, A, S, b);
    if (o.contains(QStringLiteral("sigma"))) {
        const QJsonObject so = requireObject(o, QStringLiteral("sigma"), p);
        const Path ps = p.key(QStringLiteral("sigma"));
        const SensorModel s = SensorModel::fromBlocks(
            c.model.kind, requireMat3(so, QStringLiteral("T"), ps),
            requireMat3(so, QStringLiteral("A"), ps), requireMat3(so, QStringLiteral("S"), ps),
            requireVec3(so, QStringLiteral("b"), ps));
        if ((s.theta.array() < 0.0).any())
            ps.fail("uncertainties must not be negative");
        c.sigma = s.theta;
    }
    if (o.contains(QStringLiteral("fit")))
        c.fit = requireObject(o, QStringLiteral("fit"), p);
    c.createdUtc = o.value(QStringLiteral("created_utc")).toString();
    c.software = o.value(QStringLiteral("software")).toString();
    if (o.contains(QStringLiteral("forced"))) {
        c.forced = requireString(o, QStringLiteral("forced"), p);
        const QString banner = forcedBanner(QString());
        if (c.forced.startsWith(banner))
            c.forced = c.forced.mid(banner.size());
        if (c.forced.isEmpty())
            c.forced = QStringLiteral("(no reason recorded)");
    }
    return c;
}

CoefficientsFile readCoefficientsFile(const QString &fileName)
{
    return coefficientsFromJson(readObjectFile(fileName), fileName.toStdString());
}

bool writeCoefficientsFile(const QString &fileName, const CoefficientsFile &c, QString &error)
{
    if (!c.model.theta.allFinite()) {
        error = fileName + QStringLiteral(": refusing to write non-finite coefficients");
        return false;
    }
    if (c.forced.isEmpty())
        return writeObjectFile(fileName, toJson(c), error);
    // A forced file says so on its first line: the "forced" member goes first, whatever the
    // JSON writer's key order.
    QJsonObject o = toJson(c);
    o.remove(QStringLiteral("forced"));
    QByteArray text = QJsonDocument(o).toJson(QJsonDocument::Indented);
    QByteArray quoted =
        QJsonDocument(QJsonArray{forcedBanner(c.forced)}).toJson(QJsonDocument::Compact);
    quoted = quoted.mid(1, quoted.size() - 2); // ["…"] → "…"
    text.insert(1, " \"forced\": " + quoted + ",");
    return writeBytesFile(fileName, text, error);
}

} // namespace accelcal
