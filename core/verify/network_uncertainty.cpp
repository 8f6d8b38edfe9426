#include "core/verify/network_uncertainty.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace accelcal {

HeldOutError heldOutError(const Eigen::MatrixXd &y, const std::vector<Mat3> &jacobians,
                          const TablePairs &pairs, const RawNoise *noise)
{
    HeldOutError e;
    const Eigen::Index n = pairs.size();
    e.pairs = static_cast<long long>(n);
    if (n == 0)
        return e;
    const Eigen::MatrixXd d2 = (y - pairs.t).cwiseAbs2(); // 3 × N
    e.rawMse = d2.rowwise().mean();
    if (!noise) {
        // Standard error of the mean of d²: the bound is stated with its own uncertainty.
        for (int k = 0; k < 3; ++k) {
            const double var = (d2.row(k).array() - e.rawMse(k)).square().sum() /
                               static_cast<double>(std::max<Eigen::Index>(n - 1, 1));
            e.mseSigma(k) = std::sqrt(var / static_cast<double>(n));
        }
        e.mse = e.rawMse;
        return e;
    }
    e.noiseRemoved = true;
    Eigen::MatrixXd F(3, n);
    for (Eigen::Index h = 0; h < n; ++h) {
        const Mat3 &J = jacobians[static_cast<std::size_t>(h)];
        F.col(h) = (J * noise->covariance * J.transpose()).diagonal() /
                   static_cast<double>(pairs.counts[static_cast<std::size_t>(h)]);
    }
    const Eigen::MatrixXd excess = d2 - F; // d² − F per pair, each an estimate of c²
    for (int k = 0; k < 3; ++k) {
        std::vector<double> f(static_cast<std::size_t>(n));
        for (Eigen::Index h = 0; h < n; ++h)
            f[static_cast<std::size_t>(h)] = F(k, h);
        std::nth_element(f.begin(), f.begin() + n / 2, f.end());
        const double typical = f[static_cast<std::size_t>(n / 2)];
        // A noise-free series (F = 0 almost everywhere) weighs every pair alike.
        const Eigen::ArrayXd w =
            typical > 0.0
                ? Eigen::ArrayXd((F.row(k).array() + typical).square().inverse().transpose())
                : Eigen::ArrayXd::Ones(n);
        const double sumW = w.sum();
        e.mse(k) = (w * excess.row(k).transpose().array()).sum() / sumW;
        e.floor(k) = (w * F.row(k).transpose().array()).sum() / sumW;
        double v = (w.square() * (excess.row(k).transpose().array() - e.mse(k)).square()).sum() /
                   (sumW * sumW);
        if (n > 1)
            v *= static_cast<double>(n) / static_cast<double>(n - 1);
        if (noise->dof > 0.0)
            v += 2.0 * e.floor(k) * e.floor(k) / noise->dof;
        e.mseSigma(k) = std::sqrt(v);
    }
    return e;
}

HeldOutError heldOutError(const nn::Mlp &net, const TablePairs &pairs, const RawNoise *noise)
{
    const Eigen::Matrix<double, Eigen::Dynamic, 3> raw = pairs.x.transpose();
    return heldOutError(net.predict(pairs.x), noise ? mlpJacobians(net, raw) : std::vector<Mat3>{},
                        pairs, noise);
}

HeldOutError heldOutError(const SensorModel &model, const TablePairs &pairs, const RawNoise *noise)
{
    Eigen::MatrixXd y(3, pairs.size());
    std::vector<Mat3> J;
    for (Eigen::Index h = 0; h < pairs.size(); ++h) {
        y.col(h) = model.apply(pairs.x.col(h));
        if (noise)
            J.push_back(model.jacobian(pairs.x.col(h)));
    }
    return heldOutError(y, J, pairs, noise);
}

std::vector<int> blockFolds(const TablePairs &pairs, const BlockFolds &options)
{
    const Eigen::Index n = pairs.size();
    std::map<std::tuple<long long, long long, long long>, std::vector<Eigen::Index>> blocks;
    for (Eigen::Index h = 0; h < n; ++h) {
        const auto key = [&](int k) {
            return static_cast<long long>(std::floor(pairs.t(k, h) / options.blockMps2));
        };
        blocks[{key(0), key(1), key(2)}].push_back(h);
    }
    std::vector<const std::vector<Eigen::Index> *> order;
    for (const auto &b : blocks)
        order.push_back(&b.second);
    std::mt19937_64 rng(options.seed);
    for (std::size_t i = order.size(); i > 1; --i)
        std::swap(order[i - 1], order[static_cast<std::size_t>(rng() % i)]);
    const int folds = std::max(1, options.folds);
    std::vector<long long> filled(static_cast<std::size_t>(folds), 0);
    std::vector<int> fold(static_cast<std::size_t>(n), 0);
    for (const std::vector<Eigen::Index> *b : order) {
        const auto f = static_cast<std::size_t>(std::min_element(filled.begin(), filled.end()) -
                                                filled.begin());
        for (Eigen::Index h : *b)
            fold[static_cast<std::size_t>(h)] = static_cast<int>(f);
        filled[f] += static_cast<long long>(b->size());
    }
    return fold;
}

HeldOutError blockHeldOutError(const TablePairs &pairs, const NetworkTrainer &train,
                               const BlockFolds &options, const RawNoise *noise)
{
    const std::vector<int> fold = blockFolds(pairs, options);
    const Eigen::Index n = pairs.size();
    std::vector<Eigen::Index> heldOut;
    Eigen::MatrixXd y(3, n);
    std::vector<Mat3> jacobians(static_cast<std::size_t>(n), Mat3::Zero());
    for (int f = 0; f < std::max(1, options.folds); ++f) {
        std::vector<Eigen::Index> in, out;
        for (Eigen::Index h = 0; h < n; ++h)
            (fold[static_cast<std::size_t>(h)] == f ? out : in).push_back(h);
        if (out.empty() || in.size() < 10)
            continue;
        Eigen::MatrixXd xi(3, static_cast<Eigen::Index>(in.size())), ti(xi.rows(), xi.cols());
        for (std::size_t i = 0; i < in.size(); ++i) {
            xi.col(static_cast<Eigen::Index>(i)) = pairs.x.col(in[i]);
            ti.col(static_cast<Eigen::Index>(i)) = pairs.t.col(in[i]);
        }
        const nn::Mlp net = train(xi, ti);
        Eigen::MatrixXd xo(3, static_cast<Eigen::Index>(out.size()));
        for (std::size_t i = 0; i < out.size(); ++i)
            xo.col(static_cast<Eigen::Index>(i)) = pairs.x.col(out[i]);
        const Eigen::MatrixXd yo = net.predict(xo);
        std::vector<Mat3> jo;
        if (noise)
            jo = mlpJacobians(net, xo.transpose());
        for (std::size_t i = 0; i < out.size(); ++i) {
            y.col(out[i]) = yo.col(static_cast<Eigen::Index>(i));
            if (noise)
                jacobians[static_cast<std::size_t>(out[i])] = jo[i];
            heldOut.push_back(out[i]);
        }
    }
    std::sort(heldOut.begin(), heldOut.end());
    TablePairs held;
    const auto m = static_cast<Eigen::Index>(heldOut.size());
    held.x.resize(3, m);
    held.t.resize(3, m);
    Eigen::MatrixXd yh(3, m);
    std::vector<Mat3> jh;
    for (Eigen::Index i = 0; i < m; ++i) {
        const Eigen::Index h = heldOut[static_cast<std::size_t>(i)];
        held.x.col(i) = pairs.x.col(h);
        held.t.col(i) = pairs.t.col(h);
        held.counts.push_back(pairs.counts[static_cast<std::size_t>(h)]);
        yh.col(i) = y.col(h);
        if (noise)
            jh.push_back(jacobians[static_cast<std::size_t>(h)]);
    }
    return heldOutError(yh, jh, held, noise);
}

nn::OutputUncertainty networkUncertainty(const HeldOutError &nearby, const HeldOutError &blocks)
{
    nn::OutputUncertainty u = networkUncertainty(nearby);
    if (blocks.pairs == 0)
        return u;
    const nn::OutputUncertainty b = networkUncertainty(blocks);
    for (int k = 0; k < 3; ++k)
        if (b.expanded(k) > u.expanded(k)) {
            u.expanded(k) = b.expanded(k);
            u.mse(k) = b.mse(k);
            u.mseSigma(k) = b.mseSigma(k);
        }
    u.pairs = nearby.pairs + blocks.pairs;
    u.noiseRemoved = nearby.noiseRemoved && blocks.noiseRemoved;
    return u;
}

nn::OutputUncertainty networkUncertainty(const HeldOutError &e)
{
    nn::OutputUncertainty u;
    u.coverageFactor = 2.0;
    u.pairs = e.pairs;
    u.noiseRemoved = e.noiseRemoved;
    u.expanded.resize(3);
    u.mse = e.mse;
    u.mseSigma = e.mseSigma;
    for (int k = 0; k < 3; ++k)
        u.expanded(k) = u.coverageFactor * std::sqrt(std::max(e.mse(k), 0.0) + e.mseSigma(k));
    return u;
}

} // namespace accelcal
