#!/usr/bin/env bash
# Scale bench: the bumpy-sphere series (corpora/generate-large, k = 4..7: 5k to
# 328k triangles) and every fetched real model of 20,000 triangles or more
# (corpora/fetched/MANIFEST.tsv, which 32-fetched-bench.sh refreshed), through
# cdt3 (new, defaults) and TetGen 1.5 -pO0 in one cdt3-bench mesh run, every
# output verified. Writes OUT/large.tsv (file, category, triangles), OUT/large.json
# and OUT/large.work/NNNN/SYSTEM/ (stats and logs; meshes removed), read by
# scripts/report/large.py.
set -uo pipefail
out=$1
bin=${CDT3_BIN:-build/bin}
timeout=900
[ "${CDT3_REPRO_FULL:-0}" = 1 ] && timeout=1800
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
t0=$SECONDS
gen=$out/large/gen
"$PY" corpora/generate-large "$gen" > "$out/large.gen.log" 2>&1 || { echo "  generate-large failed (see $out/large.gen.log)"; exit 0; }
"$PY" - "$gen/MANIFEST.tsv" corpora/fetched/MANIFEST.tsv "$out/large.tsv" <<'PYEOF'
import csv, os, sys
gen, fetched, dst = sys.argv[1:4]
here = os.path.dirname(os.path.abspath(dst))
rows = []
with open(gen, newline="") as f:
    for r in csv.DictReader(f, delimiter="\t"):
        rows.append((os.path.join(os.path.dirname(os.path.abspath(gen)), r["file"]), "generated:" + r["category"],
                     int(r["triangles"])))
if os.path.isfile(fetched):
    base = os.path.dirname(os.path.abspath(fetched))
    with open(fetched, newline="") as f:
        for r in csv.DictReader(f, delimiter="\t"):
            if r.get("fetch") != "ok" or not r.get("facets", "").isdigit() or int(r["facets"]) < 20000:
                continue
            rows.append((os.path.join(base, r["file"]), r.get("category") or r["package"], int(r["facets"])))
with open(dst, "w", newline="") as g:
    g.write("file\tcategory\ttriangles\n")
    for p, c, t in rows:
        g.write("%s\t%s\t%d\n" % (os.path.relpath(p, here), c, t))
print("  scale bench: %d inputs (%d generated, %d fetched)" % (
    len(rows), sum(c.startswith("generated") for _, c, _ in rows), sum(not c.startswith("generated") for _, c, _ in rows)))
PYEOF
rm -rf "$out/large.work"
rc=0
# three timed runs per system, in turn: one run of a few seconds on a shared
# machine moves a ratio by 20% (the median is kept). Each output is verified
# alone on one thread, as each timed run meshed alone on one thread, so that
# verify / mesh compares like with like.
"$bin/cdt3-bench" mesh --manifest "$out/large.tsv" --algos new --vs tetgen --timeout "$timeout" --repeat 3 \
  --verify-jobs 1 --verify-threads 1 \
  --work "$(cd "$out" && pwd)/large.work" ${CDT3_PROGRESS_FD:+--progress-fd "$CDT3_PROGRESS_FD"} --json "$out/large.json" > "$out/large.txt" 2> "$out/large.log" || rc=$?
# keep the stats and logs, not the meshes
find "$out/large.work" -type f ! -name '*.json' ! -name '*.txt' ! -name '*.err' -delete 2>/dev/null
rm -rf "$gen"
echo $((SECONDS - t0)) > "$out/large.duration_s"
echo "-- scale bench: exit $rc, $((SECONDS - t0)) s"
sed -n '/^system /,$p' "$out/large.txt"
exit 0
