/* rank.c -- a segment-aware tie-break order of the points (plc_tiebreak_rank).
 *
 * The symbolic perturbation of insphere (delaunay.h) resolves four coplanar
 * cocircular points abcd, seen as a quad with diagonal ab, by the diagonal not
 * incident to the highest-ranked corner. When ab is a segment and c, d are the
 * apexes of two triangular facets on ab, ab is an edge of the Delaunay
 * tetrahedralization exactly when c or d has the highest rank of the four;
 * otherwise phase 2 has to split ab although no Steiner point is needed. Such
 * "quads" are found exactly (orient3d, incircle3d), then a greedy pass picks
 * the points from the highest rank down: always the point with the largest
 * score = (undecided quads where it is an apex) - (undecided quads where it is
 * a diagonal end); picking a point decides all its undecided quads (it is
 * their highest corner), which updates the scores of their other corners.
 * Ties of score go to the larger id, so with no quad the order is the
 * identity. Deterministic; O(n log n + quads log n) after the quad search,
 * which is linear in the segment-facet incidences (quadratic only in the
 * number of facets on one segment). */
#include "prep.h"
#include "predicates.h"

#include <string.h>

/* The apex of segment ab in facet f when f is a single triangle, else PLC_NONE. */
static uint32_t tri_apex(const plc_prep *pp, uint32_t f, uint32_t a, uint32_t b) {
  if (plc_prep_facet_npolys(pp, f) != 1) return PLC_NONE;
  uint32_t p = pp->fct_poly[f];
  if (plc_prep_poly_nverts(pp, p) != 3) return PLC_NONE;
  const uint32_t *v = plc_prep_poly_verts(pp, p);
  for (int k = 0; k < 3; k++)
    if (v[k] != a && v[k] != b) return v[k];
  return PLC_NONE;
}

static void proj(const double *p, int k, double out[2]) {
  out[0] = p[(k + 1) % 3];
  out[1] = p[(k + 2) % 3];
}

/* For d coplanar with the non-degenerate triangle abc: c and d lie strictly
 * on opposite sides of the line ab (exact, in a projection that keeps abc
 * non-degenerate). */
static int opposite_sides(const double *a, const double *b, const double *c, const double *d) {
  for (int k = 0; k < 3; k++) {
    double pa[2], pb[2], pc[2], pd[2];
    proj(a, k, pa);
    proj(b, k, pb);
    proj(c, k, pc);
    int sc = pred_orient2d(pa, pb, pc);
    if (!sc) continue;
    proj(d, k, pd);
    return pred_orient2d(pa, pb, pd) == -sc;
  }
  return 0;
}

/* Max-heap of keys (score + 2^31) << 32 | point: larger score, then larger id. */
static void heap_push(uint64_t *h, size_t *n, uint64_t key) {
  size_t i = (*n)++;
  while (i > 0 && h[(i - 1) / 2] < key) {
    h[i] = h[(i - 1) / 2];
    i = (i - 1) / 2;
  }
  h[i] = key;
}
static uint64_t heap_pop(uint64_t *h, size_t *n) {
  uint64_t top = h[0], last = h[--*n];
  size_t i = 0;
  for (;;) {
    size_t c = 2 * i + 1;
    if (c >= *n) break;
    if (c + 1 < *n && h[c + 1] > h[c]) c++;
    if (h[c] <= last) break;
    h[i] = h[c];
    i = c;
  }
  if (*n) h[i] = last;
  return top;
}
static uint64_t key_of(int32_t score, uint32_t v) {
  return ((uint64_t)((int64_t)score + 2147483648LL) << 32) | v;
}

cdt3_status plc_tiebreak_rank(const plc_prep *pp, uint32_t **rank_out, uint32_t *nquads_out) {
  cdt3_ctx *ctx = pp->ctx;
  const double *xyz = pp->plc->xyz;
  uint32_t n = pp->npoints;
  *rank_out = NULL;
  if (nquads_out) *nquads_out = 0;
  /* 1. the quads (a, b | c, d): segment ab, apexes c, d */
  uint32_t *quad = NULL;
  size_t nq = 0, capq = 0;
  uint32_t apex[8];
  for (uint32_t s = 0; s < pp->nsegs; s++) {
    uint32_t a = pp->seg[2 * (size_t)s], b = pp->seg[2 * (size_t)s + 1];
    uint32_t na = 0;
    for (uint32_t k = pp->seg_fct_start[s]; k < pp->seg_fct_start[s + 1] && na < 8; k++) {
      uint32_t c = tri_apex(pp, pp->seg_fct[k], a, b);
      if (c != PLC_NONE) apex[na++] = c;
    }
    const double *A = xyz + 3 * (size_t)a, *B = xyz + 3 * (size_t)b;
    for (uint32_t i = 0; i < na; i++)
      for (uint32_t j = i + 1; j < na; j++) {
        uint32_t c = apex[i], d = apex[j];
        if (c == d) continue;
        const double *C = xyz + 3 * (size_t)c, *D = xyz + 3 * (size_t)d;
        if (pred_orient3d(A, B, C, D) != 0 || !opposite_sides(A, B, C, D) ||
            pred_incircle3d(NULL, A, B, C, D) != 0)
          continue;
        if (core_grow(ctx, (void **)&quad, &capq, 4 * (nq + 1), sizeof(uint32_t))) {
          core_free(ctx, quad);
          return CDT3_ELIMIT;
        }
        uint32_t *q = quad + 4 * nq++;
        q[0] = a, q[1] = b, q[2] = c, q[3] = d;
      }
  }
  core_event_add(ctx, "plc.cocircular_quads", nq);
  if (nquads_out) *nquads_out = (uint32_t)nq;
  if (!nq) {
    core_free(ctx, quad);
    return CDT3_OK; /* ids are as good as any order */
  }
  /* 2. quads of each point (CSR), scores */
  uint32_t *start = core_calloc(ctx, (size_t)n + 1, sizeof(uint32_t));
  uint32_t *inc = core_malloc(ctx, 4 * nq * sizeof(uint32_t));
  int32_t *score = core_calloc(ctx, (size_t)n + 1, sizeof(int32_t));
  uint8_t *picked = core_calloc(ctx, (size_t)n + 1, 1);
  uint8_t *done = core_calloc(ctx, nq, 1);
  uint64_t *heap = core_malloc(ctx, ((size_t)n + 4 * nq) * sizeof(uint64_t));
  uint32_t *rank = core_malloc(ctx, (size_t)n * sizeof(uint32_t) + 1);
  cdt3_status st = start && inc && score && picked && done && heap && rank ? CDT3_OK : CDT3_ELIMIT;
  if (!st) {
    for (size_t k = 0; k < 4 * nq; k++) start[quad[k] + 1]++;
    for (uint32_t v = 0; v < n; v++) start[v + 1] += start[v];
    for (size_t q = 0; q < nq; q++)
      for (int k = 0; k < 4; k++) {
        uint32_t v = quad[4 * q + k];
        inc[start[v]++] = (uint32_t)q;
        score[v] += k < 2 ? -1 : 1;
      }
    for (uint32_t v = n; v > 0; v--) start[v] = start[v - 1]; /* undo the fill's shift */
    start[0] = 0;
    size_t nh = 0;
    for (uint32_t v = 0; v < n; v++) heap_push(heap, &nh, key_of(score[v], v));
    /* 3. greedy: highest rank first */
    uint32_t next = n;
    while (nh) {
      uint64_t key = heap_pop(heap, &nh);
      uint32_t v = (uint32_t)key;
      if (picked[v] || key != key_of(score[v], v)) continue; /* stale entry */
      picked[v] = 1;
      rank[v] = --next;
      for (uint32_t k = start[v]; k < start[v + 1]; k++) {
        uint32_t q = inc[k];
        if (done[q]) continue;
        done[q] = 1;
        for (int c = 0; c < 4; c++) {
          uint32_t w = quad[4 * (size_t)q + c];
          if (picked[w]) continue;
          score[w] += c < 2 ? 1 : -1; /* the quad no longer counts for w */
          heap_push(heap, &nh, key_of(score[w], w));
        }
      }
    }
    /* quads whose segment diagonal wins (an apex has the highest rank) */
    uint64_t won = 0;
    for (size_t q = 0; q < nq; q++) {
      const uint32_t *c = quad + 4 * q;
      uint32_t ra = rank[c[0]] > rank[c[1]] ? rank[c[0]] : rank[c[1]];
      uint32_t rc = rank[c[2]] > rank[c[3]] ? rank[c[2]] : rank[c[3]];
      won += rc > ra;
    }
    core_event_add(ctx, "plc.cocircular_quads_won", won);
  }
  core_free(ctx, start);
  core_free(ctx, inc);
  core_free(ctx, score);
  core_free(ctx, picked);
  core_free(ctx, done);
  core_free(ctx, heap);
  core_free(ctx, quad);
  if (st) {
    core_free(ctx, rank);
    return st;
  }
  *rank_out = rank;
  return CDT3_OK;
}
