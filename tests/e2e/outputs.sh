#!/usr/bin/env bash
# outputs.sh -- cdt3 mesh's output files read back by their users' tools
# (outputs.py: meshio, VTK, an independent TetGen parser): binary and ASCII
# .vtu with the subfaces' .face.vtu, .neigh, -z; the binary file is smaller
# than the ASCII one on a large mesh; a region's maximum volume is warned
# about, and TetGen refines cdt3's output (the README's -rq workflow).
set -u
bin=${CDT3_BIN:?CDT3_BIN is not set}
py=/usr/bin/python3
[ -x "$bin/cdt3" ] || { echo "SKIP: $bin/cdt3 not built"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
# Two boxes stacked: an internal facet between two regions; region 2 asks
# for a maximum volume.
cat > "$tmp/two.poly" <<'POLY'
12 3 0 1
1 0 0 0 1
2 1 0 0 1
3 1 1 0 1
4 0 1 0 1
5 0 0 1 2
6 1 0 1 2
7 1 1 1 2
8 0 1 1 2
9 0 0 2 3
10 1 0 2 3
11 1 1 2 3
12 0 1 2 3
11 1
1 0 1
4 1 2 3 4
1 0 2
4 5 6 7 8
1 0 3
4 9 10 11 12
1 0 4
4 1 2 6 5
1 0 4
4 2 3 7 6
1 0 4
4 3 4 8 7
1 0 4
4 4 1 5 8
1 0 5
4 5 6 10 9
1 0 5
4 6 7 11 10
1 0 5
4 7 8 12 11
1 0 5
4 8 5 9 12
0
2
1 0.5 0.5 0.5 1 -1
2 0.5 0.5 1.5 2 0.01
POLY
# a large point set: arrays of many zlib blocks
"$py" -c "
import random
random.seed(7)
n = 20000
print(n, 3, 0, 0)
for i in range(n):
    print(i + 1, random.random(), random.random(), random.random())" > "$tmp/cloud.node"
inputs=("$tmp/two.poly" "$tmp/cloud.node" examples/cube.poly)
[ -f /usr/share/doc/tetgen/examples/example.poly ] && inputs+=(/usr/share/doc/tetgen/examples/example.poly)
for in in "${inputs[@]}"; do
  name=$(basename "${in%.*}")
  o=$tmp/out-$name
  if ! "$bin/cdt3" mesh "$in" -o "$o" --format tetgen,vtu,neigh -q \
     || ! "$bin/cdt3" mesh "$in" -o "$o.z" --format tetgen --neigh -z -q \
     || ! "$bin/cdt3" mesh "$in" -o "$o.a" --format vtu-ascii -q; then
    echo "FAIL: $name: cdt3 mesh failed"; fail=1; continue
  fi
  echo "== $name"
  "$py" tests/e2e/outputs.py "$o" "$o.z" "$o.a" || fail=1
done
b=$(stat -c %s "$tmp/out-cloud.vtu") a=$(stat -c %s "$tmp/out-cloud.a.vtu")
echo "cloud: binary .vtu $b bytes, ASCII $a bytes"
[ $((b * 2)) -lt "$a" ] || { echo "FAIL: the binary .vtu is not under half the ASCII one"; fail=1; }
# usage errors
"$bin/cdt3" mesh examples/cube.poly -o "$tmp/u" --format vtu,vtu-ascii -q 2>/dev/null
[ $? = 2 ] || { echo "FAIL: --format vtu,vtu-ascii is not a usage error"; fail=1; }
# the region's maximum volume: warned about, with the workflow
"$bin/cdt3" mesh "$tmp/two.poly" -o "$tmp/w" --stats "$tmp/w.json" 2> "$tmp/w.err"
grep -q "1 region asks for a maximum tetrahedron volume (region 2: 0.01), ignored: cdt3 does no quality refinement; use tetgen -rq on the output" "$tmp/w.err" \
  || { echo "FAIL: no warning about the region's maximum volume:"; cat "$tmp/w.err"; fail=1; }
grep -q '"plc.region_max_volume_ignored": 1' "$tmp/w.json" || { echo "FAIL: no plc.region_max_volume_ignored event"; fail=1; }
if command -v tetgen >/dev/null; then
  # the README's workflow: TetGen refines cdt3's mesh, keeping regions and markers
  (cd "$tmp" && tetgen -rqa0.01 -Q w) || { echo "FAIL: tetgen -rq on cdt3's output failed"; fail=1; }
  n0=$(head -1 "$tmp/w.ele" | cut -d' ' -f1) n1=$(awk 'NR==1{print $1}' "$tmp/w.1.ele")
  attr=$(awk 'NR==1{print $3}' "$tmp/w.1.ele")
  echo "tetgen -rqa0.01: $n0 -> $n1 tetrahedra, $attr region attribute column"
  [ "$n1" -gt "$n0" ] && [ "$attr" = 1 ] || { echo "FAIL: tetgen -rq did not refine with regions"; fail=1; }
fi
[ $fail = 0 ] && echo "outputs: all checks passed"
exit $fail
