// 2-DOF table reference specific force against hand-derived cases and against an independent
// computation (second finite difference of the sensor's world position along a trajectory).
#include "core/model/constants.h"
#include "core/table/table_kinematics.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_table_kinematics {

using namespace accelcal;

void expectNear(const Vec3 &a, const Vec3 &b, double tol)
{
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol)
        << "got " << a.transpose() << "\nwant " << b.transpose();
}

TableMount mountAt(const Vec3 &r)
{
    TableMount m;
    m.leverArm = r;
    return m;
}

TEST(TableKinematics, LevelAtRestReadsPlusGUp)
{
    expectNear(tableSpecificForce({}, {}, kStandardGravity), Vec3(0, 0, kStandardGravity), 1e-15);
}

TEST(TableKinematics, StaticTiltProjectsGravity)
{
    TableState s;
    s.outer.angle = kPi / 6; // 30° about world x: platter z leans towards world −y
    expectNear(tableSpecificForce(s, {}, kStandardGravity),
               Vec3(0, kStandardGravity / 2, kStandardGravity * std::sqrt(3.0) / 2), 1e-14);
    s.inner.angle = 0.7; // turning the inner axis with the table level changes nothing
    s.outer.angle = 0.0;
    expectNear(tableSpecificForce(s, {}, kStandardGravity), Vec3(0, 0, kStandardGravity), 1e-14);
    s.outer.angle = kPi / 2;
    s.inner.angle = kPi / 2; // inner axis horizontal, turned a quarter: gravity along platter x
    expectNear(tableSpecificForce(s, {}, kStandardGravity), Vec3(kStandardGravity, 0, 0), 1e-14);
}

TEST(TableKinematics, ConstantRateGivesCentripetalTowardsTheAxis)
{
    TableState s;
    s.inner.rate = 5.0;
    const auto t = tableSpecificForceTerms(s, mountAt(Vec3(0.2, 0, 0)), kStandardGravity);
    expectNear(t.centripetal, Vec3(-5.0, 0, 0), 1e-14); // −ω²r
    expectNear(t.tangential, Vec3::Zero(), 1e-15);
    expectNear(t.total(), Vec3(-5.0, 0, kStandardGravity), 1e-14);
}

TEST(TableKinematics, AngularAccelerationGivesTangential)
{
    TableState s;
    s.inner.accel = 3.0;
    const auto t = tableSpecificForceTerms(s, mountAt(Vec3(0.2, 0, 0)), kStandardGravity);
    expectNear(t.tangential, Vec3(0, 0.6, 0), 1e-15); // α·r along +y
    expectNear(t.total(), Vec3(0, 0.6, kStandardGravity), 1e-14);
    s = {};
    s.outer.accel = 2.0; // tilt acceleration, sensor 0.1 m above the axes' intersection
    expectNear(tableSpecificForce(s, mountAt(Vec3(0, 0, 0.1)), kStandardGravity),
               Vec3(0, -0.2, kStandardGravity), 1e-15);
}

TEST(TableKinematics, BothAxesMovingGiveCoriolisCoupling)
{
    // Point at radius R on the platter moving at qR (inner rate q) inside a frame turning at p
    // about x: Coriolis 2·p·x × qR·y = 2pqR along z, plus −q²R towards the inner axis.
    TableState s;
    s.outer.rate = 1.5;
    s.inner.rate = 4.0;
    const double R = 0.25;
    const auto t = tableSpecificForceTerms(s, mountAt(Vec3(R, 0, 0)), kStandardGravity);
    expectNear(t.total(), Vec3(-16.0 * R, 0, kStandardGravity + 2 * 1.5 * 4.0 * R), 1e-13);
    // The coupling term −p·q about y_O is half of it: without it the answer would be wrong.
    expectNear(t.tangential, Vec3(0, 0, 1.5 * 4.0 * R), 1e-14);
    // A point on the inner axis only sees the outer rotation: −p²h towards the outer axis.
    const double h = 0.1;
    expectNear(tableSpecificForce(s, mountAt(Vec3(0, 0, h)), kStandardGravity),
               Vec3(0, 0, kStandardGravity - 1.5 * 1.5 * h), 1e-14);
}

TEST(TableKinematics, FixtureRotationExpressesForceInFixtureFrame)
{
    TableMount m;
    // Fixture x along platter z (up), fixture y along platter y, fixture z along platter −x.
    m.R_PF << 0, 0, -1, //
        0, 1, 0,        //
        1, 0, 0;
    expectNear(tableSpecificForce({}, m, kStandardGravity), Vec3(kStandardGravity, 0, 0), 1e-15);
    m.leverArm = Vec3(0.2, 0, 0);
    TableState s;
    s.inner.rate = 5.0; // centripetal −5 along platter x = +5 along fixture z
    expectNear(tableSpecificForce(s, m, kStandardGravity), Vec3(kStandardGravity, 0, 5.0), 1e-14);
}

TEST(TableKinematics, MatchesSecondDifferenceOfWorldPosition)
{
    // Independent check: quadratic angle trajectories θ(t) = θ0 + θ̇t + θ̈t²/2; the sensor's world
    // position p(t) = R_WP(t)·r, differentiated twice numerically, gives a; f = R_WFᵀ(a − g).
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        TableState s;
        s.outer = {u(rng) * kPi, 2 * u(rng), 3 * u(rng)};
        s.inner = {u(rng) * kPi, 6 * u(rng), 5 * u(rng)};
        TableMount m;
        m.leverArm = Vec3(u(rng), u(rng), u(rng)) * 0.3;
        m.R_PF = Eigen::AngleAxisd(u(rng) * kPi, Vec3(u(rng), u(rng), u(rng)).normalized())
                     .toRotationMatrix();
        auto at = [&](double t) {
            TableState q;
            q.outer.angle = s.outer.angle + s.outer.rate * t + 0.5 * s.outer.accel * t * t;
            q.inner.angle = s.inner.angle + s.inner.rate * t + 0.5 * s.inner.accel * t * t;
            return Vec3(platterToWorld(q) * m.leverArm);
        };
        const double h = 1e-4;
        const Vec3 a = (at(h) - 2 * at(0) + at(-h)) / (h * h);
        const Vec3 want =
            (platterToWorld(s) * m.R_PF).transpose() * (a - Vec3(0, 0, -kStandardGravity));
        expectNear(tableSpecificForce(s, m, kStandardGravity), want, 2e-6);
    }
}

} // namespace tst_table_kinematics
