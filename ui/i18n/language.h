#pragma once
/// \file language.h
/// Which language AccelCal speaks, and installing it. English is the source language; Persian
/// (fa) is translated completely and is laid out right to left with Persian digits.

#include <QString>
#include <QStringList>

namespace accelcal::ui {

/// Languages with a compiled-in translation (":/i18n/accelcal_<code>.qm"), e.g. {"en", "fa"}.
QStringList availableLanguages();

/// The language to use, in this order: the ACCELCAL_LANG environment variable, the "language"
/// key of QSettings("AccelCal", "accelcal"), the system locale's language; the first that names
/// an available language wins ("fa_IR" counts as "fa"). Otherwise "en". An ACCELCAL_LANG or
/// setting naming a language without translation is reported in `note` and skipped.
QString chosenLanguage(QString *note = nullptr);

/// Installs `language` on the running application: its translator (replacing an earlier one),
/// QLocale::setDefault (so numbers formatted through QLocale use that language's digits) and,
/// with a QGuiApplication, the layout direction (right to left for fa). Precondition: a
/// QCoreApplication exists. Returns false, changing nothing, for a language not available.
bool installLanguage(const QString &language);

/// The language installed last ("en" before any call).
QString currentLanguage();

/// `text` kept left to right inside a right-to-left layout: numbers with a sign ("-0.18 ± 0.01"
/// would show its minus on the right), formulas, and the core's messages, which are English.
/// Embedded (U+202A … U+202C) when the application is laid out right to left, else unchanged.
QString leftToRight(const QString &text);

} // namespace accelcal::ui
