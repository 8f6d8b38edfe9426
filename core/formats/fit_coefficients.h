#pragma once
/// \file fit_coefficients.h
/// The coefficients file a slide + static fit exports (DESIGN §5), built in one place so that
/// `accelcal fit` and the GUI wizard write exactly the same file.

#include "core/calib/estimator.h"
#include "core/formats/coefficients_json.h"

namespace accelcal {

/// The `fit` object: method, trials, condition, rms_static_mps2, rms_displacement_mm and the
/// compatible extensions (variant, chi2, dof, sigma_scaled_by_chi2, fixture_precision_deg).
QJsonObject fitInfoJson(const FitResult &f);

/// The whole file for a determined fit of `info`'s session, stamped with the current UTC time.
CoefficientsFile coefficientsFromFit(const FitResult &f, const SessionInfo &info);

} // namespace accelcal
