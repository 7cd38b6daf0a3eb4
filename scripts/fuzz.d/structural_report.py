"""structural_report.py SUMMARY.json... -- the RESULTS.md section of the
structural fuzzer's runs (scripts/fuzz --structural), one table row per run
(the first the Release build, later ones e.g. the ASan+UBSan build), then the
mutations' coverage and every disagreement or bad case with its reproducer."""
import json
import os
import re
import sys

COLS = ("agree-valid", "agree-invalid", "accepted-invalid", "rejected-valid", "not-rejected",
        "failed-valid", "crash", "timeout", "invalid", "unverified", "oracle-error")
EXPLAIN = {
    "accepted-invalid": "the oracle finds an intersection, cdt3 wrote a mesh",
    "rejected-valid": "the oracle finds none, cdt3 refused the input as invalid (exit 3)",
    "not-rejected": "the oracle finds an intersection, cdt3 failed otherwise (exit 1 or 4)",
    "failed-valid": "the oracle finds none, cdt3 failed to mesh it (exit 1 or 4)",
    "invalid": "cdt3 wrote a mesh that cdt3-verify does not certify",
}

# Why cdt3 fails on a valid surface, for the messages that state the mechanism:
# each is a limit of Steiner points in double precision on a surface that is
# valid but closer to touching itself than the rounding of a point. Any other
# message (and every crash, timeout, invalid mesh or wrong verdict) is listed
# as unexplained.
CAUSES = (
    (r"too short to split in double precision", "too-short",
     "the split point computed for a subsegment or edge rounds onto one of its endpoints: no "
     "double lies far enough inside it (a vertex moved within about 1e-15 of another, or a "
     "collapse or T-junction leaving an edge that short, makes one)"),
    (r"segment recovery: .*: its split point coincides with|"
     r"facet recovery: a Steiner point \(.*\) coincides with point", "split-rounds-onto-vertex",
     "a split point rounds exactly onto another vertex: two segments (or a segment and a vertex) "
     "that do not meet pass closer than the rounding of a coordinate, e.g. the midpoint of one "
     "edge 1.6e-17 from another edge after a collapse on a symmetric polyhedron"),
    (r"(turns a subface over in projection|folds when projected on its plane: .*cannot split .*) "
     r"\(it lies \S+ ulp beyond .*thinner there than the rounding", "subface-thinner-than-rounding",
     "a Steiner point lies less than one ulp (the message gives it) beyond an edge of the subface "
     "or facet triangle it splits, in the facet's projection: the triangle is thinner there than "
     "the rounding of a point"),
    (r"crosses subsegment .*closer than the rounding of a point", "subsegments-within-rounding",
     "a vertex of one subsegment lies less than one ulp (the message gives it) from the line of "
     "another in their common plane: after rounding, the two subsegments cross"),
    (r"closer than the rounding of their Steiner points", "facets-within-rounding",
     "two facets that do not touch come closer than the rounding of a Steiner point: the rounded "
     "point lands so that a subface of one facet is also one of the other"),
)


def cause(cls, msg):
    """(label, explanation) of a disagreement of class cls with cdt3's message msg, or None."""
    if cls != "failed-valid":
        return None
    for rx, label, text in CAUSES:
        if re.search(rx, msg or ""):
            return label, text
    return None


def main(paths):
    runs = []
    for p in paths:
        try:
            with open(p) as fh:
                runs.append((p, json.load(fh)))
        except (OSError, ValueError):
            pass
    print("## Structural fuzzing against an oracle (`scripts/fuzz --structural`)")
    print()
    if not runs:
        print("No run finished.")
        return 0
    print("Each case: a triangle surface of the corpora with one to three structural mutations "
          "(a repeated vertex used by faces, an edge collapsed exactly, a sliver point off an edge by "
          "1e-15 to 1e-3 of it, a vertex pushed through or up to a nearby face's plane by up to 1e-3 "
          "of the diagonal, a repeated or flipped face, a T-junction, a second copy overlapping, "
          "nested or apart, a rigid motion rounded to doubles), then `cdt3 mesh` (its output through "
          "`cdt3-verify`) and the oracle `cgal-selfx`: CGAL 5.5's Polygon_mesh_processing "
          "self-intersection test with an exact kernel, after merging points with identical "
          "coordinates and dropping the triangles that collapse. Agreement: cdt3 refuses (exit 3) "
          "exactly the surfaces the oracle finds self-intersecting and meshes the others into a "
          "certified mesh; points that span no volume (fewer than four distinct, or all in one "
          "plane, decided exactly) admit no mesh, and refusing them counts as agree-invalid.")
    print()
    print("| build | cases | seed | " + " | ".join(COLS) + " | agreement | s |")
    print("|---|---|---|" + "---|" * (len(COLS) + 2))
    for p, d in runs:
        c = d["counts"]
        name = "ASan+UBSan" if "asan" in p else "Release"
        agr = "-" if d.get("agreement") is None else "%.2f%%" % (100 * d["agreement"])
        print("| %s | %d | %d | " % (name, d["cases"], d["config"]["seed"])
              + " | ".join(str(c.get(k, 0)) for k in COLS) + " | %s | %d |" % (agr, d["seconds"]))
    print()
    for k, v in EXPLAIN.items():
        print("- %s: %s" % (k, v))
    print()
    for p, d in runs:
        cp = d.get("check_p")
        if not cp:
            continue
        name = "ASan+UBSan" if "asan" in p else "Release"
        print("Second oracle, `cdt3-verify --plc-only` (the verifier's own exact PLC check P, no code of "
              "cdt3's or CGAL's), %s run: against cgal-selfx %s; against cdt3 %s." % (
                  name, ", ".join("%s %d" % kv for kv in sorted(cp["vs_oracle"].items())),
                  ", ".join("%s %d" % kv for kv in sorted(cp["vs_cdt3"].items()))))
        for c in d.get("check_p_disagreements", [])[:20]:
            print("- case %d (%s): check P says %s, cgal-selfx: %s; %s" % (
                c["id"], c["base"], c["check_p"]["p"], c["oracle"][:80], "; ".join(c["mutations"])[:160]))
        print()
    cov = {}
    for _, d in runs:
        for case in d.get("all_cases", []):
            for m in {x.split(":")[0] for x in case["mutations"]}:
                row = cov.setdefault(m, {})
                row[case["class"]] = row.get(case["class"], 0) + 1
    if cov:
        print("Cases by mutation (a case counts once per kind it applies):")
        print()
        keys = [k for k in COLS if any(k in r for r in cov.values())]
        print("| mutation | " + " | ".join(keys) + " |")
        print("|---|" + "---|" * len(keys))
        for m in sorted(cov):
            print("| %s | " % m + " | ".join(str(cov[m].get(k, 0)) for k in keys) + " |")
        print()
    pats = {}
    for p, d in runs:
        for c in d.get("disagreements", []):
            if c["class"] in ("failed-valid", "not-rejected", "rejected-valid"):
                msg = (c.get("cdt3") or "").split(" | ")[-1]
                msg = re.sub(r"^\S+?(:\d+)?: ", "", msg)
                ca = cause(c["class"], msg)  # on the whole message, before it is cut
                msg = re.sub(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", "#", msg)[:110]
                key = (c["class"], ca[0] if ca else "unexplained", msg)
                pats[key] = pats.get(key, 0) + 1
    if pats:
        print("cdt3's messages on the cases it did not mesh as the oracle says (numbers as #):")
        print()
        print("| class | cases | cause | cdt3's message |")
        print("|---|---|---|---|")
        for (cls, label, msg), n in sorted(pats.items(), key=lambda kv: -kv[1]):
            print("| %s | %d | %s | %s |" % (cls, n, label, msg.replace("|", "/")))
        print()
    used, unexplained, total = {}, 0, 0
    for p, d in runs:
        for c in d.get("disagreements", []):
            total += 1
            ca = cause(c["class"], (c.get("cdt3") or "").split(" | ")[-1])
            if ca:
                used[ca[0]] = used.get(ca[0], 0) + 1
            else:
                unexplained += 1
    if total:
        print("Causes (cdt3 failing on a valid surface: each a limit of double-precision Steiner "
              "points, not an input error cdt3 should have reported):")
        print()
        for _, label, text in CAUSES:
            if label in used:
                print("- %s (%d): %s." % (label, used[label], text))
        print()
        print("%d of %d disagreements and bad cases explained by a cause above; %d unexplained%s." % (
            total - unexplained, total, unexplained,
            " (a failure whose message states no such limit stays unexplained, and so does every crash, "
            "timeout, invalid mesh or wrong verdict)"
            if unexplained else ""))
        print()
    listed = 0
    for p, d in runs:
        for c in d.get("disagreements", []):
            if not listed:
                print("Disagreements and bad cases (each saved with its commands under `out/repro/%s/cases/`, "
                      "minimized by delta debugging over its triangles):" % os.path.basename(os.path.dirname(p)))
                print()
            listed += 1
            mi = c.get("minimized")
            small = (" minimized to %d triangles%s" % (mi["faces"], "" if mi["confirmed"] else " (not confirmed)")
                     if mi else "")
            full = (c.get("cdt3") or "").split(" | ")[-1]
            msg = full[:180].replace("|", "/")
            ca = cause(c["class"], full)
            print("- case %d (%s) %s [%s], %d triangles%s: %s; cdt3: %s; oracle: %s"
                  % (c["id"], c["base"], c["class"], ca[0] if ca else "unexplained", c["faces"], small,
                     "; ".join(c["mutations"])[:200], msg or "-", c["oracle"][:100]))
    if not listed:
        print("No disagreement and no bad case.")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
