#include "core/sim/soak.h"

#include "core/model/session.h"

#include <stdexcept>

namespace accelcal::sim {

std::vector<Mat3> sixUpDownPoses()
{
    static const char *const kUpAlong[6][2] = {{"+z", "+x"}, {"-z", "+x"}, {"+x", "+y"},
                                               {"-x", "+y"}, {"+y", "+z"}, {"-y", "+z"}};
    std::vector<Mat3> out;
    for (const auto &ua : kUpAlong) {
        Mat3 R;
        std::string why;
        if (!placementFromUpAlong(ua[0], ua[1], R, why))
            throw std::logic_error(why);
        out.push_back(R);
    }
    return out;
}

SimulatedSoak simulateSoak(const SoakOptions &opt, std::uint64_t seed)
{
    SimulatedSoak s;
    BenchOptions b;
    b.rateHz = opt.rateHz;
    b.gravity = opt.truth.gravity;
    b.placementErrorDeg = opt.placementErrorDeg;
    b.wobbleDeg = 0.0;
    b.temperature = opt.temperature;
    s.truth = randomTruth(opt.truth, seed);
    Bench bench(VirtualSensor(s.truth, seed * 7919 + 1), b, seed * 104729 + 3);
    const std::vector<Mat3> poses =
        opt.poses.empty() ? std::vector<Mat3>{Mat3::Identity()} : opt.poses;
    const double each = opt.durationS / static_cast<double>(poses.size());
    for (std::size_t p = 0; p < poses.size(); ++p) {
        bench.setPose(poses[p]);
        s.trueR.push_back(bench.truePose());
        bench.generate(each * static_cast<double>(p + 1), s.samples);
    }
    return s;
}

} // namespace accelcal::sim
