#!/usr/bin/python3
"""stl_to_vtu.py IN.stl OUT.vtu -- reads a closed triangle surface with
meshio, tetrahedralizes the volume it encloses with cdt3 (adjacent nearly
coplanar triangles are merged into facets), certifies the mesh with
cdt3-verify and writes it with meshio: tetrahedra and the boundary
triangles with their facet markers.

    python3 stl_to_vtu.py part.stl part.vtu
"""
import sys

import meshio

import cdt3


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    src, dst = sys.argv[1:]
    surf = meshio.read(src)
    tris = surf.cells_dict.get("triangle")
    if tris is None:
        sys.exit("%s: no triangles" % src)
    # STL repeats each vertex in every triangle: meshio merges bit-identical ones
    mesh = cdt3.tetrahedralize(surf.points, tris)
    cert = cdt3.verify(mesh.plc, mesh)
    print("%s: %d points (%d Steiner), %d tetrahedra, %d boundary triangles; %s"
          % (src, len(mesh.points), mesh.stats["steiner"]["total"], len(mesh.tets), len(mesh.faces),
             "certified" if cert else "NOT certified: " + cert.summary))
    mesh.to_meshio().write(dst)
    print("wrote", dst)
    return 0 if cert else 1


if __name__ == "__main__":
    sys.exit(main())
