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

SessionSimulator::SessionSimulator(const SessionSimOptions &opt, std::uint64_t seed)
    : m_opt(opt), m_opRng(seed * 6700417 + 11) // the operator's draws have their own stream, so
                                               // that the sensor and bench draw the same
                                               // numbers whichever operator performs the trials
{
    m_s.truth = randomTruth(opt.truth, seed);
    m_bench = std::make_unique<Bench>(VirtualSensor(m_s.truth, seed * 7919 + 1), opt.bench,
                                      seed * 104729 + 3);
    m_s.info.sensorId = opt.sensorId;
    m_s.info.units = "counts";
    m_s.info.nominalScale = opt.truth.unitsPerG;
    m_s.info.part = opt.truth.part;
    m_s.info.gravity = opt.bench.gravity;
    m_s.info.temperatureC = opt.bench.temperature.at(opt.bench.startTime);
    m_t = opt.bench.startTime;
}

SessionSimulator::~SessionSimulator() = default;

void SessionSimulator::perform(const PlannedTrial &p)
{
    Bench &bench = *m_bench;
    const SessionSimOptions &opt = m_opt;
    SimulatedSession &s = m_s;
    double &t = m_t;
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
            const PerformedSlide ps = performSlide(opt.op, p.distanceMm, p.durationS, bench.now(),
                                                   opt.restBeforeS, opt.bench.wiggle, m_opRng);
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
                 holdTremor(opt.op, bench.now(), bench.now() + p.durationS, m_opRng))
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

SimulatedSession SessionSimulator::finish()
{
    // A little rest after the last trial so its window ends before the recording does.
    m_bench->generate(m_t + 0.5, m_s.samples);
    return std::move(m_s);
}

SimulatedSession simulateSession(const std::vector<PlannedTrial> &plan,
                                 const SessionSimOptions &opt, std::uint64_t seed)
{
    SessionSimulator sim(opt, seed);
    for (const PlannedTrial &p : plan)
        sim.perform(p);
    return sim.finish();
}

} // namespace accelcal::sim
