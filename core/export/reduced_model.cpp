#include "core/export/reduced_model.h"

#include "core/calib/expanded_uncertainty.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace accelcal {

namespace {

/// q(ΔT) per axis for a polynomial without constant (column k−1: coefficient of ΔT^k).
Vec3 offsetPolynomialAt(const Eigen::Matrix<double, 3, 3> &q, double dt)
{
    return q.col(0) * dt + q.col(1) * dt * dt + q.col(2) * dt * dt * dt;
}

/// The driver inputs x = k·E and the true f at every direction, at the reference temperature.
void reducedSphereSamples(const SensorModel &model, double inputPerRaw, double g, int directions,
                          std::vector<Vec3> &x, std::vector<Vec3> &f)
{
    x.clear();
    f.clear();
    for (int i = 0; i < directions; ++i) {
        const Vec3 fi = g * fibonacciDirection(i, directions);
        Vec3 e;
        if (!invertModel(model, fi, e))
            throw std::invalid_argument("the calibration does not invert at 1 g");
        x.push_back(inputPerRaw * e);
        f.push_back(fi);
    }
}

} // namespace

Vec3 ReducedCorrection::apply(const Vec3 &e, double tempC) const
{
    Vec3 x = inputPerRaw * e - offset;
    if (thermalOffset && std::isfinite(tempC)) {
        const double c = tempC < thermalMinC ? thermalMinC : std::min(tempC, thermalMaxC);
        x -= offsetPolynomialAt(*thermalOffset, c - thermalRefC);
    }
    return gain * x;
}

bool rawOfSpecificForce(const SensorModel &model, const ThermalModel *thermal, const Vec3 &f,
                        double tempC, Vec3 &e)
{
    Vec3 fRef = f;
    if (thermal) {
        const Vec3 s = thermal->hasSensitivity() ? thermal->sensitivityAt(tempC) : Vec3::Zero();
        fRef = (Vec3::Ones() + s).cwiseProduct(f) + thermal->offsetAt(tempC);
    }
    return invertModel(model, fRef, e);
}

ReducedCorrection fitReducedCorrection(const SensorModel &model, GainForm form, double inputPerRaw,
                                       double g, const ThermalModel *thermal, double fixedGain,
                                       int directions)
{
    if (!(inputPerRaw > 0.0) || !(g > 0.0) || directions < 12)
        throw std::invalid_argument("fitReducedCorrection: k, g must be positive, 12 directions");
    if (form == GainForm::Fixed && !(fixedGain > 0.0))
        throw std::invalid_argument("fitReducedCorrection: the fixed gain must be positive");
    std::vector<Vec3> x, f;
    reducedSphereSamples(model, inputPerRaw, g, directions, x, f);
    const auto n = static_cast<Eigen::Index>(x.size());
    ReducedCorrection c;
    c.form = form;
    c.inputPerRaw = inputPerRaw;
    c.gain = Mat3::Zero();
    if (form == GainForm::Full) {
        // f_r ≈ m_rᵀ·x + c_r for each row r (eq. 10.2): M = rows m_rᵀ, o = −M⁻¹·c.
        Eigen::MatrixXd a(n, 4);
        Eigen::MatrixXd rhs(n, 3);
        for (Eigen::Index i = 0; i < n; ++i) {
            a.row(i) << x[i].transpose(), 1.0;
            rhs.row(i) = f[i].transpose();
        }
        const Eigen::MatrixXd sol = a.colPivHouseholderQr().solve(rhs); // 4 × 3
        c.gain = sol.topRows(3).transpose();
        c.offset = -c.gain.inverse() * sol.row(3).transpose();
    } else {
        for (int r = 0; r < 3; ++r) {
            if (form == GainForm::Fixed) {
                // f_r ≈ γ·(x_r − o_r): o_r is the mean of x_r − f_r/γ.
                double sum = 0.0;
                for (Eigen::Index i = 0; i < n; ++i)
                    sum += x[i][r] - f[i][r] / fixedGain;
                c.gain(r, r) = fixedGain;
                c.offset[r] = sum / static_cast<double>(n);
                continue;
            }
            // f_r ≈ s_r·x_r + c_r: a straight line per axis, o_r = −c_r/s_r.
            Eigen::MatrixXd a(n, 2);
            Eigen::VectorXd rhs(n);
            for (Eigen::Index i = 0; i < n; ++i) {
                a.row(i) << x[i][r], 1.0;
                rhs[i] = f[i][r];
            }
            const Eigen::Vector2d sol = a.colPivHouseholderQr().solve(rhs);
            c.gain(r, r) = sol[0];
            c.offset[r] = -sol[1] / sol[0];
        }
    }
    if (thermal) {
        // f = f_ref − d(ΔT) ≈ M·(x − o) − d = M·(x − o − M⁻¹·d): q = M⁻¹·d (eq. 10.3).
        Eigen::Matrix<double, 3, 3> q = Eigen::Matrix<double, 3, 3>::Zero();
        const Mat3 inv = c.gain.inverse();
        for (int k = 0; k < thermal->order() && k < 3; ++k)
            q.col(k) = inv * thermal->offset.col(k);
        c.thermalOffset = q;
        c.thermalRefC = thermal->refC;
        c.thermalMinC = thermal->minC;
        c.thermalMaxC = thermal->maxC;
    }
    return c;
}

ReducedResidual reducedResidual(const SensorModel &model, const ReducedCorrection &c, double g,
                                const ThermalModel *thermal, int directions, int temperatures)
{
    std::vector<double> temps;
    if (thermal && temperatures > 1 && thermal->maxC > thermal->minC)
        for (int t = 0; t < temperatures; ++t)
            temps.push_back(thermal->minC +
                            (thermal->maxC - thermal->minC) * t / (temperatures - 1));
    else
        temps.push_back(thermal ? thermal->refC : std::nan(""));
    ReducedResidual out;
    double sum2 = 0.0;
    std::size_t count = 0;
    for (const double tempC : temps)
        for (int i = 0; i < directions; ++i) {
            const Vec3 u = fibonacciDirection(i, directions);
            const Vec3 f = g * u;
            Vec3 e;
            if (!rawOfSpecificForce(model, thermal, f, std::isfinite(tempC) ? tempC : 0.0, e))
                throw std::invalid_argument("the calibration does not invert at 1 g");
            const double r = (c.apply(e, tempC) - f).norm();
            sum2 += r * r;
            ++count;
            if (r > out.worstMps2) {
                out.worstMps2 = r;
                out.worstDirection = u;
                out.worstTempC = std::isfinite(tempC) ? tempC : 0.0;
            }
        }
    out.rmsMps2 = std::sqrt(sum2 / static_cast<double>(count));
    return out;
}

Eigen::Matrix<double, 3, 3> reexpandPolynomial(const Eigen::Matrix<double, 3, 3> &q, double delta)
{
    // q(u + δ) − q(δ) = (q1 + 2q2δ + 3q3δ²)·u + (q2 + 3q3δ)·u² + q3·u³.
    Eigen::Matrix<double, 3, 3> p;
    p.col(0) = q.col(0) + 2.0 * delta * q.col(1) + 3.0 * delta * delta * q.col(2);
    p.col(1) = q.col(1) + 3.0 * delta * q.col(2);
    p.col(2) = q.col(2);
    return p;
}

} // namespace accelcal
