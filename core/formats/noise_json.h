#pragma once
/// \file noise_json.h
/// Reads the `accelcal-noise` v1 file that `accelcal noise --json` prints (white-noise density
/// and bias instability per axis) into a NoiseModel for the estimators. Strict: the noise must
/// be in raw units (a recording analysed without --coefficients), three finite numbers per
/// term, the density positive and the instability non-negative; every error names the file
/// and JSON path.

#include "core/calib/noise_model.h"

#include <QJsonObject>
#include <QString>

namespace accelcal {

/// Throws InputError ("file: path: what").
NoiseModel noiseModelFromJson(const QJsonObject &o, const std::string &fileName);
NoiseModel readNoiseModelFile(const QString &fileName);

} // namespace accelcal
