"""cdt3: constrained Delaunay tetrahedralization of 3D piecewise linear complexes.

    import cdt3
    cube = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0],
            [0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 1]]
    quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4],
             [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    mesh = cdt3.tetrahedralize(cube, quads)
    mesh.tets          # (6, 4) numpy array of point indices
    cdt3.verify(mesh.plc, mesh).certified   # True: an exact certificate

A ctypes binding of libcdt3 (the C library in the same repository); every
failure raises cdt3.Error (or a subclass) carrying the library's message.
Indices are 0-based.
"""
import ctypes
import json
import os
import shutil
import subprocess
import tempfile
import warnings

import numpy as np

from . import _capi as C

__all__ = ["tetrahedralize", "read", "verify", "PLC", "Mesh", "Certificate", "Error",
           "MeshingError", "UsageError", "InputError", "LimitError", "OutputError", "Cancelled",
           "__version__"]
__version__ = "0.1.0"


class Error(Exception):
    """A libcdt3 failure: .status is the library's status (the CLI's exit code),
    .message its one-line message (input errors read "FILE:LINE: what")."""

    status = None

    def __init__(self, message, status=None):
        super().__init__(message)
        self.message = message
        if status is not None:
            self.status = status


class MeshingError(Error):
    """Status 1: meshing failed."""
    status = 1


class UsageError(Error, ValueError):
    """Status 2: bad arguments or options."""
    status = 2


class InputError(Error, ValueError):
    """Status 3: unreadable or malformed input, or an invalid PLC."""
    status = 3


class LimitError(Error, MemoryError):
    """Status 4: a resource limit (size, max_steiner), or 7: out of memory."""
    status = 4


class OutputError(Error, OSError):
    """Status 5: an output file could not be written."""
    status = 5


class Cancelled(Error):
    """Status 6: the progress function asked to stop; nothing was made."""
    status = 6


_ERRORS = {1: MeshingError, 2: UsageError, 3: InputError, 4: LimitError, 5: OutputError,
           6: Cancelled, 7: LimitError}


class _Context:
    """Owns a cdt3_ctx and what was made in it; warnings from the library go
    to Python's warnings module, other lines to the optional log function."""

    def __init__(self, log=None):
        self.ptr = C.ctx_new(None, None)
        if not self.ptr:
            raise LimitError("cdt3: cannot allocate a context")
        self.log = log

        def sink(_ud, level, line):
            text = line.decode("utf-8", "replace")
            if self.log is not None:
                self.log(level, text)
            elif level == 0:
                warnings.warn(text, RuntimeWarning, stacklevel=2)

        self._sink = C.LOG_FN(sink)  # kept alive as long as the context
        C.ctx_set_log(self.ptr, self._sink, None)

    def check(self, status):
        if status:
            msg = C.ctx_error(self.ptr).decode("utf-8", "replace")
            raise _ERRORS.get(status, Error)(msg, status)

    def __del__(self):
        # every PLC and Mesh made in it holds a reference: they are gone
        if getattr(self, "ptr", None) and C is not None:
            C.ctx_free(self.ptr)
            self.ptr = None


def _free_in(ctx, free, ptr):
    """Frees a library object of ctx (from a __del__: maybe at shutdown)."""
    if ptr and ctx is not None and getattr(ctx, "ptr", None) and C is not None:
        free(ptr)


def _u32(values):
    a = np.ascontiguousarray(values, dtype=np.uint32)
    return a, a.ctypes.data_as(C.c_u32p)


def _f64(values):
    a = np.ascontiguousarray(values, dtype=np.float64)
    return a, a.ctypes.data_as(C.c_dblp)


def _polygons(facet):
    """A facet as a list of polygons (lists of point ids)."""
    if isinstance(facet, dict):
        facet = facet["polygons"]
    facet = list(facet) if not isinstance(facet, np.ndarray) else facet.tolist()
    if facet and all(np.ndim(v) == 0 for v in facet):
        return [[int(v) for v in facet]]
    return [[int(v) for v in poly] for poly in facet]


class PLC:
    """A piecewise linear complex: points, facets (each one or more polygons,
    optional hole points in its plane, a marker), explicit segments, volume
    holes and regions. Made from arrays (the constructor) or read from a file
    (cdt3.read). Read-only attributes: points (n, 3), facets (a list, per
    facet a list of polygons), facet_markers, facet_holes, segments (s, 2),
    segment_markers, holes (h, 3), regions (r, 5: x, y, z, attribute,
    max_volume), point_markers, name."""

    def __init__(self, points, facets=(), holes=None, regions=None, *, segments=None,
                 facet_markers=None, point_markers=None, _ctx=None, _ptr=None, name=""):
        self._ctx = _ctx or _Context()
        self.name = name
        if _ptr is not None:
            self._ptr = _ptr
            return
        self._ptr = None
        out = ctypes.c_void_p()
        self._ctx.check(C.plc_new(self._ctx.ptr, ctypes.byref(out)))
        self._ptr = out.value
        pts = np.asarray(points, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 3:
            raise UsageError("cdt3: points must be an (n, 3) array, got shape %s" % (pts.shape,))
        pm = np.zeros(len(pts), dtype=np.int64) if point_markers is None else np.asarray(point_markers)
        if len(pm) != len(pts):
            raise UsageError("cdt3: %d point markers for %d points" % (len(pm), len(pts)))
        for p, m in zip(pts, pm):
            _, xp = _f64(p)
            self._ctx.check(C.plc_add_point(self._ptr, xp, int(m), None))
        facets = [] if facets is None else facets
        nf = len(facets)
        if facet_markers is not None and len(facet_markers) != nf:
            raise UsageError("cdt3: %d facet markers for %d facets" % (len(facet_markers), nf))
        for i, facet in enumerate(facets):
            polys = _polygons(facet)
            fholes = facet.get("holes", []) if isinstance(facet, dict) else []
            marker = facet.get("marker", 0) if isinstance(facet, dict) else 0
            if facet_markers is not None:
                marker = facet_markers[i]
            for poly in polys:
                for v in poly:
                    if not 0 <= v < len(pts):
                        raise UsageError("cdt3: facet %d uses point %d, there are %d points"
                                         % (i, v, len(pts)))
            sizes, sp = _u32([len(poly) for poly in polys])
            verts, vp = _u32([v for poly in polys for v in poly] or [0])
            fh, fhp = _f64(np.reshape(np.asarray(fholes, dtype=np.float64), (-1, 3)) if len(fholes) else [0.0])
            self._ctx.check(C.plc_add_facet(self._ptr, len(polys), sp, vp, len(fholes), fhp,
                                            int(marker), None))
        if segments is not None:
            for s in np.asarray(segments, dtype=np.int64).reshape(-1, 2):
                self._ctx.check(C.plc_add_segment(self._ptr, int(s[0]), int(s[1]), 0))
        if holes is not None:
            for h in np.asarray(holes, dtype=np.float64).reshape(-1, 3):
                _, hp = _f64(h)
                self._ctx.check(C.plc_add_hole(self._ptr, hp))
        if regions is not None:
            for r in regions:
                r = [float(x) for x in r]
                if len(r) not in (4, 5):
                    raise UsageError("cdt3: a region is (x, y, z, attribute[, max_volume]), got %s" % (r,))
                _, rp = _f64(r[:3])
                self._ctx.check(C.plc_add_region(self._ptr, rp, r[3], r[4] if len(r) == 5 else -1.0))

    def __del__(self):
        _free_in(getattr(self, "_ctx", None), C.plc_free if C else None, getattr(self, "_ptr", None))

    # ---- contents, read back from the library (what it will mesh)
    @property
    def points(self):
        n = C.plc_npoints(self._ptr)
        return np.ctypeslib.as_array(C.plc_points(self._ptr), (n, 3)).copy() if n else np.zeros((0, 3))

    @property
    def point_markers(self):
        n = C.plc_npoints(self._ptr)
        pm = C.plc_point_markers(self._ptr)  # NULL when every marker is 0
        return np.ctypeslib.as_array(pm, (n,)).copy() if n and pm else np.zeros(n, np.int32)

    @property
    def facets(self):
        out = []
        for f in range(C.plc_nfacets(self._ptr)):
            polys = []
            for i in range(C.plc_facet_npolygons(self._ptr, f)):
                n = ctypes.c_uint32()
                p = C.plc_facet_polygon(self._ptr, f, i, ctypes.byref(n))
                polys.append([p[k] for k in range(n.value)])
            out.append(polys)
        return out

    @property
    def facet_markers(self):
        return np.array([C.plc_facet_marker(self._ptr, f) for f in range(C.plc_nfacets(self._ptr))],
                        dtype=np.int32)

    @property
    def facet_holes(self):
        out = []
        for f in range(C.plc_nfacets(self._ptr)):
            n = C.plc_facet_nholes(self._ptr, f)
            out.append(np.ctypeslib.as_array(C.plc_facet_holes(self._ptr, f), (n, 3)).copy()
                       if n else np.zeros((0, 3)))
        return out

    @property
    def segments(self):
        a, b, m = ctypes.c_uint32(), ctypes.c_uint32(), ctypes.c_int32()
        rows = []
        for s in range(C.plc_nsegments(self._ptr)):
            C.plc_segment(self._ptr, s, ctypes.byref(a), ctypes.byref(b), ctypes.byref(m))
            rows.append((a.value, b.value))
        return np.array(rows, dtype=np.int64).reshape(-1, 2)

    @property
    def holes(self):
        n = C.plc_nholes(self._ptr)
        return np.ctypeslib.as_array(C.plc_holes(self._ptr), (n, 3)).copy() if n else np.zeros((0, 3))

    @property
    def regions(self):
        rows = []
        attr, vol = ctypes.c_double(), ctypes.c_double()
        for r in range(C.plc_nregions(self._ptr)):
            p = C.plc_region(self._ptr, r, ctypes.byref(attr), ctypes.byref(vol))
            rows.append((p[0], p[1], p[2], attr.value, vol.value))
        return np.array(rows, dtype=np.float64).reshape(-1, 5)

    def write(self, path):
        """Writes the PLC as .poly, .smesh, .off or .node (by extension)."""
        self._ctx.check(C.plc_write(self._ctx.ptr, self._ptr, os.fsencode(path)))

    def tetrahedralize(self, **options):
        """cdt3.tetrahedralize(self, **options)."""
        return tetrahedralize(self, **options)

    def __repr__(self):
        return "<cdt3.PLC %s%d points, %d facets, %d segments, %d holes, %d regions>" % (
            (self.name + ": ") if self.name else "", C.plc_npoints(self._ptr),
            C.plc_nfacets(self._ptr), C.plc_nsegments(self._ptr), C.plc_nholes(self._ptr),
            C.plc_nregions(self._ptr))


def read(path):
    """Reads a PLC file (.node .poly .smesh .off .stl .ply .obj .mesh).
    Raises cdt3.InputError with "FILE:LINE: what" when it is malformed."""
    ctx = _Context()
    out = ctypes.c_void_p()
    ctx.check(C.plc_read(ctx.ptr, os.fsencode(path), ctypes.byref(out)))
    return PLC(None, _ctx=ctx, _ptr=out.value, name=os.fspath(path))


def _array(ptr, shape, dtype):
    n = int(np.prod(shape))
    if n == 0 or not ptr:
        return np.zeros(shape, dtype=dtype)
    return np.ctypeslib.as_array(ptr, (n,)).reshape(shape).astype(dtype, copy=True)


class Mesh:
    """The result of tetrahedralize: numpy copies of the library's mesh.

    points (n, 3) float64; point_kinds (n,) uint8 (0 input, 1 on a segment,
    2 on a facet, 3 interior; input points first, in input order, bit-identical);
    tets (t, 4) int64, positively oriented; regions (t,) float64 region
    attributes, or None when the PLC has no regions; faces (f, 3) int64 the
    subfaces, face_markers (f,) their facets' markers, face_facets (f,) their
    input facet ids (-1 on the hull); edges (e, 2), edge_markers (e,) the
    subsegments; stats: a dict (the JSON stats of `cdt3 mesh --stats`:
    points, Steiner points by kind, times in seconds, peak bytes, events);
    plc: the PLC it was made from; options: the options used."""

    def __init__(self, ctx, ptr, plc, options, stats):
        self._ctx, self._ptr, self.plc, self.options, self.stats = ctx, ptr, plc, options, stats
        n, t = C.mesh_npoints(ptr), C.mesh_ntets(ptr)
        nf, ne = C.mesh_nfaces(ptr), C.mesh_nedges(ptr)
        self.points = _array(C.mesh_points(ptr), (n, 3), np.float64)
        self.point_kinds = _array(C.mesh_point_kinds(ptr), (n,), np.uint8)
        self.tets = _array(C.mesh_tets(ptr), (t, 4), np.int64)
        regions = C.mesh_tet_regions(ptr)
        self.regions = _array(regions, (t,), np.float64) if regions else None
        self.faces = _array(C.mesh_faces(ptr), (nf, 3), np.int64)
        self.face_markers = _array(C.mesh_face_markers(ptr), (nf,), np.int32)
        self.face_facets = _array(C.mesh_face_facets(ptr), (nf,), np.int32)
        self.edges = _array(C.mesh_edges(ptr), (ne, 2), np.int64)
        self.edge_markers = _array(C.mesh_edge_markers(ptr), (ne,), np.int32)

    def __del__(self):
        _free_in(getattr(self, "_ctx", None), C.mesh_free if C else None, getattr(self, "_ptr", None))

    def write(self, prefix, formats=("tetgen",), zero_based=False):
        """Writes the mesh as the library does (`cdt3 mesh --format`): formats
        among "tetgen", "neigh", "vtu", "vtu-ascii", "mesh"; all files or none."""
        bits = {"tetgen": C.FMT_TETGEN, "neigh": C.FMT_NEIGH, "vtu": C.FMT_VTU,
                "vtu-ascii": C.FMT_VTU_ASCII, "mesh": C.FMT_MEDIT}
        if isinstance(formats, str):
            formats = [formats]
        mask = 0
        for f in formats:
            if f not in bits:
                raise UsageError("cdt3: unknown mesh format %r (one of %s)" % (f, ", ".join(bits)))
            mask |= bits[f]
        if zero_based:
            mask |= C.WRITE_ZERO_BASED
        self._ctx.check(C.mesh_write(self._ctx.ptr, self._ptr, os.fsencode(prefix), mask))

    def to_meshio(self):
        """A meshio.Mesh: cells "tetra" (cell data "region" when there are
        regions) and "triangle" (the subfaces; cell data "face_marker"), point
        data "kind"."""
        import meshio

        cells = [("tetra", self.tets), ("triangle", self.faces)]
        cell_data = {"face_marker": [np.zeros(len(self.tets), dtype=np.int32), self.face_markers]}
        if self.regions is not None:
            cell_data["region"] = [self.regions, np.zeros(len(self.faces))]
        return meshio.Mesh(self.points, cells, point_data={"kind": self.point_kinds},
                           cell_data=cell_data)

    def __repr__(self):
        return "<cdt3.Mesh %d points (%d Steiner), %d tets, %d subfaces>" % (
            len(self.points), int((self.point_kinds != 0).sum()), len(self.tets), len(self.faces))


def _stats_dict(st):
    events = {st.events[i].name.decode(): int(st.events[i].value) for i in range(st.nevents)}
    return {
        "points_in": st.points_in, "points_out": st.points_out, "tets": st.tets,
        "facets_in": st.facets_in, "facets_merged": st.facets_merged,
        "steiner": {"total": st.steiner_total, "segment": st.steiner_segment,
                    "facet": st.steiner_facet, "interior": st.steiner_interior},
        "time_s": {"prepare": st.time_prepare, "delaunay": st.time_delaunay, "segments": st.time_segments,
                   "facets": st.time_facets, "carve": st.time_carve, "total": st.time_total},
        "peak_bytes": st.peak_bytes, "events": events,
    }


def tetrahedralize(points, facets=None, holes=None, regions=None, *, merge_tol=1e-8, merge_angle=0.1, merge=True,
                   keep_hull=False, algo="new", seed=1, max_steiner=0, segments=None,
                   facet_markers=None, point_markers=None, log=None, progress=None):
    """The constrained Delaunay tetrahedralization of a PLC.

    points: (n, 3) coordinates, or a cdt3.PLC (then facets... must be None).
    facets: per facet one polygon (a list of point ids) or a list of polygons
      (the outline, plus segments (2 ids) or points (1 id) in the facet), or a
      dict {"polygons": [...], "holes": [[x, y, z], ...], "marker": m}; an
      (m, k) integer array is m polygons of k points (e.g. triangles).
    holes: volume hole points (h, 3). regions: (x, y, z, attribute) or
      (x, y, z, attribute, max_volume) rows; max_volume is ignored with a
      warning (cdt3 does no quality refinement).
    merge_tol: relative tolerance for merging adjacent nearly-coplanar facets;
      merge_angle: also merge two adjacent triangles within this many degrees
      of flat (TetGen's rule; 0: off) (merge=False never merges). keep_hull: keep the CDT of the convex hull
      (no carving). algo: "new" (Si 2008) or "classic" (the TetGen 1.4.2
      baseline). seed: every random choice. max_steiner: LimitError beyond
      this many Steiner points (0: no limit). log(level, line): receives the
      library's lines (0 warning, 1 info, 2 debug); default: warnings go to
      Python's warnings module. progress(phase, fraction): called at the start
      (0) and end (1) of each phase ("prepare", "delaunay", "segments",
      "facets", "carve") and about every 0.1 s within one; a true return
      cancels the run (cdt3.Cancelled).
    Returns a cdt3.Mesh. Raises cdt3.InputError (an invalid PLC),
    MeshingError, LimitError, UsageError with the library's message."""
    if isinstance(points, PLC):
        if facets is not None or holes is not None or regions is not None or segments is not None:
            raise UsageError("cdt3: tetrahedralize(plc) takes no facets, holes, regions or segments")
        plc = points
    else:
        plc = PLC(points, facets, holes, regions, segments=segments, facet_markers=facet_markers,
                  point_markers=point_markers)
    algos = {"new": C.ALGO_NEW, "classic": C.ALGO_CLASSIC}
    if algo not in algos:
        raise UsageError("cdt3: algo must be 'new' or 'classic', not %r" % (algo,))
    if merge_tol < 0 or seed < 0 or max_steiner < 0:
        raise UsageError("cdt3: merge_tol, seed and max_steiner must be >= 0")
    if not 0 <= merge_angle < 90:
        raise UsageError("cdt3: merge_angle must be in degrees from 0 to below 90")
    opt = C.Options()
    C.options_default(ctypes.byref(opt))
    opt.algo, opt.merge, opt.merge_tol = algos[algo], 1 if merge else 0, float(merge_tol)
    opt.merge_angle = float(merge_angle)
    opt.seed, opt.max_steiner, opt.keep_hull = int(seed), int(max_steiner), 1 if keep_hull else 0
    callback_error = []
    if progress is not None:
        def on_progress(_ud, phase, fraction):
            try:
                return 1 if progress(phase.decode(), fraction) else 0
            except BaseException as e:  # noqa: B902 -- re-raised after the run
                callback_error.append(e)
                return 1
        callback = C.PROGRESS_FN(on_progress)  # alive until the run ends
        opt.progress = callback
    ctx = plc._ctx
    saved = ctx.log
    if log is not None:
        ctx.log = log
    out, st = ctypes.c_void_p(), C.Stats()
    try:
        status = C.tetrahedralize(ctx.ptr, plc._ptr, ctypes.byref(opt), ctypes.byref(out), ctypes.byref(st))
        stats = _stats_dict(st)
        if callback_error:
            raise callback_error[0]
        ctx.check(status)
    finally:
        ctx.log = saved
    options = {"merge_tol": merge_tol, "merge_angle": merge_angle, "merge": merge, "keep_hull": keep_hull, "algo": algo,
               "seed": seed, "max_steiner": max_steiner}
    return Mesh(ctx, out.value, plc, options, stats)


class Certificate:
    """What cdt3-verify found. certified: True when every check held (a CDT
    of the PLC); held: the checks that held ("P", "V", "T", "S", "F", "D",
    "N", "R"); checks: per check its JSON record (result, violations, witness,
    counts); summary: the verifier's last line; report: its whole text
    output; exit_code: 0 certified, 1 a check failed, 3 an unreadable input or an
    invalid PLC;
    json: the whole certificate."""

    def __init__(self, exit_code, report, data):
        self.exit_code = exit_code
        self.report = report
        self.json = data or {}
        self.certified = bool(self.json.get("certified")) and exit_code == 0
        self.held = list(self.json.get("held", []))
        self.checks = dict(self.json.get("checks", {}))
        lines = [l for l in report.splitlines() if l.strip()]
        self.summary = lines[-1] if lines else ""

    def __bool__(self):
        return self.certified

    def __repr__(self):
        return "<cdt3.Certificate %s>" % self.summary


def verifier_path():
    """The cdt3-verify program: $CDT3_VERIFY, the copy installed with this
    package, or cdt3-verify on PATH (None when there is none)."""
    env = os.environ.get("CDT3_VERIFY")
    if env:
        return env
    bundled = os.path.join(C.BUNDLED_DIR, "cdt3-verify")
    if os.access(bundled, os.X_OK):
        return bundled
    return shutil.which("cdt3-verify")


def verify(plc, mesh, *, hull=None, merge_tol=None, merge_angle=None, threads=None, timeout=None):
    """Certifies with exact arithmetic that mesh is a CDT of plc, by running
    cdt3-verify on files in a temporary folder.

    plc: a cdt3.PLC or the path of a PLC file. mesh: a cdt3.Mesh (written with
    the mesher's claims) or the prefix of TetGen mesh files (PREFIX.node/.ele
    [/.face/.edge], any mesher's). hull: the mesh is the CDT of the convex hull
    (default: what the Mesh's run did). merge_tol, merge_angle: the
    facet-merge rules (default: the Mesh's, else 1e-8 and 0.1). Returns a cdt3.Certificate (False when a
    check failed); raises cdt3.Error when the verifier cannot run."""
    exe = verifier_path()
    if not exe:
        raise Error("cdt3: cdt3-verify not found (set CDT3_VERIFY or put it on PATH)")
    with tempfile.TemporaryDirectory(prefix="cdt3-verify-") as tmp:
        if isinstance(plc, PLC):
            plc_path = os.path.join(tmp, "in.poly")
            plc.write(plc_path)
        else:
            plc_path = os.fspath(plc)
        args = [exe, "--plc", plc_path]
        if isinstance(mesh, Mesh):
            prefix = os.path.join(tmp, "mesh")
            mesh.write(prefix)
            if hull is None:
                hull = bool(mesh.options.get("keep_hull")) or \
                    mesh.stats.get("events", {}).get("carve.no_volume", 0) == 1
            if merge_tol is None:
                merge_tol = mesh.options.get("merge_tol")
            if merge_angle is None:
                merge_angle = mesh.options.get("merge_angle")
        else:
            prefix = os.fspath(mesh)
        args.append(prefix)
        cert = os.path.join(tmp, "certificate.json")
        args += ["--json", cert]
        if hull:
            args.append("--hull")
        if merge_tol is not None:
            args += ["--merge-tol", repr(float(merge_tol))]
        if merge_angle is not None:
            args += ["--merge-angle", repr(float(merge_angle))]
        if threads is not None:
            args += ["--threads", str(int(threads))]
        run = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
        report = run.stdout.decode("utf-8", "replace")
        data = None
        if os.path.exists(cert):
            with open(cert) as f:
                data = json.load(f)
        if run.returncode not in (0, 1) or data is None:
            raise _ERRORS.get(run.returncode, Error)(
                "cdt3-verify exited %d: %s" % (run.returncode, report.strip().splitlines()[-1:]),
                run.returncode)
        return Certificate(run.returncode, report, data)
