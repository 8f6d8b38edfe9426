#pragma once
/// \file static_intervals.h
/// Static-interval detection on one continuous recording and the check that the poses
/// found can determine a gravity-norm fit.
///
/// Method: the centred moving total variance v_i (core/signal/window_stats.h, rotation
/// invariant, raw units²) is compared with a threshold derived from the initial rest, not with
/// a fixed constant: threshold = factor × q99, q99 the 99th percentile of v over the initial rest.
/// q99 already holds the rest's own noise, quantisation and the estimator's scatter (relative
/// standard deviation ≈ sqrt(2 / (3(w − 1))) for white noise and w samples per window), so the
/// factor only sets how much more than "rest-like" a window may vary. A sample is static when its
/// window is below the threshold; static runs shorter than the minimum duration are dropped. Run
/// edges lie half a window inside the rest, so no motion-contaminated sample enters a pose mean.

#include "core/base/diagnosis.h"
#include "core/io/samples.h"

#include <limits>
#include <string>
#include <vector>

namespace accelcal {

struct StaticDetectionSettings
{
    double initStaticSeconds = 50.0; ///< s, the initial rest (imu_tk's convention: 50 s)
    double windowSeconds = 1.0;      ///< s, full width of the centred variance window
    double thresholdFactor = 2.5;    ///< threshold = factor × rest q99 (must be > 1)
    double minDurationSeconds = 1.0; ///< s, shortest static interval kept (≥ windowSeconds/2)
};

/// One static interval: samples [begin, end) of the series.
struct StaticInterval
{
    std::size_t begin = 0;
    std::size_t end = 0;
    double tBegin = 0.0;          ///< s, time of sample `begin`
    double tEnd = 0.0;            ///< s, time of sample `end − 1`
    Vec3 mean = Vec3::Zero();     ///< raw units
    Vec3 variance = Vec3::Zero(); ///< raw units², per axis, unbiased
    bool initialRest = false;     ///< the interval holding the initial rest
    /// Mean sensor temperature, °C; NaN when the recording has none.
    double meanTempC = std::numeric_limits<double>::quiet_NaN();

    std::size_t count() const { return end - begin; }
    double duration() const { return tEnd - tBegin; }
};

struct StaticDetection
{
    std::vector<StaticInterval> intervals; ///< in time order; intervals[0] is the initial rest
    std::vector<double> movingVariance;    ///< v_i per sample (raw units²), for charts
    double restMedianVariance = 0.0;       ///< median of v over the initial rest (raw units²)
    double restQ99Variance = 0.0;          ///< 99th percentile of v over the initial rest
    double threshold = 0.0;                ///< raw units²
    std::size_t halfWidth = 0;             ///< samples each side of the centre
    double samplePeriod = 0.0;             ///< s, median time step
    std::vector<Diagnosis> notes;          ///< non-fatal remarks for the user (static.*)
};

/// Detects the static intervals of `samples` (raw units, strictly increasing time).
/// Runs never span a recorder gap (SampleSeries::gaps) or a time step over 5× the median.
/// Throws InputError ("static detection: ...") if the settings are impossible (non-positive
/// durations, factor ≤ 1, a recording shorter than the initial rest or than 3 windows).
StaticDetection detectStaticIntervals(const SampleSeries &samples,
                                      const StaticDetectionSettings &settings);

/// Recomputes mean and variance of an interval after its edges were moved (GUI review).
/// Precondition: begin + 2 ≤ end ≤ samples.size().
StaticInterval makeInterval(const SampleSeries &samples, std::size_t begin, std::size_t end);

/// Maps raw pose means to a well-conditioned unit frame u = (E − centre) / scale (docs/physics.md
/// §1). centre is zero or the per-axis midpoint of the pose means, whichever gives the least
/// relative spread of ‖E − centre‖ (so offset-binary counts near 32768 and signed outputs both
/// work); scale is the median of ‖E − centre‖ (raw units per g, approximately).
struct RawNormalisation
{
    Vec3 centre = Vec3::Zero();
    double scale = 1.0;

    Vec3 toUnit(const Vec3 &e) const { return (e - centre) / scale; }
    static RawNormalisation fromPoses(const std::vector<Vec3> &poseMeans);
};

/// Whether a set of static poses can determine a gravity-norm fit with `parameterCount`
/// unknowns, and if not, what to add. Poses within `sameDirectionDeg` of each other count as one
/// orientation. Needed: more distinct orientations than unknowns, and pose outputs that do not lie
/// on one plane (all poses rotated about one axis, or on a cone about it, leave the scale, bias
/// and misalignment of that axis undetermined).
struct PoseDiagnosis
{
    bool sufficient = false;
    int poses = 0;
    int distinctOrientations = 0;
    int required = 0;       ///< distinct orientations needed (parameterCount + 1)
    int missing = 0;        ///< how many more orientations to add
    double planarity = 0.0; ///< smallest eigenvalue of mean(n·nᵀ) over directions; 1/3 is ideal
    Vec3 weakAxis = Vec3::Zero(); ///< sensor-frame direction least covered (unit)
    Diagnosis message;            ///< the diagnosis (poses.counted, poses.planar, poses.too_few)
};

PoseDiagnosis diagnosePoses(const std::vector<Vec3> &poseMeans, int parameterCount,
                            double sameDirectionDeg = 10.0);

} // namespace accelcal
