#!/usr/bin/env bash
# test_calibrate_script.sh -- scripts/calibrate-classic without a TetGen 1.4.2
# binary (the project never has one): it says it skips and exits 0; a --tetgen
# that is not a program is a usage error (exit 2); --summary recomputes the
# totals of a calibration table (a hand-made one with known figures).
set -uo pipefail
src=${CDT3_SRC:-$(pwd)}
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
out=$(env -u TETGEN142 "$PY" "$src/scripts/calibrate-classic" 2>&1); rc=$?
if [ $rc = 0 ] && [[ "$out" == *"skipped: no TetGen 1.4.2 binary given"* ]]; then echo "ok   skip without a binary"
else echo "FAIL skip: exit $rc, '$out'"; fail=$((fail + 1)); fi
"$PY" "$src/scripts/calibrate-classic" --tetgen "$tmp/none" > /dev/null 2>&1; rc=$?
if [ $rc = 2 ]; then echo "ok   missing binary: exit 2"; else echo "FAIL missing binary: exit $rc"; fail=$((fail + 1)); fi
printf 'file\tvalid\tt142\ts142\tv142\tclassic\tsclassic\tclassic_msg\n' > "$tmp/c.tsv"
printf 'a\tyes\tok\t10\tcertified\tok\t4\t\n' >> "$tmp/c.tsv"
printf 'b\tyes\tok\t0\tcertified\texit:1\t\tclassic: facet 1\n' >> "$tmp/c.tsv"
printf 'c\tyes\texit:1\t\t\tok\t3\t\n' >> "$tmp/c.tsv"
printf 'd\tno\tok\t7\tverify:3\texit:3\t\tbad\n' >> "$tmp/c.tsv"
out=$("$PY" "$src/scripts/calibrate-classic" --summary "$tmp/c.tsv" 2>&1); rc=$?
# valid PLCs: 3 files, 1.4.2 meshes a and b, classic a and c; over a (both):
# Steiner 10 and 4, geometric mean (4+1)/(10+1) = 0.455
want='| valid PLCs | 3 | 2 | 2 | 1 | 1 | 1 | 10 | 4 | 10 / 4 | 0.455 |'
want_all='| all files | 4 | 3 | 2 | 1 | 2 | 1 | 10 | 4 | 10 / 4 | 0.455 |'
if [ $rc = 0 ] && [[ "$out" == *"$want"* ]] && [[ "$out" == *"$want_all"* ]]; then echo "ok   summary"
else echo "FAIL summary: exit $rc, got:"; echo "$out"; fail=$((fail + 1)); fi
echo "test_calibrate_script: $fail failed"
[ $fail = 0 ]
