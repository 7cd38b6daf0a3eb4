/* vf_angle.c -- the dihedral-angle merge criterion (see vf_angle.h). */
#include "vf_angle.h"

#include "vf_geom.h"
#include "vf_region.h"
#include "vf_util.h"

#include <gmp.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int vf_angle_init(vf_angle *A, vf_state *st, double deg) {
  const vf_plc *p = st->plc;
  memset(A, 0, sizeof *A);
  A->st = st;
  A->deg = deg;
  uint32_t nf = p->nfacets, ne = p->sfoff[p->nsegs];
  A->fsoff = vf_zalloc((size_t)nf + 1, sizeof(uint32_t));
  A->fseg = vf_alloc((size_t)ne + 1, sizeof(uint32_t));
  A->side = vf_alloc((size_t)ne + 1, 1);
  A->tn = vf_alloc(4 * (size_t)nf + 1, sizeof(double));
  A->tn_state = vf_zalloc((size_t)nf + 1, 1);
  if (!A->fsoff || !A->fseg || !A->side || !A->tn || !A->tn_state) return -1;
  for (uint32_t k = 0; k < ne; k++) A->side[k] = 2;
  for (uint32_t s = 0; s < p->nsegs; s++)
    for (uint32_t k = p->sfoff[s]; k < p->sfoff[s + 1]; k++) A->fsoff[p->sf[k] + 1]++;
  for (uint32_t f = 0; f < nf; f++) A->fsoff[f + 1] += A->fsoff[f];
  uint32_t *fill = vf_alloc((size_t)nf + 1, sizeof(uint32_t));
  if (!fill) return -1;
  memcpy(fill, A->fsoff, ((size_t)nf + 1) * sizeof(uint32_t));
  for (uint32_t s = 0; s < p->nsegs; s++)
    for (uint32_t k = p->sfoff[s]; k < p->sfoff[s + 1]; k++) A->fseg[fill[p->sf[k]]++] = s;
  free(fill);
  return 0;
}

void vf_angle_free(vf_angle *A) {
  free(A->fsoff);
  free(A->fseg);
  free(A->side);
  free(A->tn);
  free(A->tn_state);
  memset(A, 0, sizeof *A);
}

/* Facet f's Newell normal in doubles (polygons' signs agreeing with the
 * first of largest norm); 0 when it is tiny against its coordinates (no
 * trustworthy direction). */
static int newell_d(const vf_plc *p, uint32_t f, double out[3]) {
  double best = -1, bn[3] = {0, 0, 0}, scale = 0;
  out[0] = out[1] = out[2] = 0;
  for (int pass = 0; pass < 2; pass++)
    for (uint32_t q = p->fpoly[f]; q < p->fpoly[f + 1]; q++) {
      uint32_t n = p->pvert[q + 1] - p->pvert[q];
      if (n < 3) continue;
      const uint32_t *v = p->vert + p->pvert[q];
      const double *o = p->xyz + 3 * (size_t)v[0];
      double c[3] = {0, 0, 0};
      for (uint32_t i = 1; i + 1 < n; i++) {
        const double *a = p->xyz + 3 * (size_t)v[i], *b = p->xyz + 3 * (size_t)v[i + 1];
        double x[3] = {a[0] - o[0], a[1] - o[1], a[2] - o[2]};
        double y[3] = {b[0] - o[0], b[1] - o[1], b[2] - o[2]};
        c[0] += x[1] * y[2] - x[2] * y[1];
        c[1] += x[2] * y[0] - x[0] * y[2];
        c[2] += x[0] * y[1] - x[1] * y[0];
        double m = fabs(x[0]) + fabs(x[1]) + fabs(x[2]) + fabs(y[0]) + fabs(y[1]) + fabs(y[2]);
        scale += m * m;
      }
      double nn = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
      if (pass == 0) {
        if (nn > best) {
          best = nn;
          memcpy(bn, c, sizeof bn);
        }
      } else {
        double sg = c[0] * bn[0] + c[1] * bn[1] + c[2] * bn[2] >= 0 ? 1 : -1;
        for (int k = 0; k < 3; k++) out[k] += sg * c[k];
      }
    }
  double nn = out[0] * out[0] + out[1] * out[1] + out[2] * out[2];
  return nn > 1e-12 * scale * scale / 4 && nn > 0;
}

/* Fills A->side for every segment of facet f: one region build of f alone
 * on the coordinate plane of its Newell normal's largest component k.
 * 0 ok (sides 0 when the region is ill-defined), -1 oom. */
static int facet_sides(vf_angle *A, uint32_t f, mpq_t n[3]) {
  vf_state *st = A->st;
  const vf_plc *p = st->plc;
  int k = vf_major_axis(n), ax = (k + 1) % 3, ay = (k + 2) % 3;
  uint32_t ns = A->fsoff[f + 1] - A->fsoff[f], nh = p->fhole[f + 1] - p->fhole[f];
  uint32_t *sg = vf_alloc(2 * (size_t)ns + 1, sizeof(uint32_t));
  uint8_t *inl = vf_alloc((size_t)ns + 1, 1), *inr = vf_alloc((size_t)ns + 1, 1);
  int rc = -1;
  if (!sg || !inl || !inr) goto out;
  for (uint32_t i = 0; i < ns; i++) {
    uint32_t s = A->fseg[A->fsoff[f] + i];
    sg[2 * i] = st->plc2mesh[p->seg[2 * s]];
    sg[2 * i + 1] = st->plc2mesh[p->seg[2 * s + 1]];
  }
  vf_region rg;
  char msg[400];
  int brc = vf_region_build(&rg, &st->num, st->mesh, ax, ay, ns, sg, nh,
                            p->fhole_xyz + 3 * (size_t)p->fhole[f], inl, inr, msg, sizeof msg);
  vf_region_free(&rg);
  if (brc < 0) goto out;
  for (uint32_t i = 0; i < ns; i++) {
    uint32_t s = A->fseg[A->fsoff[f] + i];
    int8_t sd = 0;
    if (brc == 0 && inl[i] != inr[i]) sd = inl[i] ? 1 : -1;
    for (uint32_t q = p->sfoff[s]; q < p->sfoff[s + 1]; q++)
      if (p->sf[q] == f) A->side[q] = sd;
  }
  rc = 0;
out:
  free(sg);
  free(inl);
  free(inr);
  return rc;
}

/* u = +-n x (b - a), the direction into facet f at segment s (entry q of sf):
 * signed so that its projection points to f's side in f's projection plane
 * (n's k-component made positive: then n x (b - a) projects to the left of
 * a -> b). 1 ok, 0 no side (u unset), -1 oom. */
static int into_facet(vf_angle *A, uint32_t s, uint32_t q, mpq_t u[3]) {
  vf_state *st = A->st;
  const vf_plc *p = st->plc;
  uint32_t f = p->sf[q];
  mpq_t n[3], e[3], t;
  for (int d = 0; d < 3; d++) {
    mpq_init(n[d]);
    mpq_init(e[d]);
  }
  mpq_init(t);
  int rc = vf_facet_normal(st, f, n) ? -1 : 1;
  if (A->side[q] == 2 && facet_sides(A, f, n)) rc = -1;
  if (rc == 1 && A->side[q] == 0) rc = 0;
  if (rc == 1) {
    const double *a = p->xyz + 3 * (size_t)p->seg[2 * s], *b = p->xyz + 3 * (size_t)p->seg[2 * s + 1];
    for (int d = 0; d < 3; d++) {
      mpq_set_d(e[d], b[d]);
      mpq_set_d(t, a[d]);
      mpq_sub(e[d], e[d], t);
    }
    int sg = mpq_sgn(n[vf_major_axis(n)]) * A->side[q];
    for (int d = 0; d < 3; d++) {
      int i = (d + 1) % 3, j = (d + 2) % 3;
      mpq_mul(u[d], n[i], e[j]);
      mpq_mul(t, n[j], e[i]);
      mpq_sub(u[d], u[d], t);
      if (sg < 0) mpq_neg(u[d], u[d]);
    }
  }
  for (int d = 0; d < 3; d++) {
    mpq_clear(n[d]);
    mpq_clear(e[d]);
  }
  mpq_clear(t);
  return rc;
}

/* Facet f's normal n' = (b - a) x (c - a) in doubles when f is a triangle
 * (one polygon, 3 vertices, no holes) with PLC points pa and pb among its
 * vertices (then n' is at 0..2 of the result), and at 3 r with
 * |n - n'| <= r |n'| for the exact normal n (each component errs by at most
 * 2^-51 (|t1| + |t2|), Shewchuk's orient2d bound); NULL when f is no such
 * triangle or the bound is not below 1e-3. Remembered per facet. Only for
 * coordinates in vf_num's filter range. */
static const double *tri_normal(vf_angle *A, uint32_t f, uint32_t pa, uint32_t pb) {
  const vf_plc *p = A->st->plc;
  if (p->fpoly[f + 1] - p->fpoly[f] != 1 || p->fhole[f + 1] != p->fhole[f]) return NULL;
  uint32_t q = p->fpoly[f];
  if (p->pvert[q + 1] - p->pvert[q] != 3) return NULL;
  const uint32_t *v = p->vert + p->pvert[q];
  int ha = 0, hb = 0;
  for (int i = 0; i < 3; i++) {
    ha |= v[i] == pa;
    hb |= v[i] == pb;
  }
  if (!ha || !hb) return NULL;
  double *n = A->tn + 4 * (size_t)f;
  if (A->tn_state[f] == 0) {
    const double *o = p->xyz + 3 * (size_t)v[0], *a = p->xyz + 3 * (size_t)v[1],
                 *b = p->xyz + 3 * (size_t)v[2];
    double e[3];
    vf_tri_cross_d(o, a, b, n, e);
    double E = e[0] + e[1] + e[2];
    double N = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    n[3] = N > 0 ? E / N * (1 + 1e-9) : INFINITY;
    A->tn_state[f] = n[3] <= 1e-3 ? 1 : 2;
  }
  return A->tn_state[f] == 1 ? n : NULL;
}

/* +1 when (pa, pb, third vertex) is an even permutation of triangle facet
 * f's vertices, else -1: then (n x (pb - pa)) points into f for its normal
 * n = (v1 - v0) x (v2 - v0) times this sign, since (n x e) . (c - pa) =
 * n . (e x (c - pa)) and e x (c - pa) = +-n. */
static int tri_turn(const vf_plc *p, uint32_t f, uint32_t pa, uint32_t pb) {
  const uint32_t *v = p->vert + p->pvert[p->fpoly[f]];
  int ia = v[0] == pa ? 0 : v[1] == pa ? 1 : 2, ib = v[0] == pb ? 0 : v[1] == pb ? 1 : 2;
  return ib == (ia + 1) % 3 ? 1 : -1;
}

/* Decides segment s between two triangle facets in doubles when it can: 0 no
 * mergeable pair, 1 mergeable (*dev set), -1 for the exact test. The exact
 * test's directions into the facets are u = t_f n_f x e and v = t_g n_g x e
 * (t from tri_turn; for a triangle, its region's side of the segment is the
 * side of its third vertex), and n_f . e = n_g . e = 0, so u . v =
 * t_f t_g (n_f . n_g) |e|^2 and cos(u, v) = t_f t_g cos(n_f, n_g). It accepts
 * when u . v < 0 and (u . v)^2 >= c^2 |u|^2 |v|^2, c the double cos(DEG).
 * With the computed normals n' (directions within asin(r) <= 2r of the exact
 * ones), cos(n_f, n_g) is within 2 (r_f + r_g) of cos(n_f', n_g'); 1e-14
 * covers the rounding of the dot product, the norms and this bound. */
static int tri_decide(vf_angle *A, uint32_t s, double *dev) {
  const vf_plc *p = A->st->plc;
  if (!A->st->num.filter_ok) return -1;
  uint32_t pa = p->seg[2 * s], pb = p->seg[2 * s + 1];
  uint32_t f = p->sf[p->sfoff[s]], g = p->sf[p->sfoff[s] + 1];
  const double *nf = tri_normal(A, f, pa, pb);
  const double *ng = nf ? tri_normal(A, g, pa, pb) : NULL;
  if (!ng) return -1;
  double c = fabs(cos(A->deg * (3.14159265358979323846 / 180.0)));
  double err = 2 * (nf[3] + ng[3]) + 1e-14;
  double d = nf[0] * ng[0] + nf[1] * ng[1] + nf[2] * ng[2];
  double l = sqrt((nf[0] * nf[0] + nf[1] * nf[1] + nf[2] * nf[2]) *
                  (ng[0] * ng[0] + ng[1] * ng[1] + ng[2] * ng[2]));
  double cuv = tri_turn(p, f, pa, pb) * tri_turn(p, g, pa, pb) * (d / l);
  if (fabs(cuv) < c - err) return 0; /* as the exact test: |cos(u, v)| < c */
  if (!(fabs(cuv) > err)) return -1; /* the sign of u . v is not certain */
  if (cuv > 0) return 0;             /* a fold: u . v > 0 */
  if (-cuv - err < c) return -1;
  /* the deviation from flat: the angle between t_f n_f and -t_g n_g (the
   * map n -> n x e keeps angles between normals orthogonal to e), as
   * atan2(|n_f x n_g|, |n_f . n_g|) for its accuracy at small angles */
  double x[3];
  for (int k = 0; k < 3; k++) {
    int i = (k + 1) % 3, j = (k + 2) % 3;
    x[k] = nf[i] * ng[j] - nf[j] * ng[i];
  }
  *dev = atan2(sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), fabs(d)) *
         (180.0 / 3.14159265358979323846);
  return 1;
}

static void dot3(mpq_t out, mpq_t x[3], mpq_t y[3]) {
  mpq_t t;
  mpq_init(t);
  mpq_mul(out, x[0], y[0]);
  mpq_mul(t, x[1], y[1]);
  mpq_add(out, out, t);
  mpq_mul(t, x[2], y[2]);
  mpq_add(out, out, t);
  mpq_clear(t);
}

int vf_angle_mergeable(vf_angle *A, uint32_t s, double *dev) {
  const vf_plc *p = A->st->plc;
  *dev = INFINITY;
  if (p->seg_explicit[s] || p->sfoff[s + 1] - p->sfoff[s] != 2) return 0;
  int td = tri_decide(A, s, dev);
  if (td >= 0) return td;
  /* a fold or a flat pair has (anti)parallel normals: facets whose double
   * Newell normals are farther than twice DEG (and 1e-6 rad) from that are
   * no pair to merge; this only ever refuses, and exactly where the exact
   * test would too (normals from doubles err by far less) */
  double nf[3], ng[3];
  if (newell_d(p, p->sf[p->sfoff[s]], nf) && newell_d(p, p->sf[p->sfoff[s] + 1], ng)) {
    double d = nf[0] * ng[0] + nf[1] * ng[1] + nf[2] * ng[2];
    double l = sqrt((nf[0] * nf[0] + nf[1] * nf[1] + nf[2] * nf[2]) *
                    (ng[0] * ng[0] + ng[1] * ng[1] + ng[2] * ng[2]));
    double lim = 2 * A->deg * (3.14159265358979323846 / 180.0) + 1e-6;
    if (lim < 1.5 && fabs(d) < cos(lim) * l) return 0;
  }
  mpq_t u[3], v[3], uv, uu, vv, c2;
  for (int d = 0; d < 3; d++) {
    mpq_init(u[d]);
    mpq_init(v[d]);
  }
  mpq_inits(uv, uu, vv, c2, NULL);
  int ok = 0;
  int r1 = into_facet(A, s, p->sfoff[s], u);
  int r2 = r1 == 1 ? into_facet(A, s, p->sfoff[s] + 1, v) : 0;
  if (r1 < 0 || r2 < 0) {
    ok = -1;
  } else if (r1 == 1 && r2 == 1) {
    dot3(uv, u, v);
    dot3(uu, u, u);
    dot3(vv, v, v);
    /* the angle between u and v is the dihedral angle; flat is 180: the
     * deviation is the angle between u and -v, atan2(|u x v|, -u . v)
     * (accurate also where it is tiny, unlike an arccosine near 1) */
    mpq_t w[3];
    vf_q3_init(w);
    vf_q3_cross(w, u, v);
    dot3(c2, w, w);
    *dev = atan2(sqrt(mpq_get_d(c2)), -mpq_get_d(uv)) * (180.0 / 3.14159265358979323846);
    vf_q3_clear(w);
    if (mpq_sgn(uv) < 0 && mpq_sgn(uu) > 0 && mpq_sgn(vv) > 0) {
      double c = cos(A->deg * (3.14159265358979323846 / 180.0));
      mpq_set_d(c2, c);
      mpq_mul(c2, c2, c2);
      mpq_mul(c2, c2, uu);
      mpq_mul(c2, c2, vv);
      mpq_mul(uv, uv, uv);
      ok = mpq_cmp(uv, c2) >= 0;
    }
  }
  for (int d = 0; d < 3; d++) {
    mpq_clear(u[d]);
    mpq_clear(v[d]);
  }
  mpq_clears(uv, uu, vv, c2, NULL);
  return ok;
}
