#include "core/base/input_error.h"

#include <algorithm>
#include <utility>

namespace accelcal {

InputError::InputError(std::string where, const std::string &what)
    : std::runtime_error(where.empty() ? what : where + ": " + what), m_where(std::move(where))
{
}

InputError::InputError(std::string where, Diagnosis what)
    : InputError(std::move(where), what.english())
{
    m_diagnosis = std::move(what);
}

std::string fileLine(const std::string &file, long long line)
{
    return file + ":" + std::to_string(line);
}

namespace {

/// Length of the well-formed UTF-8 character at the start of `s` (2 to 4 bytes), 0 if none.
std::size_t utf8Length(std::string_view s)
{
    const auto b = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
    const unsigned char c = b(0);
    const std::size_t n = c >= 0xC2 && c < 0xE0    ? 2
                          : c >= 0xE0 && c < 0xF0  ? 3
                          : c >= 0xF0 && c <= 0xF4 ? 4
                                                   : 0;
    if (n == 0 || n > s.size())
        return 0;
    for (std::size_t i = 1; i < n; ++i)
        if ((b(i) & 0xC0) != 0x80)
            return 0;
    // Overlong forms, UTF-16 surrogates and code points beyond U+10FFFF.
    if ((c == 0xE0 && b(1) < 0xA0) || (c == 0xED && b(1) >= 0xA0) || (c == 0xF0 && b(1) < 0x90) ||
        (c == 0xF4 && b(1) >= 0x90))
        return 0;
    return n;
}

/// Characters shown as escapes although well-formed: C1 controls and the byte-order mark.
bool invisible(std::string_view ch)
{
    const auto b0 = static_cast<unsigned char>(ch[0]), b1 = static_cast<unsigned char>(ch[1]);
    return (b0 == 0xC2 && b1 < 0xA0) || ch == "\xEF\xBB\xBF";
}

} // namespace

std::string quoteInput(std::string_view text, std::size_t maxBytes)
{
    static const char hex[] = "0123456789abcdef";
    std::string out = "'";
    auto escape = [&](unsigned char c) {
        out += "\\x";
        out += hex[c >> 4];
        out += hex[c & 15];
    };
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        const std::size_t n = c < 0x80 ? 1 : utf8Length(text.substr(i));
        if (i + std::max<std::size_t>(n, 1) > maxBytes)
            break;
        if (n == 0) {
            escape(c);
            ++i;
        } else if (n == 1) {
            if (c == '\t')
                out += "\\t";
            else if (c == '\n')
                out += "\\n";
            else if (c == '\r')
                out += "\\r";
            else if (c < 0x20 || c == 0x7F)
                escape(c);
            else
                out += static_cast<char>(c);
            ++i;
        } else {
            const std::string_view ch = text.substr(i, n);
            if (invisible(ch))
                for (const char b : ch)
                    escape(static_cast<unsigned char>(b));
            else
                out += ch;
            i += n;
        }
    }
    if (i < text.size())
        out += "...";
    return out + "'";
}

} // namespace accelcal
