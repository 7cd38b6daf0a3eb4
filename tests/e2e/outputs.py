#!/usr/bin/python3
"""outputs.py PREFIX ZPREFIX APREFIX -- checks cdt3's mesh outputs against
the TetGen files of the same run, read by an independent parser:

- PREFIX.vtu (binary) read by meshio and by VTK: points bit-identical to
  PREFIX.node, tetrahedra = PREFIX.ele, point kinds and markers, regions;
- PREFIX.face.vtu: triangles (through point_id) = PREFIX.face, markers;
- APREFIX.vtu / APREFIX.face.vtu (ASCII) read back equal to the binary ones;
- PREFIX.neigh = neighbours computed here from PREFIX.ele (TetGen's layout:
  the neighbour opposite each vertex, -1 on the boundary);
- ZPREFIX.* (-z): the same numbers minus one, starting from 0.
Prints one line per check; exit 1 on the first failure.
"""
import sys

import meshio
import numpy as np


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def rows(path):
    """Data rows of a TetGen file (comments and blank lines dropped)."""
    out = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                out.append(line)
    return out


def read_tetgen(prefix):
    node = rows(prefix + ".node")
    n, _, nattr, nmark = (int(x) for x in node[0])
    base = int(node[1][0])
    pts = np.array([[float(x) for x in r[1:4]] for r in node[1:1 + n]])
    kind = np.array([int(r[4]) for r in node[1:1 + n]]) if nattr else None
    marker = np.array([int(r[4 + nattr]) for r in node[1:1 + n]]) if nmark else None
    ele = rows(prefix + ".ele")
    nt, _, natt = (int(x) for x in ele[0])
    tets = np.array([[int(x) for x in r[1:5]] for r in ele[1:1 + nt]], dtype=np.int64)
    region = np.array([float(r[5]) for r in ele[1:1 + nt]]) if natt else None
    face = rows(prefix + ".face")
    nf = int(face[0][0])
    faces = np.array([[int(x) for x in r[1:4]] for r in face[1:1 + nf]], dtype=np.int64).reshape(-1, 3)
    fmark = np.array([int(r[4]) for r in face[1:1 + nf]], dtype=np.int64)
    neigh = rows(prefix + ".neigh")
    if [int(x) for x in neigh[0]] != [nt, 4]:
        fail("%s.neigh: header %s, want '%d 4'" % (prefix, neigh[0], nt))
    nb = np.array([[int(x) for x in r[1:5]] for r in neigh[1:1 + nt]], dtype=np.int64)
    firsts = {int(node[1][0]), int(ele[1][0]) if nt else base, int(neigh[1][0]) if nt else base}
    if nf:
        firsts.add(int(face[1][0]))
    if firsts != {base}:
        fail("%s: files start their numbering at %s" % (prefix, sorted(firsts)))
    return dict(base=base, pts=pts, kind=kind, marker=marker, tets=tets - base, region=region,
                faces=faces - base, fmark=fmark, neigh=np.where(nb < 0, -1, nb - base))


def neighbours(tets):
    """Independent: the tet across the face opposite each vertex, -1 if none."""
    owner = {}
    nb = -np.ones(tets.shape, dtype=np.int64)
    for t, tet in enumerate(tets.tolist()):
        for i in range(4):
            key = tuple(sorted(tet[:i] + tet[i + 1:]))
            if key in owner:
                u, j = owner.pop(key)
                nb[t, i], nb[u, j] = u, t
            else:
                owner[key] = (t, i)
    return nb


def cells(mesh, kind):
    blocks = [c.data for c in mesh.cells if c.type == kind]
    if len(blocks) != 1 or len(mesh.cells) != 1:
        fail("expected one %s block, got %s" % (kind, [c.type for c in mesh.cells]))
    return blocks[0].astype(np.int64)


def check_vtu(tg, vol, surf, what):
    if vol.points.tobytes() != tg["pts"].tobytes():
        fail("%s .vtu points differ from .node (bit for bit)" % what)
    if not np.array_equal(cells(vol, "tetra"), tg["tets"]):
        fail("%s .vtu tetrahedra differ from .ele" % what)
    if not np.array_equal(vol.point_data["kind"], tg["kind"]):
        fail("%s .vtu point kinds differ" % what)
    if not np.array_equal(vol.point_data["marker"], tg["marker"]):
        fail("%s .vtu point markers differ" % what)
    if tg["region"] is not None:
        if "region" not in vol.cell_data or not np.array_equal(vol.cell_data["region"][0], tg["region"]):
            fail("%s .vtu regions differ from .ele" % what)
    ids = np.asarray(surf.point_data["point_id"], dtype=np.int64)
    tri = ids[cells(surf, "triangle")]
    if not np.array_equal(tri, tg["faces"]):
        fail("%s .face.vtu triangles differ from .face" % what)
    if surf.points.tobytes() != tg["pts"][ids].tobytes():
        fail("%s .face.vtu points differ from .node" % what)
    if not np.array_equal(surf.cell_data["marker"][0], tg["fmark"]):
        fail("%s .face.vtu markers differ from .face" % what)
    if len(set(ids.tolist())) != len(ids) or set(ids.tolist()) != set(tg["faces"].ravel().tolist()):
        fail("%s .face.vtu holds other points than the subfaces use" % what)


def check_vtk(prefix, tg):
    import vtk  # Debian python3-vtk9 (scripts/deps)
    from vtk.util.numpy_support import vtk_to_numpy

    for path, ncells, ctype in ((prefix + ".vtu", len(tg["tets"]), 10),
                                (prefix + ".face.vtu", len(tg["faces"]), 5)):
        r = vtk.vtkXMLUnstructuredGridReader()
        r.SetFileName(path)
        r.Update()
        g = r.GetOutput()
        if g.GetNumberOfCells() != ncells or (ncells and g.GetCellType(0) != ctype):
            fail("VTK reads %s as %d cells, want %d" % (path, g.GetNumberOfCells(), ncells))
        if ctype == 10:
            pts = vtk_to_numpy(g.GetPoints().GetData())
            if pts.tobytes() != tg["pts"].tobytes():
                fail("VTK reads other points from %s" % path)
            conn = vtk_to_numpy(g.GetCells().GetConnectivityArray()).astype(np.int64).reshape(-1, 4)
            if not np.array_equal(conn, tg["tets"]):
                fail("VTK reads other tetrahedra from %s" % path)
        else:
            mk = vtk_to_numpy(g.GetCellData().GetArray("marker"))
            if not np.array_equal(mk, tg["fmark"]):
                fail("VTK reads other markers from %s" % path)


def main():
    prefix, zprefix, aprefix = sys.argv[1:4]
    tg = read_tetgen(prefix)
    if tg["base"] != 1:
        fail("%s: default numbering starts at %d, want 1" % (prefix, tg["base"]))
    vol, surf = meshio.read(prefix + ".vtu"), meshio.read(prefix + ".face.vtu")
    check_vtu(tg, vol, surf, "binary")
    print("binary .vtu/.face.vtu (meshio): %d points, %d tets, %d subfaces as in the TetGen files"
          % (len(tg["pts"]), len(tg["tets"]), len(tg["faces"])))
    check_vtk(prefix, tg)
    print("binary .vtu/.face.vtu (VTK %s): the same" % __import__("vtk").vtkVersion.GetVTKVersion())
    check_vtu(tg, meshio.read(aprefix + ".vtu"), meshio.read(aprefix + ".face.vtu"), "ASCII")
    print("ASCII .vtu/.face.vtu (meshio): the same")
    if not np.array_equal(tg["neigh"], neighbours(tg["tets"])):
        fail(".neigh differs from the neighbours computed from .ele")
    print(".neigh: %d neighbour pairs, %d boundary faces, as computed from .ele"
          % ((tg["neigh"] >= 0).sum() // 2, (tg["neigh"] < 0).sum()))
    z = read_tetgen(zprefix)
    if z["base"] != 0:
        fail("-z: numbering starts at %d" % z["base"])
    for k in ("pts", "kind", "marker", "tets", "region", "faces", "fmark", "neigh"):
        a, b = tg[k], z[k]
        if (a is None) != (b is None) or (a is not None and not np.array_equal(a, b)):
            fail("-z: %s differ from the 1-based files" % k)
    print("-z: the same mesh numbered from 0")


if __name__ == "__main__":
    main()
