#!/usr/bin/env bash
# The MLP against the slide calibration at datasheet noise, over parts and seeds, with
# scikit-learn's MLPRegressor on the same kind of pairs as the yardstick. Per campaign
# (`simulate --table --sensor P --seed S`, `fit`, `train-nn` with the given options, `verify`):
# the verification run's MSE above the noise floor per axis, (m/s²)², of the slide calibration
# and of the MLP; the MLP's plain MSE beside scikit-learn's (tests/bench/mlp_sklearn_campaign.py:
# the pairs built a second time in numpy, lbfgs); both training times. Then how many campaigns
# have the MLP at or below the slide calibration on every axis. Not a test: run it by hand
# (docs/guide.md, "Table verification and the MLP"):
#   tests/bench/mlp_campaigns.sh [BUILD_DIR [SEEDS [-- TRAIN-NN OPTIONS...]]]
# SEEDS is a count from 11 (default 10: seeds 11-20); e.g.
# `tests/bench/mlp_campaigns.sh build/release 3 -- --hidden 50,50 --pairs decimated` for the
# paper's configuration. Scratch files go to a temporary folder, removed at the end.
set -euo pipefail
build=${1:-build/release}
[ $# -gt 0 ] && shift
seeds=${1:-10}
[ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
hidden=10,10
for ((i = 1; i <= $#; i++)); do [ "${!i}" = "--hidden" ] && { j=$((i + 1)); hidden=${!j}; }; done
app="$build/bin/accelcal"
here=$(cd "$(dirname "$0")" && pwd)
[ -x "$app" ] || { echo "mlp_campaigns: $app not built" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ACCELCAL_STORE="$work/store" # keep the user's calibration history out of it
py=/usr/bin/python3
printf '%-8s %4s %5s | %-32s | %-32s | %-32s %6s | %-32s %6s\n' part seed chose \
    "slide MSE-floor x y z" "MLP MSE-floor x y z" "MLP MSE x y z" train "sklearn MSE x y z" train
wins=0
good=0
total=0
for part in mpu6050 adxl345 adxl355 lis3dh; do
    for ((seed = 11; seed < 11 + seeds; seed++)); do
        d="$work/$part-$seed"
        "$app" simulate --table --out "$d" --seed "$seed" --sensor "$part" >/dev/null
        "$app" fit "$d/session.json" -o "$d/c.json" --no-history >/dev/null 2>&1 ||
            "$app" fit "$d/session.json" -o "$d/c.json" --force --no-history >/dev/null 2>&1
        # --coefficients: the held-out judgement (physics.md eq. 3.2) chooses the model; --force
        # writes the network either way, for its figures.
        t0=$(date +%s.%N)
        judged=$("$app" train-nn "$d/session.json" --seed 1 --quiet --coefficients "$d/c.json" \
            --force -o "$d/nn.json" "$@")
        t1=$(date +%s.%N)
        chosen=slide
        case "$judged" in *"the MLP beats the 30-parameter model on every axis"*) chosen=mlp ;; esac
        sk=$("$py" "$here/mlp_sklearn_campaign.py" "$d" "$hidden")
        line=$("$app" verify "$d/session.json" --coefficients "$d/c.json" --nn "$d/nn.json" \
            --json 2>/dev/null |
            "$py" -c '
import json, sys
c = json.load(sys.stdin)["comparisons"]
f = lambda k, m: " ".join("%10.2e" % x for x in c[k][m])
s, n = c["slide_vs_reference"]["mse_minus_floor"], c["mlp_vs_reference"]["mse_minus_floor"]
win = all(b <= a for a, b in zip(s, n))
chosen = n if sys.argv[6] == "mlp" else s
ok = all(b <= a for a, b in zip(s, chosen))
sk = sys.argv[5].split()
print("%d %d %-8s %4s %5s | %s | %s | %s %5.1fs | %s %5.1fs" % (win, ok, sys.argv[1], sys.argv[2],
      sys.argv[6],
      f("slide_vs_reference", "mse_minus_floor"), f("mlp_vs_reference", "mse_minus_floor"),
      f("mlp_vs_reference", "mse"), float(sys.argv[4]) - float(sys.argv[3]),
      " ".join("%10.2e" % float(v) for v in sk[4:7]), float(sk[-2])))' \
            "$part" "$seed" "$t0" "$t1" "$sk" "$chosen")
        wins=$((wins + ${line%% *}))
        line=${line#* }
        good=$((good + ${line%% *}))
        total=$((total + 1))
        echo "${line#* }"
    done
done
echo "MLP at or below the slide calibration on every axis (MSE above the floor): $wins of $total campaigns"
echo "the chosen model (the MLP where train-nn --coefficients judged it better) at or below the slide calibration on every axis: $good of $total"
