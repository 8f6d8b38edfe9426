#pragma once
/// \file datasheet_figures.h
/// The calibration in the units of a sensor's datasheet (docs/physics.md §6): per sensor axis the
/// sensitivity (LSB/g) and its deviation from the nominal scale, the zero-g offset (raw counts and
/// mg), the cross-axis sensitivity (misalignment, mrad and %), the non-orthogonality of each pair
/// of sensor axes (mrad) and, for the quadratic model, the on-axis nonlinearity (µg/g²); each with
/// its 1σ propagated to first order from the covariance of Θ, and, when the part is known, checked
/// against the part's datasheet limits. `accelcal fit`, the wizard's fit page and the certificate
/// all use this one function.
///
/// Frames and units. The model f(E) = T·E + A·E12 + S·E2 + b maps raw output E (device units,
/// "LSB") to specific force f (m/s², fixture frame). The sensor's own figures describe the inverse
/// map, raw output per input: near the zero-g reading E₀ (f(E₀) = 0),
///     E ≈ E₀ + M·(f / g),     M = g·J⁻¹,   J = ∂f/∂E at E₀ (= T for the linear model),
/// M in LSB/g, row i = what sensor axis i reads per g along each fixture axis.

#include "core/calib/estimator.h"
#include "core/calib/normalization.h"
#include "core/model/constants.h"
#include "core/model/sensor_model.h"
#include "core/model/session.h"
#include "core/parts/parts.h"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace accelcal {

/// One figure with its 1σ and, when a datasheet limit applies, the limit and whether the value is
/// outside it (|value| > limit; the σ is not used: it is printed for the reader to judge).
struct Figure
{
    double value = 0.0;
    double sigma = 0.0;
    double limit = 0.0; ///< same unit as value; 0 = no limit
    bool outside = false;
};

struct AxisFigures
{
    Figure sensitivity;  ///< M_ii, LSB/g
    Figure deviationPct; ///< 100·(M_ii / nominal − 1), % (only when a nominal scale is given)
    Figure offsetCounts; ///< E₀_i, raw units
    Figure offsetMg;     ///< 1000·E₀_i / M_ii, mg
    /// Cross-axis sensitivity to the two other fixture axes j (in x, y, z order, skipping i):
    /// c_ij = M_ij / M_ii. As an angle: atan(c_ij) in mrad (misalignment of the sensitive axis
    /// towards fixture axis j), and as a fraction in % (the datasheet's "cross-axis
    /// sensitivity"; the limit is checked here).
    std::array<int, 2> crossTo{};
    std::array<Figure, 2> crossMrad;
    std::array<Figure, 2> crossPct;
    /// On-axis quadratic coefficient k_i (µg/g²): for an input a along fixture axis i, with
    /// u = (E_i − E₀_i)/M_ii the reading in g by the linear sensitivity, a ≈ u + k_i·u² (in g).
    /// Quadratic model only.
    Figure nonlinearityUgPerG2;
};

struct DatasheetFigures
{
    bool valid = false; ///< false: `problem` says why (e.g. T singular)
    Diagnosis problem;  ///< datasheet.* (docs/formats.md, "Diagnoses")
    bool hasNominal = false;
    bool quadratic = false;
    double gravity = kStandardGravity;
    double nominalScale = 0.0;
    std::array<AxisFigures, 3> axis;
    /// Non-orthogonality of the sensor axis pairs xy, yz, zx: the angle between their sensitive
    /// directions (rows of M) minus 90°, mrad (positive: closer than 90°).
    std::array<Figure, 3> nonOrthogonalityMrad;
    std::optional<DatasheetLimits> limits;
    /// One sentence per figure outside its datasheet limit (empty: none, or no limits).
    std::vector<std::string> outside;
};

/// Non-orthogonality of two sensing axes whose sensitive directions are `a` and `b` (rows of
/// the model's raw-per-force matrix M = T⁻¹, any units): 90° minus the angle between them, in
/// radians, asin(â·b̂); positive when they are closer than 90° (docs/physics.md §6).
double nonOrthogonalityRad(const Vec3 &a, const Vec3 &b);

/// The figures of `model` (raw units → m/s²) whose vec(Θ) (column-major) has covariance
/// `covariance`; `gravity` in m/s², `nominalScale` in raw units per g (0 = not given: no
/// deviation). σ: first-order propagation, J·Σ·Jᵀ with J the Jacobian of the figures with respect
/// to vec(Θ), taken by central differences (steps of 10⁻³ of each parameter's σ).
DatasheetFigures datasheetFigures(const SensorModel &model, const Mat30 &covariance, double gravity,
                                  double nominalScale,
                                  const std::optional<DatasheetLimits> &limits = std::nullopt);

/// The same for a calibration of `session`: its gravity, nominal scale and, when `session.part`
/// names a known part (datasheetLimits(), core/parts/parts.h), that part's limits. What `accelcal
/// fit`, the fit page and the certificate call.
DatasheetFigures datasheetFigures(const SensorModel &model, const Mat30 &covariance,
                                  const SessionInfo &session);

/// The covariance the figures of a fit are propagated from: the fit's covariance of vec(Θ) and,
/// for the pinned quadratic model (ModelVariant::QuadraticSpherePinned), the uncertainty of its
/// '1 g sphere' convention: per output r, f_r may carry c_r·(|u|² − 1) with u the normalised
/// reading and c_r of 1σ FitResult::sphereConventionSigma, which the data cannot see but which
/// moves the zero-g offset and the nonlinearity (docs/physics.md §6).
Mat30 figuresCovariance(const FitResult &fit);

/// The sentence that follows any figure outside its limit.
extern const char *const kDatasheetAdvice;

/// The section as plain English text (the `accelcal fit` summary), lines indented by two spaces.
std::string formatDatasheetFigures(const DatasheetFigures &d);

} // namespace accelcal
