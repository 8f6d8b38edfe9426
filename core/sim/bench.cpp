#include "core/sim/bench.h"

#include "core/model/constants.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace accelcal::sim {

namespace {
} // namespace

Mat3 rotationFromVector(const Vec3 &w)
{
    const double angle = w.norm();
    if (angle < 1e-300)
        return Mat3::Identity();
    return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

BenchOptions handBuiltBench()
{
    BenchOptions b;
    b.placementErrorDeg = 0.3;
    b.wobbleDeg = 0.05;
    b.caliperSigmaMm = 0.02;
    return b;
}

DrawnBench drawBench(const TruthOptions &truth, BenchOptions bench, double rateHz,
                     double startTimeS, std::uint64_t seed)
{
    DrawnBench d;
    d.truth = randomTruth(truth, seed);
    bench.rateHz = rateHz;
    bench.gravity = truth.gravity;
    bench.startTime = startTimeS;
    d.bench = std::make_unique<Bench>(VirtualSensor(d.truth, seed + 1), bench, seed + 2);
    return d;
}

Bench::Bench(VirtualSensor sensor, BenchOptions options, std::uint64_t seed)
    : m_sensor(std::move(sensor)), m_opt(options), m_rng(seed), m_nextNominal(options.startTime)
{
}

void Bench::setPose(const Mat3 &nominalR)
{
    std::normal_distribution<double> n(0.0, m_opt.placementErrorDeg * kDegToRad);
    const Vec3 delta(n(m_rng), n(m_rng), n(m_rng));
    m_trueR = nominalR * rotationFromVector(delta);
}

void Bench::startSlide(double distanceMm, double durationS)
{
    startSlide(SlideProfile(distanceMm * 1e-3, durationS, m_nextNominal, m_opt.wiggle, m_rng));
}

double Bench::startSlide(OperatorKind op, double distanceMm, double plannedS)
{
    const SlideProfile p = liveSlide(op, distanceMm, plannedS, m_nextNominal, m_opt.wiggle, m_rng);
    startSlide(p);
    for (const Oscillation &o : holdTremor(op, p.end(), p.end() + 3.0, m_rng))
        addOscillation(o);
    return p.duration();
}

void Bench::startSlide(const SlideProfile &profile)
{
    m_slide = profile;
    const double distanceMm = profile.distance() * 1e3;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    m_wobbleAxis = Vec3(u(m_rng), u(m_rng), 0.0).normalized();
    std::normal_distribution<double> n(0.0, m_opt.caliperSigmaMm);
    // A real caliper reads to 0.01 mm; an ideal one (σ = 0, noise-free runs) is exact.
    m_lastCaliperMm = m_opt.caliperSigmaMm > 0.0
                          ? std::round((distanceMm + n(m_rng)) * 100.0) / 100.0
                          : distanceMm;
}

void Bench::addOscillation(const Oscillation &o)
{
    // Forget the ones that are over, so a long-running virtual device does not accumulate them.
    m_oscillations.erase(
        std::remove_if(m_oscillations.begin(), m_oscillations.end(),
                       [&](const Oscillation &x) { return x.end < m_nextNominal; }),
        m_oscillations.end());
    m_oscillations.push_back(o);
}

bool Bench::moving() const
{
    return m_slide && m_nextNominal >= m_slide->begin() && m_nextNominal <= m_slide->end();
}

Mat3 Bench::wobble(double t) const
{
    if (!m_slide || m_opt.wobbleDeg <= 0.0 || t <= m_slide->begin() ||
        t >= m_slide->begin() + m_slide->duration())
        return Mat3::Identity();
    const double s = (t - m_slide->begin()) / m_slide->duration();
    const double envelope = std::sin(kPi * s) * std::sin(kPi * s);
    const double angle = m_opt.wobbleDeg * kDegToRad * envelope * std::sin(6.0 * kPi * s);
    return rotationFromVector(m_wobbleAxis * angle);
}

Vec3 Bench::specificForce(double t) const
{
    double a = m_slide ? m_slide->accel(t) : 0.0;
    for (const Oscillation &o : m_oscillations)
        a += o.accel(t);
    const Mat3 R = wobble(t) * m_trueR;
    return R.transpose() * Vec3(a, 0.0, m_opt.gravity);
}

void Bench::generate(double untilTime, SampleSeries &out)
{
    std::normal_distribution<double> jitter(0.0, m_opt.jitter);
    const double period = 1.0 / m_opt.rateHz;
    while (m_nextNominal <= untilTime) {
        double t = m_nextNominal + (m_opt.jitter > 0.0 && m_index > 0 ? jitter(m_rng) : 0.0);
        if (!out.empty() && t <= out.t.back())
            t = out.t.back() + 1e-9;
        const double c = m_opt.temperature.at(t);
        const Vec3 e = m_sensor.raw(specificForce(t), c);
        if (m_sensor.truth().thermal.reportsTemperature)
            out.push(t, e, m_sensor.reportedTemperature(c));
        else
            out.push(t, e);
        ++m_index;
        m_nextNominal = m_opt.startTime + static_cast<double>(m_index) * period;
    }
}

} // namespace accelcal::sim
