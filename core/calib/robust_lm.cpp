#include "core/calib/robust_lm.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <vector>

namespace accelcal {

using Eigen::MatrixXd;
using Eigen::VectorXd;

double weightedCost(const VectorXd &r, const VectorXd &w)
{
    return (w.array() * r.array().square()).sum();
}

int levenbergMarquardt(const ResidualFunction &f, const VectorXd &w, VectorXd &th,
                       int maxIterations)
{
    VectorXd r;
    MatrixXd J;
    f(th, r, J);
    double cost = weightedCost(r, w);
    double lambda = 1e-3;
    for (int it = 1; it <= maxIterations; ++it) {
        const MatrixXd A = J.transpose() * w.asDiagonal() * J;
        const VectorXd grad = J.transpose() * (w.asDiagonal() * r);
        MatrixXd Ad = A;
        Ad.diagonal() += lambda * A.diagonal().cwiseMax(1e-12 * A.diagonal().maxCoeff());
        const VectorXd step = Ad.ldlt().solve(-grad);
        const VectorXd trial = th + step;
        VectorXd rt;
        MatrixXd Jt;
        f(trial, rt, Jt);
        const double costTrial = weightedCost(rt, w);
        if (std::isfinite(costTrial) && costTrial <= cost) {
            const bool converged =
                step.norm() <= 1e-12 * (th.norm() + 1e-12) || cost - costTrial <= 1e-15 * cost;
            th = trial;
            r = rt;
            J = Jt;
            cost = costTrial;
            lambda = std::max(lambda / 3.0, 1e-12);
            if (converged)
                return it;
        } else {
            lambda *= 4.0;
            if (lambda > 1e12)
                return it; // no descent left: at a minimum to machine precision
        }
    }
    return -1;
}

double medianAbsDeviation(const VectorXd &r)
{
    std::vector<double> a(r.data(), r.data() + r.size());
    const auto mid = a.begin() + static_cast<long>(a.size() / 2);
    std::nth_element(a.begin(), mid, a.end());
    const double med = *mid;
    for (double &x : a)
        x = std::abs(x - med);
    std::nth_element(a.begin(), mid, a.end());
    return *mid;
}

VectorXd robustWeights(RobustLoss loss, const VectorXd &r, double sigmaFloor)
{
    VectorXd w = VectorXd::Ones(r.size());
    if (loss == RobustLoss::None)
        return w;
    const double sigma = std::max(1.4826 * medianAbsDeviation(r), sigmaFloor);
    const double c = (loss == RobustLoss::Huber ? 1.345 : 2.385) * sigma;
    for (Eigen::Index i = 0; i < r.size(); ++i) {
        const double a = std::abs(r(i)) / c;
        w(i) = loss == RobustLoss::Huber ? (a <= 1.0 ? 1.0 : 1.0 / a) : 1.0 / (1.0 + a * a);
    }
    return w;
}

int solveRobust(const ResidualFunction &f, RobustLoss loss, int maxIterations, const VectorXd &base,
                double sigmaFloor, VectorXd &th, VectorXd &w)
{
    w = base;
    int total = 0;
    for (int outer = 0; outer < (loss == RobustLoss::None ? 1 : 30); ++outer) {
        const int it = levenbergMarquardt(f, w, th, maxIterations);
        if (it < 0)
            return -1;
        total += it;
        VectorXd r;
        MatrixXd J;
        f(th, r, J);
        const VectorXd sq = base.cwiseSqrt();
        const VectorXd wNew =
            base.cwiseProduct(robustWeights(loss, r.cwiseProduct(sq), sigmaFloor));
        const double change = (wNew - w).cwiseAbs().maxCoeff();
        w = wNew;
        if (change < 1e-6)
            break;
    }
    return total;
}

} // namespace accelcal
