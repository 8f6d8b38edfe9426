#!/usr/bin/python3
"""scikit-learn baseline for bench_mlp: MLPRegressor with the same architecture (3-50-50-3,
tanh hidden, linear output), the same mapminmax normalisation, the same samples and the same
train/validation division, timed to the same normalised validation MSE.

    build/release/bench/bench_mlp --export=/tmp/mlp_bench.csv
    /usr/bin/python3 tests/bench/bench_mlp_sklearn.py /tmp/mlp_bench.csv   # Debian python3-sklearn

Single-threaded BLAS, as the C++ trainers. lbfgs has no per-iteration callback, so it is rerun
from the same seed with a growing iteration limit; the time reported is that of the first run
that reaches the target (its limit found by doubling, then bisection).
"""
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import sys  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402

import numpy as np  # noqa: E402
from sklearn.exceptions import ConvergenceWarning  # noqa: E402
from sklearn.neural_network import MLPRegressor  # noqa: E402

TIME_LIMIT_S = 300.0


def load(path):
    target = None
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                target = float(line.split("=")[1])
            elif line[0] in "tvs" and line[1] == ",":
                parts = line.strip().split(",")
                rows.append([parts[0]] + [float(v) for v in parts[1:]])
    split = np.array([r[0] for r in rows])
    data = np.array([r[1:] for r in rows])
    return split, data[:, :3], data[:, 3:], target


def mapminmax(a):
    lo, hi = a.min(axis=0), a.max(axis=0)
    return 2.0 * (a - lo) / (hi - lo) - 1.0


def net(solver, max_iter):
    return MLPRegressor(hidden_layer_sizes=(50, 50), activation="tanh", solver=solver, alpha=0.0,
                        max_iter=max_iter, max_fun=10**9, tol=0.0, n_iter_no_change=10**9,
                        random_state=1)


def val_mse(m, xv, tv):
    return float(np.mean((m.predict(xv) - tv) ** 2))


def lbfgs_run(iters, xt, tt, xv, tv):
    m = net("lbfgs", iters)
    t0 = time.perf_counter()
    m.fit(xt, tt)
    return time.perf_counter() - t0, val_mse(m, xv, tv)


def bench_lbfgs(xt, tt, xv, tv, target):
    lo, hi, iters = 0, None, 25
    spent, previous = 0.0, None
    while hi is None:
        s, v = lbfgs_run(iters, xt, tt, xv, tv)
        spent += s
        print(f"  lbfgs max_iter {iters:6d}: {s:8.2f} s, validation MSE {v:.3e}")
        if v <= target:
            hi, best = iters, (s, v)
        elif v == previous:  # scipy's L-BFGS-B stopped by itself (its ftol): no further progress
            return None, iters, v
        elif spent > TIME_LIMIT_S or s > TIME_LIMIT_S:
            return None, iters, v
        else:
            lo, iters, previous = iters, iters * 2, v
    while hi - lo > max(2, hi // 16):
        mid = (lo + hi) // 2
        s, v = lbfgs_run(mid, xt, tt, xv, tv)
        print(f"  lbfgs max_iter {mid:6d}: {s:8.2f} s, validation MSE {v:.3e}")
        if v <= target:
            hi, best = mid, (s, v)
        else:
            lo = mid
    return best[0], hi, best[1]


def bench_adam(xt, tt, xv, tv, target):
    m = net("adam", 1)
    t0 = time.perf_counter()
    epoch, v = 0, float("inf")
    while time.perf_counter() - t0 < TIME_LIMIT_S:
        m.partial_fit(xt, tt)
        epoch += 1
        v = val_mse(m, xv, tv)
        if v <= target:
            return time.perf_counter() - t0, epoch, v
    return None, epoch, v


def main():
    split, x, t, target = load(sys.argv[1])
    xn, tn = mapminmax(x), mapminmax(t)
    xt, tt = xn[split == "t"], tn[split == "t"]
    xv, tv = xn[split == "v"], tn[split == "v"]
    print(f"{len(xt)} training / {len(xv)} validation samples, target validation MSE {target:.1e}"
          " (normalised)")
    warnings.simplefilter("ignore", ConvergenceWarning)
    for name, fn in (("lbfgs", bench_lbfgs), ("adam", bench_adam)):
        s, n, v = fn(xt, tt, xv, tv, target)
        unit = "iterations" if name == "lbfgs" else "epochs"
        if s is None:
            print(f"sklearn {name}: target NOT reached (stopped at {n} {unit} or the time limit,"
                  f" validation MSE {v:.3e})")
        else:
            print(f"sklearn {name}: {s:.2f} s to target ({n} {unit}, validation MSE {v:.3e})")
    m = net("lbfgs", 5).fit(xt, tt)
    big = np.random.default_rng(1).uniform(-1, 1, size=(100000, 3))
    t0 = time.perf_counter()
    m.predict(big)
    s = time.perf_counter() - t0
    print(f"sklearn inference: {100000 / s:.3e} samples/s (batch 100000)")


if __name__ == "__main__":
    main()
