/* vf_test_plc.h -- tests build PLCs with libcdt3's public API (cdt3.h) and
 * hand them to the verifier as if its reader had read them: the accessors'
 * data into a vf_plcfile (no locations), then vf_plc_from_file. */
#ifndef VF_TEST_PLC_H
#define VF_TEST_PLC_H

#include "cdt3.h"
#include "vf_plc.h"
#include "vf_rd.h"

#include <string.h>

static inline int vf_test_plc_from_cdt3(vf_plc *out, const cdt3_plc *src, char *err, size_t errlen) {
  vf_plcfile pf;
  memset(&pf, 0, sizeof pf);
  pf.firstnumber = 1;
  vf_rd r;
  vf_rd_init(&r, "test", "", 0, 0, &pf, err, errlen);
  int rc = 0;
  for (uint32_t i = 0; !rc && i < cdt3_plc_npoints(src); i++)
    rc = vf_rd_point(&r, cdt3_plc_points(src) + 3 * (size_t)i, cdt3_plc_point_markers(src) ? cdt3_plc_point_markers(src)[i] : 0, 0, NULL);
  for (uint32_t f = 0; !rc && f < cdt3_plc_nfacets(src); f++) {
    uint32_t np = cdt3_plc_facet_npolygons(src, f), sz[64], vv[1024], nv = 0;
    if (np > 64) return -1; /* tests' PLCs are small */
    for (uint32_t q = 0; q < np; q++) {
      const uint32_t *v = cdt3_plc_facet_polygon(src, f, q, &sz[q]);
      if (nv + sz[q] > 1024) return -1;
      for (uint32_t j = 0; j < sz[q]; j++) vv[nv++] = v[j];
    }
    rc = vf_rd_facet(&r, np, sz, vv, cdt3_plc_facet_nholes(src, f), cdt3_plc_facet_holes(src, f),
                     cdt3_plc_facet_marker(src, f), 0);
  }
  for (uint32_t s = 0; !rc && s < cdt3_plc_nsegments(src); s++) {
    uint32_t a, b;
    int32_t mk;
    cdt3_plc_segment(src, s, &a, &b, &mk);
    rc = vf_rd_segment(&r, a, b, mk, 0);
  }
  for (uint32_t h = 0; !rc && h < cdt3_plc_nholes(src); h++) rc = vf_rd_vhole(&r, cdt3_plc_holes(src) + 3 * h);
  for (uint32_t g = 0; !rc && g < cdt3_plc_nregions(src); g++) {
    double attr, mv;
    const double *x = cdt3_plc_region(src, g, &attr, &mv);
    rc = vf_rd_region(&r, x, attr, mv);
  }
  if (rc) {
    vf_plcfile_free(&pf);
    return -1;
  }
  return vf_plc_from_file(out, &pf, "test", err, errlen);
}

#endif
