/* vf_ftri.c -- the triangulation of a polygon facet for check P (see
 * vf_ftri.h): a sweep over the projected vertices in lexicographic order
 * (each new vertex is outside the current hull and is joined to the hull
 * edges it sees), constraints inserted by Sloan's edge flips, cells by flood
 * fill. Every side test is the exact orient2d of vf_num. */
#include "vf_ftri.h"

#include "vf_geom.h"
#include "vf_util.h"

#include <gmp.h>
#include <stdlib.h>
#include <string.h>

typedef struct tr {
  vf_num *nm;
  int ax, ay;
  uint32_t nv;
  const double **pt; /* per local vertex: its 3D coordinates */
  uint32_t *vid;     /* per local vertex: canonical id */
  uint32_t nt, ct;
  uint32_t *tv;      /* 3 per triangle, counterclockwise in the projection */
  uint32_t *tn;      /* neighbour across the edge opposite vertex i, VF_NONE on the hull */
  uint8_t *tc;       /* that edge is a constraint */
  uint32_t *vt;      /* per vertex: one triangle holding it */
  vf_u32v around, queue;
} tr;

static int orient(tr *T, uint32_t a, uint32_t b, uint32_t c) {
  return vf_orient2d(T->nm, T->pt[a], T->pt[b], T->pt[c], T->ax, T->ay);
}

static uint32_t new_tri(tr *T, uint32_t a, uint32_t b, uint32_t c) {
  if (T->nt == T->ct) {
    uint32_t nc = T->ct ? 2 * T->ct : 64;
    uint32_t *v = vf_realloc(T->tv, nc, 3 * sizeof(uint32_t)), *n;
    if (!v) return VF_NONE;
    T->tv = v;
    if (!(n = vf_realloc(T->tn, nc, 3 * sizeof(uint32_t)))) return VF_NONE;
    T->tn = n;
    uint8_t *c8 = vf_realloc(T->tc, nc, 3);
    if (!c8) return VF_NONE;
    T->tc = c8;
    T->ct = nc;
  }
  uint32_t t = T->nt++;
  T->tv[3 * t] = a;
  T->tv[3 * t + 1] = b;
  T->tv[3 * t + 2] = c;
  for (int i = 0; i < 3; i++) {
    T->tn[3 * t + i] = VF_NONE;
    T->tc[3 * t + i] = 0;
  }
  T->vt[a] = T->vt[b] = T->vt[c] = t;
  return t;
}

static int idx(const tr *T, uint32_t t, uint32_t v) {
  for (int i = 0; i < 3; i++)
    if (T->tv[3 * t + i] == v) return i;
  return -1;
}

/* In triangle t, the index i of the edge {x, y} (the vertex opposite it). */
static int edge_idx(const tr *T, uint32_t t, uint32_t x, uint32_t y) {
  for (int i = 0; i < 3; i++) {
    uint32_t a = T->tv[3 * t + (i + 1) % 3], b = T->tv[3 * t + (i + 2) % 3];
    if ((a == x && b == y) || (a == y && b == x)) return i;
  }
  return -1;
}

/* The triangles around vertex u into T->around. 0 ok, -1 oom. */
static int around(tr *T, uint32_t u) {
  T->around.n = 0;
  uint32_t t0 = T->vt[u], t = t0;
  do {
    if (vf_u32v_push(&T->around, t)) return -1;
    int k = idx(T, t, u);
    t = T->tn[3 * t + (k + 2) % 3]; /* across edge (u, next) */
  } while (t != VF_NONE && t != t0);
  if (t == VF_NONE) {
    t = t0;
    for (;;) {
      int k = idx(T, t, u);
      t = T->tn[3 * t + (k + 1) % 3]; /* across edge (prev, u) */
      if (t == VF_NONE) break;
      if (vf_u32v_push(&T->around, t)) return -1;
    }
  }
  return 0;
}

/* The triangle holding edge {u, v} and the edge's index there; -1 none, -2 oom. */
static int find_edge(tr *T, uint32_t u, uint32_t v, uint32_t *t) {
  if (around(T, u)) return -2;
  for (size_t q = 0; q < T->around.n; q++) {
    int i = edge_idx(T, T->around.v[q], u, v);
    if (i >= 0) {
      *t = T->around.v[q];
      return i;
    }
  }
  return -1;
}

static void set_nb(tr *T, uint32_t nb, uint32_t x, uint32_t y, uint32_t t) {
  if (nb == VF_NONE) return;
  int i = edge_idx(T, nb, x, y);
  if (i >= 0) T->tn[3 * nb + i] = t;
}

static void mark(tr *T, uint32_t t, int i) {
  T->tc[3 * t + i] = 1;
  uint32_t nb = T->tn[3 * t + i];
  if (nb != VF_NONE) {
    int j = edge_idx(T, nb, T->tv[3 * t + (i + 1) % 3], T->tv[3 * t + (i + 2) % 3]);
    if (j >= 0) T->tc[3 * nb + j] = 1;
  }
}

/* Flips the edge opposite vertex i1 of t1: the quad p e1 q e2 gets diagonal pq. */
static void flip(tr *T, uint32_t t1, int i1) {
  uint32_t t2 = T->tn[3 * t1 + i1];
  uint32_t p = T->tv[3 * t1 + i1], e1 = T->tv[3 * t1 + (i1 + 1) % 3], e2 = T->tv[3 * t1 + (i1 + 2) % 3];
  int i2 = edge_idx(T, t2, e1, e2);
  uint32_t q = T->tv[3 * t2 + i2];
  uint32_t n_e2p = T->tn[3 * t1 + (i1 + 1) % 3], n_pe1 = T->tn[3 * t1 + (i1 + 2) % 3];
  uint8_t c_e2p = T->tc[3 * t1 + (i1 + 1) % 3], c_pe1 = T->tc[3 * t1 + (i1 + 2) % 3];
  /* in t2 = (q, e2, e1): edge opposite e2 is (e1, q), opposite e1 is (q, e2) */
  int j_e2 = idx(T, t2, e2), j_e1 = idx(T, t2, e1);
  uint32_t n_e1q = T->tn[3 * t2 + j_e2], n_qe2 = T->tn[3 * t2 + j_e1];
  uint8_t c_e1q = T->tc[3 * t2 + j_e2], c_qe2 = T->tc[3 * t2 + j_e1];
  /* t1 = (p, e1, q), t2 = (q, e2, p) */
  uint32_t *a = T->tv + 3 * t1, *b = T->tv + 3 * t2;
  a[0] = p, a[1] = e1, a[2] = q;
  b[0] = q, b[1] = e2, b[2] = p;
  uint32_t *na = T->tn + 3 * t1, *nb = T->tn + 3 * t2;
  uint8_t *ca = T->tc + 3 * t1, *cb = T->tc + 3 * t2;
  na[0] = n_e1q, ca[0] = c_e1q;
  na[1] = t2, ca[1] = 0;
  na[2] = n_pe1, ca[2] = c_pe1;
  nb[0] = n_e2p, cb[0] = c_e2p;
  nb[1] = t1, cb[1] = 0;
  nb[2] = n_qe2, cb[2] = c_qe2;
  set_nb(T, n_e1q, e1, q, t1);
  set_nb(T, n_e2p, e2, p, t2);
  T->vt[p] = T->vt[e1] = t1;
  T->vt[q] = T->vt[e2] = t2;
}

/* Sweep triangulation of the projected vertices (sorted: ord). VF_FT_OK,
 * VF_FT_FLAT (all on one line) or VF_FT_NOMEM. */
static int sweep(tr *T, const uint32_t *ord) {
  uint32_t n = T->nv, k = 2;
  while (k < n && orient(T, ord[0], ord[1], ord[k]) == 0) k++;
  if (k >= n) return VF_FT_FLAT;
  uint32_t *hn = vf_alloc(n, sizeof *hn), *hp = vf_alloc(n, sizeof *hp), *ht = vf_alloc(n, sizeof *ht);
  int rc = VF_FT_NOMEM;
  if (!hn || !hp || !ht) goto out;
  int left = orient(T, ord[0], ord[1], ord[k]) > 0;
  uint32_t apex = ord[k], prev = VF_NONE;
  for (uint32_t i = 0; i + 1 < k; i++) {
    uint32_t a = ord[i], b = ord[i + 1];
    uint32_t t = left ? new_tri(T, a, b, apex) : new_tri(T, b, a, apex);
    if (t == VF_NONE) goto out;
    if (prev != VF_NONE) { /* shared edge (a, apex) */
      T->tn[3 * t + (left ? 1 : 0)] = prev;
      T->tn[3 * prev + (left ? 0 : 1)] = t;
    }
    prev = t;
    /* hull edge along the base: a -> b when apex is on the left, b -> a else */
    if (left) {
      hn[a] = b, hp[b] = a, ht[a] = t;
    } else {
      hn[b] = a, hp[a] = b, ht[b] = t;
    }
  }
  uint32_t first = ord[0], last = ord[k - 1];
  if (left) { /* ... -> last -> apex -> first */
    hn[last] = apex, hp[apex] = last, ht[last] = prev;
    hn[apex] = first, hp[first] = apex, ht[apex] = 0;
  } else { /* first -> apex -> last -> ... */
    hn[first] = apex, hp[apex] = first, ht[first] = 0;
    hn[apex] = last, hp[last] = apex, ht[apex] = prev;
  }
  for (uint32_t m = k + 1; m < n; m++) {
    uint32_t p = ord[m], L = ord[m - 1], s = L, e = L;
    while (orient(T, hp[s], s, p) < 0) s = hp[s];
    while (orient(T, e, hn[e], p) < 0) e = hn[e];
    uint32_t before = VF_NONE, t0 = VF_NONE;
    for (uint32_t u = s; u != e; u = hn[u]) {
      uint32_t w = hn[u], t = new_tri(T, w, u, p);
      if (t == VF_NONE) goto out;
      T->tn[3 * t + 2] = ht[u]; /* across (w, u) */
      set_nb(T, ht[u], u, w, t);
      if (before != VF_NONE) { /* shared edge (u, p) */
        T->tn[3 * t] = before;
        T->tn[3 * before + 1] = t;
      } else {
        t0 = t;
      }
      before = t;
    }
    if (t0 == VF_NONE) { /* p sees no hull edge: cannot happen for a point outside the hull */
      rc = VF_FT_FLAT;
      goto out;
    }
    hn[s] = p, hp[p] = s, ht[s] = t0;
    hn[p] = e, hp[e] = p, ht[p] = before;
  }
  rc = VF_FT_OK;
out:
  free(hn);
  free(hp);
  free(ht);
  return rc;
}

/* Exact "u lies strictly between a and b" for three collinear points. */
static int between(const tr *T, uint32_t a, uint32_t u, uint32_t b) {
  for (int c = 0; c < 2; c++) {
    int k = c ? T->ay : T->ax;
    double x = T->pt[a][k], y = T->pt[u][k], z = T->pt[b][k];
    if (x != z) return (x < y && y < z) || (z < y && y < x);
  }
  return 0;
}

/* Inserts constraint a-b. VF_FT_OK; VF_FT_ON_SEG (w: x, a, b), VF_FT_CROSS
 * (w: a, b, l, r) or VF_FT_NOMEM. probe: only report whether a-b can be
 * inserted without crossing a constraint or a vertex (1 yes) and the first
 * triangle it passes (*t0), inserting nothing. */
static int insert(tr *T, uint32_t a, uint32_t b, uint32_t w[4], int probe, uint32_t *t0) {
  uint32_t t;
  int i = find_edge(T, a, b, &t);
  if (i == -2) return VF_FT_NOMEM;
  if (i >= 0) {
    if (probe) {
      *t0 = t;
      return 1;
    }
    mark(T, t, i);
    return VF_FT_OK;
  }
  if (around(T, a)) return VF_FT_NOMEM;
  uint32_t start = VF_NONE, l = 0, r = 0;
  for (size_t q = 0; q < T->around.n && start == VF_NONE; q++) {
    uint32_t s = T->around.v[q];
    int k = idx(T, s, a);
    uint32_t u = T->tv[3 * s + (k + 1) % 3], x = T->tv[3 * s + (k + 2) % 3];
    int o1 = orient(T, a, u, b), o2 = orient(T, a, x, b);
    uint32_t on = o1 == 0 && between(T, a, u, b) ? u : o2 == 0 && between(T, a, x, b) ? x : VF_NONE;
    if (on != VF_NONE) {
      if (probe) return 0;
      w[0] = on, w[1] = a, w[2] = b;
      return VF_FT_ON_SEG;
    }
    if (o1 > 0 && o2 < 0) start = s, r = u, l = x;
  }
  if (start == VF_NONE) { /* not reached: b is a vertex, so inside the hull angle at a */
    if (probe) return 0;
    w[0] = a, w[1] = b;
    return VF_FT_CROSS;
  }
  if (probe) *t0 = start;
  T->queue.n = 0;
  uint32_t cur = start;
  for (;;) {
    int ei = edge_idx(T, cur, l, r);
    if (T->tc[3 * cur + ei]) {
      if (probe) return 0;
      w[0] = a, w[1] = b, w[2] = l, w[3] = r;
      return VF_FT_CROSS;
    }
    if (vf_u32v_push(&T->queue, l) || vf_u32v_push(&T->queue, r)) return VF_FT_NOMEM;
    uint32_t nx = T->tn[3 * cur + ei];
    if (nx == VF_NONE) { /* not reached: the walk cannot leave the hull before b */
      if (probe) return 0;
      w[0] = a, w[1] = b;
      return VF_FT_CROSS;
    }
    uint32_t x = T->tv[3 * nx] ^ T->tv[3 * nx + 1] ^ T->tv[3 * nx + 2] ^ l ^ r;
    if (x == b) break;
    int o = orient(T, a, b, x);
    if (o == 0) {
      if (probe) return 0;
      w[0] = x, w[1] = a, w[2] = b;
      return VF_FT_ON_SEG;
    }
    if (o > 0) l = x;
    else r = x;
    cur = nx;
  }
  if (probe) return 1;
  /* Sloan: flip crossing edges of convex quads until none crosses a-b */
  size_t head = 0;
  while (head < T->queue.n) {
    uint32_t el = T->queue.v[head], er = T->queue.v[head + 1];
    head += 2;
    uint32_t t1;
    int i1 = find_edge(T, el, er, &t1);
    if (i1 == -2) return VF_FT_NOMEM;
    if (i1 < 0) continue; /* already flipped away */
    uint32_t t2 = T->tn[3 * t1 + i1];
    uint32_t p = T->tv[3 * t1 + i1], q = T->tv[3 * t2 + edge_idx(T, t2, el, er)];
    int s1 = orient(T, p, q, el), s2 = orient(T, p, q, er);
    if (!((s1 > 0 && s2 < 0) || (s1 < 0 && s2 > 0))) { /* not strictly convex: later */
      if (vf_u32v_push(&T->queue, el) || vf_u32v_push(&T->queue, er)) return VF_FT_NOMEM;
      continue;
    }
    flip(T, t1, i1);
    if (p != a && p != b && q != a && q != b) {
      int op = orient(T, a, b, p), oq = orient(T, a, b, q);
      if ((op > 0 && oq < 0) || (op < 0 && oq > 0))
        if (vf_u32v_push(&T->queue, p) || vf_u32v_push(&T->queue, q)) return VF_FT_NOMEM;
    }
    if (head > 4096 && 2 * head > T->queue.n) { /* keep the queue short */
      memmove(T->queue.v, T->queue.v + head, (T->queue.n - head) * sizeof(uint32_t));
      T->queue.n -= head;
      head = 0;
    }
  }
  i = find_edge(T, a, b, &t);
  if (i == -2) return VF_FT_NOMEM;
  if (i < 0) return VF_FT_CROSS; /* not reached: the flips end with a-b an edge */
  mark(T, t, i);
  return VF_FT_OK;
}

/* Lawson's flips: every edge that is no constraint and not locally Delaunay
 * (the apex across it strictly inside the circumcircle) is flipped, until none
 * is left: the constrained Delaunay triangulation of the projection (ties
 * kept as they are). Flips never cross a constraint, so every cell keeps its
 * triangles. 0 ok, -1 oom. */
static int delaunize(tr *T) {
  vf_u32v q = {0};
  int rc = -1;
  for (uint32_t t = 0; t < T->nt; t++)
    for (int i = 0; i < 3; i++) {
      uint32_t nb = T->tn[3 * t + i];
      if (nb == VF_NONE || nb < t || T->tc[3 * t + i]) continue;
      if (vf_u32v_push(&q, T->tv[3 * t + (i + 1) % 3]) || vf_u32v_push(&q, T->tv[3 * t + (i + 2) % 3]))
        goto out;
    }
  while (q.n) {
    uint32_t y = q.v[--q.n], x = q.v[--q.n], t;
    int i = find_edge(T, x, y, &t);
    if (i == -2) goto out;
    if (i < 0 || T->tc[3 * t + i] || T->tn[3 * t + i] == VF_NONE) continue;
    uint32_t nb = T->tn[3 * t + i], p = T->tv[3 * t + i], e1 = T->tv[3 * t + (i + 1) % 3],
             e2 = T->tv[3 * t + (i + 2) % 3], o = T->tv[3 * nb + edge_idx(T, nb, e1, e2)];
    if (vf_incircle2d(T->nm, T->pt[p], T->pt[e1], T->pt[e2], T->pt[o], T->ax, T->ay) <= 0) continue;
    if (orient(T, p, o, e1) * orient(T, p, o, e2) >= 0) continue; /* not strictly convex */
    flip(T, t, i);
    uint32_t four[8] = {p, e1, e1, o, o, e2, e2, p};
    for (int k = 0; k < 8; k++)
      if (vf_u32v_push(&q, four[k])) goto out;
  }
  rc = 0;
out:
  vf_u32v_free(&q);
  return rc;
}

static int local_of(const uint32_t *vid, uint32_t nv, uint32_t id) {
  uint32_t lo = 0, hi = nv;
  while (lo < hi) {
    uint32_t m = (lo + hi) / 2;
    if (vid[m] < id) lo = m + 1;
    else hi = m;
  }
  return lo < nv && vid[lo] == id ? (int)lo : -1;
}

/* Merge sort of local ids by projected (x, y) (qsort has no context argument). */
static void sort_lex(uint32_t *o, uint32_t *tmp, uint32_t n, const double **pt, int ax, int ay) {
  if (n < 2) return;
  uint32_t h = n / 2;
  sort_lex(o, tmp, h, pt, ax, ay);
  sort_lex(o + h, tmp, n - h, pt, ax, ay);
  uint32_t i = 0, j = h, k = 0;
  while (i < h && j < n) {
    const double *a = pt[o[i]], *b = pt[o[j]];
    int le = a[ax] < b[ax] || (a[ax] == b[ax] && a[ay] <= b[ay]);
    tmp[k++] = le ? o[i++] : o[j++];
  }
  while (i < h) tmp[k++] = o[i++];
  while (j < n) tmp[k++] = o[j++];
  memcpy(o, tmp, n * sizeof *o);
}

static int cmp_u64(const void *x, const void *y) {
  uint64_t a = *(const uint64_t *)x, b = *(const uint64_t *)y;
  return (a > b) - (a < b);
}

int vf_ftri_build(vf_ftri *out, vf_num *nm, const vf_plc *p, uint32_t f, const uint32_t *cand,
                  uint32_t ncand) {
  memset(out, 0, sizeof *out);
  for (int i = 0; i < 4; i++) out->w[i] = VF_NONE;
  tr T;
  memset(&T, 0, sizeof T);
  T.nm = nm;
  /* projection: the largest exact component of the Newell normal */
  mpq_t nrm[3];
  for (int d = 0; d < 3; d++) mpq_init(nrm[d]);
  vf_facet_newell(p, f, nrm);
  int kz = vf_major_axis(nrm);
  int zero = !mpq_sgn(nrm[0]) && !mpq_sgn(nrm[1]) && !mpq_sgn(nrm[2]);
  for (int d = 0; d < 3; d++) mpq_clear(nrm[d]);
  if (zero) { /* no Newell normal (a polygon crossing itself): a plane its corners span */
    const uint32_t *fvv = p->fv + p->fvoff[f];
    uint32_t m = p->fvoff[f + 1] - p->fvoff[f];
    for (uint32_t i = 2; i < m && zero; i++)
      for (int d = 0; d < 3 && zero; d++)
        if (vf_orient2d(nm, p->xyz + 3 * (size_t)fvv[0], p->xyz + 3 * (size_t)fvv[1],
                        p->xyz + 3 * (size_t)fvv[i], (d + 1) % 3, (d + 2) % 3))
          kz = d, zero = 0;
  }
  T.ax = out->ax = (kz + 1) % 3;
  T.ay = out->ay = (kz + 2) % 3;
  /* local vertices: the facet's distinct vertices (sorted canonical ids) */
  uint32_t nv = p->fvoff[f + 1] - p->fvoff[f];
  const uint32_t *fv = p->fv + p->fvoff[f];
  T.nv = nv;
  T.vid = vf_alloc(nv, sizeof(uint32_t));
  T.pt = vf_alloc(nv, sizeof(double *));
  T.vt = vf_alloc(nv, sizeof(uint32_t));
  uint32_t *ord = vf_alloc(nv, sizeof(uint32_t)), *tmp = vf_alloc(nv, sizeof(uint32_t));
  uint32_t *comp = NULL, *stack = NULL;
  uint8_t *cout = NULL;
  int rc = VF_FT_NOMEM;
  if (!T.vid || !T.pt || !T.vt || !ord || !tmp) goto done;
  for (uint32_t i = 0; i < nv; i++) {
    T.vid[i] = fv[i];
    T.pt[i] = p->xyz + 3 * (size_t)fv[i];
    ord[i] = i;
  }
  sort_lex(ord, tmp, nv, T.pt, T.ax, T.ay);
  for (uint32_t i = 1; i < nv; i++) {
    const double *a = T.pt[ord[i - 1]], *b = T.pt[ord[i]];
    if (a[T.ax] == b[T.ax] && a[T.ay] == b[T.ay]) {
      out->w[0] = T.vid[ord[i - 1]];
      out->w[1] = T.vid[ord[i]];
      rc = VF_FT_FOLD;
      goto done;
    }
  }
  if (nv < 3) {
    rc = VF_FT_FLAT;
    goto done;
  }
  if ((rc = sweep(&T, ord)) != VF_FT_OK) goto done;
  /* the facet's own constraints: polygon edges (2-corner polygons included) */
  for (uint32_t q = p->fpoly[f]; q < p->fpoly[f + 1]; q++) {
    uint32_t k = p->pvert[q + 1] - p->pvert[q];
    const uint32_t *v = p->vert + p->pvert[q];
    uint32_t ned = k >= 3 ? k : (k == 2 ? 1 : 0);
    for (uint32_t j = 0; j < ned; j++) {
      int a = local_of(T.vid, nv, v[j]), b = local_of(T.vid, nv, v[(j + 1) % k]);
      if (a == b) continue;
      rc = insert(&T, (uint32_t)a, (uint32_t)b, out->w, 0, NULL);
      if (rc != VF_FT_OK) {
        for (int i = 0; i < 4; i++)
          if (out->w[i] != VF_NONE) out->w[i] = T.vid[out->w[i]];
        goto done;
      }
    }
  }
  /* cells: flood fill across edges that are no constraint */
  comp = vf_alloc(T.nt + 1, sizeof(uint32_t));
  stack = vf_alloc(T.nt + 1, sizeof(uint32_t));
  cout = vf_zalloc(T.nt + 1, 1);
  rc = VF_FT_NOMEM;
  if (!comp || !stack || !cout) goto done;
  for (uint32_t t = 0; t < T.nt; t++) comp[t] = VF_NONE;
  uint32_t nc = 0;
  for (uint32_t s = 0; s < T.nt; s++) {
    if (comp[s] != VF_NONE) continue;
    size_t sp = 0;
    stack[sp++] = s;
    comp[s] = nc;
    while (sp) {
      uint32_t t = stack[--sp];
      for (int i = 0; i < 3; i++) {
        if (T.tc[3 * t + i]) continue;
        uint32_t nb = T.tn[3 * t + i];
        if (nb == VF_NONE) cout[nc] = 1; /* reaches the unbounded cell */
        else if (comp[nb] == VF_NONE) comp[nb] = nc, stack[sp++] = nb;
      }
    }
    nc++;
  }
  /* facet hole points: their cells are out */
  for (uint32_t h = p->fhole[f]; h < p->fhole[f + 1]; h++) {
    const double *x = p->fhole_xyz + 3 * (size_t)h;
    for (uint32_t t = 0; t < T.nt; t++) {
      const uint32_t *v = T.tv + 3 * t;
      int o[3];
      for (int i = 0; i < 3; i++)
        o[i] = vf_orient2d(nm, T.pt[v[(i + 1) % 3]], T.pt[v[(i + 2) % 3]], x, T.ax, T.ay);
      if (o[0] < 0 || o[1] < 0 || o[2] < 0) continue;
      int zeros = (o[0] == 0) + (o[1] == 0) + (o[2] == 0);
      int on_con = 0;
      for (int i = 0; i < 3; i++)
        if (o[i] == 0 && T.tc[3 * t + i]) on_con = 1;
      if (zeros >= 2 || on_con) { /* on a vertex or a constraint: no cell */
        out->w[0] = h - p->fhole[f];
        rc = VF_FT_HOLE;
        goto done;
      }
      cout[comp[t]] = 1;
      break;
    }
  }
  /* in-facet constraints: candidates whose interior lies in the region */
  for (uint32_t c = 0; c < ncand; c++) {
    int a = local_of(T.vid, nv, cand[2 * c]), b = local_of(T.vid, nv, cand[2 * c + 1]);
    if (a < 0 || b < 0 || a == b) continue;
    uint32_t t0 = VF_NONE;
    int can = insert(&T, (uint32_t)a, (uint32_t)b, out->w, 1, &t0);
    if (can < 0 || can == VF_FT_NOMEM) goto done;
    if (can != 1 || t0 == VF_NONE || cout[comp[t0]]) continue;
    /* its flips stay inside one cell: comp[] of the flipped triangles holds */
    int r2 = insert(&T, (uint32_t)a, (uint32_t)b, out->w, 0, NULL);
    if (r2 != VF_FT_OK) {
      rc = r2;
      goto done;
    }
  }
  for (int i = 0; i < 4; i++) out->w[i] = VF_NONE;
  if (delaunize(&T)) {
    rc = VF_FT_NOMEM;
    goto done;
  }
  /* output */
  rc = VF_FT_NOMEM;
  out->tri = vf_alloc(3 * (size_t)T.nt + 1, sizeof(uint32_t));
  out->con = vf_alloc(3 * (size_t)T.nt + 1, sizeof(uint64_t));
  if (!out->tri || !out->con) goto done;
  for (uint32_t t = 0; t < T.nt; t++) {
    if (!cout[comp[t]])
      for (int i = 0; i < 3; i++) out->tri[3 * (size_t)out->ntri + i] = T.vid[T.tv[3 * t + i]];
    if (!cout[comp[t]]) out->ntri++;
    for (int i = 0; i < 3; i++)
      if (T.tc[3 * t + i]) {
        uint32_t x = T.vid[T.tv[3 * t + (i + 1) % 3]], y = T.vid[T.tv[3 * t + (i + 2) % 3]];
        out->con[out->ncon++] = x < y ? (uint64_t)x << 32 | y : (uint64_t)y << 32 | x;
      }
  }
  /* every constraint edge is listed from each of its (one or two) triangles */
  qsort(out->con, out->ncon, sizeof(uint64_t), cmp_u64);
  uint32_t w = 0;
  for (uint32_t i = 0; i < out->ncon; i++)
    if (!w || out->con[i] != out->con[w - 1]) out->con[w++] = out->con[i];
  out->ncon = w;
  rc = VF_FT_OK;
done:
  free(T.vid);
  free(T.pt);
  free(T.vt);
  free(T.tv);
  free(T.tn);
  free(T.tc);
  vf_u32v_free(&T.around);
  vf_u32v_free(&T.queue);
  free(ord);
  free(tmp);
  free(comp);
  free(stack);
  free(cout);
  return rc;
}

void vf_ftri_free(vf_ftri *t) {
  free(t->tri);
  free(t->con);
  memset(t, 0, sizeof *t);
}
