#!/usr/bin/python3
"""corpora/gen/surfaces.py KIND OUT.off [N...] -- triangle surfaces as exporters write them.

  bumpy K OUT.off        a closed bumpy sphere: K subdivisions of an icosahedron
                         (20 * 4^K triangles; K = 7 gives 327,680), radius
                         1 + 0.25 sin 7t sin 6p + 0.1 sin(23t + 11p)
  uv NU NV OUT.off       a UV sphere of NU meridians and NV parallels whose pole
                         is repeated once per meridian, as trimesh and Blender
                         write it: 2 NU pole triangles collapse when duplicate
                         points are merged
  cube_dup OUT.off       the unit cube with vertex 6 repeated as vertex 8; two
                         faces use the copy

Coordinates with 17 significant digits (they read back bit-identically).
Deterministic; stdlib only (/usr/bin/python3).
"""
import math
import sys


def write_off(path, pts, tris):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
        for p in pts:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        for t in tris:
            f.write("3 %d %d %d\n" % tuple(t))


def icosphere(k):
    """Unit sphere: k subdivisions of the icosahedron, outward orientation."""
    g = (1 + 5 ** 0.5) / 2
    v = [(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g),
         (0, -1, -g), (0, 1, -g), (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(k):
        mid = {}

        def m(a, b):
            key = (a, b) if a < b else (b, a)
            if key not in mid:
                p = [(v[a][i] + v[b][i]) / 2 for i in range(3)]
                n = math.sqrt(sum(x * x for x in p))
                v.append(tuple(x / n for x in p))
                mid[key] = len(v) - 1
            return mid[key]

        nf = []
        for a, b, c in f:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return v, f


def bumpy(k):
    v, f = icosphere(k)
    out = []
    for x, y, z in v:
        t = math.acos(max(-1.0, min(1.0, z)))
        p = math.atan2(y, x)
        r = 1 + 0.25 * math.sin(7 * t) * math.sin(6 * p) + 0.1 * math.sin(23 * t + 11 * p)
        out.append((r * x, r * y, r * z))
    return out, f


def uv_sphere(nu, nv):
    """Rows 0..nv of nu points each (rows 0 and nv: the poles, repeated)."""
    pts = []
    for j in range(nv + 1):
        t = math.pi * j / nv
        for i in range(nu):
            p = 2 * math.pi * i / nu
            if j == 0:
                pts.append((0.0, 0.0, 1.0))
            elif j == nv:
                pts.append((0.0, 0.0, -1.0))
            else:
                pts.append((math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t)))
    tris = []
    for j in range(nv):
        for i in range(nu):
            a, b = j * nu + i, j * nu + (i + 1) % nu
            c, d = a + nu, b + nu
            tris += [(a, c, d), (a, d, b)]
    return pts, tris


CUBE_DUP = (
    [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1),
     (1, 1, 1)],
    [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 8), (1, 8, 5),
     (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)])


def main(argv):
    if len(argv) < 2 or argv[0] in ("-h", "--help"):
        sys.stdout.write(__doc__)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    kind, args = argv[0], argv[1:]
    try:
        if kind == "bumpy" and len(args) == 2:
            pts, tris = bumpy(int(args[0]))
        elif kind == "uv" and len(args) == 3:
            pts, tris = uv_sphere(int(args[0]), int(args[1]))
        elif kind == "cube_dup" and len(args) == 1:
            pts, tris = CUBE_DUP
        else:
            raise ValueError("unknown kind or wrong arguments")
    except ValueError as e:
        sys.stderr.write("surfaces.py: %s\n" % e)
        return 2
    write_off(args[-1], pts, tris)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
