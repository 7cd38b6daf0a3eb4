"""structural.py -- scripts/fuzz --structural: broken and nearly broken surfaces.

usage: scripts/fuzz --structural [--budget N | --time T] [--seed S] [--out DIR]
                    [--bases LIST] [--max-faces N] [--timeout SEC] [--bin DIR]
                    [--oracle EXE] [--min-probes N] [--min-cases N] [--no-minimize]
                    [--fail-on-bad]

Each case takes a triangle surface from the corpora (--bases, as for the
perturbation fuzzer; a base is used when `cdt3 convert` gives an OFF file of
triangles only), applies one to three random structural mutations and runs
cdt3 mesh on it, then cdt3-verify on what it wrote, and the oracle (cgal-selfx:
CGAL's self-intersection test, exact, after merging points with identical
coordinates and dropping the triangles that then collapse). When cdt3-verify
has --plc-only, its check P decides each case too, a second oracle compared
with both (counted, its disagreements listed; cases are classed by the first). The mutations:

  dup_vertex     a vertex repeated (a copy at the same coordinates) and used by
                 some of its faces
  collapse       one edge's end moved onto the other (exactly): its triangles
                 collapse
  sliver         a point put near the middle of an edge, off it by 1e-15..1e-3
                 of the edge, and both triangles split there
  push           a vertex moved through (or up to) the plane of a nearby face
                 it is not on, by -1e-3..1e-3 of the diagonal (log-uniform size)
  dup_face       a triangle repeated; flip_face: repeated with the other
                 orientation
  tjunction      one triangle split at the midpoint of an edge, its neighbour
                 across that edge not (a vertex on the open edge)
  overlap        a second copy of the surface, moved by 0.05..0.5 of the
                 diagonal (overlapping closed parts), or far away (disjoint), or
                 shrunk inside (a nested shell)
  rigid          a random rotation and translation of every point (rounded to
                 doubles)

Classes: agree-invalid (oracle: intersection, or points that span no volume,
decided exactly; cdt3: exit 3), agree-valid
(oracle: none; cdt3: a mesh cdt3-verify certifies), and the disagreements
accepted-invalid (oracle: intersection; cdt3: exit 0), rejected-valid (oracle:
none; cdt3: exit 3), not-rejected (oracle: intersection; cdt3: exit 1 or 4),
failed-valid (oracle: none; cdt3: exit 1 or 4), plus the bad classes crash,
timeout and invalid (exit 0, verification failed), and oracle-error. Every
disagreement and bad case is saved under OUT/cases/ID-CLASS/ (in.off, the
commands, the outputs) and minimized by delta debugging over its triangles
(the class kept) to min.off. OUT/summary.json holds every case, the counts and
the minimized disagreements; the summary is printed. Same seed, same cases.

  --budget N      cases (default 200)       --time T     run for T seconds instead
  --seed S        seed (default 1)          --out DIR    (default fuzz-structural-out/)
  --bases LIST    (default generated,examples,fetched,shared)
  --max-faces N   bases with at most N triangles (default 1500)
  --timeout SEC   per cdt3 / verifier / oracle run (default 60)
  --bin DIR       cdt3 and cdt3-verify (default $CDT3_BIN or build/bin)
  --oracle EXE    cgal-selfx (default: BIN/cgal-selfx, else build/bin/cgal-selfx)
  --min-probes N  runs allowed per minimization (default 150)
  --min-cases N   minimize the first N cases of each class (default 5); later
                  ones are saved as they are
  --no-minimize   save disagreements without minimizing them
  --fail-on-bad   exit 1 when a case disagrees or is bad

Exit codes: 0 done, 1 a disagreement or bad case with --fail-on-bad, 2 usage
error (or no oracle), 77 no usable base.
"""
import hashlib
import json
import math
import os
import random
import shutil
import subprocess
import sys
import time

import bases
import meshers

DISAGREE = ("accepted-invalid", "rejected-valid", "not-rejected", "failed-valid")
BAD = ("crash", "timeout", "invalid", "oracle-error", "unverified")
MUTATIONS = ("dup_vertex", "collapse", "sliver", "push", "dup_face", "flip_face", "tjunction",
             "overlap", "rigid")
# how often each is drawn: the trivially invalid repeated faces less often
WEIGHTS = (2, 2, 2, 4, 0.5, 0.5, 1, 1, 2)


def usage(msg):
    sys.stderr.write("fuzz --structural: %s (see scripts/fuzz --structural --help)\n" % msg)
    sys.exit(2)


# ------------------------------------------------------------------ OFF files

def read_off(path):
    """(points, triangles) of an OFF file, or None when a face is not a triangle."""
    tok = []
    with open(path) as fh:
        for line in fh:
            tok += line.split("#", 1)[0].split()
    k = 1 if tok and tok[0] == "OFF" else 0
    nv, nf = int(tok[k]), int(tok[k + 1])
    k += 3
    pts = []
    for _ in range(nv):
        pts.append([float(tok[k]), float(tok[k + 1]), float(tok[k + 2])])
        k += 3
    tris = []
    for _ in range(nf):
        n = int(tok[k])
        if n != 3:
            return None
        tris.append([int(tok[k + 1]), int(tok[k + 2]), int(tok[k + 3])])
        k += 4
    return pts, tris


def write_off(path, pts, tris):
    with open(path, "w") as fh:
        fh.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
        for p in pts:
            fh.write("%r %r %r\n" % (p[0], p[1], p[2]))
        for t in tris:
            fh.write("3 %d %d %d\n" % tuple(t))


def surface_bases(o, repo, out, cdt3):
    """[(name, points, triangles)] of the usable triangle surfaces."""
    files, notes = bases.candidates(o["bases"], repo, out)
    conv = os.path.join(out, "bases", "off")
    os.makedirs(conv, exist_ok=True)
    got, seen = [], set()
    for f in files:
        tag = hashlib.sha1(os.path.abspath(f).encode()).hexdigest()[:8]
        off = os.path.join(conv, "%s-%s.off" % (os.path.splitext(os.path.basename(f))[0], tag))
        if not os.path.isfile(off):
            r = subprocess.run([cdt3, "convert", f, off], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            if r.returncode != 0:
                continue
        try:
            s = read_off(off)
        except (OSError, ValueError, IndexError):
            s = None
        if not s or len(s[1]) < 4 or len(s[1]) > o["max_faces"]:
            continue
        key = hashlib.sha1(repr(s).encode()).hexdigest()
        if key in seen:
            continue
        seen.add(key)
        got.append((os.path.basename(f), s[0], s[1]))
    return got, notes


# ------------------------------------------------------------------ mutations

def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def diag(pts):
    lo = [min(p[d] for p in pts) for d in range(3)]
    hi = [max(p[d] for p in pts) for d in range(3)]
    return math.sqrt(sum((hi[d] - lo[d]) ** 2 for d in range(3))) or 1.0, lo, hi


def edges_of(tris):
    """{(a, b) with a < b: [faces]}."""
    e = {}
    for f, t in enumerate(tris):
        for i in range(3):
            a, b = t[i], t[(i + 1) % 3]
            e.setdefault((min(a, b), max(a, b)), []).append(f)
    return e


def log_size(rng, lo=1e-15, hi=1e-3):
    return 10 ** rng.uniform(math.log10(lo), math.log10(hi))


def m_dup_vertex(rng, pts, tris):
    v = rng.choice(rng.choice(tris))
    pts.append(list(pts[v]))
    c = len(pts) - 1
    users = [f for f, t in enumerate(tris) if v in t]
    for f in users:
        if rng.random() < 0.5:
            tris[f] = [c if x == v else x for x in tris[f]]
    return "vertex %d repeated as %d, used by %d of its %d faces" % (
        v, c, sum(c in tris[f] for f in users), len(users))


def m_collapse(rng, pts, tris):
    t = rng.choice(tris)
    i = rng.randrange(3)
    a, b = t[i], t[(i + 1) % 3]
    pts[b] = list(pts[a])
    return "point %d moved onto point %d" % (b, a)


def split_edge(tris, e, m, faces):
    """Splits the faces in `faces` that hold edge e = (a, b) at the new point m."""
    a, b = e
    for f in faces:
        t = tris[f]
        i = t.index(a)
        j = t.index(b)
        c = [x for x in t if x != a and x != b][0]
        if (i + 1) % 3 == j:  # a -> b in this face's order
            tris[f] = [a, m, c]
            tris.append([m, b, c])
        else:
            tris[f] = [b, m, c]
            tris.append([m, a, c])


def m_sliver(rng, pts, tris):
    emap = edges_of(tris)
    e = rng.choice(sorted(emap))
    a, b = pts[e[0]], pts[e[1]]
    t = rng.uniform(0.3, 0.7)
    mid = [a[d] + t * (b[d] - a[d]) for d in range(3)]
    # off the edge, across one of its faces' planes
    f = tris[emap[e][0]]
    n = cross(sub(pts[f[1]], pts[f[0]]), sub(pts[f[2]], pts[f[0]]))
    ln = math.sqrt(dot(n, n)) or 1.0
    el = math.sqrt(dot(sub(b, a), sub(b, a)))
    s = log_size(rng) * el * rng.choice((-1, 1))
    mid = [mid[d] + s * n[d] / ln for d in range(3)]
    pts.append(mid)
    split_edge(tris, e, len(pts) - 1, list(emap[e]))
    return "edge %d-%d split at %.2f, %.3g of its length off it" % (e[0], e[1], t, s / el if el else 0)


def m_push(rng, pts, tris):
    """A vertex moved to the plane of a face near it (not one of its own),
    then beyond (or short of) it by up to 1e-3 of the diagonal."""
    d, _, _ = diag(pts)
    v = rng.choice(rng.choice(tris))
    ring = set()
    for t in tris:
        if v in t:
            ring.update(t)
    near = [f for f, t in enumerate(tris) if v not in t and any(x in ring for x in t)]
    if not near:
        return None
    f = tris[rng.choice(near)]
    p0 = pts[f[0]]
    n = cross(sub(pts[f[1]], p0), sub(pts[f[2]], p0))
    ln = math.sqrt(dot(n, n))
    if ln == 0:
        return None
    n = [x / ln for x in n]
    h = dot(sub(pts[v], p0), n)
    s = log_size(rng) * d * rng.choice((-1, 1))
    pts[v] = [pts[v][k] - (h - s) * n[k] for k in range(3)]
    return "vertex %d moved to %.3g of the diagonal off the plane of face %s" % (v, s / d, f)


def m_dup_face(rng, pts, tris):
    f = rng.randrange(len(tris))
    tris.append(list(tris[f]))
    return "face %d repeated" % f


def m_flip_face(rng, pts, tris):
    f = rng.randrange(len(tris))
    tris.append(list(reversed(tris[f])))
    return "face %d repeated, flipped" % f


def m_tjunction(rng, pts, tris):
    emap = edges_of(tris)
    cand = sorted(e for e, fs in emap.items() if len(fs) >= 2)
    if not cand:
        return None
    e = rng.choice(cand)
    a, b = pts[e[0]], pts[e[1]]
    pts.append([(a[d] + b[d]) / 2 for d in range(3)])
    split_edge(tris, e, len(pts) - 1, [emap[e][0]])
    return "face %d split at the midpoint of edge %d-%d, its neighbour not" % (emap[e][0], e[0], e[1])


def m_overlap(rng, pts, tris):
    d, lo, hi = diag(pts)
    kind = rng.choice(("overlap", "overlap", "disjoint", "nested"))
    c = [(lo[k] + hi[k]) / 2 for k in range(3)]
    if kind == "overlap":
        u = [rng.gauss(0, 1) for _ in range(3)]
        lu = math.sqrt(dot(u, u)) or 1.0
        s = rng.uniform(0.05, 0.5) * d
        new = [[p[k] + s * u[k] / lu for k in range(3)] for p in pts]
    elif kind == "disjoint":
        new = [[p[0] + 2 * d, p[1], p[2]] for p in pts]
    else:
        f = rng.uniform(0.05, 0.5)
        new = [[c[k] + f * (p[k] - c[k]) for k in range(3)] for p in pts]
    n = len(pts)
    pts += new
    tris += [[x + n for x in t] for t in list(tris)]
    return "a second copy of the surface: %s" % kind


def m_rigid(rng, pts, tris):
    w, x, y, z = (rng.gauss(0, 1) for _ in range(4))
    q = math.sqrt(w * w + x * x + y * y + z * z) or 1.0
    w, x, y, z = w / q, x / q, y / q, z / q
    R = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    d, _, _ = diag(pts)
    t = [rng.uniform(-d, d) for _ in range(3)]
    for i, p in enumerate(pts):
        pts[i] = [R[k][0] * p[0] + R[k][1] * p[1] + R[k][2] * p[2] + t[k] for k in range(3)]
    return "rotated and moved"


MUTATE = {"dup_vertex": m_dup_vertex, "collapse": m_collapse, "sliver": m_sliver, "push": m_push,
          "dup_face": m_dup_face, "flip_face": m_flip_face, "tjunction": m_tjunction,
          "overlap": m_overlap, "rigid": m_rigid}


def draw_case(seed, i, base_list):
    rng = random.Random("structural:%d:%d" % (seed, i))
    name, pts0, tris0 = base_list[rng.randrange(len(base_list))]
    pts = [list(p) for p in pts0]
    tris = [list(t) for t in tris0]
    done = []
    for _ in range(rng.choice((1, 1, 2, 3))):
        m = rng.choices(MUTATIONS, WEIGHTS)[0]
        if m == "overlap" and len(tris) > 800:
            m = "push"
        what = MUTATE[m](rng, pts, tris)
        if what:
            done.append("%s: %s" % (m, what))
    return {"id": i, "base": name, "mutations": done}, pts, tris


# ------------------------------------------------------------------ runs

def run_oracle(oracle, off, timeout):
    rc, out, secs = meshers.run_limited([oracle, off], os.path.dirname(off), timeout)
    return rc, out.strip(), secs


def classify(orc, res):
    """The class of a case from the oracle's exit code and cdt3's result."""
    if orc not in (0, 1):
        return "oracle-error"
    cls = res["cls"]
    if "Sanitizer" in res.get("output", ""):
        return "crash"
    if cls in ("crash", "timeout", "invalid", "unverified"):
        return cls
    if orc == 1:
        if cls == "ok":
            return "accepted-invalid"
        return "agree-invalid" if res["rc"] == 3 else "not-rejected"
    if cls == "ok":
        return "agree-valid"
    return "rejected-valid" if res["rc"] == 3 else "failed-valid"


def no_volume(off):
    """Whether the points of the OFF file off (as written by write_off) admit
    no tetrahedralization: fewer than four distinct points, or all of them on
    one line or plane (exact rationals). Then refusing the input (exit 3) is
    the right answer whatever the oracle says of the triangles."""
    from fractions import Fraction
    with open(off) as fh:
        fh.readline()
        n = int(fh.readline().split()[0])
        pts = sorted({tuple(float(x) for x in fh.readline().split()[:3]) for _ in range(n)})
    if len(pts) < 4:
        return True
    q = [tuple(Fraction(x) for x in p) for p in pts]
    a = q[0]
    d = [tuple(p[i] - a[i] for i in range(3)) for p in q[1:]]

    def cross(u, v):
        return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    n1 = next((cross(d[0], v) for v in d[1:] if any(cross(d[0], v))), None)
    if n1 is None:
        return True  # collinear
    return all(n1[0] * v[0] + n1[1] * v[1] + n1[2] * v[2] == 0 for v in d)


def run_one(o, off, work):
    """(class, oracle line, cdt3 result) of the OFF file off; res["p"] holds
    the second oracle's verdict ("valid", "invalid", or "error ...") when
    cdt3-verify has --plc-only. Points that admit no tetrahedralization make
    cdt3's refusal (exit 3) an agreement (agree-invalid) even when the oracle
    finds no intersection among the triangles."""
    cdt3 = meshers.Mesher("cdt3", "cdt3", os.path.join(o["bin"], "cdt3"))
    orc, oline, _ = run_oracle(o["oracle"], off, o["timeout"])
    res = meshers.run_case(cdt3, off, work, o["verifier"], o["timeout"])
    if o.get("plc_only"):
        prc, pout, _ = meshers.run_limited([o["verifier"], "--plc", off, "--plc-only"], os.path.dirname(off),
                                           o["timeout"])
        res["p"] = {0: "valid", 3: "invalid"}.get(prc, "error %s: %s" % (prc, meshers.tail(pout, 1)))
    cls = classify(orc, res)
    if cls == "rejected-valid" and no_volume(off):
        cls = "agree-invalid"
    return cls, oline, res


def p_verdicts(case, orc_invalid, res):
    """The second oracle (cdt3-verify's check P) against the first and against
    cdt3: None when it did not run."""
    p = res.get("p")
    if p is None:
        return None
    if p.startswith("error"):
        return {"p": p, "vs_oracle": "p-error", "vs_cdt3": "p-error"}
    p_inv = p == "invalid"
    cdt3_inv = res["rc"] == 3
    return {"p": p, "vs_oracle": "agree" if p_inv == orc_invalid else "disagree",
            "vs_cdt3": "agree" if p_inv == cdt3_inv else "disagree"}


def ddmin_faces(pts, tris, keeps, budget):
    """Delta debugging over the triangles: a smallest subset (at granularity
    1) for which keeps(pts, subset) holds, within budget calls."""
    cur, n, calls = list(tris), 2, 0
    while len(cur) >= 2 and calls < budget:
        chunk = max(1, len(cur) // n)
        removed = False
        for s in range(0, len(cur), chunk):
            if calls >= budget:
                break
            cand = cur[:s] + cur[s + chunk:]
            if not cand:
                continue
            calls += 1
            if keeps(pts, cand):
                cur, n, removed = cand, max(n - 1, 2), True
                break
        if not removed:
            if chunk == 1:
                break
            n = min(len(cur), 2 * n)
    return cur, calls


def compact(pts, tris):
    used = sorted({x for t in tris for x in t})
    at = {v: i for i, v in enumerate(used)}
    return [pts[v] for v in used], [[at[x] for x in t] for t in tris]


def save_and_minimize(o, case, pts, tris, res, oline, work, minimize=True):
    d = os.path.join(o["out"], "cases", "%05d-%s" % (case["id"], case["class"]))
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    write_off(os.path.join(d, "in.off"), pts, tris)
    if os.path.isdir(work):
        shutil.copytree(work, os.path.join(d, "run"))
    info = dict(case, cdt3=res, oracle=oline)
    if minimize and o["minimize"] and case["class"] not in ("timeout", "oracle-error"):
        probe = os.path.join(d, "probe")
        want = case["class"]

        def keeps(p, t):
            shutil.rmtree(probe, ignore_errors=True)
            os.makedirs(probe)
            cp, ct = compact(p, t)
            f = os.path.join(probe, "cand.off")
            write_off(f, cp, ct)
            return run_one(o, f, os.path.join(probe, "run"))[0] == want

        small, calls = ddmin_faces(pts, tris, keeps, o["min_probes"])
        cp, ct = compact(pts, small)
        write_off(os.path.join(d, "min.off"), cp, ct)
        shutil.rmtree(probe, ignore_errors=True)
        cls, oline2, res2 = run_one(o, os.path.join(d, "min.off"), os.path.join(d, "min-run"))
        info["minimized"] = {"faces": len(ct), "from_faces": len(tris), "calls": calls,
                             "confirmed": cls == want, "oracle": oline2, "cdt3": res2["output"]}
    with open(os.path.join(d, "case.json"), "w") as fh:
        json.dump(info, fh, indent=1, sort_keys=True)
    if "minimized" in info:
        case["minimized"] = info["minimized"]
    with open(os.path.join(d, "commands.sh"), "w") as fh:
        fh.write("# case %d (%s): run from this folder\n" % (case["id"], case["class"]))
        fh.write("%s in.off\n" % o["oracle"])
        fh.write("%s mesh in.off -o out --stats out.json\n" % os.path.join(o["bin"], "cdt3"))
        # a kept convex hull (its stats say so) is verified in --hull mode, as run_case does
        fh.write("hull=$(grep -Eq '\"carve.no_volume\": *1|\"facets_in\": *0[^0-9.]' out.json && echo --hull)\n")
        fh.write("%s --plc in.off out --stats out.json $hull\n" % o["verifier"])
    return os.path.relpath(d, o["out"])


# ------------------------------------------------------------------ main

def parse(argv, repo):
    o = {"budget": 200, "time": None, "seed": 1, "out": "fuzz-structural-out",
         "bases": "generated,examples,fetched,shared", "max_faces": 1500, "timeout": 60.0,
         "bin": os.environ.get("CDT3_BIN") or os.path.join(repo, "build", "bin"), "oracle": None,
         "min_probes": 150, "min_cases": 5, "minimize": True, "fail_on_bad": False}
    i = 0
    flags = {"--no-minimize": ("minimize", False), "--fail-on-bad": ("fail_on_bad", True)}
    conv = {"--budget": ("budget", int), "--time": ("time", float), "--seed": ("seed", int),
            "--out": ("out", str), "--bases": ("bases", str), "--max-faces": ("max_faces", int),
            "--timeout": ("timeout", float), "--bin": ("bin", os.path.abspath),
            "--oracle": ("oracle", os.path.abspath), "--min-probes": ("min_probes", int),
            "--min-cases": ("min_cases", int)}
    while i < len(argv):
        a = argv[i]
        if a in ("-h", "--help"):
            print(__doc__.strip())
            sys.exit(0)
        if a in flags:
            o[flags[a][0]] = flags[a][1]
            i += 1
            continue
        if a not in conv:
            usage("unknown argument '%s'" % a)
        if i + 1 >= len(argv):
            usage("%s needs a value" % a)
        try:
            o[conv[a][0]] = conv[a][1](argv[i + 1])
        except ValueError:
            usage("bad value for %s" % a)
        i += 2
    if o["oracle"] is None:
        for d in (o["bin"], os.path.join(repo, "build", "bin")):
            if os.access(os.path.join(d, "cgal-selfx"), os.X_OK):
                o["oracle"] = os.path.join(d, "cgal-selfx")
                break
    if not o["oracle"] or not os.access(o["oracle"], os.X_OK):
        usage("no oracle cgal-selfx (build with libcgal-dev, or --oracle EXE)")
    o["verifier"] = os.path.join(o["bin"], "cdt3-verify")
    if not os.access(os.path.join(o["bin"], "cdt3"), os.X_OK) or not os.access(o["verifier"], os.X_OK):
        usage("no cdt3 and cdt3-verify in %s" % o["bin"])
    try:  # the verifier's own PLC check, a second oracle independent of both
        h = subprocess.run([o["verifier"], "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30)
        o["plc_only"] = b"--plc-only" in h.stdout
    except (OSError, subprocess.SubprocessError):
        o["plc_only"] = False
    o["out"] = os.path.abspath(o["out"])
    return o


def main(argv, repo):
    o = parse(argv, repo)
    # a sanitizer build: every report ends the run with a signal (a crash),
    # a leak with LeakSanitizer's own exit code (undocumented: a crash too)
    os.environ.setdefault("ASAN_OPTIONS", "abort_on_error=1:detect_leaks=1")
    os.environ.setdefault("UBSAN_OPTIONS", "halt_on_error=1:abort_on_error=1:print_stacktrace=1")
    os.makedirs(o["out"], exist_ok=True)
    base_list, notes = surface_bases(o, repo, o["out"], os.path.join(o["bin"], "cdt3"))
    for n in notes:
        print("fuzz --structural: bases: " + n)
    if not base_list:
        print("fuzz --structural: no triangle surface among the bases")
        return 77
    print("fuzz --structural: %d triangle surfaces, oracle %s, seed %d" % (len(base_list), o["oracle"], o["seed"]))
    t0 = time.monotonic()
    counts, cases, i, seen = {}, [], 0, {}
    pcounts = {"vs_oracle": {}, "vs_cdt3": {}}
    work_root = os.path.join(o["out"], "work")
    log = os.path.join(o["out"], "cases.jsonl")
    if os.path.exists(log):
        os.remove(log)
    while (time.monotonic() - t0 < o["time"]) if o["time"] is not None else (i < o["budget"]):
        case, pts, tris = draw_case(o["seed"], i, base_list)
        work = os.path.join(work_root, "%05d" % i)
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        off = os.path.join(work, "in.off")
        write_off(off, pts, tris)
        cls, oline, res = run_one(o, off, os.path.join(work, "cdt3"))
        case.update({"class": cls, "oracle": oline, "cdt3_rc": res["rc"], "cdt3": res["output"][-300:],
                     "seconds": res["seconds"], "faces": len(tris)})
        pv = p_verdicts(case, oline.startswith("intersect"), res)
        if pv:
            case["check_p"] = pv
            for k in ("vs_oracle", "vs_cdt3"):
                pcounts[k][pv[k]] = pcounts[k].get(pv[k], 0) + 1
        counts[cls] = counts.get(cls, 0) + 1
        if cls in DISAGREE or cls in BAD:
            seen[cls] = seen.get(cls, 0) + 1
            case["saved"] = save_and_minimize(o, case, pts, tris, res, oline, work,
                                              seen[cls] <= o["min_cases"])
        shutil.rmtree(work, ignore_errors=True)
        print("fuzz --structural: case %d: %s [%s]: %s" % (i, case["base"], "; ".join(case["mutations"]) or "-", cls),
              flush=True)
        cases.append(case)
        with open(log, "a") as fh:
            fh.write(json.dumps(case, sort_keys=True) + "\n")
        i += 1
    shutil.rmtree(work_root, ignore_errors=True)
    bad = sum(counts.get(c, 0) for c in DISAGREE + BAD)
    agree = counts.get("agree-valid", 0) + counts.get("agree-invalid", 0)
    compared = agree + sum(counts.get(c, 0) for c in DISAGREE)
    doc = {"config": {k: v for k, v in o.items()}, "bases": len(base_list), "cases": len(cases),
           "counts": counts, "agreement": (agree / compared) if compared else None,
           "seconds": round(time.monotonic() - t0, 1),
           "disagreements": [c for c in cases if c["class"] in DISAGREE + BAD],
           "all_cases": [{k: c[k] for k in ("id", "base", "mutations", "class")} for c in cases],
           "check_p": pcounts if o.get("plc_only") else None,
           "check_p_disagreements": [{k: c[k] for k in ("id", "base", "mutations", "class", "oracle", "cdt3",
                                                        "check_p")}
                                     for c in cases if c.get("check_p") and "agree" != c["check_p"]["vs_oracle"]]}
    with open(os.path.join(o["out"], "summary.json.tmp"), "w") as fh:
        json.dump(doc, fh, indent=1, sort_keys=True)
    os.replace(os.path.join(o["out"], "summary.json.tmp"), os.path.join(o["out"], "summary.json"))
    print("fuzz --structural: %d cases in %.0f s: %s" % (len(cases), doc["seconds"],
          ", ".join("%s %d" % (k, counts[k]) for k in sorted(counts))))
    if compared:
        print("fuzz --structural: agreement with the oracle %d of %d (%.2f%%); %d disagreeing or bad"
              % (agree, compared, 100.0 * agree / compared, bad))
    if o.get("plc_only"):
        print("fuzz --structural: cdt3-verify's check P against the oracle: %s; against cdt3: %s"
              % (pcounts["vs_oracle"], pcounts["vs_cdt3"]))
    return 1 if (o["fail_on_bad"] and bad) else 0
