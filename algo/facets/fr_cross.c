/* fr_cross.c -- the crossing tetrahedra of a missing region: the tets around
 * every edge of T that crosses the open region. Vertices of the facet count as
 * lying on it (combinatorially, whatever their coordinates): an edge with
 * an endpoint in the region, or with both endpoints on the facet, never
 * crosses it; the other edges are tested exactly against the region's
 * subfaces (a facet vertex outside the region is tested by its coordinates:
 * a warped facet can pass above or below it). Seeds: the edges opposite each
 * boundary edge of the region in its ring of tets (the tet abde with d below
 * and e above), then, when none crosses, the edges opposite each region
 * vertex in its star. An edge whose endpoints lie exactly in the plane of a
 * region subface (off the facet) and that crosses the region in that plane
 * is recorded apart (st->cv.xflat): no cavity can remove it. */
#include "fr_internal.h"

static int box_meets(const double *bx, const double *p, const double *q) {
  for (int d = 0; d < 3; d++) {
    double lo = p[d] < q[d] ? p[d] : q[d], hi = p[d] < q[d] ? q[d] : p[d];
    if (hi < bx[d] || lo > bx[3 + d]) return 0;
  }
  return 1;
}

/* p, q, a, b, c exactly coplanar: does the open segment pq properly cross an
 * edge of triangle abc in the facet's projection (p and q are vertices of T,
 * so they are not inside the subface: crossing an edge means entering it)? */
static int coplanar_cross(const fr_state *st, const double *P, const double *Q, const double *A,
                          const double *B, const double *C) {
  int ku = st->c->surf.ku[st->rg.facet], kv = st->c->surf.kv[st->rg.facet];
  double p[2] = {P[ku], P[kv]}, q[2] = {Q[ku], Q[kv]};
  double t[3][2] = {{A[ku], A[kv]}, {B[ku], B[kv]}, {C[ku], C[kv]}};
  for (int e = 0; e < 3; e++) {
    const double *x = t[e], *y = t[(e + 1) % 3];
    int o1 = pred_orient2d(p, q, x), o2 = pred_orient2d(p, q, y);
    int o3 = pred_orient2d(x, y, p), o4 = pred_orient2d(x, y, q);
    if (o1 * o2 < 0 && o3 * o4 < 0) return 1;
  }
  return 0;
}

int fr_edge_crosses(fr_state *st, uint32_t p, uint32_t q, int *ptop) {
  const dt_tess *T = st->T;
  const double *P = dt_point(T, p), *Q = dt_point(T, q);
  if (!box_meets(st->rg.box, P, Q)) return 0;
  const ct_surf *S = &st->c->surf;
  for (size_t k = 0; k < st->rg.reg.n; k++) {
    uint32_t s = st->rg.reg.a[k];
    const uint32_t *v = S->v + 3 * (size_t)s;
    const double *A = dt_point(T, v[0]), *B = dt_point(T, v[1]), *C = dt_point(T, v[2]);
    double bx[6];
    for (int d = 0; d < 3; d++) {
      double lo = A[d], hi = A[d];
      if (B[d] < lo) lo = B[d];
      if (B[d] > hi) hi = B[d];
      if (C[d] < lo) lo = C[d];
      if (C[d] > hi) hi = C[d];
      bx[d] = lo, bx[3 + d] = hi;
    }
    if (!box_meets(bx, P, Q)) continue;
    pred_st r;
    pred_st_type ty = pred_segment_triangle(P, Q, A, B, C, &r);
    if (ty == PRED_ST_COPLANAR) {
      if (coplanar_cross(st, P, Q, A, B, C)) return 2;
      continue;
    }
    if (ty != PRED_ST_MEET || r.seg != PRED_SEG_INTERIOR) continue;
    int hit = r.tri == PRED_TRI_INTERIOR;
    if (r.tri == PRED_TRI_EDGE) {
      uint32_t n = ct_surf_across(S, s, r.index);
      hit = n != CT_NONE && fr_in_region_s(st, n);
    }
    if (hit) {
      *ptop = r.op > 0;
      return 1;
    }
  }
  return 0;
}

static const int tet_edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

/* Tests edge pq once (h1 remembers tested edges); pushes it when it crosses. */
static fr_res try_edge(fr_state *st, uint32_t p, uint32_t q) {
  uint32_t f = st->rg.facet;
  if (p == DT_INF || q == DT_INF) return FR_OK;
  /* the region's own vertices are on it, and no edge between two vertices of
   * the facet crosses it (a facet does not cross itself); a facet vertex
   * elsewhere is an ordinary vertex here: a warped facet can pass below it */
  if (fr_in_region_v(st, p) || fr_in_region_v(st, q)) return FR_OK;
  if (ct_cofacet(&st->c->surf, f, p) && ct_cofacet(&st->c->surf, f, q)) return FR_OK;
  uint32_t a = p < q ? p : q, b = p < q ? q : p;
  if (ct_hash_get(&st->sc.h1, a, b, 0) != CT_NONE) return FR_OK;
  if (ct_hash_put(st->ctx, &st->sc.h1, a, b, 0, 1)) return FR_ERROR;
  int top = 0, c = fr_edge_crosses(st, p, q, &top);
  if (!c) return FR_OK;
  if (c == 2) return ct_push2(st->ctx, &st->cv.xflat, p, q) ? FR_ERROR : FR_OK;
  if (ct_push2(st->ctx, &st->cv.xedge, top ? p : q, top ? q : p)) return FR_ERROR;
  return FR_OK;
}

int fr_ring(fr_state *st, uint32_t a, uint32_t b, uint32_t *n) {
  uint32_t t;
  int ia, ib;
  if (!dt_find_edge(st->T, a, b, &t, &ia, &ib)) return 0;
  *n = dt_edge_ring(st->T, t, ia, ib, st->sc.tmp.a, (uint32_t)st->sc.tmp.cap);
  if (*n > st->sc.tmp.cap) {
    if (core_grow(st->ctx, (void **)&st->sc.tmp.a, &st->sc.tmp.cap, *n, sizeof(uint32_t))) return -1;
    *n = dt_edge_ring(st->T, t, ia, ib, st->sc.tmp.a, (uint32_t)st->sc.tmp.cap);
  }
  return 1;
}

fr_res fr_find_crossing(fr_state *st) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  st->cv.cav.n = st->cv.xedge.n = st->cv.xflat.n = 0;
  if (fr_fit(st)) return FR_ERROR;
  if (!st->sc.tmp.cap && core_grow(ctx, (void **)&st->sc.tmp.a, &st->sc.tmp.cap, 64, sizeof(uint32_t)))
    return FR_ERROR;
  ct_hash_clear(ctx, &st->sc.h1);
  fr_tnew(st);
  fr_res r = FR_OK;
  /* seeds around the boundary edges */
  for (size_t k = 0; r == FR_OK && k < st->rg.bnd.n; k += 2) {
    uint32_t n;
    int g = fr_ring(st, st->rg.bnd.a[k], st->rg.bnd.a[k + 1], &n);
    if (g < 0) return FR_ERROR;
    for (uint32_t j = 0; g && r == FR_OK && j < n; j++) {
      const uint32_t *tv = T->vert + 4 * (size_t)st->sc.tmp.a[j];
      uint32_t o[2], m = 0;
      for (int c = 0; c < 4; c++)
        if (tv[c] != st->rg.bnd.a[k] && tv[c] != st->rg.bnd.a[k + 1]) o[m++] = tv[c];
      r = try_edge(st, o[0], o[1]);
    }
  }
  /* seeds around the region's vertices */
  for (size_t k = 0; r == FR_OK && !st->cv.xedge.n && k < st->rg.rverts.n; k++) {
    uint32_t v = st->rg.rverts.a[k];
    uint32_t n = dt_vertex_star(T, v, st->sc.tmp.a, (uint32_t)st->sc.tmp.cap);
    if (n > st->sc.tmp.cap) {
      if (core_grow(ctx, (void **)&st->sc.tmp.a, &st->sc.tmp.cap, n, sizeof(uint32_t))) return FR_ERROR;
      n = dt_vertex_star(T, v, st->sc.tmp.a, (uint32_t)st->sc.tmp.cap);
    }
    for (uint32_t j = 0; r == FR_OK && j < n; j++) {
      const uint32_t *tv = T->vert + 4 * (size_t)st->sc.tmp.a[j];
      for (int e = 0; r == FR_OK && e < 6; e++) {
        uint32_t x = tv[tet_edges[e][0]], y = tv[tet_edges[e][1]];
        if (x != v && y != v) r = try_edge(st, x, y);
      }
    }
  }
  /* breadth-first search: the ring of every crossing edge, new crossing edges
   * among the edges of the tets added */
  for (size_t k = 0; r == FR_OK && k < st->cv.xedge.n; k += 2) {
    uint32_t n;
    int g = fr_ring(st, st->cv.xedge.a[k], st->cv.xedge.a[k + 1], &n);
    if (g < 0) return FR_ERROR;
    if (!g) return FR_FAIL;
    size_t first = st->cv.cav.n;
    for (uint32_t j = 0; j < n; j++) {
      uint32_t t = st->sc.tmp.a[j];
      if (fr_tis(st, t)) continue;
      if (dt_is_ghost(T, t)) return FR_FAIL; /* a crossing edge on the hull */
      fr_tset(st, t);
      if (ct_push(ctx, &st->cv.cav, t)) return FR_ERROR;
    }
    for (size_t j = first; r == FR_OK && j < st->cv.cav.n; j++) {
      const uint32_t *tv = T->vert + 4 * (size_t)st->cv.cav.a[j];
      for (int e = 0; r == FR_OK && e < 6; e++) r = try_edge(st, tv[tet_edges[e][0]], tv[tet_edges[e][1]]);
    }
  }
  /* an edge in the facet's plane across the region: only a Steiner point on
   * it removes it (REFINEREGION at the crossing) */
  if (r == FR_OK && st->cv.xflat.n) r = FR_FLAT_CROSSING;
  return r;
}
