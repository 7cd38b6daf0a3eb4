#!/usr/bin/env bash
# The structural fuzzer (scripts/fuzz --structural) on a fixed seed: 10000
# broken and nearly broken triangle surfaces (scripts/repro --full: 50000),
# each decided by cdt3 (a certified mesh, or exit 3) and by the oracle
# cgal-selfx (CGAL's exact self-intersection test after merging duplicate
# points); every disagreement and bad case saved under OUT/structural/cases/ and
# minimized (up to 100 of each class: --min-cases 100).
# When build-asan/ holds an ASan+UBSan build, a further share of 1000 cases
# (--full: 5000) runs there. Writes OUT/42-structural.section.md.
set -uo pipefail
out=$1
budget=10000 asan_budget=1000
[ "${CDT3_REPRO_FULL:-0}" = 1 ] && budget=50000 asan_budget=5000
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
bin=${CDT3_BIN:-build/bin}
if [ ! -x "$bin/cgal-selfx" ]; then
  echo "-- structural fuzzing: no $bin/cgal-selfx (libcgal-dev not found): skipped"
  exit 0
fi
t0=$SECONDS
"$PY" scripts/fuzz --structural --budget "$budget" --seed 2026 --timeout 60 --out "$out/structural" \
  --bin "$bin" --min-cases 100 > "$out/structural.txt" 2>&1
echo "-- structural fuzzing: exit $?, $((SECONDS - t0)) s, $budget cases"
runs=("$out/structural/summary.json")
if [ -x build-asan/bin/cdt3 ] && [ -x build-asan/bin/cdt3-verify ]; then
  t1=$SECONDS
  ASAN_OPTIONS=detect_leaks=1 "$PY" scripts/fuzz --structural --budget "$asan_budget" --seed 2027 --timeout 120 \
    --min-cases 100 --out "$out/structural-asan" --bin build-asan/bin --oracle "$bin/cgal-selfx" > "$out/structural-asan.txt" 2>&1
  echo "-- structural fuzzing under ASan+UBSan: exit $?, $((SECONDS - t1)) s, $asan_budget cases"
  runs+=("$out/structural-asan/summary.json")
fi
"$PY" scripts/fuzz.d/structural_report.py "${runs[@]}" > "$out/42-structural.section.md"
exit 0
