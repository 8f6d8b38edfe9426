#pragma once
/// \file bench.h
/// A simulated bench: the virtual sensor in the fixture on the rail carriage, sampled at the
/// device's own rate (device timestamps with jitter). Event-driven and deterministic per seed,
/// so the same code drives batch sessions (`accelcal simulate`) and the real-time virtual
/// serial device. Specific force at the sensor: f = R(t)ᵀ·([a(t) 0 0]ᵀ − g_rail),
/// g_rail = [0 0 −g], R(t) = wobble(t)·R_true (fixture → rail).

#include "core/io/samples.h"
#include "core/model/constants.h"
#include "core/model/motion.h"
#include "core/sim/operator.h"
#include "core/sim/virtual_sensor.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

namespace accelcal::sim {

/// The sensor's temperature over device time: an exponential approach from startC to endC with
/// time constant tauS (s), as a part warms up after power-on or soaks in a warm box:
///     T(t) = endC + (startC − endC)·exp(−(t − t0)/tauS),  t ≥ t0.
/// The default is a bench at the datasheets' 25 °C whose part has already warmed up (constant).
struct TemperatureProfile
{
    double startC = 25.0;
    double endC = 25.0;
    double tauS = 600.0;
    double t0 = 0.0; ///< device time (s) the approach starts
    double at(double t) const
    {
        if (startC == endC || !(tauS > 0.0))
            return endC;
        return endC + (startC - endC) * std::exp(-std::max(0.0, t - t0) / tauS);
    }
};

struct BenchOptions
{
    double rateHz = 100.0;             ///< nominal sample rate
    double jitter = 5e-6;              ///< 1σ sample-time jitter, s (device clock is exact)
    double gravity = kStandardGravity; ///< m/s²
    double placementErrorDeg = 0.0;    ///< 1σ per axis of the fixture placement error
    double wobbleDeg = 0.0;            ///< amplitude of carriage tilt while sliding
    double caliperSigmaMm = 0.0;       ///< 1σ of the caliper reading (readings round to 0.01 mm)
    double wiggle = 0.15;              ///< hand-push imperfection of the slide profile (0 = none)
    double startTime = 0.0;            ///< device time of the first sample, s
    TemperatureProfile temperature;    ///< the sensor's temperature, °C
};

/// A bench as built by hand (the defaults of `accelcal simulate` and the live simulated sources):
/// 0.3° placement error (1σ per axis: a fixture face against a bracket), 0.05° carriage wobble,
/// and a caliper read with 0.02 mm 1σ (a 0.01 mm digital caliper, read twice).
BenchOptions handBuiltBench();

class Bench
{
public:
    Bench(VirtualSensor sensor, BenchOptions options, std::uint64_t seed);

    /// Mounts the fixture in the nominal pose R (fixture → rail); the true pose differs by the
    /// placement error. Takes effect for samples after now().
    void setPose(const Mat3 &nominalR);
    /// Starts a hand slide of `distanceMm` lasting `durationS`, beginning at now() (the bump
    /// profile with the bench's wiggle).
    void startSlide(double distanceMm, double durationS);
    /// Starts a slide of `distanceMm` performed by `op` now (operator.h liveSlide: `plannedS` is
    /// used by the plan operator only); a rough operator's hand trembles for 3 s after it.
    /// Returns the slide's duration, s.
    double startSlide(OperatorKind op, double distanceMm, double plannedS);
    /// Starts the slide `profile` (its begin() should be now()); the caliper reads its distance.
    void startSlide(const SlideProfile &profile);
    /// Adds a zero-net oscillation along the rail outside any slide (hand tremor at rest).
    void addOscillation(const Oscillation &o);

    /// Appends every sample with nominal time <= `untilTime` (device clock, s) to `out`, with
    /// the temperature the part reports when it has a temperature sensor.
    void generate(double untilTime, SampleSeries &out);

    double now() const { return m_nextNominal; }             ///< nominal time of the next sample
    bool moving() const;                                     ///< a slide is under way at now()
    double lastCaliperMm() const { return m_lastCaliperMm; } ///< reading of the last slide
    const Mat3 &truePose() const { return m_trueR; }
    const BenchOptions &options() const { return m_opt; }
    VirtualSensor &sensor() { return m_sensor; }

    /// Specific force (m/s², fixture frame) at device time t for the current state.
    Vec3 specificForce(double t) const;

private:
    Mat3 wobble(double t) const;

    VirtualSensor m_sensor;
    BenchOptions m_opt;
    std::mt19937_64 m_rng;
    Mat3 m_trueR = Mat3::Identity();
    std::optional<SlideProfile> m_slide;
    std::vector<Oscillation> m_oscillations;
    Vec3 m_wobbleAxis = Vec3::UnitY();
    double m_nextNominal = 0.0;
    long long m_index = 0;
    double m_lastCaliperMm = 0.0;
};

/// A drawn sensor on its bench, as the live sources run it (SimSource, SimDevice): the part drawn
/// from `truth` with `seed`, its noise from seed + 1, the bench's from seed + 2, sampled at
/// `rateHz` from device time `startTimeS` (both override `bench`; gravity is the truth's).
struct DrawnBench
{
    SensorTruth truth;
    std::unique_ptr<Bench> bench;
};
DrawnBench drawBench(const TruthOptions &truth, BenchOptions bench, double rateHz,
                     double startTimeS, std::uint64_t seed);

/// exp([w]×): rotation by |w| radians about w.
Mat3 rotationFromVector(const Vec3 &w);

} // namespace accelcal::sim
