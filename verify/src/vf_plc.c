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

int vf_plc_from_file(vf_plc *p, vf_plcfile *pf, const char *path, char *err, size_t errlen) {
  memset(p, 0, sizeof *p);
  p->file = *pf;
  memset(pf, 0, sizeof *pf);
  p->path = path;
  p->first_collapsed = p->first_empty = p->first_zero = VF_NONE;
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

  /* derived segments: records (min << 32 | max) with the facet (or explicit
   * marker) alongside, sorted; runs of equal pairs are one segment. */
  {
    size_t nrec = 0;
    for (uint32_t q = 0; q < ip; q++) {
      uint32_t k = p->pvert[q + 1] - p->pvert[q];
      nrec += k >= 3 ? k : (k == 2 ? 1 : 0);
    }
    nrec += ne;
    /* rec: pair key and, in a second array sorted along, facet id or UINT32_MAX */
    uint64_t *rec = vf_alloc(nrec, 2 * sizeof(uint64_t));
    if (!rec) goto oom;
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
          uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
          rec[2 * r] = (uint64_t)lo << 32 | hi;
          rec[2 * r + 1] = vf_plc_line_facet(p, f) ? UINT32_MAX : f; /* a line facet's edge: explicit */
          r++;
        }
      }
    for (uint32_t s = 0; s < ne; s++) {
      uint32_t a = p->expl[2 * s], b = p->expl[2 * s + 1];
      if (a == b) {
        p->ndegenerate++;
        continue;
      }
      uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
      rec[2 * r] = (uint64_t)lo << 32 | hi;
      rec[2 * r + 1] = UINT32_MAX;
      r++;
    }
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
