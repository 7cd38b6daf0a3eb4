/* cdt3.h -- public API of libcdt3: constrained Delaunay tetrahedralization of
 * 3D piecewise linear complexes (PLCs).
 *
 * Conventions:
 *  - Every function that can fail returns a cdt3_status; on failure the context
 *    holds a one-line message (cdt3_ctx_error), for input errors of the form
 *    "FILE:LINE: what is wrong". The library never exits and has no globals.
 *  - Objects (cdt3_plc, cdt3_mesh) belong to the context that made them and use
 *    its allocator; free them before the context.
 *  - Indices are 0-based in memory whatever the file said.
 */
#ifndef CDT3_H
#define CDT3_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CDT3_VERSION_MAJOR 0
#define CDT3_VERSION_MINOR 1
#define CDT3_VERSION_PATCH 0
#define CDT3_VERSION_STRING "0.1.0"

/* Status codes double as the CLI's exit codes (cdt3_exit_code: CDT3_ENOMEM
 * exits with 4, a resource limit, like CDT3_ELIMIT). */
typedef enum cdt3_status {
  CDT3_OK = 0,      /* done */
  CDT3_EFAIL = 1,   /* meshing failed (or a phase is not implemented) */
  CDT3_EUSAGE = 2,  /* bad arguments or options */
  CDT3_EINPUT = 3,  /* bad input file: unreadable, malformed, or an invalid PLC */
  CDT3_ELIMIT = 4,  /* a resource limit: size overflow, --max-steiner */
  CDT3_EIO = 5,     /* an output file could not be written */
  CDT3_ECANCEL = 6, /* the progress callback asked to stop (cdt3_options.progress): no output */
  CDT3_ENOMEM = 7   /* out of memory (the allocator returned NULL); exit code 4 */
} cdt3_status;

/* The CLI's exit code of a status: the status itself, 4 for CDT3_ENOMEM. */
int cdt3_exit_code(cdt3_status s);

/* Pluggable allocator, Lua style: alloc(ud, NULL, 0, n) allocates, alloc(ud, p,
 * old, n) resizes, alloc(ud, p, old, 0) frees and returns NULL. Must return NULL
 * on failure and leave p untouched. With cdt3_options.threads > 1 it may be
 * called from threads the library starts, but never from two at once. */
typedef void *(*cdt3_alloc_fn)(void *ud, void *ptr, size_t old_size, size_t new_size);

typedef struct cdt3_ctx cdt3_ctx;
typedef struct cdt3_plc cdt3_plc;
typedef struct cdt3_mesh cdt3_mesh;

/* ---------------------------------------------------------------- context */

/* New context using alloc/ud (alloc NULL = the C library's malloc). NULL when
 * even the context cannot be allocated. */
cdt3_ctx *cdt3_ctx_new(cdt3_alloc_fn alloc, void *ud);
/* Frees the context; every object it made must already be freed. */
void cdt3_ctx_free(cdt3_ctx *ctx);
/* The message of the last failure ("" if none); valid until the next call. */
const char *cdt3_ctx_error(const cdt3_ctx *ctx);
/* Bytes currently allocated through ctx, and the peak since creation or reset. */
size_t cdt3_ctx_bytes(const cdt3_ctx *ctx);
size_t cdt3_ctx_peak_bytes(const cdt3_ctx *ctx);
void cdt3_ctx_reset_peak(cdt3_ctx *ctx);
/* Optional sink for warnings and progress lines; default: none. Level 0: a
 * warning; 1: info, one line per phase of cdt3_tetrahedralize as it ends
 * ("delaunay: 0.812 s") and notes such as a retried phase; 2: debug detail
 * (many lines per phase). */
typedef void (*cdt3_log_fn)(void *ud, int level, const char *line);
void cdt3_ctx_set_log(cdt3_ctx *ctx, cdt3_log_fn fn, void *ud);
/* Optional observer of the temporary files the writers create next to their
 * targets: fn(ud, template, 2) just before one is created (its name will be
 * template with the trailing XXXXXX replaced), then fn(ud, path, 1) once it
 * exists or fn(ud, template, 3) when it could not be created; fn(ud, path, 0)
 * once it has been renamed into place or removed. A program that may be
 * interrupted (a signal handler) keeps the list and removes what is left,
 * holding its signals from 2 until it has the name (1 or 3), so that no
 * temporary exists unlisted; default: none. */
typedef void (*cdt3_tmpfile_fn)(void *ud, const char *path, int created);
void cdt3_ctx_set_tmpfile_hook(cdt3_ctx *ctx, cdt3_tmpfile_fn fn, void *ud);
/* Monotonic clock in seconds (for timing phases around library calls). */
double cdt3_seconds(void);

/* ---------------------------------------------------------------- options */

typedef enum cdt3_algo { CDT3_ALGO_NEW = 0, CDT3_ALGO_CLASSIC = 1 } cdt3_algo;

/* Progress of cdt3_tetrahedralize, on the calling thread: at the start of
 * each phase (fraction 0), now and then within it (fraction in [0, 1): an
 * estimate of that phase's work done, not decreasing within the phase; at
 * most about 10 calls a second) and at its end (1). Phases, in order:
 * "prepare" (checks, facet merging, facet triangulations), "delaunay",
 * "segments", "facets", "carve"; a points-only input has "delaunay" alone; a
 * facet recovery retried from the input repeats them. A nonzero return
 * cancels the run there: cdt3_tetrahedralize returns CDT3_ECANCEL with *out
 * NULL (within "prepare" and "carve" there are no calls: a cancel waits for
 * their end). The callback must not call into the same context. */
typedef int (*cdt3_progress_fn)(void *ud, const char *phase, double fraction);

typedef struct cdt3_options {
  cdt3_algo algo;        /* default CDT3_ALGO_NEW */
  int merge;             /* merge adjacent nearly-coplanar facets; default 1 */
  double merge_tol;      /* relative coplanarity tolerance for merging; default 1e-8 */
  uint64_t seed;         /* seed of every random choice; default 1 */
  uint64_t max_steiner;  /* stop with CDT3_ELIMIT beyond this many Steiner points; 0 = no limit */
  int keep_hull;         /* keep the CDT of the convex hull (no carving); default 0 */
  int threads;           /* threads the library may use (POSIX threads, in the Delaunay phase
                            of points-only inputs and of inputs of 65536 points or more);
                            results do not depend on it; default 1 */
  cdt3_progress_fn progress; /* progress and cancellation (above); default NULL: none */
  void *progress_ud;         /* passed to progress */
  double merge_angle;    /* degrees: also merge two triangular facets whose dihedral angle at their
                            common segment is within this of flat (TetGen's rule); 0 = off;
                            default 0.1 (cdt3 mesh --help says why) */
} cdt3_options;

void cdt3_options_default(cdt3_options *opt);

/* ---------------------------------------------------------------- PLC */

/* Reads a PLC; the format comes from the extension: .node .poly .smesh .off
 * .stl .ply .obj .mesh. On error *out is NULL and the message is "FILE:LINE: what". */
cdt3_status cdt3_plc_read(cdt3_ctx *ctx, const char *path, cdt3_plc **out);
/* The file the points were read from when it is not the PLC's own file (a
 * .poly or .smesh listing no points takes them from the .node beside it),
 * else NULL. */
const char *cdt3_plc_points_file(const cdt3_plc *plc);
/* Writes a PLC as .poly, .smesh, .off or .node (by extension), atomically:
 * a temporary file renamed on success, so no partial file is ever left. A
 * target that is not a regular file (a device, a FIFO, "-" for standard
 * output) is written in place instead; a symbolic link is written through. */
cdt3_status cdt3_plc_write(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path);
void cdt3_plc_free(cdt3_plc *plc);

/* Building a PLC in memory. Point and facet ids are returned in order from 0. */
cdt3_status cdt3_plc_new(cdt3_ctx *ctx, cdt3_plc **out);
cdt3_status cdt3_plc_add_point(cdt3_plc *plc, const double xyz[3], int marker, uint32_t *id);
/* A facet of npolys polygons; polygon i has sizes[i] vertices (>= 1: 1 is an
 * isolated point in the facet, 2 a segment in it), listed in verts one after
 * another. nholes points (3 doubles each) mark holes in the facet's plane. */
cdt3_status cdt3_plc_add_facet(cdt3_plc *plc, uint32_t npolys, const uint32_t *sizes,
                               const uint32_t *verts, uint32_t nholes, const double *holes,
                               int marker, uint32_t *id);
/* An explicit segment (an edge constraint that is not a facet boundary). */
cdt3_status cdt3_plc_add_segment(cdt3_plc *plc, uint32_t a, uint32_t b, int marker);
cdt3_status cdt3_plc_add_hole(cdt3_plc *plc, const double xyz[3]);
/* A region point with its attribute. max_volume (> 0) is kept for the PLC
 * writers, but cdt3 does no quality refinement: cdt3_tetrahedralize warns
 * that it ignores it (event plc.region_max_volume_ignored). */
cdt3_status cdt3_plc_add_region(cdt3_plc *plc, const double xyz[3], double attribute,
                                double max_volume);

uint32_t cdt3_plc_npoints(const cdt3_plc *plc);
const double *cdt3_plc_points(const cdt3_plc *plc); /* 3 doubles per point */
uint32_t cdt3_plc_nfacets(const cdt3_plc *plc);
uint32_t cdt3_plc_nsegments(const cdt3_plc *plc);   /* explicit segments only */
/* npoints markers, or NULL when every point's marker is 0 (no array is kept
 * then, as TetGen leaves pointmarkerlist NULL). */
const int32_t *cdt3_plc_point_markers(const cdt3_plc *plc);
/* Facet f: its number of polygons, marker and hole points (3 doubles each). */
uint32_t cdt3_plc_facet_npolygons(const cdt3_plc *plc, uint32_t f);
int32_t cdt3_plc_facet_marker(const cdt3_plc *plc, uint32_t f);
uint32_t cdt3_plc_facet_nholes(const cdt3_plc *plc, uint32_t f);
const double *cdt3_plc_facet_holes(const cdt3_plc *plc, uint32_t f);
/* Polygon i of facet f: *n vertex ids (1 = a point in the facet, 2 = a segment). */
const uint32_t *cdt3_plc_facet_polygon(const cdt3_plc *plc, uint32_t f, uint32_t i, uint32_t *n);
/* Explicit segment s: endpoints and marker. */
void cdt3_plc_segment(const cdt3_plc *plc, uint32_t s, uint32_t *a, uint32_t *b, int32_t *marker);
uint32_t cdt3_plc_nholes(const cdt3_plc *plc);      /* volume holes */
const double *cdt3_plc_holes(const cdt3_plc *plc);
uint32_t cdt3_plc_nregions(const cdt3_plc *plc);
/* Region r: point, attribute, maximum volume (<= 0: none). */
const double *cdt3_plc_region(const cdt3_plc *plc, uint32_t r, double *attribute,
                              double *max_volume);

/* ---------------------------------------------------------------- meshing */

typedef struct cdt3_event {
  const char *name; /* "module.what", e.g. "segments.missing_initially" */
  uint64_t value;
} cdt3_event;

/* What a run did. Times in seconds; absent work is 0. */
typedef struct cdt3_stats {
  uint64_t points_in, points_out, tets;
  uint64_t steiner_total, steiner_segment, steiner_facet, steiner_interior;
  double time_read, time_prepare, time_delaunay, time_segments, time_facets, time_carve,
      time_write, time_total; /* prepare: validity checks, merging, the facets' 2D CDTs */
  uint64_t peak_bytes;
  uint64_t facets_in, facets_merged; /* facets before merging, and after */
  size_t nevents;                    /* counters, sorted by name */
  const cdt3_event *events;          /* owned by the context; valid until its next run */
} cdt3_stats;

/* Tetrahedralizes plc (it is not changed). On success *out is the mesh. The
 * stats, when given, are filled on success and on failure alike. */
cdt3_status cdt3_tetrahedralize(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt,
                                cdt3_mesh **out, cdt3_stats *stats);

/* ---------------------------------------------------------------- mesh */

typedef enum cdt3_point_kind {
  CDT3_POINT_INPUT = 0,   /* an input vertex (these come first, in input order) */
  CDT3_POINT_SEGMENT = 1, /* a Steiner point on a segment */
  CDT3_POINT_FACET = 2,   /* a Steiner point on a facet */
  CDT3_POINT_INTERIOR = 3 /* a Steiner point in a volume */
} cdt3_point_kind;

#define CDT3_NONE UINT32_MAX

uint32_t cdt3_mesh_npoints(const cdt3_mesh *m);
const double *cdt3_mesh_points(const cdt3_mesh *m);   /* 3 doubles per point */
const uint8_t *cdt3_mesh_point_kinds(const cdt3_mesh *m);
/* The mesher's claim of what each point was put on, 2 per point: for a
 * CDT3_POINT_SEGMENT point the input segment's endpoints (input point ids, as
 * the PLC's segments are pairs of points), for a CDT3_POINT_FACET point the
 * input facet id in [0] (for facets merged with others: an input facet of the
 * merged group, its lowest id) and CDT3_NONE in [1]; CDT3_NONE otherwise.
 * Together with cdt3_mesh_face_facets these are the claims the verifier
 * checks (written as PREFIX.claims, docs/formats.md). NULL when the mesh was
 * not made by cdt3_tetrahedralize (read from files). */
const uint32_t *cdt3_mesh_point_carriers(const cdt3_mesh *m);
/* The facet merging the mesher did, part of its claims: per input facet the
 * lowest input facet of the merged facet it belongs to (itself when it was not
 * merged; CDT3_NONE for a facet of fewer than 3 vertices per polygon, which
 * adds only segments), *nfacets entries. NULL (and *nfacets = 0) when the mesh
 * has no claims. */
const uint32_t *cdt3_mesh_facet_groups(const cdt3_mesh *m, uint32_t *nfacets);
uint32_t cdt3_mesh_ntets(const cdt3_mesh *m);
const uint32_t *cdt3_mesh_tets(const cdt3_mesh *m);   /* 4 per tet, positively oriented */
const double *cdt3_mesh_tet_regions(const cdt3_mesh *m); /* region attribute per tet, or NULL */
uint32_t cdt3_mesh_nfaces(const cdt3_mesh *m);        /* subfaces (constraint triangles) */
const uint32_t *cdt3_mesh_faces(const cdt3_mesh *m);  /* 3 per face */
const int32_t *cdt3_mesh_face_facets(const cdt3_mesh *m); /* input facet id per face, -1: hull */
const int32_t *cdt3_mesh_face_markers(const cdt3_mesh *m); /* that facet's marker (0 on hull) */
uint32_t cdt3_mesh_nedges(const cdt3_mesh *m);        /* subsegments */
const uint32_t *cdt3_mesh_edges(const cdt3_mesh *m);  /* 2 per edge */
const int32_t *cdt3_mesh_edge_markers(const cdt3_mesh *m); /* marker of the segment it lies on */

enum {
  CDT3_FMT_TETGEN = 1,     /* PREFIX.node .ele .face .edge, with PREFIX.claims when the
                              mesh has claims (cdt3_mesh_point_carriers) */
  CDT3_FMT_VTU = 2,        /* PREFIX.vtu (tets) and PREFIX.face.vtu (subfaces, markers):
                              binary, zlib-compressed, as VTK writes */
  CDT3_FMT_MEDIT = 4,      /* PREFIX.mesh */
  CDT3_FMT_NEIGH = 8,      /* PREFIX.neigh (TetGen): the neighbours of each tet */
  CDT3_FMT_VTU_ASCII = 16, /* the two .vtu files as ASCII (instead of CDT3_FMT_VTU) */
  CDT3_WRITE_ZERO_BASED = 256 /* not a file: TetGen files number from 0 (TetGen -z) */
};
/* Writes the files that formats names (an OR of the values above); every file
 * first under a temporary name, renamed only when all were written
 * (targets that are not regular files: in place, see cdt3_plc_write).
 * CDT3_EUSAGE for no format, an unknown bit, or both VTU and VTU_ASCII. */
cdt3_status cdt3_mesh_write(cdt3_ctx *ctx, const cdt3_mesh *m, const char *prefix,
                            unsigned formats);
/* Reads a TetGen mesh PREFIX.node/.ele[/.face/.edge] (for tests and tools). */
cdt3_status cdt3_mesh_read(cdt3_ctx *ctx, const char *prefix, cdt3_mesh **out);
void cdt3_mesh_free(cdt3_mesh *m);

/* Writes the stats as JSON (schema in docs/formats.md) to path, atomically
 * (as cdt3_plc_write). */
cdt3_status cdt3_stats_write_json(cdt3_ctx *ctx, const cdt3_stats *st, const char *path,
                                  const char *input, cdt3_algo algo, cdt3_status status,
                                  const char *message);

#ifdef __cplusplus
}
#endif
#endif
