#include "ui/static_interval_model.h"

#include "ui/number_text.h"

#include <QLocale>

#include <cmath>

namespace accelcal::ui {

StaticIntervalModel::StaticIntervalModel(QObject *parent) : QAbstractTableModel(parent) {}

void StaticIntervalModel::setIntervals(std::vector<StaticInterval> intervals,
                                       std::vector<double> residuals)
{
    beginResetModel();
    m_intervals = std::move(intervals);
    m_residuals = std::move(residuals);
    endResetModel();
}

int StaticIntervalModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_intervals.size());
}

int StaticIntervalModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : Columns;
}

QVariant StaticIntervalModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    if (role == Qt::TextAlignmentRole)
        return index.column() == Index ? QVariant() : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole)
        return {};
    const auto k = static_cast<std::size_t>(index.row());
    const StaticInterval &iv = m_intervals[k];
    const QLocale locale;
    switch (index.column()) {
    case Index:
        return iv.initialRest ? tr("%1 (rest)").arg(k) : pageLocale().toString(qulonglong(k));
    case Begin:
        return locale.toString(iv.tBegin, 'f', 3);
    case End:
        return locale.toString(iv.tEnd, 'f', 3);
    case Duration:
        return locale.toString(iv.duration(), 'f', 2);
    case Samples:
        return pageLocale().toString(qulonglong(iv.count()));
    case MeanX:
    case MeanY:
    case MeanZ:
        return localNumber(iv.mean(index.column() - MeanX), 'g', 8);
    case Temperature:
        return std::isfinite(iv.meanTempC) ? locale.toString(iv.meanTempC, 'f', 1)
                                           : QStringLiteral("—");
    case Residual:
        return k < m_residuals.size() ? localNumber(m_residuals[k], 'g', 3) : QString();
    default:
        return {};
    }
}

QVariant StaticIntervalModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Index:
        return tr("#");
    case Begin:
        return tr("Begin (s)");
    case End:
        return tr("End (s)");
    case Duration:
        return tr("Duration (s)");
    case Samples:
        return tr("Samples");
    case MeanX:
        return tr("Mean x");
    case MeanY:
        return tr("Mean y");
    case MeanZ:
        return tr("Mean z");
    case Temperature:
        return tr("Temperature (°C)");
    case Residual:
        return tr("Residual (m/s²)");
    default:
        return {};
    }
}

} // namespace accelcal::ui
