#!/usr/bin/env bash
# test_fuzz_repro.sh -- facet-recovery bugs found by scripts/fuzz, on their
# reproducers in tests/fuzz/ (stacked thin slabs jittered by 4.5e-7 .. 1e-6,
# and a jittered truncated icosahedron):
#   slab_rounds.poly       REMESHCAVITY used up its enlargement rounds right
#                          after a growth and returned success with nothing
#                          glued; the queue believed the region recovered and,
#                          on the full case, formed the same region forever
#                          (a 60 s fuzz timeout). Then it ended at the internal
#                          Steiner bound (exit 4); since issue 6 it meshes and
#                          must be certified.
#   rounds_exhausted.poly  slab_stack_10_thin jittered by 4.5e-7 (seed 25): its
#                          first route (alone under --max-steiner) still runs
#                          out of rounds (event facets.cavity_rounds_exhausted
#                          > 0: the path is exercised); no route may report
#                          success without recovering its subface
#                          (facets.ok_without_recovery absent), and the run
#                          must end cleanly: a certified mesh, or exit 1/4
#                          with a message. (With every route it is certified:
#                          test_slab_routes.sh.)
#   slab_small.poly        a 6-facet reduction of slab_rounds; with the false
#                          success it ended in "facet recovery left subface
#                          ... missing". Must be certified.
#   issue6_j2.poly, issue6_j6.poly  issue 6: slab_stack_10_thin jittered by
#                          4.5e-7 (seeds 2, 6). Subsegment splits at midpoints
#                          cascaded between the stacked segments, cavities
#                          refused subfaces of the neighbouring level, and
#                          Lawson flips got stuck where only an edge removal
#                          (4-4 flip or larger) helps:
#                          exit 4 at the internal Steiner bound (2110 points;
#                          TetGen 1.5: 634). Must be certified; j2 must have
#                          cavities give up subfaces of neighbouring levels
#                          (facets.cavity_gave_up_subfaces > 0); j6 must use
#                          projection splits (facets.split_projection > 0) and
#                          edge-removal flips (4-4 and larger;
#                          facets.flips_edge_removal > 0).
#   truncated_jitter.poly  phase 3 left interior faces that are not locally
#                          Delaunay (Lawson flips at insertion time could not
#                          repair them) and the verifier rejected the output
#                          (D). Must be certified.
#   repair_round.poly      slab_stack_10_thin jittered by 1e-6 (seed 32): the
#                          faces are repaired before carving (event
#                          facets.delaunay_repair_rounds > 0: the path that
#                          truncated_jitter used to exercise) and certified;
#                          it also recovers a region only after absorbing the
#                          missing subfaces beyond an edge its cavity wrapped
#                          (facets.region_absorbed_ok > 0).
#   slab_near_end.poly     slab_stack_10_thin jittered by 4.5e-7 (seed 37): both
#                          first routes ended at the internal Steiner bound
#                          (exit 4, 2190 points): phase 3 split stacked
#                          subsegments at the projection of a vertex of the
#                          neighbouring level a jitter's length from the near
#                          end, and the facets refined around those short
#                          pieces without end. The third route (pipeline.c)
#                          splits at the midpoint near either end
#                          (facets.split_near_end_midpoint > 0, facets.route
#                          3 or 4) and meshes it with about 60 Steiner points.
#                          Must be certified.
#   degtri_leak.poly, fan_leak.poly  a merged facet with a member triangle
#                          whose corners are collinear in projection (zero-area
#                          triangles of fetched models, perturbed by 1e-7):
#                          the facet's 2D CDT region leaked to its frame and
#                          the fold check read a vertex it lacked (SIGSEGV).
#                          Now a clean refusal: exit 1 with a message.
#   part1_jitter.poly      netgen part1 jittered by 3.2e-8, reduced: a fan of
#                          slivers around a circular hole, merged into larger
#                          facets. Two bugs: (1) a Lawson flip switched the
#                          diagonal of a flat tet's quadrilateral that is not
#                          convex in projection (a vertex on the hole's arc),
#                          folding the facet: "two subfaces on the edge ...
#                          (internal error)", reported as exit 4; (2) after
#                          that, a Steiner point outside the diametral sphere
#                          of a near-rectangle's diagonal segment made it non-
#                          Delaunay beside a face no flip may repair; the run
#                          ended with non-Delaunay faces (exit 1). Now the
#                          switch needs a strictly convex quadrilateral and
#                          such a subsegment is split (event
#                          facets.nondelaunay_segment_splits > 0): certified.
# Meshes of the convex hull (facets that enclose no volume) are verified with
# --hull, as cdt3 reports them (event carve.no_volume).
. "${CDT3_SRC:-$(pwd)}/algo/facets/tests/lib.sh"

# clean NAME: exit 0 certified, or exit 1/4 with a message; never a subface left missing
clean() {
  case $rc in
    0) certified "$1" || fail=1 ;;
    1 | 4) [ -n "$msg" ] || { echo "FAIL $1: exit $rc without a message"; fail=1; } ;;
    *) echo "FAIL $1: exit $rc"; fail=1 ;;
  esac
  if grep -q "left subface" "$tmp/$1.err"; then
    echo "FAIL $1: a subface was left missing (a false success upstream)"; fail=1
  fi
}

run rounds_exhausted --max-steiner 1000000
ex=$(event "$tmp/rounds_exhausted.json" facets.cavity_rounds_exhausted)
fok=$(event "$tmp/rounds_exhausted.json" facets.ok_without_recovery)
echo "rounds_exhausted: exit $rc, rounds exhausted $ex times, false successes $fok: $msg"
[ "$ex" -gt 0 ] || { echo "FAIL rounds_exhausted: the rounds never ran out: the case no longer exercises the fix"; fail=1; }
[ "$fok" = 0 ] || { echo "FAIL rounds_exhausted: a route reported success without recovering its subface"; fail=1; }
clean rounds_exhausted

for name in slab_rounds slab_small issue6_j2 issue6_j6 truncated_jitter; do
  run $name
  echo "$name: exit $rc: $msg"
  [ "$(event "$tmp/$name.json" facets.ok_without_recovery)" = 0 ] ||
    { echo "FAIL $name: a route reported success without recovering its subface"; fail=1; }
  must_certify $name
done
gu=$(event "$tmp/issue6_j2.json" facets.cavity_gave_up_subfaces)
echo "issue6_j2: subfaces of neighbouring facets given up by cavities: $gu"
[ "$gu" -gt 0 ] || { echo "FAIL issue6_j2: no subface given up: the case no longer exercises the fix"; fail=1; }
pr=$(event "$tmp/issue6_j6.json" facets.split_projection)
f44=$(event "$tmp/issue6_j6.json" facets.flips_edge_removal)
echo "issue6_j6: projection splits $pr, edge-removal flips $f44"
[ "$pr" -gt 0 ] || { echo "FAIL issue6_j6: no projection split: the case no longer exercises the fix"; fail=1; }
[ "$f44" -gt 0 ] || { echo "FAIL issue6_j6: no edge-removal flip: the case no longer exercises the fix"; fail=1; }

# fixed NAME EVENT WHAT [cdt3 options]: NAME must mesh and be certified, with
# EVENT > 0 (WHAT happened: the case still exercises its fix).
fixed() {
  run "$1" "${@:4}"
  local n
  n=$(event "$tmp/$1.json" "$2")
  echo "$1: exit $rc, $3 $n $msg"
  [ "$n" -gt 0 ] || { echo "FAIL $1: no $3: the case no longer exercises the fix"; fail=1; }
  must_certify "$1"
}

run repair_round
rep=$(event "$tmp/repair_round.json" facets.delaunay_repair_rounds)
echo "repair_round: exit $rc, repair rounds $rep $msg"
[ "$rep" -gt 0 ] || { echo "FAIL repair_round: no repair round: the case no longer exercises the fix"; fail=1; }
ab=$(event "$tmp/repair_round.json" facets.region_absorbed_ok)
echo "repair_round: regions recovered after absorbing missing neighbours: $ab"
[ "$ab" -gt 0 ] || { echo "FAIL repair_round: no absorbed region recovered: the case no longer exercises the fix"; fail=1; }
must_certify repair_round
run slab_near_end
rt=$(event "$tmp/slab_near_end.json" facets.route)
nm=$(event "$tmp/slab_near_end.json" facets.split_near_end_midpoint)
echo "slab_near_end: exit $rc, route $rt, midpoint splits near an end $nm $msg"
[ "$rt" -ge 3 ] || { echo "FAIL slab_near_end: meshed by route $rt: the case no longer exercises the fix"; fail=1; }
[ "$nm" -gt 0 ] || { echo "FAIL slab_near_end: no midpoint split near an end: the case no longer exercises the fix"; fail=1; }
must_certify slab_near_end
# the same with its last point doubled, not quiet: later routes repeat the
# preparation exactly, and its warning (the duplicate point) is printed once
awk 'd == 0 && !/^#/ && NF == 4 {n = $1; $1 = n + 1; d = 1; print; next}
     d == 1 && $1 == n && NF == 4 {print; $1 = n + 1; d = 2} {print}' "$d/slab_near_end.poly" > "$tmp/dup.poly"
"$bin/cdt3" mesh "$tmp/dup.poly" -o "$tmp/dup" --stats "$tmp/dup.json" 2> "$tmp/dup.err"
rc=$?
nw=$(grep -c 'same coordinates' "$tmp/dup.err")
rt=$(event "$tmp/dup.json" facets.route)
echo "slab_near_end with a doubled point: exit $rc, route $rt, duplicate-point warnings $nw"
[ "$rt" -ge 2 ] || { echo "FAIL slab_near_end doubled: meshed by the first route: no rerun to repeat the warning"; fail=1; }
[ "$nw" = 1 ] || { echo "FAIL slab_near_end doubled: the warning printed $nw times (want 1)"; sed 's/^/    /' "$tmp/dup.err" | head -8; fail=1; }
for name in degtri_leak fan_leak; do
  run $name
  echo "$name: exit $rc: $msg"
  case $rc in
    1 | 3) [ -n "$msg" ] || { echo "FAIL $name: exit $rc without a message"; fail=1; } ;;
    0) certified $name || fail=1 ;;
    *) echo "FAIL $name: exit $rc (a crash?)"; fail=1 ;;
  esac
done
# found with pairwise merging at 1e-8: the group bound (prep.h) keeps parts
# of its jittered fan apart at 1e-8, and the dihedral rule merges all of it;
# --merge-tol 2e-8 alone forms the groups it was found with
VOPTS="--merge-tol 2e-8 --merge-angle 0" fixed part1_jitter facets.nondelaunay_segment_splits \
  "non-Delaunay subsegment splits" --merge-angle 0 --merge-tol 2e-8
[ $fail = 0 ] && echo "PASS"
exit $fail
