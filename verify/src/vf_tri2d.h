/* vf_tri2d.h -- exact triangulation of a planar region given by its boundary:
 * directed edges with the region on their left in the projection (ax, ay) of
 * 3D points (exact orient2d on the doubles). One counterclockwise outer cycle
 * and any clockwise holes, possibly touching it or each other at vertices;
 * holes are joined to the outer cycle by bridges that cross no edge (checked
 * exactly), then ears are clipped: a convex
 * corner whose triangle holds no other vertex (closed test); a straight corner
 * is clipped as a flat triangle when no strict ear is left. Quadratic in the
 * number of edges (the regions are cells of facets: small). */
#ifndef VF_TRI2D_H
#define VF_TRI2D_H

#include "vf_num.h"
#include "vf_util.h"

#include <stdint.h>

/* ne directed edges e[2i] -> e[2i+1] (point ids into xyz, 3 doubles each).
 * Where several edges leave one vertex (a boundary pinched there: a hole or
 * a spike touching another cycle) each arriving edge goes on along the first
 * leaving edge clockwise from its own reverse, which keeps the region on the
 * left; a cycle that passes a vertex twice is oriented by its exact area.
 * Appends 3 point ids per triangle, counterclockwise, to out. 0 ok; 1 when
 * the boundary is not one outer cycle with holes (an open chain, two edges
 * leaving a vertex in one direction, several outer cycles, no bridge found,
 * no ear left); -1 out of memory. */
int vf_tri2d(vf_num *nm, const double *xyz, int ax, int ay, uint32_t ne, const uint32_t *e,
             vf_u32v *out);

#endif
