#!/usr/bin/env bash
# The perturbed-coplanar fuzzer (scripts/fuzz) on a fixed seed: 300 cases
# (scripts/repro --full: 10000), every mesher, every output verified; bad cases
# are minimized under OUT/fuzz/bad/. Writes OUT/40-fuzz.section.md from
# OUT/fuzz/summary.json.
set -uo pipefail
out=$1
budget=300
[ "${CDT3_REPRO_FULL:-0}" = 1 ] && budget=10000
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
t0=$SECONDS
"$PY" scripts/fuzz --budget "$budget" --seed 2026 --out "$out/fuzz" --bin "${CDT3_BIN:-build/bin}" ${CDT3_PROGRESS_FD:+--progress-fd "$CDT3_PROGRESS_FD"} \
  > "$out/fuzz.txt" 2> "$out/fuzz.log"
rc=$?
echo "-- fuzz: exit $rc, $((SECONDS - t0)) s, $budget cases"
[ -f "$out/fuzz/summary.json" ] || { echo "  no summary (see $out/fuzz.log)"; exit 0; }
"$PY" - "$out/fuzz/summary.json" "$budget" "$((SECONDS - t0))" > "$out/40-fuzz.section.md" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1]))
cfg = d["config"]
cols = ["n", "ok", "error", "crash", "timeout", "invalid", "unverified"]
print("## Perturbed-coplanar fuzzing (`scripts/fuzz`)")
print()
print("{} cases (seed {}, modes {}, E log-uniform in [{:g}, {:g}], {} base PLCs, {} s per mesher "
      "run), {} s in all. Each case: `cdt3 perturb` of a base PLC, then every mesher, then "
      "`cdt3-verify` on every output. ok = certified; error = a clean refusal (exit code and "
      "message); invalid = the verifier rejected the output; unverified = no verdict. TetGen 1.5 "
      "runs as `tetgen -pO0`; its outputs are verified with the same default (strict) options "
      "as cdt3's.".format(len(d["cases"]), cfg["seed"], ", ".join(cfg["modes"]), cfg["eps"][0],
                          cfg["eps"][1], d["bases"], int(cfg["timeout"]), sys.argv[3]))
print()
print("| mesher | " + " | ".join(cols) + " | bad % |")
print("|---|" + "---|" * (len(cols) + 1))
for m, t in d["rates"]["total"].items():
    a = t["all"]
    print("| {} | ".format(m) + " | ".join(str(a[c]) for c in cols) + " | {:.1f} |".format(100 * a["bad_rate"]))
print()
print("By perturbation mode (ok / n):")
print()
modes = sorted({k for m in d["rates"]["by_mode"].values() for k in m})
print("| mesher | " + " | ".join(modes) + " |")
print("|---|" + "---|" * len(modes))
for m, t in d["rates"]["by_mode"].items():
    print("| {} | ".format(m) + " | ".join("{}/{}".format(t[k]["ok"], t[k]["n"]) if k in t else "-" for k in modes) + " |")
print()
bad = [(c["id"], r["mesher"], r["cls"], r["note"]) for c in d["cases"] for r in c["results"]
       if r["cls"] in ("crash", "timeout", "invalid", "unverified")]
if bad:
    print("Bad runs ({}; each saved and minimized under `out/repro/fuzz/bad/`):".format(len(bad)))
    print()
    for i, m, cls, note in bad[:40]:
        print("- case {} {}: {}: {}".format(i, m, cls, note[:160].replace("|", "/")))
    if len(bad) > 40:
        print("- ... {} more".format(len(bad) - 40))
else:
    print("No bad runs.")
errs = d["rates"].get("errors", {})
if errs:
    print()
    print("Clean errors by kind: base-invalid = the input is refused as an invalid PLC and so is its "
          "unperturbed base (the right answer); rejected = refused as invalid although the base is "
          "accepted (the perturbation broke the PLC, e.g. a jitter above a slab's thickness); failed = "
          "meshing failed or hit a limit on the input. Each distinct rejected or failed error (mesher, "
          "base, exit code, message pattern) is saved once and minimized under `out/repro/fuzz/failures/`.")
    print()
    keys = ["base-invalid", "rejected", "failed", "distinct", "minimized", "confirmed"]
    print("| mesher | " + " | ".join(keys) + " |")
    print("|---|" + "---|" * len(keys))
    for m, e in errs.items():
        if e.get("unsorted"):
            continue
        print("| {} | ".format(m) + " | ".join(str(e[k]) for k in keys) + " |")
    fails = [(c["id"], r["mesher"], r["error_kind"], r["output"].split(" | ")[-1]) for c in d["cases"]
             for r in c["results"] if r.get("error_kind") == "failed" and r.get("saved")]
    if fails:
        print()
        print("Distinct failures (meshing failed or a limit):")
        print()
        for i, m, k, msg in fails[:30]:
            print("- case {} {}: {}".format(i, m, msg[:200].replace("|", "/")))
PYEOF
exit 0
