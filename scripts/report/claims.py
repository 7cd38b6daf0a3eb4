"""The seed paper's claims, new algorithm against classic (the TetGen 1.4.2
baseline), from the runs of scripts/repro.d/50-claims.sh and the fuzz run:

  1. robustness: new certifies a larger share of the inputs than classic
     (team corpora and examples, fetched models, perturbed-coplanar fuzz run);
  2. speed: new is faster than classic (time ratio classic / new over the
     inputs both certify and both take >= 0.1 s on);
  3. Steiner points: new adds fewer than classic (totals and the geometric mean
     of (s_classic + 1) / (s_new + 1) over the inputs both certify);
  4. merging nearly coplanar facets is part of the reason: with merging off
     (--no-merge) each algorithm adds more Steiner points than with it, and the
     new algorithm still adds fewer than classic without merging.

Each claim is marked holds / does not hold from these figures; nothing is typed
in. Reads OUT/claims-corpora.json and OUT/claims-fetched.json (cdt3-bench mesh
--algos new,classic,new-nomerge,classic-nomerge) and OUT/fuzz/summary.json.
"""
import math
import os

from plots import load_json

NEW, CLASSIC = "cdt3-new", "cdt3-classic"
NEW_NM, CLASSIC_NM = "cdt3-new-nomerge", "cdt3-classic-nomerge"
MIN_TIME_S = 0.1
DATASETS = (("claims-corpora", "team corpora and examples"), ("claims-fetched", "fetched real models"))


def _runs(inp):
    return {r["system"]: r for r in inp["runs"]}


def _certified(r):
    return r is not None and r["status"] == "ok" and r["verified"] == "yes"


def valid_inputs(d):
    """Inputs no run refused as a bad file or an invalid PLC (exit 3): the
    validation is the same code for every system, so they refuse together."""
    return [i for i in d["inputs"] if not any(r.get("exit_code") == 3 for r in i["runs"])]


def robustness(d, system):
    inputs = valid_inputs(d)
    return sum(_certified(_runs(i).get(system)) for i in inputs), len(inputs)


def _geomean(xs):
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else float("nan")


def _median(xs):
    s = sorted(xs)
    n = len(s)
    return float("nan") if not n else (s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2]))


def both_certified(d, a, b):
    out = []
    for i in valid_inputs(d):
        rs = _runs(i)
        if _certified(rs.get(a)) and _certified(rs.get(b)):
            out.append((i, rs[a], rs[b]))
    return out


def speed(d, fast, slow):
    """Time ratio slow / fast over inputs both certify and both take >= MIN_TIME_S."""
    xs = []
    for _, ra, rb in both_certified(d, fast, slow):
        if ra["wall_s"] >= MIN_TIME_S and rb["wall_s"] >= MIN_TIME_S:
            xs.append(rb["wall_s"] / ra["wall_s"])
    return {"n": len(xs), "geomean": _geomean(xs), "median": _median(xs)}


def steiner(d, fewer, more):
    """Steiner points of `fewer` against `more` on the inputs both certify."""
    pairs = [(ra["steiner"]["total"], rb["steiner"]["total"]) for _, ra, rb in both_certified(d, fewer, more)]
    return {"n": len(pairs), "total_a": sum(p[0] for p in pairs), "total_b": sum(p[1] for p in pairs),
            "geomean": _geomean([(b + 1) / (a + 1) for a, b in pairs]),
            "fewer": sum(a < b for a, b in pairs), "more": sum(a > b for a, b in pairs)}


def fuzz_robustness(summary, mesher):
    """(certified, cases that are valid PLCs) of a mesher in the fuzz run: the
    cases it refused as invalid PLCs (base-invalid or rejected: the
    perturbation broke the PLC) are left out."""
    t = summary["rates"]["total"].get(mesher, {}).get("all")
    if not t:
        return None
    e = summary["rates"].get("errors", {}).get(mesher, {})
    refused = e.get("base-invalid", 0) + e.get("rejected", 0)
    return t["ok"], t["n"] - refused


def _f(x, fmt="%.3f"):
    return fmt % x if isinstance(x, (int, float)) and math.isfinite(x) else "-"


def _pct(a, n):
    return "%d / %d (%.1f%%)" % (a, n, 100.0 * a / n) if n else "0 / 0"


def _verdict(ok):
    return "**holds**" if ok else "**does not hold**"


def section(out):
    data = [(name, title, load_json(os.path.join(out, name + ".json"))) for name, title in DATASETS]
    fz = load_json(os.path.join(out, "fuzz", "summary.json"))
    if not any(d for _, _, d in data) and not fz:
        return []
    lines = ["## The seed's claims: new algorithm vs classic (TetGen 1.4.2 baseline)", "",
             "The claims of \"A new constrained Delaunay tetrahedralization algorithm\" measured on this "
             "run (`scripts/report/claims.py`): every input through `cdt3 mesh --algo new` and `--algo "
             "classic`, each with and without facet merging (`--no-merge`), every output through "
             "`cdt3-verify` (`cdt3-bench mesh --algos new,classic,new-nomerge,classic-nomerge`, "
             "`scripts/repro.d/50-claims.sh`), and the perturbed-coplanar fuzz run below. Certified = "
             "finished and certified by `cdt3-verify`; inputs that every system refuses as invalid PLCs "
             "(exit 3) are left out of the shares. Speed: the time ratio classic / new over the inputs "
             "both certify and both take >= {:g} s on (whole-process wall times of one run; above 1: new "
             "is faster). Steiner points over the inputs both certify: the totals and the geometric mean of "
             "(s_classic + 1) / (s_new + 1) (above 1: new adds fewer).".format(MIN_TIME_S), ""]
    verdicts = []
    # robustness
    lines += ["| data set | inputs | new | classic | new, no merging | classic, no merging |",
              "|---|---|---|---|---|---|"]
    for name, title, d in data:
        if not d:
            lines.append("| {} | not run | - | - | - | - |".format(title))
            continue
        cells = []
        for s in (NEW, CLASSIC, NEW_NM, CLASSIC_NM):
            if s in d["systems"]:
                c, n = robustness(d, s)
                cells.append(_pct(c, n))
            else:
                cells.append("-")
        lines.append("| {} | {} | {} |".format(title, len(valid_inputs(d)), " | ".join(cells)))
        if NEW in d["systems"] and CLASSIC in d["systems"]:
            (cn, n), (cc, _) = robustness(d, NEW), robustness(d, CLASSIC)
            verdicts.append(("1. more robust: {}".format(title), "certified: new {} vs classic {}".format(
                _pct(cn, n), _pct(cc, n)), cn > cc))
    if fz:
        fn, fc = fuzz_robustness(fz, NEW), fuzz_robustness(fz, CLASSIC)
        lines.append("| perturbed-coplanar fuzz run ({} cases, seed {}) | valid PLCs per mesher | {} | {} | "
                     "- | - |".format(len(fz["cases"]), fz["config"]["seed"],
                                      _pct(*fn) if fn else "-", _pct(*fc) if fc else "-"))
        if fn and fc:
            verdicts.append(("1. more robust: fuzz run", "certified: new {} vs classic {}".format(
                _pct(*fn), _pct(*fc)), fn[0] / max(1, fn[1]) > fc[0] / max(1, fc[1])))
    lines.append("")
    # speed and Steiner points, new against classic on the inputs both certify
    lines += ["| data set | inputs both certify | Steiner total new / classic | geometric mean "
              "(s_classic+1)/(s_new+1) | new fewer / more | inputs >= {:g} s | time ratio classic / new: "
              "geometric mean, median |".format(MIN_TIME_S), "|---|---|---|---|---|---|---|"]
    for name, title, d in data:
        if not d or NEW not in d["systems"] or CLASSIC not in d["systems"]:
            continue
        st, sp = steiner(d, NEW, CLASSIC), speed(d, NEW, CLASSIC)
        lines.append("| {} | {} | {} / {} | {} | {} / {} | {} | {}, {} |".format(
            title, st["n"], st["total_a"], st["total_b"], _f(st["geomean"]), st["fewer"], st["more"],
            sp["n"], _f(sp["geomean"]), _f(sp["median"])))
        verdicts.append(("2. faster: {}".format(title), "time ratio classic / new over {} inputs: geometric "
                         "mean {}, median {}".format(sp["n"], _f(sp["geomean"]), _f(sp["median"])),
                         sp["n"] > 0 and sp["geomean"] > 1))
        verdicts.append(("3. fewer Steiner points: {}".format(title), "over {} inputs: total {} vs {}, "
                         "geometric mean of (s_classic+1)/(s_new+1) {}".format(
                             st["n"], st["total_a"], st["total_b"], _f(st["geomean"])),
                         st["n"] > 0 and st["total_a"] < st["total_b"] and st["geomean"] > 1))
    lines.append("")
    # the merging contribution, on the inputs all four certify
    four = (NEW, NEW_NM, CLASSIC, CLASSIC_NM)
    lines += ["The merging contribution, on the inputs all four variants certify: Steiner totals, and in "
              "brackets the geometric mean of (s + 1) / (s_new + 1) against the new algorithm with merging.",
              "", "| data set | inputs | new | new, no merging | classic | classic, no merging |",
              "|---|---|---|---|---|---|"]
    for name, title, d in data:
        if not d or any(x not in d["systems"] for x in four):
            continue
        rows = [_runs(i) for i in valid_inputs(d)]
        rows = [rs for rs in rows if all(_certified(rs.get(x)) for x in four)]
        tot = {x: sum(rs[x]["steiner"]["total"] for rs in rows) for x in four}
        gm = {x: _geomean([(rs[x]["steiner"]["total"] + 1) / (rs[NEW]["steiner"]["total"] + 1) for rs in rows])
              for x in four}
        lines.append("| {} | {} | {} |".format(title, len(rows), " | ".join(
            "{} ({})".format(tot[x], _f(gm[x])) for x in four)))
        n = len(rows)
        verdicts.append(("4a. merging removes Steiner points (new): {}".format(title),
                         "over {} inputs: with merging {} vs without {}".format(n, tot[NEW], tot[NEW_NM]),
                         n > 0 and tot[NEW] < tot[NEW_NM]))
        verdicts.append(("4b. merging removes Steiner points (classic): {}".format(title),
                         "over {} inputs: with merging {} vs without {}".format(n, tot[CLASSIC], tot[CLASSIC_NM]),
                         n > 0 and tot[CLASSIC] < tot[CLASSIC_NM]))
        verdicts.append(("4c. merging is only part of it, new adds fewer without merging too: {}".format(title),
                         "over {} inputs: new {} vs classic {}, both without merging (geometric mean {})".format(
                             n, tot[NEW_NM], tot[CLASSIC_NM], _f(gm[CLASSIC_NM] / gm[NEW_NM])),
                         n > 0 and tot[NEW_NM] < tot[CLASSIC_NM]))
    lines.append("")
    verdicts.sort(key=lambda v: v[0].split(" ", 1)[0])
    lines += ["| claim | measured | verdict |", "|---|---|---|"]
    for claim, measured, ok in verdicts:
        lines.append("| {} | {} | {} |".format(claim, measured, _verdict(ok)))
    lines.append("")
    return lines


if __name__ == "__main__":
    import sys
    print("\n".join(section(sys.argv[1])))
