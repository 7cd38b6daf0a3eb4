/* cl_region.c -- phase 3 of the classic algorithm: the subfaces, missing
 * regions and their crossing tetrahedra, and the recovery loop.
 *
 * Subfaces are the region triangles of every facet's (in-plane flipped) CDT.
 * First every subface that already is a face of T is marked (constraint bit),
 * so that no cavity can destroy it unnoticed; then, facet by facet, each
 * missing subface s gets its missing region: the subfaces of its facet
 * reached from s across edges that are not edges of T. Its crossing
 * tetrahedra are the tets with an edge that meets the open region at a point
 * inside the edge: inside a region subface or on an edge shared by two region
 * subfaces (exact segment-triangle tests). They are found among the stars of
 * the region's vertices and then across faces of crossing tets. A region
 * without crossing tets is covered by other faces of T among its own
 * vertices (co-circular or nearly coplanar vertices triangulated otherwise
 * in the facet than in T): as TetGen 1.4.2 does, its subfaces are rearranged
 * into those faces (rearrange below). Where no such faces tile it (a facet
 * that is not planar), the classic algorithm, which has no REMESHREGION,
 * fails: CDT3_EFAIL. */
#include "classic.h"

#include <stdio.h>
#include <string.h>

static int has_edge(cl_state *st, uint32_t a, uint32_t b) {
  uint32_t t;
  int ia, ib;
  return dt_find_edge(st->T, a, b, &t, &ia, &ib);
}

static cdt3_status add_subface(cl_state *st, uint32_t f, const uint32_t *v) {
  cdt3_ctx *ctx = st->ctx;
  if ((size_t)st->nsub + 1 > st->cap_sub) {
    size_t c1 = st->cap_sub, c2 = st->cap_sub, c3 = st->cap_sub;
    if (core_grow(ctx, (void **)&st->sv, &c1, (size_t)st->nsub + 1, 3 * sizeof(uint32_t)) ||
        core_grow(ctx, (void **)&st->sfct, &c2, (size_t)st->nsub + 1, sizeof(uint32_t)) ||
        core_grow(ctx, (void **)&st->sdone, &c3, (size_t)st->nsub + 1, 1))
      return CDT3_ELIMIT;
    st->cap_sub = c1 < c2 ? (c1 < c3 ? c1 : c3) : (c2 < c3 ? c2 : c3);
  }
  uint32_t s = st->nsub++;
  memcpy(st->sv + 3 * (size_t)s, v, 3 * sizeof(uint32_t));
  st->sfct[s] = f;
  st->sdone[s] = 0;
  cdt3_status r = CDT3_OK;
  for (int k = 0; !r && k < 3; k++) r = cl_hash_put(ctx, &st->dedge, v[k], v[(k + 1) % 3], f, s);
  return r;
}

cdt3_status cl_subfaces_init(cl_state *st) {
  uint32_t *tri = NULL;
  size_t cap = 0;
  cdt3_status r = CDT3_OK;
  for (uint32_t f = 0; !r && f < st->fs->n; f++) {
    size_t n = 0;
    r = fct_cdt_region(st->fs->cdt[f], &tri, &n, &cap);
    for (size_t k = 0; !r && k < n; k++) r = add_subface(st, f, tri + 3 * k);
  }
  core_free(st->ctx, tri);
  st->n_subfaces = st->nsub;
  return r;
}

/* Marks subface s recovered when it is a face of T: 1, else 0. */
static int mark_present(cl_state *st, uint32_t s) {
  const uint32_t *v = st->sv + 3 * (size_t)s;
  uint32_t t;
  int i;
  if (!dt_find_face(st->T, v[0], v[1], v[2], &t, &i)) return 0;
  dt_set_constraint(st->T, t, i, 1);
  st->sdone[s] = 1;
  return 1;
}

cdt3_status cl_form_region(cl_state *st, uint32_t s) {
  cdt3_ctx *ctx = st->ctx;
  uint32_t f = st->facet = st->sfct[s];
  st->reg.n = st->rverts.n = 0;
  if (cl_stamp_fit(ctx, &st->smark, st->nsub) || cl_stamp_fit(ctx, &st->vmark, st->T->npoints) ||
      (st->T->npoints > st->cap_vcls &&
       core_grow(ctx, (void **)&st->vcls, &st->cap_vcls, st->T->npoints, sizeof(int8_t))))
    return CDT3_ELIMIT;
  cl_stamp_new(&st->smark);
  cl_stamp_new(&st->vmark);
  cl_set(&st->smark, s);
  if (cl_push(ctx, &st->reg, s)) return CDT3_ELIMIT;
  for (size_t k = 0; k < st->reg.n; k++) {
    const uint32_t *v = st->sv + 3 * (size_t)st->reg.a[k];
    for (int e = 0; e < 3; e++) {
      uint32_t a = v[e], b = v[(e + 1) % 3];
      if (has_edge(st, a, b)) continue;
      uint32_t nb = cl_hash_get(&st->dedge, b, a, f);
      if (nb == CL_NONE || st->sdone[nb]) {
        char nm[400];
        return core_error(ctx, CDT3_EFAIL, "%s: the boundary edge %u-%u of a missing region is no edge of the "
                                           "tetrahedralization (a subsegment was lost)",
                          cl_facet_name(st, f, nm, sizeof nm), a + (uint32_t)st->pp->plc->firstnumber,
                          b + (uint32_t)st->pp->plc->firstnumber);
      }
      if (cl_is(&st->smark, nb)) continue;
      cl_set(&st->smark, nb);
      if (cl_push(ctx, &st->reg, nb)) return CDT3_ELIMIT;
    }
  }
  for (int k = 0; k < 3; k++) st->rbox[k] = 1e308, st->rbox[k + 3] = -1e308;
  for (size_t k = 0; k < st->reg.n; k++) {
    const uint32_t *v = st->sv + 3 * (size_t)st->reg.a[k];
    for (int e = 0; e < 3; e++) {
      const double *p = dt_point(st->T, v[e]);
      for (int j = 0; j < 3; j++) {
        if (p[j] < st->rbox[j]) st->rbox[j] = p[j];
        if (p[j] > st->rbox[j + 3]) st->rbox[j + 3] = p[j];
      }
      if (cl_is(&st->vmark, v[e])) continue;
      cl_set(&st->vmark, v[e]);
      st->vcls[v[e]] = 0;
      if (cl_push(ctx, &st->rverts, v[e])) return CDT3_ELIMIT;
    }
  }
  return CDT3_OK;
}

/* Is v a vertex of the current region? */
static int in_region_v(const cl_state *st, uint32_t v) {
  return v != DT_INF && cl_is(&st->vmark, v) && st->vcls[v] == 0;
}

/* Does the edge pq meet the open region inside pq? 1 yes, 0 no, -1 an endpoint
 * that is not a region vertex lies on the region (it cannot be classified). */
static int edge_crosses(cl_state *st, uint32_t p, uint32_t q) {
  if (p == DT_INF || q == DT_INF) return 0;
  const double *P = dt_point(st->T, p), *Q = dt_point(st->T, q);
  for (int j = 0; j < 3; j++) {
    double lo = P[j] < Q[j] ? P[j] : Q[j], hi = P[j] < Q[j] ? Q[j] : P[j];
    if (hi < st->rbox[j] || lo > st->rbox[j + 3]) return 0;
  }
  int pin = in_region_v(st, p), qin = in_region_v(st, q);
  uint32_t f = st->facet;
  for (size_t k = 0; k < st->reg.n; k++) {
    const uint32_t *v = st->sv + 3 * (size_t)st->reg.a[k];
    if ((pin && (p == v[0] || p == v[1] || p == v[2])) || (qin && (q == v[0] || q == v[1] || q == v[2]))) continue;
    pred_st r;
    if (pred_segment_triangle(P, Q, dt_point(st->T, v[0]), dt_point(st->T, v[1]), dt_point(st->T, v[2]), &r) !=
        PRED_ST_MEET)
      continue;
    if (r.seg != PRED_SEG_INTERIOR) {
      if ((r.seg == PRED_SEG_P && !pin) || (r.seg == PRED_SEG_Q && !qin)) return -1;
      continue;
    }
    if (r.tri == PRED_TRI_INTERIOR) return 1;
    if (r.tri == PRED_TRI_EDGE) {
      /* edge index 0 = v1v2, 1 = v2v0, 2 = v0v1: interior when the subface
       * across it belongs to the region */
      uint32_t a = v[(r.index + 1) % 3], b = v[(r.index + 2) % 3];
      uint32_t nb = cl_hash_get(&st->dedge, b, a, f);
      if (nb != CL_NONE && cl_is(&st->smark, nb)) return 1;
    }
  }
  return 0;
}

static int edge_crosses_cached(cl_state *st, uint32_t p, uint32_t q, cdt3_status *err) {
  uint32_t a = p < q ? p : q, b = p < q ? q : p;
  uint32_t c = cl_hash_get(&st->hedge, a, b, 0);
  if (c != CL_NONE) return (int)c - 1;
  int x = edge_crosses(st, p, q);
  if (cl_hash_put(st->ctx, &st->hedge, a, b, 0, (uint32_t)(x + 1))) *err = CDT3_ELIMIT;
  return x;
}

/* 1 when tet t crosses the region, 0 not, -1 unclassifiable, 2 a ghost that
 * crosses. */
static int tet_crosses(cl_state *st, uint32_t t, cdt3_status *err) {
  static const int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  const uint32_t *q = st->T->vert + 4 * (size_t)t;
  int any = 0;
  for (int e = 0; e < 6; e++) {
    int x = edge_crosses_cached(st, q[E[e][0]], q[E[e][1]], err);
    if (x < 0) return -1;
    any |= x;
  }
  return any ? (dt_is_ghost(st->T, t) ? 2 : 1) : 0;
}

static cdt3_status cross_fail(cl_state *st, const char *what) {
  char nm[400];
  return core_error(st->ctx, CDT3_EFAIL, "%s: %s", cl_facet_name(st, st->facet, nm, sizeof nm), what);
}

/* Tests tet t (not yet tested) and appends it to the cavity when it crosses. */
static cdt3_status consider(cl_state *st, uint32_t t) {
  cdt3_status err = CDT3_OK;
  cl_set(&st->tmark, t);
  int x = tet_crosses(st, t, &err);
  if (err) return err;
  if (x < 0) return cross_fail(st, "cavity vertices cannot be classified against one plane (a vertex lies on the "
                                   "missing region)");
  if (x == 2) return cross_fail(st, "the missing region is crossed by the convex hull (facet not planar)");
  if (x == 1) {
    cl_set(&st->cmark, t);
    return cl_push(st->ctx, &st->cav, t);
  }
  return CDT3_OK;
}

cdt3_status cl_find_crossing(cl_state *st) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  cdt3_status r = CDT3_OK;
  if (cl_stamp_fit(ctx, &st->tmark, T->ntets) || cl_stamp_fit(ctx, &st->cmark, T->ntets)) return CDT3_ELIMIT;
  cl_stamp_new(&st->tmark);
  cl_stamp_new(&st->cmark);
  cl_hash_clear(&st->hedge);
  st->cav.n = 0;
  for (size_t k = 0; !r && k < st->rverts.n; k++) {
    cl_vec *L = &st->tmp;
    uint32_t n = dt_vertex_star(T, st->rverts.a[k], L->a, (uint32_t)L->cap);
    if (n > L->cap) {
      if (core_grow(ctx, (void **)&L->a, &L->cap, n, sizeof(uint32_t))) return CDT3_ELIMIT;
      n = dt_vertex_star(T, st->rverts.a[k], L->a, (uint32_t)L->cap);
    }
    for (uint32_t j = 0; !r && j < n; j++)
      if (!cl_is(&st->tmark, L->a[j])) r = consider(st, L->a[j]);
  }
  for (size_t k = 0; !r && k < st->cav.n; k++)
    for (int i = 0; !r && i < 4; i++) {
      uint32_t u = dt_nbr(T, st->cav.a[k], i);
      if (!cl_is(&st->tmark, u)) r = consider(st, u);
    }
  return r;
}

/* Every subface recovered and every live subsegment an edge of T. */
static cdt3_status check_done(cl_state *st) {
  for (uint32_t s = 0; s < st->nsub; s++) {
    const uint32_t *v = st->sv + 3 * (size_t)s;
    uint32_t t;
    int i;
    if (!st->sdone[s] || !dt_find_face(st->T, v[0], v[1], v[2], &t, &i) || !dt_constraint(st->T, t, i)) {
      char nm[400];
      return core_error(st->ctx, CDT3_EFAIL, "%s: subface %u-%u-%u is missing after facet recovery (internal error)",
                        cl_facet_name(st, st->sfct[s], nm, sizeof nm), v[0], v[1], v[2]);
    }
  }
  ct_segs *S = st->ss->sub;
  for (uint32_t i = 0; i < S->n; i++) {
    if (S->flags[i] & CT_SEG_DEAD) continue;
    if (!has_edge(st, S->ab[2 * (size_t)i], S->ab[2 * (size_t)i + 1]))
      return core_error(st->ctx, CDT3_EFAIL, "classic: subsegment %u-%u is missing after facet recovery (internal error)",
                        S->ab[2 * (size_t)i], S->ab[2 * (size_t)i + 1]);
  }
  return CDT3_OK;
}

/* Debug log (level 2) of the current region: subfaces, vertices, planarity. */
static void dump_region(cl_state *st) {
  const dt_tess *T = st->T;
  for (size_t k = 0; k < st->reg.n; k++) {
    const uint32_t *v = st->sv + 3 * (size_t)st->reg.a[k];
    core_log(st->ctx, 2, "classic: region subface %u-%u-%u", v[0], v[1], v[2]);
  }
  for (size_t k = 0; k < st->rverts.n; k++) {
    uint32_t v = st->rverts.a[k];
    const double *p = dt_point(T, v);
    core_log(st->ctx, 2, "classic: region vertex %u (%.17g %.17g %.17g)%s", v, p[0], p[1], p[2],
             v >= T->ninput ? " Steiner" : "");
  }
  if (st->rverts.n >= 4) {
    const uint32_t *v = st->sv + 3 * (size_t)st->reg.a[0];
    for (size_t k = 0; k < st->rverts.n; k++)
      core_log(st->ctx, 2, "classic: orient3d(first subface, %u) = %d", st->rverts.a[k],
               pred_orient3d(dt_point(T, v[0]), dt_point(T, v[1]), dt_point(T, v[2]), dt_point(T, st->rverts.a[k])));
  }
}

/* States of directed edges in rearrange (st->hedge, third key word 1). */
enum { RA_OPEN = 1, RA_CLOSED = 2, RA_OUTSIDE = 3 };

static uint32_t ra_get(cl_state *st, uint32_t a, uint32_t b) {
  uint32_t x = cl_hash_get(&st->hedge, a, b, 1);
  return x == CL_NONE ? 0 : x;
}

/* Replaces the current region's subfaces (none of them a face of T, no tet
 * crossing the region) by faces of T with all three vertices region vertices
 * that tile the same polygon, grown from the region's boundary: a directed
 * edge ab is open while no new triangle lies on its left (in the facet's
 * projection, where subfaces are counterclockwise); the left face abc of T
 * around ab with c a region vertex closes it, and opens bc and ca unless
 * their twins are already closed. An edge is closed at most once and the
 * twin of a boundary edge never, so when no edge is left open the new
 * triangles are counterclockwise with the region's boundary as theirs: they
 * cover the region exactly once. With as many triangles as the region had,
 * every region vertex is used. *done = 1 then (the subfaces are replaced and
 * marked present); 0 and nothing changed when the growth gets stuck. */
static cdt3_status rearrange(cl_state *st, int *done) {
  cdt3_ctx *ctx = st->ctx;
  dt_tess *T = st->T;
  const fct_cdt *cd = st->fs->cdt[st->facet];
  const int ku = cd->ku, kv = cd->kv;
  uint32_t f = st->facet;
  cl_vec front = {0}, tri = {0}, ring = {0};
  cdt3_status r = CDT3_OK;
  *done = 0;
  cl_hash_clear(&st->hedge);
  for (size_t k = 0; !r && k < st->reg.n; k++) {
    const uint32_t *v = st->sv + 3 * (size_t)st->reg.a[k];
    for (int e = 0; !r && e < 3; e++) {
      uint32_t a = v[e], b = v[(e + 1) % 3], nb = cl_hash_get(&st->dedge, b, a, f);
      if (nb != CL_NONE && cl_is(&st->smark, nb)) continue;
      if ((r = cl_hash_put(ctx, &st->hedge, a, b, 1, RA_OPEN)) ||
          (r = cl_hash_put(ctx, &st->hedge, b, a, 1, RA_OUTSIDE)) || (r = cl_push(ctx, &front, a)))
        break;
      r = cl_push(ctx, &front, b);
    }
  }
  int stuck = 0;
  while (!r && !stuck && front.n) {
    uint32_t b = front.a[--front.n], a = front.a[--front.n];
    if (ra_get(st, a, b) != RA_OPEN) continue;
    const double *pa = dt_point(T, a), *pb = dt_point(T, b);
    double A[2] = {pa[ku], pa[kv]}, B[2] = {pb[ku], pb[kv]};
    uint32_t t, best = CL_NONE;
    int ia, ib;
    stuck = 1;
    if (!dt_find_edge(T, a, b, &t, &ia, &ib)) break;
    uint32_t n = dt_edge_ring(T, t, ia, ib, ring.a, (uint32_t)ring.cap);
    if (n > ring.cap) {
      if ((r = core_grow(ctx, (void **)&ring.a, &ring.cap, n, sizeof(uint32_t)))) break;
      n = dt_edge_ring(T, t, ia, ib, ring.a, (uint32_t)ring.cap);
    }
    /* the candidates c: left of ab, bc and ca free; of several, the one
     * that no other candidate lies inside */
    for (uint32_t j = 0; j < n; j++)
      for (int i = 0; i < 4; i++) {
        uint32_t c = T->vert[4 * (size_t)ring.a[j] + i];
        if (c == a || c == b || c == best || !in_region_v(st, c)) continue;
        const double *pc = dt_point(T, c);
        double C[2] = {pc[ku], pc[kv]};
        if (pred_orient2d(A, B, C) <= 0) continue;
        uint32_t sbc = ra_get(st, b, c), sca = ra_get(st, c, a);
        if (sbc == RA_CLOSED || sbc == RA_OUTSIDE || sca == RA_CLOSED || sca == RA_OUTSIDE) continue;
        if (best != CL_NONE) {
          const double *pd = dt_point(T, best);
          double D[2] = {pd[ku], pd[kv]};
          if (!(pred_orient2d(B, D, C) >= 0 && pred_orient2d(D, A, C) >= 0)) continue;
        }
        best = c;
      }
    if (best == CL_NONE || tri.n / 3 >= st->reg.n) break;
    stuck = 0;
    uint32_t c = best, e2[2][2] = {{b, c}, {c, a}};
    if ((r = cl_hash_put(ctx, &st->hedge, a, b, 1, RA_CLOSED))) break;
    for (int k = 0; !r && k < 2; k++) {
      uint32_t x = e2[k][0], y = e2[k][1];
      if ((r = cl_hash_put(ctx, &st->hedge, x, y, 1, RA_CLOSED))) break;
      if (!ra_get(st, y, x) &&
          ((r = cl_hash_put(ctx, &st->hedge, y, x, 1, RA_OPEN)) || (r = cl_push(ctx, &front, y)) ||
           (r = cl_push(ctx, &front, x))))
        break;
    }
    if (!r && !(r = cl_push(ctx, &tri, a)) && !(r = cl_push(ctx, &tri, b))) r = cl_push(ctx, &tri, c);
  }
  if (!r && !stuck && tri.n / 3 == st->reg.n) {
    for (size_t k = 0; !r && k < st->reg.n; k++) {
      uint32_t s = st->reg.a[k];
      memcpy(st->sv + 3 * (size_t)s, tri.a + 3 * k, 3 * sizeof(uint32_t));
      for (int e = 0; !r && e < 3; e++)
        r = cl_hash_put(ctx, &st->dedge, tri.a[3 * k + e], tri.a[3 * k + (e + 1) % 3], f, s);
      if (!r && !mark_present(st, s))
        r = core_error(ctx, CDT3_EFAIL, "classic: a rearranged subface is no face (internal error)");
    }
    if (!r) *done = 1, st->n_rearranged++;
  }
  cl_hash_clear(&st->hedge);
  cl_vec_free(ctx, &front);
  cl_vec_free(ctx, &tri);
  cl_vec_free(ctx, &ring);
  return r;
}

cdt3_status cl_recover_facets(cl_state *st) {
  cdt3_status r = cl_subfaces_init(st);
  for (uint32_t s = 0; !r && s < st->nsub; s++) st->n_present += (uint64_t)mark_present(st, s);
  for (uint32_t s = 0; !r && s < st->nsub; s++) {
    if ((r = core_tick(st->ctx, s, st->nsub))) break;
    if (st->sdone[s] || mark_present(st, s)) continue;
    st->n_regions++;
    if ((r = cl_form_region(st, s)) || (r = cl_find_crossing(st))) break;
    if (!st->cav.n) {
      int done;
      if ((r = rearrange(st, &done))) break;
      if (done) continue;
      dump_region(st);
      const uint32_t *v0 = st->sv + 3 * (size_t)s;
      size_t off = 0;
      for (size_t k = 0; k < st->rverts.n; k++)
        off += pred_orient3d(dt_point(st->T, v0[0]), dt_point(st->T, v0[1]), dt_point(st->T, v0[2]),
                             dt_point(st->T, st->rverts.a[k])) != 0;
      char what[300];
      snprintf(what, sizeof what,
               "a missing region of %zu subfaces has no crossing tetrahedra: the tetrahedralization covers it "
               "with other faces that do not tile it (%zu of its %zu vertices are off the plane of its first "
               "subface), and classic mode has no REMESHREGION",
               st->reg.n, off, st->rverts.n);
      r = cross_fail(st, what);
      break;
    }
    st->n_cavities++;
    r = cl_remesh_cavity(st, s);
  }
  if (!r) r = check_done(st);
  return r;
}
