#include "core/sim/session_sim.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace accelcal::sim {

SessionSimOptions noiseFreeOptions()
{
    SessionSimOptions o;
    o.truth.noise = 0.0;
    o.truth.quantum = 0.0;
    o.truth.tempQuantumC = 0.0;
    o.bench.jitter = 0.0;
    o.bench.placementErrorDeg = 0.0;
    o.bench.wobbleDeg = 0.0;
    o.bench.caliperSigmaMm = 0.0;
    o.bench.wiggle = 0.0;
    o.op = OperatorKind::Plan;
    return o;
}

SimulatedSession simulateSession(const std::vector<PlannedTrial> &plan,
                                 const SessionSimOptions &opt, std::uint64_t seed)
{
    SimulatedSession s;
    s.truth = randomTruth(opt.truth, seed);
    Bench bench(VirtualSensor(s.truth, seed * 7919 + 1), opt.bench, seed * 104729 + 3);
    s.info.sensorId = opt.sensorId;
    s.info.units = "counts";
    s.info.nominalScale = opt.truth.unitsPerG;
    s.info.part = opt.truth.part;
    s.info.gravity = opt.bench.gravity;
    s.info.temperatureC = opt.bench.temperature.at(opt.bench.startTime);
    s.samples.reserve(
        static_cast<std::size_t>(static_cast<double>(plan.size()) * 8.0 * opt.bench.rateHz));

    // The operator's draws have their own stream, so that the sensor and bench draw the same
    // numbers whichever operator performs the plan.
    std::mt19937_64 opRng(seed * 6700417 + 11);
    double t = opt.bench.startTime;
    for (const PlannedTrial &p : plan) {
        bench.setPose(p.placement.R);
        t += opt.handlingS;
        bench.generate(t, s.samples);
        const int repeats = p.kind == TrialKind::Slide ? std::max(1, opt.slidesPerMount) : 1;
        for (int rep = 0; rep < repeats; ++rep) {
            Trial trial;
            trial.id = rep == 0 ? p.id : p.id + "-" + std::to_string(rep + 1);
            trial.mount = p.id;
            trial.kind = p.kind;
            trial.placement = p.placement;
            trial.tBegin = std::ceil(bench.now() * 1000.0) / 1000.0;
            if (p.kind == TrialKind::Slide) {
                const PerformedSlide ps =
                    performSlide(opt.op, p.distanceMm, p.durationS, bench.now(), opt.restBeforeS,
                                 opt.bench.wiggle, opRng);
                for (const Oscillation &o : ps.restTremor)
                    bench.addOscillation(o);
                t += ps.restBeforeS;
                bench.generate(t, s.samples);
                bench.startSlide(ps.profile);
                s.trueDistanceMm.push_back(ps.profile.distance() * 1e3);
                s.trueMotion.emplace_back(ps.profile.begin(), ps.profile.end());
                t += ps.profile.duration();
                bench.generate(t, s.samples);
                t += opt.op == OperatorKind::Plan ? opt.restAfterS : ps.restAfterS;
                bench.generate(t, s.samples);
                trial.distanceMm = bench.lastCaliperMm();
            } else {
                for (const Oscillation &o :
                     holdTremor(opt.op, bench.now(), bench.now() + p.durationS, opRng))
                    bench.addOscillation(o);
                s.trueDistanceMm.push_back(0.0);
                s.trueMotion.emplace_back(bench.now(), bench.now());
                t += p.durationS;
                bench.generate(t, s.samples);
            }
            // Windows on whole milliseconds, inside the samples of this pose (jitter-proof); the
            // next slide on the mount starts a millisecond later, so windows never overlap.
            trial.tEnd = std::floor(s.samples.t.back() * 1000.0) / 1000.0;
            s.info.trials.push_back(trial);
            s.trueR.push_back(bench.truePose());
        }
    }
    // A little rest after the last trial so its window ends before the recording does.
    bench.generate(t + 0.5, s.samples);
    return s;
}

} // namespace accelcal::sim
