#include "core/model/gravity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gravity {

using namespace accelcal;

// Published WGS-84 values (NIMA TR8350.2, table 3.4): γe and γp at the equator and poles.
TEST(NormalGravity, MatchesPublishedEquatorAndPoleValues)
{
    EXPECT_NEAR(normalGravityOnEllipsoid(0.0), 9.7803253359, 1e-10);
    EXPECT_NEAR(normalGravityOnEllipsoid(90.0), 9.8321849378, 1e-9);
    EXPECT_NEAR(normalGravityOnEllipsoid(-90.0), 9.8321849378, 1e-9);
    EXPECT_DOUBLE_EQ(normalGravity(12.5, 0.0), normalGravityOnEllipsoid(12.5));
}

// Independent check: the International Gravity Formula 1980 series (GRS80, within 1e-6 m/s² of
// WGS-84): γ = 9.780327·(1 + 0.0053024·sin²φ − 0.0000058·sin²2φ).
TEST(NormalGravity, AgreesWithTheGrs80SeriesAtAllLatitudes)
{
    for (double lat = -90.0; lat <= 90.0; lat += 7.5) {
        const double s = std::sin(lat * M_PI / 180.0);
        const double s2 = std::sin(2.0 * lat * M_PI / 180.0);
        const double series = 9.780327 * (1.0 + 0.0053024 * s * s - 0.0000058 * s2 * s2);
        EXPECT_NEAR(normalGravityOnEllipsoid(lat), series, 3e-6) << "latitude " << lat;
    }
}

// The free-air gradient near the surface is the textbook −3.086e-6 s⁻² (0.3086 mGal/m).
TEST(NormalGravity, FreeAirGradientIsTheTextbookValue)
{
    const double gradient = (normalGravity(45.0, 1000.0) - normalGravity(45.0, 0.0)) / 1000.0;
    EXPECT_NEAR(gradient, -3.086e-6, 0.01e-6);
    EXPECT_LT(normalGravity(0.0, 8848.0), normalGravity(0.0, 0.0) - 0.027);
}

TEST(NormalGravity, ImpossiblePositionsAreRefused)
{
    EXPECT_THROW(normalGravity(90.5, 0.0), std::invalid_argument);
    EXPECT_THROW(normalGravity(std::nan(""), 0.0), std::invalid_argument);
    EXPECT_THROW(normalGravity(45.0, 50000.0), std::invalid_argument);
    EXPECT_THROW(normalGravity(45.0, std::nan("")), std::invalid_argument);
    EXPECT_THROW(normalGravityOnEllipsoid(-91.0), std::invalid_argument);
}

} // namespace tst_gravity
