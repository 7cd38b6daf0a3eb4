/* vf_ftri.h -- the triangulation check P decides a polygon facet by (exact,
 * no tolerance). A facet is projected on the coordinate plane of the largest
 * component of its Newell normal (as F projects it); there its vertices
 * (1-corner polygons included) are triangulated, its polygon edges (2-corner
 * polygons included) inserted as constraints by edge flips, and the triangles
 * of its region kept: the region is TetGen's, the part of the plane enclosed
 * by the constraints minus the cells that hold a facet hole point (the cells
 * are the sets of triangles joined across edges that are no constraint; a cell
 * reaching the convex hull across such an edge is unbounded). Then every
 * candidate segment (another facet's edge, an explicit segment) whose two
 * ends are vertices of the facet and whose interior lies in the region is
 * inserted too: an in-facet constraint, as F treats it. Last, Lawson's flips
 * make it the constrained Delaunay triangulation of the projection (exact
 * incircle; cospherical ties left as they fall), so that no needle spans a
 * vertex it nearly passes through. The facet, as P sees
 * it, is the union of the kept triangles with their vertices' real 3D
 * coordinates: for a planar facet its region exactly; for a facet whose
 * vertices are not coplanar, one piecewise linear surface through them whose
 * projection is the region, the one F's tiling is measured against.
 * A facet whose projection is not a valid region is refused (an invalid PLC
 * for P): two vertices projecting to one point, all vertices on a line in the
 * projection, a vertex on a constraint it is not an end of, two constraints
 * crossing, a hole point on a constraint. */
#ifndef VF_FTRI_H
#define VF_FTRI_H

#include "vf_num.h"
#include "vf_plc.h"

#include <stddef.h>
#include <stdint.h>

enum { VF_FT_OK = 0, VF_FT_FOLD, VF_FT_FLAT, VF_FT_ON_SEG, VF_FT_CROSS, VF_FT_HOLE, VF_FT_NOMEM };

typedef struct vf_ftri {
  uint32_t ntri;
  uint32_t *tri;      /* 3 canonical point ids per kept triangle */
  uint32_t ncon;
  uint64_t *con;      /* constraint edges (a < b: a << 32 | b), sorted, own and in-facet */
  int ax, ay;         /* the projection */
  /* on failure (VF_FT_FOLD .. VF_FT_HOLE): the points involved (canonical ids;
   * for VF_FT_HOLE w[0] is the hole's index in the facet), VF_NONE when unused */
  uint32_t w[4];
} vf_ftri;

/* Triangulates facet f of p (it has a polygon of >= 3 corners). cand: ncand
 * segments (2 canonical ids each) that may lie inside it. Returns VF_FT_OK or
 * the failure; out is filled (free it with vf_ftri_free) either way. */
int vf_ftri_build(vf_ftri *out, vf_num *nm, const vf_plc *p, uint32_t f, const uint32_t *cand,
                  uint32_t ncand);
void vf_ftri_free(vf_ftri *t);

#endif
