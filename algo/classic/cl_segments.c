/* cl_segments.c -- phase 2 of the classic algorithm: a missing subsegment AB
 * is split at a point chosen from its reference point p, the vertex of the
 * tetrahedra meeting the open segment that sees AB under the largest angle.
 * With E the endpoint nearer to p and F the other one, the three rules are
 *   1. sphere:     E is acute (two segments meet there under less than 89
 *                  degrees): the point of AB at distance |Ep| from E;
 *   2. projection: otherwise, the orthogonal projection of p onto AB;
 *   3. midpoint:   when the rule's point is not inside AB or lies within 0.2 |AB|
 *                  of F.
 * The split parameter t (fraction of EF from E) is then perturbed by a seeded
 * random amount of at most 1% of min(t, 1 - t): the "small random
 * perturbation" of the published algorithm, which keeps split points off the
 * exact spheres and circles other points lie on (its magnitude is our choice).
 * The point is inserted by Bowyer-Watson through seg_split (segrec.h): D stays
 * Delaunay, the facet CDTs get the point, both halves and every destroyed
 * subsegment are queued again. Geometric decisions are exact predicates; only
 * the split point itself is computed in floating point. */
#include "classic.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define CL_COS89 0.017452406437283512 /* cos(89 degrees) */
#define CL_TOO_CLOSE 0.2
#define CL_PERTURB 0.01

/* Two segments from o towards p and q meet under less than 89 degrees. */
static int acute_pair(const double *o, const double *p, const double *q) {
  double a[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  double b[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]};
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  double na = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  double nb = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  return dot > CL_COS89 * na * nb;
}

cdt3_status cl_acute_init(cl_state *st) {
  const plc_prep *pp = st->pp;
  cdt3_ctx *ctx = st->ctx;
  uint32_t n = pp->npoints;
  uint32_t *start = core_calloc(ctx, (size_t)n + 2, sizeof(uint32_t));
  uint32_t *other = core_malloc(ctx, (2 * (size_t)pp->nsegs + 1) * sizeof(uint32_t));
  st->acute = core_calloc(ctx, n ? n : 1, 1);
  if (!start || !other || !st->acute) {
    core_free(ctx, start);
    core_free(ctx, other);
    return CDT3_ELIMIT;
  }
  for (uint32_t s = 0; s < pp->nsegs; s++) start[pp->seg[2 * s] + 2]++, start[pp->seg[2 * s + 1] + 2]++;
  for (uint32_t v = 0; v < n; v++) start[v + 2] += start[v + 1];
  for (uint32_t s = 0; s < pp->nsegs; s++)
    for (int k = 0; k < 2; k++) other[start[pp->seg[2 * s + k] + 1]++] = pp->seg[2 * s + 1 - k];
  const double *xyz = pp->plc->xyz;
  for (uint32_t v = 0; v < n; v++) {
    uint32_t d0 = start[v], d1 = start[v + 1];
    /* more than 12 directions always hold a pair under 60 degrees */
    if (d1 - d0 > 12) {
      st->acute[v] = 1;
      continue;
    }
    for (uint32_t i = d0; i < d1 && !st->acute[v]; i++)
      for (uint32_t j = i + 1; j < d1 && !st->acute[v]; j++)
        if (acute_pair(xyz + 3 * (size_t)v, xyz + 3 * (size_t)other[i], xyz + 3 * (size_t)other[j]))
          st->acute[v] = 1;
  }
  core_free(ctx, start);
  core_free(ctx, other);
  return CDT3_OK;
}

static cdt3_status push_sub(cl_state *st, uint32_t i) {
  seg_state *ss = st->ss;
  if (ss->sub->flags[i] & (CT_SEG_QUEUED | CT_SEG_DEAD)) return CDT3_OK;
  if (core_grow(st->ctx, (void **)&ss->stack, &ss->cap_stack, ss->nstack + 1, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  ss->stack[ss->nstack++] = i;
  ss->sub->flags[i] |= CT_SEG_QUEUED;
  return CDT3_OK;
}

static int has_edge(cl_state *st, uint32_t a, uint32_t b) {
  uint32_t t;
  int ia, ib;
  return dt_find_edge(st->T, a, b, &t, &ia, &ib);
}

cdt3_status cl_seg_queue_missing(cl_state *st) {
  ct_segs *S = st->ss->sub;
  cdt3_status r = CDT3_OK;
  for (uint32_t i = 0; !r && i < S->n; i++)
    if (!(S->flags[i] & CT_SEG_DEAD) && !has_edge(st, S->ab[2 * (size_t)i], S->ab[2 * (size_t)i + 1]))
      r = push_sub(st, i);
  return r;
}

static int corner_of(const uint32_t *t, uint32_t v) {
  for (int i = 0; i < 4; i++)
    if (t[i] == v) return i;
  return -1;
}

/* The closed finite tet t meets the open segment ab (t does not hold both). */
static int tet_meets(const dt_tess *T, uint32_t t, uint32_t a, uint32_t b) {
  const uint32_t *q = T->vert + 4 * (size_t)t;
  const double *A = dt_point(T, a), *B = dt_point(T, b);
  int ca = corner_of(q, a), cb = corner_of(q, b);
  if (ca >= 0 || cb >= 0) {
    /* from the shared endpoint the segment enters the closed tet iff the
     * other endpoint is on the closed inner side of the three faces there */
    int c = ca >= 0 ? ca : cb;
    const double *O = ca >= 0 ? B : A;
    for (int j = 0; j < 4; j++) {
      if (j == c) continue;
      const double *p[4] = {dt_point(T, q[0]), dt_point(T, q[1]), dt_point(T, q[2]), dt_point(T, q[3])};
      p[j] = O;
      if (pred_orient3d(p[0], p[1], p[2], p[3]) < 0) return 0;
    }
    return 1;
  }
  for (int i = 0; i < 4; i++) {
    pred_st r;
    const uint8_t *f = dt_face_vert[i];
    if (pred_segment_triangle(A, B, dt_point(T, q[f[0]]), dt_point(T, q[f[1]]), dt_point(T, q[f[2]]), &r) ==
            PRED_ST_MEET &&
        r.seg == PRED_SEG_INTERIOR)
      return 1;
  }
  return 0;
}

static const char *vname(const cl_state *st, uint32_t v, char *buf, size_t n) {
  uint32_t base = (uint32_t)st->pp->plc->firstnumber;
  snprintf(buf, n, "%s %u", v < st->pp->npoints ? "point" : "Steiner point", v + base);
  return buf;
}

static cdt3_status seg_fail(cl_state *st, uint32_t i, const char *what) {
  char w[300], n1[64], n2[64];
  ct_segs *S = st->ss->sub;
  plc_where(st->pp->plc, st->pp->seg_line[S->seg[i]], w, sizeof w);
  return core_error(st->ctx, CDT3_EFAIL, "%s: classic: segment recovery: subsegment %s-%s: %s", w,
                    vname(st, S->ab[2 * (size_t)i], n1, sizeof n1), vname(st, S->ab[2 * (size_t)i + 1], n2, sizeof n2),
                    what);
}

/* The reference point of missing subsegment i (a, b): the vertex of the
 * tets meeting the open segment that sees it under the largest angle. */
static cdt3_status reference_point(cl_state *st, uint32_t i, uint32_t a, uint32_t b, uint32_t *ref) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  cl_vec *L = &st->tmp;
  if (cl_stamp_fit(ctx, &st->tmark, T->ntets)) return CDT3_ELIMIT;
  cl_stamp_new(&st->tmark);
  uint32_t n = dt_vertex_star(T, a, L->a, (uint32_t)L->cap);
  if (n > L->cap) {
    if (core_grow(ctx, (void **)&L->a, &L->cap, n, sizeof(uint32_t))) return CDT3_ELIMIT;
    n = dt_vertex_star(T, a, L->a, (uint32_t)L->cap);
  }
  L->n = 0;
  for (uint32_t k = 0; k < n; k++) {
    uint32_t t = L->a[k];
    cl_set(&st->tmark, t);
    if (!dt_is_ghost(T, t) && tet_meets(T, t, a, b)) L->a[L->n++] = t;
  }
  for (size_t k = 0; k < L->n; k++) {
    uint32_t t = L->a[k];
    for (int f = 0; f < 4; f++) {
      uint32_t u = dt_nbr(T, t, f);
      if (cl_is(&st->tmark, u)) continue;
      cl_set(&st->tmark, u);
      if (!dt_is_ghost(T, u) && tet_meets(T, u, a, b) && cl_push(ctx, L, u)) return CDT3_ELIMIT;
    }
  }
  const double *A = dt_point(T, a), *B = dt_point(T, b);
  double best = 2;
  *ref = CL_NONE;
  for (size_t k = 0; k < L->n; k++) {
    const uint32_t *q = T->vert + 4 * (size_t)L->a[k];
    for (int c = 0; c < 4; c++) {
      uint32_t v = q[c];
      if (v == a || v == b) continue;
      const double *V = dt_point(T, v);
      if (pred_point_segment(V, A, B) == PRED_PS_INTERIOR) {
        char nm[64], what[100];
        snprintf(what, sizeof what, "passes through %s", vname(st, v, nm, sizeof nm));
        return seg_fail(st, i, what);
      }
      double x[3] = {A[0] - V[0], A[1] - V[1], A[2] - V[2]}, y[3] = {B[0] - V[0], B[1] - V[1], B[2] - V[2]};
      double cs = (x[0] * y[0] + x[1] * y[1] + x[2] * y[2]) /
                  (sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) * sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]));
      if (cs < best || (cs == best && v < *ref)) best = cs, *ref = v;
    }
  }
  if (*ref == CL_NONE) return seg_fail(st, i, "missing but crossed by nothing (internal error)");
  return CDT3_OK;
}

static int same_point(const double *p, const double *q) { return p[0] == q[0] && p[1] == q[1] && p[2] == q[2]; }

/* Recovers subsegment i, popped from the queue. */
static cdt3_status recover_one(cl_state *st, uint32_t i) {
  ct_segs *S = st->ss->sub;
  dt_tess *T = st->T;
  uint32_t a = S->ab[2 * (size_t)i], b = S->ab[2 * (size_t)i + 1], ref;
  if (has_edge(st, a, b)) return CDT3_OK;
  st->n_seg_missing++;
  cdt3_status r = reference_point(st, i, a, b, &ref);
  if (r) return r;
  const double *A = dt_point(T, a), *B = dt_point(T, b), *V = dt_point(T, ref);
  double da = 0, db = 0;
  for (int k = 0; k < 3; k++) da += (V[k] - A[k]) * (V[k] - A[k]), db += (V[k] - B[k]) * (V[k] - B[k]);
  int near_a = da <= db;
  uint32_t e = near_a ? a : b;
  const double *E = near_a ? A : B, *F = near_a ? B : A;
  double L2 = 0, dot = 0;
  for (int k = 0; k < 3; k++) L2 += (F[k] - E[k]) * (F[k] - E[k]), dot += (V[k] - E[k]) * (F[k] - E[k]);
  double t;
  int rule;
  if (e < st->pp->npoints && st->acute[e]) {
    t = sqrt(near_a ? da : db) / sqrt(L2);
    rule = CL_RULE_SPHERE;
  } else {
    t = dot / L2;
    rule = CL_RULE_PROJECTION;
  }
  if (!(t > 0) || t > 1 - CL_TOO_CLOSE) t = 0.5, rule = CL_RULE_MIDPOINT;
  double m = t < 1 - t ? t : 1 - t;
  t += CL_PERTURB * m * (2 * core_rng_unit(&st->rng) - 1);
  double p[3];
  for (int k = 0; k < 3; k++) p[k] = E[k] + t * (F[k] - E[k]);
  if (same_point(p, A) || same_point(p, B)) {
    rule = CL_RULE_MIDPOINT;
    for (int k = 0; k < 3; k++) p[k] = E[k] + 0.5 * (F[k] - E[k]);
    if (same_point(p, A) || same_point(p, B)) return seg_fail(st, i, "too short to split in double precision");
  }
  if ((r = cl_steiner_check(st, "segment recovery"))) return r;
  uint32_t v;
  if ((r = seg_split(st->ss, i, p, &v))) return r; /* provenance: a segment point */
  st->rule[rule]++;
  st->n_seg_steiner++;
  return CDT3_OK;
}

cdt3_status cl_seg_recover(cl_state *st) {
  seg_state *ss = st->ss;
  cdt3_status r = CDT3_OK;
  while (!r) {
    while (!r && ss->nstack) {
      uint32_t i = ss->stack[--ss->nstack];
      ss->sub->flags[i] &= (uint8_t)~CT_SEG_QUEUED;
      if (!(ss->sub->flags[i] & CT_SEG_DEAD)) r = recover_one(st, i);
    }
    if (!r) r = cl_seg_queue_missing(st);
    if (!r && !ss->nstack) break;
  }
  return r;
}
