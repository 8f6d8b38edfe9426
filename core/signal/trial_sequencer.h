#pragma once
/// \file trial_sequencer.h
/// The live trial state machine of the wizard's trial page, Qt-free: stillness in (after every
/// batch of samples), events out. A slide trial is "rest ≥ restBeforeSlideS → the operator is
/// asked to slide → motion → rest ≥ restAfterS at the stop"; a static trial is "rest for its
/// duration". Rest counts only from start(): before it the fixture was being mounted. The window
/// [tBegin, tEnd] it reports is what the trial records (device time, s) and what the
/// segmentation (core/signal/segment.h) later splits into rests and motion. Nothing here waits
/// or reads a clock: every time is the device's, so the sequence can be tested on a synthetic
/// sample series.

#include "core/model/session.h"
#include "core/signal/stillness.h"

#include <optional>
#include <string>
#include <vector>

namespace accelcal {

/// How long each part of a trial must last (device seconds).
struct TrialTiming
{
    /// The still lamp turns green after this much rest (≥ 1 s).
    double lampRestS = 1.0;
    /// Rest asked for before and after a slide. At MPU-6050 noise the segmentation's hysteresis
    /// can stretch a detected motion by a few tenths of a second into the rests, and it keeps
    /// SegmentOptions::minRestS + padS of rest on each side: 1.5 s leaves a margin for both.
    double restBeforeSlideS = 1.5;
    double restAfterS = 1.5;
    double maxRestBeforeS = 3.0; ///< longest rest kept in the window before the slide
    /// The window starts this long after the rest began: the detector reports rest from the
    /// first still window, whose start may still hold the settling of the mounting.
    double settleS = 0.2;
    /// A static trial is complete after its duration plus this much rest (the detector reports
    /// rest up to a stride late).
    double staticMarginS = 0.3;
    /// A hint is due after waiting this long in a step (hints never abort a trial).
    double waitStillHintS = 15.0;
    double slideNowHintS = 30.0;
    double slidingHintS = 20.0;
};

enum class TrialStep {
    Idle,      ///< no trial running
    WaitStill, ///< waiting for rest (before the slide, or the static hold)
    SlideNow,  ///< enough rest: the operator slides now
    Sliding,   ///< motion seen
    HoldStill, ///< the motion stopped: holding still at the stop
    Done       ///< the window is complete (tBegin, tEnd)
};

struct TrialEvent
{
    enum class Kind {
        SlideNow,       ///< rest long enough before the slide: ask for it
        SlideDetected,  ///< motion after SlideNow
        Stopped,        ///< the motion ended: hold still
        Resumed,        ///< motion again while holding still at the stop
        WindowComplete, ///< the trial's window is [tBegin(), tEnd()]
        Rejected        ///< the trial cannot complete: `reason` says why; redo it
    };
    Kind kind;
    double t = 0.0; ///< device time, s
    std::string reason;
};

class TrialSequencer
{
public:
    explicit TrialSequencer(const TrialTiming &timing = {});

    /// Starts a trial of `kind` (a static one holds for `durationS` s) at device time `now`.
    void start(TrialKind kind, double durationS, double now);
    /// Rest counts from device time `t` at the earliest (the fixture was mounted then).
    void restCountsFrom(double t);
    /// Stops the running trial without an event (the user redoes or leaves it).
    void cancel();

    /// Advances on the detector's state after a batch of samples. Does nothing before the
    /// detector knows a reference rest.
    std::vector<TrialEvent> update(const StillnessDetector &still);
    /// The recorder marked a gap after device time `gapT`: a running trial whose samples
    /// precede it is rejected, as it lost samples.
    std::optional<TrialEvent> gap(double gapT);
    /// The connection was lost: a running trial is rejected with `why`.
    std::optional<TrialEvent> interrupt(const std::string &why);

    /// The step that waited past its hint time at device time `now`, once per step; nothing
    /// otherwise.
    std::optional<TrialStep> hintDue(double now);

    /// Whether the lamp shows "still" (rest of at least lampRestS).
    bool lampStill(const StillnessDetector &still) const;

    TrialStep step() const { return m_step; }
    /// WaitStill, SlideNow, Sliding or HoldStill: samples are being collected.
    bool running() const;
    double tBegin() const { return m_tBegin; }
    double tEnd() const { return m_tEnd; }
    const TrialTiming &timing() const { return m_timing; }

private:
    void enter(TrialStep step, double t);
    std::optional<TrialEvent> reject(const std::string &why, double t);

    TrialTiming m_timing;
    TrialKind m_kind = TrialKind::Slide;
    double m_durationS = 0.0;
    TrialStep m_step = TrialStep::Idle;
    double m_restStart = 0.0; ///< device time from which rest counts
    double m_stepSince = 0.0; ///< device time the current step began
    double m_tBegin = 0.0, m_tEnd = 0.0;
    bool m_hinted = false;
};

} // namespace accelcal
