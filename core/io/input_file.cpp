#include "core/io/input_file.h"

#include "core/base/input_error.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

namespace accelcal {

DiagnosisArg fileKind(const char *what)
{
    const std::string w = what;
    const auto &words = diagnosisWords();
    return std::find(words.begin(), words.end(), w) != words.end() ? DiagnosisArg::word(w)
                                                                   : DiagnosisArg::name(w);
}

namespace {

DiagnosisArg systemReason(int e)
{
    return DiagnosisArg::name(std::strerror(e));
}

} // namespace

InputFile::InputFile(const std::string &path, const char *what) : m_path(path), m_what(what)
{
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, for ever.
    m_fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (m_fd < 0) {
        const int e = errno;
        struct stat st;
        if (::stat(path.c_str(), &st) == 0 && S_ISSOCK(st.st_mode))
            throw InputError(path, Diagnosis{DiagnosisCode::FileIsSocket, {fileKind(what)}, {}});
        throw InputError(
            path, Diagnosis{DiagnosisCode::FileCannotOpen, {fileKind(what), systemReason(e)}, {}});
    }
    struct stat st;
    if (::fstat(m_fd, &st) != 0) {
        const int e = errno;
        ::close(m_fd);
        throw InputError(
            path, Diagnosis{DiagnosisCode::FileCannotRead, {fileKind(what), systemReason(e)}, {}});
    }
    if (S_ISDIR(st.st_mode)) {
        ::close(m_fd);
        throw InputError(path, Diagnosis{DiagnosisCode::FileIsFolder, {fileKind(what)}, {}});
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
                throw InputError(m_path, Diagnosis{DiagnosisCode::FileFifoSilent,
                                                   {DiagnosisArg::integer(kFifoWaitMs / 1000)},
                                                   {}});
            m_started = true;
        }
        const ssize_t n = ::read(m_fd, buf, size);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            throw InputError(m_path, Diagnosis{DiagnosisCode::FileReadError,
                                               {fileKind(m_what.c_str()), systemReason(errno)},
                                               {}});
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
            throw InputError(
                path, Diagnosis{DiagnosisCode::FileTooLarge,
                                {DiagnosisArg::integer(static_cast<long long>(maxBytes >> 20)),
                                 fileKind(what)},
                                {}});
        text.append(chunk, n);
    }
    return text;
}

} // namespace accelcal
