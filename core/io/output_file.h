#pragma once
/// \file output_file.h
/// The one way AccelCal writes a file the user named (docs/formats.md, "Outputs"). Nothing but
/// the named output is touched, and it is only ever replaced when it is a regular file:
/// - a new name, or an existing regular file: written to a temporary beside it and renamed over
///   it at commit(), so a failure leaves the earlier file as it was; an existing file keeps its
///   mode (and owner, where permitted), a new one gets 0666 less the umask;
/// - a symbolic link: followed to its final target, which is then treated as above (the link
///   stays a link);
/// - a character device (a terminal, /dev/null), or a FIFO: written directly, never renamed over;
/// - a directory, a socket or a block device: refused, naming the kind.
/// Plain POSIX, no Qt.

#include <string>
#include <string_view>

namespace accelcal {

/// What an output path names, after symbolic links.
struct OutputTarget
{
    enum class Kind {
        NewFile,     ///< nothing there yet (its folder exists)
        RegularFile, ///< an existing regular file: replaced atomically, mode kept
        Stream,      ///< a character device or a FIFO: written directly
    };
    std::string path; ///< the final target (the link's target for a symbolic link)
    Kind kind = Kind::NewFile;
    unsigned mode = 0; ///< RegularFile: its permission bits, kept
};

/// Resolves `path` by the rules above. False with `error` ("path: why") when it names nothing
/// AccelCal may write (empty, a directory, a socket, a block device, a missing folder, a link
/// loop). A refused target is the user's input: callers report it as bad input (exit 2).
bool resolveOutput(const std::string &path, OutputTarget &target, std::string &error);

/// Writing one output. open() resolves and opens it; write() appends; commit() finishes it (the
/// rename, for a file); anything not committed is discarded, and the earlier file is untouched.
class OutputFile
{
public:
    OutputFile() = default;
    ~OutputFile();
    OutputFile(const OutputFile &) = delete;
    OutputFile &operator=(const OutputFile &) = delete;

    /// False with `error`; `refused()` then tells a refused target (bad input) from a failure
    /// to create the file (permissions, a full disk: a run-time failure).
    bool open(const std::string &path, std::string &error);
    bool refused() const { return m_refused; }
    /// Appends; false (and every later write false) once a write failed.
    bool write(std::string_view bytes);
    /// Flushes and, for a file, renames the temporary over the target. False with `error`
    /// ("path: why", e.g. "No space left on device").
    bool commit(std::string &error);
    /// Discards what was written (the temporary is removed; a stream keeps what it got).
    void cancel();
    const OutputTarget &target() const { return m_target; }

private:
    OutputTarget m_target;
    std::string m_temp; ///< the temporary beside a file target; empty for a stream
    std::string m_error;
    int m_fd = -1;
    bool m_refused = false;
};

/// The whole output at once, by the same rules. False with `error`; `refused` (optional) says
/// whether the target itself was refused.
bool writeOutputFile(const std::string &path, std::string_view bytes, std::string &error,
                     bool *refused = nullptr);

} // namespace accelcal
