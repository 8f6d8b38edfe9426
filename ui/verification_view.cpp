#include "ui/verification_view.h"

#include "core/verify/metrics.h"
#include "ui/charts/charts.h"
#include "ui/number_text.h"

#include <QChartView>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace accelcal::ui {

namespace {

QChartView *newChartView()
{
    auto *v = new QChartView;
    v->setRenderHint(QPainter::Antialiasing);
    v->setMinimumSize(420, 300);
    return v;
}

} // namespace

VerificationView::VerificationView(QWidget *parent) : QWidget(parent)
{
    m_tabs = new QTabWidget;
    m_lossView = newChartView();
    m_scatterView = newChartView();
    m_tabs->addTab(m_lossView, tr("Training loss"));
    m_tabs->addTab(m_scatterView, tr("Regression"));
    for (int axis = 0; axis < 3; ++axis) {
        m_overlayViews[axis] = newChartView();
        m_tabs->addTab(m_overlayViews[axis],
                       tr("Verification %1").arg(QLatin1Char(static_cast<char>('x' + axis))));
    }
    m_metrics = new QTableWidget(0, 17);
    m_metrics->setHorizontalHeaderLabels(
        {tr("Comparison"), tr("MSE x"), tr("MSE y"), tr("MSE z"), tr("Noise floor x"),
         tr("Noise floor y"), tr("Noise floor z"), tr("MSE − floor x"), tr("MSE − floor y"),
         tr("MSE − floor z"), tr("RMS x"), tr("RMS y"), tr("RMS z"), tr("R x"), tr("R y"),
         tr("R z"), tr("R all")});
    m_metrics->setToolTip(tr("MSE, noise floor and MSE − floor (± 1σ) in (m/s²)², RMS in m/s², "
                             "on the verification run."));
    m_metrics->verticalHeader()->hide();
    m_metrics->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_metrics->setMinimumHeight(120);
    auto *caption = new QLabel(tr("Verification run against the table (paper Table 1): MSE in "
                                  "(m/s²)², RMS in m/s², correlation R per axis and pooled."));
    caption->setWordWrap(true);
    auto *bottom = new QWidget;
    auto *bl = new QVBoxLayout(bottom);
    bl->setContentsMargins(0, 0, 0, 0);
    m_noiseLabel = new QLabel;
    m_noiseLabel->setWordWrap(true);
    m_noiseLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_uncertaintyLabel = new QLabel;
    m_uncertaintyLabel->setWordWrap(true);
    m_uncertaintyLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    bl->addWidget(caption);
    bl->addWidget(m_noiseLabel);
    bl->addWidget(m_metrics);
    bl->addWidget(m_uncertaintyLabel);

    auto *split = new QSplitter(Qt::Vertical);
    split->addWidget(m_tabs);
    // The labels wrap: a splitter gives the bottom less height than their wrapped lines need
    // in a small window (they were drawn over the table), so it scrolls instead.
    auto *bottomScroll = new QScrollArea;
    bottomScroll->setWidgetResizable(true);
    bottomScroll->setFrameShape(QFrame::NoFrame);
    bottomScroll->setWidget(bottom);
    split->addWidget(bottomScroll);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(split);

    showLoss({});
    showRegression(nullptr, {}, {});
    showOverlay(PairedSeries{}, nullptr, nullptr);
}

std::vector<ComparisonRow> VerificationView::namedRows(const std::vector<TableComparison> &rows)
{
    std::vector<ComparisonRow> named;
    for (const TableComparison &c : rows) {
        const QString name = c.id == "slide_vs_reference" ? tr("Slide calibration vs table")
                             : c.id == "mlp_vs_reference" ? tr("MLP vs table")
                                                          : tr("Slide calibration vs MLP");
        named.push_back({c, name});
    }
    return named;
}

void VerificationView::showLoss(const std::vector<LossPoint> &loss)
{
    replaceChart(m_lossView, lossCurveChart(loss));
}

void VerificationView::showRegression(const nn::Mlp *net, const nn::MatrixXd &x,
                                      const nn::MatrixXd &t)
{
    if (net && x.cols() > 0) {
        const ForceSeries pred = net->predict(x).transpose();
        const ForceSeries ref = t.transpose();
        replaceChart(m_scatterView,
                     regressionScatterChart(pred, ref, compareSeries(pred, ref).rOverall));
    } else {
        replaceChart(m_scatterView,
                     regressionScatterChart(ForceSeries(0, 3), ForceSeries(0, 3), std::nan("")));
    }
}

void VerificationView::showOverlay(const PairedSeries &verification, const SensorModel *slide,
                                   const nn::Mlp *net)
{
    std::vector<OverlayCurve> curves[3];
    if (verification.size() > 0) {
        std::vector<std::pair<QString, ForceSeries>> series{
            {tr("table reference"), verification.reference}};
        if (slide) {
            Eigen::Matrix<double, Eigen::Dynamic, 3> out;
            applyModel(*slide, verification.raw, out);
            series.emplace_back(tr("slide calibration"), out);
        }
        if (net)
            series.emplace_back(tr("MLP"), net->predict(verification.raw.transpose()).transpose());
        for (int axis = 0; axis < 3; ++axis)
            for (const auto &[name, f] : series) {
                const Eigen::VectorXd column = f.col(axis);
                curves[axis].push_back(
                    {name, std::vector<double>(column.data(), column.data() + column.size())});
            }
    }
    for (int axis = 0; axis < 3; ++axis)
        replaceChart(m_overlayViews[axis],
                     verificationOverlayChart(axis, verification.t, curves[axis]));
}

void VerificationView::showUncertainty(const QString &text)
{
    m_uncertaintyLabel->setText(text);
    m_uncertaintyLabel->setVisible(!text.isEmpty());
}

void VerificationView::showComparisons(const std::vector<ComparisonRow> &rows,
                                       bool haveVerification, const std::optional<RawNoise> &noise,
                                       const QString &noiseProblem, const QString &units)
{
    m_metrics->setRowCount(static_cast<int>(rows.size()));
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        const ComparisonRow &row = rows[static_cast<std::size_t>(r)];
        const ComparisonMetrics &m = row.metrics;
        QStringList cells{row.name};
        for (int k = 0; k < 3; ++k)
            cells << localNumber(m.mse(k), 'e', 3);
        for (int k = 0; k < 3; ++k)
            cells << (row.floor ? localNumber(row.floor->floor(k), 'e', 3) : QStringLiteral("–"));
        for (int k = 0; k < 3; ++k)
            cells << (row.floor ? tr("%1 ± %2").arg(localNumber(row.floor->excess(k), 'e', 2),
                                                    localNumber(row.floor->excessSigma(k), 'e', 1))
                                : QStringLiteral("–"));
        for (int k = 0; k < 3; ++k)
            cells << localNumber(m.rms(k), 'f', 5);
        for (int k = 0; k < 3; ++k)
            cells << localNumber(m.r(k), 'f', 6);
        cells << localNumber(m.rOverall, 'f', 6);
        for (int c = 0; c < cells.size(); ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            if (c > 0)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_metrics->setItem(r, c, item);
        }
    }
    m_metrics->resizeColumnsToContents();

    if (!haveVerification) {
        m_noiseLabel->clear();
        return;
    }
    if (!noise) {
        m_noiseLabel->setText(tr("No noise floor: %1").arg(noiseProblem));
        return;
    }
    const RawNoise &n = *noise;
    const QString where =
        n.origin == NoiseOrigin::Model
            ? tr("a noise model")
            : (n.origin == NoiseOrigin::TableHolds ? tr("%1 table tilt holds (%2 samples)")
                                                   : tr("%1 static trials (%2 samples)"))
                  .arg(n.windows)
                  .arg(QLocale().toString(n.samples));
    const Vec3 s = n.sigma();
    m_noiseLabel->setText(
        tr("Noise floor: the MSE the sensor's noise alone gives, raw σ %1, %2, %3 %4 per sample "
           "measured on %5, through the calibration's Jacobian (≈ T·diag(σ²)·Tᵀ). MSE − floor "
           "(± 1σ) is the calibration error; it may be negative within the noise.")
            .arg(localNumber(s(0), 'g', 3), localNumber(s(1), 'g', 3), localNumber(s(2), 'g', 3),
                 units, where));
}

} // namespace accelcal::ui
