#include "core/calib/static_intervals.h"

#include "core/model/constants.h"

#include "core/base/input_error.h"
#include "core/signal/window_stats.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>

namespace accelcal {

namespace {

[[noreturn]] void refuse(const std::string &what)
{
    throw InputError("static detection", what);
}

void checkSettings(const StaticDetectionSettings &s)
{
    if (!(s.initStaticSeconds > 0.0))
        refuse("the initial rest must be longer than 0 s");
    if (!(s.windowSeconds > 0.0))
        refuse("the variance window must be longer than 0 s");
    if (!(s.thresholdFactor > 1.0))
        refuse("the threshold factor must be above 1 (it multiplies the rest's own variance)");
    if (!(s.minDurationSeconds >= 0.5 * s.windowSeconds))
        refuse("the minimum static duration must be at least half the variance window");
}

double quantile(std::vector<double> v, double q)
{
    const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
}

/// breaks[i] is true when no run may continue from sample i to i+1 (recorder gap, time jump).
std::vector<bool> runBreaks(const SampleSeries &s, double period)
{
    std::vector<bool> breaks(s.size(), false);
    for (std::size_t i = 0; i + 1 < s.size(); ++i)
        breaks[i] = s.t[i + 1] - s.t[i] > 5.0 * period;
    for (double g : s.gaps) {
        const std::size_t k = s.lowerBound(g);
        if (k < s.size())
            breaks[k > 0 && s.t[k] > g ? k - 1 : k] = true;
    }
    return breaks;
}

std::vector<std::pair<std::size_t, std::size_t>>
staticRuns(const std::vector<double> &v, double threshold, const std::vector<bool> &breaks)
{
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    std::size_t i = 0;
    while (i < v.size()) {
        if (!(v[i] < threshold)) {
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        while (j < v.size() && v[j] < threshold && !breaks[j - 1])
            ++j;
        runs.emplace_back(i, j);
        i = j;
    }
    return runs;
}

void noteRestQuality(StaticDetection &d, std::size_t windowSamples)
{
    // White noise: the window variance scatters with relative sd sqrt(2 / (3(w − 1))); q99 lies
    // about 2.3 sd above the median. Far more means the "rest" moved or drifted.
    const double relSd = std::sqrt(2.0 / (3.0 * static_cast<double>(windowSamples - 1)));
    if (d.restMedianVariance > 0.0 &&
        d.restQ99Variance > d.restMedianVariance * (1.0 + 8.0 * relSd))
        d.notes.push_back({DiagnosisCode::StaticRestNotWhite,
                           {DiagnosisArg::number(d.restQ99Variance / d.restMedianVariance, 'f', 6)},
                           {}});
}

} // namespace

StaticInterval makeInterval(const SampleSeries &samples, std::size_t begin, std::size_t end)
{
    StaticInterval iv;
    iv.begin = begin;
    iv.end = end;
    iv.tBegin = samples.t[begin];
    iv.tEnd = samples.t[end - 1];
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = begin; i < end; ++i)
        sum += samples.e[i] - samples.e[begin];
    const double n = static_cast<double>(end - begin);
    iv.mean = samples.e[begin] + sum / n;
    Vec3 ss = Vec3::Zero();
    for (std::size_t i = begin; i < end; ++i)
        ss += (samples.e[i] - iv.mean).cwiseAbs2();
    iv.variance = ss / (n - 1.0);
    iv.meanTempC = meanTemperature(samples, begin, end);
    return iv;
}

StaticDetection detectStaticIntervals(const SampleSeries &samples,
                                      const StaticDetectionSettings &settings)
{
    checkSettings(settings);
    if (samples.size() < 10)
        refuse("the recording has only " + std::to_string(samples.size()) + " samples");
    StaticDetection d;
    d.samplePeriod = medianTimeStep(samples.t, 0, samples.size());
    const double span = samples.t.back() - samples.t.front();
    if (span < settings.initStaticSeconds)
        refuse("the recording lasts " + std::to_string(span) + " s, less than the " +
               std::to_string(settings.initStaticSeconds) + " s initial rest");
    d.halfWidth = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::lround(0.5 * settings.windowSeconds / d.samplePeriod)));
    const std::size_t restEnd = samples.lowerBound(samples.t.front() + settings.initStaticSeconds);
    if (restEnd < 2 * d.halfWidth + 1)
        refuse("the initial rest holds fewer samples than one variance window");

    const WindowStats stats(samples.e);
    d.movingVariance = movingTotalVariance(stats, d.halfWidth);
    // Only windows lying wholly inside the rest describe its noise.
    std::vector<double> rest(d.movingVariance.begin() + static_cast<long>(d.halfWidth),
                             d.movingVariance.begin() + static_cast<long>(restEnd - d.halfWidth));
    d.restMedianVariance = quantile(rest, 0.5);
    d.restQ99Variance = quantile(rest, 0.99);
    noteRestQuality(d, 2 * d.halfWidth + 1);
    double base = d.restQ99Variance;
    if (!(base > 0.0)) {
        // Noise-free rest (simulated or saturated data): the floor is the rounding error of the
        // rolling sums, about N·range²·ε, with a wide margin.
        double range2 = 0.0;
        for (const Vec3 &e : samples.e)
            range2 = std::max(range2, (e - samples.e.front()).squaredNorm());
        base = 1e-12 * static_cast<double>(samples.size()) * range2 + 1e-300;
        d.notes.push_back({DiagnosisCode::StaticRestNoNoise, {}, {}});
    }
    d.threshold = settings.thresholdFactor * base;

    const auto runs = staticRuns(d.movingVariance, d.threshold, runBreaks(samples, d.samplePeriod));
    for (const auto &[b, e] : runs) {
        const bool holdsRest = b < restEnd;
        if (e - b < 2 ||
            (!holdsRest && samples.t[e - 1] - samples.t[b] < settings.minDurationSeconds))
            continue;
        if (holdsRest && !d.intervals.empty()) {
            // The rest was split by a disturbance: keep its longest still part.
            if (e - b > d.intervals.back().count())
                d.intervals.back() = makeInterval(samples, b, e);
            d.intervals.back().initialRest = true;
            continue;
        }
        d.intervals.push_back(makeInterval(samples, b, e));
        d.intervals.back().initialRest = holdsRest;
    }
    if (d.intervals.empty() || !d.intervals.front().initialRest)
        refuse("the initial rest is not static: no sample in its first " +
               std::to_string(settings.initStaticSeconds) +
               " s is quieter than the threshold; shorten it to a part where the sensor was still");
    if (d.intervals.front().count() < restEnd / 2)
        d.notes.push_back({DiagnosisCode::StaticMotionInRest,
                           {DiagnosisArg::number(d.intervals.front().duration(), 'f', 6)},
                           {}});
    return d;
}

namespace {

/// Least-squares sphere through the poses, ‖E − c‖² = ρ² (linear in c and ρ² − ‖c‖²), computed
/// about the poses' mean and RMS spread for conditioning. False if the poses are (nearly)
/// coplanar, where the sphere is not determined.
bool sphereCentre(const std::vector<Vec3> &poses, Vec3 &centre)
{
    if (poses.size() < 4)
        return false;
    Vec3 mean = Vec3::Zero();
    for (const Vec3 &m : poses)
        mean += m;
    mean /= static_cast<double>(poses.size());
    double spread = 0.0;
    for (const Vec3 &m : poses)
        spread += (m - mean).squaredNorm();
    spread = std::sqrt(spread / static_cast<double>(poses.size()));
    if (!(spread > 0.0))
        return false;
    Eigen::MatrixXd A(static_cast<Eigen::Index>(poses.size()), 4);
    Eigen::VectorXd rhs(A.rows());
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
        const Vec3 y = (poses[static_cast<std::size_t>(i)] - mean) / spread;
        A.row(i) << 2.0 * y.transpose(), 1.0;
        rhs(i) = y.squaredNorm();
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    qr.setThreshold(1e-6);
    if (qr.rank() < 4)
        return false;
    const Eigen::Vector4d x = qr.solve(rhs);
    centre = mean + spread * x.head<3>();
    return centre.allFinite() && x(3) + x.head<3>().squaredNorm() > 0.0;
}

} // namespace

RawNormalisation RawNormalisation::fromPoses(const std::vector<Vec3> &poseMeans)
{
    RawNormalisation best;
    if (poseMeans.empty())
        return best;
    Vec3 lo = poseMeans.front();
    Vec3 hi = poseMeans.front();
    for (const Vec3 &m : poseMeans) {
        lo = lo.cwiseMin(m);
        hi = hi.cwiseMax(m);
    }
    std::vector<Vec3> candidates{Vec3::Zero(), 0.5 * (lo + hi)};
    Vec3 sphere;
    if (sphereCentre(poseMeans, sphere))
        candidates.push_back(sphere);
    double bestSpread = std::numeric_limits<double>::infinity();
    for (const Vec3 &c : candidates) {
        std::vector<double> norms;
        for (const Vec3 &m : poseMeans)
            norms.push_back((m - c).norm());
        const double med = quantile(norms, 0.5);
        double mad = 0.0;
        for (double n : norms)
            mad += std::abs(n - med);
        const double spread = mad / (static_cast<double>(norms.size()) * med);
        if (med > 0.0 && spread < bestSpread) {
            bestSpread = spread;
            best.centre = c;
            best.scale = med;
        }
    }
    return best;
}

namespace {

int countDistinct(const std::vector<Vec3> &dirs, double sameDirectionDeg)
{
    const double cosLimit = std::cos(sameDirectionDeg * kDegToRad);
    std::vector<Vec3> reps;
    for (const Vec3 &n : dirs) {
        const bool known = std::any_of(reps.begin(), reps.end(),
                                       [&](const Vec3 &r) { return r.dot(n) > cosLimit; });
        if (!known)
            reps.push_back(n);
    }
    return static_cast<int>(reps.size());
}

std::string axisName(const Vec3 &a)
{
    Eigen::Index k = 0;
    a.cwiseAbs().maxCoeff(&k);
    return std::string("XYZ").substr(static_cast<std::size_t>(k), 1);
}

} // namespace

PoseDiagnosis diagnosePoses(const std::vector<Vec3> &poseMeans, int parameterCount,
                            double sameDirectionDeg)
{
    PoseDiagnosis d;
    d.poses = static_cast<int>(poseMeans.size());
    d.required = parameterCount + 1;
    const RawNormalisation norm = RawNormalisation::fromPoses(poseMeans);
    std::vector<Vec3> dirs;
    std::vector<Vec3> units;
    Vec3 mean = Vec3::Zero();
    for (const Vec3 &m : poseMeans) {
        units.push_back(norm.toUnit(m));
        mean += units.back();
        if (units.back().norm() > 0.0)
            dirs.push_back(units.back().normalized());
    }
    d.distinctOrientations = countDistinct(dirs, sameDirectionDeg);
    if (!units.empty()) {
        // Pose outputs on one plane nᵀu = d (rotations about one axis, or a cone about it) leave
        // R + v·nᵀ, b − v·d indistinguishable from R, b: the fit is not determined.
        mean /= static_cast<double>(units.size());
        Mat3 scatter = Mat3::Zero();
        for (const Vec3 &u : units)
            scatter += (u - mean) * (u - mean).transpose();
        const Eigen::SelfAdjointEigenSolver<Mat3> eig(scatter / static_cast<double>(units.size()));
        d.planarity = eig.eigenvalues()(0);
        d.weakAxis = eig.eigenvectors().col(0);
    }
    const bool planar = d.planarity < 0.01;
    d.missing = std::max(0, d.required - d.distinctOrientations);
    if (planar)
        d.missing = std::max(d.missing, 2);
    d.sufficient = d.missing == 0;
    using A = DiagnosisArg;
    const Diagnosis counted{DiagnosisCode::PosesCounted,
                            {A::integer(d.poses), A::integer(d.distinctOrientations),
                             A::number(sameDirectionDeg, 'g', 6), A::integer(parameterCount),
                             A::integer(d.required)},
                            {}};
    if (planar)
        d.message = {DiagnosisCode::PosesPlanar,
                     {A::cite(counted), A::name(axisName(d.weakAxis)), A::integer(d.missing)},
                     {}};
    else if (d.missing > 0)
        d.message = {DiagnosisCode::PosesTooFew, {A::cite(counted), A::integer(d.missing)}, {}};
    else
        d.message = counted;
    return d;
}

} // namespace accelcal
