#include "core/signal/trial_sequencer.h"

#include <algorithm>

namespace accelcal {

TrialSequencer::TrialSequencer(const TrialTiming &timing) : m_timing(timing) {}

void TrialSequencer::start(TrialKind kind, double durationS, double now)
{
    m_kind = kind;
    m_durationS = durationS;
    m_restStart = now;
    m_tBegin = m_tEnd = 0.0;
    enter(TrialStep::WaitStill, now);
}

void TrialSequencer::restCountsFrom(double t)
{
    m_restStart = std::max(m_restStart, t);
}

void TrialSequencer::cancel()
{
    m_step = TrialStep::Idle;
}

bool TrialSequencer::running() const
{
    return m_step == TrialStep::WaitStill || m_step == TrialStep::SlideNow ||
           m_step == TrialStep::Sliding || m_step == TrialStep::HoldStill;
}

bool TrialSequencer::lampStill(const StillnessDetector &still) const
{
    return still.known() && still.isStill() && still.stillForS() >= m_timing.lampRestS;
}

void TrialSequencer::enter(TrialStep step, double t)
{
    m_step = step;
    m_stepSince = t;
    m_hinted = false;
}

std::vector<TrialEvent> TrialSequencer::update(const StillnessDetector &still)
{
    std::vector<TrialEvent> events;
    if (!running() || !still.known())
        return events;
    const double now = still.now();
    // Only rest after start() (or restCountsFrom()) counts.
    const double restFor = still.isStill() ? std::min(still.stillForS(), now - m_restStart) : 0.0;
    const auto emit = [&](TrialEvent::Kind kind) { events.push_back({kind, now, {}}); };
    switch (m_step) {
    case TrialStep::WaitStill:
        if (m_kind == TrialKind::Static) {
            if (restFor >= m_durationS + m_timing.staticMarginS) {
                m_tBegin = now - m_durationS;
                m_tEnd = now;
                enter(TrialStep::Done, now);
                emit(TrialEvent::Kind::WindowComplete);
            }
        } else if (restFor >= m_timing.restBeforeSlideS) {
            m_tBegin = std::max(now - restFor + m_timing.settleS, now - m_timing.maxRestBeforeS);
            enter(TrialStep::SlideNow, now);
            emit(TrialEvent::Kind::SlideNow);
        }
        break;
    case TrialStep::SlideNow:
        if (still.lastMotionT() > m_stepSince) {
            enter(TrialStep::Sliding, now);
            emit(TrialEvent::Kind::SlideDetected);
        }
        break;
    case TrialStep::Sliding:
        if (still.isStill()) {
            enter(TrialStep::HoldStill, now);
            emit(TrialEvent::Kind::Stopped);
        }
        break;
    case TrialStep::HoldStill:
        if (!still.isStill()) {
            enter(TrialStep::Sliding, now);
            emit(TrialEvent::Kind::Resumed);
        } else if (still.stillForS() >= m_timing.restAfterS) {
            m_tEnd = now;
            enter(TrialStep::Done, now);
            emit(TrialEvent::Kind::WindowComplete);
        }
        break;
    case TrialStep::Idle:
    case TrialStep::Done:
        break;
    }
    return events;
}

std::optional<TrialEvent> TrialSequencer::reject(const std::string &why, double t)
{
    if (!running())
        return std::nullopt;
    m_step = TrialStep::Idle;
    return TrialEvent{TrialEvent::Kind::Rejected, t, why};
}

std::optional<TrialEvent> TrialSequencer::gap(double gapT)
{
    if (gapT <= m_restStart) // the gap precedes this trial's samples
        return std::nullopt;
    return reject("samples were lost during this trial", gapT);
}

std::optional<TrialEvent> TrialSequencer::interrupt(const std::string &why)
{
    return reject(why, m_stepSince);
}

std::optional<TrialStep> TrialSequencer::hintDue(double now)
{
    if (m_hinted)
        return std::nullopt;
    const double waited = now - m_stepSince;
    const bool due = (m_step == TrialStep::WaitStill && waited > m_timing.waitStillHintS) ||
                     (m_step == TrialStep::SlideNow && waited > m_timing.slideNowHintS) ||
                     (m_step == TrialStep::Sliding && waited > m_timing.slidingHintS);
    if (!due)
        return std::nullopt;
    m_hinted = true;
    return m_step;
}

} // namespace accelcal
