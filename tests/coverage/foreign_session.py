#!/usr/bin/env python3
"""An independent ("second route") session generator for AccelCal's coverage benchmark.

Written from the physical description of a rail calibration only (docs/formats.md for the file
formats, docs/physics.md §2 for what a session is): none of it is taken from AccelCal's own
simulator, so that hidden assumptions shared between that simulator and the estimator show up
as a coverage failure here.

Physics, in short (docs/accuracy.md has the full description):

* Rail frame: x along the rail (the caliper's direction), z up, y = z × x. The sensor measures
  the specific force in the fixture frame, f = R(t)ᵀ·(a_rail(t) + g·ẑ), R fixture → rail.
* Placement error: R_true = R_nominal · exp([δ]×), δ a small rotation vector in FIXTURE
  coordinates (the error multiplies on the right, always). One δ per mount, shared by every
  slide of that mount.
* Carriage wobble (during a slide only): R(t) = exp([w(t)]×) · R_true, w(t) a tilt (roll, pitch)
  in RAIL coordinates, on the left. No lever arm: the tilting adds no translational acceleration.
* Slide: trapezoidal velocity with cycloidal (raised-cosine acceleration) corners, random ramp
  lengths, random duration, hence random peak speed; always in +x.
* Handling between mounts: a smooth random lift-and-turn from the old pose to the new one, a
  few seconds, up to ~1 g of extra acceleration and tens of degrees of extra rotation.
* Sensor: e = s·(M·f/g + q∘(f/g)² + o) + n, rounded to integer counts and clipped at the range.
  s the nominal counts per g, M = I + diag(sensitivity error) + cross-axis terms, o the zero-g
  offset (g), q a per-axis square term within the datasheet nonlinearity, n white noise.

Usage:
    foreign_session.py OUTDIR [--seed N] [--sensor mpu6050] [--range-g 4] [--plan slides52]
        [--placement axisangle] [--placement-deg 0.1732] [--wobble-deg 0.03]
        [--slides-per-mount 2] [--caliper-mm 0.02] [--rate HZ] [--mount-ids|--no-mount-ids]
"""

import argparse
import json
import math
import os
import sys

import numpy as np

G_STD = 9.80665
DEG = math.pi / 180.0

# ----------------------------------------------------------------------------------------------
# Datasheet figures (each from the part's own datasheet, cited per entry).
# counts: raw counts per g by range (g); fs: the full scale in g by range; noise_g: 1σ per
# sample at `rate` Hz, per axis, in g; offset_g: zero-g offset tolerance per axis (g);
# sens: sensitivity tolerance (fraction); cross: cross-axis sensitivity (fraction);
# nonlin: nonlinearity, fraction of full scale (best-fit straight line).
# ----------------------------------------------------------------------------------------------
PARTS = {
    # InvenSense MPU-6000/MPU-6050 Product Specification rev. 3.4, §6.2 "Accelerometer
    # Specifications": AFS_SEL 0..3 = ±2/4/8/16 g with 16384/8192/4096/2048 LSB/g; initial
    # calibration tolerance ±3 %; cross-axis sensitivity ±2 %; nonlinearity 0.5 % (best fit
    # straight line); zero-g initial calibration tolerance ±50 mg X/Y, ±80 mg Z; total RMS noise
    # 4 mg-rms at DLPFCFG = 2 (≈ 100 Hz), power spectral density 400 µg/√Hz.
    "mpu6050": dict(counts={2: 16384.0, 4: 8192.0, 8: 4096.0, 16: 2048.0},
                    fs={2: 2.0, 4: 4.0, 8: 8.0, 16: 16.0},
                    rate=100.0, noise_g=(0.004, 0.004, 0.004),
                    offset_g=(0.050, 0.050, 0.080), sens=0.03, cross=0.02, nonlin=0.005),
    # Analog Devices ADXL345 data sheet rev. E, Table 1: full resolution keeps 3.9 mg/LSB
    # (256 LSB/g typ., 230..282 LSB/g, i.e. about ±10 %) at every range ±2/4/8/16 g; 0 g output
    # ±150 mg X/Y, ±250 mg Z; cross-axis sensitivity ±1 %; nonlinearity ±0.5 % of full scale;
    # noise at 100 Hz output data rate 0.75 LSB rms X/Y and 1.1 LSB rms Z.
    "adxl345": dict(counts={2: 256.0, 4: 256.0, 8: 256.0, 16: 256.0},
                    fs={2: 2.0, 4: 4.0, 8: 8.0, 16: 16.0},
                    rate=100.0, noise_g=(0.75 / 256.0, 0.75 / 256.0, 1.1 / 256.0),
                    offset_g=(0.150, 0.150, 0.250), sens=0.10, cross=0.01, nonlin=0.005),
    # Analog Devices ADXL354/ADXL355 data sheet rev. B, Table 1 (ADXL355): ranges ±2.048/4.096/
    # 8.192 g at 256000/128000/64000 LSB/g (20 bit); noise density 25 µg/√Hz; 0 g offset ±25 mg;
    # cross-axis sensitivity ±1 %; nonlinearity ±0.1 % of full scale. The data sheet states no
    # sensitivity limit: ±1 % is our assumption. Noise at 100 Hz ODR: the digital low-pass sits
    # at ODR/4 = 25 Hz, so σ = 25 µg/√Hz·√(π/2·25 Hz) ≈ 0.157 mg.
    "adxl355": dict(counts={2: 256000.0, 4: 128000.0, 8: 64000.0},
                    fs={2: 2.048, 4: 4.096, 8: 8.192},
                    rate=100.0, noise_g=(25e-6 * math.sqrt(math.pi / 2 * 25.0),) * 3,
                    offset_g=(0.025, 0.025, 0.025), sens=0.01, cross=0.01, nonlin=0.001),
    # ST LIS3DH data sheet DocID17530 rev. 2, Table 4, high-resolution mode: 1/2/4/12 mg/digit at
    # ±2/4/8/16 g; zero-g level offset accuracy ±40 mg; noise density 220 µg/√Hz (σ at 100 Hz
    # ODR, bandwidth ODR/2: 220 µg·√(π/2·50) ≈ 1.95 mg). Sensitivity, cross-axis and
    # nonlinearity limits are not given: ±2 %, ±1 % and 0.5 % of full scale are our assumptions.
    "lis3dh": dict(counts={2: 1000.0, 4: 500.0, 8: 250.0, 16: 1000.0 / 12.0},
                   fs={2: 2.0, 4: 4.0, 8: 8.0, 16: 16.0},
                   rate=100.0, noise_g=(220e-6 * math.sqrt(math.pi / 2 * 50.0),) * 3,
                   offset_g=(0.040, 0.040, 0.040), sens=0.02, cross=0.01, nonlin=0.005),
}

PLANS = ("slides24", "slides36", "slides52", "static6", "static9", "static12", "faces",
         "recommended")
PLACEMENTS = ("gauss", "axisangle", "uniform", "rocking", "machined")

AXES = {"+x": (0, 1.0), "-x": (0, -1.0), "+y": (1, 1.0), "-y": (1, -1.0), "+z": (2, 1.0),
        "-z": (2, -1.0)}
FACES = ("+x", "-x", "+y", "-y", "+z", "-z")


def axis_vec(name):
    i, s = AXES[name]
    v = np.zeros(3)
    v[i] = s
    return v


def headings(up):
    """The four fixture axes that can point along the rail when `up` points up."""
    i = AXES[up][0]
    return [a for a in FACES if AXES[a][0] != i]


def r_up_along(up, along):
    """Fixture → rail rotation with fixture axis `up` along rail +z and `along` along rail +x.
    Its rows are the fixture coordinates of the rail axes x, y = z × x, z."""
    u, a = axis_vec(up), axis_vec(along)
    return np.vstack([a, np.cross(u, a), u])


def skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def expm_so3(w):
    """Rotation matrix of the rotation vector w (Rodrigues)."""
    w = np.asarray(w, dtype=float)
    th = float(np.linalg.norm(w))
    K = skew(w)
    if th < 1e-12:
        return np.eye(3) + K + 0.5 * K @ K
    return np.eye(3) + math.sin(th) / th * K + (1.0 - math.cos(th)) / th ** 2 * K @ K


def expm_so3_many(W):
    """Rotation matrices (n×3×3) of n rotation vectors (n×3)."""
    W = np.asarray(W, dtype=float)
    th = np.linalg.norm(W, axis=1)
    K = np.zeros((len(W), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -W[:, 2], W[:, 1], -W[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = W[:, 2], -W[:, 1], W[:, 0]
    small = th < 1e-9
    ths = np.where(small, 1.0, th)
    a = np.where(small, 1.0, np.sin(ths) / ths)
    b = np.where(small, 0.5, (1.0 - np.cos(ths)) / ths ** 2)
    return np.eye(3)[None] + a[:, None, None] * K + b[:, None, None] * (K @ K)


def logm_so3(R):
    c = max(-1.0, min(1.0, (np.trace(R) - 1.0) / 2.0))
    th = math.acos(c)
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if th < 1e-9:
        return 0.5 * v
    if math.pi - th < 1e-6:  # half turn: axis from the symmetric part
        B = (R + np.eye(3)) / 2.0
        k = int(np.argmax(np.diag(B)))
        ax = B[:, k] / math.sqrt(B[k, k])
        return th * ax
    return th / (2.0 * math.sin(th)) * v


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def r_from_up_heading(up_vec, along_hint):
    """Fixture → rail rotation taking fixture vector `up_vec` to rail +z, with the projection of
    `along_hint` (fixture coordinates) onto the horizontal plane along rail +x."""
    u = unit(up_vec)
    a = np.asarray(along_hint, dtype=float)
    a = unit(a - a.dot(u) * u)
    return np.vstack([a, np.cross(u, a), u])


# ----------------------------------------------------------------------------------------------
# The sensor
# ----------------------------------------------------------------------------------------------

class Sensor:
    """e = s·(M·f/g + q∘(f/g)² + o) + noise, rounded and clipped."""

    def __init__(self, part, range_g, rate, rng, ideal=False, linear=False):
        p = PARTS[part]
        if range_g not in p["counts"]:
            raise SystemExit("foreign_session: %s has no ±%g g range (it has %s)" % (
                part, range_g, ", ".join("±%g" % r for r in sorted(p["counts"]))))
        self.part, self.range_g, self.rate, self.ideal = part, range_g, rate, ideal
        self.scale = p["counts"][range_g]
        self.full_scale_g = p["fs"][range_g]
        # Sensitivity and offsets uniform within the datasheet tolerance (we read the limits as
        # bounds, not as a multiple of a σ); cross-axis: every off-diagonal uniform in ±tol.
        sens = rng.uniform(-p["sens"], p["sens"], 3)
        cross = rng.uniform(-p["cross"], p["cross"], (3, 3))
        np.fill_diagonal(cross, 0.0)
        self.M = np.diag(1.0 + sens) + cross
        self.o_g = rng.uniform(-1.0, 1.0, 3) * np.asarray(p["offset_g"])
        # Square term: the best straight line through q·x² over ±F leaves 2qF²/3 at its worst;
        # a nonlinearity N of the full scale F allows qmax = 1.5·N/F (g per g²).
        qmax = 1.5 * p["nonlin"] / self.full_scale_g
        self.q = rng.uniform(-qmax, qmax, 3)
        # White noise: density constant, bandwidth ∝ ODR above the datasheet's rate.
        self.noise_counts = (np.asarray(p["noise_g"]) * self.scale *
                             math.sqrt(max(1.0, rate / p["rate"])))
        if ideal or linear:
            self.q = np.zeros(3)
        if ideal:
            self.noise_counts = np.zeros(3)

    def raw_true(self, f_mps2, g):
        """Noise-free, unquantised raw output (counts) for specific forces f (n×3, m/s²)."""
        x = np.atleast_2d(f_mps2) / g
        return self.scale * (x @ self.M.T + self.q * x ** 2 + self.o_g)

    def raw_measured(self, f_mps2, g, rng):
        e = self.raw_true(f_mps2, g)
        if self.ideal:
            return e
        e = e + rng.standard_normal(e.shape) * self.noise_counts
        lim = self.full_scale_g * self.scale
        return np.clip(np.rint(e), -lim, lim - 1.0)

    def truth(self, g):
        return {
            "schema": "foreign-truth", "version": 1,
            "model": "e = counts_per_g*(M@(f/g) + q*(f/g)**2 + o_g) (+ white noise, rounded to "
                     "integer counts, clipped at the range); f: specific force, fixture frame, "
                     "m/s^2; e: raw counts",
            "part": self.part, "range_g": self.range_g, "full_scale_g": self.full_scale_g,
            "counts_per_g": self.scale, "gravity_mps2": g, "rate_hz": self.rate,
            "M": self.M.tolist(), "q": self.q.tolist(), "o_g": self.o_g.tolist(),
            "noise_counts": self.noise_counts.tolist(), "quantised": not self.ideal,
            "ideal": self.ideal,
        }


def raw_from_truth(truth, f_mps2):
    """The true noise-free raw output (counts) for forces f (n×3, m/s², fixture frame)."""
    x = np.atleast_2d(np.asarray(f_mps2, dtype=float)) / truth["gravity_mps2"]
    M, q, o = (np.asarray(truth[k]) for k in ("M", "q", "o_g"))
    return truth["counts_per_g"] * (x @ M.T + q * x ** 2 + o)


# ----------------------------------------------------------------------------------------------
# Placement errors (δ in fixture coordinates; R_true = R_nominal·exp([δ]×))
# ----------------------------------------------------------------------------------------------

class PlacementModel:
    def __init__(self, kind, deg, rng, machined_gauss_deg=0.02, face_rng=None):
        self.kind, self.x, self.rng = kind, deg * DEG, rng
        self.gauss_small = machined_gauss_deg * DEG
        self.face_error = {}
        if kind == "machined":
            # One fixed tilt per fixture face: the face resting on the carriage is off by the
            # angle X about a random axis lying in that face (per session).
            for face in FACES:
                n = axis_vec(face)
                v = (face_rng or rng).standard_normal(3)
                v = unit(v - v.dot(n) * n)
                self.face_error[face] = self.x * v

    def draw(self, R_nom):
        rng, x = self.rng, self.x
        if self.kind == "gauss":  # N(0, X) per fixture axis
            return rng.standard_normal(3) * x
        if self.kind == "axisangle":  # uniform axis, angle N(0, X·√3): E[δ_i²] = 3X²/3 = X²
            return unit(rng.standard_normal(3)) * rng.standard_normal() * x * math.sqrt(3.0)
        if self.kind == "uniform":  # U(−X√3, X√3) per axis: σ = X
            return rng.uniform(-1.0, 1.0, 3) * x * math.sqrt(3.0)
        if self.kind == "rocking":
            # Rocks between two stops ±X about a horizontal rail axis of random azimuth, chosen
            # per mount, and settles on one of them: |δ| = X, no yaw.
            az = rng.uniform(0.0, 2.0 * math.pi)
            d_rail = rng.choice((-1.0, 1.0)) * x * np.array([math.cos(az), math.sin(az), 0.0])
            return R_nom.T @ d_rail
        if self.kind == "machined":
            # The face resting on the carriage: the fixture axis pointing to rail −z. A tilted
            # (wedge) pose rests on no face of this list: it gets the small error only.
            down = -R_nom[2]
            d = rng.standard_normal(3) * self.gauss_small
            for face in FACES:
                if np.allclose(down, axis_vec(face), atol=1e-6):
                    d = d + self.face_error[face]
            return d
        raise ValueError(self.kind)


# ----------------------------------------------------------------------------------------------
# Motion segments: each returns the specific force in the fixture frame at times t (local, s)
# ----------------------------------------------------------------------------------------------

def rest_force(R, g, n):
    return np.tile(R.T @ np.array([0.0, 0.0, g]), (n, 1))


class Slide:
    """Trapezoidal velocity with cycloidal corners: a raised-cosine acceleration pulse of length
    Tr1, a cruise, a raised-cosine deceleration pulse of length Tr2. L = V·(T − (Tr1 + Tr2)/2)."""

    def __init__(self, L, T, r1, r2, wobble_rad, rng):
        self.L, self.T = L, T
        self.Tr1, self.Tr2 = r1 * T, r2 * T
        self.V = L / (T - 0.5 * (self.Tr1 + self.Tr2))
        self.wob = wobble_rad
        self.wn = rng.uniform(1.0, 4.0, 2)
        self.wphi = rng.uniform(0.0, 2.0 * math.pi, 2)
        self.wamp = rng.uniform(0.5, 1.0, 2)

    def accel(self, s):
        a = np.zeros_like(s)
        m1 = (s >= 0) & (s < self.Tr1)
        a[m1] = self.V / self.Tr1 * (1.0 - np.cos(2.0 * math.pi * s[m1] / self.Tr1))
        s2 = s - (self.T - self.Tr2)
        m2 = (s2 >= 0) & (s2 <= self.Tr2) & (s <= self.T)
        a[m2] = -self.V / self.Tr2 * (1.0 - np.cos(2.0 * math.pi * s2[m2] / self.Tr2))
        return a

    def peak_accel(self):
        return 2.0 * self.V / min(self.Tr1, self.Tr2)

    def force(self, s, R_true, g):
        a = self.accel(s)
        spec = np.zeros((len(s), 3))
        spec[:, 0] = a
        spec[:, 2] = g
        if self.wob > 0.0:
            tau = np.clip(s / self.T, 0.0, 1.0)
            env = np.sin(math.pi * tau) ** 2
            w = np.zeros((len(s), 3))
            for k in range(2):
                w[:, k] = self.wob * self.wamp[k] * env * np.sin(
                    2.0 * math.pi * self.wn[k] * tau + self.wphi[k])
            Rt = expm_so3_many(w) @ R_true  # wobble on the rail side
            return np.einsum("nji,nj->ni", Rt, spec)
        return spec @ R_true  # rows: R_trueᵀ·spec


class Handling:
    """Pick up, turn, put down: smooth from R_from to R_to in Th seconds, with random extra
    rotation and a random lift/drift; acceleration and extra rotation vanish at both ends."""

    def __init__(self, R_from, R_to, Th, rng):
        self.R_from, self.Th = R_from, Th
        self.rel = logm_so3(R_from.T @ R_to)
        self.h = rng.uniform(0.04, 0.12, (3, 3)) * rng.choice((-1.0, 1.0), (3, 3))
        self.hk = np.array([0.0, 1.0, 2.0])
        self.hphi = rng.uniform(0.0, 2.0 * math.pi, (3, 3))
        self.wamp = rng.uniform(10.0, 40.0, 3) * DEG
        self.wk = rng.uniform(0.5, 2.0, 3)
        self.wphi = rng.uniform(0.0, 2.0 * math.pi, 3)

    def pos(self, s):
        tau = np.clip(s / self.Th, 0.0, 1.0)
        env = np.sin(math.pi * tau) ** 4
        p = np.zeros((len(s), 3))
        for j in range(3):
            for k in range(3):
                p[:, j] += self.h[j, k] * env * np.cos(2.0 * math.pi * self.hk[k] * tau +
                                                       self.hphi[j, k])
        return p

    def force(self, s, g):
        d = 1e-3
        a = (self.pos(s + d) - 2.0 * self.pos(s) + self.pos(s - d)) / d ** 2
        tau = np.clip(s / self.Th, 0.0, 1.0)
        prog = tau - np.sin(2.0 * math.pi * tau) / (2.0 * math.pi)
        env = np.sin(math.pi * tau) ** 4
        wig = (self.wamp[None] * env[:, None] *
               np.sin(2.0 * math.pi * self.wk[None] * tau[:, None] + self.wphi[None]))
        R = expm_so3_many(wig) @ self.R_from @ expm_so3_many(prog[:, None] * self.rel[None])
        spec = a + np.array([0.0, 0.0, g])
        return np.einsum("nji,nj->ni", R, spec)


# ----------------------------------------------------------------------------------------------
# Plans
# ----------------------------------------------------------------------------------------------

def face_heading_sequence(n, rng):
    """n (up, along) pairs, balanced: every block of six holds each face up once, and each face
    cycles through its four headings in a random order."""
    order = {f: list(rng.permutation(headings(f))) for f in FACES}
    count = {f: 0 for f in FACES}
    out = []
    while len(out) < n:
        for f in rng.permutation(FACES):
            a = order[f][count[f] % 4]
            count[f] += 1
            out.append((str(f), str(a)))
    return out[:n]


# Placements `accelcal plan --plan faces|recommended` prints (accelcal 0.1.0, 21 Dec 2026),
# transcribed from its output, not its code. "faces": six static poses (up, along). "recommended":
# 24 face slides (every face up, every heading), 24 slides on a 45° wedge and 36 static wedge
# poses, the wedge poses as R_fixture_to_rail with entries 0, ±1, ±0.7071 coded row by row as
# 0 + - p m (p = +0.7071, m = −0.7071; exact ±√½ after re-orthonormalisation).
_FACES_PLAN = [("+z", "+x"), ("-z", "+x"), ("+x", "+y"), ("-x", "+y"), ("+y", "+z"),
               ("-y", "+z")]
_RECOMMENDED_FACE_SLIDES = [
    ("+x", "+y"), ("+x", "-y"), ("+x", "+z"), ("+x", "-z"), ("-x", "+y"), ("-x", "-y"),
    ("-x", "+z"), ("-x", "-z"), ("+y", "+x"), ("+y", "-x"), ("+y", "+z"), ("+y", "-z"),
    ("-y", "+x"), ("-y", "-x"), ("-y", "+z"), ("-y", "-z"), ("+z", "+x"), ("+z", "-x"),
    ("+z", "+y"), ("+z", "-y"), ("-z", "+x"), ("-z", "-x"), ("-z", "+y"), ("-z", "-y")]
_RECOMMENDED_WEDGE_SLIDES = (
    "+000pm0pp 0+0m0mm0p +000mp0mm 0+0p0pp0m 0+0m0pp0p 00+mm0pm0 0+0p0mm0m 00+pp0mp0 "
    "00+pm0pp0 +000mm0pm 00+mp0mm0 +000pp0mp +000pp0mp 0+0m0pp0p +000mm0pm 0+0p0mm0m "
    "0+0p0pp0m 00+pm0pp0 0+0m0mm0p 00+mp0mm0 00+pp0mp0 +000pm0pp 00+mm0pm0 +000mp0mm").split()
_RECOMMENDED_WEDGE_STATICS = (
    "p0p0+0m0p 0pp-000mp p0m0-0m0m 0pm+000mm pp000+pm0 p0p0-0p0m mp000-mm0 m0p0+0m0m "
    "0pp+000pm pp000-mp0 0mp-000mm pm000+mm0 p0m0+0p0p 0pm-000pp p0p0-0p0m 0pp+000pm "
    "mp000+pp0 m0p0-0p0p pp000-mp0 p0p0+0m0p 0mp+000pp pm000-pp0 0pp-000mp pp000+pm0 "
    "+000pm0pp 0+0m0mm0p +000mp0mm 0+0p0pp0m 0+0m0pp0p 00+mm0pm0 0+0p0mm0m 00+pp0mp0 "
    "00+pm0pp0 +000mm0pm 00+mp0mm0 +000pp0mp").split()


def _decode(code):
    v = {"0": 0.0, "+": 1.0, "-": -1.0, "p": 0.7071, "m": -0.7071}
    R = np.array([v[c] for c in code]).reshape(3, 3)
    U, _, Vt = np.linalg.svd(R)
    return U @ Vt


def accelcal_plan_placements(name):
    """[(kind, placement)], placement ("ua", up, along) or ("R", 3×3 fixture → rail)."""
    if name == "faces":
        return [("static", ("ua", u, a)) for u, a in _FACES_PLAN]
    if name == "recommended":
        return ([("slide", ("ua", u, a)) for u, a in _RECOMMENDED_FACE_SLIDES] +
                [("slide", ("R", _decode(c))) for c in _RECOMMENDED_WEDGE_SLIDES] +
                [("static", ("R", _decode(c))) for c in _RECOMMENDED_WEDGE_STATICS])
    raise ValueError(name)


def static_poses(n):
    """Fixture → rail rotations of n static poses: the six faces up, then tilted poses with the
    up direction between two (n = 9: three) or between three axes (n = 12: six more)."""
    poses = [r_up_along(u, headings(u)[0]) for u in FACES]
    if n >= 9:
        for up in ([1, 1, 0], [0, 1, 1], [1, 0, 1]):
            poses.append(r_from_up_heading(up, np.cross(up, [1, -1, 1])))
    if n >= 12:
        for up in ([-1, -1, 0], [0, -1, -1], [-1, 0, -1]):
            poses.append(r_from_up_heading(up, np.cross(up, [1, -1, 1])))
    return poses[:n]


# ----------------------------------------------------------------------------------------------
# Session
# ----------------------------------------------------------------------------------------------

def fmt_mat(R):
    return [[float(v) for v in row] for row in R]


def generate(outdir, seed=1, sensor="mpu6050", range_g=4, placement="axisangle",
             placement_deg=0.3 / math.sqrt(3.0), wobble_deg=0.03, slides_per_mount=2,
             plan="slides52", caliper_mm=0.02, rate=None, mount_ids=True, ideal=False,
             gravity=G_STD, machined_gauss_deg=0.02, linear_truth=False):
    """Writes OUTDIR/session.json, samples.csv, truth.json; returns the truth dict."""
    if plan not in PLANS:
        raise SystemExit("foreign_session: unknown plan %r" % plan)
    if placement not in PLACEMENTS:
        raise SystemExit("foreign_session: unknown placement %r" % placement)
    if slides_per_mount not in (1, 2, 4):
        raise SystemExit("foreign_session: --slides-per-mount must be 1, 2 or 4")
    if not 0.0 <= wobble_deg <= 0.1:
        raise SystemExit("foreign_session: --wobble-deg must be within 0..0.1")
    p = PARTS[sensor]
    rate = float(rate or p["rate"])
    # Independent streams: changing the plan or the placement model leaves the sensor's draw.
    ss = np.random.SeedSequence([20261221, int(seed)])
    r_sensor, r_place, r_kin, r_noise, r_cal, r_face = (
        np.random.Generator(np.random.PCG64(s)) for s in ss.spawn(6))
    if ideal:
        placement_deg, wobble_deg, caliper_mm = 0.0, 0.0, 0.0
    sen = Sensor(sensor, range_g, rate, r_sensor, ideal=ideal, linear=linear_truth)
    pm = PlacementModel(placement, placement_deg, r_place, machined_gauss_deg, r_face)
    wob = wobble_deg * DEG

    # The mounts: (nominal R, json placement, [trial kinds]) in order.
    mounts = []
    if plan.startswith("slides"):
        n = int(plan[len("slides"):])
        nm = n // slides_per_mount
        for up, al in face_heading_sequence(nm, r_place):
            mounts.append((r_up_along(up, al), {"up": up, "along": al},
                           ["slide"] * slides_per_mount))
    elif plan.startswith("static"):
        for R in static_poses(int(plan[len("static"):])):
            mounts.append((R, {"R_fixture_to_rail": fmt_mat(R)}, ["static"]))
    else:
        for kind, pl in accelcal_plan_placements(plan):
            if pl[0] == "ua":
                R, js = r_up_along(pl[1], pl[2]), {"up": pl[1], "along": pl[2]}
            else:
                R, js = pl[1], {"R_fixture_to_rail": fmt_mat(pl[1])}
            mounts.append((R, js, ["slide"] * slides_per_mount if kind == "slide"
                           else ["static"]))

    dt = 1.0 / rate
    chunks = []  # arrays of specific force, in sample order
    t_now = 0.0  # time of the next sample's segment boundary (s)
    n_done = 0   # samples written so far

    def emit(duration, fn):
        """Samples in [t_now, t_now + duration): fn(local times) → forces."""
        nonlocal t_now, n_done
        t_end = t_now + duration
        n_end = int(math.ceil(t_end * rate - 1e-9))
        idx = np.arange(n_done, n_end)
        if len(idx):
            chunks.append(fn(idx * dt - t_now))
        start = t_now
        t_now, n_done = t_end, n_end
        return start, t_end

    trials, truth_mounts = [], []
    # Start at rest in a random orientation.
    R_prev = expm_so3(unit(r_kin.standard_normal(3)) * r_kin.uniform(0.0, math.pi))
    emit(1.0, lambda s, R=R_prev: rest_force(R, gravity, len(s)))
    n_slide = 0
    for mi, (R_nom, js, kinds) in enumerate(mounts):
        mid = "m%02d" % (mi + 1)
        delta = pm.draw(R_nom)
        R_true = R_nom @ expm_so3(delta)
        h = Handling(R_prev, R_true, r_kin.uniform(3.0, 6.0), r_kin)
        emit(h.Th, lambda s, h=h: h.force(s, gravity))
        R_prev = R_true
        rest = lambda s, R=R_true: rest_force(R, gravity, len(s))
        tm = {"id": mid, "R_nominal": fmt_mat(R_nom), "R_true": fmt_mat(R_true),
              "delta_fixture_deg": (np.asarray(delta) / DEG).tolist(), "trials": []}
        if kinds[0] == "static":
            b, e = emit(r_kin.uniform(3.0, 5.0), rest)
            tid = "p%02d" % (mi + 1)
            trials.append({"id": tid, "kind": "static", "placement": js,
                           "t_begin": round(b + 0.1, 6), "t_end": round(e - 0.1, 6),
                           **({"mount": mid} if mount_ids else {})})
            tm["trials"].append(tid)
        else:
            rests = [emit(r_kin.uniform(2.0, 4.0), rest)]
            slides = []
            for j in range(len(kinds)):
                long_ = (j % 2 == 1) if len(kinds) > 1 else (mi % 2 == 1)
                L = (r_kin.uniform(0.200, 0.290) if long_ else r_kin.uniform(0.080, 0.140))
                T = r_kin.uniform(1.8, 3.5) if long_ else r_kin.uniform(1.2, 2.6)
                sl = Slide(L, T, r_kin.uniform(0.2, 0.45), r_kin.uniform(0.2, 0.45), wob, r_kin)
                emit(sl.T, lambda s, sl=sl: sl.force(s, R_true, gravity))
                rests.append(emit(r_kin.uniform(2.0, 4.0), rest))
                slides.append(sl)
            for j, sl in enumerate(slides):
                n_slide += 1
                b = rests[j][0] + 0.1 if j == 0 else 0.5 * (rests[j][0] + rests[j][1])
                e = rests[j + 1][1] - 0.1 if j == len(slides) - 1 else \
                    0.5 * (rests[j + 1][0] + rests[j + 1][1])
                dist = sl.L * 1000.0 + (r_cal.standard_normal() * caliper_mm
                                        if caliper_mm > 0 else 0.0)
                tid = "s%02d" % n_slide
                trials.append({"id": tid, "kind": "slide", "placement": js,
                               "t_begin": round(b, 6), "t_end": round(e, 6),
                               "distance_mm": round(dist, 6),
                               **({"mount": mid} if mount_ids else {})})
                tm["trials"].append(tid)
                tm.setdefault("slides", []).append(
                    {"id": tid, "L_m": sl.L, "T_s": sl.T, "peak_accel_mps2": sl.peak_accel(),
                     "distance_mm_written": round(dist, 6)})
        truth_mounts.append(tm)
    # A last handling away, so the last window ends in a rest that is followed by motion.
    R_end = expm_so3(unit(r_kin.standard_normal(3)) * 1.0) @ R_prev
    h = Handling(R_prev, R_end, 3.0, r_kin)
    emit(h.Th, lambda s, h=h: h.force(s, gravity))
    emit(1.0, lambda s, R=R_end: rest_force(R, gravity, len(s)))

    F = np.vstack(chunks)
    E = sen.raw_measured(F, gravity, r_noise)
    t = np.arange(len(F)) * dt

    os.makedirs(outdir, exist_ok=True)
    with open(os.path.join(outdir, "samples.csv"), "w") as fh:
        fh.write("# foreign_session.py seed=%d sensor=%s range=±%gg plan=%s\n" %
                 (seed, sensor, range_g, plan))
        fh.write("t,ex,ey,ez\n")
        if ideal:
            rows = ("%.9f,%r,%r,%r\n" % (ti, float(a), float(b_), float(c))
                    for ti, (a, b_, c) in zip(t, E))
        else:
            Ei = E.astype(np.int64)
            rows = ("%.6f,%d,%d,%d\n" % (ti, a, b_, c) for ti, (a, b_, c) in zip(t, Ei))
        fh.writelines(rows)
    session = {
        "format": "accelcal-session", "version": 1,
        "sensor": {"id": "%s-foreign-%d" % (sensor.upper(), seed), "units": "counts",
                   "nominal_scale": sen.scale, "part": sensor},
        "environment": {"gravity_mps2": gravity, "temperature_c": 23.0},
        "samples": "samples.csv",
        "trials": trials,
    }
    with open(os.path.join(outdir, "session.json"), "w") as fh:
        json.dump(session, fh, indent=1)
    truth = sen.truth(gravity)
    truth.update({
        "seed": seed, "plan": plan, "placement": placement, "placement_deg_per_axis":
        placement_deg, "wobble_deg": wobble_deg, "slides_per_mount": slides_per_mount,
        "caliper_mm": caliper_mm, "placement_error": "R_true = R_nominal @ expm(skew(delta)), "
        "delta in fixture coordinates", "mounts": truth_mounts,
        "machined_face_error_deg": {f: (v / DEG).tolist() for f, v in pm.face_error.items()},
    })
    with open(os.path.join(outdir, "truth.json"), "w") as fh:
        json.dump(truth, fh, indent=1)
    return truth


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--sensor", choices=sorted(PARTS), default="mpu6050")
    ap.add_argument("--range-g", type=int, default=4)
    ap.add_argument("--placement", choices=PLACEMENTS, default="axisangle")
    ap.add_argument("--placement-deg", type=float, default=0.3 / math.sqrt(3.0),
                    help="per-axis σ of the placement error, degrees (rocking: the stop angle; "
                         "machined: the per-face error)")
    ap.add_argument("--machined-gauss-deg", type=float, default=0.02,
                    help="machined: the small Gaussian error on top, per axis (degrees)")
    ap.add_argument("--wobble-deg", type=float, default=0.03)
    ap.add_argument("--slides-per-mount", type=int, choices=(1, 2, 4), default=2)
    ap.add_argument("--plan", choices=PLANS, default="slides52")
    ap.add_argument("--caliper-mm", type=float, default=0.02)
    ap.add_argument("--rate", type=float, default=None)
    ap.add_argument("--gravity", type=float, default=G_STD)
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--mount-ids", dest="mount_ids", action="store_true")
    g.add_argument("--no-mount-ids", dest="mount_ids", action="store_false")
    ap.set_defaults(mount_ids=DEFAULT_MOUNT_IDS)
    ap.add_argument("--linear-truth", action="store_true",
                    help="the true sensor has no square term (a diagnostic, not a datasheet part)")
    ap.add_argument("--ideal", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    generate(a.outdir, seed=a.seed, sensor=a.sensor, range_g=a.range_g, placement=a.placement,
             placement_deg=a.placement_deg, wobble_deg=a.wobble_deg,
             slides_per_mount=a.slides_per_mount, plan=a.plan, caliper_mm=a.caliper_mm,
             rate=a.rate, mount_ids=a.mount_ids, ideal=a.ideal, gravity=a.gravity,
             machined_gauss_deg=a.machined_gauss_deg, linear_truth=a.linear_truth)
    return 0


# Whether trials carry "mount" ids by default (see docs/accuracy.md: the reader of the binary
# the benchmark ran on decides).
DEFAULT_MOUNT_IDS = True

if __name__ == "__main__":
    sys.exit(main())
