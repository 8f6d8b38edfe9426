#pragma once
/// \file expanded_uncertainty.h
/// The expanded uncertainty a calibration certificate states (GUM, JCGM 100:2008, §6): per output
/// axis of the calibrated specific force (x, y, z of the fixture frame, m/s²), U = k·u_c with
/// k = 2 (about 95 % coverage for a near-normal error), and its budget by source
/// (docs/physics.md §7, "Expanded uncertainty (GUM, k = 2)").
///
/// What U covers: the uncertainty of what the calibrated sensor reads, i.e. of the error
/// f̂(E) − f(E) of the calibrated output at a given raw reading E (f̂ the fitted model, f the
/// sensor's true response), that the calibration leaves and that no averaging of readings takes
/// away. u_c is FitResult::outputSigma: the parameter covariance propagated to f̂(E), plus the
/// static model error σ_m, the pinned model's '1 g sphere' convention term and the linear model's
/// unmodelled quadratic terms, in quadrature (docs/physics.md §2, "Model choice").
///
/// What U does not cover: the noise of the reading itself. One raw sample of an MPU-6050 carries
/// about 4 mg (1σ) of noise, several times the calibration's u_c; how much of it a user sees
/// depends on the rate and averaging of the readings, not on the calibration, and including it
/// would hide the calibration's own quality. It is stated separately (sampleNoiseSigma), with the
/// U of a reading made from one raw sample (sampleExpandedWorst, both in quadrature), for a user
/// who reads single samples.
///
/// Orientations: a Fibonacci sphere of directions d (deterministic); at each, the raw reading E
/// at which the fitted model reads f̂ = |f|·d is found with invertModel, and u_c is evaluated
/// there. "At 1 g": |f| = g (the session's local gravity). "Over the session's range": |f| at
/// evenly spaced magnitudes from the smallest to the largest calibrated magnitude the session's
/// data showed (see ExpandedUncertaintyOptions::smoothingS), always including 1 g.
///
/// The budget: u_c² at each point is the sum of one variance per source (UncertaintySource); the
/// budget of an axis is the mean of each over the shell's points, so the parts add up to the mean
/// u_c², (RMS U / 2)². The parameter covariance is split by FitResult::covarianceBySource (the
/// weighted least squares sandwich per source of the rows' covariance, estimator.h).
///
/// Refusals (valid = false, every U = +inf, and `refusal` says why): the fit is not determined; its
/// covariance or model is not finite; the information of the variant's free parameters is
/// singular (a combination the data do not see at all, whose zero covariance from the solver's
/// pseudo-inverse would otherwise read as perfectly known); or the fitted model cannot be inverted
/// at some orientation. A fit that is determined but not exportable (FitResult::exportable) gets
/// its U, with exportable = false and the reason.

#include "core/calib/estimator.h"
#include "core/io/samples.h"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace accelcal {

/// Where a part of u_c² comes from.
enum class UncertaintySource {
    Noise,       ///< sensor noise in the rows (rest means, slide integrals, bias floor)
    Fixture,     ///< placement error of the fixture, σ_p (estimated or given)
    Caliper,     ///< the caliper's σ (FitOptions::caliperSigmaMm)
    Integration, ///< the trapezoid rule's error in the slides' integrals (Richardson estimate)
    Model,       ///< model error: σ_m in the rows and in the output, '1 g sphere' convention,
                 ///< unmodelled quadratic terms (Type B: the part's nonlinearity bound)
    Excess,      ///< residuals larger than all of the above predict: the χ²/dof scaling
    Parameters,  ///< the whole parameter covariance, when it is not split by source (joint fits)
};
constexpr int kUncertaintySourceCount = 7;

/// Stable keys for files: "noise", "fixture", "caliper", "integration", "model", "excess",
/// "parameters".
std::string sourceKey(UncertaintySource s);
/// In words for the fit output: "sensor noise", "fixture placement", ...
std::string describe(UncertaintySource s);

/// Direction i of n on the Fibonacci sphere (unit vector): the orientations U is evaluated at.
Vec3 fibonacciDirection(int i, int n);

/// u_c² of the calibrated output at one raw reading, split by source.
struct OutputBudget
{
    OutputBudget();
    /// variance[s][r]: the part of u_c² of output axis r (fixture frame) from source s, (m/s²)².
    std::array<Vec3, kUncertaintySourceCount> variance;
    Vec3 total() const; ///< u_c² per axis, (m/s²)²: the sum over sources
};

/// u_c² at raw reading `raw` (device units) by source. Its total equals outputSigma(raw)² (to
/// rounding). Does not check the fit (see expandedUncertainty's refusals).
OutputBudget outputBudget(const FitResult &fit, const Vec3 &raw);

/// The coverage factor for ν effective degrees of freedom at 95.45 % (JCGM 100:2008 Table G.2,
/// interpolated in 1/ν): 13.97 at ν = 1, 2.28 at 10, 2.13 at 20; 2 from ν = 50 on (and for
/// ν ≤ 0: no estimate).
double coverageFactorFor(double dof);

/// ν_eff of the fit's u_c (ExpandedUncertainty::effectiveDof), from its budget over 500
/// directions at 1 g; +inf when σ_p was given or the covariance is not split by source.
/// fitSession stores it in FitResult::effectiveDof, which the functions here read.
double effectiveDegreesOfFreedom(const FitResult &fit);

/// U = k·u_c per output axis (m/s², fixture frame) at raw reading `raw` (k as expandedUncertainty
/// states it): the interval of the calibrated output f̂(raw). +inf on every axis when the fit is not
/// determined or its covariance is not finite; the full checks are expandedUncertainty's.
Vec3 expandedUncertaintyAt(const FitResult &fit, const Vec3 &raw);

/// Why no expanded uncertainty can be stated for `fit` (empty when it can): not determined, not
/// finite, or the information of the free parameters singular.
Diagnosis uncertaintyRefusal(const FitResult &fit);

/// U of one output axis over a shell of orientations.
struct AxisUncertainty
{
    double worstMps2 = std::numeric_limits<double>::infinity(); ///< largest U over the points
    double rmsMps2 = std::numeric_limits<double>::infinity();   ///< 2·√(mean u_c²) over them
    /// Mean of each source's part of u_c² over the points, (m/s²)² (k = 1): they add up to
    /// (rmsMps2 / 2)².
    std::array<double, kUncertaintySourceCount> budget{};
    /// budget[s] as a fraction of their sum (0 when the sum is 0).
    double share(UncertaintySource s) const;
};

/// A shell of specific-force magnitudes × the directions, in g (the session's gravity).
struct UncertaintyShell
{
    double minG = 1.0, maxG = 1.0;
    int points = 0;                        ///< orientations evaluated (directions × magnitudes)
    std::array<AxisUncertainty, 3> axis{}; ///< x, y, z of the fixture frame
};

struct ExpandedUncertaintyOptions
{
    int directions = 1000; ///< Fibonacci-sphere directions (at least 500 are used)
    int magnitudes = 5;    ///< magnitudes across the session's range, both ends included (≥ 2)
    /// The session's range: the calibrated magnitude |f̂|/g of every used trial's rest mean and,
    /// over each slide's integration window, of the moving mean of the raw samples over this long
    /// (s; the segmentation's motion statistic, docs/physics.md §2 "Finding rest and motion").
    /// The mean takes most of the sample noise out; what is left (σ/√(rate·smoothingS), about
    /// 0.7 mg for an MPU-6050 at 100 Hz) still widens the range a little, never narrows it.
    double smoothingS = 0.3;
};

struct ExpandedUncertainty
{
    bool valid = false;
    Diagnosis refusal; ///< when !valid: why, in one sentence (uncertainty.*)
    /// k: 2 (95.45 % for a normal error) when every source is known to many degrees of freedom;
    /// with σ_p estimated from few mounts, Student's t for the effective degrees of freedom
    /// (coverageFactorFor(effectiveDof)).
    double coverageFactor = 2.0;
    /// Welch–Satterthwaite ν_eff of u_c (JCGM 100:2008 G.4.1): ν_p·(u_c²/u_fixture²)² for the
    /// worst axis at 1 g, ν_p = FitResult::fixturePrecisionDof; +inf when σ_p was given.
    double effectiveDof = std::numeric_limits<double>::infinity();
    double gravity = kStandardGravity; ///< m/s², the session's (1 g, and mg = 1e-3·g)
    int directions = 0;                ///< per magnitude
    UncertaintyShell oneG;             ///< |f| = 1 g
    UncertaintyShell session;          ///< the session's range of magnitudes
    bool sessionRangeMeasured = false; ///< false: no trial data: session = the 1 g shell
    bool budgetSplit = false;          ///< false: UncertaintySource::Parameters holds it whole
    /// One raw sample's noise through the fitted model (m/s², 1σ, RMS over the 1 g directions;
    /// the median over the used trials of each rest's per-sample σ): not part of U.
    Vec3 sampleNoiseSigma = Vec3::Zero();
    /// U of a reading made from one raw sample, 2·√(u_c² + sample noise²), worst over the 1 g
    /// directions (m/s²).
    Vec3 sampleExpandedWorst = Vec3::Constant(std::numeric_limits<double>::infinity());
    bool exportable = false;
    std::string notExportable; ///< FitResult::whyNotExportable when determined but not exportable
};

/// The expanded uncertainty of `fit`, made from `samples` (the session's samples, for its range
/// of magnitudes and nothing else; an empty series gives the 1 g shell as the session's).
ExpandedUncertainty expandedUncertainty(const FitResult &fit, const SampleSeries &samples,
                                        const ExpandedUncertaintyOptions &opt = {});

/// Plain English lines for the fit output and the certificate, e.g.
///   "x: U(k=2) at 1 g = 3.1 mg worst, 2.2 mg RMS over 1000 orientations; over the session's
///    0.998–1.003 g: 3.1 mg worst, 2.2 mg RMS"
///   "x budget (share of u_c² at 1 g): sensor noise 40 %, fixture placement 45 %, ..."
/// with mg = 1e-3·g (g the session's gravity). A refusal gives one line saying why.
std::vector<std::string> describeExpandedUncertainty(const ExpandedUncertainty &u);

/// The sources a budget states, in the order it states them: split by source, or (a joint fit)
/// the whole parameter covariance and the model error's own terms.
std::vector<UncertaintySource> statedSources(const ExpandedUncertainty &u);

/// One entry of a record's budget.
struct UncertaintyBudgetEntry
{
    std::string source;    ///< sourceKey()
    double variance = 0.0; ///< mean part of u_c² over the shell, (m/s²)² (k = 1)
    double fraction = 0.0; ///< of the record's u_c² (a record's fractions add up to 1)
};

/// One output axis over one shell, flat, for serialising.
struct ExpandedUncertaintyRecord
{
    std::string range;                     ///< "1g" (|f| = 1 g) or "session" (the session's range)
    std::string axis;                      ///< "x", "y", "z": output axis, fixture frame
    double minG = 1.0, maxG = 1.0;         ///< magnitudes spanned, g
    double coverageFactor = 2.0;           ///< k
    int points = 0;                        ///< orientations evaluated
    double worstMps2 = 0.0, rmsMps2 = 0.0; ///< U, m/s²
    double worstMg = 0.0, rmsMg = 0.0;     ///< U, mg (1e-3·g, the session's g)
    /// Not part of U; the same in both ranges (evaluated at 1 g): one raw sample's noise, 1σ, and
    /// the U of a single-sample reading, m/s².
    double sampleNoiseSigmaMps2 = 0.0, sampleExpandedWorstMps2 = 0.0;
    /// noise, fixture, caliper, integration, model, excess when split; parameters, model when not.
    std::vector<UncertaintyBudgetEntry> budget;
};

/// Six records (1 g then session; x, y, z); none when !u.valid (see u.refusal).
std::vector<ExpandedUncertaintyRecord> expandedUncertaintyRecords(const ExpandedUncertainty &u);

} // namespace accelcal
