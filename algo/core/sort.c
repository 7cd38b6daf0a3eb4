/* sort.c -- a stable radix sort of indices by 64-bit keys, for the sorts of
 * the preparation (hundreds of thousands of records; qsort's comparator
 * calls and element moves cost several times more). */
#include "core.h"

#include <string.h>

size_t core_sort_perm_scratch(size_t n) {
  return 2 * n * sizeof(uint64_t) + n * sizeof(uint32_t) + (n < 65536 ? 256 : 65536) * sizeof(uint32_t);
}

/* The sort with k0 (2n keys), p1 (n ids) and cnt (the digit counters) given. */
static void sort_perm(const uint64_t *key, uint32_t *perm, size_t n, uint64_t *k0, uint32_t *p1,
                      uint32_t *cnt) {
  uint64_t *k1 = k0 + n, all_or = 0, all_and = ~(uint64_t)0;
  for (size_t i = 0; i < n; i++) {
    k0[i] = key[perm[i]];
    all_or |= k0[i], all_and &= k0[i];
  }
  uint32_t *p0 = perm;
  /* stable passes of 16-bit digits (8-bit for few keys, whose counters
   * would cost more than the keys), least significant first; a digit that
   * is the same in every key is skipped */
  int w = n < 65536 ? 8 : 16;
  uint64_t mask = ((uint64_t)1 << w) - 1;
  for (int shift = 0; shift < 64; shift += w) {
    if ((((all_or ^ all_and) >> shift) & mask) == 0) continue;
    memset(cnt, 0, ((size_t)mask + 1) * sizeof(uint32_t));
    for (size_t i = 0; i < n; i++) cnt[(k0[i] >> shift) & mask]++;
    uint32_t sum = 0;
    for (size_t d = 0; d <= mask; d++) {
      uint32_t c = cnt[d];
      cnt[d] = sum;
      sum += c;
    }
    for (size_t i = 0; i < n; i++) {
      uint32_t j = cnt[(k0[i] >> shift) & mask]++;
      k1[j] = k0[i];
      p1[j] = p0[i];
    }
    uint64_t *tk = k0;
    k0 = k1, k1 = tk;
    uint32_t *tp = p0;
    p0 = p1, p1 = tp;
  }
  if (p0 != perm) /* an odd number of passes: the result is in the scratch */
    memcpy(perm, p0, n * sizeof(uint32_t));
}

cdt3_status core_sort_perm_buf(cdt3_ctx *ctx, const uint64_t *key, uint32_t *perm, size_t n, void *buf) {
  if (n < 2) return CDT3_OK;
  if (buf) {
    uint64_t *k0 = buf;
    uint32_t *p1 = (uint32_t *)(void *)(k0 + 2 * n);
    sort_perm(key, perm, n, k0, p1, p1 + n);
    return CDT3_OK;
  }
  uint64_t *k0 = core_malloc(ctx, 2 * n * sizeof(uint64_t));
  uint32_t *p1 = core_malloc(ctx, n * sizeof(uint32_t));
  uint32_t *cnt = core_malloc(ctx, (n < 65536 ? 256 : 65536) * sizeof(uint32_t));
  cdt3_status st = k0 && p1 && cnt ? CDT3_OK : CDT3_ELIMIT;
  if (!st) sort_perm(key, perm, n, k0, p1, cnt);
  core_free(ctx, k0), core_free(ctx, p1), core_free(ctx, cnt);
  return st;
}

cdt3_status core_sort_perm(cdt3_ctx *ctx, const uint64_t *key, uint32_t *perm, size_t n) {
  return core_sort_perm_buf(ctx, key, perm, n, NULL);
}

cdt3_status core_sort_records(cdt3_ctx *ctx, void *a, size_t elt, size_t n, const uint64_t *major,
                              const uint64_t *minor) {
  if (n < 2) return CDT3_OK;
  uint32_t *perm = core_malloc(ctx, n * sizeof(uint32_t));
  char *tmp = core_malloc(ctx, n * elt), *src = a;
  cdt3_status st = perm && tmp ? CDT3_OK : CDT3_ELIMIT;
  for (size_t i = 0; !st && i < n; i++) perm[i] = (uint32_t)i;
  if (!st && minor) st = core_sort_perm(ctx, minor, perm, n);
  if (!st) st = core_sort_perm(ctx, major, perm, n);
  if (!st) {
    for (size_t i = 0; i < n; i++) memcpy(tmp + i * elt, src + (size_t)perm[i] * elt, elt);
    memcpy(a, tmp, n * elt);
  }
  core_free(ctx, perm);
  core_free(ctx, tmp);
  return st;
}
