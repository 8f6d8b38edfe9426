// libFuzzer target for the samples CSV reader (core/io/samples_csv.h): the first byte picks the
// column set (samples or table reference); the rest is the file. Invariants: no crash, no leak
// (ASan), no undefined behaviour (UBSan); malformed input is refused only with an InputError
// whose message names the file; an accepted file has finite, strictly increasing t and every
// value within ±kMaxRawValue.
#include "core/io/samples_csv.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

using namespace accelcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    const CsvColumns &columns = (data[0] & 1) ? kReferenceColumns : kSampleColumns;
    const std::string_view text(reinterpret_cast<const char *>(data + 1), size - 1);
    CsvReadResult r;
    try {
        r = parseSamplesCsv(text, "fuzz.csv", columns);
    } catch (const InputError &e) {
        if (std::string(e.what()).rfind("fuzz.csv", 0) != 0)
            std::abort();
        return 0;
    }
    const SampleSeries &s = r.samples;
    if (s.empty() || s.t.size() != s.e.size())
        std::abort();
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!std::isfinite(s.t[i]) || (i > 0 && !(s.t[i] > s.t[i - 1])))
            std::abort();
        if (!s.e[i].allFinite() || s.e[i].cwiseAbs().maxCoeff() > kMaxRawValue)
            std::abort();
    }
    return 0;
}
