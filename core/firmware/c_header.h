#pragma once
/// \file c_header.h
/// A C header that applies a calibration on a microcontroller: the coefficients of docs/physics.md
/// §1 in raw units (T, A, S as 3×3 row-major, E12 = [ExEy, EyEz, EzEx], E2 = [Ex², Ey², Ez²], b)
/// and a `static inline` function computing f = T·E + A·E12 + S·E2 + b (m/s², fixture frame). The
/// header is C99, has no includes, and works with float instead of double when the user defines
/// `<PREFIX>_REAL` before including it.

#include "core/calib/thermal.h"
#include "core/model/sensor_model.h"

#include <string>

namespace accelcal {

struct CHeaderInfo
{
    std::string prefix = "accelcal"; ///< C identifier prefix of every name in the header
    std::string sensorId;
    std::string units;      ///< raw units, e.g. "counts"
    std::string createdUtc; ///< of the calibration
    std::string software;   ///< "accelcal 0.1.0"
    std::string source;     ///< the coefficients file's name
    /// Non-empty: the coefficients are not a valid calibration (exported with --force); this
    /// text (forcedBanner) is then the header's first line, as a comment, and
    /// <PREFIX>_CALIBRATION_NOT_VALID is 1 (else 0), so firmware can static-assert on it.
    std::string notValid;
    /// The range (°C) the calibration holds over: <PREFIX>_TEMP_MIN_C / _MAX_C / _MARGIN_C and
    /// <prefix>_temperature_ok(temp_c), which firmware uses to flag readings outside it.
    std::optional<TemperatureSpan> validRange;
    double marginC = kTemperatureMarginC;
    /// The thermal model (docs/physics.md §9): <prefix>_apply then takes the sensor temperature
    /// (°C) as its second argument and compensates, clamped to the fitted range; <PREFIX>_THERMAL
    /// is 1 (else 0).
    std::optional<ThermalModel> thermal;
};

/// True if `s` can prefix C identifiers: [A-Za-z][A-Za-z0-9_]*, at most 40 characters, no
/// leading underscore (reserved names).
bool isCPrefix(const std::string &s);

/// The header text. Preconditions: isCPrefix(info.prefix); all coefficients finite.
/// Numbers are written with 17 significant digits, so a double round-trips exactly. For a
/// Linear model A and S are left out (they are zero) and the function does 12 multiply-adds.
/// Free text (sensor id, file name) goes into a comment with anything that could end it or
/// break a line replaced. With a thermal model the function is
/// `<prefix>_apply(const REAL e[3], REAL temp_c, REAL f[3])`.
std::string cHeader(const SensorModel &model, const CHeaderInfo &info);

} // namespace accelcal
