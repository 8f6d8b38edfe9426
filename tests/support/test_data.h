#pragma once
// The real recordings the tests read (tests/data/README.md). They are kept compressed in the
// repository and unpacked into the build tree when CMake configures (tests/CMakeLists.txt).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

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

/// The numeric rows of a comma-separated text (comment lines starting with '#' and header lines
/// starting with a letter skipped).
inline std::vector<std::vector<double>> numericCsvRows(const std::string &text)
{
    std::vector<std::vector<double>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0])))
            continue;
        std::vector<double> v;
        std::stringstream ss(line);
        std::string f;
        while (std::getline(ss, f, ','))
            v.push_back(std::stod(f));
        rows.push_back(v);
    }
    return rows;
}

/// RMS difference, m/s², between `calibrated` (specific force per sample, m/s², from the first
/// sample of imucal's example session on) and imucal's own calibrated output of its first 50
/// samples (expected.csv: acc_x, acc_y, acc_z in columns 4 to 6); `compared` gets the number of
/// values compared (150 when `calibrated` has at least 50 samples).
inline double imucalExpectedRms(const std::vector<std::array<double, 3>> &calibrated,
                                const std::string &expectedText, int &compared)
{
    const std::vector<std::vector<double>> want = numericCsvRows(expectedText);
    double sum = 0.0;
    compared = 0;
    for (std::size_t i = 0; i < want.size() && i < calibrated.size(); ++i) {
        if (want[i].size() != 7)
            return std::numeric_limits<double>::infinity(); // not imucal's expected.csv
        for (std::size_t k = 0; k < 3; ++k) {
            const double d = calibrated[i][k] - want[i][4 + k];
            sum += d * d;
            ++compared;
        }
    }
    return compared > 0 ? std::sqrt(sum / compared) : std::numeric_limits<double>::infinity();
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
