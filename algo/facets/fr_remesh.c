/* fr_remesh.c -- REMESHREGION: no tet crosses the missing region, so T
 * already covers it with faces whose vertices all lie on the facet, only
 * triangulated differently (type-2 inconsistency: e.g. a nearly planar
 * quadrilateral with the other diagonal). Those faces are collected by growing
 * a surface from the region's boundary edges inwards -- for each directed edge
 * with the region on its left, the face of T on it whose third vertex is a
 * region vertex on the left in projection -- and must tile the region: the
 * same boundary, every region vertex used, all counterclockwise. They then
 * replace the region's subfaces. No Steiner point. */
#include "fr_internal.h"

#include <string.h>

/* One attempt; lower: among faces of flat tets keep to the lower surface. */
static fr_res attempt(fr_state *st, int lower, int *ambiguous) {
  cdt3_ctx *ctx = st->ctx;
  dt_tess *T = st->T;
  uint32_t f = st->rg.facet;
  ct_hash_clear(ctx, &st->sc.h2); /* directed edges of the faces found */
  ct_hash_clear(ctx, &st->sc.h3); /* directed boundary edges */
  ct_vec *front = &st->sc.tmp2, m = {0};
  front->n = 0;
  fr_res res = FR_OK;
  for (size_t k = 0; k < st->rg.bnd.n && res == FR_OK; k += 2) {
    uint32_t a = st->rg.bnd.a[k], b = st->rg.bnd.a[k + 1];
    if (ct_hash_put(ctx, &st->sc.h3, a, b, 0, 1) || ct_push2(ctx, front, a, b)) res = FR_ERROR;
  }
  size_t limit = 4 * st->rg.reg.n + 16;
  while (res == FR_OK && front->n) {
    uint32_t v = front->a[--front->n], u = front->a[--front->n];
    if (ct_hash_get(&st->sc.h2, u, v, 0) != CT_NONE) continue;
    uint32_t t;
    int iu, iv;
    if (!dt_find_edge(T, u, v, &t, &iu, &iv)) {
      res = FR_FAIL;
      break;
    }
    uint32_t n = dt_edge_ring(T, t, iu, iv, st->sc.tmp.a, (uint32_t)st->sc.tmp.cap);
    if (n > st->sc.tmp.cap) {
      if (core_grow(ctx, (void **)&st->sc.tmp.a, &st->sc.tmp.cap, n, sizeof(uint32_t))) {
        res = FR_ERROR;
        break;
      }
      n = dt_edge_ring(T, t, iu, iv, st->sc.tmp.a, (uint32_t)st->sc.tmp.cap);
    }
    /* the apexes of the faces of T on uv: the other vertices of the ring
     * (each in two consecutive ring tets) */
    uint32_t x = CT_NONE, cand[64];
    int count = 0;
    for (uint32_t j = 0; j < n && count < 64; j++) {
      const uint32_t *tv = T->vert + 4 * (size_t)st->sc.tmp.a[j];
      for (int c = 0; c < 4 && count < 64; c++) {
        uint32_t y = tv[c];
        if (y == u || y == v || y == DT_INF || !fr_in_region_v(st, y)) continue;
        int seen = 0;
        for (int i = 0; i < count && !seen; i++) seen = cand[i] == y;
        if (seen || ct_orient2d(st->c, f, u, v, y) <= 0) continue;
        cand[count++] = y;
        x = y;
      }
    }
    if (count > 1) {
      *ambiguous = 1;
      /* T holds flat tets (four facet vertices) over the region: faces on
       * both of their sides are candidates. Keep to the upper surface: the
       * face whose tet above (counterclockwise face, apex on its positive
       * side) has an apex off the facet -- the flat tets stay below it; or,
       * in the second attempt, to the lower surface (the region's recovered
       * neighbours decide which one can close up). */
      int up = 0;
      for (int k = 0; k < count; k++) {
        uint32_t ft;
        int fi;
        if (!dt_find_face(T, u, v, cand[k], &ft, &fi)) continue;
        uint32_t w = T->vert[4 * (size_t)ft + fi], o = dt_nbr(T, ft, fi);
        uint32_t w2 = T->vert[4 * (size_t)o + dt_nbr_face(T, ft, fi)];
        const double *U = dt_point(T, u), *V = dt_point(T, v), *X = dt_point(T, cand[k]);
        /* the apex on the positive side of (u, v, x) (INF: the hull side) */
        uint32_t wf = w != DT_INF ? w : w2, wo = w != DT_INF ? w2 : w;
        int pos = pred_orient3d(U, V, X, dt_point(T, wf)) > 0;
        uint32_t above = pos ? wf : wo, below = pos ? wo : wf;
        uint32_t look = lower ? below : above;
        if (look == DT_INF || !ct_cofacet(&st->c->surf, f, look)) up++, x = cand[k];
      }
      if (up == 1) count = 1, st->n.flat_upper++;
    }
    if (count != 1) {
      res = FR_FAIL;
      break;
    }
    const uint32_t e[3][2] = {{u, v}, {v, x}, {x, u}};
    for (int k = 0; k < 3 && res == FR_OK; k++) {
      if (ct_hash_get(&st->sc.h2, e[k][0], e[k][1], 0) != CT_NONE) res = FR_FAIL; /* overlap */
      else if (ct_hash_put(ctx, &st->sc.h2, e[k][0], e[k][1], 0, 1)) res = FR_ERROR;
    }
    if (res == FR_OK && (ct_push(ctx, &m, u) || ct_push(ctx, &m, v) || ct_push(ctx, &m, x))) res = FR_ERROR;
    for (int k = 1; k < 3 && res == FR_OK; k++)
      if (ct_hash_get(&st->sc.h3, e[k][0], e[k][1], 0) == CT_NONE && ct_push2(ctx, front, e[k][1], e[k][0]))
        res = FR_ERROR;
    if (m.n / 3 > limit) res = FR_FAIL;
  }
  /* the tiling: boundary exactly the region's, every region vertex used */
  if (res == FR_OK) {
    size_t nb = 0;
    fr_vnew(st);
    for (size_t k = 0; k < m.n; k += 3)
      for (int c = 0; c < 3; c++) {
        uint32_t a = m.a[k + (size_t)c], b = m.a[k + (size_t)(c + 1) % 3];
        fr_vset(st, a);
        if (ct_hash_get(&st->sc.h2, b, a, 0) == CT_NONE) {
          nb++;
          if (ct_hash_get(&st->sc.h3, a, b, 0) == CT_NONE) res = FR_FAIL;
        }
      }
    if (nb != st->rg.bnd.n / 2) res = FR_FAIL;
    for (size_t k = 0; res == FR_OK && k < st->rg.rverts.n; k++)
      if (!fr_vis(st, st->rg.rverts.a[k])) res = FR_FAIL;
  }
  if (res == FR_OK) {
    st->n.replaced_tri += st->rg.reg.n;
    for (size_t k = 0; k < st->rg.reg.n; k++) ct_surf_kill(st->c, st->rg.reg.a[k]);
    for (size_t k = 0; res == FR_OK && k < m.n; k += 3) {
      uint32_t id;
      if (fr_surf_add(st, f, m.a[k], m.a[k + 1], m.a[k + 2], &id)) res = FR_ERROR;
      else if (!fr_surf_mark(st, id)) res = FR_FAIL;
    }
  }
  ct_vec_free(ctx, &m);
  return res;
}

fr_res fr_remesh_region(fr_state *st) {
  st->n.region_remesh++;
  int amb = 0;
  fr_res res = attempt(st, 0, &amb);
  if (res == FR_FAIL && amb) res = attempt(st, 1, &amb);
  if (res == FR_OK) st->n.region_remesh_ok++;
  return res;
}
