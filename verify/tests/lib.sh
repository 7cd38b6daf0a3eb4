# lib.sh -- sourced by the verifier's script tests. Sets V (cdt3-verify), D
# (verify/tests/data), W (a scratch folder, removed on exit) and the counters
# pass and fails.
set -u
V="${CDT3_BIN:?}/cdt3-verify"
D="${CDT3_SRC:-.}/verify/tests/data"
W=$(mktemp -d /tmp/cdt3-vf.XXXXXX)
trap 'rm -rf "$W"' EXIT
fails=0
pass=0
# want_reject LABEL PATTERN PLC PREFIX [ARGS...]: cdt3-verify --plc PLC PREFIX
# ARGS must reject the mesh: exit 1 and an output line matching PATTERN.
want_reject() {
  local label=$1 pat=$2
  shift 2
  "$V" --plc "$@" > "$W/out" 2>&1
  local rc=$?
  if [ $rc -eq 1 ] && grep -q "$pat" "$W/out"; then
    pass=$((pass + 1))
  else
    echo "FAIL: $label: exit $rc (want 1, $pat)"; sed 's/^/    /' "$W/out" | head -8
    fails=$((fails + 1))
  fi
}
