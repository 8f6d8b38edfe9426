#pragma once
/// \file uncertainty_table.h
/// The expanded uncertainty of core/calib/expanded_uncertainty.h (docs/physics.md §7) as a
/// translated table: U (k = 2) of the calibrated output at 1 g and over the session's range of
/// magnitudes, worst and RMS over the orientations, the budget (each source's share of u_c² at
/// 1 g) and, not part of U, one raw sample's noise; one column per output axis (x, y, z of the
/// fixture frame), in mg. With it the temperature of the rests the fit used, over which the
/// statement holds. The wizard's fit page shows it in a QTableWidget and the certificate prints
/// it, so both read the same (as `accelcal fit` prints describeExpandedUncertainty()).

#include "core/calib/expanded_uncertainty.h"
#include "core/io/samples.h"

#include <QLocale>
#include <QStringList>

#include <optional>
#include <vector>

namespace accelcal::ui {

struct UncertaintyTable
{
    bool valid = false;            ///< false: no U can be stated (the caption says why; no rows)
    QString caption;               ///< what U is and covers, k, mg; or why there is none
    QString notValid;              ///< the fit is not a valid calibration: why (empty when it is)
    QStringList header;            ///< quantity, x, y, z
    std::vector<QStringList> rows; ///< U and its budget, same columns as the header
    /// Not part of U, same columns: one raw sample's noise (1σ) and the U of a reading made
    /// from one raw sample (the certificate prints them under `rows`).
    std::vector<QStringList> readingRows;
    QString sampleNoise; ///< why those are not in U
    QString temperature; ///< restTemperatureText() of the rests
};

/// Numbers in `locale` (the certificate: the language's digits; the fit page: pageLocale()).
/// `rests`: fitTemperatureSpan() of the fit (none: not recorded).
UncertaintyTable uncertaintyTable(const ExpandedUncertainty &u,
                                  const std::optional<TemperatureSpan> &rests,
                                  const QLocale &locale);

/// "Temperature of the rests used: 24.9–25.3 °C (mean 25.1 °C); U holds over this range." or
/// "Temperature of the rests used: temperature not recorded (…)".
QString restTemperatureText(const std::optional<TemperatureSpan> &rests, const QLocale &locale);

/// U at 1 g, worst over the orientations, per axis in mg as the table prints it: for a summary.
QString worstAtOneG(const ExpandedUncertainty &u, int axis, const QLocale &locale);

} // namespace accelcal::ui
