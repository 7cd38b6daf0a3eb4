#!/usr/bin/env bash
# invalid_cli.sh -- `cdt3 mesh` on invalid PLCs: exit 3, one message
# "FILE:LINE: what is wrong" naming the elements, no output file. Then facet
# merging seen through --stats: a coplanar soup of a cube (12 triangles)
# becomes 6 facets, 12 with --no-merge, and a fold above the tolerance stays.
set -uo pipefail
bin=${CDT3_BIN:-build/bin}/cdt3
[ -x "$bin" ] || { echo "FAIL: $bin not built"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

# A unit cube as .poly (points 1..8, facets on lines 12..23), plus EXTRA
# points (ids from 9) and EXTRA facets / segments given by the caller.
cube() { # $1 extra point lines, $2 extra facet lines, $3 number of extra facets
  local np=$((8 + $(printf "%s" "$1" | grep -c .)))
  {
    echo "$np 3 0 0"
    echo "1 0 0 0"; echo "2 1 0 0"; echo "3 0 1 0"; echo "4 1 1 0"
    echo "5 0 0 1"; echo "6 1 0 1"; echo "7 0 1 1"; echo "8 1 1 1"
    printf "%s" "$1"
    echo "$((6 + $3)) 0"
    echo "1"; echo "4 1 3 4 2"
    echo "1"; echo "4 5 6 8 7"
    echo "1"; echo "4 1 2 6 5"
    echo "1"; echo "4 3 7 8 4"
    echo "1"; echo "4 1 5 7 3"
    echo "1"; echo "4 2 4 8 6"
    printf "%s" "$2"
    echo "0"; echo "0"
  }
}

expect() { # name file pattern
  local name=$1 f=$2 pat=$3
  "$bin" mesh "$f" -o "$tmp/out" -q > "$tmp/log" 2>&1
  local rc=$?
  local msg
  msg=$(cat "$tmp/log")
  if [ $rc -ne 3 ]; then echo "FAIL $name: exit $rc (want 3): $msg"; fail=$((fail + 1)); return; fi
  if ! grep -qE "$pat" "$tmp/log"; then echo "FAIL $name: message '$msg' does not match '$pat'"; fail=$((fail + 1)); return; fi
  if [ "$(grep -c . "$tmp/log")" -ne 1 ]; then echo "FAIL $name: more than one line: $msg"; fail=$((fail + 1)); return; fi
  if ls "$tmp"/out.* > /dev/null 2>&1; then echo "FAIL $name: output left behind"; fail=$((fail + 1)); return; fi
  echo "ok   $name: $msg"
}

# what collapses when coincident points merge is dropped (one warning), and
# what is left is checked like any PLC
collapsed() { # name file pattern: exit 0, the warning matches
  local name=$1 f=$2 pat=$3
  "$bin" mesh "$f" -o "$tmp/col" > "$tmp/log" 2>&1
  local rc=$?
  if [ $rc -ne 0 ] || ! grep -qE "$pat" "$tmp/log"; then
    echo "FAIL $name: exit $rc (want 0 and '$pat'): $(cat "$tmp/log")"; fail=$((fail + 1)); return
  fi
  rm -f "$tmp"/col.*
  echo "ok   $name: $(grep warning "$tmp/log")"
}
cube "" $'1\n3 1 2 1\n' 1 > "$tmp/rep.poly"
expect "repeated vertex (a malformed record)" "$tmp/rep.poly" 'rep\.poly:24: .*repeats vertex 1'
cube $'9 1 1 1\n' $'1\n4 8 4 3 9\n' 1 > "$tmp/coinc.poly"
expect "coinciding vertices: a triangle on a face" "$tmp/coinc.poly" 'coinc\.poly:24: facets 7 and 4 intersect'
cube $'9 2 2 2\n' $'1\n3 1 8 9\n' 1 > "$tmp/area.poly"
expect "zero area" "$tmp/area.poly" 'area\.poly:24: facet 7 has zero area'
cube $'9 0 1 1\n' $'1\n2 7 9\n' 1 > "$tmp/zlen.poly"
collapsed "zero-length segment" "$tmp/zlen.poly" 'zlen\.poly:24: facet 7 collapses and is dropped \(its points 7 and 9 coincide\)'
cube $'9 0.5 0 0\n' "" 0 > "$tmp/vseg.poly"
collapsed "vertex exactly in a segment (split there)" "$tmp/vseg.poly" \
  'vseg\.poly:10: point 9 lies on segment 1-2 \(line 12\), strictly between its ends; the segment is split there \(1 segment split at 1 point in all\)'
cube $'9 0.25 0.5 1\n' "" 0 > "$tmp/vfac.poly"
expect "vertex on a facet" "$tmp/vfac.poly" 'vfac\.poly:10: point 9 lies on facet 2 \(line 14\)'
cube $'9 0.5 -1 0.5\n10 0.5 2 0.5\n11 -1 0.5 0.5\n12 2 0.5 0.5\n' $'1\n2 9 10\n1\n2 11 12\n' 2 > "$tmp/sseg.poly"
expect "two segments crossing" "$tmp/sseg.poly" 'sseg\.poly:27: segments 9-10 and 11-12 cross'
cube $'9 0.5 0.5 0.5\n10 0.5 0.5 1.5\n' $'1\n2 9 10\n' 1 > "$tmp/sfac.poly"
expect "segment crossing a facet" "$tmp/sfac.poly" 'sfac\.poly:25: segment 9-10 crosses facet 2 \(line 15\)'
cube $'9 0.2 0.5 0.5\n10 0.8 0.5 0.5\n11 0.5 0.5 1.5\n' $'1\n3 9 10 11\n' 1 > "$tmp/ffac.poly"
expect "two facets intersecting" "$tmp/ffac.poly" 'ffac\.poly:26: facets 7 and 2 intersect'

# ---- merging through the stats JSON
soup() { # $1: z of the top face's centre (1 = flat)
  echo "OFF"; echo "9 14 0"
  echo "0 0 0"; echo "1 0 0"; echo "0 1 0"; echo "1 1 0"; echo "0 0 1"; echo "1 0 1"; echo "0 1 1"; echo "1 1 1"
  echo "0.5 0.5 $1"
  echo "3 0 2 3"; echo "3 0 3 1"
  echo "3 4 5 8"; echo "3 5 7 8"; echo "3 7 6 8"; echo "3 6 4 8"
  echo "3 0 1 5"; echo "3 0 5 4"; echo "3 2 6 7"; echo "3 2 7 3"
  echo "3 0 4 6"; echo "3 0 6 2"; echo "3 1 3 7"; echo "3 1 7 5"
}
merged() { # file opts... -> facets_in facets_merged
  "$bin" mesh "$@" -o "$tmp/m" -q --stats "$tmp/s.json" > "$tmp/log" 2>&1
  local rc=$?
  if [ $rc -ne 0 ] && [ $rc -ne 1 ]; then echo "rc$rc"; return; fi
  /usr/bin/python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print(s["facets_in"], s["facets_merged"])' "$tmp/s.json"
}
check_merge() { # name want args...
  local name=$1 want=$2; shift 2
  local got
  got=$(merged "$@")
  if [ "$got" = "$want" ]; then echo "ok   $name: facets $got"; else echo "FAIL $name: facets '$got', want '$want' ($(cat "$tmp/log"))"; fail=$((fail + 1)); fi
}
soup 1 > "$tmp/soup.off"
check_merge "coplanar soup merges" "14 6" "$tmp/soup.off"
check_merge "--no-merge" "14 14" "$tmp/soup.off" --no-merge
soup 1.000001 > "$tmp/fold.off"
check_merge "fold above tolerance kept (coplanarity rule alone)" "14 9" "$tmp/fold.off" --merge-angle 0
check_merge "fold within --merge-tol 1e-5" "14 6" "$tmp/fold.off" --merge-tol 1e-5 --merge-angle 0
check_merge "fold within 0.1 degree of flat: merged by default" "14 6" "$tmp/fold.off"
soup 1.01 > "$tmp/fold2.off"
check_merge "fold of 1.1 degrees kept by default" "14 9" "$tmp/fold2.off"
check_merge "fold within --merge-angle 2" "14 6" "$tmp/fold2.off" --merge-angle 2
# binary STL has no lines: the message names the elements and no "(line 0)"
/usr/bin/python3 - "$tmp/crossed.stl" <<'PYEOF'
import struct, sys
V = [(0,0,0),(1,0,0),(1,1,0),(0,1,0),(0,0,1),(1,0,1),(1,1,1),(0,1,1)]
T = [(0,2,1),(0,3,2),(4,5,6),(4,6,7),(0,1,5),(0,5,4),(1,2,6),(1,6,5),(2,3,7),(2,7,6),(3,0,4),(3,4,7)]
tris = [[V[i] for i in t] for t in T] + [[(0.5,0.5,-0.5),(0.6,0.5,1.5),(0.5,0.6,0.5)]]
with open(sys.argv[1], "wb") as f:
    f.write(b"\0" * 80 + struct.pack("<I", len(tris)))
    for t in tris:
        f.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0")
PYEOF
expect "binary STL: no line numbers" "$tmp/crossed.stl" 'crossed\.stl: (facets [0-9]+ and [0-9]+ intersect|segment [0-9-]+ crosses facet [0-9]+)'
if grep -q "line 0" "$tmp/log"; then echo "FAIL binary STL: 'line 0' in '$(cat "$tmp/log")'"; fail=$((fail + 1)); fi
echo "invalid_cli: $fail failed"
[ $fail = 0 ]
