#include "core/model/session.h"

#include "core/base/input_error.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace accelcal {

static bool axisFromLabel(const std::string &s, Vec3 &v)
{
    if (s.size() != 2 || (s[0] != '+' && s[0] != '-'))
        return false;
    const double sign = s[0] == '+' ? 1.0 : -1.0;
    v.setZero();
    switch (s[1]) {
    case 'x':
        v.x() = sign;
        return true;
    case 'y':
        v.y() = sign;
        return true;
    case 'z':
        v.z() = sign;
        return true;
    default:
        return false;
    }
}

bool placementFromUpAlong(const std::string &up, const std::string &along, Mat3 &R,
                          std::string &why)
{
    Vec3 u, a;
    if (!axisFromLabel(up, u)) {
        why = "up " + quoteInput(up) + " is not one of +x -x +y -y +z -z";
        return false;
    }
    if (!axisFromLabel(along, a)) {
        why = "along " + quoteInput(along) + " is not one of +x -x +y -y +z -z";
        return false;
    }
    if (u.dot(a) != 0.0) {
        why = "up " + quoteInput(up) + " and along " + quoteInput(along) +
              " must be perpendicular fixture axes";
        return false;
    }
    R.row(0) = a.transpose();
    R.row(1) = u.cross(a).transpose();
    R.row(2) = u.transpose();
    return true;
}

bool isRotation(const Mat3 &R, double tol)
{
    return R.allFinite() && (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() < tol &&
           R.determinant() > 0.0;
}

} // namespace accelcal
