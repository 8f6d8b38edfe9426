#pragma once
/// \file analysis_charts.h
/// QChart builders for the analysis pages (table verification, static calibration): training
/// loss per epoch, regression scatter, Allan deviation and a recording with its static
/// intervals. Same conventions as charts.h: the caller owns the chart, left-to-right layout in
/// every language, GUI thread only.

#include "core/calib/static_intervals.h"
#include "core/signal/allan.h"
#include "core/signal/segment.h"
#include "core/verify/metrics.h"

#include <QChart>
#include <QString>

#include <memory>
#include <vector>

namespace accelcal::ui {

/// Normalised MSE of one epoch on the training and validation subsets (NaN: subset empty).
struct LossPoint
{
    int epoch = 0;
    double train = 0.0;
    double validation = 0.0;
};

/// Training and validation loss (normalised MSE, log scale) against the epoch. Non-positive or
/// non-finite values are left out (a log axis cannot show them). At most `maxPoints` per curve
/// (every k-th epoch, the last always kept). An empty `points` gives an empty chart titled so.
std::unique_ptr<QChart> lossCurveChart(const std::vector<LossPoint> &points, int maxPoints = 2000);

/// Predicted against reference specific force (m/s²), one colour per axis, with the line y = x
/// and the pooled correlation `rOverall` in the title. Preconditions: same row count. At most
/// `maxPoints` points per axis (every k-th row).
std::unique_ptr<QChart> regressionScatterChart(const ForceSeries &predicted,
                                               const ForceSeries &reference, double rOverall,
                                               int maxPoints = 1500);

/// Overlapping Allan deviation per axis on log-log axes, with the −½ line of the white-noise
/// density N of axis x (σ = N/√τ) dashed. `units` names the deviation's units.
std::unique_ptr<QChart> allanDeviationChart(const AllanResult &allan, const QString &units);

/// The three raw axes against time (min/max-reduced to `maxPoints` per axis) with the static
/// intervals shaded, interval `selected` (or none if out of range) in a stronger colour.
std::unique_ptr<QChart> staticIntervalsChart(const SampleSeries &samples,
                                             const std::vector<StaticInterval> &intervals,
                                             int selected, int maxPoints = 1500);

/// One slide trial as the segmentation saw it: the acceleration along the rail,
/// a = k·(R·(E − μ))ₓ in m/s² (k m/s² per raw unit, R fixture → rail, μ the rest mean), against
/// time, with the rests, the motion as detected and the integration window shaded
/// (`seg` from segmentTrial on `series`; an unsegmented trial shows the trace alone).
std::unique_ptr<QChart> slideTrialChart(const SampleSeries &series, const Segmentation &seg,
                                        const Mat3 &R, double k, const QString &title,
                                        int maxPoints = 1200);

} // namespace accelcal::ui
