/* test_vf_num.c -- the verifier's predicates against plain rational
 * arithmetic (mpq, no filter) on random, nearly degenerate, exactly degenerate
 * and badly scaled inputs; and their sign conventions. */
#include "test.h"
#include "vf_num.h"
#include "vf_util.h"

#include <gmp.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

static uint64_t rng = 88172645463325252ULL;
static double rnd(void) {
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return (double)(rng >> 11) / 9007199254740992.0;
}

static int q_orient3d(const double *a, const double *b, const double *c, const double *d) {
  mpq_t m[3][3], t, s;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) mpq_init(m[i][j]);
  mpq_inits(t, s, NULL);
  const double *p[3] = {b, c, d};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      mpq_set_d(m[i][j], p[i][j]);
      mpq_set_d(t, a[j]);
      mpq_sub(m[i][j], m[i][j], t);
    }
  mpq_set_ui(s, 0, 1);
  for (int j = 0; j < 3; j++) {
    mpq_t u, v;
    mpq_inits(u, v, NULL);
    mpq_mul(u, m[1][(j + 1) % 3], m[2][(j + 2) % 3]);
    mpq_mul(v, m[1][(j + 2) % 3], m[2][(j + 1) % 3]);
    mpq_sub(u, u, v);
    mpq_mul(u, u, m[0][j]);
    mpq_add(s, s, u);
    mpq_clears(u, v, NULL);
  }
  int r = mpq_sgn(s);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) mpq_clear(m[i][j]);
  mpq_clears(t, s, NULL);
  return r;
}

/* sign of the 4x4 determinant rows (p - e, |p - e|^2) by Laplace expansion */
static void det_rec(mpq_t out, mpq_t m[4][4], int n, int *rows, int col) {
  if (col == n) {
    mpq_set_ui(out, 1, 1);
    return;
  }
  mpq_t acc, sub;
  mpq_inits(acc, sub, NULL);
  int sign = 1;
  for (int i = 0; i < n; i++) {
    if (!rows[i]) continue;
    rows[i] = 0;
    det_rec(sub, m, n, rows, col + 1);
    rows[i] = 1;
    mpq_mul(sub, sub, m[i][col]);
    if (sign > 0)
      mpq_add(acc, acc, sub);
    else
      mpq_sub(acc, acc, sub);
    sign = -sign;
  }
  mpq_set(out, acc);
  mpq_clears(acc, sub, NULL);
}

static int q_insphere(const double *a, const double *b, const double *c, const double *d,
                      const double *e) {
  mpq_t m[4][4], t, r;
  const double *p[4] = {a, b, c, d};
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) mpq_init(m[i][j]);
  mpq_inits(t, r, NULL);
  for (int i = 0; i < 4; i++) {
    mpq_set_ui(m[i][3], 0, 1);
    for (int j = 0; j < 3; j++) {
      mpq_set_d(m[i][j], p[i][j]);
      mpq_set_d(t, e[j]);
      mpq_sub(m[i][j], m[i][j], t);
      mpq_mul(t, m[i][j], m[i][j]);
      mpq_add(m[i][3], m[i][3], t);
    }
  }
  int rows[4] = {1, 1, 1, 1};
  det_rec(r, m, 4, rows, 0);
  /* positive-oriented abcd (det[b-a,c-a,d-a] > 0): e inside <=> this det < 0 */
  int s = -mpq_sgn(r) * q_orient3d(a, b, c, d);
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) mpq_clear(m[i][j]);
  mpq_clears(t, r, NULL);
  return s;
}

/* sign of the incircle determinant in the (i, j) plane, for a b c in either
 * orientation: +1 when d is inside the circle through them */
static int q_incircle(const double *a, const double *b, const double *c, const double *d, int i,
                      int j) {
  mpq_t m[3][3], t, det, u;
  const double *p[3] = {a, b, c};
  for (int r = 0; r < 3; r++)
    for (int k = 0; k < 3; k++) mpq_init(m[r][k]);
  mpq_inits(t, det, u, NULL);
  for (int r = 0; r < 3; r++) {
    mpq_set_d(m[r][0], p[r][i]);
    mpq_set_d(t, d[i]);
    mpq_sub(m[r][0], m[r][0], t);
    mpq_set_d(m[r][1], p[r][j]);
    mpq_set_d(t, d[j]);
    mpq_sub(m[r][1], m[r][1], t);
    mpq_mul(m[r][2], m[r][0], m[r][0]);
    mpq_mul(t, m[r][1], m[r][1]);
    mpq_add(m[r][2], m[r][2], t);
  }
  mpq_set_ui(det, 0, 1);
  for (int k = 0; k < 3; k++) { /* expansion along the first row, by the rule of Sarrus */
    mpq_mul(t, m[0][k], m[1][(k + 1) % 3]);
    mpq_mul(t, t, m[2][(k + 2) % 3]);
    mpq_add(det, det, t);
    mpq_mul(u, m[0][k], m[1][(k + 2) % 3]);
    mpq_mul(u, u, m[2][(k + 1) % 3]);
    mpq_sub(det, det, u);
  }
  double a2[3] = {a[i], a[j], 0}, b2[3] = {b[i], b[j], 0}, c2[3] = {c[i], c[j], 0}, t2[3] = {a[i], a[j], 1};
  int s = mpq_sgn(det) * q_orient3d(a2, b2, c2, t2);
  for (int r = 0; r < 3; r++)
    for (int k = 0; k < 3; k++) mpq_clear(m[r][k]);
  mpq_clears(t, det, u, NULL);
  return s;
}

static void point(double *p, int mode, double scale) {
  for (int k = 0; k < 3; k++) {
    double x = rnd();
    if (mode == 1) x = floor(x * 4) / 4; /* grid: many exact degeneracies */
    p[k] = x * scale;
  }
}

/* vf_strtod against the C library's strtod on one string: the same bits, the
 * same end. */
static int strtod_differs(const char *str) {
  char *e1, *e2;
  double a = strtod(str, &e1), b = vf_strtod(str, &e2);
  if (e1 != e2 || memcmp(&a, &b, sizeof a)) {
    fprintf(stderr, "vf_strtod(\"%s\") = %.17g (end +%d), strtod %.17g (end +%d)\n", str, b,
            (int)(e2 - str), a, (int)(e1 - str));
    return 1;
  }
  return 0;
}

/* Random doubles printed as the meshers print them, random digit strings,
 * decimals next to the midpoint of two doubles (the extended-precision path's
 * hard cases) and odd syntax. */
static void test_strtod(void) {
  static const char *odd[] = {"0", "-0", "+0.0", "-0e99999", ".5", "5.", ".", "-", "+", "e5",
                              "1e", "1e+", "1e-5", "1E5x", "0x1p3", "inf", "-nan", " 1.5",
                              "1.5.3", "1e400", "1e-400", "4.9406564584124654e-324",
                              "1.7976931348623157e308", "123456789012345678901234", "9007199254740993",
                              "0.000000000000000000000000000001", "1,5", "1.5#c", "12 3"};
  int bad = 0, n = 0;
  for (size_t i = 0; i < sizeof odd / sizeof *odd; i++, n++) bad += strtod_differs(odd[i]);
  char buf[96];
  for (int it = 0; it < 600000; it++, n++) {
    int mode = it % 6;
    double x = (rnd() - 0.5) * pow(10.0, (double)(int)(rnd() * 60 - 30));
    if (mode == 0) snprintf(buf, sizeof buf, "%.17g", x);
    else if (mode == 1) snprintf(buf, sizeof buf, "%.16g", x);
    else if (mode == 2) snprintf(buf, sizeof buf, "%.*e", (int)(rnd() * 20), x);
    else if (mode == 3) { /* near the midpoint of x and its successor */
      double y = nextafter(x, INFINITY);
      long double mid = ((long double)x + (long double)y) / 2;
      snprintf(buf, sizeof buf, "%.*Lg", 17 + (int)(rnd() * 4), mid);
    } else if (mode == 4) { /* random digits, point and exponent */
      int nd = 1 + (int)(rnd() * 21), pt = (int)(rnd() * (nd + 1)), k = 0;
      if (rnd() < 0.5) buf[k++] = '-';
      for (int d = 0; d < nd; d++) {
        if (d == pt) buf[k++] = '.';
        buf[k++] = (char)('0' + (int)(rnd() * 10));
      }
      if (rnd() < 0.5) k += snprintf(buf + k, sizeof buf - (size_t)k, "e%d", (int)(rnd() * 70 - 35));
      buf[k] = '\0';
    } else
      snprintf(buf, sizeof buf, "%.15g", (double)(float)x);
    bad += strtod_differs(buf);
  }
  CHECKF(bad == 0, "vf_strtod differs from strtod on %d of %d strings", bad, n);
}

/* vf_insphere's filter terms (SSE2) against Shewchuk's scalar code: the same
 * bits, on random points of many magnitudes and signs, nearly cospherical
 * ones and exact zeros among the coordinates. */
static void test_insphere_terms(void) {
  int bad = 0, n = 0;
  for (int it = 0; it < 400000; it++, n++) {
    double p[5][3];
    double sc = pow(2.0, (double)(int)(rnd() * 200 - 100));
    for (int i = 0; i < 5; i++)
      for (int k = 0; k < 3; k++) {
        double x = (rnd() - 0.5) * sc;
        if (it % 7 == 0 && rnd() < 0.3) x = 0;
        if (it % 11 == 0 && i > 0) x = p[0][k] + (rnd() - 0.5) * sc * 1e-12;
        if (it % 13 == 0) x = ldexp(rnd() - 0.5, -1060 + (int)(rnd() * 30)); /* subnormal products */
        p[i][k] = x;
      }
    double d1, m1, d2, m2;
    vf_insphere_terms(p[0], p[1], p[2], p[3], p[4], &d1, &m1);
    vf_insphere_terms_scalar(p[0], p[1], p[2], p[3], p[4], &d2, &m2);
    if (memcmp(&d1, &d2, sizeof d1) || memcmp(&m1, &m2, sizeof m1)) {
      if (bad < 5) fprintf(stderr, "insphere terms differ: det %a %a perm %a %a\n", d1, d2, m1, m2);
      bad++;
    }
  }
  CHECKF(bad == 0, "insphere filter terms differ from the scalar code on %d of %d inputs", bad, n);
}

/* vf_sort_points_bits: the points in the one order by (hash, bits, tie), bit-identical
 * copies together, each key the point's own hash (that of a sort of one point). */
static void test_sort_points(void) {
  enum { N = 20000 };
  static double p[3 * N];
  static uint32_t ord[N], tie[N];
  static uint64_t key[N];
  for (int i = 0; i < N; i++) {
    for (int k = 0; k < 3; k++) p[3 * i + k] = (double)(int)(rnd() * 40) / 8; /* many copies */
    if (i % 5 == 0) p[3 * i] = rnd();
    tie[i] = (uint32_t)(N - 1 - i);
  }
  int bad = 0;
  for (int pass = 0; pass < 2; pass++) {
    const uint32_t *t = pass ? tie : NULL;
    CHECK(vf_sort_points_bits(p, N, t, ord, key) == 0);
    static uint8_t seen[N];
    memset(seen, 0, sizeof seen);
    for (int i = 0; i < N; i++) {
      if (ord[i] >= N || seen[ord[i]]++) bad++;
      if (i % 97 == 0) { /* the key is the point's hash */
        uint32_t o1;
        uint64_t k1;
        CHECK(vf_sort_points_bits(p + 3 * (size_t)ord[i], 1, NULL, &o1, &k1) == 0);
        bad += k1 != key[i];
      }
      if (i == 0) continue;
      int c = vf_cmp_point_bits(key[i - 1], p + 3 * (size_t)ord[i - 1], key[i], p + 3 * (size_t)ord[i]);
      uint32_t ta = t ? t[ord[i - 1]] : ord[i - 1], tb = t ? t[ord[i]] : ord[i];
      if (c > 0 || (c == 0 && ta >= tb)) bad++;
      if (c != 0 && !memcmp(p + 3 * (size_t)ord[i - 1], p + 3 * (size_t)ord[i], 3 * sizeof(double)))
        bad++; /* equal points, different keys */
    }
  }
  CHECKF(bad == 0, "vf_sort_points_bits: %d entries out of order", bad);
}

int main(void) {
  test_strtod();
  test_sort_points();
  test_insphere_terms();
  vf_num nm;
  vf_num_init(&nm);
  /* conventions */
  double o[3] = {0, 0, 0}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
  double in[3] = {0.25, 0.25, 0.25}, out[3] = {2, 2, 2}, on[3] = {1, 1, 1};
  CHECK(vf_orient3d(&nm, o, x, y, z) == 1);
  CHECK(vf_orient3d(&nm, o, y, x, z) == -1);
  CHECK(vf_insphere(&nm, o, x, y, z, in) == 1);
  CHECK(vf_insphere(&nm, o, x, y, z, out) == -1);
  CHECK(vf_insphere(&nm, o, x, y, z, on) == 0); /* (1,1,1) is on the sphere through o,x,y,z */
  CHECK(vf_orient2d(&nm, o, x, y, 0, 1) == 1);
  CHECK(vf_orient2d(&nm, o, y, x, 0, 1) == -1);
  double mid2[3] = {0.5, 0.5, 9}, far2[3] = {2, 2, 0}, on2[3] = {1, 1, 0};
  CHECK(vf_incircle2d(&nm, o, x, y, mid2, 0, 1) == 1);
  CHECK(vf_incircle2d(&nm, o, x, y, far2, 0, 1) == -1);
  CHECK(vf_incircle2d(&nm, o, x, y, on2, 0, 1) == 0); /* (1,1) is on the circle through o, x, y */

  int bad = 0, n = 0;
  static const double scales[] = {1, 1e-10, 1e25, 1e-120, 1e150};
  for (int si = 0; si < 5; si++) {
    vf_num nm2;
    vf_num_init(&nm2);
    for (int it = 0; it < 3000; it++) {
      int mode = it % 3; /* 0 random, 1 grid, 2 nearly degenerate */
      double p[5][3];
      for (int i = 0; i < 5; i++) point(p[i], mode == 2 ? 1 : mode, scales[si]);
      if (mode == 2) /* one ulp away from the grid */
        for (int i = 3; i < 5; i++)
          p[i][it % 3] = p[i][it % 3] != 0 ? nextafter(p[i][it % 3], INFINITY) : 0x1p-52 * scales[si];
      vf_num_range(&nm2, &p[0][0], 15);
      int o3 = vf_orient3d(&nm2, p[0], p[1], p[2], p[3]);
      int q3 = q_orient3d(p[0], p[1], p[2], p[3]);
      bad += o3 != q3;
      int o2 = vf_orient2d(&nm2, p[0], p[1], p[2], it % 3, (it + 1) % 3);
      double a2[3] = {p[0][it % 3], p[0][(it + 1) % 3], 0}, b2[3] = {p[1][it % 3], p[1][(it + 1) % 3], 0},
             c2[3] = {p[2][it % 3], p[2][(it + 1) % 3], 0};
      /* orient2d in (i, j) equals orient3d of the lifted triangle with a point above */
      double t2[3] = {a2[0], a2[1], 1};
      bad += o2 != q_orient3d(a2, b2, c2, t2);
      if (o2 != 0) { /* incircle needs a b c counterclockwise */
        const double *pa = o2 > 0 ? p[0] : p[1], *pb = o2 > 0 ? p[1] : p[0];
        int ic = vf_incircle2d(&nm2, pa, pb, p[2], p[3], it % 3, (it + 1) % 3);
        bad += ic != q_incircle(pa, pb, p[2], p[3], it % 3, (it + 1) % 3);
      }
      if (o3 != 0) {
        int i3 = vf_insphere(&nm2, p[0], p[1], p[2], p[3], p[4]);
        int qi = o3 > 0 ? q_insphere(p[0], p[1], p[2], p[3], p[4])
                        : q_insphere(p[1], p[0], p[2], p[3], p[4]);
        int ii = o3 > 0 ? i3 : vf_insphere(&nm2, p[1], p[0], p[2], p[3], p[4]);
        bad += ii != qi;
      }
      n++;
    }
    printf("scale %g: filter %llu/%llu/%llu exact %llu/%llu/%llu (orient3d/insphere/orient2d), filter %s\n",
           scales[si], (unsigned long long)nm2.n_filter[0], (unsigned long long)nm2.n_filter[1],
           (unsigned long long)nm2.n_filter[2], (unsigned long long)nm2.n_exact[0],
           (unsigned long long)nm2.n_exact[1], (unsigned long long)nm2.n_exact[2],
           nm2.filter_ok ? "on" : "off (out of range)");
    if (si < 3) CHECK(nm2.filter_ok && nm2.n_exact[VF_P_INSPHERE] > 0 && nm2.n_filter[VF_P_INSPHERE] > 0);
    if (si < 3) CHECK(nm2.n_exact[VF_P_INCIRCLE] > 0 && nm2.n_filter[VF_P_INCIRCLE] > 0);
    if (si >= 3) CHECK(!nm2.filter_ok);
    vf_num_clear(&nm2);
  }
  CHECKF(bad == 0, "%d of %d cases disagree with rational arithmetic", bad, n);
  /* orient3d's exact stage in expansions (the filter on): points rounded onto
   * random planes, some moved by an ulp -- nearly all of them undecided by the
   * filter */
  vf_num nm3;
  vf_num_init(&nm3);
  int bad3 = 0, badf = 0;
  for (int it = 0; it < 20000; it++) {
    double p[4][3], u[3], v[3], o0[3];
    for (int k = 0; k < 3; k++) o0[k] = rnd() * 10 - 5, u[k] = rnd() - 0.5, v[k] = rnd() - 0.5;
    for (int i = 0; i < 4; i++) {
      double s = rnd() * 4 - 2, w = rnd() * 4 - 2;
      for (int k = 0; k < 3; k++) p[i][k] = o0[k] + s * u[k] + w * v[k];
      if (it % 4 == 0 && i == 3) p[i][it % 3] = nextafter(p[i][it % 3], it % 8 ? INFINITY : -INFINITY);
    }
    if (it % 5 == 0) memcpy(p[3], p[0], sizeof p[0]); /* a repeated point: exactly 0 */
    vf_num_range(&nm3, &p[0][0], 12);
    int want = q_orient3d(p[0], p[1], p[2], p[3]);
    bad3 += vf_orient3d(&nm3, p[0], p[1], p[2], p[3]) != want;
    /* the same points through vf_o3d_fixed (a, b, c fixed): the same signs */
    vf_o3d_fix fx;
    vf_o3d_fix_init(&fx, p[0], p[1], p[2]);
    badf += vf_o3d_fixed(&nm3, &fx, p[3]) != want;
  }
  CHECKF(badf == 0, "%d of 20000 vf_o3d_fix calls disagree with rational arithmetic", badf);
  printf("near-coplanar orient3d: %llu by the filter, %llu exact (expansions)\n",
         (unsigned long long)nm3.n_filter[VF_P_ORIENT3D], (unsigned long long)nm3.n_exact[VF_P_ORIENT3D]);
  CHECK(nm3.filter_ok && nm3.n_exact[VF_P_ORIENT3D] > 10000);
  CHECKF(bad3 == 0, "%d of 20000 near-coplanar orient3d disagree with rational arithmetic", bad3);
  vf_num_clear(&nm3);
  /* the centroid predicates (filtered): points whose coordinates sum to
   * nearly 3 u or lie on the line through the centroid, against rationals */
  vf_num nm4;
  vf_num_init(&nm4);
  int bad4 = 0;
  static const double cscales[] = {1, 1e-20, 1e20};
  for (int it = 0; it < 30000; it++) {
    double sc = cscales[it % 3], q[5][3];
    for (int i = 0; i < 5; i++) point(q[i], it % 2, sc);
    if (it % 4 == 1) /* u on the centroid's line through v (in the plane (0,1)), rounded */
      for (int k = 0; k < 2; k++) {
        double g = (q[2][k] + q[3][k] + q[4][k]) / 3;
        q[0][k] = g + (q[1][k] - g) * 0.5;
      }
    if (it % 4 == 2) /* u at the rounded centroid, maybe an ulp off */
      for (int k = 0; k < 3; k++) {
        q[0][k] = (q[2][k] + q[3][k] + q[4][k]) / 3;
        if (it % 8 == 2) q[0][k] = nextafter(q[0][k], INFINITY);
      }
    vf_num_range(&nm4, &q[0][0], 15);
    mpq_t qx, qy, t, g[2], d[2];
    mpq_inits(qx, qy, t, g[0], g[1], d[0], d[1], NULL);
    for (int k = 0; k < 2; k++) { /* g = centroid - u, d = v - u, exactly */
      mpq_set_d(g[k], q[2][k]);
      mpq_set_d(t, q[3][k]);
      mpq_add(g[k], g[k], t);
      mpq_set_d(t, q[4][k]);
      mpq_add(g[k], g[k], t);
      mpq_set_ui(t, 3, 1);
      mpq_div(g[k], g[k], t);
      mpq_set_d(t, q[0][k]);
      mpq_sub(g[k], g[k], t);
      mpq_set_d(d[k], q[1][k]);
      mpq_sub(d[k], d[k], t);
    }
    mpq_mul(qx, d[0], g[1]);
    mpq_mul(qy, d[1], g[0]);
    mpq_sub(qx, qx, qy);
    int want_o = mpq_sgn(qx), want_c = -mpq_sgn(g[it % 2]);
    bad4 += vf_orient2d_centroid(&nm4, q[0], q[1], q[2], q[3], q[4], 0, 1) != want_o;
    bad4 += vf_cmp_centroid(&nm4, q[0], q[2], q[3], q[4], it % 2) != want_c;
    mpq_clears(qx, qy, t, g[0], g[1], d[0], d[1], NULL);
  }
  printf("centroid predicates: %llu by the filter, %llu exact\n",
         (unsigned long long)nm4.n_filter[VF_P_CENTROID], (unsigned long long)nm4.n_exact[VF_P_CENTROID]);
  CHECK(nm4.filter_ok && nm4.n_exact[VF_P_CENTROID] > 1000 && nm4.n_filter[VF_P_CENTROID] > 1000);
  CHECKF(bad4 == 0, "%d of 60000 centroid predicates disagree with rational arithmetic", bad4);
  vf_num_clear(&nm4);
  vf_num_clear(&nm);
  return test_done("test_vf_num");
}
