#pragma once
/// \file calibration_change.h
/// How one calibration of a sensor differs from an earlier one (`accelcal compare`, `accelcal
/// history`): for every datasheet figure both calibrations state (core/calib/datasheet_figures.h)
/// the change Δ = B − A, its 1σ σ = √(σ_A² + σ_B²) from the two calibrations' own 1σ (taken as
/// independent: two sessions share no data), z = |Δ| / σ and a verdict in words. The figures per
/// sensor axis: sensitivity (LSB/g), its deviation from the nominal scale (%), zero-g offset (mg),
/// cross-axis sensitivity to each other axis (%) and, when both models are quadratic, the
/// nonlinearity (µg/g²). Also the change of the worst expanded uncertainty U at 1 g (mg), which
/// has no σ of its own. Plain C++: the files are read at the edge (adapters/formats).

#include "core/calib/datasheet_figures.h"

#include <optional>
#include <string>
#include <vector>

namespace accelcal {

/// What a change of z standard deviations says about the part.
enum class ChangeVerdict {
    NotSignificant,  ///< z < 2: within what the two calibrations' uncertainties explain
    PossiblyChanged, ///< 2 ≤ z < 3
    Changed,         ///< z ≥ 3: the part has changed
};

/// z < 2: NotSignificant; 2 ≤ z < 3: PossiblyChanged; z ≥ 3 (or +inf: a change with σ = 0):
/// Changed.
ChangeVerdict verdictFor(double z);
/// "not significant", "possibly changed", "the part has changed".
std::string describe(ChangeVerdict v);
/// "not_significant", "possibly_changed", "changed" (for files).
std::string verdictKey(ChangeVerdict v);

/// One figure of one axis in both calibrations.
struct FigureChange
{
    std::string figure; ///< "sensitivity", "sensitivity deviation", "zero-g", "cross-axis", ...
    std::string key;    ///< the figure's key in datasheet_figures: "sensitivity_lsb_per_g", ...
    std::string axis;   ///< sensor axis "x", "y", "z"; for cross-axis "x→y" (x towards y)
    std::string unit;   ///< "LSB/g", "%", "mg", "µg/g²"
    Figure a, b;        ///< the figure (value ± 1σ) in A and in B
    double delta = 0.0; ///< b.value − a.value, in `unit`
    double sigma = 0.0; ///< √(σ_A² + σ_B²), in `unit`
    /// |delta| / sigma; 0 when both are 0, +inf when only sigma is 0.
    double z = 0.0;
    ChangeVerdict verdict = ChangeVerdict::NotSignificant;
};

/// The change of one figure from `a` to `b`.
FigureChange figureChange(const std::string &figure, const std::string &key,
                          const std::string &axis, const std::string &unit, const Figure &a,
                          const Figure &b);

/// The worst expanded uncertainty at 1 g of a calibration (over the output axes and the
/// orientations, ExpandedUncertaintyRecord::worstMg), mg, with its coverage factor k.
struct WorstUncertainty
{
    double mg = 0.0;
    double coverageFactor = 2.0;
    std::string axis; ///< the output axis where it is worst
};

/// What a comparison needs of one calibration file.
struct CalibrationRecord
{
    std::string name; ///< for messages: the file name
    std::string sensorId;
    std::string units;
    bool forced = false; ///< exported with --force: not a valid calibration
    /// None: a file made before the figures were kept in it.
    std::optional<DatasheetFigures> figures;
    std::optional<WorstUncertainty> worstU; ///< none when the file states no U
};

/// Why `a` and `b` cannot be compared, in one sentence naming both files and what differs:
/// another sensor id, other raw units, another nominal scale (or only one with one), a file
/// without datasheet figures ("re-export it with this version's fit") or whose figures are not
/// available. Empty when they can be.
std::string whyNotComparable(const CalibrationRecord &a, const CalibrationRecord &b);

struct CalibrationChange
{
    /// Per axis x, y, z: sensitivity, deviation (when both have a nominal scale), zero-g offset,
    /// the two cross-axis figures, the nonlinearity (when both are quadratic).
    std::vector<FigureChange> figures;
    bool nonlinearityCompared = false;              ///< false: not both models quadratic
    std::optional<WorstUncertainty> worstA, worstB; ///< U at 1 g, when the file states it
    /// The counts of figures by verdict.
    int count(ChangeVerdict v) const;
};

/// The change from `a` to `b`; whyNotComparable(a, b) must be empty (throws std::logic_error
/// otherwise).
CalibrationChange compareCalibrations(const CalibrationRecord &a, const CalibrationRecord &b);

/// "zero-g x moved +3.1 ± 1.7 mg (1.8σ): not significant": the change with σ to two significant
/// digits and the change to the same decimal place, z to two significant digits.
std::string formatChange(const FigureChange &c);

/// "U(k=2) worst at 1 g: 3.10 → 2.80 mg (-0.30 mg)", or a sentence saying which file states
/// no U.
std::string formatWorstUChange(const CalibrationChange &c, const std::string &nameA,
                               const std::string &nameB);

/// The whole comparison as text: a header line saying what ± and σ mean, one line per figure,
/// the worst U, a line counting the verdicts; forced files marked.
std::string formatCalibrationChange(const CalibrationChange &c, const CalibrationRecord &a,
                                    const CalibrationRecord &b);

} // namespace accelcal
