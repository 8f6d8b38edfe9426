#include "core/table/table_kinematics.h"

#include <cmath>

namespace accelcal {

Mat3 rotX(double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 r;
    r << 1.0, 0.0, 0.0, //
        0.0, c, -s,     //
        0.0, s, c;
    return r;
}

Mat3 rotZ(double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 r;
    r << c, -s, 0.0, //
        s, c, 0.0,   //
        0.0, 0.0, 1.0;
    return r;
}

Mat3 platterToWorld(const TableState &s)
{
    return rotX(s.outer.angle) * rotZ(s.inner.angle);
}

Vec3 platterRate(const TableState &s)
{
    const Vec3 omegaO(s.outer.rate, 0.0, s.inner.rate);
    return rotZ(s.inner.angle).transpose() * omegaO;
}

Vec3 platterAccel(const TableState &s)
{
    const Vec3 alphaO(s.outer.accel, -s.outer.rate * s.inner.rate, s.inner.accel);
    return rotZ(s.inner.angle).transpose() * alphaO;
}

SpecificForceTerms tableSpecificForceTerms(const TableState &s, const TableMount &mount,
                                           double gravity)
{
    const Vec3 gW(0.0, 0.0, -gravity);
    const Vec3 w = platterRate(s);
    const Vec3 a = platterAccel(s);
    const Vec3 &r = mount.leverArm;
    const Mat3 toF = mount.R_PF.transpose();
    SpecificForceTerms t;
    t.gravity = toF * (-(platterToWorld(s).transpose() * gW));
    t.centripetal = toF * w.cross(w.cross(r));
    t.tangential = toF * a.cross(r);
    return t;
}

Vec3 tableSpecificForce(const TableState &s, const TableMount &mount, double gravity)
{
    return tableSpecificForceTerms(s, mount, gravity).total();
}

} // namespace accelcal
