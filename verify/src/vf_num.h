/* vf_num.h -- the verifier's exact arithmetic: filtered predicates on doubles
 * and exact conversions to GMP. Every sign returned is the sign of the exact
 * value of the expression on the coordinates as given (doubles are dyadic
 * rationals and are converted without rounding).
 *
 * Filters: Shewchuk's stage-A forward error bounds ("Adaptive Precision
 * Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997), valid
 * for round-to-nearest doubles without underflow or overflow. vf_num_range()
 * keeps that promise: the filter is used only while every coordinate seen is 0
 * or has magnitude in [2^-100, 2^100] (then every nonzero coordinate difference
 * lies in [2^-153, 2^101] and no product of the formulas below leaves the
 * normal range except through cancellation, whose absolute error is covered by
 * an added slack of 2^-600). Outside that range every call is exact.
 * When the filter cannot decide, orient3d is evaluated in floating-point
 * expansions (exact sums and products of doubles, Shewchuk's sections 2-3; exact
 * in the filter's range), the others -- and orient3d out of range -- in GMP
 * integers:
 * all inputs are scaled by one common power of two (a positive factor, which
 * keeps the sign of these homogeneous polynomials). */
#ifndef VF_NUM_H
#define VF_NUM_H

#include <gmp.h>
#include <stdint.h>

/* Shewchuk's epsilon (half an ulp of 1), his orient3d filter's bound factor,
 * and an absolute slack covering underflow in the filter's range. */
#define VF_EPS 0x1p-53
#define VF_O3D_BOUND ((7.0 + 56.0 * VF_EPS) * VF_EPS)
#define VF_SLACK 0x1p-600

enum { VF_P_ORIENT3D, VF_P_INSPHERE, VF_P_ORIENT2D, VF_P_INCIRCLE, VF_P_CENTROID, VF_NPRED };

typedef struct vf_num {
  int filter_ok;               /* 1 while all coordinates are in the filter's range */
  mpz_t z[48];                 /* scratch for the exact stage */
  uint64_t n_filter[VF_NPRED]; /* calls decided by the filter */
  uint64_t n_exact[VF_NPRED];  /* calls decided in GMP */
} vf_num;

/* Initializes (filter on, counters 0) / frees the scratch. */
void vf_num_init(vf_num *nm);
void vf_num_clear(vf_num *nm);
/* Turns the filter off for good if one of the n doubles is out of its range
 * (or not finite). Call it on every coordinate array the predicates will see. */
void vf_num_range(vf_num *nm, const double *x, size_t n);

/* sign det[b-a, c-a, d-a]: > 0 when d is on the side of plane abc that
 * (b-a) x (c-a) points to; tetrahedron abcd is positive then (TetGen .ele). */
int vf_orient3d(vf_num *nm, const double *a, const double *b, const double *c,
                const double *d);
/* For positively oriented abcd: +1 when e is strictly inside the circumsphere,
 * -1 strictly outside, 0 on it. */
int vf_insphere(vf_num *nm, const double *a, const double *b, const double *c,
                const double *d, const double *e);
/* 2D orientation of the projections (coordinates i and j of 3D points):
 * sign det[b-a, c-a] in the (i, j) plane; > 0 counterclockwise. */
int vf_orient2d(vf_num *nm, const double *a, const double *b, const double *c, int i, int j);

/* For a, b, c counterclockwise in the (i, j) plane: +1 when d is strictly
 * inside their circumcircle, -1 strictly outside, 0 on it (projections). */
int vf_incircle2d(vf_num *nm, const double *a, const double *b, const double *c,
                  const double *d, int i, int j);

/* The determinant and permanent of vf_insphere's filter (its SSE2 code, and
 * Shewchuk's scalar code it must equal bit for bit: for the tests). */
void vf_insphere_terms(const double *a, const double *b, const double *c, const double *d,
                       const double *e, double *det, double *perm);
void vf_insphere_terms_scalar(const double *a, const double *b, const double *c, const double *d,
                              const double *e, double *det, double *perm);

/* Exact conversion: z = x * 2^-e for the common exponent e of vf_num_emin(). */
int vf_num_emin(const double *const *vals, int n);
void vf_num_mpz(mpz_t z, double x, int emin);

/* vf_orient3d(a, b, c, d) for many d and one a, b, c (vf_o3d_fixed): the minors of b - a and
 * c - a computed once (vf_o3d_fix_init), then per d one dot product and the
 * bound of Shewchuk's orient3d filter, whose expression it has with the rows
 * taken in another order; undecided calls go to vf_orient3d. a, b, c must
 * outlive the struct. */
typedef struct vf_o3d_fix {
  const double *a, *b, *c;
  double m[3], p[3]; /* the minors along d - a, and their permanents */
} vf_o3d_fix;
void vf_o3d_fix_init(vf_o3d_fix *f, const double *a, const double *b, const double *c);
/* vf_orient3d(a, b, c, d) = -sign det[a-d, b-d, c-d] = sign det[d-a, b-a,
 * c-a], here expanded along its row d - a: three rounded differences times
 * 2x2 minors of rounded differences, summed as in Shewchuk's formula
 * (expanded there along a column), so his bound holds with the permanent of
 * this expansion. Inline: it runs once per apex of every edge's ring. */
static inline int vf_o3d_fixed(vf_num *nm, const vf_o3d_fix *f, const double *d) {
  if (nm->filter_ok) {
    const double *a = f->a;
    double x = d[0] - a[0], y = d[1] - a[1], z = d[2] - a[2];
    double det = x * f->m[0] + y * f->m[1] + z * f->m[2];
    double perm = __builtin_fabs(x) * f->p[0] + __builtin_fabs(y) * f->p[1] +
                  __builtin_fabs(z) * f->p[2];
    double bound = VF_O3D_BOUND * perm + VF_SLACK;
    if (det > bound || -det > bound) {
      nm->n_filter[VF_P_ORIENT3D]++;
      return (det > 0) - (det < 0);
    }
  }
  return vf_orient3d(nm, f->a, f->b, f->c, d);
}

/* Exact, no filter (rare calls): sign det[p1-p0, p2-p0, q-p0] with q the
 * centroid (a+b+c)/3; i.e. the side of plane p0p1p2 that q is on. */
int vf_orient3d_centroid(vf_num *nm, const double *p0, const double *p1, const double *p2,
                         const double *a, const double *b, const double *c);
/* Exact sign of ((b-a) x (c-a)) . ((q-p) x (r-p)). */
int vf_normals_dot(vf_num *nm, const double *a, const double *b, const double *c,
                   const double *p, const double *q, const double *r);
/* Exact, no filter: sign of n . (q - p), and of n . (N x (q - p)), where
 * n = (b-a) x (c-a) and N = (q-p) x (r-p): the second and third terms of the
 * symbolic perturbation x + e N + e^2 (q-p) + e^3 (N x (q-p)) that steps off
 * triangle (p, q, r) along its normal (the three directions are orthogonal, so
 * one of the terms is nonzero for any n != 0). */
int vf_normal_dot_vec(vf_num *nm, const double *a, const double *b, const double *c,
                      const double *p, const double *q);
int vf_normal_dot_cross(vf_num *nm, const double *a, const double *b, const double *c,
                        const double *p, const double *q, const double *r);
/* Filtered exact: sign det[v-u, q-u] in the (i, j) plane, q the centroid
 * (a+b+c)/3; and sign(u[k] - q[k]). */
int vf_orient2d_centroid(vf_num *nm, const double *u, const double *v, const double *a,
                         const double *b, const double *c, int i, int j);
int vf_cmp_centroid(vf_num *nm, const double *u, const double *a, const double *b,
                    const double *c, int k);
#endif
