#include "app/cli.h"

#include <QTextStream>

#include <algorithm>
#include <cstdio>

namespace accelcal::cli {

std::vector<Verb> &verbs()
{
    static std::vector<Verb> list;
    return list;
}

Registrar::Registrar(const char *name, const char *summary, int (*run)(const QStringList &),
                     bool needsGui)
{
    auto &list = verbs();
    list.push_back({QString::fromUtf8(name), QString::fromUtf8(summary), run, needsGui});
    std::sort(list.begin(), list.end(),
              [](const Verb &a, const Verb &b) { return a.name < b.name; });
}

bool parseArgs(QCommandLineParser &parser, const QString &name, const QStringList &args,
               int &exitCode)
{
    const QCommandLineOption help(QStringList{QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Show this help."));
    parser.addOption(help);
    QStringList full = args;
    full.prepend(QStringLiteral("accelcal ") + name);
    if (!parser.parse(full)) {
        exitCode = fail(name,
                        parser.errorText() + QStringLiteral(" (see accelcal ") + name +
                            QStringLiteral(" --help)"),
                        BadInput);
        return false;
    }
    if (parser.isSet(help)) {
        // helpText() names the executable's path; show the command the user types instead.
        QString text = parser.helpText();
        const qsizetype start = text.indexOf(QStringLiteral("Usage: "));
        const qsizetype end = text.indexOf(QStringLiteral(" [options]"));
        if (start >= 0 && end > start)
            text.replace(start, end - start, QStringLiteral("Usage: accelcal ") + name);
        out(text);
        exitCode = Ok;
        return false;
    }
    return true;
}

void out(const QString &text)
{
    const QByteArray b = text.toUtf8();
    std::fwrite(b.constData(), 1, static_cast<std::size_t>(b.size()), stdout);
    std::fflush(stdout);
}

void err(const QString &text)
{
    const QByteArray b = text.toUtf8();
    std::fwrite(b.constData(), 1, static_cast<std::size_t>(b.size()), stderr);
    std::fflush(stderr);
}

int fail(const QString &verb, const QString &message, int code)
{
    err(QStringLiteral("accelcal ") + verb + QStringLiteral(": ") + message + QLatin1Char('\n'));
    return code;
}

} // namespace accelcal::cli
