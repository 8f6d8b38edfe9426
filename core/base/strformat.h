#pragma once
/// \file strformat.h
/// printf-style formatting into a std::string, checked by the compiler.

#include <string>

namespace accelcal {

std::string strformat(const char *format, ...) __attribute__((format(printf, 1, 2)));

/// Characters (UTF-8 code points) in `text`: what a terminal column count sees, where printf's
/// widths count bytes ("×", "σ", "Δ" take two).
std::size_t displayWidth(const std::string &text);

/// `text` padded with spaces on the right (or left) to `width` characters; longer text is kept.
std::string padRight(const std::string &text, std::size_t width);
std::string padLeft(const std::string &text, std::size_t width);

} // namespace accelcal
