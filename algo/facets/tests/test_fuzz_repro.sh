#!/usr/bin/env bash
# test_fuzz_repro.sh -- facet recovery on the reproducers of past failures in
# tests/fuzz/ (each file's first lines say what it is): jittered stacked thin
# slabs (slab_stack_10_thin of corpora/generate, relative jitter 4.5e-7 to
# 2e-6), a jittered truncated icosahedron, a jittered netgen part with slivers
# around a hole, and two merged facets with a zero-area member. Facet recovery
# runs once, with no retry: every one of them must be certified in that one
# pass (the two with a degenerate member may instead be refused cleanly), and
# in a build with CDT3_CHECKS (the sanitizer build) the constrained Delaunay
# invariant is checked after every step, so a step that breaks it fails the
# run. The cases must still exercise what they were kept for:
#   issue6_j2   a cavity grows because a face of its boundary would not be
#               locally Delaunay with the tet outside (facets.cavity_grown_delaunay)
#   issue6_j6   a Steiner point's cavity wraps around recovered subfaces, which
#               go back to the queue (facets.insert_swallowed_subfaces), and is
#               filled Delaunay after growing (facets.insert_fill_grown)
#   repair_round  a cavity gives up another facet's subfaces inside it
#               (facets.cavity_gave_up_subfaces)
#   slab_near_end with one point doubled: the duplicate is warned about once.
#   merged_quads_chord  a segment of another facet between two vertices of
#               a nearly planar pair of quads, through their union in
#               projection: the quads are not merged (a warning says so).
#   slab_wrong_side  a cavity grown for a face of its boundary that is not
#               locally Delaunay takes in a vertex beyond the region's plane,
#               beside the region: the halves come from the flood of the
#               cavity boundary, so it is remeshed without a Steiner point.
# Meshes of the convex hull (facets that enclose no volume) are verified with
# --hull, as cdt3 reports them (event carve.no_volume).
. "${CDT3_SRC:-$(pwd)}/algo/facets/tests/lib.sh"

for name in slab_rounds slab_small issue6_j2 issue6_j6 truncated_jitter repair_round rounds_exhausted \
            slab_near_end slab_deferred slab_off_centre slab_corner_piece slab_wrong_side merged_quads_chord part1_jitter; do
  run $name
  echo "$name: exit $rc: $msg"
  must_certify $name
done
for name in degtri_leak fan_leak; do
  run $name
  echo "$name: exit $rc: $msg"
  case $rc in
    1 | 3) [ -n "$msg" ] || { echo "FAIL $name: exit $rc without a message"; fail=1; } ;;
    0) certified $name || fail=1 ;;
    *) echo "FAIL $name: exit $rc (a crash?)"; fail=1 ;;
  esac
done

# exercised NAME EVENT: the run of NAME counted EVENT > 0
exercised() {
  local n
  n=$(event "$tmp/$1.json" "$2")
  echo "$1: $2 = $n"
  [ "$n" -gt 0 ] || { echo "FAIL $1: no $2: the case no longer exercises it"; fail=1; }
}
exercised issue6_j2 facets.cavity_grown_delaunay
exercised issue6_j6 facets.insert_swallowed_subfaces
exercised issue6_j6 facets.insert_fill_grown
exercised repair_round facets.cavity_gave_up_subfaces

"$bin/cdt3" mesh "$d/merged_quads_chord.poly" -o "$tmp/mq" 2> "$tmp/mq.err"
grep -q 'not merged' "$tmp/mq.err" ||
  { echo "FAIL merged_quads_chord: no warning that the quads stay apart"; fail=1; }

# the same with its last point doubled, not quiet: the warning once
awk 'd == 0 && !/^#/ && NF == 4 {n = $1; $1 = n + 1; d = 1; print; next}
     d == 1 && $1 == n && NF == 4 {print; $1 = n + 1; d = 2} {print}' "$d/slab_near_end.poly" > "$tmp/dup.poly"
"$bin/cdt3" mesh "$tmp/dup.poly" -o "$tmp/dup" --stats "$tmp/dup.json" 2> "$tmp/dup.err"
rc=$?
nw=$(grep -c 'same coordinates' "$tmp/dup.err")
echo "slab_near_end with a doubled point: exit $rc, duplicate-point warnings $nw"
[ "$rc" = 0 ] || { echo "FAIL slab_near_end doubled: exit $rc"; fail=1; }
[ "$nw" = 1 ] || { echo "FAIL slab_near_end doubled: the warning printed $nw times (want 1)"; sed 's/^/    /' "$tmp/dup.err" | head -8; fail=1; }

# part1_jitter was found with pairwise merging at 1e-8; the group bound and
# the dihedral rule now merge its jittered fan differently, so it is also run
# with the options that form the groups it was found with
VOPTS="--merge-tol 2e-8 --merge-angle 0"
run part1_jitter --merge-angle 0 --merge-tol 2e-8
echo "part1_jitter (--merge-tol 2e-8 --merge-angle 0): exit $rc: $msg"
must_certify part1_jitter
VOPTS=
[ $fail = 0 ] && echo "PASS"
exit $fail
