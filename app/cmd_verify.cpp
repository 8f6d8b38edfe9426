// accelcal verify: the paper's Table 1 on the session's verification run — slide-calibrated
// output and (optionally) the MLP against the table reference, and against each other:
// per-axis MSE, RMS, R and the pooled R; next to each MSE the noise floor (the MSE the sensor's
// noise alone gives, core/verify/noise_floor.h) and the MSE with the floor removed.
#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/fit_coefficients.h"
#include "adapters/formats/mlp_json.h"
#include "adapters/formats/noise_json.h"
#include "adapters/formats/table_data.h"
#include "adapters/usecase/mlp_training.h"
#include "adapters/usecase/verification_csv.h"
#include "app/cli.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <array>
#include <cmath>
#include <optional>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("verify");

QJsonArray vec3(const Eigen::Vector3d &v)
{
    QJsonArray a;
    for (int k = 0; k < 3; ++k) // an undefined R (constant axis) is written as null
        a.append(std::isfinite(v(k)) ? QJsonValue(v(k)) : QJsonValue());
    return a;
}

QJsonObject toJson(const TableComparison &c)
{
    const ComparisonMetrics &m = c.metrics;
    QJsonObject o{{QStringLiteral("mse"), vec3(m.mse)},
                  {QStringLiteral("rms"), vec3(m.rms)},
                  {QStringLiteral("r"), vec3(m.r)},
                  {QStringLiteral("r_overall"),
                   std::isfinite(m.rOverall) ? QJsonValue(m.rOverall) : QJsonValue()}};
    if (c.floor) { // finite by construction: MSE, Σ and the Jacobians are
        o[QStringLiteral("noise_floor")] = vec3(c.floor->floor);
        o[QStringLiteral("mse_minus_floor")] = vec3(c.floor->excess);
        o[QStringLiteral("mse_minus_floor_sigma")] = vec3(c.floor->excessSigma);
    }
    return o;
}

QJsonObject toJson(const RawNoise &n)
{
    return QJsonObject{{QStringLiteral("source"), QString::fromStdString(n.source)},
                       {QStringLiteral("raw_sigma"), vec3(n.sigma())},
                       {QStringLiteral("rest_windows"), n.windows},
                       {QStringLiteral("rest_samples"), n.samples}};
}

QString tableRow(const QString &name, const ComparisonMetrics &m)
{
    QString s = QStringLiteral("%1").arg(name, -20);
    for (int k = 0; k < 3; ++k)
        s += QStringLiteral(" %1").arg(m.mse(k), 10, 'e', 3);
    for (int k = 0; k < 3; ++k)
        s += QStringLiteral(" %1").arg(m.rms(k), 9, 'f', 5);
    for (int k = 0; k < 3; ++k)
        s += QStringLiteral(" %1").arg(m.maxError(k), 8, 'f', 4);
    for (int k = 0; k < 3; ++k)
        s += QStringLiteral(" %1").arg(m.r(k), 9, 'f', 6);
    return s + QStringLiteral(" %1\n").arg(m.rOverall, 9, 'f', 6);
}

QString floorText(const std::vector<TableComparison> &rows, const RawNoise &noise,
                  const QString &units)
{
    const Vec3 sigma = noise.sigma();
    QString s = QStringLiteral("\nnoise floor: raw noise σ x, y, z = %1 %2 %3 %4 per sample, from "
                               "%5;\nfloor = mean over the run of diag(J·Σ·Jᵀ), J = ∂f/∂E (for the "
                               "linear model ≈ T·diag(σ²)·Tᵀ); MSE − floor ± 1σ estimates the "
                               "calibration error and may be negative within the noise\n")
                    .arg(sigma(0), 0, 'g', 4)
                    .arg(sigma(1), 0, 'g', 4)
                    .arg(sigma(2), 0, 'g', 4)
                    .arg(units, QString::fromStdString(noise.source));
    s += QStringLiteral("%1 %2 %3\n")
             .arg(QStringLiteral("comparison"), -20)
             .arg(QStringLiteral("floor x, y, z (m/s²)²"), -32)
             .arg(QStringLiteral("MSE − floor x, y, z (m/s²)², ± 1σ"));
    for (const TableComparison &c : rows) {
        if (!c.floor)
            continue;
        QString line = QStringLiteral("%1").arg(QString::fromStdString(c.id), -20);
        for (int k = 0; k < 3; ++k)
            line += QStringLiteral(" %1").arg(c.floor->floor(k), 10, 'e', 3);
        for (int k = 0; k < 3; ++k)
            line += QStringLiteral("  %1 ± %2")
                        .arg(c.floor->excess(k), 10, 'e', 2)
                        .arg(c.floor->excessSigma(k), 0, 'e', 1);
        s += line + QLatin1Char('\n');
    }
    return s;
}

/// "recommended: ..." (physics.md §3, "Choosing the model"); empty without both models.
QString recommendationText(const ModelRecommendation &r)
{
    if (!r.available)
        return {};
    const QString what =
        r.aboveFloor ? QStringLiteral("MSE above the noise floor") : QStringLiteral("MSE");
    if (r.mlp)
        return QStringLiteral("recommended: the %1 MLP: its %2 is at or below the slide "
                              "calibration's on every axis of the verification run\n")
            .arg(r.mlpResidual ? QStringLiteral("residual") : QStringLiteral("plain"), what);
    if (r.mlpLowerAxes == 3)
        return QStringLiteral("recommended: the slide calibration (30 parameters): the MLP's %1 "
                              "is at or below it on every axis, but the MLP states no "
                              "uncertainty (its file is from before AccelCal stated one: train "
                              "it again); the MLP is for comparison\n")
            .arg(what);
    return QStringLiteral("recommended: the slide calibration (30 parameters): the MLP's %1 is "
                          "at or below it on %2 of 3 axes only; the MLP is for comparison\n")
        .arg(what)
        .arg(r.mlpLowerAxes);
}

using SlideUncertainty = std::optional<std::array<StoredAxisUncertainty, 3>>;

QString mps2(const Eigen::Vector3d &v)
{
    return QStringLiteral("x %1  y %2  z %3 m/s²")
        .arg(v(0), 0, 'f', 4)
        .arg(v(1), 0, 'f', 4)
        .arg(v(2), 0, 'f', 4);
}

Eigen::Vector3d worstAt1g(const std::array<StoredAxisUncertainty, 3> &u)
{
    return Eigen::Vector3d(u[0].worstMps2, u[1].worstMps2, u[2].worstMps2);
}

/// What the network is and sits on, and the two models' stated uncertainties (k = 2).
QString networkText(const MlpFile &f, const QString &nnName, bool baseIsCoefficients,
                    const QString &coefficientsName, const SlideUncertainty &slideU)
{
    QString s;
    if (f.net.residual())
        s += QStringLiteral("MLP %1: residual on the 30-parameter calibration %2 (physics.md eq. "
                            "3.3)%3\n")
                 .arg(nnName, f.baseSource.file.isEmpty() ? QStringLiteral("its file holds")
                                                          : f.baseSource.file)
                 .arg(baseIsCoefficients
                          ? QStringLiteral(", the same as %1").arg(coefficientsName)
                          : QStringLiteral("; note: not %1's model: the MLP's output is its "
                                           "own base's plus its correction")
                                .arg(coefficientsName));
    else
        s += QStringLiteral("MLP %1: plain (raw output to specific force)\n").arg(nnName);
    if (const auto &u = f.net.uncertainty)
        s += QStringLiteral("expanded uncertainty (k = %1) of the MLP's output: %2, from %3 "
                            "held-out table pairs%4 (physics.md eq. 3.4, 3.5)\n")
                 .arg(u->coverageFactor, 0, 'g', 3)
                 .arg(mps2(u->expanded))
                 .arg(u->pairs)
                 .arg(u->noiseRemoved ? QStringLiteral(", their noise removed")
                                      : QStringLiteral(", their noise in it: an upper bound"));
    else
        s += QStringLiteral("the MLP states no uncertainty (its file is from before AccelCal "
                            "stated one)\n");
    if (slideU)
        s += QStringLiteral("expanded uncertainty (k = %1) of the slide calibration: %2, worst "
                            "at 1 g (%3)\n")
                 .arg((*slideU)[0].coverageFactor, 0, 'g', 3)
                 .arg(mps2(worstAt1g(*slideU)))
                 .arg(coefficientsName);
    return s;
}

QJsonObject networkJson(const MlpFile &f, bool baseIsCoefficients)
{
    QJsonObject o{{QStringLiteral("kind"),
                   f.net.residual() ? QStringLiteral("residual") : QStringLiteral("plain")}};
    if (f.net.residual())
        o[QStringLiteral("base")] =
            QJsonObject{{QStringLiteral("file"), f.baseSource.file},
                        {QStringLiteral("created_utc"), f.baseSource.createdUtc},
                        {QStringLiteral("same_as_coefficients"), baseIsCoefficients}};
    if (const auto &u = f.net.uncertainty)
        o[QStringLiteral("uncertainty")] =
            QJsonObject{{QStringLiteral("expanded_mps2"), vec3(u->expanded)},
                        {QStringLiteral("coverage_factor"), u->coverageFactor},
                        {QStringLiteral("pairs"), u->pairs},
                        {QStringLiteral("noise_removed"), u->noiseRemoved}};
    return o;
}

QString tableText(const std::vector<TableComparison> &rows, const PairedSeries &ver)
{
    QString s = QStringLiteral("verification run: %1 samples, %2 s to %3 s\n\n")
                    .arg(ver.size())
                    .arg(ver.t.front(), 0, 'f', 2)
                    .arg(ver.t.back(), 0, 'f', 2);
    s += QStringLiteral("%1 %2 %3 %4 %5 %6\n")
             .arg(QStringLiteral("comparison"), -20)
             .arg(QStringLiteral("MSE x, y, z (m/s²)²"), -32)
             .arg(QStringLiteral("RMS x, y, z (m/s²)"), -29)
             .arg(QStringLiteral("max |err| (m/s²)"), -26)
             .arg(QStringLiteral("R x, y, z"), -26)
             .arg(QStringLiteral("R all"));
    for (const TableComparison &c : rows)
        s += tableRow(QString::fromStdString(c.id), c.metrics);
    return s;
}

int run(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Compare the slide calibration (and the MLP) with the table on the verification run."));
    p.addPositionalArgument(QStringLiteral("SESSION.json"), QStringLiteral("Session manifest."));
    p.addOptions({{QStringLiteral("coefficients"),
                   QStringLiteral("Slide calibration (accelcal-coefficients JSON)."),
                   QStringLiteral("C.json")},
                  {QStringLiteral("nn"), QStringLiteral("MLP model (accelcal-mlp JSON)."),
                   QStringLiteral("NN.json")},
                  {QStringLiteral("noise"),
                   QStringLiteral("Noise model from accelcal noise --json (raw units) for the "
                                  "noise floor; default: measured on the session's rests."),
                   QStringLiteral("NOISE.json")},
                  {QStringLiteral("csv"),
                   QStringLiteral("Also write the table as CSV (the GUI's Export table; "
                                  "docs/formats.md)."),
                   QStringLiteral("FILE.csv")},
                  {QStringLiteral("json"), QStringLiteral("Print one JSON object on stdout.")}});
    p.addOption(cli::forceCoefficientsOption());
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    if (!cli::checkArgs(p, kVerb, QStringLiteral("SESSION.json"),
                        {{QStringLiteral("coefficients"), QStringLiteral("--coefficients C.json")}},
                        code))
        return code;
    const QString manifest = p.positionalArguments().front();
    PairedSeries ver;
    CoefficientsFile coeffs;
    SlideUncertainty slideU;
    std::optional<MlpFile> mlp;
    std::optional<RawNoise> noise;
    QString units;
    try {
        const LoadedSession session = loadSession(manifest);
        units = QString::fromStdString(session.info.units);
        ver = loadVerificationPairs(session, manifest.toStdString());
        if (p.isSet(QStringLiteral("noise"))) {
            const QString file = p.value(QStringLiteral("noise"));
            const double rate = sampleRateHz(session.samples);
            if (!(rate > 0.0))
                throw InputError(manifest.toStdString(),
                                 "the samples have no sample rate to apply the noise model at");
            noise = noiseFromModel(readNoiseModelFile(file), rate, file.toStdString());
        } else {
            try {
                noise = measureSessionNoise(session, manifest.toStdString());
            } catch (const InputError &e) {
                // The comparison stands without it; say why the floor is missing.
                cli::err(QStringLiteral("verify: note: no noise floor: %1\n")
                             .arg(QString::fromStdString(e.what())));
            }
        }
        coeffs = readCoefficientsFile(p.value(QStringLiteral("coefficients")));
        if (!cli::acceptCoefficients(kVerb, coeffs, p.value(QStringLiteral("coefficients")),
                                     p.isSet(QStringLiteral("force")), code))
            return code;
        slideU = axisUncertaintyAt1gFromJson(coeffs.fit,
                                             p.value(QStringLiteral("coefficients")).toStdString());
        if (p.isSet(QStringLiteral("nn"))) {
            mlp = readMlpFile(p.value(QStringLiteral("nn")));
            checkCalibrationNetwork(mlp->net, p.value(QStringLiteral("nn")).toStdString());
        }
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
    const std::vector<TableComparison> rows = verifyAgainstTable(
        ver, &coeffs.model, mlp ? &mlp->net : nullptr, noise ? &*noise : nullptr);
    // Never print inf or nan as results (R may be undefined: it is reported as such).
    for (const TableComparison &c : rows) {
        const ComparisonMetrics &m = c.metrics;
        const bool finite =
            m.mse.allFinite() && m.rms.allFinite() &&
            (!c.floor || (c.floor->floor.allFinite() && c.floor->excess.allFinite() &&
                          c.floor->excessSigma.allFinite()));
        if (!finite)
            return cli::fail(
                kVerb,
                QStringLiteral(
                    "%1: the %2 comparison is not finite (the calibrated values or their "
                    "errors overflow): this calibration does not fit this sensor's "
                    "output")
                    .arg(c.id.rfind("slide", 0) == 0 ? p.value(QStringLiteral("coefficients"))
                                                     : p.value(QStringLiteral("nn")),
                         QString::fromStdString(c.id)),
                cli::BadInput);
    }
    if (p.isSet(QStringLiteral("csv"))) {
        QString error;
        if (!writeVerificationCsv(p.value(QStringLiteral("csv")), rows, error))
            return cli::fail(kVerb, error, cli::Failure);
    }
    const bool baseIsCoefficients =
        mlp && mlp->net.residual() && mlp->net.base()->theta == coeffs.model.theta;
    const QString coefficientsName = QFileInfo(p.value(QStringLiteral("coefficients"))).fileName();
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject comparisons;
        for (const TableComparison &c : rows)
            comparisons[QString::fromStdString(c.id)] = toJson(c);
        QJsonObject top{{QStringLiteral("comparisons"), comparisons}};
        if (noise)
            top[QStringLiteral("noise")] = toJson(*noise);
        if (!coeffs.forced.isEmpty()) // made with a forced file: the result says so
            top[QStringLiteral("forced")] = forcedBanner(coeffs.forced);
        if (const ModelRecommendation r = recommendModel(rows); r.available)
            top[QStringLiteral("recommended")] =
                r.mlp ? QStringLiteral("mlp") : QStringLiteral("slide");
        if (mlp)
            top[QStringLiteral("mlp")] = networkJson(*mlp, baseIsCoefficients);
        if (slideU)
            top[QStringLiteral("slide_uncertainty")] =
                QJsonObject{{QStringLiteral("worst_1g_mps2"), vec3(worstAt1g(*slideU))},
                            {QStringLiteral("coverage_factor"), (*slideU)[0].coverageFactor}};
        cli::out(QString::fromUtf8(QJsonDocument(top).toJson(QJsonDocument::Compact) + '\n'));
    } else {
        if (!coeffs.forced.isEmpty())
            cli::out(forcedBanner(coeffs.forced) + QStringLiteral("\n"));
        cli::out(tableText(rows, ver));
        if (noise)
            cli::out(floorText(rows, *noise, units));
        cli::out(recommendationText(recommendModel(rows)));
        if (mlp)
            cli::out(networkText(*mlp, QFileInfo(p.value(QStringLiteral("nn"))).fileName(),
                                 baseIsCoefficients, coefficientsName, slideU));
    }
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(verify, "verify", "compare slide calibration and MLP with the table reference", run);
