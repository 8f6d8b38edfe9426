#include "core/io/samples_csv.h"
#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <thread>

#include <sys/stat.h>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_samples_csv {

using namespace accelcal;

std::string errorOf(const std::string &text)
{
    try {
        parseSamplesCsv(text, "s.csv");
    } catch (const InputError &e) {
        return e.what();
    }
    return "(accepted)";
}

/// The bytes of a literal, NULs included.
template <std::size_t N> std::string bytes(const char (&text)[N])
{
    return std::string(text, N - 1);
}

TEST(SamplesCsv, ReadsHeaderCommentsAndValues)
{
    const auto r = parseSamplesCsv("# sensor X\n# gap after t=0.02 (port)\nt,ex,ey,ez\n"
                                   "0.0,1,2,3\n0.01,-4.5,5e2,+6\r\n0.03, 7 , 8 ,9\n",
                                   "s.csv");
    ASSERT_EQ(r.samples.size(), 3u);
    EXPECT_FALSE(r.headerless);
    EXPECT_EQ(r.samples.t[1], 0.01);
    EXPECT_EQ(r.samples.e[1], Vec3(-4.5, 500, 6));
    EXPECT_EQ(r.samples.e[2], Vec3(7, 8, 9));
    ASSERT_EQ(r.samples.gaps.size(), 1u);
    EXPECT_EQ(r.samples.gaps[0], 0.02);
    EXPECT_TRUE(r.notes.empty());
}

TEST(SamplesCsv, ReadsHeaderlessWhitespaceFiles)
{
    const auto r = parseSamplesCsv("   2.98e-02   3.3108e+04   3.3329e+04   3.6429e+04\n"
                                   "\t3.98e-02\t33096 33336  36437\n",
                                   "x.txt");
    ASSERT_EQ(r.samples.size(), 2u);
    EXPECT_TRUE(r.headerless);
    EXPECT_EQ(r.samples.e[0], Vec3(33108, 33329, 36429));
}

TEST(SamplesCsv, TornLastLineIsIgnoredWithANote)
{
    const auto r = parseSamplesCsv("t,ex,ey,ez\n0,1,2,3\n0.01,1,2,3\n0.02,1,2", "s.csv");
    EXPECT_EQ(r.samples.size(), 2u);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].english().find("s.csv:4"), std::string::npos);
    EXPECT_NE(r.notes[0].english().find("torn"), std::string::npos);
}

TEST(SamplesCsv, RejectsEveryMalformedCaseWithFileLineAndReason)
{
    EXPECT_EQ(errorOf("t,ex,ey\n0,1,2\n"),
              "s.csv:1: expected the header 't,ex,ey,ez', found 't,ex,ey'");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,2\n"), "s.csv:2: expected 4 columns (t,ex,ey,ez), found 3");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,2,3,4\n"),
              "s.csv:2: expected 4 columns (t,ex,ey,ez), found 5");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,abc,3\n"), "s.csv:2: column ey: 'abc' is not a number");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,nan,3\n"),
              "s.csv:2: column ey: value is NaN, which no sensor reports");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,2,inf\n"),
              "s.csv:2: column ez: value is infinite, which no sensor reports");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,2,3\n0,1,2,3\n"),
              "s.csv:3: t = 0 repeats the previous sample's t = 0 (line 2): t must be strictly "
              "increasing");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n1,1,2,3\n# c\n0.5,1,2,3\n"),
              "s.csv:4: t = 0.5 goes back before the previous sample's t = 1 (line 2): t must be "
              "strictly increasing");
    EXPECT_EQ(errorOf(""), "s.csv: no header and no samples: the file is empty");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n"), "s.csv: the file has a header but no samples");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,2,3,\n"), "s.csv:2: trailing comma after the last column");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n\x01\xff\xfe,1,2,3\n"),
              "s.csv:2: column t: '\\x01\\xff\\xfe' is not a number");
}

TEST(SamplesCsv, ValuesNoSensorCanProduceAreRefusedWithLineAndColumn)
{
    // Beyond kMaxRawValue (1e12 raw units): a glitch, or fields that ran together.
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,2,3\n0.1,1e13,1,1\n"),
              "s.csv:3: column ex: value 1e+13 is beyond ±1e+12, which no sensor reports");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,2,3\n0.1,1,1,-1e308\n"),
              "s.csv:3: column ez: value -1e+308 is beyond ±1e+12, which no sensor reports");
    EXPECT_EQ(errorOf("0 1 2 3\n0.1 1 1e160 1\n"),
              "s.csv:2: column ey: value 1e+160 is beyond ±1e+12, which no sensor reports");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,NaN,2,3\n"),
              "s.csv:2: column ex: value is NaN, which no sensor reports");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,-Infinity,3\n"),
              "s.csv:2: column ey: value is infinite, which no sensor reports");
    EXPECT_EQ(errorOf("t,ex,ey,ez\nnan,1,2,3\n"),
              "s.csv:2: column t: value is NaN, which no sensor reports");
    // Right at the limit is still a value (a sensor in odd units may print large numbers).
    const auto r = parseSamplesCsv("t,ex,ey,ez\n0,1e12,-1e12,3310833329\n", "s.csv");
    EXPECT_EQ(r.samples.e[0], Vec3(1e12, -1e12, 3310833329.0));
}

TEST(SamplesCsv, AByteOrderMarkIsSkipped)
{
    const std::string bom = "\xEF\xBB\xBF";
    auto r = parseSamplesCsv(bom + "t,ex,ey,ez\n0,1,2,3\n", "s.csv");
    ASSERT_EQ(r.samples.size(), 1u);
    EXPECT_FALSE(r.headerless);
    r = parseSamplesCsv(bom + "0 1 2 3\n0.1 4 5 6\n", "s.csv");
    ASSERT_EQ(r.samples.size(), 2u);
    EXPECT_TRUE(r.headerless);
    r = parseSamplesCsv(bom + "# made by Excel\nt,ex,ey,ez\n0,1,2,3\n", "s.csv");
    EXPECT_EQ(r.samples.size(), 1u);
    // Only at the start of the file: elsewhere it is bad input.
    EXPECT_EQ(errorOf("t,ex,ey,ez\n" + bom + "0,1,2,3\n"),
              "s.csv:2: column t: '\\xef\\xbb\\xbf0' is not a number");
}

TEST(SamplesCsv, ControlBytesInBadInputAreShownEscaped)
{
    // A NUL is binary content, named by line and byte; an ESC could drive the terminal.
    EXPECT_EQ(errorOf(bytes("t,ex,ey,ez\n14\0,1,2,3\n")),
              "s.csv:2: binary content (a NUL byte at byte 13): this is not a samples text file");
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,\x1b[2J,2,3\n"),
              "s.csv:2: column ex: '\\x1b[2J' is not a number");
    EXPECT_EQ(errorOf(bytes("t,\0x,ey,ez\n")),
              "s.csv:1: binary content (a NUL byte at byte 2): this is not a samples text file");
    // UTF-8 text is shown as it is.
    EXPECT_EQ(errorOf("t,ex,ey,ez\n0,1,2,σ\n"), "s.csv:2: column ez: 'σ' is not a number");
}

TEST(SamplesCsv, BinaryContentAndEndlessLinesStopAtOnceNamingLineAndByte)
{
    // Zeros after whole lines (what a power cut can leave): the lines before them are named.
    EXPECT_EQ(errorOf(bytes("t,ex,ey,ez\n0,1,2,3\n\0\0\0\0")),
              "s.csv:3: binary content (a NUL byte at byte 19): this is not a samples text file; "
              "if a power cut left zeros at the end of a recording, keep the lines before them "
              "(truncate -s 19 s.csv) and read it again");
    // A line without end: refused at the limit, not read into memory for ever.
    EXPECT_EQ(errorOf("t,ex,ey,ez\n" + std::string(kMaxLineBytes + 1, '1')),
              "s.csv:2: a line longer than 4096 bytes: this is not a samples file (a samples line "
              "is under 200 bytes, a comment under 4096)");
    EXPECT_NE(errorOf("# " + std::string(5000, 'c') + "\nt,ex,ey,ez\n0,1,2,3\n")
                  .find("s.csv:1: a line longer"),
              std::string::npos);
    // A long comment within the limit is still a comment.
    const CsvReadResult r =
        parseSamplesCsv("# " + std::string(4000, 'c') + "\nt,ex,ey,ez\n0,1,2,3\n", "s.csv");
    EXPECT_EQ(r.samples.size(), 1u);
}

TEST(SamplesCsv, TheFileReaderAppliesTheSameLimitsAcrossItsChunks)
{
    const std::string dir = test::scratchDir();
    // The endless line straddles many 64 KiB chunks; the NUL comes after a megabyte of samples.
    std::string lines = "t,ex,ey,ez\n";
    for (int i = 0; lines.size() < (1u << 20); ++i)
        lines += std::to_string(i) + ",1,2,3\n";
    test::writeText(dir + "/zeros.csv", lines + std::string(1 << 18, '\0'));
    try {
        readSamplesCsv(dir + "/zeros.csv");
        ADD_FAILURE() << "accepted";
    } catch (const InputError &e) {
        EXPECT_NE(
            std::string(e.what()).find("(a NUL byte at byte " + std::to_string(lines.size()) + ")"),
            std::string::npos)
            << e.what();
    }
    test::writeText(dir + "/endless.csv", "t,ex,ey,ez\n" + std::string(1 << 20, '7'));
    EXPECT_THROW(readSamplesCsvBlocks(dir + "/endless.csv", 16, [](const SampleSeries &) {}),
                 InputError);
}

TEST(SamplesCsv, AFifoThatNobodyWritesIsRefusedNotWaitedOn)
{
    const std::string fifo = test::scratchDir() + "/samples.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    try {
        readSamplesCsv(fifo);
        ADD_FAILURE() << "accepted";
    } catch (const InputError &e) {
        EXPECT_NE(std::string(e.what()).find("is a FIFO that no program wrote to in 5 s"),
                  std::string::npos)
            << e.what();
    }
}

TEST(QuoteInput, EscapesControlAndInvalidBytesAndShortens)
{
    EXPECT_EQ(quoteInput("abc"), "'abc'");
    EXPECT_EQ(quoteInput(bytes("a\0b")), "'a\\x00b'");
    EXPECT_EQ(quoteInput("tab\there\r\n"), "'tab\\there\\r\\n'");
    EXPECT_EQ(quoteInput("\x7f\xc3"), "'\\x7f\\xc3'");
    EXPECT_EQ(quoteInput("Δx"), "'Δx'");
    EXPECT_EQ(quoteInput(std::string(50, 'a')), "'" + std::string(40, 'a') + "...'");
    // Shortening never cuts a UTF-8 character in two.
    EXPECT_EQ(quoteInput(std::string(39, 'a') + "σσ"), "'" + std::string(39, 'a') + "...'");
}

TEST(SamplesCsv, WriteThenReadRoundTripsExactly)
{
    SampleSeries s;
    s.push(0.1, Vec3(1.0 / 3.0, -2e-300, 12345678.9));
    s.push(1e5 + 1e-9, Vec3(0, -0.0, -kMaxRawValue));
    const std::string path = test::scratchDir() + "/rt.csv";
    std::string error;
    ASSERT_TRUE(writeSamplesCsv(path, s, error, {"made by a test"})) << error;
    const auto r = readSamplesCsv(path);
    ASSERT_EQ(r.samples.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(r.samples.t[i], s.t[i]);
        EXPECT_EQ(r.samples.e[i], s.e[i]);
    }
}

TEST(SamplesCsv, MissingFileIsNamed)
{
    try {
        readSamplesCsv("/nonexistent/x.csv");
        FAIL() << "accepted a missing file";
    } catch (const InputError &e) {
        EXPECT_STREQ(e.what(), "/nonexistent/x.csv: cannot open the samples file for reading (No "
                               "such file or directory)");
    }
}

TEST(SamplesCsv, AFolderIsNamedNotCrashedOn)
{
    const std::string dir = test::scratchDir();
    try {
        readSamplesCsv(dir);
        FAIL() << "accepted a folder";
    } catch (const InputError &e) {
        EXPECT_EQ(std::string(e.what()), dir + ": is a folder, not a samples file");
    }
    // Every verb that reads samples exits 2 and names the path (it used to abort, exit 134).
    const test::CliResult r = test::runCli({"noise", dir});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find(dir + ": is a folder"), std::string::npos) << r.err;
}

TEST(SamplesCsv, APipeIsReadAsAStream)
{
    // A FIFO has no size: the reader must not take ftell's word for it.
    const std::string fifo = test::scratchDir() + "/samples.fifo";
    std::remove(fifo.c_str());
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string text = "t,ex,ey,ez\n";
    for (int i = 0; i < 20000; ++i) // more than one 64 KiB read
        text += std::to_string(0.01 * i) + ",1,2,16384\n";
    std::thread writer([&] {
        std::FILE *f = std::fopen(fifo.c_str(), "wb");
        if (f) {
            std::fwrite(text.data(), 1, text.size(), f);
            std::fclose(f);
        }
    });
    const CsvReadResult r = readSamplesCsv(fifo);
    writer.join();
    EXPECT_EQ(r.samples.size(), 20000u);
    EXPECT_DOUBLE_EQ(r.samples.e.back().z(), 16384.0);
}

TEST(SampleSeries, MedianTimeStepIgnoresAGapAndJitterAndTakesASubrange)
{
    // 100 Hz with ±0.1 ms jitter and one 2 s gap: the median step is 10 ms, where the mean step
    // would be 30 ms.
    std::vector<double> t;
    for (int i = 0; i < 100; ++i)
        t.push_back(0.01 * i + (i % 2 ? 1e-4 : -1e-4) + (i >= 50 ? 2.0 : 0.0));
    EXPECT_NEAR(accelcal::medianTimeStep(t, 0, t.size()), 0.01, 2.1e-4);
    // A subrange at another rate, and an end past the data clipped.
    for (int i = 0; i < 10; ++i)
        t.push_back(t.back() + 0.002);
    EXPECT_NEAR(accelcal::medianTimeStep(t, 100, t.size() + 5), 0.002, 1e-12);
    EXPECT_EQ(accelcal::medianTimeStep(t, 3, 4), 0.0);
    EXPECT_EQ(accelcal::medianTimeStep({}, 0, 0), 0.0);
}

TEST(SamplesCsv, TheOptionalTemperatureColumnIsReadWrittenAndChecked)
{
    // Header, headerless five fields, an empty field for a sample without one.
    CsvReadResult r = parseSamplesCsv("t,ex,ey,ez,temp_c\n0,1,2,3,24.5\n0.01,1,2,3,\n", "s.csv");
    ASSERT_TRUE(r.samples.hasTemperature());
    EXPECT_EQ(r.samples.temp[0], 24.5);
    EXPECT_TRUE(std::isnan(r.samples.temp[1]));
    r = parseSamplesCsv("0 1 2 3 31.25\n0.01 4 5 6 31.5\n", "s.txt");
    ASSERT_TRUE(r.samples.hasTemperature());
    EXPECT_EQ(r.samples.temp[1], 31.5);
    EXPECT_EQ(r.samples.e[1], Vec3(4, 5, 6));
    r = parseSamplesCsv("t,ex,ey,ez\n0,1,2,3\n", "s.csv");
    EXPECT_FALSE(r.samples.hasTemperature());
    // Written back with the column, byte for byte the same values.
    const std::string path = test::scratchDir() + "/t.csv";
    SampleSeries s;
    s.push(0.0, Vec3(1, 2, 3), 25.000294117647058);
    s.push(0.01, Vec3(1, 2, 4), std::nan(""));
    std::string error;
    ASSERT_TRUE(writeSamplesCsv(path, s, error)) << error;
    EXPECT_EQ(test::readText(path), "t,ex,ey,ez,temp_c\n0,1,2,3,25.00029411764706\n0.01,1,2,4,\n");
    const SampleSeries back = readSamplesCsv(path).samples;
    EXPECT_EQ(back.temp[0], s.temp[0]); // shortest round-trip form
    EXPECT_TRUE(std::isnan(back.temp[1]));
    // Wrong: a temperature no part reports, a sixth column, a header naming another column,
    // NaN, four fields in a five-column file.
    EXPECT_EQ(errorOf("t,ex,ey,ez,temp_c\n0,1,2,3,900\n"),
              "s.csv:2: column temp_c: 900 °C is outside -60…150 °C, which no accelerometer "
              "reports (a wrong column, or a raw register not converted to °C?)");
    EXPECT_EQ(errorOf("t,ex,ey,ez,temp_c\n0,1,2,3,25,7\n"),
              "s.csv:2: expected 5 columns (t,ex,ey,ez,temp_c), found 6");
    EXPECT_EQ(errorOf("t,ex,ey,ez,pressure\n0,1,2,3,25\n"),
              "s.csv:1: the header has more than the 4 columns t,ex,ey,ez and the optional "
              "temp_c");
    EXPECT_EQ(errorOf("t,ex,ey,ez,temp_c\n0,1,2,3,nan\n"),
              "s.csv:2: column temp_c: value is NaN, which no sensor reports");
    EXPECT_EQ(errorOf("t,ex,ey,ez,temp_c\n0,1,2,3\n"),
              "s.csv:2: expected 5 columns (t,ex,ey,ez,temp_c), found 4");
    // Reference files (table) have no optional column.
    EXPECT_THROW(parseSamplesCsv("t,fx,fy,fz,temp_c\n0,1,2,3,25\n", "r.csv", kReferenceColumns),
                 InputError);
}

} // namespace tst_samples_csv
