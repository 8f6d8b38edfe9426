#pragma once
/// \file mlp_training.h
/// Training the MLP calibration model (docs/physics.md §3) as `accelcal train-nn` and the GUI's
/// table page do: the defaults they share, the metrics per split, and the accelcal-mlp file with
/// its training record, built in one place so that both write the same file.

#include "adapters/formats/mlp_json.h"
#include "core/model/sensor_model.h"
#include "core/nn/train.h"
#include "core/verify/metrics.h"

#include <QString>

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
    bool networkBetter = false;    ///< lower on every axis
    /// "on 121 held-out pairs the MLP's MSE is x … y … z … (m/s²)², the 30-parameter model's
    /// x … y … z …: the MLP does not beat the 30-parameter model on held-out data"
    std::string sentence() const;
};
/// x: raw outputs (3 × N, device units), t: references (3 × N, m/s²), as trained. An empty
/// validation split compares nothing (pairs 0, networkBetter false).
NetworkVerdict judgeNetwork(const nn::Mlp &net, const SensorModel &model, const Eigen::MatrixXd &x,
                            const Eigen::MatrixXd &t, const nn::Division &division);

/// Sets f.createdUtc to the current UTC time (ISO 8601) and f.software to this build's name.
void stampMlpFile(MlpFile &f);

/// The accelcal-mlp file of a training run: the network, and the training record (trainer,
/// seed, epochs, best epoch, stop reason, samples, division, the per-split metrics and the
/// session manifest), stamped with the current UTC time.
MlpFile mlpFileFromTraining(const nn::TrainResult &result, const nn::TrainOptions &options,
                            const Eigen::MatrixXd &x, const Eigen::MatrixXd &t,
                            const QString &sensorId, const QString &units, const QString &manifest);

/// Throws InputError naming `where` unless `net` maps 3 raw outputs to 3 forces, as every
/// calibration network must (`verify --nn`, `report --nn`, the table page).
void checkCalibrationNetwork(const nn::Mlp &net, const std::string &where);

} // namespace accelcal
