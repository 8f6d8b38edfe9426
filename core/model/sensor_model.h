#pragma once
/// \file sensor_model.h
/// The accelerometer error model of docs/physics.md §1 (paper eq. 1):
///     f(E) = T·E + A·E12 + S·E2 + b,   E12 = [ExEy, EyEz, EzEx],  E2 = [Ex², Ey², Ez²]
/// written as f = Θ·φ(E) with Θ 3×10 and φ(E) = [E; E12; E2; 1].
/// E is the raw sensor output (device units); f is specific force in m/s², fixture frame.

#include <Eigen/Core>

#include <string>

namespace accelcal {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Regressor = Eigen::Matrix<double, 10, 1>; ///< φ(E) = [E; E12; E2; 1]
using Theta = Eigen::Matrix<double, 3, 10>;     ///< Θ = [T A S b]

/// The cross-product matrix: skew(v)·w = v × w.
inline Mat3 skew(const Vec3 &v)
{
    Mat3 m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

/// Which terms of the model are free. `Linear` has A = S = 0 (12 unknowns: T, b);
/// `Quadratic` has all 30.
enum class ModelKind { Linear, Quadratic };

std::string toString(ModelKind kind);
/// Parses "linear" / "quadratic"; returns false for anything else.
bool parseModelKind(const std::string &text, ModelKind &out);

/// Column offsets of the blocks of Θ.
namespace theta_cols {
constexpr int T = 0;
constexpr int A = 3;
constexpr int S = 6;
constexpr int b = 9;
} // namespace theta_cols

/// φ(E) = [Ex Ey Ez, ExEy EyEz EzEx, Ex² Ey² Ez², 1]ᵀ for raw output E (device units).
inline Regressor regressor(const Vec3 &e)
{
    Regressor p;
    p << e.x(), e.y(), e.z(), e.x() * e.y(), e.y() * e.z(), e.z() * e.x(), e.x() * e.x(),
        e.y() * e.y(), e.z() * e.z(), 1.0;
    return p;
}

/// The calibration: raw output (device units) → specific force (m/s², fixture frame).
struct SensorModel
{
    ModelKind kind = ModelKind::Linear;
    Theta theta = Theta::Zero(); ///< raw units: columns T (m/s² per unit), A, S, b (m/s²)

    Mat3 T() const { return theta.block<3, 3>(0, theta_cols::T); }
    Mat3 A() const { return theta.block<3, 3>(0, theta_cols::A); }
    Mat3 S() const { return theta.block<3, 3>(0, theta_cols::S); }
    Vec3 b() const { return theta.col(theta_cols::b); }

    /// f(E) in m/s², fixture frame.
    Vec3 apply(const Vec3 &e) const { return theta * regressor(e); }

    /// ∂f/∂E at E (m/s² per device unit), used to map raw noise to specific-force noise.
    Mat3 jacobian(const Vec3 &e) const;

    /// Builds a model from its blocks (raw units).
    static SensorModel fromBlocks(ModelKind kind, const Mat3 &T, const Mat3 &A, const Mat3 &S,
                                  const Vec3 &b);
    /// The ideal sensor: f = (g / scale)·E, no bias (scale in device units per g).
    static SensorModel ideal(double unitsPerG, double gravity);
};

/// Applies the model to every sample: out[i] = f(e[i]).  `out` is resized.
void applyModel(const SensorModel &model,
                const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3>> &raw,
                Eigen::Matrix<double, Eigen::Dynamic, 3> &out);

/// Inverse of the model at one point: the raw E with f(E) = f (m/s², fixture frame), by Newton
/// iteration from the linear solution. Preconditions: T invertible and the quadratic part small
/// enough that the map is monotone over the range used (true of any physical sensor).
/// Returns false if Newton does not converge to |f(E) − f| < tol (m/s²).
bool invertModel(const SensorModel &model, const Vec3 &f, Vec3 &e, double tol = 1e-12);

} // namespace accelcal
