// accelcal record: stream a serial device into a crash-safe samples CSV.
#include "app/acquire_options.h"
#include "app/cli.h"

#include "adapters/acquire/recorder.h"
#include "adapters/acquire/sample_source.h"
#include "core/io/output_file.h"
#include "core/parse/clock_unit.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <limits>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("record");
std::atomic<bool> g_interrupted{false};

extern "C" void onInterrupt(int)
{
    g_interrupted = true;
}

QString errorsLine(const parse::ParserHealth &h)
{
    return QString::fromStdString(h.errorSummary());
}

QString progressLine(double elapsed, const acquire::SourceHealth &h)
{
    return QStringLiteral("record: %1 s, %2 samples, %3 samples/s, %4 B/s%5, %6 gaps, errors: %7\n")
        .arg(elapsed, 0, 'f', 1)
        .arg(h.parser.samples)
        .arg(h.samplesPerSecond, 0, 'f', 1)
        .arg(h.bytesPerSecond, 0, 'f', 0)
        .arg(h.nearLinkLimit ? QStringLiteral(" (near the baud limit!)") : QString())
        .arg(h.parser.gaps)
        .arg(errorsLine(h.parser));
}

QString clockLine(const acquire::SourceHealth &h)
{
    if (h.parser.hostClock)
        return {};
    const QString unit = QString::fromLatin1(parse::longName(h.timeUnit));
    if (!h.timeUnitDetected)
        return QStringLiteral("device clock: %1 (--time-unit)\n").arg(unit);
    QString s = QStringLiteral("device clock: %1 (detected: %2 ticks per second of arrival "
                               "time; --time-unit overrides)\n")
                    .arg(unit)
                    .arg(h.clockTicksPerSecond, 0, 'g', 3);
    if (!h.timeUnitPlausible)
        s += QStringLiteral("warning: that is far from 1, 1e3 or 1e6 per second: check the "
                            "device's clock and give --time-unit\n");
    return s;
}

/// Why most samples were refused, and what to do about it.
QString lowYieldReason(const acquire::SourceHealth &h)
{
    using K = parse::ErrorKind;
    const parse::ParserHealth &p = h.parser;
    const std::uint64_t time = acquire::refusedTimeLines(p);
    const std::uint64_t text = p.count(K::TornLine) + p.count(K::ColumnCount) +
                               p.count(K::NonNumeric) + p.count(K::NonFinite);
    const std::uint64_t frames = p.count(K::BadFrame);
    if (time >= text && time >= frames) {
        QString s = QStringLiteral("%1 lines rejected as time jumps").arg(time);
        bool plausible = false;
        const parse::TimeUnit guess =
            parse::ClockUnitProbe::nearestUnit(h.clockTicksPerSecond, plausible);
        if (h.clockTicksPerSecond > 0.0 && plausible && guess != h.timeUnit)
            return s + QStringLiteral(": the timestamps look like %1 (use --time-unit %2)")
                           .arg(QString::fromLatin1(parse::longName(guess)),
                                QString::fromLatin1(parse::shortName(guess)));
        return s + QStringLiteral(": the device clock is not steady in %1; check --time-unit "
                                  "(detect, s, ms, us) or record without timestamps "
                                  "(--columns -,0,1,2 --rate HZ)")
                       .arg(QString::fromLatin1(parse::longName(h.timeUnit)));
    }
    if (text >= frames)
        return QStringLiteral("%1 lines rejected (%2): check --baud, --format and --columns")
            .arg(text)
            .arg(errorsLine(p));
    return QStringLiteral("%1 frames with a bad checksum: check --baud, --checksum and "
                          "--byte-order")
        .arg(frames);
}

QString summary(const QString &path, double seconds, const acquire::SourceHealth &h,
                const acquire::Recorder &rec)
{
    const double rate = h.parser.periodS > 0.0 ? 1.0 / h.parser.periodS : 0.0;
    QString s = QStringLiteral("recorded %1 samples in %2 s to %3\n")
                    .arg(rec.samplesWritten())
                    .arg(seconds, 0, 'f', 1)
                    .arg(path);
    s += QStringLiteral("rate: %1 Hz (device clock)%2\n")
             .arg(rate, 0, 'f', 2)
             .arg(h.parser.hostClock ? QStringLiteral(" -- no device timestamps: times come from "
                                                      "the nominal rate; host arrival time is "
                                                      "not a clock")
                                     : QString());
    s += clockLine(h);
    s += QStringLiteral("gaps: %1 (marked in the file)\n").arg(rec.gapsWritten());
    s += QStringLiteral("errors: %1\n").arg(errorsLine(h.parser));
    const parse::DeviceStatus &d = h.parser.device;
    if (d.identified)
        s += QStringLiteral("device: %1\n").arg(QString::fromStdString(d.identity.describe()));
    if (d.droppedTotal > 0)
        s += QStringLiteral("dropped by the device: %1 samples (it could not send them in "
                            "time: a lower rate or a higher baud keeps up)\n")
                 .arg(d.droppedTotal);
    s += QStringLiteral("port faults: %1, reconnects: %2\n").arg(h.faults).arg(h.reconnects);
    return s;
}

int runRecord(const QStringList &args)
{
    QCommandLineParser parser;
    cli::addSerialOptions(parser);
    cli::addParserOptions(parser);
    parser.addOption(QCommandLineOption(QStringLiteral("seconds"),
                                        QStringLiteral("How long to record, host time (at most "
                                                       "30 days). Without it: until Ctrl-C or "
                                                       "SIGTERM, which finish the file cleanly."),
                                        QStringLiteral("S")));
    parser.addOption(QCommandLineOption(QStringList{QStringLiteral("o"), QStringLiteral("output")},
                                        QStringLiteral("The samples CSV to write."),
                                        QStringLiteral("FILE")));
    parser.addOption(
        QCommandLineOption(QStringLiteral("quiet"), QStringLiteral("No progress lines.")));
    int code = 0;
    if (!cli::parseArgs(parser, kVerb, args, code))
        return code;
    acquire::SerialSettings settings;
    QString why;
    if (!cli::readSerialOptions(parser, settings, why) ||
        !cli::readParserOptions(parser, settings.parser, why, &settings.detectTimeUnit))
        return cli::fail(kVerb, why, cli::BadInput);
    constexpr double kMaxSeconds = 30.0 * 86400.0;
    double seconds = std::numeric_limits<double>::infinity(); // until Ctrl-C or SIGTERM
    if (!cli::realOption(parser, QStringLiteral("seconds"), {0.0, kMaxSeconds, true, false},
                         seconds, why))
        return cli::fail(kVerb, why, cli::BadInput);
    if (!parser.isSet(QStringLiteral("output")))
        return cli::fail(kVerb, QStringLiteral("-o FILE is required"), cli::BadInput);
    const QString output = parser.value(QStringLiteral("output"));

    // A file is written beside its target (a link's target: the link stays) and moved into place
    // at the first sample: a port that does not open or a device that sends nothing never costs
    // an earlier recording of the same name, which also keeps its mode. A device or FIFO named
    // as the output is written directly (core/io/output_file.h).
    OutputTarget where;
    std::string error;
    if (!resolveOutput(output.toStdString(), where, error))
        return cli::fail(kVerb, QString::fromStdString(error), cli::BadInput);
    const bool stream = where.kind == OutputTarget::Kind::Stream;
    const std::string target = where.path;
    const std::string partial = stream ? target : target + ".part";
    acquire::Recorder recorder;
    const int keepMode =
        where.kind == OutputTarget::Kind::RegularFile ? static_cast<int>(where.mode) : -1;
    if (!recorder.open(partial, error, {"accelcal record from " + settings.port.toStdString()},
                       keepMode))
        return cli::fail(kVerb, QString::fromStdString(error), cli::Failure);
    bool inPlace = stream;
    const auto discardPartial = [&] {
        recorder.close();
        if (!stream)
            std::remove(partial.c_str());
    };

    acquire::SerialSource source(settings);
    source.setRecorder(&recorder);
    const bool quiet = parser.isSet(QStringLiteral("quiet"));
    QObject::connect(&source, &acquire::SampleSource::faultReported, &source, [](const QString &m) {
        cli::err(QStringLiteral("accelcal record: ") + m + "\n");
    });
    QObject::connect(&source, &acquire::SampleSource::stateChanged, &source,
                     [quiet](acquire::SourceState s, const QString &m) {
                         if (!quiet && s == acquire::SourceState::Streaming && !m.isEmpty())
                             cli::err(QStringLiteral("record: ") + m + "\n");
                     });
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);

    QEventLoop loop;
    QElapsedTimer clock;
    clock.start();
    QTimer poll;
    std::vector<acquire::Sample> live;
    live.reserve(1 << 16);
    qint64 lastProgress = 0;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        live.clear();
        source.pull(live); // the live view of a GUI; here only drained
        if (!inPlace && recorder.samplesWritten() > 0) {
            recorder.flush();
            if (!recorder.moveTo(target, error)) {
                cli::err(QStringLiteral("accelcal record: ") + QString::fromStdString(error) +
                         "\n");
                loop.quit();
                return;
            }
            inPlace = true;
        }
        const qint64 ms = clock.elapsed();
        if (source.state() == acquire::SourceState::Failed || g_interrupted ||
            static_cast<double>(ms) >= seconds * 1000.0) {
            loop.quit();
            return;
        }
        if (!quiet && ms - lastProgress >= 1000) {
            lastProgress = ms;
            cli::err(progressLine(static_cast<double>(ms) / 1000.0, source.health()));
        }
    });
    poll.start(33);
    source.start();
    loop.exec();
    source.stop();
    const acquire::SourceHealth h = source.health();
    const double elapsed = static_cast<double>(clock.elapsed()) / 1000.0;
    if (!inPlace && recorder.samplesWritten() > 0 && !recorder.failed() &&
        !recorder.moveTo(target, error))
        return cli::fail(kVerb, QString::fromStdString(error), cli::Failure);
    inPlace = inPlace || recorder.samplesWritten() > 0;
    if (!inPlace) {
        discardPartial();
        if (h.state == acquire::SourceState::Failed)
            return cli::Failure; // the fault was reported; the output was not touched
        if (h.parser.device.errorLines > 0)
            return cli::fail(kVerb,
                             QStringLiteral("no valid sample from %1 in %2 s: the device says: "
                                            "%3; %4 was not touched")
                                 .arg(settings.port)
                                 .arg(elapsed, 0, 'f', 1)
                                 .arg(QString::fromStdString(h.parser.device.lastError), output),
                             cli::Failure);
        return cli::fail(kVerb,
                         QStringLiteral("no valid sample from %1 in %2 s (%3 lines, errors: %4); "
                                        "%5 was not touched. Is the device printing, at %6 baud?")
                             .arg(settings.port)
                             .arg(elapsed, 0, 'f', 1)
                             .arg(h.parser.lines)
                             .arg(errorsLine(h.parser), output)
                             .arg(settings.baud),
                         cli::Failure);
    }
    recorder.close();
    if (h.state == acquire::SourceState::Failed)
        return cli::Failure; // the fault was reported
    if (recorder.failed())
        return cli::fail(kVerb, QString::fromStdString(recorder.errorText()), cli::Failure);
    cli::out(summary(output, elapsed, h, recorder));
    const std::uint64_t delivered = h.parser.samples + acquire::refusedSampleLines(h.parser);
    if (acquire::keepsTooFewSamples(h.parser, 1))
        return cli::fail(kVerb,
                         QStringLiteral("only %1 of %2 samples kept: %3")
                             .arg(h.parser.samples)
                             .arg(delivered)
                             .arg(lowYieldReason(h)),
                         cli::Failure);
    return cli::Ok;
}

} // namespace

ACCELCAL_VERB(record, "record", "stream a serial device into a crash-safe samples CSV", runRecord);
