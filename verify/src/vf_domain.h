/* vf_domain.h -- the meshed domain as a whole (part of check T): the boundary
 * of the mesh cut into patches, and the regions of space outside the mesh.
 *
 * The boundary B (the triangles in exactly one tet, oriented outward) is a
 * closed surface when T's local checks hold. The number of tets covering a
 * point x is the winding number of B around x, d(x): it changes only across B,
 * by one. Patches are B's faces glued outer side to outer side across B's
 * edges: at an edge of two boundary faces the two, at an edge where parts of
 * the mesh touch (k faces each way) each face to its angular neighbour on
 * its outer side (exact). Every point just outside the faces of one patch is
 * in one region of space outside B, so one exact probe per patch (the point
 * just outside one of its faces is in no tet) shows d = 0 outside every
 * boundary face and d = 1 inside: nothing is covered twice, whatever the
 * order of the rows (vf_check_t.c).
 *
 * Regions outside the mesh (carved mode): every connected region of space
 * that the mesh does not cover must be the outside of the PLC or hold a hole
 * point. For each patch, an extreme vertex v (the largest in one of six
 * lexicographic orders, chosen so that every boundary face at v is of this
 * patch) and the point just beyond it, v + t D (D the order's direction,
 * perturbed symbolically so that no side test is 0): when that point is in a
 * tet the patch bounds from outside a region the mesh encloses (a cavity);
 * else the ray v + s D, s > 0, either meets no boundary face (the patch faces
 * the unbounded region) or first meets one from its outer side, whose patch
 * then faces the same region. A ray from each hole point does the same.
 * Every class of patches so joined must face the unbounded region, or be a
 * cavity holding a hole point. Everything is decided exactly (rational
 * arithmetic on the doubles; ties of the perturbed ray cannot occur on an
 * embedded boundary and are reported as undecided). */
#ifndef VF_DOMAIN_H
#define VF_DOMAIN_H

#include "vf_util.h"
#include "vf_verify.h"

#include <stdint.h>

/* Glues the k boundary faces at edge ab (outward vertex triples, 3 each, the
 * faces' ids in id[]) in uf: each face's outer side to its angular neighbour's
 * around the edge. 1 when the faces alternate in orientation around the edge
 * (every sector between two of them is inside or outside), 0 when not (a
 * fold or an overlap at the edge; nothing glued). */
int vf_glue_fan(vf_state *st, uint32_t a, uint32_t b, uint32_t k, const uint32_t *tri,
                const uint32_t *id, vf_uf *uf);

typedef struct vf_domain_counts {
  uint64_t patches, cavities, unbounded, holes_located, unresolved, unjustified;
} vf_domain_counts;

/* Regions outside the mesh (see above), carved mode. nb boundary faces with
 * outward vertex triples bt[3i..], their patches in uf (roots are patch ids).
 * Violations into r. 0 ok, -1 out of memory. */
int vf_domain_check(vf_state *st, uint32_t nb, const uint32_t *bt, vf_uf *uf, vf_result *r,
                    vf_domain_counts *dc);

#endif
