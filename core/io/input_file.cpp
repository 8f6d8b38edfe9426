#include "core/io/input_file.h"

#include "core/base/input_error.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

namespace accelcal {

InputFile::InputFile(const std::string &path, const char *what) : m_path(path), m_what(what)
{
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, for ever.
    m_fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (m_fd < 0) {
        const int e = errno;
        struct stat st;
        if (::stat(path.c_str(), &st) == 0 && S_ISSOCK(st.st_mode))
            throw InputError(path, std::string("is a socket, not a ") + what);
        throw InputError(path, std::string("cannot open the ") + what + " for reading (" +
                                   std::strerror(e) + ")");
    }
    struct stat st;
    if (::fstat(m_fd, &st) != 0) {
        const int e = errno;
        ::close(m_fd);
        throw InputError(path,
                         std::string("cannot read the ") + what + " (" + std::strerror(e) + ")");
    }
    if (S_ISDIR(st.st_mode)) {
        ::close(m_fd);
        throw InputError(path, std::string("is a folder, not a ") + what);
    }
    m_fifo = S_ISFIFO(st.st_mode);
    // Reading blocks again from here on: a pipe or a device that is slow to deliver is waited
    // for, as any reader would.
    const int flags = ::fcntl(m_fd, F_GETFL);
    if (flags >= 0)
        ::fcntl(m_fd, F_SETFL, flags & ~O_NONBLOCK);
}

InputFile::~InputFile()
{
    if (m_fd >= 0)
        ::close(m_fd);
}

std::size_t InputFile::read(char *buf, std::size_t size)
{
    for (;;) {
        if (m_fifo && !m_started) {
            // A FIFO's writer may come a moment after its reader (both started together): wait
            // for it, a while, rather than take "no writer yet" for an empty file.
            pollfd p{m_fd, POLLIN, 0};
            const int ready = ::poll(&p, 1, kFifoWaitMs);
            if (ready < 0 && errno == EINTR)
                continue;
            if (ready == 0)
                throw InputError(m_path, "is a FIFO that no program wrote to in " +
                                             std::to_string(kFifoWaitMs / 1000) +
                                             " s: nothing to read (start the program that writes "
                                             "it first)");
            m_started = true;
        }
        const ssize_t n = ::read(m_fd, buf, size);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            throw InputError(m_path, "read error: the " + m_what +
                                         " could not be read completely (" + std::strerror(errno) +
                                         ")");
        }
        return static_cast<std::size_t>(n);
    }
}

std::string binaryContentMessage(unsigned long long offset, const char *what,
                                 const std::string &advice)
{
    return "binary content (a NUL byte at byte " + std::to_string(offset) + "): this is not a " +
           what + (advice.empty() ? std::string() : "; " + advice);
}

std::string readSmallTextFile(const std::string &path, std::size_t maxBytes, const char *what)
{
    InputFile in(path, what);
    std::string text;
    char chunk[1 << 16];
    for (std::size_t n; (n = in.read(chunk, sizeof chunk)) > 0;) {
        if (const void *nul = std::memchr(chunk, 0, n))
            throw InputError(path, binaryContentMessage(
                                       text.size() + static_cast<std::size_t>(
                                                         static_cast<const char *>(nul) - chunk),
                                       what));
        if (text.size() + n > maxBytes)
            throw InputError(path, "is larger than " + std::to_string(maxBytes >> 20) +
                                       " MB: this is not a " + what);
        text.append(chunk, n);
    }
    return text;
}

} // namespace accelcal
