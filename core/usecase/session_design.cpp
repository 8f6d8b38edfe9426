#include "core/usecase/session_design.h"

#include "core/base/strformat.h"
#include "core/calib/expanded_uncertainty.h"
#include "core/parts/parts.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Mounts' worth of degrees of freedom of the fixture precision below which its estimate is too
/// rough to call a target unreachable (a 2σ band of about ±45 % of σ_p at 10).
constexpr double kMinFixtureDof = 20.0;
/// byGain(): how close to the best gain a cheaper candidate may be to go first.
constexpr double kNearBestGain = 0.95;
/// A linear fit is ranked by predicted U when its model floor is below this share of the target.
constexpr double kLinearFloorShare = 0.8;

std::string minutes(double s)
{
    if (s < 90.0)
        return strformat("%.0f s", s);
    return strformat("%.0f min", s / 60.0);
}

double worstAt1gMps2(const ExpandedUncertainty &u)
{
    return std::max({u.oneG.axis[0].worstMps2, u.oneG.axis[1].worstMps2, u.oneG.axis[2].worstMps2});
}

/// The fixture's share of u_c² on the worst axis at 1 g (0 when not split by source).
double fixtureShare(const ExpandedUncertainty &u)
{
    int worst = 0;
    for (int r = 1; r < 3; ++r)
        if (u.oneG.axis[r].worstMps2 > u.oneG.axis[worst].worstMps2)
            worst = r;
    return u.budgetSplit ? u.oneG.axis[worst].share(UncertaintySource::Fixture) : 0.0;
}

std::string what(const PlannedTrial &t)
{
    return (t.kind == TrialKind::Slide ? "slide, " : "static hold, ") + t.instruction.english();
}

/// Ranked by information gain, uMps2 = +inf; of the candidates within kNearBestGain of the best
/// gain, the one with the most gain per second of bench time goes first. Not by gain per second
/// alone: a hold is the cheaper trial and adds information too, but holds alone leave the model
/// the session needs undetermined, which the gain of a single trial does not see (a session
/// ranked so took 84 holds to 17 mg).
std::vector<PredictedPlacement> byGain(const FitResult &f,
                                       const std::vector<PlannedTrial> &candidates, double g,
                                       double rate, const BenchTimeline &bt)
{
    std::vector<PredictedPlacement> out;
    for (const RankedPlacement &r : rankNextPlacements(f, candidates, g, rate))
        out.push_back({r.trial, kInf, r.gain});
    if (out.empty())
        return out;
    std::size_t pick = 0;
    for (std::size_t i = 1; i < out.size() && out[i].gain >= kNearBestGain * out[0].gain; ++i)
        if (out[i].gain / benchCostS(out[i].trial, bt) >
            out[pick].gain / benchCostS(out[pick].trial, bt))
            pick = i;
    std::rotate(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(pick),
                out.begin() + static_cast<std::ptrdiff_t>(pick) + 1);
    return out;
}

} // namespace

double benchCostS(const PlannedTrial &t, const BenchTimeline &timeline)
{
    return timeline.remountS + (t.kind == TrialKind::Slide
                                    ? timeline.slideWindowS + timeline.caliperEntryS
                                    : timeline.holdWindowS);
}

double zeroGToleranceMg(const std::string &part)
{
    const PartDatasheet *p = part.empty() ? nullptr : findPart(part);
    return p ? 1e3 * p->offsetTolG.minCoeff() : 0.0;
}

double defaultTargetUMg(const std::string &part)
{
    const double tol = zeroGToleranceMg(part);
    return tol > 0.0 ? 0.1 * tol : 5.0;
}

std::vector<PlannedTrial> sequentialCandidates()
{
    std::vector<PlannedTrial> c = candidatePlacements();
    for (const PlannedTrial &t : facesPlan())
        c.push_back(t);
    for (const PlannedTrial &t : recommendedPlan())
        if (t.kind == TrialKind::Static)
            c.push_back(t);
    return c;
}

std::string stateKey(SessionState s)
{
    switch (s) {
    case SessionState::Undetermined:
        return "undetermined";
    case SessionState::Inconsistent:
        return "inconsistent";
    case SessionState::Continue:
        return "continue";
    case SessionState::Reached:
        return "reached";
    case SessionState::Unreachable:
        return "unreachable";
    }
    return "undetermined";
}

SessionProgress assessSession(const SessionFitOutcome &o, const SessionInfo &info,
                              const SampleSeries &samples, const SessionTarget &target,
                              const std::vector<PlannedTrial> &candidatesIn)
{
    const std::vector<PlannedTrial> candidates =
        candidatesIn.empty() ? sequentialCandidates() : candidatesIn;
    const FitResult &f = o.fit;
    SessionProgress p;
    p.targetUMg = target.targetUMg > 0.0 ? target.targetUMg : defaultTargetUMg(info.part);
    p.trials = static_cast<int>(info.trials.size());
    p.recordedS = samples.size() > 1 ? samples.t.back() - samples.t.front() : 0.0;
    p.fixturePrecisionDeg = f.fixturePrecisionDeg;
    const double g = info.gravity > 0.0 ? info.gravity : kStandardGravity;
    const double mg = 1e-3 * g;
    const double rate = samples.size() > 1 ? meanSampleRateHz(samples) : 100.0;
    const std::string after = strformat("after %d trial%s (%s recorded)", p.trials,
                                        p.trials == 1 ? "" : "s", minutes(p.recordedS).c_str());

    const bool haveU = f.determined && o.uncertainty && o.uncertainty->valid;
    if (!haveU) {
        p.state = SessionState::Undetermined;
        p.ranked = byGain(f, candidates, g, rate, target.timeline);
        p.summary = strformat("not determined yet %s: next, the trial that adds most "
                              "information: %s",
                              after.c_str(),
                              p.ranked.empty() ? "none" : what(p.ranked.front().trial).c_str());
        return p;
    }
    p.uMg = worstAt1gMps2(*o.uncertainty) / mg;
    const int left = std::max(0, target.maxTrials - p.trials);
    if (f.inconsistencies.empty() && !f.converged && left > 0) {
        // The variance components' fixed point did not settle on these few trials: more data
        // usually settles it, so carry on with the trial that adds most information.
        p.state = SessionState::Continue;
        p.ranked = byGain(f, candidates, g, rate, target.timeline);
        p.summary =
            strformat("U = %.2g mg %s, target %.3g mg; the fit did not converge on "
                      "these trials: next, the trial that adds most information: %s",
                      p.uMg, after.c_str(), p.targetUMg, what(p.ranked.front().trial).c_str());
        return p;
    }
    if (!f.converged || !f.inconsistencies.empty()) {
        p.state = SessionState::Inconsistent;
        p.advice = f.advice.empty() ? f.whyNotExportable() : f.adviceText();
        p.summary = strformat("the session is not consistent %s: no target can be judged until "
                              "it is (%s)",
                              after.c_str(), p.advice.c_str());
        return p;
    }
    const bool trusted = !f.fixturePrecisionEstimated || f.fixturePrecisionDof >= kMinFixtureDof;
    if (p.uMg <= p.targetUMg && trusted) {
        p.state = SessionState::Reached;
        p.summary = strformat("target reached: U = %.2g mg %s (target %.3g mg)", p.uMg,
                              after.c_str(), p.targetUMg);
        return p;
    }

    // Below the target on too few mounts: why the session goes on.
    const std::string heldBack =
        p.uMg <= p.targetUMg
            ? strformat("; U is below the target, but the fixture precision it rests on has %.0f "
                        "degrees of freedom, fewer than the %.0f a stop needs (more mounts)",
                        f.fixturePrecisionDof, kMinFixtureDof)
            : std::string();
    const UncertaintyPredictor predictor(f);
    p.modelFloorMg = predictor.valid() ? predictor.modelFloorMps2() / mg : 0.0;
    // The predictor's own U with nothing added differs from the stated one by the direction
    // sampling: its predictions are put on the stated U's scale.
    const double scale = predictor.valid() && predictor.currentMps2() > 0.0
                             ? p.uMg * mg / predictor.currentMps2()
                             : 1.0;
    // A linear fit whose quadratic terms the trials do not yet determine: its model floor (the
    // left-out quadratic terms, about 5 mg for an MPU-6050) falls once they are. When that floor
    // is near or above the target, the next trial is the one that adds most information (and
    // only the budget makes the target unreachable); below it, the linear model can reach the
    // target, and the trials are ranked by the U predicted after them like any other.
    const bool richerModel = f.variant == ModelVariant::Linear && !f.undetermined.empty();
    if (richerModel && left > 0 &&
        (!predictor.valid() || p.modelFloorMg >= kLinearFloorShare * p.targetUMg)) {
        p.state = SessionState::Continue;
        p.ranked = byGain(f, candidates, g, rate, target.timeline);
        p.summary =
            strformat("U = %.2g mg %s, target %.3g mg; the linear model leaves the "
                      "quadratic terms out: next, the trial that adds most information: "
                      "%s",
                      p.uMg, after.c_str(), p.targetUMg, what(p.ranked.front().trial).c_str()) +
            heldBack;
        return p;
    }
    // The floor: the rest of the budget spent on the recommended plan's mix (a new mount each).
    if (predictor.valid()) {
        const std::vector<PlannedTrial> plan = recommendedPlan();
        Eigen::MatrixXd mix = Eigen::MatrixXd::Zero(30, 30);
        const double noise = f.noiseG > 0.0 ? f.noiseG : 3e-4;
        const double sp = f.fixturePrecisionDeg > 0.0 ? f.fixturePrecisionDeg : 0.1;
        for (const PlannedTrial &t : plan)
            mix += predictedInformation(t, noise, sp, g, rate);
        mix *= static_cast<double>(left) / static_cast<double>(plan.size());
        p.floorMg = std::min(p.uMg, scale * predictor.worstMps2(mix, left) / mg);
    }
    if (left == 0 || (trusted && !richerModel && p.floorMg > p.targetUMg)) {
        p.state = SessionState::Unreachable;
        const double share = fixtureShare(*o.uncertainty);
        const double floor = left == 0 ? p.uMg : p.floorMg;
        const double t2 = p.targetUMg * p.targetUMg, u2 = floor * floor;
        const double rest2 = (1.0 - share) * u2;
        if (p.modelFloorMg >= p.targetUMg)
            p.advice = strformat("the model's own error is %.2g mg (k = 2) whatever the trials: "
                                 "a quadratic model (slides on the wedge and fast slides, plan "
                                 "'dynamic') or a part with less nonlinearity would lower it",
                                 p.modelFloorMg);
        else if (share > 0.0 && rest2 < t2)
            p.advice = strformat(
                "the fixture's placement error is %.0f %% of u_c²: a fixture that places to "
                "%.2g° (now %.2g°) would reach %.3g mg in the same trials",
                100.0 * share, f.fixturePrecisionDeg * std::sqrt((t2 - rest2) / (share * u2)),
                f.fixturePrecisionDeg, p.targetUMg);
        else
            p.advice = strformat("the fixture is %.0f %% of u_c²: a better fixture alone does "
                                 "not reach it; a quieter sensor, longer rests or more trials "
                                 "than %d would",
                                 100.0 * share, target.maxTrials);
        p.summary = strformat(
            "target %.3g mg cannot be reached with this fixture: U = %.2g mg %s, and within %d "
            "trials U cannot fall below %.2g mg with a %.2g° fixture; %s",
            p.targetUMg, p.uMg, after.c_str(), target.maxTrials, floor, f.fixturePrecisionDeg,
            p.advice.c_str());
        return p;
    }
    p.state = SessionState::Continue;
    p.ranked = rankByPredictedU(f, predictor, candidates, g, rate);
    const double now2 = (p.uMg * mg) * (p.uMg * mg);
    for (PredictedPlacement &r : p.ranked)
        r.uMps2 *= scale;
    std::stable_sort(p.ranked.begin(), p.ranked.end(),
                     [&](const PredictedPlacement &x, const PredictedPlacement &y) {
                         return (now2 - x.uMps2 * x.uMps2) / benchCostS(x.trial, target.timeline) >
                                (now2 - y.uMps2 * y.uMps2) / benchCostS(y.trial, target.timeline);
                     });
    const PredictedPlacement &best = p.ranked.front();
    p.summary =
        strformat("U = %.2g mg %s, target %.3g mg: next %s (U expected %.2g mg after it)", p.uMg,
                  after.c_str(), p.targetUMg, what(best.trial).c_str(), best.uMps2 / mg);
    p.summary += heldBack;
    return p;
}

} // namespace accelcal
