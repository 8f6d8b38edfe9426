#pragma once
/// \file fit_coefficients.h
/// The coefficients file a slide + static fit exports (docs/formats.md), built in one place so that
/// `accelcal fit` and the GUI wizard write exactly the same file.

#include "adapters/formats/coefficients_json.h"
#include "core/calib/calibration_change.h"
#include "core/calib/datasheet_figures.h"
#include "core/calib/estimator.h"
#include "core/calib/expanded_uncertainty.h"
#include "core/calib/joint.h"
#include "core/usecase/session_fit.h"

#include <QJsonArray>

#include <array>
#include <optional>

namespace accelcal {

/// The `fit` object: method, trials, condition, rms_static_mps2, rms_displacement_mm and the
/// compatible extensions (variant, chi2, dof, sigma_scaled_by_chi2, fixture_precision_deg).
QJsonObject fitInfoJson(const FitResult &f);

/// Sets c.createdUtc to the current UTC time (ISO 8601) and c.software to this build's name.
void stampCoefficients(CoefficientsFile &c);

/// The whole file for a determined fit of `info`'s session, stamped with the current UTC time.
CoefficientsFile coefficientsFromFit(const FitResult &f, const SessionInfo &info);

/// The `fit` object of a joint fit: fitInfoJson's keys with method "joint", plus the stated
/// prior (fixture_prior_deg), the row counts, rms_norm_mps2, prior_dependence ("weak" /
/// "strong") and the prior_sensitivity table — new keys only, readers of v1 are unaffected.
QJsonObject jointFitInfoJson(const JointResult &j);

/// The whole file for a determined joint fit.
CoefficientsFile coefficientsFromJointFit(const JointResult &j, const SessionInfo &info);

/// The file to export from a session fit of `info`'s session (runSessionFit()), stamped now;
/// none when the fit is not determined. When the fit is not exportable its `forced` says why:
/// write it only when the user forces the export. What `accelcal fit -o` and the wizard's export
/// page write. Its `fit` object carries what a later comparison needs (`accelcal compare`):
/// `datasheet_figures` (datasheetFiguresJson()) and `expanded_uncertainty`
/// (expandedUncertaintyJson()), when the outcome has them.
std::optional<CoefficientsFile> coefficientsOf(const SessionFitOutcome &o, const SessionInfo &info);

/// The datasheet figures (core/calib/datasheet_figures.h) as the `datasheet_figures` object of
/// `accelcal fit --json`: per axis {"value", "sigma"[, "limit", "outside"]} for each figure, the
/// part and its flags; {"available": false, "problem": ...} when the model does not invert.
QJsonObject datasheetFiguresJson(const DatasheetFigures &d);

/// The datasheet_figures object of a coefficients file's `fit` object, read back: none when the
/// file has none (exported before it was kept there); valid = false with the problem when it
/// says {"available": false}. Each figure's value, sigma, limit and outside flag are read;
/// hasNominal and quadratic from whether nominal_scale and the nonlinearity are there (on every
/// axis or none); the part's limits and the gravity are not. Strict: throws InputError naming
/// `fileName` and the JSON path (e.g. "fit.datasheet_figures.axes[1].zero_g_offset_mg.sigma").
std::optional<DatasheetFigures> datasheetFiguresFromJson(const QJsonObject &fit,
                                                         const std::string &fileName);

/// expandedUncertaintyRecords() as JSON: one object per range ("1g", "session") and output axis,
/// units in the key names (m/s², mg = 1e-3 g of the session, variances in (m/s²)²); empty when
/// no expanded uncertainty can be stated. The `expanded_uncertainty` of `accelcal fit --json` and
/// of the file's `fit` object.
QJsonArray expandedUncertaintyJson(const ExpandedUncertainty &u);

/// The worst U at 1 g of a coefficients file's `fit` object: the largest worst_mg of the
/// expanded_uncertainty records whose range is "1g", with its coverage factor and axis. None when
/// the file has no such records (none stated, or a file from before they were kept). Strict:
/// throws InputError naming `fileName` and the JSON path of anything wrong.
std::optional<WorstUncertainty> worstUncertaintyFromJson(const QJsonObject &fit,
                                                         const std::string &fileName);

/// One output axis of the expanded uncertainty at 1 g (fit.expanded_uncertainty, range "1g"):
/// U worst over orientations (m/s²), its coverage factor k, and the noise σ of one raw sample
/// (m/s², not part of U).
struct StoredAxisUncertainty
{
    double worstMps2 = 0.0;
    double coverageFactor = 2.0;
    double sampleNoiseSigmaMps2 = 0.0;
};

/// The "1g" records of axes x, y, z (fixture frame) of a coefficients file's `fit` object; none
/// when the file does not have one for each axis. Strict as worstUncertaintyFromJson(), and the
/// records used must hold worst_mps2 and sample_noise_sigma_mps2.
std::optional<std::array<StoredAxisUncertainty, 3>>
axisUncertaintyAt1gFromJson(const QJsonObject &fit, const std::string &fileName);

/// {"white_noise_density": [..], "bias_instability": [..], "units": "raw units"}: recorded in
/// the `fit` object (key "noise_model") when the fit used one.
QJsonObject noiseModelJson(const NoiseModel &m);

/// The options a fit was made with that a user can set (`fit --model`, `--caliper-resolution`,
/// `--fixture-precision`, `--robust`), as the `fit` object records them (key "options"):
/// {"model": "auto", "caliper_resolution_mm": 0.02, "robust": false} plus
/// "fixture_precision_deg" when it was given rather than estimated. The noise model has its own
/// key (noise_model).
QJsonObject fitOptionsJson(const FitOptions &opt);

/// The FitOptions to refit a session with the way its coefficients were fitted: fit.options and
/// fit.noise_model of a coefficients file's `fit` object; the defaults for what a file made
/// before these keys existed does not say. Strict: throws InputError naming `fileName` and the
/// JSON path (e.g. "fit.options.caliper_resolution_mm") of anything wrong.
FitOptions fitOptionsFromJson(const QJsonObject &fit, const std::string &fileName);

} // namespace accelcal
