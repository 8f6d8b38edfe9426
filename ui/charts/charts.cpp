#include "ui/charts/charts.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChartView>
#include <QCoreApplication>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QPainter>
#include <QStackedBarSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace accelcal::ui {

namespace {

class ChartText
{
    Q_DECLARE_TR_FUNCTIONS(ChartText)
};

const QColor kSlide(0x3d, 0x8b, 0xe5);
const QColor kStatic(0x4c, 0xbf, 0x5a);
const QColor kFlagged(0xe5, 0x53, 0x3d);

} // namespace

std::unique_ptr<QChart> styledChart(const QString &title)
{
    auto chart = std::make_unique<QChart>();
    chart->setTitle(title);
    chart->setLayoutDirection(Qt::LeftToRight);
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->setBackgroundRoundness(0);
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    chart->legend()->setAlignment(Qt::AlignBottom);
    localizeNumbers(*chart);
    return chart;
}

void localizeNumbers(QChart &chart)
{
    chart.setLocale(QLocale());
    chart.setLocalizeNumbers(true);
}

void replaceChart(QChartView *view, std::unique_ptr<QChart> chart)
{
    QChart *old = view->chart();
    view->setChart(chart.release());
    delete old;
}

QString axisLetter(int axis)
{
    return QString(QLatin1Char(static_cast<char>('x' + axis)));
}

std::vector<TrialResidualBar> trialResidualBars(const FitResult &fit)
{
    std::vector<TrialResidualBar> bars;
    for (const TrialFit &t : fit.trials)
        if (t.used)
            bars.push_back({QString::fromStdString(t.id), t.kind == TrialKind::Slide, t.flagged,
                            t.normalisedResidual});
    return bars;
}

std::unique_ptr<QChart> trialResidualChart(const std::vector<TrialResidualBar> &bars,
                                           double flagThreshold)
{
    std::unique_ptr<QChart> chart(styledChart(
        bars.empty() ? ChartText::tr("Residual per trial: no trial was used")
                     : ChartText::tr("Normalised residual per trial (%1σ flags a trial)")
                           .arg(QLocale().toString(flagThreshold, 'g', 3))));
    auto *slide = new QBarSet(ChartText::tr("slide"));
    auto *still = new QBarSet(ChartText::tr("static"));
    auto *flagged = new QBarSet(ChartText::tr("flagged"));
    slide->setColor(kSlide);
    still->setColor(kStatic);
    flagged->setColor(kFlagged);
    QStringList categories;
    double top = flagThreshold;
    for (const TrialResidualBar &b : bars) {
        categories << b.id;
        const double v = std::isfinite(b.normalised) ? b.normalised : 0.0;
        *slide << (!b.flagged && b.slide ? v : 0.0);
        *still << (!b.flagged && !b.slide ? v : 0.0);
        *flagged << (b.flagged ? v : 0.0);
        top = std::max(top, v);
    }
    auto *series = new QStackedBarSeries;
    series->append({slide, still, flagged});
    series->setBarWidth(0.8);
    chart->addSeries(series);
    auto *threshold = new QLineSeries;
    threshold->setName(ChartText::tr("flag threshold"));
    threshold->append(-0.5, flagThreshold);
    threshold->append(static_cast<double>(bars.size()) - 0.5, flagThreshold);
    threshold->setPen(QPen(kFlagged, 1.5, Qt::DashLine));
    chart->addSeries(threshold);

    auto *x = new QBarCategoryAxis;
    x->append(categories);
    if (categories.size() > 24) { // too many to label: say which bars are which instead
        x->setLabelsVisible(false);
        chart->setTitle(chart->title() + QStringLiteral(": ") +
                        ChartText::tr("trials %1 to %2, in the order of the trial table")
                            .arg(categories.front(), categories.back()));
    } else {
        x->setLabelsAngle(categories.size() > 12 ? -90 : 0);
    }
    auto *y = new QValueAxis;
    y->setRange(0.0, top * 1.1);
    y->applyNiceNumbers();
    y->setTitleText(ChartText::tr("√(χ²/rows)"));
    y->setLabelFormat(QStringLiteral("%.1f"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (QAbstractSeries *s : chart->series()) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
    return chart;
}

std::vector<std::size_t> minMaxDecimation(const std::vector<double> &values, int maxPoints)
{
    const std::size_t n = values.size();
    const auto budget = static_cast<std::size_t>(std::max(4, maxPoints));
    std::vector<std::size_t> keep;
    if (n <= budget) {
        for (std::size_t i = 0; i < n; ++i)
            keep.push_back(i);
        return keep;
    }
    const std::size_t buckets = budget / 2;
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;
        const auto [mn, mx] = std::minmax_element(values.begin() + static_cast<long>(lo),
                                                  values.begin() + static_cast<long>(hi));
        const auto i = static_cast<std::size_t>(mn - values.begin());
        const auto j = static_cast<std::size_t>(mx - values.begin());
        keep.push_back(std::min(i, j));
        if (i != j)
            keep.push_back(std::max(i, j));
    }
    return keep;
}

std::unique_ptr<QChart> verificationOverlayChart(int axis, const std::vector<double> &t,
                                                 const std::vector<OverlayCurve> &curves,
                                                 int maxPoints)
{
    std::unique_ptr<QChart> chart(
        styledChart(ChartText::tr("Verification run, axis %1").arg(axisLetter(axis))));
    const QColor colours[] = {QColor(0x30, 0x30, 0x30), kSlide, kFlagged, kStatic};
    double lo = std::numeric_limits<double>::infinity(),
           hi = -std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < curves.size(); ++c) {
        auto *line = new QLineSeries;
        line->setName(curves[c].name);
        line->setPen(
            QPen(colours[c % 4], c == 0 ? 2.0 : 1.2, c == 0 ? Qt::SolidLine : Qt::DashLine));
        QList<QPointF> points;
        for (std::size_t i : minMaxDecimation(curves[c].values, maxPoints)) {
            points.append(QPointF(t[i], curves[c].values[i]));
            lo = std::min(lo, curves[c].values[i]);
            hi = std::max(hi, curves[c].values[i]);
        }
        line->replace(points);
        chart->addSeries(line);
    }
    auto *x = new QValueAxis;
    x->setTitleText(ChartText::tr("time (s)"));
    if (!t.empty())
        x->setRange(t.front(), t.back() > t.front() ? t.back() : t.front() + 1.0);
    auto *y = new QValueAxis;
    y->setTitleText(ChartText::tr("f%1 (m/s²)").arg(axisLetter(axis)));
    if (lo <= hi) {
        const double pad = std::max(0.05 * (hi - lo), 1e-3);
        y->setRange(lo - pad, hi + pad);
    }
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (QAbstractSeries *s : chart->series()) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
    return chart;
}

void renderChart(QChart &chart, QPainter &painter, const QRectF &target, const QSizeF &logicalSize)
{
    QGraphicsScene scene;
    scene.addItem(&chart);
    chart.setGeometry(QRectF(QPointF(0, 0), logicalSize));
    chart.layout()->activate();
    // The plot area and axis labels settle on the layout request the geometry change posts.
    QCoreApplication::sendPostedEvents(&chart, 0);
    chart.layout()->activate();
    scene.setSceneRect(QRectF(QPointF(0, 0), logicalSize));
    scene.render(&painter, target, scene.sceneRect(), Qt::KeepAspectRatio);
    scene.removeItem(&chart);
}

} // namespace accelcal::ui
