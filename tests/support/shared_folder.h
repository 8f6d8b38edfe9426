#pragma once
// Inputs several cases read (a simulated campaign), made once for the whole test run: ctest runs
// each case in a process of its own, two at a time, and making them again in every process
// would cost more than the cases.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace accelcal::test {

/// ACCELCAL_TEST_TMP/NAME as `make(folder)` filled it (true: made; false: failed, having said
/// why). A complete folder made after the accelcal executable and this test executable were
/// built is used as it is; otherwise it is emptied and made again. Under a lock, so a case
/// running beside waits rather than reading it half made; after a failed make the next case
/// tries again. The cases only read it (copy it to modify).
inline std::string sharedFolder(const std::string &name,
                                const std::function<bool(const std::string &)> &make)
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(ACCELCAL_TEST_TMP) / name;
    const fs::path complete = dir / ".complete";
    fs::create_directories(ACCELCAL_TEST_TMP);
    const std::string lockPath = dir.string() + ".lock";
    const int lock = ::open(lockPath.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    EXPECT_GE(lock, 0) << lockPath << ": cannot open the lock";
    if (lock >= 0)
        ::flock(lock, LOCK_EX);
    std::error_code none;
    const fs::file_time_type made = fs::last_write_time(complete, none);
    const bool current = !none && made >= fs::last_write_time(ACCELCAL_EXE) &&
                         made >= fs::last_write_time("/proc/self/exe");
    if (!current) {
        fs::remove_all(dir);
        fs::create_directories(dir);
        if (make(dir.string()))
            std::ofstream(complete) << "made for " << name << "\n";
    }
    if (lock >= 0)
        ::close(lock); // releases the lock
    return dir.string();
}

} // namespace accelcal::test
