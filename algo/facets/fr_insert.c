/* fr_insert.c -- Steiner points of phase 3: bounds, and insertion into T by
 * a constrained Bowyer-Watson cavity (recovered subfaces bound it unless it
 * wraps around them; the result stays constrained Delaunay). */
#include "fr_internal.h"

#include <stdlib.h>
#include <string.h>

cdt3_status fr_steiner_check(fr_state *st, uint32_t f) {
  uint64_t made = st->n.steiner_facet + st->n.steiner_segment;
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

/* p (the next point id, rank = id) conflicts with tet t as dt_insert decides
 * it: inside its circumsphere under T's symbolic perturbation, or beyond a
 * ghost's hull face. */
static int conflicts(const dt_tess *T, uint32_t t, const double *p) {
  const uint32_t *w = T->vert + 4 * (size_t)t;
  uint32_t pid = T->npoints;
  if (w[3] == DT_INF)
    return pred_ghost_conflict_sos(NULL, dt_point(T, w[0]), dt_point(T, w[1]), dt_point(T, w[2]), p,
                                   dt_rank(T, w[0]), dt_rank(T, w[1]), dt_rank(T, w[2]), pid) > 0;
  return pred_insphere_sos(dt_point(T, w[0]), dt_point(T, w[1]), dt_point(T, w[2]), dt_point(T, w[3]), p,
                           dt_rank(T, w[0]), dt_rank(T, w[1]), dt_rank(T, w[2]), dt_rank(T, w[3]), pid) > 0;
}

/* The constrained Bowyer-Watson cavity of p: the tets in conflict with p
 * reached from the tet containing p across faces that are no constraint.
 * T is constrained Delaunay, so every such face on the cavity's boundary is
 * seen by p from inside (a locally Delaunay face separates a conflicting tet
 * from a non-conflicting one only with p on the conflicting side); only a
 * constraint face can be seen from behind: the cavity wraps around its edge.
 * Such a recovered subface cannot stay (the cone from p over it would turn
 * over): it is swallowed -- unmarked, requeued -- and the cavity grows
 * across it. Afterwards dt_insert finds the same cavity, star-shaped from p,
 * and its cone keeps every non-constraint face locally Delaunay. */
static cdt3_status swallow(fr_state *st, const double *p, uint32_t hint) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  if (fr_fit(st)) return CDT3_ENOMEM;
  uint32_t t;
  int i1, i2;
  dt_locate(T, p, hint, &t, &i1, &i2);
  ct_vec *c = &st->sc.tmp2;
  c->n = 0;
  fr_tnew(st);
  fr_tset(st, t);
  cdt3_status r = ct_push(ctx, c, t);
  for (size_t k = 0; !r && k < c->n; k++) {
    uint32_t u = c->a[k];
    const uint32_t *v = T->vert + 4 * (size_t)u;
    for (int i = 0; !r && i < 4; i++) {
      uint32_t n = dt_nbr(T, u, i);
      if (fr_tis(st, n)) continue;
      if (dt_constraint(T, u, i)) {
        const uint8_t *fv = dt_face_vert[i];
        if (v[fv[0]] == DT_INF || v[fv[1]] == DT_INF || v[fv[2]] == DT_INF) continue;
        if (pred_orient3d(dt_point(T, v[fv[0]]), dt_point(T, v[fv[1]]), dt_point(T, v[fv[2]]), p) > 0) continue;
        uint32_t s = ct_surf_find(&st->c->surf, v[fv[0]], v[fv[1]], v[fv[2]]);
        if (s == CT_NONE) continue; /* cannot happen: every constraint face is a subface */
        r = fr_surf_unrecover(st, s);
        st->n.swallowed++;
        if (r) break;
      }
      if (!conflicts(T, n, p)) continue;
      fr_tset(st, n);
      r = ct_push(ctx, c, n);
    }
  }
  /* a recovered subface with the cavity on both sides (reached around it)
   * is inside the cavity: it goes too */
  for (size_t k = 0; !r && k < c->n; k++) {
    uint32_t u = c->a[k];
    const uint32_t *v = T->vert + 4 * (size_t)u;
    for (int i = 0; !r && i < 4; i++) {
      if (!dt_constraint(T, u, i) || !fr_tis(st, dt_nbr(T, u, i))) continue;
      const uint8_t *fv = dt_face_vert[i];
      uint32_t s = ct_surf_find(&st->c->surf, v[fv[0]], v[fv[1]], v[fv[2]]);
      if (s == CT_NONE) continue;
      r = fr_surf_unrecover(st, s);
      st->n.swallowed++;
    }
  }
  return r;
}

/* One attempt at filling cavity C (tets, ghosts included, marked in the
 * current tet epoch) with p as the point of id T->npoints: the Delaunay
 * tetrahedralization D of C's finite vertices and p (local ids in T's rank
 * order, so that D breaks ties as T does; its ghosts close its hull as T's
 * do), restricted to C. Each face of dC must be a face of D, and each finite
 * one that is no constraint must be locally Delaunay with its finite tet
 * outside C (perturbed as T); the outer tets that fail join *grow. On success newv
 * holds D's tets inside C (global ids, p as T->npoints) and *dup = CT_NONE;
 * *dup is the vertex p coincides with, if any. FR_OK, FR_FAIL (grow or a
 * shape D cannot fill), FR_ERROR. */
static fr_res fill_once(fr_state *st, const ct_vec *C, const double *p, ct_vec *grow, ct_vec *newv, uint32_t *dup) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  uint32_t pid = T->npoints;
  fr_res res = FR_OK;
  *dup = CT_NONE;
  newv->n = 0;
  /* the boundary faces (as seen from inside: the inner tet's face order) */
  ct_vec bf = {0}, vs = {0}, tets = {0};
  fr_vnew(st);
  for (size_t k = 0; res == FR_OK && k < C->n; k++) {
    uint32_t t = C->a[k];
    const uint32_t *v = T->vert + 4 * (size_t)t;
    for (int c = 0; c < 4 && res == FR_OK; c++)
      if (v[c] != DT_INF && !fr_vis(st, v[c])) {
        fr_vset(st, v[c]);
        if (ct_push(ctx, &vs, v[c])) res = FR_ERROR;
      }
    for (int i = 0; i < 4 && res == FR_OK; i++) {
      if (fr_tis(st, dt_nbr(T, t, i))) continue;
      if (ct_push2(ctx, &bf, t, (uint32_t)i)) res = FR_ERROR;
    }
  }
  size_t n = vs.n + 1;
  uint64_t *rk = res == FR_OK ? core_malloc(ctx, n * sizeof(uint64_t)) : NULL;
  double *xyz = res == FR_OK ? core_malloc(ctx, 3 * n * sizeof(double)) : NULL;
  if (res == FR_OK && (!rk || !xyz)) res = FR_ERROR;
  uint32_t *glob = NULL;
  ct_hash loc = {0};
  if (res == FR_OK) {
    for (size_t k = 0; k < vs.n; k++) rk[k] = (uint64_t)dt_rank(T, vs.a[k]) << 32 | vs.a[k];
    qsort(rk, vs.n, sizeof(uint64_t), fr_cmp_u64);
    rk[vs.n] = (uint64_t)pid << 32 | pid; /* p: the highest rank */
    glob = core_malloc(ctx, n * sizeof(uint32_t));
    if (!glob) res = FR_ERROR;
    for (size_t k = 0; res == FR_OK && k < n; k++) {
      glob[k] = (uint32_t)rk[k];
      memcpy(xyz + 3 * k, glob[k] == pid ? p : dt_point(T, glob[k]), 3 * sizeof(double));
      if (ct_hash_put(ctx, &loc, glob[k], 0, 0, (uint32_t)k)) res = FR_ERROR;
    }
  }
  core_free(ctx, rk);
  dt_tess D;
  memset(&D, 0, sizeof D);
  int have_d = 0;
  if (res == FR_OK) {
    char saved[CORE_ERRLEN];
    memcpy(saved, ctx->err, sizeof saved);
    cdt3_status s = dt_init(&D, ctx, xyz, (uint32_t)n, st->seed);
    have_d = !s;
    if (!s) s = dt_build(&D, NULL);
    if (!s) s = dt_vmap_build(&D);
    memcpy(ctx->err, saved, sizeof saved);
    if (s) res = s == CDT3_ENOMEM || ctx->oom ? FR_ERROR : FR_FAIL;
    else if (D.ndups) {
      for (uint32_t k = 0; k < D.ndups; k++)
        if (glob[D.dups[2 * k]] == pid) *dup = glob[D.dups[2 * k + 1]];
        else if (glob[D.dups[2 * k + 1]] == pid) *dup = glob[D.dups[2 * k]];
      res = FR_FAIL;
    }
  }
  core_free(ctx, xyz);
  /* every face of dC in D, its inner side in C, locally Delaunay outside */
  uint8_t *mark = NULL;
  ct_hash bh = {0};
  if (res == FR_OK && !(mark = core_calloc(ctx, (size_t)D.ntets + 1, 1))) res = FR_ERROR;
  size_t before = grow->n;
  for (size_t k = 0; res == FR_OK && k < bf.n; k += 2) {
    uint32_t t = bf.a[k], u = dt_nbr(T, t, (int)bf.a[k + 1]);
    int i = (int)bf.a[k + 1], j = dt_nbr_face(T, t, i);
    uint32_t g[3], l[3], key[3], dt_t;
    int df, c0 = 0;
    for (int c = 0; c < 3; c++) {
      g[c] = T->vert[4 * (size_t)t + dt_face_vert[i][c]];
      l[c] = g[c] == DT_INF ? DT_INF : ct_hash_get(&loc, g[c], 0, 0);
    }
    /* a face through INF: INF as the second vertex (dt_find_face takes a
     * third vertex DT_NONE == DT_INF for none) */
    for (int c = 0; c < 3; c++)
      if (l[c] == DT_INF) c0 = (c + 2) % 3;
    if (!dt_find_face(&D, l[c0], l[(c0 + 1) % 3], l[(c0 + 2) % 3], &dt_t, &df)) {
      if (ct_push(ctx, grow, u)) res = FR_ERROR;
      continue;
    }
    /* the side of the face in D where the inner tet's apex (of T) lies */
    uint32_t fv[3];
    for (int c = 0; c < 3; c++) fv[c] = D.vert[4 * (size_t)dt_t + dt_face_vert[df][c]];
    int same = 0;
    for (int r = 0; r < 3; r++)
      if (fv[r] == l[0] && fv[(r + 1) % 3] == l[1] && fv[(r + 2) % 3] == l[2]) same = 1;
    uint32_t in = same ? dt_t : dt_nbr(&D, dt_t, df);
    int ia = same ? df : dt_nbr_face(&D, dt_t, df);
    fr_sort3(l, key);
    if (ct_hash_put(ctx, &bh, key[0], key[1], key[2], 1)) res = FR_ERROR;
    if (!mark[in]) mark[in] = 1, res = ct_push(ctx, &tets, in) ? FR_ERROR : res;
    if (dt_is_ghost(T, u) || dt_is_ghost(T, t) || dt_is_ghost(&D, in) || dt_constraint(T, t, i)) continue;
    uint32_t apex = glob[D.vert[4 * (size_t)in + ia]], o = T->vert[4 * (size_t)u + j];
    const double *A = apex == pid ? p : dt_point(T, apex);
    if (pred_insphere_sos(dt_point(T, g[0]), dt_point(T, g[1]), dt_point(T, g[2]), A, dt_point(T, o),
                          dt_rank(T, g[0]), dt_rank(T, g[1]), dt_rank(T, g[2]), apex == pid ? pid : dt_rank(T, apex),
                          dt_rank(T, o)) > 0 &&
        ct_push(ctx, grow, u))
      res = FR_ERROR;
  }
  if (res == FR_OK && grow->n > before) res = FR_FAIL;
  /* D's tets inside C: flood from the inner sides without crossing dC. D's
   * ghosts are entered from the finite side only: a ghost in C stands on a
   * hull face of D that is no face of dC (or is an inner side of one), and
   * D's ghost faces elsewhere bound hull parts of D that T does not have. */
  for (size_t k = 0; res == FR_OK && k < tets.n; k++) {
    uint32_t t = tets.a[k];
    for (int i = 0; i < 4 && res == FR_OK; i++) {
      uint32_t u = dt_nbr(&D, t, i), l[3], key[3];
      if (mark[u]) continue;
      for (int c = 0; c < 3; c++) l[c] = D.vert[4 * (size_t)t + dt_face_vert[i][c]];
      fr_sort3(l, key);
      if (ct_hash_get(&bh, key[0], key[1], key[2]) != CT_NONE) continue;
      mark[u] = 1;
      if (ct_push(ctx, &tets, u)) res = FR_ERROR;
    }
  }
  /* the tets found fill C exactly: their faces on dC are dC's faces */
  size_t nb = 0;
  for (size_t k = 0; res == FR_OK && k < tets.n; k++)
    for (int i = 0; i < 4; i++) {
      uint32_t l[3], key[3];
      if (mark[dt_nbr(&D, tets.a[k], i)]) continue;
      for (int c = 0; c < 3; c++) l[c] = D.vert[4 * (size_t)tets.a[k] + dt_face_vert[i][c]];
      fr_sort3(l, key);
      nb += ct_hash_get(&bh, key[0], key[1], key[2]) != CT_NONE;
    }
  if (res == FR_OK && nb != bf.n / 2) res = FR_FAIL;
  int pused = 0;
  for (size_t k = 0; res == FR_OK && k < tets.n; k++)
    for (int c = 0; c < 4 && res == FR_OK; c++) {
      uint32_t lv = D.vert[4 * (size_t)tets.a[k] + c], gv = lv == DT_INF ? DT_INF : glob[lv];
      pused |= gv == pid;
      if (ct_push(ctx, newv, gv)) res = FR_ERROR;
    }
  if (res == FR_OK && !pused) res = FR_FAIL;
  core_free(ctx, mark);
  ct_hash_free(ctx, &bh);
  ct_hash_free(ctx, &loc);
  core_free(ctx, glob);
  if (have_d) dt_free(&D);
  ct_vec_free(ctx, &bf);
  ct_vec_free(ctx, &vs);
  ct_vec_free(ctx, &tets);
  return res;
}

/* Inserts p into the cavity C (st->sc.tmp2, from swallow) filled Delaunay
 * (fill_once), C grown by the outer tets fill_once asks for until it
 * succeeds. *q the new vertex. CDT3_EFAIL when p coincides with a vertex or
 * when C reaches the hull. */
static cdt3_status insert_filled(fr_state *st, const double *p, uint32_t *q) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  ct_vec C = {0}, grow = {0}, newv = {0};
  cdt3_status r = CDT3_OK;
  for (size_t k = 0; !r && k < st->sc.tmp2.n; k++) r = ct_push(ctx, &C, st->sc.tmp2.a[k]);
  /* the subfaces the point's facet cavities unmarked are replaced by the
   * fans from p: their faces go with C, so that none stays a face that is
   * neither a subface nor locally Delaunay */
  for (size_t k = 0; !r && k < st->unmarked.n; k++) {
    uint32_t s = st->unmarked.a[k], t;
    int i;
    if (!ct_surf_face(st->c, s, &t, &i)) continue;
    uint32_t side[2] = {t, dt_nbr(T, t, i)};
    for (int d = 0; !r && d < 2; d++)
      if (!fr_tis(st, side[d])) fr_tset(st, side[d]), r = ct_push(ctx, &C, side[d]);
  }
  st->unmarked.n = 0;
  uint32_t dup = CT_NONE;
  fr_res res = FR_FAIL;
  while (!r) {
    fr_tnew(st);
    for (size_t k = 0; k < C.n; k++) fr_tset(st, C.a[k]);
    grow.n = 0;
    res = fill_once(st, &C, p, &grow, &newv, &dup);
    if (res == FR_ERROR) r = CDT3_ENOMEM;
    if (res != FR_FAIL || !grow.n) break;
    st->n.fill_grown++;
    for (size_t k = 0; !r && k < grow.n; k++)
      if (!fr_tis(st, grow.a[k])) fr_tset(st, grow.a[k]), r = ct_push(ctx, &C, grow.a[k]);
  }
  /* recovered subfaces the growth took inside C are swallowed too */
  for (size_t k = 0; !r && res == FR_OK && k < C.n; k++) {
    uint32_t u = C.a[k];
    const uint32_t *tv = T->vert + 4 * (size_t)u;
    for (int i = 0; !r && i < 4; i++) {
      if (!dt_constraint(T, u, i) || !fr_tis(st, dt_nbr(T, u, i))) continue;
      uint32_t s = ct_surf_find(&st->c->surf, tv[dt_face_vert[i][0]], tv[dt_face_vert[i][1]], tv[dt_face_vert[i][2]]);
      if (s == CT_NONE) continue;
      r = fr_surf_unrecover(st, s);
      st->n.swallowed++;
    }
  }
  if (!r && res == FR_OK) {
    uint32_t v;
    r = dt_append_point(T, p, &v);
    if (!r) {
      char saved[CORE_ERRLEN];
      memcpy(saved, ctx->err, sizeof saved);
      r = dt_replace(T, C.a, (uint32_t)C.n, newv.a, (uint32_t)(newv.n / 4), NULL, NULL);
      if (r && r != CDT3_ENOMEM && !ctx->oom) {
        memcpy(ctx->err, saved, sizeof saved);
        r = core_error(ctx, CDT3_EFAIL, "facet recovery: the Delaunay fill of a Steiner point's cavity was refused "
                                        "(internal error)");
      }
      *q = v;
    }
    /* subsegments between two vertices of C that are no edge now (the fill
     * need not keep them): recovered again by the caller (st->missing) */
    if (!r) r = fr_fit(st);
    fr_vnew(st);
    for (size_t k = 0; !r && k < newv.n; k++)
      if (newv.a[k] != DT_INF) fr_vset(st, newv.a[k]);
    for (size_t k = 0; !r && k < newv.n; k++) {
      uint32_t x = newv.a[k];
      if (x == DT_INF) continue;
      for (uint32_t e = ct_seg_first(&st->c->segs, x); !r && e != CT_NONE; e = ct_seg_next(&st->c->segs, e)) {
        uint32_t j = e / 2, y = ct_seg_other(&st->c->segs, e);
        if (y < x || !fr_vis(st, y)) continue;
        if (!ct_has_edge(st->c, x, y)) r = ct_push(ctx, &st->missing, j);
      }
    }
  } else if (!r) {
    r = dup != CT_NONE
            ? core_error(ctx, CDT3_EFAIL, "facet recovery: a Steiner point (%.17g %.17g %.17g) coincides with point %u",
                         p[0], p[1], p[2], dup + (uint32_t)st->pp->plc->firstnumber)
            : core_error(ctx, CDT3_EFAIL,
                         "facet recovery: the cavity of Steiner point (%.17g %.17g %.17g) cannot be filled Delaunay",
                         p[0], p[1], p[2]);
  }
  if (!r) core_log(ctx, 2, "facets: Steiner point %u at %.17g %.17g %.17g: cavity %zu tets filled Delaunay", *q, p[0],
                   p[1], p[2], C.n);
  ct_vec_free(ctx, &C);
  ct_vec_free(ctx, &grow);
  ct_vec_free(ctx, &newv);
  return r;
}

cdt3_status fr_insert_point(fr_state *st, const double p[3], uint32_t hint, uint8_t kind, uint32_t carrier,
                            uint32_t *q) {
  cdt3_status r = swallow(st, p, hint);
  if (r) return r;
  uint32_t v = CT_NONE;
  r = insert_filled(st, p, &v);
  if (r) return r;
  *q = v;
  r = ct_set_prov(st->c, v, kind, carrier);
  if (!r) r = fr_fit(st);
  return r;
}

