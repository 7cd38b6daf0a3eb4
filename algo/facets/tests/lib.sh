# lib.sh -- shared set-up of the facet-recovery script tests (sourced):
# src, bin, d (the reproducers in tests/fuzz/), tmp (removed on exit), fail,
# PY, and event STATS NAME.
set -uo pipefail
src=${CDT3_SRC:-$(pwd)}
bin=${CDT3_BIN:-build/bin}
d=$src/algo/facets/tests/fuzz
[ -x "$bin/cdt3" ] || { echo "FAIL: $bin/cdt3 not built"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
PY=/usr/bin/python3

event() { # event STATS NAME: its value (0 when absent)
  "$PY" -c 'import json,sys; print(json.load(open(sys.argv[1])).get("events", {}).get(sys.argv[2], 0))' "$1" "$2"
}
