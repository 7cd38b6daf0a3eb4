/* cl_cocirc.c -- the facet triangulations of the classic mode and the removal
 * of co-circular configurations on facets.
 *
 * In-plane Delaunay. A facet CDT (cdt2d.h) tests four exactly coplanar
 * points by their in-plane circle, but four that are not (a facet a little
 * off one plane, rounded Steiner points) by their circle in the facet's
 * projection on a coordinate plane, which for a tilted facet is not the
 * Delaunay triangulation in the facet's own plane -- the one a Delaunay
 * tetrahedralization holds. cl_flip_inplane flips every unconstrained region
 * edge whose two triangles fail the in-plane incircle test (inplane_incircle:
 * exact for exactly coplanar points), when their
 * quadrilateral is strictly convex in the projection. The number of flips per
 * call is bounded (the test need not be symmetric on warped quadrilaterals).
 *
 * Co-circular breaking (Si & Gaertner 2005: a facet's vertices must have a
 * unique Delaunay triangulation that agrees with the tetrahedralization's,
 * or facet recovery has no crossing tetrahedra to work with). Two adjacent
 * triangles of the in-plane Delaunay triangulation that are co-circular
 * (inplane_incircle == 0) get a facet Steiner point near their common circumcenter:
 * the circumcenter moved by a seeded random amount of at most 1e-3 times the
 * quadrilateral's diagonals in the facet plane (the exact circumcenter if the
 * moved point leaves the quadrilateral, the midpoint of the shared edge if
 * the circumcenter itself lies outside it). Per round and facet, only pairs
 * whose vertices no other chosen pair touches are broken (their points are
 * distinct and each lies in its own quadrilateral); rounds repeat until no
 * pair is left. The flips are undone before points are inserted, so every
 * insertion runs on the projected CDT that cdt2d maintains. */
#include "classic.h"

#include <math.h>
#include <string.h>

#define CL_CC_PERTURB 1e-3

static const double *P(const cl_state *st, uint32_t g) { return dt_point(st->T, g); }
static const double *UV(const fct_cdt *c, uint32_t l) { return c->uv + 2 * (size_t)l; }

/* The quadrilateral at corner k of c: triangle (cv, u, v) and across (u, v)
 * the triangle (d, v, u). Returns 0 unless the edge is an unconstrained edge
 * inside the region between two live region triangles of real vertices. */
typedef struct quad {
  uint32_t cv, u, v, d;     /* local ids */
  uint32_t gcv, gu, gv, gd; /* global ids */
} quad;

static int quad_at(const fct_cdt *c, uint32_t k, quad *q) {
  uint32_t t = k / 3, i = k % 3, o = c->tn[k];
  if (o == PLC_NONE || (c->tf[t] & (FCT_CON0 << i))) return 0;
  uint32_t t2 = o / 3;
  if ((c->tf[t] & (FCT_IN | FCT_DEAD)) != FCT_IN || (c->tf[t2] & (FCT_IN | FCT_DEAD)) != FCT_IN) return 0;
  q->cv = c->tv[k];
  q->u = c->tv[3 * t + (i + 1) % 3];
  q->v = c->tv[3 * t + (i + 2) % 3];
  q->d = c->tv[o];
  q->gcv = c->glob[q->cv], q->gu = c->glob[q->u], q->gv = c->glob[q->v], q->gd = c->glob[q->d];
  return q->gcv != PLC_NONE && q->gu != PLC_NONE && q->gv != PLC_NONE && q->gd != PLC_NONE;
}

/* In-plane incircle of the quadrilateral: > 0 when d is strictly inside the
 * circle of (cv, u, v) in their plane. It is the exact sign of d in the
 * sphere through cv, u, v and a point q far off their plane along the
 * facet's projection axis (its normal's largest component): the exact in-plane
 * answer for exactly coplanar points; for points a few ulps off one plane
 * (rounded Steiner points) the same answer unless the four are nearly
 * co-circular. (pred_incircle3d is not used: it needs exact coplanarity.) */
static int inplane_incircle(const cl_state *st, const fct_cdt *c, const quad *q) {
  const double *a = P(st, q->gcv), *b = P(st, q->gu), *e = P(st, q->gv), *d = P(st, q->gd);
  double delta = 0;
  for (int k = 0; k < 3; k++) {
    double m = fabs(a[k]) > fabs(b[k]) ? fabs(a[k]) : fabs(b[k]);
    if (fabs(e[k]) > m) m = fabs(e[k]);
    if (m > delta) delta = m;
  }
  double x[3] = {a[0], a[1], a[2]};
  x[c->axis] = a[c->axis] > 0 ? a[c->axis] - delta : a[c->axis] + delta;
  int o = pred_orient3d(a, b, e, x);
  return o ? o * pred_insphere(a, b, e, x, d) : 0;
}

static int convex(const fct_cdt *c, const quad *q) {
  return pred_orient2d(UV(c, q->cv), UV(c, q->u), UV(c, q->d)) > 0 &&
         pred_orient2d(UV(c, q->d), UV(c, q->v), UV(c, q->cv)) > 0;
}

static cdt3_status push_edge(cdt3_ctx *ctx, cl_vec *s, uint32_t a, uint32_t b) {
  cdt3_status r = cl_push(ctx, s, a);
  return r ? r : cl_push(ctx, s, b);
}

cdt3_status cl_flip_inplane(cl_state *st, fct_cdt *c, cl_vec *log) {
  cdt3_ctx *ctx = st->ctx;
  cl_vec stack = {0};
  cdt3_status r = CDT3_OK;
  for (uint32_t t = 0; !r && t < c->nt; t++) {
    if ((c->tf[t] & (FCT_IN | FCT_DEAD)) != FCT_IN) continue;
    for (uint32_t i = 0; !r && i < 3; i++) {
      quad q;
      uint32_t o = c->tn[3 * t + i];
      if (o != PLC_NONE && o / 3 > t && quad_at(c, 3 * t + i, &q)) r = push_edge(ctx, &stack, q.gu, q.gv);
    }
  }
  uint64_t budget = 10 * (uint64_t)c->nt + 100, done = 0;
  while (!r && stack.n) {
    uint32_t gb = stack.a[--stack.n], ga = stack.a[--stack.n], k;
    if (!fct_cdt_find_edge(c, ga, gb, &k)) continue;
    quad q;
    if (!quad_at(c, k, &q) || inplane_incircle(st, c, &q) != 1 || !convex(c, &q)) continue;
    if (done == budget) {
      st->n_flip_capped++;
      break;
    }
    if ((r = fct_cdt_flip(c, k))) break;
    done++;
    if (log) r = push_edge(ctx, log, q.gcv, q.gd);
    if (!r) r = push_edge(ctx, &stack, q.gcv, q.gu);
    if (!r) r = push_edge(ctx, &stack, q.gu, q.gd);
    if (!r) r = push_edge(ctx, &stack, q.gd, q.gv);
    if (!r) r = push_edge(ctx, &stack, q.gv, q.gcv);
  }
  st->n_flips += done;
  cl_vec_free(ctx, &stack);
  return r;
}

cdt3_status cl_unflip(cl_state *st, fct_cdt *c, cl_vec *log) {
  while (log->n) {
    uint32_t gb = log->a[--log->n], ga = log->a[--log->n], k;
    if (!fct_cdt_find_edge(c, ga, gb, &k))
      return core_error(st->ctx, CDT3_EFAIL, "classic: flipped facet edge %u-%u vanished (internal error)", ga, gb);
    cdt3_status r = fct_cdt_flip(c, k);
    if (r) return r;
    st->n_flips--;
  }
  return CDT3_OK;
}

/* q strictly inside the convex quadrilateral (cv, u, d, v), in projection. */
static int in_quad(const fct_cdt *c, const quad *q, const double *x) {
  double p[2] = {x[c->ku], x[c->kv]};
  return pred_orient2d(UV(c, q->cv), UV(c, q->u), p) > 0 && pred_orient2d(UV(c, q->u), UV(c, q->d), p) > 0 &&
         pred_orient2d(UV(c, q->d), UV(c, q->v), p) > 0 && pred_orient2d(UV(c, q->v), UV(c, q->cv), p) > 0;
}

/* The breaking point of the co-circular pair q (see the file comment). */
static int break_point(cl_state *st, const fct_cdt *c, const quad *q, double out[3]) {
  const double *a = P(st, q->gu), *b = P(st, q->gv), *e = P(st, q->gcv), *d = P(st, q->gd);
  double u[3], v[3], n[3], w[3], x[3];
  for (int k = 0; k < 3; k++) u[k] = b[k] - a[k], v[k] = e[k] - a[k];
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  for (int k = 0; k < 3; k++) w[k] = uu * v[k] - vv * u[k];
  /* circumcenter = a + (w x n) / (2 |n|^2) */
  x[0] = a[0] + (w[1] * n[2] - w[2] * n[1]) / (2 * nn);
  x[1] = a[1] + (w[2] * n[0] - w[0] * n[2]) / (2 * nn);
  x[2] = a[2] + (w[0] * n[1] - w[1] * n[0]) / (2 * nn);
  double s1 = CL_CC_PERTURB * (2 * core_rng_unit(&st->rng) - 1);
  double s2 = CL_CC_PERTURB * (2 * core_rng_unit(&st->rng) - 1);
  for (int k = 0; k < 3; k++) out[k] = x[k] + s1 * (b[k] - a[k]) + s2 * (d[k] - e[k]);
  if (in_quad(c, q, out)) return 0;
  memcpy(out, x, sizeof x);
  if (in_quad(c, q, out)) return 1;
  for (int k = 0; k < 3; k++) out[k] = a[k] + 0.5 * (b[k] - a[k]);
  return in_quad(c, q, out) ? 2 : -1;
}

/* One round on facet f: flip, choose vertex-disjoint co-circular pairs,
 * undo, insert their points. *added counts the points. */
static cdt3_status round_facet(cl_state *st, uint32_t f, cl_vec *log, cl_vec *pts, uint64_t *added) {
  cdt3_ctx *ctx = st->ctx;
  fct_cdt *c = st->fs->cdt[f];
  cdt3_status r = cl_flip_inplane(st, c, log);
  if (r) return r;
  if ((r = cl_stamp_fit(ctx, &st->vmark, st->T->npoints))) return r;
  cl_stamp_new(&st->vmark);
  pts->n = 0;
  double *xyz = NULL;
  size_t cap = 0, np = 0;
  for (uint32_t t = 0; !r && t < c->nt; t++) {
    if ((c->tf[t] & (FCT_IN | FCT_DEAD)) != FCT_IN) continue;
    for (uint32_t i = 0; !r && i < 3; i++) {
      quad q;
      uint32_t o = c->tn[3 * t + i];
      if (o == PLC_NONE || o / 3 < t || !quad_at(c, 3 * t + i, &q) || inplane_incircle(st, c, &q) != 0) continue;
      uint32_t g[4] = {q.gcv, q.gu, q.gv, q.gd};
      int busy = 0;
      for (int k = 0; k < 4; k++) busy |= cl_is(&st->vmark, g[k]);
      if (busy) continue;
      for (int k = 0; k < 4; k++) cl_set(&st->vmark, g[k]);
      if (core_grow(ctx, (void **)&xyz, &cap, np + 1, 3 * sizeof(double))) {
        r = CDT3_ELIMIT;
        break;
      }
      if (break_point(st, c, &q, xyz + 3 * np) < 0) {
        char nm[400];
        r = core_error(ctx, CDT3_EFAIL, "%s: no point of the co-circular quadrilateral %u-%u-%u-%u can be placed",
                       cl_facet_name(st, f, nm, sizeof nm), q.gcv, q.gu, q.gd, q.gv);
        break;
      }
      if ((r = cl_push(ctx, pts, q.gu))) break;
      np++;
    }
  }
  if (!r) r = cl_unflip(st, c, log);
  for (size_t k = 0; !r && k < np; k++) {
    if ((r = cl_steiner_check(st, "co-circular breaking"))) break;
    dt_insert_res res;
    dt_insert_opt io = {st->T->vtet[pts->a[k]], 0, NULL, NULL}; /* near a corner of its quadrilateral */
    if ((r = dt_insert(st->T, xyz + 3 * k, &io, &res))) break;
    if (res.duplicate_of != DT_NONE) {
      char nm[400];
      r = core_error(ctx, CDT3_EFAIL, "%s: co-circular breaking point coincides with a vertex (internal error)",
                     cl_facet_name(st, f, nm, sizeof nm));
      break;
    }
    if ((r = fct_cdt_insert(c, res.vid, xyz + 3 * k)) || (r = ct_set_prov(st->c, res.vid, CDT3_POINT_FACET, f))) break;
    st->n_fct_steiner++;
    (*added)++;
  }
  core_free(ctx, xyz);
  return r;
}

cdt3_status cl_break_cocircular(cl_state *st, uint64_t *added) {
  cl_vec log = {0}, pts = {0};
  cdt3_status r = CDT3_OK;
  *added = 0;
  for (uint32_t f = 0; !r && f < st->fs->n; f++) {
    if (!st->fs->cdt[f]) {
      if (!fct_set_pending(st->fs, f)) continue; /* a plain triangle never split: no interior edge */
      fct_cdt *c; /* split since: its CDT now, the recorded splits replayed */
      if ((r = fct_set_get(st->fs, f, &c))) break;
    }
    for (;;) {
      uint64_t before = *added;
      st->n_cocirc_rounds++;
      if ((r = round_facet(st, f, &log, &pts, added)) || *added == before) break;
    }
  }
  cl_vec_free(st->ctx, &log);
  cl_vec_free(st->ctx, &pts);
  return r;
}
