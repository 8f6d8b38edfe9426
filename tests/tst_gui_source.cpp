// The first start picks the source a new user expects: the simulator, unless the serial port
// used last time is present or a USB serial device is. Offscreen, with empty settings in a
// temporary folder and a machine-like port list (a legacy ttyS0 with no device behind it).

#include "adapters/acquire/pty_endpoint.h"
#include "adapters/formats/coefficients_json.h"
#include "core/model/constants.h"
#include "support/cli_runner.h"
#include "support/gui_support.h"
#include "support/screenshot.h"

#include "ui/acquisition.h"
#include "ui/connection_panel.h"
#include "ui/live_chart.h"
#include "ui/main_window.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/session_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSettings>
#include <QStandardPaths>

#include <gtest/gtest.h>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_gui_source {

using namespace accelcal;
using namespace accelcal::ui;

acquire::PortInfo legacyTtyS0()
{
    acquire::PortInfo p;
    p.name = QStringLiteral("ttyS0");
    p.path = QStringLiteral("/dev/ttyS0");
    return p;
}

acquire::PortInfo usbAdapter()
{
    acquire::PortInfo p;
    p.name = QStringLiteral("ttyUSB0");
    p.path = QStringLiteral("/dev/ttyUSB0");
    p.description = QStringLiteral("CP2102 USB to UART Bridge Controller");
    p.hasVidPid = true;
    p.vid = 0x10c4;
    p.pid = 0xea60;
    return p;
}

acquire::PortInfo platformUart()
{
    acquire::PortInfo p;
    p.name = QStringLiteral("ttyAMA0");
    p.path = QStringLiteral("/dev/ttyAMA0");
    return p;
}

/// Empty settings in a fresh folder, and the port list `ports` for every panel built meanwhile.
class GuiSource : public ::testing::Test
{
protected:
    void SetUp() override
    {
        guitest::guiApp();
        QStandardPaths::setTestModeEnabled(true);
        dir = QString::fromStdString(test::scratchDir());
        settings = std::make_unique<QSettings>(dir + QStringLiteral("/settings.ini"),
                                               QSettings::IniFormat);
        ASSERT_TRUE(settings->allKeys().isEmpty());
    }
    void TearDown() override { ConnectionPanel::setPortLister({}); }

    void usePorts(std::vector<acquire::PortInfo> ports)
    {
        ConnectionPanel::setPortLister([ports] { return ports; });
    }

    static QStringList listed(const ConnectionPanel &panel)
    {
        QStringList l;
        for (int i = 0; i < panel.portBox()->count(); ++i)
            l << panel.portBox()->itemData(i).toString();
        return l;
    }

    QString dir;
    std::unique_ptr<QSettings> settings;
};

TEST_F(GuiSource, FirstStartWithALegacyTtyS0StreamsTheSimulator)
{
    usePorts({legacyTtyS0()});
    MainWindow w(settings.get());
    w.show();
    EXPECT_EQ(w.connectionPanel()->kind(), ConnectionPanel::Kind::Simulator);
    EXPECT_TRUE(listed(*w.connectionPanel()).isEmpty())
        << listed(*w.connectionPanel()).join(',').toStdString();
    // What guiMain does on start: connect the source the panel describes.
    ASSERT_TRUE(w.connectSource());
    EXPECT_TRUE(QTest::qWaitFor([&] { return w.acquisition()->history().size() > 50; }, 10000))
        << "the simulator did not stream: " << w.acquisition()->history().size() << " samples";
    EXPECT_EQ(w.acquisition()->source()->state(), acquire::SourceState::Streaming);
    w.disconnectSource();
}

TEST_F(GuiSource, NoPortsAtAllIsTheSimulatorToo)
{
    usePorts({});
    ConnectionPanel panel(settings.get());
    EXPECT_EQ(panel.kind(), ConnectionPanel::Kind::Simulator);
}

TEST_F(GuiSource, AUsbSerialDeviceIsChosenAndListedFirstWithItsIds)
{
    usePorts({legacyTtyS0(), platformUart(), usbAdapter()});
    ConnectionPanel panel(settings.get());
    EXPECT_EQ(panel.kind(), ConnectionPanel::Kind::Serial);
    EXPECT_EQ(listed(panel),
              (QStringList{QStringLiteral("/dev/ttyUSB0"), QStringLiteral("/dev/ttyAMA0")}));
    EXPECT_EQ(panel.portBox()->itemText(0),
              QStringLiteral("ttyUSB0 — CP2102 USB to UART Bridge Controller [10c4:ea60]"));
    EXPECT_EQ(panel.serialSettings().port, QStringLiteral("/dev/ttyUSB0"));
}

TEST_F(GuiSource, LegacyPortsAppearBehindShowAllPorts)
{
    usePorts({legacyTtyS0(), usbAdapter()});
    ConnectionPanel panel(settings.get());
    EXPECT_FALSE(panel.showAllPortsBox()->isChecked());
    EXPECT_EQ(listed(panel), QStringList{QStringLiteral("/dev/ttyUSB0")});
    panel.showAllPortsBox()->setChecked(true);
    EXPECT_EQ(listed(panel),
              (QStringList{QStringLiteral("/dev/ttyUSB0"), QStringLiteral("/dev/ttyS0")}));
    panel.saveSettings();
    ConnectionPanel again(settings.get());
    EXPECT_TRUE(again.showAllPortsBox()->isChecked());
}

TEST_F(GuiSource, ThePortUsedLastTimeIsChosenWhenPresent)
{
    usePorts({legacyTtyS0(), platformUart()});
    {
        ConnectionPanel panel(settings.get());
        ASSERT_EQ(panel.kind(), ConnectionPanel::Kind::Simulator);
        panel.setKind(ConnectionPanel::Kind::Serial);
        panel.setSerialPort(QStringLiteral("/dev/ttyAMA0"));
        panel.saveSettings();
    }
    ConnectionPanel present(settings.get());
    EXPECT_EQ(present.kind(), ConnectionPanel::Kind::Serial);
    EXPECT_EQ(present.serialSettings().port, QStringLiteral("/dev/ttyAMA0"));
    // Unplugged since: back to the simulator.
    usePorts({legacyTtyS0()});
    ConnectionPanel gone(settings.get());
    EXPECT_EQ(gone.kind(), ConnectionPanel::Kind::Simulator);
}

TEST_F(GuiSource, AnAutoSelectedPortIsNotMistakenForTheOneUsedLastTime)
{
    // A first start saves the settings (with whatever the port box shows) while the simulator
    // streams; the next start must not take that port for a choice.
    usePorts({legacyTtyS0(), platformUart()});
    {
        MainWindow w(settings.get());
        ASSERT_EQ(w.connectionPanel()->kind(), ConnectionPanel::Kind::Simulator);
        ASSERT_TRUE(w.connectSource());
        w.disconnectSource();
    }
    ConnectionPanel next(settings.get());
    EXPECT_EQ(next.kind(), ConnectionPanel::Kind::Simulator);
}

TEST(GuiSourcePorts, LegacyMeansTtySNumberWithoutIds)
{
    acquire::PortInfo p;
    p.name = QStringLiteral("ttyS12");
    EXPECT_TRUE(ConnectionPanel::isLegacyPort(p));
    p.hasVidPid = true;
    EXPECT_FALSE(ConnectionPanel::isLegacyPort(p));
    p = {};
    p.name = QStringLiteral("ttySAC0"); // Samsung SoC UART: a real device
    EXPECT_FALSE(ConnectionPanel::isLegacyPort(p));
    p.name = QStringLiteral("ttyS");
    EXPECT_FALSE(ConnectionPanel::isLegacyPort(p));
}

TEST_F(GuiSource, TheStatusBarSaysWhenMostSamplesAreRejectedAndWhatToSet)
{
    usePorts({});
    MainWindow w(settings.get());
    acquire::SourceHealth h;
    h.parser.samples = 900;
    EXPECT_TRUE(w.keptTooFewMessage(h).isEmpty());
    // A micros() device read as seconds: every line but the first is a time jump.
    h.parser.samples = 1;
    h.parser.errors[static_cast<std::size_t>(parse::ErrorKind::TimeJump)] = 2576;
    h.timeUnit = parse::TimeUnit::Seconds;
    h.clockTicksPerSecond = 1.0e6;
    const QString m = w.keptTooFewMessage(h);
    EXPECT_TRUE(m.contains(QStringLiteral("Only 1 of 2577 samples kept"))) << m.toStdString();
    EXPECT_TRUE(m.contains(QStringLiteral("2576 lines rejected as time jumps"))) << m.toStdString();
    EXPECT_TRUE(m.contains(QStringLiteral("look like microseconds"))) << m.toStdString();
    // Torn lines instead: the link settings are the suspects.
    h.parser.errors = {};
    h.parser.errors[static_cast<std::size_t>(parse::ErrorKind::TornLine)] = 100;
    EXPECT_TRUE(w.keptTooFewMessage(h).contains(QStringLiteral("check the baud rate")));
}

TEST_F(GuiSource, TheTimeUnitIsDetectedByDefault)
{
    usePorts({usbAdapter()});
    ConnectionPanel panel(settings.get());
    EXPECT_TRUE(panel.serialSettings().detectTimeUnit);
}

TEST_F(GuiSource, TheSimulatorIsAnMpu6050ByDefaultAndThePanelChoosesThePartAndTheOperator)
{
    usePorts({});
    MainWindow w(settings.get());
    w.show();
    ConnectionPanel *panel = w.connectionPanel();
    ASSERT_EQ(panel->kind(), ConnectionPanel::Kind::Simulator);
    panel->setSimulatorSpeed(20.0);
    ASSERT_TRUE(w.connectSource());
    const acquire::SimSource *sim = w.acquisition()->simulator();
    ASSERT_NE(sim, nullptr);
    EXPECT_EQ(sim->truth().unitsPerG, 16384.0);
    EXPECT_EQ(sim->settings().op, sim::OperatorKind::Gentle);
    // The stream itself has the datasheet's noise (4 mg rms at 100 Hz: 65.5 counts), measured
    // here from the samples at rest, not taken from the settings.
    ASSERT_TRUE(QTest::qWaitFor([&] { return w.acquisition()->history().size() > 400; }, 20000));
    const SampleHistory &h = w.acquisition()->history();
    const RangeStats x = h.channel(0).stats(h.size() - 300, h.size());
    EXPECT_NEAR(x.sigma, 65.5, 0.15 * 65.5);
    guitest::screenshot(&w, QStringLiteral("main_window_simulator"));
    w.disconnectSource();

    // Another part and a rough hand; the wizard takes the part's nominal scale.
    ASSERT_TRUE(panel->setSimulatorSensor(QStringLiteral("adxl345")));
    ASSERT_TRUE(panel->setSimulatorOperator(QStringLiteral("rough")));
    EXPECT_FALSE(panel->setSimulatorSensor(QStringLiteral("bma999")));
    ASSERT_TRUE(w.connectSource());
    sim = w.acquisition()->simulator();
    ASSERT_NE(sim, nullptr);
    EXPECT_EQ(sim->truth().unitsPerG, 256.0);
    EXPECT_EQ(sim->settings().op, sim::OperatorKind::Rough);
    CalibrationWizard *wiz = w.openWizard();
    ASSERT_NE(wiz, nullptr);
    EXPECT_EQ(wiz->sessionPage()->nominalScale()->value(), 256.0);
    wiz->reject();
    w.disconnectSource();
}

TEST_F(GuiSource, AFirmwaresIdentificationFillsTheSessionAndItsErrorReachesTheBanner)
{
    usePorts({});
    MainWindow w(settings.get());
    w.show();
    acquire::PtyEndpoint pty;
    std::string error;
    ASSERT_TRUE(pty.open({}, error)) << error;
    acquire::SerialSettings serial;
    serial.port = QString::fromStdString(pty.slavePath());
    serial.parser.timeUnit = parse::TimeUnit::Microseconds;
    w.acquisition()->connectSource(std::make_unique<acquire::SerialSource>(serial));
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return w.acquisition()->source()->state() == acquire::SourceState::Streaming; },
        10000));
    const auto say = [&](const std::string &text) {
        ASSERT_EQ(pty.write(text.data(), text.size()), text.size());
    };
    // The firmware cannot find its part first: the banner says what it said.
    say("#accelcal-error no ADXL345 at I2C address 0x53: the I2C bus does not answer (no ACK); "
        "check VCC, GND, SDA=A4, SCL=A5\n");
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return w.banner()->text().contains(QStringLiteral("the device says: no ADXL345")); },
        5000))
        << w.banner()->text().toStdString();
    CalibrationWizard *wiz = w.openWizard();
    ASSERT_NE(wiz, nullptr);
    SessionPage *page = wiz->sessionPage();
    EXPECT_FALSE(page->deviceNote()->isVisible());
    EXPECT_EQ(page->nominalScale()->value(), 16384.0); // the default until the device says
    // Wired up, it starts: the session page takes what it is, with nothing to type.
    say("#accelcal-id part=adxl345 range_g=16 lsb_per_g=256 odr_hz=100 fw=1.0.0 "
        "columns=t_us,ex,ey,ez\n");
    std::string lines;
    for (int k = 1; k <= 50; ++k)
        lines += std::to_string(k * 10000) + ",1,-2,256\n";
    say(lines);
    ASSERT_TRUE(QTest::qWaitFor([&] { return page->deviceNote()->isVisible(); }, 5000));
    EXPECT_EQ(page->nominalScale()->value(), 256.0);
    EXPECT_EQ(page->part()->currentData().toString(), QStringLiteral("adxl345"));
    EXPECT_EQ(page->units()->currentText(), QStringLiteral("counts"));
    EXPECT_TRUE(page->deviceNote()->text().contains(
        QStringLiteral("adxl345, ±16 g, 256 counts/g, 100 Hz, firmware 1.0.0")))
        << page->deviceNote()->text().toStdString();
    guitest::screenshot(wiz, QStringLiteral("wizard_1_session_from_device"));
    wiz->reject();
    w.disconnectSource();
}

TEST_F(GuiSource, TheLiveMonitorShowsTheTemperatureAndWarnsOutsideTheCalibrationsRange)
{
    // The simulated MPU-6050 reports its die temperature (25 °C on the default bench); a
    // calibration made at 40–45 °C is flagged while the part is at 25 °C, one made at 24–26 °C
    // is not, and a thermal model is applied in the calibrated view.
    usePorts({});
    MainWindow w(settings.get());
    w.resize(1200, 800);
    w.show();
    w.connectionPanel()->setSimulatorSpeed(20.0);
    ASSERT_TRUE(w.connectSource());
    const SampleHistory &h = w.acquisition()->history();
    ASSERT_TRUE(QTest::qWaitFor([&] { return h.size() > 200; }, 20000));
    EXPECT_NEAR(h.lastTemperature(), 25.0, 0.01);
    LiveChart *chart = w.liveChart();
    ASSERT_TRUE(QTest::qWaitFor([&] { return chart->temperatureText().contains("25.0 °C"); }, 5000))
        << chart->temperatureText().toStdString();

    CoefficientsFile c;
    c.sensorId = QStringLiteral("SIM-0001");
    c.units = QStringLiteral("counts");
    c.model = SensorModel::ideal(16384.0, kStandardGravity);
    c.createdUtc = QStringLiteral("2026-12-17T08:00:00Z");
    c.software = QStringLiteral("accelcal test");
    c.temperature = TemperatureSpan{40.0, 45.0, 42.0};
    const QString hot = dir + QStringLiteral("/hot.json");
    QString error;
    ASSERT_TRUE(writeCoefficientsFile(hot, c, error)) << error.toStdString();
    ASSERT_TRUE(w.loadCoefficients(hot, error)) << error.toStdString();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return chart->temperatureText().contains("outside 40.0–45.0 °C"); }, 5000))
        << chart->temperatureText().toStdString();
    guitest::screenshot(&w, QStringLiteral("live_temperature_outside"));

    // A thermal model about 20 °C with 1 mg/°C on z: at 25 °C the calibrated z drops by 5 mg.
    c.temperature = TemperatureSpan{24.0, 26.0, 25.0};
    ThermalModel m;
    m.refC = 20.0;
    m.minC = 15.0;
    m.maxC = 30.0;
    m.offset = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, 1);
    m.offset(2, 0) = 1e-3 * kStandardGravity;
    m.offsetSigma = m.offset * 0.01;
    c.thermal = m;
    const QString mild = dir + QStringLiteral("/mild.json");
    ASSERT_TRUE(writeCoefficientsFile(mild, c, error)) << error.toStdString();
    ASSERT_TRUE(w.loadCoefficients(mild, error)) << error.toStdString();
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return !chart->temperatureText().contains("outside"); }, 5000))
        << chart->temperatureText().toStdString();
    const std::size_t i = h.size() - 1;
    const Vec3 plain = c.model.apply(h.raw(i));
    EXPECT_NEAR(h.channel(5).value(i), plain.z() - 5e-3 * kStandardGravity, 1e-9);
    EXPECT_NEAR(h.channel(3).value(i), plain.x(), 1e-12);
    w.disconnectSource();
}

} // namespace tst_gui_source
