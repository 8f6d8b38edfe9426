#include "core/model/model_validity.h"

#include "core/base/strformat.h"
#include "core/model/constants.h"

#include <Eigen/SVD>

#include <cmath>

namespace accelcal {

std::optional<ModelProblem> calibrationModelProblem(const SensorModel &model,
                                                    const ThermalModel *thermal, bool plausibility)
{
    if (!model.theta.allFinite())
        return ModelProblem{"T", "the coefficients are not all finite numbers"};
    const Eigen::JacobiSVD<Mat3> svd(model.T());
    const Vec3 s = svd.singularValues();
    const double sMax = s(0), sMin = s(2);
    if (!(sMax > 0.0 && sMin >= kMinTConditionRatio * sMax))
        return ModelProblem{
            "T", strformat("T is singular or nearly so (singular values %.3g and %.3g, a ratio of "
                           "%.2g): its rows are not three independent sensing axes",
                           sMax, sMin, sMax > 0.0 ? sMin / sMax : 0.0)};
    if (sMax > kMaxScaleMps2PerUnit || sMin < kMinScaleMps2PerUnit)
        return ModelProblem{
            "T",
            strformat("T's scale (%.3g to %.3g m/s² per raw unit) is that of no sensor: one raw "
                      "unit would be worth more than 100 g or less than 10 ng",
                      sMin, sMax)};
    if (!plausibility)
        return std::nullopt;
    if (model.kind == ModelKind::Quadratic) {
        // The raw reading of 1 g in T's least sensitive direction: the largest |E| at 1 g.
        const double e1g = kStandardGravity / sMin;
        const double quadratic = (model.A().norm() + model.S().norm()) * e1g * e1g;
        if (!(quadratic <= kMaxNonlinearityAt1g * kStandardGravity))
            return ModelProblem{
                "S",
                strformat(
                    "the quadratic terms move the output by up to %.3g m/s² at 1 g (%.0f %% of "
                    "g): no accelerometer is that nonlinear (datasheets give 0.1–1 %%)",
                    quadratic, 100.0 * quadratic / kStandardGravity)};
    }
    if (thermal) {
        // Over the whole range, where the polynomials may peak between the ends.
        constexpr int kSteps = 32;
        for (int i = 0; i <= kSteps; ++i) {
            const double c = thermal->minC + (thermal->maxC - thermal->minC) * i / kSteps;
            const double d = thermal->offsetAt(c).cwiseAbs().maxCoeff();
            if (!(d <= kMaxThermalOffsetMps2))
                return ModelProblem{
                    "thermal.offset_mps2",
                    strformat(
                        "the offset drift reaches %.3g m/s² (%.2f g) at %.1f °C: MEMS parts drift "
                        "by under 0.1 g over their whole range",
                        d, d / kStandardGravity, c)};
            if (thermal->hasSensitivity()) {
                const double sd = thermal->sensitivityAt(c).cwiseAbs().maxCoeff();
                if (!(sd <= kMaxThermalSensitivity))
                    return ModelProblem{
                        "thermal.sensitivity",
                        strformat(
                            "the sensitivity drift reaches %.0f %% at %.1f °C: MEMS parts drift by "
                            "a few %% over their whole range, and a reader refuses more than 10 %%",
                            100.0 * sd, c)};
            }
        }
    }
    return std::nullopt;
}

} // namespace accelcal
