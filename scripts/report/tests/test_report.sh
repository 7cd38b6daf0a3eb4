#!/usr/bin/env bash
# The paper outputs of scripts/report/results.py on a fresh small bench run
# (a few generated PLCs, one of them invalid so that some runs do not finish):
# every Markdown table of the report has its CSV and LaTeX (booktabs) twin with
# the same cells; every figure its PDF and SVG beside the PNG, byte-identical
# when made twice; no absolute path of the machine in the report; the commit
# line and the first line say whether the tree was clean; the claims section
# holds a verdict for every claim and robustness figures that match the runs;
# scripts/repro refuses a tree with uncommitted changes to tracked files (exit 2)
# before doing anything.
set -euo pipefail
src=${CDT3_SRC:-$(cd "$(dirname "$0")/../../.." && pwd)}
bin=${CDT3_BIN:-$src/build/bin}
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
"$PY" -c 'import matplotlib' 2>/dev/null || { echo "SKIP: matplotlib missing for $PY"; exit 77; }
for p in cdt3 cdt3-bench cdt3-verify; do
  [ -x "$bin/$p" ] || { echo "FAIL: $bin/$p not built"; exit 1; }
done
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
cd "$src"
corpora/generate "$w/gen" > /dev/null
vs=none
command -v tetgen > /dev/null && vs=tetgen
mkdir -p "$w/out"
"$bin/cdt3-bench" mesh --inputs examples/cube.poly "$w/gen/magic_tee.poly" "$w/gen/cube_holes_1.poly" \
  "$w/gen/invalid_bowtie.poly" --algos new,classic --vs "$vs" --timeout 60 --json "$w/out/mesh.json" \
  > "$w/bench.txt" 2>&1 || { cat "$w/bench.txt"; echo "FAIL: cdt3-bench mesh"; exit 1; }
# the claims run: the four variants (scripts/repro.d/50-claims.sh)
"$bin/cdt3-bench" mesh --inputs examples/cube.poly "$w/gen/magic_tee.poly" "$w/gen/cube_holes_1.poly" \
  "$w/gen/invalid_bowtie.poly" "$w/gen/stairs_3.poly" --algos new,classic,new-nomerge,classic-nomerge \
  --vs none --timeout 60 --json "$w/out/claims-corpora.json" > "$w/claims.txt" 2>&1 ||
  { cat "$w/claims.txt"; echo "FAIL: cdt3-bench mesh (claims)"; exit 1; }
# the Delaunay targets' runs (scripts/repro.d/20-dt-bench.sh), small
mkdir -p "$w/out/dt"
for t in 1 2; do
  "$bin/cdt3-bench" dt --points 3000 --vs cgal --repeat 1 --threads $t --check \
    --json "$w/out/dt/target-3000-t$t.json" > "$w/dt$t.txt" 2>&1 ||
    { cat "$w/dt$t.txt"; echo "FAIL: cdt3-bench dt --threads $t"; exit 1; }
done

CDT3_REPRO_COMMIT=0123456789abcdef0123456789abcdef01234567 CDT3_REPRO_DIRTY=0 \
  "$PY" scripts/report/results.py "$w/out" "$w/plots" > "$w/clean.md"
CDT3_REPRO_COMMIT=0123456789abcdef0123456789abcdef01234567 CDT3_REPRO_DIRTY=0 \
  "$PY" scripts/report/results.py "$w/out" "$w/plots2" > /dev/null
CDT3_REPRO_COMMIT=0123456789abcdef0123456789abcdef01234567 CDT3_REPRO_DIRTY=1 \
  "$PY" scripts/report/results.py "$w/out" "$w/plots3" > "$w/dirty.md"

"$PY" - "$src" "$w" <<'PYEOF'
import csv, os, re, sys
src, w = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(src, "scripts", "report"))
import tables
fails = []
text = open(os.path.join(w, "clean.md")).read()
lines = text.split("\n")
if lines[0] != "# RESULTS":
    fails.append("clean run: first line is %r" % lines[0])
if not any("cdt3 commit: `0123456789ab`, a clean tree" in l for l in lines):
    fails.append("clean run: no clean commit line")
dirty = open(os.path.join(w, "dirty.md")).read().split("\n")
if not dirty[0].startswith("**Not reproducible from a commit") or "0123456789ab" not in dirty[0]:
    fails.append("dirty run: first line is %r" % dirty[0])
for bad in (src, w, "/tmp/"):
    # an absolute path; ../../tmp/x (links to this test's folder) is relative
    m = re.search(r"(?<![\w.])" + re.escape(bad), text)
    if m:
        fails.append("absolute path %s in the report: %s" % (bad, text[m.start():m.start() + 80]))
# the claims section: its robustness figures recounted from the JSON, a verdict per claim
import json
d = json.load(open(os.path.join(w, "out", "claims-corpora.json")))
valid = [i for i in d["inputs"] if not any(r.get("exit_code") == 3 for r in i["runs"])]
def cert(name):
    return sum(1 for i in valid for r in i["runs"]
               if r["system"] == name and r["status"] == "ok" and r["verified"] == "yes")
want = "| team corpora and examples | %d | " % len(valid) + " | ".join(
    "%d / %d (%.1f%%)" % (cert(s), len(valid), 100.0 * cert(s) / len(valid))
    for s in ("cdt3-new", "cdt3-classic", "cdt3-new-nomerge", "cdt3-classic-nomerge")) + " |"
if len(valid) != 4 or want not in lines:
    fails.append("claims: no robustness row %r" % want)
for c in ("1. more robust", "2. faster", "3. fewer Steiner points", "4a. merging", "4b. merging", "4c. merging"):
    row = [l for l in lines if l.startswith("| " + c)]
    if len(row) != 1 or not (row[0].endswith("| **holds** |") or row[0].endswith("| **does not hold** |")):
        fails.append("claims: no verdict row for %r" % c)
if not any(l.startswith("## The seed's claims") for l in lines):
    fails.append("no claims section")
# tables and their twins
found = tables.find_tables(lines)
links = re.findall(r"Table as \[CSV\]\(([^)]*)\), \[LaTeX\]\(([^)]*)\)", text)
if len(found) < 4:
    fails.append("only %d tables in the report" % len(found))
if len(links) != len(found):
    fails.append("%d tables but %d twin links" % (len(found), len(links)))
for (a, b, head), (c, t) in zip(found, links):
    rows = [tables.split_row(lines[a])] + [tables.split_row(x) for x in lines[a + 2:b]]
    cp, tp = os.path.normpath(os.path.join(src, c)), os.path.normpath(os.path.join(src, t))
    if not (os.path.isfile(cp) and os.path.isfile(tp)):
        fails.append("table under %r: twin missing (%s, %s)" % (head, c, t))
        continue
    got = list(csv.reader(open(cp)))
    want = [[tables.plain(x) for x in r] for r in rows]
    if got != want:
        fails.append("%s: CSV cells differ from the Markdown table" % c)
    tex = open(tp).read()
    if not all(k in tex for k in ("\\toprule", "\\midrule", "\\bottomrule", "\\begin{tabular}")):
        fails.append("%s: not a booktabs tabular" % t)
    body = [l for l in tex.split("\n") if l.endswith("\\\\")]
    if len(body) != len(rows):
        fails.append("%s: %d rows, the table has %d" % (t, len(body), len(rows)))
    for l in body:
        if len(re.findall(r"(?<!\\)&", l)) != len(rows[0]) - 1:
            fails.append("%s: a row without %d columns: %s" % (t, len(rows[0]), l[:80]))
            break
if not any(head.startswith("PLCs") for _, _, head in found):
    fails.append("no table of the PLC bench")
# figures and their twins, made twice: the same bytes
figs = re.findall(r"!\[[^]]*\]\(([^)]*\.png)\)", text)
if not figs:
    fails.append("no figure in the report")
for f in figs:
    base = os.path.splitext(os.path.normpath(os.path.join(src, f)))[0]
    for ext, magic in ((".png", b"\x89PNG"), (".pdf", b"%PDF"), (".svg", b"<?xml")):
        p = base + ext
        if not os.path.isfile(p) or open(p, "rb").read(len(magic)) != magic:
            fails.append("%s: missing or not a %s file" % (p, ext))
            continue
        if ext != ".png":
            q = os.path.join(w, "plots2", os.path.basename(p))
            if open(p, "rb").read() != open(q, "rb").read():
                fails.append("%s differs between two runs on the same data" % os.path.basename(p))
    if "[PDF](" + os.path.splitext(f)[0] + ".pdf)" not in text:
        fails.append("%s: no PDF link" % f)
# the Delaunay targets: one verdict per target and run, as the JSON's figures say
import json
for t, lim in ((1, 0.5), (2, 0.35)):
    d = json.load(open(os.path.join(w, "out", "dt", "target-3000-t%d.json" % t)))
    r = d["ratio"]["cgal"]
    bpt = next(x for x in d["systems"] if x["name"] == "cdt3")["bytes_per_tet"]
    th = "thread" if t == 1 else "threads"
    want = ["- 3000 points, %d %s: cdt3/CGAL %.3f (target <= %s): **%s**." %
            (t, th, r, lim, "met" if r <= lim else "NOT MET"),
            "- 3000 points, %d %s: %.1f bytes/tet (target <= 40): **%s**." %
            (t, th, bpt, "met" if bpt <= 40 else "NOT MET")]
    for l in want:
        if l not in lines:
            fails.append("Delaunay targets: no line %r" % l)
    if not any(l.startswith("| 3000 | %d | " % t) and "| identical |" in l for l in lines):
        fails.append("Delaunay targets: no row for 3000 points, %d threads, check identical" % t)
# the Steiner plot names the runs that did not finish
svg = open(os.path.join(w, "plots", "mesh_steiner.svg")).read()
if "did not finish" not in svg:
    fails.append("mesh_steiner.svg does not mark the runs that did not finish")
for f in fails:
    print("FAIL:", f)
print("tables %d, figures %d" % (len(found), len(figs)))
sys.exit(1 if fails else 0)
PYEOF

# scripts/repro on a tree with a changed tracked file: refused before any work
if command -v git > /dev/null; then
  r=$w/repo
  mkdir -p "$r/scripts"
  cp scripts/repro "$r/scripts/repro"
  echo a > "$r/file"
  git -C "$r" init -q
  git -C "$r" add -A
  git -C "$r" -c user.name=t -c user.email=t@t commit -qm init
  echo b > "$r/file"
  rc=0
  bash "$r/scripts/repro" > "$w/repro.out" 2>&1 || rc=$?
  if [ $rc -ne 2 ] || ! grep -q -- "--allow-dirty" "$w/repro.out" || [ -e "$r/out" ]; then
    cat "$w/repro.out"
    echo "FAIL: scripts/repro on a dirty tree: exit $rc (expected 2, refused before any work)"
    exit 1
  fi
fi
echo "PASS"
