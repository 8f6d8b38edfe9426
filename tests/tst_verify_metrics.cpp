// Per-axis MSE / RMS / max error / R and the pooled R, against hand-computed values.
#include "core/verify/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_verify_metrics {

using namespace accelcal;

TEST(VerifyMetrics, HandComputedErrorsAndCorrelation)
{
    ForceSeries ref(4, 3), est(4, 3);
    ref << 1, 0, 9, //
        2, 1, 9.5,  //
        3, 0, 10,   //
        4, 1, 10.5;
    est = ref;
    est.col(0) += Eigen::Vector4d(0.1, -0.1, 0.1, -0.1); // errors ±0.1
    est(3, 1) += 0.5;                                    // one error of 0.5 on y
    est.col(2) = 2.0 * ref.col(2).array() - 5.0;         // perfectly correlated, wrong scale
    const ComparisonMetrics m = compareSeries(est, ref);
    EXPECT_NEAR(m.mse(0), 0.01, 1e-15);
    EXPECT_NEAR(m.rms(0), 0.1, 1e-15);
    EXPECT_NEAR(m.maxError(0), 0.1, 1e-15);
    EXPECT_NEAR(m.mse(1), 0.25 / 4, 1e-15);
    EXPECT_NEAR(m.maxError(1), 0.5, 1e-15);
    EXPECT_NEAR(m.r(2), 1.0, 1e-15); // R is blind to scale: that is why MSE is reported too
    // x: est = ref + e with e = ±0.1, ref = 1..4: r = cov/(σσ), by hand.
    const double sxx = 5.0, sxy = 5.0 + (0.1 * -1.5 - 0.1 * -0.5 + 0.1 * 0.5 - 0.1 * 1.5);
    const double syy = 5.0 + 2 * (0.1 * -1.5 - 0.1 * -0.5 + 0.1 * 0.5 - 0.1 * 1.5) + 0.04;
    EXPECT_NEAR(m.r(0), sxy / std::sqrt(sxx * syy), 1e-14);
    EXPECT_EQ(m.samples, 4);
}

TEST(VerifyMetrics, OverallRPoolsAllOutputs)
{
    ForceSeries ref(3, 3), est(3, 3);
    ref << 0, 1, 9.8,  //
        0.1, 1.1, 9.7, //
        -0.1, 0.9, 9.9;
    est = ref.array() + 0.05;
    const ComparisonMetrics m = compareSeries(est, ref);
    // Pooling spans 0..9.9: a constant offset barely lowers R, while per-axis R is exactly 1.
    EXPECT_NEAR(m.r(0), 1.0, 1e-14);
    Eigen::VectorXd a(9), b(9);
    a << est.col(0), est.col(1), est.col(2);
    b << ref.col(0), ref.col(1), ref.col(2);
    EXPECT_NEAR(m.rOverall, pearson(a, b), 1e-15);
    EXPECT_NEAR(m.rOverall, 1.0, 1e-14); // an offset shifts, it does not decorrelate
}

TEST(VerifyMetrics, ConstantAxisHasUndefinedCorrelation)
{
    ForceSeries ref(5, 3), est(5, 3);
    ref.setZero();
    ref.col(2).setConstant(9.80665); // e.g. level rotation: z never changes
    ref.col(0) << 1, 2, 3, 4, 5;
    est = ref;
    const ComparisonMetrics m = compareSeries(est, ref);
    EXPECT_TRUE(std::isnan(m.r(1)));
    EXPECT_TRUE(std::isnan(m.r(2)));
    EXPECT_DOUBLE_EQ(m.r(0), 1.0);
    EXPECT_DOUBLE_EQ(m.mse(2), 0.0);
    EXPECT_TRUE(std::isfinite(m.rOverall));
    EXPECT_TRUE(std::isnan(compareSeries(est.topRows(1), ref.topRows(1)).r(0))); // one sample
}

} // namespace tst_verify_metrics
