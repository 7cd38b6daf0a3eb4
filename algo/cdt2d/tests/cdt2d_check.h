/* cdt2d_check.h -- exact checks of a facet CDT for the tests: orientation,
 * adjacency, constrained Delaunay property (under the circle test the
 * triangulation is built with, fct_cdt_incircle: the 3D in-plane circle
 * for exactly coplanar points, ties broken by rank), region consistency. Returns the
 * number of violations and prints the first few. Header-only (test code). */
#ifndef CDT3_CDT2D_CHECK_H
#define CDT3_CDT2D_CHECK_H

#include "cdt2d/cdt2d.h"
#include "predicates/predicates.h"

#include <stdio.h>

static inline int cdt2d_check(const fct_cdt *c, const char *what) {
  int bad = 0;
#define BAD(...)                                                 \
  do {                                                           \
    if (bad++ < 5) {                                             \
      fprintf(stderr, "%s: facet %u: ", what, c->facet);         \
      fprintf(stderr, __VA_ARGS__);                              \
      fputc('\n', stderr);                                       \
    }                                                            \
  } while (0)
  uint32_t live = 0;
  for (uint32_t t = 0; t < c->nt; t++) {
    if (c->tf[t] & FCT_DEAD) continue;
    live++;
    const uint32_t *v = c->tv + 3 * (size_t)t;
    if (pred_orient2d(c->uv + 2 * (size_t)v[0], c->uv + 2 * (size_t)v[1], c->uv + 2 * (size_t)v[2]) <= 0)
      BAD("triangle %u not counterclockwise", t);
    if (c->tf[t] & FCT_MARK) BAD("triangle %u left marked", t);
    for (uint32_t i = 0; i < 3; i++) {
      uint32_t o = c->tn[3 * t + i];
      uint32_t a = v[(i + 1) % 3], b = v[(i + 2) % 3];
      if (o == PLC_NONE) {
        if (!(a < 3 && b < 3)) BAD("triangle %u edge %u has no neighbour", t, i);
        continue;
      }
      uint32_t t2 = o / 3, j = o % 3;
      if (c->tf[t2] & FCT_DEAD) {
        BAD("triangle %u has a dead neighbour", t);
        continue;
      }
      if (c->tn[o] != 3 * t + i) BAD("adjacency of %u/%u not symmetric", t, i);
      const uint32_t *w = c->tv + 3 * (size_t)t2;
      if (w[(j + 1) % 3] != b || w[(j + 2) % 3] != a) BAD("edge of %u/%u does not match", t, i);
      int con1 = (c->tf[t] >> i) & 1, con2 = (c->tf[t2] >> j) & 1;
      if (con1 != con2) BAD("constraint flag of %u/%u differs on the two sides", t, i);
      if (!con1) {
        if ((c->tf[t] & FCT_IN) != (c->tf[t2] & FCT_IN)) BAD("region changes across unconstrained edge %u-%u", a, b);
        if (fct_cdt_incircle(c, v[0], v[1], v[2], w[j]) > 0)
          BAD("edge %u-%u (global %u-%u) is not locally Delaunay", a, b, c->glob[a], c->glob[b]);
      }
    }
  }
  if (live != c->nlive) BAD("live count %u != %u", live, c->nlive);
  for (uint32_t v = 0; v < c->nv; v++) {
    uint32_t k = c->vcorner[v];
    if (k == PLC_NONE || (c->tf[k / 3] & FCT_DEAD) || c->tv[k] != v) BAD("vertex %u has a bad corner", v);
    if (v >= 3 && fct_cdt_local(c, c->glob[v]) != v) BAD("vertex %u not found by its global id", v);
  }
#undef BAD
  return bad;
}

/* Twice the signed projected area of the region (floating point). */
static inline double cdt2d_region_area2(const fct_cdt *c) {
  double s = 0;
  for (uint32_t t = 0; t < c->nt; t++) {
    if ((c->tf[t] & (FCT_DEAD | FCT_IN)) != FCT_IN) continue;
    const double *a = c->uv + 2 * (size_t)c->tv[3 * t], *b = c->uv + 2 * (size_t)c->tv[3 * t + 1],
                 *d = c->uv + 2 * (size_t)c->tv[3 * t + 2];
    s += (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
  }
  return s;
}

#endif
