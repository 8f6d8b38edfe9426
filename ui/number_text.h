#pragma once
/// \file number_text.h
/// How the pages show a number: in the GUI's locale (Persian digits in Persian), and an en dash
/// for a value that is not finite (an undefined R, a σ that does not exist) instead of "nan".

#include <QLocale>
#include <QString>

#include <cmath>

namespace accelcal::ui {

/// `v` as QLocale().toString(v, format, precision) does, or "–" when it is not finite.
inline QString localNumber(double v, char format, int precision)
{
    return std::isfinite(v) ? QLocale().toString(v, format, precision) : QStringLiteral("–");
}

/// The GUI's locale for the numbers of a page's tables and sentences: its digits and decimal
/// sign (Persian ۰–۹ and ٫), without group separators, so that in English a page shows the
/// numbers the command line prints ("16857.6", not "16,857.6").
inline QLocale pageLocale()
{
    QLocale locale;
    locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
    return locale;
}

} // namespace accelcal::ui
