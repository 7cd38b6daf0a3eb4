/* dt_build.c -- phase 1: the Delaunay tetrahedralization of all points.
 *
 * The points are inserted in BRIO/Hilbert order. For cache locality they are
 * copied in that order and renamed 0..n-1 by insertion slot while building;
 * order[slot] keeps the input id and gid[slot] its tie-break rank (dt_rank:
 * gid is order itself when no ranks are set), which is what the symbolic
 * perturbation uses, so the result is the same set of tets as with any other
 * insertion order. At the end
 * the vertex ids in the tets are renamed back to input ids and the points
 * permuted back in place. */
#include "dt_internal.h"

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

/* Moves the first simplex's points to order[0..3]; CDT3_EFAIL when the points
 * do not span 3D. */
static cdt3_status first_simplex(dt_tess *T, const double *xyz, uint32_t *order, uint32_t n) {
  const double *p0 = xyz + 3 * (size_t)order[0];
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
  if (i == n) return core_error(T->ctx, CDT3_EFAIL, "all %u %s coincide: no tetrahedralization", n, what);
  SWAP(1, i);
  for (i = 2; i < n && pred_collinear3d(p0, PT(1), PT(i)); i++) {
  }
  if (i == n)
    return core_error(T->ctx, CDT3_EFAIL, "all %u %s are collinear: no tetrahedralization", n, what);
  SWAP(2, i);
  for (i = 3; i < n && pred_orient3d_st(&T->pst, p0, PT(1), PT(2), PT(i)) == 0; i++) {
  }
  if (i == n)
    return core_error(T->ctx, CDT3_EFAIL, "all %u %s are coplanar: no tetrahedralization", n, what);
  SWAP(3, i);
  if (pred_orient3d_st(&T->pst, p0, PT(1), PT(2), PT(3)) < 0) SWAP(1, 2);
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

/* Puts the points back in input order in place: xyz[order[r]] = old xyz[r]. */
static cdt3_status unpermute(dt_tess *T, const uint32_t *order) {
  uint32_t n = T->npoints;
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

static cdt3_status add_dup(dt_tess *T, uint32_t p, uint32_t v, size_t *cap) {
  if (dt_grow(T, (void **)&T->dups, cap, 2 * ((size_t)T->ndups + 1), sizeof(uint32_t)))
    return CDT3_ELIMIT;
  T->dups[2 * T->ndups] = p;
  T->dups[2 * T->ndups + 1] = v;
  T->ndups++;
  return CDT3_OK;
}

cdt3_status dt_build(dt_tess *T, const dt_build_opt *opt) {
  (void)opt;
  cdt3_ctx *ctx = T->ctx;
  uint32_t n = T->npoints, nact = n; /* points to insert: order[0..nact) */
  if (T->ntets) return core_error(ctx, CDT3_EFAIL, "dt_build: already built");
  if (T->skip) {
    nact = 0;
    for (uint32_t v = 0; v < n; v++) nact += !T->skip[v];
  }
  if (nact < 4)
    return core_error(ctx, CDT3_EFAIL,
                      "%u %spoints: a tetrahedralization needs at least 4 points not in one plane",
                      nact, T->skip ? "distinct " : "");
  cdt3_status st = dt_scratch_init(T);
  if (st) return st;
  uint32_t *order = core_malloc(ctx, (size_t)n * sizeof(uint32_t));
  if (!order) return CDT3_ELIMIT;
  if ((st = dt_brio_order(ctx, T->xyz, n, &T->rng, order))) {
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
    for (uint32_t r = 0; r < n; r++) {
      if (T->skip[order[r]])
        tail[b++] = order[r];
      else
        order[a++] = order[r];
    }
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
  /* Capacity: the slack of a growing array costs up to its growth factor in
   * bytes per tet at the peak, so the final size is estimated instead. Points
   * arrive in random rounds, so tets per inserted point so far predict the
   * total: at ranks n/16, n/8, n/4, n/2, 3n/4 reserve 1% above the
   * extrapolation. (Uniform points give about 6.75 tets per point, points on
   * a sphere about 3.) In between, the arrays grow by 1/8 if needed. */
  size_t cap_dups = 0;
  uint32_t next_check = nact / 16 > 4 ? nact / 16 : 4;
  if ((st = dt_reserve_total(T, (size_t)next_check * 7 + 1024)) || (st = make_first(T))) goto done;
  for (uint32_t r = 4; r < nact; r++) {
    if (r == next_check) {
      size_t used = (size_t)T->ntets - T->nfree;
      size_t est = (size_t)((double)used * ((double)nact / (double)r) * 1.01) + 1024;
      if ((st = dt_reserve_total(T, est))) goto done;
      uint32_t m = nact;
      next_check = r < m / 8 ? m / 8 : r < m / 4 ? m / 4 : r < m / 2 ? m / 2 : r < m / 4 * 3 ? m / 4 * 3 : m;
      if (next_check <= r) next_check = m;
    }
    if ((st = core_tick(ctx, r, n))) goto done;
    const double *p = xs + 3 * (size_t)r;
    uint32_t t = dt_walk(T, p, T->last, T->seps3);
    if (!dt_is_ghost(T, t)) {
      const uint32_t *tv = T->vert + 4 * t;
      int dup = -1;
      for (int k = 0; k < 4; k++)
        if (same_point(xs + 3 * (size_t)tv[k], p)) dup = k;
      if (dup >= 0) {
        if (T->skip) { /* the caller merged every duplicate */
          st = core_error(ctx, CDT3_EFAIL, "internal error: point %u coincides with point %u, which were not merged",
                          order[r], order[tv[dup]]);
          goto done;
        }
        if ((st = add_dup(T, order[r], order[tv[dup]], &cap_dups))) goto done;
        continue;
      }
    }
    if ((st = dt_insert_at(T, r, t, NULL, NULL))) goto done;
  }
  /* Constraint bits start now (zero): phase 1 never needs flags[], so the
   * array is only allocated here and the insertions never write it. */
  if (!(T->flags = core_calloc(ctx, T->cap_tets + 1, 1))) {
    st = CDT3_ELIMIT;
    goto done;
  }
  /* back to input ids */
  for (size_t k = 0; k < 4 * (size_t)T->ntets; k++) {
    uint32_t v = T->vert[k];
    if (v != DT_INF) T->vert[k] = order[v];
  }
  st = unpermute(T, order);
done:
  if (st) {
    /* leave T consistent for dt_free; the mesh is unusable */
    T->ntets = 0;
  }
  if (T->gid != order) core_free(ctx, T->gid);
  core_free(ctx, order);
  T->gid = NULL;
  if (T->ndups) {
    core_log(ctx, 0, "%u duplicate points merged (0-based: point %u coincides with point %u%s)", T->ndups,
             T->dups[0], T->dups[1], T->ndups > 1 ? ", ..." : "");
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
