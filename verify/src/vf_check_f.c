/* vf_check_f.c -- check F: every facet (or group of facets merged across
 * merged-away segments) is tiled exactly by the .face triangles attributed to it.
 *
 * Attribution: a triangle belongs to the groups all its vertices belong to --
 * combinatorially for input vertices (a vertex of facet F is on F) and segment
 * Steiner points (on the facets of their segment); vertices found on no segment
 * and no input (facet Steiner points) do not restrict; triangles left open are
 * resolved through neighbouring .face triangles across edges that are not
 * subsegments, then by the exact position of their centroid in the candidate
 * regions, and in a narrow fold by the .face marker or the nearest plane
 * (fold_pick). In hull mode a group's hull faces are optional: some subset of
 * them, with all its other rows, must tile it (hull_optional, tile_group).
 *
 * Tiling, per group, on the coordinate plane of the largest component of the
 * group's Newell normal: every triangle projects with nonzero area (made
 * counterclockwise); no directed edge twice (no fold, no overlap across an
 * edge); every edge used on one side only is a subsegment of a group segment;
 * and along every subsegment the sides covered are exactly the sides of that
 * segment that are in the facet region (vf_region; for a group of several
 * facets the union of its facets' regions, vf_fg_region: a cell its segments
 * enclose that none of its facets covers, e.g. the footprint of a post inside
 * a ring of merged triangles, is not part of it). Then the boundary chain of
 * the triangles equals the boundary chain of the region, so their winding
 * numbers agree: every point of the region is covered exactly once and no
 * point outside it (all triangles being counterclockwise). Vertices of facet
 * Steiner points must be within the tolerance of the group's slab.
 *
 * The group's segments include the constraints lying inside it (explicit
 * segments on the facet, edges of other facets ending on it: vf_facet_extra.c),
 * so their subsegments must be tiling edges with subfaces on both sides; and
 * every 1-vertex polygon (a point of the facet) in a tiled cell of the region
 * must be a vertex of the tiling. */
#include "vf_verify.h"

#include "vf_domain.h"
#include "vf_facet.h"
#include "vf_geom.h"
#include "vf_region.h"
#include "vf_tri2d.h"
#include "vf_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define P(v) (m->xyz + 3 * (size_t)(v))

static uint32_t intersect(uint32_t *a, uint32_t na, const uint32_t *b, uint32_t nb) {
  uint32_t i = 0, j = 0, w = 0;
  while (i < na && j < nb) {
    if (a[i] < b[j])
      i++;
    else if (b[j] < a[i])
      j++;
    else {
      a[w++] = a[i];
      i++;
      j++;
    }
  }
  return w;
}

/* The groups all three vertices v of a triangle belong to (sorted) into set
 * (VF_MAXG room; tmp scratch of as much): their count, or -1 when no vertex
 * restricts them (all are facet Steiner points). */
static int face_groups(const vf_fctx *c, const uint32_t *v, uint32_t *set, uint32_t *tmp) {
  int nset = -1;
  for (int k = 0; k < 3; k++) {
    int nt = vf_fg_vertex_groups(c, v[k], tmp);
    if (nt < 0) continue;
    if (nset < 0) {
      memcpy(set, tmp, (size_t)nt * sizeof(uint32_t));
      nset = nt;
    } else {
      nset = (int)intersect(set, (uint32_t)nset, tmp, (uint32_t)nt);
    }
  }
  return nset;
}

static int is_subseg(const vf_state *st, uint32_t a, uint32_t b, uint32_t *seg) {
  uint64_t key = a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
  size_t l = vf_sub_lower(st, key);
  if (l < st->nsub && st->sub_key[l] == key) {
    *seg = st->sub_seg[l];
    return 1;
  }
  return 0;
}

typedef struct dedge {
  uint64_t key; /* u << 32 | v, directed */
  uint32_t tri;
  uint32_t pad;
} dedge;

static int dedge_cmp(const void *a, const void *b) {
  const dedge *x = a, *y = b;
  if (x->key != y->key) return x->key < y->key ? -1 : 1;
  return (x->tri > y->tri) - (x->tri < y->tri);
}

/* The first of the n sorted d with key key or above. */
static size_t dedge_lower(const dedge *d, size_t n, uint64_t key) {
  size_t l = 0, h = n;
  while (l < h) {
    size_t mid = (l + h) / 2;
    if (d[mid].key < key)
      l = mid + 1;
    else
      h = mid;
  }
  return l;
}

static int has_dedge(const dedge *d, size_t n, uint64_t key) {
  size_t l = dedge_lower(d, n, key);
  return l < n && d[l].key == key;
}

/* Order of (edge, index) uint64 pairs by edge then index. */
static int cmp16u(const void *a, const void *b) {
  const uint64_t *x = a, *y = b;
  if (x[0] != y[0]) return x[0] < y[0] ? -1 : 1;
  return (x[1] > y[1]) - (x[1] < y[1]);
}

/* First pair of the sorted (edge, index) pairs p[0..n) with edge key. */
static size_t first_pair(const uint64_t *p, size_t n, uint64_t key) {
  size_t l = 0, h = n;
  while (l < h) {
    size_t mid = (l + h) / 2;
    if (p[2 * mid] < key)
      l = mid + 1;
    else
      h = mid;
  }
  return l;
}

static int cmp_u64key(const void *a, const void *b);

/* Directed edge key in the grown set: an edge of a face that must be used
 * (sorted mde) or of a taken optional face (pairs oe). */
static int in_set(const uint64_t *mde, size_t nmde, const uint64_t *oe, size_t noe,
                  const uint8_t *take, uint64_t key) {
  if (nmde && bsearch(&key, mde, nmde, sizeof *mde, cmp_u64key)) return 1;
  for (size_t k = first_pair(oe, noe, key); k < noe && oe[2 * k] == key; k++)
    if (take[oe[2 * k + 1]]) return 1;
  return 0;
}

static int seg_in_list(const vf_u32v *l, uint32_t s) {
  size_t lo = 0, hi = l->n;
  while (lo < hi) {
    size_t mid = (lo + hi) / 2;
    if (l->v[mid] < s)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < l->n && l->v[lo] == s;
}

/* Exact group normal: the facets' Newell normals summed with agreeing signs. */
static void group_normal(const vf_fctx *c, uint32_t g, mpq_t n[3]) {
  mpq_t nf[3], dot, t;
  for (int d = 0; d < 3; d++) {
    mpq_init(nf[d]);
    mpq_set_ui(n[d], 0, 1);
  }
  mpq_inits(dot, t, NULL);
  for (uint32_t j = c->goff[g]; j < c->goff[g + 1]; j++) {
    if (vf_facet_normal(c->st, c->gfac[j], nf)) vf_facet_newell(c->p, c->gfac[j], nf);
    mpq_mul(dot, nf[0], n[0]);
    mpq_mul(t, nf[1], n[1]);
    mpq_add(dot, dot, t);
    mpq_mul(t, nf[2], n[2]);
    mpq_add(dot, dot, t);
    for (int d = 0; d < 3; d++) {
      if (mpq_sgn(dot) >= 0)
        mpq_add(n[d], n[d], nf[d]);
      else
        mpq_sub(n[d], n[d], nf[d]);
    }
  }
  for (int d = 0; d < 3; d++) mpq_clear(nf[d]);
  mpq_clears(dot, t, NULL);
}

/* The best plane of group g (vf_plane_fit: the group normal, the centroid of
 * its distinct vertices, their slab). pl is initialized here; 0 ok, -1 oom. */
static int group_plane(const vf_fctx *c, uint32_t g, vf_plane *pl) {
  const vf_plc *p = c->p;
  mpq_t n[3];
  for (int d = 0; d < 3; d++) mpq_init(n[d]);
  group_normal(c, g, n);
  vf_u32v gv = {0};
  int rc = 0;
  for (uint32_t j = c->goff[g]; j < c->goff[g + 1] && !rc; j++)
    for (uint32_t q = p->fvoff[c->gfac[j]]; q < p->fvoff[c->gfac[j] + 1] && !rc; q++)
      rc = vf_u32v_push(&gv, p->fv[q]);
  if (!rc) {
    vf_sort_u32(gv.v, gv.n);
    size_t w = 0;
    for (size_t q = 0; q < gv.n; q++)
      if (q == 0 || gv.v[q] != gv.v[w - 1]) gv.v[w++] = gv.v[q];
    vf_plane_init(pl);
    vf_plane_fit(pl, p, gv.v, (uint32_t)w, n);
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (size_t q = 0; q < w; q++)
      for (int d = 0; d < 3; d++) {
        double x = p->xyz[3 * (size_t)gv.v[q] + d];
        if (q == 0 || x < lo[d]) lo[d] = x;
        if (q == 0 || x > hi[d]) hi[d] = x;
      }
    pl->tol = vf_carrier_tol(c->st, lo, hi);
  }
  vf_u32v_free(&gv);
  for (int d = 0; d < 3; d++) mpq_clear(n[d]);
  return rc;
}

/* det[u, v, w] of rational 3-vectors */
static int det3_sign(mpq_t u[3], mpq_t v[3], mpq_t w[3]) {
  mpq_t a, b, s;
  mpq_inits(a, b, s, NULL);
  mpq_set_ui(s, 0, 1);
  for (int k = 0; k < 3; k++) {
    int i = (k + 1) % 3, j = (k + 2) % 3;
    mpq_mul(a, v[i], w[j]);
    mpq_mul(b, v[j], w[i]);
    mpq_sub(a, a, b);
    mpq_mul(a, a, u[k]);
    mpq_add(s, s, a);
  }
  int r = mpq_sgn(s);
  mpq_clears(a, b, s, NULL);
  return r;
}

/* A .face row f whose centroid lies in the regions of several candidate
 * groups (hits), none singled out by the tolerance: a narrow fold, two
 * nearly coplanar facets on one side of a shared segment, the row's vertices
 * on both. The choice is only the claim the tiling then checks exactly (any
 * attribution under which every group is tiled exactly certifies the mesh):
 * the one hit group with a facet of the row's .face marker, if exactly one;
 * else the hit group whose best plane (group_plane) is nearest to the row's
 * centroid, exactly (squared distances as rationals), if unique. Returns the
 * group (*bydist: 1 when by distance), VF_NONE when undecided, VF_NONE - 1 on
 * out of memory. */
static uint32_t fold_pick(const vf_fctx *c, uint32_t f, const vf_u32v *hits, int *bydist) {
  const vf_mesh *m = c->m;
  const vf_plc *p = c->p;
  *bydist = 0;
  if (m->face_marker) {
    uint32_t one = VF_NONE, n = 0;
    for (size_t h = 0; h < hits->n; h++) {
      uint32_t g = hits->v[h];
      int has = 0;
      for (uint32_t q = c->goff[g]; q < c->goff[g + 1] && !has; q++)
        has = p->fmarker[c->gfac[q]] == m->face_marker[f];
      if (has) {
        one = g;
        n++;
      }
    }
    if (n == 1) return one;
  }
  const uint32_t *v = m->face + 3 * (size_t)f;
  mpq_t q[3], t, d, best;
  for (int k = 0; k < 3; k++) mpq_init(q[k]);
  mpq_inits(t, d, best, NULL);
  for (int k = 0; k < 3; k++) { /* the centroid */
    mpq_set_ui(q[k], 0, 1);
    for (int j = 0; j < 3; j++) {
      mpq_set_d(t, P(v[j])[k]);
      mpq_add(q[k], q[k], t);
    }
    mpq_set_ui(t, 3, 1);
    mpq_div(q[k], q[k], t);
  }
  uint32_t pick = VF_NONE;
  int tie = 0;
  for (size_t h = 0; h < hits->n; h++) {
    vf_plane pl;
    if (group_plane(c, hits->v[h], &pl)) {
      pick = VF_NONE - 1;
      break;
    }
    if (mpq_sgn(pl.n2) != 0) {
      mpq_set_ui(d, 0, 1); /* (n . (q - c))^2 / |n|^2 */
      for (int k = 0; k < 3; k++) {
        mpq_sub(t, q[k], pl.c[k]);
        mpq_mul(t, t, pl.n[k]);
        mpq_add(d, d, t);
      }
      mpq_mul(d, d, d);
      mpq_div(d, d, pl.n2);
      int cmp = pick == VF_NONE ? -1 : mpq_cmp(d, best);
      if (cmp < 0) {
        pick = hits->v[h];
        mpq_set(best, d);
        tie = 0;
      } else if (cmp == 0) {
        tie = 1;
      }
    }
    vf_plane_clear(&pl);
  }
  for (int k = 0; k < 3; k++) mpq_clear(q[k]);
  mpq_clears(t, d, best, NULL);
  if (pick == VF_NONE - 1) return pick;
  if (tie) return VF_NONE;
  *bydist = 1;
  return pick;
}

/* The side of subsegment x -> y on its left in the projection is absent from
 * the tiling. 1 when no tet around mesh edge xy reaches into the facet there:
 * the direction d in the facet plane perpendicular to xy, towards that side
 * (d = n x (y - x), signed), lies in no closed wedge of a tet around xy. 0 when
 * one does; -1 out of memory. */
static int absent_side_ok(vf_fctx *c, uint32_t g, int ax, int ay, uint32_t x, uint32_t y) {
  vf_state *st = c->st;
  const vf_mesh *m = c->m;
  const vf_topo *tp = &st->topo;
  uint32_t t0 = vf_topo_edge_tet(tp, m, x, y);
  if (t0 == VF_NONE) return 0;
  mpq_t n[3], u[3], d[3], w[3], a, b;
  for (int k = 0; k < 3; k++) {
    mpq_init(n[k]);
    mpq_init(u[k]);
    mpq_init(d[k]);
    mpq_init(w[k]);
  }
  mpq_inits(a, b, NULL);
  group_normal(c, g, n);
  vf_q3_sub(u, P(y), P(x));
  for (int k = 0; k < 3; k++) { /* d = n x u */
    int i = (k + 1) % 3, j = (k + 2) % 3;
    mpq_mul(a, n[i], u[j]);
    mpq_mul(b, n[j], u[i]);
    mpq_sub(d[k], a, b);
  }
  mpq_mul(a, u[ax], d[ay]);
  mpq_mul(b, u[ay], d[ax]);
  mpq_sub(a, a, b);
  int sgn = mpq_sgn(a), ok = sgn != 0, rc = 0;
  if (sgn < 0)
    for (int k = 0; k < 3; k++) mpq_neg(d[k], d[k]);
  /* the tets around edge xy, found across the faces that hold it */
  vf_u32v tets = {0};
  if (vf_u32v_push(&tets, t0)) {
    rc = -1;
    goto done;
  }
  for (size_t qi = 0; qi < tets.n && ok; qi++) {
    uint32_t t = tets.v[qi];
    const uint32_t *T = m->tet + 4 * (size_t)t;
    uint32_t pq[2], k2 = 0;
    int lp[2];
    for (int k = 0; k < 4; k++)
      if (T[k] != x && T[k] != y) {
        lp[k2] = k;
        pq[k2++] = T[k];
      }
    /* wedge from p to q with orient(x, y, p, q) > 0 (the tet is positive) */
    int o = vf_orient3d(&st->num, P(x), P(y), P(pq[0]), P(pq[1]));
    uint32_t pp = o > 0 ? pq[0] : pq[1], qq = o > 0 ? pq[1] : pq[0];
    vf_q3_sub(w, P(pp), P(x));
    int s1 = det3_sign(u, w, d); /* orient(x, y, p, x + d) */
    vf_q3_sub(w, P(qq), P(x));
    int s2 = -det3_sign(u, w, d); /* orient(x, y, x + d, q) = det[u, d, q-x] */
    if (s1 >= 0 && s2 >= 0) ok = 0;
    for (int h = 0; h < 2; h++) {
      uint32_t nb = tp->adj[4 * (size_t)t + (uint32_t)lp[h]];
      if (nb == VF_NONE || nb == VF_MULTI) continue;
      int seen = 0;
      for (size_t z = 0; z < tets.n && !seen; z++) seen = tets.v[z] == nb / 4;
      if (!seen && vf_u32v_push(&tets, nb / 4)) {
        rc = -1;
        goto done;
      }
    }
  }
  rc = ok;
done:
  vf_u32v_free(&tets);
  for (int k = 0; k < 3; k++) {
    mpq_clear(n[k]);
    mpq_clear(u[k]);
    mpq_clear(d[k]);
    mpq_clear(w[k]);
  }
  mpq_clears(a, b, NULL);
  return rc;
}

/* Counts of the tiling pass (added up for the groups as committed). */
typedef struct fcount {
  uint64_t flat, fold, offseg, cover, far, twofacet, novert, badvert, absent, points;
} fcount;

/* What one group's tiling pass reads, and the scratch it shares. */
typedef struct ftile {
  vf_fctx *c;
  vf_state *st;
  uint32_t g, gf0;
  int ax, ay;
  const vf_u32v *gs;        /* the group's constraining segments */
  const vf_region *rg;      /* its region, with the sides of each segment in it */
  const uint8_t *inl, *inr;
  uint32_t *stamp;          /* per mesh point: the pass that last met it */
  uint32_t pass;            /* this pass's stamp; increasing, never VF_NONE */
  uint32_t *vgroup;         /* per facet Steiner point: the group it was committed to */
  dedge *de;
  size_t decap;
  double dev_max;
  double dev_frac;          /* largest excess / tolerance */
  vf_u32v cedge;            /* scratch: (cell, u, v) for each absent subsegment side, the cell on the left of u -> v */
  vf_u32v sheet;            /* the absent cells of the committed tilings: 3 vertices per triangle */
  vf_u32v sheet_id;         /* per sheet triangle: its cell's number */
  uint32_t nsheets;
  uint64_t sheet_fail;      /* absent cells that could not be triangulated */
} ftile;

static int cmp_u96(const void *a, const void *b) {
  const uint32_t *x = a, *y = b;
  for (int k = 0; k < 3; k++)
    if (x[k] != y[k]) return x[k] < y[k] ? -1 : 1;
  return 0;
}

/* Triangulates each absent cell of group w->g (its boundary: the sides in
 * w->cedge) into w->sheet, when it lies in the region: for a group of
 * several facets, only a cell inside one of its facets' own regions is
 * part of the facet (the others are no cell of the PLC). A cell that cannot
 * be triangulated is counted in w->sheet_fail (F fails: its sides are
 * undecided). 0 ok, -1 oom. */
static int add_sheets(ftile *w, const uint32_t *ccov) {
  vf_fctx *c = w->c;
  vf_state *st = w->st;
  const vf_mesh *m = st->mesh;
  uint32_t *ce = w->cedge.v;
  size_t n = w->cedge.n / 3;
  qsort(ce, n, 3 * sizeof(uint32_t), cmp_u96);
  vf_u32v e = {0}, tri = {0};
  int rc = -1;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    e.n = 0;
    while (j < n && ce[3 * j] == ce[3 * i]) {
      if (vf_u32v_push(&e, ce[3 * j + 1]) || vf_u32v_push(&e, ce[3 * j + 2])) goto out;
      j++;
    }
    uint32_t cell = ce[3 * i];
    i = j;
    if (ccov[cell]) continue;
    tri.n = 0;
    int t = vf_tri2d(&st->num, m->xyz, w->ax, w->ay, (uint32_t)(e.n / 2), e.v, &tri);
    if (t < 0) goto out;
    if (t > 0 || !tri.n) {
      w->sheet_fail++;
      continue;
    }
    if (c->goff[w->g + 1] - c->goff[w->g] > 1) {
      int in = 0;
      for (uint32_t q = c->goff[w->g]; q < c->goff[w->g + 1] && !in; q++) {
        in = vf_facet_holds(c, c->gfac[q], w->ax, w->ay, P(tri.v[0]), P(tri.v[1]), P(tri.v[2]));
        if (in < 0) goto out;
      }
      if (!in) continue;
    }
    for (size_t q = 0; q < tri.n; q++)
      if (vf_u32v_push(&w->sheet, tri.v[q]) || (q % 3 == 0 && vf_u32v_push(&w->sheet_id, w->nsheets)))
        goto out;
    w->nsheets++;
  }
  rc = 0;
out:
  vf_u32v_free(&e);
  vf_u32v_free(&tri);
  return rc;
}

/* Checks that the nfl .face rows fl tile group w->g exactly (see the file
 * comment): vertices on the group, orientation, edges, coverage of every
 * subsegment side, facet points. Violations into r, counts into k. With
 * commit the facet Steiner points are recorded (w->vgroup, st->vfacet,
 * w->dev_max); without, nothing outside r, k and the scratch changes (a
 * trial). 0 tiled, 1 not, -1 out of memory. */
static int tile_group(ftile *w, const uint32_t *fl, uint32_t nfl, int commit, vf_result *r,
                      fcount *k) {
  vf_fctx *c = w->c;
  vf_state *st = w->st;
  const vf_mesh *m = st->mesh;
  const vf_plc *p = st->plc;
  const vf_u32v *gs = w->gs;
  const vf_region *rg = w->rg;
  const uint32_t g = w->g, gf0 = w->gf0;
  const int ax = w->ax, ay = w->ay;
  char b1[128], b2[128];
  int fail = 0, rc = -1;
  const uint32_t cur = ++w->pass;
  uint32_t *ccov = NULL, *cunc = NULL;
  /* vertices: input of the group, Steiner of a group segment, or facet Steiner */
  vf_plane pl;
  int have_plane = 0;
  for (uint32_t i = 0; i < nfl; i++) {
    const uint32_t *v = m->face + 3 * (size_t)fl[i];
    for (int q = 0; q < 3; q++) {
      uint32_t x = v[q];
      int first = w->stamp[x] != cur, ok = 0;
      w->stamp[x] = cur;
      if (st->mesh2plc[x] != VF_NONE) {
        uint32_t pq = st->mesh2plc[x];
        for (uint32_t j = c->pfoff[pq]; j < c->pfoff[pq + 1] && !ok; j++) ok = c->gid[c->pfac[j]] == g;
      } else if (st->vseg[x] != VF_NONE) {
        uint32_t sx = st->vseg[x];
        ok = seg_in_list(gs, sx);
        for (uint32_t j = p->sfoff[sx]; j < p->sfoff[sx + 1] && !ok && c->joined[sx]; j++)
          ok = c->gid[p->sf[j]] == g; /* on a mergeable chain inside the group */
      } else {
        ok = 1;
        if (!first) continue;
        if (w->vgroup[x] != VF_NONE && w->vgroup[x] != g) {
          k->twofacet++;
          fail = 1;
          vf_fail(r, "Steiner point %s is a vertex of subfaces of facets %u and %u but on no segment",
                  vf_pt(st, x, b1, sizeof b1), c->gfac[c->goff[w->vgroup[x]]], gf0);
          continue;
        }
        if (!have_plane) {
          if (group_plane(c, g, &pl)) goto out;
          have_plane = 1;
        }
        double ex;
        if (!vf_plane_excess(&pl, P(x), pl.tol, &ex)) {
          k->far++;
          fail = 1;
          vf_fail(r, "facet Steiner point %s is %.3g beyond the slab of facet %u (tolerance %.3g)",
                  vf_pt(st, x, b1, sizeof b1), ex, gf0, pl.tol);
        }
        if (commit) {
          w->vgroup[x] = g;
          st->vfacet[x] = 1;
          if (ex > w->dev_max) w->dev_max = ex;
          if (pl.tol > 0 && ex / pl.tol > w->dev_frac) w->dev_frac = ex / pl.tol;
        }
      }
      if (!ok) {
        k->badvert++;
        fail = 1;
        vf_fail(r, "subface .face row %u of facet %u has vertex %s which is not on that facet",
                fl[i] + m->base, gf0, vf_pt(st, x, b1, sizeof b1));
      }
    }
  }
  /* orientation in the projection; directed edges of the CCW triangles */
  if (3 * (size_t)nfl + 1 > w->decap) {
    dedge *nd = realloc(w->de, (3 * (size_t)nfl + 1) * sizeof(dedge));
    if (!nd) goto out;
    w->de = nd;
    w->decap = 3 * (size_t)nfl + 1;
  }
  dedge *de = w->de;
  size_t nd = 0;
  for (uint32_t i = 0; i < nfl; i++) {
    uint32_t f = fl[i];
    uint32_t v[3] = {m->face[3 * f], m->face[3 * f + 1], m->face[3 * f + 2]};
    int o = vf_orient2d(&st->num, P(v[0]), P(v[1]), P(v[2]), ax, ay);
    if (o == 0) {
      k->flat++;
      fail = 1;
      vf_fail(r, "subface .face row %u of facet %u has zero area in the projection on (%c,%c)",
              f + m->base, gf0, "xyz"[ax], "xyz"[ay]);
      continue;
    }
    if (o < 0) {
      uint32_t t = v[1];
      v[1] = v[2];
      v[2] = t;
    }
    for (int q = 0; q < 3; q++) {
      de[nd].key = (uint64_t)v[q] << 32 | v[(q + 1) % 3];
      de[nd].tri = f;
      de[nd].pad = 0;
      nd++;
    }
  }
  if (nd) qsort(de, nd, sizeof *de, dedge_cmp);
  for (size_t i = 0; i < nd; i++) {
    uint32_t a = (uint32_t)(de[i].key >> 32), b = (uint32_t)de[i].key;
    if (i + 1 < nd && de[i + 1].key == de[i].key) {
      k->fold++;
      fail = 1;
      vf_fail(r, "facet %u: subfaces .face rows %u and %u overlap across edge %s %s (same side)",
              gf0, de[i].tri + m->base, de[i + 1].tri + m->base, vf_pt(st, a, b1, sizeof b1),
              vf_pt(st, b, b2, sizeof b2));
      continue;
    }
    if (has_dedge(de, nd, (uint64_t)b << 32 | a)) continue; /* interior edge */
    uint32_t sgid;
    if (!is_subseg(st, a, b, &sgid) || !seg_in_list(gs, sgid)) {
      k->offseg++;
      fail = 1;
      vf_fail(r, "facet %u: edge %s %s bounds its subfaces (.face row %u) but is no subsegment of "
                 "the facet's segments",
              gf0, vf_pt(st, a, b1, sizeof b1), vf_pt(st, b, b2, sizeof b2), de[i].tri + m->base);
    }
  }
  /* every subsegment: covered sides == region sides, cell by cell. In carved
   * mode a whole cell may be absent when it lies outside the domain (no tet
   * on either side, e.g. a facet inside a volume hole): then no tet around
   * its boundary subsegments may reach into it (absent_side_ok). */
  uint32_t ncell = rg->ncyc + 1;
  w->cedge.n = 0;
  ccov = vf_zalloc(ncell, sizeof(uint32_t));
  cunc = vf_zalloc(ncell, sizeof(uint32_t));
  if (!ccov || !cunc) goto out;
  for (int pass = 0; pass < 2; pass++)
    for (size_t i = 0; i < gs->n; i++) {
      uint32_t s = gs->v[i];
      uint32_t cellL = rg->ccell[rg->hcyc[2 * i]], cellR = rg->ccell[rg->hcyc[2 * i + 1]];
      int used_side = 0;
      for (uint32_t q = st->chain_off[s]; q + 1 < st->chain_off[s + 1]; q++) {
        uint32_t x = st->chain[q], y = st->chain[q + 1];
        int cl = has_dedge(de, nd, (uint64_t)x << 32 | y);
        int cr = has_dedge(de, nd, (uint64_t)y << 32 | x);
        used_side |= cl | cr;
        for (int side = 0; side < 2; side++) {
          int in = side ? w->inr[i] : w->inl[i], cov = side ? cr : cl;
          uint32_t cell = side ? cellR : cellL;
          if (pass == 0) {
            if (!in && cov) {
              k->cover++;
              fail = 1;
              vf_fail(r, "facet %u: subfaces on the %s of segment %u at %s %s, outside the facet "
                         "region",
                      gf0, side ? "right" : "left", s, vf_pt(st, x, b1, sizeof b1),
                      vf_pt(st, y, b2, sizeof b2));
            } else if (in) {
              if (cov)
                ccov[cell]++;
              else
                cunc[cell]++;
            }
            continue;
          }
          /* pass 1: uncovered sides of cells in the region */
          if (!in || cov) continue;
          if (ccov[cell] || st->opt->hull) {
            k->cover++;
            fail = 1;
            vf_fail(r, "facet %u not tiled on the %s of segment %u at subsegment %s %s (%s)", gf0,
                    side ? "right" : "left", s, vf_pt(st, x, b1, sizeof b1),
                    vf_pt(st, y, b2, sizeof b2),
                    ccov[cell] ? "that part of the facet is tiled elsewhere" : "hull mode");
            continue;
          }
          /* a segment outside the closure of the domain (S's state 4) meets
           * no tet, so none reaches into the facet beside it */
          int ok = st->seg_state[s] == 4 ? 1 : absent_side_ok(c, g, ax, ay, side ? y : x, side ? x : y);
          if (ok < 0) goto out;
          if (ok && commit &&
              (vf_u32v_push(&w->cedge, cell) || vf_u32v_push(&w->cedge, side ? y : x) ||
               vf_u32v_push(&w->cedge, side ? x : y)))
            goto out;
          if (!ok) {
            k->cover++;
            fail = 1;
            vf_fail(r, "facet %u has no subfaces on the %s of segment %u at %s %s, but tets of "
                       "the mesh reach that part of the facet",
                    gf0, side ? "right" : "left", s, vf_pt(st, x, b1, sizeof b1),
                    vf_pt(st, y, b2, sizeof b2));
          } else {
            k->absent++;
          }
        }
      }
      /* endpoints of segments along tiled parts must be tiling vertices */
      if (pass == 1 && used_side)
        for (int e = 0; e < 2; e++) {
          uint32_t x = st->plc2mesh[p->seg[2 * s + (uint32_t)e]];
          if (w->stamp[x] != cur) {
            k->novert++;
            fail = 1;
            vf_fail(r, "facet %u: vertex %s is not a vertex of its subfaces", gf0,
                    vf_pt(st, x, b1, sizeof b1));
          }
        }
    }
  /* the absent cells (carved mode): triangulated, each a sheet for the
   * regions outside the mesh (vf_domain.h) */
  if (commit && !fail && w->cedge.n && add_sheets(w, ccov) < 0) goto out;
  /* points of the facets (1-vertex polygons) in a tiled cell of the region
   * must be vertices of the tiling */
  for (uint32_t j = c->goff[g]; j < c->goff[g + 1]; j++) {
    uint32_t f = c->gfac[j];
    for (uint32_t q = p->fpoly[f]; q < p->fpoly[f + 1]; q++) {
      if (p->pvert[q + 1] - p->pvert[q] != 1) continue;
      uint32_t x = st->plc2mesh[p->vert[p->pvert[q]]];
      k->points++;
      if (x == VF_NONE || w->stamp[x] == cur) continue;
      int in;
      uint32_t cell = vf_region_cell(rg, P(x), P(x), P(x), &in);
      if (!in || (!st->opt->hull && !ccov[cell])) continue;
      k->novert++;
      fail = 1;
      vf_fail(r, "facet %u: its point %s lies in the facet but is not a vertex of its subfaces", f,
              vf_pt(st, x, b1, sizeof b1));
    }
  }
  rc = fail;
out:
  if (have_plane) vf_plane_clear(&pl);
  free(ccov);
  free(cunc);
  return rc;
}

static int hull_optional(const vf_state *st, uint32_t f);

/* 1 when group g is one triangle facet whose one subface is that triangle
 * (not flat on (ax, ay), no hull face that may be left out) and whose three
 * segments are subsegments of themselves: then everything tile_group checks
 * holds (its vertices are the facet's, its edges the facet's segments, each
 * covered on the side of the facet's region, the other side outside it), so
 * the region need not be built. */
static int self_tiled(vf_state *st, const vf_fctx *c, uint32_t g, const uint32_t *fl, uint32_t nfl,
                      const vf_u32v *gs, int ax, int ay) {
  const vf_plc *p = st->plc;
  const vf_mesh *m = st->mesh;
  if (st->opt->no_filter || nfl != 1 || c->goff[g + 1] - c->goff[g] != 1 || gs->n != 3 ||
      hull_optional(st, fl[0]))
    return 0; /* --no-filter: the full check, so that it can be compared */
  uint32_t f = c->gfac[c->goff[g]], q = p->fpoly[f];
  if (p->fpoly[f + 1] - q != 1 || p->fhole[f + 1] != p->fhole[f] || p->pvert[q + 1] - p->pvert[q] != 3)
    return 0;
  const uint32_t *v = p->vert + p->pvert[q], *t = m->face + 3 * (size_t)fl[0];
  for (int k = 0; k < 3; k++) {
    uint32_t x = st->plc2mesh[v[k]];
    if (x != t[0] && x != t[1] && x != t[2]) return 0;
  }
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return 0;
  for (size_t i = 0; i < 3; i++) {
    uint32_t s = gs->v[i];
    if (st->chain_off[s + 1] - st->chain_off[s] != 2) return 0;
  }
  for (int k = 0; k < 3; k++) {
    uint32_t sg;
    if (!is_subseg(st, t[k], t[(k + 1) % 3], &sg) || !seg_in_list(gs, sg)) return 0;
  }
  return vf_orient2d(&st->num, P(t[0]), P(t[1]), P(t[2]), ax, ay) != 0;
}

/* The regions outside the mesh again (vf_domain.h), now with the absent
 * cells as sheets between them: each side of each absent cell must face the
 * unbounded region or a cavity holding a hole point, as much as each patch of
 * the boundary. Violations into r (check F). 0 ok, -1 oom. */
static int sheets_domain(vf_state *st, const ftile *w, vf_result *r) {
  const vf_mesh *m = st->mesh;
  const vf_topo *tp = &st->topo;
  uint32_t nb = tp->nbnd, ns = (uint32_t)(w->sheet.n / 3);
  vf_surf sf = {nb + ns, nb, nb + 2 * w->nsheets, NULL, NULL, NULL};
  sf.tri = vf_alloc(3 * (size_t)sf.ntri + 1, sizeof(uint32_t));
  sf.pos = vf_alloc((size_t)sf.ntri + 1, sizeof(uint32_t));
  sf.neg = vf_alloc((size_t)sf.ntri + 1, sizeof(uint32_t));
  vf_uf uf = {0};
  int rc = -1;
  if (!sf.tri || !sf.pos || !sf.neg || vf_uf_init(&uf, sf.nnode)) goto out;
  for (uint32_t i = 0; i < nb; i++) {
    uint32_t tf = tp->bnd[i];
    const uint32_t *T = m->tet + 4 * (size_t)(tf / 4);
    for (int k = 0; k < 3; k++) sf.tri[3 * (size_t)i + k] = T[VF_FACE_OUT[tf % 4][k]];
    sf.pos[i] = i;
    sf.neg[i] = VF_NONE;
  }
  for (uint32_t i = 0; i < ns; i++) {
    memcpy(sf.tri + 3 * (size_t)(nb + i), w->sheet.v + 3 * (size_t)i, 3 * sizeof(uint32_t));
    sf.pos[nb + i] = nb + 2 * w->sheet_id.v[i];
    sf.neg[nb + i] = nb + 2 * w->sheet_id.v[i] + 1;
  }
  uint64_t folds = 0;
  vf_domain_counts dc;
  memset(&dc, 0, sizeof dc);
  if (vf_surf_glue(st, &sf, &uf, &folds, r)) goto out;
  if (!folds && vf_domain_check(st, &sf, &uf, r, &dc)) goto out;
  vf_info(r, "absent_cell_sides_unmeshed_enclosed=%llu undecided=%llu",
          (unsigned long long)dc.unjustified, (unsigned long long)(dc.unresolved + folds));
  rc = 0;
out:
  vf_uf_free(&uf);
  free(sf.tri);
  free(sf.pos);
  free(sf.neg);
  return rc;
}

/* The .face markers (when the file has them) are the mesher's claim of each
 * subface's facet: every row tiling group g must carry the marker of one of
 * g's facets; a facet without a marker (0) also accepts 1, which TetGen
 * writes on every subface when the PLC declares no facet markers. Hull
 * faces of a hull mode mesh are exempt (a hull face that lies on a facet's
 * plane is no subface and may carry the hull's marker). Returns the rows
 * that fail. */
static uint64_t check_markers(const vf_state *st, const vf_fctx *c, uint32_t g,
                              const uint32_t *fl, uint32_t nfl, vf_result *r) {
  const vf_mesh *m = st->mesh;
  const vf_plc *p = st->plc;
  if (!m->face_marker) return 0;
  uint64_t bad = 0;
  for (uint32_t i = 0; i < nfl; i++) {
    uint32_t f = fl[i];
    if (hull_optional(st, f)) continue;
    int ok = 0;
    for (uint32_t q = c->goff[g]; q < c->goff[g + 1] && !ok; q++) {
      int32_t fm = p->fmarker[c->gfac[q]];
      ok = m->face_marker[f] == fm || (fm == 0 && m->face_marker[f] == 1);
    }
    if (ok) continue;
    bad++;
    vf_fail(r, ".face row %u has marker %d; the facet it tiles (%u) has marker %d", f + m->base,
            (int)m->face_marker[f], c->gfac[c->goff[g]], (int)p->fmarker[c->gfac[c->goff[g]]]);
  }
  return bad;
}

/* Claims path: .face row f is attributed to the group of its claimed facet,
 * when every vertex of it is on that group: an input vertex of one of its
 * facets, a Steiner point of one of its segments (or of a segment inside
 * it), or a facet Steiner point claimed on it. A hull face (claim 0) is no
 * subface: allowed on the boundary of a hull mode mesh only. Then the tiling
 * checks the attribution as for any other. 0 ok, -1 oom. */
static int claims_attribute(vf_state *st, vf_fctx *c, uint32_t *attr, vf_result *r,
                            uint64_t *n_hull, uint64_t *n_none) {
  const vf_mesh *m = st->mesh;
  const vf_plc *p = st->plc;
  char b1[128];
  uint32_t *tmp = vf_alloc(VF_MAXG, sizeof(uint32_t));
  if (!tmp) return -1;
  for (uint32_t f = 0; f < m->nfaces; f++) {
    attr[f] = VF_NONE;
    uint32_t F = m->claim_face[f];
    if (F == VF_BADID) {
      uint32_t tf = st->topo.face_tf[f];
      if (st->opt->hull && tf != VF_NONE && st->topo.adj[tf] == VF_NONE) {
        (*n_hull)++;
        continue;
      }
      (*n_none)++;
      /* cdt3 claims no facet for the faces of a convex-hull mesh (made so
       * when the input encloses no volume): say so when it is one */
      int hint = !st->opt->hull && tf != VF_NONE && st->topo.adj[tf] == VF_NONE;
      vf_fail(r, "claims: .face row %u is claimed to lie on no facet%s", f + m->base,
              hint ? " (a boundary face: cdt3 claims that for the faces of a convex-hull mesh, "
                     "which it makes when the input encloses no volume; verify such a mesh with "
                     "--hull)"
                   : "");
      continue;
    }
    if (F >= p->nfacets) {
      (*n_none)++;
      vf_fail(r, "claims: .face row %u is claimed on facet %llu, which the PLC does not have",
              f + m->base, (unsigned long long)F + 1);
      continue;
    }
    uint32_t g = c->gid[F];
    int ok = 1;
    for (int k = 0; k < 3 && ok; k++) {
      uint32_t v = m->face[3 * f + (uint32_t)k];
      int nt = vf_fg_vertex_groups(c, v, tmp);
      if (nt >= 0) {
        ok = 0;
        for (int q = 0; q < nt && !ok; q++) ok = tmp[q] == g;
      } else if (st->mesh2plc[v] == VF_NONE && st->vseg[v] == VF_NONE) {
        uint32_t G = m->claim_car[2 * (size_t)v];
        ok = m->claim_kind[v] == 2 && G < p->nfacets && c->gid[G] == g;
      }
      if (!ok)
        vf_fail(r, "claims: .face row %u is claimed on facet %u, but its vertex %s is not on it",
                f + m->base, F, vf_pt(st, v, b1, sizeof b1));
    }
    if (ok) attr[f] = g;
  }
  free(tmp);
  return 0;
}

/* The three directed edges (u << 32 | v) of .face row f, made
 * counterclockwise in the (ax, ay) projection (a flat row keeps its order). */
static void ccw_edges(vf_state *st, uint32_t f, int ax, int ay, uint64_t e[3]) {
  const vf_mesh *m = st->mesh;
  uint32_t v[3] = {m->face[3 * f], m->face[3 * f + 1], m->face[3 * f + 2]};
  if (vf_orient2d(&st->num, P(v[0]), P(v[1]), P(v[2]), ax, ay) < 0) {
    uint32_t t = v[1];
    v[1] = v[2];
    v[2] = t;
  }
  for (int k = 0; k < 3; k++) e[k] = (uint64_t)v[k] << 32 | v[(k + 1) % 3];
}

static int cmp_u64key(const void *a, const void *b) {
  uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return (x > y) - (x < y);
}

/* In hull mode a hull face (a boundary face of the mesh) whose vertices all
 * lie on group g need not be a subface of g: a nearly flat facet can have
 * mesh triangles on both sides of it with its vertices, e.g. the four faces of
 * one flat tet, two of which tile the facet. The subfaces of g are then the
 * faces listed that are not hull faces (each must be a subface: D exempts the
 * .face rows) plus some subset of these optional hull faces, and g is
 * certified when one such set tiles it exactly (a hull face left out is just a
 * hull face; D never tests those). The subsets tried, in order: all of them;
 * those whose .face marker is one of g's facet markers (the mesher's claim);
 * those that repeat no directed edge of the faces that must be used (in the
 * projection, made counterclockwise: no overlap across an edge with them);
 * none; those facing up, those facing down along the projection axis (a
 * convex hull's faces on one side of it never overlap in the projection);
 * those grown from the faces that must be used across their open edges
 * (hull_grown: a flat hull can need a mix of up and down faces); those facing
 * up, those facing down, with their centroid in the group's region (a
 * non-convex facet of a flat hull leaves hull faces in its pockets).
 * Each is checked exactly; the first that tiles is taken. */
static int hull_optional(const vf_state *st, uint32_t f) {
  if (!st->opt->hull || st->claims) return 0; /* with claims a hull face is claimed or not */
  uint32_t tf = st->topo.face_tf[f];
  return tf != VF_NONE && st->topo.adj[tf] == VF_NONE;
}

/* +1 when the outward normal of hull face row f has a positive component on
 * the projection axis of (ax, ay), -1 negative, 0 vertical (exact). */
static int hull_face_up(vf_state *st, uint32_t f, int ax, int ay) {
  const vf_mesh *m = st->mesh;
  const uint32_t *v = m->face + 3 * (size_t)f;
  uint32_t tf = st->topo.face_tf[f];
  const uint32_t *T = m->tet + 4 * (size_t)(tf / 4);
  uint32_t apex = T[0];
  for (int q = 0; q < 4; q++)
    if (T[q] != v[0] && T[q] != v[1] && T[q] != v[2]) apex = T[q];
  /* (b-a) x (c-a) points to the apex (inward) when orient3d > 0; its
   * component on the axis (ax, ay cyclic after it) has orient2d's sign */
  int in = vf_orient3d(&st->num, P(v[0]), P(v[1]), P(v[2]), P(apex));
  int o2 = vf_orient2d(&st->num, P(v[0]), P(v[1]), P(v[2]), ax, ay);
  return -in * o2;
}

/* Hull mode, the seventh subset: the hull faces grown from the faces that
 * must be used. From every directed edge a->b of the set (counterclockwise
 * in the projection) used once that is no subsegment of the group's
 * segments gs, the one optional face holding b->a is added when it is the
 * only such face and repeats no directed edge of the set; repeated until
 * nothing is added. That is the tiling continued across its open edges, the
 * mix of up- and down-facing hull faces a nearly flat facet of a flat
 * hull can need (the other subsets take them all or by one rule). take[j]
 * for the j-th optional face of fl in order. 0 ok, -1 out of memory. */
static int hull_grown(vf_state *st, const uint32_t *fl, uint32_t nfl, const vf_u32v *gs, int ax,
                      int ay, const uint64_t *mde, size_t nmde, uint32_t nopt, uint8_t *take) {
  memset(take, 0, nopt);
  uint64_t *oe = vf_alloc(6 * (size_t)nopt + 1, sizeof(uint64_t)); /* (edge, j) pairs */
  uint64_t *queue = vf_alloc(nmde + 3 * (size_t)nopt + 1, sizeof(uint64_t));
  uint64_t *ej = vf_alloc(3 * (size_t)nopt + 1, sizeof(uint64_t)); /* edges of face j */
  if (!oe || !queue || !ej) {
    free(oe);
    free(queue);
    free(ej);
    return -1;
  }
  uint32_t j = 0;
  for (uint32_t i = 0; i < nfl; i++) {
    if (!hull_optional(st, fl[i])) continue;
    uint64_t e[3];
    ccw_edges(st, fl[i], ax, ay, e);
    for (int q = 0; q < 3; q++) {
      ej[3 * (size_t)j + (size_t)q] = e[q];
      oe[2 * (3 * (size_t)j + (size_t)q)] = e[q];
      oe[2 * (3 * (size_t)j + (size_t)q) + 1] = j;
    }
    j++;
  }
  size_t noe = 3 * (size_t)nopt, nq = 0;
  qsort(oe, noe, 2 * sizeof(uint64_t), cmp16u);
  for (size_t i = 0; i < nmde; i++) queue[nq++] = mde[i];
  for (size_t qi = 0; qi < nq; qi++) {
    uint64_t e = queue[qi], rev = e << 32 | e >> 32;
    uint32_t a = (uint32_t)(e >> 32), b = (uint32_t)e, sg;
    if (in_set(mde, nmde, oe, noe, take, rev)) continue; /* an inner edge */
    if (is_subseg(st, a, b, &sg) && seg_in_list(gs, sg)) continue;
    size_t lo = first_pair(oe, noe, rev);
    uint32_t cand = VF_NONE, ncand = 0;
    for (size_t k = lo; k < noe && oe[2 * k] == rev; k++)
      if (!take[oe[2 * k + 1]]) cand = (uint32_t)oe[2 * k + 1], ncand++;
    if (ncand != 1) continue;
    const uint64_t *ce = ej + 3 * (size_t)cand;
    int clash = 0;
    for (int q = 0; q < 3 && !clash; q++) clash = in_set(mde, nmde, oe, noe, take, ce[q]);
    if (clash) continue;
    take[cand] = 1;
    for (int q = 0; q < 3; q++) queue[nq++] = ce[q];
  }
  free(oe);
  free(queue);
  free(ej);
  return 0;
}

/* Attribution spread across the edges that are no subsegments: from the
 * faces in queue (attributed) to the unattributed faces across whose
 * candidates allow it (open_only: only those with no restriction at all,
 * cand count 255), which join the queue. 0 ok, -1 out of memory. */
static int spread(vf_state *st, const dedge *fe, size_t nfe, const uint32_t *cand, uint32_t *attr, vf_u32v *queue,
                  int open_only) {
  const vf_mesh *m = st->mesh;
  for (size_t qi = 0; qi < queue->n; qi++) {
    uint32_t f = queue->v[qi], g = attr[f];
    for (int k = 0; k < 3; k++) {
      uint32_t a = m->face[3 * f + k], b = m->face[3 * f + (k + 1) % 3], sgid;
      if (is_subseg(st, a, b, &sgid)) continue;
      uint64_t key = a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
      for (size_t l = dedge_lower(fe, nfe, key); l < nfe && fe[l].key == key; l++) {
        uint32_t o = fe[l].tri;
        if (attr[o] != VF_NONE) continue;
        uint32_t nc = cand[4 * o + 3];
        if (open_only && nc != 255) continue;
        int ok = nc == 255 || nc > 3;
        for (uint32_t q = 0; q < (nc & 0xff) && q < 3 && !ok; q++) ok = cand[4 * o + q] == g;
        if (!ok) continue;
        attr[o] = g;
        if (vf_u32v_push(queue, o)) return -1;
      }
    }
  }
  return 0;
}

/* The check with S's mergeable chains as constraints (merge_present 0) or
 * with their facets joined (1), into r. */
static int check_f_mode(vf_state *st, vf_result *r, int merge_present) {
  const vf_mesh *m = st->mesh;
  const vf_plc *p = st->plc;
  char b1[128], b2[128], b3[128], msg[400];
  vf_fctx c;
  memset(&c, 0, sizeof c);
  int rc = -1;
  uint32_t *attr = NULL, *toff = NULL, *tlist = NULL, *stamp = NULL;
  uint8_t *inl = NULL, *inr = NULL, *gfail = NULL;
  dedge *fe = NULL;
  uint32_t *vgroup = NULL;
  uint8_t *omask = NULL;
  uint64_t *mde = NULL; /* directed edges of a group's faces that must be used */
  size_t nmde = 0, mdecap = 0;
  vf_u32v gs = {0}, queue = {0}, hits = {0}, osub = {0};
  ftile w;
  memset(&w, 0, sizeof w);
  uint32_t nf = p->nfacets;
  uint32_t *gset = vf_alloc(VF_MAXG, sizeof(uint32_t)), *gtmp = vf_alloc(VF_MAXG, sizeof(uint32_t));
  if (!gset || !gtmp || vf_fctx_build(&c, st, merge_present)) {
    free(gset);
    free(gtmp);
    vf_fctx_free(&c);
    return -1;
  }

  /* attribution */
  uint32_t NF = m->nfaces;
  attr = vf_alloc(NF ? NF : 1, sizeof(uint32_t));
  uint32_t *cand = vf_alloc((size_t)(NF ? NF : 1) * 4, sizeof(uint32_t)); /* up to 3 candidates + count */
  if (!attr || !cand) {
    free(cand);
    goto out;
  }
  uint64_t n_hull = 0, n_none = 0, n_ambig = 0, n_open = 0, n_byplane = 0, n_bydist = 0,
           n_bymarker = 0;
  uint64_t n_bylocated = 0;
  if (st->claims) { /* the mesher's claims: checked, not searched for */
    free(cand);
    if (claims_attribute(st, &c, attr, r, &n_hull, &n_none)) goto out;
  } else {
    for (uint32_t f = 0; f < NF; f++) {
      attr[f] = VF_NONE;
      uint32_t *set = gset;
      int nset = face_groups(&c, m->face + 3 * (size_t)f, set, gtmp);
      /* cand[4f+3]: number of candidates (255 = unrestricted), first 3 kept */
      if (nset < 0) {
        cand[4 * f + 3] = 255;
      } else {
        cand[4 * f + 3] = (uint32_t)(nset > 3 ? 3 : nset);
        if (nset > 3) cand[4 * f + 3] = 3 + 0x100; /* more than 3: keep marker */
        for (int k = 0; k < nset && k < 3; k++) cand[4 * f + (uint32_t)k] = set[k];
        if (nset == 1) attr[f] = set[0];
      }
    }
    /* propagation across non-subsegment edges between .face triangles */
    fe = vf_alloc((size_t)(NF ? NF : 1) * 3, sizeof(dedge));
    if (!fe) {
      free(cand);
      goto out;
    }
    for (uint32_t f = 0; f < NF; f++)
      for (int k = 0; k < 3; k++) {
        uint32_t a = m->face[3 * f + k], b = m->face[3 * f + (k + 1) % 3];
        fe[3 * f + (uint32_t)k].key = a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
        fe[3 * f + (uint32_t)k].tri = f;
        fe[3 * f + (uint32_t)k].pad = 0;
      }
    size_t nfe = (size_t)NF * 3;
    if (nfe) qsort(fe, nfe, sizeof *fe, dedge_cmp);
    for (uint32_t f = 0; f < NF; f++)
      if (attr[f] != VF_NONE && vf_u32v_push(&queue, f)) {
        free(cand);
        goto out;
      }
    if (spread(st, fe, nfe, cand, attr, &queue, 0)) {
      free(cand);
      goto out;
    }
    /* still open: several candidates -> centroid location; none -> hull face or failure */
    for (uint32_t f = 0; f < NF; f++) {
      if (attr[f] != VF_NONE) continue;
      uint32_t nc = cand[4 * f + 3];
      const uint32_t *v = m->face + 3 * (size_t)f;
      if (nc == 0) {
        uint32_t tf = st->topo.face_tf[f];
        if (st->opt->hull && tf != VF_NONE && st->topo.adj[tf] == VF_NONE) {
          n_hull++;
          continue;
        }
        n_none++;
        vf_fail(r, ".face row %u (%s, %s, %s) lies on no input facet", f + m->base,
                vf_pt(st, v[0], b1, sizeof b1), vf_pt(st, v[1], b2, sizeof b2),
                vf_pt(st, v[2], b3, sizeof b3));
        continue;
      }
      if (nc == 255) continue; /* after the located ones, below */
      /* candidates again in full, located exactly */
      uint32_t *set = gset;
      int nset = face_groups(&c, v, set, gtmp);
      /* a candidate must show the triangle with nonzero area in its projection
       * and hold its centroid; of several such, those whose plane holds the
       * triangle's free vertices (no input or segment point) within the
       * tolerance beyond their slab */
      uint32_t hit = VF_NONE, nhit = 0;
      hits.n = 0;
      for (int k = 0; k < nset; k++) {
        int ax, ay;
        vf_fg_axes(&c, set[k], &ax, &ay);
        if (vf_orient2d(&st->num, P(v[0]), P(v[1]), P(v[2]), ax, ay) == 0) continue;
        if (vf_fg_segments(&c, set[k], &gs)) {
          free(cand);
          goto out;
        }
        vf_region rg;
        uint8_t *l1 = vf_alloc(gs.n + 1, 1), *r1 = vf_alloc(gs.n + 1, 1);
        if (!l1 || !r1) {
          free(l1);
          free(r1);
          free(cand);
          goto out;
        }
        int brc = vf_fg_region(&c, set[k], &gs, ax, ay, &rg, l1, r1, msg, sizeof msg);
        if (brc < 0) {
          free(l1);
          free(r1);
          vf_region_free(&rg);
          free(cand);
          goto out;
        }
        if (brc == 0 && vf_region_locate(&rg, P(v[0]), P(v[1]), P(v[2]))) {
          hit = set[k];
          nhit++;
          if (vf_u32v_push(&hits, set[k])) {
            free(l1);
            free(r1);
            vf_region_free(&rg);
            free(cand);
            goto out;
          }
        }
        vf_region_free(&rg);
        free(l1);
        free(r1);
      }
      if (nhit > 1) {
        uint32_t nplane = 0, pick = VF_NONE;
        for (size_t h = 0; h < hits.n; h++) {
          vf_plane pl;
          if (group_plane(&c, hits.v[h], &pl)) {
            free(cand);
            goto out;
          }
          int ok = 1, nfree = 0;
          for (int k = 0; k < 3 && ok; k++) {
            if (vf_fg_vertex_groups(&c, v[k], gtmp) >= 0) continue;
            double ex;
            nfree++;
            ok = vf_plane_excess(&pl, P(v[k]), pl.tol, &ex);
          }
          vf_plane_clear(&pl);
          if (ok && nfree) {
            nplane++;
            pick = hits.v[h];
          }
        }
        if (nplane == 1) {
          hit = pick;
          nhit = 1;
          n_byplane++;
        }
      }
      if (nhit > 1) { /* a narrow fold: by the .face marker, else the nearest plane */
        int byd = 0;
        uint32_t pick = fold_pick(&c, f, &hits, &byd);
        if (pick == VF_NONE - 1) {
          free(cand);
          goto out;
        }
        if (pick != VF_NONE) {
          hit = pick;
          nhit = 1;
          if (byd)
            n_bydist++;
          else
            n_bymarker++;
        }
      }
      if (nhit == 1) {
        attr[f] = hit;
      } else {
        n_ambig++;
        vf_fail(r, ".face row %u (%s, %s, %s): its centroid is inside %u of its %d candidate facets",
                f + m->base, vf_pt(st, v[0], b1, sizeof b1), vf_pt(st, v[1], b2, sizeof b2),
                vf_pt(st, v[2], b3, sizeof b3), nhit, nset);
      }
    }
    /* Faces whose vertices are all facet Steiner points, which no face
     * attributed by its vertices reached: across from the faces just located
     * (a facet all of whose subfaces touch its boundary or lie inside, none
     * with a unique facet by its vertices, e.g. stacked slabs whose every
     * boundary subface is shared between the level and a side wall by its
     * vertices). The attribution is a guess either way: the tiling below
     * checks it. */
    queue.n = 0;
    for (uint32_t f = 0; f < NF; f++)
      if (attr[f] != VF_NONE && vf_u32v_push(&queue, f)) {
        free(cand);
        goto out;
      }
    size_t nattr = queue.n;
    if (spread(st, fe, nfe, cand, attr, &queue, 1)) {
      free(cand);
      goto out;
    }
    n_bylocated = queue.n - nattr;
    for (uint32_t f = 0; f < NF; f++) {
      if (attr[f] != VF_NONE || cand[4 * f + 3] != 255) continue;
      const uint32_t *v = m->face + 3 * (size_t)f;
      n_open++;
      vf_fail(r, ".face row %u (%s, %s, %s): its vertices are all Steiner points off segments and "
                 "no neighbouring subface tells its facet",
              f + m->base, vf_pt(st, v[0], b1, sizeof b1), vf_pt(st, v[1], b2, sizeof b2),
              vf_pt(st, v[2], b3, sizeof b3));
    }
    free(cand);
  }

  /* triangles per group */
  toff = vf_zalloc((size_t)c.ngroups + 1, sizeof(uint32_t));
  tlist = vf_alloc(NF ? NF : 1, sizeof(uint32_t));
  stamp = vf_alloc(m->npoints ? m->npoints : 1, sizeof(uint32_t));
  gfail = vf_zalloc(c.ngroups ? c.ngroups : 1, 1);
  st->vfacet = vf_zalloc(m->npoints ? m->npoints : 1, 1);
  vgroup = vf_alloc(m->npoints ? m->npoints : 1, sizeof(uint32_t));
  if (!toff || !tlist || !stamp || !gfail || !st->vfacet || !vgroup) goto out;
  for (uint32_t v = 0; v < m->npoints; v++) stamp[v] = vgroup[v] = VF_NONE;
  for (uint32_t f = 0; f < NF; f++)
    if (attr[f] != VF_NONE) toff[attr[f] + 1]++;
  for (uint32_t g = 0; g < c.ngroups; g++) toff[g + 1] += toff[g];
  {
    uint32_t *fill = vf_alloc((size_t)c.ngroups + 1, sizeof(uint32_t));
    if (!fill) goto out;
    memcpy(fill, toff, ((size_t)c.ngroups + 1) * sizeof(uint32_t));
    for (uint32_t f = 0; f < NF; f++)
      if (attr[f] != VF_NONE) tlist[fill[attr[f]]++] = f;
    free(fill);
  }

  uint64_t n_region = 0, n_subset = 0, n_uncov = 0, n_badmark = 0, n_line = 0, n_second_plane = 0;
  fcount k;
  memset(&k, 0, sizeof k);
  w.c = &c;
  w.st = st;
  w.stamp = stamp;
  w.vgroup = vgroup;
  w.gs = &gs;
  for (uint32_t g = 0; g < c.ngroups; g++) {
    uint32_t t0 = toff[g], t1 = toff[g + 1], nt = t1 - t0;
    uint32_t gf0 = c.gfac[c.goff[g]];
    if (c.goff[g + 1] - c.goff[g] == 1 && vf_plc_line_facet(p, gf0)) {
      /* no area: its segments are S's (and in-facet constraints of the
       * facets they lie in); nothing to tile */
      n_line++;
      if (nt) {
        gfail[g] = 1;
        vf_fail(r, ".face row %u is attributed to facet %u, which has no area",
                tlist[t0] + m->base, gf0);
      }
      continue;
    }
    int ax, ay;
    vf_fg_axes(&c, g, &ax, &ay);
    /* a subface thinner than rounding (e.g. a segment's Steiner point within
     * an ulp of a needle facet's vertex) may project flat on that plane and
     * not on the next one: then the group is tiled on that one */
    for (uint32_t i = t0; i < t1; i++) {
      const uint32_t *v = m->face + 3 * (size_t)tlist[i];
      if (vf_orient2d(&st->num, P(v[0]), P(v[1]), P(v[2]), ax, ay) != 0) continue;
      int bx, by, flat = 0;
      if (vf_fg_axes_alt(&c, g, &bx, &by) >= 0) {
        for (uint32_t j = t0; j < t1 && !flat; j++) {
          const uint32_t *u = m->face + 3 * (size_t)tlist[j];
          flat = vf_orient2d(&st->num, P(u[0]), P(u[1]), P(u[2]), bx, by) == 0;
        }
        if (!flat) {
          ax = bx;
          ay = by;
          n_second_plane++;
        }
      }
      break;
    }
    if (vf_fg_segments(&c, g, &gs)) goto out;
    if (self_tiled(st, &c, g, tlist + t0, nt, &gs, ax, ay)) {
      n_badmark += check_markers(st, &c, g, tlist + t0, nt, r);
      continue;
    }
    /* the region */
    free(inl);
    free(inr);
    inl = vf_alloc(gs.n + 1, 1);
    inr = vf_alloc(gs.n + 1, 1);
    if (!inl || !inr) goto out;
    vf_region rg;
    uint64_t unc0 = c.nuncovered;
    int brc = vf_fg_region(&c, g, &gs, ax, ay, &rg, inl, inr, msg, sizeof msg);
    n_uncov += c.nuncovered - unc0;
    if (brc != 0) vf_region_free(&rg);
    if (brc < 0) goto out;
    if (brc > 0) {
      n_region++;
      gfail[g] = 1;
      vf_fail(r, "facet %u: its region is ill-defined: %s", gf0, msg);
      continue;
    }
    w.g = g;
    w.gf0 = gf0;
    w.ax = ax;
    w.ay = ay;
    w.rg = &rg;
    w.inl = inl;
    w.inr = inr;
    uint32_t nopt = 0;
    for (uint32_t i = t0; i < t1; i++) nopt += (uint32_t)hull_optional(st, tlist[i]);
    int trc;
    if (!nopt) {
      trc = tile_group(&w, tlist + t0, nt, 1, r, &k);
      n_badmark += check_markers(st, &c, g, tlist + t0, nt, r);
    } else {
      /* hull faces that may or may not be subfaces of g (hull_optional):
       * try the subsets in order, take the first that tiles g */
      free(omask);
      omask = vf_alloc(9 * (size_t)nopt + 1, 1);
      if (!omask) {
        vf_region_free(&rg);
        goto out;
      }
      int ntry = 0, chosen = -1;
      /* the CCW directed edges of the faces that must be used (try 2) */
      nmde = 0;
      for (uint32_t i = t0; i < t1; i++) {
        uint32_t f = tlist[i];
        if (hull_optional(st, f)) continue;
        if (3 * (size_t)(nmde / 3 + 1) > mdecap) {
          size_t nc = 2 * mdecap + 3 * (size_t)nt + 3;
          uint64_t *nm = realloc(mde, nc * sizeof *nm);
          if (!nm) {
            vf_region_free(&rg);
            goto out;
          }
          mde = nm;
          mdecap = nc;
        }
        ccw_edges(st, f, ax, ay, mde + nmde);
        nmde += 3;
      }
      if (nmde) qsort(mde, nmde, sizeof *mde, cmp_u64key);
      for (int t = 0; t < 9; t++) {
        uint8_t *mk = omask + (size_t)ntry * nopt;
        uint32_t j = 0;
        int usable = 1;
        if (t == 6 && hull_grown(st, tlist + t0, nt, &gs, ax, ay, mde, nmde, nopt, mk)) {
          vf_region_free(&rg);
          goto out;
        }
        for (uint32_t i = t0; i < t1 && t != 6; i++) {
          uint32_t f = tlist[i];
          if (!hull_optional(st, f)) continue;
          int take = 1;
          if (t == 1) {
            take = 0;
            if (!m->face_marker) usable = 0;
            for (uint32_t q = c.goff[g]; q < c.goff[g + 1] && m->face_marker && !take; q++)
              take = m->face_marker[f] == p->fmarker[c.gfac[q]];
          } else if (t == 2) {
            uint64_t e[3];
            ccw_edges(st, f, ax, ay, e);
            for (int q = 0; q < 3 && take; q++)
              take = !nmde || !bsearch(&e[q], mde, nmde, sizeof *mde, cmp_u64key);
          } else if (t == 3) {
            take = 0;
          } else if (t == 4 || t == 5) {
            take = hull_face_up(st, f, ax, ay) == (t == 4 ? 1 : -1);
          } else if (t >= 7) { /* facing up (down) with the centroid in the region */
            const uint32_t *v = m->face + 3 * (size_t)f;
            take = hull_face_up(st, f, ax, ay) == (t == 7 ? 1 : -1) &&
                   vf_region_locate(&rg, P(v[0]), P(v[1]), P(v[2]));
          }
          mk[j++] = (uint8_t)take;
        }
        for (int u = 0; u < ntry && usable; u++) usable = memcmp(mk, omask + (size_t)u * nopt, nopt) != 0;
        if (!usable) continue;
        ntry++;
        osub.n = 0;
        j = 0;
        for (uint32_t i = t0; i < t1; i++) {
          uint32_t f = tlist[i];
          if ((hull_optional(st, f) && !mk[j++]) ) continue;
          if (vf_u32v_push(&osub, f)) {
            vf_region_free(&rg);
            goto out;
          }
        }
        vf_result tr;
        memset(&tr, 0, sizeof tr);
        fcount tk;
        memset(&tk, 0, sizeof tk);
        int orc = tile_group(&w, osub.v, (uint32_t)osub.n, 0, &tr, &tk);
        if (orc < 0) {
          vf_region_free(&rg);
          goto out;
        }
        if (orc == 0) {
          chosen = ntry - 1;
          break;
        }
      }
      /* commit the subset that tiled (or, when none did, all of them, whose
       * failure is reported) */
      osub.n = 0;
      uint32_t j = 0, left = 0;
      const uint8_t *mk = omask + (size_t)(chosen < 0 ? 0 : chosen) * nopt;
      for (uint32_t i = t0; i < t1; i++) {
        uint32_t f = tlist[i];
        if (hull_optional(st, f) && !mk[j++]) {
          left++;
          continue;
        }
        if (vf_u32v_push(&osub, f)) {
          vf_region_free(&rg);
          goto out;
        }
      }
      if (chosen > 0) n_subset++;
      n_hull += left;
      trc = tile_group(&w, osub.v, (uint32_t)osub.n, 1, r, &k);
      n_badmark += check_markers(st, &c, g, osub.v, (uint32_t)osub.n, r);
    }
    vf_region_free(&rg);
    if (trc < 0) goto out;
    if (trc) gfail[g] = 1;
  }
  if (w.sheet_fail) {
    vf_fail(r, "%llu cells of facets absent from the mesh could not be triangulated (the regions "
               "beside them are undecided)",
            (unsigned long long)w.sheet_fail);
  } else if (w.nsheets && r->status == VF_PASS && !st->opt->hull && sheets_domain(st, &w, r) < 0) {
    goto out;
  }
  double dev_max = w.dev_max;
  st->facet_dev_abs = dev_max;
  uint64_t gbad = 0;
  for (uint32_t g = 0; g < c.ngroups; g++) gbad += gfail[g];
  vf_info(r, "facets=%u groups=%u merged_groups=%u subfaces=%u hull_faces=%llu failed_facets=%llu",
          nf, c.ngroups, st->nmerged_groups, NF, (unsigned long long)n_hull,
          (unsigned long long)gbad);
  vf_info(r, "unattributed=%llu ambiguous=%llu flat=%llu overlaps=%llu off_segment=%llu "
             "coverage=%llu bad_region=%llu",
          (unsigned long long)(n_none + n_open), (unsigned long long)n_ambig,
          (unsigned long long)k.flat, (unsigned long long)k.fold, (unsigned long long)k.offseg,
          (unsigned long long)k.cover, (unsigned long long)n_region);
  if (k.absent) vf_info(r, "outside_domain_subsegment_sides=%llu", (unsigned long long)k.absent);
  if (n_badmark) vf_info(r, "wrong_markers=%llu", (unsigned long long)n_badmark);
  if (n_line) vf_info(r, "line_facets=%llu", (unsigned long long)n_line);
  if (w.nsheets) vf_info(r, "absent_cells=%u", w.nsheets);
  if (n_bylocated) vf_info(r, "attributed_across_located_faces=%llu", (unsigned long long)n_bylocated);
  if (n_uncov)
    vf_info(r, "enclosed_cells_outside_member_facets=%llu", (unsigned long long)n_uncov);
  if (n_byplane) vf_info(r, "attributed_by_plane=%llu", (unsigned long long)n_byplane);
  if (n_bymarker || n_bydist)
    vf_info(r, "attributed_by_marker=%llu attributed_by_nearest_plane=%llu",
            (unsigned long long)n_bymarker, (unsigned long long)n_bydist);
  if (n_subset)
    vf_info(r, "groups_tiled_by_part_of_their_hull_faces=%llu", (unsigned long long)n_subset);
  if (n_second_plane)
    vf_info(r, "groups_tiled_on_their_second_plane=%llu", (unsigned long long)n_second_plane);
  if (c.nkept_unsafe) vf_info(r, "mergeable_chains_kept_unsafe=%u", c.nkept_unsafe);
  if (c.nextra_tested || k.points)
    vf_info(r, "in_facet_segments=%llu in_facet_candidates=%llu facet_points=%llu",
            (unsigned long long)c.nextra, (unsigned long long)c.nextra_tested,
            (unsigned long long)k.points);
  vf_info(r, "steiner_dev_abs=%.3g steiner_dev_of_tol=%.3g beyond_tol=%llu", dev_max, w.dev_frac,
          (unsigned long long)k.far);
  if (k.twofacet || k.novert || k.badvert)
    vf_info(r, "two_facet_steiner=%llu missing_vertices=%llu foreign_vertices=%llu",
            (unsigned long long)k.twofacet, (unsigned long long)k.novert,
            (unsigned long long)k.badvert);
  rc = 0;
out:
  vf_fctx_free(&c);
  free(attr);
  free(toff);
  free(tlist);
  free(stamp);
  free(inl);
  free(inr);
  free(gfail);
  free(w.de);
  vf_u32v_free(&w.cedge);
  vf_u32v_free(&w.sheet);
  vf_u32v_free(&w.sheet_id);
  free(fe);
  free(vgroup);
  free(omask);
  free(mde);
  vf_u32v_free(&osub);
  vf_u32v_free(&gs);
  vf_u32v_free(&queue);
  vf_u32v_free(&hits);
  free(gset);
  free(gtmp);
  return rc;
}

/* S's mergeable chains (state 3) are constraints first; only when the facets
 * fail that way are they checked again joined across the chains the tiling
 * ignores (an edge in fewer than two .face rows), then across all of them --
 * the mesher may have merged the facets and kept the edges by chance -- and
 * the first result that passes is taken. Each certifies a CDT of the PLC
 * merged within --merge-tol; a failure reports the first way. */
static void reset_f(vf_state *st, vf_result *r) {
  free(st->fgroup);
  free(st->vfacet);
  st->fgroup = NULL;
  st->vfacet = NULL;
  st->nmerged_groups = 0;
  st->facet_dev_abs = 0;
  memset(r, 0, sizeof *r);
  r->status = VF_PASS;
}

int vf_check_f(vf_state *st) {
  vf_result *r = &st->res[VF_CF];
  /* with claims, S marked exactly the segments inside claimed merged facets */
  if (st->claims) return check_f_mode(st, r, 2);
  if (check_f_mode(st, r, 0)) return -1;
  if (r->status == VF_PASS || !st->nmerged_present) return 0;
  for (int mode = 1; mode <= 2; mode++) {
    reset_f(st, r);
    if (check_f_mode(st, r, mode)) return -1;
    if (r->status == VF_PASS) {
      vf_info(r, "joined_across_mergeable_chains=%s", mode == 1 ? "ignored" : "all");
      st->joined_mode = mode;
      return 0;
    }
  }
  reset_f(st, r);
  return check_f_mode(st, r, 0);
}
