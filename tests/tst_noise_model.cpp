// The Allan noise model in the estimators (core/calib/noise_model.h): the rest-mean σ it
// predicts against Monte Carlo, coverage of the fitted σ against the spread over seeds, and the
// χ² note when the model is wrong.
#include "core/calib/estimator.h"
#include "core/calib/gravity_norm.h"
#include "core/calib/joint.h"
#include "core/calib/plan.h"
#include "core/signal/allan.h"
#include "core/sim/session_sim.h"
#include "support/static_sim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_noise_model {

using namespace accelcal;

/// The model an Allan analysis of the simulator's white noise gives (no bias instability).
NoiseModel whiteModel(const sim::SimulatedSession &s, double rateHz, double factor = 1.0)
{
    NoiseModel m;
    m.whiteNoiseDensity = factor * s.truth.noiseSigma / std::sqrt(rateHz);
    return m;
}

bool hasNote(const std::vector<Diagnosis> &notes, const std::string &what)
{
    for (const Diagnosis &n : notes)
        if (n.english().find(what) != std::string::npos)
            return true;
    return false;
}

bool hasNote(const std::vector<std::string> &notes, const std::string &what)
{
    for (const std::string &n : notes)
        if (n.find(what) != std::string::npos)
            return true;
    return false;
}

sim::SessionSimOptions noiseOnly()
{
    // Noise only, at the plan's own slides (the coverage of σ from the noise model is what is
    // checked; the operator's spread of slides is tst_accuracy's business).
    sim::SessionSimOptions o;
    o.truth.quadratic = false;
    o.op = sim::OperatorKind::Plan;
    o.bench.placementErrorDeg = 0.0;
    o.bench.wobbleDeg = 0.0;
    o.bench.caliperSigmaMm = 0.02;
    return o;
}

TEST(NoiseModel, RestMeanSigmaFollowsTheDensityAndTheFloor)
{
    NoiseModel m;
    m.whiteNoiseDensity = Vec3(0.4, 0.8, 0.2); // raw·√s
    m.biasInstability = Vec3(0.0, 0.0, 0.1);
    // σ_s = N_d·√fs; mean of N: N_d·√(fs/N); floor 0.664·B added in quadrature.
    EXPECT_NEAR(m.sampleSigma(100.0).x(), 4.0, 1e-12);
    EXPECT_NEAR(m.restMeanSigma(400.0, 100.0).x(), 0.2, 1e-12);
    EXPECT_NEAR(m.restMeanSigma(400.0, 100.0).y(), 0.4, 1e-12);
    EXPECT_NEAR(m.restMeanSigma(400.0, 100.0).z(), std::hypot(0.1, 0.066428), 1e-6);
}

TEST(NoiseModel, AllanDensityPredictsTheScatterOfRestMeans)
{
    // Independent chain: white noise → Allan deviation → N_d → predicted σ of 2 s means, against
    // the spread of 2 s means of fresh noise.
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0.0, 5.0);
    const double fs = 200.0;
    std::vector<Vec3> y(40000);
    for (Vec3 &v : y)
        v = Vec3(n(rng), n(rng), n(rng));
    const AllanResult a = allanDeviation(y, 1.0 / fs);
    NoiseModel m;
    m.whiteNoiseDensity = a.whiteNoiseDensity;
    const double predicted = m.restMeanSigma(400.0, fs).x();
    double sum2 = 0.0;
    const int blocks = 400;
    for (int b = 0; b < blocks; ++b) {
        double mean = 0.0;
        for (int i = 0; i < 400; ++i)
            mean += n(rng);
        sum2 += std::pow(mean / 400.0, 2);
    }
    const double empirical = std::sqrt(sum2 / blocks);
    EXPECT_NEAR(predicted / empirical, 1.0, 0.12) << predicted << " vs " << empirical;
    EXPECT_NEAR(predicted, 5.0 / std::sqrt(400.0), 0.03);
}

TEST(NoiseModel, FitUncertaintiesFromTheModelCoverTheSpreadOverSeeds)
{
    // No placement error or wobble: the only error sources are the sensor's white noise (which
    // the model describes), quantisation and the caliper (given). z = (θ̂ − θ)/σ over the 12
    // linear parameters × seeds must have an RMS near 1 (measured 0.78 for fit and 0.80 for the
    // joint mode over 40 seeds: slightly conservative, the same with each rest's own variance).
    double sumZ2 = 0.0, sumZ2Joint = 0.0, sumRatio = 0.0;
    int n = 0;
    for (std::uint64_t seed = 200; seed < 240; ++seed) {
        const auto s = sim::simulateSession(recommendedPlan(), noiseOnly(), seed);
        FitOptions fo;
        fo.model = ModelChoice::Linear;
        fo.fixturePrecisionDeg = 0.0;
        fo.noise = whiteModel(s, 100.0);
        const FitResult f = fitSession(s.info, s.samples, fo);
        ASSERT_TRUE(f.determined) << f.refusal;
        FitOptions sampleVariance = fo;
        sampleVariance.noise.reset();
        const FitResult v = fitSession(s.info, s.samples, sampleVariance);
        ASSERT_TRUE(v.determined) << v.refusal;
        EXPECT_FALSE(f.covarianceScaled) << "seed " << seed << " χ²/dof " << f.chi2 / f.dof;
        JointOptions jo;
        jo.fit = fo;
        jo.fixturePrecisionDeg = 1e-3;
        jo.sensitivity = false;
        const JointResult j = fitJoint(s.info, s.samples, {}, jo);
        ASSERT_TRUE(j.fit.determined) << j.fit.refusal;
        for (int c : {0, 1, 2, 9})
            for (int r = 0; r < 3; ++r) {
                const double truth = s.truth.model.theta(r, c);
                sumZ2 += std::pow((f.model.theta(r, c) - truth) / f.sigma(r, c), 2);
                sumZ2Joint += std::pow((j.fit.model.theta(r, c) - truth) / j.fit.sigma(r, c), 2);
                sumRatio += f.sigma(r, c) / v.sigma(r, c);
                ++n;
            }
    }
    const double rmsZ = std::sqrt(sumZ2 / n), rmsZJoint = std::sqrt(sumZ2Joint / n);
    std::printf("RMS of (estimate - truth)/sigma over %d parameters: fit %.3f, joint %.3f; "
                "sigma with the model / with each rest's sample variance: %.3f\n",
                n, rmsZ, rmsZJoint, sumRatio / n);
    // When the model is right it gives what each rest's own variance gives.
    EXPECT_NEAR(sumRatio / n, 1.0, 0.05);
    EXPECT_GT(rmsZ, 0.7);
    EXPECT_LT(rmsZ, 1.4);
    EXPECT_GT(rmsZJoint, 0.7);
    EXPECT_LT(rmsZJoint, 1.4);
}

TEST(NoiseModel, ATenTimesTooSmallModelGivesAChiSquareNote)
{
    const auto s = sim::simulateSession(recommendedPlan(), noiseOnly(), 220);
    FitOptions fo;
    fo.model = ModelChoice::Linear;
    fo.fixturePrecisionDeg = 0.0;
    fo.noise = whiteModel(s, 100.0);
    const FitResult right = fitSession(s.info, s.samples, fo);
    ASSERT_TRUE(right.determined);
    EXPECT_FALSE(hasNote(right.notes, "larger than the noise model predicts"));
    fo.noise = whiteModel(s, 100.0, 0.1);
    const FitResult wrong = fitSession(s.info, s.samples, fo);
    ASSERT_TRUE(wrong.determined);
    EXPECT_TRUE(wrong.covarianceScaled);
    EXPECT_TRUE(hasNote(wrong.notes, "larger than the noise model predicts"));
    EXPECT_TRUE(hasNote(wrong.notes, "Allan noise model"));
}

TEST(NoiseModel, GravityNormWeightsFromTheModelGiveChiSquareNearOne)
{
    std::mt19937 rng(11);
    const double g = 9.80665;
    const SensorModel truth = test::typicalTruth(g);
    const std::vector<Mat3> rot = test::randomRotations(30, rng);
    // Means of 300 samples of white noise with σ_s = 3 raw at 100 Hz: σ_mean = 3/√300.
    const double sigmaMean = 3.0 / std::sqrt(300.0);
    double chi2 = 0.0;
    int fits = 0;
    for (int rep = 0; rep < 10; ++rep) {
        const std::vector<Vec3> means = test::poseMeans(truth, rot, g, sigmaMean, rng);
        NoiseModel m;
        m.whiteNoiseDensity = Vec3::Constant(3.0 / std::sqrt(100.0));
        GravityNormSettings gs;
        gs.gravity = g;
        gs.poseSigma = poseNormSigmas(means, std::vector<double>(means.size(), 300.0), m, 100.0, g);
        const GravityNormFit f = fitGravityNorm(means, gs);
        ASSERT_TRUE(f.ok()) << f.message;
        chi2 += f.chi2PerDof;
        ++fits;
        gs.poseSigma =
            poseNormSigmas(means, std::vector<double>(means.size(), 300.0),
                           NoiseModel{m.whiteNoiseDensity * 0.1, Vec3::Zero()}, 100.0, g);
        const GravityNormFit wrong = fitGravityNorm(means, gs);
        ASSERT_TRUE(wrong.ok());
        EXPECT_TRUE(hasNote(wrong.notes, "larger than the noise model predicts"));
        EXPECT_GT(wrong.chi2PerDof, 30.0);
    }
    // The weights are the model's: the residuals agree with them (mean χ²/dof over 10 fits).
    EXPECT_NEAR(chi2 / fits, 1.0, 0.3);
}

} // namespace tst_noise_model
