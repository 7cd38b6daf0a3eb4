"""The scale bench's RESULTS.md section: large inputs through cdt3 and TetGen.

Reads what scripts/repro.d/50-large.sh wrote into OUT: large.json (one
`cdt3-bench mesh` run), large.tsv (file, category, triangles of each input)
and large.work/NNNN/cdt3-new/stats.json (cdt3's own phase times, input NNNN
in the bench's order). Figures: log-log time and peak memory against
triangles, cdt3's per-phase time shares. Every figure comes from these files.

Ratios (the project's rule): time ratios only over inputs both systems finish
and on which both take >= 0.1 s (the others are listed, not in the headline);
Steiner points as totals and as the geometric mean of (s + 1) / (s_TetGen + 1)
over the inputs where either count is > 0.
"""
import csv
import math
import os

try:
    import plots
except ImportError:  # imported from elsewhere
    from . import plots

PHASES = ["read", "prepare", "delaunay", "segments", "facets", "carve", "write"]
# prepare: validity checks, facet merging, the facets' 2D CDTs; other: the
# rest of cdt3's total (argument parsing, the stats, freeing)
OTHER = "other"
MIN_TIMED_S = 0.1
TARGET_TRIANGLES = 50000


def _triangles(out):
    """(category, file name) -> triangles, from OUT/large.tsv."""
    res = {}
    try:
        with open(os.path.join(out, "large.tsv"), newline="") as f:
            for r in csv.DictReader(f, delimiter="\t"):
                res[(r["category"], os.path.basename(r["file"]))] = int(r["triangles"])
    except (OSError, ValueError, KeyError):
        pass
    return res


def _geomean(xs):
    xs = [x for x in xs if x > 0 and math.isfinite(x)]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else float("nan")


def _median(xs):
    xs = sorted(xs)
    n = len(xs)
    if not n:
        return float("nan")
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def _f(x, fmt="%.2f"):
    return fmt % x if x is not None and math.isfinite(x) else "-"


def rows(out):
    """One dict per input: name, category, triangles, and per system its run."""
    d = plots.load_json(os.path.join(out, "large.json"))
    if not d:
        return None, []
    tri = _triangles(out)
    res = []
    for i, inp in enumerate(d["inputs"]):
        runs = {r["system"]: r for r in inp["runs"]}
        cat = inp["category"]
        t = tri.get((cat, os.path.basename(inp["file"])))
        st = plots.load_json(os.path.join(out, "large.work", "%04d" % i, "cdt3-new", "stats.json")) or {}
        res.append({"name": inp["name"], "category": cat, "triangles": t, "cdt3": runs.get("cdt3-new"),
                    "tetgen": runs.get("tetgen"), "phases": st.get("time_s") or {}})
    return d, res


def _ok(r):
    return r is not None and r["status"] == "ok"


def summary(res):
    """The headline figures over rows(): a dict."""
    both = [x for x in res if _ok(x["cdt3"]) and _ok(x["tetgen"])]
    timed = [x for x in both if x["cdt3"]["wall_s"] >= MIN_TIMED_S and x["tetgen"]["wall_s"] >= MIN_TIMED_S]
    tr = [x["cdt3"]["wall_s"] / x["tetgen"]["wall_s"] for x in timed]
    sc = [x["cdt3"]["steiner"]["total"] for x in both]
    stg = [x["tetgen"]["steiner"]["total"] for x in both]
    sr = [(a + 1) / (b + 1) for a, b in zip(sc, stg) if a > 0 or b > 0]
    mr = [x["cdt3"]["peak_rss_bytes"] / x["tetgen"]["peak_rss_bytes"] for x in both
          if x["tetgen"]["peak_rss_bytes"] > 0]
    return {"inputs": len(res), "both_ok": len(both), "timed": len(timed),
            "untimed": [x["name"] for x in both if x not in timed],
            "time_median": _median(tr), "time_geomean": _geomean(tr),
            "steiner_cdt3": sum(sc), "steiner_tetgen": sum(stg), "steiner_n": len(sr),
            "steiner_geomean": _geomean(sr), "rss_geomean": _geomean(mr),
            "cdt3_verified": sum(1 for x in res if x["cdt3"] and x["cdt3"]["verified"] == "yes"),
            "cdt3_ok": sum(1 for x in res if _ok(x["cdt3"]))}


def _fig_loglog(res, key, ylabel, title, path, scale=1.0):
    if not plots.HAVE_MPL:
        return None
    plt = plots.plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    drawn = False
    for sysname, label in (("cdt3", "cdt3"), ("tetgen", "TetGen 1.5 -pO0")):
        pts = sorted((x["triangles"], x[sysname][key] * scale) for x in res
                     if x["triangles"] and _ok(x[sysname]) and x[sysname][key] > 0)
        if not pts:
            continue
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-" if sysname == "cdt3" else "s--",
                  color=plots._color(sysname), label=label, alpha=0.85)
        drawn = True
    if not drawn:
        plt.close(fig)
        return None
    # runs that did not finish: a cross at the top of the plot over their size
    for sysname, label in (("cdt3", "cdt3"), ("tetgen", "TetGen 1.5 -pO0")):
        xs = sorted(x["triangles"] for x in res if x["triangles"] and x[sysname] and not _ok(x[sysname]))
        if xs:
            ax.plot(xs, [0.97] * len(xs), linestyle="none", marker="x", markersize=8, markeredgewidth=2,
                    color=plots._color(sysname), transform=ax.get_xaxis_transform(), clip_on=False,
                    label="%s did not finish (%d)" % (label, len(xs)))
    ax.set_xlabel("input triangles")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    return plots._save(fig, path)


def _share(p, ph):
    """Percent of p["total"] in phase ph (OTHER: what the phases leave)."""
    if ph == OTHER:
        return max(0.0, 100.0 * (p["total"] - sum(p.get(k, 0) for k in PHASES)) / p["total"])
    return 100.0 * p.get(ph, 0) / p["total"]


def _fig_phases(res, path):
    if not plots.HAVE_MPL:
        return None
    rs = [x for x in res if _ok(x["cdt3"]) and x["phases"].get("total")]
    if not rs:
        return None
    rs.sort(key=lambda x: x["triangles"] or 0)
    plt = plots.plt
    fig, ax = plt.subplots(figsize=(max(6.4, 0.55 * len(rs) + 2), 4.4))
    bottom = [0.0] * len(rs)
    cmap = plt.get_cmap("tab10")
    for k, ph in enumerate(PHASES + [OTHER]):
        v = [_share(x["phases"], ph) for x in rs]
        ax.bar(range(len(rs)), v, bottom=bottom, color=cmap(k), label=ph)
        bottom = [b + y for b, y in zip(bottom, v)]
    ax.set_xticks(range(len(rs)))
    ax.set_xticklabels([x["name"] for x in rs], rotation=60, ha="right", fontsize=8)
    ax.set_ylabel("share of cdt3's own total time (%)")
    ax.set_title("cdt3 phases on the large inputs")
    ax.set_ylim(0, 100)
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    return plots._save(fig, path)


def verify_lines(d, res):
    """The verifier's time on each certified output against the time of the
    mesher that made it (cdt3's outputs carry its claims): the targets are
    at most 1.0 for cdt3's, at most 3 for TetGen's."""
    rows_ = []
    for x in sorted(res, key=lambda x: (x["category"], x["triangles"] or 0)):
        cells, ratios = [], []
        for sysname in ("cdt3", "tetgen"):
            r = x[sysname]
            if _ok(r) and r.get("verified") == "yes" and r.get("verify_s") and r["wall_s"] > 0:
                ratios.append(r["verify_s"] / r["wall_s"])
                cells += ["%.2f" % r["wall_s"], "%.2f" % r["verify_s"], "%.2f" % ratios[-1]]
            else:
                ratios.append(None)
                cells += ["-", "-", "-"]
        if ratios[0] is not None or ratios[1] is not None:
            rows_.append((x, cells, ratios))
    if not rows_:
        return []
    jobs, vth = d.get("verify_jobs"), d.get("verify_threads")
    if jobs == 1 and vth:
        how = ("each output verified alone, after the timed runs, by `cdt3-verify --threads {}`, "
               "as the mesher ran alone with `--threads {}`".format(vth, d.get("cdt3_threads", 1)))
    else:
        how = ("an input's outputs verified together, up to {} at once, each with `--threads` {}"
               .format(jobs if jobs else "-", vth if vth else "processors / that number"))
    lines = ["The verifier's wall time on each certified output against the wall time of the mesher "
             "that made it (`cdt3-verify` as the bench runs it: {}; cdt3's outputs with their "
             "claims; one verification against the median of the mesher's timed runs). Targets: "
             "verify / mesh at most 1.0 for cdt3's outputs, at most 3 for TetGen's.".format(how),
             "",
             "| input | triangles | cdt3 s | verify s | verify / cdt3 | TetGen s | verify s | verify / TetGen |",
             "|---|---|---|---|---|---|---|---|"]
    for x, cells, _ in rows_:
        lines.append("| {} | {} | {} |".format(x["name"], x["triangles"] or "-", " | ".join(cells)))
    c = [r[0] for _, _, r in rows_ if r[0] is not None]
    t = [r[1] for _, _, r in rows_ if r[1] is not None]
    lines += ["",
              "- cdt3's outputs: verify / mesh at most 1.0 on {} of {} (largest {}).".format(
                  sum(1 for v in c if v <= 1.0), len(c), _f(max(c)) if c else "-"),
              "- TetGen's outputs: verify / mesh at most 3 on {} of {} (largest {}).".format(
                  sum(1 for v in t if v <= 3.0), len(t), _f(max(t)) if t else "-"), ""]
    return lines


def section(out, plotdir, figure_links, load_note=lambda d: ""):
    """The section's lines ([] without OUT/large.json)."""
    d, res = rows(out)
    if not d:
        return []
    s = summary(res)
    lines = ["## Large inputs: cdt3 vs TetGen (`cdt3-bench mesh`, scale bench)", "",
             "The bumpy-sphere series (`corpora/generate-large`: an icosahedron subdivided k times, vertices "
             "moved to radius 1 + 0.25 sin 7θ sin 6φ + 0.1 sin(23θ + 11φ)) and every fetched real model of "
             "20,000 triangles or more (`corpora/manifest`; self-intersecting ones are invalid-input cases), "
             "through cdt3 (defaults) and `tetgen -pO0` in one `cdt3-bench mesh` run, with a {} s timeout; "
             "every output through `cdt3-verify` (TetGen's with `--merge-angle 0.1`). Times are whole-process "
             "wall times, {}, peak memory the process's largest peak RSS (`wait4`) over those runs, on a "
             "shared machine{}.".format(
                 _f(d.get("timeout_s"), "%g"),
                 "the median of {} runs per system, cdt3 and TetGen in turn".format(d.get("repeat", 1))
                 if d.get("repeat", 1) > 1 else "from one run",
                 (": " + load_note(d).lstrip("; ")) if load_note(d) else ""),
             ""]
    lines += ["- cdt3 finished {} of {} inputs, {} certified; both systems finished {}.".format(
                  s["cdt3_ok"], s["inputs"], s["cdt3_verified"], s["both_ok"]),
              "- Time cdt3 / TetGen over the {} inputs both finish in >= {} s each: median {}, geometric mean "
              "{}{}.".format(s["timed"], MIN_TIMED_S, _f(s["time_median"]), _f(s["time_geomean"]),
                             "; not in these (faster than {} s): {}".format(MIN_TIMED_S, ", ".join(s["untimed"]))
                             if s["untimed"] else ""),
              "- Steiner points over the inputs both finish: cdt3 {} in total, TetGen {}; geometric mean of "
              "(s + 1) / (s_TetGen + 1) over the {} inputs where either is > 0: {}.".format(
                  s["steiner_cdt3"], s["steiner_tetgen"], s["steiner_n"], _f(s["steiner_geomean"])),
              "- Peak RSS cdt3 / TetGen, geometric mean over the inputs both finish: {}.".format(
                  _f(s["rss_geomean"])), ""]
    lines += ["| input | category | triangles | cdt3 s | TetGen s | time ratio | Steiner cdt3 / TetGen | "
              "peak MB cdt3 / TetGen | RSS ratio | cdt3 certified | TetGen certified |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    big = []
    for x in sorted(res, key=lambda x: (x["category"], x["triangles"] or 0)):
        c, t = x["cdt3"], x["tetgen"]

        def cell(r, fmt):
            return fmt(r) if _ok(r) else ("**%s**" % r["status"] if r else "-")
        tr = c["wall_s"] / t["wall_s"] if _ok(c) and _ok(t) and t["wall_s"] > 0 else None
        timed = tr is not None and min(c["wall_s"], t["wall_s"]) >= MIN_TIMED_S
        rr = c["peak_rss_bytes"] / t["peak_rss_bytes"] if _ok(c) and _ok(t) and t["peak_rss_bytes"] else None
        lines.append("| {} | {} | {} | {} | {} | {} | {} / {} | {} / {} | {} | {} | {} |".format(
            x["name"], x["category"], x["triangles"] if x["triangles"] else "-",
            cell(c, lambda r: "%.2f" % r["wall_s"]), cell(t, lambda r: "%.2f" % r["wall_s"]),
            (_f(tr) if timed else "(%s, < %g s)" % (_f(tr), MIN_TIMED_S)) if tr is not None else "-",
            cell(c, lambda r: str(r["steiner"]["total"])), cell(t, lambda r: str(r["steiner"]["total"])),
            cell(c, lambda r: "%.0f" % (r["peak_rss_bytes"] / 1e6)),
            cell(t, lambda r: "%.0f" % (r["peak_rss_bytes"] / 1e6)), _f(rr),
            c["verified"] if c else "-", t["verified"] if t else "-"))
        if (x["triangles"] or 0) > TARGET_TRIANGLES:
            big.append((x, tr, rr))
    lines.append("")
    if big:
        lines += ["Targets on each input above {:,} triangles (cdt3 wall <= 0.8 x TetGen, Steiner <= 1.0 x "
                  "TetGen, peak RSS <= 0.6 x TetGen, certified):".format(TARGET_TRIANGLES), ""]
        for x, tr, rr in big:
            c, t = x["cdt3"], x["tetgen"]
            if not (_ok(c) and _ok(t)):
                lines.append("- {}: not both finished (cdt3 {}, TetGen {})".format(
                    x["name"], c["status"] if c else "-", t["status"] if t else "-"))
                continue
            sc, stg = c["steiner"]["total"], t["steiner"]["total"]
            lines.append("- {}: time {} ({}), Steiner {} / {} ({}), RSS {} ({}), {}".format(
                x["name"], _f(tr), "met" if tr <= 0.8 else "not met", sc, stg,
                "met" if sc <= stg else "not met", _f(rr), "met" if rr is not None and rr <= 0.6 else "not met",
                "certified" if c["verified"] == "yes" else "**not certified**"))
        lines.append("")
    lines += verify_lines(d, res)
    ph = [x for x in res if _ok(x["cdt3"]) and x["phases"].get("total")]
    if ph:
        lines += ["cdt3's own phase times (share of its total, from its stats; prepare: validity checks, "
                  "facet merging, the facets' 2D CDTs; {}: the rest):".format(OTHER), "",
                  "| input | triangles | total s | " + " | ".join(PHASES + [OTHER]) + " |",
                  "|---|---|---|" + "---|" * (len(PHASES) + 1)]
        for x in sorted(ph, key=lambda x: x["triangles"] or 0):
            p = x["phases"]
            lines.append("| {} | {} | {} | {} |".format(
                x["name"], x["triangles"] or "-", _f(p["total"]),
                " | ".join("%.0f%%" % _share(p, k) for k in PHASES + [OTHER])))
        lines.append("")
    figs = [_fig_loglog(res, "wall_s", "wall time (s)", "Time against input size",
                        os.path.join(plotdir, "large_time.png")),
            _fig_loglog(res, "peak_rss_bytes", "peak RSS (MB)", "Peak memory against input size",
                        os.path.join(plotdir, "large_memory.png"), scale=1e-6),
            _fig_phases(res, os.path.join(plotdir, "large_phases.png"))]
    lines += figure_links(figs, plotdir)
    return lines
