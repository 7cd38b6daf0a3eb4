#!/usr/bin/env bash
# The seed's claims (scripts/report/claims.py): the team corpora with the
# examples (and TetGen's example.poly), and the fetched models (OUT/fetched.tsv
# of 32-fetched-bench.sh), each through cdt3 --algo new and --algo classic, with
# and without facet merging (cdt3-bench mesh --algos
# new,classic,new-nomerge,classic-nomerge), every output verified. Writes
# OUT/claims-corpora.json and OUT/claims-fetched.json; the RESULTS.md section is
# made from them and the fuzz run's summary (40-fuzz.sh).
set -uo pipefail
. "$(dirname "$0")/common.bash"
run() {
  local name=$1 t0=$SECONDS rc=0
  shift
  "$bin/cdt3-bench" mesh "$@" --algos new,classic,new-nomerge,classic-nomerge --vs none \
    --timeout "$timeout" ${CDT3_PROGRESS_FD:+--progress-fd "$CDT3_PROGRESS_FD"} --json "$out/$name.json" \
    > "$out/$name.txt" 2> "$out/$name.log" || rc=$?
  echo "-- claims, $name: exit $rc, $((SECONDS - t0)) s"
}
plc_inputs
[ ${#plc_args[@]} -gt 0 ] && run claims-corpora "${plc_args[@]}"
if [ -f "$out/fetched.tsv" ]; then
  run claims-fetched --manifest "$out/fetched.tsv"
else
  echo "  no $out/fetched.tsv (32-fetched-bench.sh): the fetched models are left out of the claims"
fi
exit 0
