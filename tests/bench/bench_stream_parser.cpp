// Stream parser throughput against the naive line parser people write first:
// QString::split on the separator + toDouble per field, in the same run on the same bytes.
#include "core/parse/stream_parser.h"

#include <QString>
#include <QStringList>

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

using namespace accelcal::parse;

namespace {

/// What a 1 kHz sketch prints: micros() and three int16 counts.
const std::string &sampleText()
{
    static const std::string text = [] {
        std::string s;
        std::uint64_t state = 7;
        for (int i = 0; i < 200000; ++i) {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            const int x = static_cast<int>((state >> 40) % 2000) - 1000;
            s += std::to_string(1000000 + i * 1000) + "," + std::to_string(x) + "," +
                 std::to_string(-x / 3) + "," + std::to_string(16384 + x / 10) + "\n";
        }
        return s;
    }();
    return text;
}

void setCounters(benchmark::State &state, std::size_t lines)
{
    const auto bytes = static_cast<double>(sampleText().size());
    state.counters["lines/s"] =
        benchmark::Counter(static_cast<double>(lines) * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate);
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}

void BM_StreamParser(benchmark::State &state)
{
    const std::string &text = sampleText();
    std::vector<Sample> out;
    out.reserve(210000);
    ParserOptions o;
    o.timeUnit = TimeUnit::Microseconds;
    o.nominalRateHz = 1000;
    std::size_t lines = 0;
    for (auto _ : state) {
        StreamParser p(o);
        out.clear();
        for (std::size_t i = 0; i < text.size(); i += 4096) // chunks as reads deliver them
            p.feed(std::string_view(text).substr(i, 4096), out);
        benchmark::DoNotOptimize(out.data());
        lines = p.health().lines;
    }
    setCounters(state, lines);
}
BENCHMARK(BM_StreamParser)->Unit(benchmark::kMillisecond);

void BM_NaiveQStringSplit(benchmark::State &state)
{
    const QString text = QString::fromStdString(sampleText());
    std::size_t lines = 0;
    for (auto _ : state) {
        std::vector<double> values;
        values.reserve(4 * 210000);
        const QStringList rows = text.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        for (const QString &row : rows) {
            const QStringList fields = row.split(QLatin1Char(','));
            if (fields.size() != 4)
                continue;
            for (const QString &f : fields)
                values.push_back(f.toDouble());
        }
        benchmark::DoNotOptimize(values.data());
        lines = static_cast<std::size_t>(rows.size());
    }
    setCounters(state, lines);
}
BENCHMARK(BM_NaiveQStringSplit)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
