#include "core/io/device_line.h"

#include "core/base/strformat.h"

#include <charconv>
#include <cmath>
#include <set>
#include <system_error>

namespace accelcal::parse {

namespace {

constexpr std::string_view kDeviceTag = "#accelcal-";
constexpr std::size_t kMaxPairWordBytes = 64;

bool isPairSpace(char c)
{
    return c == ' ' || c == '\t';
}

std::string_view trimmedPairs(std::string_view s)
{
    while (!s.empty() && isPairSpace(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && isPairSpace(s.back()))
        s.remove_suffix(1);
    return s;
}

/// A value the pairs may hold: printable ASCII without spaces or '=', at most kMaxPairWordBytes.
bool isPairWord(std::string_view v)
{
    if (v.empty() || v.size() > kMaxPairWordBytes)
        return false;
    for (char c : v)
        if (c <= ' ' || c > '~' || c == '=')
            return false;
    return true;
}

/// `v` as a finite number in (0, max].
bool positivePairNumber(std::string_view v, double max, double &out)
{
    double x = 0.0;
    const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
    if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(x) || x <= 0.0 ||
        x > max)
        return false;
    out = x;
    return true;
}

/// "%g" without a locale's decimal comma, shortest that reads back.
std::string pairNumber(double x)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

std::string shownPair(std::string_view v)
{
    std::string s(v.substr(0, kMaxPairWordBytes));
    for (char &c : s)
        if (c < ' ' || c > '~')
            c = '?';
    return s + (v.size() > kMaxPairWordBytes ? "..." : "");
}

/// The sentence of an error line: control characters as spaces, cut at kMaxDeviceTextBytes.
std::string deviceSentence(std::string_view v)
{
    v = trimmedPairs(v);
    std::string s(v.substr(0, kMaxDeviceTextBytes));
    for (char &c : s)
        if (static_cast<unsigned char>(c) < ' ' || c == '\x7f')
            c = ' ';
    if (v.size() > kMaxDeviceTextBytes)
        s += "...";
    return s;
}

} // namespace

std::string DeviceIdentity::pairs() const
{
    std::string s = "part=" + part;
    if (rangeG > 0.0)
        s += " range_g=" + pairNumber(rangeG);
    s += " lsb_per_g=" + pairNumber(lsbPerG) + " odr_hz=" + pairNumber(odrHz);
    if (!filter.empty())
        s += " filter=" + filter;
    if (!firmware.empty())
        s += " fw=" + firmware;
    if (!columns.empty())
        s += " columns=" + columns;
    return s;
}

std::string DeviceIdentity::describe() const
{
    std::string s = part;
    if (rangeG > 0.0)
        s += ", ±" + pairNumber(rangeG) + " g";
    s += ", " + pairNumber(lsbPerG) + " counts/g, " + pairNumber(odrHz) + " Hz";
    if (!filter.empty())
        s += ", filter " + filter;
    if (!firmware.empty())
        s += ", firmware " + firmware;
    return s;
}

bool DeviceIdentity::operator==(const DeviceIdentity &o) const
{
    return part == o.part && rangeG == o.rangeG && lsbPerG == o.lsbPerG && odrHz == o.odrHz &&
           filter == o.filter && firmware == o.firmware && columns == o.columns;
}

bool parseDevicePairs(std::string_view pairs, DeviceIdentity &out, std::string &why)
{
    DeviceIdentity id;
    std::set<std::string> seen;
    bool hasScale = false, hasRate = false;
    pairs = trimmedPairs(pairs);
    while (!pairs.empty()) {
        std::size_t end = 0;
        while (end < pairs.size() && !isPairSpace(pairs[end]))
            ++end;
        const std::string_view item = pairs.substr(0, end);
        pairs = trimmedPairs(pairs.substr(end));
        const std::size_t eq = item.find('=');
        if (eq == std::string_view::npos || eq == 0) {
            why = "'" + shownPair(item) + "' is not a key=value pair";
            return false;
        }
        const std::string key(item.substr(0, eq));
        const std::string_view value = item.substr(eq + 1);
        if (!seen.insert(key).second) {
            why = key + ": given twice";
            return false;
        }
        if (key == "lsb_per_g" || key == "odr_hz" || key == "range_g") {
            double x = 0.0;
            const double max = key == "lsb_per_g" ? 1e7 : key == "odr_hz" ? 1e5 : 1e3;
            if (!positivePairNumber(value, max, x)) {
                why = strformat("%s: must be a number above 0 and at most %g, got '%s'",
                                key.c_str(), max, shownPair(value).c_str());
                return false;
            }
            (key == "lsb_per_g" ? id.lsbPerG : key == "odr_hz" ? id.odrHz : id.rangeG) = x;
            hasScale = hasScale || key == "lsb_per_g";
            hasRate = hasRate || key == "odr_hz";
        } else if (key == "part" || key == "filter" || key == "fw" || key == "columns") {
            if (!isPairWord(value)) {
                why = strformat("%s: must be 1 to %zu printable characters without spaces, got "
                                "'%s'",
                                key.c_str(), kMaxPairWordBytes, shownPair(value).c_str());
                return false;
            }
            (key == "part"     ? id.part
             : key == "filter" ? id.filter
             : key == "fw"     ? id.firmware
                               : id.columns) = std::string(value);
        } // other keys: a later firmware's, ignored
    }
    for (const auto &[present, key] :
         {std::pair{!id.part.empty(), "part"}, std::pair{hasScale, "lsb_per_g"},
          std::pair{hasRate, "odr_hz"}})
        if (!present) {
            why = std::string(key) + ": missing";
            return false;
        }
    out = id;
    return true;
}

bool isDeviceLine(std::string_view line)
{
    return line.substr(0, kDeviceTag.size()) == kDeviceTag;
}

DeviceLine parseDeviceLine(std::string_view line)
{
    DeviceLine d;
    if (!isDeviceLine(line))
        return d;
    std::string_view rest = line.substr(kDeviceTag.size());
    std::size_t end = 0;
    while (end < rest.size() && !isPairSpace(rest[end]))
        ++end;
    const std::string_view what = rest.substr(0, end);
    rest = rest.substr(end);
    std::string why;
    if (what == "id") {
        if (parseDevicePairs(rest, d.identity, why)) {
            d.kind = DeviceLineKind::Identity;
            return d;
        }
        d.text = "identification line: " + why;
    } else if (what == "error") {
        d.kind = DeviceLineKind::Error;
        d.text = deviceSentence(rest);
        if (d.text.empty())
            d.text = "(the device reported an error without saying which)";
        return d;
    } else if (what == "dropped") {
        const std::string_view v = trimmedPairs(rest);
        std::uint64_t n = 0;
        const std::string_view digits = v.substr(v.substr(0, 6) == "total=" ? 6 : v.size());
        const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), n);
        if (!digits.empty() && r.ec == std::errc() && r.ptr == digits.data() + digits.size()) {
            d.kind = DeviceLineKind::Dropped;
            d.dropped = n;
            return d;
        }
        d.text = "drop line: expected 'total=N', got '" + shownPair(v) + "'";
    } else {
        d.text = "unknown device line '#accelcal-" + shownPair(what) + "'";
    }
    d.kind = DeviceLineKind::Malformed;
    return d;
}

} // namespace accelcal::parse
