#include "core/sim/operator.h"

#include "core/model/constants.h"

#include <cmath>

namespace accelcal::sim {

namespace {

double uniform(std::mt19937_64 &rng, double lo, double hi)
{
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A zero-net oscillation over [t0, t1] whose acceleration amplitude is `accelMps2`.
Oscillation oscillation(std::mt19937_64 &rng, double t0, double t1, double fLo, double fHi,
                        double aLo, double aHi)
{
    Oscillation o;
    o.freqHz = uniform(rng, fLo, fHi);
    const double w = 2.0 * kPi * o.freqHz;
    o.amplitudeM = uniform(rng, aLo, aHi) / (w * w);
    o.phase = uniform(rng, 0.0, 2.0 * kPi);
    o.begin = t0;
    o.end = t1;
    return o;
}

} // namespace

namespace {

/// What each operator does with a slide: its lengths, durations, rests and speed ripple.
struct Ranges
{
    double mmLo = 50.0, mmHi = 300.0, sLo = 0.8, sHi = 3.0, restLo = 0.6, restHi = 3.0,
           rippleHi = 0.15;
};

Ranges rangesOf(OperatorKind kind)
{
    Ranges r;
    if (kind == OperatorKind::Brisk) {
        r.mmLo = 80.0;
        r.mmHi = 200.0;
        r.sLo = 0.4;
        r.sHi = 0.8;
        r.restLo = 1.0;
        r.restHi = 2.0;
        r.rippleHi = 0.1;
    } else if (kind == OperatorKind::Rough) {
        r.sHi = 2.5;
        r.rippleHi = 0.3;
    }
    return r;
}

/// The hand's push: minimum jerk with speed ripple; the rough operator adds bearing vibration and
/// a knock at the stop, whose length is returned in `knockS`.
SlideProfile handPush(OperatorKind kind, const Ranges &r, double mm, double s, double t0,
                      std::mt19937_64 &rng, double &knockS)
{
    const double ripple = uniform(rng, 0.0, r.rippleHi);
    const int cycles = 1 + static_cast<int>(uniform(rng, 0.0, 3.0));
    SlideProfile p = SlideProfile::minimumJerk(mm * 1e-3, s, t0, ripple, cycles);
    knockS = 0.0;
    if (kind == OperatorKind::Rough) {
        p.addOscillation(oscillation(rng, t0, t0 + s, 15.0, 45.0, 0.05, 0.3));
        knockS = uniform(rng, 0.15, 0.3);
        p.addOscillation(oscillation(rng, t0 + s, t0 + s + knockS, 6.0, 12.0, 0.3, 1.0));
    }
    return p;
}

} // namespace

PerformedSlide performSlide(OperatorKind kind, double plannedMm, double plannedS, double trialStart,
                            double defaultRestS, double wiggle, std::mt19937_64 &rng)
{
    if (kind == OperatorKind::Plan) {
        const double t0 = trialStart + defaultRestS;
        return {defaultRestS,
                defaultRestS,
                SlideProfile(plannedMm * 1e-3, plannedS, t0, wiggle, rng),
                {}};
    }
    const Ranges r = rangesOf(kind);
    const double mm = uniform(rng, r.mmLo, r.mmHi);
    const double s = uniform(rng, r.sLo, r.sHi);
    const double restBefore = uniform(rng, r.restLo, r.restHi);
    const double restAfter = uniform(rng, r.restLo, r.restHi);
    const double t0 = trialStart + restBefore;
    double knock = 0.0;
    PerformedSlide p{restBefore, restAfter, handPush(kind, r, mm, s, t0, rng, knock), {}};
    if (kind == OperatorKind::Rough) {
        p.restTremor.push_back(oscillation(rng, trialStart, t0, 8.0, 12.0, 0.0, 0.03));
        p.restTremor.push_back(
            oscillation(rng, t0 + s + knock, t0 + s + restAfter, 8.0, 12.0, 0.0, 0.03));
    }
    return p;
}

SlideProfile liveSlide(OperatorKind kind, double distanceMm, double plannedS, double t0,
                       double wiggle, std::mt19937_64 &rng)
{
    if (kind == OperatorKind::Plan)
        return SlideProfile(distanceMm * 1e-3, plannedS, t0, wiggle, rng);
    const Ranges r = rangesOf(kind);
    double knock = 0.0;
    return handPush(kind, r, distanceMm, uniform(rng, r.sLo, r.sHi), t0, rng, knock);
}

std::vector<Oscillation> holdTremor(OperatorKind kind, double t0, double t1, std::mt19937_64 &rng)
{
    if (kind != OperatorKind::Rough)
        return {};
    return {oscillation(rng, t0, t1, 8.0, 12.0, 0.0, 0.03)};
}

bool operatorByName(const std::string &name, OperatorKind &out)
{
    for (OperatorKind k :
         {OperatorKind::Gentle, OperatorKind::Brisk, OperatorKind::Rough, OperatorKind::Plan})
        if (operatorName(k) == name) {
            out = k;
            return true;
        }
    return false;
}

std::string operatorName(OperatorKind kind)
{
    switch (kind) {
    case OperatorKind::Plan:
        return "plan";
    case OperatorKind::Gentle:
        return "gentle";
    case OperatorKind::Brisk:
        return "brisk";
    case OperatorKind::Rough:
        return "rough";
    }
    return {};
}

std::string operatorNames()
{
    return "gentle|brisk|rough|plan";
}

} // namespace accelcal::sim
