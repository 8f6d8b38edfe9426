// CSV reading throughput: our from_chars reader against a naive std::getline + std::stod reader,
// on the same in-memory 1 M-line file, in the same run.
#include "core/io/samples_csv.h"

#include <benchmark/benchmark.h>

#include <random>
#include <sstream>
#include <string>

namespace {

const std::string &testFile()
{
    static const std::string text = [] {
        std::mt19937 rng(1);
        std::normal_distribution<double> n(0.0, 40.0);
        std::string s = "t,ex,ey,ez\n";
        for (int i = 0; i < 1000000; ++i) {
            s += accelcal::formatSampleLine(
                i * 0.01,
                accelcal::Vec3(std::round(n(rng)), std::round(n(rng)), 16384 + std::round(n(rng))));
            s += '\n';
        }
        return s;
    }();
    return text;
}

void BM_ReadCsv_AccelCal(benchmark::State &state)
{
    const std::string &text = testFile();
    for (auto _ : state) {
        auto r = accelcal::parseSamplesCsv(text, "bench.csv");
        benchmark::DoNotOptimize(r.samples.e.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
    state.SetItemsProcessed(state.iterations() * 1000000);
}

void BM_ReadCsv_NaiveGetlineStod(benchmark::State &state)
{
    const std::string &text = testFile();
    for (auto _ : state) {
        std::istringstream in(text);
        std::string line;
        std::getline(in, line);
        accelcal::SampleSeries s;
        while (std::getline(in, line)) {
            std::istringstream ls(line);
            std::string field;
            double v[4];
            int c = 0;
            while (c < 4 && std::getline(ls, field, ','))
                v[c++] = std::stod(field);
            s.push(v[0], accelcal::Vec3(v[1], v[2], v[3]));
        }
        benchmark::DoNotOptimize(s.e.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
    state.SetItemsProcessed(state.iterations() * 1000000);
}

} // namespace

BENCHMARK(BM_ReadCsv_AccelCal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadCsv_NaiveGetlineStod)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
