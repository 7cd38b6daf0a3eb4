"""Plots of the bench results for RESULTS.md (matplotlib, Agg backend).

Each function takes the parsed JSON the bench wrote and a file path NAME.png,
draws only what is in the data, writes NAME.png, NAME.pdf and NAME.svg (the
same figure; PDF and SVG without timestamps, so the same data give the same
files) and returns the PNG's path, or None when there is nothing to draw or
matplotlib is missing. On every plot a value of 0 and a run that did not
finish look different: a finished 0 is marked "0", a run that did not finish
is marked with a cross and named in the legend.
"""
import json
import math
import os

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    from matplotlib.patches import Patch
    matplotlib.rcParams["svg.hashsalt"] = "cdt3"  # stable ids in the SVG
    HAVE_MPL = True
except ImportError:  # the report still works, without figures
    HAVE_MPL = False

COLORS = {"cdt3": "#1f77b4", "cgal": "#2ca02c", "tetgen": "#d62728",
          "cdt3-new": "#1f77b4", "cdt3-classic": "#ff7f0e"}
ORDER = ["cdt3", "cgal", "tetgen", "cdt3-new", "cdt3-classic"]


def load_json(path):
    """The parsed JSON file at path, or None when it is missing or not JSON."""
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _color(name):
    return COLORS.get(name, "#7f7f7f")


FORMATS = (("png", {"Software": None}), ("pdf", {"CreationDate": None, "Producer": None}),
           ("svg", {"Date": None}))


def _save(fig, path):
    """Writes the figure as PNG (150 dpi), PDF and SVG beside each other; the
    bounding box is cut to what is drawn (no blank margins)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    base = os.path.splitext(path)[0]
    for ext, meta in FORMATS:
        fig.savefig(base + "." + ext, dpi=150, bbox_inches="tight", pad_inches=0.08,
                    metadata=meta)
    plt.close(fig)
    return base + ".png"


def twins(path):
    """The PDF and SVG written beside the PNG path by _save."""
    base = os.path.splitext(path)[0]
    return [base + ".pdf", base + ".svg"]


def _systems(runs):
    names = {s["name"] for d in runs for s in d["systems"]}
    return [n for n in ORDER if n in names] + sorted(names - set(ORDER))


def dt_bars(runs, key, ylabel, title, path, scale=1.0):
    """Grouped bars: one group per point set (dist, N), one bar per system;
    failed systems get an empty slot marked 'failed'."""
    if not HAVE_MPL or not runs:
        return None
    systems = _systems(runs)
    labels = ["%s\n%s pts" % (d["dist"], _kilo(d["points"])) for d in runs]
    fig, ax = plt.subplots(figsize=(max(6, 1.6 * len(runs) + 2), 4.2))
    width = 0.8 / max(1, len(systems))
    drawn = False
    for j, name in enumerate(systems):
        for i, d in enumerate(runs):
            s = next((x for x in d["systems"] if x["name"] == name), None)
            x = i + (j - (len(systems) - 1) / 2) * width
            v = s.get(key) if s else None
            if s is None:
                continue
            if s["status"] != "ok" or v is None:
                ax.text(x, 0, s["status"], rotation=90, ha="center", va="bottom", fontsize=8,
                        color=_color(name))
                continue
            ax.bar(x, v * scale, width, color=_color(name),
                   label=name if i == 0 or not drawn else None)
            drawn = True
    handles, names = ax.get_legend_handles_labels()
    uniq = dict(zip(names, handles))
    ax.legend([uniq[n] for n in systems if n in uniq], [n for n in systems if n in uniq])
    ax.set_xticks(range(len(runs)))
    ax.set_xticklabels(labels)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(axis="y", alpha=0.3)
    return _save(fig, path)


def dt_scaling(series, path):
    """Median wall time against N (log-log), one line per system."""
    if not HAVE_MPL or not series:
        return None
    series = sorted(series, key=lambda d: d["points"])
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    any_line = False
    for name in _systems(series):
        pts = [(d["points"], s["median_s"]) for d in series for s in d["systems"]
               if s["name"] == name and s["status"] == "ok" and s["median_s"]]
        if not pts:
            continue
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=_color(name), label=name)
        any_line = True
    if not any_line:
        plt.close(fig)
        return None
    failed = sorted({s["name"] for d in series for s in d["systems"] if s["status"] != "ok"})
    title = "Delaunay tetrahedralization, uniform points"
    if failed:
        title += "\n(no data: %s failed)" % ", ".join(failed)
    ax.set_xscale("log")
    ax.set_yscale("log")
    # plain numbers on the log axis, minor ticks labelled too (few decades)
    fmt = matplotlib.ticker.FuncFormatter(lambda v, _: "%g" % v)
    ax.yaxis.set_major_formatter(fmt)
    ax.yaxis.set_minor_formatter(fmt)
    ax.tick_params(axis="y", which="minor", labelsize=7)
    ax.set_xlabel("points")
    ax.set_ylabel("median wall time (s)")
    ax.set_title(title)
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    return _save(fig, path)


def mesh_steiner(mesh, path):
    """Horizontal bars of Steiner points per input (symlog axis), one bar per
    system, for the inputs where some run added Steiner points or did not
    finish (the others, finished with 0 by every system, are counted in the
    title). A run that finished with 0 points is marked "0" at the axis; a run
    that did not finish gets no bar but "x did not finish" at the axis, in its
    system's colour, and the legend counts them."""
    if not HAVE_MPL or not mesh or not mesh.get("inputs"):
        return None
    systems = mesh["systems"]

    def run(inp, name):
        return next((x for x in inp["runs"] if x["system"] == name), None)

    def steiner(inp, name):
        r = run(inp, name)
        return r["steiner"]["total"] if r and r["status"] == "ok" and r["steiner"] else None

    def unfinished(inp, name):
        r = run(inp, name)
        return r is not None and steiner(inp, name) is None

    inputs = [i for i in mesh["inputs"]
              if any((steiner(i, n) or 0) > 0 or unfinished(i, n) for n in systems)]
    zero = sum(1 for i in mesh["inputs"]
               if i not in inputs and any(steiner(i, n) is not None for n in systems))
    if not inputs:
        return None
    n = len(inputs)
    fig, ax = plt.subplots(figsize=(7.5, 1.2 + 0.2 * n * len(systems)))
    h = 0.8 / len(systems)
    vmax = max([steiner(i, s) or 0 for i in inputs for s in systems] + [1])
    handles = []
    for j, name in enumerate(systems):
        ys, vs, zs, xs_dnf = [], [], [], []
        for i, inp in enumerate(inputs):
            y = i + (j - (len(systems) - 1) / 2) * h
            v = steiner(inp, name)
            if v is None:
                if unfinished(inp, name):
                    xs_dnf.append(y)
            elif v == 0:
                zs.append(y)
            else:
                ys.append(y)
                vs.append(v)
        ax.barh(ys, vs, h, color=_color(name))
        for y in zs:
            ax.text(0.05, y, "0", va="center", ha="left", fontsize=7, color=_color(name))
        for y in xs_dnf:
            ax.text(0.05, y, "\u00d7 did not finish", va="center", ha="left", fontsize=7,
                    fontweight="bold", color=_color(name))
        # explicit handles: a system with no finished run draws no bar to copy
        handles.append(Patch(color=_color(name), label=name + (
            " (%d did not finish)" % len(xs_dnf) if xs_dnf else "")))
    ax.set_yticks(range(n))
    ax.set_yticklabels([inp["name"] for inp in inputs], fontsize=8)
    ax.set_ylim(n - 0.5, -0.5)
    ax.set_xscale("symlog", linthresh=1)
    ax.set_xlim(0, vmax * 2.5)  # room for the longest bar
    ax.set_xlabel("Steiner points (symlog scale)")
    ax.set_title("Steiner points per input\n(%d more inputs finished with 0 everywhere)" % zero,
                 fontsize=10, pad=24 if len(handles) > 1 else 6)
    ax.grid(axis="x", alpha=0.3)
    ax.legend(handles=handles, fontsize=8, loc="lower center", bbox_to_anchor=(0.5, 1.0),
              ncol=min(3, len(handles)), frameon=False, borderaxespad=0.2)
    return _save(fig, path)


def mesh_time_scatter(mesh, path):
    """Wall time of each cdt3 algorithm against TetGen's on the inputs both
    finished, log-log, with the diagonal (below it cdt3 is faster)."""
    if not HAVE_MPL or not mesh or "tetgen" not in mesh.get("systems", []):
        return None
    fig, ax = plt.subplots(figsize=(5.5, 5.2))
    lo, hi, drawn = None, None, False
    for name in mesh["systems"]:
        if name == "tetgen":
            continue
        xs, ys = [], []
        for inp in mesh["inputs"]:
            rs = {r["system"]: r for r in inp["runs"]}
            a, b = rs.get(name), rs.get("tetgen")
            if a and b and a["status"] == "ok" and b["status"] == "ok" and \
                    a["wall_s"] > 0 and b["wall_s"] > 0:  # a log axis
                xs.append(b["wall_s"])
                ys.append(a["wall_s"])
        if not xs:
            continue
        ax.scatter(xs, ys, s=18, color=_color(name), label="%s (%d inputs)" % (name, len(xs)))
        lo = min([lo] + xs + ys) if lo is not None else min(xs + ys)
        hi = max([hi] + xs + ys) if hi is not None else max(xs + ys)
        drawn = True
    if not drawn:
        plt.close(fig)
        return None
    ax.plot([lo, hi], [lo, hi], "k--", lw=0.8, label="same time")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("TetGen wall time (s)")
    ax.set_ylabel("cdt3 wall time (s)")
    ax.set_title("Wall time per input, both finished")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return _save(fig, path)


def _kilo(n):
    if n >= 1000000 and n % 1000000 == 0:
        return "%dM" % (n // 1000000)
    if n >= 1000 and n % 1000 == 0:
        return "%dk" % (n // 1000)
    return str(n)


def finite(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)
