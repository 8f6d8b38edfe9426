#pragma once
/// \file session_fit.h
/// The slide + static fit of a session as `accelcal fit`, `accelcal plan --session` and the
/// wizard's fit page run it: the trial-overlap check, the plain or joint fit, its expanded
/// uncertainty and datasheet figures, and the next-placement ranking, in one place so that the
/// three cannot drift apart. Plain C++ in and out: the coefficients file is made from the outcome
/// at the edge (coefficientsOf(), adapters/formats/fit_coefficients.h). Units and frames are
/// those of FitResult: raw units → m/s², fixture frame (docs/physics.md §2).

#include "core/calib/datasheet_figures.h"
#include "core/calib/estimator.h"
#include "core/calib/expanded_uncertainty.h"
#include "core/calib/joint.h"
#include "core/calib/planner.h"
#include "core/calib/thermal.h"
#include "core/io/samples.h"
#include "core/model/session.h"

#include <optional>
#include <string>
#include <vector>

namespace accelcal {

/// Everything a user can choose for a session fit (the options of `accelcal fit`).
struct SessionFitRequest
{
    /// Model choice, robust weights, caliper 1σ (mm), fixture precision (deg, 0 = estimate it)
    /// and the noise model. In joint mode fit.fixturePrecisionDeg is not used.
    FitOptions fit;
    /// Set: the joint mode (core/calib/joint.h) with this stated fixture prior, deg, 1σ per axis.
    std::optional<double> jointPriorDeg;
    /// Joint mode only: extra orientation-free static poses (raw units).
    std::vector<RestPose> poses;
    /// Fit even when two trials hold exactly the same samples (`--allow-overlap`).
    bool allowOverlap = false;

    /// Empty if every choice lies in its range (fit_ranges, core/calib/estimator.h: the ranges
    /// `accelcal fit` and the wizard's fit page take), otherwise the first that does not, in
    /// words naming it and its range. runSessionFit() refuses such a request.
    std::string validate() const;
};

struct SessionFitOutcome
{
    /// One per pair of trials whose windows overlap (checkTrialOverlaps()), to show the user.
    std::vector<std::string> warnings;
    FitResult fit;                    ///< the plain fit, or joint->fit in joint mode
    std::optional<JointResult> joint; ///< set in joint mode
    /// The candidate placements ranked by information gain, when the fit leaves something
    /// undetermined (empty otherwise).
    std::vector<RankedPlacement> next;
    /// The temperature of the rests used; none: "temperature not recorded" (thermal.h).
    std::optional<TemperatureSpan> temperature;
    /// Of a determined fit: its expanded uncertainty (k = 2) made from the session's samples,
    /// and the result in datasheet units, judged against the session's part's limits. What
    /// `accelcal fit`, the wizard's fit page and the certificate state; none otherwise.
    std::optional<ExpandedUncertainty> uncertainty;
    std::optional<DatasheetFigures> figures;
};

/// Fits the trials of `info` over `samples` (read from the manifest `manifest`, named in
/// messages) as `request` says. Throws InputError when two trials hold the same samples (and
/// request.allowOverlap is false), or when request.validate() says what is out of range.
SessionFitOutcome runSessionFit(const SessionInfo &info, const SampleSeries &samples,
                                const std::string &manifest, const SessionFitRequest &request);

/// Joint mode: when the stated fixture prior `priorDeg` lies outside the 2σ interval of the
/// fixture precision that the plain fit `plain` estimates (σ̂·(1 ± 2/√(2ν)), ν its degrees of
/// freedom), says so in a note of `joint`, and, when `joint` is inconsistent, makes that the
/// advice instead of blaming trials.
void comparePriorWithEstimate(FitResult &joint, const FitResult &plain, double priorDeg);

/// The candidate placements (candidatePlacements()) ranked for `fit` of a session with `info`,
/// at the mean sample rate (Hz) of its `samples`.
std::vector<RankedPlacement> rankNextForSession(const FitResult &fit, const SessionInfo &info,
                                                const SampleSeries &samples);

} // namespace accelcal
