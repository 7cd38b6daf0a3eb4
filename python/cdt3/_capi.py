"""ctypes declarations of libcdt3's public API (algo/include/cdt3.h).

The library is found, in order: $CDT3_LIBRARY (a path to libcdt3.so), the
copy installed with this package (cdt3/_lib/libcdt3.so.0), the system's
(ldconfig: a `cmake --install` of a BUILD_SHARED_LIBS=ON build).
"""
import ctypes
import ctypes.util
import os

_HERE = os.path.dirname(os.path.abspath(__file__))
BUNDLED_DIR = os.path.join(_HERE, "_lib")


def _load():
    tried = []
    env = os.environ.get("CDT3_LIBRARY")
    candidates = [env] if env else []
    candidates.append(os.path.join(BUNDLED_DIR, "libcdt3.so.0"))
    for path in candidates:
        tried.append(path)
        if os.path.exists(path):
            return ctypes.CDLL(path), path
    name = ctypes.util.find_library("cdt3")
    if name:
        return ctypes.CDLL(name), name
    tried.append("the system's libcdt3.so")
    raise ImportError("cdt3: libcdt3.so not found (tried %s); install the package with "
                      "`pip install ./python` from a cdt3 checkout, or set CDT3_LIBRARY"
                      % ", ".join(tried))


lib, LIBRARY_PATH = _load()

c_u32p = ctypes.POINTER(ctypes.c_uint32)
c_i32p = ctypes.POINTER(ctypes.c_int32)
c_dblp = ctypes.POINTER(ctypes.c_double)
c_u8p = ctypes.POINTER(ctypes.c_uint8)

ALGO_NEW, ALGO_CLASSIC = 0, 1
FMT_TETGEN, FMT_VTU, FMT_MEDIT, FMT_NEIGH, FMT_VTU_ASCII = 1, 2, 4, 8, 16
WRITE_ZERO_BASED = 256
NONE = 0xFFFFFFFF


class Event(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("value", ctypes.c_uint64)]


PROGRESS_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_double)
LOG_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p)


class Options(ctypes.Structure):
    _fields_ = [("algo", ctypes.c_int), ("merge", ctypes.c_int), ("merge_tol", ctypes.c_double),
                ("seed", ctypes.c_uint64), ("max_steiner", ctypes.c_uint64),
                ("keep_hull", ctypes.c_int), ("threads", ctypes.c_int),
                ("progress", PROGRESS_FN), ("progress_ud", ctypes.c_void_p), ("merge_angle", ctypes.c_double)]


class Stats(ctypes.Structure):
    _fields_ = [("points_in", ctypes.c_uint64), ("points_out", ctypes.c_uint64),
                ("tets", ctypes.c_uint64), ("steiner_total", ctypes.c_uint64),
                ("steiner_segment", ctypes.c_uint64), ("steiner_facet", ctypes.c_uint64),
                ("steiner_interior", ctypes.c_uint64), ("time_read", ctypes.c_double),
                ("time_prepare", ctypes.c_double), ("time_delaunay", ctypes.c_double), ("time_segments", ctypes.c_double),
                ("time_facets", ctypes.c_double), ("time_carve", ctypes.c_double),
                ("time_write", ctypes.c_double), ("time_total", ctypes.c_double),
                ("peak_bytes", ctypes.c_uint64), ("facets_in", ctypes.c_uint64),
                ("facets_merged", ctypes.c_uint64), ("nevents", ctypes.c_size_t),
                ("events", ctypes.POINTER(Event))]


def _fn(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


vp = ctypes.c_void_p
vpp = ctypes.POINTER(ctypes.c_void_p)
status = ctypes.c_int

ctx_new = _fn("cdt3_ctx_new", vp, vp, vp)
ctx_free = _fn("cdt3_ctx_free", None, vp)
ctx_error = _fn("cdt3_ctx_error", ctypes.c_char_p, vp)
ctx_set_log = _fn("cdt3_ctx_set_log", None, vp, LOG_FN, vp)
options_default = _fn("cdt3_options_default", None, ctypes.POINTER(Options))

plc_read = _fn("cdt3_plc_read", status, vp, ctypes.c_char_p, vpp)
plc_write = _fn("cdt3_plc_write", status, vp, vp, ctypes.c_char_p)
plc_free = _fn("cdt3_plc_free", None, vp)
plc_new = _fn("cdt3_plc_new", status, vp, vpp)
plc_add_point = _fn("cdt3_plc_add_point", status, vp, c_dblp, ctypes.c_int, c_u32p)
plc_add_facet = _fn("cdt3_plc_add_facet", status, vp, ctypes.c_uint32, c_u32p, c_u32p,
                    ctypes.c_uint32, c_dblp, ctypes.c_int, c_u32p)
plc_add_segment = _fn("cdt3_plc_add_segment", status, vp, ctypes.c_uint32, ctypes.c_uint32,
                      ctypes.c_int)
plc_add_hole = _fn("cdt3_plc_add_hole", status, vp, c_dblp)
plc_add_region = _fn("cdt3_plc_add_region", status, vp, c_dblp, ctypes.c_double, ctypes.c_double)
plc_npoints = _fn("cdt3_plc_npoints", ctypes.c_uint32, vp)
plc_points = _fn("cdt3_plc_points", c_dblp, vp)
plc_nfacets = _fn("cdt3_plc_nfacets", ctypes.c_uint32, vp)
plc_nsegments = _fn("cdt3_plc_nsegments", ctypes.c_uint32, vp)
plc_point_markers = _fn("cdt3_plc_point_markers", c_i32p, vp)
plc_facet_npolygons = _fn("cdt3_plc_facet_npolygons", ctypes.c_uint32, vp, ctypes.c_uint32)
plc_facet_marker = _fn("cdt3_plc_facet_marker", ctypes.c_int32, vp, ctypes.c_uint32)
plc_facet_nholes = _fn("cdt3_plc_facet_nholes", ctypes.c_uint32, vp, ctypes.c_uint32)
plc_facet_holes = _fn("cdt3_plc_facet_holes", c_dblp, vp, ctypes.c_uint32)
plc_facet_polygon = _fn("cdt3_plc_facet_polygon", c_u32p, vp, ctypes.c_uint32, ctypes.c_uint32,
                        c_u32p)
plc_segment = _fn("cdt3_plc_segment", None, vp, ctypes.c_uint32, c_u32p, c_u32p, c_i32p)
plc_nholes = _fn("cdt3_plc_nholes", ctypes.c_uint32, vp)
plc_holes = _fn("cdt3_plc_holes", c_dblp, vp)
plc_nregions = _fn("cdt3_plc_nregions", ctypes.c_uint32, vp)
plc_region = _fn("cdt3_plc_region", c_dblp, vp, ctypes.c_uint32, c_dblp, c_dblp)

tetrahedralize = _fn("cdt3_tetrahedralize", status, vp, vp, ctypes.POINTER(Options), vpp,
                     ctypes.POINTER(Stats))

mesh_npoints = _fn("cdt3_mesh_npoints", ctypes.c_uint32, vp)
mesh_points = _fn("cdt3_mesh_points", c_dblp, vp)
mesh_point_kinds = _fn("cdt3_mesh_point_kinds", c_u8p, vp)
mesh_ntets = _fn("cdt3_mesh_ntets", ctypes.c_uint32, vp)
mesh_tets = _fn("cdt3_mesh_tets", c_u32p, vp)
mesh_tet_regions = _fn("cdt3_mesh_tet_regions", c_dblp, vp)
mesh_nfaces = _fn("cdt3_mesh_nfaces", ctypes.c_uint32, vp)
mesh_faces = _fn("cdt3_mesh_faces", c_u32p, vp)
mesh_face_facets = _fn("cdt3_mesh_face_facets", c_i32p, vp)
mesh_face_markers = _fn("cdt3_mesh_face_markers", c_i32p, vp)
mesh_nedges = _fn("cdt3_mesh_nedges", ctypes.c_uint32, vp)
mesh_edges = _fn("cdt3_mesh_edges", c_u32p, vp)
mesh_edge_markers = _fn("cdt3_mesh_edge_markers", c_i32p, vp)
mesh_write = _fn("cdt3_mesh_write", status, vp, vp, ctypes.c_char_p, ctypes.c_uint)
mesh_read = _fn("cdt3_mesh_read", status, vp, ctypes.c_char_p, vpp)
mesh_free = _fn("cdt3_mesh_free", None, vp)
