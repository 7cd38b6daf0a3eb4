#!/usr/bin/env bash
# test_fuzz_repro.sh -- facet-recovery bugs found by scripts/fuzz, on their
# reproducers in tests/fuzz/ (stacked thin slabs jittered by 4.5e-7, and a
# jittered truncated icosahedron):
#   slab_rounds.poly       REMESHCAVITY used up its enlargement rounds right
#                          after a growth and returned success with nothing
#                          glued; the queue believed the region recovered and,
#                          on the full case, formed the same region forever
#                          (a 60 s fuzz timeout). Now: the rounds run out
#                          (event facets.cavity_rounds_exhausted > 0: the path
#                          is exercised), no route reports success without
#                          recovering its subface (facets.ok_without_recovery
#                          absent), and the run ends cleanly: a certified mesh,
#                          or exit 1/4 with a message (today: the internal
#                          Steiner bound, exit 4).
#   slab_small.poly        a 6-facet reduction of the same case; with the false
#                          success it ended in "facet recovery left subface
#                          ... missing". Must end cleanly, never with that.
#   truncated_jitter.poly  phase 3 left interior faces that are not locally
#                          Delaunay (Lawson flips at insertion time could not
#                          repair them) and the verifier rejected the output
#                          (D). Now repaired before carving (event
#                          carve.delaunay_repair_rounds > 0) and certified.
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
set -uo pipefail
src=${CDT3_SRC:-$(pwd)}
bin=${CDT3_BIN:-build/bin}
d=$src/algo/facets/tests/fuzz
[ -x "$bin/cdt3" ] || { echo "FAIL: $bin/cdt3 not built"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
PY=/usr/bin/python3

event() { # event STATS NAME: its value (0 when absent)
  "$PY" -c 'import json,sys; print(json.load(open(sys.argv[1])).get("events", {}).get(sys.argv[2], 0))' "$1" "$2"
}

# run NAME [cdt3 options]: meshes tests/fuzz/NAME.poly; sets rc, msg.
run() {
  local name=$1
  shift
  "$bin/cdt3" mesh "$d/$name.poly" -o "$tmp/$name" -q --stats "$tmp/$name.json" "$@" 2> "$tmp/$name.err"
  rc=$?
  msg=$(tail -1 "$tmp/$name.err")
}

# certified NAME: 0 when cdt3-verify certifies the output (skips, 0, without a verifier)
certified() {
  [ -x "$bin/cdt3-verify" ] || return 0
  local hull=()
  [ "$(event "$tmp/$1.json" carve.no_volume)" = 1 ] && hull=(--hull)
  if "$bin/cdt3-verify" "${hull[@]}" --plc "$d/$1.poly" "$tmp/$1" > "$tmp/$1.v" 2>&1; then
    echo "$1: $(tail -1 "$tmp/$1.v")"
    return 0
  fi
  echo "FAIL $1: exit 0 but not certified:"
  grep -v PASS "$tmp/$1.v" | cut -c1-300
  return 1
}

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

run slab_rounds
ex=$(event "$tmp/slab_rounds.json" facets.cavity_rounds_exhausted)
fok=$(event "$tmp/slab_rounds.json" facets.ok_without_recovery)
echo "slab_rounds: exit $rc, rounds exhausted $ex times, false successes $fok: $msg"
[ "$ex" -gt 0 ] || { echo "FAIL slab_rounds: the rounds never ran out: the case no longer exercises the fix"; fail=1; }
[ "$fok" = 0 ] || { echo "FAIL slab_rounds: a route reported success without recovering its subface"; fail=1; }
clean slab_rounds

run slab_small
echo "slab_small: exit $rc: $msg"
[ "$(event "$tmp/slab_small.json" facets.ok_without_recovery)" = 0 ] ||
  { echo "FAIL slab_small: a route reported success without recovering its subface"; fail=1; }
clean slab_small

# fixed NAME EVENT WHAT: NAME must mesh and be certified, with EVENT > 0
# (WHAT happened: the case still exercises its fix).
fixed() {
  run "$1"
  local n
  n=$(event "$tmp/$1.json" "$2")
  echo "$1: exit $rc, $3 $n $msg"
  if [ "$rc" != 0 ]; then
    echo "FAIL $1: exit $rc"; fail=1
  else
    [ "$n" -gt 0 ] || { echo "FAIL $1: no $3: the case no longer exercises the fix"; fail=1; }
    certified "$1" || fail=1
  fi
}

fixed truncated_jitter carve.delaunay_repair_rounds "repair rounds"
for name in degtri_leak fan_leak; do
  run $name
  echo "$name: exit $rc: $msg"
  case $rc in
    1 | 3) [ -n "$msg" ] || { echo "FAIL $name: exit $rc without a message"; fail=1; } ;;
    0) certified $name || fail=1 ;;
    *) echo "FAIL $name: exit $rc (a crash?)"; fail=1 ;;
  esac
done
fixed part1_jitter facets.nondelaunay_segment_splits "non-Delaunay subsegment splits"
[ $fail = 0 ] && echo "PASS"
exit $fail
