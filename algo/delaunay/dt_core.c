/* dt_core.c -- the tetrahedralization object: lifetime, slots, constraint
 * bits, the vertex map and the look-ups built on it. */
#include "dt_internal.h"

#include <string.h>

const uint8_t dt_face_vert[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

cdt3_status dt_init(dt_tess *T, cdt3_ctx *ctx, const double *xyz, uint32_t n, uint64_t seed) {
  memset(T, 0, sizeof *T);
  T->ctx = ctx;
  T->free_head = DT_NONE;
  T->last = DT_NONE;
  core_rng_seed(&T->rng, seed);
  uint64_t wseed = core_rng_next(&T->rng);
  if (n >= DT_NONE / 4)
    return core_error(ctx, CDT3_ELIMIT, "%u points: too many for 32-bit tet ids", n);
  T->xyz = core_malloc(ctx, 3 * (size_t)n * sizeof(double) + 1);
  if (!T->xyz) return CDT3_ELIMIT;
  if (n) memcpy(T->xyz, xyz, 3 * (size_t)n * sizeof(double));
  T->npoints = T->ninput = n;
  T->cap_points = n;
  for (int k = 0; k < 3; k++) {
    T->box_lo[k] = n ? xyz[k] : 0.0;
    T->box_hi[k] = n ? xyz[k] : 0.0;
  }
  for (uint32_t i = 1; i < n; i++)
    for (int k = 0; k < 3; k++) {
      double v = xyz[3 * (size_t)i + k];
      if (v < T->box_lo[k]) T->box_lo[k] = v;
      if (v > T->box_hi[k]) T->box_hi[k] = v;
    }
  dt_box_update(T);
  cdt3_status st = dt_scratch_init(T);
  if (!st) T->w->rng = wseed | 1;
  return st;
}

cdt3_status dt_set_rank(dt_tess *T, const uint32_t *rank) {
  uint32_t n = T->ninput;
  if (T->ntets || T->npoints != n)
    return core_error(T->ctx, CDT3_EFAIL, "dt_set_rank: the tetrahedralization is already built");
  uint32_t *r = core_malloc(T->ctx, (size_t)n * sizeof(uint32_t) + 1);
  uint8_t *seen = core_calloc(T->ctx, (size_t)n + 1, 1);
  cdt3_status st = r && seen ? CDT3_OK : CDT3_ELIMIT;
  for (uint32_t v = 0; !st && v < n; v++) {
    if (rank[v] >= n || seen[rank[v]])
      st = core_error(T->ctx, CDT3_EFAIL, "dt_set_rank: not a permutation (point %u)", v);
    else
      seen[rank[v]] = 1;
    r[v] = rank[v];
  }
  core_free(T->ctx, seen);
  if (st) {
    core_free(T->ctx, r);
    return st;
  }
  core_free(T->ctx, T->rank);
  T->rank = r;
  return CDT3_OK;
}

cdt3_status dt_set_skip(dt_tess *T, const uint32_t *rep) {
  uint32_t n = T->ninput;
  if (T->ntets || T->npoints != n)
    return core_error(T->ctx, CDT3_EFAIL, "dt_set_skip: the tetrahedralization is already built");
  uint8_t *s = core_malloc(T->ctx, (size_t)n + 1);
  if (!s) return CDT3_ELIMIT;
  for (uint32_t v = 0; v < n; v++) s[v] = rep[v] != v;
  core_free(T->ctx, T->skip);
  T->skip = s;
  return CDT3_OK;
}

void dt_box_update(dt_tess *T) {
  double ext[3];
  for (int k = 0; k < 3; k++) ext[k] = T->box_hi[k] - T->box_lo[k]; /* inf: bound disabled */
  T->seps3 = pred_static_eps(ext, 3);
  T->seps5 = pred_static_eps(ext, 5);
}

void dt_worker_init(dt_worker *W, uint64_t seed, int pool) {
  memset(W, 0, sizeof *W);
  W->rng = seed | 1;
  W->last = DT_NONE;
  W->pool = pool;
  W->free_head = DT_NONE;
}

void dt_worker_free(cdt3_ctx *ctx, dt_worker *W) {
  dt_scratch *s = &W->s;
  core_free(ctx, s->stack);
  core_free(ctx, s->cav);
  core_free(ctx, s->cfrom);
  core_free(ctx, s->outl);
  core_free(ctx, s->bf);
  core_free(ctx, s->newt);
  core_free(ctx, s->hash);
  core_free(ctx, s->glue);
  memset(s, 0, sizeof *s);
}

void dt_worker_merge_counts(dt_tess *T, const dt_worker *W) {
  dt_worker *D = T->w;
  pred_stats_merge(&D->pst, &W->pst);
  D->n_walk_steps += W->n_walk_steps;
  D->n_cavity_tets += W->n_cavity_tets;
  D->n_new_tets += W->n_new_tets;
  D->n_inserted += W->n_inserted;
}

cdt3_status dt_scratch_init(dt_tess *T) {
  if (T->w) return CDT3_OK;
  T->w = core_malloc(T->ctx, sizeof *T->w);
  if (!T->w) return CDT3_ELIMIT;
  dt_worker_init(T->w, 1, 0);
  return CDT3_OK;
}

void dt_free(dt_tess *T) {
  cdt3_ctx *ctx = T->ctx;
  if (!ctx) return;
  if (T->w) {
    dt_worker_free(ctx, T->w);
    core_free(ctx, T->w);
  }
  core_free(ctx, T->xyz);
  core_free(ctx, T->vert);
  core_free(ctx, T->adj);
  core_free(ctx, T->flags);
  core_free(ctx, T->vtet);
  core_free(ctx, T->dups);
  core_free(ctx, T->skip);
  core_free(ctx, T->gid);
  core_free(ctx, T->relabel);
  core_free(ctx, T->rank);
  memset(T, 0, sizeof *T);
}

static void *dup_array(cdt3_ctx *ctx, const void *src, size_t n, cdt3_status *st) {
  if (!src || *st) return NULL;
  void *d = core_memdup(ctx, src, n);
  if (!d) *st = CDT3_ENOMEM;
  return d;
}

cdt3_status dt_copy(const dt_tess *src, dt_tess *dst) {
  cdt3_ctx *ctx = src->ctx;
  memset(dst, 0, sizeof *dst);
  *dst = *src;
  dst->xyz = NULL, dst->vert = dst->adj = dst->vtet = dst->dups = dst->rank = dst->gid = NULL;
  dst->flags = NULL;
  dst->skip = NULL;
  dst->relabel = NULL;
  dst->w = NULL;
  cdt3_status st = CDT3_OK;
  size_t nt = src->cap_tets;
  dst->xyz = dup_array(ctx, src->xyz, 3 * src->cap_points * sizeof(double), &st);
  dst->vert = dup_array(ctx, src->vert, 4 * nt * sizeof(uint32_t), &st);
  dst->adj = dup_array(ctx, src->adj, 4 * nt * sizeof(uint32_t), &st);
  dst->flags = dup_array(ctx, src->flags, nt, &st);
  dst->vtet = dup_array(ctx, src->vtet, src->cap_points * sizeof(uint32_t), &st);
  dst->dups = dup_array(ctx, src->dups, 2 * (size_t)src->ndups * sizeof(uint32_t), &st);
  dst->rank = dup_array(ctx, src->rank, (size_t)src->ninput * sizeof(uint32_t), &st);
  dst->skip = dup_array(ctx, src->skip, (size_t)src->ninput, &st);
  dst->relabel = dup_array(ctx, src->relabel, (size_t)src->npoints * sizeof(uint32_t), &st);
  if (!st) st = dt_scratch_init(dst);
  if (!st && src->w) { /* the editing worker's state (not its scratch): the copy walks alike */
    dt_worker *w = dst->w;
    w->rng = src->w->rng;
    w->pst = src->w->pst;
    w->n_walk_steps = src->w->n_walk_steps;
    w->n_cavity_tets = src->w->n_cavity_tets;
    w->n_new_tets = src->w->n_new_tets;
    w->n_inserted = src->w->n_inserted;
    w->last = src->w->last;
  }
  if (st) dt_free(dst);
  return st;
}

cdt3_status dt_grow(dt_tess *T, void **p, size_t *cap, size_t need, size_t elt) {
  return core_grow(T->ctx, p, cap, need, elt);
}

cdt3_status dt_wgrow(dt_tess *T, dt_worker *W, void **p, size_t *cap, size_t need, size_t elt) {
  if (!W->round) return core_grow(T->ctx, p, cap, need, elt);
  dt_round_lock(W->round);
  cdt3_status st = core_grow(T->ctx, p, cap, need, elt);
  dt_round_unlock(W->round);
  return st;
}

void *dt_walloc(dt_tess *T, dt_worker *W, size_t bytes) {
  if (!W->round) return core_malloc(T->ctx, bytes);
  dt_round_lock(W->round);
  void *p = core_malloc(T->ctx, bytes);
  dt_round_unlock(W->round);
  return p;
}

/* Tet arrays grow by 1/8 (not doubling): at a million points the slack of a
 * doubling would cost up to 32 bytes per tet at the peak. */
cdt3_status dt_reserve_tets(dt_tess *T, size_t more) {
  size_t need = (size_t)T->ntets + more;
  if (need <= T->cap_tets) return CDT3_OK;
  if (need >= DT_NONE / 4)
    return core_error(T->ctx, CDT3_ELIMIT, "more than %u tetrahedra: 32-bit ids exhausted",
                      DT_NONE / 4);
  size_t cap = T->cap_tets + T->cap_tets / 2;
  if (cap < need || more > 1024) cap = need; /* explicit reservations are taken as given */
  if (cap < 64) cap = 64;
  if (cap >= DT_NONE / 4) cap = DT_NONE / 4 - 1;
  uint32_t *v = core_realloc(T->ctx, T->vert, cap * 4 * sizeof(uint32_t));
  if (!v) return CDT3_ELIMIT;
  T->vert = v;
  uint32_t *a = core_realloc(T->ctx, T->adj, cap * 4 * sizeof(uint32_t));
  if (!a) return CDT3_ELIMIT;
  T->adj = a;
  if (T->flags) { /* NULL while dt_build runs: phase 1 has no constraints */
    uint8_t *f = core_realloc(T->ctx, T->flags, cap);
    if (!f) return CDT3_ELIMIT;
    T->flags = f;
  }
  T->cap_tets = cap;
  return CDT3_OK;
}

cdt3_status dt_reserve_total(dt_tess *T, size_t total) {
  if (total <= T->cap_tets) return CDT3_OK;
  if (total >= DT_NONE / 4) total = DT_NONE / 4 - 1;
  if (total <= T->ntets) return dt_reserve_tets(T, 1);
  return dt_reserve_tets(T, total - T->ntets);
}

uint32_t dt_new_slot(dt_tess *T) {
  uint32_t t;
  if (T->free_head != DT_NONE) {
    t = T->free_head;
    T->free_head = T->adj[4 * t];
    T->nfree--;
  } else {
    t = T->ntets++;
  }
  if (T->flags) T->flags[t] = 0;
  return t;
}

void dt_kill_slot(dt_tess *T, uint32_t t) {
  T->vert[4 * t] = DT_NONE;
  T->vert[4 * t + 1] = T->vert[4 * t + 2] = T->vert[4 * t + 3] = DT_NONE;
  T->adj[4 * t] = T->free_head;
  if (T->flags) T->flags[t] = 0;
  T->free_head = t;
  T->nfree++;
}

cdt3_status dt_append_point(dt_tess *T, const double p[3], uint32_t *vid) {
  if (T->npoints + 1 >= DT_NONE / 4) return core_error(T->ctx, CDT3_ELIMIT, "too many points");
  size_t cap = T->cap_points;
  if ((size_t)T->npoints + 1 > cap) {
    size_t ncap = cap + cap / 2 + 16;
    double *x = core_realloc(T->ctx, T->xyz, 3 * ncap * sizeof(double));
    if (!x) return CDT3_ELIMIT;
    T->xyz = x;
    if (T->vtet) {
      uint32_t *m = core_realloc(T->ctx, T->vtet, ncap * sizeof(uint32_t));
      if (!m) return CDT3_ELIMIT;
      T->vtet = m;
    }
    T->cap_points = ncap;
  }
  uint32_t v = T->npoints++;
  memcpy(T->xyz + 3 * (size_t)v, p, 3 * sizeof(double));
  if (!dt_in_box(T, p)) {
    for (int k = 0; k < 3; k++) {
      if (p[k] < T->box_lo[k]) T->box_lo[k] = p[k];
      if (p[k] > T->box_hi[k]) T->box_hi[k] = p[k];
    }
    dt_box_update(T);
  }
  if (T->vtet) T->vtet[v] = DT_NONE;
  *vid = v;
  return CDT3_OK;
}

void dt_set_constraint(dt_tess *T, uint32_t t, int i, int on) {
  uint32_t a = T->adj[4 * t + i], u = a >> 2;
  int j = (int)(a & 3);
  if (on) {
    T->flags[t] |= (uint8_t)(1u << i);
    T->flags[u] |= (uint8_t)(1u << j);
  } else {
    T->flags[t] &= (uint8_t)~(1u << i);
    T->flags[u] &= (uint8_t)~(1u << j);
  }
}

/* ---------------------------------------------------------------- vertex map */

cdt3_status dt_vmap_build(dt_tess *T) {
  if (!T->vtet) {
    T->vtet = core_malloc(T->ctx, (T->cap_points + 1) * sizeof(uint32_t));
    if (!T->vtet) return CDT3_ELIMIT;
  }
  for (uint32_t v = 0; v < T->npoints; v++) T->vtet[v] = DT_NONE;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (dt_is_dead(T, t)) continue;
    for (int i = 0; i < 4; i++) {
      uint32_t v = T->vert[4 * t + i];
      /* prefer finite tets: walks and searches start from them */
      if (v != DT_INF && (T->vtet[v] == DT_NONE || !dt_is_ghost(T, t))) T->vtet[v] = t;
    }
  }
  return CDT3_OK;
}

/* Depth-first search over the tets containing v, from vtet[v]; calls visit on
 * each until it returns non-zero. Marks with DT_F_SEEN and clears them. */
typedef int (*star_fn)(void *ud, const dt_tess *T, uint32_t t);

static uint32_t star_walk(dt_tess *T, uint32_t v, star_fn visit, void *ud, int *stopped) {
  *stopped = 0;
  if (!T->vtet || v >= T->npoints || T->vtet[v] == DT_NONE) return 0;
  dt_scratch *s = &T->w->s;
  size_t top = 0, nseen = 0;
  /* stack holds pending tets; outl (reused) holds every seen tet for unmarking */
  uint32_t t0 = T->vtet[v];
  if (dt_grow(T, (void **)&s->stack, &s->cap_stack, 64, sizeof(uint32_t)) ||
      dt_grow(T, (void **)&s->outl, &s->cap_outl, 64, sizeof(uint32_t)))
    return 0;
  s->stack[top++] = t0;
  s->outl[nseen++] = t0;
  T->flags[t0] |= DT_F_SEEN;
  uint32_t count = 0;
  while (top) {
    uint32_t t = s->stack[--top];
    count++;
    if (!*stopped && visit && visit(ud, T, t)) *stopped = 1;
    if (*stopped) continue;
    int lv = dt_local(T, t, v);
    for (int i = 0; i < 4; i++) {
      if (i == lv) continue; /* the face opposite v does not contain v */
      uint32_t u = dt_nbr(T, t, i);
      if (T->flags[u] & DT_F_SEEN) continue;
      if (dt_grow(T, (void **)&s->stack, &s->cap_stack, top + 1, sizeof(uint32_t)) ||
          dt_grow(T, (void **)&s->outl, &s->cap_outl, nseen + 1, sizeof(uint32_t))) {
        *stopped = 1;
        break;
      }
      T->flags[u] |= DT_F_SEEN;
      s->stack[top++] = u;
      s->outl[nseen++] = u;
    }
  }
  for (size_t k = 0; k < nseen; k++) T->flags[s->outl[k]] &= (uint8_t)~DT_F_SEEN;
  return count;
}

typedef struct {
  uint32_t b, c; /* c == DT_NONE: edge search */
  uint32_t tet;
  uint32_t *out;
  uint32_t cap, n;
} find_ud;

static int find_visit(void *ud, const dt_tess *T, uint32_t t) {
  find_ud *f = ud;
  if (dt_local(T, t, f->b) < 0) return 0;
  if (f->c != DT_NONE && dt_local(T, t, f->c) < 0) return 0;
  f->tet = t;
  return 1;
}

int dt_find_edge(dt_tess *T, uint32_t a, uint32_t b, uint32_t *tet, int *ia, int *ib) {
  find_ud f = {b, DT_NONE, DT_NONE, NULL, 0, 0};
  int stopped;
  star_walk(T, a, find_visit, &f, &stopped);
  if (f.tet == DT_NONE) return 0;
  *tet = f.tet;
  *ia = dt_local(T, f.tet, a);
  *ib = dt_local(T, f.tet, b);
  return 1;
}

int dt_find_face(dt_tess *T, uint32_t a, uint32_t b, uint32_t c, uint32_t *tet, int *face) {
  find_ud f = {b, c, DT_NONE, NULL, 0, 0};
  int stopped;
  star_walk(T, a, find_visit, &f, &stopped);
  if (f.tet == DT_NONE) return 0;
  int la = dt_local(T, f.tet, a), lb = dt_local(T, f.tet, b), lc = dt_local(T, f.tet, c);
  *tet = f.tet;
  *face = 6 - la - lb - lc;
  return 1;
}

static int collect_visit(void *ud, const dt_tess *T, uint32_t t) {
  (void)T;
  find_ud *f = ud;
  if (f->n < f->cap) f->out[f->n] = t;
  f->n++;
  return 0;
}

uint32_t dt_vertex_star(dt_tess *T, uint32_t v, uint32_t *out, uint32_t cap) {
  find_ud f = {0, 0, 0, out, cap, 0};
  int stopped;
  star_walk(T, v, collect_visit, &f, &stopped);
  return f.n;
}

uint32_t dt_edge_ring(const dt_tess *T, uint32_t t, int ia, int ib, uint32_t *out, uint32_t cap) {
  uint32_t a = T->vert[4 * t + ia], b = T->vert[4 * t + ib];
  uint32_t cur = t, n = 0;
  int ca = ia, cb = ib;
  /* The two other local vertices k, l: crossing the face opposite k keeps a
   * and b and moves around the edge; always cross the face opposite the
   * vertex we did not arrive through. */
  int k = 0;
  while (k == ca || k == cb) k++;
  do {
    if (n < cap) out[n] = cur;
    n++;
    uint32_t nx = T->adj[4 * cur + k];
    uint32_t u = nx >> 2;
    int j = (int)(nx & 3); /* face j of u is the shared face: u's vertex j is new */
    int ua = dt_local(T, u, a), ub = dt_local(T, u, b);
    /* next face to cross in u: the one opposite the vertex shared with cur
     * other than a and b, i.e. not j, not ua, not ub */
    int nk = 0;
    while (nk == j || nk == ua || nk == ub) nk++;
    cur = u;
    ca = ua;
    cb = ub;
    k = nk;
    if (n > T->ntets) break; /* corrupt mesh: never loop forever */
  } while (cur != t);
  return n;
}

/* ---------------------------------------------------------------- events */

void dt_report(dt_tess *T) {
  cdt3_ctx *ctx = T->ctx;
  dt_worker *W = T->w;
  if (!W) return;
  core_event_add(ctx, "dt.inserted", W->n_inserted);
  core_event_add(ctx, "dt.walk_steps", W->n_walk_steps);
  core_event_add(ctx, "dt.cavity_tets", W->n_cavity_tets);
  core_event_add(ctx, "dt.created_tets", W->n_new_tets);
  pred_stats_report(ctx, &W->pst);
  W->n_inserted = W->n_walk_steps = W->n_cavity_tets = W->n_new_tets = 0;
  memset(&W->pst, 0, sizeof W->pst);
}
