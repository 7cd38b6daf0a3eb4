/* check.c -- exact validity checks of a prepared PLC: vertices on segments
 * and facets, crossing segments, segments crossing facets, intersecting
 * facets. Every decision is a sign of orient3d/orient2d on input coordinates
 * (projections drop one coordinate, so they are exact too) or a comparison of
 * coordinates; the grid only prunes candidate pairs. */
#include "prep.h"
#include "predicates.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------ primitives */

/* " (line N)" (paren) or ", line N" naming the source line of what a message
 * names second; nothing when the line is unknown (0: binary STL, the API). */
static const char *line_note(uint32_t line, int paren, char *buf, size_t n) {
  if (!line) return "";
  snprintf(buf, n, paren ? " (line %u)" : ", line %u", line);
  return buf;
}

static int orient2_ax(const double *a, const double *b, const double *c, int ax) {
  int u = (ax + 1) % 3, v = (ax + 2) % 3;
  double pa[2] = {a[u], a[v]}, pb[2] = {b[u], b[v]}, pc[2] = {c[u], c[v]};
  return pred_orient2d(pa, pb, pc);
}

static int collinear(const double *a, const double *b, const double *c) {
  return !orient2_ax(a, b, c, 0) && !orient2_ax(a, b, c, 1) && !orient2_ax(a, b, c, 2);
}

/* p strictly between a != b, given that a, b, p are collinear. */
static int between_open(const double *a, const double *b, const double *p) {
  for (int d = 0; d < 3; d++)
    if (a[d] != b[d]) return (a[d] < p[d] && p[d] < b[d]) || (b[d] < p[d] && p[d] < a[d]);
  return 0;
}

/* The coordinate to drop so that a non-degenerate triangle abc projects to a
 * non-degenerate triangle; -1 when abc is degenerate. */
static int tri_axis(const double *a, const double *b, const double *c) {
  for (int d = 2; d >= 0; d--)
    if (orient2_ax(a, b, c, d)) return d;
  return -1;
}

/* Lexicographic order of projected points (for collinear overlaps). */
static int lex2(const double *a, const double *b, int ax) {
  int u = (ax + 1) % 3, v = (ax + 2) % 3;
  if (a[u] != b[u]) return a[u] < b[u] ? -1 : 1;
  if (a[v] != b[v]) return a[v] < b[v] ? -1 : 1;
  return 0;
}

/* Closed segments pq and rs meet, all four points in a plane that projects
 * injectively along ax. */
static int seg_seg_2d(const double *p, const double *q, const double *r, const double *s, int ax) {
  int o1 = orient2_ax(p, q, r, ax), o2 = orient2_ax(p, q, s, ax);
  int o3 = orient2_ax(r, s, p, ax), o4 = orient2_ax(r, s, q, ax);
  if (o1 * o2 > 0 || o3 * o4 > 0) return 0;
  if (o1 || o2 || o3 || o4) return 1;
  const double *lo1 = lex2(p, q, ax) < 0 ? p : q, *hi1 = lo1 == p ? q : p;
  const double *lo2 = lex2(r, s, ax) < 0 ? r : s, *hi2 = lo2 == r ? s : r;
  const double *lo = lex2(lo1, lo2, ax) > 0 ? lo1 : lo2, *hi = lex2(hi1, hi2, ax) < 0 ? hi1 : hi2;
  return lex2(lo, hi, ax) <= 0;
}

/* p in the closed triangle abc (coplanar, projecting injectively along ax). */
static int point_in_tri_2d(const double *p, const double *a, const double *b, const double *c,
                           int ax) {
  int s = orient2_ax(a, b, c, ax);
  return s * orient2_ax(a, b, p, ax) >= 0 && s * orient2_ax(b, c, p, ax) >= 0 &&
         s * orient2_ax(c, a, p, ax) >= 0;
}

/* A triangle's plane, for the many orient3d tests against it: its first
 * corner o, the cross product n of its rounded edge vectors b - o, c - o, and
 * their per-axis maxima m of the rounded |coordinates|. */
typedef struct tri_plane {
  const double *o;
  double n[3], m[3];
} tri_plane;

static void plane_of(const double *xyz, const uint32_t *t, tri_plane *pl) {
  const double *a = xyz + 3 * (size_t)t[0], *b = xyz + 3 * (size_t)t[1], *c = xyz + 3 * (size_t)t[2];
  double bax = b[0] - a[0], bay = b[1] - a[1], baz = b[2] - a[2];
  double cax = c[0] - a[0], cay = c[1] - a[1], caz = c[2] - a[2];
  pl->o = a;
  pl->n[0] = bay * caz - baz * cay;
  pl->n[1] = baz * cax - bax * caz;
  pl->n[2] = bax * cay - bay * cax;
  pl->m[0] = fabs(bax) > fabs(cax) ? fabs(bax) : fabs(cax);
  pl->m[1] = fabs(bay) > fabs(cay) ? fabs(bay) : fabs(cay);
  pl->m[2] = fabs(baz) > fabs(caz) ? fabs(baz) : fabs(caz);
}

/* pred_orient3d(a, b, c, p), where (a, b, c) is a cyclic rotation of the
 * corners of the triangle of plane pl (an even permutation: the same sign).
 * The filter in front is pred_orient3d_filter's on the
 * cofactor expansion along the row p - o: each of the 6 monomials again has
 * one factor per axis and at most 8 roundings (3 differences, the minor's
 * product and subtraction, the product with p - o, two additions), and the
 * axis maxima and the bound are the same values computed the same way, so
 * its error bound (pred_filter.h) holds as it is. When it cannot decide, the
 * exact predicate on the caller's points. */
static inline int plane_side(const tri_plane *pl, const double *a, const double *b, const double *c,
                      const double *p) {
  const double *o = pl->o;
  double dx = p[0] - o[0], dy = p[1] - o[1], dz = p[2] - o[2];
  double det = dx * pl->n[0] + dy * pl->n[1] + dz * pl->n[2];
  double mx = pl->m[0] > fabs(dx) ? pl->m[0] : fabs(dx);
  double my = pl->m[1] > fabs(dy) ? pl->m[1] : fabs(dy);
  double mz = pl->m[2] > fabs(dz) ? pl->m[2] : fabs(dz);
  if (PRED_IN(mx, PRED_O3_LO, PRED_O3_HI) && PRED_IN(my, PRED_O3_LO, PRED_O3_HI) &&
      PRED_IN(mz, PRED_O3_LO, PRED_O3_HI)) {
    int s = pred_sign_eps(det, PRED_O3_C * mx * my * mz);
    if (s) return s;
  }
  return pred_orient3d(a, b, c, p);
}

/* Closed segment pq meets closed non-degenerate triangle abc, where o1, o2
 * are the signs of orient3d(a, b, c, p) and orient3d(a, b, c, q). */
static int seg_tri_o(const double *p, const double *q, const double *a, const double *b,
                     const double *c, int o1, int o2) {
  if (o1 * o2 > 0) return 0;
  if (o1 == 0 && o2 == 0) {
    int ax = tri_axis(a, b, c);
    return point_in_tri_2d(p, a, b, c, ax) || point_in_tri_2d(q, a, b, c, ax) ||
           seg_seg_2d(p, q, a, b, ax) || seg_seg_2d(p, q, b, c, ax) || seg_seg_2d(p, q, c, a, ax);
  }
  int s1 = pred_orient3d(p, q, a, b), s2 = pred_orient3d(p, q, b, c), s3 = pred_orient3d(p, q, c, a);
  return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
}

/* The same with the signs found here (pl: the plane of abc, for plane_side). */
static int seg_tri(const double *p, const double *q, const double *a, const double *b,
                   const double *c, const tri_plane *pl) {
  return seg_tri_o(p, q, a, b, c, plane_side(pl, a, b, c, p), plane_side(pl, a, b, c, q));
}

/* Segment v->q meets the triangle v e f in more than v, given that q is on
 * the plane of v e f. */
static int sector_on(const double *v, const double *q, const double *e, const double *f) {
  int ax = tri_axis(v, e, f);
  int s = orient2_ax(v, e, f, ax);
  return s * orient2_ax(v, e, q, ax) >= 0 && s * orient2_ax(v, q, f, ax) >= 0;
}

/* Segment v->q meets the triangle v e f in more than v (pl: its plane, for
 * plane_side). */
static int sector(const double *v, const double *q, const double *e, const double *f,
                  const tri_plane *pl) {
  return plane_side(pl, v, e, f, q) == 0 && sector_on(v, q, e, f);
}

/* Closed segments pq, rs with four distinct endpoints meet. */
static int seg_seg(const double *p, const double *q, const double *r, const double *s) {
  if (pred_orient3d(p, q, r, s) != 0) return 0;
  if (collinear(p, q, r) && collinear(p, q, s))
    return between_open(p, q, r) || between_open(p, q, s) || between_open(r, s, p) ||
           between_open(r, s, q);
  int ax = tri_axis(p, q, r);
  if (ax < 0) ax = tri_axis(p, q, s);
  if (ax < 0) ax = tri_axis(r, s, p);
  return seg_seg_2d(p, q, r, s, ax);
}

/* Triangles t1, t2 (vertex ids, non-degenerate; planes p1, p2) meet outside
 * their common vertices and edges. */
static int tri_tri(const double *xyz, const uint32_t *t1, const uint32_t *t2, const tri_plane *p1,
                   const tri_plane *p2) {
  int sh1[3] = {-1, -1, -1}, k = 0; /* sh1[i] = index in t2 of t1[i] */
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      if (t1[i] == t2[j]) sh1[i] = j, k++;
#define X(id) (xyz + 3 * (size_t)(id))
  if (k == 3) return 1;
  if (k == 2) {
    int i = 0;
    while (sh1[i] >= 0) i++; /* t1[i] is t1's vertex off the shared edge */
    int used = 0;
    for (int m = 0; m < 3; m++)
      if (sh1[m] >= 0) used |= 1 << sh1[m];
    int j = 0;
    while (used & (1 << j)) j++;
    const double *u = X(t1[(i + 1) % 3]), *v = X(t1[(i + 2) % 3]), *c = X(t1[i]), *f = X(t2[j]);
    if (plane_side(p1, u, v, c, f) != 0) return 0;
    int ax = tri_axis(u, v, c);
    return orient2_ax(u, v, c, ax) * orient2_ax(u, v, f, ax) > 0;
  }
  if (k == 1) {
    int i = 0;
    while (sh1[i] < 0) i++;
    int j = sh1[i];
    const double *v = X(t1[i]), *b = X(t1[(i + 1) % 3]), *c = X(t1[(i + 2) % 3]);
    const double *e = X(t2[(j + 1) % 3]), *f = X(t2[(j + 2) % 3]);
    /* One triangle strictly on one side of the other's plane but for v: they
     * meet in v only. */
    int ob = plane_side(p2, v, e, f, b), oc = plane_side(p2, v, e, f, c);
    if (ob * oc > 0) return 0;
    int oe = plane_side(p1, v, b, c, e), of = plane_side(p1, v, b, c, f);
    if (oe * of > 0) return 0;
    /* the segment and sector tests on these four signs */
    return seg_tri_o(b, c, v, e, f, ob, oc) || seg_tri_o(e, f, v, b, c, oe, of) ||
           (ob == 0 && sector_on(v, b, e, f)) || (oc == 0 && sector_on(v, c, e, f)) ||
           (oe == 0 && sector_on(v, e, b, c)) || (of == 0 && sector_on(v, f, b, c));
  }
  const double *a = X(t1[0]), *b = X(t1[1]), *c = X(t1[2]);
  const double *d = X(t2[0]), *e = X(t2[1]), *f = X(t2[2]);
#undef X
  /* One triangle strictly on one side of the other's plane: disjoint. */
  int od = plane_side(p1, a, b, c, d), oe = plane_side(p1, a, b, c, e), of = plane_side(p1, a, b, c, f);
  if ((od > 0 && oe > 0 && of > 0) || (od < 0 && oe < 0 && of < 0)) return 0;
  int oa = plane_side(p2, d, e, f, a), ob = plane_side(p2, d, e, f, b), oc = plane_side(p2, d, e, f, c);
  if ((oa > 0 && ob > 0 && oc > 0) || (oa < 0 && ob < 0 && oc < 0)) return 0;
  return seg_tri_o(a, b, d, e, f, oa, ob) || seg_tri_o(b, c, d, e, f, ob, oc) ||
         seg_tri_o(c, a, d, e, f, oc, oa) || seg_tri_o(d, e, a, b, c, od, oe) ||
         seg_tri_o(e, f, a, b, c, oe, of) || seg_tri_o(f, d, a, b, c, of, od);
}

/* ------------------------------------------------------------ boxes */

static void box_of(const double *xyz, const uint32_t *v, int n, double *box) {
  for (int d = 0; d < 3; d++) box[d] = box[3 + d] = xyz[3 * (size_t)v[0] + d];
  for (int i = 1; i < n; i++)
    for (int d = 0; d < 3; d++) {
      double x = xyz[3 * (size_t)v[i] + d];
      if (x < box[d]) box[d] = x;
      if (x > box[3 + d]) box[3 + d] = x;
    }
}

static int box_overlap(const double *a, const double *b) {
  for (int d = 0; d < 3; d++)
    if (a[3 + d] < b[d] || b[3 + d] < a[d]) return 0;
  return 1;
}

/* The lowest cell (3 indices) of each of the n boxes' grid ranges. */
static uint32_t *item_lows(cdt3_ctx *ctx, const plc_grid *g, const double *box, uint32_t n) {
  uint32_t *lo = core_malloc(ctx, (3 * (size_t)n + 1) * sizeof(uint32_t)), hi[3];
  for (uint32_t i = 0; lo && i < n; i++) plc_grid_range(g, box + 6 * (size_t)i, lo + 3 * (size_t)i, hi);
  return lo;
}

/* The first entry of cell c whose item is above i: a cell's items ascend
 * (plc_grid_build fills them in item order), so those above i are a suffix. */
static uint32_t items_after(const plc_grid *g, uint32_t c, uint32_t i) {
  uint32_t k = g->cell_start[c], up = g->cell_start[c + 1];
  while (k < up) {
    uint32_t mid = k + (up - k) / 2;
    if (g->item[mid] <= i)
      k = mid + 1;
    else
      up = mid;
  }
  return k;
}

/* The pair of boxes whose ranges start at cells la and lb meets in cell
 * (x,y,z) first: the lowest cell of the overlap of their ranges. Keeps each
 * pair to one test. */
static int first_cell(const uint32_t *la, const uint32_t *lb, uint32_t x, uint32_t y, uint32_t z) {
  uint32_t c[3] = {x, y, z};
  for (int d = 0; d < 3; d++)
    if (c[d] != (la[d] > lb[d] ? la[d] : lb[d])) return 0;
  return 1;
}

static void seg_name(const plc_prep *pp, uint32_t s, char *buf, size_t n) {
  int base = pp->plc->firstnumber;
  snprintf(buf, n, "%u-%u", pp->seg[2 * (size_t)s] + base, pp->seg[2 * (size_t)s + 1] + base);
}

/* ------------------------------------------------------------ segments */

int plc_near_crossing(const double *A, const double *B, const double *C, const double *D, double *s, double *t) {
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; k++) u[k] = B[k] - A[k], v[k] = D[k] - C[k], w[k] = A[k] - C[k];
  double a = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], b = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  double c = v[0] * v[0] + v[1] * v[1] + v[2] * v[2], d = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  double e = v[0] * w[0] + v[1] * w[1] + v[2] * w[2], den = a * c - b * b;
  /* sin^2 of their angle below 2^-30: no well-defined crossing point */
  if (!(den > a * c * (1.0 / 1073741824))) return 0;
  double ps = (b * e - c * d) / den, pt = (a * e - b * d) / den;
  if (!(ps > 0 && ps < 1 && pt > 0 && pt < 1)) return 0;
  double g = 0;
  for (int k = 0; k < 3; k++) {
    double x = (A[k] + ps * u[k]) - (C[k] + pt * v[k]);
    g += x * x;
  }
  double ns = sqrt(a) * (ps < 0.5 ? ps : 1 - ps), nt = sqrt(c) * (pt < 0.5 ? pt : 1 - pt);
  if (!(sqrt(g) < PLC_NEAR_RATIO * (ns < nt ? ns : nt))) return 0;
  /* a gap within a few ulps of the coordinates: points put there
   * round to either side of the other segment and separate nothing */
  double m = 0;
  for (int k = 0; k < 3; k++) {
    const double x[4] = {fabs(A[k]), fabs(B[k]), fabs(C[k]), fabs(D[k])};
    for (int j = 0; j < 4; j++) m = x[j] > m ? x[j] : m;
  }
  if (!(sqrt(g) > m * PLC_NEAR_ULPS * DBL_EPSILON)) return 0;
  *s = ps, *t = pt;
  return 1;
}

cdt3_status plc_check_segments(plc_prep *pp) {
  cdt3_ctx *ctx = pp->ctx;
  double t0 = core_now();
  const cdt3_plc *plc = pp->plc;
  const double *xyz = plc->xyz;
  int base = plc->firstnumber;
  if (!pp->nsegs) return CDT3_OK;
  double *box = core_malloc(ctx, (size_t)pp->nsegs * 6 * sizeof(double));
  if (!box) return CDT3_ELIMIT;
  /* each box grown by PLC_NEAR_RATIO of half its segment's length (and a
   * rounding's worth), so that nearly crossing pairs are visited too */
  for (uint32_t s = 0; s < pp->nsegs; s++) {
    double *b = box + 6 * (size_t)s, l = 0;
    box_of(xyz, pp->seg + 2 * (size_t)s, 2, b);
    for (int d = 0; d < 3; d++) l += (b[3 + d] - b[d]) * (b[3 + d] - b[d]);
    double r = PLC_NEAR_RATIO * sqrt(l);
    for (int d = 0; d < 3; d++) b[d] -= r + fabs(b[d]) * DBL_EPSILON, b[3 + d] += r + fabs(b[3 + d]) * DBL_EPSILON;
  }
  plc_grid g;
  cdt3_status st = plc_grid_build(ctx, box, pp->nsegs, 8.0, &g);
  core_u32v near = {0};
  int near_oom = 0;
  uint32_t *ilo = st ? NULL : item_lows(ctx, &g, box, pp->nsegs);
  if (!st && !ilo) st = CDT3_ELIMIT;
  char w[300], sn[64], sn2[64], ln[32];
  /* A vertex in the open interior of a segment. */
  for (uint32_t p = 0; !st && p < pp->npoints; p++) {
    if (pp->rep[p] != p) continue;
    const double *x = xyz + 3 * (size_t)p;
    double pb[6] = {x[0], x[1], x[2], x[0], x[1], x[2]};
    uint32_t lo[3], hi[3];
    plc_grid_range(&g, pb, lo, hi);
    uint32_t c = plc_grid_cell(&g, lo[0], lo[1], lo[2]);
    for (uint32_t k = g.cell_start[c]; k < g.cell_start[c + 1]; k++) {
      uint32_t s = g.item[k], a = pp->seg[2 * (size_t)s], b = pp->seg[2 * (size_t)s + 1];
      if (a == p || b == p || !box_overlap(pb, box + 6 * (size_t)s)) continue;
      if (collinear(xyz + 3 * (size_t)a, xyz + 3 * (size_t)b, x) &&
          between_open(xyz + 3 * (size_t)a, xyz + 3 * (size_t)b, x)) {
        seg_name(pp, s, sn, sizeof sn);
        st = core_error(ctx, CDT3_EINPUT, "%s: point %u lies in the interior of segment %s%s",
                        plc_where(plc, plc_point_line(plc, p), w, sizeof w), p + base, sn,
                        line_note(pp->seg_line[s], 1, ln, sizeof ln));
        break;
      }
    }
  }
  /* Two segments crossing (segments sharing an endpoint can only overlap,
   * which puts a vertex inside the other: found above). */
  for (uint32_t s = 0; !st && s < pp->nsegs; s++) {
    uint32_t lo[3], hi[3];
    const double *bs = box + 6 * (size_t)s;
    plc_grid_range(&g, bs, lo, hi);
    const uint32_t *e = pp->seg + 2 * (size_t)s;
    for (uint32_t z = lo[2]; !st && z <= hi[2]; z++)
      for (uint32_t y = lo[1]; !st && y <= hi[1]; y++)
        for (uint32_t x = lo[0]; !st && x <= hi[0]; x++) {
          uint32_t c = plc_grid_cell(&g, x, y, z);
          for (uint32_t k = items_after(&g, c, s); k < g.cell_start[c + 1]; k++) {
            uint32_t t = g.item[k];
            if (!box_overlap(bs, box + 6 * (size_t)t)) continue; /* rejects most, at once */
            const uint32_t *f = pp->seg + 2 * (size_t)t;
            if (e[0] == f[0] || e[0] == f[1] || e[1] == f[0] || e[1] == f[1] ||
                !first_cell(lo, ilo + 3 * (size_t)t, x, y, z))
              continue;
            const double *A = xyz + 3 * (size_t)e[0], *B = xyz + 3 * (size_t)e[1];
            const double *C = xyz + 3 * (size_t)f[0], *D = xyz + 3 * (size_t)f[1];
            double ps, pt;
            if (seg_seg(A, B, C, D)) {
              seg_name(pp, s, sn, sizeof sn);
              seg_name(pp, t, sn2, sizeof sn2);
              st = core_error(ctx, CDT3_EINPUT, "%s: segments %s and %s cross%s",
                              plc_where(plc, pp->seg_line[s], w, sizeof w), sn, sn2,
                              line_note(pp->seg_line[t], 1, ln, sizeof ln));
              break;
            }
            if (plc_near_crossing(A, B, C, D, &ps, &pt) &&
                (core_u32v_push(ctx, &near, s < t ? s : t) || core_u32v_push(ctx, &near, s < t ? t : s)))
              near_oom = 1;
          }
        }
  }
  if (!st && near_oom) st = CDT3_ELIMIT;
  if (!st) {
    core_free(ctx, pp->near);
    pp->near = near.a, pp->nnear = (uint32_t)(near.n / 2);
    near.a = NULL;
  }
  core_free(ctx, near.a);
  plc_grid_free(&g);
  core_free(ctx, box);
  core_free(ctx, ilo);
  core_log(ctx, 1, "validity: %u points and %u segments checked against the segments in %.3f s",
           pp->nunique, pp->nsegs, core_now() - t0);
  return st;
}

/* ------------------------------------------------------------ facets */

static int seg_on_facet(const plc_prep *pp, uint32_t s, uint32_t f) {
  for (uint32_t k = pp->seg_fct_start[s]; k < pp->seg_fct_start[s + 1]; k++)
    if (pp->seg_fct[k] == f) return 1;
  return 0;
}

/* The input facet that names merged facet m in messages (its lowest member). */
static uint32_t facet_id(const plc_prep *pp, uint32_t m) { return pp->fct_in[pp->fct_in_start[m]]; }

/* Point p is a vertex of merged facet m. */
static int vertex_of_facet(const plc_prep *pp, uint32_t m, uint32_t p) {
  for (uint32_t i = pp->poly_vert[pp->fct_poly[m]]; i < pp->poly_vert[pp->fct_poly[m + 1]]; i++)
    if (pp->vert[i] == p) return 1;
  return 0;
}

/* A merged group whose members are all triangles (one polygon of 3 corners). */
static int triangle_group(const plc_prep *pp, uint32_t m) {
  const cdt3_plc *plc = pp->plc;
  uint32_t k0 = pp->fct_in_start[m], k1 = pp->fct_in_start[m + 1];
  if (k1 - k0 < 2) return 0;
  for (uint32_t k = k0; k < k1; k++) {
    uint32_t f = pp->fct_in[k];
    if (plc_facet_npolys(plc, f) != 1 || plc_poly_nverts(plc, plc->facet_poly[f]) != 3) return 0;
  }
  return 1;
}

/* One pass of the facet checks over triangles tri[3t..] of merged facets
 * tri_fct[t], named in messages by input facet tri_name[t]. Validity mode
 * (unsafe NULL): the first hit is the error; a point of merged facet m on a
 * triangle of m, a segment on m and two triangles of m are no hits (the merge
 * rule: m is one facet). Safety mode: only hits on a triangle of a merged
 * group (grouped[m]) count; each marks the group's input facets in unsafe[]
 * and the pass goes on; *nunsafe counts the hits. */
typedef struct fc_pass {
  const plc_prep *pp;
  uint32_t ntri;
  const uint32_t *tri, *tri_fct, *tri_name;
  const uint8_t *grouped; /* per merged facet */
  uint8_t *unsafe;        /* per input facet; NULL: validity mode */
  uint32_t nunsafe;
  tri_plane *plane; /* per triangle (facet_pass fills it) */
} fc_pass;

static void mark_group(fc_pass *r, uint32_t m) {
  const plc_prep *pp = r->pp;
  if (!r->grouped[m]) return;
  for (uint32_t k = pp->fct_in_start[m]; k < pp->fct_in_start[m + 1]; k++) r->unsafe[pp->fct_in[k]] = 1;
}

/* Validity mode: triangle t stands for no input facet when it is one of a
 * merged group's own triangulation (a group with a member that is no
 * triangle); a hit on it says nothing about the members, which may miss
 * what it meets. */
static int derived_tri(const fc_pass *r, uint32_t t) {
  uint32_t m = r->tri_fct[t];
  return !r->unsafe && r->grouped[m] && !triangle_group(r->pp, m);
}

/* A validity hit on derived triangles t (and u, or UINT32_MAX): their groups'
 * facets go to pp->unsafe and the caller merges again without them, so the
 * verdict is always the input facets' own. 1 when so; 0: a real hit. */
static int hit_derived(const fc_pass *r, uint32_t t, uint32_t u) {
  const plc_prep *pp = r->pp;
  int n = 0;
  for (int i = 0; i < 2; i++) {
    uint32_t x = i ? u : t;
    if (x == UINT32_MAX || !derived_tri(r, x)) continue;
    uint32_t m = r->tri_fct[x];
    for (uint32_t k = pp->fct_in_start[m]; k < pp->fct_in_start[m + 1]; k++) pp->unsafe[pp->fct_in[k]] = 1;
    n++;
  }
  return n > 0;
}

/* The search state of one kind of query (points, segments or triangles, the
 * b side of plc_grid_pairs) against the grid's triangles. In validity mode
 * the error is the hit of the lowest query, and for it of the lowest cell and
 * triangle (the order a loop over the queries would meet them): the search
 * skips queries above the lowest hit so far. */
typedef struct fc_visit {
  fc_pass *r;
  const uint32_t *tg;  /* grid item -> triangle, or NULL: the same */
  const uint32_t *sid; /* searched item -> segment, or NULL: the same */
  uint32_t best, best_t;
} fc_visit;

/* A hit of query q on grid triangle t; u is a second triangle whose group
 * the hit also makes unsafe (the query triangle of a triangle pair), or
 * UINT32_MAX. */
static void fc_hit(fc_visit *v, uint32_t q, uint32_t t, uint32_t u) {
  fc_pass *r = v->r;
  if (r->unsafe) {
    mark_group(r, r->tri_fct[t]);
    if (u != UINT32_MAX) mark_group(r, r->tri_fct[u]);
    r->nunsafe++;
  } else if (q < v->best) {
    v->best = q, v->best_t = t;
  }
}

/* A vertex on a facet triangle it is not a vertex of. */
static int visit_point(void *arg, uint32_t j, uint32_t p, uint32_t c) {
  (void)c;
  fc_visit *vs = arg;
  fc_pass *r = vs->r;
  const plc_prep *pp = r->pp;
  const double *xyz = pp->plc->xyz;
  uint32_t t = vs->tg ? vs->tg[j] : j;
  const uint32_t *v = r->tri + 3 * (size_t)t;
  if (p >= vs->best || pp->rep[p] != p || v[0] == p || v[1] == p || v[2] == p) return 0;
  const double *x = xyz + 3 * (size_t)p;
  const double *a = xyz + 3 * (size_t)v[0], *b = xyz + 3 * (size_t)v[1], *cc = xyz + 3 * (size_t)v[2];
  if (plane_side(r->plane + t, a, b, cc, x) != 0 || !point_in_tri_2d(x, a, b, cc, tri_axis(a, b, cc)) ||
      (!r->unsafe && vertex_of_facet(pp, r->tri_fct[t], p)))
    return 0;
  fc_hit(vs, p, t, UINT32_MAX);
  return 0;
}

/* A segment meeting a facet it does not lie on. */
static int visit_segment(void *arg, uint32_t j, uint32_t s, uint32_t c) {
  (void)c;
  fc_visit *vs = arg;
  if (vs->sid) s = vs->sid[s];
  uint32_t t = vs->tg ? vs->tg[j] : j;
  fc_pass *r = vs->r;
  const plc_prep *pp = r->pp;
  if (s >= vs->best || seg_on_facet(pp, s, r->tri_fct[t])) return 0;
  const double *xyz = pp->plc->xyz;
  const uint32_t *e = pp->seg + 2 * (size_t)s, *v = r->tri + 3 * (size_t)t;
  int ia = -1, ib = -1;
  for (int i = 0; i < 3; i++) {
    if (v[i] == e[0]) ia = i;
    if (v[i] == e[1]) ib = i;
  }
  const double *P = xyz + 3 * (size_t)e[0], *Q = xyz + 3 * (size_t)e[1];
#define X(i) (xyz + 3 * (size_t)v[i])
  int hit;
  if (ia >= 0 && ib >= 0)
    hit = 1; /* the segment is an edge of the facet's triangulation: inside the facet */
  else if (ia >= 0)
    hit = sector(P, Q, X((ia + 1) % 3), X((ia + 2) % 3), r->plane + t);
  else if (ib >= 0)
    hit = sector(Q, P, X((ib + 1) % 3), X((ib + 2) % 3), r->plane + t);
  else
    hit = seg_tri(P, Q, X(0), X(1), X(2), r->plane + t);
#undef X
  if (hit) fc_hit(vs, s, t, UINT32_MAX);
  return 0;
}

/* Two facets intersecting: a pair of two grid triangles from its lower one. */
static int visit_triangle(void *arg, uint32_t j, uint32_t t, uint32_t c) {
  (void)c;
  fc_visit *vs = arg;
  fc_pass *r = vs->r;
  uint32_t u = vs->tg ? vs->tg[j] : j;
  int t_in = !r->unsafe || r->grouped[r->tri_fct[t]];
  if (t >= vs->best || (t_in && u <= t) || r->tri_fct[u] == r->tri_fct[t]) return 0;
  if (tri_tri(r->pp->plc->xyz, r->tri + 3 * (size_t)t, r->tri + 3 * (size_t)u, r->plane + t, r->plane + u))
    fc_hit(vs, t, u, t);
  return 0;
}

static cdt3_status facet_pass(fc_pass *r) {
  const plc_prep *pp = r->pp;
  cdt3_ctx *ctx = pp->ctx;
  const cdt3_plc *plc = pp->plc;
  const double *xyz = plc->xyz;
  const uint32_t *tri = r->tri, *tri_fct = r->tri_fct, *tri_name = r->tri_name;
  uint32_t ntri = r->ntri;
  int base = plc->firstnumber, safety = r->unsafe != NULL;
  if (!ntri) return CDT3_OK;
  double *box = core_malloc(ctx, (size_t)ntri * 6 * sizeof(double));
  double *sbox = core_malloc(ctx, ((size_t)pp->nsegs + 1) * 6 * sizeof(double));
  uint32_t *sid = core_malloc(ctx, ((size_t)pp->nsegs + 1) * sizeof(uint32_t));
  uint8_t *sel = core_malloc(ctx, (size_t)pp->nsegs + 1);
  r->plane = core_malloc(ctx, (size_t)ntri * sizeof *r->plane);
  if (!box || !sbox || !sid || !sel || !r->plane) {
    core_free(ctx, box);
    core_free(ctx, sbox);
    core_free(ctx, sid);
    core_free(ctx, sel);
    core_free(ctx, r->plane);
    r->plane = NULL;
    return CDT3_ELIMIT;
  }
  for (uint32_t t = 0; t < ntri; t++) {
    box_of(xyz, tri + 3 * (size_t)t, 3, box + 6 * (size_t)t);
    plane_of(xyz, tri + 3 * (size_t)t, r->plane + t);
  }
  /* The grid holds the triangles that can be hit: all of them (validity), the
   * merged groups' (safety: tg[j] is the triangle of grid item j, tbox its
   * box); points, segments and all triangles are searched against it. */
  uint32_t nt = ntri, *tg = NULL;
  uint32_t *vs_start = NULL; /* the segments at each point */
  double *tbox = box;
  cdt3_status st = CDT3_OK;
  if (safety) {
    nt = 0;
    for (uint32_t t = 0; t < ntri; t++) nt += r->grouped[tri_fct[t]];
    tg = core_malloc(ctx, ((size_t)nt + 1) * sizeof(uint32_t));
    tbox = core_malloc(ctx, ((size_t)nt + 1) * 6 * sizeof(double));
    if (!tg || !tbox) st = CDT3_ELIMIT;
    for (uint32_t t = 0, j = 0; !st && t < ntri; t++)
      if (r->grouped[tri_fct[t]]) {
        memcpy(tbox + 6 * (size_t)j, box + 6 * (size_t)t, 6 * sizeof(double));
        tg[j++] = t;
      }
  }
  plc_grid g;
  memset(&g, 0, sizeof g);
  char w[300], sn[64], ln[32];
  if (!st && !nt) goto done;
  if (!st) st = plc_grid_build(ctx, tbox, nt, 8.0, &g);
  fc_visit v = {r, tg, NULL, UINT32_MAX, 0};
  if (!st) st = plc_grid_pairs(&g, tbox, xyz, pp->npoints, 1, 0, visit_point, &v);
  if (!st && v.best != UINT32_MAX && hit_derived(r, v.best_t, UINT32_MAX)) st = PLC_MERGE_UNSAFE;
  if (!st && v.best != UINT32_MAX) {
    uint32_t p = v.best, f = tri_name[v.best_t];
    st = core_error(ctx, CDT3_EINPUT, "%s: point %u lies on facet %u%s but is not one of its vertices",
                    plc_where(plc, plc_point_line(plc, p), w, sizeof w), p + base, f + base,
                    line_note(plc->facet_line[f], 1, ln, sizeof ln));
  }
  /* Segments. A segment s that is an edge of a triangle T1 of a facet it lies
   * on needs no search of its own: if s meets a triangle T2 of another facet
   * it does not lie on, then T1 and T2 meet outside their common vertices and
   * edges (found by the triangle search below), except when s is an edge of
   * T2 itself, which the edge lookup here finds. The other segments are
   * searched. In validity mode a hit anywhere is then reported as the full
   * search in query order would meet it first. */
  int edge_hit = 0;
  uint32_t nsel = 0;
  if (!st) { /* pp->seg is sorted: the segments whose lower end is p are vs_start[p] .. [p + 1] */
    vs_start = core_malloc(ctx, ((size_t)pp->npoints + 2) * sizeof(uint32_t));
    if (!vs_start) st = CDT3_ELIMIT;
  }
  if (!st) {
    for (uint32_t p = 0, k = 0; p <= pp->npoints; p++) {
      while (k < pp->nsegs && pp->seg[2 * (size_t)k] < p) k++;
      vs_start[p] = k;
    }
  }
  if (!st) {
    memset(sel, 1, pp->nsegs);
    for (uint32_t t = 0; t < ntri; t++) {
      const uint32_t *e = tri + 3 * (size_t)t;
      int in_grid = !safety || r->grouped[tri_fct[t]];
      for (int i = 0; i < 3; i++) {
        uint32_t a0 = e[i], a1 = e[(i + 1) % 3], sg = PLC_NONE;
        if (a0 > a1) a0 = a1, a1 = e[i];
        for (uint32_t k = vs_start[a0]; k < vs_start[a0 + 1]; k++)
          if (pp->seg[2 * (size_t)k + 1] == a1) sg = k;
        if (sg == PLC_NONE) continue;
        if (seg_on_facet(pp, sg, tri_fct[t])) {
          sel[sg] = 0;
        } else if (in_grid) {
          edge_hit = 1;
          if (safety) fc_hit(&v, sg, t, UINT32_MAX);
        }
      }
    }
    for (uint32_t sg = 0; sg < pp->nsegs; sg++)
      if (sel[sg]) {
        box_of(xyz, pp->seg + 2 * (size_t)sg, 2, sbox + 6 * (size_t)nsel);
        sid[nsel++] = sg;
      }
    v.sid = sid;
    st = plc_grid_pairs(&g, tbox, sbox, nsel, 0, 0, visit_segment, &v);
    v.sid = NULL;
  }
  fc_visit vt = {r, tg, NULL, UINT32_MAX, 0};
  if (!st && !safety && !edge_hit && v.best == UINT32_MAX)
    st = plc_grid_pairs(&g, tbox, box, ntri, 0, 1, visit_triangle, &vt);
  if (!st && !safety && (edge_hit || v.best != UINT32_MAX || vt.best != UINT32_MAX)) {
    /* invalid: the first segment hit of the full search, if any */
    for (uint32_t sg = 0; sg < pp->nsegs; sg++) box_of(xyz, pp->seg + 2 * (size_t)sg, 2, sbox + 6 * (size_t)sg);
    v.best = UINT32_MAX;
    st = plc_grid_pairs(&g, tbox, sbox, pp->nsegs, 0, 0, visit_segment, &v);
  }
  if (!st && !safety && v.best != UINT32_MAX && hit_derived(r, v.best_t, UINT32_MAX)) st = PLC_MERGE_UNSAFE;
  if (!st && v.best != UINT32_MAX) {
    uint32_t s = v.best, f = tri_name[v.best_t];
    seg_name(pp, s, sn, sizeof sn);
    plc_where(plc, pp->seg_line[s], w, sizeof w);
    if (pp->seg_fct_start[s + 1] > pp->seg_fct_start[s]) {
      /* A facet's boundary meets another facet: the facets intersect. */
      uint32_t f0 = facet_id(pp, pp->seg_fct[pp->seg_fct_start[s]]);
      st = core_error(ctx, CDT3_EINPUT,
                      "%s: facets %u and %u intersect (segment %s of facet %u crosses facet %u%s)", w,
                      f0 + base, f + base, sn, f0 + base, f + base,
                      line_note(plc->facet_line[f], 0, ln, sizeof ln));
    } else {
      st = core_error(ctx, CDT3_EINPUT, "%s: segment %s crosses facet %u%s", w, sn, f + base,
                      line_note(plc->facet_line[f], 1, ln, sizeof ln));
    }
  }
  if (!st && safety) st = plc_grid_pairs(&g, tbox, box, ntri, 0, 0, visit_triangle, &vt);
  v = vt;
  if (!st && !safety && v.best != UINT32_MAX && hit_derived(r, v.best, v.best_t)) st = PLC_MERGE_UNSAFE;
  if (!st && v.best != UINT32_MAX) {
    uint32_t f1 = tri_name[v.best], f2 = tri_name[v.best_t];
    if (f1 > f2) {
      uint32_t tmp = f1;
      f1 = f2, f2 = tmp;
    }
    st = core_error(ctx, CDT3_EINPUT, "%s: facets %u and %u intersect%s",
                    plc_where(plc, plc->facet_line[f1], w, sizeof w), f1 + base, f2 + base,
                    line_note(plc->facet_line[f2], 1, ln, sizeof ln));
  }
done:
  plc_grid_free(&g);
  if (tbox != box) core_free(ctx, tbox);
  core_free(ctx, box);
  core_free(ctx, sbox);
  core_free(ctx, sid);
  core_free(ctx, sel);
  core_free(ctx, vs_start);
  core_free(ctx, tg);
  core_free(ctx, r->plane);
  r->plane = NULL;
  return st;
}

cdt3_status plc_check_facets(const plc_prep *pp, uint32_t ntri, const uint32_t *tri,
                             const uint32_t *tri_fct) {
  cdt3_ctx *ctx = pp->ctx;
  const cdt3_plc *plc = pp->plc;
  double t0 = core_now();
  uint32_t nf = pp->nfacets, nm = 0, ngroups = 0;
  uint8_t *grouped = core_calloc(ctx, (size_t)nf + 1, 1);
  if (!grouped) return CDT3_ELIMIT;
  for (uint32_t m = 0; m < nf; m++) {
    grouped[m] = pp->fct_in_start[m + 1] - pp->fct_in_start[m] >= 2;
    ngroups += grouped[m];
  }
  /* Validity, on the input facets: the triangles of a group of triangle
   * members are those members (the merged facet's own triangulation is a
   * choice of the mesher, which the next pass audits), other facets' are
   * their triangulations. */
  size_t cap = (size_t)ntri;
  for (uint32_t m = 0; m < nf; m++)
    if (grouped[m] && triangle_group(pp, m)) cap += pp->fct_in_start[m + 1] - pp->fct_in_start[m];
  uint32_t *mt = core_malloc(ctx, (3 * cap + 3) * sizeof(uint32_t));
  uint32_t *mf = core_malloc(ctx, (cap + 1) * sizeof(uint32_t));
  uint32_t *mn = core_malloc(ctx, (cap + 1) * sizeof(uint32_t));
  cdt3_status st = mt && mf && mn ? CDT3_OK : CDT3_ELIMIT;
  for (uint32_t t = 0, m = 0; !st && m < nf; m++) { /* tri is in facet order */
    uint32_t t1 = t;
    while (t1 < ntri && tri_fct[t1] == m) t1++;
    if (grouped[m] && triangle_group(pp, m)) {
      for (uint32_t k = pp->fct_in_start[m]; k < pp->fct_in_start[m + 1]; k++) {
        uint32_t f = pp->fct_in[k];
        memcpy(mt + 3 * (size_t)nm, plc_poly_verts(plc, plc->facet_poly[f]), 3 * sizeof(uint32_t));
        mf[nm] = m, mn[nm++] = f;
      }
    } else {
      for (; t < t1; t++) {
        memcpy(mt + 3 * (size_t)nm, tri + 3 * (size_t)t, 3 * sizeof(uint32_t));
        mf[nm] = m, mn[nm++] = facet_id(pp, m);
      }
    }
    t = t1;
  }
  fc_pass r = {pp, nm, mt, mf, mn, grouped, NULL, 0, NULL};
  if (!st) st = facet_pass(&r);
  /* Safety of the merging: a merged facet's triangulation lies within the
   * merge tolerance of its members, so it may pass through a point, segment
   * or facet that the members miss (a nearly flat part's top and bottom
   * merged into two facets over one outline). Such groups are unsafe: the
   * caller merges again without them (PLC_MERGE_UNSAFE). */
  if (!st && ngroups) {
    for (uint32_t t = 0; t < ntri; t++) mn[t] = facet_id(pp, tri_fct[t]);
    fc_pass q = {pp, ntri, tri, tri_fct, mn, grouped, pp->unsafe, 0, NULL};
    st = facet_pass(&q);
    if (!st && q.nunsafe) st = PLC_MERGE_UNSAFE;
  }
  core_free(ctx, grouped);
  core_free(ctx, mt);
  core_free(ctx, mf);
  core_free(ctx, mn);
  core_log(ctx, 1, "validity: points, segments and %u facet triangles checked against the facets in %.3f s",
           nm, core_now() - t0);
  return st;
}

/* ------------------------------------------------------------ merge audit */

/* A merged facet is a union of input facets that are coplanar only within the
 * merge tolerance, and every later step (its 2D CDT, phase 3, cdt3-verify's
 * tiling check) treats it as one planar region in its projection. That is
 * sound only when the members tile that projection without overlap and no
 * other segment ending on two of its vertices runs through it: on nearly
 * invalid inputs (a folded sliver lying on a merged facet, a fan of
 * zero-area-ish triangles) both happen while the exact 3D checks pass, since
 * the parts miss each other by less than the tolerance. The audit finds such
 * members, exactly in the projection; they are then kept out of merging. */

/* Members of merged groups that are one triangle (the audit's unit). */
static int tri_member(const cdt3_plc *plc, uint32_t f) {
  return plc_facet_npolys(plc, f) == 1 && plc_poly_nverts(plc, plc->facet_poly[f]) == 3;
}

/* Interiors of projected triangles t1, t2 (both non-degenerate along ax, of
 * orientations s1, s2 there) meet: no edge line of either has the other
 * triangle on its closed outer side (separating axes of two convex polygons
 * in the plane). A corner of the other triangle that is an end of the edge
 * (the same point) is on the line, where orient2d is exactly 0. */
static int tri_overlap_2d(const double *const t1[3], const double *const t2[3], int ax, int s1, int s2) {
  for (int pass = 0; pass < 2; pass++) {
    const double *const *p = pass ? t2 : t1, *const *q = pass ? t1 : t2;
    int s = pass ? s2 : s1;
    for (int i = 0; i < 3; i++) {
      const double *a = p[i], *b = p[(i + 1) % 3];
      int outer = 1;
      for (int k = 0; k < 3 && outer; k++)
        outer = q[k] == a || q[k] == b || s * orient2_ax(a, b, q[k], ax) <= 0;
      if (outer) return 0;
    }
  }
  return 1;
}

/* The open segment ab meets the closed projected triangle t (non-degenerate
 * along ax); a and b are vertex ids, tv the triangle's ids. */
static int seg_meets_tri_2d(const double *xyz, uint32_t a, uint32_t b, const uint32_t *tv, int ax) {
#define X(id) (xyz + 3 * (size_t)(id))
  int ia = -1, ib = -1;
  for (int i = 0; i < 3; i++) {
    if (tv[i] == a) ia = i;
    if (tv[i] == b) ib = i;
  }
  if (ia >= 0 && ib >= 0) return 1;
  if (ia >= 0 || ib >= 0) { /* from a vertex: inside the closed wedge there (convexity) */
    int i = ia >= 0 ? ia : ib;
    const double *v = X(tv[i]), *w = X(ia >= 0 ? b : a);
    const double *q = X(tv[(i + 1) % 3]), *r = X(tv[(i + 2) % 3]);
    int s = orient2_ax(v, q, r, ax);
    return s * orient2_ax(v, q, w, ax) >= 0 && s * orient2_ax(v, w, r, ax) >= 0;
  }
  const double *p = X(a), *q = X(b), *t0 = X(tv[0]), *t1 = X(tv[1]), *t2 = X(tv[2]);
#undef X
  return point_in_tri_2d(p, t0, t1, t2, ax) || point_in_tri_2d(q, t0, t1, t2, ax) ||
         seg_seg_2d(p, q, t0, t1, ax) || seg_seg_2d(p, q, t1, t2, ax) || seg_seg_2d(p, q, t2, t0, ax);
}

static int cmp_u64(const void *pa, const void *pb) {
  uint64_t a = *(const uint64_t *)pa, b = *(const uint64_t *)pb;
  return (a > b) - (a < b);
}

/* keep[f] = 1 for a member newly found unsafe; counts them. */
static void audit_keep(uint8_t *keep, uint32_t f, uint32_t *nnew, uint32_t *first) {
  if (keep[f]) return;
  keep[f] = 1;
  if (*nnew == 0 || f < *first) *first = f;
  (*nnew)++;
}

cdt3_status plc_merge_audit(const plc_prep *pp, uint32_t nseg, const uint32_t *ab,
                            const uint8_t *removed, const uint32_t *sin_start, const uint32_t *sin,
                            const uint32_t *group, uint8_t *keep, uint32_t *nnew) {
  cdt3_ctx *ctx = pp->ctx;
  const cdt3_plc *plc = pp->plc;
  const double *xyz = plc->xyz;
  const uint32_t *rep = pp->rep;
  uint32_t nf = plc->nfacets, first = 0;
  *nnew = 0;
  uint32_t *cnt = core_calloc(ctx, (size_t)nf + 1, sizeof(uint32_t));
  uint32_t *mem = core_malloc(ctx, ((size_t)nf + 1) * sizeof(uint32_t));
  int8_t *axis = core_malloc(ctx, (size_t)nf + 1);
  double *box = core_malloc(ctx, ((size_t)nf + 1) * 6 * sizeof(double));
  uint32_t *tid = core_malloc(ctx, ((size_t)nf + 1) * sizeof(uint32_t));
  uint8_t *poly = core_malloc(ctx, (size_t)nf + 1);
  int8_t *tsgn = core_malloc(ctx, (size_t)nf + 1); /* a triangle member's orientation in its projection */
  uint64_t *vg = NULL;
  cdt3_status st = CDT3_OK;
  if (!cnt || !mem || !axis || !box || !tid || !poly || !tsgn) {
    st = CDT3_ELIMIT;
    goto out;
  }
  /* members of each group (CSR by root, ascending) */
  for (uint32_t f = 0; f < nf; f++) cnt[group[f] + 1]++;
  for (uint32_t f = 0; f < nf; f++) cnt[f + 1] += cnt[f];
  for (uint32_t f = 0; f < nf; f++) mem[cnt[group[f]]++] = f;
  for (uint32_t f = nf; f > 0; f--) cnt[f] = cnt[f - 1];
  cnt[0] = 0;
  /* projection of each merged group: largest component of its summed Newell
   * normal (doubles: this only picks the plane, every test in it is exact) */
  for (uint32_t r = 0; r < nf; r++) {
    axis[r] = -1;
    if (group[r] != r || cnt[r + 1] - cnt[r] < 2) continue;
    double n[3] = {0, 0, 0};
    for (uint32_t k = cnt[r]; k < cnt[r + 1]; k++) {
      uint32_t f = mem[k];
      for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++) {
        uint32_t m = plc_poly_nverts(plc, p);
        const uint32_t *v = plc_poly_verts(plc, p);
        double q[3] = {0, 0, 0};
        for (uint32_t i = 0; m >= 3 && i < m; i++) {
          const double *x = xyz + 3 * (size_t)rep[v[i]], *y = xyz + 3 * (size_t)rep[v[(i + 1) % m]];
          for (int d = 0; d < 3; d++) {
            int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
            q[d] += (x[d1] - y[d1]) * (x[d2] + y[d2]);
          }
        }
        double dot = q[0] * n[0] + q[1] * n[1] + q[2] * n[2];
        for (int d = 0; d < 3; d++) n[d] += dot < 0 ? -q[d] : q[d];
      }
    }
    int k = 0;
    for (int d = 1; d < 3; d++)
      if (fabs(n[d]) > fabs(n[k])) k = d;
    axis[r] = (int8_t)k;
  }
  /* triangle members: degenerate in the projection (a sliver standing on
   * its edge) are unsafe; the others get a 2D box (dropped coordinate 0).
   * Polygon members get the 2D box of all their vertices (poly[i] = 1): the
   * segment test of part 2 takes that box for the polygon, which can only
   * undo a merge too many, never keep an unsafe one. */
  uint32_t nt = 0;
  for (uint32_t f = 0; f < nf; f++) {
    int ax = axis[group[f]];
    if (ax < 0) continue;
    if (!tri_member(plc, f)) {
      double *bx = box + 6 * (size_t)nt;
      int any = 0;
      for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++)
        for (uint32_t i = 0; i < plc_poly_nverts(plc, p); i++) {
          const double *x = xyz + 3 * (size_t)rep[plc_poly_verts(plc, p)[i]];
          for (int d = 0; d < 3; d++) {
            if (!any || x[d] < bx[d]) bx[d] = x[d];
            if (!any || x[d] > bx[3 + d]) bx[3 + d] = x[d];
          }
          any = 1;
        }
      if (!any) continue;
      bx[ax] = bx[3 + ax] = 0;
      poly[nt] = 1;
      tid[nt++] = f;
      continue;
    }
    const uint32_t *v = plc_poly_verts(plc, plc->facet_poly[f]);
    uint32_t tv[3] = {rep[v[0]], rep[v[1]], rep[v[2]]};
    int sg = orient2_ax(xyz + 3 * (size_t)tv[0], xyz + 3 * (size_t)tv[1], xyz + 3 * (size_t)tv[2], ax);
    if (!sg) {
      audit_keep(keep, f, nnew, &first);
      continue;
    }
    tsgn[nt] = (int8_t)sg;
    box_of(xyz, tv, 3, box + 6 * (size_t)nt);
    box[6 * (size_t)nt + ax] = box[6 * (size_t)nt + 3 + ax] = 0;
    poly[nt] = 0;
    tid[nt++] = f;
  }
  /* 1. two members of one group overlapping in its projection (a fold) */
  plc_grid g;
  memset(&g, 0, sizeof g);
  uint32_t *ilo = NULL;
  if (nt) st = plc_grid_build(ctx, box, nt, 8.0, &g);
  if (nt && !st && !(ilo = item_lows(ctx, &g, box, nt))) st = CDT3_ELIMIT;
  for (uint32_t i = 0; !st && i < nt; i++) {
    if (poly[i]) continue; /* pairs of triangle members j > i only */
    uint32_t lo[3], hi[3], fi = tid[i];
    const double *bi = box + 6 * (size_t)i;
    plc_grid_range(&g, bi, lo, hi);
    for (uint32_t z = lo[2]; z <= hi[2]; z++)
      for (uint32_t y = lo[1]; y <= hi[1]; y++)
        for (uint32_t x = lo[0]; x <= hi[0]; x++) {
          uint32_t c = plc_grid_cell(&g, x, y, z);
          for (uint32_t k = items_after(&g, c, i); k < g.cell_start[c + 1]; k++) {
            uint32_t j = g.item[k], fj = tid[j];
            const double *bj = box + 6 * (size_t)j;
            if (poly[j] || group[fj] != group[fi] || !box_overlap(bi, bj) ||
                !first_cell(lo, ilo + 3 * (size_t)j, x, y, z))
              continue;
            const uint32_t *vi = plc_poly_verts(plc, plc->facet_poly[fi]);
            const uint32_t *vj = plc_poly_verts(plc, plc->facet_poly[fj]);
            const double *t1[3], *t2[3];
            for (int q = 0; q < 3; q++) {
              t1[q] = xyz + 3 * (size_t)rep[vi[q]];
              t2[q] = xyz + 3 * (size_t)rep[vj[q]];
            }
            if (tri_overlap_2d(t1, t2, axis[group[fi]], tsgn[i], tsgn[j])) {
              audit_keep(keep, fi, nnew, &first);
              audit_keep(keep, fj, nnew, &first);
            }
          }
        }
  }
  /* 2. a segment not on a group but ending on two of its vertices that runs
   * through it in the projection (cdt3-verify would take it as a constraint
   * inside the facet; the mesher does not): its projected box against the
   * grid of the group's triangles */
  size_t nvg = 0, capvg = 0;
  for (uint32_t f = 0; !st && nt && f < nf; f++) {
    if (axis[group[f]] < 0) continue;
    for (uint32_t p = plc->facet_poly[f]; !st && p < plc->facet_poly[f + 1]; p++)
      for (uint32_t i = 0; i < plc_poly_nverts(plc, p); i++) {
        if (core_grow(ctx, (void **)&vg, &capvg, nvg + 1, sizeof *vg)) {
          st = CDT3_ELIMIT;
          break;
        }
        vg[nvg++] = (uint64_t)rep[plc_poly_verts(plc, p)[i]] << 32 | group[f];
      }
  }
  if (!st && nvg) { /* ascending (equal keys are equal records: any sort gives these bits) */
    uint32_t *perm = core_malloc(ctx, nvg * sizeof(uint32_t));
    uint64_t *sorted = core_malloc(ctx, nvg * sizeof(uint64_t));
    if (!perm || !sorted) st = CDT3_ELIMIT;
    for (size_t i = 0; !st && i < nvg; i++) perm[i] = (uint32_t)i;
    if (!st) st = core_sort_perm(ctx, vg, perm, nvg);
    for (size_t i = 0; !st && i < nvg; i++) sorted[i] = vg[perm[i]];
    if (!st) {
      core_free(ctx, vg);
      vg = sorted, sorted = NULL;
    }
    core_free(ctx, perm);
    core_free(ctx, sorted);
  }
  for (uint32_t s = 0; !st && s < nseg && nvg; s++) {
    if (removed[s]) continue;
    uint32_t a = ab[2 * (size_t)s], b = ab[2 * (size_t)s + 1];
    /* groups of a: the run of keys a << 32 | * */
    size_t lo = 0, hi = nvg;
    while (lo < hi) {
      size_t mid = lo + (hi - lo) / 2;
      if (vg[mid] >> 32 < a)
        lo = mid + 1;
      else
        hi = mid;
    }
    for (size_t k = lo; k < nvg && vg[k] >> 32 == a; k++) {
      if (k > lo && vg[k] == vg[k - 1]) continue;
      uint32_t r = (uint32_t)vg[k];
      uint64_t key = (uint64_t)b << 32 | r;
      if (!bsearch(&key, vg, nvg, sizeof *vg, cmp_u64)) continue;
      int own = 0;
      for (uint32_t q = sin_start[s]; q < sin_start[s + 1] && !own; q++) own = group[sin[q]] == r;
      if (own) continue;
      int ax = axis[r], hit = 0;
      uint32_t e[2] = {a, b}, clo[3], chi[3];
      double bs[6];
      box_of(xyz, e, 2, bs);
      bs[ax] = bs[3 + ax] = 0;
      plc_grid_range(&g, bs, clo, chi);
      for (uint32_t z = clo[2]; z <= chi[2]; z++)
        for (uint32_t y = clo[1]; y <= chi[1]; y++)
          for (uint32_t x = clo[0]; x <= chi[0]; x++) {
            uint32_t c = plc_grid_cell(&g, x, y, z);
            for (uint32_t q = g.cell_start[c]; q < g.cell_start[c + 1]; q++) {
              uint32_t j = g.item[q], f = tid[j];
              if (group[f] != r || !box_overlap(bs, box + 6 * (size_t)j)) continue;
              if (poly[j]) {
                hit = 1, audit_keep(keep, f, nnew, &first);
                continue;
              }
              const uint32_t *v = plc_poly_verts(plc, plc->facet_poly[f]);
              uint32_t tv[3] = {rep[v[0]], rep[v[1]], rep[v[2]]};
              if (seg_meets_tri_2d(xyz, a, b, tv, ax)) hit = 1, audit_keep(keep, f, nnew, &first);
            }
          }
      /* the members holding a or b go too, so that no remaining part of the
       * group has both ends of the segment */
      for (uint32_t q = cnt[r]; hit && q < cnt[r + 1]; q++) {
        uint32_t f = mem[q];
        for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++)
          for (uint32_t i = 0; i < plc_poly_nverts(plc, p); i++) {
            uint32_t x = rep[plc_poly_verts(plc, p)[i]];
            if (x == a || x == b) audit_keep(keep, f, nnew, &first);
          }
      }
    }
  }
  if (nt) plc_grid_free(&g);
  core_free(ctx, ilo);
  if (!st && *nnew) {
    char w[300];
    core_log(ctx, 0,
             "%s: facet %u and %u other%s not merged: merged with nearly coplanar neighbours they "
             "would overlap another facet or segment in projection",
             plc_where(plc, plc->facet_line[first], w, sizeof w), first + plc->firstnumber,
             *nnew - 1, *nnew == 2 ? "" : "s");
  }
out:
  core_free(ctx, cnt);
  core_free(ctx, mem);
  core_free(ctx, axis);
  core_free(ctx, box);
  core_free(ctx, tid);
  core_free(ctx, poly);
  core_free(ctx, tsgn);
  core_free(ctx, vg);
  return st;
}
