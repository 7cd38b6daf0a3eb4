/* ct.c -- the constrained tetrahedralization's stores: the three-word hash,
 * id vectors, subsegments, subfaces, provenance, lifetime and copies. */
#include "ct.h"

#include <string.h>

/* ---------------------------------------------------------------- hash */

/* The home slot of a key: the high half of a mixed 64-bit hash scaled to
 * [0, cap) (cap < 2^32), so that any capacity works, not only powers of 2. */
static size_t slot(uint32_t a, uint32_t b, uint32_t c, size_t cap) {
  uint64_t h = (uint64_t)a * 0x9E3779B97F4A7C15ull ^ (uint64_t)b * 0xC2B2AE3D27D4EB4Full ^
               (uint64_t)c * 0x165667B19E3779F9ull;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  return (size_t)(((h >> 32) * (uint64_t)cap) >> 32);
}

static size_t next_slot(size_t j, size_t cap) { return j + 1 == cap ? 0 : j + 1; }

/* A slot is 4 words: the key's three, then the value (CT_NONE empty), so
 * that a probe reads one cache line. */
#define SLOT(h, j) ((h)->slot + 4 * (j))

static cdt3_status rehash(cdt3_ctx *ctx, ct_hash *h, size_t ncap) {
  uint32_t *k = core_malloc(ctx, ncap * 4 * sizeof(uint32_t));
  if (!k) return CDT3_ENOMEM;
  for (size_t i = 0; i < ncap; i++) k[4 * i + 3] = CT_NONE;
  for (size_t i = 0; i < h->cap; i++) {
    const uint32_t *q = SLOT(h, i);
    if (q[3] == CT_NONE) continue;
    size_t j = slot(q[0], q[1], q[2], ncap);
    while (k[4 * j + 3] != CT_NONE) j = next_slot(j, ncap);
    memcpy(k + 4 * j, q, 4 * sizeof(uint32_t));
  }
  core_free(ctx, h->slot);
  h->slot = k;
  h->cap = ncap;
  return CDT3_OK;
}

cdt3_status ct_hash_reserve(cdt3_ctx *ctx, ct_hash *h, size_t n) {
  if (10 * (h->n + n) <= 7 * h->cap) return CDT3_OK;
  if (h->n + n > ((size_t)1 << 31)) return core_error(ctx, CDT3_ELIMIT, "too many hash keys");
  size_t ncap = 2 * (h->n + n);
  return rehash(ctx, h, ncap < 64 ? 64 : ncap);
}

cdt3_status ct_hash_put(cdt3_ctx *ctx, ct_hash *h, uint32_t a, uint32_t b, uint32_t c, uint32_t val) {
  /* at most 7/10 of the slots hold keys; a rebuild leaves them at half the
   * slots: probes stay short while the table takes 1.4 to 2 slots per key */
  cdt3_status r = ct_hash_reserve(ctx, h, 1);
  if (r) return r;
  size_t j = slot(a, b, c, h->cap);
  for (;; j = next_slot(j, h->cap)) {
    uint32_t *q = SLOT(h, j);
    if (q[3] == CT_NONE) break;
    if (q[0] == a && q[1] == b && q[2] == c) {
      q[3] = val;
      return CDT3_OK;
    }
  }
  uint32_t *q = SLOT(h, j);
  q[0] = a, q[1] = b, q[2] = c, q[3] = val;
  h->n++;
  return CDT3_OK;
}

uint32_t ct_hash_get(const ct_hash *h, uint32_t a, uint32_t b, uint32_t c) {
  if (!h->cap) return CT_NONE;
  for (size_t j = slot(a, b, c, h->cap);; j = next_slot(j, h->cap)) {
    const uint32_t *q = SLOT(h, j);
    if (q[3] == CT_NONE) return CT_NONE;
    if (q[0] == a && q[1] == b && q[2] == c) return q[3];
  }
}

/* Deletion without tombstones (backward shift): the invariant of linear
 * probing is that every key sits in its home slot or after it with no empty
 * slot between. The gap left at slot i is filled by the first later key of
 * the run whose home is not cyclically in (i, k] (k: its slot), which then
 * keeps the invariant; its own slot becomes the gap, until the run ends. So
 * a table's probes never grow with deletions, and it is rebuilt only when
 * its keys grow. */
void ct_hash_del(ct_hash *h, uint32_t a, uint32_t b, uint32_t c) {
  if (!h->cap) return;
  size_t i = slot(a, b, c, h->cap);
  for (;; i = next_slot(i, h->cap)) {
    const uint32_t *q = SLOT(h, i);
    if (q[3] == CT_NONE) return;
    if (q[0] == a && q[1] == b && q[2] == c) break;
  }
  for (size_t k = next_slot(i, h->cap);; k = next_slot(k, h->cap)) {
    const uint32_t *q = SLOT(h, k);
    if (q[3] == CT_NONE) break;
    size_t home = slot(q[0], q[1], q[2], h->cap);
    if (i <= k ? (i < home && home <= k) : (i < home || home <= k)) continue;
    memcpy(SLOT(h, i), q, 4 * sizeof(uint32_t));
    i = k;
  }
  SLOT(h, i)[3] = CT_NONE;
  h->n--;
}

void ct_hash_free(cdt3_ctx *ctx, ct_hash *h) {
  core_free(ctx, h->slot);
  memset(h, 0, sizeof *h);
}

void ct_hash_clear(cdt3_ctx *ctx, ct_hash *h) {
  if (h->cap > 4096) {
    ct_hash_free(ctx, h);
    return;
  }
  for (size_t i = 0; i < h->cap; i++) SLOT(h, i)[3] = CT_NONE;
  h->n = 0;
}

static void *dup(cdt3_ctx *ctx, const void *src, size_t n, cdt3_status *st) {
  if (!src || *st) return NULL;
  void *d = core_memdup(ctx, src, n);
  if (!d) *st = CDT3_ENOMEM;
  return d;
}

cdt3_status ct_hash_copy(cdt3_ctx *ctx, const ct_hash *src, ct_hash *dst) {
  cdt3_status st = CDT3_OK;
  *dst = *src;
  dst->slot = dup(ctx, src->slot, src->cap * 4 * sizeof(uint32_t), &st);
  if (st) ct_hash_free(ctx, dst);
  return st;
}

/* ---------------------------------------------------------------- vectors */

cdt3_status ct_push(cdt3_ctx *ctx, ct_vec *v, uint32_t x) {
  /* the first block holds 4 ids: most per-facet subface lists stay that short */
  if (!v->cap && !(v->a = core_malloc(ctx, 4 * sizeof(uint32_t)))) return CDT3_ENOMEM;
  if (!v->cap) v->cap = 4;
  if (v->n == v->cap && core_grow(ctx, (void **)&v->a, &v->cap, v->n + 1, sizeof(uint32_t)))
    return CDT3_ENOMEM;
  v->a[v->n++] = x;
  return CDT3_OK;
}

void ct_vec_free(cdt3_ctx *ctx, ct_vec *v) {
  core_free(ctx, v->a);
  memset(v, 0, sizeof *v);
}

static cdt3_status vec_copy(cdt3_ctx *ctx, const ct_vec *src, ct_vec *dst) {
  cdt3_status st = CDT3_OK;
  dst->n = src->n;
  dst->cap = src->n;
  dst->a = src->n ? dup(ctx, src->a, src->n * sizeof(uint32_t), &st) : NULL;
  if (st) dst->n = dst->cap = 0;
  return st;
}

/* ---------------------------------------------------------------- subsegments */

cdt3_status ct_seg_add(cdt3_ctx *ctx, ct_segs *G, uint32_t a, uint32_t b, uint32_t seg, uint32_t *id) {
  size_t need = (size_t)G->n + 1;
  if (G->n >= CT_NONE / 2 - 1) return core_error(ctx, CDT3_ELIMIT, "too many subsegments");
  if (need > G->cap) {
    size_t c1 = G->cap, c2 = G->cap, c3 = G->cap, c4 = G->cap, c5 = G->cap;
    if (core_grow(ctx, (void **)&G->ab, &c1, need, 2 * sizeof(uint32_t)) ||
        core_grow(ctx, (void **)&G->seg, &c2, need, sizeof(uint32_t)) ||
        core_grow(ctx, (void **)&G->flags, &c3, need, 1) ||
        core_grow(ctx, (void **)&G->link, &c4, need, 2 * sizeof(ct_seg_link)) ||
        core_grow(ctx, (void **)&G->tet, &c5, need, sizeof(uint32_t)))
      return CDT3_ENOMEM;
    size_t c = c1 < c2 ? c1 : c2;
    c = c < c3 ? c : c3;
    c = c < c4 ? c : c4;
    G->cap = c < c5 ? c : c5;
  }
  uint32_t m = a > b ? a : b;
  if (m >= G->cap_head) {
    size_t old = G->cap_head;
    if (core_grow(ctx, (void **)&G->head, &G->cap_head, (size_t)m + 1, sizeof(uint32_t))) return CDT3_ENOMEM;
    for (size_t i = old; i < G->cap_head; i++) G->head[i] = CT_NONE;
  }
  uint32_t i = G->n;
  if (ct_hash_put(ctx, &G->h, a < b ? a : b, a < b ? b : a, 0, i)) return CDT3_ENOMEM;
  G->n++;
  G->ab[2 * (size_t)i] = a;
  G->ab[2 * (size_t)i + 1] = b;
  G->seg[i] = seg;
  G->flags[i] = 0;
  G->tet[i] = CT_NONE;
  G->link[2 * (size_t)i] = (ct_seg_link){G->head[a], b};
  G->head[a] = 2 * i;
  G->link[2 * (size_t)i + 1] = (ct_seg_link){G->head[b], a};
  G->head[b] = 2 * i + 1;
  if (id) *id = i;
  return CDT3_OK;
}

void ct_seg_kill(ct_segs *G, uint32_t i) {
  if (G->flags[i] & CT_SEG_DEAD) return;
  for (int side = 0; side < 2; side++) {
    uint32_t v = G->ab[2 * (size_t)i + side], *p = &G->head[v];
    while (*p != 2 * i + (uint32_t)side) p = &G->link[*p].next;
    *p = G->link[2 * (size_t)i + side].next;
  }
  uint32_t a = G->ab[2 * (size_t)i], b = G->ab[2 * (size_t)i + 1];
  ct_hash_del(&G->h, a < b ? a : b, a < b ? b : a, 0);
  G->flags[i] = CT_SEG_DEAD;
}

static void segs_free(cdt3_ctx *ctx, ct_segs *G) {
  core_free(ctx, G->ab);
  core_free(ctx, G->seg);
  core_free(ctx, G->flags);
  core_free(ctx, G->link);
  core_free(ctx, G->tet);
  core_free(ctx, G->head);
  ct_hash_free(ctx, &G->h);
  memset(G, 0, sizeof *G);
}

static cdt3_status segs_copy(cdt3_ctx *ctx, const ct_segs *s, ct_segs *d) {
  cdt3_status st = CDT3_OK;
  *d = *s;
  d->ab = dup(ctx, s->ab, 2 * s->cap * sizeof(uint32_t), &st);
  d->seg = dup(ctx, s->seg, s->cap * sizeof(uint32_t), &st);
  d->flags = dup(ctx, s->flags, s->cap, &st);
  d->link = dup(ctx, s->link, 2 * s->cap * sizeof(ct_seg_link), &st);
  d->tet = dup(ctx, s->tet, s->cap * sizeof(uint32_t), &st);
  d->head = dup(ctx, s->head, s->cap_head * sizeof(uint32_t), &st);
  memset(&d->h, 0, sizeof d->h);
  if (!st) st = ct_hash_copy(ctx, &s->h, &d->h);
  return st;
}

/* ---------------------------------------------------------------- subfaces */

static void sort3(uint32_t a, uint32_t b, uint32_t c, uint32_t o[3]) {
  uint32_t t;
  if (a > b) t = a, a = b, b = t;
  if (b > c) t = b, b = c, c = t;
  if (a > b) t = a, a = b, b = t;
  o[0] = a, o[1] = b, o[2] = c;
}

void ct_surf_set_proj(ct *c, uint32_t f, int ku, int kv) {
  c->surf.ku[f] = (int8_t)ku;
  c->surf.kv[f] = (int8_t)kv;
}

cdt3_status ct_surf_add_vertex(ct *c, uint32_t f, uint32_t v) {
  return ct_hash_put(c->ctx, &c->surf.cof, f, v, 0, 1);
}

cdt3_status ct_surf_reserve(ct *c, size_t n) {
  ct_surf *S = &c->surf;
  cdt3_status r = ct_hash_reserve(c->ctx, &S->edge, 3 * n);
  if (!r) r = ct_hash_reserve(c->ctx, &S->face, n);
  if (!r) r = ct_hash_reserve(c->ctx, &S->cof, 3 * n);
  return r;
}

cdt3_status ct_surf_add(ct *c, uint32_t f, uint32_t a, uint32_t b, uint32_t cc, uint32_t *id) {
  ct_surf *S = &c->surf;
  cdt3_ctx *ctx = c->ctx;
  if (S->n >= CT_NONE - 1) return core_error(ctx, CDT3_ELIMIT, "too many subfaces");
  const uint32_t e[3][2] = {{a, b}, {b, cc}, {cc, a}};
  for (int k = 0; k < 3; k++)
    if (ct_hash_get(&S->edge, f, e[k][0], e[k][1]) != CT_NONE) {
      char nm[400];
      return core_error(ctx, CDT3_EFAIL, "%s: two subfaces on the edge %u-%u (internal error)",
                        ct_facet_name(c, f, nm, sizeof nm), e[k][0], e[k][1]);
    }
  if ((size_t)S->n + 1 > S->cap) {
    size_t c1 = S->cap, c2 = S->cap, c3 = S->cap, c4 = S->cap;
    if (core_grow(ctx, (void **)&S->v, &c1, (size_t)S->n + 1, 3 * sizeof(uint32_t)) ||
        core_grow(ctx, (void **)&S->fct, &c2, (size_t)S->n + 1, sizeof(uint32_t)) ||
        core_grow(ctx, (void **)&S->fl, &c3, (size_t)S->n + 1, 1) ||
        core_grow(ctx, (void **)&S->tet, &c4, (size_t)S->n + 1, sizeof(uint32_t)))
      return CDT3_ENOMEM;
    size_t m = c1 < c2 ? c1 : c2;
    m = m < c3 ? m : c3;
    S->cap = m < c4 ? m : c4;
  }
  uint32_t k3[3];
  sort3(a, b, cc, k3);
  uint32_t twin = ct_hash_get(&S->face, k3[0], k3[1], k3[2]);
  if (twin != CT_NONE) {
    /* the face hash holds every live subface, one per vertex triple */
    const plc_prep *pp = c->pp;
    uint32_t f2 = S->fct[twin], base = (uint32_t)pp->plc->firstnumber;
    char nm[400];
    return core_error(ctx, CDT3_EFAIL,
                      "%s: facet recovery: subface %u-%u-%u is also one of facet %u (line %u): the two "
                      "facets fold onto each other closer than the rounding of their Steiner points",
                      ct_facet_name(c, f, nm, sizeof nm), a + base, b + base, cc + base,
                      pp->fct_in[pp->fct_in_start[f2]] + base, pp->fct_line[f2]);
  }
  uint32_t s = S->n;
  S->v[3 * (size_t)s] = a;
  S->v[3 * (size_t)s + 1] = b;
  S->v[3 * (size_t)s + 2] = cc;
  S->fct[s] = f;
  S->fl[s] = 0;
  S->tet[s] = CT_NONE;
  cdt3_status r = CDT3_OK;
  for (int k = 0; !r && k < 3; k++) r = ct_hash_put(ctx, &S->edge, f, e[k][0], e[k][1], s);
  if (!r) r = ct_hash_put(ctx, &S->face, k3[0], k3[1], k3[2], s);
  if (!r) r = ct_push(ctx, &S->list[f], s);
  if (r) return r;
  S->n++;
  if (id) *id = s;
  return CDT3_OK;
}

/* Tet u of T is live and holds the n vertices v: their corners into loc. */
static int tet_holds(const dt_tess *T, uint32_t u, const uint32_t *v, int n, int *loc) {
  if (u == CT_NONE || u >= T->ntets || dt_is_dead(T, u)) return 0;
  for (int k = 0; k < n; k++)
    if ((loc[k] = dt_local(T, u, v[k])) < 0) return 0;
  return 1;
}

/* Around an edge of subface s that is a subsegment with a valid hint, the
 * tet holding s's third vertex: a ring of a few tets instead of a star. */
static int face_by_ring(ct *c, const uint32_t *v, uint32_t *t) {
  const dt_tess *T = &c->T;
  for (int k = 0; k < 3; k++) {
    uint32_t g = ct_seg_find(&c->segs, v[k], v[(k + 1) % 3]), ring[32];
    int loc[2];
    if (g == CT_NONE || !tet_holds(T, c->segs.tet[g], c->segs.ab + 2 * (size_t)g, 2, loc)) continue;
    uint32_t n = dt_edge_ring(T, c->segs.tet[g], loc[0], loc[1], ring, 32);
    for (uint32_t j = 0; j < n && j < 32; j++)
      if (dt_local(T, ring[j], v[(k + 2) % 3]) >= 0) {
        *t = ring[j];
        return 1;
      }
    if (n <= 32) return 0; /* the whole ring: s is no face */
  }
  return 0;
}

int ct_surf_face(ct *c, uint32_t s, uint32_t *t, int *i) {
  const uint32_t *v = c->surf.v + 3 * (size_t)s;
  int loc[3];
  uint32_t u = c->surf.tet[s];
  if (tet_holds(&c->T, u, v, 3, loc) || (face_by_ring(c, v, &u) && tet_holds(&c->T, u, v, 3, loc))) {
    c->surf.tet[s] = u;
    *t = u;
    *i = 6 - loc[0] - loc[1] - loc[2];
    return 1;
  }
  if (!dt_find_face(&c->T, v[0], v[1], v[2], t, i)) return 0;
  c->surf.tet[s] = *t;
  return 1;
}

int ct_seg_edge(ct *c, uint32_t g, uint32_t *t, int *ia, int *ib) {
  const uint32_t *v = c->segs.ab + 2 * (size_t)g;
  int loc[2];
  uint32_t u = c->segs.tet[g];
  if (tet_holds(&c->T, u, v, 2, loc)) {
    *t = u, *ia = loc[0], *ib = loc[1];
    return 1;
  }
  if (!dt_find_edge(&c->T, v[0], v[1], t, ia, ib)) return 0;
  c->segs.tet[g] = *t;
  return 1;
}

void ct_surf_unmark(ct *c, uint32_t s) {
  ct_surf *S = &c->surf;
  if (!(S->fl[s] & CT_S_DONE)) return;
  uint32_t t;
  int i;
  if (ct_surf_face(c, s, &t, &i)) dt_set_constraint(&c->T, t, i, 0);
  S->fl[s] &= (uint8_t)~CT_S_DONE;
}

void ct_surf_kill(ct *c, uint32_t s) {
  ct_surf *S = &c->surf;
  if (S->fl[s] & CT_S_DEAD) return;
  ct_surf_unmark(c, s);
  const uint32_t *v = S->v + 3 * (size_t)s;
  uint32_t f = S->fct[s];
  for (int k = 0; k < 3; k++)
    if (ct_hash_get(&S->edge, f, v[k], v[(k + 1) % 3]) == s) ct_hash_del(&S->edge, f, v[k], v[(k + 1) % 3]);
  uint32_t k3[3];
  sort3(v[0], v[1], v[2], k3);
  if (ct_hash_get(&S->face, k3[0], k3[1], k3[2]) == s) ct_hash_del(&S->face, k3[0], k3[1], k3[2]);
  S->fl[s] = CT_S_DEAD;
}

uint32_t ct_surf_across(const ct_surf *S, uint32_t s, int i) {
  const uint32_t *v = S->v + 3 * (size_t)s;
  return ct_hash_get(&S->edge, S->fct[s], v[(i + 2) % 3], v[(i + 1) % 3]);
}

uint32_t ct_surf_find(const ct_surf *S, uint32_t a, uint32_t b, uint32_t cc) {
  uint32_t k3[3];
  sort3(a, b, cc, k3);
  return ct_hash_get(&S->face, k3[0], k3[1], k3[2]);
}

int ct_surf_mark(ct *c, uint32_t s) {
  uint32_t t;
  int i;
  if (!ct_surf_face(c, s, &t, &i)) return 0;
  dt_set_constraint(&c->T, t, i, 1);
  c->surf.fl[s] |= CT_S_DONE;
  return 1;
}

int ct_orient2d(const ct *c, uint32_t f, uint32_t a, uint32_t b, uint32_t cc) {
  int ku = c->surf.ku[f], kv = c->surf.kv[f];
  const double *pa = dt_point(&c->T, a), *pb = dt_point(&c->T, b), *pc = dt_point(&c->T, cc);
  double A[2] = {pa[ku], pa[kv]}, B[2] = {pb[ku], pb[kv]}, C[2] = {pc[ku], pc[kv]};
  return pred_orient2d(A, B, C);
}

static void surf_free(cdt3_ctx *ctx, ct_surf *S) {
  core_free(ctx, S->v);
  core_free(ctx, S->fct);
  core_free(ctx, S->fl);
  core_free(ctx, S->tet);
  ct_hash_free(ctx, &S->edge);
  ct_hash_free(ctx, &S->face);
  ct_hash_free(ctx, &S->cof);
  for (uint32_t f = 0; S->list && f < S->nfct; f++) ct_vec_free(ctx, &S->list[f]);
  core_free(ctx, S->list);
  core_free(ctx, S->ku);
  core_free(ctx, S->kv);
  memset(S, 0, sizeof *S);
}

void ct_surf_seal(ct *c) {
  ct_surf *S = &c->surf;
  ct_hash_free(c->ctx, &S->edge);
  ct_hash_free(c->ctx, &S->cof);
  for (uint32_t f = 0; S->list && f < S->nfct; f++) ct_vec_free(c->ctx, &S->list[f]);
  core_free(c->ctx, S->list);
  S->list = NULL;
}

static cdt3_status surf_init(cdt3_ctx *ctx, ct_surf *S, uint32_t nf) {
  size_t m = nf ? nf : 1;
  S->nfct = nf;
  S->ku = core_calloc(ctx, m, 1);
  S->kv = core_calloc(ctx, m, 1);
  S->list = core_calloc(ctx, m, sizeof(ct_vec));
  return S->ku && S->kv && S->list ? CDT3_OK : CDT3_ENOMEM;
}

static cdt3_status surf_copy(cdt3_ctx *ctx, const ct_surf *s, ct_surf *d) {
  cdt3_status st = CDT3_OK;
  memset(d, 0, sizeof *d);
  if ((st = surf_init(ctx, d, s->nfct))) return st;
  d->n = s->n;
  d->cap = s->n;
  d->v = dup(ctx, s->v, 3 * (size_t)s->n * sizeof(uint32_t), &st);
  d->fct = dup(ctx, s->fct, (size_t)s->n * sizeof(uint32_t), &st);
  d->fl = dup(ctx, s->fl, s->n, &st);
  d->tet = dup(ctx, s->tet, (size_t)s->n * sizeof(uint32_t), &st);
  if (!st && s->nfct) memcpy(d->ku, s->ku, s->nfct), memcpy(d->kv, s->kv, s->nfct);
  for (uint32_t f = 0; !st && f < s->nfct; f++) st = vec_copy(ctx, &s->list[f], &d->list[f]);
  if (!st) st = ct_hash_copy(ctx, &s->edge, &d->edge);
  if (!st) st = ct_hash_copy(ctx, &s->face, &d->face);
  if (!st) st = ct_hash_copy(ctx, &s->cof, &d->cof);
  return st;
}

/* ---------------------------------------------------------------- the object */

cdt3_status ct_init(ct *c, const plc_prep *pp, fct_set *fs, uint64_t seed) {
  memset(c, 0, sizeof *c);
  c->ctx = pp->ctx;
  c->pp = pp;
  c->fs = fs;
  c->seed = seed;
  cdt3_status st = dt_init(&c->T, pp->ctx, pp->plc->xyz, pp->plc->npoints, seed);
  if (!st) st = surf_init(c->ctx, &c->surf, pp->nfacets);
  return st;
}

void ct_free(ct *c) {
  cdt3_ctx *ctx = c->ctx;
  if (!ctx) return;
  dt_free(&c->T);
  segs_free(ctx, &c->segs);
  surf_free(ctx, &c->surf);
  core_free(ctx, c->kind);
  core_free(ctx, c->carrier);
  fct_set_free(c->fs);
  memset(c, 0, sizeof *c);
}

cdt3_status ct_copy(const ct *src, ct *dst) {
  cdt3_ctx *ctx = src->ctx;
  memset(dst, 0, sizeof *dst);
  dst->ctx = ctx;
  dst->pp = src->pp;
  dst->seed = src->seed;
  cdt3_status st = dt_copy(&src->T, &dst->T);
  if (st) {
    memset(&dst->T, 0, sizeof dst->T);
    ct_free(dst);
    return st;
  }
  st = segs_copy(ctx, &src->segs, &dst->segs);
  if (!st) st = surf_copy(ctx, &src->surf, &dst->surf);
  dst->cap_prov = src->cap_prov;
  dst->kind = dup(ctx, src->kind, src->cap_prov, &st);
  dst->carrier = dup(ctx, src->carrier, src->cap_prov * sizeof(uint32_t), &st);
  if (!st && src->fs) st = fct_set_copy(src->fs, &dst->fs);
  if (st) ct_free(dst);
  return st;
}

cdt3_status ct_delaunay(ct *c, const uint32_t *rank, int threads) {
  cdt3_status st = rank ? dt_set_rank(&c->T, rank) : CDT3_OK;
  if (!st && c->pp->ndup) st = dt_set_skip(&c->T, c->pp->rep); /* merged points are no vertex */
  /* threads and the canonical layout from DT_CANONICAL_MIN points on; the
   * points are distinct (plc_point_reps merged the duplicates) */
  dt_build_opt bo = {threads > 0 ? threads : 1, dt_layout_for(c->T.npoints), 1};
  if (!st) st = dt_build(&c->T, &bo);
  if (!st) st = dt_vmap_build(&c->T);
  const plc_prep *pp = c->pp;
  if (!st) st = ct_hash_reserve(c->ctx, &c->segs.h, pp->nsegs);
  for (uint32_t i = 0; !st && i < pp->nsegs; i++)
    st = ct_seg_add(c->ctx, &c->segs, pp->seg[2 * (size_t)i], pp->seg[2 * (size_t)i + 1], i, NULL);
  return st;
}

/* ---------------------------------------------------------------- provenance */

cdt3_status ct_set_prov(ct *c, uint32_t v, uint8_t kind, uint32_t carrier) {
  if (v < c->T.ninput) return CDT3_OK;
  size_t k = (size_t)(v - c->T.ninput);
  if (k >= c->cap_prov) {
    size_t c1 = c->cap_prov, c2 = c->cap_prov;
    if (core_grow(c->ctx, (void **)&c->kind, &c1, k + 1, 1) ||
        core_grow(c->ctx, (void **)&c->carrier, &c2, k + 1, sizeof(uint32_t)))
      return CDT3_ENOMEM;
    size_t cap = c1 < c2 ? c1 : c2;
    for (size_t j = c->cap_prov; j < cap; j++) c->kind[j] = CDT3_POINT_INTERIOR, c->carrier[j] = CT_NONE;
    c->cap_prov = cap;
  }
  c->kind[k] = kind;
  c->carrier[k] = carrier;
  return CDT3_OK;
}

uint8_t ct_kind(const ct *c, uint32_t v) {
  if (v < c->T.ninput) return CDT3_POINT_INPUT;
  size_t k = (size_t)(v - c->T.ninput);
  return k < c->cap_prov ? c->kind[k] : CDT3_POINT_INTERIOR;
}

uint32_t ct_carrier(const ct *c, uint32_t v) {
  if (v < c->T.ninput) return CT_NONE;
  size_t k = (size_t)(v - c->T.ninput);
  return k < c->cap_prov ? c->carrier[k] : CT_NONE;
}

/* ---------------------------------------------------------------- queries */

int ct_has_edge(ct *c, uint32_t a, uint32_t b) {
  uint32_t t;
  int ia, ib;
  return dt_find_edge(&c->T, a, b, &t, &ia, &ib);
}

static int ring_at(ct *c, uint32_t t, int ia, int ib, ct_vec *out, uint32_t *n) {
  *n = dt_edge_ring(&c->T, t, ia, ib, out->a, (uint32_t)out->cap);
  if (*n > out->cap) {
    if (core_grow(c->ctx, (void **)&out->a, &out->cap, *n, sizeof(uint32_t))) return -1;
    *n = dt_edge_ring(&c->T, t, ia, ib, out->a, (uint32_t)out->cap);
  }
  out->n = *n;
  return 1;
}

int ct_ring(ct *c, uint32_t a, uint32_t b, ct_vec *out, uint32_t *n) {
  uint32_t t;
  int ia, ib;
  if (!dt_find_edge(&c->T, a, b, &t, &ia, &ib)) return 0;
  return ring_at(c, t, ia, ib, out, n);
}

int ct_seg_ring(ct *c, uint32_t g, ct_vec *out, uint32_t *n) {
  uint32_t t;
  int ia, ib;
  if (!ct_seg_edge(c, g, &t, &ia, &ib)) return 0;
  return ring_at(c, t, ia, ib, out, n);
}

const char *ct_facet_name(const ct *c, uint32_t f, char *buf, size_t n) { return fct_name(c->pp, f, buf, n); }
