#pragma once
/// \file sensor_presets.h
/// The simulator's parts (`accelcal simulate --sensor NAME`, the GUI's simulated source): every
/// part of the catalogue (core/parts/parts.h, which cites each figure) as TruthOptions, and
/// "ideal", a noise-free linear part for tests of the algebra. Per-sample noise is given at
/// `rateHz`; white noise scales with √(rate / datasheet rate) when the part's low-pass filter
/// follows the data rate.

#include "core/parts/parts.h"
#include "core/sim/virtual_sensor.h"

#include <optional>

#include <string>
#include <vector>

namespace accelcal::sim {

struct SensorPreset
{
    std::string name;        ///< "mpu6050", ...
    std::string description; ///< one line, for --help and the GUI
    TruthOptions truth;      ///< at the preset's datasheet rate
    double datasheetRateHz = 100.0;
};

/// Every preset, the default (mpu6050) first.
const std::vector<SensorPreset> &sensorPresets();
/// The preset called `name`; false if there is none.
bool sensorPreset(const std::string &name, SensorPreset &out);
/// The preset's truth options for sampling at `rateHz` (noise scaled with √(rate/datasheet rate),
/// never below the datasheet figure: slower output is filtered no further than the datasheet's).
TruthOptions presetTruth(const SensorPreset &p, double rateHz);
/// "mpu6050|adxl345|..."
std::string sensorPresetNames();

} // namespace accelcal::sim
