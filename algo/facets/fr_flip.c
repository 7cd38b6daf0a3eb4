/* fr_flip.c -- restoring local Delaunayness after a blocked insertion.
 *
 * dt_insert shrinks its cavity when a constraint face on its boundary is not
 * strictly visible from the new point (a subface it wraps around); the tets
 * it gave up may then face the new ones across non-Delaunay faces. And two
 * subfaces meeting at a reflex edge on the cavity's boundary (a warped facet
 * seen from its concave side) make the two new tets on them face each other
 * across a non-Delaunay face even without shrinking. Those are
 * repaired by Lawson flips on non-constraint faces only -- 2-3 when the
 * segment between the two apexes crosses the shared triangle, 3-2 when the
 * edge it passes beside has exactly three tets -- never removing a
 * subsegment and never touching a constraint face, so the recovered subfaces
 * and segments survive. This is the restoration of the CDT property after an
 * insertion, not an optimisation: a face that is locally Delaunay (ties
 * included) is never flipped. Flips that would need more than three tets are
 * left (counted), as are faces on the hull. Each flip is a dt_replace, which
 * checks orientations and face matching. */
#include "fr_internal.h"

#include <string.h>
#ifdef FR_DEBUG_CHECKS
#include <stdio.h>
#endif

#define FLIP_LIMIT 100000

static int non_delaunay(const dt_tess *T, uint32_t t, int i) {
  uint32_t u = dt_nbr(T, t, i);
  if (dt_is_ghost(T, t) || dt_is_ghost(T, u) || dt_constraint(T, t, i)) return 0;
  const uint32_t *v = T->vert + 4 * (size_t)t;
  uint32_t e = T->vert[4 * (size_t)u + dt_nbr_face(T, t, i)];
  return pred_insphere(dt_point(T, v[0]), dt_point(T, v[1]), dt_point(T, v[2]), dt_point(T, v[3]),
                       dt_point(T, e)) > 0;
}

static int orient(const dt_tess *T, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  return pred_orient3d(dt_point(T, a), dt_point(T, b), dt_point(T, c), dt_point(T, d));
}

/* p strictly inside the circumsphere of tet (a, b, c, d) (any orientation). */
static int insph(const dt_tess *T, uint32_t a, uint32_t b, uint32_t c, uint32_t d, uint32_t p) {
  int o = orient(T, a, b, c, d);
  if (o == 0) return 0;
  return o * pred_insphere(dt_point(T, a), dt_point(T, b), dt_point(T, c), dt_point(T, d), dt_point(T, p));
}

/* A positively oriented tet from four vertices. */
static void put(const dt_tess *T, uint32_t *o, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  if (orient(T, a, b, c, d) < 0) {
    uint32_t x = a;
    a = b, b = x;
  }
  o[0] = a, o[1] = b, o[2] = c, o[3] = d;
}

/* w = (a, b, x, y) is a flat tet whose faces (a, b, x) and (a, b, y) are the
 * recovered subfaces of one facet G (all of w's vertices on G), shared with t
 * and u, and the face between t and u is no constraint: G's quadrilateral
 * a-x-b-y is then triangulated by the other diagonal instead -- w's faces
 * (x, y, a) and (x, y, b) become G's subfaces (constraints), the old two
 * plain faces. Only when the quadrilateral is strictly convex in G's
 * projection: otherwise the other diagonal does not tile it (a reflex corner,
 * e.g. a vertex on a hole's arc between x and y, lies inside triangle x-y-b)
 * and the new subfaces would overlap. The tets do not change. 1 switched,
 * 0 not applicable, -1 error (*err set). */
static int switch_flat(fr_state *st, uint32_t w, uint32_t a, uint32_t b, uint32_t t, uint32_t u,
                       cdt3_status *err) {
  dt_tess *T = st->T;
  ct_surf *S = &st->c->surf;
  uint32_t xy[2], m = 0;
  for (int c = 0; c < 4; c++) {
    uint32_t v = T->vert[4 * (size_t)w + c];
    if (v != a && v != b) xy[m++] = v;
  }
  if (m != 2) return 0;
  uint32_t s1 = ct_surf_find(S, a, b, xy[0]), s2 = ct_surf_find(S, a, b, xy[1]);
  if (s1 == CT_NONE || s2 == CT_NONE || S->fct[s1] != S->fct[s2]) return 0;
  if (!(S->fl[s1] & CT_S_DONE) || !(S->fl[s2] & CT_S_DONE)) return 0;
  uint32_t g = S->fct[s1];
  for (int c = 0; c < 4; c++)
    if (!ct_cofacet(S, g, T->vert[4 * (size_t)w + c])) return 0;
  /* the constrained faces of t and u around ab must be exactly those two */
  int it = dt_local(T, w, a), ib = dt_local(T, w, b);
  for (int j = 0; j < 4; j++) {
    uint32_t n = dt_nbr(T, w, j);
    int on_ab = j != it && j != ib;
    if (dt_constraint(T, w, j) && !on_ab) return 0; /* w's other faces are free */
    if (on_ab && n != t && n != u) return 0;
  }
  /* strictly convex in projection: the diagonals ab and xy cross properly
   * (exact orient2d, no tolerance) */
  int oa = ct_orient2d(st->c, g, xy[0], xy[1], a), ob = ct_orient2d(st->c, g, xy[0], xy[1], b);
  int ox = ct_orient2d(st->c, g, a, b, xy[0]), oy = ct_orient2d(st->c, g, a, b, xy[1]);
  if (oa * ob >= 0 || ox * oy >= 0) return 0;
  /* the new subfaces, counterclockwise in G's projection */
  uint32_t nv[2][3] = {{xy[0], xy[1], a}, {xy[0], xy[1], b}};
  for (int k = 0; k < 2; k++)
    if ((k ? ob : oa) < 0) {
      uint32_t x = nv[k][0];
      nv[k][0] = nv[k][1], nv[k][1] = x;
    }
  ct_surf_kill(st->c, s1); /* clears their constraint bits */
  ct_surf_kill(st->c, s2);
  for (int k = 0; k < 2; k++) {
    uint32_t id;
    if ((*err = fr_surf_add(st, g, nv[k][0], nv[k][1], nv[k][2], &id))) return -1;
    if (!fr_surf_mark(st, id)) {
      char nm[400];
      *err = core_error(st->ctx, CDT3_EFAIL,
                        "%s: facet recovery: switched subface %u-%u-%u is no face (internal error)",
                        ct_facet_name(st->c, g, nm, sizeof nm), nv[k][0] + (uint32_t)st->pp->plc->firstnumber,
                        nv[k][1] + (uint32_t)st->pp->plc->firstnumber, nv[k][2] + (uint32_t)st->pp->plc->firstnumber);
      return -1;
    }
  }
  st->n_flat_switch++;
  return 1;
}

static int flip_done(fr_state *st, const uint32_t *old, uint32_t nold, const uint32_t *newv, uint32_t nnew,
                     ct_vec *stack) {
  uint32_t ids[16]; /* up to 2 (ER_MAX - 2) new tets */
  char saved[CORE_ERRLEN];
  memcpy(saved, st->ctx->err, sizeof saved);
  cdt3_status r = dt_replace(st->T, old, nold, newv, nnew, NULL, ids);
  if (r) {
    memcpy(st->ctx->err, saved, sizeof saved);
    return r == CDT3_ELIMIT ? -1 : 0;
  }
  for (uint32_t k = 0; k < nnew; k++)
    for (int j = 0; j < 4; j++)
      if (ct_push2(st->ctx, stack, ids[k], (uint32_t)j)) return -1;
  return 1;
}

/* Edge removal (the 4-4 flip and its generalisation): de passes beside the
 * edge ab of the non-Delaunay face between t and u, and ab has n = 4 .. 7
 * tets, too many for a 3-2 flip. Without it Lawson's procedure gets stuck
 * there (stacked thin slabs: rings of 4 to 6). ab is removed and its link
 * polygon (the ring's apexes in order) triangulated; every triangle pqr
 * gives tets (a, p, q, r) and (b, p, q, r). A triangulation is taken only
 * when a and b lie strictly on opposite sides of each of its triangles, all
 * on the same sides (the new tets then fill the ring's union), and when the
 * new tets are locally Delaunay among themselves (the lower side of the
 * points lifted to the paraboloid: Lawson's procedure cannot cycle). Never
 * across a constraint face inside the ring, never removing a subsegment
 * (the caller checks ab). */
#define ER_MAX 7

typedef struct er_search {
  const dt_tess *T;
  uint32_t a, b, ap[ER_MAX];
  int n, side;          /* side: orientation of (p, q, r, a) for every triangle */
  int tri[ER_MAX - 2][3]; /* triangles as apex indices, i < k < j */
  int nt;
  int pend[ER_MAX][2];  /* sub-polygons still to triangulate */
  int np;
} er_search;

/* The triangulation in s->tri is locally Delaunay inside: across each
 * triangle (the apex of the other tet outside the sphere) and across each
 * diagonal shared by two triangles, on both sides. */
static int er_delaunay(const er_search *s) {
  const dt_tess *T = s->T;
  for (int i = 0; i < s->nt; i++) {
    uint32_t p = s->ap[s->tri[i][0]], q = s->ap[s->tri[i][1]], r = s->ap[s->tri[i][2]];
    if (insph(T, p, q, r, s->a, s->b) > 0) return 0;
    for (int j = i + 1; j < s->nt; j++) {
      /* a shared edge: two common corners; the other corner of j */
      int common = 0, other = -1;
      for (int x = 0; x < 3; x++) {
        int hit = 0;
        for (int y = 0; y < 3; y++) hit |= s->tri[j][x] == s->tri[i][y];
        if (hit) common++;
        else other = s->tri[j][x];
      }
      if (common != 2) continue;
      if (insph(T, p, q, r, s->a, s->ap[other]) > 0 || insph(T, p, q, r, s->b, s->ap[other]) > 0) return 0;
    }
  }
  return 1;
}

/* Depth-first over the triangulations of the pending sub-polygons; 1 when
 * s->tri holds an acceptable one. */
static int er_rec(er_search *s) {
  if (!s->np) return er_delaunay(s);
  int i = s->pend[s->np - 1][0], j = s->pend[s->np - 1][1];
  s->np--;
  for (int k = i + 1; k < j; k++) {
    uint32_t p = s->ap[i], q = s->ap[k], r = s->ap[j];
    int oa = orient(s->T, p, q, r, s->a), ob = orient(s->T, p, q, r, s->b);
    if (oa == 0 || ob != -oa || (s->side && oa != s->side)) continue;
    int side0 = s->side, np0 = s->np;
    s->side = oa;
    s->tri[s->nt][0] = i, s->tri[s->nt][1] = k, s->tri[s->nt][2] = j;
    s->nt++;
    if (k - i >= 2) s->pend[s->np][0] = i, s->pend[s->np][1] = k, s->np++;
    if (j - k >= 2) s->pend[s->np][0] = k, s->pend[s->np][1] = j, s->np++;
    if (er_rec(s)) return 1;
    s->nt--;
    s->np = np0;
    s->side = side0;
  }
  s->pend[s->np][0] = i, s->pend[s->np][1] = j;
  s->np++;
  return 0;
}

static int flip_remove_edge(fr_state *st, const uint32_t *ring, uint32_t n, uint32_t a, uint32_t b, ct_vec *stack) {
  dt_tess *T = st->T;
  er_search s;
  memset(&s, 0, sizeof s);
  s.T = T, s.a = a, s.b = b, s.n = (int)n;
  /* the apexes in ring order: apex k is shared by ring[k - 1] and ring[k] */
  for (uint32_t k = 0; k < n; k++) {
    uint32_t r0 = ring[(k + n - 1) % n], r1 = ring[k];
    if (dt_is_ghost(T, r1)) return 0;
    s.ap[k] = CT_NONE;
    for (int x = 0; x < 4; x++) {
      uint32_t v = T->vert[4 * (size_t)r1 + x];
      if (v != a && v != b && dt_local(T, r0, v) >= 0) s.ap[k] = v;
    }
    if (s.ap[k] == CT_NONE) return 0;
  }
  /* the faces around ab inside the ring are no constraints */
  for (uint32_t k = 0; k < n; k++)
    for (int j = 0; j < 4; j++) {
      uint32_t nb = dt_nbr(T, ring[k], j);
      for (uint32_t m = 0; m < n; m++)
        if (nb == ring[m] && dt_constraint(T, ring[k], j)) return 0;
    }
  s.pend[0][0] = 0, s.pend[0][1] = (int)n - 1, s.np = 1;
  if (!er_rec(&s)) return 0;
  uint32_t newv[4 * 2 * (ER_MAX - 2)];
  for (int k = 0; k < s.nt; k++) {
    uint32_t p = s.ap[s.tri[k][0]], q = s.ap[s.tri[k][1]], r = s.ap[s.tri[k][2]];
    put(T, newv + 8 * k, p, q, r, a);
    put(T, newv + 8 * k + 4, p, q, r, b);
  }
  int f = flip_done(st, ring, n, newv, 2 * (uint32_t)s.nt, stack);
  if (f > 0) st->n_flip_er++;
  return f;
}

/* Tries to flip face i of t (non-Delaunay, not a constraint). Pushes the
 * faces of the new tets on the stack. 1 flipped, 0 not flippable, -1 error
 * (*err: the status, which need not be CDT3_ELIMIT). */
static int flip(fr_state *st, uint32_t t, int i, ct_vec *stack, int phase3, cdt3_status *err) {
  dt_tess *T = st->T;
  uint32_t u = dt_nbr(T, t, i);
  uint32_t d = T->vert[4 * (size_t)t + i], e = T->vert[4 * (size_t)u + dt_nbr_face(T, t, i)];
  uint32_t f[3];
  for (int c = 0; c < 3; c++) f[c] = T->vert[4 * (size_t)t + dt_face_vert[i][c]];
  /* (f0 f1 f2) seen from d counterclockwise: orient(f0, f1, f2, d) > 0 and e
   * on the other side. Where does de pass the triangle's edges? */
  int s[3];
  for (int c = 0; c < 3; c++) s[c] = orient(T, f[c], f[(c + 1) % 3], d, e);
#ifdef FR_DEBUG_CHECKS
  fprintf(stderr, "DEBUG flip face %u %u %u apexes %u %u signs %d %d %d\n", f[0], f[1], f[2], d, e, s[0], s[1], s[2]);
#endif
  uint32_t newv[12], old[3];
  uint32_t nold = 0, nnew = 0;
  /* with this orientation the signs are all negative exactly when de
   * crosses the open triangle; one positive, two negative: de passes beside
   * the edge of the positive one; anything else (beside a vertex, or
   * degenerate) needs more tets than a 2-3 or 3-2 flip */
  if (s[0] < 0 && s[1] < 0 && s[2] < 0) {
    old[0] = t, old[1] = u, nold = 2;
    for (int c = 0; c < 3; c++) put(T, newv + 4 * c, f[c], f[(c + 1) % 3], d, e);
    nnew = 3;
  } else {
    int neg = (s[0] < 0) + (s[1] < 0) + (s[2] < 0), pos = (s[0] > 0) + (s[1] > 0) + (s[2] > 0);
    int k = -1;
    if (pos == 1 && neg == 2)
      for (int c = 0; c < 3; c++) k = s[c] > 0 ? c : k;
    if (k < 0) return 0;
    uint32_t a = f[k], b = f[(k + 1) % 3], c3 = f[(k + 2) % 3];
    uint32_t g = ct_seg_find(&st->c->segs, a, b);
    if (g != CT_NONE) {
      /* The only flip that repairs this face removes subsegment ab: ab is
       * no longer Delaunay here although no point lies in its diametral
       * sphere (seen on the diagonal of a nearly cocircular quadrilateral
       * of two facets, whose diametral sphere passes through the other two
       * corners up to rounding, and a new point just outside it). During
       * facet recovery ab is split once the current step is done
       * (fr_queue.c), as an encroached subsegment would be. */
      if (phase3 && (*err = ct_push(st->ctx, &st->unsafe, g))) return -1;
      return 0;
    }
    uint32_t tt;
    int ia, ib;
    if (!dt_find_edge(T, a, b, &tt, &ia, &ib)) return 0;
    uint32_t ring[ER_MAX], nring = dt_edge_ring(T, tt, ia, ib, ring, ER_MAX);
    if (nring >= 4 && nring <= ER_MAX) return flip_remove_edge(st, ring, nring, a, b, stack);
    if (nring != 3) return 0;
    uint32_t w = CT_NONE;
    for (int r = 0; r < 3; r++)
      if (ring[r] != t && ring[r] != u) w = ring[r];
    if (w == CT_NONE || dt_is_ghost(T, w) || dt_local(T, w, d) < 0 || dt_local(T, w, e) < 0) return 0;
    /* the three faces around ab inside the union must not be constraints --
     * unless the two on w are the subfaces of a facet on a flat tet w (its
     * four vertices on that facet): then the facet takes w's other two faces
     * instead, which tile the same quadrilateral (switch_flat) */
    int blocked = 0;
    for (int r = 0; r < 3; r++)
      for (int j = 0; j < 4; j++) {
        uint32_t n = dt_nbr(T, ring[r], j);
        if ((n == t || n == u || n == w) && dt_constraint(T, ring[r], j)) blocked = 1;
      }
    if (blocked) {
      int sw = switch_flat(st, w, a, b, t, u, err);
      if (sw <= 0) return sw;
    }
    old[0] = t, old[1] = u, old[2] = w, nold = 3;
    put(T, newv, c3, d, e, a);
    put(T, newv + 4, c3, d, e, b);
    nnew = 2;
  }
  uint32_t ids[3];
  char saved[CORE_ERRLEN];
  memcpy(saved, st->ctx->err, sizeof saved);
  cdt3_status r = dt_replace(T, old, nold, newv, nnew, NULL, ids);
  if (r) {
    memcpy(st->ctx->err, saved, sizeof saved);
    if (r != CDT3_ELIMIT) return 0;
    *err = r;
    return -1;
  }
  if (nnew == 3) st->n_flip23++;
  else st->n_flip32++;
  for (uint32_t k = 0; k < nnew; k++)
    for (int j = 0; j < 4; j++)
      if ((*err = ct_push2(st->ctx, stack, ids[k], (uint32_t)j))) return -1;
  return 1;
}

static cdt3_status lawson(fr_state *st, uint32_t q, int phase3) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  ct_vec stack = {0};
  /* seeds: every face of every tet around q (the link faces are where a
   * shrunk cavity left non-Delaunay faces) */
  uint32_t n = dt_vertex_star(T, q, st->tmp.a, (uint32_t)st->tmp.cap);
  if (n > st->tmp.cap) {
    if (core_grow(ctx, (void **)&st->tmp.a, &st->tmp.cap, n, sizeof(uint32_t))) return CDT3_ELIMIT;
    n = dt_vertex_star(T, q, st->tmp.a, (uint32_t)st->tmp.cap);
  }
  cdt3_status r = CDT3_OK;
  for (uint32_t k = 0; !r && k < n; k++)
    for (int j = 0; !r && j < 4; j++) r = ct_push2(ctx, &stack, st->tmp.a[k], (uint32_t)j);
  uint64_t guard = 0;
  while (!r && stack.n) {
    int i = (int)stack.a[--stack.n];
    uint32_t t = stack.a[--stack.n];
    if (dt_is_dead(T, t) || !non_delaunay(T, t, i)) continue;
    if (++guard > FLIP_LIMIT) break;
    cdt3_status err = CDT3_ELIMIT;
    int f = flip(st, t, i, &stack, phase3, &err);
    /* the flip's own status: an internal EFAIL must not turn into exit 4 */
    if (f < 0) r = err ? err : CDT3_ELIMIT;
    if (f == 0) st->n_unflippable++;
  }
  ct_vec_free(ctx, &stack);
  return r;
}

cdt3_status fr_lawson(fr_state *st, uint32_t q) { return lawson(st, q, 1); }

int fr_edge_nondelaunay(fr_state *st, uint32_t a, uint32_t b) {
  dt_tess *T = st->T;
  uint32_t t, buf[64], *ring = buf;
  int ia, ib, bad = 0;
  if (!dt_find_edge(T, a, b, &t, &ia, &ib)) return 0;
  uint32_t n = dt_edge_ring(T, t, ia, ib, buf, 64);
  if (n > 64) {
    /* out of memory: say 1, so that the caller's split (which reports the
     * error) is not skipped silently */
    if (!(ring = core_malloc(st->ctx, (size_t)n * sizeof(uint32_t)))) return 1;
    n = dt_edge_ring(T, t, ia, ib, ring, n);
  }
  for (uint32_t k = 0; k < n && !bad; k++) {
    const uint32_t *v = T->vert + 4 * (size_t)ring[k];
    for (int i = 0; i < 4 && !bad; i++) bad = v[i] != a && v[i] != b && non_delaunay(T, ring[k], i);
  }
  if (ring != buf) core_free(st->ctx, ring);
  return bad;
}

/* A non-constraint face between two finite tets that both count (keep NULL:
 * every finite tet) whose far apex lies strictly inside the near tet's
 * circumsphere (exact, ties allowed: what the verifier's D check demands). */
static int bad_face(const dt_tess *T, const uint8_t *keep, uint32_t t, int i) {
  uint32_t u = dt_nbr(T, t, i);
  if (u < t || (keep && (!keep[t] || !keep[u]))) return 0;
  return non_delaunay(T, t, i);
}

uint64_t fr_delaunay_count(fr_state *st, const uint8_t *keep, uint32_t first[3]) {
  dt_tess *T = st->T;
  uint64_t n = 0;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (dt_is_dead(T, t) || dt_is_ghost(T, t)) continue;
    for (int i = 0; i < 4; i++) {
      if (!bad_face(T, keep, t, i)) continue;
      if (!n && first)
        for (int c = 0; c < 3; c++) first[c] = T->vert[4 * (size_t)t + dt_face_vert[i][c]];
      n++;
    }
  }
  return n;
}

cdt3_status fr_delaunay_repair(fr_state *st, const uint8_t *keep) {
  dt_tess *T = st->T;
  ct_vec seeds = {0};
  cdt3_status r = CDT3_OK;
  /* collect first: the flips change T under the scan */
  for (uint32_t t = 0; !r && t < T->ntets; t++) {
    if (dt_is_dead(T, t) || dt_is_ghost(T, t)) continue;
    for (int i = 0; !r && i < 4; i++)
      if (bad_face(T, keep, t, i)) r = ct_push(st->ctx, &seeds, T->vert[4 * (size_t)t + dt_face_vert[i][0]]);
  }
  /* after facet recovery: nothing is split any more */
  for (size_t k = 0; !r && k < seeds.n; k++) r = lawson(st, seeds.a[k], 0);
  ct_vec_free(st->ctx, &seeds);
  return r;
}
