#!/usr/bin/env python3
"""An independent ("second route") generator of table experiments for AccelCal's MLP benchmark.

Written from the physical description of a two-axis rate/tilt table (docs/physics.md §3) and the
file formats (docs/formats.md: session manifest `table` and `verification`, reference CSV
`t,fx,fy,fz`), sharing no code and no parameter choice with AccelCal's own table simulator
(core/sim, core/table): its own sensor model, noise, table geometry, kinematics (by numerical
differentiation of the sensor's position, not by the ω×(ω×r) + α×r formula), experiment plans and
verification motion. The slide part of the session (what `fit` turns into the 30-parameter
calibration a residual MLP sits on) comes from the other second-route generator,
foreign_session.py, driven by this file's sensor, so that one session holds one part's truth.

Physics, in short (docs/accuracy.md, "Table experiments from a second route", has more):

* World: z up, gravity −g·ẑ. Outer (tilt) axis: nominally the world y axis, horizontal and
  fixed. Inner (rate) axis: nominally the platter normal, perpendicular to the outer axis.
  The sensor sits on the platter at the lever arm r (platter frame, from the axes'
  intersection), its fixture frame turned by R_PF against the platter.
      R_WP(t) = Rot(a_o, θo(t))·Rot(a_i, θi(t)),   p(t) = R_WP(t)·r
      f(t) = (R_WP(t)·R_PF)ᵀ·(p̈(t) + g·ẑ)                   (specific force, fixture frame)
  with p̈ by a central second difference (step 1e-4 s; error < 1e-7 m/s²).
* The table is not perfect: the true outer axis a_o is off level by a few arc seconds, the
  true inner axis a_i is off perpendicular by a few arc seconds, and the true lever arm differs
  from the nominal by a few hundredths of a millimetre. The reference CSV holds what the table's
  controller computes from its encoders with the NOMINAL geometry; the truth uses the actual
  one. The difference (a few tenths of a mg) is a table error no held-out pair can reveal.
* Angle profiles: quintic Hermite transitions (angle, rate and acceleration continuous) between
  experiments; holds at fixed angles; constant inner rates. The verification run: outer axis a
  rounded triangle wave, inner axis a rate that swings ±30 % about its mean.
* Sensor (a forward, datasheet-style model): u = M·(f/g) (M = I + sensitivity error + cross
  axis), and per axis
      e_k = s·(u_k + q_k·u_k² + c_k·u_k³ + p_k·u_k·|u_k| + o_k) + white + flicker,
  rounded to integer counts and clipped at the range. The nonlinearity (square, cubic and
  u·|u|, a shape no polynomial model holds) shares the datasheet's best-fit-straight-line budget
  N·F over ±F; flicker noise has a 1/f spectrum (a bias instability B, IEEE Std 952-1997 annex
  C) on top of the white noise.

Usage:
    foreign_table.py OUTDIR [--seed N] [--part mpu6050|adxl345|lis3dh] [--plan grid24|rates24|
        random30] [--slide-plan slides36] [--flicker-scale 1] [--nonlinearity-share 1]
Writes OUTDIR/session.json, samples.csv, table_reference.csv, verification_reference.csv and
truth.json (the sensor's and the table's truth, and the verification run's true forces are
recomputed from it by `true_verification()`).
"""

import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import foreign_session as fsg  # noqa: E402  (the slide part only)

G_LOCAL = 9.80235  # a laboratory's local gravity, not the standard 9.80665
DEG = math.pi / 180.0
ARCSEC = DEG / 3600.0

# ----------------------------------------------------------------------------------------------
# Parts. Figures from each datasheet (section cited per entry); what a datasheet does not state
# is marked as our assumption. Every part at the range and output data rate named here.
#   lsb_per_g: nominal sensitivity; fs_g: full scale of the range; odr: output data rate (Hz);
#   white_g: 1σ white noise per sample at that rate and filter, per axis (g);
#   offset_g: zero-g offset limit per axis (g); sens: sensitivity tolerance (fraction);
#   cross: cross-axis sensitivity limit (fraction); nonlin: nonlinearity, fraction of full
#   scale (best fit straight line); flicker_g: bias instability B (g), our assumption for every
#   part (none of the three datasheets states one).
# ----------------------------------------------------------------------------------------------
PARTS = {
    # InvenSense MPU-6000/MPU-6050 Product Specification rev. 3.4, §6.2 "Accelerometer
    # Specifications": AFS_SEL = 0, ±2 g, 16384 LSB/g; initial calibration tolerance ±3 %;
    # cross-axis sensitivity ±2 %; nonlinearity 0.5 % (best fit straight line); zero-g initial
    # calibration tolerance ±50 mg X/Y, ±80 mg Z; noise power spectral density 400 µg/√Hz.
    # We sample at 200 Hz with the digital low-pass at 44 Hz (register 26, DLPF_CFG = 3, §4.6 of
    # the Register Map rev. 4.2): σ = 400 µg/√Hz·√(π/2·44 Hz) = 3.33 mg.
    "mpu6050": dict(lsb_per_g=16384.0, fs_g=2.0, range_g=2, odr=200.0,
                    white_g=(400e-6 * math.sqrt(math.pi / 2 * 44.0),) * 3,
                    offset_g=(0.050, 0.050, 0.080), sens=0.03, cross=0.02, nonlin=0.005,
                    flicker_g=80e-6),
    # Analog Devices ADXL345 data sheet rev. E, Table 1 (specifications): full resolution,
    # 3.9 mg/LSB (256 LSB/g typ., 230 to 282 LSB/g) at every range, here ±4 g; 0 g output
    # ±150 mg X/Y, ±250 mg Z; cross-axis sensitivity ±1 %; nonlinearity ±0.5 % of full scale;
    # noise at 100 Hz output data rate 0.75 LSB rms X/Y and 1.1 LSB rms Z (quantisation is a
    # large part of it: a count is 3.9 mg).
    "adxl345": dict(lsb_per_g=256.0, fs_g=4.0, range_g=4, odr=100.0,
                    white_g=(0.75 / 256.0, 0.75 / 256.0, 1.1 / 256.0),
                    offset_g=(0.150, 0.150, 0.250), sens=(282.0 - 230.0) / 2.0 / 256.0,
                    cross=0.01, nonlin=0.005, flicker_g=200e-6),
    # ST LIS3DH data sheet DocID17530 rev. 2, Table 4 "Mechanical characteristics":
    # high-resolution mode, ±2 g, 1 mg/digit (1000 LSB/g in 12-bit digits); zero-g level offset
    # accuracy ±40 mg; noise density 220 µg/√Hz. At 50 Hz ODR the bandwidth is ODR/2:
    # σ = 220 µg/√Hz·√(π/2·25 Hz) = 1.38 mg. Sensitivity tolerance, cross-axis and nonlinearity
    # are not in Table 4: ±4 %, ±1.5 % and 0.5 % of full scale are our assumptions.
    "lis3dh": dict(lsb_per_g=1000.0, fs_g=2.0, range_g=2, odr=50.0,
                   white_g=(220e-6 * math.sqrt(math.pi / 2 * 25.0),) * 3,
                   offset_g=(0.040, 0.040, 0.040), sens=0.04, cross=0.015, nonlin=0.005,
                   flicker_g=150e-6),
}
PLANS = ("grid24", "rates24", "random30")

# Deviation of each shape from its best (minimax) straight line over ±F, per unit coefficient:
# u² → F²/2 (the line is the constant F²/2); u³ → F³/4 (the Chebyshev line 3F²/4·u);
# u·|u| → (3 − 2√2)·F² (the line (2√2 − 2)·F·u equioscillates at u = ±(√2 − 1)·F and ±F).
SHAPE_DEV = {"square": lambda F: F * F / 2.0, "cubic": lambda F: F ** 3 / 4.0,
             "absq": lambda F: (3.0 - 2.0 * math.sqrt(2.0)) * F * F}


def flicker(n, rate, B, rng):
    """n samples (per axis) of 1/f noise with bias instability B (same unit as B): one-sided
    PSD S(f) = h/f with the Allan floor 0.664·B = √(2·ln2·h) (IEEE Std 952-1997, annex C),
    made by shaping white noise in the frequency domain; no DC (the offset is the offset)."""
    if n < 4 or B <= 0.0:
        return np.zeros((n, 3))
    h = (0.664 * B) ** 2 / (2.0 * math.log(2.0))
    f = np.fft.rfftfreq(n, 1.0 / rate)
    scale = np.zeros_like(f)
    scale[1:] = np.sqrt(h * rate / (2.0 * f[1:]))
    out = np.empty((n, 3))
    for k in range(3):
        X = np.fft.rfft(rng.standard_normal(n)) * scale
        out[:, k] = np.fft.irfft(X, n)
    return out


class Part:
    """e = s·(u + q·u² + c·u³ + p·u·|u| + o) + white + flicker, u = M·f/g; rounded, clipped."""

    def __init__(self, name, rng, nonlinearity_share=1.0, flicker_scale=1.0, ideal=False):
        d = PARTS[name]
        self.part, self.d, self.ideal = name, d, ideal
        self.scale = d["lsb_per_g"]
        self.full_scale_g = d["fs_g"]
        self.range_g = d["range_g"]
        self.rate = d["odr"]
        # Sensitivity: a triangular draw inside the tolerance (most parts near nominal); cross
        # axis: each off-diagonal a normal of σ = tolerance/2.5, clipped to the tolerance.
        sens = d["sens"] * (rng.uniform(-0.5, 0.5, 3) + rng.uniform(-0.5, 0.5, 3))
        cross = np.clip(rng.normal(0.0, d["cross"] / 2.5, (3, 3)), -d["cross"], d["cross"])
        np.fill_diagonal(cross, 0.0)
        self.M = np.eye(3) + np.diag(sens) + cross
        self.o_g = np.asarray(d["offset_g"]) * rng.uniform(-0.8, 0.8, 3)
        # The nonlinearity: per axis a share ∈ [0.4, 1] of the budget N·F, split at random
        # between the three shapes, each with a random sign.
        F = self.full_scale_g
        self.coef = {}
        budget = nonlinearity_share * d["nonlin"] * F * rng.uniform(0.4, 1.0, 3)
        w = rng.dirichlet([1.0, 1.0, 1.0], 3)  # 3 axes × 3 shapes
        for j, shape in enumerate(("square", "cubic", "absq")):
            self.coef[shape] = (budget * w[:, j] / SHAPE_DEV[shape](F) *
                                rng.choice([-1.0, 1.0], 3))
        self.white_counts = np.asarray(d["white_g"]) * self.scale
        self.flicker_counts = flicker_scale * d["flicker_g"] * self.scale
        if ideal:
            self.white_counts = np.zeros(3)
            self.flicker_counts = 0.0

    def raw_true(self, f_mps2, g):
        """Noise-free, unquantised counts for specific forces f (n×3, m/s², fixture frame)."""
        u = np.atleast_2d(np.asarray(f_mps2, dtype=float)) / g @ self.M.T
        c = self.coef
        return self.scale * (u + c["square"] * u ** 2 + c["cubic"] * u ** 3 +
                             c["absq"] * u * np.abs(u) + self.o_g)

    def raw_measured(self, f_mps2, g, rng):
        e = self.raw_true(f_mps2, g)
        if self.ideal:
            return e
        e = (e + rng.standard_normal(e.shape) * self.white_counts +
             flicker(len(e), self.rate, self.flicker_counts, rng))
        lim = self.full_scale_g * self.scale
        return np.clip(np.rint(e), -lim, lim - 1.0)

    def truth(self, g):
        return {
            "schema": "foreign-table-truth", "version": 1,
            "model": "u = M@(f/g); e = counts_per_g*(u + square*u**2 + cubic*u**3 + "
                     "absq*u*|u| + o_g) + white + flicker, rounded, clipped",
            "part": self.part, "range_g": self.range_g, "full_scale_g": self.full_scale_g,
            "counts_per_g": self.scale, "gravity_mps2": g, "rate_hz": self.rate,
            "M": self.M.tolist(), "o_g": self.o_g.tolist(),
            "square": self.coef["square"].tolist(), "cubic": self.coef["cubic"].tolist(),
            "absq": self.coef["absq"].tolist(), "white_counts": self.white_counts.tolist(),
            "flicker_B_counts": float(self.flicker_counts), "ideal": self.ideal,
        }


def raw_from_truth(truth, f_mps2):
    """The true noise-free raw output (counts) for forces f (n×3, m/s², fixture frame)."""
    u = np.atleast_2d(np.asarray(f_mps2, dtype=float)) / truth["gravity_mps2"] @ \
        np.asarray(truth["M"]).T
    sq, cu, ab = (np.asarray(truth[k]) for k in ("square", "cubic", "absq"))
    return truth["counts_per_g"] * (u + sq * u ** 2 + cu * u ** 3 + ab * u * np.abs(u) +
                                    np.asarray(truth["o_g"]))


# ----------------------------------------------------------------------------------------------
# The table
# ----------------------------------------------------------------------------------------------

def rot_many(axis, angles):
    """Rodrigues: rotations by `angles` (n) about the unit `axis` → n×3×3."""
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    K = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    return np.eye(3)[None] + s * K[None] + (1.0 - c) * (K @ K)[None]


def random_rotation(rng):
    q = rng.standard_normal(4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


class Geometry:
    """Outer axis a_o (world), inner axis a_i (outer-gimbal frame at θo = 0 ≡ world), lever arm
    r (platter frame, m), fixture-to-platter rotation R_PF."""

    def __init__(self, a_o, a_i, r, R_PF):
        self.a_o, self.a_i = np.asarray(a_o, float), np.asarray(a_i, float)
        self.r, self.R_PF = np.asarray(r, float), np.asarray(R_PF, float)

    def specific_force(self, th_o, th_i, g, h=1e-4):
        """f (n×3, fixture frame) for angle functions th_o(t), th_i(t) at times given as the
        callables' argument; p̈ by central differences of p = R_WP·r."""
        def pos_and_R(dt):
            Ro, Ri = rot_many(self.a_o, th_o(dt)), rot_many(self.a_i, th_i(dt))
            R = Ro @ Ri
            return R @ self.r, R
        pm, _ = pos_and_R(-h)
        p0, R0 = pos_and_R(0.0)
        pp, _ = pos_and_R(h)
        acc = (pp - 2.0 * p0 + pm) / (h * h)
        acc[:, 2] += g  # a − g_W, g_W = −g·ẑ
        RWF = R0 @ self.R_PF
        return np.einsum("nji,nj->ni", RWF, acc)


def quintic(p0, v0, a0, p1, v1, a1, T):
    """Coefficients of the quintic in τ ∈ [0, T] with the given angle, rate, acceleration."""
    A = np.array([[T ** 3, T ** 4, T ** 5], [3 * T ** 2, 4 * T ** 3, 5 * T ** 4],
                  [6 * T, 12 * T ** 2, 20 * T ** 3]])
    rhs = np.array([p1 - (p0 + v0 * T + 0.5 * a0 * T * T), v1 - (v0 + a0 * T), a1 - a0])
    c3, c4, c5 = np.linalg.solve(A, rhs)
    return np.array([p0, v0, 0.5 * a0, c3, c4, c5])


class Profile:
    """A table axis's angle as a sequence of pieces: ("poly", t0, T, coef) or ("fn", t0, T, f)
    with f(τ) → angle. Evaluated vectorised."""

    def __init__(self):
        self.pieces = []

    def add_poly(self, t0, T, coef):
        self.pieces.append(("poly", t0, T, np.asarray(coef)))

    def add_fn(self, t0, T, f):
        self.pieces.append(("fn", t0, T, f))

    def __call__(self, t):
        t = np.asarray(t, dtype=float)
        out = np.full(t.shape, np.nan)
        for kind, t0, T, c in self.pieces:
            m = (t >= t0 - 1e-3) & (t <= t0 + T + 1e-3)
            tau = t[m] - t0
            out[m] = (np.polyval(c[::-1], tau) if kind == "poly" else c(tau))
        if np.isnan(out).any():
            raise RuntimeError("foreign_table: a time outside the profile")
        return out


def derivs(f, tau, h=1e-4):
    return (f(tau), (f(tau + h) - f(tau - h)) / (2 * h),
            (f(tau + h) - 2 * f(tau) + f(tau - h)) / (h * h))


def plan_experiments(plan, rng, g, radius):
    """The mounts (R_PF nominal) and per mount the experiments (θo deg, θi0 deg, ω_i rad/s)."""
    exps = []
    if plan == "grid24":
        # Four mounts, each with the fixture axes at the cube's body diagonal to the platter
        # normal (every axis 54.7° from it), turned by 0/90/180/270° about it; per mount four
        # holds on a tilt grid and two rates.
        base = np.linalg.qr(np.array([[1.0, 1.0, 1.0], [1.0, -1.0, 0.0], [1.0, 1.0, -2.0]]).T)[0]
        base = base[:, [1, 2, 0]]  # its third column (the diagonal) along the platter normal
        if np.linalg.det(base) < 0:
            base[:, 0] *= -1
        mounts = [rot_many([0, 0, 1], np.array([k * math.pi / 2]))[0] @ base.T
                  for k in range(4)]
        for m in range(4):
            for th_o, th_i in ((-110.0, 20.0), (-35.0, 200.0), (35.0, 110.0), (110.0, 290.0)):
                exps.append((m, th_o + 7.0 * m, th_i + 15.0 * m, 0.0))
            for th_o, kappa in ((0.0, 0.55), (80.0, 0.3)):
                exps.append((m, th_o, 0.0, math.sqrt(kappa * g / radius)))
    elif plan == "rates24":
        # Three mounts at random orientations; per mount two holds and six rates (tilts 0, 45,
        # 90°, centripetal 0.2 … 0.6 g, both senses).
        mounts = [random_rotation(rng) for _ in range(3)]
        for m in range(3):
            exps.append((m, 0.0, 0.0, 0.0))
            exps.append((m, 180.0, 90.0, 0.0))
            for th_o, kappa, sense in ((0.0, 0.6, 1), (45.0, 0.45, -1), (45.0, 0.2, 1),
                                       (90.0, 0.5, 1), (90.0, 0.3, -1), (135.0, 0.4, 1)):
                exps.append((m, th_o, 0.0, sense * math.sqrt(kappa * g / radius)))
    elif plan == "random30":
        # Five random mounts; per mount three holds at random angles and three rates at random
        # tilts with centripetal 0.15 … 0.6 g.
        mounts = [random_rotation(rng) for _ in range(5)]
        for m in range(5):
            for _ in range(3):
                exps.append((m, rng.uniform(-170, 170), rng.uniform(0, 360), 0.0))
            for _ in range(3):
                exps.append((m, rng.uniform(-120, 120), 0.0,
                             rng.choice([-1, 1]) * math.sqrt(rng.uniform(0.15, 0.6) * g /
                                                             radius)))
    else:
        raise SystemExit("foreign_table: unknown plan %r (have %s)" % (plan, ", ".join(PLANS)))
    return mounts, exps


def build_table(part, plan, rng, g, t_start):
    """The table part: returns (t, f_true, f_ref, experiments, verification window, truth)."""
    rate = part.rate
    radius = rng.uniform(0.12, 0.22)
    # Table imperfections (our assumption, of the order of a precision rate table's axis
    # orthogonality and level: arc seconds): outer axis level error, inner axis
    # non-perpendicularity, lever arm error per component.
    a_o_true = rot_many([1, 0, 0], np.array([rng.normal(0, 4.0) * ARCSEC]))[0] @ \
        rot_many([0, 0, 1], np.array([rng.normal(0, 4.0) * ARCSEC]))[0] @ np.array([0, 1.0, 0])
    a_i_true = rot_many([1, 0, 0], np.array([rng.normal(0, 8.0) * ARCSEC]))[0] @ \
        rot_many([0, 1, 0], np.array([rng.normal(0, 8.0) * ARCSEC]))[0] @ np.array([0, 0, 1.0])
    mounts, exps = plan_experiments(plan, rng, g, radius)
    # The verification mount: random orientation, a radius of its own.
    R_ver = random_rotation(rng)
    r_ver = rng.uniform(0.10, 0.18)
    dt = 1.0 / rate
    pieces = []  # (mount index or "ver", t0, T, Profile-o, Profile-i)
    windows, t_now = [], t_start
    T_tr, T_hold, T_rate = 2.5, 4.0, 5.0
    mount_blocks = []  # (geometry key, sample times) per mount
    for m in range(len(mounts)):
        po, pi = Profile(), Profile()
        # Each mount starts at rest at angles 0 (the sensor has just been screwed on).
        state = (0.0, 0.0, 0.0, 0.0)  # θo, θi, ω_i, (ω_o = 0 always between experiments)
        t0 = t_now
        po.add_poly(t_now, 1.0, [0.0])
        pi.add_poly(t_now, 1.0, [0.0])
        t_now += 1.0
        for (mi, th_o, th_i, w) in exps:
            if mi != m:
                continue
            tho, thi = th_o * DEG, th_i * DEG
            # Transition: quintic to (θo, θi, ω) with zero accelerations; the inner angle target
            # is the nearest turn of θi to the extrapolated path.
            o0, i0, w0, _ = state
            target_i = thi + 2 * math.pi * round((i0 + 0.5 * (w0 + w) * T_tr - thi) /
                                                 (2 * math.pi))
            po.add_poly(t_now, T_tr, quintic(o0, 0.0, 0.0, tho, 0.0, 0.0, T_tr))
            pi.add_poly(t_now, T_tr, quintic(i0, w0, 0.0, target_i, w, 0.0, T_tr))
            t_now += T_tr
            T = T_hold if w == 0.0 else T_rate
            po.add_poly(t_now, T, [tho])
            pi.add_poly(t_now, T, [target_i, w])
            windows.append({"id": "ft%02d" % (len(windows) + 1), "t_begin": round(t_now + 0.15, 6),
                            "t_end": round(t_now + T - 0.15, 6), "rate_rad_s": w,
                            "tilt_deg": th_o, "mount": m})
            t_now += T
            state = (tho, target_i + w * T, w, 0.0)
        # Spin down and return to level.
        o0, i0, w0, _ = state
        po.add_poly(t_now, T_tr, quintic(o0, 0.0, 0.0, 0.0, 0.0, 0.0, T_tr))
        pi.add_poly(t_now, T_tr, quintic(i0, w0, 0.0, i0 + 0.5 * w0 * T_tr, 0.0, 0.0, T_tr))
        t_now += T_tr + 0.5
        po.add_poly(t_now - 0.5, 0.5, [0.0])
        pi.add_poly(t_now - 0.5, 0.5, [i0 + 0.5 * w0 * T_tr])
        mount_blocks.append((m, t0, t_now, po, pi))
        t_now += 3.0  # remounting: a gap in the recording
    # Verification: a rounded triangle wave on the outer axis (±A, period P1) and an inner rate
    # that swings ±30 % about ω̄ (period P2), after a quintic run-up from rest; its centripetal
    # force stays under 0.51 g, inside what every plan's rates reach.
    A, P1 = rng.uniform(40.0, 65.0) * DEG, rng.uniform(9.0, 13.0)
    wbar = math.sqrt(rng.uniform(0.15, 0.3) * g / r_ver) * rng.choice([-1.0, 1.0])
    P2 = rng.uniform(5.0, 8.0)
    rho = 0.93

    def ver_o(tau):
        return A * np.arcsin(rho * np.sin(2 * math.pi * tau / P1)) / math.asin(rho)

    def ver_i(tau):
        return wbar * tau + wbar * 0.3 * P2 / (2 * math.pi) * (1.0 - np.cos(2 * math.pi * tau / P2))

    po, pi = Profile(), Profile()
    t0 = t_now
    po.add_poly(t_now, 1.0, [0.0])
    pi.add_poly(t_now, 1.0, [0.0])
    t_now += 1.0
    T_up = 4.0
    tau0 = 0.0
    oo, vo, ao = (float(v) for v in derivs(ver_o, np.array([tau0])))
    oi, vi, ai = (float(v) for v in derivs(ver_i, np.array([tau0])))
    po.add_poly(t_now, T_up, quintic(0.0, 0.0, 0.0, oo, vo, ao, T_up))
    pi.add_poly(t_now, T_up, quintic(0.0, 0.0, 0.0, oi, vi, ai, T_up))
    t_now += T_up
    T_ver = 30.0
    tv = t_now
    po.add_fn(t_now, T_ver, ver_o)
    pi.add_fn(t_now, T_ver, ver_i)
    t_now += T_ver
    oo, vo, ao = (float(v) for v in derivs(ver_o, np.array([T_ver])))
    oi, vi, ai = (float(v) for v in derivs(ver_i, np.array([T_ver])))
    po.add_poly(t_now, T_up, quintic(oo, vo, ao, 0.0, 0.0, 0.0, T_up))
    pi.add_poly(t_now, T_up, quintic(oi, vi, ai, oi + 0.5 * vi * T_up, 0.0, 0.0, T_up))
    t_now += T_up
    ver_window = {"t_begin": round(tv + 0.2, 6), "t_end": round(tv + T_ver - 0.2, 6)}
    mount_blocks.append(("ver", t0, t_now, po, pi))

    # Nominal and true geometry per block; sample on the recording's clock.
    lever_err = rng.normal(0.0, 0.03e-3, (len(mounts) + 1, 3))
    T_list, Ft, Fr, gaps = [], [], [], []
    geo_truth = []
    for bi, (key, ta, tb, po, pi) in enumerate(mount_blocks):
        R_PF = R_ver if key == "ver" else mounts[key]
        rn = radius if key != "ver" else r_ver
        r_nom = np.array([rn, 0.0, 0.0])
        r_true = r_nom + lever_err[bi]
        nom = Geometry([0, 1.0, 0], [0, 0, 1.0], r_nom, R_PF)
        tru = Geometry(a_o_true, a_i_true, r_true, R_PF)
        n0, n1 = int(math.ceil(ta * rate)), int(math.floor((tb - 1e-6) * rate))
        t = np.arange(n0, n1 + 1) * dt
        T_list.append(t)
        Ft.append(tru.specific_force(lambda h, t=t: po(t + h), lambda h, t=t: pi(t + h), g))
        Fr.append(nom.specific_force(lambda h, t=t: po(t + h), lambda h, t=t: pi(t + h), g))
        gaps.append(t[-1])
        geo_truth.append({"block": str(key), "R_PF": R_PF.tolist(), "r_nominal_m": r_nom.tolist(),
                          "r_true_m": r_true.tolist()})
    truth = {"radius_m": radius, "verification_radius_m": r_ver,
             "outer_axis_true": a_o_true.tolist(), "inner_axis_true": a_i_true.tolist(),
             "blocks": geo_truth, "verification": {"A_deg": A / DEG, "P1_s": P1,
                                                    "mean_rate_rad_s": wbar, "P2_s": P2}}
    return T_list, Ft, Fr, gaps, windows, ver_window, truth


def fmt_row(t, v):
    return "%.17g,%.17g,%.17g,%.17g\n" % (t, v[0], v[1], v[2])


def generate(outdir, seed=1, part="mpu6050", plan="grid24", slide_plan="slides36",
             flicker_scale=1.0, nonlinearity_share=1.0, ideal=False):
    """Writes the session (slides from foreign_session.py, then the table experiments and the
    verification run, all with one part) and returns the truth dict, which holds the true and
    the reference forces of the verification window (m/s², fixture frame) and the true forces
    of the table blocks at their sample times (`table_t`, `table_true`)."""
    ss = np.random.SeedSequence([7041, 2027, int(seed)])
    r_part, r_table, r_noise, r_slide = (np.random.Generator(np.random.PCG64(s))
                                         for s in ss.spawn(4))
    p = Part(part, r_part, nonlinearity_share, flicker_scale, ideal)
    g = G_LOCAL
    os.makedirs(outdir, exist_ok=True)
    # The slide part, by the other second-route generator, with this part as its sensor.
    saved = fsg.Sensor
    fsg.Sensor = lambda *a, **k: p
    try:
        fsg.generate(outdir, seed=int(r_slide.integers(1, 2 ** 31)), sensor=part,
                     range_g=p.range_g, plan=slide_plan, rate=p.rate, gravity=g,
                     mount_ids=True)
    finally:
        fsg.Sensor = saved
    with open(os.path.join(outdir, "session.json")) as fh:
        session = json.load(fh)
    with open(os.path.join(outdir, "samples.csv")) as fh:
        lines = fh.readlines()
    t_last = float(lines[-1].split(",")[0])
    T_list, Ft, Fr, gaps, windows, ver_window, ttruth = build_table(
        p, plan, r_table, g, math.ceil(t_last) + 10.0)
    with open(os.path.join(outdir, "samples.csv"), "w") as fh:
        fh.writelines(lines)
        fh.write("# gap after t=%.6f the sensor moved to the table\n" % t_last)
        for bi, (t, F) in enumerate(zip(T_list, Ft)):
            E = p.raw_measured(F, g, r_noise)
            if ideal:
                fh.writelines("%.6f,%r,%r,%r\n" % (ti, *map(float, e)) for ti, e in zip(t, E))
            else:
                Ei = E.astype(np.int64)
                fh.writelines("%.6f,%d,%d,%d\n" % (ti, a, b, c) for ti, (a, b, c) in zip(t, Ei))
            if bi + 1 < len(T_list):
                fh.write("# gap after t=%.6f remounted on the table\n" % t[-1])
    # Reference CSVs: the table's (nominal geometry) forces at the sample times.
    n_tab = len(T_list) - 1
    with open(os.path.join(outdir, "table_reference.csv"), "w") as fh:
        fh.write("# foreign_table.py seed=%d part=%s plan=%s (nominal table geometry)\n"
                 % (seed, part, plan))
        fh.write("t,fx,fy,fz\n")
        for t, F in zip(T_list[:n_tab], Fr[:n_tab]):
            fh.writelines(fmt_row(ti, f) for ti, f in zip(t, F))
    with open(os.path.join(outdir, "verification_reference.csv"), "w") as fh:
        fh.write("t,fx,fy,fz\n")
        fh.writelines(fmt_row(ti, f) for ti, f in zip(T_list[-1], Fr[-1]))
    session["table"] = {"reference": "table_reference.csv",
                        "experiments": [{"id": w["id"], "t_begin": w["t_begin"],
                                         "t_end": w["t_end"]} for w in windows]}
    session["verification"] = {"reference": "verification_reference.csv", **ver_window}
    session["sensor"]["id"] = "%s-foreign-table-%d" % (part.upper(), seed)
    with open(os.path.join(outdir, "session.json"), "w") as fh:
        json.dump(session, fh, indent=1)
    tv = T_list[-1]
    m = (tv >= ver_window["t_begin"] - 1e-9) & (tv <= ver_window["t_end"] + 1e-9)
    truth = p.truth(g)
    truth.update({"seed": seed, "plan": plan, "slide_plan": slide_plan, "table": ttruth,
                  "experiments": windows, "verification_window": ver_window,
                  "flicker_scale": flicker_scale, "nonlinearity_share": nonlinearity_share})
    with open(os.path.join(outdir, "truth.json"), "w") as fh:
        json.dump(truth, fh, indent=1)
    truth["verification_t"] = tv[m]
    truth["verification_true"] = Ft[-1][m]
    truth["verification_reference"] = Fr[-1][m]
    truth["table_t"] = np.concatenate(T_list[:n_tab])
    truth["table_true"] = np.vstack(Ft[:n_tab])
    return truth


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--part", choices=sorted(PARTS), default="mpu6050")
    ap.add_argument("--plan", choices=PLANS, default="grid24")
    ap.add_argument("--slide-plan", default="slides36")
    ap.add_argument("--flicker-scale", type=float, default=1.0)
    ap.add_argument("--nonlinearity-share", type=float, default=1.0)
    ap.add_argument("--ideal", action="store_true", help="no noise, no quantisation")
    a = ap.parse_args(argv)
    tr = generate(a.outdir, a.seed, a.part, a.plan, a.slide_plan, a.flicker_scale,
                  a.nonlinearity_share, a.ideal)
    print("%s: %s, plan %s, %d table experiments, verification %.1f..%.1f s" % (
        a.outdir, a.part, a.plan, len(tr["experiments"]), tr["verification_window"]["t_begin"],
        tr["verification_window"]["t_end"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
