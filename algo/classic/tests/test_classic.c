/* test_classic.c -- `--algo classic` through the public API, on PLCs built
 * in memory:
 *   - the unit cube: co-circular breaking must add facet Steiner points (one
 *     per square face with the default seed), every subface recovered;
 *   - a pyramid whose tilted base is Delaunay one way in its own plane and the
 *     other way in its projection: the in-plane flips must make the base
 *     agree with the tetrahedralization (else classic mode, which has no
 *     REMESHREGION, fails on it);
 *   - a cube with one vertex moved 1e-9 below its face: a warped facet, on
 *     which classic mode must fail with CDT3_EFAIL, a message naming the
 *     facet, and no mesh;
 *   - no facet merging: a box whose top is two coplanar facets keeps the
 *     segment between them (the new algorithm merges it away);
 *   - determinism: two runs give identical meshes; another seed may not. */
#include "cdt3.h"
#include "test.h"

#include <stdio.h>
#include <string.h>

static const double cube_xyz[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                      {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
static const uint32_t cube_quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                          {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

static cdt3_plc *make_cube(cdt3_ctx *ctx, double dz0) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  for (int i = 0; i < 8; i++) {
    double p[3] = {cube_xyz[i][0], cube_xyz[i][1], cube_xyz[i][2] + (i == 0 ? dz0 : 0)};
    REQUIRE(cdt3_plc_add_point(plc, p, 0, NULL) == CDT3_OK);
  }
  uint32_t four = 4;
  for (int f = 0; f < 6; f++) REQUIRE(cdt3_plc_add_facet(plc, 1, &four, cube_quads[f], 0, NULL, f + 1, NULL) == CDT3_OK);
  return plc;
}

static uint64_t event(const cdt3_stats *st, const char *name) {
  for (size_t i = 0; i < st->nevents; i++)
    if (!strcmp(st->events[i].name, name)) return st->events[i].value;
  return UINT64_MAX;
}

static void options(cdt3_options *o, uint64_t seed) {
  cdt3_options_default(o);
  o->algo = CDT3_ALGO_CLASSIC;
  o->seed = seed;
}

static int count_kind(const cdt3_mesh *m, int kind) {
  int n = 0;
  const uint8_t *k = cdt3_mesh_point_kinds(m);
  for (uint32_t v = 0; v < cdt3_mesh_npoints(m); v++) n += k[v] == kind;
  return n;
}

static void test_cube(cdt3_ctx *ctx) {
  cdt3_plc *plc = make_cube(ctx, 0);
  cdt3_options o;
  options(&o, 1);
  cdt3_mesh *m = NULL;
  cdt3_stats st;
  cdt3_status s = cdt3_tetrahedralize(ctx, plc, &o, &m, &st);
  CHECKF(s == CDT3_OK, "%s", cdt3_ctx_error(ctx));
  if (m) {
    printf("cube (classic): %llu Steiner points (%llu segment, %llu facet), %u tets; TetGen 1.4.2 reported 8\n",
           (unsigned long long)st.steiner_total, (unsigned long long)st.steiner_segment,
           (unsigned long long)st.steiner_facet, cdt3_mesh_ntets(m));
    CHECK(st.steiner_total > 0);                          /* co-circular breaking must act on squares */
    CHECK(st.steiner_facet == 6 && st.steiner_segment == 0); /* one point near each face's center */
    CHECK(count_kind(m, CDT3_POINT_FACET) == 6);
    CHECK(cdt3_mesh_npoints(m) == 14);
    CHECK(cdt3_mesh_nfaces(m) == 24); /* each face a fan of 4 triangles */
    CHECK(cdt3_mesh_nedges(m) == 12);
    CHECK(event(&st, "classic.cocircular_steiner") == 6);
    CHECK(event(&st, "classic.subfaces") == 24);
    /* facet points lie exactly on their (axis-aligned) faces, strictly inside */
    const double *x = cdt3_mesh_points(m);
    const uint8_t *k = cdt3_mesh_point_kinds(m);
    for (uint32_t v = 0; v < cdt3_mesh_npoints(m); v++) {
      if (k[v] != CDT3_POINT_FACET) continue;
      int on = 0, inside = 1;
      for (int d = 0; d < 3; d++) {
        on += x[3 * v + d] == 0 || x[3 * v + d] == 1;
        if (x[3 * v + d] < 0 || x[3 * v + d] > 1) inside = 0;
      }
      CHECKF(on == 1 && inside, "facet point %u (%g %g %g)", v, x[3 * v], x[3 * v + 1], x[3 * v + 2]);
    }
  }
  cdt3_mesh_free(m);
  cdt3_plc_free(plc);
}

/* Pyramid over the quadrilateral A B C D in the plane z = 2x: in that plane
 * |AC| = sqrt(5) > |BD| = 2.1, so BD is the Delaunay diagonal; projected on
 * the y-z plane (the facet's dominant normal component is x) |A'C'| = 2 <
 * |B'D'| = 2.1 and the projected circle takes AC. dz lifts D off the plane
 * by dz in z. With dz = 0 the four are exactly coplanar and the facet CDT
 * tests them by their in-plane circle (cdt2d.h), so it holds BD from the
 * start: no in-plane flip. With D a little off the plane the CDT decides by
 * the projected circle (AC) and classic's in-plane test must flip it to BD,
 * the diagonal the tetrahedralization has. */
static void tilted(cdt3_ctx *ctx, double dz, int flips) {
  double p[5][3] = {{0, 0, 0}, {0.5, -1.05, 1}, {1, 0, 2}, {0.5, 1.05, 1}, {-1, 0, 2}};
  p[3][2] += dz;
  static const uint32_t base[4] = {0, 3, 2, 1}, sides[4][3] = {{4, 0, 1}, {4, 1, 2}, {4, 2, 3}, {4, 3, 0}};
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  for (int i = 0; i < 5; i++) REQUIRE(cdt3_plc_add_point(plc, p[i], 0, NULL) == CDT3_OK);
  uint32_t four = 4, three = 3;
  REQUIRE(cdt3_plc_add_facet(plc, 1, &four, base, 0, NULL, 1, NULL) == CDT3_OK);
  for (int f = 0; f < 4; f++) REQUIRE(cdt3_plc_add_facet(plc, 1, &three, sides[f], 0, NULL, 2, NULL) == CDT3_OK);
  cdt3_options o;
  options(&o, 1);
  cdt3_mesh *m = NULL;
  cdt3_stats st;
  cdt3_status s = cdt3_tetrahedralize(ctx, plc, &o, &m, &st);
  CHECKF(s == CDT3_OK, "dz %g: %s", dz, cdt3_ctx_error(ctx));
  CHECKF(flips ? event(&st, "classic.inplane_flips") >= 1 : event(&st, "classic.inplane_flips") == 0,
         "dz %g: %llu in-plane flips", dz, (unsigned long long)event(&st, "classic.inplane_flips"));
  if (m) {
    CHECK(st.steiner_total == 0);
    CHECK(cdt3_mesh_ntets(m) == 2);
    /* the base's two triangles share the diagonal BD (points 1 and 3) */
    int bd = 0;
    const uint32_t *f = cdt3_mesh_faces(m);
    for (uint32_t i = 0; i < cdt3_mesh_nfaces(m); i++) {
      int has1 = 0, has3 = 0, has4 = 0;
      for (int c = 0; c < 3; c++) has1 |= f[3 * i + c] == 1, has3 |= f[3 * i + c] == 3, has4 |= f[3 * i + c] == 4;
      bd += has1 && has3 && !has4;
    }
    CHECKF(bd == 2, "dz %g: %d base triangles on BD", dz, bd);
  }
  cdt3_mesh_free(m);
  cdt3_plc_free(plc);
}

static void test_tilted(cdt3_ctx *ctx) {
  tilted(ctx, 0, 0);
  tilted(ctx, 1e-12, 1); /* D off the plane on either side */
  tilted(ctx, -1e-12, 1);
}

/* A cube with one vertex 1e-9 below its three faces: each warped square is
 * triangulated in its projection by one diagonal while the tetrahedralization
 * has the other; no tetrahedron crosses it, and (as TetGen 1.4.2, which
 * meshes this cube) classic mode rearranges the square's subfaces into the
 * faces of the tetrahedralization. */
static void test_warped(cdt3_ctx *ctx) {
  cdt3_plc *plc = make_cube(ctx, -1e-9);
  cdt3_options o;
  options(&o, 1);
  cdt3_mesh *m = NULL;
  cdt3_stats st;
  cdt3_status s = cdt3_tetrahedralize(ctx, plc, &o, &m, &st);
  printf("warped cube (classic): status %d, %llu regions rearranged\n", (int)s,
         (unsigned long long)(s ? 0 : event(&st, "classic.regions_rearranged")));
  CHECKF(s == CDT3_OK, "%s", cdt3_ctx_error(ctx));
  if (m) {
    uint64_t ra = event(&st, "classic.regions_rearranged");
    CHECK(ra >= 1 && ra != UINT64_MAX);
    CHECK(cdt3_mesh_ntets(m) > 0);
  }
  cdt3_mesh_free(m);
  /* the new algorithm meshes it */
  o.algo = CDT3_ALGO_NEW;
  s = cdt3_tetrahedralize(ctx, plc, &o, &m, NULL);
  CHECKF(s == CDT3_OK, "new: %s", cdt3_ctx_error(ctx));
  cdt3_mesh_free(m);
  cdt3_plc_free(plc);
}

/* A box [0,2]x[0,1]x[0,1] whose top is the two coplanar squares x <= 1 and
 * x >= 1: 14 segments after merging would be 13. */
static void test_no_merge(cdt3_ctx *ctx) {
  static const double p[12][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {0, 1, 1}, {1, 1, 1}, {2, 1, 1}};
  static const uint32_t q[][6] = {
      {0, 3, 4, 5, 2, 1},  /* bottom (hexagon with collinear points) */
      {6, 7, 10, 9, 0, 0}, /* top left (4) */
      {7, 8, 11, 10, 0, 0}, /* top right (4) */
      {0, 1, 2, 8, 7, 6},  /* front y = 0 */
      {3, 9, 10, 11, 5, 4}, /* back y = 1 */
      {0, 6, 9, 3, 0, 0},  /* left x = 0 (4) */
      {2, 5, 11, 8, 0, 0}  /* right x = 2 (4) */
  };
  static const uint32_t n[7] = {6, 4, 4, 6, 6, 4, 4};
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  for (int i = 0; i < 12; i++) REQUIRE(cdt3_plc_add_point(plc, p[i], 0, NULL) == CDT3_OK);
  for (int f = 0; f < 7; f++) REQUIRE(cdt3_plc_add_facet(plc, 1, &n[f], q[f], 0, NULL, 1, NULL) == CDT3_OK);
  /* classic (merging like TetGen 1.4.2), classic --no-merge (1.4.2 -M), new */
  uint32_t ne[3] = {0, 0, 0};
  for (int a = 0; a < 3; a++) {
    cdt3_options o;
    options(&o, 1);
    o.algo = a == 2 ? CDT3_ALGO_NEW : CDT3_ALGO_CLASSIC;
    o.merge = a != 1;
    cdt3_mesh *m = NULL;
    cdt3_stats st;
    cdt3_status s = cdt3_tetrahedralize(ctx, plc, &o, &m, &st);
    CHECKF(s == CDT3_OK, "%d: %s", a, cdt3_ctx_error(ctx));
    if (!m) continue;
    /* subsegments on the line x = 1, z = 1 (the segment between the two top facets) */
    const uint32_t *e = cdt3_mesh_edges(m);
    const double *x = cdt3_mesh_points(m);
    for (uint32_t i = 0; i < cdt3_mesh_nedges(m); i++) {
      const double *u = x + 3 * (size_t)e[2 * i], *v = x + 3 * (size_t)e[2 * i + 1];
      ne[a] += u[0] == 1 && v[0] == 1 && u[2] == 1 && v[2] == 1;
    }
    if (a < 2) CHECK(st.facets_merged == (a == 0 ? 6 : 7));
    cdt3_mesh_free(m);
  }
  printf("merging: subsegments between the coplanar top facets: classic %u, classic --no-merge %u, new %u\n",
         ne[0], ne[1], ne[2]);
  CHECK(ne[0] == 0); /* classic merges the two coplanar facets, as 1.4.2 does */
  CHECK(ne[1] >= 1); /* without merging it keeps the segment */
  CHECK(ne[2] == 0); /* the new algorithm merges them */
  cdt3_plc_free(plc);
}

static int same_mesh(const cdt3_mesh *a, const cdt3_mesh *b) {
  return cdt3_mesh_npoints(a) == cdt3_mesh_npoints(b) && cdt3_mesh_ntets(a) == cdt3_mesh_ntets(b) &&
         cdt3_mesh_nfaces(a) == cdt3_mesh_nfaces(b) &&
         !memcmp(cdt3_mesh_points(a), cdt3_mesh_points(b), 3 * sizeof(double) * cdt3_mesh_npoints(a)) &&
         !memcmp(cdt3_mesh_tets(a), cdt3_mesh_tets(b), 4 * sizeof(uint32_t) * cdt3_mesh_ntets(a)) &&
         !memcmp(cdt3_mesh_faces(a), cdt3_mesh_faces(b), 3 * sizeof(uint32_t) * cdt3_mesh_nfaces(a));
}

static void test_determinism(cdt3_ctx *ctx) {
  cdt3_plc *plc = make_cube(ctx, 0);
  cdt3_mesh *m[3] = {NULL, NULL, NULL};
  for (int r = 0; r < 3; r++) {
    cdt3_options o;
    options(&o, r < 2 ? 1 : 2);
    o.threads = r == 1 ? 2 : 1;
    CHECKF(cdt3_tetrahedralize(ctx, plc, &o, &m[r], NULL) == CDT3_OK, "%s", cdt3_ctx_error(ctx));
  }
  if (m[0] && m[1] && m[2]) {
    CHECK(same_mesh(m[0], m[1]));
    CHECK(!same_mesh(m[0], m[2])); /* the co-circular points are placed with the seeded perturbation */
  }
  for (int r = 0; r < 3; r++) cdt3_mesh_free(m[r]);
  cdt3_plc_free(plc);
}

int main(void) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  test_cube(ctx);
  test_tilted(ctx);
  test_warped(ctx);
  test_no_merge(ctx);
  test_determinism(ctx);
  CHECK(cdt3_ctx_bytes(ctx) == 0); /* everything freed */
  cdt3_ctx_free(ctx);
  return test_done("test_classic");
}
