#pragma once
/// \file operator.h
/// How a person performs the trials on the rail: the simulator's operator model. Each trial
/// draws its own slide length, duration, speed ripple, rests and disturbances, so that a
/// calibration is tested against the spread of real hand slides rather than one ideal push.
///  - gentle: what the wizard asks for ("slide smoothly"): minimum-jerk slides of 50–300 mm in
///    0.8–3 s with up to ±15 % speed ripple, no vibration, rests of 0.6–3 s.
///  - brisk: short, fast pushes: 80–200 mm in 0.4–0.8 s, rests of 1–2 s.
///  - rough: a worn carriage and an impatient hand: bearing vibration (15–45 Hz, 0.05–0.3 m/s²)
///    during the slide, a knock at the end stop (6–12 Hz, 0.3–1 m/s², 0.15–0.3 s), hand tremor in
///    the rests (8–12 Hz, ≤ 0.03 m/s²), uneven rests of 0.6–3 s and ripple up to ±30 %.
///  - plan: the plan's own distance and duration with the bump profile (motion.h) and fixed
///    rests: exactly integrable, for tests of the algebra.
/// Physical displacement stays exact: every disturbance is a zero-net position oscillation.

#include "core/model/motion.h"

#include <random>
#include <string>
#include <vector>

namespace accelcal::sim {

enum class OperatorKind { Plan, Gentle, Brisk, Rough };

/// One slide trial as performed.
struct PerformedSlide
{
    double restBeforeS = 2.0, restAfterS = 2.0;
    SlideProfile profile;                ///< starts at the time given to performSlide
    std::vector<Oscillation> restTremor; ///< along the rail, in the rests
};

/// Draws how the operator performs a slide planned as `plannedMm` over `plannedS`, starting the
/// motion at device time `t0` (after restBeforeS of rest: t0 = trial start + restBeforeS).
/// For Plan, `defaultRestS` is used for both rests and `wiggle` for the bump profile.
PerformedSlide performSlide(OperatorKind kind, double plannedMm, double plannedS, double trialStart,
                            double defaultRestS, double wiggle, std::mt19937_64 &rng);

/// A slide performed live (the simulated sources of the GUI and `accelcal sim-device`): the rail's
/// stops fix the distance, `distanceMm`; the operator's hand gives the profile, starting at device
/// time `t0`. Plan: the bump profile over `plannedS` with `wiggle`; the others draw duration,
/// ripple (and for rough, vibration and the knock at the stop) as performSlide does, ignoring
/// `plannedS`: a person pushes at their own pace whatever the wizard suggests.
SlideProfile liveSlide(OperatorKind kind, double distanceMm, double plannedS, double t0,
                       double wiggle, std::mt19937_64 &rng);

/// Hand tremor along the rail during a static hold of [t0, t1] (rough operator only).
std::vector<Oscillation> holdTremor(OperatorKind kind, double t0, double t1, std::mt19937_64 &rng);

bool operatorByName(const std::string &name, OperatorKind &out);
std::string operatorName(OperatorKind kind);
/// "gentle|brisk|rough|plan"
std::string operatorNames();

} // namespace accelcal::sim
