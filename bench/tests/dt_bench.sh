#!/usr/bin/env bash
# cdt3-bench dt on 20000 uniform points with both peers and cdt3 on two
# threads (MODE=peers; enough points for its parallel rounds) or on its own
# (MODE=alone, also under the sanitizers): the JSON is well formed and
# complete; CGAL and TetGen give the same tetrahedra; when cdt3 succeeds its
# tetrahedra are CGAL's (--check); when it fails the row says so. No timing
# thresholds: times are only checked to be positive numbers.
set -euo pipefail
mode=${1:-peers}
bin=${CDT3_BIN:?CDT3_BIN not set}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
if [ "$mode" = peers ]; then
  rc=0
  "$bin/cdt3-bench" dt --points 20000 --vs cgal,tetgen --repeat 2 --seed 5 --check --threads 2 \
    --json "$tmp/dt.json" > "$tmp/out.txt" 2> "$tmp/err.txt" || rc=$?
else
  rc=0
  "$bin/cdt3-bench" dt --points 2000 --vs none --repeat 2 --dist clustered \
    --json "$tmp/dt.json" > "$tmp/out.txt" 2> "$tmp/err.txt" || rc=$?
fi
cat "$tmp/out.txt"
# usage errors are exit 2 and write nothing
for bad in "--points 0" "--points 10 --dist cube" "--points 10 --vs cgal,qhull" "--repeat 3" \
           "--points 10 --threads 0"; do
  r=0; "$bin/cdt3-bench" dt $bad --json "$tmp/bad.json" >/dev/null 2>&1 || r=$?
  [ $r -eq 2 ] || { echo "FAIL: 'dt $bad' exited $r, expected 2"; exit 1; }
  [ ! -e "$tmp/bad.json" ] || { echo "FAIL: 'dt $bad' wrote JSON"; exit 1; }
done
"$PY" - "$tmp/dt.json" "$mode" "$rc" <<'PYEOF'
import json, math, sys
path, mode, rc = sys.argv[1], sys.argv[2], int(sys.argv[3])
d = json.load(open(path))
fails = []
def check(cond, what):
    if not cond: fails.append(what)
n = 20000 if mode == "peers" else 2000
check(d["cdt3_threads"] == (2 if mode == "peers" else 1), "cdt3_threads")
check(d["points"] == n, "points")
check(d["dist"] == ("uniform" if mode == "peers" else "clustered"), "dist")
check(d["repeat"] == 2, "repeat")
sysd = {s["name"]: s for s in d["systems"]}
want = ["cdt3", "cgal", "tetgen"] if mode == "peers" else ["cdt3"]
check(sorted(sysd) == sorted(want), "systems %s" % sorted(sysd))
for name, s in sysd.items():
    for k in ("name", "status", "median_s", "min_s", "max_s", "tets", "peak_bytes"):
        check(k in s, "%s lacks %s" % (name, k))
    if s["status"] == "ok":
        check(len(s["times_s"]) == 2, name + " times")
        check(all(t > 0 for t in s["times_s"]), name + " times > 0")
        check(s["min_s"] <= s["median_s"] <= s["max_s"], name + " min <= median <= max")
        check(s["peak_bytes"] > 0, name + " peak")
        # a 3D Delaunay tetrahedralization of n random points has about 6.4 n tets
        check(5 * n < s["tets"] < 8 * n, "%s tets %s" % (name, s["tets"]))
        check(s["bytes_per_tet"] is not None and s["bytes_per_tet"] >= 0, name + " bytes/tet")
    else:
        check(s["status"] in ("failed", "crash", "timeout", "unavailable"), name + " status " + s["status"])
        check(s["message"] != "", name + " failed without a message")
        check(s["median_s"] is None and s["tets"] is None, name + " failed but has figures")
c = sysd["cdt3"]
if mode == "peers":
    check(sysd["cgal"]["status"] == "ok", "cgal: " + sysd["cgal"]["message"])
    check(sysd["tetgen"]["status"] == "ok", "tetgen: " + sysd["tetgen"]["message"])
    check(sysd["cgal"]["tets"] == sysd["tetgen"]["tets"], "CGAL and TetGen tet counts differ")
    checks = {(k["a"], k["b"]): k for k in d["checks"]}
    tg = checks.get(("tetgen", "cgal"))
    check(tg is not None and tg["result"] == "identical", "TetGen and CGAL tetrahedra differ: %s" % tg)
    ck = checks.get(("cdt3", "cgal"))
    check(ck is not None, "no cdt3 vs cgal check")
    if c["status"] == "ok":
        check(ck["result"] == "identical", "cdt3 and CGAL tetrahedra differ: %s" % ck)
        check(c["tets"] == sysd["cgal"]["tets"], "cdt3 and CGAL tet counts differ")
        r = d["ratio"]["cgal"]
        check(r is not None and math.isclose(r, c["median_s"] / sysd["cgal"]["median_s"], rel_tol=1e-6), "ratio")
        check(rc == 0, "exit %d although the check passed" % rc)
    else:
        check(ck["result"] == "not_compared" and ck["message"], "check with a failed cdt3")
        check(d["ratio"]["cgal"] is None and d["ratio"]["tetgen"] is None, "ratio without cdt3")
        check(rc == 1, "exit %d with an uncompared check" % rc)
        print("NOTE: cdt3 failed:", c["message"])
else:
    check(rc == 0, "exit %d" % rc)
if c["status"] == "ok":
    check(c["delaunay_median_s"] is not None and c["delaunay_median_s"] > 0, "time_delaunay")
    check(c["accounted_peak_bytes"] > c["accounted_input_bytes"] > 0, "accounted bytes")
for f in fails: print("FAIL:", f)
sys.exit(1 if fails else 0)
PYEOF
echo "dt_bench ($mode): pass"
