// The slide+static estimator on simulated sessions with known truth.
#include "core/calib/estimator.h"
#include "core/calib/planner.h"
#include "core/sim/accuracy.h"
#include "core/sim/session_sim.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>

using namespace accelcal;

namespace {

double relError(const Mat3 &a, const Mat3 &b)
{
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}
double relError(const Vec3 &a, const Vec3 &b)
{
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

FitResult fit(const sim::SimulatedSession &s, ModelChoice m = ModelChoice::Auto,
              bool robust = false)
{
    FitOptions o;
    o.model = m;
    o.robust = robust;
    return fitSession(s.info, s.samples, o);
}

bool names(const FitResult &f, const std::string &what)
{
    for (const Undetermined &u : f.undetermined)
        if (u.what.find(what) != std::string::npos)
            return true;
    return false;
}

sim::SessionSimOptions noisy()
{
    // The MPU-6050 (the default part) with the plan's own slides: these tests check the
    // estimator's bookkeeping per trial; the operator's spread is tst_accuracy's business.
    sim::SessionSimOptions o;
    o.op = sim::OperatorKind::Plan;
    o.bench.placementErrorDeg = 0.1;
    o.bench.wobbleDeg = 0.05;
    o.bench.caliperSigmaMm = 0.02;
    return o;
}

} // namespace

TEST(Estimator, NoiseFreeLinearModelIsRecoveredTo1e9)
{
    sim::SessionSimOptions o = sim::noiseFreeOptions();
    o.truth.quadratic = false;
    const auto s = sim::simulateSession(recommendedPlan(), o, 21);
    const FitResult f = fit(s, ModelChoice::Linear);
    ASSERT_TRUE(f.determined) << f.refusal;
    EXPECT_EQ(f.usedTrials, 84);
    EXPECT_LT(relError(f.model.T(), s.truth.model.T()), 1e-9);
    EXPECT_LT(relError(f.model.b(), s.truth.model.b()), 1e-9);
    EXPECT_LT(f.rmsDisplacementMm, 1e-6);
}

TEST(Estimator, NoiseFreeQuadraticModelIsRecoveredOnAPlanThatDeterminesIt)
{
    // 400 Hz: at 100 Hz the trapezoid rule's error on the 0.8 s brisk slides is ~1e-6.
    sim::SessionSimOptions o = sim::noiseFreeOptions();
    o.bench.rateHz = 400.0;
    const auto s = sim::simulateSession(dynamicPlan(), o, 22);
    const FitResult f = fit(s, ModelChoice::Auto);
    ASSERT_TRUE(f.determined) << f.refusal;
    EXPECT_EQ(f.variant, ModelVariant::Quadratic);
    EXPECT_LT(relError(f.model.T(), s.truth.model.T()), 1e-9);
    EXPECT_LT(relError(f.model.A(), s.truth.model.A()), 1e-7);
    EXPECT_LT(relError(f.model.S(), s.truth.model.S()), 1e-7);
    EXPECT_LT(relError(f.model.b(), s.truth.model.b()), 1e-8);
}

std::vector<PlannedTrial> staticOnly()
{
    // Every recommended placement held still: the 1 g sphere is invisible to the data.
    std::vector<PlannedTrial> plan = recommendedPlan();
    for (PlannedTrial &t : plan)
        t.kind = TrialKind::Static;
    return plan;
}

TEST(Estimator, StaticOnlyPlanPinsTheSphereAndIsExactOnTheDeterminedPart)
{
    // A linear true sensor: its static poses lie exactly on a quadric, so one combination per
    // output is exactly invisible; the pinned convention (trace S = 0) then selects the truth.
    sim::SessionSimOptions o = sim::noiseFreeOptions();
    o.truth.quadratic = false;
    const auto s = sim::simulateSession(staticOnly(), o, 23);
    const FitResult f = fit(s, ModelChoice::Auto);
    ASSERT_TRUE(f.determined) << f.refusal;
    EXPECT_EQ(f.variant, ModelVariant::QuadraticSpherePinned);
    EXPECT_TRUE(names(f, "1 g sphere"));
    EXPECT_FALSE(names(f, "A (cross-product terms)"));
    EXPECT_LT(relError(f.model.T(), s.truth.model.T()), 1e-9);
    EXPECT_LT(f.model.A().cwiseAbs().maxCoeff(),
              1e-9 * s.truth.model.T().cwiseAbs().maxCoeff() / 16384.0);
    EXPECT_LT(relError(f.model.b(), s.truth.model.b()), 1e-8);
    // An explicit request for the full quadratic model is refused.
    const FitResult q = fit(s, ModelChoice::Quadratic);
    EXPECT_FALSE(q.determined);
    EXPECT_NE(q.refusal.find("1 g sphere"), std::string::npos) << q.refusal;
}

TEST(Estimator, StaticOnlyPlanWithAQuadraticSensorAgreesOnTheOneGSurface)
{
    const auto s = sim::simulateSession(staticOnly(), sim::noiseFreeOptions(), 29);
    const FitResult f = fit(s, ModelChoice::Auto);
    ASSERT_TRUE(f.determined) << f.refusal;
    EXPECT_EQ(f.variant, ModelVariant::QuadraticSpherePinned);
    // Pinning a combination the poses see only through the model's curvature costs at most a
    // few µg on the 1 g surface: every pose reads what the true model reads.
    for (const Trial &t : s.info.trials) {
        const std::size_t i = s.samples.lowerBound(t.tBegin + 1.0);
        EXPECT_LT((f.model.apply(s.samples.e[i]) - s.truth.model.apply(s.samples.e[i])).norm(),
                  2e-4)
            << t.id;
    }
}

TEST(Estimator, RailOnlyNoisyPlanReportsTheSphereAndPinsIt)
{
    const auto s = sim::simulateSession(recommendedPlan(), noisy(), 24);
    const FitResult f = fit(s);
    ASSERT_TRUE(f.determined) << f.refusal;
    EXPECT_EQ(f.variant, ModelVariant::QuadraticSpherePinned);
    EXPECT_TRUE(names(f, "1 g sphere"));
    EXPECT_FALSE(fit(s, ModelChoice::Quadratic).determined);
    // On the 1 g surface the pinned model agrees with the truth within its uncertainty.
    double worst = 0.0;
    for (const Trial &t : s.info.trials) {
        const std::size_t i = s.samples.lowerBound(t.tBegin + 0.5);
        worst = std::max(
            worst, (f.model.apply(s.samples.e[i]) - s.truth.model.apply(s.samples.e[i])).norm());
    }
    EXPECT_LT(worst, 0.02); // m/s², with 0.1° placement error
}

namespace {

/// Mean coverage (within 1σ, within 2σ) of the stated σ of the calibrated output against the
/// truth over the 0.9–1.1 g shell, over seeds [first, first + n) of `sensor` with the gentle
/// operator at 0.3°; every seed must export and none wrongly.
std::pair<double, double> coverageOverSeeds(const std::string &sensor, std::uint64_t first, int n)
{
    double in1 = 0.0, in2 = 0.0;
    for (std::uint64_t seed = first; seed < first + static_cast<std::uint64_t>(n); ++seed) {
        const sim::AccuracyOutcome o =
            sim::runAccuracyCase({sensor, sim::OperatorKind::Gentle, 0.3, seed});
        EXPECT_TRUE(o.exported) << sensor << " seed " << seed << ": " << o.why;
        EXPECT_FALSE(o.wrong) << sensor << " seed " << seed << ": " << o.why;
        in1 += o.within1;
        in2 += o.within2;
    }
    ::testing::Test::RecordProperty("within1sigma", std::to_string(in1 / n));
    ::testing::Test::RecordProperty("within2sigma", std::to_string(in2 / n));
    return {in1 / n, in2 / n};
}

} // namespace

TEST(Estimator, UncertaintiesAreHonestOverManySeeds)
{
    // The default part (MPU-6050) and operator (gentle), with quantisation, placement error,
    // wobble and caliper error.
    const auto [f1, f2] = coverageOverSeeds("mpu6050", 100, 16);
    EXPECT_GT(f1, 0.60);
    EXPECT_LT(f1, 0.76);
    EXPECT_GT(f2, 0.90);
    EXPECT_LT(f2, 0.98);
}

TEST(Estimator, UncertaintiesOfAQuietPartAreHonestAtAHandBuiltFixture)
{
    // The ADXL355 (25 µg/√Hz) at 0.3°: the placement error, not the noise, sets its errors, so
    // the rests' second-order part is as large as their noise. In the nominal frame its σ was
    // optimistic (58 % / 89 % over 30 seeds, 51 % / 86 % over these 16); the magnitude basis
    // (docs/physics.md, "Placement error") gives 73 % / 97 %.
    const auto [f1, f2] = coverageOverSeeds("adxl355", 200, 16);
    EXPECT_GT(f1, 0.62);
    EXPECT_LT(f1, 0.85);
    EXPECT_GT(f2, 0.93);
}

TEST(Estimator, FlagsACorruptedCaliperReadingAndRobustModeDownWeightsIt)
{
    auto s = sim::simulateSession(recommendedPlan(), noisy(), 25);
    const FitResult clean = fit(s);
    // A caliper reading off by 100 mm (a misread digit): at MPU-6050 noise one slide's
    // displacement is known to about 30 mm, so a 10 mm slip cannot be seen in one trial.
    s.info.trials[4].distanceMm += 100.0;
    const FitResult f = fit(s);
    ASSERT_TRUE(f.determined) << f.refusal;
    int flagged = 0;
    for (const TrialFit &t : f.trials)
        flagged += t.flagged;
    EXPECT_TRUE(f.trials[4].flagged);
    EXPECT_EQ(flagged, 1);
    EXPECT_NEAR(f.trials[4].displacementResidualMm.x(), -100.0, 25.0);
    const FitResult r = fit(s, ModelChoice::Auto, true);
    EXPECT_TRUE(r.trials[4].flagged);
    EXPECT_LT(r.trials[4].weight, 0.3);
    // At this noise a slide weighs little against the rests: the misread hardly moves T.
    EXPECT_LT(relError(f.model.T(), clean.model.T()), 1e-3);
}

TEST(Estimator, SixFacesLeaveCrossTermsAndTheSphereUndetermined)
{
    const auto s = sim::simulateSession(facesPlan(), noisy(), 26);
    const FitResult q = fit(s, ModelChoice::Quadratic);
    EXPECT_FALSE(q.determined);
    EXPECT_TRUE(names(q, "A (cross-product terms)"));
    EXPECT_TRUE(names(q, "1 g sphere"));
    const FitResult a = fit(s, ModelChoice::Auto);
    ASSERT_TRUE(a.determined);
    EXPECT_EQ(a.variant, ModelVariant::Linear);
    EXPECT_TRUE(names(a, "A (cross-product terms)"));
    // The ranking asks for a pose that shares gravity between two axes.
    const auto ranked = rankNextPlacements(a, candidatePlacements(), 9.80665, 100.0);
    EXPECT_NE(ranked.front().trial.instruction.find("wedge"), std::string::npos);
}

TEST(Estimator, OnePlacementLeavesScaleAndBiasUndetermined)
{
    const auto s = sim::simulateSession(oneRailPlan(), noisy(), 27);
    const FitResult f = fit(s, ModelChoice::Linear);
    EXPECT_FALSE(f.determined);
    EXPECT_TRUE(names(f, "T and b"));
    EXPECT_NE(f.refusal.find("linear model is not determined"), std::string::npos);
    const auto ranked = rankNextPlacements(f, candidatePlacements(), 9.80665, 100.0);
    // Anything but the placement it already has (+z up).
    EXPECT_NE(ranked.front().trial.placement.R.row(2), Vec3(0, 0, 1).transpose());
}

TEST(Estimator, AModelTooSimpleForTheSensorStaysSane)
{
    // A linear fit of a quadratic sensor cannot match the poses; the misfit must be weighted as
    // such (not read as noise-free magnitudes), or the fit shears away from the truth.
    const auto s = sim::simulateSession(recommendedPlan(), noisy(), 30);
    const FitResult f = fit(s, ModelChoice::Linear);
    ASSERT_TRUE(f.determined);
    EXPECT_GT(f.staticModelErrorMps2, 0.003);
    EXPECT_LT(f.rmsStaticMps2, 0.06);
    EXPECT_LT(f.fixturePrecisionDeg, 0.3);
    double worst = 0.0;
    for (const Trial &t : s.info.trials) {
        const std::size_t i = s.samples.lowerBound(t.tBegin + 0.5);
        worst = std::max(
            worst, (f.model.apply(s.samples.e[i]) - s.truth.model.apply(s.samples.e[i])).norm());
    }
    EXPECT_LT(worst, 0.1); // m/s²: the quadratic terms the linear model cannot represent
}

TEST(Estimator, RejectedTrialsAreReportedAndTheRestIsUsed)
{
    auto s = sim::simulateSession(recommendedPlan(), noisy(), 28);
    s.info.trials[0].tBegin += 2.5; // now starts inside the slide
    const FitResult f = fit(s);
    ASSERT_TRUE(f.determined);
    EXPECT_FALSE(f.trials[0].used);
    EXPECT_NE(f.trials[0].rejectReason.find("touches the start"), std::string::npos);
    EXPECT_EQ(f.usedTrials, 83);
}
