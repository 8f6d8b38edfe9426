#include "core/model/thermal_model.h"

namespace accelcal {

namespace {

/// Σₖ c(:, k−1)·xᵏ for k = 1 … cols.
Vec3 polynomial(const Eigen::Matrix<double, 3, Eigen::Dynamic> &c, double x)
{
    Vec3 sum = Vec3::Zero();
    double p = 1.0;
    for (Eigen::Index k = 0; k < c.cols(); ++k) {
        p *= x;
        sum += c.col(k) * p;
    }
    return sum;
}

} // namespace

Vec3 ThermalModel::offsetAt(double c) const
{
    return polynomial(offset, clamp(c) - refC);
}

Vec3 ThermalModel::sensitivityAt(double c) const
{
    return polynomial(sensitivity, clamp(c) - refC);
}

Vec3 ThermalModel::compensate(const Vec3 &fRef, double c) const
{
    const Vec3 s = sensitivityAt(c);
    return (fRef - offsetAt(c)).cwiseQuotient(Vec3::Ones() + s);
}

} // namespace accelcal
