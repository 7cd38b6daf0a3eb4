/* test_io_util.h -- helpers shared by the io tests: exact PLC comparison and
 * checks of the "NAME:LINE: message" form of input errors. */
#ifndef CDT3_TEST_IO_UTIL_H
#define CDT3_TEST_IO_UTIL_H

#include "io/io.h"
#include "plc/plc.h"
#include "test.h"

#include <string.h>

/* Which parts of two PLCs must agree. */
enum { CMP_POINTS = 1, CMP_PMARK = 2, CMP_FACETS = 4, CMP_FMARK = 8, CMP_HOLES = 16, CMP_ALL = 31 };

/* 0 when a and b agree bit for bit in the parts selected by what; else
 * prints the first difference to stderr and returns 1. */
static inline int plc_diff(const cdt3_plc *a, const cdt3_plc *b, int what) {
#define DIFF(cond, ...)                                                                         \
  do {                                                                                          \
    if (cond) {                                                                                 \
      fprintf(stderr, "plc_diff: " __VA_ARGS__);                                                \
      fputc('\n', stderr);                                                                      \
      return 1;                                                                                 \
    }                                                                                           \
  } while (0)
  if (what & CMP_POINTS) {
    DIFF(a->npoints != b->npoints, "npoints %u vs %u", a->npoints, b->npoints);
    DIFF(a->npoints && memcmp(a->xyz, b->xyz, 3 * sizeof(double) * a->npoints),
         "point coordinates differ");
  }
  if (what & CMP_PMARK)
    for (uint32_t i = 0; i < a->npoints; i++)
      DIFF(plc_point_marker(a, i) != plc_point_marker(b, i), "point %u's markers differ", i);
  if (what & CMP_FACETS) {
    DIFF(a->nfacets != b->nfacets, "nfacets %u vs %u", a->nfacets, b->nfacets);
    DIFF(a->npolys != b->npolys, "npolys %u vs %u", a->npolys, b->npolys);
    DIFF(a->nverts != b->nverts, "nverts %u vs %u", a->nverts, b->nverts);
    DIFF(memcmp(a->facet_poly, b->facet_poly, sizeof(uint32_t) * (a->nfacets + 1)),
         "facet polygon ranges differ");
    DIFF(memcmp(a->poly_vert, b->poly_vert, sizeof(uint32_t) * (a->npolys + 1)),
         "polygon sizes differ");
    DIFF(a->nverts && memcmp(a->vert, b->vert, sizeof(uint32_t) * a->nverts),
         "polygon vertices differ");
    DIFF(memcmp(a->facet_hole, b->facet_hole, sizeof(uint32_t) * (a->nfacets + 1)),
         "facet hole ranges differ");
    DIFF(a->nfholes && memcmp(a->fhole_xyz, b->fhole_xyz, 3 * sizeof(double) * a->nfholes),
         "facet hole points differ");
    DIFF(a->nsegments != b->nsegments, "nsegments %u vs %u", a->nsegments, b->nsegments);
    DIFF(a->nsegments && memcmp(a->seg, b->seg, 2 * sizeof(uint32_t) * a->nsegments),
         "segments differ");
  }
  if (what & CMP_FMARK) {
    DIFF(a->nfacets && memcmp(a->facet_marker, b->facet_marker, sizeof(int32_t) * a->nfacets),
         "facet markers differ");
    DIFF(a->nsegments && memcmp(a->seg_marker, b->seg_marker, sizeof(int32_t) * a->nsegments),
         "segment markers differ");
  }
  if (what & CMP_HOLES) {
    DIFF(a->nholes != b->nholes, "nholes %u vs %u", a->nholes, b->nholes);
    DIFF(a->nholes && memcmp(a->hole_xyz, b->hole_xyz, 3 * sizeof(double) * a->nholes),
         "hole points differ");
    DIFF(a->nregions != b->nregions, "nregions %u vs %u", a->nregions, b->nregions);
    DIFF(a->nregions && (memcmp(a->region_xyz, b->region_xyz, 3 * sizeof(double) * a->nregions) ||
                         memcmp(a->region_attr, b->region_attr, sizeof(double) * a->nregions) ||
                         memcmp(a->region_maxvol, b->region_maxvol, sizeof(double) * a->nregions)),
         "regions differ");
  }
  return 0;
#undef DIFF
}

#endif
