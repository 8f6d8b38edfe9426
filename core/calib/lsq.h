#pragma once
/// \file lsq.h
/// The weighted least-squares machinery shared by the slide + static estimator (estimator.h)
/// and the joint mode (joint.h): whitening of per-trial row blocks by their covariance, the SVD
/// solve of the column-scaled design, observability from the eigen-decomposition of the Fisher
/// information (directions whose 1σ at 1 g exceeds a tolerance are undetermined, named in
/// words), the model ladder, and the covariance / χ² bookkeeping of a FitResult.
/// All in normalised units u = (E − c)/s (normalization.h); vec(Θ_u) column-major, index
/// 3·(regressor) + output.

#include "core/calib/estimator.h"
#include "core/calib/observations.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace accelcal::lsq {

/// Whitened rows: A·vec(Θ_u) ≈ y with unit, independent noise.
struct Design
{
    Eigen::MatrixXd A; ///< whitened rows × 30
    Eigen::VectorXd y;
    std::vector<Eigen::Index> start, count; ///< rows of each block
};

struct Solution
{
    Eigen::VectorXd theta30; ///< vec(Θ_u)
    Eigen::MatrixXd cov30;   ///< of vec(Θ_u), from the noise model (not χ²-scaled)
    double condition = 0.0;
};

/// Whitens each block by the Cholesky factor of its covariance, times √weight[k].
Design whiten(const std::vector<RowBlock> &blocks, const std::vector<double> &weight);
/// One block per mount (mounts.h): the blocks of the trials on mount m (mountOf[k] = m, in
/// order) stacked, with the covariance σ_p²·G_i·G_jᵀ between trials i and j of the same mount
/// that their shared placement error puts there (`sp2` = σ_p², rad²), and each trial's rows
/// scaled by √weight[k] (so that whitening the result equals whitening C/w per trial).
/// `rowsOf[k]` receives trial k's first row in the stacked rows and its count.
std::vector<RowBlock>
mergeMounts(const std::vector<RowBlock> &blocks, const std::vector<int> &mountOf, double sp2,
            const std::vector<double> &weight,
            std::vector<std::pair<Eigen::Index, Eigen::Index>> *rowsOf = nullptr);
/// Appends already whitened rows that belong to no trial (e.g. a gauge convention).
void appendRows(Design &d, const Eigen::MatrixXd &A, const Eigen::VectorXd &y);
/// Least squares for the parameters of `P` (30 × p: vec(Θ_u) = P·θ) by SVD of the column-scaled
/// design; returns vec(Θ_u) and its covariance.
Solution solve(const Design &d, const Eigen::MatrixXd &P);

Theta unvec(const Eigen::VectorXd &v);
Eigen::VectorXd vec(const Theta &t);
double median(std::vector<double> v);

/// The tolerance above which a combination counts as undetermined (see FitOptions).
double determinationTolerance(const Design &d, const FitOptions &opt);
/// 1σ (m/s² at 1 g) of every eigen-direction of the information of `P`'s parameters.
std::vector<double> directionSigmas(const Design &d, const Eigen::MatrixXd &P,
                                    Eigen::MatrixXd &vectors);
/// Orthonormal basis (30 × r) of the directions of vec(Θ_u) that `P`'s parameters do not
/// determine to `tol`, with their 1σ.
Eigen::MatrixXd undeterminedDirections(const Design &d, const Eigen::MatrixXd &P, double tol,
                                       std::vector<double> &sigmas);
/// Names undetermined directions (the 1 g sphere, A, T and b, S) in words.
std::vector<Undetermined> describeUndetermined(Eigen::MatrixXd U,
                                               const std::vector<double> &sigmas);
/// √(median normalised χ² / 0.9), at least 1: the scale for robust weights and flags.
double robustScale(const std::vector<TrialFit> &trials);

using Describer =
    std::function<std::vector<Undetermined>(const Eigen::MatrixXd &, const std::vector<double> &)>;
/// Whether directions above the tolerance are nevertheless determined by something other than
/// noise (e.g. the joint mode's output-frame rotations, which a stated fixture prior fixes).
using Acceptor = std::function<bool(const Eigen::MatrixXd &, const std::vector<double> &)>;

/// Walks the ladder of FitOptions::model (quadratic → pinned → linear for Auto) and picks the
/// richest variant `d` determines. Sets res.variant, res.undetermined, res.notes,
/// res.information, res.toleranceMps2 and, when none is determined, res.refusal (returns false).
bool chooseVariant(const Design &d, const FitOptions &opt, FitResult &res,
                   const Describer &describeFn = describeUndetermined,
                   const Acceptor &accept = nullptr);

/// The trials that segment, their observations and the normalisation (with a NoiseModel in
/// FitOptions, each rest's sample variance is replaced by the model's, see noise_model.h).
struct PreparedTrials
{
    std::vector<std::size_t> used; ///< indices into info.trials
    std::vector<TrialObservation> obs;
    Normalization norm;
    /// mountOf[k]: the mount of obs[k] (mounts.h); every used trial its own when the session
    /// states none and the recording shows handling between trials.
    std::vector<int> mountOf;
    int mounts = 0;
};

/// Segments every trial into res.trials; false (with res.refusal) when fewer than two are usable.
/// `extraMeans` (raw) join the rest means in choosing the normalisation (joint mode's poses).
bool prepareTrials(const SessionInfo &info, const SampleSeries &samples, const FitOptions &opt,
                   FitResult &res, PreparedTrials &out, const std::vector<Vec3> &extraMeans = {});
/// Median per-sample noise of the observations, in g (at least the floor).
double medianNoiseG(const std::vector<TrialObservation> &obs, const Normalization &norm);

/// Fills χ², dof, condition, the raw covariance (scaled by χ²/dof with a note when the
/// residuals exceed what the noise model predicts) and σ of res from a solution.
void finishCovariance(FitResult &res, const Solution &sol, const Design &d,
                      const Eigen::MatrixXd &P, const Normalization &norm);

/// Floor of the raw per-sample noise, in g (better than any MEMS sensor).
constexpr double kRawSigmaFloorG = 1e-4;

} // namespace accelcal::lsq
