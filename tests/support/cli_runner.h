#pragma once
// Runs the built `accelcal` executable the way a user does, capturing stdout, stderr and the
// exit code, and gives each test its own scratch folder.

#include <string>
#include <vector>

namespace accelcal::test {

struct CliResult
{
    int exitCode = -1;
    std::string out;
    std::string err;
};

/// Runs `accelcal ARGS...` (each argument shell-quoted) and waits for it.
CliResult runCli(const std::vector<std::string> &args);

/// The same for any program (e.g. `timeout 60 accelcal ...`).
CliResult runCommand(const std::string &program, const std::vector<std::string> &args);

/// A fresh, empty folder under the build tree, named after the running test.
std::string scratchDir();

/// Writes `text` to `path` (creating parent folders).
void writeText(const std::string &path, const std::string &text);
std::string readText(const std::string &path);

/// A coefficients or training file's text without its "created_utc" line: two files written
/// from one result differ only there.
std::string textWithoutCreationTime(const std::string &path);

} // namespace accelcal::test
