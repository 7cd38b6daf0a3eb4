/* test_plc.c -- the PLC container: building, checks on bad elements, clone. */
#include "plc/plc.h"
#include "test.h"

#include <math.h>
#include <string.h>

int main(void) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  /* A unit cube. */
  for (int i = 0; i < 8; i++) {
    double p[3] = {i & 1, (i >> 1) & 1, (i >> 2) & 1};
    uint32_t id;
    REQUIRE(cdt3_plc_add_point(plc, p, 0, &id) == CDT3_OK);
    CHECK(id == (uint32_t)i);
  }
  static const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  uint32_t four = 4;
  for (int f = 0; f < 6; f++)
    REQUIRE(cdt3_plc_add_facet(plc, 1, &four, quads[f], 0, NULL, f + 1, NULL) == CDT3_OK);
  CHECK(cdt3_plc_npoints(plc) == 8 && cdt3_plc_nfacets(plc) == 6);
  CHECK(plc->facet_poly[6] == 6 && plc->poly_vert[6] == 24);
  CHECK(plc_poly_verts(plc, 3)[1] == 6 && plc->facet_marker[5] == 6);

  /* A facet with two polygons and a hole point. */
  uint32_t sizes[2] = {3, 2}, verts[5] = {0, 1, 2, 3, 4};
  double hole[3] = {0.1, 0.1, 0};
  uint32_t fid;
  REQUIRE(cdt3_plc_add_facet(plc, 2, sizes, verts, 1, hole, -3, &fid) == CDT3_OK);
  CHECK(fid == 6 && plc_facet_npolys(plc, 6) == 2 && plc_poly_nverts(plc, 7) == 2);
  CHECK(plc->facet_hole[7] - plc->facet_hole[6] == 1 && plc->fhole_xyz[0] == 0.1);

  /* Bad elements are refused with a message and leave the PLC unchanged. */
  uint32_t bad[3] = {0, 1, 99};
  uint32_t three = 3, zero = 0;
  CHECK(cdt3_plc_add_facet(plc, 1, &three, bad, 0, NULL, 0, NULL) == CDT3_EINPUT);
  CHECK(strstr(cdt3_ctx_error(ctx), "vertex 99") != NULL);
  CHECK(cdt3_plc_add_facet(plc, 1, &zero, bad, 0, NULL, 0, NULL) == CDT3_EINPUT);
  CHECK(cdt3_plc_nfacets(plc) == 7);
  double nanp[3] = {0, NAN, 0}, infp[3] = {INFINITY, 0, 0};
  CHECK(cdt3_plc_add_point(plc, nanp, 0, NULL) == CDT3_EINPUT);
  CHECK(cdt3_plc_add_point(plc, infp, 0, NULL) == CDT3_EINPUT);
  CHECK(cdt3_plc_add_segment(plc, 0, 8, 0) == CDT3_EINPUT);
  CHECK(cdt3_plc_npoints(plc) == 8);

  REQUIRE(cdt3_plc_add_segment(plc, 0, 7, 5) == CDT3_OK);
  double h[3] = {0.5, 0.5, 0.5};
  REQUIRE(cdt3_plc_add_hole(plc, h) == CDT3_OK);
  REQUIRE(cdt3_plc_add_region(plc, h, 2.5, -1) == CDT3_OK);

  /* Many facets exercise growth of every array. */
  for (int i = 0; i < 5000; i++)
    REQUIRE(cdt3_plc_add_facet(plc, 1, &three, verts, 0, NULL, i, NULL) == CDT3_OK);
  CHECK(plc->nfacets == 5007 && plc->facet_poly[5007] == plc->npolys);

  cdt3_plc *c;
  REQUIRE(plc_clone(plc, &c) == CDT3_OK);
  CHECK(c->npoints == plc->npoints && c->nfacets == plc->nfacets && c->nverts == plc->nverts);
  CHECK(!memcmp(c->vert, plc->vert, plc->nverts * sizeof(uint32_t)));
  CHECK(!memcmp(c->poly_vert, plc->poly_vert, (plc->npolys + 1) * sizeof(uint32_t)));
  CHECK(!memcmp(c->facet_marker, plc->facet_marker, plc->nfacets * sizeof(int32_t)));
  CHECK(c->nsegments == 1 && c->seg_marker[0] == 5 && c->nholes == 1 && c->nregions == 1);
  CHECK(c->region_attr[0] == 2.5 && c->nfholes == 1);
  cdt3_plc_free(c);
  cdt3_plc_free(plc);

  /* Point markers and lines: no array while every value is 0; the first
   * nonzero one makes it, with 0 for the points before; grown with the points
   * after; kept by a clone. */
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  for (int i = 0; i < 40; i++) {
    double p[3] = {i, i * i, 1};
    REQUIRE(cdt3_plc_add_point(plc, p, 0, NULL) == CDT3_OK);
  }
  CHECK(cdt3_plc_point_markers(plc) == NULL && plc->point_line == NULL);
  CHECK(plc_point_marker(plc, 39) == 0 && plc_point_line(plc, 39) == 0);
  double q[3] = {-1, 0, 0};
  REQUIRE(cdt3_plc_add_point(plc, q, -7, NULL) == CDT3_OK);
  CHECK(plc->point_line == NULL);
  for (int i = 0; i < 100; i++) REQUIRE(plc_add_point_line(plc, q, 0, i == 50 ? 12 : 0, NULL) == CDT3_OK);
  const int32_t *pm = cdt3_plc_point_markers(plc);
  CHECK(pm && pm[0] == 0 && pm[39] == 0 && pm[40] == -7 && pm[41] == 0 && pm[140] == 0);
  CHECK(plc_point_line(plc, 91) == 12 && plc_point_line(plc, 90) == 0 && plc_point_line(plc, 140) == 0);
  REQUIRE(plc_clone(plc, &c) == CDT3_OK);
  CHECK(c->npoints == 141 && plc_point_marker(c, 40) == -7 && plc_point_line(c, 91) == 12);
  CHECK(plc_point_marker(c, 140) == 0 && plc_point_line(c, 0) == 0);
  cdt3_plc_free(c);
  cdt3_plc_free(plc);
  CHECK(cdt3_ctx_bytes(ctx) == 0);
  cdt3_ctx_free(ctx);
  return test_done("test_plc");
}
