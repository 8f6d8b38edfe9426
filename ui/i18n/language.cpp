#include "ui/i18n/language.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QGuiApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QRegularExpression>
#include <QSettings>
#include <QTranslator>

namespace accelcal::ui {

namespace {

QString g_current = QStringLiteral("en");
QPointer<QTranslator> g_translator;
QPointer<QTranslator> g_qtTranslator; ///< Qt's own strings (file dialogs, message boxes)

QString qmPath(const QString &language)
{
    return QStringLiteral(":/i18n/accelcal_%1.qm").arg(language);
}

/// "fa_IR", "fa-IR.UTF-8", "FA" → "fa".
QString baseLanguage(const QString &name)
{
    QString s = name.trimmed().toLower();
    const qsizetype cut = s.indexOf(QRegularExpression(QStringLiteral("[_\\-.@]")));
    return cut >= 0 ? s.left(cut) : s;
}

} // namespace

QStringList availableLanguages()
{
    QStringList out;
    const QStringList files =
        QDir(QStringLiteral(":/i18n")).entryList({QStringLiteral("accelcal_*.qm")}, QDir::Files);
    for (const QString &f : files)
        out << f.mid(9, f.size() - 12); // accelcal_<code>.qm
    if (!out.contains(QStringLiteral("en")))
        out.prepend(QStringLiteral("en"));
    return out;
}

QString chosenLanguage(QString *note)
{
    const QStringList available = availableLanguages();
    const QString env = qEnvironmentVariable("ACCELCAL_LANG");
    const QString setting = QSettings(QStringLiteral("AccelCal"), QStringLiteral("accelcal"))
                                .value(QStringLiteral("language"))
                                .toString();
    const std::pair<QString, QString> candidates[] = {
        {env, QStringLiteral("ACCELCAL_LANG")}, {setting, QStringLiteral("the language setting")}};
    for (const auto &[value, source] : candidates) {
        if (value.isEmpty())
            continue;
        const QString lang = baseLanguage(value);
        if (available.contains(lang))
            return lang;
        if (note)
            *note = QStringLiteral("%1 asks for '%2', which has no translation (available: %3)")
                        .arg(source, value, available.join(QStringLiteral(", ")));
    }
    for (const QString &ui : QLocale::system().uiLanguages()) {
        const QString lang = baseLanguage(ui);
        if (available.contains(lang))
            return lang;
    }
    return QStringLiteral("en");
}

bool installLanguage(const QString &language)
{
    if (!availableLanguages().contains(language))
        return false;
    auto *translator = new QTranslator(QCoreApplication::instance());
    if (QFile::exists(qmPath(language)) && !translator->load(qmPath(language))) {
        delete translator;
        return false;
    }
    if (g_translator) {
        QCoreApplication::removeTranslator(g_translator);
        delete g_translator;
    }
    g_translator = translator;
    QCoreApplication::installTranslator(translator);
    delete g_qtTranslator; // removes itself from the application
    auto *qt = new QTranslator(QCoreApplication::instance());
    if (language != QStringLiteral("en") &&
        qt->load(QStringLiteral("qtbase_") + language,
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        g_qtTranslator = qt; // optional: Debian's qt6-translations-l10n
        QCoreApplication::installTranslator(qt);
    } else {
        delete qt;
    }
    const QLocale locale(language);
    QLocale::setDefault(locale);
    if (qobject_cast<QGuiApplication *>(QCoreApplication::instance()))
        QGuiApplication::setLayoutDirection(locale.textDirection());
    g_current = language;
    return true;
}

QString currentLanguage()
{
    return g_current;
}

QString leftToRight(const QString &text)
{
    if (text.isEmpty() || !qobject_cast<QGuiApplication *>(QCoreApplication::instance()) ||
        QGuiApplication::layoutDirection() != Qt::RightToLeft)
        return text;
    return QChar(0x202A) + text + QChar(0x202C);
}

} // namespace accelcal::ui
