#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace accelcal::test {

namespace fs = std::filesystem;

static std::string quote(const std::string &s)
{
    std::string q = "'";
    for (char c : s)
        q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

CliResult runCli(const std::vector<std::string> &args)
{
    return runCommand(ACCELCAL_EXE, args);
}

CliResult runCommand(const std::string &program, const std::vector<std::string> &args)
{
    const std::string dir = scratchDir() + "/.cli";
    fs::create_directories(dir);
    std::string cmd = quote(program);
    for (const std::string &a : args)
        cmd += " " + quote(a);
    cmd += " >" + quote(dir + "/out") + " 2>" + quote(dir + "/err") + " </dev/null";
    CliResult r;
    const int status = std::system(cmd.c_str());
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = readText(dir + "/out");
    r.err = readText(dir + "/err");
    return r;
}

std::string scratchDir()
{
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "global";
    for (char &c : name)
        if (c == '/')
            c = '_';
    const fs::path p = fs::path(ACCELCAL_TEST_TMP) / name;
    static std::string last;
    if (last != p.string()) {
        fs::remove_all(p);
        fs::create_directories(p);
        last = p.string();
    }
    return p.string();
}

void writeText(const std::string &path, const std::string &text)
{
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream f(path, std::ios::binary);
    f << text;
}

std::string readText(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

std::string textWithoutCreationTime(const std::string &path)
{
    std::istringstream in(readText(path));
    std::string out;
    for (std::string line; std::getline(in, line);)
        if (line.find("\"created_utc\"") == std::string::npos)
            out += line + '\n';
    return out;
}

} // namespace accelcal::test
