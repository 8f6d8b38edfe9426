#pragma once
/// \file thermal.h
/// Temperature and the calibration (docs/physics.md §8, "Temperature"):
///  - the temperature span a fit was made over (the rests it used), which says where the
///    calibration is valid;
///  - the thermal model, drift of the calibrated output as polynomials in ΔT = T − T_ref,
///        f_ref(E, T) = (1 + s(ΔT)) ⊙ f + d(ΔT),  d(ΔT) = Σₖ dₖ ΔTᵏ,  s(ΔT) = Σₖ sₖ ΔTᵏ,
///    (k = 1 … order, so d = s = 0 at T_ref where the base calibration holds; f_ref = Θ·φ(E) is
///    the base calibration's output, m/s², fixture frame) and its compensation, clamped to the
///    range fitted over as PX4 does:
///        f = (f_ref − d(ΔT_c)) ⊘ (1 + s(ΔT_c)),  ΔT_c = clamp(T, T_min, T_max) − T_ref;
///  - its fit from a soak recording (the sensor still in one or a few poses while its
///    temperature changes), by weighted least squares on block means, with the order chosen by
///    cross-validation and refused when the swing cannot determine it.

#include "core/base/diagnosis.h"
#include "core/calib/estimator.h"
#include "core/calib/static_intervals.h"
#include "core/io/samples.h"
#include "core/model/sensor_model.h"
#include "core/model/thermal_model.h"

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace accelcal {

/// The temperature of the rests a fit used (°C): min, max and mean of each used trial's rest
/// means (both rests of a slide, the whole window of a static trial). None when the samples have
/// no temperature ("temperature not recorded") or no trial was used.
std::optional<TemperatureSpan> fitTemperatureSpan(const FitResult &fit,
                                                  const SampleSeries &samples);

/// The mean temperatures (°C) of a trial's rests: both rests of a slide, the whole window of a
/// static trial; empty when the samples have no temperature there.
std::vector<double> restTemperatures(const TrialFit &trial, const SampleSeries &samples);
/// A trial's temperature (°C): the mean of restTemperatures(); NaN when there is none.
double trialTemperature(const TrialFit &trial, const SampleSeries &samples);

/// The same for static poses: min, max and mean of the intervals' mean temperatures (none when
/// the recording has no temperature).
std::optional<TemperatureSpan> intervalsTemperatureSpan(const std::vector<StaticInterval> &poses);

/// "temperature 24.9–25.3 °C (mean 25.1 °C) over the rests used" or "temperature not recorded".
std::string temperatureSpanText(const std::optional<TemperatureSpan> &span,
                                const std::string &over = "the rests used");

/// The widest operating range among the supported parts' datasheets, °C (ADXL355: −40…125;
/// MPU-6050, ADXL345, LIS3DH: −40…85). A soak outside it is refused.
constexpr double kSoakOperatingMinC = -40.0;
constexpr double kSoakOperatingMaxC = 125.0;

/// How far (°C) outside the span an uncompensated calibration is still taken as valid by the
/// warnings of apply, the live view and the C header: the MPU-6050's zero-g change reaches
/// ~2.7 mg in 5 °C (docs/physics.md §9), twice what a good slide fit states.
constexpr double kTemperatureMarginC = 5.0;

/// Watches the temperature of samples against the range a calibration holds over (apply, the
/// live view): counts those outside it by more than a margin, and those without a temperature.
class TemperatureRangeCheck
{
public:
    /// `range`: the calibration's (none: unknown, nothing is counted outside); margin in °C.
    TemperatureRangeCheck(std::optional<TemperatureSpan> range, double marginC)
        : m_range(range), m_margin(marginC)
    {
    }
    /// One sample at device time t (s) and temperature c (°C, NaN: none). True if outside.
    bool add(double t, double c);
    std::size_t outside() const { return m_outside; }
    std::size_t missing() const { return m_missing; }
    std::size_t seen() const { return m_seen; }
    /// "1200 of 5000 samples (t 10.0–22.0 s) were at 40.1–45.0 °C, outside the 24.0–26.0 °C the
    /// calibration holds over by more than 5 °C; ..." or empty when none was.
    std::string warning(bool compensated) const;

private:
    std::optional<TemperatureSpan> m_range;
    double m_margin;
    std::size_t m_outside = 0, m_missing = 0, m_seen = 0;
    double m_tFirst = 0.0, m_tLast = 0.0, m_cMin = 0.0, m_cMax = 0.0;
};

struct ThermalFitOptions
{
    int order = 0;            ///< 1…3; 0: chosen by cross-validation among what the swing allows
    bool sensitivity = false; ///< also fit sₖ (needs poses that load each axis differently)
    double refC = std::numeric_limits<double>::quiet_NaN(); ///< NaN: the soak's mean temperature
    double blockSeconds = 10.0;       ///< averaging block within a still stretch, s
    double minSwingPerOrderC = 5.0;   ///< order p needs a swing of at least p × this, °C
    double initialRestSeconds = 20.0; ///< still time at the start (static detection), s
};

struct ThermalFitOutcome
{
    bool ok = false;
    /// When !ok: why, and what to do (the thermal.* codes of core/base/diagnosis.h); empty
    /// (DiagnosisCode::None) otherwise.
    Diagnosis refusal;
    ThermalModel model;
    std::vector<double> cvRms; ///< per order tried (1, 2, …): cross-validated RMS, m/s²
    int poses = 0;             ///< still stretches used
    std::size_t blocks = 0;    ///< block means fitted
    double swingC = 0.0;       ///< max − min of the block temperatures, °C
    double chi2PerDof = 0.0;   ///< of the chosen fit; σ are scaled by √ of it when above 1
    /// Per axis over the soak's blocks, m/s²: RMS of the drift removed (d̂ and ŝ at each block,
    /// the error an uncompensated calibration makes there) and of what is left after it.
    Vec3 driftRms = Vec3::Zero();
    Vec3 residualRms = Vec3::Zero();
    /// Per block mean, for charts: its temperature (°C), what the output drifted from its pose's
    /// level at T_ref, and what the model says it drifts (both m/s², fixture frame).
    struct Point
    {
        double tempC = 0.0;
        Vec3 drift = Vec3::Zero();
        Vec3 fitted = Vec3::Zero();
    };
    std::vector<Point> points;
    std::vector<Diagnosis> notes; ///< the orders tried, stretches left out (thermal.note_*)
};

/// Fits the thermal model of docs/physics.md §8 to `soak` (raw units with temperatures) through
/// the base calibration `base`. Never throws; refusals are in the outcome.
ThermalFitOutcome fitThermal(const SensorModel &base, const SampleSeries &soak,
                             const ThermalFitOptions &options);

} // namespace accelcal
