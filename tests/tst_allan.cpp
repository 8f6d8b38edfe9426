#include "core/signal/allan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

// This file's helpers and cases, in a namespace of its own: the test executables are unity
// builds (tests/CMakeLists.txt), where the files of a batch share one translation unit.
namespace tst_allan {

using namespace accelcal;

std::vector<Vec3> whiteNoise(std::size_t n, const Vec3 &sd, unsigned seed, double offset = 0.0)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<Vec3> y(n);
    for (Vec3 &v : y)
        v = Vec3(offset + sd.x() * g(rng), offset + sd.y() * g(rng), offset + sd.z() * g(rng));
    return y;
}

/// The definition, computed directly: averages over clusters of m samples, overlapping.
double directAdev(const std::vector<Vec3> &y, std::size_t m, int axis)
{
    const std::size_t n = y.size();
    double acc = 0.0;
    std::size_t count = 0;
    for (std::size_t j = 0; j + 2 * m <= n; ++j) {
        double a = 0.0;
        double b = 0.0;
        for (std::size_t i = 0; i < m; ++i) {
            a += y[j + i](axis);
            b += y[j + m + i](axis);
        }
        const double d = (b - a) / static_cast<double>(m);
        acc += d * d;
        ++count;
    }
    return std::sqrt(acc / (2.0 * static_cast<double>(count)));
}

TEST(Allan, MatchesTheDefinitionComputedDirectly)
{
    const auto y = whiteNoise(600, Vec3(1.0, 2.0, 0.5), 1, 32768.0);
    const AllanResult r = allanDeviation(y, 0.01);
    ASSERT_GT(r.points.size(), 5u);
    for (const AllanPoint &p : r.points) {
        const auto m = static_cast<std::size_t>(std::lround(p.tau / 0.01));
        for (int a = 0; a < 3; ++a)
            EXPECT_NEAR(p.deviation(a), directAdev(y, m, a), 1e-9 * (1.0 + p.deviation(a)))
                << "m " << m;
    }
    EXPECT_LE(r.points.back().tau, 600 / 4 * 0.01 + 1e-12);
}

TEST(Allan, WhiteNoiseGivesItsDensity)
{
    const double tau0 = 0.01; // 100 Hz
    const auto y = whiteNoise(40000, Vec3(1.0, 2.0, 0.5), 2);
    const AllanResult r = allanDeviation(y, tau0);
    // σ(τ) = σ·sqrt(τ0/τ): density N = σ·sqrt(τ0).
    EXPECT_NEAR(r.whiteNoiseDensity.x(), 0.1, 0.003);
    EXPECT_NEAR(r.whiteNoiseDensity.y(), 0.2, 0.006);
    EXPECT_NEAR(r.whiteNoiseDensity.z(), 0.05, 0.0015);
    EXPECT_NEAR(r.points.front().deviation.x(), 1.0, 0.02);
}

TEST(Allan, RandomWalkRisesWithTheSquareRootOfTau)
{
    // Rate random walk: y is a random walk with steps of sd q per sample, K = q/sqrt(τ0), and
    // σ(τ) = K·sqrt(τ/3) (IEEE 952 table C.2).
    const double tau0 = 0.01;
    const double q = 0.01;
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0.0, q);
    std::vector<Vec3> y(40000);
    Vec3 walk = Vec3::Zero();
    for (Vec3 &v : y) {
        walk += Vec3(g(rng), g(rng), g(rng));
        v = walk;
    }
    const AllanResult r = allanDeviation(y, tau0);
    const double K = q / std::sqrt(tau0);
    for (const AllanPoint &p : r.points) {
        if (p.tau < 1.0 || p.tau > 20.0)
            continue;
        for (int a = 0; a < 3; ++a)
            EXPECT_NEAR(p.deviation(a) / (K * std::sqrt(p.tau / 3.0)), 1.0, 0.35) << p.tau;
    }
}

TEST(Allan, BiasInstabilityIsTheFloorOverPointSixSixFour)
{
    // White noise plus a random walk: σ falls, flattens, rises; B = min σ / 0.664.
    auto y = whiteNoise(40000, Vec3::Constant(1.0), 4);
    std::mt19937 rng(5);
    std::normal_distribution<double> g(0.0, 0.002);
    Vec3 walk = Vec3::Zero();
    for (Vec3 &v : y) {
        walk += Vec3(g(rng), g(rng), g(rng));
        v += walk;
    }
    const AllanResult r = allanDeviation(y, 0.01);
    double minX = std::numeric_limits<double>::infinity();
    for (const AllanPoint &p : r.points)
        minX = std::min(minX, p.deviation.x());
    EXPECT_NEAR(r.biasInstability.x(), minX / 0.6643, 1e-3 * minX);
    EXPECT_GT(r.biasInstabilityTau.x(), r.points.front().tau);
    EXPECT_LT(r.biasInstabilityTau.x(), r.points.back().tau);
}

TEST(Allan, ImpossibleInputIsRefused)
{
    EXPECT_THROW(allanDeviation(whiteNoise(5, Vec3::Ones(), 1), 0.01), std::invalid_argument);
    EXPECT_THROW(allanDeviation(whiteNoise(100, Vec3::Ones(), 1), 0.0), std::invalid_argument);
    EXPECT_THROW(allanDeviation(whiteNoise(100, Vec3::Ones(), 1), std::nan("")),
                 std::invalid_argument);
}

TEST(Allan, InPlaceGivesTheSameBitsAsTheCopy)
{
    const std::vector<Vec3> y = whiteNoise(5000, Vec3(3.0, 1.0, 0.5), 4, 32768.0);
    const AllanResult a = allanDeviation(y, 0.01);
    std::vector<Vec3> work = y;
    const AllanResult b = allanDeviationInPlace(work, 0.01);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_EQ(a.points[i].tau, b.points[i].tau);
        EXPECT_EQ(a.points[i].deviation, b.points[i].deviation) << i;
    }
    EXPECT_EQ(a.whiteNoiseDensity, b.whiteNoiseDensity);
    EXPECT_EQ(a.biasInstability, b.biasInstability);
}

TEST(IntervalMedian, IsTheMedianOfAllIntervalsInFewDistinctValuesOrMany)
{
    // A device clock (few distinct intervals), and a jittered one (all distinct, past the cap).
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-2e-4, 2e-4);
    for (const bool jittered : {false, true}) {
        for (const std::size_t n : {2u, 3u, 1000u, 1001u}) {
            IntervalMedian m(64);
            std::vector<double> t, dt;
            for (std::size_t i = 0; i < n; ++i) {
                t.push_back(std::stod(std::to_string(static_cast<double>(i) / 1000.0)) +
                            (jittered ? jitter(rng) + 1e-3 * static_cast<double>(i) : 0.0));
                m.add(t.back());
            }
            for (std::size_t i = 0; i + 1 < n; ++i)
                dt.push_back(t[i + 1] - t[i]);
            std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
            EXPECT_EQ(m.intervals(), n - 1);
            EXPECT_EQ(m.median(), dt[dt.size() / 2]) << jittered << " " << n;
            EXPECT_EQ(m.distinctOverflow() > 0, jittered && n > 64) << n;
        }
    }
}

} // namespace tst_allan
