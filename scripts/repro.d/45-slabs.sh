#!/usr/bin/env bash
# The hardest family of inputs the team knows for facet recovery: the generated stack of
# ten slabs 1e-5 thin (slab_stack_10_thin) with its vertices jittered by
# relative 4.5e-7, 1e-6 and 2e-6 (a few percent of the thickness), seeds 1-40
# each: every run meshed (120 s limit) and every output verified. Writes
# OUT/45-slabs.section.md.
set -uo pipefail
out=$1
bin=${CDT3_BIN:-build/bin}
w=$out/slabs
mkdir -p "$w"
corpora/generate "$w/gen" > /dev/null || { echo "  corpora/generate failed: slab sweep skipped"; exit 0; }
base=$w/gen/slab_stack_10_thin.poly
tsv=$w/slabs.tsv
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
: > "$tsv"
t0=$SECONDS
for e in 4.5e-7 1e-6 2e-6; do
  for s in $(seq 1 40); do
    in=$w/in.poly
    "$bin/cdt3" perturb "$base" "$in" --mode jitter --eps "$e" --seed "$s" -q
    timeout 120 "$bin/cdt3" mesh "$in" -o "$w/m" -q --stats "$w/m.json" 2> "$w/err"
    rc=$?
    verdict=- pts=-
    if [ $rc -eq 0 ]; then
      if "$bin/cdt3-verify" --plc "$in" "$w/m" > "$w/v" 2>&1; then verdict=certified; else verdict=rejected; fi
      pts=$("$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))["steiner"]["total"])' "$w/m.json")
    fi
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$e" "$s" "$rc" "$verdict" "$pts" "$(tail -1 "$w/err" | cut -c1-160)" >> "$tsv"
    rm -f "$w"/m.*
  done
done
echo "-- slabs: $((SECONDS - t0)) s, 120 runs"
"$PY" - "$tsv" "$((SECONDS - t0))" > "$out/45-slabs.section.md" <<'PYEOF'
import sys, statistics
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])]
print("## Jittered stacked thin slabs")
print()
print("`slab_stack_10_thin` (`corpora/generate`: ten slabs 1e-5 thin) jittered with `cdt3 perturb "
      "--mode jitter`, seeds 1-40 for each E; every run `cdt3 mesh` (120 s limit), every output "
      "`cdt3-verify`; {} s in all. certified = exit 0 and CERTIFIED; rejected = exit 0 but the "
      "verifier rejected the mesh (a bug); exit N = a clean error.".format(sys.argv[2]))
print()
print("| E | runs | certified | rejected | clean errors | median Steiner points (certified) | failing seeds (exit) |")
print("|---|---|---|---|---|---|---|")
for e in sorted({r[0] for r in rows}, key=float):
    rs = [r for r in rows if r[0] == e]
    cert = [int(r[4]) for r in rs if r[3] == "certified"]
    rej = sum(1 for r in rs if r[3] == "rejected")
    err = sum(1 for r in rs if r[2] != "0")
    med = "{:g}".format(statistics.median(cert)) if cert else "-"
    fails = ", ".join("{} ({})".format(r[1], r[2] if r[2] != "0" else "rejected") for r in rs if r[3] != "certified") or "-"
    print("| {} | {} | {} | {} | {} | {} | {} |".format(e, len(rs), len(cert), rej, err, med, fails))
msgs = sorted({r[5] for r in rows if r[2] != "0"})
if msgs:
    print()
    print("Messages of the clean errors (input path left out):")
    print()
    for m in msgs[:10]:
        print("- `{}`".format(m.split(": ", 1)[-1]))
PYEOF
