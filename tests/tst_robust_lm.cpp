// The gravity-norm fit's solver (core/calib/robust_lm.h) on problems with known answers:
// Levenberg–Marquardt recovers a nonlinear model exactly from exact data, its weighted minimum
// of a linear model is the closed-form weighted least squares, the IRLS weights are the Huber
// and Cauchy formulas, and a robust loss ignores a gross outlier that pulls the plain fit.
#include "core/calib/robust_lm.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_robust_lm {

using namespace accelcal;
using Eigen::MatrixXd;
using Eigen::VectorXd;

/// r_i = a·exp(b·x_i) − y_i.
ResidualFunction exponential(const VectorXd &x, const VectorXd &y)
{
    return [x, y](const VectorXd &th, VectorXd &r, MatrixXd &J) {
        r.resize(x.size());
        J.resize(x.size(), 2);
        for (Eigen::Index i = 0; i < x.size(); ++i) {
            const double e = std::exp(th(1) * x(i));
            r(i) = th(0) * e - y(i);
            J(i, 0) = e;
            J(i, 1) = th(0) * x(i) * e;
        }
    };
}

/// r_i = θ0 + θ1·x_i − y_i.
ResidualFunction line(const VectorXd &x, const VectorXd &y)
{
    return [x, y](const VectorXd &th, VectorXd &r, MatrixXd &J) {
        r = (th(0) + th(1) * x.array() - y.array()).matrix();
        J.resize(x.size(), 2);
        J.col(0).setOnes();
        J.col(1) = x;
    };
}

TEST(RobustLm, RecoversANonlinearModelFromExactData)
{
    const VectorXd x = VectorXd::LinSpaced(20, 0.0, 2.0);
    const VectorXd y = (2.5 * (-1.3 * x.array()).exp()).matrix();
    VectorXd th(2);
    th << 1.0, 0.0; // far from (2.5, −1.3)
    const int it = levenbergMarquardt(exponential(x, y), VectorXd::Ones(20), th, 200);
    ASSERT_GT(it, 0);
    EXPECT_NEAR(th(0), 2.5, 1e-9);
    EXPECT_NEAR(th(1), -1.3, 1e-9);
    // Too few iterations is reported, not hidden.
    VectorXd th1(2);
    th1 << 1.0, 0.0;
    EXPECT_EQ(levenbergMarquardt(exponential(x, y), VectorXd::Ones(20), th1, 1), -1);
}

TEST(RobustLm, TheWeightedMinimumOfALinearModelIsTheClosedFormSolution)
{
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0.0, 0.1);
    const VectorXd x = VectorXd::LinSpaced(30, -1.0, 3.0);
    VectorXd y(30), w(30);
    for (int i = 0; i < 30; ++i) {
        y(i) = 0.7 - 1.9 * x(i) + n(rng);
        w(i) = 1.0 + (i % 3); // unequal weights
    }
    VectorXd th = VectorXd::Zero(2);
    ASSERT_GT(levenbergMarquardt(line(x, y), w, th, 100), 0);
    MatrixXd A(30, 2);
    A.col(0).setOnes();
    A.col(1) = x;
    const VectorXd closed =
        (A.transpose() * w.asDiagonal() * A).ldlt().solve(A.transpose() * w.asDiagonal() * y);
    EXPECT_NEAR(th(0), closed(0), 1e-9);
    EXPECT_NEAR(th(1), closed(1), 1e-9);
    EXPECT_NEAR(weightedCost((A * th - y), w), weightedCost((A * closed - y), w), 1e-12);
}

TEST(RobustLm, WeightsAreTheHuberAndCauchyFormulas)
{
    VectorXd r(7);
    r << -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 10.0;
    const double mad = medianAbsDeviation(r);
    EXPECT_DOUBLE_EQ(mad, 1.0); // median 0.5; |r − 0.5| = 1.5 1 0.5 0 0.5 1.5 9.5
    const double sigma = 1.4826 * mad;
    const VectorXd h = robustWeights(RobustLoss::Huber, r, 0.0);
    const VectorXd c = robustWeights(RobustLoss::Cauchy, r, 0.0);
    for (Eigen::Index i = 0; i < r.size(); ++i) {
        const double a = std::abs(r(i)) / (1.345 * sigma);
        EXPECT_DOUBLE_EQ(h(i), a <= 1.0 ? 1.0 : 1.0 / a) << i;
        const double b = std::abs(r(i)) / (2.385 * sigma);
        EXPECT_DOUBLE_EQ(c(i), 1.0 / (1.0 + b * b)) << i;
    }
    EXPECT_EQ(robustWeights(RobustLoss::None, r, 0.0), VectorXd::Ones(7));
    // The σ floor holds when the residuals are all equal (MAD 0).
    const VectorXd flat = robustWeights(RobustLoss::Huber, VectorXd::Constant(5, 3.0), 1.0);
    EXPECT_NEAR(flat(0), 1.345 / 3.0, 1e-12);
}

TEST(RobustLm, ARobustLossIgnoresAGrossOutlierThatPullsThePlainFit)
{
    for (unsigned seed = 1; seed <= 8; ++seed) {
        SCOPED_TRACE(seed);
        std::mt19937 rng(seed);
        std::normal_distribution<double> n(0.0, 0.01);
        const VectorXd x = VectorXd::LinSpaced(25, 0.0, 1.0);
        VectorXd y(25);
        for (int i = 0; i < 25; ++i)
            y(i) = 1.0 + 2.0 * x(i) + n(rng);
        y(20) += 5.0; // one gross outlier: 500 σ
        const VectorXd base = VectorXd::Ones(25);
        VectorXd plain = VectorXd::Zero(2), w;
        ASSERT_GT(solveRobust(line(x, y), RobustLoss::None, 100, base, 1e-12, plain, w), 0);
        EXPECT_EQ(w, base);
        EXPECT_GT(std::abs(plain(1) - 2.0), 0.3); // pulled
        for (RobustLoss loss : {RobustLoss::Huber, RobustLoss::Cauchy}) {
            VectorXd th = VectorXd::Zero(2);
            ASSERT_GT(solveRobust(line(x, y), loss, 100, base, 1e-12, th, w), 0);
            EXPECT_NEAR(th(1), 2.0, loss == RobustLoss::Cauchy ? 0.02 : 0.1);
            EXPECT_LT(w(20), 0.05 * w(0)); // the outlier is down-weighted
        }
    }
}

} // namespace tst_robust_lm
