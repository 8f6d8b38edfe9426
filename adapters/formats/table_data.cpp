#include "adapters/formats/table_data.h"

#include "core/io/samples_csv.h"

#include <algorithm>

namespace accelcal {

namespace {

PairedSeries load(const LoadedSession &s, const std::string &reference,
                  const std::vector<TimeWindow> &windows)
{
    const std::string path = s.resolve(reference).toStdString();
    const CsvReadResult r = readSamplesCsv(path, kReferenceColumns);
    if (r.headerless)
        throw InputError(path, "a reference file needs the header t,fx,fy,fz");
    return pairWithReference(s.samples, r.samples, windows, path);
}

} // namespace

PairedSeries loadTablePairs(const LoadedSession &s, const std::string &manifestName)
{
    if (!s.info.table || s.info.table->experiments.empty())
        throw InputError(manifestName,
                         "the session has no table experiments (manifest key 'table')");
    std::vector<TimeWindow> windows;
    for (const TableExperiment &e : s.info.table->experiments)
        windows.push_back({e.id, e.tBegin, e.tEnd});
    return load(s, s.info.table->reference, windows);
}

PairedSeries loadVerificationPairs(const LoadedSession &s, const std::string &manifestName)
{
    if (!s.info.verification)
        throw InputError(manifestName,
                         "the session has no verification run (manifest key 'verification')");
    const VerificationSection &v = *s.info.verification;
    return load(s, v.reference, {{"verification", v.tBegin, v.tEnd}});
}

RawNoise measureSessionNoise(const LoadedSession &s, const std::string &manifestName)
{
    std::vector<TimeWindow> rests;
    for (const Trial &t : s.info.trials)
        if (t.kind == TrialKind::Static)
            rests.push_back({t.id, t.tBegin, t.tEnd});
    if (rests.size() >= 2)
        return noiseFromRests(s.samples, rests, "static trials of " + manifestName);
    if (s.info.table && !s.info.table->experiments.empty()) {
        const std::string path = s.resolve(s.info.table->reference).toStdString();
        const CsvReadResult r = readSamplesCsv(path, kReferenceColumns);
        constexpr double kStill = 1e-3; // m/s², spread of the reference over a tilt hold
        rests.clear();
        for (const TableExperiment &e : s.info.table->experiments) {
            Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
            std::size_t n = 0;
            for (std::size_t i = r.samples.lowerBound(e.tBegin);
                 i < r.samples.size() && r.samples.t[i] <= e.tEnd; ++i, ++n) {
                lo = lo.cwiseMin(r.samples.e[i]);
                hi = hi.cwiseMax(r.samples.e[i]);
            }
            if (n > 0 && (hi - lo).maxCoeff() <= kStill)
                rests.push_back({e.id, e.tBegin, e.tEnd});
        }
        if (rests.size() >= 2)
            return noiseFromRests(s.samples, rests, "table tilt holds of " + manifestName,
                                  NoiseOrigin::TableHolds);
    }
    throw InputError(manifestName, "the noise floor needs rests: two or more static trials, or "
                                   "table experiments at a fixed tilt (give --noise NOISE.json "
                                   "from accelcal noise --json instead)");
}

double sampleRateHz(const SampleSeries &samples)
{
    const double m = medianTimeStep(samples.t, 0, samples.size());
    return m > 0.0 ? 1.0 / m : 0.0;
}

} // namespace accelcal
