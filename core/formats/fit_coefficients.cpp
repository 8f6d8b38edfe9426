#include "core/formats/fit_coefficients.h"

#include "core/formats/json_util.h"

#include <QDateTime>
#include <QJsonArray>

namespace accelcal {

QJsonObject fitInfoJson(const FitResult &f)
{
    return QJsonObject{{QStringLiteral("method"), QStringLiteral("slide+static")},
                       {QStringLiteral("trials"), f.usedTrials},
                       {QStringLiteral("condition"), f.condition},
                       {QStringLiteral("rms_static_mps2"), f.rmsStaticMps2},
                       {QStringLiteral("rms_displacement_mm"), f.rmsDisplacementMm},
                       {QStringLiteral("variant"), QString::fromStdString(describe(f.variant))},
                       {QStringLiteral("chi2"), f.chi2},
                       {QStringLiteral("dof"), f.dof},
                       {QStringLiteral("sigma_scaled_by_chi2"), f.covarianceScaled},
                       {QStringLiteral("fixture_precision_deg"), f.fixturePrecisionDeg}};
}

CoefficientsFile coefficientsFromFit(const FitResult &f, const SessionInfo &info)
{
    CoefficientsFile c;
    c.sensorId = QString::fromStdString(info.sensorId);
    c.units = QString::fromStdString(info.units);
    c.model = f.model;
    c.sigma = f.sigma;
    c.fit = fitInfoJson(f);
    c.createdUtc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    c.software = QStringLiteral("accelcal " ACCELCAL_VERSION);
    return c;
}

QJsonObject jointFitInfoJson(const JointResult &j)
{
    QJsonObject o = fitInfoJson(j.fit);
    o[QStringLiteral("method")] = QStringLiteral("joint");
    o[QStringLiteral("fixture_prior_deg")] = j.fit.fixturePrecisionDeg;
    o[QStringLiteral("norm_rows")] = j.normRows;
    o[QStringLiteral("orientation_rows")] = j.orientationRows;
    o[QStringLiteral("slide_rows")] = j.slideRows;
    o[QStringLiteral("poses")] = j.poses;
    o[QStringLiteral("rms_norm_mps2")] = j.rmsNormMps2;
    o[QStringLiteral("gauss_newton_iterations")] = j.iterations;
    if (j.sensitivity.rows.empty())
        return o;
    QJsonArray rows;
    for (const PriorSensitivityRow &r : j.sensitivity.rows) {
        QJsonObject row{{QStringLiteral("label"), QString::fromStdString(r.label)},
                        {QStringLiteral("scale"), r.scale},
                        {QStringLiteral("determined"), r.determined}};
        if (r.scale > 0.0)
            row[QStringLiteral("prior_deg")] = r.priorDeg;
        if (r.determined) {
            row[QStringLiteral("max_output_change_mps2")] = r.maxOutputChangeMps2;
            row[QStringLiteral("max_parameter_change_sigma")] = r.maxParameterChangeSigma;
            row[QStringLiteral("parameter")] = QString::fromStdString(r.worstParameter);
        }
        if (!r.note.empty())
            row[QStringLiteral("note")] = QString::fromStdString(r.note);
        rows.append(row);
    }
    o[QStringLiteral("prior_sensitivity")] = rows;
    o[QStringLiteral("prior_dependence")] =
        j.sensitivity.strong ? QStringLiteral("strong") : QStringLiteral("weak");
    return o;
}

CoefficientsFile coefficientsFromJointFit(const JointResult &j, const SessionInfo &info)
{
    CoefficientsFile c = coefficientsFromFit(j.fit, info);
    c.fit = jointFitInfoJson(j);
    return c;
}

QJsonObject noiseModelJson(const NoiseModel &m)
{
    return QJsonObject{{QStringLiteral("units"), QStringLiteral("raw units")},
                       {QStringLiteral("white_noise_density"), json::toJson(m.whiteNoiseDensity)},
                       {QStringLiteral("bias_instability"), json::toJson(m.biasInstability)}};
}

} // namespace accelcal
