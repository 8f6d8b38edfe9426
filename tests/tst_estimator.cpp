// The slide+static estimator on simulated sessions with known truth.
#include "core/calib/estimator.h"
#include "core/calib/planner.h"
#include "core/sim/accuracy.h"
#include "core/sim/session_sim.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_estimator {

using namespace accelcal;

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
        if (u.what.english().find(what) != std::string::npos)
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
    EXPECT_NE(q.refusal.english().find("1 g sphere"), std::string::npos) << q.refusal;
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
    EXPECT_NE(ranked.front().trial.instruction.english().find("wedge"), std::string::npos);
}

TEST(Estimator, OnePlacementLeavesScaleAndBiasUndetermined)
{
    const auto s = sim::simulateSession(oneRailPlan(), noisy(), 27);
    const FitResult f = fit(s, ModelChoice::Linear);
    EXPECT_FALSE(f.determined);
    EXPECT_TRUE(names(f, "T and b"));
    EXPECT_NE(f.refusal.english().find("linear model is not determined"), std::string::npos);
    // As data: the model's name and the first undetermined combination with what to add.
    ASSERT_EQ(f.refusal.code, DiagnosisCode::ModelNotDetermined);
    ASSERT_EQ(f.refusal.args.size(), 3u);
    EXPECT_EQ(f.refusal.args[0].kind, DiagnosisArg::Kind::Word);
    EXPECT_EQ(f.refusal.args[0].text, "linear");
    ASSERT_EQ(f.refusal.args[1].sentence.size(), 1u);
    EXPECT_EQ(f.refusal.args[1].sentence.front().code, f.undetermined.front().what.code);
    EXPECT_EQ(f.refusal.args[2].sentence.front().code, f.undetermined.front().advice.code);
    EXPECT_EQ(f.refusal.english(), "the linear model is not determined by these trials: " +
                                       f.undetermined.front().what.english() + " (" +
                                       f.undetermined.front().advice.english() + ")");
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
    EXPECT_NE(f.trials[0].rejectReason.english().find("touches the start"), std::string::npos);
    EXPECT_EQ(f.usedTrials, 83);
}

/// Mean over seeds of σ̂_p²/σ_p² (the estimated fixture precision against the simulator's, 0.3°
/// per axis) and of the RMS over the 1 g sphere of err/u_c per axis, for `plan` with
/// `slidesPerMount` slides on each mount.
struct PlanFigures
{
    double sp2Ratio = 0.0, errOverUc = 0.0;
    int exported = 0;
};

PlanFigures figuresOverSeeds(const std::vector<PlannedTrial> &plan, int slidesPerMount,
                             std::uint64_t first, int n, bool linearTruth)
{
    sim::SessionSimOptions o;
    o.bench = sim::handBuiltBench(); // as `accelcal simulate`: 0.3° placement error
    o.slidesPerMount = slidesPerMount;
    o.truth.quadratic = !linearTruth;
    PlanFigures out;
    double ratio2 = 0.0;
    int points = 0;
    for (std::uint64_t seed = first; seed < first + static_cast<std::uint64_t>(n); ++seed) {
        const sim::SimulatedSession s = sim::simulateSession(plan, o, seed);
        FitOptions fo;
        const FitResult f = fitSession(s.info, s.samples, fo);
        EXPECT_TRUE(f.exportable()) << "seed " << seed << ": " << f.whyNotExportable();
        if (!f.exportable())
            continue;
        ++out.exported;
        const double sp = f.fixturePrecisionDeg / o.bench.placementErrorDeg;
        out.sp2Ratio += sp * sp;
        // err/u_c at 200 directions of the 1 g sphere, all three axes.
        for (int i = 0; i < 200; ++i) {
            const double z = 1.0 - 2.0 * (i + 0.5) / 200;
            const double r = std::sqrt(1.0 - z * z);
            const Vec3 u(r * std::cos(2.399963 * i), r * std::sin(2.399963 * i), z);
            Vec3 e;
            if (!invertModel(s.truth.model, u * s.info.gravity, e, 1e-12))
                continue;
            const Vec3 err = f.model.apply(e) - u * s.info.gravity;
            const Vec3 uc = f.outputSigma(e);
            ratio2 += err.cwiseQuotient(uc).squaredNorm();
            points += 3;
        }
    }
    out.sp2Ratio /= std::max(1, out.exported);
    out.errOverUc = std::sqrt(ratio2 / std::max(1, points));
    return out;
}

TEST(Estimator, VarianceComponentsAndTheStatedUncertaintyHoldOnSmallAndLargePlans)
{
    // The fixture precision's moment estimate, leverage-corrected per rest (docs/physics.md,
    // "Variance components"), and the stated u_c, on six and twelve static poses, 24 face slides,
    // and the recommended plan with one and two slides per mount (the mount's trials share one
    // placement error: "Mounts"). 10 seeds each (measured σ̂_p²/σ_p² on a linear part 0.82, 1.04,
    // 1.02, 0.99, 0.93; RMS err/u_c on the datasheet's quadratic part 0.89, 0.84, 0.89, 1.02,
    // 0.98): the bands allow for 10 seeds.
    const std::vector<PlannedTrial> recommended = recommendedPlan();
    std::vector<PlannedTrial> static12 = facesPlan();
    for (const PlannedTrial &t : recommended)
        if (t.kind == TrialKind::Static && static12.size() < 12)
            static12.push_back(t);
    const std::vector<PlannedTrial> slides24(recommended.begin(), recommended.begin() + 24);
    struct Case
    {
        const char *name;
        std::vector<PlannedTrial> plan;
        int slidesPerMount;
        double sp2Lo, sp2Hi;
    };
    const std::vector<Case> cases = {
        {"6 static poses", facesPlan(), 1, 0.5, 1.5},
        {"12 static poses", static12, 1, 0.7, 1.3},
        {"24 face slides", slides24, 1, 0.75, 1.25},
        {"recommended", recommended, 1, 0.8, 1.2},
        {"recommended, 2 slides per mount", recommended, 2, 0.8, 1.2},
    };
    for (const Case &c : cases) {
        // σ_p on a linear part: a quadratic part's terms that a linear fit leaves out show across
        // gravity too, and σ_p then absorbs them (over-cautious, not biased low).
        const PlanFigures lin = figuresOverSeeds(c.plan, c.slidesPerMount, 300, 10, true);
        const PlanFigures quad = figuresOverSeeds(c.plan, c.slidesPerMount, 300, 10, false);
        std::printf("%s: linear part: mean sp^2 ratio %.3f, RMS err/u_c %.3f; quadratic part: "
                    "sp^2 ratio %.3f, RMS err/u_c %.3f\n",
                    c.name, lin.sp2Ratio, lin.errOverUc, quad.sp2Ratio, quad.errOverUc);
        EXPECT_EQ(lin.exported, 10) << c.name;
        EXPECT_EQ(quad.exported, 10) << c.name;
        EXPECT_GT(lin.sp2Ratio, c.sp2Lo) << c.name;
        EXPECT_LT(lin.sp2Ratio, c.sp2Hi) << c.name;
        // u_c holds on the part with the datasheet's nonlinearity; on a perfectly linear part
        // the linear model's Type B allowance for that nonlinearity makes it cautious.
        EXPECT_GT(quad.errOverUc, 0.7) << c.name;
        EXPECT_LT(quad.errOverUc, 1.3) << c.name;
        EXPECT_GT(lin.errOverUc, 0.3) << c.name;
        EXPECT_LT(lin.errOverUc, 1.3) << c.name;
    }
}

} // namespace tst_estimator
