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
    // ∂f/∂E = T + A·∂(E12)/∂E + S·∂(E2)/∂E for the ordering [ExEy, EyEz, EzEx] and [Ex², Ey², Ez²]:
    // ∂(E12)/∂E has rows (Ey, Ex, 0), (0, Ez, Ey), (Ez, 0, Ex) and ∂(E2)/∂E = 2·diag(E), so
    // column j is T's column j plus the A and S columns that E_j multiplies. Written out column
    // by column: the simulator calls this for every sample, and the two 3×3 products it replaces
    // were a fifth of a simulated session's time under ASan.
    const auto a = [this](int k) { return theta.col(theta_cols::A + k); };
    const auto s = [this](int k) { return theta.col(theta_cols::S + k); };
    Mat3 j = theta.block<3, 3>(0, theta_cols::T);
    j.col(0) += a(0) * e.y() + a(2) * e.z() + s(0) * (2.0 * e.x());
    j.col(1) += a(0) * e.x() + a(1) * e.z() + s(1) * (2.0 * e.y());
    j.col(2) += a(1) * e.y() + a(2) * e.x() + s(2) * (2.0 * e.z());
    return j;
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
    // The 3×3 solves by Eigen's closed-form (cofactor) inverse, not a pivoted LU: the simulator
    // inverts the truth model once per sample, and the LU's generic loops made that most of a
    // simulated session's cost (84 % of a thermal soak's time under ASan). A singular T gives a
    // non-finite E, refused below; an inaccurate step is corrected by the next iteration, which
    // the residual test judges.
    e = model.T().inverse() * (f - model.b());
    for (int it = 0; it < 50; ++it) {
        const Vec3 r = model.apply(e) - f;
        if (r.norm() < tol)
            return true;
        e -= model.jacobian(e).inverse() * r;
        if (!e.allFinite())
            return false;
    }
    return (model.apply(e) - f).norm() < tol * 10.0;
}

} // namespace accelcal
