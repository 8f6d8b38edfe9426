#pragma once
/// \file metrics.h
/// Per-axis agreement between two specific-force series (docs/physics.md §3, paper Table 1 and Fig.
/// 6): MSE, RMS and maximum absolute error in (m/s²)² / m/s², the Pearson correlation R per axis,
/// and the overall R over all three outputs pooled (how the paper's R = 0.979 is computed:
/// one regression of every output value against its target).

#include <Eigen/Core>

namespace accelcal {

using ForceSeries = Eigen::Matrix<double, Eigen::Dynamic, 3>; ///< one sample per row, m/s²

struct ComparisonMetrics
{
    Eigen::Vector3d mse = Eigen::Vector3d::Zero();      ///< mean (a − b)², (m/s²)²
    Eigen::Vector3d rms = Eigen::Vector3d::Zero();      ///< √mse, m/s²
    Eigen::Vector3d maxError = Eigen::Vector3d::Zero(); ///< max |a − b|, m/s²
    Eigen::Vector3d r = Eigen::Vector3d::Zero();        ///< Pearson R per axis
    double rOverall = 0.0;                              ///< R of all outputs pooled
    Eigen::Index samples = 0;
};

/// Compares `a` (e.g. calibrated output) with `b` (e.g. table reference), row by row.
/// Preconditions: same number of rows, ≥ 1 row, all finite. R is NaN where either series has no
/// variance (a constant axis carries no correlation; it is not 0 or 1) or with one sample.
ComparisonMetrics compareSeries(const Eigen::Ref<const ForceSeries> &a,
                                const Eigen::Ref<const ForceSeries> &b);

/// Pearson correlation of two equally long vectors; NaN if either has zero variance.
double pearson(const Eigen::Ref<const Eigen::VectorXd> &x,
               const Eigen::Ref<const Eigen::VectorXd> &y);

} // namespace accelcal
