#!/usr/bin/env bash
# needle_plane.sh -- a facet tiled on its second coordinate plane.
# needle_plane.off is an open surface of three triangles (cdt3 keeps the
# convex hull, so the mesh is checked with --hull); its facet 0 (points 3 4 1)
# is a needle: point 4 lies 4.8e-15 (under an ulp) from segment 3-1, which is
# split at a Steiner point that rounds to point 4 with z one ulp lower. The
# facet's Newell normal is largest along z (2.3e-13 against 1.7e-13 along x),
# and on (x,y) the Steiner point and point 4 coincide: both subfaces of the
# facet project flat there. On (y,z) they tile it (and in the facet's exact
# plane they are counterclockwise, as the facet is). F rejected the mesh
# ("zero area in the projection on (x,y)").
#  1. cdt3's mesh (committed, with its claims) is CERTIFIED, with its claims
#     and with --ignore-claims, and F says the group was tiled on its second
#     plane.
#  2. Either of the facet's two .face rows dropped: rejected by F on that
#     second plane (an edge of the other row bounds it but is no subsegment).
#  3. The Steiner point moved 1, 2 or 3 ulps up in z (its subfaces then fold
#     in the facet's plane): rejected (by V or T: its tets turn over first).
m=needle_plane
. "${CDT3_SRC:-.}/verify/tests/lib.sh"
for how in claims ignore; do
  args=(--hull)
  [ "$how" = ignore ] && args+=(--ignore-claims)
  "$V" --plc "$D/$m.off" "$D/$m" "${args[@]}" > "$W/out" 2>&1
  rc=$?
  if [ $rc -eq 0 ] && grep -q '^CERTIFIED' "$W/out" && grep -q '^F PASS.* groups_tiled_on_their_second_plane=1' "$W/out"; then
    pass=$((pass + 1))
  else
    echo "FAIL: $m ($how): exit $rc, not certified on the second plane"; sed 's/^/    /' "$W/out" | head -10
    fails=$((fails + 1))
  fi
done
# 3. the Steiner point (row 7) moved k ulps up in z
for k in 1 2 3; do
  for e in ele face edge; do cp "$D/$m.$e" "$W/u$k.$e"; done
  /usr/bin/python3 - "$D/$m.node" "$W/u$k.node" "$k" <<'PY'
import math, sys
rows = open(sys.argv[1]).read().splitlines()
out = []
for r in rows:
    t = r.split()
    if len(t) == 6 and t[0] == '7':
        z = float(t[3])
        for _ in range(int(sys.argv[3])): z = math.nextafter(z, math.inf)
        t[3] = repr(z)
        r = ' '.join(t)
    out.append(r)
open(sys.argv[2], 'w').write('\n'.join(out) + '\n')
PY
  want_reject "$m with the Steiner point $k ulp higher" "^NOT CERTIFIED" "$D/$m.off" "$W/u$k" --hull --ignore-claims
done
for r in 1 2; do
  for e in node ele edge; do cp "$D/$m.$e" "$W/d$r.$e"; done
  awk '!/^#/ && NF' "$D/$m.face" | tail -n +2 | awk -v r="$r" '$1 != r' > "$W/body"
  { echo "8 1"; cat "$W/body"; } > "$W/d$r.face"
  want_reject "$m without .face row $r" "^F FAIL .*facet 0: edge .* bounds its subfaces" "$D/$m.off" "$W/d$r" \
    --hull --ignore-claims
done
echo "needle_plane: $pass passed, $fails failed"
[ "$fails" -eq 0 ]
