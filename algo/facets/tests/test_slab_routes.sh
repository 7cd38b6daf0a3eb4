#!/usr/bin/env bash
# test_slab_routes.sh -- issue 6: stacked thin slabs (slab_stack_10_thin of
# corpora/generate) jittered, where all the facet-recovery routes of their
# time ended at the internal Steiner bound (exit 4) or left a face that is not
# locally Delaunay, and a later route now meshes (pipeline.c). Each must be
# certified by the routes named below, with the event of the fix it needs
# where there is one (the case still exercises it):
#   rounds_exhausted.poly  jitter 4.5e-7, seed 25 (2190 points at the bound;
#                          TetGen 1.5 -pO0 still ran after 120 s): a region's cavity missed a
#                          boundary segment whose ring holds no crossing tet,
#                          and now grows by the ring's sector on the region's
#                          side (facets.cavity_grown_at_segment > 0).
#   slab_deferred.poly     jitter 2e-6, seed 33 (2010 points at the bound): a
#                          region's cavity wrapped a boundary segment whose
#                          other facets still missed subfaces there; the
#                          region now waits behind them instead of refining
#                          (facets.deferred_behind_segment > 0).
#                          Its first route alone (under --max-steiner) used
#                          to stop with "Steiner point 1212 turns a subface
#                          over in projection": three consecutive points of a
#                          segment, bent by their rounding, made a subface a
#                          few ulps high, and a split point rounded outside
#                          it. Split points that would do so move along the
#                          subsegment (facets.split_moved_unfold > 0); that
#                          route now ends at the internal Steiner bound
#                          (exit 4), not at a fold.
#   slab_off_centre.poly   jitter 1e-6, seed 7: routes 1-4 end at the internal
#                          bound or (route 1) with a face that is not locally
#                          Delaunay, at a quadrilateral of a level whose
#                          corners midpoint refinement made cocircular. The
#                          fifth to eighth routes split at 0.4 instead
#                          (FR_SPLIT_OFF_CENTRE); it must be certified by one
#                          of them.
#   slab_corner_piece.poly jitter 1e-6, seed 45: routes 1-8 end at the bound or
#                          with a face that is not locally Delaunay at a slab
#                          corner where phase 2 left a piece 1.4e-6 long (the
#                          projection of the next level's corner). The ninth
#                          route's phase 2 halves there instead
#                          (segments.split_near_end_midpoint > 0); it must be
#                          certified by that route.
# Release only (label slow): about 60 s.
. "${CDT3_SRC:-$(pwd)}/algo/facets/tests/lib.sh"

# check NAME EVENT LOW HIGH: NAME meshes by a route LOW..HIGH with EVENT > 0
# (EVENT -: none asked) and is certified
check() {
  run "$1"
  if [ "$rc" = 0 ]; then
    local rt n=1
    rt=$(event "$tmp/$1.json" facets.route)
    [ "$2" = - ] || n=$(event "$tmp/$1.json" "$2")
    echo "$1: exit 0, route $rt, $2 $n"
    [ "$rt" -ge "$3" ] && [ "$rt" -le "$4" ] ||
      { echo "FAIL $1: meshed by route $rt, not $3-$4: the case no longer exercises those routes"; fail=1; }
    [ "$n" -gt 0 ] || { echo "FAIL $1: no $2: the case no longer exercises the fix"; fail=1; }
  fi
  must_certify "$1"
}

check rounds_exhausted facets.cavity_grown_at_segment 3 4
check slab_deferred facets.deferred_behind_segment 3 4
check slab_off_centre - 5 8
check slab_corner_piece segments.split_near_end_midpoint 9 9

run slab_deferred --max-steiner 1000000
mv=$(event "$tmp/slab_deferred.json" facets.split_moved_unfold)
echo "slab_deferred, first route only: exit $rc, split points moved $mv: $msg"
[ "$mv" -gt 0 ] || { echo "FAIL slab_deferred first route: no split point moved: the case no longer exercises the fix"; fail=1; }
if grep -q "turns a subface over" "$tmp/slab_deferred.err"; then echo "FAIL slab_deferred first route: stopped at a fold"; fail=1; fi
case $rc in 0 | 4) ;; *) echo "FAIL slab_deferred first route: exit $rc (want 0 or 4)"; fail=1 ;; esac
exit $fail
