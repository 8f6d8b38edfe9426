#!/usr/bin/env bash
# ctest disk_check: scripts/test refuses to start on a disk without room for its builds, with a
# message naming the free space and what to do, before it installs or builds anything (a full
# disk once stopped a CI run halfway through linking, with only the linker's error).
set -uo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
fail() { echo "FAIL: $*" >&2; exit 1; }
out=$(ACCELCAL_MIN_FREE_MB=999999999 "$src/scripts/test" 2>&1)
code=$?
[ "$code" -eq 1 ] || fail "exit code $code, expected 1; output: $out"
grep -q "MB free on the disk of $src/build" <<<"$out" || fail "no free-space message: $out"
grep -q "Free some space" <<<"$out" || fail "no advice: $out"
! grep -q "== release" <<<"$out" || fail "it built anyway: $out"
echo "PASS: scripts/test stops at once on a full disk and says why"
