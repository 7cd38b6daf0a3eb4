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
 * order of the rows (vf_check_t.c). A cell of a facet absent from the mesh
 * (check F) is a sheet between two such regions: glued in the same angular
 * order at its boundary edges, it keeps the regions on its two sides apart.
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

/* The surfaces that bound the regions outside the mesh: the boundary faces
 * (outer side: a region outside; inner side: covered) and the sheets, cells
 * of facets absent from the mesh (both sides outside it). Triangle i has a
 * union-find node per side: pos[i] for the side its normal (b - a) x (c - a)
 * points to, neg[i] for the other, VF_NONE for a covered side. The first nb
 * triangles are the boundary faces, outward, pos[i] = i (their patch nodes). */
typedef struct vf_surf {
  uint32_t ntri, nb, nnode;
  uint32_t *tri; /* 3 per triangle */
  uint32_t *pos, *neg;
} vf_surf;

/* Glues the region sides of the triangles around every edge of the surface
 * (exact angular order; an edge of two boundary faces joins their outer sides
 * directly) into uf (nnode nodes, initialised by the caller). Each sector
 * around an edge is bounded by two sides, both covered or both outside;
 * *folds counts the edges where that fails (one reported into r). 0 ok, -1 oom. */
int vf_surf_glue(vf_state *st, const vf_surf *sf, vf_uf *uf, uint64_t *folds, vf_result *r);

typedef struct vf_domain_counts {
  uint64_t patches, cavities, unbounded, holes_located, unresolved, unjustified;
} vf_domain_counts;

/* Regions outside the mesh (see above), carved mode, for the surface sf whose
 * sides uf glued: every patch of boundary faces and every sheet side is in a
 * class that faces the unbounded region or is a cavity holding a hole point.
 * Violations into r. 0 ok, -1 out of memory. */
int vf_domain_check(vf_state *st, const vf_surf *sf, vf_uf *uf, vf_result *r,
                    vf_domain_counts *dc);

#endif
