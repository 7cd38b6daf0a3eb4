/* test_predicates.c -- exactness of the predicates against a GMP reference on
 * randomized near-degenerate inputs (grid-snapped, cospherical, coplanar,
 * collinear, ulp-perturbed, subnormal, huge, mixed magnitudes), the symbolic
 * perturbation's sign bookkeeping against cofactors of the 5x5 lifted matrix,
 * and the segment classifications on constructed cases.
 *
 * Usage: test_predicates [--cases N] [--seed S]   (default 10000 cases per
 * generator, 10 generators: 100k cases, each checking all four predicates). */
#include "predicates/predicates.h"
#include "test.h"

#include <float.h>
#include <gmp.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

/* ---------------------------------------------------------------- rng */
static uint64_t rs = 88172645463325252ULL;
static uint64_t rnd(void) {
  rs ^= rs << 13;
  rs ^= rs >> 7;
  rs ^= rs << 17;
  return rs;
}
static int rint_in(int lo, int hi) { return lo + (int)(rnd() % (uint64_t)(hi - lo + 1)); }
static double runit(void) { return (double)(rnd() >> 11) * 0x1.0p-53; }

/* ---------------------------------------------------------------- reference */

/* x = m 2^e exactly, m odd or 0 */
static void decompose(double x, int64_t *m, int *e) {
  if (x == 0.0) {
    *m = 0;
    *e = 0;
    return;
  }
  int ex;
  double f = frexp(x, &ex);
  int64_t mm = (int64_t)ldexp(f, 53);
  int ee = ex - 53;
  while ((mm & 1) == 0) {
    mm /= 2;
    ee++;
  }
  *m = mm;
  *e = ee;
}

/* Converts n values to integers at the common lowest exponent. */
static void to_mpz(int n, const double *v, mpz_t *out) {
  int64_t m[64];
  int e[64], low = 1 << 20;
  for (int i = 0; i < n; i++) {
    decompose(v[i], &m[i], &e[i]);
    if (m[i] && e[i] < low) low = e[i];
  }
  for (int i = 0; i < n; i++) {
    mpz_set_si(out[i], (long)m[i]);
    if (m[i]) mpz_mul_2exp(out[i], out[i], (mp_bitcnt_t)(e[i] - low));
  }
}

/* Determinant of the n x n matrix a (row-major, n <= 5) by Laplace expansion
 * along the first row over the columns in mask. */
static void det_rec(int n, mpz_t a[5][5], int row, unsigned mask, mpz_t out) {
  if (row == n - 1) {
    for (int j = 0; j < n; j++)
      if (mask & (1u << j)) {
        mpz_set(out, a[row][j]);
        return;
      }
  }
  mpz_t sub, t;
  mpz_init(sub);
  mpz_init(t);
  mpz_set_ui(out, 0);
  int sign = 1;
  for (int j = 0; j < n; j++) {
    if (!(mask & (1u << j))) continue;
    if (mpz_sgn(a[row][j])) {
      det_rec(n, a, row + 1, mask & ~(1u << j), sub);
      mpz_mul(t, a[row][j], sub);
      if (sign > 0)
        mpz_add(out, out, t);
      else
        mpz_sub(out, out, t);
    }
    sign = -sign;
  }
  mpz_clear(sub);
  mpz_clear(t);
}

/* Lifted matrix of npts points in dim dimensions: rows (coords, [lift,] 1). */
static int ref_det(int npts, int dim, int lift, const double *const *p, int drop_row,
                   int drop_col) {
  double v[25];
  mpz_t z[25], a[5][5], out;
  for (int i = 0; i < npts; i++)
    for (int k = 0; k < dim; k++) v[i * dim + k] = p[i][k];
  for (int i = 0; i < npts * dim; i++) mpz_init(z[i]);
  to_mpz(npts * dim, v, z);
  int ncol = dim + lift + 1;
  for (int i = 0; i < 5; i++)
    for (int j = 0; j < 5; j++) mpz_init(a[i][j]);
  int r = 0;
  for (int i = 0; i < npts; i++) {
    if (i == drop_row) continue;
    int c = 0;
    for (int j = 0; j < ncol; j++) {
      if (j == drop_col) continue;
      if (j < dim)
        mpz_set(a[r][c], z[i * dim + j]);
      else if (lift && j == dim) {
        mpz_set_ui(a[r][c], 0);
        for (int k = 0; k < dim; k++) mpz_addmul(a[r][c], z[i * dim + k], z[i * dim + k]);
      } else
        mpz_set_ui(a[r][c], 1);
      c++;
    }
    r++;
  }
  mpz_init(out);
  det_rec(r, a, 0, (1u << r) - 1, out);
  int s = mpz_sgn(out);
  mpz_clear(out);
  for (int i = 0; i < 5; i++)
    for (int j = 0; j < 5; j++) mpz_clear(a[i][j]);
  for (int i = 0; i < npts * dim; i++) mpz_clear(z[i]);
  return s;
}

/* Conventions: det[[x y 1]] = orient2d; det[[x y z 1]] = -orient3d;
 * det[[x y w 1]] = incircle; det[[x y z w 1]] = -insphere. */
static int ref_orient2d(const double *const *p) { return ref_det(3, 2, 0, p, -1, -1); }
static int ref_orient3d(const double *const *p) { return -ref_det(4, 3, 0, p, -1, -1); }
static int ref_incircle(const double *const *p) { return ref_det(4, 2, 1, p, -1, -1); }
static int ref_insphere(const double *const *p) { return -ref_det(5, 3, 1, p, -1, -1); }

/* Perturbed insphere straight from the definition: lift w_k + delta_k with
 * delta larger for larger ids; the cofactor of (row k, lift column 3) is
 * (-1)^(k+3) times the minor without row k and column 3. */
static int ref_insphere_sos(const double *const *p, const uint32_t *id) {
  int s = ref_insphere(p);
  if (s) return s;
  int order[5] = {0, 1, 2, 3, 4};
  for (int i = 0; i < 5; i++)
    for (int j = i + 1; j < 5; j++)
      if (id[order[j]] > id[order[i]]) {
        int t = order[i];
        order[i] = order[j];
        order[j] = t;
      }
  for (int r = 0; r < 5; r++) {
    int k = order[r];
    int minor = ref_det(5, 3, 1, p, k, 3);
    int cof = ((k + 3) & 1) ? -minor : minor;
    if (cof) return -cof;
  }
  return 0;
}

/* ---------------------------------------------------------------- generators */

#define NGEN 10
static const char *gen_name[NGEN] = {"grid",  "cospherical", "coplanar", "ulp-near",
                                     "tiny",  "huge",        "mixed",    "offset",
                                     "sphere", "sphere-patch"};

static double ulp_nudge(double x) {
  switch (rnd() % 4) {
  case 0: return nextafter(x, INFINITY);
  case 1: return nextafter(x, -INFINITY);
  default: return x;
  }
}

/* Integer points on the sphere x^2 + y^2 + z^2 = 50*50/... built once. */
static int nsph;
static int sph[512][3];
static void init_sphere(void) {
  const int r2 = 325; /* has many representations as a sum of three squares */
  for (int x = -18; x <= 18; x++)
    for (int y = -18; y <= 18; y++)
      for (int z = -18; z <= 18; z++)
        if (x * x + y * y + z * z == r2 && nsph < 512) {
          sph[nsph][0] = x;
          sph[nsph][1] = y;
          sph[nsph][2] = z;
          nsph++;
        }
}

static void gen_base(int g, double pt[5][3]) {
  switch (g) {
  case 0: /* coarse grid: many exact zeros */
    for (int i = 0; i < 5; i++)
      for (int k = 0; k < 3; k++) pt[i][k] = rint_in(-3, 3) * 0.25;
    break;
  case 1: { /* cospherical lattice points, translated, some nudged by an ulp */
    double off[3] = {rint_in(-50, 50), rint_in(-50, 50), rint_in(-50, 50)};
    double sc = ldexp(1.0, rint_in(-8, 8));
    for (int i = 0; i < 5; i++) {
      int j = rint_in(0, nsph - 1);
      for (int k = 0; k < 3; k++) pt[i][k] = (sph[j][k] + off[k]) * sc;
      if (rnd() % 3 == 0) pt[i][rint_in(0, 2)] = ulp_nudge(pt[i][rint_in(0, 2)]);
    }
    break;
  }
  case 2: { /* coplanar (and collinear in xy) points, some nudged */
    int a = rint_in(-3, 3), b = rint_in(-3, 3), c = rint_in(-10, 10);
    for (int i = 0; i < 5; i++) {
      double x = rint_in(-20, 20) * 0.5, y = (rnd() & 1) ? rint_in(-20, 20) * 0.5 : a * x + c;
      pt[i][0] = x;
      pt[i][1] = y;
      pt[i][2] = a * x + b * y + c;
      if (rnd() % 4 == 0) pt[i][2] = ulp_nudge(pt[i][2]);
    }
    break;
  }
  case 3: { /* random, with the last points rounded combinations of earlier ones */
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++) pt[i][k] = runit();
    for (int k = 0; k < 3; k++) {
      double t = runit();
      pt[3][k] = pt[0][k] + t * (pt[1][k] - pt[0][k]);       /* near line 01 */
      pt[4][k] = (pt[0][k] + pt[1][k] + pt[2][k]) / 3.0;     /* near plane 012 */
    }
    if (rnd() & 1)
      for (int k = 0; k < 3; k++) pt[3][k] = ulp_nudge(pt[3][k]);
    break;
  }
  default: break;
  }
}

/* A point on the sphere of centre c and radius r (rounded: nearly
 * cospherical), its direction uniform in the cap of angular size cap around
 * the +z axis, rotated by the fixed axes permutation rot. */
static void sphere_point(const double c[3], double r, double cap, int rot, double out[3]) {
  double u, v, s;
  do {
    u = (2 * runit() - 1) * cap;
    v = (2 * runit() - 1) * cap;
    s = u * u + v * v;
  } while (s >= 1 || s == 0);
  double f = 2 * sqrt(1 - s), q[3] = {u * f, v * f, 1 - 2 * s};
  for (int k = 0; k < 3; k++) out[k] = c[k] + r * q[(k + rot) % 3];
}

static void gen(int g, double pt[5][3]) {
  switch (g) {
  case 8: /* 5 points anywhere on a rounded sphere (the double-double stage) */
  case 9: { /* 5 points in a small cap of it */
    double r = ldexp(1.0, rint_in(-40, 40)), c[3];
    for (int k = 0; k < 3; k++) c[k] = (rnd() & 1) ? 0.0 : r * (4 * runit() - 2);
    double cap = g == 8 ? 1.0 : ldexp(1.0, -rint_in(1, 12));
    int rot = rint_in(0, 2);
    for (int i = 0; i < 5; i++) sphere_point(c, r, cap, rot, pt[i]);
    if (rnd() % 4 == 0) pt[4][rint_in(0, 2)] = ulp_nudge(pt[4][rint_in(0, 2)]);
    if (rnd() % 8 == 0) memcpy(pt[4], pt[rint_in(0, 3)], sizeof pt[4]); /* exact zero */
    break;
  }
  case 4: /* tiny: a degenerate base scaled into the subnormal range */
    gen_base((int)(rnd() % 4), pt);
    {
      int s = rint_in(-1075, -1000);
      for (int i = 0; i < 5; i++)
        for (int k = 0; k < 3; k++) pt[i][k] = ldexp(pt[i][k], s);
    }
    break;
  case 5: /* huge: up to the top of the range; differences may overflow */
    gen_base((int)(rnd() % 4), pt);
    {
      double mx = 0;
      for (int i = 0; i < 5; i++)
        for (int k = 0; k < 3; k++) mx = fmax(mx, fabs(pt[i][k]));
      int e = 0;
      if (mx > 0) frexp(mx, &e); /* mx < 2^e */
      int s = rint_in(900, 1024) - e;
      for (int i = 0; i < 5; i++)
        for (int k = 0; k < 3; k++) pt[i][k] = ldexp(pt[i][k], s);
    }
    break;
  case 6: /* mixed magnitudes in one call, zeros and both signs */
    for (int i = 0; i < 5; i++)
      for (int k = 0; k < 3; k++) {
        int r = (int)(rnd() % 8);
        if (r == 0)
          pt[i][k] = 0.0;
        else if (r == 1 && i > 0)
          pt[i][k] = pt[i - 1][k];
        else
          pt[i][k] = ldexp((rnd() & 1 ? -1.0 : 1.0) * (0.5 + 0.5 * runit()), rint_in(-1074, 1020));
      }
    break;
  case 7: { /* far from the origin: 2^k + small integers * ulp */
    gen_base(0, pt);
    double base = ldexp(1.0, rint_in(20, 60));
    double u = base * DBL_EPSILON;
    for (int i = 0; i < 5; i++)
      for (int k = 0; k < 3; k++) pt[i][k] = base + pt[i][k] * 4.0 * u;
    break;
  }
  default: gen_base(g, pt); break;
  }
}

/* ---------------------------------------------------------------- checks */

static long mism[4], sos_mism, sos_checked, staged_decided;

static void check_case(pred_stats *st, double pt[5][3]) {
  const double *p[5] = {pt[0], pt[1], pt[2], pt[3], pt[4]};
  int r, s;
  r = ref_orient2d(p);
  s = pred_orient2d_st(st, p[0], p[1], p[2]);
  if (r != s && mism[0]++ < 5)
    fprintf(stderr, "orient2d mismatch %a %a / %a %a / %a %a: %d vs ref %d\n", p[0][0], p[0][1],
            p[1][0], p[1][1], p[2][0], p[2][1], s, r);
  r = ref_incircle(p);
  s = pred_incircle_st(st, p[0], p[1], p[2], p[3]);
  if (r != s && mism[1]++ < 5) fprintf(stderr, "incircle mismatch: %d vs ref %d\n", s, r);
  int o = ref_orient3d(p);
  s = pred_orient3d_st(st, p[0], p[1], p[2], p[3]);
  if (o != s && mism[2]++ < 5)
    fprintf(stderr, "orient3d mismatch (%a %a %a) ...: %d vs ref %d\n", p[0][0], p[0][1],
            p[0][2], s, o);
  r = ref_insphere(p);
  s = pred_insphere_st(st, p[0], p[1], p[2], p[3], p[4]);
  if (r != s && mism[3]++ < 5) fprintf(stderr, "insphere mismatch: %d vs ref %d\n", s, r);
  /* the staged filters of the Delaunay kernel (static box bound, magnitudes
   * bound, small-integer exactness): never a wrong sign, PRED_ZERO only for 0 */
  {
    double lo[3], hi[3], ext[3];
    for (int k = 0; k < 3; k++) {
      lo[k] = hi[k] = p[0][k];
      for (int i = 1; i < 5; i++) {
        lo[k] = fmin(lo[k], p[i][k]);
        hi[k] = fmax(hi[k], p[i][k]);
      }
      ext[k] = hi[k] - lo[k];
    }
    int f = pred_insphere_filter_s(p[0], p[1], p[2], p[3], p[4], pred_static_eps(ext, 5));
    if (f && (f == PRED_ZERO ? r != 0 : f != r) && mism[3]++ < 5)
      fprintf(stderr, "insphere staged filter: %d vs ref %d\n", f, r);
    f = pred_orient3d_filter_s(p[0], p[1], p[2], p[3], pred_static_eps(ext, 3));
    if (f && (f == PRED_ZERO ? o != 0 : f != o) && mism[2]++ < 5)
      fprintf(stderr, "orient3d staged filter: %d vs ref %d\n", f, o);
    staged_decided += f != 0;
    /* the kernel's (SIMD) determinant is the scalar one bit for bit */
    double dv = pred_insphere_det(p[0], p[1], p[2], p[3], p[4]);
    double ds = pred_insphere_det_scalar(p[0], p[1], p[2], p[3], p[4]);
    if (!(isnan(dv) && isnan(ds)) && memcmp(&dv, &ds, sizeof dv) && mism[3]++ < 5)
      fprintf(stderr, "insphere det %a differs from the scalar %a\n", dv, ds);
  }
  if (o != 0 && r == 0) {
    /* perturbed insphere on a positively oriented tet */
    if (o < 0) {
      const double *t = p[0];
      p[0] = p[1];
      p[1] = t;
    }
    uint32_t id[5];
    for (int i = 0; i < 5; i++) {
      int fresh;
      do {
        id[i] = (uint32_t)(rnd() % 1000);
        fresh = 1;
        for (int j = 0; j < i; j++) fresh &= id[j] != id[i];
      } while (!fresh);
    }
    int ref = ref_insphere_sos(p, id);
    int got = pred_insphere_sos_st(st, p[0], p[1], p[2], p[3], p[4], id[0], id[1], id[2],
                                   id[3], id[4]);
    sos_checked++;
    if ((ref != got || got == 0) && sos_mism++ < 5)
      fprintf(stderr, "insphere_sos mismatch: %d vs ref %d\n", got, ref);
    /* even permutations of abcd must agree (the perturbation is symmetric) */
    int alt = pred_insphere_sos_st(st, p[1], p[2], p[0], p[3], p[4], id[1], id[2], id[0], id[3],
                                   id[4]);
    if (alt != got && sos_mism++ < 5) fprintf(stderr, "insphere_sos not symmetric\n");
  }
}

/* ---------------------------------------------------------------- classification */

static void check_classify(void) {
  /* point on segment */
  double a[3] = {0, 0, 0}, b[3] = {4, 2, 6}, m[3] = {2, 1, 3}, o[3] = {6, 3, 9},
         off[3] = {2, 1, 3.0000000000000004};
  CHECK(pred_point_segment(m, a, b) == PRED_PS_INTERIOR);
  CHECK(pred_point_segment(a, a, b) == PRED_PS_A);
  CHECK(pred_point_segment(b, a, b) == PRED_PS_B);
  CHECK(pred_point_segment(o, a, b) == PRED_PS_OFF);
  CHECK(pred_point_segment(off, a, b) == PRED_PS_OFF);
  CHECK(pred_collinear3d(a, b, o));
  CHECK(!pred_collinear3d(a, b, off));
  /* the rounding of a point of the open segment */
  CHECK(pred_segment_rounds_to(a, b, m));  /* exactly on it */
  CHECK(pred_segment_rounds_to(a, b, off)); /* z one ulp up: a point with t a little above 1/2 rounds to it */
  double far[3] = {2, 1, 3.000000000000002}, beyond[3] = {4.000000000000001, 2, 6};
  CHECK(!pred_segment_rounds_to(a, b, far));
  CHECK(!pred_segment_rounds_to(a, b, o));
  CHECK(!pred_segment_rounds_to(a, b, beyond));
  {
    /* the double-rounded midpoint of an oblique edge: off the line, yet the
     * rounding of the true midpoint; two ulps further it is not */
    double p[3] = {0.1, 0.2, 0.3}, q[3] = {0.7, 1.1, 1.9}, h[3], h2[3];
    for (int d = 0; d < 3; d++) h[d] = (p[d] + q[d]) * 0.5, h2[d] = h[d];
    h2[2] = nextafter(nextafter(h[2], 2), 2);
    CHECK(!pred_collinear3d(p, q, h));
    CHECK(pred_segment_rounds_to(p, q, h));
    CHECK(!pred_segment_rounds_to(p, q, h2));
    /* an axis-parallel segment: the other coordinates must be equal */
    double x0[3] = {0, 0, 0}, x1[3] = {1, 0, 0}, up[3] = {0.5, 1e-20, 0}, on[3] = {0.5, 0, 0};
    CHECK(!pred_segment_rounds_to(x0, x1, up));
    CHECK(pred_segment_rounds_to(x0, x1, on));
  }

  /* segment/triangle on integer constructions: target T = la A + mu B + nu C
   * (triangle scaled by s = la + mu + nu), segment T + d .. T - 2d */
  long bad = 0;
  for (int it = 0; it < 20000; it++) {
    int A[3], B[3], C[3], D[3];
    for (int k = 0; k < 3; k++) {
      A[k] = rint_in(-9, 9);
      B[k] = rint_in(-9, 9);
      C[k] = rint_in(-9, 9);
      D[k] = rint_in(-9, 9);
    }
    int w[3];
    int kind = rint_in(0, 4); /* 0 interior, 1 edge, 2 vertex, 3 outside, 4 endpoint */
    for (int k = 0; k < 3; k++) w[k] = rint_in(1, 5);
    if (kind == 1) w[rint_in(0, 2)] = 0;
    if (kind == 2) {
      int v = rint_in(0, 2);
      w[(v + 1) % 3] = w[(v + 2) % 3] = 0;
    }
    if (kind == 3) w[rint_in(0, 2)] = -rint_in(1, 5);
    int s = w[0] + w[1] + w[2];
    if (s <= 0) continue;
    double ta[3], tb[3], tc[3], p[3], q[3];
    for (int k = 0; k < 3; k++) {
      ta[k] = (double)A[k] * s;
      tb[k] = (double)B[k] * s;
      tc[k] = (double)C[k] * s;
      double t = (double)w[0] * A[k] + (double)w[1] * B[k] + (double)w[2] * C[k];
      p[k] = t + (kind == 4 ? 0 : D[k]);
      q[k] = t - 2.0 * D[k];
    }
    if (!pred_orient3d(ta, tb, tc, q) || pred_collinear3d(ta, tb, tc)) continue;
    double qq[3] = {q[0] + D[0], q[1] + D[1], q[2] + D[2]}; /* = T - d, off the plane */
    if (kind == 4 && !pred_orient3d(ta, tb, tc, qq)) continue;
    pred_st r;
    pred_segment_triangle(p, q, ta, tb, tc, &r);
    int ok;
    switch (kind) {
    case 0: ok = r.type == PRED_ST_MEET && r.seg == PRED_SEG_INTERIOR && r.tri == PRED_TRI_INTERIOR; break;
    case 1: {
      int e = w[0] == 0 ? 0 : (w[1] == 0 ? 1 : 2);
      ok = r.type == PRED_ST_MEET && r.tri == PRED_TRI_EDGE && r.index == e;
      break;
    }
    case 2: {
      int v = w[0] ? 0 : (w[1] ? 1 : 2);
      ok = r.type == PRED_ST_MEET && r.tri == PRED_TRI_VERTEX && r.index == v;
      break;
    }
    case 3: ok = r.type == PRED_ST_DISJOINT; break;
    default: ok = r.type == PRED_ST_MEET && r.seg == PRED_SEG_P && r.tri == PRED_TRI_INTERIOR; break;
    }
    if (!ok && bad++ < 5)
      fprintf(stderr, "segment_triangle kind %d: type %d seg %d tri %d index %d\n", kind, r.type,
              r.seg, r.tri, r.index);
  }
  CHECKF(bad == 0, "%ld segment/triangle misclassifications", bad);
  /* a segment parallel to and off the plane is disjoint; in the plane coplanar */
  double t0[3] = {0, 0, 0}, t1[3] = {1, 0, 0}, t2[3] = {0, 1, 0};
  double p0[3] = {0.2, 0.2, 1}, p1[3] = {0.3, 0.2, 1}, c0[3] = {0.2, 0.2, 0}, c1[3] = {5, 5, 0};
  pred_st r;
  CHECK(pred_segment_triangle(p0, p1, t0, t1, t2, &r) == PRED_ST_DISJOINT);
  CHECK(pred_segment_triangle(c0, c1, t0, t1, t2, &r) == PRED_ST_COPLANAR);
}

/* Known signs, independent of the reference code. */
static void check_conventions(void) {
  double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0, 0, 1};
  double in[3] = {0.25, 0.25, 0.25}, out[3] = {2, 2, 2}, on[3] = {1, 1, 0};
  CHECK(pred_orient3d(a, b, c, d) == 1);
  CHECK(pred_orient3d(a, c, b, d) == -1);
  CHECK(pred_insphere(a, b, c, d, in) == 1);
  CHECK(pred_insphere(a, b, c, d, out) == -1);
  CHECK(pred_insphere(a, b, c, d, on) == 0);
  CHECK(pred_orient2d(a, b, c) == 1);
  CHECK(pred_incircle(a, b, c, in) == 1);
  CHECK(pred_incircle(a, b, c, out) == -1);
  CHECK(pred_incircle(a, b, c, on) == 0);
  /* on the sphere: the point with the largest index is outside */
  CHECK(pred_insphere_sos(a, b, c, d, on, 0, 1, 2, 3, 4) == -1);
  /* coplanar circle test and the ghost rule */
  double q[3] = {0.5, 0.5, 0}, far[3] = {3, 3, 0}, under[3] = {0.2, 0.2, -1};
  CHECK(pred_incircle3d(NULL, a, b, c, q) == 1);
  CHECK(pred_incircle3d(NULL, a, b, c, far) == -1);
  CHECK(pred_incircle3d(NULL, a, b, c, on) == 0);
  /* ghost (a,c,b,INF): INF on the side orient3d(a,c,b,.) > 0, i.e. z < 0 */
  CHECK(pred_ghost_conflict_sos(NULL, a, c, b, under, 0, 2, 1, 9) == 1);
  CHECK(pred_ghost_conflict_sos(NULL, a, c, b, d, 0, 2, 1, 9) == -1);
  CHECK(pred_ghost_conflict_sos(NULL, a, c, b, q, 0, 2, 1, 9) == 1);
  CHECK(pred_ghost_conflict_sos(NULL, a, c, b, far, 0, 2, 1, 9) == -1);
  CHECK(pred_ghost_conflict_sos(NULL, a, c, b, on, 0, 2, 1, 9) == -1); /* p largest */
  /* on the circle, b largest: replace b by on=(1,1,0) in (a,c,b): (a,c,on) has
   * the orientation of (a,c,b) -> conflict */
  CHECK(pred_ghost_conflict_sos(NULL, a, c, b, on, 0, 2, 10, 9) == 1);
  /* extreme magnitudes take the exact paths */
  double h0[3] = {-DBL_MAX, -DBL_MAX, 0}, h1[3] = {DBL_MAX, -DBL_MAX, 0},
         h2[3] = {-DBL_MAX, DBL_MAX, 0}, h3[3] = {0, 0, DBL_MAX};
  CHECK(pred_orient3d(h0, h1, h2, h3) == 1);
  double s0[3] = {0, 0, 0}, s1[3] = {DBL_TRUE_MIN, 0, 0}, s2[3] = {0, DBL_TRUE_MIN, 0},
         s3[3] = {0, 0, DBL_TRUE_MIN}, s4[3] = {DBL_TRUE_MIN, DBL_TRUE_MIN, DBL_TRUE_MIN};
  CHECK(pred_orient3d(s0, s1, s2, s3) == 1);
  CHECK(pred_insphere(s0, s1, s2, s3, s4) == 0);
  CHECK(pred_insphere(s0, s1, s2, s3, in) == -1);
}

int main(int argc, char **argv) {
  long cases = 10000;
#if defined(__SANITIZE_ADDRESS__)
  cases = 4000; /* the sanitizer pass: a smaller sample (the Release pass runs 100k) */
#endif
  for (int i = 1; i + 1 < argc; i++) {
    if (!strcmp(argv[i], "--cases")) cases = atol(argv[i + 1]);
    if (!strcmp(argv[i], "--seed")) rs = strtoull(argv[i + 1], NULL, 10) | 1;
  }
  init_sphere();
  REQUIRE(nsph >= 20);
  check_conventions();
  check_classify();
  pred_stats st;
  memset(&st, 0, sizeof st);
  for (int g = 0; g < NGEN; g++) {
    long before[4] = {mism[0], mism[1], mism[2], mism[3]};
    for (long i = 0; i < cases; i++) {
      double pt[5][3];
      gen(g, pt);
      check_case(&st, pt);
    }
    fflush(stdout);
    printf("%-12s %ld cases: mismatches orient2d %ld incircle %ld orient3d %ld insphere %ld\n",
           gen_name[g], cases, mism[0] - before[0], mism[1] - before[1], mism[2] - before[2],
           mism[3] - before[3]);
  }
  printf("insphere_sos: %ld tie cases checked, %ld mismatches\n", sos_checked, sos_mism);
  static const char *kn[4] = {"orient2d", "orient3d", "incircle", "insphere"};
  for (int k = 0; k < PRED_NKINDS; k++)
    printf("%-9s filter %llu dd %llu exact %llu wide %llu symbolic %llu\n", kn[k],
           (unsigned long long)st.n[k][PRED_S_FILTER], (unsigned long long)st.n[k][PRED_S_DD],
           (unsigned long long)st.n[k][PRED_S_EXACT], (unsigned long long)st.n[k][PRED_S_WIDE],
           (unsigned long long)st.n[k][PRED_S_SYMBOLIC]);
  CHECKF(mism[0] + mism[1] + mism[2] + mism[3] == 0, "%ld mismatches",
         mism[0] + mism[1] + mism[2] + mism[3]);
  CHECK(sos_mism == 0);
  /* the sample must exercise every stage, or it proves little */
  for (int k = 0; k < PRED_NKINDS; k++) {
    CHECK(st.n[k][PRED_S_FILTER] > 0);
    CHECK(st.n[k][PRED_S_EXACT] > 0);
    CHECK(st.n[k][PRED_S_WIDE] > 0);
  }
  CHECK(st.n[PRED_K_INSPHERE][PRED_S_DD] > (uint64_t)cases); /* the sphere generators reach it */
  CHECK(sos_checked > cases / 100);
  CHECK(staged_decided > cases); /* the staged filters decided a good share */
  CHECK(st.n[PRED_K_INSPHERE][PRED_S_SYMBOLIC] > 0);
  return test_done("test_predicates");
}
