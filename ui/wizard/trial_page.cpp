#include "ui/wizard/trial_page.h"

#include "adapters/acquire/sim_source.h"
#include "adapters/formats/session_json.h"
#include "core/signal/rail_displacement.h"
#include "ui/acquisition.h"
#include "ui/charts/analysis_charts.h"
#include "ui/charts/charts.h"
#include "ui/i18n/diagnosis_text.h"
#include "ui/i18n/language.h"
#include "ui/number_text.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/fit_runner.h"
#include "ui/wizard/placement_view.h"

#include <QChartView>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>

namespace accelcal::ui {

TrialPage::TrialPage(WizardContext &ctx, QWidget *parent)
    : QWizardPage(parent), m_ctx(ctx), m_noData(std::make_unique<QElapsedTimer>())
{
    setTitle(tr("Trials"));
    setSubTitle(tr("Mount the fixture as drawn, then follow the prompts. Enter starts a trial "
                   "and accepts the caliper reading."));
    build();
    connect(m_ctx.acq, &Acquisition::samplesArrived, this, &TrialPage::onSamples);
    connect(m_ctx.acq, &Acquisition::stateChanged, this, &TrialPage::onState);
    auto *timer = new QTimer(this);
    timer->setInterval(500);
    connect(timer, &QTimer::timeout, this, &TrialPage::checkTimeouts);
    timer->start();
    m_noData->start();
}

void TrialPage::build()
{
    m_view = new PlacementView;
    m_title = new QLabel;
    QFont big = m_title->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    big.setBold(true);
    m_title->setFont(big);
    m_title->setWordWrap(true);
    m_instruction = new QLabel;
    m_instruction->setWordWrap(true);
    m_lamp = new QLabel;
    m_lamp->setAlignment(Qt::AlignCenter);
    m_lamp->setMinimumHeight(34);
    m_lamp->setToolTip(tr("Green after at least 1 s of rest, detected from the data"));
    m_message = new QLabel;
    m_message->setWordWrap(true);
    m_fault = new QLabel;
    m_fault->setWordWrap(true);
    m_fault->setStyleSheet(QStringLiteral("background: #fff3cd; color: #664d03; padding: 4px;"));
    m_fault->hide();
    m_simulate = new QCheckBox(tr("The simulator performs the steps"));
    m_simulate->setChecked(true);
    m_simulate->setToolTip(tr("With the built-in simulated sensor: mount the pose and push "
                              "the carriage automatically"));
    m_simHint = new QLabel;
    m_start = new QPushButton(tr("&Start trial"));
    m_start->setToolTip(tr("The fixture is mounted as drawn: start watching for rest (Enter)"));
    m_caliper = new QDoubleSpinBox;
    m_caliper->setRange(0.0, kMaxDistanceMm);
    m_caliper->setDecimals(2);
    m_caliper->setSingleStep(0.01);
    m_caliper->setSuffix(tr(" mm"));
    m_caliper->setSpecialValueText(tr("enter reading"));
    m_caliper->setToolTip(tr("The distance the carriage moved, read from the caliper "
                             "(1 to 2000 mm, 0.01 mm resolution); Enter accepts"));
    m_caliper->installEventFilter(this);
    m_caliper->setMinimumWidth(150);
    m_accept = new QPushButton(tr("&Accept reading"));
    m_accept->setToolTip(tr("Store the trial with this caliper reading (Enter)"));
    m_useAnyway = new QPushButton(tr("&Use anyway"));
    m_useAnyway->setToolTip(tr("Keep the reading although it disagrees with the motion"));
    m_redo = new QPushButton(tr("&Redo this trial"));
    m_redo->setToolTip(tr("Discard what was recorded for this trial and start it again"));
    auto *caliperLabel = new QLabel(tr("&Caliper"));
    caliperLabel->setBuddy(m_caliper);

    m_table = new QTableWidget(0, 5);
    m_table->setHorizontalHeaderLabels(
        {tr("Trial"), tr("Kind"), tr("Placement"), tr("Distance"), tr("Quality")});
    QHeaderView *header = m_table->horizontalHeader();
    for (int c : {0, 1, 3})
        header->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(2, QHeaderView::Interactive);
    header->setSectionResizeMode(4, QHeaderView::Stretch);
    header->resizeSection(2, 150);
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setToolTip(tr("Trials recorded so far; select one to redo or delete it"));
    m_redoSelected = new QPushButton(tr("Re&do selected"));
    m_redoSelected->setToolTip(tr("Record the selected trial again (it is replaced when the new "
                                  "one is accepted)"));
    m_deleteSelected = new QPushButton(tr("De&lete selected"));
    m_deleteSelected->setToolTip(tr("Remove the selected trial from the session"));
    m_progress = new QLabel;
    m_design = new QLabel;
    m_design->setWordWrap(true);
    m_design->setVisible(false);
    m_uChart = new QChartView;
    m_uChart->setMinimumHeight(160);
    m_uChart->setRenderHint(QPainter::Antialiasing);
    m_uChart->setToolTip(tr("The expanded uncertainty U (k = 2) at 1 g, worst orientation, after "
                            "each trial, and the target"));
    m_uChart->setVisible(false);
    m_designRunner = new FitRunner(this);
    connect(m_designRunner, &FitRunner::finished, this, [this] {
        const FitOutcome &o = m_designRunner->outcome();
        if (!o.progress) {
            m_design->setText(tr("The next trial could not be chosen: %1").arg(o.error));
            setStep(Step::AllDone, QString());
            return;
        }
        designDone(*o.progress);
    });
    m_trialChart = new QChartView;
    m_trialChart->setMinimumHeight(280);
    m_trialChart->setRenderHint(QPainter::Antialiasing);
    m_trialChart->setToolTip(tr("The last slide as the fit sees it: rests, the motion detected and "
                                "the window integrated"));

    auto *controls = new QHBoxLayout;
    controls->addWidget(m_start);
    controls->addWidget(caliperLabel);
    controls->addWidget(m_caliper);
    controls->addWidget(m_accept);
    controls->addWidget(m_useAnyway);
    controls->addWidget(m_redo);
    controls->addStretch();
    auto *left = new QVBoxLayout;
    left->addWidget(m_title);
    left->addWidget(m_view, 1);
    left->addWidget(m_instruction);
    left->addWidget(m_lamp);
    left->addWidget(m_message);
    left->addWidget(m_fault);
    left->addLayout(controls);
    left->addWidget(m_simulate);
    left->addWidget(m_simHint);
    auto *tableButtons = new QHBoxLayout;
    tableButtons->addWidget(m_redoSelected);
    tableButtons->addWidget(m_deleteSelected);
    auto *right = new QVBoxLayout;
    right->addWidget(m_progress);
    right->addWidget(m_design);
    right->addWidget(m_uChart);
    right->addWidget(m_trialChart);
    right->addWidget(m_table, 1);
    right->addLayout(tableButtons);
    auto *grid = new QHBoxLayout(this);
    grid->addLayout(left, 3);
    grid->addLayout(right, 2);

    connect(m_start, &QPushButton::clicked, this, &TrialPage::startTrial);
    connect(m_accept, &QPushButton::clicked, this, [this] { acceptCaliper(false); });
    connect(m_useAnyway, &QPushButton::clicked, this, [this] { acceptCaliper(true); });
    connect(m_redo, &QPushButton::clicked, this, [this] {
        if (const PlannedTrial *t = current())
            redoTrial(t->id);
    });
    auto selectedId = [this]() -> std::string {
        const auto rows = m_table->selectionModel()->selectedRows();
        if (rows.isEmpty())
            return {};
        return m_table->item(rows.front().row(), 0)->text().toStdString();
    };
    connect(m_redoSelected, &QPushButton::clicked, this, [this, selectedId] {
        const std::string id = selectedId();
        if (!id.empty())
            redoTrial(id);
    });
    connect(m_deleteSelected, &QPushButton::clicked, this, [this, selectedId] {
        const std::string id = selectedId();
        if (!id.empty())
            deleteTrial(id);
    });
}

void TrialPage::initializePage()
{
    wizard()->installEventFilter(this);
    refreshTable();
    if (m_currentId.empty() || m_step == Step::AllDone)
        pickNext();
}

bool TrialPage::isComplete() const
{
    const bool idle = m_step == Step::Ready || m_step == Step::AllDone;
    return idle && m_ctx.store.info().trials.size() >= 2;
}

const PlannedTrial *TrialPage::current() const
{
    return m_currentId.empty() ? nullptr : m_ctx.planned(m_currentId);
}

bool TrialPage::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::KeyPress && wizard() && wizard()->currentPage() == this) {
        const int key = static_cast<QKeyEvent *>(event)->key();
        if (key == Qt::Key_Return || key == Qt::Key_Enter) {
            if (m_step == Step::Ready && current()) {
                startTrial();
                return true;
            }
            if (m_step == Step::Caliper) {
                m_caliper->interpretText();
                acceptCaliper(false);
                return true;
            }
            if (m_step != Step::AllDone && m_step != Step::Ready)
                return true; // never let Enter skip ahead mid-trial
        }
    }
    return QWizardPage::eventFilter(watched, event);
}

void TrialPage::setStep(Step step, const QString &text)
{
    m_step = step;
    m_message->setText(text);
    const bool caliper = step == Step::Caliper || step == Step::Confirm;
    m_start->setEnabled(step == Step::Ready && current());
    m_caliper->setEnabled(step == Step::Caliper);
    m_accept->setEnabled(step == Step::Caliper);
    m_useAnyway->setVisible(step == Step::Confirm);
    m_redo->setEnabled(step != Step::Ready && step != Step::AllDone);
    m_simulate->setVisible(m_ctx.acq->simulator() != nullptr);
    m_simHint->setVisible(caliper && m_ctx.acq->simulator() != nullptr);
    if (step == Step::Caliper)
        m_caliper->setFocus();
    else if (step == Step::Ready)
        m_start->setFocus();
    Q_EMIT completeChanged();
    Q_EMIT stepChanged(step);
}

void TrialPage::pickNext()
{
    m_seq.cancel();
    m_poseToken = -1;
    m_currentId.clear();
    if (!m_redoId.empty()) {
        m_currentId = m_redoId;
        m_redoId.clear();
    } else {
        for (const PlannedTrial &t : m_ctx.plan)
            if (!m_ctx.done(t.id) && !m_ctx.skipped.count(t.id)) {
                m_currentId = t.id;
                break;
            }
    }
    const PlannedTrial *t = current();
    int index = 0;
    for (std::size_t i = 0; i < m_ctx.plan.size(); ++i)
        if (m_ctx.plan[i].id == m_currentId)
            index = static_cast<int>(i) + 1;
    // A target-driven plan grows by one trial after each: its size is no "of N".
    m_progress->setText(m_ctx.targetDriven
                            ? tr("%1 trials recorded, %2 deleted; the next one is proposed after "
                                 "each, until U reaches the target")
                                  .arg(m_ctx.doneCount())
                                  .arg(m_ctx.skipped.size())
                            : tr("%1 of %2 planned trials recorded, %3 deleted")
                                  .arg(m_ctx.doneCount())
                                  .arg(m_ctx.plan.size())
                                  .arg(m_ctx.skipped.size()));
    m_design->setVisible(m_ctx.targetDriven);
    m_uChart->setVisible(m_ctx.targetDriven);
    if (!t && m_ctx.targetDriven) {
        requestDesign();
        return;
    }
    if (!t) {
        m_title->setText(tr("All planned trials are recorded."));
        m_instruction->setText(tr("Press Next to fit the calibration."));
        setStep(Step::AllDone, QString());
        return;
    }
    m_view->setPlacement(t->placement, t->kind);
    m_title->setText(m_ctx.targetDriven
                         ? tr("Trial %1 (number %2)").arg(QString::fromStdString(t->id)).arg(index)
                         : tr("Trial %1 (%2 of %3)")
                               .arg(QString::fromStdString(t->id))
                               .arg(index)
                               .arg(m_ctx.plan.size()));
    m_instruction->setText(
        t->kind == TrialKind::Slide
            ? tr("Mount: %1. Put the carriage against the left stop, then press Start. You "
                 "will slide it to the right stop in about %2 s (%3 mm).")
                  .arg(diagnosisText(t->instruction))
                  .arg(t->durationS, 0, 'f', 1)
                  .arg(t->distanceMm, 0, 'f', 0)
            : tr("Mount: %1. Press Start, then hold still for %2 s.")
                  .arg(diagnosisText(t->instruction))
                  .arg(t->durationS, 0, 'f', 0));
    setStep(Step::Ready, tr("Press Start (Enter) when the fixture is mounted."));
}

void TrialPage::requestDesign()
{
    const int trials = static_cast<int>(m_ctx.store.info().trials.size());
    const std::optional<SessionProgress> &last = m_ctx.progress;
    if (last && last->trials == trials &&
        (last->state == SessionState::Reached || last->state == SessionState::Unreachable ||
         last->state == SessionState::Inconsistent)) {
        designDone(*last); // the stop stands until a trial is added, redone or deleted
        return;
    }
    m_title->setText(tr("Choosing the next trial…"));
    m_instruction->setText(tr("Refitting the %n trial(s) so far to find the one that lowers "
                              "the uncertainty most.",
                              nullptr, trials));
    setStep(Step::Choosing, QString());
    if (trials == 0) {
        designDone(assessSession({}, m_ctx.store.info(), SampleSeries{}, m_ctx.target));
        return;
    }
    if (!m_designRunner->isRunning())
        m_designRunner->start(m_ctx.store.manifestPath(), m_ctx.request, m_ctx.target);
}

void TrialPage::designDone(const SessionProgress &p)
{
    m_ctx.progress = p;
    auto &u = m_ctx.uByTrials;
    while (!u.empty() && u.back().first >= p.trials)
        u.pop_back();
    if (std::isfinite(p.uMg))
        u.emplace_back(p.trials, p.uMg);
    showUChart();
    const QString uNow =
        std::isfinite(p.uMg)
            ? tr("U = %1 mg after %n trial(s)", nullptr, p.trials).arg(localNumber(p.uMg, 'g', 2))
            : tr("not determined yet after %n trial(s)", nullptr, p.trials);
    const QString target = tr("target %1 mg").arg(localNumber(p.targetUMg, 'g', 3));
    switch (p.state) {
    case SessionState::Reached:
        m_title->setText(tr("Target reached: %1 (%2).").arg(uNow, target));
        m_instruction->setText(tr("Press Next to fit and export the calibration."));
        m_design->setText(
            tr("%1 of recording.").arg(localNumber(p.recordedS / 60.0, 'f', 1) + tr(" min")));
        setStep(Step::AllDone, QString());
        return;
    case SessionState::Unreachable:
        m_title->setText(tr("This fixture cannot reach the target: %1 (%2).").arg(uNow, target));
        m_instruction->setText(tr("Within %1 trials U cannot fall below %2 mg with a %3° "
                                  "fixture. Press Next to fit and export what it gives.")
                                   .arg(m_ctx.target.maxTrials)
                                   .arg(localNumber(p.floorMg, 'g', 2))
                                   .arg(localNumber(p.fixturePrecisionDeg, 'g', 2)));
        m_design->setText(QString::fromStdString(p.advice));
        setStep(Step::AllDone, QString());
        return;
    case SessionState::Inconsistent:
        m_title->setText(tr("The trials disagree with each other: %1.").arg(uNow));
        m_instruction->setText(tr("Press Next: the fit page names the trials to redo."));
        m_design->setText(QString::fromStdString(p.advice));
        setStep(Step::AllDone, QString());
        return;
    case SessionState::Continue:
    case SessionState::Undetermined:
        break;
    }
    if (p.ranked.empty()) {
        setStep(Step::AllDone, QString());
        return;
    }
    PlannedTrial next = p.ranked.front().trial;
    int n = static_cast<int>(m_ctx.plan.size()) + 1;
    auto idOf = [](int k) { return QStringLiteral("q%1").arg(k, 2, 10, QLatin1Char('0')); };
    while (m_ctx.planned(idOf(n).toStdString()) || m_ctx.done(idOf(n).toStdString()))
        ++n;
    next.id = idOf(n).toStdString();
    m_ctx.plan.push_back(next);
    const double mg = 1e-3 * m_ctx.store.info().gravity;
    m_design->setText(
        std::isfinite(p.ranked.front().uMps2)
            ? tr("%1, %2: this trial is expected to leave U = %3 mg.")
                  .arg(uNow, target, localNumber(p.ranked.front().uMps2 / mg, 'g', 2))
            : tr("%1, %2: this trial adds most of what the model still needs.").arg(uNow, target));
    pickNext();
}

void TrialPage::showUChart()
{
    auto *chart = new QChart;
    localizeNumbers(*chart);
    chart->legend()->hide();
    auto *series = new QLineSeries;
    double top = m_ctx.target.targetUMg * 2.0;
    int last = 1;
    for (const auto &[trials, u] : m_ctx.uByTrials) {
        series->append(trials, u);
        top = std::max(top, std::min(u * 1.1, m_ctx.target.targetUMg * 6.0));
        last = std::max(last, trials);
    }
    auto *target = new QLineSeries;
    QPen dashed(Qt::darkGreen);
    dashed.setStyle(Qt::DashLine);
    target->setPen(dashed);
    target->append(0, m_ctx.target.targetUMg);
    target->append(last + 1, m_ctx.target.targetUMg);
    chart->addSeries(series);
    chart->addSeries(target);
    auto *x = new QValueAxis;
    x->setTitleText(tr("trials"));
    x->setRange(0, last + 1);
    x->setLabelFormat(QStringLiteral("%.0f")); // "%d" prints nothing with localizeNumbers (Qt 6.4)
    auto *y = new QValueAxis;
    y->setTitleText(tr("U, mg"));
    y->setRange(0.0, top);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (QLineSeries *s : {series, target}) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
    QChart *old = m_uChart->chart();
    m_uChart->setChart(chart);
    delete old;
}

void TrialPage::startTrial()
{
    const PlannedTrial *t = current();
    if (!t || m_step != Step::Ready)
        return;
    if (!m_ctx.acq->isConnected()) {
        m_message->setText(tr("No sensor is connected: connect one in the main window."));
        return;
    }
    m_poseToken = -1;
    if (acquire::SimSource *sim = m_ctx.acq->simulator(); sim && m_simulate->isChecked()) {
        m_poseToken = sim->posesApplied();
        sim->setPose(t->placement.R);
    }
    m_seq.start(t->kind, t->durationS, m_ctx.acq->now());
    setStep(Step::WaitStill, tr("Hold still…"));
}

void TrialPage::onSamples()
{
    m_noData->restart();
    if (m_fault->isVisible() && m_ctx.acq->source() &&
        m_ctx.acq->source()->state() == acquire::SourceState::Streaming)
        m_fault->setText(tr("Data flow again."));
    const StillnessDetector &s = m_ctx.acq->stillness();
    const bool green = m_seq.lampStill(s);
    m_lamp->setText(!s.known()    ? tr("waiting for data")
                    : green       ? tr("STILL  (%1 s)").arg(s.stillForS(), 0, 'f', 1)
                    : s.isStill() ? tr("settling…")
                                  : tr("MOVING"));
    m_lamp->setStyleSheet(green ? QStringLiteral("background:#2ca02c;color:white;font-weight:bold")
                          : s.isStill() ? QStringLiteral("background:#f2c200;font-weight:bold")
                                        : QStringLiteral("background:#ff7f0e;font-weight:bold"));
    if (!current() || !m_seq.running())
        return;
    const std::vector<double> &gaps = m_ctx.acq->gapTimes();
    if (!gaps.empty() && m_seq.gap(gaps.back())) {
        abortTrial(tr("Samples were lost during this trial (the connection dropped); it has "
                      "to be redone. Every other trial is kept."));
        return;
    }
    if (m_poseToken >= 0) {
        // The simulator mounts the pose on its own clock: rest counts from then on.
        const acquire::SimSource *sim = m_ctx.acq->simulator();
        if (!sim || sim->posesApplied() <= m_poseToken || m_ctx.acq->now() < sim->lastPoseT())
            return;
        m_seq.restCountsFrom(sim->lastPoseT());
        m_poseToken = -1;
    }
    for (const TrialEvent &e : m_seq.update(s)) {
        switch (e.kind) {
        case TrialEvent::Kind::SlideNow:
            setStep(Step::SlideNow, tr("Slide now: push the carriage smoothly to the right "
                                       "stop."));
            if (acquire::SimSource *sim = m_ctx.acq->simulator(); sim && m_simulate->isChecked())
                sim->startSlide(current()->distanceMm, current()->durationS);
            break;
        case TrialEvent::Kind::SlideDetected:
        case TrialEvent::Kind::Resumed:
            setStep(Step::Sliding, tr("Sliding…"));
            break;
        case TrialEvent::Kind::Stopped:
            setStep(Step::HoldStill, tr("Hold still at the stop…"));
            break;
        case TrialEvent::Kind::WindowComplete:
            if (current()->kind == TrialKind::Static)
                acceptStatic();
            else
                finishWindow();
            break;
        case TrialEvent::Kind::Rejected:
            break; // gap() and interrupt() report these
        }
    }
}

void TrialPage::onState()
{
    const acquire::SampleSource *src = m_ctx.acq->source();
    if (!src)
        return;
    const acquire::SourceState st = src->state();
    if (st == acquire::SourceState::Reconnecting || st == acquire::SourceState::Failed) {
        m_fault->setText(st == acquire::SourceState::Reconnecting
                             ? tr("The sensor connection was lost: reconnecting "
                                  "automatically…")
                             : tr("The sensor connection failed; connect it again in the main "
                                  "window."));
        m_fault->show();
        if (m_seq.interrupt("the connection was lost"))
            abortTrial(tr("The connection was lost during this trial; redo it when the data "
                          "flow again. Every other trial is kept."));
    } else if (st == acquire::SourceState::Streaming && m_fault->isVisible()) {
        m_fault->setText(tr("Reconnected: data flow again."));
    }
}

void TrialPage::abortTrial(const QString &why)
{
    const std::string id = m_currentId;
    m_redoId = id;
    pickNext();
    m_message->setText(why + QLatin1Char(' ') + tr("Press Start (Enter) to redo it."));
}

std::optional<Segmentation> TrialPage::segmentWindow(const Trial &t, double &integratedMm,
                                                     TrialQuality &q)
{
    const SampleHistory &h = m_ctx.acq->history();
    const std::size_t i0 = h.lowerBound(t.tBegin - 0.5), i1 = h.lowerBound(t.tEnd + 0.5);
    SampleSeries series;
    series.reserve(i1 - i0);
    for (std::size_t i = i0; i < i1; ++i)
        series.push(h.t(i), h.raw(i));
    const Segmentation seg = segmentTrial(series, t);
    const SessionInfo &info = m_ctx.store.info();
    const double scale = info.nominalScale > 0.0 ? info.nominalScale : seg.restMean.norm();
    if (t.kind == TrialKind::Slide)
        showTrialChart(series, seg, t, info.gravity / scale);
    if (!seg.ok)
        return seg;
    const Vec3 restNoise = seg.restSigma;
    if (t.kind == TrialKind::Static) {
        q.grade = tr("good");
        q.text = tr("still, noise %1").arg(restNoise.norm(), 0, 'g', 3);
        return seg;
    }
    // Displacement along the rail with the nominal scale, corrected for zero velocity at the
    // stop (plausibility only; the fit uses the full model): core/signal/rail_displacement.h.
    const RailDisplacement d = railDisplacement(series, seg, t.placement.R, info.gravity / scale);
    integratedMm = d.mm.x();
    m_plausibleTolMm = caliperToleranceMm(integratedMm, d.sigmaMm.x());
    // Quality against what noise alone would give: end speed and sideways displacement.
    const double vRel = d.endSpeedMmS / std::max(1e-9, d.peakSpeedMmS);
    const double vNoise = 3.0 * d.sigmaEndSpeedMmS / std::max(1e-9, d.peakSpeedMmS);
    const double sideways = std::hypot(d.mm.y(), d.mm.z());
    const double cross = sideways / std::max(1e-9, std::abs(d.mm.x()));
    const double crossNoise =
        3.0 * std::hypot(d.sigmaMm.y(), d.sigmaMm.z()) / std::max(1e-9, std::abs(d.mm.x()));
    auto within = [](double value, double noise, double limit) {
        return value < std::max(limit, noise);
    };
    q.integratedMm = integratedMm;
    q.grade = within(vRel, vNoise, 0.1) && within(cross, crossNoise, 0.1)     ? tr("good")
              : within(vRel, vNoise, 0.25) && within(cross, crossNoise, 0.25) ? tr("fair")
                                                                              : tr("poor");
    q.text = tr("%1: end speed %2 % of peak (noise alone: up to %3 %), sideways %4 % (up to "
                "%5 %), noise %6")
                 .arg(q.grade)
                 .arg(vRel * 100.0, 0, 'f', 0)
                 .arg(vNoise * 100.0, 0, 'f', 0)
                 .arg(cross * 100.0, 0, 'f', 0)
                 .arg(crossNoise * 100.0, 0, 'f', 0)
                 .arg(restNoise.norm(), 0, 'g', 3);
    return seg;
}

void TrialPage::showTrialChart(const SampleSeries &series, const Segmentation &seg, const Trial &t,
                               double k)
{
    const QString title =
        seg.ok ? tr("Trial %1 as the fit sees it").arg(QString::fromStdString(t.id))
               : tr("Trial %1: not rest → one slide → rest").arg(QString::fromStdString(t.id));
    replaceChart(m_trialChart, slideTrialChart(series, seg, t.placement.R, k, title));
}

Trial TrialPage::windowTrial() const
{
    const PlannedTrial *p = current();
    Trial t;
    t.id = p->id;
    t.kind = p->kind;
    t.placement = p->placement;
    // The wizard asks for a fresh mount before every planned trial (and a redo is mounted
    // again): each is a mount of its own, named by the planned trial (docs/physics.md, "Mounts").
    t.mount = p->id;
    t.tBegin = m_seq.tBegin();
    t.tEnd = m_seq.tEnd();
    return t;
}

void TrialPage::finishWindow()
{
    Trial t = windowTrial();
    TrialQuality q;
    const std::optional<Segmentation> seg = segmentWindow(t, m_integratedMm, q);
    if (!seg || !seg->ok) {
        abortTrial(tr("This trial's data did not show rest → one slide → rest (%1).")
                       .arg(seg ? diagnosisText(seg->reason) : QString()));
        return;
    }
    m_pendingQuality = q.text;
    m_caliper->setValue(0.0);
    if (acquire::SimSource *sim = m_ctx.acq->simulator())
        m_simHint->setText(
            tr("The simulator's caliper reads %1 mm.").arg(sim->lastCaliperMm(), 0, 'f', 2));
    setStep(Step::Caliper, tr("Read the caliper and type the distance (motion integrated with "
                              "the nominal scale: about %1 mm). Quality: %2")
                               .arg(m_integratedMm, 0, 'f', 0)
                               .arg(q.text));
}

void TrialPage::acceptCaliper(bool confirmed)
{
    if (m_step != Step::Caliper && m_step != Step::Confirm)
        return;
    const double mm = m_caliper->value();
    if (!(mm >= kMinDistanceMm && mm <= kMaxDistanceMm)) {
        m_message->setText(tr("Enter the caliper reading: from %1 to %2 mm.")
                               .arg(kMinDistanceMm, 0, 'f', 0)
                               .arg(kMaxDistanceMm, 0, 'f', 0));
        m_caliper->setFocus();
        return;
    }
    const double d = m_integratedMm;
    const bool plausible = std::abs(mm - d) <= m_plausibleTolMm;
    if (!plausible && !confirmed) {
        setStep(Step::Confirm,
                tr("%1 mm is far from the %2 mm the motion suggests. Check the reading: Use "
                   "anyway, or Redo the trial.")
                    .arg(mm, 0, 'f', 2)
                    .arg(d, 0, 'f', 0));
        m_useAnyway->setFocus();
        return;
    }
    Trial t = windowTrial();
    t.distanceMm = mm;
    TrialQuality q;
    q.text = m_pendingQuality;
    q.integratedMm = d;
    if (!plausible)
        q.text += tr(" (reading confirmed despite the mismatch)");
    commit(t, q);
}

void TrialPage::acceptStatic()
{
    Trial t = windowTrial();
    t.kind = TrialKind::Static;
    TrialQuality q;
    double unused = 0.0;
    const std::optional<Segmentation> seg = segmentWindow(t, unused, q);
    if (!seg || !seg->ok) {
        abortTrial(tr("The sensor was not still throughout (%1).")
                       .arg(seg ? diagnosisText(seg->reason) : QString()));
        return;
    }
    commit(t, q);
}

bool TrialPage::commit(Trial trial, const TrialQuality &q)
{
    QString error;
    if (!m_ctx.store.putTrial(trial, error)) {
        m_message->setText(tr("Could not save the trial: %1").arg(error));
        return false;
    }
    m_ctx.quality[trial.id] = q;
    m_ctx.skipped.erase(trial.id);
    m_ctx.clearFit();
    m_ctx.progress.reset();
    refreshTable();
    Q_EMIT trialAccepted(QString::fromStdString(trial.id));
    pickNext();
    m_message->setText(tr("Trial %1 saved (%2). ").arg(QString::fromStdString(trial.id), q.text) +
                       m_message->text());
    return true;
}

void TrialPage::redoTrial(const std::string &id)
{
    if (!m_ctx.planned(id))
        return;
    m_redoId = id;
    m_ctx.skipped.erase(id);
    pickNext();
}

void TrialPage::deleteTrial(const std::string &id)
{
    QString error;
    if (!m_ctx.store.removeTrial(id, error)) {
        m_message->setText(tr("Could not delete the trial: %1").arg(error));
        return;
    }
    m_ctx.skipped.insert(id);
    m_ctx.quality.erase(id);
    m_ctx.clearFit();
    m_ctx.progress.reset();
    refreshTable();
    const bool wasCurrent = m_currentId == id;
    if (wasCurrent || m_step == Step::AllDone || m_step == Step::Ready)
        pickNext();
    Q_EMIT completeChanged();
}

void TrialPage::refreshTable()
{
    const std::vector<Trial> &trials = m_ctx.store.info().trials;
    m_table->setRowCount(static_cast<int>(trials.size()));
    for (std::size_t i = 0; i < trials.size(); ++i) {
        const Trial &t = trials[i];
        const auto it = m_ctx.quality.find(t.id);
        const QString quality = it != m_ctx.quality.end() ? it->second.text : tr("(resumed)");
        const QStringList cells{
            QString::fromStdString(t.id), t.kind == TrialKind::Slide ? tr("slide") : tr("static"),
            describePlacement(t.placement),
            t.kind == TrialKind::Slide ? tr("%1 mm").arg(t.distanceMm, 0, 'f', 2) : QString(),
            quality};
        for (int c = 0; c < cells.size(); ++c)
            m_table->setItem(static_cast<int>(i), c, new QTableWidgetItem(cells[c]));
        m_table->item(static_cast<int>(i), 4)->setToolTip(quality);
        m_table->item(static_cast<int>(i), 2)->setToolTip(cells[2]);
    }
}

void TrialPage::checkTimeouts()
{
    const qint64 quiet = m_noData->elapsed();
    if (quiet > 3000 && m_step != Step::AllDone) {
        m_fault->setText(tr("No data from the sensor for %1 s: check the cable and the "
                            "connection. The trial goes on when data arrive.")
                             .arg(quiet / 1000));
        m_fault->show();
    }
    const std::optional<TrialStep> due = m_seq.hintDue(m_ctx.acq->now());
    QString hint;
    if (due == TrialStep::WaitStill)
        hint = tr("Still waiting for rest: make sure nothing touches the fixture or the rail.");
    else if (due == TrialStep::SlideNow)
        hint = tr("No slide detected yet: push the carriage to the right stop, or Redo.");
    else if (due == TrialStep::Sliding)
        hint = tr("The motion goes on: let the carriage rest against the stop.");
    if (!hint.isEmpty()) {
        m_message->setText(m_message->text() + QLatin1Char(' ') + hint);
    }
}

} // namespace accelcal::ui
