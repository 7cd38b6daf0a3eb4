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
  for (uint32_t j = 0; j < nv; j++) nxt[j] = UINT32_MAX;
  for (uint32_t i = 0; i < ne; i++) {
    if (nxt[key[2 * i]] != UINT32_MAX) {
      rc = 1; /* two edges leave one vertex: a pinched boundary */
      goto out;
    }
    nxt[key[2 * i]] = (uint32_t)key[2 * i + 1];
  }
  /* cycles */
  cyc_off = malloc(((size_t)nv + 2) * sizeof *cyc_off);
  cyc = malloc(((size_t)nv + 1) * sizeof *cyc);
  if (!cyc_off || !cyc) goto out;
  uint32_t ncyc = 0, nc = 0;
  for (uint32_t j = 0; j < nv; j++) {
    if (done[j] || nxt[j] == UINT32_MAX) continue;
    cyc_off[ncyc++] = nc;
    uint32_t k = j;
    while (!done[k]) {
      if (nxt[k] == UINT32_MAX) {
        rc = 1; /* an open chain */
        goto out;
      }
      done[k] = 1;
      cyc[nc++] = k;
      k = nxt[k];
    }
    if (k != j) {
      rc = 1;
      goto out;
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
    ori[q] = n < 3 ? 0 : o2(c, a, b, d);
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
  return rc;
}
