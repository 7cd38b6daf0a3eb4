/* dt_canon.c -- canonical order and rotation of tets.
 *
 * The insertion leaves the tets in slots and rotations that depend on the
 * order in which cavities were filled (threads, walks). The canonical form
 * depends on the set of tets only:
 *   rotation  an even permutation of each tet's vertices (orientation kept):
 *             a finite tet starts with its smallest vertex id, then the
 *             smallest of the other three; a ghost keeps INF last and starts
 *             with the smallest of its three finite vertices;
 *   order     tets sorted by their rotated vertex ids (v0, v1, v2, v3), INF
 *             largest.
 * Two tets never have the same rotated ids (distinct vertex sets), so the
 * order is total. The sort is a counting sort on v0 (ids below npoints), then
 * each bucket (the tets whose smallest vertex is v0) by (v1, v2, v3). */
#define _POSIX_C_SOURCE 200809L
#include "dt_internal.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

/* Positions of the smallest vertex moved to the front by an even permutation,
 * and the three rotations of positions 1..3. */
static const uint8_t to_front[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
static const uint8_t rot3[3][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}};

/* The canonical rotation of the tet q: new vertex k is q[P[k]]. */
static inline void canon_perm(const uint32_t *q, uint8_t P[4]) {
  if (q[3] == DT_INF) {
    int m = q[1] < q[0] ? (q[2] < q[1] ? 2 : 1) : (q[2] < q[0] ? 2 : 0);
    P[0] = (uint8_t)m;
    P[1] = (uint8_t)((m + 1) % 3);
    P[2] = (uint8_t)((m + 2) % 3);
    P[3] = 3;
    return;
  }
  int m = 0;
  for (int k = 1; k < 4; k++)
    if (q[k] < q[m]) m = k;
  const uint8_t *M = to_front[m];
  uint32_t b1 = q[M[1]], b2 = q[M[2]], b3 = q[M[3]];
  int c = b2 < b1 ? (b3 < b2 ? 2 : 1) : (b3 < b1 ? 2 : 0);
  for (int k = 0; k < 4; k++) P[k] = M[rot3[c][k]];
}

static inline uint8_t perm_code(const uint8_t P[4]) {
  return (uint8_t)(P[0] | P[1] << 2 | P[2] << 4 | P[3] << 6);
}

/* Lexicographic order of (v1, v2, v3). */
static inline int tail_less(const uint32_t *a, const uint32_t *b) {
  if (a[1] != b[1]) return a[1] < b[1];
  if (a[2] != b[2]) return a[2] < b[2];
  return a[3] < b[3];
}

typedef struct {
  uint32_t v[4]; /* v[0] unused in the comparison (equal within a bucket) */
  uint32_t id;
} sort_rec;

static int cmp_rec(const void *pa, const void *pb) {
  const sort_rec *a = pa, *b = pb;
  for (int k = 1; k < 4; k++)
    if (a->v[k] != b->v[k]) return a->v[k] < b->v[k] ? -1 : 1;
  return 0;
}

/* Bucket counts of the smallest vertex, as starts: start[v] .. start[v + 1]
 * (npoints + 2 entries; the caller advances start[v + 1] while scattering). */
static uint32_t *count_buckets(cdt3_ctx *ctx, uint32_t npoints) {
  return core_calloc(ctx, (size_t)npoints + 2, sizeof(uint32_t));
}

static void prefix(uint32_t *start, uint32_t npoints) {
  uint32_t sum = 0;
  for (uint32_t v = 0; v <= npoints + 1; v++) {
    uint32_t c = start[v];
    start[v] = sum;
    sum += c;
  }
}

/* Insertion sort of the bucket [b0, b1) of o (4 ids per tet) by (v1, v2,
 * v3); a bucket holds the tets whose smallest vertex is the same, a few
 * dozen at most but for a vertex that sees the whole mesh, for which a
 * record sort is used. */
static cdt3_status sort_bucket(cdt3_ctx *ctx, pthread_mutex_t *lock, uint32_t *o, uint32_t b0,
                               uint32_t b1, sort_rec **rec, size_t *cap_rec) {
  if (b1 - b0 <= 64) {
    /* keys (v1, v2) as one 64-bit number, v3 apart: (v1, v2) is shared by at
     * most the two tets on one triangle, so the second comparison is rare */
    uint64_t key[64];
    uint32_t v3[64], n = b1 - b0, v0 = o[4 * (size_t)b0];
    for (uint32_t i = 0; i < n; i++) {
      const uint32_t *q = o + 4 * (size_t)(b0 + i);
      uint64_t k = (uint64_t)q[1] << 32 | q[2];
      uint32_t w = q[3], j = i;
      while (j > 0 && (key[j - 1] > k || (key[j - 1] == k && v3[j - 1] > w))) {
        key[j] = key[j - 1];
        v3[j] = v3[j - 1];
        j--;
      }
      key[j] = k;
      v3[j] = w;
    }
    for (uint32_t i = 0; i < n; i++) {
      uint32_t *q = o + 4 * (size_t)(b0 + i);
      q[0] = v0;
      q[1] = (uint32_t)(key[i] >> 32);
      q[2] = (uint32_t)key[i];
      q[3] = v3[i];
    }
    return CDT3_OK;
  }
  if (b1 - b0 > *cap_rec) { /* the context's allocator: one thread at a time */
    if (lock) pthread_mutex_lock(lock);
    cdt3_status st = core_grow(ctx, (void **)rec, cap_rec, b1 - b0, sizeof **rec);
    if (lock) pthread_mutex_unlock(lock);
    if (st) return CDT3_ELIMIT;
  }
  for (uint32_t i = b0; i < b1; i++) memcpy((*rec)[i - b0].v, o + 4 * (size_t)i, 16);
  qsort(*rec, b1 - b0, sizeof **rec, cmp_rec);
  for (uint32_t i = b0; i < b1; i++) memcpy(o + 4 * (size_t)i, (*rec)[i - b0].v, 16);
  return CDT3_OK;
}

/* Sorts the bucket [b0, b1) of src (the tets whose smallest vertex is the
 * same) by (v1, v2, v3) as one key of 3 x bits bits (ids below 2^bits,
 * 3 bits <= 64: a single comparison per step) and writes it to the same rows
 * of dst, every id renamed by relabel when given. At most 64 tets. */
static void sort_bucket_key(const uint32_t *src, uint32_t *dst, uint32_t b0, uint32_t b1, int bits,
                            const uint32_t *relabel) {
  uint64_t key[64];
  uint32_t n = b1 - b0, v0 = src[4 * (size_t)b0];
  const uint64_t mask = ((uint64_t)1 << bits) - 1;
  for (uint32_t i = 0; i < n; i++) {
    const uint32_t *q = src + 4 * (size_t)(b0 + i);
    uint64_t k = ((uint64_t)q[1] << bits | q[2]) << bits | q[3];
    uint32_t j = i;
    while (j > 0 && key[j - 1] > k) {
      key[j] = key[j - 1];
      j--;
    }
    key[j] = k;
  }
  uint32_t *o = dst + 4 * (size_t)b0;
  for (uint32_t i = 0; i < n; i++, o += 4) {
    uint32_t w[4] = {v0, (uint32_t)(key[i] >> (2 * bits)), (uint32_t)(key[i] >> bits & mask),
                     (uint32_t)(key[i] & mask)};
    if (relabel)
      for (int k = 0; k < 4; k++) w[k] = relabel[w[k]];
    memcpy(o, w, sizeof w);
  }
}

/* Ids per coarse bucket of dt_canonical_tets (a power of two): the tets of
 * one coarse bucket (about 7 per id) fit in the L2 cache. */
#define DT_CANON_FINE_BITS 10

/* One thread's share of dt_canonical_tets: phase 1 rotates the tets
 * [t0, t1) and counts them by coarse bucket (cnt, ncoarse entries); phase 2
 * scatters them into o from the positions cnt then holds; phase 3 sorts the
 * coarse buckets [c0, c1). Shares cover the tets and the buckets in order,
 * so the result is that of one thread. */
typedef struct canon_job {
  cdt3_ctx *ctx;
  pthread_mutex_t *lock; /* the context's allocator (NULL: one thread) */
  uint32_t *tet, *o;
  const uint32_t *relabel, *cstart;
  uint32_t t0, t1, c0, c1, ncoarse;
  uint32_t *cnt;
  int bits, keyed, phase;
  cdt3_status st;
} canon_job;

static void canon_coarse(canon_job *J) {
  const uint32_t fine = 1u << DT_CANON_FINE_BITS;
  uint32_t *tet = J->tet, *o = J->o;
  const uint32_t *cstart = J->cstart, *relabel = J->relabel;
  uint32_t start[(1u << DT_CANON_FINE_BITS) + 2];
  sort_rec *rec = NULL;
  size_t cap_rec = 0;
  cdt3_status st = CDT3_OK;
  for (uint32_t c = J->c0; c < J->c1 && !st; c++) {
    uint32_t c0 = cstart[c], c1 = cstart[c + 1];
    if (c1 - c0 < 2 && !J->keyed) continue;
    memset(start, 0, sizeof start);
    for (uint32_t i = c0; i < c1; i++) start[(o[4 * (size_t)i] & (fine - 1)) + 1]++;
    prefix(start, fine);
    uint32_t *dst = tet + 4 * (size_t)c0;
    for (uint32_t i = c0; i < c1; i++)
      memcpy(dst + 4 * (size_t)start[(o[4 * (size_t)i] & (fine - 1)) + 1]++, o + 4 * (size_t)i, 16);
    if (J->keyed) { /* each bucket sorted from dst back into o, renamed */
      uint32_t *oc = o + 4 * (size_t)c0;
      for (uint32_t v = 0; v < fine && !st; v++) {
        uint32_t b0 = start[v], b1 = start[v + 1];
        if (b1 - b0 <= 64) {
          if (b1 > b0) sort_bucket_key(dst, oc, b0, b1, J->bits, relabel);
          continue;
        }
        st = sort_bucket(J->ctx, J->lock, dst, b0, b1, &rec, &cap_rec);
        for (size_t k = 4 * (size_t)b0; k < 4 * (size_t)b1; k++)
          oc[k] = relabel ? relabel[dst[k]] : dst[k];
      }
      continue;
    }
    for (uint32_t v = 0; v < fine && !st; v++)
      if (start[v + 1] - start[v] > 1)
        st = sort_bucket(J->ctx, J->lock, dst, start[v], start[v + 1], &rec, &cap_rec);
    memcpy(o + 4 * (size_t)c0, dst, 16 * (size_t)(c1 - c0));
  }
  if (J->lock) pthread_mutex_lock(J->lock);
  core_free(J->ctx, rec);
  if (J->lock) pthread_mutex_unlock(J->lock);
  J->st = st;
}

static void *canon_run(void *arg) {
  canon_job *J = arg;
  uint32_t *tet = J->tet, *cnt = J->cnt;
  if (J->phase == 1) { /* rotate in place, count */
    uint8_t P[4];
    for (uint32_t t = J->t0; t < J->t1; t++) {
      uint32_t *q = tet + 4 * (size_t)t, r[4];
      canon_perm(q, P);
      for (int k = 0; k < 4; k++) r[k] = q[P[k]];
      memcpy(q, r, sizeof r);
      cnt[r[0] >> DT_CANON_FINE_BITS]++;
    }
  } else if (J->phase == 2) {
    for (uint32_t t = J->t0; t < J->t1; t++)
      memcpy(J->o + 4 * (size_t)cnt[tet[4 * (size_t)t] >> DT_CANON_FINE_BITS]++, tet + 4 * (size_t)t, 16);
  } else {
    canon_coarse(J);
  }
  return NULL;
}

/* Runs phase ph of the nj jobs. */
static void canon_phase(canon_job *J, int nj, int ph) {
  for (int k = 0; k < nj; k++) J[k].phase = ph;
  dt_run_threads(canon_run, J, sizeof J[0], nj);
}

/* Tets below which dt_canonical_tets uses one thread. */
#define DT_CANON_PAR_MIN 65536u

cdt3_status dt_canonical_tets(cdt3_ctx *ctx, uint32_t *tet, uint32_t nt, uint32_t npoints,
                              const uint32_t *relabel, uint32_t *buf, int threads, uint32_t **out) {
  *out = NULL;
  /* Two counting-sort passes on the smallest vertex v0, then each bucket of
   * one v0 by (v1, v2, v3): first by v0's high bits into o (one write stream
   * per coarse bucket instead of one per id, which would scatter the records
   * over the whole array), then each coarse bucket by v0's low bits, from o
   * into the same range of tet (free by then) and back. */
  const uint32_t fine = 1u << DT_CANON_FINE_BITS;
  uint32_t ncoarse = (uint32_t)(((size_t)npoints + fine - 1) >> DT_CANON_FINE_BITS);
  int nj = threads < 1 || nt < DT_CANON_PAR_MIN ? 1 : threads > DT_MAXTHREADS ? DT_MAXTHREADS : threads;
  uint32_t *o = buf ? buf : core_malloc(ctx, 4 * (size_t)nt * sizeof(uint32_t) + 1);
  uint32_t *cstart = count_buckets(ctx, ncoarse);
  uint32_t *cnt = core_calloc(ctx, (size_t)nj * ((size_t)ncoarse + 1), sizeof(uint32_t));
  canon_job J[DT_MAXTHREADS];
  pthread_mutex_t lock;
  int locked = nj > 1 && pthread_mutex_init(&lock, NULL) == 0;
  if (!locked) nj = 1;
  if (!o || !cstart || !cnt) {
    if (o != buf) core_free(ctx, o);
    core_free(ctx, cstart);
    core_free(ctx, cnt);
    if (locked) pthread_mutex_destroy(&lock);
    return CDT3_ELIMIT;
  }
  /* ids of bits bits make one 64-bit key of (v1, v2, v3); INF is no id here
   * (finite tets only) */
  int bits = 1;
  while (bits < 22 && ((uint64_t)1 << bits) < npoints) bits++;
  int keyed = 3 * bits <= 64; /* then relabel is applied on the way */
  for (int k = 0; k < nj; k++) {
    J[k] = (canon_job){ctx, locked ? &lock : NULL, tet, o, relabel, cstart,
                       (uint32_t)((uint64_t)nt * (uint64_t)k / (uint64_t)nj),
                       (uint32_t)((uint64_t)nt * (uint64_t)(k + 1) / (uint64_t)nj), 0, 0, ncoarse,
                       cnt + (size_t)k * ((size_t)ncoarse + 1), bits, keyed, 0, CDT3_OK};
  }
  canon_phase(J, nj, 1);
  /* coarse bucket c starts at cstart[c]; job k scatters after jobs 0..k-1 */
  uint32_t sum = 0;
  for (uint32_t c = 0; c < ncoarse; c++) {
    cstart[c] = sum;
    for (int k = 0; k < nj; k++) {
      uint32_t n = J[k].cnt[c];
      J[k].cnt[c] = sum;
      sum += n;
    }
  }
  cstart[ncoarse] = sum;
  canon_phase(J, nj, 2);
  /* the coarse buckets split by their tets */
  uint32_t c = 0;
  for (int k = 0; k < nj; k++) {
    uint32_t until = (uint32_t)((uint64_t)nt * (uint64_t)(k + 1) / (uint64_t)nj);
    J[k].c0 = c;
    while (c < ncoarse && (k == nj - 1 || cstart[c + 1] <= until)) c++;
    J[k].c1 = c;
  }
  canon_phase(J, nj, 3);
  cdt3_status st = CDT3_OK;
  for (int k = 0; k < nj; k++)
    if (J[k].st) st = J[k].st;
  if (locked) pthread_mutex_destroy(&lock);
  core_free(ctx, cnt);
  core_free(ctx, cstart);
  if (st) {
    if (o != buf) core_free(ctx, o);
    return st;
  }
  if (relabel && !keyed)
    for (size_t k = 0; k < 4 * (size_t)nt; k++) o[k] = relabel[o[k]];
  *out = o;
  return CDT3_OK;
}

cdt3_status dt_canonical_layout(dt_tess *T, const uint32_t *relabel) {
  cdt3_ctx *ctx = T->ctx;
  uint32_t n = T->npoints, nt = T->ntets;
  uint32_t m = nt - T->nfree;
  uint8_t *rot = core_malloc(ctx, (size_t)nt + 1);
  uint32_t *start = count_buckets(ctx, n);
  uint32_t *perm = core_malloc(ctx, (size_t)m * sizeof(uint32_t) + 1);
  uint32_t *newid = NULL, *nvert = NULL, *nadj = NULL;
  sort_rec *rec = NULL;
  size_t cap_rec = 0;
  cdt3_status st = rot && start && perm ? CDT3_OK : CDT3_ELIMIT;
  const uint32_t *vert = T->vert, *adj = T->adj;
  uint8_t P[4];
  if (st) goto out;
  for (uint32_t t = 0; t < nt; t++) {
    if (dt_is_dead(T, t)) continue;
    canon_perm(vert + 4 * (size_t)t, P);
    rot[t] = perm_code(P);
    start[vert[4 * (size_t)t + P[0]] + 1]++;
  }
  prefix(start, n);
  for (uint32_t t = 0; t < nt; t++) {
    if (dt_is_dead(T, t)) continue;
    uint8_t c = rot[t];
    perm[start[vert[4 * (size_t)t + (c & 3)] + 1]++] = t;
  }
  for (uint32_t v = 0; v < n && !st; v++) {
    uint32_t b0 = start[v], b1 = start[v + 1];
    if (b1 - b0 < 2) continue;
    if ((st = core_grow(ctx, (void **)&rec, &cap_rec, b1 - b0, sizeof *rec))) break;
    for (uint32_t i = b0; i < b1; i++) {
      uint32_t t = perm[i];
      uint8_t c = rot[t];
      for (int k = 0; k < 4; k++) rec[i - b0].v[k] = vert[4 * (size_t)t + ((c >> (2 * k)) & 3)];
      rec[i - b0].id = t;
    }
    if (b1 - b0 > 16) {
      qsort(rec, b1 - b0, sizeof *rec, cmp_rec);
    } else {
      for (uint32_t i = 1; i < b1 - b0; i++) {
        sort_rec x = rec[i];
        uint32_t j = i;
        while (j > 0 && tail_less(x.v, rec[j - 1].v)) {
          rec[j] = rec[j - 1];
          j--;
        }
        rec[j] = x;
      }
    }
    for (uint32_t i = b0; i < b1; i++) perm[i] = rec[i - b0].id;
  }
  core_free(ctx, rec);
  rec = NULL;
  core_free(ctx, start);
  start = NULL;
  if (st) goto out;
  newid = core_malloc(ctx, (size_t)nt * sizeof(uint32_t) + 1);
  nvert = core_malloc(ctx, 4 * (size_t)m * sizeof(uint32_t) + 1);
  nadj = core_malloc(ctx, 4 * (size_t)m * sizeof(uint32_t) + 1);
  if (!newid || !nvert || !nadj) {
    st = CDT3_ELIMIT;
    goto out;
  }
  for (uint32_t i = 0; i < m; i++) newid[perm[i]] = i;
  for (uint32_t i = 0; i < m; i++) {
    uint32_t t = perm[i];
    uint8_t c = rot[t];
    for (int k = 0; k < 4; k++) {
      uint32_t ok = (c >> (2 * k)) & 3;
      uint32_t v = vert[4 * (size_t)t + ok];
      nvert[4 * (size_t)i + k] = v == DT_INF ? DT_INF : relabel[v];
      uint32_t a = adj[4 * (size_t)t + ok], u = a >> 2, j = a & 3;
      uint8_t cu = rot[u];
      uint32_t ku = 0;
      while (((cu >> (2 * ku)) & 3) != j) ku++; /* u's old face j is its new face ku */
      nadj[4 * (size_t)i + k] = 4 * newid[u] + ku;
    }
  }
  core_free(ctx, T->vert);
  core_free(ctx, T->adj);
  T->vert = nvert;
  T->adj = nadj;
  nvert = nadj = NULL;
  T->ntets = m;
  T->cap_tets = m;
  T->free_head = DT_NONE;
  T->nfree = 0;
out:
  core_free(ctx, rot);
  core_free(ctx, start);
  core_free(ctx, perm);
  core_free(ctx, newid);
  core_free(ctx, nvert);
  core_free(ctx, nadj);
  core_free(ctx, rec);
  return st;
}
