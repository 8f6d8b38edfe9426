#include "adapters/usecase/mlp_training.h"

#include "accelcal_version.h"

#include "core/base/input_error.h"
#include "core/base/strformat.h"

#include <QDateTime>
#include <QJsonArray>

#include <chrono>
#include <limits>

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

const char *toString(NetworkKind k)
{
    switch (k) {
    case NetworkKind::Plain:
        return "plain";
    case NetworkKind::Residual:
        return "residual";
    case NetworkKind::Auto:
        break;
    }
    return "auto";
}

bool parseNetworkKind(const std::string &text, NetworkKind &out)
{
    for (NetworkKind k : {NetworkKind::Plain, NetworkKind::Residual, NetworkKind::Auto})
        if (text == toString(k)) {
            out = k;
            return true;
        }
    return false;
}

std::string networkName(const std::string &kind)
{
    return "the " + kind + " MLP";
}

namespace {

/// The pairs `idx` of `p`, then every pair of `more` (if given).
TablePairs pairsAt(const TablePairs &p, const std::vector<nn::Index> &idx,
                   const TablePairs *more = nullptr)
{
    TablePairs out;
    const Eigen::Index extra = more ? more->size() : 0;
    const auto n = static_cast<Eigen::Index>(idx.size());
    out.x.resize(3, n + extra);
    out.t.resize(3, n + extra);
    out.x.leftCols(n) = pairColumns(p.x, idx);
    out.t.leftCols(n) = pairColumns(p.t, idx);
    for (nn::Index i : idx)
        out.counts.push_back(p.counts[static_cast<std::size_t>(i)]);
    if (more) {
        out.x.rightCols(extra) = more->x;
        out.t.rightCols(extra) = more->t;
        out.counts.insert(out.counts.end(), more->counts.begin(), more->counts.end());
    }
    return out;
}

} // namespace

NetworkTrainingOutcome trainCalibrationNetwork(const NetworkTrainingRequest &rq)
{
    NetworkTrainingOutcome o;
    const TablePairs &tp = rq.pairs.training;
    const RawNoise *noise = rq.noise ? &*rq.noise : nullptr;
    std::vector<std::string> kinds;
    if (rq.kind == NetworkKind::Residual || (rq.kind == NetworkKind::Auto && rq.slide))
        kinds.emplace_back("residual");
    if (rq.kind != NetworkKind::Residual)
        kinds.emplace_back("plain");
    for (const std::string &kind : kinds) {
        if (rq.starting)
            rq.starting(kind);
        NetworkCandidate c;
        c.kind = kind;
        const auto t0 = std::chrono::steady_clock::now();
        c.result = kind == "residual" ? nn::trainResidual(tp.x, tp.t, *rq.slide, rq.options)
                                      : nn::train(tp.x, tp.t, rq.options);
        c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (rq.slide)
            c.verdict = judgeNetwork(c.result.net, *rq.slide, tp.x, tp.t, c.result.division);
        c.test = heldOutError(c.result.net, pairsAt(tp, c.result.division.test), noise);
        o.cancelled = c.result.reason == nn::StopReason::Cancelled;
        o.candidates.push_back(std::move(c));
        if (o.cancelled)
            break;
    }
    // The choice (physics.md §3, "Choosing the model"): among the candidates that beat the slide
    // calibration on every axis of the validation pairs, the lowest summed validation MSE; if
    // none does, that lowest one all the same, for --force, and the slide calibration stands.
    o.judged = rq.slide.has_value();
    const auto validationSum = [](const NetworkCandidate &c) {
        return c.verdict ? c.verdict->mseNetwork.sum() : 0.0;
    };
    double bestSum = std::numeric_limits<double>::infinity();
    o.beatsSlide = !o.judged;
    for (std::size_t i = 0; i < o.candidates.size(); ++i) {
        const bool beats = !o.judged || o.candidates[i].verdict->networkBetter;
        if ((beats && !o.beatsSlide) ||
            (beats == o.beatsSlide && validationSum(o.candidates[i]) < bestSum)) {
            o.best = i;
            bestSum = validationSum(o.candidates[i]);
            o.beatsSlide = beats;
        }
    }
    const NetworkCandidate &chosen = o.candidates[o.best];
    const TablePairs test = pairsAt(tp, chosen.result.division.test);
    if (rq.slide)
        o.slideTest = heldOutError(*rq.slide, test, noise);
    // Its uncertainty from every pair no choice saw: the test split and the left-out pairs.
    const TablePairs heldOut = pairsAt(tp, chosen.result.division.test, &rq.pairs.leftOut);
    o.network = chosen.result.net;
    if (heldOut.size() > 0) {
        o.heldOut = heldOutError(o.network, heldOut, noise);
        // And from blocks of the pairs held out whole (eq. 3.5): networks of the same kind and
        // options, without progress reports (the cancel flag still stops them).
        if (!o.cancelled) {
            nn::TrainOptions options = rq.options;
            options.progress = nullptr;
            const bool residual = chosen.kind == "residual";
            const BlockFolds folds;
            int fold = 0;
            const NetworkTrainer train = [&](const Eigen::MatrixXd &x, const Eigen::MatrixXd &t) {
                if (rq.uncertaintyFold)
                    rq.uncertaintyFold(++fold, folds.folds);
                return (residual ? nn::trainResidual(x, t, *rq.slide, options)
                                 : nn::train(x, t, options))
                    .net;
            };
            o.blockHeldOut = blockHeldOutError(tp, train, folds, noise);
        }
        o.network.uncertainty = networkUncertainty(o.heldOut, o.blockHeldOut);
    }
    return o;
}

std::string NetworkTrainingOutcome::sentence() const
{
    if (!judged)
        return {};
    const NetworkVerdict &first = *candidates.front().verdict;
    if (first.pairs == 0)
        return "no validation pairs: the MLP cannot be compared with the 30-parameter model";
    const auto mse = [](const Eigen::Vector3d &m) {
        return strformat("x %.2e  y %.2e  z %.2e", m.x(), m.y(), m.z());
    };
    std::string s = strformat("on %zu held-out validation pairs the MSE is ", first.pairs);
    for (std::size_t i = 0; i < candidates.size(); ++i)
        s += (i == 0 ? "" : ", ") + mse(candidates[i].verdict->mseNetwork) +
             (i == 0 ? " (m/s²)²" : "") + " for " + networkName(candidates[i].kind);
    s += " and " + mse(first.mseParametric) + " for the 30-parameter model: ";
    if (!beatsSlide)
        return s + "the MLP does not beat the 30-parameter model on held-out data";
    return s + networkName(chosen().kind) + " beats the 30-parameter model on every axis" +
           (candidates.size() > 1 ? " and is chosen" : "");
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

MlpFile mlpFileFromTraining(const NetworkTrainingOutcome &outcome, NetworkKind asked,
                            const nn::TrainOptions &options, const Eigen::MatrixXd &x,
                            const Eigen::MatrixXd &t, const QString &sensorId, const QString &units,
                            const QString &manifest, const MlpBaseSource &base)
{
    MlpFile f =
        mlpFileFromTraining(outcome.chosen().result, options, x, t, sensorId, units, manifest);
    f.net = outcome.network;
    if (f.net.residual())
        f.baseSource = base;
    QJsonObject candidates;
    for (const NetworkCandidate &c : outcome.candidates) {
        // No wall time: the same training writes the same file (the table page and train-nn).
        QJsonObject o{
            {QStringLiteral("epochs"), c.result.epochs},
            {QStringLiteral("stop"), QString::fromStdString(nn::toString(c.result.reason))}};
        if (c.verdict)
            o[QStringLiteral("validation_mse")] = vec3(c.verdict->mseNetwork);
        candidates[QString::fromStdString(c.kind)] = o;
    }
    f.training[QStringLiteral("kind_asked")] = QString::fromLatin1(toString(asked));
    f.training[QStringLiteral("candidates")] = candidates;
    if (outcome.judged) {
        f.training[QStringLiteral("slide_validation_mse")] =
            vec3(outcome.chosen().verdict->mseParametric);
        f.training[QStringLiteral("choice")] = QString::fromStdString(outcome.sentence());
    }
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
