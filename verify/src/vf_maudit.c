/* vf_maudit.c -- merges that make no planar region: see vf_maudit.h. */
#include "vf_maudit.h"

#include "vf_num.h"
#include "vf_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct maud {
  vf_state *st;
  const vf_plc *p;
  uint32_t *gid;     /* per facet: its group's root */
  uint32_t *goff, *gmem; /* members of each root (CSR by root id) */
  int8_t *axis;      /* per root: the dropped coordinate, -1 single facet */
  double *box;       /* per facet: 2D box (lo i, lo j, hi i, hi j) in its group's plane */
  uint8_t *tri;      /* per facet: 1 a triangle member */
} maud;

#define X(id) (a->p->xyz + 3 * (size_t)(id))

/* The 3 corners of facet f when it is one triangle with no holes, else NULL. */
static const uint32_t *tri_of(const vf_plc *p, uint32_t f) {
  if (p->fpoly[f + 1] - p->fpoly[f] != 1 || p->fhole[f + 1] != p->fhole[f]) return NULL;
  uint32_t q = p->fpoly[f];
  return p->pvert[q + 1] - p->pvert[q] == 3 ? p->vert + p->pvert[q] : NULL;
}

static int o2(maud *a, int ax, uint32_t u, uint32_t v, uint32_t w) {
  return vf_orient2d(&a->st->num, X(u), X(v), X(w), (ax + 1) % 3, (ax + 2) % 3);
}

/* Interiors of the projected triangles t, u (both with area) meet: no edge
 * line of either has the other wholly on its closed outer side. */
static int tri_tri(maud *a, int ax, const uint32_t *t, const uint32_t *u) {
  for (int pass = 0; pass < 2; pass++) {
    const uint32_t *x = pass ? u : t, *y = pass ? t : u;
    int s = o2(a, ax, x[0], x[1], x[2]);
    for (int i = 0; i < 3; i++) {
      uint32_t e0 = x[i], e1 = x[(i + 1) % 3];
      if (s * o2(a, ax, e0, e1, y[0]) <= 0 && s * o2(a, ax, e0, e1, y[1]) <= 0 &&
          s * o2(a, ax, e0, e1, y[2]) <= 0)
        return 0;
    }
  }
  return 1;
}

/* Closed segments uv and wz meet in the projection. */
static int seg_seg(maud *a, int ax, uint32_t u, uint32_t v, uint32_t w, uint32_t z) {
  int d1 = o2(a, ax, u, v, w), d2 = o2(a, ax, u, v, z);
  int d3 = o2(a, ax, w, z, u), d4 = o2(a, ax, w, z, v);
  if (d1 * d2 < 0 && d3 * d4 < 0) return 1;
  /* a touching or collinear configuration: an end of one on the other */
  int i = (ax + 1) % 3, j = (ax + 2) % 3;
  const uint32_t q[4][3] = {{u, v, w}, {u, v, z}, {w, z, u}, {w, z, v}};
  const int d[4] = {d1, d2, d3, d4};
  for (int k = 0; k < 4; k++) {
    if (d[k]) continue;
    const double *s0 = X(q[k][0]), *s1 = X(q[k][1]), *pt = X(q[k][2]);
    int in = 1;
    for (int c = 0; c < 2 && in; c++) {
      int ci = c ? j : i;
      double lo = s0[ci] < s1[ci] ? s0[ci] : s1[ci], hi = s0[ci] < s1[ci] ? s1[ci] : s0[ci];
      in = pt[ci] >= lo && pt[ci] <= hi;
    }
    if (in) return 1;
  }
  return 0;
}

/* Point w in the closed projected triangle t (with area). */
static int pt_in_tri(maud *a, int ax, const uint32_t *t, uint32_t w) {
  int s = o2(a, ax, t[0], t[1], t[2]);
  for (int k = 0; k < 3; k++)
    if (s * o2(a, ax, t[k], t[(k + 1) % 3], w) < 0) return 0;
  return 1;
}

/* The segment uv (not an edge of t) meets the closed projected triangle t. */
static int seg_tri(maud *a, int ax, uint32_t u, uint32_t v, const uint32_t *t) {
  int iu = -1, iv = -1;
  for (int k = 0; k < 3; k++) {
    if (t[k] == u) iu = k;
    if (t[k] == v) iv = k;
  }
  if (iu >= 0 && iv >= 0) return 1;
  if (iu >= 0 || iv >= 0) { /* from a corner: within the closed wedge there */
    int k = iu >= 0 ? iu : iv;
    uint32_t c = t[k], o = iu >= 0 ? v : u, q = t[(k + 1) % 3], r = t[(k + 2) % 3];
    int s = o2(a, ax, c, q, r);
    return s * o2(a, ax, c, q, o) >= 0 && s * o2(a, ax, c, o, r) >= 0;
  }
  return pt_in_tri(a, ax, t, u) || pt_in_tri(a, ax, t, v) || seg_seg(a, ax, u, v, t[0], t[1]) ||
         seg_seg(a, ax, u, v, t[1], t[2]) || seg_seg(a, ax, u, v, t[2], t[0]);
}

static int box_meet(const double *b, const double *c) {
  return b[0] <= c[2] && c[0] <= b[2] && b[1] <= c[3] && c[1] <= b[3];
}

static void mark(uint8_t *unsafe, uint32_t f, long *n) {
  if (unsafe[f]) return;
  unsafe[f] = 1;
  (*n)++;
}

typedef struct lokey {
  double lo;
  uint32_t f;
} lokey;

static int cmp_lokey(const void *x, const void *y) {
  const lokey *u = x, *v = y;
  if (u->lo != v->lo) return u->lo < v->lo ? -1 : 1;
  return (u->f > v->f) - (u->f < v->f);
}

/* Members of group r sorted by the low end of their box; tmp has room for
 * every facet. */
static void sort_members(maud *a, uint32_t r, lokey *tmp) {
  uint32_t *m = a->gmem + a->goff[r];
  uint32_t n = a->goff[r + 1] - a->goff[r];
  for (uint32_t k = 0; k < n; k++) tmp[k] = (lokey){a->box[4 * (size_t)m[k]], m[k]};
  qsort(tmp, n, sizeof *tmp, cmp_lokey);
  for (uint32_t k = 0; k < n; k++) m[k] = tmp[k].f;
}

static int cmp_u64(const void *x, const void *y) {
  uint64_t u = *(const uint64_t *)x, v = *(const uint64_t *)y;
  return (u > v) - (u < v);
}

long vf_merge_audit(vf_state *st, const uint8_t *join, uint8_t *unsafe) {
  const vf_plc *p = st->plc;
  uint32_t nf = p->nfacets;
  maud a;
  memset(&a, 0, sizeof a);
  a.st = st;
  a.p = p;
  long nnew = 0;
  vf_uf uf = {0};
  uint64_t *vg = NULL; /* (point << 32 | root) of every vertex of a merged group */
  a.gid = vf_alloc(nf + 1, sizeof(uint32_t));
  a.goff = vf_zalloc((size_t)nf + 2, sizeof(uint32_t));
  a.gmem = vf_alloc(nf + 1, sizeof(uint32_t));
  a.axis = vf_alloc(nf + 1, 1);
  a.box = vf_alloc(4 * (size_t)nf + 4, sizeof(double));
  a.tri = vf_zalloc(nf + 1, 1);
  if (!a.gid || !a.goff || !a.gmem || !a.axis || !a.box || !a.tri || vf_uf_init(&uf, nf ? nf : 1)) {
    nnew = -1;
    goto out;
  }
  for (uint32_t s = 0; s < p->nsegs; s++)
    if (join[s] && p->sfoff[s + 1] - p->sfoff[s] == 2) vf_uf_union(&uf, p->sf[p->sfoff[s]], p->sf[p->sfoff[s] + 1]);
  for (uint32_t f = 0; f < nf; f++) a.gid[f] = vf_uf_find(&uf, f);
  for (uint32_t f = 0; f < nf; f++) a.goff[a.gid[f] + 1]++;
  for (uint32_t f = 0; f < nf; f++) a.goff[f + 1] += a.goff[f];
  {
    uint32_t *fill = vf_alloc(nf + 1, sizeof(uint32_t));
    if (!fill) {
      nnew = -1;
      goto out;
    }
    memcpy(fill, a.goff, (nf + 1) * sizeof(uint32_t));
    for (uint32_t f = 0; f < nf; f++) a.gmem[fill[a.gid[f]]++] = f;
    free(fill);
  }
  /* the plane of each merged group: the largest component of the sum of
   * its members' Newell normals, each turned to agree with the sum so far
   * (doubles: this only picks the plane) */
  for (uint32_t r = 0; r < nf; r++) {
    a.axis[r] = -1;
    if (a.goff[r + 1] - a.goff[r] < 2) continue;
    double n[3] = {0, 0, 0};
    for (uint32_t k = a.goff[r]; k < a.goff[r + 1]; k++) {
      uint32_t f = a.gmem[k];
      for (uint32_t q = p->fpoly[f]; q < p->fpoly[f + 1]; q++) {
        uint32_t m = p->pvert[q + 1] - p->pvert[q];
        const uint32_t *v = p->vert + p->pvert[q];
        double w[3] = {0, 0, 0};
        for (uint32_t i = 0; m >= 3 && i < m; i++) {
          const double *x = p->xyz + 3 * (size_t)v[i], *y = p->xyz + 3 * (size_t)v[(i + 1) % m];
          for (int d = 0; d < 3; d++) {
            int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
            w[d] += (x[d1] - y[d1]) * (x[d2] + y[d2]);
          }
        }
        double dot = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
        for (int d = 0; d < 3; d++) n[d] += dot < 0 ? -w[d] : w[d];
      }
    }
    int k = 0;
    for (int d = 1; d < 3; d++)
      if (fabs(n[d]) > fabs(n[k])) k = d;
    a.axis[r] = (int8_t)k;
  }
  /* members: triangles with no area in the projection are unsafe; every
   * member gets the 2D box of its vertices */
  size_t nvg = 0, capvg = 0;
  for (uint32_t f = 0; f < nf; f++) {
    int ax = a.axis[a.gid[f]];
    if (ax < 0) continue;
    int i = (ax + 1) % 3, j = (ax + 2) % 3, any = 0;
    double *b = a.box + 4 * (size_t)f;
    for (uint32_t k = p->fvoff[f]; k < p->fvoff[f + 1]; k++) {
      const double *x = p->xyz + 3 * (size_t)p->fv[k];
      if (!any || x[i] < b[0]) b[0] = x[i];
      if (!any || x[j] < b[1]) b[1] = x[j];
      if (!any || x[i] > b[2]) b[2] = x[i];
      if (!any || x[j] > b[3]) b[3] = x[j];
      any = 1;
      if (nvg == capvg) {
        size_t nc = capvg ? 2 * capvg : 64;
        uint64_t *nv = realloc(vg, nc * sizeof *nv);
        if (!nv) {
          nnew = -1;
          goto out;
        }
        vg = nv, capvg = nc;
      }
      vg[nvg++] = (uint64_t)p->fv[k] << 32 | a.gid[f];
    }
    if (!any) b[0] = b[1] = 1, b[2] = b[3] = 0; /* no vertices: meets nothing */
    const uint32_t *t = tri_of(p, f);
    if (!t) continue;
    if (!o2(&a, ax, t[0], t[1], t[2])) {
      mark(unsafe, f, &nnew);
      continue;
    }
    a.tri[f] = 1;
  }
  if (nvg) qsort(vg, nvg, sizeof *vg, cmp_u64);
  /* 1. two triangle members of one group whose interiors meet: a sweep
   * over the members sorted by the low end of their box */
  lokey *lk = vf_alloc(nf + 1, sizeof *lk);
  if (!lk) {
    nnew = -1;
    goto out;
  }
  for (uint32_t r = 0; r < nf; r++) {
    if (a.axis[r] < 0) continue;
    sort_members(&a, r, lk);
    for (uint32_t x = a.goff[r]; x < a.goff[r + 1]; x++) {
      uint32_t f = a.gmem[x];
      if (!a.tri[f]) continue;
      const double *bf = a.box + 4 * (size_t)f;
      for (uint32_t y = x + 1; y < a.goff[r + 1]; y++) {
        uint32_t g = a.gmem[y];
        const double *bg = a.box + 4 * (size_t)g;
        if (bg[0] > bf[2]) break;
        if (!a.tri[g] || !box_meet(bf, bg)) continue;
        if (tri_tri(&a, a.axis[r], tri_of(p, f), tri_of(p, g))) {
          mark(unsafe, f, &nnew);
          mark(unsafe, g, &nnew);
        }
      }
    }
  }
  free(lk);
  /* 2. a segment that is not joined, with no facet in the group, between
   * two of its vertices, through a member */
  for (uint32_t s = 0; s < p->nsegs && nvg; s++) {
    if (join[s]) continue;
    uint32_t u = p->seg[2 * s], v = p->seg[2 * s + 1];
    size_t lo = 0, hi = nvg;
    while (lo < hi) {
      size_t mid = lo + (hi - lo) / 2;
      if (vg[mid] >> 32 < u)
        lo = mid + 1;
      else
        hi = mid;
    }
    for (size_t k = lo; k < nvg && vg[k] >> 32 == u; k++) {
      if (k > lo && vg[k] == vg[k - 1]) continue;
      uint32_t r = (uint32_t)vg[k];
      uint64_t key = (uint64_t)v << 32 | r;
      if (!bsearch(&key, vg, nvg, sizeof *vg, cmp_u64)) continue;
      int own = 0;
      for (uint32_t q = p->sfoff[s]; q < p->sfoff[s + 1] && !own; q++) own = a.gid[p->sf[q]] == r;
      if (own) continue;
      int ax = a.axis[r], i = (ax + 1) % 3, j = (ax + 2) % 3, hit = 0;
      const double *xu = p->xyz + 3 * (size_t)u, *xv = p->xyz + 3 * (size_t)v;
      double bs[4] = {xu[i] < xv[i] ? xu[i] : xv[i], xu[j] < xv[j] ? xu[j] : xv[j],
                      xu[i] < xv[i] ? xv[i] : xu[i], xu[j] < xv[j] ? xv[j] : xu[j]};
      for (uint32_t q = a.goff[r]; q < a.goff[r + 1]; q++) {
        uint32_t f = a.gmem[q];
        if (!box_meet(bs, a.box + 4 * (size_t)f)) continue;
        if (!a.tri[f] && tri_of(p, f)) continue; /* a triangle with no area: marked */
        if (!a.tri[f] || seg_tri(&a, ax, u, v, tri_of(p, f))) {
          hit = 1;
          mark(unsafe, f, &nnew);
        }
      }
      /* the members holding u or v go too, so that no part left of the
       * group has both ends of the segment */
      for (uint32_t q = a.goff[r]; hit && q < a.goff[r + 1]; q++) {
        uint32_t f = a.gmem[q];
        for (uint32_t w = p->fvoff[f]; w < p->fvoff[f + 1]; w++)
          if (p->fv[w] == u || p->fv[w] == v) mark(unsafe, f, &nnew);
      }
    }
  }
out:
  vf_uf_free(&uf);
  free(vg);
  free(a.gid);
  free(a.goff);
  free(a.gmem);
  free(a.axis);
  free(a.box);
  free(a.tri);
  return nnew;
}
