// The one command-line reference (docs/cli.md) against the program itself: every verb that
// `accelcal --help` lists has a row, no row names a verb that does not exist, and the options a
// verb's rows name are exactly the long options its `accelcal VERB --help` prints.
#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_cli_reference {

using namespace accelcal::test;

std::string referenceText()
{
    std::ifstream in(ACCELCAL_SOURCE_DIR "/docs/cli.md");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool optionChar(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
}

/// The option that starts at text[i] ("--long" or "-x"), or "" (plain string scanning: std::regex
/// trips GCC 12's -Wmaybe-uninitialized inside libstdc++ under the ASan build's -O1).
std::string optionAt(const std::string &text, std::size_t i)
{
    if (text.compare(i, 2, "--") == 0 && i + 2 < text.size() && text[i + 2] >= 'a' &&
        text[i + 2] <= 'z') {
        std::size_t j = i + 2;
        while (j < text.size() && optionChar(text[j]))
            ++j;
        return text.substr(i, j - i);
    }
    const bool shortStart = text[i] == '-' && i + 1 < text.size() &&
                            std::isalpha(static_cast<unsigned char>(text[i + 1]));
    const bool shortEnd =
        i + 2 >= text.size() || text[i + 2] == ' ' || text[i + 2] == ']' || text[i + 2] == ',';
    return shortStart && shortEnd ? text.substr(i, 2) : std::string();
}

/// The options a synopsis names: long ones, and short ones ("-o") as written.
std::set<std::string> longOptions(const std::string &text)
{
    std::set<std::string> out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '-' || (i > 0 && text[i - 1] != ' ' && text[i - 1] != '['))
            continue;
        const std::string o = optionAt(text, i);
        if (!o.empty()) {
            out.insert(o);
            i += o.size();
        }
    }
    return out;
}

/// verb → the long options named in its rows of the table under "## Command-line reference".
std::map<std::string, std::set<std::string>> referenceTable(const std::string &text, int &tables)
{
    std::map<std::string, std::set<std::string>> rows;
    tables = 0;
    std::istringstream in(text);
    std::string line;
    bool inSection = false;
    while (std::getline(in, line)) {
        if (line.rfind("#", 0) == 0) {
            const bool heading = line.find("Command-line reference") != std::string::npos;
            tables += heading;
            inSection = heading;
            continue;
        }
        if (!inSection || line.rfind("| `", 0) != 0)
            continue;
        const std::size_t open = 3, close = line.find('`', open);
        if (close == std::string::npos)
            continue;
        const std::string synopsis = line.substr(open, close - open);
        const std::string verb = synopsis.substr(0, synopsis.find(' '));
        std::set<std::string> &opts = rows[verb];
        const std::set<std::string> named = longOptions(synopsis);
        opts.insert(named.begin(), named.end());
    }
    return rows;
}

std::set<std::string> helpVerbs(const std::string &help)
{
    std::set<std::string> verbs;
    std::istringstream in(help);
    std::string line;
    bool inVerbs = false;
    while (std::getline(in, line)) {
        if (line == "Verbs:") {
            inVerbs = true;
            continue;
        }
        if (!inVerbs)
            continue;
        if (line.empty())
            break;
        // "  fit          fit the calibration model ..."
        const std::size_t end = line.find("  ", 2);
        if (line.rfind("  ", 0) == 0 && end != std::string::npos && line[2] >= 'a' &&
            line[2] <= 'z')
            verbs.insert(line.substr(2, end - 2));
    }
    return verbs;
}

/// The options of a verb's help, from the lines that start one (indented, then "-"): each long
/// option, and its short form when it has one ("-o, --output" → --output ↔ -o).
std::map<std::string, std::string> helpOptions(const std::string &help)
{
    std::map<std::string, std::string> out;
    std::istringstream in(help);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("  -", 0) != 0)
            continue;
        std::string shortName = optionAt(line, 2), longName = shortName;
        if (shortName.size() == 2 && line.compare(4, 2, ", ") == 0)
            longName = optionAt(line, 6);
        else
            shortName.clear();
        if (longName.size() > 2 && longName != "--help")
            out[longName] = shortName;
    }
    return out;
}

std::string join(const std::set<std::string> &s)
{
    std::string out;
    for (const std::string &x : s)
        out += (out.empty() ? "" : " ") + x;
    return out;
}

TEST(CliReference, TheReferenceHasOneTableAndItMatchesEveryVerbsHelp)
{
    int tables = 0;
    const auto table = referenceTable(referenceText(), tables);
    EXPECT_EQ(tables, 1) << "docs/cli.md should have one command-line reference, not " << tables;
    const CliResult top = runCli({"--help"});
    ASSERT_EQ(top.exitCode, 0) << top.err;
    const std::set<std::string> verbs = helpVerbs(top.out);
    ASSERT_GE(verbs.size(), 10u) << top.out;
    for (const std::string &verb : verbs)
        EXPECT_TRUE(table.count(verb)) << "docs/cli.md: no row for `accelcal " << verb << "`";
    for (const auto &[verb, opts] : table) {
        if (!verbs.count(verb)) {
            ADD_FAILURE() << "docs/cli.md: a row for `" << verb
                          << "`, which accelcal --help does not "
                          << "list";
            continue;
        }
        const CliResult r = runCli({verb, "--help"});
        ASSERT_EQ(r.exitCode, 0) << verb << ": " << r.err;
        const std::map<std::string, std::string> help = helpOptions(r.out);
        EXPECT_FALSE(help.empty()) << verb << ": no options read from\n" << r.out;
        std::set<std::string> missing, extra, known;
        for (const auto &[longName, shortName] : help) {
            known.insert(longName);
            if (!shortName.empty())
                known.insert(shortName);
            if (!opts.count(longName) && !(shortName.size() && opts.count(shortName)))
                missing.insert(longName);
        }
        for (const std::string &o : opts)
            if (!known.count(o))
                extra.insert(o);
        EXPECT_TRUE(missing.empty())
            << "docs/cli.md, `" << verb << "`: leaves out " << join(missing) << " (in its --help)";
        EXPECT_TRUE(extra.empty()) << "docs/cli.md, `" << verb << "`: names " << join(extra)
                                   << ", which its --help does not";
    }
}

} // namespace tst_cli_reference
