/* pred_filter.h -- inline floating-point filters of the four basic predicates
 * (the hot path of the Delaunay kernel). Each returns the sign (+1 or -1) when
 * the rounded value is certified, 0 when it cannot decide: then the caller runs
 * the exact version (pred_*_exact). A filter never returns a wrong sign.
 *
 * Error bounds (u = 2^-53, round to nearest, no contraction: -ffp-contract=off).
 * Model: fl(x op y) = (x op y)(1 + d), |d| <= u, as long as nothing overflows
 * or underflows (the range checks below guarantee that, see "Ranges").
 * Each predicate is evaluated as a tree of +, -, * on the rounded coordinate
 * differences. Expanding the computed tree into monomials of the *exact*
 * differences, every monomial carries a product of at most k factors (1 + d),
 * so |computed - exact| <= gamma_k * P, gamma_k = k u / (1 - k u), where P is
 * the sum of the absolute values of the tree's monomials. P is bounded by the
 * per-axis maxima M_x, M_y, M_z of the exact |differences|; the code computes
 * X = max of the *rounded* |differences| >= (1 - u) M_x, and the bound eps
 * itself with j roundings, each making it smaller by at most (1 - u). The
 * constant C below satisfies C >= (count * gamma_k) / (1 - u)^(degree + j)
 * with a relative margin > 1e-6 (far above the O(u) terms).
 *
 *   orient2d  det[b-a, c-a]: diff(2) * (1) - (1)          k = 4, 2 monomials
 *             <= M_x M_y:                 C = 2 * 4u (1+O(u))  -> 8.8818e-16
 *   orient3d  det[b-a, c-a, d-a] by cofactors of row b-a: diffs (3), the 2x2
 *             minor's product and subtraction (2), times the row entry (1),
 *             two additions (2)           k = 8, 6 monomials <= M_x M_y M_z
 *                                         C = 6 * 8u (1+O(u))  -> 5.3291e-15
 *   incircle  rows (p-d, |p-d|^2): minor diffs, product, subtraction (4);
 *             lift: squared diff (2), square, addition (2); lift * minor (1);
 *             two additions (2)           k = 11, 12 monomials
 *             <= M_x M_y W^2, W = max(M_x, M_y)   C = 12 * 11u -> 1.4655e-14
 *   insphere  rows (p-e, |p-e|^2): 2x2 minor (4), times a diff and two
 *             additions (4), lift (5), lift * 3x3 minor (1), two additions (2)
 *             k = 16, 72 monomials <= M_x M_y M_z W^2
 *                                         C = 72 * 16u -> 1.2790e-13
 * (The numeric constants are 8u, 48u, 132u, 1152u rounded up in the fifth
 * digit, e.g. 1152u = 1.27897692e-13.)
 *
 * Ranges. Each filter requires every axis maximum X in [L, U] (NaN and inf
 * fail the test, as does a zero maximum; a flat axis always goes exact):
 *   U keeps every intermediate below 2^1020 (count * U^degree < 2^1020), so
 *   nothing overflows; L makes underflow harmless: an underflowing product
 *   adds an absolute error <= 2^-1075 that later multiplications scale by the
 *   maxima of the remaining factors, while eps contains those maxima times at
 *   least L^2 * C, so all such errors together stay below 2^-60 eps, inside the
 *   constant's margin. Values: orient2d [2^-480, 2^500], orient3d [2^-300,
 *   2^330], incircle [2^-240, 2^250], insphere [2^-190, 2^200]. Inputs outside
 *   go to the exact path, which scales them exactly by a power of two.
 *
 * Static bounds (the _s variants). The derivation only needs upper bounds on
 * the axis maxima that lie in [L, U]: when every point of a run lies in a box
 * of extents E_k = fl(hi_k - lo_k), each rounded difference is <= E_k
 * (rounding is monotonic), so eps_static = C E_x E_y E_z W^2 (W = max E_k),
 * computed once, is a valid bound for every call on points of that box. The
 * _s filters try it first (one comparison) and compute the per-call bound
 * only when it fails. pred_static_eps returns +inf (never decides) when an
 * extent is outside [L, U].
 */
#ifndef CDT3_PRED_FILTER_H
#define CDT3_PRED_FILTER_H

#include <math.h>
/* Two-lane SSE2 (part of every x86-64) for the insphere determinant; other
 * targets, or CDT3_NO_SIMD, use the scalar code (the same values). */
#if defined(__SSE2__) && !defined(CDT3_NO_SIMD)
#define PRED_SSE2 1
#include <emmintrin.h>
#endif

#define PRED_O2_C 8.8818e-16
#define PRED_O3_C 5.3291e-15
#define PRED_IC_C 1.4655e-14
#define PRED_IS_C 1.2790e-13
#define PRED_O2_LO 0x1p-480
#define PRED_O2_HI 0x1p500
#define PRED_O3_LO 0x1p-300
#define PRED_O3_HI 0x1p330
#define PRED_IC_LO 0x1p-240
#define PRED_IC_HI 0x1p250
#define PRED_IS_LO 0x1p-190
#define PRED_IS_HI 0x1p200

static inline double pred_max3(double a, double b, double c) {
  double m = a > b ? a : b;
  return m > c ? m : c;
}

/* In range: lo <= x <= hi (false for NaN). */
#define PRED_IN(x, lo, hi) ((x) >= (lo) && (x) <= (hi))

static inline int pred_sign_eps(double det, double eps) {
  return det > eps ? 1 : (det < -eps ? -1 : 0);
}

static inline int pred_orient2d_filter(const double *a, const double *b, const double *c) {
  double bax = b[0] - a[0], bay = b[1] - a[1], cax = c[0] - a[0], cay = c[1] - a[1];
  double det = bax * cay - bay * cax;
  double mx = fabs(bax) > fabs(cax) ? fabs(bax) : fabs(cax);
  double my = fabs(bay) > fabs(cay) ? fabs(bay) : fabs(cay);
  if (!(PRED_IN(mx, PRED_O2_LO, PRED_O2_HI) && PRED_IN(my, PRED_O2_LO, PRED_O2_HI))) return 0;
  return pred_sign_eps(det, PRED_O2_C * mx * my);
}

static inline int pred_orient3d_filter(const double *a, const double *b, const double *c,
                                       const double *d) {
  double bax = b[0] - a[0], bay = b[1] - a[1], baz = b[2] - a[2];
  double cax = c[0] - a[0], cay = c[1] - a[1], caz = c[2] - a[2];
  double dax = d[0] - a[0], day = d[1] - a[1], daz = d[2] - a[2];
  double det = bax * (cay * daz - caz * day) - bay * (cax * daz - caz * dax) +
               baz * (cax * day - cay * dax);
  double mx = pred_max3(fabs(bax), fabs(cax), fabs(dax));
  double my = pred_max3(fabs(bay), fabs(cay), fabs(day));
  double mz = pred_max3(fabs(baz), fabs(caz), fabs(daz));
  if (!(PRED_IN(mx, PRED_O3_LO, PRED_O3_HI) && PRED_IN(my, PRED_O3_LO, PRED_O3_HI) &&
        PRED_IN(mz, PRED_O3_LO, PRED_O3_HI)))
    return 0;
  return pred_sign_eps(det, PRED_O3_C * mx * my * mz);
}

static inline int pred_incircle_filter(const double *a, const double *b, const double *c,
                                       const double *d) {
  double adx = a[0] - d[0], ady = a[1] - d[1], bdx = b[0] - d[0], bdy = b[1] - d[1];
  double cdx = c[0] - d[0], cdy = c[1] - d[1];
  double alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy,
         clift = cdx * cdx + cdy * cdy;
  double det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
               clift * (adx * bdy - bdx * ady);
  double mx = pred_max3(fabs(adx), fabs(bdx), fabs(cdx));
  double my = pred_max3(fabs(ady), fabs(bdy), fabs(cdy));
  if (!(PRED_IN(mx, PRED_IC_LO, PRED_IC_HI) && PRED_IN(my, PRED_IC_LO, PRED_IC_HI))) return 0;
  double w = mx > my ? mx : my;
  return pred_sign_eps(det, PRED_IC_C * mx * my * w * w);
}

/* > 0 when e is inside the sphere of the positively oriented abcd. Computed
 * as sign(w_A det(B,C,D) - w_B det(A,C,D) + w_C det(A,B,D) - w_D det(A,B,C))
 * with P = p - e and w_P = |P|^2 (minus the 5x5 lifted determinant). */
static inline int pred_insphere_filter(const double *a, const double *b, const double *c,
                                       const double *d, const double *e) {
  double aex = a[0] - e[0], aey = a[1] - e[1], aez = a[2] - e[2];
  double bex = b[0] - e[0], bey = b[1] - e[1], bez = b[2] - e[2];
  double cex = c[0] - e[0], cey = c[1] - e[1], cez = c[2] - e[2];
  double dex = d[0] - e[0], dey = d[1] - e[1], dez = d[2] - e[2];
  double ab = aex * bey - bex * aey, bc = bex * cey - cex * bey;
  double cd = cex * dey - dex * cey, da = dex * aey - aex * dey;
  double ac = aex * cey - cex * aey, bd = bex * dey - dex * bey;
  double abc = aez * bc - bez * ac + cez * ab;
  double bcd = bez * cd - cez * bd + dez * bc;
  double cda = cez * da + dez * ac + aez * cd;
  double dab = dez * ab + aez * bd + bez * da;
  double alift = aex * aex + aey * aey + aez * aez;
  double blift = bex * bex + bey * bey + bez * bez;
  double clift = cex * cex + cey * cey + cez * cez;
  double dlift = dex * dex + dey * dey + dez * dez;
  double det = (alift * bcd - blift * cda) + (clift * dab - dlift * abc);
  double mx = fabs(aex), my = fabs(aey), mz = fabs(aez), t;
  t = fabs(bex); if (t > mx) mx = t;
  t = fabs(cex); if (t > mx) mx = t;
  t = fabs(dex); if (t > mx) mx = t;
  t = fabs(bey); if (t > my) my = t;
  t = fabs(cey); if (t > my) my = t;
  t = fabs(dey); if (t > my) my = t;
  t = fabs(bez); if (t > mz) mz = t;
  t = fabs(cez); if (t > mz) mz = t;
  t = fabs(dez); if (t > mz) mz = t;
  if (!(PRED_IN(mx, PRED_IS_LO, PRED_IS_HI) && PRED_IN(my, PRED_IS_LO, PRED_IS_HI) &&
        PRED_IN(mz, PRED_IS_LO, PRED_IS_HI)))
    return 0;
  double w = pred_max3(mx, my, mz);
  return pred_sign_eps(det, PRED_IS_C * mx * my * mz * w * w);
}

/* Static bounds for points in a box of extents ext[3] (see above):
 * kind 3 orient3d, 5 insphere. */
static inline double pred_static_eps(const double ext[3], int kind) {
  double lo = kind == 3 ? PRED_O3_LO : PRED_IS_LO, hi = kind == 3 ? PRED_O3_HI : PRED_IS_HI;
  for (int k = 0; k < 3; k++)
    if (!PRED_IN(ext[k], lo, hi)) return INFINITY;
  if (kind == 3) return PRED_O3_C * ext[0] * ext[1] * ext[2];
  double w = pred_max3(ext[0], ext[1], ext[2]);
  return PRED_IS_C * ext[0] * ext[1] * ext[2] * w * w;
}

/* The second filter stage for a determinant det already computed by the
 * formulas above (predicates.c; out of line: rare, and recomputing the
 * differences there keeps them out of the hot path's registers): a bound from
 * the actual magnitudes of the terms, and exactness when the differences are
 * exact small multiples of one power of two (lattices). Returns +1 / -1,
 * PRED_ZERO when det is exactly 0, 0 when undecided. */
#define PRED_ZERO 2
int pred_orient3d_semistatic(const double *a, const double *b, const double *c, const double *d,
                             double det);
int pred_insphere_semistatic(const double *a, const double *b, const double *c, const double *d,
                             const double *e, double det);

/* The rounded orient3d determinant, evaluated exactly as in pred_orient3d_filter. */
static inline double pred_orient3d_det(const double *a, const double *b, const double *c,
                                       const double *d) {
  double bax = b[0] - a[0], bay = b[1] - a[1], baz = b[2] - a[2];
  double cax = c[0] - a[0], cay = c[1] - a[1], caz = c[2] - a[2];
  double dax = d[0] - a[0], day = d[1] - a[1], daz = d[2] - a[2];
  return bax * (cay * daz - caz * day) - bay * (cax * daz - caz * dax) +
         baz * (cax * day - cay * dax);
}

/* The rounded insphere determinant, evaluated exactly as in
 * pred_insphere_filter (same operations, same order of each operation; only
 * the order of independent statements differs, which does not change any
 * rounding). Lifts before the minors keep fewer values live. */
static inline double pred_insphere_det_scalar(const double *a, const double *b, const double *c,
                                              const double *d, const double *e) {
  double aex = a[0] - e[0], aey = a[1] - e[1], aez = a[2] - e[2];
  double bex = b[0] - e[0], bey = b[1] - e[1], bez = b[2] - e[2];
  double cex = c[0] - e[0], cey = c[1] - e[1], cez = c[2] - e[2];
  double dex = d[0] - e[0], dey = d[1] - e[1], dez = d[2] - e[2];
  double alift = aex * aex + aey * aey + aez * aez;
  double blift = bex * bex + bey * bey + bez * bez;
  double clift = cex * cex + cey * cey + cez * cez;
  double dlift = dex * dex + dey * dey + dez * dez;
  double ab = aex * bey - bex * aey, bc = bex * cey - cex * bey;
  double cd = cex * dey - dex * cey, da = dex * aey - aex * dey;
  double ac = aex * cey - cex * aey, bd = bex * dey - dex * bey;
  double abc = aez * bc - bez * ac + cez * ab;
  double bcd = bez * cd - cez * bd + dez * bc;
  double cda = cez * da + dez * ac + aez * cd;
  double dab = dez * ab + aez * bd + bez * da;
  return (alift * bcd - blift * cda) + (clift * dab - dlift * abc);
}

#ifdef PRED_SSE2
/* The same determinant with two lanes of SSE2: every lane operation is one of
 * pred_insphere_det_scalar's operations on the same operands (IEEE double,
 * the same rounding), only two of them at a time, so the result is
 * bit-identical (test_predicates compares the two). Pairs: the xy differences
 * of one point per register, lifts (a, c) and (b, d), minors (ab, bc),
 * (cd, da), (ac, bd), 3x3 minors (abc, bcd) and (cda, dab). */
static inline double pred_insphere_det(const double *a, const double *b, const double *c,
                                       const double *d, const double *e) {
  const __m128d exy = _mm_loadu_pd(e), ez = _mm_set1_pd(e[2]);
  const __m128d A = _mm_sub_pd(_mm_loadu_pd(a), exy); /* aex aey */
  const __m128d B = _mm_sub_pd(_mm_loadu_pd(b), exy);
  const __m128d C = _mm_sub_pd(_mm_loadu_pd(c), exy);
  const __m128d D = _mm_sub_pd(_mm_loadu_pd(d), exy);
  const __m128d Zac = _mm_sub_pd(_mm_loadh_pd(_mm_load_sd(a + 2), c + 2), ez); /* aez cez */
  const __m128d Zbd = _mm_sub_pd(_mm_loadh_pd(_mm_load_sd(b + 2), d + 2), ez); /* bez dez */
  const __m128d A2 = _mm_mul_pd(A, A), B2 = _mm_mul_pd(B, B), C2 = _mm_mul_pd(C, C),
                D2 = _mm_mul_pd(D, D);
  const __m128d Lac = _mm_add_pd(_mm_add_pd(_mm_unpacklo_pd(A2, C2), _mm_unpackhi_pd(A2, C2)),
                                 _mm_mul_pd(Zac, Zac)); /* alift clift */
  const __m128d Lbd = _mm_add_pd(_mm_add_pd(_mm_unpacklo_pd(B2, D2), _mm_unpackhi_pd(B2, D2)),
                                 _mm_mul_pd(Zbd, Zbd)); /* blift dlift */
  const __m128d Xab = _mm_unpacklo_pd(A, B), Yab = _mm_unpackhi_pd(A, B); /* aex bex, aey bey */
  const __m128d Xcd = _mm_unpacklo_pd(C, D), Ycd = _mm_unpackhi_pd(C, D);
  const __m128d Xbc = _mm_shuffle_pd(Xab, Xcd, 1), Ybc = _mm_shuffle_pd(Yab, Ycd, 1);
  const __m128d Xda = _mm_shuffle_pd(Xcd, Xab, 1), Yda = _mm_shuffle_pd(Ycd, Yab, 1);
  const __m128d M1 = _mm_sub_pd(_mm_mul_pd(Xab, Ybc), _mm_mul_pd(Xbc, Yab)); /* ab bc */
  const __m128d M2 = _mm_sub_pd(_mm_mul_pd(Xcd, Yda), _mm_mul_pd(Xda, Ycd)); /* cd da */
  const __m128d M3 = _mm_sub_pd(_mm_mul_pd(Xab, Ycd), _mm_mul_pd(Xcd, Yab)); /* ac bd */
  const __m128d Zab = _mm_unpacklo_pd(Zac, Zbd), Zcd = _mm_unpackhi_pd(Zac, Zbd);
  const __m128d Zbc = _mm_shuffle_pd(Zab, Zcd, 1), Zda = _mm_shuffle_pd(Zcd, Zab, 1);
  /* abc = aez bc - bez ac + cez ab, bcd = bez cd - cez bd + dez bc */
  const __m128d R1 = _mm_add_pd(
      _mm_sub_pd(_mm_mul_pd(Zab, _mm_shuffle_pd(M1, M2, 1)), _mm_mul_pd(Zbc, M3)),
      _mm_mul_pd(Zcd, M1));
  /* cda = cez da + dez ac + aez cd, dab = dez ab + aez bd + bez da */
  const __m128d R2 = _mm_add_pd(
      _mm_add_pd(_mm_mul_pd(Zcd, _mm_shuffle_pd(M2, M1, 1)), _mm_mul_pd(Zda, M3)),
      _mm_mul_pd(Zab, M2));
  /* (alift bcd - blift cda) + (clift dab - dlift abc) */
  const __m128d S = _mm_sub_pd(_mm_mul_pd(Lac, _mm_unpackhi_pd(R1, R2)),
                               _mm_mul_pd(Lbd, _mm_shuffle_pd(R2, R1, 0)));
  return _mm_cvtsd_f64(_mm_add_sd(S, _mm_unpackhi_pd(S, S)));
}
#else
static inline double pred_insphere_det(const double *a, const double *b, const double *c,
                                       const double *d, const double *e) {
  return pred_insphere_det_scalar(a, b, c, d, e);
}
#endif

/* orient3d filter trying the static bound seps first (points in its box),
 * then the second stage; may return PRED_ZERO (exactly 0). */
static inline int pred_orient3d_filter_s(const double *a, const double *b, const double *c,
                                         const double *d, double seps) {
  double det = pred_orient3d_det(a, b, c, d);
  if (det > seps) return 1;
  if (det < -seps) return -1;
  return pred_orient3d_semistatic(a, b, c, d, det);
}

/* insphere filter trying the static bound seps first (points in its box),
 * then the second stage; may return PRED_ZERO (exactly 0). */
static inline int pred_insphere_filter_s(const double *a, const double *b, const double *c,
                                         const double *d, const double *e, double seps) {
  double det = pred_insphere_det(a, b, c, d, e);
  if (det > seps) return 1;
  if (det < -seps) return -1;
  return pred_insphere_semistatic(a, b, c, d, e, det);
}

#endif
