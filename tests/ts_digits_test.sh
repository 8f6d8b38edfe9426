#!/usr/bin/env bash
# ctest ts_digits: scripts/ts-digits passes on the repository's Persian translations, refuses a
# translation that would show a number in Latin digits (a %1 placeholder, a plural's %n, a 3
# written in it), rewrites it in Persian digits (%L1, %Ln, ۳, ۰٫۵), and leaves alone what must
# stay as written: the diagnoses' own placeholders and list (%1, %L), names with digits (PX4,
# E12, CRC-16), a section number's dots and what the user types (50,50).
set -uo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$src/scripts/ts-digits" --check "$src/translations/accelcal_fa.ts" ||
    fail "the repository's translations are not in Persian digits"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat >"$dir/fa.ts" <<'TS'
<?xml version="1.0" encoding="utf-8"?>
<TS version="2.1" language="fa_IR">
<context>
    <name>Page</name>
    <message>
        <source>%1 of %2 trials, 3 rejected, 0.5 s</source>
        <translation>%1 از %2 آزمون، 3 ردشده، 0.5 ثانیه</translation>
    </message>
    <message numerus="yes">
        <source>%n trials</source>
        <translation>
            <numerusform>%n آزمون</numerusform>
        </translation>
    </message>
    <message>
        <source>PX4 E12 CRC-16 section 4.2.3, e.g. 50,50</source>
        <translation>PX4 E12 CRC-16 بند 4.2.3، مثلاً 50,50</translation>
    </message>
</context>
<context>
    <name>DiagnosisText</name>
    <message>
        <source>%1 σ at 2σ: %L</source>
        <translation>%1 σ در 2σ: %L</translation>
    </message>
</context>
</TS>
TS
out=$("$src/scripts/ts-digits" --check "$dir/fa.ts" 2>&1)
[ $? -eq 1 ] || fail "--check passed Latin digits: $out"
echo "$out" | grep -q "4 translation(s) not in the locale's digits" || fail "--check said: $out"
"$src/scripts/ts-digits" "$dir/fa.ts" >/dev/null || fail "the rewrite failed"
grep -q '<translation>%L1 از %L2 آزمون، ۳ ردشده، ۰٫۵ ثانیه</translation>' "$dir/fa.ts" ||
    fail "numbers not rewritten: $(grep -m1 ردشده "$dir/fa.ts")"
grep -q '<numerusform>%Ln آزمون</numerusform>' "$dir/fa.ts" ||
    fail "a plural's count not rewritten: $(grep -m1 numerusform "$dir/fa.ts")"
grep -q '<translation>PX4 E12 CRC-16 بند ۴.۲.۳، مثلاً 50,50</translation>' "$dir/fa.ts" ||
    fail "names or typed text rewritten: $(grep -m1 CRC "$dir/fa.ts")"
grep -q '<translation>%1 σ در ۲σ: %L</translation>' "$dir/fa.ts" ||
    fail "a diagnosis's placeholders rewritten: $(grep -m1 'σ در' "$dir/fa.ts")"
grep -q '<source>%1 of %2 trials, 3 rejected, 0.5 s</source>' "$dir/fa.ts" || fail "a source changed"
"$src/scripts/ts-digits" --check "$dir/fa.ts" || fail "not clean after the rewrite"
echo "ts_digits: ok"
