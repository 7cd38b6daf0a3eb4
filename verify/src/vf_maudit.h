/* vf_maudit.h -- merges that make no planar region (internal to S and F).
 *
 * Facets joined across merged-away segments are tiled as one planar region
 * in the projection of their group. That reading holds only when the
 * members cover the projection once and no other segment between two of
 * the group's vertices runs through it: nearly invalid inputs (a folded
 * sliver on a merged facet, a T-junction that misses its segment by less
 * than the merge tolerance) give groups whose members overlap, while the
 * exact 3D checks pass. Such members are unsafe: merging them is no reading
 * of the PLC, and a mesher keeps them apart. Without claims, when F fails
 * on the merged reading, S and F try again with them kept apart: S takes
 * their merged-away segments that meet no closed tet as constraints outside
 * the domain, and F does not join them across their mergeable chains (the
 * literal PLC is always a reading of itself). */
#ifndef VF_MAUDIT_H
#define VF_MAUDIT_H

#include "vf_verify.h"

#include <stdint.h>

/* The groups are the facets joined across the segments s with join[s] = 1.
 * Marks unsafe[f] = 1 (per facet) for members of groups of two or more
 * facets that are, in the group's projection (dropping the largest
 * component of its Newell normal; every test in it is exact):
 *  - a triangle member with no area;
 *  - two triangle members whose interiors meet;
 *  - a member met by a segment that is not joined, has both ends on the
 *    group's vertices and no facet in the group (the closed triangle, or
 *    for a member that is no triangle the box of its vertices), and then
 *    every member holding either end of that segment.
 * Facets already marked stay marked. Returns the number newly marked, or
 * -1 out of memory. */
long vf_merge_audit(vf_state *st, const uint8_t *join, uint8_t *unsafe);

#endif
