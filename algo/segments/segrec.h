/* segrec.h -- phase 2, segment recovery (internal): Steiner points on the
 * segments of a prepared PLC until every subsegment is an edge of the
 * Delaunay tetrahedralization, with the facet CDTs kept in step.
 *
 * State after seg_recover returns CDT3_OK (what phase 3 starts from):
 *   dt       the Delaunay tetrahedralization D1 of the input representatives
 *            and the Steiner points (ids >= plc->npoints, in insertion order);
 *   sub      the subsegments: each an edge {a, b} of D1 lying on prepared
 *            segment sub_seg[i]; split subsegments are dead (SEG_DEAD) and
 *            replaced by their two halves; seg_sub_find finds one by its ends;
 *   fs       every facet's 2D CDT, holding every Steiner point of its
 *            segments as a vertex and every subsegment as a constrained edge.
 * Steiner coordinates are doubles rounded from their exact positions on the
 * segment: a split point is usually a few ulps off its segment's line.
 */
#ifndef CDT3_SEGREC_H
#define CDT3_SEGREC_H

#include "../facets/cdt2d.h"
#include "../plc/prep.h"
#include "segdt.h"

/* SEG_SEEN: a mark of split_cost's scan, clear between calls. */
enum { SEG_DEAD = 1, SEG_QUEUED = 2, SEG_SEEN = 4 };

/* Subsegment store: flat arrays, a hash of sorted vertex pairs, and per
 * vertex the list of its subsegments (for re-checks after insertions). */
typedef struct seg_sub {
  uint32_t n;
  size_t cap;
  uint32_t *ab;     /* 2 per subsegment */
  uint32_t *seg;    /* prepared segment it lies on */
  uint8_t *flags;   /* SEG_* */
  uint32_t *next;   /* 2 per subsegment: next in the list of ab[0], of ab[1] */
  uint32_t *head;   /* per vertex: first subsegment, PLC_NONE */
  size_t cap_head;
  uint64_t *hkey;   /* (min << 32 | max) + 1, 0 = empty */
  uint32_t *hval;
  size_t hcap, hn;
} seg_sub;

/* How each Steiner point was placed (events segments.steiner_*): the three
 * rules, or shifted along the subsegment because the rules' points would
 * leave more subsegments missing. */
enum { SEG_RULE_SPHERE, SEG_RULE_PROJECTION, SEG_RULE_MIDPOINT, SEG_RULE_SHIFTED, SEG_NRULES };

typedef struct seg_state {
  cdt3_ctx *ctx;
  const plc_prep *pp;
  fct_set *fs;      /* not owned */
  segdt *dt;        /* not owned */
  seg_sub sub;
  uint8_t *acute;   /* per input point: two segments meet there under 60 degrees */
  uint32_t *vseg_start, *vseg; /* per input point: other ends of its segments (CSR) */
  uint32_t *stack;  /* subsegments to (re)check */
  size_t nstack, cap_stack;
  uint64_t max_steiner;
  uint64_t bound;   /* internal bound on Steiner points (0: none; the
                       pipeline's last route) */
  int near_mid;     /* a projection split point closer than SEG_TOO_CLOSE of
                       the subsegment to its near end falls back to the
                       midpoint too (as at the far end); the pipeline's last
                       route, see segrec.c */
  uint64_t n_near_mid; /* splits near_mid moved to the midpoint */
  uint64_t nsteiner;            /* Steiner points inserted on segments */
  uint64_t rule[SEG_NRULES];
  uint64_t missing_initially;   /* subsegments not edges of D0 */
  uint64_t rechecked;           /* subsegments destroyed by an insertion and recovered again */
  uint64_t alternative;         /* splits not at the rule's point: another candidate leaves fewer missing */
  core_rng rng;
  /* scratch: tet and vertex marks (marked = stamp equals the epoch) */
  uint32_t *tets, *cand;
  size_t ntets, cap_tets, ncand, cap_cand;
  /* scratch for choosing a split point: a would-be cavity, an edge ring */
  uint32_t *cav, *ring;
  size_t ncav, cap_cav, cap_ring;
  uint32_t *tstamp, *vstamp;
  size_t cap_tstamp, cap_vstamp;
  uint16_t *tmask;  /* per tet slot: split candidates it conflicts with (valid in the current epoch) */
  size_t cap_tmask;
  uint32_t epoch, vepoch;
} seg_state;

/* Prepares the state: one subsegment per prepared segment, acute vertices.
 * dt must hold every representative point of pp with its input id. */
cdt3_status seg_state_init(seg_state *st, const plc_prep *pp, fct_set *fs, segdt *dt,
                           const cdt3_options *opt);
void seg_state_free(seg_state *st);

/* Phase 2: recovers every queued subsegment (initially all, in an order
 * shuffled by the seeded generator). Errors: CDT3_ELIMIT beyond max_steiner;
 * CDT3_EFAIL when a split cannot be made (a subsegment too short to split,
 * a facet CDT that cannot take the point); CDT3_EINPUT when a segment meets a
 * vertex or another segment (excluded by the validity checks, so only
 * reachable through rounding of Steiner points: reported as CDT3_EFAIL). Events
 * segments.missing_initially, segments.steiner, segments.steiner_sphere /
 * _projection / _midpoint / _shifted, segments.rechecked,
 * segments.split_alternative. */
cdt3_status seg_recover(seg_state *st);

/* Splits live subsegment i at p (NULL: its midpoint, rounded): inserts the
 * point into the tetrahedralization and into the CDT of every facet of its
 * segment, replaces i by its halves (queued), and queues the subsegments the
 * insertion destroyed. *v = the new vertex. Then call seg_recover to restore
 * them (REFINEREGION uses this on encroached subsegments). */
cdt3_status seg_split(seg_state *st, uint32_t i, const double *p, uint32_t *v);

/* The phase-2 result as a mesh: every vertex (input points first, bit-
 * identical), every tet of the convex hull's tetrahedralization, the hull
 * triangles as faces (facet -1, marker 0), the live subsegments as edges
 * (marker of their segment). Written with cdt3_mesh_write it is what
 * cdt3-verify --hull reads. */
cdt3_status seg_hull_mesh(const seg_state *st, cdt3_mesh **out);

/* Subsegment {a, b} (any order), or PLC_NONE. */
uint32_t seg_sub_find(const seg_sub *s, uint32_t a, uint32_t b);

#endif
