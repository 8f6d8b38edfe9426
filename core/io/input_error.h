#pragma once
/// \file input_error.h
/// The one exception type for bad input: it always names where (file, line or JSON path) and
/// what is wrong, so every caller can show it to the user verbatim.

#include <stdexcept>
#include <string>

namespace accelcal {

class InputError : public std::runtime_error
{
public:
    /// `where` is e.g. "session.json", "samples.csv:1234" or "session.json: trials[3].t_end".
    InputError(std::string where, const std::string &what);
    const std::string &where() const { return m_where; }

private:
    std::string m_where;
};

/// "file:line" for messages.
std::string fileLine(const std::string &file, long long line);

} // namespace accelcal
