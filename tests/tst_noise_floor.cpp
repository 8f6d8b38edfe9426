// The noise floor of a table verification (core/verify/noise_floor.h) on synthetic data with a
// known sensor and known noise: the floor measured on rests matches diag(T·Σ·Tᵀ), the floor
// removed leaves the calibration error it should, and the MLP's Jacobian is the network's; the
// held-out error of eq. 3.4 recovers a known calibration error from noisy cell means.
#include "core/model/constants.h"
#include "core/verify/network_uncertainty.h"
#include "core/verify/noise_floor.h"

#include "core/base/input_error.h"

#include <Eigen/LU>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_noise_floor {

using namespace accelcal;

constexpr double kScale = 16384.0; // counts per g (MPU-6050 at ±2 g)

/// The true sensor: f = T·E + b, T ≈ g/scale with 1-2 % scale error and small misalignment.
SensorModel truth()
{
    Mat3 T;
    T << 1.01, 0.004, -0.003, //
        0.002, 0.985, 0.006,  //
        -0.005, 0.001, 1.02;
    T *= kStandardGravity / kScale;
    return SensorModel::fromBlocks(ModelKind::Linear, T, Mat3::Zero(), Mat3::Zero(),
                                   Vec3(0.3, -0.2, 0.5));
}

/// Raw output of `model` for specific force `f` (m/s²), plus noise of σ `sigma` counts per axis.
Vec3 rawFor(const SensorModel &model, const Vec3 &f, const Vec3 &sigma, std::mt19937_64 &rng)
{
    std::normal_distribution<double> n(0.0, 1.0);
    const Vec3 e = model.T().inverse() * (f - model.b());
    return e + Vec3(sigma(0) * n(rng), sigma(1) * n(rng), sigma(2) * n(rng));
}

struct Synthetic
{
    SampleSeries samples;          ///< rests, then the verification run
    std::vector<TimeWindow> rests; ///< 12 static holds of 3 s
    PairedSeries verification;     ///< 30 s of periodic motion at 100 Hz
};

Synthetic synthetic(const Vec3 &sigma, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    const SensorModel m = truth();
    Synthetic s;
    double t = 0.0;
    const Vec3 ups[6] = {Vec3::UnitX(),  -Vec3::UnitX(), Vec3::UnitY(),
                         -Vec3::UnitY(), Vec3::UnitZ(),  -Vec3::UnitZ()};
    for (int w = 0; w < 12; ++w) {
        const Vec3 f =
            kStandardGravity *
            (ups[w % 6] + (w >= 6 ? Vec3(0.3 * ups[(w + 2) % 6]) : Vec3::Zero())).normalized();
        s.rests.push_back({"p" + std::to_string(w), t, t + 9.995});
        for (int i = 0; i < 1000; ++i, t += 0.01) {
            s.samples.t.push_back(t);
            s.samples.e.push_back(rawFor(m, f, sigma, rng));
        }
        t += 1.0; // handling between holds: no samples
    }
    const int n = 3000;
    s.verification.raw.resize(n, 3);
    s.verification.reference.resize(n, 3);
    for (int i = 0; i < n; ++i, t += 0.01) {
        const Vec3 f(3.0 * std::sin(1.3 * t), 4.0 * std::cos(0.7 * t),
                     kStandardGravity + 5.0 * std::sin(0.9 * t + 0.4));
        s.verification.t.push_back(t);
        s.verification.raw.row(i) = rawFor(m, f, sigma, rng).transpose();
        s.verification.reference.row(i) = f.transpose();
    }
    return s;
}

Vec3 analyticFloor(const Vec3 &sigma)
{
    const Mat3 T = truth().T();
    return (T * sigma.cwiseProduct(sigma).asDiagonal() * T.transpose()).diagonal();
}

TEST(NoiseFloor, RestsRecoverTheFloorOfTheTrueNoiseOverSeveralSeeds)
{
    const Vec3 sigma(60.0, 65.0, 75.0); // counts: MPU-6050 class
    const Vec3 expected = analyticFloor(sigma);
    // The rule of thumb of the header: (g/scale·σ)² to the scale error of T.
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(expected(k), std::pow(kStandardGravity / kScale * sigma(k), 2),
                    0.05 * expected(k));
    const SensorModel model = truth();
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        const Synthetic s = synthetic(sigma, seed);
        const RawNoise noise = noiseFromRests(s.samples, s.rests, "synthetic rests");
        EXPECT_EQ(noise.windows, 12);
        EXPECT_EQ(noise.samples, 12 * 1000);
        EXPECT_DOUBLE_EQ(noise.dof, 12.0 * 1000.0 - 12.0); // relative σ of the floor: 1.3 %
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(noise.sigma()(k), sigma(k), 0.025 * sigma(k)) << "seed " << seed;
        const std::vector<TableComparison> rows =
            verifyAgainstTable(s.verification, &model, nullptr, &noise);
        ASSERT_EQ(rows.size(), 1u);
        ASSERT_TRUE(rows[0].floor.has_value());
        const NoiseFloor &f = *rows[0].floor;
        for (int k = 0; k < 3; ++k) {
            // Within a few % of the analytic floor ...
            EXPECT_NEAR(f.floor(k), expected(k), 0.05 * expected(k)) << "seed " << seed << " " << k;
            // ... and the MSE of the exact calibration is the floor: excess 0 within its σ.
            EXPECT_NEAR(rows[0].metrics.mse(k), expected(k), 0.1 * expected(k));
            EXPECT_LT(std::abs(f.excess(k)), 4.0 * f.excessSigma(k)) << "seed " << seed << " " << k;
            EXPECT_GT(f.excessSigma(k), 0.0);
            EXPECT_LT(f.excessSigma(k), 0.1 * expected(k));
        }
    }
}

TEST(NoiseFloor, RemovingTheFloorLeavesTheCalibrationError)
{
    const Vec3 sigma(65.0, 65.0, 65.0);
    const Synthetic s = synthetic(sigma, 7);
    const RawNoise noise = noiseFromRests(s.samples, s.rests, "synthetic rests");
    // A calibration with bias errors of 0.03, 0, −0.05 m/s²: MSE − floor ≈ δb².
    SensorModel wrong = truth();
    const Vec3 db(0.03, 0.0, -0.05);
    wrong.theta.col(theta_cols::b) += db;
    const std::vector<TableComparison> rows =
        verifyAgainstTable(s.verification, &wrong, nullptr, &noise);
    const NoiseFloor &f = *rows[0].floor;
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(f.excess(k), db(k) * db(k), 4.0 * f.excessSigma(k)) << k;
        EXPECT_NEAR(f.excess(k) + f.floor(k), rows[0].metrics.mse(k), 1e-15);
    }
    // Without noise information: the metrics alone, no floor.
    EXPECT_FALSE(verifyAgainstTable(s.verification, &wrong, nullptr, nullptr)[0].floor);
}

TEST(NoiseFloor, NoiseModelGivesTheWhitePartAtTheSampleRate)
{
    NoiseModel m;
    m.whiteNoiseDensity = Vec3(6.5, 7.0, 8.0); // counts/√Hz
    m.biasInstability = Vec3(3.0, 3.0, 3.0);
    const RawNoise n = noiseFromModel(m, 100.0, "noise.json");
    EXPECT_EQ(n.origin, NoiseOrigin::Model);
    EXPECT_EQ(n.dof, 0.0);
    EXPECT_NEAR(n.sigma()(0), 65.0, 1e-9);
    EXPECT_NEAR(n.sigma()(2), 80.0, 1e-9);
    EXPECT_EQ(n.covariance(0, 1), 0.0);
    EXPECT_NE(n.source.find("noise.json"), std::string::npos);
}

TEST(NoiseFloor, TooFewRestsAreRefusedWithWhere)
{
    const Synthetic s = synthetic(Vec3::Constant(65.0), 1);
    std::vector<TimeWindow> one{s.rests.front(), {"short", 0.0, 0.05}};
    try {
        noiseFromRests(s.samples, one, "the static trials");
        FAIL() << "one usable rest was accepted";
    } catch (const InputError &e) {
        EXPECT_NE(std::string(e.what()).find("the static trials"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("at least two rests"), std::string::npos) << e.what();
    }
}

TEST(NoiseFloor, MlpJacobianIsTheNetworksAndCancelsAgainstTheSameMap)
{
    // A linear network y = N_out⁻¹(W·N_in(E) + b): its Jacobian is diag(1/g_out)·W·diag(g_in).
    const Synthetic s = synthetic(Vec3::Constant(65.0), 2);
    nn::Mlp net(3, {}, 3);
    net.initialise(5);
    net.inputNorm = nn::MinMax::fit(s.verification.raw.transpose());
    net.outputNorm = nn::MinMax::fit(s.verification.reference.transpose());
    const Mat3 W = net.layers().front().W;
    const Mat3 expected =
        net.outputNorm.gain().cwiseInverse().asDiagonal() * W * net.inputNorm.gain().asDiagonal();
    const std::vector<Mat3> J = mlpJacobians(net, s.verification.raw);
    ASSERT_EQ(J.size(), static_cast<std::size_t>(s.verification.size()));
    for (std::size_t i : {std::size_t(0), J.size() / 2, J.size() - 1})
        EXPECT_LT((J[i] - expected).norm(), 1e-9 * expected.norm()) << i;
    // The same map as "slide calibration" and as network: their difference has no noise floor.
    const SensorModel same = SensorModel::fromBlocks(
        ModelKind::Linear, expected, Mat3::Zero(), Mat3::Zero(), net.predict(Vec3::Zero()).col(0));
    const RawNoise noise = noiseFromRests(s.samples, s.rests, "synthetic rests");
    const std::vector<TableComparison> rows =
        verifyAgainstTable(s.verification, &same, &net, &noise);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2].id, "slide_vs_mlp");
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(rows[0].floor->floor(k), rows[1].floor->floor(k),
                    1e-6 * rows[0].floor->floor(k));
        EXPECT_LT(rows[2].floor->floor(k), 1e-12 * rows[0].floor->floor(k));
    }
}

/// Held-out pairs as a table campaign gives them: cell means of n samples (n from 1, a cell a
/// fast rotation crosses once, to 500, a held tilt), each raw mean carrying σ/√n of noise.
/// The calibration `model` errs by +δ_k on one half of the pairs and −δ_k on the other.
TablePairs heldOutPairs(const SensorModel &model, const Vec3 &delta, const Vec3 &sigma,
                        std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    const int counts[] = {1, 1, 2, 3, 5, 5, 7, 7, 9, 12, 30, 500};
    TablePairs p;
    const int n = 600;
    p.x.resize(3, n);
    p.t.resize(3, n);
    for (int h = 0; h < n; ++h) {
        const Vec3 f = kStandardGravity * Vec3(u(rng), u(rng), u(rng));
        const int c = counts[h % 12];
        p.counts.push_back(c);
        // The model reads f + (±δ) at the noise-free raw output of f.
        const Vec3 wrong = f + (h % 2 == 0 ? delta : Vec3(-delta));
        p.x.col(h) = rawFor(model, wrong, sigma / std::sqrt(static_cast<double>(c)), rng);
        p.t.col(h) = f;
    }
    return p;
}

TEST(HeldOutError, RecoversAKnownCalibrationErrorFromNoisyCellMeansWithAnHonestSigma)
{
    // MPU-6050 noise (65.5 counts, 4 mg a sample): one sample's floor is 1.5e-3 (m/s²)²; the
    // error to find, 3 mg on x, 1 mg on y and none on z, is 2.5e-5 .. 0 of it.
    const Vec3 sigma(65.5, 65.5, 65.5), delta(0.03, 0.01, 0.0);
    RawNoise noise;
    noise.origin = NoiseOrigin::Model; // exact: no degrees of freedom term
    noise.covariance = sigma.cwiseProduct(sigma).asDiagonal();
    const SensorModel m = truth();
    const int seeds = 300;
    Vec3 sumZ = Vec3::Zero(), sumZ2 = Vec3::Zero();
    for (int seed = 0; seed < seeds; ++seed) {
        const TablePairs p = heldOutPairs(m, delta, sigma, 100 + seed);
        const HeldOutError e = heldOutError(m, p, &noise);
        ASSERT_TRUE(e.noiseRemoved);
        for (int k = 0; k < 3; ++k) {
            const double z = (e.mse(k) - delta(k) * delta(k)) / e.mseSigma(k);
            sumZ(k) += z;
            sumZ2(k) += z * z;
        }
        if (seed == 0) {
            // The raw MSE holds the noise; its floor is the pairs' own, by hand: F = (T Σ Tᵀ)_kk
            // / n, weighted by (F + median F)⁻².
            const Vec3 perSample = analyticFloor(sigma);
            for (int k = 0; k < 3; ++k) {
                std::vector<double> F;
                for (int c : p.counts)
                    F.push_back(perSample(k) / c);
                std::vector<double> sorted = F;
                std::sort(sorted.begin(), sorted.end());
                const double typical = sorted[sorted.size() / 2];
                double sw = 0.0, swf = 0.0;
                for (double f : F) {
                    const double w = 1.0 / ((f + typical) * (f + typical));
                    sw += w;
                    swf += w * f;
                }
                EXPECT_NEAR(e.floor(k), swf / sw, 1e-12 * swf / sw) << k;
                EXPECT_GT(e.rawMse(k), e.floor(k)) << k; // the pairs are noisy
            }
        }
    }
    for (int k = 0; k < 3; ++k) {
        const double mean = sumZ(k) / seeds, sd = std::sqrt(sumZ2(k) / seeds - mean * mean);
        // Unbiased (the mean z within 3 standard errors of 0) and σ as stated (its spread 1).
        EXPECT_LT(std::abs(mean), 3.0 / std::sqrt(static_cast<double>(seeds)) * 1.2) << k;
        EXPECT_GT(sd, 0.85) << k;
        EXPECT_LT(sd, 1.15) << k;
    }
    // Without a noise estimate the bound holds the noise: far above δ².
    const HeldOutError bound = heldOutError(m, heldOutPairs(m, delta, sigma, 7), nullptr);
    EXPECT_FALSE(bound.noiseRemoved);
    EXPECT_GT(bound.mse(2), 1e-4);
    const nn::OutputUncertainty u = networkUncertainty(bound);
    EXPECT_FALSE(u.noiseRemoved);
    EXPECT_NEAR(u.expanded(2), 2.0 * std::sqrt(bound.mse(2) + bound.mseSigma(2)), 1e-15);
}

TEST(HeldOutError, BlockFoldsHoldOutWholeBlocksOfReferenceSpaceInBalancedFolds)
{
    // 400 pairs spread over ±1.5 g: eq. 3.5's blocks (cubes of 4 m/s²) go whole to one fold.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.5 * kStandardGravity, 1.5 * kStandardGravity);
    TablePairs p;
    const int n = 400;
    p.x.resize(3, n);
    p.t.resize(3, n);
    for (int h = 0; h < n; ++h) {
        p.t.col(h) = Vec3(u(rng), u(rng), u(rng));
        p.x.col(h) = 1000.0 * p.t.col(h);
        p.counts.push_back(1 + h % 5);
    }
    const BlockFolds options;
    const std::vector<int> fold = blockFolds(p, options);
    ASSERT_EQ(fold.size(), static_cast<std::size_t>(n));
    std::map<std::tuple<long long, long long, long long>, int> blockFold;
    std::vector<int> perFold(static_cast<std::size_t>(options.folds), 0);
    std::size_t largestBlock = 0;
    std::map<std::tuple<long long, long long, long long>, std::size_t> blockSize;
    for (int h = 0; h < n; ++h) {
        const auto key =
            std::make_tuple(static_cast<long long>(std::floor(p.t(0, h) / options.blockMps2)),
                            static_cast<long long>(std::floor(p.t(1, h) / options.blockMps2)),
                            static_cast<long long>(std::floor(p.t(2, h) / options.blockMps2)));
        const int f = fold[static_cast<std::size_t>(h)];
        ASSERT_GE(f, 0);
        ASSERT_LT(f, options.folds);
        const auto [it, inserted] = blockFold.emplace(key, f);
        EXPECT_EQ(it->second, f) << "a block split between folds";
        largestBlock = std::max(largestBlock, ++blockSize[key]);
        ++perFold[static_cast<std::size_t>(f)];
    }
    const auto [lo, hi] = std::minmax_element(perFold.begin(), perFold.end());
    EXPECT_LE(static_cast<std::size_t>(*hi - *lo), largestBlock); // dealt to the emptiest fold
    EXPECT_EQ(blockFolds(p, options), fold);                      // deterministic for a seed
    BlockFolds other = options;
    other.seed = 2;
    EXPECT_NE(blockFolds(p, other), fold);

    // Each fold is predicted by a network trained on the others alone: here a "network" that
    // outputs its training targets' mean, so the held-out error is known by hand.
    int trainings = 0;
    Eigen::Index trainedOn = 0;
    const NetworkTrainer meanOf = [&](const Eigen::MatrixXd &x, const Eigen::MatrixXd &t) {
        ++trainings;
        trainedOn += x.cols();
        nn::Mlp net(3, {}, 3);
        std::vector<nn::Layer> layers = net.layers();
        layers.back().b = t.rowwise().mean();
        net.setLayers(layers);
        return net;
    };
    const HeldOutError e = blockHeldOutError(p, meanOf, options, nullptr);
    EXPECT_EQ(trainings, options.folds);
    EXPECT_EQ(trainedOn, static_cast<Eigen::Index>(options.folds - 1) * n);
    EXPECT_EQ(e.pairs, n);
    Vec3 mse = Vec3::Zero();
    for (int f = 0; f < options.folds; ++f) {
        Vec3 sum = Vec3::Zero();
        int in = 0;
        for (int h = 0; h < n; ++h)
            if (fold[static_cast<std::size_t>(h)] != f) {
                sum += p.t.col(h);
                ++in;
            }
        for (int h = 0; h < n; ++h)
            if (fold[static_cast<std::size_t>(h)] == f)
                mse += (p.t.col(h) - sum / in).cwiseAbs2();
    }
    mse /= n;
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(e.mse(k), mse(k), 1e-9 * mse(k)) << k;

    // The stated U is the larger of eq. 3.4's and eq. 3.5's, per axis.
    HeldOutError nearby = e;
    nearby.mse = Vec3(4.0 * e.mse(0), 0.25 * e.mse(1), e.mse(2));
    const nn::OutputUncertainty both = networkUncertainty(nearby, e);
    const nn::OutputUncertainty a = networkUncertainty(nearby), b = networkUncertainty(e);
    for (int k = 0; k < 3; ++k)
        EXPECT_DOUBLE_EQ(both.expanded(k), std::max(a.expanded(k), b.expanded(k))) << k;
    EXPECT_DOUBLE_EQ(both.mse(0), nearby.mse(0));
    EXPECT_DOUBLE_EQ(both.mse(1), e.mse(1));
    EXPECT_EQ(both.pairs, 2 * n);
}

} // namespace tst_noise_floor
