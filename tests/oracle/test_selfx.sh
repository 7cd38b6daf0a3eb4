#!/usr/bin/env bash
# test_selfx.sh -- the oracle cgal-selfx decides small surfaces as CGAL's
# self-intersection test does, after merging coincident points and splitting
# triangles at points exactly inside their edges:
#   a tetrahedron; the cube with a repeated vertex; three triangles on one
#   edge; a T-junction                                                          none
#   a triangle piercing a tetrahedron; a repeated face; a flipped repeated face;
#   a T-junction folded onto its neighbour; a flipped copy of half a triangle
#   split at a rounded T-junction; a vertex 1e-12 off an edge, on the
#   face; a vertex on another face; two coplanar overlapping triangles;
#   a triangle with collinear corners                                           intersect
set -u
X=$CDT3_BIN/cgal-selfx
[ -x "$X" ] || { echo "SKIP: no $X"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
tet='0 0 0
1 0 0
0 1 0
0 0 1'
tetf='3 0 2 1
3 0 1 3
3 1 2 3
3 0 3 2'
case_() { # NAME WANT(0|1) OFF-TEXT
  printf '%s\n' "$3" >"$work/$1.off"
  local rc=0 out
  out=$("$X" "$work/$1.off" 2>&1) || rc=$?
  if [ "$rc" = "$2" ]; then echo "ok: $1: $out"; else echo "FAILED: $1: want exit $2, got $rc: $out"; fail=1; fi
}
case_ tetra 0 "OFF
4 4 0
$tet
$tetf"
/usr/bin/python3 "$CDT3_SRC/corpora/gen/surfaces.py" cube_dup "$work/cube_dup.off"
rc=0; out=$("$X" "$work/cube_dup.off") || rc=$?
[ $rc = 0 ] && echo "ok: cube_dup: $out" || { echo "FAILED: cube_dup: exit $rc: $out"; fail=1; }
case_ fins 0 "OFF
5 3 0
0 0 0
0 0 1
1 0 0
-1 1 0
-1 -1 0
3 0 1 2
3 0 1 3
3 0 1 4"
case_ pierce 1 "OFF
7 5 0
$tet
0.2 0.2 -1
0.3 0.2 2
0.2 0.4 2
$tetf
3 4 5 6"
case_ repeated_face 1 "OFF
4 5 0
$tet
$tetf
3 0 2 1"
case_ flipped_face 1 "OFF
4 5 0
$tet
$tetf
3 0 1 2"
# a T-junction: point 4 exactly inside edge 0-1 of triangle 0 splits it
case_ tjunction 0 "OFF
5 3 0
0 0 0
2 0 0
1 1 0
1 -1 0
1 0 0
3 0 1 2
3 0 4 3
3 4 1 3"
# the same, the split halves folded onto triangle 0 (coplanar, one side)
case_ tjunction_fold 1 "OFF
5 3 0
0 0 0
2 0 0
1 1 0
1 0.5 0
1 0 0
3 0 1 2
3 0 4 3
3 4 1 3"
# a triangle whose edge 1-2 passes through point 3 (its rounded midpoint, 9.8e-17
# off the edge and 7e-17 off the plane) and a flipped copy of its half 3 2 0: the
# split triangle is the fan 2 3 0 + 3 1 0 from the opposite corner, whose first
# triangle the copy repeats (a fan from the centroid would tilt it away)
case_ tjunction_half_copy 1 "OFF
4 2 0
-0.26984175552606193 3.0289703379322184 3.1469862164210634
-0.6714218513129462 3.1954658771849713 2.2923479014417194
-0.4649074794607042 2.2497642151928825 2.616639121162321
-0.5681646653868253 2.722615046188927 2.45449351130202
3 2 1 0
3 3 2 0"
# point 4 1e-12 inside triangle 0, off its edge: no T-junction, a vertex on a face
case_ tjunction_near 1 "OFF
5 3 0
0 0 0
2 0 0
1 1 0
1 -1 0
1 1e-12 0
3 0 1 2
3 0 4 3
3 4 1 3"
case_ vertex_on_face 1 "OFF
7 5 0
$tet
0.2 0.2 0
0.2 0.3 -1
0.3 0.2 -1
$tetf
3 4 5 6"
case_ coplanar_overlap 1 "OFF
6 2 0
0 0 0
2 0 0
0 2 0
0.5 0.5 0
3 0.5 0
0.5 3 0
3 0 1 2
3 3 4 5"
case_ collinear 1 "OFF
7 5 0
$tet
5 5 5
6 6 6
7 7 7
$tetf
3 4 5 6"
exit $fail
