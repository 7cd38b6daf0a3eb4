#!/usr/bin/python3
"""adversarial.py -- random local edits of valid meshes that keep the files
consistent, each required to be rejected by the check meant for it.

Bases: cdt3's and TetGen 1.5 (-pO0) meshes of the valid generated PLCs
(corpora/generate) and of a few hand-made ones (nested cubes, a cube with a
pocket); every base must be certified first. Edits (each drawn at random from
the bases it applies to, seeded):

  flip       a boundary edge ab (no segment) of two subfaces abc, abd of one
             facet whose tets share the face abx, the quad convex from x and
             abx strictly Delaunay: the 2-2 flip to cdx (tets and .face rows
             rewritten; the facet is tiled again, cdx is strictly not
             Delaunay): D (S when cd runs along a segment beside its Steiner
             point a or b: the search path then walks cd); F or D when a, b,
             c, d are not coplanar (the new subfaces leave the facet's surface)
  off        a Steiner point moved off its carrier by 1e-6 of the model's
             size (along the axis that leaves its segment or facet most):
             S for a segment point, F for a facet point
  swap       two consecutive Steiner points of one segment trade places: T
             (their tets turn over) or S (the chain is out of order)
  drop       every tet of one region (tets joined across non-subfaces) taken
             out, its subfaces kept where a tet still holds them: T (a region
             the PLC encloses, no hole), or S / F when its outer facets and
             their segments leave the mesh with it
  dup        one tet listed twice: T
  splice     the mesh of a cube around the model added to the model's own
             mesh, against the PLC of both (the cube's mesh covers the model
             again): T

usage: adversarial.py --bin DIR [--budget N] [--seed S] [--work DIR] [-v]
exit 0 when every mutant is rejected by its check, 1 otherwise, 77 when a tool
is missing. Prints the count per edit.
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import meshset as ms  # noqa: E402
import tgmesh as tg  # noqa: E402


def first_fail(verify, plc, prefix, extra):
    r = subprocess.run([verify, "--plc", plc, prefix] + extra, capture_output=True, text=True)
    if r.returncode == 0:
        return "cert", ""
    for line in r.stdout.splitlines():
        m = re.match(r"^([A-Z]) FAIL (.*)", line)
        if m:
            return m.group(1), m.group(2)[:160]
    return "exit%d" % r.returncode, (r.stdout + r.stderr).strip()[-160:]


def faces_of(t):
    return [tuple(sorted(t[:i] + t[i + 1:])) for i in range(4)]


def orient(m, a, b, c, d):
    from fractions import Fraction as Fr
    a, b, c, d = ([Fr(x) for x in m.p(v)] for v in (a, b, c, d))
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    w = [d[k] - a[k] for k in range(3)]
    det = (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
           u[2] * (v[0] * w[1] - v[1] * w[0]))
    return (det > 0) - (det < 0)


def insphere(m, t, e):
    """+1 when e is strictly inside the circumsphere of positive tet t, -1 outside, 0 on it."""
    from fractions import Fraction as Fr
    pe = [Fr(x) for x in m.p(e)]
    rows = []
    for v in t:
        q = [Fr(x) - pe[k] for k, x in enumerate(m.p(v))]
        rows.append(q + [q[0] * q[0] + q[1] * q[1] + q[2] * q[2]])

    def det(mat):
        if len(mat) == 1:
            return mat[0][0]
        return sum((-1) ** j * mat[0][j] * det([r[:j] + r[j + 1:] for r in mat[1:]])
                   for j in range(len(mat)))
    d = det(rows)
    # for a positive tet the lifted determinant is negative when e is inside
    return (d < 0) - (d > 0)


def positive(m, t):
    return t if orient(m, *t) > 0 else [t[1], t[0], t[2], t[3]]


# ------------------------------------------------------------------ edits

def e_flip(m, rng, segs):
    """2-2 flip of a boundary edge between two subfaces of one facet (no
    segment edge: segs holds the .edge rows and the PLC's polygon edges)."""
    ftet = {}
    for i, t in enumerate(m.tets):
        for f in faces_of(t):
            ftet.setdefault(f, []).append(i)
    face_row = {tuple(sorted(f)): i for i, f in enumerate(m.faces)}
    cands = []
    for f, ts in ftet.items():
        if len(ts) != 1 or f not in face_row:
            continue
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            if (min(a, b), max(a, b)) in segs:
                continue
            c = [v for v in f if v not in (a, b)][0]
            cands.append((a, b, c, ts[0], f))
    rng.shuffle(cands)
    for a, b, c, t1, f1 in cands[:400]:
        T1 = m.tets[t1]
        x = [v for v in T1 if v not in f1][0]
        # the other boundary subface at ab on the tet across face abx
        abx = tuple(sorted((a, b, x)))
        others = [t for t in ftet.get(abx, []) if t != t1]
        if len(others) != 1:
            continue
        T2 = m.tets[others[0]]
        d = [v for v in T2 if v not in (a, b, x)][0]
        f2 = tuple(sorted((a, b, d)))
        if f2 not in face_row or len(ftet.get(f2, [])) != 1:
            continue
        r1, r2 = face_row[f1], face_row[f2]
        if m.fmark is not None and m.fmark[r1] != m.fmark[r2]:
            continue
        if m.claims is not None and m.claims[1][r1] != m.claims[1][r2]:
            continue
        # a convex quad a c b d seen from x: the flip is a valid 2-2 flip
        if orient(m, a, b, x, c) * orient(m, a, b, x, d) >= 0 or \
                orient(m, c, d, x, a) * orient(m, c, d, x, b) >= 0:
            continue
        n1, n2 = positive(m, [c, d, a, x]), positive(m, [c, d, b, x])
        # only where face abx was strictly Delaunay: then cdx is strictly not
        # (a cospherical quad flips to another CDT, which is no mutant)
        if insphere(m, positive(m, [a, b, c, x]), d) >= 0:
            continue
        w = m.copy()
        w.tets[t1], w.tets[others[0]] = n1, n2
        w.faces[r1], w.faces[r2] = [c, d, a], [c, d, b]
        # D; or S when the new diagonal cd runs along a segment beside one of
        # its Steiner points (a or b): the walk of a foreign mesh takes cd.
        # When a, b, c, d are not coplanar (a facet whose vertices are not),
        # the new subfaces also leave the surface F measures the facet by
        # (one triangulation of it), unless merging within the tolerance took
        # both tilings: F, else D (or S as above).
        if orient(m, a, b, c, d) != 0:
            return w, "flip %d-%d to %d-%d (not coplanar)" % (a, b, c, d), {"D", "F", "S"}
        return w, "flip %d-%d to %d-%d" % (a, b, c, d), {"D", "S"}
    return None


def carriers(m):
    """{Steiner point: (kind, carrier)} from the claims (cdt3 meshes)."""
    return m.claims[0] if m.claims is not None else {}


def e_off(m, rng):
    cl = carriers(m)
    pts = [v for v, c in cl.items() if c[0] in (1, 2)]
    if not pts:
        return None
    v = rng.choice(pts)
    lo = [min(p[k] for p in m.pts) for k in range(3)]
    hi = [max(p[k] for p in m.pts) for k in range(3)]
    size = max(hi[k] - lo[k] for k in range(3))
    w = m.copy()
    kind = cl[v][0]
    best = None
    for k in range(3):  # the axis that moves it farthest from its carrier
        for s in (1, -1):
            q = list(m.p(v))
            q[k] += s * 1e-6 * size
            score = axis_off(m, v, kind, cl[v], k)
            if best is None or score > best[0]:
                best = (score, q)
    w.pts[v - w.base] = best[1]
    return w, "point %d off its %s by 1e-6" % (v, "segment" if kind == 1 else "facet"), \
        {"S"} if kind == 1 else {"F"}


def axis_off(m, v, kind, car, k):
    """How much a move along axis k leaves the carrier (crude, to pick an axis)."""
    if kind == 1:
        a, b = m.p(car[1]), m.p(car[2])
        d = [b[i] - a[i] for i in range(3)]
        n = sum(x * x for x in d) ** 0.5 or 1
        return 1 - abs(d[k]) / n
    # facet point: the normal of a subface at it
    for f in m.faces:
        if v in f:
            p0, p1, p2 = (m.p(x) for x in f)
            u = [p1[i] - p0[i] for i in range(3)]
            w = [p2[i] - p0[i] for i in range(3)]
            n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
            s = sum(x * x for x in n) ** 0.5 or 1
            return abs(n[k]) / s
    return 0


def e_swap(m, rng):
    cl = carriers(m)
    byseg = {}
    for v, c in cl.items():
        if c[0] == 1:
            byseg.setdefault((c[1], c[2]), []).append(v)
    segs = [s for s, vs in byseg.items() if len(vs) >= 2]
    if not segs:
        return None
    s = rng.choice(sorted(segs))
    a = m.p(s[0])
    vs = sorted(byseg[s], key=lambda v: sum((m.p(v)[k] - a[k]) ** 2 for k in range(3)))
    i = rng.randrange(len(vs) - 1)
    x, y = vs[i], vs[i + 1]
    w = m.copy()
    w.pts[x - w.base], w.pts[y - w.base] = list(m.p(y)), list(m.p(x))
    return w, "points %d and %d of one segment swapped" % (x, y), {"T", "S"}


def cells(m):
    """Tets joined across faces that are not .face rows: lists of tet indices."""
    listed = {tuple(sorted(f)) for f in m.faces}
    ftet = {}
    for i, t in enumerate(m.tets):
        for f in faces_of(t):
            ftet.setdefault(f, []).append(i)
    par = list(range(len(m.tets)))

    def find(x):
        while par[x] != x:
            par[x] = par[par[x]]
            x = par[x]
        return x
    for f, ts in ftet.items():
        if len(ts) == 2 and f not in listed:
            par[find(ts[0])] = find(ts[1])
    out = {}
    for i in range(len(m.tets)):
        out.setdefault(find(i), []).append(i)
    return list(out.values())


def e_drop(m, rng, plc_holes):
    cs = cells(m)
    if len(cs) < 2 or plc_holes:
        return None  # one region: the mesh would be empty; holes: the region may be one
    c = set(rng.choice(cs))
    w = m.copy()
    keep = [i for i in range(len(m.tets)) if i not in c]
    w.tets = [m.tets[i] for i in keep]
    if w.tattr is not None:
        w.tattr = [m.tattr[i] for i in keep]
    # subfaces of the dropped region that no kept tet holds anymore leave too
    held = {f for t in w.tets for f in faces_of(t)}
    w.drop_faces(lambda f: tuple(sorted(f)) not in held)
    # T: a region the PLC encloses is left out; S or F when the region's
    # outer facets go with it (their segments are no mesh edges any more)
    return w, "region of %d tets dropped" % len(c), {"T", "S", "F"}


def e_dup(m, rng):
    w = m.copy()
    i = rng.randrange(len(m.tets))
    w.tets.append(list(m.tets[i]))
    if w.tattr is not None:
        w.tattr.append(m.tattr[i])
    return w, "tet %d listed twice" % (i + 1), {"T"}


MUTS = [("flip", None), ("off", e_off), ("swap", e_swap), ("dup", e_dup)]


def seg_keys(plc, m):
    """Mesh edges that are on segments: the .edge rows, and the PLC's polygon
    edges between input points (file ids; input points come first)."""
    keys = {(min(e), max(e)) for e in (m.edges or [])}
    try:
        _, facets = read_poly(plc)
    except (OSError, ValueError, IndexError):
        return keys
    for polys in facets:
        for q in polys:
            for i in range(len(q) if len(q) > 2 else len(q) - 1):
                a, b = q[i] + m.base, q[(i + 1) % len(q)] + m.base
                keys.add((min(a, b), max(a, b)))
    return keys


def splice(R, plc, m, mesher, rng):
    """The model's mesh plus a mesh of a cube around it, against both PLCs."""
    lo = [min(p[k] for p in m.pts) for k in range(3)]
    hi = [max(p[k] for p in m.pts) for k in range(3)]
    pad = [0.5 * (hi[k] - lo[k]) + 1e-3 for k in range(3)]
    cube = tg.box([lo[k] - pad[k] for k in range(3)], [hi[k] + pad[k] for k in range(3)])
    cplc = os.path.join(R.work, "splice_cube_%d.poly" % R.n)
    tg.write_poly(cplc, cube, [[list(f)] for f in tg.BOX_FACES])
    cm = R.mesh("cdt3", cplc, os.path.join(R.work, "splice_cube_%d" % R.n))
    if cm is None:
        return None
    # the union PLC: the model's points and facets (from cdt3 convert) and the cube's
    both = os.path.join(R.work, "splice_%d.poly" % R.n)
    conv = os.path.join(R.work, "splice_model_%d.poly" % R.n)
    if subprocess.run([R.cdt3, "convert", plc, conv], capture_output=True).returncode:
        return None
    pts, facets = read_poly(conv)
    off = len(pts)
    tg.write_poly(both, pts + cube, facets + [[[v + off for v in f]] for f in tg.BOX_FACES],
                  markers=[1] * (len(facets) + 6))
    w = m.copy()
    w.claims = None
    off2 = len(w.pts)
    w.pts += [list(p) for p in cm.pts]
    na = len(w.pattr[0]) if w.pattr else 0
    w.pattr += [(list(x) + ["0"] * na)[:na] for x in cm.pattr]
    if w.pmark is not None:
        w.pmark += ["0"] * len(cm.pts)
    w.tets += [[v + off2 for v in t] for t in cm.tets]
    if w.tattr is not None:
        w.tattr += ["0"] * len(cm.tets)
    w.faces += [[v + off2 for v in f] for f in cm.faces]
    w.fmark = None
    w.edges = None
    return both, w


def n_holes(path):
    """The number of volume holes of a .poly file (its section after the facets)."""
    rows = [l.split("#", 1)[0].split() for l in open(path)]
    rows = [r for r in rows if r]
    n = int(rows[0][0])
    i = 1 + n
    nf = int(rows[i][0])
    i += 1
    for _ in range(nf):
        npoly, nh = int(rows[i][0]), int(rows[i][1]) if len(rows[i]) > 1 else 0
        i += 1 + npoly + nh
    return int(rows[i][0]) if i < len(rows) else 0


def read_poly(path):
    rows = [l.split("#", 1)[0].split() for l in open(path)]
    rows = [r for r in rows if r]
    n = int(rows[0][0])
    base = int(rows[1][0]) if n else 1
    pts = [[float(x) for x in r[1:4]] for r in rows[1:1 + n]]
    i = 1 + n
    nf = int(rows[i][0])
    i += 1
    facets = []
    for _ in range(nf):
        npoly, nh = int(rows[i][0]), int(rows[i][1]) if len(rows[i]) > 1 else 0
        i += 1
        polys = []
        for _ in range(npoly):
            polys.append([int(x) - base for x in rows[i][1:1 + int(rows[i][0])]])
            i += 1
        i += nh
        facets.append(polys)
    return pts, facets


class Runner:
    def __init__(self, a, work):
        self.cdt3 = os.path.join(a.bin, "cdt3")
        self.verify = os.path.join(a.bin, "cdt3-verify")
        self.tetgen = shutil.which("tetgen")
        self.work = work
        self.n = 0

    def mesh(self, mesher, plc, pre):
        if mesher == "cdt3":
            r = subprocess.run([self.cdt3, "mesh", plc, "-o", pre, "-q"], capture_output=True)
            return tg.Mesh.read(pre) if r.returncode == 0 else None
        d = os.path.dirname(pre)
        tin = pre + "_in.poly"
        shutil.copyfile(plc, tin)
        r = subprocess.run([self.tetgen, "-pO0Q", os.path.basename(tin)], cwd=d, capture_output=True)
        if r.returncode or not os.path.exists(pre + "_in.1.ele"):
            return None
        for ext in ("node", "ele", "face", "edge"):
            if os.path.exists("%s_in.1.%s" % (pre, ext)):
                shutil.move("%s_in.1.%s" % (pre, ext), "%s.%s" % (pre, ext))
        return tg.Mesh.read(pre)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--budget", type=int, default=240)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work")
    ap.add_argument("-v", action="store_true")
    a = ap.parse_args()
    if not all(os.access(os.path.join(a.bin, t), os.X_OK) for t in ("cdt3", "cdt3-verify")):
        print("SKIP: cdt3 or cdt3-verify not built")
        return 77
    work = a.work or tempfile.mkdtemp(prefix="cdt3-adv.")
    os.makedirs(work, exist_ok=True)
    R = Runner(a, work)
    rng = random.Random(a.seed)
    plcs = ms.generated(work, lambda r: int(r.get("facets") or 0) <= 400)
    nested = os.path.join(work, "nested3.poly")
    tg.nested_boxes(nested, [3, 2, 1])
    plcs.append(nested)
    bases = []
    for k, plc in enumerate(plcs):
        for mesher in ("cdt3", "tetgen"):
            if mesher == "tetgen" and not R.tetgen:
                continue
            pre = os.path.join(work, "b%03d_%s" % (k, mesher))
            m = R.mesh(mesher, plc, pre)
            if m is None:
                continue
            extra = ["--merge-angle", "0.1"] if mesher == "tetgen" else []
            got, why = first_fail(R.verify, plc, pre, extra)
            if got != "cert":  # kept hulls and the like: not a base here
                if a.v:
                    print("base %s %s not certified (%s %s): left out" % (mesher, plc, got, why))
                continue
            bases.append((plc, mesher, m, extra, n_holes(plc) > 0))
    print("adversarial: %d bases" % len(bases))
    counts, fails = {}, 0
    kinds = [k for k, _ in MUTS] + ["drop", "splice"]
    for i in range(a.budget):
        kind = kinds[i % len(kinds)]
        plc, mesher, m, extra, holes = bases[rng.randrange(len(bases))]
        R.n = i
        vplc = plc
        if kind == "drop":
            res = e_drop(m, rng, holes)
        elif kind == "splice":
            sp = splice(R, plc, m, mesher, rng)
            res = None if sp is None else (sp[1], "spliced with a cube's mesh", {"T"})
            if sp:
                vplc = sp[0]
        elif kind == "flip":
            res = e_flip(m, rng, seg_keys(plc, m))
        else:
            res = dict(MUTS)[kind](m, rng)
        if res is None:
            continue
        w, what, want = res
        pre = os.path.join(work, "mut%04d" % i)
        w.write(pre)
        for how in (["claims"] if w.claims is not None else []) + ["search"]:
            opts = extra + (["--ignore-claims"] if how == "search" and w.claims is not None else [])
            got, why = first_fail(R.verify, vplc, pre, opts)
            c = counts.setdefault(kind, [0, 0])
            c[1] += 1
            if got in want:
                c[0] += 1
                if a.v:
                    print("ok   %-6s %-7s %-24s %s [%s]: %s" % (kind, mesher, os.path.basename(plc), what,
                                                             how, got))
            else:
                fails += 1
                print("FAIL %-6s %-7s %s %s [%s]: want %s, got %s (%s)" % (
                    kind, mesher, os.path.basename(plc), what, how, "|".join(sorted(want)), got, why))
        if not a.v:
            os.path.exists(pre + ".node") and [os.remove(pre + "." + e) for e in
                                               ("node", "ele", "face", "edge", "claims")
                                               if os.path.exists(pre + "." + e)]
    for k in kinds:
        ok, n = counts.get(k, [0, 0])
        print("  %-7s %d/%d rejected by the check meant for them" % (k, ok, n))
    total = sum(n for _, n in counts.values())
    print("adversarial: %d mutants, %d not rejected as meant" % (total, fails))
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if fails or total == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
