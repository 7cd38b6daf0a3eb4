#!/usr/bin/env bash
# issue7.sh -- two verifier limits met by cdt3's meshes of perturbed nearly
# invalid models (issue 7).
#
# 1. Hull mode on flat PLCs: meshes of the convex hull
# of points within 1e-14 of one plane, whose facets (merged by the mesher) are
# tiled by a mix of the flat tets' up- and down-facing hull faces, or leave a
# hull face in a pocket of a non-convex facet. Neither the six older subsets
# of hull faces nor `all of them` tile those facets; the subset grown from the
# faces that must be used (flat_fan5) and the up/down faces inside the
# facet's region (flat_pocket6) do. Both fixtures are cdt3's output for the
# fuzzer's minimized reproducers (scripts/fuzz on bad-stl-pcbvicebar). They
# must be CERTIFIED; and with every .face row at one vertex dropped (no
# subset can tile the facet there) each must be rejected by F.
. "${CDT3_SRC:-.}/verify/tests/lib.sh"
for m in flat_fan5 flat_pocket6; do
  "$V" --plc "$D/$m.poly" "$D/$m" --hull > "$W/out" 2>&1
  rc=$?
  if [ $rc -eq 0 ] && grep -q '^CERTIFIED' "$W/out"; then
    pass=$((pass + 1))
  else
    echo "FAIL: $m: exit $rc, not certified"; sed 's/^/    /' "$W/out" | head -8; fails=$((fails + 1))
  fi
  np=$(awk '!/^#/ && NF{print $1; exit}' "$D/$m.node")
  for v in $(seq 1 "$np"); do
    for e in node ele edge; do cp "$D/$m.$e" "$W/m.$e"; done
    awk -v r="$v" 'NR>1 && !($2==r||$3==r||$4==r)' "$D/$m.face" > "$W/body"
    { echo "$(grep -c . "$W/body") 1"; cat "$W/body"; } > "$W/m.face"
    want_reject "$m without the .face rows at vertex $v" "^F FAIL" "$D/$m.poly" "$W/m" --hull
  done
done

# 2. Segments within 1e-14 of one another (issue1580-back-to-back2 jittered by
# 9e-15: zero-area triangles along one line), far below --tol: every walk can
# take the others' Steiner points, and three segments share two points, which
# the nearest-line owner of the second pass does not untangle. The .edge rows
# (cdt3's subsegments) give one chain per segment with no point shared: the
# listed-edges pass certifies it. Each of its Steiner points near the others
# moved 3e-11 (> --tol here, 6.9e-12) along x: rejected (T, D or F).
m=near_segs
"$V" --plc "$D/$m.poly" "$D/$m" > "$W/out" 2>&1
rc=$?
if [ $rc -eq 0 ] && grep -q '^CERTIFIED' "$W/out" && grep -q 'listed_edges_only=yes' "$W/out"; then
  pass=$((pass + 1))
else
  echo "FAIL: $m: exit $rc, not certified by the listed-edges pass"; sed 's/^/    /' "$W/out" | head -8; fails=$((fails + 1))
fi
for e in ele face edge; do cp "$D/$m.$e" "$W/n.$e"; done
for p in 10 11 13; do
  awk -v P=$p 'BEGIN { OFMT = "%.17g"; CONVFMT = "%.17g" } !/^#/ && $1 == P && NF >= 4 { $2 = $2 + 3e-11 } { print }' \
    "$D/$m.node" > "$W/n.node"
  want_reject "$m with point $p moved 3e-11" "^NOT CERTIFIED" "$D/$m.poly" "$W/n"
done
echo "issue7: $pass passed, $fails failed"
[ $fails -eq 0 ]
