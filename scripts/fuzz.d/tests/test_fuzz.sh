#!/usr/bin/env bash
# test_fuzz.sh -- scripts/fuzz on a short budget: classification of every
# outcome (crash, timeout, clean error, undocumented exit, unverifiable or
# rejected output), saved bad cases, minimization (a mesher that crashes on
# more than K facets must be minimized to exactly K+1 facets), determinism, and
# the real meshers (TetGen, cdt3) running through the whole pipeline.
set -euo pipefail
PY=/usr/bin/python3
export CDT3_SRC=${CDT3_SRC:-$(pwd)}
bin=${CDT3_BIN:?CDT3_BIN must point at the build bin folder}
t=$CDT3_SRC/scripts/fuzz.d/tests
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
fuzz() { "$PY" "$CDT3_SRC/scripts/fuzz" --bin "$bin" "$@"; }

export FUZZ_TEST_K=3
bases=generated:magic_tee:stairs_3:cube_holes_1:chazelle_2:schoenhardt_30
meshers=crashy,cdt3-new
command -v tetgen >/dev/null && meshers=$meshers,tetgen
args=(--budget 4 --seed 5 --bases "$bases" --mesher "$meshers" --mesher-cmd "crashy=$t/crash_over_k.sh"
      --timeout 30 --min-probes 150)
fuzz "${args[@]}" --out "$tmp/a" > "$tmp/a.log" || { cat "$tmp/a.log"; fail "fuzz run a"; }
# The same cases again, unminimized: the cases and their classes must not change.
fuzz "${args[@]}" --no-minimize --out "$tmp/b" > "$tmp/b.log" || { cat "$tmp/b.log"; fail "fuzz run b"; }
grep -q "== by decade of E" "$tmp/a.log" || fail "no rate table printed"

"$PY" - "$tmp/a" "$tmp/b" "$FUZZ_TEST_K" <<'PYEOF' || fail "summary checks"
import json, os, sys
sys.path.insert(0, os.path.join(os.environ["CDT3_SRC"], "corpora", "gen"))
from plc import read_poly
a, b, k = sys.argv[1], sys.argv[2], int(sys.argv[3])
A = json.load(open(os.path.join(a, "summary.json")))
B = json.load(open(os.path.join(b, "summary.json")))
key = lambda d: [(c["base"].split("/")[-1], c["mode"], c["eps"], c["perturb_seed"],
                  [(r["mesher"], r["cls"]) for r in c["results"]]) for c in d["cases"]]
assert key(A) == key(B), "two runs with one seed differ"
assert len(A["cases"]) == 4, len(A["cases"])
modes = set()
for c in A["cases"]:
    assert "perturb_error" not in c, c.get("perturb_error")
    modes.add(c["mode"])
    res = {r["mesher"]: r for r in c["results"]}
    cr = res["crashy"]
    assert cr["cls"] == "crash" and cr["note"] == "SIGSEGV", cr
    d = os.path.join(a, cr["saved"])
    for f in ("in.poly", "case.json", "commands.sh", "min.poly", "min.json"):
        assert os.path.isfile(os.path.join(d, f)), (d, f)
    m = json.load(open(os.path.join(d, "min.json")))
    p = read_poly(os.path.join(d, "min.poly"))
    assert m["confirmed"] and m["class"] == "crash"
    assert len(p.facets) == k + 1 == m["facets"], (len(p.facets), m)
    assert m["from_facets"] > k + 1
    used = set(v for f in p.facets for poly in f.polys for v in poly)
    assert used == set(range(len(p.points))), "min.poly keeps unused points"
    # cdt3 as it is: any class but ok (there is no verifier unless built).
    if not A["verifier"]:
        assert all(r["cls"] != "ok" for r in c["results"]), "ok without a verifier"
    for r in c["results"]:
        assert r["cls"] in ("ok", "error", "crash", "timeout", "invalid", "unverified"), r
        assert r["command"] and (r["rc"] is not None or r["cls"] == "timeout")
rates = A["rates"]
assert rates["total"]["crashy"]["all"]["crash"] == 4
assert rates["total"]["crashy"]["all"]["bad_rate"] == 1.0
assert sum(r["n"] for r in rates["by_decade"]["crashy"].values()) == 4
PYEOF

# Every class, on the smallest base, without minimization.
fuzz --budget 2 --seed 1 --bases generated:schoenhardt_30 --timeout 1 --no-minimize \
  --mesher hang,exit7,refuse,garbage --mesher-cmd "hang=$t/hang.sh" --mesher-cmd "exit7=$t/exit7.sh" \
  --mesher-cmd "refuse=$t/refuse.sh" --mesher-cmd "garbage=$t/garbage.sh" --out "$tmp/c" > "$tmp/c.log" \
  || { cat "$tmp/c.log"; fail "fuzz run c"; }
"$PY" - "$tmp/c" <<'PYEOF' || fail "classification checks"
import json, os, sys
S = json.load(open(os.path.join(sys.argv[1], "summary.json")))
for c in S["cases"]:
    res = {r["mesher"]: r for r in c["results"]}
    assert res["hang"]["cls"] == "timeout", res["hang"]
    assert res["exit7"]["cls"] == "crash" and "undocumented exit 7" in res["exit7"]["note"]
    assert res["refuse"]["cls"] == "error", res["refuse"]
    want = "invalid" if S["verifier"] else "unverified"
    assert res["garbage"]["cls"] == want, (res["garbage"], want)
    for m in ("hang", "exit7") + (("garbage",) if S["verifier"] else ()):
        assert os.path.isdir(os.path.join(sys.argv[1], res[m]["saved"])), m
    assert "saved" not in res["refuse"]
    assert res["refuse"]["error_kind"] == "base-invalid", res["refuse"]
assert S["rates"]["errors"]["refuse"]["base-invalid"] == len(S["cases"])
assert not os.path.isdir(os.path.join(sys.argv[1], "failures"))
PYEOF

# Clean errors: one reproducer per distinct error (mesher, base, exit code,
# message pattern), minimized with its pattern kept (K+1 facets); the other
# cases with that error point at it.
fuzz --budget 3 --seed 2 --bases generated:stairs_3 --mesher failk --mesher-cmd "failk=$t/fail_over_k.sh" \
  --timeout 30 --error-probes 150 --out "$tmp/e" > "$tmp/e.log" || { cat "$tmp/e.log"; fail "fuzz run e"; }
grep -q "== clean errors" "$tmp/e.log" || fail "no clean-error table printed"
"$PY" - "$tmp/e" "$FUZZ_TEST_K" <<'PYEOF' || fail "clean-error checks"
import json, os, sys
sys.path.insert(0, os.path.join(os.environ["CDT3_SRC"], "corpora", "gen"))
from plc import read_poly
S, k = json.load(open(os.path.join(sys.argv[1], "summary.json"))), int(sys.argv[2])
res = [c["results"][0] for c in S["cases"]]
assert [r["error_kind"] for r in res] == ["failed"] * 3, res
first = res[0]["reproducer"]
assert all(r["reproducer"] == first for r in res), [r["reproducer"] for r in res]
assert "saved" in res[0] and all("saved" not in r for r in res[1:])
d = os.path.join(sys.argv[1], first)
m = json.load(open(os.path.join(d, "min.json")))
assert m["confirmed"] and m["class"] == "error", m
assert m["signature"][2] == "fail_over_k: # facets left unrecovered", m["signature"]
assert len(read_poly(os.path.join(d, "min.poly")).facets) == k + 1, m
e = S["rates"]["errors"]["failk"]
assert (e["failed"], e["distinct"], e["minimized"], e["confirmed"]) == (3, 1, 1, 1), e
PYEOF

# A cdt3 mesh of the convex hull (facets that enclose no volume: the flat
# quadrilateral base, jittered) is verified in --hull mode, as cdt3-bench does;
# --minimize-only and cases.jsonl.
fuzz --budget 12 --seed 9 --bases generated:invalid_flat --mesher cdt3-new --no-minimize \
  --minimize-only cdt3-new --out "$tmp/h" > "$tmp/h.log" || { cat "$tmp/h.log"; fail "fuzz run h"; }
"$PY" - "$tmp/h" <<'PYEOF' || fail "hull mode checks"
import json, os, sys
S = json.load(open(os.path.join(sys.argv[1], "summary.json")))
hull = [r for c in S["cases"] for r in c["results"] if r.get("hull")]
assert hull, "no kept-hull cdt3 run in these cases"
for r in hull:
    assert r["verify_command"].endswith(" --hull"), r["verify_command"]
lines = open(os.path.join(sys.argv[1], "cases.jsonl")).read().splitlines()
assert len(lines) == len(S["cases"]) == 12, len(lines)
PYEOF

# Usage errors.
for bad in "--modes twist" "--eps-range 1e-3:1e-6" "--budget -1" "--mesher nosuch" "--frob"; do
  rc=0
  fuzz $bad --out "$tmp/d" >/dev/null 2>&1 || rc=$?
  [ $rc -eq 2 ] || fail "fuzz $bad: exit $rc, not 2"
done
echo "test_fuzz: ok"
