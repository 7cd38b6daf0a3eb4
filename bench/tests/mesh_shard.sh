#!/usr/bin/env bash
# cdt3-bench mesh --shard K/N and cdt3-bench merge, on one machine: the shards
# partition the input list (every input in exactly one shard, input i in shard
# i mod N + 1, the same on every run), the merge of all shards equals the
# single-process run (times aside) and prints the same table, an empty shard is
# fine, and the merge refuses what is not one complete result set: a shard
# missing, twice, unfinished, of another command, or not a shard file.
set -euo pipefail
bin=${CDT3_BIN:?CDT3_BIN not set}
src=${CDT3_SRC:-$(pwd)}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
cd "$src"
corpora/generate "$tmp/gen" > /dev/null
inputs=(examples/cube.poly "$tmp/gen/schoenhardt_30.poly" "$tmp/gen/magic_tee.poly"
        "$tmp/gen/cube_holes_1.poly" "$tmp/gen/invalid_bowtie.poly" "$tmp/gen/star_5.poly"
        "$tmp/gen/stairs_3.poly")
B() { "$bin/cdt3-bench" "$@" > "$tmp/last.txt" 2>&1 || { cat "$tmp/last.txt"; echo "FAIL: cdt3-bench $*"; exit 1; }; }
common=(--inputs "${inputs[@]}" --algos new,classic --vs none --timeout 120)
B mesh "${common[@]}" --json "$tmp/single.json"
cp "$tmp/last.txt" "$tmp/single.txt"
for k in 1 2 3; do B mesh "${common[@]}" --shard "$k/3" --jsonl "$tmp/s$k.jsonl" --json "$tmp/s$k.json"; done
B mesh "${common[@]}" --shard 2/3 --jsonl "$tmp/s2again.jsonl"
B mesh --inputs examples/cube.poly --algos new --vs none --shard 3/5 --jsonl "$tmp/empty.jsonl"
B merge "$tmp/s3.jsonl" "$tmp/s1.jsonl" "$tmp/s2.jsonl" --json "$tmp/merged.json"
cp "$tmp/last.txt" "$tmp/merged.txt"

expect() { # expect CODE PATTERN ARGS...: cdt3-bench ARGS exits CODE and says PATTERN
  local code=$1 pat=$2 rc=0
  shift 2
  "$bin/cdt3-bench" "$@" > "$tmp/e.txt" 2>&1 || rc=$?
  [ $rc -eq "$code" ] && grep -q -- "$pat" "$tmp/e.txt" ||
    { cat "$tmp/e.txt"; echo "FAIL: cdt3-bench $* exited $rc (want $code, '$pat')"; exit 1; }
}
head -3 "$tmp/s1.jsonl" > "$tmp/cut.jsonl"
expect 1 "in no shard file" merge "$tmp/s1.jsonl" "$tmp/s2.jsonl"
expect 1 "in two shards" merge "$tmp/s1.jsonl" "$tmp/s2.jsonl" "$tmp/s2again.jsonl" "$tmp/s3.jsonl"
expect 1 "did not finish" merge "$tmp/cut.jsonl" "$tmp/s2.jsonl" "$tmp/s3.jsonl"
expect 1 "another command" merge "$tmp/s1.jsonl" "$tmp/empty.jsonl"
expect 1 "not a cdt3-bench mesh JSON lines file" merge "$tmp/single.json"
expect 2 "K/N" mesh --inputs examples/cube.poly --shard 4/3
expect 2 "K/N" mesh --inputs examples/cube.poly --shard 0/3
expect 2 "K/N" mesh --inputs examples/cube.poly --shard 1/3x
expect 2 "no shard files" merge
expect 3 "cannot read" merge "$tmp/nothere.jsonl"

"$PY" - "$tmp" "$src" <<'PYEOF'
import json, os, sys
tmp = sys.argv[1]
sys.path.insert(0, os.path.join(sys.argv[2], "bench", "tests"))
from bench_json import strip_times as strip
fails = []
def lines(p):
    return [json.loads(l) for l in open(os.path.join(tmp, p))]
single = json.load(open(os.path.join(tmp, "single.json")))
names = [i["file"] for i in single["inputs"]]
seen = []
for k in (1, 2, 3):
    ls = lines("s%d.jsonl" % k)
    h = ls[0]
    if (h["format"], h["shard_k"], h["shard_n"], h["inputs_total"]) != ("cdt3-bench-mesh-jsonl-1", k, 3, 7):
        fails.append("shard %d header %s" % (k, h))
    body = ls[1:-1]
    if ls[-1].get("end") is not True or ls[-1]["inputs"] != len(body):
        fails.append("shard %d end line %s" % (k, ls[-1]))
    idx = [l["index"] for l in body]
    if idx != [i for i in range(7) if i % 3 == k - 1]:
        fails.append("shard %d holds inputs %s" % (k, idx))
    for l in body:
        if l["input"]["file"] != names[l["index"]]:
            fails.append("shard %d: index %d is %s" % (k, l["index"], l["input"]["file"]))
    own = json.load(open(os.path.join(tmp, "s%d.json" % k)))
    if [i["file"] for i in own["inputs"]] != [l["input"]["file"] for l in body]:
        fails.append("shard %d: --json and --jsonl hold different inputs" % k)
    seen += idx
if sorted(seen) != list(range(7)):
    fails.append("the shards do not partition the list: %s" % sorted(seen))
a, b = lines("s2.jsonl"), lines("s2again.jsonl")
if [l.get("input", {}).get("file") for l in a] != [l.get("input", {}).get("file") for l in b]:
    fails.append("shard 2/3 twice: different inputs")
e = lines("empty.jsonl")
if len(e) != 2 or e[1].get("inputs") != 0:
    fails.append("an empty shard: %s" % e)
merged = json.load(open(os.path.join(tmp, "merged.json")))
if strip(merged) != strip(single):
    fails.append("merged != single process (times aside)")
if not any(r["status"] != "ok" for i in single["inputs"] for r in i["runs"]):
    fails.append("no run failed: the test needs one that does not finish")
# the printed tables: the same rows once the time and memory columns are cut
def rows(p):
    out = []
    for l in open(os.path.join(tmp, p)):
        f = l.split()
        if len(f) >= 8 and f[1] in ("cdt3-new", "cdt3-classic"):  # not the progress lines
            out.append(f[:3] + f[4:6] + f[7:])
    return out
if rows("merged.txt") != rows("single.txt") or not rows("single.txt"):
    fails.append("merge prints another table than the single process")
for f in fails:
    print("FAIL:", f)
sys.exit(1 if fails else 0)
PYEOF
echo PASS
