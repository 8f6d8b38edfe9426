#include "core/base/number_range.h"

#include "core/base/strformat.h"

#include <cmath>

namespace accelcal {

bool NumberRange::contains(double v) const
{
    if (!std::isfinite(v))
        return false;
    const bool aboveLo = loOpen ? v > lo : v >= lo;
    const bool belowHi = hiOpen ? v < hi : v <= hi;
    return aboveLo && belowHi;
}

std::string NumberRange::describe() const
{
    const std::string from = strformat(loOpen ? "above %g and" : "from %g to", lo);
    const std::string to = strformat(hiOpen ? "below %g" : (loOpen ? "at most %g" : "%g"), hi);
    return from + " " + to;
}

std::string WholeRange::describe() const
{
    return strformat("from %lld to %lld", lo, hi);
}

} // namespace accelcal
