#!/usr/bin/env python3
"""Coverage benchmark of `accelcal fit`'s expanded uncertainty on foreign sessions.

For every cell (a set of generator options) and seed: generate a session with
foreign_session.py (an independent simulator), fit it with `accelcal fit SESSION --json -o
COEF.json`, and judge the exported model against the generator's truth at 1 g:

* 1000 fixed directions u (seeded, uniform on the sphere); the true raw output e = truth(g·u)
  without noise or rounding; f̂ = T·e + A·e12 + S·e2 + b from COEF.json (docs/formats.md); the
  error f̂ − g·u per fixture axis;
* per axis: RMS error over the directions, divided by u_c = U_RMS/2, U_RMS the `rms_mps2` of the
  `expanded_uncertainty` record with range "1g" (the per-axis RMS of U over the 1 g sphere);
* the fraction of (direction, axis) pairs with |error| ≤ U_worst (`worst_mps2` of the same
  record: the JSON gives no per-orientation U, so the worst U over the sphere is the bound);
* a wrong export: any |error| > 3·U_worst.

Per cell it prints: seeds, refused (exit 3), the RMS over the exported seeds of err/u_c per axis
(x/y/z; 1 is an honest σ), % within U, wrong exports.

    coverage_bench.py --accelcal build/release/bin/accelcal --matrix smoke --check
    coverage_bench.py --accelcal build/release/bin/accelcal --matrix full --jobs 2 --json out.json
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
import foreign_session as fsg  # noqa: E402

AXES = ("x", "y", "z")
PER_AXIS_0173 = 0.3 / math.sqrt(3.0)  # axis-angle σ 0.3° → 0.173° per axis
PER_AXIS_0058 = 0.1 / math.sqrt(3.0)  # 0.1° → 0.058° per axis

BASE = dict(sensor="mpu6050", range_g=4, placement="axisangle", placement_deg=PER_AXIS_0173,
            wobble_deg=0.03, slides_per_mount=2, plan="slides52", caliper_mm=0.02)


def cell(**kw):
    c = dict(BASE)
    c.update(kw)
    return c


CELLS = {
    "base": cell(),
    # placement models (the same per-axis σ; rocking: the stop angle; machined: the face error)
    "place-gauss": cell(placement="gauss"),
    "place-uniform": cell(placement="uniform"),
    "place-rocking": cell(placement="rocking"),
    "place-machined": cell(placement="machined"),
    # carriage wobble
    "wobble-0": cell(wobble_deg=0.0),
    "wobble-0.1": cell(wobble_deg=0.1),
    # range
    "range-2g": cell(range_g=2),
    # sensors (each at its ±4 g range)
    "sensor-adxl345": cell(sensor="adxl345"),
    "sensor-adxl355": cell(sensor="adxl355"),
    "sensor-lis3dh": cell(sensor="lis3dh"),
    # slides per mount (slides52: 52 or 13 mounts)
    "spm-1": cell(slides_per_mount=1),
    "spm-4": cell(slides_per_mount=4),
    # plans
    "plan-slides24": cell(plan="slides24"),
    "plan-slides36": cell(plan="slides36"),
    "plan-static6": cell(plan="static6"),
    "plan-static9": cell(plan="static9"),
    "plan-static12": cell(plan="static12"),
    "plan-faces": cell(plan="faces", slides_per_mount=1),
    "plan-recommended": cell(plan="recommended", slides_per_mount=1),
    # diagnostic: the base cell with a linear true sensor (no square term), so that the error
    # holds no model error and the Type B model terms of U have nothing to cover
    "linear-truth": cell(linear_truth=True),
    # the quiet part
    "quiet-adxl355": cell(sensor="adxl355", placement="gauss", placement_deg=PER_AXIS_0058,
                          wobble_deg=0.0),
    # diagnostic: the quiet part is where the rail data carry weight, so wobble shows there
    "quiet-wobble-0.1": cell(sensor="adxl355", placement="gauss", placement_deg=PER_AXIS_0058,
                             wobble_deg=0.1),
}

MATRICES = {
    "smoke": (["base", "spm-1", "quiet-adxl355", "place-rocking", "range-2g",
               "plan-recommended"], 4),
    "full": (list(CELLS), 30),
}

# --check bands (smoke matrix): RMS err/u_c per axis inside, no wrong export. The smoke cells sit
# at 0.71-1.10 over their 4 seeds (30 seeds: 0.77-1.06, docs/accuracy.md); 4 seeds of 3 axes
# scatter by about ±25 %, and the band is wider still so that only a real change fails it: an
# estimator that ignored the mounts stated 1.7-1.8, one whose Type B terms were 2-2.5 times too
# large 0.4.
CHECK_BAND = (0.55, 1.5)


def directions(n=1000, seed=977):
    v = np.random.Generator(np.random.PCG64(seed)).standard_normal((n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def regressor(E):
    E = np.atleast_2d(E)
    x, y, z = E[:, 0], E[:, 1], E[:, 2]
    e12 = np.stack([x * y, y * z, z * x], axis=1)
    e2 = E ** 2
    return e12, e2


def apply_model(coef, E):
    """f̂ = T·E + A·E12 + S·E2 + b (docs/formats.md, coefficients), rows of E."""
    T, A, S = (np.asarray(coef[k], dtype=float) for k in ("T", "A", "S"))
    b = np.asarray(coef["b"], dtype=float)
    E = np.atleast_2d(np.asarray(E, dtype=float))
    e12, e2 = regressor(E)
    return E @ T.T + e12 @ A.T + e2 @ S.T + b


def run_fit(accelcal, session, coef, extra=()):
    p = subprocess.run([accelcal, "fit", session, "--json", "-o", coef, *extra],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       env=dict(os.environ, QT_QPA_PLATFORM="offscreen"))
    try:
        out = json.loads(p.stdout) if p.stdout.strip() else None
    except ValueError:
        out = None
    return p.returncode, out, p.stderr


def one(args):
    """Generate, fit and judge one session. Returns a result dict."""
    accelcal, name, opts, seed, mount_ids, keep = args
    d = tempfile.mkdtemp(prefix="foreign_%s_%d_" % (name, seed))
    try:
        t0 = time.time()
        truth = fsg.generate(d, seed=seed, mount_ids=mount_ids, **opts)
        t1 = time.time()
        coef_path = os.path.join(d, "coef.json")
        rc, out, err = run_fit(accelcal, os.path.join(d, "session.json"), coef_path)
        t2 = time.time()
        r = {"cell": name, "seed": seed, "rc": rc, "gen_s": t1 - t0, "fit_s": t2 - t1}
        if rc != 0:
            # 3: refused (nothing written); anything else is a failure of the run itself
            r["refused"] = rc == 3
            r["error"] = rc != 3
            r["stderr"] = [ln for ln in (err or "").splitlines() if ln.strip()][-2:]
            return r
        with open(coef_path) as fh:
            coef = json.load(fh)
        r.update(judge(truth, coef, out))
        r["refused"] = r["error"] = False
        r["model"] = coef.get("model")
        r["fixture_precision_deg"] = (coef.get("fit") or {}).get("fixture_precision_deg")
        if keep:
            r["dir"] = d
        return r
    finally:
        if not keep:
            shutil.rmtree(d, ignore_errors=True)


def u_records(out):
    recs = {}
    for rec in (out or {}).get("expanded_uncertainty", []):
        if rec.get("range") == "1g":
            recs[rec["axis"]] = rec
    if set(recs) != set(AXES):
        raise RuntimeError("fit --json printed no 1g expanded_uncertainty record per axis")
    return recs


def judge(truth, coef, out):
    g = truth["gravity_mps2"]
    U = directions()
    E = fsg.raw_from_truth(truth, g * U)
    err = apply_model(coef, E) - g * U
    recs = u_records(out)
    worst = np.array([recs[a]["worst_mps2"] for a in AXES])
    urms = np.array([recs[a]["rms_mps2"] for a in AXES])
    rms = np.sqrt(np.mean(err ** 2, axis=0))
    # Diagnostic: the share of u_c² that is the "model" source (Type B terms and σ_m).
    fmodel = np.array([sum(b["fraction"] for b in recs[a].get("budget", [])
                           if b["source"] == "model") for a in AXES])
    return {
        "model_fraction": fmodel.tolist(),
        "z_without_model": (rms / (urms / 2.0 * np.sqrt(np.maximum(1e-12, 1.0 - fmodel))))
        .tolist(),
        "err_rms_mps2": rms.tolist(),
        "U_worst_mps2": worst.tolist(), "U_rms_mps2": urms.tolist(),
        "z": (rms / (urms / 2.0)).tolist(),
        "within_U": float(np.mean(np.abs(err) <= worst[None])),
        "within_Urms": float(np.mean(np.abs(err) <= urms[None])),
        "max_err_over_U": float(np.max(np.abs(err) / worst[None])),
        "wrong": bool(np.any(np.abs(err) > 3.0 * worst[None])),
    }


def summarise(name, rs):
    ok = [r for r in rs if not r["refused"] and not r["error"]]
    s = {"cell": name, "n": len(rs), "refused": sum(r["refused"] for r in rs),
         "errors": sum(r["error"] for r in rs), "exported": len(ok)}
    if ok:
        Z = np.array([r["z"] for r in ok])
        s["rms_z"] = np.sqrt(np.mean(Z ** 2, axis=0)).tolist()
        s["rms_z_without_model"] = np.sqrt(np.mean(
            np.array([r["z_without_model"] for r in ok]) ** 2, axis=0)).tolist()
        s["model_fraction"] = np.mean([r["model_fraction"] for r in ok], axis=0).tolist()
        s["within_U_pct"] = 100.0 * float(np.mean([r["within_U"] for r in ok]))
        s["within_Urms_pct"] = 100.0 * float(np.mean([r["within_Urms"] for r in ok]))
        s["wrong"] = int(sum(r["wrong"] for r in ok))
        s["U_rms_mg"] = 1000.0 / 9.80665 * float(np.mean([r["U_rms_mps2"] for r in ok]))
        s["err_rms_mg"] = 1000.0 / 9.80665 * float(
            np.sqrt(np.mean(np.array([r["err_rms_mps2"] for r in ok]) ** 2)))
    else:
        s.update(rms_z=None, within_U_pct=None, within_Urms_pct=None, wrong=0)
    return s


def table(summaries):
    lines = ["| cell | n | refused | errors | RMS err/u_c x / y / z | % within U (worst) | "
             "% within U (rms) | wrong | U rms (mg) | err rms (mg) | model share of u_c² | "
             "err/u_c without model x / y / z |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in summaries:
        if s.get("rms_z"):
            z = " / ".join("%.2f" % v for v in s["rms_z"])
            zm = " / ".join("%.2f" % v for v in s["rms_z_without_model"])
            lines.append("| %s | %d | %d | %d | %s | %.1f | %.1f | %d | %.2f | %.2f | %.0f %% | %s |"
                         % (s["cell"], s["n"], s["refused"], s["errors"], z, s["within_U_pct"],
                            s["within_Urms_pct"], s["wrong"], s["U_rms_mg"], s["err_rms_mg"],
                            100.0 * float(np.mean(s["model_fraction"])), zm))
        else:
            lines.append("| %s | %d | %d | %d | – | – | – | 0 | – | – | – | – |" % (
                s["cell"], s["n"], s["refused"], s["errors"]))
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------------
# Self-checks of the judge and the generator
# ----------------------------------------------------------------------------------------------

def cross_check_apply(accelcal, coef_path, truth):
    """Our model evaluation against `accelcal apply` on a few raw samples."""
    with open(coef_path) as fh:
        coef = json.load(fh)
    d = tempfile.mkdtemp(prefix="foreign_apply_")
    try:
        g = truth["gravity_mps2"]
        F = g * directions(6, seed=5) * np.array([[1.0], [0.5], [1.5], [1.0], [0.9], [1.2]])
        E = np.rint(fsg.raw_from_truth(truth, F))
        inp, outp = os.path.join(d, "in.csv"), os.path.join(d, "out.csv")
        with open(inp, "w") as fh:
            fh.write("t,ex,ey,ez\n")
            for i, e in enumerate(E):
                fh.write("%d,%d,%d,%d\n" % (i, e[0], e[1], e[2]))
        p = subprocess.run([accelcal, "apply", coef_path, inp, "-o", outp],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if p.returncode != 0:
            raise SystemExit("coverage_bench: accelcal apply failed: " + p.stderr)
        rows = [ln for ln in open(outp) if ln.strip() and not ln.startswith("#")]
        got = np.array([[float(v) for v in ln.split(",")[1:4]] for ln in rows[1:]])
        mine = apply_model(coef, E)
        rel = np.max(np.abs(got - mine)) / np.max(np.abs(got))
        if not rel <= 1e-9:
            raise SystemExit("coverage_bench: our coefficient evaluation disagrees with "
                             "`accelcal apply` by %.3g relative (> 1e-9):\n ours %s\n apply %s"
                             % (rel, mine.tolist(), got.tolist()))
        return rel
    finally:
        shutil.rmtree(d, ignore_errors=True)


def ideal_check(accelcal, mount_ids, tol=1e-6):
    """A noise-free, error-free, linear sensor (foreign_session --ideal): `fit --model linear`
    must give back the true T and b, and the model `fit` chooses must read every direction at
    1 g correctly; both to `tol` (relative to the largest entry of T, to g)."""
    d = tempfile.mkdtemp(prefix="foreign_ideal_")
    try:
        # 400 Hz: at 100 Hz the trapezoid rule's error of the slide integrals (docs/physics.md
        # §2, "Weights") leaks ~2e-6 g into the pinned quadratic terms; at 400 Hz ~1e-8.
        truth = fsg.generate(d, seed=7, sensor="mpu6050", range_g=4, plan="slides24",
                             slides_per_mount=1, ideal=True, mount_ids=mount_ids, rate=400.0)
        g, s = truth["gravity_mps2"], truth["counts_per_g"]
        Minv = np.linalg.inv(np.asarray(truth["M"]))
        T_true = g / s * Minv
        b_true = -g * Minv @ np.asarray(truth["o_g"])
        msgs, ok = [], True
        for model in ("linear", "auto"):
            coef_path = os.path.join(d, "coef_%s.json" % model)
            rc, out, err = run_fit(accelcal, os.path.join(d, "session.json"), coef_path,
                                   ["--model", model, "--fixture-precision", "0",
                                    "--caliper-resolution", "0.001"])
            if rc != 0:
                return False, "ideal session: fit --model %s exited %d: %s" % (
                    model, rc, err.strip()[-400:])
            with open(coef_path) as fh:
                coef = json.load(fh)
            U = directions()
            dout = float(np.max(np.abs(apply_model(coef, fsg.raw_from_truth(truth, g * U)) -
                                       g * U))) / g
            if model == "linear":
                dT = float(np.max(np.abs(np.asarray(coef["T"]) - T_true)) /
                           np.max(np.abs(T_true)))
                db = float(np.max(np.abs(np.asarray(coef["b"]) - b_true))) / g
                msgs.append("linear: max|ΔT|/max|T| = %.1e, max|Δb|/g = %.1e, output at 1 g "
                            "%.1e g" % (dT, db, dout))
                ok = ok and dT <= tol and db <= tol and dout <= tol
            else:
                msgs.append("auto (%s): output at 1 g %.1e g" % (
                    (coef.get("fit") or {}).get("variant", coef.get("model")), dout))
                ok = ok and dout <= tol
        return ok, "ideal session: " + "; ".join(msgs)
    finally:
        shutil.rmtree(d, ignore_errors=True)


def mount_key_probe(accelcal):
    """Whether the binary accepts trials' "mount" ids: (accepted, uses them, exit code, text)."""
    d = tempfile.mkdtemp(prefix="foreign_probe_")
    try:
        fsg.generate(d, seed=1, plan="slides24", slides_per_mount=2, mount_ids=True)
        rc, out, err = run_fit(accelcal, os.path.join(d, "session.json"),
                               os.path.join(d, "coef.json"))
        accepted = rc in (0, 3) and out is not None
        notes = " ".join((out or {}).get("notes", []))
        return accepted, "as the session states" in notes, rc, err.strip()[-300:]
    finally:
        shutil.rmtree(d, ignore_errors=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--accelcal", default="build/release/bin/accelcal")
    ap.add_argument("--seeds", type=int, default=None, help="seeds per cell (1..N)")
    ap.add_argument("--first-seed", type=int, default=1)
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--cells", default=None, help="comma-separated cell names")
    g.add_argument("--matrix", choices=sorted(MATRICES), default="smoke")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", default=None, help="write every result and the summaries here")
    ap.add_argument("--mount-ids", choices=("auto", "yes", "no"), default="auto",
                    help="write trials' mount ids (auto: if the binary reads them)")
    ap.add_argument("--check", action="store_true",
                    help="fail unless no wrong export and RMS err/u_c per axis in %g..%g, "
                         "and the ideal session is recovered" % CHECK_BAND)
    ap.add_argument("--keep", action="store_true", help="keep the session folders")
    ap.add_argument("--list", action="store_true", help="list the cells and exit")
    a = ap.parse_args(argv)
    if a.list:
        for k, v in CELLS.items():
            print(k, json.dumps(v))
        return 0
    accelcal = os.path.abspath(a.accelcal)
    if not os.access(accelcal, os.X_OK):
        print("coverage_bench: no accelcal executable at %s" % accelcal, file=sys.stderr)
        return 2
    if a.cells:
        names = a.cells.split(",")
        unknown = [n for n in names if n not in CELLS]
        if unknown:
            print("coverage_bench: unknown cells %s (see --list)" % unknown, file=sys.stderr)
            return 2
        nseeds = a.seeds or 30
    else:
        names, nseeds = MATRICES[a.matrix]
        nseeds = a.seeds or nseeds
    jobs = max(1, min(2, a.jobs))  # the machine has 2 cores

    t_start = time.time()
    if a.mount_ids == "auto":
        ok, used, rc, err = mount_key_probe(accelcal)
        mount_ids = ok
        print("coverage_bench: the binary %s trials' \"mount\" ids (probe exit %d)%s" % (
            ("uses" if used else "accepts but does not use") if ok else "refuses", rc,
            "" if ok else ": " + err), file=sys.stderr)
    else:
        mount_ids = a.mount_ids == "yes"
    failures = []

    tasks = [(accelcal, n, CELLS[n], s, mount_ids, a.keep)
             for n in names for s in range(a.first_seed, a.first_seed + nseeds)]
    results = []
    with cf.ProcessPoolExecutor(max_workers=jobs) as ex:
        futs = [ex.submit(one, t) for t in tasks]
        for i, f in enumerate(cf.as_completed(futs)):
            try:
                r = f.result()
            except Exception as e:  # e.g. the executable replaced while we run: count, go on
                t = tasks[futs.index(f)]
                r = {"cell": t[1], "seed": t[3], "rc": None, "refused": False, "error": True,
                     "stderr": ["%s: %s" % (type(e).__name__, e)], "fit_s": 0.0, "gen_s": 0.0}
            results.append(r)
            tag = ("refused: " + " | ".join(r["stderr"][-1:]) if r["refused"] else
                   "ERROR exit %d: %s" % (r["rc"], " | ".join(r["stderr"])) if r["error"] else
                   "z=%s within=%.1f%%%s" % ("/".join("%.2f" % z for z in r["z"]),
                                             100 * r["within_U"],
                                             " WRONG" if r["wrong"] else ""))
            print("[%d/%d %.0fs] %s seed %d: %s (fit %.2fs)" % (
                i + 1, len(tasks), time.time() - t_start, r["cell"], r["seed"], tag,
                r["fit_s"]), file=sys.stderr)

    # Our model evaluation against accelcal apply, once.
    rel = None
    first = next((r for r in sorted(results, key=lambda r: (r["cell"], r["seed"]))
                  if not r["refused"] and not r["error"]), None)
    if first is not None:
        d = tempfile.mkdtemp(prefix="foreign_xc_")
        try:
            tr = fsg.generate(d, seed=first["seed"], mount_ids=mount_ids,
                              **CELLS[first["cell"]])
            cp = os.path.join(d, "coef.json")
            run_fit(accelcal, os.path.join(d, "session.json"), cp)
            rel = cross_check_apply(accelcal, cp, tr)
        finally:
            shutil.rmtree(d, ignore_errors=True)

    order = {n: i for i, n in enumerate(names)}
    results.sort(key=lambda r: (order[r["cell"]], r["seed"]))
    summaries = [summarise(n, [r for r in results if r["cell"] == n]) for n in names]
    elapsed = time.time() - t_start
    print("accelcal: %s" % accelcal)
    print("matrix: %s, seeds %d..%d, mount ids %s, %.0f s on %d jobs" % (
        a.cells or a.matrix, a.first_seed, a.first_seed + nseeds - 1,
        "written" if mount_ids else "not written", elapsed, jobs))
    if rel is not None:
        print("model evaluation vs accelcal apply: max relative difference %.1e" % rel)
    print(table(summaries))
    fits = [r["fit_s"] for r in results if r["rc"] is not None]
    print("fit time per session: median %.2f s, max %.2f s" % (
        float(np.median(fits)), float(np.max(fits))))

    ideal_msg = None
    if a.check:
        ok, ideal_msg = ideal_check(accelcal, mount_ids)
        print(ideal_msg)
        if not ok:
            failures.append("the ideal session is not recovered: " + ideal_msg)
        for s in summaries:
            if s["errors"]:
                failures.append("%s: accelcal fit failed (exit neither 0 nor 3) on %d "
                                "session(s)" % (s["cell"], s["errors"]))
            if s["wrong"]:
                failures.append("%s: %d wrong export(s) (an error over 3U)" % (s["cell"],
                                                                             s["wrong"]))
            if not s.get("rms_z"):
                failures.append("%s: every session was refused" % s["cell"])
                continue
            for ax, z in zip(AXES, s["rms_z"]):
                if not CHECK_BAND[0] <= z <= CHECK_BAND[1]:
                    failures.append("%s: RMS err/u_c on %s is %.2f, outside %g..%g" % (
                        s["cell"], ax, z, CHECK_BAND[0], CHECK_BAND[1]))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump({"accelcal": accelcal, "matrix": a.cells or a.matrix, "seeds": nseeds,
                       "mount_ids": mount_ids, "elapsed_s": elapsed, "cells": CELLS,
                       "summaries": summaries, "results": results, "apply_rel": rel,
                       "ideal": ideal_msg}, fh, indent=1)
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        return 1
    if a.check:
        print("coverage check passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
