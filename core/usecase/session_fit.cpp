#include "core/usecase/session_fit.h"

#include "core/base/input_error.h"
#include "core/base/strformat.h"
#include "core/usecase/trial_overlap.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

std::vector<RankedPlacement> rankNextForSession(const FitResult &fit, const SessionInfo &info,
                                                const SampleSeries &samples)
{
    return rankNextPlacements(fit, candidatePlacements(), info.gravity, meanSampleRateHz(samples));
}

void comparePriorWithEstimate(FitResult &joint, const FitResult &plain, double priorDeg)
{
    if (!joint.determined || !plain.determined || !plain.fixturePrecisionEstimated ||
        !(plain.fixturePrecisionDof > 0.0))
        return;
    // σ̂ from ν degrees of freedom: relative 1σ about 1/√(2ν); the 2σ interval.
    const double est = plain.fixturePrecisionDeg;
    const double rel = 2.0 / std::sqrt(2.0 * plain.fixturePrecisionDof);
    const double lo = est * std::max(0.0, 1.0 - rel), hi = est * (1.0 + rel);
    if (priorDeg >= lo && priorDeg <= hi)
        return;
    using A = DiagnosisArg;
    const Diagnosis which{
        priorDeg < lo ? DiagnosisCode::FixturePriorBelow : DiagnosisCode::FixturePriorAbove,
        {A::number(priorDeg, 'g', 3), A::number(est, 'g', 2), A::number(lo, 'g', 2),
         A::number(hi, 'g', 2), A::integer(plain.mounts), A::number(est, 'g', 2)},
        {}};
    joint.notes.push_back(which);
    if (!joint.inconsistencies.empty()) {
        // The trials are not to blame for a prior that does not fit them.
        joint.redo.clear();
        joint.advice = {which, {DiagnosisCode::AdviceForce, {}, {}}};
    }
}

std::string SessionFitRequest::validate() const
{
    const auto outside = [](const char *what, double value, const char *unit,
                            const NumberRange &range) {
        return strformat("the %s %g%s must be a number ", what, value, unit) + range.describe();
    };
    if (!fit_ranges::caliperMm.contains(fit.caliperSigmaMm))
        return outside("caliper resolution", fit.caliperSigmaMm, " mm", fit_ranges::caliperMm);
    if (fit.requireUMg != 0.0 && !fit_ranges::requireUMg.contains(fit.requireUMg))
        return outside("precision target", fit.requireUMg, " mg", fit_ranges::requireUMg) +
               " (or 0: none)";
    if (!jointPriorDeg && !(fit.fixturePrecisionDeg < 0.0) &&
        !fit_ranges::fixturePrecisionDeg.contains(fit.fixturePrecisionDeg))
        return outside("fixture precision", fit.fixturePrecisionDeg, "°",
                       fit_ranges::fixturePrecisionDeg) +
               " (or below 0: estimated)";
    if (jointPriorDeg && !fit_ranges::jointPriorDeg.contains(*jointPriorDeg))
        return outside("fixture prior", *jointPriorDeg, "°", fit_ranges::jointPriorDeg);
    return {};
}

SessionFitOutcome runSessionFit(const SessionInfo &info, const SampleSeries &samples,
                                const std::string &manifest, const SessionFitRequest &request)
{
    if (const std::string problem = request.validate(); !problem.empty())
        throw InputError("the fit's options", problem);
    SessionFitOutcome out;
    out.warnings = checkTrialOverlaps(info, samples, manifest, request.allowOverlap);
    if (request.jointPriorDeg) {
        JointOptions jo;
        jo.fit = request.fit;
        jo.fixturePrecisionDeg = *request.jointPriorDeg;
        out.joint = fitJoint(info, samples, request.poses, jo);
        out.fit = out.joint->fit;
        comparePriorWithEstimate(out.fit, fitSession(info, samples, request.fit),
                                 *request.jointPriorDeg);
    } else {
        out.fit = fitSession(info, samples, request.fit);
    }
    out.temperature = fitTemperatureSpan(out.fit, samples);
    if (out.fit.determined) {
        out.uncertainty = expandedUncertainty(out.fit, samples);
        out.figures = datasheetFigures(out.fit.model, figuresCovariance(out.fit), info);
    }
    if (!out.fit.undetermined.empty())
        out.next = rankNextForSession(out.fit, info, samples);
    return out;
}

} // namespace accelcal
