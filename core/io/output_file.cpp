#include "core/io/output_file.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace accelcal {

namespace {

std::string why(const std::string &path, const std::string &what)
{
    return path + ": " + what;
}

std::string folderOf(const std::string &path)
{
    const std::size_t slash = path.rfind('/');
    if (slash == std::string::npos)
        return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string nameOf(const std::string &path)
{
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// Follows symbolic links (a dangling one names the file it would create). False on a loop.
bool followLinks(std::string path, std::string &final, std::string &error)
{
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st;
        if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) {
            final = path;
            return true;
        }
        char buf[PATH_MAX];
        const ssize_t n = ::readlink(path.c_str(), buf, sizeof buf - 1);
        if (n < 0) {
            error = why(path, std::string("cannot read the symbolic link (") +
                                  std::strerror(errno) + ")");
            return false;
        }
        std::string next(buf, static_cast<std::size_t>(n));
        if (next.empty() || next.front() != '/')
            next = folderOf(path) + "/" + next;
        path = next;
    }
    error = why(path, "too many levels of symbolic links (a loop?)");
    return false;
}

bool writeAll(int fd, const char *p, std::size_t n, std::string &error, const std::string &path)
{
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR)
                continue;
            error = why(path, std::string("write failed: ") + std::strerror(errno));
            return false;
        }
        p += w;
        n -= static_cast<std::size_t>(w);
    }
    return true;
}

} // namespace

bool resolveOutput(const std::string &path, OutputTarget &target, std::string &error)
{
    if (path.empty()) {
        error = "no output file named (an empty path)";
        return false;
    }
    std::string final;
    if (!followLinks(path, final, error))
        return false;
    target = OutputTarget{};
    target.path = final;
    const std::string shown = final == path ? path : path + " (a link to " + final + ")";
    struct stat st;
    if (::stat(final.c_str(), &st) != 0) {
        if (errno != ENOENT) {
            error = why(shown, std::strerror(errno));
            return false;
        }
        struct stat dir;
        const std::string folder = folderOf(final);
        if (::stat(folder.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode)) {
            error = why(shown, "its folder " + folder + " does not exist");
            return false;
        }
        if (!final.empty() && final.back() == '/') {
            error = why(shown, "names a folder, not a file");
            return false;
        }
        target.kind = OutputTarget::Kind::NewFile;
        return true;
    }
    if (S_ISREG(st.st_mode)) {
        target.kind = OutputTarget::Kind::RegularFile;
        target.mode = st.st_mode & 07777;
        return true;
    }
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
        target.kind = OutputTarget::Kind::Stream;
        return true;
    }
    if (S_ISDIR(st.st_mode))
        error = why(shown, "is a folder, not a file: name a file inside it");
    else if (S_ISSOCK(st.st_mode))
        error =
            why(shown, "is a socket, not a file: AccelCal writes only files, devices and FIFOs");
    else if (S_ISBLK(st.st_mode))
        error = why(shown, "is a block device (a disk), not a file: AccelCal does not write to it");
    else
        error = why(shown, "is neither a file, a character device nor a FIFO");
    return false;
}

OutputFile::~OutputFile()
{
    cancel();
}

bool OutputFile::open(const std::string &path, std::string &error)
{
    cancel();
    m_error.clear();
    m_refused = false;
    if (!resolveOutput(path, m_target, error)) {
        m_refused = true;
        return false;
    }
    if (m_target.kind == OutputTarget::Kind::Stream) {
        m_fd = ::open(m_target.path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
        if (m_fd < 0) {
            error = why(path, std::string("cannot open for writing: ") + std::strerror(errno));
            return false;
        }
        return true;
    }
    // The temporary beside the target, created exclusively (never an existing name); with mode
    // 0666 the umask applies as it would to the file itself.
    static std::atomic<unsigned> counter{0};
    const std::string folder = folderOf(m_target.path);
    const std::string base = nameOf(m_target.path);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string temp = folder + "/." + base + ".accelcal-" + std::to_string(::getpid()) +
                                 "-" + std::to_string(counter++) + ".tmp";
        m_fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (m_fd >= 0) {
            m_temp = temp;
            break;
        }
        if (errno != EEXIST) {
            error = why(path, std::string("cannot create a file in ") + folder + ": " +
                                  std::strerror(errno));
            return false;
        }
    }
    if (m_fd < 0) {
        error = why(path, "cannot create a temporary file beside it");
        return false;
    }
    if (m_target.kind == OutputTarget::Kind::RegularFile) {
        struct stat st;
        if (::stat(m_target.path.c_str(), &st) == 0) {
            // The owner where permitted (root writing a user's file); the mode always.
            if (::fchown(m_fd, st.st_uid, st.st_gid) != 0) {
                // Not permitted: the file becomes the writer's, as any rewrite makes it.
            }
            ::fchmod(m_fd, st.st_mode & 07777);
        }
    }
    return true;
}

bool OutputFile::write(std::string_view bytes)
{
    if (m_fd < 0)
        return false;
    if (!m_error.empty())
        return false;
    return writeAll(m_fd, bytes.data(), bytes.size(), m_error, m_target.path);
}

bool OutputFile::commit(std::string &error)
{
    if (m_fd < 0) {
        error = why(m_target.path, "not open for writing");
        return false;
    }
    if (!m_error.empty()) {
        error = m_error;
        cancel();
        return false;
    }
    const bool isFile = !m_temp.empty();
    if (isFile && ::fsync(m_fd) != 0) {
        error =
            why(m_target.path, std::string("cannot write to the disk: ") + std::strerror(errno));
        cancel();
        return false;
    }
    const int fd = m_fd;
    m_fd = -1;
    if (::close(fd) != 0) {
        error = why(m_target.path, std::string("write failed: ") + std::strerror(errno));
        if (isFile)
            ::unlink(m_temp.c_str());
        m_temp.clear();
        return false;
    }
    if (isFile) {
        if (::rename(m_temp.c_str(), m_target.path.c_str()) != 0) {
            error = why(m_target.path,
                        std::string("cannot put the file in place: ") + std::strerror(errno));
            ::unlink(m_temp.c_str());
            m_temp.clear();
            return false;
        }
        m_temp.clear();
    }
    return true;
}

void OutputFile::cancel()
{
    if (m_fd >= 0) {
        ::close(m_fd);
        m_fd = -1;
    }
    if (!m_temp.empty()) {
        ::unlink(m_temp.c_str());
        m_temp.clear();
    }
}

bool writeOutputFile(const std::string &path, std::string_view bytes, std::string &error,
                     bool *refused)
{
    OutputFile out;
    const bool ok = out.open(path, error) && (out.write(bytes), out.commit(error));
    if (refused)
        *refused = out.refused();
    return ok;
}

} // namespace accelcal
