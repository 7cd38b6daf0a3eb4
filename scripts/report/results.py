#!/usr/bin/env python3
"""Regenerates RESULTS.md from the outputs of scripts/repro (OUT folder).

usage: results.py OUT [PLOTDIR]   (PLOTDIR default: docs/results of the repository)

Every figure comes from a file the suite wrote in this run; nothing is typed in.
Reads OUT/examples.tsv (10-examples.sh), OUT/dt/*.json (20-dt-bench.sh),
OUT/mesh.json (30-mesh-bench.sh), OUT/fetched.json (32-fetched-bench.sh), the claims
runs OUT/claims-*.json (50-claims.sh) with OUT/fuzz/summary.json (40-fuzz.sh), and
appends any OUT/*.section.md. Prints the report on stdout; writes every figure as PNG, PDF
and SVG into PLOTDIR and every table as CSV and LaTeX into PLOTDIR/tables.

The commit line names the commit scripts/repro ran on (CDT3_REPRO_COMMIT, and
CDT3_REPRO_DIRTY=1 when it ran with --allow-dirty on uncommitted changes; without
them, this script asks git itself). Absolute paths of the machine are written
relative to the repository.
"""
import csv
import glob
import os
import platform
import subprocess
import re
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import claims  # noqa: E402
import large  # noqa: E402
import plots  # noqa: E402
import tables  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


load_json = plots.load_json


def cmd_out(args):
    try:
        return subprocess.run(args, capture_output=True, text=True, timeout=20).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "?"


def md(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def fnum(x, fmt="%.3f", none="-"):
    return fmt % x if plots.finite(x) else none


def mb(x):
    return "%.1f" % (x / 1e6) if plots.finite(x) else "-"


# ------------------------------------------------------------------ header

def machine_lines():
    cpu = "?"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem = "?"
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemTotal:"):
                    mem = "%.1f GB" % (int(line.split()[1]) / 1e6)
                    break
    except OSError:
        pass
    osname = platform.system()
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    osname = line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    cc = cmd_out(["cc", "--version"]).split("\n")[0]
    pk = cmd_out(["dpkg-query", "-W", "-f", "${Package} ${Version}, ", "tetgen", "libtet1.5-dev",
                  "libcgal-dev"]).rstrip(", ")
    return ["Machine: {} ({} cores), {} RAM; {} (kernel {}, {}); compiler: {}.".format(
                cpu, os.cpu_count(), mem, osname, platform.release(), platform.machine(), cc),
            "", "Peers (Debian packages): {}.".format(pk or "?")]


# What scripts/repro itself rewrites: not a change to the source it ran on.
GENERATED = ["RESULTS.md", "docs/results"]


def source_changes():
    """Tracked files with uncommitted changes, outside what the report writes
    ("?" when git cannot tell)."""
    out = cmd_out(["git", "-C", REPO, "status", "--porcelain", "--untracked-files=no", "--", "."]
                  + [":!" + g for g in GENERATED])
    return out


def commit_state():
    """(commit hash, dirty) of the tree the suite ran on."""
    head = os.environ.get("CDT3_REPRO_COMMIT")
    if head:
        return head, os.environ.get("CDT3_REPRO_DIRTY", "0") == "1"
    head = cmd_out(["git", "-C", REPO, "rev-parse", "HEAD"]) or "?"
    ch = source_changes()
    return head, head == "?" or ch == "?" or bool(ch)


def commit_line(head, dirty):
    return "cdt3 commit: `{}`{}".format(
        head[:12], " (with uncommitted changes to tracked files)" if dirty else
        ", a clean tree: `git checkout {}` then `scripts/repro` reproduces this run".format(head[:12]))


def relpaths(text):
    """Absolute paths of the machine made relative: under the repository's
    folder (or beside it, as ../shared/corpora) relative to the repository;
    under the temporary folder as <tmp>/...; system paths (/usr/...) kept."""
    parent = os.path.dirname(REPO)
    tmp = os.path.realpath(tempfile.gettempdir())

    def fix(m):
        p = m.group(0)
        for root in (REPO, os.path.realpath(REPO)):
            if p == root:
                return "."
            if p.startswith(root + "/"):
                return p[len(root) + 1:]
        for root in (parent, os.path.realpath(parent)):
            if root != "/" and p.startswith(root + "/"):
                return os.path.relpath(p, REPO)
        for root in ("/tmp", tmp):
            if p.startswith(root + "/"):
                return "<tmp>/" + p[len(root) + 1:]
        return p
    return re.sub(r"(?<![\w.~-])/(?:[\w.+@-]+/)*[\w.+@-]+", fix, text)


# ------------------------------------------------------------------ examples

def examples_section(out):
    path = os.path.join(out, "examples.tsv")
    if not os.path.exists(path):
        return []
    lines = ["## Examples", "",
             "| input | algo | exit | verified | points out | Steiner | tets | time (s) | message |",
             "|---|---|---|---|---|---|---|---|---|"]
    with open(path) as f:
        for row in csv.DictReader(f, delimiter="\t"):
            st = load_json(row["stats"]) or {}
            msg = (st.get("message") or "").replace("|", "\\|")
            lines.append("| {} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
                os.path.basename(row["file"]), row["algo"], row["exit"], row["verified"],
                st.get("points_out", "-"), st.get("steiner", {}).get("total", "-"),
                st.get("tets", "-"),
                "%.3f" % st["time_s"]["total"] if "time_s" in st else "-", msg))
    lines.append("")
    return lines


# ------------------------------------------------------------------ Delaunay bench

def dt_runs(out):
    """The point sets of the main table, the size series, and the target runs
    (target-*.json: 1M uniform points against CGAL, cdt3 on 1 and 2 threads)."""
    main, series, target = [], [], []
    for p in sorted(glob.glob(os.path.join(out, "dt", "*.json"))):
        d = load_json(p)
        if not d or "systems" not in d:
            continue
        d["_file"] = os.path.relpath(p, out)
        base = os.path.basename(p)
        (series if base.startswith("series-") else target if base.startswith("target-")
         else main).append(d)
    order = {"uniform": 0, "sphere": 1, "grid": 2, "clustered": 3}
    main.sort(key=lambda d: (order.get(d["dist"], 9), d["points"]))
    target.sort(key=lambda d: (d["points"], d.get("cdt3_threads", 1)))
    return main, series, target


# The Delaunay targets: cdt3 / CGAL at most this with 1 and with 2 threads, and
# at most DT_TARGET_BPT bytes per tet (peak RSS).
DT_TARGET_RATIO = {1: 0.5, 2: 0.35}
DT_TARGET_BPT = 40.0


def dt_target_lines(target):
    """The table of the target runs and one line per target, met or not."""
    if not target:
        return []
    lines = ["### Targets: 1M uniform points, cdt3 on 1 and 2 threads", "",
             "Each row is one `cdt3-bench dt --vs cgal --threads N --check` process (CGAL on one "
             "thread). Targets: cdt3 / CGAL at most {} with one thread and {} with two; at most "
             "{:.0f} bytes per tet.".format(DT_TARGET_RATIO[1], DT_TARGET_RATIO[2], DT_TARGET_BPT),
             "",
             "| points | cdt3 threads | cdt3 s | CGAL s | cdt3/CGAL | target | bytes/tet cdt3 / CGAL "
             "| check | source |", "|---|---|---|---|---|---|---|---|---|"]
    verdicts = []
    for d in target:
        s = {x["name"]: x for x in d["systems"]}
        th = d.get("cdt3_threads", 1)
        c, g = s.get("cdt3"), s.get("cgal")
        ok = c and g and c["status"] == "ok" and g["status"] == "ok"
        r = d.get("ratio", {}).get("cgal")
        lim = DT_TARGET_RATIO.get(th)
        chk = next((k for k in d.get("checks", []) if k["a"] == "cdt3"), None)
        chks = chk["result"] if chk else "-"
        lines.append("| {} | {} | {} | {} | {} | {} | {} / {} | {} | `{}` |".format(
            d["points"], th, fnum(c["median_s"]) if ok else (c or {}).get("status", "-"),
            fnum(g["median_s"]) if ok else (g or {}).get("status", "-"), fnum(r),
            "<= {}".format(lim) if lim else "-",
            fnum(c.get("bytes_per_tet"), "%.1f") if ok else "-",
            fnum(g.get("bytes_per_tet"), "%.1f") if ok else "-", chks, d["_file"]))
        if lim is not None:
            met = ok and plots.finite(r) and r <= lim
            verdicts.append("- {} points, {} thread{}: cdt3/CGAL {} (target <= {}): **{}**.".format(
                d["points"], th, "s" if th > 1 else "", fnum(r), lim, "met" if met else "NOT MET"))
        if ok:
            b = c.get("bytes_per_tet")
            met = plots.finite(b) and b <= DT_TARGET_BPT
            verdicts.append("- {} points, {} thread{}: {} bytes/tet (target <= {:.0f}): "
                            "**{}**.".format(d["points"], th, "s" if th > 1 else "",
                                             fnum(b, "%.1f"), DT_TARGET_BPT,
                                             "met" if met else "NOT MET"))
        if chk and chk["result"] != "identical":
            verdicts.append("- {} points, {} threads: the tets of cdt3 and CGAL are "
                            "**{}**.".format(d["points"], th, chk["result"]))
    return lines + [""] + verdicts + [""]


def dt_table(d):
    sysd = {s["name"]: s for s in d["systems"]}
    lines = ["| system | status | median s | min s | max s | Mpoints/s | tets | peak RSS MB "
             "| bytes/tet (RSS) | cdt3 / this |", "|---|---|---|---|---|---|---|---|---|---|"]
    for s in d["systems"]:
        ratio = d.get("ratio", {}).get(s["name"]) if s["name"] != "cdt3" else None
        if s["status"] != "ok":
            lines.append("| {} | **{}** | - | - | - | - | - | {} | - | - |".format(
                s["name"], s["status"], mb(s.get("peak_bytes"))))
            continue
        lines.append("| {} | ok | {} | {} | {} | {} | {} | {} | {} | {} |".format(
            s["name"], fnum(s["median_s"]), fnum(s["min_s"]), fnum(s["max_s"]),
            fnum(s["points_per_s"] / 1e6 if plots.finite(s["points_per_s"]) else None),
            s["tets"], mb(s["peak_bytes"]), fnum(s["bytes_per_tet"], "%.1f"),
            fnum(ratio) if s["name"] != "cdt3" else "-"))
    notes = []
    for s in d["systems"]:
        if s["status"] != "ok" and s.get("message"):
            notes.append("- {} {}: {}".format(s["name"], s["status"], md(s["message"])))
    c = sysd.get("cdt3")
    if c and c["status"] == "ok":
        notes.append("- cdt3's own accounting: peak {} bytes during the call, {} bytes/tet over "
                     "the input PLC; its Delaunay phase (`time_delaunay`) median {} s.".format(
                         int(c["accounted_peak_bytes"]), fnum(c["accounted_bytes_per_tet"], "%.1f"),
                         fnum(c["delaunay_median_s"])))
    for k in d.get("checks", []):
        if k["result"] == "identical":
            notes.append("- check {} vs {}: **identical** sets of tetrahedra ({} each).".format(
                k["a"], k["b"], k["tets_a"]))
        elif k["result"] == "different":
            notes.append("- check {} vs {}: **different**: {} vs {} tets, {} only in {}, {} only "
                         "in {}{}.".format(k["a"], k["b"], k["tets_a"], k["tets_b"], k["only_a"],
                                           k["a"], k["only_b"], k["b"],
                                           " (degenerate input: its Delaunay tetrahedralization "
                                           "is not unique, each system breaks ties its own way)"
                                           if d["dist"] == "grid" else ""))
        else:
            notes.append("- check {} vs {}: not compared: {}.".format(k["a"], k["b"],
                                                                     md(k["message"])))
    return lines + [""] + notes


def dt_section(out, plotdir):
    main, series, target = dt_runs(out)
    if not main and not series and not target:
        return []
    lines = ["## Delaunay tetrahedralization: cdt3 vs CGAL vs TetGen (`cdt3-bench dt`)", "",
             "One `cdt3-bench dt` process per point set; systems alternate repetition by "
             "repetition. Every measurement runs in its own forked child: the wall time is taken "
             "inside the child around the triangulation call only (cdt3: `cdt3_tetrahedralize` on "
             "a points-only PLC; CGAL: `Delaunay_triangulation_3<Epick>` built from the point "
             "range; TetGen: `tetrahedralize()` with switches `{}`), and the peak RSS is that "
             "child's own (`wait4`). bytes/tet = (peak RSS - RSS of a child that does nothing) "
             "/ tets, so it includes each system's copy of the input points. A ratio cdt3/peer "
             "below 1 means cdt3 is faster. Times on a shared machine are noisy: compare the "
             "ratios of one run.".format(
                 (main or series or target)[0].get("versions", {}).get("tetgen_switches", "?")),
             ""]
    cg = (main or series or target)[0].get("versions", {}).get("cgal")
    if cg:
        lines += ["CGAL version (from its headers): {}.".format(cg), ""]
    if main:
        lines += ["| points | dist | cdt3 s | CGAL s | TetGen s | cdt3/CGAL | cdt3/TetGen | "
                  "bytes/tet cdt3 / CGAL / TetGen | source |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for d in main:
            s = {x["name"]: x for x in d["systems"]}

            def med(n):
                x = s.get(n)
                return fnum(x["median_s"]) if x and x["status"] == "ok" else (
                    x["status"] if x else "-")

            def bpt(n):
                x = s.get(n)
                return fnum(x.get("bytes_per_tet"), "%.0f") if x and x["status"] == "ok" else "-"
            r = d.get("ratio", {})
            lines.append("| {} | {} | {} | {} | {} | {} | {} | {} / {} / {} | `{}` |".format(
                d["points"], d["dist"], med("cdt3"), med("cgal"), med("tetgen"),
                fnum(r.get("cgal")), fnum(r.get("tetgen")), bpt("cdt3"), bpt("cgal"),
                bpt("tetgen"), d["_file"]))
        lines.append("")
        figs = [plots.dt_bars(main, "points_per_s", "million points per second",
                              "Delaunay tetrahedralization throughput (median)",
                              os.path.join(plotdir, "dt_throughput.png"), scale=1e-6),
                plots.dt_bars(main, "bytes_per_tet", "bytes per tetrahedron (peak RSS)",
                              "Memory at peak", os.path.join(plotdir, "dt_memory.png"))]
        for d in main:
            lines += ["### {} {} points (seed {}, {} repetitions{})".format(
                d["points"], d["dist"], d["seed"], d["repeat"], load_note(d)), ""]
            lines += dt_table(d) + [""]
    else:
        figs = []
    lines += dt_target_lines(target)
    if series:
        figs.append(plots.dt_scaling(series + [d for d in main if d["dist"] == "uniform"],
                                     os.path.join(plotdir, "dt_scaling.png")))
        lines += ["### Size series, uniform points", "",
                  "| points | " + " | ".join(plots._systems(series)) + " |",
                  "|---|" + "---|" * len(plots._systems(series))]
        for d in sorted(series, key=lambda d: d["points"]):
            s = {x["name"]: x for x in d["systems"]}
            lines.append("| {} | ".format(d["points"]) + " | ".join(
                fnum(s[n]["median_s"]) + " s" if n in s and s[n]["status"] == "ok"
                else (s[n]["status"] if n in s else "-") for n in plots._systems(series)) + " |")
        lines.append("")
    lines += figure_links(figs, plotdir)
    return lines


def load_note(d):
    a, b = d.get("loadavg_start"), d.get("loadavg_end")
    if plots.finite(a) and plots.finite(b):
        return "; load average {:.1f} before, {:.1f} after, on {} cores".format(a, b, os.cpu_count())
    return ""


def figure_links(figs, plotdir):
    out = []
    for f in figs:
        if f:
            rel = os.path.relpath(f, REPO)
            out.append("![{}]({})".format(os.path.splitext(os.path.basename(f))[0], rel))
            out.append("")
            out.append("Figure as [PDF]({}), [SVG]({}).".format(
                *[os.path.relpath(t, REPO) for t in plots.twins(f)]))
            out.append("")
    if out:
        out.append("")
    elif not plots.HAVE_MPL:
        out += ["(matplotlib not available: no figures)", ""]
    return out


# ------------------------------------------------------------------ PLC bench

def mesh_section(out, plotdir, run="mesh", title="PLCs: cdt3 vs TetGen", intro=None):
    """The section of one `cdt3-bench mesh` run, OUT/RUN.json; figures RUN_*.png."""
    d = load_json(os.path.join(out, run + ".json"))
    if not d:
        return []
    systems = d["systems"]
    ninp = len(d["inputs"])
    cats = sorted({i["category"] for i in d["inputs"]})
    lines = ["## {} (`cdt3-bench mesh`)".format(title), ""] + ([intro, ""] if intro else []) + [
             "{} inputs ({}), each through every system as a subprocess with a {} s timeout; "
             "TetGen 1.5 runs as `tetgen {}` (a CDT without quality refinement or optimisation "
             "flips). Every output goes through `cdt3-verify`{} (TetGen's with `--merge-angle 0.1`, "
             "the rule by which `tetgen -p` merges nearly flat facets and drops their common "
             "segments). Times are wall times of the "
             "whole process (reading and writing included).".format(
                 ninp, ", ".join(cats), fnum(d["timeout_s"], "%g"), d.get("tetgen_switches", "?"),
                 "" if d.get("verifier") else
                 " -- **cdt3-verify was not found in this run: every output is unverified**"),
             ""]
    if load_note(d):
        lines += ["Machine load during the runs: " + load_note(d).lstrip("; ") + ".", ""]
    lines += ["| system | runs | ok (finished) | verified | failed | timeout | crash | "
              "verify-failed | finished | verified |", "|---|---|---|---|---|---|---|---|---|---|"]
    for name in systems:
        s = d["summary"][name]
        pct = lambda x: "%.0f%%" % (100 * x) if plots.finite(x) else "-"  # noqa: E731
        lines.append("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
            name, s["runs"], s["ok"], s["verified"], s["failed"], s["timeout"], s["crash"],
            s["verify_failed"], pct(s["success_rate"]), pct(s["verified_rate"])))
    lines.append("")
    if len(cats) > 1:
        lines += ["| category | inputs | " + " | ".join(systems) + " |",
                  "|---|---|" + "---|" * len(systems)]
        for c in cats:
            inp = [i for i in d["inputs"] if i["category"] == c]
            cells = []
            for name in systems:
                rs = [r for i in inp for r in i["runs"] if r["system"] == name]
                ok = sum(r["status"] == "ok" for r in rs)
                ver = sum(r["verified"] == "yes" for r in rs)
                cells.append("{} ok, {} verified".format(ok, ver))
            lines.append("| {} | {} | {} |".format(c, len(inp), " | ".join(cells)))
        lines.append("")
    vs = d.get("vs_tetgen", {})
    if vs:
        lines += ["| against TetGen | both finish | both >= 0.1 s | time ratio: median / geometric mean "
                  "(those) | Steiner total (this / TetGen) | geometric mean (s+1)/(s_TetGen+1) (inputs) | "
                  "TetGen fails, this verifies | this fails, TetGen finishes |",
                  "|---|---|---|---|---|---|---|---|"]
        for name, v in vs.items():
            lines.append("| {} | {} | {} | {} / {} | {} / {} | {} ({}) | {} | {} |".format(
                name, v["both_ok"], v.get("timed", "-"), fnum(v["median_time_ratio"]),
                fnum(v.get("geomean_time_ratio")), v.get("steiner_total", "-"),
                v.get("steiner_total_tetgen", "-"), fnum(v.get("geomean_steiner_ratio_plus1")),
                v.get("steiner_inputs", "-"), v["tetgen_fails_cdt3_verifies"], v["cdt3_fails_tetgen_ok"]))
        lines += ["", "Time ratios are over the inputs on which both take at least 0.1 s of wall time "
                  "(shorter runs are mostly process start-up); Steiner points as totals, and the "
                  "geometric mean of (s+1)/(s_TetGen+1) over the inputs where either count is > 0.", ""]
    # per input
    lines += ["| input | category | " + " | ".join(systems) + " |",
              "|---|---|" + "---|" * len(systems)]
    for i in d["inputs"]:
        rs = {r["system"]: r for r in i["runs"]}
        cells = []
        for name in systems:
            r = rs.get(name)
            if not r:
                cells.append("-")
            elif r["status"] == "ok":
                cells.append("ok{}: {} Steiner, {} tets, {} s".format(
                    "" if r["verified"] == "yes" else " (" + r["verified"] + ")",
                    r["steiner"]["total"], r["tets"], fnum(r["wall_s"])))
            else:
                cells.append("**{}**".format(r["status"]))
        lines.append("| {} | {} | {} |".format(md(i["name"]), md(i["category"]), " | ".join(cells)))
    lines.append("")
    reasons = {}
    for i in d["inputs"]:
        for r in i["runs"]:
            if r["status"] != "ok":
                msg = r["message"]
                # the input path leads most messages: group by the rest
                for p in (i["file"] + ":", i["file"]):
                    if msg.startswith(p):
                        msg = msg[len(p):].lstrip(": ")
                        break
                if r.get("verify_message"):
                    msg = (msg + " / " if msg else "") + "verify: " + r["verify_message"]
                if len(msg) > 240:
                    msg = msg[:237] + "..."
                key = (r["system"], r["status"], msg)
                reasons[key] = reasons.get(key, 0) + 1
    if reasons:
        lines += ["Why runs did not finish (system, status, message, number of inputs):", ""]
        for (s, st, msg), n in sorted(reasons.items(), key=lambda kv: (kv[0][0], -kv[1])):
            lines.append("- {} {} ({}x): {}".format(s, st, n, md(msg) or "(no message)"))
        lines.append("")
    figs = [plots.mesh_steiner(d, os.path.join(plotdir, run + "_steiner.png")),
            plots.mesh_time_scatter(d, os.path.join(plotdir, run + "_time.png"))]
    lines += figure_links(figs, plotdir)
    return lines


# ------------------------------------------------------------------ main

def durations(out):
    parts = []
    for name, path in (("Delaunay bench", os.path.join(out, "dt", "duration_s")),
                       ("PLC bench", os.path.join(out, "mesh.duration_s")),
                       ("fetched-models bench", os.path.join(out, "fetched.duration_s")),
                       ("scale bench", os.path.join(out, "large.duration_s"))):
        try:
            with open(path) as f:
                parts.append("{} {} s".format(name, f.read().strip()))
        except OSError:
            pass
    return parts


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: results.py OUT [PLOTDIR]")
    out = sys.argv[1]
    plotdir = sys.argv[2] if len(sys.argv) > 2 else os.path.join(REPO, "docs", "results")
    full = os.environ.get("CDT3_REPRO_FULL", "0") == "1"
    head, dirty = commit_state()
    lines = []
    if dirty:
        lines += ["**Not reproducible from a commit: generated with uncommitted changes to tracked "
                  "files (`scripts/repro --allow-dirty`) on top of `{}`.**".format(head[:12]), ""]
    lines += ["# RESULTS", "",
              "Generated by `scripts/repro`{} on {}; do not edit by hand.".format(
                  " --full" if full else "", time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())),
              ""] + machine_lines() + ["", commit_line(head, dirty), ""]
    took = durations(out)
    if took:
        lines += ["Bench steps took: " + ", ".join(took) + ".", ""]
    lines += claims.section(out)
    lines += examples_section(out)
    lines += dt_section(out, plotdir)
    lines += mesh_section(out, plotdir)
    lines += mesh_section(out, plotdir, "fetched", "Real models fetched from Debian and npm packages",
                          "Every model `scripts/fetch-corpora` downloads (manifest `corpora/manifest`, "
                          "licences in `corpora/fetched/MANIFEST.tsv`), as downloaded: many are not "
                          "valid PLCs (self-intersecting or degenerate surfaces, broken files from "
                          "test suites), which cdt3 rejects with a message and exit 3. A mesh cdt3 "
                          "keeps as the convex hull's CDT (facets enclosing no volume, or none) is "
                          "verified in `--hull` mode.")
    lines += large.section(out, plotdir, figure_links, load_note)
    sections = sorted(f for f in os.listdir(out) if f.endswith(".section.md"))
    for s in sections:
        with open(os.path.join(out, s)) as f:
            lines += f.read().rstrip("\n").split("\n") + [""]
    lines = relpaths("\n".join(lines)).split("\n")
    tabledir = os.path.join(plotdir, "tables")
    lines = tables.export(lines, tabledir, os.path.relpath(tabledir, REPO))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
