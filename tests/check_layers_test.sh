#!/usr/bin/env bash
# ctest check_layers: scripts/check-layers passes on the repository and refuses, naming file and
# line, an include across the layers, Qt in core/, Widgets in adapters/, Qt linked by core/'s
# CMake, and a table with a cycle (in a scratch git tree of a few files).
set -uo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$src/scripts/check-layers" || fail "the repository itself breaks its layers"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkdir -p "$dir/docs" "$dir/core/model" "$dir/core/calib" "$dir/core/io" "$dir/adapters/formats"
cp "$src/docs/architecture.md" "$dir/docs/"
printf '#include "core/calib/lsq.h"\n' >"$dir/core/model/gravity.h"
printf '#include "core/model/gravity.h"\n' >"$dir/core/calib/lsq.h"
printf '#include <string>\n#include <QString>\n' >"$dir/core/io/text.h"
printf '#include <QJsonObject>\n#include <QWidget>\n' >"$dir/adapters/formats/form.cpp"
printf 'target_link_libraries(accelcal_core PUBLIC Qt6::Core)\n' >"$dir/core/CMakeLists.txt"
git -C "$dir" init -q && git -C "$dir" add -A
out=$("$src/scripts/check-layers" --root "$dir" 2>&1)
rc=$?
[ $rc -eq 1 ] || fail "exit $rc, not 1, on a tree that breaks the layers: $out"
for want in "core/model/gravity.h:1: core/model may not include core/calib" \
            "core/io/text.h:2: core/ is Qt-free, but this includes <QString>" \
            "core/CMakeLists.txt:1: core/ links or finds Qt"; do
    grep -qF "$want" <<<"$out" || fail "no '$want' in: $out"
done
if [ -d /usr/include/x86_64-linux-gnu/qt6/QtCore ]; then
    grep -qF "adapters/formats/form.cpp:2: adapters/ use QtCore and QtSerialPort only, but this includes <QWidget>" <<<"$out" ||
        fail "the Widgets header in adapters/ is not named: $out"
    ! grep -q "form.cpp:1" <<<"$out" || fail "QtCore's <QJsonObject> is refused in adapters/: $out"
fi
! grep -q "^core/calib/lsq.h:" <<<"$out" || fail "an allowed include is refused: $out"
# A table that lets two folders include each other.
sed -i 's#^| core/model | core/base |$#| core/model | core/base core/calib |#' "$dir/docs/architecture.md"
out=$("$src/scripts/check-layers" --root "$dir" 2>&1)
grep -q "the table lets core/calib and core/model include each other" <<<"$out" ||
    fail "the cycle in the table is not named: $out"
echo "PASS: scripts/check-layers keeps the layers and names what breaks them"
