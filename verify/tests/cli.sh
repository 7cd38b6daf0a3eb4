#!/usr/bin/env bash
# cli.sh -- cdt3-verify's command line: help, usage errors (2), unreadable
# input (3, "FILE:LINE: what"), a certified mesh (0) with its JSON certificate,
# failing meshes (1) read from files (0- and 1-based, attributes, markers,
# extra .face columns), and TetGen's 0-based output when tetgen is installed.
set -u
V="${CDT3_BIN:?}/cdt3-verify"
W=$(mktemp -d /tmp/cdt3-vf-cli.XXXXXX)
trap 'rm -rf "$W"' EXIT
fails=0
pass=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
expect_rc() { # want cmd...
  local want=$1; shift
  "$@" > "$W/out" 2>&1
  local rc=$?
  if [ "$rc" -eq "$want" ]; then ok; else bad "exit $rc, expected $want: $*"; sed 's/^/    /' "$W/out" | head -20; fi
}
expect_out() { # pattern
  if grep -qE -- "$1" "$W/out"; then ok; else bad "output lacks /$1/"; sed 's/^/    /' "$W/out" | head -20; fi
}

# a unit cube (PLC) and a valid mesh of it: 6 tets, 12 boundary subfaces
cat > "$W/cube.poly" <<'P'
8 3 0 0
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
5 0 0 1
6 1 0 1
7 1 1 1
8 0 1 1
6 1
1 0 1
4 1 4 3 2
1 0 2
4 5 6 7 8
1 0 3
4 1 2 6 5
1 0 4
4 2 3 7 6
1 0 5
4 3 4 8 7
1 0 6
4 4 1 5 8
0
0
P
cat > "$W/m.node" <<'P'
# a comment line
8  3  1  1
1 0 0 0  0.5  1
2 1 0 0  0.5  1
3 1 1 0  0.5  1
4 0 1 0  0.5  1
5 0 0 1  0.5  1
6 1 0 1  0.5  1
7 1 1 1  0.5  1
8 0 1 1  0.5  1
P
cat > "$W/m.ele" <<'P'
6 4 0
1 1 2 3 7
2 1 3 4 7
3 1 4 8 7
4 1 8 5 7
5 1 5 6 7
6 1 6 2 7
P
cat > "$W/m.face" <<'P'
12 1
1  1 2 3  1   7 0
2  1 3 4  1   7 0
3  5 6 7  2   7 0
4  8 5 7  2   7 0
5  1 5 6  3   7 0
6  1 6 2  3   7 0
7  2 3 7  4   7 0
8  6 2 7  4   7 0
9  3 4 7  5   7 0
10  4 8 7  5   7 0
11  1 4 8  6   7 0
12  1 8 5  6   7 0
P

expect_rc 0 "$V" --help
expect_out "--merge-tol"
expect_out "exit status"
expect_rc 0 "$V" --version
expect_rc 2 "$V"
expect_rc 2 "$V" --plc "$W/cube.poly"
expect_rc 2 "$V" --plc "$W/cube.poly" "$W/m" --frobnicate
expect_rc 2 "$V" --plc "$W/cube.poly" "$W/m" --tol abc
expect_rc 2 "$V" --plc "$W/cube.poly" "$W/m" --merge-angle 95
expect_rc 2 "$V" --plc "$W/cube.poly" "$W/m" --merge-angle abc
expect_rc 0 "$V" --plc "$W/cube.poly" "$W/m" --merge-angle 0.1
expect_rc 2 "$V" --plc "$W/cube.poly" "$W/m" "$W/m"

expect_rc 0 "$V" --plc "$W/cube.poly" "$W/m" --json "$W/cert.json"
expect_out "^CERTIFIED"
for c in P V T S F D N; do expect_out "^$c PASS"; done
expect_rc 0 "$V" --plc "$W/cube.poly" "$W/m.node" -q
expect_out "^CERTIFIED"
expect_rc 0 "$V" --hull --plc "$W/cube.poly" "$W/m"
# the certificate parses and says what held
if /usr/bin/python3 - "$W/cert.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
assert c["certified"] is True, c
assert c["held"] == list("PVTSFDNR"), c["held"]
assert len(c["mesh"]["node"]) == 16 and len(c["plc"]["fnv1a64"]) == 16
assert c["checks"]["T"]["counts"]["tets"] == 6
assert c["checks"]["D"]["result"] == "pass"
assert c["tol_rel"] == 1e-12 and c["merge_tol"] == 1e-8
PY
then ok; else bad "certificate content"; fi

# unreadable inputs: exit 3 and FILE:LINE:
expect_rc 3 "$V" --plc "$W/nothere.poly" "$W/m"
expect_rc 3 "$V" --plc "$W/cube.poly" "$W/nothere"
expect_out "nothere.node: cannot open"
cp "$W/m.node" "$W/b.node"; cp "$W/m.face" "$W/b.face"
sed 's/^3 1 4 8 7$/3 1 4 x 7/' "$W/m.ele" > "$W/b.ele"
expect_rc 3 "$V" --plc "$W/cube.poly" "$W/b"
expect_out "b.ele:4: node index: expected an integer"
head -5 "$W/m.ele" > "$W/b.ele"
expect_rc 3 "$V" --plc "$W/cube.poly" "$W/b"
expect_out "b.ele:6: unexpected end of file: 4 of 6 tetrahedra read"
sed 's/^5 0 0 1  0.5  1$/5 0 0 1e999  0.5  1/' "$W/m.node" > "$W/b.node"; cp "$W/m.ele" "$W/b.ele"
expect_rc 3 "$V" --plc "$W/cube.poly" "$W/b"
expect_out "b.node:7: coordinate: not a finite number"
echo '{"steiner": {"total": 0,' > "$W/s.json"
expect_rc 3 "$V" --plc "$W/cube.poly" "$W/m" --stats "$W/s.json"
expect_out "s.json:2: "

# failing meshes: exit 1 and the check that fails
cp "$W/m.node" "$W/b.node"; cp "$W/m.face" "$W/b.face"
sed 's/^3 1 4 8 7$/3 1 4 9 7/' "$W/m.ele" > "$W/b.ele"
expect_rc 1 "$V" --plc "$W/cube.poly" "$W/b"
expect_out "^V FAIL .*tet 3: node 9 does not name a point"
expect_out "^T SKIP \(V failed\)"
expect_out "^NOT CERTIFIED"
sed 's/^3 1 4 8 7$/3 4 1 8 7/' "$W/m.ele" > "$W/b.ele"
expect_rc 1 "$V" --plc "$W/cube.poly" "$W/b"
expect_out "^T FAIL .*tet 3: orient3d < 0"
cp "$W/m.ele" "$W/b.ele"; head -12 "$W/m.face" | sed '1s/^12 1$/11 1/' > "$W/b.face"
expect_rc 1 "$V" --plc "$W/cube.poly" "$W/b"
expect_out "^T FAIL .*is not a subface in .face"
sed '$d' "$W/m.ele" | sed '1s/^6 4 0$/5 4 0/' > "$W/b.ele"; cp "$W/m.face" "$W/b.face"
expect_rc 1 "$V" --plc "$W/cube.poly" "$W/b"
expect_out "^T FAIL"
cp "$W/m.ele" "$W/b.ele"
sed 's/^7 1 1 1  0.5  1$/7 1 1 1.0000000000000002  0.5  1/' "$W/m.node" > "$W/b.node"
expect_rc 1 "$V" --plc "$W/cube.poly" "$W/b"
expect_out "^V FAIL .*input point 6 \(1, 1, 1\) is not a mesh vertex"
# stats that disagree
echo '{"steiner": {"total": 3, "segment": 0, "facet": 0, "interior": 3}, "tets": 6}' > "$W/s.json"
expect_rc 1 "$V" --plc "$W/cube.poly" "$W/m" --stats "$W/s.json"
expect_out "^N FAIL .*steiner.total = 3, the verifier counts 0"
echo '{"steiner": {"total": 0, "segment": 0, "facet": 0, "interior": 0}, "tets": 6, "points_out": 8}' > "$W/s.json"
expect_rc 0 "$V" --plc "$W/cube.poly" "$W/m" --stats "$W/s.json"
expect_out "stats=compared"

# cdt3's own layout: kind column declared by the header comment
{ echo "# cdt3 mesh points; attribute: point kind (0 input, 1 segment, 2 facet, 3 volume)"
  echo "8 3 1 1"; sed -n '3,10p' "$W/m.node" | awk '{print $1, $2, $3, $4, 0, 1}'; } > "$W/k.node"
cp "$W/m.ele" "$W/k.ele"; cp "$W/m.face" "$W/k.face"
expect_rc 0 "$V" --plc "$W/cube.poly" "$W/k"
expect_out "kind_column=compared mismatches=0"
sed 's/^3 1 1 0 0 1$/3 1 1 0 2 1/' "$W/k.node" > "$W/k2.node"; mv "$W/k2.node" "$W/k.node"
expect_rc 1 "$V" --plc "$W/cube.poly" "$W/k"
expect_out "^N FAIL .*point 3 \(1, 1, 0\): the .node kind column says 2, the verifier finds 0"

# --threads: usage, and results independent of it (a mesh large enough for
# several ranges; a failing copy with violations in more than one range)
expect_rc 2 "$V" --plc "$W/cube.poly" "$W/m" --threads 0
expect_rc 2 "$V" --plc "$W/cube.poly" "$W/m" --threads 2.5
expect_rc 0 "$V" --plc "$W/cube.poly" "$W/m" --threads 1
if command -v tetgen > /dev/null 2>&1; then
  /usr/bin/python3 - "$W/big.node" <<'PY2'
import random, sys
r = random.Random(7)
with open(sys.argv[1], "w") as f:
    f.write("12000 3 0 0\n")
    for i in range(12000):
        f.write("%d %.17g %.17g %.17g\n" % (i + 1, r.random(), r.random(), r.random()))
PY2
  (cd "$W" && tetgen -Q big.node > /dev/null 2>&1)
  "$V" --hull --plc "$W/big.node" "$W/big.1" --threads 1 > "$W/t1" 2>&1; r1=$?
  "$V" --hull --plc "$W/big.node" "$W/big.1" --threads 2 > "$W/t2" 2>&1; r2=$?
  [ $r1 -eq 0 ] && [ $r2 -eq 0 ] && cmp -s "$W/t1" "$W/t2" && ok || bad "big DT: --threads 1/2 differ or fail"
  # reverse tets 10, 40000 and 70000: T fails; first witness from the first range
  awk 'NR==1 {print; next} {if ($1 == 10 || $1 == 40000 || $1 == 70000) {t = $2; $2 = $3; $3 = t} print}' \
    "$W/big.1.ele" > "$W/bad.1.ele"
  cp "$W/big.1.node" "$W/bad.1.node"
  "$V" --hull --plc "$W/big.node" "$W/bad.1" --threads 1 > "$W/t1" 2>&1; r1=$?
  "$V" --hull --plc "$W/big.node" "$W/bad.1" --threads 2 > "$W/t2" 2>&1; r2=$?
  [ $r1 -eq 1 ] && [ $r2 -eq 1 ] && cmp -s "$W/t1" "$W/t2" && ok || bad "reversed tets: --threads 1/2 differ"
  cp "$W/t2" "$W/out"; expect_out "^T FAIL [0-9]+ violations; first: tet 10: orient3d < 0"
else
  echo "tetgen not installed: thread-count comparison skipped"
fi

# a .poly that takes its points from a .node: both hashed in the certificate
{ echo "0 3 0 0"; sed -n '/^6 1$/,$p' "$W/cube.poly"; } > "$W/split.poly"
sed -n '1,9p' "$W/cube.poly" > "$W/split.node"
expect_rc 0 "$V" --plc "$W/split.poly" "$W/m" --json "$W/cert2.json"
if /usr/bin/python3 - "$W/cert2.json" <<'PY2'
import json, sys
c = json.load(open(sys.argv[1]))
n = c["plc"]["node"]
assert n and n["path"].endswith("split.node") and len(n["fnv1a64"]) == 16, c["plc"]
PY2
then ok; else bad "certificate lacks the .node of a .poly"; fi

# TetGen's own output, 0-based (-z) and 1-based
if command -v tetgen > /dev/null 2>&1; then
  (cd "$W" && tetgen -pO0zQ cube.poly > /dev/null 2>&1)
  expect_rc 0 "$V" --plc "$W/cube.poly" "$W/cube.1"
  head -2 "$W/cube.1.node" | tail -1 | grep -q '^ *0 ' && ok || bad "tetgen -z did not write 0-based"
  (cd "$W" && tetgen -pO0nnQ cube.poly > /dev/null 2>&1)
  expect_rc 0 "$V" --plc "$W/cube.poly" "$W/cube.1"
else
  echo "tetgen not installed: its output not tried here"
fi

echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
