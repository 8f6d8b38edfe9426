#include "core/parse/stream_parser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace accelcal::parse {

const char *toString(GapReason reason)
{
    switch (reason) {
    case GapReason::None:
        return "none";
    case GapReason::Interval:
        return "interval";
    case GapReason::Reconnect:
        return "reconnect";
    case GapReason::ClockReset:
        return "clock reset";
    }
    return "?";
}

const char *toString(ErrorKind kind)
{
    static const char *const names[kErrorKindCount] = {
        "partial first line", "blank line",         "banner",
        "overlong line",      "non-numeric field",  "NaN, Inf or absurd value",
        "torn line",          "wrong column count", "time backwards",
        "time jump",          "bad frame"};
    const int i = static_cast<int>(kind);
    return i >= 0 && i < kErrorKindCount ? names[i] : "?";
}

bool timeUnitOfColumns(const std::string &columns, TimeUnit &out)
{
    const std::string first = columns.substr(0, columns.find(','));
    if (first == "t_us")
        out = TimeUnit::Microseconds;
    else if (first == "t_ms")
        out = TimeUnit::Milliseconds;
    else if (first == "t_s")
        out = TimeUnit::Seconds;
    else
        return false;
    return true;
}

double secondsPerUnit(TimeUnit unit)
{
    switch (unit) {
    case TimeUnit::Seconds:
        return 1.0;
    case TimeUnit::Milliseconds:
        return 1e-3;
    case TimeUnit::Microseconds:
        return 1e-6;
    }
    return 1.0;
}

std::uint64_t ParserHealth::errorTotal() const
{
    std::uint64_t n = 0;
    for (std::uint64_t c : errors)
        n += c;
    return n;
}

std::string ParserHealth::errorSummary() const
{
    std::string s;
    for (int k = 0; k < kErrorKindCount; ++k) {
        if (errors[static_cast<std::size_t>(k)] == 0)
            continue;
        if (!s.empty())
            s += ", ";
        s += std::to_string(errors[static_cast<std::size_t>(k)]) + " " +
             toString(static_cast<ErrorKind>(k));
    }
    return s.empty() ? "none" : s;
}

namespace {

inline bool isSeparator(char c)
{
    return c == ',' || c == ' ' || c == '\t' || c == ';';
}

enum class Num { Ok, NotANumber, NonFinite };

/// Parses [s, e) as a whole number: a fast path for plain integers (what most sketches print),
/// std::from_chars for everything else.
inline Num parseNumber(const char *s, const char *e, double &v)
{
    const char *p = s;
    bool neg = false;
    if (p < e && (*p == '-' || *p == '+')) {
        neg = *p == '-';
        ++p;
    }
    if (p < e && e - p <= 18) {
        std::int64_t acc = 0;
        const char *q = p;
        while (q < e && static_cast<unsigned>(*q - '0') < 10u) {
            acc = acc * 10 + (*q - '0');
            ++q;
        }
        if (q == e) {
            v = neg ? -static_cast<double>(acc) : static_cast<double>(acc);
            return Num::Ok;
        }
    }
    if (p == e)
        return Num::NotANumber;
    if (*s == '+') {
        if (*p == '-')
            return Num::NotANumber;
        s = p;
    }
    const auto r = std::from_chars(s, e, v);
    if (r.ptr != e)
        return Num::NotANumber;
    if (r.ec == std::errc::result_out_of_range)
        return Num::NonFinite;
    if (r.ec != std::errc())
        return Num::NotANumber;
    return std::isfinite(v) ? Num::Ok : Num::NonFinite;
}

std::uint16_t get16(const std::uint8_t *p, ByteOrder order)
{
    return order == ByteOrder::Little ? static_cast<std::uint16_t>(p[0] | (p[1] << 8))
                                      : static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

std::uint32_t get32(const std::uint8_t *p, ByteOrder order)
{
    if (order == ByteOrder::Little)
        return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
               (std::uint32_t{p[3]} << 24);
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
           std::uint32_t{p[3]};
}

void put16(std::uint8_t *p, std::uint16_t v, ByteOrder order)
{
    const auto lo = static_cast<std::uint8_t>(v & 0xFF);
    const auto hi = static_cast<std::uint8_t>(v >> 8);
    p[0] = order == ByteOrder::Little ? lo : hi;
    p[1] = order == ByteOrder::Little ? hi : lo;
}

void put32(std::uint8_t *p, std::uint32_t v, ByteOrder order)
{
    for (int i = 0; i < 4; ++i) {
        const int shift = order == ByteOrder::Little ? 8 * i : 8 * (3 - i);
        p[i] = static_cast<std::uint8_t>((v >> shift) & 0xFF);
    }
}

std::size_t checksumSize(Checksum c)
{
    return c == Checksum::None ? 0 : (c == Checksum::Sum8 ? 1 : 2);
}

std::size_t payloadSize(const ParserOptions &o)
{
    return 6 + (o.binaryTimestamp ? 4 : 0) + (o.binaryTemperature ? 2 : 0);
}

/// Offset of the temperature register in the payload.
std::size_t tempOffset(const ParserOptions &o)
{
    return 6 + (o.binaryTimestamp ? 4 : 0);
}

} // namespace

std::uint16_t crc16Ccitt(const std::uint8_t *data, std::size_t n)
{
    std::uint16_t crc = 0xFFFF;
    for (std::size_t i = 0; i < n; ++i) {
        crc = static_cast<std::uint16_t>(crc ^ (data[i] << 8));
        for (int b = 0; b < 8; ++b)
            crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                                 : static_cast<std::uint16_t>(crc << 1);
    }
    return crc;
}

std::size_t binaryFrameSize(const ParserOptions &options)
{
    return 2 + payloadSize(options) + checksumSize(options.checksum);
}

void encodeBinaryFrame(const ParserOptions &o, const std::int16_t e[3], std::uint32_t t,
                       std::uint8_t *out, std::int16_t tempRaw)
{
    out[0] = o.sync0;
    out[1] = o.sync1;
    for (int i = 0; i < 3; ++i)
        put16(out + 2 + 2 * i, static_cast<std::uint16_t>(e[i]), o.byteOrder);
    if (o.binaryTimestamp)
        put32(out + 8, t, o.byteOrder);
    if (o.binaryTemperature)
        put16(out + 2 + tempOffset(o), static_cast<std::uint16_t>(tempRaw), o.byteOrder);
    const std::size_t n = payloadSize(o);
    std::uint8_t *ck = out + 2 + n;
    if (o.checksum == Checksum::Sum8) {
        unsigned sum = 0;
        for (std::size_t i = 0; i < n; ++i)
            sum += out[2 + i];
        ck[0] = static_cast<std::uint8_t>(sum & 0xFF);
    } else if (o.checksum == Checksum::Crc16Ccitt) {
        put16(ck, crc16Ccitt(out + 2, n), o.byteOrder);
    }
}

StreamParser::StreamParser(const ParserOptions &options) : m_opt(options)
{
    if (m_opt.maxLineBytes < 16)
        m_opt.maxLineBytes = 16;
    m_carry.reserve(m_opt.maxLineBytes + 1);
    m_skipNext = m_opt.skipFirstLine;
    if (m_opt.nominalRateHz > 0.0)
        m_health.periodS = 1.0 / m_opt.nominalRateHz;
    if (!m_opt.autoColumns)
        m_health.hostClock = m_opt.format == WireFormat::Text && m_opt.colT < 0;
    if (m_opt.format == WireFormat::Binary)
        m_health.hostClock = !m_opt.binaryTimestamp;
    m_bin.reserve(4096);
}

void StreamParser::feed(std::string_view bytes, std::vector<Sample> &out, double hostTimeS)
{
    m_hostNow = hostTimeS;
    feed(bytes, out);
    m_hostNow = std::numeric_limits<double>::quiet_NaN();
}

void StreamParser::feed(std::string_view bytes, std::vector<Sample> &out)
{
    m_health.bytes += bytes.size();
    const char *p = bytes.data();
    if (m_opt.format == WireFormat::Binary)
        feedBinary(p, p + bytes.size(), out);
    else
        feedText(p, p + bytes.size(), out);
}

void StreamParser::finish(std::vector<Sample> &out)
{
    if (m_opt.format == WireFormat::Text) {
        if (!m_carry.empty() || m_overlong) {
            ++m_health.lines;
            error(m_skipNext ? ErrorKind::PartialFirstLine
                             : (m_overlong ? ErrorKind::Overlong : ErrorKind::TornLine));
        }
        m_carry.clear();
        m_overlong = false;
        if (m_held.valid) {
            m_held.valid = false;
            lockColumns(m_held.n);
            emitFields(m_held.v, out);
        }
    } else {
        m_health.skippedBytes += m_bin.size();
        m_bin.clear();
    }
}

void StreamParser::reconnect()
{
    m_carry.clear();
    m_overlong = false;
    m_lastWasCr = false;
    m_skipNext = m_opt.skipFirstLine;
    m_held.valid = false;
    m_health.skippedBytes += m_bin.size();
    m_bin.clear();
    m_haveCandidate = false;
    if (m_haveTime || m_index > 0)
        m_reconnected = true;
}

// ---- text ---------------------------------------------------------------------------------

void StreamParser::feedText(const char *p, const char *end, std::vector<Sample> &out)
{
    if (m_lastWasCr && p < end && *p == '\n')
        ++p; // the LF of a CRLF split across two reads
    m_lastWasCr = false;
    while (p < end) {
        const char *lineEnd = p;
        while (lineEnd < end && *lineEnd != '\n' && *lineEnd != '\r')
            ++lineEnd;
        if (lineEnd == end) { // unterminated: keep for the next feed()
            const auto n = static_cast<std::size_t>(end - p);
            if (m_overlong || m_carry.size() + n > m_opt.maxLineBytes) {
                m_overlong = true;
                m_carry.clear();
            } else {
                m_carry.append(p, n);
            }
            return;
        }
        endLine(p, lineEnd, out);
        p = lineEnd + 1;
        if (*lineEnd == '\r') {
            if (p == end)
                m_lastWasCr = true;
            else if (*p == '\n')
                ++p;
        }
    }
}

void StreamParser::endLine(const char *p, const char *end, std::vector<Sample> &out)
{
    ++m_health.lines;
    const auto n = static_cast<std::size_t>(end - p);
    const bool overlong = m_overlong || m_carry.size() + n > m_opt.maxLineBytes;
    // A device line is read even as the first line after opening: a fragment cannot start with
    // its tag unless the cut fell exactly at the line's start.
    if (!overlong && startsDeviceLine(p, end)) {
        m_skipNext = false;
        if (m_carry.empty()) {
            readDeviceLine(std::string_view(p, n));
        } else {
            m_carry.append(p, n);
            readDeviceLine(m_carry);
            m_carry.clear();
        }
        return;
    }
    if (m_skipNext) {
        m_skipNext = false;
        m_carry.clear();
        m_overlong = false;
        error(ErrorKind::PartialFirstLine); // counted even when empty: it cannot be told apart
        return;
    }
    if (overlong) {
        error(ErrorKind::Overlong);
        m_carry.clear();
        m_overlong = false;
        return;
    }
    if (!m_carry.empty()) {
        m_carry.append(p, n);
        parseLine(m_carry.data(), m_carry.data() + m_carry.size(), out);
        m_carry.clear();
        return;
    }
    parseLine(p, end, out);
}

bool StreamParser::startsDeviceLine(const char *p, const char *end) const
{
    constexpr std::size_t kTagBytes = 10; // "#accelcal-"
    char head[kTagBytes];
    std::size_t k = 0;
    for (std::size_t i = 0; i < m_carry.size() && k < kTagBytes; ++i)
        head[k++] = m_carry[i];
    for (const char *q = p; q < end && k < kTagBytes; ++q)
        head[k++] = *q;
    return isDeviceLine(std::string_view(head, k));
}

void StreamParser::readDeviceLine(std::string_view line)
{
    DeviceStatus &d = m_health.device;
    DeviceLine l = parseDeviceLine(line);
    switch (l.kind) {
    case DeviceLineKind::Identity:
        d.identified = true;
        d.identity = std::move(l.identity);
        ++d.identityLines;
        d.errorLinesAtIdentity = d.errorLines;
        break;
    case DeviceLineKind::Error:
        d.lastError = std::move(l.text);
        ++d.errorLines;
        break;
    case DeviceLineKind::Dropped:
        d.droppedTotal = l.dropped;
        break;
    case DeviceLineKind::Malformed:
        d.lastMalformed = std::move(l.text);
        ++d.malformedLines;
        break;
    case DeviceLineKind::None:
        break;
    }
}

void StreamParser::parseLine(const char *p, const char *end, std::vector<Sample> &out)
{
    double v[kMaxFields];
    int n = 0;
    int words = 0;
    bool tooMany = false;
    bool nonFinite = false;
    while (true) {
        while (p < end && isSeparator(*p))
            ++p;
        if (p == end)
            break;
        const char *s = p;
        while (p < end && !isSeparator(*p))
            ++p;
        const char *colon =
            static_cast<const char *>(std::memchr(s, ':', static_cast<std::size_t>(p - s)));
        if (colon) {
            s = colon + 1; // Arduino `label:value` or `label:`
            if (s == p)
                continue;
        }
        double x = 0.0;
        switch (parseNumber(s, p, x)) {
        case Num::Ok:
            break;
        case Num::NonFinite:
            nonFinite = true;
            break;
        case Num::NotANumber:
            ++words;
            continue;
        }
        if (n == kMaxFields)
            tooMany = true;
        else
            v[n++] = x;
    }
    if (n == 0 && !nonFinite) {
        error(words > 0 ? ErrorKind::Banner : ErrorKind::Blank);
        return;
    }
    if (words > 0) {
        error(ErrorKind::NonNumeric);
        return;
    }
    if (nonFinite) {
        error(ErrorKind::NonFinite);
        return;
    }
    if (tooMany) {
        error(ErrorKind::ColumnCount);
        return;
    }
    acceptFields(v, n, out);
}

bool StreamParser::countUsable(int n) const
{
    if (m_opt.autoColumns)
        return n >= 3 && n <= 5;
    const int need =
        std::max({m_opt.colT, m_opt.colEx, m_opt.colEy, m_opt.colEz, m_opt.colTemp}) + 1;
    return n >= need;
}

void StreamParser::lockColumns(int n)
{
    m_lockedFields = n;
    m_health.columns = n;
    if (m_opt.autoColumns) {
        m_opt.colT = n >= 4 ? 0 : -1;
        m_opt.colEx = n >= 4 ? 1 : 0;
        m_opt.colEy = m_opt.colEx + 1;
        m_opt.colEz = m_opt.colEx + 2;
        m_opt.colTemp = n == 5 ? 4 : -1;
        m_health.hostClock = n == 3;
    }
}

void StreamParser::acceptFields(const double *v, int n, std::vector<Sample> &out)
{
    if (m_lockedFields > 0) {
        if (n == m_lockedFields)
            emitFields(v, out);
        else
            error(n < m_lockedFields ? ErrorKind::TornLine : ErrorKind::ColumnCount);
        return;
    }
    if (!countUsable(n)) {
        error(ErrorKind::ColumnCount);
        return;
    }
    if (!m_held.valid || m_held.n != n) {
        if (m_held.valid)
            error(ErrorKind::ColumnCount); // the held line disagreed with this one
        std::copy(v, v + n, m_held.v);
        m_held.n = n;
        m_held.valid = true;
        return;
    }
    lockColumns(n);
    m_held.valid = false;
    emitFields(m_held.v, out);
    emitFields(v, out);
}

void StreamParser::emitFields(const double *v, std::vector<Sample> &out)
{
    for (const int c : {m_opt.colEx, m_opt.colEy, m_opt.colEz})
        if (!(std::abs(v[c]) <= m_opt.maxAbsValue)) {
            error(ErrorKind::NonFinite);
            return;
        }
    double temp = std::numeric_limits<double>::quiet_NaN();
    if (m_opt.colTemp >= 0) {
        temp = v[m_opt.colTemp];
        if (!plausibleTemperature(temp)) {
            error(ErrorKind::NonFinite);
            return;
        }
    }
    const bool hasT = m_opt.colT >= 0;
    emit(hasT ? v[m_opt.colT] : 0.0, hasT, Vec3(v[m_opt.colEx], v[m_opt.colEy], v[m_opt.colEz]),
         temp, out);
}

// ---- binary -------------------------------------------------------------------------------

void StreamParser::feedBinary(const char *p, const char *end, std::vector<Sample> &out)
{
    m_bin.insert(m_bin.end(), reinterpret_cast<const std::uint8_t *>(p),
                 reinterpret_cast<const std::uint8_t *>(end));
    const std::size_t frame = binaryFrameSize(m_opt);
    const std::size_t payload = payloadSize(m_opt);
    const std::uint8_t *b = m_bin.data();
    const std::size_t size = m_bin.size();
    std::size_t i = 0;
    while (i + frame <= size) {
        if (b[i] != m_opt.sync0 || b[i + 1] != m_opt.sync1) {
            ++m_health.skippedBytes;
            ++i;
            continue;
        }
        const std::uint8_t *f = b + i + 2;
        bool ok = true;
        if (m_opt.checksum == Checksum::Sum8) {
            unsigned sum = 0;
            for (std::size_t k = 0; k < payload; ++k)
                sum += f[k];
            ok = (sum & 0xFF) == f[payload];
        } else if (m_opt.checksum == Checksum::Crc16Ccitt) {
            ok = crc16Ccitt(f, payload) == get16(f + payload, m_opt.byteOrder);
        }
        if (!ok) {
            error(ErrorKind::BadFrame);
            ++m_health.skippedBytes;
            ++i; // resynchronise: the real sync word may start inside this frame
            continue;
        }
        ++m_health.frames;
        const Vec3 e(static_cast<std::int16_t>(get16(f, m_opt.byteOrder)),
                     static_cast<std::int16_t>(get16(f + 2, m_opt.byteOrder)),
                     static_cast<std::int16_t>(get16(f + 4, m_opt.byteOrder)));
        const double t = m_opt.binaryTimestamp ? get32(f + 6, m_opt.byteOrder) : 0.0;
        const double temp =
            m_opt.binaryTemperature
                ? static_cast<std::int16_t>(get16(f + tempOffset(m_opt), m_opt.byteOrder)) *
                          m_opt.binaryTempScale +
                      m_opt.binaryTempOffsetC
                : std::numeric_limits<double>::quiet_NaN();
        emit(t, m_opt.binaryTimestamp, e, temp, out);
        i += frame;
    }
    m_bin.erase(m_bin.begin(), m_bin.begin() + static_cast<std::ptrdiff_t>(i));
}

// ---- timeline -----------------------------------------------------------------------------

void StreamParser::emit(double rawT, bool hasT, const Vec3 &e, double tempC,
                        std::vector<Sample> &out)
{
    Sample s;
    s.e = e;
    s.temp = tempC;
    if (!placeInTime(rawT, hasT, s))
        return;
    if (s.gap != GapReason::None)
        ++m_health.gaps;
    ++m_health.samples;
    out.push_back(s);
}

double StreamParser::unwrap(double rawT)
{
    const bool counter = m_opt.unwrap32 && m_opt.timeUnit != TimeUnit::Seconds;
    double u = rawT + m_wrapOffset;
    if (counter && m_haveTime && u < m_lastRaw - 2147483648.0) {
        const double wrapped = u + 4294967296.0;
        const double maxJumpRaw =
            std::max(m_opt.maxJumpS, 10.0 * m_health.periodS) / secondsPerUnit(m_opt.timeUnit);
        if (wrapped - m_lastRaw <= maxJumpRaw) {
            m_wrapOffset += 4294967296.0;
            u = wrapped;
        }
    }
    return u;
}

void StreamParser::learnPeriod(double dt)
{
    if (m_opt.nominalRateHz > 0.0 || m_nDts >= static_cast<int>(m_dts.size()))
        return;
    m_dts[static_cast<std::size_t>(m_nDts++)] = dt;
    if (m_nDts == static_cast<int>(m_dts.size())) {
        std::array<double, 15> sorted = m_dts;
        std::nth_element(sorted.begin(), sorted.begin() + 7, sorted.end());
        m_health.periodS = sorted[7];
    }
}

namespace {

/// `last + step`, but strictly after `last` even where `step` is below its resolution (a clock
/// at 1e13 s has a resolution of 2 ms: the fuzzer found times that stopped increasing).
double after(double last, double step)
{
    return std::max(last + step, std::nextafter(last, std::numeric_limits<double>::infinity()));
}

} // namespace

bool StreamParser::placeInTime(double rawT, bool hasT, Sample &s)
{
    const bool reconnected = m_reconnected;
    m_reconnected = false;
    if (!hasT) {
        const double rate = m_opt.nominalRateHz > 0.0 ? m_opt.nominalRateHz : 1.0;
        m_health.hostClock = true;
        if (m_health.periodS == 0.0)
            m_health.periodS = 1.0 / rate;
        s.t = static_cast<double>(m_index++) / rate;
        s.gap = reconnected ? GapReason::Reconnect : GapReason::None;
        return true;
    }
    const double u = unwrap(rawT);
    double t = u * secondsPerUnit(m_opt.timeUnit) + m_offsetS;
    const double period = m_health.periodS;
    const double maxJump = std::max(m_opt.maxJumpS, 10.0 * period);
    const double step = period > 0.0 ? period : 1e-6;
    // Where the device clock no longer tells the time that passed (it restarted or jumped), the
    // host's arrival times do when the caller gave them: a 3 s outage stays 3 s long.
    const double hostStep = m_hostNow - m_lastHost; // NaN without arrival times
    const auto reanchor = [&] {
        const double next = after(m_lastT, hostStep > step ? hostStep : step);
        m_offsetS += next - t;
        t = next;
    };
    if (m_haveTime) {
        const double dt = t - m_lastT;
        if (reconnected) {
            // The device restarted while unplugged: its time went back, or (given arrival
            // times) moved on by clearly less or more than the host saw pass.
            if (dt <= 0.0 || std::abs(dt - hostStep) > maxJump)
                reanchor();
            s.gap = GapReason::Reconnect;
        } else if (dt <= 0.0 || dt > maxJump) {
            const bool follows = m_haveCandidate && t > m_candidateT && t - m_candidateT <= maxJump;
            if (!follows) {
                error(dt <= 0.0 ? ErrorKind::TimeBackwards : ErrorKind::TimeJump);
                m_haveCandidate = true;
                m_candidateT = t;
                return false;
            }
            // Two consecutive samples agree on a new timeline: the device clock changed.
            ++m_health.clockResets;
            if (dt <= 0.0 || std::isfinite(hostStep)) // a jump ahead is kept only without host time
                reanchor();
            s.gap = GapReason::ClockReset;
        } else {
            if (period > 0.0 && dt > m_opt.gapFactor * period)
                s.gap = GapReason::Interval;
            else
                learnPeriod(dt);
        }
    } else if (reconnected) {
        s.gap = GapReason::Reconnect;
    }
    m_haveCandidate = false;
    m_haveTime = true;
    m_lastRaw = u;
    m_lastT = t;
    m_lastHost = m_hostNow;
    s.t = t;
    return true;
}

} // namespace accelcal::parse
