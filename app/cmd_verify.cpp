// accelcal verify: the paper's Table 1 on the session's verification run — slide-calibrated
// output and (optionally) the MLP against the table reference, and against each other:
// per-axis MSE, RMS, R and the pooled R.
#include "app/cli.h"
#include "core/formats/coefficients_json.h"
#include "core/formats/mlp_json.h"
#include "core/formats/table_data.h"

#include <QJsonArray>
#include <QJsonDocument>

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

QJsonObject toJson(const ComparisonMetrics &m)
{
    return QJsonObject{{QStringLiteral("mse"), vec3(m.mse)},
                       {QStringLiteral("rms"), vec3(m.rms)},
                       {QStringLiteral("r"), vec3(m.r)},
                       {QStringLiteral("r_overall"),
                        std::isfinite(m.rOverall) ? QJsonValue(m.rOverall) : QJsonValue()}};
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

QString tableText(const std::vector<std::pair<QString, ComparisonMetrics>> &rows,
                  const PairedSeries &ver)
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
    for (const auto &[name, m] : rows)
        s += tableRow(name, m);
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
                  {QStringLiteral("json"), QStringLiteral("Print one JSON object on stdout.")}});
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
    std::optional<MlpFile> mlp;
    try {
        const LoadedSession session = loadSession(manifest);
        ver = loadVerificationPairs(session, manifest.toStdString());
        coeffs = readCoefficientsFile(p.value(QStringLiteral("coefficients")));
        if (p.isSet(QStringLiteral("nn"))) {
            mlp = readMlpFile(p.value(QStringLiteral("nn")));
            if (mlp->net.inputs() != 3 || mlp->net.outputs() != 3)
                throw InputError(p.value(QStringLiteral("nn")).toStdString(),
                                 "the network maps " + std::to_string(mlp->net.inputs()) +
                                     " inputs to " + std::to_string(mlp->net.outputs()) +
                                     " outputs; a calibration maps 3 to 3");
        }
    } catch (const InputError &e) {
        return cli::fail(kVerb, QString::fromStdString(e.what()), cli::BadInput);
    }
    Eigen::Matrix<double, Eigen::Dynamic, 3> slide;
    applyModel(coeffs.model, ver.raw, slide);
    std::vector<std::pair<QString, ComparisonMetrics>> rows{
        {QStringLiteral("slide_vs_reference"), compareSeries(slide, ver.reference)}};
    if (mlp) {
        const ForceSeries out = mlp->net.predict(ver.raw.transpose()).transpose();
        rows.emplace_back(QStringLiteral("mlp_vs_reference"), compareSeries(out, ver.reference));
        rows.emplace_back(QStringLiteral("slide_vs_mlp"), compareSeries(slide, out));
    }
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject comparisons;
        for (const auto &[name, m] : rows)
            comparisons[name] = toJson(m);
        cli::out(QString::fromUtf8(
            QJsonDocument(QJsonObject{{QStringLiteral("comparisons"), comparisons}})
                .toJson(QJsonDocument::Compact) +
            '\n'));
    } else {
        cli::out(tableText(rows, ver));
    }
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(verify, "verify", "compare slide calibration and MLP with the table reference", run);
