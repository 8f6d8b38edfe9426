#!/usr/bin/env python3
"""The stop rule on sessions another program wrote (tests/coverage/foreign_session.py): for each
seed, a foreign session in the generator's own trial order, fitted on growing prefixes with
`fit --target-u T --json`; at the first prefix the fit says "reached", its coefficients are judged
against the generator's truth (coverage_bench.judge: 1000 directions at 1 g, |error| <= U_worst,
the worst U over the sphere, as the JSON gives no per-orientation U). Run by hand, outside the gate:

    tests/coverage/foreign_stop.py --accelcal build/release/bin/accelcal --target-u 5 --plan recommended
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import argparse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import foreign_session as fsg  # noqa: E402
import coverage_bench as cb  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("--accelcal", default="build/release/bin/accelcal")
ap.add_argument("--target-u", type=float, default=5.0)
ap.add_argument("--plan", default="recommended", choices=fsg.PLANS)
ap.add_argument("--seeds", type=int, default=15)
args = ap.parse_args()
acc, target, plan, seeds = args.accelcal, args.target_u, args.plan, args.seeds
rows = []
for seed in range(1, seeds + 1):
    d = tempfile.mkdtemp(prefix="fstop_")
    truth = fsg.generate(d, seed=seed, plan=plan, slides_per_mount=1)
    man = json.load(open(os.path.join(d, "session.json")))
    trials = man["trials"]
    stop = None
    for n in range(6, len(trials) + 1, 2):
        m = dict(man); m["trials"] = trials[:n]
        p = os.path.join(d, "s%d.json" % n)
        json.dump(m, open(p, "w"))
        coef = os.path.join(d, "c%d.json" % n)
        r = subprocess.run([acc, "fit", p, "--json", "--target-u", str(target), "--no-history",
                            "-o", coef], capture_output=True, text=True,
                           env=dict(os.environ, QT_QPA_PLATFORM="offscreen"))
        try:
            out = json.loads(r.stdout)
        except ValueError:
            continue
        st = out.get("session", {}).get("state")
        if st in ("reached", "unreachable"):
            stop = (n, st, out, coef, out["session"].get("u_mg"))
            break
    if stop is None:
        rows.append((seed, len(trials), "never", None, None)); print(rows[-1], flush=True); continue
    n, st, out, coef, u = stop
    if st == "reached" and os.path.exists(coef):
        j = cb.judge(truth, json.load(open(coef)), out)
        rows.append((seed, n, st, u, j["within_U"]))
    else:
        rows.append((seed, n, st, u, None))
    print(rows[-1], flush=True)
    shutil.rmtree(d, ignore_errors=True)
w = [r[4] for r in rows if r[4] is not None]
print("target %g mg, plan %s: %d/%d reached, median stop %g trials, within U pooled %.4f (min %.3f)"
      % (target, plan, len(w), len(rows), float(np.median([r[1] for r in rows])),
         float(np.mean(w)) if w else float("nan"), min(w) if w else float("nan")))
