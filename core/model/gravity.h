#pragma once
/// \file gravity.h
/// Local gravity from position: WGS-84 normal gravity on the ellipsoid (Somigliana's closed
/// formula) with the second-order free-air correction for height above the ellipsoid.
/// Source: NIMA TR8350.2, "Department of Defense World Geodetic System 1984", 3rd edition
/// (2000), eq. (4-1) and (4-3); constants from its tables 3.1-3.4.

namespace accelcal {

/// WGS-84 constants used by normalGravity() (TR8350.2 tables 3.1-3.4).
namespace wgs84 {
constexpr double kGammaEquator = 9.7803253359;      ///< m/s², normal gravity at the equator
constexpr double kGammaPole = 9.8321849378;         ///< m/s², normal gravity at the poles
constexpr double kSomiglianaK = 0.00193185265241;   ///< k = (b·γp)/(a·γe) − 1
constexpr double kEccentricity2 = 0.00669437999013; ///< first eccentricity squared e²
constexpr double kSemiMajorAxis = 6378137.0;        ///< m, a
constexpr double kFlattening = 1.0 / 298.257223563; ///< f
constexpr double kGravityRatioM = 0.00344978650684; ///< m = ω²a²b/GM
} // namespace wgs84

/// Normal gravity on the WGS-84 ellipsoid at geodetic latitude `latitudeDeg` (degrees):
///     γ(φ) = γe·(1 + k·sin²φ) / sqrt(1 − e²·sin²φ)                      (TR8350.2 eq. 4-1)
/// Precondition: −90 ≤ latitudeDeg ≤ 90 (throws std::invalid_argument otherwise, also for NaN).
double normalGravityOnEllipsoid(double latitudeDeg);

/// Normal gravity (m/s²) at geodetic latitude `latitudeDeg` and height `altitudeM` (metres above
/// the ellipsoid; mean-sea-level height is within ±100 m of it, i.e. within 3e-4 m/s²):
///     γh = γ(φ)·[1 − (2/a)(1 + f + m − 2f·sin²φ)·h + (3/a²)·h²]          (TR8350.2 eq. 4-3)
/// Valid near the Earth's surface: −1000 m ≤ h ≤ 20000 m, otherwise std::invalid_argument.
/// The magnitude of the local plumb-line gravity differs from this by local anomalies of up to
/// about 3e-3 m/s²: a measured value (e.g. from a gravimetric survey) is better when known.
double normalGravity(double latitudeDeg, double altitudeM);

} // namespace accelcal
