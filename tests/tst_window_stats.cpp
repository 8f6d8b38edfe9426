// WindowStats (core/signal/window_stats.h): one absurd sample (a glitch, or two fields that ran
// together) affects only the windows that contain it, never the statistics of the rest of the
// recording.
#include "core/signal/window_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_window_stats {

using namespace accelcal;

/// A still sensor in offset-binary counts: 33100 ± 3 counts of noise per axis.
std::vector<Vec3> cleanSeries(std::size_t n)
{
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 3.0);
    std::vector<Vec3> e(n);
    for (Vec3 &v : e)
        v = Vec3(33100.0 + noise(rng), 33300.0 + noise(rng), 36400.0 + noise(rng));
    return e;
}

void expectNear(const Vec3 &got, const Vec3 &want, double relTol, const std::string &what)
{
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(got[a], want[a], relTol * std::abs(want[a])) << what << " axis " << a;
}

TEST(WindowStats, MatchesDirectSums)
{
    const std::vector<Vec3> e = cleanSeries(1000);
    const WindowStats ws(e);
    for (const auto &[b, n] : {std::pair<std::size_t, std::size_t>{0, 2},
                               {3, 17},
                               {100, 600},
                               {0, 1000},
                               {999 - 40, 41},
                               {511, 2}}) {
        Vec3 mean = Vec3::Zero();
        for (std::size_t i = b; i < b + n; ++i)
            mean += e[i];
        mean /= static_cast<double>(n);
        Vec3 ss = Vec3::Zero();
        for (std::size_t i = b; i < b + n; ++i)
            ss += (e[i] - mean).cwiseAbs2();
        const std::string what = "[" + std::to_string(b) + ", " + std::to_string(b + n) + ")";
        expectNear(ws.mean(b, b + n), mean, 1e-13, what + " mean");
        expectNear(ws.variance(b, b + n), ss / static_cast<double>(n - 1), 1e-9,
                   what + " variance");
    }
}

TEST(WindowStats, AGlitchStaysInTheWindowsThatHoldIt)
{
    const std::size_t n = 20000, half = 10;
    const std::vector<Vec3> clean = cleanSeries(n);
    const WindowStats reference(clean);
    const std::vector<double> cleanVar = movingTotalVariance(reference, half);
    for (const std::size_t at : {std::size_t{0}, std::size_t{37}, n / 2, n - 1}) {
        for (const double glitch : {3310833329.0, 1e11, 1e160, 1e300, -1e300}) {
            std::vector<Vec3> e = clean;
            e[at].x() = glitch;
            const WindowStats ws(e);
            const std::vector<double> var = movingTotalVariance(ws, half);
            const std::string what =
                "glitch " + std::to_string(glitch) + " at sample " + std::to_string(at);
            std::size_t checked = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const std::size_t b = i > half ? i - half : 0;
                const std::size_t end = std::min(n, i + half + 1);
                if (at >= b && at < end) {
                    EXPECT_GT(var[i], 1e6) << what << ": window " << i << " holds it";
                    continue;
                }
                ++checked;
                ASSERT_NEAR(var[i], cleanVar[i], 1e-9 * cleanVar[i])
                    << what << ": moving variance at sample " << i;
            }
            EXPECT_GE(checked, n - 2 * half - 1) << what;
            // Long spans that avoid the glitch: the rest of the recording, before and after.
            if (at > 2) {
                expectNear(ws.mean(0, at), reference.mean(0, at), 1e-12, what + " before");
                expectNear(ws.variance(0, at), reference.variance(0, at), 1e-9, what + " before");
            }
            if (at + 3 < n) {
                expectNear(ws.mean(at + 1, n), reference.mean(at + 1, n), 1e-12, what + " after");
                expectNear(ws.variance(at + 1, n), reference.variance(at + 1, n), 1e-9,
                           what + " after");
            }
        }
    }
}

} // namespace tst_window_stats
