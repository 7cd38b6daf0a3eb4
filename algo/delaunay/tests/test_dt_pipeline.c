/* test_dt_pipeline.c -- cdt3_tetrahedralize on points-only PLCs: the exported
 * mesh (every input point in order, positive tets, hull faces), stats and
 * events, determinism (same seed: identical arrays; other thread counts:
 * identical), the error for degenerate inputs. */
#include "core/mesh.h"
#include "predicates/predicates.h"
#include "test.h"

#include <stdlib.h>
#include <string.h>

static uint64_t rs = 99991;
static double runit(void) {
  rs ^= rs << 13;
  rs ^= rs >> 7;
  rs ^= rs << 17;
  return (double)(rs >> 11) * 0x1.0p-53;
}

static cdt3_plc *make_plc(cdt3_ctx *ctx, const double *p, uint32_t n) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  for (uint32_t i = 0; i < n; i++) {
    uint32_t id;
    REQUIRE(cdt3_plc_add_point(plc, p + 3 * i, (int)(i % 3), &id) == CDT3_OK && id == i);
  }
  return plc;
}

static uint64_t event(const cdt3_stats *st, const char *name) {
  for (size_t i = 0; i < st->nevents; i++)
    if (!strcmp(st->events[i].name, name)) return st->events[i].value;
  return UINT64_MAX;
}

int main(void) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  uint32_t n = 20000;
  double *p = malloc(3 * (size_t)n * sizeof *p);
  for (size_t i = 0; i < 3 * (size_t)n; i++) p[i] = runit();
  memcpy(p + 3 * 100, p + 3 * 7, 3 * sizeof *p); /* one duplicate */
  cdt3_plc *plc = make_plc(ctx, p, n);
  cdt3_options opt;
  cdt3_options_default(&opt);
  cdt3_mesh *m = NULL, *m2 = NULL, *m3 = NULL;
  cdt3_stats st;
  REQUIRE(cdt3_tetrahedralize(ctx, plc, &opt, &m, &st) == CDT3_OK);
  CHECK(m->npoints == n && st.points_in == n && st.points_out == n);
  CHECK(memcmp(m->xyz, p, 3 * (size_t)n * sizeof *p) == 0);
  int kinds = 1, marks = 1;
  for (uint32_t i = 0; i < n; i++) {
    kinds &= m->kind[i] == CDT3_POINT_INPUT;
    marks &= m->point_marker[i] == (int32_t)(i % 3);
  }
  CHECK(kinds);
  CHECK(marks);
  CHECK(st.tets == m->ntets && m->ntets > 6 * n);
  /* positive tets; every point but the duplicate used; hull faces see no vertex */
  uint8_t *used = calloc(n, 1);
  int pos = 1;
  for (uint32_t t = 0; t < m->ntets; t++) {
    const uint32_t *q = m->tet + 4 * t;
    pos &= q[0] < n && q[1] < n && q[2] < n && q[3] < n &&
           pred_orient3d(p + 3 * q[0], p + 3 * q[1], p + 3 * q[2], p + 3 * q[3]) > 0;
    for (int k = 0; k < 4 && q[k] < n; k++) used[q[k]] = 1;
  }
  CHECK(pos);
  uint32_t nused = 0;
  for (uint32_t i = 0; i < n; i++) nused += used[i];
  CHECK(nused == n - 1 && !used[100]);
  CHECK(m->nfaces > 0 && event(&st, "dt.hull_faces") == m->nfaces);
  int hull = 1;
  for (uint32_t f = 0; f < m->nfaces; f++) {
    const uint32_t *q = m->face + 3 * f;
    hull &= m->face_facet[f] == -1 && m->face_marker[f] == 0;
    for (uint32_t v = 0; v < n; v += 97) /* outward: no point beyond a hull face */
      hull &= pred_orient3d(p + 3 * q[0], p + 3 * q[1], p + 3 * q[2], p + 3 * v) <= 0;
  }
  CHECK(hull);
  /* Euler: V - E + F - T = 1 is checked by test_delaunay; here the face count
   * of a closed triangulated sphere: F = 2V_hull - 4, i.e. even */
  CHECK(m->nfaces % 2 == 0);
  /* the duplicate is merged before phase 1, which never sees it */
  CHECK(event(&st, "plc.points_duplicate") == 1 && event(&st, "dt.duplicate_points") == 0);
  CHECK(event(&st, "pred.insphere_filter") != UINT64_MAX);
  CHECK(event(&st, "pred.orient3d_filter") != UINT64_MAX);
  uint64_t bpt = event(&st, "dt.peak_bytes_per_tet_x100");
  CHECKF(bpt != UINT64_MAX && bpt < 4800, "peak bytes per tet x100 = %llu", (unsigned long long)bpt);
  CHECK(st.peak_bytes >= cdt3_ctx_bytes(ctx));
  /* determinism: same seed, then 2 threads */
  REQUIRE(cdt3_tetrahedralize(ctx, plc, &opt, &m2, NULL) == CDT3_OK);
  CHECK(m2->ntets == m->ntets && memcmp(m2->tet, m->tet, 16 * (size_t)m->ntets) == 0 &&
        m2->nfaces == m->nfaces && memcmp(m2->face, m->face, 12 * (size_t)m->nfaces) == 0);
  opt.threads = 2;
  REQUIRE(cdt3_tetrahedralize(ctx, plc, &opt, &m3, NULL) == CDT3_OK);
  CHECK(m3->ntets == m->ntets && memcmp(m3->tet, m->tet, 16 * (size_t)m->ntets) == 0);
  cdt3_mesh_free(m2);
  cdt3_mesh_free(m3);
  cdt3_mesh_free(m);
  cdt3_plc_free(plc);
  free(used);

  /* coplanar points: the clear error, no mesh */
  for (uint32_t i = 0; i < 200; i++) p[3 * i + 2] = 0.5;
  plc = make_plc(ctx, p, 200);
  m = (cdt3_mesh *)p; /* must be reset to NULL */
  CHECK(cdt3_tetrahedralize(ctx, plc, NULL, &m, &st) == CDT3_EINPUT && m == NULL);
  CHECKF(strstr(cdt3_ctx_error(ctx), "all 199 distinct points are coplanar: no tetrahedralization") != NULL,
         "%s", cdt3_ctx_error(ctx));
  CHECK(st.points_in == 200 && st.tets == 0);
  cdt3_plc_free(plc);

  free(p);
  CHECK(cdt3_ctx_bytes(ctx) == 0);
  cdt3_ctx_free(ctx);
  return test_done("test_dt_pipeline");
}
