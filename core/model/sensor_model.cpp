#include "core/model/sensor_model.h"

#include <Eigen/LU>

#include <cmath>

namespace accelcal {

std::string toString(ModelKind kind)
{
    return kind == ModelKind::Linear ? "linear" : "quadratic";
}

bool parseModelKind(const std::string &text, ModelKind &out)
{
    if (text == "linear") {
        out = ModelKind::Linear;
        return true;
    }
    if (text == "quadratic") {
        out = ModelKind::Quadratic;
        return true;
    }
    return false;
}

Mat3 SensorModel::jacobian(const Vec3 &e) const
{
    // d(E12)/dE and d(E2)/dE for the ordering [ExEy, EyEz, EzEx] and [Ex², Ey², Ez²].
    Mat3 d12;
    d12 << e.y(), e.x(), 0.0, //
        0.0, e.z(), e.y(),    //
        e.z(), 0.0, e.x();
    const Mat3 d2 = (2.0 * e).asDiagonal();
    return T() + A() * d12 + S() * d2;
}

SensorModel SensorModel::fromBlocks(ModelKind kind, const Mat3 &T, const Mat3 &A, const Mat3 &S,
                                    const Vec3 &b)
{
    SensorModel m;
    m.kind = kind;
    m.theta.block<3, 3>(0, theta_cols::T) = T;
    m.theta.block<3, 3>(0, theta_cols::A) = A;
    m.theta.block<3, 3>(0, theta_cols::S) = S;
    m.theta.col(theta_cols::b) = b;
    return m;
}

SensorModel SensorModel::ideal(double unitsPerG, double gravity)
{
    return fromBlocks(ModelKind::Linear, Mat3::Identity() * (gravity / unitsPerG), Mat3::Zero(),
                      Mat3::Zero(), Vec3::Zero());
}

void applyModel(const SensorModel &model,
                const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3>> &raw,
                Eigen::Matrix<double, Eigen::Dynamic, 3> &out)
{
    out.resize(raw.rows(), 3);
    for (Eigen::Index i = 0; i < raw.rows(); ++i)
        out.row(i) = model.apply(raw.row(i).transpose()).transpose();
}

bool invertModel(const SensorModel &model, const Vec3 &f, Vec3 &e, double tol)
{
    const Eigen::PartialPivLU<Mat3> lin(model.T());
    e = lin.solve(f - model.b());
    for (int it = 0; it < 50; ++it) {
        const Vec3 r = model.apply(e) - f;
        if (r.norm() < tol)
            return true;
        e -= model.jacobian(e).partialPivLu().solve(r);
        if (!e.allFinite())
            return false;
    }
    return (model.apply(e) - f).norm() < tol * 10.0;
}

} // namespace accelcal
