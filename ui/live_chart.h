#pragma once
/// \file live_chart.h
/// The live monitor: three traces (x, y, z) on device time, from the decimated history (min/max
/// per pixel column: the cost of a frame does not grow with the history). Qt Charts draws the
/// axes, grid and legend; the traces are one polyline per axis in an item of the chart's own
/// (Renderer::Polyline), refreshed on a 20 Hz timer. Handing the points to
/// QLineSeries::replace() instead (Renderer::QtChartsSeries, the earlier path and the
/// benchmark's baseline) costs about 10 times as much: Qt Charts strokes every series point
/// for its mouse shape, several atan2 per point. Window length, pause (the acquisition and the
/// recording go on), Y auto/fixed, raw or calibrated view (m/s² or g) when a model is loaded,
/// per-axis statistics of the visible window, a stillness indicator, and save-as-PNG. GUI thread
/// only.

#include "core/io/samples.h"
#include "core/signal/sample_history.h"

#include <QElapsedTimer>
#include <QList>
#include <QPointF>
#include <QTimer>
#include <QWidget>

#include <optional>

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QToolButton;

namespace accelcal::ui {

class Acquisition;

class LiveChart : public QWidget
{
    Q_OBJECT
public:
    enum class View { Raw, MetresPerSecond2, G };
    enum class Renderer { Polyline, QtChartsSeries };

    explicit LiveChart(QWidget *parent = nullptr);

    /// The history to draw (not owned) and, optionally, the acquisition for the stillness lamp.
    void setHistory(const SampleHistory *history);
    void setAcquisition(const Acquisition *acquisition);

    void setWindowSeconds(double seconds);
    double windowSeconds() const;
    void setPaused(bool paused);
    bool isPaused() const;
    /// Fixed Y range in the current view's units; autoscale when `fixed` is false.
    void setYRange(bool fixed, double lo, double hi);
    void setView(View view);
    View view() const { return m_view; }
    /// Call when the history's model changed (enables the calibrated views). `range`: the
    /// temperatures (°C) the calibration holds over (coefficients_json.h validRange()); the
    /// temperature label warns while the sensor is more than kTemperatureMarginC outside it.
    void modelChanged(const std::optional<TemperatureSpan> &range = std::nullopt);
    /// The text of the temperature label (for tests).
    QString temperatureText() const;

    /// Redraws from the history now (the timer calls this every 50 ms while visible and new
    /// samples have arrived).
    void refresh();
    /// Draws `raw` points per trace directly, bypassing decimation: the benchmark baseline.
    void drawRawForBenchmark(const QList<QPointF> points[3]);
    /// How the traces are drawn (default Polyline).
    void setRenderer(Renderer renderer);
    Renderer renderer() const { return m_renderer; }
    /// Points drawn in the last refresh, over all three traces.
    int lastPointCount() const { return m_lastPoints; }
    /// Per-axis statistics of the visible window in the view's units (as last shown).
    const RangeStats &lastStats(int axis) const { return m_stats[axis]; }

    bool savePng(const QString &fileName);
    QChartView *chartView() const { return m_view3; }

private:
    /// How the monitor paints for `renderer`: opaque view and page and a cached background for
    /// the polylines; the earlier painting for the baseline.
    void usePaintingOf(Renderer renderer);
    void buildControls();
    void updateStats(std::size_t i0, std::size_t i1);
    void updateStillness();
    double viewScale() const;
    int columns() const;
    void savePngInteractive();

    const SampleHistory *m_history = nullptr;
    const Acquisition *m_acq = nullptr;
    View m_view = View::Raw;
    QChart *m_chart = nullptr;
    QChartView *m_view3 = nullptr;
    QLineSeries *m_series[3] = {};
    class TraceItem *m_traces = nullptr;
    Renderer m_renderer = Renderer::Polyline;
    QValueAxis *m_axisX = nullptr;
    QValueAxis *m_axisY = nullptr;
    QDoubleSpinBox *m_window = nullptr;
    QToolButton *m_pause = nullptr;
    QCheckBox *m_fixedY = nullptr;
    QDoubleSpinBox *m_yMin = nullptr;
    QDoubleSpinBox *m_yMax = nullptr;
    QComboBox *m_viewBox = nullptr;
    QPushButton *m_save = nullptr;
    QLabel *m_statCells[3][4] = {}; ///< per axis: mean, σ, min, max
    QLabel *m_still = nullptr;
    QLabel *m_newest = nullptr;      ///< the device time of the newest sample (x = 0)
    QLabel *m_temperature = nullptr; ///< the newest sample's temperature, and the range warning
    std::optional<TemperatureSpan> m_validRange;
    QTimer m_timer;
    std::vector<ChartPoint> m_scratch;
    QList<QPointF> m_points;
    RangeStats m_stats[3];
    int m_lastPoints = 0;
    double m_drawnT = -1e300; ///< device time of the newest sample drawn
    int m_stillState = -1;
    QElapsedTimer m_statsClock;
};

} // namespace accelcal::ui
