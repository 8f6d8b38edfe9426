#include "ui/charts/analysis_charts.h"

#include "ui/charts/charts.h"

#include <QAreaSeries>
#include <QCoreApplication>
#include <QGraphicsLayout>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QLogValueAxis>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace accelcal::ui {

namespace {

class AnalysisChartText
{
    Q_DECLARE_TR_FUNCTIONS(AnalysisChartText)
};

const QColor kAxisColours[3] = {QColor(0xd6, 0x45, 0x3d), QColor(0x3a, 0x9a, 0x4a),
                                QColor(0x3d, 0x6f, 0xd6)};

void attachAll(QChart &chart, QAbstractAxis *x, QAbstractAxis *y)
{
    chart.addAxis(x, Qt::AlignBottom);
    chart.addAxis(y, Qt::AlignLeft);
    for (QAbstractSeries *s : chart.series()) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
}

/// A log axis spanning whole decades around [lo, hi] (both > 0).
QLogValueAxis *decadeAxis(double lo, double hi, const QString &title)
{
    auto *axis = new QLogValueAxis;
    axis->setBase(10.0);
    axis->setTitleText(title);
    axis->setLabelFormat(QStringLiteral("%.0e"));
    axis->setMinorTickCount(8);
    if (lo > 0.0 && hi >= lo) {
        const double a = std::pow(10.0, std::floor(std::log10(lo)));
        double b = std::pow(10.0, std::ceil(std::log10(hi)));
        if (b <= a)
            b = a * 10.0;
        // Qt Charts places the first labelled decade at ceil(log10(min)); an exact power of ten
        // can come out a hair above its integer and lose its label, so start just below it.
        axis->setRange(a * (1.0 - 1e-9), b * (1.0 + 1e-9));
    }
    return axis;
}

bool positive(double v)
{
    return std::isfinite(v) && v > 0.0;
}

} // namespace

std::unique_ptr<QChart> lossCurveChart(const std::vector<LossPoint> &points, int maxPoints)
{
    auto chart =
        styledChart(points.empty() ? AnalysisChartText::tr("Training loss: not trained yet")
                                   : AnalysisChartText::tr("Training loss (normalised MSE)"));
    auto *train = new QLineSeries;
    train->setName(AnalysisChartText::tr("training"));
    train->setPen(QPen(kAxisColours[2], 1.8));
    auto *validation = new QLineSeries;
    validation->setName(AnalysisChartText::tr("validation"));
    validation->setPen(QPen(kAxisColours[0], 1.5, Qt::DashLine));
    const std::size_t stride = std::max<std::size_t>(
        1, (points.size() + static_cast<std::size_t>(std::max(2, maxPoints)) - 1) /
               static_cast<std::size_t>(std::max(2, maxPoints)));
    double lo = std::numeric_limits<double>::infinity(),
           hi = -std::numeric_limits<double>::infinity();
    QList<QPointF> tp, vp;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i % stride != 0 && i + 1 != points.size())
            continue;
        const LossPoint &p = points[i];
        for (const auto &[v, list] : {std::pair{p.train, &tp}, std::pair{p.validation, &vp}})
            if (positive(v)) {
                list->append(QPointF(p.epoch, v));
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    }
    train->replace(tp);
    validation->replace(vp);
    chart->addSeries(train);
    chart->addSeries(validation);
    auto *x = new QValueAxis;
    x->setTitleText(AnalysisChartText::tr("epoch"));
    x->setLabelFormat(QStringLiteral("%.0f")); // "%d" prints nothing with localizeNumbers (Qt 6.4)
    x->setRange(0.0, points.empty() ? 10.0 : std::max(10, points.back().epoch));
    x->applyNiceNumbers();
    attachAll(*chart, x, decadeAxis(lo, hi, AnalysisChartText::tr("MSE (normalised)")));
    return chart;
}

std::unique_ptr<QChart> regressionScatterChart(const ForceSeries &predicted,
                                               const ForceSeries &reference, double rOverall,
                                               int maxPoints)
{
    auto chart =
        styledChart(std::isfinite(rOverall)
                        ? AnalysisChartText::tr("MLP against table reference, R = %1")
                              .arg(QLocale().toString(rOverall, 'f', 6))
                        : AnalysisChartText::tr("MLP against table reference: R undefined"));
    const Eigen::Index n = std::min(predicted.rows(), reference.rows());
    const Eigen::Index stride = std::max<Eigen::Index>(1, (n + maxPoints - 1) / maxPoints);
    double lo = std::numeric_limits<double>::infinity(),
           hi = -std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
        auto *s = new QScatterSeries;
        s->setName(AnalysisChartText::tr("f%1").arg(axisLetter(axis)));
        s->setMarkerSize(5.0);
        s->setColor(kAxisColours[axis]);
        s->setBorderColor(kAxisColours[axis]);
        QList<QPointF> pts;
        for (Eigen::Index i = 0; i < n; i += stride) {
            pts.append(QPointF(reference(i, axis), predicted(i, axis)));
            lo = std::min({lo, reference(i, axis), predicted(i, axis)});
            hi = std::max({hi, reference(i, axis), predicted(i, axis)});
        }
        s->replace(pts);
        chart->addSeries(s);
    }
    if (!(lo <= hi)) {
        lo = -1.0;
        hi = 1.0;
    }
    const double pad = std::max(0.03 * (hi - lo), 1e-3);
    auto *identity = new QLineSeries;
    identity->setName(AnalysisChartText::tr("predicted = reference"));
    identity->setPen(QPen(QColor(0x30, 0x30, 0x30), 1.0, Qt::DashLine));
    identity->append(lo - pad, lo - pad);
    identity->append(hi + pad, hi + pad);
    chart->addSeries(identity);
    auto *x = new QValueAxis;
    x->setTitleText(AnalysisChartText::tr("reference (m/s²)"));
    x->setRange(lo - pad, hi + pad);
    auto *y = new QValueAxis;
    y->setTitleText(AnalysisChartText::tr("predicted (m/s²)"));
    y->setRange(lo - pad, hi + pad);
    x->applyNiceNumbers();
    y->applyNiceNumbers();
    attachAll(*chart, x, y);
    return chart;
}

std::unique_ptr<QChart> allanDeviationChart(const AllanResult &allan, const QString &units)
{
    auto chart =
        styledChart(allan.points.empty() ? AnalysisChartText::tr("Allan deviation: no span chosen")
                                         : AnalysisChartText::tr("Overlapping Allan deviation"));
    double tlo = std::numeric_limits<double>::infinity(),
           thi = -std::numeric_limits<double>::infinity(),
           lo = std::numeric_limits<double>::infinity(),
           hi = -std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
        auto *line = new QLineSeries;
        line->setName(AnalysisChartText::tr("axis %1").arg(axisLetter(axis)));
        line->setPen(QPen(kAxisColours[axis], 1.8));
        line->setPointsVisible(true);
        QList<QPointF> pts;
        for (const AllanPoint &p : allan.points)
            if (positive(p.tau) && positive(p.deviation(axis))) {
                pts.append(QPointF(p.tau, p.deviation(axis)));
                tlo = std::min(tlo, p.tau);
                thi = std::max(thi, p.tau);
                lo = std::min(lo, p.deviation(axis));
                hi = std::max(hi, p.deviation(axis));
            }
        line->replace(pts);
        chart->addSeries(line);
    }
    if (positive(allan.whiteNoiseDensity.x()) && tlo <= thi) {
        auto *white = new QLineSeries;
        white->setName(AnalysisChartText::tr("white noise N/√τ (x)"));
        white->setPen(QPen(QColor(0x30, 0x30, 0x30), 1.0, Qt::DashLine));
        for (const double tau : {tlo, thi})
            white->append(tau, allan.whiteNoiseDensity.x() / std::sqrt(tau));
        lo = std::min(lo, allan.whiteNoiseDensity.x() / std::sqrt(thi));
        chart->addSeries(white);
    }
    attachAll(*chart, decadeAxis(tlo, thi, AnalysisChartText::tr("τ (s)")),
              decadeAxis(lo, hi, AnalysisChartText::tr("σ(τ) (%1)").arg(units)));
    return chart;
}

namespace {

/// An area series covering [tBegin, tEnd] of every interval in `spans`, full chart height.
/// `v` against `t`, min/max-reduced to at most `maxPoints`, widening [lo, hi] to what it shows.
QLineSeries *decimatedLine(const std::vector<double> &t, const std::vector<double> &v,
                           int maxPoints, const QString &name, const QColor &colour, double &lo,
                           double &hi)
{
    auto *line = new QLineSeries;
    line->setName(name);
    line->setPen(QPen(colour, 1.2));
    QList<QPointF> pts;
    for (std::size_t i : minMaxDecimation(v, maxPoints)) {
        pts.append(QPointF(t[i], v[i]));
        lo = std::min(lo, v[i]);
        hi = std::max(hi, v[i]);
    }
    line->replace(pts);
    return line;
}

/// A time axis in whole seconds over [t0, t1] (one second when the range is empty).
QValueAxis *timeAxis(double t0, double t1, int ticks)
{
    auto *x = new QValueAxis;
    x->setTitleText(AnalysisChartText::tr("time (s)"));
    x->setRange(t0, t1 > t0 ? t1 : t0 + 1.0);
    x->setLabelFormat(QStringLiteral("%.0f"));
    x->setTickCount(ticks);
    return x;
}

QAreaSeries *bands(const std::vector<std::pair<double, double>> &spans, double t0, double t1,
                   double lo, double hi, const QColor &colour, const QString &name)
{
    auto *upper = new QLineSeries;
    auto *lower = new QLineSeries;
    upper->append(t0, lo);
    for (const auto &[b, e] : spans) {
        upper->append(b, lo);
        upper->append(b, hi);
        upper->append(e, hi);
        upper->append(e, lo);
    }
    upper->append(t1, lo);
    lower->append(t0, lo);
    lower->append(t1, lo);
    auto *area = new QAreaSeries(upper, lower);
    upper->setParent(area); // the area series does not own its boundary lines
    lower->setParent(area);
    area->setName(name);
    area->setColor(colour);
    area->setBorderColor(colour);
    return area;
}

} // namespace

std::unique_ptr<QChart> staticIntervalsChart(const SampleSeries &samples,
                                             const std::vector<StaticInterval> &intervals,
                                             int selected, int maxPoints)
{
    auto chart = styledChart(
        samples.empty() ? AnalysisChartText::tr("No recording loaded")
                        : AnalysisChartText::tr("Recording with %n static interval(s)", nullptr,
                                                static_cast<int>(intervals.size())));
    double lo = std::numeric_limits<double>::infinity(),
           hi = -std::numeric_limits<double>::infinity();
    std::vector<QLineSeries *> lines;
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> v(samples.size());
        for (std::size_t i = 0; i < samples.size(); ++i)
            v[i] = samples.e[i](axis);
        lines.push_back(decimatedLine(samples.t, v, maxPoints,
                                      AnalysisChartText::tr("E%1").arg(axisLetter(axis)),
                                      kAxisColours[axis], lo, hi));
    }
    if (!(lo <= hi)) {
        lo = 0.0;
        hi = 1.0;
    }
    const double pad = std::max(0.04 * (hi - lo), 1e-9);
    lo -= pad;
    hi += pad;
    const double t0 = samples.empty() ? 0.0 : samples.t.front();
    const double t1 = samples.empty() ? 1.0 : samples.t.back();
    std::vector<std::pair<double, double>> spans, chosen;
    for (std::size_t k = 0; k < intervals.size(); ++k)
        (static_cast<int>(k) == selected ? chosen : spans)
            .emplace_back(intervals[k].tBegin, intervals[k].tEnd);
    chart->addSeries(bands(spans, t0, t1, lo, hi, QColor(0x4c, 0xbf, 0x5a, 60),
                           AnalysisChartText::tr("static")));
    if (!chosen.empty())
        chart->addSeries(bands(chosen, t0, t1, lo, hi, QColor(0xf0, 0xa0, 0x20, 110),
                               AnalysisChartText::tr("selected")));
    for (QLineSeries *line : lines)
        chart->addSeries(line);
    QValueAxis *x = timeAxis(t0, t1, 9);
    auto *y = new QValueAxis;
    y->setTitleText(AnalysisChartText::tr("raw output"));
    y->setRange(lo, hi);
    attachAll(*chart, x, y);
    return chart;
}

std::unique_ptr<QChart> slideTrialChart(const SampleSeries &series, const Segmentation &seg,
                                        const Mat3 &R, double k, const QString &title,
                                        int maxPoints)
{
    auto chart = styledChart(title);
    std::vector<double> a(series.size());
    for (std::size_t i = 0; i < series.size(); ++i)
        a[i] = k * (R * (series.e[i] - seg.restMean)).x();
    double lo = -0.05, hi = 0.05; // m/s²: a still trace still gets a readable scale
    QLineSeries *line = decimatedLine(
        series.t, a, maxPoints, AnalysisChartText::tr("along the rail"), kAxisColours[0], lo, hi);
    const double pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
    const double t0 = series.empty() ? 0.0 : series.t.front();
    const double t1 = series.empty() ? 1.0 : series.t.back();
    auto span = [&](const Span &s) {
        return std::make_pair(series.t[s.begin], series.t[s.end - 1]);
    };
    if (seg.ok && seg.motion.size() > 1) {
        std::vector<std::pair<double, double>> rests;
        for (const Span &s : {seg.restBefore, seg.restAfter})
            if (s.size() > 1)
                rests.push_back(span(s));
        chart->addSeries(bands(rests, t0, t1, lo, hi, QColor(0x4c, 0xbf, 0x5a, 60),
                               AnalysisChartText::tr("rest")));
        chart->addSeries(bands({span(seg.motion)}, t0, t1, lo, hi, QColor(0x3d, 0x8b, 0xe5, 50),
                               AnalysisChartText::tr("integrated")));
        if (seg.detected.size() > 1)
            chart->addSeries(bands({span(seg.detected)}, t0, t1, lo, hi,
                                   QColor(0xf0, 0xa0, 0x20, 90),
                                   AnalysisChartText::tr("motion detected")));
    }
    chart->addSeries(line);
    QValueAxis *x = timeAxis(t0, t1, 4);
    auto *y = new QValueAxis;
    y->setTitleText(AnalysisChartText::tr("m/s²"));
    y->setTickCount(3);
    y->setRange(lo, hi);
    y->setLabelFormat(QStringLiteral("%.2f"));
    attachAll(*chart, x, y);
    return chart;
}

} // namespace accelcal::ui
