/* cl_util.c -- small containers of the classic mode (vectors, a hash of
 * triples, stamps), naming and the Steiner bounds. */
#include "classic.h"

#include <stdio.h>
#include <string.h>

cdt3_status cl_push(cdt3_ctx *ctx, cl_vec *v, uint32_t x) {
  if (v->n == v->cap && core_grow(ctx, (void **)&v->a, &v->cap, v->n + 1, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  v->a[v->n++] = x;
  return CDT3_OK;
}

void cl_vec_free(cdt3_ctx *ctx, cl_vec *v) {
  core_free(ctx, v->a);
  memset(v, 0, sizeof *v);
}

static size_t slot_of(uint32_t a, uint32_t b, uint32_t c, size_t cap) {
  uint64_t k = ((uint64_t)a * 0x9e3779b97f4a7c15ull) ^ ((uint64_t)b * 0xc2b2ae3d27d4eb4full) ^
               ((uint64_t)c * 0x165667b19e3779f9ull);
  k ^= k >> 29;
  k *= 0xbf58476d1ce4e5b9ull;
  k ^= k >> 32;
  return (size_t)(k & (cap - 1));
}

static cdt3_status grow(cdt3_ctx *ctx, cl_hash *h) {
  size_t ncap = h->cap ? 2 * h->cap : 64;
  uint32_t *key = core_malloc(ctx, 3 * ncap * sizeof(uint32_t));
  uint32_t *val = core_malloc(ctx, ncap * sizeof(uint32_t));
  if (!key || !val) {
    core_free(ctx, key);
    core_free(ctx, val);
    return CDT3_ELIMIT;
  }
  memset(val, 0xff, ncap * sizeof(uint32_t));
  for (size_t i = 0; i < h->cap; i++) {
    if (h->val[i] == CL_NONE) continue;
    const uint32_t *k = h->key + 3 * i;
    size_t j = slot_of(k[0], k[1], k[2], ncap);
    while (val[j] != CL_NONE) j = (j + 1) & (ncap - 1);
    memcpy(key + 3 * j, k, 3 * sizeof(uint32_t));
    val[j] = h->val[i];
  }
  core_free(ctx, h->key);
  core_free(ctx, h->val);
  h->key = key, h->val = val, h->cap = ncap;
  return CDT3_OK;
}

cdt3_status cl_hash_put(cdt3_ctx *ctx, cl_hash *h, uint32_t a, uint32_t b, uint32_t c, uint32_t val) {
  if (2 * (h->n + 1) > h->cap && grow(ctx, h)) return CDT3_ELIMIT;
  size_t j = slot_of(a, b, c, h->cap);
  for (;; j = (j + 1) & (h->cap - 1)) {
    uint32_t *k = h->key + 3 * j;
    if (h->val[j] == CL_NONE) {
      k[0] = a, k[1] = b, k[2] = c;
      h->val[j] = val;
      h->n++;
      return CDT3_OK;
    }
    if (k[0] == a && k[1] == b && k[2] == c) {
      h->val[j] = val;
      return CDT3_OK;
    }
  }
}

uint32_t cl_hash_get(const cl_hash *h, uint32_t a, uint32_t b, uint32_t c) {
  if (!h->cap) return CL_NONE;
  for (size_t j = slot_of(a, b, c, h->cap);; j = (j + 1) & (h->cap - 1)) {
    if (h->val[j] == CL_NONE) return CL_NONE;
    const uint32_t *k = h->key + 3 * j;
    if (k[0] == a && k[1] == b && k[2] == c) return h->val[j];
  }
}

void cl_hash_clear(cl_hash *h) {
  if (h->cap) memset(h->val, 0xff, h->cap * sizeof(uint32_t));
  h->n = 0;
}

void cl_hash_free(cdt3_ctx *ctx, cl_hash *h) {
  core_free(ctx, h->key);
  core_free(ctx, h->val);
  memset(h, 0, sizeof *h);
}

cdt3_status cl_stamp_fit(cdt3_ctx *ctx, cl_stamp *m, size_t n) {
  if (n <= m->cap) return CDT3_OK;
  size_t old = m->cap, c = m->cap;
  if (core_grow(ctx, (void **)&m->s, &c, n + n / 2, sizeof(uint32_t))) return CDT3_ELIMIT;
  memset(m->s + old, 0, (c - old) * sizeof(uint32_t));
  m->cap = c;
  if (!m->epoch) m->epoch = 1;
  return CDT3_OK;
}

void cl_stamp_new(cl_stamp *m) {
  if (++m->epoch == 0) {
    if (m->cap) memset(m->s, 0, m->cap * sizeof(uint32_t));
    m->epoch = 1;
  }
}

void cl_stamp_free(cdt3_ctx *ctx, cl_stamp *m) {
  core_free(ctx, m->s);
  memset(m, 0, sizeof *m);
}

const char *cl_facet_name(const cl_state *st, uint32_t f, char *buf, size_t n) {
  const plc_prep *pp = st->pp;
  char w[300];
  snprintf(buf, n, "classic: facet %u (%s)", pp->fct_in[pp->fct_in_start[f]] + (uint32_t)pp->plc->firstnumber,
           plc_where(pp->plc, pp->fct_line[f], w, sizeof w));
  return buf;
}

cdt3_status cl_steiner_check(cl_state *st, const char *what) {
  uint64_t n = st->n_seg_steiner + st->n_fct_steiner;
  char w[300];
  if (st->max_steiner && n >= st->max_steiner)
    return core_error(st->ctx, CDT3_ELIMIT, "%s: classic: %s needs more than %llu Steiner points (--max-steiner)",
                      plc_where(st->pp->plc, 0, w, sizeof w), what, (unsigned long long)st->max_steiner);
  if (n >= st->bound)
    return core_error(st->ctx, CDT3_ELIMIT, "%s: classic: %s needs more than %llu Steiner points (internal bound)",
                      plc_where(st->pp->plc, 0, w, sizeof w), what, (unsigned long long)st->bound);
  return CDT3_OK;
}
