#include "core/calib/calibration_change.h"

#include "core/base/strformat.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace accelcal {

namespace {

/// Decimals that show `sigma` to two significant digits (3 when it is 0 or not finite).
int decimalsFor(double sigma)
{
    if (!(sigma > 0.0) || !std::isfinite(sigma))
        return 3;
    return std::clamp(1 - static_cast<int>(std::floor(std::log10(sigma))), 0, 9);
}

std::string zText(double z)
{
    if (!std::isfinite(z))
        return "σ = 0";
    return z < 10.0 ? strformat("%.2gσ", z) : strformat("%.0fσ", z);
}

} // namespace

ChangeVerdict verdictFor(double z)
{
    if (z >= 3.0)
        return ChangeVerdict::Changed;
    if (z >= 2.0)
        return ChangeVerdict::PossiblyChanged;
    return ChangeVerdict::NotSignificant;
}

std::string describe(ChangeVerdict v)
{
    switch (v) {
    case ChangeVerdict::NotSignificant:
        return "not significant";
    case ChangeVerdict::PossiblyChanged:
        return "possibly changed";
    case ChangeVerdict::Changed:
        break;
    }
    return "the part has changed";
}

std::string verdictKey(ChangeVerdict v)
{
    switch (v) {
    case ChangeVerdict::NotSignificant:
        return "not_significant";
    case ChangeVerdict::PossiblyChanged:
        return "possibly_changed";
    case ChangeVerdict::Changed:
        break;
    }
    return "changed";
}

FigureChange figureChange(const std::string &figure, const std::string &key,
                          const std::string &axis, const std::string &unit, const Figure &a,
                          const Figure &b)
{
    FigureChange c;
    c.figure = figure;
    c.key = key;
    c.axis = axis;
    c.unit = unit;
    c.a = a;
    c.b = b;
    c.delta = b.value - a.value;
    c.sigma = std::hypot(a.sigma, b.sigma);
    if (c.sigma > 0.0)
        c.z = std::abs(c.delta) / c.sigma;
    else
        c.z = c.delta == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    c.verdict = verdictFor(c.z);
    return c;
}

int CalibrationChange::count(ChangeVerdict v) const
{
    return static_cast<int>(std::count_if(figures.begin(), figures.end(),
                                          [v](const FigureChange &f) { return f.verdict == v; }));
}

std::string whyNotComparable(const CalibrationRecord &a, const CalibrationRecord &b)
{
    if (a.sensorId != b.sensorId)
        return strformat("%s is of sensor '%s' and %s of sensor '%s': only calibrations of one "
                         "sensor are compared",
                         a.name.c_str(), a.sensorId.c_str(), b.name.c_str(), b.sensorId.c_str());
    if (a.units != b.units)
        return strformat("%s is in raw units '%s' and %s in '%s': the figures of different "
                         "units cannot be compared",
                         a.name.c_str(), a.units.c_str(), b.name.c_str(), b.units.c_str());
    for (const CalibrationRecord *r : {&a, &b}) {
        if (!r->figures)
            return r->name +
                   " has no datasheet figures (it was exported before they were kept in the "
                   "file): re-export it with this version's fit";
        if (!r->figures->valid)
            return r->name +
                   "'s datasheet figures are not available: " + r->figures->problem.english();
    }
    const DatasheetFigures &fa = *a.figures, &fb = *b.figures;
    if (fa.hasNominal != fb.hasNominal) {
        const CalibrationRecord &with = fa.hasNominal ? a : b, &without = fa.hasNominal ? b : a;
        return strformat("%s has a nominal scale of %g LSB/g and %s none: the sensitivity "
                         "deviations cannot be compared",
                         with.name.c_str(), with.figures->nominalScale, without.name.c_str());
    }
    if (fa.hasNominal &&
        std::abs(fa.nominalScale - fb.nominalScale) > 1e-9 * std::abs(fa.nominalScale))
        return strformat("%s has a nominal scale of %g LSB/g and %s of %g LSB/g: another range "
                         "of the part, whose figures cannot be compared",
                         a.name.c_str(), fa.nominalScale, b.name.c_str(), fb.nominalScale);
    return {};
}

CalibrationChange compareCalibrations(const CalibrationRecord &a, const CalibrationRecord &b)
{
    if (const std::string why = whyNotComparable(a, b); !why.empty())
        throw std::logic_error("compareCalibrations: " + why);
    const DatasheetFigures &fa = *a.figures, &fb = *b.figures;
    CalibrationChange c;
    c.nonlinearityCompared = fa.quadratic && fb.quadratic;
    c.worstA = a.worstU;
    c.worstB = b.worstU;
    for (std::size_t i = 0; i < 3; ++i) {
        const AxisFigures &xa = fa.axis[i], &xb = fb.axis[i];
        const std::string axis = kAxisName[i];
        c.figures.push_back(figureChange("sensitivity", "sensitivity_lsb_per_g", axis, "LSB/g",
                                         xa.sensitivity, xb.sensitivity));
        if (fa.hasNominal)
            c.figures.push_back(figureChange("sensitivity deviation", "sensitivity_deviation_pct",
                                             axis, "%", xa.deviationPct, xb.deviationPct));
        c.figures.push_back(
            figureChange("zero-g", "zero_g_offset_mg", axis, "mg", xa.offsetMg, xb.offsetMg));
        for (std::size_t k = 0; k < 2; ++k)
            c.figures.push_back(
                figureChange("cross-axis", "cross_axis_pct",
                             axis + "→" + kAxisName[static_cast<std::size_t>(xa.crossTo[k])], "%",
                             xa.crossPct[k], xb.crossPct[k]));
        if (c.nonlinearityCompared)
            c.figures.push_back(figureChange("nonlinearity", "nonlinearity_ug_per_g2", axis,
                                             "µg/g²", xa.nonlinearityUgPerG2,
                                             xb.nonlinearityUgPerG2));
    }
    return c;
}

std::string formatChange(const FigureChange &c)
{
    const int d = decimalsFor(c.sigma);
    return strformat("%s %s moved %+.*f ± %.*f %s (%s): %s", c.figure.c_str(), c.axis.c_str(), d,
                     c.delta, d, c.sigma, c.unit.c_str(), zText(c.z).c_str(),
                     describe(c.verdict).c_str());
}

std::string formatWorstUChange(const CalibrationChange &c, const std::string &nameA,
                               const std::string &nameB)
{
    if (!c.worstA || !c.worstB)
        return strformat("U worst at 1 g: not compared (%s states no expanded uncertainty)",
                         !c.worstA ? nameA.c_str() : nameB.c_str());
    const WorstUncertainty &a = *c.worstA, &b = *c.worstB;
    const std::string k = a.coverageFactor == b.coverageFactor
                              ? strformat("k=%.3g", a.coverageFactor)
                              : strformat("k=%.3g then %.3g", a.coverageFactor, b.coverageFactor);
    return strformat("U(%s) worst at 1 g: %.2f mg (%s) → %.2f mg (%s), %+.2f mg", k.c_str(), a.mg,
                     a.axis.c_str(), b.mg, b.axis.c_str(), b.mg - a.mg);
}

std::string formatCalibrationChange(const CalibrationChange &c, const CalibrationRecord &a,
                                    const CalibrationRecord &b)
{
    std::string t = strformat("change from %s to %s (B − A ± the 1σ of the change, "
                              "√(σ_A² + σ_B²) from the files' 1σ; z = |B − A| / σ: below 2σ not "
                              "significant, 2–3σ possibly changed, 3σ or more the part has "
                              "changed):\n",
                              a.name.c_str(), b.name.c_str());
    for (const CalibrationRecord *r : {&a, &b})
        if (r->forced)
            t += strformat("  note: %s was exported with --force: NOT A VALID CALIBRATION; its "
                           "figures are compared all the same\n",
                           r->name.c_str());
    for (const FigureChange &f : c.figures)
        t += "  " + formatChange(f) + "\n";
    if (!c.nonlinearityCompared)
        t += "  nonlinearity: not compared (not both models quadratic)\n";
    t += "  " + formatWorstUChange(c, a.name, b.name) + "\n";
    t += strformat("  %zu figures: %d not significant, %d possibly changed, %d changed\n",
                   c.figures.size(), c.count(ChangeVerdict::NotSignificant),
                   c.count(ChangeVerdict::PossiblyChanged), c.count(ChangeVerdict::Changed));
    return t;
}

} // namespace accelcal
