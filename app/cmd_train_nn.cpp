// accelcal train-nn: trains the MLP calibration model (docs/physics.md §3) on a session's table
// experiments (raw output → table reference specific force) and writes accelcal-mlp JSON.
#include "accelcal_version.h"
#include "app/cli.h"
#include "core/formats/mlp_json.h"
#include "core/formats/table_data.h"
#include "core/nn/train.h"

#include <QDateTime>
#include <QJsonArray>

#include <chrono>
#include <cmath>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("train-nn");

/// Every `stride`-th pair, so training cost stays bounded (the windows hold many near-repeats).
void decimate(const PairedSeries &all, Eigen::Index maxSamples, nn::MatrixXd &x, nn::MatrixXd &t)
{
    const Eigen::Index stride =
        std::max<Eigen::Index>(1, (all.size() + maxSamples - 1) / maxSamples);
    const Eigen::Index n = (all.size() + stride - 1) / stride;
    x.resize(3, n);
    t.resize(3, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        x.col(i) = all.raw.row(i * stride).transpose();
        t.col(i) = all.reference.row(i * stride).transpose();
    }
}

QJsonArray vec3(const Eigen::Vector3d &v)
{
    return QJsonArray{v.x(), v.y(), v.z()};
}

/// Physical-unit metrics of the trained network on one subset.
QJsonObject splitMetrics(const nn::Mlp &net, const nn::MatrixXd &x, const nn::MatrixXd &t,
                         const std::vector<nn::Index> &idx, const QString &name, QString &line)
{
    if (idx.empty()) {
        line += QStringLiteral("  %1: no samples\n").arg(name, -10);
        return QJsonObject{{QStringLiteral("samples"), 0}};
    }
    nn::MatrixXd xs(3, static_cast<nn::Index>(idx.size())), ts = xs;
    for (std::size_t i = 0; i < idx.size(); ++i) {
        xs.col(static_cast<nn::Index>(i)) = x.col(idx[i]);
        ts.col(static_cast<nn::Index>(i)) = t.col(idx[i]);
    }
    const ForceSeries pred = net.predict(xs).transpose(), ref = ts.transpose();
    const ComparisonMetrics m = compareSeries(pred, ref);
    line += QStringLiteral("  %1 %2 samples  R %3  MSE x %4  y %5  z %6 (m/s²)²\n")
                .arg(name + QLatin1Char(':'), -11)
                .arg(idx.size(), 6)
                .arg(m.rOverall, 0, 'f', 6)
                .arg(m.mse.x(), 0, 'e', 3)
                .arg(m.mse.y(), 0, 'e', 3)
                .arg(m.mse.z(), 0, 'e', 3);
    return QJsonObject{{QStringLiteral("samples"), static_cast<qint64>(idx.size())},
                       {QStringLiteral("mse"), vec3(m.mse)},
                       {QStringLiteral("r"), vec3(m.r)},
                       {QStringLiteral("r_overall"), m.rOverall}};
}

struct Settings
{
    nn::TrainOptions train;
    long long maxSamples = 1000;
    bool quiet = false;
};

bool readSettings(const QCommandLineParser &p, Settings &s, QString &error)
{
    if (p.isSet(QStringLiteral("trainer")) &&
        !nn::parseTrainer(p.value(QStringLiteral("trainer")).toStdString(), s.train.trainer)) {
        error = QStringLiteral("--trainer '%1' must be lm or gdm")
                    .arg(p.value(QStringLiteral("trainer")));
        return false;
    }
    if (p.isSet(QStringLiteral("hidden")) &&
        !parseHiddenLayers(p.value(QStringLiteral("hidden")), s.train.hidden)) {
        error =
            QStringLiteral("--hidden '%1' must be 1 to 8 comma-separated unit counts (1..1000), "
                           "e.g. 50,50")
                .arg(p.value(QStringLiteral("hidden")));
        return false;
    }
    long long seed = 1, epochs = s.train.trainer == nn::Trainer::LevenbergMarquardt ? 1000 : 20000;
    if (!cli::intOption(p, QStringLiteral("seed"), 0, 4294967295LL, seed, error) ||
        !cli::intOption(p, QStringLiteral("epochs"), 0, 10000000, epochs, error) ||
        !cli::intOption(p, QStringLiteral("max-samples"), 10, 1000000, s.maxSamples, error) ||
        !cli::realOption(p, QStringLiteral("learning-rate"), {0.0, 1e3, true, true},
                         s.train.learningRate, error) ||
        !cli::realOption(p, QStringLiteral("momentum"), {0.0, 1.0, false, true}, s.train.momentum,
                         error) ||
        !cli::realOption(p, QStringLiteral("regularization"), {0.0, 1.0, false, true},
                         s.train.regularization, error))
        return false;
    s.train.seed = static_cast<std::uint64_t>(seed);
    s.train.maxEpochs = static_cast<int>(epochs);
    s.quiet = p.isSet(QStringLiteral("quiet"));
    return true;
}

void addOptions(QCommandLineParser &p)
{
    p.setApplicationDescription(
        QStringLiteral("Train the MLP calibration model on the session's table experiments."));
    p.addPositionalArgument(QStringLiteral("SESSION.json"), QStringLiteral("Session manifest."));
    p.addOptions({
        {{QStringLiteral("o"), QStringLiteral("output")},
         QStringLiteral("Write the network (accelcal-mlp JSON) here."),
         QStringLiteral("NN.json")},
        {QStringLiteral("trainer"), QStringLiteral("lm (Levenberg-Marquardt, default) or gdm."),
         QStringLiteral("NAME")},
        {QStringLiteral("hidden"), QStringLiteral("Hidden layer sizes (default 50,50)."),
         QStringLiteral("N,N")},
        {QStringLiteral("seed"),
         QStringLiteral("Seed of division and initial weights (default 1)."), QStringLiteral("N")},
        {QStringLiteral("epochs"), QStringLiteral("Epoch limit (default 1000 lm, 20000 gdm)."),
         QStringLiteral("N")},
        {QStringLiteral("max-samples"),
         QStringLiteral("Use every k-th table sample so at most N are used (default 1000)."),
         QStringLiteral("N")},
        {QStringLiteral("learning-rate"), QStringLiteral("gdm: α (default 0.01)."),
         QStringLiteral("A")},
        {QStringLiteral("momentum"), QStringLiteral("gdm: δ (default 0.65)."), QStringLiteral("D")},
        {QStringLiteral("regularization"),
         QStringLiteral("Weight decay ρ: minimise (1 − ρ)·MSE + ρ·mean squared weight (default "
                        "1e-4; 0: plain MSE)."),
         QStringLiteral("R")},
        {QStringLiteral("quiet"), QStringLiteral("No per-epoch progress.")},
    });
}

int run(const QStringList &args)
{
    QCommandLineParser p;
    addOptions(p);
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    if (!cli::checkArgs(p, kVerb, QStringLiteral("SESSION.json"),
                        {{QStringLiteral("output"), QStringLiteral("-o NN.json")}}, code))
        return code;
    Settings s;
    QString error;
    if (!readSettings(p, s, error))
        return cli::fail(kVerb, error, cli::BadInput);
    const QString manifest = p.positionalArguments().front();
    nn::MatrixXd x, t;
    QString sensorId, units;
    try {
        const LoadedSession session = loadSession(manifest);
        decimate(loadTablePairs(session, manifest.toStdString()), s.maxSamples, x, t);
        sensorId = QString::fromStdString(session.info.sensorId);
        units = QString::fromStdString(session.info.units);
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
    if (x.cols() < 10)
        return cli::fail(
            kVerb, QStringLiteral("only %1 table samples: at least 10 are needed").arg(x.cols()),
            cli::BadInput);
    // LM converges in tens of epochs: show each; gradient descent needs thousands.
    const int every = s.train.trainer == nn::Trainer::LevenbergMarquardt
                          ? 1
                          : std::max(1, s.train.maxEpochs / 100);
    if (!s.quiet)
        s.train.progress = [every](const nn::EpochReport &e) {
            if (e.epoch % every == 0)
                cli::out(QStringLiteral("epoch %1  train %2  validation %3  mu %4\n")
                             .arg(e.epoch, 6)
                             .arg(e.train, 0, 'e', 3)
                             .arg(e.validation, 0, 'e', 3)
                             .arg(e.mu, 0, 'e', 1));
            return true;
        };
    const auto t0 = std::chrono::steady_clock::now();
    const nn::TrainResult r = nn::train(x, t, s.train);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    QString lines =
        QStringLiteral("%1 on %2 samples, %3 weights: %4 after %5 epochs (best %6), %7 s\n")
            .arg(QString::fromStdString(nn::toString(s.train.trainer)))
            .arg(x.cols())
            .arg(r.net.weightCount())
            .arg(QString::fromStdString(nn::toString(r.reason)))
            .arg(r.epochs)
            .arg(r.bestEpoch)
            .arg(seconds, 0, 'f', 2);
    QJsonObject splits{
        {QStringLiteral("train"),
         splitMetrics(r.net, x, t, r.division.train, QStringLiteral("train"), lines)},
        {QStringLiteral("validation"),
         splitMetrics(r.net, x, t, r.division.validation, QStringLiteral("validation"), lines)},
        {QStringLiteral("test"),
         splitMetrics(r.net, x, t, r.division.test, QStringLiteral("test"), lines)}};
    cli::out(lines);
    MlpFile f;
    f.sensorId = sensorId;
    f.units = units;
    f.net = r.net;
    f.training = QJsonObject{
        {QStringLiteral("trainer"), QString::fromStdString(nn::toString(s.train.trainer))},
        {QStringLiteral("seed"), static_cast<qint64>(s.train.seed)},
        {QStringLiteral("epochs"), r.epochs},
        {QStringLiteral("best_epoch"), r.bestEpoch},
        {QStringLiteral("stop"), QString::fromStdString(nn::toString(r.reason))},
        {QStringLiteral("samples"), static_cast<qint64>(x.cols())},
        {QStringLiteral("division"),
         QJsonArray{s.train.trainRatio, s.train.validationRatio, s.train.testRatio}},
        {QStringLiteral("splits"), splits},
        {QStringLiteral("session"), manifest}};
    f.createdUtc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    f.software = QStringLiteral("accelcal " ACCELCAL_VERSION);
    if (!writeMlpFile(p.value(QStringLiteral("output")), f, error))
        return cli::fail(kVerb, error, cli::Failure);
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(train_nn, "train-nn", "train the MLP calibration model on table experiments", run);
