// Every reader of every verb on input that never ends or never has a line end: /dev/zero,
// /dev/urandom, a 2 GB sparse file, a valid file followed by zeros, an endless line. Each must
// answer with exit 2 and a message naming the file, in bounded memory. The peak memory of the
// children is measured (getrusage) and must stay under 100 MB; the time of each is printed, as
// a benchmark, and bounded only by `timeout` so that a regression fails instead of hanging.
#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include <sys/resource.h>
#include <unistd.h>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_bounded_input {

using namespace accelcal::test;
namespace fs = std::filesystem;

// The sanitizer pass (gcc says so with __SANITIZE_ADDRESS__, clang with __has_feature): ASan's
// shadow memory and its quarantine of freed blocks count in RSS too.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ACCELCAL_TEST_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(ACCELCAL_TEST_UNDER_ASAN)
constexpr long kMaxRssKb = 400 * 1024;
#else
constexpr long kMaxRssKb = 100 * 1024;
#endif

struct Fixture
{
    std::string dir;
    Fixture()
    {
        dir = ACCELCAL_TEST_TMP "/bounded_input";
        fs::remove_all(dir);
        fs::create_directories(dir);
        const CliResult sim = runCli({"simulate", "--out", dir + "/T", "--table", "--seed", "2"});
        EXPECT_EQ(sim.exitCode, 0) << sim.err;
        const CliResult fit = runCli({"fit", dir + "/T/session.json", "-o", dir + "/c.json"});
        EXPECT_EQ(fit.exitCode, 0) << fit.err;
        // 2 GB that take no disk: a hole.
        {
            std::ofstream(dir + "/sparse.bin");
        }
        fs::resize_file(dir + "/sparse.bin", 2ull << 30);
        // A valid samples file, then 40 MB of zeros (a power cut's tail, or worse).
        fs::copy_file(dir + "/T/samples.csv", dir + "/zero_tail.csv");
        {
            std::ofstream f(dir + "/zero_tail.csv", std::ios::app | std::ios::binary);
            const std::string zeros(1 << 20, '\0');
            for (int i = 0; i < 40; ++i)
                f << zeros;
        }
        // 40 MB of digits without a line end (more than any JSON file may have).
        {
            std::ofstream f(dir + "/endless.csv", std::ios::binary);
            f << "t,ex,ey,ez\n";
            const std::string digits(1 << 20, '7');
            for (int i = 0; i < 40; ++i)
                f << digits;
        }
    }
};

const Fixture &fixture()
{
    static const Fixture f;
    return f;
}

/// A session manifest whose samples are `samples` (the simulated one's otherwise).
std::string sessionWithSamples(const std::string &samples, const std::string &name)
{
    const std::string path = fixture().dir + "/" + name + ".json";
    std::string text = readText(fixture().dir + "/T/session.json");
    const std::string key = "\"samples\": \"";
    const std::size_t at = text.find(key);
    EXPECT_NE(at, std::string::npos);
    const std::size_t end = text.find('"', at + key.size());
    text.replace(at + key.size(), end - at - key.size(), samples);
    writeText(path, text);
    return path;
}

long childrenPeakRssKb()
{
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    return u.ru_maxrss;
}

struct Case
{
    std::string name;
    std::vector<std::string> args; ///< INPUT is replaced by each bad input
};

std::vector<Case> readers()
{
    const std::string d = fixture().dir;
    return {
        {"fit (session's samples)", {"fit", "SESSION"}},
        {"fit (session JSON)", {"fit", "INPUT"}},
        {"apply", {"apply", d + "/c.json", "INPUT", "-o", d + "/out.csv"}},
        {"apply (coefficients)", {"apply", "INPUT", d + "/T/samples.csv", "-o", d + "/out.csv"}},
        {"noise", {"noise", "INPUT"}},
        {"static-fit", {"static-fit", "INPUT"}},
        {"thermal-fit", {"thermal-fit", d + "/c.json", "INPUT", "-o", d + "/out.csv"}},
        {"export-c", {"export-c", "INPUT"}},
        {"verify (noise model)",
         {"verify", d + "/T/session.json", "--coefficients", d + "/c.json", "--noise", "INPUT"}},
    };
}

TEST(BoundedInput, EveryReaderAnswersEndlessInputWithExit2InBoundedMemory)
{
    const std::string d = fixture().dir;
    const std::vector<std::string> inputs = {"/dev/zero", "/dev/urandom", d + "/sparse.bin",
                                             d + "/zero_tail.csv", d + "/endless.csv"};
    for (const Case &c : readers()) {
        for (const std::string &input : inputs) {
            SCOPED_TRACE(c.name + " on " + input);
            std::vector<std::string> args = {"--kill-after=5", "60", ACCELCAL_EXE};
            for (const std::string &a : c.args)
                args.push_back(a == "INPUT"     ? input
                               : a == "SESSION" ? sessionWithSamples(input, "with_samples")
                                                : a);
            const auto start = std::chrono::steady_clock::now();
            const CliResult r = runCommand("timeout", args);
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::printf("%-26s %-34s exit %d  %.2f s\n", c.name.c_str(),
                        fs::path(input).filename().c_str(), r.exitCode, seconds);
            EXPECT_EQ(r.exitCode, 2) << r.err;
            EXPECT_NE(r.err.find(fs::path(input).filename().string()), std::string::npos) << r.err;
            EXPECT_FALSE(fs::exists(d + "/out.csv"));
        }
    }
    const long peak = childrenPeakRssKb();
    std::printf("peak RSS of any reader: %.1f MB\n", static_cast<double>(peak) / 1024.0);
    EXPECT_LT(peak, kMaxRssKb);
}

} // namespace tst_bounded_input
