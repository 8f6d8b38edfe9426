#include "core/model/sensor_model.h"

#include <gtest/gtest.h>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_sensor_model {

using namespace accelcal;

TEST(SensorModel, RegressorOrderingMatchesDesign)
{
    const Regressor p = regressor(Vec3(2.0, 3.0, 5.0));
    // [Ex Ey Ez, ExEy EyEz EzEx, Ex² Ey² Ez², 1]: other tools rely on this order.
    const double expected[10] = {2, 3, 5, 6, 15, 10, 4, 9, 25, 1};
    for (int i = 0; i < 10; ++i)
        EXPECT_EQ(p[i], expected[i]) << "index " << i;
}

TEST(SensorModel, ApplyEvaluatesEveryTermByHand)
{
    Mat3 T, A, S;
    T << 1, 0.1, 0.2, 0.3, 2, 0.4, 0.5, 0.6, 3;
    A << 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09;
    S << -0.01, -0.02, -0.03, -0.04, -0.05, -0.06, -0.07, -0.08, -0.09;
    const Vec3 b(0.5, -0.25, 0.125);
    const SensorModel m = SensorModel::fromBlocks(ModelKind::Quadratic, T, A, S, b);
    const double ex = 1.5, ey = -2.0, ez = 0.75;
    for (int k = 0; k < 3; ++k) {
        const double byHand = T(k, 0) * ex + T(k, 1) * ey + T(k, 2) * ez + A(k, 0) * ex * ey +
                              A(k, 1) * ey * ez + A(k, 2) * ez * ex + S(k, 0) * ex * ex +
                              S(k, 1) * ey * ey + S(k, 2) * ez * ez + b[k];
        EXPECT_NEAR(m.apply(Vec3(ex, ey, ez))[k], byHand, 1e-14);
    }
}

TEST(SensorModel, JacobianMatchesFiniteDifferences)
{
    Mat3 T = Mat3::Identity() * 0.01;
    T(0, 1) = 1e-4;
    const Mat3 A = Mat3::Constant(2e-7), S = Mat3::Constant(-3e-7);
    const SensorModel m =
        SensorModel::fromBlocks(ModelKind::Quadratic, T, A, S, Vec3(0.1, 0.2, 0.3));
    const Vec3 e(100.0, -300.0, 900.0);
    const Mat3 J = m.jacobian(e);
    for (int j = 0; j < 3; ++j) {
        Vec3 d = Vec3::Zero();
        d[j] = 1e-3;
        const Vec3 fd = (m.apply(e + d) - m.apply(e - d)) / 2e-3;
        EXPECT_NEAR((J.col(j) - fd).norm(), 0.0, 1e-10);
    }
}

TEST(SensorModel, InverseRoundTrips)
{
    Mat3 T = Mat3::Identity() * (9.80665 / 16384.0);
    T(1, 0) = 2e-6;
    const SensorModel m = SensorModel::fromBlocks(ModelKind::Quadratic, T, Mat3::Constant(1e-11),
                                                  Mat3::Constant(-2e-11), Vec3(0.2, -0.1, 0.05));
    for (const Vec3 &f : {Vec3(0, 0, 9.8), Vec3(-14, 3, 2), Vec3(0.1, -0.2, 0.3)}) {
        Vec3 e;
        ASSERT_TRUE(invertModel(m, f, e));
        EXPECT_NEAR((m.apply(e) - f).norm(), 0.0, 1e-10);
    }
}

TEST(SensorModel, ModelKindNames)
{
    ModelKind k;
    EXPECT_TRUE(parseModelKind("linear", k));
    EXPECT_EQ(k, ModelKind::Linear);
    EXPECT_TRUE(parseModelKind("quadratic", k));
    EXPECT_EQ(k, ModelKind::Quadratic);
    EXPECT_FALSE(parseModelKind("cubic", k));
    EXPECT_EQ(toString(ModelKind::Quadratic), "quadratic");
}

} // namespace tst_sensor_model
