/* recover.h -- phase 3, facet recovery (internal): the FACETRECOVERY loop of
 * Si's "A new constrained Delaunay tetrahedralization algorithm" on the
 * tetrahedralization left by segment recovery, for facets whose vertices need
 * not be exactly coplanar.
 *
 * What the caller hands over (the phase-2 result, see segrec.h): the prepared
 * PLC, every facet's 2D CDT (its region triangles become the initial
 * subfaces), the subsegments, and the tetrahedralization T in which every
 * subsegment is an edge. Phase 3 edits T in place: after fr_recover returns
 * CDT3_OK every subface of fr_state.surf is a face of T with its constraint
 * bit set, every live subsegment of fr_state.segs is an edge of T, and every
 * face of T that is not a subface was left locally Delaunay by the steps that
 * made it (REMESHCAVITY fills halves with Delaunay tetrahedralizations,
 * REFINEREGION inserts by Bowyer-Watson blocked at subfaces).
 * The subface triangulation of a facet may differ from its 2D CDT afterwards
 * (REMESHREGION and REMESHCAVITY keep what the tetrahedralization has); the
 * facet CDTs of fct_set are not updated by phase 3.
 */
#ifndef CDT3_RECOVER_H
#define CDT3_RECOVER_H

#include "../delaunay/delaunay.h"
#include "../segments/segrec.h"
#include "cdt2d.h"

#define FR_NONE UINT32_MAX

/* Open-addressing hash from a key of three 32-bit words to a value
 * (< FR_NONE - 1). Used for directed edges, faces, facet membership and
 * subsegment look-ups. */
typedef struct fr_hash {
  uint32_t *key; /* 3 per slot */
  uint32_t *val; /* per slot: FR_NONE empty, FR_NONE - 1 deleted */
  size_t cap, n, used;
} fr_hash;

/* Subfaces of all facets: flat arrays, ids never reused. */
enum {
  FR_S_DEAD = 1,      /* replaced (split, flipped or remeshed) */
  FR_S_QUEUED = 2,    /* in the queue */
  FR_S_DONE = 4,      /* a face of T with its constraint bit set */
  FR_S_POSTPONED = 8, /* requeued once because none of its edges existed */
  FR_S_DEFERRED = 16  /* requeued once behind another facet's missing subfaces (fr_queue.c) */
};
typedef struct fr_surf {
  uint32_t n;
  size_t cap;
  uint32_t *v;   /* 3 per subface, counterclockwise in its facet's projection */
  uint32_t *fct; /* merged facet */
  uint8_t *fl;   /* FR_S_* */
  fr_hash edge;  /* directed edge (facet, a, b) -> the subface holding it */
  fr_hash face;  /* sorted vertex triple -> subface */
  fr_hash cof;   /* (facet, vertex, 0): vertex of that facet (co-facet) */
  uint32_t nfct;
  int8_t *ku, *kv; /* per facet: the projection's kept coordinates */
  uint32_t **list; /* per facet: its subface ids (dead ones included) */
  size_t *nlist, *caplist;
} fr_surf;

/* Subsegments: a copy of phase 2's live ones, split further by phase 3. */
typedef struct fr_segs {
  uint32_t n;
  size_t cap;
  uint32_t *ab;   /* 2 per subsegment */
  uint32_t *seg;  /* prepared segment */
  uint8_t *dead;
  uint32_t *next; /* 2 per subsegment: next in the list of ab[0], of ab[1] */
  uint32_t *head; /* per vertex: first list entry 2i+side, FR_NONE */
  size_t cap_head;
  fr_hash h;      /* (min, max, 0) -> subsegment */
} fr_segs;

typedef struct fr_vec {
  uint32_t *a;
  size_t n, cap;
} fr_vec;

/* The later routes' split point: the midpoints of a square's edges and its
 * centre are cocircular, so midpoint refinement of the jittered slab levels
 * (squares) makes quadrilaterals of two subfaces whose four corners are
 * cocircular up to the jitter. Either diagonal folds the level against the
 * next one, and one side of the fold then keeps a face that is not locally
 * Delaunay and that no flip repairs (seen at such a quadrilateral: corners
 * (0.5, 0.5), (0.5, 1), (1, 1), (1, 0.5) of a level), or the refinement
 * around it does not converge (jittered slab_stack_10_thin). Splitting at
 * 0.4 of the way does not make such squares. It is not better everywhere:
 * on the same slabs it fails on other inputs than the midpoint, so it is
 * a retry route (pipeline.c). */
#define FR_SPLIT_OFF_CENTRE 0.4

typedef struct fr_state {
  cdt3_ctx *ctx;
  const plc_prep *pp;
  dt_tess *T; /* not owned */
  fr_surf surf;
  fr_segs segs;
  uint8_t *kind;   /* per point id >= T->ninput: cdt3_point_kind */
  size_t cap_kind;
  uint8_t *acute;  /* per input point: phase 2's acute vertices (a copy), or NULL */
  fr_vec queue;    /* FIFO of subfaces from queue_head */
  size_t queue_head;
  fr_vec missing;  /* subsegments to re-recover */
  fr_vec unsafe;   /* subsegments beside a non-Delaunay face no flip repairs: to split */
  uint64_t max_steiner;   /* on the total (phases 2 and 3); 0: internal bound only */
  uint64_t steiner_before; /* Steiner points made before phase 3 */
  uint64_t bound;          /* internal bound on phase-3 Steiner points */
  uint64_t seed;
  int refine_proj; /* REFINEREGION splits a missing edge at the projection of a
                      crossing vertex instead of its midpoint (routes with
                      ROUTE_REFINE_PROJ, see pipeline.c) */
  int split_near_mid; /* a subsegment split point closer than FR_SEG_TOO_CLOSE
                         of the subsegment to its near end falls back to the
                         midpoint too (as at the far end); routes with
                         ROUTE_SEG_RULES (pipeline.c), see fr_segs.c */
  int seg_rules;   /* REMESHCAVITY at the region's boundary segments: a
                      region whose cavity wraps around one waits (once per
                      subface) for the other facets' missing subfaces there
                      instead of refining (fr_queue.c), and a cavity that no
                      tet around one touches grows by the tets on the
                      region's side of it (fr_cavity.c); routes with
                      ROUTE_SEG_RULES (pipeline.c) */
  double split_t;  /* where an edge is split when no rule steers the point
                      (a subsegment's midpoint rule, REFINEREGION's midpoint):
                      at split_t of the way from its first end. 0.5, or
                      FR_SPLIT_OFF_CENTRE on routes with ROUTE_OFF_CENTRE
                      (pipeline.c) */
  /* counters reported as events facets.* */
  uint64_t n_subfaces, n_present, n_regions, n_postponed, n_cavity, n_cavity_ok, n_enlarged,
      n_wrong_side, n_disagree, n_cavity_fail, n_region_remesh, n_region_remesh_ok, n_refine,
      n_encroach, n_steiner_facet, n_steiner_segment, n_seg_rerecovered, n_replaced_tri,
      n_merge_dropped, n_flat_upper, n_flat_cross, n_shrunk, n_flip23, n_flip32, n_unflippable,
      n_unblocked, n_flat_switch, n_manifold, n_false_ok, n_rounds_out, n_seg_unsafe, n_split_proj,
      n_split_sphere, n_split_mid, n_flip_er, n_cavity_unrecover,
      n_absorb, n_absorb_ok, n_refine_proj, n_split_near_mid, n_deferred, n_split_unfold, n_sector;
  /* scratch: stamps (marked = equal to the epoch) of tets, vertices, region
   * vertices and region subfaces; vloc[v]: a local id, valid while v is
   * marked in vstamp */
  uint32_t *tstamp, *vstamp, *rvstamp, *sstamp, *vloc;
  size_t cap_tstamp, cap_vstamp, cap_sstamp;
  uint32_t tepoch, vepoch;
  /* the current region */
  uint32_t facet;
  fr_vec reg;      /* subfaces of the region */
  fr_vec bnd;      /* 2 per directed boundary edge (region on its left) */
  fr_vec inner;    /* 2 per missing interior edge */
  fr_vec rverts;   /* the region's vertices */
  uint32_t vreg_epoch; /* rvstamp == vreg_epoch: vertex of the region */
  uint32_t sreg_epoch; /* sstamp == sreg_epoch: subface of the region */
  double rbox[6];
  /* the current cavity */
  fr_vec cav;      /* tets */
  fr_vec xedge;    /* 2 per crossing edge: top end, bottom end */
  fr_vec xflat;    /* 2 per edge crossing the region in its plane */
  const char *why;  /* why the last REMESHCAVITY / REMESHREGION attempt stopped */
  int wrapped;      /* the last REMESHCAVITY found a region boundary edge (no
                       subsegment) inside the cavity */
  uint32_t wrap_seg; /* ... or this boundary subsegment, in any round of the
                        last REMESHCAVITY (FR_NONE: none) */
  int absorb;       /* fr_form_region also crosses existing edges (no
                       subsegment) to missing subfaces */
  fr_vec tmp, tmp2; /* scratch of single calls: never kept across calls */
  fr_hash h1, h2, h3; /* scratch hashes of the region and cavity steps */
  fr_hash hk;         /* scratch of the facet cavities of Steiner points */
} fr_state;

/* Sets up phase 3 from the phase-2 result: subfaces from the facet CDTs'
 * regions, subsegments from ss's live ones, every subface queued (facet by
 * facet). T must be the tetrahedralization ss worked on, vertex map built.
 * Nothing of fs or ss is kept: both may be freed afterwards. */
cdt3_status fr_init(fr_state *st, const plc_prep *pp, const fct_set *fs, const seg_state *ss,
                    dt_tess *T, const cdt3_options *opt);
void fr_free(fr_state *st);

/* FACETRECOVERY: recovers every queued subface (see the file comment).
 * CDT3_ELIMIT naming the facet beyond max_steiner or the internal bound;
 * CDT3_EFAIL naming the facet when a facet cannot be recovered. Reports the
 * facets.* events whatever the outcome. */
cdt3_status fr_recover(fr_state *st);

/* The live subface with vertices {a, b, c}, or FR_NONE. */
uint32_t fr_surf_find(const fr_surf *S, uint32_t a, uint32_t b, uint32_t c);
/* Appends x to v (growing it). */
cdt3_status fr_push(cdt3_ctx *ctx, fr_vec *v, uint32_t x);
void fr_vec_free(cdt3_ctx *ctx, fr_vec *v);

/* The constrained Delaunay property after phase 3: the number of
 * non-constraint faces between two finite tets t, u with keep[t] && keep[u]
 * (keep NULL: all) whose far apex is strictly inside the circumsphere (exact,
 * ties allowed); first gets the first one's vertices (may be NULL). */
uint64_t fr_delaunay_count(fr_state *st, const uint8_t *keep, uint32_t first[3]);
/* Lawson flips (never across constraints) from a vertex of every face that
 * fr_delaunay_count counts; faces no 2-3/3-2 flip repairs stay. Changes T
 * (tet slots too: a keep array must be recomputed afterwards). */
cdt3_status fr_delaunay_repair(fr_state *st, const uint8_t *keep);

/* Kind of point v of T (input points CDT3_POINT_INPUT). */
uint8_t fr_point_kind(const fr_state *st, uint32_t v);

#endif
