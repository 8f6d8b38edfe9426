#include "adapters/formats/coefficients_json.h"

#include "core/model/model_validity.h"

#include <QFileInfo>

#include "adapters/formats/json_util.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <Eigen/LU>

namespace accelcal {

using namespace json;

std::optional<TemperatureSpan> CoefficientsFile::validRange() const
{
    if (thermal)
        return TemperatureSpan{thermal->minC, thermal->maxC, thermal->refC};
    return temperature;
}

namespace {

QJsonArray rowsToJson(const Eigen::Matrix<double, 3, Eigen::Dynamic> &m)
{
    QJsonArray rows;
    for (int r = 0; r < 3; ++r) {
        QJsonArray row;
        for (Eigen::Index k = 0; k < m.cols(); ++k)
            row.append(m(r, k));
        rows.append(row);
    }
    return rows;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> rowsFromJson(const QJsonObject &o, const QString &key,
                                                      const Path &p, int cols)
{
    const QJsonArray rows = requireArray(o, key, p);
    const Path pk = p.key(key);
    if (rows.size() != 3)
        pk.fail("expected 3 rows (x, y, z), found " + std::to_string(rows.size()));
    Eigen::Matrix<double, 3, Eigen::Dynamic> m(3, cols);
    for (int r = 0; r < 3; ++r) {
        if (!rows[r].isArray() || rows[r].toArray().size() != cols)
            pk.index(r).fail("expected an array of " + std::to_string(cols) +
                             " coefficients (one per power of ΔT, the order)");
        const QJsonArray row = rows[r].toArray();
        for (int k = 0; k < cols; ++k)
            m(r, k) = numberAt(row, k, pk.index(r));
    }
    return m;
}

QJsonObject thermalToJson(const ThermalModel &m)
{
    QJsonObject o{{QStringLiteral("model"),
                   QStringLiteral("f = (f_ref - d(dT)) / (1 + s(dT)), dT = clamp(T, min_c, "
                                  "max_c) - reference_c, d and s polynomials without constant")},
                  {QStringLiteral("reference_c"), m.refC},
                  {QStringLiteral("min_c"), m.minC},
                  {QStringLiteral("max_c"), m.maxC},
                  {QStringLiteral("order"), m.order()},
                  {QStringLiteral("offset_mps2"), rowsToJson(m.offset)},
                  {QStringLiteral("offset_sigma_mps2"), rowsToJson(m.offsetSigma)}};
    if (m.hasSensitivity()) {
        o[QStringLiteral("sensitivity")] = rowsToJson(m.sensitivity);
        o[QStringLiteral("sensitivity_sigma")] = rowsToJson(m.sensitivitySigma);
    }
    return o;
}

ThermalModel thermalFromJson(const QJsonObject &o, const Path &p)
{
    ThermalModel m;
    m.refC = requireNumber(o, QStringLiteral("reference_c"), p);
    m.minC = requireNumber(o, QStringLiteral("min_c"), p);
    m.maxC = requireNumber(o, QStringLiteral("max_c"), p);
    for (const double c : {m.refC, m.minC, m.maxC})
        if (!plausibleTemperature(c))
            p.fail("temperatures must lie within " + std::to_string(int(kMinTempC)) + "…" +
                   std::to_string(int(kMaxTempC)) + " °C");
    if (!(m.minC <= m.maxC))
        p.key(QStringLiteral("min_c")).fail("min_c is above max_c");
    const double order = requireNumber(o, QStringLiteral("order"), p);
    if (order != 1.0 && order != 2.0 && order != 3.0)
        p.key(QStringLiteral("order")).fail("the order must be 1, 2 or 3");
    const int n = static_cast<int>(order);
    m.offset = rowsFromJson(o, QStringLiteral("offset_mps2"), p, n);
    m.offsetSigma = rowsFromJson(o, QStringLiteral("offset_sigma_mps2"), p, n);
    if (o.contains(QStringLiteral("sensitivity"))) {
        m.sensitivity = rowsFromJson(o, QStringLiteral("sensitivity"), p, n);
        m.sensitivitySigma = o.contains(QStringLiteral("sensitivity_sigma"))
                                 ? rowsFromJson(o, QStringLiteral("sensitivity_sigma"), p, n)
                                 : Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
        // How far the drift may go is judged with the whole model (model_validity.h).
    }
    return m;
}

} // namespace

std::optional<TemperatureSpan> temperatureFromJson(const QJsonObject &t, const json::Path &pt)
{
    if (!json::optionalBool(t, QStringLiteral("recorded"), pt, true))
        return std::nullopt;
    TemperatureSpan span;
    span.minC = json::requireNumber(t, QStringLiteral("min_c"), pt);
    span.maxC = json::requireNumber(t, QStringLiteral("max_c"), pt);
    span.meanC = json::requireNumber(t, QStringLiteral("mean_c"), pt);
    if (!plausibleTemperature(span.minC) || !plausibleTemperature(span.maxC) ||
        !(span.minC <= span.meanC && span.meanC <= span.maxC))
        pt.fail("expected min_c ≤ mean_c ≤ max_c within " + std::to_string(int(kMinTempC)) + "…" +
                std::to_string(int(kMaxTempC)) + " °C");
    return span;
}

QJsonObject temperatureJson(const std::optional<TemperatureSpan> &span)
{
    if (!span)
        return QJsonObject{{QStringLiteral("recorded"), false}};
    return QJsonObject{{QStringLiteral("recorded"), true},
                       {QStringLiteral("min_c"), span->minC},
                       {QStringLiteral("max_c"), span->maxC},
                       {QStringLiteral("mean_c"), span->meanC}};
}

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
    if (c.temperature || c.temperatureRecorded)
        o[QStringLiteral("temperature")] = temperatureJson(c.temperature);
    if (c.thermal)
        o[QStringLiteral("thermal")] = thermalToJson(*c.thermal);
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
    if (o.contains(QStringLiteral("temperature"))) {
        c.temperatureRecorded = true;
        c.temperature = temperatureFromJson(requireObject(o, QStringLiteral("temperature"), p),
                                            p.key(QStringLiteral("temperature")));
    }
    if (o.contains(QStringLiteral("thermal")))
        c.thermal = thermalFromJson(requireObject(o, QStringLiteral("thermal"), p),
                                    p.key(QStringLiteral("thermal")));
    // The one judgement every verb and page applies (core/model/model_validity.h).
    if (const auto problem =
            calibrationModelProblem(c.model, c.thermal ? &*c.thermal : nullptr, c.forced.isEmpty()))
        throw InputError(fileName, problem->member + ": " + problem->what);
    return c;
}

QString forcedUse(const CoefficientsFile &c, const QString &fileName, bool force)
{
    if (c.forced.isEmpty())
        return {};
    const QString name = QFileInfo(fileName).fileName();
    if (force)
        return QStringLiteral("warning: %1 (from %2); what is made with it says so")
            .arg(forcedBanner(c.forced), name);
    return QStringLiteral("refused: not a valid calibration: %1 was exported with --force although "
                          "it is not a valid calibration: %2 (nothing was written; give --force to "
                          "use it anyway)")
        .arg(name, c.forced);
}

CoefficientsFile readCoefficientsFile(const QString &fileName)
{
    return coefficientsFromJson(readObjectFile(fileName), fileName.toStdString());
}

bool writeCoefficientsFile(const QString &fileName, const CoefficientsFile &c, QString &error)
{
    // Never write what every reader would refuse.
    if (const auto problem = calibrationModelProblem(c.model, c.thermal ? &*c.thermal : nullptr,
                                                     c.forced.isEmpty())) {
        error = fileName + QStringLiteral(": refusing to write these coefficients: %1: %2")
                               .arg(QString::fromStdString(problem->member),
                                    QString::fromStdString(problem->what));
        return false;
    }
    return writeBytesFile(fileName, coefficientsFileBytes(c), error);
}

QByteArray coefficientsFileBytes(const CoefficientsFile &c)
{
    if (c.forced.isEmpty())
        return QJsonDocument(toJson(c)).toJson(QJsonDocument::Indented);
    // A forced file says so on its first line: the "forced" member goes first, whatever the
    // JSON writer's key order.
    QJsonObject o = toJson(c);
    o.remove(QStringLiteral("forced"));
    QByteArray text = QJsonDocument(o).toJson(QJsonDocument::Indented);
    QByteArray quoted =
        QJsonDocument(QJsonArray{forcedBanner(c.forced)}).toJson(QJsonDocument::Compact);
    quoted = quoted.mid(1, quoted.size() - 2); // ["…"] → "…"
    text.insert(1, " \"forced\": " + quoted + ",");
    return text;
}

} // namespace accelcal
