#pragma once
// A folder nobody may write to for a test's scope, even when the tests run as root.

#include <QDir>
#include <QFile>
#include <QString>

#include <linux/capability.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace accelcal::test {

/// A folder nobody may write to, for the duration of the scope: mode 0555 and, when the tests
/// run as root (who ignores the mode), CAP_DAC_OVERRIDE cleared from this thread's effective
/// capabilities (the thread that writes: the store, or the GUI writing a PDF) and restored
/// afterwards. The folder is made when it does not exist.
class ReadOnlyFolder
{
public:
    explicit ReadOnlyFolder(const QString &path) : m_path(path)
    {
        QDir().mkpath(path);
        ::chmod(path.toLocal8Bit().constData(), 0555);
        if (::geteuid() == 0 && syscall(SYS_capget, &m_header, m_saved) == 0) {
            __user_cap_data_struct lowered[2] = {m_saved[0], m_saved[1]};
            lowered[0].effective &= ~(1u << CAP_DAC_OVERRIDE);
            m_lowered = syscall(SYS_capset, &m_header, lowered) == 0;
        }
    }
    ~ReadOnlyFolder()
    {
        if (m_lowered)
            syscall(SYS_capset, &m_header, m_saved);
        ::chmod(m_path.toLocal8Bit().constData(), 0755);
    }
    /// True if a file really cannot be created in it (else the test would prove nothing).
    bool isReadOnly() const
    {
        QFile probe(m_path + QStringLiteral("/probe"));
        const bool opened = probe.open(QIODevice::WriteOnly);
        if (opened)
            probe.remove();
        return !opened;
    }

private:
    QString m_path;
    __user_cap_header_struct m_header{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct m_saved[2] = {};
    bool m_lowered = false;
};

} // namespace accelcal::test
