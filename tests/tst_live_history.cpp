// The live view's history: min/max decimation against a brute-force scan, bounded output
// regardless of history length, O(1) statistics against a direct computation, dropping the
// oldest half, the calibrated channels, and the live stillness detector on simulated data.
#include "core/signal/sample_history.h"
#include "core/signal/stillness.h"

#include "adapters/acquire/recorder.h"
#include "core/io/samples_csv.h"
#include "core/model/session.h"
#include "core/sim/bench.h"
#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_live_history {

using namespace accelcal;

SampleHistory noisyHistory(std::size_t n, unsigned seed = 3)
{
    SampleHistory h;
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 50.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) * 1e-3;
        h.append(t, Vec3(g(rng) + 1000.0 * std::sin(t), g(rng), 16384.0 + g(rng)));
    }
    return h;
}

TEST(LiveHistory, DecimationKeepsEveryExtremeOfEveryColumn)
{
    const SampleHistory h = noisyHistory(100003);
    for (const auto &[i0, i1, cols] : std::vector<std::tuple<std::size_t, std::size_t, int>>{
             {0, 100003, 700}, {12345, 54321, 300}, {99000, 100003, 800}, {17, 2000, 100}}) {
        for (int c = 0; c < 3; ++c) {
            std::vector<ChartPoint> pts;
            h.channel(c).decimate(h.times(), i0, i1, cols, pts);
            // Bounded: at most two points per column plus the unaligned edges.
            EXPECT_LE(pts.size(), static_cast<std::size_t>(4 * cols + 64));
            // Time order, and the global min and max of the range are present exactly.
            double lo = 1e300, hi = -1e300;
            for (std::size_t i = i0; i < i1; ++i) {
                lo = std::min(lo, h.channel(c).value(i));
                hi = std::max(hi, h.channel(c).value(i));
            }
            double plo = 1e300, phi = -1e300;
            for (std::size_t k = 0; k < pts.size(); ++k) {
                if (k > 0) {
                    EXPECT_LE(pts[k - 1].t, pts[k].t);
                }
                EXPECT_GE(pts[k].t, h.t(i0));
                EXPECT_LE(pts[k].t, h.t(i1 - 1));
                plo = std::min(plo, pts[k].v);
                phi = std::max(phi, pts[k].v);
            }
            EXPECT_EQ(plo, lo);
            EXPECT_EQ(phi, hi);
            // The envelope covers every sample: within one column's time of any sample
            // there are points at or below and at or above it.
            const double column = (h.t(i1 - 1) - h.t(i0)) / cols;
            std::size_t from = 0;
            for (std::size_t i = i0; i < i1; i += 7) {
                const double ti = h.t(i), vi = h.channel(c).value(i);
                while (from < pts.size() && pts[from].t < ti - column)
                    ++from;
                bool below = false, above = false;
                for (std::size_t k = from; k < pts.size() && pts[k].t <= ti + column; ++k) {
                    below |= pts[k].v <= vi;
                    above |= pts[k].v >= vi;
                }
                ASSERT_TRUE(below && above) << "sample " << i << " channel " << c;
            }
        }
    }
}

TEST(LiveHistory, OutputSizeDoesNotGrowWithHistory)
{
    std::size_t sizes[3];
    int k = 0;
    for (std::size_t n : {1000u * 10, 100000u, 600000u}) {
        const SampleHistory h = noisyHistory(n);
        std::vector<ChartPoint> pts;
        h.channel(0).decimate(h.times(), 0, h.size(), 800, pts);
        sizes[k++] = pts.size();
    }
    EXPECT_LE(sizes[2], 4u * 800u + 64u);
    EXPECT_LE(sizes[1], 4u * 800u + 64u);
    // Fewer samples than pixels: every sample is drawn.
    const SampleHistory small = noisyHistory(500);
    std::vector<ChartPoint> pts;
    small.channel(1).decimate(small.times(), 0, small.size(), 800, pts);
    EXPECT_EQ(pts.size(), 500u);
}

TEST(LiveHistory, StatisticsMatchADirectComputation)
{
    const SampleHistory h = noisyHistory(50000);
    for (const auto &[i0, i1] : std::vector<std::pair<std::size_t, std::size_t>>{
             {0, 50000}, {49990, 50000}, {1234, 40000}}) {
        for (int c = 0; c < 3; ++c) {
            double m = 0.0;
            for (std::size_t i = i0; i < i1; ++i)
                m += h.channel(c).value(i);
            m /= static_cast<double>(i1 - i0);
            double v = 0.0, lo = 1e300, hi = -1e300;
            for (std::size_t i = i0; i < i1; ++i) {
                const double d = h.channel(c).value(i) - m;
                v += d * d;
                lo = std::min(lo, h.channel(c).value(i));
                hi = std::max(hi, h.channel(c).value(i));
            }
            const double sd = std::sqrt(v / static_cast<double>(i1 - i0 - 1));
            const RangeStats s = h.channel(c).stats(i0, i1);
            EXPECT_NEAR(s.mean, m, 1e-9 * (1.0 + std::abs(m)));
            EXPECT_NEAR(s.sigma, sd, 1e-6 * sd);
            EXPECT_EQ(s.min, lo);
            EXPECT_EQ(s.max, hi);
        }
    }
}

TEST(LiveHistory, DropsTheOldestHalfAtCapacityAndRestartsOnANewTimeline)
{
    SampleHistory h(4096);
    for (int i = 0; i < 5000; ++i)
        h.append(i * 0.01, Vec3(i, -i, 2 * i));
    EXPECT_LT(h.size(), 4096u);
    EXPECT_EQ(h.dropped() + h.size(), 5000u);
    EXPECT_EQ(h.channel(0).value(h.size() - 1), 4999.0);
    const RangeStats s = h.channel(2).stats(0, h.size());
    EXPECT_EQ(s.max, 2 * 4999.0);
    EXPECT_EQ(s.min, 2.0 * static_cast<double>(h.dropped()));
    h.append(1.0, Vec3::Zero()); // earlier than the last sample: another device's clock
    EXPECT_EQ(h.size(), 1u);
}

TEST(LiveHistory, CalibratedChannelsApplyTheModelToTheWholeHistory)
{
    SampleHistory h = noisyHistory(1000);
    const SensorModel m = SensorModel::ideal(16384.0, 9.80665);
    h.setModel(m);
    h.append(5.0, Vec3(0, 0, 16384.0));
    ASSERT_EQ(h.channel(5).size(), h.size());
    EXPECT_NEAR(h.channel(5).value(h.size() - 1), 9.80665, 1e-12);
    EXPECT_NEAR(h.channel(3).value(10), m.apply(h.raw(10)).x(), 1e-12);
    h.setModel(std::nullopt);
    EXPECT_EQ(h.channel(5).size(), 0u);
}

/// The live lamp on a simulated bench fed in GUI-sized batches, with the trial page's rules:
/// "still for ≥ 1.2 s" after a slide ends the trial window.
struct LiveBench
{
    static constexpr double kHoldS = 1.2; // TrialPage's rest after the slide

    explicit LiveBench(std::uint64_t seed)
        : bench(sim::VirtualSensor(sim::randomTruth(sim::TruthOptions{}, seed), seed + 1),
                sim::handBuiltBench(), seed + 2)
    {
    }

    /// Runs until `until`; calls `watch` after every batch.
    template <class Watch> void run(double until, Watch watch)
    {
        while (bench.now() < until) {
            SampleSeries s;
            bench.generate(std::min(until, bench.now() + batchS), s);
            for (std::size_t i = 0; i < s.size(); ++i)
                h.append(s.t[i], s.e[i]);
            still.update(h);
            watch();
        }
    }
    void run(double until)
    {
        run(until, [] {});
    }
    bool held() const { return still.isStill() && still.stillForS() >= kHoldS; }

    sim::Bench bench;
    double batchS = 0.05; // 20 batches per device second
    SampleHistory h;
    StillnessDetector still;
};

TEST(LiveStillness, SeesEverySlideOfEveryOperatorAtMpu6050NoiseAndNeverEndsOneEarly)
{
    // The wizard's sequence on a drawn MPU-6050 (65.5 counts): rest, slide, "still for 1.2 s".
    // The variance alone cannot see a gentle slide at this noise; the mean deviation must. Per
    // seed: motion is seen during the slide, the hold never completes before the slide (knock
    // included) has ended, and it completes within 1.2 s + 1.5 s of the end.
    int slides = 0;
    for (sim::OperatorKind op :
         {sim::OperatorKind::Gentle, sim::OperatorKind::Brisk, sim::OperatorKind::Rough})
        for (std::uint64_t seed = 1; seed <= 12; ++seed) {
            SCOPED_TRACE(sim::operatorName(op) + " seed " + std::to_string(seed));
            LiveBench lb(seed);
            lb.bench.setPose(Mat3::Identity());
            lb.run(3.0);
            ASSERT_TRUE(lb.held()) << "rest not seen: z " << lb.still.lastDeviation();
            const double t0 = lb.bench.now();
            // 50–300 mm as the plans ask; the operator takes its own time.
            const double mm = 50.0 + 250.0 * static_cast<double>(seed % 6) / 5.0;
            lb.bench.startSlide(op, mm, 2.0);
            double heldAt = -1.0, movingUntil = t0;
            lb.run(t0 + 8.0, [&] {
                if (lb.bench.moving())
                    movingUntil = lb.bench.now();
                if (lb.held() && heldAt < 0.0 && lb.still.lastMotionT() > t0)
                    heldAt = lb.still.now();
            });
            EXPECT_GT(lb.still.lastMotionT(), t0) << "the slide was never seen";
            ASSERT_GT(heldAt, 0.0) << "never still after the slide";
            EXPECT_GT(heldAt, movingUntil + 0.5) << "the hold completed while the carriage moved";
            EXPECT_LT(heldAt, movingUntil + LiveBench::kHoldS + 1.5);
            ++slides;
        }
    EXPECT_EQ(slides, 36);
}

TEST(LiveStillness, LearnsANewPoseAndRaisesNoFalseMotionInLongRests)
{
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        LiveBench lb(seed);
        lb.run(2.0);
        // A new mounting moves the mean for good: rest is learnt again within adoptS + hold.
        Mat3 R;
        std::string why;
        ASSERT_TRUE(placementFromUpAlong("+x", "+y", R, why)) << why;
        lb.bench.setPose(R);
        const double tPose = lb.bench.now();
        double heldAt = -1.0;
        lb.run(tPose + 6.0, [&] {
            if (heldAt < 0.0 && lb.held())
                heldAt = lb.still.now();
        });
        ASSERT_GT(heldAt, 0.0) << "the new pose was never learnt";
        EXPECT_LT(heldAt - tPose, 3.5);
        // Two minutes of rest: never "moving" (χ²₃ > 30 has p ≈ 1e-6 per window).
        const double quietFrom = lb.bench.now();
        lb.run(quietFrom + 120.0);
        EXPECT_LT(lb.still.lastMotionT(), quietFrom) << "false motion in a rest";
        EXPECT_TRUE(lb.held());
    }
}

TEST(RecorderContinuation, AStreamWhoseClockRestartedContinuesAfterTheOldSamples)
{
    const std::string dir = test::scratchDir();
    const std::string path = dir + "/samples.csv";
    acquire::Recorder rec;
    std::string error;
    ASSERT_TRUE(rec.open(path, error)) << error;
    std::vector<parse::Sample> old(101);
    for (int i = 0; i <= 100; ++i)
        old[static_cast<std::size_t>(i)].t = 0.01 * i; // 0 .. 1 s
    rec.append(old.data(), old.size());
    rec.beginContinuation();
    std::vector<parse::Sample> fresh(50);
    for (int i = 0; i < 50; ++i)
        fresh[static_cast<std::size_t>(i)].t = 0.2 + 0.01 * i; // the device restarted
    rec.append(fresh.data(), fresh.size());
    EXPECT_DOUBLE_EQ(rec.timeOffset(), 1.0 + 1.0 - 0.2);
    rec.close();
    const SampleSeries s = readSamplesCsv(path).samples;
    ASSERT_EQ(s.size(), 151u);
    for (std::size_t i = 1; i < s.size(); ++i)
        ASSERT_GT(s.t[i], s.t[i - 1]) << i;
    EXPECT_DOUBLE_EQ(s.t[101], 2.0);
    ASSERT_EQ(s.gaps.size(), 1u);
    EXPECT_DOUBLE_EQ(s.gaps[0], 1.0);
    // A clock that did not restart is not shifted (only a gap is marked).
    acquire::Recorder rec2;
    ASSERT_TRUE(rec2.open(dir + "/b.csv", error));
    rec2.append(old.data(), old.size());
    rec2.beginContinuation();
    for (parse::Sample &f : fresh)
        f.t += 5.0;
    rec2.append(fresh.data(), fresh.size());
    EXPECT_EQ(rec2.timeOffset(), 0.0);
}

} // namespace tst_live_history
