/* vf_util.c -- allocation, union-find, arrays, sorting and the clock. */
#define _POSIX_C_SOURCE 200809L
#include "vf_util.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double vf_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int vf_uf_init(vf_uf *u, uint32_t n) {
  u->n = n;
  u->parent = vf_alloc(n, sizeof *u->parent);
  u->size = vf_alloc(n, sizeof *u->size);
  if (!u->parent || !u->size) {
    vf_uf_free(u);
    return -1;
  }
  for (uint32_t i = 0; i < n; i++) {
    u->parent[i] = i;
    u->size[i] = 1;
  }
  return 0;
}

void vf_uf_free(vf_uf *u) {
  free(u->parent);
  free(u->size);
  u->parent = u->size = NULL;
  u->n = 0;
}

uint32_t vf_uf_find(vf_uf *u, uint32_t x) {
  while (u->parent[x] != x) {
    u->parent[x] = u->parent[u->parent[x]];
    x = u->parent[x];
  }
  return x;
}

void vf_uf_union(vf_uf *u, uint32_t a, uint32_t b) {
  a = vf_uf_find(u, a);
  b = vf_uf_find(u, b);
  if (a == b) return;
  /* The smaller root index wins on equal sizes: results never depend on order
   * of memory, only on the sequence of unions. */
  if (u->size[a] < u->size[b] || (u->size[a] == u->size[b] && b < a)) {
    uint32_t t = a;
    a = b;
    b = t;
  }
  u->parent[b] = a;
  u->size[a] += u->size[b];
}

int vf_u32v_push_grow(vf_u32v *a, uint32_t x) {
  if (a->n == a->cap) {
    size_t nc = a->cap ? 2 * a->cap : 16;
    uint32_t *nv = vf_realloc(a->v, nc, sizeof *nv);
    if (!nv) return -1;
    a->v = nv;
    a->cap = nc;
  }
  a->v[a->n++] = x;
  return 0;
}

void vf_u32v_free(vf_u32v *a) {
  free(a->v);
  a->v = NULL;
  a->n = a->cap = 0;
}

int vf_sort_u64(uint64_t *keys, size_t n, uint64_t *tmp) {
  if (n < 2) return 0;
  uint64_t *own = NULL;
  if (!tmp) {
    own = tmp = vf_alloc(n, sizeof *tmp);
    if (!tmp) return -1;
  }
  uint64_t or_all = 0;
  for (size_t i = 0; i < n; i++) or_all |= keys[i];
  uint64_t *src = keys, *dst = tmp;
  size_t count[2048];
  for (int shift = 0; shift < 64; shift += 11) {
    if (((or_all >> shift) & 0x7ff) == 0) continue; /* all digits zero: pass is a no-op */
    memset(count, 0, sizeof count);
    for (size_t i = 0; i < n; i++) count[(src[i] >> shift) & 0x7ff]++;
    size_t sum = 0;
    for (int d = 0; d < 2048; d++) {
      size_t c = count[d];
      count[d] = sum;
      sum += c;
    }
    for (size_t i = 0; i < n; i++) dst[count[(src[i] >> shift) & 0x7ff]++] = src[i];
    uint64_t *t = src;
    src = dst;
    dst = t;
  }
  if (src != keys) memcpy(keys, src, n * sizeof *keys);
  free(own);
  return 0;
}

void vf_sort3(uint32_t v[3]) {
  uint32_t t;
  if (v[0] > v[1]) { t = v[0]; v[0] = v[1]; v[1] = t; }
  if (v[1] > v[2]) { t = v[1]; v[1] = v[2]; v[2] = t; }
  if (v[0] > v[1]) { t = v[0]; v[0] = v[1]; v[1] = t; }
}

int vf_sort_order(const uint64_t *key, size_t n, uint64_t maxkey, uint32_t *perm) {
  uint64_t *k = vf_alloc(2 * n + 1, sizeof(uint64_t));
  uint32_t *tv = vf_alloc(n + 1, sizeof(uint32_t));
  if (!k || !tv) {
    free(k);
    free(tv);
    return -1;
  }
  memcpy(k, key, n * sizeof *k);
  for (size_t i = 0; i < n; i++) perm[i] = (uint32_t)i;
  vf_sort_kv(k, perm, n, maxkey, k + n, tv);
  free(k);
  free(tv);
  return 0;
}

static int cmp_u32(const void *a, const void *b) {
  uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
  return (x > y) - (x < y);
}

void vf_sort_u32(uint32_t *v, size_t n) {
  if (n > 64) {
    qsort(v, n, sizeof *v, cmp_u32);
    return;
  }
  for (size_t i = 1; i < n; i++) {
    uint32_t x = v[i];
    size_t j = i;
    while (j > 0 && v[j - 1] > x) {
      v[j] = v[j - 1];
      j--;
    }
    v[j] = x;
  }
}

void vf_sort_kv(uint64_t *key, uint32_t *val, size_t n, uint64_t maxkey, uint64_t *tk,
                uint32_t *tv) {
  int bits = 0;
  while (bits < 64 && (maxkey >> bits)) bits++;
  uint64_t *sk = key, *dk = tk;
  uint32_t *sv = val, *dv = tv;
  static const int D = 11;
  size_t count[1 << 11];
  for (int shift = 0; shift < bits; shift += D) {
    memset(count, 0, sizeof count);
    for (size_t i = 0; i < n; i++) count[(sk[i] >> shift) & ((1u << D) - 1)]++;
    size_t sum = 0;
    for (int d = 0; d < (1 << D); d++) {
      size_t c = count[d];
      count[d] = sum;
      sum += c;
    }
    for (size_t i = 0; i < n; i++) {
      size_t o = count[(sk[i] >> shift) & ((1u << D) - 1)]++;
      dk[o] = sk[i];
      dv[o] = sv[i];
    }
    uint64_t *t = sk;
    sk = dk;
    dk = t;
    uint32_t *u = sv;
    sv = dv;
    dv = u;
  }
  if (sk != key) {
    memcpy(key, sk, n * sizeof *key);
    memcpy(val, sv, n * sizeof *val);
  }
}

static uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

static uint64_t point_hash(const double *p) {
  uint64_t b[3];
  memcpy(b, p, sizeof b);
  return mix64(b[0] ^ mix64(b[1] ^ mix64(b[2] + 0x9e3779b97f4a7c15ULL)));
}

int vf_cmp_point_bits(uint64_t ha, const double *a, uint64_t hb, const double *b) {
  if (ha != hb) return ha < hb ? -1 : 1;
  uint64_t x[3], y[3];
  memcpy(x, a, sizeof x);
  memcpy(y, b, sizeof y);
  for (int k = 0; k < 3; k++)
    if (x[k] != y[k]) return x[k] < y[k] ? -1 : 1;
  return 0;
}

int vf_sort_points_bits(const double *xyz, uint32_t n, const uint32_t *tie, uint32_t *ord,
                        uint64_t *keys) {
  uint64_t *key = vf_alloc((size_t)n + 1, sizeof(uint64_t)), *tk = vf_alloc((size_t)n + 1, sizeof(uint64_t));
  uint64_t *hk = vf_alloc((size_t)n + 1, sizeof(uint64_t));
  uint32_t *tv = vf_alloc((size_t)n + 1, sizeof(uint32_t));
  if (!key || !tk || !hk || !tv) {
    free(key);
    free(tk);
    free(hk);
    free(tv);
    return -1;
  }
  for (uint32_t i = 0; i < n; i++) {
    key[i] = point_hash(xyz + 3 * (size_t)i);
    hk[i] = key[i] >> 31;
    ord[i] = i;
  }
  /* The radix sort on the hashes' top 33 bits (three 11-bit passes, not six),
   * the whole hashes gathered in that order: the runs sharing those bits are
   * ordered by the insertion below, which compares the whole hash first, so
   * the order is that of the whole hashes. Such runs are as rare as equal
   * hashes of different points, the hash being uniform. */
  vf_sort_kv(hk, ord, n, UINT64_MAX >> 31, tk, tv);
  free(hk);
  for (uint32_t i = 0; i < n; i++) tk[i] = key[ord[i]];
  uint64_t *t = key;
  key = tk;
  tk = t;
  /* runs of equal top bits (bit-identical points, or rare collisions): order
   * by hash, then bits, then tie-break, by insertion (runs are short) */
  for (size_t i = 0; i < n;) {
    size_t j = i + 1;
    while (j < n && key[j] >> 31 == key[i] >> 31) j++;
    for (size_t a = i + 1; a < j; a++) {
      uint32_t x = ord[a];
      uint64_t kx = key[a];
      size_t b = a;
      while (b > i) {
        int c = vf_cmp_point_bits(key[b - 1], xyz + 3 * (size_t)ord[b - 1], kx, xyz + 3 * (size_t)x);
        uint32_t ty = tie ? tie[ord[b - 1]] : ord[b - 1], tx = tie ? tie[x] : x;
        if (c < 0 || (c == 0 && ty < tx)) break;
        ord[b] = ord[b - 1];
        key[b] = key[b - 1];
        b--;
      }
      ord[b] = x;
      key[b] = kx;
    }
    i = j;
  }
  if (keys) memcpy(keys, key, (size_t)n * sizeof *keys);
  free(key);
  free(tk);
  free(tv);
  return 0;
}

/* Decimal m * 10^e with m < 10^19 (exact in a 64-bit integer) and |e| <= 27.
 * m < 2^53 and |e| <= 22: both operands are exact doubles, one IEEE
 * operation rounds correctly. Otherwise, with a 64-bit extended significand,
 * m and 10^|e| (= 5^|e| 2^|e|, 5^27 < 2^64) are exact long doubles and one
 * extended operation gives r within half an extended ulp of the true value
 * x. A double midpoint in r's binade has its 11 extra significand bits equal
 * to 0x400; when r's extra bits are at least 2 away from it no midpoint lies
 * between x and r, so rounding r to double rounds x. The results lie within
 * [1e-27, 1e46]: no subnormal, no overflow. Returns 0 when undecided. */
static int fast_decimal(uint64_t m, int e, double *out) {
  static const double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                 1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  if (m < ((uint64_t)1 << 53) && e >= -22 && e <= 22) {
    double d = (double)m;
    *out = e < 0 ? d / p10[-e] : d * p10[e];
    return 1;
  }
#if LDBL_MANT_DIG == 64 && FLT_EVAL_METHOD == 0 && defined(__x86_64__)
  if (e < -27 || e > 27) return 0;
  /* exact literals: 10^k = 5^k 2^k with 5^k < 2^64 for k <= 27 */
  static const long double lp10[28] = {
      1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
      1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
      1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};
  long double r = e < 0 ? (long double)m / lp10[-e] : (long double)m * lp10[e];
  /* the x87 format: the 64-bit significand (explicit leading bit) first */
  uint64_t sig;
  memcpy(&sig, &r, sizeof sig);
  uint64_t low = sig & 0x7FF;
  if (low >= 0x3FE && low <= 0x402) return 0;
  *out = (double)r;
  return 1;
#else
  return 0;
#endif
}

double vf_strtod(const char *s, char **end) {
  const char *p = s;
  int neg = 0;
  if (*p == '+' || *p == '-') neg = *p++ == '-';
  /* m: the significant digits (those from the first nonzero one on, nd of
   * them; more than 19 may not fit: strtod's business), any: a digit seen,
   * e: the decimal exponent of m's last digit. m wraps harmlessly while nd
   * passes 19. */
  uint64_t m = 0;
  const char *q0 = p;
  unsigned d;
  while (*p == '0') p++;
  const char *q1 = p;
  while ((d = (unsigned)(unsigned char)*p - '0') <= 9) {
    m = 10 * m + d;
    p++;
  }
  long nd = p - q1, e = 0;
  int any = p > q0;
  if (*p == '.') {
    p++;
    q0 = p;
    if (m == 0)
      while (*p == '0') p++;
    q1 = p;
    while ((d = (unsigned)(unsigned char)*p - '0') <= 9) {
      m = 10 * m + d;
      p++;
    }
    nd += p - q1;
    e = -(long)(p - q0);
    any |= p > q0;
  }
  if (nd > 19) return strtod(s, end);
  if (!any) return strtod(s, end);
  if (*p == 'e' || *p == 'E') {
    const char *q = p + 1;
    int eneg = 0, x = 0, nx = 0;
    if (*q == '+' || *q == '-') eneg = *q++ == '-';
    while (*q >= '0' && *q <= '9') {
      if (x < 10000) x = 10 * x + (*q - '0');
      nx++;
      q++;
    }
    if (nx) {
      e += eneg ? -x : x;
      p = q;
    }
  }
  /* what strtod could read on (hex, inf, nan, a second point): its business */
  if ((*p >= '0' && *p <= '9') || (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
      *p == '.')
    return strtod(s, end);
  double v;
  if (m == 0)
    v = 0.0;
  else if (e < -30 || e > 30 || !fast_decimal(m, (int)e, &v))
    return strtod(s, end);
  if (end) *end = (char *)(uintptr_t)p; /* strtod's signature drops const too */
  return neg ? -v : v;
}
