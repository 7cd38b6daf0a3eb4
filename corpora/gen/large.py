"""large.py -- large generated surfaces for the scale bench: the bumpy-sphere series.

bumpy_sphere(k): an icosahedron subdivided k times (each triangle into four at its
edge midpoints, every new vertex pushed back onto the unit sphere), then every
vertex moved along its direction to the radius

    r(theta, phi) = 1 + 0.25 sin(7 theta) sin(6 phi) + 0.1 sin(23 theta + 11 phi)

with theta = acos(z) (polar angle) and phi = atan2(y, x) (azimuth) of the unit
vector. 10 * 4^k + 2 vertices, 20 * 4^k triangles (k = 7: 327,680). The radius
stays within [0.65, 1.35], so the surface is a closed, star-shaped 2-manifold
without self-intersection; it is smooth but nowhere flat, so no two triangles are
coplanar and facet merging never applies.

Deterministic: vertex order is the subdivision order, coordinates come from IEEE
double arithmetic and libm's sin/cos/acos/atan2, written with 17 significant
digits. Stdlib only.
"""

import math

# The twelve vertices and twenty faces of the icosahedron (outward orientation).
_G = (1.0 + math.sqrt(5.0)) / 2.0
_ICO_V = [(-1, _G, 0), (1, _G, 0), (-1, -_G, 0), (1, -_G, 0),
          (0, -1, _G), (0, 1, _G), (0, -1, -_G), (0, 1, -_G),
          (_G, 0, -1), (_G, 0, 1), (-_G, 0, -1), (-_G, 0, 1)]
_ICO_F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
          (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
          (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
          (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]


def _unit(p):
    n = math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
    return (p[0] / n, p[1] / n, p[2] / n)


def icosphere(k):
    """Unit vectors and triangles of the icosahedron subdivided k times."""
    verts = [_unit(p) for p in _ICO_V]
    faces = list(_ICO_F)
    for _ in range(k):
        mid = {}

        def midpoint(a, b):
            key = (a, b) if a < b else (b, a)
            m = mid.get(key)
            if m is None:
                pa, pb = verts[a], verts[b]
                m = len(verts)
                verts.append(_unit(((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2)))
                mid[key] = m
            return m

        nf = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = nf
    return verts, faces


def bumpy_radius(u):
    theta = math.acos(max(-1.0, min(1.0, u[2])))
    phi = math.atan2(u[1], u[0])
    return 1.0 + 0.25 * math.sin(7 * theta) * math.sin(6 * phi) + 0.1 * math.sin(23 * theta + 11 * phi)


def bumpy_sphere(k):
    """(points, triangles) of the bumpy sphere of subdivision level k."""
    verts, faces = icosphere(k)
    pts = []
    for u in verts:
        r = bumpy_radius(u)
        pts.append((u[0] * r, u[1] * r, u[2] * r))
    return pts, faces


def write_off(path, pts, tris):
    """An OFF file: coordinates with 17 significant digits (they read back bit-identically).
    No comment line: TetGen's OFF reader takes none."""
    with open(path, "w", newline="\n") as fh:
        fh.write("OFF\n")
        fh.write("%d %d 0\n" % (len(pts), len(tris)))
        for p in pts:
            fh.write("%.17g %.17g %.17g\n" % p)
        for t in tris:
            fh.write("3 %d %d %d\n" % t)
