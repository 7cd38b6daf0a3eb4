/* ct_check.c -- the layered self-check of a constrained tetrahedralization
 * (ct.h): combinatorics, orientation, constraints, constrained Delaunay. */
#include "ct.h"

#include <stdio.h>
#include <string.h>

static uint64_t fail(ct_witness *w, uint64_t n, ct_level lv, uint32_t t, int face, const uint32_t *v, int nv,
                     const char *what) {
  if (n == 0 && w) {
    w->level = lv;
    w->tet = t;
    w->face = face;
    for (int k = 0; k < 4; k++) w->v[k] = k < nv ? v[k] : CT_NONE;
    snprintf(w->what, sizeof w->what, "%s", what);
  }
  return n + 1;
}

static uint64_t check_comb(const ct *c, ct_witness *w) {
  const dt_tess *T = &c->T;
  uint64_t n = 0;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (dt_is_dead(T, t)) continue;
    const uint32_t *v = T->vert + 4 * (size_t)t;
    for (int k = 0; k < 3; k++)
      if (v[k] == DT_INF || v[k] >= T->npoints) n = fail(w, n, CT_CHECK_COMB, t, -1, v, 4, "vertex id out of range");
    if (v[3] != DT_INF && v[3] >= T->npoints) n = fail(w, n, CT_CHECK_COMB, t, -1, v, 4, "vertex id out of range");
    for (int i = 0; i < 4; i++) {
      uint32_t u = dt_nbr(T, t, i);
      int j = dt_nbr_face(T, t, i);
      if (u >= T->ntets || dt_is_dead(T, u) || T->adj[4 * (size_t)u + j] != 4 * t + (uint32_t)i) {
        n = fail(w, n, CT_CHECK_COMB, t, i, v, 4, "adjacency not symmetric");
        continue;
      }
      /* the shared face has the same three vertices on both sides */
      const uint32_t *x = T->vert + 4 * (size_t)u;
      for (int a = 0; a < 3; a++) {
        uint32_t p = v[dt_face_vert[i][a]];
        if (p != x[0] && p != x[1] && p != x[2] && p != x[3]) {
          n = fail(w, n, CT_CHECK_COMB, t, i, v, 4, "neighbours do not share the face");
          break;
        }
      }
      if (T->flags && ((T->flags[t] >> i) & 1) != ((T->flags[u] >> j) & 1))
        n = fail(w, n, CT_CHECK_COMB, t, i, v, 4, "constraint bit differs on the two sides");
    }
  }
  if (T->vtet)
    for (uint32_t p = 0; p < T->npoints; p++) {
      uint32_t t = T->vtet[p];
      if (t == DT_NONE) continue;
      if (t >= T->ntets || dt_is_dead(T, t) || dt_local(T, t, p) < 0)
        n = fail(w, n, CT_CHECK_COMB, t, -1, &p, 1, "vertex map points at a tet without the vertex");
    }
  return n;
}

static uint64_t check_orient(const ct *c, ct_witness *w) {
  const dt_tess *T = &c->T;
  uint64_t n = 0;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (dt_is_dead(T, t) || dt_is_ghost(T, t)) continue;
    const uint32_t *v = T->vert + 4 * (size_t)t;
    if (pred_orient3d(dt_point(T, v[0]), dt_point(T, v[1]), dt_point(T, v[2]), dt_point(T, v[3])) <= 0)
      n = fail(w, n, CT_CHECK_ORIENT, t, -1, v, 4, "tet not positively oriented");
  }
  return n;
}

static uint64_t check_constraints(ct *c, ct_witness *w) {
  dt_tess *T = &c->T;
  uint64_t n = 0;
  for (uint32_t g = 0; g < c->segs.n; g++) {
    if (c->segs.flags[g] & CT_SEG_DEAD) continue;
    const uint32_t *ab = c->segs.ab + 2 * (size_t)g;
    if (!ct_has_edge(c, ab[0], ab[1])) n = fail(w, n, CT_CHECK_CONSTRAINTS, CT_NONE, -1, ab, 2, "subsegment is no edge");
  }
  uint64_t done = 0;
  for (uint32_t s = 0; s < c->surf.n; s++) {
    if ((c->surf.fl[s] & (CT_S_DEAD | CT_S_DONE)) != CT_S_DONE) continue;
    done++;
    const uint32_t *v = c->surf.v + 3 * (size_t)s;
    uint32_t t;
    int i;
    if (!dt_find_face(T, v[0], v[1], v[2], &t, &i) || !dt_constraint(T, t, i))
      n = fail(w, n, CT_CHECK_CONSTRAINTS, CT_NONE, -1, v, 3, "recovered subface is no constraint face");
  }
  if (!T->flags) return n;
  uint64_t faces = 0;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (dt_is_dead(T, t)) continue;
    for (int i = 0; i < 4; i++) {
      if (!dt_constraint(T, t, i)) continue;
      uint32_t u = dt_nbr(T, t, i);
      if (u < t && !dt_is_ghost(T, u) && !dt_is_ghost(T, t)) continue; /* each interior face once */
      if (dt_is_ghost(T, t) && !dt_is_ghost(T, u)) continue;           /* a hull face from its finite side */
      faces++;
      const uint32_t *q = T->vert + 4 * (size_t)t;
      uint32_t fv[3] = {q[dt_face_vert[i][0]], q[dt_face_vert[i][1]], q[dt_face_vert[i][2]]};
      uint32_t s = fv[0] == DT_INF || fv[1] == DT_INF || fv[2] == DT_INF ? CT_NONE : ct_surf_find(&c->surf, fv[0], fv[1], fv[2]);
      if (s == CT_NONE || !(c->surf.fl[s] & CT_S_DONE))
        n = fail(w, n, CT_CHECK_CONSTRAINTS, t, i, fv, 3, "constraint face is no recovered subface");
    }
  }
  if (!n && faces != done) n = fail(w, n, CT_CHECK_CONSTRAINTS, CT_NONE, -1, NULL, 0, "recovered subfaces and constraint faces differ in number");
  return n;
}

uint64_t ct_count_nondelaunay(const ct *c, const uint8_t *keep, ct_witness *w) {
  const dt_tess *T = &c->T;
  uint64_t n = 0;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (dt_is_dead(T, t) || dt_is_ghost(T, t) || (keep && !keep[t])) continue;
    const uint32_t *v = T->vert + 4 * (size_t)t;
    for (int i = 0; i < 4; i++) {
      if (T->flags && dt_constraint(T, t, i)) continue;
      uint32_t u = dt_nbr(T, t, i);
      if (u < t || dt_is_ghost(T, u) || (keep && !keep[u])) continue;
      uint32_t e = T->vert[4 * (size_t)u + dt_nbr_face(T, t, i)];
      if (pred_insphere(dt_point(T, v[0]), dt_point(T, v[1]), dt_point(T, v[2]), dt_point(T, v[3]),
                        dt_point(T, e)) > 0) {
        uint32_t fv[4] = {v[dt_face_vert[i][0]], v[dt_face_vert[i][1]], v[dt_face_vert[i][2]], e};
        n = fail(w, n, CT_CHECK_DELAUNAY, t, i, fv, 4, "face not locally Delaunay");
      }
    }
  }
  return n;
}

uint64_t ct_check(ct *c, ct_level level, ct_witness *w) {
  uint64_t n = check_comb(c, w);
  if (n || level < CT_CHECK_ORIENT) return n;
  if ((n = check_orient(c, w)) || level < CT_CHECK_CONSTRAINTS) return n;
  if ((n = check_constraints(c, w)) || level < CT_CHECK_DELAUNAY) return n;
  return ct_count_nondelaunay(c, NULL, w);
}
