#include "core/model/motion.h"

#include "core/model/constants.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

namespace {

double bump(double x)
{
    const double q = 1.0 - x * x;
    return q > 0.0 ? std::exp(-1.0 / q) : 0.0;
}

} // namespace

double SlideProfile::bumpIntegral()
{
    // The integrand is C∞ with compact support, so the trapezoid rule converges spectrally.
    static const double value = [] {
        constexpr int n = 20000;
        double s = 0.0;
        for (int i = 1; i < n; ++i)
            s += bump(-1.0 + 2.0 * i / n);
        return s * 2.0 / n;
    }();
    return value;
}

SlideProfile::SlideProfile(double distance, double duration, double t0, double wiggle,
                           std::mt19937_64 &rng)
    : m_t0(t0), m_duration(duration), m_distance(distance)
{
    const double I = bumpIntegral();
    const double h = 0.3 * duration;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // Hand wiggles: pairs of opposite lobes (zero net velocity), inside the motion window.
    double wiggleDisp = 0.0;
    const int pairs = wiggle > 0.0 ? 3 : 0;
    for (int k = 0; k < pairs; ++k) {
        const double hw = duration * (0.05 + 0.07 * u(rng));
        const double sep = hw * (0.6 + 0.8 * u(rng));
        const double c = t0 + hw + (duration - 2.0 * hw - sep) * u(rng);
        const double amp = wiggle * (u(rng) - 0.5) * 2.0 * distance / (duration * duration) * 8.0;
        m_lobes.push_back({amp, c, hw});
        m_lobes.push_back({-amp, c + sep, hw});
        wiggleDisp += amp * hw * I * sep; // −(a c + (−a)(c+sep))·h·I
    }
    // Main push and brake: a·h·I·(c2 − c1) = distance − wiggles.
    const double c1 = t0 + h, c2 = t0 + duration - h;
    const double amp = (distance - wiggleDisp) / (h * I * (c2 - c1));
    m_lobes.push_back({amp, c1, h});
    m_lobes.push_back({-amp, c2, h});
}

SlideProfile SlideProfile::minimumJerk(double distance, double duration, double t0, double ripple,
                                       int cycles)
{
    SlideProfile p;
    p.m_minJerk = true;
    p.m_t0 = t0;
    p.m_duration = duration;
    p.m_distance = distance;
    p.m_ripple = std::clamp(ripple, 0.0, 0.9);
    p.m_cycles = std::max(1, cycles);
    return p;
}

void SlideProfile::addOscillation(const Oscillation &o)
{
    m_osc.push_back(o);
}

double SlideProfile::end() const
{
    double e = m_t0 + m_duration;
    for (const Oscillation &o : m_osc)
        e = std::max(e, o.end);
    return e;
}

double Oscillation::accel(double t) const
{
    if (t <= begin || t >= end || amplitudeM == 0.0)
        return 0.0;
    const double len = end - begin;
    const double v = (t - begin) / len;
    const double w = 2.0 * kPi * freqHz;
    const double env = std::sin(kPi * v) * std::sin(kPi * v);
    const double env1 = kPi * std::sin(2.0 * kPi * v) / len;                     // d env / dt
    const double env2 = 2.0 * kPi * kPi * std::cos(2.0 * kPi * v) / (len * len); // d² env / dt²
    const double s = std::sin(w * t + phase), c = std::cos(w * t + phase);
    return amplitudeM * (env2 * s + 2.0 * env1 * w * c - env * w * w * s);
}

double SlideProfile::mainAccel(double t) const
{
    if (!m_minJerk) {
        double a = 0.0;
        for (const Lobe &l : m_lobes)
            a += l.amp * bump((t - l.centre) / l.halfWidth);
        return a;
    }
    const double u = (t - m_t0) / m_duration;
    if (u <= 0.0 || u >= 1.0)
        return 0.0;
    const double k = 2.0 * kPi * m_cycles;
    const double w = u + m_ripple * std::sin(k * u) / k;
    const double w1 = 1.0 + m_ripple * std::cos(k * u);
    const double w2 = -m_ripple * k * std::sin(k * u);
    const double s1 = 30.0 * w * w - 60.0 * w * w * w + 30.0 * w * w * w * w;
    const double s2 = 60.0 * w - 180.0 * w * w + 120.0 * w * w * w;
    return m_distance / (m_duration * m_duration) * (s2 * w1 * w1 + s1 * w2);
}

double SlideProfile::accel(double t) const
{
    double a = mainAccel(t);
    for (const Oscillation &o : m_osc)
        a += o.accel(t);
    return a;
}

double SlideProfile::peakAccel() const
{
    double peak = 0.0;
    const double b = begin(), e = end();
    for (int i = 0; i <= 2000; ++i)
        peak = std::max(peak, std::abs(accel(b + (e - b) * i / 2000.0)));
    return peak;
}

} // namespace accelcal
