# lib.sh -- sourced by the verifier's script tests. Needs V (cdt3-verify),
# W (a scratch folder) and the counters pass and fails.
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
