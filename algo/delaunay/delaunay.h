/* delaunay.h -- the mutable tetrahedralization shared by phases 1-3.
 *
 * Phase 1 (dt_build) makes the Delaunay tetrahedralization of the points with
 * the symbolic perturbation of algo/predicates (so it is unique: the same set
 * of tets whatever the insertion order, seed or thread count). Phases 2 and 3
 * then edit the same object: dt_insert (Bowyer-Watson, optionally blocked by
 * constraint faces), dt_replace (swap a cavity's tets for a new set filling
 * it), per-face constraint bits, and edge / face look-ups through a
 * vertex -> tet map.
 *
 * ---- Data layout (flat arrays, no pointers between tets)
 *   points  xyz[3v..3v+2]; input points first (ids 0..n_input-1, input order),
 *           Steiner points after, in insertion order. Point ids never change.
 *   tets    vert[4t+i]  vertex i of tet t (DT_INF for the infinite vertex)
 *           adj[4t+i]   = 4u+j: tet u is across face i of t, and that face is
 *                       face j of u. Every face of a live tet has a neighbour
 *                       (ghost tets close the hull): no NULL neighbours.
 *           flags[t]    bits 0-3: face i is a constraint (subface); bits 4-7
 *                       are this module's scratch (always 0 between calls).
 *                       Allocated at the end of dt_build (NULL before).
 *   dead    slots on the free list have vert[4t..4t+3] == DT_NONE, adj[4t] =
 *           next free slot. DT_NONE == DT_INF, so test dt_is_dead before
 *           dt_is_ghost when scanning slots.
 *
 * ---- Tet numbering convention
 *
 *                 v3                 orient3d(v0, v1, v2, v3) > 0, i.e. v3 is on
 *                /|\                 the side of triangle v0 v1 v2 to which
 *               / | \                (v1-v0) x (v2-v0) points.
 *              /  |  \
 *            v0 . | . v2             Face i is the face opposite vertex i; its
 *              \  |  /               vertices in dt_face_vert[i] order see v_i
 *               \ | /                on their positive side:
 *                \|/                   face 0: v1 v3 v2    face 1: v0 v2 v3
 *                 v1                   face 2: v0 v3 v1    face 3: v0 v1 v2
 *
 *   (seen from inside the tet every face is listed counterclockwise, seen
 *   from outside clockwise). Ghost tets: vert[4t+3] == DT_INF always, and
 *   face 3 (v0 v1 v2) is a convex hull triangle listed so that
 *   orient3d(v0, v1, v2, x) > 0 for x beyond the hull (INF's side). Its
 *   neighbour across face 3 is the finite tet on that hull triangle.
 *
 * ---- Symbolic perturbation
 * Ties (five cospherical points, a point on a hull face's circle) are broken
 * by the points' ranks (pred_insphere_sos with the ranks as indices): the
 * point of larger rank is perturbed more. Any total order of the points is a
 * valid perturbation, and the rank is fixed for the whole life of T, so every
 * conflict test (dt_build, dt_insert in phases 2 and 3) decides ties the same
 * way; code outside this module that predicts or checks a tie must use
 * dt_rank too. Rank of input point v: rank[v] when set by dt_set_rank before
 * dt_build (a permutation of 0..ninput-1, e.g. plc_tiebreak_rank's
 * segment-aware order), else v. Steiner points (ids >= ninput) have rank =
 * id: after all input points, in insertion order.
 *   Which diagonal wins: four coplanar cocircular points abcd (quad with
 * diagonals ab, cd) get the diagonal NOT incident to the highest-ranked of
 * the four (that corner is lifted highest, so the edge through it is a
 * reflex ridge of the lifted surface); points off their plane do not matter
 * (their term of the expansion is the flat orient3d of the four).
 *
 * Status of the interface: everything declared here is implemented unless
 * its comment says "NOT IMPLEMENTED YET".
 */
#ifndef CDT3_DELAUNAY_H
#define CDT3_DELAUNAY_H

#include "core.h"
#include "predicates.h"

#include <stdint.h>

#define DT_INF UINT32_MAX  /* the infinite vertex of ghost tets */
#define DT_NONE UINT32_MAX /* no tet, no vertex */

/* Vertices of face i in the order described above. */
extern const uint8_t dt_face_vert[4][3];

typedef struct dt_tess {
  cdt3_ctx *ctx;
  /* points */
  uint32_t npoints, ninput;
  size_t cap_points;
  double *xyz;
  /* tets (slots 0..ntets-1, live or dead) */
  uint32_t ntets;
  size_t cap_tets;
  uint32_t *vert, *adj;
  uint8_t *flags;
  uint32_t free_head; /* DT_NONE when empty */
  uint32_t nfree;
  uint32_t nghost;    /* live ghost tets (= convex hull triangles) */
  /* vertex -> one live tet containing it (DT_NONE: not a vertex of the mesh);
   * NULL until dt_vmap_build, then kept up to date by every edit. */
  uint32_t *vtet;
  uint32_t last;      /* a live finite tet near the last edit: walks start here */
  /* duplicates met by dt_build: pairs (point, the vertex it coincides with) */
  uint32_t ndups;
  uint32_t *dups;
  /* input points dt_build leaves out (skip[v] != 0: merged into another
   * point by the caller); NULL: none. Owned by T, set by dt_set_skip. */
  uint8_t *skip;
  /* tie-break rank of each input point (ninput entries; NULL: rank = id).
   * Owned by T, set only by dt_set_rank before dt_build. */
  uint32_t *rank;
  /* internal: symbolic index per build slot during dt_build (NULL
   * otherwise); after a DT_LAYOUT_ANY build, the input id of each build slot
   * (the tets' vertex ids and xyz are by build slot until dt_export renames
   * them); the editing worker (scratch arrays, counters) */
  uint32_t *gid;
  uint32_t *relabel;
  double box_lo[3], box_hi[3]; /* bounding box of all points */
  double seps3, seps5;         /* static filter bounds for that box (pred_static_eps) */
  int threads;                 /* threads dt_build ran with (dt_export sorts with as many) */
  core_rng rng;
  struct dt_worker *w;
} dt_tess;

/* ---------------------------------------------------------------- lifetime */

/* Initialises T with a copy of the n points xyz (3 doubles each) as the input
 * points; no tets yet. seed drives every random choice (BRIO, walks). */
cdt3_status dt_init(dt_tess *T, cdt3_ctx *ctx, const double *xyz, uint32_t n, uint64_t seed);
/* Frees everything T owns (T itself is the caller's). */
void dt_free(dt_tess *T);
/* A deep copy of src (built or not) into dst (fresh: dt_free it): the same
 * points, ranks, tets in the same slots, free list, constraint bits and
 * vertex map, so that every later call behaves on dst as on src. */
cdt3_status dt_copy(const dt_tess *src, dt_tess *dst);
/* Sets the tie-break ranks of the input points (copied): rank must be a
 * permutation of 0..ninput-1; call before dt_build (no tets, no appended
 * points). CDT3_EFAIL (nothing changed) otherwise; CDT3_ELIMIT out of memory. */
cdt3_status dt_set_rank(dt_tess *T, const uint32_t *rank);
/* Leaves out the input points v with rep[v] != v (duplicates the caller
 * merged into point rep[v]): dt_build never inserts them, so they are never a
 * vertex; meeting a coincident point then is an internal error. Call before
 * dt_build. CDT3_EFAIL when already built, CDT3_ELIMIT out of memory. */
cdt3_status dt_set_skip(dt_tess *T, const uint32_t *rep);
/* The tie-break rank of point v (see "Symbolic perturbation" above). */
static inline uint32_t dt_rank(const dt_tess *T, uint32_t v) {
  return T->rank && v < T->ninput ? T->rank[v] : v;
}

/* ---------------------------------------------------------------- phase 1 */

/* Threads dt_build uses at most. */
#define DT_MAXTHREADS 64

/* Where the tets end up in T's slots (dt_build_opt.layout):
 *   DT_LAYOUT_INSERTION  as one thread's insertion leaves them (threads are
 *                        not used): the layout of earlier releases, which the
 *                        later phases' results on small inputs depend on;
 *   DT_LAYOUT_CANONICAL  canonical order and rotation (dt_canon.c), threads
 *                        used: vert and adj depend on the points, ranks and
 *                        seed only;
 *   DT_LAYOUT_ANY        whatever the threads leave, vertices still named
 *                        by insertion slot: T may only be exported (dt_export
 *                        sorts the tets and renames them) or freed. */
enum { DT_LAYOUT_INSERTION = 0, DT_LAYOUT_CANONICAL = 1, DT_LAYOUT_ANY = 2 };
/* The layout the pipeline asks for with n points: canonical (and threads)
 * from DT_CANONICAL_MIN points on, where parallel insertion pays. */
#define DT_CANONICAL_MIN 65536u
static inline int dt_layout_for(uint32_t n) {
  return n >= DT_CANONICAL_MIN ? DT_LAYOUT_CANONICAL : DT_LAYOUT_INSERTION;
}

typedef struct dt_build_opt {
  int threads;  /* >= 1 (at most DT_MAXTHREADS are used); the result does not depend on it */
  int layout;   /* DT_LAYOUT_* */
  int distinct; /* 1: the caller merged every duplicate (plc_point_reps): no two points
                   left in coincide, and meeting a coincident point is an internal error */
} dt_build_opt;

/* Delaunay tetrahedralization of all points of T (which has no tets yet)
 * but those dt_set_skip leaves out: BRIO rounds with Hilbert order inside
 * each, walk from the last new tet; with opt->threads > 1 (and a layout other
 * than DT_LAYOUT_INSERTION) the large rounds are inserted by that many POSIX
 * threads at once (dt_par.c). Without dt_set_skip, points that coincide with
 * an earlier one (in insertion order) are not inserted (recorded in T->dups
 * in that order, warned through core_log, event dt.duplicate_points). The
 * tets end as opt->layout says; with DT_LAYOUT_INSERTION or
 * DT_LAYOUT_CANONICAL every array of T is a function of the points, ranks,
 * skipped points and seed only, whatever the thread count. CDT3_EINPUT with a
 * clear message when fewer than 4 distinct points or all coplanar /
 * collinear (the input bounds no volume); CDT3_ECANCEL when the progress
 * callback asks to stop;
 * CDT3_ELIMIT when out of memory. Reports its events (dt.*, pred.*; the
 * counters of the walks and predicates depend on the threads) to the
 * context. opt may be NULL (one thread, DT_LAYOUT_INSERTION). */
cdt3_status dt_build(dt_tess *T, const dt_build_opt *opt);

/* ---------------------------------------------------------------- queries */

static inline int dt_is_ghost(const dt_tess *T, uint32_t t) { return T->vert[4 * t + 3] == DT_INF; }
static inline int dt_is_dead(const dt_tess *T, uint32_t t) { return T->vert[4 * t] == DT_NONE; }
static inline uint32_t dt_nbr(const dt_tess *T, uint32_t t, int i) { return T->adj[4 * t + i] >> 2; }
static inline int dt_nbr_face(const dt_tess *T, uint32_t t, int i) { return (int)(T->adj[4 * t + i] & 3); }
static inline const double *dt_point(const dt_tess *T, uint32_t v) { return T->xyz + 3 * (size_t)v; }
/* Local index (0..3) of vertex v in tet t, or -1. */
static inline int dt_local(const dt_tess *T, uint32_t t, uint32_t v) {
  const uint32_t *q = T->vert + 4 * t;
  return q[0] == v ? 0 : q[1] == v ? 1 : q[2] == v ? 2 : q[3] == v ? 3 : -1;
}
/* Live finite tets (live slots minus ghosts). */
static inline uint32_t dt_nfinite(const dt_tess *T) { return T->ntets - T->nfree - T->nghost; }

/* Builds (or rebuilds) the vertex -> tet map; afterwards every edit keeps it
 * up to date. CDT3_ELIMIT when out of memory. */
cdt3_status dt_vmap_build(dt_tess *T);

/* Finds a live tet containing the edge ab (a != b, finite vertex ids; needs the
 * vertex map). Returns 1 and *tet, local indices *ia, *ib; 0 if the edge is
 * not in the mesh. */
int dt_find_edge(dt_tess *T, uint32_t a, uint32_t b, uint32_t *tet, int *ia, int *ib);
/* Finds the face abc: returns 1 with *tet and *face (face index of *tet whose
 * vertices are {a,b,c}); 0 if absent. Needs the vertex map. */
int dt_find_face(dt_tess *T, uint32_t a, uint32_t b, uint32_t c, uint32_t *tet, int *face);
/* The tets around the edge (vert[4t+ia], vert[4t+ib]) of tet t, in rotational
 * order starting with t (ghosts included). Writes at most cap ids to out and
 * returns the ring's length (which may exceed cap: then call again). */
uint32_t dt_edge_ring(const dt_tess *T, uint32_t t, int ia, int ib, uint32_t *out, uint32_t cap);
/* The live tets containing vertex v (ghosts included), needs the vertex map.
 * Writes at most cap ids, returns the count (may exceed cap). */
uint32_t dt_vertex_star(dt_tess *T, uint32_t v, uint32_t *out, uint32_t cap);

/* ---------------------------------------------------------------- point location */

typedef enum dt_loc {
  DT_LOC_INSIDE = 0, /* p in the open tet */
  DT_LOC_FACE,       /* p in the open face *index of the tet */
  DT_LOC_EDGE,       /* p in the open edge (*index = local vertex a, *index2 = b) */
  DT_LOC_VERTEX,     /* p is vertex *index of the tet (bit-identical coordinates) */
  DT_LOC_OUTSIDE     /* p beyond the hull: *tet is a ghost whose hull face sees p */
} dt_loc;
/* Locates p by a visibility walk from hint (DT_NONE: the last edited tet). */
dt_loc dt_locate(dt_tess *T, const double p[3], uint32_t hint, uint32_t *tet, int *index,
                 int *index2);

/* ---------------------------------------------------------------- editing */

/* Constraint bit of face i of tet t; setting it marks both sides. */
static inline int dt_constraint(const dt_tess *T, uint32_t t, int i) { return (T->flags[t] >> i) & 1; }
void dt_set_constraint(dt_tess *T, uint32_t t, int i, int on);

/* Optional cavity blocker: return non-zero when the cavity must not grow
 * across face i of tet t (t inside the cavity). */
typedef int (*dt_block_fn)(void *ud, const dt_tess *T, uint32_t t, int i);

typedef struct dt_insert_opt {
  uint32_t hint;       /* tet to start the walk from; DT_NONE: the last edited */
  int respect_flags;   /* do not grow across faces whose constraint bit is set */
  dt_block_fn block;   /* and not across faces this returns non-zero for (may be NULL) */
  void *block_ud;
} dt_insert_opt;

typedef struct dt_insert_res {
  uint32_t vid;          /* id of the new point (DT_NONE when a duplicate) */
  uint32_t duplicate_of; /* the vertex p coincides with, or DT_NONE */
  uint32_t removed, created; /* tets of the cavity and of its retriangulation */
  int shrunk;            /* the cavity was shrunk to keep it star-shaped (blocked) */
} dt_insert_res;

/* Appends p as a new point and inserts it by Bowyer-Watson: the cavity is the
 * connected set of tets (perturbed-)in conflict with p reachable from the tet
 * containing p without crossing blocked faces; it is then shrunk until every
 * boundary face is strictly visible from p, and replaced by the cone from p.
 * Without blocking the result stays Delaunay. Constraint bits on the cavity
 * boundary are kept; new faces through p have none (the caller marks split
 * subfaces again). If p coincides with a vertex nothing changes and
 * res->duplicate_of says which. CDT3_EFAIL (nothing changed) when p lies on a
 * blocked face of the tet containing it (unmark the faces p splits first).
 * Keeps the vertex map up to date when present. opt may be NULL. */
cdt3_status dt_insert(dt_tess *T, const double p[3], const dt_insert_opt *opt,
                      dt_insert_res *res);

/* Appends a point without inserting it (phase 3 builds cavities itself);
 * returns its id in *vid. */
cdt3_status dt_append_point(dt_tess *T, const double p[3], uint32_t *vid);

/* Replaces the nold live tets old[] (their union is the cavity) by nnew tets
 * with vertices newv[4k..4k+3] (positively oriented; ghosts with DT_INF last),
 * which must fill the same cavity: every boundary face of the cavity is
 * exactly one new face, and every other new face is shared by exactly two new
 * tets. Checked (exact orientation of each new finite tet, face matching);
 * on any violation CDT3_EFAIL and nothing changes. Constraint bits on the
 * cavity boundary are kept; newflags (NULL: none) gives bits for new faces
 * (an internal face is a constraint if either side says so). The new tets'
 * ids are written to newids (may be NULL). Keeps the vertex map up to date;
 * a vertex strictly inside the cavity that no new tet uses stops being a mesh
 * vertex (vtet DT_NONE). */
cdt3_status dt_replace(dt_tess *T, const uint32_t *old, uint32_t nold, const uint32_t *newv,
                       uint32_t nnew, const uint8_t *newflags, uint32_t *newids);

/* ---------------------------------------------------------------- output */

/* Moves the tetrahedralization into a new output mesh and empties T (which
 * still must be freed): every input point in order (CDT3_POINT_INPUT), then
 * Steiner points (kind given by kinds[v - ninput], or CDT3_POINT_INTERIOR when
 * kinds is NULL); all finite tets; with hull_faces the convex hull triangles
 * as faces (facet -1, marker 0); tets and faces in canonical order and
 * rotation (dt_canon.c), so the mesh does not depend on T's layout. Frees T's
 * arrays on the way so the peak stays near the tetrahedralization's own. */
cdt3_status dt_export(dt_tess *T, const uint8_t *kinds, int hull_faces, const int32_t *markers,
                      cdt3_mesh **out);

/* Reports T's counters as events (dt.*, pred.*); dt_build does it itself. */
void dt_report(dt_tess *T);

#endif
