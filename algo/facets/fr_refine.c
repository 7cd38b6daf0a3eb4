/* fr_refine.c -- REFINEREGION: when the region cannot be recovered as it is
 * (the halves disagree, the cavity pulled in a vertex on the wrong side, or a
 * step failed), a Steiner point on the longest missing edge of the region, at
 * fr_split_param of the way along it (off the midpoint, deterministic; for a
 * region of one subface whose edges all exist, its centroid; at an edge in
 * the facet's plane that crosses the region, the crossing). If that point
 * encroaches a subsegment of the facet (lies strictly
 * inside its diametral sphere), the subsegment is split instead, at the
 * projection of that point (fr_split_subseg: then the point encroaches
 * neither half, and splits of stacked segments line up), so that facet
 * points never come close to segments. Subsegments the
 * insertion destroyed are recovered again; the region's subfaces go back to
 * the queue. */
#include "fr_internal.h"

#include <math.h>

/* A projection point closer than this fraction of the edge to an end falls
 * back to the midpoint (short new edges cascade). */
#define FR_REFINE_END_T 0.2

static double dist2(const double *a, const double *b) {
  double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

/* p's conflict region in T: the tets whose circumsphere holds p strictly,
 * connected to the tet containing p (ghosts: p beyond their hull face),
 * into st->sc.tmp. Constraint faces are ignored: the
 * insertion unmarks the subfaces p's facet cavity holds, so this is the
 * larger set, and encroachment is judged on it. */
static cdt3_status conflicts(fr_state *st, const double *p, uint32_t hint) {
  dt_tess *T = st->T;
  ct_vec *c = &st->sc.tmp;
  c->n = 0;
  uint32_t t;
  int i1, i2;
  dt_locate(T, p, hint, &t, &i1, &i2);
  fr_tnew(st);
  fr_tset(st, t);
  if (ct_push(st->ctx, c, t)) return CDT3_ELIMIT;
  for (size_t k = 0; k < c->n && k < 4096; k++) {
    uint32_t u = c->a[k];
    for (int i = 0; i < 4; i++) {
      uint32_t n = dt_nbr(T, u, i);
      if (fr_tis(st, n)) continue;
      fr_tset(st, n);
      const uint32_t *v = T->vert + 4 * (size_t)n;
      int in = v[3] == DT_INF ? pred_orient3d(dt_point(T, v[0]), dt_point(T, v[1]), dt_point(T, v[2]), p) > 0
                              : pred_insphere(dt_point(T, v[0]), dt_point(T, v[1]), dt_point(T, v[2]),
                                              dt_point(T, v[3]), p) > 0;
      if (in && ct_push(st->ctx, c, n)) return CDT3_ELIMIT;
    }
  }
  return CDT3_OK;
}

/* The longest subsegment on p's conflict region (an edge of one of its tets)
 * whose diametral sphere holds p strictly, or CT_NONE. */
static uint32_t encroached(fr_state *st, const double *p, uint32_t hint, cdt3_status *err) {
  const ct_segs *G = &st->c->segs;
  static const int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  uint32_t best = CT_NONE;
  double bestlen = -1;
  if ((*err = conflicts(st, p, hint))) return CT_NONE;
  for (size_t k = 0; k < st->sc.tmp.n; k++) {
    const uint32_t *v = st->T->vert + 4 * (size_t)st->sc.tmp.a[k];
    for (int e = 0; e < 6; e++) {
      if (v[E[e][0]] == DT_INF || v[E[e][1]] == DT_INF) continue;
      uint32_t g = ct_seg_find(G, v[E[e][0]], v[E[e][1]]);
      if (g == CT_NONE) continue;
      const double *A = dt_point(st->T, G->ab[2 * (size_t)g]), *B = dt_point(st->T, G->ab[2 * (size_t)g + 1]);
      double m[3] = {0.5 * (A[0] + B[0]), 0.5 * (A[1] + B[1]), 0.5 * (A[2] + B[2])};
      double len2 = dist2(A, B);
      if (4 * dist2(p, m) < len2 && (len2 > bestlen || (len2 == bestlen && g < best))) best = g, bestlen = len2;
    }
  }
  return best;
}

/* Requeues the region's live subfaces. */
static cdt3_status requeue(fr_state *st) {
  cdt3_status r = CDT3_OK;
  for (size_t k = 0; !r && k < st->rg.reg.n; k++) r = fr_queue_push(st, st->rg.reg.a[k]);
  return r;
}

cdt3_status fr_refine_region(fr_state *st, uint32_t s0) {
  ct_surf *S = &st->c->surf;
  dt_tess *T = st->T;
  uint32_t f = st->rg.facet;
  st->n.refine++;
  /* the point: midpoint of the longest missing edge */
  uint32_t a = CT_NONE, b = CT_NONE;
  double best = -1;
  for (size_t k = 0; k < st->rg.inner.n; k += 2) {
    uint32_t x = st->rg.inner.a[k], y = st->rg.inner.a[k + 1];
    double l = dist2(dt_point(T, x), dt_point(T, y));
    if (l > best) best = l, a = x, b = y;
  }
  double p[3];
  int centroid = 0, at_cross = 0;
  if (st->cv.xflat.n) {
    /* an edge pq in the plane crosses the region: split the missing edge it
     * crosses most centrally, at the crossing */
    const double *P = dt_point(T, st->cv.xflat.a[0]), *Q = dt_point(T, st->cv.xflat.a[1]);
    int ku = S->ku[f], kv = S->kv[f];
    double p2[2] = {P[ku], P[kv]}, q2[2] = {Q[ku], Q[kv]}, bestd = 2;
    for (size_t k = 0; k < st->rg.inner.n; k += 2) {
      const double *X = dt_point(T, st->rg.inner.a[k]), *Y = dt_point(T, st->rg.inner.a[k + 1]);
      double x2[2] = {X[ku], X[kv]}, y2[2] = {Y[ku], Y[kv]};
      if (pred_orient2d(p2, q2, x2) * pred_orient2d(p2, q2, y2) >= 0 ||
          pred_orient2d(x2, y2, p2) * pred_orient2d(x2, y2, q2) >= 0)
        continue;
      double d1 = (q2[0] - p2[0]) * (x2[1] - p2[1]) - (q2[1] - p2[1]) * (x2[0] - p2[0]);
      double d2 = (q2[0] - p2[0]) * (y2[1] - p2[1]) - (q2[1] - p2[1]) * (y2[0] - p2[0]);
      double t = d1 / (d1 - d2);
      if (!(t > 0 && t < 1) || fabs(t - 0.5) >= bestd) continue;
      bestd = fabs(t - 0.5);
      a = st->rg.inner.a[k], b = st->rg.inner.a[k + 1];
      for (int d = 0; d < 3; d++) p[d] = X[d] + t * (Y[d] - X[d]);
      at_cross = 1;
    }
  }
  if (a == CT_NONE) {
    /* one subface, all edges present: its centroid when strictly inside in
     * projection, else the midpoint of its longest edge */
    const uint32_t *v = S->v + 3 * (size_t)s0;
    const double *A = dt_point(T, v[0]), *B = dt_point(T, v[1]), *C = dt_point(T, v[2]);
    for (int d = 0; d < 3; d++) p[d] = (A[d] + B[d] + C[d]) / 3;
    double P[2] = {p[S->ku[f]], p[S->kv[f]]};
    centroid = 1;
    for (int i = 0; i < 3 && centroid; i++) {
      const double *X = dt_point(T, v[i]), *Y = dt_point(T, v[(i + 1) % 3]);
      double X2[2] = {X[S->ku[f]], X[S->kv[f]]}, Y2[2] = {Y[S->ku[f]], Y[S->kv[f]]};
      if (pred_orient2d(X2, Y2, P) <= 0) centroid = 0;
    }
    if (!centroid)
      for (int i = 0; i < 3; i++) {
        double l = dist2(dt_point(T, v[i]), dt_point(T, v[(i + 1) % 3]));
        if (l > best) best = l, a = v[i], b = v[(i + 1) % 3];
      }
  }
  if (!centroid) {
    const double *A = dt_point(T, a), *B = dt_point(T, b);
    int at_end = (p[0] == A[0] && p[1] == A[1] && p[2] == A[2]) || (p[0] == B[0] && p[1] == B[1] && p[2] == B[2]);
    if (!at_cross || at_end) fr_split_point_of(st, a, b, p);
    uint32_t g = ct_seg_find(&st->c->segs, a, b);
    if (g != CT_NONE) {
      cdt3_status r = fr_split_subseg(st, g, NULL, NULL);
      if (!r) r = fr_segs_recover(st);
      return r ? r : requeue(st);
    }
  }
  core_log(st->ctx, 2, "facets: refineregion on facet %u: %s %u-%u", f,
           centroid ? "centroid of subface with" : at_cross ? "crossing on" : "split point of",
           centroid ? S->v[3 * (size_t)s0] : a, centroid ? S->v[3 * (size_t)s0 + 1] : b);
  cdt3_status er;
  uint32_t g = encroached(st, p, T->vtet[centroid ? S->v[3 * (size_t)s0] : a], &er);
  if (er) return er;
  if (g != CT_NONE) {
    st->n.encroach++;
    /* at p's projection: p then encroaches neither half */
    cdt3_status r = fr_split_subseg(st, g, p, NULL);
    if (!r) r = fr_segs_recover(st);
    return r ? r : requeue(st);
  }
  cdt3_status r = fr_steiner_check(st, f);
  if (r) return r;
  const double *A = centroid ? NULL : dt_point(T, a), *B = centroid ? NULL : dt_point(T, b);
  if (!centroid && ((p[0] == A[0] && p[1] == A[1] && p[2] == A[2]) || (p[0] == B[0] && p[1] == B[1] && p[2] == B[2]))) {
    char nm[400];
    return core_error(st->ctx, CDT3_EFAIL,
                      "%s: facet recovery: edge %u-%u is too short to split in double precision",
                      ct_facet_name(st->c, f, nm, sizeof nm), a + (uint32_t)st->pp->plc->firstnumber,
                      b + (uint32_t)st->pp->plc->firstnumber);
  }
  /* the facet cavity of p: unmarked, so that it does not block the insertion */
  uint32_t seeds[2] = {centroid ? s0 : ct_surf_dedge(S, f, a, b), centroid ? CT_NONE : ct_surf_dedge(S, f, b, a)};
  ct_vec K = {0};
  int ks = 0;
  r = fr_surf_cavity(st, f, seeds, 2, p, &K, &ks);
  uint32_t hint = T->vtet[centroid ? S->v[3 * (size_t)s0] : a], q = CT_NONE;
  if (!r) r = fr_insert_point(st, p, hint, CDT3_POINT_FACET, f, &q);
  if (r == CDT3_EFAIL) { /* name the facet, as the other messages of this phase do */
    char nm[400];
    r = core_error_prefix(st->ctx, r, ct_facet_name(st->c, f, nm, sizeof nm));
  }
  if (!r) st->n.steiner_facet++;
  if (!r) r = fr_surf_fill(st, f, &K, ks, q, CT_NONE, CT_NONE);
  ct_vec_free(st->ctx, &K);
  if (!r) r = fr_check_lost(st, q);
  if (!r) r = fr_segs_recover(st);
  return r ? r : requeue(st);
}
