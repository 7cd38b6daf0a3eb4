#!/usr/bin/env bash
# progress.sh -- what cdt3 mesh prints on stderr: a short run only its summary
# line (-q: nothing); -v one line per phase with its time, -vv also the debug
# detail; a run over about a second the phase lines without -v, on a terminal
# (script(1)) with a progress line, never a '\r' into a pipe; --time-limit
# cancels with exit 6 and writes no mesh (the stats say "cancelled").
set -u
bin=${CDT3_BIN:?CDT3_BIN is not set}/cdt3
[ -x "$bin" ] || { echo "SKIP: $bin not built"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "FAIL: $*"; fail=1; }
phases="read prepare delaunay segments facets carve write"
ex=examples/cube.poly
[ -f /usr/share/doc/tetgen/examples/example.poly ] && ex=/usr/share/doc/tetgen/examples/example.poly

"$bin" mesh examples/cube.poly -o "$tmp/c" 2> "$tmp/err"
[ "$(wc -l < "$tmp/err")" = 1 ] && grep -q "^cdt3: $tmp/c: 8 points" "$tmp/err" || { no "short run: not just the summary line"; cat "$tmp/err"; }
"$bin" mesh examples/cube.poly -o "$tmp/c" -q 2> "$tmp/err"
[ -s "$tmp/err" ] && no "-q printed: $(cat "$tmp/err")"
"$bin" mesh "$ex" -o "$tmp/e" -v 2> "$tmp/v"
"$bin" mesh "$ex" -o "$tmp/e" -vv 2> "$tmp/vv"
for p in $phases; do
  grep -q "^cdt3: $p: [0-9.]* s" "$tmp/v" || no "-v: no '$p: T s' line"
done
nv=$(wc -l < "$tmp/v") nvv=$(wc -l < "$tmp/vv")
echo "$(basename "$ex"): -v $nv lines, -vv $nvv lines"
[ "$nvv" -gt "$nv" ] || no "-vv adds no debug lines"
grep -q "region of" "$tmp/v" && no "-v prints debug lines"

# a long run: 400,000 points, about 2 s here (the phase lines appear once a
# run has taken a second, so the checks of the default mode hold only for a
# run that took longer: the summary line's time says whether this one did)
/usr/bin/python3 -c "
import random
random.seed(3)
n = 400000
print(n, 3, 0, 0)
for i in range(n):
    print(i + 1, random.random(), random.random(), random.random())" > "$tmp/big.node"
took() { sed -n 's/.* in \([0-9.]*\) s\r*$/\1/p' "$1" | tail -1; }
long() { awk -v t="$(took "$1")" 'BEGIN { exit !(t != "" && t >= 1.05) }'; }
"$bin" mesh "$tmp/big.node" -o "$tmp/b" 2> "$tmp/err"
cat "$tmp/err"
[ -n "$(took "$tmp/err")" ] || no "a long run: no summary line with its time"
if long "$tmp/err"; then
  for p in read delaunay write; do
    grep -q "^cdt3: $p: [0-9.]* s" "$tmp/err" || no "a long run has no '$p: T s' line"
  done
else
  echo "NOTE: the long run took $(took "$tmp/err") s, under a second: its phase lines are not checked"
fi
grep -q $'\r' "$tmp/err" && no "progress line written into a pipe"
# on a terminal: with -v the progress line shows from the start, so it must
# show during the Delaunay phase whatever the machine's speed
script -qec "$bin mesh $tmp/big.node -o $tmp/b -v" /dev/null > "$tmp/tty" 2>&1
grep -q $'\r\e\\[Kcdt3: delaunay *[0-9]*%' "$tmp/tty" || { no "-v: no progress line on a terminal"; cat -v "$tmp/tty" | head -5; }
grep -q "cdt3: delaunay: [0-9.]* s" "$tmp/tty" || no "terminal -v: no phase line"
script -qec "$bin mesh $tmp/big.node -o $tmp/b" /dev/null > "$tmp/tty" 2>&1
if long "$tmp/tty"; then
  grep -q "cdt3: delaunay: [0-9.]* s" "$tmp/tty" || no "terminal: no phase line"
fi

# cancellation
rm -f "$tmp/b".*
"$bin" mesh "$tmp/big.node" -o "$tmp/b" --time-limit 0.05 --stats "$tmp/t.json" 2> "$tmp/err"
rc=$?
[ $rc = 6 ] || no "--time-limit: exit $rc, want 6"
grep -q "cancelled by the progress callback (in phase [a-z]*) (--time-limit 0.05 s reached)" "$tmp/err" || { no "--time-limit message"; cat "$tmp/err"; }
ls "$tmp"/b.* >/dev/null 2>&1 && no "--time-limit left mesh files: $(ls "$tmp"/b.*)"
grep -q '"status": "cancelled"' "$tmp/t.json" && grep -q '"exit_code": 6' "$tmp/t.json" || no "stats: not cancelled"
"$bin" mesh examples/cube.poly -o "$tmp/c" --time-limit 0 2>/dev/null
[ $? = 2 ] || no "--time-limit 0 is not a usage error"
[ $fail = 0 ] && echo "progress: all checks passed"
exit $fail
