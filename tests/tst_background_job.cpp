// The GUI's one helper for long work (ui/background_job.h): the work runs off the GUI thread,
// the completion on it with the work's time, one run at a time, and the destructor asks a
// running worker to stop and waits for it.
#include "support/gui_support.h"
#include "ui/background_job.h"

#include <gtest/gtest.h>

#include <QThread>

#include <atomic>
#include <memory>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_background_job {

using namespace accelcal;
using accelcal::guitest::guiApp;

TEST(BackgroundJob, WorkRunsOffTheGuiThreadAndDoneOnItWithTheWorksTime)
{
    guiApp();
    ui::BackgroundJob job;
    QThread *workThread = nullptr, *doneThread = nullptr;
    double seconds = -1.0;
    std::atomic<bool> release{false};
    ASSERT_TRUE(job.start(
        [&] {
            workThread = QThread::currentThread();
            while (!release.load())
                QThread::msleep(5);
            QThread::msleep(50);
        },
        [&](double s) {
            doneThread = QThread::currentThread();
            seconds = s;
        }));
    EXPECT_TRUE(job.isRunning());
    // One run at a time: a second start while the first runs is refused and runs nothing.
    bool secondRan = false;
    EXPECT_FALSE(job.start([&] { secondRan = true; }, [](double) {}));
    release.store(true);
    ASSERT_TRUE(QTest::qWaitFor([&] { return !job.isRunning(); }, 10000));
    EXPECT_FALSE(secondRan);
    EXPECT_NE(workThread, nullptr);
    EXPECT_NE(workThread, QThread::currentThread());
    EXPECT_EQ(doneThread, QThread::currentThread());
    EXPECT_GE(seconds, 0.05);
    EXPECT_LT(seconds, 10.0);

    // Done, it takes the next run.
    int runs = 0;
    ASSERT_TRUE(job.start([&] { ++runs; }, [&](double) { ++runs; }));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !job.isRunning(); }, 10000));
    EXPECT_EQ(runs, 2);
}

TEST(BackgroundJob, TheDestructorCancelsAndWaitsAndDropsTheCompletion)
{
    guiApp();
    auto stop = std::make_shared<std::atomic<bool>>(false);
    auto finished = std::make_shared<std::atomic<bool>>(false);
    bool done = false;
    {
        ui::BackgroundJob job;
        job.setCancel([stop] { stop->store(true); });
        ASSERT_TRUE(job.start(
            [stop, finished] {
                while (!stop->load()) // stops only when cancelled
                    QThread::msleep(5);
                finished->store(true);
            },
            [&](double) { done = true; }));
        QThread::msleep(20);
    } // cancels, waits for the worker
    EXPECT_TRUE(stop->load());
    EXPECT_TRUE(finished->load());
    QCoreApplication::processEvents();
    EXPECT_FALSE(done);
}

} // namespace tst_background_job
