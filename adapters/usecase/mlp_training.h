#pragma once
/// \file mlp_training.h
/// Training the MLP calibration model (docs/physics.md §3) as `accelcal train-nn` and the GUI's
/// table page do: the defaults they share, the metrics per split, and the accelcal-mlp file with
/// its training record, built in one place so that both write the same file.

#include "adapters/formats/mlp_json.h"
#include "core/model/sensor_model.h"
#include "core/nn/train.h"
#include "core/verify/metrics.h"
#include "core/verify/network_uncertainty.h"
#include "core/verify/table_pairs.h"

#include <QString>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace accelcal {

/// At most this many table pairs train the network by default (`train-nn --max-samples`).
constexpr long long kDefaultTrainingSamples = 1000;

/// The epoch limit a trainer starts with: Levenberg–Marquardt converges in tens of epochs (1000),
/// gradient descent with momentum needs thousands (20000).
int defaultEpochs(nn::Trainer trainer);

/// The trained network on one subset of the division ("train", "validation", "test"): its
/// metrics in physical units (m/s², fixture frame), none when the subset is empty.
struct SplitMetrics
{
    std::string name;
    std::size_t samples = 0;
    ComparisonMetrics metrics;
};

/// x: raw outputs (3 × N, device units), t: references (3 × N, m/s²), as trained.
std::vector<SplitMetrics> splitMetrics(const nn::Mlp &net, const Eigen::MatrixXd &x,
                                       const Eigen::MatrixXd &t, const nn::Division &division);

/// The MLP against the 30-parameter model on the same held-out pairs: the validation split, so
/// that the test split stays unseen by every choice (docs/physics.md §3, "Choosing the model").
struct NetworkVerdict
{
    std::size_t pairs = 0;         ///< validation pairs compared
    Eigen::Vector3d mseNetwork;    ///< per axis, (m/s²)², the MLP's output against the reference
    Eigen::Vector3d mseParametric; ///< the same for the 30-parameter model (sensor_model.h)
    bool networkBetter = false;    ///< lower or equal on every axis
};
/// x: raw outputs (3 × N, device units), t: references (3 × N, m/s²), as trained. An empty
/// validation split compares nothing (pairs 0, networkBetter false).
NetworkVerdict judgeNetwork(const nn::Mlp &net, const SensorModel &model, const Eigen::MatrixXd &x,
                            const Eigen::MatrixXd &t, const nn::Division &division);

/// Which network `train-nn --kind` and the table page train (docs/physics.md §3, "Choosing the
/// model"): the plain MLP (raw output → specific force), the residual MLP on the 30-parameter
/// calibration (eq. 3.3), or both, choosing on the validation pairs (auto).
enum class NetworkKind { Plain, Residual, Auto };
const char *toString(NetworkKind k); ///< "plain" / "residual" / "auto"
bool parseNetworkKind(const std::string &text, NetworkKind &out);

/// One training of train-nn and the table page: the pairs (selectTrainingPairs()), the options,
/// the kind and, for a residual network or the choice, the 30-parameter calibration; the raw
/// noise, when known, for the uncertainty (eq. 3.4).
struct NetworkTrainingRequest
{
    SelectedPairs pairs;
    nn::TrainOptions options; ///< its progress and cancel serve every candidate
    NetworkKind kind = NetworkKind::Auto;
    std::optional<SensorModel> slide; ///< needed for Residual; Auto without it trains Plain
    std::optional<RawNoise> noise;    ///< none: the uncertainty keeps the pairs' noise
    /// Called on the training's thread before each candidate's training ("plain", "residual").
    std::function<void(const std::string &kind)> starting;
    /// Called on the training's thread before each of eq. 3.5's trainings on the other folds
    /// (`fold` 1 … `folds`), after the candidates: the uncertainty's share of the time.
    std::function<void(int fold, int folds)> uncertaintyFold;
};

/// One trained network and its figures on the held-out pairs.
struct NetworkCandidate
{
    std::string kind;       ///< "plain" or "residual"
    nn::TrainResult result; ///< result.net carries its base (residual)
    double seconds = 0.0;   ///< its training's wall time
    /// Against the 30-parameter calibration on the validation pairs (eq. 3.2; none without it).
    std::optional<NetworkVerdict> verdict;
    HeldOutError test; ///< eq. 3.4 on the test split, for the figures
};

/// What a training gives: each candidate, which one is chosen on the validation pairs, and the
/// chosen network with its stated uncertainty.
struct NetworkTrainingOutcome
{
    std::vector<NetworkCandidate> candidates; ///< in the order trained (residual first)
    /// The candidate with the lowest validation MSE summed over the axes (the only one when
    /// one kind is trained).
    std::size_t best = 0;
    /// With a slide calibration: whether `best` beats it on every axis of the validation pairs
    /// (else the 30-parameter model is the choice). Without one: true (nothing to compare).
    bool beatsSlide = true;
    bool judged = false;                   ///< a slide calibration was compared
    std::optional<HeldOutError> slideTest; ///< the 30-parameter model on the test split
    HeldOutError heldOut;                  ///< `best` on the test split and left-out pairs
    /// Networks of `best`'s kind trained without each block fold, on that fold (eq. 3.5).
    HeldOutError blockHeldOut;
    bool cancelled = false;
    /// The network to export: candidates[best]'s, with its uncertainty (eq. 3.4) set.
    nn::Mlp network;
    const NetworkCandidate &chosen() const { return candidates[best]; }
    /// "on 121 held-out validation pairs the MSE per axis is x … (m/s²)² for the residual MLP,
    /// …, and x … for the 30-parameter model: the residual MLP beats the 30-parameter model on
    /// every axis and is chosen" (or "the MLP does not beat the 30-parameter model on held-out
    /// data"); empty when not judged.
    std::string sentence() const;
};

/// Trains what `request.kind` asks for (residual, then plain for Auto; Auto without a slide
/// calibration is Plain), judges each against the slide calibration on the validation pairs
/// (judgeNetwork), chooses, and states the chosen network's uncertainty from the test split and
/// the left-out pairs and from networks of its kind trained without blocks of the pairs
/// (networkUncertainty(), eq. 3.4 and 3.5). The test split is not used by any choice.
/// Preconditions: a slide calibration for Residual, usable options (nn::checkTrainOptions) and at
/// least 10 training pairs.
NetworkTrainingOutcome trainCalibrationNetwork(const NetworkTrainingRequest &request);

/// "the residual MLP" / "the plain MLP".
std::string networkName(const std::string &kind);

/// Sets f.createdUtc to the current UTC time (ISO 8601) and f.software to this build's name.
void stampMlpFile(MlpFile &f);

/// The accelcal-mlp file of a training run: the network, and the training record (trainer,
/// seed, epochs, best epoch, stop reason, samples, division, the per-split metrics and the
/// session manifest), stamped with the current UTC time.
MlpFile mlpFileFromTraining(const nn::TrainResult &result, const nn::TrainOptions &options,
                            const Eigen::MatrixXd &x, const Eigen::MatrixXd &t,
                            const QString &sensorId, const QString &units, const QString &manifest);
/// The same for trainCalibrationNetwork()'s chosen network: its uncertainty, its base's source
/// (`base`: the coefficients file, for a residual network) and, in the record, the kind asked
/// for, each candidate's validation MSE and the choice.
MlpFile mlpFileFromTraining(const NetworkTrainingOutcome &outcome, NetworkKind asked,
                            const nn::TrainOptions &options, const Eigen::MatrixXd &x,
                            const Eigen::MatrixXd &t, const QString &sensorId, const QString &units,
                            const QString &manifest, const MlpBaseSource &base);

/// Throws InputError naming `where` unless `net` maps 3 raw outputs to 3 forces, as every
/// calibration network must (`verify --nn`, `report --nn`, the table page).
void checkCalibrationNetwork(const nn::Mlp &net, const std::string &where);

} // namespace accelcal
