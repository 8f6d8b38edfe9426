#include "core/formats/fit_coefficients.h"

#include <QDateTime>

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

} // namespace accelcal
