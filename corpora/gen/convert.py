"""convert.py -- turn fetched models into files the project reads:

bunny_js_to_off   the npm package `bunny` (a CommonJS module with
                  `exports.positions=[[x,y,z],...]` and `exports.cells=[[i,j,k],...]`)
                  to an OFF surface.
medit_boundary    a Medit volume mesh (Tetrahedra and/or Hexahedra with material
                  references) to a PLC: its boundary faces, plus every face between
                  cells of different materials as an internal facet, and one region
                  point (the centroid of a cell) per material.

openscad_stl      an OpenSCAD model (.scad) exported to STL by the `openscad`
                  program, with top-level variables set (-D NAME=VALUE, e.g.
                  $fn=128 for finer circles): CAD-like triangle surfaces.

All raise ValueError with 'FILE:LINE: what' (LINE 0 when unknown). Stdlib only.
"""
import json
import re

from plc import PLC


def bunny_js_to_off(js_path, off_path):
    """Writes the OFF of the bunny module; returns (points, triangles)."""
    with open(js_path, "r") as fh:
        text = fh.read()
    arrays = {}
    for key in ("positions", "cells"):
        m = re.search(r"exports\.%s\s*=\s*(\[\s*\[.*?\]\s*\])" % key, text, re.S)
        if not m:
            raise ValueError("%s:0: no exports.%s array" % (js_path, key))
        try:
            arrays[key] = json.loads(m.group(1))
        except json.JSONDecodeError as e:
            raise ValueError("%s:0: exports.%s is not a JSON array (%s)" % (js_path, key, e))
    pos, cells = arrays["positions"], arrays["cells"]
    if any(len(p) != 3 for p in pos) or any(len(c) < 3 for c in cells):
        raise ValueError("%s:0: positions must be triples and cells polygons" % js_path)
    if any(not 0 <= v < len(pos) for c in cells for v in c):
        raise ValueError("%s:0: a cell refers to a missing position" % js_path)
    lines = ["OFF", "# the Stanford bunny, from the npm package bunny",
             "%d %d 0" % (len(pos), len(cells))]
    lines += ["%.17g %.17g %.17g" % tuple(float(x) for x in p) for p in pos]
    lines += ["%d %s" % (len(c), " ".join(str(v) for v in c)) for c in cells]
    _write(off_path, "\n".join(lines) + "\n")
    return len(pos), len(cells)


TET_FACES = ((0, 1, 2), (0, 3, 1), (1, 3, 2), (0, 2, 3))
HEX_FACES = ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))


def _medit_sections(path):
    """Yields (keyword, line number, rows) of a Medit ASCII file."""
    with open(path, "r", errors="replace") as fh:
        toks = []
        for n, raw in enumerate(fh, 1):
            for t in raw.split("#", 1)[0].split():
                toks.append((n, t))
    i = 0
    while i < len(toks):
        n, kw = toks[i]
        i += 1
        if kw in ("MeshVersionFormatted", "Dimension"):
            i += 1
            continue
        if kw == "End":
            return
        width = {"Vertices": 4, "Tetrahedra": 5, "Hexahedra": 9, "Triangles": 4,
                 "Quadrilaterals": 5, "Edges": 3, "Corners": 1, "Ridges": 1}.get(kw)
        if width is None:
            raise ValueError("%s:%d: unknown Medit section '%s'" % (path, n, kw[:32]))
        if i >= len(toks):
            raise ValueError("%s:%d: %s without a count" % (path, n, kw))
        cnt = int(toks[i][1])
        i += 1
        rows = []
        for _ in range(cnt):
            if i + width > len(toks):
                raise ValueError("%s:%d: %s ends early" % (path, toks[-1][0], kw))
            rows.append([t for _, t in toks[i:i + width]])
            i += width
        yield kw, n, rows


def medit_boundary(mesh_path, poly_path):
    """Writes the boundary-and-interfaces PLC of a Medit volume mesh as .poly.
    Returns (points, facets, materials)."""
    from plc import write_poly
    verts, cells = [], []  # cells: (vertex tuple, face table, material)
    for kw, n, rows in _medit_sections(mesh_path):
        if kw == "Vertices":
            verts = [tuple(float(r[k]) for k in range(3)) for r in rows]
        elif kw in ("Tetrahedra", "Hexahedra"):
            faces = TET_FACES if kw == "Tetrahedra" else HEX_FACES
            k = 4 if kw == "Tetrahedra" else 8
            for r in rows:
                vs = tuple(int(x) - 1 for x in r[:k])
                if any(not 0 <= v < len(verts) for v in vs):
                    raise ValueError("%s:%d: a cell uses a missing vertex" % (mesh_path, n))
                cells.append((vs, faces, int(r[k])))
    if not cells:
        raise ValueError("%s:0: no Tetrahedra or Hexahedra" % mesh_path)
    sides = {}  # sorted face -> [oriented face, materials...]
    for vs, faces, mat in cells:
        for f in faces:
            face = tuple(vs[q] for q in f)
            key = tuple(sorted(face))
            if key in sides:
                sides[key].append(mat)
            else:
                sides[key] = [face, mat]
    plc = PLC()
    mats = sorted({m for _, _, m in cells})
    for key in sorted(sides):
        face, *m = sides[key]
        if len(m) == 1 or m[0] != m[1]:
            marker = 1 if len(m) == 1 else 2
            plc.facet([verts[v] for v in face], marker=marker)
    for mat in mats:
        vs = next(c[0] for c in cells if c[2] == mat)
        c = [sum(verts[v][k] for v in vs) / len(vs) for k in range(3)]
        plc.region(c[0], c[1], c[2], mat)
    write_poly(plc, poly_path, ["boundary and material interfaces of %s" % mesh_path.split("/")[-1]])
    return len(plc.points), plc.nfacets(), len(mats)


def openscad_stl(scad_path, stl_path, defines=(), timeout=3600):
    """Exports scad_path to stl_path with `openscad -D d ... -o`, atomically (a
    temporary .stl renamed on success). Returns the number of triangles."""
    import os
    import subprocess
    tmp = stl_path + ".tmp.stl"  # openscad picks the format from the extension
    cmd = ["openscad"]
    for d in defines:
        cmd += ["-D", d]
    cmd += ["-o", tmp, scad_path]
    try:
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
    except FileNotFoundError:
        raise ValueError("%s:0: openscad is not installed (scripts/deps installs it)" % scad_path)
    except subprocess.TimeoutExpired:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise ValueError("%s:0: openscad did not finish within %d s" % (scad_path, timeout))
    if r.returncode != 0 or not os.path.isfile(tmp):
        msg = (r.stderr.decode("utf-8", "replace").strip().splitlines() or [""])[-1]
        if os.path.exists(tmp):
            os.remove(tmp)
        raise ValueError("%s:0: openscad failed (exit %d): %s" % (scad_path, r.returncode, msg[:160]))
    with open(tmp, "rb") as fh:
        ntri = fh.read().count(b"facet normal")
    os.replace(tmp, stl_path)
    return ntri


def _write(path, text):
    import os
    tmp = path + ".tmp"
    with open(tmp, "w", newline="\n") as fh:
        fh.write(text)
    os.replace(tmp, path)
