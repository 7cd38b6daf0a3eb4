/* fr_cavity.c -- REMESHCAVITY: retetrahedralizes the crossing tets C of a
 * missing region Omega so that Omega's area becomes faces of T.
 *
 * 1. The boundary dC of C is a closed surface on which Omega's boundary loop L
 *    lies; flooding dC's triangles across edges not on L gives two components,
 *    the top and the bottom half (top: where the crossing edges' upper ends
 *    are). Every vertex off the facet must be in one half only.
 * 2. Each half H is tetrahedralized by the Delaunay tetrahedralization D of its
 *    vertices (its boundary faces' vertices, Omega's vertices, C's interior
 *    vertices on its side), built with symbolic indices in the order of the
 *    global ids so that ties break as in T. Every boundary face of H must be a
 *    face of D; if one is missing, the tet of T behind it joins C (the cavity
 *    grows) and everything starts again. Where a vertex belongs is decided
 *    by the flood of dC, never by its side of Omega's plane: a vertex in
 *    both halves (off the facet) is FR_WRONG_SIDE.
 * 3. H's tets are those of D reached from its boundary faces' inner sides
 *    without crossing a boundary face or a face on the facet (three co-facet
 *    vertices). Their faces on the facet, M_H, must be a triangulation of
 *    Omega: counterclockwise in projection, bounded by L, using Omega's
 *    vertices. The halves must agree (M_top == M_bot), else FR_DISAGREE.
 * 4. Every face of dC that is no constraint must be locally Delaunay between
 *    its new tet and the tet of T outside it; where one is not, that outer
 *    tet joins C and everything starts again.
 * 5. dt_replace swaps C for both halves' tets with M's faces as constraints,
 *    and M replaces Omega's subfaces when T chose another triangulation.
 * Why the result is constrained Delaunay: the tets of each half are Delaunay
 * among the half's vertices (faces on the facet are constraints), and step 4
 * makes every face of dC locally Delaunay, so every non-constraint face of T
 * is locally Delaunay again. */
#include "fr_internal.h"

#include <stdlib.h>
#include <string.h>

#define MAX_ROUNDS 1024
#define MAX_CAVITY 20000

typedef struct bface {
  uint32_t v[3];  /* as seen from inside C (inner apex on the positive side) */
  uint32_t outer; /* 4u + j */
  uint32_t apex;  /* the apex of the new tet on it (its half's tetrahedralization) */
  int comp;       /* 0 or 1 after the flood, -1 before */
} bface;

typedef struct work {
  bface *bf;
  size_t nbf, cap_bf;
  ct_vec grow;      /* 2 per tet to add: the outer tet, the half (0 top) that needs it */
  ct_vec newv;      /* 4 per new tet (global ids) */
  ct_vec mface[2];  /* 3 per face on the facet, counterclockwise, per half */
  ct_vec vh;        /* vertices of one half */
  ct_vec interior;  /* interior vertices of C, with their side (2 per) */
  ct_vec giveup;    /* subfaces of other facets inside C: unrecovered once C is replaced */
  int top;          /* the component that is the top half */
} work;

/* Records why the attempt stopped (debug log), returns r. */
static fr_res why(fr_state *st, fr_res r, const char *what) {
  st->cv.why = what;
  return r;
}

static void work_free(cdt3_ctx *ctx, work *w) {
  core_free(ctx, w->bf);
  ct_vec_free(ctx, &w->grow);
  ct_vec_free(ctx, &w->newv);
  ct_vec_free(ctx, &w->mface[0]);
  ct_vec_free(ctx, &w->mface[1]);
  ct_vec_free(ctx, &w->vh);
  ct_vec_free(ctx, &w->interior);
  ct_vec_free(ctx, &w->giveup);
}

static int flat3(const fr_state *st, const uint32_t v[3]) {
  return ct_cofacet(&st->c->surf, st->rg.facet, v[0]) && ct_cofacet(&st->c->surf, st->rg.facet, v[1]) &&
         ct_cofacet(&st->c->surf, st->rg.facet, v[2]);
}

/* ---- step 1: the boundary of C and its two halves */

/* dC uses the edge xy twice: C meets itself along it (arcs of its ring
 * outside C). The rest of the ring joins C (grow, half 2 = either). */
static fr_res manifold(fr_state *st, work *w, uint32_t x, uint32_t y) {
  uint32_t n;
  int g = fr_ring(st, x, y, &n);
  if (g < 0) return FR_ERROR;
  if (!g) return why(st, FR_FAIL, "cavity boundary not a manifold");
  for (uint32_t k = 0; k < n; k++)
    if (!fr_tis(st, st->sc.tmp.a[k]) && ct_push2(st->ctx, &w->grow, st->sc.tmp.a[k], 2)) return FR_ERROR;
  st->n.manifold++;
  return why(st, FR_FAIL, "cavity boundary not a manifold");
}

/* Subface s has an edge on the region's boundary loop: giving it up would let
 * the cavity wrap around that edge (then no longer on its boundary). */
static int on_region_boundary(const fr_state *st, uint32_t s) {
  const uint32_t *v = st->c->surf.v + 3 * (size_t)s;
  for (size_t k = 0; k < st->rg.bnd.n; k += 2) {
    uint32_t a = st->rg.bnd.a[k], b = st->rg.bnd.a[k + 1];
    for (int i = 0; i < 3; i++) {
      uint32_t x = v[i], y = v[(i + 1) % 3];
      if ((x == a && y == b) || (x == b && y == a)) return 1;
    }
  }
  return 0;
}

static fr_res boundary(fr_state *st, work *w) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  fr_tnew(st);
  for (size_t k = 0; k < st->cv.cav.n; k++) fr_tset(st, st->cv.cav.a[k]);
  w->nbf = 0;
  for (size_t k = 0; k < st->cv.cav.n; k++) {
    uint32_t t = st->cv.cav.a[k];
    for (int i = 0; i < 4; i++) {
      uint32_t u = dt_nbr(T, t, i);
      if (fr_tis(st, u)) {
        if (dt_constraint(T, t, i)) {
          /* A subface of another facet that the growth took inside (a half's
           * Delaunay tetrahedralization lacked it, or a face of dC was not
           * locally Delaunay). A Steiner point in the region would not
           * remove it; instead the subface is given up once C is replaced
           * and queued again, to be recovered after this region. Not one
           * with an edge on the region's boundary: C would wrap around that
           * edge. */
          const uint32_t *tv = T->vert + 4 * (size_t)t;
          uint32_t s = ct_surf_find(&st->c->surf, tv[dt_face_vert[i][0]], tv[dt_face_vert[i][1]], tv[dt_face_vert[i][2]]);
          if (s == CT_NONE || st->c->surf.fct[s] == st->rg.facet || on_region_boundary(st, s))
            return why(st, FR_FAIL, "a subface inside the cavity");
          if (ct_push(st->ctx, &w->giveup, s)) return FR_ERROR;
        }
        continue;
      }
      if (w->nbf == w->cap_bf && core_grow(ctx, (void **)&w->bf, &w->cap_bf, w->nbf + 1, sizeof(bface)))
        return FR_ERROR;
      bface *b = &w->bf[w->nbf++];
      for (int c = 0; c < 3; c++) b->v[c] = T->vert[4 * (size_t)t + dt_face_vert[i][c]];
      b->outer = T->adj[4 * (size_t)t + i];
      b->comp = -1;
    }
  }
  /* directed edges of dC (h2) and the undirected loop L (h3) */
  ct_hash_clear(ctx, &st->sc.h2);
  ct_hash_clear(ctx, &st->sc.h3);
  for (size_t k = 0; k < w->nbf; k++)
    for (int c = 0; c < 3; c++) {
      uint32_t x = w->bf[k].v[c], y = w->bf[k].v[(c + 1) % 3];
      if (ct_hash_get(&st->sc.h2, x, y, 0) != CT_NONE) return manifold(st, w, x, y);
      if (ct_hash_put(ctx, &st->sc.h2, x, y, 0, (uint32_t)k)) return FR_ERROR;
    }
  for (size_t k = 0; k < st->rg.bnd.n; k += 2) {
    uint32_t a = st->rg.bnd.a[k], b = st->rg.bnd.a[k + 1];
    if (ct_hash_get(&st->sc.h2, a, b, 0) == CT_NONE && ct_hash_get(&st->sc.h2, b, a, 0) == CT_NONE) {
      /* typically every tet around ab is in C: the facet goes on across
       * ab with missing subfaces that C crosses too; the caller may retry
       * with those subfaces in the region (st->cv.wrapped) */
      if (ct_seg_find(&st->c->segs, a, b) == CT_NONE) st->cv.wrapped = 1;
      return why(st, FR_FAIL, "region boundary not on the cavity boundary");
    }
    if (ct_hash_put(ctx, &st->sc.h3, a < b ? a : b, a < b ? b : a, 0, 1)) return FR_ERROR;
  }
  /* flood dC across edges not on L */
  int ncomp = 0;
  ct_vec *stack = &st->sc.tmp2;
  for (size_t k0 = 0; k0 < w->nbf; k0++) {
    if (w->bf[k0].comp >= 0) continue;
    if (ncomp == 2) return why(st, FR_FAIL, "cavity boundary in more than two parts");
    w->bf[k0].comp = ncomp;
    stack->n = 0;
    if (ct_push(ctx, stack, (uint32_t)k0)) return FR_ERROR;
    while (stack->n) {
      bface *b = &w->bf[stack->a[--stack->n]];
      for (int c = 0; c < 3; c++) {
        uint32_t x = b->v[c], y = b->v[(c + 1) % 3];
        if (ct_hash_get(&st->sc.h3, x < y ? x : y, x < y ? y : x, 0) != CT_NONE) continue;
        uint32_t m = ct_hash_get(&st->sc.h2, y, x, 0);
        if (m == CT_NONE) return why(st, FR_FAIL, "cavity boundary open");
        if (w->bf[m].comp >= 0) {
          if (w->bf[m].comp != ncomp) return why(st, FR_FAIL, "cavity boundary parts touch");
          continue;
        }
        w->bf[m].comp = ncomp;
        if (ct_push(ctx, stack, m)) return FR_ERROR;
      }
    }
    ncomp++;
  }
  if (ncomp != 2) return why(st, FR_FAIL, "cavity boundary in one part");
  /* vertex masks (vloc) and the top component */
  fr_vnew(st);
  for (size_t k = 0; k < w->nbf; k++)
    for (int c = 0; c < 3; c++) {
      uint32_t v = w->bf[k].v[c];
      if (!fr_vis(st, v)) fr_vset(st, v), st->sc.vloc[v] = 0;
      st->sc.vloc[v] |= 1u << w->bf[k].comp;
    }
  for (size_t k = 0; k < w->nbf; k++)
    for (int c = 0; c < 3; c++) {
      uint32_t v = w->bf[k].v[c];
      if (st->sc.vloc[v] == 3 && !ct_cofacet(&st->c->surf, st->rg.facet, v)) return why(st, FR_WRONG_SIDE, "a vertex in both halves");
    }
  int vote[2] = {0, 0}; /* votes for component 0 / 1 being the top */
  for (size_t k = 0; k < st->cv.xedge.n; k += 2)
    for (int e = 0; e < 2; e++) {
      uint32_t v = st->cv.xedge.a[k + (size_t)e];
      if (!fr_vis(st, v)) continue;
      int comp = st->sc.vloc[v] == 1 ? 0 : 1;
      vote[e == 0 ? comp : 1 - comp]++;
    }
  if (vote[0] && vote[1]) return why(st, FR_WRONG_SIDE, "crossing edges disagree on the top half");
  if (!vote[0] && !vote[1]) return why(st, FR_FAIL, "no crossing edge on the cavity boundary");
  w->top = vote[0] ? 0 : 1;
  /* interior vertices of C, by their side of the region */
  w->interior.n = 0;
  for (size_t k = 0; k < st->cv.cav.n; k++)
    for (int c = 0; c < 4; c++) {
      uint32_t v = T->vert[4 * (size_t)st->cv.cav.a[k] + c];
      if (fr_vis(st, v)) continue;
      fr_vset(st, v);
      st->sc.vloc[v] = 0;
      int side = fr_in_region_v(st, v) ? 0 : fr_region_side(st, v);
      if (side == 2 || (side == 0 && !fr_in_region_v(st, v))) return why(st, FR_WRONG_SIDE, "an interior vertex on no side");
      if (ct_push2(ctx, &w->interior, v, (uint32_t)(side + 1))) return FR_ERROR;
    }
  return FR_OK;
}

/* ---- step 2 and 3: one half */

static fr_res half(fr_state *st, work *w, int h) {
  cdt3_ctx *ctx = st->ctx;
  int comp = h == 0 ? w->top : 1 - w->top; /* h 0: top, 1: bottom */
  int want = h == 0 ? 2 : 0;               /* interior side code: side + 1 */
  ct_vec *vh = &w->vh;
  vh->n = 0;
  for (size_t k = 0; k < w->nbf; k++)
    if (w->bf[k].comp == comp)
      for (int c = 0; c < 3; c++)
        if (ct_push(ctx, vh, w->bf[k].v[c])) return FR_ERROR;
  for (size_t k = 0; k < st->rg.rverts.n; k++)
    if (ct_push(ctx, vh, st->rg.rverts.a[k])) return FR_ERROR;
  for (size_t k = 0; k < w->interior.n; k += 2)
    if ((w->interior.a[k + 1] == (uint32_t)want || w->interior.a[k + 1] == 1) &&
        ct_push(ctx, vh, w->interior.a[k]))
      return FR_ERROR;
  /* Local ids in T's tie-break order (dt_rank): the half's Delaunay breaks
   * ties by local id, so it then agrees with T's perturbation. */
  uint64_t *rk = core_malloc(ctx, vh->n * sizeof(uint64_t) + 1);
  if (!rk) return FR_ERROR;
  for (size_t k = 0; k < vh->n; k++) rk[k] = (uint64_t)dt_rank(st->T, vh->a[k]) << 32 | vh->a[k];
  qsort(rk, vh->n, sizeof(uint64_t), fr_cmp_u64);
  size_t n = 0;
  for (size_t k = 0; k < vh->n; k++)
    if (!n || (uint32_t)rk[k] != vh->a[n - 1]) vh->a[n++] = (uint32_t)rk[k];
  core_free(ctx, rk);
  vh->n = n;
  if (n < 4 || n >= DT_NONE / 8) return why(st, FR_FAIL, "a half with fewer than 4 vertices");
  double *xyz = core_malloc(ctx, 3 * n * sizeof(double));
  if (!xyz) return FR_ERROR;
  ct_hash_clear(ctx, &st->sc.h1); /* global -> local */
  for (size_t k = 0; k < n; k++) {
    memcpy(xyz + 3 * k, dt_point(st->T, vh->a[k]), 3 * sizeof(double));
    if (ct_hash_put(ctx, &st->sc.h1, vh->a[k], 0, 0, (uint32_t)k)) {
      core_free(ctx, xyz);
      return FR_ERROR;
    }
  }
  dt_tess D;
  char saved[CORE_ERRLEN];
  memcpy(saved, ctx->err, sizeof saved);
  cdt3_status s = dt_init(&D, ctx, xyz, (uint32_t)n, st->seed);
  core_free(ctx, xyz);
  if (!s) s = dt_build(&D, NULL);
  if (!s) s = dt_vmap_build(&D);
  if (s) {
    dt_free(&D);
    memcpy(ctx->err, saved, sizeof saved);
    return s == CDT3_ELIMIT ? FR_ERROR : why(st, FR_FAIL, "a half's vertices are coplanar");
  }
  fr_res res = FR_OK;
  /* boundary faces of the half in D: the inner tets, or the growth */
  uint8_t *mark = core_calloc(ctx, (size_t)D.ntets + 1, 1); /* 1 in H, 2 boundary-face hash */
  ct_vec *stack = &st->sc.tmp2;
  stack->n = 0;
  ct_hash bh = {0};
  if (!mark) res = FR_ERROR;
  for (size_t k = 0; res == FR_OK && k < w->nbf; k++) {
    bface *b = &w->bf[k];
    if (b->comp != comp) continue;
    uint32_t l[3], key[3], t;
    int i;
    for (int c = 0; c < 3; c++) l[c] = ct_hash_get(&st->sc.h1, b->v[c], 0, 0);
    if (!dt_find_face(&D, l[0], l[1], l[2], &t, &i)) {
      if (ct_push2(ctx, &w->grow, b->outer >> 2, (uint32_t)h)) res = FR_ERROR;
      continue;
    }
    fr_sort3(l, key);
    if (ct_hash_put(ctx, &bh, key[0], key[1], key[2], 1)) res = FR_ERROR;
    uint32_t fv[3];
    for (int c = 0; c < 3; c++) fv[c] = D.vert[4 * (size_t)t + dt_face_vert[i][c]];
    int same = 0;
    for (int r = 0; r < 3; r++)
      if (fv[r] == l[0] && fv[(r + 1) % 3] == l[1] && fv[(r + 2) % 3] == l[2]) same = 1;
    uint32_t in = same ? t : dt_nbr(&D, t, i);
    int ia = same ? i : dt_nbr_face(&D, t, i);
    if (dt_is_ghost(&D, in)) res = why(st, FR_FAIL, "a boundary face of a half on its hull");
    else b->apex = vh->a[D.vert[4 * (size_t)in + ia]];
    if (res == FR_OK && !mark[in]) {
      mark[in] = 1;
      if (ct_push(ctx, stack, in)) res = FR_ERROR;
    }
  }
  if (res == FR_OK && w->grow.n) res = FR_FAIL; /* the caller grows C */
  /* flood the half */
  ct_vec tets = {0};
  while (res == FR_OK && stack->n) {
    uint32_t t = stack->a[--stack->n];
    if (ct_push(ctx, &tets, t)) {
      res = FR_ERROR;
      break;
    }
    for (int i = 0; i < 4 && res == FR_OK; i++) {
      uint32_t u = dt_nbr(&D, t, i);
      if (mark[u]) continue;
      uint32_t l[3], g[3], key[3];
      for (int c = 0; c < 3; c++) l[c] = D.vert[4 * (size_t)t + dt_face_vert[i][c]];
      fr_sort3(l, key);
      if (ct_hash_get(&bh, key[0], key[1], key[2]) != CT_NONE) continue;
      for (int c = 0; c < 3; c++) g[c] = vh->a[l[c]];
      if (flat3(st, g)) continue;
      if (dt_is_ghost(&D, u)) {
        res = why(st, FR_FAIL, "a half's tets leak out");
        break;
      }
      mark[u] = 1;
      if (ct_push(ctx, stack, u)) res = FR_ERROR;
    }
  }
  /* the half's tets, its faces on the facet, and the checks */
  ct_vec *mf = &w->mface[h];
  mf->n = 0;
  size_t nb = 0;
  fr_vnew(st);
  for (size_t k = 0; res == FR_OK && k < tets.n; k++) {
    uint32_t t = tets.a[k];
    uint32_t g4[4];
    for (int c = 0; c < 4; c++) g4[c] = vh->a[D.vert[4 * (size_t)t + c]], fr_vset(st, g4[c]);
    for (int c = 0; c < 4 && res == FR_OK; c++) res = ct_push(ctx, &w->newv, g4[c]) ? FR_ERROR : FR_OK;
    for (int i = 0; i < 4 && res == FR_OK; i++) {
      if (mark[dt_nbr(&D, t, i)] == 1) continue;
      uint32_t l[3], g[3], key[3];
      for (int c = 0; c < 3; c++) l[c] = D.vert[4 * (size_t)t + dt_face_vert[i][c]], g[c] = vh->a[l[c]];
      fr_sort3(l, key);
      if (ct_hash_get(&bh, key[0], key[1], key[2]) != CT_NONE) {
        nb++;
        continue;
      }
      if (!flat3(st, g)) {
        res = why(st, FR_FAIL, "a half's free face is off the facet");
        break;
      }
      /* listed from inside the half: counterclockwise in projection for the
       * top half (its normal points up), clockwise for the bottom half */
      int o = ct_orient2d(st->c, st->rg.facet, g[0], g[1], g[2]);
      if (o == 0 || (o > 0) != (h == 0)) {
        res = why(st, FR_FAIL, "a half's face on the facet turns over");
        break;
      }
      if (h == 1) {
        uint32_t x = g[1];
        g[1] = g[2], g[2] = x;
      }
      for (int c = 0; c < 3 && res == FR_OK; c++) res = ct_push(ctx, mf, g[c]) ? FR_ERROR : FR_OK;
    }
  }
  if (res == FR_OK) {
    size_t want_nb = 0;
    for (size_t k = 0; k < w->nbf; k++) want_nb += w->bf[k].comp == comp;
    if (nb != want_nb) res = why(st, FR_FAIL, "a half misses a boundary face");
    for (size_t k = 0; res == FR_OK && k < vh->n; k++)
      if (!fr_vis(st, vh->a[k])) res = why(st, FR_FAIL, "a vertex outside its half");
  }
  ct_vec_free(ctx, &tets);
  ct_hash_free(ctx, &bh);
  core_free(ctx, mark);
  dt_free(&D);
  return res;
}

/* ---- step 3: the halves agree and tile the region */

static fr_res agree(fr_state *st, work *w) {
  cdt3_ctx *ctx = st->ctx;
  ct_vec *a = &w->mface[0], *b = &w->mface[1];
  if (a->n != b->n) return why(st, FR_DISAGREE, "the halves disagree");
  ct_hash_clear(ctx, &st->sc.h1);
  for (size_t k = 0; k < a->n; k += 3) {
    uint32_t key[3];
    fr_sort3(a->a + k, key);
    if (ct_hash_put(ctx, &st->sc.h1, key[0], key[1], key[2], 1)) return FR_ERROR;
  }
  for (size_t k = 0; k < b->n; k += 3) {
    uint32_t key[3];
    fr_sort3(b->a + k, key);
    if (ct_hash_get(&st->sc.h1, key[0], key[1], key[2]) == CT_NONE) return why(st, FR_DISAGREE, "the halves disagree");
  }
  /* M's directed edges: those without their reverse must be exactly L */
  ct_hash_clear(ctx, &st->sc.h2);
  fr_vnew(st);
  for (size_t k = 0; k < a->n; k += 3)
    for (int c = 0; c < 3; c++) {
      if (ct_hash_put(ctx, &st->sc.h2, a->a[k + (size_t)c], a->a[k + (size_t)(c + 1) % 3], 0, 1)) return FR_ERROR;
      fr_vset(st, a->a[k + (size_t)c]);
    }
  size_t nbnd = 0;
  for (size_t k = 0; k < a->n; k += 3)
    for (int c = 0; c < 3; c++) {
      uint32_t x = a->a[k + (size_t)c], y = a->a[k + (size_t)(c + 1) % 3];
      if (ct_hash_get(&st->sc.h2, y, x, 0) == CT_NONE) nbnd++;
    }
  if (nbnd != st->rg.bnd.n / 2) return why(st, FR_FAIL, "the halves' faces do not tile the region");
  for (size_t k = 0; k < st->rg.bnd.n; k += 2) {
    uint32_t x = st->rg.bnd.a[k], y = st->rg.bnd.a[k + 1];
    if (ct_hash_get(&st->sc.h2, x, y, 0) == CT_NONE || ct_hash_get(&st->sc.h2, y, x, 0) != CT_NONE)
      return why(st, FR_FAIL, "the halves' faces do not tile the region");
  }
  for (size_t k = 0; k < st->rg.rverts.n; k++)
    if (!fr_vis(st, st->rg.rverts.a[k])) return why(st, FR_FAIL, "a region vertex on no face of the halves");
  return FR_OK;
}

/* ---- step 4: the new tets meet the outer ones in locally Delaunay faces */

/* Every face of dC that is no constraint must be locally Delaunay between its
 * new tet (a tet of its half's tetrahedralization) and the tet of T outside
 * it, under T's symbolic perturbation (dt_rank), so that T stays constrained
 * Delaunay and later Bowyer-Watson cavities stay star-shaped. The visibility
 * argument (a face of dC was Delaunay with its outer tet, and the new apex
 * behind it was visible from there) holds only where C is convex; where it
 * fails, the outer tet joins C, as for a missing boundary face. FR_FAIL with
 * the growth queued, or FR_OK. */
static fr_res outer_delaunay(fr_state *st, work *w) {
  dt_tess *T = st->T;
  size_t before = w->grow.n;
  for (size_t k = 0; k < w->nbf; k++) {
    const bface *b = &w->bf[k];
    uint32_t u = b->outer >> 2;
    int j = (int)(b->outer & 3);
    if (dt_is_ghost(T, u) || dt_constraint(T, u, j)) continue;
    uint32_t o = T->vert[4 * (size_t)u + j];
    const uint32_t q[5] = {b->v[0], b->v[1], b->v[2], b->apex, o};
    if (pred_insphere_sos(dt_point(T, q[0]), dt_point(T, q[1]), dt_point(T, q[2]), dt_point(T, q[3]),
                          dt_point(T, q[4]), dt_rank(T, q[0]), dt_rank(T, q[1]), dt_rank(T, q[2]),
                          dt_rank(T, q[3]), dt_rank(T, q[4])) <= 0)
      continue;
    if (ct_push2(st->ctx, &w->grow, u, b->comp == w->top ? 0 : 1)) return FR_ERROR;
  }
  if (w->grow.n == before) return FR_OK;
  st->n.grown_delaunay++;
  return why(st, FR_FAIL, "a face of the cavity boundary would not be locally Delaunay");
}

/* ---- step 5: glue */

static fr_res glue(fr_state *st, work *w) {
  cdt3_ctx *ctx = st->ctx;
  size_t nnew = w->newv.n / 4;
  uint8_t *flags = core_calloc(ctx, nnew + 1, 1);
  if (!flags) return FR_ERROR;
  /* h1 holds M's sorted triples (from agree) */
  for (size_t k = 0; k < nnew; k++)
    for (int i = 0; i < 4; i++) {
      uint32_t g[3], key[3];
      for (int c = 0; c < 3; c++) g[c] = w->newv.a[4 * k + dt_face_vert[i][c]];
      fr_sort3(g, key);
      if (ct_hash_get(&st->sc.h1, key[0], key[1], key[2]) != CT_NONE) flags[k] |= (uint8_t)(1u << i);
    }
  char saved[CORE_ERRLEN];
  memcpy(saved, ctx->err, sizeof saved);
  cdt3_status s = dt_replace(st->T, st->cv.cav.a, (uint32_t)st->cv.cav.n, w->newv.a, (uint32_t)nnew, flags, NULL);
  core_free(ctx, flags);
  if (s) {
    memcpy(ctx->err, saved, sizeof saved);
    return s == CDT3_ELIMIT ? FR_ERROR : why(st, FR_FAIL, "dt_replace refused the new tets");
  }
  if (fr_fit(st)) return FR_ERROR;
  /* subsegments between two vertices of C that the halves do not keep: to be
   * split again by phase 2's rules (st->missing) */
  fr_vnew(st);
  for (size_t k = 0; k < w->newv.n; k++)
    if (w->newv.a[k] != DT_INF) fr_vset(st, w->newv.a[k]);
  const ct_segs *G = &st->c->segs;
  for (size_t k = 0; k < w->newv.n; k++) {
    uint32_t x = w->newv.a[k];
    if (x == DT_INF) continue;
    for (uint32_t e = ct_seg_first(G, x); e != CT_NONE; e = ct_seg_next(G, e)) {
      uint32_t j = e / 2, y = ct_seg_other(G, e);
      if (y < x || !fr_vis(st, y) || ct_has_edge(st->c, x, y)) continue;
      if (ct_push(ctx, &st->missing, j)) return FR_ERROR;
      st->n.glue_lost++;
    }
  }
  /* the subfaces of other facets C held are no faces any more: back to the queue */
  for (size_t k = 0; k < w->giveup.n; k++) {
    if (fr_surf_unrecover(st, w->giveup.a[k])) return FR_ERROR;
    st->n.cavity_unrecover++;
  }
  /* the region's subfaces: kept when M is the same triangulation */
  ct_surf *S = &st->c->surf;
  int same = w->mface[0].n == 3 * st->rg.reg.n;
  for (size_t k = 0; same && k < st->rg.reg.n; k++) {
    uint32_t key[3];
    fr_sort3(S->v + 3 * (size_t)st->rg.reg.a[k], key);
    if (ct_hash_get(&st->sc.h1, key[0], key[1], key[2]) == CT_NONE) same = 0;
  }
  if (same) {
    for (size_t k = 0; k < st->rg.reg.n; k++)
      if (!fr_surf_mark(st, st->rg.reg.a[k])) return FR_FAIL;
    return FR_OK;
  }
  st->n.replaced_tri += st->rg.reg.n;
  for (size_t k = 0; k < st->rg.reg.n; k++) ct_surf_kill(st->c, st->rg.reg.a[k]);
  const ct_vec *m = &w->mface[0];
  for (size_t k = 0; k < m->n; k += 3) {
    uint32_t id;
    if (fr_surf_add(st, st->rg.facet, m->a[k], m->a[k + 1], m->a[k + 2], &id)) return FR_ERROR;
    if (!fr_surf_mark(st, id)) return FR_FAIL;
  }
  return FR_OK;
}

fr_res fr_remesh_cavity(fr_state *st) {
  cdt3_ctx *ctx = st->ctx;
  work w;
  memset(&w, 0, sizeof w);
  fr_res res = FR_FAIL;
  st->n.cavity++;
  st->cv.why = "too many enlargements";
  int glued = 0;
  for (int round = 0; round < MAX_ROUNDS; round++) {
    if (st->cv.cav.n > MAX_CAVITY) {
      res = why(st, FR_FAIL, "the cavity grew too large");
      break;
    }
    w.grow.n = w.newv.n = w.giveup.n = 0;
    res = boundary(st, &w);
    if (res == FR_OK) res = half(st, &w, 0);
    if (res == FR_OK) res = half(st, &w, 1);
    if (res == FR_OK) res = outer_delaunay(st, &w);
    if (res == FR_FAIL && w.grow.n) {
      /* grow C by the tets behind the missing faces. No geometric test on
       * the vertices they bring: the next round's boundary() assigns every
       * vertex of dC to a half by the flood of dC alone, and the checks of
       * half() and agree() are what make the result a tetrahedralization of
       * C (each half's tets have exactly its part of dC and M as boundary,
       * M is oriented up for the top and down for the bottom, so the two
       * solids tile C). A vertex on the far side of Omega's plane that lies
       * beside Omega is harmless; one that would make a half cross Omega
       * fails those checks. */
      fr_tnew(st);
      for (size_t k = 0; k < st->cv.cav.n; k++) fr_tset(st, st->cv.cav.a[k]);
      res = FR_OK;
      for (size_t k = 0; res == FR_OK && k < w.grow.n; k += 2) {
        uint32_t u = w.grow.a[k];
        if (fr_tis(st, u)) continue;
        if (dt_is_ghost(st->T, u)) {
          res = why(st, FR_FAIL, "the cavity would grow beyond the hull");
          break;
        }
        fr_tset(st, u);
        if (ct_push(ctx, &st->cv.cav, u)) res = FR_ERROR;
      }
      if (res != FR_OK) break;
      if (w.grow.n && w.grow.a[1] != 2) st->n.enlarged++;
      continue;
    }
    if (res == FR_OK) res = agree(st, &w);
    if (res == FR_OK) res = glue(st, &w);
    glued = res == FR_OK;
    break;
  }
  /* A growth step leaves res == FR_OK for the next round: when the rounds run
   * out right after one, nothing was glued and the region is still missing,
   * which must not read as a recovery (the queue would form the same region
   * again without end). */
  if (res == FR_OK && !glued) {
    st->n.rounds_out++;
    res = why(st, FR_FAIL, "too many enlargements");
  }
  if (res == FR_OK) st->n.cavity_ok++;
  if (res == FR_WRONG_SIDE) st->n.wrong_side++;
  if (res == FR_DISAGREE) st->n.disagree++;
  if (res == FR_FAIL) st->n.cavity_fail++;
  work_free(ctx, &w);
  return res;
}
