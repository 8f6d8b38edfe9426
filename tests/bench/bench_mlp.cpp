// MLP training and inference on the simulated table campaign (50,50 tansig, as the paper):
//  - wall time to a fixed validation MSE: Levenberg–Marquardt against gradient descent with
//    momentum (the paper's trainer), on the same data, division and initial weights;
//    scikit-learn's MLPRegressor (lbfgs, adam) runs on the same exported data in
//    tests/bench/bench_mlp_sklearn.py (run `bench_mlp --export=FILE` first);
//  - the cost of one LM epoch (JᵀJ accumulation, and the Cholesky solve);
//  - inference throughput (samples/s).
#include "core/nn/train.h"
#include "core/sim/table_sim.h"
#include "core/verify/table_pairs.h"

#include <Eigen/Cholesky>
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>

using namespace accelcal;

namespace {

/// Normalised validation MSE every trainer must reach (≈ 2.2e−4 (m/s²)² with the campaign's
/// ±14.9 m/s² output range, i.e. below a tenth of the paper's Z and Y figures).
constexpr double kTargetValidationMse = 1e-6;

struct Data
{
    nn::MatrixXd x, t; ///< raw counts / m/s², one sample per column
};

const Data &data()
{
    static const Data d = [] {
        sim::VirtualSensor sensor(sim::randomTruth(sim::TruthOptions{}, 1), 2);
        SampleSeries samples;
        const sim::TableCampaign c =
            sim::simulateTableCampaign(sensor, sim::TableCampaignOptions{}, 0.0, 3, samples);
        std::vector<TimeWindow> w;
        for (const TableExperiment &e : c.table.experiments)
            w.push_back({e.id, e.tBegin, e.tEnd});
        const PairedSeries p = pairWithReference(samples, c.reference, w, "bench");
        const Eigen::Index stride = (p.size() + 999) / 1000; // as train-nn --max-samples 1000
        Data out;
        const Eigen::Index n = (p.size() + stride - 1) / stride;
        out.x.resize(3, n);
        out.t.resize(3, n);
        for (Eigen::Index i = 0; i < n; ++i) {
            out.x.col(i) = p.raw.row(i * stride).transpose();
            out.t.col(i) = p.reference.row(i * stride).transpose();
        }
        return out;
    }();
    return d;
}

nn::TrainOptions options(nn::Trainer trainer)
{
    nn::TrainOptions o;
    o.trainer = trainer;
    o.hidden = {50, 50};
    o.seed = 1;
    o.validationGoal = kTargetValidationMse;
    o.maxValidationFailures = 1000000; // time to target: no early stop
    o.maxEpochs = trainer == nn::Trainer::LevenbergMarquardt ? 200 : 200000;
    o.learningRate = 0.2; // the largest that stays stable on this data (0.5 diverges)
    return o;
}

void trainToTarget(benchmark::State &state, nn::Trainer trainer, double timeLimitS)
{
    nn::TrainOptions o = options(trainer);
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        o.progress = [t0, timeLimitS](const nn::EpochReport &) {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() <
                   timeLimitS;
        };
        const nn::TrainResult r = nn::train(data().x, data().t, o);
        state.counters["epochs"] = r.epochs;
        state.counters["val_mse"] = r.history.back().validation;
        state.counters["reached"] = r.reason == nn::StopReason::Goal ? 1.0 : 0.0;
    }
}

void BM_TrainToTarget_LM(benchmark::State &state)
{
    trainToTarget(state, nn::Trainer::LevenbergMarquardt, 600.0);
}

void BM_TrainToTarget_GDM(benchmark::State &state)
{
    trainToTarget(state, nn::Trainer::GradientDescentMomentum, 300.0);
}

void BM_LmNormalEquations(benchmark::State &state)
{
    nn::Mlp net(3, {50, 50}, 3);
    net.initialise(1);
    const nn::Index n = 700; // the 70 % training share of 1000 samples
    const nn::MatrixXd xn = nn::MatrixXd::Random(3, n);
    nn::RowMatrixXd J;
    nn::MatrixXd JtJ(net.weightCount(), net.weightCount());
    for (auto _ : state) {
        JtJ.setZero();
        for (nn::Index first = 0; first < n; first += 128) {
            net.jacobian(xn, first, std::min<nn::Index>(128, n - first), J);
            JtJ.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
        }
        benchmark::DoNotOptimize(JtJ.data());
    }
}

void BM_LmCholesky(benchmark::State &state)
{
    const nn::Index w = 2903;
    const nn::MatrixXd B = nn::MatrixXd::Random(w, w);
    nn::MatrixXd A = B * B.transpose();
    A.diagonal().array() += 1.0;
    for (auto _ : state) {
        Eigen::LLT<nn::MatrixXd, Eigen::Lower> llt(A);
        benchmark::DoNotOptimize(llt.matrixLLT().data());
    }
}

void BM_Inference(benchmark::State &state)
{
    nn::Mlp net(3, {50, 50}, 3);
    net.initialise(1);
    net.inputNorm = nn::MinMax::fit(data().x);
    net.outputNorm = nn::MinMax::fit(data().t);
    const nn::Index batch = state.range(0);
    const nn::MatrixXd x = nn::MatrixXd::Random(3, batch) * 20000.0;
    for (auto _ : state) {
        nn::MatrixXd y = net.predict(x);
        benchmark::DoNotOptimize(y.data());
    }
    state.SetItemsProcessed(state.iterations() * batch);
}

/// The exact samples and division of the C++ runs, for the scikit-learn script.
bool exportData(const char *path)
{
    const Data &d = data();
    const nn::Division div = nn::divideRandom(d.x.cols(), 0.7, 0.15, 0.15, 1);
    std::vector<char> split(static_cast<std::size_t>(d.x.cols()), 't');
    for (nn::Index i : div.validation)
        split[static_cast<std::size_t>(i)] = 'v';
    for (nn::Index i : div.test)
        split[static_cast<std::size_t>(i)] = 's';
    std::ofstream out(path);
    out.precision(17);
    out << "# target_validation_mse=" << kTargetValidationMse << "\nsplit,ex,ey,ez,fx,fy,fz\n";
    for (nn::Index i = 0; i < d.x.cols(); ++i)
        out << split[static_cast<std::size_t>(i)] << ',' << d.x(0, i) << ',' << d.x(1, i) << ','
            << d.x(2, i) << ',' << d.t(0, i) << ',' << d.t(1, i) << ',' << d.t(2, i) << '\n';
    return static_cast<bool>(out);
}

} // namespace

BENCHMARK(BM_TrainToTarget_LM)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_TrainToTarget_GDM)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_LmNormalEquations)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LmCholesky)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Inference)->Arg(1)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--export=", 9) == 0) {
            if (!exportData(argv[i] + 9)) {
                std::fprintf(stderr, "bench_mlp: cannot write %s\n", argv[i] + 9);
                return 1;
            }
            std::printf("wrote %s\n", argv[i] + 9);
            return 0;
        }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
