#include "core/sim/motion.h"

#include <algorithm>
#include <cmath>

namespace accelcal::sim {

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

double SlideProfile::accel(double t) const
{
    double a = 0.0;
    for (const Lobe &l : m_lobes)
        a += l.amp * bump((t - l.centre) / l.halfWidth);
    return a;
}

double SlideProfile::peakAccel() const
{
    double peak = 0.0;
    for (int i = 0; i <= 400; ++i)
        peak = std::max(peak, std::abs(accel(m_t0 + m_duration * i / 400.0)));
    return peak;
}

} // namespace accelcal::sim
