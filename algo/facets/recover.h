/* recover.h -- phase 3, facet recovery (internal): the FACETRECOVERY loop of
 * Si's "A new constrained Delaunay tetrahedralization algorithm" on the
 * tetrahedralization left by segment recovery, for facets whose vertices need
 * not be exactly coplanar.
 *
 * What the caller hands over: the ct after phase 2 (see segrec.h): every
 * facet's 2D CDT (its region triangles become the initial subfaces; the CDTs
 * are freed then), the subsegments, and the tetrahedralization T in which
 * every subsegment is an edge. Phase 3 edits the ct in place: after
 * fr_recover returns CDT3_OK every live subface is a face of T with its
 * constraint bit set, every live subsegment is an edge of T, and every
 * face of T that is not a subface was left locally Delaunay by the steps that
 * made it (REMESHCAVITY fills halves with Delaunay tetrahedralizations,
 * REFINEREGION inserts by Bowyer-Watson blocked at subfaces).
 * The subface triangulation of a facet may differ from its 2D CDT afterwards
 * (REMESHREGION and REMESHCAVITY keep what the tetrahedralization has).
 */
#ifndef CDT3_RECOVER_H
#define CDT3_RECOVER_H

#include "ct.h"

/* The later routes' split point (pipeline.c): where an edge no rule steers is
 * split instead of its midpoint. */
#define FR_SPLIT_OFF_CENTRE 0.4

/* What phase 3 may do. */
typedef struct fr_policy {
  uint64_t max_steiner; /* --max-steiner on the total of phases 2 and 3 (0: none) */
  uint64_t bound;       /* internal bound on phase-3 Steiner points (0: the default) */
  int refine_proj;      /* REFINEREGION splits a missing edge at the projection of a
                           crossing vertex instead of its midpoint */
  int split_near_mid;   /* a subsegment split point closer than FR_SEG_TOO_CLOSE of
                           the subsegment to its near end falls back to the midpoint */
  int seg_rules;        /* REMESHCAVITY's rules at the region's boundary segments
                           (fr_queue.c, fr_cavity.c) */
  double split_t;       /* where an edge no rule steers is split (0: 0.5) */
} fr_policy;

/* FACETRECOVERY on c (see the file comment). CDT3_ELIMIT naming the facet
 * beyond max_steiner or the internal bound; CDT3_EFAIL naming the facet when
 * a facet cannot be recovered. Reports the facets.* events whatever the
 * outcome. pol may be NULL (defaults). */
cdt3_status fr_recover(ct *c, const fr_policy *pol);

#endif
