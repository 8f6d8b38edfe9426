#include "core/verify/metrics.h"

#include <cmath>
#include <limits>

namespace accelcal {

double pearson(const Eigen::Ref<const Eigen::VectorXd> &x,
               const Eigen::Ref<const Eigen::VectorXd> &y)
{
    const Eigen::VectorXd dx = x.array() - x.mean();
    const Eigen::VectorXd dy = y.array() - y.mean();
    const double sxx = dx.squaredNorm(), syy = dy.squaredNorm();
    // Zero variance (also any single sample): correlation is undefined, not 0.
    if (!(sxx > 0.0) || !(syy > 0.0))
        return std::numeric_limits<double>::quiet_NaN();
    return dx.dot(dy) / std::sqrt(sxx * syy);
}

ComparisonMetrics compareSeries(const Eigen::Ref<const ForceSeries> &a,
                                const Eigen::Ref<const ForceSeries> &b)
{
    ComparisonMetrics m;
    m.samples = a.rows();
    const ForceSeries d = a - b;
    const double n = static_cast<double>(a.rows());
    for (int k = 0; k < 3; ++k) {
        m.mse(k) = d.col(k).squaredNorm() / n;
        m.rms(k) = std::sqrt(m.mse(k));
        m.maxError(k) = d.col(k).cwiseAbs().maxCoeff();
        m.r(k) = pearson(a.col(k), b.col(k));
    }
    Eigen::VectorXd va(a.size()), vb(b.size()); // all outputs pooled, axis after axis
    for (int k = 0; k < 3; ++k) {
        va.segment(k * a.rows(), a.rows()) = a.col(k);
        vb.segment(k * b.rows(), b.rows()) = b.col(k);
    }
    m.rOverall = pearson(va, vb);
    return m;
}

} // namespace accelcal
