#!/usr/bin/env bash
# merged_large.sh -- a surface of 81,920 triangles (corpora/generate-large's
# bumpy_sphere_6) whose nearly flat neighbours merge into 1,387 facets, with
# phase 2 putting Steiner points on their segments: every triangle of every
# merged facet's region is a subface (none dropped as outside its members: a
# Steiner point on a member's edge decides its corner by the edge's end), and
# the mesh is certified.
set -u
source "$(dirname "$0")/lib.sh"
e2e_begin
/usr/bin/python3 "$CDT3_SRC/corpora/generate-large" "$work" --only bumpy_sphere_6 >/dev/null || exit 1
e2e_pair "$work/bumpy_sphere_6.off" "$work/b6"
if [ "$E2E_MRC" != 0 ] || [ "$E2E_VRC" != 0 ]; then
  echo "FAILED: bumpy_sphere_6: mesh exit $E2E_MRC, verify $E2E_VRC: $(tail -2 "$work/b6.log") $(grep FAIL "$work/b6.vlog" 2>/dev/null | head -2)"
  fail=1
else
  echo "ok: bumpy_sphere_6: certified"
fi
dropped=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("events", {}).get("facets.merged_region_outside_dropped", 0))' "$work/b6.json" 2>/dev/null || echo "?")
if [ "$dropped" != 0 ]; then
  echo "FAILED: bumpy_sphere_6: $dropped region triangles of merged facets dropped as outside their members"
  fail=1
fi
exit $fail
