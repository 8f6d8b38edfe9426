#pragma once
/// \file strformat.h
/// printf-style formatting into a std::string, checked by the compiler.

#include <string>

namespace accelcal {

std::string strformat(const char *format, ...) __attribute__((format(printf, 1, 2)));

} // namespace accelcal
