#!/usr/bin/python3
"""corpora/gen/surfaces.py KIND OUT.off [N...] -- triangle surfaces as exporters write them.

  bumpy K OUT.off        the scale bench's bumpy sphere (gen/large.py): K
                         subdivisions of an icosahedron, 20 * 4^K triangles
  uv NU NV OUT.off       a UV sphere of NU meridians and NV parallels whose pole
                         is repeated once per meridian, as trimesh and Blender
                         write it: 2 NU pole triangles collapse when duplicate
                         points are merged
  cube_dup OUT.off       the unit cube with vertex 6 repeated as vertex 8; two
                         faces use the copy
  fold V F G OUT.off     Schoenhardt's twisted prism (30 degrees) with vertex V
                         moved to G times the diagonal off the plane of its
                         face F (0..7, not one of V's): two side triangles fold
                         onto each other with a gap of that size, as a vertex
                         snapped onto a neighbour's plane leaves them

Coordinates with 17 significant digits (they read back bit-identically).
Deterministic; stdlib only (/usr/bin/python3).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from large import bumpy_sphere, write_off  # noqa: E402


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


def twisted_prism():
    """The bottom triangle at z = 0 (angles 0, 240, 120 degrees), the top at
    z = 1 turned by 30 degrees, each side quad split along its reflex
    diagonal."""
    pts = [(math.cos(math.radians(a)), math.sin(math.radians(a)), float(z))
           for a, z in ((0, 0), (240, 0), (120, 0), (30, 1), (150, 1), (270, 1))]
    tris = [(0, 1, 2), (3, 4, 5), (0, 2, 4), (0, 4, 3), (2, 1, 5), (2, 5, 4), (1, 0, 3), (1, 3, 5)]
    return pts, tris


def fold(v, f, g):
    pts, tris = twisted_prism()
    if not 0 <= v < len(pts) or not 0 <= f < len(tris) or v in tris[f]:
        raise ValueError("fold: V must be a vertex and F a face that is not one of V's")
    a, b, c = (pts[i] for i in tris[f])
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    ln = math.sqrt(sum(x * x for x in n))
    n = [x / ln for x in n]
    lo = [min(p[k] for p in pts) for k in range(3)]
    hi = [max(p[k] for p in pts) for k in range(3)]
    d = math.sqrt(sum((hi[k] - lo[k]) ** 2 for k in range(3)))
    h = sum((pts[v][k] - a[k]) * n[k] for k in range(3))
    pts[v] = tuple(pts[v][k] - (h - g * d) * n[k] for k in range(3))
    return pts, tris


def main(argv):
    if len(argv) < 2 or argv[0] in ("-h", "--help"):
        sys.stdout.write(__doc__)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    kind, args = argv[0], argv[1:]
    try:
        if kind == "bumpy" and len(args) == 2:
            pts, tris = bumpy_sphere(int(args[0]))
        elif kind == "uv" and len(args) == 3:
            pts, tris = uv_sphere(int(args[0]), int(args[1]))
        elif kind == "cube_dup" and len(args) == 1:
            pts, tris = CUBE_DUP
        elif kind == "fold" and len(args) == 4:
            pts, tris = fold(int(args[0]), int(args[1]), float(args[2]))
        else:
            raise ValueError("unknown kind or wrong arguments")
    except ValueError as e:
        sys.stderr.write("surfaces.py: %s\n" % e)
        return 2
    write_off(args[-1], pts, tris)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
