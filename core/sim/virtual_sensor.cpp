#include "core/sim/virtual_sensor.h"

#include <cmath>
#include <stdexcept>

namespace accelcal::sim {

SensorTruth randomTruth(const TruthOptions &opt, std::uint64_t seed)
{
    std::mt19937_64 rng(seed ^ 0x5eed5eedULL);
    std::normal_distribution<double> n(0.0, 1.0);
    const double s = opt.unitsPerG;
    const double k = opt.gravity / s; // m/s² per raw unit, nominal
    Mat3 T;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            T(r, c) = k * (r == c ? 1.0 + opt.scaleError * n(rng) : opt.misalignment * n(rng));
    Vec3 b(opt.bias * n(rng), opt.bias * n(rng), opt.bias * n(rng));
    Mat3 A = Mat3::Zero(), S = Mat3::Zero();
    if (opt.quadratic) {
        // Given in m/s² per g² (u = E/s in g); raw coefficients divide by s².
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                A(r, c) = opt.crossTerms * n(rng) / (s * s);
                S(r, c) = opt.squareTerms * n(rng) / (s * s);
            }
    }
    SensorTruth t;
    t.model = SensorModel::fromBlocks(opt.quadratic ? ModelKind::Quadratic : ModelKind::Linear, T,
                                      A, S, b);
    t.unitsPerG = s;
    t.noiseSigma = Vec3::Constant(opt.noise);
    t.quantum = opt.quantum;
    return t;
}

VirtualSensor::VirtualSensor(SensorTruth truth, std::uint64_t seed)
    : m_truth(std::move(truth)), m_rng(seed)
{
}

Vec3 VirtualSensor::rawExact(const Vec3 &f) const
{
    Vec3 e;
    if (!invertModel(m_truth.model, f, e, 1e-13 * (1.0 + f.norm())))
        throw std::runtime_error("virtual sensor: the true model is not invertible at this force");
    return e;
}

Vec3 VirtualSensor::raw(const Vec3 &f)
{
    Vec3 e = rawExact(f);
    for (int i = 0; i < 3; ++i) {
        e[i] += m_truth.noiseSigma[i] * m_normal(m_rng);
        if (m_truth.quantum > 0.0)
            e[i] = m_truth.quantum * std::round(e[i] / m_truth.quantum);
    }
    return e;
}

} // namespace accelcal::sim
