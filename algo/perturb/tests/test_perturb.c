/* test_perturb.c -- the perturbation modes on PLCs built in memory: each
 * mode's effect, determinism, hole and region points, refused arguments. */
#include "perturb/perturb.h"
#include "test.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* A box [0,sx]x[0,sy]x[0,sz] with a facet hole point on its bottom, a volume
 * hole point and a region point inside; a shifted origin makes the
 * coordinates need more bits than the corner values. */
static cdt3_plc *make_box(cdt3_ctx *ctx, double sx, double sy, double sz) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  for (int i = 0; i < 8; i++) {
    double p[3] = {0.1 + sx * (i & 1), -0.3 + sy * ((i >> 1) & 1), 7 + sz * ((i >> 2) & 1)};
    REQUIRE(cdt3_plc_add_point(plc, p, i, NULL) == CDT3_OK);
  }
  static const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  uint32_t four = 4;
  double fh[3] = {0.1 + 0.25 * sx, -0.3 + 0.25 * sy, 7};
  for (int f = 0; f < 6; f++)
    REQUIRE(cdt3_plc_add_facet(plc, 1, &four, quads[f], f == 0, fh, f + 1, NULL) == CDT3_OK);
  double vh[3] = {0.1 + 0.5 * sx, -0.3 + 0.5 * sy, 7 + 0.5 * sz};
  double rg[3] = {0.1 + 0.2 * sx, -0.3 + 0.7 * sy, 7 + 0.4 * sz};
  REQUIRE(cdt3_plc_add_hole(plc, vh) == CDT3_OK);
  REQUIRE(cdt3_plc_add_region(plc, rg, 5, -1) == CDT3_OK);
  return plc;
}

static cdt3_plc *clone(const cdt3_plc *p) {
  cdt3_plc *c;
  REQUIRE(plc_clone(p, &c) == CDT3_OK);
  return c;
}

static double dist(const double *a, const double *b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
              (a[2] - b[2]) * (a[2] - b[2]));
}

/* Largest change of a distance between any two of the points, holes and the
 * region point, relative to the diagonal. */
static double max_distance_change(const cdt3_plc *a, const cdt3_plc *b) {
  double pa[11][3], pb[11][3];
  for (int i = 0; i < 8; i++)
    for (int k = 0; k < 3; k++) pa[i][k] = a->xyz[3 * i + k], pb[i][k] = b->xyz[3 * i + k];
  for (int k = 0; k < 3; k++) {
    pa[8][k] = a->fhole_xyz[k], pb[8][k] = b->fhole_xyz[k];
    pa[9][k] = a->hole_xyz[k], pb[9][k] = b->hole_xyz[k];
    pa[10][k] = a->region_xyz[k], pb[10][k] = b->region_xyz[k];
  }
  double worst = 0;
  for (int i = 0; i < 11; i++)
    for (int j = i + 1; j < 11; j++) worst = fmax(worst, fabs(dist(pa[i], pa[j]) - dist(pb[i], pb[j])));
  return worst / ptb_diagonal(a, NULL, NULL);
}

static int same_coords(const cdt3_plc *a, const cdt3_plc *b) {
  return !memcmp(a->xyz, b->xyz, 3 * sizeof(double) * a->npoints) &&
         !memcmp(a->fhole_xyz, b->fhole_xyz, 3 * sizeof(double) * a->nfholes) &&
         !memcmp(a->hole_xyz, b->hole_xyz, 3 * sizeof(double) * a->nholes) &&
         !memcmp(a->region_xyz, b->region_xyz, 3 * sizeof(double) * a->nregions);
}

static void test_rotation_matrix(void) {
  core_rng rng;
  core_rng_seed(&rng, 42);
  for (int t = 0; t < 200; t++) {
    double R[9];
    ptb_rotation_matrix(&rng, t % 2 ? 0 : 1e-3 * t, R);
    double worst = 0;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double d = R[3 * i] * R[3 * j] + R[3 * i + 1] * R[3 * j + 1] + R[3 * i + 2] * R[3 * j + 2];
        worst = fmax(worst, fabs(d - (i == j)));
      }
    double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
                 R[2] * (R[3] * R[7] - R[4] * R[6]);
    CHECKF(worst < 1e-15, "R R^T - I = %g", worst);
    CHECKF(fabs(det - 1) < 1e-15, "det R = %.17g", det);
  }
}

static void test_rotate(cdt3_ctx *ctx) {
  cdt3_plc *base = make_box(ctx, 1, 2, 0.5);
  cdt3_plc *a = clone(base), *b = clone(base), *c = clone(base);
  ptb_report rep;
  REQUIRE(ptb_apply(a, PTB_ROTATE, 0, 7, &rep) == CDT3_OK);
  REQUIRE(ptb_apply(b, PTB_ROTATE, 0, 7, NULL) == CDT3_OK);
  REQUIRE(ptb_apply(c, PTB_ROTATE, 0, 8, NULL) == CDT3_OK);
  CHECK(same_coords(a, b));  /* deterministic */
  CHECK(!same_coords(a, c)); /* the seed matters */
  CHECK(rep.npoints == 8 && rep.nmoved == 8 && rep.max_disp > 0.1);
  double dd = max_distance_change(base, a);
  CHECKF(dd < 1e-15, "relative distance change %g", dd);
  /* The bottom facet z = 7 is no longer axis-aligned: its points differ in z. */
  CHECK(a->xyz[2] != a->xyz[5] || a->xyz[2] != a->xyz[8]);
  /* Connectivity and markers are untouched. */
  CHECK(a->nfacets == 6 && a->nverts == 24 && !memcmp(a->vert, base->vert, 24 * sizeof(uint32_t)));
  CHECK(plc_point_marker(a, 5) == 5 && a->facet_marker[3] == 4 && a->region_attr[0] == 5);

  /* A small angle moves each point by at most angle * distance to the centre. */
  cdt3_plc *s = clone(base);
  REQUIRE(ptb_apply(s, PTB_ROTATE, 1e-6, 3, &rep) == CDT3_OK);
  CHECKF(rep.max_disp <= 1e-6 * 0.5 * rep.diag * (1 + 1e-9) && rep.max_disp > 1e-9 * rep.diag,
         "small rotation moved %g (diag %g)", rep.max_disp, rep.diag);
  CHECK(max_distance_change(base, s) < 1e-15);
  CHECK(ptb_apply(s, PTB_ROTATE, INFINITY, 3, NULL) == CDT3_EUSAGE);
  cdt3_plc_free(s);
  cdt3_plc_free(a);
  cdt3_plc_free(b);
  cdt3_plc_free(c);
  cdt3_plc_free(base);
}

static void test_jitter(cdt3_ctx *ctx) {
  cdt3_plc *base = make_box(ctx, 1, 1, 1);
  double eps = 1e-6, diag = ptb_diagonal(base, NULL, NULL);
  cdt3_plc *a = clone(base), *b = clone(base), *z = clone(base);
  ptb_report rep;
  REQUIRE(ptb_apply(a, PTB_JITTER, eps, 11, &rep) == CDT3_OK);
  REQUIRE(ptb_apply(b, PTB_JITTER, eps, 11, NULL) == CDT3_OK);
  CHECK(same_coords(a, b));
  CHECK(rep.nmoved == 8);
  double worst = 0, sum = 0;
  for (int i = 0; i < 24; i++) {
    double d = fabs(a->xyz[i] - base->xyz[i]);
    worst = fmax(worst, d), sum += d;
  }
  /* Within eps * diag per coordinate (one rounding of slack), and not tiny
   * on average: uniform moves average eps * diag / 2. */
  CHECKF(worst <= eps * diag * (1 + 1e-12), "jitter moved %g > %g", worst, eps * diag);
  CHECKF(sum / 24 > 0.1 * eps * diag, "mean move %g", sum / 24);
  /* Hole and region points stay. */
  CHECK(!memcmp(a->hole_xyz, base->hole_xyz, 3 * sizeof(double)));
  CHECK(!memcmp(a->region_xyz, base->region_xyz, 3 * sizeof(double)));
  REQUIRE(ptb_apply(z, PTB_JITTER, 0, 11, &rep) == CDT3_OK);
  CHECK(rep.nmoved == 0 && same_coords(z, base));
  CHECK(ptb_apply(z, PTB_JITTER, -1, 11, NULL) == CDT3_EUSAGE);
  CHECK(ptb_apply(z, PTB_JITTER, NAN, 11, NULL) == CDT3_EUSAGE);
  CHECK(same_coords(z, base));
  cdt3_plc_free(a);
  cdt3_plc_free(b);
  cdt3_plc_free(z);
  cdt3_plc_free(base);
}

static void test_float32(cdt3_ctx *ctx) {
  cdt3_plc *base = make_box(ctx, 1.0 / 3, 0.1, 1e-3);
  cdt3_plc *a = clone(base);
  ptb_report rep;
  REQUIRE(ptb_apply(a, PTB_FLOAT32, 0, 0, &rep) == CDT3_OK);
  CHECK(rep.nmoved > 0);
  for (int i = 0; i < 24; i++) {
    CHECK((double)(float)a->xyz[i] == a->xyz[i]);
    CHECK(fabs(a->xyz[i] - base->xyz[i]) <= FLT_EPSILON * fabs(base->xyz[i]));
  }
  for (int k = 0; k < 3; k++)
    CHECK((double)(float)a->hole_xyz[k] == a->hole_xyz[k] &&
          (double)(float)a->fhole_xyz[k] == a->fhole_xyz[k] &&
          (double)(float)a->region_xyz[k] == a->region_xyz[k]);
  /* Idempotent. */
  cdt3_plc *b = clone(a);
  REQUIRE(ptb_apply(b, PTB_FLOAT32, 0, 0, &rep) == CDT3_OK);
  CHECK(rep.nmoved == 0 && same_coords(a, b));
  /* Beyond float range: refused, unchanged. */
  double big[3] = {1e300, 0, 0};
  REQUIRE(cdt3_plc_add_point(b, big, 0, NULL) == CDT3_OK);
  cdt3_plc *bb = clone(b);
  CHECK(ptb_apply(b, PTB_FLOAT32, 0, 0, NULL) == CDT3_EINPUT);
  CHECK(strstr(cdt3_ctx_error(ctx), "point 8") != NULL);
  CHECK(same_coords(b, bb));
  cdt3_plc_free(a);
  cdt3_plc_free(b);
  cdt3_plc_free(bb);
  cdt3_plc_free(base);
}

static void test_snap(cdt3_ctx *ctx) {
  cdt3_plc *base = make_box(ctx, 1, 1.1, 0.9);
  double eps = 1e-3, h = eps * ptb_diagonal(base, NULL, NULL);
  cdt3_plc *a = clone(base), *b = clone(base);
  REQUIRE(ptb_apply(a, PTB_SNAP, eps, 0, NULL) == CDT3_OK);
  REQUIRE(ptb_apply(b, PTB_SNAP, eps, 99, NULL) == CDT3_OK); /* the seed is unused */
  CHECK(same_coords(a, b));
  for (int i = 0; i < 24; i++) {
    double k = a->xyz[i] / h;
    CHECKF(fabs(k - nearbyint(k)) < 1e-9, "%.17g / %.17g = %.17g is not on the grid", a->xyz[i], h, k);
    CHECK(fabs(a->xyz[i] - base->xyz[i]) <= 0.5 * h * (1 + 1e-9));
  }
  /* Points closer than the spacing on every axis coincide after snapping. */
  cdt3_plc *c = clone(base);
  double q[3] = {base->xyz[0] + 0.01 * h, base->xyz[1] - 0.01 * h, base->xyz[2]};
  REQUIRE(cdt3_plc_add_point(c, q, 0, NULL) == CDT3_OK);
  REQUIRE(ptb_apply(c, PTB_SNAP, eps, 0, NULL) == CDT3_OK);
  CHECK(!memcmp(c->xyz, c->xyz + 24, 3 * sizeof(double)));
  /* A coarse grid collapses the box onto few values. */
  cdt3_plc *d = clone(base);
  REQUIRE(ptb_apply(d, PTB_SNAP, 10, 0, NULL) == CDT3_OK);
  for (int i = 0; i < 24; i++) CHECK(d->xyz[i] == 0 || fabs(d->xyz[i]) >= 10 * 1.5);
  CHECK(ptb_apply(d, PTB_SNAP, 0, 0, NULL) == CDT3_EUSAGE);
  CHECK(ptb_apply(d, PTB_SNAP, -1e-3, 0, NULL) == CDT3_EUSAGE);
  CHECK(ptb_apply(d, PTB_SNAP, 1e-320, 0, NULL) == CDT3_EINPUT);
  cdt3_plc_free(a);
  cdt3_plc_free(b);
  cdt3_plc_free(c);
  cdt3_plc_free(d);
  cdt3_plc_free(base);
}

static void test_edge_cases(cdt3_ctx *ctx) {
  ptb_mode m;
  CHECK(ptb_mode_parse("rotate", &m) == 0 && m == PTB_ROTATE);
  CHECK(ptb_mode_parse("snap", &m) == 0 && m == PTB_SNAP);
  CHECK(ptb_mode_parse("float", &m) != 0 && ptb_mode_parse(NULL, &m) != 0);
  CHECK(!strcmp(ptb_mode_name(PTB_FLOAT32), "float32"));
  cdt3_plc *e;
  REQUIRE(cdt3_plc_new(ctx, &e) == CDT3_OK);
  for (int mode = 0; mode < 4; mode++) CHECK(ptb_apply(e, (ptb_mode)mode, 0.1, 1, NULL) == CDT3_OK);
  double p[3] = {1, 2, 3};
  REQUIRE(cdt3_plc_add_point(e, p, 0, NULL) == CDT3_OK);
  REQUIRE(cdt3_plc_add_point(e, p, 0, NULL) == CDT3_OK);
  CHECK(ptb_apply(e, PTB_SNAP, 0.1, 1, NULL) == CDT3_EINPUT); /* no extent */
  CHECK(ptb_apply(e, PTB_ROTATE, 0, 1, NULL) == CDT3_OK);     /* about the point itself */
  CHECK(e->xyz[0] == 1 && e->xyz[4] == 2 && e->xyz[5] == 3);
  CHECK(ptb_apply(e, (ptb_mode)9, 0.1, 1, NULL) == CDT3_EUSAGE);
  cdt3_plc_free(e);
}

int main(void) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  test_rotation_matrix();
  test_rotate(ctx);
  test_jitter(ctx);
  test_float32(ctx);
  test_snap(ctx);
  test_edge_cases(ctx);
  CHECK(cdt3_ctx_bytes(ctx) == 0); /* nothing leaked through the context */
  cdt3_ctx_free(ctx);
  return test_done("test_perturb");
}
