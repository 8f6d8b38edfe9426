#pragma once
/// \file motion.h
/// A hand-pushed slide along the rail: acceleration a(t) (m/s², along rail +x), built so that
/// velocity returns exactly to zero and the displacement is known in closed form (no
/// integration error in the truth). Two shapes:
///  - Bumps: C∞ bumps b(x) = exp(−1/(1−x²)), a(t) = Σ_k a_k·b((t − c_k)/h_k) with
///    Σ a_k h_k I = 0 and d = −Σ a_k h_k I c_k (I = ∫b); a push/brake pair perturbed by small
///    zero-net "hand" wiggles. Exact under the trapezoid rule to ~1e-9: for tests of the algebra.
///  - MinJerk: the minimum-jerk position x = d·s(w(u)), s(w) = 10w³ − 15w⁴ + 6w⁵, u = (t−t0)/T,
///    with a time warp w(u) = u + ε·sin(2πku)/(2πk) that makes the speed ripple by ±ε (a hand
///    does not push evenly); a = d/T²·(s''(w)·w'² + s'(w)·w''). How people move a hand-held
///    object from rest to rest (Flash & Hogan 1985).
/// Oscillations (bearing vibration, a bump at the stop, hand tremor) are added as position
/// perturbations p(t) = A·sin²(πv)·sin(2πf·t + φ), v = (t − t_a)/(t_b − t_a), which start and end
/// at rest, so they change neither the displacement nor the final velocity.

#include <cstdint>
#include <random>
#include <vector>

namespace accelcal {

/// A zero-net position oscillation over [begin, end] (device time, s).
struct Oscillation
{
    double amplitudeM = 0.0; ///< position amplitude A, m
    double freqHz = 0.0;
    double phase = 0.0; ///< rad
    double begin = 0.0, end = 0.0;
    double accel(double t) const; ///< its second derivative, m/s²
};

class SlideProfile
{
public:
    /// Bumps: a slide of `distance` metres over `duration` seconds starting at device time `t0`.
    /// `wiggle` is the relative size of the hand-push imperfections (0 = a perfect profile).
    SlideProfile(double distance, double duration, double t0, double wiggle, std::mt19937_64 &rng);
    /// MinJerk: speed ripple ±`ripple` (0 ≤ ripple < 1) with `cycles` whole cycles over the slide.
    static SlideProfile minimumJerk(double distance, double duration, double t0, double ripple,
                                    int cycles);

    /// Adds a zero-net oscillation (it may extend past the slide: a bump at the stop).
    void addOscillation(const Oscillation &o);

    double accel(double t) const; ///< m/s² along the rail
    double begin() const { return m_t0; }
    /// End of all motion, oscillations included.
    double end() const;
    double distance() const { return m_distance; }
    double duration() const { return m_duration; }
    double peakAccel() const;

    /// ∫_{-1}^{1} exp(−1/(1−x²)) dx.
    static double bumpIntegral();

private:
    SlideProfile() = default;
    double mainAccel(double t) const;

    struct Lobe
    {
        double amp, centre, halfWidth;
    };
    bool m_minJerk = false;
    std::vector<Lobe> m_lobes;
    std::vector<Oscillation> m_osc;
    double m_t0 = 0.0, m_duration = 1.0, m_distance = 0.0;
    double m_ripple = 0.0;
    int m_cycles = 1;
};

} // namespace accelcal
