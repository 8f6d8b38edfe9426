#include "core/firmware/c_header.h"

#include <cctype>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>

namespace accelcal {

namespace {

std::string number(double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    std::string s = buf;
    // A bare integer literal would be an int in C: keep every constant floating point.
    if (s.find_first_of(".eEn") == std::string::npos)
        s += ".0";
    return s;
}

/// Printable ASCII only, and never "*/" or "/*", so the comment stays one comment. The
/// symbols the fit's diagnoses use are spelled out first ("m/s²" → "m/s^2", "σ" → "sigma").
std::string commentSafe(const std::string &text)
{
    static const std::pair<const char *, const char *> kSpelled[] = {
        {"\u00b2", "^2"},  {"\u00b3", "^3"},  {"\u00b0", " deg"}, {"\u03c3", "sigma"},
        {"\u03c7", "chi"}, {"\u00b1", "+/-"}, {"\u00d7", "x"},    {"\u2013", "-"},
        {"\u2014", "-"},   {"\u2026", "..."}, {"\u2264", "<="},   {"\u2265", ">="},
        {"\u2212", "-"},   {"\u00b5", "u"},   {"\u0398", "Theta"}};
    std::string s = text;
    for (const auto &[from, to] : kSpelled)
        for (std::size_t p; (p = s.find(from)) != std::string::npos;)
            s.replace(p, std::char_traits<char>::length(from), to);
    std::string out;
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        out += (u >= 0x20 && u < 0x7f) ? c : '?';
    }
    for (std::size_t p;
         (p = out.find("*/")) != std::string::npos || (p = out.find("/*")) != std::string::npos;)
        out[p + 1] = '_';
    return out.empty() ? "-" : out;
}

std::string upper(std::string s)
{
    for (char &c : s)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

void matrix(std::ostringstream &o, const std::string &real, const std::string &name, const Mat3 &m,
            const char *what)
{
    o << "/* " << what << " */\n";
    o << "static const " << real << " " << name << "[3][3] = {\n";
    for (int r = 0; r < 3; ++r)
        o << "    {" << number(m(r, 0)) << ", " << number(m(r, 1)) << ", " << number(m(r, 2)) << "}"
          << (r < 2 ? "," : "") << "\n";
    o << "};\n";
}

/// `name[3][order]`: one row per output axis, one column per power of dT.
void polynomialRows(std::ostringstream &o, const std::string &real, const std::string &name,
                    const Eigen::Matrix<double, 3, Eigen::Dynamic> &m, const char *what)
{
    o << "/* " << what << " */\n";
    o << "static const " << real << " " << name << "[3][" << m.cols() << "] = {\n";
    for (int r = 0; r < 3; ++r) {
        o << "    {";
        for (Eigen::Index k = 0; k < m.cols(); ++k)
            o << (k ? ", " : "") << number(m(r, k));
        o << "}" << (r < 2 ? "," : "") << "\n";
    }
    o << "};\n";
}

void temperatureBlock(std::ostringstream &o, const std::string &p, const std::string &P,
                      const std::string &real, const CHeaderInfo &info)
{
    if (info.validRange) {
        o << "/* Temperature, deg C: the calibration holds over " << P << "_TEMP_MIN_C.." << P
          << "_TEMP_MAX_C" << (info.thermal ? " (the thermal model's range)" : "")
          << ".\n * Readings more than " << P
          << "_TEMP_MARGIN_C outside it may be off by the sensor's drift. */\n";
        o << "#define " << P << "_TEMP_MIN_C " << number(info.validRange->minC) << "\n";
        o << "#define " << P << "_TEMP_MAX_C " << number(info.validRange->maxC) << "\n";
        o << "#define " << P << "_TEMP_MARGIN_C " << number(info.marginC) << "\n";
        o << "/* 1 if temp_c (deg C) lies within the range, widened by the margin; else 0. */\n";
        o << "static inline int " << p << "_temperature_ok(" << real << " temp_c)\n{\n"
          << "    return temp_c >= " << P << "_TEMP_MIN_C - " << P
          << "_TEMP_MARGIN_C && temp_c <= " << P << "_TEMP_MAX_C + " << P
          << "_TEMP_MARGIN_C;\n}\n\n";
    }
    o << "#define " << P << "_THERMAL " << (info.thermal ? 1 : 0) << "\n";
    if (!info.thermal)
        return;
    const ThermalModel &m = *info.thermal;
    o << "/* Thermal model: f = (f_ref - d(dT)) / (1 + s(dT)), dT = clamp(temp_c, "
      << number(m.minC) << ", " << number(m.maxC) << ") - " << P
      << "_TEMP_REF_C,\n * d = sum_k d[i][k-1]*dT^k (m/s^2), s = sum_k s[i][k-1]*dT^k. */\n";
    o << "#define " << P << "_TEMP_REF_C " << number(m.refC) << "\n";
    o << "#define " << P << "_THERMAL_ORDER " << m.order() << "\n";
    polynomialRows(o, real, p + "_d", m.offset, "d: offset drift, m/s^2 per deg C^k");
    if (m.hasSensitivity())
        polynomialRows(o, real, p + "_s", m.sensitivity, "s: sensitivity drift, per deg C^k");
    o << "\n";
}

void applyFunction(std::ostringstream &o, const std::string &p, const std::string &real,
                   bool quadratic, const std::optional<ThermalModel> &thermal)
{
    o << "/* f = T*E" << (quadratic ? " + A*E12 + S*E2" : "") << " + b: raw output e[3] ("
      << "device units)\n * to specific force f[3] (m/s^2, fixture frame)"
      << (thermal ? ", compensated at the sensor\n * temperature temp_c (deg C, a number; "
                    "clamped to the fitted range)"
                  : "")
      << ". f must not alias e. */\n";
    o << "static inline void " << p << "_apply(const " << real << " e[3], "
      << (thermal ? real + " temp_c, " : std::string()) << real << " f[3])\n{\n";
    if (quadratic) {
        o << "    const " << real << " e12[3] = {e[0] * e[1], e[1] * e[2], e[2] * e[0]};\n";
        o << "    const " << real << " e2[3] = {e[0] * e[0], e[1] * e[1], e[2] * e[2]};\n";
    }
    o << "    int i;\n    for (i = 0; i < 3; ++i) {\n";
    o << "        f[i] = " << p << "_b[i] + " << p << "_T[i][0] * e[0] + " << p
      << "_T[i][1] * e[1] + " << p << "_T[i][2] * e[2];\n";
    if (quadratic) {
        o << "        f[i] += " << p << "_A[i][0] * e12[0] + " << p << "_A[i][1] * e12[1] + " << p
          << "_A[i][2] * e12[2];\n";
        o << "        f[i] += " << p << "_S[i][0] * e2[0] + " << p << "_S[i][1] * e2[1] + " << p
          << "_S[i][2] * e2[2];\n";
    }
    o << "    }\n";
    if (thermal) {
        const std::string lo = number(thermal->minC), hi = number(thermal->maxC);
        o << "    {\n"
          << "        const " << real << " tc = temp_c < " << lo << " ? " << lo << " : (temp_c > "
          << hi << " ? " << hi << " : temp_c);\n"
          << "        const " << real << " dt = tc - " << number(thermal->refC) << ";\n"
          << "        int k;\n"
          << "        for (i = 0; i < 3; ++i) {\n"
          << "            " << real << " d = 0, s = 0, pw = 1;\n"
          << "            for (k = 0; k < " << thermal->order() << "; ++k) {\n"
          << "                pw *= dt;\n"
          << "                d += " << p << "_d[i][k] * pw;\n";
        if (thermal->hasSensitivity())
            o << "                s += " << p << "_s[i][k] * pw;\n";
        o << "            }\n"
          << "            f[i] = (f[i] - d) / (1 + s);\n"
          << "        }\n"
          << "    }\n";
    }
    o << "}\n";
}

} // namespace

bool isCPrefix(const std::string &s)
{
    if (s.empty() || s.size() > 40 || !std::isalpha(static_cast<unsigned char>(s[0])))
        return false;
    for (char c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
            return false;
    return true;
}

std::string cHeader(const SensorModel &model, const CHeaderInfo &info)
{
    const std::string &p = info.prefix;
    const std::string P = upper(p);
    const std::string real = P + "_REAL";
    const bool quadratic = model.kind == ModelKind::Quadratic;
    std::ostringstream o;
    const bool notValid = !info.notValid.empty();
    if (notValid) // the first line: what nobody may miss
        o << "/* " << commentSafe(info.notValid) << " */\n";
    o << "/* Accelerometer calibration generated by " << commentSafe(info.software)
      << " export-c from " << commentSafe(info.source) << ".\n"
      << " * Sensor " << commentSafe(info.sensorId) << ", raw units " << commentSafe(info.units)
      << ", model " << toString(model.kind) << ", calibrated " << commentSafe(info.createdUtc)
      << ".\n"
      << " * f = T*E + A*E12 + S*E2 + b, E = raw output [Ex Ey Ez] in device units,\n"
      << " * E12 = [Ex*Ey, Ey*Ez, Ez*Ex], E2 = [Ex^2, Ey^2, Ez^2], f in m/s^2 (fixture frame).\n"
      << " * Define " << real << " as float before including this for single precision. */\n";
    o << "#ifndef " << P << "_CALIBRATION_H\n#define " << P << "_CALIBRATION_H\n\n";
    o << "#ifndef " << real << "\n#define " << real << " double\n#endif\n\n";
    o << "#define " << P << "_MODEL_QUADRATIC " << (quadratic ? 1 : 0) << "\n";
    o << "/* 1: exported with --force although not a valid calibration (see the first line);\n"
      << " * firmware may refuse it, e.g. _Static_assert(!" << P
      << "_CALIBRATION_NOT_VALID, \"...\"). */\n";
    o << "#define " << P << "_CALIBRATION_NOT_VALID " << (notValid ? 1 : 0) << "\n\n";
    matrix(o, real, p + "_T", model.T(), "T: scale and misalignment, m/s^2 per raw unit");
    if (quadratic) {
        matrix(o, real, p + "_A", model.A(),
               "A: cross-product terms, columns ExEy EyEz EzEx, m/s^2 per raw unit^2");
        matrix(o, real, p + "_S", model.S(),
               "S: quadratic terms, columns Ex^2 Ey^2 Ez^2, m/s^2 per raw unit^2");
    }
    const Vec3 b = model.b();
    o << "/* b: bias, m/s^2 */\n";
    o << "static const " << real << " " << p << "_b[3] = {" << number(b.x()) << ", "
      << number(b.y()) << ", " << number(b.z()) << "};\n\n";
    temperatureBlock(o, p, P, real, info);
    applyFunction(o, p, real, quadratic, info.thermal);
    o << "\n#endif /* " << P << "_CALIBRATION_H */\n";
    return o.str();
}

} // namespace accelcal
