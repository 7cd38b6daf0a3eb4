/* vf_check_p.c -- check P: the input is a valid PLC, decided exactly and
 * before (and independently of) anything the mesh says.
 *
 * Elements: the points (canonical ids), the segments (polygon edges and
 * explicit segments, vf_plc.h) and the facets, each facet a set of triangles
 * (a triangle facet itself; a polygon facet by the triangulation of
 * vf_ftri.h). Valid means: two triangles of different facets meet only in
 * what they share -- a common vertex, or a common edge that is a segment of
 * the PLC and along which they do not overlap; a point meets a facet only when
 * it is a vertex of it, and a segment only at its ends; a segment meets a
 * facet only at its ends unless it is one of the facet's constraints; two
 * segments meet only at a common end. When every segment is an edge of some
 * facet triangle and every point a vertex of one, the triangle pairs decide
 * all of it (a point on a segment, a segment through a facet, two segments
 * crossing: each is a contact of two triangles beyond what they share); the
 * other ("loose") segments and points are tested directly.
 *
 * Nearly coplanar facets that the merge rule (--merge-tol, --merge-angle)
 * would join are tested as they are: a merge excuses no contact. Two members
 * of a group meet along the segment they share, a valid contact anyway; any
 * other contact -- a fold of the group onto itself, a wall standing on it
 * whose edge runs through members -- is one the mesher's merge audit refuses
 * too (it keeps such members apart, then finds the contact), so P decides it
 * on the exact coordinates, as for any two facets.
 *
 * Candidates come from a bounding-volume hierarchy over the boxes of the
 * triangles and loose elements (Morton order, halves), joined with itself:
 * every pair whose closed boxes meet is tested, exactly (vf_num's filtered
 * orient3d / orient2d). Pairs are spread over threads by the top of the
 * hierarchy; the reported violation is the one with the smallest pair of
 * element numbers, so the text does not depend on the thread count. */
#include "vf_ftri.h"
#include "vf_geom.h"
#include "vf_order.h"
#include "vf_par.h"
#include "vf_util.h"
#include "vf_verify.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { IT_TRI = 0, IT_SEG = 1, IT_PT = 2 };
/* violation kinds */
enum { V_TT_SAME = 1, V_TT_EDGE, V_TT_OVERLAP, V_TT_MEET, V_TT_VERTEX, V_PT_FACET, V_SEG_FACET, V_SEG_SEG,
       V_PT_SEG, V_FT_FOLD, V_FT_FLAT, V_FT_ONSEG, V_FT_CROSS, V_FT_HOLE, V_FT_ZERO, V_FT_TWICE };

typedef struct pbox {
  double lo[3], hi[3];
} pbox;

typedef struct pnode {
  pbox b;
  uint32_t lo, hi;  /* items [lo, hi) of the sorted list */
  uint32_t l, r;    /* children, VF_NONE for a leaf */
} pnode;

typedef struct pviol {
  uint64_t key;     /* (smaller element number << 32) | larger; UINT64_MAX none */
  int kind;
  uint32_t a, b;    /* the two elements (numbers, see elem_name) */
  uint32_t x[4];    /* points of the contact, for the message */
  uint64_t count;   /* violations recorded (the one kept is the first by before()) */
} pviol;

typedef struct pctx {
  vf_state *st;
  const vf_plc *p;
  uint32_t ntri;
  uint32_t *tv;     /* 3 per triangle, canonical ids */
  uint32_t *tf;     /* per triangle: its facet */
  uint32_t *fcon_off; /* per facet: its constraint keys (polygon facets) */
  uint64_t *fcon;
  uint8_t *fpoly;   /* per facet: 1 when triangulated (a polygon facet) */
  uint32_t *toff;   /* per facet: its triangles toff[f] .. toff[f+1]-1 */
  uint32_t *soff, *sadj; /* per point: the segments at it */
  uint32_t nitems;
  uint32_t *ik;     /* per item: kind << 30 | index (in Morton order) */
  pbox *ib;
  pnode *node;
  uint32_t nnode;
  uint64_t nloose_seg, nloose_pt;
} pctx;

/* Element numbers: facets 0..nf-1, then segments, then points. */
static uint32_t el_facet(const pctx *c, uint32_t f) { (void)c; return f; }
static uint32_t el_seg(const pctx *c, uint32_t s) { return c->p->nfacets + s; }
static uint32_t el_pt(const pctx *c, uint32_t v) { return c->p->nfacets + c->p->nsegs + v; }

/* kinds whose two elements play the same part (named smaller number first) */
static int symmetric(int kind) { return kind <= V_TT_MEET || kind == V_SEG_SEG; }

/* A point on something it is not a vertex of names the fault most precisely:
 * those come first; then the element pair, the kind, the points. */
static int rank(int kind) { return kind == V_PT_FACET || kind == V_PT_SEG || kind == V_TT_VERTEX ? 0 : 1; }

static int before(const pviol *a, const pviol *b) {
  if (b->key == UINT64_MAX) return a->key != UINT64_MAX;
  if (a->key == UINT64_MAX) return 0;
  if (rank(a->kind) != rank(b->kind)) return rank(a->kind) < rank(b->kind);
  if (a->key != b->key) return a->key < b->key;
  if (a->kind != b->kind) return a->kind < b->kind;
  for (int i = 0; i < 4; i++)
    if (a->x[i] != b->x[i]) return a->x[i] < b->x[i];
  return 0;
}

static void record(pviol *v, int kind, uint32_t a, uint32_t b, const uint32_t *x, int nx) {
  uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
  if (symmetric(kind)) a = lo, b = hi;
  pviol w;
  w.key = (uint64_t)lo << 32 | hi;
  w.kind = kind;
  w.a = a;
  w.b = b;
  for (int i = 0; i < 4; i++) w.x[i] = i < nx ? x[i] : VF_NONE;
  w.count = v->count + 1;
  v->count++;
  if (before(&w, v)) *v = w;
}

/* ---------------------------------------------------------------- predicates */

static const double *P(const pctx *c, uint32_t v) { return c->p->xyz + 3 * (size_t)v; }

/* A coordinate plane (i, j) on which triangle a b c is not degenerate; its
 * orientation there in *s. */
static void plane_of(vf_num *nm, const double *a, const double *b, const double *c, int *i,
                     int *j, int *s) {
  for (int k = 0; k < 3; k++) {
    int o = vf_orient2d(nm, a, b, c, (k + 1) % 3, (k + 2) % 3);
    if (o) {
      *i = (k + 1) % 3, *j = (k + 2) % 3, *s = o;
      return;
    }
  }
  *i = 0, *j = 1, *s = 0; /* a degenerate triangle: not reached for PLC triangles */
}

/* x (coplanar with triangle t) in the closed triangle, on plane (i, j) of sign s. */
static int in_tri2(vf_num *nm, const double *const t[3], const double *x, int i, int j, int s) {
  for (int k = 0; k < 3; k++)
    if (s * vf_orient2d(nm, t[k], t[(k + 1) % 3], x, i, j) < 0) return 0;
  return 1;
}

/* x on the closed segment a b, given that the three are collinear in (i, j). */
static int within(const double *a, const double *b, const double *x, int i, int j) {
  for (int c = 0; c < 2; c++) {
    int k = c ? j : i;
    double lo = a[k] < b[k] ? a[k] : b[k], hi = a[k] < b[k] ? b[k] : a[k];
    if (x[k] < lo || x[k] > hi) return 0;
  }
  return 1;
}

/* Closed segments p q and r s meet, all four in one plane projected on (i, j)
 * injectively. */
static int seg_seg2(vf_num *nm, const double *p, const double *q, const double *r,
                    const double *s, int i, int j) {
  int d1 = vf_orient2d(nm, p, q, r, i, j), d2 = vf_orient2d(nm, p, q, s, i, j);
  int d3 = vf_orient2d(nm, r, s, p, i, j), d4 = vf_orient2d(nm, r, s, q, i, j);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return 1;
  return (d1 == 0 && within(p, q, r, i, j)) || (d2 == 0 && within(p, q, s, i, j)) ||
         (d3 == 0 && within(r, s, p, i, j)) || (d4 == 0 && within(r, s, q, i, j));
}

/* A triangle's coordinate plane for 2D tests, found when first needed. */
typedef struct tplane {
  int i, j, s, done;
} tplane;

static void tplane_get(vf_num *nm, const double *const t[3], tplane *pl) {
  if (!pl->done) plane_of(nm, t[0], t[1], t[2], &pl->i, &pl->j, &pl->s);
  pl->done = 1;
}

/* The segment p q, without the ends marked excluded (each then a vertex of t,
 * index ep / eq, else -1), meets the closed triangle t; op, oq: the sides of
 * p and q of t's plane (orient3d, 0 for an excluded end). */
static int seg_tri_o(vf_num *nm, const double *p, const double *q, int ep, int eq,
                     const double *const t[3], int op, int oq, tplane *pl) {
  if ((op > 0 && oq > 0) || (op < 0 && oq < 0)) return 0;
  if (op && oq) { /* crosses the plane strictly inside p q */
    int pos = 0, neg = 0;
    for (int k = 0; k < 3; k++) {
      int o = vf_orient3d(nm, p, q, t[k], t[(k + 1) % 3]);
      pos |= o > 0;
      neg |= o < 0;
    }
    return !(pos && neg);
  }
  tplane_get(nm, t, pl);
  int i = pl->i, j = pl->j, s = pl->s;
  if (op == 0 && oq != 0) return ep < 0 && in_tri2(nm, t, p, i, j, s);
  if (oq == 0 && op != 0) return eq < 0 && in_tri2(nm, t, q, i, j, s);
  /* in the plane of t */
  if (ep >= 0 && eq >= 0) return 1; /* an edge of t */
  if (ep >= 0 || eq >= 0) {         /* from a corner: into the corner's angle? */
    int k = ep >= 0 ? ep : eq;
    const double *x = ep >= 0 ? q : p;
    return s * vf_orient2d(nm, t[k], t[(k + 1) % 3], x, i, j) >= 0 &&
           s * vf_orient2d(nm, t[(k + 2) % 3], t[k], x, i, j) >= 0;
  }
  if (in_tri2(nm, t, p, i, j, s) || in_tri2(nm, t, q, i, j, s)) return 1;
  for (int k = 0; k < 3; k++)
    if (seg_seg2(nm, p, q, t[k], t[(k + 1) % 3], i, j)) return 1;
  return 0;
}

static int seg_tri(vf_num *nm, const double *p, const double *q, int ep, int eq,
                   const double *const t[3]) {
  /* an excluded end is a corner of t: on its plane, no need to ask */
  int op = ep >= 0 ? 0 : vf_orient3d(nm, t[0], t[1], t[2], p);
  int oq = eq >= 0 ? 0 : vf_orient3d(nm, t[0], t[1], t[2], q);
  tplane pl = {0, 0, 0, 0};
  return seg_tri_o(nm, p, q, ep, eq, t, op, oq, &pl);
}

/* ---------------------------------------------------------------- pair tests */

static int is_con(const pctx *c, uint32_t f, uint32_t a, uint32_t b) {
  uint64_t k = a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
  if (!c->fpoly[f]) return 0;
  uint32_t lo = c->fcon_off[f], hi = c->fcon_off[f + 1];
  while (lo < hi) {
    uint32_t m = (lo + hi) / 2;
    if (c->fcon[m] < k) lo = m + 1;
    else hi = m;
  }
  return lo < c->fcon_off[f + 1] && c->fcon[lo] == k;
}

static int facet_has(const vf_plc *p, uint32_t f, uint32_t v) {
  uint32_t lo = p->fvoff[f], hi = p->fvoff[f + 1];
  while (lo < hi) {
    uint32_t m = (lo + hi) / 2;
    if (p->fv[m] < v) lo = m + 1;
    else hi = m;
  }
  return lo < p->fvoff[f + 1] && p->fv[lo] == v;
}

/* After a contact of triangles A (facet f) and B (facet g) beyond what they
 * share: a corner of one lying on the other names it best. 1 when recorded. */
static int corner_on(const pctx *c, vf_num *nm, const uint32_t *A, const uint32_t *B, const int *ia,
                     uint32_t eb, uint32_t ea, pviol *v) {
  const double *b[3] = {P(c, B[0]), P(c, B[1]), P(c, B[2])};
  for (int k = 0; k < 3; k++) {
    if (ia[k] >= 0 || vf_orient3d(nm, b[0], b[1], b[2], P(c, A[k])) != 0) continue;
    int i, j, s;
    plane_of(nm, b[0], b[1], b[2], &i, &j, &s);
    if (in_tri2(nm, b, P(c, A[k]), i, j, s)) {
      record(v, V_TT_VERTEX, ea, eb, &A[k], 1);
      return 1;
    }
  }
  return 0;
}

static void tri_tri(const pctx *c, vf_num *nm, uint32_t t, uint32_t u, pviol *v) {
  uint32_t f = c->tf[t], g = c->tf[u];
  if (f == g) return;
  const uint32_t *A = c->tv + 3 * (size_t)t, *B = c->tv + 3 * (size_t)u;
  int ia[3] = {-1, -1, -1}, ib[3] = {-1, -1, -1}, ns = 0; /* ia[k]: index in B of A[k] */
  for (int k = 0; k < 3; k++)
    for (int l = 0; l < 3; l++)
      if (A[k] == B[l]) ia[k] = l, ib[l] = k, ns++;
  uint32_t ef = el_facet(c, f), eg = el_facet(c, g);
  if (ns == 3) {
    record(v, V_TT_SAME, ef, eg, A, 3);
    return;
  }
  const double *a[3] = {P(c, A[0]), P(c, A[1]), P(c, A[2])};
  const double *b[3] = {P(c, B[0]), P(c, B[1]), P(c, B[2])};
  if (ns == 2) {
    int k = ia[0] < 0 ? 0 : ia[1] < 0 ? 1 : 2, l = ib[0] < 0 ? 0 : ib[1] < 0 ? 1 : 2;
    uint32_t e0 = A[(k + 1) % 3], e1 = A[(k + 2) % 3];
    /* an edge of a triangle facet is a segment; one of a polygon facet's
     * triangulation may be a diagonal */
    if ((c->fpoly[f] && c->fpoly[g]) && vf_plc_find_seg(c->p, e0, e1) == VF_NONE) {
      uint32_t x[2] = {e0, e1};
      record(v, V_TT_EDGE, ef, eg, x, 2);
      return;
    }
    if (vf_orient3d(nm, a[0], a[1], a[2], b[l]) != 0) return;
    int i, j, s;
    plane_of(nm, a[0], a[1], a[2], &i, &j, &s);
    int s1 = vf_orient2d(nm, P(c, e0), P(c, e1), a[k], i, j);
    int s2 = vf_orient2d(nm, P(c, e0), P(c, e1), b[l], i, j);
    if (s1 == s2) {
      uint32_t x[3] = {e0, e1, B[l]};
      record(v, V_TT_OVERLAP, ef, eg, x, 3);
    }
    return;
  }
  /* 0 or 1 shared vertex: each triangle must stay on one side of the other's
   * plane but for the shared vertex, else an edge test decides (the sides of
   * the corners computed once; a shared corner is on both planes) */
  int sa[3] = {0, 0, 0}, sb[3] = {0, 0, 0}, pos = 0, neg = 0;
  for (int k = 0; k < 3; k++)
    if (ia[k] < 0) {
      sa[k] = vf_orient3d(nm, b[0], b[1], b[2], a[k]);
      pos |= sa[k] >= 0, neg |= sa[k] <= 0;
    }
  if (!(pos && neg)) return;
  pos = neg = 0;
  for (int l = 0; l < 3; l++)
    if (ib[l] < 0) {
      sb[l] = vf_orient3d(nm, a[0], a[1], a[2], b[l]);
      pos |= sb[l] >= 0, neg |= sb[l] <= 0;
    }
  if (!(pos && neg)) return;
  int hit = 0;
  uint32_t x[2] = {0, 0};
  tplane pa = {0, 0, 0, 0}, pb = {0, 0, 0, 0};
  for (int k = 0; k < 3 && !hit; k++) {
    int k1 = (k + 1) % 3;
    if (seg_tri_o(nm, a[k], a[k1], ia[k], ia[k1], b, sa[k], sa[k1], &pb)) hit = 1, x[0] = A[k], x[1] = A[k1];
  }
  for (int l = 0; l < 3 && !hit; l++) {
    int l1 = (l + 1) % 3;
    if (seg_tri_o(nm, b[l], b[l1], ib[l], ib[l1], a, sb[l], sb[l1], &pa)) hit = 1, x[0] = B[l], x[1] = B[l1];
  }
  if (!hit || corner_on(c, nm, A, B, ia, eg, ef, v) || corner_on(c, nm, B, A, ib, ef, eg, v)) return;
  record(v, V_TT_MEET, ef, eg, x, 2);
}

static void seg_vs_tri(const pctx *c, vf_num *nm, uint32_t s, uint32_t t, pviol *v) {
  const vf_plc *p = c->p;
  uint32_t f = c->tf[t], sa = p->seg[2 * (size_t)s], sb = p->seg[2 * (size_t)s + 1];
  if (is_con(c, f, sa, sb)) return;
  const uint32_t *A = c->tv + 3 * (size_t)t;
  int ea = -1, eb = -1;
  for (int k = 0; k < 3; k++) {
    if (A[k] == sa) ea = k;
    if (A[k] == sb) eb = k;
  }
  if (ea >= 0 && eb >= 0) return; /* an edge of the facet's triangulation */
  const double *a[3] = {P(c, A[0]), P(c, A[1]), P(c, A[2])};
  if (seg_tri(nm, P(c, sa), P(c, sb), ea, eb, a)) {
    uint32_t x[2] = {sa, sb};
    record(v, V_SEG_FACET, el_seg(c, s), el_facet(c, f), x, 2);
  }
}

static void pt_vs_tri(const pctx *c, vf_num *nm, uint32_t q, uint32_t t, pviol *v) {
  uint32_t f = c->tf[t];
  if (facet_has(c->p, f, q)) return;
  const uint32_t *A = c->tv + 3 * (size_t)t;
  const double *a[3] = {P(c, A[0]), P(c, A[1]), P(c, A[2])};
  if (vf_orient3d(nm, a[0], a[1], a[2], P(c, q)) != 0) return;
  int i, j, s;
  plane_of(nm, a[0], a[1], a[2], &i, &j, &s);
  if (in_tri2(nm, a, P(c, q), i, j, s)) record(v, V_PT_FACET, el_pt(c, q), el_facet(c, f), &q, 1);
}

/* 1 when a, b, x are on one line (exact). */
static int collinear(vf_num *nm, const double *a, const double *b, const double *x) {
  for (int k = 0; k < 3; k++)
    if (vf_orient2d(nm, a, b, x, k, (k + 1) % 3)) return 0;
  return 1;
}

/* x on the closed segment a b (3D, exact). */
static int on_seg3(vf_num *nm, const double *a, const double *b, const double *x) {
  return collinear(nm, a, b, x) && within(a, b, x, 0, 1) && within(a, b, x, 1, 2);
}

static void pt_vs_seg(const pctx *c, vf_num *nm, uint32_t q, uint32_t s, pviol *v) {
  const vf_plc *p = c->p;
  uint32_t sa = p->seg[2 * (size_t)s], sb = p->seg[2 * (size_t)s + 1];
  if (q == sa || q == sb) return;
  if (on_seg3(nm, P(c, sa), P(c, sb), P(c, q))) record(v, V_PT_SEG, el_pt(c, q), el_seg(c, s), &q, 1);
}

static void seg_vs_seg(const pctx *c, vf_num *nm, uint32_t s, uint32_t r, pviol *v) {
  const vf_plc *p = c->p;
  uint32_t a = p->seg[2 * (size_t)s], b = p->seg[2 * (size_t)s + 1];
  uint32_t d = p->seg[2 * (size_t)r], e = p->seg[2 * (size_t)r + 1];
  int hit = 0;
  uint32_t x[2] = {a, b};
  if (a == d || a == e || b == d || b == e) { /* one common end: overlap along a line? */
    uint32_t o = (a == d || a == e) ? a : b, u = o == a ? b : a, w = (d == o) ? e : d;
    hit = on_seg3(nm, P(c, o), P(c, u), P(c, w)) || on_seg3(nm, P(c, o), P(c, w), P(c, u));
  } else if (vf_orient3d(nm, P(c, a), P(c, b), P(c, d), P(c, e)) == 0) {
    const double *q[4] = {P(c, a), P(c, b), P(c, d), P(c, e)};
    int i = -1, j = -1, sg = 0;
    for (int t = 0; t < 4 && !sg; t++) /* a non-degenerate triple gives the plane */
      plane_of(nm, q[t], q[(t + 1) % 4], q[(t + 2) % 4], &i, &j, &sg);
    if (sg) hit = seg_seg2(nm, q[0], q[1], q[2], q[3], i, j);
    else hit = on_seg3(nm, q[0], q[1], q[2]) || on_seg3(nm, q[0], q[1], q[3]) ||
               on_seg3(nm, q[2], q[3], q[0]) || on_seg3(nm, q[2], q[3], q[1]);
  }
  if (hit) record(v, V_SEG_SEG, el_seg(c, s), el_seg(c, r), x, 2);
}

static void pair(const pctx *c, vf_num *nm, uint32_t x, uint32_t y, pviol *v) {
  uint32_t kx = x >> 30, ky = y >> 30, ix = x & 0x3fffffffu, iy = y & 0x3fffffffu;
  if (kx > ky) {
    uint32_t t = kx;
    kx = ky, ky = t;
    t = ix, ix = iy, iy = t;
  }
  if (kx == IT_TRI && ky == IT_TRI) tri_tri(c, nm, ix, iy, v);
  else if (kx == IT_TRI && ky == IT_SEG) seg_vs_tri(c, nm, iy, ix, v);
  else if (kx == IT_TRI && ky == IT_PT) pt_vs_tri(c, nm, iy, ix, v);
  else if (kx == IT_SEG && ky == IT_SEG) seg_vs_seg(c, nm, ix, iy, v);
  else if (kx == IT_SEG && ky == IT_PT) pt_vs_seg(c, nm, iy, ix, v);
}

/* ---------------------------------------------------------------- hierarchy */

static int meets(const pbox *a, const pbox *b) {
  for (int k = 0; k < 3; k++)
    if (a->hi[k] < b->lo[k] || b->hi[k] < a->lo[k]) return 0;
  return 1;
}

#define LEAF 8 /* a leaf's items: more than LEAF / 2 unless the whole list is shorter */

static uint32_t build(pctx *c, uint32_t lo, uint32_t hi) {
  uint32_t id = c->nnode++;
  pnode *n = &c->node[id];
  n->lo = lo, n->hi = hi;
  n->b = c->ib[lo];
  for (uint32_t i = lo + 1; i < hi; i++)
    for (int k = 0; k < 3; k++) {
      if (c->ib[i].lo[k] < n->b.lo[k]) n->b.lo[k] = c->ib[i].lo[k];
      if (c->ib[i].hi[k] > n->b.hi[k]) n->b.hi[k] = c->ib[i].hi[k];
    }
  if (hi - lo <= LEAF) {
    n->l = n->r = VF_NONE;
    return id;
  }
  uint32_t mid = lo + (hi - lo) / 2;
  uint32_t l = build(c, lo, mid), r = build(c, mid, hi);
  c->node[id].l = l;
  c->node[id].r = r;
  return id;
}

static void join(const pctx *c, vf_num *nm, uint32_t a, uint32_t b, pviol *v, uint64_t *ntest) {
  const pnode *A = &c->node[a], *B = &c->node[b];
  if (!meets(&A->b, &B->b)) return;
  if (A->l == VF_NONE && B->l == VF_NONE) {
    for (uint32_t i = A->lo; i < A->hi; i++)
      for (uint32_t j = (a == b ? i + 1 : B->lo); j < B->hi; j++)
        if (meets(&c->ib[i], &c->ib[j])) {
          (*ntest)++;
          pair(c, nm, c->ik[i], c->ik[j], v);
        }
    return;
  }
  if (a == b) {
    join(c, nm, A->l, A->l, v, ntest);
    join(c, nm, A->r, A->r, v, ntest);
    join(c, nm, A->l, A->r, v, ntest);
  } else if (B->l == VF_NONE || (A->l != VF_NONE && A->hi - A->lo >= B->hi - B->lo)) {
    join(c, nm, A->l, b, v, ntest);
    join(c, nm, A->r, b, v, ntest);
  } else {
    join(c, nm, a, B->l, v, ntest);
    join(c, nm, a, B->r, v, ntest);
  }
}

typedef struct ptask {
  const pctx *c;
  const uint32_t *pairs; /* node pairs */
  size_t npairs;
  vf_num nm[VF_MAXTHREADS];
  pviol v[VF_MAXTHREADS];
  uint64_t ntest[VF_MAXTHREADS];
} ptask;

static void run_chunk(void *arg, size_t lo, size_t hi, int k) {
  ptask *T = arg;
  for (size_t i = lo; i < hi; i++)
    join(T->c, &T->nm[k], T->pairs[2 * i], T->pairs[2 * i + 1], &T->v[k], &T->ntest[k]);
}

/* The top of the self-join as a list of node pairs (each pair's subtree join
 * is a task). 0 ok, -1 oom. */
static int top_pairs(const pctx *c, vf_u32v *out, size_t want) {
  vf_u32v cur = {0}, nxt = {0};
  if (vf_u32v_push(&cur, 0) || vf_u32v_push(&cur, 0)) return -1;
  for (;;) {
    if (cur.n / 2 >= want) break;
    int grew = 0;
    nxt.n = 0;
    for (size_t i = 0; i < cur.n; i += 2) {
      uint32_t a = cur.v[i], b = cur.v[i + 1];
      const pnode *A = &c->node[a], *B = &c->node[b];
      int ok = 0;
      if (a == b && A->l != VF_NONE) {
        ok = !vf_u32v_push(&nxt, A->l) && !vf_u32v_push(&nxt, A->l) && !vf_u32v_push(&nxt, A->r) &&
             !vf_u32v_push(&nxt, A->r) && !vf_u32v_push(&nxt, A->l) && !vf_u32v_push(&nxt, A->r);
        grew = 1;
      } else if (a != b && A->l != VF_NONE && meets(&A->b, &B->b)) {
        ok = !vf_u32v_push(&nxt, A->l) && !vf_u32v_push(&nxt, b) && !vf_u32v_push(&nxt, A->r) &&
             !vf_u32v_push(&nxt, b);
        grew = 1;
      } else {
        ok = !vf_u32v_push(&nxt, a) && !vf_u32v_push(&nxt, b);
      }
      if (!ok) {
        vf_u32v_free(&cur);
        vf_u32v_free(&nxt);
        return -1;
      }
    }
    vf_u32v t = cur;
    cur = nxt;
    nxt = t;
    if (!grew) break;
  }
  vf_u32v_free(&nxt);
  *out = cur;
  return 0;
}

/* ---------------------------------------------------------------- setup */

static void box_of(const pctx *c, const uint32_t *v, int n, pbox *b) {
  for (int k = 0; k < 3; k++) b->lo[k] = b->hi[k] = P(c, v[0])[k];
  for (int i = 1; i < n; i++)
    for (int k = 0; k < 3; k++) {
      double x = P(c, v[i])[k];
      if (x < b->lo[k]) b->lo[k] = x;
      if (x > b->hi[k]) b->hi[k] = x;
    }
}

/* The facets' triangles (and, for polygon facets, their constraints). On a
 * facet the triangulation refuses, *bad holds the violation. 0 ok, -1 oom. */
static int facet_triangles(pctx *c, vf_num *nm, pviol *bad) {
  const vf_plc *p = c->p;
  uint32_t nf = p->nfacets, np = p->npoints;
  /* segments per point, for the in-facet candidates */
  uint32_t *soff = vf_zalloc((size_t)np + 2, sizeof(uint32_t)), *sadj = NULL, *cand = NULL;
  vf_u32v tv = {0}, tf = {0};
  size_t ccap = 0;
  uint64_t *con = NULL;
  size_t ncon = 0, concap = 0;
  c->fcon_off = vf_zalloc((size_t)nf + 1, sizeof(uint32_t));
  c->fpoly = vf_zalloc((size_t)nf + 1, 1);
  c->toff = vf_zalloc((size_t)nf + 1, sizeof(uint32_t));
  int rc = -1;
  if (!soff || !c->fcon_off || !c->fpoly || !c->toff) goto out;
  for (uint32_t s = 0; s < p->nsegs; s++) {
    soff[p->seg[2 * s] + 1]++;
    soff[p->seg[2 * s + 1] + 1]++;
  }
  for (uint32_t i = 0; i < np; i++) soff[i + 1] += soff[i];
  sadj = vf_alloc((size_t)soff[np] + 1, sizeof(uint32_t));
  if (!sadj) goto out;
  {
    uint32_t *fill = vf_alloc((size_t)np + 1, sizeof(uint32_t));
    if (!fill) goto out;
    memcpy(fill, soff, (size_t)np * sizeof(uint32_t));
    for (uint32_t s = 0; s < p->nsegs; s++) {
      sadj[fill[p->seg[2 * s]]++] = s;
      sadj[fill[p->seg[2 * s + 1]]++] = s;
    }
    free(fill);
  }
  for (uint32_t f = 0; f < nf; f++) {
    c->fcon_off[f] = (uint32_t)ncon;
    c->toff[f] = (uint32_t)tf.n;
    uint32_t q0 = p->fpoly[f], q1 = p->fpoly[f + 1], big = 0, single = 0;
    for (uint32_t q = q0; q < q1; q++)
      if (p->pvert[q + 1] - p->pvert[q] >= 3) big++;
    single = q1 - q0 == 1 && p->pvert[q0 + 1] - p->pvert[q0] == 3;
    if (!big) continue; /* points and segments only */
    if (single) {
      const uint32_t *v = p->vert + p->pvert[q0];
      for (int k = 0; k < 3; k++)
        if (vf_u32v_push(&tv, v[k])) goto out;
      if (vf_u32v_push(&tf, f)) goto out;
      continue;
    }
    /* candidates: segments with both ends on the facet */
    size_t nc = 0;
    for (uint32_t i = p->fvoff[f]; i < p->fvoff[f + 1]; i++) {
      uint32_t a = p->fv[i];
      for (uint32_t k = soff[a]; k < soff[a + 1]; k++) {
        uint32_t s = sadj[k], b = p->seg[2 * s] == a ? p->seg[2 * s + 1] : p->seg[2 * s];
        if (b <= a || !facet_has(p, f, b)) continue;
        if (nc + 1 > ccap) {
          size_t ncap = ccap ? 2 * ccap : 64;
          uint32_t *x = vf_realloc(cand, ncap, 2 * sizeof(uint32_t));
          if (!x) goto out;
          cand = x;
          ccap = ncap;
        }
        cand[2 * nc] = a;
        cand[2 * nc + 1] = b;
        nc++;
      }
    }
    vf_ftri ft;
    int r = vf_ftri_build(&ft, nm, p, f, cand, (uint32_t)nc);
    if (r == VF_FT_NOMEM) {
      vf_ftri_free(&ft);
      goto out;
    }
    if (r != VF_FT_OK) {
      static const int kind[] = {0, V_FT_FOLD, V_FT_FLAT, V_FT_ONSEG, V_FT_CROSS, V_FT_HOLE};
      uint32_t e = el_facet(c, f);
      record(bad, kind[r], e, e, ft.w, 4);
      vf_ftri_free(&ft);
      continue;
    }
    c->fpoly[f] = 1;
    for (uint32_t t = 0; t < ft.ntri; t++) {
      for (int k = 0; k < 3; k++)
        if (vf_u32v_push(&tv, ft.tri[3 * t + k])) {
          vf_ftri_free(&ft);
          goto out;
        }
      if (vf_u32v_push(&tf, f)) {
        vf_ftri_free(&ft);
        goto out;
      }
    }
    if (ncon + ft.ncon + 1 > concap) {
      size_t ncap = concap ? concap : 256;
      while (ncap < ncon + ft.ncon + 1) ncap *= 2;
      uint64_t *x = vf_realloc(con, ncap, sizeof(uint64_t));
      if (!x) {
        vf_ftri_free(&ft);
        goto out;
      }
      con = x;
      concap = ncap;
    }
    memcpy(con + ncon, ft.con, ft.ncon * sizeof(uint64_t));
    ncon += ft.ncon;
    vf_ftri_free(&ft);
  }
  c->fcon_off[nf] = (uint32_t)ncon;
  c->toff[nf] = (uint32_t)tf.n;
  c->soff = soff;
  c->sadj = sadj;
  soff = sadj = NULL;
  c->fcon = con;
  con = NULL;
  c->ntri = (uint32_t)tf.n;
  c->tv = tv.v;
  c->tf = tf.v;
  tv.v = tf.v = NULL;
  rc = 0;
out:
  free(soff);
  free(sadj);
  free(cand);
  free(con);
  vf_u32v_free(&tv);
  vf_u32v_free(&tf);
  return rc;
}

/* Items: the triangles, the segments that are no triangle edge, the points
 * that are no triangle vertex; sorted in Morton order of their box centres. */
static int make_items(pctx *c) {
  const vf_plc *p = c->p;
  uint64_t *ek = vf_alloc(3 * (size_t)c->ntri + 1, sizeof(uint64_t));
  uint8_t *used = vf_zalloc((size_t)p->npoints + 1, 1);
  if (!ek || !used) {
    free(ek);
    free(used);
    return -1;
  }
  for (uint32_t t = 0; t < c->ntri; t++)
    for (int k = 0; k < 3; k++) {
      uint32_t a = c->tv[3 * t + k], b = c->tv[3 * t + (k + 1) % 3];
      ek[3 * (size_t)t + k] = a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
      used[a] = 1;
    }
  if (vf_sort_u64(ek, 3 * (size_t)c->ntri, NULL)) {
    free(ek);
    free(used);
    return -1;
  }
  size_t ne = 3 * (size_t)c->ntri;
  uint8_t *sl = vf_zalloc((size_t)p->nsegs + 1, 1);
  if (!sl) {
    free(ek);
    free(used);
    return -1;
  }
  for (uint32_t s = 0; s < p->nsegs; s++) {
    uint64_t k = (uint64_t)p->seg[2 * s] << 32 | p->seg[2 * s + 1];
    size_t lo = 0, hi = ne;
    while (lo < hi) {
      size_t m = (lo + hi) / 2;
      if (ek[m] < k) lo = m + 1;
      else hi = m;
    }
    if (!(lo < ne && ek[lo] == k)) sl[s] = 1, c->nloose_seg++;
  }
  free(ek);
  for (uint32_t v = 0; v < p->npoints; v++)
    if (p->canon[v] == v && !used[v]) c->nloose_pt++;
  size_t n = c->ntri + c->nloose_seg + c->nloose_pt;
  if (!c->ntri && !c->nloose_seg) { /* points alone (distinct): nothing to test */
    c->nitems = 0;
    free(used);
    free(sl);
    return 0;
  }
  if (n >= (1u << 30)) { /* item ids keep two bits for the kind */
    free(used);
    free(sl);
    return -1;
  }
  c->nitems = (uint32_t)n;
  c->ik = vf_alloc(n + 1, sizeof(uint32_t));
  c->ib = vf_alloc(n + 1, sizeof(pbox));
  uint64_t *key = vf_alloc(n + 1, sizeof(uint64_t)), *tk = vf_alloc(n + 1, sizeof(uint64_t));
  uint32_t *tv = vf_alloc(n + 1, sizeof(uint32_t)), *tt = vf_alloc(n + 1, sizeof(uint32_t));
  pbox *tb = vf_alloc(n + 1, sizeof(pbox));
  int rc = -1;
  if (!c->ik || !c->ib || !key || !tk || !tv || !tt || !tb) goto out;
  uint32_t m = 0;
  for (uint32_t t = 0; t < c->ntri; t++) {
    c->ik[m] = IT_TRI << 30 | t;
    box_of(c, c->tv + 3 * (size_t)t, 3, &c->ib[m++]);
  }
  for (uint32_t s = 0; s < p->nsegs; s++)
    if (sl[s]) {
      c->ik[m] = (uint32_t)IT_SEG << 30 | s;
      box_of(c, p->seg + 2 * (size_t)s, 2, &c->ib[m++]);
    }
  for (uint32_t v = 0; v < p->npoints; v++)
    if (p->canon[v] == v && !used[v]) {
      c->ik[m] = (uint32_t)IT_PT << 30 | v;
      box_of(c, &v, 1, &c->ib[m++]);
    }
  /* Morton keys of the box centres in the PLC's bounding box */
  double lo[3], sc[3];
  for (int k = 0; k < 3; k++) {
    lo[k] = p->bbox[k];
    double w = p->bbox[3 + k] - p->bbox[k];
    sc[k] = w > 0 ? 2097151.0 / w : 0;
  }
  for (uint32_t i = 0; i < n; i++) {
    uint32_t q[3];
    for (int k = 0; k < 3; k++) {
      double x = ((0.5 * c->ib[i].lo[k] + 0.5 * c->ib[i].hi[k]) - lo[k]) * sc[k];
      q[k] = x <= 0 ? 0 : x >= 2097151.0 ? 2097151u : (uint32_t)x;
    }
    key[i] = vf_spread3(q[0]) | vf_spread3(q[1]) << 1 | vf_spread3(q[2]) << 2;
    tv[i] = i;
  }
  vf_sort_kv(key, tv, n, UINT64_MAX >> 1, tk, tt);
  uint32_t *ik2 = vf_alloc(n + 1, sizeof(uint32_t));
  if (!ik2) goto out;
  for (uint32_t i = 0; i < n; i++) {
    ik2[i] = c->ik[tv[i]];
    tb[i] = c->ib[tv[i]];
  }
  free(c->ik);
  free(c->ib);
  c->ik = ik2;
  c->ib = tb;
  tb = NULL;
  c->node = vf_alloc(2 * (n / (LEAF / 2)) + 3, sizeof(pnode)); /* leaves hold > LEAF / 2 */
  if (!c->node) goto out;
  if (n) build(c, 0, (uint32_t)n);
  rc = 0;
out:
  free(used);
  free(sl);
  free(key);
  free(tk);
  free(tv);
  free(tt);
  free(tb);
  return rc;
}

/* ---------------------------------------------------------------- report */

static const char *elem_name(const pctx *c, uint32_t e, char *buf, size_t n) {
  const vf_plc *p = c->p;
  char where[1100];
  if (e < p->nfacets) {
    snprintf(buf, n, "facet %u (%s)", e, vf_plc_where(p, 'f', e, where, sizeof where));
  } else if (e < p->nfacets + p->nsegs) {
    uint32_t s = e - p->nfacets, a = p->seg[2 * s], b = p->seg[2 * s + 1];
    char wa[1100], wb[1100];
    snprintf(buf, n, "segment %lld-%lld (points at %s and %s)", (long long)a + p->file.firstnumber,
             (long long)b + p->file.firstnumber, vf_plc_where(p, 'p', a, wa, sizeof wa),
             vf_plc_where(p, 'p', b, wb, sizeof wb));
  } else {
    uint32_t v = e - p->nfacets - p->nsegs;
    snprintf(buf, n, "point %lld (%s)", (long long)v + p->file.firstnumber,
             vf_plc_where(p, 'p', v, where, sizeof where));
  }
  return buf;
}

static const char *pt_name(const pctx *c, uint32_t v, char *buf, size_t n) {
  const vf_plc *p = c->p;
  if (v == VF_NONE) {
    snprintf(buf, n, "?");
    return buf;
  }
  const double *x = P(c, v);
  snprintf(buf, n, "%lld (%.17g, %.17g, %.17g)", (long long)v + p->file.firstnumber, x[0], x[1], x[2]);
  return buf;
}

static void report(const pctx *c, const pviol *v, vf_result *r) {
  char e1[2400], e2[2400], x0[120], x1[120], x2[120], x3[120];
  elem_name(c, v->a, e1, sizeof e1);
  elem_name(c, v->b, e2, sizeof e2);
  pt_name(c, v->x[0], x0, sizeof x0);
  pt_name(c, v->x[1], x1, sizeof x1);
  pt_name(c, v->x[2], x2, sizeof x2);
  pt_name(c, v->x[3], x3, sizeof x3);
  switch (v->kind) {
  case V_TT_SAME: vf_fail(r, "INVALID PLC: %s and %s overlap: both hold the triangle of points %s, %s, %s", e1, e2, x0, x1, x2); break;
  case V_TT_EDGE: vf_fail(r, "INVALID PLC: %s and %s meet along %s - %s, which is no segment", e1, e2, x0, x1); break;
  case V_TT_OVERLAP: vf_fail(r, "INVALID PLC: %s and %s overlap (coplanar on one side of their segment %s - %s)", e1, e2, x0, x1); break;
  case V_TT_VERTEX: vf_fail(r, "INVALID PLC: %s and %s intersect: point %s of the first lies on the second (not one of its vertices)", e1, e2, x0); break;
  case V_TT_MEET: vf_fail(r, "INVALID PLC: %s and %s intersect (the edge %s - %s of one meets the other beyond what they share)", e1, e2, x0, x1); break;
  case V_PT_FACET: vf_fail(r, "INVALID PLC: %s lies in %s and is not one of its vertices", e1, e2); break;
  case V_SEG_FACET: vf_fail(r, "INVALID PLC: %s meets %s beyond the vertices they share", e1, e2); break;
  case V_SEG_SEG: vf_fail(r, "INVALID PLC: %s and %s intersect", e1, e2); break;
  case V_PT_SEG: vf_fail(r, "INVALID PLC: %s lies on %s and is not one of its ends", e1, e2); break;
  case V_FT_FOLD: vf_fail(r, "INVALID PLC: %s folds: its points %s and %s project to one point of its plane", e1, x0, x1); break;
  case V_FT_FLAT: vf_fail(r, "INVALID PLC: %s has no area in its projection", e1); break;
  case V_FT_ONSEG: vf_fail(r, "INVALID PLC: in %s, point %s lies on its segment %s - %s (in the facet's projection)", e1, x0, x1, x2); break;
  case V_FT_CROSS: vf_fail(r, "INVALID PLC: in %s, segments %s - %s and %s - %s cross (in the facet's projection)", e1, x0, x1, x2, x3); break;
  case V_FT_TWICE: vf_fail(r, "INVALID PLC: %s passes through point %s twice: it is a corner of it and lies on its edge %s - %s (exactly or within the rounding of its coordinates)", e1, x0, x1, x2); break;
  case V_FT_ZERO: vf_fail(r, "INVALID PLC: %s has no area: its corners lie on one line", e1); break;
  default: vf_fail(r, "INVALID PLC: hole point %u of %s lies on one of its segments", v->x[0], e1); break;
  }
}

int vf_check_p(vf_state *st) {
  vf_result *r = &st->res[VF_CP];
  const vf_plc *p = st->plc;
  pctx c;
  memset(&c, 0, sizeof c);
  c.st = st;
  c.p = p;
  pviol bad = {UINT64_MAX, 0, 0, 0, {VF_NONE, VF_NONE, VF_NONE, VF_NONE}, 0};
  int rc = -1;
  if (facet_triangles(&c, &st->num, &bad)) goto out;
  if (p->nflat) { /* facets of the input with no area (vf_plc.h), not dropped by P */
    record(&bad, V_FT_ZERO, el_facet(&c, p->first_flat), el_facet(&c, p->first_flat), NULL, 0);
    bad.count += p->nflat - 1;
  }
  if (p->ntwice) { /* a polygon through one point twice (vf_plc.h) */
    uint32_t e = el_facet(&c, p->twice[0]);
    record(&bad, V_FT_TWICE, e, e, p->twice + 1, 3);
    bad.count += p->ntwice - 1;
  }
  if (make_items(&c)) goto out;
  /* the join: top pairs as tasks, one private state per chunk */
  vf_u32v tp = {0};
  if (c.nitems && top_pairs(&c, &tp, 256)) goto out;
  uint64_t ntest = 0;
  pviol best = bad;
  {
    ptask T;
    memset(&T, 0, sizeof T);
    T.c = &c;
    T.pairs = tp.v;
    T.npairs = tp.n / 2;
    int chunks = vf_par_chunks(st->opt->threads, T.npairs, 4);
    for (int k = 0; k < chunks; k++) {
      vf_num_fork(&T.nm[k], &st->num);
      T.v[k].key = UINT64_MAX;
    }
    if (T.npairs) vf_par_for(chunks, T.npairs, run_chunk, &T);
    uint64_t nv = best.count;
    for (int k = 0; k < chunks; k++) {
      vf_num_merge(&st->num, &T.nm[k]);
      vf_num_clear(&T.nm[k]);
      ntest += T.ntest[k];
      nv += T.v[k].count;
      if (before(&T.v[k], &best)) best = T.v[k];
    }
    best.count = nv;
  }
  vf_u32v_free(&tp);
  if (best.key != UINT64_MAX) {
    report(&c, &best, r);
    r->nfail = best.count; /* every contact found (pairs of triangles, elements) */
  }
  vf_info(r, "facets=%u triangles=%u segments=%u points=%u loose_segments=%llu loose_points=%llu "
             "pairs_tested=%llu",
          p->nfacets, c.ntri, p->nsegs, p->npoints - p->ndup, (unsigned long long)c.nloose_seg,
          (unsigned long long)c.nloose_pt, (unsigned long long)ntest);
  vf_info(r, "merged_points=%u collapsed_polygons=%u zero_area_facets=%u empty_facets=%u split_segments=%u",
          p->ndup, p->ncollapsed, p->nzero, p->nempty, p->nsplit);
  rc = 0;
out:
  free(c.tv);
  free(c.tf);
  free(c.fcon_off);
  free(c.fcon);
  free(c.fpoly);
  free(c.toff);
  free(c.soff);
  free(c.sadj);
  free(c.ik);
  free(c.ib);
  free(c.node);
  return rc;
}
