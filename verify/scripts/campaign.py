#!/usr/bin/python3
"""campaign.py -- meshes a set of inputs with cdt3 and TetGen once, then runs
one or more verifiers on every mesh and compares their verdicts: the
false-rejection count of a verifier change, measured before and after on the
same meshes.

  campaign.py mesh --work DIR [--bin DIR] [--shared DIR] [--generated]
                   [--fetched DIR] [--fuzz N] [--timeout S]
      meshes every input into DIR/meshes (cdt3 new with --stats; tetgen -pO0Q)
      and lists the cases in DIR/cases.tsv. Inputs: every PLC of --shared (its
      MANIFEST.tsv), corpora/generate's set (--generated), the models of
      --fetched (MANIFEST.tsv rows fetched and read by cdt3), and the first N
      cases of scripts/fuzz (its case drawing, perturbation and bases, seed 1:
      the same inputs as `scripts/fuzz --budget N`).
  campaign.py verify --work DIR --verify BIN --tag NAME [--timeout S] [--only SUBSTR]
      runs BIN on every mesh (cdt3's kept hulls with --hull, TetGen's with
      --merge-angle 0.1) and writes DIR/verdicts-NAME.tsv (case, exit code,
      first failed check, seconds).
  campaign.py compare --work DIR TAG...
      counts per source and mesher: certified / rejected / bad input / other
      for each tag, and every case whose verdict differs between the tags.
  campaign.py times --work DIR TAG [--min S]
      verify time / mesher time for the meshes the mesher took >= S seconds for.
  (verify takes --mesher M to run only one mesher's meshes, --extra ARG to pass
  an option such as --ignore-claims.)

Stdlib only; run with /usr/bin/python3.
"""
import argparse
import csv
import importlib.machinery
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FORMATS = (".poly", ".smesh", ".off", ".stl", ".ply", ".obj", ".mesh")


def run(argv, cwd=None, timeout=600):
    t0 = time.monotonic()
    try:
        r = subprocess.run(argv, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout)
        return r.returncode, r.stdout.decode("utf-8", "replace"), time.monotonic() - t0
    except subprocess.TimeoutExpired:
        return None, "timeout", time.monotonic() - t0


def load_fuzz():
    path = os.path.join(REPO, "scripts", "fuzz")
    sys.path.insert(0, os.path.join(REPO, "scripts", "fuzz.d"))
    sys.path.insert(0, os.path.join(REPO, "corpora", "gen"))
    loader = importlib.machinery.SourceFileLoader("cdt3_fuzz", path)
    spec = importlib.util.spec_from_loader("cdt3_fuzz", loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    return mod


def inputs(a, work):
    """[(source, name, plc path)]"""
    out = []
    if a.shared:
        man = os.path.join(a.shared, "MANIFEST.tsv")
        with open(man, newline="") as fh:
            for r in csv.DictReader(fh, delimiter="\t"):
                f = os.path.join(a.shared, r["file"])
                if os.path.isfile(f):
                    out.append(("shared", r["file"], f))
    if a.generated:
        d = os.path.join(work, "generated")
        if not os.path.isfile(os.path.join(d, "MANIFEST.tsv")):
            subprocess.run(["/usr/bin/python3", os.path.join(REPO, "corpora", "generate"), d],
                           stdout=subprocess.DEVNULL, check=True)
        for f in sorted(os.listdir(d)):
            if f.endswith(".poly"):
                out.append(("generated", f, os.path.join(d, f)))
    if a.fetched:
        with open(os.path.join(a.fetched, "MANIFEST.tsv"), newline="") as fh:
            for r in csv.DictReader(fh, delimiter="\t"):
                if r.get("fetch") == "ok" and r.get("cdt3_reads") == "ok":
                    f = os.path.join(a.fetched, r["file"])
                    if os.path.isfile(f):
                        out.append(("fetched", r["file"], f))
    if a.fuzz:
        fz = load_fuzz()
        import bases
        o = {"seed": 1, "modes": ("rotate", "jitter", "float32", "snap"), "eps": (1e-16, 1e-4)}
        files, _ = bases.candidates("generated,examples,fetched,shared", REPO, os.path.join(work, "fuzzbases"))
        base_list, _ = bases.prepare(files, os.path.join(a.bin, "cdt3"), os.path.join(work, "fuzzbases"), 2000)
        d = os.path.join(work, "fuzz")
        os.makedirs(d, exist_ok=True)
        for i in range(a.fuzz):
            case = fz.draw_case(o, i, base_list)
            inp = os.path.join(d, "%05d.poly" % i)
            if not os.path.isfile(inp):
                _, rc, _ = fz.perturb(os.path.join(a.bin, "cdt3"), case["base_poly"], inp, case["mode"],
                                      case["eps"], case["perturb_seed"])
                if rc != 0:
                    continue
            out.append(("fuzz", "%05d %s %s %g" % (i, os.path.basename(case["base"]), case["mode"],
                                                   case["eps"]), inp))
    return out


def cmd_mesh(a):
    work = os.path.abspath(a.work)
    os.makedirs(os.path.join(work, "meshes"), exist_ok=True)
    cdt3 = os.path.join(a.bin, "cdt3")
    tetgen = shutil.which("tetgen")
    rows = []
    for k, (src, name, plc) in enumerate(inputs(a, work)):
        base = os.path.join(work, "meshes", "%s-%05d" % (src, k))
        os.makedirs(base, exist_ok=True)
        # cdt3
        pre = os.path.join(base, "c")
        if not os.path.isfile(pre + ".done"):
            rc, out, secs = run([cdt3, "mesh", plc, "-o", pre, "-q", "--stats", pre + ".stats.json"],
                                timeout=a.timeout)
            with open(pre + ".done", "w") as fh:
                fh.write("%s\t%.3f\t%s\n" % (rc, secs, out.strip().splitlines()[-1][:200] if out.strip() else ""))
        rc, secs, _ = open(pre + ".done").read().split("\t", 2)
        hull = 0
        if rc == "0":
            try:
                st = json.load(open(pre + ".stats.json"))
                hull = int(st.get("events", {}).get("carve.no_volume", 0) == 1 or st.get("facets_in", -1) == 0)
            except (OSError, ValueError):
                pass
        rows.append((src, name, plc, "cdt3", pre, rc, secs, hull))
        # TetGen
        if tetgen:
            tdir = os.path.join(base, "t")
            tpre = os.path.join(tdir, "in.1")
            if not os.path.isfile(tdir + ".done"):
                os.makedirs(tdir, exist_ok=True)
                tin = os.path.join(tdir, "in" + os.path.splitext(plc)[1])
                shutil.copyfile(plc, tin)
                if plc.endswith((".poly", ".smesh")):
                    nd = os.path.splitext(plc)[0] + ".node"
                    if os.path.isfile(nd):
                        shutil.copyfile(nd, os.path.join(tdir, "in.node"))
                rc, out, secs = run([tetgen, "-pO0Q", os.path.basename(tin)], cwd=tdir, timeout=a.timeout)
                with open(tdir + ".done", "w") as fh:
                    fh.write("%s\t%.3f\t\n" % (rc, secs))
            rc, secs, _ = open(tdir + ".done").read().split("\t", 2)
            if rc == "0" and not os.path.isfile(tpre + ".ele"):
                rc = "noout"
            tin = [f for f in os.listdir(tdir) if f.startswith("in.") and not f.startswith("in.1.")
                   and f.endswith(FORMATS)]
            rows.append((src, name, os.path.join(tdir, tin[0]) if tin else plc, "tetgen", tpre, rc, secs, 0))
        print("%s %s: %s" % (src, name, " ".join("%s=%s" % (r[3], r[5]) for r in rows[-2:])), flush=True)
    with open(os.path.join(work, "cases.tsv"), "w") as fh:
        fh.write("source\tname\tplc\tmesher\tprefix\tmesh_rc\tmesh_s\thull\n")
        for r in rows:
            fh.write("\t".join(str(x) for x in r) + "\n")
    return 0


def cases(work):
    with open(os.path.join(work, "cases.tsv"), newline="") as fh:
        return list(csv.DictReader(fh, delimiter="\t"))


def cmd_verify(a):
    work = os.path.abspath(a.work)
    out = os.path.join(work, "verdicts-%s.tsv" % a.tag)
    done = {}
    if os.path.isfile(out):
        with open(out, newline="") as fh:
            for r in csv.DictReader(fh, delimiter="\t"):
                done[r["prefix"]] = r
    new = not os.path.isfile(out)
    fh = open(out, "a")
    if new:
        fh.write("prefix\trc\tfailed\tseconds\twitness\n")
    for c in cases(work):
        if c["mesh_rc"] != "0" or c["prefix"] in done:
            continue
        if a.only and a.only not in c["prefix"] + c["name"]:
            continue
        if a.mesher and c["mesher"] != a.mesher:
            continue
        argv = [a.verify, "--plc", c["plc"], c["prefix"], "--threads", "1"] + a.extra
        if c["hull"] == "1":
            argv.append("--hull")
        if c["mesher"] == "tetgen":
            argv += ["--merge-angle", "0.1"]
        rc, text, secs = run(argv, timeout=a.timeout)
        failed = "".join(m.group(1) for m in re.finditer(r"^([A-Z]) FAIL", text, re.M))
        wit = ""
        for line in text.splitlines():
            if " FAIL " in line or re.match(r"^\S+:\d+: ", line):
                wit = line[:300].replace("\t", " ")
                break
        fh.write("%s\t%s\t%s\t%.3f\t%s\n" % (c["prefix"], rc, failed, secs, wit))
        fh.flush()
    fh.close()
    return 0


def verdict(r):
    if r is None:
        return "-"
    return {"0": "cert", "1": "rejected", "3": "badinput"}.get(r["rc"], "other")


def cmd_compare(a):
    work = os.path.abspath(a.work)
    vs = {}
    for t in a.tags:
        with open(os.path.join(work, "verdicts-%s.tsv" % t), newline="") as fh:
            vs[t] = {r["prefix"]: r for r in csv.DictReader(fh, delimiter="\t")}
    table = {}
    diffs = []
    for c in cases(work):
        if c["mesh_rc"] != "0":
            continue
        key = (c["source"], c["mesher"])
        row = table.setdefault(key, {t: {} for t in a.tags})
        got = []
        for t in a.tags:
            v = verdict(vs[t].get(c["prefix"]))
            row[t][v] = row[t].get(v, 0) + 1
            got.append(v)
        if len(set(got)) > 1:
            diffs.append((c, [(t, vs[t].get(c["prefix"])) for t in a.tags]))
    print("%-10s %-7s %s" % ("source", "mesher", "  ".join("%-34s" % t for t in a.tags)))
    for key in sorted(table):
        cells = []
        for t in a.tags:
            d = table[key][t]
            cells.append("%-34s" % ("cert %d rej %d bad %d other %d none %d" %
                                    (d.get("cert", 0), d.get("rejected", 0), d.get("badinput", 0),
                                     d.get("other", 0), d.get("-", 0))))
        print("%-10s %-7s %s" % (key[0], key[1], "  ".join(cells)))
    for c, rs in diffs:
        print("DIFF %s %s %s (%s):" % (c["source"], c["mesher"], c["name"], c["prefix"]))
        for t, r in rs:
            print("   %-10s %s %s" % (t, verdict(r), (r or {}).get("witness", "")[:200]))
    return 0


def cmd_times(a):
    """verify seconds / mesher seconds per mesher, over the meshes the mesher
    took at least --min seconds for (one run each; the machine's load varies)."""
    work = os.path.abspath(a.work)
    with open(os.path.join(work, "verdicts-%s.tsv" % a.tag), newline="") as fh:
        vs = {r["prefix"]: r for r in csv.DictReader(fh, delimiter="\t")}
    rows = {}
    for c in cases(work):
        v = vs.get(c["prefix"])
        if c["mesh_rc"] != "0" or v is None or float(c["mesh_s"]) < a.min:
            continue
        rows.setdefault(c["mesher"], []).append((float(v["seconds"]) / float(c["mesh_s"]),
                                                 float(c["mesh_s"]), float(v["seconds"]), c["name"]))
    for mesher, rs in sorted(rows.items()):
        rs.sort()
        med = rs[len(rs) // 2][0]
        print("%-7s %4d meshes >= %.2g s: verify/mesh median %.3f, max %.3f (%s: %.2f s / %.2f s)"
              % (mesher, len(rs), a.min, med, rs[-1][0], rs[-1][3], rs[-1][2], rs[-1][1]))
        for r in rs[-5:]:
            print("        %.3f  %-40s mesh %.2f s verify %.2f s" % (r[0], r[3][:40], r[1], r[2]))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    m = sub.add_parser("mesh")
    m.add_argument("--work", required=True)
    m.add_argument("--bin", default=os.path.join(REPO, "build", "bin"))
    m.add_argument("--shared")
    m.add_argument("--generated", action="store_true")
    m.add_argument("--fetched")
    m.add_argument("--fuzz", type=int, default=0)
    m.add_argument("--timeout", type=float, default=300)
    v = sub.add_parser("verify")
    v.add_argument("--work", required=True)
    v.add_argument("--verify", required=True)
    v.add_argument("--tag", required=True)
    v.add_argument("--timeout", type=float, default=600)
    v.add_argument("--only")
    v.add_argument("--mesher", help="only the meshes of this mesher (cdt3, tetgen)")
    v.add_argument("--extra", action="append", default=[], help="an extra verifier argument")
    t = sub.add_parser("times")
    t.add_argument("--work", required=True)
    t.add_argument("tag")
    t.add_argument("--min", type=float, default=0.1, help="meshes the mesher took this long for")
    c = sub.add_parser("compare")
    c.add_argument("--work", required=True)
    c.add_argument("tags", nargs="+")
    a = ap.parse_args()
    return {"mesh": cmd_mesh, "verify": cmd_verify, "compare": cmd_compare, "times": cmd_times}[a.cmd](a)


if __name__ == "__main__":
    sys.exit(main())
