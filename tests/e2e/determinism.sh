#!/usr/bin/env bash
# determinism.sh -- same input, options and seed give bit-identical output:
# each input is meshed three times (the third with --threads 2, which must not
# matter) and the .node .ele .face .edge files compared byte for byte. Inputs
# exercise every phase: example.poly (REMESHREGION), a Chazelle polyhedron
# (segment Steiner points), a rotated star prism (facet Steiner points,
# REFINEREGION) and a jittered gear (REMESHCAVITY). A different seed must
# still give a valid mesh (certified, or one of the verifier's documented
# limitations, see lib.sh). Two larger inputs use the threads of the Delaunay
# phase: 120000 random points (.node) and a cube holding 70000 random points
# (.poly, past the size from which the pipeline builds in parallel); meshed
# with 1, 2 and 3 threads, the outputs must be identical and certified.
set -u
source "$(dirname "$0")/lib.sh"
e2e_need_tools
[ -x /usr/bin/python3 ] || { echo "SKIP: /usr/bin/python3 missing"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 corpora/generate "$work/gen" --only chazelle_4 >/dev/null 2>&1 || exit 1
/usr/bin/python3 corpora/generate "$work/gen" --only star_12 >/dev/null 2>&1 || exit 1
"$CDT3_BIN/cdt3" perturb "$work/gen/star_12.poly" "$work/star_12_rot1.poly" --mode rotate --seed 1 -q || exit 1
inputs="examples/cube.poly $work/gen/chazelle_4.poly $work/star_12_rot1.poly"
[ -f /usr/share/doc/tetgen/examples/example.poly ] && inputs="$inputs /usr/share/doc/tetgen/examples/example.poly"
if [ -n "${CDT3_CORPORA:-}" ] && [ -f "$CDT3_CORPORA/A_classic_plc/tgi__gear.poly" ]; then
  "$CDT3_BIN/cdt3" perturb "$CDT3_CORPORA/A_classic_plc/tgi__gear.poly" "$work/gear_jit.poly" --mode jitter --eps 1e-9 -q || exit 1
  inputs="$inputs $work/gear_jit.poly"
fi
fail=0
for in in $inputs; do
  b=$(basename "$in")
  b=${b%.*}
  e2e_mesh "$in" "$work/$b.a" || { echo "$b: cdt3 failed: $(cat "$work/$b.a.log")"; fail=1; continue; }
  e2e_mesh "$in" "$work/$b.b" || { echo "$b: second run failed"; fail=1; continue; }
  e2e_mesh "$in" "$work/$b.c" --threads 2 || { echo "$b: --threads 2 failed"; fail=1; continue; }
  for ext in node ele face edge; do
    for r in b c; do
      cmp -s "$work/$b.a.$ext" "$work/$b.$r.$ext" || { echo "$b: run $r differs in .$ext"; fail=1; }
    done
  done
  set -- $(e2e_steiner "$work/$b.a")
  echo "$b: 3 identical runs, $(wc -l <"$work/$b.a.ele") .ele lines, steiner ${1:-?}"
  mrc=0 vrc=0
  e2e_mesh "$in" "$work/$b.s" --seed 7 || mrc=$?
  [ $mrc = 0 ] && { e2e_verify "$in" "$work/$b.s" || vrc=$?; }
  c=$(e2e_classify "$in" "$work/$b.s" $mrc $vrc)
  echo "$b: --seed 7: $c"
  [ "$c" = FAIL ] && fail=1
done
/usr/bin/python3 - "$work" <<'PYEOF'
import random, sys
w = sys.argv[1]
rnd = random.Random(17)
pts = [(rnd.random(), rnd.random(), rnd.random()) for _ in range(120000)]
with open(w + "/cloud.node", "w") as f:
    f.write("%d 3 0 0\n" % len(pts))
    for i, p in enumerate(pts):
        f.write("%d %.17g %.17g %.17g\n" % (i, *p))
corners = [(x, y, z) for x in (-0.5, 1.5) for y in (-0.5, 1.5) for z in (-0.5, 1.5)]
inner = pts[:70000]
quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
with open(w + "/filled_cube.poly", "w") as f:
    f.write("%d 3 0 0\n" % (8 + len(inner)))
    for i, p in enumerate(corners + inner):
        f.write("%d %.17g %.17g %.17g\n" % (i, *p))
    f.write("6 0\n")
    for q in quads:
        f.write("1\n4 %d %d %d %d\n" % q)
    f.write("0\n0\n")
PYEOF
for in in "$work/cloud.node" "$work/filled_cube.poly"; do
  b=$(basename "$in")
  b=${b%.*}
  for t in 1 2 3; do
    e2e_mesh "$in" "$work/$b.t$t" --threads $t || { echo "$b: --threads $t failed: $(cat "$work/$b.t$t.log")"; fail=1; continue 2; }
  done
  for ext in node ele face edge; do
    [ -f "$work/$b.t1.$ext" ] || continue
    for t in 2 3; do
      cmp -s "$work/$b.t1.$ext" "$work/$b.t$t.$ext" || { echo "$b: --threads $t differs in .$ext"; fail=1; }
    done
  done
  vrc=0 hull=
  case $in in *.node) hull=1 ;; esac # points only: the hull's Delaunay tetrahedralization
  E2E_HULL=$hull e2e_verify "$in" "$work/$b.t2" || vrc=$?
  c=$(e2e_classify "$in" "$work/$b.t2" 0 $vrc)
  echo "$b: identical with 1, 2, 3 threads, $(wc -l <"$work/$b.t1.ele") .ele lines; --threads 2: $c"
  [ "$c" = FAIL ] && fail=1
done
[ $fail = 0 ] && echo "determinism: all identical"
exit $fail
