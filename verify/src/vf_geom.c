/* vf_geom.c -- exact rational measures (see vf_geom.h). */
#include "vf_geom.h"

#include "vf_num.h"
#include "vf_util.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void vf_q3_sub(mpq_t out[3], const double *x, const double *y) {
  mpq_t t;
  mpq_init(t);
  for (int k = 0; k < 3; k++) {
    mpq_set_d(out[k], x[k]);
    mpq_set_d(t, y[k]);
    mpq_sub(out[k], out[k], t);
  }
  mpq_clear(t);
}

void vf_q3_dot(mpq_t out, mpq_t a[3], mpq_t b[3]) {
  mpq_t t;
  mpq_init(t);
  mpq_mul(out, a[0], b[0]);
  mpq_mul(t, a[1], b[1]);
  mpq_add(out, out, t);
  mpq_mul(t, a[2], b[2]);
  mpq_add(out, out, t);
  mpq_clear(t);
}

void vf_q3_cross(mpq_t out[3], mpq_t a[3], mpq_t b[3]) {
  mpq_t t;
  mpq_init(t);
  for (int k = 0; k < 3; k++) {
    int i = (k + 1) % 3, j = (k + 2) % 3;
    mpq_mul(out[k], a[i], b[j]);
    mpq_mul(t, a[j], b[i]);
    mpq_sub(out[k], out[k], t);
  }
  mpq_clear(t);
}

void vf_q3_init(mpq_t v[3]) {
  for (int k = 0; k < 3; k++) mpq_init(v[k]);
}
void vf_q3_clear(mpq_t v[3]) {
  for (int k = 0; k < 3; k++) mpq_clear(v[k]);
}

/* The common exponent of the 3n coordinates of points p[0..n) (vf_num_emin's). */
static int pts_emin(const double *const *p, int n) {
  const double *v[9];
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) v[3 * i + k] = p[i] + k;
  return vf_num_emin(v, 3 * n);
}

/* q = z 2^sh exactly (sh may be negative). */
static void q_of_z(mpq_t q, const mpz_t z, long sh) {
  mpq_set_z(q, z);
  if (sh >= 0)
    mpq_mul_2exp(q, q, (mp_bitcnt_t)sh);
  else
    mpq_div_2exp(q, q, (mp_bitcnt_t)-sh);
}

/* d = y - x in units of 2^emin. */
static void z3_sub(mpz_t d[3], const double *y, const double *x, int emin, mpz_t t) {
  for (int k = 0; k < 3; k++) {
    vf_num_mpz(d[k], y[k], emin);
    vf_num_mpz(t, x[k], emin);
    mpz_sub(d[k], d[k], t);
  }
}

static void z3_dot(mpz_t out, mpz_t a[3], mpz_t b[3]) {
  mpz_mul(out, a[0], b[0]);
  mpz_addmul(out, a[1], b[1]);
  mpz_addmul(out, a[2], b[2]);
}

/* Both in integers on the coordinates scaled by their common power of two
 * (exact), converted to rationals at the end: the same values as rational
 * arithmetic on the doubles gives. */
void vf_seg_len2(const double *a, const double *b, mpq_t out) {
  const double *p[2] = {a, b};
  int e = pts_emin(p, 2);
  mpz_t d[3], t;
  mpz_inits(d[0], d[1], d[2], t, NULL);
  z3_sub(d, b, a, e, t);
  z3_dot(t, d, d);
  q_of_z(out, t, 2 * (long)e);
  mpz_clears(d[0], d[1], d[2], t, NULL);
}

int vf_seg_locate(const double *a, const double *b, const double *w, double tol, mpq_t num,
                  double *dist) {
  const double *p[3] = {a, b, w};
  int e = pts_emin(p, 3);
  mpz_t ab[3], aw[3], cr[3], t;
  for (int k = 0; k < 3; k++) mpz_inits(ab[k], aw[k], cr[k], NULL);
  mpz_init(t);
  z3_sub(ab, b, a, e, t);
  z3_sub(aw, w, a, e, t);
  z3_dot(t, aw, ab);
  q_of_z(num, t, 2 * (long)e);
  for (int k = 0; k < 3; k++) { /* aw x ab */
    int i = (k + 1) % 3, j = (k + 2) % 3;
    mpz_mul(cr[k], aw[i], ab[j]);
    mpz_submul(cr[k], aw[j], ab[i]);
  }
  mpq_t c2, l2, t2;
  mpq_inits(c2, l2, t2, NULL);
  z3_dot(t, cr, cr);
  q_of_z(c2, t, 4 * (long)e);
  z3_dot(t, ab, ab);
  q_of_z(l2, t, 2 * (long)e);
  mpq_set_d(t2, tol);
  mpq_mul(t2, t2, t2);
  mpq_mul(t2, t2, l2);
  int ok = mpq_cmp(c2, t2) <= 0;
  mpq_div(c2, c2, l2);
  *dist = sqrt(mpq_get_d(c2));
  for (int k = 0; k < 3; k++) mpz_clears(ab[k], aw[k], cr[k], NULL);
  mpz_clear(t);
  mpq_clears(c2, l2, t2, NULL);
  return ok;
}

/* Smallest binary exponent of the last mantissa bit of polygon q's nonzero
 * coordinates (INT_MAX when it has fewer than 3 vertices or only zeros). */
static int poly_emin(const vf_plc *p, uint32_t q) {
  uint32_t k = p->pvert[q + 1] - p->pvert[q];
  const uint32_t *v = p->vert + p->pvert[q];
  int emin = INT_MAX;
  if (k < 3) return emin;
  for (uint32_t i = 0; i < k; i++)
    for (int c = 0; c < 3; c++) {
      double x = p->xyz[3 * (size_t)v[i] + (size_t)c];
      if (x == 0.0) continue;
      int e;
      (void)frexp(x, &e);
      if (e - DBL_MANT_DIG < emin) emin = e - DBL_MANT_DIG;
    }
  return emin;
}

static int facet_emin(const vf_plc *p, uint32_t f) {
  int emin = INT_MAX;
  for (uint32_t q = p->fpoly[f]; q < p->fpoly[f + 1]; q++) {
    int e = poly_emin(p, q);
    if (e < emin) emin = e;
  }
  return emin;
}

/* Scratch of the integer Newell sums. */
typedef struct nz {
  mpz_t d, s, t, best[3], cur[3], nb, nc;
} nz;

static void nz_init(nz *z) {
  mpz_inits(z->d, z->s, z->t, z->best[0], z->best[1], z->best[2], z->cur[0], z->cur[1],
            z->cur[2], z->nb, z->nc, NULL);
}

static void nz_clear(nz *z) {
  mpz_clears(z->d, z->s, z->t, z->best[0], z->best[1], z->best[2], z->cur[0], z->cur[1],
             z->cur[2], z->nb, z->nc, NULL);
}

/* N = sum over edges (v_i, v_j) of (y_i - y_j)(z_i + z_j), (z_i - z_j)(x_i + x_j),
 * (x_i - x_j)(y_i + y_j) of polygon q, in integers: with every coordinate
 * z 2^emin (emin at most poly_emin), out = N 2^(-2 emin), exactly. */
static void poly_newell_z(const vf_plc *p, uint32_t q, int emin, mpz_t out[3], nz *z) {
  uint32_t k = p->pvert[q + 1] - p->pvert[q];
  const uint32_t *v = p->vert + p->pvert[q];
  for (int c = 0; c < 3; c++) mpz_set_ui(out[c], 0);
  if (k < 3) return;
  for (uint32_t i = 0; i < k; i++) {
    const double *x = p->xyz + 3 * (size_t)v[i], *y = p->xyz + 3 * (size_t)v[(i + 1) % k];
    for (int c = 0; c < 3; c++) {
      int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      vf_num_mpz(z->d, x[c1], emin);
      vf_num_mpz(z->t, y[c1], emin);
      mpz_sub(z->d, z->d, z->t);
      vf_num_mpz(z->s, x[c2], emin);
      vf_num_mpz(z->t, y[c2], emin);
      mpz_add(z->s, z->s, z->t);
      mpz_addmul(out[c], z->d, z->s);
    }
  }
}

/* Facet f's Newell normal (vf_facet_newell) times 2^(-2 emin), emin at most
 * facet_emin: the polygons' vectors, each signed to agree with the one of
 * largest norm (the first on ties). */
static void facet_newell_z(const vf_plc *p, uint32_t f, int emin, mpz_t out[3], nz *z) {
  uint32_t q0 = p->fpoly[f], q1 = p->fpoly[f + 1];
  if (q1 - q0 == 1) {
    poly_newell_z(p, q0, emin, out, z);
    return;
  }
  for (int c = 0; c < 3; c++) mpz_set_ui(out[c], 0);
  mpz_set_si(z->nb, -1);
  for (uint32_t q = q0; q < q1; q++) {
    poly_newell_z(p, q, emin, z->cur, z);
    z3_dot(z->nc, z->cur, z->cur);
    if (mpz_cmp(z->nc, z->nb) > 0) {
      mpz_set(z->nb, z->nc);
      for (int c = 0; c < 3; c++) mpz_set(z->best[c], z->cur[c]);
    }
  }
  for (uint32_t q = q0; q < q1; q++) {
    poly_newell_z(p, q, emin, z->cur, z);
    z3_dot(z->nc, z->cur, z->best);
    for (int c = 0; c < 3; c++) {
      if (mpz_sgn(z->nc) >= 0)
        mpz_add(out[c], out[c], z->cur[c]);
      else
        mpz_sub(out[c], out[c], z->cur[c]);
    }
  }
}

void vf_facet_newell(const vf_plc *p, uint32_t f, mpq_t out[3]) {
  int emin = facet_emin(p, f);
  for (int c = 0; c < 3; c++) mpq_set_ui(out[c], 0, 1);
  if (emin == INT_MAX) return; /* all coordinates 0, or no polygon of 3 vertices */
  nz z;
  mpz_t n[3];
  nz_init(&z);
  mpz_inits(n[0], n[1], n[2], NULL);
  facet_newell_z(p, f, emin, n, &z);
  for (int c = 0; c < 3; c++) {
    mpq_set_z(out[c], n[c]);
    if (emin >= 0)
      mpq_mul_2exp(out[c], out[c], (mp_bitcnt_t)(2 * (long)emin));
    else
      mpq_div_2exp(out[c], out[c], (mp_bitcnt_t)(-2 * (long)emin));
  }
  mpz_clears(n[0], n[1], n[2], NULL);
  nz_clear(&z);
}

void vf_group_newell_z(const vf_plc *p, const uint32_t *fac, uint32_t nfac, mpz_t out[3]) {
  int emin = INT_MAX;
  for (uint32_t k = 0; k < nfac; k++) {
    int e = facet_emin(p, fac[k]);
    if (e < emin) emin = e;
  }
  for (int c = 0; c < 3; c++) mpz_set_ui(out[c], 0);
  if (emin == INT_MAX) return;
  nz z;
  mpz_t nf[3], dot;
  nz_init(&z);
  mpz_inits(nf[0], nf[1], nf[2], dot, NULL);
  for (uint32_t k = 0; k < nfac; k++) {
    facet_newell_z(p, fac[k], emin, nf, &z);
    z3_dot(dot, nf, out);
    for (int c = 0; c < 3; c++) {
      if (mpz_sgn(dot) < 0)
        mpz_sub(out[c], out[c], nf[c]);
      else
        mpz_add(out[c], out[c], nf[c]);
    }
  }
  mpz_clears(nf[0], nf[1], nf[2], dot, NULL);
  nz_clear(&z);
}

void vf_plane_init(vf_plane *pl) {
  vf_q3_init(pl->n);
  vf_q3_init(pl->c);
  mpq_init(pl->slab);
  mpq_init(pl->n2);
  pl->tol = 0;
}

void vf_plane_clear(vf_plane *pl) {
  vf_q3_clear(pl->n);
  vf_q3_clear(pl->c);
  mpq_clear(pl->slab);
  mpq_clear(pl->n2);
}

/* |n . (x - c)| into out */
static void plane_dist_num(const vf_plane *pl, const double *x, mpq_t out) {
  mpq_t d[3], t;
  vf_q3_init(d);
  mpq_init(t);
  for (int k = 0; k < 3; k++) {
    mpq_set_d(d[k], x[k]);
    mpq_sub(d[k], d[k], pl->c[k]);
  }
  mpq_set_ui(out, 0, 1);
  for (int k = 0; k < 3; k++) {
    mpq_mul(t, d[k], pl->n[k]);
    mpq_add(out, out, t);
  }
  mpq_abs(out, out);
  vf_q3_clear(d);
  mpq_clear(t);
}

void vf_plane_fit(vf_plane *pl, const vf_plc *p, const uint32_t *ids, uint32_t nv, mpq_t n[3]) {
  mpq_t t;
  mpq_init(t);
  for (int k = 0; k < 3; k++) {
    mpq_set(pl->n[k], n[k]);
    mpq_set_ui(pl->c[k], 0, 1);
  }
  for (uint32_t i = 0; i < nv; i++)
    for (int k = 0; k < 3; k++) {
      mpq_set_d(t, p->xyz[3 * (size_t)ids[i] + k]);
      mpq_add(pl->c[k], pl->c[k], t);
    }
  if (nv)
    for (int k = 0; k < 3; k++) {
      mpq_set_ui(t, nv, 1);
      mpq_div(pl->c[k], pl->c[k], t);
    }
  vf_q3_dot(pl->n2, pl->n, pl->n);
  mpq_set_ui(pl->slab, 0, 1);
  for (uint32_t i = 0; i < nv; i++) {
    plane_dist_num(pl, p->xyz + 3 * (size_t)ids[i], t);
    if (mpq_cmp(t, pl->slab) > 0) mpq_set(pl->slab, t);
  }
  mpq_clear(t);
}

int vf_plane_excess(const vf_plane *pl, const double *x, double tol, double *excess) {
  if (mpq_sgn(pl->n2) == 0) {
    *excess = INFINITY;
    return 0;
  }
  mpq_t a, t;
  mpq_inits(a, t, NULL);
  plane_dist_num(pl, x, a);
  mpq_sub(a, a, pl->slab); /* excess * |n| */
  int ok = 1;
  if (mpq_sgn(a) <= 0) {
    *excess = 0;
  } else {
    mpq_mul(a, a, a);
    mpq_div(t, a, pl->n2);
    *excess = sqrt(mpq_get_d(t)); /* excess^2 = a^2 / |n|^2 */
    mpq_set_d(t, tol);
    mpq_mul(t, t, t);
    mpq_mul(t, t, pl->n2);
    ok = mpq_cmp(a, t) <= 0;
  }
  mpq_clears(a, t, NULL);
  return ok;
}

int vf_merge_ok(const vf_plc *p, uint32_t F, uint32_t G, mpq_t nF[3], mpq_t nG[3], double tol,
                double *dev) {
  mpq_t nf[3], ng[3], dot, t, l2, lim;
  vf_q3_init(nf);
  vf_q3_init(ng);
  mpq_inits(dot, t, l2, lim, NULL);
  for (int k = 0; k < 3; k++) {
    mpq_set(nf[k], nF[k]);
    mpq_set(ng[k], nG[k]);
  }
  vf_q3_dot(dot, nf, ng);
  for (int k = 0; k < 3; k++) {
    if (mpq_sgn(dot) >= 0)
      mpq_add(nf[k], nf[k], ng[k]);
    else
      mpq_sub(nf[k], nf[k], ng[k]);
  }
  /* vertex set of F u G (both sorted): merge */
  uint32_t a0 = p->fvoff[F], a1 = p->fvoff[F + 1], b0 = p->fvoff[G], b1 = p->fvoff[G + 1];
  uint32_t *ids = vf_alloc((size_t)(a1 - a0) + (b1 - b0), sizeof(uint32_t));
  uint32_t nv = 0;
  int ok = 0;
  *dev = INFINITY;
  if (ids) {
    uint32_t i = a0, j = b0;
    while (i < a1 || j < b1) {
      uint32_t x;
      if (j >= b1 || (i < a1 && p->fv[i] < p->fv[j]))
        x = p->fv[i++];
      else if (i >= a1 || p->fv[j] < p->fv[i])
        x = p->fv[j++];
      else {
        x = p->fv[i++];
        j++;
      }
      ids[nv++] = x;
    }
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) lo[k] = hi[k] = p->xyz[3 * (size_t)ids[0] + k];
    for (uint32_t q = 1; q < nv; q++)
      for (int k = 0; k < 3; k++) {
        double x = p->xyz[3 * (size_t)ids[q] + k];
        if (x < lo[k]) lo[k] = x;
        if (x > hi[k]) hi[k] = x;
      }
    mpq_set_ui(l2, 0, 1);
    for (int k = 0; k < 3; k++) {
      mpq_set_d(t, hi[k]);
      mpq_set_d(lim, lo[k]);
      mpq_sub(t, t, lim);
      mpq_mul(t, t, t);
      mpq_add(l2, l2, t);
    }
    vf_plane pl;
    vf_plane_init(&pl);
    vf_plane_fit(&pl, p, ids, nv, nf);
    /* every vertex within tol*L: slab^2 <= tol^2 L^2 |N|^2 */
    mpq_set_d(lim, tol);
    mpq_mul(lim, lim, lim);
    mpq_mul(lim, lim, l2);
    mpq_mul(lim, lim, pl.n2);
    mpq_mul(t, pl.slab, pl.slab);
    ok = mpq_sgn(pl.n2) > 0 && mpq_sgn(l2) > 0 && mpq_cmp(t, lim) <= 0;
    if (mpq_sgn(pl.n2) > 0 && mpq_sgn(l2) > 0) {
      mpq_mul(lim, l2, pl.n2);
      mpq_div(t, t, lim);
      *dev = sqrt(mpq_get_d(t));
    }
    vf_plane_clear(&pl);
    free(ids);
  }
  vf_q3_clear(nf);
  vf_q3_clear(ng);
  mpq_clears(dot, t, l2, lim, NULL);
  return ok;
}

/* Newell vector of polygon q in doubles. */
static void poly_newell_d(const vf_plc *p, uint32_t q, double out[3]) {
  uint32_t k = p->pvert[q + 1] - p->pvert[q];
  const uint32_t *v = p->vert + p->pvert[q];
  out[0] = out[1] = out[2] = 0;
  if (k >= 3)
    for (uint32_t i = 0; i < k; i++) {
      const double *x = p->xyz + 3 * (size_t)v[i], *y = p->xyz + 3 * (size_t)v[(i + 1) % k];
      for (int c = 0; c < 3; c++) {
        int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        out[c] += (x[c1] - y[c1]) * (x[c2] + y[c2]);
      }
    }
}

/* When facet f is one polygon of 3 vertices: its normal (vf_tri_cross_d)
 * and the largest bound of its components' errors; INFINITY (n untouched)
 * otherwise. */
static double tri_cross_d(const vf_plc *p, uint32_t f, double n[3]) {
  uint32_t q = p->fpoly[f];
  if (p->pvert[q + 1] - p->pvert[q] != 3) return INFINITY;
  const uint32_t *v = p->vert + p->pvert[q];
  double e[3];
  vf_tri_cross_d(p->xyz + 3 * (size_t)v[0], p->xyz + 3 * (size_t)v[1], p->xyz + 3 * (size_t)v[2],
                 n, e);
  return fmax(e[0], fmax(e[1], e[2]));
}

/* Signed distance of x from the plane through lo with normal n of norm nn. */
static double plane_s_d(const double *x, const double *lo, const double *n, double nn) {
  return ((x[0] - lo[0]) * n[0] + (x[1] - lo[1]) * n[1] + (x[2] - lo[2]) * n[2]) / nn;
}

/* The pre-rejection, with its error accounted: only facets of one polygon
 * (the exact measure aligns several polygons by signs this would have to
 * trust). With M the largest |coordinate| and L the union's bounding-box
 * diagonal, each computed Newell component is within E = 8 n^2 eps (M + L)^2
 * of the exact one (n terms, each a rounded difference times a rounded sum);
 * the sign aligning the two normals is trusted only when |dot| exceeds its
 * error bound; the normal's direction is then within 2 |err| / |n| of the
 * exact one, which moves every vertex's distance by at most L times that, and
 * the distances themselves are computed within 8 eps (M + L). The slab (the
 * spread of signed distances) does not depend on the plane's offset, and the
 * exact measure's largest distance from its centroid plane is at least half
 * the exact slab: a computed slab above 2 tol L plus all these errors means
 * the exact test fails. */
int vf_merge_maybe(const vf_plc *p, uint32_t F, uint32_t G, double tol, double *dev) {
  const double eps = 0x1p-52;
  *dev = INFINITY;
  if (p->fpoly[F + 1] - p->fpoly[F] != 1 || p->fpoly[G + 1] - p->fpoly[G] != 1) return 1;
  double nf[3], ng[3], n[3], lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}, M = 0;
  poly_newell_d(p, p->fpoly[F], nf);
  poly_newell_d(p, p->fpoly[G], ng);
  uint32_t a0 = p->fvoff[F], a1 = p->fvoff[F + 1], b0 = p->fvoff[G], b1 = p->fvoff[G + 1];
  uint32_t nv = (a1 - a0) + (b1 - b0), first = 1;
  if (nv == 0) return 1;
  for (int pass = 0; pass < 2; pass++)
    for (uint32_t i = pass ? b0 : a0; i < (pass ? b1 : a1); i++)
      for (int k = 0; k < 3; k++) {
        double x = p->xyz[3 * (size_t)p->fv[i] + k];
        if (first || x < lo[k]) lo[k] = x;
        if (first || x > hi[k]) hi[k] = x;
        if (fabs(x) > M) M = fabs(x);
        if (k == 2) first = 0;
      }
  double L = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                  (hi[2] - lo[2]) * (hi[2] - lo[2]));
  if (!(L > 0) || !(M < 1e150)) return 1;
  double E = 8.0 * nv * nv * eps * (M + L) * (M + L);
  /* two triangles: their normals as cross products of edge vectors, each
   * component within Shewchuk's orient2d bound (its differences rounded
   * too), far tighter than the Newell sums' when the coordinates are large
   * against the triangles */
  double tf[3], tg[3], et = fmax(tri_cross_d(p, F, tf), tri_cross_d(p, G, tg));
  if (et < E) {
    E = et;
    memcpy(nf, tf, sizeof tf);
    memcpy(ng, tg, sizeof tg);
  }
  double lf = sqrt(nf[0] * nf[0] + nf[1] * nf[1] + nf[2] * nf[2]);
  double lg = sqrt(ng[0] * ng[0] + ng[1] * ng[1] + ng[2] * ng[2]);
  double dot = nf[0] * ng[0] + nf[1] * ng[1] + nf[2] * ng[2];
  double dot_err = 4 * E * (lf + lg + 2 * E) + 4 * eps * lf * lg;
  if (!(fabs(dot) > dot_err)) return 1;
  for (int k = 0; k < 3; k++) n[k] = nf[k] + (dot >= 0 ? ng[k] : -ng[k]);
  double nn = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  double en = 2 * E * 1.7320508075688772 + 4 * eps * nn; /* |computed n - exact n| */
  if (!(nn > 4 * en)) return 1;
  double smin = INFINITY, smax = -INFINITY;
  for (int pass = 0; pass < 2; pass++)
    for (uint32_t i = pass ? b0 : a0; i < (pass ? b1 : a1); i++) {
      double s = plane_s_d(p->xyz + 3 * (size_t)p->fv[i], lo, n, nn);
      if (s < smin) smin = s;
      if (s > smax) smax = s;
    }
  double slab = smax - smin, slack = 2 * (L * 2 * en / nn + 8 * eps * (M + L));
  *dev = slab / (2 * L);
  if (slab - slack > 2 * tol * L * (1 + 1e-9)) return 0;
  /* the exact measure's largest distance from its centroid plane is at most
   * the exact slab (the centroid is between the extremes), which is at most
   * slab + slack: within tol L (L's rounding covered) it surely holds; *dev is
   * then the same measure in doubles (the vertex set without repeats) */
  if (slab + slack > tol * L * (1 - 1e-9)) return 1;
  double sum = 0, dmax = 0;
  uint32_t cnt = 0;
  for (uint32_t i = a0; i < a1; i++, cnt++) sum += plane_s_d(p->xyz + 3 * (size_t)p->fv[i], lo, n, nn);
  for (uint32_t j = b0, i = a0; j < b1; j++) { /* G's vertices that are not F's */
    while (i < a1 && p->fv[i] < p->fv[j]) i++;
    if (i < a1 && p->fv[i] == p->fv[j]) continue;
    sum += plane_s_d(p->xyz + 3 * (size_t)p->fv[j], lo, n, nn);
    cnt++;
  }
  double mean = sum / cnt;
  for (int pass = 0; pass < 2; pass++)
    for (uint32_t i = pass ? b0 : a0; i < (pass ? b1 : a1); i++) {
      double d = fabs(plane_s_d(p->xyz + 3 * (size_t)p->fv[i], lo, n, nn) - mean);
      if (d > dmax) dmax = d;
    }
  *dev = dmax / L;
  return 2;
}

int vf_major_axis(mpq_t n[3]) {
  mpq_t a, b;
  mpq_inits(a, b, NULL);
  int k = 0;
  for (int d = 1; d < 3; d++) {
    mpq_abs(a, n[d]);
    mpq_abs(b, n[k]);
    if (mpq_cmp(a, b) > 0) k = d;
  }
  mpq_clears(a, b, NULL);
  return k;
}

void vf_tri_cross_d(const double *a, const double *b, const double *c, double n[3], double e[3]) {
  /* component k = orient2d of the projections on the other two axes */
  for (int k = 0; k < 3; k++) {
    int i = (k + 1) % 3, j = (k + 2) % 3;
    double t1 = (b[i] - a[i]) * (c[j] - a[j]), t2 = (b[j] - a[j]) * (c[i] - a[i]);
    n[k] = t1 - t2;
    e[k] = ldexp(fabs(t1) + fabs(t2), -51);
  }
}

int vf_tri_major_axis(const double *a, const double *b, const double *c) {
  double v[3], e[3];
  vf_tri_cross_d(a, b, c, v, e);
  for (int k = 0; k < 3; k++) v[k] = fabs(v[k]);
  /* |n_d| > |n_k| for sure when |v_d| - |v_k| > e_d + e_k, and not when
   * |v_k| - |v_d| > e_d + e_k; the factor covers the rounding of these sums */
  int k = 0;
  for (int d = 1; d < 3; d++) {
    double x = v[d] - v[k], E = (e[d] + e[k]) * (1 + 0x1p-40);
    if (x > E)
      k = d;
    else if (!(-x > E))
      return -1;
  }
  return k;
}
