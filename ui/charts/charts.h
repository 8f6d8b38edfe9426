#pragma once
/// \file charts.h
/// QChart builders shared by the GUI and the PDF certificate. Each returns a chart the caller
/// owns (put it in a QChartView, or renderChart() it). Charts keep a left-to-right layout in a
/// right-to-left UI: time and trial order read the same in every language.
/// Threading: GUI thread only (QChart is a QGraphicsWidget).

#include "core/calib/estimator.h"

#include <QChart>
#include <QString>

#include <memory>
#include <vector>

class QChartView;
class QPainter;

namespace accelcal::ui {

/// One bar of the residual chart: a used trial's normalised residual √(χ²/rows).
struct TrialResidualBar
{
    QString id;
    bool slide = true;
    bool flagged = false;
    double normalised = 0.0;
};

/// A new chart with the look every AccelCal chart shares: the title, left-to-right even in a
/// right-to-left language (axes and curves read the same way), no animation, square corners, no
/// margins, the legend below.
std::unique_ptr<QChart> styledChart(const QString &title);

/// Axis and series labels in the GUI's locale (Persian digits in Persian): QChart formats them
/// with the C locale unless told (QChart::localizeNumbers). styledChart() does it; a chart
/// built without it calls this.
void localizeNumbers(QChart &chart);

/// Shows `chart` in `view` and deletes the chart shown before (QChartView::setChart only
/// releases it).
void replaceChart(QChartView *view, std::unique_ptr<QChart> chart);

/// "x", "y", "z" for axis 0, 1, 2.
QString axisLetter(int axis);

/// The bars of a fit: every used trial, in the fit's order (rejected trials have no residual).
std::vector<TrialResidualBar> trialResidualBars(const FitResult &fit);

/// Bars of the normalised residual per trial, coloured by kind (slide, static, flagged) with the
/// flag threshold as a dashed line. An empty `bars` gives an empty chart titled so.
std::unique_ptr<QChart> trialResidualChart(const std::vector<TrialResidualBar> &bars,
                                           double flagThreshold);

/// One curve of an overlay: a name and one value (m/s²) per time of the overlay.
struct OverlayCurve
{
    QString name;
    std::vector<double> values;
};

/// Specific force of one axis (0 x, 1 y, 2 z; m/s², fixture frame) against time (s) for the
/// verification run: the table reference and the calibrated outputs. Preconditions: every
/// curve has t.size() values, t increasing. Long series are reduced to at most `maxPoints`
/// per curve by keeping each bucket's minimum and maximum, so peaks survive.
std::unique_ptr<QChart> verificationOverlayChart(int axis, const std::vector<double> &t,
                                                 const std::vector<OverlayCurve> &curves,
                                                 int maxPoints = 1200);

/// Indices kept by the min/max reduction of `values` to at most `maxPoints` (≥ 4), in order.
std::vector<std::size_t> minMaxDecimation(const std::vector<double> &values, int maxPoints);

/// Draws `chart` laid out at `logicalSize` (pixels at 96 dpi: sets fonts and line widths)
/// scaled into `target` of `painter` (vector output on a QPdfWriter).
void renderChart(QChart &chart, QPainter &painter, const QRectF &target, const QSizeF &logicalSize);

} // namespace accelcal::ui
