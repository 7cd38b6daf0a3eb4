/* fr_insert.c -- Steiner points of phase 3: bounds, insertion into T by
 * Bowyer-Watson blocked at constraint faces (so recovered subfaces survive
 * and the result stays constrained Delaunay), point kinds, edge look-up. */
#include "fr_internal.h"

#include <stdio.h>
#include <string.h>

cdt3_status fr_steiner_check(fr_state *st, uint32_t f) {
  uint64_t made = st->n_steiner_facet + st->n_steiner_segment;
  char nm[400];
  if (st->max_steiner && st->steiner_before + made >= st->max_steiner)
    return core_error(st->ctx, CDT3_ELIMIT,
                      "%s: facet recovery needs more than %llu Steiner points (--max-steiner)",
                      ct_facet_name(st->c, f, nm, sizeof nm), (unsigned long long)st->max_steiner);
  if (made >= st->bound)
    return core_error(st->ctx, CDT3_ELIMIT,
                      "%s: facet recovery stopped after %llu Steiner points (internal bound: "
                      "the refinement does not converge)",
                      ct_facet_name(st->c, f, nm, sizeof nm), (unsigned long long)made);
  return CDT3_OK;
}

/* Before inserting p: the constraint faces on the boundary of p's conflict
 * region (the tets whose circumsphere holds p, reached from p's tet without
 * crossing a constraint) that p does not see strictly from inside. dt_insert
 * would have to shrink its cavity at them, leaving non-Delaunay faces; a
 * subface there is wrapped around by the conflict region (a thin wedge, a
 * facet bent around p), so it is unmarked and requeued instead -- the cavity
 * then crosses it, and it is recovered again afterwards. Repeats until no
 * such face is left (bounded). */
static cdt3_status unblock(fr_state *st, const double *p, uint32_t hint) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  cdt3_status r = CDT3_OK;
  ct_vec c = {0};
  for (int round = 0; !r && round < 8; round++) {
    uint32_t t;
    int i1, i2, found = 0;
    dt_locate(T, p, hint, &t, &i1, &i2);
    if (dt_is_ghost(T, t)) break;
    c.n = 0;
    fr_tnew(st);
    fr_tset(st, t);
    r = ct_push(ctx, &c, t);
    for (size_t k = 0; !r && k < c.n; k++) {
      uint32_t u = c.a[k];
      const uint32_t *v = T->vert + 4 * (size_t)u;
      for (int i = 0; !r && i < 4; i++) {
        uint32_t n = dt_nbr(T, u, i);
        if (dt_constraint(T, u, i)) {
          const uint8_t *fv = dt_face_vert[i];
          if (v[fv[0]] == DT_INF || v[fv[1]] == DT_INF || v[fv[2]] == DT_INF) continue;
          if (pred_orient3d(dt_point(T, v[fv[0]]), dt_point(T, v[fv[1]]), dt_point(T, v[fv[2]]), p) > 0) continue;
          uint32_t s = ct_surf_find(&st->c->surf, v[fv[0]], v[fv[1]], v[fv[2]]);
          if (s == CT_NONE) continue;
          r = fr_surf_unrecover(st, s);
          st->n_unblocked++;
          found = 1;
          continue;
        }
        if (fr_tis(st, n)) continue;
        const uint32_t *w = T->vert + 4 * (size_t)n;
        int in = w[3] == DT_INF ? pred_orient3d(dt_point(T, w[0]), dt_point(T, w[1]), dt_point(T, w[2]), p) > 0
                                : pred_insphere(dt_point(T, w[0]), dt_point(T, w[1]), dt_point(T, w[2]),
                                                dt_point(T, w[3]), p) > 0;
        if (!in) continue;
        fr_tset(st, n);
        r = ct_push(ctx, &c, n);
      }
    }
    if (!found) break;
  }
  ct_vec_free(ctx, &c);
  return r;
}

cdt3_status fr_insert_point(fr_state *st, const double p[3], uint32_t hint, uint8_t kind, uint32_t carrier,
                            uint32_t *q) {
  dt_tess *T = st->T;
  cdt3_status r = unblock(st, p, hint);
  if (r) return r;
  dt_insert_opt o = {hint, 1, NULL, NULL};
  dt_insert_res res;
  r = dt_insert(T, p, &o, &res);
  if (r) return r;
  if (res.vid == DT_NONE)
    return core_error(st->ctx, CDT3_EFAIL,
                      "facet recovery: a Steiner point (%.17g %.17g %.17g) coincides with point %u",
                      p[0], p[1], p[2], res.duplicate_of + (uint32_t)st->pp->plc->firstnumber);
  uint32_t v = res.vid;
  core_log(st->ctx, 2, "facets: Steiner point %u (kind %d) at %.17g %.17g %.17g: cavity %u tets%s", v, kind, p[0],
           p[1], p[2], res.removed, res.shrunk ? ", shrunk" : "");
  *q = v;
  r = ct_set_prov(st->c, v, kind, carrier);
  if (!r) r = fr_fit(st);
  /* constraint faces on the cavity's boundary (a facet bent around q, two
   * subfaces at a reflex edge) can leave new faces that are not locally
   * Delaunay, shrunk or not: repair them */
  st->n_shrunk += res.shrunk != 0;
  if (!r) r = fr_lawson(st, v);
  return r;
}

