#!/usr/bin/env bash
# The MLP against the slide calibration at datasheet noise, over parts and seeds: per campaign
# (`simulate --table --sensor P --seed S`, `fit`, `train-nn` with the given options, `verify`),
# the verification run's MSE above the noise floor per axis, (m/s²)², for both, and the training
# time. Not a test: run it by hand (docs/guide.md, "Table verification and the MLP"):
#   tests/bench/mlp_campaigns.sh [BUILD_DIR] [-- TRAIN-NN OPTIONS...]
# e.g. `tests/bench/mlp_campaigns.sh build/release -- --hidden 50,50 --pairs decimated` for the
# paper's configuration. Scratch files go to a temporary folder, removed at the end.
set -euo pipefail
build=${1:-build/release}
[ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
app="$build/bin/accelcal"
[ -x "$app" ] || { echo "mlp_campaigns: $app not built" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ACCELCAL_STORE="$work/store" # keep the user's calibration history out of it
py=/usr/bin/python3
printf '%-8s %4s %6s | %-32s | %-32s\n' part seed train "slide MSE - floor x y z" "MLP MSE - floor x y z"
for part in mpu6050 adxl345 adxl355 lis3dh; do
    for seed in 11 12 13; do
        d="$work/$part-$seed"
        "$app" simulate --table --out "$d" --seed "$seed" --sensor "$part" >/dev/null
        "$app" fit "$d/session.json" -o "$d/c.json" --no-history >/dev/null 2>&1 ||
            "$app" fit "$d/session.json" -o "$d/c.json" --force --no-history >/dev/null 2>&1
        t0=$(date +%s.%N)
        "$app" train-nn "$d/session.json" --seed 1 --quiet -o "$d/nn.json" "$@" >/dev/null
        t1=$(date +%s.%N)
        "$app" verify "$d/session.json" --coefficients "$d/c.json" --nn "$d/nn.json" --json 2>/dev/null |
            "$py" -c '
import json, sys
c = json.load(sys.stdin)["comparisons"]
f = lambda k: " ".join("%10.2e" % x for x in c[k]["mse_minus_floor"])
print("%-8s %4s %5.1fs | %s | %s" % (sys.argv[1], sys.argv[2], float(sys.argv[4]) - float(sys.argv[3]),
      f("slide_vs_reference"), f("mlp_vs_reference")))' "$part" "$seed" "$t0" "$t1"
    done
done
