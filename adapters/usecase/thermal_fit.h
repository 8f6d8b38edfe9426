#pragma once
/// \file thermal_fit.h
/// The thermal fit as `accelcal thermal-fit` runs it (docs/physics.md §8): the soak through the
/// base calibration, the drift polynomials, and the coefficients file with its `thermal` object.
/// Units: temperatures °C, offsets m/s² (fixture frame), sensitivity relative.

#include "adapters/formats/coefficients_json.h"
#include "core/calib/thermal.h"

#include <optional>
#include <string>
#include <vector>

namespace accelcal {

struct ThermalFitRun
{
    ThermalFitOutcome outcome;
    /// The base file with the thermal model added, when the fit succeeded.
    std::optional<CoefficientsFile> coefficients;
    std::vector<Diagnosis> notes; ///< where T_ref came from (thermal.note_reference_*)
};

/// Fits `soak` (raw samples with temperatures) through `base`. T_ref is options.refC when set,
/// else the mean temperature of the base fit's rests (the calibration holds there), else the
/// soak's mean (with a note).
ThermalFitRun runThermalFit(const CoefficientsFile &base, const SampleSeries &soak,
                            ThermalFitOptions options);

/// One coefficient of the thermal model in datasheet units, with its 1σ.
struct ThermalTerm
{
    double value = 0.0, sigma = 0.0;
    const char *unit = ""; ///< "mg/°C", "mg/°C²", ... (offset), "ppm/°C", ... (sensitivity)
};
/// Per fixture axis, the offset drift's terms (mg/°C^k, with `gravity` m/s² per g) and the
/// sensitivity drift's (ppm/°C^k; none without a sensitivity model), order 1 first. The CLI's
/// lines (describeThermalModel) and the thermal page word the same terms.
struct ThermalAxisTerms
{
    std::vector<ThermalTerm> offset, sensitivity;
};
std::vector<ThermalAxisTerms> thermalModelTerms(const ThermalModel &m, double gravity);

/// The fitted model in words and datasheet units: order, reference, range, per axis the offset
/// drift (mg/°C, mg/°C², ...) and the sensitivity drift (ppm/°C, ...) with ±1σ.
std::vector<std::string> describeThermalModel(const ThermalModel &m, double gravity);

} // namespace accelcal
