#pragma once
/// \file rail_displacement.h
/// The quick displacement estimate the wizard shows after a slide and checks the caliper reading
/// against (docs/physics.md §2 "The live displacement check"). Not the fit's: it assumes the
/// nominal scale (k m/s² per raw unit, no cross-axis, no offset beyond the rest mean).
///   a_i = k·R·(E_i − μ)           rail-frame acceleration, μ = raw mean of the rest before
///   v, x: trapezoidal integrals of a over the integration window [t_0, t_0 + T]
///   x_c = x(T) − v(T)·T/2         zero-velocity correction: the carriage rests at both ends, so
///                                 v(T) ≠ 0 measures a constant bias δ = v(T)/T, whose
///                                 displacement δT²/2 is removed
///   σ_x = σ_a·√(Δt)·T^{3/2}/√12   white noise after the correction (a Brownian bridge),
///                                 σ_a = k·|R_row·σ_E| per rail axis
/// Units: raw units in, m/s² per raw unit for k, millimetres and mm/s out; R is fixture → rail.

#include "core/signal/segment.h"

namespace accelcal {

struct RailDisplacement
{
    Vec3 mm = Vec3::Zero();        ///< corrected displacement x_c per rail axis, mm
    Vec3 sigmaMm = Vec3::Zero();   ///< 1σ of mm from the rest noise, per rail axis, mm
    double endSpeedMmS = 0.0;      ///< |v(T)| before the correction, mm/s
    double sigmaEndSpeedMmS = 0.0; ///< its 1σ at rest: noise plus the rest mean's error, mm/s
    double peakSpeedMmS = 0.0;     ///< largest |v_x| along the rail, mm/s
    double durationS = 0.0;        ///< T, s
};

/// How far a caliper reading may lie from the corrected displacement `integratedMm` (1σ noise
/// `sigmaMm`) and still be plausible: the largest of 20 % (the nominal scale's sensitivity and
/// cross-axis error, with margin), 10 mm and 4.5σ. Millimetres.
double caliperToleranceMm(double integratedMm, double sigmaMm);

/// Integrates the segmented slide `seg` of `series` (segmentTrial's output for that series).
/// `kMps2PerUnit` = g / nominal raw units per g.
RailDisplacement railDisplacement(const SampleSeries &series, const Segmentation &seg,
                                  const Mat3 &R, double kMps2PerUnit);

} // namespace accelcal
