#pragma once
/// \file input_file.h
/// Opening and reading the files the user names as input, in bounded time and memory
/// (docs/formats.md, "Inputs"): a folder or a socket is refused by name; a FIFO is opened without
/// blocking, and one that no program writes to within kFifoWaitMs is refused instead of waited
/// on for ever; reading
/// goes in chunks, so nothing is held that a reader does not keep; the small files (JSON) have a
/// size limit and binary content (a NUL byte) stops a text reader at once. Plain POSIX, no Qt.

#include "core/base/diagnosis.h"

#include <cstddef>
#include <string>

namespace accelcal {

/// How long a reader waits for a program to write to a FIFO it opened, ms.
constexpr int kFifoWaitMs = 5000;

/// An open input; closes on destruction.
/// The kind of file `what` names ("samples file") as a diagnosis cites it: a word of
/// diagnosisWords() the GUI translates, or the text as it is.
DiagnosisArg fileKind(const char *what);

class InputFile
{
public:
    /// Opens `path`, `what` naming it in messages ("samples file"). Throws InputError.
    InputFile(const std::string &path, const char *what);
    ~InputFile();
    InputFile(const InputFile &) = delete;
    InputFile &operator=(const InputFile &) = delete;

    /// Reads up to `size` bytes; 0 at the end. Throws InputError on a read error, and on a FIFO
    /// that nobody writes to within kFifoWaitMs of the first read.
    std::size_t read(char *buf, std::size_t size);
    const std::string &path() const { return m_path; }

private:
    std::string m_path;
    std::string m_what;
    int m_fd = -1;
    bool m_fifo = false;
    bool m_started = false;
};

/// The largest JSON file AccelCal reads, bytes (a session of 100,000 trials is about 20 MB).
constexpr std::size_t kMaxJsonBytes = 32u << 20;

/// The whole of a small text file, at most `maxBytes`. Throws InputError naming the file when it
/// is larger, or holds a NUL byte (binary content: the byte's offset is named).
std::string readSmallTextFile(const std::string &path, std::size_t maxBytes, const char *what);

/// The message for binary content: "binary content (a NUL byte at byte OFFSET): this is not a
/// WHAT", with `advice` after it when given.
std::string binaryContentMessage(unsigned long long offset, const char *what,
                                 const std::string &advice = {});

} // namespace accelcal
