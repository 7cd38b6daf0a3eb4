/* fr_region.c -- the missing region of a subface: the subfaces of its facet
 * connected to it across edges missing from T. Its boundary edges all exist in
 * T; its vertices all belong to the facet. */
#include "fr_internal.h"

#include <string.h>

static void new_epochs(fr_state *st) {
  if (++st->rg.vepoch == 0) {
    memset(st->sc.rvstamp, 0, st->sc.cap_vstamp * sizeof(uint32_t));
    st->rg.vepoch = 1;
  }
  if (++st->rg.sepoch == 0) {
    memset(st->sc.sstamp, 0, st->sc.cap_sstamp * sizeof(uint32_t));
    st->rg.sepoch = 1;
  }
}

fr_res fr_form_region(fr_state *st, uint32_t s0) {
  ct_surf *S = &st->c->surf;
  cdt3_ctx *ctx = st->ctx;
  if (fr_fit(st)) return FR_ERROR;
  new_epochs(st);
  st->rg.reg.n = st->rg.bnd.n = st->rg.inner.n = st->rg.rverts.n = 0;
  uint32_t f = S->fct[s0];
  st->rg.facet = f;
  st->sc.sstamp[s0] = st->rg.sepoch;
  if (ct_push(ctx, &st->rg.reg, s0)) return FR_ERROR;
  for (size_t k = 0; k < st->rg.reg.n; k++) {
    uint32_t s = st->rg.reg.a[k];
    for (int i = 0; i < 3; i++) {
      uint32_t a = S->v[3 * (size_t)s + (i + 1) % 3], b = S->v[3 * (size_t)s + (i + 2) % 3];
      if (ct_has_edge(st->c, a, b)) {
        uint32_t t = st->rg.absorb && ct_seg_find(&st->c->segs, a, b) == CT_NONE ? ct_surf_dedge(S, f, b, a) : CT_NONE;
        if (t == CT_NONE || (S->fl[t] & CT_S_DONE)) {
          if (ct_push2(ctx, &st->rg.bnd, a, b)) return FR_ERROR;
          continue;
        }
        /* st->rg.absorb: the missing subface across joins; ab is an inner edge
         * that happens to exist */
        if (a < b && ct_push2(ctx, &st->rg.inner, a, b)) return FR_ERROR;
        if (st->sc.sstamp[t] != st->rg.sepoch) {
          st->sc.sstamp[t] = st->rg.sepoch;
          if (ct_push(ctx, &st->rg.reg, t)) return FR_ERROR;
        }
        continue;
      }
      uint32_t g = ct_seg_find(&st->c->segs, a, b);
      if (g != CT_NONE) {
        if (ct_push(ctx, &st->missing, g)) return FR_ERROR;
        return FR_LOST_SEGMENT;
      }
      uint32_t t = ct_surf_dedge(S, f, b, a);
      if (t == CT_NONE || (S->fl[t] & CT_S_DONE)) {
        /* cannot happen in a consistent state: a missing edge that is no
         * subsegment has a subface on either side, neither recovered */
        if (ct_push2(ctx, &st->rg.bnd, a, b)) return FR_ERROR;
        continue;
      }
      if (a < b && ct_push2(ctx, &st->rg.inner, a, b)) return FR_ERROR;
      if (st->sc.sstamp[t] != st->rg.sepoch) {
        st->sc.sstamp[t] = st->rg.sepoch;
        if (ct_push(ctx, &st->rg.reg, t)) return FR_ERROR;
      }
    }
  }
  double *bx = st->rg.box;
  for (size_t k = 0; k < st->rg.reg.n; k++)
    for (int i = 0; i < 3; i++) {
      uint32_t v = S->v[3 * (size_t)st->rg.reg.a[k] + i];
      const double *p = dt_point(st->T, v);
      if (k == 0 && i == 0)
        for (int d = 0; d < 3; d++) bx[d] = bx[3 + d] = p[d];
      for (int d = 0; d < 3; d++) {
        if (p[d] < bx[d]) bx[d] = p[d];
        if (p[d] > bx[3 + d]) bx[3 + d] = p[d];
      }
      if (st->sc.rvstamp[v] == st->rg.vepoch) continue;
      st->sc.rvstamp[v] = st->rg.vepoch;
      if (ct_push(ctx, &st->rg.rverts, v)) return FR_ERROR;
    }
  return FR_OK;
}

int fr_region_side(fr_state *st, uint32_t v) {
  if (v == DT_INF || fr_in_region_v(st, v)) return 0;
  const double *p = dt_point(st->T, v);
  int pos = 0, neg = 0;
  for (size_t k = 0; k < st->rg.reg.n && !(pos && neg); k++) {
    const uint32_t *t = st->c->surf.v + 3 * (size_t)st->rg.reg.a[k];
    int o = pred_orient3d(dt_point(st->T, t[0]), dt_point(st->T, t[1]), dt_point(st->T, t[2]), p);
    if (o > 0) pos = 1;
    if (o < 0) neg = 1;
  }
  return pos && neg ? 2 : pos ? 1 : neg ? -1 : 0;
}
