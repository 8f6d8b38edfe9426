// Rest / motion segmentation on hand-built streams with known structure.
#include "core/calib/plan.h"
#include "core/signal/rail_displacement.h"
#include "core/signal/segment.h"
#include "core/sim/bench.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_segment {

using namespace accelcal;

/// 100 Hz stream, +z up, noise 4 counts: `script` is a list of (seconds, slide?) steps.
struct Stream
{
    SampleSeries s;
    sim::Bench bench;
    explicit Stream(double noise = 4.0)
        : bench(sim::VirtualSensor(truth(noise), 7), sim::BenchOptions{}, 11)
    {
    }
    static sim::SensorTruth truth(double noise)
    {
        sim::SensorTruth t;
        t.model = SensorModel::ideal(16384.0, 9.80665);
        t.noiseSigma = Vec3::Constant(noise);
        t.quantum = 1.0;
        return t;
    }
    void rest(double sec) { bench.generate(bench.now() + sec, s); }
    void slide(double mm, double sec)
    {
        bench.startSlide(mm, sec);
        bench.generate(bench.now() + sec, s);
    }
    /// The protocol: 2 s rest, a 150 mm slide over 2 s, 2 s rest (the slide spans 2.0–4.0 s).
    void standardTrial()
    {
        rest(2.0);
        slide(150, 2.0);
        rest(2.0);
    }
    Trial trial(TrialKind kind, double b, double e) const
    {
        Trial t;
        t.id = "t";
        t.kind = kind;
        t.tBegin = b;
        t.tEnd = e;
        t.distanceMm = 150;
        return t;
    }
};

TEST(Segment, FindsRestMotionRestAndTheRestNoise)
{
    Stream st;
    st.standardTrial();
    const Segmentation seg = segmentTrial(st.s, st.trial(TrialKind::Slide, 0.0, 5.99));
    ASSERT_TRUE(seg.ok) << seg.reason;
    // The motion (2.0–4.0 s) lies inside the padded integration span (padS + padFraction × the
    // detected length on each side, at most 0.15 + 0.25 × 2 s); the rests are outside it.
    EXPECT_LE(st.s.t[seg.motion.begin], 2.0);
    EXPECT_GE(st.s.t[seg.motion.end - 1], 4.0);
    EXPECT_GT(st.s.t[seg.motion.begin], 1.3 - 0.25);
    EXPECT_LT(st.s.t[seg.motion.end - 1], 4.7 + 0.25);
    EXPECT_LE(st.s.t[seg.detected.begin], 2.2);
    EXPECT_GE(st.s.t[seg.detected.end - 1], 3.8);
    EXPECT_GE(seg.restBefore.size(), 100u);
    EXPECT_GE(seg.restAfter.size(), 100u);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(seg.restSigma[i], 4.0, 0.4); // white noise of 4 counts (plus quantisation)
}

TEST(Segment, RejectsAWindowWithoutMotion)
{
    Stream st;
    st.rest(5.0);
    const Segmentation seg = segmentTrial(st.s, st.trial(TrialKind::Slide, 0.0, 4.9));
    EXPECT_FALSE(seg.ok);
    EXPECT_NE(seg.reason.english().find("no motion found between t = 0.00 and 4.90 s"),
              std::string::npos)
        << seg.reason;
}

TEST(Segment, RejectsMotionTouchingEitherEdge)
{
    Stream st;
    st.standardTrial();
    Segmentation seg = segmentTrial(st.s, st.trial(TrialKind::Slide, 2.3, 5.9));
    EXPECT_FALSE(seg.ok);
    EXPECT_NE(seg.reason.english().find("touches the start of the window (t = 2.30 s)"),
              std::string::npos)
        << seg.reason;
    seg = segmentTrial(st.s, st.trial(TrialKind::Slide, 0.0, 3.5));
    EXPECT_FALSE(seg.ok);
    EXPECT_NE(seg.reason.english().find("touches the end of the window"), std::string::npos)
        << seg.reason;
}

TEST(Segment, RejectsTooShortRests)
{
    Stream st;
    st.standardTrial();
    const Segmentation seg = segmentTrial(st.s, st.trial(TrialKind::Slide, 1.55, 5.9));
    EXPECT_FALSE(seg.ok);
    EXPECT_NE(seg.reason.english().find("no rest before the slide"), std::string::npos)
        << seg.reason;
}

TEST(Segment, RejectsTwoSeparateBursts)
{
    Stream st;
    st.rest(2.0);
    st.slide(100, 1.5);
    st.rest(1.5);
    st.slide(100, 1.5);
    st.rest(2.0);
    const Segmentation seg = segmentTrial(st.s, st.trial(TrialKind::Slide, 0.0, 8.4));
    EXPECT_FALSE(seg.ok);
    EXPECT_NE(seg.reason.english().find("two separate motion bursts"), std::string::npos)
        << seg.reason;
}

TEST(Segment, APushACruiseAndABrakeAreOneSlide)
{
    // Accelerate, coast at constant speed for 1.5 s (no acceleration: looks like rest to the
    // variance), brake: one slide, since the carriage never stopped.
    const Stream st;
    SampleSeries s;
    const double g = 9.80665;
    const double dt = 0.01;
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n(0.0, 4.0);
    auto push = [&](double time, double a) {
        const Vec3 f(a, 0.0, g);
        Vec3 e = f * (16384.0 / g);
        for (int i = 0; i < 3; ++i)
            e[i] = std::round(e[i] + n(rng));
        s.push(time, e);
    };
    double time = 0.0;
    for (; time < 2.0; time += dt)
        push(time, 0.0);
    for (double u = 0.0; u < 0.5; u += dt, time += dt)
        push(time, 0.4 * std::sin(3.14159265358979 * u / 0.5)); // accelerate
    for (double u = 0.0; u < 1.5; u += dt, time += dt)
        push(time, 0.0); // cruise
    for (double u = 0.0; u < 0.5; u += dt, time += dt)
        push(time, -0.4 * std::sin(3.14159265358979 * u / 0.5)); // brake
    for (double u = 0.0; u < 2.0; u += dt, time += dt)
        push(time, 0.0);
    const Segmentation seg = segmentTrial(s, st.trial(TrialKind::Slide, 0.0, time - 0.05));
    ASSERT_TRUE(seg.ok) << seg.reason;
    EXPECT_LE(s.t[seg.motion.begin], 2.0);
    EXPECT_GE(s.t[seg.motion.end - 1], 4.5);
}

TEST(Segment, StaticTrialMustBeStillAndNamesTheSpan)
{
    Stream st;
    st.rest(3.0);
    EXPECT_TRUE(segmentTrial(st.s, st.trial(TrialKind::Static, 0.0, 2.9)).ok);
    st.slide(50, 0.6);
    st.rest(3.0);
    const Segmentation seg = segmentTrial(st.s, st.trial(TrialKind::Static, 0.0, 6.5));
    EXPECT_FALSE(seg.ok);
    EXPECT_NE(seg.reason.english().find("not still: motion at t = "), std::string::npos)
        << seg.reason;
}

TEST(Segment, NoiseFreeDataStillSegments)
{
    Stream st(0.0);
    sim::BenchOptions exact;
    exact.jitter = 0.0;
    st.bench = sim::Bench(sim::VirtualSensor(Stream::truth(0.0), 1), exact, 1);
    st.standardTrial();
    const Segmentation seg = segmentTrial(st.s, st.trial(TrialKind::Slide, 0.0, 5.99));
    ASSERT_TRUE(seg.ok) << seg.reason;
    EXPECT_LE(st.s.t[seg.motion.begin], 2.0);
    EXPECT_GE(st.s.t[seg.motion.end - 1], 4.0);
}

TEST(Segment, AWindowEndingInMotionAtTheLastSampleReadsNothingBeyondIt)
{
    // Found by fuzz_segment (tests/fuzz/seeds/segment/crash-window-at-recording-end): merging
    // the bursts of a slide across its cruise integrated the last sample with t[i + 1], one past
    // the recording when the window ends there in motion. Replayed here with the clock's next
    // step or garbage parked just past the end (pushed, then popped: the vectors keep it in their
    // spare capacity): the result must not depend on it.
    std::vector<Segmentation> results;
    for (const double beyond : {0.01, 1e9}) {
        // 2 s rest, then along x: +2000 counts for 0.3 s, a 2 s cruise, −2000 for 0.3 s (the
        // recording ends in the deceleration).
        std::mt19937 rng(2);
        std::normal_distribution<double> noise(0.0, 4.0);
        SampleSeries s;
        for (int i = 0; i < 460; ++i) {
            const double x = i < 200 ? 0.0 : i < 230 ? 2000.0 : i < 430 ? 0.0 : -2000.0;
            s.push(0.01 * i, Vec3(x + noise(rng), noise(rng), 16384.0 + noise(rng)));
        }
        Trial trial;
        trial.id = "t";
        trial.tBegin = 0.0;
        trial.tEnd = s.t.back();
        trial.distanceMm = 150;
        s.reserve(s.size() + 1);
        s.push(s.t.back() + beyond, s.e.back());
        s.t.pop_back();
        s.e.pop_back();
        results.push_back(segmentTrial(s, trial));
    }
    EXPECT_FALSE(results[0].ok) << "the slide has no rest after it";
    EXPECT_EQ(results[0].reason.english(), results[1].reason.english());
    EXPECT_EQ(results[0].detected.begin, results[1].detected.begin);
    EXPECT_EQ(results[0].detected.end, results[1].detected.end);
}

TEST(RailDisplacement, TheLiveCheckCoversEveryHonestSlideOfAnMpu6050AndCatchesWrongReadings)
{
    // The wizard's caliper check (trial_page.cpp, caliperToleranceMm: the largest of 20 %, 10 mm
    // and 4.5σ_x around the corrected displacement). On drawn MPU-6050s (65.5 counts,
    // ±3 % sensitivity, ±2 % cross-axis, 0.3° placement), every operator, every pose of the
    // recommended plan: an honest reading always passes, a reading ×2 or ×0.5 almost never does
    // (a slow 50 mm slide is integrated over ~4 s: σ_x ≈ 9 mm, and 25 mm can be within 4.5σ).
    const std::vector<PlannedTrial> plan = recommendedPlan();
    int slides = 0, within2Sigma = 0, wrongCaught = 0, wrongTried = 0;
    double worstZ = 0.0;
    for (sim::OperatorKind op :
         {sim::OperatorKind::Gentle, sim::OperatorKind::Brisk, sim::OperatorKind::Rough})
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            sim::Bench bench(sim::VirtualSensor(sim::randomTruth(sim::TruthOptions{}, seed), seed),
                             sim::handBuiltBench(), seed + 100);
            std::mt19937_64 rng(seed);
            for (const PlannedTrial &p : plan) {
                if (p.kind != TrialKind::Slide)
                    continue;
                SCOPED_TRACE(sim::operatorName(op) + " seed " + std::to_string(seed) + " " + p.id);
                SampleSeries s;
                bench.setPose(p.placement.R);
                const double t0 = bench.now();
                bench.generate(t0 + std::uniform_real_distribution<double>(1.2, 3.0)(rng), s);
                bench.startSlide(op, p.distanceMm, p.durationS);
                while (bench.moving())
                    bench.generate(bench.now() + 0.1, s);
                bench.generate(bench.now() + 1.3, s);
                Trial t;
                t.id = p.id;
                t.kind = TrialKind::Slide;
                t.placement = p.placement;
                t.tBegin = s.t.front();
                t.tEnd = s.t.back();
                const Segmentation seg = segmentTrial(s, t);
                ASSERT_TRUE(seg.ok) << seg.reason;
                const RailDisplacement d =
                    railDisplacement(s, seg, p.placement.R, 9.80665 / 16384.0);
                const double truth = bench.lastCaliperMm();
                const double err = std::abs(d.mm.x() - truth);
                const double tol = caliperToleranceMm(d.mm.x(), d.sigmaMm.x());
                EXPECT_LE(err, tol) << "σ " << d.sigmaMm.x() << " T " << d.durationS;
                // Noise alone (the nominal scale's 3 % aside) is mostly within 2σ.
                within2Sigma += err <= 2.0 * d.sigmaMm.x() + 0.03 * truth;
                worstZ = std::max(worstZ, err / d.sigmaMm.x());
                for (double wrong : {2.0 * truth, 0.5 * truth}) {
                    ++wrongTried;
                    wrongCaught += std::abs(d.mm.x() - wrong) > tol;
                }
                ++slides;
            }
        }
    EXPECT_GT(slides, 200);
    EXPECT_GT(within2Sigma, 0.9 * slides);
    EXPECT_GE(wrongCaught, 0.99 * wrongTried) << "of " << wrongTried;
    std::cout << slides << " slides, " << within2Sigma << " within 2σ + 3 %, worst |err|/σ "
              << worstZ << ", wrong readings caught " << wrongCaught << "/" << wrongTried << "\n";
}

} // namespace tst_segment
