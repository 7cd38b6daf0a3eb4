/* fr_surf.c -- the subfaces of every facet during facet recovery: triangles
 * over global vertex ids, looked up by directed edge (within a facet) and by
 * vertex triple; facet membership of vertices; Steiner points entered by a 2D
 * Bowyer-Watson cavity in the facet's projection that never crosses a
 * subsegment. The facet CDTs of phase 2 only seed them. */
#include "fr_internal.h"

#include <math.h>
#include <string.h>

static void uv(const fr_state *st, uint32_t f, uint32_t v, double o[2]) {
  const double *p = dt_point(st->T, v);
  o[0] = p[st->c->surf.ku[f]];
  o[1] = p[st->c->surf.kv[f]];
}

int fr_surf_folds(const fr_state *st, uint32_t f, uint32_t s, uint32_t a, uint32_t b, const double p[3]) {
  if (s == CT_NONE) return 0;
  const uint32_t *v = st->c->surf.v + 3 * (size_t)s;
  double P[2] = {p[st->c->surf.ku[f]], p[st->c->surf.kv[f]]};
  for (int i = 0; i < 3; i++) {
    uint32_t x = v[i], y = v[(i + 1) % 3];
    if ((x == a && y == b) || (x == b && y == a)) continue;
    double X[2], Y[2];
    uv(st, f, x, X);
    uv(st, f, y, Y);
    if (pred_orient2d(X, Y, P) <= 0) return 1;
  }
  return 0;
}

cdt3_status fr_queue_push(fr_state *st, uint32_t s) {
  uint8_t *fl = st->c->surf.fl;
  if (fl[s] & (CT_S_DEAD | CT_S_DONE | FR_S_QUEUED)) return CDT3_OK;
  fl[s] |= FR_S_QUEUED;
  return ct_push(st->ctx, &st->queue, s);
}

cdt3_status fr_surf_add(fr_state *st, uint32_t f, uint32_t a, uint32_t b, uint32_t c, uint32_t *id) {
  uint32_t s;
  cdt3_status r = ct_surf_add(st->c, f, a, b, c, &s);
  if (r == CDT3_EFAIL) st->err = r;
  if (!r && id) *id = s;
  return r ? r : fr_queue_push(st, s);
}

int fr_surf_mark(fr_state *st, uint32_t s) {
  if (!ct_surf_mark(st->c, s)) return 0;
  st->c->surf.fl[s] &= (uint8_t)~(FR_S_QUEUED | FR_S_POSTPONED);
  return 1;
}

cdt3_status fr_surf_unrecover(fr_state *st, uint32_t s) {
  if (st->c->surf.fl[s] & CT_S_DEAD) return CDT3_OK;
  ct_surf_unmark(st->c, s);
  return fr_queue_push(st, s);
}

/* ------------------------------------------------------------ Steiner points */

static int incircle_pt(const fr_state *st, uint32_t f, uint32_t s, const double *p) {
  const uint32_t *v = st->c->surf.v + 3 * (size_t)s;
  double A[2], B[2], C[2], P[2] = {p[st->c->surf.ku[f]], p[st->c->surf.kv[f]]};
  uv(st, f, v[0], A);
  uv(st, f, v[1], B);
  uv(st, f, v[2], C);
  return pred_incircle(A, B, C, P);
}

/* A tet of T on the face of recovered subface s holds p strictly in its
 * circumsphere: the 3D insertion would reach s (the facet need not be planar,
 * so the 2D test alone does not decide this). */
static int face_conflicts(fr_state *st, uint32_t s, const double *p) {
  dt_tess *T = st->T;
  uint32_t t;
  int i;
  if (!ct_surf_face(st->c, s, &t, &i)) return 0;
  uint32_t side[2] = {t, dt_nbr(T, t, i)};
  for (int k = 0; k < 2; k++) {
    const uint32_t *q = T->vert + 4 * (size_t)side[k];
    if (q[3] == DT_INF) continue;
    if (pred_insphere(dt_point(T, q[0]), dt_point(T, q[1]), dt_point(T, q[2]), dt_point(T, q[3]), p) > 0) return 1;
  }
  return 0;
}

static int in_cav(const fr_state *st, uint32_t s) { return ct_hash_get(&st->sc.hk, s, 0, 0) != CT_NONE; }

cdt3_status fr_surf_cavity(fr_state *st, uint32_t f, const uint32_t *seeds, int nseeds, const double *p,
                           ct_vec *K, int *kseeds) {
  ct_surf *S = &st->c->surf;
  cdt3_ctx *ctx = st->ctx;
  K->n = 0;
  ct_hash_clear(ctx, &st->sc.hk);
  for (int k = 0; k < nseeds; k++) {
    if (seeds[k] == CT_NONE || in_cav(st, seeds[k])) continue;
    if (ct_hash_put(ctx, &st->sc.hk, seeds[k], 0, 0, 1) || ct_push(ctx, K, seeds[k])) return CDT3_ELIMIT;
  }
  *kseeds = (int)K->n;
  for (size_t k = 0; k < K->n; k++) {
    uint32_t t = K->a[k];
    for (int i = 0; i < 3; i++) {
      uint32_t u = S->v[3 * (size_t)t + i], v = S->v[3 * (size_t)t + (i + 1) % 3];
      if (ct_seg_find(&st->c->segs, u, v) != CT_NONE) continue;
      uint32_t n = ct_hash_get(&S->edge, f, v, u);
      if (n == CT_NONE || in_cav(st, n)) continue;
      if (incircle_pt(st, f, n, p) <= 0 && !((S->fl[n] & CT_S_DONE) && face_conflicts(st, n, p))) continue;
      if (ct_hash_put(ctx, &st->sc.hk, n, 0, 0, 1) || ct_push(ctx, K, n)) return CDT3_ELIMIT;
    }
  }
  cdt3_status r = CDT3_OK;
  for (size_t k = 0; !r && k < K->n; k++)
    if (S->fl[K->a[k]] & CT_S_DONE) {
      r = fr_surf_unrecover(st, K->a[k]);
      if (!r) r = ct_push(ctx, &st->unmarked, K->a[k]);
    }
  return r;
}

/* Steiner point q of facet f is not strictly left of edge u-v of a subface
 * it splits (the exact orientation decided); the message says how far
 * beyond the edge q lies in the projection (core_line_ulps). */
static cdt3_status fold_error(fr_state *st, uint32_t f, uint32_t q, uint32_t u, uint32_t v) {
  char nm[400];
  uint32_t base = (uint32_t)st->pp->plc->firstnumber;
  double U[2], V[2], Q[2];
  uv(st, f, u, U);
  uv(st, f, v, V);
  uv(st, f, q, Q);
  double ulps = core_line_ulps(U, V, Q, 2);
  return core_error(st->ctx, CDT3_EFAIL,
                    "%s: facet recovery: Steiner point %u turns a subface over in projection (it lies %.2g ulp "
                    "beyond edge %u-%u of a subface it splits%s)",
                    ct_facet_name(st->c, f, nm, sizeof nm), q + base, ulps, u + base, v + base,
                    ulps < 1 ? ": the subface is thinner there than the rounding of a point" : "");
}

cdt3_status fr_surf_fill(fr_state *st, uint32_t f, ct_vec *K, int nseeds, uint32_t q, uint32_t a, uint32_t b) {
  ct_surf *S = &st->c->surf;
  cdt3_ctx *ctx = st->ctx;
  /* K's boundary must see q strictly on its left: drop the (non-seed)
   * triangles whose outer edge does not, until none is left */
  for (int changed = 1; changed;) {
    changed = 0;
    ct_hash_clear(ctx, &st->sc.hk);
    for (size_t k = 0; k < K->n; k++)
      if (ct_hash_put(ctx, &st->sc.hk, K->a[k], 0, 0, 1)) return CDT3_ELIMIT;
    for (size_t k = 0; k < K->n && !changed; k++) {
      uint32_t t = K->a[k];
      for (int i = 0; i < 3 && !changed; i++) {
        uint32_t u = S->v[3 * (size_t)t + i], v = S->v[3 * (size_t)t + (i + 1) % 3];
        uint32_t n = ct_hash_get(&S->edge, f, v, u);
        if (n != CT_NONE && in_cav(st, n) && ct_seg_find(&st->c->segs, u, v) == CT_NONE) continue;
        if ((u == a && v == b) || (u == b && v == a)) continue;
        if (ct_orient2d(st->c, f, u, v, q) > 0) continue;
        if (k < (size_t)nseeds) return fold_error(st, f, q, u, v);
        K->a[k] = K->a[--K->n]; /* drop it; it stays a subface and is queued */
        changed = 1;
      }
    }
  }
  ct_vec *nt = &st->sc.tmp2;
  nt->n = 0;
  for (size_t k = 0; k < K->n; k++) {
    uint32_t t = K->a[k];
    for (int i = 0; i < 3; i++) {
      uint32_t u = S->v[3 * (size_t)t + i], v = S->v[3 * (size_t)t + (i + 1) % 3];
      uint32_t n = ct_hash_get(&S->edge, f, v, u);
      if (n != CT_NONE && in_cav(st, n) && ct_seg_find(&st->c->segs, u, v) == CT_NONE) continue;
      if ((u == a && v == b) || (u == b && v == a)) continue;
      if (ct_push2(ctx, nt, u, v)) return CDT3_ELIMIT;
    }
  }
  cdt3_status r = ct_surf_add_vertex(st->c, f, q);
  for (size_t k = 0; k < K->n; k++) ct_surf_kill(st->c, K->a[k]);
  for (size_t k = 0; !r && k < nt->n; k += 2) r = fr_surf_add(st, f, nt->a[k], nt->a[k + 1], q, NULL);
  nt->n = 0;
  return r;
}

/* ------------------------------------------------------------ setup */

/* A facet that is one triangle, its CDT deferred and never split (fct_set
 * builds those lazily): the projection as cdt2d would choose it (largest
 * component of the normal, counterclockwise agreeing with it), so the
 * polygon's order is counterclockwise. Building its CDT only to read the
 * triangle back would cost more than all of this. */
static cdt3_status plain_triangle(fr_state *st, uint32_t f) {
  const plc_prep *pp = st->pp;
  const uint32_t *v = plc_prep_poly_verts(pp, pp->fct_poly[f]);
  const double *a = dt_point(st->T, v[0]), *b = dt_point(st->T, v[1]), *c = dt_point(st->T, v[2]);
  double x[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, y[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  double n[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
  int ax = 0;
  for (int d = 1; d < 3; d++)
    if (fabs(n[d]) > fabs(n[ax])) ax = d;
  int ku = (ax + 1) % 3, kv = (ax + 2) % 3;
  if (n[ax] < 0) {
    int t = ku;
    ku = kv, kv = t;
  }
  ct_surf_set_proj(st->c, f, ku, kv);
  cdt3_status r = CDT3_OK;
  for (int k = 0; !r && k < 3; k++) r = ct_surf_add_vertex(st->c, f, v[k]);
  if (r) return r;
  /* the exact projected orientation decides (the rounded normal may not) */
  int o = ct_orient2d(st->c, f, v[0], v[1], v[2]);
  if (o == 0) {
    char nm[400];
    return core_error(st->ctx, CDT3_EFAIL, "%s: facet recovery: the triangle is degenerate in projection",
                      ct_facet_name(st->c, f, nm, sizeof nm));
  }
  return o > 0 ? fr_surf_add(st, f, v[0], v[1], v[2], NULL) : fr_surf_add(st, f, v[0], v[2], v[1], NULL);
}

/* ---- which region triangles of a merged facet are in its members
 *
 * The CDT region of a merged facet can include areas that are in none of its
 * input facets (a ring of coplanar facets around an opening: the merged
 * polygons enclose the opening and no hole point removes it). Triangles never
 * straddle the union of the members' regions (merged facets have no hole
 * points, so a member's region is the union of its polygons' interiors): the
 * union's boundary edges are subsegments. So the region triangles connected
 * across edges that are no subsegment are wholly in the union or wholly out,
 * and one corner decides for all of them: at a corner v that is a vertex of
 * member polygons, the union near v is the union of those polygons' interior
 * angles at v (a vertex of a valid PLC lies on no other facet's edge or
 * interior), so the triangle is in the union when its angle at v lies in one
 * of them -- exact orientations on input points and the triangle's own. */

/* Orientation of polygon p in facet f's projection: the sign of the corner at
 * its lowest vertex (lexicographic), which is convex; 0 when degenerate. */
static int poly_orient(const fr_state *st, uint32_t f, uint32_t p) {
  const cdt3_plc *plc = st->pp->plc;
  const uint32_t *v = plc_poly_verts(plc, p);
  uint32_t n = plc_poly_nverts(plc, p), lo = 0;
  int ku = st->c->surf.ku[f], kv = st->c->surf.kv[f];
  for (uint32_t i = 1; i < n; i++) {
    const double *a = plc->xyz + 3 * (size_t)v[i], *b = plc->xyz + 3 * (size_t)v[lo];
    if (a[ku] < b[ku] || (a[ku] == b[ku] && a[kv] < b[kv])) lo = i;
  }
  const uint32_t *rep = st->pp->rep;
  return ct_orient2d(st->c, f, rep[v[(lo + n - 1) % n]], rep[v[lo]], rep[v[(lo + 1) % n]]);
}

/* Direction v -> d in the closed angle from ray v -> a counterclockwise to
 * ray v -> b (facet f's projection). */
static int in_angle(const fr_state *st, uint32_t f, uint32_t v, uint32_t a, uint32_t b, uint32_t d) {
  int oab = ct_orient2d(st->c, f, v, a, b), oa = ct_orient2d(st->c, f, v, a, d), ob = ct_orient2d(st->c, f, v, b, d);
  if (oab > 0) return oa >= 0 && ob <= 0;
  if (oab < 0) return !(ob > 0 && oa < 0);
  return oa >= 0; /* a straight angle: the half-plane left of v -> a */
}

/* The triangle (v, x, y), counterclockwise, has its angle at v inside the
 * interior angle of polygon p (orientation o) at its vertex v, between its
 * neighbours pv (before v) and nx (after v). */
/* The point that stands for x in the angle tests at v: a Steiner point on a
 * segment with end v lies on the ray from v to the segment's other end, which
 * it only approximates once rounded (in the projection it may fall just
 * outside the angle whose side it is on); that end is exact. Else x. */
static uint32_t on_ray_of(const fr_state *st, uint32_t v, uint32_t x) {
  if (ct_kind(st->c, x) != CDT3_POINT_SEGMENT) return x;
  uint32_t s = ct_carrier(st->c, x);
  if (s == CT_NONE || s >= st->pp->nsegs) return x;
  uint32_t e0 = st->pp->seg[2 * (size_t)s], e1 = st->pp->seg[2 * (size_t)s + 1];
  return e0 == v ? e1 : e1 == v ? e0 : x;
}

static int corner_inside(const fr_state *st, uint32_t f, int o, uint32_t pv, uint32_t v, uint32_t nx, uint32_t x,
                         uint32_t y) {
  uint32_t a = o > 0 ? nx : pv, b = o > 0 ? pv : nx; /* the interior runs from a to b counterclockwise */
  x = on_ray_of(st, v, x);
  y = on_ray_of(st, v, y);
  if (x == v || y == v || x == y) return 0; /* no angle to decide by */
  if (!in_angle(st, f, v, a, b, x) || !in_angle(st, f, v, a, b, y)) return 0;
  /* the triangle's angle does not straddle the rays (they are subsegments):
   * it is inside unless it is the complement of a reflex angle, x on b's ray
   * and y on a's */
  int xb = ct_orient2d(st->c, f, v, b, x) == 0 && ct_orient2d(st->c, f, v, a, x) != 0;
  int ya = ct_orient2d(st->c, f, v, a, y) == 0 && ct_orient2d(st->c, f, v, b, y) != 0;
  return !(xb && ya);
}

/* keep[k] = 1 for the n region triangles tri of merged facet f that lie in
 * its members' regions (see above). Linear in the facet's size. */
static cdt3_status member_filter(fr_state *st, uint32_t f, const uint32_t *tri, size_t n, uint8_t *keep) {
  cdt3_ctx *ctx = st->ctx;
  const plc_prep *pp = st->pp;
  const cdt3_plc *plc = pp->plc;
  cdt3_status r = CDT3_OK;
  /* member polygon corners at each vertex: (polygon, position) chained per vertex */
  ct_vec ent = {0}, nxt = {0};
  ct_hash *head = &st->sc.h1, *edge = &st->sc.h2;
  ct_hash_clear(ctx, head);
  ct_hash_clear(ctx, edge);
  ct_hash_clear(ctx, &st->sc.h3); /* polygon -> orientation + 1 */
  for (uint32_t k = pp->fct_in_start[f]; !r && k < pp->fct_in_start[f + 1]; k++) {
    uint32_t g = pp->fct_in[k];
    for (uint32_t p = plc->facet_poly[g]; !r && p < plc->facet_poly[g + 1]; p++) {
      uint32_t m = plc_poly_nverts(plc, p);
      if (m < 3) continue;
      for (uint32_t i = 0; !r && i < m; i++) {
        uint32_t v = pp->rep[plc_poly_verts(plc, p)[i]], h = ct_hash_get(head, v, 0, 0);
        uint32_t e = (uint32_t)(ent.n / 2);
        r = ct_push2(ctx, &ent, p, i);
        if (!r) r = ct_push(ctx, &nxt, h);
        if (!r) r = ct_hash_put(ctx, head, v, 0, 0, e);
      }
    }
  }
  /* triangles by directed edge, then components across non-subsegment edges */
  for (size_t k = 0; !r && k < n; k++) {
    keep[k] = 2; /* undecided */
    for (int i = 0; !r && i < 3; i++) r = ct_hash_put(ctx, edge, tri[3 * k + i], tri[3 * k + (i + 1) % 3], 0, (uint32_t)k);
  }
  ct_vec comp = {0};
  for (size_t k0 = 0; !r && k0 < n; k0++) {
    if (keep[k0] != 2) continue;
    comp.n = 0;
    keep[k0] = 3; /* in the component being formed */
    r = ct_push(ctx, &comp, (uint32_t)k0);
    int in = -1;
    for (size_t j = 0; !r && j < comp.n; j++) {
      const uint32_t *t = tri + 3 * (size_t)comp.a[j];
      for (int i = 0; !r && i < 3; i++) {
        uint32_t v = t[i], x = t[(i + 1) % 3], y = t[(i + 2) % 3];
        for (uint32_t e = in < 0 ? ct_hash_get(head, v, 0, 0) : CT_NONE; e != CT_NONE && in < 0; e = nxt.a[e]) {
          uint32_t p = ent.a[2 * (size_t)e], pos = ent.a[2 * (size_t)e + 1], m = plc_poly_nverts(plc, p);
          const uint32_t *pv = plc_poly_verts(plc, p);
          uint32_t oc = ct_hash_get(&st->sc.h3, p, 0, 0);
          if (oc == CT_NONE && (r = ct_hash_put(ctx, &st->sc.h3, p, 0, 0, oc = (uint32_t)(poly_orient(st, f, p) + 1))))
            break;
          int o = (int)oc - 1;
          if (o && corner_inside(st, f, o, pp->rep[pv[(pos + m - 1) % m]], v, pp->rep[pv[(pos + 1) % m]], x, y))
            in = 1;
        }
        if (ct_seg_find(&st->c->segs, v, x) != CT_NONE) continue;
        uint32_t u = ct_hash_get(edge, x, v, 0);
        if (u == CT_NONE || keep[u] != 2) continue;
        keep[u] = 3;
        r = ct_push(ctx, &comp, u);
      }
    }
    if (in < 0) in = 0; /* no corner at a member vertex decided: out */
    for (size_t j = 0; j < comp.n; j++) keep[comp.a[j]] = (uint8_t)in;
  }
  ct_vec_free(ctx, &comp);
  ct_vec_free(ctx, &ent);
  ct_vec_free(ctx, &nxt);
  return r;
}

cdt3_status fr_surf_init(fr_state *st) {
  cdt3_ctx *ctx = st->ctx;
  fct_set *fs = st->c->fs;
  uint32_t nf = fs->n;
  uint32_t *tri = NULL;
  uint8_t *keep = NULL;
  size_t cap = 0, capk = 0;
  /* at least one subface per facet: on a triangle surface, exactly */
  cdt3_status r = ct_surf_reserve(st->c, nf);
  for (uint32_t f = 0; !r && f < nf; f++) {
    /* a deferred CDT (a plain triangle) with splits recorded is built now,
     * one without is its own triangle, and each CDT is freed once its
     * subfaces exist, so that at most one is held beyond those of phase 2 */
    if (!fs->cdt[f] && !fct_set_pending(fs, f)) {
      r = plain_triangle(st, f);
      continue;
    }
    fct_cdt *c;
    r = fct_set_get(fs, f, &c);
    if (r) break;
    ct_surf_set_proj(st->c, f, c->ku, c->kv);
    for (uint32_t v = 0; !r && v < c->nv; v++)
      if (c->glob[v] != PLC_NONE) r = ct_surf_add_vertex(st->c, f, c->glob[v]);
    size_t n = 0;
    if (!r) r = fct_cdt_region(c, &tri, &n, &cap);
    int merged = st->pp->fct_in_start[f + 1] - st->pp->fct_in_start[f] > 1;
    if (!r && merged && n > capk) {
      core_free(ctx, keep);
      capk = n;
      keep = core_malloc(ctx, capk);
      if (!keep) r = CDT3_ENOMEM;
    }
    if (!r && merged) r = member_filter(st, f, tri, n, keep);
    for (size_t k = 0; !r && k < n; k++) {
      if (merged && !keep[k]) {
        st->n.merge_dropped++;
        continue;
      }
      r = fr_surf_add(st, f, tri[3 * k], tri[3 * k + 1], tri[3 * k + 2], NULL);
    }
    fct_cdt_free(c);
    fs->cdt[f] = NULL;
  }
  core_free(ctx, tri);
  core_free(ctx, keep);
  /* the CDTs only seed the subfaces */
  fct_set_free(st->c->fs);
  st->c->fs = NULL;
  return r;
}

