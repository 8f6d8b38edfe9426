#pragma once
/// \file table_page.h
/// "Table verification" page (docs/physics.md §3): imports a session with table
/// experiments and a verification run, trains the MLP off the GUI thread (plain, residual on the
/// slide calibration, or both and the better on held-out pairs; progress, live loss curve,
/// Cancel; the defaults and the one function of `accelcal train-nn`), states the network's
/// uncertainty (eq. 3.4) beside the slide calibration's, shows the regression scatter with R, the
/// verification overlay per axis (reference, slide calibration, MLP) and the Table-1 comparison
/// (MSE, RMS, R per axis), and exports the network (accelcal-mlp JSON) and the table (CSV). Every
/// action has a programmatic twin (load, loadCoefficients, ...) for tests; failures return false
/// and leave the reason in message().

#include "adapters/formats/fit_coefficients.h"
#include "adapters/usecase/mlp_training.h"
#include "core/nn/train.h"
#include "core/verify/noise_floor.h"
#include "core/verify/table_pairs.h"
#include "ui/charts/analysis_charts.h"
#include "ui/verification_view.h"

#include <QString>
#include <QWidget>

#include <array>
#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QDoubleSpinBox;
class QTableWidget;
class QTabWidget;
class QTimer;

namespace accelcal::ui {

class TrainRunner;

class TablePage : public QWidget
{
    Q_OBJECT
public:
    explicit TablePage(QWidget *parent = nullptr);
    ~TablePage() override;

    /// Reads a session manifest and pairs its table experiments and verification run with their
    /// references. A session needs at least one of the two sections.
    bool load(const QString &manifest);
    /// Reads the slide calibration (accelcal-coefficients JSON) to verify.
    bool loadCoefficients(const QString &fileName);
    /// Reads a trained network (accelcal-mlp JSON) instead of training one.
    bool loadNetwork(const QString &fileName);
    /// Starts training with the settings in the form; false (message) if they are unusable.
    bool startTraining();
    void cancelTraining();
    bool isTraining() const;
    bool exportNetwork(const QString &fileName);
    /// Writes the comparison table as `accelcal verify --csv` does (verificationCsv()).
    bool exportTable(const QString &fileName);

    QString message() const;
    /// What the calibration certificate of this page certifies: the session, the slide
    /// calibration and the network (its file, or a description of the one trained here and not
    /// saved; empty without a network).
    const QString &manifest() const { return m_manifest; }
    const QString &coefficientsPath() const { return m_coefficientsPath; }
    QString networkName() const;
    const PairedSeries &tablePairs() const { return m_table; }
    const PairedSeries &verificationPairs() const { return m_verification; }
    /// The table samples used for training (every k-th pair, at most "max samples").
    const nn::MatrixXd &trainingInputs() const { return m_x; }
    const nn::MatrixXd &trainingTargets() const { return m_t; }
    /// The options the form describes (without progress/cancel); false with `error`.
    bool trainOptions(nn::TrainOptions &options, QString &error) const;
    const std::optional<nn::Mlp> &network() const { return m_net; }
    /// The chosen candidate's training of the last run (none: the network was opened).
    const std::optional<nn::TrainResult> &lastTraining() const { return m_result; }
    /// The last run whole: every candidate, the choice and the uncertainty.
    const std::optional<NetworkTrainingOutcome> &lastOutcome() const { return m_outcome; }
    /// What the page states of the uncertainties (the MLP's, the slide calibration's).
    QString uncertaintyText() const;
    const std::vector<ComparisonRow> &comparisons() const { return m_rows; }
    /// The raw noise the floors come from (none: the session has no rests).
    const std::optional<RawNoise> &noise() const { return m_noise; }
    QLabel *noiseLabel() const { return m_view->noiseLabel(); }
    QLabel *uncertaintyLabel() const { return m_view->uncertaintyLabel(); }
    const std::vector<LossPoint> &lossHistory() const { return m_loss; }

    QLineEdit *hiddenEdit() const { return m_hidden; }
    QComboBox *kindCombo() const { return m_kind; }
    QComboBox *trainerCombo() const { return m_trainer; }
    QSpinBox *seedSpin() const { return m_seed; }
    QSpinBox *epochsSpin() const { return m_epochs; }
    QSpinBox *maxSamplesSpin() const { return m_maxSamples; }
    QDoubleSpinBox *regularizationSpin() const { return m_regularization; }
    QPushButton *trainButton() const { return m_train; }
    QPushButton *cancelButton() const { return m_cancel; }
    QProgressBar *progressBar() const { return m_progress; }
    QTableWidget *metricsTable() const { return m_view->metricsTable(); }
    QTabWidget *chartTabs() const { return m_view->tabs(); }

Q_SIGNALS:
    void trainingFinished();

private:
    QWidget *buildControls();
    void setMessage(const QString &text, bool error);
    void openSession();
    void openCoefficients();
    void openNetwork();
    void saveNetwork();
    void saveTable();
    void onTrainerChanged();
    void onCandidateStarted(const QString &kind);
    void onEpoch(const nn::EpochReport &report);
    void onTrainingFinished();
    /// " On N held-out pairs the residual MLP beats / the MLP does not beat the slide
    /// calibration ..." when a slide calibration was compared (train-nn --coefficients's
    /// judgement); else empty.
    void onUncertaintyFold(int fold, int folds);
    QString heldOutVerdict() const;
    /// Why a training stopped, in the GUI's language (nn::toString() is the file's English).
    static QString stopReasonText(nn::StopReason reason);
    /// Three numbers of x, y and z as one list in the GUI's language.
    static QString xyzText(double x, double y, double z, char format, int precision);
    void updateUncertainty();
    void selectTrainingPairs();
    void updateComparisons();
    void updateCharts();
    void updateLossChart();
    void updateEnabled();

    TrainRunner *m_runner;
    QLabel *m_summary = nullptr;
    QLabel *m_message = nullptr;
    QLineEdit *m_hidden = nullptr;
    QComboBox *m_kind = nullptr;
    QComboBox *m_trainer = nullptr;
    QSpinBox *m_seed = nullptr, *m_epochs = nullptr, *m_maxSamples = nullptr;
    QDoubleSpinBox *m_regularization = nullptr;
    QPushButton *m_train = nullptr, *m_cancel = nullptr, *m_exportNet = nullptr,
                *m_exportTable = nullptr;
    QProgressBar *m_progress = nullptr;
    VerificationView *m_view = nullptr; ///< the charts and the comparison table
    QTimer *m_lossTimer = nullptr;
    bool m_lossDirty = false;

    QString m_messageText;
    QString m_manifest, m_sensorId, m_units, m_coefficientsName, m_coefficientsPath;
    QString m_networkFile;       ///< the network's file (loaded or exported), empty if trained here
    MlpBaseSource m_networkBase; ///< a residual network's base, as its file names it
    QString m_coefficientsCreated, m_coefficientsSensorId;
    /// The slide calibration's stated U at 1 g per axis (none: its file has none).
    std::optional<std::array<StoredAxisUncertainty, 3>> m_slideU;
    PairedSeries m_table, m_verification;
    std::optional<RawNoise> m_noise;
    QString m_noiseProblem; ///< why there is no noise floor
    SelectedPairs m_pairs;  ///< the training pairs and those left out (held out, eq. 3.4)
    nn::MatrixXd m_x, m_t;  ///< m_pairs.training's
    std::optional<SensorModel> m_slide;
    std::optional<nn::Mlp> m_net;
    std::optional<nn::TrainResult> m_result;
    std::optional<NetworkTrainingOutcome> m_outcome;
    nn::TrainOptions m_running; ///< options of the running / last training
    NetworkKind m_runningKind = NetworkKind::Auto;
    MlpBaseSource m_runningBase; ///< the coefficients file the running training was given
    std::vector<ComparisonRow> m_rows;
    std::vector<LossPoint> m_loss;
};

} // namespace accelcal::ui
