#include "core/calib/observations.h"

#include "core/model/motion.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace accelcal {

namespace {

/// Rows (xᵀ ⊗ I₃): three equations Θ·x = ..., one per output axis.
void putRegressor(Eigen::MatrixXd &X, Eigen::Index row0, const Regressor &x)
{
    for (int j = 0; j < 10; ++j)
        for (int r = 0; r < 3; ++r)
            X(row0 + r, 3 * j + r) = x[j];
}

/// Accumulates the integrals over motion samples with times t and regressors phi, and the
/// Richardson estimate of the trapezoid's error from raw outputs raw (minus the rest mean).
template <typename TimeAt, typename PhiAt, typename RawAt>
void integrate(TrialObservation &o, std::size_t n, TimeAt t, PhiAt phi, RawAt raw)
{
    if (n < 2)
        return;
    const double tEnd = t(n - 1);
    // Trapezoid weights on every other sample (the last one always kept): twice the step, about
    // four times the trapezoid's error. Zero on the samples skipped.
    std::vector<double> coarse(n, 0.0);
    if (n >= 5) {
        std::size_t prev = 0;
        for (std::size_t k = 0;;) {
            const std::size_t after = k + 2 < n ? k + 2 : n - 1;
            coarse[k] =
                0.5 * ((k > 0 ? t(k) - t(prev) : 0.0) + (k + 1 < n ? t(after) - t(k) : 0.0));
            if (k == n - 1)
                break;
            prev = k;
            k = after;
        }
    }
    Vec3 diffV = Vec3::Zero(), diffD = Vec3::Zero();
    for (std::size_t k = 0; k < n; ++k) {
        const double left = k > 0 ? t(k) - t(k - 1) : 0.0;
        const double right = k + 1 < n ? t(k + 1) - t(k) : 0.0;
        const double wV = 0.5 * (left + right); // trapezoid weight
        const double wD = (tEnd - t(k)) * wV;   // ∫(t₁ − s)·x(s) ds
        const Regressor d = phi(k) - o.phiBar;
        o.V.noalias() += wV * d;
        o.D.noalias() += wD * d;
        o.WV += wV;
        o.WD += wD;
        o.sumWV2 += wV * wV;
        o.sumWD2 += wD * wD;
        o.sumWVWD += wV * wD;
        if (n >= 5) {
            const double dV = (wV - coarse[k]) / 3.0, dD = (tEnd - t(k)) * dV;
            const Vec3 dr = raw(k) - o.restMeanRaw;
            diffV += dV * dr;
            diffD += dD * dr;
            o.quadratureNoiseV += dV * dV;
            o.quadratureNoiseD += dD * dD;
        }
    }
    o.quadratureV = diffV;
    o.quadratureD = diffD;
}

/// The trapezoid's error as a covariance (m², or (m/s)²): q·qᵀ less what the sensor noise alone
/// puts into q (σ² of q along its own direction), kept only when positive.
Mat3 quadratureCovariance(const Vec3 &q, const Mat3 &noise, double noiseWeight2)
{
    const double q2 = q.squaredNorm();
    if (!(q2 > 0.0))
        return Mat3::Zero();
    const Vec3 u = q / std::sqrt(q2);
    const double excess = q2 - noiseWeight2 * u.dot(noise * u);
    return excess > 0.0 ? Mat3(excess * u * u.transpose()) : Mat3::Zero();
}

} // namespace

TrialObservation observeTrial(const SampleSeries &samples, const Segmentation &seg,
                              const Trial &trial, const Normalization &norm)
{
    TrialObservation o;
    o.slide = trial.kind == TrialKind::Slide;
    o.R = trial.placement.R;
    o.distanceM = trial.distanceMm * 1e-3;
    Vec3 rawSum = Vec3::Zero();
    for (const Span &s : {seg.restBefore, seg.restAfter})
        for (std::size_t i = s.begin; i < s.end; ++i) {
            o.phiBar.noalias() += norm.phi(samples.e[i]);
            rawSum += samples.e[i];
            o.restCount += 1.0;
        }
    o.phiBar /= o.restCount;
    o.restMeanRaw = rawSum / o.restCount;
    o.restSigmaRaw = seg.restSigma;
    if (o.slide) {
        const std::size_t b = seg.motion.begin;
        integrate(
            o, seg.motion.size(), [&](std::size_t k) { return samples.t[b + k]; },
            [&](std::size_t k) { return norm.phi(samples.e[b + k]); },
            [&](std::size_t k) { return samples.e[b + k]; });
    }
    return o;
}

RowBlock buildRows(const TrialObservation &o, const RowNoise &nm)
{
    const Eigen::Index m = o.slide ? 9 : 3;
    RowBlock rb;
    rb.X.setZero(m, 30);
    rb.y.setZero(m);
    rb.C.setZero(m, m);
    rb.G.setZero(m, 3);
    const Vec3 ug = o.R.transpose() * Vec3(0.0, 0.0, nm.gravity); // gravity reaction, fixture
    putRegressor(rb.X, 0, o.phiBar);
    const double sp2 = nm.placementSigmaRad * nm.placementSigmaRad;
    // A tilt θ of the fixture (θ² = δ_a² + δ_b², the two axes across gravity) leaves g·cos θ
    // along gravity: E = g·(1 − σ_p²), Var = g²·σ_p⁴ (docs/physics.md, "Placement error"). At
    // 0.8° that is 2 mg, as large as an MPU-6050 rest mean's noise, and one-sided.
    rb.y.segment<3>(0) = ug * (1.0 - sp2);

    const Vec3 sig = o.restSigmaRaw.cwiseMax(nm.rawSigmaFloor);
    const Mat3 sn = nm.jacobian * sig.cwiseProduct(sig).asDiagonal() * nm.jacobian.transpose();
    const Mat3 cMean = sn / o.restCount; // covariance of the rest-mean noise
    const Mat3 Ps = skew(ug);
    const Vec3 fl = o.restMeanFloorRaw;
    const Mat3 cFloor = nm.jacobian * fl.cwiseProduct(fl).asDiagonal() * nm.jacobian.transpose();
    rb.G.topRows(3) = Ps;
    rb.C.block<3, 3>(0, 0) = cMean + cFloor + sp2 * Ps * Ps.transpose() +
                             sp2 * sp2 * ug * ug.transpose() +
                             nm.staticModelSigma * nm.staticModelSigma * Mat3::Identity();
    // The magnitude basis (docs/physics.md, "Placement error"): the first static row becomes
    // ŵᵀ·f = g along the measured direction ŵ, the other two stay the components across the
    // nominal gravity direction. The magnitude does not turn with δ, so that row carries no
    // placement error at all; in the nominal frame its along-gravity row carried the tilt's
    // cos-shortening, whose size grows with the same |δ| that tilts that row's regressor, a
    // dependence no covariance can state (the σ of the frame came out 1.7× optimistic).
    const bool magnitude = nm.measuredDirection.squaredNorm() > 0.0;
    Mat3 B = Mat3::Identity(); // static rows → magnitude basis
    Eigen::Matrix<double, 2, 3> across;
    if (magnitude) {
        const Vec3 up = ug.normalized();
        const Vec3 q1 = up.unitOrthogonal(), q2 = up.cross(q1);
        across.row(0) = q1.transpose();
        across.row(1) = q2.transpose();
        B.row(0) = nm.measuredDirection.normalized().transpose();
        B.bottomRows<2>() = across;
        rb.X.topRows(3) = B * rb.X.topRows(3);
        rb.y.segment<3>(0) = Vec3(nm.gravity, 0.0, 0.0);
        const Mat3 cNoise =
            cMean + cFloor + nm.staticModelSigma * nm.staticModelSigma * Mat3::Identity();
        rb.C.block<3, 3>(0, 0) = B * cNoise * B.transpose();
        rb.C.block<2, 2>(1, 1) += sp2 * ug.squaredNorm() * Eigen::Matrix2d::Identity();
        rb.G.row(0).setZero();
        rb.G.middleRows(1, 2) = across * Ps;
    }
    if (o.slide) {
        const Vec3 uL = o.R.transpose() * Vec3(o.distanceM, 0.0, 0.0);
        const Vec3 aL = o.R.transpose() * Vec3::UnitX();
        const Mat3 Pd = skew(uL);
        putRegressor(rb.X, 3, o.V);
        putRegressor(rb.X, 6, o.D);
        rb.y.segment<3>(6) = uL;
        rb.G.middleRows(6, 3) = Pd;
        // e_s = n̄ + P_s δ;  e_V = m_V − τ n̄;  e_D = m_D − W_D n̄ + P_D δ − c·a_L
        // The trapezoid's own error (Richardson estimate, in m/s and m): one draw, used as its
        // expected square, shared by the velocity and displacement rows.
        const Mat3 qV = quadratureCovariance(nm.jacobian * o.quadratureV, sn, o.quadratureNoiseV);
        const Mat3 qD = quadratureCovariance(nm.jacobian * o.quadratureD, sn, o.quadratureNoiseD);
        rb.C.block<3, 3>(3, 3) = sn * o.sumWV2 + o.WV * o.WV * cMean + qV;
        rb.C.block<3, 3>(6, 6) = sn * o.sumWD2 + o.WD * o.WD * cMean + sp2 * Pd * Pd.transpose() +
                                 nm.caliperSigmaM * nm.caliperSigmaM * aL * aL.transpose() + qD;
        rb.C.block<3, 3>(0, 3) = -o.WV * B * cMean;
        rb.C.block<3, 3>(0, 6) = -o.WD * B * cMean;
        if (magnitude)
            rb.C.block<2, 3>(1, 6) += across * (sp2 * Ps * Pd.transpose());
        else
            rb.C.block<3, 3>(0, 6) += sp2 * Ps * Pd.transpose();
        rb.C.block<3, 3>(3, 6) = sn * o.sumWVWD + o.WV * o.WD * cMean;
        rb.C.block<3, 3>(3, 0) = rb.C.block<3, 3>(0, 3).transpose();
        rb.C.block<3, 3>(6, 0) = rb.C.block<3, 3>(0, 6).transpose();
        rb.C.block<3, 3>(6, 3) = rb.C.block<3, 3>(3, 6).transpose();
    }
    return rb;
}

TrialObservation syntheticObservation(const Mat3 &R, bool slide, double distanceMm,
                                      double durationS, double rateHz, double sigmaG,
                                      double gravity)
{
    TrialObservation o;
    o.slide = slide;
    o.R = R;
    o.distanceM = distanceMm * 1e-3;
    const Vec3 u0 = R.transpose() * Vec3(0.0, 0.0, 1.0);
    o.phiBar = regressor(u0);
    o.restCount = 3.0 * rateHz;
    o.restMeanRaw = u0;
    o.restSigmaRaw = Vec3::Constant(sigmaG);
    if (slide) {
        std::mt19937_64 rng(1);
        const double pad = 0.3;
        const SlideProfile prof(o.distanceM, durationS, pad, 0.0, rng);
        const std::size_t n = static_cast<std::size_t>((durationS + 2 * pad) * rateHz) + 1;
        // The noise-free output at sample k, in g (this observation's raw unit).
        const auto rawAt = [&](std::size_t k) {
            const double a = prof.accel(static_cast<double>(k) / rateHz);
            return Vec3(R.transpose() * Vec3(a / gravity, 0.0, 1.0));
        };
        integrate(
            o, n, [&](std::size_t k) { return static_cast<double>(k) / rateHz; },
            [&](std::size_t k) { return regressor(rawAt(k)); }, rawAt);
    }
    return o;
}

} // namespace accelcal
