/* dt_build.c -- phase 1: the Delaunay tetrahedralization of all points.
 *
 * The points are inserted in BRIO/Hilbert order. For cache locality they are
 * copied in that order and renamed 0..n-1 by insertion slot while building;
 * order[slot] keeps the input id and gid[slot] its tie-break rank (dt_rank:
 * gid is order itself when no ranks are set), which is what the symbolic
 * perturbation uses, so the result is the same set of tets as with any other
 * insertion order, and with any number of threads (dt_par.c inserts the large
 * rounds in parallel). Duplicate points are decided before and outside the
 * threads' reach (see dt_buildstate). At the end the tets are put in
 * canonical order (dt_canon.c), their vertex ids renamed back to input ids,
 * and the points permuted back in place: the arrays are then a function of
 * the points, ranks and seed only. */
#include "dt_internal.h"

#include <stdlib.h>
#include <string.h>

static int same_point(const double *p, const double *q) {
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

/* Links the faces of the n tets in ids[] to each other by brute force (for
 * the five tets of the first simplex). */
static void link_small(dt_tess *T, const uint32_t *ids, int n) {
  for (int a = 0; a < n; a++)
    for (int i = 0; i < 4; i++) {
      uint32_t t = ids[a];
      uint32_t fa[3];
      for (int k = 0; k < 3; k++) fa[k] = T->vert[4 * t + dt_face_vert[i][k]];
      for (int b = 0; b < n; b++) {
        if (b == a) continue;
        uint32_t u = ids[b];
        for (int j = 0; j < 4; j++) {
          int hits = 0;
          for (int k = 0; k < 3; k++) {
            uint32_t w = T->vert[4 * u + dt_face_vert[j][k]];
            hits += w == fa[0] || w == fa[1] || w == fa[2];
          }
          if (hits == 3) T->adj[4 * t + i] = 4 * u + (uint32_t)j;
        }
      }
    }
}

/* Moves the first simplex's points to order[0..3]; CDT3_EINPUT when the points
 * do not span 3D. */
static cdt3_status first_simplex(dt_tess *T, const double *xyz, uint32_t *order, uint32_t n) {
  const double *p0 = xyz + 3 * (size_t)order[0];
  pred_stats *pst = &T->w->pst;
  uint32_t i;
#define PT(k) (xyz + 3 * (size_t)order[k])
#define SWAP(x, y)            \
  do {                        \
    uint32_t t_ = order[x];   \
    order[x] = order[y];      \
    order[y] = t_;            \
  } while (0)
  for (i = 1; i < n && same_point(PT(i), p0); i++) {
  }
  const char *what = T->skip ? "distinct points" : "points"; /* skip: duplicates were merged */
  if (i == n) return core_error(T->ctx, CDT3_EINPUT, "all %u %s coincide: no tetrahedralization", n, what);
  SWAP(1, i);
  for (i = 2; i < n && pred_collinear3d(p0, PT(1), PT(i)); i++) {
  }
  if (i == n)
    return core_error(T->ctx, CDT3_EINPUT, "all %u %s are collinear: no tetrahedralization", n, what);
  SWAP(2, i);
  for (i = 3; i < n && pred_orient3d_st(pst, p0, PT(1), PT(2), PT(i)) == 0; i++) {
  }
  if (i == n)
    return core_error(T->ctx, CDT3_EINPUT, "all %u %s are coplanar: no tetrahedralization", n, what);
  SWAP(3, i);
  if (pred_orient3d_st(pst, p0, PT(1), PT(2), PT(3)) < 0) SWAP(1, 2);
#undef PT
#undef SWAP
  return CDT3_OK;
}

/* The first tet (points 0..3 by rank, positively oriented) and its 4 ghosts. */
static cdt3_status make_first(dt_tess *T) {
  if (dt_reserve_tets(T, 5)) return CDT3_ELIMIT;
  uint32_t ids[5];
  for (int k = 0; k < 5; k++) ids[k] = dt_new_slot(T);
  for (uint32_t k = 0; k < 4; k++) T->vert[4 * ids[0] + k] = k;
  for (int i = 0; i < 4; i++) {
    /* ghost on face i, listed the other way round: INF sees it positively */
    uint32_t g = ids[1 + i];
    const uint8_t *f = dt_face_vert[i];
    T->vert[4 * g + 0] = (uint32_t)f[0];
    T->vert[4 * g + 1] = (uint32_t)f[2];
    T->vert[4 * g + 2] = (uint32_t)f[1];
    T->vert[4 * g + 3] = DT_INF;
  }
  link_small(T, ids, 5);
  T->nghost = 4;
  T->last = ids[0];
  return CDT3_OK;
}

cdt3_status dt_unpermute(dt_tess *T, const uint32_t *order, int copy, double *buf) {
  uint32_t n = T->npoints;
  if (copy) { /* one scatter pass: independent writes, no dependent chain of loads */
    double *y = buf ? buf : core_malloc(T->ctx, 3 * (size_t)T->cap_points * sizeof(double) + 1);
    if (y) {
      if (buf) T->cap_points = n;
      const double *x = T->xyz;
      for (uint32_t r = 0; r < n; r++) memcpy(y + 3 * (size_t)order[r], x + 3 * (size_t)r, 3 * sizeof(double));
      core_free(T->ctx, T->xyz);
      T->xyz = y;
      return CDT3_OK;
    }
    /* no room for the copy: in place below */
  }
  uint8_t *done = core_calloc(T->ctx, (size_t)n / 8 + 1, 1);
  if (!done) return CDT3_ELIMIT;
  double *x = T->xyz;
  for (uint32_t i = 0; i < n; i++) {
    if (done[i >> 3] & (1u << (i & 7))) continue;
    double val[3] = {x[3 * (size_t)i], x[3 * (size_t)i + 1], x[3 * (size_t)i + 2]};
    uint32_t j = i;
    do {
      uint32_t k = order[j];
      for (int c = 0; c < 3; c++) {
        double tmp = x[3 * (size_t)k + c];
        x[3 * (size_t)k + c] = val[c];
        val[c] = tmp;
      }
      done[k >> 3] |= (uint8_t)(1u << (k & 7));
      j = k;
    } while (j != i);
  }
  core_free(T->ctx, done);
  return CDT3_OK;
}

cdt3_status dt_pairs_add(dt_tess *T, dt_worker *W, dt_pairs *P, uint32_t a, uint32_t b) {
  if (2 * (P->n + 1) > P->cap &&
      dt_wgrow(T, W, (void **)&P->a, &P->cap, 2 * (P->n + 1), sizeof(uint32_t)))
    return CDT3_ELIMIT;
  P->a[2 * P->n] = a;
  P->a[2 * P->n + 1] = b;
  P->n++;
  return CDT3_OK;
}

/* Same-round duplicates (see dt_buildstate): for each round, an open hash of
 * its slots by coordinates (core_point_hash); a slot whose point equals one
 * already in the table is listed with it. */
static cdt3_status round_dups(dt_tess *T, const uint32_t *levs, int nlev, dt_pairs *out) {
  uint32_t maxn = 0;
  for (int L = 0; L < nlev; L++)
    if (levs[L + 1] - levs[L] > maxn) maxn = levs[L + 1] - levs[L];
  size_t cap = 16;
  while (cap < 2 * (size_t)maxn) cap *= 2;
  uint32_t *tab = core_malloc(T->ctx, cap * sizeof(uint32_t));
  if (!tab) return CDT3_ELIMIT;
  cdt3_status st = CDT3_OK;
  for (int L = 0; L < nlev && !st; L++) {
    uint32_t lo = levs[L] < 4 ? 4 : levs[L], hi = levs[L + 1]; /* slots 0..3: the first tet */
    if (hi <= lo + 1) continue;
    size_t m = 16;
    while (m < 2 * (size_t)(hi - lo)) m *= 2;
    memset(tab, 0xFF, m * sizeof(uint32_t));
    for (uint32_t r = lo; r < hi && !st; r++) {
      const double *p = T->xyz + 3 * (size_t)r;
      size_t h = core_point_hash(p) & (m - 1);
      while (tab[h] != DT_NONE && !same_point(T->xyz + 3 * (size_t)tab[h], p)) h = (h + 1) & (m - 1);
      if (tab[h] == DT_NONE)
        tab[h] = r;
      else
        st = dt_pairs_add(T, T->w, out, r, tab[h]);
    }
  }
  core_free(T->ctx, tab);
  return st;
}

cdt3_status dt_build_reserve(dt_buildstate *B, size_t more) {
  dt_tess *T = B->T;
  double rate = B->inserted > 64 ? (double)T->ntets / (double)B->inserted : 7.0;
  size_t want = (size_t)T->ntets + (size_t)((double)more * rate * 1.01) +
                (size_t)B->nw * dt_chunk(T) + 256;
  return want > T->cap_tets ? dt_reserve_total(T, want) : CDT3_OK;
}

cdt3_status dt_build_seq(dt_buildstate *B, const uint32_t *list, size_t nlist, uint32_t lo,
                         uint32_t hi) {
  dt_tess *T = B->T;
  dt_worker *W = &B->w[0];
  size_t kd = 0, n = list ? nlist : hi - lo;
  if (!list)
    while (kd < B->nsdup && B->sdup[2 * kd] < lo) kd++;
  /* capacity: re-estimated at 1/8, 1/4, 1/2 of the way (the rate of tets per
   * point settles as the mesh grows) */
  size_t next = n / 8;
  if (dt_build_reserve(B, n)) return CDT3_ELIMIT;
  for (size_t k = 0; k < n; k++) {
    if (k == next) {
      if (dt_build_reserve(B, n - k)) return CDT3_ELIMIT;
      next = next * 2;
    }
    uint32_t r = list ? list[k] : lo + (uint32_t)k;
    if (!list && kd < B->nsdup && B->sdup[2 * kd] == r) {
      kd++;
      continue;
    }
    if (core_tick(T->ctx, B->inserted, B->total)) return CDT3_ECANCEL;
    uint32_t v;
    int rc = dt_build_insert(T, W, r, &v);
    if (rc == DT_INS_DUP) {
      if (dt_pairs_add(T, W, &B->dup[0], r, v)) return CDT3_ELIMIT;
    } else if (rc != DT_INS_DONE) {
      return CDT3_ELIMIT; /* no deferral without a round: out of memory */
    }
    B->inserted++;
  }
  return CDT3_OK;
}

static int cmp_pair(const void *a, const void *b) {
  uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
  return x < y ? -1 : x > y;
}

/* The coinciding vertex of slot r among the walk duplicates D (sorted), or r. */
static uint32_t rep_of(const dt_pairs *D, uint32_t r) {
  size_t lo = 0, hi = D->n;
  while (lo < hi) {
    size_t mid = (lo + hi) / 2;
    if (D->a[2 * mid] < r)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < D->n && D->a[2 * lo] == r ? D->a[2 * lo + 1] : r;
}

/* T->dups from the walk duplicates of every worker and the same-round ones,
 * in slot order, as input ids. */
static cdt3_status collect_dups(dt_buildstate *B, const uint32_t *order) {
  dt_tess *T = B->T;
  dt_pairs *D = &B->dup[0];
  for (int k = 1; k < B->nw; k++)
    for (size_t i = 0; i < B->dup[k].n; i++)
      if (dt_pairs_add(T, T->w, D, B->dup[k].a[2 * i], B->dup[k].a[2 * i + 1])) return CDT3_ELIMIT;
  if (D->n > 1) qsort(D->a, D->n, 2 * sizeof(uint32_t), cmp_pair);
  size_t nd = D->n + B->nsdup;
  if (!nd) return CDT3_OK;
  T->dups = core_malloc(T->ctx, 2 * nd * sizeof(uint32_t));
  if (!T->dups) return CDT3_ELIMIT;
  /* merge by slot; a same-round duplicate coincides with what its round's
   * first point coincides with (itself when inserted) */
  size_t i = 0, j = 0;
  while (i < D->n || j < B->nsdup) {
    uint32_t r, v;
    if (j == B->nsdup || (i < D->n && D->a[2 * i] < B->sdup[2 * j])) {
      r = D->a[2 * i];
      v = D->a[2 * i + 1];
      i++;
    } else {
      r = B->sdup[2 * j];
      v = rep_of(D, B->sdup[2 * j + 1]);
      j++;
    }
    T->dups[2 * T->ndups] = order[r];
    T->dups[2 * T->ndups + 1] = order[v];
    T->ndups++;
  }
  return CDT3_OK;
}

cdt3_status dt_build(dt_tess *T, const dt_build_opt *opt) {
  cdt3_ctx *ctx = T->ctx;
  uint32_t n = T->npoints, nact = n; /* points to insert: order[0..nact) */
  if (T->ntets) return core_error(ctx, CDT3_EFAIL, "dt_build: already built");
  if (T->skip) {
    nact = 0;
    for (uint32_t v = 0; v < n; v++) nact += !T->skip[v];
  }
  if (nact < 4)
    return core_error(ctx, CDT3_EINPUT,
                      "%u %spoints: a tetrahedralization needs at least 4 points not in one plane",
                      nact, T->skip ? "distinct " : "");
  cdt3_status st = dt_scratch_init(T);
  if (st) return st;
  int layout = opt ? opt->layout : DT_LAYOUT_INSERTION;
  /* DT_LAYOUT_INSERTION: one thread, exactly as earlier releases inserted
   * (order, walks, slots), so the later phases see the same T */
  int compat = layout == DT_LAYOUT_INSERTION;
  int threads = !compat && opt && opt->threads > 1 ? opt->threads : 1;
  if (threads > DT_MAXTHREADS) threads = DT_MAXTHREADS;
  T->threads = threads;
  /* Capacity for about 3 tets per point from the start (points in convex
   * position give that many, uniform ones over 6): the arrays are then not
   * regrown through a series of small copies, whose freed blocks the
   * allocator keeps (touched memory that the peak RSS counts). Reserved
   * before the insertion order, whose scratch (the keys, the sort's
   * buffers) then lives in vert, not in blocks freed again. */
  if ((st = dt_reserve_total(T, 3 * (size_t)nact + 1024))) return st;
  uint32_t *order = core_malloc(ctx, (size_t)n * sizeof(uint32_t));
  if (!order) return CDT3_ELIMIT;
  uint32_t levs[DT_MAXLEV + 2];
  int nlev;
  void *bscratch = T->cap_tets * 4 * sizeof(uint32_t) >= dt_brio_scratch(n) ? (void *)T->vert : NULL;
  if ((st = dt_brio_order(ctx, T->xyz, n, &T->rng, compat, threads, bscratch, order, levs, &nlev))) {
    core_free(ctx, order);
    return st;
  }
  if (T->skip) { /* the points left out go last, the others keep their order */
    uint32_t *tail = core_malloc(ctx, ((size_t)(n - nact) + 1) * sizeof(uint32_t));
    if (!tail) {
      core_free(ctx, order);
      return CDT3_ELIMIT;
    }
    uint32_t a = 0, b = 0;
    for (int L = 0; L < nlev; L++) { /* each round keeps its points, less the left out */
      uint32_t lo = levs[L], hi = levs[L + 1];
      levs[L] = a;
      for (uint32_t r = lo; r < hi; r++) {
        if (T->skip[order[r]])
          tail[b++] = order[r];
        else
          order[a++] = order[r];
      }
    }
    levs[nlev] = a;
    memcpy(order + nact, tail, (size_t)b * sizeof(uint32_t));
    core_free(ctx, tail);
  }
  if ((st = first_simplex(T, T->xyz, order, nact))) {
    core_free(ctx, order);
    return st;
  }
  /* points by insertion rank */
  double *xs = core_malloc(ctx, 3 * (size_t)n * sizeof(double));
  if (!xs) {
    core_free(ctx, order);
    return CDT3_ELIMIT;
  }
  for (uint32_t r = 0; r < n; r++) memcpy(xs + 3 * (size_t)r, T->xyz + 3 * (size_t)order[r], 3 * sizeof(double));
  core_free(ctx, T->xyz);
  T->xyz = xs;
  T->cap_points = n;
  if (T->rank) {
    if (!(T->gid = core_malloc(ctx, (size_t)n * sizeof(uint32_t)))) {
      core_free(ctx, order);
      return CDT3_ELIMIT;
    }
    for (uint32_t r = 0; r < n; r++) T->gid[r] = T->rank[order[r]];
  } else {
    T->gid = order;
  }
  dt_buildstate B;
  memset(&B, 0, sizeof B);
  B.T = T;
  B.nw = threads;
  B.total = nact;
  dt_pairs sd = {NULL, 0, 0};
  B.w = core_calloc(ctx, (size_t)threads, sizeof *B.w);
  B.dup = core_calloc(ctx, (size_t)threads, sizeof *B.dup);
  if (!B.w || !B.dup) {
    st = CDT3_ELIMIT;
    goto done;
  }
  for (int k = 0; k < threads; k++) dt_worker_init(&B.w[k], core_rng_next(&T->rng), 1);
  if (compat) B.w[0].rng = T->w->rng; /* the walks continue one sequence */
  /* one thread finds every duplicate by its walk, in slot order */
  int distinct = (opt && opt->distinct) || T->skip; /* no duplicates to find */
  if (threads > 1 && !distinct && (st = round_dups(T, levs, nlev, &sd))) goto done;
  B.sdup = sd.a;
  B.nsdup = sd.n;
  if ((st = make_first(T))) goto done;
  B.w[0].last = T->last;
  B.inserted = 4;
  for (int L = 0; L < nlev && !st; L++) {
    uint32_t lo = levs[L] < 4 ? 4 : levs[L], hi = levs[L + 1];
    if (lo >= hi) continue;
    st = threads > 1 ? dt_par_level(&B, lo, hi) : dt_build_seq(&B, NULL, 0, lo, hi);
  }
  for (int k = 0; k < threads; k++) {
    dt_pool_return(T, &B.w[k]);
    dt_worker_merge_counts(T, &B.w[k]);
  }
  if (compat) T->w->rng = B.w[0].rng;
  if (st) goto done;
  if ((st = collect_dups(&B, order))) goto done;
  if (distinct && T->ndups) { /* the caller merged every duplicate */
    st = core_error(ctx, CDT3_EFAIL, "internal error: point %u coincides with point %u, which were not merged",
                    T->dups[0], T->dups[1]);
    goto done;
  }
  /* back to input ids, in canonical order (or in place) */
  if (layout == DT_LAYOUT_CANONICAL) {
    if ((st = dt_canonical_layout(T, order))) goto done;
    T->last = DT_NONE;
    for (uint32_t t = 0; t < T->ntets && T->last == DT_NONE; t++)
      if (!dt_is_ghost(T, t)) T->last = t;
  } else if (layout == DT_LAYOUT_ANY) { /* dt_export renames, sorts and unpermutes */
    T->relabel = order;
    if (T->gid == order) T->gid = NULL;
    order = NULL;
    T->last = B.w[0].last;
    goto done;
  } else {
    for (size_t k = 0; k < 4 * (size_t)T->ntets; k++) {
      uint32_t v = T->vert[k];
      if (v != DT_INF) T->vert[k] = order[v];
    }
    T->last = B.w[0].last; /* the last insertion's */
  }
  if ((st = dt_unpermute(T, order, 0, NULL))) goto done;
  /* Constraint bits start now (zero): phase 1 never needs flags[], so the
   * array is only allocated here and the insertions never write it. */
  if (!(T->flags = core_calloc(ctx, T->cap_tets + 1, 1))) st = CDT3_ELIMIT;
done:
  if (st) {
    /* leave T consistent for dt_free; the mesh is unusable */
    T->ntets = 0;
  }
  if (B.w)
    for (int k = 0; k < threads; k++) dt_worker_free(ctx, &B.w[k]);
  if (B.dup)
    for (int k = 0; k < threads; k++) core_free(ctx, B.dup[k].a);
  core_free(ctx, B.w);
  core_free(ctx, B.dup);
  core_free(ctx, sd.a);
  if (T->gid != order) core_free(ctx, T->gid);
  core_free(ctx, order);
  T->gid = NULL;
  if (T->ndups) {
    core_log(ctx, 0, "%u duplicate points merged (0-based: point %u coincides with point %u%s)", T->ndups,
             T->dups[0], T->dups[1], T->ndups > 1 ? ", ..." : "");
  }
  if (threads > 1) {
    core_event_add(ctx, "dt.par_rounds", B.n_par_rounds);
    core_event_add(ctx, "dt.par_points", B.n_par_points);
    core_event_add(ctx, "dt.par_deferred", B.n_deferred);
    core_event_add(ctx, "dt.par_sequential_tail", B.n_seq_tail);
  }
  core_event_add(ctx, "dt.duplicate_points", T->ndups);
  core_event_add(ctx, "dt.points", n);
  if (!st) {
    core_event_add(ctx, "dt.tets", dt_nfinite(T));
    core_event_add(ctx, "dt.hull_faces", T->nghost);
  }
  dt_report(T);
  return st;
}
