#include "app/cli.h"

#include "core/io/output_file.h"

#include <QTextStream>

#include <algorithm>
#include <cmath>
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
    // An option given twice is a mistake to name, not a last value to take silently.
    QStringList seen;
    for (const QString &o : parser.optionNames()) {
        const QStringList values = parser.values(o);
        if (values.size() > 1 && !seen.contains(o)) {
            exitCode = fail(name,
                            QStringLiteral("%1%2 is given %3 times ('%4'): give it once")
                                .arg(o.size() == 1 ? QStringLiteral("-") : QStringLiteral("--"), o)
                                .arg(values.size())
                                .arg(values.join(QStringLiteral("', '"))),
                            BadInput);
            return false;
        }
        seen << o;
    }
    // Every file output (-o/--output, verify's --csv) is checked before any work is done: a
    // folder, a socket or a disk named as the output is refused at once (core/io/output_file.h).
    for (const QString &o : parser.optionNames())
        if (o == QStringLiteral("o") || o == QStringLiteral("output") || o == QStringLiteral("csv"))
            if (!checkOutput(name, parser.value(o), exitCode))
                return false;
    return true;
}

bool checkArgs(const QCommandLineParser &p, const QString &verb, const QString &positional,
               const std::vector<RequiredOption> &required, int &exitCode)
{
    if (p.positionalArguments().size() != 1) {
        exitCode = fail(
            verb, QStringLiteral("expected one %1 (see accelcal %2 --help)").arg(positional, verb),
            BadInput);
        return false;
    }
    for (const RequiredOption &o : required)
        if (!p.isSet(o.name)) {
            exitCode = fail(verb, o.shown + QStringLiteral(" is required"), BadInput);
            return false;
        }
    return true;
}

bool realOption(const QCommandLineParser &p, const QString &name, const Range &range, double &value,
                QString &error)
{
    if (!p.isSet(name))
        return true;
    bool ok = false;
    const double v = p.value(name).toDouble(&ok);
    if (ok && range.contains(v)) {
        value = v;
        return true;
    }
    error = QStringLiteral("--%1 '%2' must be a number %3")
                .arg(name, p.value(name), QString::fromStdString(range.describe()));
    return false;
}

bool intOption(const QCommandLineParser &p, const QString &name, long long lo, long long hi,
               long long &value, QString &error)
{
    if (!p.isSet(name))
        return true;
    bool ok = false;
    const long long v = p.value(name).toLongLong(&ok);
    if (ok && v >= lo && v <= hi) {
        value = v;
        return true;
    }
    error = QStringLiteral("--%1 '%2' must be a whole number from %3 to %4")
                .arg(name, p.value(name))
                .arg(lo)
                .arg(hi);
    return false;
}

bool intOption(const QCommandLineParser &p, const QString &name, const WholeRange &range,
               long long &value, QString &error)
{
    return intOption(p, name, range.lo, range.hi, value, error);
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

QString nonFiniteCalibration(const QString &samplesFile, double t, const QString &coefficientsFile)
{
    return QStringLiteral("%1: the sample at t = %2 s calibrates to a value that is not finite (%3 "
                          "does not fit this sensor's output)")
        .arg(samplesFile)
        .arg(t, 0, 'g', 9)
        .arg(coefficientsFile);
}

void warnAll(const std::vector<std::string> &warnings)
{
    for (const std::string &w : warnings)
        err(QStringLiteral("warning: %1\n").arg(QString::fromStdString(w)));
}

QCommandLineOption allowOverlapOption()
{
    return {QStringLiteral("allow-overlap"),
            QStringLiteral("Use trials whose windows hold the same samples (each overlap is "
                           "still named on stderr); without it such a session is refused.")};
}

int writeTextOutput(const QCommandLineParser &p, const QString &verb, const std::string &text,
                    const QString &what)
{
    if (!p.isSet(QStringLiteral("output"))) {
        out(QString::fromStdString(text));
        return Ok;
    }
    const QString outName = p.value(QStringLiteral("output"));
    std::string why;
    bool refused = false;
    if (!writeOutputFile(outName.toStdString(), text, why, &refused))
        return fail(verb, QString::fromStdString(why), refused ? BadInput : Failure);
    out(QStringLiteral("wrote %1 (%2)\n").arg(outName, what));
    return Ok;
}

bool checkOutput(const QString &verb, const QString &path, int &code)
{
    OutputTarget target;
    std::string why;
    if (resolveOutput(path.toStdString(), target, why))
        return true;
    code = fail(verb, QString::fromStdString(why), BadInput);
    return false;
}

QCommandLineOption forceCoefficientsOption()
{
    return QCommandLineOption(
        QStringLiteral("force"),
        QStringLiteral("Use coefficients exported with --force (not a valid calibration): each "
                       "use warns, and what is made with them says so."));
}

bool acceptCoefficients(const QString &verb, const CoefficientsFile &c, const QString &fileName,
                        bool force, int &code)
{
    const QString message = forcedUse(c, fileName, force);
    if (message.isEmpty())
        return true;
    if (!force) {
        code = fail(verb, message, NotDetermined);
        return false;
    }
    err(message + QStringLiteral("\n"));
    return true;
}

} // namespace accelcal::cli
