#pragma once
/// \file session_json.h
/// The `accelcal-session` v1 manifest (docs/formats.md). Paths inside are relative to the
/// manifest's folder. Reading validates everything a fit relies on and names the JSON path of any
/// problem.

#include "core/io/samples_csv.h"
#include "core/model/session.h"

#include <QJsonObject>
#include <QString>

namespace accelcal {

constexpr int kSessionVersion = 1;
constexpr double kMinDistanceMm = 1.0;    ///< shorter slides are not a caliper reading
constexpr double kMaxDistanceMm = 2000.0; ///< longer than any bench rail

QJsonObject toJson(const SessionInfo &s);
/// Throws InputError (file name and JSON path in the message).
SessionInfo sessionFromJson(const QJsonObject &o, const std::string &fileName);
SessionInfo readSessionFile(const QString &fileName);
bool writeSessionFile(const QString &fileName, const SessionInfo &s, QString &error);

/// Checks the session's sensor against the device's identification kept in its recording
/// (`samplesName`, as the session names it): a nominal scale more than 1 % from the device's
/// counts per g, or another part, throws InputError naming sensor.nominal_scale or sensor.part.
void checkSessionAgainstDevice(const SessionInfo &s, const parse::DeviceIdentity &device,
                               const std::string &fileName, const std::string &samplesName);

/// Checks the trial windows against the recording: inside it, with enough samples. A window end
/// within one sample period outside the recording is clipped to it, with a note in `notes`.
/// Throws InputError naming the trial.
void validateTrialsAgainstSamples(SessionInfo &s, const SampleSeries &samples,
                                  const std::string &fileName,
                                  std::vector<Diagnosis> *notes = nullptr);

/// A manifest with its samples loaded and checked.
struct LoadedSession
{
    SessionInfo info;
    SampleSeries samples;
    QString folder; ///< the manifest's folder (paths resolve against it)
    std::vector<Diagnosis>
        notes; ///< non-fatal remarks from reading the samples (samples.*, session.*)
    QString resolve(const std::string &relative) const;
};

/// Reads the manifest and its samples file. Throws InputError.
LoadedSession loadSession(const QString &manifestPath);

} // namespace accelcal
