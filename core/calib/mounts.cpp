#include "core/calib/mounts.h"

#include "core/model/constants.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace accelcal {

namespace {

/// Whether the recording between the windows of trials a and b (a before b) shows handling.
bool handledBetween(const Trial &a, const Segmentation &sa, const Trial &b, const Segmentation &sb,
                    const SampleSeries &samples, const MountOptions &opt)
{
    for (double g : samples.gaps)
        if (g >= a.tEnd - 1e-9 && g < b.tBegin)
            return true; // nothing recorded there: a remount cannot be ruled out
    const auto meanOf = [&](const Span &rest) {
        Vec3 m = Vec3::Zero();
        for (std::size_t i = rest.begin; i < rest.end; ++i)
            m += samples.e[i];
        return Vec3(m / static_cast<double>(std::max<std::size_t>(1, rest.size())));
    };
    const Span &rest = sa.restAfter.size() > 0 ? sa.restAfter : sa.window;
    const Span &next = sb.restBefore.size() > 0 ? sb.restBefore : sb.window;
    if (rest.size() == 0 || next.size() == 0)
        return true;
    const Vec3 mean = meanOf(rest);
    const double oneG = mean.norm();
    if (!(oneG > 0.0))
        return true;
    // One mount has one placement error: across gravity the two rests differ by their noise
    // only. A remount in the same pose (whose handling the recording may not show) moves them
    // by the fixture's placement error.
    {
        const Vec3 up = mean / oneG;
        const Vec3 d = meanOf(next) - mean;
        const Vec3 across = d - up * up.dot(d);
        const Vec3 var = sa.restSigma.cwiseAbs2() / static_cast<double>(rest.size()) +
                         sb.restSigma.cwiseAbs2() / static_cast<double>(next.size());
        const double limit = std::max(opt.restChangeSigma * std::sqrt(var.sum()),
                                      opt.restChangeFloorDeg * kDegToRad * oneG);
        if (across.norm() > limit)
            return true;
    }
    // The rail's direction in raw units: the fixture's (raw axes are the fixture's to within the
    // part's cross-axis sensitivity, a few per cent).
    const Vec3 along = a.placement.R.transpose() * Vec3::UnitX();
    const auto first = std::upper_bound(samples.t.begin(), samples.t.end(), a.tEnd);
    const auto last = std::lower_bound(samples.t.begin(), samples.t.end(), b.tBegin);
    int beyond = 0;
    for (auto it = first; it < last; ++it) {
        const Vec3 d = samples.e[static_cast<std::size_t>(it - samples.t.begin())] - mean;
        const Vec3 across = d - along * along.dot(d);
        if (across.norm() > opt.handlingG * oneG && ++beyond >= opt.handlingSamples)
            return true;
    }
    return false;
}

} // namespace

MountAssignment assignMounts(const std::vector<const Trial *> &trials,
                             const std::vector<const Segmentation *> &seg,
                             const SampleSeries &samples, const MountOptions &opt)
{
    MountAssignment out;
    const std::size_t n = trials.size();
    out.mountOf.assign(n, -1);
    out.stated =
        std::any_of(trials.begin(), trials.end(), [](const Trial *t) { return !t->mount.empty(); });
    if (out.stated) {
        std::map<std::string, int> ids;
        for (std::size_t i = 0; i < n; ++i) {
            if (trials[i]->mount.empty()) {
                out.mountOf[i] = out.count++;
                continue;
            }
            const auto [it, added] = ids.emplace(trials[i]->mount, out.count);
            if (added)
                ++out.count;
            out.mountOf[i] = it->second;
        }
        if (out.count < static_cast<int>(n))
            out.note = {DiagnosisCode::FitNoteMountsStated,
                        {DiagnosisArg::integer(out.count),
                         DiagnosisArg::integer(static_cast<long long>(n))},
                        {}};
        return out;
    }
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return trials[a]->tBegin < trials[b]->tBegin; });
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = order[j];
        if (j > 0) {
            const std::size_t p = order[j - 1];
            if ((trials[p]->placement.R - trials[k]->placement.R).isZero(1e-6) &&
                !handledBetween(*trials[p], *seg[p], *trials[k], *seg[k], samples, opt)) {
                out.mountOf[k] = out.mountOf[p];
                ++out.inferredShared;
                continue;
            }
        }
        out.mountOf[k] = out.count++;
    }
    if (out.inferredShared > 0)
        out.note = {
            DiagnosisCode::FitNoteMountsInferred,
            {DiagnosisArg::integer(out.count), DiagnosisArg::integer(static_cast<long long>(n))},
            {}};
    return out;
}

} // namespace accelcal
