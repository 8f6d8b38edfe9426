// The one output writer (core/io/output_file.h), then every verb that writes a file, run as a
// user would, with a device, a FIFO, a link, a folder and a socket named as its output. Device
// nodes are private ones made with mknod in the test's own folder, never the system's.
#include "core/io/output_file.h"
#include "support/cli_runner.h"
#include "support/verb_inputs.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_output_file {

using namespace accelcal;
using namespace accelcal::test;
namespace fs = std::filesystem;

mode_t modeOf(const std::string &path)
{
    struct stat st;
    EXPECT_EQ(::lstat(path.c_str(), &st), 0) << path;
    return st.st_mode;
}

/// A private character device: /dev/full's numbers (every write fails with ENOSPC) or
/// /dev/null's. False when this process may not make device nodes.
bool makeCharDevice(const std::string &path, unsigned minor)
{
    return ::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0;
}

/// The names in `dir` (the files a failed write might leave behind).
std::vector<std::string> namesIn(const std::string &dir)
{
    std::vector<std::string> names;
    for (const auto &e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(OutputFile, ANewFileGetsTheUmaskAndNoTemporaryStays)
{
    const std::string dir = scratchDir();
    const mode_t old = ::umask(027);
    std::string error;
    const bool ok = writeOutputFile(dir + "/new.txt", "hello\n", error);
    ::umask(old);
    ASSERT_TRUE(ok) << error;
    EXPECT_EQ(readText(dir + "/new.txt"), "hello\n");
    EXPECT_EQ(modeOf(dir + "/new.txt") & 07777, 0640u);
    EXPECT_EQ(namesIn(dir), std::vector<std::string>{"new.txt"});
}

TEST(OutputFile, AnExistingFileIsReplacedWholeAndKeepsItsMode)
{
    const std::string dir = scratchDir();
    const std::string path = dir + "/c.json";
    writeText(path, "old content that is longer than the new one\n");
    ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
    std::string error;
    ASSERT_TRUE(writeOutputFile(path, "new\n", error)) << error;
    EXPECT_EQ(readText(path), "new\n");
    EXPECT_EQ(modeOf(path) & 07777, 0640u);
    EXPECT_TRUE(S_ISREG(modeOf(path)));
}

TEST(OutputFile, AFailedOrCancelledWriteLeavesTheEarlierFileAsItWas)
{
    const std::string dir = scratchDir();
    const std::string path = dir + "/c.json";
    writeText(path, "earlier\n");
    {
        OutputFile out;
        std::string error;
        ASSERT_TRUE(out.open(path, error)) << error;
        ASSERT_TRUE(out.write("half of a new fi"));
        // Destroyed without commit(): an exception or an error in the middle of a verb.
    }
    EXPECT_EQ(readText(path), "earlier\n");
    EXPECT_EQ(namesIn(dir), std::vector<std::string>{"c.json"});
}

TEST(OutputFile, ASymbolicLinkIsFollowedAndStaysALink)
{
    const std::string dir = scratchDir();
    fs::create_directories(dir + "/real");
    writeText(dir + "/real/target.csv", "old\n");
    ASSERT_EQ(::chmod((dir + "/real/target.csv").c_str(), 0600), 0);
    ASSERT_EQ(::symlink("real/target.csv", (dir + "/link.csv").c_str()), 0);
    ASSERT_EQ(::symlink("link.csv", (dir + "/link2.csv").c_str()), 0); // a chain of two
    std::string error;
    ASSERT_TRUE(writeOutputFile(dir + "/link2.csv", "new\n", error)) << error;
    EXPECT_TRUE(S_ISLNK(modeOf(dir + "/link.csv")));
    EXPECT_TRUE(S_ISLNK(modeOf(dir + "/link2.csv")));
    EXPECT_EQ(readText(dir + "/real/target.csv"), "new\n");
    EXPECT_EQ(modeOf(dir + "/real/target.csv") & 07777, 0600u);
    // A dangling link names the file it would create.
    ASSERT_EQ(::symlink("real/later.csv", (dir + "/dangling.csv").c_str()), 0);
    ASSERT_TRUE(writeOutputFile(dir + "/dangling.csv", "made\n", error)) << error;
    EXPECT_EQ(readText(dir + "/real/later.csv"), "made\n");
    EXPECT_TRUE(S_ISLNK(modeOf(dir + "/dangling.csv")));
    // A loop is refused.
    ASSERT_EQ(::symlink("loop_b", (dir + "/loop_a").c_str()), 0);
    ASSERT_EQ(::symlink("loop_a", (dir + "/loop_b").c_str()), 0);
    bool refused = false;
    EXPECT_FALSE(writeOutputFile(dir + "/loop_a", "x", error, &refused));
    EXPECT_TRUE(refused);
    EXPECT_NE(error.find("symbolic links"), std::string::npos) << error;
}

TEST(OutputFile, AFolderASocketAndAMissingFolderAreRefusedByName)
{
    const std::string dir = scratchDir();
    std::string error;
    bool refused = false;
    EXPECT_FALSE(writeOutputFile(dir, "x", error, &refused));
    EXPECT_TRUE(refused);
    EXPECT_NE(error.find("is a folder, not a file"), std::string::npos) << error;

    const std::string sock = dir + "/s.sock";
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    ASSERT_LT(sock.size(), sizeof addr.sun_path);
    std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", sock.c_str());
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr *>(&addr), sizeof addr), 0);
    EXPECT_FALSE(writeOutputFile(sock, "x", error, &refused));
    EXPECT_TRUE(refused);
    EXPECT_NE(error.find("is a socket"), std::string::npos) << error;
    EXPECT_TRUE(S_ISSOCK(modeOf(sock)));
    ::close(fd);

    EXPECT_FALSE(writeOutputFile(dir + "/no/such/folder/c.json", "x", error, &refused));
    EXPECT_TRUE(refused);
    EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
    EXPECT_FALSE(writeOutputFile("", "x", error, &refused));
    EXPECT_TRUE(refused);
}

TEST(OutputFile, ACharacterDeviceIsWrittenDirectlyAndItsErrorsReported)
{
    const std::string dir = scratchDir();
    if (!makeCharDevice(dir + "/full", 7) || !makeCharDevice(dir + "/null", 3))
        GTEST_SKIP() << "this process may not make device nodes (mknod needs CAP_MKNOD)";
    std::string error;
    bool refused = true;
    EXPECT_FALSE(writeOutputFile(dir + "/full", "x", error, &refused));
    EXPECT_FALSE(refused); // a run-time failure, not the user's input
    EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
    EXPECT_TRUE(writeOutputFile(dir + "/null", "x", error)) << error;
    EXPECT_TRUE(S_ISCHR(modeOf(dir + "/full")));
    EXPECT_TRUE(S_ISCHR(modeOf(dir + "/null")));
    EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"full", "null"}));
}

TEST(OutputFile, AFifoIsWrittenDirectly)
{
    const std::string dir = scratchDir();
    const std::string fifo = dir + "/out.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string got;
    std::thread reader([&] {
        std::ifstream in(fifo, std::ios::binary);
        got.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    });
    std::string error;
    const bool ok = writeOutputFile(fifo, "through the fifo\n", error);
    reader.join();
    ASSERT_TRUE(ok) << error;
    EXPECT_EQ(got, "through the fifo\n");
    EXPECT_TRUE(S_ISFIFO(modeOf(fifo)));
}

/// Every verb that writes a file, with OUT where its output goes.
std::vector<std::vector<std::string>> writingVerbs()
{
    const std::string d = inputs().dir;
    return {
        {"fit", d + "/T/session.json", "-o", "OUT"},
        {"apply", d + "/c.json", d + "/T/samples.csv", "-o", "OUT"},
        {"export-c", d + "/c.json", "-o", "OUT"},
        {"static-fit", d + "/W/soak.csv", "--init-static", "20", "-o", "OUT"},
        {"thermal-fit", d + "/c.json", d + "/W/soak.csv", "-o", "OUT"},
        {"verify", d + "/T/session.json", "--coefficients", d + "/c.json", "--csv", "OUT"},
        {"report", d + "/T/session.json", "--coefficients", d + "/c.json", "-o", "OUT"},
        {"train-nn", d + "/T/session.json", "--max-samples", "60", "--epochs", "2", "--quiet", "-o",
         "OUT"},
    };
}

CliResult runWithOutput(std::vector<std::string> args, const std::string &out)
{
    for (std::string &a : args)
        if (a == "OUT")
            a = out;
    return runCli(args);
}

TEST(OutputFileCli, EveryVerbWritesThroughALinkAndKeepsTheFilesMode)
{
    for (const auto &verb : writingVerbs()) {
        SCOPED_TRACE(verb.front());
        const std::string dir = scratchDir() + "/" + verb.front();
        fs::create_directories(dir);
        writeText(dir + "/target", "earlier\n");
        ASSERT_EQ(::chmod((dir + "/target").c_str(), 0640), 0);
        ASSERT_EQ(::symlink("target", (dir + "/link").c_str()), 0);
        const CliResult r = runWithOutput(verb, dir + "/link");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(S_ISLNK(modeOf(dir + "/link")));
        EXPECT_EQ(modeOf(dir + "/target") & 07777, 0640u);
        EXPECT_NE(readText(dir + "/target"), "earlier\n");
        EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"link", "target"}));
    }
}

TEST(OutputFileCli, EveryVerbRefusesAFolderAtOnceAndLeavesNothingBehind)
{
    for (const auto &verb : writingVerbs()) {
        SCOPED_TRACE(verb.front());
        const std::string dir = scratchDir() + "/" + verb.front();
        fs::create_directories(dir + "/existing");
        const CliResult r = runWithOutput(verb, dir + "/existing");
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_NE(r.err.find("existing: is a folder, not a file"), std::string::npos) << r.err;
        EXPECT_EQ(namesIn(dir), std::vector<std::string>{"existing"});
        EXPECT_TRUE(namesIn(dir + "/existing").empty());
        const CliResult empty = runWithOutput(verb, "");
        EXPECT_EQ(empty.exitCode, 2) << empty.err;
        EXPECT_NE(empty.err.find("no output file named"), std::string::npos) << empty.err;
    }
}

TEST(OutputFileCli, EveryVerbWritesToADeviceWithoutReplacingIt)
{
    for (const auto &verb : writingVerbs()) {
        SCOPED_TRACE(verb.front());
        const std::string dir = scratchDir() + "/" + verb.front();
        fs::create_directories(dir);
        if (!makeCharDevice(dir + "/full", 7) || !makeCharDevice(dir + "/null", 3))
            GTEST_SKIP() << "this process may not make device nodes (mknod needs CAP_MKNOD)";
        const CliResult full = runWithOutput(verb, dir + "/full");
        EXPECT_EQ(full.exitCode, 1) << full.err;
        EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
        const CliResult null = runWithOutput(verb, dir + "/null");
        EXPECT_EQ(null.exitCode, 0) << null.err;
        EXPECT_TRUE(S_ISCHR(modeOf(dir + "/full")));
        EXPECT_TRUE(S_ISCHR(modeOf(dir + "/null")));
        EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"full", "null"}));
    }
}

TEST(OutputFileCli, ARepeatedOptionIsNamedNotSilentlyTakenLast)
{
    const std::string d = inputs().dir;
    const std::string out = scratchDir() + "/out";
    fs::create_directories(out);
    const CliResult r =
        runCli({"fit", d + "/T/session.json", "-o", out + "/a.json", "--output", out + "/b.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("is given 2 times"), std::string::npos) << r.err;
    EXPECT_TRUE(namesIn(out).empty());
}

} // namespace tst_output_file
