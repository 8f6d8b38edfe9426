#pragma once
/// \file noise_model.h
/// A sensor's noise as read off its Allan deviation (core/signal/allan.h, `accelcal noise`):
/// white noise of density N_d and a bias-instability floor, per axis, in raw units. The
/// estimators use it instead of each rest's own sample variance.
///
/// White noise: for samples at rate fs with per-sample variance σ_s², the Allan variance is
/// σ²(τ) = σ_s²/(fs·τ) (IEEE Std 952-1997 annex C), and the density is defined by σ(τ) = N_d/√τ,
/// so σ_s² = N_d²·fs. The mean of N such samples has variance
///     σ²_mean,white = σ_s²/N = N_d²·fs/N = N_d²/T,     T = N/fs the rest's duration (s).
/// Units: N_d in raw units·√s (= raw units/√Hz), fs in Hz, σ in raw units.
/// Bias instability: the Allan deviation's flat floor is B·√(2 ln2/π) ≈ 0.664·B; however long a
/// rest is, its mean does not tell the bias better than that floor, so a rest mean gets
///     σ²_mean = N_d²·fs/N + (0.664·B)².
/// The floor is a slowly wandering bias, constant over one trial: it enters a trial's static
/// rows but cancels in the integrals of Δφ = φ − φ̄ (velocity, displacement), whose noise is the
/// white part only: Var(Σ w_k n_k) = N_d²·fs·Σ w_k² (≈ N_d²·τ for ∫, N_d²·τ³/3 for ∬).

#include "core/model/sensor_model.h"

namespace accelcal {

struct NoiseModel
{
    Vec3 whiteNoiseDensity = Vec3::Zero(); ///< N_d per axis, raw units·√s (raw units/√Hz)
    Vec3 biasInstability = Vec3::Zero();   ///< B per axis, raw units

    /// √(2 ln2/π): the Allan deviation's floor per unit of bias instability.
    static constexpr double kFloorPerInstability = 0.66428;

    /// Per-sample white-noise σ at `rateHz` (> 0): N_d·√fs, raw units.
    Vec3 sampleSigma(double rateHz) const;
    /// Bias floor of a rest mean: 0.664·B, raw units.
    Vec3 meanFloor() const { return kFloorPerInstability * biasInstability; }
    /// σ of the mean of `count` (> 0) samples at `rateHz` (> 0): √(N_d²·fs/N + (0.664·B)²).
    Vec3 restMeanSigma(double count, double rateHz) const;
};

} // namespace accelcal
