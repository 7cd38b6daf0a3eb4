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
 * face of T that is not a subface is locally Delaunay. That holds after every
 * step, not only at the end, by construction: REMESHCAVITY fills each half
 * of its cavity with the Delaunay tetrahedralization of the half's vertices
 * and grows the cavity until every face of its boundary is locally Delaunay
 * with the tet outside; a Steiner point goes in by a Bowyer-Watson cavity
 * bounded by the recovered subfaces it does not wrap around (those it wraps
 * are queued again), filled with the Delaunay tetrahedralization of its
 * vertices and grown the same way. Nothing is repaired afterwards and nothing
 * is retried from the input: a region that cannot be recovered as it is
 * escalates within the run (grown region, grown cavity, then refinement)
 * until a per-run Steiner bound ends it with an error naming the facet.
 * The subface triangulation of a facet may differ from its 2D CDT afterwards
 * (REMESHREGION and REMESHCAVITY keep what the tetrahedralization has).
 */
#ifndef CDT3_RECOVER_H
#define CDT3_RECOVER_H

#include "ct.h"

/* What phase 3 may do. */
typedef struct fr_policy {
  uint64_t max_steiner; /* --max-steiner on the total of phases 2 and 3 (0: none) */
  uint64_t bound;       /* bound on phase-3 Steiner points (0: the default, see fr_recover) */
} fr_policy;

/* FACETRECOVERY on c (see the file comment). The default bound is five
 * Steiner points per point and subface, at least 2000. CDT3_ELIMIT naming the
 * facet beyond max_steiner or the bound; CDT3_ENOMEM out of memory; CDT3_EFAIL naming the facet when
 * a facet cannot be recovered. Reports the facets.* events whatever the
 * outcome. pol may be NULL (defaults). */
cdt3_status fr_recover(ct *c, const fr_policy *pol);

#endif
