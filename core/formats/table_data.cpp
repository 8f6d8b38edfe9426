#include "core/formats/table_data.h"

#include "core/io/samples_csv.h"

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

} // namespace accelcal
