#include "core/sim/accuracy.h"

#include "core/calib/expanded_uncertainty.h"

#include "core/calib/plan.h"
#include "core/sim/sensor_presets.h"
#include "core/sim/session_sim.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace accelcal::sim {

Vec3 paperTable1Mse()
{
    return Vec3(0.00145, 0.00576, 0.0315);
}

AccuracyOutcome judgeAgainstTruth(const FitResult &fit, const SensorModel &truth, double gravity,
                                  std::uint64_t seed, int points)
{
    AccuracyOutcome out;
    std::mt19937_64 rng(seed * 2654435761ULL + 5);
    std::normal_distribution<double> n(0.0, 1.0);
    std::uniform_real_distribution<double> mag(0.9, 1.1);
    int in1 = 0, in2 = 0, count = 0;
    for (int i = 0; i < points; ++i) {
        const Vec3 f = Vec3(n(rng), n(rng), n(rng)).normalized() * (mag(rng) * gravity);
        Vec3 e;
        if (!invertModel(truth, f, e, 1e-12 * gravity))
            continue;
        const Vec3 err = fit.model.apply(e) - f;
        const Vec3 sigma = fit.outputSigma(e);
        for (int r = 0; r < 3; ++r) {
            const double z = std::abs(err[r]) / std::max(sigma[r], 1e-300);
            out.worstZ = std::max(out.worstZ, z);
            in1 += z <= 1.0;
            in2 += z <= 2.0;
            ++count;
            out.mse[r] += err[r] * err[r];
        }
    }
    const int perAxis = std::max(1, count / 3);
    out.mse /= static_cast<double>(perAxis);
    out.within1 = count > 0 ? static_cast<double>(in1) / count : 0.0;
    out.within2 = count > 0 ? static_cast<double>(in2) / count : 0.0;
    return out;
}

AccuracyOutcome runAccuracyCase(const AccuracyCase &c, const FitOptions &opt)
{
    SessionSimOptions so;
    SensorPreset preset;
    if (!sensorPreset(c.sensor, preset))
        return {0, 0, false, false, true, "unknown sensor " + c.sensor};
    so.truth = presetTruth(preset, so.bench.rateHz);
    so.op = c.op;
    so.bench.placementErrorDeg = c.placementErrorDeg;
    so.bench.wobbleDeg = 0.05;
    so.bench.caliperSigmaMm = 0.02;
    const SimulatedSession s = simulateSession(recommendedPlan(), so, c.seed);
    const FitResult f = fitSession(s.info, s.samples, opt);
    AccuracyOutcome out;
    if (f.determined && f.exportable())
        out = judgeAgainstTruth(f, s.truth.model, s.info.gravity, c.seed);
    out.trials = static_cast<int>(f.trials.size());
    out.accepted = f.usedTrials;
    out.determined = f.determined;
    out.exported = f.exportable();
    if (!out.exported) {
        out.why = f.whyNotExportable();
        return out;
    }
    const Vec3 paper = paperTable1Mse();
    if (out.worstZ > 5.0)
        out.why = "an error over 5σ on the shell";
    // Less precise than the paper is not wrong when the fit states it: one session's MSE
    // scatters about the predicted one (twice it is not rare at 0.8°), so an MSE above the table
    // is wrong only when it is also over 4 times what the fit predicted (its σ 2 times too small).
    for (int r = 0; r < 3; ++r)
        if (out.mse[r] > paper[r] && out.mse[r] > 4.0 * f.predictedMse[r])
            out.why = "an MSE above the paper's Table 1 and over 4 times the predicted one";
    out.wrong = !out.why.empty();
    return out;
}

double fractionOutsideU(const FitResult &fit, const SensorModel &truth, double gravity,
                        std::uint64_t seed, int points)
{
    std::mt19937_64 rng(seed * 7727 + 3);
    std::normal_distribution<double> n(0.0, 1.0);
    int outside = 0, count = 0;
    for (int i = 0; i < points; ++i) {
        const Vec3 f = Vec3(n(rng), n(rng), n(rng)).normalized() * gravity;
        Vec3 raw;
        if (!invertModel(truth, f, raw, 1e-9))
            continue;
        const Vec3 err = (fit.model.apply(raw) - f).cwiseAbs();
        const Vec3 U = expandedUncertaintyAt(fit, raw);
        for (int a = 0; a < 3; ++a) {
            outside += err[a] > U[a];
            ++count;
        }
    }
    return count > 0 ? static_cast<double>(outside) / count : 1.0;
}

} // namespace accelcal::sim
