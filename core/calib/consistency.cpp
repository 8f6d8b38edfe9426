#include "core/calib/consistency.h"

#include "core/base/strformat.h"
#include "core/calib/joint.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

namespace {
} // namespace

void assessConsistency(FitResult &res, const SessionInfo &info, const ConsistencyLimits &lim,
                       const SensorModel *startModel, double startSphereSigmaMps2,
                       double flagThreshold)
{
    if (!res.determined)
        return;
    const double g = info.gravity;
    std::vector<Diagnosis> &out = res.inconsistencies;
    using A = DiagnosisArg;
    const int total = static_cast<int>(res.trials.size());
    if (total > 0 && res.usedTrials < lim.minUsedFraction * total)
        out.push_back({DiagnosisCode::TrialsRejected,
                       {A::integer(total - res.usedTrials), A::integer(total)},
                       {}});
    const double ratio = res.dof > 0 ? res.chi2 / res.dof : 0.0;
    if (ratio > lim.maxChi2PerDof)
        out.push_back({DiagnosisCode::TrialsDisagree,
                       {A::number(ratio, 'g', 3), A::number(lim.maxChi2PerDof, 'g', 3)},
                       {}});
    if (info.nominalScale > 0.0)
        for (int i = 0; i < 3; ++i) {
            const double k = res.model.T()(i, i) * info.nominalScale / g; // 1 at nominal
            if (!(std::abs(k - 1.0) <= lim.maxScaleDeviation))
                out.push_back({DiagnosisCode::SensitivityOffNominal,
                               {A::name(kAxisName[i]), A::number(info.nominalScale / k, 'g', 4),
                                A::number(100.0 * (1.0 / k - 1.0), 'f', 0, true),
                                A::number(info.nominalScale, 'g', 6)},
                               {}});
        }
    if (!(res.rmsStaticMps2 <= lim.maxStaticRmsG * g))
        out.push_back(
            {DiagnosisCode::RestsDisagree,
             {A::number(res.rmsStaticMps2, 'g', 3), A::number(100.0 * lim.maxStaticRmsG, 'f', 0)},
             {}});
    else if (!(res.staticModelErrorMps2 <= lim.maxModelErrorG * g))
        out.push_back({DiagnosisCode::ModelErrorLarge,
                       {A::number(res.staticModelErrorMps2, 'g', 3),
                        A::number(100.0 * lim.maxModelErrorG, 'f', 1)},
                       {}});
    if (res.fixturePrecisionEstimated && res.fixturePrecisionAtBound)
        out.push_back(
            {DiagnosisCode::PlacementsAtBound, {A::number(res.fixturePrecisionDeg, 'f', 1)}, {}});
    // A fixture beyond the range where the stated U was shown to hold (docs/accuracy.md) is
    // imprecise, not wrong: the calibration is exported, with that said.
    if (!(res.fixturePrecisionDeg <= lim.maxFixturePrecisionDeg) && !res.fixturePrecisionAtBound)
        res.notes.push_back({res.fixturePrecisionEstimated
                                 ? DiagnosisCode::FitNoteFixtureBeyondCheckedEstimated
                                 : DiagnosisCode::FitNoteFixtureBeyondChecked,
                             {A::number(res.fixturePrecisionDeg, 'f', 2),
                              A::number(lim.maxFixturePrecisionDeg, 'f', 2)},
                             {}});
    if (startModel && startSphereSigmaMps2 > 0.0) {
        const double change = maxChangeOnSphere(res.model, *startModel, g);
        res.staticStartChangeMps2 = change;
        const double limit =
            std::max(lim.startChangeSigma * startSphereSigmaMps2, lim.startChangeFloorG * g);
        if (change > limit)
            out.push_back({DiagnosisCode::SlidesPullAway,
                           {A::number(change, 'g', 3), A::number(limit, 'g', 3)},
                           {}});
    }
    // The accuracy the fit states, over the 0.9–1.1 g shell (a fixed lattice of directions at
    // 0.9, 1.0 and 1.1 g, mapped to raw readings through the fit itself).
    {
        Vec3 sum = Vec3::Zero();
        int count = 0;
        constexpr int n = 60;
        for (int i = 0; i < n; ++i) {
            const double z = 1.0 - 2.0 * (i + 0.5) / n;
            const double rho = std::sqrt(1.0 - z * z);
            const Vec3 u(rho * std::cos(2.399963 * i), rho * std::sin(2.399963 * i), z);
            for (double m : {0.9, 1.0, 1.1}) {
                Vec3 e;
                if (!invertModel(res.model, u * (m * g), e, 1e-12 * g))
                    continue;
                sum += res.outputSigma(e).cwiseAbs2();
                ++count;
            }
        }
        if (count > 0)
            res.predictedMse = sum / count;
        // Against the paper's Table 1: a line of the output, not a refusal (an imprecise
        // calibration is exported with its uncertainty; --require-u makes precision a gate).
        bool within = true;
        for (int i = 0; i < 3; ++i)
            within = within && res.predictedMse[i] <= lim.maxPredictedMse[i];
        res.tableOneComparison = strformat(
            "predicted MSE x / y / z over the 0.9–1.1 g shell: %.3g / %.3g / %.3g (m/s²)²: %s the "
            "paper's Table 1 (%.3g / %.3g / %.3g)",
            res.predictedMse[0], res.predictedMse[1], res.predictedMse[2],
            within ? "within" : "above", lim.maxPredictedMse[0], lim.maxPredictedMse[1],
            lim.maxPredictedMse[2]);
    }
    if (out.empty())
        return;
    // The trials to redo first: the largest normalised residuals.
    std::vector<const TrialFit *> used;
    for (const TrialFit &t : res.trials)
        if (t.used)
            used.push_back(&t);
    std::sort(used.begin(), used.end(), [](const TrialFit *a, const TrialFit *b) {
        return a->normalisedResidual > b->normalisedResidual;
    });
    // Only what disagrees is blamed: a trial beyond the flag threshold.
    Diagnosis worst{DiagnosisCode::AdviceRedoTrials, {}, {}};
    for (std::size_t i = 0; i < used.size() && res.redo.size() < 5; ++i) {
        if (!(used[i]->normalisedResidual > flagThreshold))
            break;
        res.redo.push_back(used[i]->id);
        worst.items.push_back(
            {DiagnosisCode::RedoTrialItem,
             {A::name(used[i]->id), A::number(used[i]->normalisedResidual, 'f', 1)},
             {}});
    }
    res.advice = {
        {DiagnosisCode::AdviceCheckSession, {}, {}},
        worst.items.empty()
            ? Diagnosis{DiagnosisCode::AdviceNoSingleTrial, {A::number(flagThreshold, 'f', 0)}, {}}
            : worst,
        {DiagnosisCode::AdviceForce, {}, {}}};
}

} // namespace accelcal
