#!/usr/bin/env bash
# messy.sh -- duplicates, one rule everywhere: points with identical
# coordinates are one point, what collapses then is dropped with one warning,
# and the rest is meshed and certified:
#   the unit cube whose vertex 6 is repeated (two faces use the copy)   0 Steiner points, one warning
#   UV spheres (16 x 8, 64 x 32) whose poles are repeated per meridian   the collapsed triangles counted, 0 Steiner
#   a face naming one vertex twice (OFF "3 4 4 5")                       exit 3 (a malformed record)
#   a pinched .poly polygon (it passes twice through one point)          its loops, the spike a segment
#   a triangle with three distinct collinear corners                     exit 3, the point on the segment named
#   a twisted prism with an edge collapsed (two triangles dropped)       exit 3, the crossing facets named
# and the merge rule never changes the verdict on the input facets:
#   a tetrahedron 9e-9 thin (its top pair and bottom pair are each coplanar
#   within the merge tolerance; merged, the two facets would cross)      kept apart, certified
#   a point exactly on an edge of a sliver that merging would hide       split there; exit 3, the crossing named
# T-junctions (a point exactly inside a segment splits it):
#   a cube with one triangle split at the exact midpoint of an edge     certified, one warning
#   the mesh without the pieces (edge 0-1 whole)                         not certified
#   the midpoint 1e-12 off the edge, into or below the neighbour         exit 3, named
#   the midpoint 1e-12 off the edge, outward (an open gap)               the hull kept, certified
# folds (a vertex moved to 1e-14 .. 1e-9 of the diagonal off a neighbouring
# face's plane, so two side triangles of a twisted prism fold onto each other;
# valid, P agrees): certified, the two segments that nearly cross split at
# their closest points first (segments.steiner_near >= 2)
#   a needle triangle thinner than an ulp on an open surface             the hull kept, certified
#   a file with no points                                                exit 3
set -u
source "$(dirname "$0")/lib.sh"
e2e_begin
S=$CDT3_SRC/corpora/gen/surfaces.py
# certified IN NAME [RE]: mesh (the log matching grep -E RE) and certify
certified() {
  local in=$1 name=$2 re=${3:-}
  e2e_pair "$in" "$work/$name"
  local warn
  warn=$(grep -c "warning" "$work/$name.log")
  if [ "$E2E_MRC" = 0 ] && [ "$E2E_VRC" = 0 ] && { [ -z "$re" ] || grep -q -E "$re" "$work/$name.log"; }; then
    echo "ok: $name: certified, steiner $(e2e_steiner "$work/$name" | cut -d' ' -f1), $warn warning line(s): $(grep warning "$work/$name.log" | tr '\n' ' ' | head -c 300)"
  else
    echo "FAILED: $name: mesh exit $E2E_MRC, verify $E2E_VRC, want /$re/: $(tail -3 "$work/$name.log") $(tail -3 "$work/$name.vlog" 2>/dev/null)"
    fail=1
  fi
}
/usr/bin/python3 "$S" cube_dup "$work/cube_dup.off" || exit 1
certified "$work/cube_dup.off" cube_dup "cube_dup.off:11: point 8 has the same coordinates as point 6; merged \(1 duplicate point in all\)"
set -- $(e2e_steiner "$work/cube_dup")
[ "${1:-x}" = 0 ] || { echo "FAILED: cube_dup: $1 Steiner points (want 0)"; fail=1; }
[ "$(grep -c warning "$work/cube_dup.log")" = 1 ] || { echo "FAILED: cube_dup: not one warning"; fail=1; }
/usr/bin/python3 "$S" uv 16 8 "$work/uv.off" || exit 1
certified "$work/uv.off" uv "uv.off:[0-9]+: facet 1 collapses and is dropped \\(its points 0 and 1 coincide\\); in all 32 facets dropped"
[ "$(grep -c warning "$work/uv.log")" = 2 ] || { echo "FAILED: uv: want two warnings (duplicates, collapsed)"; fail=1; }
# finer (64 x 32): thinner triangles at the poles, 128 of them collapsed
/usr/bin/python3 "$S" uv 64 32 "$work/uv64.off" || exit 1
certified "$work/uv64.off" uv64 "uv64.off:[0-9]+: facet 1 collapses and is dropped \\(its points 0 and 1 coincide\\); in all 128 facets dropped"
set -- $(e2e_steiner "$work/uv64")
[ "${1:-x}" = 0 ] || { echo "FAILED: uv64: $1 Steiner points (want 0)"; fail=1; }
# refused IN NAME RE: exit 3 and the message matching grep RE
refused() {
  local rc=0
  "$CDT3_BIN/cdt3" mesh "$1" -o "$work/$2" >"$work/$2.log" 2>&1 || rc=$?
  if [ $rc = 3 ] && grep -q "$3" "$work/$2.log"; then
    echo "ok: $2: exit 3: $(cat "$work/$2.log")"
  else
    echo "FAILED: $2: exit $rc: $(cat "$work/$2.log")"
    fail=1
  fi
}
# a face naming one vertex twice is a malformed record: the reader refuses it
printf 'OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 1 1 2\n' >"$work/rep.off"
refused "$work/rep.off" rep_index "rep.off:11: face 4 repeats vertex 1"
# a twisted prism whose edge 0-1 collapses: both triangles on it are dropped,
# the facets left intersect; the dropped facets stay as empty facets in the
# collapsed copy (the copy of no vertices must be no null-pointer copy)
printf 'OFF\n6 8 0\n-0.5 -0.8660254037844384 0\n-0.5 -0.8660254037844384 0\n-0.5 0.8660254037844387 0\n0.9999999998476913 1.7453292519057202e-05 1\n-0.5000151149185468 0.8660166770062759 1\n-0.4999848849291451 -0.8660341302987946 1\n3 0 1 2\n3 3 4 5\n3 0 2 4\n3 0 4 3\n3 2 1 5\n3 2 5 4\n3 1 0 3\n3 1 3 5\n' >"$work/collapsed_prism.off"
refused "$work/collapsed_prism.off" collapsed_prism "facets [0-9]* and [0-9]* intersect"
# a pinched square face: the cube's bottom as one polygon through point 1
# twice, with a spike to point 9 inside it: 1 3 4 2 1 9 is the loops 1 3 4 2
# and 1 9 (a segment in the facet); nothing collapses, no warning
{ sed -n '1,2p' examples/cube.poly; echo "9 3 0 1"; sed -n '4,11p' examples/cube.poly; echo "9 0.5 0.5 0 0"
  sed -n '12,$p' examples/cube.poly | sed 's/^4 1 3 4 2$/6 1 3 4 2 1 9/'; } >"$work/pinch.poly"
certified "$work/pinch.poly" pinched
[ "$(grep -c warning "$work/pinched.log")" = 0 ] || { echo "FAILED: pinched: a warning"; fail=1; }
# three distinct collinear corners: exit 3 naming the point and the segment
printf 'OFF\n5 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 0 0\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 4 1\n' >"$work/flat.off"
refused "$work/flat.off" collinear "flat.off:12: facet 4 has zero area: its 3 vertices are collinear (point 4 lies on segment 0-1)"
printf 'OFF\n4 4 0\n0 0 -8.867029649240052e-09\n1 0 0\n1 1 0\n0 1 0\n3 1 0 3\n3 1 3 2\n3 3 0 2\n3 1 2 0\n' >"$work/flat_tet.off"
certified "$work/flat_tet.off" flat_tet "facet 0 and 3 others not merged: merged with their nearly coplanar neighbours they would fold or meet another facet"
printf 'OFF\n6 3 0\n0.154508 0.0 0.475528\n0 0 0\n-0.293893 0.0 -0.404508\n-0.154508 0.0 -0.475528\n-0.0 0.0 -0.5\n-0.20558122392898268 -1.8148675152349415e-14 -0.4495049676547541\n3 3 4 0\n3 5 3 0\n3 5 2 1\n' >"$work/hidden.off"
# (point 1 splits segment 0-3, which makes facets 0 and 1 quadrilaterals
# that stay apart: the pair named is 2 and 1)
refused "$work/hidden.off" hidden_tjunction "hidden.off:11: facets 2 and 1 intersect (segment 1-5 of facet 2 crosses facet 1, line 10)"
# certified_no_steiner IN NAME RE: certified (as certified) with 0 Steiner points
certified_no_steiner() {
  certified "$@"
  set -- $(e2e_steiner "$work/$2")
  [ "${1:-x}" = 0 ] || { echo "FAILED: $2: $1 Steiner points (want 0)"; fail=1; }
}
# wrong_mesh NAME PLAIN PLC X Y Z: the mesh of PLAIN with the point X Y Z
# listed but in no tetrahedron must not be certified against PLC (which P
# accepts)
wrong_mesh() {
  local name=$1 plain=$2 plc=$3
  shift 3
  if ! "$CDT3_BIN/cdt3" mesh "$plain" -o "$work/$name" -q; then
    echo "FAILED: $name: $plain did not mesh"; fail=1; return
  fi
  /usr/bin/python3 - "$work/$name.node" "$@" <<'PY'
import sys
rows = [l for l in open(sys.argv[1]).read().splitlines() if l.strip() and not l.startswith('#')]
head = rows[0].split(); n = int(head[0]); head[0] = str(n + 1)
body = rows[1:n + 1]; cols = len(body[0].split()); base = int(body[0].split()[0])
extra = [str(n + base)] + sys.argv[2:5] + ['0'] * (cols - 4)
open(sys.argv[1], 'w').write('\n'.join([' '.join(head)] + body + [' '.join(extra)]) + '\n')
PY
  local vrc=0
  "$CDT3_BIN/cdt3-verify" --plc "$plc" "$work/$name" >"$work/$name.vlog" 2>&1 || vrc=$?
  if [ $vrc != 0 ] && grep -q "NOT CERTIFIED" "$work/$name.vlog" && grep -q "^P PASS" "$work/$name.vlog"; then
    echo "ok: $name: not certified: $(grep -E '^[VTS] FAIL' "$work/$name.vlog" | head -1 | cut -c1-160)"
  else
    echo "FAILED: $name: verify exit $vrc: $(tail -3 "$work/$name.vlog")"; fail=1
  fi
}
# T-junctions: the cube's front triangle 0 1 5 split at the exact midpoint 8
# of edge 0-1, the bottom triangle 0 2 1 not: point 8 splits segment 0-1 (one
# warning), the mesh has edges 0-8 and 8-1 and is certified
tj_cube() { # $1: the coordinates of point 8
  printf 'OFF\n9 13 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n%s\n' "$1"
  printf '3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 8 5\n3 8 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n'
}
tj_cube "0.5 0 0" >"$work/tj.off"
certified_no_steiner "$work/tj.off" tjunction "tj.off:11: point 8 lies on segment 0-1 \(line 12\), strictly between its ends; the segment is split there \(1 segment split at 1 point in all\)"
# the verifier still rejects a mesh without the pieces: the plain cube's mesh
# (edge 0-1 whole) with point 8 listed but in no tetrahedron
printf 'OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n' >"$work/plain.off"
wrong_mesh tjunction_wrong "$work/plain.off" "$work/tj.off" 0.5 0 0
# near misses: point 8 1e-12 off the edge, into the bottom face (a point on a
# facet) or below it (the front triangles then cross the bottom): refused,
# facets or the point named, no split
tj_cube "0.5 1e-12 0" >"$work/tj_in.off"
refused "$work/tj_in.off" tjunction_near_in "tj_in.off:11: point 8 lies on facet 0 (line 12) but is not one of its vertices"
tj_cube "0.5 0 -1e-12" >"$work/tj_below.off"
refused "$work/tj_below.off" tjunction_near_below "tj_below.off:12: segments 0-1 and 5-8 cross (line 16)"
# outward (below the bottom's edge, in front of the front face): no
# intersection, but the edges 0-8, 8-1 and 0-1 bound a gap 5e-13 wide, so
# the surface is open: the convex hull is kept (one warning), certified as such
tj_cube "0.5 -1e-12 0" >"$work/tj_out.off"
rc=0
"$CDT3_BIN/cdt3" mesh "$work/tj_out.off" -o "$work/tj_out" >"$work/tj_out.log" 2>&1 || rc=$?
vrc=-
[ $rc = 0 ] && { vrc=0; "$CDT3_BIN/cdt3-verify" --plc "$work/tj_out.off" "$work/tj_out" --hull >"$work/tj_out.vlog" 2>&1 || vrc=$?; }
if [ $rc = 0 ] && [ "$vrc" = 0 ] && grep -q "the facets enclose no volume" "$work/tj_out.log" && ! grep -q "split there" "$work/tj_out.log"; then
  echo "ok: tjunction_near_out: hull kept, certified (--hull)"
else
  echo "FAILED: tjunction_near_out: mesh exit $rc, verify $vrc: $(cat "$work/tj_out.log") $(tail -2 "$work/tj_out.vlog" 2>/dev/null)"; fail=1
fi
# a T-junction written with rounded coordinates: a tetrahedron's face 0 2 1
# split at the double-rounded midpoint 4 of its oblique edge 0-1 (not exactly
# on the edge, but the rounding of a point of it), the face 0 1 3 not: no
# split point of 0-1 could be told apart from point 4, so point 4 splits the
# segment; the mesh is carved and certified without Steiner points
printf 'OFF\n5 5 0\n0.1 0.2 0.3\n0.7 1.1 1.9\n1.3 0.1 0.2\n0.4 0.9 0.1\n0.39999999999999997 0.65 1.0999999999999999\n3 0 2 4\n3 4 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >"$work/rtj.off"
certified_no_steiner "$work/rtj.off" tjunction_rounded "rtj.off:7: point 4 lies on segment 0-1 \(line 10\), strictly between its ends; the segment is split there"
# and the verifier rejects the plain tetrahedron's mesh (edge 0-1 whole) with
# point 4 listed but in no tetrahedron
printf 'OFF\n4 4 0\n0.1 0.2 0.3\n0.7 1.1 1.9\n1.3 0.1 0.2\n0.4 0.9 0.1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >"$work/rtj_plain.off"
wrong_mesh tjunction_rounded_wrong "$work/rtj_plain.off" "$work/rtj.off" 0.39999999999999997 0.65 1.0999999999999999
# a sliver triangle whose apex 3 is the rounding of a point of its base 0-2
# (a rotated zero-area triangle) beside a triangle on that base: splitting
# the base at 3 would make the sliver pass through its apex twice: exit 3
printf 'OFF\n4 2 0\n-2.8421709430404007e-14 2.4868995751603507e-14 9.9999999999999964\n2.8421709430404007e-14 10.000000000000011 -1.7763568394002505e-14\n-7.1054273576010019e-15 1.0658141036401503e-14 -2.6645352591003757e-15\n-1.7763568394002505e-14 1.7763568394002505e-14 4.9999999999999973\n3 2 3 0\n3 0 1 2\n' >"$work/sliver_round.off"
refused "$work/sliver_round.off" sliver_rounded "sliver_round.off:7: facet 0 passes through point 3 twice: the point is a corner of it and, within the rounding of its coordinates, lies on its edge 0-2"
for vfg in "0 5 -1e-13" "3 4 -1e-12" "4 6 -1e-10" "5 2 -1e-14" "2 7 -1e-9"; do
  set -- $vfg
  name=fold_$1_$2_$3
  /usr/bin/python3 "$S" fold "$1" "$2" "$3" "$work/$name.off" || exit 1
  prc=0
  "$CDT3_BIN/cdt3-verify" --plc "$work/$name.off" --plc-only -q >"$work/$name.plog" 2>&1 || prc=$?
  [ $prc = 0 ] || { echo "FAILED: $name: check P exit $prc: $(cat "$work/$name.plog")"; fail=1; continue; }
  certified "$work/$name.off" "$name"
  near=$(sed -n 's/.*"segments.steiner_near": \([0-9]*\).*/\1/p' "$work/$name.json")
  [ "${near:-0}" -ge 2 ] || { echo "FAILED: $name: segments.steiner_near = ${near:-none} (want >= 2)"; fail=1; }
done
# a needle triangle 3 4 1 (point 4 under an ulp from its edge 3-1) on an open
# surface: the edge is split at a point one ulp from point 4, and the facet's
# subfaces project flat on the plane of its largest normal component; meshed
# and certified (the verifier tiles it on its second plane)
cp "$CDT3_SRC/verify/tests/data/needle_plane.off" "$work/needle.off"
certified "$work/needle.off" needle "the facets enclose no volume"
grep -q "groups_tiled_on_their_second_plane=1" "$work/needle.vlog" || { echo "FAILED: needle: not tiled on its second plane"; fail=1; }
# a file with no points is bad input: exit 3 naming the file
printf 'OFF\n0 0 0\n' >"$work/empty.off"
refused "$work/empty.off" empty "empty.off: no points (an empty PLC)"
exit $fail
