#!/usr/bin/env bash
# ctest core_only: -DACCELCAL_CORE_ONLY=ON configures the Qt-free core and its tests without
# looking for any Qt package, and generates no Qt target (the GUI, the CLI, the QtCore layer).
# Configure only (a few seconds); the build itself was checked by hand (docs/development.md, "Dependencies and layout").
set -uo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cmake -S "$src" -B "$dir" -DACCELCAL_CORE_ONLY=ON -DACCELCAL_BUILD_BENCHMARKS=OFF \
      --trace-expand >"$dir/trace.log" 2>&1 || { tail -30 "$dir/trace.log"; fail "configure failed"; }
if grep -q 'find_package(Qt6' "$dir/trace.log"; then
    grep 'find_package(Qt6' "$dir/trace.log" | head -5
    fail "the core-only configure looked for Qt6"
fi
targets=$(cmake --build "$dir" --target help 2>/dev/null)
for t in accelcal_core tst_core; do
    grep -qw "$t" <<<"$targets" || fail "no target $t in the core-only build"
done
for t in accelcal accelcal_ui accelcal_adapters tst_gui tst_cli; do
    ! grep -qw "$t" <<<"$targets" || fail "the core-only build has the Qt target $t"
done
echo "PASS: the core-only configure needs no Qt and builds only accelcal_core and its tests"
