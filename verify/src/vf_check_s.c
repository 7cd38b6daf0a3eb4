/* vf_check_s.c -- check S: every input segment is a chain of mesh edges
 * a = v0, v1, .., vk = b whose interior vertices are Steiner points within the
 * tolerance of segment ab, strictly increasing along it (exact rationals).
 * A segment with no chain may have been merged away (see vf_geom.h,
 * vf_merge_ok): only a non-explicit segment of exactly two facets that pass the
 * merge criterion; any other missing segment is a failure. A segment of two
 * such facets that is a chain is kept (its Steiner points are segment
 * points) but marked as no constraint of the facets (state 3). Chains are
 * found by walk_segment; a Steiner point two walks take is given, in a second
 * pass, to the segment whose line is nearer (vf_check_s). In carved mode a
 * segment with no chain that meets no closed tet of the mesh but at its ends,
 * mesh vertices outside whose tets it leaves, lies outside the closure of the
 * meshed domain but for those ends (state 4, seg_outside): it is no
 * constraint of the mesh; its chain is recorded as the bare pair a, b (no
 * mesh edge, no subsegment) so that F finds the facet cells beside it, which
 * must then be absent with the regions on both sides outside the mesh. */
#include "vf_verify.h"

#include "vf_angle.h"
#include "vf_geom.h"
#include "vf_locate.h"
#include "vf_maudit.h"
#include "vf_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define P(v) (m->xyz + 3 * (size_t)(v))

/* One merge decision per facet pair (segments share pairs): the pairs of
 * every non-explicit segment on exactly two facets (with the mesher's claims
 * rep, only those it merged: the others are constraints whatever the
 * criterion says), sorted, decided once (floating-point pre-rejection, then
 * exact). */
typedef struct mpair {
  uint64_t key; /* F << 32 | G, F < G */
  int ok;
  double dev;
} mpair;

static int mpair_cmp(const void *a, const void *b) {
  const mpair *x = a, *y = b;
  return (x->key > y->key) - (x->key < y->key);
}

static mpair *merge_pairs(vf_state *st, double tol, const uint32_t *rep, size_t *np) {
  const vf_plc *p = st->plc;
  size_t n = 0;
  for (uint32_t s = 0; s < p->nsegs; s++)
    n += !p->seg_explicit[s] && p->sfoff[s + 1] - p->sfoff[s] == 2;
  mpair *mp = vf_alloc(n + 1, sizeof *mp);
  if (!mp) return NULL;
  n = 0;
  for (uint32_t s = 0; s < p->nsegs; s++)
    if (!p->seg_explicit[s] && p->sfoff[s + 1] - p->sfoff[s] == 2 &&
        (!rep || rep[p->sf[p->sfoff[s]]] == rep[p->sf[p->sfoff[s] + 1]])) {
      uint64_t f = p->sf[p->sfoff[s]], g = p->sf[p->sfoff[s] + 1];
      mp[n].key = f < g ? f << 32 | g : g << 32 | f;
      mp[n].ok = -1;
      mp[n++].dev = INFINITY;
    }
  qsort(mp, n, sizeof *mp, mpair_cmp);
  size_t w = 0;
  for (size_t i = 0; i < n; i++)
    if (i == 0 || mp[i].key != mp[w - 1].key) mp[w++] = mp[i];
  mpq_t nf[3], ng[3];
  vf_q3_init(nf);
  vf_q3_init(ng);
  for (size_t i = 0; i < w; i++) {
    uint32_t f = (uint32_t)(mp[i].key >> 32), g = (uint32_t)mp[i].key;
    /* the filter in doubles decides when it can (its bounds need the
     * coordinates in the filter's range); vf_merge_ok decides the rest */
    mp[i].ok = st->num.filter_ok ? vf_merge_maybe(p, f, g, tol, &mp[i].dev) : 1;
    if (mp[i].ok != 1) {
      mp[i].ok = mp[i].ok == 2;
      continue;
    }
    if (vf_facet_normal(st, f, nf) || vf_facet_normal(st, g, ng)) {
      free(mp);
      mp = NULL;
      break;
    }
    mp[i].ok = vf_merge_ok(p, f, g, nf, ng, tol, &mp[i].dev);
  }
  vf_q3_clear(nf);
  vf_q3_clear(ng);
  if (!mp) return NULL;
  *np = w;
  return mp;
}

/* Whether segment s's two facets may be merged (and the deviation). */
static int seg_mergeable(const vf_plc *p, const mpair *mp, size_t np, uint32_t s, double *dev) {
  *dev = INFINITY;
  if (p->seg_explicit[s] || p->sfoff[s + 1] - p->sfoff[s] != 2) return 0;
  uint64_t f = p->sf[p->sfoff[s]], g = p->sf[p->sfoff[s] + 1];
  mpair key = {f < g ? f << 32 | g : g << 32 | f, 0, 0};
  const mpair *x = bsearch(&key, mp, np, sizeof *mp, mpair_cmp);
  if (!x) return 0;
  *dev = x->dev;
  return x->ok;
}

/* Order of (key, value) uint64 pairs by key then value. */
static int cmp16(const void *a, const void *b) {
  const uint64_t *x = a, *y = b;
  if (x[0] != y[0]) return x[0] < y[0] ? -1 : 1;
  return (x[1] > y[1]) - (x[1] < y[1]);
}

/* Scratch of the segment walk (kept across segments). */
typedef struct swalk {
  vf_u32v nbr;      /* neighbours of the vertex being expanded */
  vf_u32v cand;     /* candidates of every open frame, each frame's sorted by t */
  vf_u32v frame;    /* 3 per frame: first, next and end of its candidates */
  uint32_t *dead;   /* per mesh point: 1 + the last segment it was a dead end of */
  mpq_t *t;         /* the candidates' parameters while one frame is sorted */
  uint32_t *id, *ord;
  size_t tcap;
  mpq_t tv, l2;
  int choice;       /* this segment: b was a candidate beside Steiner candidates */
  uint64_t *ekey;   /* the .edge rows (min << 32 | max), sorted: the mesher's claim */
  size_t nekey;
  const uint32_t *forbid; /* per mesh point: the only segment that may take it (VF_NONE:
                             any), or NULL */
  int listed_only;  /* walk only along edges the .edge file lists (the mesher's claim) */
  double tol;       /* the segment's tolerance (vf_seg_tol) */
} swalk;

static void swalk_free(swalk *wk) {
  vf_u32v_free(&wk->nbr);
  vf_u32v_free(&wk->cand);
  vf_u32v_free(&wk->frame);
  free(wk->dead);
  for (size_t i = 0; i < wk->tcap; i++) mpq_clear(wk->t[i]);
  free(wk->t);
  free(wk->id);
  free(wk->ord);
  free(wk->ekey);
  mpq_clears(wk->tv, wk->l2, NULL);
}

static int cmp_u64(const void *a, const void *b) {
  uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return (x > y) - (x < y);
}

/* 1 when the .edge file lists edge uv. */
static int listed(const swalk *wk, uint32_t u, uint32_t v) {
  uint64_t key = u < v ? (uint64_t)u << 32 | v : (uint64_t)v << 32 | u;
  return wk->nekey && bsearch(&key, wk->ekey, wk->nekey, sizeof key, cmp_u64) != NULL;
}

/* Pushes the frame of chain vertex v of segment s = ab: its possible next
 * vertices in the order they are tried -- b itself when vb is a mesh edge,
 * then the Steiner neighbours within the tolerance of line ab whose
 * parameter lies strictly between v's and b's and that are no known dead
 * end: those joined to v by an edge the .edge file lists (the mesher's
 * subsegments, a guide only: the chain is checked the same way) first, each
 * kind nearest first; with st->walk_finest b comes last (the chain through
 * every such point). 0 ok, -1 out of memory. */
static int walk_expand(vf_state *st, swalk *wk, uint32_t s, uint32_t v, uint32_t a, uint32_t b) {
  const vf_mesh *m = st->mesh;
  const double *A = P(a), *B = P(b);
  double dist;
  if (v == a)
    mpq_set_ui(wk->tv, 0, 1);
  else
    (void)vf_seg_locate(A, B, P(v), wk->tol, wk->tv, &dist);
  if (vf_topo_neighbours(&st->topo, m, v, &wk->nbr)) return -1;
  /* a point within tol of the line with its parameter in (0, |b-a|^2) is
   * within tol of the segment, so inside the segment's box grown by tol; the
   * margin also covers the rounding of the box bounds (2^-49 relative) */
  double lo[3], hi[3];
  for (int d = 0; d < 3; d++) {
    double x = A[d] < B[d] ? A[d] : B[d], y = A[d] < B[d] ? B[d] : A[d];
    double mg = 2 * wk->tol + (fabs(x) + fabs(y)) * 0x1p-49;
    lo[d] = x - mg;
    hi[d] = y + mg;
  }
  uint32_t n = 0;
  for (size_t k = 0; k < wk->nbr.n; k++) {
    uint32_t w = wk->nbr.v[k];
    if (st->mesh2plc[w] != VF_NONE || wk->dead[w] == s + 1) continue; /* input vertices are never interior */
    if (wk->forbid && wk->forbid[w] != VF_NONE && wk->forbid[w] != s) continue;
    const double *W = P(w);
    if (W[0] < lo[0] || W[0] > hi[0] || W[1] < lo[1] || W[1] > hi[1] || W[2] < lo[2] ||
        W[2] > hi[2])
      continue;
    if (n >= wk->tcap) {
      size_t nc = wk->tcap ? 2 * wk->tcap : 16;
      mpq_t *nt = realloc(wk->t, nc * sizeof(mpq_t));
      if (!nt) return -1;
      wk->t = nt;
      for (size_t i = wk->tcap; i < nc; i++) mpq_init(wk->t[i]);
      wk->tcap = nc;
      uint32_t *ni = realloc(wk->id, nc * sizeof(uint32_t)), *no;
      if (!ni) return -1;
      wk->id = ni;
      no = realloc(wk->ord, nc * sizeof(uint32_t));
      if (!no) return -1;
      wk->ord = no;
    }
    if (!vf_seg_locate(A, B, W, wk->tol, wk->t[n], &dist)) continue;
    if (mpq_cmp(wk->t[n], wk->tv) <= 0 || mpq_cmp(wk->t[n], wk->l2) >= 0) continue;
    wk->id[n] = w;
    /* insertion: edges the .edge file lists first, then by t; equal keys keep
     * id order (nbr is ascending) */
    uint32_t i = n;
    int ln = listed(wk, v, w);
    if (wk->listed_only && !ln) continue;
    while (i > 0) {
      uint32_t o = wk->ord[i - 1];
      int lso = listed(wk, v, wk->id[o]);
      if (lso > ln || (lso == ln && mpq_cmp(wk->t[o], wk->t[n]) <= 0)) break;
      wk->ord[i] = o;
      i--;
    }
    wk->ord[i] = n++;
  }
  uint32_t c0 = (uint32_t)wk->cand.n;
  int to_b = vf_topo_edge_tet(&st->topo, m, v, b) != VF_NONE && (!wk->listed_only || listed(wk, v, b));
  if (to_b && n) wk->choice = 1;
  if (to_b && !st->walk_finest && vf_u32v_push(&wk->cand, b)) return -1;
  for (uint32_t i = 0; i < n; i++)
    if (vf_u32v_push(&wk->cand, wk->id[wk->ord[i]])) return -1;
  if (to_b && st->walk_finest && vf_u32v_push(&wk->cand, b)) return -1;
  if (vf_u32v_push(&wk->frame, c0) || vf_u32v_push(&wk->frame, c0) ||
      vf_u32v_push(&wk->frame, (uint32_t)wk->cand.n))
    return -1;
  return 0;
}

/* Finds the chain of segment s = ab: a path of mesh edges a, v1, .., b whose
 * interior vertices are Steiner points within the tolerance of line ab with
 * strictly increasing parameters. Depth first, in walk_expand's order, with
 * backtracking: a Steiner point from which b cannot be reached (a point
 * within the tolerance that is no vertex of the chain) is left and the next
 * candidate tried, and remembered as a dead end (its candidates depend on it
 * alone). b is taken as soon as it is a neighbour: a Steiner point a few ulps
 * off the line beside an edge xb is then no vertex of the chain (it is in a
 * facet's tiling, N accepts it as a segment point: vf_check_n.c); when F
 * fails that way, S runs again with st->walk_finest (b last: the chain
 * through the point) and F with it (vf_verify.c). Appends the
 * chain to ch (a first) and returns 1; else appends nothing, returns 0 and
 * *stop = the last vertex the walk reached; -1 out of memory. */
static int walk_segment(vf_state *st, swalk *wk, uint32_t s, uint32_t a, uint32_t b, vf_u32v *ch,
                        uint32_t *stop) {
  const vf_mesh *m = st->mesh;
  size_t start = ch->n;
  wk->cand.n = wk->frame.n = 0;
  wk->choice = 0;
  wk->tol = vf_seg_tol(st, P(a), P(b));
  vf_seg_len2(P(a), P(b), wk->l2);
  *stop = a;
  if (vf_u32v_push(ch, a) || walk_expand(st, wk, s, a, a, b)) return -1;
  while (wk->frame.n) {
    uint32_t *fr = wk->frame.v + wk->frame.n - 3;
    if (fr[1] == fr[2]) { /* every way on from this vertex is a dead end */
      wk->dead[ch->v[ch->n - 1]] = s + 1;
      wk->cand.n = fr[0]; /* its children's frames are gone already */
      wk->frame.n -= 3;
      ch->n--;
      continue;
    }
    uint32_t w = wk->cand.v[fr[1]++];
    if (w == b) {
      if (vf_u32v_push(ch, b)) return -1;
      return 1;
    }
    if (wk->dead[w] == s + 1) continue;
    if (vf_u32v_push(ch, w)) return -1;
    *stop = w;
    if (walk_expand(st, wk, s, w, a, b)) return -1;
  }
  ch->n = start;
  return 0;
}

/* The mesher's .edge rows are its claim of the subsegments: every row must
 * be a subsegment of a segment's chain (distinct rows). The one exception is
 * a file that lists every mesh edge once (TetGen -e): it claims nothing,
 * and then every row must only be a mesh edge. A failure of S; -1 oom. */
static int check_edge_rows(vf_state *st, vf_result *r) {
  const vf_mesh *m = st->mesh;
  char b1[128], b2[128];
  uint64_t *key = vf_alloc((size_t)m->nedges + 1, sizeof(uint64_t));
  if (!key) return -1;
  uint64_t nk = 0, listed_ok = 0, not_edges = 0;
  for (uint32_t e = 0; e < m->nedges; e++) {
    uint32_t x = m->edge[2 * e], y = m->edge[2 * e + 1];
    if (x == VF_BADID || y == VF_BADID || x == y) continue; /* V reported it */
    key[nk++] = x < y ? ((uint64_t)x << 32 | y) : ((uint64_t)y << 32 | x);
    if (vf_topo_edge_tet(&st->topo, m, x, y) == VF_NONE) not_edges++;
  }
  if (vf_sort_u64(key, nk, NULL)) {
    free(key);
    return -1;
  }
  uint64_t dup = 0;
  for (uint64_t i = 1; i < nk; i++) dup += key[i] == key[i - 1];
  int all_edges = nk == m->nedges && !dup && !not_edges && nk == st->topo.nedges;
  for (uint32_t e = 0; e < m->nedges; e++) {
    uint32_t x = m->edge[2 * e], y = m->edge[2 * e + 1];
    if (x == VF_BADID || y == VF_BADID || x == y) continue;
    uint64_t k = x < y ? ((uint64_t)x << 32 | y) : ((uint64_t)y << 32 | x);
    size_t l = vf_sub_lower(st, k);
    if (l < st->nsub && st->sub_key[l] == k) {
      listed_ok++;
      continue;
    }
    if (all_edges) continue;
    vf_fail(r, ".edge row %u (%s, %s) is %s", e + m->base, vf_pt(st, x, b1, sizeof b1),
            vf_pt(st, y, b2, sizeof b2),
            vf_topo_edge_tet(&st->topo, m, x, y) == VF_NONE ? "not a mesh edge"
                                                            : "not a subsegment of any segment");
  }
  if (dup && !all_edges) vf_fail(r, ".edge lists %llu edges twice", (unsigned long long)dup);
  vf_info(r, "edge_file_rows=%u on_segments=%llu not_subsegments=%llu subsegments=%zu%s", m->nedges,
          (unsigned long long)listed_ok, (unsigned long long)(nk - listed_ok), st->nsub,
          all_edges ? " edge_file=all_mesh_edges" : "");
  free(key);
  return 0;
}

/* ------------------------------------------------------------ claims */

/* The mesher's claims (cdt3's PREFIX.claims): per segment, the Steiner
 * points claimed on it, in CSR form; a claim naming no segment of the PLC, or
 * an input point, is a failure. 0 ok, -1 oom. */
typedef struct sclaims {
  uint32_t *rep;     /* per facet: the lowest facet of the merged facet the mesher put it in */
  uint32_t *off, *pt;
  mpq_t *t;          /* scratch: parameters of one segment's points */
  uint32_t *ord, *tmp;
  size_t cap;
} sclaims;

static void sclaims_free(sclaims *sc) {
  free(sc->rep);
  free(sc->off);
  free(sc->pt);
  for (size_t i = 0; i < sc->cap; i++) mpq_clear(sc->t[i]);
  free(sc->t);
  free(sc->ord);
  free(sc->tmp);
}

static int sclaims_build(vf_state *st, sclaims *sc, vf_result *r) {
  const vf_mesh *m = st->mesh;
  const vf_plc *p = st->plc;
  char b1[128];
  uint32_t *seg = vf_alloc((size_t)m->npoints + 1, sizeof(uint32_t));
  sc->off = vf_zalloc((size_t)p->nsegs + 2, sizeof(uint32_t));
  sc->rep = vf_alloc((size_t)p->nfacets + 1, sizeof(uint32_t));
  if (!seg || !sc->off || !sc->rep) {
    free(seg);
    return -1;
  }
  for (uint32_t f = 0; f < p->nfacets; f++) sc->rep[f] = f;
  for (uint32_t i = 0; i < m->nclaim_merge; i++) {
    uint32_t f = m->claim_merge[2 * i], g = m->claim_merge[2 * i + 1];
    if (f >= p->nfacets || g >= p->nfacets) {
      vf_fail(r, "claims: facet %llu is claimed merged into facet %llu; the PLC has %u facets",
              (unsigned long long)f + 1, (unsigned long long)g + 1, p->nfacets);
      continue;
    }
    sc->rep[f] = g;
  }
  for (uint32_t v = 0; v < m->npoints; v++) {
    seg[v] = VF_NONE;
    if (m->claim_kind[v] != 1) continue;
    uint32_t a = m->claim_car[2 * (size_t)v], b = m->claim_car[2 * (size_t)v + 1];
    uint32_t s = a < p->npoints && b < p->npoints ? vf_plc_find_seg(p, p->canon[a], p->canon[b])
                                                    : VF_NONE;
    if (s == VF_NONE || st->mesh2plc[v] != VF_NONE) {
      vf_fail(r, "claims: point %s is claimed on %llu - %llu, %s", vf_pt(st, v, b1, sizeof b1),
              (unsigned long long)a + 1, (unsigned long long)b + 1,
              s == VF_NONE ? "which is no segment of the PLC" : "but it is an input point");
      continue;
    }
    seg[v] = s;
    sc->off[s + 2]++;
  }
  for (uint32_t s = 0; s < p->nsegs; s++) sc->off[s + 2] += sc->off[s + 1];
  sc->pt = vf_alloc((size_t)sc->off[p->nsegs + 1] + 1, sizeof(uint32_t));
  if (!sc->pt) {
    free(seg);
    return -1;
  }
  for (uint32_t v = 0; v < m->npoints; v++)
    if (seg[v] != VF_NONE) sc->pt[sc->off[seg[v] + 1]++] = v;
  free(seg);
  return 0;
}

/* 1 when segment s lies on exactly two facets, is not explicit, and the
 * mesher claims the two merged into one facet. */
static int claimed_merged(const vf_plc *p, const sclaims *sc, uint32_t s) {
  if (p->seg_explicit[s] || p->sfoff[s + 1] - p->sfoff[s] != 2) return 0;
  return sc->rep[p->sf[p->sfoff[s]]] == sc->rep[p->sf[p->sfoff[s] + 1]];
}

/* Stable merge sort of n indices by sc->t (exact). */
static void sort_by_t(sclaims *sc, uint32_t n) {
  uint32_t *a = sc->ord, *b = sc->tmp;
  for (uint32_t w = 1; w < n; w *= 2) {
    for (uint32_t lo = 0; lo < n; lo += 2 * w) {
      uint32_t mid = lo + w < n ? lo + w : n, hi = lo + 2 * w < n ? lo + 2 * w : n;
      uint32_t i = lo, j = mid, k = lo;
      while (i < mid && j < hi) b[k++] = mpq_cmp(sc->t[a[j]], sc->t[a[i]]) < 0 ? a[j++] : a[i++];
      while (i < mid) b[k++] = a[i++];
      while (j < hi) b[k++] = a[j++];
    }
    uint32_t *x = a;
    a = b;
    b = x;
  }
  if (a != sc->ord) memcpy(sc->ord, a, n * sizeof(uint32_t));
}

/* The chain of segment s = ab from its claimed points: each within the
 * segment's tolerance of its line with its parameter strictly inside the
 * segment, all distinct, in order, consecutive ones joined by mesh edges.
 * Appends the chain (a first) and returns 1; 0 when no point is claimed and
 * ab is no edge (missing: maybe merged away); 2 when the claimed chain does
 * not hold (reported, nothing appended); -1 oom. */
static int claim_segment(vf_state *st, sclaims *sc, uint32_t s, uint32_t a, uint32_t b, double tol,
                         vf_u32v *ch, uint32_t *stop) {
  const vf_mesh *m = st->mesh;
  vf_result *r = &st->res[VF_CS];
  char b1[128], b2[128], b3[128], b4[128];
  uint32_t n = sc->off[s + 1] - sc->off[s];
  const uint32_t *pt = sc->pt + sc->off[s];
  *stop = a;
  if (n > sc->cap) {
    size_t nc = 2 * (size_t)n + 16;
    mpq_t *nt = realloc(sc->t, nc * sizeof(mpq_t));
    if (!nt) return -1;
    sc->t = nt;
    for (size_t i = sc->cap; i < nc; i++) mpq_init(sc->t[i]);
    sc->cap = nc;
    uint32_t *no = realloc(sc->ord, nc * sizeof(uint32_t)), *nm;
    if (!no) return -1;
    sc->ord = no;
    nm = realloc(sc->tmp, nc * sizeof(uint32_t));
    if (!nm) return -1;
    sc->tmp = nm;
  }
  int bad = 0;
  mpq_t l2;
  mpq_init(l2);
  if (n) vf_seg_len2(P(a), P(b), l2); /* only claimed points are compared with it */
  for (uint32_t i = 0; i < n && !bad; i++) {
    double dist;
    sc->ord[i] = i;
    if (!vf_seg_locate(P(a), P(b), P(pt[i]), tol, sc->t[i], &dist) || mpq_sgn(sc->t[i]) <= 0 ||
        mpq_cmp(sc->t[i], l2) >= 0) {
      bad = 1;
      vf_fail(r, "claims: point %s is claimed on segment %s - %s but is %.3g off it or beyond an "
                 "end (tolerance %.3g)",
              vf_pt(st, pt[i], b1, sizeof b1), vf_pt(st, a, b2, sizeof b2),
              vf_pt(st, b, b3, sizeof b3), dist, tol);
    }
  }
  mpq_clear(l2);
  if (bad) return 2;
  if (!n) {
    if (vf_topo_edge_tet(&st->topo, m, a, b) == VF_NONE) return 0;
    if (vf_u32v_push(ch, a) || vf_u32v_push(ch, b)) return -1;
    return 1;
  }
  sort_by_t(sc, n);
  uint32_t prev = a;
  for (uint32_t i = 0; i <= n; i++) {
    uint32_t w = i < n ? pt[sc->ord[i]] : b;
    if (i > 0 && i < n && mpq_cmp(sc->t[sc->ord[i]], sc->t[sc->ord[i - 1]]) == 0) {
      vf_fail(r, "claims: points %s and %s are at one place of segment %s - %s",
              vf_pt(st, prev, b1, sizeof b1), vf_pt(st, w, b2, sizeof b2), vf_pt(st, a, b3, sizeof b3),
              vf_pt(st, b, b4, sizeof b4));
      return 2;
    }
    if (vf_topo_edge_tet(&st->topo, m, prev, w) == VF_NONE) {
      vf_fail(r, "claims: segment %s - %s: its claimed points in order are not a chain of mesh "
                 "edges (%s to %s is no edge)",
              vf_pt(st, a, b1, sizeof b1), vf_pt(st, b, b2, sizeof b2), vf_pt(st, prev, b3, sizeof b3),
              vf_pt(st, w, b4, sizeof b4));
      *stop = prev;
      return 2;
    }
    prev = w;
  }
  if (vf_u32v_push(ch, a)) return -1;
  for (uint32_t i = 0; i < n; i++)
    if (vf_u32v_push(ch, pt[sc->ord[i]])) return -1;
  if (vf_u32v_push(ch, b)) return -1;
  return 1;
}

/* ------------------------------------------------------------ outside */

/* 1 when x lies in the closed box of pq in coordinates i, j. */
static int in_box2(const double *p, const double *q, const double *x, int i, int j) {
  return (p[i] < q[i] ? p[i] <= x[i] && x[i] <= q[i] : q[i] <= x[i] && x[i] <= p[i]) &&
         (p[j] < q[j] ? p[j] <= x[j] && x[j] <= q[j] : q[j] <= x[j] && x[j] <= p[j]);
}

/* 1 when the closed segments pq and uv meet, in the projection on (i, j),
 * exactly (collinear overlaps and touching ends included). */
static int segs_meet2(vf_num *nm, const double *p, const double *q, const double *u,
                      const double *v, int i, int j) {
  int d1 = vf_orient2d(nm, p, q, u, i, j), d2 = vf_orient2d(nm, p, q, v, i, j);
  int d3 = vf_orient2d(nm, u, v, p, i, j), d4 = vf_orient2d(nm, u, v, q, i, j);
  if (d1 * d2 < 0 && d3 * d4 < 0) return 1;
  return (d1 == 0 && in_box2(p, q, u, i, j)) || (d2 == 0 && in_box2(p, q, v, i, j)) ||
         (d3 == 0 && in_box2(u, v, p, i, j)) || (d4 == 0 && in_box2(u, v, q, i, j));
}

/* 1 when the closed segment pq meets the closed triangle abc (not
 * degenerate: a face of a positive tet), exactly. When pq reaches the plane
 * of abc at one point, that point is in the closed triangle exactly when the
 * three orientations of line pq against the triangle's edges do not differ
 * strictly in sign; when pq lies in the plane, the question is asked in a
 * projection in which abc keeps nonzero area (one-to-one on the plane). */
static int seg_meets_tri(vf_num *nm, const double *p, const double *q, const double *a,
                         const double *b, const double *c) {
  int o1 = vf_orient3d(nm, a, b, c, p), o2 = vf_orient3d(nm, a, b, c, q);
  if (o1 * o2 > 0) return 0;
  if (o1 || o2) {
    int s1 = vf_orient3d(nm, p, q, a, b), s2 = vf_orient3d(nm, p, q, b, c);
    int s3 = vf_orient3d(nm, p, q, c, a);
    return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
  }
  for (int k = 0; k < 3; k++) {
    int i = k, j = (k + 1) % 3;
    int sg = vf_orient2d(nm, a, b, c, i, j);
    if (!sg) continue;
    const double *x[2] = {p, q};
    for (int e = 0; e < 2; e++)
      if (vf_orient2d(nm, a, b, x[e], i, j) * sg >= 0 && vf_orient2d(nm, b, c, x[e], i, j) * sg >= 0 &&
          vf_orient2d(nm, c, a, x[e], i, j) * sg >= 0)
        return 1;
    return segs_meet2(nm, p, q, a, b, i, j) || segs_meet2(nm, p, q, b, c, i, j) ||
           segs_meet2(nm, p, q, c, a, i, j);
  }
  return 1; /* unreachable for a face of a positive tet; "meets" is the safe answer */
}

/* 1 when the closed segment pq (ends the mesh points a, b) meets the closed
 * tet t (positively oriented) anywhere but at an end that is a vertex of t.
 * A tet not incident to a or b: an end inside it, or else the segment
 * crosses its boundary. A tet with vertex a (not b): t lies in its closed
 * cone at a, the intersection of the closed half-spaces of its three faces
 * through a; when q is strictly beyond one of those faces, every point of
 * the segment but a is strictly beyond it too, so the segment meets t only
 * at a (0); when q is in the closed cone (on a face's plane included), the
 * points of the segment near a are in t (1). A tet with both a and b: the
 * segment is its edge (1). */
static int seg_meets_tet(vf_num *nm, const vf_mesh *m, uint32_t t, uint32_t a, uint32_t b,
                         const double *p, const double *q) {
  const uint32_t *tv = m->tet + 4 * (size_t)t;
  int ia = -1, ib = -1;
  for (int i = 0; i < 4; i++) {
    if (tv[i] == a) ia = i;
    if (tv[i] == b) ib = i;
  }
  if (ia >= 0 && ib >= 0) return 1;
  if (ia >= 0 || ib >= 0) {
    int iv = ia >= 0 ? ia : ib;
    const double *far = ia >= 0 ? q : p;
    for (int i = 0; i < 4; i++) {
      if (i == iv) continue; /* the faces opposite the other vertices hold tv[iv] */
      const int *o = VF_FACE_OUT[i];
      if (vf_orient3d(nm, P(tv[o[0]]), P(tv[o[1]]), P(tv[o[2]]), far) > 0) return 0;
    }
    return 1;
  }
  if (vf_tet_contains(nm, m, t, p) || vf_tet_contains(nm, m, t, q)) return 1;
  for (int i = 0; i < 4; i++) {
    const int *o = VF_FACE_OUT[i];
    if (seg_meets_tri(nm, p, q, P(tv[o[0]]), P(tv[o[1]]), P(tv[o[2]]))) return 1;
  }
  return 0;
}

/* For each of the n segments seg[]: out[i] = 1 when no point of it but an
 * end that is a mesh vertex lies in the closure of the meshed domain
 * (carved mode: that closure is the union of the closed tets; seg_meets_tet
 * decides each tet, the tets at such an end by their cones there). Every tet
 * that meets the segment has a closed bounding box meeting the segment's
 * (vf_locate.h), so the candidates miss none; each is decided exactly.
 * 0 ok, -1 out of memory. */
static int seg_outside(vf_state *st, const uint32_t *seg, uint32_t n, uint8_t *out) {
  const vf_mesh *m = st->mesh;
  const vf_plc *p = st->plc;
  double *qbox = vf_alloc(6 * (size_t)n + 1, sizeof(double));
  vf_cand cd;
  memset(&cd, 0, sizeof cd);
  if (!qbox) return -1;
  for (uint32_t i = 0; i < n; i++) {
    const double *A = P(st->plc2mesh[p->seg[2 * seg[i]]]), *B = P(st->plc2mesh[p->seg[2 * seg[i] + 1]]);
    for (int k = 0; k < 3; k++) {
      qbox[6 * (size_t)i + (size_t)k] = A[k] < B[k] ? A[k] : B[k];
      qbox[6 * (size_t)i + 3 + (size_t)k] = A[k] < B[k] ? B[k] : A[k];
    }
  }
  int rc = vf_locate_candidates(m, n, qbox, st->opt->threads, &cd);
  free(qbox);
  if (rc) return -1;
  for (uint32_t i = 0; i < n; i++) {
    uint32_t a = st->plc2mesh[p->seg[2 * seg[i]]], b = st->plc2mesh[p->seg[2 * seg[i] + 1]];
    out[i] = 1;
    for (uint32_t j = cd.off[i]; j < cd.off[i + 1] && out[i]; j++)
      if (seg_meets_tet(&st->num, m, cd.tet[j], a, b, P(a), P(b))) out[i] = 0;
  }
  vf_cand_free(&cd);
  return 0;
}

/* Merged-away segments (state 1) of the members vf_merge_audit finds unsafe
 * that meet no closed tet become outside (state 4), and the audit runs again
 * on the groups left, until it finds nothing new. sdev: per segment its
 * merge deviation (< 0: merged by angle). Returns how many, -1 oom. */
static int64_t unmerge_outside(vf_state *st, const double *sdev) {
  const vf_plc *p = st->plc;
  uint8_t *join = vf_zalloc((size_t)p->nsegs + 1, 1), *tried = vf_zalloc((size_t)p->nsegs + 1, 1);
  uint8_t *unsafe = vf_zalloc((size_t)p->nfacets + 1, 1), *out = vf_zalloc((size_t)p->nsegs + 1, 1);
  uint32_t *cand = vf_alloc((size_t)p->nsegs + 1, sizeof(uint32_t));
  int64_t n = -1;
  if (!join || !tried || !unsafe || !out || !cand) goto done;
  for (uint32_t s = 0; s < p->nsegs; s++) join[s] = st->seg_state[s] == 1;
  n = 0;
  for (;;) {
    long k = vf_merge_audit(st, join, unsafe);
    if (k < 0) {
      n = -1;
      break;
    }
    uint32_t nc = 0;
    for (uint32_t s = 0; k && s < p->nsegs; s++)
      if (join[s] && !tried[s] && (unsafe[p->sf[p->sfoff[s]]] || unsafe[p->sf[p->sfoff[s] + 1]])) {
        tried[s] = 1;
        cand[nc++] = s;
      }
    if (!nc) break;
    if (seg_outside(st, cand, nc, out)) {
      n = -1;
      break;
    }
    int64_t n0 = n;
    for (uint32_t i = 0; i < nc; i++) {
      if (!out[i]) continue;
      uint32_t s = cand[i];
      st->seg_state[s] = 4;
      join[s] = 0;
      st->nmerged--;
      if (sdev[s] < 0) st->nmerged_angle--;
      st->nunmerged_unsafe++;
      n++;
    }
    if (n == n0) break;
  }
done:
  free(join);
  free(tried);
  free(unsafe);
  free(out);
  free(cand);
  return n;
}

/* The number of unsafe members (vf_merge_audit) of the groups joined across
 * every mergeable segment (merged away or a chain), -1 oom. */
static long audit_any(vf_state *st) {
  const vf_plc *p = st->plc;
  uint8_t *join = vf_zalloc((size_t)p->nsegs + 1, 1), *unsafe = vf_zalloc((size_t)p->nfacets + 1, 1);
  long k = -1;
  if (join && unsafe) {
    for (uint32_t s = 0; s < p->nsegs; s++) join[s] = st->seg_state[s] == 1 || st->seg_state[s] == 3;
    k = vf_merge_audit(st, join, unsafe);
  }
  free(join);
  free(unsafe);
  return k;
}

/* A segment with no chain, before it is known whether it lies outside the
 * meshed domain: what its failure message needs. */
typedef struct smiss {
  uint32_t s, cur;
  int kind; /* 0 claims do not merge its facets, 1 two facets not mergeable, 2 other */
  double dev;
} smiss;

/* One pass of S. forbid (or NULL): per mesh point the only segment whose
 * walk may take it (VF_NONE: any). Each Steiner point met on two chains is appended to
 * conf as (point, first segment, second segment). 0 ok, -1 oom. */
static int check_s_pass(vf_state *st, const uint32_t *forbid, int listed_only, vf_u32v *conf,
                        sclaims *sc) {
  const vf_mesh *m = st->mesh;
  const vf_plc *p = st->plc;
  vf_result *r = &st->res[VF_CS];
  char b1[128], b2[128], b3[128];
  vf_u32v ch = {0};
  vf_u32v sub = {0};
  swalk wk;
  memset(&wk, 0, sizeof wk);
  wk.forbid = forbid;
  wk.listed_only = listed_only;
  st->chain_off = vf_alloc((size_t)p->nsegs + 1, sizeof(uint32_t));
  st->seg_state = vf_zalloc(p->nsegs, 1);
  st->vseg = vf_alloc(m->npoints, sizeof(uint32_t));
  if (!st->chain_off || !st->seg_state || !st->vseg) return -1;
  for (uint32_t v = 0; v < m->npoints; v++) st->vseg[v] = VF_NONE;
  size_t npairs = 0;
  double *sdev = NULL; /* per segment merged away: its deviation (< 0: by angle) */
  mpair *mp = merge_pairs(st, st->opt->merge_tol, sc ? sc->rep : NULL, &npairs);
  if (!mp) return -1;
  vf_angle ang;
  memset(&ang, 0, sizeof ang);
  const int angle_on = st->opt->merge_angle > 0;
  if (angle_on && vf_angle_init(&ang, st, st->opt->merge_angle)) {
    free(mp);
    vf_angle_free(&ang);
    return -1;
  }
  mpq_inits(wk.tv, wk.l2, NULL);
  wk.dead = vf_zalloc(m->npoints ? m->npoints : 1, sizeof(uint32_t));
  sdev = vf_zalloc((size_t)p->nsegs + 1, sizeof(double));
  wk.ekey = vf_alloc((size_t)m->nedges + 1, sizeof(uint64_t));
  if (wk.ekey)
    for (uint32_t e = 0; e < m->nedges; e++) {
      uint32_t x = m->edge[2 * e], y = m->edge[2 * e + 1];
      if (x == VF_BADID || y == VF_BADID || x == y) continue;
      wk.ekey[wk.nekey++] = x < y ? (uint64_t)x << 32 | y : (uint64_t)y << 32 | x;
    }
  if (wk.ekey && vf_sort_u64(wk.ekey, wk.nekey, NULL)) {
    free(wk.ekey);
    wk.ekey = NULL;
  }
  if (!wk.dead || !wk.ekey || !sdev) {
    free(sdev);
    free(mp);
    swalk_free(&wk);
    vf_angle_free(&ang);
    return -1;
  }
  mpq_t tw;
  mpq_init(tw);
  smiss *miss = NULL; /* segments with no chain, decided after the loop */
  size_t nmiss = 0, capmiss = 0;
  uint32_t *mseg = NULL;
  uint8_t *mout = NULL;
  uint64_t missing = 0, conflicts = 0, nsteiner = 0, outside = 0;
  double merge_dev = 0, dev_frac = 0;
  int rc = -1;
  for (uint32_t s = 0; s < p->nsegs; s++) {
    st->chain_off[s] = (uint32_t)ch.n;
    uint32_t a = st->plc2mesh[p->seg[2 * s]], b = st->plc2mesh[p->seg[2 * s + 1]];
    size_t start = ch.n;
    uint32_t cur = a;
    int found;
    if (sc) {
      wk.tol = vf_seg_tol(st, P(a), P(b));
      found = claim_segment(st, sc, s, a, b, wk.tol, &ch, &cur);
    } else {
      found = walk_segment(st, &wk, s, a, b, &ch, &cur);
    }
    if (found < 0) goto out;
    if (found == 2) { /* a claimed chain that does not hold: reported */
      st->seg_state[s] = 2;
      missing++;
      continue;
    }
    st->nwalk_choices += (uint32_t)wk.choice;
    if (found) {
      for (size_t i = start + 1; i + 1 < ch.n; i++) {
        uint32_t w = ch.v[i];
        double dist;
        (void)vf_seg_locate(P(a), P(b), P(w), wk.tol, tw, &dist);
        if (dist > st->seg_dev_abs) st->seg_dev_abs = dist;
        if (wk.tol > 0 && dist / wk.tol > dev_frac) dev_frac = dist / wk.tol;
        if (st->vseg[w] != VF_NONE && st->vseg[w] != s) {
          conflicts++;
          if (vf_u32v_push(conf, w) || vf_u32v_push(conf, st->vseg[w]) || vf_u32v_push(conf, s))
            goto out;
          vf_fail(r, "Steiner point %s lies on two segments (%u and %u)", vf_pt(st, w, b1, sizeof b1),
                  st->vseg[w], s);
        }
        st->vseg[w] = s;
        nsteiner++;
      }
      for (size_t i = start; i + 1 < ch.n; i++) {
        uint32_t x = ch.v[i], y = ch.v[i + 1];
        if (vf_u32v_push(&sub, x < y ? x : y) || vf_u32v_push(&sub, x < y ? y : x) ||
            vf_u32v_push(&sub, s))
          goto out;
      }
      /* a chain between two facets that may be merged: the mesher may have
       * merged them and kept these edges by chance, or kept the segment; the
       * union of the two facets is tiled either way, so it is no constraint */
      double dv, adv;
      int am = 0;
      if (!seg_mergeable(p, mp, npairs, s, &dv) && angle_on) {
        am = vf_angle_mergeable(&ang, s, &adv);
        if (am < 0) goto out;
      }
      int mergeable = seg_mergeable(p, mp, npairs, s, &dv) || am;
      /* with claims: no constraint only inside a facet the mesher merged (a
       * segment between two of its members that are not coplanar within
       * the tolerance stays a constraint of it) */
      if (sc) mergeable = mergeable && claimed_merged(p, sc, s);
      if (mergeable) {
        st->seg_state[s] = 3;
        st->nmerged_present++;
      }
      continue;
    }
    /* no chain: merged away, outside the meshed domain, or missing */
    ch.n = start;
    uint32_t nf = p->sfoff[s + 1] - p->sfoff[s];
    double dev = INFINITY;
    if (nmiss == capmiss) {
      size_t nc = capmiss ? 2 * capmiss : 16;
      smiss *nm = realloc(miss, nc * sizeof *miss);
      if (!nm) goto out;
      miss = nm;
      capmiss = nc;
    }
    if (sc && !claimed_merged(p, sc, s)) { /* with claims: missing unless claimed merged away */
      st->seg_state[s] = 2;
      missing++;
      miss[nmiss++] = (smiss){s, cur, 0, dev};
      continue;
    }
    if (seg_mergeable(p, mp, npairs, s, &dev)) {
      st->seg_state[s] = 1;
      st->nmerged++;
      sdev[s] = dev;
      continue;
    }
    double adev = INFINITY;
    if (angle_on) { /* --merge-angle: TetGen's dihedral rule */
      int am = vf_angle_mergeable(&ang, s, &adev);
      if (am < 0) goto out;
      if (am) {
        st->seg_state[s] = 1;
        st->nmerged++;
        st->nmerged_angle++;
        sdev[s] = -1 - adev; /* by angle */
        continue;
      }
    }
    st->seg_state[s] = 2;
    missing++;
    miss[nmiss++] = (smiss){s, cur, !p->seg_explicit[s] && nf == 2 ? 1 : 2, dev};
  }
  st->chain_off[p->nsegs] = (uint32_t)ch.n;
  /* carved mode, without claims, in the retry with the merge audit: a
   * merged-away segment of a member whose group is no planar region
   * (vf_maudit.h) that no closed tet meets is a constraint outside the
   * meshed domain (state 4), as a mesher that kept the member apart left
   * it, not a merge. Either reading is one of the PLC; the retry runs only
   * when the merged one fails F (a mesher that merged such members anyway
   * may cut the segment's corner: it then meets no closed tet, yet the
   * cells beside it are tiled). */
  if (!sc && !st->merge_audit) { /* whether a retry with the audit could change anything */
    long k = audit_any(st);
    if (k < 0) goto out;
    st->audit_unsafe = k > 0;
  }
  if (!sc && st->merge_audit && !st->opt->hull && st->nmerged) {
    int64_t nout = unmerge_outside(st, sdev);
    if (nout < 0) goto out;
    outside += (uint64_t)nout;
  }
  for (uint32_t s = 0; s < p->nsegs; s++) {
    if (st->seg_state[s] != 1) continue;
    if (sdev[s] >= 0 && sdev[s] > merge_dev) merge_dev = sdev[s];
    if (sdev[s] < 0 && -1 - sdev[s] > st->merge_angle_dev) st->merge_angle_dev = -1 - sdev[s];
  }
  /* carved mode: a segment with no chain that no closed tet meets lies
   * outside the closure of the meshed domain: no constraint of the mesh
   * (state 4; F then requires the facet cells beside it to be absent, with
   * the regions on both sides outside the mesh). Every other one fails. */
  mseg = vf_alloc(nmiss + 1, sizeof *mseg);
  mout = vf_zalloc(nmiss + 1, 1);
  if (!mseg || !mout) goto out;
  for (size_t i = 0; i < nmiss; i++) mseg[i] = miss[i].s;
  if (!st->opt->hull && nmiss && seg_outside(st, mseg, (uint32_t)nmiss, mout)) goto out;
  for (size_t i = 0; i < nmiss; i++) {
    uint32_t s = miss[i].s, a = st->plc2mesh[p->seg[2 * s]], b = st->plc2mesh[p->seg[2 * s + 1]];
    if (mout[i]) {
      st->seg_state[s] = 4;
      missing--;
      outside++;
    } else if (miss[i].kind == 0) {
      vf_fail(r, "segment %s - %s is not a chain of mesh edges and the claims do not merge its "
                 "facets (it meets the closed mesh)",
              vf_pt(st, a, b1, sizeof b1), vf_pt(st, b, b2, sizeof b2));
    } else if (miss[i].kind == 1) {
      vf_fail(r, "segment %s - %s is not a chain of mesh edges (walk stopped at %s) and its facets "
                 "%u, %u are not coplanar within --merge-tol (deviation %.3g)%s",
              vf_pt(st, a, b1, sizeof b1), vf_pt(st, b, b2, sizeof b2),
              vf_pt(st, miss[i].cur, b3, sizeof b3), p->sf[p->sfoff[s]], p->sf[p->sfoff[s] + 1],
              miss[i].dev, angle_on ? " nor within --merge-angle" : "");
    } else {
      vf_fail(r, "segment %s - %s is not a chain of mesh edges (walk stopped at %s; %u facets%s)",
              vf_pt(st, a, b1, sizeof b1), vf_pt(st, b, b2, sizeof b2),
              vf_pt(st, miss[i].cur, b3, sizeof b3), p->sfoff[s + 1] - p->sfoff[s],
              p->seg_explicit[s] ? ", explicit" : "");
    }
  }
  if (outside) { /* the bare pair a, b as the chain of each outside segment */
    uint32_t *nchain = vf_alloc(ch.n + 2 * outside + 1, sizeof(uint32_t));
    if (!nchain) goto out;
    size_t w = 0;
    for (uint32_t s = 0; s < p->nsegs; s++) {
      uint32_t lo = st->chain_off[s], hi = st->chain_off[s + 1];
      st->chain_off[s] = (uint32_t)w;
      if (st->seg_state[s] == 4) {
        nchain[w++] = st->plc2mesh[p->seg[2 * s]];
        nchain[w++] = st->plc2mesh[p->seg[2 * s + 1]];
      }
      for (uint32_t q = lo; q < hi; q++) nchain[w++] = ch.v[q];
    }
    st->chain_off[p->nsegs] = (uint32_t)w;
    free(ch.v);
    ch.v = nchain;
  }
  st->chain = ch.v;
  ch.v = NULL;
  st->merge_dev_rel = merge_dev;
  /* subsegments sorted by key (ties: by segment) */
  st->nsub = sub.n / 3;
  st->sub_key = vf_alloc(st->nsub, sizeof(uint64_t));
  st->sub_seg = vf_alloc(st->nsub, sizeof(uint32_t));
  uint64_t *tmp = vf_alloc(st->nsub, 2 * sizeof(uint64_t));
  if (!st->sub_key || !st->sub_seg || !tmp) {
    free(tmp);
    goto out;
  }
  {
    /* sort (key, seg) pairs: radix on key with seg carried in a side array
     * would need a stable pair sort; n is small (subsegments), so qsort */
    for (size_t i = 0; i < st->nsub; i++) {
      tmp[2 * i] = (uint64_t)sub.v[3 * i] << 32 | sub.v[3 * i + 1];
      tmp[2 * i + 1] = sub.v[3 * i + 2];
    }
    qsort(tmp, st->nsub, 2 * sizeof(uint64_t), cmp16);
    uint64_t dupsub = 0;
    for (size_t i = 0; i < st->nsub; i++) {
      st->sub_key[i] = tmp[2 * i];
      st->sub_seg[i] = (uint32_t)tmp[2 * i + 1];
      if (i && tmp[2 * i] == tmp[2 * i - 2]) {
        dupsub++;
        vf_fail(r, "mesh edge %s %s is a subsegment of two segments (%u and %u)",
                vf_pt(st, (uint32_t)(tmp[2 * i] >> 32), b1, sizeof b1),
                vf_pt(st, (uint32_t)tmp[2 * i], b2, sizeof b2), (uint32_t)tmp[2 * i - 1],
                (uint32_t)tmp[2 * i + 1]);
      }
    }
    free(tmp);
    vf_info(r, "segments=%u present=%u merged_away=%u mergeable_present=%u missing=%llu "
               "outside=%llu steiner_on_segments=%llu",
            p->nsegs, p->nsegs - st->nmerged - (uint32_t)missing - (uint32_t)outside, st->nmerged,
            st->nmerged_present, (unsigned long long)missing, (unsigned long long)outside,
            (unsigned long long)nsteiner);
    if (st->nunmerged_unsafe) vf_info(r, "outside_unsafe_merges=%u", st->nunmerged_unsafe);
    vf_info(r, "max_dev_abs=%.3g max_dev_of_tol=%.3g merge_max_dev_rel=%.3g", st->seg_dev_abs,
            dev_frac, merge_dev);
    if (st->nwalk_choices)
      vf_info(r, "walk_choices=%u walk=%s", st->nwalk_choices,
              st->walk_finest ? "finest" : "endpoint_first");
    if (angle_on)
      vf_info(r, "merge_angle_deg=%g merged_by_angle=%u merge_angle_max_dev_deg=%.3g",
              st->opt->merge_angle, st->nmerged_angle, st->merge_angle_dev);
    if (p->ndegenerate) vf_info(r, "degenerate_plc_edges=%u", p->ndegenerate);
    if (m->has_edge_file && check_edge_rows(st, r) < 0) goto out;
    if (conflicts || dupsub) vf_info(r, "conflicts=%llu", (unsigned long long)(conflicts + dupsub));
  }
  rc = 0;
out:
  free(sdev);
  free(miss);
  free(mseg);
  free(mout);
  mpq_clear(tw);
  swalk_free(&wk);
  vf_angle_free(&ang);
  free(mp);
  vf_u32v_free(&ch);
  vf_u32v_free(&sub);
  return rc;
}

/* Squared distance of w from the line of segment s, exactly: |(w-a) x (b-a)|^2
 * into num and |b-a|^2 into den (initialized). */
static void line_d2(const vf_state *st, uint32_t s, uint32_t w, mpq_t num, mpq_t den) {
  const vf_mesh *m = st->mesh;
  const vf_plc *p = st->plc;
  const double *a = P(st->plc2mesh[p->seg[2 * s]]), *b = P(st->plc2mesh[p->seg[2 * s + 1]]);
  const double *x = P(w);
  mpq_t u[3], v[3], c, t;
  for (int k = 0; k < 3; k++) {
    mpq_init(u[k]);
    mpq_init(v[k]);
  }
  mpq_inits(c, t, NULL);
  for (int k = 0; k < 3; k++) {
    mpq_set_d(u[k], b[k]);
    mpq_set_d(t, a[k]);
    mpq_sub(u[k], u[k], t);
    mpq_set_d(v[k], x[k]);
    mpq_sub(v[k], v[k], t);
  }
  mpq_set_ui(num, 0, 1);
  mpq_set_ui(den, 0, 1);
  for (int k = 0; k < 3; k++) {
    int i = (k + 1) % 3, j = (k + 2) % 3;
    mpq_mul(c, v[i], u[j]);
    mpq_mul(t, v[j], u[i]);
    mpq_sub(c, c, t);
    mpq_mul(c, c, c);
    mpq_add(num, num, c);
    mpq_mul(t, u[k], u[k]);
    mpq_add(den, den, t);
  }
  for (int k = 0; k < 3; k++) {
    mpq_clear(u[k]);
    mpq_clear(v[k]);
  }
  mpq_clears(c, t, NULL);
}

/* Drops the results of a pass of S, for another one. */
static void reset_s(vf_state *st) {
  free(st->chain_off);
  free(st->chain);
  free(st->seg_state);
  free(st->vseg);
  free(st->sub_key);
  free(st->sub_seg);
  st->chain_off = st->chain = st->vseg = st->sub_seg = NULL;
  st->seg_state = NULL;
  st->sub_key = NULL;
  st->nsub = 0;
  st->nmerged = st->nmerged_present = st->nmerged_angle = st->nwalk_choices = 0;
  st->nunmerged_unsafe = 0;
  st->seg_dev_abs = st->merge_dev_rel = st->merge_angle_dev = 0;
  memset(&st->res[VF_CS], 0, sizeof st->res[VF_CS]);
  st->res[VF_CS].status = VF_PASS;
}

/* Whether the mesher's .edge file (sorted keys ek) claims Steiner point w
 * for segment s: in s's chain of the pass just run, both edges at w are
 * listed. */
static int edge_claim(const vf_state *st, const uint64_t *ek, size_t nek, uint32_t s, uint32_t w) {
  if (!nek) return 0;
  for (uint32_t i = st->chain_off[s] + 1; i + 1 < st->chain_off[s + 1]; i++) {
    if (st->chain[i] != w) continue;
    uint32_t x = st->chain[i - 1], y = st->chain[i + 1];
    uint64_t k1 = x < w ? (uint64_t)x << 32 | w : (uint64_t)w << 32 | x;
    uint64_t k2 = y < w ? (uint64_t)y << 32 | w : (uint64_t)w << 32 | y;
    return bsearch(&k1, ek, nek, sizeof k1, cmp_u64) && bsearch(&k2, ek, nek, sizeof k2, cmp_u64);
  }
  return 0;
}

/* Two segments closer than the tolerance (a common endpoint, an angle of
 * 1e-7) can both reach a Steiner point of the other within the tolerance;
 * the walks then share it. When the first pass finds such points:
 * - when the mesh has an .edge file, a pass walks along its rows only (the
 *   mesher's subsegments); when every segment is a chain that way (or
 *   merged away) with no point shared, that result is kept
 *   (listed_edges_only=yes);
 * - else a pass runs with each shared point given to one segment and
 *   forbidden to every other: to the one segment whose chain the .edge file
 *   claims at it (both chain edges at the point listed), else to the segment
 *   whose line is nearest to it among all the walks that took it (exact
 *   squared distances; none when two are nearest alike: several segments
 *   within the tolerance of one another, e.g. a perturbed fan of zero-area
 *   triangles, can all take one point, so the owner is the nearest of all,
 *   not of the first pair), and its result is kept.
 * Every chain of those passes is checked as in the first: they only narrow
 * the walks, so they can make S fail, never pass a mesh whose segments are
 * not chains. */
int vf_check_s(vf_state *st) {
  vf_u32v conf = {0};
  if (st->claims) { /* the mesher's claims, checked in one pass */
    sclaims sc;
    memset(&sc, 0, sizeof sc);
    int rc = sclaims_build(st, &sc, &st->res[VF_CS]);
    if (!rc) rc = check_s_pass(st, NULL, 0, &conf, &sc);
    if (!rc) vf_info(&st->res[VF_CS], "claims=checked");
    sclaims_free(&sc);
    vf_u32v_free(&conf);
    return rc;
  }
  int rc = check_s_pass(st, NULL, 0, &conf, NULL);
  if (rc || !conf.n) {
    vf_u32v_free(&conf);
    return rc;
  }
  const vf_mesh *m = st->mesh;
  uint32_t *forbid = vf_alloc(m->npoints ? m->npoints : 1, sizeof(uint32_t));
  if (!forbid) {
    vf_u32v_free(&conf);
    return -1;
  }
  for (uint32_t v = 0; v < m->npoints; v++) forbid[v] = VF_NONE;
  mpq_t n0, d0, n1, d1;
  mpq_inits(n0, d0, n1, d1, NULL);
  uint32_t nforbid = 0;
  uint8_t *tie = vf_zalloc(m->npoints ? m->npoints : 1, 1);
  if (!tie) {
    mpq_clears(n0, d0, n1, d1, NULL);
    free(forbid);
    vf_u32v_free(&conf);
    return -1;
  }
  for (size_t i = 0; i + 2 < conf.n; i += 3) {
    uint32_t w = conf.v[i];
    for (int k = 1; k <= 2; k++) {
      uint32_t sn = conf.v[i + (size_t)k], so = forbid[w];
      if (so == VF_NONE) {
        forbid[w] = sn;
        continue;
      }
      if (so == sn) continue;
      line_d2(st, so, w, n0, d0);
      line_d2(st, sn, w, n1, d1);
      mpq_mul(n0, n0, d1); /* d0^2 < d1^2 <=> n0 d1 < n1 d0 */
      mpq_mul(n1, n1, d0);
      int c = mpq_cmp(n0, n1);
      if (c > 0) forbid[w] = sn, tie[w] = 0; /* the new one is nearer */
      else if (c == 0) tie[w] = 1;
    }
  }
  for (uint32_t v = 0; v < m->npoints; v++)
    if (tie[v]) forbid[v] = VF_NONE;
  /* the mesher's claim, where it names exactly one of the segments */
  uint64_t *ek = vf_alloc((size_t)m->nedges + 1, sizeof(uint64_t));
  size_t nek = 0;
  if (!ek) {
    free(tie);
    free(forbid);
    vf_u32v_free(&conf);
    return -1;
  }
  {
    for (uint32_t e = 0; e < m->nedges; e++) {
      uint32_t x = m->edge[2 * e], y = m->edge[2 * e + 1];
      if (x == VF_BADID || y == VF_BADID) continue;
      ek[nek++] = x < y ? (uint64_t)x << 32 | y : (uint64_t)y << 32 | x;
    }
    if (vf_sort_u64(ek, nek, NULL)) {
      free(ek);
      free(tie);
      free(forbid);
      vf_u32v_free(&conf);
      return -1;
    }
  }
  for (size_t i = 0; i + 2 < conf.n; i += 3) {
    uint32_t w = conf.v[i];
    if (tie[w] == 2) continue; /* decided */
    uint32_t own = VF_NONE, nown = 0;
    for (size_t j = 0; j + 2 < conf.n; j += 3) /* every segment that took w */
      for (int k = 1; k <= 2 && conf.v[j] == w; k++) {
        uint32_t sk = conf.v[j + (size_t)k];
        if (sk != own && edge_claim(st, ek, nek, sk, w)) own = sk, nown++;
      }
    if (nown == 1) forbid[w] = own;
    tie[w] = 2;
  }
  free(ek);
  for (uint32_t v = 0; v < m->npoints; v++) nforbid += forbid[v] != VF_NONE;
  free(tie);
  mpq_clears(n0, d0, n1, d1, NULL);
  vf_u32v_free(&conf);
  /* first the mesher's own claim: every chain along .edge rows only */
  if (m->nedges) {
    reset_s(st);
    rc = check_s_pass(st, NULL, 1, &conf, NULL);
    if (!rc && st->res[VF_CS].status == VF_PASS && !conf.n) {
      vf_info(&st->res[VF_CS], "listed_edges_only=yes");
      free(forbid);
      vf_u32v_free(&conf);
      return 0;
    }
    conf.n = 0;
    if (rc) nforbid = 0;
  }
  if (!rc && (nforbid || m->nedges)) {
    reset_s(st);
    rc = check_s_pass(st, forbid, 0, &conf, NULL);
    if (!rc && nforbid) vf_info(&st->res[VF_CS], "second_pass_forbidden_points=%u", nforbid);
  }
  free(forbid);
  vf_u32v_free(&conf);
  return rc;
}
