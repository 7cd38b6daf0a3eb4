/* segrec.c -- segment recovery (phase 2): a missing subsegment is split at a
 * point chosen from the vertex that sees it under the largest angle (sphere
 * rule at acute vertices, projection otherwise, midpoint as fallback), the
 * point is inserted by Bowyer-Watson, both halves are queued again, and the
 * subsegments the insertion destroyed are queued too. Before inserting, the
 * would-be cavity of each candidate point is found to count the subsegments
 * that would be missing after it (halves not yet edges, recovered
 * subsegments destroyed): all candidates together, in one growth of the
 * union of their cavities (split_costs).
 * Another rule's point (or a point shifted along the subsegment) replaces
 * the rule's only when that count is lower, since each missing subsegment
 * costs at least one more point. All geometric decisions are exact
 * predicates; only the choice of split point uses floating point. */
#include "segrec.h"
#include "predicates.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
/* Two-lane SSE2 (part of every x86-64) for conflict_mask's screen; other
 * targets, or CDT3_NO_SIMD, use the scalar loop (the same values). */
#if defined(__SSE2__) && !defined(CDT3_NO_SIMD)
#define SEG_SSE2 1
#include <emmintrin.h>
#endif

#define NONE PLC_NONE
/* The sphere rule's point may not come closer than this fraction of the
 * subsegment to its far endpoint (else: midpoint). */
#define SEG_TOO_CLOSE 0.2

/* ------------------------------------------------------------ state */

static cdt3_status push(seg_state *st, uint32_t i) {
  if (st->sub->flags[i] & (CT_SEG_QUEUED | CT_SEG_DEAD)) return CDT3_OK;
  if (core_grow(st->ctx, (void **)&st->stack, &st->cap_stack, st->nstack + 1, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  st->stack[st->nstack++] = i;
  st->sub->flags[i] |= CT_SEG_QUEUED;
  return CDT3_OK;
}

void seg_state_free(seg_state *st) {
  cdt3_ctx *ctx = st->ctx;
  if (!ctx) return;
  core_free(ctx, st->acute);
  core_free(ctx, st->vseg_start);
  core_free(ctx, st->vseg);
  core_free(ctx, st->stack);
  core_free(ctx, st->tets);
  core_free(ctx, st->cand);
  core_free(ctx, st->cav);
  core_free(ctx, st->ring);
  core_free(ctx, st->tm);
  core_free(ctx, st->vm);
  core_free(ctx, st->circ);
  memset(st, 0, sizeof *st);
}

/* The segments at each input vertex (CSR of their other endpoints), and the
 * acute vertices: two segments at the vertex meet under less than 60
 * degrees. A vertex with more than 12 segments always has such a pair (at
 * most 12 directions can be pairwise 60 degrees apart). */
static int narrow(const double *o, const double *p, const double *q) {
  double a[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  double b[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]};
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  double na = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  double nb = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  return dot > 0.5 * na * nb;
}

static cdt3_status find_acute(seg_state *st) {
  const plc_prep *pp = st->pp;
  cdt3_ctx *ctx = st->ctx;
  uint32_t n = pp->npoints;
  uint32_t *deg = st->vseg_start = core_calloc(ctx, (size_t)n + 1, sizeof(uint32_t));
  uint32_t *inc = st->vseg = core_malloc(ctx, (2 * (size_t)pp->nsegs + 1) * sizeof(uint32_t));
  st->acute = core_calloc(ctx, n ? n : 1, 1);
  if (!deg || !inc || !st->acute) return CDT3_ELIMIT;
  for (uint32_t s = 0; s < pp->nsegs; s++) deg[pp->seg[2 * s] + 1]++, deg[pp->seg[2 * s + 1] + 1]++;
  for (uint32_t v = 0; v < n; v++) deg[v + 1] += deg[v];
  for (uint32_t s = 0; s < pp->nsegs; s++)
    for (int k = 0; k < 2; k++) inc[deg[pp->seg[2 * s + k]]++] = pp->seg[2 * s + 1 - k];
  for (uint32_t v = n; v > 0; v--) deg[v] = deg[v - 1];
  deg[0] = 0;
  const double *xyz = pp->plc->xyz;
  for (uint32_t v = 0; v < n; v++) {
    uint32_t d0 = deg[v], d1 = deg[v + 1];
    if (d1 - d0 > 12) {
      st->acute[v] = 1;
      continue;
    }
    for (uint32_t i = d0; i < d1 && !st->acute[v]; i++)
      for (uint32_t j = i + 1; j < d1 && !st->acute[v]; j++)
        if (narrow(xyz + 3 * (size_t)v, xyz + 3 * (size_t)inc[i], xyz + 3 * (size_t)inc[j])) st->acute[v] = 1;
  }
  return CDT3_OK;
}

/* Is the endpoint e of a subsegment acute? Only input vertices can be (a
 * Steiner point's two subsegments are collinear). The rule is per vertex, not
 * per segment: then every split near e lies on a sphere around e, whichever
 * segment it is on, and the points of all segments at e nest on common
 * spheres. */
static int acute_end(const seg_state *st, uint32_t e) { return e < st->pp->npoints && st->acute[e]; }

/* Sorts the (shuffled) initial stack so that the shortest pops first: by
 * squared length descending, ties in stack order. The key of a length is its
 * bit pattern complemented (a non-negative double's bits ascend with it). */
static cdt3_status order_by_length(seg_state *st) {
  const double *xyz = st->dt->xyz;
  uint64_t *k = core_malloc(st->ctx, (st->nstack + 1) * sizeof *k);
  if (!k) return CDT3_ELIMIT;
  for (size_t i = 0; i < st->nstack; i++) {
    uint32_t j = st->stack[i];
    const double *a = xyz + 3 * (size_t)st->sub->ab[2 * (size_t)j], *b = xyz + 3 * (size_t)st->sub->ab[2 * (size_t)j + 1];
    double len2 = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
    uint64_t bits;
    memcpy(&bits, &len2, sizeof bits);
    k[i] = ~bits;
  }
  cdt3_status s = core_sort_records(st->ctx, st->stack, sizeof(uint32_t), st->nstack, k, NULL);
  core_free(st->ctx, k);
  return s;
}

cdt3_status seg_state_init(seg_state *st, ct *c, const seg_policy *pol) {
  memset(st, 0, sizeof *st);
  const plc_prep *pp = c->pp;
  st->ctx = c->ctx;
  st->c = c;
  st->pp = pp;
  st->dt = &c->T;
  st->sub = &c->segs;
  if (pol) st->max_steiner = pol->max_steiner;
  core_rng_seed(&st->rng, c->seed ^ 0x5e6d5e6d5e6dull);
  cdt3_status s = find_acute(st);
  /* The initial queue: shortest segments first (they need the fewest
   * points, and their points protect the longer ones), ties in a seeded
   * random order. */
  for (uint32_t i = 0; !s && i < st->sub->n; i++) s = push(st, i);
  for (size_t i = st->nstack; !s && i > 1; i--) {
    size_t j = (size_t)core_rng_below(&st->rng, i);
    uint32_t t = st->stack[i - 1];
    st->stack[i - 1] = st->stack[j], st->stack[j] = t;
  }
  if (!s) s = order_by_length(st);
  if (s) seg_state_free(st);
  return s;
}

cdt3_status seg_acute_vertices(const plc_prep *pp, uint8_t **out) {
  seg_state st;
  memset(&st, 0, sizeof st);
  st.ctx = pp->ctx;
  st.pp = pp;
  cdt3_status s = find_acute(&st);
  *out = s ? NULL : st.acute;
  if (s) core_free(pp->ctx, st.acute);
  core_free(pp->ctx, st.vseg_start);
  core_free(pp->ctx, st.vseg);
  return s;
}

/* ------------------------------------------------------------ mesh queries */

/* A cache hint: the walks below are bound by memory latency, and loads
 * requested together overlap. */
#if defined(__GNUC__) || defined(__clang__)
#define SEG_PREFETCH(p) __builtin_prefetch(p)
#else
#define SEG_PREFETCH(p) ((void)0)
#endif

/* Requests the marks and vertices of tet t's four neighbours, which the
 * growth of a cavity reads when it reaches t. */
static void prefetch_nbrs(const seg_state *st, uint32_t t) {
  const segdt *d = st->dt;
  for (int i = 0; i < 4; i++) {
    uint32_t n = segdt_adj(d, t, i);
    SEG_PREFETCH(st->tm + n);
    SEG_PREFETCH(segdt_tet(d, n));
  }
}

/* Stamps: a tet (vertex) is marked in the current epoch when its stamp
 * equals st->epoch. */
static cdt3_status stamps_fit(seg_state *st) {
  segdt *d = st->dt;
  size_t nt = segdt_ntet_slots(d), nv = (size_t)segdt_nverts(d) + 1;
  if (nt > st->cap_tm) {
    size_t old = st->cap_tm;
    if (core_grow(st->ctx, (void **)&st->tm, &st->cap_tm, nt, sizeof *st->tm)) return CDT3_ELIMIT;
    for (size_t t = old; t < st->cap_tm; t++) st->tm[t] = (struct seg_tmark){0, NONE, 0};
  }
  if (nv > st->cap_vm) {
    size_t old = st->cap_vm;
    if (core_grow(st->ctx, (void **)&st->vm, &st->cap_vm, nv, sizeof *st->vm)) return CDT3_ELIMIT;
    for (size_t v = old; v < st->cap_vm; v++) st->vm[v] = (struct seg_vmark){0, 0};
  }
  if (++st->epoch == 0) { /* wrapped: clear */
    for (size_t t = 0; t < st->cap_tm; t++) st->tm[t].stamp = 0;
    st->epoch = 1;
  }
  return CDT3_OK;
}

/* A fresh vertex epoch (vm[].stamp), cleared when it wraps. */
static void vepoch_next(seg_state *st) {
  if (++st->vepoch == 0) {
    for (size_t v = 0; v < st->cap_vm; v++) st->vm[v].stamp = 0;
    st->vepoch = 1;
  }
}

static cdt3_status tets_push(seg_state *st, uint32_t t) {
  if (st->ntets == st->cap_tets &&
      core_grow(st->ctx, (void **)&st->tets, &st->cap_tets, st->ntets + 1, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  st->tets[st->ntets++] = t;
  st->tm[t].stamp = st->epoch;
  return CDT3_OK;
}

static int corner_of(const uint32_t *t, uint32_t v) {
  for (int i = 0; i < 4; i++)
    if (t[i] == v) return i;
  return -1;
}

/* The star of v (all tets containing it, ghosts included) into st->tets, in
 * the current epoch. */
static cdt3_status star(seg_state *st, uint32_t v) {
  segdt *d = st->dt;
  st->ntets = 0;
  if (tets_push(st, segdt_vertex_tet(d, v))) return CDT3_ELIMIT;
  for (size_t k = 0; k < st->ntets; k++) {
    uint32_t t = st->tets[k];
    int c = corner_of(segdt_tet(d, t), v);
    for (int i = 0; i < 4; i++) {
      if (i == c) continue; /* the face opposite v does not contain it */
      uint32_t n = segdt_adj(d, t, i);
      if (st->tm[n].stamp != st->epoch && tets_push(st, n)) return CDT3_ELIMIT;
    }
  }
  return CDT3_OK;
}

/* Is {a, b} an edge of the tetrahedralization? Walks a's star (into
 * st->tets, in a fresh epoch) breadth-first and stops at the first tet
 * holding b (*where, when yes). Tets are looked at when queued: the queue is
 * first in, first out, so the first one queued that holds b is the first
 * one the walk would reach. */
static cdt3_status has_edge(seg_state *st, uint32_t a, uint32_t b, int *yes, uint32_t *where) {
  segdt *d = st->dt;
  *yes = 0;
  cdt3_status s = stamps_fit(st);
  if (s) return s;
  st->ntets = 0;
  uint32_t t0 = segdt_vertex_tet(d, a);
  if (corner_of(segdt_tet(d, t0), b) >= 0) {
    *yes = 1, *where = t0;
    return CDT3_OK;
  }
  if ((s = tets_push(st, t0))) return s;
  for (size_t k = 0; k < st->ntets; k++) {
    uint32_t t = st->tets[k];
    int c = corner_of(segdt_tet(d, t), a);
    for (int i = 0; i < 4; i++) {
      if (i == c) continue; /* the face opposite a does not contain it */
      uint32_t n = segdt_adj(d, t, i);
      if (st->tm[n].stamp == st->epoch) continue;
      if (corner_of(segdt_tet(d, n), b) >= 0) {
        *yes = 1, *where = n;
        return CDT3_OK;
      }
      if ((s = tets_push(st, n))) return s;
    }
  }
  return CDT3_OK;
}

/* Is subsegment j an edge of the tetrahedralization? The tet where it was
 * last found (st->sub->tet, which phase 3 reads too) answers at once when it
 * is still live and holds both ends (any such tet is a witness); else
 * has_edge, which renews it. */
static cdt3_status sub_is_edge(seg_state *st, uint32_t j, int *yes) {
  const segdt *d = st->dt;
  uint32_t a = st->sub->ab[2 * (size_t)j], b = st->sub->ab[2 * (size_t)j + 1];
  uint32_t t = st->sub->tet[j];
  if (t != NONE && t < segdt_ntet_slots(d) && segdt_tet_live(d, t)) {
    const uint32_t *v = segdt_tet(d, t);
    if (corner_of(v, a) >= 0 && corner_of(v, b) >= 0) {
      *yes = 1;
      return CDT3_OK;
    }
  }
  return has_edge(st, a, b, yes, &st->sub->tet[j]);
}

/* ------------------------------------------------------------ crossing tets */

#define XYZ(v) segdt_xyz(d, v)

/* The closed tet t (not ghost) of a's star, b not a vertex of it, meets the
 * open segment ab: b is on the closed inner side of the three faces through
 * a (the tet with that face's apex replaced by b keeps a non-negative
 * orientation). */
static int star_tet_meets(const segdt *d, const uint32_t *t, uint32_t a, uint32_t b) {
  int c = corner_of(t, a);
  for (int j = 0; j < 4; j++) {
    if (j == c) continue;
    const double *p[4] = {XYZ(t[0]), XYZ(t[1]), XYZ(t[2]), XYZ(t[3])};
    p[j] = XYZ(b);
    if (pred_orient3d(p[0], p[1], p[2], p[3]) < 0) return 0;
  }
  return 1;
}

/* Open segments ab and cd (four distinct points) cross or overlap. */
static int open_segments_meet(const double *a, const double *b, const double *c, const double *d) {
  if (pred_orient3d(a, b, c, d) != 0) return 0;
  if (pred_collinear3d(a, b, c) && pred_collinear3d(a, b, d))
    return pred_point_segment(c, a, b) == PRED_PS_INTERIOR ||
           pred_point_segment(d, a, b) == PRED_PS_INTERIOR ||
           pred_point_segment(a, c, d) == PRED_PS_INTERIOR;
  /* Coplanar, not all collinear: project along an axis that keeps the plane
   * non-degenerate and test for a proper or touching crossing. */
  for (int ax = 2; ax >= 0; ax--) {
    int u = (ax + 1) % 3, v = (ax + 2) % 3;
    double A[2] = {a[u], a[v]}, B[2] = {b[u], b[v]}, C[2] = {c[u], c[v]}, D[2] = {d[u], d[v]};
    int o1 = pred_orient2d(A, B, C), o2 = pred_orient2d(A, B, D);
    int o3 = pred_orient2d(C, D, A), o4 = pred_orient2d(C, D, B);
    if (!o1 && !o2 && !o3 && !o4) continue; /* the plane projects to a line here */
    return o1 * o2 <= 0 && o3 * o4 <= 0 && !(o1 == 0 && o2 == 0);
  }
  return 0;
}

/* The open segment ab meets the closed face of tet t opposite corner i. A
 * face through a or b meets it only in that end, or along a line in its
 * plane, which the face's edges (shared with other faces of both tets) meet
 * too: it is taken as not met without a test. */
static int face_met(const segdt *d, const uint32_t *t, int i, uint32_t a, uint32_t b) {
  static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (int c = 0; c < 3; c++)
    if (t[face[i][c]] == a || t[face[i][c]] == b) return 0;
  pred_st r;
  return pred_segment_triangle(XYZ(a), XYZ(b), XYZ(t[face[i][0]]), XYZ(t[face[i][1]]), XYZ(t[face[i][2]]), &r) ==
             PRED_ST_MEET &&
         r.seg == PRED_SEG_INTERIOR;
}

/* The signs of b against the faces through a (corner c) of finite tet t:
 * o[j] = orient3d of t with corner j replaced by b, as star_tet_meets
 * computes it, for j != c in order until the first negative one, whose
 * corner is returned (-1: none, every o[j] >= 0, t meets the open segment
 * ab). Corner skip's face is known positive (-1: none). */
static int star_tet_signs(const segdt *d, const uint32_t *t, int c, uint32_t b, int skip, int o[4]) {
  for (int j = 0; j < 4; j++) {
    if (j == c) continue;
    if (j == skip) {
      o[j] = 1;
      continue;
    }
    const double *p[4] = {XYZ(t[0]), XYZ(t[1]), XYZ(t[2]), XYZ(t[3])};
    p[j] = XYZ(b);
    if ((o[j] = pred_orient3d(p[0], p[1], p[2], p[3])) < 0) return j;
  }
  return -1;
}

/* The tets of a's star (st->tets, stamped) that star_tet_meets accepts,
 * moved to the front of st->tets in star order; their number, or SIZE_MAX
 * when the walk gives up (the caller tests the whole star). A tet meets ab
 * exactly when the direction b - a lies in its closed cone at a; the finite
 * tets' cones tile the directions into the hull at a. A walk from a star tet
 * across a face through a that has b strictly on its far side reaches a
 * cone holding the direction (at most one step per star tet, else it gives
 * up; a ghost ends it too). The other cones holding it hold the same
 * lowest-dimensional cell of that tiling (a sector of a face through a, or
 * an edge's ray), and are reached from the first across faces through that
 * cell, on whose plane b lies (sign 0). Crossing a face from a tet where b
 * is strictly on its far side, b is strictly on the near side of it in the
 * next tet (exact signs), so that face is not tested again. */
static size_t star_entered(seg_state *st, uint32_t a, uint32_t b) {
  const segdt *d = st->dt;
  uint32_t inf = segdt_inf(d), t = NONE;
  size_t ns = st->ntets;
  for (size_t k = 0; k < ns && t == NONE; k++)
    if (corner_of(segdt_tet(d, st->tets[k]), inf) < 0) t = st->tets[k];
  if (t == NONE) return SIZE_MAX;
  int o[4], skip = -1;
  for (size_t step = 0;; step++) {
    if (step > ns) return SIZE_MAX;
    const uint32_t *tv = segdt_tet(d, t);
    int c = corner_of(tv, a), j = star_tet_signs(d, tv, c, b, skip, o);
    if (j < 0) break;
    uint32_t nx = segdt_adj_corner(d, t, j);
    t = nx >> 2, skip = (int)(nx & 3);
    if (corner_of(segdt_tet(d, t), inf) >= 0) return SIZE_MAX;
  }
  /* t meets ab; the others through faces of sign 0 (a handful). */
  enum { KMAX = 64 };
  uint32_t keep[KMAX];
  size_t nk = 0;
  keep[nk++] = t;
  for (size_t q = 0; q < nk; q++) {
    const uint32_t *tv = segdt_tet(d, keep[q]);
    int c = corner_of(tv, a);
    /* the first one's signs are the walk's (its skipped face positive) */
    if (q > 0 && star_tet_signs(d, tv, c, b, -1, o) >= 0) return SIZE_MAX; /* cannot happen: see above */
    for (int j = 0; j < 4; j++) {
      if (j == c || o[j] != 0) continue;
      uint32_t u = segdt_adj(d, keep[q], j);
      int seen = corner_of(segdt_tet(d, u), inf) >= 0;
      for (size_t r = 0; r < nk && !seen; r++) seen = keep[r] == u;
      if (seen) continue;
      if (nk == KMAX) return SIZE_MAX;
      keep[nk++] = u;
    }
  }
  if (nk == 1) {
    st->tets[0] = t;
    return 1;
  }
  size_t n = 0;
  for (size_t k = 0; k < ns; k++)
    for (size_t r = 0; r < nk; r++)
      if (keep[r] == st->tets[k]) {
        st->tets[n++] = st->tets[k];
        break;
      }
  return n;
}

/* The tets meeting the open segment ab (ab not an edge), into st->tets: the
 * tets of a's star that it enters, then every tet across a face that it
 * meets from a tet found. That finds them all: a finite tet m outside a's
 * star that the segment meets is first touched at a point x of its boundary
 * (a is not in m); the finite tets holding x are connected through faces
 * holding x, which the segment meets, and one of them holds points of the
 * segment before x; by induction on that first touch, m is reached. So a
 * face is tested only from a tet found, once (its other side is then found
 * or never visited). */
static cdt3_status crossing_tets(seg_state *st, uint32_t a, uint32_t b) {
  segdt *d = st->dt;
  uint32_t inf = segdt_inf(d);
  cdt3_status s = stamps_fit(st);
  if (!s) s = star(st, a);
  if (s) return s;
  /* Keep the tets of a's star that the segment enters, in star order (the
   * star stays stamped, so it is not revisited). */
  size_t n = star_entered(st, a, b);
  if (n == SIZE_MAX) { /* the walk gave up: test every tet of the star */
    n = 0;
    for (size_t k = 0; k < st->ntets; k++) {
      const uint32_t *t = segdt_tet(d, st->tets[k]);
      if (corner_of(t, inf) < 0 && star_tet_meets(d, t, a, b)) st->tets[n++] = st->tets[k];
    }
  }
  st->ntets = n;
  for (size_t k = 0; k < st->ntets; k++) {
    uint32_t t = st->tets[k];
    const uint32_t *tv = segdt_tet(d, t);
    for (int i = 0; i < 4; i++) {
      uint32_t nb = segdt_adj(d, t, i);
      if (st->tm[nb].stamp == st->epoch || corner_of(segdt_tet(d, nb), inf) >= 0 || !face_met(d, tv, i, a, b)) continue;
      if (tets_push(st, nb)) return CDT3_ELIMIT;
    }
  }
  return CDT3_OK;
}

/* ------------------------------------------------------------ split point choice */

/* p (to be vertex pid) is (perturbed-)inside the circumsphere of tet t, as
 * Bowyer-Watson will decide it: ties broken by the points' ranks (dt_rank,
 * delaunay.h), so a cavity predicted here is the insertion's, connected. */
static int in_conflict(const segdt *d, const uint32_t *t, const double *p, uint32_t pid) {
  uint32_t r0 = dt_rank(d, t[0]), r1 = dt_rank(d, t[1]), r2 = dt_rank(d, t[2]), rp = dt_rank(d, pid);
  if (t[3] == segdt_inf(d))
    return pred_ghost_conflict_sos(NULL, XYZ(t[0]), XYZ(t[1]), XYZ(t[2]), p, r0, r1, r2, rp) > 0;
  return pred_insphere_sos(XYZ(t[0]), XYZ(t[1]), XYZ(t[2]), XYZ(t[3]), p, r0, r1, r2, dt_rank(d, t[3]), rp) > 0;
}

static cdt3_status cav_push(seg_state *st, uint32_t t) {
  if (st->ncav == st->cap_cav && core_grow(st->ctx, (void **)&st->cav, &st->cap_cav, st->ncav + 1, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  st->cav[st->ncav++] = t;
  st->tm[t].stamp = st->epoch;
  return CDT3_OK;
}

/* The candidates of one split (recover_one): at most SEG_NCAND points. */
#define SEG_NCAND 15

/* Lanes of the screen: SEG_NCAND rounded up to pairs. */
#define SEG_NLANE 16

/* The candidates of one split_costs call, one array per axis, so that the
 * arithmetic of conflict_mask runs over consecutive memory for all of them
 * at once: their coordinates, and for conflict_mask's screen their
 * differences z = p - C from the centre C of their bounding box, |z|^2 as
 * rounded (z2), and rz >= every sqrt(z2) as rounded. Lanes outside the
 * call's candidates hold zeros. */
typedef struct cand_xyz {
  double x[SEG_NCAND], y[SEG_NCAND], z[SEG_NCAND];
  _Alignas(16) double zx[SEG_NLANE];
  _Alignas(16) double zy[SEG_NLANE];
  _Alignas(16) double zz[SEG_NLANE];
  _Alignas(16) double z2[SEG_NLANE];
  double C[3], rz;
} cand_xyz;

static void cand_xyz_fill(cand_xyz *cx, const double (*cand)[3], int from, int to) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; k++) lo[k] = hi[k] = cand[from][k];
  for (int c = from; c < to; c++) {
    cx->x[c] = cand[c][0], cx->y[c] = cand[c][1], cx->z[c] = cand[c][2];
    for (int k = 0; k < 3; k++) {
      if (cand[c][k] < lo[k]) lo[k] = cand[c][k];
      if (cand[c][k] > hi[k]) hi[k] = cand[c][k];
    }
  }
  for (int k = 0; k < 3; k++) cx->C[k] = 0.5 * lo[k] + 0.5 * hi[k];
  cx->rz = 0;
  for (int c = 0; c < SEG_NLANE; c++) {
    cx->zx[c] = cx->zy[c] = cx->zz[c] = cx->z2[c] = 0;
    if (c < from || c >= to) continue;
    double z0 = cand[c][0] - cx->C[0], z1 = cand[c][1] - cx->C[1], z2 = cand[c][2] - cx->C[2];
    cx->zx[c] = z0, cx->zy[c] = z1, cx->zz[c] = z2;
    cx->z2[c] = (z0 * z0 + z1 * z1) + z2 * z2;
    double r = sqrt(cx->z2[c]);
    if (!(r <= cx->rz)) cx->rz = r; /* a NaN stays: then the screen decides nothing */
  }
}

/* What conflict_mask needs of finite tet v[0..3] (its vertices in slot
 * order): the circumcentre o relative to the first vertex A = v[0], its norm
 * lo and the factor cc = 1e-10 times the condition; cc = 0 for ghosts and
 * slivers, whose candidates all go to in_conflict. A function of v alone
 * (the coordinates of a vertex never change), so an entry whose v is the
 * slot's current vertices holds that tet's values, whenever it was made. */
struct seg_circ {
  uint32_t v[4];
  double o[3], lo, cc;
};

static void circ_of(const segdt *d, uint32_t t, struct seg_circ *r) {
  const uint32_t *tv = segdt_tet(d, t);
  memcpy(r->v, tv, sizeof r->v);
  r->cc = 0;
  if (tv[3] == segdt_inf(d)) return;
  const double *A = XYZ(tv[0]), *B = XYZ(tv[1]), *C = XYZ(tv[2]), *D = XYZ(tv[3]);
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; k++) u[k] = B[k] - A[k], v[k] = C[k] - A[k], w[k] = D[k] - A[k];
  double vw[3] = {v[1] * w[2] - v[2] * w[1], v[2] * w[0] - v[0] * w[2], v[0] * w[1] - v[1] * w[0]};
  double wu[3] = {w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2], w[0] * u[1] - w[1] * u[0]};
  double uv[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  double det = u[0] * vw[0] + u[1] * vw[1] + u[2] * vw[2];
  double lu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], lv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2],
         lw = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  double K = sqrt(lu * lv * lw);
  if (!(fabs(det) > 1e-6 * K)) return;
  double cond = K / fabs(det);
  for (int k = 0; k < 3; k++) r->o[k] = (lu * vw[k] + lv * wu[k] + lw * uv[k]) / (2 * det);
  r->lo = sqrt(r->o[0] * r->o[0] + r->o[1] * r->o[1] + r->o[2] * r->o[2]);
  r->cc = 1e-10 * cond; /* > 0: cond >= 1 (Hadamard) and finite */
}

/* Tet t's entry of the circumsphere cache (st->circ), made when missing or
 * stale. Slot t owns entry tm[t].circ (NONE: none yet), so the cache holds at
 * most one entry per slot and a slot reused for another tet overwrites its
 * own; the entry is current when its vertices are the slot's. */
static cdt3_status circ_get(seg_state *st, uint32_t t, const struct seg_circ **out) {
  const segdt *d = st->dt;
  const uint32_t *tv = segdt_tet(d, t);
  uint32_t j = st->tm[t].circ;
  if (j != NONE) {
    struct seg_circ *r = st->circ + j;
    if (r->v[0] != tv[0] || r->v[1] != tv[1] || r->v[2] != tv[2] || r->v[3] != tv[3]) circ_of(d, t, r);
    *out = r;
    return CDT3_OK;
  }
  if (st->ncirc == st->cap_circ &&
      core_grow(st->ctx, (void **)&st->circ, &st->cap_circ, st->ncirc + 1, sizeof *st->circ))
    return CDT3_ELIMIT;
  st->tm[t].circ = (uint32_t)st->ncirc;
  struct seg_circ *r = st->circ + st->ncirc++;
  circ_of(d, t, r);
  *out = r;
  return CDT3_OK;
}

/* The filter of conflict_mask for candidate c of finite tet tv (circumsphere
 * r, first vertex A): 1 or 0 when it decides, -1 when in_conflict must. */
static int lane_filter(const struct seg_circ *r, const double *A, const cand_xyz *cx, int c) {
  double q0 = cx->x[c] - A[0], q1 = cx->y[c] - A[1], q2 = cx->z[c] - A[2];
  double qq = q0 * q0 + q1 * q1 + q2 * q2;
  double delta = qq - 2 * (q0 * r->o[0] + q1 * r->o[1] + q2 * r->o[2]);
  double tol = r->cc * (qq + 2 * sqrt(qq) * r->lo);
  return delta < -tol ? 1 : delta > tol ? 0 : -1;
}

/* The lanes of [from, to) that lane_filter decides, without it: *in those it
 * answers 1 for, *out those it answers 0 for; the others (neither bit) are
 * left to it. With g = C - A, kappa = |g|^2 - 2 g.o and h = g - o,
 *     Delta = |p - A|^2 - 2 (p - A).o = kappa + 2 z.h + |z|^2
 * (p = C + z): per lane one dot product instead of two and a square root.
 * Bound (standard model, u = 2^-53, every operation as written, no FMA):
 * let M >= |g| + |z| >= |p - A| (real norms) and S = M^2 + 2 M lo. The
 * value here is within 8.1 u S of the exact Delta of the stored p, A, o;
 * lane_filter's delta within 6.1 u S (gamma_6 terms, |o| <= lo (1 + 3u));
 * its tol is at most cc S (1 + 8u). T below is at least (cc + 64u) S as
 * rounded, more than tol plus both errors (cc < 1e-3), so a value below -T
 * puts lane_filter's delta below -tol, and one above T above tol: the bit
 * lane_filter would give, whatever it would compute. M: the rounded |g| and
 * rz are within 4u of the real norms, and (|g| + rz)(1 + 2^-40) is more.
 * Underflow costs at most 2^-1074 per operation, far below the 2^-40 T of
 * slack while T > 2^-800; T < 2^800 keeps every intermediate (at most about
 * S) finite; NaN or infinity decides nothing. */
static void lane_screen(const struct seg_circ *r, const double *A, const cand_xyz *cx, int from, int to,
                        uint32_t *in, uint32_t *out) {
  double g0 = cx->C[0] - A[0], g1 = cx->C[1] - A[1], g2 = cx->C[2] - A[2];
  double o0 = r->o[0], o1 = r->o[1], o2 = r->o[2];
  double gg = (g0 * g0 + g1 * g1) + g2 * g2, go = (g0 * o0 + g1 * o1) + g2 * o2;
  double kappa = gg - 2 * go, h0 = g0 - o0, h1 = g1 - o1, h2 = g2 - o2;
  double M = (sqrt(gg) + cx->rz) * (1 + 0x1p-40);
  double T = ((r->cc + 0x1p-47) * (M * M + 2 * M * r->lo)) * (1 + 0x1p-40);
  *in = *out = 0;
  if (!(T > 0x1p-800 && T < 0x1p800)) return;
  uint32_t mi = 0, mo = 0;
#ifdef SEG_SSE2
  const __m128d K = _mm_set1_pd(kappa), H0 = _mm_set1_pd(h0), H1 = _mm_set1_pd(h1), H2 = _mm_set1_pd(h2);
  const __m128d Tp = _mm_set1_pd(T), Tm = _mm_set1_pd(-T);
  for (int c = from & ~1; c < to; c += 2) { /* each lane the scalar loop's operations */
    __m128d zh = _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_load_pd(cx->zx + c), H0), _mm_mul_pd(_mm_load_pd(cx->zy + c), H1)),
                            _mm_mul_pd(_mm_load_pd(cx->zz + c), H2));
    __m128d v = _mm_add_pd(K, _mm_add_pd(_mm_add_pd(zh, zh), _mm_load_pd(cx->z2 + c)));
    mi |= (uint32_t)_mm_movemask_pd(_mm_cmplt_pd(v, Tm)) << c;
    mo |= (uint32_t)_mm_movemask_pd(_mm_cmpgt_pd(v, Tp)) << c;
  }
#else
  for (int c = from; c < to; c++) {
    double zh = (cx->zx[c] * h0 + cx->zy[c] * h1) + cx->zz[c] * h2;
    double v = kappa + ((zh + zh) + cx->z2[c]);
    mi |= (uint32_t)(v < -T) << c;
    mo |= (uint32_t)(v > T) << c;
  }
#endif
  uint32_t lanes = (uint32_t)((1u << to) - (1u << from));
  *in = mi & lanes, *out = mo & lanes;
}

/* Bit c set when candidate cand[c], c in [from, to), (to be vertex pid) is
 * (perturbed-)inside the circumsphere of tet t, as in_conflict decides it
 * (cx: the same candidates by axis, cand_xyz_fill).
 * Finite tets: the circumcentre o of t in floating point, relative to its
 * first vertex A, and for each candidate q = p - A,
 *     delta = |q|^2 - 2 q.(o - A)  =  |p - o|^2 - r^2;
 * the sign of delta decides unless |delta| is within a bound of its rounding
 * error (relative error of o a few ulps times the condition |u||v||w| / |det|
 * of the edge vectors, with a wide safety factor), and slivers (det below
 * 1e-6 of that product) go to in_conflict whole. Ghost tets: in_conflict.
 * The answers are in_conflict's wherever the bound holds; they only steer the
 * choice of a split point. That filter (lane_filter) runs only on the lanes
 * that lane_screen, which gives its answers where it decides, leaves. */
static cdt3_status conflict_mask(seg_state *st, uint32_t t, const double (*cand)[3], const cand_xyz *cx,
                                 int from, int to, uint32_t pid, uint32_t *out) {
  const segdt *d = st->dt;
  const uint32_t *tv = segdt_tet(d, t);
  const struct seg_circ *r;
  if (circ_get(st, t, &r)) return CDT3_ELIMIT;
  uint32_t mask = 0;
  if (r->cc > 0) {
    const double *A = XYZ(tv[0]);
    uint32_t in, no;
    lane_screen(r, A, cx, from, to, &in, &no);
#if CDT3_CHECKS
    for (int c = from; c < to; c++)
      if ((in >> c & 1 && lane_filter(r, A, cx, c) != 1) || (no >> c & 1 && lane_filter(r, A, cx, c) != 0))
        return core_error(st->ctx, CDT3_EFAIL, "segment recovery: conflict screen disagrees with its filter "
                          "(internal error)");
#endif
    mask = in;
    uint32_t left = (uint32_t)((1u << to) - (1u << from)) & ~(in | no);
    for (; left; left &= left - 1) {
      int c = __builtin_ctz(left);
      int f = lane_filter(r, A, cx, c);
      if (f == 1 || (f < 0 && in_conflict(d, tv, cand[c], pid))) mask |= 1u << c;
    }
  } else {
    for (int c = from; c < to; c++)
      if (in_conflict(d, tv, cand[c], pid)) mask |= 1u << c;
  }
  *out = mask;
  return CDT3_OK;
}

/* The candidate masks of the tets around the edge (corners ia, ib of tet t),
 * ANDed into *all and ORed into *any (a tet outside the current epoch counts
 * as 0). Stops early once *all is 0, unless want_any. */
static void ring_masks(const seg_state *st, uint32_t t, int ia, int ib, int want_any, uint32_t *all,
                       uint32_t *any) {
  const segdt *d = st->dt;
  const uint32_t *tv = segdt_tet(d, t);
  uint32_t a = tv[ia], b = tv[ib], cur = t;
  int k = 0;
  while (k == ia || k == ib) k++;
  for (uint32_t n = 0; n <= segdt_ntet_slots(d); n++) {
    uint32_t mk = st->tm[cur].stamp == st->epoch ? st->tm[cur].mask : 0;
    *all &= mk, *any |= mk;
    if (!*all && !want_any) return;
    /* cross the face opposite k (it holds a and b); in the next tet, cross
     * the face opposite the vertex it did not share with cur */
    uint32_t nx = segdt_adj_corner(d, cur, k), u = nx >> 2;
    int j = (int)(nx & 3), ua = corner_of(segdt_tet(d, u), a), ub = corner_of(segdt_tet(d, u), b);
    k = 0;
    while (k == j || k == ua || k == ub) k++;
    cur = u;
    if (cur == t) return;
  }
  *all = 0; /* not a ring: never loop forever */
}

/* Subsegment j (ends x < y) in the costs of the candidates of every (bits of
 * split_costs' masks): cnt[c] when every tet around it has bit c (the
 * insertion of cand[c] removes it), enc[c] (want_enc) when some has and
 * cand[c] is strictly inside its diametral ball. Finds j's edge with
 * ct_seg_edge, which renews j's hint when stale. */
static void subseg_costs(seg_state *st, uint32_t j, uint32_t x, uint32_t y, const double (*cand)[3], uint32_t every,
                         int want_enc, uint32_t *cnt, uint32_t *enc) {
  const segdt *d = st->dt;
  uint32_t w;
  int ia, ib;
  if (!ct_seg_edge(st->c, j, &w, &ia, &ib)) return; /* no edge: in no tet of the union */
  uint32_t all = every, any = 0;
  ring_masks(st, w, ia, ib, want_enc, &all, &any);
  const double *X = XYZ(x), *Y = XYZ(y);
  for (uint32_t m = every; m; m &= m - 1) {
    int c = __builtin_ctz(m);
    if (all >> c & 1) {
      cnt[c]++; /* removed by the insertion */
    } else if (want_enc && (any >> c & 1)) {
      const double *p = cand[c];
      double dot = 0;
      for (int q = 0; q < 3; q++) dot += (p[q] - X[q]) * (p[q] - Y[q]);
      if (dot < 0) enc[c]++; /* strictly inside its diametral ball: a later split nearby may remove it */
    }
  }
}

/* The cost of splitting live subsegment i at each candidate cand[c], c in
 * [0, m), in subsegments that will be missing afterwards (each needs at
 * least one more point): cnt[c] counts the halves whose far end is not a
 * vertex of the candidate's cavity (the new tets join it to the cavity's
 * vertices only) and the other live subsegments that its insertion removes
 * (every tet around them is in the cavity); enc[c] (when want_enc) the
 * surviving edges of the cavity among the subsegments whose diametral ball
 * holds the candidate strictly. One pass for all candidates: the union of
 * their cavities is grown from the crossing tets of i (st->tets), every tet
 * met gets the mask of the candidates it conflicts with (conflict_mask), and
 * a candidate's cavity is the tets with its bit (a Delaunay cavity is
 * connected and holds the crossing tets whose closure holds the point, so
 * the union's growth reaches all of it, and a candidate's costs do not
 * depend on the others). The costs of candidates 1.. are only wanted when
 * candidate 0's leave room (cnt[0] > 0, or enc[0] > 0 with nprim > 1: the
 * condition of recover_one); else they are left incomplete. Subsegments are
 * looked at (ct_seg_edge, which renews stale hints) exactly when both ends
 * are vertices of candidate 0's cavity, or of the union of the others' when
 * those are wanted. Only steers the choice of a split point: whatever it
 * says, the insertion itself rechecks every subsegment. */
static cdt3_status split_costs(seg_state *st, uint32_t i, const double (*cand)[3], int m, int nprim,
                               int want_enc, uint32_t *cnt, uint32_t *enc) {
  segdt *d = st->dt;
  uint32_t pid = segdt_nverts(d), inf = segdt_inf(d);
  for (int c = 0; c < m; c++) cnt[c] = enc[c] = 0;
  cdt3_status s = stamps_fit(st);
  if (s) return s;
  cand_xyz cx;
  cand_xyz_fill(&cx, cand, 0, m);
  st->ncav = 0;
  for (size_t k = 0; !s && k < st->ntets; k++) {
    uint32_t t = st->tets[k];
    uint32_t mk;
    if ((s = conflict_mask(st, t, cand, &cx, 0, m, pid, &mk))) break;
    st->tm[t].stamp = st->epoch, st->tm[t].mask = (uint16_t)mk;
    if (mk) s = cav_push(st, t);
  }
  for (size_t k = 0; !s && k < st->ncav; k++) {
    if (k + 1 < st->ncav) prefetch_nbrs(st, st->cav[k + 1]);
    for (int f = 0; !s && f < 4; f++) {
      uint32_t n = segdt_adj(d, st->cav[k], f);
      if (st->tm[n].stamp == st->epoch) continue;
      uint32_t mk;
      if ((s = conflict_mask(st, n, cand, &cx, 0, m, pid, &mk))) break;
      st->tm[n].stamp = st->epoch, st->tm[n].mask = (uint16_t)mk;
      if (mk) s = cav_push(st, n);
    }
  }
  if (s) return s;
  /* The halves: is an end of i a vertex of the candidate's cavity? */
  uint32_t a = st->sub->ab[2 * (size_t)i], b = st->sub->ab[2 * (size_t)i + 1], va = 0, vb = 0;
  for (size_t k = 0; k < st->ncav; k++) {
    const uint32_t *t = segdt_tet(d, st->cav[k]);
    uint32_t mk = st->tm[st->cav[k]].mask;
    for (int c = 0; c < 4; c++) {
      if (t[c] == a) va |= mk;
      if (t[c] == b) vb |= mk;
    }
  }
  for (int c = 0; c < m; c++) cnt[c] = !(va >> c & 1) + !(vb >> c & 1);
  /* Every subsegment that is an edge of a tet of the union: both ends are
   * vertices of the union (listed once each in st->cand, marked in vm,
   * their masks the candidates whose cavity they are vertices of), and some tet
   * around it is in the union (else its masks are 0 and it counts nothing).
   * Each is taken from its lower end, around its edge from the tet
   * ct_seg_edge finds (its hint, or a star walk when that is gone). One
   * whose ends are not both vertices of candidate c's cavity counts nothing
   * for c. */
  uint32_t all = (uint32_t)((1u << m) - 1), rest = all & ~1u;
  vepoch_next(st);
  st->ncand = 0;
  for (size_t k = 0; !s && k < st->ncav; k++) {
    const uint32_t *t = segdt_tet(d, st->cav[k]);
    uint16_t mk = st->tm[st->cav[k]].mask;
    for (int ix = 0; !s && ix < 4; ix++) {
      uint32_t x = t[ix];
      if (x == inf) continue;
      if (st->vm[x].stamp == st->vepoch) {
        st->vm[x].mask |= mk;
        continue;
      }
      st->vm[x].stamp = st->vepoch, st->vm[x].mask = mk;
      if ((s = core_grow(st->ctx, (void **)&st->cand, &st->cap_cand, st->ncand + 1, sizeof(uint32_t)))) break;
      st->cand[st->ncand++] = x;
    }
  }
  /* Candidate 0's subsegments first (with every candidate's costs), then,
   * when the others are wanted, the rest of theirs. */
  for (int pass = 0; !s && pass < 2; pass++) {
    if (pass == 1 && !(m > 1 && (cnt[0] || (want_enc && enc[0] && 1 < nprim)))) break;
    for (size_t k = 0; k < st->ncand; k++) {
      uint32_t x = st->cand[k];
      for (uint32_t h = ct_seg_first(st->sub, x); h != NONE; h = ct_seg_next(st->sub, h)) {
        uint32_t j = h / 2, y = ct_seg_other(st->sub, h);
        if (y < x || j == i || st->vm[y].stamp != st->vepoch) continue;
        int on0 = st->vm[x].mask & st->vm[y].mask & 1;
        if (pass == 0 ? !on0 : on0 || !(st->vm[x].mask & rest) || !(st->vm[y].mask & rest)) continue;
        subseg_costs(st, j, x, y, cand, pass == 0 ? all : rest, want_enc, cnt, enc);
      }
    }
  }
  return s;
}

/* ------------------------------------------------------------ splitting */

static const char *vname(const seg_state *st, uint32_t v, char *buf, size_t n) {
  uint32_t base = (uint32_t)st->pp->plc->firstnumber;
  if (v < st->pp->npoints)
    snprintf(buf, n, "point %u", v + base);
  else
    snprintf(buf, n, "Steiner point %u", v + base);
  return buf;
}

static cdt3_status seg_fail(const seg_state *st, uint32_t i, const char *what, uint32_t v) {
  char w[300], n1[64], n2[64], n3[64];
  uint32_t s = st->sub->seg[i];
  plc_where(st->pp->plc, st->pp->seg_line[s], w, sizeof w);
  return core_error(st->ctx, CDT3_EFAIL, "%s: segment recovery: subsegment %s-%s: %s%s%s", w,
                    vname(st, st->sub->ab[2 * (size_t)i], n1, sizeof n1),
                    vname(st, st->sub->ab[2 * (size_t)i + 1], n2, sizeof n2), what,
                    v != NONE ? " " : "", v != NONE ? vname(st, v, n3, sizeof n3) : "");
}

static int same_point(const double *p, const double *q) {
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

/* Inserts p as a split point of live subsegment i (endpoints a, b), starting
 * the point search at tet hint. */
static cdt3_status split_at(seg_state *st, uint32_t i, const double *p, uint32_t hint,
                            uint32_t *out) {
  segdt *d = st->dt;
  uint32_t a = st->sub->ab[2 * (size_t)i], b = st->sub->ab[2 * (size_t)i + 1], sg = st->sub->seg[i];
  if (same_point(p, XYZ(a)) || same_point(p, XYZ(b)))
    return seg_fail(st, i, "too short to split in double precision", NONE);
  if (st->max_steiner && st->nsteiner >= st->max_steiner) {
    char w[300];
    return core_error(st->ctx, CDT3_ELIMIT,
                      "%s: segment recovery needs more than %llu Steiner points (--max-steiner)",
                      plc_where(st->pp->plc, 0, w, sizeof w), (unsigned long long)st->max_steiner);
  }
  uint32_t q = NONE;
  cdt3_status s = segdt_insert(d, p, hint, &q);
  if (s == CDT3_EFAIL && q != NONE) /* the point rounds onto a vertex: name the subsegment */
    return seg_fail(st, i, "its split point coincides with", q);
  if (s) return s;
  st->nsteiner++;
  if ((s = ct_set_prov(st->c, q, CDT3_POINT_SEGMENT, sg))) return s;
  /* The facets of the segment get the point on their constrained edge. */
  for (uint32_t k = st->pp->seg_fct_start[sg]; k < st->pp->seg_fct_start[sg + 1]; k++) {
    if ((s = fct_set_split_edge(st->c->fs, st->pp->seg_fct[k], a, b, q, XYZ(q)))) return s;
  }
  uint32_t h1, h2;
  ct_seg_kill(st->sub, i);
  if ((s = ct_seg_add(st->ctx, st->sub, a, q, sg, &h1)) || (s = ct_seg_add(st->ctx, st->sub, q, b, sg, &h2)) ||
      (s = push(st, h1)) || (s = push(st, h2)))
    return s;
  /* Subsegments destroyed by the insertion had both ends on the cavity's
   * boundary, so both ends are neighbours of q now. */
  if ((s = stamps_fit(st)) || (s = star(st, q))) return s;
  uint32_t inf = segdt_inf(d);
  vepoch_next(st);
  st->ncand = 0;
  for (size_t k = 0; k < st->ntets; k++) {
    const uint32_t *t = segdt_tet(d, st->tets[k]);
    for (int c = 0; c < 4; c++) {
      uint32_t x = t[c];
      if (x == inf || x == q || st->vm[x].stamp == st->vepoch) continue;
      st->vm[x].stamp = st->vepoch;
      if (core_grow(st->ctx, (void **)&st->cand, &st->cap_cand, st->ncand + 1, sizeof(uint32_t)))
        return CDT3_ELIMIT;
      st->cand[st->ncand++] = x;
    }
  }
  for (size_t k = 0; !s && k < st->ncand; k++) {
    uint32_t x = st->cand[k];
    for (uint32_t e = ct_seg_first(st->sub, x); !s && e != NONE; e = ct_seg_next(st->sub, e)) {
      uint32_t j = e / 2, y = ct_seg_other(st->sub, e);
      /* each pair once; both ends must neighbour q */
      if (y < x || st->vm[y].stamp != st->vepoch || (st->sub->flags[j] & (CT_SEG_DEAD | CT_SEG_QUEUED)))
        continue;
      int yes;
      s = sub_is_edge(st, j, &yes);
      if (!s && !yes) {
        st->rechecked++;
        s = push(st, j);
      }
    }
  }
  if (!s && out) *out = q;
  return s;
}

cdt3_status seg_split(seg_state *st, uint32_t i, const double *p, uint32_t *v) {
  segdt *d = st->dt;
  double mid[3];
  if (!p) {
    const double *A = XYZ(st->sub->ab[2 * (size_t)i]), *B = XYZ(st->sub->ab[2 * (size_t)i + 1]);
    for (int k = 0; k < 3; k++) mid[k] = A[k] + 0.5 * (B[k] - A[k]);
    p = mid;
    st->rule[SEG_RULE_MIDPOINT]++;
  }
  return split_at(st, i, p, segdt_vertex_tet(d, st->sub->ab[2 * (size_t)i]), v);
}

/* Recovers subsegment i (popped from the queue). */
static cdt3_status recover_one(seg_state *st, uint32_t i, int first_pass) {
  segdt *d = st->dt;
  uint32_t a = st->sub->ab[2 * (size_t)i], b = st->sub->ab[2 * (size_t)i + 1];
  int yes;
  cdt3_status s = sub_is_edge(st, i, &yes);
  if (s || yes) return s;
  if (first_pass) st->missing_initially++;
  if ((s = crossing_tets(st, a, b))) return s;
  if (!st->ntets) return seg_fail(st, i, "missing but crossed by nothing (internal error)", NONE);
  const double *A = XYZ(a), *B = XYZ(b);
  uint32_t inf = segdt_inf(d), ref = NONE;
  double best = 2;
  /* Each vertex once (vm stamps): a repeat would decide nothing new. */
  vepoch_next(st);
  for (size_t k = 0; k < st->ntets; k++) {
    const uint32_t *t = segdt_tet(d, st->tets[k]);
    for (int c = 0; c < 4; c++) {
      uint32_t v = t[c];
      if (v == a || v == b || v == inf || st->vm[v].stamp == st->vepoch) continue;
      st->vm[v].stamp = st->vepoch;
      const double *V = XYZ(v);
      if (pred_point_segment(V, A, B) == PRED_PS_INTERIOR)
        return seg_fail(st, i, "passes through", v);
      double x[3] = {A[0] - V[0], A[1] - V[1], A[2] - V[2]}, y[3] = {B[0] - V[0], B[1] - V[1], B[2] - V[2]};
      double cs = (x[0] * y[0] + x[1] * y[1] + x[2] * y[2]) /
                  (sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) * sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]));
      if (cs < best || (cs == best && v < ref)) best = cs, ref = v; /* largest angle */
    }
    /* A crossed edge that is a subsegment: two segments meet. */
    static const int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (int e = 0; e < 6; e++) {
      uint32_t u = t[E[e][0]], w = t[E[e][1]];
      if (u == inf || w == inf || u == a || u == b || w == a || w == b) continue;
      if (ct_seg_find(st->sub, u, w) != NONE && open_segments_meet(A, B, XYZ(u), XYZ(w))) {
        char n1[64], n2[64], n3[64], what[400];
        /* for the message: the end of uw nearer the line ab (core_line_ulps) */
        double du = core_line_ulps(A, B, XYZ(u), 3), dw = core_line_ulps(A, B, XYZ(w), 3);
        uint32_t x = dw < du ? w : u;
        double ulps = fmin(du, dw);
        if (ulps < 1)
          snprintf(what, sizeof what, "crosses subsegment %s-%s (%s lies %.2g ulp from this subsegment's line: "
                   "the two are closer than the rounding of a point)", vname(st, u, n1, sizeof n1),
                   vname(st, w, n2, sizeof n2), vname(st, x, n3, sizeof n3), ulps);
        else
          snprintf(what, sizeof what, "crosses subsegment %s-%s", vname(st, u, n1, sizeof n1),
                   vname(st, w, n2, sizeof n2));
        return seg_fail(st, i, what, NONE);
      }
    }
  }
  if (ref == NONE) return seg_fail(st, i, "no reference point (internal error)", NONE);
  /* The split point. */
  const double *V = XYZ(ref);
  double da = 0, db = 0, L = 0;
  for (int k = 0; k < 3; k++) {
    da += (V[k] - A[k]) * (V[k] - A[k]);
    db += (V[k] - B[k]) * (V[k] - B[k]);
    L += (B[k] - A[k]) * (B[k] - A[k]);
  }
  da = sqrt(da), db = sqrt(db), L = sqrt(L);
  int near_a = da <= db;
  uint32_t e = near_a ? a : b;
  const double *E0 = near_a ? A : B, *F0 = near_a ? B : A;
  double t;
  int rule;
  if (acute_end(st, e)) {
    t = (near_a ? da : db) / L; /* on the sphere around the acute vertex through ref */
    rule = SEG_RULE_SPHERE;
  } else {
    double dot = 0;
    for (int k = 0; k < 3; k++) dot += (V[k] - E0[k]) * (F0[k] - E0[k]);
    t = dot / (L * L); /* orthogonal projection of ref */
    rule = SEG_RULE_PROJECTION;
  }
  if (!(t > 0) || t > 1 - SEG_TOO_CLOSE) t = 0.5, rule = SEG_RULE_MIDPOINT;
  /* Candidates: the rule's point first, then the midpoint and the
   * projection of ref (when it keeps SEG_TOO_CLOSE off both ends), then
   * points of the middle of the subsegment, nearest the midpoint first. */
  enum { NPRIM = 3, NCAND = SEG_NCAND };
  static const double shifted[NCAND - NPRIM] = {0.45, 0.55, 0.4, 0.6, 0.35, 0.65,
                                                0.3,  0.7,  0.25, 0.75, 0.2, 0.8};
  double cand[NCAND][3], tc[NCAND] = {t, 0.5, -1};
  int crule[NCAND] = {rule, SEG_RULE_MIDPOINT, SEG_RULE_PROJECTION};
  if (rule == SEG_RULE_SPHERE) {
    double dot = 0;
    for (int k = 0; k < 3; k++) dot += (V[k] - E0[k]) * (F0[k] - E0[k]);
    if (dot / (L * L) >= SEG_TOO_CLOSE && dot / (L * L) <= 1 - SEG_TOO_CLOSE) tc[2] = dot / (L * L);
  }
  if (rule == SEG_RULE_MIDPOINT) tc[1] = -1; /* already first */
  for (int c = NPRIM; c < NCAND; c++) tc[c] = shifted[c - NPRIM], crule[c] = SEG_RULE_SHIFTED;
  int m = 0, nprim = 0;
  for (int c = 0; c < NCAND; c++) {
    if (tc[c] < 0) continue;
    for (int k = 0; k < 3; k++) cand[m][k] = E0[k] + tc[c] * (F0[k] - E0[k]);
    if (crule[c] == SEG_RULE_MIDPOINT || !(same_point(cand[m], A) || same_point(cand[m], B)))
      crule[m++] = crule[c];
    if (c < NPRIM) nprim = m;
  }
  /* Take the rule's point unless another candidate leaves fewer subsegments
   * missing (split_cost; ties keep the earlier one), so the sphere rule
   * still decides wherever its point costs nothing, e.g. where splits nest
   * around an acute vertex. A sphere point beyond the midpoint (a radius of
   * more than half the subsegment, so it nests nothing near the vertex) also
   * gives way to another rule's point that costs as little and lies inside
   * fewer diametral balls of subsegments: the diagonal of a cocircular
   * square split at 0.71 puts its point inside the diametral circles of two
   * sides, where the neighbours' splits later remove them; its midpoint is
   * on those circles only. */
  int pick = 0, use_enc = rule == SEG_RULE_SPHERE && t > 0.5;
  uint32_t cn[SEG_NCAND], ce[SEG_NCAND];
  /* The others' costs are complete only where the loop below reads them. */
  cdt3_status s2 = split_costs(st, i, (const double(*)[3])cand, m, nprim, use_enc, cn, ce);
  if (s2) return s2;
  uint32_t best_n = cn[0], best_e = use_enc ? ce[0] : 0;
  for (int c = 1; c < m && (best_n || (best_e && c < nprim)); c++) {
    uint32_t n = cn[c], ne = use_enc && c < nprim ? ce[c] : best_e;
    if (n < best_n || (n == best_n && ne < best_e)) best_n = n, best_e = ne, pick = c;
  }
  if (pick) st->alternative++;
  st->rule[crule[pick]]++;
  return split_at(st, i, cand[pick], st->tets[0], NULL);
}

cdt3_status seg_run(seg_state *st) {
  cdt3_status s = CDT3_OK;
  int first = !st->missing_initially && !st->nsteiner;
  uint32_t ninit = first ? st->sub->n : 0;
  for (int pass = 0; !s; pass++) {
    while (!s && st->nstack) {
      uint32_t i = st->stack[--st->nstack];
      st->sub->flags[i] &= (uint8_t)~CT_SEG_QUEUED;
      if (st->sub->flags[i] & CT_SEG_DEAD) continue;
      s = recover_one(st, i, first && i < ninit);
      /* done: the subsegments not waiting; an estimate as splits add more */
      if (!s) s = core_tick(st->ctx, st->sub->n - st->nstack, st->sub->n);
    }
    if (s) break;
    /* Every live subsegment must be an edge now; queue any that is not. */
    size_t before = st->nstack;
    for (uint32_t i = 0; !s && i < st->sub->n; i++) {
      if (st->sub->flags[i] & CT_SEG_DEAD) continue;
      int yes;
      s = sub_is_edge(st, i, &yes);
      if (!s && !yes) s = push(st, i);
    }
    if (s || st->nstack == before) break;
    first = 0;
  }
  cdt3_ctx *ctx = st->ctx;
  core_event_set(ctx, "segments.missing_initially", st->missing_initially);
  core_event_set(ctx, "segments.steiner", st->nsteiner);
  core_event_set(ctx, "segments.steiner_sphere", st->rule[SEG_RULE_SPHERE]);
  core_event_set(ctx, "segments.steiner_projection", st->rule[SEG_RULE_PROJECTION]);
  core_event_set(ctx, "segments.steiner_midpoint", st->rule[SEG_RULE_MIDPOINT]);
  core_event_set(ctx, "segments.steiner_shifted", st->rule[SEG_RULE_SHIFTED]);
  core_event_set(ctx, "segments.steiner_near", st->rule[SEG_RULE_NEAR]);
  core_event_set(ctx, "segments.rechecked", st->rechecked);
  core_event_set(ctx, "segments.split_alternative", st->alternative);
  return s;
}

/* ------------------------------------------------------------ near crossings */

/* Two segments that pass much closer to each other than to their own ends
 * (plc_near_crossing; the pairs come from plc_check_segments) bound a wedge
 * between the facets through them that is that thin where they pass: two
 * facets folded onto each other, or parts that nearly touch. Both are split
 * at their closest points before the recovery starts, so that the thin place
 * has vertices of its own on both sides; without them the facet recovery's
 * Steiner points on one side keep landing in the circumspheres of the
 * other's. */
typedef struct near_split {
  uint32_t seg;
  double t, p[3]; /* parameter from the segment's lower end, the point */
} near_split;

static int near_cmp(const void *x, const void *y) {
  const near_split *a = x, *b = y;
  if (a->seg != b->seg) return a->seg < b->seg ? -1 : 1;
  return a->t < b->t ? -1 : a->t > b->t;
}

cdt3_status seg_split_near(seg_state *st) {
  const plc_prep *pp = st->pp;
  cdt3_ctx *ctx = st->ctx;
  const double *xyz = pp->plc->xyz;
  if (!pp->nnear) return CDT3_OK;
  near_split *sp = core_malloc(ctx, 2 * (size_t)pp->nnear * sizeof *sp);
  if (!sp) return CDT3_ELIMIT;
  size_t n = 0;
  for (uint32_t k = 0; k < pp->nnear; k++) {
    uint32_t s0 = pp->near[2 * (size_t)k], s1 = pp->near[2 * (size_t)k + 1];
    const uint32_t *e = pp->seg + 2 * (size_t)s0, *f = pp->seg + 2 * (size_t)s1;
    const double *A = xyz + 3 * (size_t)e[0], *B = xyz + 3 * (size_t)e[1];
    const double *C = xyz + 3 * (size_t)f[0], *D = xyz + 3 * (size_t)f[1];
    double s, t;
    if (!plc_near_crossing(A, B, C, D, &s, &t)) continue; /* cannot happen: the same test */
    near_split *x = sp + n, *y = sp + n + 1;
    x->seg = s0, x->t = s, y->seg = s1, y->t = t;
    for (int c = 0; c < 3; c++) x->p[c] = A[c] + s * (B[c] - A[c]), y->p[c] = C[c] + t * (D[c] - C[c]);
    if (same_point(x->p, A) || same_point(x->p, B) || same_point(y->p, C) || same_point(y->p, D)) continue;
    n += 2;
  }
  qsort(sp, n, sizeof *sp, near_cmp);
  cdt3_status s = CDT3_OK;
  uint32_t last = NONE, last_seg = NONE;
  for (size_t k = 0; !s && k < n; k++) {
    const near_split *x = sp + k;
    /* a point that rounds onto a vertex (the other segment's point, when
     * the two pass within the rounding of each other) is left out: it
     * would separate nothing */
    uint32_t t;
    int i1, i2;
    if (dt_locate(st->dt, x->p, DT_NONE, &t, &i1, &i2) == DT_LOC_VERTEX) continue;
    /* the subsegment holding the point: from the last point put on this
     * segment (they go in by increasing parameter) to its upper end */
    uint32_t a = last_seg == x->seg ? last : pp->seg[2 * (size_t)x->seg], b = pp->seg[2 * (size_t)x->seg + 1];
    uint32_t i = ct_seg_find(st->sub, a, b);
    if (i == NONE) continue; /* cannot happen: the chain ends at b */
    st->rule[SEG_RULE_NEAR]++;
    s = split_at(st, i, x->p, t, &last);
    last_seg = x->seg;
  }
  core_free(ctx, sp);
  if (!s)
    core_log(ctx, 2, "segments: %u pairs of nearly crossing segments split at their closest points (%llu points)",
             pp->nnear, (unsigned long long)st->rule[SEG_RULE_NEAR]);
  return s;
}

cdt3_status seg_recover(ct *c, const seg_policy *pol) {
  seg_state st;
  cdt3_status s = seg_state_init(&st, c, pol);
  if (s) return s;
  s = seg_split_near(&st);
  if (!s) s = seg_run(&st);
  seg_state_free(&st);
  return s;
}
