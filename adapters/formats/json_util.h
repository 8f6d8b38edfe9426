#pragma once
/// \file json_util.h
/// Strict readers for JSON values that report the JSON path of anything wrong, e.g.
/// "session.json: trials[3].distance_mm: expected a number, found a string".

#include "core/base/input_error.h"
#include "core/model/sensor_model.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <string>

namespace accelcal::json {

/// A cursor into a document that knows its file name and path for messages.
class Path
{
public:
    Path(std::string file, std::string path = {}) : m_file(std::move(file)), m_path(std::move(path))
    {
    }
    Path key(const QString &k) const;
    Path index(qsizetype i) const;
    std::string str() const { return m_path.empty() ? "(top level)" : m_path; }
    [[noreturn]] void fail(const std::string &what) const;

private:
    std::string m_file;
    std::string m_path;
};

/// Reads and parses a JSON object file; throws InputError with line/column of a syntax error.
QJsonObject readObjectFile(const QString &fileName);
/// Parses the bytes of a JSON object file called `name` (for messages), as readObjectFile does.
QJsonObject parseObject(const QByteArray &bytes, const std::string &name);
/// Writes atomically (QSaveFile). Returns false with `error` set on failure.
bool writeObjectFile(const QString &fileName, const QJsonObject &obj, QString &error);
/// Writes `bytes` atomically (QSaveFile); false with `error` naming the file.
bool writeBytesFile(const QString &fileName, const QByteArray &bytes, QString &error);

QString typeName(const QJsonValue &v);
const QJsonValue &require(const QJsonObject &o, const QString &k, const Path &p, QJsonValue &tmp);
QString requireString(const QJsonObject &o, const QString &k, const Path &p);
double requireNumber(const QJsonObject &o, const QString &k, const Path &p);
/// o[k] as true or false; anything else (a missing key too) fails "expected true or false,
/// found TYPE".
bool requireBool(const QJsonObject &o, const QString &k, const Path &p);
/// The same, `fallback` when o has no key k.
bool optionalBool(const QJsonObject &o, const QString &k, const Path &p, bool fallback);
double optionalNumber(const QJsonObject &o, const QString &k, const Path &p, double fallback);
QJsonObject requireObject(const QJsonObject &o, const QString &k, const Path &p);
QJsonArray requireArray(const QJsonObject &o, const QString &k, const Path &p);
double numberAt(const QJsonArray &a, qsizetype i, const Path &p);
Mat3 requireMat3(const QJsonObject &o, const QString &k, const Path &p);
Vec3 requireVec3(const QJsonObject &o, const QString &k, const Path &p);
/// Checks `format` and `version`: unknown format or a version newer than `maxVersion` refused.
void checkFormat(const QJsonObject &o, const QString &format, int maxVersion, const Path &p);

QJsonArray toJson(const Mat3 &m);
QJsonArray toJson(const Vec3 &v);

} // namespace accelcal::json
