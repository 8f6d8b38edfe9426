#pragma once
// Support for the GUI tests: one QApplication for the process (the tests wait on its event loop
// with QTest::qWaitFor), and the virtual serial device (core SimDevice behind an in-process pty)
// run faster than real time.
#include "adapters/acquire/pty_endpoint.h"
#include "adapters/acquire/sim_device.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTest>
#include <QTimer>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

/// GoogleTest prints QStrings as text (found by argument-dependent lookup: QString is global).
inline void PrintTo(const QString &s, std::ostream *os)
{
    *os << '"' << s.toStdString() << '"';
}

namespace accelcal::guitest {

inline QApplication &guiApp()
{
    static int argc = 1;
    static char name[] = "tst_gui";
    static char *argv[] = {name, nullptr};
    static QApplication *app = new QApplication(argc, argv); // lives until exit
    return *app;
}

/// Answers the next modal dialog (file dialog, message box) as a user would: once one is open,
/// `answer` is called with it from inside the dialog's own event loop, once.
inline void answerNextModal(std::function<void(QWidget *)> answer)
{
    auto *timer = new QTimer(&guiApp());
    timer->setInterval(10);
    QObject::connect(timer, &QTimer::timeout, timer, [timer, answer = std::move(answer)] {
        QWidget *dialog = QApplication::activeModalWidget();
        if (!dialog)
            return;
        timer->stop();
        timer->deleteLater();
        answer(dialog);
    });
    timer->start();
}

/// The virtual serial device on its own thread: device time runs `speed` times faster than
/// host time. Commands are applied between writes.
class PtyDevice
{
public:
    PtyDevice(const acquire::SimDeviceOptions &opt, double speed) : m_dev(opt), m_speed(speed)
    {
        std::string error;
        m_ok = m_pty.open({}, error);
        m_error = error;
        m_path = m_pty.slavePath();
        if (m_ok)
            m_thread = std::thread([this] { run(); });
    }
    ~PtyDevice()
    {
        m_stop = true;
        if (m_thread.joinable())
            m_thread.join();
    }
    bool ok() const { return m_ok; }
    const std::string &error() const { return m_error; }
    std::string path() const { return m_path; }
    const sim::SensorTruth &truth() const { return m_dev.truth(); }

    /// Mounts R; returns at once. poseT() tells the device time it took effect (−1: pending).
    void pose(const Mat3 &R)
    {
        m_poseT.store(-1.0);
        post([this, R] {
            m_dev.setPose(R);
            m_poseT.store(m_dev.now());
        });
    }
    double poseT() const { return m_poseT.load(); }
    void slide(double mm, double seconds)
    {
        post([this, mm, seconds] {
            const auto r =
                m_dev.command("slide " + std::to_string(mm) + " " + std::to_string(seconds));
            std::lock_guard<std::mutex> lock(m_replyMutex);
            m_reply = r.text;
        });
    }
    /// The last caliper reading reported by the device (mm), 0 before the first.
    double caliper() const { return m_caliper.load(); }
    int slidesFinished() const { return m_slides.load(); }
    std::string lastReply() const
    {
        std::lock_guard<std::mutex> lock(m_replyMutex);
        return m_reply;
    }

private:
    void post(std::function<void()> f)
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_queue.push_back(std::move(f));
    }
    void run()
    {
        QElapsedTimer clock;
        clock.start();
        const double t0 = m_dev.now();
        std::string bytes;
        while (!m_stop) {
            {
                std::lock_guard<std::mutex> lock(m_mutex);
                for (auto &f : m_queue)
                    f();
                m_queue.clear();
            }
            bytes.clear();
            m_dev.produce(t0 + static_cast<double>(clock.nsecsElapsed()) * 1e-9 * m_speed, bytes);
            if (!bytes.empty())
                m_pty.write(bytes.data(), bytes.size());
            std::string in;
            m_pty.read(in); // the client may write; the device ignores it here
            const std::string ev = m_dev.takeEvent();
            if (!ev.empty()) {
                m_caliper.store(std::stod(ev.substr(8)));
                ++m_slides;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    }

    acquire::SimDevice m_dev;
    acquire::PtyEndpoint m_pty;
    double m_speed;
    bool m_ok = false;
    std::string m_error;
    std::string m_path;
    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    std::mutex m_mutex;
    std::vector<std::function<void()>> m_queue;
    std::atomic<double> m_caliper{0.0};
    std::atomic<int> m_slides{0};
    std::atomic<double> m_poseT{0.0};
    mutable std::mutex m_replyMutex;
    std::string m_reply;
};

} // namespace accelcal::guitest
