#include "core/signal/allan.h"

#include "core/model/constants.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace accelcal {

namespace {

std::vector<std::size_t> clusterSizes(std::size_t n, int perDecade)
{
    std::vector<std::size_t> m;
    const std::size_t maxM = n / 4;
    for (int k = 0;; ++k) {
        const auto v = static_cast<std::size_t>(std::floor(std::pow(10.0, k / double(perDecade))));
        if (v > maxM)
            break;
        if (m.empty() || v > m.back())
            m.push_back(v);
    }
    return m;
}

/// The −½-slope fit: weighted mean of log σ + ½ log τ over the points whose local slope is within
/// [−¾, −¼], taken from the short-τ end until the slope first leaves that band.
double whiteDensity(const std::vector<AllanPoint> &p, int axis)
{
    // Each point weighted by its number of independent clusters, ~N/m: the inverse variance of
    // its log σ, so the short-τ points, which are best known, dominate.
    double sum = 0.0;
    double weights = 0.0;
    int count = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        const double slope = std::log(p[i + 1].deviation(axis) / p[i].deviation(axis)) /
                             std::log(p[i + 1].tau / p[i].tau);
        if (!(slope > -0.75 && slope < -0.25)) {
            if (count > 0)
                break;
            continue;
        }
        const double w = static_cast<double>(p[i].clusters) * p.front().tau / p[i].tau;
        sum += w * (std::log(p[i].deviation(axis)) + 0.5 * std::log(p[i].tau));
        weights += w;
        ++count;
    }
    if (count == 0) // no white-noise region: the first point bounds it
        return p.front().deviation(axis) * std::sqrt(p.front().tau);
    return std::exp(sum / weights);
}

} // namespace

namespace {

void checkInput(const std::vector<Vec3> &y, double samplePeriod)
{
    if (!(samplePeriod > 0.0) || !std::isfinite(samplePeriod))
        throw std::invalid_argument("Allan deviation: the sample period must be positive");
    if (y.size() < 8)
        throw std::invalid_argument("Allan deviation: needs at least 8 samples, got " +
                                    std::to_string(y.size()));
}

// Cumulative sums about the mean keep X small (offset-binary counts near 32768).
Vec3 meanOf(const std::vector<Vec3> &y)
{
    Vec3 mean = Vec3::Zero();
    for (const Vec3 &v : y)
        mean += v;
    return mean / static_cast<double>(y.size());
}

/// From X[k] = Σ_{i<k} (y[i] − mean), k = 0..n.
AllanResult fromCumulative(const std::vector<Vec3> &X, double samplePeriod, int perDecade);

} // namespace

AllanResult allanDeviation(const std::vector<Vec3> &y, double samplePeriod, int perDecade)
{
    checkInput(y, samplePeriod);
    const std::size_t n = y.size();
    const Vec3 mean = meanOf(y);
    std::vector<Vec3> X(n + 1, Vec3::Zero());
    for (std::size_t k = 0; k < n; ++k)
        X[k + 1] = X[k] + (y[k] - mean);
    return fromCumulative(X, samplePeriod, perDecade);
}

AllanResult allanDeviationInPlace(std::vector<Vec3> &y, double samplePeriod, int perDecade)
{
    checkInput(y, samplePeriod);
    const std::size_t n = y.size();
    const Vec3 mean = meanOf(y);
    y.emplace_back(Vec3::Zero());
    Vec3 sum = Vec3::Zero(); // the same sums in the same order as allanDeviation
    for (std::size_t k = 0; k < n; ++k) {
        const Vec3 v = y[k];
        y[k] = sum;
        sum = sum + (v - mean);
    }
    y[n] = sum;
    return fromCumulative(y, samplePeriod, perDecade);
}

namespace {

AllanResult fromCumulative(const std::vector<Vec3> &X, double samplePeriod, int perDecade)
{
    const std::size_t n = X.size() - 1;
    AllanResult r;
    r.samplePeriod = samplePeriod;
    for (std::size_t m : clusterSizes(n, std::max(perDecade, 1))) {
        Vec3 acc = Vec3::Zero();
        for (std::size_t j = 0; j + 2 * m <= n; ++j)
            acc += (X[j + 2 * m] - 2.0 * X[j + m] + X[j]).cwiseAbs2();
        AllanPoint p;
        p.tau = static_cast<double>(m) * samplePeriod;
        p.clusters = n - 2 * m + 1;
        const double md = static_cast<double>(m);
        p.deviation = (acc / (2.0 * md * md * static_cast<double>(p.clusters))).cwiseSqrt();
        r.points.push_back(p);
    }
    const double flicker = std::sqrt(2.0 * std::log(2.0) / kPi);
    for (int a = 0; a < 3; ++a) {
        r.whiteNoiseDensity(a) = whiteDensity(r.points, a);
        const auto best = std::min_element(r.points.begin(), r.points.end(),
                                           [a](const AllanPoint &u, const AllanPoint &v) {
                                               return u.deviation(a) < v.deviation(a);
                                           });
        r.biasInstability(a) = best->deviation(a) / flicker;
        r.biasInstabilityTau(a) = best->tau;
    }
    return r;
}

} // namespace

void IntervalMedian::add(double t)
{
    if (m_havePrevious) {
        const double dt = t - m_previous;
        const auto it = m_counts.find(dt);
        if (it != m_counts.end())
            ++it->second;
        else if (m_counts.size() < m_maxDistinct)
            m_counts.emplace(dt, 1);
        else
            m_rest.push_back(dt);
        ++m_intervals;
    }
    m_previous = t;
    m_havePrevious = true;
}

double IntervalMedian::median()
{
    if (m_intervals == 0)
        throw std::invalid_argument("median of intervals: needs at least two times");
    std::sort(m_rest.begin(), m_rest.end());
    // Walk the distinct values and the sorted rest together up to element size/2.
    std::size_t remaining = m_intervals / 2;
    auto rest = m_rest.begin();
    for (auto it = m_counts.begin();;) {
        const bool fromCounts =
            it != m_counts.end() && (rest == m_rest.end() || it->first <= *rest);
        if (fromCounts) {
            if (remaining < it->second)
                return it->first;
            remaining -= it->second;
            ++it;
        } else {
            if (remaining == 0)
                return *rest;
            --remaining;
            ++rest;
        }
    }
}

} // namespace accelcal
