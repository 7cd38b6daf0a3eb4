#!/usr/bin/env bash
# test_large.sh -- scripts/report/large.py on a hand-made scale-bench output:
# the time headline is over the inputs both systems finish in >= 0.1 s only
# (a faster one is named, not counted), Steiner points as totals and the
# geometric mean of (s+1)/(s_TetGen+1) over inputs where either is > 0 (an
# input with 0 and 0 is left out), the triangles come from large.tsv, the
# phase shares from the stats (prepare among them, the rest as "other"), the targets line
# for inputs above 50k triangles, the verifier's time against each mesher's,
# and the three figures when matplotlib is there.
set -euo pipefail
PY=/usr/bin/python3
src=${CDT3_SRC:-$(pwd)}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
"$PY" - "$src" "$tmp" <<'PYEOF' || fail "large.py"
import json, math, os, sys
src, tmp = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(src, "scripts", "report"))
import large, results, plots
def run(system, wall, steiner, rss, status="ok", verified="yes"):
    return {"system": system, "status": status, "wall_s": wall, "steiner": {"total": steiner},
            "peak_rss_bytes": rss, "verified": verified, "message": "", "verify_s": 0.75 * wall}
inputs = [  # name, triangles, cdt3 (wall, steiner, rss), tetgen (...)
    ("a.off", 60000, (2.0, 10, 100e6), (4.0, 20, 200e6)),
    ("b.off", 20000, (1.0, 0, 50e6), (0.5, 0, 40e6)),
    ("c.off", 30000, (0.05, 3, 10e6), (0.02, 1, 9e6)),    # too fast: listed, not timed
]
d = {"timeout_s": 60, "verify_jobs": 2, "inputs": []}
with open(os.path.join(tmp, "large.tsv"), "w") as f:
    f.write("file\tcategory\ttriangles\n")
    for i, (n, t, c, g) in enumerate(inputs):
        f.write("gen/%s\tgenerated:x\t%d\n" % (n, t))
        d["inputs"].append({"file": "/somewhere/gen/" + n, "name": n, "category": "generated:x",
                            "runs": [run("cdt3-new", *c), run("tetgen", *g)]})
        sd = os.path.join(tmp, "large.work", "%04d" % i, "cdt3-new")
        os.makedirs(sd)
        json.dump({"time_s": {"read": 0.1, "prepare": 0.5, "delaunay": 0.2, "segments": 0.5, "facets": 0.1,
                              "carve": 0.06, "write": 0.04, "total": 2.0}}, open(os.path.join(sd, "stats.json"), "w"))
json.dump(d, open(os.path.join(tmp, "large.json"), "w"))
_, rows = large.rows(tmp)
assert [r["triangles"] for r in rows] == [60000, 20000, 30000], rows
s = large.summary(rows)
assert s["timed"] == 2 and s["untimed"] == ["c.off"], s
assert abs(s["time_median"] - 1.25) < 1e-12, s          # median of 0.5 and 2.0
assert abs(s["time_geomean"] - 1.0) < 1e-12, s
assert s["steiner_cdt3"] == 13 and s["steiner_tetgen"] == 21, s
assert s["steiner_n"] == 2, s                             # b.off (0 and 0) left out
assert abs(s["steiner_geomean"] - math.sqrt((11 / 21) * (4 / 2))) < 1e-12, s
lines = large.section(tmp, os.path.join(tmp, "plots"), results.figure_links)
text = "\n".join(lines)
assert "not in these (faster than 0.1 s): c.off" in text, text
assert "| a.off | generated:x | 60000 | 2.00 | 4.00 | 0.50 |" in text, text
assert "(2.50, < 0.1 s)" in text, text
assert "- a.off: time 0.50 (met), Steiner 10 / 20 (met), RSS 0.50 (met), certified" in text, text
assert "b.off: time" not in text, text                  # 20k triangles: no target line
assert "| 5% | 25% | 10% | 25% | 5% | 3% | 2% | 25% |" in text, text  # read .. write, other
# the verifier's time against each mesher's (verify_s = 0.75 x wall here; b.off's TetGen run
# made 4 x slower to verify: over the target of 3)
assert "| a.off | 60000 | 2.00 | 1.50 | 0.75 | 4.00 | 3.00 | 0.75 |" in text, text
d["inputs"][1]["runs"][1]["verify_s"] = 2.0
json.dump(d, open(os.path.join(tmp, "large.json"), "w"))
text = "\n".join(large.section(tmp, os.path.join(tmp, "plots"), results.figure_links))
assert "- cdt3's outputs: verify / mesh at most 1.0 on 3 of 3 (largest 0.75)." in text, text
assert "- TetGen's outputs: verify / mesh at most 3 on 2 of 3 (largest 4.00)." in text, text
assert "up to 2 at once, each with `--threads` processors / that number" in text, text
# the conditions as the JSON states them: alone on one thread (scripts/repro.d/50-large.sh)
d["verify_jobs"], d["verify_threads"], d["cdt3_threads"] = 1, 1, 1
json.dump(d, open(os.path.join(tmp, "large.json"), "w"))
text = "\n".join(large.section(tmp, os.path.join(tmp, "plots"), results.figure_links))
assert ("each output verified alone, after the timed runs, by `cdt3-verify --threads 1`, as the "
        "mesher ran alone with `--threads 1`") in text, text
assert "at once" not in text, text
if plots.HAVE_MPL:
    for f in ("large_time.png", "large_memory.png", "large_phases.png"):
        assert os.path.getsize(os.path.join(tmp, "plots", f)) > 1000, f
PYEOF
echo "test_large: ok"
