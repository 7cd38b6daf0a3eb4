/* cdt2d.h -- constrained Delaunay triangulation of one facet (internal).
 *
 * A facet (a merged facet of plc_prep: polygons with holes, vertices possibly
 * a little off one plane) is projected on the coordinate plane where its
 * Newell normal has its largest component: the 2D coordinates are two of the
 * 3D coordinates, copied, so orient2d/incircle on them are exact statements
 * about the real coordinates' projection. Kept axes are ordered so that
 * counterclockwise in 2D agrees with the normal.
 *
 * Structure (Triangle/HXT style, flat arrays):
 *   vertices  local ids; 0, 1, 2 are the corners of an enclosing triangle
 *             (glob = PLC_NONE), so there is no hull case; glob[v] is the
 *             vertex's global id (input representative or Steiner point id of
 *             the 3D mesh) and uv[2v..] its projection.
 *   triangles tv[3t+i] counterclockwise; tn[3t+i] = 3t'+j, the neighbour
 *             across the edge opposite corner i and its corner opposite that
 *             edge; tf[t]: FCT_CON0 << i when the edge opposite corner i is a
 *             constraint (a subsegment), FCT_IN when t is in the facet's region,
 *             FCT_DEAD for a free slot.
 * Circles are those of the 3D tetrahedralization: four vertices that are
 * exactly coplanar in 3D are tested by the in-plane circle of their 3D points
 * (pred_incircle3d: a sphere through three of them meets their plane in that
 * circle), others by the projected circle; a tie (cocircular) is broken as
 * the 3D symbolic perturbation breaks it (delaunay.h): by the points' ranks
 * (pp->rank for input points, the id for Steiner points), the quadrilateral's
 * diagonal not incident to the highest-ranked corner winning. So an exactly
 * planar facet's triangulation is the one its points' Delaunay
 * tetrahedralization has.
 * Invariants after every call that returns CDT3_OK: a triangulation of the
 * enclosing triangle; every subsegment of the facet's segments is a
 * constrained edge; every other edge inside the region is locally Delaunay
 * (no vertex inside the circumcircle of its neighbour, ties broken as above),
 * hence the region's triangles are a constrained Delaunay triangulation of the
 * region; FCT_IN marks the region: for a facet of one input facet, the
 * triangles enclosed by constraints minus those reachable from a hole point
 * without crossing a constraint; for a merged facet, the union of its
 * members' regions (members around an opening do not cover the opening).
 *
 * Folding: a strongly warped facet can fold in projection. Any projected
 * degeneracy that is not a 3D one (two vertices on one projected point, a
 * vertex on a projected segment, two projected segments crossing) is reported
 * as "NAME:LINE: facet F folds when projected ...": CDT3_EINPUT while the
 * facet has input points only (the input facet is no simple polygon in its
 * plane), else CDT3_EFAIL. The 3D degeneracies are excluded beforehand by
 * plc_check_segments.
 */
#ifndef CDT3_CDT2D_H
#define CDT3_CDT2D_H

#include "prep.h"

enum { FCT_CON0 = 1, FCT_IN = 8, FCT_DEAD = 16, FCT_MARK = 32 };

typedef struct fct_cdt {
  cdt3_ctx *ctx;
  const plc_prep *pp;
  uint32_t facet;   /* merged facet id */
  int axis;         /* dropped coordinate */
  int ku, kv;       /* kept coordinates, in 2D order */
  double normal[3]; /* the facet's Newell normal */
  uint32_t nholes;  /* hole points (not owned), used while building */
  const double *holes;

  uint32_t nv;
  size_t cap_v;
  uint32_t *glob;   /* nv */
  double *uv;       /* 2 nv */
  double *xyz;      /* 3 nv: the 3D coordinates (0 for the frame corners) */
  uint32_t *vcorner; /* nv: a corner 3t+i with tv[3t+i] == v */

  uint32_t nt;      /* triangle slots in use (live and free) */
  size_t cap_t;
  uint32_t *tv, *tn;
  uint8_t *tf;
  uint32_t free_head; /* free slots chained through tn[3t]; PLC_NONE ends */
  uint32_t nlive;

  uint32_t *hkey, *hval; /* global -> local, open addressing, PLC_NONE = empty */
  size_t hcap, hn;

  core_rng rng;     /* for the stochastic walk; seeded from the run seed and facet id */
  uint32_t last;    /* a live triangle to start walks from */
  struct fct_ws *ws; /* scratch of the updates (cdt2d.c), maybe shared */
  int ws_owned;
} fct_cdt;

/* Scratch space of CDT operations; one may serve many CDTs (not at once). */
typedef struct fct_ws fct_ws;
fct_ws *fct_ws_new(cdt3_ctx *ctx);
void fct_ws_free(fct_ws *w);

/* Builds the CDT of merged facet f of pp (points pp->plc->xyz): vertices,
 * constraints (the facet's segments), region. Call after plc_check_segments.
 * ws: scratch to use (kept, not owned; must outlive the CDT), or NULL to
 * allocate its own. CDT3_EFAIL naming the facet when the projection folds.
 * On failure *out is NULL. A facet needs at least one polygon of >= 3
 * vertices (plc_prep guarantees it). */
cdt3_status fct_cdt_build(const plc_prep *pp, uint32_t f, uint64_t seed, fct_ws *ws,
                          fct_cdt **out);
void fct_cdt_free(fct_cdt *c);

/* Local id of global vertex g, or PLC_NONE. */
uint32_t fct_cdt_local(const fct_cdt *c, uint32_t g);
/* The circle test the triangulation is Delaunay under (see above): +1 when
 * local vertex q is inside the circumcircle of the counterclockwise triangle
 * (a, b, cc) of local ids, -1 when outside; never 0 (ties are broken). An
 * unconstrained edge is locally Delaunay when the apex across it tests -1
 * against the triangle on either side. */
int fct_cdt_incircle(const fct_cdt *c, uint32_t a, uint32_t b, uint32_t cc, uint32_t q);
/* Finds edge {ga, gb} (global ids): 1 and *corner = a corner 3t+i whose
 * opposite edge it is, or 0. */
int fct_cdt_find_edge(const fct_cdt *c, uint32_t ga, uint32_t gb, uint32_t *corner);
/* 1 when {ga, gb} is a constrained edge (a subsegment). */
int fct_cdt_is_constrained(const fct_cdt *c, uint32_t ga, uint32_t gb);

/* Splits the edge {ga, gb} (constrained or not) at a new vertex gq with 3D
 * coordinates q (which need not lie exactly on the edge: Steiner points are
 * rounded). A constrained edge becomes the two constrained edges {ga,gq},
 * {gq,gb}; the triangulation is made constrained Delaunay again (Bowyer-
 * Watson cavity that never crosses a constraint). CDT3_EFAIL when the edge is
 * missing or the new point cannot be placed without folding. */
cdt3_status fct_cdt_split_edge(fct_cdt *c, uint32_t ga, uint32_t gb, uint32_t gq, const double *q);
/* Inserts a new vertex gq at q anywhere in the enclosing triangle (a point on
 * a constrained edge splits it). Region flags are inherited. CDT3_EFAIL when
 * q projects onto an existing vertex. */
cdt3_status fct_cdt_insert(fct_cdt *c, uint32_t gq, const double *q);

/* Finds triangle {ga, gb, gc} (global ids): 1 and *t its slot, or 0. */
int fct_cdt_find_tri(const fct_cdt *c, uint32_t ga, uint32_t gb, uint32_t gc, uint32_t *t);
/* Flips the unconstrained edge opposite corner `corner` (3t+i) when its two
 * triangles form a strictly convex quadrilateral in the projection (phase 3's
 * REMESHREGION may use this to match the tetrahedralization's faces). The
 * result need not be Delaunay; the caller restores what it needs. CDT3_EFAIL
 * (nothing changed) for a constrained edge or a non-convex quadrilateral. */
cdt3_status fct_cdt_flip(fct_cdt *c, uint32_t corner);

/* Triangles of the region as global ids, appended to *tri (3 per triangle,
 * counterclockwise in the projection); *n counts triangles. The array grows
 * with core_grow (*cap in triangles). */
cdt3_status fct_cdt_region(const fct_cdt *c, uint32_t **tri, size_t *n, size_t *cap);

/* The message prefix "NAME:LINE: facet F" of facet f (ids as in the file). */
const char *fct_name(const plc_prep *pp, uint32_t f, char *buf, size_t n);

/* All facets' CDTs of a prepared PLC. A facet that is a single triangle
 * (one polygon of 3 vertices, no hole point) gets no CDT until it is first
 * needed (fct_set_get): in a triangle soup most never are. The splits of a
 * deferred CDT's edges (fct_set_split_edge) are recorded and replayed, in
 * their order, when it is built: the same operations on the same start, so
 * the same triangulation as if it had been built at the first split, while
 * the phase that splits holds 40 bytes a split instead of a CDT a facet. */
typedef struct fct_pend {
  uint32_t ga, gb, gq, next; /* next: the facet's next recorded split, PLC_NONE */
  double q[3];
} fct_pend;

typedef struct fct_set {
  cdt3_ctx *ctx;
  const plc_prep *pp;
  uint64_t seed;
  uint32_t n;
  fct_cdt **cdt; /* n, one per merged facet; NULL for a plain triangle not yet needed */
  fct_ws *ws;    /* shared by all */
  fct_pend *pend; /* recorded splits of deferred CDTs, in order */
  size_t npend, cap_pend;
  uint32_t *pend_head, *pend_tail; /* n each once a split is recorded: a facet's first, last; PLC_NONE */
} fct_set;

/* Builds every facet's CDT (fct_cdt_build; plain triangles lazily) and then
 * runs plc_check_facets on their region triangles. A merged facet whose CDT
 * folds marks its input facets in pp->unsafe: PLC_MERGE_UNSAFE (as when
 * plc_check_facets finds a merge unsafe). Events facets.cdt_triangles,
 * facets.nonplanar (facets whose vertices are not exactly coplanar). On
 * failure *out is NULL. */
cdt3_status fct_set_build(const plc_prep *pp, uint64_t seed, fct_set **out);
/* The preparation a pipeline runs before phase 1: plc_prep_build,
 * plc_check_segments, with tiebreak plc_tiebreak_rank into pp->rank (else
 * pp->rank stays NULL: ties by point id), and fct_set_build, made again with the facets of every
 * merged facet that proves unsafe (PLC_MERGE_UNSAFE: its triangulation folds,
 * or meets what its members do not) kept out of merging, until none does;
 * one warning then names the first such facet, event
 * plc.merge_unsafe_facets. *pp is the last round's (also on failure, when
 * it was built: the caller frees it); *fs NULL on failure. */
cdt3_status fct_prepare(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt, int tiebreak,
                        plc_prep **pp, fct_set **fs);
/* The CDT of facet f, built now (its recorded splits replayed) if it was
 * deferred; the errors of fct_cdt_build and fct_cdt_split_edge. */
cdt3_status fct_set_get(fct_set *s, uint32_t f, fct_cdt **out);
/* 1 when facet f's CDT is deferred and splits of it are recorded. */
static inline int fct_set_pending(const fct_set *s, uint32_t f) {
  return !s->cdt[f] && s->pend_head && s->pend_head[f] != PLC_NONE;
}
/* fct_cdt_split_edge on facet f's CDT, or, while that is deferred, the split
 * recorded (q copied) for fct_set_get to replay. */
cdt3_status fct_set_split_edge(fct_set *s, uint32_t f, uint32_t ga, uint32_t gb, uint32_t gq, const double *q);
/* Builds every deferred CDT: afterwards s->cdt[f] is non-NULL for all f. */
cdt3_status fct_set_complete(fct_set *s);
void fct_set_free(fct_set *s);
/* A deep copy of s (the CDTs built so far, with their own scratch, and the
 * recorded splits). */
cdt3_status fct_set_copy(const fct_set *s, fct_set **out);

#endif
