/* vf_region.c -- facet regions as planar arrangements (see vf_region.h). */
#include "vf_region.h"

#include "vf_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define X(v) (rg->xyz[3 * (size_t)rg->vid[v] + rg->ax])
#define Y(v) (rg->xyz[3 * (size_t)rg->vid[v] + rg->ay])
#define PT(v) (rg->xyz + 3 * (size_t)rg->vid[v])

static uint32_t local_of(const uint32_t *vid, uint32_t nv, uint32_t id) {
  size_t l = 0, h = nv;
  while (l < h) {
    size_t m = (l + h) / 2;
    if (vid[m] < id)
      l = m + 1;
    else
      h = m;
  }
  return (uint32_t)l;
}

/* half-edge h runs from sv[h] to sv[h ^ 1]: h = 2s is segment s as given */
static uint32_t h_org(const vf_region *rg, uint32_t h) { return rg->sv[h]; }
static uint32_t h_dst(const vf_region *rg, uint32_t h) { return rg->sv[h ^ 1u]; }

/* 0 when direction w - v points to the upper half (y > 0, or y == 0 and x > 0);
 * comparisons of doubles are exact. */
static int half_of(const vf_region *rg, uint32_t v, uint32_t w) {
  if (Y(w) > Y(v)) return 0;
  if (Y(w) == Y(v) && X(w) > X(v)) return 0;
  return 1;
}

/* angular order of half-edges out of the same vertex (CCW from direction +x) */
static int h_before(const vf_region *rg, uint32_t h1, uint32_t h2) {
  uint32_t v = h_org(rg, h1), a = h_dst(rg, h1), b = h_dst(rg, h2);
  int ha = half_of(rg, v, a), hb = half_of(rg, v, b);
  if (ha != hb) return ha < hb;
  int o = vf_orient2d(rg->nm, PT(v), PT(a), PT(b), rg->ax, rg->ay);
  if (o != 0) return o > 0;
  return h1 < h2; /* same direction: overlap, rejected before; keep a total order */
}

static int between(double p, double a, double b) {
  return (a <= p && p <= b) || (b <= p && p <= a);
}

/* p (local) on the closed segment uv, given orient(u, v, p) == 0 */
static int on_closed(const vf_region *rg, uint32_t u, uint32_t v, uint32_t p) {
  return between(X(p), X(u), X(v)) && between(Y(p), Y(u), Y(v));
}

static int sgnd(double x) { return (x > 0) - (x < 0); }

/* Do segments s and t (local ids) meet anywhere but at a shared endpoint? */
static int bad_pair(const vf_region *rg, uint32_t s, uint32_t t) {
  uint32_t p = rg->sv[2 * s], q = rg->sv[2 * s + 1], r = rg->sv[2 * t], w = rg->sv[2 * t + 1];
  int sh = (p == r) + (p == w) + (q == r) + (q == w);
  if (sh >= 2) return 1; /* same segment twice */
  if (sh == 1) {
    uint32_t c = (p == r || p == w) ? p : q;
    uint32_t x = c == p ? q : p, y = (r == c) ? w : r;
    if (vf_orient2d(rg->nm, PT(c), PT(x), PT(y), rg->ax, rg->ay) != 0) return 0;
    /* collinear through c: overlapping when x and y lie on the same side of c */
    return sgnd(X(x) - X(c)) == sgnd(X(y) - X(c)) && sgnd(Y(x) - Y(c)) == sgnd(Y(y) - Y(c));
  }
  int o1 = vf_orient2d(rg->nm, PT(p), PT(q), PT(r), rg->ax, rg->ay);
  int o2 = vf_orient2d(rg->nm, PT(p), PT(q), PT(w), rg->ax, rg->ay);
  int o3 = vf_orient2d(rg->nm, PT(r), PT(w), PT(p), rg->ax, rg->ay);
  int o4 = vf_orient2d(rg->nm, PT(r), PT(w), PT(q), rg->ax, rg->ay);
  if (o1 * o2 < 0 && o3 * o4 < 0) return 1;
  if (o1 == 0 && on_closed(rg, p, q, r)) return 1;
  if (o2 == 0 && on_closed(rg, p, q, w)) return 1;
  if (o3 == 0 && on_closed(rg, r, w, p)) return 1;
  if (o4 == 0 && on_closed(rg, r, w, q)) return 1;
  return 0;
}

/* Winding number of cycle c around the centroid of a, b, c3 (Sunday's rule:
 * upward edges with the point strictly left count +1, downward edges with the
 * point strictly right count -1; exact). */
static int winding(const vf_region *rg, uint32_t c, const double *a, const double *b,
                   const double *c3) {
  int single = a == b && b == c3;
  /* the centroid lies in the closed box of a, b, c3 (exactly); outside the
   * cycle's box it is outside the cycle */
  const double *bx = rg->cbox + 4 * (size_t)c;
  for (int d = 0; d < 2; d++) {
    int k = d ? rg->ay : rg->ax;
    double lo = fmin(a[k], fmin(b[k], c3[k])), hi = fmax(a[k], fmax(b[k], c3[k]));
    if (hi < bx[2 * d] || lo > bx[2 * d + 1]) return 0;
  }
  int wn = 0;
  uint32_t h0 = rg->cfirst[c], h = h0;
  do {
    uint32_t u = h_org(rg, h), v = h_dst(rg, h);
    int cu, cv; /* sign(u.y - q.y), sign(v.y - q.y) */
    if (single) {
      cu = (Y(u) > a[rg->ay]) - (Y(u) < a[rg->ay]);
      cv = (Y(v) > a[rg->ay]) - (Y(v) < a[rg->ay]);
    } else {
      cu = vf_cmp_centroid(rg->nm, PT(u), a, b, c3, rg->ay);
      cv = vf_cmp_centroid(rg->nm, PT(v), a, b, c3, rg->ay);
    }
    if (cu <= 0) {
      if (cv > 0) {
        int o = single ? vf_orient2d(rg->nm, PT(u), PT(v), a, rg->ax, rg->ay)
                       : vf_orient2d_centroid(rg->nm, PT(u), PT(v), a, b, c3, rg->ax, rg->ay);
        if (o > 0) wn++;
      }
    } else if (cv <= 0) {
      int o = single ? vf_orient2d(rg->nm, PT(u), PT(v), a, rg->ax, rg->ay)
                     : vf_orient2d_centroid(rg->nm, PT(u), PT(v), a, b, c3, rg->ax, rg->ay);
      if (o < 0) wn--;
    }
    /* next half-edge of the cycle */
    uint32_t tw = h ^ 1u, d = h_dst(rg, h);
    uint32_t deg = rg->hoff[d + 1] - rg->hoff[d];
    uint32_t i = rg->hpos[tw];
    h = rg->hout[rg->hoff[d] + (i + deg - 1) % deg];
  } while (h != h0);
  return wn;
}

/* Innermost bounded cycle (smallest area) with winding 1 around the centroid,
 * skipping cycles of component skip_comp (VF_NONE: none); ncyc when none. */
static uint32_t innermost(const vf_region *rg, const uint32_t *comp_of_cycle, uint32_t skip_comp,
                          const double *a, const double *b, const double *c) {
  uint32_t best = rg->ncyc;
  for (uint32_t k = 0; k < rg->ncyc; k++) {
    if (rg->csign[k] <= 0 || comp_of_cycle[k] == skip_comp) continue;
    if (best != rg->ncyc && mpz_cmp(rg->carea[k], rg->carea[best]) >= 0) continue;
    if (winding(rg, k, a, b, c) != 0) best = k;
  }
  return best;
}

int vf_region_build(vf_region *rg, vf_num *nm, const vf_mesh *m, int ax, int ay, uint32_t ns,
                    const uint32_t *seg, uint32_t nh, const double *holes, uint8_t *in_left,
                    uint8_t *in_right, char *err, size_t errlen) {
  memset(rg, 0, sizeof *rg);
  rg->nm = nm;
  rg->m = m;
  rg->xyz = m->xyz;
  rg->ax = ax;
  rg->ay = ay;
  rg->ns = ns;
  int rc = -1;
  uint32_t *tmp = vf_alloc(2 * (size_t)ns, sizeof(uint32_t));
  uint32_t *comp_cyc = NULL, *outer = NULL;
  vf_uf uf = {0}, cuf = {0};
  if (!tmp) return -1;
  memcpy(tmp, seg, 2 * (size_t)ns * sizeof(uint32_t));
  vf_sort_u32(tmp, 2 * (size_t)ns);
  uint32_t nv = 0;
  for (size_t i = 0; i < 2 * (size_t)ns; i++)
    if (i == 0 || tmp[i] != tmp[nv - 1]) tmp[nv++] = tmp[i];
  rg->nv = nv;
  rg->vid = tmp;
  rg->sv = vf_alloc(2 * (size_t)ns, sizeof(uint32_t));
  rg->hoff = vf_zalloc((size_t)nv + 1, sizeof(uint32_t));
  rg->hout = vf_alloc(2 * (size_t)ns, sizeof(uint32_t));
  rg->hpos = vf_alloc(2 * (size_t)ns, sizeof(uint32_t));
  rg->hcyc = vf_alloc(2 * (size_t)ns, sizeof(uint32_t));
  if (!rg->sv || !rg->hoff || !rg->hout || !rg->hpos || !rg->hcyc) goto out;
  for (size_t i = 0; i < 2 * (size_t)ns; i++) rg->sv[i] = local_of(rg->vid, nv, seg[i]);
  /* 1. no crossings, touchings or overlaps in the projection; no zero-length
   *    projected segments. Sweep over x-intervals. */
  {
    for (uint32_t s = 0; s < ns; s++) {
      uint32_t p = rg->sv[2 * s], q = rg->sv[2 * s + 1];
      if (X(p) == X(q) && Y(p) == Y(q)) {
        snprintf(err, errlen, "segment %lld-%lld has zero length in the projection",
                 vf_mesh_id(m, rg->vid[p]), vf_mesh_id(m, rg->vid[q]));
        rc = 1;
        goto out;
      }
    }
    uint64_t *ord = vf_alloc(ns, sizeof(uint64_t));
    double *xmin = vf_alloc(ns, sizeof(double)), *xmax = vf_alloc(ns, sizeof(double));
    if (!ord || !xmin || !xmax) {
      free(ord);
      free(xmin);
      free(xmax);
      goto out;
    }
    for (uint32_t s = 0; s < ns; s++) {
      double a = X(rg->sv[2 * s]), b = X(rg->sv[2 * s + 1]);
      xmin[s] = a < b ? a : b;
      xmax[s] = a < b ? b : a;
    }
    /* order by xmin (bottom-up merge sort; ord holds 2*ns uint32: list + scratch) */
    uint32_t *idx = (uint32_t *)ord;
    for (uint32_t s = 0; s < ns; s++) idx[s] = s;
    for (uint32_t w = 1; w < ns; w *= 2) {
      uint32_t *t2 = idx + ns; /* ord has room for 2*ns uint32 */
      for (uint32_t lo = 0; lo < ns; lo += 2 * w) {
        uint32_t mid = lo + w < ns ? lo + w : ns, hi = lo + 2 * w < ns ? lo + 2 * w : ns;
        uint32_t i = lo, j = mid, k = lo;
        while (i < mid && j < hi) t2[k++] = xmin[idx[j]] < xmin[idx[i]] ? idx[j++] : idx[i++];
        while (i < mid) t2[k++] = idx[i++];
        while (j < hi) t2[k++] = idx[j++];
      }
      memcpy(idx, t2, ns * sizeof(uint32_t));
    }
    int bad = 0;
    for (uint32_t i = 0; i < ns && !bad; i++) {
      uint32_t s = idx[i];
      for (uint32_t j = i + 1; j < ns && xmin[idx[j]] <= xmax[s]; j++) {
        uint32_t t = idx[j];
        double ya = Y(rg->sv[2 * s]), yb = Y(rg->sv[2 * s + 1]);
        double yc = Y(rg->sv[2 * t]), yd = Y(rg->sv[2 * t + 1]);
        if ((ya < yc && ya < yd && yb < yc && yb < yd) || (ya > yc && ya > yd && yb > yc && yb > yd))
          continue;
        if (bad_pair(rg, s, t)) {
          snprintf(err, errlen,
                   "segments %lld-%lld and %lld-%lld cross or overlap in the projection on the "
                   "(%c,%c) plane",
                   vf_mesh_id(m, rg->vid[rg->sv[2 * s]]), vf_mesh_id(m, rg->vid[rg->sv[2 * s + 1]]),
                   vf_mesh_id(m, rg->vid[rg->sv[2 * t]]), vf_mesh_id(m, rg->vid[rg->sv[2 * t + 1]]),
                   "xyz"[ax], "xyz"[ay]);
          bad = 1;
          break;
        }
      }
    }
    free(ord);
    free(xmin);
    free(xmax);
    if (bad) {
      rc = 1;
      goto out;
    }
  }
  /* 2. angular order around each vertex */
  for (uint32_t h = 0; h < 2 * ns; h++) rg->hoff[h_org(rg, h) + 1]++;
  for (uint32_t v = 0; v < nv; v++) rg->hoff[v + 1] += rg->hoff[v];
  {
    uint32_t *fill = vf_alloc(nv ? nv : 1, sizeof(uint32_t));
    if (!fill) goto out;
    memcpy(fill, rg->hoff, nv * sizeof(uint32_t));
    for (uint32_t h = 0; h < 2 * ns; h++) rg->hout[fill[h_org(rg, h)]++] = h;
    free(fill);
  }
  for (uint32_t v = 0; v < nv; v++) {
    uint32_t *L = rg->hout + rg->hoff[v];
    uint32_t n = rg->hoff[v + 1] - rg->hoff[v];
    for (uint32_t i = 1; i < n; i++) {
      uint32_t x = L[i], j = i;
      while (j > 0 && h_before(rg, x, L[j - 1])) {
        L[j] = L[j - 1];
        j--;
      }
      L[j] = x;
    }
    for (uint32_t i = 0; i < n; i++) rg->hpos[L[i]] = i;
  }
  /* 3. face cycles: next(u->v) = the half-edge before v->u in v's CCW order */
  for (uint32_t h = 0; h < 2 * ns; h++) rg->hcyc[h] = VF_NONE;
  uint32_t ncyc = 0;
  for (uint32_t h0 = 0; h0 < 2 * ns; h0++) {
    if (rg->hcyc[h0] != VF_NONE) continue;
    uint32_t h = h0;
    do {
      rg->hcyc[h] = ncyc;
      uint32_t tw = h ^ 1u, d = h_dst(rg, h);
      uint32_t deg = rg->hoff[d + 1] - rg->hoff[d];
      h = rg->hout[rg->hoff[d] + (rg->hpos[tw] + deg - 1) % deg];
    } while (h != h0);
    ncyc++;
  }
  rg->cbox = vf_alloc(4 * (size_t)(ncyc ? ncyc : 1), sizeof(double));
  if (!rg->cbox) goto out;
  for (uint32_t k = 0; k < 4 * ncyc; k++) rg->cbox[k] = k % 2 ? -INFINITY : INFINITY;
  for (uint32_t h = 0; h < 2 * ns; h++) {
    double *bx = rg->cbox + 4 * (size_t)rg->hcyc[h];
    uint32_t u = h_org(rg, h);
    bx[0] = fmin(bx[0], X(u));
    bx[1] = fmax(bx[1], X(u));
    bx[2] = fmin(bx[2], Y(u));
    bx[3] = fmax(bx[3], Y(u));
  }
  rg->csign = vf_alloc(ncyc ? ncyc : 1, sizeof(int));
  rg->carea = vf_alloc(ncyc ? ncyc : 1, sizeof(mpz_t));
  rg->cfirst = vf_alloc(ncyc ? ncyc : 1, sizeof(uint32_t));
  rg->ccell = vf_alloc(ncyc ? ncyc : 1, sizeof(uint32_t));
  rg->cin = vf_zalloc(ncyc ? ncyc : 1, 1);
  if (!rg->csign || !rg->carea || !rg->cfirst || !rg->ccell || !rg->cin) goto out;
  for (uint32_t k = 0; k < ncyc; k++) {
    mpz_init(rg->carea[k]);
    rg->cfirst[k] = VF_NONE;
  }
  rg->ncyc = ncyc; /* from here on vf_region_free clears the areas */
  /* the cycles' area signs in doubles first: twice the area is the sum over
   * the cycle's m half-edges uv of x_u y_v - x_v y_u, each exact product
   * rounded at most m + 2 times on its way into the sum, so the computed sum
   * errs by at most gamma_(m+2) (sum of |products|) (Higham, 2002, 3.1),
   * which (m + 3) 2^-52 times the computed sum of |products| bounds (no
   * underflow in the filter's range). When every sign is decided and at most
   * one cycle is bounded, no two areas are ever compared and the exact areas
   * are not needed (they stay 0); otherwise all are computed exactly. */
  int need_exact = !nm->filter_ok;
  if (!need_exact && ncyc) {
    double *fs = vf_zalloc(3 * (size_t)ncyc, sizeof(double));
    if (!fs) goto out;
    for (uint32_t h = 0; h < 2 * ns; h++) {
      uint32_t c = rg->hcyc[h], u = h_org(rg, h), v = h_dst(rg, h);
      double p1 = X(u) * Y(v), p2 = X(v) * Y(u);
      fs[3 * c] += p1 - p2;
      fs[3 * c + 1] += fabs(p1) + fabs(p2);
      fs[3 * c + 2] += 1;
      if (rg->cfirst[c] == VF_NONE) rg->cfirst[c] = h;
    }
    uint32_t npos = 0;
    for (uint32_t k = 0; k < ncyc && !need_exact; k++) {
      double sum = fs[3 * k], S = fs[3 * k + 1], E = (fs[3 * k + 2] + 3) * 0x1p-52 * S;
      if (S == 0)
        rg->csign[k] = 0; /* every product is 0: so is the area */
      else if (sum > E)
        rg->csign[k] = 1, npos++;
      else if (sum < -E)
        rg->csign[k] = -1;
      else
        need_exact = 1;
    }
    if (npos > 1) need_exact = 1;
    free(fs);
    if (need_exact)
      for (uint32_t k = 0; k < ncyc; k++) rg->cfirst[k] = VF_NONE;
  }
  /* exact areas: all projected coordinates scaled by one power of two */
  if (need_exact) {
    const double **vals = vf_alloc(2 * (size_t)nv, sizeof(double *));
    mpz_t *zx = vf_alloc(nv ? nv : 1, sizeof(mpz_t)), *zy = vf_alloc(nv ? nv : 1, sizeof(mpz_t));
    if (!vals || !zx || !zy) {
      free(vals);
      free(zx);
      free(zy);
      goto out;
    }
    for (uint32_t v = 0; v < nv; v++) {
      vals[2 * v] = &X(v);
      vals[2 * v + 1] = &Y(v);
    }
    int emin = vf_num_emin(vals, (int)(2 * nv));
    for (uint32_t v = 0; v < nv; v++) {
      mpz_init(zx[v]);
      mpz_init(zy[v]);
      vf_num_mpz(zx[v], X(v), emin);
      vf_num_mpz(zy[v], Y(v), emin);
    }
    for (uint32_t h = 0; h < 2 * ns; h++) {
      uint32_t c = rg->hcyc[h], u = h_org(rg, h), v = h_dst(rg, h);
      if (rg->cfirst[c] == VF_NONE) rg->cfirst[c] = h;
      mpz_addmul(rg->carea[c], zx[u], zy[v]);
      mpz_submul(rg->carea[c], zx[v], zy[u]);
    }
    for (uint32_t v = 0; v < nv; v++) {
      mpz_clear(zx[v]);
      mpz_clear(zy[v]);
    }
    free(vals);
    free(zx);
    free(zy);
    for (uint32_t k = 0; k < ncyc; k++) rg->csign[k] = mpz_sgn(rg->carea[k]);
  }
  /* 4. components (by vertices) and their outer cycles (area <= 0, one each) */
  if (vf_uf_init(&uf, nv ? nv : 1)) goto out;
  for (uint32_t s = 0; s < ns; s++) vf_uf_union(&uf, rg->sv[2 * s], rg->sv[2 * s + 1]);
  comp_cyc = vf_alloc(ncyc ? ncyc : 1, sizeof(uint32_t));
  outer = vf_alloc(nv ? nv : 1, sizeof(uint32_t));
  if (!comp_cyc || !outer) goto out;
  for (uint32_t v = 0; v < nv; v++) outer[v] = VF_NONE;
  for (uint32_t k = 0; k < ncyc; k++) {
    uint32_t root = vf_uf_find(&uf, h_org(rg, rg->cfirst[k]));
    comp_cyc[k] = root;
    if (rg->csign[k] <= 0) {
      if (outer[root] != VF_NONE) {
        snprintf(err, errlen, "inconsistent arrangement: a component with two outer cycles");
        rc = 1;
        goto out;
      }
      outer[root] = k;
    }
  }
  /* 5. cells: each component's outer cycle joins the innermost bounded cycle of
   *    another component that holds it (or the unbounded cell, id ncyc) */
  if (vf_uf_init(&cuf, ncyc + 1)) goto out;
  for (uint32_t v = 0; v < nv; v++) {
    if (vf_uf_find(&uf, v) != v || outer[v] == VF_NONE) continue;
    uint32_t rep = v; /* any vertex of the component */
    const double *pp = PT(rep);
    uint32_t in = innermost(rg, comp_cyc, v, pp, pp, pp);
    vf_uf_union(&cuf, in, outer[v]);
  }
  /* 6. holes: the cell holding each hole point is out of the region */
  uint8_t *holed = vf_zalloc(ncyc + 1, 1);
  if (!holed) goto out;
  for (uint32_t k = 0; k <= ncyc; k++) holed[k] = 0;
  for (uint32_t hpt = 0; hpt < nh; hpt++) {
    const double *x = holes + 3 * (size_t)hpt;
    for (uint32_t s = 0; s < ns; s++) {
      uint32_t p = rg->sv[2 * s], q = rg->sv[2 * s + 1];
      if (vf_orient2d(nm, PT(p), PT(q), x, ax, ay) == 0 && between(x[ax], X(p), X(q)) &&
          between(x[ay], Y(p), Y(q))) {
        snprintf(err, errlen, "hole point (%.17g, %.17g, %.17g) lies on segment %lld-%lld in the "
                              "projection: the region is ambiguous",
                 x[0], x[1], x[2], vf_mesh_id(m, rg->vid[p]), vf_mesh_id(m, rg->vid[q]));
        free(holed);
        rc = 1;
        goto out;
      }
    }
    uint32_t in = innermost(rg, comp_cyc, VF_NONE, x, x, x);
    holed[vf_uf_find(&cuf, in)] = 1;
  }
  uint32_t unb = vf_uf_find(&cuf, ncyc);
  for (uint32_t k = 0; k < ncyc; k++) {
    uint32_t c = vf_uf_find(&cuf, k);
    rg->ccell[k] = c;
    rg->cin[k] = c != unb && !holed[c];
  }
  free(holed);
  for (uint32_t s = 0; s < ns; s++) {
    in_left[s] = rg->cin[rg->hcyc[2 * s]];
    in_right[s] = rg->cin[rg->hcyc[2 * s + 1]];
  }
  rc = 0;
out:
  free(comp_cyc);
  free(outer);
  vf_uf_free(&uf);
  vf_uf_free(&cuf);
  return rc;
}

uint32_t vf_region_cell(const vf_region *rg, const double *a, const double *b, const double *c,
                        int *in) {
  /* innermost bounded cycle holding the point; its cell decides */
  uint32_t best = rg->ncyc;
  for (uint32_t k = 0; k < rg->ncyc; k++) {
    if (rg->csign[k] <= 0) continue;
    if (best != rg->ncyc && mpz_cmp(rg->carea[k], rg->carea[best]) >= 0) continue;
    if (winding(rg, k, a, b, c) != 0) best = k;
  }
  *in = best == rg->ncyc ? 0 : rg->cin[best];
  return best == rg->ncyc ? rg->ncyc : rg->ccell[best];
}

int vf_region_locate(const vf_region *rg, const double *a, const double *b, const double *c) {
  int in;
  (void)vf_region_cell(rg, a, b, c, &in);
  return in;
}

void vf_region_free(vf_region *rg) {
  if (rg->carea)
    for (uint32_t k = 0; k < rg->ncyc; k++) mpz_clear(rg->carea[k]);
  free(rg->vid);
  free(rg->sv);
  free(rg->hoff);
  free(rg->hout);
  free(rg->hpos);
  free(rg->hcyc);
  free(rg->csign);
  free(rg->carea);
  free(rg->cfirst);
  free(rg->cbox);
  free(rg->ccell);
  free(rg->cin);
  memset(rg, 0, sizeof *rg);
}
