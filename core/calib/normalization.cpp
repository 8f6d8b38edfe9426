#include "core/calib/normalization.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

Eigen::Matrix<double, 10, 10> Normalization::M() const
{
    Eigen::Matrix<double, 10, 10> m = Eigen::Matrix<double, 10, 10>::Zero();
    const Vec3 &c = centre;
    const double s = scale, s2 = scale * scale;
    for (int i = 0; i < 3; ++i) { // u_i = (E_i − c_i)/s
        m(i, i) = 1.0 / s;
        m(i, 9) = -c[i] / s;
    }
    const int pairs[3][2] = {{0, 1}, {1, 2}, {2, 0}}; // E12 = [ExEy, EyEz, EzEx]
    for (int k = 0; k < 3; ++k) {
        const int i = pairs[k][0], j = pairs[k][1];
        m(3 + k, 3 + k) = 1.0 / s2;
        m(3 + k, i) = -c[j] / s2;
        m(3 + k, j) = -c[i] / s2;
        m(3 + k, 9) = c[i] * c[j] / s2;
    }
    for (int i = 0; i < 3; ++i) { // u_i² = (E_i² − 2c_iE_i + c_i²)/s²
        m(6 + i, 6 + i) = 1.0 / s2;
        m(6 + i, i) = -2.0 * c[i] / s2;
        m(6 + i, 9) = c[i] * c[i] / s2;
    }
    m(9, 9) = 1.0;
    return m;
}

Mat30 Normalization::vecMap() const
{
    const Eigen::Matrix<double, 10, 10> m = M();
    Mat30 k = Mat30::Zero();
    // Θ_raw(r, j) = Σ_i Θ_u(r, i)·M(i, j)
    for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 10; ++i)
            for (int r = 0; r < 3; ++r)
                k(3 * j + r, 3 * i + r) = m(i, j);
    return k;
}

Normalization Normalization::fromPoseMeans(const std::vector<Vec3> &means, double nominalScale)
{
    Normalization n;
    if (means.empty()) {
        n.scale = nominalScale > 0.0 ? nominalScale : 1.0;
        return n;
    }
    Vec3 lo = means.front(), hi = means.front();
    double meanNorm = 0.0;
    for (const Vec3 &m : means) {
        lo = lo.cwiseMin(m);
        hi = hi.cwiseMax(m);
        meanNorm += m.norm() / static_cast<double>(means.size());
    }
    n.centre = (lo + hi) / 2.0;
    const double halfRange = ((hi - lo) / 2.0).maxCoeff();
    if (nominalScale > 0.0)
        n.scale = nominalScale;
    else if (halfRange > 1e-9 * (meanNorm + 1.0))
        n.scale = halfRange;
    else
        n.scale = meanNorm > 0.0 ? meanNorm : 1.0;
    return n;
}

} // namespace accelcal
