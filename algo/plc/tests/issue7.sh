#!/usr/bin/env bash
# issue7.sh -- perturbed nearly-invalid real models (issue 7): `cdt3 mesh` must
# end in a mesh cdt3-verify certifies or in a clean exit 3, never exit 0 with
# a rejected mesh. The files are the fuzzer's cases (scripts/fuzz, bases under
# corpora/fetched, all rejected by cdt3 unperturbed):
#   issue7_pcbvicebar_jitter.poly  bad-stl-pcbvicebar jittered by 1.17e-15: a
#     sliver folded onto the top, whose edge runs through the merged top in
#     projection; the merge audit keeps the top's facets at its ends apart
#   issue7_945f_rotate.poly        issue945f rotated by 3.27e-15: a triangle
#     1e-14 thin merged into the front face pinched it; thin facets never merge
#   issue7_degtri_jitter.poly      degtri_sliding jittered by 4.76e-9: a flat
#     PLC of near-zero-area triangles (a kept hull, verified with --hull)
#   issue7_945f_jitter.poly        issue945f jittered by 3.21e-9: facet recovery
#     loses a subface of the closed surface; carving must refuse (exit 1,
#     "enclose no volume") instead of writing the convex hull as the mesh
#   issue7_adns2610_jitter.poly    adns2610_dev_circuit_inv jittered by 1.21e-15,
#     minimized (fuzz case 9783): a sliver (facet 34 here, 687 in the model)
#     folded onto its neighbour along their shared segment, valid in exact
#     3D; three rounded Steiner points of that segment made one flat triangle
#     that both facets' CDTs held, written twice; facet recovery must refuse
#     (exit 1, "fold onto each other") instead
#   issue7_pcbvicebar_fold.off     bad-stl-pcbvicebar rotated and moved with
#     an edge collapsed, minimized (structural fuzz case 6531 of seed 2026):
#     six triangles, valid (CGAL and P), two of which fold onto each other
#     closer than the rounding of the Steiner points facet recovery puts on
#     them; the same refusal
# Exit 1 is accepted only with the message named in the call (a clean refusal).
# A mesh of the kept convex hull (stats event carve.no_volume) is verified in
# --hull mode, as scripts/fuzz and cdt3-bench do. Each file must also show
# the path it is here for (the stats event named after it).
set -uo pipefail
bin=${CDT3_BIN:-build/bin}
src=${CDT3_SRC:-.}/algo/plc/tests
[ -x "$bin/cdt3" ] && [ -x "$bin/cdt3-verify" ] || { echo "FAIL: cdt3 or cdt3-verify not built in $bin"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

run() { # file event [message allowed with exit 1]
  local f=$src/$1 ev=$2 name=${1%.poly} refusal=${3:-}
  "$bin/cdt3" mesh "$f" -o "$tmp/$name" -q --stats "$tmp/$name.stats.json" > "$tmp/log" 2>&1
  local rc=$?
  if [ $rc -eq 3 ]; then
    grep -q "$1:[0-9]*: " "$tmp/log" || { echo "FAIL $name: exit 3 without FILE:LINE: $(cat "$tmp/log")"; fail=$((fail + 1)); }
    echo "ok $name: exit 3: $(head -1 "$tmp/log")"
    return
  fi
  if [ $rc -eq 1 ] && [ -n "$refusal" ] && grep -q "$refusal" "$tmp/log" && [ ! -e "$tmp/$name.node" ]; then
    echo "ok $name: exit 1: $(head -1 "$tmp/log")"
    return
  fi
  if [ $rc -ne 0 ]; then echo "FAIL $name: exit $rc: $(cat "$tmp/log")"; fail=$((fail + 1)); return; fi
  local hull=
  grep -q '"carve.no_volume": 1' "$tmp/$name.stats.json" && hull=--hull
  "$bin/cdt3-verify" --plc "$f" "$tmp/$name" $hull --stats "$tmp/$name.stats.json" > "$tmp/v" 2>&1
  if [ $? -ne 0 ] || ! grep -q "^CERTIFIED" "$tmp/v"; then
    echo "FAIL $name: exit 0 but not certified: $(grep -v PASS "$tmp/v" | head -3)"
    fail=$((fail + 1))
    return
  fi
  if [ -n "$ev" ] && ! grep -q "\"$ev\": [1-9]" "$tmp/$name.stats.json"; then
    echo "FAIL $name: certified, but the stats lack event $ev"
    fail=$((fail + 1))
    return
  fi
  echo "ok $name: certified $hull"
}

run issue7_pcbvicebar_jitter.poly plc.merge_unsafe_facets
run issue7_945f_rotate.poly plc.merge_thin_facets
run issue7_degtri_jitter.poly ""
run issue7_945f_jitter.poly "" "enclose no volume"
run issue7_adns2610_jitter.poly "" "fold onto each other"
run issue7_pcbvicebar_fold.off "" "fold onto each other"
# Unperturbed, the fetched bases are invalid PLCs: still a clean exit 3.
for b in openscad/bad-stl-pcbvicebar openscad/issue945f cgal/degtri_sliding openscad/adns2610_dev_circuit_inv; do
  f=${CDT3_SRC:-.}/corpora/fetched/$b.poly
  [ -f "$f" ] || continue
  "$bin/cdt3" mesh "$f" -o "$tmp/base" -q > "$tmp/log" 2>&1
  rc=$?
  if [ $rc -ne 3 ] || ! grep -q "$(basename "$f"):[0-9]*: " "$tmp/log"; then
    echo "FAIL base $b: exit $rc (want 3 with FILE:LINE): $(cat "$tmp/log")"
    fail=$((fail + 1))
  else
    echo "ok base $b: exit 3"
  fi
done
[ $fail -eq 0 ] || { echo "$fail failure(s)"; exit 1; }
echo "all ok"
