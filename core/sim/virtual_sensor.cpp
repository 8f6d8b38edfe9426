#include "core/sim/virtual_sensor.h"

#include <cmath>
#include <stdexcept>

namespace accelcal::sim {

SensorTruth randomTruth(const TruthOptions &opt, std::uint64_t seed)
{
    std::mt19937_64 rng(seed ^ 0x5eed5eedULL);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double s = opt.unitsPerG;
    const double k = opt.gravity / s; // m/s² per raw unit, nominal
    Mat3 T;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            T(r, c) = k * (r == c ? 1.0 + opt.sensitivityTol * u(rng) : opt.crossAxisTol * u(rng));
    // f = T·E + b: an offset o (g) in the output E shows as b = −T·o·s.
    Vec3 offset;
    for (int r = 0; r < 3; ++r)
        offset[r] = opt.offsetTolG[r] * u(rng) * s;
    const Vec3 b = -T * offset;
    Mat3 A = Mat3::Zero(), S = Mat3::Zero();
    if (opt.quadratic) {
        // Given in m/s² per g² (u = E/s in g); raw coefficients divide by s².
        // The axis's own square term within the datasheet's nonlinearity, the rest within its
        // cross-axis share (TruthOptions::nonlinearityMps2PerG2).
        const double q = opt.nonlinearityMps2PerG2 / (s * s);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                A(r, c) = q * opt.crossAxisTol * u(rng);
                S(r, c) = q * (r == c ? 1.0 : opt.crossAxisTol) * u(rng);
            }
    }
    SensorTruth t;
    t.model = SensorModel::fromBlocks(opt.quadratic ? ModelKind::Quadratic : ModelKind::Linear, T,
                                      A, S, b);
    t.unitsPerG = s;
    t.noiseSigma = Vec3(opt.noise, opt.noise, opt.noise * opt.noiseZRatio);
    t.quantum = opt.quantum;
    // A stream of its own, so that the thermal figures leave every other draw as it was.
    std::mt19937_64 thermalRng(seed ^ 0x7e3a9c41d2b5f086ULL);
    for (int r = 0; r < 3; ++r) {
        t.thermal.offsetPerC[r] = opt.offsetDriftTolGPerC[r] * opt.gravity * u(thermalRng);
        t.thermal.offsetPerC2[r] = opt.offsetDriftQuadTolGPerC2[r] * opt.gravity * u(thermalRng);
        t.thermal.sensitivityPerC[r] = opt.sensitivityDriftTolPerC * u(thermalRng);
    }
    t.thermal.refC = opt.referenceTempC;
    t.thermal.reportsTemperature = opt.reportsTemperature;
    t.thermal.tempQuantumC = opt.tempQuantumC;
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

Vec3 VirtualSensor::raw(const Vec3 &f, double tempC)
{
    return raw(m_truth.thermal.apparent(f, tempC));
}

double VirtualSensor::reportedTemperature(double tempC) const
{
    const double q = m_truth.thermal.tempQuantumC;
    return q > 0.0 ? q * std::round(tempC / q) : tempC;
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
