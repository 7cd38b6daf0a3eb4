#!/usr/bin/python3
"""filters.py -- the floating-point filters never change what the verifier says.

Every geometric decision of cdt3-verify is exact; most are settled first in
doubles with a bound on their rounding (predicates, the merge criteria, the
projection planes of facet groups, the centroid tests of facet regions) and
go to GMP only when the bound cannot decide. `--no-filter` turns the filters
off (and a facet that is one triangle tiled by itself is then tiled in full,
not taken as tiled). On each mesh below the whole report (every check's
verdict, counts and witness) must be the same with and without them; the
deviations printed (%.3g) may differ only where they are below 1e-12 (a
double's rounding of a zero).

Meshes: cdt3's and TetGen 1.5 -pO0's outputs of the valid generated PLCs of
corpora/generate, of examples/, of generated surfaces (a bumpy icosphere, a UV
sphere, a cube repeating its vertices) and of tessellated boxes made here, whose faces are grids of
triangles pushed off their planes by 0 .. 3e-8 of the box (around the
coplanarity tolerance 1e-8) and bent by dihedral angles around 0.1 degrees
(the angle rule's default): where the filters decide most and where they must
hand over to the exact test.

usage: filters.py --bin DIR [--work DIR] [-v]
exit 0 when every report agrees, 1 otherwise, 77 when a tool is missing.
"""
import math
import os
import random
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import meshset as ms  # noqa: E402


def box_surface(path, n, jitter, bend_deg, seed):
    """A unit box, each face an n x n grid of triangles; interior grid points
    moved off the face's plane by up to `jitter` and the face folded along
    its middle line by `bend_deg` degrees (both 0: exactly flat)."""
    rnd = random.Random(seed)
    pts, idx, tris = [], {}, []

    def point(key, p):
        if key not in idx:
            idx[key] = len(pts)
            pts.append(p)
        return idx[key]

    for axis in range(3):
        for side in (0, 1):
            grid = {}
            for i in range(n + 1):
                for j in range(n + 1):
                    u, v = i / n, j / n
                    w = float(side)
                    interior = 0 < i < n and 0 < j < n
                    if interior:
                        w += rnd.uniform(-jitter, jitter) * (1 if side else -1)
                        # the fold: a dihedral angle of bend_deg along u = 1/2
                        w += (1 if side else -1) * abs(u - 0.5) * math.tan(math.radians(bend_deg)) * (
                            1 if min(j, n - j) > 0 else 0)
                    c = [0.0, 0.0, 0.0]
                    c[axis] = w
                    c[(axis + 1) % 3] = u
                    c[(axis + 2) % 3] = v
                    # boundary points are shared with the neighbouring faces
                    key = (round(c[0], 12), round(c[1], 12), round(c[2], 12)) if not interior else (
                        axis, side, i, j)
                    grid[i, j] = point(key, c)
            for i in range(n):
                for j in range(n):
                    a, b, c, d = grid[i, j], grid[i + 1, j], grid[i + 1, j + 1], grid[i, j + 1]
                    if (i + j) % 2:
                        t = [(a, b, c), (a, c, d)]
                    else:
                        t = [(a, b, d), (b, c, d)]
                    for x, y, z in t:
                        tris.append((x, y, z) if side else (x, z, y))
    with open(path, "w") as fh:
        fh.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
        for p in pts:
            fh.write("%.17g %.17g %.17g\n" % tuple(p))
        for t in tris:
            fh.write("3 %d %d %d\n" % t)


def report(verify, plc, prefix, extra):
    r = subprocess.run([verify, "--plc", plc, prefix] + extra, capture_output=True, text=True)
    return r.returncode, r.stdout


DEV = re.compile(r"((?:max_dev_abs|max_dev_of_tol|merge_max_dev_rel|merge_angle_max_dev_deg|"
                 r"steiner_dev_abs|steiner_dev_of_tol)=)([-+0-9.e]+|inf|nan)")


def same(a, b):
    """Reports equal but for deviations that differ only below 1e-12."""
    if a == b:
        return True
    la, lb = a.splitlines(), b.splitlines()
    if len(la) != len(lb):
        return False
    for x, y in zip(la, lb):
        if DEV.sub(r"\1", x) != DEV.sub(r"\1", y):
            return False
        for (kx, vx), (ky, vy) in zip(DEV.findall(x), DEV.findall(y)):
            if vx != vy and not (abs(float(vx)) < 1e-12 and abs(float(vy)) < 1e-12):
                return False
    return True


def main():
    st = ms.start("cdt3-filters.")
    if not st:
        return 77
    a, (cdt3, verify, tetgen), work = st
    inputs = ms.inputs(work, (("bumpy_2.off", ["bumpy", "2"]), ("uv_16x8.off", ["uv", "16", "8"]),
                              ("cube_dup.off", ["cube_dup"])), team=False)
    k = 0
    for jitter in (0.0, 1e-12, 2e-9, 5e-9, 1e-8, 3e-8):
        for bend in (0.0, 0.05, 0.0999999, 0.1000001, 0.2):
            f = os.path.join(work, "box_%d.off" % k)
            box_surface(f, 6, jitter, bend, 1000 + k)
            inputs.append(f)
            k += 1
    nmesh, bad = 0, 0
    for k, plc in enumerate(inputs):
        runs = ms.meshes(cdt3, tetgen, plc, os.path.join(work, "m%03d" % k))
        for mesher, p, prefix, extra in runs:
            nmesh += 1
            want = report(verify, p, prefix, extra + ["--threads", "1"])
            got = report(verify, p, prefix, extra + ["--threads", "2", "--no-filter"])
            if want[0] != got[0] or not same(want[1], got[1]):
                bad += 1
                print("FAIL %s %s: with filters exit %d, without %d" % (mesher, os.path.basename(p),
                                                                       want[0], got[0]))
                for x, y in zip(want[1].splitlines(), got[1].splitlines()):
                    if x != y:
                        print("    filters: %s\n    exact:   %s" % (x[:300], y[:300]))
            elif a.v:
                print("ok   %s %s: exit %d" % (mesher, os.path.basename(plc), want[0]))
    print("filters: %d meshes, %d whose report changed without the floating-point filters"
          % (nmesh, bad))
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)
    if nmesh < 100:
        print("FAIL: only %d meshes (want 100)" % nmesh)
        return 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
