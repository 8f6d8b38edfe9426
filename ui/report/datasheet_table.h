#pragma once
/// \file datasheet_table.h
/// The datasheet figures of core/calib/datasheet_figures.h (docs/physics.md §6) as a translated
/// table: one row per figure, one column per sensor axis, and the datasheet limit; the wizard's
/// fit page shows it in a QTableWidget and the certificate prints it, so both read the same.

#include "core/calib/datasheet_figures.h"

#include <QLocale>
#include <QStringList>

#include <array>

#include <vector>

namespace accelcal::ui {

struct DatasheetTable
{
    QString caption;                          ///< what the figures are, and whose limits
    QStringList header;                       ///< figure, x, y, z, datasheet limit
    std::vector<QStringList> rows;            ///< same columns as the header
    std::vector<std::array<bool, 3>> outside; ///< per row and axis: outside the datasheet limit
    QString nonOrthogonality;                 ///< one line: xy, yz, zx
    QStringList notes;       ///< what is outside its limit, then the advice; or why
                             ///< there are no limits / no figures
    bool anyOutside = false; ///< some figure is outside its datasheet limit
};

/// Numbers in `locale` (the certificate: the language's digits; the fit page: pageLocale()).
DatasheetTable datasheetTable(const DatasheetFigures &d, const QLocale &locale);

} // namespace accelcal::ui
