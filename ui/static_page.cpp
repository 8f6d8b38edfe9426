#include "ui/static_page.h"

#include "core/model/constants.h"

#include "adapters/formats/coefficients_json.h"
#include "core/io/samples_csv.h"
#include "ui/charts/analysis_charts.h"
#include "ui/charts/charts.h"
#include "ui/i18n/diagnosis_text.h"
#include "ui/number_text.h"
#include "ui/static_interval_model.h"

#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>

namespace accelcal::ui {

namespace {

QDoubleSpinBox *spin(double lo, double hi, double value, int decimals, const QString &suffix)
{
    auto *s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setValue(value);
    s->setSuffix(suffix);
    return s;
}

QString number(double v, int precision = 6)
{
    return localNumber(v, 'g', precision);
}

} // namespace

StaticPage::StaticPage(QWidget *parent) : QWidget(parent)
{
    m_recordingView = new QChartView;
    m_allanView = new QChartView;
    for (QChartView *v : {m_recordingView, m_allanView}) {
        v->setRenderHint(QPainter::Antialiasing);
        v->setMinimumSize(420, 280);
    }
    m_tabs = new QTabWidget;
    m_tabs->addTab(m_recordingView, tr("Recording and static intervals"));
    m_tabs->addTab(m_allanView, tr("Allan deviation"));

    m_intervalModel = new StaticIntervalModel(this);
    m_table = new QTableView;
    m_table->setModel(m_intervalModel);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    // The user's click selects the interval; the page's own selectInterval() sets the same row,
    // which comes back here as no change.
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                if (current.row() != m_selected)
                    selectInterval(current.row());
            });
    m_params = new QTableWidget(0, 3);
    m_params->setHorizontalHeaderLabels({tr("Parameter"), tr("Value"), tr("1σ")});
    m_params->verticalHeader()->hide();
    m_params->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_params->horizontalHeader()->setStretchLastSection(true);
    m_params->setMinimumWidth(330);

    auto *bottom = new QSplitter(Qt::Horizontal);
    bottom->addWidget(m_table);
    bottom->addWidget(m_params);
    bottom->setStretchFactor(0, 3);
    bottom->setStretchFactor(1, 1);
    auto *right = new QSplitter(Qt::Vertical);
    right->addWidget(m_tabs);
    right->addWidget(bottom);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 2);
    auto *layout = new QHBoxLayout(this);
    layout->addWidget(buildControls());
    layout->addWidget(right, 1);

    replaceChart(m_allanView, allanDeviationChart(AllanResult{}, QString()));
    updateRecordingChart();
    updateDiagnosis();
    updateEnabled();
    setMessage(tr("Open a recording with an initial rest and many static poses."), false);
}

QWidget *StaticPage::buildDetectionBox()
{
    auto *box = new QGroupBox(tr("Recording"));
    auto *open = new QPushButton(tr("&Open recording…"));
    m_fileLabel = new QLabel(tr("No recording loaded."));
    m_fileLabel->setWordWrap(true);
    m_initStatic = spin(0.5, 100000.0, 50.0, 1, tr(" s"));
    m_window = spin(0.01, 1000.0, 1.0, 2, tr(" s"));
    m_threshold = spin(1.01, 1000.0, 2.5, 2, QString());
    m_minDuration = spin(0.01, 10000.0, 1.0, 2, tr(" s"));
    m_detectButton = new QPushButton(tr("&Detect intervals"));
    auto *form = new QFormLayout;
    form->addRow(tr("&Initial rest:"), m_initStatic);
    form->addRow(tr("&Window:"), m_window);
    form->addRow(tr("Threshold × &q99:"), m_threshold);
    form->addRow(tr("Shortest &pose:"), m_minDuration);
    auto *l = new QVBoxLayout(box);
    l->addWidget(open);
    l->addWidget(m_fileLabel);
    l->addLayout(form);
    l->addWidget(m_detectButton);
    connect(open, &QPushButton::clicked, this, &StaticPage::open);
    connect(m_detectButton, &QPushButton::clicked, this, &StaticPage::detect);
    return box;
}

QWidget *StaticPage::buildEditBox()
{
    auto *box = new QGroupBox(tr("Selected interval"));
    m_begin = spin(-1e9, 1e9, 0.0, 3, tr(" s"));
    m_end = spin(-1e9, 1e9, 0.0, 3, tr(" s"));
    m_applyEdges = new QPushButton(tr("&Move edges"));
    m_addButton = new QPushButton(tr("&Add"));
    m_removeButton = new QPushButton(tr("&Remove"));
    auto *form = new QFormLayout;
    form->addRow(tr("&Begin:"), m_begin);
    form->addRow(tr("&End:"), m_end);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_applyEdges);
    buttons->addWidget(m_addButton);
    buttons->addWidget(m_removeButton);
    auto *l = new QVBoxLayout(box);
    l->addLayout(form);
    l->addLayout(buttons);
    connect(m_applyEdges, &QPushButton::clicked, this,
            [this] { moveSelectedEdges(m_begin->value(), m_end->value()); });
    connect(m_addButton, &QPushButton::clicked, this,
            [this] { addInterval(m_begin->value(), m_end->value()); });
    connect(m_removeButton, &QPushButton::clicked, this, &StaticPage::removeSelected);
    return box;
}

QWidget *StaticPage::buildFitBox()
{
    auto *box = new QGroupBox(tr("Gravity-norm fit"));
    m_model = new QComboBox;
    m_model->addItem(tr("Bias (4)"), static_cast<int>(NormModel::Bias));
    m_model->addItem(tr("Scale and bias (6)"), static_cast<int>(NormModel::ScaleBias));
    m_model->addItem(tr("Linear (9)"), static_cast<int>(NormModel::Linear));
    m_model->addItem(tr("Quadratic (not determined)"), static_cast<int>(NormModel::Quadratic));
    m_model->setCurrentIndex(2);
    m_loss = new QComboBox;
    m_loss->addItem(tr("None"), static_cast<int>(RobustLoss::None));
    m_loss->addItem(tr("Huber"), static_cast<int>(RobustLoss::Huber));
    m_loss->addItem(tr("Cauchy"), static_cast<int>(RobustLoss::Cauchy));
    m_gravity = spin(9.7, 9.9, kStandardGravity, 5, tr(" m/s²"));
    m_diagnosisLabel = new QLabel;
    m_diagnosisLabel->setWordWrap(true);
    m_fitButton = new QPushButton(tr("&Fit"));
    m_exportButton = new QPushButton(tr("E&xport coefficients…"));
    m_forceBox = new QCheckBox(tr("Export an&yway (not a valid calibration)"));
    m_forceBox->setToolTip(tr("Write the coefficients although the fit is refused; the file then "
                              "says NOT A VALID CALIBRATION on its first line"));
    m_forceBox->hide();
    m_allanButton = new QPushButton(tr("Allan deviation of the se&lected span"));
    auto *form = new QFormLayout;
    form->addRow(tr("&Model:"), m_model);
    form->addRow(tr("Robust &loss:"), m_loss);
    form->addRow(tr("&Gravity:"), m_gravity);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_fitButton);
    buttons->addWidget(m_exportButton);
    auto *l = new QVBoxLayout(box);
    l->addLayout(form);
    l->addWidget(m_diagnosisLabel);
    l->addLayout(buttons);
    l->addWidget(m_forceBox);
    l->addWidget(m_allanButton);
    connect(m_model, &QComboBox::currentIndexChanged, this, [this] {
        updateDiagnosis();
        updateEnabled();
    });
    connect(m_fitButton, &QPushButton::clicked, this, &StaticPage::fit);
    connect(m_exportButton, &QPushButton::clicked, this, &StaticPage::save);
    connect(m_allanButton, &QPushButton::clicked, this, &StaticPage::computeAllan);
    return box;
}

QWidget *StaticPage::buildControls()
{
    m_message = new QLabel;
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_fitLabel = new QLabel;
    m_fitLabel->setWordWrap(true);
    m_allanLabel = new QLabel;
    m_allanLabel->setWordWrap(true);
    auto *panel = new QWidget;
    auto *l = new QVBoxLayout(panel);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(buildDetectionBox());
    l->addWidget(buildEditBox());
    l->addWidget(buildFitBox());
    l->addWidget(m_fitLabel);
    l->addWidget(m_allanLabel);
    l->addWidget(m_message);
    l->addStretch(1);
    panel->setFixedWidth(320);
    return panel;
}

QString StaticPage::message() const
{
    return m_messageText;
}

void StaticPage::setMessage(const QString &text, bool error)
{
    m_messageText = text;
    // Long paths have no spaces to wrap at: allow a break after every '/'.
    m_message->setText(QString(text).replace(QLatin1Char('/'), QStringLiteral("/\u200b")));
    m_message->setStyleSheet(error ? QStringLiteral("color: #a4161a; font-weight: bold;")
                                   : QString());
}

StaticDetectionSettings StaticPage::detectionSettings() const
{
    StaticDetectionSettings s;
    s.initStaticSeconds = m_initStatic->value();
    s.windowSeconds = m_window->value();
    s.thresholdFactor = m_threshold->value();
    s.minDurationSeconds = m_minDuration->value();
    return s;
}

GravityNormSettings StaticPage::fitSettings() const
{
    GravityNormSettings s;
    s.model = static_cast<NormModel>(m_model->currentData().toInt());
    s.loss = static_cast<RobustLoss>(m_loss->currentData().toInt());
    s.gravity = m_gravity->value();
    return s;
}

std::vector<Vec3> StaticPage::poseMeans() const
{
    std::vector<Vec3> means;
    for (const StaticInterval &iv : m_intervals)
        means.push_back(iv.mean);
    return means;
}

bool StaticPage::load(const QString &fileName)
{
    CsvReadResult csv;
    try {
        csv = readSamplesCsv(fileName.toStdString());
    } catch (const InputError &e) {
        setMessage(tr("Cannot read the recording: %1").arg(inputErrorText(e)), true);
        return false;
    } catch (const std::exception &e) { // bad_alloc on a huge file
        setMessage(tr("Cannot read the recording: %1").arg(QString::fromStdString(e.what())), true);
        return false;
    }
    if (csv.samples.size() < 8) {
        setMessage(tr("%1 holds only %2 samples: too short for static detection.")
                       .arg(fileName)
                       .arg(csv.samples.size()),
                   true);
        return false;
    }
    m_fileName = fileName;
    m_samples = std::move(csv.samples);
    const double step = medianTimeStep(m_samples.t, 0, m_samples.size());
    for (QDoubleSpinBox *s : {m_begin, m_end}) {
        s->setRange(m_samples.t.front(), m_samples.t.back());
        s->setSingleStep(step > 0.0 ? step : 0.01);
    }
    m_fileLabel->setText(tr("%1: %2 samples, %3 s to %4 s.")
                             .arg(QFileInfo(fileName).fileName())
                             .arg(m_samples.size())
                             .arg(number(m_samples.t.front()), number(m_samples.t.back())));
    m_allan.reset();
    replaceChart(m_allanView, allanDeviationChart(AllanResult{}, QString()));
    m_allanLabel->clear();
    m_intervals.clear();
    intervalsChanged();
    const bool ok = detect();
    if (ok && !csv.notes.empty()) {
        setMessage(m_messageText + QLatin1Char(' ') + tr("Notes: %1").arg(diagnosisList(csv.notes)),
                   false);
    }
    return ok;
}

bool StaticPage::detect()
{
    if (m_samples.empty()) {
        setMessage(tr("Open a recording first."), true);
        return false;
    }
    StaticDetection det;
    try {
        det = detectStaticIntervals(m_samples, detectionSettings());
    } catch (const std::exception &e) {
        m_intervals.clear();
        intervalsChanged();
        setMessage(tr("Cannot detect static intervals: %1").arg(QString::fromStdString(e.what())),
                   true);
        return false;
    }
    m_intervals = det.intervals;
    m_selected = -1;
    intervalsChanged();
    setMessage(tr("%n static interval(s) detected.", nullptr, static_cast<int>(m_intervals.size())),
               false);
    return true;
}

void StaticPage::selectInterval(int index)
{
    m_selected = index >= 0 && index < static_cast<int>(m_intervals.size()) ? index : -1;
    if (m_selected >= 0) {
        const StaticInterval &iv = m_intervals[static_cast<std::size_t>(m_selected)];
        m_begin->setValue(iv.tBegin);
        m_end->setValue(iv.tEnd);
    }
    if (m_selected >= 0)
        m_table->selectRow(m_selected);
    else
        m_table->selectionModel()->clear();
    updateRecordingChart();
    updateEnabled();
}

bool StaticPage::editMade(const SpanCheck &check, double tBegin, double tEnd)
{
    switch (check.problem) {
    case SpanProblem::None:
        return true;
    case SpanProblem::EndNotAfterBegin:
        setMessage(tr("The interval's begin (%1 s) must be before its end (%2 s).")
                       .arg(number(tBegin), number(tEnd)),
                   true);
        return false;
    case SpanProblem::FewerThanTwoSamples:
        setMessage(tr("%1 s to %2 s holds fewer than 2 samples.").arg(number(tBegin), number(tEnd)),
                   true);
        return false;
    case SpanProblem::Overlaps: {
        const StaticInterval &o = m_intervals[check.overlapped];
        setMessage(tr("%1 s to %2 s overlaps interval %3 (%4 s to %5 s).")
                       .arg(number(tBegin), number(tEnd))
                       .arg(check.overlapped)
                       .arg(number(o.tBegin), number(o.tEnd)),
                   true);
        return false;
    }
    case SpanProblem::NoInterval:
        break;
    }
    setMessage(tr("Select an interval to move its edges."), true);
    return false;
}

bool StaticPage::moveSelectedEdges(double tBegin, double tEnd)
{
    if (m_selected < 0) {
        setMessage(tr("Select an interval to move its edges."), true);
        return false;
    }
    const int selected = m_selected;
    if (!editMade(moveIntervalEdges(m_samples, m_intervals, static_cast<std::size_t>(selected),
                                    tBegin, tEnd),
                  tBegin, tEnd))
        return false;
    intervalsChanged(); // order is kept: the interval cannot cross a neighbour
    selectInterval(selected);
    const StaticInterval &iv = m_intervals[static_cast<std::size_t>(selected)];
    setMessage(tr("Interval %1 now spans %2 s to %3 s (%4 samples).")
                   .arg(selected)
                   .arg(number(iv.tBegin), number(iv.tEnd))
                   .arg(iv.count()),
               false);
    return true;
}

bool StaticPage::addInterval(double tBegin, double tEnd)
{
    if (m_samples.empty()) {
        setMessage(tr("Open a recording first."), true);
        return false;
    }
    std::size_t at = 0;
    if (!editMade(insertInterval(m_samples, m_intervals, tBegin, tEnd, at), tBegin, tEnd))
        return false;
    const int index = static_cast<int>(at);
    intervalsChanged();
    selectInterval(index);
    setMessage(tr("Interval %1 added (%2 samples).").arg(index).arg(m_intervals[at].count()),
               false);
    return true;
}

bool StaticPage::removeSelected()
{
    if (m_selected < 0) {
        setMessage(tr("Select an interval to remove."), true);
        return false;
    }
    const int removed = m_selected;
    m_intervals.erase(m_intervals.begin() + removed);
    intervalsChanged();
    selectInterval(std::min(removed, static_cast<int>(m_intervals.size()) - 1));
    setMessage(tr("Interval %1 removed.").arg(removed), false);
    return true;
}

void StaticPage::intervalsChanged()
{
    if (m_outcome)
        m_fitLabel->setText(tr("The intervals changed: fit again."));
    m_outcome.reset();
    m_coefficients.reset();
    if (m_selected >= static_cast<int>(m_intervals.size()))
        m_selected = -1;
    updateIntervalTable();
    updateParameterTable();
    updateDiagnosis();
    updateRecordingChart();
    updateEnabled();
}

void StaticPage::updateIntervalTable()
{
    m_intervalModel->setIntervals(m_intervals,
                                  m_outcome ? m_outcome->fit.residuals : std::vector<double>{});
    m_table->resizeColumnsToContents();
    if (m_selected >= 0)
        m_table->selectRow(m_selected);
}

void StaticPage::updateDiagnosis()
{
    const NormModel model = fitSettings().model;
    m_diagnosis = diagnosePoses(poseMeans(), parameterCount(model));
    QString text;
    if (model == NormModel::Quadratic)
        text = tr("Gravity norms cannot determine the quadratic model: use the linear model, or "
                  "add known-orientation and slide trials (accelcal fit).");
    else if (m_diagnosis.sufficient)
        text = tr("%1 poses, %2 distinct orientations (%3 needed): enough for this model.")
                   .arg(m_diagnosis.poses)
                   .arg(m_diagnosis.distinctOrientations)
                   .arg(m_diagnosis.required);
    else
        text = tr("Not enough poses (%1 distinct orientations of %2 needed): %3")
                   .arg(m_diagnosis.distinctOrientations)
                   .arg(m_diagnosis.required)
                   .arg(diagnosisText(m_diagnosis.message));
    // Enough to fit is not enough to cross-validate (e.g. 10 poses for the linear model): say
    // what to add, in the words static-fit prints (core: crossValidationAdvice).
    bool validated = true;
    if (model != NormModel::Quadratic && m_diagnosis.sufficient) {
        const CrossValidationAdvice advice = crossValidationAdvice(poseMeans(), model);
        validated = !advice.needed;
        if (advice.needed)
            text += QLatin1Char(' ') +
                    tr("It cannot be cross-validated yet: %1").arg(diagnosisText(advice.message));
    }
    m_diagnosisLabel->setText(text);
    const bool good = m_diagnosis.sufficient && model != NormModel::Quadratic;
    m_diagnosisLabel->setStyleSheet(
        good ? (validated ? QStringLiteral("color: #1b6b2a;") : QStringLiteral("color: #8a5a00;"))
             : QStringLiteral("color: #a4161a;"));
}

void StaticPage::updateParameterTable()
{
    m_params->setRowCount(0);
    if (!m_outcome)
        return;
    const GravityNormFit &fit = m_outcome->fit;
    const Mat3 T = fit.sensor.T();
    const Vec3 b = fit.sensor.b();
    struct Row
    {
        QString name;
        double value, sigma;
    };
    std::vector<Row> rows;
    for (int r = 0; r < 3; ++r)
        for (int c = r; c < 3; ++c) // upper triangular gauge: the rest is zero by definition
            rows.push_back({QStringLiteral("T%1%2").arg(r + 1).arg(c + 1), T(r, c),
                            fit.sigma(r, theta_cols::T + c)});
    for (int r = 0; r < 3; ++r)
        rows.push_back({QStringLiteral("b%1 (m/s²)").arg(QLatin1Char(static_cast<char>('x' + r))),
                        b(r), fit.sigma(r, theta_cols::b)});
    m_params->setRowCount(static_cast<int>(rows.size()));
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
        const Row &row = rows[static_cast<std::size_t>(i)];
        m_params->setItem(i, 0, new QTableWidgetItem(row.name));
        m_params->setItem(i, 1, new QTableWidgetItem(number(row.value, 8)));
        m_params->setItem(i, 2, new QTableWidgetItem(number(row.sigma, 3)));
    }
    m_params->resizeColumnsToContents();
}

void StaticPage::updateRecordingChart()
{
    replaceChart(m_recordingView, staticIntervalsChart(m_samples, m_intervals, m_selected));
}

void StaticPage::updateEnabled()
{
    const bool loaded = !m_samples.empty();
    m_detectButton->setEnabled(loaded);
    m_addButton->setEnabled(loaded);
    m_applyEdges->setEnabled(m_selected >= 0);
    m_removeButton->setEnabled(m_selected >= 0);
    m_allanButton->setEnabled(m_selected >= 0);
    m_fitButton->setEnabled(!m_intervals.empty());
    m_exportButton->setEnabled(m_outcome.has_value());
}

QString StaticPage::notValid() const
{
    return m_outcome ? diagnosisList(m_outcome->inconsistencies) : QString();
}

bool StaticPage::fit()
{
    // As static-fit: the same use case checks and refuses a wrong calibration (not converged, a
    // sensitivity far from the poses' own scale, or poses that disagree) and builds the file.
    GravityNormRequest request;
    request.fit = fitSettings();
    request.sensorId = QFileInfo(m_fileName).completeBaseName().toStdString();
    GravityNormOutcome out =
        runGravityNormFit(m_intervals, medianTimeStep(m_samples.t, 0, m_samples.size()), request);
    m_outcome.reset();
    m_coefficients = gravityNormCoefficientsOf(out, m_intervals, request);
    if (out.refusal.empty())
        m_outcome = std::move(out);
    m_forceBox->setChecked(false);
    m_forceBox->setVisible(!notValid().isEmpty());
    updateParameterTable();
    updateIntervalTable();
    updateEnabled();
    if (!m_outcome) {
        m_fitLabel->setText(tr("Not determined."));
        setMessage(tr("The fit was refused: %1").arg(diagnosisText(out.refusal)), true);
        return false;
    }
    const GravityNormFit &f = m_outcome->fit;
    m_fitLabel->setText(tr("%1 model: residual RMS %2 m/s² over %3 poses (uncalibrated spread %4 "
                           "m/s²), condition %5, %6 iterations.")
                            .arg(diagnosisWord(toString(f.model)))
                            .arg(number(f.rms, 4))
                            .arg(f.residuals.size())
                            .arg(number(f.rawNormSpread, 4), number(f.condition, 3))
                            .arg(f.iterations));
    if (!notValid().isEmpty()) {
        setMessage(tr("Not a valid calibration: %1. Export is refused; redo those poses, or tick "
                      "“Export anyway” to write it marked as not valid.")
                       .arg(notValid()),
                   true);
        return false;
    }
    setMessage(tr("Fitted."), false);
    return true;
}

bool StaticPage::exportCoefficients(const QString &fileName)
{
    if (!m_outcome || !m_coefficients) {
        setMessage(tr("There is no fit to export: fit first."), true);
        return false;
    }
    if (!notValid().isEmpty() && !m_forceBox->isChecked()) {
        setMessage(tr("Refused: not a valid calibration: %1. Nothing was written to %2.")
                       .arg(notValid(), QFileInfo(fileName).fileName()),
                   true);
        return false;
    }
    // The file runGravityNormFit() made, marked when forced: `static-fit -o` writes the same.
    const CoefficientsFile &file = *m_coefficients;
    QString error;
    if (!writeCoefficientsFile(fileName, file, error)) {
        setMessage(tr("Cannot write the coefficients: %1").arg(error), true);
        return false;
    }
    if (!file.forced.isEmpty()) {
        setMessage(tr("Written to %1, marked NOT A VALID CALIBRATION.")
                       .arg(QFileInfo(fileName).fileName()),
                   true);
        return true;
    }
    setMessage(tr("Coefficients written to %1.").arg(QFileInfo(fileName).fileName()), false);
    return true;
}

bool StaticPage::computeAllan()
{
    if (m_selected < 0) {
        setMessage(tr("Select a static interval for the Allan deviation."), true);
        return false;
    }
    const StaticInterval &iv = m_intervals[static_cast<std::size_t>(m_selected)];
    const std::vector<Vec3> y(m_samples.e.begin() + static_cast<long>(iv.begin),
                              m_samples.e.begin() + static_cast<long>(iv.end));
    if (y.size() < 8) {
        setMessage(tr("Interval %1 holds %2 samples; the Allan deviation needs at least 8.")
                       .arg(m_selected)
                       .arg(y.size()),
                   true);
        return false;
    }
    try {
        m_allan = allanDeviation(y, medianTimeStep(m_samples.t, iv.begin, iv.end));
    } catch (const std::exception &e) {
        setMessage(
            tr("Cannot compute the Allan deviation: %1").arg(QString::fromStdString(e.what())),
            true);
        return false;
    }
    replaceChart(m_allanView, allanDeviationChart(*m_allan, tr("raw units")));
    const Vec3 &n = m_allan->whiteNoiseDensity;
    const Vec3 &b = m_allan->biasInstability;
    m_allanLabel->setText(tr("Interval %1 (%2 s): white-noise density %3, %4, %5 raw/√Hz; bias "
                             "instability %6, %7, %8 raw.")
                              .arg(m_selected)
                              .arg(QLocale().toString(iv.duration(), 'f', 1))
                              .arg(number(n.x(), 3), number(n.y(), 3), number(n.z(), 3))
                              .arg(number(b.x(), 3), number(b.y(), 3), number(b.z(), 3)));
    m_tabs->setCurrentWidget(m_allanView);
    setMessage(tr("Allan deviation of interval %1 computed.").arg(m_selected), false);
    return true;
}

void StaticPage::open()
{
    const QString f = QFileDialog::getOpenFileName(this, tr("Open recording"), QString(),
                                                   tr("Recordings (*.csv *.txt);;All files (*)"));
    if (!f.isEmpty())
        load(f);
}

void StaticPage::save()
{
    const QString f = QFileDialog::getSaveFileName(this, tr("Export coefficients"),
                                                   QStringLiteral("coefficients.json"),
                                                   tr("Coefficients (*.json)"));
    if (!f.isEmpty())
        exportCoefficients(f);
}

} // namespace accelcal::ui
