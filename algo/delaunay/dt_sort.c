/* dt_sort.c -- insertion order for phase 1: biased randomized insertion order
 * (BRIO, Amenta, Choi & Rote 2003) with Hilbert order inside each round.
 *
 * Each point draws a round (seeded): the last round gets about 3/4 of the
 * points, the one before 3/16, and so on; each round is sorted along a 3D
 * Hilbert curve over a cube around the bounding box, with a grid of about 64
 * cells per point of the round (at most 21 bits per axis). Rounds give the randomization that bounds the expected work; the
 * curve gives short walks and cache locality. */
#include "dt_internal.h"

#include <string.h>

/* Spreads the 21 low bits of x to every third bit. */
static uint64_t spread3(uint64_t x) {
  x &= 0x1fffffULL;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

/* Hilbert index of the cell (x, y, z), b bits each (1 <= b <= 21):
 * Skilling's transform of the axes to the "transposed" Hilbert index
 * ("Programming the Hilbert curve", AIP Conf. Proc. 707, 2004), then bit
 * interleaving. */
static uint64_t hilbert(uint32_t x, uint32_t y, uint32_t z, int b) {
  uint32_t X[3] = {x, y, z};
  const uint32_t M = 1u << (b - 1);
  /* Branch-free (the branches are coin flips): if bit Q of axis i is set,
   * invert the low bits of axis 0, else exchange the low bits of axes 0, i. */
  for (uint32_t Q = M; Q > 1; Q >>= 1) {
    uint32_t P = Q - 1;
    for (int i = 0; i < 3; i++) {
      uint32_t set = 0u - ((X[i] & Q) != 0);
      uint32_t t = (X[0] ^ X[i]) & P & ~set;
      X[0] ^= (P & set) | t;
      X[i] ^= t;
    }
  }
  X[1] ^= X[0]; /* Gray encode */
  X[2] ^= X[1];
  uint32_t t = 0;
  for (uint32_t Q = M; Q > 1; Q >>= 1)
    if (X[2] & Q) t ^= Q - 1;
  X[0] ^= t;
  X[1] ^= t;
  X[2] ^= t;
  return spread3(X[0]) << 2 | spread3(X[1]) << 1 | spread3(X[2]);
}

/* Bits per axis of the Hilbert keys of a round of c points: about 64 cells
 * per point, so that a cell rarely holds two (finer keys only cost time). */
static int level_bits(size_t c) {
  int b = 2;
  while (b < 21 && ((size_t)1 << (3 * (b - 2))) < c) b++;
  return b;
}

/* The Hilbert keys of points [i0, i1) (one thread's share: the keys are
 * independent, so the threads do not change them). */
typedef struct key_job {
  const double *xyz;
  const uint8_t *lev;
  const int *bits;
  double lo[3], scale;
  uint64_t *key;
  uint32_t i0, i1;
} key_job;

static void *key_run(void *arg) {
  const key_job *J = arg;
  for (uint32_t i = J->i0; i < J->i1; i++) {
    const double *p = J->xyz + 3 * (size_t)i;
    int b = J->bits[J->lev[i]];
    uint32_t c[3];
    for (int k = 0; k < 3; k++) {
      double q = (p[k] * 0.5 - J->lo[k] * 0.5) * J->scale;
      c[k] = q <= 0 ? 0 : (q >= (double)((1u << 21) - 1) ? (1u << 21) - 1 : (uint32_t)q);
      c[k] >>= 21 - b;
    }
    J->key[i] = hilbert(c[0], c[1], c[2], b);
  }
  return NULL;
}

/* Points below which the keys are computed by one thread. */
#define DT_SORT_PAR_MIN 65536u

size_t dt_brio_scratch(uint32_t n) {
  return (size_t)n * sizeof(uint64_t) + core_sort_perm_scratch(n) + (size_t)n;
}

cdt3_status dt_brio_order(cdt3_ctx *ctx, const double *xyz, uint32_t n, core_rng *rng, int fine,
                          int threads, void *scratch, uint32_t *order, uint32_t *levs, int *nlev) {
  for (uint32_t i = 0; i < n; i++) order[i] = i;
  *nlev = 1;
  levs[0] = 0;
  levs[1] = n;
  if (n < 2) return CDT3_OK;
  double lo[3], hi[3];
  for (int k = 0; k < 3; k++) lo[k] = hi[k] = xyz[k];
  for (uint32_t i = 1; i < n; i++)
    for (int k = 0; k < 3; k++) {
      double v = xyz[3 * (size_t)i + k];
      if (v < lo[k]) lo[k] = v;
      if (v > hi[k]) hi[k] = v;
    }
  /* One scale for all axes (cubic cells). Computed in halves so that the
   * extent cannot overflow even for coordinates near DBL_MAX. */
  double ext = 0;
  for (int k = 0; k < 3; k++) {
    double e = hi[k] * 0.5 - lo[k] * 0.5;
    if (e > ext) ext = e;
  }
  /* q = (p - lo) / 2 * scale lies in [0, 2^21 - 1] */
  double scale = ext > 0 ? (double)((1u << 21) - 1) / ext : 0.0;
  if (!(scale < 1e300)) scale = 0.0; /* extent subnormal-tiny: one cell */
  /* per point: key, then the sort's scratch, then lev (in scratch when given) */
  uint64_t *key = scratch ? scratch : core_malloc(ctx, (size_t)n * sizeof(uint64_t));
  void *sbuf = scratch ? (void *)(key + n) : NULL;
  uint8_t *lev = scratch ? (uint8_t *)sbuf + core_sort_perm_scratch(n) : core_malloc(ctx, (size_t)n);
  if (!key || !lev) {
    if (!scratch) core_free(ctx, key), core_free(ctx, lev);
    return CDT3_ELIMIT;
  }
  /* Rounds: point i goes to round L with probability (3/4) 4^-L (two random
   * bits per level), round L inserted before round L-1; the last round holds
   * about 3/4 of the points. Sequential passes only: random access into the
   * points would cost more than the sort. */
  enum { MAXLEV = DT_MAXLEV };
  size_t count[MAXLEV + 1] = {0};
  for (uint32_t i = 0; i < n; i++) {
    uint64_t r = core_rng_next(rng);
    int L = 0;
    while (L < MAXLEV && (r & 3) == 0) {
      r >>= 2;
      L++;
    }
    lev[i] = (uint8_t)L;
    count[L]++;
  }
  int bits[MAXLEV + 1];
  for (int L = 0; L <= MAXLEV; L++) bits[L] = fine ? 21 : level_bits(count[L]);
  key_job J[DT_MAXTHREADS];
  int nj = threads < 1 || n < DT_SORT_PAR_MIN ? 1 : threads > DT_MAXTHREADS ? DT_MAXTHREADS : threads;
  for (int k = 0; k < nj; k++) {
    J[k] = (key_job){xyz, lev, bits, {lo[0], lo[1], lo[2]}, scale, key,
                     (uint32_t)((uint64_t)n * (uint64_t)k / (uint64_t)nj),
                     (uint32_t)((uint64_t)n * (uint64_t)(k + 1) / (uint64_t)nj)};
  }
  dt_run_threads(key_run, J, sizeof J[0], nj);
  /* counting sort by decreasing level (stable) into order/tkey */
  size_t start[MAXLEV + 2], pos = 0;
  for (int L = MAXLEV; L >= 0; L--) {
    start[L] = pos;
    pos += count[L];
  }
  size_t fill[MAXLEV + 1];
  memcpy(fill, start, sizeof fill);
  for (uint32_t i = 0; i < n; i++) {
    size_t d = fill[lev[i]]++;
    order[d] = i;
  }
  if (!scratch) core_free(ctx, lev);
  *nlev = 0;
  cdt3_status st = CDT3_OK;
  for (int L = MAXLEV; !st && L >= 0; L--) {
    /* each round along the curve (stable: ties keep point order) */
    if (count[L] > 1) st = core_sort_perm_buf(ctx, key, order + start[L], count[L], sbuf);
    if (count[L]) {
      levs[*nlev] = (uint32_t)start[L];
      levs[++*nlev] = (uint32_t)(start[L] + count[L]);
    }
  }
  if (!scratch) core_free(ctx, key);
  return st;
}
