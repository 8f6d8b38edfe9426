// A session that stops at a stated accuracy (core/usecase/session_design.h, core/sim/
// sequential_session.h): the U predicted after a trial, the stop rule, and target-driven sessions
// on the simulated bench judged against the simulator's truth.
#include "core/calib/expanded_uncertainty.h"
#include "core/calib/planner.h"
#include "core/sim/accuracy.h"
#include "core/sim/sensor_presets.h"
#include "core/sim/sequential_session.h"
#include "core/usecase/session_design.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_session_design {

using namespace accelcal;

/// The MPU-6050 preset, on the hand-built bench (0.3° placement error), performed by `op`.
sim::SessionSimOptions benchSession(const std::string &part = "mpu6050",
                                    sim::OperatorKind op = sim::OperatorKind::Gentle,
                                    double placementDeg = 0.3)
{
    sim::SessionSimOptions so;
    sim::SensorPreset preset;
    EXPECT_TRUE(sim::sensorPreset(part, preset)) << part;
    so.truth = sim::presetTruth(preset, so.bench.rateHz);
    so.bench = sim::handBuiltBench();
    so.bench.placementErrorDeg = placementDeg;
    so.op = op;
    return so;
}

double worstAt1gMg(const ExpandedUncertainty &u)
{
    return std::max(
               {u.oneG.axis[0].worstMps2, u.oneG.axis[1].worstMps2, u.oneG.axis[2].worstMps2}) /
           (1e-3 * u.gravity);
}

TEST(SessionDesign, APartsDefaultTargetIsATenthOfItsZeroGTolerance)
{
    EXPECT_DOUBLE_EQ(defaultTargetUMg("mpu6050"), 5.0); // ±50 mg (x, y)
    EXPECT_DOUBLE_EQ(zeroGToleranceMg("mpu6050"), 50.0);
    EXPECT_DOUBLE_EQ(defaultTargetUMg("adxl355"), 2.5); // ±25 mg
    EXPECT_DOUBLE_EQ(defaultTargetUMg("no-such-part"), 5.0);
    EXPECT_DOUBLE_EQ(zeroGToleranceMg(""), 0.0);
}

TEST(SessionDesign, TheCandidatesAreEverySlideAndHoldTheFixtureOffers)
{
    const std::vector<PlannedTrial> c = sequentialCandidates();
    const auto slides = std::count_if(
        c.begin(), c.end(), [](const PlannedTrial &t) { return t.kind == TrialKind::Slide; });
    EXPECT_EQ(slides, 72);                               // 24 faces, 48 on the wedge
    EXPECT_EQ(static_cast<long>(c.size()) - slides, 42); // 6 faces, 36 wedge holds
}

TEST(SessionDesign, ThePredictionWithNothingAddedIsTheFitsOwnU)
{
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const sim::SimulatedSession s =
            sim::simulateSession(recommendedPlan(), benchSession(), seed);
        const FitResult fit = fitSession(s.info, s.samples, {});
        ASSERT_TRUE(fit.exportable()) << fit.whyNotExportable();
        const double stated = worstAt1gMg(expandedUncertainty(fit, s.samples));
        const UncertaintyPredictor pred(fit);
        ASSERT_TRUE(pred.valid());
        const double mine = pred.currentMps2() / (1e-3 * fit.gravity);
        const double none = pred.worstMps2(Eigen::MatrixXd::Zero(30, 30), 0) / (1e-3 * fit.gravity);
        // 300 directions against the statement's 1000: the worst point differs a little.
        EXPECT_NEAR(mine, stated, 0.05 * stated) << "seed " << seed;
        EXPECT_DOUBLE_EQ(none, mine);
        EXPECT_LT(pred.modelFloorMps2(), pred.currentMps2());
    }
}

TEST(SessionDesign, DoublingTheInformationHalvesTheParameterVariance)
{
    // With the fixture precision given (k = 2 whatever the mounts), adding the fit's own
    // information F again halves the parameter part of u_c² at every point: U² − floor² halves
    // at the worst point (the worst point may move, so within a few %).
    const sim::SimulatedSession s = sim::simulateSession(recommendedPlan(), benchSession(), 4);
    FitOptions opt;
    opt.fixturePrecisionDeg = 0.3;
    const FitResult fit = fitSession(s.info, s.samples, opt);
    ASSERT_TRUE(fit.determined);
    const UncertaintyPredictor pred(fit);
    ASSERT_TRUE(pred.valid());
    const double u0 = pred.currentMps2(), m = pred.modelFloorMps2();
    const double u1 = pred.worstMps2(fit.information, fit.mounts);
    const double expected = std::sqrt(m * m + (u0 * u0 - m * m) / 2.0);
    EXPECT_NEAR(u1, expected, 0.04 * expected) << u0 << " " << m;
    // Much more information leaves the model floor.
    EXPECT_NEAR(pred.worstMps2(1e6 * fit.information, 1000), m, 0.02 * u0);
}

TEST(SessionDesign, ANewSessionProposesTheTrialThatAddsMostInformation)
{
    const SessionProgress p = assessSession({}, SessionInfo{}, SampleSeries{}, {});
    EXPECT_EQ(p.state, SessionState::Undetermined);
    ASSERT_FALSE(p.ranked.empty());
    EXPECT_FALSE(std::isfinite(p.ranked.front().uMps2));
    EXPECT_GT(p.ranked.front().gain, 0.0);
    EXPECT_DOUBLE_EQ(p.targetUMg, 5.0);
    EXPECT_NE(p.summary.find("not determined yet after 0 trials"), std::string::npos) << p.summary;
}

TEST(SessionDesign, AFullSessionWithALooseTargetHasReachedIt)
{
    const sim::SimulatedSession s = sim::simulateSession(recommendedPlan(), benchSession(), 5);
    const SessionFitOutcome o = runSessionFit(s.info, s.samples, "s", {});
    SessionTarget t;
    t.targetUMg = 10.0;
    const SessionProgress p = assessSession(o, s.info, s.samples, t);
    ASSERT_EQ(p.state, SessionState::Reached) << p.summary;
    EXPECT_NE(p.summary.find("target reached: U = "), std::string::npos) << p.summary;
    EXPECT_NE(p.summary.find("after 84 trials ("), std::string::npos) << p.summary;
    EXPECT_NE(p.summary.find(" recorded)"), std::string::npos) << p.summary;
    EXPECT_LE(p.uMg, 10.0);
}

TEST(SessionDesign, ATargetBelowWhatTheFixtureGivesIsUnreachableAndTheFloorIsNamed)
{
    // 84 trials at 0.3° give about 3 mg: 1 mg is out of reach with this fixture (within the
    // budget of 84 trials), and the floor and the fixture that would do are named. 60 trials of
    // the recommended plan: its 48 slides and 12 of its holds.
    const std::vector<PlannedTrial> plan = recommendedPlan();
    const std::vector<PlannedTrial> half(plan.begin(), plan.begin() + 60);
    const sim::SimulatedSession s = sim::simulateSession(half, benchSession(), 6);
    const SessionFitOutcome o = runSessionFit(s.info, s.samples, "s", {});
    SessionTarget t;
    t.targetUMg = 1.0;
    const SessionProgress p = assessSession(o, s.info, s.samples, t);
    ASSERT_EQ(p.state, SessionState::Unreachable) << p.summary;
    EXPECT_GT(p.floorMg, 1.0);
    EXPECT_LT(p.floorMg, p.uMg);
    EXPECT_NE(p.summary.find("target 1 mg cannot be reached with this fixture"), std::string::npos)
        << p.summary;
    EXPECT_NE(p.summary.find("within 84 trials U cannot fall below"), std::string::npos)
        << p.summary;
    EXPECT_NE(p.advice.find("a fixture that places to"), std::string::npos) << p.advice;
    // A target the floor allows is not refused: more trials are proposed, each with its U.
    t.targetUMg = 0.5 * (p.floorMg + p.uMg);
    const SessionProgress q = assessSession(o, s.info, s.samples, t);
    ASSERT_EQ(q.state, SessionState::Continue) << q.summary;
    ASSERT_FALSE(q.ranked.empty());
    EXPECT_LT(q.ranked.front().uMps2 / (1e-3 * s.info.gravity), q.uMg);
    EXPECT_NE(q.summary.find("U expected"), std::string::npos) << q.summary;
}

TEST(SessionDesign, AUBelowTheTargetOnTooFewMountsDoesNotStopTheSession)
{
    // The first determined fit of a target-driven session (a few trials): its U is below a loose
    // target, but its fixture precision rests on fewer than 20 degrees of freedom (a stop then
    // would be optional stopping on a lucky σ̂_p).
    sim::SequentialOptions opt;
    opt.sim = benchSession();
    SessionFitOutcome o;
    sim::SimulatedSession s;
    sim::runSequentialSession(opt, 7,
                              [&](const sim::SimulatedSession &now, const SessionFitOutcome &fit,
                                  const SessionProgress &) {
                                  if (!fit.fit.determined || !fit.uncertainty ||
                                      !fit.uncertainty->valid)
                                      return true;
                                  o = fit;
                                  s = now;
                                  return false;
                              });
    ASSERT_TRUE(o.fit.determined);
    ASSERT_TRUE(o.fit.fixturePrecisionEstimated);
    ASSERT_LT(o.fit.fixturePrecisionDof, 20.0);
    SessionTarget t;
    t.targetUMg = 1000.0;
    const SessionProgress p = assessSession(o, s.info, s.samples, t);
    EXPECT_EQ(p.state, SessionState::Continue) << p.summary;
    EXPECT_LE(p.uMg, 1000.0);
    EXPECT_NE(p.summary.find("U is below the target, but the fixture precision it rests on has"),
              std::string::npos)
        << p.summary;
    EXPECT_FALSE(p.ranked.empty());
}

TEST(SessionDesign, TheBenchTimeModelAddsRemountsAndCaliperEntries)
{
    SessionInfo info;
    Trial slide;
    slide.kind = TrialKind::Slide;
    slide.mount = "a";
    slide.tBegin = 10.0;
    slide.tEnd = 16.0;
    Trial again = slide; // a second slide on the same mount: no remount
    again.tBegin = 16.5;
    again.tEnd = 21.5;
    Trial hold;
    hold.kind = TrialKind::Static;
    hold.mount = "b";
    hold.tBegin = 30.0;
    hold.tEnd = 33.0;
    info.trials = {slide, again, hold};
    const BenchTimeline g = sim::operatorTimeline(sim::OperatorKind::Gentle);
    EXPECT_DOUBLE_EQ(sim::benchTimeS(info, sim::OperatorKind::Gentle),
                     2 * g.remountS + 6.0 + 5.0 + 3.0 + 2 * g.caliperEntryS);
}

TEST(SessionDesign, TargetDrivenSessionsStopAtTheTargetAndTheirUHolds)
{
    // mpu6050, gentle, 0.3°, the part's default 5 mg, over seeds: every session stops "reached"
    // within the budget, well before the fixed plan's 84 trials, and the stopped sessions' true
    // errors exceed their stated U in at most 5 % of the orientations (pooled; each session's
    // fraction printed).
    constexpr int kSeeds = 12;
    std::vector<double> trials, bench, outside;
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
        sim::SequentialOptions opt;
        opt.sim = benchSession();
        const sim::SequentialOutcome r = sim::runSequentialSession(opt, seed);
        ASSERT_EQ(r.progress.state, SessionState::Reached)
            << "seed " << seed << ": " << r.progress.summary;
        EXPECT_LE(r.progress.uMg, 5.0);
        EXPECT_TRUE(r.fit.fit.exportable()) << r.fit.fit.whyNotExportable();
        trials.push_back(r.progress.trials);
        bench.push_back(r.benchS);
        outside.push_back(
            sim::fractionOutsideU(r.fit.fit, r.session.truth.model, r.session.info.gravity, seed));
        std::printf("seed %2d: %s; bench %.1f min, outside U %.3f; %s, nu_p %.1f, sp %.2f\n",
                    static_cast<int>(seed), r.progress.summary.c_str(), r.benchS / 60.0,
                    outside.back(), describe(r.fit.fit.variant).c_str(),
                    r.fit.fit.fixturePrecisionDof, r.fit.fit.fixturePrecisionDeg);
    }
    double meanOutside = 0.0;
    for (double f : outside)
        meanOutside += f / kSeeds;
    std::sort(trials.begin(), trials.end());
    std::sort(bench.begin(), bench.end());
    std::printf("median %g trials, %.1f min; outside U %.4f pooled\n", trials[kSeeds / 2],
                bench[kSeeds / 2] / 60.0, meanOutside);
    EXPECT_LT(trials.back(), 84.0);
    EXPECT_LE(meanOutside, 0.05);
}

} // namespace tst_session_design
