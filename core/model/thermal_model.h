#pragma once
/// \file thermal_model.h
/// The thermal model of docs/physics.md §8: drift of the calibrated output with the sensor's
/// temperature as polynomials in ΔT = T − T_ref without a constant term,
///     f_ref(E, T) = (1 + s(ΔT)) ⊙ f + d(ΔT),
/// and its compensation, clamped to the range fitted over (as PX4 does):
///     f = (f_ref − d(ΔT_c)) ⊘ (1 + s(ΔT_c)),  ΔT_c = clamp(T, T_min, T_max) − T_ref.
/// f_ref is the base calibration's output (m/s², fixture frame); temperatures in °C.

#include "core/model/sensor_model.h"

#include <Eigen/Core>

namespace accelcal {

struct ThermalModel
{
    double refC = 25.0; ///< T_ref, °C
    double minC = 25.0; ///< the range fitted over, °C: applied clamped to it
    double maxC = 25.0;
    /// Column k−1 holds dₖ (m/s² per °Cᵏ) per output axis; order = cols() (1…3).
    Eigen::Matrix<double, 3, Eigen::Dynamic> offset;
    Eigen::Matrix<double, 3, Eigen::Dynamic> offsetSigma; ///< 1σ, same layout
    /// Column k−1 holds sₖ (relative, per °Cᵏ); empty (0 columns) when not fitted.
    Eigen::Matrix<double, 3, Eigen::Dynamic> sensitivity;
    Eigen::Matrix<double, 3, Eigen::Dynamic> sensitivitySigma;

    int order() const { return static_cast<int>(offset.cols()); }
    bool hasSensitivity() const { return sensitivity.cols() > 0; }
    double clamp(double c) const { return c < minC ? minC : (c > maxC ? maxC : c); }
    /// d(ΔT_c) at sensor temperature c (°C), m/s².
    Vec3 offsetAt(double c) const;
    /// s(ΔT_c) at sensor temperature c (°C), relative.
    Vec3 sensitivityAt(double c) const;
    /// The compensated specific force (m/s², fixture frame) from the base calibration's output
    /// f_ref at sensor temperature c (°C); c outside [minC, maxC] is clamped.
    Vec3 compensate(const Vec3 &fRef, double c) const;
};

} // namespace accelcal
