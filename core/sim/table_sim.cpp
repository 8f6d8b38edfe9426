#include "core/sim/table_sim.h"

#include "core/model/constants.h"

#include "core/io/output_file.h"
#include "core/io/samples_csv.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace accelcal::sim {

namespace {

/// Fixture axis `axis` (0..2) along `sign`·(inwards, −x of the platter), the next axis along the
/// inner axis (platter z), the third completing a right-handed frame; lever arm on platter +x.
TableMount campaignMount(int axis, double sign, double leverArm)
{
    TableMount m;
    m.leverArm = Vec3(leverArm, 0.0, 0.0);
    const Vec3 inwards = -sign * Vec3::UnitX();
    m.R_PF.col(axis) = inwards;
    m.R_PF.col((axis + 1) % 3) = Vec3::UnitZ();
    m.R_PF.col((axis + 2) % 3) = inwards.cross(Vec3::UnitZ());
    return m;
}

TableMount verificationMount()
{
    TableMount m;
    m.leverArm = Vec3(0.15, 0.05, 0.10);
    m.R_PF =
        Eigen::AngleAxisd(40.0 * kDegToRad, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
    return m;
}

/// One experiment's condition: tilt (rad), inner angle (rad, static ones) or rate (rad/s).
struct Condition
{
    double tilt = 0.0;
    double innerAngle = 0.0;
    double innerRate = 0.0;
};

/// Appends a transition from the current state to `c`, then its constant window.
class Planner
{
public:
    Planner(const TableCampaignOptions &opt, double t) : m_opt(opt), m_t(t) {}

    void go(const Condition &c, const TableMount &mount, const std::string &id)
    {
        const double T = m_opt.transitionS;
        const AxisState o = m_outer, i = m_inner;
        const double innerTarget =
            c.innerRate != 0.0 ? i.angle + 0.5 * (i.rate + c.innerRate) * T : c.innerAngle;
        add(T, AxisPiece::hermite(o.angle, o.rate, c.tilt, 0.0, T),
            AxisPiece::hermite(i.angle, i.rate, innerTarget, c.innerRate, T), mount, {});
        AxisPiece outer, inner;
        outer.c[0] = c.tilt;
        inner.c[0] = innerTarget;
        inner.c[1] = c.innerRate;
        add(m_opt.windowS, outer, inner, mount, id);
    }

    void add(double duration, const AxisPiece &outer, const AxisPiece &inner,
             const TableMount &mount, const std::string &window)
    {
        m_pieces.push_back({m_t, m_t + duration, outer, inner, mount, window});
        m_t += duration;
        m_outer = outer.at(duration);
        m_inner = inner.at(duration);
    }

    /// Back to rest, level (the technician re-mounts the sensor after this).
    void stop(const TableMount &mount)
    {
        const double T = m_opt.transitionS;
        const double target = m_inner.angle + 0.5 * m_inner.rate * T;
        add(T, AxisPiece::hermite(m_outer.angle, m_outer.rate, 0.0, 0.0, T),
            AxisPiece::hermite(m_inner.angle, m_inner.rate, target, 0.0, T), mount, {});
        m_inner.angle = std::remainder(m_inner.angle, 2.0 * kPi); // re-zeroed while at rest
    }

    std::vector<TablePiece> m_pieces;
    AxisState m_outer, m_inner;

private:
    const TableCampaignOptions &m_opt;
    double m_t;
};

void addVerification(Planner &p, const TableCampaignOptions &opt)
{
    const TableMount mount = verificationMount();
    AxisPiece outer, inner;
    outer.c[0] = 20.0 * kDegToRad;
    outer.amplitude = 40.0 * kDegToRad;
    outer.omega = 2.0 * kPi * 0.1;
    inner.c[0] = p.m_inner.angle;
    inner.amplitude = 120.0 * kDegToRad;
    inner.omega = 2.0 * kPi * 0.25;
    // Ease into the sinusoid: end the transition at its initial angle and rate.
    const double T = 1.5 * opt.transitionS;
    const AxisState o0 = outer.at(0.0), i0 = inner.at(0.0);
    p.add(T, AxisPiece::hermite(p.m_outer.angle, p.m_outer.rate, o0.angle, o0.rate, T),
          AxisPiece::hermite(p.m_inner.angle, p.m_inner.rate, i0.angle, i0.rate, T), mount, {});
    p.add(opt.verificationS, outer, inner, mount, "verification");
    p.stop(mount);
}

} // namespace

AxisState AxisPiece::at(double tau) const
{
    const double s = std::sin(omega * tau + phase), co = std::cos(omega * tau + phase);
    AxisState a;
    a.angle = c[0] + tau * (c[1] + tau * (c[2] + tau * c[3])) + amplitude * s;
    a.rate = c[1] + tau * (2.0 * c[2] + 3.0 * tau * c[3]) + amplitude * omega * co;
    a.accel = 2.0 * c[2] + 6.0 * tau * c[3] - amplitude * omega * omega * s;
    return a;
}

AxisPiece AxisPiece::hermite(double a0, double rate0, double a1, double rate1, double duration)
{
    const double T = duration, d = a1 - a0;
    AxisPiece p;
    p.c[0] = a0;
    p.c[1] = rate0;
    p.c[2] = (3.0 * d - (2.0 * rate0 + rate1) * T) / (T * T);
    p.c[3] = (-2.0 * d + (rate0 + rate1) * T) / (T * T * T);
    return p;
}

std::vector<TablePiece> tableCampaignPlan(const TableCampaignOptions &opt, double startTime)
{
    Planner p(opt, startTime);
    const double r = opt.leverArmM, g = opt.gravity;
    int n = 0;
    auto id = [&n] {
        char buf[8];
        std::snprintf(buf, sizeof buf, "tb%02d", ++n);
        return std::string(buf);
    };
    for (int m = 0; m < 6; ++m) {
        const int axis = m / 2;
        const double sign = m % 2 == 0 ? 1.0 : -1.0;
        const TableMount mount = campaignMount(axis, sign, r);
        const double spin = m % 2 == 0 ? 1.0 : -1.0; // alternate the direction of rotation
        p.go({45.0 * kDegToRad, (60.0 * m + 30.0) * kDegToRad, 0.0}, mount, id());
        p.go({90.0 * kDegToRad, 0.0, 0.8 * spin}, mount, id());
        p.go({30.0 * kDegToRad, 0.0, spin * std::sqrt(1.0 * g / r)}, mount, id());
        p.go({60.0 * kDegToRad, 0.0, -spin * std::sqrt(0.65 * g / r)}, mount, id());
        p.stop(mount);
    }
    addVerification(p, opt);
    return p.m_pieces;
}

TableCampaign simulateTableCampaign(VirtualSensor &sensor, const TableCampaignOptions &opt,
                                    double startTime, std::uint64_t seed, SampleSeries &samples)
{
    TableCampaign c;
    c.pieces = tableCampaignPlan(opt, startTime);
    c.table.reference = "table_reference.csv";
    c.verification.reference = "verification_reference.csv";
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> jitter(0.0, opt.jitter > 0.0 ? opt.jitter : 1.0);
    const double period = 1.0 / opt.rateHz;
    // Sample k's time, jittered about its nominal time and kept increasing. A sample belongs to
    // the piece its jittered time falls in (not its nominal one): a sample jittered across a
    // window's edge must have its reference in the file of the window it lands in.
    long long k = 0;
    const auto timeOf = [&](long long index) {
        const double nominal = startTime + static_cast<double>(index) * period;
        double t = nominal + (opt.jitter > 0.0 && index > 0 ? jitter(rng) : 0.0);
        if (!samples.empty() && t <= samples.t.back())
            t = samples.t.back() + 1e-9;
        return t;
    };
    double t = timeOf(k);
    for (const TablePiece &piece : c.pieces) {
        const bool verification = piece.window == "verification";
        for (; t < piece.end; t = timeOf(++k)) {
            const double tau = t - piece.begin;
            const Vec3 f = tableSpecificForce({piece.outer.at(tau), piece.inner.at(tau)},
                                              piece.mount, opt.gravity);
            samples.push(t, sensor.raw(f));
            (verification ? c.verificationReference : c.reference).push(t, f);
        }
        if (verification)
            c.verification = {c.verification.reference, piece.begin, piece.end};
        else if (!piece.window.empty())
            c.table.experiments.push_back({piece.window, piece.begin, piece.end});
    }
    return c;
}

TableCampaign addTableCampaign(SimulatedSession &session, const TableCampaignOptions &opt,
                               std::uint64_t seed)
{
    VirtualSensor sensor(session.truth, seed * 6007 + 11);
    const double start = session.samples.empty() ? 0.0 : session.samples.t.back() + 2.0;
    TableCampaign c = simulateTableCampaign(sensor, opt, start, seed * 3571 + 5, session.samples);
    session.info.table = c.table;
    session.info.verification = c.verification;
    return c;
}

bool writeReferenceCsv(const std::string &path, const SampleSeries &reference, std::string &error)
{
    std::string text = "# specific force applied by the table, fixture frame, m/s^2, samples' "
                       "clock\nt,fx,fy,fz\n";
    text.reserve(text.size() + reference.size() * 64);
    for (std::size_t i = 0; i < reference.size(); ++i)
        text += formatSampleLine(reference.t[i], reference.e[i]) + '\n';
    return writeOutputFile(path, text, error);
}

} // namespace accelcal::sim
