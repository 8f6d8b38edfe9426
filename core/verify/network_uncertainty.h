#pragma once
/// \file network_uncertainty.h
/// How far a calibration is from the table on pairs it was not fitted to, with the pairs' own
/// noise removed, and the expanded uncertainty of the MLP's output that follows (docs/physics.md
/// §3, "The MLP's uncertainty", eq. 3.4).
///
/// A held-out pair h is a cell mean of n_h table samples (table_pairs.h): raw x̄_h (device units)
/// and reference t̄_h (m/s², fixture frame, exact). A calibration y (m/s², fixture frame) errs
/// on axis k by
///     d_hk = y_k(x̄_h) − t̄_hk = c_hk + ν_hk,    ν_hk ~ N(0, F_hk),   F_hk = (J_h·Σ·J_hᵀ)_kk / n_h
/// with c_hk its calibration error there, Σ the raw per-sample noise covariance and J_h = ∂y/∂E
/// at x̄_h (the pair's noise through the calibration). E[d_hk² − F_hk] = c_hk², so
///     ĉ_k² = Σ_h w_hk·(d_hk² − F_hk) / Σ_h w_hk,      w_hk = (F_hk + F̃_k)⁻²
///     σ(ĉ_k²)² = Σ_h w_hk²·(d_hk² − F_hk − ĉ_k²)² / (Σ_h w_hk)² · N/(N − 1) + 2·F̄_k²/ν     (3.4)
/// over the N pairs, with F̃_k the median of F_hk over them, F̄_k their weighted mean and ν the
/// degrees of freedom of Σ's estimate (none for a noise model). The weights take the noisiest
/// pairs down (a cell that a fast rotation crosses once holds one sample: F is 100 times a held
/// tilt's, and d² − F varies as F²) without letting any pair count more than a typical one: the
/// precise pairs are the held tilts, where a network is at its best, and weighting by precision
/// alone, (F_hk + ĉ_k²)⁻², understated the error 2 to 5 times on the verification runs of
/// simulated campaigns. σ is the spread of the pairs' own terms, whatever the noise's shape.

#include "core/model/sensor_model.h"
#include "core/nn/mlp.h"
#include "core/verify/noise_floor.h"
#include "core/verify/table_pairs.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace accelcal {

/// A calibration's error on held-out pairs, per fixture axis.
struct HeldOutError
{
    Vec3 mse = Vec3::Zero();      ///< ĉ² of eq. 3.4, (m/s²)²; may be negative within the noise
    Vec3 mseSigma = Vec3::Zero(); ///< σ(ĉ²), (m/s²)²
    Vec3 rawMse = Vec3::Zero();   ///< mean d², (m/s²)², the pairs' noise in it
    Vec3 floor = Vec3::Zero();    ///< F̄, the weighted mean of F (m/s²)²
    long long pairs = 0;
    /// False without a noise estimate: then mse = rawMse and mseSigma its standard error, an
    /// upper bound of the calibration error that holds the pairs' noise.
    bool noiseRemoved = false;
};

/// Eq. 3.4 for outputs `y` (3 × N, m/s²) with Jacobians `jacobians` (N, m/s² per raw unit) on
/// `pairs` (N ≥ 1); `noise` null: the noise is not removed.
HeldOutError heldOutError(const Eigen::MatrixXd &y, const std::vector<Mat3> &jacobians,
                          const TablePairs &pairs, const RawNoise *noise);
/// The network's (its Jacobian by mlpJacobians()).
HeldOutError heldOutError(const nn::Mlp &net, const TablePairs &pairs, const RawNoise *noise);
/// The 30-parameter model's (its exact Jacobian).
HeldOutError heldOutError(const SensorModel &model, const TablePairs &pairs, const RawNoise *noise);

/// Eq. 3.5's blocks: the cubes of edge `blockMps2` of reference space (m/s², fixture frame)
/// whose pairs are held out together, in `folds` folds, dealt in a random order (`seed`).
struct BlockFolds
{
    /// About 0.4 g: eight of eq. 3.1's cells, an arc of a rate experiment or a few held tilts;
    /// wide enough that a held-out block's pairs are about as far from the training pairs as a
    /// verification run's samples between sparse experiments are (on foreign table sessions,
    /// tests/coverage/table_coverage_bench.py, 2.5 m/s² covered 94.5 / 97.5 / 98.0 % of the
    /// true error, 4 m/s² 95.1 / 97.8 / 98.2 %; docs/accuracy.md).
    double blockMps2 = 4.0;
    int folds = 5;
    std::uint64_t seed = 1;
};

/// The fold (0 … folds − 1) of every pair of `pairs`: the pairs whose references fall in one
/// block are one block, and the blocks, in a random order, go one by one to the fold that holds
/// the fewest pairs so far. Deterministic for a seed (its own Fisher–Yates on std::mt19937_64).
std::vector<int> blockFolds(const TablePairs &pairs, const BlockFolds &options);

/// Trains a network of the kind whose uncertainty is stated on the pairs x (3 × N, raw) →
/// t (3 × N, m/s²), with that network's options.
using NetworkTrainer = std::function<nn::Mlp(const Eigen::MatrixXd &x, const Eigen::MatrixXd &t)>;

/// Eq. 3.5: every pair of a fold predicted by a network `train`ed on the other folds (a fold
/// whose complement has fewer than 10 pairs is skipped), and eq. 3.4 over all of them at once.
/// The held-out pairs of eq. 3.4 are cells next to cells the network was fitted to, on the same
/// trajectories; these are blocks away from them, as a verification run's samples between the
/// table experiments are.
HeldOutError blockHeldOutError(const TablePairs &pairs, const NetworkTrainer &train,
                               const BlockFolds &options, const RawNoise *noise);

/// The expanded uncertainty (k = 2) of a network's output from its held-out error: per axis
///     U_k = 2·√(max(ĉ_k², 0) + σ(ĉ_k²))      (m/s²)
/// the mean squared error raised by one σ of its estimate, so that an error the held-out pairs
/// cannot resolve is stated as the bound they can (docs/physics.md §3, "The MLP's uncertainty").
/// Without the noise removed it is 2·√(mean d² + its standard error), an upper bound.
nn::OutputUncertainty networkUncertainty(const HeldOutError &e);
/// The larger of the two per axis (docs/physics.md eq. 3.5): the held-out pairs' `nearby`
/// (eq. 3.4) and the held-out blocks' `blocks`; its mse and mseSigma are the chosen one's, its
/// pairs the two counts' sum.
nn::OutputUncertainty networkUncertainty(const HeldOutError &nearby, const HeldOutError &blocks);

} // namespace accelcal
