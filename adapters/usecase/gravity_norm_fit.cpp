#include "adapters/usecase/gravity_norm_fit.h"

#include "adapters/formats/fit_coefficients.h"

#include <QJsonArray>

namespace accelcal {

QString robustLossName(RobustLoss loss)
{
    switch (loss) {
    case RobustLoss::Huber:
        return QStringLiteral("huber");
    case RobustLoss::Cauchy:
        return QStringLiteral("cauchy");
    case RobustLoss::None:
        break;
    }
    return QStringLiteral("none");
}

namespace {

QJsonObject adviceJson(const CrossValidationAdvice &a)
{
    return QJsonObject{{QStringLiteral("model"), QString::fromStdString(toString(a.model))},
                       {QStringLiteral("poses"), a.poses},
                       {QStringLiteral("distinct_orientations"), a.distinctOrientations},
                       {QStringLiteral("required_orientations"), a.required},
                       {QStringLiteral("more_poses"), a.morePoses},
                       {QStringLiteral("message"), QString::fromStdString(a.message)}};
}

} // namespace

QJsonObject gravityNormFitInfoJson(const GravityNormOutcome &o,
                                   const std::vector<StaticInterval> &intervals,
                                   const GravityNormRequest &request)
{
    const GravityNormFit &f = o.fit;
    QJsonArray spans;
    for (const StaticInterval &iv : intervals)
        spans.append(QJsonArray{iv.tBegin, iv.tEnd});
    QJsonObject info{
        {QStringLiteral("method"), QStringLiteral("gravity-norm")},
        {QStringLiteral("norm_model"), QString::fromStdString(toString(f.model))},
        {QStringLiteral("gauge"), QStringLiteral("upper-triangular T, positive diagonal")},
        {QStringLiteral("trials"), static_cast<int>(f.residuals.size())},
        {QStringLiteral("poses"), static_cast<int>(f.residuals.size())},
        {QStringLiteral("gravity_mps2"), o.settings.gravity},
        {QStringLiteral("condition"), f.condition},
        {QStringLiteral("rms_static_mps2"), f.rms},
        {QStringLiteral("raw_norm_spread_mps2"), f.rawNormSpread},
        {QStringLiteral("robust_loss"), robustLossName(o.settings.loss)},
        {QStringLiteral("static_intervals_s"), spans},
    };
    if (request.noise) {
        info[QStringLiteral("noise_model")] = noiseModelJson(*request.noise);
        info[QStringLiteral("chi2_per_dof")] = f.chi2PerDof;
    }
    if (o.advice.needed)
        info[QStringLiteral("cross_validation_advice")] = adviceJson(o.advice);
    return info;
}

GravityNormOutcome runGravityNormFit(const std::vector<StaticInterval> &intervals,
                                     double samplePeriod, const GravityNormRequest &request)
{
    GravityNormOutcome out;
    std::vector<Vec3> means;
    std::vector<double> counts;
    for (const StaticInterval &iv : intervals) {
        means.push_back(iv.mean);
        counts.push_back(static_cast<double>(iv.count()));
    }
    GravityNormSettings &s = out.settings;
    s = request.fit;
    if (request.noise && samplePeriod > 0.0)
        s.poseSigma = poseNormSigmas(means, counts, *request.noise, 1.0 / samplePeriod, s.gravity);
    if (request.autoModel) {
        out.selection = selectNormModel(means, s, request.criterion);
        if (!out.selection->anyDetermined) {
            out.refusal = diagnosePoses(means, 4).message;
            return out;
        }
        s.model = out.selection->chosen;
        out.advice = out.selection->advice;
    } else if (s.model != NormModel::Quadratic) {
        out.advice = crossValidationAdvice(means, s.model);
    }
    out.fit = fitGravityNorm(means, s);
    if (out.fit.status == GravityNormFit::Status::NotDetermined) {
        out.refusal = out.fit.message;
        return out;
    }
    // Never export a wrong calibration: not converged, a sensitivity far from nominal, or poses
    // that disagree (unless forced, and then the file says so on its first line).
    for (const std::string &w : gravityNormInconsistencies(
             out.fit, s.gravity, request.nominalScale, request.units.toStdString(), {}, &means, &s))
        out.notValid += (out.notValid.empty() ? "" : "; ") + w;
    CoefficientsFile c;
    c.forced = QString::fromStdString(out.notValid);
    c.sensorId = request.sensorId;
    c.units = request.units;
    c.model = out.fit.sensor;
    c.sigma = out.fit.sigma;
    c.fit = gravityNormFitInfoJson(out, intervals, request);
    c.temperatureRecorded = true;
    c.temperature = intervalsTemperatureSpan(intervals);
    stampCoefficients(c);
    out.coefficients = std::move(c);
    return out;
}

} // namespace accelcal
