// Target-driven sessions against the fixed 84-trial plan (core/sim/sequential_session.h): per
// sensor × operator × fixture precision, over seeds, the modelled bench time (median and 90th
// percentile), the trial count and how each stopped, for targets of 5 mg and 2 mg, and the
// fraction of the stopped sessions' orientations whose true error exceeds the stated U; and, in
// the same run on the same seeds, the fixed recommended plan's bench time and U. Not a timed
// test: run it by hand (docs/accuracy.md, "Target-driven sessions"):
//   build/release/bench/bench_session_target [--seeds N] [--sensor NAME] [--operator NAME]
//                                            [--placement DEG] [--trace 1]
// --trace 1 prints each session's steps (trials, U, the U expected after the proposed trial,
// state, bench minutes), to see where a cell's time goes.
#include "core/sim/accuracy.h"
#include "core/sim/sensor_presets.h"
#include "core/sim/sequential_session.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace accelcal;
using namespace accelcal::sim;

namespace {

double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t i = std::min(
        v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
    return v[i];
}

SessionSimOptions cellOptions(const std::string &sensor, OperatorKind op, double placementDeg)
{
    SessionSimOptions so;
    SensorPreset preset;
    if (!sensorPreset(sensor, preset)) {
        std::fprintf(stderr, "bench_session_target: unknown sensor '%s'\n", sensor.c_str());
        std::exit(2);
    }
    so.truth = presetTruth(preset, so.bench.rateHz);
    so.bench = handBuiltBench();
    so.bench.placementErrorDeg = placementDeg;
    so.op = op;
    return so;
}

double worstUMg(const SessionFitOutcome &o, double gravity)
{
    if (!o.uncertainty || !o.uncertainty->valid)
        return 0.0;
    const auto &a = o.uncertainty->oneG.axis;
    return std::max({a[0].worstMps2, a[1].worstMps2, a[2].worstMps2}) / (1e-3 * gravity);
}

} // namespace

int main(int argc, char **argv)
{
    int seeds = 10;
    std::vector<std::string> sensors = {"mpu6050", "adxl345", "adxl355", "lis3dh"};
    std::vector<OperatorKind> ops = {OperatorKind::Gentle, OperatorKind::Brisk};
    std::vector<double> placements = {0.1, 0.3};
    bool sensorGiven = false, opGiven = false, placementGiven = false, trace = false;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string k = argv[i], v = argv[i + 1];
        if (k == "--seeds") {
            seeds = std::max(1, std::atoi(v.c_str()));
        } else if (k == "--sensor") {
            if (!sensorGiven)
                sensors.clear();
            sensorGiven = true;
            sensors.push_back(v);
        } else if (k == "--operator") {
            OperatorKind o;
            if (!operatorByName(v, o)) {
                std::fprintf(stderr, "bench_session_target: unknown operator '%s'\n", v.c_str());
                return 2;
            }
            if (!opGiven)
                ops.clear();
            opGiven = true;
            ops.push_back(o);
        } else if (k == "--trace") {
            trace = v != "0";
        } else if (k == "--placement") {
            if (!placementGiven)
                placements.clear();
            placementGiven = true;
            placements.push_back(std::atof(v.c_str()));
        } else {
            std::fprintf(stderr, "bench_session_target: unknown option '%s'\n", k.c_str());
            return 2;
        }
    }
    std::printf("target-driven sessions vs the fixed 84-trial plan, %d seeds per cell; bench time "
                "modelled (remount, window, caliper entry: core/sim/sequential_session.h)\n",
                seeds);
    std::printf("%-8s %-6s %5s %6s | %9s %9s %7s %8s %8s %9s | %9s %7s %6s\n", "sensor", "op",
                "fix", "target", "med min", "p90 min", "trials", "reached", "unreach", "outside U",
                "fixed min", "fixed U", "secs");
    const auto t0 = std::chrono::steady_clock::now();
    for (const std::string &sensor : sensors)
        for (OperatorKind op : ops)
            for (double placement : placements) {
                const SessionSimOptions so = cellOptions(sensor, op, placement);
                std::vector<double> fixedMin, fixedU;
                for (int s = 1; s <= seeds; ++s) {
                    const SimulatedSession fixed =
                        simulateSession(recommendedPlan(), so, static_cast<std::uint64_t>(s));
                    const SessionFitOutcome o =
                        runSessionFit(fixed.info, fixed.samples, "fixed plan", {});
                    fixedMin.push_back(benchTimeS(fixed.info, op) / 60.0);
                    fixedU.push_back(worstUMg(o, fixed.info.gravity));
                }
                for (double target : {5.0, 2.0}) {
                    const auto c0 = std::chrono::steady_clock::now();
                    std::vector<double> minutes, trials;
                    int reached = 0, unreachable = 0;
                    double outside = 0.0;
                    for (int s = 1; s <= seeds; ++s) {
                        SequentialOptions opt;
                        opt.sim = so;
                        opt.target.targetUMg = target;
                        const SequentialOutcome r =
                            runSequentialSession(opt, static_cast<std::uint64_t>(s));
                        if (trace)
                            for (const SequentialStep &st : r.steps)
                                std::printf("  seed %d  %2d trials  U %7.2f mg  next %7.2f mg  "
                                            "%-12s %5.1f min\n",
                                            s, st.trials, st.uMg, st.expectedUMg,
                                            stateKey(st.state).c_str(), st.benchS / 60.0);
                        minutes.push_back(r.benchS / 60.0);
                        trials.push_back(r.progress.trials);
                        if (r.progress.state == SessionState::Reached) {
                            ++reached;
                            outside += fractionOutsideU(r.fit.fit, r.session.truth.model,
                                                        r.session.info.gravity,
                                                        static_cast<std::uint64_t>(s));
                        }
                        unreachable += r.progress.state == SessionState::Unreachable;
                    }
                    const double secs =
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - c0)
                            .count();
                    std::printf(
                        "%-8s %-6s %4.1f° %4.0fmg | %9.1f %9.1f %7.0f %7d%% %7d%% %9s | "
                        "%9.1f %5.2fmg %6.1f\n",
                        sensor.c_str(), operatorName(op).c_str(), placement, target,
                        quantile(minutes, 0.5), quantile(minutes, 0.9), quantile(trials, 0.5),
                        100 * reached / seeds, 100 * unreachable / seeds,
                        reached > 0 ? std::to_string(outside / reached).substr(0, 6).c_str() : "-",
                        quantile(fixedMin, 0.5), quantile(fixedU, 0.5), secs);
                    std::fflush(stdout);
                }
            }
    std::printf("total %.0f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
}
