#include "core/io/input_error.h"

namespace accelcal {

InputError::InputError(std::string where, const std::string &what)
    : std::runtime_error(where.empty() ? what : where + ": " + what), m_where(std::move(where))
{
}

std::string fileLine(const std::string &file, long long line)
{
    return file + ":" + std::to_string(line);
}

} // namespace accelcal
