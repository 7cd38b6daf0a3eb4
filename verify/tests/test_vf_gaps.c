/* test_vf_gaps.c -- cases the first version of the verifier certified wrongly
 * (or could not decide), each next to a valid base that must pass:
 *  - a facet tiled across an explicit segment drawn inside it (both diagonals
 *    of a warped quad are mesh edges; the tiling uses the other one);
 *  - a facet point (1-vertex polygon) that is not a vertex of the tiling;
 *  - two fans of tets around one edge overlapping (carved mode);
 *  - two parts overlapping where the point just outside a boundary face lies
 *    on a face plane of the covering tet, parallel to its normal (the
 *    perturbation's first two terms vanish);
 *  - region attributes: a tet of the wrong region;
 *  - two facets within the merge tolerance whose shared segment is a chain
 *    of mesh edges, tiled across it (the mesher merged them): certified;
 *  - point location without a work cap: many separate parts, one overlap;
 *  - the location grid against brute force on random boxes.
 * Meshes are built by hand: points are the PLC's, in order. */
#define _POSIX_C_SOURCE 200809L
#include "cdt3.h"
#include "test.h"
#include "vf_angle.h"
#include "vf_locate.h"
#include "vf_mesh.h"
#include "vf_order.h"
#include "vf_plc.h"
#include "vf_test_plc.h"
#include "vf_util.h"
#include "vf_verify.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char NAMES[] = VF_CHECK_NAMES;

typedef struct gcase {
  const char *name;
  vf_plc plc;
  vf_mesh mesh;
  int hull;
  double merge_angle; /* --merge-angle (0: off) */
} gcase;

/* Set for a case whose PLC is itself invalid: P is skipped, so that the mesh
 * checks are exercised on it too. */
static int skip_p;

/* ------------------------------------------------------------ building */

typedef struct pdesc {
  uint32_t npts;
  const double (*pts)[3];
  uint32_t nfac;
  const uint32_t *fsize; /* vertices of each facet's single polygon */
  const uint32_t *fvert; /* 0-based, one after another */
  uint32_t nseg;
  const uint32_t (*seg)[2];
  uint32_t nreg;
  const double (*reg)[4]; /* x y z attribute */
} pdesc;

static void make_plc(gcase *g, const pdesc *d) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  cdt3_plc *plc;
  REQUIRE(ctx && cdt3_plc_new(ctx, &plc) == CDT3_OK);
  for (uint32_t i = 0; i < d->npts; i++)
    REQUIRE(cdt3_plc_add_point(plc, d->pts[i], 0, NULL) == CDT3_OK);
  const uint32_t *v = d->fvert;
  for (uint32_t f = 0; f < d->nfac; f++) {
    REQUIRE(cdt3_plc_add_facet(plc, 1, &d->fsize[f], v, 0, NULL, 1, NULL) == CDT3_OK);
    v += d->fsize[f];
  }
  for (uint32_t s = 0; s < d->nseg; s++)
    REQUIRE(cdt3_plc_add_segment(plc, d->seg[s][0], d->seg[s][1], 0) == CDT3_OK);
  for (uint32_t r = 0; r < d->nreg; r++)
    REQUIRE(cdt3_plc_add_region(plc, d->reg[r], d->reg[r][3], 0) == CDT3_OK);
  char err[256];
  REQUIRE(vf_test_plc_from_cdt3(&g->plc, plc, err, sizeof err) == 0);
  cdt3_plc_free(plc);
  cdt3_ctx_free(ctx);
}

static int orient(const double *a, const double *b, const double *c, const double *d) {
  vf_num nm;
  vf_num_init(&nm);
  int s = vf_orient3d(&nm, a, b, c, d);
  vf_num_clear(&nm);
  return s;
}

/* Mesh on the PLC's points; tets made positive by swapping their last two
 * entries (the first one, which fixes the first face, stays). */
static void make_mesh(gcase *g, uint32_t ntets, const uint32_t (*tets)[4], uint32_t nfaces,
                      const uint32_t (*faces)[3]) {
  vf_mesh *m = &g->mesh;
  memset(m, 0, sizeof *m);
  m->base = 1;
  m->npoints = g->plc.npoints;
  m->xyz = malloc(3 * sizeof(double) * m->npoints);
  REQUIRE(m->xyz);
  memcpy(m->xyz, g->plc.xyz, 3 * sizeof(double) * m->npoints);
  m->ntets = ntets;
  m->tet = malloc(4 * sizeof(uint32_t) * (ntets + 1));
  REQUIRE(m->tet);
  for (uint32_t t = 0; t < ntets; t++) {
    uint32_t *T = m->tet + 4 * t;
    memcpy(T, tets[t], sizeof tets[t]);
    int s = orient(m->xyz + 3 * T[0], m->xyz + 3 * T[1], m->xyz + 3 * T[2], m->xyz + 3 * T[3]);
    REQUIRE(s != 0);
    if (s < 0) {
      uint32_t x = T[2];
      T[2] = T[3];
      T[3] = x;
    }
  }
  m->nfaces = nfaces;
  m->has_face_file = 1;
  m->face = malloc(3 * sizeof(uint32_t) * (nfaces + 1));
  REQUIRE(m->face);
  if (nfaces) memcpy(m->face, faces, 3 * sizeof(uint32_t) * nfaces);
}

/* .face rows = every boundary face of the tets (faces in one tet only) */
static uint32_t boundary_rows(const uint32_t (*tets)[4], uint32_t nt, uint32_t (*out)[3]) {
  static const int F[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  uint32_t n = 0;
  for (uint32_t t = 0; t < nt; t++)
    for (int i = 0; i < 4; i++) {
      uint32_t f[3] = {tets[t][F[i][0]], tets[t][F[i][1]], tets[t][F[i][2]]}, cnt = 0;
      vf_sort3(f);
      for (uint32_t u = 0; u < nt; u++)
        for (int j = 0; j < 4; j++) {
          uint32_t h[3] = {tets[u][F[j][0]], tets[u][F[j][1]], tets[u][F[j][2]]};
          vf_sort3(h);
          cnt += memcmp(f, h, sizeof f) == 0;
        }
      if (cnt == 1) memcpy(out[n++], f, sizeof f);
    }
  return n;
}

static void free_case(gcase *g) {
  vf_plc_free(&g->plc);
  vf_mesh_free(&g->mesh);
}

/* ------------------------------------------------------------ running */

static char finfo[600]; /* F's counts of the last run */

/* First failing check (-1: certified), its witness into w. */
static int run(gcase *g, char *w, size_t wn) {
  vf_opts opt;
  memset(&opt, 0, sizeof opt);
  opt.tol_rel = 1e-12;
  opt.merge_tol = 1e-8;
  opt.hull = g->hull;
  opt.merge_angle = g->merge_angle;
  opt.skip_p = skip_p;
  opt.threads = 2;
  vf_state st;
  char err[256];
  if (!g->mesh.orig) REQUIRE(vf_mesh_morton(&g->mesh) == 0);
  REQUIRE(vf_run(&st, &opt, &g->plc, &g->mesh, err, sizeof err) == 0);
  int got = -1;
  for (int c = 0; c < VF_NCHECKS && got < 0; c++)
    if (st.res[c].status != VF_PASS) got = c;
  snprintf(w, wn, "%s", got < 0 ? "" : st.res[got].witness);
  snprintf(finfo, sizeof finfo, "%s", st.res[VF_CF].info);
  vf_free(&st);
  return got;
}

static int ncases, nok;

/* The base must be certified; the mutant must fail check want first, with a
 * witness holding `says`. */
static void expect(gcase *g, int want, const char *says) {
  char w[700];
  int got = run(g, w, sizeof w);
  ncases++;
  int ok = want < 0 ? got < 0 : got == want && strstr(w, says) != NULL;
  nok += ok;
  CHECKF(ok, "%s: %s by %c (%s), expected %s%c", g->name, got < 0 ? "certified" : "caught",
         got < 0 ? '-' : NAMES[got], w, want < 0 ? "certified" : "caught by ",
         want < 0 ? ' ' : NAMES[want]);
  printf("  %-34s %s%c %.120s\n", g->name, got < 0 ? "certified" : "caught by ",
         got < 0 ? ' ' : NAMES[got], w);
}

/* ------------------------------------------------------------ the cases */

/* A warped quad a b c d (c lifted) with an explicit segment ac: the flat tet
 * abcd holds both diagonals; tets to e above and f below. The tiling must use
 * ac (abc, acd); abd, bcd tile the projected quad just as well. */
static void case_in_facet_segment(void) {
  static const double X[6][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.1}, {0, 1, 0}, {0.5, 0.5, 2}, {0.5, 0.5, -2}};
  static const uint32_t fs[1] = {4}, fv[4] = {0, 1, 2, 3};
  static const uint32_t sg[1][2] = {{0, 2}};
  static const uint32_t T[5][4] = {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 2, 3, 4}, {0, 1, 3, 5}, {1, 2, 3, 5}};
  static const uint32_t good[2][3] = {{0, 1, 2}, {0, 2, 3}}, bad[2][3] = {{0, 1, 3}, {1, 2, 3}};
  pdesc d = {6, X, 1, fs, fv, 1, sg, 0, NULL};
  for (int k = 0; k < 2; k++) {
    gcase g = {k ? "in-facet segment ignored by tiling" : "in-facet segment respected", {0}, {0}, 1, 0};
    make_plc(&g, &d);
    make_mesh(&g, 5, T, 2, k ? bad : good);
    expect(&g, k ? VF_CF : -1, "segment");
    free_case(&g);
  }
}

/* A triangle a b c with a point p (1-vertex polygon) lifted a little: the
 * flat tet abcp; tets from e above to the three faces at p, f far below abc.
 * The tiling must use p (abp, bcp, cap); abc alone tiles the projection too. */
static void case_facet_point(void) {
  static const double X[6][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0.05}, {0.3, 0.3, 1}, {0.3, 0.3, -20}};
  static const uint32_t fs[2] = {3, 1}, fv[4] = {0, 1, 2, 3};
  static const uint32_t T[5][4] = {{0, 1, 2, 3}, {0, 1, 3, 4}, {1, 2, 3, 4}, {2, 0, 3, 4}, {0, 1, 2, 5}};
  static const uint32_t good[3][3] = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}}, bad[1][3] = {{0, 1, 2}};
  pdesc d = {6, X, 0, fs, fv, 0, NULL, 0, NULL};
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  for (int k = 0; k < 2; k++) {
    gcase g = {k ? "facet point not a tiling vertex" : "facet point in the tiling", {0}, {0}, 1, 0};
    /* one facet of two polygons: the triangle and the point */
    cdt3_plc *plc;
    REQUIRE(ctx && cdt3_plc_new(ctx, &plc) == CDT3_OK);
    for (uint32_t i = 0; i < d.npts; i++) REQUIRE(cdt3_plc_add_point(plc, X[i], 0, NULL) == CDT3_OK);
    REQUIRE(cdt3_plc_add_facet(plc, 2, fs, fv, 0, NULL, 1, NULL) == CDT3_OK);
    char err[256];
    REQUIRE(vf_test_plc_from_cdt3(&g.plc, plc, err, sizeof err) == 0);
    cdt3_plc_free(plc);
    make_mesh(&g, 5, T, k ? 1 : 3, k ? bad : good);
    expect(&g, k ? VF_CF : -1, "not a vertex of its subfaces");
    free_case(&g);
  }
  cdt3_ctx_free(ctx);
}

/* Two tets on edge uv only (carved): A spans the directions 0..90 degrees,
 * B 30..120 (overlap) or 180..270 (none). Rows start with the vertex whose
 * opposite face is the one the location test steps off, chosen so that both
 * points it tries lie outside the other tet: only the fan test sees it. */
static void case_fans(void) {
  static const double X[6][3] = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {0, 1, 0.5},
                                 {0.0866, 0.05, 0.5}, {-0.05, 0.0866, 0.5}};
  static const double Y[6][3] = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {0, 1, 0.5},
                                 {-0.1, 0, 0.5}, {0, -0.1, 0.5}};
  static const uint32_t T[2][4] = {{3, 0, 1, 2}, {4, 0, 1, 5}};
  for (int k = 0; k < 2; k++) {
    uint32_t rows[8][3], fv[24], fs[8];
    uint32_t nr = boundary_rows(T, 2, rows);
    for (uint32_t i = 0; i < nr; i++) {
      fs[i] = 3;
      memcpy(fv + 3 * i, rows[i], sizeof rows[i]);
    }
    pdesc d = {6, k ? X : Y, nr, fs, fv, 0, NULL, 0, NULL};
    gcase g = {k ? "two fans overlapping at an edge" : "two fans apart at an edge", {0}, {0}, 0, 0};
    make_plc(&g, &d);
    make_mesh(&g, 2, T, nr, (const uint32_t(*)[3])rows);
    /* the overlapping fans' boundary is itself an invalid PLC: P, run first,
     * says so; without P, T must still catch the overlapping mesh */
    expect(&g, k ? VF_CP : -1, k ? "INVALID PLC" : "");
    skip_p = k;
    if (k) expect(&g, VF_CT, "around");
    skip_p = 0;
    free_case(&g);
  }
}

/* T1 below the plane z = 0 with top face f (centroid at the origin); T2 on
 * x > 0 with a face in the plane x = 0 through the origin: the point just
 * above f is on that plane, which is parallel to f's normal -- only the next
 * perturbation term (along an edge of f, here +x) puts it inside T2. */
static void case_perturbation(void) {
  static const double X[8][3] = {{-1, -1, 0}, {2, -1, 0}, {-1, 2, 0}, {0, 0, -1},
                                 {3, 0, 0},   {0, -3, -3}, {0, 3, -3}, {0, 0, 3}};
  static const uint32_t T1[1][4] = {{3, 0, 1, 2}}, T2[1][4] = {{7, 4, 5, 6}};
  for (int k = 0; k < 2; k++) {
    uint32_t T[2][4], rows[8][3], fv[24], fs[8];
    memcpy(T[0], T1[0], sizeof T[0]);
    memcpy(T[1], T2[0], sizeof T[1]);
    uint32_t nt = k ? 2 : 1, nr = boundary_rows((const uint32_t(*)[4])T, nt, rows);
    for (uint32_t i = 0; i < nr; i++) {
      fs[i] = 3;
      memcpy(fv + 3 * i, rows[i], sizeof rows[i]);
    }
    pdesc d = {k ? 8u : 4u, X, nr, fs, fv, 0, NULL, 0, NULL};
    gcase g = {k ? "overlap seen by the 2nd perturbation term" : "one tet alone", {0}, {0}, 0, 0};
    make_plc(&g, &d);
    make_mesh(&g, nt, (const uint32_t(*)[4])T, nr, (const uint32_t(*)[3])rows);
    expect(&g, k ? VF_CP : -1, k ? "INVALID PLC" : "");
    skip_p = k;
    if (k) expect(&g, VF_CT, "covers the outside of boundary face");
    skip_p = 0;
    free_case(&g);
  }
}

/* A square as two triangle facets abc, acd (d lifted by 1e-13: within the
 * merge tolerance), the flat tet abcd holding both diagonals, tets from e
 * above to its upper faces abd, bcd, from f below to abc, acd. Tiled as abc, acd (the facets) or as abd, bcd (the merged
 * square, the diagonal ac still a mesh edge): both certified, the second by
 * joining the facets across the chain ac. */
static void case_mergeable_chain(void) {
  static const double X[6][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1e-13}, {0.5, 0.5, 2}, {0.5, 0.5, -2}};
  static const uint32_t fs[2] = {3, 3}, fv[6] = {0, 1, 2, 0, 2, 3};
  static const uint32_t T[5][4] = {{0, 1, 2, 3}, {0, 1, 3, 4}, {1, 2, 3, 4}, {0, 1, 2, 5}, {0, 2, 3, 5}};
  static const uint32_t kept[2][3] = {{0, 1, 2}, {0, 2, 3}}, merged[2][3] = {{0, 1, 3}, {1, 2, 3}};
  pdesc d = {6, X, 2, fs, fv, 0, NULL, 0, NULL};
  for (int k = 0; k < 2; k++) {
    gcase g = {k ? "mergeable facets tiled as merged" : "mergeable facets tiled apart", {0}, {0}, 1, 0};
    make_plc(&g, &d);
    make_mesh(&g, 5, T, 2, k ? merged : kept);
    expect(&g, -1, "");
    CHECKF(!k || strstr(finfo, "joined_across_mergeable_chains=ignored"), "F info: %s", finfo);
    free_case(&g);
  }
}

/* Two boxes stacked (z 0..1, 1..2) with region points 7 below, 9 above; each
 * box cut into 6 tets around its diagonal. One tet given the other box's
 * attribute must fail R; TetGen-style truncated attributes pass. */
static void case_regions(void) {
  double X[12][3];
  for (int i = 0; i < 12; i++) {
    X[i][0] = (i & 1) ^ ((i >> 1) & 1);
    X[i][1] = (i >> 1) & 1;
    X[i][2] = i / 4;
  }
  /* per layer l: corners 4l .. 4l+3 at z = l: (0,0) (1,0) (1,1) (0,1) */
  static const uint32_t K[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                   {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  uint32_t T[12][4];
  for (int b = 0; b < 2; b++)
    for (int t = 0; t < 6; t++)
      for (int q = 0; q < 4; q++) T[6 * b + t][q] = K[t][q] + 4 * (uint32_t)b;
  static const uint32_t quad[11][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {8, 9, 10, 11}, {0, 1, 5, 4},
                                       {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 9, 8},
                                       {5, 6, 10, 9}, {6, 7, 11, 10}, {7, 4, 8, 11}};
  uint32_t fs[11], fv[44];
  for (int f = 0; f < 11; f++) {
    fs[f] = 4;
    memcpy(fv + 4 * f, quad[f], sizeof quad[f]);
  }
  /* subfaces: the triangles of the tets on the facets (boundary and z = 1) */
  uint32_t rows[64][3], nr = 0;
  static const int F[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (int t = 0; t < 12; t++)
    for (int i = 0; i < 4; i++) {
      uint32_t f[3] = {T[t][F[i][0]], T[t][F[i][1]], T[t][F[i][2]]};
      int on = 0;
      for (int a = 0; a < 3 && !on; a++) { /* all three on one side of the unit boxes */
        double v0 = X[f[0]][a], same = 1;
        for (int q = 1; q < 3; q++) same = same && X[f[q]][a] == v0;
        on = same > 0;
      }
      if (!on) continue;
      vf_sort3(f);
      int dup = 0;
      for (uint32_t r = 0; r < nr && !dup; r++) dup = !memcmp(rows[r], f, sizeof f);
      if (!dup) memcpy(rows[nr++], f, sizeof f);
    }
  static const double R[2][4] = {{0.5, 0.5, 0.5, 7}, {0.5, 0.5, 1.5, 9.5}};
  for (int k = 0; k < 3; k++) {
    pdesc d = {12, (const double(*)[3])X, 11, fs, fv, 0, NULL, 2, R};
    gcase g = {k == 0 ? "region attributes right" : k == 1 ? "region attributes truncated (TetGen)"
                                                           : "a tet of the wrong region",
               {0}, {0}, 0, 0};
    make_plc(&g, &d);
    make_mesh(&g, 12, (const uint32_t(*)[4])T, nr, (const uint32_t(*)[3])rows);
    g.mesh.ntetattr = 1;
    g.mesh.tetattr = malloc(12 * sizeof(double));
    REQUIRE(g.mesh.tetattr);
    for (int t = 0; t < 12; t++) g.mesh.tetattr[t] = t < 6 ? 7 : (k == 1 ? 9 : 9.5);
    if (k == 2) g.mesh.tetattr[3] = 9.5;
    expect(&g, k == 2 ? VF_CR : -1, "has region attribute 9.5, but its cell holds region point 1");
    free_case(&g);
  }
}

/* n separate unit-ish tets along x; the last one is a copy of the first moved
 * by half its size: an overlap only the location of parts can see. More
 * queries times tets than the old brute-force cap (4e9) allowed. */
static void case_many_parts(void) {
  const uint32_t n = 65000;
  double (*X)[3] = malloc(sizeof *X * 4 * n);
  uint32_t (*T)[4] = malloc(sizeof *T * n), (*rows)[3] = malloc(sizeof *rows * 4 * n);
  uint32_t *fs = malloc(sizeof *fs * 4 * n), *fv = malloc(sizeof *fv * 12 * n);
  REQUIRE(X && T && rows && fs && fv);
  static const double B[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  static const int F[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (int k = 0; k < 2; k++) {
    for (uint32_t t = 0; t < n; t++) {
      double sx = 2.0 * t;
      if (k && t == n - 1) sx = 0.25; /* overlaps tet 0 */
      for (int i = 0; i < 4; i++) {
        X[4 * t + (uint32_t)i][0] = B[i][0] + sx;
        X[4 * t + (uint32_t)i][1] = B[i][1] + (k && t == n - 1 ? 0.25 : 0);
        X[4 * t + (uint32_t)i][2] = B[i][2] + (k && t == n - 1 ? 0.25 : 0);
        T[t][i] = 4 * t + (uint32_t)i;
      }
      for (int i = 0; i < 4; i++) {
        for (int q = 0; q < 3; q++) rows[4 * t + (uint32_t)i][q] = 4 * t + (uint32_t)F[i][q];
        fs[4 * t + (uint32_t)i] = 3;
        memcpy(fv + 3 * (4 * t + (uint32_t)i), rows[4 * t + (uint32_t)i], 3 * sizeof(uint32_t));
      }
    }
    pdesc d = {4 * n, (const double(*)[3])X, 4 * n, fs, fv, 0, NULL, 0, NULL};
    gcase g = {k ? "65000 parts, the last two overlap" : "65000 separate parts", {0}, {0}, 0, 0};
    make_plc(&g, &d);
    make_mesh(&g, n, (const uint32_t(*)[4])T, 4 * n, (const uint32_t(*)[3])rows);
    expect(&g, k ? VF_CP : -1, k ? "INVALID PLC" : "");
    skip_p = k;
    if (k) expect(&g, VF_CT, "covers the outside of boundary face");
    skip_p = 0;
    free_case(&g);
  }
  free(X);
  free(T);
  free(rows);
  free(fs);
  free(fv);
}

/* The grid's candidates equal brute force (closed boxes) on random data. */
static void case_locate_grid(void) {
  uint64_t s = 99;
  const uint32_t np = 4000, nt = 3000, nq = 700;
  vf_mesh m;
  memset(&m, 0, sizeof m);
  m.npoints = np;
  m.xyz = malloc(3 * sizeof(double) * np);
  m.ntets = nt;
  m.tet = malloc(4 * sizeof(uint32_t) * nt);
  double *qb = malloc(6 * sizeof(double) * nq);
  REQUIRE(m.xyz && m.tet && qb);
  for (uint32_t i = 0; i < 3 * np; i++) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    m.xyz[i] = (double)(s >> 11) / 9007199254740992.0;
  }
  for (uint32_t t = 0; t < nt; t++)
    for (int k = 0; k < 4; k++) {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      m.tet[4 * t + (uint32_t)k] = (uint32_t)(s >> 33) % np;
    }
  for (uint32_t q = 0; q < nq; q++) {
    uint32_t v = (uint32_t)((q * 2654435761u) % np);
    double w = q % 3 ? 0 : 0.01 * (q % 7); /* points, and some small boxes */
    for (int k = 0; k < 3; k++) {
      qb[6 * q + (uint32_t)k] = m.xyz[3 * v + (uint32_t)k] - w;
      qb[6 * q + 3 + (uint32_t)k] = m.xyz[3 * v + (uint32_t)k] + w;
    }
  }
  vf_cand cd;
  REQUIRE(vf_locate_candidates(&m, nq, qb, 2, &cd) == 0);
  uint64_t mism = 0, total = 0;
  for (uint32_t q = 0; q < nq; q++) {
    uint32_t j = cd.off[q];
    for (uint32_t t = 0; t < nt; t++) {
      int hit = 1;
      for (int a = 0; a < 3; a++) {
        double lo = 1e300, hi = -1e300;
        for (int i = 0; i < 4; i++) {
          double x = m.xyz[3 * m.tet[4 * t + (uint32_t)i] + (uint32_t)a];
          lo = x < lo ? x : lo;
          hi = x > hi ? x : hi;
        }
        if (qb[6 * q + 3 + (uint32_t)a] < lo || qb[6 * q + (uint32_t)a] > hi) hit = 0;
      }
      if (!hit) continue;
      total++;
      if (j < cd.off[q + 1] && cd.tet[j] == t)
        j++;
      else
        mism++;
    }
    if (j != cd.off[q + 1]) mism++;
  }
  CHECKF(mism == 0, "grid candidates differ from brute force: %llu of %llu",
         (unsigned long long)mism, (unsigned long long)total);
  CHECK(total > nq);
  printf("  location grid: %llu candidate pairs, all equal to brute force\n", (unsigned long long)total);
  vf_cand_free(&cd);
  free(qb);
  vf_mesh_free(&m);
}

/* .face markers for the rows of g's mesh (one per row). */
static void set_markers(gcase *g, const int *mk) {
  g->mesh.face_marker = malloc(sizeof(int32_t) * (g->mesh.nfaces + 1));
  REQUIRE(g->mesh.face_marker);
  for (uint32_t i = 0; i < g->mesh.nfaces; i++) g->mesh.face_marker[i] = mk[i];
}

/* The fuzzer's nearly flat quad (its vertices 1e-16 off one plane), hull
 * mode: one flat tet, all four faces hull faces with the facet's vertices.
 * cdt3 lists all four and marks the two that tile the facet (1) and the two
 * others (0): certified, by the marker claim; with all markers 0 (no claim)
 * certified too, the two faces facing one way tiling the facet. Listing one
 * face of each pair (no two of them tile the quad) is caught by F. */
static void case_flat_hull(void) {
  static const double X[4][3] = {
      {-9.0091347237375698e-17, -1.1702932825679521e-16, 1.2203500813074579e-16},
      {0.99999999999999989, -1.1237416698020634e-16, 1.1569850443918129e-16},
      {1, 1, -7.2178471144490311e-17},
      {3.7553221363709475e-17, 1.0000000000000002, 1.9499617675582621e-17}};
  static const uint32_t fs[1] = {4}, fv[4] = {0, 1, 2, 3};
  static const uint32_t T[1][4] = {{0, 1, 2, 3}};
  static const uint32_t rows[4][3] = {{0, 1, 3}, {3, 1, 2}, {0, 3, 2}, {1, 0, 2}};
  static const uint32_t half[2][3] = {{0, 1, 3}, {0, 1, 2}};
  static const int mk_cdt3[4] = {1, 1, 0, 0}, mk_zero[4] = {0, 0, 0, 0};
  pdesc d = {4, X, 1, fs, fv, 0, NULL, 0, NULL};
  for (int k = 0; k < 3; k++) {
    const char *nm[3] = {"flat quad in hull mode, marked", "flat quad in hull mode, unmarked",
                         "flat quad, one face of each side"};
    gcase g = {nm[k], {0}, {0}, 1, 0};
    make_plc(&g, &d);
    make_mesh(&g, 1, T, k == 2 ? 2 : 4, k == 2 ? half : rows);
    if (k < 2) set_markers(&g, k ? mk_zero : mk_cdt3);
    expect(&g, k == 2 ? VF_CF : -1, "facet 0");
    CHECKF(k == 2 || strstr(finfo, "groups_tiled_by_part_of_their_hull_faces=1"), "F info: %s", finfo);
    free_case(&g);
  }
}

/* A warped quad abcd (c lifted) under an apex e, hull mode: tets abcd, abce,
 * acde; the facet's subfaces abc, acd are interior faces (must be used), the
 * hull faces abd, bcd below tile the quad as well (listed, marker 0: not
 * subfaces). Certified; dropping the subface acd is caught by F (no subset of
 * the hull faces completes abc to a tiling). */
static void case_hull_and_interior(void) {
  static const double X[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.01}, {0, 1, 0}, {0.5, 0.5, 2}};
  static const uint32_t fs[1] = {4}, fv[4] = {0, 1, 2, 3};
  static const uint32_t T[3][4] = {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 2, 3, 4}};
  uint32_t rows[10][3], nb = boundary_rows(T, 3, rows);
  REQUIRE(nb == 6);
  static const uint32_t sub[2][3] = {{0, 1, 2}, {0, 2, 3}};
  int mk[10];
  for (uint32_t i = 0; i < nb; i++) mk[i] = 0;
  pdesc d = {5, X, 1, fs, fv, 0, NULL, 0, NULL};
  for (int k = 0; k < 2; k++) {
    uint32_t all[10][3], n = 0;
    for (int q = 0; q < 2 - k; q++) {
      memcpy(all[n], sub[q], sizeof all[n]);
      mk[n++] = 1;
    }
    for (uint32_t i = 0; i < nb; i++) {
      memcpy(all[n], rows[i], sizeof all[n]);
      mk[n++] = 0;
    }
    gcase g = {k ? "hull faces cannot replace a subface" : "interior subfaces, hull faces below",
               {0}, {0}, 1, 0};
    make_plc(&g, &d);
    make_mesh(&g, 3, T, n, (const uint32_t(*)[3])all);
    set_markers(&g, mk);
    expect(&g, k ? VF_CF : -1, "facet 0");
    free_case(&g);
  }
}

/* Segment ab of facets F = abc (z = 0) and G = abd (y = 0), hull mode, split
 * by the mesher at p1 (on the line) and p2 (2^-56 off it, into F: a rounded
 * Steiner point). The mesh kept the edge p1 b beside p2: tets coned from d
 * over F's subfaces a p1 c, p1 p2 c, p2 b c and the thin p1 b p2; G is
 * a p1 d, p1 b d. The chain is a p1 b, p2 lies inside F's tiling; cdt3's kind
 * column calls it a segment point: certified (segment or facet point, both
 * within --tol). With p2 1e-3 off the line the same claim is caught by N. */
static void case_point_beside_subsegment(void) {
  for (int k = 0; k < 2; k++) {
    double X[6][3] = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 0, 1}, {0.25, 0, 0}, {0.5, 0x1p-56, 0}};
    if (k) X[5][1] = 1e-3;
    static const uint32_t fs[2] = {3, 3}, fv[6] = {0, 1, 2, 0, 1, 3};
    static const uint32_t T[4][4] = {{0, 4, 2, 3}, {4, 5, 2, 3}, {5, 1, 2, 3}, {4, 1, 5, 3}};
    static const uint32_t rows[8][3] = {{0, 4, 2}, {4, 5, 2}, {5, 1, 2}, {4, 1, 5},
                                        {0, 4, 3}, {4, 1, 3}, {0, 2, 3}, {1, 2, 3}};
    static const int mk[8] = {1, 1, 1, 1, 2, 2, 0, 0};
    pdesc d = {4, (const double(*)[3])X, 2, fs, fv, 0, NULL, 0, NULL};
    gcase g = {k ? "segment point 1e-3 off, beside an edge" : "segment point 1 ulp off, beside an edge",
               {0}, {0}, 1, 0};
    make_plc(&g, &d);
    /* the mesh has the two Steiner points after the PLC's four */
    vf_plc *pl = &g.plc;
    double *xyz = realloc(pl->xyz, sizeof X);
    REQUIRE(xyz);
    memcpy(xyz, X, sizeof X);
    pl->xyz = xyz;
    pl->npoints = 6;
    make_mesh(&g, 4, T, 8, rows);
    pl->npoints = 4;
    set_markers(&g, mk);
    vf_mesh *m = &g.mesh;
    m->nattr = 1;
    m->kinds_declared = 1;
    m->attr = calloc(6, sizeof(double));
    REQUIRE(m->attr);
    m->attr[4] = m->attr[5] = 1; /* both segment points, says the mesher */
    expect(&g, k ? VF_CN : -1, "kind column says 1");
    free_case(&g);
  }
}

/* A kite a b c d (diagonal ac long, bd short) as two facets F = abc and
 * G = acd with c lifted by 4e-4: their dihedral angle at ac is 0.076 degrees
 * from flat, far beyond --merge-tol. The mesh tiles the kite as merged, across
 * the Delaunay diagonal bd (tets to e above, f below): ac is no mesh edge.
 * S fails without --merge-angle and with 0.05, passes with 0.1 (TetGen's
 * default). And the criterion itself: the same facets folded (G = acd' with
 * d' just above b, same side as F) are no merge even within 10 degrees. */
static void case_merge_angle(void) {
  static const double X[6][3] = {{0, 0, 0}, {1, -0.3, 0}, {2, 0, 4e-4}, {1, 0.3, 0}, {1, 0, 2}, {1, 0, -2}};
  static const uint32_t fs[2] = {3, 3}, fv[6] = {0, 1, 2, 0, 2, 3};
  static const uint32_t T[4][4] = {{0, 1, 3, 4}, {1, 2, 3, 4}, {0, 1, 3, 5}, {1, 2, 3, 5}};
  static const uint32_t rows[2][3] = {{0, 1, 3}, {1, 2, 3}};
  static const double ang[3] = {0, 0.05, 0.1};
  pdesc d = {6, X, 2, fs, fv, 0, NULL, 0, NULL};
  for (int k = 0; k < 3; k++) {
    const char *nm[3] = {"facets 0.076 deg from flat, merged", "the same with --merge-angle 0.05",
                         "the same with --merge-angle 0.1"};
    gcase g = {nm[k], {0}, {0}, 1, ang[k]};
    make_plc(&g, &d);
    make_mesh(&g, 4, T, 2, rows);
    expect(&g, k < 2 ? VF_CS : -1, "is not a chain of mesh edges");
    free_case(&g);
  }
  /* the criterion on a flat pair and a folded pair (one flat tet each) */
  static const double Y[4][3] = {{0, 0, 0}, {1, -0.3, 0}, {2, 0, 4e-4}, {1, -0.3, 1e-3}};
  static const uint32_t T1[1][4] = {{0, 1, 2, 3}};
  for (int k = 0; k < 2; k++) {
    gcase g = {k ? "folded pair" : "flat pair", {0}, {0}, 1, 0};
    pdesc e = {4, k ? Y : X, 2, fs, fv, 0, NULL, 0, NULL};
    make_plc(&g, &e);
    make_mesh(&g, 1, T1, 0, NULL);
    vf_opts opt;
    memset(&opt, 0, sizeof opt);
    opt.tol_rel = 1e-12;
    opt.merge_tol = 1e-8;
    opt.hull = 1;
    opt.threads = 1;
    vf_state st;
    char err[256];
    REQUIRE(vf_mesh_morton(&g.mesh) == 0);
    REQUIRE(vf_run(&st, &opt, &g.plc, &g.mesh, err, sizeof err) == 0);
    vf_angle A;
    REQUIRE(vf_angle_init(&A, &st, 10) == 0);
    uint32_t s = vf_plc_find_seg(&g.plc, 0, 2);
    double dev;
    int ok = vf_angle_mergeable(&A, s, &dev);
    ncases++;
    nok += ok == !k;
    CHECKF(ok == !k, "%s: merge-angle criterion %d, deviation %g", g.name, ok, dev);
    printf("  %-34s merge within 10 deg: %s (%.3g deg from flat)\n", g.name, ok ? "yes" : "no", dev);
    vf_angle_free(&A);
    vf_free(&st);
    free_case(&g);
  }
}

/* A narrow fold, hull mode: F = triangle abc (z = 0) and G = quad a b d c
 * with d 1e-3 above F's interior (G bent over F, reflex at d: bc is outside
 * G's region), sharing segments ab and ca; one flat tet abcd. The subface abc
 * has all its vertices on F and G, its centroid in both regions, and no
 * neighbour to decide it: the centroid lies on F's plane, off G's, so it is
 * F's (certified; the first version reported it as ambiguous). Without that
 * subface F is not tiled: caught by F. */
static void case_fold(void) {
  static const double X[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.4, 0.4, 1e-3}};
  static const uint32_t fs[2] = {3, 4}, fv[7] = {0, 1, 2, 0, 1, 3, 2};
  static const uint32_t T[1][4] = {{0, 1, 2, 3}};
  static const uint32_t rows[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 3, 2}, {1, 3, 2}};
  static const int mk[4] = {1, 1, 1, 0};
  pdesc d = {4, X, 2, fs, fv, 0, NULL, 0, NULL};
  for (int k = 0; k < 2; k++) {
    gcase g = {k ? "narrow fold without its subface" : "narrow fold, subface on both facets", {0},
               {0}, 1, 0};
    make_plc(&g, &d);
    make_mesh(&g, 1, T, k ? 3 : 4, k ? rows + 1 : rows);
    set_markers(&g, k ? mk + 1 : mk);
    expect(&g, k ? VF_CF : -1, "facet 0");
    CHECKF(k || strstr(finfo, "attributed_by_nearest_plane=1"), "F info: %s", finfo);
    free_case(&g);
  }
}

/* The same facets, segment ab split at p1 (2^-56 off the line, outwards:
 * away from both facets) and p2 (on it). The hull's ridge a p1 b makes p1 b a
 * mesh edge beside p2 (thin tets p1 p2 b c, p1 p2 b d), while F and G are
 * tiled along a p1 p2 b by interior faces (the mesher's subsegments). The
 * walk's first chain, a p1 b (b as soon as it is a neighbour), fails F; the
 * walk through every point within --tol, a p1 p2 b, certifies it. With G
 * tiled by its hull faces a p1 d, p1 b d instead (along a p1 b, F along
 * a p1 p2 b: no chain suits both facets) it is caught. */
static void case_finest_walk(void) {
  for (int k = 0; k < 2; k++) {
    double X[6][3] = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 0, 1}, {0.25, -0x1p-56, -0x1p-56}, {0.75, 0, 0}};
    static const uint32_t fs[2] = {3, 3}, fv[6] = {0, 1, 2, 0, 1, 3};
    static const uint32_t T[5][4] = {{0, 4, 2, 3}, {4, 5, 2, 3}, {5, 1, 2, 3}, {4, 5, 1, 2}, {4, 5, 1, 3}};
    static const uint32_t rows[10][3] = {{0, 4, 2}, {4, 5, 2}, {5, 1, 2}, {0, 4, 3}, {4, 5, 3},
                                         {5, 1, 3}, {0, 2, 3}, {1, 2, 3}, {4, 1, 2}, {4, 1, 3}};
    static const uint32_t mixed[8][3] = {{0, 4, 2}, {4, 5, 2}, {5, 1, 2}, {0, 4, 3},
                                         {4, 1, 3}, {0, 2, 3}, {1, 2, 3}, {4, 1, 2}};
    /* both facets have marker 1 (make_plc); hull faces carry 0 */
    static const int mk[10] = {1, 1, 1, 1, 1, 1, 0, 0, 0, 0}, mkm[8] = {1, 1, 1, 1, 1, 0, 0, 0};
    pdesc d = {4, (const double(*)[3])X, 2, fs, fv, 0, NULL, 0, NULL};
    gcase g = {k ? "facets tiled along two chains" : "tiling along the finest chain", {0}, {0}, 1, 0};
    make_plc(&g, &d);
    vf_plc *pl = &g.plc;
    double *xyz = realloc(pl->xyz, sizeof X);
    REQUIRE(xyz);
    memcpy(xyz, X, sizeof X);
    pl->xyz = xyz;
    pl->npoints = 6;
    make_mesh(&g, 5, T, k ? 8 : 10, k ? mixed : rows);
    pl->npoints = 4;
    set_markers(&g, k ? mkm : mk);
    vf_mesh *m = &g.mesh;
    m->nattr = 1;
    m->kinds_declared = 1;
    m->attr = calloc(6, sizeof(double));
    REQUIRE(m->attr);
    m->attr[4] = m->attr[5] = 1;
    expect(&g, k ? VF_CF : -1, "is no subsegment");
    free_case(&g);
  }
}

/* Two segments at an angle of 1.6e-7 radians with a common endpoint (a step
 * whose corner vertices nearly coincide: corpora/tgt__step.off jittered by
 * 1e-7, cdt3's mesh of it): their Steiner points near the common endpoint
 * are within --tol (1e-12 of the diagonal, 3e-9) of both lines, 1e-10 from
 * each other. Ordering the walk's candidates by parameter alone took the other
 * segment's point (the first version: "lies on two segments"); the .edge
 * file's subsegments, tried first, give each segment its own: certified.
 * Without .edge the shared point goes to the nearer line in a second pass:
 * certified too. */
static void case_close_segments(void) {
  static const double X[16][3] = {{-25.198450698489115, -650.77574340538479, 1174.5121392120761}, {288.26232543436777, -1118.7115580747964, 839.1581665643904}, {-58.645175272531475, -735.69255161833894, 1270.1362959233265}, {329.05068678793668, -1179.599950083873, 795.52066510165241}, {300.31526347417383, -1285.5014321392853, 892.29546517207552}, {288.26209172543383, -1118.7110803375231, 839.15803306607324}, {601.21301101256745, -2771.3289231392523, -528.54154637836768}, {642.05028544968923, -2832.4755304944647, -572.3922362017471}, {607.12641564704552, -2917.816385395523, -449.92734003736535}, {601.21307134751203, -2771.3286809712472, -528.54172929839262}, {300.57542920081818, -1183.7341000918573, 785.34576332362326}, {300.57525090885258, -1183.7338631723817, 785.34543625153492}, {601.21296634416046, -2771.3286872561293, -528.54135116241139}, {300.57524819134301, -1183.7338708860332, 785.34544495027933}, {601.21296634413363, -2771.3286872560952, -528.54135116245857}, {601.21294156404349, -2771.3286880393262, -528.54135756546759}};
  static const uint32_t fv[48] = {2, 1, 0, 4, 3, 1, 1, 3, 5, 8, 4, 2, 8, 3, 4, 5, 3, 9, 8, 6, 7, 2, 4, 1, 8, 7, 3, 3, 7, 9, 7, 6, 9, 0, 1, 6, 5, 9, 6, 1, 5, 6, 6, 8, 2, 6, 2, 0};
  static const uint32_t T[27][4] = {{3, 12, 11, 14}, {8, 6, 2, 15}, {8, 4, 3, 12}, {4, 10, 3, 12}, {7, 3, 9, 12}, {8, 7, 6, 12}, {8, 3, 7, 12}, {6, 7, 9, 12}, {15, 4, 10, 2}, {10, 11, 3, 12}, {8, 12, 6, 15}, {6, 12, 9, 14}, {1, 3, 4, 10}, {1, 3, 10, 11}, {1, 5, 3, 11}, {15, 2, 10, 0}, {8, 4, 12, 15}, {1, 5, 11, 13}, {1, 10, 4, 2}, {1, 11, 10, 13}, {15, 12, 10, 4}, {8, 2, 4, 15}, {9, 12, 3, 14}, {9, 3, 11, 14}, {11, 10, 13, 14}, {11, 12, 10, 14}, {1, 10, 2, 0}};
  static const uint32_t F[28][3] = {{1, 0, 2}, {4, 3, 1}, {4, 1, 2}, {1, 3, 5}, {8, 4, 2}, {8, 3, 4}, {5, 3, 11}, {3, 9, 11}, {7, 8, 6}, {8, 7, 3}, {7, 9, 3}, {7, 6, 9}, {0, 10, 15}, {12, 6, 15}, {0, 1, 10}, {10, 12, 15}, {5, 11, 13}, {9, 6, 14}, {13, 11, 14}, {11, 9, 14}, {10, 1, 13}, {1, 5, 13}, {6, 12, 14}, {6, 8, 2}, {6, 2, 15}, {2, 0, 15}, {14, 12, 10}, {14, 10, 13}};
  static const uint32_t E[29][2] = {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {1, 5}, {2, 4}, {2, 6}, {2, 8}, {3, 4}, {3, 5}, {3, 7}, {3, 8}, {3, 9}, {4, 8}, {6, 7}, {6, 8}, {6, 9}, {7, 8}, {7, 9}, {1, 10}, {5, 11}, {11, 9}, {10, 12}, {12, 6}, {5, 13}, {13, 14}, {14, 6}, {0, 15}, {15, 6}};
  static const uint32_t fs[16] = {3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3};
  pdesc d = {10, X, 16, fs, fv, 0, NULL, 0, NULL};
  for (int k = 0; k < 2; k++) {
    gcase g = {k ? "the same without .edge" : "segments 1.6e-7 rad apart, .edge", {0}, {0}, 0, 0};
    make_plc(&g, &d);
    vf_plc *pl = &g.plc;
    double *xyz = realloc(pl->xyz, sizeof X);
    REQUIRE(xyz);
    memcpy(xyz, X, sizeof X);
    pl->xyz = xyz;
    pl->npoints = 16;
    make_mesh(&g, 27, T, 28, F);
    pl->npoints = 10;
    vf_mesh *m = &g.mesh;
    if (!k) {
      m->nedges = 29;
      m->has_edge_file = 1;
      m->edge = malloc(sizeof E);
      REQUIRE(m->edge);
      memcpy(m->edge, E, sizeof E);
    }
    m->nattr = 1;
    m->kinds_declared = 1;
    m->attr = calloc(16, sizeof(double));
    REQUIRE(m->attr);
    for (int i = 10; i < 16; i++) m->attr[i] = 1;
    expect(&g, -1, "");
    free_case(&g);
  }
}

/* With --many-parts only the large case (a separate, slow-labelled test). */
int main(int argc, char **argv) {
  if (argc > 1 && !strcmp(argv[1], "--many-parts")) {
    case_many_parts();
    CHECK(ncases == 3 && nok == 3);
    return test_done("test_vf_gaps --many-parts");
  }
  case_in_facet_segment();
  case_facet_point();
  case_fans();
  case_perturbation();
  case_regions();
  case_mergeable_chain();
  case_flat_hull();
  case_hull_and_interior();
  case_point_beside_subsegment();
  case_merge_angle();
  case_fold();
  case_finest_walk();
  case_close_segments();
  case_locate_grid();
  printf("gap cases: %d, as expected: %d\n", ncases, nok);
  CHECK(ncases == 33);
  return test_done("test_vf_gaps");
}
