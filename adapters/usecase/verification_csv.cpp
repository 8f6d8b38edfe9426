#include "adapters/usecase/verification_csv.h"

#include "adapters/formats/json_util.h"

#include <QStringList>

#include <cmath>

namespace accelcal {

namespace {

QString csvNumber(double v)
{
    return std::isfinite(v) ? QString::number(v, 'g', 10) : QString();
}

} // namespace

QString verificationCsv(const std::vector<TableComparison> &rows)
{
    QString text = QStringLiteral("comparison,samples,mse_x,mse_y,mse_z,rms_x,rms_y,rms_z,"
                                  "max_x,max_y,max_z,r_x,r_y,r_z,r_overall,floor_x,floor_y,"
                                  "floor_z,mse_minus_floor_x,mse_minus_floor_y,mse_minus_floor_z,"
                                  "mse_minus_floor_sigma_x,mse_minus_floor_sigma_y,"
                                  "mse_minus_floor_sigma_z\n");
    for (const TableComparison &row : rows) {
        const ComparisonMetrics &m = row.metrics;
        QStringList cells{QString::fromStdString(row.id), QString::number(m.samples)};
        for (const Eigen::Vector3d *v : {&m.mse, &m.rms, &m.maxError, &m.r})
            for (int k = 0; k < 3; ++k)
                cells << csvNumber((*v)(k));
        cells << csvNumber(m.rOverall);
        for (const Vec3 NoiseFloor::*part :
             {&NoiseFloor::floor, &NoiseFloor::excess, &NoiseFloor::excessSigma})
            for (int k = 0; k < 3; ++k)
                cells << (row.floor ? csvNumber(((*row.floor).*part)(k)) : QString());
        text += cells.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return text;
}

bool writeVerificationCsv(const QString &fileName, const std::vector<TableComparison> &rows,
                          QString &error)
{
    return json::writeBytesFile(fileName, verificationCsv(rows).toUtf8(), error);
}

} // namespace accelcal
