#pragma once
// The inputs every verb needs, made once per test process by the real verbs: a session with
// its table campaign (T/), its coefficients (c.json) and a soak in six poses (W/soak.csv).

#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace accelcal::test {

struct VerbInputs
{
    std::string dir;
    VerbInputs()
    {
        // One folder per case: ctest runs the cases of one executable side by side.
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = std::string(ACCELCAL_TEST_TMP) + "/verb_inputs_" + info->test_suite_name() + "." +
              info->name();
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        run({"simulate", "--out", dir + "/T", "--table", "--seed", "3"});
        run({"fit", dir + "/T/session.json", "-o", dir + "/c.json"});
        run({"simulate", "--out", dir + "/W", "--seed", "4", "--soak", "15:35", "--soak-minutes",
             "25", "--soak-poses", "6"});
    }
    static void run(const std::vector<std::string> &args)
    {
        const CliResult r = runCli(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
};

/// Made at the first call.
inline const VerbInputs &inputs()
{
    static const VerbInputs in;
    return in;
}

} // namespace accelcal::test
