#pragma once
/// \file reduced_model.h
/// The correction another tool applies, fitted to an AccelCal calibration (docs/physics.md §10,
/// "Reduced models for other tools"), and what it leaves uncorrected.
///
/// Every target's correction has the form
///     f_t = M·(x − o − q(ΔT_c)),     x = k·E,
/// E the raw output (the file's units), k the factor the target's driver scales it by (the
/// driver's units per raw unit: m/s² per raw unit for ArduPilot and PX4, LSB per raw unit for
/// Betaflight and iNav, 1 for imucal), o the offset and M the gain in the driver's units, f_t
/// in m/s² in the sensor frame, and q the target's temperature offset polynomial (none when it
/// carries no thermal model), ΔT_c = clamp(T, T_min, T_max) − T_ref. The target's names and
/// signs are the writer's (target_files.h); this is the numerics.

#include "core/model/sensor_model.h"
#include "core/model/thermal_model.h"

#include <optional>

namespace accelcal {

/// What the target's gain may be: a diagonal of three scales (ArduPilot, PX4, iNav), a fixed
/// scalar that the driver applies and the user cannot change (Betaflight: offsets only), or a
/// full 3×3 matrix (imucal's R_a⁻¹·K_a⁻¹).
enum class GainForm { Diagonal, Fixed, Full };

struct ReducedCorrection
{
    GainForm form = GainForm::Diagonal;
    double inputPerRaw = 1.0;     ///< k: the driver's units per raw unit
    Vec3 offset = Vec3::Zero();   ///< o, the driver's units
    Mat3 gain = Mat3::Identity(); ///< M, m/s² per driver unit
    /// q: column k−1 is the coefficient of ΔT^k, driver units per °C^k (3 columns, cubic at
    /// most); none when the target carries no temperature compensation.
    std::optional<Eigen::Matrix<double, 3, 3>> thermalOffset;
    double thermalRefC = 0.0, thermalMinC = 0.0, thermalMaxC = 0.0; ///< T_ref, range, °C

    /// f_t (m/s², sensor frame) of raw output e (file units) at sensor temperature tempC (°C;
    /// NaN: no temperature, the polynomial is not applied).
    Vec3 apply(const Vec3 &e, double tempC) const;
};

/// The best correction of form `form` for `model` (raw units → m/s², sensor frame): linear
/// least squares of f over `directions` Fibonacci-sphere orientations at |f| = g (m/s²), with
/// x = k·E the driver's input at each (E = model⁻¹(f)); per axis for the diagonal and fixed
/// forms, per row for the full one (docs/physics.md §10, eq. 10.2). `fixedGain` is the fixed
/// form's M (m/s² per driver unit) and is ignored otherwise. With `thermal`, q = M⁻¹·d carries
/// its offset drift d (eq. 10.3; its sensitivity drift cannot be carried by an offset, and is
/// left to the residual).
ReducedCorrection fitReducedCorrection(const SensorModel &model, GainForm form, double inputPerRaw,
                                       double g, const ThermalModel *thermal = nullptr,
                                       double fixedGain = 0.0, int directions = 2000);

/// What a correction leaves: the worst and RMS over orientations at |f| = g (m/s²) of
/// |c.apply(E, T) − f|, m/s², with E the raw output that `model` and `thermal` (when given)
/// map to f at temperature T; over `temperatures` evenly spaced points of the thermal model's
/// range when it is given, else at the calibration's own temperature (docs/physics.md §10,
/// eq. 10.4).
struct ReducedResidual
{
    double worstMps2 = 0.0;
    double rmsMps2 = 0.0;
    Vec3 worstDirection = Vec3::UnitZ(); ///< the unit direction of f where it is worst
    double worstTempC = 0.0;             ///< °C, the thermal model's reference when it has none
};
ReducedResidual reducedResidual(const SensorModel &model, const ReducedCorrection &c, double g,
                                const ThermalModel *thermal = nullptr, int directions = 2000,
                                int temperatures = 11);

/// The raw output E (file units) that `model` with `thermal` (optional) maps to specific force
/// f (m/s², sensor frame) at temperature tempC (°C): model⁻¹((1 + s(ΔT_c))⊙f + d(ΔT_c)),
/// docs/physics.md §8. False when the model does not invert there.
bool rawOfSpecificForce(const SensorModel &model, const ThermalModel *thermal, const Vec3 &f,
                        double tempC, Vec3 &e);

/// Coefficients c_k (k = 1…3, no constant) of the polynomial P(u) = q(u + δ) − q(δ) in
/// u = T − T_new for a cubic q (column k−1 the coefficient of ΔT^k, ΔT = T − T_ref) and
/// δ = T_new − T_ref: the same drift about another reference, P(T − T_new) − P(T_ref − T_new) =
/// q(T − T_ref) (docs/physics.md §10, eq. 10.5). Column k−1 of the result is c_k.
Eigen::Matrix<double, 3, 3> reexpandPolynomial(const Eigen::Matrix<double, 3, 3> &q, double delta);

} // namespace accelcal
