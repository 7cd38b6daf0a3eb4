#!/usr/bin/env bash
# open_faces.sh -- a subface whose three vertices are all facet Steiner points
# takes its facet from a neighbouring subface. slab_open is cdt3's mesh of
# slab_stack_10_thin (corpora/generate) jittered by 4.5e-7 (seed 32), meshed
# with phase 3's split points at 0.4 of their edges instead of the midpoint.
# Its level facet 9 has no subface whose vertices name the facet alone: each
# one touching the boundary has a segment point or corner that a side wall
# shares, so it is located by its centroid, and .face row 561 (points 140,
# 208, 209, all facet Steiner points) is reached only across those. F used to
# spread attributions from the faces named by their vertices only, and
# rejected the mesh ("no neighbouring subface tells its facet").
#  1. The mesh is CERTIFIED, one face attributed across located faces.
#  2. With row 561 or any of its three neighbours (555, 560, 563) dropped it
#     is rejected.
m=slab_open
. "${CDT3_SRC:-.}/verify/tests/lib.sh"
"$V" --plc "$D/$m.poly" "$D/$m" > "$W/out" 2>&1
rc=$?
if [ $rc -eq 0 ] && grep -q '^CERTIFIED' "$W/out" && grep -q 'attributed_across_located_faces=1' "$W/out"; then
  pass=$((pass + 1))
else
  echo "FAIL: $m: exit $rc, not certified with one face attributed across located faces"
  sed 's/^/    /' "$W/out" | head -8
  fails=$((fails + 1))
fi
n=$(awk '!/^#/ && NF{print $1; exit}' "$D/$m.face")
for e in node ele edge; do cp "$D/$m.$e" "$W/d.$e"; done
for r in 561 555 560 563; do
  awk '!/^#/ && NF' "$D/$m.face" | tail -n +2 | awk -v r="$r" '$1 != r' > "$W/body"
  { echo "$((n - 1)) 1"; cat "$W/body"; } > "$W/d.face"
  want_reject "$m without .face row $r" "^NOT CERTIFIED" "$D/$m.poly" "$W/d"
done
echo "open_faces: $pass passed, $fails failed"
[ $fails -eq 0 ]
