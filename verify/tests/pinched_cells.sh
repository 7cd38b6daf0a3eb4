#!/usr/bin/env bash
# pinched_cells.sh -- an absent facet cell whose boundary is pinched at a
# vertex. pinched_gap.off is tgi model2 (a unit cube with a post on its top)
# with one triangle of the cube's face y = 0 split at the midpoint of an edge
# and its neighbour not: the rounded midpoint lies off the edge on the split
# side (exactly), so the face has a sliver gap there, with one corner on the
# outline of the face and the cube's inside is reached from the outside
# through it. cdt3's mesh (committed, with its claims) holds the post only;
# the whole face y = 0 is absent, one cell whose boundary is the face's
# outline and the sliver, which touch at that corner. F rejected it ("cells
# ... could not be triangulated"): its boundary was not a set of disjoint
# cycles.
#  1. The mesh is CERTIFIED, with its claims and with --ignore-claims.
#  2. With any one .face row dropped it is rejected, either way.
#  3. With one tet dropped it is rejected.
# (point 40 of pinched_gap.off, the rounded T-junction of the fuzz case, is moved 3 ulps
# further off segment 15-16, in .off and .node alike: farther than its rounding, so the
# segment stays whole and the gap real; as written it would split the segment)
m=pinched_gap
. "${CDT3_SRC:-.}/verify/tests/lib.sh"
for how in claims ignore; do
  args=()
  [ "$how" = ignore ] && args=(--ignore-claims)
  "$V" --plc "$D/$m.off" "$D/$m" "${args[@]}" > "$W/out" 2>&1
  rc=$?
  if [ $rc -eq 0 ] && grep -q '^CERTIFIED' "$W/out"; then
    pass=$((pass + 1))
  else
    echo "FAIL: $m ($how): exit $rc, not certified"; sed 's/^/    /' "$W/out" | head -10
    fails=$((fails + 1))
  fi
done
# 2. any .face row dropped (the claims file lists the rows: it goes too)
n=$(awk '!/^#/ && NF{print $1; exit}' "$D/$m.face")
for e in node ele edge; do cp "$D/$m.$e" "$W/d.$e"; done
for r in $(seq 1 "$n"); do
  awk '!/^#/ && NF' "$D/$m.face" | tail -n +2 | awk -v r="$r" '$1 != r' > "$W/body"
  { echo "$((n - 1)) 1"; cat "$W/body"; } > "$W/d.face"
  want_reject "$m without .face row $r" "^NOT CERTIFIED" "$D/$m.off" "$W/d" --ignore-claims
done
# 3. one tet dropped (every fifth)
t=$(awk '!/^#/ && NF{print $1; exit}' "$D/$m.ele")
for e in node face edge; do cp "$D/$m.$e" "$W/t.$e"; done
for r in $(seq 1 5 "$t"); do
  awk '!/^#/ && NF' "$D/$m.ele" | tail -n +2 | awk -v r="$r" '$1 != r' > "$W/body"
  { awk '!/^#/ && NF{print $1 - 1, $2, $3; exit}' "$D/$m.ele"; cat "$W/body"; } > "$W/t.ele"
  want_reject "$m without tet $r" "^NOT CERTIFIED" "$D/$m.off" "$W/t" --ignore-claims
done
echo "pinched_cells: $pass passed, $fails failed"
[ "$fails" -eq 0 ]
