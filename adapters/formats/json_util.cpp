#include "adapters/formats/json_util.h"

#include "core/io/input_file.h"
#include "core/io/output_file.h"

#include <QJsonDocument>
#include <QJsonParseError>

#include <charconv>
#include <cmath>

namespace accelcal::json {

Path Path::key(const QString &k) const
{
    return Path(m_file, m_path.empty() ? k.toStdString() : m_path + "." + k.toStdString());
}

Path Path::index(qsizetype i) const
{
    return Path(m_file, m_path + "[" + std::to_string(i) + "]");
}

void Path::fail(const std::string &what) const
{
    throw InputError(m_file, (m_path.empty() ? std::string() : m_path + ": ") + what);
}

QJsonObject readObjectFile(const QString &fileName)
{
    // Bounded (a device or an endless pipe named as a JSON file stops at the size limit or at
    // its first NUL byte) and never blocked by a FIFO that nobody writes.
    const std::string name = fileName.toStdString();
    const std::string text = readSmallTextFile(name, kMaxJsonBytes, "JSON file");
    return parseObject(QByteArray::fromRawData(text.data(), static_cast<qsizetype>(text.size())),
                       name);
}

QJsonObject parseObject(const QByteArray &bytes, const std::string &name)
{
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError) {
        // Translate the byte offset into line:column for the user.
        int line = 1, col = 1;
        for (int i = 0; i < err.offset && i < bytes.size(); ++i) {
            if (bytes[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        throw InputError(name + ":" + std::to_string(line) + ":" + std::to_string(col),
                         Diagnosis{DiagnosisCode::JsonMalformed,
                                   {DiagnosisArg::name(err.errorString().toStdString())},
                                   {}});
    }
    if (!doc.isObject())
        throw InputError(name, Diagnosis{DiagnosisCode::JsonNotObject, {}, {}});
    return doc.object();
}

bool writeObjectFile(const QString &fileName, const QJsonObject &obj, QString &error)
{
    return writeBytesFile(fileName, QJsonDocument(obj).toJson(QJsonDocument::Indented), error);
}

bool writeBytesFile(const QString &fileName, const QByteArray &bytes, QString &error)
{
    std::string why;
    if (!writeOutputFile(
            fileName.toStdString(),
            std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), why)) {
        error = QString::fromStdString(why);
        return false;
    }
    return true;
}

QString typeName(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return QStringLiteral("a boolean");
    case QJsonValue::Double:
        return QStringLiteral("a number");
    case QJsonValue::String:
        return QStringLiteral("a string");
    case QJsonValue::Array:
        return QStringLiteral("an array");
    case QJsonValue::Object:
        return QStringLiteral("an object");
    case QJsonValue::Undefined:
        break;
    }
    return QStringLiteral("nothing");
}

const QJsonValue &require(const QJsonObject &o, const QString &k, const Path &p, QJsonValue &tmp)
{
    tmp = o.value(k);
    if (tmp.isUndefined())
        p.key(k).fail("required key is missing");
    return tmp;
}

QString requireString(const QJsonObject &o, const QString &k, const Path &p)
{
    QJsonValue tmp;
    const QJsonValue &v = require(o, k, p, tmp);
    if (!v.isString())
        p.key(k).fail("expected a string, found " + typeName(v).toStdString());
    return v.toString();
}

static double checkedNumber(const QJsonValue &v, const Path &p)
{
    if (!v.isDouble())
        p.fail("expected a number, found " + typeName(v).toStdString());
    const double d = v.toDouble();
    if (!std::isfinite(d))
        p.fail("the number is not finite");
    return d;
}

double requireNumber(const QJsonObject &o, const QString &k, const Path &p)
{
    QJsonValue tmp;
    return checkedNumber(require(o, k, p, tmp), p.key(k));
}

bool requireBool(const QJsonObject &o, const QString &k, const Path &p)
{
    const QJsonValue v = o.value(k);
    if (!v.isBool())
        p.key(k).fail("expected true or false, found " + typeName(v).toStdString());
    return v.toBool();
}

bool optionalBool(const QJsonObject &o, const QString &k, const Path &p, bool fallback)
{
    return o.contains(k) ? requireBool(o, k, p) : fallback;
}

double optionalNumber(const QJsonObject &o, const QString &k, const Path &p, double fallback)
{
    const QJsonValue v = o.value(k);
    if (v.isUndefined() || v.isNull())
        return fallback;
    return checkedNumber(v, p.key(k));
}

QJsonObject requireObject(const QJsonObject &o, const QString &k, const Path &p)
{
    QJsonValue tmp;
    const QJsonValue &v = require(o, k, p, tmp);
    if (!v.isObject())
        p.key(k).fail("expected an object, found " + typeName(v).toStdString());
    return v.toObject();
}

QJsonArray requireArray(const QJsonObject &o, const QString &k, const Path &p)
{
    QJsonValue tmp;
    const QJsonValue &v = require(o, k, p, tmp);
    if (!v.isArray())
        p.key(k).fail("expected an array, found " + typeName(v).toStdString());
    return v.toArray();
}

double numberAt(const QJsonArray &a, qsizetype i, const Path &p)
{
    return checkedNumber(a.at(i), p.index(i));
}

Mat3 requireMat3(const QJsonObject &o, const QString &k, const Path &p)
{
    const QJsonArray rows = requireArray(o, k, p);
    const Path pk = p.key(k);
    if (rows.size() != 3)
        pk.fail("expected a 3×3 matrix (3 rows), found " + std::to_string(rows.size()) + " rows");
    Mat3 m;
    for (qsizetype r = 0; r < 3; ++r) {
        if (!rows.at(r).isArray() || rows.at(r).toArray().size() != 3)
            pk.index(r).fail("expected a row of 3 numbers");
        const QJsonArray row = rows.at(r).toArray();
        for (qsizetype c = 0; c < 3; ++c)
            m(r, c) = numberAt(row, c, pk.index(r));
    }
    return m;
}

Vec3 requireVec3(const QJsonObject &o, const QString &k, const Path &p)
{
    const QJsonArray a = requireArray(o, k, p);
    if (a.size() != 3)
        p.key(k).fail("expected 3 numbers, found " + std::to_string(a.size()));
    return Vec3(numberAt(a, 0, p.key(k)), numberAt(a, 1, p.key(k)), numberAt(a, 2, p.key(k)));
}

void checkFormat(const QJsonObject &o, const QString &format, int maxVersion, const Path &p)
{
    const QString f = requireString(o, QStringLiteral("format"), p);
    if (f != format)
        p.key(QStringLiteral("format"))
            .fail("unknown format " + quoteInput(f.toStdString()) + " (expected '" +
                  format.toStdString() + "')");
    QJsonValue tmp;
    const QJsonValue &v = require(o, QStringLiteral("version"), p, tmp);
    const Path pv = p.key(QStringLiteral("version"));
    const std::string range =
        "version must be a whole number (this AccelCal reads version " +
        (maxVersion == 1 ? std::string("1") : "1 to " + std::to_string(maxVersion)) + "), got ";
    if (!v.isDouble())
        pv.fail(range + (v.isString() ? "a string " + quoteInput(v.toString().toStdString())
                                      : typeName(v).toStdString()));
    // Beyond this no file was ever written by a newer AccelCal: the version is garbage (and a
    // double like 1e10 has no int to convert to).
    constexpr double kPlausibleVersion = 1000;
    const double d = v.toDouble();
    if (d != std::floor(d) || d < 1 || d > kPlausibleVersion) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, d);
        pv.fail(range + std::string(buf, r.ptr));
    }
    if (d > maxVersion)
        pv.fail("version " + std::to_string(static_cast<int>(d)) +
                " is newer than this AccelCal understands (up to " + std::to_string(maxVersion) +
                "); update AccelCal");
}

QJsonArray toJson(const Mat3 &m)
{
    QJsonArray rows;
    for (int r = 0; r < 3; ++r)
        rows.append(QJsonArray{m(r, 0), m(r, 1), m(r, 2)});
    return rows;
}

QJsonArray toJson(const Vec3 &v)
{
    return QJsonArray{v.x(), v.y(), v.z()};
}

} // namespace accelcal::json
