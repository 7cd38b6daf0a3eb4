# lib.sh -- shared set-up of the facet-recovery script tests (sourced):
# src, bin, d (the reproducers in tests/fuzz/), tmp (removed on exit), fail,
# PY; event STATS NAME, run NAME, certified NAME, must_certify NAME.
set -uo pipefail
src=${CDT3_SRC:-$(pwd)}
bin=${CDT3_BIN:-build/bin}
d=$src/algo/facets/tests/fuzz
[ -x "$bin/cdt3" ] || { echo "FAIL: $bin/cdt3 not built"; exit 1; }
# without the verifier nothing here can be certified: skip, never pass
[ -x "$bin/cdt3-verify" ] || { echo "SKIP: $bin/cdt3-verify not built"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
PY=/usr/bin/python3

event() { # event STATS NAME: its value (0 when absent)
  "$PY" -c 'import json,sys; print(json.load(open(sys.argv[1])).get("events", {}).get(sys.argv[2], 0))' "$1" "$2"
}

# run NAME [cdt3 options]: meshes tests/fuzz/NAME.poly; sets rc, msg.
run() {
  local name=$1
  shift
  "$bin/cdt3" mesh "$d/$name.poly" -o "$tmp/$name" -q --stats "$tmp/$name.json" "$@" 2> "$tmp/$name.err"
  rc=$?
  msg=$(tail -1 "$tmp/$name.err")
}

# certified NAME: 0 when cdt3-verify certifies the output; VOPTS: verifier
# options matching the run's merge options
certified() {
  local hull=()
  [ "$(event "$tmp/$1.json" carve.no_volume)" = 1 ] && hull=(--hull)
  # shellcheck disable=SC2086 # VOPTS: verifier options of the run's merge rules, word-split
  if "$bin/cdt3-verify" "${hull[@]}" ${VOPTS:-} --plc "$d/$1.poly" "$tmp/$1" > "$tmp/$1.v" 2>&1; then
    echo "$1: $(tail -1 "$tmp/$1.v")"
    return 0
  fi
  echo "FAIL $1: exit 0 but not certified:"
  grep -v PASS "$tmp/$1.v" | cut -c1-300
  return 1
}

# must_certify NAME: exit 0 and a certified mesh
must_certify() {
  if [ "$rc" != 0 ]; then
    echo "FAIL $1: exit $rc: $msg"; fail=1
  else
    certified "$1" || fail=1
  fi
}
