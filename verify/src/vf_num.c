/* vf_num.c -- filtered exact predicates (see vf_num.h for the argument). */
#include "vf_num.h"

#include <float.h>
#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* Shewchuk's filter bounds (VF_EPS, VF_O3D_BOUND in vf_num.h). */
#define VF_ISP_BOUND ((16.0 + 224.0 * VF_EPS) * VF_EPS)
#define VF_CCW_BOUND ((3.0 + 16.0 * VF_EPS) * VF_EPS)
#define VF_ICC_BOUND ((10.0 + 96.0 * VF_EPS) * VF_EPS)

void vf_num_init(vf_num *nm) {
  nm->filter_ok = 1;
  for (int i = 0; i < 48; i++) mpz_init(nm->z[i]);
  for (int i = 0; i < VF_NPRED; i++) nm->n_filter[i] = nm->n_exact[i] = 0;
}

void vf_num_clear(vf_num *nm) {
  for (int i = 0; i < 48; i++) mpz_clear(nm->z[i]);
}

void vf_num_range(vf_num *nm, const double *x, size_t n) {
  for (size_t i = 0; i < n; i++) {
    double a = fabs(x[i]);
    if (a == 0.0) continue;
    if (!(a >= 0x1p-100 && a <= 0x1p100)) { /* also catches NaN and inf */
      nm->filter_ok = 0;
      return;
    }
  }
}

/* Smallest binary exponent of the nonzero values' last mantissa bit. */
int vf_num_emin(const double *const *vals, int n) {
  int emin = INT32_MAX;
  for (int i = 0; i < n; i++) {
    double x = *vals[i];
    if (x == 0.0) continue;
    int e;
    (void)frexp(x, &e); /* x = f * 2^e, 0.5 <= |f| < 1; lowest bit is 2^(e-53) */
    if (e - DBL_MANT_DIG < emin) emin = e - DBL_MANT_DIG;
  }
  return emin == INT32_MAX ? 0 : emin;
}

void vf_num_mpz(mpz_t z, double x, int emin) {
  if (x == 0.0) {
    mpz_set_ui(z, 0);
    return;
  }
  int e;
  double f = frexp(x, &e);
  mpz_set_d(z, ldexp(f, DBL_MANT_DIG)); /* an integer below 2^53: exact */
  int sh = e - DBL_MANT_DIG - emin;     /* >= 0 by the choice of emin */
  mpz_mul_2exp(z, z, (mp_bitcnt_t)sh);
}

static int sgn(double x) { return (x > 0) - (x < 0); }

/* ---------------------------------------------------------------- expansions
 *
 * Exact arithmetic on floating-point expansions (Shewchuk 1997, sections 2-3):
 * a value is a sum of nonoverlapping doubles, least significant first; with
 * round-to-nearest IEEE doubles (no contraction: -ffp-contract=off) and no
 * overflow or underflow -- which the filter's range guarantees -- every step
 * is exact, and the sign of the value is the sign of its last component. */

#define VF_SPLITTER 134217729.0 /* 2^27 + 1 */

static void two_sum(double a, double b, double *x, double *y) {
  double s = a + b, bv = s - a, av = s - bv;
  *x = s;
  *y = (a - av) + (b - bv);
}

static void two_diff(double a, double b, double *x, double *y) {
  double s = a - b, bv = a - s, av = s + bv;
  *x = s;
  *y = (a - av) + (bv - b);
}

/* x + y = a + b exactly, for |a| >= |b| (or a = 0). */
static void fast_two_sum(double a, double b, double *x, double *y) {
  double s = a + b;
  *x = s;
  *y = b - (s - a);
}

static void split(double a, double *hi, double *lo) {
  double c = VF_SPLITTER * a, big = c - a;
  *hi = c - big;
  *lo = a - *hi;
}

/* x + y = a * b exactly (b already split into bhi + blo). */
static void two_product_presplit(double a, double b, double bhi, double blo, double *x, double *y) {
  double p = a * b, ahi, alo;
  split(a, &ahi, &alo);
  double e1 = p - ahi * bhi, e2 = e1 - alo * bhi, e3 = e2 - ahi * blo;
  *x = p;
  *y = alo * blo - e3;
}

/* h = e * b; returns its length (zero components dropped). */
static int scale_exp(int elen, const double *e, double b, double *h) {
  double bhi, blo, q, hh, p1, p0, sum;
  split(b, &bhi, &blo);
  two_product_presplit(e[0], b, bhi, blo, &q, &hh);
  int n = 0;
  if (hh != 0) h[n++] = hh;
  for (int i = 1; i < elen; i++) {
    two_product_presplit(e[i], b, bhi, blo, &p1, &p0);
    two_sum(q, p0, &sum, &hh);
    if (hh != 0) h[n++] = hh;
    fast_two_sum(p1, sum, &q, &hh);
    if (hh != 0) h[n++] = hh;
  }
  if (q != 0 || n == 0) h[n++] = q;
  return n;
}

/* h = e + f (h may not alias them); returns its length (Shewchuk's
 * fast_expansion_sum_zeroelim: strongly nonoverlapping in, and out). */
static int sum_exp(int elen, const double *e, int flen, const double *f, double *h) {
  int i = 0, j = 0, n = 0;
  double q, qn, hh, en = e[0], fn = f[0];
#define VF_NEXT_E (en = ++i < elen ? e[i] : 0)
#define VF_NEXT_F (fn = ++j < flen ? f[j] : 0)
  if ((fn > en) == (fn > -en)) {
    q = en;
    VF_NEXT_E;
  } else {
    q = fn;
    VF_NEXT_F;
  }
  if (i < elen && j < flen) {
    if ((fn > en) == (fn > -en)) {
      fast_two_sum(en, q, &qn, &hh);
      VF_NEXT_E;
    } else {
      fast_two_sum(fn, q, &qn, &hh);
      VF_NEXT_F;
    }
    q = qn;
    if (hh != 0) h[n++] = hh;
    while (i < elen && j < flen) {
      if ((fn > en) == (fn > -en)) {
        two_sum(q, en, &qn, &hh);
        VF_NEXT_E;
      } else {
        two_sum(q, fn, &qn, &hh);
        VF_NEXT_F;
      }
      q = qn;
      if (hh != 0) h[n++] = hh;
    }
  }
  while (i < elen) {
    two_sum(q, en, &qn, &hh);
    VF_NEXT_E;
    q = qn;
    if (hh != 0) h[n++] = hh;
  }
  while (j < flen) {
    two_sum(q, fn, &qn, &hh);
    VF_NEXT_F;
    q = qn;
    if (hh != 0) h[n++] = hh;
  }
#undef VF_NEXT_E
#undef VF_NEXT_F
  if (q != 0 || n == 0) h[n++] = q;
  return n;
}

/* h = e * f for f of at most two components. */
static int mul_exp(int elen, const double *e, int flen, const double *f, double *h) {
  double t0[64], t1[64];
  int n0 = scale_exp(elen, e, f[0], t0);
  if (flen == 1) {
    memcpy(h, t0, (size_t)n0 * sizeof(double));
    return n0;
  }
  int n1 = scale_exp(elen, e, f[1], t1);
  return sum_exp(n0, t0, n1, t1, h);
}

/* a - b as an expansion of 1 or 2 components. */
static int diff_exp(double a, double b, double *h) {
  double x, y;
  two_diff(a, b, &x, &y);
  if (y == 0) {
    h[0] = x;
    return 1;
  }
  h[0] = y;
  h[1] = x;
  return 2;
}

/* (p q - r s) for 2-component expansions, into h (<= 16). */
static int minor_exp(const double *p, int np, const double *q, int nq, const double *r, int nr,
                     const double *s, int ns, double *h) {
  double t1[8], t2[8];
  int n1 = mul_exp(np, p, nq, q, t1), n2 = mul_exp(nr, r, ns, s, t2);
  for (int k = 0; k < n2; k++) t2[k] = -t2[k];
  return sum_exp(n1, t1, n2, t2, h);
}

/* Exact sign of orient3d (d as origin, as the filter) in expansions. Not
 * inlined (nor orient3d_exact): vf_orient3d's filtered path then saves no
 * registers for them. */
__attribute__((noinline)) static int orient3d_expansion(const double *a, const double *b,
                                                        const double *c, const double *d) {
  double ad[3][2], bd[3][2], cd[3][2];
  int na[3], nb[3], nc[3];
  for (int k = 0; k < 3; k++) {
    na[k] = diff_exp(a[k], d[k], ad[k]);
    nb[k] = diff_exp(b[k], d[k], bd[k]);
    nc[k] = diff_exp(c[k], d[k], cd[k]);
  }
  double m[16], x1[64], x2[64], x3[64], s12[128], det[192];
  int nm = minor_exp(bd[0], nb[0], cd[1], nc[1], cd[0], nc[0], bd[1], nb[1], m);
  int n1 = mul_exp(nm, m, na[2], ad[2], x1);
  nm = minor_exp(cd[0], nc[0], ad[1], na[1], ad[0], na[0], cd[1], nc[1], m);
  int n2 = mul_exp(nm, m, nb[2], bd[2], x2);
  nm = minor_exp(ad[0], na[0], bd[1], nb[1], bd[0], nb[0], ad[1], na[1], m);
  int n3 = mul_exp(nm, m, nc[2], cd[2], x3);
  int n12 = sum_exp(n1, x1, n2, x2, s12);
  int n = sum_exp(n12, s12, n3, x3, det);
  return -sgn(det[n - 1]);
}

/* ---------------------------------------------------------------- orient3d */

__attribute__((noinline)) static int orient3d_exact(vf_num *nm, const double *a,
                                                    const double *b, const double *c,
                                                    const double *d) {
  const double *v[12] = {&a[0], &a[1], &a[2], &b[0], &b[1], &b[2],
                         &c[0], &c[1], &c[2], &d[0], &d[1], &d[2]};
  int emin = vf_num_emin(v, 12);
  mpz_t *z = nm->z;
  for (int i = 0; i < 12; i++) vf_num_mpz(z[i], *v[i], emin);
  /* u = b-a in z12..14, v = c-a in z15..17, w = d-a in z18..20 */
  for (int k = 0; k < 3; k++) {
    mpz_sub(z[12 + k], z[3 + k], z[k]);
    mpz_sub(z[15 + k], z[6 + k], z[k]);
    mpz_sub(z[18 + k], z[9 + k], z[k]);
  }
  mpz_t *u = z + 12, *w1 = z + 15, *w2 = z + 18, *t = z + 21;
  /* det = u0 (v1 w2 - v2 w1) - u1 (v0 w2 - v2 w0) + u2 (v0 w1 - v1 w0) */
  mpz_mul(t[0], w1[1], w2[2]);
  mpz_submul(t[0], w1[2], w2[1]);
  mpz_mul(t[1], u[0], t[0]);
  mpz_mul(t[0], w1[0], w2[2]);
  mpz_submul(t[0], w1[2], w2[0]);
  mpz_submul(t[1], u[1], t[0]);
  mpz_mul(t[0], w1[0], w2[1]);
  mpz_submul(t[0], w1[1], w2[0]);
  mpz_addmul(t[1], u[2], t[0]);
  return mpz_sgn(t[1]);
}

int vf_orient3d(vf_num *nm, const double *a, const double *b, const double *c,
                const double *d) {
  if (nm->filter_ok) {
    /* Shewchuk's formula with d as origin; it equals -det[b-a, c-a, d-a]. */
    double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
    double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
    double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];
    double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    double cdxady = cdx * ady, adxcdy = adx * cdy;
    double adxbdy = adx * bdy, bdxady = bdx * ady;
    double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
    double perm = (fabs(bdxcdy) + fabs(cdxbdy)) * fabs(adz) +
                  (fabs(cdxady) + fabs(adxcdy)) * fabs(bdz) +
                  (fabs(adxbdy) + fabs(bdxady)) * fabs(cdz);
    double bound = VF_O3D_BOUND * perm + VF_SLACK;
    if (det > bound || -det > bound) {
      nm->n_filter[VF_P_ORIENT3D]++;
      return -sgn(det);
    }
  }
  nm->n_exact[VF_P_ORIENT3D]++;
  if (nm->filter_ok) return orient3d_expansion(a, b, c, d); /* in range: expansions are exact */
  return orient3d_exact(nm, a, b, c, d);
}

void vf_o3d_fix_init(vf_o3d_fix *f, const double *a, const double *b, const double *c) {
  f->a = a, f->b = b, f->c = c;
  double bx = b[0] - a[0], by = b[1] - a[1], bz = b[2] - a[2];
  double cx = c[0] - a[0], cy = c[1] - a[1], cz = c[2] - a[2];
  double t[6] = {by * cz, bz * cy, bz * cx, bx * cz, bx * cy, by * cx};
  for (int k = 0; k < 3; k++) {
    f->m[k] = t[2 * k] - t[2 * k + 1];
    f->p[k] = fabs(t[2 * k]) + fabs(t[2 * k + 1]);
  }
}

/* ---------------------------------------------------------------- insphere */

/* Shewchuk's insphere determinant D = det[p-e, |p-e|^2] over rows p = a,b,c,d;
 * for abcd positive in our sense (negative in his) e is inside when D < 0.
 * Not inlined: vf_insphere's filtered path then saves no registers for it. */
__attribute__((noinline)) static int insphere_exact(vf_num *nm, const double *a,
                                                    const double *b, const double *c,
                                                    const double *d, const double *e) {
  const double *v[15] = {&a[0], &a[1], &a[2], &b[0], &b[1], &b[2], &c[0], &c[1],
                         &c[2], &d[0], &d[1], &d[2], &e[0], &e[1], &e[2]};
  int emin = vf_num_emin(v, 15);
  mpz_t *z = nm->z;
  for (int i = 0; i < 15; i++) vf_num_mpz(z[i], *v[i], emin);
  /* differences p - e: a in z15..17, b in z18..20, c in z21..23, d in z24..26 */
  for (int p = 0; p < 4; p++)
    for (int k = 0; k < 3; k++) mpz_sub(z[15 + 3 * p + k], z[3 * p + k], z[12 + k]);
  mpz_t *ae = z + 15, *be = z + 18, *ce = z + 21, *de = z + 24;
  mpz_t *ab = &z[27], *bc = &z[28], *cd = &z[29], *da = &z[30], *ac = &z[31], *bd = &z[32];
  mpz_mul(*ab, ae[0], be[1]);
  mpz_submul(*ab, be[0], ae[1]);
  mpz_mul(*bc, be[0], ce[1]);
  mpz_submul(*bc, ce[0], be[1]);
  mpz_mul(*cd, ce[0], de[1]);
  mpz_submul(*cd, de[0], ce[1]);
  mpz_mul(*da, de[0], ae[1]);
  mpz_submul(*da, ae[0], de[1]);
  mpz_mul(*ac, ae[0], ce[1]);
  mpz_submul(*ac, ce[0], ae[1]);
  mpz_mul(*bd, be[0], de[1]);
  mpz_submul(*bd, de[0], be[1]);
  mpz_t *abc = &z[33], *bcd = &z[34], *cda = &z[35], *dab = &z[36];
  mpz_mul(*abc, ae[2], *bc);
  mpz_submul(*abc, be[2], *ac);
  mpz_addmul(*abc, ce[2], *ab);
  mpz_mul(*bcd, be[2], *cd);
  mpz_submul(*bcd, ce[2], *bd);
  mpz_addmul(*bcd, de[2], *bc);
  mpz_mul(*cda, ce[2], *da);
  mpz_addmul(*cda, de[2], *ac);
  mpz_addmul(*cda, ae[2], *cd);
  mpz_mul(*dab, de[2], *ab);
  mpz_addmul(*dab, ae[2], *bd);
  mpz_addmul(*dab, be[2], *da);
  mpz_t *lift = &z[37], *det = &z[38];
  mpz_set_ui(*det, 0);
  mpz_t *pts[4] = {ae, be, ce, de};
  mpz_t *terms[4] = {bcd, cda, dab, abc};
  int signs[4] = {-1, +1, -1, +1}; /* det = -alift bcd + blift cda - clift dab + dlift abc */
  for (int p = 0; p < 4; p++) {
    mpz_mul(*lift, pts[p][0], pts[p][0]);
    mpz_addmul(*lift, pts[p][1], pts[p][1]);
    mpz_addmul(*lift, pts[p][2], pts[p][2]);
    if (signs[p] > 0)
      mpz_addmul(*det, *lift, *terms[p]);
    else
      mpz_submul(*det, *lift, *terms[p]);
  }
  return -mpz_sgn(*det);
}

/* The determinant and the permanent of Shewchuk's insphere filter: every
 * value the same IEEE operation on the same operands as in his scalar code
 * (vf_insphere_terms_scalar), SSE2 taking two of them per instruction (the
 * lanes are independent, x * y = y * x and x + y = y + x exactly, and no sum
 * is reassociated), so the two give the same bits (test_vf_num). */
static inline void insphere_terms(const double *a, const double *b, const double *c,
                                  const double *d, const double *e, double *detp,
                                  double *permp) {
#if defined(__SSE2__)
  const __m128d sign = _mm_set1_pd(-0.0);
  __m128d exy = _mm_loadu_pd(e);
  __m128d A = _mm_sub_pd(_mm_loadu_pd(a), exy), B = _mm_sub_pd(_mm_loadu_pd(b), exy);
  __m128d C = _mm_sub_pd(_mm_loadu_pd(c), exy), D = _mm_sub_pd(_mm_loadu_pd(d), exy);
  __m128d ez = _mm_set1_pd(e[2]);
  __m128d Zab = _mm_sub_pd(_mm_set_pd(b[2], a[2]), ez); /* [aez, bez] */
  __m128d Zcd = _mm_sub_pd(_mm_set_pd(d[2], c[2]), ez); /* [cez, dez] */
  __m128d Xac = _mm_unpacklo_pd(A, C), Yac = _mm_unpackhi_pd(A, C); /* [aex, cex], [aey, cey] */
  __m128d Xbd = _mm_unpacklo_pd(B, D), Ybd = _mm_unpackhi_pd(B, D); /* [bex, dex], [bey, dey] */
  /* the 2x2 minors and their permanents, two per vector */
  __m128d p1 = _mm_mul_pd(Xac, Ybd), p2 = _mm_mul_pd(Xbd, Yac); /* [aexbey, cexdey], [bexaey, dexcey] */
  __m128d Mab_cd = _mm_sub_pd(p1, p2);
  __m128d Pab_cd = _mm_add_pd(_mm_andnot_pd(sign, p1), _mm_andnot_pd(sign, p2));
  p1 = _mm_mul_pd(Xbd, _mm_shuffle_pd(Yac, Yac, 1)); /* [bexcey, dexaey] */
  p2 = _mm_mul_pd(_mm_shuffle_pd(Xac, Xac, 1), Ybd); /* [cexbey, aexdey] */
  __m128d Mbc_da = _mm_sub_pd(p1, p2);
  __m128d Pbc_da = _mm_add_pd(_mm_andnot_pd(sign, p1), _mm_andnot_pd(sign, p2));
  p1 = _mm_mul_pd(_mm_unpacklo_pd(Xac, Xbd), _mm_unpackhi_pd(Yac, Ybd)); /* [aexcey, bexdey] */
  p2 = _mm_mul_pd(_mm_unpackhi_pd(Xac, Xbd), _mm_unpacklo_pd(Yac, Ybd)); /* [cexaey, dexbey] */
  __m128d Mac_bd = _mm_sub_pd(p1, p2);
  __m128d Pac_bd = _mm_add_pd(_mm_andnot_pd(sign, p1), _mm_andnot_pd(sign, p2));
  /* abc = (aez bc - bez ac) + cez ab, bcd = (bez cd - cez bd) + dez bc,
   * cda = (cez da + dez ac) + aez cd, dab = (dez ab + aez bd) + bez da */
  __m128d Zbc = _mm_shuffle_pd(Zab, Zcd, 1), Zda = _mm_shuffle_pd(Zcd, Zab, 1);
  __m128d Mbc_cd = _mm_shuffle_pd(Mbc_da, Mab_cd, 2), Mab_bc = _mm_unpacklo_pd(Mab_cd, Mbc_da);
  __m128d Mda_ab = _mm_shuffle_pd(Mbc_da, Mab_cd, 1), Mcd_da = _mm_unpackhi_pd(Mab_cd, Mbc_da);
  __m128d abc_bcd = _mm_add_pd(_mm_sub_pd(_mm_mul_pd(Zab, Mbc_cd), _mm_mul_pd(Zbc, Mac_bd)),
                               _mm_mul_pd(Zcd, Mab_bc));
  __m128d cda_dab = _mm_add_pd(_mm_add_pd(_mm_mul_pd(Zcd, Mda_ab), _mm_mul_pd(Zda, Mac_bd)),
                               _mm_mul_pd(Zab, Mcd_da));
  /* the lifts (aex aex + aey aey) + aez aez, as [alift, clift], [blift, dlift] */
  __m128d Zac = _mm_unpacklo_pd(Zab, Zcd), Zbd = _mm_unpackhi_pd(Zab, Zcd);
  __m128d Lac = _mm_add_pd(_mm_add_pd(_mm_mul_pd(Xac, Xac), _mm_mul_pd(Yac, Yac)), _mm_mul_pd(Zac, Zac));
  __m128d Lbd = _mm_add_pd(_mm_add_pd(_mm_mul_pd(Xbd, Xbd), _mm_mul_pd(Ybd, Ybd)), _mm_mul_pd(Zbd, Zbd));
  /* det = (dlift abc - clift dab) + (blift cda - alift bcd) */
  __m128d q = _mm_sub_pd(_mm_mul_pd(_mm_shuffle_pd(Lbd, Lbd, 1), _mm_unpacklo_pd(abc_bcd, cda_dab)),
                         _mm_mul_pd(_mm_shuffle_pd(Lac, Lac, 1), _mm_shuffle_pd(cda_dab, abc_bcd, 3)));
  *detp = _mm_cvtsd_f64(_mm_add_sd(q, _mm_unpackhi_pd(q, q)));
  /* perm = ((T1 + T2) + T3) + T4 with
   * T1 = ((Pcd bezp + Pdb cezp) + Pbc dezp) alift, T2 = ((Pda cezp + Pac dezp) + Pcd aezp) blift,
   * T3 = ((Pab dezp + Pbd aezp) + Pda bezp) clift, T4 = ((Pbc aezp + Pac bezp) + Pab cezp) dlift */
  __m128d Zabp = _mm_andnot_pd(sign, Zab), Zbcp = _mm_andnot_pd(sign, Zbc);
  __m128d Zcdp = _mm_andnot_pd(sign, Zcd), Zdap = _mm_andnot_pd(sign, Zda);
  __m128d Pbd_ac = _mm_shuffle_pd(Pac_bd, Pac_bd, 1);
  __m128d T12 = _mm_mul_pd(
      _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_shuffle_pd(Pab_cd, Pbc_da, 3), Zbcp),
                            _mm_mul_pd(Pbd_ac, Zcdp)),
                 _mm_mul_pd(_mm_shuffle_pd(Pbc_da, Pab_cd, 2), Zdap)),
      _mm_unpacklo_pd(Lac, Lbd));
  __m128d T34 = _mm_mul_pd(
      _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_unpacklo_pd(Pab_cd, Pbc_da), Zdap),
                            _mm_mul_pd(Pbd_ac, Zabp)),
                 _mm_mul_pd(_mm_shuffle_pd(Pbc_da, Pab_cd, 1), Zbcp)),
      _mm_unpackhi_pd(Lac, Lbd));
  __m128d pm = _mm_add_sd(T12, _mm_unpackhi_pd(T12, T12));
  pm = _mm_add_sd(pm, T34);
  pm = _mm_add_sd(pm, _mm_unpackhi_pd(T34, T34));
  *permp = _mm_cvtsd_f64(pm);
#else
  vf_insphere_terms_scalar(a, b, c, d, e, detp, permp);
#endif
}

void vf_insphere_terms_scalar(const double *a, const double *b, const double *c, const double *d,
                              const double *e, double *detp, double *permp) {
  double aex = a[0] - e[0], bex = b[0] - e[0], cex = c[0] - e[0], dex = d[0] - e[0];
  double aey = a[1] - e[1], bey = b[1] - e[1], cey = c[1] - e[1], dey = d[1] - e[1];
  double aez = a[2] - e[2], bez = b[2] - e[2], cez = c[2] - e[2], dez = d[2] - e[2];
  double aexbey = aex * bey, bexaey = bex * aey, ab = aexbey - bexaey;
  double bexcey = bex * cey, cexbey = cex * bey, bc = bexcey - cexbey;
  double cexdey = cex * dey, dexcey = dex * cey, cd = cexdey - dexcey;
  double dexaey = dex * aey, aexdey = aex * dey, da = dexaey - aexdey;
  double aexcey = aex * cey, cexaey = cex * aey, ac = aexcey - cexaey;
  double bexdey = bex * dey, dexbey = dex * bey, bd = bexdey - dexbey;
  double abc = aez * bc - bez * ac + cez * ab;
  double bcd = bez * cd - cez * bd + dez * bc;
  double cda = cez * da + dez * ac + aez * cd;
  double dab = dez * ab + aez * bd + bez * da;
  double alift = aex * aex + aey * aey + aez * aez;
  double blift = bex * bex + bey * bey + bez * bez;
  double clift = cex * cex + cey * cey + cez * cez;
  double dlift = dex * dex + dey * dey + dez * dez;
  double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
  double aezp = fabs(aez), bezp = fabs(bez), cezp = fabs(cez), dezp = fabs(dez);
  double aexbeyp = fabs(aexbey), bexaeyp = fabs(bexaey), bexceyp = fabs(bexcey);
  double cexbeyp = fabs(cexbey), cexdeyp = fabs(cexdey), dexceyp = fabs(dexcey);
  double dexaeyp = fabs(dexaey), aexdeyp = fabs(aexdey), aexceyp = fabs(aexcey);
  double cexaeyp = fabs(cexaey), bexdeyp = fabs(bexdey), dexbeyp = fabs(dexbey);
  double perm = ((cexdeyp + dexceyp) * bezp + (dexbeyp + bexdeyp) * cezp +
                 (bexceyp + cexbeyp) * dezp) * alift +
                ((dexaeyp + aexdeyp) * cezp + (aexceyp + cexaeyp) * dezp +
                 (cexdeyp + dexceyp) * aezp) * blift +
                ((aexbeyp + bexaeyp) * dezp + (bexdeyp + dexbeyp) * aezp +
                 (dexaeyp + aexdeyp) * bezp) * clift +
                ((bexceyp + cexbeyp) * aezp + (cexaeyp + aexceyp) * bezp +
                 (aexbeyp + bexaeyp) * cezp) * dlift;
  *detp = det;
  *permp = perm;
}

void vf_insphere_terms(const double *a, const double *b, const double *c, const double *d,
                       const double *e, double *det, double *perm) {
  insphere_terms(a, b, c, d, e, det, perm);
}

int vf_insphere(vf_num *nm, const double *a, const double *b, const double *c,
                const double *d, const double *e) {
  if (nm->filter_ok) {
    double det, perm;
    insphere_terms(a, b, c, d, e, &det, &perm);
    double bound = VF_ISP_BOUND * perm + VF_SLACK;
    if (det > bound || -det > bound) {
      nm->n_filter[VF_P_INSPHERE]++;
      return -sgn(det);
    }
  }
  nm->n_exact[VF_P_INSPHERE]++;
  return insphere_exact(nm, a, b, c, d, e);
}

/* ---------------------------------------------------------------- orient2d */

static int orient2d_exact(vf_num *nm, const double *a, const double *b, const double *c,
                          int i, int j) {
  const double *v[6] = {&a[i], &a[j], &b[i], &b[j], &c[i], &c[j]};
  int emin = vf_num_emin(v, 6);
  mpz_t *z = nm->z;
  for (int k = 0; k < 6; k++) vf_num_mpz(z[k], *v[k], emin);
  mpz_sub(z[6], z[2], z[0]); /* bx - ax */
  mpz_sub(z[7], z[3], z[1]); /* by - ay */
  mpz_sub(z[8], z[4], z[0]); /* cx - ax */
  mpz_sub(z[9], z[5], z[1]); /* cy - ay */
  mpz_mul(z[10], z[6], z[9]);
  mpz_submul(z[10], z[7], z[8]);
  return mpz_sgn(z[10]);
}

int vf_orient2d(vf_num *nm, const double *a, const double *b, const double *c, int i, int j) {
  if (nm->filter_ok) {
    /* Shewchuk's orient2d: det[a-c, b-c] = det[b-a, c-a]. */
    double detleft = (a[i] - c[i]) * (b[j] - c[j]);
    double detright = (a[j] - c[j]) * (b[i] - c[i]);
    double det = detleft - detright, detsum;
    if (detleft > 0) {
      if (detright <= 0) goto decided;
      detsum = detleft + detright;
    } else if (detleft < 0) {
      if (detright >= 0) goto decided;
      detsum = -detleft - detright;
    } else {
      goto decided;
    }
    {
      double bound = VF_CCW_BOUND * detsum + VF_SLACK;
      if (det > bound || -det > bound) goto decided;
    }
    goto exact;
  decided:
    nm->n_filter[VF_P_ORIENT2D]++;
    return sgn(det);
  }
exact:
  nm->n_exact[VF_P_ORIENT2D]++;
  return orient2d_exact(nm, a, b, c, i, j);
}

/* ---------------------------------------------------------------- incircle (2D) */

static int incircle_exact(vf_num *nm, const double *a, const double *b, const double *c,
                          const double *d, int i, int j) {
  const double *v[8] = {&a[i], &a[j], &b[i], &b[j], &c[i], &c[j], &d[i], &d[j]};
  int emin = vf_num_emin(v, 8);
  mpz_t *z = nm->z;
  for (int k = 0; k < 8; k++) vf_num_mpz(z[k], *v[k], emin);
  /* (p - d) for p = a, b, c in z8..13, their squared lengths in z14..16 */
  for (int p = 0; p < 3; p++) {
    mpz_sub(z[8 + 2 * p], z[2 * p], z[6]);
    mpz_sub(z[9 + 2 * p], z[2 * p + 1], z[7]);
    mpz_mul(z[14 + p], z[8 + 2 * p], z[8 + 2 * p]);
    mpz_addmul(z[14 + p], z[9 + 2 * p], z[9 + 2 * p]);
  }
  /* det = la (bx cy - cx by) + lb (cx ay - ax cy) + lc (ax by - bx ay) */
  mpz_t *t = z + 17;
  mpz_mul(t[0], z[10], z[13]);
  mpz_submul(t[0], z[12], z[11]);
  mpz_mul(t[1], z[12], z[9]);
  mpz_submul(t[1], z[8], z[13]);
  mpz_mul(t[2], z[8], z[11]);
  mpz_submul(t[2], z[10], z[9]);
  mpz_mul(t[3], z[14], t[0]);
  mpz_addmul(t[3], z[15], t[1]);
  mpz_addmul(t[3], z[16], t[2]);
  return mpz_sgn(t[3]);
}

int vf_incircle2d(vf_num *nm, const double *a, const double *b, const double *c,
                  const double *d, int i, int j) {
  if (nm->filter_ok) {
    /* Shewchuk's incircle, stage A */
    double adx = a[i] - d[i], bdx = b[i] - d[i], cdx = c[i] - d[i];
    double ady = a[j] - d[j], bdy = b[j] - d[j], cdy = c[j] - d[j];
    double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy, alift = adx * adx + ady * ady;
    double cdxady = cdx * ady, adxcdy = adx * cdy, blift = bdx * bdx + bdy * bdy;
    double adxbdy = adx * bdy, bdxady = bdx * ady, clift = cdx * cdx + cdy * cdy;
    double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    double perm = (fabs(bdxcdy) + fabs(cdxbdy)) * alift + (fabs(cdxady) + fabs(adxcdy)) * blift +
                  (fabs(adxbdy) + fabs(bdxady)) * clift;
    double bound = VF_ICC_BOUND * perm + VF_SLACK;
    if (det > bound || -det > bound) {
      nm->n_filter[VF_P_INCIRCLE]++;
      return sgn(det);
    }
  }
  nm->n_exact[VF_P_INCIRCLE]++;
  return incircle_exact(nm, a, b, c, d, i, j);
}

/* ---------------------------------------------------------------- rare exact helpers */

static void cross_z(mpz_t *out, mpz_t *u, mpz_t *v, mpz_t tmp) {
  mpz_mul(out[0], u[1], v[2]);
  mpz_submul(out[0], u[2], v[1]);
  mpz_mul(out[1], u[2], v[0]);
  mpz_submul(out[1], u[0], v[2]);
  mpz_mul(out[2], u[0], v[1]);
  mpz_submul(out[2], u[1], v[0]);
  (void)tmp;
}

/* z[3i+k] = coordinate k of pts[i] (i < n <= 6) as integers over one common
 * power of two, so that differences and products of them are exact. */
static void load_points(mpz_t *z, const double *const *pts, int n) {
  const double *v[18];
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) v[3 * i + k] = &pts[i][k];
  int emin = vf_num_emin(v, 3 * n);
  for (int i = 0; i < 3 * n; i++) vf_num_mpz(z[i], *v[i], emin);
}

int vf_orient3d_centroid(vf_num *nm, const double *p0, const double *p1, const double *p2,
                         const double *a, const double *b, const double *c) {
  const double *pts[6] = {p0, p1, p2, a, b, c};
  mpz_t *z = nm->z;
  load_points(z, pts, 6);
  for (int k = 0; k < 3; k++) {
    mpz_sub(z[18 + k], z[3 + k], z[k]);      /* u = p1 - p0 */
    mpz_sub(z[21 + k], z[6 + k], z[k]);      /* w = p2 - p0 */
    mpz_add(z[24 + k], z[9 + k], z[12 + k]); /* 3q - 3p0 = a + b + c - 3 p0 */
    mpz_add(z[24 + k], z[24 + k], z[15 + k]);
    mpz_submul_ui(z[24 + k], z[k], 3);
  }
  cross_z(z + 27, z + 18, z + 21, z[30]);
  mpz_mul(z[31], z[27], z[24]);
  mpz_addmul(z[31], z[28], z[25]);
  mpz_addmul(z[31], z[29], z[26]);
  nm->n_exact[VF_P_ORIENT3D]++;
  return mpz_sgn(z[31]);
}

int vf_normals_dot(vf_num *nm, const double *a, const double *b, const double *c,
                   const double *p, const double *q, const double *r) {
  const double *pts[6] = {a, b, c, p, q, r};
  mpz_t *z = nm->z;
  load_points(z, pts, 6);
  for (int k = 0; k < 3; k++) {
    mpz_sub(z[18 + k], z[3 + k], z[k]);
    mpz_sub(z[21 + k], z[6 + k], z[k]);
    mpz_sub(z[24 + k], z[12 + k], z[9 + k]);
    mpz_sub(z[27 + k], z[15 + k], z[9 + k]);
  }
  cross_z(z + 30, z + 18, z + 21, z[36]);
  cross_z(z + 33, z + 24, z + 27, z[36]);
  mpz_mul(z[37], z[30], z[33]);
  mpz_addmul(z[37], z[31], z[34]);
  mpz_addmul(z[37], z[32], z[35]);
  return mpz_sgn(z[37]);
}

int vf_normal_dot_vec(vf_num *nm, const double *a, const double *b, const double *c,
                      const double *p, const double *q) {
  const double *pts[5] = {a, b, c, p, q};
  mpz_t *z = nm->z;
  load_points(z, pts, 5);
  for (int k = 0; k < 3; k++) {
    mpz_sub(z[15 + k], z[3 + k], z[k]);
    mpz_sub(z[18 + k], z[6 + k], z[k]);
    mpz_sub(z[21 + k], z[12 + k], z[9 + k]);
  }
  cross_z(z + 24, z + 15, z + 18, z[30]);
  mpz_mul(z[31], z[24], z[21]);
  mpz_addmul(z[31], z[25], z[22]);
  mpz_addmul(z[31], z[26], z[23]);
  return mpz_sgn(z[31]);
}

int vf_normal_dot_cross(vf_num *nm, const double *a, const double *b, const double *c,
                        const double *p, const double *q, const double *r) {
  const double *pts[6] = {a, b, c, p, q, r};
  mpz_t *z = nm->z;
  load_points(z, pts, 6);
  for (int k = 0; k < 3; k++) {
    mpz_sub(z[18 + k], z[3 + k], z[k]);       /* b - a */
    mpz_sub(z[21 + k], z[6 + k], z[k]);       /* c - a */
    mpz_sub(z[24 + k], z[12 + k], z[9 + k]);  /* q - p */
    mpz_sub(z[27 + k], z[15 + k], z[9 + k]);  /* r - p */
  }
  cross_z(z + 30, z + 18, z + 21, z[47]); /* n_abc */
  cross_z(z + 33, z + 24, z + 27, z[47]); /* N = (q-p) x (r-p) */
  cross_z(z + 36, z + 33, z + 24, z[47]); /* N x (q-p) */
  mpz_mul(z[39], z[30], z[36]);
  mpz_addmul(z[39], z[31], z[37]);
  mpz_addmul(z[39], z[32], z[38]);
  return mpz_sgn(z[39]);
}

/* The filters of the two centroid predicates: with q3 = a + b + c - 3u, each
 * component computed in three roundings (two sums, the product 3u; the
 * difference) errs by at most 4 eps (|a| + |b| + |c| + 3|u|) =: E (first-order
 * bound 3 eps of that; the factor covers the higher orders), and v - u by
 * eps |v - u|. In the filter's range no operation underflows to a subnormal
 * (every nonzero input is at least 2^-100; products at least 2^-400). */
static double centroid_q3(double u, double a, double b, double c, double *err) {
  *err = 4 * VF_EPS * (fabs(a) + fabs(b) + fabs(c) + 3 * fabs(u));
  return (a + b + c) - 3 * u;
}

int vf_orient2d_centroid(vf_num *nm, const double *u, const double *v, const double *a,
                         const double *b, const double *c, int i, int j) {
  if (nm->filter_ok) {
    /* det[v - u, q3] = (v-u)_i q3_j - (v-u)_j q3_i (3 times det[v-u, q-u]);
     * with |d_k - d'_k| <= eps |d'_k| (1 + eps) and |q3_k - q3'_k| <= E_k,
     * each product errs by at most |d'| E + 2 eps |d'| (|q3'| + E) and the
     * final difference by eps |det'|: the bound below covers all of it */
    double ei, ej;
    double qi = centroid_q3(u[i], a[i], b[i], c[i], &ei);
    double qj = centroid_q3(u[j], a[j], b[j], c[j], &ej);
    double di = v[i] - u[i], dj = v[j] - u[j];
    double t1 = di * qj, t2 = dj * qi, det = t1 - t2;
    double bound = (1 + 8 * VF_EPS) * (fabs(di) * ej + fabs(dj) * ei) +
                   4 * VF_EPS * (fabs(di) * (fabs(qj) + ej) + fabs(dj) * (fabs(qi) + ei)) +
                   VF_SLACK;
    if (det > bound || -det > bound) {
      nm->n_filter[VF_P_CENTROID]++;
      return sgn(det);
    }
  }
  nm->n_exact[VF_P_CENTROID]++;
  const double *w[10] = {&u[i], &u[j], &v[i], &v[j], &a[i], &a[j], &b[i], &b[j], &c[i], &c[j]};
  int emin = vf_num_emin(w, 10);
  mpz_t *z = nm->z;
  for (int k = 0; k < 10; k++) vf_num_mpz(z[k], *w[k], emin);
  mpz_sub(z[10], z[2], z[0]); /* v - u */
  mpz_sub(z[11], z[3], z[1]);
  mpz_add(z[12], z[4], z[6]); /* a + b + c - 3u */
  mpz_add(z[12], z[12], z[8]);
  mpz_submul_ui(z[12], z[0], 3);
  mpz_add(z[13], z[5], z[7]);
  mpz_add(z[13], z[13], z[9]);
  mpz_submul_ui(z[13], z[1], 3);
  mpz_mul(z[14], z[10], z[13]);
  mpz_submul(z[14], z[11], z[12]);
  nm->n_exact[VF_P_ORIENT2D]++;
  return mpz_sgn(z[14]);
}

int vf_cmp_centroid(vf_num *nm, const double *u, const double *a, const double *b,
                    const double *c, int k) {
  if (nm->filter_ok) {
    double e, q3 = centroid_q3(u[k], a[k], b[k], c[k], &e);
    e += VF_SLACK;
    if (q3 > e || -q3 > e) {
      nm->n_filter[VF_P_CENTROID]++;
      return -sgn(q3); /* sign(u - q) = -sign(a + b + c - 3u) */
    }
  }
  nm->n_exact[VF_P_CENTROID]++;
  const double *w[4] = {&u[k], &a[k], &b[k], &c[k]};
  int emin = vf_num_emin(w, 4);
  mpz_t *z = nm->z;
  for (int q = 0; q < 4; q++) vf_num_mpz(z[q], *w[q], emin);
  mpz_mul_ui(z[4], z[0], 3);
  mpz_sub(z[4], z[4], z[1]);
  mpz_sub(z[4], z[4], z[2]);
  mpz_sub(z[4], z[4], z[3]);
  return mpz_sgn(z[4]);
}
