#!/usr/bin/env bash
# bars.sh -- the progress bars of cdt3-bench (mesh, dt) and scripts/fuzz: drawn
# on a terminal (script(1) gives one), never into a pipe or a file; drawn on
# --progress-fd N while stderr goes to a log (how scripts/repro shows them).
set -u
bin=${CDT3_BIN:?CDT3_BIN is not set}
[ -x "$bin/cdt3-bench" ] || { echo "SKIP: $bin/cdt3-bench not built"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
no() { echo "FAIL: $*"; fail=1; }
bar=$'\r\e\\[K\\[[#.]*\\] '
mesh="$bin/cdt3-bench mesh --inputs examples/cube.poly examples/cube.poly --algos new,classic --vs none"
script -qec "$mesh" /dev/null > "$tmp/t1" 2>&1
grep -aq "${bar}3/4 runs" "$tmp/t1" || { no "cdt3-bench mesh: no bar on a terminal"; cat -v "$tmp/t1" | head -5; }
$mesh > "$tmp/p1" 2>&1
grep -aq $'\r' "$tmp/p1" && no "cdt3-bench mesh: a bar into a pipe"
grep -aq "cube.poly cdt3-classic: ok" "$tmp/p1" || no "cdt3-bench mesh: no run lines"
script -qec "bash -c 'exec 3>&2; $mesh --progress-fd 3 2> $tmp/log'" /dev/null > "$tmp/t2" 2>&1
grep -aq "${bar}3/4 runs" "$tmp/t2" || no "cdt3-bench mesh --progress-fd 3: no bar"
grep -aq $'\r' "$tmp/log" && no "cdt3-bench mesh --progress-fd 3: a bar in the log"
script -qec "$bin/cdt3-bench dt --points 2000 --vs none --repeat 2" /dev/null > "$tmp/t3" 2>&1
grep -aq "${bar}1/2 runs" "$tmp/t3" || { no "cdt3-bench dt: no bar on a terminal"; cat -v "$tmp/t3" | head -5; }
fuzz="/usr/bin/python3 scripts/fuzz --budget 3 --mesher cdt3-new --bases examples --bin $bin --no-minimize --out $tmp/fz"
script -qec "$fuzz" /dev/null > "$tmp/t4" 2>&1
grep -aq "${bar}2/3 cases, 0 bad" "$tmp/t4" || { no "scripts/fuzz: no bar on a terminal"; cat -v "$tmp/t4" | head -5; }
$fuzz > "$tmp/p4" 2>&1
grep -aq $'\r' "$tmp/p4" && no "scripts/fuzz: a bar into a pipe"
[ $fail = 0 ] && echo "bars: all checks passed"
exit $fail
