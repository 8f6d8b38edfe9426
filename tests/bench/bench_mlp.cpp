// MLP training and inference on the simulated table campaign (50,50 tansig, as the paper):
//  - wall time to a fixed validation MSE: Levenberg–Marquardt against gradient descent with
//    momentum (the paper's trainer), on the same data, division and initial weights;
//    scikit-learn's MLPRegressor (lbfgs, adam) runs on the same exported data in
//    tests/bench/bench_mlp_sklearn.py (run `bench_mlp --export=FILE` first);
//  - the cost of one LM epoch: building the system (primal JᵀJ or dual JJᵀ) and one step;
//  - inference throughput (samples/s).
#include "core/nn/train.h"
#include "core/sim/table_sim.h"
#include "core/verify/table_pairs.h"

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
    o.regularization = 0.0;            // like for like with scikit-learn's alpha = 0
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

/// One LM epoch's system on the campaign's training share (700 samples, 2100 residuals,
/// 2903 weights), built in the primal (JᵀJ) or the dual (JJᵀ) form, and one step from it.
void lmSystem(benchmark::State &state, nn::LmSystem::Form form, bool solve)
{
    nn::Mlp net(3, {50, 50}, 3);
    net.initialise(1);
    net.inputNorm = nn::MinMax::fit(data().x);
    net.outputNorm = nn::MinMax::fit(data().t);
    const nn::MatrixXd xn = net.inputNorm.apply(data().x.leftCols(700));
    const nn::MatrixXd tn = net.outputNorm.apply(data().t.leftCols(700));
    const nn::LmSystem built(net, xn, tn, form);
    nn::VectorXd dw;
    for (auto _ : state) {
        if (solve) {
            benchmark::DoNotOptimize(built.step(1e-3, dw));
        } else {
            const nn::LmSystem s(net, xn, tn, form);
            benchmark::DoNotOptimize(s.sse());
        }
    }
}

void BM_LmBuild_Primal(benchmark::State &s)
{
    lmSystem(s, nn::LmSystem::Form::Primal, false);
}
void BM_LmBuild_Dual(benchmark::State &s)
{
    lmSystem(s, nn::LmSystem::Form::Dual, false);
}
void BM_LmStep_Primal(benchmark::State &s)
{
    lmSystem(s, nn::LmSystem::Form::Primal, true);
}
void BM_LmStep_Dual(benchmark::State &s)
{
    lmSystem(s, nn::LmSystem::Form::Dual, true);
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
BENCHMARK(BM_LmBuild_Primal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LmBuild_Dual)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LmStep_Primal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LmStep_Dual)->Unit(benchmark::kMillisecond);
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
