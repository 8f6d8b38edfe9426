// Live chart refresh cost against the length of the history (1 k, 100 k, 600 k samples per
// axis, the whole history in view), decimated (what the application does) against handing Qt
// Charts the raw points (the baseline the issue names), in the same run; and the GUI process's
// CPU while streaming the simulator at 1 kHz, with the traces drawn as the application draws
// them and, as the baseline, handed to Qt Charts' series. Each frame is replace() plus a
// synchronous render of the chart widget (QWidget::grab), offscreen.
#include "ui/acquisition.h"
#include "ui/connection_panel.h"
#include "ui/live_chart.h"
#include "ui/main_window.h"

#include <QApplication>
#include <QChartView>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include <sys/resource.h>

using namespace accelcal;
using namespace accelcal::ui;

namespace {

QApplication &app()
{
    static int argc = 1;
    static char name[] = "bench_live_chart";
    static char *argv[] = {name, nullptr};
    static QApplication *a = new QApplication(argc, argv);
    return *a;
}

SampleHistory makeHistory(std::size_t n, double rate)
{
    SampleHistory h;
    std::mt19937 rng(1);
    std::normal_distribution<double> g(0.0, 4.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / rate;
        h.append(t, Vec3(300.0 * std::sin(t) + g(rng), g(rng), 16384.0 + g(rng)));
    }
    return h;
}

void BM_RefreshDecimated(benchmark::State &state)
{
    app();
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    const SampleHistory h = makeHistory(n, 1000.0);
    LiveChart chart;
    chart.resize(1000, 500);
    chart.setHistory(&h);
    chart.setWindowSeconds(static_cast<double>(n) / 1000.0); // the whole history in view
    chart.show();
    for (auto _ : state) {
        chart.refresh();
        benchmark::DoNotOptimize(chart.chartView()->grab());
    }
    state.counters["points_drawn"] = chart.lastPointCount();
}

void BM_RefreshRawPoints(benchmark::State &state)
{
    app();
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    const SampleHistory h = makeHistory(n, 1000.0);
    QList<QPointF> pts[3];
    for (int k = 0; k < 3; ++k) {
        pts[k].reserve(static_cast<qsizetype>(n));
        for (std::size_t i = 0; i < n; ++i)
            pts[k].append(QPointF(h.t(i), h.channel(k).value(i)));
    }
    LiveChart chart;
    chart.resize(1000, 500);
    chart.setPaused(true); // only the raw points are drawn
    chart.show();
    for (auto _ : state) {
        chart.drawRawForBenchmark(pts);
        benchmark::DoNotOptimize(chart.chartView()->grab());
    }
    state.counters["points_drawn"] = static_cast<double>(3 * n);
}

double cpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void BM_StreamingCpu1kHz(benchmark::State &state)
{
    app();
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("s.ini")), QSettings::IniFormat);
    MainWindow w(&settings);
    w.resize(1200, 750);
    w.show();
    w.connectionPanel()->setKind(ConnectionPanel::Kind::Simulator);
    // 1 kHz simulated sensor in real time; the live chart redraws at 30 Hz.
    w.connectionPanel()->setSimulatorRate(1000.0);
    // Arg 1: 0 the application's polylines, 1 the traces handed to Qt Charts' series (the path
    // before, the baseline), in the same run.
    w.liveChart()->setRenderer(state.range(1) == 0 ? LiveChart::Renderer::Polyline
                                                   : LiveChart::Renderer::QtChartsSeries);
    for (auto _ : state) {
        w.connectSource();
        QTest::qWait(1000); // settle
        const double c0 = cpuSeconds();
        QElapsedTimer clock;
        clock.start();
        QTest::qWait(static_cast<int>(state.range(0)));
        const double wall = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
        state.counters["cpu_percent"] = 100.0 * (cpuSeconds() - c0) / wall;
        state.counters["samples_per_s"] = w.acquisition()->health().samplesPerSecond;
        w.disconnectSource();
    }
}

} // namespace

BENCHMARK(BM_RefreshDecimated)->Arg(1000)->Arg(100000)->Arg(600000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RefreshRawPoints)->Arg(1000)->Arg(100000)->Arg(600000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StreamingCpu1kHz)
    ->Args({10000, 0})
    ->Args({10000, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
