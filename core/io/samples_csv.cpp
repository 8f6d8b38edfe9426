#include "core/io/samples_csv.h"

#include "core/base/strformat.h"
#include "core/io/input_file.h"
#include "core/io/output_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>

namespace accelcal {

std::size_t SampleSeries::lowerBound(double time) const
{
    return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), time) - t.begin());
}

double medianTimeStep(const std::vector<double> &t, std::size_t begin, std::size_t end)
{
    end = std::min(end, t.size());
    if (end < begin + 2)
        return 0.0;
    std::vector<double> dt(end - begin - 1);
    for (std::size_t i = begin; i + 1 < end; ++i)
        dt[i - begin] = t[i + 1] - t[i];
    const auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
    std::nth_element(dt.begin(), mid, dt.end());
    return *mid;
}

double meanSampleRateHz(const SampleSeries &s, double fallback)
{
    if (s.size() < 2 || !(s.t.back() > s.t.front()))
        return fallback;
    return static_cast<double>(s.size() - 1) / (s.t.back() - s.t.front());
}

double meanTemperature(const SampleSeries &s, std::size_t begin, std::size_t end)
{
    end = std::min(end, s.size());
    if (!s.hasTemperature() || end <= begin)
        return std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = begin; i < end; ++i)
        if (std::isfinite(s.temp[i])) {
            sum += s.temp[i];
            ++n;
        }
    return n > 0 ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

namespace {

std::string headerText(const CsvColumns &cols)
{
    return std::string(cols.names[0]) + "," + cols.names[1] + "," + cols.names[2] + "," +
           cols.names[3];
}

const char *columnName(const CsvColumns &cols, int col)
{
    return col < 4 ? cols.names[col] : cols.optional;
}

/// "expected 4 columns (t,ex,ey,ez), found 3" (or 5, with the optional column).
Diagnosis columnCount(const CsvColumns &cols, int want, int found)
{
    return {DiagnosisCode::SamplesColumnCount,
            {DiagnosisArg::integer(want),
             DiagnosisArg::name(headerText(cols) +
                                (want == 5 ? std::string(",") + cols.optional : std::string())),
             DiagnosisArg::integer(found)},
            {}};
}

/// A line's problem with column `col`: `code`, the column's name first, then `args`.
Diagnosis columnProblem(DiagnosisCode code, const CsvColumns &cols, int col,
                        std::vector<DiagnosisArg> args = {})
{
    Diagnosis d{code, {DiagnosisArg::name(columnName(cols, col))}, {}};
    d.args.insert(d.args.end(), args.begin(), args.end());
    return d;
}

bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\r';
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (isSpace(s.front()) || s.front() == '\n'))
        s.remove_prefix(1);
    while (!s.empty() && (isSpace(s.back()) || s.back() == '\n'))
        s.remove_suffix(1);
    return s;
}

/// Splits one data line into exactly `want` numbers (4, or 5 with the optional column). Returns
/// no diagnosis on success, else the reason (samples.*, without location).
Diagnosis parseLine(std::string_view line, bool commaSeparated, const CsvColumns &cols, int want,
                    double out[5])
{
    const char *p = line.data();
    const char *const end = line.data() + line.size();
    int col = 0;
    bool afterComma = false;
    while (true) {
        while (p < end && isSpace(*p))
            ++p;
        if (p == end)
            break;
        afterComma = false;
        if (col == want) {
            int extra = 1;
            for (const char *q = p; q < end; ++q)
                extra += (*q == (commaSeparated ? ',' : ' ')) ? 1 : 0;
            return columnCount(cols, want, want + extra);
        }
        const char *start = p;
        if (*p == '+')
            ++p;
        double v = 0.0;
        const auto res = std::from_chars(p, end, v);
        const char *fieldEnd = res.ptr;
        if (res.ec == std::errc::result_out_of_range)
            return columnProblem(DiagnosisCode::SamplesValueOutOfRange, cols, col,
                                 {DiagnosisArg::name(quoteInput(std::string_view(
                                     start, static_cast<std::size_t>(end - start))))});
        if (res.ec != std::errc() || (fieldEnd < end && !isSpace(*fieldEnd) && *fieldEnd != ',')) {
            const char *stop = start;
            while (stop < end && *stop != ',' && !isSpace(*stop))
                ++stop;
            return columnProblem(DiagnosisCode::SamplesNotANumber, cols, col,
                                 {DiagnosisArg::name(quoteInput(std::string_view(
                                     start, static_cast<std::size_t>(stop - start))))});
        }
        if (!std::isfinite(v))
            return columnProblem(std::isnan(v) ? DiagnosisCode::SamplesValueNaN
                                               : DiagnosisCode::SamplesValueInfinite,
                                 cols, col);
        if (col < 4 && std::abs(v) > kMaxRawValue)
            return columnProblem(
                DiagnosisCode::SamplesValueBeyondRange, cols, col,
                {DiagnosisArg::number(v, 'g', 6), DiagnosisArg::number(kMaxRawValue, 'g', 6)});
        if (col == 4 && !plausibleTemperature(v))
            return columnProblem(DiagnosisCode::SamplesTemperatureImplausible, cols, col,
                                 {DiagnosisArg::number(v, 'g', 6),
                                  DiagnosisArg::number(kMinTempC, 'g', 6),
                                  DiagnosisArg::number(kMaxTempC, 'g', 6)});
        out[col++] = v;
        p = fieldEnd;
        while (p < end && isSpace(*p))
            ++p;
        if (p < end && *p == ',') {
            if (!commaSeparated)
                return {DiagnosisCode::SamplesMixedSeparators, {}, {}};
            ++p;
            afterComma = true;
            if (col == want) {
                while (p < end && isSpace(*p))
                    ++p;
                if (p == end)
                    return {DiagnosisCode::SamplesTrailingComma, {}, {}};
            }
        } else if (commaSeparated && p < end && col < want) {
            return columnProblem(DiagnosisCode::SamplesCommaExpected, cols, col - 1);
        }
    }
    if (col == 4 && want == 5 && afterComma) { // `t,ex,ey,ez,`: no temperature for this one
        out[4] = std::numeric_limits<double>::quiet_NaN();
        return {};
    }
    if (col < want)
        return columnCount(cols, want, col);
    return {};
}

/// Number of fields of a headerless line (separators as parseLine takes them).
int countFields(std::string_view line, bool commaSeparated)
{
    if (commaSeparated)
        return 1 + static_cast<int>(std::count(line.begin(), line.end(), ','));
    int n = 0;
    for (std::size_t i = 0; i < line.size(); ++i)
        if (!isSpace(line[i]) && (i == 0 || isSpace(line[i - 1])))
            ++n;
    return n;
}

/// Parses the header; `withOptional` is set when it names the optional fifth column.
bool parseHeader(std::string_view line, const CsvColumns &cols, bool &withOptional, Diagnosis &why)
{
    withOptional = false;
    std::string_view rest = line;
    for (int col = 0; col < 4; ++col) {
        const std::size_t comma = rest.find(',');
        std::string_view name = trim(rest.substr(0, comma));
        if (name != cols.names[col]) {
            why = {
                DiagnosisCode::SamplesBadHeader,
                {DiagnosisArg::name(headerText(cols)), DiagnosisArg::name(quoteInput(trim(line)))},
                {}};
            return false;
        }
        if (col < 3) {
            if (comma == std::string_view::npos) {
                why = {DiagnosisCode::SamplesBadHeader,
                       {DiagnosisArg::name(headerText(cols)),
                        DiagnosisArg::name(quoteInput(trim(line)))},
                       {}};
                return false;
            }
            rest.remove_prefix(comma + 1);
        } else if (comma != std::string_view::npos) {
            rest.remove_prefix(comma + 1);
            const std::string_view extra = trim(rest);
            if (cols.optional != nullptr && extra == cols.optional) {
                withOptional = true;
                return true;
            }
            why = cols.optional != nullptr ? Diagnosis{DiagnosisCode::SamplesHeaderTooWideOptional,
                                                       {DiagnosisArg::name(headerText(cols)),
                                                        DiagnosisArg::name(cols.optional)},
                                                       {}}
                                           : Diagnosis{DiagnosisCode::SamplesHeaderTooWide,
                                                       {DiagnosisArg::name(headerText(cols))},
                                                       {}};
            return false;
        }
    }
    return true;
}

void noteGapMarker(std::string_view comment, SampleSeries &samples)
{
    // Recorder marker: "# gap after t=12.345 ..."
    constexpr std::string_view key = "gap after t=";
    const std::size_t pos = comment.find(key);
    if (pos == std::string_view::npos)
        return;
    const char *p = comment.data() + pos + key.size();
    double v = 0.0;
    if (std::from_chars(p, comment.data() + comment.size(), v).ec == std::errc())
        samples.gaps.push_back(v);
}

/// The reading of one samples file line by line, shared by the whole-text and the block reader:
/// header, comments, gap markers, the torn last line, strictly increasing t across blocks.
class LineReader
{
public:
    LineReader(const std::string &name, const CsvColumns &columns, CsvReadResult &result)
        : m_name(name), m_columns(columns), m_result(result)
    {
    }

    /// One line without its '\n' (`terminated`: one followed it). False after the last line
    /// that can be read (an unterminated one, which is ignored with a note).
    bool line(std::string_view line, bool terminated)
    {
        SampleSeries &s = m_result.samples;
        // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first line.
        if (++m_lineNo == 1 && line.substr(0, 3) == "\xEF\xBB\xBF")
            line.remove_prefix(3);
        const std::string_view trimmed = trim(line);
        if (trimmed.empty())
            return true;
        if (trimmed.front() == '#') {
            noteGapMarker(trimmed, s);
            noteDeviceComment(trimmed);
            return true;
        }
        if (m_state == State::Header) {
            m_state = State::Data;
            const char c = trimmed.front();
            const bool numeric = (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
            if (!numeric) {
                Diagnosis why;
                bool optional = false;
                if (!parseHeader(trimmed, m_columns, optional, why))
                    throw InputError(fileLine(m_name, m_lineNo), why);
                m_want = optional ? 5 : 4;
                return true;
            }
            m_result.headerless = true;
            m_comma = trimmed.find(',') != std::string_view::npos;
            // A headerless file with five fields carries the optional column (t x y z temp).
            if (m_columns.optional != nullptr && countFields(trimmed, m_comma) == 5)
                m_want = 5;
        }
        double v[5];
        const Diagnosis why = parseLine(line, m_comma, m_columns, m_want, v);
        if (!why.empty() || !terminated) {
            if (!terminated) {
                m_result.notes.push_back({DiagnosisCode::SamplesTornLastLine,
                                          {DiagnosisArg::name(fileLine(m_name, m_lineNo))},
                                          {}});
                return false;
            }
            throw InputError(fileLine(m_name, m_lineNo), why);
        }
        if (m_count > 0 && !(v[0] > m_prevT)) {
            throw InputError(fileLine(m_name, m_lineNo),
                             Diagnosis{v[0] == m_prevT ? DiagnosisCode::SamplesTimeRepeats
                                                       : DiagnosisCode::SamplesTimeGoesBack,
                                       {DiagnosisArg::number(v[0], 'g', 9),
                                        DiagnosisArg::number(m_prevT, 'g', 9),
                                        DiagnosisArg::integer(m_prevLine)},
                                       {}});
        }
        if (m_want == 5)
            s.push(v[0], Vec3(v[1], v[2], v[3]), v[4]);
        else
            s.push(v[0], Vec3(v[1], v[2], v[3]));
        m_prevT = v[0];
        m_prevLine = m_lineNo;
        ++m_count;
        return true;
    }

    /// After the last line: a file without samples is refused.
    void finish() const
    {
        if (m_state == State::Header)
            throw InputError(m_name, Diagnosis{DiagnosisCode::SamplesEmpty, {}, {}});
        if (m_count == 0)
            throw InputError(m_name, Diagnosis{DiagnosisCode::SamplesHeaderOnly, {}, {}});
    }

private:
    enum class State { Header, Data };
    const std::string &m_name;
    const CsvColumns &m_columns;
    CsvReadResult &m_result;

    /// `# device <pairs>`, as the Recorder writes the firmware's identification.
    void noteDeviceComment(std::string_view comment)
    {
        constexpr std::string_view key = "# device ";
        if (comment.substr(0, key.size()) != key)
            return;
        parse::DeviceIdentity id;
        std::string why;
        if (parse::parseDevicePairs(comment.substr(key.size()), id, why))
            m_result.device = id;
        else
            m_result.notes.push_back(
                {DiagnosisCode::SamplesDeviceCommentUnread,
                 {DiagnosisArg::name(fileLine(m_name, m_lineNo)), DiagnosisArg::name(why)},
                 {}});
    }
    State m_state = State::Header;
    bool m_comma = true;
    int m_want = 4; ///< columns per line: 5 with the optional one
    long long m_lineNo = 0;
    long long m_prevLine = 0;
    double m_prevT = 0.0;
    std::size_t m_count = 0;
};

/// Splits text, given in chunks of any size, into lines for a LineReader, in bounded memory: a
/// line longer than kMaxLineBytes, or a NUL byte anywhere, stops the reading at once with the
/// line and byte named (a device, a binary file, or zeros a power cut left at a file's end).
class LineSplitter
{
public:
    LineSplitter(const std::string &name, LineReader &reader) : m_name(name), m_reader(reader) {}

    /// Feeds the next chunk; `afterLine` runs after every complete line.
    template <typename AfterLine> void feed(std::string_view chunk, AfterLine &&afterLine)
    {
        const void *nul = std::memchr(chunk.data(), 0, chunk.size());
        const std::size_t usable =
            nul ? static_cast<std::size_t>(static_cast<const char *>(nul) - chunk.data())
                : chunk.size();
        std::string_view rest = chunk.substr(0, usable);
        for (std::size_t nl; !m_done && (nl = rest.find('\n')) != std::string_view::npos;) {
            std::string_view line = rest.substr(0, nl);
            if (!m_carry.empty()) {
                checkLength(m_carry.size() + line.size());
                m_carry.append(line);
                line = m_carry;
            } else {
                checkLength(line.size());
            }
            ++m_lines;
            if (!m_reader.line(line, true))
                m_done = true;
            m_carry.clear();
            rest.remove_prefix(nl + 1);
            afterLine();
        }
        checkLength(m_carry.size() + rest.size());
        m_carry.append(rest);
        if (nul) {
            // Zeros after complete lines are what a power cut can leave at a recording's end.
            const unsigned long long at = m_offset + usable;
            const bool afterLines = m_lines > 0 && m_carry.empty();
            throw InputError(fileLine(m_name, m_lines + 1),
                             binaryContentMessage(
                                 at, "samples text file",
                                 afterLines
                                     ? "if a power cut left zeros at the end of a "
                                       "recording, keep the lines before them (truncate -s " +
                                           std::to_string(at) + " " + m_name + ") and read it again"
                                     : std::string()));
        }
        m_offset += chunk.size();
    }

    /// After the last chunk: the unterminated last line, then the end-of-file checks.
    void finish()
    {
        if (!m_done && !m_carry.empty())
            m_reader.line(m_carry, false);
        m_reader.finish();
    }

private:
    void checkLength(std::size_t bytes) const
    {
        if (bytes > kMaxLineBytes)
            throw InputError(
                fileLine(m_name, m_lines + 1),
                Diagnosis{DiagnosisCode::SamplesLineTooLong,
                          {DiagnosisArg::integer(static_cast<long long>(kMaxLineBytes)),
                           DiagnosisArg::integer(static_cast<long long>(kMaxLineBytes))},
                          {}});
    }

    const std::string &m_name;
    LineReader &m_reader;
    std::string m_carry; // a line straddling two chunks
    unsigned long long m_offset = 0;
    long long m_lines = 0;
    bool m_done = false;
};

constexpr std::size_t kChunkBytes = 1 << 16;

/// Reads a samples file chunk by chunk into `reader`.
template <typename AfterLine>
void readSamplesFile(const std::string &path, LineReader &reader, AfterLine &&afterLine)
{
    InputFile in(path, "samples file");
    LineSplitter split(path, reader);
    std::vector<char> chunk(kChunkBytes);
    for (std::size_t got; (got = in.read(chunk.data(), chunk.size())) > 0;)
        split.feed(std::string_view(chunk.data(), got), afterLine);
    split.finish();
}

} // namespace

CsvReadResult parseSamplesCsv(std::string_view text, const std::string &name,
                              const CsvColumns &columns)
{
    CsvReadResult result;
    result.samples.reserve(text.size() / 28 + 16);
    LineReader reader(name, columns, result);
    LineSplitter split(name, reader);
    split.feed(text, [] {});
    split.finish();
    return result;
}

std::vector<Diagnosis>
readSamplesCsvBlocks(const std::string &path, std::size_t blockSamples,
                     const std::function<void(const SampleSeries &)> &onBlock,
                     const CsvColumns &columns)
{
    blockSamples = std::max<std::size_t>(blockSamples, 1);
    CsvReadResult block;
    block.samples.reserve(blockSamples);
    LineReader reader(path, columns, block);
    const auto deliver = [&] {
        onBlock(block.samples);
        block.samples.t.clear();
        block.samples.e.clear();
        block.samples.gaps.clear();
        block.samples.temp.clear();
    };
    readSamplesFile(path, reader, [&] {
        if (block.samples.size() >= blockSamples)
            deliver();
    });
    if (!block.samples.empty())
        deliver();
    return block.notes;
}

CsvReadResult readSamplesCsv(const std::string &path, const CsvColumns &columns)
{
    CsvReadResult result;
    LineReader reader(path, columns, result);
    readSamplesFile(path, reader, [] {});
    return result;
}

std::string formatSampleLine(double t, const Vec3 &e)
{
    return formatSampleLine(t, e, std::numeric_limits<double>::infinity());
}

std::string formatSampleLine(double t, const Vec3 &e, double tempC)
{
    char buf[160];
    char *p = buf;
    char *const end = buf + sizeof buf;
    auto put = [&](double v, bool fixedTime) {
        std::to_chars_result r = fixedTime
                                     ? std::to_chars(p, end, v, std::chars_format::general, 17)
                                     : std::to_chars(p, end, v);
        p = r.ptr;
    };
    put(t, true);
    for (int i = 0; i < 3; ++i) {
        *p++ = ',';
        put(e[i], false);
    }
    if (!std::isinf(tempC)) { // infinity: the four-column form
        *p++ = ',';
        if (!std::isnan(tempC))
            put(tempC, false);
    }
    return std::string(buf, static_cast<std::size_t>(p - buf));
}

bool writeSamplesCsv(const std::string &path, const SampleSeries &samples, std::string &error,
                     const std::vector<std::string> &comments)
{
    OutputFile out;
    if (!out.open(path, error))
        return false;
    std::string chunk;
    chunk.reserve(1 << 16);
    for (const std::string &c : comments)
        chunk += "# " + c + '\n';
    const bool temp = samples.hasTemperature();
    chunk += temp ? "t,ex,ey,ez,temp_c\n" : "t,ex,ey,ez\n";
    for (std::size_t i = 0; i < samples.size(); ++i) {
        chunk += temp ? formatSampleLine(samples.t[i], samples.e[i], samples.temp[i])
                      : formatSampleLine(samples.t[i], samples.e[i]);
        chunk += '\n';
        if (chunk.size() > (1 << 16) - 200) {
            out.write(chunk);
            chunk.clear();
        }
    }
    out.write(chunk);
    return out.commit(error);
}

} // namespace accelcal
