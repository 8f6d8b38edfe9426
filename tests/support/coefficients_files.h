#pragma once
// Coefficients files for CLI tests of what the verbs do with them.

#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/json_util.h"

#include <gtest/gtest.h>

#include <string>

namespace accelcal::test {

/// A well-formed linear coefficients file whose scale (1e305 per raw unit) overflows any real
/// sensor's output to inf. Returns `path`.
inline std::string writeOverflowingCoefficients(const std::string &path)
{
    CoefficientsFile c;
    c.sensorId = QStringLiteral("test");
    c.units = QStringLiteral("counts");
    c.model = SensorModel::fromBlocks(ModelKind::Linear, Mat3::Identity() * 1e305, Mat3::Zero(),
                                      Mat3::Zero(), Vec3::Zero());
    // Written as JSON directly: writeCoefficientsFile refuses what every reader refuses.
    QString error;
    EXPECT_TRUE(json::writeObjectFile(QString::fromStdString(path), toJson(c), error))
        << error.toStdString();
    return path;
}

} // namespace accelcal::test
