/* carve.h -- after facet recovery: which tetrahedra belong to the domain, their
 * region attributes, and the output mesh (internal).
 *
 * Domain (as TetGen defines it for .poly): every tet reachable from outside
 * the convex hull, or from a tet containing a volume-hole point, without
 * crossing a subface, is removed; the rest is kept. keep_hull keeps every tet
 * (the CDT of the convex hull, hull triangles output as faces of facet -1).
 * When the facets enclose no volume at all (an open surface, a lone membrane)
 * nothing would remain: the hull is kept instead, with a warning and the
 * event carve.no_volume -- never a mesh of 0 tets.
 * Regions: the tets reachable from a region point's tet without crossing a
 * subface get its attribute (first region point wins), others 0.
 */
#ifndef CDT3_CARVE_H
#define CDT3_CARVE_H

#include "ct.h"

typedef struct cv_result {
  uint8_t *keep;      /* per tet slot of T: 1 kept */
  double *attr;       /* per tet slot: region attribute (NULL without regions) */
  int hull;           /* 1: the hull was kept (keep_hull or no enclosed volume) */
  uint64_t removed_exterior, removed_holes;
} cv_result;

/* Decides the domain on c's T (constraint bits = subfaces), then checks, as a
 * guard, that the kept tets form a CDT (every face between two kept tets that
 * is no subface locally Delaunay, exact): CDT3_EFAIL naming the first
 * offending face when one is not (facet recovery keeps that invariant, so
 * this never fires on a correct run). c is not changed. Events carve.*.
 * On success the caller frees res with cv_result_free. */
cdt3_status cv_carve(const ct *c, const cdt3_options *opt, cv_result *res);
void cv_result_free(cdt3_ctx *ctx, cv_result *res);

/* The output mesh: all input points in order, then the Steiner points used
 * by a kept tet (in insertion order) with their kinds; the kept tets; every
 * subface next to a kept tet (hull mode: every subface and every other hull
 * triangle) with its lowest input facet id and marker; every subsegment on a
 * kept tet with its segment's marker. Fills st's tets, points_out and
 * steiner_* counts. */
cdt3_status cv_output(const ct *c, const cv_result *res, cdt3_mesh **out, cdt3_stats *st);

#endif
