#pragma once
/// \file verification_csv.h
/// The verification table (paper Table 1, core/verify/noise_floor.h) as a CSV file, written by
/// `accelcal verify --csv` and the GUI's table page (Export table): docs/formats.md, "Verification
/// CSV". One row per comparison, named by its id (slide_vs_reference, mlp_vs_reference,
/// slide_vs_mlp) whatever the GUI's language; metrics in m/s² and (m/s²)²; an undefined value
/// (R of a constant axis) and the floor columns without a noise estimate are empty cells.

#include "core/verify/noise_floor.h"

#include <QString>

#include <vector>

namespace accelcal {

/// The file's text: the header line, then one line per row, each ending in '\n'.
QString verificationCsv(const std::vector<TableComparison> &rows);

/// Writes verificationCsv(rows) to `fileName` atomically (QSaveFile): the old file stays
/// whole if anything fails. False with `error` (the file and the reason).
bool writeVerificationCsv(const QString &fileName, const std::vector<TableComparison> &rows,
                          QString &error);

} // namespace accelcal
