#pragma once
/// \file observations.h
/// The rows of the weighted least-squares problem (docs/physics.md §2, paper eqs. 2–4), per trial,
/// in the fixture frame and in normalised regressors φ(u):
///   static      Θ·φ̄        = Rᵀ·[0 0 g]ᵀ          (m/s²; with a measured direction ŵ, the
///                                                  magnitude ŵᵀΘφ̄ = g and the two components
///                                                  across Rᵀẑ)
///   velocity    Θ·∫Δφ dt    = 0                    (m/s)
///   displacement Θ·∬Δφ dt²  = Rᵀ·[L 0 0]ᵀ          (m)
/// with Δφ = φ − φ̄ over the motion window and φ̄ the mean over both rests. Each trial's rows get
/// a full covariance: sample noise through the integrals and the shared rest mean, placement
/// error (a small rotation δ of the fixture, shared by the static and displacement rows), and
/// the caliper.

#include "core/calib/normalization.h"
#include "core/io/samples.h"
#include "core/model/constants.h"
#include "core/model/session.h"
#include "core/signal/segment.h"

#include <Eigen/Core>

namespace accelcal {

struct TrialObservation
{
    bool slide = false;
    Mat3 R = Mat3::Identity();            ///< nominal fixture → rail
    Regressor phiBar = Regressor::Zero(); ///< rest mean of φ(u)
    Regressor V = Regressor::Zero();      ///< ∫Δφ dt over the motion window, s
    Regressor D = Regressor::Zero();      ///< ∬Δφ dt² = ∫(t₁ − t)Δφ dt, s²
    double restCount = 0.0;               ///< N_r, samples in the rests
    double sumWV2 = 0.0, sumWD2 = 0.0, sumWVWD = 0.0; ///< Σw_V², Σw_D², Σw_V·w_D
    double WV = 0.0, WD = 0.0;                        ///< Σw_V = τ, Σw_D ≈ τ²/2
    Vec3 restMeanRaw = Vec3::Zero();                  ///< raw rest mean (to evaluate ∂f/∂E)
    Vec3 restSigmaRaw = Vec3::Zero();                 ///< raw per-sample noise, 1σ
    /// Bias floor of the rest mean (raw units, 1σ; 0 without a NoiseModel): enters the static
    /// rows only, as it is constant over the trial and cancels in the integrals of Δφ.
    Vec3 restMeanFloorRaw = Vec3::Zero();
    double distanceM = 0.0; ///< caliper reading, m
    /// The trapezoid rule's own error in ∫ΔE and ∬ΔE (raw units·s, raw units·s²), estimated by
    /// Richardson from the same sums on every other sample: (I_h − I_2h)/3 (docs/physics.md,
    /// "Weights"). A slide's acceleration has kinks (the jerk steps at its start and stop) that
    /// the samples straddle; at 100 Hz a brisk slide of 0.4 s loses up to ~1 mm to them.
    Vec3 quadratureV = Vec3::Zero();
    Vec3 quadratureD = Vec3::Zero();
    /// Σ of the squared weights of those estimates (s², s⁴): the share of the sensor's noise in
    /// them, σ²·Σ, which is not quadrature error and is taken out.
    double quadratureNoiseV = 0.0, quadratureNoiseD = 0.0;
};

/// Builds the observation of one segmented trial.
TrialObservation observeTrial(const SampleSeries &samples, const Segmentation &seg,
                              const Trial &trial, const Normalization &norm);

/// How the rows of one trial are weighted (not to be confused with the sensor's NoiseModel).
struct RowNoise
{
    Mat3 jacobian = Mat3::Identity(); ///< ∂f/∂E (m/s² per raw unit) at the rest point
    double placementSigmaRad = 0.0;   ///< fixture placement error, 1σ per axis
    double caliperSigmaM = 2e-5;      ///< caliper, 1σ
    double gravity = kStandardGravity;
    double rawSigmaFloor = 0.0;    ///< lower bound on the raw per-sample noise
    double staticModelSigma = 0.0; ///< model error at static poses, m/s², isotropic
    /// Direction of the specific force at the rest as the current model reads it (unit vector,
    /// fixture frame): the static rows are then written in the magnitude basis (docs/physics.md,
    /// "Placement error"). Zero: the rows stay in the nominal frame (planning, where the
    /// orientation is exact, and the joint fit, which estimates it).
    Vec3 measuredDirection = Vec3::Zero();
};

/// Rows of one trial: X·vec(Θ_u) = y with covariance C (3 rows static, 9 for a slide: static,
/// velocity, displacement). Column index of vec(Θ_u): 3·(regressor index) + output row.
struct RowBlock
{
    Eigen::MatrixXd X;
    Eigen::VectorXd y;
    Eigen::MatrixXd C;
    /// How the rows move with the placement error δ (a small rotation of the fixture, rad,
    /// fixture frame): their error holds G·δ, and C holds σ_p²·G·Gᵀ. Trials of one mount share
    /// δ, so their rows are correlated by σ_p²·G_i·G_jᵀ (lsq::mergeMounts).
    Eigen::MatrixXd G;
};

RowBlock buildRows(const TrialObservation &obs, const RowNoise &noise);

/// A predicted observation for planning: an ideal sensor (f = g·u) in placement `R`, with
/// per-sample noise `sigmaG` (in g), sampled at `rateHz`; a slide of `distanceMm` over
/// `durationS` when `slide`.
TrialObservation syntheticObservation(const Mat3 &R, bool slide, double distanceMm,
                                      double durationS, double rateHz, double sigmaG,
                                      double gravity);

} // namespace accelcal
