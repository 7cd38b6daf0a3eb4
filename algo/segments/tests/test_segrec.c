/* test_segrec.c -- phase-2 acceptance: after segment recovery every
 * subsegment is an edge of the tetrahedralization and it is still Delaunay
 * (checked exactly, dt_check.h); every facet CDT is still a valid CDT
 * holding every subsegment of its segments as a constrained edge
 * (cdt2d_check.h); same seed gives bit-identical Steiner points.
 *   test_segrec            generated classic PLCs (cube, Schoenhardt prism, a
 *                          tee, acute spikes, a fan of slivers, cocircular
 *                          grids of triangle facets)
 *   test_segrec --corpus   every file of $CDT3_CORPORA/A_classic_plc (77 when absent)
 *   test_segrec --file IN [--no-merge] [--merge-tol T] [--seed S] [--write PREFIX]
 *                          one file (used by tetgen_compare.sh); --write saves
 *                          the phase-2 hull mesh as PREFIX.node/.ele/.face/.edge
 * Prints one line per input: Steiner points on segments and by rule. */
#define _POSIX_C_SOURCE 200809L
#include "../../cdt2d/tests/cdt2d_check.h"
#include "dt_check.h"
#include "test.h"

#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static cdt3_ctx *ctx;
static const char *write_prefix;
static const double PI_ = 3.14159265358979323846;

typedef struct result {
  uint64_t steiner, missing, near;
  uint64_t missing_d0; /* segments that are not edges of D0: each needs a Steiner point */
  uint32_t nverts;
  double *xyz; /* malloc'd copy of all vertex coordinates */
} result;

/* prep, checks, facet CDTs, Delaunay, segment recovery, then every check. */
static cdt3_status run(const cdt3_plc *plc, const cdt3_options *opt, const char *name, result *res) {
  plc_prep *pp = NULL;
  fct_set *fs = NULL;
  ct ct0;
  segdt *dt = &ct0.T;
  seg_state st;
  memset(&st, 0, sizeof st);
  memset(&ct0, 0, sizeof ct0);
  memset(res, 0, sizeof *res);
  cdt3_status s = plc_prep_build(ctx, plc, opt, &pp);
  if (!s) s = plc_check_segments(pp);
  if (!s) s = fct_set_build(pp, opt->seed, &fs);
  if (!s) s = ct_init(&ct0, pp, fs, opt->seed); /* owns fs */
  if (!s) fs = ct0.fs;
  if (!s) s = ct_delaunay(&ct0, NULL, 1);
  seg_policy pol = {opt->max_steiner};
  if (!s) s = seg_state_init(&st, &ct0, &pol);
  uint64_t missing_d0 = 0;
  for (uint32_t k = 0; !s && k < pp->nsegs; k++) {
    uint32_t t;
    int ia, ib;
    missing_d0 += !dt_find_edge(dt, pp->seg[2 * k], pp->seg[2 * k + 1], &t, &ia, &ib);
  }
  if (!s) s = seg_split_near(&st);
  if (!s) s = seg_run(&st);
  if (!s) {
    CHECKF(dt_check(dt, &st, name) == 0, "%s", name);
    /* deferred CDTs are built now, their recorded splits replayed: then
     * every facet's CDT holds its subsegments */
    cdt3_status cs = fct_set_complete(fs);
    CHECKF(cs == CDT3_OK, "%s: %s", name, cdt3_ctx_error(ctx));
    for (uint32_t f = 0; f < fs->n; f++)
      if (fs->cdt[f]) CHECKF(cdt2d_check(fs->cdt[f], name) == 0, "%s facet %u", name, f);
    for (uint32_t i = 0; i < st.sub->n; i++) {
      if (st.sub->flags[i] & CT_SEG_DEAD) continue;
      uint32_t sg = st.sub->seg[i];
      for (uint32_t k = pp->seg_fct_start[sg]; k < pp->seg_fct_start[sg + 1]; k++) {
        const fct_cdt *c = fs->cdt[pp->seg_fct[k]];
        CHECKF(c != NULL, "%s: facet %u has no CDT after fct_set_complete", name, pp->seg_fct[k]);
        if (!c) continue;
        CHECKF(fct_cdt_is_constrained(c, st.sub->ab[2 * i], st.sub->ab[2 * i + 1]),
               "%s: subsegment %u-%u not in facet %u's CDT", name, st.sub->ab[2 * i], st.sub->ab[2 * i + 1],
               pp->seg_fct[k]);
      }
    }
    if (write_prefix) {
      cdt3_mesh *m;
      cdt3_status w = seg_hull_mesh(&ct0, &m);
      if (!w) w = cdt3_mesh_write(ctx, m, write_prefix, CDT3_FMT_TETGEN);
      CHECKF(w == CDT3_OK, "%s", cdt3_ctx_error(ctx));
      cdt3_mesh_free(m);
    }
    res->steiner = st.nsteiner;
    res->near = st.rule[SEG_RULE_NEAR];
    res->missing = st.missing_initially;
    res->missing_d0 = missing_d0;
    res->nverts = segdt_nverts(dt);
    res->xyz = malloc(3 * sizeof(double) * res->nverts);
    for (uint32_t v = 0; v < res->nverts; v++) memcpy(res->xyz + 3 * v, segdt_xyz(dt, v), 3 * sizeof(double));
    printf("%-28s points %5u segments %5u missing %4llu steiner %4llu (sphere %llu projection %llu midpoint %llu shifted %llu near %llu) rechecked %llu\n",
           name, plc->npoints, pp->nsegs, (unsigned long long)st.missing_initially,
           (unsigned long long)st.nsteiner, (unsigned long long)st.rule[SEG_RULE_SPHERE],
           (unsigned long long)st.rule[SEG_RULE_PROJECTION], (unsigned long long)st.rule[SEG_RULE_MIDPOINT],
           (unsigned long long)st.rule[SEG_RULE_SHIFTED], (unsigned long long)st.rule[SEG_RULE_NEAR],
           (unsigned long long)st.rechecked);
  } else {
    printf("%-28s status %d: %s\n", name, s, cdt3_ctx_error(ctx));
  }
  seg_state_free(&st);
  if (ct0.ctx) ct_free(&ct0);
  else fct_set_free(fs);
  plc_prep_free(pp);
  return s;
}

/* ---- generated PLCs */

static uint32_t P3(cdt3_plc *plc, double x, double y, double z) {
  double p[3] = {x, y, z};
  uint32_t id;
  REQUIRE(cdt3_plc_add_point(plc, p, 0, &id) == CDT3_OK);
  return id;
}

static void F(cdt3_plc *plc, uint32_t n, const uint32_t *v) {
  REQUIRE(cdt3_plc_add_facet(plc, 1, &n, v, 0, NULL, 1, NULL) == CDT3_OK);
}

static cdt3_plc *gen_cube(void) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  for (int i = 0; i < 8; i++) P3(plc, i & 1, (i >> 1) & 1, (i >> 2) & 1);
  static const uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int f = 0; f < 6; f++) F(plc, 4, q[f]);
  return plc;
}

/* Schoenhardt's twisted prism: the top triangle turned by 30 degrees, each
 * side quadrilateral split along its reflex diagonal. */
static cdt3_plc *gen_schoenhardt(void) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  for (int i = 0; i < 3; i++) {
    double a = 2 * PI_ * i / 3;
    P3(plc, cos(a), sin(a), 0);
  }
  for (int i = 0; i < 3; i++) {
    double a = 2 * PI_ * i / 3 + PI_ / 6;
    P3(plc, cos(a), sin(a), 1);
  }
  uint32_t bot[3] = {0, 2, 1}, top[3] = {3, 4, 5};
  F(plc, 3, bot), F(plc, 3, top);
  for (uint32_t i = 0; i < 3; i++) {
    uint32_t j = (i + 1) % 3;
    uint32_t t1[3] = {i, j, 3 + i}, t2[3] = {j, 3 + j, 3 + i};
    F(plc, 3, t1), F(plc, 3, t2);
  }
  return plc;
}

/* Two free segments crossing in projection, the second g above the first:
 * (0,0,0)-(1,0,0) and (0.5,-0.5,g)-(0.5,0.5,g). */
static cdt3_plc *gen_skew_pair(double g) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  P3(plc, 0, 0, 0), P3(plc, 1, 0, 0), P3(plc, 0.5, -0.5, g), P3(plc, 0.5, 0.5, g);
  REQUIRE(cdt3_plc_add_segment(plc, 0, 1, 0) == CDT3_OK);
  REQUIRE(cdt3_plc_add_segment(plc, 2, 3, 0) == CDT3_OK);
  return plc;
}

/* Nearly crossing segments are split at their closest points before the
 * recovery (both, exactly there); a pair 1e-3 apart is left alone, and so
 * is one a single ulp apart (no point could separate them). */
static void test_near_crossing(void) {
  static const double gap[4] = {1e-9, 1e-13, 1e-3, 2.220446049250313e-16};
  for (int k = 0; k < 4; k++) {
    cdt3_plc *plc = gen_skew_pair(gap[k]);
    cdt3_options opt;
    cdt3_options_default(&opt);
    char name[64];
    snprintf(name, sizeof name, "skew-pair-%g", gap[k]);
    result r;
    memset(&r, 0, sizeof r);
    CHECKF(run(plc, &opt, name, &r) == CDT3_OK, "%s", name);
    uint64_t want = k < 2 ? 2 : 0;
    CHECKF(r.near == want && r.steiner == want, "%s: %llu near points, %llu Steiner points (want %llu)", name,
           (unsigned long long)r.near, (unsigned long long)r.steiner, (unsigned long long)want);
    if (want && r.nverts == 6) {
      const double *p = r.xyz + 12, *q = r.xyz + 15; /* the lower segment's point first */
      CHECKF(p[0] == 0.5 && p[1] == 0 && p[2] == 0, "%s: point %.17g %.17g %.17g", name, p[0], p[1], p[2]);
      CHECKF(q[0] == 0.5 && q[1] == 0 && q[2] == gap[k], "%s: point %.17g %.17g %.17g", name, q[0], q[1], q[2]);
    }
    free(r.xyz);
    cdt3_plc_free(plc);
  }
}

/* A tee: the T-shaped octagon extruded (octagonal top and bottom facets). */
static cdt3_plc *gen_tee(void) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  static const double o[8][2] = {{0, 0}, {1, 0}, {1, 2}, {2, 2}, {2, 3}, {-1, 3}, {-1, 2}, {0, 2}};
  for (int z = 0; z < 2; z++)
    for (int i = 0; i < 8; i++) P3(plc, o[i][0], o[i][1], z);
  uint32_t bot[8], top[8];
  for (uint32_t i = 0; i < 8; i++) bot[i] = 7 - i, top[i] = 8 + i;
  F(plc, 8, bot), F(plc, 8, top);
  for (uint32_t i = 0; i < 8; i++) {
    uint32_t j = (i + 1) % 8, q[4] = {i, j, 8 + j, 8 + i};
    F(plc, 4, q);
  }
  return plc;
}

/* An acute spike: a cone of n sides, base radius r, height 1. */
static cdt3_plc *gen_spike(int n, double r) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  uint32_t base[64];
  for (int i = 0; i < n; i++) {
    double a = 2 * PI_ * i / n;
    base[n - 1 - i] = P3(plc, r * cos(a), r * sin(a), 0);
  }
  uint32_t apex = P3(plc, 0, 0, 1);
  F(plc, (uint32_t)n, base);
  for (int i = 0; i < n; i++) {
    uint32_t t[3] = {(uint32_t)i, (uint32_t)((i + 1) % n), apex};
    F(plc, 3, t);
  }
  return plc;
}

/* Two spikes meeting at their apex (a bow tie of cones) plus a box around:
 * acute angles between segments of different facets. */
static cdt3_plc *gen_double_spike(void) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  uint32_t apex = P3(plc, 0, 0, 0), b1[6], b2[6];
  for (int i = 0; i < 6; i++) {
    double a = 2 * PI_ * i / 6;
    b1[5 - i] = P3(plc, 0.05 * cos(a), 0.05 * sin(a), -1);
  }
  for (int i = 0; i < 6; i++) {
    double a = 2 * PI_ * i / 6 + 0.3;
    b2[i] = P3(plc, 0.08 + 0.05 * cos(a), 0.05 * sin(a), 1);
  }
  F(plc, 6, b1), F(plc, 6, b2);
  for (int i = 0; i < 6; i++) {
    uint32_t t1[3] = {b1[(i + 1) % 6], b1[i], apex}, t2[3] = {b2[i], b2[(i + 1) % 6], apex};
    F(plc, 3, t1), F(plc, 3, t2);
  }
  return plc;
}

/* Acute stress: nseg explicit segments from the origin to a small cap
 * (pairwise angles down to angle_deg / nseg), with npts random points
 * scattered around them so that most are missing. Every split near the
 * origin must nest on spheres around it, not cascade. */
static cdt3_plc *gen_acute_fan(int nseg, double angle_deg, int npts, uint64_t seed) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  core_rng r;
  core_rng_seed(&r, seed);
  uint32_t o = P3(plc, 0, 0, 0);
  double a = angle_deg * PI_ / 180;
  for (int i = 0; i < nseg; i++) {
    double t = a * (i + 1) / nseg, ph = 2.399963 * i; /* golden-angle spiral on the cap */
    uint32_t v = P3(plc, sin(t) * cos(ph), sin(t) * sin(ph), cos(t));
    REQUIRE(cdt3_plc_add_segment(plc, o, v, 0) == CDT3_OK);
  }
  for (int i = 0; i < npts; i++) {
    double z = 0.05 + 0.9 * core_rng_unit(&r), rad = z * sin(a) * 1.5 * core_rng_unit(&r);
    double ph = 6.283185307179586 * core_rng_unit(&r);
    P3(plc, rad * cos(ph), rad * sin(ph), z);
  }
  return plc;
}

/* A slab [0,n] x [0,w n] x [-1,0] whose top is a grid of n x n rectangles
 * (1 by w), each split along one diagonal into two triangle facets (meant
 * for runs without facet merging). The rectangles are cocircular, so the
 * symbolic tie-break, not the geometry, decides which diagonal D0 has (here
 * never the mesh's); a split point on one diagonal must not knock out the
 * sides it shares with its neighbours (that costs one more point per side). */
static cdt3_plc *gen_grid_slab(int n, double w) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  uint32_t g[17][17], b[4];
  REQUIRE(n <= 16);
  for (int j = 0; j <= n; j++)
    for (int i = 0; i <= n; i++) g[j][i] = P3(plc, i, w * j, 0);
  b[0] = P3(plc, 0, 0, -1), b[1] = P3(plc, n, 0, -1), b[2] = P3(plc, n, w * n, -1), b[3] = P3(plc, 0, w * n, -1);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      uint32_t t1[3] = {g[j][i], g[j][i + 1], g[j + 1][i + 1]}, t2[3] = {g[j][i], g[j + 1][i + 1], g[j + 1][i]};
      F(plc, 3, t1), F(plc, 3, t2);
    }
  uint32_t bot[4] = {b[0], b[3], b[2], b[1]};
  F(plc, 4, bot);
  /* each side: two bottom corners, then the grid points of its top edge back */
  for (int k = 0; k < 4; k++) {
    uint32_t side[20], m = 0;
    side[m++] = b[k];
    side[m++] = b[(k + 1) % 4];
    for (int i = 0; i <= n; i++)
      side[m++] = k == 0 ? g[0][n - i] : k == 1 ? g[n - i][n] : k == 2 ? g[n][i] : g[i][0];
    F(plc, m, side);
  }
  return plc;
}

/* A bipyramid whose waist is one facet: an n x n grid of points i a + j b on
 * a tilted plane (integers, so exactly coplanar), a and b orthogonal in that
 * plane, so every cell is a rectangle, cocircular in the plane; in the
 * facet's projection (dropping z) the cells are parallelograms, not
 * cocircular. The facet's CDT must be the triangulation the Delaunay
 * tetrahedralization of all points has (cdt2d.h: the in-plane circle for
 * exactly coplanar points, ties broken by the ranks as the 3D perturbation
 * breaks them), with ties by rank (ranked) or by point id: every region
 * triangle a face of D0, checked against D0 itself (not against the circle
 * test the CDT was built with). And the projected circle would have chosen
 * other diagonals, so the projection's rule would fail this. */
static void test_tilted_grid(int ranked) {
  static const double a[3] = {15, 16, -13}, b[3] = {-135, 116, -13}, nrm[3] = {2, 3, 6};
  enum { n = 6 };
  const char *name = ranked ? "tilted-grid (ranked)" : "tilted-grid (by id)";
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  uint32_t id[n][n];
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      id[i][j] = P3(plc, i * a[0] + j * b[0], i * a[1] + j * b[1], i * a[2] + j * b[2]);
  double c[3];
  for (int k = 0; k < 3; k++) c[k] = 0.5 * (n - 1) * (a[k] + b[k]);
  uint32_t up = P3(plc, c[0] + 100 * nrm[0], c[1] + 100 * nrm[1], c[2] + 100 * nrm[2]);
  uint32_t down = P3(plc, c[0] - 100 * nrm[0], c[1] - 100 * nrm[1], c[2] - 100 * nrm[2]);
  /* the waist: the grid's boundary, then every interior point alone */
  uint32_t verts[4 * n + n * n], sizes[1 + n * n], nb = 0, np = 1;
  for (int i = 0; i < n - 1; i++) verts[nb++] = id[i][0];
  for (int j = 0; j < n - 1; j++) verts[nb++] = id[n - 1][j];
  for (int i = n - 1; i > 0; i--) verts[nb++] = id[i][n - 1];
  for (int j = n - 1; j > 0; j--) verts[nb++] = id[0][j];
  sizes[0] = nb;
  uint32_t nv = nb;
  for (int i = 1; i < n - 1; i++)
    for (int j = 1; j < n - 1; j++) verts[nv++] = id[i][j], sizes[np++] = 1;
  REQUIRE(cdt3_plc_add_facet(plc, np, sizes, verts, 0, NULL, 1, NULL) == CDT3_OK);
  for (uint32_t k = 0; k < nb; k++) {
    uint32_t t1[3] = {up, verts[k], verts[(k + 1) % nb]}, t2[3] = {down, verts[(k + 1) % nb], verts[k]};
    F(plc, 3, t1);
    F(plc, 3, t2);
  }
  plc_prep *pp = NULL;
  ct c0;
  memset(&c0, 0, sizeof c0);
  cdt3_status st = plc_prep_build(ctx, plc, NULL, &pp);
  if (!st) st = plc_check_segments(pp);
  if (!st && ranked) st = plc_tiebreak_rank(pp, &pp->rank, NULL);
  fct_set *fs = NULL;
  if (!st) st = fct_set_build(pp, 0, &fs);
  if (!st) st = ct_init(&c0, pp, fs, 0); /* owns fs */
  if (!st) st = ct_delaunay(&c0, pp->rank, 1);
  CHECKF(st == CDT3_OK, "%s: %s", name, cdt3_ctx_error(ctx));
  uint32_t *tri = NULL;
  size_t cap = 0, ngrid = 0, nfaces = 0, projected_bad = 0;
  for (uint32_t f = 0; !st && f < c0.fs->n; f++) {
    const fct_cdt *cd = c0.fs->cdt[f];
    if (!cd || cd->nv < (uint32_t)(n * n)) continue;
    size_t nt = 0;
    REQUIRE(fct_cdt_region(cd, &tri, &nt, &cap) == CDT3_OK);
    ngrid += nt;
    for (size_t k = 0; k < nt; k++) {
      uint32_t t;
      int i;
      nfaces += dt_find_face(&c0.T, tri[3 * k], tri[3 * k + 1], tri[3 * k + 2], &t, &i) != 0;
    }
    CHECKF(cdt2d_check(cd, name) == 0, "%s", name);
    /* unconstrained edges the projected circle would flip */
    for (uint32_t t = 0; t < cd->nt; t++) {
      if ((cd->tf[t] & (FCT_DEAD | FCT_IN)) != FCT_IN) continue;
      const uint32_t *v = cd->tv + 3 * (size_t)t;
      for (int i = 0; i < 3; i++) {
        uint32_t o = cd->tn[3 * (size_t)t + i];
        if (o == PLC_NONE || o / 3 < t || ((cd->tf[t] >> i) & 1)) continue;
        projected_bad += pred_incircle(cd->uv + 2 * (size_t)v[0], cd->uv + 2 * (size_t)v[1],
                                       cd->uv + 2 * (size_t)v[2], cd->uv + 2 * (size_t)cd->tv[o]) > 0;
      }
    }
  }
  core_free(ctx, tri);
  if (!st) {
    printf("%-28s %zu facet triangles, %zu of them faces of D0; %zu edges not Delaunay in the projection\n", name,
           ngrid, nfaces, projected_bad);
    CHECKF(ngrid == 2 * (n - 1) * (n - 1), "%s: %zu grid triangles", name, ngrid);
    CHECKF(nfaces == ngrid, "%s: %zu of %zu facet triangles are no faces of D0", name, ngrid - nfaces, ngrid);
    CHECKF(projected_bad > 0, "%s: the projection would choose the same diagonals", name);
  }
  if (c0.ctx) ct_free(&c0);
  else fct_set_free(fs);
  plc_prep_free(pp);
  cdt3_plc_free(plc);
}

static int same_result(const result *a, const result *b) {
  return a->nverts == b->nverts && !memcmp(a->xyz, b->xyz, 3 * sizeof(double) * a->nverts);
}

static void run_plc(cdt3_plc *plc, const char *name, int expect_zero) {
  cdt3_options opt;
  cdt3_options_default(&opt);
  result r1, r2;
  cdt3_status s = run(plc, &opt, name, &r1);
  CHECKF(s == CDT3_OK, "%s: %s", name, cdt3_ctx_error(ctx));
  if (!s) {
    if (expect_zero) CHECKF(r1.steiner == 0, "%s: %llu Steiner points", name, (unsigned long long)r1.steiner);
    s = run(plc, &opt, name, &r2);
    CHECK(s == CDT3_OK && same_result(&r1, &r2));
    free(r2.xyz);
  }
  free(r1.xyz);
}

static int corpus(void) {
  const char *root = getenv("CDT3_CORPORA");
  if (!root || !*root) TEST_SKIP("CDT3_CORPORA not set");
  char dir[4096];
  snprintf(dir, sizeof dir, "%s/A_classic_plc", root);
  DIR *dp = opendir(dir);
  if (!dp) TEST_SKIP("corpus A_classic_plc absent");
  char *names[256];
  int n = 0;
  struct dirent *e;
  while ((e = readdir(dp)) && n < 256)
    if (e->d_name[0] != '.') names[n++] = strdup(e->d_name);
  closedir(dp);
  /* deterministic order */
  for (int i = 1; i < n; i++)
    for (int j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
      char *t = names[j];
      names[j] = names[j - 1], names[j - 1] = t;
    }
  for (int i = 0; i < n; i++) {
    char path[8192];
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    cdt3_plc *plc;
    cdt3_status s = cdt3_plc_read(ctx, path, &plc);
    CHECKF(s == CDT3_OK, "%s: %s", names[i], cdt3_ctx_error(ctx));
    if (!s) {
      run_plc(plc, names[i], 0);
      cdt3_plc_free(plc);
    }
    free(names[i]);
  }
  return 0;
}

int main(int argc, char **argv) {
  ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  if (argc > 2 && !strcmp(argv[1], "--file")) {
    cdt3_options opt;
    cdt3_options_default(&opt);
    for (int i = 3; i < argc; i++) {
      if (!strcmp(argv[i], "--no-merge")) opt.merge = 0;
      if (!strcmp(argv[i], "--merge-tol") && i + 1 < argc) opt.merge_tol = atof(argv[++i]);
      if (!strcmp(argv[i], "--seed") && i + 1 < argc) opt.seed = strtoull(argv[++i], NULL, 10);
      if (!strcmp(argv[i], "--write") && i + 1 < argc) write_prefix = argv[++i];
    }
    cdt3_plc *plc;
    cdt3_status s = cdt3_plc_read(ctx, argv[2], &plc);
    CHECKF(s == CDT3_OK, "%s", cdt3_ctx_error(ctx));
    if (!s) {
      const char *b = strrchr(argv[2], '/');
      result r;
      s = run(plc, &opt, b ? b + 1 : argv[2], &r);
      CHECK(s == CDT3_OK);
      if (!s) free(r.xyz);
      cdt3_plc_free(plc);
    }
  } else if (argc > 1 && !strcmp(argv[1], "--corpus")) {
    corpus();
  } else {
    cdt3_plc *p;
    test_tilted_grid(1);
    test_tilted_grid(0);
    test_near_crossing();
    p = gen_cube(), run_plc(p, "cube", 1), cdt3_plc_free(p);
    p = gen_schoenhardt(), run_plc(p, "schoenhardt", 0), cdt3_plc_free(p);
    p = gen_tee(), run_plc(p, "tee", 0), cdt3_plc_free(p);
    p = gen_spike(10, 0.02), run_plc(p, "spike-10", 0), cdt3_plc_free(p);
    p = gen_spike(24, 0.01), run_plc(p, "spike-24", 0), cdt3_plc_free(p);
    p = gen_double_spike(), run_plc(p, "double-spike", 0), cdt3_plc_free(p);
    /* acute stress cases: must terminate with a bounded number of points */
    for (int k = 0; k < 4; k++) {
      static const int ns[4] = {2, 5, 12, 30};
      static const double ang[4] = {1, 5, 20, 50};
      char name[64];
      snprintf(name, sizeof name, "acute-fan-%d-%g", ns[k], ang[k]);
      p = gen_acute_fan(ns[k], ang[k], 60, 7 + (uint64_t)k);
      cdt3_options o2;
      cdt3_options_default(&o2);
      o2.max_steiner = 20000; /* a runaway stops with CDT3_ELIMIT and fails here */
      result rr;
      cdt3_status s2 = run(p, &o2, name, &rr);
      CHECKF(s2 == CDT3_OK, "%s: %s", name, cdt3_ctx_error(ctx));
      if (!s2) {
        CHECKF(rr.missing > 0, "%s: nothing to recover", name);
        CHECKF(rr.steiner < 40 * (uint64_t)ns[k] + 200, "%s: %llu Steiner points", name,
               (unsigned long long)rr.steiner);
        free(rr.xyz);
      }
      cdt3_plc_free(p);
    }
    /* Cocircular grids without merging: every missing diagonal needs one
     * point, and a good split point costs nothing more. */
    for (int k = 0; k < 3; k++) {
      static const double w[3] = {1, 0.8125, 1.25};
      const int n = 12;
      char name[64];
      snprintf(name, sizeof name, "grid-slab-%g", w[k]);
      p = gen_grid_slab(n, w[k]);
      cdt3_options o2;
      cdt3_options_default(&o2);
      o2.merge = 0;
      result rr;
      cdt3_status s2 = run(p, &o2, name, &rr);
      CHECKF(s2 == CDT3_OK, "%s: %s", name, cdt3_ctx_error(ctx));
      if (!s2) {
        printf("%-28s missing in D0 %llu\n", name, (unsigned long long)rr.missing_d0);
        CHECKF(rr.missing_d0 > 0, "%s: nothing to recover", name);
        /* Squares: the midpoint of a diagonal is on the diametral circles of
         * the sides, later points lose the tie, so one point per missing
         * diagonal is enough. Rectangles: central points on both sides of a
         * long side remove it; splitting every diagonal at its centre costs
         * one more point per interior long side, so stay below that. */
        uint64_t bound = w[k] == 1 ? rr.missing_d0 : rr.missing_d0 + (uint64_t)(n * (n - 1)) - 1;
        CHECKF(rr.steiner <= bound, "%s: %llu Steiner points for %llu missing diagonals", name,
               (unsigned long long)rr.steiner, (unsigned long long)rr.missing_d0);
        free(rr.xyz);
      }
      cdt3_plc_free(p);
    }
    /* max_steiner stops a run that needs more points, with CDT3_ELIMIT */
    p = gen_acute_fan(5, 5, 60, 8);
    cdt3_options opt;
    cdt3_options_default(&opt);
    opt.max_steiner = 10;
    result r;
    cdt3_status s = run(p, &opt, "acute-fan limited to 10", &r);
    CHECKF(s == CDT3_ELIMIT && strstr(cdt3_ctx_error(ctx), "max-steiner") != NULL, "%d %s", s,
           cdt3_ctx_error(ctx));
    if (!s) free(r.xyz);
    cdt3_plc_free(p);
  }
  CHECK(cdt3_ctx_bytes(ctx) == 0);
  cdt3_ctx_free(ctx);
  return test_done(argc > 1 ? argv[1] : "test_segrec");
}
