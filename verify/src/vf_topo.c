/* vf_topo.c -- stars, edge rings, face matching, adjacency (see vf_topo.h).
 *
 * The star of every vertex (the tets holding it, ascending, with its local
 * index in each) is a counting sort of the tet list; each thread counts and
 * fills the stars of its vertex range, scanning the whole list (sequential
 * reads, writes in its range).
 *
 * Per vertex u, one pass over its star lists its distinct neighbours (in order
 * of discovery, each with a slot) and buckets the star's entries (tet, local
 * index) of neighbours w > u by neighbour: the bucket of w holds the tets
 * around edge uw, with the local indices of u and w in them. For each such
 * edge the apex pairs and the local adjacency (two tets are neighbours across
 * face uwa exactly when both hold a and no third one does) come from a count
 * of the tets holding each apex, kept per neighbour slot (every apex is a
 * neighbour of u); every face uwa with a > w -- uw is its smallest edge, so
 * it is met exactly once -- is matched there: tets around it, .face rows
 * equal to it. Every face of a tet in some star is written (VF_NONE on the
 * boundary), so adj needs no initial fill. The loops over star entries are branch-free
 * where a branch would depend on the data (mispredictions cost more than the
 * work); the rest is a few compares among the ~5 tets of an edge. */
#include "vf_topo.h"

#include "vf_par.h"

#include <stdlib.h>
#include <string.h>

/* Face opposite vertex i, outward for a positive tet: orient3d(face, v_i) < 0. */
const int VF_FACE_OUT[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

int vf_parity3(const uint32_t v[3]) {
  int p = 0;
  if (v[0] > v[1]) p ^= 1;
  if (v[0] > v[2]) p ^= 1;
  if (v[1] > v[2]) p ^= 1;
  return p;
}

int vf_local_index(const uint32_t *t, uint32_t v) {
  for (int k = 0; k < 4; k++)
    if (t[k] == v) return k;
  return -1;
}

static int tet_ok(const uint32_t *v) {
  for (int a = 0; a < 4; a++) {
    if (v[a] == VF_BADID) return 0;
    for (int b = a + 1; b < 4; b++)
      if (v[a] == v[b]) return 0;
  }
  return 1;
}

static int row_ok(const uint32_t *v) {
  return v[0] != VF_BADID && v[1] != VF_BADID && v[2] != VF_BADID && v[0] != v[1] &&
         v[1] != v[2] && v[0] != v[2];
}

/* For local indices (iu, iv) of an edge: its apexes' local indices (lx, ly),
 * ordered so that (iu, iv, lx, ly) is an even permutation of (0, 1, 2, 3),
 * packed as 4 lx + ly. */
typedef struct apex_tab {
  unsigned char xy[16];
} apex_tab;

static void apex_tab_init(apex_tab *tb) {
  for (int iu = 0; iu < 4; iu++)
    for (int iv = 0; iv < 4; iv++) {
      int p = -1, q = -1;
      for (int k = 0; k < 4; k++)
        if (k != iu && k != iv) {
          if (p < 0)
            p = k;
          else
            q = k;
        }
      if (p < 0) p = 0;
      if (q < 0) q = 0;
      int perm[4] = {iu, iv, p, q}, par = 0;
      for (int a = 0; a < 4; a++)
        for (int b = a + 1; b < 4; b++)
          if (perm[a] > perm[b]) par ^= 1;
      tb->xy[4 * iu + iv] = (unsigned char)(par ? 4 * q + p : 4 * p + q);
    }
}

typedef struct rowrec {
  uint64_t key; /* (mid << 32) | max of the row's sorted vertices */
  uint32_t row;
  uint32_t pad;
} rowrec;

/* What one range of vertices produces, and its scratch. */
typedef struct chunk {
  apex_tab tab;
  uint32_t *vnf;        /* triangles per vertex (range 0 writes tp->vnf) */
  uint32_t *sl;         /* per point v: sl[2v] = u + 1 when seen in u's star, sl[2v+1] its slot */
  uint32_t *nb, *slot, *cnt, *off, *lt, *big;
  uint64_t *ent;        /* star entries of neighbours w > u: (slot << 32) | (4 i + q) */
  uint64_t *acc;        /* per slot, in the current edge: (sum << 32) + count of the tets holding it */
  uint32_t *h0;         /* per slot, in the current edge: the first tet holding it */
  const uint8_t *ul;    /* per star tet: the local index of u (tp->vtl of u) */
  size_t scap;          /* capacity of the per-star arrays, in star entries */
  uint32_t *et, *ex, *ey, *ox, *oy, *tfs, *fa, *fj, *sx, *sy;
  uint8_t *lx, *ly;     /* local indices of the apexes in their tets */
  size_t ecap;          /* capacity of the per-edge arrays */
  rowrec *rows;
  size_t rcap, nrows;
  vf_u32v bnd;          /* boundary faces in triple order */
  uint64_t nadj;
  uint64_t n_multi, n_same, n_dup;
  uint32_t ex_multi[3], ex_same[2], ex_dup;
  int oom;
} chunk;

typedef struct ctx {
  vf_topo *tp;
  const vf_mesh *m;
  vf_edge_visit visit;
  void *varg;
  uint32_t *foff, *frow; /* .face rows by smallest vertex */
  chunk ch[VF_MAXTHREADS];
} ctx;

static int grow(uint32_t **p, size_t n) {
  uint32_t *q = vf_realloc(*p, n, sizeof **p);
  if (!q) return -1;
  *p = q;
  return 0;
}

static int reserve_star(chunk *c, size_t ns) {
  if (ns <= c->scap && c->nb) return 0; /* allocated even for an empty star */
  size_t cap = 2 * ns + 16;
  if (grow(&c->nb, 4 * cap + 1) || grow(&c->slot, 4 * cap) || grow(&c->cnt, 4 * cap + 2) ||
      grow(&c->off, 4 * cap + 2) || grow(&c->lt, 4 * cap + 1) || grow(&c->big, 4 * cap + 1) ||
      grow(&c->h0, 4 * cap + 1))
    return -1;
  uint64_t *ent = vf_realloc(c->ent, 4 * cap + 1, sizeof *ent);
  if (!ent) return -1;
  c->ent = ent;
  /* acc is all zero between edges: grown zeroed */
  uint64_t *acc = vf_zalloc(4 * cap + 1, sizeof *acc);
  if (!acc) return -1;
  free(c->acc);
  c->acc = acc;
  c->scap = cap;
  return 0;
}

static int reserve_edge(chunk *c, size_t k) {
  if (k <= c->ecap) return 0;
  size_t cap = 2 * k + 8;
  if (grow(&c->et, cap) || grow(&c->ex, cap) || grow(&c->ey, cap) || grow(&c->ox, cap) ||
      grow(&c->oy, cap) || grow(&c->tfs, cap) || grow(&c->fa, 2 * cap) || grow(&c->fj, 2 * cap) ||
      grow(&c->sx, cap) || grow(&c->sy, cap))
    return -1;
  uint8_t *a = vf_realloc(c->lx, cap, 1), *b;
  if (!a) return -1;
  c->lx = a;
  b = vf_realloc(c->ly, cap, 1);
  if (!b) return -1;
  c->ly = b;
  c->ecap = cap;
  return 0;
}

/* Face {u < w < a} in nt tets (tet faces tfs, ascending) and the .face rows
 * rows[r0 .. r1); same: for nt == 2, the two tets induce one orientation on it. */
static void face_group(vf_topo *tp, chunk *c, uint32_t u, uint32_t w, uint32_t a,
                       const uint32_t *tfs, uint32_t nt, int same, size_t r0, size_t r1) {
  c->vnf[u]++;
  c->vnf[w]++;
  c->vnf[a]++;
  if (nt >= 3) {
    if (c->n_multi == 0) {
      c->ex_multi[0] = u;
      c->ex_multi[1] = w;
      c->ex_multi[2] = a;
    }
    c->n_multi++;
    for (uint32_t i = 0; i < nt; i++) tp->adj[tfs[i]] = VF_MULTI;
  } else if (nt == 2) {
    if (same) {
      if (c->n_same == 0) {
        c->ex_same[0] = tfs[0];
        c->ex_same[1] = tfs[1];
      }
      c->n_same++;
    }
    tp->adj[tfs[0]] = tfs[1];
    tp->adj[tfs[1]] = tfs[0];
  } else {
    tp->adj[tfs[0]] = VF_NONE;
    if (vf_u32v_push(&c->bnd, tfs[0])) c->oom = 1;
  }
  if (r0 < r1) {
    for (size_t r = r0; r < r1; r++) tp->face_tf[c->rows[r].row] = tfs[0];
    for (uint32_t i = 0; i < nt; i++) tp->sub[tfs[i]] = 1;
  }
}

/* Edge uw (u < w) with its k tets, ascending: lt[j] = 4 i + q for the star
 * entry i of u (the tet st[i]) holding w at local index q; u has nn
 * neighbour slots. */
static void edge(ctx *cx, chunk *c, int k_chunk, uint32_t u, uint32_t w, uint32_t k,
                 const uint32_t *lt, const uint32_t *st, uint32_t nn) {
  vf_topo *tp = cx->tp;
  const vf_mesh *m = cx->m;
  /* the arrays in locals: the byte stores below could alias c's fields */
  uint32_t *et = c->et, *ex = c->ex, *ey = c->ey, *sxv = c->sx, *syv = c->sy;
  uint32_t *h0 = c->h0, *ox = c->ox, *oy = c->oy;
  uint64_t *acc = c->acc;
  uint32_t *fa = c->fa, *fj = c->fj, *tfs = c->tfs;
  const uint32_t *slot = c->slot;
  const uint8_t *ul = c->ul, *xy = c->tab.xy;
  uint8_t *lxv = c->lx, *lyv = c->ly;
  /* apex pairs; per apex slot, the tets holding it (a tet holds a vertex at
   * most once): their count and the sum of their indices in acc, the first
   * one in h0 (the loop runs backwards, so the last store is the smallest) */
  for (uint32_t j = k; j-- > 0;) {
    uint32_t si = lt[j] >> 2, t = st[si];
    const uint32_t *T = m->tet + 4 * (size_t)t;
    unsigned pk = xy[4u * ul[si] + (lt[j] & 3)], lx = pk >> 2, ly = pk & 3;
    et[j] = t;
    lxv[j] = (uint8_t)lx;
    lyv[j] = (uint8_t)ly;
    ex[j] = T[lx];
    ey[j] = T[ly];
    uint32_t sx = slot[4 * si + lx], sy = slot[4 * si + ly];
    sxv[j] = sx;
    syv[j] = sy;
    uint64_t inc = (uint64_t)j << 32 | 1;
    acc[sx] += inc;
    acc[sy] += inc;
    h0[sx] = j;
    h0[sy] = j;
  }
  /* the tets i != j holding apex xj (resp. yj): none, one (with two holders
   * the sum minus j, exact modulo 2^32) or several (VF_MULTI); and the faces
   * uwa with a > w, each at its first tet (the smallest holder), in order of a */
  uint32_t nf = 0;
  for (uint32_t j = 0; j < k; j++) {
    uint32_t sx = sxv[j], sy = syv[j];
    uint64_t ax = acc[sx], ay = acc[sy];
    uint32_t nx = (uint32_t)ax, ny = (uint32_t)ay;
    uint32_t px = (uint32_t)(ax >> 32) - j, py = (uint32_t)(ay >> 32) - j;
    ox[j] = nx == 2 ? px : nx == 1 ? VF_NONE : VF_MULTI;
    oy[j] = ny == 2 ? py : ny == 1 ? VF_NONE : VF_MULTI;
    for (int h = 0; h < 2; h++) {
      uint32_t a = h ? ey[j] : ex[j];
      if (a <= w) continue;
      if (h0[h ? sy : sx] != j) continue;
      uint32_t f = nf++;
      while (f > 0 && fa[f - 1] > a) {
        fa[f] = fa[f - 1];
        fj[f] = fj[f - 1];
        f--;
      }
      fa[f] = a;
      fj[f] = j;
    }
  }
  for (uint32_t f = 0; f < nf; f++) {
    uint32_t a = fa[f], nt = 0, j = fj[f];
    uint32_t sa = ex[j] == a ? sxv[j] : syv[j];
    /* the face is opposite the tet's other apex. (u, w, x, y) is an even
     * permutation of the row, so the outward face opposite y is (u, x, w)
     * and the one opposite x is (u, w, y) (VF_FACE_OUT[3] and, for the row
     * (w, u, y, x), VF_FACE_OUT[3] again): two tets induce one orientation
     * on face uwa exactly when a is the x apex of both or the y apex of both */
    int same = 0;
    uint32_t na = (uint32_t)acc[sa];
    if (na <= 2) { /* j is the first holder; the second is the sum minus j */
      uint32_t i2 = (uint32_t)(acc[sa] >> 32) - j;
      tfs[nt++] = 4 * et[j] + (ex[j] == a ? lyv[j] : lxv[j]);
      if (na == 2) {
        tfs[nt++] = 4 * et[i2] + (ex[i2] == a ? lyv[i2] : lxv[i2]);
        same = (ex[j] == a) == (ex[i2] == a);
      }
    } else {
      for (uint32_t i = j; i < k; i++) {
        if (ex[i] != a && ey[i] != a) continue;
        tfs[nt++] = 4 * et[i] + (ex[i] == a ? lyv[i] : lxv[i]);
      }
    }
    size_t r0 = 0, r1 = 0;
    if (c->nrows) {
      uint64_t key = (uint64_t)w << 32 | a;
      size_t l = 0, h = c->nrows;
      while (l < h) {
        size_t mid = (l + h) / 2;
        if (c->rows[mid].key < key)
          l = mid + 1;
        else
          h = mid;
      }
      r0 = r1 = l;
      while (r1 < c->nrows && c->rows[r1].key == key) r1++;
    }
    face_group(tp, c, u, w, a, tfs, nt, same, r0, r1);
  }
  for (uint32_t s = 0; s < nn; s++) acc[s] = 0; /* every apex has a slot below nn */
  if (cx->visit) {
    vf_edge_ring e = {k, c->et, c->ex, c->ey, c->ox, c->oy};
    cx->visit(cx->varg, k_chunk, u, w, &e);
  }
}

/* The .face rows with smallest vertex u, sorted by (key, row); duplicates counted. */
static int gather_rows(ctx *cx, chunk *c, uint32_t u) {
  const vf_mesh *m = cx->m;
  size_t n = cx->foff[u + 1] - cx->foff[u];
  c->nrows = 0;
  if (!n) return 0;
  if (n > c->rcap) {
    rowrec *r = vf_realloc(c->rows, 2 * n, sizeof *r);
    if (!r) return -1;
    c->rows = r;
    c->rcap = 2 * n;
  }
  for (size_t i = 0; i < n; i++) {
    uint32_t row = cx->frow[cx->foff[u] + i], x[3];
    for (int j = 0; j < 3; j++) x[j] = m->face[3 * (size_t)row + (size_t)j];
    vf_sort3(x);
    rowrec y = {(uint64_t)x[1] << 32 | x[2], row, 0};
    size_t p = i;
    while (p > 0 && (c->rows[p - 1].key > y.key ||
                     (c->rows[p - 1].key == y.key && c->rows[p - 1].row > y.row))) {
      c->rows[p] = c->rows[p - 1];
      p--;
    }
    c->rows[p] = y;
  }
  c->nrows = n;
  for (size_t i = 1; i < n; i++)
    if (c->rows[i].key == c->rows[i - 1].key && (i == 1 || c->rows[i - 2].key != c->rows[i].key)) {
      if (c->n_dup == 0) c->ex_dup = c->rows[i].row;
      c->n_dup++;
    }
  return 0;
}

static void star_range(void *arg, size_t lo, size_t hi, int kc) {
  ctx *cx = arg;
  vf_topo *tp = cx->tp;
  const vf_mesh *m = cx->m;
  chunk *c = &cx->ch[kc];
  for (size_t uu = lo; uu < hi && !c->oom; uu++) {
    uint32_t u = (uint32_t)uu;
    const uint32_t *st = tp->vtet + tp->vtoff[u];
    uint32_t ns = tp->vtoff[u + 1] - tp->vtoff[u];
    if (reserve_star(c, ns) || gather_rows(cx, c, u)) {
      c->oom = 1;
      return;
    }
    /* neighbours in order of discovery, the slot of every star entry, the
     * local index of u in every star tet, and the entries of neighbours > u */
    static const uint8_t other[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
    uint32_t mark = u + 1, nn = 0, ne = 0;
    uint32_t *sl = c->sl, *nb = c->nb, *slot = c->slot;
    uint64_t *ent = c->ent;
    const uint8_t *ulv = c->ul = tp->vtl + tp->vtoff[u];
    for (uint32_t i = 0; i < ns; i++) {
      const uint32_t *T = m->tet + 4 * (size_t)st[i];
      unsigned iu = ulv[i];
      for (int h = 0; h < 3; h++) { /* u's own entry is never looked up */
        uint32_t q = other[iu][h], w = T[q], isnew = sl[2 * (size_t)w] != mark;
        uint32_t s2 = isnew ? nn : sl[2 * (size_t)w + 1];
        sl[2 * (size_t)w] = mark;
        sl[2 * (size_t)w + 1] = s2;
        nb[nn] = w;
        nn += isnew;
        slot[4 * i + q] = s2;
        ent[ne] = (uint64_t)s2 << 32 | (4 * i + q);
        ne += w > u;
      }
    }
    tp->deg[u] = nn;
    c->nadj += nn;
    /* bucket those entries by neighbour: stable, so every bucket is ascending
     * (the arrays in locals: the compiler would reload c's fields after
     * every store into them) */
    uint32_t *cnt = c->cnt, *off = c->off, *lt = c->lt, *big = c->big;
    for (uint32_t s = 0; s < nn; s++) cnt[s] = 0;
    for (uint32_t e = 0; e < ne; e++) cnt[ent[e] >> 32]++;
    uint32_t sum = 0;
    for (uint32_t s = 0; s < nn; s++) {
      off[s] = sum;
      sum += cnt[s];
    }
    for (uint32_t e = 0; e < ne; e++) lt[off[ent[e] >> 32]++] = (uint32_t)ent[e];
    /* the edges uw, w > u, in order of w */
    uint32_t nbig = 0, kmax = 0;
    for (uint32_t s = 0; s < nn; s++) {
      if (nb[s] <= u) continue;
      uint32_t p = nbig++;
      while (p > 0 && nb[big[p - 1]] > nb[s]) {
        big[p] = big[p - 1];
        p--;
      }
      big[p] = s;
      if (cnt[s] > kmax) kmax = cnt[s];
    }
    if (reserve_edge(c, kmax)) {
      c->oom = 1;
      return;
    }
    for (uint32_t b = 0; b < nbig && !c->oom; b++) {
      uint32_t s = big[b], k = cnt[s];
      edge(cx, c, kc, u, nb[s], k, lt + off[s] - k, st, nn);
    }
  }
}

/* The stars: a counting sort of the valid tets by each of their vertices;
 * each range of vertices counted and filled by its own thread. */
typedef struct csr {
  vf_topo *tp;
  const vf_mesh *m;
  const uint8_t *ok; /* per tet: tet_ok */
  int pass;          /* 0 count, 1 fill */
} csr;

static void csr_range(void *arg, size_t lo, size_t hi, int k) {
  csr *cs = arg;
  vf_topo *tp = cs->tp;
  const vf_mesh *m = cs->m;
  /* x in [vlo, vhi) exactly when x - vlo < span (unsigned) */
  uint32_t vlo = (uint32_t)lo, span = (uint32_t)(hi - lo), *off = tp->vtoff, *vtet = tp->vtet;
  uint8_t *vtl = tp->vtl;
  const uint8_t *ok = cs->ok;
  const uint32_t *tet = m->tet, ntets = m->ntets; /* in locals: vtl's byte stores */
  (void)k;
  if (cs->pass == 0) {
    for (uint32_t t = 0; t < ntets; t++) {
      const uint32_t *v = tet + 4 * (size_t)t;
      if (!ok[t]) continue;
      for (int q = 0; q < 4; q++)
        if (v[q] - vlo < span) off[v[q] + 2]++;
    }
  } else {
    for (uint32_t t = 0; t < ntets; t++) {
      const uint32_t *v = tet + 4 * (size_t)t;
      if (!ok[t]) continue;
      for (int q = 0; q < 4; q++)
        if (v[q] - vlo < span) {
          uint32_t o = off[v[q] + 1]++;
          vtet[o] = t;
          vtl[o] = (uint8_t)q;
        }
    }
  }
}

static int build_csr_tets(vf_topo *tp, const vf_mesh *m, const uint8_t *ok, int nch) {
  uint32_t n = m->npoints;
  tp->vtoff = vf_zalloc((size_t)n + 2, sizeof(uint32_t));
  if (!tp->vtoff) return -1;
  csr cs = {tp, m, ok, 0};
  vf_par_for(nch, n, csr_range, &cs);
  /* vtoff[v + 2] holds counts; prefix sums make vtoff[v + 1] the start of v,
   * which the fill advances to its end = the start of v + 1 */
  uint64_t tot = 0;
  for (uint32_t v = 0; v < n; v++) {
    tot += tp->vtoff[v + 2];
    if (tot >= UINT32_MAX) return -1;
    tp->vtoff[v + 2] = (uint32_t)tot;
  }
  tp->vtet = vf_alloc(tot + 1, sizeof(uint32_t));
  tp->vtl = vf_alloc(tot + 1, 1);
  if (!tp->vtet || !tp->vtl) return -1;
  cs.pass = 1;
  vf_par_for(nch, n, csr_range, &cs);
  return 0;
}

int vf_topo_build(vf_topo *tp, const vf_mesh *m, int threads, vf_edge_visit visit, void *arg) {
  uint32_t n = m->npoints;
  int rc = -1;
  tp->ntets = m->ntets;
  tp->npoints = n;
  tp->adj = vf_alloc(m->ntets, 4 * sizeof(uint32_t));
  tp->sub = vf_zalloc(m->ntets, 4);
  tp->face_tf = vf_alloc(m->nfaces, sizeof(uint32_t));
  tp->vnf = vf_zalloc((size_t)n + 1, sizeof(uint32_t));
  tp->deg = vf_zalloc((size_t)n + 1, sizeof(uint32_t));
  if (!tp->adj || !tp->sub || !tp->face_tf || !tp->vnf || !tp->deg) return -1;
  uint8_t *ok = vf_alloc((size_t)m->ntets + 1, 1);
  if (!ok) return -1;
  for (uint32_t t = 0; t < m->ntets; t++) { /* tets in no star: adjacency none */
    ok[t] = (uint8_t)tet_ok(m->tet + 4 * (size_t)t);
    if (!ok[t])
      for (int i = 0; i < 4; i++) tp->adj[4 * (size_t)t + (size_t)i] = VF_NONE;
  }
  for (uint32_t f = 0; f < m->nfaces; f++) tp->face_tf[f] = VF_NONE;
  int nch = vf_par_chunks(threads, n, 4096);
  int crc = build_csr_tets(tp, m, ok, nch);
  free(ok);
  if (crc) return -1;

  ctx cx;
  memset(&cx, 0, sizeof cx);
  cx.tp = tp;
  cx.m = m;
  cx.visit = visit;
  cx.varg = arg;
  cx.foff = vf_zalloc((size_t)n + 2, sizeof(uint32_t));
  cx.frow = vf_alloc((size_t)m->nfaces + 1, sizeof(uint32_t));
  if (!cx.foff || !cx.frow) goto out;
  for (int pass = 0; pass < 2; pass++) { /* .face rows by smallest vertex */
    for (uint32_t f = 0; f < m->nfaces; f++) {
      const uint32_t *v = m->face + 3 * (size_t)f;
      if (!row_ok(v)) continue;
      uint32_t lo = v[0] < v[1] ? v[0] : v[1];
      if (v[2] < lo) lo = v[2];
      if (pass == 0)
        cx.foff[lo + 2]++;
      else
        cx.frow[cx.foff[lo + 1]++] = f;
    }
    if (pass == 0)
      for (uint32_t v = 0; v < n; v++) cx.foff[v + 2] += cx.foff[v + 1];
  }
  for (int k = 0; k < nch; k++) {
    chunk *c = &cx.ch[k];
    apex_tab_init(&c->tab);
    c->vnf = k == 0 ? tp->vnf : vf_zalloc((size_t)n + 1, sizeof(uint32_t));
    c->sl = vf_zalloc(2 * ((size_t)n + 1), sizeof(uint32_t));
    if (!c->vnf || !c->sl) goto out;
  }
  vf_par_for(nch, n, star_range, &cx);
  for (int k = 0; k < nch; k++)
    if (cx.ch[k].oom) goto out;

  /* merge the ranges in order */
  size_t nbnd = 0;
  uint64_t nadj = 0;
  for (int k = 0; k < nch; k++) {
    chunk *c = &cx.ch[k];
    nadj += c->nadj;
    nbnd += c->bnd.n;
    if (k > 0)
      for (uint32_t v = 0; v < n; v++) tp->vnf[v] += c->vnf[v];
    if (c->n_multi && !tp->n_multi) memcpy(tp->ex_multi, c->ex_multi, sizeof tp->ex_multi);
    if (c->n_same && !tp->n_sameorient) memcpy(tp->ex_same, c->ex_same, sizeof tp->ex_same);
    if (c->n_dup && !tp->n_dupsub) tp->ex_dupsub = c->ex_dup;
    tp->n_multi += c->n_multi;
    tp->n_sameorient += c->n_same;
    tp->n_dupsub += c->n_dup;
  }
  tp->nedges = nadj / 2;
  if (nbnd >= UINT32_MAX) goto out;
  tp->bnd = vf_alloc(nbnd + 1, sizeof(uint32_t));
  if (!tp->bnd) goto out;
  nbnd = 0;
  for (int k = 0; k < nch; k++) {
    chunk *c = &cx.ch[k];
    if (c->bnd.n) memcpy(tp->bnd + nbnd, c->bnd.v, c->bnd.n * sizeof(uint32_t));
    nbnd += c->bnd.n;
  }
  /* boundary faces came in triple order; the contract says ascending tf */
  tp->nbnd = (uint32_t)nbnd;
  if (nbnd > 1) {
    uint64_t *key = vf_alloc(nbnd, sizeof(uint64_t));
    if (!key) goto out;
    for (size_t i = 0; i < nbnd; i++) key[i] = tp->bnd[i];
    if (vf_sort_u64(key, nbnd, NULL)) {
      free(key);
      goto out;
    }
    for (size_t i = 0; i < nbnd; i++) tp->bnd[i] = (uint32_t)key[i];
    free(key);
  }
  rc = 0;
out:
  for (int k = 0; k < VF_MAXTHREADS; k++) {
    chunk *c = &cx.ch[k];
    if (k > 0) free(c->vnf);
    free(c->sl);
    free(c->nb);
    free(c->slot);
    free(c->cnt);
    free(c->off);
    free(c->lt);
    free(c->big);
    free(c->ent);
    free(c->acc);
    free(c->h0);
    free(c->sx);
    free(c->sy);
    free(c->et);
    free(c->ex);
    free(c->ey);
    free(c->ox);
    free(c->oy);
    free(c->tfs);
    free(c->fa);
    free(c->fj);
    free(c->lx);
    free(c->ly);
    free(c->rows);
    vf_u32v_free(&c->bnd);
  }
  free(cx.foff);
  free(cx.frow);
  return rc;
}

uint32_t vf_topo_edge_tet(const vf_topo *tp, const vf_mesh *m, uint32_t a, uint32_t b) {
  if (a >= tp->npoints || b >= tp->npoints || !tp->vtoff) return VF_NONE;
  for (uint32_t i = tp->vtoff[a]; i < tp->vtoff[a + 1]; i++)
    if (vf_local_index(m->tet + 4 * (size_t)tp->vtet[i], b) >= 0) return tp->vtet[i];
  return VF_NONE;
}

int vf_topo_neighbours(const vf_topo *tp, const vf_mesh *m, uint32_t v, vf_u32v *out) {
  out->n = 0;
  if (v >= tp->npoints || !tp->vtoff) return 0;
  for (uint32_t i = tp->vtoff[v]; i < tp->vtoff[v + 1]; i++) {
    const uint32_t *t = m->tet + 4 * (size_t)tp->vtet[i];
    for (int q = 0; q < 4; q++)
      if (t[q] != v && vf_u32v_push(out, t[q])) return -1;
  }
  vf_sort_u32(out->v, out->n);
  size_t w = 0;
  for (size_t i = 0; i < out->n; i++)
    if (i == 0 || out->v[i] != out->v[w - 1]) out->v[w++] = out->v[i];
  out->n = w;
  return 0;
}

void vf_topo_free(vf_topo *tp) {
  free(tp->adj);
  free(tp->sub);
  free(tp->face_tf);
  free(tp->vnf);
  free(tp->deg);
  free(tp->bnd);
  free(tp->vtoff);
  free(tp->vtet);
  free(tp->vtl);
  memset(tp, 0, sizeof *tp);
}
