/* fr_segs.c -- subsegments during facet recovery (the ct's store): their
 * splits (the encroachment rule of REFINEREGION and the re-recovery of
 * subsegments a Steiner point destroyed), and the check for subsegments lost
 * by an insertion.
 *
 * Split points follow phase 2's rules (segrec.c): from a reference point V
 * (the point that encroaches the subsegment, or the vertex that sees a
 * missing one under the largest angle), the orthogonal projection of V, or
 * the point at V's distance from an acute nearer end (sphere rule); the
 * split parameter of fr_split_param when that lands too close to the far
 * end. Midpoints alone cascade on stacked near-parallel segments: a midpoint
 * on one segment encroaches the neighbouring one, whose midpoint is off by
 * their offset and encroaches the first one's halves, and so on down to
 * subsegments of length about spacing^2 / offset. A projection leaves V
 * outside the diametral balls of both halves (right angle at the split
 * point) and lines the Steiner points of neighbouring segments up. */
#include "fr_internal.h"

#include <math.h>
#include <string.h>

/* A rule's point may not come closer than this fraction of the subsegment
 * to its far end (phase 2's SEG_TOO_CLOSE): else the midpoint. */
#define FR_SEG_TOO_CLOSE 0.2
/* ... nor closer than this fraction to its near end (rounding). */
#define FR_SEG_MIN_T 1e-9

void fr_split_point_of(const fr_state *st, uint32_t a, uint32_t b, double p[3]) {
  uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
  const double *A = dt_point(st->T, lo), *B = dt_point(st->T, hi);
  double t = fr_split_param(a, b);
  for (int k = 0; k < 3; k++) p[k] = A[k] + t * (B[k] - A[k]);
}

static int same3(const double *p, const double *q) { return p[0] == q[0] && p[1] == q[1] && p[2] == q[2]; }

/* The point splitting subsegment A-B (ends a, b) seen from V (NULL: the
 * midpoint), into p. Floating point only chooses the point. */
static void split_point(fr_state *st, uint32_t a, uint32_t b, const double *V, double p[3]) {
  const double *A = dt_point(st->T, a), *B = dt_point(st->T, b);
  double t = 0.5;
  int rule = 2;
  double enc = 0;
  if (V)
    for (int k = 0; k < 3; k++) enc += (V[k] - A[k]) * (V[k] - B[k]);
  /* Only a V strictly inside the diametral ball steers the point: one that
   * sees the subsegment under 90 degrees or less (nearly above an end, on a
   * neighbouring level) would project next to that end, a few ulps away. */
  if (V && enc < 0) {
    double da = 0, db = 0, L = 0;
    for (int k = 0; k < 3; k++) {
      da += (V[k] - A[k]) * (V[k] - A[k]);
      db += (V[k] - B[k]) * (V[k] - B[k]);
      L += (B[k] - A[k]) * (B[k] - A[k]);
    }
    int near_a = da <= db;
    uint32_t e = near_a ? a : b;
    const double *E0 = near_a ? A : B, *F0 = near_a ? B : A;
    if (st->acute && e < st->T->ninput && e < st->pp->npoints && st->acute[e]) {
      t = sqrt(near_a ? da : db) / sqrt(L); /* on the sphere around the acute end through V */
      rule = 1;
    } else {
      double dot = 0;
      for (int k = 0; k < 3; k++) dot += (V[k] - E0[k]) * (F0[k] - E0[k]);
      t = dot / L; /* orthogonal projection of V */
      rule = 0;
    }
    /* FR_SEG_MIN_T: below it the point's rounding (relative 1e-16 of the
     * coordinates) is no longer small against its distance to the end */
    if (!(t >= FR_SEG_MIN_T) || t > 1 - FR_SEG_TOO_CLOSE) t = 0.5, rule = 2;
    for (int k = 0; k < 3; k++) p[k] = E0[k] + t * (F0[k] - E0[k]);
    if (rule != 2 && (same3(p, A) || same3(p, B))) rule = 2;
  }
  if (rule == 2) fr_split_point_of(st, a, b, p);
  if (rule == 0) st->n.split_proj++;
  else if (rule == 1) st->n.split_sphere++;
  else st->n.split_mid++;
}

/* Would p, splitting subsegment a-b, turn over a subface at a-b in one of
 * segment sg's facets? Its rounding can: three consecutive points of a
 * segment, bent by their own rounding, make a subface whose height is a few
 * ulps, and p, off the line by its rounding too, falls outside it. */
static int split_folds(const fr_state *st, uint32_t sg, uint32_t a, uint32_t b, const double p[3]) {
  const plc_prep *pp = st->pp;
  for (uint32_t k = pp->seg_fct_start[sg]; k < pp->seg_fct_start[sg + 1]; k++) {
    uint32_t f = pp->seg_fct[k];
    if (fr_surf_folds(st, f, ct_surf_dedge(&st->c->surf, f, a, b), a, b, p) ||
        fr_surf_folds(st, f, ct_surf_dedge(&st->c->surf, f, b, a), a, b, p))
      return 1;
  }
  return 0;
}

cdt3_status fr_split_subseg(fr_state *st, uint32_t i, const double *ref, uint32_t *out) {
  ct_segs *G = &st->c->segs;
  const plc_prep *pp = st->pp;
  uint32_t a = G->ab[2 * (size_t)i], b = G->ab[2 * (size_t)i + 1], sg = G->seg[i];
  uint32_t f0 = pp->seg_fct_start[sg] < pp->seg_fct_start[sg + 1] ? pp->seg_fct[pp->seg_fct_start[sg]] : 0;
  const double *A = dt_point(st->T, a), *B = dt_point(st->T, b);
  double p[3];
  split_point(st, a, b, ref, p);
  /* a point that would turn a subface over: the first of a few others near
   * the midpoint whose rounding does not (the split point is free along the
   * subsegment); if none, the error below */
  static const double alt[] = {0.5, 0.45, 0.55, 0.4, 0.6, 0.35, 0.65, 0.3, 0.7};
  for (size_t k = 0; k < sizeof alt / sizeof alt[0] && split_folds(st, sg, a, b, p); k++) {
    for (int d = 0; d < 3; d++) p[d] = A[d] + alt[k] * (B[d] - A[d]);
    st->n.split_unfold++;
  }
  if (same3(p, A) || same3(p, B)) {
    char nm[400];
    return core_error(st->ctx, CDT3_EFAIL,
                      "%s: facet recovery: subsegment %u-%u is too short to split in double precision",
                      ct_facet_name(st->c, f0, nm, sizeof nm), a + (uint32_t)pp->plc->firstnumber,
                      b + (uint32_t)pp->plc->firstnumber);
  }
  core_log(st->ctx, 2, "facets: split subsegment %u-%u of segment %u at %.17g %.17g %.17g", a, b, sg, p[0], p[1],
           p[2]);
  cdt3_status r = fr_steiner_check(st, f0);
  if (r) return r;
  /* The facet cavities of p in every facet of the segment: unmarked first,
   * so that they do not block the insertion. */
  uint32_t k0 = pp->seg_fct_start[sg], nf = pp->seg_fct_start[sg + 1] - k0;
  ct_vec *K = core_calloc(st->ctx, (size_t)nf + 1, sizeof(ct_vec));
  int *ks = core_calloc(st->ctx, (size_t)nf + 1, sizeof(int));
  if (!K || !ks) r = CDT3_ELIMIT;
  for (uint32_t k = 0; !r && k < nf; k++) {
    uint32_t f = pp->seg_fct[k0 + k];
    uint32_t seeds[2] = {ct_surf_dedge(&st->c->surf, f, a, b), ct_surf_dedge(&st->c->surf, f, b, a)};
    r = fr_surf_cavity(st, f, seeds, 2, p, &K[k], &ks[k]);
  }
  uint32_t q = CT_NONE;
  if (!r) r = fr_insert_point(st, p, st->T->vtet[a], CDT3_POINT_SEGMENT, sg, &q);
  if (r == CDT3_EFAIL) { /* name the facet, as the other messages of this phase do */
    char nm[400];
    r = core_error_prefix(st->ctx, r, ct_facet_name(st->c, f0, nm, sizeof nm));
  }
  if (!r) {
    st->n.steiner_segment++;
    ct_seg_kill(G, i);
    uint32_t h[2];
    if (!(r = ct_seg_add(st->ctx, G, a, q, sg, &h[0]))) r = ct_seg_add(st->ctx, G, q, b, sg, &h[1]);
    /* a half whose far end is no neighbour of q (i was missing) is missing */
    for (int k = 0; !r && k < 2; k++)
      if (!ct_has_edge(st->c, k ? q : a, k ? b : q)) r = ct_push(st->ctx, &st->missing, h[k]);
  }
  for (uint32_t k = 0; !r && k < nf; k++) r = fr_surf_fill(st, pp->seg_fct[k0 + k], &K[k], ks[k], q, a, b);
  for (uint32_t k = 0; K && k < nf; k++) ct_vec_free(st->ctx, &K[k]);
  core_free(st->ctx, K);
  core_free(st->ctx, ks);
  if (!r) r = fr_check_lost(st, q);
  if (!r && out) *out = q;
  return r;
}

cdt3_status fr_check_lost(fr_state *st, uint32_t q) {
  ct_segs *G = &st->c->segs;
  dt_tess *T = st->T;
  cdt3_status r = fr_fit(st);
  if (r) return r;
  /* The neighbours of q: a subsegment destroyed by the insertion had both
   * ends on the cavity's boundary, so both are neighbours of q now. */
  uint32_t n = dt_vertex_star(T, q, st->sc.tmp.a, (uint32_t)st->sc.tmp.cap);
  if (n > st->sc.tmp.cap) {
    if (core_grow(st->ctx, (void **)&st->sc.tmp.a, &st->sc.tmp.cap, n, sizeof(uint32_t))) return CDT3_ELIMIT;
    n = dt_vertex_star(T, q, st->sc.tmp.a, (uint32_t)st->sc.tmp.cap);
  }
  fr_vnew(st);
  ct_vec *nb = &st->sc.tmp2;
  nb->n = 0;
  for (uint32_t k = 0; k < n; k++)
    for (int c = 0; c < 4; c++) {
      uint32_t x = T->vert[4 * (size_t)st->sc.tmp.a[k] + c];
      if (x == DT_INF || x == q || fr_vis(st, x)) continue;
      fr_vset(st, x);
      if ((r = ct_push(st->ctx, nb, x))) return r;
    }
  for (size_t k = 0; k < nb->n; k++) {
    uint32_t x = nb->a[k];
    if (x >= G->cap_head) continue;
    for (uint32_t e = G->head[x]; e != CT_NONE; e = ct_seg_next(G, e)) {
      uint32_t j = e / 2, y = ct_seg_other(G, e);
      if (y < x || !fr_vis(st, y)) continue;
      if (!ct_has_edge(st->c, x, y) && (r = ct_push(st->ctx, &st->missing, j))) return r;
    }
  }
  return CDT3_OK;
}

/* The closed tet t (finite) meets the open segment ab, t not holding both a
 * and b. */
static int tet_meets(const dt_tess *T, const uint32_t *t, uint32_t a, uint32_t b) {
  int c = -1;
  for (int k = 0; k < 4; k++)
    if (t[k] == a || t[k] == b) c = k;
  if (c >= 0) {
    /* at the shared end: the other end is on the closed inner side of the
     * three faces through it */
    const double *o = dt_point(T, t[c] == a ? b : a);
    for (int j = 0; j < 4; j++) {
      if (j == c) continue;
      const double *q[4] = {dt_point(T, t[0]), dt_point(T, t[1]), dt_point(T, t[2]), dt_point(T, t[3])};
      q[j] = o;
      if (pred_orient3d(q[0], q[1], q[2], q[3]) < 0) return 0;
    }
    return 1;
  }
  for (int i = 0; i < 4; i++) {
    const uint8_t *fv = dt_face_vert[i];
    pred_st r;
    if (pred_segment_triangle(dt_point(T, a), dt_point(T, b), dt_point(T, t[fv[0]]), dt_point(T, t[fv[1]]),
                              dt_point(T, t[fv[2]]), &r) == PRED_ST_MEET &&
        r.seg == PRED_SEG_INTERIOR)
      return 1;
  }
  return 0;
}

/* The reference point of missing subsegment a-b: among the vertices of the
 * tets that meet the open segment, the one that sees it under the largest
 * angle (ties: the lower id). CT_NONE when no tet is found. Uses st->sc.tmp. */
static cdt3_status ref_vertex(fr_state *st, uint32_t a, uint32_t b, uint32_t *ref) {
  dt_tess *T = st->T;
  ct_vec *c = &st->sc.tmp;
  *ref = CT_NONE;
  cdt3_status r = fr_fit(st);
  if (r) return r;
  uint32_t n = dt_vertex_star(T, a, c->a, (uint32_t)c->cap);
  if (n > c->cap) {
    if (core_grow(st->ctx, (void **)&c->a, &c->cap, n, sizeof(uint32_t))) return CDT3_ELIMIT;
    n = dt_vertex_star(T, a, c->a, (uint32_t)c->cap);
  }
  /* the star stays stamped, so that it is not revisited */
  fr_tnew(st);
  c->n = 0;
  for (uint32_t k = 0; k < n; k++) {
    uint32_t t = c->a[k];
    fr_tset(st, t);
    if (!dt_is_ghost(T, t) && tet_meets(T, T->vert + 4 * (size_t)t, a, b)) c->a[c->n++] = t;
  }
  const double *A = dt_point(T, a), *B = dt_point(T, b);
  double best = 2;
  for (size_t k = 0; k < c->n && k < 65536; k++) {
    uint32_t t = c->a[k];
    const uint32_t *v = T->vert + 4 * (size_t)t;
    for (int j = 0; j < 4; j++) {
      uint32_t x = v[j];
      if (x == a || x == b || x == DT_INF) continue;
      const double *X = dt_point(T, x);
      double u[3] = {A[0] - X[0], A[1] - X[1], A[2] - X[2]}, w[3] = {B[0] - X[0], B[1] - X[1], B[2] - X[2]};
      double cs = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) /
                  (sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
      if (cs < best || (cs == best && x < *ref)) best = cs, *ref = x;
    }
    for (int i = 0; i < 4; i++) {
      uint32_t nb = dt_nbr(T, t, i);
      if (fr_tis(st, nb)) continue;
      fr_tset(st, nb);
      if (dt_is_ghost(T, nb) || !tet_meets(T, T->vert + 4 * (size_t)nb, a, b)) continue;
      if ((r = ct_push(st->ctx, c, nb))) return r;
    }
  }
  return CDT3_OK;
}

cdt3_status fr_segs_recover(fr_state *st) {
  ct_segs *G = &st->c->segs;
  cdt3_status r = CDT3_OK;
  while (!r && st->missing.n) {
    uint32_t i = st->missing.a[--st->missing.n];
    if ((G->flags[i] & CT_SEG_DEAD) || ct_has_edge(st->c, G->ab[2 * (size_t)i], G->ab[2 * (size_t)i + 1])) continue;
    st->n.seg_rerecovered++;
    uint32_t v;
    double V[3];
    r = ref_vertex(st, G->ab[2 * (size_t)i], G->ab[2 * (size_t)i + 1], &v);
    if (!r && v != CT_NONE) memcpy(V, dt_point(st->T, v), sizeof V);
    if (!r) r = fr_split_subseg(st, i, v != CT_NONE ? V : NULL, NULL);
  }
  return r;
}
