#include "adapters/usecase/mlp_training.h"

#include "accelcal_version.h"

#include "core/base/input_error.h"
#include "core/base/strformat.h"

#include <QDateTime>
#include <QJsonArray>

namespace accelcal {

int defaultEpochs(nn::Trainer trainer)
{
    return trainer == nn::Trainer::LevenbergMarquardt ? 1000 : 20000;
}

namespace {

/// The columns `idx` of a 3 × N matrix of pairs, in that order.
Eigen::MatrixXd pairColumns(const Eigen::MatrixXd &m, const std::vector<nn::Index> &idx)
{
    Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(idx.size()));
    for (std::size_t i = 0; i < idx.size(); ++i)
        out.col(static_cast<Eigen::Index>(i)) = m.col(idx[i]);
    return out;
}

} // namespace

std::vector<SplitMetrics> splitMetrics(const nn::Mlp &net, const Eigen::MatrixXd &x,
                                       const Eigen::MatrixXd &t, const nn::Division &division)
{
    std::vector<SplitMetrics> out;
    for (const auto &[name, idx] :
         {std::pair{"train", &division.train}, std::pair{"validation", &division.validation},
          std::pair{"test", &division.test}}) {
        SplitMetrics s;
        s.name = name;
        s.samples = idx->size();
        if (!idx->empty()) {
            const ForceSeries pred = net.predict(pairColumns(x, *idx)).transpose(),
                              ref = pairColumns(t, *idx).transpose();
            s.metrics = compareSeries(pred, ref);
        }
        out.push_back(s);
    }
    return out;
}

namespace {

QJsonArray vec3(const Eigen::Vector3d &v)
{
    return QJsonArray{v.x(), v.y(), v.z()};
}

} // namespace

std::string NetworkVerdict::sentence() const
{
    if (pairs == 0)
        return "no validation pairs: the MLP cannot be compared with the 30-parameter model";
    const auto mse = [](const Eigen::Vector3d &m) {
        return strformat("x %.2e  y %.2e  z %.2e", m.x(), m.y(), m.z());
    };
    return strformat("on %zu held-out validation pairs the MLP's MSE is %s (m/s²)², the "
                     "30-parameter model's %s: ",
                     pairs, mse(mseNetwork).c_str(), mse(mseParametric).c_str()) +
           (networkBetter ? "the MLP beats the 30-parameter model on every axis"
                          : "the MLP does not beat the 30-parameter model on held-out data");
}

NetworkVerdict judgeNetwork(const nn::Mlp &net, const SensorModel &model, const Eigen::MatrixXd &x,
                            const Eigen::MatrixXd &t, const nn::Division &division)
{
    NetworkVerdict c;
    c.pairs = division.validation.size();
    c.mseNetwork.setZero();
    c.mseParametric.setZero();
    if (c.pairs == 0)
        return c;
    const Eigen::MatrixXd xs = pairColumns(x, division.validation),
                          ts = pairColumns(t, division.validation);
    const Eigen::MatrixXd yNet = net.predict(xs);
    for (Eigen::Index i = 0; i < xs.cols(); ++i) {
        c.mseNetwork += (yNet.col(i) - ts.col(i)).cwiseAbs2();
        c.mseParametric += (model.apply(xs.col(i)) - ts.col(i)).cwiseAbs2();
    }
    c.mseNetwork /= static_cast<double>(c.pairs);
    c.mseParametric /= static_cast<double>(c.pairs);
    c.networkBetter = (c.mseNetwork.array() <= c.mseParametric.array()).all();
    return c;
}

void stampMlpFile(MlpFile &f)
{
    f.createdUtc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    f.software = QStringLiteral(ACCELCAL_SOFTWARE);
}

MlpFile mlpFileFromTraining(const nn::TrainResult &result, const nn::TrainOptions &options,
                            const Eigen::MatrixXd &x, const Eigen::MatrixXd &t,
                            const QString &sensorId, const QString &units, const QString &manifest)
{
    QJsonObject splits;
    for (const SplitMetrics &s : splitMetrics(result.net, x, t, result.division)) {
        QJsonObject o{{QStringLiteral("samples"), static_cast<qint64>(s.samples)}};
        if (s.samples > 0) {
            o[QStringLiteral("mse")] = vec3(s.metrics.mse);
            o[QStringLiteral("r")] = vec3(s.metrics.r);
            o[QStringLiteral("r_overall")] = s.metrics.rOverall;
        }
        splits[QString::fromStdString(s.name)] = o;
    }
    MlpFile f;
    f.sensorId = sensorId;
    f.units = units;
    f.net = result.net;
    f.training = QJsonObject{
        {QStringLiteral("trainer"), QString::fromStdString(nn::toString(options.trainer))},
        {QStringLiteral("seed"), static_cast<qint64>(options.seed)},
        {QStringLiteral("epochs"), result.epochs},
        {QStringLiteral("best_epoch"), result.bestEpoch},
        {QStringLiteral("stop"), QString::fromStdString(nn::toString(result.reason))},
        {QStringLiteral("samples"), static_cast<qint64>(x.cols())},
        {QStringLiteral("division"),
         QJsonArray{options.trainRatio, options.validationRatio, options.testRatio}},
        {QStringLiteral("splits"), splits},
        {QStringLiteral("session"), manifest}};
    stampMlpFile(f);
    return f;
}

void checkCalibrationNetwork(const nn::Mlp &net, const std::string &where)
{
    if (net.inputs() != 3 || net.outputs() != 3)
        throw InputError(where, "the network maps " + std::to_string(net.inputs()) + " inputs to " +
                                    std::to_string(net.outputs()) +
                                    " outputs; a calibration maps 3 to 3");
}

} // namespace accelcal
