#include "ui/live_chart.h"

#include "core/calib/thermal.h"

#include "core/model/constants.h"
#include "core/signal/trial_sequencer.h"

#include "ui/acquisition.h"
#include "ui/charts/charts.h"
#include "ui/number_text.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGraphicsItem>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPainter>
#include <QPushButton>
#include <QStandardItemModel>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace accelcal::ui {

namespace {
const char *const kAxisNames[3] = {"x", "y", "z"};
/// 20 frames a second: smooth to the eye, and two thirds of the cost of 30 (docs/guide.md, the live
/// monitor in "The application in detail"); the baseline path redraws at the 30 it had.
constexpr int kFrameMs = 50;
constexpr int kBaselineFrameMs = 33;
const QColor kAxisColors[3] = {QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                               QColor(0x1f, 0x77, 0xb4)};
struct NiceRange
{
    double lo, hi;
    int ticks;
};

/// [lo, hi] widened to multiples of a step of 1, 2 or 5 × 10ⁿ that gives about `ticks` ticks.
NiceRange niceRange(double lo, double hi, int ticks)
{
    if (!(hi > lo))
        hi = lo + 1.0;
    const double raw = (hi - lo) / std::max(1, ticks - 1);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = 10.0 * mag;
    for (double m : {1.0, 2.0, 5.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    const double a = std::floor(lo / step) * step, b = std::ceil(hi / step) * step;
    return {a, b, static_cast<int>(std::lround((b - a) / step)) + 1};
}

void setRangeIfChanged(QValueAxis *axis, double lo, double hi)
{
    if (axis->min() != lo || axis->max() != hi)
        axis->setRange(lo, hi);
}

} // namespace

/// The three traces as polylines over the chart's plot area, in the axes' coordinates: cosmetic
/// pens of width 1, clipped to the plot area, no shape for the mouse (the live chart has no
/// point to pick). The legend keeps the (empty) series' markers in the same colours.
class TraceItem : public QGraphicsItem
{
public:
    TraceItem(QChart *chart, QValueAxis *x, QValueAxis *y)
        : QGraphicsItem(chart), m_chart(chart), m_x(x), m_y(y)
    {
        setZValue(100.0); // above the grid and the series
    }

    void setPoints(int k, const QList<QPointF> &points)
    {
        m_points[k] = points;
        update();
    }
    void clear()
    {
        for (QList<QPointF> &p : m_points)
            p.clear();
        update();
    }
    void plotAreaChanged()
    {
        prepareGeometryChange();
        m_rect = m_chart->plotArea();
    }

    QRectF boundingRect() const override { return m_rect; }

    void paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) override
    {
        const double x0 = m_x->min(), x1 = m_x->max(), y0 = m_y->min(), y1 = m_y->max();
        if (!(x1 > x0) || !(y1 > y0) || m_rect.isEmpty())
            return;
        const double sx = m_rect.width() / (x1 - x0), sy = m_rect.height() / (y1 - y0);
        painter->setClipRect(m_rect);
        for (int k = 0; k < 3; ++k) {
            // In pixels, without the points that draw nothing: repeats, and the middle of a
            // horizontal or vertical run (a quiet trace is mostly such runs).
            const QList<QPointF> &pts = m_points[k];
            m_pixels.clear();
            for (const QPointF &p : pts) {
                const QPoint q(qRound(m_rect.left() + (p.x() - x0) * sx),
                               qRound(m_rect.bottom() - (p.y() - y0) * sy));
                const qsizetype n = m_pixels.size();
                if (n > 0 && m_pixels[n - 1] == q)
                    continue;
                if (n > 1 &&
                    ((m_pixels[n - 2].y() == m_pixels[n - 1].y() && m_pixels[n - 1].y() == q.y()) ||
                     (m_pixels[n - 2].x() == m_pixels[n - 1].x() && m_pixels[n - 1].x() == q.x() &&
                      (m_pixels[n - 1].y() - m_pixels[n - 2].y()) * (q.y() - m_pixels[n - 1].y()) >
                          0)))
                    m_pixels[n - 1] = q; // extends the run
                else
                    m_pixels.append(q);
            }
            QPen pen(kAxisColors[k], 0.0); // cosmetic: one pixel at any scale
            painter->setPen(pen);
            painter->drawPolyline(m_pixels.constData(), static_cast<int>(m_pixels.size()));
        }
    }

private:
    QChart *m_chart;
    QValueAxis *m_x;
    QValueAxis *m_y;
    QRectF m_rect;
    QList<QPointF> m_points[3];
    QList<QPoint> m_pixels;
};

LiveChart::LiveChart(QWidget *parent) : QWidget(parent)
{
    m_chart = new QChart;
    localizeNumbers(*m_chart);
    m_chart->legend()->setAlignment(Qt::AlignTop);
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_axisX = new QValueAxis;
    m_axisX->setTitleText(tr("s before the newest sample"));
    m_axisX->setLabelFormat(QStringLiteral("%.1f"));
    m_axisY = new QValueAxis;
    m_axisY->setLabelFormat(QStringLiteral("%.6g"));
    m_chart->addAxis(m_axisX, Qt::AlignBottom);
    m_chart->addAxis(m_axisY, Qt::AlignLeft);
    for (int k = 0; k < 3; ++k) {
        m_series[k] = new QLineSeries;
        m_series[k]->setName(QString::fromLatin1(kAxisNames[k]));
        m_series[k]->setPen(QPen(kAxisColors[k], 1.0));
        m_series[k]->setUseOpenGL(false); // OpenGL crashes offscreen and on many VMs
        m_chart->addSeries(m_series[k]);
        m_series[k]->attachAxis(m_axisX);
        m_series[k]->attachAxis(m_axisY);
    }
    m_traces = new TraceItem(m_chart, m_axisX, m_axisY);
    connect(m_chart, &QChart::plotAreaChanged, this, [this] { m_traces->plotAreaChanged(); });
    m_view3 = new QChartView(m_chart);
    m_view3->setRenderHint(QPainter::Antialiasing, false);
    // The chart's own background is a rounded rectangle, filled as a path on every frame; the
    // view's background in the theme's colour looks the same and is a plain fill.
    m_view3->setBackgroundBrush(m_chart->backgroundBrush());
    m_chart->setBackgroundVisible(false);
    usePaintingOf(m_renderer);
    m_view3->setMinimumSize(480, 260);
    m_view3->setToolTip(tr("Live sensor output; the newest sample is at the right edge"));
    buildControls();
    m_timer.setInterval(kFrameMs);
    connect(&m_timer, &QTimer::timeout, this, [this] {
        // Nothing new since the last frame (disconnected, or a slow source): nothing to draw.
        if (isVisible() && m_history && m_history->lastT() != m_drawnT)
            refresh();
        else
            updateStillness();
    });
    m_timer.start();
    setView(View::Raw);
}

void LiveChart::buildControls()
{
    auto *bar = new QHBoxLayout;
    m_window = new QDoubleSpinBox;
    m_window->setRange(0.5, 3600.0);
    m_window->setDecimals(1);
    m_window->setValue(10.0);
    m_window->setSuffix(tr(" s"));
    m_window->setToolTip(tr("Length of the time window shown"));
    m_pause = new QToolButton;
    m_pause->setText(tr("&Pause"));
    m_pause->setCheckable(true);
    m_pause->setToolTip(tr("Freeze the view; acquisition and recording go on"));
    m_fixedY = new QCheckBox(tr("Fixed &Y"));
    m_fixedY->setToolTip(tr("Use a fixed Y range instead of autoscaling"));
    m_yMin = new QDoubleSpinBox;
    m_yMax = new QDoubleSpinBox;
    for (QDoubleSpinBox *b : {m_yMin, m_yMax}) {
        b->setRange(-1e9, 1e9);
        b->setDecimals(3);
        b->setEnabled(false);
    }
    m_yMin->setToolTip(tr("Lower end of the fixed Y range"));
    m_yMax->setToolTip(tr("Upper end of the fixed Y range"));
    m_yMin->setValue(-20000);
    m_yMax->setValue(20000);
    m_viewBox = new QComboBox;
    m_viewBox->addItem(tr("Raw output"));
    m_viewBox->addItem(tr("Calibrated, m/s²"));
    m_viewBox->addItem(tr("Calibrated, g"));
    m_viewBox->setToolTip(tr("Raw sensor output, or calibrated specific force when "
                             "coefficients are loaded"));
    m_save = new QPushButton(tr("Save &PNG…"));
    m_save->setToolTip(tr("Save the current view as a PNG image"));
    m_still = new QLabel;
    m_still->setMinimumWidth(150);
    m_still->setAlignment(Qt::AlignCenter);
    m_still->setToolTip(tr("Rest detected from the data (windowed variance against the rest "
                           "noise)"));
    auto *windowLabel = new QLabel(tr("&Window"));
    windowLabel->setBuddy(m_window);
    bar->addWidget(windowLabel);
    bar->addWidget(m_window);
    bar->addWidget(m_pause);
    bar->addWidget(m_fixedY);
    bar->addWidget(m_yMin);
    bar->addWidget(m_yMax);
    bar->addWidget(m_viewBox);
    bar->addStretch();
    bar->addWidget(m_still);
    bar->addWidget(m_save);

    // Statistics of the visible window: one row per axis, one column per quantity.
    auto *stats = new QGridLayout;
    const QStringList heads{tr("axis"), tr("mean"), tr("σ"), tr("min"), tr("max")};
    for (int c = 0; c < heads.size(); ++c) {
        auto *h = new QLabel(QStringLiteral("<b>%1</b>").arg(heads[c]));
        h->setAlignment(c == 0 ? Qt::AlignLeft : Qt::AlignRight);
        stats->addWidget(h, 0, c);
    }
    for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 5; ++c) {
            auto *l = new QLabel(c == 0 ? QString::fromLatin1(kAxisNames[k]) : QString());
            l->setStyleSheet(QStringLiteral("color: %1;").arg(kAxisColors[k].name()));
            l->setAlignment(c == 0 ? Qt::AlignLeft : Qt::AlignRight);
            l->setTextInteractionFlags(Qt::TextSelectableByMouse);
            l->setToolTip(tr("Statistics of the visible window"));
            stats->addWidget(l, k + 1, c);
            if (c > 0)
                m_statCells[k][c - 1] = l;
        }
    m_newest = new QLabel;
    m_newest->setToolTip(tr("The x axis counts back from the newest sample"));
    stats->addWidget(m_newest, 0, 6, Qt::AlignRight);
    m_temperature = new QLabel;
    m_temperature->setToolTip(tr("The sensor's temperature as it reports it, and whether the "
                                 "loaded calibration holds there"));
    stats->addWidget(m_temperature, 1, 6, Qt::AlignRight);
    stats->setColumnStretch(5, 1);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(bar);
    layout->addWidget(m_view3, 1);
    layout->addLayout(stats);

    connect(m_window, &QDoubleSpinBox::valueChanged, this, [this] { refresh(); });
    connect(m_pause, &QToolButton::toggled, this, [this](bool on) {
        m_pause->setText(on ? tr("&Resume") : tr("&Pause"));
        refresh();
    });
    connect(m_fixedY, &QCheckBox::toggled, this, [this](bool on) {
        m_yMin->setEnabled(on);
        m_yMax->setEnabled(on);
        refresh();
    });
    connect(m_viewBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { setView(static_cast<View>(i)); });
    connect(m_save, &QPushButton::clicked, this, &LiveChart::savePngInteractive);
}

void LiveChart::setHistory(const SampleHistory *history)
{
    m_history = history;
    modelChanged();
}

void LiveChart::setAcquisition(const Acquisition *acquisition)
{
    m_acq = acquisition;
}

void LiveChart::setWindowSeconds(double seconds)
{
    m_window->setValue(seconds);
}

double LiveChart::windowSeconds() const
{
    return m_window->value();
}

void LiveChart::setPaused(bool paused)
{
    m_pause->setChecked(paused);
}

bool LiveChart::isPaused() const
{
    return m_pause->isChecked();
}

void LiveChart::setYRange(bool fixed, double lo, double hi)
{
    m_yMin->setValue(lo);
    m_yMax->setValue(hi);
    m_fixedY->setChecked(fixed);
}

QString LiveChart::temperatureText() const
{
    return m_temperature->text();
}

void LiveChart::modelChanged(const std::optional<TemperatureSpan> &range)
{
    const bool model = m_history && m_history->hasModel();
    m_validRange = model ? range : std::nullopt;
    if (auto *items = qobject_cast<QStandardItemModel *>(m_viewBox->model()))
        for (int i = 1; i < 3; ++i)
            items->item(i)->setEnabled(model);
    if (!model && m_view != View::Raw)
        setView(View::Raw);
}

void LiveChart::setView(View view)
{
    if (view != View::Raw && !(m_history && m_history->hasModel()))
        view = View::Raw;
    m_view = view;
    if (m_viewBox->currentIndex() != static_cast<int>(view))
        m_viewBox->setCurrentIndex(static_cast<int>(view));
    switch (view) {
    case View::Raw:
        m_axisY->setTitleText(tr("raw output"));
        break;
    case View::MetresPerSecond2:
        m_axisY->setTitleText(tr("specific force (m/s²)"));
        break;
    case View::G:
        m_axisY->setTitleText(tr("specific force (g)"));
        break;
    }
    refresh();
}

double LiveChart::viewScale() const
{
    return m_view == View::G ? 1.0 / kStandardGravity : 1.0;
}

int LiveChart::columns() const
{
    const int w = static_cast<int>(m_chart->plotArea().width());
    return std::max(w > 0 ? w : m_view3->width() - 80, 100);
}

void LiveChart::refresh()
{
    updateStillness();
    if (!m_history || isPaused() || m_history->empty())
        return;
    const SampleHistory &h = *m_history;
    const double t1 = h.lastT();
    const double t0 = t1 - m_window->value();
    m_drawnT = t1;
    // The baseline of the benchmark draws as the monitor did before: device time on a moving
    // axis, and the series handed to Qt Charts.
    const bool baseline = m_renderer == Renderer::QtChartsSeries;
    const double tRef = baseline ? 0.0 : t1;
    const std::size_t i0 = h.lowerBound(t0), i1 = h.size();
    const int base = m_view == View::Raw ? 0 : 3;
    const double scale = viewScale();
    const int cols = columns();
    double lo = 0.0, hi = 0.0;
    bool first = true;
    m_lastPoints = 0;
    for (int k = 0; k < 3; ++k) {
        m_scratch.clear();
        h.channel(base + k).decimate(h.times(), i0, i1, cols, m_scratch);
        m_points.resize(static_cast<qsizetype>(m_scratch.size()));
        for (std::size_t i = 0; i < m_scratch.size(); ++i) {
            const double v = m_scratch[i].v * scale;
            // Time before the newest sample: the axis stays put, only the traces move, so Qt
            // Charts does not lay its labels out again every frame.
            m_points[static_cast<qsizetype>(i)] = QPointF(m_scratch[i].t - tRef, v);
            if (first || v < lo)
                lo = v;
            if (first || v > hi)
                hi = v;
            first = false;
        }
        if (m_renderer == Renderer::Polyline)
            m_traces->setPoints(k, m_points);
        else
            m_series[k]->replace(m_points);
        m_lastPoints += static_cast<int>(m_points.size());
    }
    const bool fixedY = m_fixedY->isChecked();
    const double pad = std::max((hi - lo) * 0.05, 1e-6 + std::abs(hi) * 1e-3);
    if (baseline) {
        m_axisX->setRange(t0, t1);
        if (!fixedY) {
            m_axisY->setRange(lo - pad, hi + pad);
            m_axisY->applyNiceNumbers();
        }
    } else {
        setRangeIfChanged(m_axisX, -m_window->value(), 0.0);
        if (!fixedY) {
            const NiceRange r = niceRange(lo - pad, hi + pad, 6);
            if (m_axisY->tickCount() != r.ticks)
                m_axisY->setTickCount(r.ticks);
            setRangeIfChanged(m_axisY, r.lo, r.hi); // round tick values, set once per change
        }
    }
    if (fixedY)
        setRangeIfChanged(m_axisY, m_yMin->value(), m_yMax->value());
    if (!m_statsClock.isValid() || m_statsClock.elapsed() >= 250) {
        m_statsClock.start(); // numbers that change 30 times a second cannot be read anyway
        updateStats(i0, i1);
        m_newest->setText(
            tr("newest sample at device time %1 s").arg(QLocale().toString(t1, 'f', 1)));
        const double c = m_history->lastTemperature();
        QString text = std::isfinite(c) ? tr("sensor at %1 °C").arg(QLocale().toString(c, 'f', 1))
                                        : tr("temperature not reported");
        const bool outside =
            std::isfinite(c) && m_validRange && !m_validRange->contains(c, kTemperatureMarginC);
        if (outside)
            text += QLatin1Char(' ') + tr("— outside %1–%2 °C, where the calibration holds")
                                           .arg(QLocale().toString(m_validRange->minC, 'f', 1),
                                                QLocale().toString(m_validRange->maxC, 'f', 1));
        m_temperature->setText(text);
        m_temperature->setStyleSheet(outside ? QStringLiteral("color: #c0392b; font-weight: bold;")
                                             : QString());
    }
}

void LiveChart::setRenderer(Renderer renderer)
{
    m_renderer = renderer;
    m_timer.setInterval(renderer == Renderer::Polyline ? kFrameMs : kBaselineFrameMs);
    usePaintingOf(renderer);
    m_traces->clear();
    for (QLineSeries *series : m_series)
        series->clear();
    refresh();
}

void LiveChart::usePaintingOf(Renderer renderer)
{
    // The baseline (QtChartsSeries) is the path as it was: what lies beneath the view and the
    // labels painted with them, the background filled every frame.
    const bool polyline = renderer == Renderer::Polyline;
    // The view's background covers every pixel of the viewport, so Qt need not paint what lies
    // beneath it before each frame.
    m_view3->viewport()->setAttribute(Qt::WA_OpaquePaintEvent, polyline);
    // Filling that background every frame was a large fill, which Qt's raster engine spreads
    // over its thread pool (some 7 thread wake-ups a frame); a cached background is one blit.
    m_view3->setCacheMode(polyline ? QGraphicsView::CacheBackground : QGraphicsView::CacheNone);
    // The statistics labels are transparent: each of their updates (4 a second) had Qt paint
    // what lies beneath them, up to the main window's tab pane (Fusion's frame, filled in
    // segments on Qt's raster thread pool, which woke its threads some 250 times a second).
    // The monitor fills its own background, so their updates stop here, as small fills.
    setAutoFillBackground(polyline);
}

void LiveChart::drawRawForBenchmark(const QList<QPointF> points[3])
{
    m_traces->clear();
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 3; ++k) {
        m_series[k]->replace(points[k]);
        if (!points[k].isEmpty()) {
            t0 = points[k].front().x();
            t1 = points[k].back().x();
        }
    }
    m_axisX->setRange(t0, t1);
}

void LiveChart::updateStats(std::size_t i0, std::size_t i1)
{
    const int base = m_view == View::Raw ? 0 : 3;
    const double scale = viewScale();
    const int digits = m_view == View::Raw ? 1 : 4;
    const QLocale locale = pageLocale();
    for (int k = 0; k < 3; ++k) {
        RangeStats s = m_history->channel(base + k).stats(i0, i1);
        s.mean *= scale;
        s.sigma *= scale;
        s.min *= scale;
        s.max *= scale;
        m_stats[k] = s;
        const double v[4] = {s.mean, s.sigma, s.min, s.max};
        for (int c = 0; c < 4; ++c)
            m_statCells[k][c]->setText(locale.toString(v[c], 'f', c == 1 ? digits + 1 : digits));
    }
}

void LiveChart::updateStillness()
{
    // Restyle only on a change of state (setStyleSheet re-polishes the widget: not per frame).
    int state = 0;
    QString text = tr("no data");
    if (m_acq && m_acq->stillness().known()) {
        const StillnessDetector &s = m_acq->stillness();
        // Green after the rest the wizard's lamp asks for (core/signal/trial_sequencer.h).
        if (s.isStill() && s.stillForS() >= TrialTiming{}.lampRestS) {
            state = 1;
            text = tr("still for %1 s").arg(s.stillForS(), 0, 'f', 0);
        } else if (s.isStill()) {
            state = 2;
            text = tr("settling…");
        } else {
            state = 3;
            text = tr("moving");
        }
    }
    if (text != m_still->text())
        m_still->setText(text);
    if (state == m_stillState)
        return;
    m_stillState = state;
    static const char *const styles[4] = {
        "background: #ddd; padding: 3px;", "background: #2ca02c; color: white; padding: 3px;",
        "background: #f2c200; padding: 3px;", "background: #ff7f0e; padding: 3px;"};
    m_still->setStyleSheet(QString::fromLatin1(styles[state]));
}

bool LiveChart::savePng(const QString &fileName)
{
    return m_view3->grab().save(fileName, "PNG");
}

void LiveChart::savePngInteractive()
{
    const QString name =
        QFileDialog::getSaveFileName(this, tr("Save the view as PNG"),
                                     QStringLiteral("accelcal-live.png"), tr("PNG images (*.png)"));
    if (!name.isEmpty())
        savePng(name);
}

} // namespace accelcal::ui
