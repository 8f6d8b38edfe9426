#pragma once
/// \file motion.h
/// A hand-pushed slide along the rail: acceleration a(t) (m/s², along rail +x) built from
/// C∞ bumps b(x) = exp(−1/(1−x²)) so that velocity returns exactly to zero and the displacement
/// is known in closed form (no integration error in the truth):
///     a(t) = Σ_k a_k·b((t − c_k)/h_k),  Σ a_k h_k I = 0,  d = −Σ a_k h_k I c_k,
/// with I = ∫b. A main push/brake pair is perturbed by small zero-net "hand" wiggles.

#include <cstdint>
#include <random>
#include <vector>

namespace accelcal::sim {

class SlideProfile
{
public:
    /// A slide of `distance` metres over `duration` seconds starting at device time `t0`.
    /// `wiggle` is the relative size of the hand-push imperfections (0 = a perfect profile).
    SlideProfile(double distance, double duration, double t0, double wiggle, std::mt19937_64 &rng);

    double accel(double t) const; ///< m/s² along the rail
    double begin() const { return m_t0; }
    double end() const { return m_t0 + m_duration; }
    double distance() const { return m_distance; }
    double peakAccel() const;

    /// ∫_{-1}^{1} exp(−1/(1−x²)) dx.
    static double bumpIntegral();

private:
    struct Lobe
    {
        double amp, centre, halfWidth;
    };
    std::vector<Lobe> m_lobes;
    double m_t0, m_duration, m_distance;
};

} // namespace accelcal::sim
