/* classify.c -- point/segment and segment/triangle classification from exact
 * orientations (for segment and facet recovery). */
#include "predicates.h"

#include "expansion.h"

#include <math.h>
#include <string.h>

int pred_collinear3d(const double *a, const double *b, const double *c) {
  /* The cross product (b-a) x (c-a) has the three coordinate-plane
   * orientations as components: collinear iff all vanish. */
  for (int k = 0; k < 3; k++) {
    double pa[2] = {a[(k + 1) % 3], a[(k + 2) % 3]};
    double pb[2] = {b[(k + 1) % 3], b[(k + 2) % 3]};
    double pc[2] = {c[(k + 1) % 3], c[(k + 2) % 3]};
    if (pred_orient2d(pa, pb, pc)) return 0;
  }
  return 1;
}

static int same(const double *p, const double *q) {
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

pred_ps pred_point_segment(const double *p, const double *a, const double *b) {
  if (same(p, a)) return PRED_PS_A;
  if (same(p, b)) return PRED_PS_B;
  if (!pred_collinear3d(a, b, p)) return PRED_PS_OFF;
  /* On the line: compare along an axis where a and b differ. */
  int k = a[0] != b[0] ? 0 : (a[1] != b[1] ? 1 : 2);
  double lo = a[k] < b[k] ? a[k] : b[k], hi = a[k] < b[k] ? b[k] : a[k];
  return (p[k] > lo && p[k] < hi) ? PRED_PS_INTERIOR : PRED_PS_OFF;
}

pred_st_type pred_segment_triangle(const double *p, const double *q, const double *a,
                                   const double *b, const double *c, pred_st *out) {
  out->type = PRED_ST_DISJOINT;
  out->seg = PRED_SEG_INTERIOR;
  out->tri = PRED_TRI_INTERIOR;
  out->index = -1;
  out->op = pred_orient3d(a, b, c, p);
  out->oq = pred_orient3d(a, b, c, q);
  if (out->op == 0 && out->oq == 0) return out->type = PRED_ST_COPLANAR;
  if (out->op * out->oq > 0) return out->type;
  /* The line pq meets the plane once, inside the closed segment. It meets the
   * closed triangle iff the orientations of pq against the three edges never
   * have strictly opposite signs (edge e is opposite vertex e). */
  int s[3] = {pred_orient3d(p, q, b, c), pred_orient3d(p, q, c, a), pred_orient3d(p, q, a, b)};
  int pos = 0, neg = 0, zeros = 0, z[3];
  for (int e = 0; e < 3; e++) {
    if (s[e] > 0) pos = 1;
    if (s[e] < 0) neg = 1;
    if (s[e] == 0) z[zeros++] = e;
  }
  if (pos && neg) return out->type;
  out->type = PRED_ST_MEET;
  out->seg = out->op == 0 ? PRED_SEG_P : (out->oq == 0 ? PRED_SEG_Q : PRED_SEG_INTERIOR);
  if (zeros == 0) {
    out->tri = PRED_TRI_INTERIOR;
  } else if (zeros == 1) {
    out->tri = PRED_TRI_EDGE;
    out->index = z[0];
  } else {
    /* Two edges through the point: their common vertex is the third index. */
    out->tri = PRED_TRI_VERTEX;
    out->index = 3 - z[0] - z[1];
  }
  return out->type;
}

/* ---- a segment through the rounding box of a point */

static int in_window(double x) {
  double m = fabs(x);
  return m == 0 || (m >= 0x1p-400 && m <= 0x1p400);
}

/* The slab of axis d as a t-range [lo / q, hi / q] with q > 0: lo, hi up to
 * 3 components, q up to 2. */
typedef struct rt_slab {
  double lo[3], hi[3], q[2];
  int nlo, nhi, nq;
} rt_slab;

/* sign(x * q2 - y * q1) for expansions x (nx <= 3), y (ny <= 3), q1, q2 (<= 2). */
static int cross_sign(const double *x, int nx, const double *q2, int nq2, const double *y, int ny,
                      const double *q1, int nq1) {
  double a[12], b[12], t[24], h[24];
  int na = pred_exp_mul(nx, x, nq2, q2, a, t);
  int nb = pred_exp_mul(ny, y, nq1, q1, b, t);
  nb = pred_exp_neg(nb, b, b);
  int nh = pred_exp_sum(na, a, nb, b, h);
  return pred_exp_sign(nh, h);
}

int pred_segment_rounds_to(const double *a, const double *b, const double *v) {
  rt_slab s[3];
  int ns = 0;
  for (int d = 0; d < 3; d++)
    if (!in_window(a[d]) || !in_window(b[d]) || !in_window(v[d])) return 0;
  for (int d = 0; d < 3; d++) {
    if (a[d] == b[d]) {
      /* a double in v's box is v itself */
      if (v[d] != a[d]) return 0;
      continue;
    }
    double hl = 0, hh = 0;
    if (v[d] != 0) {
      hl = (v[d] - nextafter(v[d], -INFINITY)) * 0.5; /* exact: a power of two, halved */
      hh = (nextafter(v[d], INFINITY) - v[d]) * 0.5;
    }
    rt_slab *z = &s[ns++];
    double dv[2], mh[1] = {-hl}, ph[1] = {hh}, q[2];
    pred_two_diff(v[d], a[d], &dv[1], &dv[0]);
    pred_two_diff(b[d], a[d], &q[1], &q[0]);
    int ndv = dv[0] != 0 ? 2 : (dv[1] != 0 ? 1 : 0);
    const double *dvp = dv[0] != 0 ? dv : dv + 1;
    z->nlo = pred_exp_sum(ndv, dvp, hl != 0, mh, z->lo);
    z->nhi = pred_exp_sum(ndv, dvp, hh != 0, ph, z->hi);
    z->nq = q[0] != 0 ? 2 : 1;
    memcpy(z->q, q[0] != 0 ? q : q + 1, (size_t)z->nq * sizeof(double));
    if (pred_exp_sign(z->nq, z->q) < 0) { /* t-range of a decreasing coordinate */
      double lo[3];
      int nlo = z->nlo;
      memcpy(lo, z->lo, sizeof lo);
      z->nlo = pred_exp_neg(z->nhi, z->hi, z->lo);
      z->nhi = pred_exp_neg(nlo, lo, z->hi);
      pred_exp_neg(z->nq, z->q, z->q);
    }
  }
  if (!ns) return 0; /* a == b */
  for (int i = 0; i < ns; i++) {
    /* U_i > 0 and L_i < 1 */
    if (pred_exp_sign(s[i].nhi, s[i].hi) <= 0) return 0;
    double nq[2], h[5];
    int nn = pred_exp_neg(s[i].nq, s[i].q, nq);
    if (pred_exp_sign(pred_exp_sum(s[i].nlo, s[i].lo, nn, nq, h), h) >= 0) return 0;
  }
  for (int i = 0; i < ns; i++)
    for (int j = 0; j < ns; j++)
      if (i != j && cross_sign(s[i].lo, s[i].nlo, s[j].q, s[j].nq, s[j].hi, s[j].nhi, s[i].q, s[i].nq) > 0)
        return 0; /* L_i > U_j */
  return 1;
}
