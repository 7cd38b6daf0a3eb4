#!/usr/bin/env bash
# plc_check.sh -- check P (cdt3-verify --plc-only) on hand-made PLCs: invalid
# ones (crossing facets, a vertex on a facet's interior, a segment through a
# facet, coplanar overlapping facets, T-junctions, a duplicated facet, crossing
# free segments, a point on a facet, a facet folding in its projection) must
# be refused with exit 3 and an INVALID PLC message naming the right two
# elements with their FILE:LINE; valid ones (a vertex 1e-300 or one subnormal
# step off a facet, a warped quad, a wall standing on an in-facet segment,
# repeated vertices, zero-area and collapsed triangles, a free segment) must
# pass; and a full run of cdt3-verify on an invalid PLC exits 3 with no
# CERTIFIED and the certificate saying certified: false.
source "$(dirname "$0")/lib.sh"
# case NAME FILE-CONTENT EXPECTED-RC REGEX...: every regex must match the output
case_() {
  local name=$1 body=$2 want=$3
  shift 3
  local f="$W/$name"
  printf '%s' "$body" >"$f"
  "$V" --plc "$f" --plc-only >"$W/out" 2>&1
  local rc=$? ok=1
  [ "$rc" -eq "$want" ] || ok=0
  for re in "$@"; do grep -qE -- "$re" "$W/out" || ok=0; done
  if [ $ok = 1 ]; then
    pass=$((pass + 1))
    printf '  %-28s exit %d  %s\n' "$name" "$rc" "$(grep -o 'INVALID PLC:.*\|VALID PLC.*' "$W/out" | head -1 | cut -c1-150)"
  else
    fails=$((fails + 1))
    echo "FAIL: $name: exit $rc (want $want), wanted /$*/ in:"
    sed 's/^/    /' "$W/out" | head -12
  fi
}
F="$W/" # file names in messages start with this

# A: a triangle in z = 0 (in the OFF files of 6 points, facet 0 is line 9)
A='0 0 0
4 0 0
0 4 0
'
case_ crossing.off "OFF
6 2 0
${A}1 1 -1
1 1 1
1 -2 0
3 0 1 2
3 3 4 5
" 3 "INVALID PLC: facet 0 \(${F}crossing.off:9\) and facet 1 \(${F}crossing.off:10\) intersect"

case_ vertex_touch.off "OFF
6 2 0
${A}1 1 0
1 2 1
2 1 1
3 0 1 2
3 3 4 5
" 3 "INVALID PLC: facet 1 \(${F}vertex_touch.off:10\) and facet 0 \(${F}vertex_touch.off:9\) intersect: point 3 \(1, 1, 0\) of the first lies on the second"

case_ near_touch.off "OFF
6 2 0
${A}1 1 1e-300
1 2 1
2 1 1
3 0 1 2
3 3 4 5
" 0 "^VALID PLC"

case_ subnormal_above.off "OFF
6 2 0
${A}1 1 4.9406564584124654e-324
1 2 1
2 1 1
3 0 1 2
3 3 4 5
" 0 "^VALID PLC"

case_ subnormal_below.off "OFF
6 2 0
${A}1 1 -4.9406564584124654e-324
1 2 1
2 1 1
3 0 1 2
3 3 4 5
" 3 "INVALID PLC: facet 0 .* and facet 1 .* intersect"

case_ overlap_shared_edge.off "OFF
4 2 0
0 0 0
4 0 0
0 4 0
1 1 0
3 0 1 2
3 0 1 3
" 3 "INVALID PLC: facet 0 \(${F}overlap_shared_edge.off:7\) and facet 1 \(${F}overlap_shared_edge.off:8\) overlap"

case_ overlap_coplanar.off "OFF
6 2 0
${A}1 1 0
3 1 0
1 3 0
3 0 1 2
3 3 4 5
" 3 "INVALID PLC: facet 0 .*:9\) and facet 1 .*:10\) overlap" "split_segments=1"

case_ duplicate_facet.off "OFF
4 3 0
${A}0 0 1
3 0 1 2
3 0 1 3
3 2 1 0
" 3 "INVALID PLC: facet 0 \(${F}duplicate_facet.off:7\) and facet 2 \(${F}duplicate_facet.off:9\) overlap: both hold"

# T-junction: (1,0,0) lies exactly on the edge (0,0,0)-(2,0,0) of facet 0:
# a vertex of it (the edge is two segments), valid
case_ t_junction.off "OFF
5 3 0
0 0 0
2 0 0
1 2 0
1 0 0
1 -1 0
3 0 1 2
3 0 3 4
3 3 1 4
" 0 "^P PASS" "segments=7 " "split_segments=1"
# near it: 1e-12 inside facet 0 is a point in a facet (the edge stays whole)
case_ t_junction_near.off "OFF
5 3 0
0 0 0
2 0 0
1 2 0
1 1e-12 0
1 -1 0
3 0 1 2
3 0 3 4
3 3 1 4
" 3 "INVALID PLC: .*point 3 \(1, 9.99" "split_segments=0"

# a segment (a facet of one 2-corner polygon) through a triangle facet
case_ seg_through.poly "5 3 0 0
1 0 0 0
2 4 0 0
3 0 4 0
4 1 1 -1
5 1 1 1
2
1
3 1 2 3
1
2 4 5
0
" 3 "INVALID PLC: segment 4-5 \(points at ${F}seg_through.poly:5 and ${F}seg_through.poly:6\) meets facet 0 \(${F}seg_through.poly:8\)"

# a segment ending on a facet's interior at a point the facet does not have
case_ seg_end_on_facet.poly "5 3 0 0
1 0 0 0
2 4 0 0
3 0 4 0
4 1 1 0
5 1 1 1
2
1
3 1 2 3
1
2 4 5
0
" 3 "INVALID PLC: point 4 \(${F}seg_end_on_facet.poly:5\) lies in facet 0 \(${F}seg_end_on_facet.poly:8\)"

case_ free_segment_apart.poly "5 3 0 0
1 0 0 0
2 4 0 0
3 0 4 0
4 1 1 1e-9
5 1 1 1
2
1
3 1 2 3
1
2 4 5
0
" 0 "^VALID PLC" "loose_segments=1"

case_ segments_cross.poly "4 3 0 0
1 0 0 0
2 2 2 0
3 0 2 0
4 2 0 0
2
1
2 1 2
1
2 3 4
0
" 3 "INVALID PLC: segment 1-2 .* and segment 3-4 .* intersect"

# an isolated point of the .poly lying on a facet
case_ point_on_facet.poly "4 3 0 0
1 0 0 0
2 4 0 0
3 0 4 0
4 1 1 0
1
1
3 1 2 3
0
" 3 "INVALID PLC: point 4 \(${F}point_on_facet.poly:5\) lies in facet 0 \(${F}point_on_facet.poly:7\)"

# a floor square with two points in it (1-corner polygons) and a wall standing
# on the segment between them: an in-facet constraint, valid; the same wall
# on points the floor does not list: a point in the facet's interior
floor='8 3 0 0
1 0 0 0
2 4 0 0
3 4 4 0
4 0 4 0
5 1 2 0
6 3 2 0
7 3 2 1
8 1 2 1
2
'
case_ wall_in_facet.poly "${floor}3
4 1 2 3 4
1 5
1 6
1
4 5 6 7 8
0
" 0 "^VALID PLC"
case_ wall_not_in_facet.poly "${floor}1
4 1 2 3 4
1
4 5 6 7 8
0
" 3 "INVALID PLC: facet 1 \(${F}wall_not_in_facet.poly:13\) and facet 0 \(${F}wall_not_in_facet.poly:11\) intersect: point 5 \(1, 2, 0\)"

# a floor of two coplanar triangles (the merge rule would join them across
# their diagonal 1-3) and a wall standing on the other diagonal 2-4, across
# 1-3: a merge excuses no contact (cdt3's merge audit keeps the floor apart
# and finds the segments crossing), invalid; likewise with 1-3 also a facet of
# its own (a 2-corner polygon)
merged_floor() { # extra facets
  printf '6 3 0 0\n1 0 0 0\n2 4 0 0\n3 4 4 0\n4 0 4 0\n5 4 0 1\n6 0 4 1\n%s\n1\n3 1 2 3\n1\n3 1 3 4\n1\n4 2 4 6 5\n%s0\n' "$1" "$2"
}
case_ wall_on_merged.poly "$(merged_floor 3 '')" 3 "INVALID PLC: facet [01] .* and facet 2 .* intersect"
case_ wall_on_kept_diagonal.poly "$(merged_floor 4 '1
2 1 3
')" 3 "INVALID PLC: facet [01] .* and facet 2 .* intersect"

# a prism whose bottom edge collapsed (points 0 and 1 coincide): its side
# triangles 0 2 4 and 0 2 5 are nearly coplanar and fold onto each other,
# and the edge 4-5 of the top passes through them; no merge makes that one
# planar facet, facets 3 and 4 intersect
case_ folded_merge.off "OFF
6 9 0
-0.5000000000000004 -0.8660254037844384 0.0
-0.5000000000000004 -0.8660254037844384 0.0
-0.4999999999999998 0.8660254037844387 0.0
0.9998476951563913 0.01745240643728351 1.0
-0.5150380749100538 0.8571673007021126 1.0
-0.5147572528847343 -0.8746197071393955 0.999549645257005
3 0 1 2
3 3 4 5
3 0 2 4
3 0 4 3
3 2 1 5
3 2 5 4
3 1 0 3
3 1 3 5
3 1 0 3
" 3 "INVALID PLC: facet 3 \(${F}folded_merge.off:12\) and facet 4 \(${F}folded_merge.off:13\) intersect"

case_ warped_cube.poly "8 3 0 0
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
5 0 0 1
6 1 0 1
7 1 1 1.000000001
8 0 1 1
6
1
4 1 4 3 2
1
4 5 6 7 8
1
4 1 2 6 5
1
4 2 3 7 6
1
4 3 4 8 7
1
4 4 1 5 8
0
" 0 "^VALID PLC"

# a bowtie facet: its polygon crosses itself
case_ bowtie.poly "4 3 0 0
1 0 0 0
2 1 1 0
3 1 0 0
4 0 1 0
1
1
4 1 2 3 4
0
" 3 "INVALID PLC: in facet 0 \(${F}bowtie.poly:7\), segments .* cross"

# the cube of issue 15: vertex 8 repeats vertex 6; and two zero-area triangles
case_ repeated_vertex.off "OFF
9 12 0
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
1 1 1
3 0 2 1
3 0 3 2
3 4 5 6
3 4 6 7
3 0 1 5
3 0 5 4
3 1 2 8
3 1 8 5
3 2 3 7
3 2 7 6
3 3 0 4
3 3 4 7
" 0 "^VALID PLC" "merged_points=1"

case_ collapsed.off "OFF
5 5 0
0 0 0
1 0 0
0 1 0
0 0 1
0 0 1
3 0 2 1
3 0 1 3
3 1 2 3
3 2 0 3
3 3 4 1
" 0 "^VALID PLC" "merged_points=1 collapsed_polygons=1 zero_area_facets=0 empty_facets=1"

# a triangle whose corners lie on one line is no facet: invalid, as cdt3
# refuses it ("facet 7 has zero area"); one that lost its area to a repeated
# point (a quad whose corners 2 and 5 coincide) is dropped, as cdt3 drops it,
# and the long edge 0-1 then is no segment: valid
# the two cases share five points and the six facets around point 2 (1, 0, 0)
za_pts='0 0 0
2 0 0
1 0 0
1 2 0
1 1 2
'
za_fan='3 0 2 3
3 2 1 3
3 0 4 2
3 2 4 1
3 0 3 4
3 1 4 3
'
case_ zero_area.off "OFF
5 7 0
${za_pts}${za_fan}3 0 1 2
" 3 "INVALID PLC: facet 6 \(${F}zero_area.off:14\) has no area: its corners lie on one line" "zero_area_facets=1"
case_ zero_area_collapsed.off "OFF
6 7 0
${za_pts}1 0 0
${za_fan}4 0 2 5 1
" 0 "^VALID PLC" "merged_points=1 collapsed_polygons=0 zero_area_facets=1"
case_ zero_area_t_junction.off "OFF
5 5 0
0 0 0
2 0 0
0 2 0
0 0 2
1 0 0
3 0 2 1
3 0 1 3
3 1 2 3
3 2 0 3
3 0 4 1
" 3 "INVALID PLC: facet 4 \(${F}zero_area_t_junction.off:12\) has no area"

# a sliver triangle 6 4 0 whose corner 6 lies, within the rounding of its
# coordinates, on its own edge 4-0 (points 0 and 2 coincide): 6 becomes a
# vertex of that edge elsewhere, and the sliver passes through it twice
case_ twice_within_rounding.off "OFF
7 10 0
-0.4999999999999998 0.8660254037844387 0.0
-0.5000000000000004 -0.8660254037844384 0.0
-0.4999999999999998 0.8660254037844387 0.0
0.9998476951563913 0.01745240643728351 1.0
-0.5150380749100538 0.8571673007021126 1.0
-0.4848096202463376 -0.8746197071393955 1.0
-0.5071911171400559 0.8617895120705923 0.47819399644354693
3 0 1 2
3 3 4 5
3 2 6 0
3 0 4 3
3 2 1 5
3 4 6 5
3 1 0 3
3 1 3 5
3 6 4 0
3 6 2 5
" 3 "INVALID PLC: facet 8 \(${F}twice_within_rounding.off:18\) passes through point 6 .* twice"

# many violations: the one reported and the counts do not depend on --threads
{
  echo OFF
  echo "1200 400 0"
  for i in $(seq 0 199); do
    x=$((i * 3))
    printf '%d 0 0\n%d 0 0\n%d 2 0\n' $x $((x + 2)) $x         # in z = 0
    printf '%d.5 0.5 -1\n%d.5 0.5 1\n%d.5 0.5 0\n' $x $x $((x + 1)) # through it
  done
  for i in $(seq 0 199); do
    v=$((i * 6))
    printf '3 %d %d %d\n3 %d %d %d\n' $v $((v + 1)) $((v + 2)) $((v + 3)) $((v + 4)) $((v + 5))
  done
} >"$W/many.off"
"$V" --plc "$W/many.off" --plc-only --threads 1 >"$W/t1" 2>&1
r1=$?
"$V" --plc "$W/many.off" --plc-only --threads 2 >"$W/t2" 2>&1
r2=$?
if [ $r1 = 3 ] && [ $r2 = 3 ] && cmp -s "$W/t1" "$W/t2" && grep -q "^P FAIL 200 violations; first: INVALID PLC: facet [01] " "$W/t1"; then
  pass=$((pass + 1))
else
  fails=$((fails + 1))
  echo "FAIL: --threads 1 and 2 differ or miss the 200 crossings (exit $r1, $r2):"
  diff "$W/t1" "$W/t2" | head -5
  head -3 "$W/t1"
fi

# a whole run on an invalid PLC: no certificate, exit 3
printf '4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n' >"$W/tet.node"
printf '1 4 0\n1 1 2 3 4\n' >"$W/tet.ele"
cp "$W/crossing.off" "$W/bad.off"
"$V" --plc "$W/bad.off" "$W/tet" --json "$W/cert.json" >"$W/out" 2>&1
rc=$?
if [ $rc = 3 ] && grep -q "^P FAIL" "$W/out" && ! grep -q "^CERTIFIED" "$W/out" &&
   grep -q "^cdt3-verify: INVALID PLC: facet 0" "$W/out" && grep -q '"certified": false' "$W/cert.json" &&
   grep -q '^V SKIP (P failed)' "$W/out"; then
  pass=$((pass + 1))
else
  fails=$((fails + 1))
  echo "FAIL: full run on an invalid PLC: exit $rc"
  sed 's/^/    /' "$W/out" | head -12
fi
echo "$pass passed, $fails failed"
[ $fails = 0 ]
