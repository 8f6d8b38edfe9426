// accelcal sim-device: a virtual serial device (openpty) streaming the core simulator in real
// time, scriptable with text commands written to the port.
#include "app/cli.h"
#include "app/sim_part_options.h"

#include "adapters/acquire/pty_endpoint.h"
#include "adapters/acquire/sim_device.h"

#include <QElapsedTimer>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

using namespace accelcal;

namespace {

const QString kVerb = QStringLiteral("sim-device");
std::atomic<bool> g_stop{false};

extern "C" void onStop(int)
{
    g_stop = true;
}

bool numberArg(const QCommandLineParser &p, const char *name, double lo, double hi, double &out,
               QString &why)
{
    const QString text = p.value(QString::fromLatin1(name));
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !(v >= lo && v <= hi)) {
        why = QStringLiteral("--%1: expected a number from %2 to %3, got '%4'")
                  .arg(QString::fromLatin1(name))
                  .arg(lo)
                  .arg(hi)
                  .arg(text);
        return false;
    }
    out = v;
    return true;
}

class DeviceLoop
{
public:
    DeviceLoop(acquire::SimDevice &dev, std::string link) : m_dev(dev), m_link(std::move(link)) {}

    bool plug()
    {
        std::string error;
        if (!m_pty.open(m_link, error)) {
            cli::fail(kVerb, QString::fromStdString(error), cli::Failure);
            return false;
        }
        cli::out(QStringLiteral("device %1\n").arg(QString::fromStdString(m_pty.slavePath())));
        if (!m_link.empty())
            cli::out(QStringLiteral("link %1\n").arg(QString::fromStdString(m_link)));
        return true;
    }

    /// Runs until `seconds` of host time (0: until SIGINT/SIGTERM).
    int run(double seconds)
    {
        QElapsedTimer clock;
        clock.start();
        const double t0 = m_dev.now();
        std::string bytes;
        while (!g_stop) {
            const double host = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
            if (seconds > 0.0 && host >= seconds)
                break;
            bytes.clear();
            m_dev.produce(t0 + host, bytes);
            if (!bytes.empty())
                m_pty.write(bytes.data(), bytes.size());
            if (!handleCommands(t0, clock))
                return cli::Failure;
            const std::string event = m_dev.takeEvent();
            if (!event.empty())
                cli::out(QString::fromStdString(event) + QLatin1Char('\n'));
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return cli::Ok;
    }

private:
    bool handleCommands(double t0, const QElapsedTimer &clock)
    {
        m_pty.read(m_input);
        std::size_t nl;
        while ((nl = m_input.find_first_of("\r\n")) != std::string::npos) {
            const std::string line = m_input.substr(0, nl);
            m_input.erase(0, nl + 1);
            if (line.find_first_not_of(" \t") == std::string::npos)
                continue;
            const acquire::SimDevice::Reply r = m_dev.command(line);
            cli::out(QString::fromStdString((r.ok ? "" : "error: ") + r.text) + QLatin1Char('\n'));
            if (r.unplugS > 0.0 && !unplug(r.unplugS, t0, clock))
                return false;
        }
        return true;
    }

    bool unplug(double seconds, double t0, const QElapsedTimer &clock)
    {
        m_pty.close();
        m_input.clear();
        const auto until =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < until && !g_stop) {
            m_dev.discard(t0 + static_cast<double>(clock.nsecsElapsed()) * 1e-9);
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return plug();
    }

    acquire::SimDevice &m_dev;
    acquire::PtyEndpoint m_pty;
    std::string m_link;
    std::string m_input;
};

int runSimDevice(const QStringList &args)
{
    QCommandLineParser p;
    p.addOptions(cli::simPartOptions());
    p.addOptions({
        {QStringLiteral("rate"), QStringLiteral("Sample rate in Hz (default 100)."),
         QStringLiteral("HZ"), QStringLiteral("100")},
        {QStringLiteral("format"), QStringLiteral("csv, arduino or binary (default csv)."),
         QStringLiteral("FMT"), QStringLiteral("csv")},
        {QStringLiteral("link"), QStringLiteral("Also make this symlink to the device."),
         QStringLiteral("PATH")},
        {QStringLiteral("seed"), QStringLiteral("Random seed (default 1)."), QStringLiteral("N"),
         QStringLiteral("1")},
        {QStringLiteral("seconds"), QStringLiteral("Stop after this long (default: at Ctrl-C)."),
         QStringLiteral("S"), QStringLiteral("0")},
        {QStringLiteral("jitter"), QStringLiteral("1-sigma sample-time jitter, s (default 5e-6)."),
         QStringLiteral("S"), QStringLiteral("5e-6")},
        {QStringLiteral("soak"),
         QStringLiteral("The part warms from FROM towards TO °C (time constant 10 min) instead of "
                        "sitting at 25 °C."),
         QStringLiteral("FROM:TO")},
    });
    int code = 0;
    if (!cli::parseArgs(p, kVerb, args, code))
        return code;
    acquire::SimDeviceOptions opt;
    double seed = 1, seconds = 0;
    QString why;
    if (!numberArg(p, "rate", 1, 10000, opt.rateHz, why) ||
        !numberArg(p, "seed", 0, 4e9, seed, why) ||
        !numberArg(p, "seconds", 0, 1e7, seconds, why) ||
        !numberArg(p, "jitter", 0, 1e-3, opt.bench.jitter, why))
        return cli::fail(kVerb, why, cli::BadInput);
    if (!acquire::parseSimFormat(p.value(QStringLiteral("format")).toStdString(), opt.format))
        return cli::fail(kVerb,
                         QStringLiteral("--format: expected csv, arduino or binary, got '%1'")
                             .arg(p.value(QStringLiteral("format"))),
                         cli::BadInput);
    opt.seed = static_cast<std::uint64_t>(seed);
    cli::SimPart part;
    if (!cli::readSimPart(p, opt.rateHz, part, why))
        return cli::fail(kVerb, why, cli::BadInput);
    opt.truth = part.truth;
    opt.op = part.op;
    if (p.isSet(QStringLiteral("soak")) &&
        !cli::readSoakRange(p.value(QStringLiteral("soak")), opt.bench.temperature, why))
        return cli::fail(kVerb, why, cli::BadInput);
    acquire::SimDevice dev(opt);
    DeviceLoop loop(dev, p.value(QStringLiteral("link")).toStdString());
    std::signal(SIGINT, onStop);
    std::signal(SIGTERM, onStop);
    std::signal(SIGPIPE, SIG_IGN);
    if (!loop.plug())
        return cli::Failure;
    return loop.run(seconds);
}

} // namespace

ACCELCAL_VERB(sim_device, "sim-device", "a virtual serial device streaming simulated samples",
              runSimDevice);
