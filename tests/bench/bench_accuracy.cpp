// The accuracy matrix (core/sim/accuracy.h): sensor × operator × placement error × seeds, each a
// simulated session of the recommended plan fitted as `accelcal fit` does. Prints one row per
// cell. Not a timed test: run it by hand (docs/accuracy.md):
//   build/release/bench/bench_accuracy [--seeds N] [--sensor NAME] [--operator NAME]
//                                      [--placement DEG] [--first-seed S]
#include "core/sim/accuracy.h"
#include "core/sim/sensor_presets.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

using namespace accelcal;
using namespace accelcal::sim;

namespace {

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char **argv)
{
    int seeds = 30;
    std::uint64_t firstSeed = 1;
    std::vector<std::string> sensors;
    std::vector<OperatorKind> ops;
    std::vector<double> placements;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string k = argv[i], v = argv[i + 1];
        if (k == "--seeds")
            seeds = std::max(1, std::atoi(v.c_str()));
        else if (k == "--first-seed")
            firstSeed = std::strtoull(v.c_str(), nullptr, 10);
        else if (k == "--sensor")
            sensors.push_back(v);
        else if (k == "--placement")
            placements.push_back(std::atof(v.c_str()));
        else if (k == "--operator") {
            OperatorKind o;
            if (!operatorByName(v, o)) {
                std::fprintf(stderr, "unknown operator %s\n", v.c_str());
                return 2;
            }
            ops.push_back(o);
        }
    }
    if (sensors.empty())
        for (const SensorPreset &p : sensorPresets())
            sensors.push_back(p.name);
    if (ops.empty())
        ops = {OperatorKind::Gentle, OperatorKind::Brisk, OperatorKind::Rough};
    if (placements.empty())
        placements = {0.1, 0.3, 0.8};
    std::printf("%-8s %-7s %5s %9s %10s %10s %10s %7s %7s %8s %6s\n", "sensor", "operator", "place",
                "accepted", "mse_x", "mse_y", "mse_z", "in1σ", "in2σ", "refused", "wrong");
    for (const std::string &sensor : sensors)
        for (OperatorKind op : ops)
            for (double place : placements) {
                std::vector<AccuracyOutcome> out(static_cast<std::size_t>(seeds));
                std::vector<std::thread> pool;
                const unsigned workers = std::max(1u, std::thread::hardware_concurrency());
                for (unsigned w = 0; w < workers; ++w)
                    pool.emplace_back([&, w] {
                        for (std::size_t k = w; k < out.size(); k += workers)
                            out[k] = runAccuracyCase({sensor, op, place, firstSeed + k});
                    });
                for (std::thread &t : pool)
                    t.join();
                int trials = 0, accepted = 0, refused = 0, wrong = 0;
                std::vector<double> mx, my, mz;
                double in1 = 0.0, in2 = 0.0;
                int exported = 0;
                for (const AccuracyOutcome &o : out) {
                    trials += o.trials;
                    accepted += o.accepted;
                    refused += !o.exported;
                    wrong += o.wrong;
                    if (o.exported) {
                        mx.push_back(o.mse.x());
                        my.push_back(o.mse.y());
                        mz.push_back(o.mse.z());
                        in1 += o.within1;
                        in2 += o.within2;
                        ++exported;
                    }
                    if (std::getenv("ACCELCAL_BENCH_VERBOSE") && !o.why.empty())
                        std::fprintf(stderr, "  %s %s %.1f: %s\n", sensor.c_str(),
                                     operatorName(op).c_str(), place, o.why.c_str());
                }
                std::printf("%-8s %-8s %5.1f %8.1f%% %10.3g %10.3g %10.3g %6.0f%% %6.0f%% %5d/%-2d "
                            "%6d\n",
                            sensor.c_str(), operatorName(op).c_str(), place,
                            100.0 * accepted / std::max(1, trials), median(mx), median(my),
                            median(mz), exported ? 100.0 * in1 / exported : 0.0,
                            exported ? 100.0 * in2 / exported : 0.0, refused, seeds, wrong);
                std::fflush(stdout);
            }
    return 0;
}
