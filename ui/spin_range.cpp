#include "ui/spin_range.h"

#include <QDoubleSpinBox>
#include <QSpinBox>

#include <cmath>

namespace accelcal::ui {

void setSpinRange(QDoubleSpinBox *spin, const NumberRange &range)
{
    const double unit = std::pow(10.0, -spin->decimals());
    spin->setRange(range.loOpen ? range.lo + unit : range.lo,
                   range.hiOpen ? range.hi - unit : range.hi);
}

void setSpinRange(QSpinBox *spin, const WholeRange &range)
{
    spin->setRange(static_cast<int>(range.lo), static_cast<int>(range.hi));
}

} // namespace accelcal::ui
