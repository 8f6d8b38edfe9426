#pragma once
/// \file pty_endpoint.h
/// The device end of a pseudo-terminal pair (openpty): what `accelcal sim-device` and the
/// end-to-end tests write samples into, so a SerialSource can read them from the slave path
/// exactly as from a USB-serial adapter. Optional symlink (made atomically, so a reader that
/// retries the link path always sees either the old or the new pty). POSIX, no Qt.
/// Not thread-safe: one thread owns it.

#include <cstddef>
#include <string>

namespace accelcal::acquire {

class PtyEndpoint
{
public:
    PtyEndpoint() = default;
    ~PtyEndpoint();
    PtyEndpoint(const PtyEndpoint &) = delete;
    PtyEndpoint &operator=(const PtyEndpoint &) = delete;

    /// Opens a new pty pair in raw mode and, if `linkPath` is not empty, points the symlink
    /// there at the slave. Returns false with `error` set on failure.
    bool open(const std::string &linkPath, std::string &error);
    /// "Unplugs": closes both ends (a client reading the slave sees the port vanish). The
    /// symlink is removed.
    void close();
    bool isOpen() const { return m_master >= 0; }
    /// The slave device path, e.g. "/dev/pts/7" (empty when closed).
    const std::string &slavePath() const { return m_slavePath; }

    /// Writes to the client, waiting at most `timeoutMs` for room when the pty buffer is full;
    /// returns the bytes written (the rest is dropped, as a UART with nobody reading would).
    std::size_t write(const char *data, std::size_t n, int timeoutMs = 200);
    /// Appends what the client wrote (non-blocking) to `out`; returns the byte count.
    std::size_t read(std::string &out);

private:
    int m_master = -1;
    int m_slave = -1; ///< kept open so the pty never hangs up while no client is attached
    std::string m_slavePath;
    std::string m_link;
};

} // namespace accelcal::acquire
