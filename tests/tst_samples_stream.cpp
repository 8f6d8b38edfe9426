// readSamplesCsvBlocks: a samples file read block by block gives exactly what
// readSamplesCsv gives, with the same errors naming the same lines, whichever block they are in.
#include "core/io/samples_csv.h"
#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_samples_stream {

using namespace accelcal;

/// `n` samples at 100 Hz with comments, a gap marker and blank lines among them.
std::string fileText(std::size_t n)
{
    std::string text = "# sensor X\nt,ex,ey,ez\n";
    for (std::size_t i = 0; i < n; ++i) {
        if (i == n / 3)
            text += "# gap after t=" + std::to_string(0.01 * static_cast<double>(i - 1)) +
                    " reconnect\n\n";
        text += formatSampleLine(0.01 * static_cast<double>(i),
                                 Vec3(static_cast<double>(i % 97), -0.5 * static_cast<double>(i),
                                      16384.0 + static_cast<double>(i % 13))) +
                "\n";
    }
    return text;
}

struct Blocks
{
    SampleSeries all;
    std::vector<std::size_t> sizes;
    std::vector<Diagnosis> notes;
};

Blocks readBlocks(const std::string &path, std::size_t blockSamples)
{
    Blocks b;
    b.notes = readSamplesCsvBlocks(path, blockSamples, [&](const SampleSeries &block) {
        b.sizes.push_back(block.size());
        for (std::size_t i = 0; i < block.size(); ++i)
            b.all.push(block.t[i], block.e[i]);
        b.all.gaps.insert(b.all.gaps.end(), block.gaps.begin(), block.gaps.end());
    });
    return b;
}

std::string errorOf(const std::function<void()> &read)
{
    try {
        read();
    } catch (const InputError &e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(SamplesStream, BlocksAreTheWholeFileInOrder)
{
    const std::string path = test::scratchDir() + "/s.csv";
    // A torn last line is ignored with the same note.
    test::writeText(path, fileText(1000) + "10.5,1,2");
    const CsvReadResult whole = readSamplesCsv(path);
    const Blocks b = readBlocks(path, 64);
    EXPECT_EQ(b.all.t, whole.samples.t);
    EXPECT_EQ(b.all.e, whole.samples.e);
    EXPECT_EQ(b.all.gaps, whole.samples.gaps);
    EXPECT_EQ(englishJoined(b.notes, "\n"), englishJoined(whole.notes, "\n"));
    ASSERT_EQ(b.notes.size(), 1u);
    ASSERT_EQ(b.sizes.size(), (1000u + 63u) / 64u);
    for (std::size_t k = 0; k + 1 < b.sizes.size(); ++k)
        EXPECT_EQ(b.sizes[k], 64u) << k;
}

TEST(SamplesStream, AnErrorInALaterBlockNamesTheSameLineAsTheWholeFileReader)
{
    const std::string dir = test::scratchDir();
    std::string text = fileText(1000);
    // Line 903 of the file (2 lines before the data, 2 more for the gap marker at 333).
    const std::string bad = "not,a,number,here";
    std::size_t pos = 0;
    for (int line = 1; line < 903; ++line)
        pos = text.find('\n', pos) + 1;
    const std::size_t end = text.find('\n', pos);
    const std::string badText = text.substr(0, pos) + bad + text.substr(end);
    // A time going back right at a block boundary (sample 128 repeats sample 127).
    const std::string repeatText = [&] {
        const std::string sample127 = formatSampleLine(0.01 * 127, Vec3(1, 2, 3));
        std::string t = "t,ex,ey,ez\n";
        for (int i = 0; i < 200; ++i)
            t += (i == 128 ? sample127 : formatSampleLine(0.01 * i, Vec3(1, 2, 3))) + "\n";
        return t;
    }();
    for (const auto &[name, content] :
         {std::pair{std::string("bad.csv"), badText},
          std::pair{std::string("repeat.csv"), repeatText},
          std::pair{std::string("empty.csv"), std::string()},
          std::pair{std::string("header.csv"), std::string("t,ex,ey,ez\n")}}) {
        const std::string path = dir + "/" + name;
        test::writeText(path, content);
        const std::string expected = errorOf([&] { readSamplesCsv(path); });
        ASSERT_NE(expected, "(accepted)") << name;
        std::size_t delivered = 0;
        const std::string got = errorOf([&] {
            readSamplesCsvBlocks(path, 64,
                                 [&](const SampleSeries &block) { delivered += block.size(); });
        });
        EXPECT_EQ(got, expected) << name;
        if (name == "bad.csv") {
            EXPECT_NE(got.find("bad.csv:903"), std::string::npos) << got;
            EXPECT_EQ(delivered, 896u); // the 14 whole blocks before it, not the one it is in
        }
        if (name == "repeat.csv") {
            EXPECT_NE(got.find("repeat.csv:130"), std::string::npos) << got;
        }
    }
    EXPECT_NE(errorOf([&] {
                  readSamplesCsvBlocks(dir, 64, [](const SampleSeries &) {});
              }).find("is a folder"),
              std::string::npos);
}

} // namespace tst_samples_stream
