// The gravity-norm calibration on a real recording: the Xsens IMU file of imu_tk's test data
// (see tests/data/xsens/README.md). No ground truth: judged by the residual, the
// plausibility and stability of the parameters, and held-out poses.

#include "core/calib/gravity_norm.h"
#include "core/calib/static_intervals.h"
#include "core/io/samples_csv.h"
#include "support/test_data.h"

#include <Eigen/LU>

#include <gtest/gtest.h>

#include <fstream>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_xsens_static {

using namespace accelcal;

constexpr double kXsensGravity = 9.81744; // m/s², from the recording's README
const char *const kXsensFile = test::xsensFile();

const SampleSeries &xsens()
{
    static const SampleSeries s = [] {
        if (!std::ifstream(kXsensFile))
            return SampleSeries{};
        return readSamplesCsv(kXsensFile).samples;
    }();
    return s;
}

std::vector<Vec3> poseMeans(const StaticDetectionSettings &s)
{
    std::vector<Vec3> m;
    for (const StaticInterval &iv : detectStaticIntervals(xsens(), s).intervals)
        m.push_back(iv.mean);
    return m;
}

GravityNormFit fit(const std::vector<Vec3> &means)
{
    GravityNormSettings s;
    s.gravity = kXsensGravity;
    s.model = NormModel::Linear;
    return fitGravityNorm(means, s);
}

class Xsens : public ::testing::Test
{
protected:
    void SetUp() override
    {
        ASSERT_TRUE(test::dataFileReadable(kXsensFile));
        ASSERT_FALSE(xsens().empty()) << kXsensFile << ": no samples read";
    }
};

TEST_F(Xsens, FindsThePosesAndFitsWellBelowTheRawSpread)
{
    EXPECT_EQ(xsens().size(), 51175u);
    const StaticDetection d = detectStaticIntervals(xsens(), {});
    EXPECT_GE(d.intervals.size(), 36u);
    EXPECT_LE(d.intervals.size(), 42u);
    EXPECT_TRUE(d.intervals.front().initialRest);
    EXPECT_GT(d.intervals.front().duration(), 49.0);
    const GravityNormFit f = fit(poseMeans({}));
    ASSERT_TRUE(f.ok()) << f.message;
    EXPECT_LT(f.rms, 0.003);                 // m/s², ~0.3 mg
    EXPECT_LT(f.rms, 0.1 * f.rawNormSpread); // the calibration removes > 90 % of the spread
    EXPECT_LT(f.condition, 100.0);
}

TEST_F(Xsens, ParametersArePlausible)
{
    const GravityNormFit f = fit(poseMeans({}));
    ASSERT_TRUE(f.ok());
    const Mat3 Ti = f.sensor.T().inverse();
    const Vec3 zeroG = -Ti * f.sensor.b();
    for (int a = 0; a < 3; ++a) {
        const double countsPerG = kXsensGravity * Ti.row(a).norm();
        EXPECT_GT(countsPerG, 3500.0) << "axis " << a;
        EXPECT_LT(countsPerG, 4500.0) << "axis " << a;
        EXPECT_NEAR(zeroG(a), 32768.0, 1500.0) << "axis " << a; // offset binary
        EXPECT_LT(f.sigma(a, 9), 0.05);                         // m/s²
    }
    // Sensing axes within 3 deg of orthogonal.
    for (auto [i, j] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
        const double c = Ti.row(i).normalized().dot(Ti.row(j).normalized());
        EXPECT_LT(std::abs(c), std::sin(3.0 * M_PI / 180.0)) << i << j;
    }
}

TEST_F(Xsens, StableUnderSmallThresholdChanges)
{
    const GravityNormFit ref = fit(poseMeans({}));
    ASSERT_TRUE(ref.ok());
    const Vec3 refZero = -ref.sensor.T().inverse() * ref.sensor.b();
    for (double factor : {2.0, 3.0, 4.0}) {
        for (double window : {0.8, 1.2}) {
            StaticDetectionSettings s;
            s.thresholdFactor = factor;
            s.windowSeconds = window;
            const GravityNormFit f = fit(poseMeans(s));
            ASSERT_TRUE(f.ok()) << factor << " " << window;
            const Mat3 dT = (f.sensor.T() - ref.sensor.T())
                                .cwiseQuotient(ref.sensor.T().cwiseAbs().cwiseMax(1e-9));
            // Relative change of every non-zero entry of T under 2 % (off-diagonal) and of the
            // scales under 2e-4; zero-g output within 2 counts.
            EXPECT_LT(dT.diagonal().cwiseAbs().maxCoeff(), 2e-4) << factor << " " << window;
            EXPECT_LT(dT.cwiseAbs().maxCoeff(), 0.02) << factor << " " << window;
            const Vec3 zero = -f.sensor.T().inverse() * f.sensor.b();
            EXPECT_LT((zero - refZero).cwiseAbs().maxCoeff(), 2.0) << factor << " " << window;
            EXPECT_LT(f.rms, 0.003);
        }
    }
}

TEST_F(Xsens, HeldOutPosesAgreeWithLocalGravity)
{
    const std::vector<Vec3> all = poseMeans({});
    std::vector<Vec3> even;
    std::vector<Vec3> odd;
    for (std::size_t i = 0; i < all.size(); ++i)
        (i % 2 == 0 ? even : odd).push_back(all[i]);
    const GravityNormFit f = fit(even);
    ASSERT_TRUE(f.ok()) << f.message;
    double sum2 = 0.0;
    for (const Vec3 &e : odd) {
        const double r = calibratedNorm(f.sensor, e) - kXsensGravity;
        EXPECT_LT(std::abs(r), 0.01); // 1 mg: a single pose may have been nudged
        sum2 += r * r;
    }
    EXPECT_LT(std::sqrt(sum2 / static_cast<double>(odd.size())), 0.003);
}

TEST_F(Xsens, LinearModelIsSelectedOverTheSimplerOnes)
{
    GravityNormSettings s;
    s.gravity = kXsensGravity;
    const ModelSelection sel = selectNormModel(poseMeans({}), s);
    ASSERT_TRUE(sel.anyDetermined);
    EXPECT_EQ(sel.chosen, NormModel::Linear);
    EXPECT_LT(sel.rows[2].cvRms, 0.2 * sel.rows[1].cvRms);
}

} // namespace tst_xsens_static
