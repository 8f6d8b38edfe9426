#pragma once
/// \file stillness.h
/// Live rest/motion indicator from the data (docs/physics.md §2 "Live rest and motion": never from
/// button presses), with the statistics of the segmentation the estimator uses
/// (core/signal/segment.h), so that "still" here means "still" there:
///   deviation  z = Σ_axes (m_a − μ_a)² / (σ_a²·(1/n_w + 1/N_r))   (χ²₃ at rest)
///   variance   v = Σ_axes var_a  >  thresholdFactor · Σ_axes σ_a²
/// m: mean of the newest meanWindowS of samples (n_w of them); var: their variance over
/// varianceWindowS; μ, σ: mean and per-sample noise of the reference rest (N_r samples), the
/// latest stretch of data found still. Motion starts at z > detectChi2 or the variance test and
/// lasts while z > extendChi2 or the variance test holds (hysteresis); z over longMeanWindowS
/// above detectChi2 counts as motion too (the slowest slides). A smooth hand slide hardly
/// raises the variance above a cheap sensor's noise, but moves the mean by several σ for a second.
///
/// A new mounting (another pose) moves the mean for good: once the data have stayed consistent
/// with a constant (a candidate rest, tested with the same statistic) for adoptS, the candidate
/// becomes the reference rest, and rest is counted from the candidate's start. The reference
/// keeps at most the last maxReferenceS, so that slow drift is followed.
/// Qt-free; not thread-safe (the GUI feeds it from its own thread).

#include "core/signal/sample_history.h"
#include "core/signal/segment.h"

namespace accelcal {

struct StillnessOptions
{
    SegmentOptions segment; ///< meanWindowS, varianceWindowS, thresholdFactor, detect/extendChi2
    double adoptS = 1.5;    ///< a candidate rest this long becomes the reference rest, s
    double maxReferenceS = 10.0; ///< longest reference rest kept, s
    double floor = 1e-12;        ///< lowest per-axis noise variance (raw units²): noiseless data
};

class StillnessDetector
{
public:
    explicit StillnessDetector(const StillnessOptions &options = {});

    /// Evaluates every window ending in the samples of `history` that are new since the last
    /// call (stride a quarter of the mean window). Call after every batch of samples.
    void update(const SampleHistory &history);
    void reset();

    bool isStill() const { return m_still; }
    /// Device seconds since motion was last seen (0 while moving).
    double stillForS() const { return m_still ? m_now - m_stillSince : 0.0; }
    /// Device time of the last sample evaluated.
    double now() const { return m_now; }
    /// Total per-sample noise variance of the reference rest, Σ_axes σ_a² (raw units²).
    double restLevel() const { return m_restLevel; }
    /// Device time of the newest window that showed motion (−inf before any): motion between
    /// two updates is never missed, even when the stream is still again at the last sample.
    double lastMotionT() const { return m_lastMotion; }
    double lastVariance() const { return m_variance; }   ///< v of the newest window (raw units²)
    double lastDeviation() const { return m_deviation; } ///< z of the newest window (χ²₃)
    /// A reference rest exists (after 2 × meanWindowS of data, and again after a gap).
    bool known() const { return m_known; }

private:
    void evaluate(const SampleHistory &history, std::size_t end);
    /// Starts over at device time t (first data, or after a hole in the data).
    void restart(double t);

    StillnessOptions m_opt;
    bool m_known = false;
    bool m_still = false;
    double m_now = -1e300;
    double m_dataStart = 0.0; ///< device time of the first sample after the last restart
    double m_stillSince = 0.0;
    double m_refBegin = 0.0, m_refEnd = 0.0; ///< reference rest [begin, end), device time
    bool m_refLive = false;   ///< the reference rest is still growing (no motion since)
    double m_candBegin = 0.0; ///< candidate rest since this device time
    double m_restLevel = 0.0;
    double m_variance = 0.0;
    double m_deviation = 0.0;
    double m_lastMotion = -1e300;
};

} // namespace accelcal
