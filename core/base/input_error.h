#pragma once
/// \file input_error.h
/// The one exception type for bad input: it always names where (file, line or JSON path) and
/// what is wrong, so every caller can show it to the user verbatim.

#include "core/base/diagnosis.h"

#include <stdexcept>
#include <string>
#include <string_view>

namespace accelcal {

class InputError : public std::runtime_error
{
public:
    /// `where` is e.g. "session.json", "samples.csv:1234" or "session.json: trials[3].t_end".
    InputError(std::string where, const std::string &what);
    /// The same with what is wrong as a diagnosis (file.*, json.*, samples.*): what() holds its
    /// English, and the GUI words it in the user's language.
    InputError(std::string where, Diagnosis what);
    const std::string &where() const { return m_where; }
    /// What is wrong as a diagnosis; empty for a message given as English text only.
    const Diagnosis &diagnosis() const { return m_diagnosis; }

private:
    std::string m_where;
    Diagnosis m_diagnosis;
};

/// "file:line" for messages.
std::string fileLine(const std::string &file, long long line);

/// Input text as a message quotes it: in single quotes, cut after `maxBytes` bytes ("..." then,
/// never inside a UTF-8 character), with control bytes, DEL, C1 controls, a byte-order mark and
/// bytes that are not UTF-8 written as escapes (\t, \n, \r, \xNN). A NUL in bad input can then
/// neither cut the message short nor an escape sequence drive the user's terminal. Every message
/// that shows input uses it.
std::string quoteInput(std::string_view text, std::size_t maxBytes = 40);

} // namespace accelcal
