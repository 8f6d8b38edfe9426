// Stream parser, data-driven: every format and every malformed case with exact
// counts, fed whole and in every small chunking (the result must not depend on how the bytes
// arrive).
#include "core/parse/clock_unit.h"
#include "core/parse/stream_parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_stream_parser {

using namespace accelcal;
using namespace accelcal::parse;

struct Result
{
    std::vector<Sample> samples;
    ParserHealth health;
};

Result run(const ParserOptions &o, const std::string &bytes, std::size_t chunk)
{
    StreamParser p(o);
    Result r;
    for (std::size_t i = 0; i < bytes.size(); i += chunk)
        p.feed(std::string_view(bytes).substr(i, chunk), r.samples);
    p.finish(r.samples);
    r.health = p.health();
    return r;
}

struct Case
{
    const char *name;
    ParserOptions options;
    std::string input;
    std::size_t samples;
    std::map<ErrorKind, std::uint64_t> errors; ///< every kind not listed must be zero
    std::uint64_t gaps = 0;
    std::vector<double> t = {}; ///< expected times (checked if not empty)
};

ParserOptions text()
{
    return ParserOptions{};
}
ParserOptions withRate(double hz)
{
    ParserOptions o;
    o.nominalRateHz = hz;
    return o;
}
ParserOptions unit(TimeUnit u, double hz = 0.0)
{
    ParserOptions o;
    o.timeUnit = u;
    o.nominalRateHz = hz;
    return o;
}
ParserOptions columns(int t, int x, int y, int z)
{
    ParserOptions o;
    o.autoColumns = false;
    o.colT = t;
    o.colEx = x;
    o.colEy = y;
    o.colEz = z;
    return o;
}

using K = ErrorKind;

std::vector<Case> cases()
{
    const std::string longLine = std::string(5000, '1') + ",2,3,4\n";
    return {
        {"csv_lf",
         text(),
         "12,3\n0.00,1,2,3\n0.01,4,5,6\n0.02,7,8,9\n",
         3,
         {{K::PartialFirstLine, 1}},
         0,
         {0.0, 0.01, 0.02}},
        {"crlf", text(), "x\r\n0.00,1,2,3\r\n0.01,4,5,6\r\n", 2, {{K::PartialFirstLine, 1}}},
        {"cr_only", text(), "x\r0.00,1,2,3\r0.01,4,5,6\r", 2, {{K::PartialFirstLine, 1}}},
        {"semicolon_tab_spaces",
         text(),
         "\n0;1;2;3\n0.01\t4\t5\t6\n0.02   7  8 9\n",
         3,
         {{K::PartialFirstLine, 1}}},
        {"arduino_pairs_3col",
         withRate(100),
         "\nax:1 ay:2 az:3\nax:4,ay:5,az:6\nax: 7 ay: 8 az: 9\n",
         3,
         {{K::PartialFirstLine, 1}},
         0,
         {0.0, 0.01, 0.02}},
        {"label_header_banner_blank",
         text(),
         "\nMPU6050 ready v1.2\nt ax ay az\n\n\n0,1,2,3\n0.01,4,5,6\n",
         2,
         {{K::PartialFirstLine, 1}, {K::Banner, 2}, {K::Blank, 2}}},
        {"overlong",
         text(),
         "\n0,1,2,3\n" + longLine + "0.01,4,5,6\n",
         2,
         {{K::PartialFirstLine, 1}, {K::Overlong, 1}}},
        {"non_numeric",
         text(),
         "\n0,1,2,3\n0.01,abc,5,6\n0.02,1x,2,3\n0.03,7,8,9\n",
         2,
         {{K::PartialFirstLine, 1}, {K::NonNumeric, 2}}},
        {"nan_inf",
         text(),
         "\n0,1,2,3\n0.01,nan,5,6\n0.02,1,inf,3\n0.03,1,2,1e999\n0.04,7,8,9\n",
         2,
         {{K::PartialFirstLine, 1}, {K::NonFinite, 3}}},
        {"beyond_any_sensor", // |value| > kMaxRawValue (1e12): a glitch, or fields run together
         text(),
         "\n0,1,2,3\n0.01,1e13,5,6\nt,1e308,1,1\n0.02,1,-2e12,3\n0.03,1,2,1e300\n0.04,7,8,9\n",
         2,
         {{K::PartialFirstLine, 1}, {K::NonFinite, 3}, {K::NonNumeric, 1}},
         0,
         {0.0, 0.04}},
        {"beyond_any_sensor_before_the_lock",
         text(),
         "\n0,1e13,2,3\n0.01,4,5,6\n0.02,7,8,9\n",
         2,
         {{K::PartialFirstLine, 1}, {K::NonFinite, 1}},
         0,
         {0.01, 0.02}},
        {"torn_and_extra",
         text(),
         "\n0,1,2,3\n0.01,4,5,6\n0.02,7\n0.03,1,2,3,4\n0.04,7,8,9\n",
         3,
         {{K::PartialFirstLine, 1}, {K::TornLine, 1}, {K::ColumnCount, 1}}},
        {"unusable_count_before_lock",
         text(),
         "\n1,2\n0,1,2,3\n0.01,4,5,6\n",
         2,
         {{K::PartialFirstLine, 1}, {K::ColumnCount, 1}}},
        {"held_line_disagrees",
         text(),
         "\n0,1,2\n0,1,2,3\n0.01,4,5,6\n",
         2,
         {{K::PartialFirstLine, 1}, {K::ColumnCount, 1}}},
        {"backwards_once",
         text(),
         "\n0,1,2,3\n0.01,1,2,3\n0.005,1,2,3\n0.02,1,2,3\n",
         3,
         {{K::PartialFirstLine, 1}, {K::TimeBackwards, 1}},
         0,
         {0.0, 0.01, 0.02}},
        {"repeat_is_backwards",
         text(),
         "\n0,1,2,3\n0.01,1,2,3\n0.01,1,2,3\n0.02,1,2,3\n",
         3,
         {{K::PartialFirstLine, 1}, {K::TimeBackwards, 1}}},
        {"jump_once",
         text(),
         "\n0,1,2,3\n0.01,1,2,3\n1000,1,2,3\n0.02,1,2,3\n",
         3,
         {{K::PartialFirstLine, 1}, {K::TimeJump, 1}},
         0,
         {0.0, 0.01, 0.02}},
        {"gap_interval",
         withRate(100),
         "\n0,1,2,3\n0.01,1,2,3\n0.05,1,2,3\n0.06,1,2,3\n",
         4,
         {{K::PartialFirstLine, 1}},
         1},
        {"jitter_no_gap",
         withRate(100),
         "\n0,1,2,3\n0.0114,1,2,3\n0.0199,1,2,3\n",
         3,
         {{K::PartialFirstLine, 1}},
         0},
        {"micros_wrap",
         unit(TimeUnit::Microseconds, 1000),
         "\n4294965296,1,2,3\n4294966296,1,2,3\n0,1,2,3\n1000,1,2,3\n",
         4,
         {{K::PartialFirstLine, 1}},
         0,
         {4294.965296, 4294.966296, 4294.967296, 4294.968296}},
        {"millis_wrap",
         unit(TimeUnit::Milliseconds, 100),
         "\n4294967286,1,2,3\n0,1,2,3\n10,1,2,3\n",
         3,
         {{K::PartialFirstLine, 1}},
         0,
         {4294967.286, 4294967.296, 4294967.306}},
        {"clock_reset_follows",
         unit(TimeUnit::Milliseconds, 100),
         "\n5000,1,2,3\n5010,1,2,3\n0,1,2,3\n10,1,2,3\n20,1,2,3\n",
         4,
         {{K::PartialFirstLine, 1}, {K::TimeBackwards, 1}},
         1,
         {5.0, 5.01, 5.02, 5.03}},
        {"integers_and_decimals",
         text(),
         "\n0,-16384,+12,3.5e2\n0.5,1.25,-0.75,.5\n",
         2,
         {{K::PartialFirstLine, 1}}},
        {"columns_t_last",
         columns(3, 0, 1, 2),
         "\n1,2,3,0\n4,5,6,0.01\n",
         2,
         {{K::PartialFirstLine, 1}},
         0,
         {0.0, 0.01}},
        {"columns_no_time",
         [] {
             ParserOptions o = columns(-1, 0, 1, 2);
             o.nominalRateHz = 50;
             return o;
         }(),
         "\n1,2,3\n4,5,6\n7,8,9\n",
         3,
         {{K::PartialFirstLine, 1}},
         0,
         {0.0, 0.02, 0.04}},
        {"no_skip_first",
         [] {
             ParserOptions o;
             o.skipFirstLine = false;
             return o;
         }(),
         "0,1,2,3\n0.01,1,2,3\n",
         2,
         {}},
        {"unterminated_tail_is_torn",
         text(),
         "\n0,1,2,3\n0.01,1,2,3\n0.02,1,2",
         2,
         {{K::PartialFirstLine, 1}, {K::TornLine, 1}}},
        {"single_line_released_at_finish", text(), "\n0,1,2,3\n", 1, {{K::PartialFirstLine, 1}}},
    };
}

void check(const Case &c, const Result &r, const std::string &how)
{
    SCOPED_TRACE(std::string(c.name) + " " + how);
    EXPECT_EQ(r.samples.size(), c.samples);
    EXPECT_EQ(r.health.samples, c.samples);
    for (int k = 0; k < kErrorKindCount; ++k) {
        const auto it = c.errors.find(static_cast<ErrorKind>(k));
        EXPECT_EQ(r.health.errors[static_cast<std::size_t>(k)],
                  it == c.errors.end() ? 0u : it->second)
            << toString(static_cast<ErrorKind>(k));
    }
    EXPECT_EQ(r.health.gaps, c.gaps);
    for (std::size_t i = 1; i < r.samples.size(); ++i)
        EXPECT_GT(r.samples[i].t, r.samples[i - 1].t) << i;
    if (!c.t.empty()) {
        ASSERT_EQ(r.samples.size(), c.t.size());
        for (std::size_t i = 0; i < c.t.size(); ++i)
            EXPECT_NEAR(r.samples[i].t, c.t[i], 1e-9) << i;
    }
}

TEST(StreamParser, EveryCaseWholeAndChunked)
{
    for (const Case &c : cases()) {
        check(c, run(c.options, c.input, c.input.size() + 1), "whole");
        for (std::size_t chunk : {1u, 2u, 3u, 7u})
            check(c, run(c.options, c.input, chunk), "chunk " + std::to_string(chunk));
    }
}

TEST(StreamParser, ValuesAndAutoColumns)
{
    const Result r4 = run(text(), "\n0.5,-16384,12,350\n", 64);
    ASSERT_EQ(r4.samples.size(), 1u);
    EXPECT_EQ(r4.samples[0].e, Vec3(-16384, 12, 350));
    EXPECT_FALSE(r4.health.hostClock);
    EXPECT_EQ(r4.health.columns, 4);
    const Result r3 = run(withRate(10), "\nax:1 ay:-2 az:3.25\nax:4 ay:5 az:6\n", 64);
    ASSERT_EQ(r3.samples.size(), 2u);
    EXPECT_EQ(r3.samples[0].e, Vec3(1, -2, 3.25));
    EXPECT_TRUE(r3.health.hostClock) << "no device time: the user must be told";
    EXPECT_EQ(r3.health.columns, 3);
}

TEST(StreamParser, AFifthFieldIsTheTemperatureAndImplausibleOnesAreSkipped)
{
    const Result r = run(text(),
                         "\n0.5,-16384,12,350,25.25\n0.51,-16384,12,351,25.5\n"
                         "0.52,-16384,12,352,900\n0.53,-16384,12,353,25.75\n",
                         64);
    ASSERT_EQ(r.samples.size(), 3u);
    EXPECT_EQ(r.health.columns, 5);
    EXPECT_EQ(r.samples[0].temp, 25.25);
    EXPECT_EQ(r.samples[2].temp, 25.75);
    EXPECT_EQ(r.samples[2].e, Vec3(-16384, 12, 353));
    EXPECT_EQ(r.health.count(ErrorKind::NonFinite), 1u) << "900 °C is no sensor's";
    // Arduino pairs, and four fields: no temperature.
    const Result a =
        run(text(), "\nt:1 ax:1 ay:2 az:3 temp:24.1\nt:2 ax:1 ay:2 az:3 temp:24.2\n", 64);
    ASSERT_EQ(a.samples.size(), 2u);
    EXPECT_EQ(a.samples[1].temp, 24.2);
    const Result f = run(text(), "\n0.5,1,2,3\n0.6,1,2,3\n", 64);
    ASSERT_EQ(f.samples.size(), 2u);
    EXPECT_TRUE(std::isnan(f.samples[0].temp));
}

TEST(StreamParser, BinaryFramesCarryTheTemperatureRegister)
{
    ParserOptions o;
    o.format = WireFormat::Binary;
    o.timeUnit = TimeUnit::Milliseconds; // t = 1000, 2000 ms: one sample a second
    o.binaryTemperature = true;
    std::vector<std::uint8_t> bytes;
    const std::int16_t regs[2] = {-3920, 1700}; // 25.0 and 41.53 °C: raw/340 + 36.53
    for (int k = 0; k < 2; ++k) {
        const std::int16_t e[3] = {1, 2, static_cast<std::int16_t>(16384 + k)};
        std::uint8_t frame[32];
        encodeBinaryFrame(o, e, static_cast<std::uint32_t>(1000 * (k + 1)), frame, regs[k]);
        bytes.insert(bytes.end(), frame, frame + binaryFrameSize(o));
    }
    EXPECT_EQ(binaryFrameSize(o), 2u + 12u + 2u);
    StreamParser p(o);
    std::vector<Sample> out;
    p.feed(std::string_view(reinterpret_cast<const char *>(bytes.data()), bytes.size()), out);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_NEAR(out[0].temp, -3920.0 / 340.0 + 36.53, 1e-12);
    EXPECT_NEAR(out[1].temp, 1700.0 / 340.0 + 36.53, 1e-12);
    EXPECT_EQ(out[1].e, Vec3(1, 2, 16385));
}

TEST(StreamParser, TheLimitOnValuesIsAnOption)
{
    ParserOptions o;
    o.maxAbsValue = 100.0;
    const Result r = run(o, "\n0,1,2,3\n0.01,1,-100,3\n0.02,1,100.5,3\n0.03,4,5,6\n", 64);
    ASSERT_EQ(r.samples.size(), 3u);
    EXPECT_EQ(r.samples[1].e, Vec3(1, -100, 3));
    EXPECT_EQ(r.health.count(ErrorKind::NonFinite), 1u);
    // Device time is not a sensor value: a millisecond epoch clock is beyond 1e12.
    const Result t =
        run(unit(TimeUnit::Milliseconds, 100), "\n1765000000000,1,2,3\n1765000000010,4,5,6\n", 64);
    EXPECT_EQ(t.samples.size(), 2u) << t.health.errorSummary();
}

TEST(StreamParser, GapReasonsAndReconnect)
{
    StreamParser p(withRate(100));
    std::vector<Sample> out;
    p.feed("\n0,1,2,3\n0.01,1,2,3\n0.05,1,2,3\n", out);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[2].gap, GapReason::Interval);
    p.feed("0.06,1,", out); // torn by the unplug: dropped on reconnect
    p.reconnect();
    p.feed("2,3\n2.5,1,2,3\n2.51,1,2,3\n", out);
    ASSERT_EQ(out.size(), 5u);
    EXPECT_EQ(out[3].t, 2.5);
    EXPECT_EQ(out[3].gap, GapReason::Reconnect);
    EXPECT_EQ(out[4].gap, GapReason::None);
    EXPECT_EQ(p.health().count(ErrorKind::PartialFirstLine), 2u);
    EXPECT_EQ(p.health().gaps, 2u);
}

TEST(StreamParser, ReconnectAfterDeviceRestartKeepsTimeIncreasing)
{
    StreamParser p(unit(TimeUnit::Milliseconds, 100));
    std::vector<Sample> out;
    p.feed("\n9000,1,2,3\n9010,1,2,3\n", out);
    p.reconnect();
    p.feed("\n0,1,2,3\n10,1,2,3\n", out);
    ASSERT_EQ(out.size(), 4u);
    EXPECT_NEAR(out[2].t, 9.02, 1e-12);
    EXPECT_NEAR(out[3].t, 9.03, 1e-12);
    EXPECT_EQ(out[2].gap, GapReason::Reconnect);
}

TEST(StreamParser, AClockResetKeepsTheHostTimeThatPassed)
{
    // (device time, host arrival time) pairs at 100 Hz: 1 s of samples, 3 s of host time with
    // nothing, then the device's clock restarted (unplugged or not) or jumped far ahead. The
    // recording's time must go on by the 3 s that passed, not by one period.
    enum class How { RestartWhileUnplugged, ResetOnTheLine, JumpForward };
    for (const How how : {How::RestartWhileUnplugged, How::ResetOnTheLine, How::JumpForward}) {
        SCOPED_TRACE(static_cast<int>(how));
        StreamParser p(unit(TimeUnit::Milliseconds, 100));
        std::vector<Sample> out;
        const auto line = [](long long ms) { return std::to_string(ms) + ",1,2,3\n"; };
        double host = 100.0;
        p.feed("\n", out, host);
        for (int k = 0; k < 100; ++k)
            p.feed(line(9000 + 10 * k), out, host += 0.01);
        ASSERT_EQ(out.size(), 100u);
        const double lastT = out.back().t;
        host += 3.0;
        if (how == How::RestartWhileUnplugged) {
            p.reconnect();
            p.feed("\n", out, host);
        }
        const long long device = how == How::JumpForward ? 500000 : 0;
        for (int k = 0; k < 50; ++k)
            p.feed(line(device + 10 * k), out, host += 0.01);
        // A reset on the line is followed once a second sample agrees: the first is skipped.
        const std::size_t skipped = how == How::RestartWhileUnplugged ? 0 : 1;
        ASSERT_EQ(out.size(), 150u - skipped);
        const Sample &after = out[100];
        EXPECT_EQ(after.gap,
                  how == How::RestartWhileUnplugged ? GapReason::Reconnect : GapReason::ClockReset);
        EXPECT_NEAR(after.t - lastT, 3.0 + 0.01 * static_cast<double>(1 + skipped), 1e-9);
        for (std::size_t i = 101; i < out.size(); ++i)
            EXPECT_NEAR(out[i].t - out[i - 1].t, 0.01, 1e-9) << i;
    }
}

TEST(StreamParser, AfterAReconnectTheHostTimeDecidesWhetherTheDeviceClockRanOn)
{
    // Unplugged for 3 s of host time. A device that ran on reports 3 s more: its own time is
    // kept. One that restarted and has been up longer than the last timestamp reports less than
    // the host saw pass (here 0.5 s more): the host's 3 s are kept instead.
    for (const long long resumeMs : {13000LL, 10500LL}) {
        SCOPED_TRACE(resumeMs);
        StreamParser p(unit(TimeUnit::Milliseconds, 100));
        std::vector<Sample> out;
        double host = 100.0;
        p.feed("\n", out, host);
        for (int k = 0; k < 100; ++k)
            p.feed(std::to_string(9000 + 10 * k) + ",1,2,3\n", out, host += 0.01);
        const double lastT = out.back().t;
        p.reconnect();
        host += 3.0;
        p.feed("\n", out, host);
        p.feed(std::to_string(resumeMs) + ",1,2,3\n", out, host += 0.01);
        ASSERT_EQ(out.size(), 101u);
        EXPECT_EQ(out[100].gap, GapReason::Reconnect);
        EXPECT_NEAR(out[100].t - lastT, resumeMs == 13000 ? 13.0 - 9.99 : 3.01, 1e-9);
    }
}

TEST(StreamParser, WithoutHostTimeAResetGoesOnByOnePeriod)
{
    // Replayed bytes have no arrival time: the reset is placed one period on, as before.
    StreamParser p(unit(TimeUnit::Milliseconds, 100));
    std::vector<Sample> out;
    p.feed("\n9000,1,2,3\n9010,1,2,3\n0,1,2,3\n10,1,2,3\n", out);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[2].gap, GapReason::ClockReset);
    EXPECT_NEAR(out[2].t, 9.02, 1e-12);
}

TEST(StreamParser, TimeKeepsIncreasingBeyondTheClocksResolution)
{
    // Found by the fuzzer: at t = 1e13 s a double resolves 2 ms, so "last + 1 µs" after a clock
    // reset or a restart was the same time again. Times must still strictly increase.
    for (const bool reconnect : {false, true}) {
        StreamParser p(unit(TimeUnit::Seconds, 0));
        std::vector<Sample> out;
        p.feed("\n99999999999990,1,2,3\n", out);
        if (reconnect)
            p.reconnect();
        p.feed("5,4,5,6\n6,4,5,6\n7,4,5,6\n", out);
        ASSERT_GE(out.size(), 2u) << reconnect;
        for (std::size_t i = 1; i < out.size(); ++i)
            EXPECT_GT(out[i].t, out[i - 1].t) << reconnect << " sample " << i;
    }
}

TEST(StreamParser, PeriodEstimatedWithoutNominalRate)
{
    std::string s = "\n";
    for (int i = 0; i < 20; ++i)
        s += std::to_string(i * 0.002) + ",1,2,3\n";
    s += "0.1,1,2,3\n"; // 0.062 s after 0.038: a gap
    const Result r = run(text(), s, 5);
    EXPECT_NEAR(r.health.periodS, 0.002, 1e-9);
    EXPECT_EQ(r.health.gaps, 1u);
    EXPECT_EQ(r.samples.back().gap, GapReason::Interval);
}

TEST(StreamParser, ErrorSummaryNamesKinds)
{
    const Result r = run(text(), "\n0,1,2,3\n0.01,4,5,6\n0.02,4,5\n0.03,x,1,2\n0.04,1,2,3\n", 100);
    EXPECT_EQ(r.health.errorSummary(), "1 partial first line, 1 non-numeric field, 1 torn line");
    EXPECT_EQ(ParserHealth{}.errorSummary(), "none");
}

// ---- binary -------------------------------------------------------------------------------

std::string frames(const ParserOptions &o, int n, std::uint32_t t0, std::uint32_t dt)
{
    std::string s;
    std::vector<std::uint8_t> f(binaryFrameSize(o));
    for (int i = 0; i < n; ++i) {
        const std::int16_t e[3] = {static_cast<std::int16_t>(100 + i),
                                   static_cast<std::int16_t>(-200 - i), -32768};
        encodeBinaryFrame(o, e, t0 + static_cast<std::uint32_t>(i) * dt, f.data());
        s.append(reinterpret_cast<const char *>(f.data()), f.size());
    }
    return s;
}

ParserOptions binary(ByteOrder order, Checksum ck, bool ts = true)
{
    ParserOptions o;
    o.format = WireFormat::Binary;
    o.byteOrder = order;
    o.checksum = ck;
    o.binaryTimestamp = ts;
    o.timeUnit = TimeUnit::Microseconds;
    o.nominalRateHz = 1000;
    return o;
}

TEST(StreamParser, Crc16CcittCheckValue)
{
    const char *check = "123456789"; // the standard check string: CRC-16/CCITT-FALSE = 0x29B1
    EXPECT_EQ(crc16Ccitt(reinterpret_cast<const std::uint8_t *>(check), 9), 0x29B1);
}

TEST(StreamParser, BinaryAllVariantsWholeAndChunked)
{
    for (ByteOrder order : {ByteOrder::Little, ByteOrder::Big})
        for (Checksum ck : {Checksum::None, Checksum::Sum8, Checksum::Crc16Ccitt}) {
            const ParserOptions o = binary(order, ck);
            const std::string s = "\x01\x02\x03" + frames(o, 10, 4294960000u, 1000);
            for (std::size_t chunk : {1u, 5u, 1000u}) {
                SCOPED_TRACE(std::to_string(static_cast<int>(order)) + "/" +
                             std::to_string(static_cast<int>(ck)) + "/" + std::to_string(chunk));
                const Result r = run(o, s, chunk);
                ASSERT_EQ(r.samples.size(), 10u);
                EXPECT_EQ(r.health.skippedBytes, 3u);
                EXPECT_EQ(r.health.errorTotal(), 0u);
                EXPECT_EQ(r.samples[9].e, Vec3(109, -209, -32768));
                // 4294960000 + 9000 µs wraps past 2^32: unwrapped, still 1 ms apart.
                EXPECT_NEAR(r.samples[9].t - r.samples[0].t, 0.009, 1e-9);
                EXPECT_EQ(r.health.gaps, 0u);
            }
        }
}

TEST(StreamParser, BinaryBadFrameResynchronises)
{
    for (Checksum ck : {Checksum::Sum8, Checksum::Crc16Ccitt}) {
        const ParserOptions o = binary(ByteOrder::Little, ck);
        std::string s = frames(o, 5, 0, 1000);
        const std::size_t fs = binaryFrameSize(o);
        s[2 * fs + 3] = static_cast<char>(s[2 * fs + 3] ^ 0x40); // corrupt frame 2's payload
        const Result r = run(o, s, 3);
        SCOPED_TRACE(static_cast<int>(ck));
        ASSERT_EQ(r.samples.size(), 4u);
        EXPECT_EQ(r.health.count(ErrorKind::BadFrame), 1u);
        EXPECT_EQ(r.health.skippedBytes, fs); // the bad frame, byte by byte
        EXPECT_EQ(r.health.gaps, 1u);         // one sample missing: 2 ms between neighbours
        EXPECT_NEAR(r.samples[2].t, 0.003, 1e-12);
    }
}

TEST(StreamParser, BinaryWithoutTimestampUsesNominalRate)
{
    const ParserOptions o = binary(ByteOrder::Big, Checksum::Crc16Ccitt, false);
    const Result r = run(o, frames(o, 3, 0, 0), 4);
    ASSERT_EQ(r.samples.size(), 3u);
    EXPECT_TRUE(r.health.hostClock);
    EXPECT_NEAR(r.samples[2].t, 0.002, 1e-12);
}

TEST(StreamParser, GarbageNeverCrashesAndKeepsTimeIncreasing)
{
    std::uint64_t state = 42;
    std::string junk;
    for (int i = 0; i < 200000; ++i) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        const char alphabet[] = "0123456789,;: \t\r\n.-+eEnaif";
        junk += alphabet[(state >> 33) % (sizeof alphabet - 1)];
    }
    for (WireFormat f : {WireFormat::Text, WireFormat::Binary}) {
        ParserOptions o;
        o.format = f;
        const Result r = run(o, junk, 777);
        for (std::size_t i = 1; i < r.samples.size(); ++i)
            ASSERT_GT(r.samples[i].t, r.samples[i - 1].t);
        EXPECT_EQ(r.health.bytes, junk.size());
    }
}

/// Lines `t ex ey ez` at `rateHz` with a device clock of `ticksPerSecond`, fed to a probe ten
/// lines per chunk, each chunk arriving when its last sample is due (plus a few ms of jitter).
ClockUnitProbe probeStream(double ticksPerSecond, double rateHz, double seconds)
{
    ClockUnitProbe probe(ParserOptions{});
    const auto n = static_cast<int>(seconds * rateHz);
    std::string chunk;
    for (int k = 0; k < n; ++k) {
        const double tick = 5000.0 + k * ticksPerSecond / rateHz;
        char line[96];
        std::snprintf(line, sizeof line, "%.6f,%d,%d,16384\n",
                      ticksPerSecond >= 1e3 ? std::round(tick) : tick, k % 100, -k % 7);
        chunk += line;
        if (k % 10 == 9) {
            probe.feed(chunk, 100.0 + k / rateHz + 0.004 * (k % 3));
            chunk.clear();
        }
    }
    return probe;
}

TEST(ClockUnitProbe, TellsMicrosMillisAndSecondsFromTheArrivalRate)
{
    const struct
    {
        double ticks;
        TimeUnit unit;
    } cases[] = {
        {1e6, TimeUnit::Microseconds}, {1e3, TimeUnit::Milliseconds}, {1.0, TimeUnit::Seconds}};
    for (const auto &c : cases) {
        const ClockUnitProbe p = probeStream(c.ticks, 500.0, 2.0);
        ASSERT_EQ(p.verdict(), ClockUnitProbe::Verdict::Decided) << c.ticks;
        EXPECT_EQ(p.unit(), c.unit) << c.ticks;
        EXPECT_TRUE(p.plausible());
        EXPECT_NEAR(p.ticksPerSecond() / c.ticks, 1.0, 0.05) << p.ticksPerSecond();
    }
}

TEST(ClockUnitProbe, WaitsForHalfASecondOfArrivalTime)
{
    EXPECT_EQ(probeStream(1e6, 500.0, 0.3).verdict(), ClockUnitProbe::Verdict::Undecided);
    EXPECT_EQ(probeStream(1e6, 500.0, 0.7).verdict(), ClockUnitProbe::Verdict::Decided);
}

TEST(ClockUnitProbe, AStreamWithoutTimestampsHasNothingToDetect)
{
    ClockUnitProbe p(ParserOptions{});
    std::string lines;
    for (int k = 0; k < 50; ++k)
        lines += std::to_string(k) + " 2 16384\n";
    p.feed(lines, 1.0);
    EXPECT_EQ(p.verdict(), ClockUnitProbe::Verdict::NoTimestamps);
}

TEST(ClockUnitProbe, NearestUnitIsByDecadesAndSaysWhenNoneFits)
{
    bool plausible = false;
    EXPECT_EQ(ClockUnitProbe::nearestUnit(1.02e6, plausible), TimeUnit::Microseconds);
    EXPECT_TRUE(plausible);
    EXPECT_EQ(ClockUnitProbe::nearestUnit(980.0, plausible), TimeUnit::Milliseconds);
    EXPECT_TRUE(plausible);
    EXPECT_EQ(ClockUnitProbe::nearestUnit(0.9, plausible), TimeUnit::Seconds);
    EXPECT_TRUE(plausible);
    ClockUnitProbe::nearestUnit(3.2e4, plausible); // a 32 kHz tick: none of the three
    EXPECT_FALSE(plausible);
}

// ---- The firmware's device lines (core/parse/device_line.h) --------------------------------

const char *const kIdLine = "#accelcal-id part=mpu6050 range_g=2 lsb_per_g=16384 odr_hz=100 "
                            "filter=dlpf2_94hz fw=1.0.0 columns=t_us,ex,ey,ez,temp_c";

TEST(DeviceLine, TheIdentificationAsTheFirstLineIsReadInEveryChunkingAndCountsNoError)
{
    const std::string bytes = std::string(kIdLine) + "\r\n" +
                              "1000000,10,-20,16384,25.5\r\n1010000,11,-21,16385,25.5\r\n"
                              "1020000,12,-22,16386,25.6\r\n";
    ParserOptions o;
    o.timeUnit = TimeUnit::Microseconds;
    for (std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{17}, bytes.size()}) {
        SCOPED_TRACE(chunk);
        const Result r = run(o, bytes, chunk);
        ASSERT_TRUE(r.health.device.identified);
        const DeviceIdentity &id = r.health.device.identity;
        EXPECT_EQ(id.part, "mpu6050");
        EXPECT_EQ(id.rangeG, 2.0);
        EXPECT_EQ(id.lsbPerG, 16384.0);
        EXPECT_EQ(id.odrHz, 100.0);
        EXPECT_EQ(id.filter, "dlpf2_94hz");
        EXPECT_EQ(id.firmware, "1.0.0");
        EXPECT_EQ(id.columns, "t_us,ex,ey,ez,temp_c");
        EXPECT_EQ(r.health.device.identityLines, 1u);
        EXPECT_EQ(r.health.errorTotal(), 0u) << r.health.errorSummary();
        // The id line took the place of the skipped first fragment: every sample is kept.
        ASSERT_EQ(r.samples.size(), 3u);
        EXPECT_DOUBLE_EQ(r.samples[0].t, 1.0);
        EXPECT_EQ(r.samples[2].e, Vec3(12, -22, 16386));
    }
}

TEST(DeviceLine, ErrorAndDropLinesAreKeptAsTheDeviceSaidThem)
{
    std::string bytes = "junk\n#accelcal-error no MPU-6050 at I2C address 0x68: WHO_AM_I read "
                        "0x72\tcheck AD0\n#accelcal-dropped total=3\n#accelcal-dropped total=7\n"
                        "#accelcal-error second\n";
    const Result r = run(ParserOptions{}, bytes, 5);
    EXPECT_EQ(r.health.device.errorLines, 2u);
    EXPECT_EQ(r.health.device.lastError, "second");
    EXPECT_EQ(r.health.device.droppedTotal, 7u);
    EXPECT_FALSE(r.health.device.identified);
    EXPECT_EQ(r.health.errorTotal(), 1u); // the first fragment only

    const DeviceLine tab = parseDeviceLine("#accelcal-error a\tb\x01"
                                           "c");
    EXPECT_EQ(tab.text, "a b c"); // control characters shown as spaces
    const DeviceLine longOne = parseDeviceLine("#accelcal-error " + std::string(1000, 'x'));
    EXPECT_EQ(longOne.text.size(), kMaxDeviceTextBytes + 3);
    EXPECT_EQ(parseDeviceLine("#accelcal-error").text,
              "(the device reported an error without saying which)");
}

TEST(DeviceLine, AMalformedDeviceLineSaysWhatIsWrongAndIsNotASample)
{
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"#accelcal-id part=mpu6050 odr_hz=100", "identification line: lsb_per_g: missing"},
        {"#accelcal-id part=mpu6050 lsb_per_g=abc odr_hz=100",
         "identification line: lsb_per_g: must be a number above 0 and at most 1e+07, got 'abc'"},
        {"#accelcal-id part=mpu6050 lsb_per_g=-5 odr_hz=100",
         "identification line: lsb_per_g: must be a number above 0 and at most 1e+07, got '-5'"},
        {"#accelcal-id part=mpu6050 lsb_per_g=nan odr_hz=100",
         "identification line: lsb_per_g: must be a number above 0 and at most 1e+07, got 'nan'"},
        {"#accelcal-id part=a part=b lsb_per_g=1 odr_hz=1",
         "identification line: part: given twice"},
        {"#accelcal-id part lsb_per_g=1 odr_hz=1",
         "identification line: 'part' is not a key=value pair"},
        {"#accelcal-id lsb_per_g=1 odr_hz=1e9",
         "identification line: odr_hz: must be a number above 0 and at most 100000, got '1e9'"},
        {"#accelcal-dropped many", "drop line: expected 'total=N', got 'many'"},
        {"#accelcal-reboot now", "unknown device line '#accelcal-reboot'"},
    };
    for (const auto &[line, why] : cases) {
        SCOPED_TRACE(line);
        const DeviceLine d = parseDeviceLine(line);
        EXPECT_EQ(d.kind, DeviceLineKind::Malformed);
        EXPECT_EQ(d.text, why);
        const Result r = run(ParserOptions{}, "x\n" + line + "\n", 4);
        EXPECT_EQ(r.health.device.malformedLines, 1u);
        EXPECT_EQ(r.health.device.lastMalformed, why);
        EXPECT_FALSE(r.health.device.identified);
        EXPECT_TRUE(r.samples.empty());
    }
    // Unknown keys are a later firmware's: ignored.
    DeviceIdentity id;
    std::string why;
    EXPECT_TRUE(parseDevicePairs("part=lis3dh lsb_per_g=1000 odr_hz=100 bus=i2c", id, why)) << why;
    EXPECT_EQ(id.part, "lis3dh");
}

TEST(DeviceLine, AFragmentThatIsNotTheTagStartIsStillSkippedAndOtherCommentsAreBanners)
{
    const Result torn = run(ParserOptions{}, "ccal-id part=mpu6050 lsb_per_g=1 odr_hz=1\n", 64);
    EXPECT_FALSE(torn.health.device.identified);
    EXPECT_EQ(torn.health.count(ErrorKind::PartialFirstLine), 1u);
    const Result banner = run(ParserOptions{}, "x\n# a banner\n#accelcal is great\n", 64);
    EXPECT_EQ(banner.health.count(ErrorKind::Banner), 2u);
    EXPECT_EQ(banner.health.device.malformedLines, 0u);
}

TEST(DeviceLine, ThePairsReadBackAsTheSameIdentity)
{
    DeviceIdentity a;
    std::string why;
    ASSERT_TRUE(parseDevicePairs(std::string(kIdLine).substr(13), a, why)) << why;
    DeviceIdentity b;
    ASSERT_TRUE(parseDevicePairs(a.pairs(), b, why)) << why;
    EXPECT_EQ(a, b);
    EXPECT_EQ(a.describe(), "mpu6050, ±2 g, 16384 counts/g, 100 Hz, filter dlpf2_94hz, "
                            "firmware 1.0.0");
    DeviceIdentity c;
    ASSERT_TRUE(parseDevicePairs("part=adxl345 lsb_per_g=256.5 odr_hz=400", c, why)) << why;
    EXPECT_EQ(c.pairs(), "part=adxl345 lsb_per_g=256.5 odr_hz=400");
}

} // namespace tst_stream_parser
