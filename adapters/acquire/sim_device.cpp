#include "adapters/acquire/sim_device.h"

#include "core/model/session.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace accelcal::acquire {

bool parseSimFormat(std::string_view text, SimFormat &out)
{
    if (text == "csv")
        out = SimFormat::Csv;
    else if (text == "arduino")
        out = SimFormat::Arduino;
    else if (text == "binary")
        out = SimFormat::Binary;
    else
        return false;
    return true;
}

parse::ParserOptions parserOptionsFor(SimFormat format, double rateHz, bool temperature)
{
    parse::ParserOptions o;
    o.format = format == SimFormat::Binary ? parse::WireFormat::Binary : parse::WireFormat::Text;
    o.timeUnit = parse::TimeUnit::Microseconds;
    o.nominalRateHz = rateHz;
    o.byteOrder = parse::ByteOrder::Little;
    o.checksum = parse::Checksum::Crc16Ccitt;
    o.binaryTimestamp = true;
    o.binaryTemperature = temperature;
    return o;
}

SimDevice::SimDevice(const SimDeviceOptions &options) : m_opt(options)
{
    sim::DrawnBench d =
        sim::drawBench(m_opt.truth, m_opt.bench, m_opt.rateHz, m_opt.startTimeS, m_opt.seed);
    m_truth = d.truth;
    m_bench = std::move(d.bench);
    m_binary =
        parserOptionsFor(SimFormat::Binary, m_opt.rateHz, m_truth.thermal.reportsTemperature);
    m_scratch.reserve(4096);
}

namespace {

std::uint32_t micros(double t)
{
    const double us = std::floor(t * 1e6 + 0.5);
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(us) & 0xFFFFFFFFu);
}

void putInt(std::string &out, double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(std::lround(v)));
    out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

std::int16_t clamp16(double v)
{
    const double r = std::round(v);
    return static_cast<std::int16_t>(r > 32767.0 ? 32767.0 : (r < -32768.0 ? -32768.0 : r));
}

} // namespace

void SimDevice::format(std::string &out)
{
    static const char *const labels[3] = {" ax:", " ay:", " az:"};
    const bool temp = m_scratch.hasTemperature();
    for (std::size_t i = 0; i < m_scratch.size(); ++i) {
        const std::uint32_t t = micros(m_scratch.t[i]);
        const Vec3 &e = m_scratch.e[i];
        if (m_opt.format == SimFormat::Binary) {
            const std::int16_t raw[3] = {clamp16(e.x()), clamp16(e.y()), clamp16(e.z())};
            std::uint8_t frame[32];
            // The MPU-6050's TEMP_OUT register: °C = raw/340 + 36.53.
            const std::int16_t tempRaw =
                temp ? clamp16((m_scratch.temp[i] - m_binary.binaryTempOffsetC) /
                               m_binary.binaryTempScale)
                     : 0;
            parse::encodeBinaryFrame(m_binary, raw, t, frame, tempRaw);
            out.append(reinterpret_cast<const char *>(frame), parse::binaryFrameSize(m_binary));
            continue;
        }
        const bool arduino = m_opt.format == SimFormat::Arduino;
        if (arduino)
            out += "t:";
        putInt(out, t);
        for (int k = 0; k < 3; ++k) {
            out += arduino ? labels[k] : ",";
            putInt(out, e[k]);
        }
        if (temp) { // as a sketch prints a float: two decimals
            char buf[32];
            const int n = std::snprintf(buf, sizeof buf, "%s%.2f", arduino ? " temp:" : ",",
                                        m_scratch.temp[i]);
            out.append(buf, static_cast<std::size_t>(n));
        }
        out += '\n';
    }
    m_scratch.clear();
}

void SimDevice::produce(double untilS, std::string &out)
{
    m_bench->generate(untilS, m_scratch);
    format(out);
}

void SimDevice::discard(double untilS)
{
    m_bench->generate(untilS, m_scratch);
    m_scratch.clear();
}

SimDevice::Reply SimDevice::command(std::string_view line)
{
    std::istringstream in{std::string(line)};
    std::string verb;
    in >> verb;
    Reply r;
    if (verb.empty()) {
        r.ok = false;
        return r;
    }
    if (verb == "pose") {
        std::string up = "+z", along = "+x", item;
        while (in >> item) {
            if (item.rfind("up=", 0) == 0)
                up = item.substr(3);
            else if (item.rfind("along=", 0) == 0)
                along = item.substr(6);
        }
        Mat3 R;
        std::string why;
        if (!placementFromUpAlong(up, along, R, why)) {
            r.ok = false;
            r.text = "pose: " + why;
            return r;
        }
        m_bench->setPose(R);
        r.text = "pose up=" + up + " along=" + along;
    } else if (verb == "slide") {
        double mm = 0.0, seconds = m_opt.slideDurationS;
        if (!(in >> mm) || !(mm > 0.0) || mm > 2000.0) {
            r.ok = false;
            r.text = "slide: expected a distance in mm (0 to 2000), e.g. 'slide 150'";
            return r;
        }
        if (in >> seconds; !(seconds >= 0.2 && seconds <= 60.0))
            seconds = m_opt.slideDurationS;
        if (m_bench->moving()) {
            r.ok = false;
            r.text = "slide: a slide is under way";
            return r;
        }
        seconds = m_bench->startSlide(m_opt.op, mm, seconds);
        m_slideReported = false;
        char buf[96];
        std::snprintf(buf, sizeof buf, "slide %.2f mm over %.2f s", mm, seconds);
        r.text = buf;
    } else if (verb == "still") {
        r.text = m_bench->moving() ? "still: a slide is under way" : "still";
    } else if (verb == "unplug") {
        double s = 0.0;
        if (!(in >> s) || !(s > 0.0) || s > 600.0) {
            r.ok = false;
            r.text = "unplug: expected seconds (0 to 600), e.g. 'unplug 2'";
            return r;
        }
        r.unplugS = s;
        r.text = "unplug " + std::to_string(s) + " s";
    } else {
        r.ok = false;
        r.text = "unknown command '" + verb + "' (pose, slide, still, unplug)";
    }
    return r;
}

std::string SimDevice::takeEvent()
{
    if (m_slideReported || m_bench->moving())
        return {};
    m_slideReported = true;
    char buf[64];
    std::snprintf(buf, sizeof buf, "caliper %.2f mm", m_bench->lastCaliperMm());
    return buf;
}

} // namespace accelcal::acquire
