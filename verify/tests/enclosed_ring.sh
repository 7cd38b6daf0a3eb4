#!/usr/bin/env bash
# enclosed_ring.sh -- a merged facet group is the union of its facets, not the
# area its outline encloses. post_ring.poly is a box with a square post on its
# top, one solid: the box top is an annulus of 8 triangles around the post's
# footprint, and no facet lies on the footprint (solid on both sides). The
# mesh is cdt3's (of the same solid with points along the box's top edges:
# here segment Steiner points), whose subfaces retriangulate the annulus, so
# every interior edge of the annulus is merged away and the annulus is one
# group whose segments enclose the footprint. Found on perturbed copies of
# openscad/adns2610_dev_circuit_inv (jitter 1.21e-15, seeds 20 and 25): F
# demanded subfaces on the footprint (no tets may reach there otherwise).
#  1. The mesh is CERTIFIED, with the footprint cell out of the group's region.
#  2. With the two mesh faces that span the footprint listed as subfaces (a
#     constraint where the PLC has none, which the enclosed-area rule tiled
#     and accepted) it is rejected by F.
#  3. With the footprint added to the PLC as two facets it is rejected by F.
#  4. With any one .face row dropped it is rejected.
m=post_ring
. "${CDT3_SRC:-.}/verify/tests/lib.sh"
"$V" --plc "$D/$m.poly" "$D/$m" > "$W/out" 2>&1
rc=$?
if [ $rc -eq 0 ] && grep -q '^CERTIFIED' "$W/out" &&
   grep -q 'enclosed_cells_outside_member_facets=1' "$W/out"; then
  pass=$((pass + 1))
else
  echo "FAIL: $m: exit $rc, not certified with one enclosed cell out"; sed 's/^/    /' "$W/out" | head -8
  fails=$((fails + 1))
fi
# 2. the footprint (points 9 10 11 12, z = 1) spanned by mesh faces listed as subfaces
for e in node ele edge; do cp "$D/$m.$e" "$W/s.$e"; done
n=$(awk '!/^#/ && NF{print $1; exit}' "$D/$m.face")
{ echo "$((n + 2)) 1"; awk '!/^#/ && NF' "$D/$m.face" | tail -n +2
  echo "$((n + 1)) 9 10 11 0"; echo "$((n + 2)) 9 11 12 0"; } > "$W/s.face"
want_reject "$m with the footprint's mesh faces as subfaces" "^F FAIL" "$D/$m.poly" "$W/s"
# 3. the footprint as two more facets of the PLC
sed 's/^28 0$/30 0/' "$D/$m.poly" |
  awk 'f == 0 && $0 == "0" {print "1 0"; print "3 9 10 11"; print "1 0"; print "3 9 11 12"; f = 1} {print}' \
  > "$W/p.poly"
if [ "$(grep -cx '1 0' "$W/p.poly")" -ne 30 ]; then
  echo "FAIL: could not build the PLC with the footprint"; fails=$((fails + 1))
else
  want_reject "$m with the footprint as facets" "^F FAIL" "$W/p.poly" "$D/$m"
fi
# 4. any .face row dropped
for e in node ele edge; do cp "$D/$m.$e" "$W/d.$e"; done
for r in $(seq 1 "$n"); do
  awk -v r="$r" '!/^#/ && NF' "$D/$m.face" | tail -n +2 | awk -v r="$r" '$1 != r' > "$W/body"
  { echo "$((n - 1)) 1"; cat "$W/body"; } > "$W/d.face"
  want_reject "$m without .face row $r" "^NOT CERTIFIED" "$D/$m.poly" "$W/d"
done
echo "enclosed_ring: $pass passed, $fails failed"
[ $fails -eq 0 ]
