"""tgmesh -- TetGen mesh files (.node .ele .face .edge) and cdt3's .claims, read
and written for the verifier's tests and scripts (Python 3, standard library only).

A Mesh holds rows as lists, ids as written in the files (base 0 or 1, `base`).
Coordinates are kept as the strings read (bit-exact round trips) and as floats.
`write(prefix)` writes the files back consistently: counts from the lists, row
indices renumbered from `base`; `.claims` only when `claims` is not None, and
then the `.node` header comment says so (cdt3's convention, docs/formats.md).
"""
import os
import random
import struct


def _rows(path):
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                yield line


def fmt(x):
    """%.17g: bit-exact text of a double."""
    return "%.17g" % x


class Mesh:
    def __init__(self):
        self.base = 1
        self.pts = []        # [x, y, z] floats
        self.pattr = []      # per point: list of attribute strings
        self.pmark = None    # per point marker strings, or None
        self.kinds_comment = False
        self.tets = []       # [a, b, c, d] file ids
        self.tattr = None    # per tet: attribute string, or None
        self.faces = []      # [a, b, c]
        self.fmark = None    # per face marker ints, or None
        self.edges = None    # [[a, b], ...] or None (no .edge file)
        self.emark = None
        self.claims = None   # (points: {id: [kind, c1, c2]}, faces: [facet per .face row])
        self.claims_merged = []  # (facet, lowest facet of its merged facet), 1-based

    # ---------------------------------------------------------- reading
    @classmethod
    def read(cls, prefix):
        m = cls()
        with open(prefix + ".node") as f:
            head = f.readline()
        m.kinds_comment = head.startswith("# cdt3 mesh points")
        rows = list(_rows(prefix + ".node"))
        n, _, na, nm = (int(x) for x in (rows[0] + ["0", "0", "0"])[:4])
        m.base = int(rows[1][0]) if n else 1
        m.pmark = [] if nm else None
        for r in rows[1:1 + n]:
            m.pts.append([float(x) for x in r[1:4]])
            m.pattr.append(r[4:4 + na])
            if nm:
                m.pmark.append(r[4 + na])
        rows = list(_rows(prefix + ".ele"))
        nt, nn, ta = (int(x) for x in (rows[0] + ["4", "0"])[:3])
        m.tattr = [] if ta else None
        for r in rows[1:1 + nt]:
            m.tets.append([int(x) for x in r[1:5]])
            if ta:
                m.tattr.append(r[1 + nn])
        if os.path.exists(prefix + ".face"):
            rows = list(_rows(prefix + ".face"))
            nf, fm = (int(x) for x in (rows[0] + ["0"])[:2])
            m.fmark = [] if fm else None
            for r in rows[1:1 + nf]:
                m.faces.append([int(x) for x in r[1:4]])
                if fm:
                    m.fmark.append(int(r[4]))
        if os.path.exists(prefix + ".edge"):
            rows = list(_rows(prefix + ".edge"))
            ne, em = (int(x) for x in (rows[0] + ["0"])[:2])
            m.edges, m.emark = [], ([] if em else None)
            for r in rows[1:1 + ne]:
                m.edges.append([int(x) for x in r[1:3]])
                if em:
                    m.emark.append(int(r[3]))
        if head.startswith("# cdt3 mesh points with claims") and os.path.exists(prefix + ".claims"):
            rows = list(_rows(prefix + ".claims"))
            ns, nf = int(rows[0][0]), int(rows[0][1])
            pts = {}
            for r in rows[1:1 + ns]:
                pts[int(r[0])] = [int(r[1]), int(r[2]), int(r[3])]
            faces = [int(r[1]) for r in rows[1 + ns:1 + ns + nf]]
            rest = rows[1 + ns + nf:]
            m.claims_merged = [(int(r[0]), int(r[1])) for r in rest[1:1 + int(rest[0][0])]] if rest else []
            m.claims = (pts, faces)
        return m

    # ---------------------------------------------------------- writing
    def write(self, prefix, claims=True):
        b = self.base
        with_claims = claims and self.claims is not None
        na = len(self.pattr[0]) if self.pattr else 0
        with open(prefix + ".node", "w") as f:
            if self.kinds_comment:
                f.write("# cdt3 mesh points%s; attribute: point kind\n" %
                        (" with claims" if with_claims else ""))
            f.write("%d 3 %d %d\n" % (len(self.pts), na, 1 if self.pmark is not None else 0))
            for i, p in enumerate(self.pts):
                row = [str(i + b)] + [fmt(x) for x in p] + list(self.pattr[i])
                if self.pmark is not None:
                    row.append(self.pmark[i])
                f.write(" ".join(row) + "\n")
        with open(prefix + ".ele", "w") as f:
            f.write("%d 4 %d\n" % (len(self.tets), 1 if self.tattr is not None else 0))
            for i, t in enumerate(self.tets):
                row = [str(i + b)] + [str(v) for v in t]
                if self.tattr is not None:
                    row.append(self.tattr[i])
                f.write(" ".join(row) + "\n")
        with open(prefix + ".face", "w") as f:
            f.write("%d %d\n" % (len(self.faces), 1 if self.fmark is not None else 0))
            for i, t in enumerate(self.faces):
                row = [str(i + b)] + [str(v) for v in t]
                if self.fmark is not None:
                    row.append(str(self.fmark[i]))
                f.write(" ".join(row) + "\n")
        if self.edges is not None:
            with open(prefix + ".edge", "w") as f:
                f.write("%d %d\n" % (len(self.edges), 1 if self.emark is not None else 0))
                for i, e in enumerate(self.edges):
                    row = [str(i + b)] + [str(v) for v in e]
                    if self.emark is not None:
                        row.append(str(self.emark[i]))
                    f.write(" ".join(row) + "\n")
        elif os.path.exists(prefix + ".edge"):
            os.remove(prefix + ".edge")
        if with_claims:
            pts, faces = self.claims
            with open(prefix + ".claims", "w") as f:
                f.write("# cdt3 claims\n%d %d\n" % (len(pts), len(faces)))
                for v in sorted(pts):
                    f.write("%d %d %d %d\n" % (v, pts[v][0], pts[v][1], pts[v][2]))
                for i, g in enumerate(faces):
                    f.write("%d %d\n" % (i + b, g))
                f.write("%d\n" % len(self.claims_merged))
                for x, y in self.claims_merged:
                    f.write("%d %d\n" % (x, y))
        elif os.path.exists(prefix + ".claims"):
            os.remove(prefix + ".claims")

    # ---------------------------------------------------------- edits
    def copy(self):
        import copy
        return copy.deepcopy(self)

    def p(self, v):
        return self.pts[v - self.base]

    def steiner(self, kind=None):
        """File ids of the points cdt3 marks as Steiner points (of one kind)."""
        out = []
        for i, a in enumerate(self.pattr):
            if self.kinds_comment and a and int(float(a[0])) != 0:
                if kind is None or int(float(a[0])) == kind:
                    out.append(i + self.base)
        return out

    def add_point(self, xyz, kind=3):
        self.pts.append(list(xyz))
        na = len(self.pattr[0]) if self.pattr else 0
        self.pattr.append([str(kind)] + ["0"] * (na - 1) if na else [])
        if self.pmark is not None:
            self.pmark.append("0")
        v = len(self.pts) - 1 + self.base
        if self.claims is not None and kind:
            self.claims[0][v] = [kind, 0, 0]
        return v

    def drop_tets(self, pred):
        """Removes the tets for which pred(tet) holds; returns how many."""
        keep = [i for i, t in enumerate(self.tets) if not pred(t)]
        n = len(self.tets) - len(keep)
        self.tets = [self.tets[i] for i in keep]
        if self.tattr is not None:
            self.tattr = [self.tattr[i] for i in keep]
        return n

    def drop_faces(self, pred):
        keep = [i for i, f in enumerate(self.faces) if not pred(f)]
        n = len(self.faces) - len(keep)
        self.faces = [self.faces[i] for i in keep]
        if self.fmark is not None:
            self.fmark = [self.fmark[i] for i in keep]
        if self.claims is not None:
            self.claims = (self.claims[0], [self.claims[1][i] for i in keep])
        return n

    def centroid(self, t):
        ps = [self.p(v) for v in t]
        return [sum(q[k] for q in ps) / len(ps) for k in range(3)]

    def shuffle(self, seed):
        """The same mesh with its .ele and .face rows (and each row's vertex
        order, by even permutations) in a random order."""
        rng = random.Random(seed)
        m = self.copy()
        idx = list(range(len(m.tets)))
        rng.shuffle(idx)
        m.tets = [m.tets[i] for i in idx]
        if m.tattr is not None:
            m.tattr = [m.tattr[i] for i in idx]
        even = [(0, 1, 2, 3), (1, 2, 0, 3), (2, 0, 1, 3), (1, 0, 3, 2), (0, 2, 3, 1),
                (0, 3, 1, 2), (2, 1, 3, 0), (3, 1, 0, 2), (1, 3, 2, 0), (3, 0, 2, 1),
                (2, 3, 0, 1), (3, 2, 1, 0)]
        m.tets = [[t[k] for k in rng.choice(even)] for t in m.tets]
        idx = list(range(len(m.faces)))
        rng.shuffle(idx)
        m.faces = [m.faces[i] for i in idx]
        rot = [(0, 1, 2), (1, 2, 0), (2, 0, 1)]
        m.faces = [[f[k] for k in rng.choice(rot)] for f in m.faces]
        if m.fmark is not None:
            m.fmark = [m.fmark[i] for i in idx]
        if m.claims is not None:
            m.claims = (m.claims[0], [m.claims[1][i] for i in idx])
        return m


def neg_zero_twin(x):
    """The float that differs from x only in the sign of zero (x must be 0)."""
    return struct.unpack("<d", struct.pack("<Q", struct.unpack("<Q", struct.pack("<d", x))[0] ^ (1 << 63)))[0]


# ---------------------------------------------------------- PLCs
BOX_FACES = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def box(lo, hi):
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    return [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
            (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]


def write_poly(path, pts, facets, holes=(), regions=(), markers=None):
    """facets: lists of polygons (lists of 0-based ids); regions: (x, y, z, attr)."""
    with open(path, "w") as f:
        f.write("%d 3 0 0\n" % len(pts))
        for i, p in enumerate(pts):
            f.write("%d %s\n" % (i + 1, " ".join(fmt(x) for x in p)))
        f.write("%d 1\n" % len(facets))
        for k, polys in enumerate(facets):
            f.write("%d 0 %d\n" % (len(polys), markers[k] if markers else k + 1))
            for poly in polys:
                f.write("%d %s\n" % (len(poly), " ".join(str(v + 1) for v in poly)))
        f.write("%d\n" % len(holes))
        for i, h in enumerate(holes):
            f.write("%d %s\n" % (i + 1, " ".join(fmt(x) for x in h)))
        f.write("%d\n" % len(regions))
        for i, r in enumerate(regions):
            f.write("%d %s %s\n" % (i + 1, " ".join(fmt(x) for x in r[:3]), fmt(r[3])))


def nested_boxes(path, sizes, holes=(), regions=None, extra_pts=()):
    """Cube surfaces [-s, s]^3 for each s in sizes (outermost first)."""
    pts, facets = [], []
    for s in sizes:
        o = len(pts)
        pts += box((-s, -s, -s), (s, s, s))
        facets += [[[v + o for v in fc]] for fc in BOX_FACES]
    pts += list(extra_pts)
    if regions is None:
        regions = []
        for i, s in enumerate(sizes):
            inner = sizes[i + 1] if i + 1 < len(sizes) else 0
            x = (s + inner) / 2
            regions.append((x, 0, 0, i + 1) if inner else (0, 0, 0, i + 1))
    write_poly(path, pts, facets, holes, regions)
    return pts
