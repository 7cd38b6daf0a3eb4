/* plc.h -- the in-memory PLC as read from a file or built by the API (internal).
 *
 * Layout (CSR style, all 0-based):
 *   points     xyz[3*i..3*i+2], marker[i], line[i] (source line, 0 = none)
 *   facets     polygons facet_poly[f] .. facet_poly[f+1]-1, marker, source line,
 *              hole points facet_hole[f] .. facet_hole[f+1]-1 in fhole_xyz
 *   polygons   vertices poly_vert[p] .. poly_vert[p+1]-1 of vert[]; a polygon of
 *              1 vertex is a point in the facet, of 2 a segment in it
 *   segments   explicit edges seg[2*s], seg[2*s+1], seg_marker[s], seg_line[s]
 *   holes      volume hole points hole_xyz[3*h..]
 *   regions    region_xyz[3*r..], region_attr[r], region_maxvol[r]
 * Facet region (as TetGen reads .poly): the part of the facet's plane enclosed by
 * its polygons' edges, minus the areas that hold a hole point.
 * The arrays of facet_poly, poly_vert and facet_hole always have a leading 0,
 * so facet_poly[nfacets] == npolys etc. hold even when empty.
 */
#ifndef CDT3_PLC_H
#define CDT3_PLC_H

#include "core.h"

struct cdt3_plc {
  cdt3_ctx *ctx;
  char *name;          /* source file for messages ("" when built in memory) */
  char *points_file;   /* the .node a .poly/.smesh took its points from, or NULL */
  int firstnumber;     /* index base the source file used (0 or 1); writers reuse it */

  uint32_t npoints;
  size_t cap_points;
  double *xyz;
  /* Per-point marker and source line, each NULL while every value added is 0
   * (points added through the API, or from a format without markers): a
   * points-only PLC of n points then holds 24n bytes, not 32n. Read them
   * through plc_point_marker / plc_point_line. */
  int32_t *point_marker;
  uint32_t *point_line;

  uint32_t nfacets;
  size_t cap_facets; /* of facet_marker, facet_line */
  size_t cap_fpoly;  /* of facet_poly, facet_hole (they hold nfacets+1) */
  uint32_t *facet_poly; /* nfacets+1 */
  uint32_t *facet_hole; /* nfacets+1 */
  int32_t *facet_marker;
  uint32_t *facet_line;

  uint32_t npolys;
  size_t cap_polys; /* of poly_vert (npolys+1) */
  uint32_t *poly_vert; /* npolys+1 */

  uint32_t nverts;
  size_t cap_verts;
  uint32_t *vert;

  uint32_t nfholes;
  size_t cap_fholes;
  double *fhole_xyz;

  uint32_t nsegments;
  size_t cap_segments;
  uint32_t *seg;
  int32_t *seg_marker;
  uint32_t *seg_line;

  uint32_t nholes;
  size_t cap_holes;
  double *hole_xyz;

  uint32_t nregions;
  size_t cap_regions;
  double *region_xyz;
  double *region_attr;
  double *region_maxvol;
};

static inline int32_t plc_point_marker(const cdt3_plc *plc, uint32_t i) {
  return plc->point_marker ? plc->point_marker[i] : 0;
}
static inline uint32_t plc_point_line(const cdt3_plc *plc, uint32_t i) {
  return plc->point_line ? plc->point_line[i] : 0;
}

/* Source lines: readers record where each element came from, so later checks
 * (validation, merging) can report "FILE:LINE: facet 12 ...". */
cdt3_status plc_add_point_line(cdt3_plc *plc, const double xyz[3], int marker, uint32_t line,
                               uint32_t *id);
cdt3_status plc_add_facet_line(cdt3_plc *plc, uint32_t npolys, const uint32_t *sizes,
                               const uint32_t *verts, uint32_t nholes, const double *holes,
                               int marker, uint32_t line, uint32_t *id);
cdt3_status plc_add_segment_line(cdt3_plc *plc, uint32_t a, uint32_t b, int marker,
                                 uint32_t line);
/* Sets the name used in messages (copied). */
cdt3_status plc_set_name(cdt3_plc *plc, const char *name);
/* Records the file the points were read from (copied; see cdt3_plc_points_file). */
cdt3_status plc_set_points_file(cdt3_plc *plc, const char *path);
/* Deep copy into *out (same context). */
cdt3_status plc_clone(const cdt3_plc *plc, cdt3_plc **out);

/* Number of polygons / vertices of facet f, polygon p. */
static inline uint32_t plc_facet_npolys(const cdt3_plc *plc, uint32_t f) {
  return plc->facet_poly[f + 1] - plc->facet_poly[f];
}
static inline uint32_t plc_poly_nverts(const cdt3_plc *plc, uint32_t p) {
  return plc->poly_vert[p + 1] - plc->poly_vert[p];
}
static inline const uint32_t *plc_poly_verts(const cdt3_plc *plc, uint32_t p) {
  return plc->vert + plc->poly_vert[p];
}

#endif
