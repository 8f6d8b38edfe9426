// Live acquisition: recorder, ring, replay, and the serial source end to end over a
// pty made in-process with openpty (no socat): zero loss at 1 kHz, unplug/replug with one
// report and one marked gap, the recorder's flush policy on a clock of the test's own, kill -9
// of a recording process.
#include "adapters/acquire/pty_endpoint.h"
#include "adapters/acquire/recorder.h"
#include "adapters/acquire/sample_source.h"
#include "adapters/acquire/sim_device.h"
#include "core/io/samples_csv.h"
#include "core/sim/sensor_presets.h"
#include "support/cli_runner.h"

#include <QCoreApplication>
#include <QtCore/qtestsupport_core.h> // QTest::qWaitFor, qWait

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_acquire {

using namespace accelcal;
using namespace accelcal::acquire;
using Clock = std::chrono::steady_clock;

void ensureApp()
{
    static int argc = 1;
    static char name[] = "tst_acquire";
    static char *argv[] = {name, nullptr};
    static QCoreApplication *app = new QCoreApplication(argc, argv);
    (void)app;
}

/// A fake microcontroller: prints `t_us,ex,ey,ez` lines into a pty at `rateHz`, paced in real
/// time, with the device counter t = k × period (k never skips, so loss is visible).
class FakeDevice
{
public:
    FakeDevice(std::string link, double rateHz) : m_link(std::move(link)), m_rate(rateHz) {}
    ~FakeDevice() { stop(); }

    void plug()
    {
        std::string error;
        ASSERT_TRUE(m_pty.open(m_link, error)) << error;
    }
    void unplug() { m_pty.close(); }
    /// Prints `text` as it is (a firmware's own lines).
    void say(const std::string &text) { m_pty.write(text.data(), text.size()); }
    /// Streams for `seconds` (blocking); the counter keeps running while unplugged.
    void stream(double seconds)
    {
        const auto start = Clock::now();
        const std::uint64_t k0 = m_k;
        const auto n = static_cast<std::uint64_t>(seconds * m_rate);
        std::string chunk;
        while (m_k < k0 + n && !m_stop) {
            const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
            const auto due =
                std::min(k0 + n, k0 + static_cast<std::uint64_t>(elapsed * m_rate) + 1);
            chunk.clear();
            for (; m_k < due; ++m_k)
                chunk += line(m_k);
            if (m_pty.isOpen() && !chunk.empty())
                m_pty.write(chunk.data(), chunk.size());
            m_sent = m_k;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }
    /// Advances the counter without sending (the device samples while the cable is out).
    void skip(double seconds)
    {
        std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
        m_k += static_cast<std::uint64_t>(seconds * m_rate);
    }
    /// Killed and powered up again after `seconds`: the counter starts over from zero.
    void restart(double seconds)
    {
        std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
        m_k = 0;
    }
    void stop() { m_stop = true; }
    /// After stop(): stream() sends again, the counter going on where it stopped.
    void resume() { m_stop = false; }
    std::uint64_t periodUs() const { return static_cast<std::uint64_t>(1e6 / m_rate); }
    std::uint64_t sent() const { return m_sent; }
    double timeOf(std::uint64_t k) const { return static_cast<double>(k * periodUs()) * 1e-6; }

private:
    std::string line(std::uint64_t k) const
    {
        return std::to_string(k * periodUs()) + "," + std::to_string(k % 1000) + ",-" +
               std::to_string(k % 7) + ",16384\n";
    }

    PtyEndpoint m_pty;
    std::string m_link;
    double m_rate;
    std::uint64_t m_k = 1000; ///< start away from zero
    std::atomic<std::uint64_t> m_sent{0};
    std::atomic<bool> m_stop{false};
};

SerialSettings serialFor(const std::string &path, double rateHz)
{
    SerialSettings s;
    s.port = QString::fromStdString(path);
    s.baud = 921600;
    s.parser.timeUnit = parse::TimeUnit::Microseconds;
    s.parser.nominalRateHz = rateHz;
    return s;
}

/// A fake device at 200 Hz recorded through a SerialSource into `csv`: after start(), the source
/// streams and has received the first second; replugAndStop() plugs the device in again, streams
/// 1.5 s (before or after the reconnect), and closes the recording.
struct RecordedFakeDevice
{
    explicit RecordedFakeDevice(const std::string &name)
        : link(test::scratchDir() + "/dev-" + name), csv(test::scratchDir() + "/" + name + ".csv"),
          dev(link, 200.0), src(serialFor(link, 200.0))
    {
    }
    bool start()
    {
        dev.plug();
        std::string error;
        if (!rec.open(csv, error)) {
            ADD_FAILURE() << error;
            return false;
        }
        src.setRecorder(&rec);
        src.start();
        if (!QTest::qWaitFor([&] { return src.state() == SourceState::Streaming; }, 10000))
            return false;
        dev.stream(1.0);
        return QTest::qWaitFor([&] { return src.health().parser.samples >= 199; }, 5000);
    }
    /// `streamAfterReconnect`: the device streams only once the source has the port open again,
    /// so every line of it is read however long the reopening took on a loaded machine;
    /// otherwise it streams at once, and what it sends before the port is read is lost.
    bool replugAndStop(bool streamAfterReconnect = false)
    {
        dev.plug();
        const auto reconnect = [&] {
            return QTest::qWaitFor([&] { return src.health().reconnects == 1; }, 5000);
        };
        bool reconnected = false;
        if (streamAfterReconnect) {
            reconnected = reconnect();
            dev.stream(1.5);
            // Until the parser has every line but the possible fragment at the reopening.
            EXPECT_TRUE(
                QTest::qWaitFor([&] { return src.health().parser.samples >= 199 + 299; }, 5000))
                << src.health().parser.samples << " samples parsed";
        } else {
            dev.stream(1.5);
            reconnected = reconnect();
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        src.stop();
        rec.close();
        return reconnected;
    }

    std::string link, csv;
    FakeDevice dev;
    Recorder rec;
    SerialSource src;
};

/// The time of the last whole sample line in the recording at `path`; -1 before the first.
double lastRecordedTime(const std::string &path)
{
    const std::string text = test::readText(path);
    const std::size_t end = text.rfind('\n');
    if (end == std::string::npos || end == 0)
        return -1.0;
    const std::size_t begin = text.rfind('\n', end - 1) + 1; // npos + 1 == 0
    if (!std::isdigit(static_cast<unsigned char>(text[begin])))
        return -1.0; // the header
    return std::stod(text.substr(begin, end - begin));
}

/// Every consecutive pair 1 period apart, except at the listed number of gaps.
void expectContiguous(const std::vector<double> &t, double period, std::size_t gaps)
{
    std::size_t jumps = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double dt = t[i] - t[i - 1];
        ASSERT_GT(dt, 0.0) << "duplicate or reordered sample at " << i;
        if (std::abs(dt - period) > 1e-9)
            ++jumps;
    }
    EXPECT_EQ(jumps, gaps);
}

TEST(SampleRing, BoundedFifoKeepsOrderAndRefusesOverflow)
{
    SampleRing ring(5);
    std::vector<Sample> in(7);
    for (std::size_t i = 0; i < in.size(); ++i)
        in[i].t = static_cast<double>(i);
    EXPECT_EQ(ring.push(in.data(), 3), 3u);
    std::vector<Sample> out;
    EXPECT_EQ(ring.pop(out, 2), 2u);
    EXPECT_EQ(ring.push(in.data() + 3, 4), 4u); // wraps around the end of the buffer
    EXPECT_EQ(ring.push(in.data(), 1), 0u);     // full: the caller counts the drop
    EXPECT_EQ(ring.pop(out, 100), 5u);
    ASSERT_EQ(out.size(), 7u);
    for (std::size_t i = 0; i < out.size(); ++i)
        EXPECT_EQ(out[i].t, static_cast<double>(i));
}

TEST(Recorder, WritesReadableCsvWithGapMarkers)
{
    const std::string path = test::scratchDir() + "/rec.csv";
    Recorder rec;
    std::string error;
    ASSERT_TRUE(rec.open(path, error, {"unit test"})) << error;
    std::vector<Sample> s(4);
    for (int i = 0; i < 4; ++i) {
        s[static_cast<std::size_t>(i)].t = 0.1 * i + (i >= 2 ? 1.0 : 0.0);
        s[static_cast<std::size_t>(i)].e = Vec3(i, -i, 16384.5);
    }
    s[2].gap = parse::GapReason::Reconnect;
    rec.append(s.data(), s.size());
    ASSERT_TRUE(rec.sync());
    const std::string text = test::readText(path);
    EXPECT_NE(text.find("# unit test\nt,ex,ey,ez\n" + formatSampleLine(s[0].t, s[0].e) + "\n" +
                        formatSampleLine(s[1].t, s[1].e) + "\n# gap"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("# gap after t=0.10000000000000001 reconnect\n1.2"), std::string::npos)
        << text;
    const CsvReadResult r = readSamplesCsv(path);
    ASSERT_EQ(r.samples.size(), 4u);
    ASSERT_EQ(r.samples.gaps.size(), 1u);
    EXPECT_DOUBLE_EQ(r.samples.gaps[0], 0.1);
    EXPECT_EQ(r.samples.e[3], Vec3(3, -3, 16384.5));
    EXPECT_EQ(rec.gapsWritten(), 1u);
    EXPECT_EQ(rec.samplesWritten(), 4u);
}

TEST(Recorder, FlushesOnceTheIntervalHasPassedAndNotBefore)
{
    // The policy of recorder.h on a clock of the test's own (no waiting, no load dependence):
    // buffered lines reach the file at the first append() or flushIfDue() once the interval
    // (0.25 s by default) has passed since the last write, and not before.
    using std::chrono::milliseconds;
    const std::string path = test::scratchDir() + "/rec.csv";
    std::chrono::steady_clock::time_point now{};
    Recorder rec;
    rec.setClock([&] { return now; });
    std::string error;
    ASSERT_TRUE(rec.open(path, error)) << error;
    // The header waits for the first sample, which says whether it has a temperature.
    std::string expected;
    EXPECT_EQ(test::readText(path), expected);
    std::vector<Sample> s(7);
    std::vector<std::string> line(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i].t = 0.01 * static_cast<double>(i);
        s[i].e = Vec3(static_cast<double>(i), -1.0, 16384.0);
        line[i] = formatSampleLine(s[i].t, s[i].e) + "\n";
    }
    rec.append(&s[0], 1);
    now += milliseconds(249);
    rec.append(&s[1], 1);
    rec.flushIfDue();
    EXPECT_EQ(test::readText(path), expected) << "written before the interval had passed";
    now += milliseconds(1); // 0.25 s after the open: due, and the process could die now
    rec.flushIfDue();
    expected += "t,ex,ey,ez\n" + line[0] + line[1];
    EXPECT_EQ(test::readText(path), expected);
    // The interval starts again at each write; an append that finds it passed writes too.
    now += milliseconds(200);
    rec.append(&s[2], 1);
    EXPECT_EQ(test::readText(path), expected);
    now += milliseconds(50);
    rec.append(&s[3], 1);
    expected += line[2] + line[3];
    EXPECT_EQ(test::readText(path), expected);
    // The interval is clamped to [0, 0.5] s.
    rec.setFlushInterval(2.0);
    now += milliseconds(499);
    rec.append(&s[4], 1);
    rec.flushIfDue();
    EXPECT_EQ(test::readText(path), expected) << "an interval over 0.5 s was not clamped";
    now += milliseconds(1);
    rec.flushIfDue();
    expected += line[4];
    EXPECT_EQ(test::readText(path), expected);
    rec.setFlushInterval(-1.0); // 0: every append is written
    rec.append(&s[5], 1);
    expected += line[5];
    EXPECT_EQ(test::readText(path), expected);
    rec.setFlushInterval(0.05);
    now += milliseconds(50);
    rec.append(&s[6], 1);
    expected += line[6];
    EXPECT_EQ(test::readText(path), expected);
    EXPECT_EQ(rec.samplesWritten(), s.size());
}

TEST(Recorder, WritesAFullBufferWithoutWaitingForTheInterval)
{
    // However fast the samples come, no more than kFlushBytes wait for the interval: the clock
    // stands still here, and the buffer reaches the file when it holds kFlushBytes.
    const std::string path = test::scratchDir() + "/rec.csv";
    Recorder rec;
    rec.setClock([] { return std::chrono::steady_clock::time_point{}; });
    std::string error;
    ASSERT_TRUE(rec.open(path, error)) << error;
    const std::string header = "t,ex,ey,ez\n";
    std::string pending = header; // written with the first sample
    Sample x;
    for (int i = 0; pending.size() < Recorder::kFlushBytes; ++i) {
        ASSERT_EQ(std::filesystem::file_size(path), 0u)
            << "written after " << i << " lines, " << pending.size() << " bytes";
        x.t = 0.001 * i;
        x.e = Vec3(i % 1000, -(i % 7), 16384);
        pending += formatSampleLine(x.t, x.e) + "\n";
        rec.append(&x, 1);
    }
    EXPECT_EQ(test::readText(path), pending);
}

TEST(Recorder, WritesTheTemperatureColumnWhenTheFirstSampleHasOne)
{
    // A stream with temperatures gets `t,ex,ey,ez,temp_c`; a later sample without one keeps its
    // line with an empty field (nothing recorded is lost), and the reader takes both back.
    const std::string path = test::scratchDir() + "/rec_temp.csv";
    Recorder rec;
    std::string error;
    ASSERT_TRUE(rec.open(path, error, {"unit test"})) << error;
    std::vector<Sample> s(3);
    for (int i = 0; i < 3; ++i) {
        s[static_cast<std::size_t>(i)].t = 0.01 * i;
        s[static_cast<std::size_t>(i)].e = Vec3(i, 2, 16384);
    }
    s[0].temp = 24.5;
    s[2].temp = 24.75;
    rec.append(s.data(), s.size());
    rec.close();
    const std::string text = test::readText(path);
    EXPECT_EQ(text, "# unit test\nt,ex,ey,ez,temp_c\n0,0,2,16384,24.5\n0.01,1,2,16384,\n"
                    "0.02,2,2,16384,24.75\n");
    const CsvReadResult r = readSamplesCsv(path);
    ASSERT_TRUE(r.samples.hasTemperature());
    EXPECT_EQ(r.samples.temp[0], 24.5);
    EXPECT_TRUE(std::isnan(r.samples.temp[1]));
    EXPECT_EQ(r.samples.temp[2], 24.75);
    EXPECT_DOUBLE_EQ(meanTemperature(r.samples, 0, 3), 24.625);

    // A stream without temperature keeps the four columns; a file closed before any sample
    // still has its header.
    Recorder plain;
    ASSERT_TRUE(plain.open(path, error)) << error;
    plain.close();
    EXPECT_EQ(test::readText(path), "t,ex,ey,ez\n");
}

TEST(Recorder, UnwritablePathIsReportedWithThePath)
{
    Recorder rec;
    std::string error;
    EXPECT_FALSE(rec.open("/nonexistent-dir/x.csv", error));
    EXPECT_NE(error.find("/nonexistent-dir/x.csv: cannot open for writing"), std::string::npos)
        << error;
}

TEST(ReplaySource, DeliversEverySampleAndKeepsGaps)
{
    ensureApp();
    const std::string path = test::scratchDir() + "/in.csv";
    test::writeText(path, "t,ex,ey,ez\n0,1,2,3\n0.01,1,2,3\n# gap after t=0.01 reconnect\n"
                          "0.5,4,5,6\n0.51,7,8,9\n");
    ReplaySettings settings;
    settings.path = QString::fromStdString(path);
    settings.speed = 0.0;
    ReplaySource src(settings);
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.state() == SourceState::Finished; }, 10000));
    std::vector<Sample> out;
    src.pull(out);
    src.stop();
    ASSERT_EQ(out.size(), 4u);
    EXPECT_EQ(out[2].t, 0.5);
    EXPECT_EQ(out[2].gap, parse::GapReason::Interval);
    EXPECT_EQ(out[1].gap, parse::GapReason::None);
    EXPECT_EQ(out[3].e, Vec3(7, 8, 9));
    EXPECT_EQ(src.health().parser.gaps, 1u);
}

TEST(ReplaySource, BadFileFailsWithTheReadersMessage)
{
    ensureApp();
    ReplaySettings settings;
    settings.path = QString::fromStdString(test::scratchDir() + "/missing.csv");
    ReplaySource src(settings);
    QString fault;
    QObject::connect(&src, &SampleSource::faultReported, &src,
                     [&](const QString &m) { fault = m; });
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !fault.isEmpty(); }, 10000));
    EXPECT_EQ(src.state(), SourceState::Failed);
    EXPECT_TRUE(fault.contains(QStringLiteral("missing.csv: cannot open"))) << fault.toStdString();
    src.stop();
}

TEST(SerialSource, OpenFailuresSayWhatToDo)
{
    const QString denied =
        openFailureMessage(QStringLiteral("/dev/ttyUSB0"), QSerialPort::PermissionError, {});
    EXPECT_TRUE(denied.contains(QStringLiteral("dialout"))) << denied.toStdString();
    EXPECT_TRUE(denied.contains(QStringLiteral("/dev/ttyUSB0")));
    ensureApp();
    SerialSource src(serialFor("/dev/accelcal-no-such-port", 100));
    std::atomic<int> faults{0};
    QString message;
    QObject::connect(&src, &SampleSource::faultReported, &src, [&](const QString &m) {
        ++faults;
        message = m;
    });
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.state() == SourceState::Failed; }, 10000));
    ASSERT_TRUE(QTest::qWaitFor([&] { return faults > 0; }, 2000));
    src.stop();
    EXPECT_EQ(faults, 1);
    EXPECT_TRUE(message.contains(QStringLiteral("no such device"))) << message.toStdString();
}

TEST(SerialSource, PermissionDeniedMentionsDialout)
{
    if (::geteuid() == 0)
        GTEST_SKIP() << "root opens any device; the message itself is checked above";
    ensureApp();
    PtyEndpoint pty;
    std::string error;
    ASSERT_TRUE(pty.open({}, error)) << error;
    ASSERT_EQ(::chmod(pty.slavePath().c_str(), 0), 0);
    SerialSource src(serialFor(pty.slavePath(), 100));
    QString message;
    QObject::connect(&src, &SampleSource::faultReported, &src,
                     [&](const QString &m) { message = m; });
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !message.isEmpty(); }, 10000));
    src.stop();
    EXPECT_TRUE(message.contains(QStringLiteral("dialout"))) << message.toStdString();
}

TEST(SerialSource, PtyEndToEndExactCounterLosesNothing)
{
    ensureApp();
    const std::string link = test::scratchDir() + "/dev-e2e";
    FakeDevice dev(link, 1000.0);
    dev.plug();
    Recorder rec;
    std::string error;
    ASSERT_TRUE(rec.open(test::scratchDir() + "/e2e.csv", error)) << error;
    SerialSource src(serialFor(link, 1000.0));
    src.setRecorder(&rec);
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.state() == SourceState::Streaming; }, 10000));
    std::vector<Sample> live;
    std::atomic<bool> done{false};
    std::thread device([&] {
        dev.stream(3.0);
        done = true;
    });
    while (!done) {
        QTest::qWait(33); // the GUI's pull rate
        src.pull(live);
    }
    device.join();
    EXPECT_TRUE(QTest::qWaitFor([&] { return src.health().parser.samples >= 2999; }, 5000));
    src.stop();
    src.pull(live);
    rec.close();
    const SourceHealth h = src.health();
    // 3000 lines sent; the first one is the possible fragment after opening.
    EXPECT_EQ(h.parser.samples, 2999u);
    EXPECT_EQ(h.parser.count(parse::ErrorKind::PartialFirstLine), 1u);
    EXPECT_EQ(h.parser.errorTotal(), 1u) << h.parser.errorSummary();
    EXPECT_EQ(h.parser.gaps, 0u);
    EXPECT_EQ(h.ringDropped, 0u);
    ASSERT_EQ(live.size(), 2999u);
    std::vector<double> t;
    for (const Sample &s : live)
        t.push_back(s.t);
    expectContiguous(t, 0.001, 0);
    const CsvReadResult file = readSamplesCsv(test::scratchDir() + "/e2e.csv");
    EXPECT_EQ(file.samples.t, t);
    EXPECT_TRUE(file.samples.gaps.empty());
}

TEST(SerialSource, UnplugReplugReportsOnceReconnectsAndMarksOneGap)
{
    ensureApp();
    RecordedFakeDevice d("unplug");
    std::atomic<int> faults{0};
    QObject::connect(
        &d.src, &SampleSource::faultReported, &d.src, [&](const QString &) { ++faults; },
        Qt::DirectConnection);
    ASSERT_TRUE(d.start());
    d.dev.unplug();
    ASSERT_TRUE(QTest::qWaitFor([&] { return d.src.state() == SourceState::Reconnecting; }, 5000));
    d.dev.skip(2.0);
    ASSERT_TRUE(d.replugAndStop(true));
    const SourceHealth h = d.src.health();
    EXPECT_EQ(faults, 1);
    EXPECT_EQ(h.faults, 1u);
    EXPECT_EQ(h.reconnects, 1u);
    EXPECT_EQ(h.parser.gaps, 1u);
    const CsvReadResult file = readSamplesCsv(d.csv);
    ASSERT_EQ(file.samples.gaps.size(), 1u);
    expectContiguous(file.samples.t, 0.005, 1);
    // Both sides of the outage are there, whole: the first second, and the 1.5 s streamed
    // after the reconnect (less the line the reopening may have cut).
    const std::size_t after = file.samples.lowerBound(file.samples.gaps[0] + 1e-9);
    EXPECT_GE(after, 199u);
    EXPECT_GE(file.samples.size() - after, 299u);
}

TEST(SerialSource, ADeviceRestartedDuringAnOutageKeepsTheOutagesLengthOnTheTimeAxis)
{
    // The device is unplugged, restarted (its clock back to zero) and plugged in again: the
    // recording's time must go on by the host time that passed, not by one sample period.
    ensureApp();
    RecordedFakeDevice d("restart");
    ASSERT_TRUE(d.start());
    const auto unplugged = Clock::now();
    d.dev.unplug();
    d.dev.restart(2.0);
    const double outOfPort = std::chrono::duration<double>(Clock::now() - unplugged).count();
    ASSERT_TRUE(d.replugAndStop());
    const CsvReadResult file = readSamplesCsv(d.csv);
    ASSERT_EQ(file.samples.gaps.size(), 1u);
    const std::vector<double> &t = file.samples.t;
    const std::size_t after = file.samples.lowerBound(file.samples.gaps[0] + 1e-9);
    ASSERT_GT(after, 0u);
    ASSERT_LT(after, t.size());
    // The host's outage: unplugged, plus the samples the device sent before the port was read
    // again (the device streamed 1.5 s from its restart; what is missing of it was not read).
    const double unread = 1.5 - 0.005 * static_cast<double>(t.size() - after);
    const double outage = outOfPort + unread;
    const double gap = t[after] - t[after - 1];
    EXPECT_NEAR(gap, outage, 0.3 * outage) << "unplugged " << outOfPort << " s, unread " << unread;
    expectContiguous(std::vector<double>(t.begin() + static_cast<long>(after), t.end()), 0.005, 0);
}

TEST(RecordVerb, KillNineKeepsWhatTheIntervalWroteAndLeavesAReadableFile)
{
    // What a kill -9 may lose is what the recorder had not written yet: at most one flush
    // interval's lines (checked above on a clock of the test's own; how many samples that is
    // here would depend on the machine's load). This checks the process: `record` writes
    // without being asked (no trial completes, nothing is closed), and a kill keeps all it
    // wrote, in a file that reads back whole.
    ensureApp();
    const std::string link = test::scratchDir() + "/dev-kill";
    const std::string csv = test::scratchDir() + "/killed.csv";
    FakeDevice dev(link, 1000.0);
    dev.plug();
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::execl(ACCELCAL_EXE, ACCELCAL_EXE, "record", "--port", link.c_str(), "--time-unit", "us",
                "--rate", "1000", "--seconds", "60", "--quiet", "-o", csv.c_str(),
                static_cast<char *>(nullptr));
        ::_exit(127);
    }
    std::thread device([&] { dev.stream(30.0); });
    // Let it record for a while (however slow the start under sanitizers), then pause the
    // device: all it sent must reach the file with the recorder asked nothing, and with less
    // than kFlushBytes in the whole file the size rule cannot be what wrote it.
    const bool recording = QTest::qWaitFor(
        [&] {
            const std::string text = test::readText(csv);
            return std::count(text.begin(), text.end(), '\n') > 1500;
        },
        20000);
    dev.stop();
    device.join();
    const double lastSent = dev.timeOf(dev.sent() - 1);
    const bool written =
        QTest::qWaitFor([&] { return lastRecordedTime(csv) >= lastSent - 1e-7; }, 20000);
    const double lastWritten = lastRecordedTime(csv);
    std::error_code noFile;
    const std::uintmax_t bytesWritten = std::filesystem::file_size(csv, noFile);
    // Streaming again, the process is killed while it records.
    dev.resume();
    device = std::thread([&] { dev.stream(30.0); });
    const bool again =
        QTest::qWaitFor([&] { return lastRecordedTime(csv) > lastSent + 0.2; }, 20000);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    dev.stop();
    device.join();
    ASSERT_TRUE(recording) << "the recorder never wrote 1500 lines";
    ASSERT_TRUE(written) << "the samples sent until t = " << lastSent
                         << " s never reached the file; its last was " << lastWritten;
    EXPECT_LT(bytesWritten, Recorder::kFlushBytes) << noFile.message();
    EXPECT_TRUE(again) << "nothing recorded after the pause";
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
    const CsvReadResult file = readSamplesCsv(csv); // readable: throws on anything malformed
    ASSERT_GT(file.samples.size(), 1500u);
    expectContiguous(file.samples.t, 0.001, 0); // across the pause too: the counter went on
    EXPECT_GE(file.samples.t.back(), lastSent + 0.2 - 1e-7) << "the kill lost what was written";
}

TEST(RecordVerb, UsageAndMissingPortErrors)
{
    // A duration that is no duration (it used to stop at once and replace the output).
    for (const char *seconds : {"inf", "1e16", "0", "-1", "nan"}) {
        const auto bad =
            test::runCli({"record", "--port", "/dev/null", "--seconds", seconds, "-o", "x.csv"});
        EXPECT_EQ(bad.exitCode, 2) << seconds;
        EXPECT_NE(bad.err.find("accelcal record: --seconds"), std::string::npos) << bad.err;
    }
    // A rate that is no rate, and one field for every quantity (t = ex = ey = ez was written).
    for (const char *rate : {"0", "1e-9"}) {
        const auto r = test::runCli(
            {"record", "--port", "p", "--seconds", "1", "--rate", rate, "-o", "x.csv"});
        EXPECT_EQ(r.exitCode, 2) << rate;
        EXPECT_NE(r.err.find("--rate: expected a rate in Hz from 0.1 to 1e6"), std::string::npos)
            << r.err;
    }
    const auto same = test::runCli(
        {"record", "--port", "p", "--seconds", "1", "--columns", "0,0,0,0", "-o", "x.csv"});
    EXPECT_EQ(same.exitCode, 2);
    EXPECT_NE(same.err.find("field 0 is named twice (t and ex)"), std::string::npos) << same.err;
    // A regular file named as the port is named as such (it said "no such device").
    const std::string regular = test::scratchDir() + "/port.txt";
    test::writeText(regular, "t,ex,ey,ez\n");
    const auto file = test::runCli(
        {"record", "--port", regular, "--seconds", "1", "-o", test::scratchDir() + "/r.csv"});
    EXPECT_EQ(file.exitCode, 1);
    EXPECT_NE(file.err.find("it is a regular file, not a serial port"), std::string::npos)
        << file.err;
    const auto cols = test::runCli(
        {"record", "--port", "p", "--seconds", "1", "--columns", "1,2", "-o", "x.csv"});
    EXPECT_EQ(cols.exitCode, 2);
    EXPECT_NE(cols.err.find("--columns"), std::string::npos) << cols.err;
    const std::string out = test::scratchDir() + "/none.csv";
    const auto missing =
        test::runCli({"record", "--port", "/dev/accelcal-missing", "--seconds", "1", "-o", out});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(
        missing.err.find("accelcal record: cannot open /dev/accelcal-missing: no such device"),
        std::string::npos)
        << missing.err;
}

/// Starts `accelcal ARGS...` with stdout and stderr to `outPath`; returns its pid.
pid_t spawnCli(const std::vector<std::string> &args, const std::string &outPath)
{
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::freopen(outPath.c_str(), "w", stdout);
        std::freopen(outPath.c_str(), "a", stderr);
        std::vector<char *> argv{const_cast<char *>(ACCELCAL_EXE)};
        for (const std::string &a : args)
            argv.push_back(const_cast<char *>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(ACCELCAL_EXE, argv.data());
        ::_exit(127);
    }
    return pid;
}

int waitExit(pid_t pid)
{
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool linkExists(const std::string &path)
{
    return std::filesystem::exists(std::filesystem::symlink_status(path));
}

TEST(SimDevice, EveryFormatParsesBackToTheSameSamples)
{
    for (acquire::SimFormat f : {SimFormat::Csv, SimFormat::Arduino, SimFormat::Binary}) {
        SimDeviceOptions o;
        o.rateHz = 500;
        o.format = f;
        o.truth.unitsPerG = 8000; // in int16 range for the binary frames
        SimDevice dev(o);
        std::string bytes;
        dev.produce(1.0, bytes);
        parse::ParserOptions po = parserOptionsFor(f, 500);
        po.skipFirstLine = false;
        parse::StreamParser p(po);
        std::vector<Sample> out;
        p.feed(bytes, out);
        p.finish(out);
        SCOPED_TRACE(static_cast<int>(f));
        EXPECT_EQ(out.size(), 501u); // t = 0 .. 1 s inclusive
        EXPECT_EQ(p.health().errorTotal(), 0u) << p.health().errorSummary();
        EXPECT_EQ(p.health().gaps, 0u);
        ASSERT_FALSE(out.empty());
        EXPECT_NEAR(out.back().t, 1.0, 1e-4);
        // About 1 g: an MPU-6050 may be 3 % off in sensitivity and 80 mg in z offset.
        EXPECT_NEAR(out[10].e.z(), 8000, 0.12 * 8000) << "+z up at rest reads about 1 g";
        // The part's temperature comes along in every format (two decimals in text, the
        // MPU-6050's register in binary frames): 25 °C on the default bench.
        EXPECT_NEAR(out[10].temp, 25.0, 0.01);
    }
    // A warming part, printed as a sketch prints it; a part without a sensor prints none.
    SimDeviceOptions warm;
    warm.bench.temperature = sim::TemperatureProfile{20.0, 40.0, 60.0, 0.0};
    SimDevice dev(warm);
    std::string bytes;
    dev.produce(120.0, bytes);
    EXPECT_EQ(bytes.substr(0, bytes.find('\n')).substr(bytes.find_last_of(',', bytes.find('\n'))),
              ",20.00");
    const std::string last = bytes.substr(bytes.rfind('\n', bytes.size() - 2) + 1);
    EXPECT_NEAR(std::stod(last.substr(last.rfind(',') + 1)), 40.0 - 20.0 * std::exp(-2.0), 0.01)
        << last;
    SimDeviceOptions adxl;
    sim::SensorPreset preset;
    ASSERT_TRUE(sim::sensorPreset("adxl345", preset));
    adxl.truth = preset.truth;
    SimDevice quiet(adxl);
    bytes.clear();
    quiet.produce(0.05, bytes);
    EXPECT_EQ(std::count(bytes.begin(), bytes.begin() + static_cast<long>(bytes.find('\n')), ','),
              3)
        << bytes.substr(0, bytes.find('\n'));
}

TEST(SimDevice, CommandsAreCheckedAndSlidesReportTheCaliper)
{
    SimDeviceOptions opt;
    opt.op = sim::OperatorKind::Plan; // the slide takes the 1.5 s asked for
    opt.bench.caliperSigmaMm = 0.0;
    SimDevice dev(opt);
    EXPECT_TRUE(dev.command("pose up=+x along=+y").ok);
    EXPECT_FALSE(dev.command("pose up=+x along=+x").ok) << "not perpendicular";
    EXPECT_FALSE(dev.command("slide -3").ok);
    EXPECT_FALSE(dev.command("fly 3").ok);
    EXPECT_EQ(dev.command("unplug 2").unplugS, 2.0);
    EXPECT_TRUE(dev.command("slide 150 1.5").ok);
    EXPECT_EQ(dev.takeEvent(), "");
    std::string bytes;
    dev.produce(dev.now() + 2.0, bytes);
    EXPECT_EQ(dev.takeEvent(), "caliper 150.00 mm"); // caliper σ 0 here
    EXPECT_EQ(dev.takeEvent(), "");
}

TEST(SimDevice, TheDefaultGentleHandTakesItsOwnTimeAndTheCaliperIsReadToTheHundredth)
{
    const SimDeviceOptions opt; // an MPU-6050, the gentle operator, a hand-built bench
    SimDevice dev(opt);
    const SimDevice::Reply r = dev.command("slide 150 1.5");
    ASSERT_TRUE(r.ok) << r.text;
    double mm = 0.0, seconds = 0.0;
    ASSERT_EQ(std::sscanf(r.text.c_str(), "slide %lf mm over %lf s", &mm, &seconds), 2) << r.text;
    EXPECT_EQ(mm, 150.0);
    EXPECT_GE(seconds, 0.8); // gentle: 0.8–3 s, whatever was asked
    EXPECT_LE(seconds, 3.0);
    std::string bytes;
    dev.produce(dev.now() + seconds + 0.5, bytes);
    const std::string event = dev.takeEvent();
    ASSERT_EQ(event.rfind("caliper ", 0), 0u) << event;
    EXPECT_NEAR(std::stod(event.substr(8)), 150.0, 0.1); // 0.02 mm 1σ, rounded to 0.01 mm
}

TEST(SimDeviceVerb, OneKilohertzTenSecondsIntoSerialSourceLosesNothing)
{
    ensureApp();
    const std::string link = test::scratchDir() + "/sim-e2e";
    const pid_t pid = spawnCli({"sim-device", "--rate", "1000", "--link", link, "--seconds", "25"},
                               test::scratchDir() + "/sim.out");
    ASSERT_TRUE(QTest::qWaitFor([&] { return linkExists(link); }, 20000));
    SerialSource src(serialFor(link, 1000.0));
    src.start();
    std::vector<Sample> live;
    const auto end = Clock::now() + std::chrono::seconds(10);
    while (Clock::now() < end) {
        QTest::qWait(33);
        src.pull(live);
    }
    src.stop();
    src.pull(live);
    ::kill(pid, SIGTERM);
    EXPECT_EQ(waitExit(pid), 0);
    const SourceHealth h = src.health();
    ASSERT_GT(live.size(), 9000u);
    EXPECT_EQ(h.parser.errorTotal(), h.parser.count(parse::ErrorKind::PartialFirstLine))
        << h.parser.errorSummary();
    EXPECT_EQ(h.parser.gaps, 0u);
    EXPECT_EQ(h.ringDropped, 0u);
    // Device timestamps (µs counter, 5 µs jitter): every step one period, none missing or doubled.
    for (std::size_t i = 1; i < live.size(); ++i) {
        const double dt = live[i].t - live[i - 1].t;
        ASSERT_GT(dt, 0.0005) << i;
        ASSERT_LT(dt, 0.0015) << i;
    }
}

TEST(SimDeviceVerb, UnplugCommandGivesOneReportAReconnectAndOneMarkedGap)
{
    ensureApp();
    const std::string link = test::scratchDir() + "/sim-unplug";
    const std::string out = test::scratchDir() + "/sim.out";
    const std::string csv = test::scratchDir() + "/unplug.csv";
    const pid_t pid =
        spawnCli({"sim-device", "--rate", "200", "--link", link, "--seconds", "30"}, out);
    ASSERT_TRUE(QTest::qWaitFor([&] { return linkExists(link); }, 20000));
    Recorder rec;
    std::string error;
    ASSERT_TRUE(rec.open(csv, error)) << error;
    SerialSource src(serialFor(link, 200.0));
    src.setRecorder(&rec);
    std::atomic<int> faults{0};
    QObject::connect(
        &src, &SampleSource::faultReported, &src, [&](const QString &) { ++faults; },
        Qt::DirectConnection);
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.health().parser.samples > 100; }, 10000));
    src.sendToDevice("slide 100 0.5\nunplug 2\n");
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.health().faults == 1; }, 10000));
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.health().reconnects == 1; }, 10000));
    const std::uint64_t after = src.health().parser.samples;
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.health().parser.samples > after + 100; }, 10000));
    src.stop();
    rec.close();
    ::kill(pid, SIGTERM);
    EXPECT_EQ(waitExit(pid), 0);
    EXPECT_EQ(faults, 1);
    const CsvReadResult file = readSamplesCsv(csv);
    ASSERT_EQ(file.samples.gaps.size(), 1u);
    std::size_t jumps = 0;
    for (std::size_t i = 1; i < file.samples.size(); ++i)
        jumps += file.samples.t[i] - file.samples.t[i - 1] > 0.0075 ? 1 : 0;
    EXPECT_EQ(jumps, 1u);
    const std::string log = test::readText(out);
    EXPECT_NE(log.find("unplug 2"), std::string::npos) << log;
    std::size_t plugs = 0;
    for (std::size_t at = log.find("device /dev/"); at != std::string::npos;
         at = log.find("device /dev/", at + 1))
        ++plugs;
    EXPECT_EQ(plugs, 2u) << log; // plugged at start and again after the unplug
    EXPECT_NE(log.find("slide 100.00 mm"), std::string::npos) << log;
}

/// `accelcal sim-device` with no options but --link, for the record tests below.
class SimDeviceProcess
{
public:
    explicit SimDeviceProcess(const std::string &link)
        : m_pid(spawnCli({"sim-device", "--link", link, "--seconds", "60"},
                         test::scratchDir() + "/sim-device.out"))
    {
    }
    ~SimDeviceProcess()
    {
        ::kill(m_pid, SIGTERM);
        waitExit(m_pid);
    }

private:
    pid_t m_pid;
};

TEST(SerialSource, TheFirmwaresLinesIdentifyTheDeviceInTheRecordingAndReportItsErrorsOnce)
{
    ensureApp();
    const std::string link = test::scratchDir() + "/dev-identified";
    const std::string csv = test::scratchDir() + "/identified.csv";
    FakeDevice dev(link, 200.0);
    dev.plug();
    Recorder rec;
    std::string error;
    ASSERT_TRUE(rec.open(csv, error)) << error;
    SerialSource src(serialFor(link, 200.0));
    src.setRecorder(&rec);
    QStringList states, faults;
    QObject::connect(&src, &SampleSource::stateChanged, &src,
                     [&](SourceState, const QString &m) { states << m; });
    QObject::connect(&src, &SampleSource::faultReported, &src,
                     [&](const QString &m) { faults << m; });
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.state() == SourceState::Streaming; }, 10000));
    const std::string id = "#accelcal-id part=adxl345 range_g=16 lsb_per_g=256 odr_hz=200 "
                           "fw=1.0.0 columns=t_us,ex,ey,ez\n";
    std::thread device([&] {
        // An error, repeated as the firmware does until the part answers, then the start. The
        // first is read alone and the others with the identification that follows them (as a
        // loaded machine splits the reads): still said once.
        const std::string errorLine =
            "#accelcal-error no ADXL345 at I2C address 0x53: DEVID (0x00) "
            "read 0x00, expected 0xE5\n";
        dev.say(errorLine);
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        dev.say(errorLine + errorLine + "#accelcal-id part=adxl345 lsb_per_g=oops odr_hz=200\n" +
                id);
        dev.stream(0.5);
        dev.say(id); // repeated for a late listener: announced once
        dev.say("#accelcal-dropped total=4\n");
        dev.stream(0.5);
    });
    device.join();
    EXPECT_TRUE(QTest::qWaitFor([&] { return src.health().parser.samples >= 199; }, 5000));
    // The worker's signals arrive queued: let them.
    EXPECT_TRUE(QTest::qWaitFor(
        [&] { return faults.size() >= 2 && !states.filter(QStringLiteral("device: ")).isEmpty(); },
        5000));
    QTest::qWait(50);
    src.stop();
    rec.close();
    const SourceHealth h = src.health();
    ASSERT_TRUE(h.parser.device.identified);
    EXPECT_EQ(h.parser.device.identity.part, "adxl345");
    EXPECT_EQ(h.parser.device.identityLines, 2u);
    EXPECT_EQ(h.parser.device.errorLines, 3u);
    EXPECT_EQ(h.parser.device.droppedTotal, 4u);
    EXPECT_EQ(h.parser.errorTotal(), 0u) << h.parser.errorSummary(); // device lines are no errors
    EXPECT_EQ(states.filter(QStringLiteral("device: ")).size(), 1)
        << states.join('|').toStdString();
    EXPECT_TRUE(states.contains(
        QStringLiteral("device: adxl345, ±16 g, 256 counts/g, 200 Hz, firmware 1.0.0")))
        << states.join('|').toStdString();
    EXPECT_EQ(faults.filter(QStringLiteral("the device says: no ADXL345")).size(), 1)
        << faults.join('|').toStdString();
    EXPECT_EQ(faults
                  .filter(QStringLiteral("a line from the device could not be read: "
                                         "identification line: lsb_per_g: must be a number"))
                  .size(),
              1)
        << faults.join('|').toStdString();
    // The recording keeps the identification before the samples that followed it.
    const std::string text = test::readText(csv);
    const std::size_t comment =
        text.find("# device part=adxl345 range_g=16 lsb_per_g=256 odr_hz=200 fw=1.0.0 "
                  "columns=t_us,ex,ey,ez\n");
    ASSERT_NE(comment, std::string::npos) << text.substr(0, 300);
    EXPECT_LT(comment, text.find("t,ex,ey,ez\n"));
    EXPECT_EQ(text.find("# device", comment + 1), std::string::npos) << "announced twice";
    const CsvReadResult file = readSamplesCsv(csv);
    ASSERT_TRUE(file.device.has_value());
    EXPECT_EQ(file.device->lsbPerG, 256.0);
    EXPECT_EQ(file.device->odrHz, 200.0);
    EXPECT_EQ(file.samples.size(), h.parser.samples);
}

TEST(SerialSource, WhileTheClockUnitIsDetectedTheDevicesLinesAreNotHeldBack)
{
    // The default settings detect the device clock's unit from the first half second of
    // samples, holding them back meanwhile. A firmware that finds no sensor prints only its
    // error line: it is reported at once, not after samples that never come. An
    // identification naming its clock (columns=t_us,...) decides the unit without waiting.
    ensureApp();
    const std::string link = test::scratchDir() + "/dev-detect";
    FakeDevice dev(link, 200.0);
    dev.plug();
    SerialSettings settings = serialFor(link, 0.0);
    settings.detectTimeUnit = true;
    settings.parser.timeUnit = parse::TimeUnit::Seconds; // what detection replaces
    SerialSource src(settings);
    QStringList faults, states;
    QObject::connect(&src, &SampleSource::faultReported, &src,
                     [&](const QString &m) { faults << m; });
    QObject::connect(&src, &SampleSource::stateChanged, &src,
                     [&](SourceState, const QString &m) { states << m; });
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.state() == SourceState::Streaming; }, 10000));
    dev.say("#accelcal-error no MPU-6050 at I2C address 0x68: the I2C bus does not answer\n");
    EXPECT_TRUE(QTest::qWaitFor([&] { return !faults.isEmpty(); }, 3000))
        << "the error line waited for samples";
    dev.say("#accelcal-id part=mpu6050 lsb_per_g=16384 odr_hz=200 columns=t_us,ex,ey,ez\n");
    dev.say("1000000,1,2,3\n1005000,1,2,3\n");
    EXPECT_TRUE(QTest::qWaitFor(
        [&] {
            return states.contains(QStringLiteral(
                "device clock in microseconds (the device's identification says so)"));
        },
        3000))
        << states.join('|').toStdString();
    EXPECT_TRUE(QTest::qWaitFor([&] { return src.health().parser.samples >= 1; }, 3000));
    src.stop();
    EXPECT_EQ(src.health().timeUnit, parse::TimeUnit::Microseconds);
    EXPECT_EQ(faults.filter(QStringLiteral("the device says: no MPU-6050")).size(), 1)
        << faults.join('|').toStdString();
}

TEST(RecordVerb, WithNoOptionsItAgreesWithSimDeviceAndKeepsEverySample)
{
    ensureApp();
    const std::string link = test::scratchDir() + "/sim-defaults";
    const std::string csv = test::scratchDir() + "/defaults.csv";
    SimDeviceProcess device(link);
    ASSERT_TRUE(QTest::qWaitFor([&] { return linkExists(link); }, 20000));
    const auto r = test::runCli({"record", "--port", link, "--seconds", "4", "-o", csv});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("device clock: microseconds (detected"), std::string::npos) << r.out;
    const CsvReadResult file = readSamplesCsv(csv);
    ASSERT_GT(file.samples.size(), 100u) << r.out << r.err;
    // The simulated device's own rate, from its timestamps: every sample it sent is there.
    const double span = file.samples.t.back() - file.samples.t.front();
    const double period = span / static_cast<double>(file.samples.size() - 1);
    EXPECT_GT(span, 3.0) << r.out; // the detection holds samples back, it does not drop them
    // sim-device's default rate is 100 Hz: a period within 1 % of 10 ms means >= 99 % kept.
    EXPECT_NEAR(period, 0.01, 0.0001) << file.samples.size() << " samples over " << span << " s";
    EXPECT_TRUE(file.samples.gaps.empty());
}

TEST(RecordVerb, KeepingFewerThanHalfTheSamplesFailsWithTheReasonAndTheFix)
{
    ensureApp();
    const std::string link = test::scratchDir() + "/sim-seconds";
    const std::string csv = test::scratchDir() + "/seconds.csv";
    SimDeviceProcess device(link);
    ASSERT_TRUE(QTest::qWaitFor([&] { return linkExists(link); }, 20000));
    const auto r = test::runCli(
        {"record", "--port", link, "--time-unit", "s", "--seconds", "3", "--quiet", "-o", csv});
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("lines rejected as time jumps: the timestamps look like microseconds "
                         "(use --time-unit us)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("samples kept"), std::string::npos) << r.err;
}

TEST(RecordVerb, AFailedStartLeavesAnEarlierRecordingUntouched)
{
    ensureApp();
    const std::string dir = test::scratchDir();
    const std::string earlier = "# an earlier recording\nt,ex,ey,ez\n0,1,2,3\n0.01,1,2,3\n";
    const std::string csv = dir + "/existing.csv";
    test::writeText(csv, earlier);
    // The port does not open.
    const auto missing =
        test::runCli({"record", "--port", dir + "/no-such-port", "--seconds", "1", "-o", csv});
    EXPECT_EQ(missing.exitCode, 1) << missing.err;
    EXPECT_EQ(test::readText(csv), earlier);
    EXPECT_FALSE(std::filesystem::exists(csv + ".part"));
    // The port opens but no valid sample arrives.
    const std::string link = dir + "/silent";
    FakeDevice silent(link, 100.0);
    silent.plug();
    const auto quiet = test::runCli({"record", "--port", link, "--seconds", "1", "-o", csv});
    EXPECT_EQ(quiet.exitCode, 1);
    EXPECT_NE(quiet.err.find("no valid sample from " + link), std::string::npos) << quiet.err;
    EXPECT_NE(quiet.err.find("existing.csv was not touched"), std::string::npos) << quiet.err;
    EXPECT_EQ(test::readText(csv), earlier);
    EXPECT_FALSE(std::filesystem::exists(csv + ".part"));
}

TEST(SerialSource, InputWaitingInThePortAtOpenIsDiscarded)
{
    ensureApp();
    const std::string link = test::scratchDir() + "/stale";
    PtyEndpoint pty;
    std::string error;
    ASSERT_TRUE(pty.open(link, error)) << error;
    // What the device printed before anyone listened: 0.1 s of old samples.
    std::string old;
    for (int k = 1; k <= 100; ++k)
        old += std::to_string(k * 1000) + ",1,2,3\n";
    ASSERT_EQ(pty.write(old.data(), old.size()), old.size());
    SerialSource src(serialFor(link, 1000.0));
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.state() == SourceState::Streaming; }, 10000));
    std::string fresh;
    for (int k = 0; k < 200; ++k)
        fresh += std::to_string(5'000'000 + k * 1000) + ",4,5,6\n";
    ASSERT_EQ(pty.write(fresh.data(), fresh.size()), fresh.size());
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.health().parser.samples >= 199; }, 10000));
    src.stop();
    std::vector<Sample> live;
    src.pull(live);
    ASSERT_FALSE(live.empty());
    EXPECT_EQ(live.front().e, Vec3(4, 5, 6))
        << "an old sample was recorded: t = " << live.front().t;
    EXPECT_EQ(src.health().parser.samples, 199u) << src.health().parser.errorSummary();
    EXPECT_EQ(src.health().parser.count(parse::ErrorKind::TimeJump), 0u);
}

TEST(SerialSource, DetectedTimeUnitLosesNoSample)
{
    ensureApp();
    const std::string link = test::scratchDir() + "/detect";
    FakeDevice dev(link, 500.0);
    dev.plug();
    SerialSettings s = serialFor(link, 0.0);
    s.parser.timeUnit = parse::TimeUnit::Seconds; // wrong on purpose: detection must override
    s.detectTimeUnit = true;
    SerialSource src(s);
    src.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.state() == SourceState::Streaming; }, 10000));
    dev.stream(2.0);
    ASSERT_TRUE(QTest::qWaitFor([&] { return src.health().parser.samples >= 999; }, 10000));
    src.stop();
    const SourceHealth h = src.health();
    EXPECT_TRUE(h.timeUnitDetected);
    EXPECT_EQ(h.timeUnit, parse::TimeUnit::Microseconds);
    EXPECT_NEAR(h.clockTicksPerSecond / 1e6, 1.0, 0.2);
    EXPECT_EQ(h.parser.samples, 999u) << h.parser.errorSummary();
    EXPECT_EQ(h.parser.errorTotal(), 1u) << h.parser.errorSummary(); // the first fragment
}

} // namespace tst_acquire
