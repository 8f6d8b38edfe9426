// libFuzzer target for the stream parser: the first byte picks the mode (text / binary with each
// checksum and byte order, auto or fixed columns, with or without time); the rest is fed in
// chunks whose sizes also come from the input. Invariants: no crash, no leak (ASan), output
// time strictly increasing and finite, every counter consistent.
#include "core/parse/stream_parser.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

using namespace accelcal::parse;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 2)
        return 0;
    const std::uint8_t mode = data[0];
    const std::uint8_t chunkSeed = data[1];
    ParserOptions o;
    o.format = (mode & 1) ? WireFormat::Binary : WireFormat::Text;
    o.checksum = static_cast<Checksum>((mode >> 1) % 3);
    o.byteOrder = (mode & 8) ? ByteOrder::Big : ByteOrder::Little;
    o.timeUnit = static_cast<TimeUnit>((mode >> 4) % 3);
    o.binaryTimestamp = !(mode & 64);
    o.autoColumns = !(mode & 128);
    if (!o.autoColumns) {
        o.colT = (mode & 64) ? -1 : 3;
        o.colEx = 0;
        o.colEy = 1;
        o.colEz = 2;
    }
    o.nominalRateHz = (mode & 32) ? 0.0 : 100.0;
    o.maxLineBytes = 64;
    StreamParser p(o);
    std::vector<Sample> out;
    const char *bytes = reinterpret_cast<const char *>(data + 2);
    std::size_t left = size - 2;
    std::size_t chunk = 1 + chunkSeed % 17;
    while (left > 0) {
        const std::size_t n = chunk < left ? chunk : left;
        p.feed(std::string_view(bytes, n), out);
        bytes += n;
        left -= n;
        chunk = 1 + (chunk * 7 + 3) % 23;
        if (mode & 4 && left % 97 == 0)
            p.reconnect();
    }
    p.finish(out);
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!std::isfinite(out[i].t) || !out[i].e.allFinite())
            std::abort();
        if (i > 0 && !(out[i].t > out[i - 1].t))
            std::abort();
    }
    if (p.health().samples != out.size() || p.health().bytes != size - 2)
        std::abort();
    return 0;
}
