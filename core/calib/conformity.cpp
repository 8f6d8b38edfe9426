// The statement of conformity with the datasheet (docs/physics.md §6, "Conformity").
#include "core/calib/conformity.h"

#include <algorithm>
#include <cmath>

namespace accelcal {

Conformity decideConformity(double value, double expandedU, double limit)
{
    if (!std::isfinite(value) || !std::isfinite(expandedU) || expandedU < 0.0)
        return Conformity::Indeterminate;
    const double v = std::abs(value);
    if (v + expandedU <= limit)
        return Conformity::Conforms;
    if (v - expandedU > limit)
        return Conformity::DoesNotConform;
    return Conformity::Indeterminate;
}

Conformity worst(Conformity a, Conformity b)
{
    return std::max(a, b);
}

int ConformityStatement::count(Conformity c) const
{
    return static_cast<int>(std::count_if(
        figures.begin(), figures.end(), [c](const FigureConformity &f) { return f.verdict == c; }));
}

ConformityStatement conformityStatement(const DatasheetFigures &d, double coverageFactor,
                                        bool withUncertainty)
{
    ConformityStatement s;
    s.coverageFactor = coverageFactor;
    if (!d.valid) {
        s.why = "the datasheet figures are not available: " + d.problem.english();
        return s;
    }
    if (!d.limits) {
        s.why = "the session names no known part (sensor.part), so there are no datasheet limits";
        return s;
    }
    if (!withUncertainty) {
        s.why = "the uncertainties of the figures are not known";
        return s;
    }
    auto judge = [&](const char *key, int axis, int crossTo, const Figure &f) {
        if (!(f.limit > 0.0))
            return;
        FigureConformity c;
        c.key = key;
        c.axis = axis;
        c.crossTo = crossTo;
        c.value = f.value;
        c.expandedU = coverageFactor * f.sigma;
        c.limit = f.limit;
        c.verdict = decideConformity(c.value, c.expandedU, c.limit);
        s.overall = worst(s.overall, c.verdict);
        s.figures.push_back(c);
    };
    for (int i = 0; i < 3; ++i) {
        const AxisFigures &a = d.axis[static_cast<std::size_t>(i)];
        if (d.hasNominal)
            judge("sensitivity_deviation_pct", i, -1, a.deviationPct);
        judge("zero_g_offset_mg", i, -1, a.offsetMg);
        for (std::size_t k = 0; k < 2; ++k)
            judge("cross_axis_pct", i, a.crossTo[k], a.crossPct[k]);
        if (d.quadratic)
            judge("nonlinearity_ug_per_g2", i, -1, a.nonlinearityUgPerG2);
    }
    if (s.figures.empty()) {
        s.why = "no figure has a datasheet limit";
        return s;
    }
    s.stated = true;
    return s;
}

} // namespace accelcal
