#include "adapters/acquire/pty_endpoint.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace accelcal::acquire {

PtyEndpoint::~PtyEndpoint()
{
    close();
}

bool PtyEndpoint::open(const std::string &linkPath, std::string &error)
{
    close();
    int master = -1;
    int slave = -1;
    char name[256] = {};
    termios raw{};
    cfmakeraw(&raw);
    if (::openpty(&master, &slave, name, &raw, nullptr) != 0) {
        error = std::string("openpty failed: ") + std::strerror(errno);
        return false;
    }
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    ::fcntl(master, F_SETFD, FD_CLOEXEC);
    ::fcntl(slave, F_SETFD, FD_CLOEXEC);
    m_master = master;
    m_slave = slave;
    m_slavePath = name;
    if (!linkPath.empty()) {
        const std::string tmp = linkPath + ".new";
        ::unlink(tmp.c_str());
        if (::symlink(name, tmp.c_str()) != 0 || ::rename(tmp.c_str(), linkPath.c_str()) != 0) {
            error = linkPath + ": cannot create the symlink (" + std::strerror(errno) + ")";
            close();
            return false;
        }
        m_link = linkPath;
    }
    return true;
}

void PtyEndpoint::close()
{
    if (!m_link.empty())
        ::unlink(m_link.c_str());
    m_link.clear();
    if (m_master >= 0)
        ::close(m_master);
    if (m_slave >= 0)
        ::close(m_slave);
    m_master = m_slave = -1;
    m_slavePath.clear();
}

std::size_t PtyEndpoint::write(const char *data, std::size_t n, int timeoutMs)
{
    std::size_t done = 0;
    while (m_master >= 0 && done < n) {
        const ssize_t w = ::write(m_master, data + done, n - done);
        if (w > 0) {
            done += static_cast<std::size_t>(w);
            continue;
        }
        if (w < 0 && errno == EINTR)
            continue;
        if (w < 0 && errno != EAGAIN)
            break;
        pollfd p{m_master, POLLOUT, 0};
        if (::poll(&p, 1, timeoutMs) <= 0)
            break; // nobody reads: the rest is lost, as on a real link
    }
    return done;
}

std::size_t PtyEndpoint::read(std::string &out)
{
    std::size_t total = 0;
    char buf[4096];
    while (m_master >= 0) {
        const ssize_t r = ::read(m_master, buf, sizeof buf);
        if (r <= 0)
            break;
        out.append(buf, static_cast<std::size_t>(r));
        total += static_cast<std::size_t>(r);
    }
    return total;
}

} // namespace accelcal::acquire
