/* segrec.h -- phase 2, segment recovery (internal): Steiner points on the
 * segments of a prepared PLC until every subsegment is an edge of the
 * Delaunay tetrahedralization, with the facet CDTs kept in step.
 *
 * Works on a ct (ct.h) after phase 1. State after seg_recover returns CDT3_OK
 * (what phase 3 starts from):
 *   T        the Delaunay tetrahedralization D1 of the input representatives
 *            and the Steiner points (ids >= plc->npoints, in insertion order,
 *            provenance CDT3_POINT_SEGMENT on their prepared segment);
 *   segs     the subsegments: each an edge {a, b} of D1; split subsegments
 *            are dead and replaced by their two halves;
 *   fs       every facet's 2D CDT, holding every Steiner point of its
 *            segments as a vertex and every subsegment as a constrained edge.
 * Steiner coordinates are doubles rounded from their exact positions on the
 * segment: a split point is usually a few ulps off its segment's line.
 */
#ifndef CDT3_SEGREC_H
#define CDT3_SEGREC_H

#include "ct.h"
#include "segdt.h"

/* How each Steiner point was placed (events segments.steiner_*): the three
 * rules, or shifted along the subsegment because the rules' points would
 * leave more subsegments missing, or at the closest point to a segment that
 * nearly crosses it (seg_recover, before the recovery). */
enum { SEG_RULE_SPHERE, SEG_RULE_PROJECTION, SEG_RULE_MIDPOINT, SEG_RULE_SHIFTED, SEG_RULE_NEAR, SEG_NRULES };

/* What phase 2 may do. */
typedef struct seg_policy {
  uint64_t max_steiner; /* --max-steiner on this phase's points (0: none) */
} seg_policy;

struct seg_tmark {
  uint32_t stamp, circ;
  uint16_t mask;
};
struct seg_vmark {
  uint32_t stamp;
  uint16_t mask;
};

/* Phase 2's working state (for callers that drive the splits themselves, as
 * classic does; the pipeline calls seg_recover). */
typedef struct seg_state {
  cdt3_ctx *ctx;
  ct *c;            /* not owned */
  const plc_prep *pp;
  segdt *dt;        /* &c->T */
  ct_segs *sub;     /* &c->segs */
  uint8_t *acute;   /* per input point: two segments meet there under 60 degrees */
  uint32_t *vseg_start, *vseg; /* per input point: other ends of its segments (CSR) */
  uint32_t *stack;  /* subsegments to (re)check */
  size_t nstack, cap_stack;
  uint64_t max_steiner;
  uint64_t nsteiner;            /* Steiner points inserted on segments */
  uint64_t rule[SEG_NRULES];
  uint64_t missing_initially;   /* subsegments not edges of D0 */
  uint64_t rechecked;           /* subsegments destroyed by an insertion and recovered again */
  uint64_t alternative;         /* splits not at the rule's point: another candidate leaves fewer missing */
  core_rng rng;
  /* scratch: tets and vertices found */
  uint32_t *tets, *cand;
  size_t ntets, cap_tets, ncand, cap_cand;
  /* scratch for choosing a split point: a would-be cavity, an edge ring */
  uint32_t *cav, *ring;
  size_t ncav, cap_cav, cap_ring;
  /* Per tet slot, together so that one cache line serves a tet's mark, its
   * candidate mask and its circumsphere entry: stamp (marked when it equals
   * epoch), mask (split candidates it conflicts with, valid when marked),
   * circ (the circumsphere conflict_mask computed, kept across splits: slot
   * t owns entry circ[tm[t].circ], NONE: none, which holds the tet whose
   * vertices it records; circ_get, segrec.c). */
  struct seg_tmark *tm;
  size_t cap_tm;
  /* Per vertex: stamp (marked when it equals vepoch) and mask (split
   * candidates whose cavity it is a vertex of, valid when marked). */
  struct seg_vmark *vm;
  size_t cap_vm;
  struct seg_circ *circ;
  size_t ncirc, cap_circ;
  uint32_t epoch, vepoch;
} seg_state;

/* Prepares the state on c after phase 1 (ct_delaunay): every live
 * subsegment queued, acute vertices. pol may be NULL (no bounds). */
cdt3_status seg_state_init(seg_state *st, ct *c, const seg_policy *pol);
void seg_state_free(seg_state *st);

/* Phase 2 on c: seg_state_init, seg_split_near, seg_run, seg_state_free. */
cdt3_status seg_recover(ct *c, const seg_policy *pol);

/* Splits both segments of every pair that nearly crosses (pp->near,
 * plc_near_crossing) at their closest points, the points of a segment in
 * the order of their parameters (counted in rule[SEG_RULE_NEAR]). Once, after
 * seg_state_init and before seg_run. */
cdt3_status seg_split_near(seg_state *st);

/* Recovers every queued subsegment (initially all, in an order
 * shuffled by the seeded generator). Errors: CDT3_ELIMIT beyond max_steiner;
 * CDT3_EFAIL when a split cannot be made (a subsegment too short to split,
 * a facet CDT that cannot take the point); CDT3_EINPUT when a segment meets a
 * vertex or another segment (excluded by the validity checks, so only
 * reachable through rounding of Steiner points: reported as CDT3_EFAIL). Events
 * segments.missing_initially, segments.steiner, segments.steiner_sphere /
 * _projection / _midpoint / _shifted, segments.rechecked,
 * segments.split_alternative. */
cdt3_status seg_run(seg_state *st);

/* Splits live subsegment i at p (NULL: its midpoint, rounded): inserts the
 * point into the tetrahedralization and into the CDT of every facet of its
 * segment, replaces i by its halves (queued), and queues the subsegments the
 * insertion destroyed. *v = the new vertex. Then call seg_run to restore
 * them. */
cdt3_status seg_split(seg_state *st, uint32_t i, const double *p, uint32_t *v);

/* The phase-2 result as a mesh: every vertex (input points first, bit-
 * identical), every tet of the convex hull's tetrahedralization, the hull
 * triangles as faces (facet -1, marker 0), the live subsegments as edges
 * (marker of their segment). Written with cdt3_mesh_write it is what
 * cdt3-verify --hull reads. */
cdt3_status seg_hull_mesh(const ct *c, cdt3_mesh **out);

/* The acute vertices of pp (per input point, *out owned by the caller): two
 * of its segments meet under less than 60 degrees, or it has more than 12.
 * Phase 3 splits subsegments by the same rules. */
cdt3_status seg_acute_vertices(const plc_prep *pp, uint8_t **out);

#endif
