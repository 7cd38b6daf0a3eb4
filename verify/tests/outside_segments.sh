#!/usr/bin/env bash
# outside_segments.sh -- check S on segments absent from a carved mesh. A PLC
# segment may be missing only where no point of it lies in the closure of the
# meshed domain (it meets no closed tet, exactly), and F must then find the
# facet cells beside it absent with the regions on both sides outside.
#  1. A cube (one corner repeated) and a triangle floating outside it: cdt3's
#     carved mesh is CERTIFIED with outside=3, with claims and without.
#  2. The same PLC meshed with --keep-hull: CERTIFIED in hull mode, outside=0.
#  3. The floating triangle inside a cube-shaped volume hole of a larger cube:
#     CERTIFIED (the triangle's ray meets the hole's patch from inside);
#     against the PLC without the hole point: REJECTED.
#  4. A free segment (a 2-corner polygon facet) outside the cube: CERTIFIED,
#     outside=1. The same segment inside the cube, absent from the mesh (the
#     mesh of the cube with its two endpoints only): REJECTED by S.
#  5. A fin standing outside on a line across the cube's top face (an in-facet
#     segment of the top facet): the mesh of the cube without the fin, whose
#     top face is not split along the line, is REJECTED by S naming that
#     segment, with claims and without. cdt3's own mesh of the fin PLC is
#     CERTIFIED (outside=3: the fin's sides meet the cube only at their ends,
#     mesh vertices, outside every tet there; its top edge meets no tet).
#  6. A triangle hanging from the cube's corner (0,0,0), outside it: cdt3's
#     mesh CERTIFIED, outside=3. Segments absent from the cube's mesh that end
#     at its vertices: through the cube from a corner to an inner point, the
#     space diagonal (both ends corners), a diagonal of the bottom face (on
#     the plane of the faces there, in their closed cones): REJECTED by S.
#  7. Two of the structural fuzzer's PLCs with fins and triangles hanging
#     outside the domain from its vertices and edges (data/fins_*.off), where
#     the absent cells' sheet sides join boundary patches (a patch whose
#     union-find root was a sheet side, an overrun before): cdt3's meshes
#     CERTIFIED (fins_model2's T-junction, written rounded, splits its
#     segment: split_segments=1).
#  8. The fuzzer's prism with an edge collapsed (two coincident corners) and
#     a sliver facet whose exact normal has a zero x component and whose
#     rounded Newell normal is zero (data/sliver_prism.off): F projects the
#     facet on the plane of the exact normal's largest component (it was
#     projected on (y,z), where it is a line: "region is ill-defined"); two
#     segments hang outside the domain: cdt3's mesh CERTIFIED, outside=2.
#     (Point 6, the rounded midpoint of edge 1-5 in the fuzz case, is moved
#     3 ulps in x, which leaves the facets' x normal components as they
#     were: as the rounding of a point of 1-5 it would make the sliver
#     facet 8 pass through it twice, which cdt3 refuses.)
#  9. Merges that make no planar region, outside the domain: the structural
#     fuzzer's model2 with a T-junction that misses its segment after a
#     rigid motion (data/unsafe_merge_model2.off): the split triangle's two
#     halves and the unsplit neighbour overlap in the projection of the
#     nearly coplanar fan around them, so cdt3 keeps the three apart (a
#     warning says so); the fan lies outside the carved domain, so their
#     segments have no chain. Without claims the verifier must not join
#     those members either (outside_unsafe_merges=3, the segments outside, as
#     with claims: it joined them and rejected the mesh before). The mesh
#     with a tet deleted (a hole) and with a subface row dropped: REJECTED,
#     with claims and without.
# 10. Open surfaces with a T-junction: a point exactly inside a segment of
#     one triangle splits it, but a sliver gap elsewhere leaves the surface
#     open (data/tjunction_gap_schoenhardt.off; and a cube with its top
#     missing and a T-junction on its front): cdt3 keeps the convex hull
#     (carve.no_volume), which is CERTIFIED in --hull mode with claims and
#     without, and REJECTED as a carved mesh (its hull faces lie on no
#     facet: the facets enclose no volume, so a carved mesh would be empty).
#     The hull mesh with a subface row dropped: REJECTED in --hull mode.
# 11. A merge that makes no planar region, inside the mesh: five triangles of
#     the structural fuzzer's rotated donut (data/unsafe_merge_hull.off): a
#     quad whose diagonal was split at a point 1.3e-11 of its length off it
#     (so the segment of the triangle across it runs through the split
#     halves in projection: cdt3 keeps the halves apart), and a nearly
#     coplanar quad cdt3 merges; an open surface, so the hull is kept. Both
#     merges' chains are mesh edges. Without claims F must join the second
#     quad and not the halves (mergeable_chains_kept_unsafe=1; it joined
#     both or neither and rejected the mesh before). A subface row dropped:
#     REJECTED, with claims and without.
# 12. A mesher that merges such members anyway: the perturbed fuzzer's
#     rotated orthogonal_6_irregular (data/unsafe_merged_classic.poly), whose
#     merged pairs the audit finds unsafe by its polygon-box rule, meshed by
#     the classic algorithm, which merges them; its merged facets cut their
#     segments' corners, which then meet no closed tet: the merged reading,
#     tried first, certifies it without claims (taken outside, the cells
#     beside those segments would be tiled). CERTIFIED with claims and
#     without, no outside_unsafe_merges.
. "${CDT3_SRC:-.}/verify/tests/lib.sh"
M="${CDT3_BIN:?}/cdt3"
[ -x "$M" ] || { echo "cdt3 not built"; exit 1; }

# want_cert LABEL PATTERN PLC PREFIX [ARGS...]: CERTIFIED, exit 0, PATTERN in the output
want_cert() {
  local label=$1 pat=$2
  shift 2
  "$V" --plc "$@" > "$W/out" 2>&1
  local rc=$?
  if [ $rc -eq 0 ] && grep -q '^CERTIFIED' "$W/out" && grep -q "$pat" "$W/out"; then
    pass=$((pass + 1))
  else
    echo "FAIL: $label: exit $rc (want 0, CERTIFIED, $pat)"; sed 's/^/    /' "$W/out" | head -10
    fails=$((fails + 1))
  fi
}
mesh() { # mesh PLC PREFIX [ARGS...]
  local plc=$1 out=$2
  shift 2
  if ! "$M" mesh "$plc" -o "$out" -q "$@" > "$W/mesh.out" 2>&1; then
    echo "FAIL: cdt3 mesh $plc $*"; sed 's/^/    /' "$W/mesh.out" | head -5
    fails=$((fails + 1))
    return 1
  fi
}
# has_edge PREFIX X Y (.node ids, 1-based as cdt3 writes them): whether XY is a tet edge
has_edge() {
  awk -v x="$2" -v y="$3" '!/^#/ && NF && n++ { c = 0
      for (i = 2; i <= 5; i++) c += ($i == x) + ($i == y)
      if (c == 2) f = 1 } END { exit !f }' "$1.ele"
}

# 1. the fuzzer's case: a cube with a doubled vertex and a detached triangle
cat > "$W/float.off" <<'EOFF'
OFF
11 11 0
1.0 0.0 0.0
0.0 1.0 0.0
1.0 1.0 1.0
1.0 1.0 0.0
1.0 1.0 0.0
2.0 1.0 1.0
2.0 2.0 1.0
1.0 2.0 1.0
1.0 2.0 0.0
2.0 2.0 0.0
1.0 0.623107247999737 -0.00020160320249337308
3 6 8 7
3 9 5 4
3 6 2 5
3 7 3 2
3 8 6 9
3 2 4 5
3 5 9 6
3 2 6 7
3 3 7 8
3 4 8 9
3 10 0 1
EOFF
if mesh "$W/float.off" "$W/float"; then
  want_cert "floating triangle" 'outside=3 ' "$W/float.off" "$W/float"
  want_cert "floating triangle, no claims" 'outside=3 ' "$W/float.off" "$W/float" --ignore-claims
fi
# 2. hull mode: the triangle is inside the hull, its segments are chains
if mesh "$W/float.off" "$W/floath" --keep-hull; then
  want_cert "floating triangle, hull" 'outside=0 ' "$W/float.off" "$W/floath" --hull
  want_reject "floating triangle's hull mesh, carved" '^F FAIL' "$W/float.off" "$W/floath"
fi

# cube [0,2]^3 as .poly facets over points 1..8 (then the extra points)
cube_pts='0 0 0
2 0 0
2 2 0
0 2 0
0 0 2
2 0 2
2 2 2
0 2 2'
cube_facets='1 0
4 1 4 3 2
1 0
4 5 6 7 8
1 0
4 1 2 6 5
1 0
4 2 3 7 6
1 0
4 3 4 8 7
1 0
4 4 1 5 8'
# poly FILE NEXTRA_FACETS EXTRA_POINTS EXTRA_FACETS [HOLES]
poly() {
  local n=$(( 8 + $(printf '%s\n' "$3" | grep -c .) ))
  { echo "$n 3 0 0"
    printf '%s\n%s\n' "$cube_pts" "$3" | grep . | awk '{print NR, $0}'
    echo "$((6 + $2)) 0"; echo "$cube_facets"; [ -n "$4" ] && echo "$4"
    if [ -n "${5:-}" ]; then echo 1; echo "1 $5"; else echo 0; fi; } > "$1"
}

# 3. the triangle in a volume hole: an outer cube [-2,4]^3 around the cube
big='-2 -2 -2
4 -2 -2
4 4 -2
-2 4 -2
-2 -2 4
4 -2 4
4 4 4
-2 4 4
0.2 0.2 0.5
1.6 0.4 0.6
0.7 1.5 1.4'
bigf='1 0
4 9 12 11 10
1 0
4 13 14 15 16
1 0
4 9 10 14 13
1 0
4 10 11 15 14
1 0
4 11 12 16 15
1 0
4 12 9 13 16
1 0
3 17 18 19'
poly "$W/hole.poly" 7 "$big" "$bigf" "1.9 1.9 1.9"
if mesh "$W/hole.poly" "$W/hole"; then
  want_cert "floating triangle in a volume hole" 'outside=3 ' "$W/hole.poly" "$W/hole"
  want_cert "floating triangle in a volume hole, no claims" 'outside=3 ' "$W/hole.poly" "$W/hole" --ignore-claims
  # without the hole point the region around the triangle is enclosed: not certified
  poly "$W/nohole.poly" 7 "$big" "$bigf"
  want_reject "floating triangle in an unmeshed enclosed region" 'holds no hole point' \
    "$W/nohole.poly" "$W/hole"
fi

# 4. free segments: outside (points 9, 10) certified; inside (11, 12) absent rejected
poly "$W/fso.poly" 1 '3 0.5 0.5
3.5 1.5 1.5' '1 0
2 9 10'
if mesh "$W/fso.poly" "$W/fso"; then
  want_cert "free segment outside" 'outside=1 ' "$W/fso.poly" "$W/fso"
  want_cert "free segment outside, no claims" 'outside=1 ' "$W/fso.poly" "$W/fso" --ignore-claims
fi
inpts='0.5 0.5 0.5
1.5 1.5 1.5
1 1 1.05'
poly "$W/pts.poly" 0 "$inpts" ''
poly "$W/fsi.poly" 1 "$inpts" '1 0
2 9 10'
if mesh "$W/pts.poly" "$W/pts"; then
  if has_edge "$W/pts" 9 10; then
    echo "FAIL: the mesh of the cube with two points has their edge: no test of an absent inside segment"
    fails=$((fails + 1))
  else
    want_cert "cube with two inner points" 'outside=0 ' "$W/pts.poly" "$W/pts"
    want_reject "free segment inside, absent" '^S FAIL.*meets the closed mesh' "$W/fsi.poly" "$W/pts"
    want_reject "free segment inside, absent, no claims" '^S FAIL.*not a chain of mesh edges' \
      "$W/fsi.poly" "$W/pts" --ignore-claims
  fi
fi

# 5. a fin on the line (0.6, 0, 2) - (1.2, 2, 2) across the top face, standing
#    outside (up to z = 3); the top facet holds the line as a 2-corner polygon
#    and its end points, which split the sides y = 0 and y = 2, and a point
#    near the line's middle (so that the top face's Delaunay triangulation
#    does not hold the line). Without the
#    fin the top facet is the same hexagon without the line (facets numbered
#    alike, so cdt3's claims on it name the same facets).
# finpoly FILE NFACETS [FIN_FACET]
finpoly() {
  { echo "13 3 0 0"
    printf '%s\n%s\n' "$cube_pts" '0.6 0 2
1.2 2 2
1.2 2 3
0.6 0 3
0.95 1 2' | awk '{print NR, $0}'
    echo "$2 0"
    printf '%s\n' '1 0' '4 1 4 3 2' '1 0' '5 1 2 6 9 5' '1 0' '4 2 3 7 6' '1 0' '5 3 4 8 10 7' \
      '1 0' '4 4 1 5 8'
    if [ -n "${3:-}" ]; then printf '%s\n' '3 0' '6 5 9 6 7 10 8' '1 13' '2 9 10' '1 0' "$3"
    else printf '%s\n' '2 0' '6 5 9 6 7 10 8' '1 13'; fi
    echo 0; } > "$1"
}
finpoly "$W/fin.poly" 7 '4 9 10 11 12'
finpoly "$W/nofin.poly" 6
if "$V" --plc "$W/fin.poly" --plc-only -q > "$W/out" 2>&1 &&
   "$V" --plc "$W/nofin.poly" --plc-only -q > "$W/out2" 2>&1; then
  if mesh "$W/nofin.poly" "$W/nofin"; then
    if has_edge "$W/nofin" 9 10; then
      echo "FAIL: the mesh of the cube without the fin splits the top face along the line anyway"
      fails=$((fails + 1))
    else
      want_reject "fin's line not in the mesh" \
        '^S FAIL.*segment 9 (0.59999999999999998, 0, 2) - 10 (1.2, 2, 2) is not a chain of mesh edges and the claims do not merge its facets (it meets the closed mesh)' \
        "$W/fin.poly" "$W/nofin"
      want_reject "fin's line not in the mesh, no claims" \
        '^S FAIL.*segment 9 (0.59999999999999998, 0, 2) - 10 (1.2, 2, 2) is not a chain' \
        "$W/fin.poly" "$W/nofin" --ignore-claims
    fi
  fi
  if mesh "$W/fin.poly" "$W/finm"; then
    want_cert "cdt3's mesh of the fin" 'outside=3 ' "$W/fin.poly" "$W/finm"
    want_cert "cdt3's mesh of the fin, no claims" 'outside=3 ' "$W/fin.poly" "$W/finm" --ignore-claims
  fi
else
  echo "FAIL: the fin PLCs are not valid"; cat "$W/out" "$W/out2" | head -5; fails=$((fails + 1))
fi

# 6. a triangle hanging from the corner 1 (0,0,0) outside the cube
poly "$W/corner.poly" 1 '-1 -2 1
-2 -1 1' '1 0
3 1 9 10'
if mesh "$W/corner.poly" "$W/corner"; then
  want_cert "triangle hanging from a corner" 'outside=3 ' "$W/corner.poly" "$W/corner"
  want_cert "triangle hanging from a corner, no claims" 'outside=3 ' "$W/corner.poly" "$W/corner" \
    --ignore-claims
fi
# segments from the cube's corners, absent from the mesh of the cube and an
# inner points 9 and 10 (beside segment 1-9, so that it is no Delaunay edge); each end a mesh vertex, each passing through a tet at an end
# or lying in the closed cone of one there
inner='1.9 1.8 1.7
0.95 0.92 0.83'
poly "$W/cpt.poly" 2 "$inner" '1 0
1 9
1 0
1 10'
# sega FILE A B: the cube, points 9, 10 and the segment A-B (a 2-corner polygon)
sega() { poly "$1" 2 "$inner" "1 0
2 $2 $3
1 0
1 10"; }
if mesh "$W/cpt.poly" "$W/cpt"; then
  sega "$W/through.poly" 1 9
  has_edge "$W/cpt" 1 9 && { echo "FAIL: the mesh has edge 1-9: no test"; fails=$((fails + 1)); }
  want_reject "segment from a corner through the cube" '^S FAIL.*segment 1 (0, 0, 0) - 9 (1.8999999999999999, 1.8, 1.7) is not a chain.*meets the closed mesh' \
    "$W/through.poly" "$W/cpt"
  want_reject "segment from a corner through the cube, no claims" '^S FAIL.*segment 1 (0, 0, 0) - 9 (1.8999999999999999, 1.8, 1.7) is not a chain' \
    "$W/through.poly" "$W/cpt" --ignore-claims
  for d in '1 7' '2 8' '3 5' '4 6' '1 3' '2 4'; do
    set -- $d
    has_edge "$W/cpt" "$1" "$2" && continue
    sega "$W/diag.poly" "$1" "$2"
    want_reject "segment $1-$2 between corners, absent" "^S FAIL.*segment $1 .* - $2 .* is not a chain.*meets the closed mesh" \
      "$W/diag.poly" "$W/cpt"
    want_reject "segment $1-$2 between corners, absent, no claims" "^S FAIL.*segment $1 .* - $2 .* is not a chain" \
      "$W/diag.poly" "$W/cpt" --ignore-claims
  done
fi

# 7. the fuzzer's fins
# (fins_model2's hanging triangle was cut off by a T-junction written with
# rounded coordinates: that point now splits the segment, which is then a
# chain of the mesh; the certificate must still hold)
for f in fins_cubes fins_model2; do
  want='outside=[1-9]'
  [ $f = fins_model2 ] && want='split_segments=1$'
  if mesh "$D/$f.off" "$W/$f"; then
    want_cert "$f" "$want" "$D/$f.off" "$W/$f"
    want_cert "$f, no claims" "$want" "$D/$f.off" "$W/$f" --ignore-claims
  fi
done
# 8. the sliver facet's projection
if mesh "$D/sliver_prism.off" "$W/sliver"; then
  want_cert "sliver facet" 'outside=2 ' "$D/sliver_prism.off" "$W/sliver"
  want_cert "sliver facet, no claims" 'outside=2 ' "$D/sliver_prism.off" "$W/sliver" --ignore-claims
fi
# mesh_w PLC PREFIX [ARGS...]: mesh, keeping the warnings in $W/mesh.out
mesh_w() {
  local plc=$1 out=$2
  shift 2
  if ! "$M" mesh "$plc" -o "$out" "$@" > "$W/mesh.out" 2>&1; then
    echo "FAIL: cdt3 mesh $plc $*"; sed 's/^/    /' "$W/mesh.out" | head -5
    fails=$((fails + 1))
    return 1
  fi
}
# drop_face PREFIX OUT: OUT.* = PREFIX.* without the first .face row (and,
# in the claims, without its claim, the later rows renumbered)
drop_face() {
  for e in node ele edge; do [ -f "$1.$e" ] && cp "$1.$e" "$2.$e"; done
  awk 'NR == 1 { $1 = $1 - 1; print; next } /^#/ || !NF { print; next } !done { done = 1; next } { print }' \
    "$1.face" > "$2.face"
  [ -f "$1.claims" ] || return 0
  awk '/^#/ || !NF { print; next }
       !hd { hd = 1; ns = $1; nf = $2; print ns, nf - 1; next }
       ns > 0 { ns--; print; next }
       nf > 0 { nf--; if ($1 != 1) print $1 - 1, $2; next }
       { print }' "$1.claims" > "$2.claims"
}
# drop_tet PREFIX OUT: OUT.* = PREFIX.* without the last tet row
drop_tet() {
  for e in node face edge claims; do [ -f "$1.$e" ] && cp "$1.$e" "$2.$e"; done
  awk 'NR == 1 { n = $1; $1 = $1 - 1; print; next } /^#/ || !NF { print; next } { if (++k < n) print }' \
    "$1.ele" > "$2.ele"
}

# 9. merges that make no planar region, outside the domain
if mesh_w "$D/unsafe_merge_model2.off" "$W/um"; then
  grep -q 'not merged: merged with nearly coplanar neighbours' "$W/mesh.out" ||
    { echo "FAIL: model2: no warning about the members kept apart"; fails=$((fails + 1)); }
  want_cert "unsafe merge outside" 'outside=18 ' "$D/unsafe_merge_model2.off" "$W/um"
  want_cert "unsafe merge outside, no claims" 'outside_unsafe_merges=3' "$D/unsafe_merge_model2.off" "$W/um" \
    --ignore-claims
  drop_tet "$W/um" "$W/umt"
  want_reject "unsafe merge outside, a tet deleted" 'NOT CERTIFIED' "$D/unsafe_merge_model2.off" "$W/umt"
  want_reject "unsafe merge outside, a tet deleted, no claims" 'NOT CERTIFIED' "$D/unsafe_merge_model2.off" \
    "$W/umt" --ignore-claims
  drop_face "$W/um" "$W/umf"
  want_reject "unsafe merge outside, a subface dropped" 'NOT CERTIFIED' "$D/unsafe_merge_model2.off" "$W/umf"
fi

# 10. open surfaces with a T-junction: the hull kept
tj_open() { # $1 PLC $2 label
  local plc=$1 label=$2
  mesh_w "$plc" "$W/tjo" --stats "$W/tjo.json" || return
  grep -q '"carve.no_volume": *1' "$W/tjo.json" ||
    { echo "FAIL: $label: the hull was not kept (carve.no_volume)"; fails=$((fails + 1)); }
  grep -q 'the segment is split there' "$W/mesh.out" ||
    { echo "FAIL: $label: no T-junction split"; fails=$((fails + 1)); }
  want_cert "$label, hull" 'convex-hull CDT' "$plc" "$W/tjo" --hull
  want_cert "$label, hull, no claims" 'convex-hull CDT' "$plc" "$W/tjo" --hull --ignore-claims
  want_reject "$label, carved" 'claimed to lie on no facet (a boundary face: .* verify such a mesh with --hull)' "$plc" "$W/tjo"
  want_reject "$label, carved, no claims" 'lies on no input facet' "$plc" "$W/tjo" --ignore-claims
  drop_face "$W/tjo" "$W/tjof"
  want_reject "$label, hull, a subface dropped" 'NOT CERTIFIED' "$plc" "$W/tjof" --hull
}
tj_open "$D/tjunction_gap_schoenhardt.off" "schoenhardt T-junction with a gap"
printf 'OFF\n9 11 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n0.5 0 0\n' > "$W/tjcube.off"
printf '3 0 2 1\n3 0 3 2\n3 0 8 5\n3 8 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n' \
  >> "$W/tjcube.off"
tj_open "$W/tjcube.off" "open cube with a T-junction"
# 11. a merge that makes no planar region, inside the mesh (hull mode)
if mesh_w "$D/unsafe_merge_hull.off" "$W/uh" --stats "$W/uh.json"; then
  grep -q 'not merged: merged with nearly coplanar neighbours' "$W/mesh.out" ||
    { echo "FAIL: unsafe merge in the hull: no warning about the halves kept apart"; fails=$((fails + 1)); }
  grep -q '"carve.no_volume": *1' "$W/uh.json" ||
    { echo "FAIL: unsafe merge in the hull: the hull was not kept"; fails=$((fails + 1)); }
  want_cert "unsafe merge in the hull" 'convex-hull CDT' "$D/unsafe_merge_hull.off" "$W/uh" --hull
  want_cert "unsafe merge in the hull, no claims" 'mergeable_chains_kept_unsafe=1' "$D/unsafe_merge_hull.off" \
    "$W/uh" --hull --ignore-claims
  drop_face "$W/uh" "$W/uhf"
  want_reject "unsafe merge in the hull, a subface dropped" 'NOT CERTIFIED' "$D/unsafe_merge_hull.off" "$W/uhf" \
    --hull
  want_reject "unsafe merge in the hull, a subface dropped, no claims" 'NOT CERTIFIED' "$D/unsafe_merge_hull.off" \
    "$W/uhf" --hull --ignore-claims
fi
# 12. a mesher that merges the unsafe members anyway: the merged reading first
if mesh "$D/unsafe_merged_classic.poly" "$W/uc" --algo classic; then
  want_cert "unsafe members merged" 'CERTIFIED' "$D/unsafe_merged_classic.poly" "$W/uc"
  want_cert "unsafe members merged, no claims" 'merged_away=17 ' "$D/unsafe_merged_classic.poly" "$W/uc" \
    --ignore-claims
  if grep -q outside_unsafe_merges "$W/out"; then
    echo "FAIL: unsafe members merged: taken outside"; fails=$((fails + 1))
  fi
fi
echo "outside_segments: $pass passed, $fails failed"
[ "$fails" -eq 0 ]
