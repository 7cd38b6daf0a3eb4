#!/usr/bin/env bash
# test_structural.sh -- the structural fuzzer (scripts/fuzz --structural) on a
# short fixed budget: no crash, cdt3 and the oracle (cgal-selfx) agree on
# every case's validity, every mesh written is certified, and both kinds of
# surfaces (valid and self-intersecting) came up. Then with an oracle that
# always finds an intersection, the disagreements are caught (--fail-on-bad).
set -u
bin=${CDT3_BIN:-build/bin}
[ -x "$bin/cgal-selfx" ] || { echo "SKIP: no $bin/cgal-selfx (libcgal-dev)"; exit 77; }
[ -x /usr/bin/python3 ] || { echo "SKIP: /usr/bin/python3 missing"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
/usr/bin/python3 scripts/fuzz --structural --budget 80 --seed 7 --timeout 10 --bases examples,generated \
  --out "$tmp/run" --bin "$bin" --min-probes 40 >"$tmp/log" 2>&1
rc=$?
tail -3 "$tmp/log"
/usr/bin/python3 - "$tmp/run/summary.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
c = d["counts"]
must_be_zero = ("crash", "accepted-invalid", "rejected-valid", "not-rejected", "invalid", "oracle-error")
bad = {k: c[k] for k in must_be_zero if c.get(k)}
for x in d["disagreements"]:
    print("case %d %s: %s; %s" % (x["id"], x["class"], "; ".join(x["mutations"]), x["cdt3"][-200:]))
ok = not bad and d["cases"] == 80 and c.get("agree-valid", 0) > 0 and c.get("agree-invalid", 0) > 0
print("counts %s: %s" % (c, "ok" if ok else "FAILED (%s)" % bad))
sys.exit(0 if ok else 1)
PY
[ $rc = 0 ] || { echo "FAILED: fuzz exit $rc"; fail=1; }
printf '#!/bin/sh\necho "intersect 0 1 (always)"\nexit 1\n' >"$tmp/always.sh"
chmod +x "$tmp/always.sh"
rc=0
/usr/bin/python3 scripts/fuzz --structural --budget 6 --seed 7 --bases generated:schoenhardt_30 --out "$tmp/neg" --bin "$bin" \
  --oracle "$tmp/always.sh" --no-minimize --fail-on-bad >"$tmp/neg.log" 2>&1 || rc=$?
if [ $rc = 1 ] && grep -q "accepted-invalid" "$tmp/neg.log"; then
  echo "ok: a lying oracle is caught: $(tail -1 "$tmp/neg.log")"
else
  echo "FAILED: a lying oracle went unnoticed (exit $rc): $(tail -2 "$tmp/neg.log")"
  fail=1
fi
# the report names a cause only for a message that states one; anything else,
# crashes included, counts as unexplained
/usr/bin/python3 - "$tmp/syn.json" <<'PY'
import json, sys
def case(i, cls, msg):
    return {"id": i, "base": "b.off", "class": cls, "faces": 12, "mutations": ["push: x"],
            "cdt3": msg, "oracle": "no intersection"}
json.dump({"counts": {"failed-valid": 2, "crash": 1}, "cases": 3, "config": {"seed": 1}, "seconds": 1,
           "agreement": 0.0,
           "disagreements": [case(0, "failed-valid", "a.off:3: facet 1: facet recovery: subsegment 1-2 is too short to split in double precision"),
                             case(1, "failed-valid", "a.off:3: facet 1: facet recovery: Steiner point 9 turns a subface over in projection"),
                             case(2, "crash", "signal 11")],
           "all_cases": []}, open(sys.argv[1], "w"))
PY
rep=$(/usr/bin/python3 scripts/fuzz.d/structural_report.py "$tmp/syn.json")
if grep -q '^- case 0 (b.off) failed-valid \[too-short\]' <<<"$rep" && grep -q '^- case 1 (b.off) failed-valid \[unexplained\]' <<<"$rep" \
  && grep -q '^- case 2 (b.off) crash \[unexplained\]' <<<"$rep" && grep -q '^1 of 3 disagreements and bad cases explained' <<<"$rep" \
  && grep -q '^- too-short (1): ' <<<"$rep"; then
  echo "ok: the report explains only what a message states"
else
  echo "FAILED: the report's causes:"; printf '%s\n' "$rep" | tail -12
  fail=1
fi
# points that span no volume (decided exactly) make a refusal an agreement
/usr/bin/python3 - "$tmp" <<'PY' || fail=1
import os, sys
sys.path[:0] = [os.path.join("scripts", "fuzz.d"), os.path.join("corpora", "gen")]
import structural as s
d = sys.argv[1]
cases = {"two": ([(0, 0, 0), (1, 0, 0), (0, 0, 0), (1, 0, 0)], False),
         "line": ([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)], False),
         "plane": ([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0.5, 0.25, 0)], False),
         "tet": ([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1e-300)], True)}
bad = []
for name, (pts, spans) in cases.items():
    f = os.path.join(d, name + ".off")
    s.write_off(f, pts, [[0, 1, 2]])
    if s.no_volume(f) == spans:
        bad.append(name)
print("ok: no_volume" if not bad else "FAILED: no_volume wrong on %s" % bad)
sys.exit(1 if bad else 0)
PY
exit $fail
