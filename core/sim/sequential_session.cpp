#include "core/sim/sequential_session.h"

#include "core/base/strformat.h"

#include <cmath>

namespace accelcal::sim {

BenchTimeline operatorTimeline(OperatorKind kind)
{
    BenchTimeline t; // gentle
    switch (kind) {
    case OperatorKind::Gentle:
        break;
    case OperatorKind::Brisk:
        t.remountS = 12.0;
        t.caliperEntryS = 5.0;
        t.slideWindowS = 4.0;
        break;
    case OperatorKind::Rough:
        t.remountS = 25.0;
        t.caliperEntryS = 10.0;
        break;
    case OperatorKind::Plan:
        t.remountS = 15.0;
        t.caliperEntryS = 6.0;
        break;
    }
    return t;
}

double benchTimeS(const SessionInfo &info, OperatorKind kind)
{
    const BenchTimeline t = operatorTimeline(kind);
    double s = 0.0;
    std::string mount;
    for (const Trial &trial : info.trials) {
        if (trial.mount.empty() || trial.mount != mount)
            s += t.remountS;
        mount = trial.mount;
        s += trial.tEnd - trial.tBegin;
        if (trial.kind == TrialKind::Slide)
            s += t.caliperEntryS;
    }
    return s;
}

SequentialOutcome runSequentialSession(const SequentialOptions &opt, std::uint64_t seed,
                                       const StepObserver &observe)
{
    SessionSimulator sim(opt.sim, seed);
    SequentialOutcome out;
    SessionTarget target = opt.target;
    target.timeline = operatorTimeline(opt.sim.op);
    const std::vector<PlannedTrial> candidates = sequentialCandidates();
    int n = 0;
    for (;;) {
        const SimulatedSession &s = sim.session();
        out.fit = s.info.trials.empty()
                      ? SessionFitOutcome{}
                      : runSessionFit(s.info, s.samples, "simulated session", opt.request);
        out.progress = assessSession(out.fit, s.info, s.samples, target, candidates);
        SequentialStep step;
        step.trials = static_cast<int>(s.info.trials.size());
        step.uMg = out.progress.uMg;
        step.expectedUMg = out.progress.ranked.empty()
                               ? std::numeric_limits<double>::infinity()
                               : out.progress.ranked.front().uMps2 / (1e-3 * s.info.gravity);
        step.benchS = benchTimeS(s.info, opt.sim.op);
        step.state = out.progress.state;
        out.steps.push_back(step);
        out.benchS = step.benchS;
        if (observe && !observe(s, out.fit, out.progress))
            break;
        const SessionState st = out.progress.state;
        if (st == SessionState::Reached || st == SessionState::Unreachable)
            break;
        if (n >= target.maxTrials)
            break;
        // Inconsistent: carry on with the candidate that adds most information.
        PlannedTrial next;
        if (!out.progress.ranked.empty()) {
            next = out.progress.ranked.front().trial;
        } else {
            const auto gain = rankNextPlacements(out.fit.fit, candidates, s.info.gravity,
                                                 s.samples.size() > 1 ? meanSampleRateHz(s.samples)
                                                                      : opt.sim.bench.rateHz);
            next = gain.front().trial;
        }
        next.id = strformat("q%02d", ++n);
        sim.perform(next);
    }
    out.session = sim.session();
    return out;
}

} // namespace accelcal::sim
