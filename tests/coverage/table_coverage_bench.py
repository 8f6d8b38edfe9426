#!/usr/bin/env python3
"""The MLP's stated uncertainty judged on table experiments from a second route.

For each cell (part × plan) and seed: foreign_table.py writes a session (slides, 24–30 table
experiments, a verification run) of one part whose truth it knows; `accelcal fit` makes the
30-parameter calibration from the slides (the base a residual network sits on, eq. 3.3);
`accelcal train-nn --coefficients` trains and chooses the network (eq. 3.2) and states its U
(k = 2, eq. 3.4); `accelcal verify --json` compares both with the table. Then, against the truth:

* coverage: the share of the verification run's samples whose true error (the network's output
  at the part's noise-free reading of the true specific force, minus that force) is inside the
  stated U, per axis; and z = RMS(true error)/(U/2), per axis: U states 2·RMS, so z > 1 is an
  optimistic U, by that factor;
* the same against the table's reference (what U is made from; the difference is the table's
  own error, which no held-out pair can show);
* the MSE of the chosen network and of the 30-parameter calibration, both against the truth at
  noise-free readings, and their ratio;
* how often no network is written (exit 3) and how often the base fit is refused.

Usage:
    table_coverage_bench.py [--accelcal build/release/bin/accelcal] [--matrix smoke|sweep]
        [--seeds N] [--first-seed S] [--cells a,b] [--jobs 2] [--json OUT] [--check]
"""

import argparse
import concurrent.futures as cf
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import foreign_table as ftg  # noqa: E402

AXES = ("x", "y", "z")
ENV = dict(os.environ, QT_QPA_PLATFORM="offscreen")


def cell(part, plan, **kw):
    c = dict(part=part, plan=plan, flicker_scale=1.0, nonlinearity_share=1.0, kind="auto")
    c.update(kw)
    return c


CELLS = {}
for _part in ("mpu6050", "adxl345", "lis3dh"):
    for _plan in ftg.PLANS:
        CELLS["%s-%s" % (_part, _plan)] = cell(_part, _plan)
# Diagnostics: the MPU-6050 grid without flicker noise, and with a residual network forced.
CELLS["mpu6050-grid24-white"] = cell("mpu6050", "grid24", flicker_scale=0.0)
CELLS["mpu6050-grid24-residual"] = cell("mpu6050", "grid24", kind="residual")

MATRICES = {
    "smoke": (["mpu6050-grid24", "lis3dh-rates24"], 2),
    "sweep": (["%s-%s" % (p, q) for p in ("mpu6050", "adxl345", "lis3dh") for q in ftg.PLANS], 4),
}

# --check (smoke matrix): pooled coverage of the true error by U per axis at least this, and no
# axis of a cell with z above CHECK_Z. The U of eq. 3.4 alone (held-out pairs only) gave 90.0 %
# on x and z = 1.43 on the MPU-6050's x; with eq. 3.5 see docs/accuracy.md.
CHECK_COVERAGE = 0.93
CHECK_Z = 1.3


def regressor(E):
    x, y, z = E[:, 0], E[:, 1], E[:, 2]
    return np.stack([x * y, y * z, z * x], axis=1), E ** 2


def apply_coefficients(c, E):
    """f = T·E + A·E12 + S·E2 + b (docs/formats.md, coefficients), rows of E."""
    T, A, S = (np.asarray(c[k], dtype=float) for k in ("T", "A", "S"))
    e12, e2 = regressor(np.atleast_2d(E))
    return E @ T.T + e12 @ A.T + e2 @ S.T + np.asarray(c["b"], dtype=float)


def apply_mlp(nn, E):
    """The accelcal-mlp network (docs/formats.md, MLP): mapminmax to [−1, 1], tansig hidden
    layers, linear output, mapminmax back; a residual network adds its base's output."""
    nz = nn["normalization"]

    def mm(v, lo, hi):
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        rng = hi - lo
        gain = np.where(rng > 0, 2.0 / np.where(rng > 0, rng, 1.0), 1.0)
        return gain, lo, rng > 0

    gi, li, vi = mm(None, nz["input_min"], nz["input_max"])
    z = (E - li) * gi - np.where(vi, 1.0, 0.0)
    layers = nn["layers"]
    for j, L in enumerate(layers):
        z = z @ np.asarray(L["W"], float).T + np.asarray(L["b"], float)
        if j + 1 < len(layers):
            z = np.tanh(z)
    go, lo, vo = mm(None, nz["output_min"], nz["output_max"])
    y = (z + np.where(vo, 1.0, 0.0)) / go + lo
    if nn.get("kind") == "residual":
        y = y + apply_coefficients(nn["base"], E)
    return y


def run(cmd, store):
    # The fits' exports go to a calibration history of the run's own, not the user's.
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       env=dict(ENV, ACCELCAL_STORE=store))
    return p.returncode, p.stdout, p.stderr


def read_window(path, t0, t1):
    rows = []
    with open(path) as fh:
        for ln in fh:
            if ln[0] in "#t":
                continue
            t = float(ln.split(",", 1)[0])
            if t0 - 1e-9 <= t <= t1 + 1e-9:
                rows.append([float(v) for v in ln.split(",")])
    return np.asarray(rows)


def one(args):
    accelcal, name, opts, seed, keep = args
    d = tempfile.mkdtemp(prefix="ftable_%s_%d_" % (name, seed))
    r = {"cell": name, "seed": seed}
    try:
        t0 = time.time()
        tr = ftg.generate(d, seed=seed, part=opts["part"], plan=opts["plan"],
                          flicker_scale=opts["flicker_scale"],
                          nonlinearity_share=opts["nonlinearity_share"])
        session = os.path.join(d, "session.json")
        coef_p, nn_p = os.path.join(d, "coef.json"), os.path.join(d, "nn.json")
        store = os.path.join(d, "store")
        rc, out, err = run([accelcal, "fit", session, "-o", coef_p], store)
        r["gen_s"] = time.time() - t0
        if rc != 0:
            r.update(status="base refused" if rc == 3 else "error",
                     stderr=err.strip().splitlines()[-1:])
            return r
        cmd = [accelcal, "train-nn", session, "-o", nn_p, "--coefficients", coef_p, "--quiet"]
        if opts["kind"] != "auto":
            cmd += ["--kind", opts["kind"]]
        rc, out, err = run(cmd, store)
        r["train_out"] = out
        if rc == 3:
            r.update(status="refused", stderr=err.strip().splitlines()[-1:])
            return r
        if rc != 0:
            r.update(status="error", stderr=err.strip().splitlines()[-2:])
            return r
        rc, vout, err = run([accelcal, "verify", session, "--coefficients", coef_p, "--nn", nn_p,
                             "--json"], store)
        if rc != 0:
            r.update(status="error", stderr=err.strip().splitlines()[-2:])
            return r
        ver = json.loads(vout)
        with open(coef_p) as fh:
            coef = json.load(fh)
        with open(nn_p) as fh:
            nn = json.load(fh)
        U = np.asarray(nn["uncertainty"]["expanded_mps2"], float)
        Ft, Fr = tr["verification_true"], tr["verification_reference"]
        Enf = ftg.raw_from_truth(tr, Ft)
        y_nn, y_sl = apply_mlp(nn, Enf), apply_coefficients(coef, Enf)
        e_nn, e_sl, e_ref = y_nn - Ft, y_sl - Ft, y_nn - Fr
        # Inside the raw range the network was trained on (its mapminmax input range): beyond
        # it a network extrapolates, and no held-out pair can say how well.
        nz = nn["normalization"]
        inside = np.all((Enf >= np.asarray(nz["input_min"])) &
                        (Enf <= np.asarray(nz["input_max"])), axis=1)
        # Our evaluation of the network against verify's: its MSE on the recorded samples.
        w = tr["verification_window"]
        S = read_window(os.path.join(d, "samples.csv"), w["t_begin"], w["t_end"])
        R = read_window(os.path.join(d, "verification_reference.csv"), w["t_begin"], w["t_end"])
        mse_ours = np.mean((apply_mlp(nn, S[:, 1:4]) - R[:, 1:4]) ** 2, axis=0)
        mse_verify = np.asarray(ver["comparisons"]["mlp_vs_reference"]["mse"], float)
        r.update({
            "status": "written", "kind": nn.get("kind"), "U": U.tolist(),
            "recommended": ver.get("recommended"),
            "coverage": np.mean(np.abs(e_nn) <= U, axis=0).tolist(),
            "coverage_ref": np.mean(np.abs(e_ref) <= U, axis=0).tolist(),
            "inside": float(np.mean(inside)),
            "coverage_inside": (np.mean(np.abs(e_nn[inside]) <= U, axis=0).tolist()
                                if inside.any() else None),
            "z": (np.sqrt(np.mean(e_nn ** 2, axis=0)) / (U / 2)).tolist(),
            "z_ref": (np.sqrt(np.mean(e_ref ** 2, axis=0)) / (U / 2)).tolist(),
            "mse_nn": np.mean(e_nn ** 2, axis=0).tolist(),
            "mse_slide": np.mean(e_sl ** 2, axis=0).tolist(),
            "stated_mse": nn["uncertainty"]["mse_mps2_2"],
            "stated_mse_sigma": nn["uncertainty"]["mse_sigma_mps2_2"],
            "verify_mse_nn": mse_verify.tolist(),
            "verify_mse_slide": ver["comparisons"]["slide_vs_reference"]["mse"],
            "eval_rel": float(np.max(np.abs(mse_ours - mse_verify) / mse_verify)),
        })
        r.update(table_truth(tr, d, nn))
        return r
    except Exception as e:  # count it, go on
        r.update(status="error", stderr=["%s: %s" % (type(e).__name__, e)])
        return r
    finally:
        r["seconds"] = time.time() - t0
        if keep:
            r["dir"] = d
        else:
            shutil.rmtree(d, ignore_errors=True)


def table_truth(tr, d, nn):
    """Diagnostic: the network's true error on the table experiments' cells (0.5 m/s² cells of
    the reference, as eq. 3.1 averages them), at the cells' noise-free mean readings."""
    with open(os.path.join(d, "table_reference.csv")) as fh:
        R = np.loadtxt((ln for ln in fh if ln[0] not in "#t"), delimiter=",")
    keep = np.zeros(len(R), bool)
    for w in tr["experiments"]:
        keep |= (R[:, 0] >= w["t_begin"] - 1e-9) & (R[:, 0] <= w["t_end"] + 1e-9)
    R = R[keep]
    i = np.searchsorted(tr["table_t"], R[:, 0] - 1e-9)
    if not np.allclose(tr["table_t"][i], R[:, 0], rtol=0, atol=1e-9):
        raise RuntimeError("the table reference's times are not the generator's")
    Ft = tr["table_true"][i]
    key = np.floor(R[:, 1:4] / 0.5).astype(np.int64)
    _, inv = np.unique(key, axis=0, return_inverse=True)
    inv = inv.ravel()
    n = np.bincount(inv)
    Enf = ftg.raw_from_truth(tr, Ft)
    xm = np.stack([np.bincount(inv, Enf[:, k]) / n for k in range(3)], axis=1)
    fm = np.stack([np.bincount(inv, Ft[:, k]) / n for k in range(3)], axis=1)
    rm = np.stack([np.bincount(inv, R[:, 1 + k]) / n for k in range(3)], axis=1)
    y = apply_mlp(nn, xm)
    return {"table_cells": int(len(n)),
            "table_rms_true": np.sqrt(np.mean((y - fm) ** 2, axis=0)).tolist(),
            "table_rms_ref": np.sqrt(np.mean((y - rm) ** 2, axis=0)).tolist()}


def summarise(name, rs):
    ok = [r for r in rs if r["status"] == "written"]
    s = {"cell": name, "n": len(rs), "written": len(ok),
         "refused": sum(r["status"] == "refused" for r in rs),
         "base_refused": sum(r["status"] == "base refused" for r in rs),
         "errors": sum(r["status"] == "error" for r in rs)}
    if ok:
        s["coverage"] = np.mean([r["coverage"] for r in ok], axis=0).tolist()
        s["coverage_ref"] = np.mean([r["coverage_ref"] for r in ok], axis=0).tolist()
        s["z"] = np.sqrt(np.mean(np.square([r["z"] for r in ok]), axis=0)).tolist()
        s["z_max"] = np.max([r["z"] for r in ok], axis=0).tolist()
        s["mse_ratio"] = (np.sum([r["mse_nn"] for r in ok], axis=0) /
                          np.sum([r["mse_slide"] for r in ok], axis=0)).tolist()
        s["U_mg"] = (1000.0 / 9.80665 * np.mean([r["U"] for r in ok], axis=0)).tolist()
        s["err_mg"] = (1000.0 / 9.80665 * np.sqrt(np.mean([r["mse_nn"] for r in ok],
                                                          axis=0))).tolist()
        s["slide_mg"] = (1000.0 / 9.80665 * np.sqrt(np.mean([r["mse_slide"] for r in ok],
                                                            axis=0))).tolist()
        s["kinds"] = {k: sum(r["kind"] == k for r in ok) for k in ("plain", "residual")}
        s["under90"] = int(sum(c < 0.9 for r in ok for c in r["coverage"]))
    return s


def f3(v, fmt="%.1f"):
    return " / ".join(fmt % x for x in v)


def table(summaries):
    lines = ["| cell | n | written (res/plain) | refused | base refused | coverage % x / y / z | "
             "vs reference % | z = RMS err/(U/2) | z max | axes < 90 % | MSE MLP/30-par | "
             "U mg | err mg | 30-par err mg |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in summaries:
        if s["written"]:
            lines.append("| %s | %d | %d (%d/%d) | %d | %d | %s | %s | %s | %s | %d | %s | %s | %s "
                         "| %s |" % (
                             s["cell"], s["n"], s["written"], s["kinds"]["residual"],
                             s["kinds"]["plain"], s["refused"], s["base_refused"],
                             f3(100 * np.asarray(s["coverage"])),
                             f3(100 * np.asarray(s["coverage_ref"])), f3(s["z"], "%.2f"),
                             f3(s["z_max"], "%.2f"), s["under90"], f3(s["mse_ratio"], "%.2f"),
                             f3(s["U_mg"], "%.2f"), f3(s["err_mg"], "%.2f"),
                             f3(s["slide_mg"], "%.2f")))
        else:
            lines.append("| %s | %d | 0 | %d | %d | – | – | – | – | – | – | – | – | – |" % (
                s["cell"], s["n"], s["refused"], s["base_refused"]))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--accelcal", default="build/release/bin/accelcal")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--cells", default=None, help="comma-separated cell names (see --list)")
    g.add_argument("--matrix", choices=sorted(MATRICES), default="smoke")
    ap.add_argument("--seeds", type=int, default=None)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", default=None)
    ap.add_argument("--keep", action="store_true")
    ap.add_argument("--check", action="store_true",
                    help="fail unless pooled coverage ≥ %g per axis and z ≤ %g on every cell's "
                         "axis, and our network evaluation matches verify's" % (
                             CHECK_COVERAGE, CHECK_Z))
    ap.add_argument("--list", action="store_true")
    a = ap.parse_args(argv)
    if a.list:
        for k, v in CELLS.items():
            print(k, json.dumps(v))
        return 0
    accelcal = os.path.abspath(a.accelcal)
    if not os.access(accelcal, os.X_OK):
        print("table_coverage_bench: no accelcal executable at %s" % accelcal, file=sys.stderr)
        return 2
    if a.cells:
        names = a.cells.split(",")
        bad = [n for n in names if n not in CELLS]
        if bad:
            print("table_coverage_bench: unknown cells %s" % bad, file=sys.stderr)
            return 2
        nseeds = a.seeds or 4
    else:
        names, nseeds = MATRICES[a.matrix]
        nseeds = a.seeds or nseeds
    jobs = max(1, min(2, a.jobs))
    t_start = time.time()
    tasks = [(accelcal, n, CELLS[n], s, a.keep) for n in names
             for s in range(a.first_seed, a.first_seed + nseeds)]
    results = []
    with cf.ProcessPoolExecutor(max_workers=jobs) as ex:
        for i, r in enumerate(ex.map(one, tasks)):
            results.append(r)
            tag = (("%s U %s mm/s² cov %s z %s" % (
                r["kind"], f3(1000 * np.asarray(r["U"]), "%.1f"),
                f3(100 * np.asarray(r["coverage"])), f3(r["z"], "%.2f")))
                   if r["status"] == "written" else
                   "%s: %s" % (r["status"], " | ".join(r.get("stderr", []))))
            print("[%d/%d %.0fs] %s seed %d: %s (%.1f s)" % (
                i + 1, len(tasks), time.time() - t_start, r["cell"], r["seed"], tag,
                r["seconds"]), file=sys.stderr)
    summaries = [summarise(n, [r for r in results if r["cell"] == n]) for n in names]
    ok = [r for r in results if r["status"] == "written"]
    print("accelcal: %s" % accelcal)
    print("matrix: %s, seeds %d..%d, %.0f s on %d jobs" % (
        a.cells or a.matrix, a.first_seed, a.first_seed + nseeds - 1, time.time() - t_start,
        jobs))
    if ok:
        print("network evaluation vs verify's MSE: max relative difference %.1e" %
              max(r["eval_rel"] for r in ok))
        cov = np.mean([r["coverage"] for r in ok], axis=0)
        print("pooled over %d networks: coverage of the true error by U %s %%, z (RMS) %s, "
              "MSE MLP/30-parameter %s" % (
                  len(ok), f3(100 * cov),
                  f3(np.sqrt(np.mean(np.square([r["z"] for r in ok]), axis=0)), "%.2f"),
                  f3(np.sum([r["mse_nn"] for r in ok], axis=0) /
                     np.sum([r["mse_slide"] for r in ok], axis=0), "%.2f")))
    print(table(summaries))
    failures = []
    if a.check:
        if any(r["status"] == "error" for r in results):
            failures.append("runs failed: %s" % [(r["cell"], r["seed"], r.get("stderr"))
                                                  for r in results if r["status"] == "error"])
        if not ok:
            failures.append("no network was written")
        else:
            if max(r["eval_rel"] for r in ok) > 1e-6:
                failures.append("our network evaluation disagrees with verify's MSE")
            cov = np.mean([r["coverage"] for r in ok], axis=0)
            for ax, c in zip(AXES, cov):
                if c < CHECK_COVERAGE:
                    failures.append("pooled coverage on %s is %.1f %% (< %.0f %%)" % (
                        ax, 100 * c, 100 * CHECK_COVERAGE))
            for s in summaries:
                for ax, z in zip(AXES, s.get("z", [])):
                    if z > CHECK_Z:
                        failures.append("%s: z on %s is %.2f (> %g)" % (s["cell"], ax, z,
                                                                      CHECK_Z))
    if a.json:
        for r in results:
            r.pop("train_out", None)
        with open(a.json, "w") as fh:
            json.dump({"cells": {n: CELLS[n] for n in names}, "summaries": summaries,
                       "results": results}, fh, indent=1)
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        return 1
    if a.check:
        print("table coverage check passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
