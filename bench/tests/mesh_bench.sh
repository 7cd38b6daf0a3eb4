#!/usr/bin/env bash
# cdt3-bench mesh on two small inputs (examples/cube.poly and TetGen's
# example.poly, or a copy of the cube when the Debian example is absent), then
# the harness against fake meshers and verifiers: a crash, a hang past the
# timeout, a mesh the verifier rejects, one it certifies, and an input TetGen
# rejects. Checks the JSON per run and the summaries.
set -euo pipefail
bin=${CDT3_BIN:?CDT3_BIN not set}
src=${CDT3_SRC:-$(pwd)}
fake="$src/bench/tests/fake"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
command -v tetgen >/dev/null || { echo "SKIP: no tetgen program"; exit 77; }
cube="$src/examples/cube.poly"
second=/usr/share/doc/tetgen/examples/example.poly
[ -f "$second" ] || { cp "$cube" "$tmp/cube2.poly"; second="$tmp/cube2.poly"; }
printf '4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 x 0 1\n1 0\n1\n3 1 2 3\n0\n0\n' > "$tmp/broken.poly"
before=$(ls "$src/examples")

B() { "$bin/cdt3-bench" mesh "$@" > "$tmp/last.txt" 2>&1 || { cat "$tmp/last.txt"; echo "FAIL: cdt3-bench mesh $* exited $?"; exit 1; }; }
B --inputs "$cube" "$second" --vs tetgen --timeout 60 --json "$tmp/real.json" --work "$tmp/work"
cat "$tmp/last.txt"
B --inputs "$cube" --algos new --vs none --cdt3 "$fake/crash.sh" --json "$tmp/crash.json"
B --inputs "$cube" --algos new --vs none --cdt3 "$fake/hang.sh" --timeout 1 --json "$tmp/hang.json"
B --inputs "$cube" --algos new --vs none --cdt3 "$fake/ok.sh" --verify "$fake/verify_no.sh" --json "$tmp/vno.json"
B --inputs "$cube" "$tmp/broken.poly" --algos new --vs tetgen --cdt3 "$fake/ok.sh" \
  --verify "$fake/verify_yes.sh" --json "$tmp/vyes.json"
# points only: every system's mesh is the convex hull's, verified in --hull mode
/usr/bin/python3 -c "
import random
random.seed(5)
print(60, 3, 0, 0)
for i in range(60): print(i + 1, random.random(), random.random(), random.random())" > "$tmp/cloud.node"
B --inputs "$tmp/cloud.node" --algos new --vs tetgen --timeout 60 --json "$tmp/cloud.json"
# a name TetGen would read as numbered (its output then is cube.2.*)
cp "$cube" "$tmp/cube.001.poly"
B --inputs "$tmp/cube.001.poly" --algos new --vs tetgen --timeout 60 --json "$tmp/numbered.json"
# --repeat: three timed runs per system in turn, the median kept; a run that is
# not ok is the record
B --inputs "$cube" --algos new --vs tetgen --repeat 3 --json "$tmp/rep.json"
B --inputs "$cube" --algos new --vs none --cdt3 "$fake/crash.sh" --repeat 2 --json "$tmp/repcrash.json"
r=0; "$bin/cdt3-bench" mesh --inputs "$cube" --repeat 0 >/dev/null 2>&1 || r=$?
[ $r -eq 2 ] || { echo "FAIL: --repeat 0 exited $r, expected 2"; exit 1; }
printf 'category\tfile\nsolids\t%s\n' "$cube" > "$tmp/M.tsv"
B --manifest "$tmp/M.tsv" --algos classic --vs none --json "$tmp/man.json"
r=0; "$bin/cdt3-bench" mesh --algos new >/dev/null 2>&1 || r=$?
[ $r -eq 2 ] || { echo "FAIL: mesh without inputs exited $r, expected 2"; exit 1; }
[ "$(ls "$src/examples")" = "$before" ] || { echo "FAIL: the bench wrote into examples/"; exit 1; }

"$PY" - "$tmp" "$bin" <<'PYEOF'
import json, os, sys
tmp, bin_ = sys.argv[1], sys.argv[2]
fails = []
def check(cond, what):
    if not cond: fails.append(what)
def load(name):
    return json.load(open(os.path.join(tmp, name)))
def runs(d, i):
    return {r["system"]: r for r in d["inputs"][i]["runs"]}

d = load("real.json")
check(d["systems"] == ["cdt3-new", "cdt3-classic", "tetgen"], "systems")
check(len(d["inputs"]) == 2, "two inputs")
has_verifier = os.access(os.path.join(bin_, "cdt3-verify"), os.X_OK)
for i in range(2):
    rr = runs(d, i)
    tg = rr["tetgen"]
    check(tg["status"] == "ok", "tetgen on %s: %s" % (d["inputs"][i]["name"], tg["message"]))
    check(tg["tets"] > 0 and tg["points_out"] >= 8, "tetgen counts")
    check(tg["peak_rss_bytes"] > 0 and tg["wall_s"] > 0, "tetgen rss/time")
    s = tg["steiner"]
    check(s["total"] == s["segment"] + s["facet"] + s["interior"], "steiner sum")
    for name in ("cdt3-new", "cdt3-classic", "tetgen"):
        r = rr[name]
        check(r["status"] in ("ok", "failed", "timeout", "crash", "verify-failed"), "status " + r["status"])
        if r["status"] == "ok":
            check(r["tets"] > 0, name + " tets")
            check(r["verified"] == ("yes" if has_verifier else "unverified"),
                  "%s on %s: verified=%s %s" % (name, d["inputs"][i]["name"], r["verified"], r["verify_message"]))
        elif r["status"] == "failed":
            check(r["message"] != "" and r["exit_code"] != 0, name + " failed without a reason")
            check(r["verified"] == "-", name + " failed but verified")
        else:
            fails.append("%s on %s: %s %s" % (name, d["inputs"][i]["name"], r["status"], r["message"]))
rep = load("rep.json")
check(rep["repeat"] == 3 and load("real.json")["repeat"] == 1, "repeat in the JSON")
for name, r in runs(rep, 0).items():
    check(r["status"] == "ok" and r["wall_s"] > 0 and r["peak_rss_bytes"] > 0, "--repeat 3: " + name)
    check(r["verified"] == ("yes" if has_verifier else "unverified"), "--repeat 3: %s verified" % name)
check(runs(load("repcrash.json"), 0)["cdt3-new"]["status"] == "crash", "--repeat 2: the crash is the record")
cube_tg = runs(d, 0)["tetgen"]
check(cube_tg["steiner"]["total"] == 0 and cube_tg["points_out"] == 8, "TetGen 1.5 meshes the cube without Steiner points")
check(os.path.exists(os.path.join(tmp, "work", "0000", "tetgen", "cube.1.ele")), "--work keeps the outputs")
check(runs(load("numbered.json"), 0)["tetgen"]["verified"] == "yes", "TetGen's mesh of cube.001.poly verified")
for name, s in d["summary"].items():
    check(s["runs"] == 2, name + " runs")
    check(s["ok"] == sum(runs(d, i)[name]["status"] == "ok" for i in range(2)), name + " ok count")
    check(s["ok"] + s["failed"] + s["timeout"] + s["crash"] + s["verify_failed"] == 2, name + " counts add up")

r = runs(load("crash.json"), 0)["cdt3-new"]
check(r["status"] == "crash" and "signal 11" in r["message"] and r["exit_code"] is None, "crash: %s" % r)
r = runs(load("hang.json"), 0)["cdt3-new"]
check(r["status"] == "timeout" and 1 <= r["wall_s"] < 30, "timeout: %s" % r)
r = runs(load("vno.json"), 0)["cdt3-new"]
check(r["status"] == "verify-failed" and r["verified"] == "no", "verify-failed: %s" % r)
check("not locally Delaunay" in r["verify_message"], "verifier's reason kept")
check(load("vno.json")["summary"]["cdt3-new"]["verify_failed"] == 1, "verify_failed counted")

d = load("vyes.json")
r = runs(d, 0)["cdt3-new"]
check(r["status"] == "ok" and r["verified"] == "yes", "certified: %s" % r)
check(r["steiner"] == {"total": 3, "segment": 2, "facet": 1, "interior": 0} and r["tets"] == 17, "stats read back")
check(r["accounted_peak_bytes"] == 1234 and r["internal_s"] == 0.5, "stats peak and time")
b = runs(d, 1)
check(b["tetgen"]["status"] == "failed" and "no z coordinate" in b["tetgen"]["message"], "tetgen error: %s" % b["tetgen"])
v = d["vs_tetgen"]["cdt3-new"]
check(v["both_ok"] == 1, "both_ok")
check(v["steiner_total"] == 3 and v["steiner_total_tetgen"] == 0 and v["steiner_inputs"] == 1 and
      v["geomean_steiner_ratio_plus1"] == 4, "steiner totals %s" % v)
# both runs take far less than 0.1 s: no time ratio, not a ratio of start-ups
check(v["timed"] == 0 and v["median_time_ratio"] is None and v["geomean_time_ratio"] is None, "time ratio %s" % v)
check(v["tetgen_fails_cdt3_verifies"] == 1 and v["cdt3_fails_tetgen_ok"] == 0, "fail counts %s" % v)
check(d["summary"]["tetgen"]["success_rate"] == 0.5, "tetgen success rate")

d = load("cloud.json")
for name, r in runs(d, 0).items():
    check(r["status"] == "ok" and r["verified"] == "yes" and r["verified_hull_mode"] == 1,
          "points only, %s: %s verified %s hull mode %s" % (name, r["status"], r["verified"], r.get("verified_hull_mode")))

d = load("man.json")
check(d["inputs"][0]["category"] == "solids" and d["systems"] == ["cdt3-classic"], "manifest")
for f in fails: print("FAIL:", f)
sys.exit(1 if fails else 0)
PYEOF
echo "mesh_bench: pass"
