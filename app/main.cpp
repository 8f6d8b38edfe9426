// accelcal: the GUI without a verb, otherwise one headless verb (see `accelcal --help`).
#include "accelcal_version.h"
#include "app/cli.h"

#include "ui/i18n/language.h"

#include <QApplication>
#include <QCoreApplication>

#include <cstdio>
#include <cstring>
#include <new>

#if __has_include("ui/gui_main.h")
#include "ui/gui_main.h"
#define ACCELCAL_HAVE_GUI 1
#endif

using namespace accelcal;

namespace {

QString usage()
{
    QString text =
        QStringLiteral(
            "AccelCal %1: calibrate a three-axis accelerometer with a rail, a caliper and "
            "gravity.\n\n"
            "Usage: accelcal                 start the graphical application\n"
            "       accelcal VERB [options]  run one step headless (accelcal VERB --help)\n"
            "       accelcal --version | --help\n\nVerbs:\n")
            .arg(QStringLiteral(ACCELCAL_VERSION));
    for (const cli::Verb &v : cli::verbs())
        text += QStringLiteral("  %1 %2\n").arg(v.name, -12).arg(v.summary);
    text += QStringLiteral("\nExit codes: 0 ok, 1 failure, 2 bad input, 3 fit not determined.\n");
    return text;
}

/// Runs a verb; running out of memory is reported (exit 1), never an abort: the readers keep
/// memory bounded, and what is left (a fit of an enormous session) says what happened.
int runVerb(const cli::Verb &verb, const QStringList &args)
{
    try {
        return verb.run(args);
    } catch (const std::bad_alloc &) {
        std::fputs(("accelcal " + verb.name.toStdString() +
                    ": out of memory: the input is larger than this machine can hold (nothing "
                    "was written)\n")
                       .c_str(),
                   stderr);
        return cli::Failure;
    }
}

/// A verb that paints gets a QApplication and speaks the chosen language (ui/i18n/language.h).
/// It opens no window, so it uses the offscreen platform unless QT_QPA_PLATFORM says otherwise:
/// it works the same over ssh, in CI and with a dead $DISPLAY.
int runGuiVerb(const cli::Verb &verb, int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("accelcal"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ACCELCAL_VERSION));
    QString note;
    ui::installLanguage(ui::chosenLanguage(&note));
    if (!note.isEmpty())
        cli::err(QStringLiteral("accelcal %1: note: %2\n").arg(verb.name, note));
    QStringList args = QCoreApplication::arguments();
    args.remove(0, 2);
    return runVerb(verb, args);
}

const cli::Verb *findVerb(const QString &name)
{
    for (const cli::Verb &v : cli::verbs())
        if (v.name == name)
            return &v;
    return nullptr;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc >= 2 && argv[1][0] != '-') {
        if (const cli::Verb *v = findVerb(QString::fromLocal8Bit(argv[1])); v && v->needsGui)
            return runGuiVerb(*v, argc, argv);
        QCoreApplication app(argc, argv);
        QCoreApplication::setApplicationName(QStringLiteral("accelcal"));
        QCoreApplication::setApplicationVersion(QStringLiteral(ACCELCAL_VERSION));
        QStringList args = QCoreApplication::arguments();
        const QString verb = args.value(1);
        args.remove(0, 2);
        if (const cli::Verb *v = findVerb(verb))
            return runVerb(*v, args);
        cli::err(QStringLiteral("accelcal: unknown verb '%1'\n\n").arg(verb) + usage());
        return cli::BadInput;
    }
    if (argc >= 2 && (!std::strcmp(argv[1], "--version") || !std::strcmp(argv[1], "-v"))) {
        cli::out(QStringLiteral("accelcal %1\n").arg(QStringLiteral(ACCELCAL_VERSION)));
        return cli::Ok;
    }
    if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
        cli::out(usage());
        return cli::Ok;
    }
#ifdef ACCELCAL_HAVE_GUI
    return ui::guiMain(argc, argv);
#else
    cli::err(QStringLiteral("accelcal: this build has no graphical application yet.\n\n") +
             usage());
    return cli::Failure;
#endif
}
