/* vf_plc.c -- the PLC as the verifier sees it (see vf_plc.h). */
#include "vf_plc.h"

#include "vf_num.h"
#include "vf_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int same_xyz(const double *a, const double *b) {
  return memcmp(a, b, 3 * sizeof(double)) == 0;
}

static int cmp_u32(const void *a, const void *b) {
  uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
  return (x > y) - (x < y);
}

/* 1 when the polygons' corners vert[from .. to) include 3 or more points and
 * all lie on one line (exact: every cross product with the first two distinct
 * ones is 0 in all three coordinate planes). */
static int zero_area(vf_num *nm, const vf_plc *p, uint32_t from, uint32_t to) {
  int big = 0; /* a third point was seen */
  const double *a = p->xyz + 3 * (size_t)p->vert[from], *b = NULL;
  for (uint32_t j = from + 1; j < to && !b; j++)
    if (p->vert[j] != p->vert[from]) b = p->xyz + 3 * (size_t)p->vert[j];
  if (!b) return 0;
  for (uint32_t j = from; j < to; j++) {
    const double *c = p->xyz + 3 * (size_t)p->vert[j];
    if (c == a || c == b) continue;
    big = 1;
    for (int k = 0; k < 3; k++)
      if (vf_orient2d(nm, a, b, c, k, (k + 1) % 3) != 0) return 0;
  }
  return big;
}

/* 1 when some point of the open segment ab rounds to q coordinate by
 * coordinate (round to nearest): the segment meets the box of the reals that
 * round to q, closed at the midpoints between q and its neighbouring doubles;
 * a zero coordinate of q stands for exactly 0. Rationals (GMP). 0 as well
 * when a coordinate is nonzero and outside [2^-400, 2^400] in magnitude
 * (the mesher's rule, which its expansions bound). */
static int rounds_to(const double *a, const double *b, const double *q) {
  for (int d = 0; d < 3; d++) {
    const double xs[3] = {a[d], b[d], q[d]};
    for (int k = 0; k < 3; k++) {
      double m = fabs(xs[k]);
      if (m != 0 && (m < 0x1p-400 || m > 0x1p400)) return 0;
    }
  }
  mpq_t lo, hi, t, L, U, x;
  mpq_inits(lo, hi, t, L, U, x, NULL);
  mpq_set_ui(L, 0, 1);
  mpq_set_ui(U, 1, 1);
  int ok = 1, lstrict = 1, ustrict = 1, any = 0; /* t in (0,1): both ends open at first */
  for (int d = 0; d < 3 && ok; d++) {
    if (a[d] == b[d]) {
      ok = q[d] == a[d];
      continue;
    }
    any = 1;
    double hl = 0, hh = 0;
    if (q[d] != 0) {
      hl = (q[d] - nextafter(q[d], -INFINITY)) * 0.5;
      hh = (nextafter(q[d], INFINITY) - q[d]) * 0.5;
    }
    /* t range of this axis: [(q - hl - a) / (b - a), (q + hh - a) / (b - a)] */
    mpq_set_d(x, b[d]);
    mpq_set_d(t, a[d]);
    mpq_sub(x, x, t); /* b - a */
    mpq_set_d(lo, q[d]);
    mpq_sub(lo, lo, t);
    mpq_set(hi, lo);
    mpq_set_d(t, hl);
    mpq_sub(lo, lo, t);
    mpq_set_d(t, hh);
    mpq_add(hi, hi, t);
    mpq_div(lo, lo, x);
    mpq_div(hi, hi, x);
    if (mpq_sgn(x) < 0) mpq_swap(lo, hi);
    /* a slab's ends are closed; at a tie with the open 0 or 1 the bound stays open */
    if (mpq_cmp(lo, L) > 0) mpq_set(L, lo), lstrict = 0;
    if (mpq_cmp(hi, U) < 0) mpq_set(U, hi), ustrict = 0;
  }
  if (ok && any) {
    int c = mpq_cmp(L, U);
    ok = c < 0 || (c == 0 && !lstrict && !ustrict);
  } else {
    ok = 0;
  }
  mpq_clears(lo, hi, t, L, U, x, NULL);
  return ok;
}

/* ---- segments through points: the verifier's own rule, exact ----
 * A point (canonical) that lies on a polygon edge or explicit segment,
 * strictly between its ends -- exactly (collinearity in the three
 * coordinate planes) or within the rounding of its coordinates (some point
 * of the open segment rounds to it, rounds_to), and strictly between the
 * ends on every coordinate where they differ, equal to them on the others
 * -- is a vertex of it: it is inserted into every polygon of 3 or
 * more corners having that edge (unless it is already a corner of that
 * polygon, which then passes through it twice: check P refuses that), and
 * the segments derived from the edge are its pieces. Candidates come from a
 * uniform grid of the points (an edge visits the cells of its box). */
typedef struct sp_split {
  size_t n;          /* edges with points inside */
  uint64_t *key;     /* sorted: lo << 32 | hi */
  uint32_t *off;     /* n + 1 */
  uint32_t *pt;      /* the points inside each edge, in order from lo to hi */
} sp_split;

static void sp_free(sp_split *s) {
  free(s->key);
  free(s->off);
  free(s->pt);
  memset(s, 0, sizeof *s);
}

/* The points inside edge {a, b}: *first and the count (0 when none). */
static uint32_t sp_find(const sp_split *s, uint32_t a, uint32_t b, uint32_t *first) {
  uint64_t k = a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
  size_t lo = 0, hi = s->n;
  while (lo < hi) {
    size_t m = (lo + hi) / 2;
    if (s->key[m] < k) lo = m + 1; else hi = m;
  }
  if (lo == s->n || s->key[lo] != k) return 0;
  *first = s->off[lo];
  return s->off[lo + 1] - s->off[lo];
}

typedef struct sp_hitrec {
  uint64_t key;      /* the edge */
  double t;          /* place along it, increasing from lo to hi */
  uint32_t p;
} sp_hitrec;

static int sp_hit_cmp(const void *x, const void *y) {
  const sp_hitrec *a = x, *b = y;
  if (a->key != b->key) return a->key < b->key ? -1 : 1;
  if (a->t != b->t) return a->t < b->t ? -1 : 1;
  return (a->p > b->p) - (a->p < b->p);
}

static int sp_cell_of(double x, double lo, double scale, uint32_t n) {
  double c = floor((x - lo) * scale); /* monotone in x */
  if (!(c >= 0)) c = 0;
  if (c > (double)(n - 1)) c = (double)(n - 1);
  return (int)c;
}

/* Finds the points inside the edges (polygon edges of 2 or more corners and
 * explicit segments) of p. 0 ok, -1 out of memory. */
static int sp_build(vf_plc *p, sp_split *out) {
  memset(out, 0, sizeof *out);
  uint32_t np = p->npoints;
  size_t ne = 0;
  for (uint32_t q = 0; q < p->fpoly[p->nfacets]; q++) {
    uint32_t k = p->pvert[q + 1] - p->pvert[q];
    ne += k >= 3 ? k : (k == 2 ? 1 : 0);
  }
  ne += p->nexpl;
  if (!ne || !np) return 0;
  uint64_t *ek = vf_alloc(ne, sizeof(uint64_t));
  if (!ek) return -1;
  size_t m = 0;
  for (uint32_t q = 0; q < p->fpoly[p->nfacets]; q++) {
    uint32_t k = p->pvert[q + 1] - p->pvert[q];
    const uint32_t *v = p->vert + p->pvert[q];
    for (uint32_t j = 0; j < (k >= 3 ? k : (k == 2 ? 1u : 0u)); j++) {
      uint32_t a = v[j], b = v[(j + 1) % k];
      if (a != b) ek[m++] = a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
    }
  }
  for (uint32_t s = 0; s < p->nexpl; s++) {
    uint32_t a = p->expl[2 * s], b = p->expl[2 * s + 1];
    if (a != b) ek[m++] = a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
  }
  if (vf_sort_u64(ek, m, NULL)) {
    free(ek);
    return -1;
  }
  size_t nu = 0;
  for (size_t i = 0; i < m; i++)
    if (!nu || ek[i] != ek[nu - 1]) ek[nu++] = ek[i];
  /* the grid of the canonical points: about one point per cell */
  double lo[3], ext[3], scale[3];
  uint32_t dim[3];
  uint32_t nc = 0;
  for (uint32_t i = 0; i < np; i++) nc += p->canon[i] == i;
  double cells = nc < 8 ? 1 : (double)nc, vol = 1;
  int kd = 0;
  for (int d = 0; d < 3; d++) {
    lo[d] = p->bbox[d];
    ext[d] = p->bbox[3 + d] - p->bbox[d];
    if (ext[d] > 0) vol *= ext[d], kd++;
  }
  double h = kd ? pow(vol / cells, 1.0 / kd) : 1;
  for (int d = 0; d < 3; d++) {
    double nd = ext[d] > 0 && h > 0 ? ceil(ext[d] / h) : 1;
    if (!(nd >= 1)) nd = 1;
    if (nd > 512) nd = 512;
    dim[d] = (uint32_t)nd;
    scale[d] = ext[d] > 0 ? dim[d] / ext[d] : 0;
  }
  size_t ncell = (size_t)dim[0] * dim[1] * dim[2];
  uint32_t *cstart = vf_zalloc(ncell + 1, sizeof(uint32_t)), *citem = vf_alloc((size_t)nc + 1, sizeof(uint32_t));
  uint32_t *fill = vf_alloc(ncell + 1, sizeof(uint32_t));
  sp_hitrec *hit = NULL;
  size_t nhit = 0, caphit = 0;
  int rc = -1;
  if (!cstart || !citem || !fill) goto done;
#define SP_CELL(x) \
  (((size_t)sp_cell_of((x)[2], lo[2], scale[2], dim[2]) * dim[1] + \
    (size_t)sp_cell_of((x)[1], lo[1], scale[1], dim[1])) * dim[0] + \
   (size_t)sp_cell_of((x)[0], lo[0], scale[0], dim[0]))
  for (uint32_t i = 0; i < np; i++)
    if (p->canon[i] == i) cstart[SP_CELL(p->xyz + 3 * (size_t)i) + 1]++;
  for (size_t c = 0; c < ncell; c++) cstart[c + 1] += cstart[c];
  memcpy(fill, cstart, ncell * sizeof(uint32_t));
  for (uint32_t i = 0; i < np; i++)
    if (p->canon[i] == i) citem[fill[SP_CELL(p->xyz + 3 * (size_t)i)]++] = i;
#undef SP_CELL
  vf_num nm;
  vf_num_init(&nm);
  vf_num_range(&nm, p->xyz, 3 * (size_t)np);
  for (size_t e = 0; e < nu; e++) {
    uint32_t a = (uint32_t)(ek[e] >> 32), b = (uint32_t)ek[e];
    const double *xa = p->xyz + 3 * (size_t)a, *xb = p->xyz + 3 * (size_t)b;
    int c0[3], c1[3], ax = -1;
    double bl[3], bh[3];
    for (int d = 0; d < 3; d++) {
      bl[d] = xa[d] < xb[d] ? xa[d] : xb[d];
      bh[d] = xa[d] < xb[d] ? xb[d] : xa[d];
      c0[d] = sp_cell_of(bl[d], lo[d], scale[d], dim[d]);
      c1[d] = sp_cell_of(bh[d], lo[d], scale[d], dim[d]);
      if (ax < 0 && xa[d] != xb[d]) ax = d;
    }
    if (ax < 0) continue;
    for (int z = c0[2]; z <= c1[2]; z++)
      for (int y = c0[1]; y <= c1[1]; y++)
        for (int x = c0[0]; x <= c1[0]; x++) {
          size_t c = ((size_t)z * dim[1] + (size_t)y) * dim[0] + (size_t)x;
          for (uint32_t k = cstart[c]; k < cstart[c + 1]; k++) {
            uint32_t q = citem[k];
            const double *xq = p->xyz + 3 * (size_t)q;
            if (q == a || q == b) continue;
            int in = 1;
            /* strictly between on every coordinate where the ends differ */
            for (int d = 0; d < 3 && in; d++)
              in = bl[d] == bh[d] ? xq[d] == bl[d] : xq[d] > bl[d] && xq[d] < bh[d];
            if (!in) continue;
            int col = 1;
            for (int d = 0; d < 3 && col; d++) col = vf_orient2d(&nm, xa, xb, xq, d, (d + 1) % 3) == 0;
            if (!col && !rounds_to(xa, xb, xq)) continue;
            if (nhit == caphit) {
              size_t nc2 = caphit ? 2 * caphit : 16;
              sp_hitrec *t = vf_realloc(hit, nc2, sizeof *hit);
              if (!t) {
                vf_num_clear(&nm);
                goto done;
              }
              hit = t, caphit = nc2;
            }
            hit[nhit].key = ek[e];
            hit[nhit].t = xa[ax] < xb[ax] ? xq[ax] : -xq[ax]; /* exact: increasing from a to b */
            hit[nhit].p = q;
            nhit++;
          }
        }
  }
  vf_num_clear(&nm);
  rc = 0;
  if (!nhit) goto done;
  qsort(hit, nhit, sizeof *hit, sp_hit_cmp);
  size_t nk = 0;
  for (size_t i = 0; i < nhit; i++) nk += !i || hit[i].key != hit[i - 1].key;
  out->key = vf_alloc(nk, sizeof(uint64_t));
  out->off = vf_alloc(nk + 1, sizeof(uint32_t));
  out->pt = vf_alloc(nhit, sizeof(uint32_t));
  if (!out->key || !out->off || !out->pt) {
    sp_free(out);
    rc = -1;
    goto done;
  }
  for (size_t i = 0; i < nhit; i++) {
    if (!i || hit[i].key != hit[i - 1].key) {
      out->key[out->n] = hit[i].key;
      out->off[out->n++] = (uint32_t)i;
    }
    out->pt[i] = hit[i].p;
  }
  out->off[out->n] = (uint32_t)nhit;
done:
  free(ek);
  free(cstart);
  free(citem);
  free(fill);
  free(hit);
  return rc;
}

/* Appends to v (grown) the points inside edge a -> b, in order from a. */
static int sp_between(const sp_split *s, uint32_t a, uint32_t b, vf_u32v *v) {
  uint32_t f0 = 0, k = sp_find(s, a, b, &f0);
  for (uint32_t i = 0; i < k; i++)
    if (vf_u32v_push(v, s->pt[a < b ? f0 + i : f0 + k - 1 - i])) return -1;
  return 0;
}

/* Inserts the points inside polygon edges into polygons of 3 or more corners
 * (vert, pvert, fv, fvoff rebuilt; fpoly unchanged). 0 ok, -1 out of memory. */
static int sp_apply_polygons(vf_plc *p, const sp_split *s) {
  uint32_t nq = p->fpoly[p->nfacets], nf = p->nfacets;
  vf_u32v nv = {0}, tmp = {0};
  uint32_t *npv = vf_alloc((size_t)nq + 1, sizeof(uint32_t));
  if (!npv) return -1;
  npv[0] = 0;
  uint32_t f = 0;
  for (uint32_t q = 0; q < nq; q++) {
    while (f + 1 < nf && p->fpoly[f + 1] <= q) f++;
    uint32_t k = p->pvert[q + 1] - p->pvert[q];
    const uint32_t *v = p->vert + p->pvert[q];
    for (uint32_t j = 0; j < k; j++) {
      if (vf_u32v_push(&nv, v[j])) goto oom;
      if (k < 3) continue;
      tmp.n = 0;
      if (sp_between(s, v[j], v[(j + 1) % k], &tmp)) goto oom;
      int own = 0; /* a corner of this polygon inside its own edge: left whole */
      for (size_t i = 0; i < tmp.n && !own; i++)
        for (uint32_t jj = 0; jj < k && !own; jj++) {
          own = v[jj] == tmp.v[i];
          if (own && p->ntwice++ == 0)
            p->twice[0] = f, p->twice[1] = tmp.v[i], p->twice[2] = v[j], p->twice[3] = v[(j + 1) % k];
        }
      for (size_t i = 0; i < tmp.n && !own; i++)
        if (vf_u32v_push(&nv, tmp.v[i])) goto oom;
    }
    npv[q + 1] = (uint32_t)nv.n;
  }
  /* distinct sorted vertices per facet */
  uint32_t *nfv = vf_alloc(nv.n + 1, sizeof(uint32_t));
  if (!nfv) goto oom;
  uint32_t w = 0;
  for (f = 0; f < nf; f++) {
    uint32_t s0 = w;
    for (uint32_t j = npv[p->fpoly[f]]; j < npv[p->fpoly[f + 1]]; j++) nfv[w++] = nv.v[j];
    qsort(nfv + s0, w - s0, sizeof(uint32_t), cmp_u32);
    uint32_t u = s0;
    for (uint32_t j = s0; j < w; j++)
      if (j == s0 || nfv[j] != nfv[u - 1]) nfv[u++] = nfv[j];
    w = u;
    p->fvoff[f] = s0;
  }
  p->fvoff[nf] = w;
  free(p->vert);
  free(p->pvert);
  free(p->fv);
  p->vert = nv.v;
  p->pvert = npv;
  p->fv = nfv;
  vf_u32v_free(&tmp);
  return 0;
oom:
  free(npv);
  vf_u32v_free(&nv);
  vf_u32v_free(&tmp);
  return -1;
}

int vf_plc_from_file(vf_plc *p, vf_plcfile *pf, const char *path, char *err, size_t errlen) {
  memset(p, 0, sizeof *p);
  p->file = *pf;
  memset(pf, 0, sizeof *pf);
  p->path = path;
  p->first_collapsed = p->first_empty = p->first_zero = p->first_flat = VF_NONE;
  const vf_plcfile *src = &p->file;
  uint32_t n = src->npoints;
  p->npoints = n;
  p->xyz = vf_alloc(n, 3 * sizeof(double));
  p->canon = vf_alloc(n, sizeof(uint32_t));
  uint32_t *ord = vf_alloc((size_t)n + 1, sizeof(uint32_t));
  double *key = vf_alloc((size_t)n + 1, 3 * sizeof(double));
  if (!p->xyz || !p->canon || !ord || !key) goto oom;
  if (n) memcpy(p->xyz, src->xyz, (size_t)n * 3 * sizeof(double));
  for (int k = 0; k < 3; k++) {
    p->bbox[k] = n ? INFINITY : 0;
    p->bbox[3 + k] = n ? -INFINITY : 0;
  }
  for (uint32_t i = 0; i < n; i++) {
    for (int k = 0; k < 3; k++) {
      double x = p->xyz[3 * (size_t)i + k];
      if (x == 0) p->xyz[3 * (size_t)i + k] = x = 0; /* -0 and +0: one point, one bit pattern */
      if (x < p->bbox[k]) p->bbox[k] = x;
      if (x > p->bbox[3 + k]) p->bbox[3 + k] = x;
      key[3 * (size_t)i + k] = x == 0 ? 0.0 : x; /* -0 and +0 are one location */
    }
  }
  p->diag = sqrt((p->bbox[3] - p->bbox[0]) * (p->bbox[3] - p->bbox[0]) +
                 (p->bbox[4] - p->bbox[1]) * (p->bbox[4] - p->bbox[1]) +
                 (p->bbox[5] - p->bbox[2]) * (p->bbox[5] - p->bbox[2]));
  if (vf_sort_points_bits(key, n, NULL, ord, NULL)) goto oom;
  for (uint32_t i = 0; i < n; i++) {
    /* equal locations are consecutive, by id: the first of a run is the smallest id */
    if (i > 0 && same_xyz(&key[3 * (size_t)ord[i]], &key[3 * (size_t)ord[i - 1]])) {
      p->canon[ord[i]] = p->canon[ord[i - 1]];
      p->ndup++;
    } else {
      p->canon[ord[i]] = ord[i];
    }
  }
  free(ord);
  free(key);
  ord = NULL;
  key = NULL;

  /* facets: canonical corners, consecutive repeats and collapsed polygons dropped */
  uint32_t nf = src->nfacets;
  p->nfacets = nf;
  size_t npoly = src->npolys, nvert = src->nverts, nhole = src->nfholes;
  p->fpoly = vf_alloc((size_t)nf + 1, sizeof(uint32_t));
  p->pvert = vf_alloc(npoly + 1, sizeof(uint32_t));
  p->vert = vf_alloc(nvert + 1, sizeof(uint32_t));
  p->fmarker = vf_alloc((size_t)nf + 1, sizeof(int32_t));
  p->fhole = vf_alloc((size_t)nf + 1, sizeof(uint32_t));
  p->fhole_xyz = vf_alloc(nhole + 1, 3 * sizeof(double));
  p->fvoff = vf_alloc((size_t)nf + 1, sizeof(uint32_t));
  p->fv = vf_alloc(nvert + 1, sizeof(uint32_t));
  if (!p->fpoly || !p->pvert || !p->vert || !p->fmarker || !p->fhole || !p->fhole_xyz ||
      !p->fvoff || !p->fv)
    goto oom;
  uint32_t ip = 0, iv = 0, ifv = 0;
  p->pvert[0] = 0;
  vf_num nm;
  vf_num_init(&nm);
  vf_num_range(&nm, p->xyz, 3 * (size_t)n);
  for (uint32_t f = 0; f < nf; f++) {
    p->fpoly[f] = ip;
    p->fvoff[f] = ifv;
    p->fmarker[f] = src->fmarker[f];
    int lost = 0; /* a polygon of f lost a corner to a repeated point */
    for (uint32_t q = src->fpoly[f]; q < src->fpoly[f + 1]; q++) {
      uint32_t k = src->pvert[q + 1] - src->pvert[q], first = iv;
      const uint32_t *v = src->vert + src->pvert[q];
      for (uint32_t j = 0; j < k; j++) {
        uint32_t c = p->canon[v[j]];
        if (iv > first && p->vert[iv - 1] == c) continue;
        p->vert[iv++] = c;
      }
      while (iv - first >= 2 && p->vert[iv - 1] == p->vert[first]) iv--; /* cyclic */
      uint32_t kept = iv - first;
      lost |= kept < k;
      if (kept < k && ((k >= 3 && kept < 3) || (k == 2 && kept < 2))) {
        iv = first; /* collapsed */
        p->ncollapsed++;
        if (p->first_collapsed == VF_NONE) p->first_collapsed = f;
        continue;
      }
      for (uint32_t j = first; j < iv; j++) p->fv[ifv++] = p->vert[j];
      p->pvert[++ip] = iv;
    }
    int has_area = 0; /* a polygon of 3 or more corners */
    for (uint32_t q = p->fpoly[f]; q < ip; q++) has_area |= p->pvert[q + 1] - p->pvert[q] >= 3;
    if (has_area && zero_area(&nm, p, p->pvert[p->fpoly[f]], iv)) {
      ip = p->fpoly[f]; /* all its corners on one line: the facet has no area */
      iv = p->pvert[ip];
      ifv = p->fvoff[f];
      p->nzero++;
      if (p->first_zero == VF_NONE) p->first_zero = f;
      if (!lost) {
        p->nflat++;
        if (p->first_flat == VF_NONE) p->first_flat = f;
      }
    }
    if (ip == p->fpoly[f]) {
      p->nempty++;
      if (p->first_empty == VF_NONE) p->first_empty = f;
    }
    /* distinct sorted vertex set of the facet */
    uint32_t s = p->fvoff[f];
    if (ifv - s <= 16) { /* the usual triangle or quad: insertion sort */
      for (uint32_t j = s + 1; j < ifv; j++)
        for (uint32_t k = j; k > s && p->fv[k - 1] > p->fv[k]; k--) {
          uint32_t x = p->fv[k];
          p->fv[k] = p->fv[k - 1];
          p->fv[k - 1] = x;
        }
    } else {
      qsort(p->fv + s, ifv - s, sizeof(uint32_t), cmp_u32);
    }
    uint32_t w = s;
    for (uint32_t j = s; j < ifv; j++)
      if (j == s || p->fv[j] != p->fv[w - 1]) p->fv[w++] = p->fv[j];
    ifv = w;
  }
  vf_num_clear(&nm);
  p->fpoly[nf] = ip;
  p->fvoff[nf] = ifv;
  p->fhole[0] = 0;
  if (nf) memcpy(p->fhole, src->fhole, ((size_t)nf + 1) * sizeof(uint32_t));
  if (nhole) memcpy(p->fhole_xyz, src->fhole_xyz, nhole * 3 * sizeof(double));

  /* explicit segments */
  uint32_t ne = src->nsegs;
  p->nexpl = ne;
  p->expl = vf_alloc((size_t)ne + 1, 2 * sizeof(uint32_t));
  if (!p->expl) goto oom;
  for (uint32_t s = 0; s < ne; s++) {
    p->expl[2 * s] = p->canon[src->seg[2 * s]];
    p->expl[2 * s + 1] = p->canon[src->seg[2 * s + 1]];
  }

  /* points inside segments become their vertices (see sp_build) */
  sp_split sp;
  if (sp_build(p, &sp)) goto oom;
  p->nsplit = (uint32_t)sp.n;
  if (sp.n && sp_apply_polygons(p, &sp)) {
    sp_free(&sp);
    goto oom;
  }
  ip = p->fpoly[nf];

  /* derived segments: records (min << 32 | max) with the facet (or explicit
   * marker) alongside, sorted; runs of equal pairs are one segment. A
   * 2-corner polygon or explicit segment with points inside gives its pieces. */
  {
    size_t nrec = 0;
    for (uint32_t q = 0; q < ip; q++) {
      uint32_t k = p->pvert[q + 1] - p->pvert[q];
      nrec += k >= 3 ? k : (k == 2 ? 1 : 0);
      if (k == 2) {
        uint32_t f0;
        nrec += sp_find(&sp, p->vert[p->pvert[q]], p->vert[p->pvert[q] + 1], &f0);
      }
    }
    nrec += ne;
    for (uint32_t s = 0; s < ne; s++) {
      uint32_t f0;
      nrec += sp_find(&sp, p->expl[2 * s], p->expl[2 * s + 1], &f0);
    }
    vf_u32v chain = {0};
    /* rec: pair key and, in a second array sorted along, facet id or UINT32_MAX */
    uint64_t *rec = vf_alloc(nrec, 2 * sizeof(uint64_t));
    if (!rec) {
      sp_free(&sp);
      goto oom;
    }
    size_t r = 0;
    for (uint32_t f = 0; f < nf; f++)
      for (uint32_t q = p->fpoly[f]; q < p->fpoly[f + 1]; q++) {
        uint32_t k = p->pvert[q + 1] - p->pvert[q];
        const uint32_t *v = p->vert + p->pvert[q];
        uint32_t ned = k >= 3 ? k : (k == 2 ? 1 : 0);
        for (uint32_t j = 0; j < ned; j++) {
          uint32_t a = v[j], b = v[(j + 1) % k];
          if (a == b) {
            p->ndegenerate++;
            continue;
          }
          chain.n = 0;
          if (vf_u32v_push(&chain, a) || (k == 2 && sp_between(&sp, a, b, &chain)) ||
              vf_u32v_push(&chain, b)) {
            free(rec), vf_u32v_free(&chain), sp_free(&sp);
            goto oom;
          }
          for (size_t i = 0; i + 1 < chain.n; i++) {
            uint32_t x = chain.v[i], y = chain.v[i + 1];
            rec[2 * r] = x < y ? (uint64_t)x << 32 | y : (uint64_t)y << 32 | x;
            rec[2 * r + 1] = vf_plc_line_facet(p, f) ? UINT32_MAX : f; /* a line facet's edge: explicit */
            r++;
          }
        }
      }
    for (uint32_t s = 0; s < ne; s++) {
      uint32_t a = p->expl[2 * s], b = p->expl[2 * s + 1];
      if (a == b) {
        p->ndegenerate++;
        continue;
      }
      chain.n = 0;
      if (vf_u32v_push(&chain, a) || sp_between(&sp, a, b, &chain) || vf_u32v_push(&chain, b)) {
        free(rec), vf_u32v_free(&chain), sp_free(&sp);
        goto oom;
      }
      for (size_t i = 0; i + 1 < chain.n; i++) {
        uint32_t x = chain.v[i], y = chain.v[i + 1];
        rec[2 * r] = x < y ? (uint64_t)x << 32 | y : (uint64_t)y << 32 | x;
        rec[2 * r + 1] = UINT32_MAX;
        r++;
      }
    }
    vf_u32v_free(&chain);
    sp_free(&sp);
    { /* by key, stably (radix): inside a run the facets stay ascending, explicit last */
      uint64_t *rk = vf_alloc(r + 1, sizeof(uint64_t)), *tk = vf_alloc(r + 1, sizeof(uint64_t));
      uint32_t *val = vf_alloc(r + 1, sizeof(uint32_t)), *tv = vf_alloc(r + 1, sizeof(uint32_t));
      if (!rk || !tk || !val || !tv) {
        free(rk);
        free(tk);
        free(val);
        free(tv);
        free(rec);
        goto oom;
      }
      for (size_t i = 0; i < r; i++) {
        rk[i] = rec[2 * i];
        val[i] = (uint32_t)rec[2 * i + 1];
      }
      vf_sort_kv(rk, val, r, (uint64_t)n << 32 | n, tk, tv);
      for (size_t i = 0; i < r; i++) {
        rec[2 * i] = rk[i];
        rec[2 * i + 1] = val[i];
      }
      free(rk);
      free(tk);
      free(val);
      free(tv);
    }
    size_t nseg = 0;
    for (size_t i = 0; i < r; i++)
      if (i == 0 || rec[2 * i] != rec[2 * i - 2]) nseg++;
    p->nsegs = (uint32_t)nseg;
    p->seg = vf_alloc(nseg, 2 * sizeof(uint32_t));
    p->seg_explicit = vf_zalloc(nseg, 1);
    p->sfoff = vf_alloc(nseg + 1, sizeof(uint32_t));
    p->sf = vf_alloc(r, sizeof(uint32_t));
    if (!p->seg || !p->seg_explicit || !p->sfoff || !p->sf) {
      free(rec);
      goto oom;
    }
    size_t s = 0, nsf = 0;
    for (size_t i = 0; i < r;) {
      size_t j = i;
      p->seg[2 * s] = (uint32_t)(rec[2 * i] >> 32);
      p->seg[2 * s + 1] = (uint32_t)(rec[2 * i] & 0xffffffffu);
      p->sfoff[s] = (uint32_t)nsf;
      size_t first = nsf;
      for (; j < r && rec[2 * j] == rec[2 * i]; j++) {
        if (rec[2 * j + 1] == UINT32_MAX)
          p->seg_explicit[s] = 1;
        else
          p->sf[nsf++] = (uint32_t)rec[2 * j + 1];
      }
      /* (ascending already: the sort above is stable and records go by facet) */
      size_t w = first;
      for (size_t k = first; k < nsf; k++)
        if (k == first || p->sf[k] != p->sf[w - 1]) p->sf[w++] = p->sf[k];
      nsf = w;
      s++;
      i = j;
    }
    p->sfoff[nseg] = (uint32_t)nsf;
    free(rec);
  }

  /* volume holes, regions */
  p->nvholes = src->nvholes;
  p->vhole_xyz = vf_alloc((size_t)p->nvholes + 1, 3 * sizeof(double));
  p->nregions = src->nregions;
  p->region_xyz = vf_alloc((size_t)p->nregions + 1, 3 * sizeof(double));
  p->region_attr = vf_alloc((size_t)p->nregions + 1, sizeof(double));
  if (!p->vhole_xyz || !p->region_xyz || !p->region_attr) goto oom;
  if (p->nvholes) memcpy(p->vhole_xyz, src->vhole_xyz, (size_t)p->nvholes * 3 * sizeof(double));
  if (p->nregions) {
    memcpy(p->region_xyz, src->region_xyz, (size_t)p->nregions * 3 * sizeof(double));
    memcpy(p->region_attr, src->region_attr, (size_t)p->nregions * sizeof(double));
  }
  return 0;
oom:
  snprintf(err, errlen, "out of memory while building the PLC");
  free(ord);
  free(key);
  vf_plc_free(p);
  return -1;
}

void vf_plc_free(vf_plc *p) {
  vf_plcfile_free(&p->file);
  free(p->xyz);
  free(p->canon);
  free(p->fpoly);
  free(p->pvert);
  free(p->vert);
  free(p->fmarker);
  free(p->fhole);
  free(p->fhole_xyz);
  free(p->fvoff);
  free(p->fv);
  free(p->expl);
  free(p->seg);
  free(p->seg_explicit);
  free(p->sfoff);
  free(p->sf);
  free(p->vhole_xyz);
  free(p->region_xyz);
  free(p->region_attr);
  memset(p, 0, sizeof *p);
}

uint32_t vf_plc_find_seg(const vf_plc *p, uint32_t a, uint32_t b) {
  uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
  size_t l = 0, h = p->nsegs;
  while (l < h) {
    size_t m = (l + h) / 2;
    uint32_t x = p->seg[2 * m], y = p->seg[2 * m + 1];
    if (x < lo || (x == lo && y < hi))
      l = m + 1;
    else
      h = m;
  }
  if (l < p->nsegs && p->seg[2 * l] == lo && p->seg[2 * l + 1] == hi) return (uint32_t)l;
  return UINT32_MAX;
}

const char *vf_plc_where(const vf_plc *p, char kind, uint32_t i, char *buf, size_t n) {
  return vf_plcfile_where(&p->file, p->path ? p->path : "PLC", kind, i, buf, n);
}
