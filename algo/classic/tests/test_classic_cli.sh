#!/usr/bin/env bash
# test_classic_cli.sh -- `cdt3 mesh --algo classic` end to end, every output
# certified by cdt3-verify:
#   - the unit cube and TetGen's example.poly mesh and certify; their Steiner
#     counts are printed (the cube's must be > 0: co-circular breaking acts on
#     its square faces) beside TetGen 1.4.2's published 8 and 26;
#   - warped cubes (one vertex moved 1e-9 off its faces; every coordinate
#     jittered by 1e-9 relative) either fail cleanly -- exit 1, a message
#     "classic: facet N (FILE:LINE): ...", no output file -- or certify, and
#     so do generated PLCs rotated by 1e-6, of which at least one must fail
#     cleanly (the one-plane classification's failure path);
#   - the stats JSON says "algo": "classic"; two runs give identical files.
# Exit 77 when cdt3-verify is not built, or when the only thing that keeps a
# mesh from certification is the verifier's ambiguous facet attribution (see
# classic_lib.sh) and everything else held.
set -uo pipefail
src=${CDT3_SRC:-$(pwd)}
bin=${CDT3_BIN:-build/bin}
[ -x "$bin/cdt3" ] || { echo "FAIL: $bin/cdt3 not built"; exit 1; }
[ -x "$bin/cdt3-verify" ] || { echo "SKIP: cdt3-verify not built"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$src/algo/classic/tests/classic_lib.sh"
fail=0 blocked=0

# certify NAME PLC PREFIX: classic_verify with reporting.
certify() {
  classic_verify "$2" "$3" "$3.json"
  case $? in
    0) echo "ok   $1: certified" ;;
    2) echo "BLOCKED $1: $(grep '^F ' "$tmp/verify.out" | cut -c1-240)"; blocked=$((blocked + 1)) ;;
    *) echo "FAIL $1: not certified:"; grep -v PASS "$tmp/verify.out" | cut -c1-300; fail=$((fail + 1)) ;;
  esac
}

# the cube
classic_mesh "$src/examples/cube.poly" "$tmp/cube"
if [ "$rc" != 0 ]; then
  echo "FAIL cube: exit $rc: $msg"; fail=$((fail + 1))
else
  echo "cube: $steiner Steiner points with --algo classic (TetGen 1.4.2: 8; the new algorithm: 0)"
  [ "$steiner" -gt 0 ] 2> /dev/null || { echo "FAIL cube: no Steiner point: co-circular faces were not broken"; fail=$((fail + 1)); }
  grep -q '"algo": "classic"' "$tmp/cube.json" || { echo "FAIL cube: stats do not say algo classic"; fail=$((fail + 1)); }
  certify cube "$src/examples/cube.poly" "$tmp/cube"
  # determinism: the same run again gives bit-identical files
  classic_mesh "$src/examples/cube.poly" "$tmp/cube2"
  for e in node ele face edge; do
    cmp -s "$tmp/cube.$e" "$tmp/cube2.$e" || { echo "FAIL cube: .$e differs between two runs"; fail=$((fail + 1)); }
  done
fi

# TetGen's example.poly (Debian package tetgen)
ex=/usr/share/doc/tetgen/examples/example.poly
if [ -r "$ex" ]; then
  classic_mesh "$ex" "$tmp/example"
  if [ "$rc" != 0 ]; then
    echo "FAIL example.poly: exit $rc: $msg"; fail=$((fail + 1))
  else
    echo "example.poly: $steiner Steiner points with --algo classic (TetGen 1.4.2: 26; the new algorithm: 1)"
    certify example.poly "$ex" "$tmp/example"
    classic_mesh "$ex" "$tmp/example2" --threads 2
    for e in node ele face edge; do
      cmp -s "$tmp/example.$e" "$tmp/example2.$e" || { echo "FAIL example.poly: .$e differs between runs"; fail=$((fail + 1)); }
    done
  fi
else
  echo "note: $ex absent (package tetgen): skipped"
fi

# warped cubes: clean failure or a certified mesh, never anything else
warped() {
  local name=$1 plc=$2
  classic_mesh "$plc" "$tmp/$name"
  if [ "$rc" = 0 ]; then
    certify "$name" "$plc" "$tmp/$name"
  elif [ "$rc" = 1 ] && [[ "$msg" == *"classic: facet "*"("*"): "* ]] && no_output "$tmp/$name"; then
    echo "ok   $name: clean failure: $msg"
    nclean=$((nclean + 1))
  else
    echo "FAIL $name: exit $rc, message '$msg'"; fail=$((fail + 1))
  fi
}
nclean=0
for dz in -1e-9 1e-9; do
  for v in 1 2; do
    awk -v v="$v" -v dz="$dz" '!/^#/ && NF == 5 && $1 == v && n < 8 { $4 = $4 + dz } !/^#/ && NF == 5 { n++ } { print }' \
      "$src/examples/cube.poly" > "$tmp/cube_v${v}_$dz.poly"
    warped "cube_v${v}_$dz" "$tmp/cube_v${v}_$dz.poly"
  done
done
for s in 1 2 3 4; do
  "$bin/cdt3" perturb "$src/examples/cube.poly" "$tmp/cube_jitter$s.poly" --mode jitter --eps 1e-9 --seed "$s" -q
  warped "cube_jitter$s" "$tmp/cube_jitter$s.poly"
done
# (warped squares no tetrahedron crosses are rearranged into faces of the
# tetrahedralization, as TetGen 1.4.2 does: these cubes certify)
# generated PLCs turned by 1e-6 radians: every facet a few ulps from planar;
# cavities next to them exercise the one-plane classification
if [ -x /usr/bin/python3 ] && /usr/bin/python3 "$src/corpora/generate" "$tmp/gen" --only star_40 > /dev/null 2>&1 &&
   /usr/bin/python3 "$src/corpora/generate" "$tmp/gen" --only chazelle_2 > /dev/null 2>&1; then
  for g in star_40 chazelle_2; do
    for s in 1 2; do
      "$bin/cdt3" perturb "$tmp/gen/$g.poly" "$tmp/${g}_rot$s.poly" --mode rotate --eps 1e-6 --seed "$s" -q
      warped "${g}_rot$s" "$tmp/${g}_rot$s.poly"
    done
  done
else
  echo "note: corpora/generate did not run: rotated generated PLCs skipped"
fi
# a cavity next to a rotated facet whose vertices are not on one side of one
# subface's plane: classic mode has no REMESHREGION and must refuse it
[ $nclean -gt 0 ] || [ ! -f "$tmp/gen/star_40.poly" ] || { echo "FAIL: no warped or rotated input failed: the failure path was not exercised"; fail=$((fail + 1)); }

echo "test_classic_cli: $fail failed, $blocked blocked by the verifier's facet attribution"
[ $fail = 0 ] || exit 1
[ $blocked = 0 ] || exit 77
exit 0
