#pragma once
/// \file coefficients_json.h
/// The `accelcal-coefficients` v1 file (docs/formats.md): the model in raw units, its 1σ, and how
/// it was obtained. Other tools read this file: key names and the E12/E2 ordering are fixed.

#include "adapters/formats/json_util.h"
#include "core/calib/thermal.h"
#include "core/io/samples.h"
#include "core/model/sensor_model.h"

#include <QJsonObject>
#include <QString>

#include <cmath>
#include <optional>

namespace accelcal {

struct CoefficientsFile
{
    QString sensorId;
    QString units;              ///< the raw output's units, e.g. "counts"
    SensorModel model;          ///< raw units → m/s², fixture frame
    std::optional<Theta> sigma; ///< 1σ of every entry of Θ, same layout
    QJsonObject fit;    ///< method, trials, condition, rms_static_mps2, ... (passed through)
    QString createdUtc; ///< ISO 8601, e.g. 2026-12-12T10:00:00Z
    QString software;   ///< "accelcal 0.1.0"
    /// Non-empty: exported with --force although the fit is not a valid calibration; why. The
    /// file then says so on its first line ("forced"), and report / export-c carry it on.
    QString forced;
    /// The temperature of the rests the fit used (`temperature`: min_c, max_c, mean_c); none:
    /// the session recorded no temperature (`"temperature": {"recorded": false}`), or a file
    /// from before temperatures were kept (no member).
    std::optional<TemperatureSpan> temperature;
    bool temperatureRecorded = false; ///< the file says whether temperature was recorded
    /// The thermal compensation (`thermal`, docs/formats.md), from `accelcal thermal-fit`.
    std::optional<ThermalModel> thermal;

    /// The range over which the calibration holds, °C: the thermal model's when there is one
    /// (compensated and clamped over it), else the fit's rests'. None when unknown.
    std::optional<TemperatureSpan> validRange() const;
    /// The calibrated specific force (m/s², fixture frame) of raw output e (device units) at
    /// sensor temperature tempC (°C): the model, then the thermal compensation when the file
    /// has one and tempC is finite (clamped to its range).
    Vec3 calibrate(const Vec3 &e, double tempC) const
    {
        const Vec3 f = model.apply(e);
        return thermal && std::isfinite(tempC) ? thermal->compensate(f, tempC) : f;
    }
};

/// The one policy for a file exported with --force (not a valid calibration), for every verb and
/// page that reads coefficients: it is refused unless the user forces its use too, and then each
/// use warns and marks what it makes. Empty when `c` is not forced; else the refusal ("refused:
/// FILE is not a valid calibration: …", `force` false) or the warning ("warning: …").
QString forcedUse(const CoefficientsFile &c, const QString &fileName, bool force);

/// The first line of everything made from a forced file.
QString forcedBanner(const QString &reason);

constexpr int kCoefficientsVersion = 1;

QJsonObject toJson(const CoefficientsFile &c);
/// `{"recorded": true, "min_c", "max_c", "mean_c"}`, or `{"recorded": false}` for none.
QJsonObject temperatureJson(const std::optional<TemperatureSpan> &span);
/// The inverse: none for `{"recorded": false}`; the span otherwise (a missing "recorded" means
/// recorded), checked to be plausible and ordered. Throws InputError naming `pt` and the key.
std::optional<TemperatureSpan> temperatureFromJson(const QJsonObject &t, const json::Path &pt);
/// Throws InputError naming the file and JSON path of anything wrong.
CoefficientsFile coefficientsFromJson(const QJsonObject &o, const std::string &fileName);
CoefficientsFile readCoefficientsFile(const QString &fileName);
bool writeCoefficientsFile(const QString &fileName, const CoefficientsFile &c, QString &error);
/// The bytes writeCoefficientsFile() writes (a forced file's "forced" member first), without
/// its check of the model.
QByteArray coefficientsFileBytes(const CoefficientsFile &c);

} // namespace accelcal
