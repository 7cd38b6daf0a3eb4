/* vf_util.h -- small helpers shared by the verifier's modules: checked
 * allocation, union-find, a growable uint32 array. No globals; no geometry. */
#ifndef VF_UTIL_H
#define VF_UTIL_H

#include <stddef.h>
#include <stdint.h>

#define VF_NONE UINT32_MAX /* "no id" in every uint32 id array */

/* malloc/calloc/realloc that return NULL on failure or size overflow
 * (count*size is checked); the caller owns the result and frees it with free(). */
void *vf_alloc(size_t count, size_t size);
void *vf_zalloc(size_t count, size_t size);
void *vf_realloc(void *p, size_t count, size_t size);

/* Union-find on 0..n-1 with path halving and union by size. */
typedef struct vf_uf {
  uint32_t *parent, *size;
  uint32_t n;
} vf_uf;
int vf_uf_init(vf_uf *u, uint32_t n); /* 0 ok, -1 out of memory */
void vf_uf_free(vf_uf *u);
uint32_t vf_uf_find(vf_uf *u, uint32_t x);
void vf_uf_union(vf_uf *u, uint32_t a, uint32_t b);

/* Growable array of uint32 (n used, cap allocated). */
typedef struct vf_u32v {
  uint32_t *v;
  size_t n, cap;
} vf_u32v;
/* Appends x: 0 ok, -1 out of memory. The room check is inline (hot loops push
 * per element); vf_u32v_push_grow makes room. */
int vf_u32v_push_grow(vf_u32v *a, uint32_t x);
static inline int vf_u32v_push(vf_u32v *a, uint32_t x) {
  if (a->n < a->cap) {
    a->v[a->n++] = x;
    return 0;
  }
  return vf_u32v_push_grow(a, x);
}
void vf_u32v_free(vf_u32v *a);

/* Sorts n uint64 keys ascending (LSD radix sort; deterministic). tmp, when
 * given, must hold n elements; otherwise one is allocated. Returns 0 or -1. */
int vf_sort_u64(uint64_t *keys, size_t n, uint64_t *tmp);

/* Sorts n (key, val) pairs by key, stably (LSD radix, 11-bit digits, only the
 * digits below maxkey's top bit). tk/tv: scratch of n elements each. */
void vf_sort_kv(uint64_t *key, uint32_t *val, size_t n, uint64_t maxkey, uint64_t *tk,
                uint32_t *tv);

/* Orders the n points xyz (3 doubles each) so that points with bit-identical
 * coordinates are consecutive: by a 64-bit hash of the coordinate bits, then
 * the bits themselves, then tie[i] (NULL: i). Linear (radix sort). ord gets
 * the point indices, key (when not NULL) the hash of each ord[i]. 0 ok, -1
 * out of memory. */
int vf_sort_points_bits(const double *xyz, uint32_t n, const uint32_t *tie, uint32_t *ord,
                        uint64_t *key);
/* Compares two points (with their hashes) as vf_sort_points_bits orders them:
 * < 0, 0 (bit-identical), > 0. */
int vf_cmp_point_bits(uint64_t ka, const double *a, uint64_t kb, const double *b);

/* strtod(s, end) of the C locale, bit for bit and stopping at the same
 * character: plain decimals of at most 19 significant digits and a decimal
 * exponent within 27 are converted by one correctly rounded operation (exact
 * operands; through x87 extended precision, with a fallback to strtod when
 * the result could lie within an extended ulp of a double midpoint);
 * everything else goes to strtod itself. */
double vf_strtod(const char *s, char **end);

/* Seconds of a monotonic clock (for the reported times only). */
double vf_seconds(void);

/* The verifier's version (the project's, set by the build). */
#ifndef VF_VERSION
#define VF_VERSION "unknown"
#endif

/* Sorts the three ids ascending. */
void vf_sort3(uint32_t v[3]);
/* Stable sort order: perm[0..n) receives the indices 0..n-1 ordered by
 * key[perm[i]] (equal keys in index order); keys at most maxkey; key is
 * left as it is. 0 or -1 (out of memory). */
int vf_sort_order(const uint64_t *key, size_t n, uint64_t maxkey, uint32_t *perm);
/* Sorts n ids ascending (insertion sort when short, else qsort). */
void vf_sort_u32(uint32_t *v, size_t n);

#endif
