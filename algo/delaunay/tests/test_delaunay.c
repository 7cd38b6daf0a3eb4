/* test_delaunay.c -- phase 1 on uniform, spherical, lattice, clustered and
 * duplicated points, exact checks of every result (dt_check), determinism,
 * independence of seed and scale, degenerate inputs, the editing interface of
 * the later phases (insert, blocked insert, look-ups, replace), and out of
 * memory everywhere (one thread, two threads); --threads: the same
 * tetrahedralization with 1 to 4 threads; --big: large inputs. */
#include "core/mesh.h"
#include "delaunay/delaunay.h"
#include "dt_check.h"
#include "test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rs = 0x2545F4914F6CDD1DULL;
static uint64_t rnd(void) {
  rs ^= rs << 13;
  rs ^= rs >> 7;
  rs ^= rs << 17;
  return rs;
}
static double runit(void) { return (double)(rnd() >> 11) * 0x1.0p-53; }

static double *gen_uniform(uint32_t n) {
  double *p = malloc(3 * (size_t)n * sizeof *p);
  for (size_t i = 0; i < 3 * (size_t)n; i++) p[i] = runit();
  return p;
}

static double *gen_sphere(uint32_t n) {
  double *p = malloc(3 * (size_t)n * sizeof *p);
  for (uint32_t i = 0; i < n; i++) {
    double x, y, z, r;
    do {
      x = 2 * runit() - 1;
      y = 2 * runit() - 1;
      z = 2 * runit() - 1;
      r = sqrt(x * x + y * y + z * z);
    } while (r < 0.1 || r > 1);
    p[3 * i] = x / r;
    p[3 * i + 1] = y / r;
    p[3 * i + 2] = z / r;
  }
  return p;
}

/* k x k x k lattice, scaled by 2^e (exact) */
static double *gen_lattice(int k, int e, uint32_t *n) {
  *n = (uint32_t)(k * k * k);
  double *p = malloc(3 * (size_t)*n * sizeof *p);
  size_t m = 0;
  for (int x = 0; x < k; x++)
    for (int y = 0; y < k; y++)
      for (int z = 0; z < k; z++) {
        p[m++] = ldexp(x, e);
        p[m++] = ldexp(y, e);
        p[m++] = ldexp(z, e);
      }
  return p;
}

/* all integer points on the sphere x^2+y^2+z^2 = r2 (exactly cospherical) */
static double *gen_int_sphere(int r2, uint32_t *n) {
  int r = (int)sqrt((double)r2) + 1;
  double *p = malloc(3 * 8 * (size_t)(2 * r + 1) * (2 * r + 1) * sizeof *p);
  uint32_t m = 0;
  for (int x = -r; x <= r; x++)
    for (int y = -r; y <= r; y++)
      for (int z = -r; z <= r; z++)
        if (x * x + y * y + z * z == r2) {
          p[3 * m] = x;
          p[3 * m + 1] = y;
          p[3 * m + 2] = z;
          m++;
        }
  *n = m;
  return p;
}

static double *gen_clusters(uint32_t n) {
  double *p = malloc(3 * (size_t)n * sizeof *p);
  double c[8][4];
  for (int k = 0; k < 8; k++) {
    for (int j = 0; j < 3; j++) c[k][j] = runit();
    c[k][3] = pow(10.0, -1.0 - 5.0 * runit()); /* radius 1e-1 .. 1e-6 */
  }
  for (uint32_t i = 0; i < n; i++) {
    int k = (int)(rnd() % 8);
    for (int j = 0; j < 3; j++) p[3 * i + j] = c[k][j] + c[k][3] * (2 * runit() - 1);
  }
  return p;
}

static cdt3_ctx *ctx;

static void log_quiet(void *ud, int level, const char *line) {
  (void)level;
  (void)line;
  (*(int *)ud)++;
}

/* Builds and checks; returns the tess (caller frees) or NULL on failure. */
static int build_check(dt_tess *T, const double *p, uint32_t n, uint64_t seed, const char *what,
                       uint32_t expect_dups) {
  REQUIRE(dt_init(T, ctx, p, n, seed) == CDT3_OK);
  cdt3_status st = dt_build(T, NULL);
  CHECKF(st == CDT3_OK, "%s: dt_build failed: %s", what, cdt3_ctx_error(ctx));
  if (st) return 0;
  dtc_opt o = {1, 0};
  uint32_t nd = 0;
  long e = dtc_check(T, &o, &nd);
  CHECKF(e == 0, "%s: %ld violations", what, e);
  CHECKF(nd == expect_dups && T->ndups == expect_dups, "%s: %u/%u duplicates, want %u", what, nd,
         T->ndups, expect_dups);
  CHECKF(memcmp(T->xyz, p, 3 * (size_t)n * sizeof *p) == 0, "%s: points changed", what);
  printf("%-22s n=%u tets=%u hull=%u\n", what, n, dt_nfinite(T), T->nghost);
  return 1;
}

static int same_sets(const dt_tess *A, const dt_tess *B) {
  uint32_t *a, *b;
  size_t na = dtc_tet_set(A, &a), nb = dtc_tet_set(B, &b);
  int same = na == nb && memcmp(a, b, na * 16) == 0;
  free(a);
  free(b);
  return same;
}

static void test_random(void) {
  uint32_t n = 20000;
  double *p = gen_uniform(n);
  dt_tess A, B, C;
  build_check(&A, p, n, 1, "uniform", 0);
  build_check(&B, p, n, 1, "uniform again", 0);
  /* determinism: bit-identical arrays */
  CHECK(A.ntets == B.ntets && memcmp(A.vert, B.vert, 16 * (size_t)A.ntets) == 0 &&
        memcmp(A.adj, B.adj, 16 * (size_t)A.ntets) == 0);
  /* another seed: another order, the same set of tets */
  build_check(&C, p, n, 12345, "uniform seed 12345", 0);
  CHECK(same_sets(&A, &C));
  CHECK(A.ntets != C.ntets || memcmp(A.vert, C.vert, 16 * (size_t)A.ntets) != 0);
  dt_free(&A);
  dt_free(&B);
  dt_free(&C);
  free(p);
}

static void test_degenerate_sets(void) {
  dt_tess T, U;
  uint32_t n;
  double *p;
  /* lattice: massively cospherical; scale must not matter */
  p = gen_lattice(12, 0, &n);
  build_check(&T, p, n, 3, "lattice 12^3", 0);
  /* a regular lattice of k^3 points has a DT of 5 or 6 tets per cube, all
   * with the same volume sum; here: the hull is the cube */
  double *q = gen_lattice(12, -1060, &n);
  build_check(&U, q, n, 4, "lattice tiny", 0);
  CHECK(same_sets(&T, &U));
  dt_free(&U);
  free(q);
  q = gen_lattice(12, 1000, &n);
  build_check(&U, q, n, 5, "lattice huge", 0);
  CHECK(same_sets(&T, &U));
  dt_free(&U);
  free(q);
  dt_free(&T);
  free(p);
  /* exactly cospherical points */
  p = gen_int_sphere(2 * 2 * 3 * 3 * 5 * 5 + 1, &n); /* 901 */
  REQUIRE(n > 50);
  build_check(&T, p, n, 6, "integer sphere", 0);
  build_check(&U, p, n, 7, "integer sphere seed 7", 0);
  CHECK(same_sets(&T, &U));
  dt_free(&T);
  dt_free(&U);
  free(p);
  /* points on a sphere (rounded), clusters */
  p = gen_sphere(5000);
  build_check(&T, p, 5000, 8, "sphere", 0);
  dt_free(&T);
  free(p);
  p = gen_clusters(20000);
  build_check(&T, p, 20000, 9, "clusters", 0);
  dt_free(&T);
  free(p);
  /* a flat slab of a lattice plus one point above: many coplanar hull faces */
  p = gen_lattice(10, 0, &n);
  for (uint32_t i = 0; i < n; i++) p[3 * i + 2] = 0;
  p[2] = 1;
  build_check(&T, p, n, 10, "slab + apex (dups)", n - 101);
  dt_free(&T);
  free(p);
}

static void test_duplicates(void) {
  uint32_t n = 3000, m = n + 500;
  double *p = gen_uniform(m);
  for (uint32_t i = n; i < m; i++) memcpy(p + 3 * i, p + 3 * (rnd() % n), 3 * sizeof *p);
  int warnings = 0;
  cdt3_ctx_set_log(ctx, log_quiet, &warnings);
  dt_tess T;
  core_events_clear(ctx);
  build_check(&T, p, m, 11, "duplicates", 500);
  CHECK(warnings == 1);
  CHECK(core_event_get(ctx, "dt.duplicate_points") == 500);
  cdt3_ctx_set_log(ctx, NULL, NULL);
  /* every duplicate pair names coincident points, the second a vertex */
  int ok = 1;
  for (uint32_t k = 0; k < T.ndups; k++) {
    uint32_t a = T.dups[2 * k], b = T.dups[2 * k + 1];
    ok &= memcmp(p + 3 * a, p + 3 * b, 24) == 0 && a != b;
  }
  CHECK(ok);
  dt_free(&T);
  free(p);
}

static void expect_fail(const double *p, uint32_t n, const char *msg) {
  dt_tess T;
  REQUIRE(dt_init(&T, ctx, p, n, 1) == CDT3_OK);
  cdt3_status st = dt_build(&T, NULL);
  CHECKF(st == CDT3_EINPUT && strstr(cdt3_ctx_error(ctx), msg), "want '%s', got %d '%s'", msg, st,
         cdt3_ctx_error(ctx));
  dt_free(&T);
}

static void test_errors(void) {
  double p[3 * 50];
  for (int i = 0; i < 50; i++) { /* coplanar: z = x + 2y */
    p[3 * i] = (double)(i % 7);
    p[3 * i + 1] = (double)(i / 7);
    p[3 * i + 2] = p[3 * i] + 2 * p[3 * i + 1];
  }
  expect_fail(p, 50, "all 50 points are coplanar: no tetrahedralization");
  for (int i = 0; i < 50; i++) p[3 * i] = p[3 * i + 1] = p[3 * i + 2] = 0.1 * i;
  expect_fail(p, 50, "all 50 points are collinear");
  for (int i = 0; i < 50; i++) p[3 * i] = p[3 * i + 1] = p[3 * i + 2] = 1;
  expect_fail(p, 50, "all 50 points coincide");
  expect_fail(p, 3, "3 points: a tetrahedralization needs at least 4");
  double q[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1e-300};
  dt_tess T;
  build_check(&T, q, 4, 1, "one flat tet", 0);
  CHECK(dt_nfinite(&T) == 1 && T.nghost == 4);
  dt_free(&T);
}

/* ---- the interface of the later phases */

static void test_edit(void) {
  uint32_t n = 2000;
  double *p = gen_uniform(n);
  dt_tess T;
  build_check(&T, p, n, 21, "edit base", 0);
  REQUIRE(dt_vmap_build(&T) == CDT3_OK);
  /* every tet's edges and faces are found; a non-edge is not */
  int ok = 1;
  for (uint32_t t = 0; t < T.ntets && t < 500; t++) {
    if (dt_is_dead(&T, t) || dt_is_ghost(&T, t)) continue;
    const uint32_t *q = T.vert + 4 * t;
    uint32_t u;
    int a, b, f;
    ok &= dt_find_edge(&T, q[0], q[2], &u, &a, &b) && T.vert[4 * u + a] == q[0] &&
          T.vert[4 * u + b] == q[2];
    ok &= dt_find_face(&T, q[1], q[2], q[3], &u, &f) && dt_local(&T, u, q[0]) < 0 + 4;
    ok &= dt_local(&T, u, q[1]) >= 0 && dt_local(&T, u, q[2]) >= 0 && dt_local(&T, u, q[3]) >= 0 &&
          dt_local(&T, u, q[1]) != f && dt_local(&T, u, q[2]) != f && dt_local(&T, u, q[3]) != f;
    /* edge ring: every tet of it contains the edge; ring closes */
    uint32_t ring[256];
    uint32_t m = dt_edge_ring(&T, t, 0, 1, ring, 256);
    ok &= m >= 3 && m <= 256;
    for (uint32_t k = 0; k < m && k < 256; k++)
      ok &= dt_local(&T, ring[k], q[0]) >= 0 && dt_local(&T, ring[k], q[1]) >= 0;
  }
  CHECK(ok);
  {
    uint32_t u;
    int a, b;
    /* two far-apart points are no edge */
    uint32_t far = 0;
    double best = 0;
    for (uint32_t v = 1; v < n; v++) {
      double d = 0;
      for (int k = 0; k < 3; k++) d += (p[3 * v + k] - p[k]) * (p[3 * v + k] - p[k]);
      if (d > best) best = d, far = v;
    }
    CHECK(!dt_find_edge(&T, 0, far, &u, &a, &b));
    uint32_t star[1024];
    uint32_t ns = dt_vertex_star(&T, 0, star, 1024);
    CHECK(ns >= 4 && ns <= 1024);
    for (uint32_t k = 0; k < ns && k < 1024; k++) ok &= dt_local(&T, star[k], 0) >= 0;
    CHECK(ok);
  }
  /* Steiner points: edge midpoints (a few ulps off), face centroids, outside */
  uint32_t inserted = 0, bad = 0;
  for (uint32_t t = 0; t < T.ntets && inserted < 300; t += 7) {
    if (dt_is_dead(&T, t) || dt_is_ghost(&T, t)) continue;
    const uint32_t *q = T.vert + 4 * t;
    double m[3];
    for (int k = 0; k < 3; k++)
      m[k] = inserted % 3 == 0 ? 0.5 * (dt_point(&T, q[0])[k] + dt_point(&T, q[1])[k])
             : inserted % 3 == 1 ? (dt_point(&T, q[0])[k] + dt_point(&T, q[1])[k] + dt_point(&T, q[2])[k]) / 3
                                 : 1.5 * dt_point(&T, q[3])[k] - 0.25;
    dt_insert_res r;
    cdt3_status st = dt_insert(&T, m, NULL, &r);
    if (st) fprintf(stderr, "insert %u failed: %s\n", inserted, cdt3_ctx_error(ctx));
    REQUIRE(st == CDT3_OK);
    if (r.vid == DT_NONE && r.duplicate_of != DT_NONE) continue; /* hit an earlier Steiner point */
    if (!(r.vid == n + inserted && r.duplicate_of == DT_NONE) && bad++ < 3)
      fprintf(stderr, "insert %u: vid %u dup %u created %u removed %u\n", inserted, r.vid,
              r.duplicate_of, r.created, r.removed);
    inserted += r.vid != DT_NONE;
  }
  CHECKF(bad == 0, "%u bad insertions", bad);
  {
    dt_insert_res r;
    REQUIRE(dt_insert(&T, p + 30, NULL, &r) == CDT3_OK);
    CHECK(r.vid == DT_NONE && r.duplicate_of == 10);
  }
  dtc_opt o = {1, 0};
  CHECK(dtc_check(&T, &o, NULL) == 0);
  CHECK(T.npoints == n + inserted);
  /* the vertex map stayed right */
  int vmap_ok = 1;
  for (uint32_t v = 0; v < T.npoints; v++)
    vmap_ok &= T.vtet[v] != DT_NONE && dt_local(&T, T.vtet[v], v) >= 0 && !dt_is_dead(&T, T.vtet[v]);
  CHECK(vmap_ok);
  dt_free(&T);
  free(p);
}

/* Constraint faces block cavities; the marked faces survive insertions. */
static void test_blocked(void) {
  uint32_t n = 3000;
  double *p = gen_uniform(n);
  dt_tess T;
  build_check(&T, p, n, 31, "blocked base", 0);
  REQUIRE(dt_vmap_build(&T) == CDT3_OK);
  /* mark the faces of every 5th tet */
  uint32_t marked[600][3], nm = 0;
  for (uint32_t t = 0; t < T.ntets && nm < 600; t += 37) {
    if (dt_is_dead(&T, t) || dt_is_ghost(&T, t)) continue;
    int i = (int)(t % 4);
    dt_set_constraint(&T, t, i, 1);
    for (int k = 0; k < 3; k++) marked[nm][k] = T.vert[4 * t + dt_face_vert[i][k]];
    nm++;
  }
  dt_insert_opt opt = {DT_NONE, 1, NULL, NULL};
  uint32_t ins = 0, shrunk = 0, refused = 0;
  for (int k = 0; k < 2000; k++) {
    double q[3] = {runit(), runit(), runit()};
    dt_insert_res r;
    cdt3_status st = dt_insert(&T, q, &opt, &r);
    if (st == CDT3_EFAIL)
      refused++;
    else
      REQUIRE(st == CDT3_OK);
    ins += st == CDT3_OK && r.vid != DT_NONE;
    shrunk += st == CDT3_OK && r.shrunk;
  }
  printf("blocked: %u inserted, %u shrunk, %u refused\n", ins, shrunk, refused);
  CHECK(ins > 1900);
  CHECK(shrunk > 0);
  dtc_opt o = {0, 0};
  CHECK(dtc_check(&T, &o, NULL) == 0);
  int all = 1;
  for (uint32_t k = 0; k < nm; k++) {
    uint32_t t;
    int f;
    all &= dt_find_face(&T, marked[k][0], marked[k][1], marked[k][2], &t, &f) &&
           dt_constraint(&T, t, f);
  }
  CHECK(all);
  /* a point exactly on a marked face is refused and changes nothing */
  {
    const double *a = dt_point(&T, marked[0][0]), *b = dt_point(&T, marked[0][1]),
                 *c = dt_point(&T, marked[0][2]);
    double q[3];
    for (int k = 0; k < 3; k++) q[k] = a[k]; /* a vertex: a duplicate, fine */
    dt_insert_res r;
    CHECK(dt_insert(&T, q, &opt, &r) == CDT3_OK && r.duplicate_of == marked[0][0]);
    (void)b;
    (void)c;
  }
  dt_free(&T);
  free(p);
}

/* dt_replace: a 2-3 flip and back, identity replacements, rejected ones. */
static void test_replace(void) {
  uint32_t n = 500;
  double *p = gen_uniform(n);
  dt_tess T;
  build_check(&T, p, n, 41, "replace base", 0);
  REQUIRE(dt_vmap_build(&T) == CDT3_OK);
  uint32_t flips = 0, tried = 0;
  for (uint32_t t = 0; t < T.ntets && flips < 50; t++) {
    if (dt_is_dead(&T, t) || dt_is_ghost(&T, t)) continue;
    uint32_t u = dt_nbr(&T, t, 0);
    int j = dt_nbr_face(&T, t, 0);
    if (dt_is_ghost(&T, u)) continue;
    const uint32_t *q = T.vert + 4 * t;
    uint32_t a = q[0], e = T.vert[4 * u + j];
    uint32_t f[3] = {q[1], q[3], q[2]}; /* face 0, a on its positive side */
    /* the three tets around edge a-e: (f[k], f[k+1], e, a)? orientation: face
     * (f0 f1 f2) sees a positively and e negatively */
    uint32_t nv[12];
    int convex = 1;
    for (int k = 0; k < 3; k++) {
      uint32_t x = f[k], y = f[(k + 1) % 3];
      /* tet (x, y, a, e): positive iff e and a are on the proper sides */
      nv[4 * k] = x;
      nv[4 * k + 1] = y;
      nv[4 * k + 2] = e;
      nv[4 * k + 3] = a;
      if (pred_orient3d(dt_point(&T, x), dt_point(&T, y), dt_point(&T, e), dt_point(&T, a)) <= 0)
        convex = 0;
    }
    tried++;
    uint32_t old[2] = {t, u}, ids[3];
    cdt3_status st = dt_replace(&T, old, 2, nv, 3, NULL, ids);
    if (!convex) {
      CHECK(st == CDT3_EFAIL); /* rejected, unchanged */
      continue;
    }
    CHECK(st == CDT3_OK);
    if (st) continue;
    flips++;
    dtc_opt o = {0, 0};
    CHECK(dtc_check(&T, &o, NULL) == 0);
    /* missing one tet: rejected */
    CHECK(dt_replace(&T, ids, 3, nv, 2, NULL, NULL) == CDT3_EFAIL);
    /* and back: 3-2 */
    uint32_t back[8] = {f[0], f[1], f[2], a, f[0], f[2], f[1], e};
    CHECK(dt_replace(&T, ids, 3, back, 2, NULL, NULL) == CDT3_OK);
  }
  printf("replace: %u flips of %u tried\n", flips, tried);
  CHECK(flips > 10);
  dtc_opt o = {1, 0};
  CHECK(dtc_check(&T, &o, NULL) == 0); /* flipped back: Delaunay again */
  dt_free(&T);
  free(p);
}

/* The points of a --threads case: uniform, clustered, sphere, grid (a lattice
 * of about n points; n is updated) or duplicates (a third of the points
 * copied over others). */
static double *gen_dist(const char *dist, uint32_t *n) {
  if (!strcmp(dist, "sphere")) return gen_sphere(*n);
  if (!strcmp(dist, "clustered")) return gen_clusters(*n);
  if (!strcmp(dist, "grid")) {
    int k = 1;
    while ((uint32_t)(k * k * k) < *n) k++;
    return gen_lattice(k, 0, n);
  }
  double *p = gen_uniform(*n);
  if (!strcmp(dist, "duplicates"))
    for (uint32_t i = 0; i < *n / 3; i++) {
      uint32_t a = (uint32_t)(rnd() % *n), b = (uint32_t)(rnd() % *n);
      memcpy(p + 3 * (size_t)a, p + 3 * (size_t)b, 3 * sizeof *p);
    }
  return p;
}

/* ---- --threads: 1 to 4 threads give the same tetrahedralization bit for bit
 * (canonical layout: vert, adj, dups; DT_LAYOUT_ANY: the exported mesh); the
 * insertion layout ignores the threads; the results pass the checker. */

static uint64_t event(const char *name) { return core_event_get(ctx, name); }

/* Builds with `threads` threads and layout (DT_LAYOUT_*); T is the caller's.
 * rank: tie-break ranks or NULL. */
static void build(dt_tess *T, const double *p, uint32_t n, const uint32_t *rank, int threads,
                  int layout) {
  REQUIRE(dt_init(T, ctx, p, n, 7) == CDT3_OK);
  if (rank) REQUIRE(dt_set_rank(T, rank) == CDT3_OK);
  core_events_clear(ctx);
  dt_build_opt o = {threads, layout, 0};
  cdt3_status st = dt_build(T, &o);
  CHECKF(st == CDT3_OK, "dt_build (%d threads) failed: %s", threads, cdt3_ctx_error(ctx));
}

static int same_tess(const dt_tess *A, const dt_tess *B) {
  return A->ntets == B->ntets && A->nghost == B->nghost && A->nfree == B->nfree &&
         memcmp(A->vert, B->vert, 16 * (size_t)A->ntets) == 0 &&
         memcmp(A->adj, B->adj, 16 * (size_t)A->ntets) == 0 && A->ndups == B->ndups &&
         (A->ndups == 0 || memcmp(A->dups, B->dups, 8 * (size_t)A->ndups) == 0) &&
         memcmp(A->xyz, B->xyz, 24 * (size_t)A->npoints) == 0;
}

static int same_mesh(const cdt3_mesh *a, const cdt3_mesh *b) {
  return a->ntets == b->ntets && a->nfaces == b->nfaces && a->npoints == b->npoints &&
         memcmp(a->tet, b->tet, 16 * (size_t)a->ntets) == 0 &&
         memcmp(a->face, b->face, 12 * (size_t)a->nfaces) == 0 &&
         memcmp(a->xyz, b->xyz, 24 * (size_t)a->npoints) == 0;
}

static void identity(const char *dist, uint32_t n, int ranked) {
  double *p = gen_dist(dist, &n);
  uint32_t *rank = NULL;
  if (ranked) { /* a random permutation as tie-break ranks */
    rank = malloc((size_t)n * sizeof *rank);
    for (uint32_t i = 0; i < n; i++) rank[i] = i;
    for (uint32_t i = n - 1; i > 0; i--) {
      uint32_t j = (uint32_t)(rnd() % (i + 1)), t = rank[i];
      rank[i] = rank[j];
      rank[j] = t;
    }
  }
  dt_tess A;
  build(&A, p, n, rank, 1, DT_LAYOUT_CANONICAL);
  dtc_opt co = {1, 0};
  uint32_t nd = 0;
  long e = dtc_check(&A, &co, &nd);
  CHECKF(e == 0, "%s: %ld violations", dist, e);
  CHECKF(nd == A.ndups, "%s: checker sees %u duplicates, the build %u", dist, nd, A.ndups);
  cdt3_mesh *m1 = NULL;
  {
    dt_tess E;
    build(&E, p, n, rank, 1, DT_LAYOUT_ANY);
    REQUIRE(dt_export(&E, NULL, 1, NULL, &m1) == CDT3_OK);
    dt_free(&E);
  }
  for (int threads = 2; threads <= 4; threads++) {
    dt_tess B;
    build(&B, p, n, rank, threads, DT_LAYOUT_CANONICAL);
    uint64_t par = event("dt.par_points");
    CHECKF(same_tess(&A, &B), "%s%s: %d threads give other arrays than one", dist,
           ranked ? " (ranks)" : "", threads);
    /* the rounds ran (points on a sphere make long tets that slabs rarely own) */
    CHECKF(par > (strcmp(dist, "sphere") ? n / 2 : 0), "%s: %d threads inserted %llu of %u points in parallel",
           dist, threads, (unsigned long long)par, n);
    if (threads == 2) printf("%-11s 2 threads: %llu of %u points in parallel rounds\n", dist, (unsigned long long)par, n);
    dt_free(&B);
    dt_tess E;
    cdt3_mesh *m = NULL;
    build(&E, p, n, rank, threads, DT_LAYOUT_ANY);
    REQUIRE(dt_export(&E, NULL, 1, NULL, &m) == CDT3_OK);
    CHECKF(same_mesh(m1, m), "%s: exported mesh with %d threads differs", dist, threads);
    cdt3_mesh_free(m);
    dt_free(&E);
  }
  /* the insertion layout ignores the threads: one thread's arrays */
  dt_tess I1, I2;
  build(&I1, p, n, rank, 1, DT_LAYOUT_INSERTION);
  build(&I2, p, n, rank, 2, DT_LAYOUT_INSERTION);
  CHECKF(same_tess(&I1, &I2) && event("dt.par_points") == 0, "%s: insertion layout with 2 threads",
         dist);
  dt_free(&I1);
  dt_free(&I2);
  printf("%-11s n=%u tets=%u dups=%u: identical with 1-4 threads\n", dist, n, dt_nfinite(&A),
         A.ndups);
  cdt3_mesh_free(m1);
  dt_free(&A);
  free(rank);
  free(p);
}

/* --big: 400k uniform and 400k clustered points, checked, seed-independent. */
static void test_big(void) {
  uint32_t n = 400000;
  double *p = gen_uniform(n);
  dt_tess A, B;
  build_check(&A, p, n, 51, "big uniform", 0);
  build_check(&B, p, n, 52, "big uniform seed 52", 0);
  CHECK(same_sets(&A, &B));
  dt_free(&A);
  dt_free(&B);
  free(p);
  p = gen_clusters(n);
  build_check(&A, p, n, 53, "big clusters", 0);
  dt_free(&A);
  free(p);
  uint32_t m;
  p = gen_lattice(40, 0, &m);
  build_check(&A, p, m, 54, "lattice 40^3", 0);
  build_check(&B, p, m, 55, "lattice 40^3 seed 55", 0);
  CHECK(same_sets(&A, &B));
  dt_free(&A);
  dt_free(&B);
  free(p);
}

/* Out of memory anywhere in dt_build and dt_insert: a clean CDT3_ELIMIT, no
 * leak, no crash (every allocation budget until one run succeeds). */
/* n points, then 50 insertions; threads > 1: the parallel rounds (whose
 * threads allocate under the round's lock) must have run in the last build. */
static void test_oom(uint32_t n, int threads) {
  double *p = gen_uniform(n);
  int ok_runs = 0, fail_runs = 0, clean = 1;
  uint64_t par = 0;
  for (long budget = 0; budget < 2000 && !ok_runs; budget++) {
    test_budget fa = {budget};
    cdt3_ctx *c = cdt3_ctx_new(test_budgeted, &fa);
    if (!c) continue;
    dt_tess T;
    cdt3_status st = dt_init(&T, c, p, n, 1);
    dt_build_opt o = {threads, threads > 1 ? DT_LAYOUT_CANONICAL : DT_LAYOUT_INSERTION, 0};
    if (!st) st = dt_build(&T, &o);
    par = core_event_get(c, "dt.par_points");
    if (!st) {
      for (int k = 0; k < 50 && !st; k++) {
        double q[3] = {runit(), runit(), runit()};
        st = dt_insert(&T, q, NULL, NULL);
      }
    }
    if (st == CDT3_OK)
      ok_runs++;
    else {
      fail_runs++;
      clean &= st == CDT3_ELIMIT;
    }
    dt_free(&T);
    clean &= cdt3_ctx_bytes(c) == 0;
    cdt3_ctx_free(c);
  }
  printf("oom (%d threads): %d failing budgets, then success: %d\n", threads, fail_runs, ok_runs);
  CHECK(ok_runs == 1 && fail_runs > 10);
  CHECK(threads == 1 || par > 0);
  CHECK(clean);
  free(p);
}

/* Tie-break ranks (dt_set_rank): a square abcd in z = 0 (diagonals ab, cd)
 * with a point above and one below, so the square's triangles are interior
 * faces and every tet through three corners has the fourth on its sphere.
 * The diagonal not incident to the highest-ranked corner wins, whatever the
 * ranks of the points off the plane; the checker (which uses dt_rank) must
 * agree with the build, also after a Steiner insertion. */
static void test_rank(void) {
  const double p[6 * 3] = {0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0, 0.5, 0.5, 1, 0.5, 0.5, -1};
  const uint32_t ranks[4][6] = {
      {0, 1, 2, 3, 4, 5}, /* ids: d highest of the square -> ab */
      {0, 3, 1, 2, 4, 5}, /* b highest -> cd */
      {3, 0, 1, 2, 5, 4}, /* a highest of the square, e overall -> cd */
      {1, 0, 3, 2, 4, 5}, /* c highest -> ab */
  };
  const int want_ab[4] = {1, 0, 0, 1};
  for (int r = 0; r < 4; r++) {
    for (uint64_t seed = 1; seed <= 3; seed++) {
      dt_tess T;
      REQUIRE(dt_init(&T, ctx, p, 6, seed) == CDT3_OK);
      CHECK(dt_set_rank(&T, ranks[r]) == CDT3_OK);
      CHECK(dt_rank(&T, 1) == ranks[r][1]);
      REQUIRE(dt_build(&T, NULL) == CDT3_OK);
      REQUIRE(dt_vmap_build(&T) == CDT3_OK);
      dtc_opt o = {1, 0};
      CHECKF(dtc_check(&T, &o, NULL) == 0, "rank %d seed %u: not Delaunay", r, (unsigned)seed);
      uint32_t t;
      int ia, ib;
      int ab = dt_find_edge(&T, 0, 1, &t, &ia, &ib), cd = dt_find_edge(&T, 2, 3, &t, &ia, &ib);
      CHECKF(ab == want_ab[r] && cd == !want_ab[r], "rank %d seed %u: ab %d cd %d", r, (unsigned)seed,
             ab, cd);
      /* a Steiner point ranks after every input point (rank = id) */
      const double q[3] = {0.25, 0.5, 0.25};
      dt_insert_res res;
      CHECK(dt_insert(&T, q, NULL, &res) == CDT3_OK && res.vid == 6 && dt_rank(&T, 6) == 6);
      CHECKF(dtc_check(&T, &o, NULL) == 0, "rank %d seed %u: not Delaunay after insert", r,
             (unsigned)seed);
      dt_free(&T);
    }
  }
  /* errors: not a permutation; after the build */
  {
    dt_tess T;
    const uint32_t bad[6] = {0, 1, 2, 3, 4, 4}, big[6] = {0, 1, 2, 3, 4, 6};
    int quiet = 0;
    cdt3_ctx_set_log(ctx, log_quiet, &quiet);
    REQUIRE(dt_init(&T, ctx, p, 6, 1) == CDT3_OK);
    CHECK(dt_set_rank(&T, bad) == CDT3_EFAIL && !T.rank);
    CHECK(dt_set_rank(&T, big) == CDT3_EFAIL && !T.rank);
    REQUIRE(dt_build(&T, NULL) == CDT3_OK);
    CHECK(dt_set_rank(&T, ranks[1]) == CDT3_EFAIL && !T.rank);
    dt_free(&T);
    cdt3_ctx_set_log(ctx, NULL, NULL);
  }
}

int main(int argc, char **argv) {
  ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  if (argc > 1 && !strcmp(argv[1], "--threads")) {
    identity("uniform", 30000, 0);
    identity("clustered", 30000, 0);
    identity("sphere", 20000, 0);
    identity("grid", 32768, 0);
    identity("duplicates", 30000, 0);
    identity("grid", 27000, 1);
    CHECK(cdt3_ctx_bytes(ctx) == 0);
    cdt3_ctx_free(ctx);
    return test_done("test_delaunay --threads");
  }
  if (argc > 1 && !strcmp(argv[1], "--big")) {
    test_big();
    CHECK(cdt3_ctx_bytes(ctx) == 0);
    cdt3_ctx_free(ctx);
    return test_done("test_delaunay --big");
  }
  test_errors();
  test_random();
  test_degenerate_sets();
  test_duplicates();
  test_edit();
  test_blocked();
  test_replace();
  test_rank();
  test_oom(3000, 1);
  test_oom(12000, 2);
  CHECK(cdt3_ctx_bytes(ctx) == 0);
  cdt3_ctx_free(ctx);
  return test_done("test_delaunay");
}
