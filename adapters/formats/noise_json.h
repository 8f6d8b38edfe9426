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
/// The terms alone ({"units": "raw units", "white_noise_density", "bias_instability"}), as a
/// coefficients file records the noise model its fit used (fit.noise_model); `path` is where
/// that object sits, for messages. Throws InputError.
NoiseModel noiseTermsFromJson(const QJsonObject &o, const std::string &fileName,
                              const std::string &path);
NoiseModel readNoiseModelFile(const QString &fileName);

/// An `accelcal noise --json` file's terms and the sample period they were measured at
/// (`sample_period_s`, s, positive and finite), e.g. for a tool that needs the rate.
struct NoiseFile
{
    NoiseModel model;
    double samplePeriodS = 0.0;
};
/// Throws InputError ("file: path: what").
NoiseFile readNoiseFile(const QString &fileName);

} // namespace accelcal
