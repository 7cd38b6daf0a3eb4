/* test_cdt2d.c -- the facet CDT: constrained Delaunay property, segments
 * present, holes removed, Steiner updates, fold detection; all checked
 * exactly (cdt2d_check.h). */
#include "cdt2d_check.h"
#include "test.h"

#include <math.h>
#include <string.h>

/* One facet: polygon outer (n vertices on a circle of radius 1 in the plane
 * z = tilt*x), plus extras. Returns the PLC. */
static cdt3_plc *ring_plc(cdt3_ctx *ctx, int n, double tilt, int with_hole) {
  cdt3_plc *plc;
  REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
  uint32_t verts[256], sizes[4];
  for (int i = 0; i < n; i++) {
    double a = 2 * 3.14159265358979 * i / n;
    double p[3] = {cos(a), sin(a), tilt * cos(a)};
    REQUIRE(cdt3_plc_add_point(plc, p, 0, &verts[i]) == CDT3_OK);
  }
  sizes[0] = (uint32_t)n;
  uint32_t np = 1, nv = (uint32_t)n;
  double hole[3] = {0, 0, 0};
  if (with_hole) { /* an inner square with a hole point at its centre */
    for (int i = 0; i < 4; i++) {
      double p[3] = {i == 0 || i == 3 ? -0.25 : 0.25, i < 2 ? -0.25 : 0.25, 0};
      p[2] = tilt * p[0];
      REQUIRE(cdt3_plc_add_point(plc, p, 0, &verts[nv + i]) == CDT3_OK);
    }
    sizes[np++] = 4;
    nv += 4;
  }
  /* An interior segment and an isolated point. */
  double s0[3] = {0.4, -0.5, 0.4 * tilt}, s1[3] = {0.5, 0.5, 0.5 * tilt}, ip[3] = {-0.6, 0.1, -0.6 * tilt};
  REQUIRE(cdt3_plc_add_point(plc, s0, 0, &verts[nv]) == CDT3_OK);
  REQUIRE(cdt3_plc_add_point(plc, s1, 0, &verts[nv + 1]) == CDT3_OK);
  sizes[np++] = 2;
  nv += 2;
  REQUIRE(cdt3_plc_add_point(plc, ip, 0, &verts[nv]) == CDT3_OK);
  sizes[np++] = 1;
  nv += 1;
  REQUIRE(cdt3_plc_add_facet(plc, np, sizes, verts, with_hole ? 1 : 0, hole, 1, NULL) == CDT3_OK);
  return plc;
}

static fct_cdt *build_one(cdt3_ctx *ctx, const cdt3_plc *plc, plc_prep **pp, cdt3_status *st) {
  *st = plc_prep_build(ctx, plc, NULL, pp);
  if (*st) return NULL;
  *st = plc_check_segments(*pp);
  if (*st) return NULL;
  fct_cdt *c = NULL;
  *st = fct_cdt_build(*pp, 0, 1, NULL, &c);
  return c;
}

/* Every facet segment, split or not, is a chain of constrained edges: walks
 * from a to b through constrained edges along vertices of the chain list. */
static int segments_present(const fct_cdt *c, const plc_prep *pp) {
  int bad = 0;
  for (uint32_t k = pp->fct_seg_start[c->facet]; k < pp->fct_seg_start[c->facet + 1]; k++) {
    uint32_t s = pp->fct_seg[k];
    if (!fct_cdt_is_constrained(c, pp->seg[2 * s], pp->seg[2 * s + 1])) bad++;
  }
  return bad;
}

static uint32_t count_region(const fct_cdt *c) {
  uint32_t n = 0;
  for (uint32_t t = 0; t < c->nt; t++) n += (c->tf[t] & (FCT_DEAD | FCT_IN)) == FCT_IN;
  return n;
}

int main(void) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  cdt3_status st;
  plc_prep *pp;

  /* A 24-gon with a square hole, an interior segment and an isolated point. */
  for (int tilted = 0; tilted < 2; tilted++) {
    cdt3_plc *plc = ring_plc(ctx, 24, tilted ? 0.7 : 0, 1);
    fct_cdt *c = build_one(ctx, plc, &pp, &st);
    REQUIRE(st == CDT3_OK && c);
    CHECK(cdt2d_check(c, "ring") == 0);
    CHECK(segments_present(c, pp) == 0);
    CHECK(c->axis == 2); /* tilt 0.7 keeps z dominant */
    /* Region area: 24-gon minus the hole square (projected). */
    double area = 0.5 * 24 * sin(2 * 3.14159265358979 / 24) - 0.25;
    CHECK(fabs(0.5 * cdt2d_region_area2(c) - area) < 1e-12);
    /* Every region triangle's vertices are facet vertices (no frame corner),
     * and no region triangle lies in the hole. */
    uint32_t *tri = NULL;
    size_t n = 0, cap = 0;
    REQUIRE(fct_cdt_region(c, &tri, &n, &cap) == CDT3_OK);
    CHECK(n == count_region(c) && n > 24);
    for (size_t t = 0; t < n; t++) {
      double cx = 0, cy = 0;
      for (int i = 0; i < 3; i++) {
        CHECK(tri[3 * t + i] < plc->npoints);
        cx += plc->xyz[3 * tri[3 * t + i]] / 3, cy += plc->xyz[3 * tri[3 * t + i] + 1] / 3;
      }
      CHECK(!(fabs(cx) < 0.25 && fabs(cy) < 0.25));
    }
    core_free(ctx, tri);

    /* Steiner updates: split every constrained edge twice at rounded
     * midpoints, then insert interior points; the CDT stays valid. */
    uint32_t gid = plc->npoints;
    double pts[4096][3];
    uint32_t npts = 0;
    for (int round = 0; round < 2; round++) {
      uint32_t nsplit = 0;
      uint32_t edges[2048][2];
      for (uint32_t t = 0; t < c->nt; t++) {
        if (c->tf[t] & FCT_DEAD) continue;
        for (uint32_t i = 0; i < 3; i++) {
          uint32_t a = c->tv[3 * t + (i + 1) % 3], b = c->tv[3 * t + (i + 2) % 3];
          if ((c->tf[t] & (FCT_CON0 << i)) && a < b && a >= 3 && nsplit < 2048)
            edges[nsplit][0] = c->glob[a], edges[nsplit][1] = c->glob[b], nsplit++;
        }
      }
      for (uint32_t k = 0; k < nsplit; k++) {
        const double *pa = edges[k][0] < plc->npoints ? plc->xyz + 3 * edges[k][0] : pts[edges[k][0] - plc->npoints];
        const double *pb = edges[k][1] < plc->npoints ? plc->xyz + 3 * edges[k][1] : pts[edges[k][1] - plc->npoints];
        double *q = pts[npts++];
        for (int d = 0; d < 3; d++) q[d] = pa[d] + 0.37 * (pb[d] - pa[d]); /* rounded: a few ulps off */
        st = fct_cdt_split_edge(c, edges[k][0], edges[k][1], gid, q);
        CHECKF(st == CDT3_OK, "%s", cdt3_ctx_error(ctx));
        CHECK(fct_cdt_is_constrained(c, edges[k][0], gid) && fct_cdt_is_constrained(c, gid, edges[k][1]));
        CHECK(!fct_cdt_is_constrained(c, edges[k][0], edges[k][1]));
        gid++;
      }
      CHECK(cdt2d_check(c, "split") == 0);
      CHECK(fabs(0.5 * cdt2d_region_area2(c) - area) < 1e-9);
    }
    core_rng r;
    core_rng_seed(&r, 5);
    uint32_t before = count_region(c);
    for (int k = 0; k < 300; k++) {
      double *q = pts[npts++];
      double rad = 0.9 * sqrt(core_rng_unit(&r)), a = 6.283185307179586 * core_rng_unit(&r);
      q[0] = rad * cos(a), q[1] = rad * sin(a), q[2] = tilted ? 0.7 * q[0] : 0;
      st = fct_cdt_insert(c, gid++, q);
      CHECKF(st == CDT3_OK, "%s", cdt3_ctx_error(ctx));
    }
    CHECK(cdt2d_check(c, "interior") == 0);
    CHECK(count_region(c) > before);
    CHECK(fabs(0.5 * cdt2d_region_area2(c) - area) < 1e-9);
    /* Flips: flip each flippable unconstrained edge and flip it back; the
     * diagonal changes in between and the CDT is the same afterwards. */
    uint32_t nflip = 0, nlive = c->nlive;
    for (uint32_t t = 0; t < c->nt && nflip < 200; t++) {
      if (c->tf[t] & FCT_DEAD) continue;
      for (uint32_t i = 0; i < 3; i++) {
        uint32_t k = 3 * t + i, o = c->tn[k];
        if (o == PLC_NONE || (c->tf[t] & (FCT_CON0 << i)) || c->tv[k] < 3 || c->tv[o] < 3) continue;
        uint32_t gu = c->glob[c->tv[3 * t + (i + 1) % 3]], gv = c->glob[c->tv[3 * t + (i + 2) % 3]];
        uint32_t gc = c->glob[c->tv[k]], gd = c->glob[c->tv[o]];
        if (gu == PLC_NONE || gv == PLC_NONE) continue;
        if (fct_cdt_flip(c, k) != CDT3_OK) continue; /* not convex */
        nflip++;
        uint32_t k2;
        CHECK(!fct_cdt_find_edge(c, gu, gv, &k2) && fct_cdt_find_edge(c, gc, gd, &k2));
        uint32_t tt;
        CHECK(fct_cdt_find_tri(c, gc, gu, gd, &tt) && fct_cdt_find_tri(c, gd, gv, gc, &tt));
        CHECK(fct_cdt_flip(c, k2) == CDT3_OK && fct_cdt_find_edge(c, gu, gv, &k2));
        break;
      }
    }
    CHECK(nflip > 20 && c->nlive == nlive);
    CHECK(cdt2d_check(c, "flips") == 0);
    /* A point projecting onto an existing vertex is refused. */
    CHECK(fct_cdt_insert(c, gid++, pts[0]) == CDT3_EFAIL);
    CHECK(strstr(cdt3_ctx_error(ctx), "project to one point") != NULL);
    fct_cdt_free(c);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }

  /* Many random segments inside a square facet (non-crossing: a fan from
   * one corner to random boundary points is not needed; use a grid of
   * parallel chords) with random points: exact CDT checks. */
  {
    cdt3_plc *plc;
    REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
    core_rng r;
    core_rng_seed(&r, 11);
    uint32_t v[4000], sizes[1000], np = 0, nv = 0;
    double sq[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (int i = 0; i < 4; i++) REQUIRE(cdt3_plc_add_point(plc, sq[i], 0, &v[nv++]) == CDT3_OK);
    sizes[np++] = 4;
    for (int i = 1; i < 40; i++) { /* chords y = i/40 from x0 to x1, random */
      double y = i / 40.0, x0 = 0.05 + 0.4 * core_rng_unit(&r), x1 = 0.55 + 0.4 * core_rng_unit(&r);
      double p0[3] = {x0, y, 0}, p1[3] = {x1, y, 0};
      REQUIRE(cdt3_plc_add_point(plc, p0, 0, &v[nv++]) == CDT3_OK);
      REQUIRE(cdt3_plc_add_point(plc, p1, 0, &v[nv++]) == CDT3_OK);
      sizes[np++] = 2;
    }
    for (int i = 0; i < 500; i++) { /* points between the chords */
      double p[3] = {core_rng_unit(&r), (floor(40 * core_rng_unit(&r)) + 0.5) / 40, 0};
      if (p[0] <= 0 || p[1] >= 1) continue;
      REQUIRE(cdt3_plc_add_point(plc, p, 0, &v[nv++]) == CDT3_OK);
      sizes[np++] = 1;
    }
    REQUIRE(cdt3_plc_add_facet(plc, np, sizes, v, 0, NULL, 1, NULL) == CDT3_OK);
    fct_cdt *c = build_one(ctx, plc, &pp, &st);
    CHECKF(st == CDT3_OK, "%s", cdt3_ctx_error(ctx));
    REQUIRE(c);
    CHECK(cdt2d_check(c, "chords") == 0);
    CHECK(segments_present(c, pp) == 0);
    CHECK(fabs(0.5 * cdt2d_region_area2(c) - 1) < 1e-12);
    fct_cdt_free(c);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }

  /* Merged ring: four coplanar quadrilaterals around a square opening merge
   * into one facet whose loops enclose the opening; its region is the union
   * of the four (area 9 - 1), not what the loops enclose (area 9). */
  {
    cdt3_plc *plc;
    REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
    uint32_t o[4], in[4], four = 4;
    double oc[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}}, ic[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
    for (int i = 0; i < 4; i++) {
      double p[3] = {oc[i][0], oc[i][1], 0}, q[3] = {ic[i][0], ic[i][1], 0};
      REQUIRE(cdt3_plc_add_point(plc, p, 0, &o[i]) == CDT3_OK);
      REQUIRE(cdt3_plc_add_point(plc, q, 0, &in[i]) == CDT3_OK);
    }
    for (int i = 0; i < 4; i++) {
      int j = (i + 1) % 4;
      uint32_t q[4] = {o[i], o[j], in[j], in[i]};
      REQUIRE(cdt3_plc_add_facet(plc, 1, &four, q, 0, NULL, 1, NULL) == CDT3_OK);
    }
    REQUIRE(plc_prep_build(ctx, plc, NULL, &pp) == CDT3_OK);
    CHECK(pp->nfacets == 1 && pp->segs_removed == 4);
    REQUIRE(plc_check_segments(pp) == CDT3_OK);
    fct_cdt *c;
    REQUIRE(fct_cdt_build(pp, 0, 1, NULL, &c) == CDT3_OK);
    CHECK(cdt2d_check(c, "ring") == 0);
    CHECKF(fabs(0.5 * cdt2d_region_area2(c) - 8) < 1e-12, "area %g", 0.5 * cdt2d_region_area2(c));
    fct_cdt_free(c);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }

  /* Fold: a quadrilateral whose projection on the dominant plane crosses
   * itself (a twisted "bow tie" lifted out of the plane). */
  {
    cdt3_plc *plc;
    REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
    /* Six vertices of a strongly warped hexagon: in the z-projection two of
     * its edges cross, in 3D they do not (different heights). */
    double p[6][3] = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {1, -1, 3}, {2, 5, 3.2}, {0, 4, 0}};
    uint32_t v[6], six = 6;
    for (int i = 0; i < 6; i++) REQUIRE(cdt3_plc_add_point(plc, p[i], 0, &v[i]) == CDT3_OK);
    REQUIRE(cdt3_plc_add_facet(plc, 1, &six, v, 0, NULL, 1, NULL) == CDT3_OK);
    fct_cdt *c = build_one(ctx, plc, &pp, &st);
    CHECK(c == NULL && st == CDT3_EINPUT); /* input points only: the input's fold */
    CHECKF(strstr(cdt3_ctx_error(ctx), "folds when projected") != NULL, "%s", cdt3_ctx_error(ctx));
    CHECK(strstr(cdt3_ctx_error(ctx), "facet 1") != NULL);
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  /* A deferred CDT's recorded splits, replayed when it is built, give the
   * triangulation that splitting it directly gives; a copy of the set
   * carries the recorded splits. Facet 0 of a tetrahedron, its edge 0-1
   * split three times. */
  {
    cdt3_plc *plc;
    REQUIRE(cdt3_plc_new(ctx, &plc) == CDT3_OK);
    double p[4][3] = {{0, 0, 0}, {3, 0.2, 0.1}, {0.4, 2.5, 0.3}, {0.7, 0.6, 2.9}};
    uint32_t v[4], three = 3;
    for (int i = 0; i < 4; i++) REQUIRE(cdt3_plc_add_point(plc, p[i], 0, &v[i]) == CDT3_OK);
    const uint32_t fv[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}};
    for (int f = 0; f < 4; f++) {
      uint32_t q[3] = {v[fv[f][0]], v[fv[f][1]], v[fv[f][2]]};
      REQUIRE(cdt3_plc_add_facet(plc, 1, &three, q, 0, NULL, 1, NULL) == CDT3_OK);
    }
    REQUIRE(plc_prep_build(ctx, plc, NULL, &pp) == CDT3_OK);
    REQUIRE(plc_check_segments(pp) == CDT3_OK);
    REQUIRE(pp->nfacets == 4);
    fct_set *direct, *deferred, *copy;
    REQUIRE(fct_set_build(pp, 1, &direct) == CDT3_OK);
    REQUIRE(fct_set_build(pp, 1, &deferred) == CDT3_OK);
    CHECK(direct->cdt[0] == NULL && deferred->cdt[0] == NULL); /* a plain triangle waits */
    fct_cdt *c;
    REQUIRE(fct_set_get(direct, 0, &c) == CDT3_OK);
    /* q4 on 0-1 (a little off the line), q5 on 0-q4, q6 on q4-1 */
    const double q[3][3] = {{1.5, 0.1 + 1e-9, 0.05}, {0.75, 0.05, 0.025}, {2.25, 0.15, 0.075}};
    const uint32_t sp[3][3] = {{0, 1, 4}, {0, 4, 5}, {4, 1, 6}};
    for (int k = 0; k < 3; k++) {
      CHECK(fct_set_split_edge(direct, 0, sp[k][0], sp[k][1], sp[k][2], q[k]) == CDT3_OK);
      CHECK(fct_set_split_edge(deferred, 0, sp[k][0], sp[k][1], sp[k][2], q[k]) == CDT3_OK);
    }
    CHECK(deferred->cdt[0] == NULL); /* recorded, not built */
    REQUIRE(fct_set_copy(deferred, &copy) == CDT3_OK);
    uint32_t *t[3] = {NULL, NULL, NULL};
    size_t n[3] = {0, 0, 0}, cap[3] = {0, 0, 0};
    fct_set *sets[3] = {direct, deferred, copy};
    for (int k = 0; k < 3; k++) {
      REQUIRE(fct_set_get(sets[k], 0, &c) == CDT3_OK);
      CHECK(cdt2d_check(c, "replayed splits") == 0);
      CHECK(fct_cdt_is_constrained(c, 0, 5) && fct_cdt_is_constrained(c, 5, 4) && fct_cdt_is_constrained(c, 4, 6) &&
            fct_cdt_is_constrained(c, 6, 1));
      REQUIRE(fct_cdt_region(c, &t[k], &n[k], &cap[k]) == CDT3_OK);
    }
    CHECKF(n[0] == 4 && n[1] == n[0] && n[2] == n[0], "%zu %zu %zu region triangles", n[0], n[1], n[2]);
    CHECK(n[1] == n[0] && memcmp(t[0], t[1], 3 * n[0] * sizeof(uint32_t)) == 0);
    CHECK(n[2] == n[0] && memcmp(t[0], t[2], 3 * n[0] * sizeof(uint32_t)) == 0);
    for (int k = 0; k < 3; k++) {
      core_free(ctx, t[k]);
      fct_set_free(sets[k]);
    }
    plc_prep_free(pp);
    cdt3_plc_free(plc);
  }
  CHECK(cdt3_ctx_bytes(ctx) == 0);
  cdt3_ctx_free(ctx);
  return test_done("test_cdt2d");
}
