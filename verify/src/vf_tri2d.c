/* vf_tri2d.c -- exact ear clipping of a region with holes (see vf_tri2d.h). */
#include "vf_tri2d.h"

#include <stdlib.h>
#include <string.h>

typedef struct t2 {
  vf_num *nm;
  const double *xyz;
  int ax, ay;
} t2;

#define X(v) (c->xyz + 3 * (size_t)(v))

static int cmp_u64(const void *a, const void *b) {
  uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return (x > y) - (x < y);
}

static int o2(const t2 *c, uint32_t a, uint32_t b, uint32_t d) {
  return vf_orient2d(c->nm, X(a), X(b), X(d), c->ax, c->ay);
}

/* x strictly after y in (ax, ay) lexicographic order */
static int lex_after(const t2 *c, uint32_t x, uint32_t y) {
  const double *p = X(x), *q = X(y);
  if (p[c->ax] != q[c->ax]) return p[c->ax] > q[c->ax];
  return p[c->ay] > q[c->ay];
}

/* 1 when point q lies on the closed segment ab (exactly) */
static int on_seg(const t2 *c, uint32_t a, uint32_t b, uint32_t q) {
  if (o2(c, a, b, q) != 0) return 0;
  const double *A = X(a), *B = X(b), *Q = X(q);
  for (int k = 0; k < 2; k++) {
    int i = k ? c->ay : c->ax;
    double lo = A[i] < B[i] ? A[i] : B[i], hi = A[i] < B[i] ? B[i] : A[i];
    if (Q[i] < lo || Q[i] > hi) return 0;
  }
  return 1;
}

/* 1 when segments mp and ab meet anywhere except at shared endpoint ids */
static int seg_meet(const t2 *c, uint32_t m, uint32_t p, uint32_t a, uint32_t b) {
  int sm = a == m || b == m, sp = a == p || b == p;
  if (sm && sp) return 1; /* the same edge */
  int d1 = o2(c, m, p, a), d2 = o2(c, m, p, b), d3 = o2(c, a, b, m), d4 = o2(c, a, b, p);
  if (d1 * d2 < 0 && d3 * d4 < 0) return 1;
  if (!(a == m || a == p) && on_seg(c, m, p, a)) return 1;
  if (!(b == m || b == p) && on_seg(c, m, p, b)) return 1;
  if (!sm && on_seg(c, a, b, m)) return 1;
  if (!sp && on_seg(c, a, b, p)) return 1;
  return 0;
}

/* d strictly inside the interior cone at corner b of the path a -> b -> n
 * (the region on the left) */
static int in_cone(const t2 *c, uint32_t a, uint32_t b, uint32_t n, uint32_t d) {
  if (o2(c, a, b, n) > 0) return o2(c, a, b, d) > 0 && o2(c, b, n, d) > 0;
  return !(o2(c, a, b, d) <= 0 && o2(c, b, n, d) <= 0);
}

/* Where ray v -> q lies going clockwise from ray v -> p (region on the left
 * of p -> v): 0 strictly within the first half turn, 1 at the half turn, 2
 * within the second, 3 along v -> p itself (a full turn). */
static int cw_class(const t2 *c, uint32_t p, uint32_t v, uint32_t q) {
  int o = o2(c, v, p, q);
  if (o < 0) return 0;
  if (o > 0) return 2;
  const double *P = X(p), *V = X(v), *Q = X(q);
  int same = 1;
  for (int k = 0; k < 2; k++) {
    int i = k ? c->ay : c->ax;
    same &= (P[i] > V[i]) == (Q[i] > V[i]) && (P[i] < V[i]) == (Q[i] < V[i]);
  }
  return same ? 3 : 1;
}

/* The boundary edge after p -> v where several leave v (cand: their n edge
 * numbers, ends in key as local ids): the first one met turning clockwise
 * from the direction back to p, which keeps the region beside p -> v on the
 * left of both. UINT32_MAX when two candidates share that direction. */
static uint32_t next_edge(const t2 *c, uint32_t p, uint32_t v, const uint32_t *vid,
                          const uint64_t *key, const uint32_t *cand, uint32_t n) {
  uint32_t best = UINT32_MAX, bq = 0;
  int bcls = 4, tie = 0;
  for (uint32_t k = 0; k < n; k++) {
    uint32_t q = vid[key[2 * cand[k] + 1]];
    int cls = cw_class(c, p, v, q), cmp = 0;
    if (best == UINT32_MAX || cls != bcls)
      cmp = best == UINT32_MAX || cls < bcls ? -1 : 1;
    else if (cls == 0 || cls == 2)
      cmp = -o2(c, v, bq, q); /* q clockwise of bq (right of v -> bq): later */
    if (cmp < 0) {
      best = cand[k];
      bq = q;
      bcls = cls;
      tie = 0;
    } else if (cmp == 0) {
      tie = 1;
    }
  }
  return tie ? UINT32_MAX : best;
}

/* 1 when the cycle's vertex sequence s[0..n) holds a vertex twice (mark: a
 * zero byte per local id, left zero). */
static int repeats(const uint32_t *s, uint32_t n, uint8_t *mark) {
  int rep = 0;
  for (uint32_t i = 0; i < n; i++) {
    rep |= mark[s[i]];
    mark[s[i]] = 1;
  }
  for (uint32_t i = 0; i < n; i++) mark[s[i]] = 0;
  return rep;
}

/* Sign of the exact signed area of the closed polygon s[0..n) (local ids) in
 * the projection: shoelace sum on the doubles scaled to integers. */
static int area_sign(const t2 *c, const uint32_t *vid, const uint32_t *s, uint32_t n) {
  const double **v = malloc(2 * (size_t)n * sizeof *v);
  if (!v) return 0; /* undecided: the caller fails the region */
  for (uint32_t i = 0; i < n; i++) {
    v[2 * i] = X(vid[s[i]]) + c->ax;
    v[2 * i + 1] = X(vid[s[i]]) + c->ay;
  }
  int emin = vf_num_emin(v, (int)(2 * n));
  mpz_t sum, x0, y0, x1, y1;
  mpz_inits(sum, x0, y0, x1, y1, NULL);
  for (uint32_t i = 0; i < n; i++) {
    uint32_t j = (i + 1) % n;
    vf_num_mpz(x0, *v[2 * i], emin);
    vf_num_mpz(y0, *v[2 * i + 1], emin);
    vf_num_mpz(x1, *v[2 * j], emin);
    vf_num_mpz(y1, *v[2 * j + 1], emin);
    mpz_addmul(sum, x0, y1);
    mpz_submul(sum, x1, y0);
  }
  int sg = mpz_sgn(sum);
  mpz_clears(sum, x0, y0, x1, y1, NULL);
  free(v);
  return sg;
}

int vf_tri2d(vf_num *nm, const double *xyz, int ax, int ay, uint32_t ne, const uint32_t *e,
             vf_u32v *out) {
  t2 cc = {nm, xyz, ax, ay}, *c = &cc;
  int rc = -1;
  /* local vertices and the next edge of each */
  uint64_t *key = malloc((2 * (size_t)ne + 1) * sizeof *key);
  uint32_t *vid = malloc((2 * (size_t)ne + 1) * sizeof *vid);
  uint32_t *nxt = malloc((2 * (size_t)ne + 1) * sizeof *nxt);
  uint8_t *done = calloc(2 * (size_t)ne + 1, 1);
  uint32_t *poly = NULL, *cyc_off = NULL, *cyc = NULL, *prv = NULL, *nx2 = NULL;
  uint32_t *eoff = NULL, *eout = NULL, *enext = NULL;
  uint8_t *mark = NULL;
  if (!key || !vid || !nxt || !done) goto out;
  /* local ids: the distinct point ids, sorted */
  uint32_t nv = 0;
  for (uint32_t i = 0; i < 2 * ne; i++) key[i] = (uint64_t)e[i] << 32 | i;
  qsort(key, 2 * (size_t)ne, sizeof *key, cmp_u64);
  for (uint32_t i = 0; i < 2 * ne; i++) {
    uint32_t id = (uint32_t)(key[i] >> 32), pos = (uint32_t)key[i];
    if (!nv || vid[nv - 1] != id) vid[nv++] = id;
    nxt[pos] = nv - 1; /* scratch: the local id of end pos */
  }
  for (uint32_t i = 0; i < 2 * ne; i++) key[i] = nxt[i];
  /* the edges leaving each vertex (counting sort); each edge's successor */
  eoff = calloc((size_t)nv + 2, sizeof *eoff);
  eout = malloc(((size_t)ne + 1) * sizeof *eout);
  enext = malloc(((size_t)ne + 1) * sizeof *enext);
  uint8_t *taken = calloc((size_t)ne + 1, 1);
  mark = calloc((size_t)nv + 1, 1);
  if (!eoff || !eout || !enext || !taken || !mark) {
    free(taken);
    goto out;
  }
  for (uint32_t i = 0; i < ne; i++) eoff[key[2 * i] + 2]++;
  for (uint32_t j = 0; j < nv; j++) eoff[j + 2] += eoff[j + 1];
  for (uint32_t i = 0; i < ne; i++) eout[eoff[key[2 * i] + 1]++] = i;
  for (uint32_t i = 0; i < ne; i++) {
    uint32_t v = (uint32_t)key[2 * i + 1], n = eoff[v + 1] - eoff[v];
    uint32_t pick = n == 1 ? eout[eoff[v]] : UINT32_MAX;
    if (n > 1) /* a pinched boundary: the region's side decides */
      pick = next_edge(c, vid[key[2 * i]], vid[v], vid, key, eout + eoff[v], n);
    if (pick == UINT32_MAX || taken[pick]) {
      free(taken);
      rc = 1; /* an open chain, two edges along one direction, or no consistent pairing */
      goto out;
    }
    taken[pick] = 1;
    enext[i] = pick;
  }
  free(taken);
  /* cycles of edges, each as the sequence of its edges' tails (a vertex where
   * the boundary is pinched appears more than once) */
  cyc_off = malloc(((size_t)ne + 2) * sizeof *cyc_off);
  cyc = malloc(((size_t)ne + 1) * sizeof *cyc);
  if (!cyc_off || !cyc) goto out;
  uint32_t ncyc = 0, nc = 0;
  for (uint32_t j = 0; j < ne; j++) {
    if (done[j]) continue;
    cyc_off[ncyc++] = nc;
    for (uint32_t k = j; !done[k]; k = enext[k]) {
      done[k] = 1;
      cyc[nc++] = (uint32_t)key[2 * k];
    }
  }
  cyc_off[ncyc] = nc;
  /* orientation of each cycle at its lexicographically largest vertex (a
   * corner of its convex hull); the outer one is counterclockwise */
  uint32_t outer = UINT32_MAX;
  int *ori = malloc(((size_t)ncyc + 1) * sizeof *ori);
  uint32_t *top = malloc(((size_t)ncyc + 1) * sizeof *top);
  if (!ori || !top) {
    free(ori);
    free(top);
    goto out;
  }
  for (uint32_t q = 0; q < ncyc; q++) {
    uint32_t n = cyc_off[q + 1] - cyc_off[q], best = 0;
    for (uint32_t i = 1; i < n; i++)
      if (lex_after(c, vid[cyc[cyc_off[q] + i]], vid[cyc[cyc_off[q] + best]])) best = i;
    uint32_t a = vid[cyc[cyc_off[q] + (best + n - 1) % n]], b = vid[cyc[cyc_off[q] + best]],
             d = vid[cyc[cyc_off[q] + (best + 1) % n]];
    /* a pinched cycle may pass its top vertex twice: then its exact area */
    ori[q] = n < 3 ? 0 : repeats(cyc + cyc_off[q], n, mark) ? area_sign(c, vid, cyc + cyc_off[q], n)
                                                             : o2(c, a, b, d);
    top[q] = best;
    if (ori[q] > 0) {
      if (outer != UINT32_MAX) ori[q] = 0; /* a second outer cycle */
      outer = q;
    }
  }
  int bad = outer == UINT32_MAX;
  for (uint32_t q = 0; q < ncyc; q++) bad |= ori[q] == 0;
  if (bad) {
    free(ori);
    free(top);
    rc = 1;
    goto out;
  }
  /* the polygon: the outer cycle, holes bridged in, largest first */
  size_t cap = (size_t)nc + 3 * (size_t)ncyc + 3, np = 0;
  poly = malloc(cap * sizeof *poly);
  if (!poly) {
    free(ori);
    free(top);
    goto out;
  }
  for (uint32_t i = cyc_off[outer]; i < cyc_off[outer + 1]; i++) poly[np++] = vid[cyc[i]];
  uint8_t *used = calloc((size_t)ncyc + 1, 1);
  if (!used) {
    free(ori);
    free(top);
    goto out;
  }
  used[outer] = 1;
  for (uint32_t h = 1; h < ncyc; h++) {
    uint32_t q = UINT32_MAX; /* the hole with the largest top vertex */
    for (uint32_t k = 0; k < ncyc; k++)
      if (!used[k] && (q == UINT32_MAX || lex_after(c, vid[cyc[cyc_off[k] + top[k]]],
                                                      vid[cyc[cyc_off[q] + top[q]]])))
        q = k;
    used[q] = 1;
    uint32_t hn = cyc_off[q + 1] - cyc_off[q];
    uint32_t mi = top[q], M = vid[cyc[cyc_off[q] + mi]];
    uint32_t Ma = vid[cyc[cyc_off[q] + (mi + hn - 1) % hn]], Mb = vid[cyc[cyc_off[q] + (mi + 1) % hn]];
    size_t pick = (size_t)-1;
    for (size_t i = 0; i < np && pick == (size_t)-1; i++) {
      uint32_t P = poly[i], Pa = poly[(i + np - 1) % np], Pb = poly[(i + 1) % np];
      if (P == M || !in_cone(c, Pa, P, Pb, M) || !in_cone(c, Ma, M, Mb, P)) continue;
      int ok = 1;
      for (size_t j = 0; j < np && ok; j++) ok = !seg_meet(c, M, P, poly[j], poly[(j + 1) % np]);
      for (uint32_t k = 0; k < ncyc && ok; k++) {
        if (k == outer || (used[k] && k != q)) continue;
        uint32_t kn = cyc_off[k + 1] - cyc_off[k];
        for (uint32_t j = 0; j < kn && ok; j++)
          ok = !seg_meet(c, M, P, vid[cyc[cyc_off[k] + j]], vid[cyc[cyc_off[k] + (j + 1) % kn]]);
      }
      if (ok) pick = i;
    }
    if (pick == (size_t)-1) {
      free(used);
      free(ori);
      free(top);
      rc = 1;
      goto out;
    }
    /* poly[0..pick], M, hole after M .. back to M, M, poly[pick..] */
    size_t add = hn + 2;
    memmove(poly + pick + 1 + add, poly + pick + 1, (np - pick - 1) * sizeof *poly);
    size_t w = pick + 1;
    for (uint32_t j = 0; j <= hn; j++) poly[w++] = vid[cyc[cyc_off[q] + (mi + j) % hn]];
    poly[w++] = poly[pick];
    np += add;
  }
  free(used);
  free(ori);
  free(top);
  /* ear clipping on the doubly linked polygon */
  prv = malloc((np + 1) * sizeof *prv);
  nx2 = malloc((np + 1) * sizeof *nx2);
  if (!prv || !nx2) goto out;
  for (size_t i = 0; i < np; i++) {
    prv[i] = (uint32_t)((i + np - 1) % np);
    nx2[i] = (uint32_t)((i + 1) % np);
  }
  size_t left = np;
  uint32_t cur = 0;
  while (left > 3) {
    int found = 0;
    for (int strict = 1; strict >= 0 && !found; strict--) {
      uint32_t i = cur;
      for (size_t step = 0; step < left && !found; step++, i = nx2[i]) {
        uint32_t a = poly[prv[i]], b = poly[i], d = poly[nx2[i]];
        int s = o2(c, a, b, d);
        if (strict ? s <= 0 : s != 0) continue;
        if (!strict && !on_seg(c, a, d, b)) continue; /* a spike, not a straight corner */
        int clear = 1;
        for (uint32_t j = nx2[nx2[i]]; j != prv[i] && clear; j = nx2[j]) {
          uint32_t x = poly[j];
          if (x == a || x == b || x == d) continue;
          if (strict)
            clear = !(o2(c, a, b, x) >= 0 && o2(c, b, d, x) >= 0 && o2(c, d, a, x) >= 0);
          else
            clear = !on_seg(c, a, d, x);
        }
        if (!clear) continue;
        if (vf_u32v_push(out, a) || vf_u32v_push(out, b) || vf_u32v_push(out, d)) goto out;
        nx2[prv[i]] = nx2[i];
        prv[nx2[i]] = prv[i];
        cur = nx2[i];
        left--;
        found = 1;
      }
    }
    if (!found) {
      rc = 1;
      goto out;
    }
  }
  {
    uint32_t a = poly[prv[cur]], b = poly[cur], d = poly[nx2[cur]];
    if (vf_u32v_push(out, a) || vf_u32v_push(out, b) || vf_u32v_push(out, d)) goto out;
  }
  rc = 0;
out:
  free(key);
  free(vid);
  free(nxt);
  free(done);
  free(poly);
  free(cyc_off);
  free(cyc);
  free(prv);
  free(nx2);
  free(eoff);
  free(eout);
  free(enext);
  free(mark);
  return rc;
}
