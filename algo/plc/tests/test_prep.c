/* test_prep.c -- PLC preparation: duplicates, segment derivation, one test
 * per kind of invalid PLC (message and CDT3_EINPUT), and facet merging
 * (coplanar soup -> one facet, a fold above the tolerance kept, a randomly
 * rotated soup still merges, merging off, facets the exact audit keeps out
 * of merging: a folded sliver's edge inside a group, a fan wrapping past
 * itself; a thin sliver never merged; the dihedral-angle rule on a pair and
 * a fold, and the group bound on a strip bent a little at every edge). */
#include "delaunay/delaunay.h"
#include "cdt2d/cdt2d.h"
#include "plc/prep.h"
#include "test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TEST_PI 3.14159265358979323846

static cdt3_ctx *ctx;

static uint32_t pt(cdt3_plc *plc, double x, double y, double z) {
  double p[3] = {x, y, z};
  uint32_t id;
  REQUIRE(plc_add_point_line(plc, p, 0, 100 + plc->npoints, &id) == CDT3_OK);
  return id;
}

static void poly(cdt3_plc *plc, int marker, int n, const uint32_t *v) {
  uint32_t sz = (uint32_t)n;
  REQUIRE(plc_add_facet_line(plc, 1, &sz, v, 0, NULL, marker, 200 + plc->nfacets, NULL) == CDT3_OK);
}

static void quad(cdt3_plc *plc, int marker, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  uint32_t v[4] = {a, b, c, d};
  poly(plc, marker, 4, v);
}

static void tri(cdt3_plc *plc, int marker, uint32_t a, uint32_t b, uint32_t c) {
  uint32_t v[3] = {a, b, c};
  poly(plc, marker, 3, v);
}

static cdt3_plc *new_plc(void) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  REQUIRE(plc_set_name(plc, "t.poly") == CDT3_OK);
  plc->firstnumber = 0;
  return plc;
}

/* A unit cube: points 0..7 (bit i of the id = coordinate i), six quads. */
static cdt3_plc *cube(void) {
  cdt3_plc *plc = new_plc();
  for (int i = 0; i < 8; i++) pt(plc, i & 1, (i >> 1) & 1, (i >> 2) & 1);
  quad(plc, 1, 0, 2, 3, 1);
  quad(plc, 1, 4, 5, 7, 6);
  quad(plc, 1, 0, 1, 5, 4);
  quad(plc, 1, 2, 6, 7, 3);
  quad(plc, 1, 0, 4, 6, 2);
  quad(plc, 1, 1, 3, 7, 5);
  return plc;
}

/* Runs the whole preparation: build, segment checks, facet CDTs + checks. */
static cdt3_status prepare(const cdt3_plc *plc, const cdt3_options *opt, plc_prep **out) {
  plc_prep *pp;
  cdt3_status st = plc_prep_build(ctx, plc, opt, &pp);
  if (st) return st;
  st = plc_check_segments(pp);
  fct_set *fs = NULL;
  if (!st) st = fct_set_build(pp, 1, &fs);
  fct_set_free(fs);
  if (st || !out)
    plc_prep_free(pp);
  else
    *out = pp;
  return st;
}

static void expect_invalid(cdt3_plc *plc, const char *needle, const char *needle2) {
  cdt3_status st = prepare(plc, NULL, NULL);
  CHECKF(st == CDT3_EINPUT, "status %d: %s", st, cdt3_ctx_error(ctx));
  CHECKF(strstr(cdt3_ctx_error(ctx), needle) != NULL, "'%s' not in '%s'", needle, cdt3_ctx_error(ctx));
  if (needle2)
    CHECKF(strstr(cdt3_ctx_error(ctx), needle2) != NULL, "'%s' not in '%s'", needle2, cdt3_ctx_error(ctx));
  cdt3_plc_free(plc);
}

/* A soup: the cube's faces as 2 triangles each, rotated by the unit
 * quaternion (w, x, y, z) and scaled. */
static cdt3_plc *cube_soup(const double q[4], double scale, double fold) {
  cdt3_plc *plc = new_plc();
  double w = q[0], x = q[1], y = q[2], z = q[3];
  double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                    {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                    {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  for (int i = 0; i < 9; i++) {
    /* 8 corners plus a point above the centre of the top face (fold > 0
     * lifts it: the top face's 4 triangles then meet at a dihedral fold). */
    double p[3] = {i & 1, (i >> 1) & 1, (i >> 2) & 1};
    if (i == 8) p[0] = 0.5, p[1] = 0.5, p[2] = 1 + fold;
    double r[3];
    for (int d = 0; d < 3; d++) r[d] = scale * (R[d][0] * p[0] + R[d][1] * p[1] + R[d][2] * p[2]);
    pt(plc, r[0], r[1], r[2]);
  }
  tri(plc, 1, 0, 2, 3), tri(plc, 1, 0, 3, 1);
  tri(plc, 1, 4, 5, 8), tri(plc, 1, 5, 7, 8), tri(plc, 1, 7, 6, 8), tri(plc, 1, 6, 4, 8);
  tri(plc, 1, 0, 1, 5), tri(plc, 1, 0, 5, 4);
  tri(plc, 1, 2, 6, 7), tri(plc, 1, 2, 7, 3);
  tri(plc, 1, 0, 4, 6), tri(plc, 1, 0, 6, 2);
  tri(plc, 1, 1, 3, 7), tri(plc, 1, 1, 7, 5);
  return plc;
}

/* plc_tiebreak_rank on a cube soup without merging: each face is two
 * triangles whose diagonal contains the face's largest id, so the id order
 * loses all six (cocircular) quads. Every corner but 0 and 7 is a diagonal
 * end on one face, so at most five can win (the top-ranked corner loses its
 * face); the greedy order must win five, and those diagonals must then be
 * edges of the Delaunay tetrahedralization built with the ranks. */
static void test_tiebreak_rank(void) {
  cdt3_plc *plc = new_plc();
  for (int i = 0; i < 8; i++) pt(plc, i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const uint32_t face[6][4] = {/* diagonal ends, apexes */
                               {0, 3, 1, 2}, {4, 7, 5, 6}, {0, 5, 1, 4},
                               {2, 7, 3, 6}, {0, 6, 2, 4}, {1, 7, 3, 5}};
  for (int f = 0; f < 6; f++) {
    tri(plc, 1, face[f][0], face[f][1], face[f][2]);
    tri(plc, 1, face[f][1], face[f][0], face[f][3]);
  }
  cdt3_options opt;
  cdt3_options_default(&opt);
  opt.merge = 0;
  plc_prep *pp;
  REQUIRE(prepare(plc, &opt, &pp) == CDT3_OK);
  uint32_t *rank = NULL, nq = 0;
  REQUIRE(plc_tiebreak_rank(pp, &rank, &nq) == CDT3_OK);
  CHECK(nq == 6 && rank);
  int won = 0;
  for (int f = 0; f < 6 && rank; f++) {
    uint32_t rd = rank[face[f][0]] > rank[face[f][1]] ? rank[face[f][0]] : rank[face[f][1]];
    uint32_t ra = rank[face[f][2]] > rank[face[f][3]] ? rank[face[f][2]] : rank[face[f][3]];
    won += ra > rd;
  }
  CHECKF(won == 5, "%d of 6 quads won", won);
  CHECK(core_event_get(ctx, "plc.cocircular_quads_won") == 5);
  for (int with = 0; with < 2; with++) {
    dt_tess T;
    REQUIRE(dt_init(&T, ctx, plc->xyz, plc->npoints, 1) == CDT3_OK);
    if (with && rank) CHECK(dt_set_rank(&T, rank) == CDT3_OK);
    REQUIRE(dt_build(&T, NULL) == CDT3_OK && dt_vmap_build(&T) == CDT3_OK);
    int edges = 0;
    for (int f = 0; f < 6; f++) {
      uint32_t t;
      int ia, ib;
      edges += dt_find_edge(&T, face[f][0], face[f][1], &t, &ia, &ib);
    }
    CHECKF(edges == (with ? 5 : 0), "%s ranks: %d diagonals are edges", with ? "with" : "without",
           edges);
    dt_free(&T);
  }
  core_free(ctx, rank);
  plc_prep_free(pp);
  cdt3_plc_free(plc);
}

/* plc_grid_pairs against all pairs: random boxes (flat ones, points, boxes
 * sharing coordinates so that they touch on cell boundaries), each pair whose
 * boxes overlap handed over exactly once, in its lowest common cell, in
 * increasing cell order, and with self only a > b. */
typedef struct pair_log {
  const plc_grid *g;
  uint32_t nb;
  uint8_t *seen; /* na * nb */
  uint32_t last_c, twice, bad_cell;
  int self, order;
} pair_log;

static int log_pair(void *arg, uint32_t a, uint32_t b, uint32_t c) {
  pair_log *L = arg;
  if (L->seen[(size_t)a * L->nb + b]++) L->twice++;
  if (c < L->last_c) L->order = 0;
  if (L->self && a <= b) L->order = 0;
  L->last_c = c;
  return 0;
}

static int box_meet(const double *a, const double *b) {
  for (int d = 0; d < 3; d++)
    if (a[3 + d] < b[d] || b[3 + d] < a[d]) return 0;
  return 1;
}

static void test_grid_pairs(void) {
  uint64_t rng = 12345;
#define RND() ((rng = rng * 6364136223846793005ull + 1442695040888963407ull) >> 11) * (1.0 / 9007199254740992.0)
  for (int round = 0; round < 20; round++) {
    uint32_t na = 50 + 17 * (uint32_t)round, nb = 40 + 13 * (uint32_t)round;
    double *ab = malloc(6 * sizeof(double) * na), *bb = malloc(6 * sizeof(double) * nb);
    double *pts = malloc(3 * sizeof(double) * nb);
    REQUIRE(ab && bb && pts);
    for (uint32_t i = 0; i < na + nb; i++) {
      double *x = i < na ? ab + 6 * (size_t)i : bb + 6 * (size_t)(i - na);
      for (int d = 0; d < 3; d++) {
        /* coordinates on a coarse lattice: equal ends, touching boxes */
        double lo = floor(RND() * 16) / 4, len = RND() < 0.2 ? 0 : floor(RND() * 4) / 4;
        if (round % 3 == 1) lo *= 1e-7, len *= 1e-7; /* tiny and not float-representable */
        x[d] = lo + 1.0 / 3.0 * (round % 2), x[3 + d] = x[d] + len;
      }
    }
    for (uint32_t i = 0; i < nb; i++) memcpy(pts + 3 * (size_t)i, bb + 6 * (size_t)i, 3 * sizeof(double));
    plc_grid g;
    REQUIRE(plc_grid_build(ctx, ab, na, 8.0, &g) == CDT3_OK);
    for (int kind = 0; kind < 3; kind++) { /* boxes, points, self */
      uint32_t n = kind == 2 ? na : nb;
      const double *B = kind == 0 ? bb : kind == 1 ? pts : ab;
      pair_log L = {&g, n, calloc((size_t)na * n, 1), 0, 0, 0, kind == 2, 1};
      REQUIRE(L.seen);
      REQUIRE(plc_grid_pairs(&g, ab, B, n, kind == 1, kind == 2, log_pair, &L) == CDT3_OK);
      uint32_t missed = 0;
      for (uint32_t a = 0; a < na; a++)
        for (uint32_t b = 0; b < n; b++) {
          double q[6];
          const double *bx = B + (kind == 1 ? 3 : 6) * (size_t)b;
          if (kind == 1)
            q[0] = q[3] = bx[0], q[1] = q[4] = bx[1], q[2] = q[5] = bx[2], bx = q;
          if (box_meet(ab + 6 * (size_t)a, bx) && (kind != 2 || a > b) && !L.seen[(size_t)a * n + b])
            missed++;
        }
      CHECKF(missed == 0 && L.twice == 0 && L.order, "round %d kind %d: %u missed, %u twice, order %d",
             round, kind, missed, L.twice, L.order);
      free(L.seen);
    }
    plc_grid_free(&g);
    free(ab), free(bb), free(pts);
  }
#undef RND
}

int main(void) {
  ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  plc_prep *pp;

  /* Cube: 12 segments, each on 2 facets; coplanar neighbours? none. */
  {
    cdt3_plc *plc = cube();
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nsegs == 12 && pp->nfacets == 6 && pp->segs_removed == 0 && pp->ndup == 0);
    for (uint32_t s = 0; s < pp->nsegs; s++) {
      CHECK(pp->seg_fct_start[s + 1] - pp->seg_fct_start[s] == 2);
      CHECK(pp->seg[2 * s] < pp->seg[2 * s + 1]);
      CHECK(plc_prep_find_segment(pp, pp->seg[2 * s + 1], pp->seg[2 * s]) == s);
    }
    CHECK(plc_prep_find_segment(pp, 0, 7) == PLC_NONE);
    for (uint32_t f = 0; f < 6; f++) CHECK(pp->fct_seg_start[f + 1] - pp->fct_seg_start[f] == 4);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  /* Duplicates: point 8 equals point 7 (-0 == +0 too); a facet may use either. */
  {
    cdt3_plc *plc = cube();
    pt(plc, 1, 1, 1);
    pt(plc, -0.0, 0, 0); /* equals point 0 */
    uint32_t v[3] = {8, 3, 2};
    (void)v;
    plc->vert[plc->poly_vert[3] + 2] = 8; /* facet 3 uses 8 in place of 7 */
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->ndup == 2 && pp->rep[8] == 7 && pp->rep[9] == 0 && pp->nunique == 8);
    CHECK(core_event_get(ctx, "plc.points_duplicate") == 2);
    CHECK(pp->nsegs == 12);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }

  /* ---- one invalid PLC per kind */
  /* What collapses with coincident points is dropped, the rest is checked. */
  { /* a quad using two coinciding points: a triangle on the cube's face */
    cdt3_plc *plc = cube();
    pt(plc, 1, 1, 1);
    uint32_t v[4] = {7, 3, 2, 8};
    poly(plc, 2, 4, v);
    expect_invalid(plc, "t.poly:206: facets 6 and ", "intersect");
  }
  { /* a quad repeating a vertex: two edges back and forth, no area: dropped */
    cdt3_plc *plc = cube();
    uint32_t v[4] = {0, 1, 3, 1};
    poly(plc, 2, 4, v);
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 6 && pp->nfacets_dropped == 1 && pp->in_fct[6] == PLC_NONE);
    CHECK(core_event_get(ctx, "plc.facets_collapsed") == 1 && pp->own_plc != NULL);
    CHECK(pp->plc->facet_poly[7] == pp->plc->facet_poly[6]); /* no polygon left */
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* a triangle through a duplicate point: dropped, the duplicate never used */
    cdt3_plc *plc = cube();
    pt(plc, 1, 1, 1);
    tri(plc, 2, 0, 7, 8);
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 6 && pp->nsegs == 12 && pp->rep[8] == 7);
    for (uint32_t i = 0; i < 2 * pp->nsegs; i++) CHECK(pp->seg[i] != 8);
    for (uint32_t i = 0; i < pp->nverts; i++) CHECK(pp->vert[i] != 8);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* zero area */
    cdt3_plc *plc = cube();
    pt(plc, 2, 2, 2);
    tri(plc, 2, 0, 7, 8);
    expect_invalid(plc, "t.poly:206: facet 6 has zero area", NULL);
  }
  { /* an explicit segment between coinciding points: dropped */
    cdt3_plc *plc = cube();
    pt(plc, 0, 1, 1);
    REQUIRE(plc_add_segment_line(plc, 6, 8, 0, 77) == CDT3_OK);
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nsegs == 12 && core_event_get(ctx, "plc.segments_collapsed") == 1);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* a point exactly inside a segment splits it: a corner of both quads on
       edge 0-1, segments 0-8 and 8-1 instead of 0-1 */
    cdt3_plc *plc = cube();
    pt(plc, 0.5, 0, 0); /* on edge 0-1 */
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(core_event_get(ctx, "plc.segments_split") == 1);
    CHECK(pp->nsegs == 13 && plc_prep_find_segment(pp, 0, 1) == PLC_NONE);
    CHECK(plc_prep_find_segment(pp, 0, 8) != PLC_NONE && plc_prep_find_segment(pp, 8, 1) != PLC_NONE);
    uint32_t five = 0;
    for (uint32_t q = 0; q < pp->npolys; q++) five += plc_prep_poly_nverts(pp, q) == 5;
    CHECK(five == 2);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* an explicit segment through two points: three pieces, in order */
    cdt3_plc *plc = cube();
    uint32_t a = pt(plc, 0.5, 0.5, 0.25), b = pt(plc, 0.5, 0.5, 0.75);
    uint32_t c = pt(plc, 0.5, 0.5, 0.5), d = pt(plc, 0.5, 0.5, 0.625);
    REQUIRE(plc_add_segment_line(plc, a, b, 0, 70) == CDT3_OK);
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(core_event_get(ctx, "plc.segments_split") == 1);
    CHECK(plc_prep_find_segment(pp, a, b) == PLC_NONE && plc_prep_find_segment(pp, a, c) != PLC_NONE &&
          plc_prep_find_segment(pp, c, d) != PLC_NONE && plc_prep_find_segment(pp, d, b) != PLC_NONE);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* a point near a segment (off it by one unit in the last place) is no vertex of it */
    cdt3_plc *plc = cube();
    uint32_t a = pt(plc, 0.5, 0.5, 0.25), b = pt(plc, 0.5, 0.5, 0.75);
    pt(plc, 0.5, nextafter(0.5, 1), 0.5);
    REQUIRE(plc_add_segment_line(plc, a, b, 0, 70) == CDT3_OK);
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(core_event_get(ctx, "plc.segments_split") == 0 && plc_prep_find_segment(pp, a, b) != PLC_NONE);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* two segments crossing */
    cdt3_plc *plc = cube();
    uint32_t a = pt(plc, 0.5, -1, 0.5), b = pt(plc, 0.5, 2, 0.5), c = pt(plc, -1, 0.5, 0.5),
             d = pt(plc, 2, 0.5, 0.5);
    REQUIRE(plc_add_segment_line(plc, a, b, 0, 50) == CDT3_OK);
    REQUIRE(plc_add_segment_line(plc, c, d, 0, 51) == CDT3_OK);
    /* they also cross the cube's faces, but segment crossings come first */
    expect_invalid(plc, "segments 8-9 and 10-11 cross", "t.poly:50");
  }
  { /* a segment crossing a facet */
    cdt3_plc *plc = cube();
    uint32_t a = pt(plc, 0.5, 0.5, 0.5), b = pt(plc, 0.5, 0.5, 1.5);
    REQUIRE(plc_add_segment_line(plc, a, b, 0, 60) == CDT3_OK);
    expect_invalid(plc, "t.poly:60: segment 8-9 crosses facet 1 (line 201)", NULL);
  }
  { /* a segment lying in a facet it does not belong to */
    cdt3_plc *plc = cube();
    REQUIRE(plc_add_segment_line(plc, 0, 3, 0, 61) == CDT3_OK); /* a diagonal of facet 0 */
    expect_invalid(plc, "t.poly:61: segment 0-3 crosses facet 0", NULL);
  }
  for (int diag = 0; diag < 2; diag++) { /* a facet's boundary segment lying inside another facet:
                                            along either diagonal of facet 0, so that one of them is
                                            an edge of facet 0's triangulation */
    cdt3_plc *plc = cube();
    uint32_t a = pt(plc, 0.5, 0.5, -1);
    if (diag)
      tri(plc, 2, 1, 2, a);
    else
      tri(plc, 2, 0, 3, a);
    expect_invalid(plc, diag ? "t.poly:206: facets 6 and 0 intersect (segment 1-2 of facet 6 crosses facet 0"
                             : "t.poly:206: facets 6 and 0 intersect (segment 0-3 of facet 6 crosses facet 0",
                   NULL);
  }
  { /* a vertex on a facet it is not a vertex of */
    cdt3_plc *plc = cube();
    pt(plc, 0.25, 0.5, 1);
    expect_invalid(plc, "t.poly:108: point 8 lies on facet 1", NULL);
  }
  { /* two facets intersecting (a triangle piercing the cube's top) */
    cdt3_plc *plc = cube();
    uint32_t a = pt(plc, 0.2, 0.5, 0.5), b = pt(plc, 0.8, 0.5, 0.5), c = pt(plc, 0.5, 0.5, 1.5);
    tri(plc, 2, a, b, c);
    expect_invalid(plc, "t.poly:206: facets 6 and 1 intersect (segment 8-10 of facet 6 crosses facet 1, line 201)", NULL);
  }
  { /* two coplanar facets overlapping, sharing an edge: the third vertex
       lies on the other facet */
    cdt3_plc *plc = cube();
    uint32_t a = pt(plc, 0.5, 0.5, 0);
    tri(plc, 2, 0, 1, a);
    expect_invalid(plc, "t.poly:108: point 8 lies on facet 0 (line 200)", NULL);
  }

  { /* a soup with one triangle doubled: not merged away, reported */
    static const double ident0[4] = {1, 0, 0, 0};
    cdt3_plc *plc = cube_soup(ident0, 1, 0);
    tri(plc, 1, 0, 2, 3);
    expect_invalid(plc, "facets 0 and 14 intersect", NULL);
  }
  { /* a soup with a coplanar triangle folded back over its neighbour */
    static const double ident0[4] = {1, 0, 0, 0};
    cdt3_plc *plc = cube_soup(ident0, 1, 0);
    uint32_t a = pt(plc, 0.5, 0.75, 0);
    tri(plc, 1, 0, 3, a); /* on the same side of 0-3 as triangle 0 2 3 */
    expect_invalid(plc, "lies on facet 0", NULL);
  }

  /* ---- merging */
  static const double ident[4] = {1, 0, 0, 0};
  { /* a coplanar soup of the cube: 14 triangles -> 6 facets, 12 segments */
    cdt3_plc *plc = cube_soup(ident, 1, 0);
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets_in == 14 && pp->nfacets == 6 && pp->nsegs == 12);
    CHECK(pp->segs_removed == 1 + 4 + 1 + 1 + 1 + 1 && pp->facets_grouped == 14);
    CHECK(core_event_get(ctx, "plc.segments_removed") == 9);
    /* The top facet: one loop of 4 vertices plus its centre point inside. */
    uint32_t top = pp->in_fct[2];
    CHECK(plc_prep_facet_npolys(pp, top) == 2);
    uint32_t p0 = pp->fct_poly[top];
    CHECK(plc_prep_poly_nverts(pp, p0) == 4 && plc_prep_poly_nverts(pp, p0 + 1) == 1);
    CHECK(plc_prep_poly_verts(pp, p0 + 1)[0] == 8);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* merge off: every triangle stays a facet */
    cdt3_plc *plc = cube_soup(ident, 1, 0);
    cdt3_options opt;
    cdt3_options_default(&opt);
    opt.merge = 0;
    REQUIRE(prepare(plc, &opt, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 14 && pp->segs_removed == 0 && pp->nsegs == 21);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* a fold, coplanarity rule alone: the top centre lifted by 1e-6 (> tol
       1e-8): top stays 4 facets; lifted by 1e-10 (< tol): merged */
    cdt3_options opt;
    cdt3_options_default(&opt);
    opt.merge_angle = 0;
    cdt3_plc *plc = cube_soup(ident, 1, 1e-6);
    REQUIRE(prepare(plc, &opt, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 5 + 4 && pp->segs_removed == 5);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
    plc = cube_soup(ident, 1, 1e-10);
    REQUIRE(prepare(plc, &opt, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 6 && pp->merge_max_dev > 0 && pp->merge_max_dev < 1e-8);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
    /* with a larger tolerance the 1e-6 fold merges too */
    opt.merge_tol = 1e-5;
    plc = cube_soup(ident, 1, 1e-6);
    REQUIRE(prepare(plc, &opt, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 6);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
    /* by default the dihedral rule merges it (1.1e-4 degrees from flat),
       with its 4 segments counted as the angle rule's */
    plc = cube_soup(ident, 1, 1e-6);
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 6 && pp->segs_removed_angle == 4);
    CHECKF(pp->merge_max_angle > 1e-4 && pp->merge_max_angle < 3e-4, "%g", pp->merge_max_angle);
    CHECK(core_event_get(ctx, "plc.segments_removed_angle") == 4);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
    /* lifted by 0.01 (1.1 degrees): kept by default, merged within 2 degrees */
    plc = cube_soup(ident, 1, 1e-2);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 5 + 4);
    plc_prep_free(pp);
    cdt3_options_default(&opt);
    opt.merge_angle = 2;
    REQUIRE(prepare(plc, &opt, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 6);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* the angle rule on one pair: triangles 0 1 2 and 1 0 3 hinged at 0-1,
       3 lifted to make the dihedral angle 0.05, 0.2 degrees from flat, and
       folded back (3 on 0 1 2's side: never merged, whatever the angle) */
    const double dev[3] = {0.05, 0.2, 0.05};
    for (int k = 0; k < 3; k++) {
      cdt3_plc *plc = new_plc();
      double a = dev[k] * TEST_PI / 180;
      pt(plc, 0, 0, 0);
      pt(plc, 1, 0, 0);
      pt(plc, 0.5, 1, 0);
      pt(plc, 0.5, k == 2 ? 0.5 : -1, (k == 2 ? 0.5 : 1) * tan(a));
      tri(plc, 1, 0, 1, 2);
      tri(plc, 1, 1, 0, 3);
      cdt3_status st = prepare(plc, NULL, &pp);
      if (k == 2) { /* a folded pair overlaps: an invalid PLC or two facets */
        CHECK(st != CDT3_OK || pp->nfacets == 2);
      } else {
        REQUIRE(st == CDT3_OK);
        CHECKF(pp->nfacets == (k == 0 ? 1u : 2u), "%.2f degrees: %u facets", dev[k], pp->nfacets);
        if (k == 0) CHECK(fabs(pp->merge_max_angle - 0.05) < 1e-9);
      }
      if (st == CDT3_OK) plc_prep_free(pp);
      cdt3_plc_free(plc);
    }
  }
  { /* the group bound: a strip of 100 quads (2 triangles each) along an arc,
       each quad turned 0.09 degrees from the last (every pair within the
       default 0.1 of flat, 9 degrees in all): the groups stop where they
       would leave sin(0.1 deg) x their size of one plane, so the strip ends
       as many facets, each nearly planar */
    cdt3_plc *plc = new_plc();
    const int n = 100;
    double th = 0.09 * TEST_PI / 180, R = 0.1 / th;
    for (int i = 0; i <= n; i++)
      for (int j = 0; j < 2; j++) pt(plc, R * sin(i * th), j, R * (1 - cos(i * th)));
    for (int i = 0; i < n; i++) {
      uint32_t a = (uint32_t)(2 * i), b = a + 2, c = a + 3, d = a + 1;
      tri(plc, 1, a, b, c);
      tri(plc, 1, a, c, d);
    }
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECKF(pp->nfacets >= 8 && pp->merge_refused > 0, "%u facets, %u refused", pp->nfacets, pp->merge_refused);
    CHECK(core_event_get(ctx, "plc.merge_group_refused") == pp->merge_refused);
    /* every merged facet within sin(0.1 deg) x its box diagonal of the plane
       through its vertices' mean with its Newell normal (the bound's plane up
       to the weighting: 1.5 x slack); merged by pairs alone the strip would
       be one facet 0.2 off its plane */
    double D = sin(0.1 * TEST_PI / 180);
    for (uint32_t f = 0; f < pp->nfacets; f++) {
      double c[3] = {0, 0, 0}, nrm[3] = {0, 0, 0}, lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
      uint32_t cnt = 0;
      for (uint32_t p = pp->fct_poly[f]; p < pp->fct_poly[f + 1]; p++) {
        uint32_t m = plc_prep_poly_nverts(pp, p);
        const uint32_t *v = plc_prep_poly_verts(pp, p);
        for (uint32_t k = 0; k < m; k++) {
          const double *x = plc->xyz + 3 * (size_t)v[k], *y = plc->xyz + 3 * (size_t)v[(k + 1) % m];
          nrm[0] += (x[1] - y[1]) * (x[2] + y[2]);
          nrm[1] += (x[2] - y[2]) * (x[0] + y[0]);
          nrm[2] += (x[0] - y[0]) * (x[1] + y[1]);
          for (int d = 0; d < 3; d++) {
            c[d] += x[d];
            if (x[d] < lo[d]) lo[d] = x[d];
            if (x[d] > hi[d]) hi[d] = x[d];
          }
          cnt++;
        }
      }
      double ln = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]), dev = 0;
      double L = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                      (hi[2] - lo[2]) * (hi[2] - lo[2]));
      for (int d = 0; d < 3; d++) c[d] /= cnt;
      for (uint32_t p = pp->fct_poly[f]; p < pp->fct_poly[f + 1]; p++)
        for (uint32_t k = 0; k < plc_prep_poly_nverts(pp, p); k++) {
          const double *x = plc->xyz + 3 * (size_t)plc_prep_poly_verts(pp, p)[k];
          double e = fabs((x[0] - c[0]) * nrm[0] + (x[1] - c[1]) * nrm[1] + (x[2] - c[2]) * nrm[2]) / ln;
          if (e > dev) dev = e;
        }
      CHECKF(dev <= 1.5 * D * L, "facet %u: %g off its plane, bound %g", f, dev, D * L);
    }
    plc_prep_free(pp);
    /* without the angle rule nothing merges across the bends */
    cdt3_options opt;
    cdt3_options_default(&opt);
    opt.merge_angle = 0;
    REQUIRE(prepare(plc, &opt, &pp) == CDT3_OK);
    CHECK(pp->nfacets == (uint32_t)n);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* randomly rotated and scaled soups still merge to 6 facets (their
       vertices are then not exactly coplanar) */
    core_rng r;
    core_rng_seed(&r, 3);
    for (int k = 0; k < 20; k++) {
      double q[4], n = 0;
      for (int i = 0; i < 4; i++) q[i] = core_rng_unit(&r) - 0.5, n += q[i] * q[i];
      for (int i = 0; i < 4; i++) q[i] /= sqrt(n);
      cdt3_plc *plc = cube_soup(q, pow(10, 6 * core_rng_unit(&r) - 3), 0);
      cdt3_status st = prepare(plc, NULL, &pp);
      CHECKF(st == CDT3_OK, "%s", cdt3_ctx_error(ctx));
      if (!st) {
        CHECKF(pp->nfacets == 6 && pp->nsegs == 12, "rotation %d: %u facets", k, pp->nfacets);
        plc_prep_free(pp);
      }
      cdt3_plc_free(plc);
    }
  }
  { /* different markers are never merged */
    cdt3_plc *plc = cube_soup(ident, 1, 0);
    plc->facet_marker[1] = 5;
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 7);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* an explicit segment on a coplanar shared edge is kept (and so the two
       bottom triangles, which share only it, stay two facets) */
    cdt3_plc *plc = cube_soup(ident, 1, 0);
    REQUIRE(plc_add_segment_line(plc, 0, 3, 0, 9) == CDT3_OK);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 7 && pp->nsegs == 13);
    uint32_t s = plc_prep_find_segment(pp, 0, 3);
    CHECK(s != PLC_NONE && (pp->seg_flags[s] & PLC_SEG_EXPLICIT));
    CHECK(pp->seg_fct_start[s + 1] - pp->seg_fct_start[s] == 2);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* issue 7 (bad-stl-pcbvicebar jittered): a sliver 1 2 3 folded onto two
       nearly coplanar triangles 0 1 3 and 0 3 2 (3 lies 1e-2 beyond line 1-2,
       1e-13 above the plane): the PLC is valid (the planes meet only along
       the shared edges), but merged, the two triangles would have the
       sliver's edge 1-2 running through them in their projection. They stay
       apart; without the 1e-13 lift the PLC is invalid and rejected. */
    for (int lift = 0; lift < 2; lift++) {
      cdt3_plc *plc = new_plc();
      pt(plc, 0, 10, 0);
      pt(plc, -1, 0, 0);
      pt(plc, 1, 0, 0);
      pt(plc, 0, -0.01, lift ? 1e-13 : 0);
      tri(plc, 1, 0, 1, 3);
      tri(plc, 1, 0, 3, 2);
      tri(plc, 1, 1, 2, 3);
      core_events_clear(ctx);
      cdt3_status st = prepare(plc, NULL, lift ? &pp : NULL);
      if (!lift) {
        CHECKF(st == CDT3_EINPUT, "status %d", st);
      } else {
        REQUIRE(st == CDT3_OK);
        CHECK(pp->nfacets == 3 && pp->merge_unsafe == 2 && pp->segs_removed == 0);
        CHECK(plc_prep_find_segment(pp, 0, 3) != PLC_NONE);
        CHECK(core_event_get(ctx, "plc.merge_unsafe_facets") == 2);
        plc_prep_free(pp);
        /* merging off: nothing to audit */
        cdt3_options opt;
        cdt3_options_default(&opt);
        opt.merge = 0;
        REQUIRE(prepare(plc, &opt, &pp) == CDT3_OK);
        CHECK(pp->nfacets == 3 && pp->merge_unsafe == 0);
        plc_prep_free(pp);
      }
      cdt3_plc_free(plc);
    }
  }
  { /* a fan 0 1 2, 0 2 3, 0 3 4 whose last triangle wraps past the first
       (4 inside 0 1 2 in projection, 1e-12 above it: valid in 3D); each
       neighbour pair meets from opposite sides, so only the exact overlap
       test of the audit keeps 0 1 2 and 0 3 4 apart */
    cdt3_plc *plc = new_plc();
    pt(plc, 0, 0, 0);
    pt(plc, 1, 0, 0);
    pt(plc, 0, 1, 0);
    pt(plc, -1, -0.1, 0);
    pt(plc, 0.5, 0.02, 1e-12);
    tri(plc, 1, 0, 1, 2);
    tri(plc, 1, 0, 2, 3);
    tri(plc, 1, 0, 3, 4);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->merge_unsafe == 2 && pp->nfacets == 3);
    CHECK(pp->in_fct[0] != pp->in_fct[2]);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* a group with a member that is no triangle (the square 0 1 2 3 and the
       triangle 1 4 2, coplanar) is checked by its own triangulation, which
       stands for no input facet: a hit on it (point 5 of facet 2 inside the
       square) makes the group unsafe (PLC_MERGE_UNSAFE, its two facets
       marked), and the next round, the two apart, names the square itself */
    cdt3_plc *plc = new_plc();
    pt(plc, 0, 0, 0);
    pt(plc, 1, 0, 0);
    pt(plc, 1, 1, 0);
    pt(plc, 0, 1, 0);
    pt(plc, 1.5, 0.5, 0);
    pt(plc, 0.2, 0.2, 0);
    pt(plc, 0.2, 0.3, 1);
    pt(plc, 0.3, 0.2, 1);
    quad(plc, 1, 0, 1, 2, 3);
    tri(plc, 1, 1, 4, 2);
    tri(plc, 1, 5, 6, 7);
    REQUIRE(plc_prep_build(ctx, plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 2 && pp->in_fct[0] == pp->in_fct[1] && pp->in_fct[2] != pp->in_fct[0]);
    REQUIRE(plc_check_segments(pp) == CDT3_OK);
    fct_set *fs = NULL;
    cdt3_status st = fct_set_build(pp, 1, &fs);
    CHECKF(st == PLC_MERGE_UNSAFE && fs == NULL, "status %d", st);
    CHECK(pp->unsafe[0] && pp->unsafe[1] && !pp->unsafe[2]);
    plc_prep_free(pp);
    cdt3_options opt;
    cdt3_options_default(&opt);
    pp = NULL;
    st = fct_prepare(ctx, plc, &opt, 0, &pp, &fs);
    CHECKF(st == CDT3_EINPUT && strstr(cdt3_ctx_error(ctx), "point 5 lies on facet 0"), "status %d: %s", st,
           cdt3_ctx_error(ctx));
    CHECK(fs == NULL);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  { /* issue 7 (issue945f rotated): a sliver 0 1 4 of relative height 1e-12
       (< the tolerance) under a square tiled by three triangles at 4 is
       thin: it stays apart, the three others merge (4 stays a vertex of
       their polygon, which would otherwise pinch to the sliver's width) */
    cdt3_plc *plc = new_plc();
    pt(plc, 0, 0, 0);
    pt(plc, 1, 0, 0);
    pt(plc, 1, 1, 0);
    pt(plc, 0, 1, 0);
    pt(plc, 0.5, 1e-12, 0);
    tri(plc, 1, 0, 1, 4);
    tri(plc, 1, 0, 4, 3);
    tri(plc, 1, 4, 2, 3);
    tri(plc, 1, 4, 1, 2);
    core_events_clear(ctx);
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 2 && pp->merge_thin == 1 && pp->segs_removed == 2);
    CHECK(pp->in_fct[0] != pp->in_fct[1] && pp->in_fct[1] == pp->in_fct[2] &&
          pp->in_fct[2] == pp->in_fct[3]);
    CHECK(core_event_get(ctx, "plc.merge_thin_facets") == 1);
    plc_prep_free(pp);
    /* raised to 1e-6 it is no longer thin: all four merge */
    plc->xyz[3 * 4 + 1] = 1e-6;
    REQUIRE(prepare(plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 1 && pp->merge_thin == 0);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  test_tiebreak_rank();
  test_grid_pairs();
  CHECK(cdt3_ctx_bytes(ctx) == 0);
  cdt3_ctx_free(ctx);
  return test_done("test_prep");
}
