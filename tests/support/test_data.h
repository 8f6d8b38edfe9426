#pragma once
// The real recordings the tests read (tests/data/README.md). They are kept compressed in the
// repository and unpacked into the build tree when CMake configures (tests/CMakeLists.txt).

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace accelcal::test {

/// The Xsens IMU recording of imu_tk's test data (tests/data/xsens/README.md): whitespace
/// `t ax ay az`, raw counts, 51 175 samples; local gravity 9.81744 m/s².
inline const char *xsensFile()
{
    return ACCELCAL_TEST_DATA_DIR "/xsens/xsens_acc.txt";
}

/// imucal's Ferraris example (tests/data/imucal/README.md): a session of six static trials in
/// m/s² at 102.4 Hz, and imucal's own calibrated output of its first 50 samples.
inline std::string imucalDir()
{
    return ACCELCAL_TEST_DATA_DIR "/imucal";
}

/// Success when `path` can be opened for reading; otherwise a failure that names the file and
/// where it comes from. Use as ASSERT_TRUE(test::dataFileReadable(path)).
inline ::testing::AssertionResult dataFileReadable(const std::string &path)
{
    if (std::ifstream(path).good())
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "missing test data file " << path
           << ": it is unpacked from tests/data/ (e.g. tests/data/xsens/xsens_acc.tar.xz) when "
              "CMake configures; check that the archive is in the checkout and re-run cmake";
}

} // namespace accelcal::test
