#include "ui/wizard/fit_page.h"

#include "adapters/usecase/calibration_history.h"
#include "ui/report/change_text.h"

#include "ui/charts/charts.h"
#include "ui/i18n/diagnosis_text.h"
#include "ui/i18n/language.h"
#include "ui/number_text.h"
#include "ui/report/datasheet_table.h"
#include "ui/report/uncertainty_table.h"
#include "ui/spin_range.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/fit_runner.h"
#include "ui/wizard/refusal_panel.h"

#include "adapters/formats/noise_json.h"
#include "core/base/input_error.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QScatterSeries>
#include <QScrollArea>
#include <QSettings>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>

namespace accelcal::ui {

FitPage::FitPage(WizardContext &ctx, QWidget *parent) : QWizardPage(parent), m_ctx(ctx)
{
    setTitle(tr("Fit"));
    setSubTitle(tr("The calibration fitted to the recorded trials, with 1σ uncertainties."));
    m_runner = new FitRunner(this);
    m_progress = new QProgressBar;
    // Qt 6.4's Fusion style draws no text on a partly filled right-to-left bar.
    m_progress->setLayoutDirection(Qt::LeftToRight);
    m_progress->setTextVisible(true);
    m_summary = new QLabel;
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // A long diagnosis scrolls instead of squeezing the coefficients and the chart.
    const RefusalPanel refusal = makeRefusalPanel(130);
    m_refusal = refusal.label;
    m_refusalScroll = refusal.scroll;
    m_table = new QTableWidget(10, 3);
    m_table->setHorizontalHeaderLabels({tr("x"), tr("y"), tr("z")});
    m_table->setVerticalHeaderLabels({tr("T row x"), tr("T row y"), tr("T row z"), tr("A row x"),
                                      tr("A row y"), tr("A row z"), tr("S row x"), tr("S row y"),
                                      tr("S row z"), tr("b")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setToolTip(tr("Coefficients in raw units (T: m/s² per unit, b: m/s²) ± 1σ"));
    m_datasheet = new QTableWidget(0, 5);
    // The numbers as wide as they are, the figure names wrapped in a narrower column, the limits
    // in what is left: all eight figures show without scrolling.
    m_datasheet->setWordWrap(true);
    m_datasheet->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_datasheet->horizontalHeader()->setStretchLastSection(true);
    m_datasheet->verticalHeader()->hide();
    m_datasheet->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_datasheet->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_datasheet->setToolTip(tr("The calibration in the units of the sensor's datasheet, per "
                               "sensor axis, ± 1σ; red: outside the part's datasheet limit"));
    m_datasheetNotes = new QLabel;
    m_datasheetNotes->setWordWrap(true);
    m_datasheetNotes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_uncertainty = new QTableWidget(0, 4);
    // The quantities in the room the numbers leave: every row on one line, all in view.
    m_uncertainty->setWordWrap(true);
    m_uncertainty->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_uncertainty->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_uncertainty->verticalHeader()->hide();
    m_uncertainty->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_uncertainty->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_uncertainty->setToolTip(
        tr("The expanded uncertainty (k = 2, GUM) of the calibrated output per fixture axis, in "
           "mg, from the parameter covariance and the model error; the budget: each source's "
           "share of u_c² at 1 g"));
    m_uncertaintyWarning = new QLabel;
    m_uncertaintyWarning->setWordWrap(true);
    m_uncertaintyWarning->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_uncertaintyWarning->setStyleSheet(QStringLiteral("color:#d62728; font-weight:bold"));
    m_uncertaintyWarning->hide();
    m_uncertaintyNotes = new QLabel;
    m_uncertaintyNotes->setWordWrap(true);
    m_uncertaintyNotes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *uncertaintyTab = new QWidget;
    auto *uncertaintyLayout = new QVBoxLayout(uncertaintyTab);
    uncertaintyLayout->setContentsMargins(0, 0, 0, 0);
    uncertaintyLayout->addWidget(m_uncertainty, 1);
    uncertaintyLayout->addWidget(m_uncertaintyWarning);
    m_tabs = new QTabWidget;
    m_tabs->addTab(m_datasheet, tr("&Datasheet units"));
    m_tabs->addTab(m_table, tr("Ra&w coefficients"));
    m_tabs->addTab(uncertaintyTab, tr("&Uncertainty (k = 2)"));
    m_history = new QLabel;
    m_history->setWordWrap(true);
    m_history->setAlignment(Qt::AlignTop | Qt::AlignLeading);
    m_history->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *historyScroll = new QScrollArea;
    historyScroll->setWidgetResizable(true);
    historyScroll->setWidget(m_history);
    m_tabs->addTab(historyScroll, tr("&History"));
    auto *chart = new QChart;
    localizeNumbers(*chart);
    chart->setTitle(tr("Normalised residual per trial (flagged above 3)"));
    chart->legend()->setAlignment(Qt::AlignBottom);
    m_chart = new QChartView(chart);
    m_chart->setMinimumHeight(200);
    m_chart->setToolTip(tr("How well each trial agrees with the fit; flagged trials in red"));
    m_flagged = new QListWidget;
    m_flagged->setToolTip(tr("Trials whose residual exceeds 3σ"));
    m_flagged->setMaximumHeight(90);
    m_redo = new QPushButton(tr("&Redo flagged trial"));
    m_redo->setToolTip(tr("Go back and record the selected flagged trial again"));
    m_redo->setEnabled(false);
    m_undetermined = new QLabel;
    m_undetermined->setWordWrap(true);
    m_tick = new QTimer(this);
    m_tick->setInterval(100);
    m_jointBox = new QCheckBox(tr("&Uncertain fixture (joint mode)"));
    m_jointBox->setToolTip(
        tr("Adds a gravity-norm row at every rest and the slides' displacement magnitudes, which "
           "do not depend on how well the fixture is placed, and states the fixture's precision "
           "as a prior instead of estimating it; reports how much the result depends on it."));
    m_prior = new QDoubleSpinBox;
    m_prior->setDecimals(2);
    setSpinRange(m_prior, fit_ranges::jointPriorDeg); // as accelcal fit --joint takes it
    m_prior->setSingleStep(0.05);
    m_prior->setSuffix(tr(" °"));
    m_prior->setToolTip(tr("How well the fixture places the sensor: 1σ per axis, in degrees"));
    m_refit = new QPushButton(tr("Re&fit"));
    m_sensitivity = new QLabel;
    m_sensitivity->setWordWrap(true);
    m_sensitivity->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_sensitivity->hide();
    m_model = new QComboBox;
    // Item data: the --model names (toString(ModelChoice)), as the settings keep them.
    for (const auto &[choice, label] : {std::pair{ModelChoice::Auto, tr("richest determined")},
                                        std::pair{ModelChoice::Linear, tr("linear")},
                                        std::pair{ModelChoice::Quadratic, tr("quadratic")}})
        m_model->addItem(label, QString::fromStdString(toString(choice)));
    m_model->setToolTip(tr("Which model to fit (accelcal fit --model)"));
    m_robust = new QCheckBox(tr("R&obust"));
    m_robust->setToolTip(tr("Down-weight trials with large residuals (accelcal fit --robust)"));
    m_caliper = new QDoubleSpinBox;
    m_caliper->setDecimals(3);
    setSpinRange(m_caliper, fit_ranges::caliperMm);
    m_caliper->setSingleStep(0.01);
    m_caliper->setSuffix(tr(" mm"));
    m_caliper->setToolTip(tr("The caliper's resolution, used as its 1σ (accelcal fit "
                             "--caliper-resolution)"));
    m_noise = new QLineEdit;
    m_target = new QDoubleSpinBox;
    m_target->setDecimals(2);
    setSpinRange(m_target, fit_ranges::requireUMg);
    m_target->setMinimum(0.0); // "none"
    m_target->setSingleStep(0.5);
    m_target->setSuffix(tr(" mg"));
    m_target->setSpecialValueText(tr("none"));
    m_target->setToolTip(tr("A precision target: the largest expanded uncertainty U (k = 2) at 1 g "
                            "the calibration may have to be exported, in milli-g (accelcal fit "
                            "--require-u). None: a consistent calibration is exported with its "
                            "U, whatever it is"));
    m_noise->setPlaceholderText(tr("none: each rest's own variance"));
    m_noise->setToolTip(tr("A noise model from accelcal noise --json (raw units): the rest means' "
                           "and integrals' σ come from it (accelcal fit --noise)"));
    m_noiseBrowse = new QPushButton(tr("&Browse…"));
    const FitOptions defaults;
    const auto setting = [this](const char *key, const QVariant &fallback) {
        return m_ctx.settings ? m_ctx.settings->value(QLatin1String(key), fallback) : fallback;
    };
    m_jointBox->setChecked(setting("fit/joint", false).toBool());
    m_prior->setValue(setting("fit/fixturePrecisionDeg", 0.1).toDouble());
    m_model->setCurrentIndex(
        std::max(0, m_model->findData(setting("fit/model", m_model->itemData(0)))));
    m_robust->setChecked(setting("fit/robust", defaults.robust).toBool());
    m_caliper->setValue(setting("fit/caliperMm", defaults.caliperSigmaMm).toDouble());
    m_target->setValue(setting("fit/requireUMg", 0.0).toDouble());
    m_noise->setText(setting("fit/noiseModel", QString()).toString());
    m_prior->setEnabled(m_jointBox->isChecked());
    auto *mode = new QHBoxLayout;
    mode->addWidget(m_jointBox);
    mode->addWidget(new QLabel(tr("Fixture precision:")));
    mode->addWidget(m_prior);
    mode->addWidget(m_refit);
    mode->addStretch(1);
    auto *options = new QHBoxLayout;
    auto *modelLabel = new QLabel(tr("&Model:"));
    modelLabel->setBuddy(m_model);
    options->addWidget(modelLabel);
    options->addWidget(m_model);
    options->addWidget(m_robust);
    auto *caliperLabel = new QLabel(tr("&Caliper 1σ:"));
    caliperLabel->setBuddy(m_caliper);
    options->addWidget(caliperLabel);
    options->addWidget(m_caliper);
    auto *targetLabel = new QLabel(tr("&Target U:"));
    targetLabel->setBuddy(m_target);
    options->addWidget(targetLabel);
    options->addWidget(m_target);
    auto *noiseLabel = new QLabel(tr("&Noise model:"));
    noiseLabel->setBuddy(m_noise);
    options->addWidget(noiseLabel);
    options->addWidget(m_noise, 1);
    options->addWidget(m_noiseBrowse);

    auto *grid = new QGridLayout(this);
    grid->addLayout(mode, 0, 0, 1, 2);
    grid->addLayout(options, 1, 0, 1, 2);
    grid->addWidget(m_progress, 2, 0, 1, 2);
    grid->addWidget(m_summary, 3, 0, 1, 2);
    grid->addWidget(m_refusalScroll, 4, 0, 1, 2);
    grid->addWidget(m_tabs, 5, 0);
    grid->addWidget(m_chart, 5, 1);
    grid->addWidget(m_flagged, 6, 0);
    grid->addWidget(m_redo, 6, 1, Qt::AlignLeft | Qt::AlignTop);
    // The texts under the results scroll, so that a long sensitivity table or list of what is
    // undetermined does not squeeze the coefficients and the chart.
    auto *notes = new QWidget;
    auto *notesLayout = new QVBoxLayout(notes);
    notesLayout->setContentsMargins(0, 0, 0, 0);
    notesLayout->addWidget(m_datasheetNotes);
    notesLayout->addWidget(m_uncertaintyNotes);
    notesLayout->addWidget(m_sensitivity);
    notesLayout->addWidget(m_undetermined);
    notesLayout->addStretch(1);
    auto *scroll = new QScrollArea;
    scroll->setWidget(notes);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumHeight(160);
    scroll->setMaximumHeight(260);
    grid->addWidget(scroll, 7, 0, 1, 2);
    grid->setColumnStretch(0, 5); // the figures and coefficients need the room more than the chart
    grid->setColumnStretch(1, 2);
    grid->setRowStretch(5, 1);

    connect(m_jointBox, &QCheckBox::toggled, m_prior, &QWidget::setEnabled);
    connect(m_refit, &QPushButton::clicked, this, [this] {
        saveOptions();
        startFit();
    });
    connect(m_noiseBrowse, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(
            this, tr("Noise model"), m_noise->text(), tr("Noise model (*.json);;All files (*)"));
        if (!file.isEmpty())
            m_noise->setText(file);
    });

    connect(m_runner, &FitRunner::finished, this, &FitPage::showResult);
    connect(m_flagged, &QListWidget::currentRowChanged, this,
            [this](int row) { m_redo->setEnabled(row >= 0); });
    connect(m_redo, &QPushButton::clicked, this, [this] {
        const QListWidgetItem *item = m_flagged->currentItem();
        if (item)
            static_cast<CalibrationWizard *>(wizard())->redoFromFit(
                item->data(Qt::UserRole).toString().toStdString());
    });
    connect(m_tick, &QTimer::timeout, this,
            [this] { m_progress->setValue((m_progress->value() + 5) % 100); });
}

void FitPage::initializePage()
{
    startFit();
}

void FitPage::startFit()
{
    if (m_runner->isRunning())
        return;
    m_ctx.clearFit();
    m_summary->setText(tr("Fitting %1 trials from %2 …")
                           .arg(m_ctx.store.info().trials.size())
                           .arg(m_ctx.store.manifestPath()));
    m_progress->setRange(0, 100);
    m_progress->setValue(0);
    m_progress->setFormat(tr("fitting…"));
    m_progress->show();
    m_tick->start();
    m_flagged->clear();
    m_refusal->clear();
    m_refusalScroll->hide();
    m_undetermined->clear();
    m_datasheet->setRowCount(0);
    m_datasheetNotes->clear();
    m_uncertainty->setRowCount(0);
    m_uncertaintyWarning->clear();
    m_uncertaintyWarning->hide();
    m_uncertaintyNotes->clear();
    m_sensitivity->clear();
    m_sensitivity->hide();
    m_refit->setEnabled(false);
    SessionFitRequest request;
    QString error;
    if (!this->request(request, error)) {
        m_tick->stop();
        m_progress->hide();
        m_summary->setText(tr("Not fitted: %1").arg(leftToRight(error)));
        m_refit->setEnabled(true);
        Q_EMIT completeChanged();
        return;
    }
    m_ctx.request = request;
    m_ctx.noiseFile = m_noise->text().trimmed();
    m_runner->start(m_ctx.store.manifestPath(), request);
    Q_EMIT completeChanged();
}

bool FitPage::request(SessionFitRequest &out, QString &error) const
{
    out = SessionFitRequest{};
    // The items hold the names parseModelChoice() reads: it cannot fail here.
    parseModelChoice(m_model->currentData().toString().toStdString(), out.fit.model);
    out.fit.robust = m_robust->isChecked();
    out.fit.caliperSigmaMm = m_caliper->value();
    out.fit.requireUMg = m_target->value();
    const QString noise = m_noise->text().trimmed();
    if (!noise.isEmpty()) {
        try {
            out.fit.noise = readNoiseModelFile(noise);
        } catch (const InputError &e) {
            error = inputErrorText(e);
            return false;
        }
    }
    if (m_jointBox->isChecked())
        out.jointPriorDeg = m_prior->value();
    return true;
}

void FitPage::saveOptions() const
{
    if (!m_ctx.settings)
        return;
    m_ctx.settings->setValue(QStringLiteral("fit/joint"), m_jointBox->isChecked());
    m_ctx.settings->setValue(QStringLiteral("fit/fixturePrecisionDeg"), m_prior->value());
    m_ctx.settings->setValue(QStringLiteral("fit/model"), m_model->currentData());
    m_ctx.settings->setValue(QStringLiteral("fit/robust"), m_robust->isChecked());
    m_ctx.settings->setValue(QStringLiteral("fit/caliperMm"), m_caliper->value());
    m_ctx.settings->setValue(QStringLiteral("fit/requireUMg"), m_target->value());
    m_ctx.settings->setValue(QStringLiteral("fit/noiseModel"), m_noise->text().trimmed());
}

bool FitPage::isRunning() const
{
    return m_runner->isRunning();
}

bool FitPage::isComplete() const
{
    return m_ctx.fit && m_ctx.fit->determined;
}

void FitPage::showResult()
{
    m_tick->stop();
    m_progress->setValue(100);
    const FitOutcome &o = m_runner->outcome();
    m_progress->setFormat(tr("done in %1 s").arg(localNumber(o.seconds, 'f', 2)));
    if (!o.loaded) {
        m_summary->setText(tr("The session could not be read: %1").arg(o.error));
        Q_EMIT fitFinished();
        return;
    }
    m_refit->setEnabled(true);
    m_ctx.fit = o.fit;
    m_ctx.joint = o.joint;
    m_ctx.coefficients = o.coefficients;
    if (o.joint)
        showSensitivity(*o.joint);
    const FitResult &f = o.fit;
    int rejected = 0;
    QString rejectedText;
    for (const TrialFit &t : f.trials)
        if (!t.used) {
            ++rejected;
            rejectedText += tr("\nrejected %1: %2")
                                .arg(QString::fromStdString(t.id), diagnosisText(t.rejectReason));
        }
    for (const std::string &w : o.warnings) // as `accelcal fit` warns on stderr
        rejectedText += QStringLiteral("\n") + leftToRight(QString::fromStdString(w));
    // The headline of the expanded uncertainty (the table is on its tab) and the temperature
    // it holds over.
    QString uncertaintyText;
    if (o.uncertainty && o.uncertainty->valid)
        uncertaintyText =
            QStringLiteral("\n") +
            tr("Expanded uncertainty U (k = %5) at 1 g, worst: x %1 mg, y %2 mg, z %3 mg. %4")
                .arg(leftToRight(worstAtOneG(*o.uncertainty, 0, pageLocale())),
                     leftToRight(worstAtOneG(*o.uncertainty, 1, pageLocale())),
                     leftToRight(worstAtOneG(*o.uncertainty, 2, pageLocale())),
                     restTemperatureText(o.temperature, pageLocale()),
                     pageLocale().toString(o.uncertainty->coverageFactor, 'g', 3));
    if (f.determined)
        m_summary->setText(
            tr("Model: %1, %2 trials used, condition %3; static rms %4 m/s², displacement rms "
               "%5 mm, χ²/dof %6.")
                .arg(diagnosisWord(describe(f.variant)))
                .arg(f.usedTrials)
                .arg(f.condition, 0, 'g', 3)
                .arg(f.rmsStaticMps2, 0, 'g', 3)
                .arg(f.rmsDisplacementMm, 0, 'g', 3)
                .arg(f.dof > 0 ? f.chi2 / f.dof : 0.0, 0, 'f', 2) +
            uncertaintyText + rejectedText);
    else
        m_summary->setText(
            tr("NOT DETERMINED: %1 Nothing can be exported yet.").arg(diagnosisText(f.refusal)) +
            rejectedText);
    if (f.determined && !f.exportable()) {
        QStringList redo;
        for (const std::string &id : f.redo)
            redo << QString::fromStdString(id);
        m_refusal->setText(
            tr("NOT A VALID CALIBRATION: the export page will not write it unless you tick "
               "“Export anyway (not a valid calibration)”.") +
            (redo.isEmpty() ? QString()
                            : QStringLiteral("\n") +
                                  tr("Redo first: %1.").arg(redo.join(QStringLiteral(", ")))) +
            QStringLiteral("\n") + whyNotExportableText(f));
        m_refusalScroll->show();
    }
    fillTable();
    fillDatasheet(o);
    fillUncertainty(o);
    fillChart();
    fillHistory(o);
    // The trials to redo first can be redone from the list, like the flagged ones.
    for (const std::string &id : f.redo) {
        const auto it = std::find_if(f.trials.begin(), f.trials.end(),
                                     [&](const TrialFit &t) { return t.id == id; });
        if (it != f.trials.end() && it->used && it->flagged)
            continue; // listed below with its residual
        auto *item = new QListWidgetItem(
            tr("%1: disagrees with the other trials — redo it").arg(QString::fromStdString(id)));
        item->setData(Qt::UserRole, QString::fromStdString(id));
        m_flagged->addItem(item);
    }
    for (const TrialFit &t : f.trials)
        if (t.used && t.flagged) {
            auto *item =
                new QListWidgetItem(tr("%1: residual %2σ — redo it or check the caliper reading")
                                        .arg(QString::fromStdString(t.id))
                                        .arg(t.normalisedResidual, 0, 'f', 1));
            item->setData(Qt::UserRole, QString::fromStdString(t.id));
            m_flagged->addItem(item);
        }
    if (m_flagged->count() == 0)
        m_flagged->addItem(tr("No trial is flagged."));
    QString und;
    for (const Undetermined &u : f.undetermined)
        und += tr("Undetermined: %1 — %2; %3\n")
                   .arg(diagnosisText(u.what), diagnosisText(u.why), diagnosisText(u.advice));
    for (std::size_t i = 0; i < 3 && i < o.next.size(); ++i)
        und += tr("Add next (%1): %2\n").arg(i + 1).arg(diagnosisText(o.next[i].trial.instruction));
    if (und.isEmpty())
        und = tr("Every parameter of the model is determined by the trials.");
    m_undetermined->setText(und.trimmed());
    Q_EMIT completeChanged();
    Q_EMIT fitFinished();
}

void FitPage::showSensitivity(const JointResult &j)
{
    // The refits of the sensitivity study as a table in the page's language (the command line
    // prints formatSensitivityTable), numbers in the locale's digits; then the sentence.
    const auto cell = [](const QString &text) {
        return QStringLiteral("<td>%1</td>").arg(text.toHtmlEscaped());
    };
    QString rows = QStringLiteral("<tr>");
    const QString header[] = {
        //: joint mode's sensitivity table: the fixture prior of a refit (×0.25 … ×4)
        tr("prior"),
        //: joint mode's sensitivity table: that prior, degrees
        tr("°"),
        //: joint mode's sensitivity table: the largest change of the output on the 1 g sphere
        tr("max |Δf| on 1 g (m/s²)"),
        //: joint mode's sensitivity table: the largest change of a parameter, in its σ
        tr("max |Δθ|/σ"),
        //: joint mode's sensitivity table: the parameter that changed most
        tr("parameter")};
    for (const QString &h : header)
        rows += QStringLiteral("<th>%1</th>").arg(h.toHtmlEscaped());
    rows += QStringLiteral("</tr>");
    for (const PriorSensitivityRow &r : j.sensitivity.rows) {
        rows += QStringLiteral("<tr>") +
                cell(r.scale > 0.0 ? QStringLiteral("×") + localNumber(r.scale, 'g', 3)
                                   //: the refit of the sensitivity table without a prior
                                   : tr("no orientation rows")) +
                cell(r.scale > 0.0 ? localNumber(r.priorDeg, 'g', 3) : QStringLiteral("–"));
        if (!r.determined)
            rows +=
                QStringLiteral("<td colspan=\"3\">%1</td>")
                    //: a refit of the sensitivity table; %1: why it is not determined
                    .arg(tr("not determined: %1").arg(diagnosisText(r.refusal)).toHtmlEscaped());
        else
            rows += cell(localNumber(r.maxOutputChangeMps2, 'g', 3)) +
                    cell(localNumber(r.maxParameterChangeSigma, 'g', 3)) +
                    cell(leftToRight(QString::fromStdString(r.worstParameter)));
        rows += QStringLiteral("</tr>");
    }
    m_sensitivity->setTextFormat(Qt::RichText);
    m_sensitivity->setText(
        QStringLiteral("<p>%1</p>")
            .arg(tr("Joint mode, fixture prior %1°: %2 norm rows, %3 orientation rows, %4 slide "
                    "rows; gravity-norm rms %5 m/s².")
                     .arg(localNumber(m_ctx.request.jointPriorDeg.value_or(0.0), 'g', 3),
                          localNumber(j.normRows, 'f', 0), localNumber(j.orientationRows, 'f', 0),
                          localNumber(j.slideRows, 'f', 0), localNumber(j.rmsNormMps2, 'g', 3))
                     .toHtmlEscaped()) +
        QStringLiteral("<table cellspacing=\"0\" cellpadding=\"3\">%1</table><p>%2</p>")
            .arg(rows, diagnosisText(j.sensitivity.sentence).toHtmlEscaped()));
    m_sensitivity->show();
}

namespace {

/// "value ± σ", 6 and 2 significant digits, left to right in every layout.
QString plusMinus(double value, double sigma)
{
    return leftToRight(QStringLiteral("%1 ± %2").arg(value, 0, 'g', 6).arg(sigma, 0, 'g', 2));
}

} // namespace

void FitPage::fillTable()
{
    const FitResult &f = *m_ctx.fit;
    for (int block = 0; block < 3; ++block)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                const int col = block * 3 + c;
                const bool shown =
                    f.determined && (block == 0 || f.model.kind == ModelKind::Quadratic);
                m_table->setItem(
                    block * 3 + r, c,
                    new QTableWidgetItem(shown ? plusMinus(f.model.theta(r, col), f.sigma(r, col))
                                               : QStringLiteral("—")));
            }
    for (int r = 0; r < 3; ++r)
        m_table->setItem(9, r,
                         new QTableWidgetItem(f.determined
                                                  ? plusMinus(f.model.b()[r], f.sigma(r, 9))
                                                  : QStringLiteral("—")));
}

void FitPage::fillDatasheet(const FitOutcome &o)
{
    m_datasheet->setRowCount(0);
    if (!o.figures) {
        m_datasheetNotes->setText(tr("No datasheet figures: the fit is not determined."));
        return;
    }
    // What `accelcal fit` and the certificate state, with the session's nominal scale, gravity
    // and part (runSessionFit()).
    const DatasheetTable t = datasheetTable(*o.figures, pageLocale());
    m_datasheet->setHorizontalHeaderLabels(t.header);
    m_datasheet->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Interactive);
    m_datasheet->setColumnWidth(0, m_datasheet->fontMetrics().horizontalAdvance(QLatin1Char('x')) *
                                       24);
    m_datasheet->setRowCount(static_cast<int>(t.rows.size()));
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        for (int c = 0; c < t.rows[r].size(); ++c) {
            const bool number = c >= 1 && c <= 3;
            auto *item = new QTableWidgetItem(number ? leftToRight(t.rows[r][c]) : t.rows[r][c]);
            if (number && t.outside[r][static_cast<std::size_t>(c - 1)]) {
                item->setForeground(QColor(0xd6, 0x27, 0x28));
                QFont bold = item->font();
                bold.setBold(true);
                item->setFont(bold);
            }
            m_datasheet->setItem(static_cast<int>(r), c, item);
        }
    QString html = QStringLiteral("<p>%1</p>").arg(t.caption.toHtmlEscaped());
    if (!t.nonOrthogonality.isEmpty())
        html += QStringLiteral("<p>%1</p>").arg(t.nonOrthogonality.toHtmlEscaped());
    for (const QString &n : t.notes)
        html += (t.anyOutside ? QStringLiteral("<p style=\"color:#d62728\"><b>%1</b></p>")
                              : QStringLiteral("<p>%1</p>"))
                    .arg(n.toHtmlEscaped());
    m_datasheetNotes->setTextFormat(Qt::RichText);
    m_datasheetNotes->setText(html);
}

void FitPage::fillUncertainty(const FitOutcome &o)
{
    m_uncertainty->setRowCount(0);
    m_uncertaintyWarning->clear();
    m_uncertaintyWarning->hide();
    if (!o.fit.determined) {
        m_uncertaintyNotes->setText(tr("No expanded uncertainty: the fit is not determined."));
        return;
    }
    // The function the certificate uses; numbers as on the datasheet tab.
    const UncertaintyTable t = uncertaintyTable(
        o.uncertainty ? *o.uncertainty : ExpandedUncertainty{}, o.temperature, pageLocale());
    m_uncertainty->setHorizontalHeaderLabels(t.header);
    m_uncertainty->setRowCount(static_cast<int>(t.rows.size()));
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        for (int c = 0; c < t.rows[r].size(); ++c)
            m_uncertainty->setItem(
                static_cast<int>(r), c,
                new QTableWidgetItem(c >= 1 ? leftToRight(t.rows[r][c]) : t.rows[r][c]));
    if (!t.notValid.isEmpty()) {
        m_uncertaintyWarning->setText(t.notValid);
        m_uncertaintyWarning->show();
    }
    QString html = QStringLiteral("<p>%1</p>").arg(t.caption.toHtmlEscaped());
    html += QStringLiteral("<p>%1</p>").arg(t.temperature.toHtmlEscaped());
    if (t.valid) {
        // One raw sample's noise and a single-sample reading's U: not part of U, so here rather
        // than in the table.
        QStringList reading;
        for (const QStringList &row : t.readingRows)
            reading << tr("%1: x %2 mg, y %3 mg, z %4 mg.")
                           .arg(row[0], leftToRight(row[1]), leftToRight(row[2]),
                                leftToRight(row[3]));
        html +=
            QStringLiteral("<p>%1 %2</p>")
                .arg(reading.join(QLatin1Char(' ')).toHtmlEscaped(), t.sampleNoise.toHtmlEscaped());
    }
    m_uncertaintyNotes->setTextFormat(Qt::RichText);
    m_uncertaintyNotes->setText(html);
}

void FitPage::fillHistory(const FitOutcome &o)
{
    if (!o.coefficients) {
        m_history->setText(tr("No calibration to compare: the fit is not determined."));
        return;
    }
    const ChangeText t =
        previousCalibrationText(compareWithPrevious(*o.coefficients), o.coefficients->sensorId);
    QString text = t.headline;
    if (!t.lines.isEmpty())
        text += QStringLiteral("\n\n") + t.lines.join(QLatin1Char('\n'));
    for (const QString &s : {t.worstU, t.counts})
        if (!s.isEmpty())
            text += QStringLiteral("\n\n") + s;
    m_history->setText(text);
}

void FitPage::fillChart()
{
    QChart *chart = m_chart->chart();
    chart->removeAllSeries();
    for (QAbstractAxis *a : chart->axes()) {
        chart->removeAxis(a); // gives the axis back to us: a refit would leak the old ones
        delete a;
    }
    auto *ok = new QScatterSeries;
    ok->setName(tr("trial"));
    ok->setMarkerSize(7);
    auto *bad = new QScatterSeries;
    bad->setName(tr("flagged"));
    bad->setColor(QColor(0xd6, 0x27, 0x28));
    bad->setMarkerSize(9);
    double hi = 3.5;
    int n = 0;
    for (const TrialFit &t : m_ctx.fit->trials) {
        ++n;
        if (!t.used)
            continue;
        (t.flagged ? bad : ok)->append(n, t.normalisedResidual);
        hi = std::max(hi, t.normalisedResidual * 1.1);
    }
    chart->addSeries(ok);
    chart->addSeries(bad);
    auto *x = new QValueAxis;
    x->setRange(0, n + 1);
    x->setTitleText(tr("trial number"));
    x->setLabelFormat(QStringLiteral("%.0f")); // "%d" prints nothing with localizeNumbers (Qt 6.4)
    auto *y = new QValueAxis;
    y->setRange(0, hi);
    y->setTitleText(tr("normalised residual"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (QScatterSeries *s : {ok, bad}) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
}

} // namespace accelcal::ui
