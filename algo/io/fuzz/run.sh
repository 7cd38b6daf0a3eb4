#!/usr/bin/env bash
# run.sh SECONDS [BUILD_DIR] -- builds the libFuzzer targets of the PLC readers
# (clang, -fsanitize=fuzzer,address,undefined; -DCDT3_FUZZ=ON) in BUILD_DIR,
# each reader's own (fuzz_FMT) and the differential one (fuzz_plcdiff_FMT:
# the verifier's reader must agree with libcdt3's, verify/fuzz),
# (default: build-fuzz in the source tree; reused between runs) and runs each
# target for SECONDS seconds, one after the other, seeded from seeds/FORMAT/
# and from the team corpora files of that format when present
# ($CDT3_CORPORA, default ../shared/corpora). Prints one line per target
# (runs, findings) and a total; exits 0 when nothing was found, 1 on a finding
# (the input is saved as BUILD_DIR/fuzz/findings/FORMAT-crash-*), 77 when clang
# or its libFuzzer runtime is missing.
set -uo pipefail
secs=${1:?usage: run.sh SECONDS [BUILD_DIR]}
# libFuzzer takes -max_total_time=0 as "no limit": refuse it (and junk).
[[ $secs =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: SECONDS must be a whole number >= 1" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../../.." && pwd)
bdir=${2:-$src/build-fuzz}
corpora=${CDT3_CORPORA:-$src/../shared/corpora}
formats=(node poly smesh off stl ply obj medit)

command -v clang >/dev/null || { echo "SKIP: clang not found"; exit 77; }
echo 'int LLVMFuzzerTestOneInput(const char *d, unsigned long n){(void)d;(void)n;return 0;}' \
  >"${TMPDIR:-/tmp}/cdt3_fuzz_probe.c"
clang -fsanitize=fuzzer "${TMPDIR:-/tmp}/cdt3_fuzz_probe.c" -o "${TMPDIR:-/tmp}/cdt3_fuzz_probe" 2>/dev/null ||
  { echo "SKIP: clang has no libFuzzer runtime (libclang-rt-dev)"; exit 77; }
rm -f "${TMPDIR:-/tmp}/cdt3_fuzz_probe" "${TMPDIR:-/tmp}/cdt3_fuzz_probe.c"

# configured on every run, not only the first: a build directory made before a
# target was added knows no rule for it (make fails before it would regenerate)
cmake -S "$src" -B "$bdir" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCDT3_FUZZ=ON -DCDT3_SANITIZE=ON -DCDT3_PEERS=OFF \
  >"$bdir.configure.log" 2>&1 || { cat "$bdir.configure.log"; exit 1; }
targets=()
for f in "${formats[@]}"; do targets+=(--target "fuzz_$f" --target "fuzz_plcdiff_$f"); done
cmake --build "$bdir" -j2 "${targets[@]}" >"$bdir/fuzz-build.log" 2>&1 ||
  { tail -40 "$bdir/fuzz-build.log"; exit 1; }

out="$bdir/fuzz"
mkdir -p "$out/findings"
total_runs=0 findings=0
for t in "${formats[@]}" $(printf 'plcdiff_%s ' "${formats[@]}"); do
  f=${t#plcdiff_}
  work="$out/corpus/$t" extra="$out/corpora-seeds/$f"
  mkdir -p "$work" "$extra"
  ext=$f
  [ "$f" = medit ] && ext=mesh
  if [ -d "$corpora" ]; then
    find "$corpora" -type f -name "*.$ext" -exec ln -sf {} "$extra/" \; 2>/dev/null
  fi
  dict=()
  case $f in
    node | poly | smesh) dict=(-dict="$here/dicts/tetgen.dict") ;;
    *) dict=(-dict="$here/dicts/$f.dict") ;;
  esac
  log="$out/$t.log"
  "$out/fuzz_$t" -max_total_time="$secs" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$out/findings/$t-" "${dict[@]}" \
    "$work" "$here/seeds/$f" "$extra" >"$log" 2>&1
  rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  runs=${runs:-0}
  total_runs=$((total_runs + runs))
  if [ $rc -ne 0 ]; then
    findings=$((findings + 1))
    echo "fuzz_$t: FINDING after $runs runs (exit $rc); see $log and $out/findings/"
    grep -m5 -E "ERROR|contract broken|readers disagree|differ|runtime error|SUMMARY" "$log" | sed 's/^/  /'
  else
    echo "fuzz_$t: $secs s, $runs runs, 0 findings, corpus $(ls "$work" | wc -l) inputs"
  fi
done
echo "fuzz total: $((2 * ${#formats[@]})) targets, $total_runs runs, $findings with findings"
[ $findings -eq 0 ]
