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

} // namespace accelcal::ui
