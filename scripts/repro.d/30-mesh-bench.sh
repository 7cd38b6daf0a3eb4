#!/usr/bin/env bash
# PLC bench: every example and every corpus model through cdt3 (new and
# classic) and TetGen 1.5 (-pO0), each output through cdt3-verify when it
# exists (cdt3-bench mesh). The team corpora come from $CDT3_CORPORA (default
# ../shared/corpora) and are used in place, never copied.
# Writes OUT/mesh.json (read by scripts/report/results.py) and OUT/mesh.txt.
set -uo pipefail
. "$(dirname "$0")/common.bash"
plc_inputs
t0=$SECONDS
rc=0
"$bin/cdt3-bench" mesh "${plc_args[@]}" --algos new,classic --vs tetgen --timeout "$timeout" \
  ${CDT3_PROGRESS_FD:+--progress-fd "$CDT3_PROGRESS_FD"} --json "$out/mesh.json" > "$out/mesh.txt" 2> "$out/mesh.log" || rc=$?
echo $((SECONDS - t0)) > "$out/mesh.duration_s"
echo "-- mesh bench: exit $rc, $((SECONDS - t0)) s"
sed -n '/^system /,$p' "$out/mesh.txt"
exit 0
