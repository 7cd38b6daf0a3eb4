/* vf_plccmp.h -- for the tests and the differential fuzzer: the PLC the
 * verifier's reader gives (vf_plcfile) against the one libcdt3's gives
 * (cdt3_plc, its internal layout). */
#ifndef VF_PLCCMP_H
#define VF_PLCCMP_H

#include "plc/plc.h"
#include "vf_plcfile.h"

#include <stddef.h>
#include <stdint.h>
#include <string.h>

static inline int same_d(const double *a, const double *b, size_t n) {
  return n == 0 || memcmp(a, b, n * sizeof(double)) == 0;
}
static inline int same_u(const uint32_t *a, const uint32_t *b, size_t n) {
  return n == 0 || memcmp(a, b, n * sizeof(uint32_t)) == 0;
}
static inline int same_i(const int32_t *a, const int32_t *b, size_t n) {
  return n == 0 || memcmp(a, b, n * sizeof(int32_t)) == 0;
}
/* The point markers of c (NULL: all 0) against a. */
static inline int same_pmark(const int32_t *a, const cdt3_plc *c) {
  for (uint32_t i = 0; i < c->npoints; i++)
    if (a[i] != plc_point_marker(c, i)) return 0;
  return 1;
}
static inline int same_loc(const uint64_t *a, const uint32_t *b, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (a[i] != b[i]) return 0;
  return 1;
}
/* The point lines of c (NULL: all 0) against a. */
static inline int same_ploc(const uint64_t *a, const cdt3_plc *c) {
  for (uint32_t i = 0; i < c->npoints; i++)
    if (a[i] != plc_point_line(c, i)) return 0;
  return 1;
}

/* The raw comparison: NULL when equal, else what differs. */
static inline const char *diff_raw(const vf_plcfile *f, const cdt3_plc *c) {
  if (f->npoints != c->npoints) return "number of points";
  if (!same_d(f->xyz, c->xyz, 3 * (size_t)f->npoints)) return "point coordinates";
  if (!same_pmark(f->pmarker, c)) return "point markers";
  if (!f->binary && !same_ploc(f->ploc, c)) return "point lines";
  if (f->nfacets != c->nfacets) return "number of facets";
  if (f->nfacets) {
    if (!same_u(f->fpoly, c->facet_poly, (size_t)f->nfacets + 1)) return "polygons per facet";
    if (!same_u(f->pvert, c->poly_vert, (size_t)f->npolys + 1)) return "polygon sizes";
    if (!same_u(f->vert, c->vert, f->nverts) || f->nverts != c->nverts) return "polygon corners";
    if (!same_i(f->fmarker, c->facet_marker, f->nfacets)) return "facet markers";
    if (!f->binary && !same_loc(f->floc, c->facet_line, f->nfacets)) return "facet lines";
    if (!same_u(f->fhole, c->facet_hole, (size_t)f->nfacets + 1)) return "facet hole counts";
    if (!same_d(f->fhole_xyz, c->fhole_xyz, 3 * (size_t)f->nfholes)) return "facet hole points";
  }
  if (f->nsegs != c->nsegments || !same_u(f->seg, c->seg, 2 * (size_t)f->nsegs)) return "segments";
  if (!same_i(f->smarker, c->seg_marker, f->nsegs)) return "segment markers";
  if (!same_loc(f->sloc, c->seg_line, f->nsegs)) return "segment lines";
  if (f->nvholes != c->nholes || !same_d(f->vhole_xyz, c->hole_xyz, 3 * (size_t)f->nvholes))
    return "volume holes";
  if (f->nregions != c->nregions || !same_d(f->region_xyz, c->region_xyz, 3 * (size_t)f->nregions) ||
      !same_d(f->region_attr, c->region_attr, f->nregions) ||
      !same_d(f->region_maxvol, c->region_maxvol, f->nregions))
    return "regions";
  if (f->firstnumber != c->firstnumber && f->npoints) return "index base";
  return NULL;
}

#endif
