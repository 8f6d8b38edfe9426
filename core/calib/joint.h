#pragma once
/// \file joint.h
/// Joint mode for uncertain fixtures: one weighted least-squares fit of a session with
///   - gravity-norm rows at every rest (static trials, slide rests, optional extra poses):
///         ‖Θ·φ̄‖ = g,                       independent of the orientation;
///   - slide rows: velocity Θ·∫Δφ dt = 0 (fixture frame, independent of the orientation) and the
///     displacement magnitude ‖Θ·∬Δφ dt²‖ = L, independent of how well the placement is known;
///   - known-orientation rows: the components of the static and displacement rows of
///     observations.h perpendicular to the measured direction, with a stated per-placement
///     orientation prior δ ~ N(0, σ_p²·I₃) (the fixture precision, a user setting — here it is
///     never estimated from the data), shared by the static and displacement rows of a trial.
/// The norm and magnitude rows are nonlinear in Θ. They are linearised about the current
/// estimate Θ_k (Gauss–Newton): with n̂ = Θ_k·φ̄ / ‖Θ_k·φ̄‖,
///     ‖Θ·φ̄‖ ≈ n̂ᵀ·Θ·φ̄ = g                       (exact to first order in Θ − Θ_k)
/// and likewise d̂ᵀ·Θ·D = L with d̂ = Θ_k·D / ‖Θ_k·D‖; the orientation rows are e_iᵀ·Θ·φ̄ = e_iᵀ·Rᵀ·g
/// for the two unit vectors e_i ⊥ n̂ (and ⊥ d̂ for the displacement). Each trial's rows are the
/// rows of observations.h rotated into the basis [n̂, e₁, e₂] (so each row keeps its own noise:
/// the rest-mean noise projected on n̂ for a norm row), and the prior enters only the
/// orientation rows (n̂ᵀ·[n̂]× = 0). Rows are rebuilt and the system re-solved until Θ settles.
/// The linearisation at n̂ (not at the nominal up) removes the second-order bias of the plain
/// fit, whose along-gravity row reads g·cos θ for a placement tilted by θ.
///
/// Whitening, the SVD solve, observability in words and the model ladder are those of the
/// slide + static estimator (lsq.h). Units: raw output in, m/s², fixture frame out.

#include "core/calib/estimator.h"
#include "core/calib/static_intervals.h"

#include <string>
#include <vector>

namespace accelcal {

/// An orientation-free static pose: one norm row ‖f(Ē)‖ = g (e.g. an interval of a continuous
/// recording found by detectStaticIntervals).
struct RestPose
{
    Vec3 meanRaw = Vec3::Zero();  ///< raw units
    Vec3 sigmaRaw = Vec3::Zero(); ///< per-sample noise, raw units, 1σ
    double count = 0.0;           ///< samples averaged
    double rateHz = 0.0;          ///< sample rate, Hz (to apply a NoiseModel)
};

/// Poses from static intervals (all of them, the initial rest included).
std::vector<RestPose> posesFromIntervals(const std::vector<StaticInterval> &intervals,
                                         double samplePeriod);

struct JointOptions
{
    /// Model, caliper, robust weights, determination thresholds, segmentation, noise model.
    /// fit.fixturePrecisionDeg is not used: the prior below is.
    FitOptions fit;
    double fixturePrecisionDeg = 0.1; ///< stated prior: 1σ per axis of each placement, deg, > 0
    bool orientationRows = true;      ///< false: norm rows and slides only
    bool sensitivity = true;          ///< refit with the prior scaled (PriorSensitivity)
    std::vector<double> sensitivityScales{0.25, 0.5, 2.0, 4.0};
    int maxIterations = 30; ///< Gauss–Newton iterations
};

/// One refit of the sensitivity study, compared with the fit at the stated prior.
struct PriorSensitivityRow
{
    std::string label;  ///< "×0.25", ..., "no orientation rows"
    double scale = 0.0; ///< prior factor; 0 for "no orientation rows"
    double priorDeg = 0.0;
    bool determined = false;
    std::string note;                 ///< why not determined, or the gauge convention
    double maxOutputChangeMps2 = 0.0; ///< max over the 1 g sphere of ‖f_s(E) − f(E)‖, m/s²
    double maxParameterChangeSigma = 0.0; ///< max_i |θ_s,i − θ_i| / σ_i (σ of the stated fit)
    std::string worstParameter;           ///< parameterName() of that i
    Diagnosis refusal;                    ///< when !determined: why (the refit's refusal)
};

struct PriorSensitivity
{
    std::vector<PriorSensitivityRow> rows;
    bool strong = false; ///< a refit moved some parameter by more than 1σ
    Diagnosis sentence;  ///< joint.sensitivity_weak or _strong
};

struct JointResult
{
    FitResult fit; ///< determined, model, σ, χ², trials, undetermined, notes (as fitSession)
    PriorSensitivity sensitivity;
    int iterations = 0;
    bool converged = false;
    int normRows = 0;        ///< rests of trials + poses
    int orientationRows = 0; ///< 2 per rest, 2 per slide (0 without orientation rows)
    int slideRows = 0;       ///< 4 per slide (velocity 3, magnitude 1)
    int poses = 0;
    double rmsNormMps2 = 0.0; ///< RMS of ‖f(Ē)‖ − g over every rest and pose
};

/// Fits `info.trials` on `samples` plus `poses` in joint mode. Never throws on bad trials;
/// returns fit.determined = false with a refusal (and what is undetermined) otherwise. Without
/// orientation rows the orientation of the output frame (3 rotations) is undetermined and said
/// so; with norm rows only, the quadratic model is refused (norm-preserving deformations).
JointResult fitJoint(const SessionInfo &info, const SampleSeries &samples,
                     const std::vector<RestPose> &poses, const JointOptions &opt);

/// Fixed-width table of the sensitivity study, then its sentence.
std::string formatSensitivityTable(const PriorSensitivity &s);

/// Largest ‖a(E) − b(E)‖ (m/s²) over `n` directions on the 1 g sphere of `b` (E = b⁻¹(g·u)).
double maxChangeOnSphere(const SensorModel &a, const SensorModel &b, double gravity, int n = 200);

} // namespace accelcal
