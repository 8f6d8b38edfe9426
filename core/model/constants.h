#pragma once
/// \file constants.h
/// Physical and mathematical constants used across AccelCal, defined once.

namespace accelcal {

/// Standard acceleration of gravity g_n, m/s² (3rd CGPM, 1901; exact by definition). The default
/// local gravity; a session states its own (core/model/gravity.h computes it from position).
constexpr double kStandardGravity = 9.80665;
constexpr double kPi = 3.14159265358979323846;
/// Degrees to radians.
constexpr double kDegToRad = kPi / 180.0;
/// The names of the axes x, y, z (index 0, 1, 2), for messages and files.
inline constexpr const char *kAxisName[3] = {"x", "y", "z"};

} // namespace accelcal
