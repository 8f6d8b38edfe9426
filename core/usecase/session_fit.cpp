#include "core/usecase/session_fit.h"

#include "core/formats/fit_coefficients.h"
#include "core/formats/trial_overlap.h"

namespace accelcal {

std::vector<RankedPlacement> rankNextForSession(const FitResult &fit, const LoadedSession &session)
{
    return rankNextPlacements(fit, candidatePlacements(), session.info.gravity,
                              meanSampleRateHz(session.samples));
}

SessionFitOutcome runSessionFit(const LoadedSession &session, const std::string &manifest,
                                const SessionFitRequest &request)
{
    SessionFitOutcome out;
    out.warnings =
        checkTrialOverlaps(session.info, session.samples, manifest, request.allowOverlap);
    if (request.jointPriorDeg) {
        JointOptions jo;
        jo.fit = request.fit;
        jo.fixturePrecisionDeg = *request.jointPriorDeg;
        out.joint = fitJoint(session.info, session.samples, request.poses, jo);
        out.fit = out.joint->fit;
    } else {
        out.fit = fitSession(session.info, session.samples, request.fit);
    }
    out.temperature = fitTemperatureSpan(out.fit, session.samples);
    if (out.fit.determined) {
        out.coefficients = out.joint ? coefficientsFromJointFit(*out.joint, session.info)
                                     : coefficientsFromFit(out.fit, session.info);
        if (!out.fit.exportable())
            out.coefficients->forced = QString::fromStdString(out.fit.whyNotExportable());
        out.coefficients->temperature = out.temperature;
        out.coefficients->temperatureRecorded = true;
    }
    if (!out.fit.undetermined.empty())
        out.next = rankNextForSession(out.fit, session);
    return out;
}

} // namespace accelcal
