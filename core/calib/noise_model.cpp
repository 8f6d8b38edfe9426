#include "core/calib/noise_model.h"

#include <cmath>

namespace accelcal {

Vec3 NoiseModel::sampleSigma(double rateHz) const
{
    return whiteNoiseDensity * std::sqrt(rateHz);
}

Vec3 NoiseModel::restMeanSigma(double count, double rateHz) const
{
    const Vec3 white = sampleSigma(rateHz) / std::sqrt(count);
    return (white.cwiseProduct(white) + meanFloor().cwiseProduct(meanFloor())).cwiseSqrt();
}

} // namespace accelcal
