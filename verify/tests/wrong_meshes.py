#!/usr/bin/python3
"""wrong_meshes.py -- hand-made wrong meshes, each of a class the verifier once
certified, and the correct meshes they are made from, which must stay certified.

Every case is built from small cdt3 and TetGen 1.5 (-pO0) meshes of cubes and
nested cubes and names what the verifier must answer: `cert` (exit 0), the
letter of the first check that must fail (exit 1, every earlier check passing),
or `exit3` (a file inconsistency: exit 3 with a FILE:LINE: message). cdt3's
meshes are run twice, with their claims (.claims) and without them (the search
of foreign meshes): both must give the same answer.

usage: wrong_meshes.py --bin DIR [--work DIR] [--only NAME,...] [-v]
exit 0 when every case gives its answer, 1 otherwise, 77 when a tool is missing.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tgmesh as tg  # noqa: E402

CHECKS = "PVTSFDNR"


def verdict(out, rc):
    """'cert', a check letter (the first FAIL), 'exit3', or 'exitN'."""
    if rc == 0:
        return "cert"
    if rc == 3:
        return "exit3"
    if rc != 1:
        return "exit%d" % rc
    for line in out.splitlines():
        mt = re.match(r"^([A-Z]) FAIL", line)
        if mt:
            return mt.group(1)
    return "exit1"


class Runner:
    def __init__(self, bindir, work, verbose):
        self.cdt3 = os.path.join(bindir, "cdt3")
        self.verify = os.path.join(bindir, "cdt3-verify")
        self.tetgen = shutil.which("tetgen")
        self.work = work
        self.verbose = verbose
        self.fails = 0
        self.cases = 0
        self.counts = {}

    def path(self, name):
        return os.path.join(self.work, name)

    def cdt3_mesh(self, plc, prefix, *args):
        r = subprocess.run([self.cdt3, "mesh", plc, "-o", prefix, "-q"] + list(args),
                           capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError("cdt3 mesh %s: %s" % (plc, r.stderr.strip()))
        return tg.Mesh.read(prefix)

    def tetgen_mesh(self, plc, prefix, switches="-pO0Q"):
        d = os.path.dirname(plc)
        stem = os.path.splitext(os.path.basename(plc))[0]
        r = subprocess.run([self.tetgen, switches, plc], capture_output=True, text=True, cwd=d)
        if r.returncode != 0:
            raise RuntimeError("tetgen %s: %s" % (plc, r.stdout[-300:]))
        for ext in ("node", "ele", "face", "edge"):
            src = os.path.join(d, "%s.1.%s" % (stem, ext))
            if os.path.exists(src):
                shutil.move(src, "%s.%s" % (prefix, ext))
        return tg.Mesh.read(prefix)

    def run(self, plc, prefix, *args):
        r = subprocess.run([self.verify, "--plc", plc, prefix] + list(args), capture_output=True,
                           text=True)
        return verdict(r.stdout + r.stderr, r.returncode), r.stdout + r.stderr

    def expect(self, name, want, plc, mesh, *args, cls=None):
        """Writes mesh (with and, when it has claims, without them) and checks
        the verifier's answer against want."""
        variants = [("", False)]
        if mesh.claims is not None:
            variants = [("claims", True), ("search", False)]
        for tag, with_claims in variants:
            prefix = self.path(name + ("_" + tag if tag else ""))
            mesh.write(prefix, claims=with_claims)
            got, out = self.run(plc, prefix, *args)
            self.cases += 1
            label = name + (" [%s]" % tag if tag else "")
            ok = got == want
            if want == "exit3" and ok and not re.search(r"\.(node|ele|face|edge|claims):\d+: ", out):
                ok = False
            k = cls or name
            c = self.counts.setdefault(k, [0, 0])
            c[1] += 1
            if ok:
                c[0] += 1
            if not ok:
                self.fails += 1
                print("FAIL %-44s want %-5s got %-5s" % (label, want, got))
                for line in out.splitlines():
                    if "FAIL" in line or "exit" in line or ":" in line[:60]:
                        print("      " + line[:200])
            elif self.verbose:
                print("ok   %-44s %s" % (label, want))


# ------------------------------------------------------------------ the cases

def inside(m, t, lo, hi):
    c = m.centroid(t)
    return all(lo <= c[k] <= hi for k in range(3))


def case_hidden_hole(R):
    """A cube with a smaller cube inside (two regions, no hole point): the
    inner cube's tets deleted, its faces kept as .face rows."""
    plc = R.path("nested2.poly")
    tg.nested_boxes(plc, [2, 1])
    for mesher in ("cdt3", "tetgen"):
        if mesher == "tetgen" and not R.tetgen:
            continue
        m = R.cdt3_mesh(plc, R.path("nested2_" + mesher)) if mesher == "cdt3" else \
            R.tetgen_mesh(plc, R.path("nested2_" + mesher))
        R.expect("nested2_%s_ok" % mesher, "cert", plc, m, cls="base")
        w = m.copy()
        n = w.drop_tets(lambda t: inside(w, t, -1, 1))
        assert n > 0
        R.expect("hidden_hole_%s" % mesher, "T", plc, w, cls="hidden hole")
    # with an input vertex inside the emptied region
    plc = R.path("nested2p.poly")
    tg.nested_boxes(plc, [2, 1], extra_pts=[(0.25, 0.125, 0.0625)])
    m = R.cdt3_mesh(plc, R.path("nested2p"))
    R.expect("nested2p_ok", "cert", plc, m, cls="base")
    w = m.copy()
    w.drop_tets(lambda t: inside(w, t, -1, 1))
    R.expect("hidden_hole_with_vertex", "T", plc, w, cls="hidden hole")


def case_absent_cell(R):
    """A cube whose top facet holds an extra inner square (no facet hole), the
    top of a box region hanging below it: the box's tets and the square's
    subfaces deleted (the cell and the prism under it absent)."""
    plc = R.path("pocket.poly")
    pts = tg.box((-2, -2, -2), (2, 2, 2)) + tg.box((-1, -1, 1), (1, 1, 2))
    top_outer = [4, 5, 6, 7]
    sq_top = [12, 13, 14, 15]
    facets = [[list(f)] for f in tg.BOX_FACES if list(f) != top_outer]
    facets.append([top_outer, sq_top])          # the top facet with an inner polygon: a cell
    facets += [[[v + 8 for v in f]] for f in tg.BOX_FACES if list(f) != top_outer]
    tg.write_poly(plc, pts, facets, regions=[(0, 0, -1, 1), (0, 0, 1.5, 2)])
    for mesher in ("cdt3", "tetgen"):
        if mesher == "tetgen" and not R.tetgen:
            continue
        pre = R.path("pocket_" + mesher)
        m = R.cdt3_mesh(plc, pre) if mesher == "cdt3" else R.tetgen_mesh(plc, pre)
        R.expect("pocket_%s_ok" % mesher, "cert", plc, m, cls="base")
        w = m.copy()
        assert w.drop_tets(lambda t: all(abs(w.p(v)[0]) <= 1 and abs(w.p(v)[1]) <= 1 and
                                         w.p(v)[2] >= 1 for v in t)) > 0
        w.drop_faces(lambda f: all(abs(w.p(v)[2] - 2) == 0 and abs(w.p(v)[0]) <= 1
                                   and abs(w.p(v)[1]) <= 1 for v in f))
        R.expect("absent_cell_prism_%s" % mesher, "F", plc, w, cls="absent cell and prism")
    # the same PLC with a hole point in the box: the meshers leave the box and
    # the square out (both sides outside the domain), certified
    hplc = R.path("pocket_hole.poly")
    tg.write_poly(hplc, pts, facets, holes=[(0, 0, 1.5)], regions=[(0, 0, -1, 1)])
    for mesher in ("cdt3", "tetgen"):
        if mesher == "tetgen" and not R.tetgen:
            continue
        pre = R.path("pocket_hole_" + mesher)
        m = R.cdt3_mesh(hplc, pre) if mesher == "cdt3" else R.tetgen_mesh(hplc, pre)
        R.expect("pocket_hole_%s_ok" % mesher, "cert", hplc, m, cls="base")
    # the box on the -x side, its square absent, and a hole point outside the
    # cube whose ray along +x passes through the square into the box: the
    # point is in the unbounded region, so the box still holds no hole point
    xplc = R.path("pocket_x.poly")
    xpts = tg.box((-2, -2, -2), (2, 2, 2)) + tg.box((-2, -1, -1), (-1, 1, 1))
    left = [3, 0, 4, 7]
    sq = [11, 8, 12, 15]
    xf = [[list(f)] for f in tg.BOX_FACES if list(f) != left]
    xf.append([left, sq])
    xf += [[[v + 8 for v in f]] for f in tg.BOX_FACES if list(f) != left]
    tg.write_poly(xplc, xpts, xf, regions=[(1, 0, 0, 1), (-1.5, 0, 0, 2)])
    xhole = R.path("pocket_x_hole.poly")
    tg.write_poly(xhole, xpts, xf, holes=[(-3, 0.25, 0.125)], regions=[(1, 0, 0, 1), (-1.5, 0, 0, 2)])
    m = R.cdt3_mesh(xplc, R.path("pocket_x"))
    R.expect("pocket_x_ok", "cert", xplc, m, cls="base")
    w = m.copy()
    assert w.drop_tets(lambda t: all(w.p(v)[0] <= -1 and abs(w.p(v)[1]) <= 1 and abs(w.p(v)[2]) <= 1
                                     for v in t)) > 0
    w.drop_faces(lambda f: all(w.p(v)[0] == -2 and abs(w.p(v)[1]) <= 1 and abs(w.p(v)[2]) <= 1
                               for v in f))
    R.expect("absent_cell_ray_through_it", "F", xhole, w, cls="absent cell and prism")


def merge_meshes(a, b):
    """The union of two meshes (points of b appended), b's ids shifted."""
    m = a.copy()
    off = len(a.pts)
    m.pts += [list(p) for p in b.pts]
    m.pattr += [list(x) for x in b.pattr]
    if m.pmark is not None:
        m.pmark += list(b.pmark)
    m.tets += [[v + off for v in t] for t in b.tets]
    if m.tattr is not None:
        m.tattr += list(b.tattr)
    m.faces += [[v + off for v in f] for f in b.faces]
    if m.fmark is not None:
        m.fmark += list(b.fmark)
    if m.edges is not None and b.edges is not None:
        m.edges += [[v + off for v in e] for e in b.edges]
        m.emark += list(b.emark)
    m.claims = None
    return m


def case_overlap(R):
    """Four nested cube surfaces A > B > C > D; the mesh is a mesh of the shell
    between A and C plus one of the shell between B and D (B-C covered twice),
    in both row orders."""
    sizes = [4, 3, 2, 1]
    plc = R.path("nested4.poly")
    tg.nested_boxes(plc, sizes, regions=[])
    ac = R.path("shell_ac.poly")
    tg.nested_boxes(ac, [4, 2], holes=[(0, 0, 0)], regions=[])
    bd = R.path("shell_bd.poly")
    tg.nested_boxes(bd, [3, 1], holes=[(0, 0, 0)], regions=[])
    for mesher in ("cdt3", "tetgen"):
        if mesher == "tetgen" and not R.tetgen:
            continue
        if mesher == "cdt3":
            m1 = R.cdt3_mesh(ac, R.path("shell_ac_c"))
            m2 = R.cdt3_mesh(bd, R.path("shell_bd_c"))
        else:
            m1 = R.tetgen_mesh(ac, R.path("shell_ac_t"))
            m2 = R.tetgen_mesh(bd, R.path("shell_bd_t"))
        # the order the single outside point per component certified: the tets
        # on A first in the A-C mesh, those on D first in the B-D mesh (so each
        # component's first boundary face is one whose outside is uncovered);
        # then the same rows reversed. Points are matched by coordinates.
        def first(m, s):
            m.tets.sort(key=lambda t: -sum(max(abs(x) for x in m.p(v)) == s for v in t))
        first(m1, 4)
        first(m2, 1)
        w = merge_meshes(m1, m2)
        w.fmark = None  # the shells' PLCs number their facets' markers otherwise
        R.expect("overlap_%s" % mesher, "T", plc, w, cls="overlapping shells")
        rev = w.copy()
        rev.tets.reverse()
        rev.faces.reverse()
        if rev.fmark is not None:
            rev.fmark.reverse()
        R.expect("overlap_%s_reversed" % mesher, "T", plc, rev, cls="overlapping shells")


def case_hull(R):
    """Hull mode: a Steiner apex outside the convex hull coned over the two hull
    faces of one square; a .face row lying on no facet."""
    plc = R.path("cube.poly")
    tg.write_poly(plc, tg.box((0, 0, 0), (1, 1, 1)), [[list(f)] for f in tg.BOX_FACES])
    m = R.cdt3_mesh(plc, R.path("cube_hull"), "--keep-hull")
    R.expect("cube_hull_ok", "cert", plc, m, "--hull", cls="base")
    top = [f for f in m.faces if all(m.p(v)[2] == 1 for v in f)]
    assert len(top) == 2
    for h in (0.1, 1000):
        w = m.copy()
        apex = w.add_point((0.5, 0.5, 1 + h), kind=3)
        for f in top:
            # the hull face f is seen from outside as (a, b, c) counterclockwise:
            # the tet (a, c, b, apex)... orientation fixed below by trying both
            a, b, c = f
            w.tets.append([a, b, c, apex])
        fix_orientation(w)
        # the square's two triangles are now interior .face rows; the cone's
        # faces are the new hull faces
        cone = []
        for f in top:
            for i in range(3):
                e = (f[i], f[(i + 1) % 3])
                cone.append([e[0], e[1], apex])
        edges = {}
        for c in cone:
            key = tuple(sorted(c[:2]))
            edges[key] = edges.get(key, 0) + 1
        for c in cone:
            if edges[tuple(sorted(c[:2]))] == 1:
                w.faces.append(c)
                if w.fmark is not None:
                    w.fmark.append(0)
                if w.claims is not None:
                    w.claims[1].append(0)
        R.expect("hull_cone_%g" % h, "N", plc, w, "--hull", cls="hull cone")
    # an interior face listed as a subface
    w = m.copy()
    interior = interior_faces(w)
    f = interior[0]
    w.faces.append(list(f))
    if w.fmark is not None:
        w.fmark.append(1)
    if w.claims is not None:
        w.claims[1].append(1)
    R.expect("hull_offfacet_face", "F", plc, w, "--hull", cls="hull off-facet .face row")


def orient(a, b, c, d):
    from fractions import Fraction as Fr
    a, b, c, d = ([Fr(x) for x in p] for p in (a, b, c, d))
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    w = [d[k] - a[k] for k in range(3)]
    det = (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
           u[2] * (v[0] * w[1] - v[1] * w[0]))
    return (det > 0) - (det < 0)


def fix_orientation(m):
    for t in m.tets:
        if orient(*(m.p(v) for v in t)) < 0:
            t[0], t[1] = t[1], t[0]


def interior_faces(m):
    cnt = {}
    for t in m.tets:
        for i in range(4):
            f = tuple(sorted(t[:i] + t[i + 1:]))
            cnt[f] = cnt.get(f, 0) + 1
    listed = {tuple(sorted(f)) for f in m.faces}
    return [f for f, n in sorted(cnt.items()) if n == 2 and f not in listed]


def steiner_model(R):
    """A PLC whose cdt3 mesh has segment Steiner points, for runs without the
    team corpora: Schoenhardt's twisted prism (corpora/gen/classic.py), which
    no tetrahedralization meshes without them."""
    plc = R.path("steiner.poly")
    gen = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                       "corpora", "gen")
    sys.path.insert(0, gen)
    import classic  # noqa: E402
    import plc as plcmod  # noqa: E402
    plcmod.write_poly(classic.schoenhardt(30), plc)
    return plc


def case_tolerance(R):
    """One isolated input point at (1e20, 0, 0): Steiner points moved 1% of the
    model's size off their carriers must still be rejected."""
    g = os.environ.get("CDT3_CORPORA", "")
    src = os.path.join(g, "A_classic_plc", "tgi__cav2.poly")
    if not os.path.exists(src):
        src = steiner_model(R)
    m = R.cdt3_mesh(src, R.path("tol_base"))
    R.expect("tol_base_ok", "cert", src, m, cls="base")
    segs, facs = m.steiner(1), m.steiner(2)
    # the PLC with the far point appended (a .node point on no facet)
    far = R.path("tol_far.poly")
    text = open(src).read()
    far_text, npts = add_far_point(text, (1e20, 0, 0))
    with open(far, "w") as f:
        f.write(far_text)
    base = m.copy()
    # the far point is an unused mesh point with the next input id: insert it
    # after the input points (input points first)
    ins = npts  # 0-based index where it goes
    base = insert_point(base, ins, (1e20, 0, 0))
    R.expect("tol_far_ok", "cert", far, base, cls="base")
    lo = [min(p[k] for p in m.pts) for k in range(3)]
    hi = [max(p[k] for p in m.pts) for k in range(3)]
    size = max(hi[k] - lo[k] for k in range(3))
    for kind, ids, want in ((1, segs, "S"), (2, facs, "F")):
        if not ids:
            continue
        w = base.copy()
        v = ids[len(ids) // 2]
        v = v + (1 if v - base.base >= ins else 0)
        p = w.p(v)
        d = 0.01 * size
        # off the carrier: along a coordinate axis the segment / facet is not parallel to
        for k in range(3):
            q = list(p)
            q[k] += d
            w2 = w.copy()
            w2.pts[v - w2.base] = q
            got, _ = R.run(far, _write_tmp(R, w2, "tol_probe"))
            if got != "cert":
                break
        R.expect("tol_far_%s_off" % ("segment" if kind == 1 else "facet"), want, far, w2,
                 cls="tolerance from a far point")


_tmpn = [0]


def _write_tmp(R, m, name):
    _tmpn[0] += 1
    pre = R.path("%s_%d" % (name, _tmpn[0]))
    m.write(pre, claims=False)
    return pre


def add_far_point(text, xyz):
    """A .poly text with one more point (at the end of its point list)."""
    lines = text.splitlines()
    out, i, npts = [], 0, None
    while i < len(lines):
        s = lines[i].split("#", 1)[0].split()
        if not s:
            out.append(lines[i])
            i += 1
            continue
        npts = int(s[0])
        rest = s[1:]
        out.append(" ".join([str(npts + 1)] + rest))
        i += 1
        k = 0
        first = None
        while k < npts:
            t = lines[i].split("#", 1)[0].split()
            out.append(lines[i])
            i += 1
            if t:
                if first is None:
                    first = int(t[0])
                k += 1
        out.append("%d %s" % (npts + first, " ".join(tg.fmt(x) for x in xyz)))
        out += lines[i:]
        break
    return "\n".join(out) + "\n", npts


def insert_point(m, idx, xyz):
    """Inserts a point at 0-based position idx, shifting later ids."""
    w = m.copy()
    b = w.base

    def sh(v):
        return v + 1 if v - b >= idx else v
    w.pts.insert(idx, list(xyz))
    na = len(w.pattr[0]) if w.pattr else 0
    w.pattr.insert(idx, ["0"] * na)
    if w.pmark is not None:
        w.pmark.insert(idx, "0")
    w.tets = [[sh(v) for v in t] for t in w.tets]
    w.faces = [[sh(v) for v in f] for f in w.faces]
    if w.edges is not None:
        w.edges = [[sh(v) for v in e] for e in w.edges]
    if w.claims is not None:
        pts = {}
        for v, c in w.claims[0].items():
            c = list(c)
            if c[0] == 1:
                c[1], c[2] = sh(c[1]), sh(c[2])
            pts[sh(v)] = c
        w.claims = (pts, w.claims[1])
    return w


def case_file_lies(R):
    """.edge rows that are not subsegments, .face markers changed, rows beyond
    a header's count, a negative attribute count, +-0 twins."""
    plc = R.path("cube.poly")
    tg.write_poly(plc, tg.box((0, 0, 0), (1, 1, 1)), [[list(f)] for f in tg.BOX_FACES])
    m = R.cdt3_mesh(plc, R.path("cube_c"))
    R.expect("cube_ok", "cert", plc, m, cls="base")
    # a bogus .edge row: a mesh edge on no segment (a face diagonal)
    w = m.copy()
    segs = {tuple(sorted(e)) for e in w.edges}
    diag = None
    for f in w.faces:
        for i in range(3):
            e = tuple(sorted((f[i], f[(i + 1) % 3])))
            if e not in segs:
                diag = e
    w.edges.append(list(diag))
    w.emark.append(1)
    R.expect("edge_bogus_row", "S", plc, w, cls="lying .edge rows")
    w = m.copy()
    n = len(w.pts)
    w.edges = [[(a - 1 + 1) % n + 1, (b - 1 + 1) % n + 1] for a, b in w.edges]
    R.expect("edge_rows_shifted", "S", plc, w, cls="lying .edge rows")
    w = m.copy()
    w.fmark = [99] * len(w.fmark)
    R.expect("face_markers_99", "F", plc, w, cls="lying .face markers")
    # an extra, inverted tet after the header's count
    pre = R.path("extra_row")
    m.write(pre, claims=False)
    t = m.tets[0]
    with open(pre + ".ele", "a") as f:
        f.write("%d %d %d %d %d\n" % (len(m.tets) + 1, t[1], t[0], t[2], t[3]))
    expect_file(R, "ele_row_beyond_count", plc, pre)
    pre = R.path("neg_attr")
    m.write(pre, claims=False)
    lines = open(pre + ".ele").read().splitlines()
    lines[0] = "%d 4 -1" % len(m.tets)
    open(pre + ".ele", "w").write("\n".join(lines) + "\n")
    expect_file(R, "ele_negative_attributes", plc, pre)
    # +-0: the origin's twin (-0, 0, 0) replaces it in half of its tets
    w = m.copy()
    o = [i + w.base for i, p in enumerate(w.pts) if p == [0, 0, 0]][0]
    twin = w.add_point((tg.neg_zero_twin(0.0), 0.0, 0.0), kind=1)
    for t in w.tets:
        for k in range(4):
            if t[k] == o:
                t[k] = twin
    for f in w.faces:
        for k in range(3):
            if f[k] == o:
                f[k] = twin
    for e in w.edges:
        for k in range(2):
            if e[k] == o:
                e[k] = twin
    w.claims = None
    R.expect("signed_zero_twin", "V", plc, w, cls="+-0 twins")


def expect_file(R, name, plc, pre):
    got, out = R.run(plc, pre)
    R.cases += 1
    ok = got == "exit3" and re.search(r"\.(node|ele|face|edge|claims):\d+: ", out)
    c = R.counts.setdefault("file rows and headers", [0, 0])
    c[1] += 1
    if ok:
        c[0] += 1
        if R.verbose:
            print("ok   %-44s exit3" % name)
    else:
        R.fails += 1
        print("FAIL %-44s want exit3 got %s" % (name, got))
        print("      " + out.strip().splitlines()[-1][:200] if out.strip() else "")


def case_two_vertex_facet(R):
    """A facet that is a single 2-vertex polygon (TetGen's way to give a free
    segment): cdt3's correct mesh must be certified."""
    plc = R.path("freeseg.poly")
    pts = tg.box((0, 0, 0), (2, 2, 2)) + [(0.5, 0.75, 0.625), (0.5, 0.75, 1.375),
                                         (1.5, 0.25, 0.625), (1.5, 1.75, 0.625),
                                         (0.25, 1.5, 1.625), (1.75, 1.5, 1.625)]
    f = [[list(x)] for x in tg.BOX_FACES] + [[[8, 9]], [[10, 11]], [[12, 13]]]
    tg.write_poly(plc, pts, f)
    m = R.cdt3_mesh(plc, R.path("freeseg"))
    R.expect("two_vertex_polygon_facet", "cert", plc, m, cls="2-vertex polygon facet")


CASES = [("hidden_hole", case_hidden_hole), ("absent_cell", case_absent_cell),
         ("overlap", case_overlap), ("hull", case_hull), ("tolerance", case_tolerance),
         ("file_lies", case_file_lies), ("two_vertex_facet", case_two_vertex_facet)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work")
    ap.add_argument("--only")
    ap.add_argument("-v", action="store_true")
    a = ap.parse_args()
    for tool in ("cdt3", "cdt3-verify"):
        if not os.access(os.path.join(a.bin, tool), os.X_OK):
            print("SKIP: %s not built" % tool)
            return 77
    work = a.work or tempfile.mkdtemp(prefix="cdt3-wrong.")
    os.makedirs(work, exist_ok=True)
    R = Runner(a.bin, work, a.v)
    if not R.tetgen:
        print("note: tetgen not installed: TetGen variants left out")
    only = set(a.only.split(",")) if a.only else None
    for name, fn in CASES:
        if only and name not in only:
            continue
        try:
            fn(R)
        except RuntimeError as e:
            R.fails += 1
            print("FAIL %s: %s" % (name, e))
    for k, (ok, n) in sorted(R.counts.items()):
        print("  %-34s %d/%d" % (k, ok, n))
    print("wrong_meshes: %d runs, %d wrong answers" % (R.cases, R.fails))
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if R.fails else 0


if __name__ == "__main__":
    sys.exit(main())
