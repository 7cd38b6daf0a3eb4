#!/usr/bin/env bash
# PLC bench: every example and every corpus model through cdt3 (new and
# classic) and TetGen 1.5 (-pO0), each output through cdt3-verify when it
# exists (cdt3-bench mesh). The team corpora come from $CDT3_CORPORA (default
# ../shared/corpora) and are used in place, never copied.
# Writes OUT/mesh.json (read by scripts/report/results.py) and OUT/mesh.txt.
set -uo pipefail
out=$1
bin=${CDT3_BIN:-build/bin}
timeout=60
[ "${CDT3_REPRO_FULL:-0}" = 1 ] && timeout=600
corpora=${CDT3_CORPORA:-../shared/corpora}
args=()
inputs=(examples/*.poly examples/*.smesh examples/*.off examples/*.node)
[ -f /usr/share/doc/tetgen/examples/example.poly ] && inputs+=(/usr/share/doc/tetgen/examples/example.poly)
have=()
for f in "${inputs[@]}"; do [ -f "$f" ] && have+=("$f"); done
[ ${#have[@]} -gt 0 ] && args+=(--inputs "${have[@]}")
if [ -f "$corpora/MANIFEST.tsv" ]; then
  args+=(--manifest "$corpora/MANIFEST.tsv")
else
  echo "  corpora not found at $corpora (set CDT3_CORPORA): examples only"
fi
t0=$SECONDS
rc=0
"$bin/cdt3-bench" mesh "${args[@]}" --algos new,classic --vs tetgen --timeout "$timeout" \
  ${CDT3_PROGRESS_FD:+--progress-fd "$CDT3_PROGRESS_FD"} --json "$out/mesh.json" > "$out/mesh.txt" 2> "$out/mesh.log" || rc=$?
echo $((SECONDS - t0)) > "$out/mesh.duration_s"
echo "-- mesh bench: exit $rc, $((SECONDS - t0)) s"
sed -n '/^system /,$p' "$out/mesh.txt"
exit 0
