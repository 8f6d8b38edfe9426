#include "ui/gui_main.h"

#include "accelcal_version.h"
#include "ui/i18n/language.h"
#include "ui/main_window.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>
#include <QTimer>

#include <memory>

namespace accelcal::ui {

int guiMain(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("AccelCal"));
    QApplication::setApplicationName(QStringLiteral("accelcal"));
    QApplication::setApplicationVersion(QStringLiteral(ACCELCAL_VERSION));
    installLanguage(chosenLanguage()); // ACCELCAL_LANG, the setting, or the system's
    QCommandLineParser p;
    p.setApplicationDescription(QApplication::translate(
        "accelcal", "Calibrate a three-axis accelerometer with a rail, a caliper and gravity."));
    p.addHelpOption();
    p.addOption({QStringLiteral("settings"),
                 QApplication::translate("accelcal", "Use this ini file for the settings."),
                 QStringLiteral("FILE")});
    p.process(app);
    std::unique_ptr<QSettings> settings =
        p.isSet(QStringLiteral("settings"))
            ? std::make_unique<QSettings>(p.value(QStringLiteral("settings")), QSettings::IniFormat)
            : std::make_unique<QSettings>();
    MainWindow w(settings.get());
    w.show();
    w.connectSource();
    QTimer::singleShot(0, &w, [&w] { w.offerResume(); });
    return app.exec();
}

} // namespace accelcal::ui
