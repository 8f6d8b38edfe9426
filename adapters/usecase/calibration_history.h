#pragma once
/// \file calibration_history.h
/// The calibration store (docs/formats.md, "The calibration history"): every coefficients file
/// that `accelcal fit -o` or the wizard's export page writes is also copied, byte for byte, into
/// a folder per sensor id, so that `accelcal history` can list a sensor's calibrations and
/// compare the last two. Beside the copies each folder holds an index.json that is only a cache:
/// it is rebuilt from the files whenever it is missing, unreadable or out of date (a file added,
/// removed or changed in size), and on request (`accelcal history --rebuild`). Every write goes
/// through core/io/output_file.h (a temporary renamed over the target), so a failed write never
/// leaves a half-written copy or index. A file of the folder that cannot be read (not JSON, cut
/// short, larger than kMaxStoredFileBytes, another sensor's) is skipped with a note naming it,
/// never fatal.

#include "adapters/formats/coefficients_json.h"
#include "core/calib/calibration_change.h"
#include "core/calib/thermal.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace accelcal {

/// The largest file the store reads (a stored calibration or an index), bytes.
constexpr std::size_t kMaxStoredFileBytes = 16u << 20;

/// The store's folder: `explicitRoot` when not empty (`--store DIR`), else the environment
/// variable ACCELCAL_STORE when set and not empty, else
/// QStandardPaths::GenericDataLocation + "/accelcal/calibrations" (the same for the command line
/// and the GUI, whatever their application names).
QString calibrationStoreRoot(const QString &explicitRoot = {});

/// The name of a sensor's folder: the id with every character other than A–Z, a–z, 0–9, '.', '_'
/// and '-' replaced by '_', a leading '.' by '_' and cut to 64 characters; when that changed the
/// id, "-" and 8 hex digits of its SHA-256 follow, so that two ids never share a folder.
/// "MPU-1" → "MPU-1", "../x" → "_._x-…", "" → "-…".
QString sensorFolderName(const QString &sensorId);

/// One stored calibration, as the index lists it.
struct CalibrationEntry
{
    QString file;     ///< the stored file's name in the sensor's folder
    qint64 bytes = 0; ///< its size, bytes (the index is out of date when it differs)
    QString createdUtc;
    std::optional<TemperatureSpan> temperature; ///< of the rests the fit used, °C
    std::optional<double> fixturePrecisionDeg;  ///< fit.fixture_precision_deg
    std::optional<WorstUncertainty> worstU;     ///< U at 1 g, mg, with its k
    bool forced = false;                        ///< exported with --force
    QString method;                             ///< fit.method, e.g. "slide+static"
    QString source; ///< where it was exported; empty when not known (see docs/formats.md)
};

/// A sensor's folder, read.
struct CalibrationHistory
{
    QString sensorId;
    QString folder;                        ///< absolute path of the sensor's folder
    std::vector<CalibrationEntry> entries; ///< oldest first (created_utc, then file name)
    /// Files skipped (one each: "PATH: what is wrong (skipped)") and what happened to the index.
    std::vector<std::string> notes;
    bool indexRebuilt = false; ///< the index was (re)made from the files on this read
    QString path(const CalibrationEntry &e) const;
};

/// The history of `sensorId` in the store at `root`; none when the store has no folder for it.
/// `rebuild`: remake the index from every file even when it looks up to date.
std::optional<CalibrationHistory>
readCalibrationHistory(const QString &root, const QString &sensorId, bool rebuild = false);

/// The sensor ids the store at `root` holds calibrations of, sorted.
QStringList storedSensorIds(const QString &root);

/// What adding a calibration to the store did.
struct HistoryAddition
{
    bool ok = false;
    QString error; ///< when !ok: why it was not kept (the export itself is not affected)
    QString sensorId;
    QString storedPath;             ///< the copy in the store
    int count = 0;                  ///< calibrations of the sensor the store holds now
    bool alreadyKept = false;       ///< the same bytes were in the store already
    std::vector<std::string> notes; ///< what readCalibrationHistory() noted on the way
    /// "kept in the calibration history of SENSOR (N calibrations): PATH".
    QString note() const;
};

/// Copies the coefficients file `c`, as writeCoefficientsFile() wrote it to `exportedTo`, into
/// the store at calibrationStoreRoot(`root`) and updates the sensor's index. The one function
/// `accelcal fit -o` and the wizard's export page call after a successful export; a failure is
/// theirs to report as a warning.
HistoryAddition addToCalibrationHistory(const CoefficientsFile &c, const QString &exportedTo,
                                        const QString &root = {});

/// An index entry as JSON (the keys of docs/formats.md, "The calibration history").
QJsonObject calibrationEntryJson(const CalibrationEntry &e);

/// What a comparison needs of the coefficients file `fileName` (readCoefficientsFile(): a forced
/// file is read, and marked), named `shownName` in messages. Throws InputError naming the file
/// and JSON path of anything wrong.
CalibrationRecord readCalibrationRecord(const QString &fileName, const QString &shownName);

/// What a comparison needs of the coefficients `c` (a file not yet written, or read), named
/// `shownName` in messages. Throws InputError when its datasheet figures cannot be read.
CalibrationRecord calibrationRecordOf(const CoefficientsFile &c, const QString &shownName);

/// A calibration set against the sensor's previous one in the store: what the wizard's fit page
/// shows before the export (and `history` shows for the last two).
struct PreviousComparison
{
    CalibrationEntry previous;               ///< the store's latest other calibration of the sensor
    QString previousPath;                    ///< its file in the store
    std::optional<CalibrationChange> change; ///< none: `why` says why they cannot be compared
    std::string why;
    CalibrationRecord a, b; ///< the previous and the current, as compared
};

/// `c` against the latest calibration of its sensor in the store at calibrationStoreRoot(`root`)
/// that is not `c` itself (same created_utc). None when the store holds no other calibration of
/// the sensor. Never throws: an unreadable previous file is a `why`.
std::optional<PreviousComparison> compareWithPrevious(const CoefficientsFile &c,
                                                      const QString &root = {});

/// A comparison as JSON (`accelcal compare --json`, the "change" of `accelcal history --json`):
/// {"a", "b": {"file", "forced"}, "sigma", "figures": [{"figure", "key", "axis", "unit", "a",
/// "sigma_a", "b", "sigma_b", "change", "sigma", "z", "verdict", "verdict_text"}],
/// "nonlinearity_compared", "worst_u_1g", "counts"}; z is null when σ is 0.
QJsonObject calibrationChangeJson(const CalibrationChange &c, const CalibrationRecord &a,
                                  const CalibrationRecord &b);

} // namespace accelcal
