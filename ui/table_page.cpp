#include "ui/table_page.h"

#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/mlp_json.h"
#include "adapters/formats/table_data.h"
#include "adapters/usecase/mlp_training.h"
#include "adapters/usecase/verification_csv.h"
#include "ui/charts/charts.h"
#include "ui/number_text.h"
#include "ui/spin_range.h"
#include "ui/train_runner.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>
#include <exception>

namespace accelcal::ui {

TablePage::TablePage(QWidget *parent) : QWidget(parent), m_runner(new TrainRunner(this))
{
    m_view = new VerificationView;
    auto *layout = new QHBoxLayout(this);
    layout->addWidget(buildControls());
    layout->addWidget(m_view, 1);

    m_lossTimer = new QTimer(this);
    m_lossTimer->setInterval(200);
    connect(m_lossTimer, &QTimer::timeout, this, [this] {
        if (m_lossDirty)
            updateLossChart();
    });
    connect(m_runner, &TrainRunner::candidateStarted, this, &TablePage::onCandidateStarted);
    connect(m_runner, &TrainRunner::uncertaintyFoldStarted, this, &TablePage::onUncertaintyFold);
    connect(m_runner, &TrainRunner::epochDone, this, &TablePage::onEpoch);
    connect(m_runner, &TrainRunner::finished, this, &TablePage::onTrainingFinished);
    updateCharts();
    updateLossChart();
    updateEnabled();
    setMessage(tr("Open a session with table experiments (simulate one with "
                  "\"accelcal simulate --table\")."),
               false);
}

TablePage::~TablePage() = default;

QWidget *TablePage::buildControls()
{
    auto *dataBox = new QGroupBox(tr("Data"));
    auto *open = new QPushButton(tr("Open &session…"));
    auto *coeffs = new QPushButton(tr("Slide &coefficients…"));
    auto *net = new QPushButton(tr("Open &network…"));
    m_summary = new QLabel(tr("No session loaded."));
    m_summary->setWordWrap(true);
    auto *dl = new QVBoxLayout(dataBox);
    dl->addWidget(open);
    dl->addWidget(coeffs);
    dl->addWidget(net);
    dl->addWidget(m_summary);
    connect(open, &QPushButton::clicked, this, &TablePage::openSession);
    connect(coeffs, &QPushButton::clicked, this, &TablePage::openCoefficients);
    connect(net, &QPushButton::clicked, this, &TablePage::openNetwork);

    auto *training = new QGroupBox(tr("MLP training"));
    m_hidden = new QLineEdit(QStringLiteral("10,10")); // train-nn's default (nn::TrainOptions)
    m_hidden->setToolTip(tr("Units per hidden layer, comma-separated (tansig layers)."));
    m_kind = new QComboBox; // train-nn --kind, in its order; auto is its default
    m_kind->addItem(tr("Auto: both, the better on held-out pairs"), QStringLiteral("auto"));
    m_kind->addItem(tr("Plain: raw output to specific force"), QStringLiteral("plain"));
    m_kind->addItem(tr("Residual: corrects the slide calibration"), QStringLiteral("residual"));
    m_kind->setToolTip(
        tr("Residual: the network learns what the slide calibration leaves, and its output is "
           "added to the calibration's. Auto trains both when a slide calibration is loaded and "
           "keeps the one that beats it on the validation pairs; without one, the plain "
           "network."));
    m_trainer = new QComboBox;
    m_trainer->addItem(tr("Levenberg–Marquardt"), QStringLiteral("lm"));
    m_trainer->addItem(tr("GD with momentum"), QStringLiteral("gdm"));
    m_seed = new QSpinBox;
    setSpinRange(m_seed, nn::train_ranges::seed); // as accelcal train-nn takes them
    m_seed->setValue(1);
    m_epochs = new QSpinBox;
    setSpinRange(m_epochs, nn::train_ranges::epochs);
    m_epochs->setValue(defaultEpochs(nn::Trainer::LevenbergMarquardt));
    m_maxSamples = new QSpinBox;
    setSpinRange(m_maxSamples, nn::train_ranges::maxSamples);
    m_maxSamples->setValue(static_cast<int>(kDefaultTrainingSamples));
    m_maxSamples->setToolTip(tr("At most this many training pairs: the table samples whose "
                                "reference falls in one 0.5 m/s² cell are averaged into one "
                                "pair, and every k-th pair is used if there are more."));
    m_regularization = new QDoubleSpinBox;
    m_regularization->setDecimals(6);
    setSpinRange(m_regularization, nn::train_ranges::regularization);
    m_regularization->setSingleStep(1e-5);
    m_regularization->setValue(nn::TrainOptions{}.regularization);
    m_regularization->setToolTip(
        tr("Weight decay ρ: training minimises (1 − ρ)·MSE + ρ·mean squared weight, which keeps "
           "the network smooth between the table experiments. 0: plain MSE."));
    auto *form = new QFormLayout;
    form->addRow(tr("&Hidden layers:"), m_hidden);
    form->addRow(tr("&Kind:"), m_kind);
    form->addRow(tr("&Trainer:"), m_trainer);
    form->addRow(tr("S&eed:"), m_seed);
    form->addRow(tr("E&pochs:"), m_epochs);
    form->addRow(tr("&Max samples:"), m_maxSamples);
    form->addRow(tr("&Regularization ρ:"), m_regularization);
    m_train = new QPushButton(tr("&Train"));
    m_cancel = new QPushButton(tr("Ca&ncel"));
    m_progress = new QProgressBar;
    // Qt 6.4's Fusion style draws no text on a partly filled right-to-left bar.
    m_progress->setLayoutDirection(Qt::LeftToRight);
    m_progress->setRange(0, defaultEpochs(nn::Trainer::LevenbergMarquardt));
    m_progress->setValue(0);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_train);
    buttons->addWidget(m_cancel);
    auto *tl = new QVBoxLayout(training);
    tl->addLayout(form);
    tl->addLayout(buttons);
    tl->addWidget(m_progress);
    connect(m_trainer, &QComboBox::currentIndexChanged, this, &TablePage::onTrainerChanged);
    connect(m_train, &QPushButton::clicked, this, &TablePage::startTraining);
    connect(m_cancel, &QPushButton::clicked, this, &TablePage::cancelTraining);

    auto *exporting = new QGroupBox(tr("Export"));
    m_exportNet = new QPushButton(tr("Export network (JSON)…"));
    m_exportTable = new QPushButton(tr("Export table (CSV)…"));
    auto *el = new QVBoxLayout(exporting);
    el->addWidget(m_exportNet);
    el->addWidget(m_exportTable);
    connect(m_exportNet, &QPushButton::clicked, this, &TablePage::saveNetwork);
    connect(m_exportTable, &QPushButton::clicked, this, &TablePage::saveTable);

    m_message = new QLabel;
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *panel = new QWidget;
    auto *pl = new QVBoxLayout(panel);
    pl->setContentsMargins(0, 0, 0, 0);
    pl->addWidget(dataBox);
    pl->addWidget(training);
    pl->addWidget(exporting);
    pl->addWidget(m_message);
    pl->addStretch(1);
    panel->setFixedWidth(300);
    return panel;
}

QString TablePage::message() const
{
    return m_messageText;
}

void TablePage::setMessage(const QString &text, bool error)
{
    m_messageText = text;
    // Long paths have no spaces to wrap at: allow a break after every '/'.
    m_message->setText(QString(text).replace(QLatin1Char('/'), QStringLiteral("/\u200b")));
    m_message->setStyleSheet(error ? QStringLiteral("color: #a4161a; font-weight: bold;")
                                   : QString());
}

bool TablePage::load(const QString &manifest)
{
    if (isTraining()) {
        setMessage(tr("Cancel the training before opening another session."), true);
        return false;
    }
    PairedSeries table, verification;
    QStringList problems;
    QString sensorId, units, noiseProblem;
    std::optional<RawNoise> noise;
    try {
        const LoadedSession session = loadSession(manifest);
        sensorId = QString::fromStdString(session.info.sensorId);
        units = QString::fromStdString(session.info.units);
        const std::string name = manifest.toStdString();
        for (auto [reader, target] : {std::pair{&loadTablePairs, &table},
                                      std::pair{&loadVerificationPairs, &verification}}) {
            try {
                *target = reader(session, name);
            } catch (const InputError &e) {
                problems << QString::fromStdString(e.what());
            }
        }
        try { // the comparison stands without it; the label says why it is missing
            noise = measureSessionNoise(session, name);
        } catch (const InputError &e) {
            noiseProblem = QString::fromStdString(e.what());
        }
    } catch (const std::exception &e) {
        setMessage(tr("Cannot open the session: %1").arg(QString::fromStdString(e.what())), true);
        return false;
    }
    if (table.size() == 0 && verification.size() == 0) {
        setMessage(
            tr("The session has no usable table data: %1").arg(problems.join(QLatin1String("; "))),
            true);
        return false;
    }
    m_manifest = manifest;
    m_sensorId = sensorId;
    m_units = units;
    m_table = std::move(table);
    m_verification = std::move(verification);
    m_noise = std::move(noise);
    m_noiseProblem = noiseProblem;
    m_net.reset();
    m_networkFile.clear();
    m_networkBase = {};
    m_result.reset();
    m_outcome.reset();
    m_loss.clear();
    selectTrainingPairs();
    m_summary->setText(tr("%1: %2 table samples, verification run of %3 samples.")
                           .arg(QFileInfo(manifest).fileName())
                           .arg(m_table.size())
                           .arg(m_verification.size()));
    updateComparisons();
    updateCharts();
    updateLossChart();
    updateEnabled();
    setMessage(
        problems.isEmpty()
            ? tr("Session loaded.")
            : tr("Session loaded, with problems: %1").arg(problems.join(QLatin1String("; "))),
        !problems.isEmpty());
    return true;
}

bool TablePage::loadCoefficients(const QString &fileName)
{
    try {
        const CoefficientsFile c = readCoefficientsFile(fileName);
        // The one policy for a forced file (forcedUse): the window does not use one.
        if (const QString refusal = forcedUse(c, QFileInfo(fileName).fileName(), false);
            !refusal.isEmpty()) {
            setMessage(refusal, true);
            return false;
        }
        m_slideU = axisUncertaintyAt1gFromJson(c.fit, fileName.toStdString());
        m_slide = c.model;
        m_coefficientsCreated = c.createdUtc;
        m_coefficientsSensorId = c.sensorId;
    } catch (const std::exception &e) {
        setMessage(tr("Cannot read the coefficients: %1").arg(QString::fromStdString(e.what())),
                   true);
        return false;
    }
    m_coefficientsName = QFileInfo(fileName).fileName();
    m_coefficientsPath = fileName;
    updateComparisons();
    updateCharts();
    updateEnabled();
    setMessage(tr("Slide calibration %1 loaded.").arg(m_coefficientsName), false);
    return true;
}

bool TablePage::loadNetwork(const QString &fileName)
{
    if (isTraining()) {
        setMessage(tr("Cancel the training before opening a network."), true);
        return false;
    }
    try {
        MlpFile f = readMlpFile(fileName);
        checkCalibrationNetwork(f.net, fileName.toStdString());
        m_net = std::move(f.net);
        m_networkFile = QFileInfo(fileName).fileName();
        m_networkBase = f.baseSource;
    } catch (const std::exception &e) {
        setMessage(tr("Cannot read the network: %1").arg(QString::fromStdString(e.what())), true);
        return false;
    }
    m_result.reset();
    m_outcome.reset();
    updateComparisons();
    updateCharts();
    updateEnabled();
    setMessage(tr("Network %1 loaded.").arg(QFileInfo(fileName).fileName()), false);
    return true;
}

void TablePage::selectTrainingPairs()
{
    // Cell means, at most --max-samples of them, as `train-nn` makes them by default.
    m_pairs =
        accelcal::selectTrainingPairs(m_table, PairSelection::Averaged, m_maxSamples->value());
    m_x = m_pairs.training.x;
    m_t = m_pairs.training.t;
}

void TablePage::onTrainerChanged()
{
    // Gradient descent needs thousands of epochs where LM needs tens: train-nn's defaults.
    nn::Trainer trainer = nn::Trainer::LevenbergMarquardt;
    nn::parseTrainer(m_trainer->currentData().toString().toStdString(), trainer);
    m_epochs->setValue(defaultEpochs(trainer));
}

bool TablePage::trainOptions(nn::TrainOptions &options, QString &error) const
{
    options = nn::TrainOptions{};
    if (!nn::parseTrainer(m_trainer->currentData().toString().toStdString(), options.trainer)) {
        error = tr("Unknown trainer.");
        return false;
    }
    if (!parseHiddenLayers(m_hidden->text(), options.hidden)) {
        error = tr("Hidden layers \"%1\": give 1 to 8 comma-separated unit counts from 1 to "
                   "1000, e.g. 50,50.")
                    .arg(m_hidden->text());
        return false;
    }
    options.seed = static_cast<std::uint64_t>(m_seed->value());
    options.maxEpochs = m_epochs->value();
    options.regularization = m_regularization->value();
    const std::string check = nn::checkTrainOptions(options);
    if (!check.empty()) {
        error = QString::fromStdString(check);
        return false;
    }
    return true;
}

bool TablePage::startTraining()
{
    if (isTraining())
        return false;
    if (m_table.size() == 0) {
        setMessage(tr("Open a session with table experiments first."), true);
        return false;
    }
    nn::TrainOptions options;
    QString error;
    if (!trainOptions(options, error)) {
        setMessage(error, true);
        return false;
    }
    NetworkKind kind = NetworkKind::Auto;
    parseNetworkKind(m_kind->currentData().toString().toStdString(), kind);
    if (kind == NetworkKind::Residual && !m_slide) {
        setMessage(tr("A residual network corrects the slide calibration: open the slide "
                      "coefficients first."),
                   true);
        return false;
    }
    selectTrainingPairs();
    if (m_x.cols() < 10) {
        setMessage(tr("Only %1 table samples: at least 10 are needed.").arg(m_x.cols()), true);
        return false;
    }
    m_running = options;
    m_runningKind = kind;
    m_runningBase = {m_coefficientsName, m_coefficientsCreated, m_coefficientsSensorId};
    m_loss.clear();
    m_progress->setRange(0, options.maxEpochs);
    m_progress->setValue(0);
    NetworkTrainingRequest rq; // what train-nn builds from its options
    rq.pairs = m_pairs;
    rq.options = options;
    rq.kind = kind;
    rq.slide = m_slide;
    rq.noise = m_noise;
    m_runner->start(rq);
    m_lossTimer->start();
    updateLossChart();
    updateEnabled();
    setMessage(tr("Training %1 weights on %2 table pairs…")
                   .arg(nn::Mlp(3, options.hidden, 3).weightCount())
                   .arg(m_x.cols()),
               false);
    return true;
}

void TablePage::cancelTraining()
{
    if (!isTraining())
        return;
    m_runner->cancel();
    m_cancel->setEnabled(false);
    setMessage(tr("Cancelling after the current epoch…"), false);
}

bool TablePage::isTraining() const
{
    return m_runner->isRunning();
}

void TablePage::onCandidateStarted(const QString &kind)
{
    // Each candidate trains from epoch 0: its own loss curve.
    m_loss.clear();
    m_progress->setValue(0);
    m_lossDirty = true;
    setMessage(kind == QLatin1String("residual") ? tr("Training the residual MLP…")
                                                 : tr("Training the plain MLP…"),
               false);
}

void TablePage::onUncertaintyFold(int fold, int folds)
{
    // The candidates are trained; the bar now counts eq. 3.5's trainings without a fold.
    m_progress->setRange(0, folds);
    m_progress->setValue(fold - 1);
    setMessage(tr("Estimating the MLP's uncertainty between the experiments: training %1 of %2 "
                  "without a block of the table pairs…")
                   .arg(fold)
                   .arg(folds),
               false);
}

void TablePage::onEpoch(const nn::EpochReport &report)
{
    m_loss.push_back({report.epoch, report.train, report.validation});
    m_progress->setValue(std::min(report.epoch, m_progress->maximum()));
    m_lossDirty = true;
}

void TablePage::onTrainingFinished()
{
    m_lossTimer->stop();
    m_outcome = m_runner->result();
    m_result = m_outcome->chosen().result;
    m_net = m_outcome->network;
    m_networkFile.clear();
    m_networkBase = m_net->residual() ? m_runningBase : MlpBaseSource{};
    const nn::TrainResult &r = *m_result;
    // The history is complete here even if queued epoch reports were still on their way.
    m_loss.clear();
    for (const nn::EpochReport &e : r.history)
        m_loss.push_back({e.epoch, e.train, e.validation});
    if (r.reason != nn::StopReason::Cancelled)
        m_progress->setValue(m_progress->maximum());
    updateComparisons();
    updateCharts();
    updateLossChart();
    updateEnabled();
    const QString seconds = QLocale().toString(m_runner->seconds(), 'f', 2);
    if (r.reason == nn::StopReason::Cancelled)
        setMessage(tr("Training cancelled after %1 epochs (%2 s); the network keeps the best "
                      "weights so far, from epoch %3.")
                       .arg(r.epochs)
                       .arg(seconds)
                       .arg(r.bestEpoch),
                   false);
    else
        setMessage((m_net->residual() ? tr("Trained the residual MLP: %1 after %2 epochs (best "
                                           "%3), %4 s.")
                                      : tr("Trained the plain MLP: %1 after %2 epochs (best %3), "
                                           "%4 s."))
                           .arg(stopReasonText(r.reason))
                           .arg(r.epochs)
                           .arg(r.bestEpoch)
                           .arg(seconds) +
                       heldOutVerdict(),
                   false);
    Q_EMIT trainingFinished();
}

QString TablePage::stopReasonText(nn::StopReason reason)
{
    switch (reason) {
    case nn::StopReason::EpochLimit:
        return tr("epoch limit reached");
    case nn::StopReason::ValidationStop:
        return tr("validation stop");
    case nn::StopReason::Goal:
        return tr("performance goal met");
    case nn::StopReason::MinimumGradient:
        return tr("minimum gradient reached");
    case nn::StopReason::MuLimit:
        return tr("mu reached its maximum");
    case nn::StopReason::Cancelled:
        break;
    }
    return tr("cancelled");
}

QString TablePage::xyzText(double x, double y, double z, char format, int precision)
{
    //: the x, y and z values of one quantity, each already written as a number
    return tr("%1, %2, %3")
        .arg(localNumber(x, format, precision), localNumber(y, format, precision),
             localNumber(z, format, precision));
}

QString TablePage::heldOutVerdict() const
{
    // `train-nn --coefficients`'s judgement (adapters/usecase/mlp_training.h), on the same pairs.
    if (!m_outcome || !m_outcome->judged || !m_outcome->chosen().verdict ||
        m_outcome->chosen().verdict->pairs == 0)
        return {};
    const NetworkVerdict &v = *m_outcome->chosen().verdict;
    const auto mse = [](const Eigen::Vector3d &m) { return xyzText(m.x(), m.y(), m.z(), 'g', 2); };
    const QString pairs = QLocale().toString(static_cast<qulonglong>(v.pairs));
    if (!m_outcome->beatsSlide)
        return QLatin1Char(' ') +
               tr("On %1 held-out pairs the MLP does not beat the slide calibration on every "
                  "axis (MSE %2 against %3 (m/s²)²): use the slide calibration.")
                   .arg(pairs, mse(v.mseNetwork), mse(v.mseParametric));
    return QLatin1Char(' ') +
           (m_net->residual()
                ? tr("On %1 held-out pairs the residual MLP beats the slide calibration on every "
                     "axis (MSE %2 against %3 (m/s²)²).")
                : tr("On %1 held-out pairs the plain MLP beats the slide calibration on every "
                     "axis (MSE %2 against %3 (m/s²)²)."))
               .arg(pairs, mse(v.mseNetwork), mse(v.mseParametric));
}

QString TablePage::uncertaintyText() const
{
    if (!m_net)
        return {};
    const auto three = [](double a, double b, double c) { return xyzText(a, b, c, 'f', 4); };
    QString text;
    if (const auto &u = m_net->uncertainty)
        text = (u->noiseRemoved
                    ? tr("Expanded uncertainty (k = %1) of the MLP's output: %2 m/s² on x, y, z, "
                         "from %3 held-out table pairs with their noise removed (physics.md eq. "
                         "3.4).")
                    : tr("Expanded uncertainty (k = %1) of the MLP's output: %2 m/s² on x, y, z, "
                         "from %3 held-out table pairs with their noise in it (no noise "
                         "estimate): an upper bound."))
                   .arg(QLocale().toString(u->coverageFactor, 'g', 3),
                        three(u->expanded(0), u->expanded(1), u->expanded(2)),
                        QLocale().toString(u->pairs));
    else
        text = tr("The MLP states no uncertainty: its file is from before AccelCal stated one.");
    if (m_slideU)
        text +=
            QLatin1Char(' ') + tr("The slide calibration states %1 m/s² (worst at 1 g).")
                                   .arg(three((*m_slideU)[0].worstMps2, (*m_slideU)[1].worstMps2,
                                              (*m_slideU)[2].worstMps2));
    if (m_net->residual())
        text += QLatin1Char(' ') +
                (m_networkBase.file.isEmpty()
                     ? tr("The network is residual: it corrects the 30-parameter calibration it "
                          "was trained on, which its file holds.")
                     : tr("The network is residual: it corrects the 30-parameter calibration %1, "
                          "which its file holds.")
                           .arg(m_networkBase.file));
    return text;
}

void TablePage::updateUncertainty()
{
    m_view->showUncertainty(uncertaintyText());
}

void TablePage::updateComparisons()
{
    m_rows.clear();
    if (m_verification.size() > 0)
        m_rows = VerificationView::namedRows(
            verifyAgainstTable(m_verification, m_slide ? &*m_slide : nullptr,
                               m_net ? &*m_net : nullptr, m_noise ? &*m_noise : nullptr));
    m_view->showComparisons(m_rows, m_verification.size() > 0, m_noise, m_noiseProblem, m_units);
    updateUncertainty();
}

void TablePage::updateCharts()
{
    m_view->showRegression(m_net ? &*m_net : nullptr, m_x, m_t);
    m_view->showOverlay(m_verification, m_slide ? &*m_slide : nullptr, m_net ? &*m_net : nullptr);
}

void TablePage::updateLossChart()
{
    m_lossDirty = false;
    m_view->showLoss(m_loss);
}

void TablePage::updateEnabled()
{
    const bool training = isTraining();
    m_train->setEnabled(!training && m_table.size() > 0);
    m_cancel->setEnabled(training);
    for (QWidget *w : std::initializer_list<QWidget *>{m_hidden, m_kind, m_trainer, m_seed,
                                                       m_epochs, m_maxSamples, m_regularization})
        w->setEnabled(!training);
    m_exportNet->setEnabled(!training && m_net.has_value());
    m_exportTable->setEnabled(!training && !m_rows.empty());
}

bool TablePage::exportNetwork(const QString &fileName)
{
    if (!m_net) {
        setMessage(tr("There is no network to export: train one first."), true);
        return false;
    }
    // A trained network carries its training record, as `train-nn` writes it; a network that
    // was opened from a file is written without one.
    MlpFile f;
    if (m_outcome) {
        f = mlpFileFromTraining(*m_outcome, m_runningKind, m_running, m_x, m_t, m_sensorId, m_units,
                                m_manifest, m_runningBase);
    } else {
        f.sensorId = m_sensorId;
        f.units = m_units;
        f.net = *m_net;
        f.baseSource = m_networkBase;
        stampMlpFile(f);
    }
    QString error;
    if (!writeMlpFile(fileName, f, error)) {
        setMessage(tr("Cannot write the network: %1").arg(error), true);
        return false;
    }
    m_networkFile = QFileInfo(fileName).fileName();
    setMessage(tr("Network written to %1.").arg(m_networkFile), false);
    return true;
}

QString TablePage::networkName() const
{
    if (!m_net)
        return {};
    return m_networkFile.isEmpty() ? tr("trained on the table verification page, not saved")
                                   : m_networkFile;
}

bool TablePage::exportTable(const QString &fileName)
{
    if (m_rows.empty()) {
        setMessage(tr("There is nothing to export: load a session with a verification run and a "
                      "calibration or network."),
                   true);
        return false;
    }
    // The file `verify --csv` writes: the rows by id, whatever the page's language.
    QString error;
    if (!writeVerificationCsv(fileName, {m_rows.begin(), m_rows.end()}, error)) {
        setMessage(tr("Cannot write the table: %1").arg(error), true);
        return false;
    }
    setMessage(tr("Table written to %1.").arg(QFileInfo(fileName).fileName()), false);
    return true;
}

void TablePage::openSession()
{
    const QString f = QFileDialog::getOpenFileName(this, tr("Open session"), QString(),
                                                   tr("Session manifest (*.json)"));
    if (!f.isEmpty())
        load(f);
}

void TablePage::openCoefficients()
{
    const QString f = QFileDialog::getOpenFileName(this, tr("Open slide calibration"), QString(),
                                                   tr("Coefficients (*.json)"));
    if (!f.isEmpty())
        loadCoefficients(f);
}

void TablePage::openNetwork()
{
    const QString f =
        QFileDialog::getOpenFileName(this, tr("Open network"), QString(), tr("MLP model (*.json)"));
    if (!f.isEmpty())
        loadNetwork(f);
}

void TablePage::saveNetwork()
{
    const QString f = QFileDialog::getSaveFileName(
        this, tr("Export network"), QStringLiteral("nn.json"), tr("MLP model (*.json)"));
    if (!f.isEmpty())
        exportNetwork(f);
}

void TablePage::saveTable()
{
    const QString f = QFileDialog::getSaveFileName(
        this, tr("Export table"), QStringLiteral("verification.csv"), tr("CSV (*.csv)"));
    if (!f.isEmpty())
        exportTable(f);
}

} // namespace accelcal::ui
