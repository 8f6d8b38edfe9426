#pragma once
/// \file connection_panel.h
/// Where the samples come from: a serial port (listed ports or a typed path such as a pty or a
/// symlink, baud, wire format and columns), a recorded file replayed, or the built-in simulator.
/// The simulator is the default unless the serial port used last time is present or a USB
/// serial device (one with a vendor/product id) is: most PCs list a legacy ttyS0 with no device
/// behind it, which is no reason to start on "Serial port". Builds the SampleSource; remembers
/// its choices in QSettings. GUI thread only.

#include "adapters/acquire/sample_source.h"
#include "adapters/acquire/sim_source.h"

#include <QWidget>

#include <functional>
#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPushButton;
class QSettings;
class QSpinBox;
class QStackedWidget;

namespace accelcal::ui {

class ConnectionPanel : public QWidget
{
    Q_OBJECT
public:
    enum class Kind { Simulator = 0, Serial = 1, Replay = 2 };

    explicit ConnectionPanel(QSettings *settings, QWidget *parent = nullptr);

    /// Lists the serial ports; acquire::availablePorts() unless replaced. Process-wide: tests
    /// install a machine-like list before building a panel (an empty lister restores the system's).
    using PortLister = std::function<std::vector<acquire::PortInfo>()>;
    static void setPortLister(PortLister lister);
    /// A legacy on-board port (ttyS<N>) without vendor/product id: listed by the system on most
    /// PCs whether or not a device is behind it.
    static bool isLegacyPort(const acquire::PortInfo &p);
    /// The ports in the order the list shows them: USB devices (with vendor/product id) first,
    /// then other ports; legacy ttyS* ports only with `showAll`.
    static std::vector<acquire::PortInfo> listedPorts(std::vector<acquire::PortInfo> ports,
                                                      bool showAll);

    Kind kind() const;
    void setKind(Kind kind);
    /// The source the widgets describe, or nullptr with `why` set when they are incomplete.
    std::unique_ptr<acquire::SampleSource> makeSource(QString &why) const;
    /// Serial settings as entered (for tests and the status line).
    acquire::SerialSettings serialSettings() const;
    void setSerialPort(const QString &path);
    void setSimulatorSpeed(double speed);
    void setSimulatorRate(double hz);
    /// Chooses the simulated part (sim::sensorPresets name) and who performs the slides
    /// (sim::operatorNames); false for an unknown name.
    bool setSimulatorSensor(const QString &name);
    bool setSimulatorOperator(const QString &name);
    void setConnected(bool connected);
    void saveSettings() const;
    void refreshPorts();
    QComboBox *portBox() const { return m_port; }
    QCheckBox *showAllPortsBox() const { return m_showAllPorts; }

Q_SIGNALS:
    void connectRequested();
    void disconnectRequested();

private:
    QWidget *buildSerial();
    QWidget *buildReplay();
    QWidget *buildSimulator();
    void loadSettings();

    QSettings *m_settings;
    QComboBox *m_kind = nullptr;
    QStackedWidget *m_pages = nullptr;
    QComboBox *m_port = nullptr;
    QCheckBox *m_showAllPorts = nullptr;
    QComboBox *m_baud = nullptr;
    QComboBox *m_format = nullptr;
    QLineEdit *m_columns = nullptr;
    QComboBox *m_timeUnit = nullptr;
    QDoubleSpinBox *m_rate = nullptr;
    QLineEdit *m_replayFile = nullptr;
    QDoubleSpinBox *m_replaySpeed = nullptr;
    QDoubleSpinBox *m_simRate = nullptr;
    QDoubleSpinBox *m_simSpeed = nullptr;
    QSpinBox *m_simSeed = nullptr;
    QComboBox *m_simSensor = nullptr;
    QComboBox *m_simOperator = nullptr;
    QPushButton *m_connect = nullptr;
    bool m_connected = false;
};

} // namespace accelcal::ui
