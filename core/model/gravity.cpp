#include "core/model/gravity.h"

#include "core/model/constants.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace accelcal {

namespace {

double sin2Latitude(double latitudeDeg)
{
    if (!(latitudeDeg >= -90.0 && latitudeDeg <= 90.0))
        throw std::invalid_argument("latitude " + std::to_string(latitudeDeg) +
                                    " deg is outside [-90, 90]");
    const double s = std::sin(latitudeDeg * kDegToRad);
    return s * s;
}

} // namespace

double normalGravityOnEllipsoid(double latitudeDeg)
{
    using namespace wgs84;
    const double s2 = sin2Latitude(latitudeDeg);
    return kGammaEquator * (1.0 + kSomiglianaK * s2) / std::sqrt(1.0 - kEccentricity2 * s2);
}

double normalGravity(double latitudeDeg, double altitudeM)
{
    using namespace wgs84;
    if (!(altitudeM >= -1000.0 && altitudeM <= 20000.0))
        throw std::invalid_argument("altitude " + std::to_string(altitudeM) +
                                    " m is outside [-1000, 20000]");
    const double s2 = sin2Latitude(latitudeDeg);
    const double a = kSemiMajorAxis;
    const double h = altitudeM;
    const double correction =
        1.0 - 2.0 / a * (1.0 + kFlattening + kGravityRatioM - 2.0 * kFlattening * s2) * h +
        3.0 / (a * a) * h * h;
    return normalGravityOnEllipsoid(latitudeDeg) * correction;
}

} // namespace accelcal
