#pragma once
/// \file estimator.h
/// Slide + static calibration by weighted least squares (docs/physics.md §2): segments every trial,
/// builds the rows of observations.h with their full per-trial covariance, whitens them, and
/// solves for Θ in normalised units by SVD of the column-scaled design, then maps Θ and its
/// covariance to raw units. Observability comes from the eigen-decomposition of the Fisher
/// information: a parameter combination whose 1σ would exceed `determinationTolMps2` (its effect
/// on f at 1 g, m/s²) is undetermined and is named in words.

#include "core/base/diagnosis.h"
#include "core/base/number_range.h"
#include "core/calib/noise_model.h"
#include "core/calib/normalization.h"
#include "core/model/constants.h"
#include "core/model/session.h"
#include "core/signal/segment.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace accelcal {

enum class ModelChoice { Auto, Linear, Quadratic };

/// How the fitted model's parameters are constrained.
enum class ModelVariant { Linear, Quadratic, QuadraticSpherePinned };

std::string describe(ModelVariant v);
/// "auto", "linear", "quadratic" (the `fit --model` values).
std::string toString(ModelChoice m);
/// Parses those; false for anything else.
bool parseModelChoice(const std::string &text, ModelChoice &out);

/// Thresholds of the consistency checks (consistency.h).
struct ConsistencyLimits
{
    double minUsedFraction = 0.5;    ///< fewer usable trials than this fraction: inconsistent
    double maxChi2PerDof = 3.0;      ///< χ²/dof above this: the rows disagree
    double maxScaleDeviation = 0.2;  ///< |sensitivity / nominal − 1| above this
    double maxStaticRmsG = 0.03;     ///< static residual RMS above this × g
    double maxModelErrorG = 0.01;    ///< estimated static model error above this × g
    double startChangeSigma = 8.0;   ///< change from the rests-only fit above this × its 1σ ...
    double startChangeFloorG = 0.01; ///< ... and above this × g
    /// The paper's Table 1 (what the method promises), (m/s²)² per output axis: the predicted
    /// MSE over the 0.9–1.1 g shell is compared with it in one line of the output
    /// (FitResult::tableOneComparison), not refused: a less precise calibration is exported with
    /// its uncertainty.
    Vec3 maxPredictedMse = Vec3(0.00145, 0.00576, 0.0315);
    /// Fixture precision (1σ per axis, estimated or given) up to which the stated uncertainty was
    /// checked on sessions of both generators (docs/accuracy.md). Beyond it the fit is exported
    /// with a note saying so.
    double maxFixturePrecisionDeg = 0.5;
};

/// The ranges of what a user chooses for a fit: one set for `accelcal fit`, the wizard's fit page
/// and SessionFitRequest::validate() (core/usecase/session_fit.h).
namespace fit_ranges {
inline constexpr NumberRange caliperMm{0.0, 10.0, true, true}; ///< FitOptions::caliperSigmaMm
inline constexpr NumberRange requireUMg{0.0, 1e4, true, true}; ///< FitOptions::requireUMg (0: none)
/// SessionTarget::targetUMg (core/usecase/session_design.h), mg: above 0.
inline constexpr NumberRange targetUMg{0.0, 1e4, true, false};
/// FitOptions::fixturePrecisionDeg, degrees (< 0: estimated from the data).
inline constexpr NumberRange fixturePrecisionDeg{0.0, 10.0, false, true};
/// The joint mode's stated fixture prior, degrees: above 0 (a perfect fixture would make the
/// orientation rows exact).
inline constexpr NumberRange jointPriorDeg{0.0, 10.0, true, true};
} // namespace fit_ranges

struct FitOptions
{
    ModelChoice model = ModelChoice::Auto;
    double caliperSigmaMm = 0.02;      ///< caliper resolution, used as its 1σ
    double fixturePrecisionDeg = -1.0; ///< placement error 1σ; < 0: estimated from the data
    bool robust = false;               ///< down-weight trials with large normalised residuals
    /// A parameter combination is undetermined when its 1σ (m/s² at 1 g) exceeds
    /// clamp(determinationRatio × median 1σ of the linear model's combinations,
    ///       determinationFloorMps2, determinationTolMps2):
    /// seen only faintly compared with what this data set resolves, a combination fitted anyway
    /// would be set by noise (docs/physics.md §2).
    double determinationTolMps2 = 0.1;
    double determinationFloorMps2 = 0.01;
    double determinationRatio = 3.0;
    double flagThreshold = 3.0; ///< normalised residual above which a trial is flagged
    SegmentOptions segment;
    /// The sensor's noise from its Allan deviation (noise_model.h), raw units. When set, the σ
    /// of every rest mean and integral comes from it instead of each rest's sample variance.
    std::optional<NoiseModel> noise;
    ConsistencyLimits consistency;
    /// Largest square term of an axis on its own acceleration (S[k,k]) a part may have, m/s² per
    /// g² (uniform ±): the datasheet's nonlinearity N at full scale F, 2·N·g/F
    /// (core/sim/virtual_sensor.h). It bounds what the linear model leaves out and the '1 g
    /// sphere' convention of the pinned model (outputs away from 1 g). < 0 (the default): from
    /// the session's part (sensor.part) at its nominal scale's range, else 0.049 (0.5 % at ±2 g,
    /// MPU-6050 class).
    double nonlinearityBoundMps2PerG2 = -1.0;
    /// The other quadratic terms (A, S[k,i] for i ≠ k), which no datasheet bounds, as a fraction
    /// of that bound: the cross-axis share of the axis's own response. < 0: the part's cross-axis
    /// sensitivity, else 0.02.
    double crossNonlinearityFraction = -1.0;
    int maxIterations = 60; ///< of the variance-component fixed point; not converged: refused
    /// A precision target (`--require-u`): the largest U (k as stated, mg = 1e-3·g) of any
    /// output axis over the 1 g orientations that the fit may have to be exported; 0: none.
    double requireUMg = 0.0;
};

struct TrialFit
{
    std::string id;
    TrialKind kind = TrialKind::Slide;
    bool used = false;
    Diagnosis rejectReason; ///< segmentation's reason when not used (segment.*)
    Segmentation segmentation;
    Vec3 staticResidual = Vec3::Zero();         ///< f(φ̄) − Rᵀ[0 0 g], m/s², fixture frame
    Vec3 displacementResidualMm = Vec3::Zero(); ///< R·Θ∬Δφ − [L 0 0], mm, rail frame
    Vec3 velocityResidualMmps = Vec3::Zero();   ///< R·Θ∫Δφ, mm/s, rail frame
    double normalisedResidual = 0.0;            ///< √(χ²/rows) of the trial's whitened rows
    bool flagged = false;
    double weight = 1.0;       ///< robust weight (1 unless --robust)
    double integratedMm = 0.0; ///< slides: R·Θ·∬Δφ along the rail, mm (the measured distance)
};

/// A parameter combination the trials do not determine, as diagnoses (the undetermined.*
/// codes of core/base/diagnosis.h: the command line prints their English, the GUI words them).
struct Undetermined
{
    Diagnosis what;     ///< e.g. "A (cross-product terms)"
    Diagnosis why;      ///< in words
    Diagnosis advice;   ///< which placement to add
    double sigma = 0.0; ///< its 1σ in m/s² at 1 g (inf when not seen at all)
};

/// The parameter covariance of a fit split by what put the noise into its rows (docs/physics.md §7,
/// "Expanded uncertainty (GUM, k = 2)"). Each part is a covariance of vec(Θ_raw) (column-major,
/// raw units, like FitResult::covariance); the parts add up to FitResult::covariance (to
/// rounding, whatever the weights). With the last solve's row covariance C_k = Σ_s C_k,s per
/// trial and its robust weights w_k, part s is K·G·(Σ_k w_k·X_kᵀC_k⁻¹·C_k,s·C_k⁻¹X_k)·G·Kᵀ, with
/// G the solution's unscaled covariance of vec(Θ_u) (normalised units) and K the map to raw units
/// (normalization.h): the sandwich of weighted least squares. When every w_k = 1 each part is
/// that source's own covariance of the estimate; with robust weights below 1 (whose sandwich
/// would have w_k²) the parts split the reported covariance, which is not that sandwich either.
/// A covariance scaled by χ²/dof keeps these parts unscaled and states the scaling as `excess`:
/// no source is blamed for it.
struct CovarianceBySource
{
    bool available = false;            ///< false: not split (fit --joint, or no fit)
    Mat30 noise = Mat30::Zero();       ///< sensor noise (rest means, integrals, bias floor)
    Mat30 fixture = Mat30::Zero();     ///< placement error σ_p (static and displacement rows)
    Mat30 caliper = Mat30::Zero();     ///< caliper σ (displacement rows)
    Mat30 integration = Mat30::Zero(); ///< the trapezoid rule's error in the slides' integrals
    Mat30 modelError = Mat30::Zero();  ///< static model error σ_m in the static rows
    Mat30 excess = Mat30::Zero();      ///< (χ²/dof − 1) × the sum of the others when scaled
};

struct FitResult
{
    bool determined = false; ///< false: nothing may be exported
    ModelVariant variant = ModelVariant::Linear;
    SensorModel model;                ///< raw units → m/s², fixture frame
    Theta sigma = Theta::Zero();      ///< 1σ of every entry of Θ (raw units)
    Mat30 covariance = Mat30::Zero(); ///< of vec(Θ_raw), column-major
    /// `covariance` split by source (available for fitSession's fits, not for fit --joint).
    CovarianceBySource covarianceBySource;
    Normalization normalization;
    double condition = 0.0; ///< of the whitened, column-scaled design
    double chi2 = 0.0;
    int dof = 0;
    bool covarianceScaled = false; ///< σ multiplied by √(χ²/dof)
    double fixturePrecisionDeg = 0.0;
    bool fixturePrecisionEstimated = false;
    bool fixturePrecisionAtBound = false; ///< the estimate ran into its upper limit
    /// Degrees of freedom of the estimated fixture precision (docs/physics.md, "Variance
    /// components"): about two per mount (the two components across gravity of its rests), less
    /// what the fit itself takes of them (their leverage). 0 when σ_p was given, not estimated.
    double fixturePrecisionDof = 0.0;
    int mounts = 0; ///< mounts of the used trials (mounts.h); a mount's trials share one δ
    /// Effective degrees of freedom of u_c (effectiveDegreesOfFreedom(), set by fitSession);
    /// +inf: k = 2.
    double effectiveDof = std::numeric_limits<double>::infinity();
    double staticModelErrorMps2 = 0.0; ///< σ of what the model cannot explain at static poses
    /// Pinned model: 1σ (m/s² per g²) of the isotropic part of S that the convention sets to 0;
    /// the output at magnitude |u| (g) is uncertain by this × | |u|² − 1 |, |u| the calibrated
    /// magnitude |f(e)|/g (not the normalised raw output, which is off by the part's sensitivity
    /// error: ±10 % on an ADXL345 moves the 1 g sphere by as much as the shell is wide).
    double sphereConventionSigma = 0.0;
    /// Linear model: 1σ (m/s² per g²) of each quadratic coefficient the model leaves out (the
    /// part's nonlinearity bound, uniform ±q: q/√3); the output at u (g) is uncertain by this ×
    /// ‖φ_quad(u)‖ (the six products and squares of u). Conservative: the linear terms absorb part
    /// of it at the poses, and the rests show only its along-gravity share (σ_m).
    double unmodelledQuadraticSigma = 0.0;
    /// Linear model: the 1σ of each of the 18 left-out quadratic coefficients θ_q (A then S,
    /// vec order of vec(Θ_u) entries 9 … 26, normalised units): unmodelledQuadraticSigma for an
    /// axis's own square term S[k,k], that × the cross fraction for the others.
    Eigen::VectorXd unmodelledSigmas;
    /// Linear model: how θ_q reach the calibrated output through the fit,
    /// M = Q − L·(LᵀFL)⁻¹·LᵀF·Q (30×18; F the final information, L and Q the linear and quadratic
    /// columns of vec(Θ_u)): the fit absorbs into T and b what its data cannot tell from a linear
    /// response, so the output at u is off by Σ_a φ_a(u)·M[3a + r, ·]·θ_q on axis r, not by
    /// φ_quad(u)·θ_q (docs/physics.md, "Model choice"). Empty: not computed.
    Eigen::MatrixXd unmodelledLeak;
    /// Variance per output axis, (m/s²)², of the unmodelled quadratic terms at normalised
    /// reading u: Σ_j (Σ_a φ_a(u)·M[3a + r, j])²·σ_j² (σ_j = unmodelledSigmas; without M,
    /// Σ_j φ_j(u)²·σ_j²); zero for the quadratic models.
    Vec3 unmodelledQuadraticVariance(const Vec3 &u) const;
    double rmsStaticMps2 = 0.0;
    double rmsDisplacementMm = 0.0;
    int usedTrials = 0;
    std::vector<TrialFit> trials;
    std::vector<Undetermined> undetermined; ///< of the model asked for / the richest tried
    std::vector<Diagnosis> notes;           ///< how the model was chosen, scaling, ... (note.*)
    /// When !determined: why, in one sentence (fit.model_not_determined and the like); empty
    /// (DiagnosisCode::None) otherwise.
    Diagnosis refusal;
    bool converged = true; ///< the iteration (variance components, Gauss–Newton) converged
    int iterations = 0;
    /// Why the fit disagrees with its own data or the sensor's nominal figures (consistency.h),
    /// as diagnoses (core/base/diagnosis.h: the command line prints their English, the GUI words
    /// them in the user's language); empty when consistent.
    std::vector<Diagnosis> inconsistencies;
    std::vector<std::string> redo; ///< trial ids to redo first, worst first
    /// What to do about the inconsistencies, in order (the English joined by "; ": adviceText()).
    std::vector<Diagnosis> advice;
    std::string adviceText() const { return englishJoined(advice, "; "); }
    /// The predicted MSE against the paper's Table 1, one line ("... within the paper's Table 1").
    std::string tableOneComparison;
    /// Set when FitOptions::requireUMg is not reached: the U reached, the target, and what would
    /// reach it. Not an inconsistency, but it stops the export like one (exportable()).
    std::optional<Diagnosis> precisionShortfall;
    double staticStartChangeMps2 = -1.0; ///< largest change on the 1 g sphere from the rests-only
                                         ///< linear fit (−1: not compared)
    /// 1σ of the calibrated output f(e) per axis (m/s², fixture frame) at raw reading `e`: the
    /// parameter covariance propagated, plus the static model error σ_m (what the model cannot
    /// explain, isotropic) in quadrature.
    Vec3 outputSigma(const Vec3 &e) const;
    /// Only such a fit may be written, certified or turned into a header (without --force).
    bool exportable() const
    {
        return determined && converged && inconsistencies.empty() && !precisionShortfall;
    }
    /// "the fit did not converge in N iterations", as a diagnosis (for a fit not converged).
    Diagnosis notConvergedDiagnosis() const
    {
        return {DiagnosisCode::NotConverged, {DiagnosisArg::integer(iterations)}, {}};
    }
    /// Why not exportable, in one paragraph (empty when exportable): the English of the
    /// diagnoses above, as `accelcal fit` prints it.
    std::string whyNotExportable() const;
    /// Fisher information of vec(Θ_u) (30×30, normalised units) of the final weighted design,
    /// for ranking what to add next; the sample noise (in g) and tolerance it was judged with.
    Eigen::MatrixXd information;
    double noiseG = 0.0;
    double toleranceMps2 = 0.0;
    Vec3 predictedMse = Vec3::Zero();  ///< mean outputSigma² over the 0.9–1.1 g shell, (m/s²)²
    double gravity = kStandardGravity; ///< m/s², the session's local gravity
    /// The options this fit was made with, so that a file written from it can say how it was
    /// obtained and `report` can refit the session the same way (fit_coefficients.h).
    FitOptions options;
};

/// Fits `info.trials` on `samples`. Never throws on bad trials (they are rejected with a
/// reason); returns determined = false with a refusal when the model asked for cannot be
/// determined from what is left.
FitResult fitSession(const SessionInfo &info, const SampleSeries &samples, const FitOptions &opt);

/// 30 × p map from the variant's free parameters to vec(Θ_u).
Eigen::MatrixXd variantMap(ModelVariant v);

/// Sets res.precisionShortfall when the largest U at 1 g (expanded_uncertainty.h) exceeds
/// `requireUMg` (mg; ≤ 0: no target), saying from the fit's own budget what would reach it: how
/// many mounts, or what fixture precision. fitSession calls it with FitOptions::requireUMg; the
/// joint fit calls it too.
void checkPrecisionTarget(FitResult &res, double requireUMg);

/// Names of the entries of vec(Θ): "T[x,y]", "A[z,xy]", "b[y]", ...
std::string parameterName(int vecIndex);

} // namespace accelcal
