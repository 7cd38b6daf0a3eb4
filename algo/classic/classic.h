/* classic.h -- `--algo classic`: an emulation of the older published CDT
 * algorithm (Si & Gaertner 2005, "Meshing piecewise linear complexes by
 * constrained Delaunay tetrahedralizations", IMR; TetGen 1.4.2), the baseline
 * the new algorithm is compared against (internal).
 *
 * What differs from the new pipeline (algo/core/pipeline.c):
 *   - facet merging by TetGen 1.4.2's pair rule (PLC_MERGE_TG142 in prep.h),
 *     none with --no-merge (1.4.2's -M);
 *   - each facet is triangulated by its 2D Delaunay triangulation in its own
 *     plane (Lawson flips of the projected CDT with an in-plane incircle test,
 *     exact for exactly coplanar points);
 *   - co-circular breaking: while two adjacent triangles of a facet are
 *     co-circular (the facet's Delaunay triangulation is not unique), a facet
 *     Steiner point is inserted near their common circumcenter;
 *   - segment recovery by conforming splits with the three classic rules (sphere
 *     around an acute endpoint -- acute: two segments under 89 degrees --,
 *     projection of the reference point, midpoint) and a small seeded random
 *     perturbation of the split parameter; Bowyer-Watson keeps D Delaunay;
 *   - facet recovery by cavity retetrahedralization only: every cavity vertex is
 *     classified above/below the plane of ONE subface of the missing region,
 *     each half is the Delaunay tetrahedralization of its vertices (enlarged
 *     across missing boundary faces), then glued. No REMESHREGION, no
 *     REFINEREGION, no facet Steiner points in this phase: where the one-plane
 *     classification is inconsistent (warped facets) or no crossing tetrahedra
 *     exist, the run fails with CDT3_EFAIL and a message naming the facet;
 *     but a region without crossing tetrahedra whose vertices span faces of T
 *     that tile it gets those faces as its subfaces (TetGen 1.4.2's
 *     rearrangement of a missing region);
 * Carving and output are those of algo/carve, on the same ct (ct.h).
 */
#ifndef CDT3_CLASSIC_H
#define CDT3_CLASSIC_H

#include "carve.h"
#include "segrec.h"

#define CL_NONE UINT32_MAX

/* Growable array of ids. */
typedef struct cl_vec {
  uint32_t *a;
  size_t n, cap;
} cl_vec;

/* Open-addressing map from three 32-bit words to a value (!= CL_NONE). */
typedef struct cl_hash {
  uint32_t *key; /* 3 per slot */
  uint32_t *val; /* CL_NONE: empty */
  size_t cap, n;
} cl_hash;

/* Marks over ids: id i is marked when s[i] == epoch. */
typedef struct cl_stamp {
  uint32_t *s;
  size_t cap;
  uint32_t epoch;
} cl_stamp;

/* Rules of the classic segment split (events classic.seg_rule_*). */
enum { CL_RULE_SPHERE, CL_RULE_PROJECTION, CL_RULE_MIDPOINT, CL_NRULES };

typedef struct cl_state {
  cdt3_ctx *ctx;
  ct *c;              /* the constrained tetrahedralization (not owned) */
  const plc_prep *pp; /* prepared without merging */
  fct_set *fs;        /* c->fs: facet triangulations, kept in step with T */
  dt_tess *T;         /* &c->T */
  seg_state *ss;      /* phase 2's split machinery on c */
  core_rng rng;       /* the perturbations (seeded from the run seed) */
  uint64_t max_steiner; /* --max-steiner (0: none) */
  uint64_t bound;       /* internal bound on Steiner points */
  uint8_t *acute;       /* per input point: two segments meet under 89 degrees */
  /* counters, reported as events classic.* */
  uint64_t n_seg_steiner, rule[CL_NRULES], n_seg_missing, n_fct_steiner, n_cocirc_rounds,
      n_flips, n_flip_capped, n_subfaces, n_present, n_regions, n_cavities, n_enlarged,
      n_half_dts, max_cavity, n_rearranged;
  /* phase 3: the subfaces (the region triangles of every facet) */
  uint32_t nsub;
  size_t cap_sub;
  uint32_t *sv;   /* 3 per subface, counterclockwise in the facet's projection */
  uint32_t *sfct; /* facet */
  uint8_t *sdone; /* a face of T with its constraint bit set */
  cl_hash dedge;  /* (a, b, facet) -> subface holding the directed edge a->b */
  /* the current missing region and cavity */
  uint32_t facet;
  cl_vec reg, rverts, cav;
  cl_stamp vmark, smark, tmark, cmark; /* vertices, subfaces, tets tested, cavity tets */
  int8_t *vcls;   /* per vertex, valid when vmark'ed: 0 region vertex, +1 / -1 above / below the
                     plane of the region's first subface */
  size_t cap_vcls;
  double rbox[6]; /* bounding box of the region */
  cl_hash hedge;  /* scratch: crossing-edge cache */
  cl_vec tmp;     /* scratch of single calls */
} cl_state;

/* ---- cl_util.c */
/* Appends x to v (growing it); CDT3_ELIMIT when out of memory. */
cdt3_status cl_push(cdt3_ctx *ctx, cl_vec *v, uint32_t x);
/* Frees v's storage and empties it. */
void cl_vec_free(cdt3_ctx *ctx, cl_vec *v);
/* Inserts or overwrites key (a, b, c) -> val (val != CL_NONE). */
cdt3_status cl_hash_put(cdt3_ctx *ctx, cl_hash *h, uint32_t a, uint32_t b, uint32_t c, uint32_t val);
/* The value of key (a, b, c), or CL_NONE. */
uint32_t cl_hash_get(const cl_hash *h, uint32_t a, uint32_t b, uint32_t c);
/* Empties h, keeping its table. */
void cl_hash_clear(cl_hash *h);
void cl_hash_free(cdt3_ctx *ctx, cl_hash *h);
/* Makes the stamp cover ids < n (new ids unmarked); CDT3_ELIMIT when out of memory. */
cdt3_status cl_stamp_fit(cdt3_ctx *ctx, cl_stamp *m, size_t n);
/* Unmarks everything (a new epoch). */
void cl_stamp_new(cl_stamp *m);
static inline int cl_is(const cl_stamp *m, uint32_t i) { return i < m->cap && m->s[i] == m->epoch; }
static inline void cl_set(cl_stamp *m, uint32_t i) { m->s[i] = m->epoch; }
void cl_stamp_free(cdt3_ctx *ctx, cl_stamp *m);
/* "classic: facet F (NAME:LINE)" of facet f, ids as in the file. */
const char *cl_facet_name(const cl_state *st, uint32_t f, char *buf, size_t n);
/* CDT3_ELIMIT when one more Steiner point would pass --max-steiner or the
 * internal bound (what: the phase, for the message). */
cdt3_status cl_steiner_check(cl_state *st, const char *what);

/* ---- cl_segments.c: phase 2 with the classic rules */
/* The acute vertices (89 degrees). Call once after the prepared PLC is built. */
cdt3_status cl_acute_init(cl_state *st);
/* Queues every live subsegment of st->ss that is not an edge of T. */
cdt3_status cl_seg_queue_missing(cl_state *st);
/* Splits queued subsegments (and those the splits destroy) until every live
 * subsegment is an edge of T; facet CDTs get the points. CDT3_EFAIL naming
 * the segment when a split cannot be made, CDT3_ELIMIT at the bounds. */
cdt3_status cl_seg_recover(cl_state *st);

/* ---- cl_cocirc.c: facet triangulations */
/* Flips facet CDT c towards its in-plane Delaunay triangulation (see the
 * file comment); appends the new edges' ends to log (2 per flip) when log is
 * not NULL, so that cl_unflip can undo them. */
cdt3_status cl_flip_inplane(cl_state *st, fct_cdt *c, cl_vec *log);
/* Undoes the flips recorded in log (latest first) and empties it. */
cdt3_status cl_unflip(cl_state *st, fct_cdt *c, cl_vec *log);
/* Co-circular breaking over every facet: inserts facet Steiner points (into T
 * and the facet's CDT) until no two adjacent region triangles of any facet's
 * in-plane Delaunay triangulation are co-circular. *added = points inserted.
 * The CDTs are left as they were built (projected), not flipped. */
cdt3_status cl_break_cocircular(cl_state *st, uint64_t *added);

/* ---- cl_region.c: phase 3, subfaces, missing regions, crossing tets */
/* Subfaces from every facet's region triangles (call after the final flips). */
cdt3_status cl_subfaces_init(cl_state *st);
/* Forms the missing region of subface s (st->reg, st->rverts, marks). */
cdt3_status cl_form_region(cl_state *st, uint32_t s);
/* The tetrahedra crossing the open region into st->cav (marked in cmark). */
cdt3_status cl_find_crossing(cl_state *st);
/* FACETRECOVERY of the classic algorithm over every subface (see the file
 * comment of cl_region.c); CDT3_EFAIL naming the facet where it fails. */
cdt3_status cl_recover_facets(cl_state *st);

/* ---- cl_cavity.c */
/* Retetrahedralizes st->cav around the current region: one-plane
 * classification, Delaunay halves, enlargement, glue. On success the region's
 * subfaces are faces of T with their constraint bits set. */
cdt3_status cl_remesh_cavity(cl_state *st, uint32_t seed_sub);

/* ---- cl_pipeline.c */
/* The whole classic run on a PLC with facets or segments: preparation without
 * merging, phase 1, co-circular breaking and segment recovery, facet
 * recovery, carving and output. Fills st's counts and times (time_segments
 * includes co-circular breaking). On failure *out is NULL. */
cdt3_status cl_tetrahedralize(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt,
                              cdt3_mesh **out, cdt3_stats *st);

#endif
