// accelcal train-nn: trains the MLP calibration model (docs/physics.md §3) on a session's table
// experiments (raw output → table reference specific force), plain or residual on the
// 30-parameter calibration (eq. 3.3), chooses on the validation pairs, states the chosen
// network's uncertainty (eq. 3.4) and writes accelcal-mlp JSON.
#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/fit_coefficients.h"
#include "adapters/formats/mlp_json.h"
#include "adapters/formats/table_data.h"
#include "adapters/usecase/mlp_training.h"
#include "app/cli.h"
#include "core/nn/train.h"

#include <QFileInfo>

#include <array>
#include <chrono>
#include <cmath>
#include <optional>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("train-nn");

struct Settings
{
    nn::TrainOptions train;
    long long maxSamples = kDefaultTrainingSamples;
    PairSelection pairs = PairSelection::Averaged;
    NetworkKind kind = NetworkKind::Auto;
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
    if (p.isSet(QStringLiteral("kind")) &&
        !parseNetworkKind(p.value(QStringLiteral("kind")).toStdString(), s.kind)) {
        error = QStringLiteral("--kind '%1' must be plain, residual or auto")
                    .arg(p.value(QStringLiteral("kind")));
        return false;
    }
    if (s.kind == NetworkKind::Residual && !p.isSet(QStringLiteral("coefficients"))) {
        error = QStringLiteral("--kind residual needs --coefficients C.json: the 30-parameter "
                               "calibration the network corrects");
        return false;
    }
    if (p.isSet(QStringLiteral("pairs")) &&
        !parsePairSelection(p.value(QStringLiteral("pairs")).toStdString(), s.pairs)) {
        error = QStringLiteral("--pairs '%1' must be averaged or decimated")
                    .arg(p.value(QStringLiteral("pairs")));
        return false;
    }
    long long seed = 1, epochs = defaultEpochs(s.train.trainer);
    namespace r = nn::train_ranges; // the table page's ranges too
    if (!cli::intOption(p, QStringLiteral("seed"), r::seed, seed, error) ||
        !cli::intOption(p, QStringLiteral("epochs"), r::epochs, epochs, error) ||
        !cli::intOption(p, QStringLiteral("max-samples"), r::maxSamples, s.maxSamples, error) ||
        !cli::realOption(p, QStringLiteral("learning-rate"), r::learningRate, s.train.learningRate,
                         error) ||
        !cli::realOption(p, QStringLiteral("momentum"), r::momentum, s.train.momentum, error) ||
        !cli::realOption(p, QStringLiteral("regularization"), r::regularization,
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
        {QStringLiteral("hidden"),
         QStringLiteral("Hidden layer sizes (default 10,10; the "
                        "paper's 50,50)."),
         QStringLiteral("N,N")},
        {QStringLiteral("kind"),
         QStringLiteral("plain (raw output to specific force), residual (the correction added "
                        "to --coefficients' output) or auto (default: with --coefficients both, "
                        "and the one that beats it on the validation pairs; without, plain)."),
         QStringLiteral("KIND")},
        {QStringLiteral("seed"),
         QStringLiteral("Seed of division and initial weights (default 1)."), QStringLiteral("N")},
        {QStringLiteral("epochs"), QStringLiteral("Epoch limit (default 1000 lm, 20000 gdm)."),
         QStringLiteral("N")},
        {QStringLiteral("pairs"),
         QStringLiteral("Training pairs: averaged (default: the table samples whose reference "
                        "falls in one 0.5 m/s² cell averaged into one pair, so each pair carries "
                        "a fraction of one sample's noise) or decimated (every k-th raw sample, "
                        "the paper's way)."),
         QStringLiteral("HOW")},
        {QStringLiteral("max-samples"),
         QStringLiteral("At most N training pairs: every k-th cell or sample (default 1000)."),
         QStringLiteral("N")},
        {QStringLiteral("learning-rate"), QStringLiteral("gdm: α (default 0.01)."),
         QStringLiteral("A")},
        {QStringLiteral("momentum"), QStringLiteral("gdm: δ (default 0.65)."), QStringLiteral("D")},
        {QStringLiteral("regularization"),
         QStringLiteral("Weight decay ρ: minimise (1 − ρ)·MSE + ρ·mean squared weight (default "
                        "1e-5; 0: plain MSE)."),
         QStringLiteral("R")},
        {QStringLiteral("coefficients"),
         QStringLiteral("The session's 30-parameter calibration (fit -o): what a residual network "
                        "corrects; the network is compared with it on the held-out validation "
                        "pairs and is not written unless it is better on every axis (or "
                        "--force)."),
         QStringLiteral("C.json")},
        {QStringLiteral("quiet"), QStringLiteral("No per-epoch progress.")},
    });
    p.addOption(QCommandLineOption(
        QStringLiteral("force"),
        QStringLiteral("Write the network even when it does not beat --coefficients on held-out "
                       "data (and use a --coefficients file exported with --force).")));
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
    NetworkTrainingRequest rq;
    QString sensorId, units;
    std::optional<CoefficientsFile> coeffs;
    std::optional<std::array<StoredAxisUncertainty, 3>> slideU;
    const bool force = p.isSet(QStringLiteral("force"));
    try {
        if (p.isSet(QStringLiteral("coefficients"))) {
            const QString file = p.value(QStringLiteral("coefficients"));
            coeffs = readCoefficientsFile(file);
            if (!cli::acceptCoefficients(kVerb, *coeffs, file, force, code))
                return code;
            slideU = axisUncertaintyAt1gFromJson(coeffs->fit, file.toStdString());
            rq.slide = coeffs->model;
        }
        const LoadedSession session = loadSession(manifest);
        rq.pairs = selectTrainingPairs(loadTablePairs(session, manifest.toStdString()), s.pairs,
                                       s.maxSamples);
        sensorId = QString::fromStdString(session.info.sensorId);
        units = QString::fromStdString(session.info.units);
        try {
            rq.noise = measureSessionNoise(session, manifest.toStdString());
        } catch (const InputError &e) {
            // The network stands without it; its uncertainty then keeps the pairs' noise.
            cli::err(QStringLiteral("train-nn: note: no noise estimate, the uncertainty is an "
                                    "upper bound: %1\n")
                         .arg(QString::fromStdString(e.what())));
        }
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
    const nn::MatrixXd &x = rq.pairs.training.x, &t = rq.pairs.training.t;
    if (x.cols() < 10)
        return cli::fail(kVerb,
                         QStringLiteral("only %1 %2 table pairs: at least 10 are needed")
                             .arg(x.cols())
                             .arg(QString::fromLatin1(toString(s.pairs))),
                         cli::BadInput);
    // LM converges in tens of epochs: show each; gradient descent needs thousands.
    const int every = s.train.trainer == nn::Trainer::LevenbergMarquardt
                          ? 1
                          : std::max(1, s.train.maxEpochs / 100);
    if (!s.quiet) {
        s.train.progress = [every](const nn::EpochReport &e) {
            if (e.epoch % every == 0)
                cli::out(QStringLiteral("epoch %1  train %2  validation %3  mu %4\n")
                             .arg(e.epoch, 6)
                             .arg(e.train, 0, 'e', 3)
                             .arg(e.validation, 0, 'e', 3)
                             .arg(e.mu, 0, 'e', 1));
            return true;
        };
        rq.starting = [](const std::string &kind) {
            cli::out(
                QStringLiteral("training %1\n").arg(QString::fromStdString(networkName(kind))));
        };
        rq.uncertaintyFold = [](int fold, int folds) {
            cli::out(QStringLiteral("uncertainty: training without held-out block fold %1 of %2\n")
                         .arg(fold)
                         .arg(folds));
        };
    }
    rq.options = s.train;
    rq.kind = s.kind;
    const auto t0 = std::chrono::steady_clock::now();
    const NetworkTrainingOutcome o = trainCalibrationNetwork(rq);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    QString lines;
    for (const NetworkCandidate &c : o.candidates) {
        const nn::TrainResult &r = c.result;
        lines += QStringLiteral("%1: %2 on %3 %4 pairs, %5 weights: %6 after %7 epochs (best %8), "
                                "%9 s\n")
                     .arg(QString::fromStdString(c.kind + " MLP"),
                          QString::fromStdString(nn::toString(s.train.trainer)))
                     .arg(x.cols())
                     .arg(QString::fromLatin1(toString(s.pairs)))
                     .arg(r.net.weightCount())
                     .arg(QString::fromStdString(nn::toString(r.reason)))
                     .arg(r.epochs)
                     .arg(r.bestEpoch)
                     .arg(c.seconds, 0, 'f', 2);
        for (const SplitMetrics &m : splitMetrics(r.net, x, t, r.division)) {
            const QString name = QString::fromStdString(m.name);
            if (m.samples == 0) {
                lines += QStringLiteral("  %1: no samples\n").arg(name, -10);
                continue;
            }
            lines += QStringLiteral("  %1 %2 samples  R %3  MSE x %4  y %5  z %6 (m/s²)²\n")
                         .arg(name + QLatin1Char(':'), -11)
                         .arg(m.samples, 6)
                         .arg(m.metrics.rOverall, 0, 'f', 6)
                         .arg(m.metrics.mse.x(), 0, 'e', 3)
                         .arg(m.metrics.mse.y(), 0, 'e', 3)
                         .arg(m.metrics.mse.z(), 0, 'e', 3);
        }
    }
    // The test split, which no choice saw, with the pairs' noise removed (eq. 3.4).
    const auto testLine = [](const QString &name, const HeldOutError &e) {
        QString line = QStringLiteral("  %1").arg(name, -20);
        for (int k = 0; k < 3; ++k)
            line += QStringLiteral(" %1 %2 ± %3")
                        .arg(QLatin1Char(static_cast<char>('x' + k)))
                        .arg(e.mse(k), 9, 'e', 2)
                        .arg(e.mseSigma(k), 0, 'e', 1);
        return line + QLatin1Char('\n');
    };
    const HeldOutError &firstTest = o.candidates.front().test;
    lines += QStringLiteral("test split, %1 pairs: MSE %2 (m/s²)², ± 1σ (physics.md eq. 3.4)\n")
                 .arg(firstTest.pairs)
                 .arg(firstTest.noiseRemoved ? QStringLiteral("above the noise floor")
                                             : QStringLiteral("(no noise estimate: noise in it)"));
    if (o.slideTest)
        lines += testLine(QStringLiteral("30-parameter model"), *o.slideTest);
    for (const NetworkCandidate &c : o.candidates)
        lines += testLine(QString::fromStdString(c.kind + " MLP"), c.test);
    lines += QStringLiteral("trained in %1 s\n").arg(seconds, 0, 'f', 2);
    cli::out(lines);
    if (o.judged) {
        const QString sentence = QString::fromStdString(o.sentence());
        if (!o.beatsSlide && !force)
            return cli::fail(kVerb, sentence + QStringLiteral(": not written (--force writes it)"),
                             cli::NotDetermined);
        cli::out(sentence + (o.beatsSlide
                                 ? QStringLiteral("\n")
                                 : QStringLiteral("; %1 written because of --force\n")
                                       .arg(QString::fromStdString(networkName(o.chosen().kind)))));
    }
    if (const auto &u = o.network.uncertainty) {
        QString line =
            QStringLiteral("uncertainty of %1's output (k = %2, physics.md eq. 3.4, 3.5, from %3 "
                           "held-out pairs and blocks%4): x %5  y %6  z %7 m/s²")
                .arg(QString::fromStdString(networkName(o.chosen().kind)))
                .arg(u->coverageFactor, 0, 'g', 3)
                .arg(u->pairs)
                .arg(u->noiseRemoved ? QStringLiteral(", their noise removed")
                                     : QStringLiteral(", their noise in it: an upper bound"))
                .arg(u->expanded(0), 0, 'f', 4)
                .arg(u->expanded(1), 0, 'f', 4)
                .arg(u->expanded(2), 0, 'f', 4);
        if (slideU)
            line += QStringLiteral("; the 30-parameter calibration's U (worst at 1 g): x %1  y %2 "
                                   " z %3 m/s²")
                        .arg((*slideU)[0].worstMps2, 0, 'f', 4)
                        .arg((*slideU)[1].worstMps2, 0, 'f', 4)
                        .arg((*slideU)[2].worstMps2, 0, 'f', 4);
        cli::out(line + QLatin1Char('\n'));
    }
    MlpBaseSource base;
    if (coeffs)
        base = {QFileInfo(p.value(QStringLiteral("coefficients"))).fileName(), coeffs->createdUtc,
                coeffs->sensorId};
    const MlpFile f =
        mlpFileFromTraining(o, s.kind, s.train, x, t, sensorId, units, manifest, base);
    if (!writeMlpFile(p.value(QStringLiteral("output")), f, error))
        return cli::fail(kVerb, error, cli::Failure);
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(train_nn, "train-nn", "train the MLP calibration model on table experiments", run);
