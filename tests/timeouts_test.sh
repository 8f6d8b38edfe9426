#!/usr/bin/env bash
# ctest timeouts_apply: the per-case timeouts of tests/timeouts.cmake reach ctest. They are
# skipped without a word when that file is included before the cases it names are discovered
# (the ASan pass then kills a 150 s case at the 60 s floor).   tests/timeouts_test.sh BUILD_DIR
set -uo pipefail
build="${1:?usage: timeouts_test.sh BUILD_DIR}"
status=0
for entry in TableCli.SlideCalibrationAndMlpMeetTheTargets=450 \
             GuiWizard.FullRecommendedPlanOverPtyMatchesTruthAndTheCli=140; do
    name=${entry%=*} want=${entry#*=}
    # The sanitizer pass builds no widget tests (ACCELCAL_BUILD_GUI_TESTS OFF): nothing to check.
    if [[ $name == Gui* ]] && ! ctest --test-dir "$build" -N -R "^${name//./\\.}\$" 2>/dev/null |
        grep -q "Total Tests: 1"; then
        echo "skipped: $name is not built in $build"
        continue
    fi
    json=$(ctest --test-dir "$build" -R "^${name//./\\.}\$" --show-only=json-v1 2>/dev/null |
           tr -d ' \n')
    if ! grep -q "\"name\":\"TIMEOUT\",\"value\":${want}\(\.0\)\?[,}]" <<<"$json"; then
        echo "FAIL: $name: its timeout is not ${want} s (tests/timeouts.cmake):" \
             "$(grep -o '"name":"TIMEOUT","value":[0-9.]*' <<<"$json")" >&2
        status=1
    fi
done
[ $status -eq 0 ] && echo "PASS: the per-case timeouts of tests/timeouts.cmake apply"
exit $status
