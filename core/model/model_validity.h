#pragma once
/// \file model_validity.h
/// The one judgement of a calibration model that every reader and writer of coefficients applies
/// (docs/formats.md, "Which coefficients are used"): what no accelerometer could have is
/// refused, whichever verb or page reads it. A model f(E) = T·E + A·E12 + S·E2 + b (raw units →
/// m/s², fixture frame) is refused when
///  - an entry is not finite;
///  - T is singular or nearly so: its smallest singular value is below kMinTConditionRatio of
///    its largest (three axes that are not independent);
///  - T's scale is not that of any sensor: one raw unit worth more than kMaxScaleMps2PerUnit or
///    less than kMinScaleMps2PerUnit;
///  - the quadratic terms move the output by more than kMaxNonlinearityAt1g of g at the raw
///    reading of 1 g in the least sensitive direction;
///  - a thermal model whose offset drift exceeds kMaxThermalOffsetMps2, or whose sensitivity
///    drift leaves 1 ± kMaxThermalSensitivity, anywhere over its range.

#include "core/model/sensor_model.h"
#include "core/model/thermal_model.h"

#include <optional>
#include <string>

namespace accelcal {

constexpr double kMinTConditionRatio = 1e-3;
constexpr double kMaxScaleMps2PerUnit = 1e3;   ///< a raw unit of 100 g
constexpr double kMinScaleMps2PerUnit = 1e-10; ///< a raw unit of 10 ng
constexpr double kMaxNonlinearityAt1g = 0.1;   ///< MEMS datasheets: 0.1–1 % of full scale
constexpr double kMaxThermalOffsetMps2 = 0.5 * 9.80665; ///< MEMS: under 0.1 g over −40…85 °C
constexpr double kMaxThermalSensitivity = 0.1;          ///< MEMS: a few % over −40…85 °C

/// What is wrong with a model: the coefficients-file member (e.g. "T", "thermal.sensitivity")
/// and why, in words a user can act on.
struct ModelProblem
{
    std::string member;
    std::string what;
};

/// None when `model` (and `thermal`, if any) could be a real sensor's calibration.
/// `plausibility` false: only what makes the numbers unusable (not finite, T singular, a scale of
/// no sensor) is judged, for a file exported with --force, which is already marked as not a
/// valid calibration and used only when forced again (coefficients_json.h, forcedUse()).
std::optional<ModelProblem> calibrationModelProblem(const SensorModel &model,
                                                    const ThermalModel *thermal = nullptr,
                                                    bool plausibility = true);

} // namespace accelcal
