# Sourced by the steps of scripts/repro.d (not a step itself: no .sh): the
# output folder, the programs, the per-run timeout and the PLC inputs shared by
# the corpus benches.
out=$1
bin=${CDT3_BIN:-build/bin}
timeout=60
[ "${CDT3_REPRO_FULL:-0}" = 1 ] && timeout=600
corpora=${CDT3_CORPORA:-../shared/corpora}
# plc_inputs: cdt3-bench mesh input options for the examples (with TetGen's
# example.poly from the Debian package) and the team corpora's manifest when it
# is there, into the array plc_args.
plc_inputs() {
  plc_args=()
  local inputs=(examples/*.poly examples/*.smesh examples/*.off examples/*.node) have=() f
  [ -f /usr/share/doc/tetgen/examples/example.poly ] && inputs+=(/usr/share/doc/tetgen/examples/example.poly)
  for f in "${inputs[@]}"; do [ -f "$f" ] && have+=("$f"); done
  [ ${#have[@]} -gt 0 ] && plc_args+=(--inputs "${have[@]}")
  if [ -f "$corpora/MANIFEST.tsv" ]; then
    plc_args+=(--manifest "$corpora/MANIFEST.tsv")
  else
    echo "  corpora not found at $corpora (set CDT3_CORPORA): examples only"
  fi
}
