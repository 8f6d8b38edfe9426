// The expanded uncertainty (GUM, k = 2) of the calibrated output and its budget by source, on
// simulated sessions with known truth (core/calib/expanded_uncertainty.h).
#include "core/calib/expanded_uncertainty.h"
#include "core/calib/plan.h"
#include "core/sim/sensor_presets.h"
#include "core/sim/session_sim.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_expanded_uncertainty {

using namespace accelcal;

constexpr double kMg = 1e-3 * kStandardGravity; // m/s² per mg at the simulator's gravity

/// The session of the accuracy matrix's default cell (core/sim/accuracy.cpp): the MPU-6050
/// preset, the gentle operator, the hand-built bench (0.3° placement error, 0.05° wobble, caliper
/// 0.02 mm), the recommended plan.
sim::SessionSimOptions defaultSession(const std::string &part = "mpu6050")
{
    sim::SessionSimOptions so;
    sim::SensorPreset preset;
    EXPECT_TRUE(sim::sensorPreset(part, preset)) << part;
    so.truth = sim::presetTruth(preset, so.bench.rateHz);
    so.bench = sim::handBuiltBench();
    return so;
}

struct Fitted
{
    sim::SimulatedSession s;
    FitResult fit;
};

Fitted simulateAndFit(const sim::SessionSimOptions &so, std::uint64_t seed,
                      const FitOptions &opt = {},
                      const std::vector<PlannedTrial> &plan = recommendedPlan())
{
    Fitted out;
    out.s = sim::simulateSession(plan, so, seed);
    out.fit = fitSession(out.s.info, out.s.samples, opt);
    return out;
}

/// A random direction at magnitude `g` and the raw reading the true sensor gives there.
bool trueReading(const sim::SimulatedSession &s, std::mt19937_64 &rng, Vec3 &f, Vec3 &raw)
{
    std::normal_distribution<double> n(0.0, 1.0);
    f = Vec3(n(rng), n(rng), n(rng)).normalized() * s.info.gravity;
    return invertModel(s.truth.model, f, raw, 1e-9);
}

double shareAt1g(const ExpandedUncertainty &u, UncertaintySource src)
{
    double s = 0.0;
    for (const AxisUncertainty &a : u.oneG.axis)
        s += a.share(src) / 3.0;
    return s;
}

double worstAt1g(const ExpandedUncertainty &u)
{
    return std::max({u.oneG.axis[0].worstMps2, u.oneG.axis[1].worstMps2, u.oneG.axis[2].worstMps2});
}

double relDiff(double a, double b)
{
    return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

TEST(ExpandedUncertainty, TheK2IntervalCoversAbout95PercentOfTheTrueErrorsOverSeeds)
{
    // 40 sessions (seeds 1–40) × 250 random orientations at 1 g: the true error of the calibrated
    // output, f̂(E) − f at the raw reading E the true sensor gives for f, against the stated
    // per-orientation U(E) per axis. Also against k = 1 and against U with one source left out.
    //
    // The band: the fraction is a mean over sessions, and one session's errors at all its
    // orientations come from one parameter error, so one session alone covers anywhere from
    // 0.82 to 1.00 (sd 0.047, axes pooled; printed): the 40-session mean has an sd of about
    // 0.007 pooled, somewhat more for one axis alone. Seeds 1–100 with other random orientations
    // gave 0.959 / 0.944 / 0.956 (x / y / z), and means over blocks of 36 of them 0.944–0.959;
    // these 40 give 0.960 / 0.942 / 0.939. [0.90, 0.99] is about 4 sd or more from those on
    // both sides. The same errors within U/2 (k = 1): 0.64–0.67; within a U without its dominant
    // source (the fixture, 94 % of u_c²): 0.28–0.32. Both fail the band by far. A source of a
    // few % of u_c² (noise 4 %, model error 3 %) changes U by 1–2 % and the coverage by half a
    // point, which no coverage test over a feasible number of sessions resolves: that such parts
    // are all there is the additivity test's business.
    constexpr int kSeeds = 40, kPoints = 250;
    std::array<int, 3> in2{}, in1{};
    std::array<std::array<int, 3>, kUncertaintySourceCount> without{};
    int count = 0;
    std::vector<double> perSession; // fraction of the session's errors (all axes) within U
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
        int sessionIn = 0;
        const Fitted r = simulateAndFit(defaultSession(), seed);
        ASSERT_TRUE(r.fit.exportable()) << "seed " << seed << ": " << r.fit.whyNotExportable();
        ASSERT_TRUE(uncertaintyRefusal(r.fit).empty()) << uncertaintyRefusal(r.fit);
        std::mt19937_64 rng(seed * 7727 + 3);
        for (int i = 0; i < kPoints; ++i) {
            Vec3 f, raw;
            ASSERT_TRUE(trueReading(r.s, rng, f, raw));
            const Vec3 err = (r.fit.model.apply(raw) - f).cwiseAbs();
            const Vec3 U = expandedUncertaintyAt(r.fit, raw);
            const OutputBudget b = outputBudget(r.fit, raw);
            for (int a = 0; a < 3; ++a) {
                in2[a] += err[a] <= U[a];
                sessionIn += err[a] <= U[a];
                in1[a] += err[a] <= U[a] / 2.0;
                for (int s = 0; s < kUncertaintySourceCount; ++s)
                    without[s][a] +=
                        err[a] <= 2.0 * std::sqrt(std::max(0.0, b.total()[a] - b.variance[s][a]));
            }
            ++count;
        }
        perSession.push_back(sessionIn / (3.0 * kPoints));
    }
    double mean = 0.0, var = 0.0;
    for (double p : perSession)
        mean += p / kSeeds;
    for (double p : perSession)
        var += (p - mean) * (p - mean) / (kSeeds - 1);
    const auto [lowest, highest] = std::minmax_element(perSession.begin(), perSession.end());
    const auto frac = [&](int n) { return static_cast<double>(n) / count; };
    std::printf("coverage over %d sessions x %d orientations at 1 g (x / y / z):\n", kSeeds,
                kPoints);
    std::printf("  within U (k=2): %.4f / %.4f / %.4f\n", frac(in2[0]), frac(in2[1]), frac(in2[2]));
    std::printf("  per session %.3f to %.3f, sd %.3f: sd of the mean of %d about %.4f\n", *lowest,
                *highest, std::sqrt(var), kSeeds, std::sqrt(var / kSeeds));
    std::printf("  within U/2 (k=1): %.4f / %.4f / %.4f\n", frac(in1[0]), frac(in1[1]),
                frac(in1[2]));
    for (int s = 0; s < kUncertaintySourceCount; ++s)
        std::printf("  k=2 without %-11s: %.4f / %.4f / %.4f\n",
                    sourceKey(static_cast<UncertaintySource>(s)).c_str(), frac(without[s][0]),
                    frac(without[s][1]), frac(without[s][2]));
    for (int a = 0; a < 3; ++a) {
        EXPECT_GT(frac(in2[a]), 0.90) << "axis " << a;
        EXPECT_LT(frac(in2[a]), 0.99) << "axis " << a;
        EXPECT_LT(frac(in1[a]), 0.80) << "axis " << a; // the band tells k = 1 from k = 2
        EXPECT_LT(frac(without[static_cast<int>(UncertaintySource::Fixture)][a]), 0.80)
            << "axis " << a; // ... and a U without its dominant source
    }
    ::testing::Test::RecordProperty("coverageX", std::to_string(frac(in2[0])));
    ::testing::Test::RecordProperty("coverageY", std::to_string(frac(in2[1])));
    ::testing::Test::RecordProperty("coverageZ", std::to_string(frac(in2[2])));
}

TEST(ExpandedUncertainty, TheBudgetsPartsAddUpToTheStatedSigma)
{
    Fitted r = simulateAndFit(defaultSession(), 1);
    const FitResult &f = r.fit;
    ASSERT_TRUE(f.exportable()) << f.whyNotExportable();
    const CovarianceBySource &c = f.covarianceBySource;
    ASSERT_TRUE(c.available);
    const auto sum = [](const CovarianceBySource &p) {
        return Mat30(p.noise + p.fixture + p.caliper + p.integration + p.modelError + p.excess);
    };
    EXPECT_LT((sum(c) - f.covariance).norm(), 1e-9 * f.covariance.norm());

    // At raw readings over 0.5–1.5 g, the parts add up to outputSigma², computed by FitResult
    // itself, term by term in one sum.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> mag(0.5, 1.5);
    for (int i = 0; i < 200; ++i) {
        Vec3 fv, raw;
        ASSERT_TRUE(trueReading(r.s, rng, fv, raw));
        ASSERT_TRUE(invertModel(f.model, fv * mag(rng), raw, 1e-9));
        const Vec3 sigma = f.outputSigma(raw);
        const Vec3 total = outputBudget(f, raw).total();
        const Vec3 U = expandedUncertaintyAt(f, raw);
        for (int a = 0; a < 3; ++a) {
            EXPECT_LT(relDiff(total[a], sigma[a] * sigma[a]), 1e-9);
            EXPECT_LT(relDiff(U[a], 2.0 * sigma[a]), 1e-9);
        }
    }

    // Over a shell: the budget is the mean of the parts, so it adds up to (RMS U / 2)²; the
    // records say the same, with fractions adding up to 1.
    const ExpandedUncertainty u = expandedUncertainty(f, r.s.samples);
    ASSERT_TRUE(u.valid) << u.refusal;
    EXPECT_TRUE(u.budgetSplit);
    EXPECT_TRUE(u.exportable);
    EXPECT_TRUE(u.sessionRangeMeasured);
    EXPECT_GE(u.directions, 500);
    for (const UncertaintyShell *shell : {&u.oneG, &u.session})
        for (const AxisUncertainty &a : shell->axis) {
            double total = 0.0, shares = 0.0;
            for (int s = 0; s < kUncertaintySourceCount; ++s) {
                total += a.budget[s];
                shares += a.share(static_cast<UncertaintySource>(s));
            }
            EXPECT_LT(relDiff(total, a.rmsMps2 * a.rmsMps2 / 4.0), 1e-12);
            EXPECT_NEAR(shares, 1.0, 1e-12);
            EXPECT_GE(a.worstMps2, a.rmsMps2);
            EXPECT_TRUE(std::isfinite(a.worstMps2));
        }
    EXPECT_LE(u.session.minG, 1.0);
    EXPECT_GE(u.session.maxG, 1.0);
    const std::vector<ExpandedUncertaintyRecord> recs = expandedUncertaintyRecords(u);
    ASSERT_EQ(recs.size(), 6u);
    for (const ExpandedUncertaintyRecord &rec : recs) {
        double fraction = 0.0, variance = 0.0;
        for (const UncertaintyBudgetEntry &b : rec.budget) {
            fraction += b.fraction;
            variance += b.variance;
        }
        EXPECT_NEAR(fraction, 1.0, 1e-12) << rec.range << " " << rec.axis;
        EXPECT_LT(relDiff(variance, rec.rmsMps2 * rec.rmsMps2 / 4.0), 1e-12);
        EXPECT_NEAR(rec.worstMg, rec.worstMps2 / (1e-3 * f.gravity), 1e-12);
        EXPECT_EQ(rec.budget.size(), 6u); // noise, fixture, caliper, integration, model, excess
    }
    EXPECT_EQ(recs[0].range, "1g");
    EXPECT_EQ(recs[3].range, "session");
    EXPECT_EQ(recs[4].axis, "y");

    const std::vector<std::string> lines = describeExpandedUncertainty(u);
    for (const std::string &l : lines)
        std::printf("%s\n", l.c_str());
    ASSERT_EQ(lines.size(), 10u); // the preamble, then three lines per axis
    EXPECT_EQ(lines[1].rfind("x: U(k=2) at 1 g = ", 0), 0u) << lines[1];
    EXPECT_NE(lines[2].find("fixture placement"), std::string::npos) << lines[2];
    EXPECT_NE(lines[3].find("not in U"), std::string::npos) << lines[3];
    // One sample's noise (about 4 mg for an MPU-6050) is stated, and is not part of U.
    for (int a = 0; a < 3; ++a) {
        EXPECT_GT(u.sampleNoiseSigma[a], 2.0 * kMg);
        EXPECT_LT(u.sampleNoiseSigma[a], 6.0 * kMg);
        EXPECT_GT(u.sampleExpandedWorst[a], u.oneG.axis[a].worstMps2);
    }

    // Not split (as a fit --joint): the whole parameter covariance is one part, the same U.
    FitResult unsplit = f;
    unsplit.covarianceBySource = CovarianceBySource();
    const ExpandedUncertainty v = expandedUncertainty(unsplit, r.s.samples);
    ASSERT_TRUE(v.valid);
    EXPECT_FALSE(v.budgetSplit);
    for (int a = 0; a < 3; ++a) {
        EXPECT_LT(relDiff(v.oneG.axis[a].rmsMps2, u.oneG.axis[a].rmsMps2), 1e-9);
        EXPECT_LT(relDiff(v.oneG.axis[a].worstMps2, u.oneG.axis[a].worstMps2), 1e-9);
    }
    EXPECT_GT(v.oneG.axis[0].share(UncertaintySource::Parameters), 0.9);
    EXPECT_EQ(expandedUncertaintyRecords(v)[0].budget.size(), 2u); // parameters, model

    // Robust weights below 1 (a caliper reading off by 100 mm): the parts still add up.
    r.s.info.trials[4].distanceMm += 100.0;
    FitOptions robust;
    robust.robust = true;
    const FitResult w = fitSession(r.s.info, r.s.samples, robust);
    ASSERT_TRUE(w.determined);
    EXPECT_LT(w.trials[4].weight, 0.5);
    EXPECT_LT((sum(w.covarianceBySource) - w.covariance).norm(), 1e-9 * w.covariance.norm());
}

TEST(ExpandedUncertainty, EachSourcesShareFollowsThatSource)
{
    // The default session (measured: fixture 94 %, noise 3 %, model 3 % of u_c² at 1 g).
    const Fitted d = simulateAndFit(defaultSession(), 3);
    const ExpandedUncertainty ud = expandedUncertainty(d.fit, d.s.samples);
    ASSERT_TRUE(ud.valid) << ud.refusal;
    EXPECT_GT(shareAt1g(ud, UncertaintySource::Fixture), 0.8);
    EXPECT_LT(shareAt1g(ud, UncertaintySource::Caliper), 1e-3); // 0.02 mm against ~30 mm noise
    EXPECT_EQ(shareAt1g(ud, UncertaintySource::Excess), 0.0);
    EXPECT_EQ(shareAt1g(ud, UncertaintySource::Parameters), 0.0);

    // The caliper: a quiet part (ADXL355) and a 0.5 mm caliper, stated as such: measured 14 %;
    // the same session with the caliper stated as 0.001 mm: 0.
    {
        sim::SessionSimOptions so = defaultSession("adxl355");
        so.bench.caliperSigmaMm = 0.5;
        FitOptions o;
        o.caliperSigmaMm = 0.5;
        const Fitted c = simulateAndFit(so, 3, o);
        const ExpandedUncertainty uc = expandedUncertainty(c.fit, c.s.samples);
        ASSERT_TRUE(uc.valid) << uc.refusal;
        EXPECT_GT(shareAt1g(uc, UncertaintySource::Caliper), 0.05);
        o.caliperSigmaMm = 0.001;
        const FitResult tiny = fitSession(c.s.info, c.s.samples, o);
        const ExpandedUncertainty ut = expandedUncertainty(tiny, c.s.samples);
        ASSERT_TRUE(ut.valid) << ut.refusal;
        EXPECT_LT(shareAt1g(ut, UncertaintySource::Caliper), 1e-3);
    }

    // The fixture: no placement error, and the fixture precision given as 0 (the estimator
    // keeps 0.001°): measured 0.07 %, and U falls to an eighth.
    {
        sim::SessionSimOptions so = defaultSession();
        so.bench.placementErrorDeg = 0.0;
        FitOptions o;
        o.fixturePrecisionDeg = 0.0;
        const Fitted p = simulateAndFit(so, 3, o);
        const ExpandedUncertainty up = expandedUncertainty(p.fit, p.s.samples);
        ASSERT_TRUE(up.valid) << up.refusal;
        EXPECT_LT(shareAt1g(up, UncertaintySource::Fixture), 0.01);
        EXPECT_LT(worstAt1g(up), worstAt1g(ud) / 3.0);
    }

    // Residuals larger than the noise model says (a NoiseModel stating half the MPU-6050's
    // noise): the covariance is scaled by χ²/dof and the scaling is its own part (measured 56 %).
    {
        FitOptions o;
        o.noise = NoiseModel{Vec3::Constant(3.0), Vec3::Zero()}; // 30 counts per sample at 100 Hz
        const FitResult s = fitSession(d.s.info, d.s.samples, o);
        ASSERT_TRUE(s.covarianceScaled);
        const ExpandedUncertainty us = expandedUncertainty(s, d.s.samples);
        ASSERT_TRUE(us.valid) << us.refusal;
        EXPECT_GT(shareAt1g(us, UncertaintySource::Excess), 0.2);
    }

    // Model error: a linear fit of the (quadratic) part leaves its quadratic terms unmodelled
    // (measured 96 %).
    {
        FitOptions o;
        o.model = ModelChoice::Linear;
        const FitResult lin = fitSession(d.s.info, d.s.samples, o);
        const ExpandedUncertainty ul = expandedUncertainty(lin, d.s.samples);
        ASSERT_TRUE(ul.valid) << ul.refusal;
        EXPECT_GT(shareAt1g(ul, UncertaintySource::Model), 0.5);
    }
}

TEST(ExpandedUncertainty, AnUndeterminedCombinationGetsNoFiniteSmallU)
{
    const sim::SessionSimOptions so = defaultSession();
    FitOptions linear;
    linear.model = ModelChoice::Linear;
    // Every combination counts as determined, however faint. (Built, not copied from `linear`:
    // GCC 12 at -O1 with ASan takes the copy of its empty std::optional for a read of
    // uninitialised memory, -Wmaybe-uninitialized.)
    FitOptions lifted;
    lifted.model = ModelChoice::Linear;
    lifted.determinationTolMps2 = 1e9;
    lifted.determinationFloorMps2 = 1e9;

    // One placement: scale and bias are not separated. Refused, U infinite, no records.
    const Fitted one = simulateAndFit(so, 3, linear, oneRailPlan());
    ASSERT_FALSE(one.fit.determined);
    const ExpandedUncertainty u = expandedUncertainty(one.fit, one.s.samples);
    EXPECT_FALSE(u.valid);
    EXPECT_NE(u.refusal.english().find("not determined"), std::string::npos) << u.refusal;
    EXPECT_TRUE(std::isinf(worstAt1g(u)));
    EXPECT_TRUE(std::isinf(u.sampleExpandedWorst[0]));
    EXPECT_TRUE(expandedUncertaintyRecords(u).empty());
    ASSERT_EQ(describeExpandedUncertainty(u).size(), 1u);
    EXPECT_EQ(describeExpandedUncertainty(u)[0].rfind("No expanded uncertainty", 0), 0u);
    EXPECT_TRUE(std::isinf(expandedUncertaintyAt(one.fit, Vec3(0.0, 0.0, 16384.0))[2]));

    // The same data with the determination limits lifted: the estimator fits it anyway, but its
    // information has a zero direction, which the solver's pseudo-inverse would state as known
    // perfectly. Refused.
    const FitResult forced = fitSession(one.s.info, one.s.samples, lifted);
    ASSERT_TRUE(forced.determined);
    const ExpandedUncertainty uf = expandedUncertainty(forced, one.s.samples);
    EXPECT_FALSE(uf.valid);
    EXPECT_NE(uf.refusal.english().find("not seen by the data at all"), std::string::npos)
        << uf.refusal;
    EXPECT_TRUE(std::isinf(worstAt1g(uf)));

    // Near-singular: the 24 face slides alone, the limits lifted: the estimator fits the full
    // quadratic model from the slides' faint view of A and of the '1 g sphere'. U is finite but
    // several times the recommended plan's (measured 11.7–18.7 mg against 2.9–3.0 mg) and still
    // covers the truth (0.98). Imprecision is never what stops it (docs/physics.md,
    // "Consistency"): when it is not exportable, a consistency check is why, and its Table 1 line
    // says it is above the paper's.
    const std::vector<PlannedTrial> rec = recommendedPlan();
    const std::vector<PlannedTrial> faces(rec.begin(), rec.begin() + 24);
    FitOptions auto_;
    auto_.determinationTolMps2 = 1e9;
    auto_.determinationFloorMps2 = 1e9;
    auto_.model = ModelChoice::Auto;
    int covered = 0, points = 0;
    for (std::uint64_t seed = 2; seed <= 5; ++seed) {
        const Fitted n = simulateAndFit(so, seed, auto_, faces);
        ASSERT_TRUE(n.fit.determined);
        EXPECT_EQ(n.fit.variant, ModelVariant::Quadratic);
        EXPECT_EQ(n.fit.whyNotExportable().find("Table 1"), std::string::npos)
            << n.fit.whyNotExportable();
        EXPECT_NE(n.fit.tableOneComparison.find("above the paper's Table 1"), std::string::npos)
            << n.fit.tableOneComparison;
        const ExpandedUncertainty un = expandedUncertainty(n.fit, n.s.samples);
        ASSERT_TRUE(un.valid) << un.refusal;
        EXPECT_EQ(un.exportable, n.fit.exportable());
        const Fitted full = simulateAndFit(so, seed);
        const double reference = worstAt1g(expandedUncertainty(full.fit, full.s.samples));
        std::printf("seed %d: face slides only, U worst %.2f mg; recommended plan %.2f mg\n",
                    static_cast<int>(seed), worstAt1g(un) / kMg, reference / kMg);
        EXPECT_GT(worstAt1g(un), 3.0 * reference);
        std::mt19937_64 rng(seed);
        for (int i = 0; i < 200; ++i) {
            Vec3 f, raw;
            ASSERT_TRUE(trueReading(n.s, rng, f, raw));
            const Vec3 err = (n.fit.model.apply(raw) - f).cwiseAbs();
            const Vec3 U = expandedUncertaintyAt(n.fit, raw);
            for (int a = 0; a < 3; ++a) {
                covered += err[a] <= U[a];
                ++points;
            }
        }
    }
    std::printf("face slides only: %.3f of the true errors within U\n",
                static_cast<double>(covered) / points);
    EXPECT_GT(static_cast<double>(covered) / points, 0.9);
}

} // namespace tst_expanded_uncertainty
