/* vf_domain.c -- patches of the boundary and the regions outside the mesh
 * (see vf_domain.h). */
#include "vf_domain.h"

#include "vf_geom.h"
#include "vf_locate.h"
#include "vf_topo.h"

#include <gmp.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define P(v) (st->mesh->xyz + 3 * (size_t)(v))

/* ------------------------------------------------------------ gluing at edges */

typedef struct fanent {
  uint32_t c;   /* apex */
  uint32_t t;   /* triangle */
  int fwd;      /* the triangle runs a -> b: its pos side is counterclockwise about b - a */
  int half;     /* 0: angle in [0, pi) from the first apex, 1: [pi, 2 pi) */
} fanent;

/* sign of perp(c0) . perp(c) for perp(x) = (x - a) minus its part along b - a:
 * whether two apexes coplanar with the edge lie on the same side of it */
static int same_side(const double *a, const double *b, const double *c0, const double *c) {
  mpq_t u[3], p[3], q[3], up, uq, uu, pq, x;
  vf_q3_init(u);
  vf_q3_init(p);
  vf_q3_init(q);
  mpq_inits(up, uq, uu, pq, x, NULL);
  vf_q3_sub(u, b, a);
  vf_q3_sub(p, c0, a);
  vf_q3_sub(q, c, a);
  vf_q3_dot(up, u, p);
  vf_q3_dot(uq, u, q);
  vf_q3_dot(uu, u, u);
  vf_q3_dot(pq, p, q);
  /* perp(p).perp(q) |u|^2 = (p.q)|u|^2 - (u.p)(u.q) */
  mpq_mul(pq, pq, uu);
  mpq_mul(x, up, uq);
  mpq_sub(pq, pq, x);
  int s = mpq_sgn(pq);
  vf_q3_clear(u);
  vf_q3_clear(p);
  vf_q3_clear(q);
  mpq_clears(up, uq, uu, pq, x, NULL);
  return s;
}

/* The k triangles at edge ab (a < b), sorted counterclockwise about b - a
 * from the first (insertion sort: k is small); 0 when two lie in one
 * half-plane (a fold), 1 sorted. */
static int fan_sort(vf_state *st, uint32_t a, uint32_t b, fanent *fe, uint32_t k) {
  const double *A = P(a), *B = P(b), *C0 = P(fe[0].c);
  for (uint32_t i = 0; i < k; i++) {
    int o = i ? vf_orient3d(&st->num, A, B, C0, P(fe[i].c)) : 0;
    fe[i].half = o > 0 ? 0 : o < 0 ? 1 : (i == 0 || same_side(A, B, C0, P(fe[i].c)) > 0 ? 0 : 1);
  }
  for (uint32_t i = 1; i < k; i++) {
    fanent x = fe[i];
    uint32_t j = i;
    while (j > 0) {
      const fanent *y = &fe[j - 1];
      int before; /* y before x */
      if (y->half != x.half) {
        before = y->half < x.half;
      } else {
        int o = vf_orient3d(&st->num, A, B, P(y->c), P(x.c));
        if (o == 0) return 0;
        before = o > 0; /* x counterclockwise of y */
      }
      if (before) break;
      fe[j] = fe[j - 1];
      j--;
    }
    fe[j] = x;
  }
  return 1;
}

typedef struct sedge {
  uint64_t key; /* min << 32 | max */
  uint32_t t;
} sedge;

int vf_surf_glue(vf_state *st, const vf_surf *sf, vf_uf *uf, uint64_t *folds, vf_result *r) {
  char b1[128], b2[128];
  size_t ne = 3 * (size_t)sf->ntri;
  sedge *se = vf_alloc(ne + 1, sizeof *se);
  fanent *fe = NULL;
  size_t fcap = 0;
  if (!se) return -1;
  for (uint32_t t = 0; t < sf->ntri; t++)
    for (int k = 0; k < 3; k++) {
      uint32_t x = sf->tri[3 * (size_t)t + k], y = sf->tri[3 * (size_t)t + (k + 1) % 3];
      se[3 * (size_t)t + k].key = x < y ? (uint64_t)x << 32 | y : (uint64_t)y << 32 | x;
      se[3 * (size_t)t + k].t = t;
    }
  { /* by (key, t): the rows are made in order of t, so a stable sort by key */
    uint64_t *k = vf_alloc(ne + 1, sizeof(uint64_t)), kmax = 0;
    uint32_t *perm = vf_alloc(ne + 1, sizeof(uint32_t));
    sedge *so = vf_alloc(ne + 1, sizeof *so);
    int bad = !k || !perm || !so;
    for (size_t i = 0; i < ne && !bad; i++) {
      k[i] = se[i].key;
      if (k[i] > kmax) kmax = k[i];
    }
    if (!bad) bad = vf_sort_order(k, ne, kmax, perm) != 0;
    for (size_t i = 0; i < ne && !bad; i++) so[i] = se[perm[i]];
    free(k);
    free(perm);
    if (bad) {
      free(so);
      free(se);
      return -1;
    }
    free(se);
    se = so;
  }
  for (size_t i = 0; i < ne;) {
    size_t j = i;
    while (j < ne && se[j].key == se[i].key) j++;
    uint32_t k = (uint32_t)(j - i), a = (uint32_t)(se[i].key >> 32), b = (uint32_t)se[i].key;
    if (k > fcap) {
      fcap = 2 * (size_t)k + 8;
      fanent *nf = realloc(fe, fcap * sizeof *fe);
      if (!nf) {
        free(se);
        free(fe);
        return -1;
      }
      fe = nf;
    }
    for (uint32_t q = 0; q < k; q++) {
      uint32_t t = se[i + q].t;
      const uint32_t *v = sf->tri + 3 * (size_t)t;
      int ia = v[0] == a ? 0 : v[1] == a ? 1 : 2;
      fe[q].t = t;
      fe[q].fwd = v[(ia + 1) % 3] == b;
      fe[q].c = v[0] != a && v[0] != b ? v[0] : v[1] != a && v[1] != b ? v[1] : v[2];
    }
    if (k == 2 && fe[0].t < sf->nb && fe[1].t < sf->nb && fe[0].fwd != fe[1].fwd) {
      vf_uf_union(uf, sf->pos[fe[0].t], sf->pos[fe[1].t]); /* two boundary faces */
    } else if (k == 2 && fe[0].t >= sf->nb && fe[1].t >= sf->nb && sf->pos[fe[0].t] == sf->pos[fe[1].t]) {
      /* inside one sheet: its sides are its own nodes already */
    } else if (!fan_sort(st, a, b, fe, k)) {
      (*folds)++;
      vf_fail(r, "surfaces at edge %s %s: two lie in one half-plane (a fold)", vf_pt(st, a, b1, sizeof b1),
              vf_pt(st, b, b2, sizeof b2));
    } else {
      /* sector q: counterclockwise side of fe[q], clockwise side of fe[q+1] */
      for (uint32_t q = 0; q < k; q++) {
        const fanent *x = &fe[q], *y = &fe[(q + 1) % k];
        uint32_t s1 = x->fwd ? sf->pos[x->t] : sf->neg[x->t];
        uint32_t s2 = y->fwd ? sf->neg[y->t] : sf->pos[y->t];
        if (s1 == VF_NONE && s2 == VF_NONE) continue; /* inside the mesh */
        if (s1 == VF_NONE || s2 == VF_NONE) {
          (*folds)++;
          vf_fail(r, "surfaces at edge %s %s do not alternate inside and outside around it "
                     "(%u surfaces: a fold or an overlap)",
                  vf_pt(st, a, b1, sizeof b1), vf_pt(st, b, b2, sizeof b2), k);
          break;
        }
        vf_uf_union(uf, s1, s2);
      }
    }
    i = j;
  }
  free(se);
  free(fe);
  return 0;
}

/* ------------------------------------------------------------ perturbed directions */

/* Direction d of the six: main axis d / 2, sign s = d even ? +1 : -1; the
 * perturbation adds e times the next axis and e^2 the one after, with the same
 * sign: D = s (e_i0 + e e_i1 + e^2 e_i2). The order it defines on points is
 * lexicographic on (s x_i0, s x_i1, s x_i2). */
typedef struct vdir {
  int ax[3];
  int s;
} vdir;

static vdir dir_of(int d) {
  vdir r;
  r.ax[0] = d / 2;
  r.ax[1] = (d / 2 + 1) % 3;
  r.ax[2] = (d / 2 + 2) % 3;
  r.s = d % 2 ? -1 : 1;
  return r;
}

/* x after y in the order of direction dr */
static int after(const vdir *dr, const double *x, const double *y) {
  for (int k = 0; k < 3; k++) {
    double a = dr->s * x[dr->ax[k]], b = dr->s * y[dr->ax[k]];
    if (a != b) return a > b;
  }
  return 0;
}

/* Sign of n . D for n = (q - p) x (r - p): its components are 2D
 * orientations (n_x on (y, z), n_y on (z, x), n_z on (x, y)); the first
 * nonzero one along D's axes, times D's sign. 0 only when n = 0. */
static int normal_dot_dir(vf_state *st, const double *p, const double *q, const double *r,
                          const vdir *dr) {
  for (int k = 0; k < 3; k++) {
    int i = dr->ax[k];
    int o = vf_orient2d(&st->num, p, q, r, (i + 1) % 3, (i + 2) % 3);
    if (o) return dr->s * o;
  }
  return 0;
}

/* ------------------------------------------------------------ the rays */

/* Triangles a ray can meet, bucketed on a grid of the two coordinates
 * across the ray's axis (one grid per axis, built when first needed). */
typedef struct rgrid {
  int built;
  double lo[2], sc[2];
  uint32_t n[2];
  uint32_t *off, *item;
} rgrid;

typedef struct rayctx {
  vf_state *st;
  uint32_t ntri;
  const uint32_t *tri;  /* 3 per triangle, oriented: its positive side is where its normal points */
  rgrid g[3];
} rayctx;

static uint32_t cell_of(const rgrid *g, int k, double x) {
  double c = (x - g->lo[k]) * g->sc[k];
  if (!(c > 0)) return 0;
  if (c >= g->n[k]) return g->n[k] - 1;
  return (uint32_t)c;
}

static int grid_build(rayctx *rc, int axis) {
  rgrid *g = &rc->g[axis];
  vf_state *st = rc->st;
  int u = (axis + 1) % 3, v = (axis + 2) % 3, uv[2] = {u, v};
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (uint32_t t = 0; t < rc->ntri; t++)
    for (int q = 0; q < 3; q++)
      for (int k = 0; k < 2; k++) {
        double x = P(rc->tri[3 * (size_t)t + q])[uv[k]];
        if (x < lo[k]) lo[k] = x;
        if (x > hi[k]) hi[k] = x;
      }
  /* cells about the size of a mean triangle's box (so each triangle lands in
   * a few cells), at most 2048 a side and about 16 per triangle in all */
  double ext[2] = {0, 0};
  for (uint32_t t = 0; t < rc->ntri; t++)
    for (int k = 0; k < 2; k++) {
      double a = P(rc->tri[3 * (size_t)t])[uv[k]], b = a;
      for (int q = 1; q < 3; q++) {
        double x = P(rc->tri[3 * (size_t)t + q])[uv[k]];
        a = x < a ? x : a;
        b = x > b ? x : b;
      }
      ext[k] += b - a;
    }
  double budget = 16.0 * rc->ntri + 16;
  for (int k = 0; k < 2; k++) {
    double span = hi[k] - lo[k], mean = rc->ntri ? ext[k] / rc->ntri : 0;
    double n = span > 0 && mean > 0 ? span / mean : 1;
    if (n > 2048) n = 2048;
    if (n < 1) n = 1;
    g->n[k] = (uint32_t)n;
  }
  while ((double)g->n[0] * g->n[1] > budget) {
    int k = g->n[0] >= g->n[1] ? 0 : 1;
    g->n[k] = (g->n[k] + 1) / 2;
  }
  for (int k = 0; k < 2; k++) {
    g->lo[k] = rc->ntri ? lo[k] : 0;
    g->sc[k] = rc->ntri && hi[k] > lo[k] ? g->n[k] / (hi[k] - lo[k]) : 0;
  }
  size_t nc = (size_t)g->n[0] * g->n[1];
  g->off = calloc(nc + 1, sizeof(uint32_t));
  if (!g->off) return -1;
  size_t total = 0;
  for (int pass = 0; pass < 2; pass++) {
    for (uint32_t t = 0; t < rc->ntri; t++) {
      double blo[2] = {INFINITY, INFINITY}, bhi[2] = {-INFINITY, -INFINITY};
      for (int q = 0; q < 3; q++)
        for (int k = 0; k < 2; k++) {
          double x = P(rc->tri[3 * (size_t)t + q])[uv[k]];
          if (x < blo[k]) blo[k] = x;
          if (x > bhi[k]) bhi[k] = x;
        }
      uint32_t i0 = cell_of(g, 0, blo[0]), i1 = cell_of(g, 0, bhi[0]);
      uint32_t j0 = cell_of(g, 1, blo[1]), j1 = cell_of(g, 1, bhi[1]);
      for (uint32_t j = j0; j <= j1; j++)
        for (uint32_t i = i0; i <= i1; i++) {
          size_t c = (size_t)j * g->n[0] + i;
          if (pass == 0)
            g->off[c + 1]++;
          else
            g->item[g->off[c]++] = t;
        }
    }
    if (pass == 0) {
      uint64_t sum = 0;
      for (size_t c = 0; c < nc; c++) sum += g->off[c + 1];
      if (sum > UINT32_MAX - 1) return -1; /* cannot be bucketed: out of memory, in effect */
      for (size_t c = 0; c < nc; c++) g->off[c + 1] += g->off[c];
      total = g->off[nc];
      g->item = malloc((total + 1) * sizeof(uint32_t));
      if (!g->item) return -1;
    } else {
      for (size_t c = nc; c > 0; c--) g->off[c] = g->off[c - 1];
      g->off[0] = 0;
    }
  }
  g->built = 1;
  return 0;
}

/* The axes in order of how few triangles a ray along them is expected to
 * meet in its grid cell (sum over triangles of the fraction of the cross
 * section their box covers): rays are cast along the first. */
static void axis_order(const rayctx *rc, int order[3]) {
  vf_state *st = rc->st;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  double ext[3] = {0, 0, 0}, cost[3];
  for (uint32_t t = 0; t < rc->ntri; t++)
    for (int k = 0; k < 3; k++) {
      double a = INFINITY, b = -INFINITY;
      for (int q = 0; q < 3; q++) {
        double x = P(rc->tri[3 * (size_t)t + q])[k];
        a = x < a ? x : a;
        b = x > b ? x : b;
      }
      lo[k] = a < lo[k] ? a : lo[k];
      hi[k] = b > hi[k] ? b : hi[k];
      ext[k] += b - a;
    }
  for (int k = 0; k < 3; k++) {
    int u = (k + 1) % 3, v = (k + 2) % 3;
    double fu = hi[u] > lo[u] ? ext[u] / (hi[u] - lo[u]) : rc->ntri;
    double fv = hi[v] > lo[v] ? ext[v] / (hi[v] - lo[v]) : rc->ntri;
    cost[k] = fu * fv; /* about ntri^2 times the mean cross-section fraction */
    order[k] = k;
  }
  for (int i = 1; i < 3; i++)
    for (int j = i; j > 0 && cost[order[j]] < cost[order[j - 1]]; j--) {
      int x = order[j];
      order[j] = order[j - 1];
      order[j - 1] = x;
    }
}

/* A hit: the ray's parameter s = N / (n . D), exactly (n . D as its three
 * coefficients in e). */
typedef struct hit {
  uint32_t t;
  mpq_t N, n[3];
} hit;

/* n = (b - a) x (c - a) and N = n . (a - o), exactly, into h. */
static void hit_fill(hit *h, const double *o, const double *a, const double *b, const double *c) {
  mpq_t u[3], v[3], w[3];
  vf_q3_init(u);
  vf_q3_init(v);
  vf_q3_init(w);
  vf_q3_sub(u, b, a);
  vf_q3_sub(v, c, a);
  vf_q3_sub(w, a, o);
  vf_q3_cross(h->n, u, v);
  vf_q3_dot(h->N, h->n, w);
  vf_q3_clear(u);
  vf_q3_clear(v);
  vf_q3_clear(w);
}

/* sign(s1 - s2) for s = N / (n . D) (both n . D nonzero). */
static int hit_cmp(const hit *h1, const hit *h2, const vdir *dr) {
  mpq_t c, t;
  mpq_inits(c, t, NULL);
  int sg = 0, s1 = 0, s2 = 0;
  for (int k = 0; k < 3 && !sg; k++) {
    int i = dr->ax[k];
    mpq_mul(c, h1->N, h2->n[i]);
    mpq_mul(t, h2->N, h1->n[i]);
    mpq_sub(c, c, t);
    sg = mpq_sgn(c);
  }
  for (int k = 0; k < 3 && !s1; k++) s1 = mpq_sgn(h1->n[dr->ax[k]]);
  for (int k = 0; k < 3 && !s2; k++) s2 = mpq_sgn(h2->n[dr->ax[k]]);
  mpq_clears(c, t, NULL);
  /* N1 d2 - N2 d1 has the sign dr->s * sg; divide by d1 d2 (signs s s1, s s2) */
  return dr->s * sg * s1 * s2 * dr->s * dr->s;
}

/* The first triangle the ray o + s D (s > 0, D of direction d) meets,
 * skipping triangles with vertex skip: *first = its index (VF_NONE: none),
 * *from_pos = 1 when met from its positive side. Returns 0, 1 when two
 * triangles are met at the same parameter (undecided), -1 out of memory. */
static int ray_first(rayctx *rc, const double *o, int d, uint32_t skip, uint32_t *first,
                     int *from_pos) {
  vf_state *st = rc->st;
  vdir dr = dir_of(d);
  int axis = dr.ax[0];
  *first = VF_NONE;
  *from_pos = 0;
  if (!rc->ntri) return 0;
  if (!rc->g[axis].built && grid_build(rc, axis)) return -1;
  const rgrid *g = &rc->g[axis];
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  size_t c = (size_t)cell_of(g, 1, o[v]) * g->n[0] + cell_of(g, 0, o[u]);
  hit best, cur;
  mpq_init(best.N);
  mpq_init(cur.N);
  for (int k = 0; k < 3; k++) {
    mpq_init(best.n[k]);
    mpq_init(cur.n[k]);
  }
  int have = 0, tie = 0;
  for (uint32_t q = g->off[c]; q < g->off[c + 1]; q++) {
    uint32_t t = g->item[q];
    const uint32_t *tv = rc->tri + 3 * (size_t)t;
    if (tv[0] == skip || tv[1] == skip || tv[2] == skip) continue;
    const double *a = P(tv[0]), *b = P(tv[1]), *cc = P(tv[2]);
    /* box prefilter: the unperturbed ray's line meets the closed box, ahead */
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) {
      lo[k] = fmin(a[k], fmin(b[k], cc[k]));
      hi[k] = fmax(a[k], fmax(b[k], cc[k]));
    }
    if (o[u] < lo[u] || o[u] > hi[u] || o[v] < lo[v] || o[v] > hi[v]) continue;
    if (dr.s > 0 ? hi[axis] < o[axis] : lo[axis] > o[axis]) continue;
    /* the line o + s D crosses the triangle's interior: the three edge
     * orientations det[D, x - o, y - o] agree (none is 0 unless o is on an
     * edge's line, then the triangle's plane holds o: no hit at s > 0) */
    const double *e[4] = {a, b, cc, a};
    int sg = 0, in = 1;
    for (int k = 0; k < 3 && in; k++) {
      int s = normal_dot_dir(st, o, e[k], e[k + 1], &dr);
      if (s == 0 || (sg && s != sg)) in = 0;
      sg = s;
    }
    if (!in) continue;
    int nd = normal_dot_dir(st, a, b, cc, &dr);
    int no = -vf_orient3d(&st->num, a, b, cc, o); /* sign of n . (a - o) */
    if (nd == 0 || no == 0 || nd != no) continue;  /* parallel, through o, or behind */
    cur.t = t;
    hit_fill(&cur, o, a, b, cc);
    if (!have) {
      have = 1;
      tie = 0;
    } else {
      int cmp = hit_cmp(&cur, &best, &dr);
      if (cmp > 0) continue;
      tie = cmp == 0;
      if (tie) continue;
    }
    best.t = cur.t;
    mpq_set(best.N, cur.N);
    for (int k = 0; k < 3; k++) mpq_set(best.n[k], cur.n[k]);
  }
  if (have) {
    *first = best.t;
    const uint32_t *tv = rc->tri + 3 * (size_t)best.t;
    *from_pos = normal_dot_dir(st, P(tv[0]), P(tv[1]), P(tv[2]), &dr) < 0;
  }
  mpq_clear(best.N);
  mpq_clear(cur.N);
  for (int k = 0; k < 3; k++) {
    mpq_clear(best.n[k]);
    mpq_clear(cur.n[k]);
  }
  return tie;
}

/* ------------------------------------------------------------ the check */

/* 1 when v + t D (t > 0 infinitesimal) lies in tet tt. */
static int beyond_in_tet(vf_state *st, uint32_t tt, uint32_t v, const vdir *dr) {
  const uint32_t *T = st->mesh->tet + 4 * (size_t)tt;
  for (int i = 0; i < 4; i++) {
    const double *g0 = P(T[VF_FACE_OUT[i][0]]), *g1 = P(T[VF_FACE_OUT[i][1]]),
                 *g2 = P(T[VF_FACE_OUT[i][2]]);
    int s = vf_orient3d(&st->num, g0, g1, g2, P(v));
    if (s == 0) s = normal_dot_dir(st, g0, g1, g2, dr);
    if (s >= 0) return 0;
  }
  return 1;
}

#define VF_CONFLICT (UINT32_MAX - 1)

/* The six extreme vertices e[d] (the last in the order of direction d, VF_NONE
 * for none yet) updated with the three vertices of triangle v. */
static void ext_update(vf_state *st, uint32_t *e, const uint32_t *v) {
  for (int d = 0; d < 6; d++) {
    vdir dr = dir_of(d);
    for (int q = 0; q < 3; q++)
      if (e[d] == VF_NONE || after(&dr, P(v[q]), P(e[d]))) e[d] = v[q];
  }
}

/* The rays of the sheet classes no patch joins (see vf_domain_check): each
 * found region joined to its class in cl. 0 ok, -1 out of memory. */
static int sheet_rays(vf_state *st, const vf_surf *sf, vf_uf *uf, vf_uf *cl, rayctx *ray,
                      const int *ax, uint32_t INF) {
  const vf_mesh *m = st->mesh;
  const uint32_t nb = sf->nb, *bt = sf->tri;
  int rc = -1;
  uint32_t *vkey = vf_alloc(m->npoints ? m->npoints : 1, sizeof(uint32_t));
  uint32_t *idx = vf_alloc(sf->nnode + 1, sizeof(uint32_t));
  uint8_t *patched = vf_zalloc(sf->nnode + 1, 1);
  vf_u32v cls = {0};
  uint32_t *ext = NULL;
  int *dir = NULL;
  double *qbox = NULL;
  vf_cand cd = {0};
  if (!vkey || !idx || !patched) goto out;
  for (uint32_t v = 0; v < m->npoints; v++) vkey[v] = VF_NONE;
  for (uint32_t i = 0; i < sf->nnode; i++) idx[i] = VF_NONE;
  for (uint32_t t = 0; t < nb; t++) patched[vf_uf_find(uf, t)] = 1;
  for (uint32_t t = 0; t < sf->ntri; t++) {
    uint32_t key = VF_CONFLICT;
    if (t >= nb && sf->pos[t] != VF_NONE && sf->neg[t] != VF_NONE) {
      uint32_t cp = vf_uf_find(uf, sf->pos[t]), cn = vf_uf_find(uf, sf->neg[t]);
      if (cp == cn) key = cp;
      for (int side = 0; side < 2; side++) {
        uint32_t c = side ? cn : cp;
        if (patched[c] || idx[c] != VF_NONE) continue;
        idx[c] = (uint32_t)cls.n;
        if (vf_u32v_push(&cls, c)) goto out;
      }
    }
    for (int q = 0; q < 3; q++) {
      uint32_t v = bt[3 * (size_t)t + q];
      vkey[v] = vkey[v] == VF_NONE || vkey[v] == key ? key : VF_CONFLICT;
    }
  }
  if (!cls.n) {
    rc = 0;
    goto out;
  }
  ext = vf_alloc(6 * cls.n, sizeof(uint32_t));
  dir = vf_alloc(cls.n, sizeof(int));
  qbox = vf_alloc(6 * cls.n, sizeof(double));
  if (!ext || !dir || !qbox) goto out;
  for (size_t i = 0; i < 6 * cls.n; i++) ext[i] = VF_NONE;
  for (uint32_t t = nb; t < sf->ntri; t++)
    for (int side = 0; side < 2; side++) {
      uint32_t node = side ? sf->neg[t] : sf->pos[t];
      if (node == VF_NONE) continue;
      uint32_t k = idx[vf_uf_find(uf, node)];
      if (k == VF_NONE) continue;
      ext_update(st, ext + 6 * (size_t)k, bt + 3 * (size_t)t);
    }
  for (size_t k = 0; k < cls.n; k++) {
    dir[k] = -1;
    for (int i = 0; i < 6 && dir[k] < 0; i++) {
      int d = 2 * ax[i / 2] + i % 2;
      if (vkey[ext[6 * k + (size_t)d]] == cls.v[k]) dir[k] = d;
    }
    uint32_t v = ext[6 * k + (size_t)(dir[k] >= 0 ? dir[k] : 0)];
    for (int q = 0; q < 3; q++) qbox[6 * k + (size_t)q] = qbox[6 * k + 3 + (size_t)q] = P(v)[q];
  }
  if (vf_locate_candidates(m, (uint32_t)cls.n, qbox, st->opt->threads, &cd)) goto out;
  for (size_t k = 0; k < cls.n; k++) {
    if (dir[k] < 0) continue;
    vdir dr = dir_of(dir[k]);
    uint32_t v = ext[6 * k + (size_t)dir[k]], ht, node = INF;
    int covered = 0, from_pos;
    for (uint32_t j = cd.off[k]; j < cd.off[k + 1] && !covered; j++)
      covered = beyond_in_tet(st, cd.tet[j], v, &dr);
    if (covered) continue;
    int tr = ray_first(ray, P(v), dir[k], v, &ht, &from_pos);
    if (tr < 0) goto out;
    if (ht != VF_NONE) node = from_pos ? sf->pos[ht] : sf->neg[ht];
    if (tr > 0 || node == VF_NONE) continue;
    vf_uf_union(cl, cls.v[k], node);
  }
  rc = 0;
out:
  free(vkey);
  free(idx);
  free(patched);
  vf_u32v_free(&cls);
  free(ext);
  free(dir);
  free(qbox);
  vf_cand_free(&cd);
  return rc;
}

/* Makes the root of every class of uf that holds a boundary face its first
 * boundary face (node < nb), the rest unchanged: a patch is named by, and
 * its per-patch arrays are indexed by, a boundary face even when the union
 * by size hung it below a larger class of sheet sides. The classes stay. */
static void root_patches_at_faces(vf_uf *uf, uint32_t nb) {
  for (uint32_t i = 0; i < uf->n; i++) uf->parent[i] = vf_uf_find(uf, i); /* each to its root */
  for (uint32_t i = 0; i < nb; i++) {
    uint32_t r0 = uf->parent[i];
    if (r0 >= nb && uf->parent[r0] == r0) { /* i: the class's first boundary face */
      uf->parent[r0] = i;
      uf->parent[i] = i;
      uf->size[i] = uf->size[r0];
    }
  }
}

int vf_domain_check(vf_state *st, const vf_surf *sf, vf_uf *uf, vf_result *r,
                    vf_domain_counts *dc) {
  const vf_mesh *m = st->mesh;
  const vf_plc *pl = st->plc;
  char b1[128], b2[128], b3[128];
  int rc = -1;
  const uint32_t nb = sf->nb, *bt = sf->tri;
  uint32_t nh = pl->nvholes;
  /* nodes: the surface's (boundary faces first), hole points, the unbounded region */
  uint32_t nnode = sf->nnode + nh + 1, HOLE0 = sf->nnode, INF = sf->nnode + nh;
  vf_uf cl = {0};
  uint32_t *vpatch = NULL, *ext = NULL, *roots = NULL;
  uint8_t *cav = NULL, *flag = NULL;
  int *pd = NULL;
  double *qbox = NULL;
  vf_cand cd = {0};
  rayctx ray;
  memset(&ray, 0, sizeof ray);
  if (vf_uf_init(&cl, nnode)) goto out;
  root_patches_at_faces(uf, nb);
  vpatch = vf_alloc(m->npoints ? m->npoints : 1, sizeof(uint32_t));
  ext = vf_alloc(6 * (size_t)nb + 1, sizeof(uint32_t)); /* per patch root: extreme vertex per order */
  cav = vf_zalloc((size_t)nb + 1, 1);
  flag = vf_zalloc(nnode, 1);
  roots = vf_alloc((size_t)nb + 1, sizeof(uint32_t));
  if (!vpatch || !ext || !cav || !flag || !roots) goto out;
  for (uint32_t v = 0; v < m->npoints; v++) vpatch[v] = VF_NONE;
  /* the classes start as the glued sides; a vertex of a sheet, or of boundary
   * faces of two patches, is no extreme vertex to decide a patch by */
  for (uint32_t i = 0; i < sf->nnode; i++) vf_uf_union(&cl, vf_uf_find(uf, i), i);
  for (uint32_t t = 0; t < sf->ntri; t++) {
    uint32_t p = t < nb ? vf_uf_find(uf, t) : VF_CONFLICT;
    for (int q = 0; q < 3; q++) {
      uint32_t v = bt[3 * (size_t)t + q];
      vpatch[v] = vpatch[v] == VF_NONE || vpatch[v] == p ? p : VF_CONFLICT;
    }
  }
  for (size_t i = 0; i < 6 * (size_t)nb; i++) ext[i] = VF_NONE;
  uint32_t np = 0;
  for (uint32_t i = 0; i < nb; i++) {
    uint32_t p = vf_uf_find(uf, i);
    if (p == i) roots[np++] = i;
    ext_update(st, ext + 6 * (size_t)p, bt + 3 * (size_t)i);
  }
  dc->patches = np;
  /* per patch: the first order whose extreme vertex is on this patch only,
   * the orders of the axis whose rays meet fewest triangles first */
  ray.st = st;
  ray.ntri = sf->ntri;
  ray.tri = bt;
  int ax[3];
  axis_order(&ray, ax);
  pd = vf_alloc((size_t)np + 1, sizeof(int));
  qbox = vf_alloc(6 * (size_t)np + 1, sizeof(double));
  if (!pd || !qbox) goto out;
  for (uint32_t k = 0; k < np; k++) {
    uint32_t p = roots[k];
    pd[k] = -1;
    for (int i = 0; i < 6 && pd[k] < 0; i++) {
      int d = 2 * ax[i / 2] + i % 2; /* the best axis first, both signs */
      if (vpatch[ext[6 * (size_t)p + d]] == p) pd[k] = d;
    }
    uint32_t v = pd[k] >= 0 ? ext[6 * (size_t)p + pd[k]] : bt[3 * (size_t)p];
    for (int q = 0; q < 3; q++) qbox[6 * (size_t)k + q] = qbox[6 * (size_t)k + 3 + q] = P(v)[q];
  }
  if (vf_locate_candidates(m, np, qbox, st->opt->threads, &cd)) goto out;
  for (uint32_t k = 0; k < np; k++) {
    uint32_t p = roots[k];
    const uint32_t *f = bt + 3 * (size_t)p;
    if (pd[k] < 0) {
      dc->unresolved++;
      vf_fail(r, "boundary patch of face %s %s %s: every extreme vertex is shared with another "
                 "patch or a sheet (region outside it undecided)",
              vf_pt(st, f[0], b1, sizeof b1), vf_pt(st, f[1], b2, sizeof b2),
              vf_pt(st, f[2], b3, sizeof b3));
      flag[p] |= 4;
      continue;
    }
    vdir dr = dir_of(pd[k]);
    uint32_t v = ext[6 * (size_t)p + pd[k]];
    int covered = 0;
    for (uint32_t j = cd.off[k]; j < cd.off[k + 1] && !covered; j++)
      covered = beyond_in_tet(st, cd.tet[j], v, &dr);
    if (covered) {
      cav[p] = 1;
      dc->cavities++;
      continue;
    }
    uint32_t ht, node = INF;
    int from_pos;
    int tr = ray_first(&ray, P(v), pd[k], v, &ht, &from_pos);
    if (tr < 0) goto out;
    if (ht != VF_NONE) node = from_pos ? sf->pos[ht] : sf->neg[ht];
    if (tr > 0 || node == VF_NONE) {
      dc->unresolved++;
      flag[p] |= 4;
      vf_fail(r, "the ray from boundary vertex %s beyond its patch meets the surface %s",
              vf_pt(st, v, b1, sizeof b1),
              tr > 0 ? "at two triangles at once" : "from inside (the boundary is not embedded)");
      continue;
    }
    vf_uf_union(&cl, p, node);
  }
  /* sheets glued to no boundary face (an absent facet cell apart from the
   * mesh, e.g. beside segments outside the closed domain): a class of sheet
   * sides that no patch joins is decided by its own ray, as a patch is. From
   * a vertex v extreme in one order among the class's triangles and on no
   * other triangle, every triangle at v having both sides in the class: the
   * point v + t D is then beside a side of the class, and the ray from v
   * meets no triangle at v; when that point is in no tet, the ray's first hit
   * (or none: unbounded) is the class's region. Otherwise the class stays
   * undecided (a failure below). */
  if (sf->ntri > nb && sheet_rays(st, sf, uf, &cl, &ray, ax, INF) < 0) goto out;
  /* hole points: the region each lies in */
  for (uint32_t h = 0; h < nh; h++) {
    uint32_t ht, node = INF;
    int from_pos;
    const double *x = pl->vhole_xyz + 3 * (size_t)h;
    int tr = ray_first(&ray, x, 2 * ax[0], VF_NONE, &ht, &from_pos);
    if (tr < 0) goto out;
    if (ht != VF_NONE) node = from_pos ? sf->pos[ht] : sf->neg[ht];
    if (tr > 0 || node == VF_NONE) continue; /* in a tet (T reports it) or undecided: locates nothing */
    vf_uf_union(&cl, HOLE0 + h, node);
    dc->holes_located++;
  }
  /* the classes: 1 unbounded, 2 a hole point, 8 a cavity */
  for (uint32_t i = 0; i < nnode; i++) {
    uint32_t c = vf_uf_find(&cl, i);
    if (i == INF) flag[c] |= 1;
    if (i >= HOLE0 && i < INF) flag[c] |= 2;
    if (i < nb && cav[i]) flag[c] |= 8;
  }
  /* every patch, and every side of a sheet, in a justified class */
  for (uint32_t i = 0; i < sf->ntri; i++) {
    int side;
    for (side = 0; side < 2; side++) {
      uint32_t node = side ? sf->neg[i] : sf->pos[i];
      if (node == VF_NONE) continue;
      if (i < nb && vf_uf_find(uf, i) != i) break; /* a patch is decided at its root */
      if (i >= nb && (i > nb && sf->pos[i - 1] == sf->pos[i])) break; /* a sheet: at its first triangle */
      uint32_t c = vf_uf_find(&cl, node);
      const uint32_t *f = bt + 3 * (size_t)i;
      const char *what = i < nb ? "boundary patch of face" : side ? "lower side of the absent cell of face"
                                                                  : "upper side of the absent cell of face";
      if (i < nb && (flag[i] & 4)) break; /* reported */
      if (flag[c] & 1) {
        dc->unbounded += i < nb;
        if (i < nb && cav[i]) {
          dc->unresolved++;
          vf_fail(r, "%s %s %s %s encloses a region that is also unbounded", what,
                  vf_pt(st, f[0], b1, sizeof b1), vf_pt(st, f[1], b2, sizeof b2),
                  vf_pt(st, f[2], b3, sizeof b3));
        }
        continue;
      }
      if (!(flag[c] & 8)) {
        dc->unresolved++;
        vf_fail(r, "the region beside the %s %s %s %s is neither unbounded nor enclosed by a patch "
                   "(undecided)",
                what, vf_pt(st, f[0], b1, sizeof b1), vf_pt(st, f[1], b2, sizeof b2),
                vf_pt(st, f[2], b3, sizeof b3));
        continue;
      }
      if (!(flag[c] & 2) && (i >= nb || cav[i])) {
        dc->unjustified++;
        vf_fail(r, "the region %s the %s %s %s %s is not meshed and holds no hole point (the PLC "
                   "encloses it)",
                i < nb ? "enclosed by" : "beside", what, vf_pt(st, f[0], b1, sizeof b1),
                vf_pt(st, f[1], b2, sizeof b2), vf_pt(st, f[2], b3, sizeof b3));
      }
    }
  }
  rc = 0;
out:
  for (int k = 0; k < 3; k++) {
    free(ray.g[k].off);
    free(ray.g[k].item);
  }
  vf_uf_free(&cl);
  vf_cand_free(&cd);
  free(vpatch);
  free(ext);
  free(cav);
  free(flag);
  free(roots);
  free(pd);
  free(qbox);
  return rc;
}
