#include "core/signal/rail_displacement.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

double caliperToleranceMm(double integratedMm, double sigmaMm)
{
    return std::max({0.2 * std::abs(integratedMm), 10.0, 4.5 * sigmaMm});
}

RailDisplacement railDisplacement(const SampleSeries &series, const Segmentation &seg,
                                  const Mat3 &R, double k)
{
    RailDisplacement out;
    const Span rest = seg.restBefore;
    if (rest.size() == 0 || seg.motion.size() < 2)
        return out;
    Vec3 mu = Vec3::Zero();
    for (std::size_t i = rest.begin; i < rest.end; ++i)
        mu += series.e[i];
    mu /= static_cast<double>(rest.size());
    Vec3 v = Vec3::Zero(), x = Vec3::Zero(), aPrev = Vec3::Zero();
    for (std::size_t i = seg.motion.begin + 1; i < seg.motion.end; ++i) {
        const double dt = series.t[i] - series.t[i - 1];
        const Vec3 a = R * ((series.e[i] - mu) * k);
        const Vec3 vNew = v + 0.5 * (a + aPrev) * dt;
        x += 0.5 * (v + vNew) * dt;
        v = vNew;
        aPrev = a;
        out.peakSpeedMmS = std::max(out.peakSpeedMmS, std::abs(v.x()) * 1e3);
    }
    const double T = series.t[seg.motion.end - 1] - series.t[seg.motion.begin];
    const double dt = T / static_cast<double>(seg.motion.size() - 1);
    out.durationS = T;
    out.mm = (x - 0.5 * T * v) * 1e3;
    out.endSpeedMmS = v.norm() * 1e3;
    const double nRest = static_cast<double>(rest.size());
    double varEnd = 0.0;
    for (int r = 0; r < 3; ++r) {
        double s2 = 0.0; // σ_a² along rail axis r
        for (int c = 0; c < 3; ++c)
            s2 += R(r, c) * R(r, c) * seg.restSigma[c] * seg.restSigma[c];
        s2 *= k * k;
        out.sigmaMm[r] = std::sqrt(s2 * dt) * std::pow(T, 1.5) / std::sqrt(12.0) * 1e3;
        varEnd += s2 * dt * T + s2 / nRest * T * T;
    }
    out.sigmaEndSpeedMmS = std::sqrt(varEnd) * 1e3;
    return out;
}

} // namespace accelcal
