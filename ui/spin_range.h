#pragma once
/// \file spin_range.h
/// A spin box takes the range its option has on the command line (core/base/number_range.h): an
/// open end is stepped in by one unit of the last decimal the box shows, so the box offers
/// exactly the values the verb accepts. Set the box's decimals first.

#include "core/base/number_range.h"

class QDoubleSpinBox;
class QSpinBox;

namespace accelcal::ui {

void setSpinRange(QDoubleSpinBox *spin, const NumberRange &range);
void setSpinRange(QSpinBox *spin, const WholeRange &range);

} // namespace accelcal::ui
