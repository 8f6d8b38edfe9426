#pragma once
/// \file mlp_json.h
/// The `accelcal-mlp` v1 file: architecture, mapminmax normalisation and weights of the MLP
/// calibration model (docs/physics.md §3), versioned like accelcal-coefficients. Layout:
///
///     {"format": "accelcal-mlp", "version": 1,
///      "sensor": {"id": "...", "units": "counts"},
///      "input": "raw sensor output, device units",
///      "output": "specific force, fixture frame, m/s^2",
///      "architecture": {"inputs": 3, "hidden": [50, 50], "outputs": 3,
///                       "hidden_activation": "tansig", "output_activation": "linear"},
///      "normalization": {"method": "mapminmax", "range": [-1, 1],
///                        "input_min": [..], "input_max": [..],
///                        "output_min": [..], "output_max": [..]},
///      "layers": [{"W": [[..], ..], "b": [..]}, ...],   // input side first; W is units × inputs
///      "training": {...},                               // how it was trained (passed through)
///      "created_utc": "...", "software": "accelcal 0.1.0"}
///
/// Readers refuse an unknown format, a newer version, shapes that do not chain, non-finite
/// numbers and min > max, naming the JSON path.

#include "core/nn/mlp.h"

#include <QJsonObject>
#include <QString>

#include <string>
#include <vector>

namespace accelcal {

struct MlpFile
{
    QString sensorId;
    QString units;
    nn::Mlp net;
    QJsonObject training; ///< trainer, seed, epochs, stop reason, per-split MSE and R, ...
    QString createdUtc;
    QString software;
};

constexpr int kMlpVersion = 1;

QJsonObject toJson(const MlpFile &f);
/// Throws InputError naming the file and JSON path of anything wrong.
MlpFile mlpFromJson(const QJsonObject &o, const std::string &fileName);
MlpFile readMlpFile(const QString &fileName);
/// Refuses (false, `error` set) non-finite weights or normalisation.
bool writeMlpFile(const QString &fileName, const MlpFile &f, QString &error);

/// Hidden layer sizes as the user types them ("50,50"): 1 to 8 layers of 1 to 1000 units.
/// The one rule of `train-nn --hidden` and the GUI's training form.
bool parseHiddenLayers(const QString &text, std::vector<int> &hidden);

} // namespace accelcal
