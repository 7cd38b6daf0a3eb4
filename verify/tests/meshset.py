"""meshset -- the inputs and meshes the verifier's script tests share: the
valid generated PLCs of corpora/generate, examples/, generated surfaces, the
team corpora when $CDT3_CORPORA is set; each meshed by cdt3 and by TetGen 1.5
-pO0 (Python 3, standard library only)."""
import argparse
import csv
import os
import shutil
import subprocess
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def start(prefix, count=None):
    """The common command line (--bin DIR [--work DIR] [-v], and --count N
    with that default when count is given): (args, (cdt3, cdt3-verify,
    tetgen), work folder, made when not given), or None when a tool is
    missing (printed; the test then skips)."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    if count is not None:
        ap.add_argument("--count", type=int, default=count)
    ap.add_argument("--work")
    ap.add_argument("-v", action="store_true")
    a = ap.parse_args()
    t = tools(a.bin)
    if not t:
        return None
    work = a.work or tempfile.mkdtemp(prefix=prefix)
    os.makedirs(work, exist_ok=True)
    return a, t, work


def tools(bindir):
    """(cdt3, cdt3-verify, tetgen) paths, or None after printing why a test
    must skip (a tool is missing)."""
    cdt3, verify = os.path.join(bindir, "cdt3"), os.path.join(bindir, "cdt3-verify")
    tetgen = shutil.which("tetgen")
    if not (os.access(cdt3, os.X_OK) and os.access(verify, os.X_OK)):
        print("SKIP: cdt3 or cdt3-verify not built")
        return None
    if not tetgen:
        print("SKIP: tetgen not installed")
        return None
    return cdt3, verify, tetgen


def generated(work, keep=None):
    """The valid PLCs of corpora/generate (made under work/gen once) whose
    MANIFEST row keep(row) accepts (all when keep is None)."""
    gen = os.path.join(work, "gen")
    if not os.path.isfile(os.path.join(gen, "MANIFEST.tsv")):
        subprocess.run(["/usr/bin/python3", os.path.join(REPO, "corpora", "generate"), gen],
                       stdout=subprocess.DEVNULL, check=True)
    with open(os.path.join(gen, "MANIFEST.tsv"), newline="") as fh:
        return [os.path.join(gen, r["file"]) for r in csv.DictReader(fh, delimiter="\t")
                if r["expected"] == "valid" and (keep is None or keep(r))]


def inputs(work, surfaces, team=True):
    """Input paths: the generated valid PLCs, the examples, each surface
    (name, args of corpora/gen/surfaces.py) written to work/name, then the
    team corpora's files when team is set."""
    out = generated(work)
    ex = os.path.join(REPO, "examples")
    for f in sorted(os.listdir(ex)) if os.path.isdir(ex) else []:
        if f.endswith((".poly", ".smesh", ".off", ".stl")):
            out.append(os.path.join(ex, f))
    for name, args in surfaces:
        f = os.path.join(work, name)
        subprocess.run(["/usr/bin/python3", os.path.join(REPO, "corpora", "gen", "surfaces.py")]
                       + args + [f], stdout=subprocess.DEVNULL, check=True)
        out.append(f)
    corp = os.environ.get("CDT3_CORPORA", "")
    if team and corp and os.path.isfile(os.path.join(corp, "MANIFEST.tsv")):
        with open(os.path.join(corp, "MANIFEST.tsv"), newline="") as fh:
            for r in csv.DictReader(fh, delimiter="\t"):
                if os.path.isfile(os.path.join(corp, r["file"])):
                    out.append(os.path.join(corp, r["file"]))
    return out


def meshes(cdt3, tetgen, plc, base):
    """cdt3's and TetGen's meshes of plc under the folder base (those that
    worked), as (mesher, plc as the mesher read it, prefix, verifier args)."""
    os.makedirs(base, exist_ok=True)
    runs = []
    pre = os.path.join(base, "c")
    r = subprocess.run([cdt3, "mesh", plc, "-o", pre, "-q", "--stats", pre + ".json"],
                       capture_output=True, text=True)
    if r.returncode == 0:
        hull = '"carve.no_volume": 1' in open(pre + ".json").read()
        runs.append(("cdt3", plc, pre, ["--hull"] if hull else []))
    tdir = os.path.join(base, "t")
    os.makedirs(tdir, exist_ok=True)
    tin = os.path.join(tdir, "in" + os.path.splitext(plc)[1])
    shutil.copyfile(plc, tin)
    nd = os.path.splitext(plc)[0] + ".node"
    if plc.endswith((".poly", ".smesh")) and os.path.isfile(nd):
        shutil.copyfile(nd, os.path.join(tdir, "in.node"))
    r = subprocess.run([tetgen, "-pO0Q", os.path.basename(tin)], cwd=tdir, capture_output=True)
    if r.returncode == 0 and os.path.isfile(os.path.join(tdir, "in.1.ele")):
        runs.append(("tetgen", tin, os.path.join(tdir, "in.1"), ["--merge-angle", "0.1"]))
    return runs
