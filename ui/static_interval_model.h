#pragma once
/// \file static_interval_model.h
/// The static page's interval table as a Qt model: one row per static interval (index, edges
/// and duration in s, samples, pose mean in raw units, and the fit's residual in m/s² when the
/// page has fitted these intervals). The page owns the intervals and hands the model a copy
/// after every edit (a recording has tens of them); a QTableView shows it and reports the
/// selection, so the page needs no guard flags against its own updates.

#include "core/calib/static_intervals.h"

#include <QAbstractTableModel>

#include <vector>

namespace accelcal::ui {

class StaticIntervalModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column {
        Index,
        Begin,
        End,
        Duration,
        Samples,
        MeanX,
        MeanY,
        MeanZ,
        Temperature, ///< mean sensor temperature, °C (— when not recorded)
        Residual,
        Columns
    };

    explicit StaticIntervalModel(QObject *parent = nullptr);

    /// Shows `intervals`; `residuals` (m/s², one per interval, or empty) fill the last column.
    void setIntervals(std::vector<StaticInterval> intervals, std::vector<double> residuals);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    std::vector<StaticInterval> m_intervals;
    std::vector<double> m_residuals;
};

} // namespace accelcal::ui
