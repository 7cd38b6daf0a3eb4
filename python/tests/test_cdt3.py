"""Tests of the cdt3 Python package (run by python/tests/run.sh on the
installed package, with Debian's python3-pytest). Every mesh is certified by
cdt3-verify through cdt3.verify."""
import os
import re
import subprocess
import sys

import meshio
import numpy as np
import pytest

import cdt3

REPO = os.environ.get("CDT3_SRC", os.path.join(os.path.dirname(__file__), "..", ".."))
CUBE = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 1]]
QUADS = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]


def box(lo, hi):
    """Points and quads of an axis-aligned box."""
    pts = [[(hi if i & 1 else lo)[0], (hi if i & 2 else lo)[1], (hi if i & 4 else lo)[2]] for i in range(8)]
    return pts, QUADS


def test_version_matches_header():
    with open(os.path.join(REPO, "algo", "include", "cdt3.h")) as f:
        v = re.search(r'#define CDT3_VERSION_STRING "([^"]+)"', f.read()).group(1)
    assert cdt3.__version__ == v


def test_the_package_is_the_installed_one():
    # run.sh installs into a virtual environment: not the source tree's copy
    assert "site-packages" in cdt3.__file__
    assert os.path.exists(cdt3._capi.LIBRARY_PATH)
    assert os.access(cdt3.verifier_path(), os.X_OK)


def test_cube_six_tets_certified():
    m = cdt3.tetrahedralize(CUBE, QUADS)
    assert m.tets.shape == (6, 4) and m.tets.dtype == np.int64
    assert m.points.shape == (8, 3)
    assert m.points.tobytes() == np.array(CUBE, dtype=np.float64).tobytes()
    assert (m.point_kinds == 0).all()
    assert m.faces.shape == (12, 3) and sorted(set(m.face_facets.tolist())) == list(range(6))
    assert m.regions is None
    assert m.stats["tets"] == 6 and m.stats["steiner"]["total"] == 0
    assert m.stats["time_s"]["total"] >= 0 and isinstance(m.stats["events"], dict)
    cert = cdt3.verify(m.plc, m)
    assert cert and cert.certified and cert.exit_code == 0
    assert cert.held == ["P", "V", "T", "S", "F", "D", "N", "R"]
    assert cert.checks["D"]["result"] == "pass"
    assert cert.summary.startswith("CERTIFIED")
    # positively oriented
    p = m.points[m.tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    assert (vol != 0).all() and abs(abs(vol).sum() / 6 - 1) < 1e-12


def test_deterministic():
    a = cdt3.tetrahedralize(CUBE, QUADS, seed=3)
    b = cdt3.tetrahedralize(CUBE, QUADS, seed=3)
    assert np.array_equal(a.tets, b.tets) and a.points.tobytes() == b.points.tobytes()


def test_triangle_array_facets_and_markers():
    # a tetrahedron as an (m, 3) triangle array, one marker per facet
    pts = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
    tri = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    m = cdt3.tetrahedralize(pts, tri, facet_markers=[5, 6, 7, 8])
    assert len(m.tets) == 1
    assert sorted(m.face_markers.tolist()) == [5, 6, 7, 8]
    assert cdt3.verify(m.plc, m)


def test_steiner_points_and_classic():
    plc = cdt3.read(os.path.join(REPO, "examples", "cube.poly"))
    new = cdt3.tetrahedralize(plc)
    classic = cdt3.tetrahedralize(plc, algo="classic")
    assert new.stats["steiner"]["total"] == 0
    k = classic.stats["steiner"]["total"]
    assert k > 0 and (classic.point_kinds != 0).sum() == k
    assert cdt3.verify(plc, classic)
    with pytest.raises(cdt3.LimitError) as e:
        cdt3.tetrahedralize(plc, algo="classic", max_steiner=1)
    assert e.value.status == 4 and "Steiner" in str(e.value)


def test_regions_holes_and_max_volume_warning():
    pts = [[x, y, z] for z in (0, 1, 2) for y in (0, 1) for x in (0, 1)]
    quad = lambda a, b, c, d: [a, b, c, d]  # noqa: E731
    facets = [quad(0, 1, 3, 2), quad(4, 5, 7, 6), quad(8, 9, 11, 10)]
    for lo in (0, 4):
        facets += [quad(lo, lo + 1, lo + 5, lo + 4), quad(lo + 1, lo + 3, lo + 7, lo + 5),
                   quad(lo + 3, lo + 2, lo + 6, lo + 7), quad(lo + 2, lo, lo + 4, lo + 6)]
    regions = [(0.5, 0.5, 0.5, 1.0), (0.5, 0.5, 1.5, 2.0, 0.01)]
    with pytest.warns(RuntimeWarning, match="cdt3 does no quality refinement; use tetgen -rq"):
        m = cdt3.tetrahedralize(pts, facets, regions=regions)
    assert m.stats["events"]["plc.region_max_volume_ignored"] == 1
    c = m.points[m.tets].mean(axis=1)
    assert set(m.regions.tolist()) == {1.0, 2.0}
    assert (m.regions[c[:, 2] < 1] == 1).all() and (m.regions[c[:, 2] > 1] == 2).all()
    assert cdt3.verify(m.plc, m)
    # the log function takes the warning instead of Python's warnings
    lines = []
    cdt3.tetrahedralize(pts, facets, regions=regions, log=lambda level, line: lines.append((level, line)))
    assert any(level == 0 and "maximum tetrahedron volume" in line for level, line in lines)


def test_volume_hole():
    outer, q = box((0, 0, 0), (3, 3, 3))
    inner, _ = box((1, 1, 1), (2, 2, 2))
    pts = outer + inner
    facets = q + [[v + 8 for v in f] for f in q]
    m = cdt3.tetrahedralize(pts, facets, holes=[[1.5, 1.5, 1.5]])
    c = m.points[m.tets].mean(axis=1)
    inside = ((c > 1) & (c < 2)).all(axis=1)
    assert not inside.any()
    assert cdt3.verify(m.plc, m)
    hull = cdt3.tetrahedralize(pts, facets, keep_hull=True)
    assert len(hull.tets) > len(m.tets)
    assert cdt3.verify(hull.plc, hull)  # hull mode taken from the run


def test_errors_carry_the_library_message(tmp_path):
    with pytest.raises(cdt3.InputError) as e:
        cdt3.read(str(tmp_path / "missing.poly"))
    assert e.value.status == 3 and "missing.poly: cannot open" in e.value.message
    bad = tmp_path / "bad.poly"
    bad.write_text("4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 x\n4 0 0 1\n")
    with pytest.raises(cdt3.InputError) as e:
        cdt3.read(str(bad))
    assert re.search(r"bad\.poly:4: ", str(e.value))
    # two triangles crossing: an invalid PLC
    pts = [[0, 0, 0], [2, 0, 0], [0, 2, 0], [0.5, 0.5, -1], [0.5, 0.5, 1], [1.5, 1.5, 0]]
    with pytest.raises(cdt3.InputError) as e:
        cdt3.tetrahedralize(pts, [[0, 1, 2], [3, 4, 5]])
    assert e.value.status == 3 and e.value.message
    with pytest.raises(cdt3.UsageError):
        cdt3.tetrahedralize(CUBE, QUADS, algo="fast")
    with pytest.raises(cdt3.UsageError):
        cdt3.tetrahedralize(CUBE, [[0, 1, 99]])
    with pytest.raises(cdt3.UsageError):
        cdt3.tetrahedralize([[0, 0]], [])


def test_read_and_plc_contents():
    plc = cdt3.read(os.path.join(REPO, "examples", "cube.poly"))
    assert len(plc.points) == 8 and plc.facets[0] == [[0, 2, 3, 1]]
    assert plc.regions.shape == (0, 5) and plc.holes.shape == (0, 3)
    assert plc.name.endswith("cube.poly")
    built = cdt3.PLC(CUBE, QUADS, regions=[(0.5, 0.5, 0.5, 3.0)])
    assert built.facets == [[f] for f in QUADS]
    assert built.regions.tolist() == [[0.5, 0.5, 0.5, 3.0, -1.0]]


def test_verify_rejects_a_broken_mesh(tmp_path):
    plc = cdt3.read(os.path.join(REPO, "examples", "cube.poly"))
    m = cdt3.tetrahedralize(plc)
    prefix = str(tmp_path / "m")
    m.write(prefix)
    assert cdt3.verify(plc, prefix).certified
    # drop a tetrahedron: the mesh no longer fills the cube
    ele = open(prefix + ".ele").read().splitlines()
    n = int(ele[0].split()[0])
    open(prefix + ".ele", "w").write("\n".join([ele[0].replace(str(n), str(n - 1), 1)] + ele[1:n]) + "\n")
    cert = cdt3.verify(plc, prefix)
    assert not cert and cert.exit_code == 1 and not cert.certified
    assert cert.summary.startswith("NOT CERTIFIED") and "T" not in cert.held
    assert cert.checks["T"]["result"] == "fail"


def test_write_and_to_meshio(tmp_path):
    m = cdt3.tetrahedralize(*box((0, 0, 0), (1, 2, 3)), regions=[(0.5, 0.5, 0.5, 4.0)])
    mm = m.to_meshio()
    assert [c.type for c in mm.cells] == ["tetra", "triangle"]
    assert np.array_equal(mm.cells[0].data, m.tets) and np.array_equal(mm.cell_data["region"][0], m.regions)
    path = str(tmp_path / "m.vtu")
    mm.write(path)
    back = meshio.read(path)
    assert back.points.tobytes() == m.points.tobytes()
    m.write(str(tmp_path / "lib"), formats=["tetgen", "vtu", "neigh"], zero_based=True)
    assert open(str(tmp_path / "lib.ele")).read().splitlines()[1].split()[0] == "0"
    vol = meshio.read(str(tmp_path / "lib.vtu"))
    assert np.array_equal(vol.cells[0].data, m.tets)
    surf = meshio.read(str(tmp_path / "lib.face.vtu"))
    assert np.array_equal(np.sort(surf.cell_data["marker"][0]), np.sort(m.face_markers))
    with pytest.raises(cdt3.UsageError):
        m.write(str(tmp_path / "x"), formats=["vtk"])
    with pytest.raises(cdt3.OutputError):
        m.write(str(tmp_path / "no" / "such" / "dir" / "x"))


def test_example_stl_to_vtu(tmp_path):
    # an STL written by meshio (binary), meshed by the example script
    pts, quads = box((0, 0, 0), (2, 1, 1))
    tris = [[q[0], q[1], q[2]] for q in quads] + [[q[0], q[2], q[3]] for q in quads]
    stl = str(tmp_path / "box.stl")
    meshio.write_points_cells(stl, np.array(pts, dtype=float), [("triangle", np.array(tris))], binary=True)
    out = str(tmp_path / "box.vtu")
    run = subprocess.run([sys.executable, os.path.join(REPO, "python", "examples", "stl_to_vtu.py"), stl, out],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
    text = run.stdout.decode()
    assert run.returncode == 0, text
    assert "certified" in text
    back = meshio.read(out)
    assert back.cells_dict["tetra"].shape[1] == 4 and len(back.cells_dict["tetra"]) >= 6
    assert "triangle" in back.cells_dict


def test_progress_and_cancel():
    calls = []
    m = cdt3.tetrahedralize(CUBE, QUADS, progress=lambda phase, f: calls.append((phase, f)))
    phases = [p for i, (p, f) in enumerate(calls) if i == 0 or calls[i - 1][0] != p]
    assert phases == ["prepare", "delaunay", "segments", "facets", "carve"]
    assert calls[0] == ("prepare", 0.0) and calls[-1] == ("carve", 1.0)
    assert len(m.tets) == 6
    for k in range(1, len(calls) + 1):
        seen = []
        with pytest.raises(cdt3.Cancelled) as e:
            cdt3.tetrahedralize(CUBE, QUADS, progress=lambda phase, f: seen.append(phase) or len(seen) == k)
        assert e.value.status == 6 and "cancelled" in e.value.message and len(seen) == k

    class Stop(Exception):
        pass

    def boom(phase, f):
        raise Stop(phase)

    with pytest.raises(Stop):
        cdt3.tetrahedralize(CUBE, QUADS, progress=boom)


def test_ctypes_layout_matches_the_header(tmp_path):
    """cdt3_options and cdt3_stats as ctypes sees them = as the C compiler does
    (a field added to cdt3.h without _capi.py would shift every later one)."""
    import ctypes
    from cdt3 import _capi

    structs = {"cdt3_options": _capi.Options, "cdt3_stats": _capi.Stats}
    lines = ['#include "cdt3.h"', "#include <stddef.h>", "#include <stdio.h>", "int main(void) {"]
    for cname, cls in structs.items():
        lines.append('printf("%s %%zu\\n", sizeof(%s));' % (cname, cname))
        for field, _ in cls._fields_:
            lines.append('printf("%s.%s %%zu\\n", offsetof(%s, %s));' % (cname, field, cname, field))
    lines.append("return 0; }")
    src = tmp_path / "layout.c"
    src.write_text("\n".join(lines) + "\n")
    exe = str(tmp_path / "layout")
    subprocess.run(["cc", "-std=c11", "-I", os.path.join(REPO, "algo", "include"), str(src), "-o", exe],
                   check=True)
    got = dict(line.split() for line in subprocess.run([exe], stdout=subprocess.PIPE, check=True)
               .stdout.decode().splitlines())
    for cname, cls in structs.items():
        assert int(got[cname]) == ctypes.sizeof(cls), cname
        for field, _ in cls._fields_:
            assert int(got["%s.%s" % (cname, field)]) == getattr(cls, field).offset, (cname, field)
