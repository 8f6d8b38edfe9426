#include "adapters/acquire/recorder.h"
#include "adapters/acquire/sample_source.h"
#include "adapters/acquire/source_worker.h"
#include "core/parse/clock_unit.h"

#include <QFileInfo>
#include <QSerialPortInfo>
#include <QTimer>

#include <optional>

namespace accelcal::acquire {

QString PortInfo::label() const
{
    QString s = name;
    if (!description.isEmpty())
        s += QStringLiteral(" — ") + description;
    if (hasVidPid)
        s += QStringLiteral(" [%1:%2]")
                 .arg(vid, 4, 16, QLatin1Char('0'))
                 .arg(pid, 4, 16, QLatin1Char('0'));
    return s;
}

std::vector<PortInfo> availablePorts()
{
    std::vector<PortInfo> list;
    const auto ports = QSerialPortInfo::availablePorts();
    for (const QSerialPortInfo &p : ports) {
        PortInfo info;
        info.name = p.portName();
        info.path = p.systemLocation();
        info.description = p.description();
        info.manufacturer = p.manufacturer();
        info.serialNumber = p.serialNumber();
        info.hasVidPid = p.hasVendorIdentifier() && p.hasProductIdentifier();
        info.vid = p.vendorIdentifier();
        info.pid = p.productIdentifier();
        list.push_back(info);
    }
    return list;
}

std::vector<qint32> standardBaudRates()
{
    return {1200,   2400,   4800,   9600,   19200,  38400,   57600,  115200,
            230400, 250000, 460800, 500000, 921600, 1000000, 2000000};
}

double SerialSettings::bitsPerCharacter() const
{
    const double parityBits = parity == QSerialPort::NoParity ? 0.0 : 1.0;
    const double stop = stopBits == QSerialPort::TwoStop
                            ? 2.0
                            : (stopBits == QSerialPort::OneAndHalfStop ? 1.5 : 1.0);
    return 1.0 + static_cast<double>(dataBits) + parityBits + stop;
}

QString openFailureMessage(const QString &path, QSerialPort::SerialPortError error,
                           const QString &systemText)
{
    // What the path is, when it is there but is no serial port (QSerialPort says "no such
    // device" for a regular file, and "inappropriate ioctl" for /dev/null).
    const QFileInfo info(path);
    if (info.exists() && info.isDir())
        return QObject::tr("cannot open %1: it is a folder, not a serial port").arg(path);
    if (info.exists() && info.isFile())
        return QObject::tr("cannot open %1: it is a regular file, not a serial port (to read a "
                           "recording, use it as a samples file)")
            .arg(path);
    switch (error) {
    case QSerialPort::PermissionError:
        return QObject::tr("cannot open %1: permission denied (or the port is in use). "
                           "Add yourself to the serial-port group and log in again: "
                           "sudo usermod -aG dialout $USER")
            .arg(path);
    case QSerialPort::DeviceNotFoundError:
        return QObject::tr("cannot open %1: no such device (is it plugged in? typed paths "
                           "such as /dev/pts/N or symlinks are accepted)")
            .arg(path);
    default:
        return QObject::tr("cannot open %1: %2").arg(path, systemText);
    }
}

namespace {

class SerialWorker final : public SourceWorker
{
public:
    SerialWorker(SampleSource &source, Recorder *recorder, const SerialSettings &settings)
        : SourceWorker(source, recorder), m_settings(settings), m_parser(settings.parser),
          m_probe(settings.parser), m_detecting(settings.detectTimeUnit), m_peek(settings.parser)
    {
        m_health.timeUnit = settings.parser.timeUnit;
        m_health.linkBytesPerSecond =
            static_cast<double>(settings.baud) / settings.bitsPerCharacter();
        m_batch.reserve(8192);
        m_readBuf.resize(64 * 1024);
    }

    void begin() override
    {
        m_tick = std::make_unique<QTimer>();
        m_tick->setInterval(100);
        connect(m_tick.get(), &QTimer::timeout, this, [this] {
            flushRecorder(false);
            publish(m_parser.health());
        });
        m_retry = std::make_unique<QTimer>();
        m_retry->setInterval(m_settings.retryIntervalMs);
        connect(m_retry.get(), &QTimer::timeout, this, &SerialWorker::retry);
        setState(SourceState::Connecting);
        QString why;
        if (!openPort(why)) {
            reportFault(why);
            setState(SourceState::Failed, why);
            return;
        }
        m_tick->start();
        setState(SourceState::Streaming);
    }

    void end() override
    {
        m_retry.reset();
        m_tick.reset();
        if (m_port) {
            m_port->disconnect(this);
            m_port->close();
        }
        m_port.reset();
        if (m_detecting)
            finishDetection(false);
        m_parser.finish(m_batch);
        noteDevice(m_parser.health().device);
        deliver(m_batch);
        publish(m_parser.health());
        flushRecorder(true);
    }

    void writeToPort(const QByteArray &bytes)
    {
        if (m_port)
            m_port->write(bytes);
    }

private:
    bool openPort(QString &why)
    {
        auto port = std::make_unique<QSerialPort>();
        port->setPortName(m_settings.port);
        if (!port->open(QIODevice::ReadWrite)) {
            why = openFailureMessage(m_settings.port, port->error(), port->errorString());
            return false;
        }
        const bool configured =
            port->setBaudRate(m_settings.baud) && port->setDataBits(m_settings.dataBits) &&
            port->setParity(m_settings.parity) && port->setStopBits(m_settings.stopBits) &&
            port->setFlowControl(QSerialPort::NoFlowControl);
        if (!configured) {
            why = tr("cannot configure %1 (%2 baud): %3")
                      .arg(m_settings.port)
                      .arg(m_settings.baud)
                      .arg(port->errorString());
            return false;
        }
        // Optional lines: ptys answer "Inappropriate ioctl for device", which is fine.
        if (m_settings.dtr != LineSignal::Leave)
            port->setDataTerminalReady(m_settings.dtr == LineSignal::On);
        if (m_settings.rts != LineSignal::Leave)
            port->setRequestToSend(m_settings.rts == LineSignal::On);
        // What the device printed before we opened (old output waiting in the driver's
        // buffer) is not part of this recording.
        port->clear(QSerialPort::Input);
        port->readAll();
        port->clearError();
        connect(port.get(), &QSerialPort::readyRead, this, &SerialWorker::readAvailable);
        connect(port.get(), &QSerialPort::errorOccurred, this, &SerialWorker::onError);
        m_port = std::move(port);
        return true;
    }

    void readAvailable()
    {
        if (!m_port)
            return;
        while (m_port) {
            const qint64 n = m_port->read(m_readBuf.data(), static_cast<qint64>(m_readBuf.size()));
            if (n <= 0)
                break;
            const std::string_view bytes(m_readBuf.data(), static_cast<std::size_t>(n));
            // Arrival time: it keeps the recording's time across a device clock restart.
            const double host =
                std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
                    .count();
            measureClock(bytes, host);
            if (m_detecting) {
                m_held.append(bytes);
                m_peek.feed(bytes, m_peekOut);
                m_peekOut.clear();
            } else {
                m_parser.feed(bytes, m_batch, host);
            }
        }
        if (m_detecting) {
            // The device's own lines are not held back with the samples: an error line must
            // not wait for samples that may never come. An identification that names its time
            // column's unit (columns=t_us,...) decides the unit at once.
            const parse::DeviceStatus &d = m_peek.health().device;
            noteDevice(d);
            parse::TimeUnit declared;
            if (d.identified && parse::timeUnitOfColumns(d.identity.columns, declared))
                m_declared = declared;
        }
        if (m_detecting &&
            (m_declared || m_probe.verdict() != parse::ClockUnitProbe::Verdict::Undecided ||
             m_held.size() > kMaxHeldBytes))
            finishDetection(true);
        noteDevice(m_parser.health().device);
        deliver(m_batch);
        publish(m_parser.health());
    }

    /// Feeds the clock probe until it has measured the device's ticks per second.
    void measureClock(std::string_view bytes, double host)
    {
        if (m_probe.verdict() != parse::ClockUnitProbe::Verdict::Undecided)
            return;
        m_probe.feed(bytes, host);
        if (m_probe.verdict() == parse::ClockUnitProbe::Verdict::Decided) {
            m_health.clockTicksPerSecond = m_probe.ticksPerSecond();
            m_health.timeUnitPlausible = m_probe.plausible();
        }
    }

    /// Switches the parser to the detected unit and parses what was held back meanwhile;
    /// `announce`: say so in a state message.
    void finishDetection(bool announce)
    {
        m_detecting = false;
        QString message;
        const bool measured = m_probe.verdict() == parse::ClockUnitProbe::Verdict::Decided;
        if (m_declared || measured) {
            parse::ParserOptions o = m_settings.parser;
            o.timeUnit = m_declared ? *m_declared : m_probe.unit();
            m_parser = parse::StreamParser(o);
            m_health.timeUnit = o.timeUnit;
            m_health.timeUnitDetected = true;
            const QString unit = QString::fromLatin1(parse::longName(o.timeUnit));
            message = m_declared
                          ? tr("device clock in %1 (the device's identification says so)").arg(unit)
                          : tr("device clock in %1 (detected: %2 ticks per second of arrival time)")
                                .arg(unit)
                                .arg(m_probe.ticksPerSecond(), 0, 'g', 3);
        }
        m_parser.feed(m_held, m_batch);
        m_held.clear();
        m_held.shrink_to_fit();
        m_peek = parse::StreamParser(m_settings.parser);
        if (announce && !message.isEmpty())
            setState(SourceState::Streaming, message);
    }

    void onError(QSerialPort::SerialPortError error)
    {
        if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError ||
            error == QSerialPort::UnsupportedOperationError)
            return;
        fault(m_port ? m_port->errorString() : tr("unknown error"));
    }

    /// Closes at the first fault (a pty whose master closed floods ReadErrors otherwise),
    /// reports it once and retries every retry interval.
    void fault(const QString &text)
    {
        if (!m_port)
            return;
        QSerialPort *port = m_port.release();
        port->disconnect(this);
        port->close();
        port->deleteLater(); // we may be inside its signal
        deliver(m_batch);
        m_parser.reconnect();
        flushRecorder(true);
        ++m_health.faults;
        const QString message = tr("%1: %2; the port was closed, reopening every %3 s")
                                    .arg(m_settings.port, text)
                                    .arg(m_settings.retryIntervalMs / 1000.0);
        reportFault(message);
        setState(SourceState::Reconnecting, message);
        m_retry->start();
    }

    void retry()
    {
        QString why;
        if (!openPort(why))
            return; // still gone; the outage was reported once
        m_retry->stop();
        ++m_health.reconnects;
        setState(SourceState::Streaming, tr("%1: reconnected").arg(m_settings.port));
    }

    static constexpr std::size_t kMaxHeldBytes = 4 << 20; ///< give up detecting beyond this

    SerialSettings m_settings;
    parse::StreamParser m_parser;
    parse::ClockUnitProbe m_probe;
    bool m_detecting;
    std::string m_held; ///< bytes received while detecting the time unit
    /// Reads the held bytes' device lines while detecting (their samples are dropped).
    parse::StreamParser m_peek;
    std::vector<Sample> m_peekOut;
    std::optional<parse::TimeUnit> m_declared; ///< the unit the device's id line names
    std::unique_ptr<QSerialPort> m_port;
    std::unique_ptr<QTimer> m_retry;
    std::unique_ptr<QTimer> m_tick;
    std::vector<Sample> m_batch;
    std::vector<char> m_readBuf;
};

} // namespace

SerialSource::SerialSource(const SerialSettings &settings, QObject *parent,
                           std::size_t ringCapacity)
    : SampleSource(ringCapacity, parent), m_settings(settings)
{
}

SerialSource::~SerialSource()
{
    stop();
}

QString SerialSource::describe() const
{
    return tr("serial %1 at %2 baud").arg(m_settings.port).arg(m_settings.baud);
}

void SerialSource::sendToDevice(const QByteArray &bytes)
{
    auto *w = static_cast<SerialWorker *>(worker());
    if (w)
        QMetaObject::invokeMethod(
            w, [w, bytes] { w->writeToPort(bytes); }, Qt::QueuedConnection);
}

std::unique_ptr<SourceWorker> SerialSource::makeWorker()
{
    return std::make_unique<SerialWorker>(*this, recorder(), m_settings);
}

} // namespace accelcal::acquire
