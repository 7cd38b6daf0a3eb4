#!/usr/bin/env bash
# Speed of cdt3-verify against the build it checks (verify/scripts/speed.py):
# random points (160000, about 1.07M tets; --full: 1000000), Delaunay
# tetrahedralization by cdt3 and by TetGen, each verified in --hull mode with 1
# and 2 threads; the ratio verify time / the mesher's build time (targets: at
# most 1.0 for cdt3's mesh, which carries its claims, and 3 for TetGen's).
# Writes OUT/25-verify-speed.section.md.
set -uo pipefail
out=$1
bin=${CDT3_BIN:-build/bin}
points=160000
[ "${CDT3_REPRO_FULL:-0}" = 1 ] && points=1000000
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
t0=$SECONDS
rc=0
"$PY" verify/scripts/speed.py --verify "$bin/cdt3-verify" --cdt3 "$bin/cdt3" --points "$points" \
  --repeat 3 --work "$out/verify-speed" > "$out/verify-speed.txt" 2>&1 || rc=$?
rm -rf "$out/verify-speed"
echo "-- verifier speed: exit $rc, $((SECONDS - t0)) s"
{
  echo "## Verifier speed (\`verify/scripts/speed.py\`)"
  echo
  echo "cdt3-verify in --hull mode against the mesher that built the mesh, $points random points,"
  echo "best of 3 runs, exit $rc; the ratios are verify time / that mesher's build time. Targets:"
  echo "at most 1.0 for cdt3's mesh (it carries cdt3's claims), at most 3 for a foreign one (TetGen's)."
  echo
  cat "$out/verify-speed.txt"
} > "$out/25-verify-speed.section.md"
tail -4 "$out/verify-speed.txt"
exit 0
