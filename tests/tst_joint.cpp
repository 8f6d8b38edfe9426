// Joint mode (norm rows + slides + orientation rows with a stated prior, core/calib/joint.h) on
// simulated sessions with known truth: every comparison is against the simulator's true sensor.
#include "core/base/strformat.h"
#include "core/calib/joint.h"
#include "core/calib/plan.h"
#include "core/sim/session_sim.h"
#include "core/sim/virtual_sensor.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_joint {

using namespace accelcal;

sim::SessionSimOptions linearSensorWithPlacementError(double deg)
{
    // The joint mode's algebra against the stated prior: a quiet sensor (4 counts, the part
    // the mode was developed on) and the plan's own slides, so that the prior, not the noise,
    // sets the errors compared here. The realistic default sensor is covered by tst_accuracy.
    sim::SessionSimOptions o;
    o.truth.quadratic = false;
    o.truth.noise = 4.0;
    o.op = sim::OperatorKind::Plan;
    o.bench.placementErrorDeg = deg;
    o.bench.wobbleDeg = 0.02;
    o.bench.caliperSigmaMm = 0.02;
    return o;
}

/// Unit directions, a Fibonacci lattice (independent of maxChangeOnSphere's).
std::vector<Vec3> directions(int n)
{
    std::vector<Vec3> out;
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n;
        const double rho = std::sqrt(1.0 - z * z);
        out.emplace_back(rho * std::cos(2.399963 * i), rho * std::sin(2.399963 * i), z);
    }
    return out;
}

/// Largest error of the calibrated output against the truth over the true 1 g sphere, m/s²:
/// full (frame included) and of the norm only (what no orientation can fix or spoil).
struct SphereError
{
    double full = 0.0;
    double norm = 0.0;
};

SphereError sphereError(const SensorModel &m, const sim::SimulatedSession &s)
{
    const sim::VirtualSensor truth(s.truth, 1);
    SphereError e;
    for (const Vec3 &u : directions(300)) {
        const Vec3 f = s.info.gravity * u;
        const Vec3 raw = truth.rawExact(f);
        e.full = std::max(e.full, (m.apply(raw) - f).norm());
        e.norm = std::max(e.norm, std::abs(m.apply(raw).norm() - s.info.gravity));
    }
    return e;
}

JointOptions jointOptions(double priorDeg, ModelChoice model = ModelChoice::Linear)
{
    JointOptions jo;
    jo.fixturePrecisionDeg = priorDeg;
    jo.fit.model = model;
    return jo;
}

FitResult plainFit(const sim::SimulatedSession &s, double priorDeg)
{
    FitOptions fo;
    fo.fixturePrecisionDeg = priorDeg;
    fo.model = ModelChoice::Linear;
    return fitSession(s.info, s.samples, fo);
}

bool names(const FitResult &f, const std::string &what)
{
    for (const Undetermined &u : f.undetermined)
        if (u.what.english().find(what) != std::string::npos)
            return true;
    return false;
}

std::vector<PlannedTrial> staticOnly()
{
    std::vector<PlannedTrial> plan = recommendedPlan();
    for (PlannedTrial &t : plan)
        t.kind = TrialKind::Static;
    return plan;
}

TEST(Joint, NoiseFreeLinearSensorIsRecoveredExactly)
{
    sim::SessionSimOptions o = sim::noiseFreeOptions();
    o.truth.quadratic = false;
    const auto s = sim::simulateSession(recommendedPlan(), o, 31);
    const JointResult j = fitJoint(s.info, s.samples, {}, jointOptions(0.1));
    ASSERT_TRUE(j.fit.determined) << j.fit.refusal;
    EXPECT_TRUE(j.converged);
    EXPECT_LT(sphereError(j.fit.model, s).full, 1e-8);
    EXPECT_LT((j.fit.model.T() - s.truth.model.T()).cwiseAbs().maxCoeff(),
              1e-9 * s.truth.model.T().cwiseAbs().maxCoeff());
    EXPECT_EQ(j.normRows, 84);
    EXPECT_EQ(j.slideRows, 4 * 48);
    EXPECT_EQ(j.orientationRows, 2 * 84 + 2 * 48);
}

TEST(Joint, NoiseFreeQuadraticSensorIsRecoveredOnAPlanThatDeterminesIt)
{
    sim::SessionSimOptions o = sim::noiseFreeOptions();
    o.bench.rateHz = 400.0;
    const auto s = sim::simulateSession(dynamicPlan(), o, 32);
    const JointResult j = fitJoint(s.info, s.samples, {}, jointOptions(0.1, ModelChoice::Auto));
    ASSERT_TRUE(j.fit.determined) << j.fit.refusal;
    EXPECT_EQ(j.fit.variant, ModelVariant::Quadratic);
    EXPECT_LT(sphereError(j.fit.model, s).full, 1e-6);
}

TEST(Joint, UnderStatedPriorBiasesNeitherFitsMagnitudeAndTheJointFitSaysSo)
{
    // True placement errors 0.5° per axis, stated as 0.05°. Both fits write the rests in the
    // magnitude basis (|f| = g along the measured direction), which no rotation changes, so
    // neither the prior nor the tilt's cos-shortening reaches the scale: measured (seeds 1–3),
    // the rotation-free error on the 1 g sphere is 1.1e-4 / 8.5e-5 / 6.7e-5 m/s² for both (before
    // the plain fit used the nominal frame: 2.4e-2 / 2.5e-3 / 1.6e-3).
    for (std::uint64_t seed : {1, 2, 3}) {
        const auto s =
            sim::simulateSession(recommendedPlan(), linearSensorWithPlacementError(0.5), seed);
        const FitResult plain = plainFit(s, 0.05);
        const JointResult j = fitJoint(s.info, s.samples, {}, jointOptions(0.05));
        ASSERT_TRUE(plain.determined) << plain.refusal;
        ASSERT_TRUE(j.fit.determined) << j.fit.refusal;
        const SphereError ep = sphereError(plain.model, s), ej = sphereError(j.fit.model, s);
        EXPECT_LT(ep.norm, 4e-4) << "seed " << seed;
        EXPECT_LT(ej.norm, 4e-4) << "seed " << seed;
        std::printf("seed %d, placement 0.5°, prior 0.05°: error on the 1 g sphere, norm only: "
                    "plain %.2g, joint %.2g m/s²; full: plain %.2g, joint %.2g m/s²\n",
                    static_cast<int>(seed), ep.norm, ej.norm, ep.full, ej.full);
        // The frame is only as good as the fixture (≈ 0.5°/√84 · g ≈ 0.01 m/s²), not 0.05°:
        // the plain fit's χ² and the joint fit's note and sensitivity table say so.
        EXPECT_GT(plain.chi2 / plain.dof, 10.0);
        bool noted = false;
        for (const Diagnosis &n : j.fit.notes)
            noted = noted || n.code == DiagnosisCode::JointNoteImpliedPrecision;
        EXPECT_TRUE(noted);
        EXPECT_TRUE(j.sensitivity.strong) << j.sensitivity.sentence;
        EXPECT_NE(j.sensitivity.sentence.english().find("depends strongly"), std::string::npos);
    }
}

TEST(Joint, RightPriorShowsWeakDependenceAndNoSecondOrderBias)
{
    for (std::uint64_t seed : {1, 2}) {
        const auto s =
            sim::simulateSession(recommendedPlan(), linearSensorWithPlacementError(0.5), seed);
        const JointResult j = fitJoint(s.info, s.samples, {}, jointOptions(0.5));
        ASSERT_TRUE(j.fit.determined) << j.fit.refusal;
        EXPECT_FALSE(j.sensitivity.strong) << j.sensitivity.sentence;
        EXPECT_NE(j.sensitivity.sentence.english().find("depends weakly"), std::string::npos);
        ASSERT_EQ(j.sensitivity.rows.size(), 5u);
        for (const PriorSensitivityRow &r : j.sensitivity.rows) {
            EXPECT_TRUE(r.determined) << r.label << ": " << r.note;
            EXPECT_LT(r.maxParameterChangeSigma, 1.0) << r.label;
        }
        EXPECT_EQ(j.sensitivity.rows.back().label, "no orientation rows");
        // The norm rows, linearised at the measured direction, carry no cos-shortening: the
        // scale is right to ≈ 1e-4 m/s² (the shortening alone would be g·σ_p² = 7.5e-4).
        const SphereError ej = sphereError(j.fit.model, s);
        EXPECT_LT(ej.norm, 4e-4) << "seed " << seed;
        std::printf("seed %d, placement 0.5°, prior 0.5°: error on the 1 g sphere, norm only: "
                    "joint %.2g m/s²; full: joint %.2g m/s²\n",
                    static_cast<int>(seed), ej.norm, ej.full);
    }
}

TEST(Joint, NormRowsOnlyRefuseTheQuadraticModelAndNameTheFrame)
{
    const auto s = sim::simulateSession(staticOnly(), linearSensorWithPlacementError(0.1), 33);
    JointOptions jo = jointOptions(0.1, ModelChoice::Quadratic);
    jo.orientationRows = false;
    const JointResult q = fitJoint(s.info, s.samples, {}, jo);
    EXPECT_FALSE(q.fit.determined);
    EXPECT_TRUE(names(q.fit, "norm-preserving deformations")) << q.fit.refusal;
    EXPECT_NE(q.fit.refusal.english().find("norm-preserving"), std::string::npos) << q.fit.refusal;
    // The linear model is determined up to the output frame, which norms cannot see.
    jo.fit.model = ModelChoice::Linear;
    const JointResult l = fitJoint(s.info, s.samples, {}, jo);
    EXPECT_FALSE(l.fit.determined);
    EXPECT_TRUE(names(l.fit, "orientation of the output frame")) << l.fit.refusal;
    EXPECT_FALSE(names(l.fit, "norm-preserving"));
}

TEST(Joint, OnePlacementSaysWhatIsUndetermined)
{
    const auto s = sim::simulateSession(oneRailPlan(), linearSensorWithPlacementError(0.1), 34);
    const JointResult j = fitJoint(s.info, s.samples, {}, jointOptions(0.1));
    EXPECT_FALSE(j.fit.determined);
    ASSERT_FALSE(j.fit.undetermined.empty());
    EXPECT_TRUE(names(j.fit, "T and b")) << j.fit.refusal;
    EXPECT_NE(j.fit.refusal.english().find("not determined"), std::string::npos);
}

TEST(Joint, ExtraPosesDetermineWhatOnePlacementCannot)
{
    // One rail placement plus 24 orientation-free poses of the same sensor (an independent
    // recording): the poses' norm rows fix scale, bias and non-orthogonality; the one
    // placement's orientation rows fix the frame to the fixture's precision.
    auto o = linearSensorWithPlacementError(0.1);
    const auto s = sim::simulateSession(oneRailPlan(), o, 35);
    sim::VirtualSensor sensor(s.truth, 99);
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<RestPose> poses;
    for (int k = 0; k < 24; ++k) {
        const Vec3 u = Vec3(n(rng), n(rng), n(rng)).normalized();
        Vec3 sum = Vec3::Zero();
        for (int i = 0; i < 300; ++i)
            sum += sensor.raw(s.info.gravity * u);
        poses.push_back({sum / 300.0, s.truth.noiseSigma, 300.0, 100.0});
    }
    const JointResult j = fitJoint(s.info, s.samples, poses, jointOptions(0.1));
    ASSERT_TRUE(j.fit.determined) << j.fit.refusal;
    EXPECT_EQ(j.poses, 24);
    EXPECT_EQ(j.normRows, 6 + 24);
    const SphereError e = sphereError(j.fit.model, s);
    EXPECT_LT(e.norm, 2e-3);
    EXPECT_LT(e.full, 0.05); // one placement: the frame to ≈ 0.1° · g
}

TEST(Joint, SphereChangeOfAModelAgainstItselfIsZeroAndSeesAScaleChange)
{
    SensorModel m = SensorModel::ideal(16384.0, 9.80665);
    EXPECT_EQ(maxChangeOnSphere(m, m, 9.80665), 0.0);
    SensorModel scaled = m;
    scaled.theta *= 1.001;
    EXPECT_NEAR(maxChangeOnSphere(scaled, m, 9.80665), 9.80665e-3, 1e-9);
}

TEST(Joint, RobustWeightsDownWeightAMisreadCaliper)
{
    auto s = sim::simulateSession(recommendedPlan(), linearSensorWithPlacementError(0.1), 36);
    ASSERT_EQ(s.info.trials[4].kind, TrialKind::Slide);
    // A caliper misread by 8 mm (the padded integration window of a 2 s slide, ≈3.3 s, leaves
    // about 1.5 mm of displacement noise at 4 counts).
    s.info.trials[4].distanceMm += 8.0;
    JointOptions jo = jointOptions(0.1);
    jo.sensitivity = false;
    const JointResult plain = fitJoint(s.info, s.samples, {}, jo);
    jo.fit.robust = true;
    const JointResult robust = fitJoint(s.info, s.samples, {}, jo);
    ASSERT_TRUE(plain.fit.determined && robust.fit.determined);
    EXPECT_TRUE(plain.fit.trials[4].flagged);
    EXPECT_TRUE(robust.fit.trials[4].flagged);
    EXPECT_LT(robust.fit.trials[4].weight, 0.25);
    EXPECT_DOUBLE_EQ(plain.fit.trials[4].weight, 1.0);
    // The misread shows whole in the residual (the norm rows hold the scale), and the output
    // stays right: the norm rows, not the 48 slides, determine what a caliper could spoil.
    EXPECT_NEAR(robust.fit.trials[4].displacementResidualMm.x(), -8.0, 2.0);
    EXPECT_LT(sphereError(robust.fit.model, s).norm, 3e-4);
    EXPECT_LT(sphereError(plain.fit.model, s).norm, 3e-4);
}

TEST(Joint, SensitivityTableColumnsLineUpInCharactersNotBytes)
{
    // "×", "Δ", "σ", "²" take two bytes each: the columns must line up as a terminal shows them.
    PriorSensitivity s;
    s.rows.push_back({"×0.25", 0.25, 0.0125, true, "", 0.0391, 23.4, "A[y,zx]", {}});
    s.rows.push_back({"×4", 4.0, 0.2, true, "", 0.0274, 10.5, "T[y,y]", {}});
    // The sentence (which names "parameter" and the worst one too) is not what is measured here.
    s.sentence = {DiagnosisCode::JointNoteNotConverged, {}, {}};
    const std::string table = formatSensitivityTable(s);
    std::vector<std::size_t> columns;
    std::size_t start = 0;
    for (std::size_t end; (end = table.find('\n', start)) != std::string::npos; start = end + 1) {
        const std::string line = table.substr(start, end - start);
        for (const char *name : {"parameter", "A[y,zx]", "T[y,y]"})
            if (const std::size_t at = line.find(name); at != std::string::npos)
                columns.push_back(displayWidth(line.substr(0, at)));
    }
    ASSERT_EQ(columns.size(), 3u) << table;
    EXPECT_EQ(columns[0], columns[1]) << table;
    EXPECT_EQ(columns[0], columns[2]) << table;
    EXPECT_EQ(displayWidth("×Δσ²"), 4u);
    EXPECT_EQ(padLeft("σ", 3), "  σ");
    EXPECT_EQ(padRight("toolong", 3), "toolong");
}

} // namespace tst_joint
