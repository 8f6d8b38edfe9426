#pragma once
/// \file table_sim.h
/// The paper's table campaign on a simulated 2-DOF table (docs/physics.md §3, docs/formats.md): 24
/// experiments at constant conditions (tilt positions and constant rates spanning ±1.5 g on every
/// axis) and a periodic verification run, sampled by the virtual sensor on one device clock, with
/// the exact reference specific force (core/table) at every sample time.
///
/// Campaign: six mounts, each with one fixture axis pointing radially inwards (+x, −x, +y, −y,
/// +z, −z in turn) at `leverArmM` from the inner axis and the next axis along the inner axis.
/// Per mount: (1) a static tilt position, (2) a slow constant rate with the inner axis
/// horizontal (gravity sweeps a great circle), (3) a constant rate giving 1.0 g centripetal at
/// 30° tilt (radial axis 0.5 … 1.5 g), (4) 0.65 g centripetal at 60° tilt (−0.2 … 1.5 g).
/// Between experiments the table moves smoothly (cubic angle profiles, so rate and angular
/// acceleration are continuous and the tangential and coupling terms appear); the windows
/// cover only the constant part. The verification run uses a seventh, skewed mount and moves
/// both axes sinusoidally, so all three axes see a periodic acceleration.

#include "core/io/samples.h"
#include "core/model/constants.h"
#include "core/model/session.h"
#include "core/sim/session_sim.h"
#include "core/sim/virtual_sensor.h"
#include "core/table/table_kinematics.h"

#include <cstdint>
#include <string>
#include <vector>

namespace accelcal::sim {

struct TableCampaignOptions
{
    double rateHz = 100.0;             ///< sample rate
    double jitter = 5e-6;              ///< 1σ sample-time jitter, s
    double gravity = kStandardGravity; ///< m/s²
    double leverArmM = 0.2;            ///< radius of the campaign mounts, m
    double transitionS = 2.0;          ///< table moving to the next condition (outside windows)
    double windowS = 5.0;              ///< constant-condition window per experiment
    double verificationS = 30.0;       ///< the periodic verification run
};

/// A table axis trajectory piece in local time τ ∈ [0, duration]:
/// θ(τ) = c0 + c1·τ + c2·τ² + c3·τ³ + amplitude·sin(ω·τ + phase).
struct AxisPiece
{
    double c[4] = {0.0, 0.0, 0.0, 0.0};
    double amplitude = 0.0, omega = 0.0, phase = 0.0;
    AxisState at(double tau) const;
    /// Cubic from (θa, θ̇a) to (θb, θ̇b) over `duration` s (Hermite).
    static AxisPiece hermite(double a0, double rate0, double a1, double rate1, double duration);
};

struct TablePiece
{
    double begin = 0.0, end = 0.0; ///< device time, s
    AxisPiece outer, inner;
    TableMount mount;
    std::string window; ///< experiment id whose window this is, "verification", or empty
};

struct TableCampaign
{
    std::vector<TablePiece> pieces;
    SampleSeries reference;             ///< t and f (in `e`, m/s², fixture frame), campaign part
    SampleSeries verificationReference; ///< the same for the verification window only
    TableSection table;                 ///< reference "table_reference.csv" + the 24 windows
    VerificationSection verification;   ///< reference "verification_reference.csv" + window
};

/// The planned motion starting at device time `startTime` (no sampling). Deterministic.
std::vector<TablePiece> tableCampaignPlan(const TableCampaignOptions &opt, double startTime);

/// Runs the campaign on `sensor`, appending its samples to `samples` (whose last time, if any,
/// must be < startTime), and returns the references and manifest sections. Deterministic per
/// seed (sample-time jitter) and per the sensor's own state (noise).
TableCampaign simulateTableCampaign(VirtualSensor &sensor, const TableCampaignOptions &opt,
                                    double startTime, std::uint64_t seed, SampleSeries &samples);

/// Appends the campaign to a simulated session: same true sensor (fresh noise stream), starting
/// 2 s after its last sample on the same clock, and fills the manifest's `table` and
/// `verification` sections. Returns the campaign (its references are to be written next to
/// the manifest under the names in those sections).
TableCampaign addTableCampaign(SimulatedSession &session, const TableCampaignOptions &opt,
                               std::uint64_t seed);

/// Writes a reference file `t,fx,fy,fz` (docs/formats.md) with the samples' full time precision.
bool writeReferenceCsv(const std::string &path, const SampleSeries &reference, std::string &error);

} // namespace accelcal::sim
