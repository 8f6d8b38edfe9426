#include "ui/connection_panel.h"

#include "adapters/acquire/sim_device.h"
#include "core/sim/sensor_presets.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace accelcal::ui {

namespace {
enum Format { TextAuto = 0, TextColumns = 1, Binary = 2 };

ConnectionPanel::PortLister &portLister()
{
    static ConnectionPanel::PortLister lister;
    return lister;
}

std::vector<acquire::PortInfo> systemPorts()
{
    return portLister() ? portLister()() : acquire::availablePorts();
}

bool samePort(const acquire::PortInfo &p, const QString &text)
{
    return text == p.path || text == p.name || text == p.label();
}
} // namespace

void ConnectionPanel::setPortLister(PortLister lister)
{
    portLister() = std::move(lister);
}

bool ConnectionPanel::isLegacyPort(const acquire::PortInfo &p)
{
    if (p.hasVidPid || !p.name.startsWith(QLatin1String("ttyS")) || p.name.size() < 5)
        return false;
    return std::all_of(p.name.begin() + 4, p.name.end(), [](QChar c) { return c.isDigit(); });
}

std::vector<acquire::PortInfo> ConnectionPanel::listedPorts(std::vector<acquire::PortInfo> ports,
                                                            bool showAll)
{
    if (!showAll)
        ports.erase(std::remove_if(ports.begin(), ports.end(), isLegacyPort), ports.end());
    std::stable_sort(ports.begin(), ports.end(),
                     [](const acquire::PortInfo &a, const acquire::PortInfo &b) {
                         if (a.hasVidPid != b.hasVidPid)
                             return a.hasVidPid;
                         if (isLegacyPort(a) != isLegacyPort(b))
                             return isLegacyPort(b);
                         return a.name < b.name;
                     });
    return ports;
}

ConnectionPanel::ConnectionPanel(QSettings *settings, QWidget *parent)
    : QWidget(parent), m_settings(settings)
{
    m_kind = new QComboBox;
    m_kind->addItem(tr("Simulated sensor"));
    m_kind->addItem(tr("Serial port"));
    m_kind->addItem(tr("Replay a recording"));
    m_kind->setToolTip(tr("Where the samples come from"));
    m_pages = new QStackedWidget;
    m_pages->addWidget(buildSimulator());
    m_pages->addWidget(buildSerial());
    m_pages->addWidget(buildReplay());
    m_connect = new QPushButton(tr("&Connect"));
    m_connect->setToolTip(tr("Open the source and start streaming (or stop it)"));
    auto *layout = new QVBoxLayout(this);
    auto *kindLabel = new QLabel(tr("&Source"));
    kindLabel->setBuddy(m_kind);
    layout->addWidget(kindLabel);
    layout->addWidget(m_kind);
    layout->addWidget(m_pages);
    layout->addWidget(m_connect);
    layout->addStretch(1);
    connect(m_kind, &QComboBox::currentIndexChanged, m_pages, &QStackedWidget::setCurrentIndex);
    connect(m_connect, &QPushButton::clicked, this, [this] {
        if (m_connected)
            Q_EMIT disconnectRequested();
        else
            Q_EMIT connectRequested();
    });
    loadSettings();
}

QWidget *ConnectionPanel::buildSerial()
{
    auto *w = new QWidget;
    auto *form = new QFormLayout(w);
    form->setContentsMargins(0, 0, 0, 0);
    m_port = new QComboBox;
    m_port->setEditable(true);
    m_port->setToolTip(tr("A listed port, or type any path (/dev/pts/N, a symlink)"));
    auto *refresh = new QToolButton;
    refresh->setText(tr("↻"));
    refresh->setToolTip(tr("List the serial ports again"));
    connect(refresh, &QToolButton::clicked, this, &ConnectionPanel::refreshPorts);
    auto *portRow = new QHBoxLayout;
    portRow->addWidget(m_port, 1);
    portRow->addWidget(refresh);
    m_showAllPorts = new QCheckBox(tr("Show all ports"));
    m_showAllPorts->setToolTip(
        tr("Also list the legacy ttyS ports, which most PCs have whether or not a device is "
           "connected to them"));
    connect(m_showAllPorts, &QCheckBox::toggled, this, &ConnectionPanel::refreshPorts);
    m_baud = new QComboBox;
    m_baud->setEditable(true);
    for (qint32 b : acquire::standardBaudRates())
        m_baud->addItem(QString::number(b));
    m_baud->setCurrentText(QStringLiteral("115200"));
    m_baud->setToolTip(tr("Bits per second; any positive rate may be typed"));
    m_format = new QComboBox;
    m_format->addItem(tr("Text, columns detected"));
    m_format->addItem(tr("Text, columns given"));
    m_format->addItem(tr("Binary frames (A5 5A, CRC-16)"));
    m_format->setToolTip(tr("How the device prints samples"));
    m_columns = new QLineEdit(QStringLiteral("0 1 2 3"));
    m_columns->setToolTip(tr("Field indices of t, ex, ey, ez (t = -1: no timestamp)"));
    m_columns->setEnabled(false);
    connect(m_format, &QComboBox::currentIndexChanged, this,
            [this](int i) { m_columns->setEnabled(i == TextColumns); });
    m_timeUnit = new QComboBox;
    // Items carry the --time-unit names; "detect" (the default) measures the unit.
    m_timeUnit->addItem(tr("detect"), QStringLiteral("detect"));
    m_timeUnit->addItem(tr("seconds"), QStringLiteral("s"));
    m_timeUnit->addItem(tr("milliseconds"), QStringLiteral("ms"));
    m_timeUnit->addItem(tr("microseconds"), QStringLiteral("us"));
    m_timeUnit->setToolTip(tr("Unit of the device's timestamp column; detect: from how fast the "
                              "timestamps advance as the samples arrive"));
    m_rate = new QDoubleSpinBox;
    m_rate->setRange(0.0, 100000.0);
    m_rate->setSuffix(tr(" Hz"));
    m_rate->setSpecialValueText(tr("estimate"));
    m_rate->setToolTip(tr("Nominal sample rate; needed only without device timestamps"));
    auto *portLabel = new QLabel(tr("&Port"));
    portLabel->setBuddy(m_port);
    form->addRow(portLabel, portRow);
    form->addRow(QString(), m_showAllPorts);
    form->addRow(tr("&Baud"), m_baud);
    form->addRow(tr("&Format"), m_format);
    form->addRow(tr("C&olumns"), m_columns);
    form->addRow(tr("&Time unit"), m_timeUnit);
    form->addRow(tr("&Rate"), m_rate);
    refreshPorts();
    return w;
}

QWidget *ConnectionPanel::buildReplay()
{
    auto *w = new QWidget;
    auto *form = new QFormLayout(w);
    form->setContentsMargins(0, 0, 0, 0);
    m_replayFile = new QLineEdit;
    m_replayFile->setToolTip(tr("A samples CSV (t,ex,ey,ez) recorded earlier"));
    auto *browse = new QToolButton;
    browse->setText(tr("…"));
    browse->setToolTip(tr("Choose the file"));
    connect(browse, &QToolButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Replay a recording"), {},
                                                       tr("Samples (*.csv *.txt)"));
        if (!f.isEmpty())
            m_replayFile->setText(f);
    });
    auto *row = new QHBoxLayout;
    row->addWidget(m_replayFile, 1);
    row->addWidget(browse);
    m_replaySpeed = new QDoubleSpinBox;
    m_replaySpeed->setRange(0.0, 1000.0);
    m_replaySpeed->setValue(1.0);
    m_replaySpeed->setSuffix(tr("×"));
    m_replaySpeed->setSpecialValueText(tr("as fast as possible"));
    m_replaySpeed->setToolTip(tr("Replay speed relative to real time"));
    auto *fileLabel = new QLabel(tr("F&ile"));
    fileLabel->setBuddy(m_replayFile);
    form->addRow(fileLabel, row);
    form->addRow(tr("Sp&eed"), m_replaySpeed);
    return w;
}

QWidget *ConnectionPanel::buildSimulator()
{
    auto *w = new QWidget;
    auto *form = new QFormLayout(w);
    form->setContentsMargins(0, 0, 0, 0);
    m_simRate = new QDoubleSpinBox;
    m_simRate->setRange(1.0, 10000.0);
    m_simRate->setDecimals(0);
    m_simRate->setValue(100.0);
    m_simRate->setSuffix(tr(" Hz"));
    m_simRate->setToolTip(tr("Sample rate of the simulated sensor"));
    m_simSpeed = new QDoubleSpinBox;
    m_simSpeed->setRange(0.1, 100.0);
    m_simSpeed->setValue(1.0);
    m_simSpeed->setSuffix(tr("×"));
    m_simSpeed->setToolTip(tr("Simulated time per real second (1 = real time)"));
    m_simSeed = new QSpinBox;
    m_simSeed->setRange(0, 1000000);
    m_simSeed->setValue(1);
    m_simSeed->setToolTip(tr("Which simulated sensor (its errors are drawn from this seed)"));
    m_simSensor = new QComboBox;
    for (const sim::SensorPreset &p : sim::sensorPresets()) {
        m_simSensor->addItem(QString::fromStdString(p.name), QString::fromStdString(p.name));
        m_simSensor->setItemData(m_simSensor->count() - 1, QString::fromStdString(p.description),
                                 Qt::ToolTipRole);
    }
    m_simSensor->setToolTip(tr("Which part is simulated: noise, offsets, sensitivity and "
                               "cross-axis errors from its datasheet"));
    m_simOperator = new QComboBox;
    m_simOperator->addItem(tr("gentle: smooth slides of 0.8 to 3 s"), QStringLiteral("gentle"));
    m_simOperator->addItem(tr("brisk: fast pushes of 0.4 to 0.8 s"), QStringLiteral("brisk"));
    m_simOperator->addItem(tr("rough: vibration, a knock at the stop, tremor"),
                           QStringLiteral("rough"));
    m_simOperator->addItem(tr("plan: exactly the planned slide"), QStringLiteral("plan"));
    m_simOperator->setToolTip(tr("How the simulated hand performs the slides"));
    form->addRow(tr("Se&nsor"), m_simSensor);
    form->addRow(tr("&Operator"), m_simOperator);
    form->addRow(tr("R&ate"), m_simRate);
    form->addRow(tr("Spee&d"), m_simSpeed);
    form->addRow(tr("S&eed"), m_simSeed);
    return w;
}

void ConnectionPanel::refreshPorts()
{
    const QString current = m_port->currentText();
    m_port->clear();
    for (const acquire::PortInfo &p : listedPorts(systemPorts(), m_showAllPorts->isChecked()))
        m_port->addItem(p.label(), p.path);
    m_port->setCurrentText(current);
}

ConnectionPanel::Kind ConnectionPanel::kind() const
{
    return static_cast<Kind>(m_kind->currentIndex());
}

void ConnectionPanel::setKind(Kind kind)
{
    m_kind->setCurrentIndex(static_cast<int>(kind));
}

void ConnectionPanel::setSerialPort(const QString &path)
{
    m_port->setCurrentText(path);
}

void ConnectionPanel::setSimulatorSpeed(double speed)
{
    m_simSpeed->setValue(speed);
}

void ConnectionPanel::setSimulatorRate(double hz)
{
    m_simRate->setValue(hz);
}

bool ConnectionPanel::setSimulatorSensor(const QString &name)
{
    const int i = m_simSensor->findData(name);
    if (i >= 0)
        m_simSensor->setCurrentIndex(i);
    return i >= 0;
}

bool ConnectionPanel::setSimulatorOperator(const QString &name)
{
    const int i = m_simOperator->findData(name);
    if (i >= 0)
        m_simOperator->setCurrentIndex(i);
    return i >= 0;
}

void ConnectionPanel::setConnected(bool connected)
{
    m_connected = connected;
    m_connect->setText(connected ? tr("&Disconnect") : tr("&Connect"));
    m_kind->setEnabled(!connected);
    m_pages->setEnabled(!connected);
}

acquire::SerialSettings ConnectionPanel::serialSettings() const
{
    acquire::SerialSettings s;
    const int index = m_port->findText(m_port->currentText());
    s.port = index >= 0 ? m_port->itemData(index).toString() : m_port->currentText().trimmed();
    s.baud = m_baud->currentText().toInt();
    const QString unit = m_timeUnit->currentData().toString();
    s.detectTimeUnit = unit == QLatin1String("detect");
    s.parser.timeUnit = unit == QLatin1String("ms")   ? parse::TimeUnit::Milliseconds
                        : unit == QLatin1String("us") ? parse::TimeUnit::Microseconds
                                                      : parse::TimeUnit::Seconds;
    s.parser.nominalRateHz = m_rate->value();
    if (m_format->currentIndex() == Binary) {
        s.parser = acquire::parserOptionsFor(acquire::SimFormat::Binary, m_rate->value());
    } else if (m_format->currentIndex() == TextColumns) {
        const QStringList f = m_columns->text().split(QLatin1Char(' '), Qt::SkipEmptyParts);
        s.parser.autoColumns = false;
        s.parser.colT = f.value(0, QStringLiteral("0")).toInt();
        s.parser.colEx = f.value(1, QStringLiteral("1")).toInt();
        s.parser.colEy = f.value(2, QStringLiteral("2")).toInt();
        s.parser.colEz = f.value(3, QStringLiteral("3")).toInt();
    }
    return s;
}

std::unique_ptr<acquire::SampleSource> ConnectionPanel::makeSource(QString &why) const
{
    switch (kind()) {
    case Kind::Simulator: {
        acquire::SimSourceSettings s;
        s.rateHz = m_simRate->value();
        s.speed = m_simSpeed->value();
        s.seed = static_cast<std::uint64_t>(m_simSeed->value());
        sim::SensorPreset preset;
        if (!sim::sensorPreset(m_simSensor->currentData().toString().toStdString(), preset) ||
            !sim::operatorByName(m_simOperator->currentData().toString().toStdString(), s.op)) {
            why = tr("unknown simulated sensor or operator");
            return nullptr;
        }
        s.truth = sim::presetTruth(preset, s.rateHz);
        return std::make_unique<acquire::SimSource>(s);
    }
    case Kind::Serial: {
        const acquire::SerialSettings s = serialSettings();
        if (s.port.isEmpty()) {
            why = tr("choose a serial port or type its path");
            return nullptr;
        }
        if (s.baud <= 0) {
            why = tr("the baud rate must be a positive whole number, not '%1'")
                      .arg(m_baud->currentText());
            return nullptr;
        }
        const QStringList cols = m_columns->text().split(QLatin1Char(' '), Qt::SkipEmptyParts);
        if (m_format->currentIndex() == TextColumns && cols.size() != 4) {
            why = tr("columns: give four field indices for t, ex, ey, ez, e.g. '0 1 2 3'");
            return nullptr;
        }
        return std::make_unique<acquire::SerialSource>(s);
    }
    case Kind::Replay: {
        acquire::ReplaySettings s;
        s.path = m_replayFile->text().trimmed();
        s.speed = m_replaySpeed->value();
        if (s.path.isEmpty()) {
            why = tr("choose the recording to replay");
            return nullptr;
        }
        return std::make_unique<acquire::ReplaySource>(s);
    }
    }
    return nullptr;
}

void ConnectionPanel::loadSettings()
{
    QSettings &s = *m_settings;
    m_port->setCurrentText(s.value(QStringLiteral("serial/port")).toString());
    m_baud->setCurrentText(s.value(QStringLiteral("serial/baud"), 115200).toString());
    m_format->setCurrentIndex(s.value(QStringLiteral("serial/format"), 0).toInt());
    m_columns->setText(s.value(QStringLiteral("serial/columns"), m_columns->text()).toString());
    const int unit = m_timeUnit->findData(
        s.value(QStringLiteral("serial/timeUnitName"), QStringLiteral("detect")).toString());
    m_timeUnit->setCurrentIndex(unit >= 0 ? unit : 0);
    m_rate->setValue(s.value(QStringLiteral("serial/rate"), 0.0).toDouble());
    m_replayFile->setText(s.value(QStringLiteral("replay/file")).toString());
    m_showAllPorts->setChecked(s.value(QStringLiteral("serial/showAllPorts"), false).toBool());
    // The simulator is the default unless the port used last time is present, or a USB serial
    // device is (then the first of them). A legacy ttyS0 alone does not count.
    const int kind = s.value(QStringLiteral("source/kind"), -1).toInt();
    const QString last = s.value(QStringLiteral("serial/port")).toString().trimmed();
    const std::vector<acquire::PortInfo> ports = systemPorts();
    const bool lastPresent =
        kind == static_cast<int>(Kind::Serial) && !last.isEmpty() &&
        std::any_of(ports.begin(), ports.end(),
                    [&](const acquire::PortInfo &p) { return samePort(p, last); });
    const auto usb = std::find_if(ports.begin(), ports.end(),
                                  [](const acquire::PortInfo &p) { return p.hasVidPid; });
    if (kind == static_cast<int>(Kind::Replay)) {
        setKind(Kind::Replay);
    } else if (lastPresent) {
        setKind(Kind::Serial);
    } else if (usb != ports.end()) {
        m_port->setCurrentIndex(m_port->findData(usb->path));
        setKind(Kind::Serial);
    } else {
        setKind(Kind::Simulator);
    }
}

void ConnectionPanel::saveSettings() const
{
    QSettings &s = *m_settings;
    s.setValue(QStringLiteral("source/kind"), static_cast<int>(kind()));
    s.setValue(QStringLiteral("serial/port"), m_port->currentText());
    s.setValue(QStringLiteral("serial/baud"), m_baud->currentText());
    s.setValue(QStringLiteral("serial/format"), m_format->currentIndex());
    s.setValue(QStringLiteral("serial/columns"), m_columns->text());
    s.setValue(QStringLiteral("serial/timeUnitName"), m_timeUnit->currentData().toString());
    s.setValue(QStringLiteral("serial/rate"), m_rate->value());
    s.setValue(QStringLiteral("serial/showAllPorts"), m_showAllPorts->isChecked());
    s.setValue(QStringLiteral("replay/file"), m_replayFile->text());
}

} // namespace accelcal::ui
