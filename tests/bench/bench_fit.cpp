// Fit of a recommended-plan session (60 trials × 7 s at 100 Hz) including segmentation, and the
// segmentation alone in the same run (the share of the fit spent finding rests and motion).
#include "core/calib/estimator.h"
#include "core/signal/segment.h"
#include "core/sim/session_sim.h"

#include <benchmark/benchmark.h>

namespace {

const accelcal::sim::SimulatedSession &session()
{
    static const accelcal::sim::SimulatedSession s = [] {
        accelcal::sim::SessionSimOptions o;
        o.bench.placementErrorDeg = 0.1;
        o.bench.wobbleDeg = 0.05;
        o.bench.caliperSigmaMm = 0.02;
        return accelcal::sim::simulateSession(accelcal::recommendedPlan(), o, 1);
    }();
    return s;
}

void BM_FitRecommendedSession(benchmark::State &state)
{
    const auto &s = session();
    for (auto _ : state) {
        const accelcal::FitResult f = accelcal::fitSession(s.info, s.samples, {});
        benchmark::DoNotOptimize(f.model.theta.data());
    }
    state.counters["trials"] = static_cast<double>(s.info.trials.size());
    state.counters["samples"] = static_cast<double>(s.samples.size());
}

void BM_SegmentationOnly(benchmark::State &state)
{
    const auto &s = session();
    for (auto _ : state)
        for (const accelcal::Trial &t : s.info.trials) {
            const accelcal::Segmentation seg = accelcal::segmentTrial(s.samples, t);
            benchmark::DoNotOptimize(seg.motion.begin);
        }
}

} // namespace

BENCHMARK(BM_FitRecommendedSession)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SegmentationOnly)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
