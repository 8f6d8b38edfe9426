#include "adapters/acquire/recorder.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace accelcal::acquire {

namespace {

void putNumber(std::string &buf, double v, bool time)
{
    char tmp[64];
    const std::to_chars_result r =
        time ? std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, 17)
             : std::to_chars(tmp, tmp + sizeof tmp, v);
    buf.append(tmp, static_cast<std::size_t>(r.ptr - tmp));
}

bool writeAll(int fd, const char *p, std::size_t n, std::string &error)
{
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR)
                continue;
            error = std::strerror(errno);
            return false;
        }
        p += w;
        n -= static_cast<std::size_t>(w);
    }
    return true;
}

} // namespace

Recorder::~Recorder()
{
    close();
}

bool Recorder::moveTo(const std::string &path, std::string &error)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_fd < 0) {
        error = path + ": nothing to move, the recording is not open";
        return false;
    }
    if (std::rename(m_path.c_str(), path.c_str()) != 0) {
        error = path + ": cannot move " + m_path + " into place (" + std::strerror(errno) + ")";
        return false;
    }
    m_path = path;
    return true;
}

bool Recorder::open(const std::string &path, std::string &error,
                    const std::vector<std::string> &comments, int mode)
{
    close();
    std::lock_guard<std::mutex> lock(m_mutex);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOCTTY, 0644);
    if (fd < 0) {
        error = path + ": cannot open for writing (" + std::strerror(errno) + ")";
        return false;
    }
    if (mode >= 0)
        ::fchmod(fd, static_cast<mode_t>(mode));
    m_fd = fd;
    m_path = path;
    m_error.clear();
    m_samples = m_gaps = 0;
    m_haveLast = false;
    m_continuationPending = false;
    m_offset = 0.0;
    m_headerWritten = false;
    m_temperature = false;
    m_buf.clear();
    m_buf.reserve(kFlushBytes + 4096);
    for (const std::string &c : comments)
        m_buf += "# " + c + "\n";
    if (!flushLocked()) {
        error = m_error;
        return false;
    }
    return true;
}

bool Recorder::isOpen() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_fd >= 0;
}

void Recorder::appendGap(const parse::Sample &s)
{
    if (!m_haveLast)
        return; // nothing recorded before it: no gap inside this file
    m_buf += "# gap after t=";
    putNumber(m_buf, m_lastT, true);
    m_buf += ' ';
    m_buf += parse::toString(s.gap);
    if (s.gap == parse::GapReason::Interval) {
        m_buf += " dt=";
        putNumber(m_buf, s.t - m_lastT, false);
        m_buf += " s";
    }
    m_buf += '\n';
    ++m_gaps;
}

void Recorder::appendHeader(bool temperature)
{
    m_headerWritten = true;
    m_temperature = temperature;
    m_buf += temperature ? "t,ex,ey,ez,temp_c\n" : "t,ex,ey,ez\n";
}

void Recorder::appendLine(const parse::Sample &in)
{
    if (!m_headerWritten)
        appendHeader(std::isfinite(in.temp));
    parse::Sample s = in;
    if (m_continuationPending) {
        m_continuationPending = false;
        if (m_haveLast && s.t <= m_lastT) {
            m_offset = m_lastT + 1.0 - s.t;
            s.gap = parse::GapReason::ClockReset;
        } else if (m_haveLast) {
            s.gap = parse::GapReason::Reconnect;
        }
    }
    s.t += m_offset;
    if (s.gap != parse::GapReason::None)
        appendGap(s);
    putNumber(m_buf, s.t, true);
    for (int i = 0; i < 3; ++i) {
        m_buf += ',';
        putNumber(m_buf, s.e[i], false);
    }
    if (m_temperature) {
        m_buf += ',';
        if (std::isfinite(s.temp)) // else an empty field: this sample came without one
            putNumber(m_buf, s.temp, false);
    }
    m_buf += '\n';
    m_lastT = s.t;
    m_haveLast = true;
    ++m_samples;
}

void Recorder::append(const parse::Sample *samples, std::size_t n)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_fd < 0)
        return;
    for (std::size_t i = 0; i < n; ++i) {
        appendLine(samples[i]);
        if (m_buf.size() >= kFlushBytes)
            flushLocked();
    }
    if (nowLocked() - m_lastFlush >= m_interval)
        flushLocked();
}

void Recorder::appendComment(const std::string &text)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_fd < 0)
        return;
    std::string line = "# " + text;
    for (char &c : line)
        if (c == '\n' || c == '\r')
            c = ' ';
    m_buf += line + "\n";
}

void Recorder::flushIfDue()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_fd >= 0 && nowLocked() - m_lastFlush >= m_interval)
        flushLocked();
}

std::chrono::steady_clock::time_point Recorder::nowLocked() const
{
    return m_clock ? m_clock() : std::chrono::steady_clock::now();
}

bool Recorder::flushLocked()
{
    m_lastFlush = nowLocked();
    if (m_fd < 0 || !m_error.empty())
        return m_error.empty();
    std::string why;
    if (!writeAll(m_fd, m_buf.data(), m_buf.size(), why)) {
        m_error = m_path + ": write failed (" + why + "); the recording stops here";
        return false;
    }
    m_buf.clear();
    return true;
}

bool Recorder::flush()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return flushLocked();
}

bool Recorder::sync()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!flushLocked())
        return false;
    if (m_fd >= 0 && ::fsync(m_fd) != 0) {
        m_error = m_path + ": fsync failed (" + std::strerror(errno) + ")";
        return false;
    }
    return true;
}

void Recorder::close()
{
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_fd >= 0 && !m_headerWritten)
            appendHeader(false); // no sample came: still a samples file, with no samples
    }
    sync();
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_fd >= 0)
        ::close(m_fd);
    m_fd = -1;
}

void Recorder::beginContinuation()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_continuationPending = true;
    m_offset = 0.0;
}

double Recorder::timeOffset() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_offset;
}

void Recorder::setFlushInterval(double seconds)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    const double s = seconds < 0.0 ? 0.0 : (seconds > 0.5 ? 0.5 : seconds);
    m_interval = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(s));
}

void Recorder::setClock(Clock clock)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_clock = std::move(clock);
    m_lastFlush = nowLocked();
}

bool Recorder::failed() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return !m_error.empty();
}

std::string Recorder::errorText() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_error;
}

std::uint64_t Recorder::samplesWritten() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_samples;
}

std::uint64_t Recorder::gapsWritten() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_gaps;
}

} // namespace accelcal::acquire
