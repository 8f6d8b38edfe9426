#include "core/base/input_error.h"
#include "core/calib/static_intervals.h"
#include "core/model/constants.h"
#include "support/static_sim.h"

#include <gtest/gtest.h>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_static_intervals {

using namespace accelcal;

struct Sim
{
    SampleSeries samples;
    std::vector<std::pair<double, double>> holds;
};

Sim simulate(int poses, const test::RecordingPlan &plan, unsigned seed = 7)
{
    std::mt19937 rng(seed);
    Sim s;
    s.samples = test::simulateRecording(test::typicalTruth(kStandardGravity),
                                        test::randomRotations(poses, rng), kStandardGravity, plan,
                                        rng, s.holds);
    return s;
}

StaticDetectionSettings settingsFor(const test::RecordingPlan &plan)
{
    StaticDetectionSettings s;
    s.initStaticSeconds = plan.restSeconds;
    return s;
}

std::string refusal(const SampleSeries &s, const StaticDetectionSettings &set)
{
    try {
        detectStaticIntervals(s, set);
    } catch (const InputError &e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(StaticIntervals, FindsEveryPoseInsideItsTrueHold)
{
    const test::RecordingPlan plan;
    const Sim sim = simulate(12, plan);
    const StaticDetection d = detectStaticIntervals(sim.samples, settingsFor(plan));
    ASSERT_EQ(d.intervals.size(), sim.holds.size());
    EXPECT_TRUE(d.intervals.front().initialRest);
    for (std::size_t i = 0; i < d.intervals.size(); ++i) {
        const StaticInterval &iv = d.intervals[i];
        // Never a moving sample inside a pose, and most of the hold used.
        EXPECT_GE(iv.tBegin, sim.holds[i].first - 1e-9) << "pose " << i;
        EXPECT_LE(iv.tEnd, sim.holds[i].second + 1e-9) << "pose " << i;
        EXPECT_GT(iv.duration(), (sim.holds[i].second - sim.holds[i].first) - 1.2) << "pose " << i;
        EXPECT_FALSE(i > 0 && iv.initialRest);
    }
    // The rest noise estimate matches the simulated noise: 3 axes × (σ² + 1/12 quantisation).
    EXPECT_NEAR(d.restMedianVariance, 3.0 * (4.0 + 1.0 / 12.0), 1.5);
}

TEST(StaticIntervals, SameIntervalsUnderModerateThresholdChanges)
{
    const test::RecordingPlan plan;
    const Sim sim = simulate(10, plan, 11);
    for (double factor : {1.8, 2.5, 4.0, 8.0}) {
        StaticDetectionSettings s = settingsFor(plan);
        s.thresholdFactor = factor;
        EXPECT_EQ(detectStaticIntervals(sim.samples, s).intervals.size(), sim.holds.size())
            << "factor " << factor;
    }
}

TEST(StaticIntervals, HoldsShorterThanTheMinimumAreDropped)
{
    test::RecordingPlan plan;
    plan.holdSeconds = 1.5;
    const Sim sim = simulate(6, plan, 3);
    StaticDetectionSettings s = settingsFor(plan);
    s.minDurationSeconds = 2.0;
    const StaticDetection d = detectStaticIntervals(sim.samples, s);
    ASSERT_EQ(d.intervals.size(), 1u);
    EXPECT_TRUE(d.intervals.front().initialRest);
}

TEST(StaticIntervals, RecorderGapSplitsAnInterval)
{
    test::RecordingPlan plan;
    plan.holdSeconds = 8.0;
    Sim sim = simulate(3, plan, 5);
    const double mid = 0.5 * (sim.holds[2].first + sim.holds[2].second);
    sim.samples.gaps.push_back(mid);
    const StaticDetection d = detectStaticIntervals(sim.samples, settingsFor(plan));
    ASSERT_EQ(d.intervals.size(), sim.holds.size() + 1);
    EXPECT_LE(d.intervals[2].tEnd, mid + 1e-9);
    EXPECT_GT(d.intervals[3].tBegin, mid);
}

TEST(StaticIntervals, NoiseFreeRestStillWorksWithANote)
{
    test::RecordingPlan plan;
    plan.noise = 0.0;
    plan.quantise = false;
    const Sim sim = simulate(5, plan, 9);
    const StaticDetection d = detectStaticIntervals(sim.samples, settingsFor(plan));
    EXPECT_EQ(d.intervals.size(), sim.holds.size());
    ASSERT_FALSE(d.notes.empty());
    EXPECT_NE(d.notes.front().english().find("no noise"), std::string::npos);
}

TEST(StaticIntervals, DisturbedRestIsNoted)
{
    test::RecordingPlan plan;
    Sim sim = simulate(4, plan, 2);
    for (std::size_t i = 900; i < 1000; ++i) // a knock on the bench at 9-10 s
        sim.samples.e[i] += Vec3(30.0 * std::sin(0.5 * static_cast<double>(i)), 0.0, 0.0);
    const StaticDetection d = detectStaticIntervals(sim.samples, settingsFor(plan));
    bool noted = false;
    for (const Diagnosis &n : d.notes)
        noted = noted || n.english().find("initial rest") != std::string::npos;
    EXPECT_TRUE(noted);
}

TEST(StaticIntervals, ImpossibleSettingsAreRefusedWithTheReason)
{
    const test::RecordingPlan plan;
    const Sim sim = simulate(2, plan);
    StaticDetectionSettings s = settingsFor(plan);
    s.thresholdFactor = 1.0;
    EXPECT_NE(refusal(sim.samples, s).find("threshold factor must be above 1"), std::string::npos);
    s = settingsFor(plan);
    s.windowSeconds = std::nan("");
    EXPECT_NE(refusal(sim.samples, s).find("variance window"), std::string::npos);
    s = settingsFor(plan);
    s.initStaticSeconds = 1000.0;
    EXPECT_NE(refusal(sim.samples, s).find("less than the 1000"), std::string::npos);
    SampleSeries tiny;
    tiny.push(0.0, Vec3::Zero());
    EXPECT_NE(refusal(tiny, s).find("only 1 samples"), std::string::npos);
}

// ---- pose diagnosis ---------------------------------------------------------------------------

std::vector<Vec3> means(const std::vector<Mat3> &rotations)
{
    std::mt19937 rng(1);
    return test::poseMeans(test::typicalTruth(kStandardGravity), rotations, kStandardGravity, 0.3,
                           rng);
}

TEST(PoseDiagnosis, EnoughVariedPosesAreSufficient)
{
    std::mt19937 rng(21);
    const PoseDiagnosis d = diagnosePoses(means(test::randomRotations(18, rng)), 9);
    EXPECT_TRUE(d.sufficient) << d.message;
    EXPECT_EQ(d.missing, 0);
    EXPECT_GT(d.planarity, 0.05);
}

TEST(PoseDiagnosis, TooFewPosesSaysHowManyMore)
{
    std::mt19937 rng(22);
    const PoseDiagnosis d = diagnosePoses(means(test::randomRotations(6, rng)), 9);
    EXPECT_FALSE(d.sufficient);
    EXPECT_EQ(d.required, 10);
    EXPECT_EQ(d.missing, 4);
    EXPECT_NE(d.message.english().find("Add 4 more poses in new orientations"), std::string::npos)
        << d.message;
}

TEST(PoseDiagnosis, RepeatedOrientationsCountOnce)
{
    std::mt19937 rng(23);
    std::vector<Mat3> r = test::randomRotations(5, rng);
    const std::vector<Mat3> five = r;
    for (int k = 0; k < 4; ++k)
        r.insert(r.end(), five.begin(), five.end()); // the same 5 orientations, 5 times
    const PoseDiagnosis d = diagnosePoses(means(r), 9);
    EXPECT_EQ(d.poses, 25);
    EXPECT_EQ(d.distinctOrientations, 5);
    EXPECT_EQ(d.missing, 5);
    EXPECT_FALSE(d.sufficient);
}

TEST(PoseDiagnosis, AllPosesAboutOneAxisNamesThatAxis)
{
    std::vector<Mat3> r;
    for (int k = 0; k < 24; ++k) // sensor rolled about its own x axis, x horizontal
        r.push_back(test::rotationAbout(Vec3::UnitX(), 2.0 * M_PI * k / 24.0));
    const PoseDiagnosis d = diagnosePoses(means(r), 9);
    EXPECT_FALSE(d.sufficient);
    EXPECT_LT(d.planarity, 0.01);
    EXPECT_GT(std::abs(d.weakAxis.x()), 0.99);
    EXPECT_NE(d.message.english().find("sensor's X axis pointing up or down"), std::string::npos)
        << d.message;
}

TEST(PoseDiagnosis, PosesOnAConeAreNotEnough)
{
    std::vector<Mat3> r;
    for (int k = 0; k < 24; ++k) // z tilted 40 deg from vertical, turned about the vertical
        r.push_back(test::rotationAbout(Vec3::UnitX(), 40.0 * M_PI / 180.0) *
                    test::rotationAbout(Vec3::UnitZ(), 2.0 * M_PI * k / 24.0));
    const PoseDiagnosis d = diagnosePoses(means(r), 9);
    EXPECT_FALSE(d.sufficient) << d.message;
    EXPECT_GT(std::abs(d.weakAxis.z()), 0.95);
}

TEST(RawNormalisation, FindsTheZeroOfOffsetBinaryAndSignedOutputs)
{
    std::mt19937 rng(30);
    const auto rot = test::randomRotations(20, rng);
    const RawNormalisation off = RawNormalisation::fromPoses(means(rot));
    EXPECT_LT((off.centre - Vec3(32978, 32628, 32863)).norm(), 40.0);
    EXPECT_NEAR(off.scale, 4000.0, 100.0);
    const SensorModel signedTruth = test::truthModel(Vec3(1.0, 1.02, 0.98), Mat3::Zero(),
                                                     Vec3(0.01, -0.02, 0.0), kStandardGravity);
    const RawNormalisation sg =
        RawNormalisation::fromPoses(test::poseMeans(signedTruth, rot, kStandardGravity, 1e-4, rng));
    EXPECT_LT(sg.centre.norm(), 0.05);
    EXPECT_NEAR(sg.scale, 1.0, 0.05);
}

} // namespace tst_static_intervals
