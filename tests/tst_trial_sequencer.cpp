// The wizard's trial sequence (core/signal/trial_sequencer.h) without widgets: a drawn MPU-6050
// on a hand-built bench (core/sim) streams in GUI-sized batches into the live stillness
// detector, the test plays the operator on the sequencer's events, and the window it reports
// is checked against what the simulated hand did and against the segmentation the fit uses.
// Every series is seeded: the same events every run.
#include "core/signal/trial_sequencer.h"

#include "core/signal/segment.h"
#include "core/sim/bench.h"

#include <gtest/gtest.h>

#include <functional>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_trial_sequencer {

using namespace accelcal;

struct Rig
{
    explicit Rig(std::uint64_t seed, const TrialTiming &timing = {})
        : bench(sim::VirtualSensor(sim::randomTruth(sim::TruthOptions{}, seed), seed + 1),
                sim::handBuiltBench(), seed + 2),
          seq(timing)
    {
    }

    /// Streams until device time `until` (or until `stop` says so), 20 batches per second as
    /// the GUI receives them; every event is kept, and `react` sees each as it comes.
    void run(
        double until, const std::function<bool()> &stop = [] { return false; })
    {
        while (bench.now() < until && !stop()) {
            SampleSeries s;
            bench.generate(std::min(until, bench.now() + 0.05), s);
            for (std::size_t i = 0; i < s.size(); ++i) {
                history.append(s.t[i], s.e[i]);
                recording.push(s.t[i], s.e[i]);
            }
            still.update(history);
            if (bench.moving())
                movingFrom = std::min(movingFrom, bench.now()), movingUntil = bench.now();
            for (const TrialEvent &e : seq.update(still)) {
                events.push_back(e);
                if (react)
                    react(e);
            }
        }
    }

    bool saw(TrialEvent::Kind kind) const
    {
        for (const TrialEvent &e : events)
            if (e.kind == kind)
                return true;
        return false;
    }
    double at(TrialEvent::Kind kind) const
    {
        for (const TrialEvent &e : events)
            if (e.kind == kind)
                return e.t;
        return -1.0;
    }

    /// The reported window as a trial, segmented as the fit segments it.
    Segmentation segmented(TrialKind kind) const
    {
        Trial t;
        t.id = "t";
        t.kind = kind;
        t.tBegin = seq.tBegin();
        t.tEnd = seq.tEnd();
        t.distanceMm = bench.lastCaliperMm();
        return segmentTrial(recording, t);
    }

    sim::Bench bench;
    SampleHistory history;
    SampleSeries recording;
    StillnessDetector still;
    TrialSequencer seq;
    std::vector<TrialEvent> events;
    std::function<void(const TrialEvent &)> react;
    double movingFrom = 1e300, movingUntil = -1e300;
};

TEST(TrialSequencer, ASlideOfEveryOperatorGivesAWindowTheSegmentationAccepts)
{
    int windows = 0;
    for (sim::OperatorKind op :
         {sim::OperatorKind::Gentle, sim::OperatorKind::Brisk, sim::OperatorKind::Rough})
        for (std::uint64_t seed = 1; seed <= 8; ++seed) {
            SCOPED_TRACE(sim::operatorName(op) + " seed " + std::to_string(seed));
            Rig r(seed);
            r.run(2.0); // mounting: the detector learns the rest
            const double start = r.bench.now();
            r.seq.start(TrialKind::Slide, 2.0, start);
            EXPECT_EQ(r.seq.step(), TrialStep::WaitStill);
            r.react = [&](const TrialEvent &e) {
                if (e.kind == TrialEvent::Kind::SlideNow)
                    r.bench.startSlide(op, 100.0 + 40.0 * static_cast<double>(seed), 2.0);
            };
            r.run(start + 20.0, [&] { return r.seq.step() == TrialStep::Done; });
            ASSERT_EQ(r.seq.step(), TrialStep::Done) << "the trial never completed";
            // In order: asked to slide after the rest it needs, counted from Start only; the
            // motion seen; stopped; complete once still at the stop for restAfterS.
            ASSERT_GE(r.events.size(), 4u);
            EXPECT_EQ(r.events.front().kind, TrialEvent::Kind::SlideNow);
            EXPECT_EQ(r.events[1].kind, TrialEvent::Kind::SlideDetected);
            EXPECT_EQ(r.events.back().kind, TrialEvent::Kind::WindowComplete);
            EXPECT_FALSE(r.saw(TrialEvent::Kind::Rejected));
            EXPECT_GE(r.at(TrialEvent::Kind::SlideNow), start + r.seq.timing().restBeforeSlideS);
            EXPECT_LT(r.at(TrialEvent::Kind::SlideNow),
                      start + r.seq.timing().restBeforeSlideS + 0.5);
            // The window holds the whole slide with rest on both sides, and no more than
            // maxRestBeforeS of rest before it.
            EXPECT_GE(r.seq.tBegin(), start);
            EXPECT_LT(r.seq.tBegin(), r.movingFrom - 1.0);
            EXPECT_GE(r.seq.tBegin(), r.movingFrom - r.seq.timing().maxRestBeforeS - 0.1);
            EXPECT_GT(r.seq.tEnd(), r.movingUntil + 1.0);
            const Segmentation seg = r.segmented(TrialKind::Slide);
            EXPECT_TRUE(seg.ok) << seg.reason;
            ++windows;
        }
    EXPECT_EQ(windows, 24);
}

TEST(TrialSequencer, RestBeforeStartDoesNotCount)
{
    Rig r(3);
    r.run(12.0); // still for 12 s while the fixture was being mounted
    ASSERT_TRUE(r.still.isStill());
    ASSERT_GT(r.still.stillForS(), 5.0);
    r.seq.start(TrialKind::Slide, 2.0, 12.0);
    r.run(12.0 + r.seq.timing().restBeforeSlideS - 0.1);
    EXPECT_TRUE(r.events.empty());
    r.run(12.0 + r.seq.timing().restBeforeSlideS + 0.3);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events[0].kind, TrialEvent::Kind::SlideNow);
    // The window begins after Start: the mounting is not part of the trial.
    EXPECT_GE(r.seq.tBegin(), 12.0);
    // restCountsFrom() moves the start of the rest later (the simulator's pose was mounted).
    Rig late(3);
    late.run(12.0);
    late.seq.start(TrialKind::Slide, 2.0, 12.0);
    late.seq.restCountsFrom(13.0);
    late.run(13.0 + late.seq.timing().restBeforeSlideS - 0.1);
    EXPECT_TRUE(late.events.empty());
}

TEST(TrialSequencer, AStaticHoldCompletesAfterItsDurationAndMotionRestartsIt)
{
    Rig r(5);
    r.run(2.0);
    r.seq.start(TrialKind::Static, 3.0, 2.0);
    r.run(30.0, [&] { return r.seq.step() == TrialStep::Done; });
    ASSERT_EQ(r.seq.step(), TrialStep::Done);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_GE(r.events[0].t, 2.0 + 3.0 + r.seq.timing().staticMarginS);
    EXPECT_LT(r.events[0].t, 2.0 + 3.0 + r.seq.timing().staticMarginS + 0.3);
    EXPECT_DOUBLE_EQ(r.seq.tEnd() - r.seq.tBegin(), 3.0);
    EXPECT_TRUE(r.segmented(TrialKind::Static).ok);

    // A knock during the hold: the hold counts again from the end of the motion.
    Rig k(5);
    k.run(2.0);
    k.seq.start(TrialKind::Static, 3.0, 2.0);
    k.run(3.0);
    k.bench.startSlide(sim::OperatorKind::Rough, 30.0, 1.0);
    k.run(30.0, [&] { return k.seq.step() == TrialStep::Done; });
    ASSERT_EQ(k.seq.step(), TrialStep::Done);
    EXPECT_GT(k.seq.tBegin(), k.movingUntil) << "the window holds the knock";
    EXPECT_TRUE(k.segmented(TrialKind::Static).ok);
}

TEST(TrialSequencer, MotionAgainAtTheStopResumesTheSlide)
{
    Rig r(7);
    r.run(2.0);
    r.seq.start(TrialKind::Slide, 2.0, 2.0);
    bool second = false;
    r.react = [&](const TrialEvent &e) {
        if (e.kind == TrialEvent::Kind::SlideNow)
            r.bench.startSlide(sim::OperatorKind::Brisk, 150.0, 1.5);
        if (e.kind == TrialEvent::Kind::Stopped && !second) {
            second = true; // the carriage bounced off the stop and is pushed back
            r.bench.startSlide(sim::OperatorKind::Brisk, 20.0, 0.8);
        }
    };
    r.run(30.0, [&] { return r.seq.step() == TrialStep::Done; });
    ASSERT_EQ(r.seq.step(), TrialStep::Done);
    EXPECT_TRUE(r.saw(TrialEvent::Kind::Resumed));
    EXPECT_GT(r.seq.tEnd(), r.movingUntil + r.seq.timing().restAfterS - 0.1);
}

TEST(TrialSequencer, AGapInTheTrialRejectsItAndOneBeforeItDoesNot)
{
    Rig r(2);
    r.run(3.0);
    r.seq.start(TrialKind::Slide, 2.0, 3.0);
    EXPECT_FALSE(r.seq.gap(2.5).has_value()) << "a gap before Start lost none of its samples";
    EXPECT_TRUE(r.seq.running());
    const std::optional<TrialEvent> e = r.seq.gap(3.2);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind, TrialEvent::Kind::Rejected);
    EXPECT_NE(e->reason.find("lost"), std::string::npos) << e->reason;
    EXPECT_EQ(r.seq.step(), TrialStep::Idle);
    // Nothing runs any more: the stream goes on without events.
    r.run(8.0);
    EXPECT_TRUE(r.events.empty());
}

TEST(TrialSequencer, AnInterruptRejectsOnlyARunningTrial)
{
    TrialSequencer seq;
    EXPECT_FALSE(seq.interrupt("the connection was lost").has_value()); // idle
    seq.start(TrialKind::Static, 2.0, 0.0);
    const std::optional<TrialEvent> e = seq.interrupt("the connection was lost");
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->reason, "the connection was lost");
    EXPECT_FALSE(seq.running());
    EXPECT_FALSE(seq.interrupt("again").has_value());
}

TEST(TrialSequencer, NothingHappensBeforeTheDetectorKnowsARest)
{
    TrialSequencer seq;
    StillnessDetector still; // no data at all
    seq.start(TrialKind::Slide, 2.0, 0.0);
    EXPECT_TRUE(seq.update(still).empty());
    EXPECT_EQ(seq.step(), TrialStep::WaitStill);
    EXPECT_FALSE(seq.lampStill(still));
}

TEST(TrialSequencer, AHintComesOnceAfterItsTimeAndNeverAborts)
{
    Rig r(4);
    r.run(2.0);
    r.seq.start(TrialKind::Slide, 2.0, 2.0);
    r.run(4.0);
    ASSERT_EQ(r.seq.step(), TrialStep::SlideNow); // asked to slide; the operator does not
    const double since = r.at(TrialEvent::Kind::SlideNow);
    EXPECT_FALSE(r.seq.hintDue(since + r.seq.timing().slideNowHintS - 1.0).has_value());
    const std::optional<TrialStep> due = r.seq.hintDue(since + r.seq.timing().slideNowHintS + 1.0);
    ASSERT_TRUE(due.has_value());
    EXPECT_EQ(*due, TrialStep::SlideNow);
    EXPECT_FALSE(r.seq.hintDue(since + 100.0).has_value()) << "a hint is given once per step";
    EXPECT_EQ(r.seq.step(), TrialStep::SlideNow);
    // The operator slides after all: the trial completes as usual.
    r.bench.startSlide(sim::OperatorKind::Gentle, 100.0, 2.0);
    r.run(40.0, [&] { return r.seq.step() == TrialStep::Done; });
    EXPECT_EQ(r.seq.step(), TrialStep::Done);
}

TEST(TrialSequencer, TheTimingIsTheCallersToChoose)
{
    TrialTiming slow;
    slow.restBeforeSlideS = 4.0;
    slow.lampRestS = 3.0;
    Rig r(6, slow);
    r.run(2.0);
    r.seq.start(TrialKind::Slide, 2.0, 2.0);
    r.run(5.5);
    EXPECT_TRUE(r.events.empty()) << "asked to slide before 4 s of rest";
    r.run(6.5);
    EXPECT_EQ(r.at(TrialEvent::Kind::SlideNow) >= 6.0, true);
    Rig lamp(6, slow);
    lamp.run(3.0); // about 1–2.5 s of known rest: still, but not for the 3 s this lamp asks
    EXPECT_TRUE(lamp.still.isStill());
    EXPECT_EQ(lamp.seq.lampStill(lamp.still), lamp.still.stillForS() >= 3.0);
    lamp.run(8.0);
    EXPECT_TRUE(lamp.seq.lampStill(lamp.still));
}

} // namespace tst_trial_sequencer
