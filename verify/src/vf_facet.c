/* vf_facet.c -- facet groups for check F (see vf_facet.h). Facets are joined
 * across merged-away segments, and with merge_present also across segments
 * that are chains but lie between two facets that may be merged (S's state
 * 3); such segments lie inside their group and never constrain it. */
#include "vf_facet.h"

#include "vf_maudit.h"

#include "vf_geom.h"
#include "vf_tri2d.h"

#include <gmp.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Groups vertex v belongs to (sorted, distinct) into out; -1 = any (facet
 * Steiner point or interior), else the count. */
int vf_fg_vertex_groups(const vf_fctx *c, uint32_t v, uint32_t *out) {
  const vf_state *st = c->st;
  uint32_t n = 0;
  if (st->mesh2plc[v] != VF_NONE) {
    uint32_t q = st->mesh2plc[v];
    if (c->pfoff[q + 1] - c->pfoff[q] > VF_MAXG) return -1;
    for (uint32_t k = c->pfoff[q]; k < c->pfoff[q + 1]; k++) out[n++] = c->gid[c->pfac[k]];
  } else if (st->vseg[v] != VF_NONE) {
    uint32_t s = st->vseg[v];
    if (c->p->sfoff[s + 1] - c->p->sfoff[s] + c->xoff[s + 1] - c->xoff[s] > VF_MAXG) return -1;
    for (uint32_t k = c->p->sfoff[s]; k < c->p->sfoff[s + 1]; k++)
      out[n++] = c->gid[c->p->sf[k]];
    for (uint32_t k = c->xoff[s]; k < c->xoff[s + 1]; k++) out[n++] = c->xg[k];
  } else {
    return -1;
  }
  vf_sort_u32(out, n);
  uint32_t w = 0;
  for (uint32_t i = 0; i < n; i++)
    if (i == 0 || out[i] != out[w - 1]) out[w++] = out[i];
  return (int)w;
}

/* The 3 vertices (PLC ids) of facet f when it is a triangle (one polygon of
 * three vertices, no holes), else NULL. */
static const uint32_t *tri_verts(const vf_plc *p, uint32_t f) {
  if (p->fpoly[f + 1] - p->fpoly[f] != 1 || p->fhole[f + 1] != p->fhole[f]) return NULL;
  uint32_t q = p->fpoly[f];
  return p->pvert[q + 1] - p->pvert[q] == 3 ? p->vert + p->pvert[q] : NULL;
}

/* The sum of group g's facets' exact Newell normals (vf_facet_newell, as P
 * projects a facet), each turned to agree with the sum so far, times a
 * positive power of two (vf_group_newell_z), into n. */
static void group_normal(const vf_fctx *c, uint32_t g, mpz_t n[3]) {
  vf_group_newell_z(c->p, c->gfac + c->goff[g], c->goff[g + 1] - c->goff[g], n);
}

/* The axis of n's largest |component| (the first on ties). */
static int major_axis_z(mpz_t n[3]) {
  int k = 0;
  for (int d = 1; d < 3; d++)
    if (mpz_cmpabs(n[d], n[k]) > 0) k = d;
  return k;
}

/* major_axis_z of group_normal decided in doubles when every member is a
 * triangle: each member's normal n_f = (b - a) x (c - a) is computed with
 * per-component error bounds e (vf_tri_cross_d), the running sum S with bounds E (each
 * addition's rounding added); a member's turn needs the sign of n_f . S
 * certain: |computed dot| above sum_k (|n'_k| E_k + e_k |S'_k| + e_k E_k) plus
 * the dot's own rounding (3 eps sum_k |n'_k S'_k|, inflated); the axis needs
 * |S'_k| - E_k above |S'_d| + E_d for the others. -1 when something is not
 * certain (then the exact sum decides). Only for coordinates in the filter's
 * range (no underflow or overflow). */
static int group_axis_d(const vf_fctx *c, uint32_t g) {
  const vf_plc *p = c->p;
  double S[3] = {0, 0, 0}, E[3] = {0, 0, 0};
  const double eps = 0x1p-53;
  for (uint32_t k = c->goff[g]; k < c->goff[g + 1]; k++) {
    const uint32_t *t = tri_verts(p, c->gfac[k]);
    if (!t) return -1;
    const double *o = p->xyz + 3 * (size_t)t[0], *a = p->xyz + 3 * (size_t)t[1],
                 *b = p->xyz + 3 * (size_t)t[2];
    double n[3], e[3], dot = 0, bound = 0, mag = 0;
    vf_tri_cross_d(o, a, b, n, e);
    for (int d = 0; d < 3; d++) {
      dot += n[d] * S[d];
      mag += fabs(n[d] * S[d]);
      bound += fabs(n[d]) * E[d] + e[d] * fabs(S[d]) + e[d] * E[d];
    }
    bound = (bound + 4 * eps * mag) * (1 + 8 * eps);
    int sg;
    if (S[0] == 0 && S[1] == 0 && S[2] == 0 && E[0] == 0 && E[1] == 0 && E[2] == 0)
      sg = 1; /* the sum is exactly 0: the exact dot is 0, so add */
    else if (dot > bound)
      sg = 1;
    else if (-dot > bound)
      sg = -1;
    else
      return -1;
    for (int d = 0; d < 3; d++) {
      S[d] += sg * n[d];
      E[d] = (E[d] + e[d] + eps * fabs(S[d])) * (1 + 4 * eps);
    }
  }
  int k = 0;
  for (int d = 1; d < 3; d++)
    if (fabs(S[d]) > fabs(S[k])) k = d;
  for (int d = 0; d < 3; d++)
    if (d != k && !(fabs(S[k]) - E[k] > (fabs(S[d]) + E[d]) * (1 + 4 * eps))) return -1;
  return k;
}

/* Projection plane of group g: the one orthogonal to the largest component
 * of group_normal. Exact: a
 * sliver's rounded normal may be zero or largest along a component that is
 * exactly zero, on whose plane it projects to a line. Only the choice of
 * plane depends on it; every test in it is exact. */
void vf_fg_axes(const vf_fctx *c, uint32_t g, int *ax, int *ay) {
  if (c->gaxis && c->gaxis[g]) { /* computed before */
    *ax = c->gaxis[g] % 3;
    *ay = (c->gaxis[g] + 1) % 3;
    return;
  }
  if (c->goff[g + 1] - c->goff[g] == 1 && c->st->num.filter_ok) {
    /* a triangle facet alone: its Newell normal is (b - a) x (c - a) */
    const uint32_t *t = tri_verts(c->p, c->gfac[c->goff[g]]);
    int k = t ? vf_tri_major_axis(c->p->xyz + 3 * (size_t)t[0], c->p->xyz + 3 * (size_t)t[1],
                                  c->p->xyz + 3 * (size_t)t[2])
              : -1;
    if (k >= 0) {
      *ax = (k + 1) % 3;
      *ay = (k + 2) % 3;
      if (c->gaxis) c->gaxis[g] = (uint8_t)(k + 1);
      return;
    }
  }
  int k = c->st->num.filter_ok ? group_axis_d(c, g) : -1;
  if (k >= 0) {
    *ax = (k + 1) % 3;
    *ay = (k + 2) % 3;
    if (c->gaxis) c->gaxis[g] = (uint8_t)(k + 1);
    return;
  }
  mpz_t n[3];
  mpz_inits(n[0], n[1], n[2], NULL);
  group_normal(c, g, n);
  k = major_axis_z(n);
  *ax = (k + 1) % 3;
  *ay = (k + 2) % 3;
  if (c->gaxis) c->gaxis[g] = (uint8_t)(k + 1);
  mpz_clears(n[0], n[1], n[2], NULL);
}

int vf_fg_axes_alt(const vf_fctx *c, uint32_t g, int *ax, int *ay) {
  mpz_t n[3], a;
  mpz_inits(n[0], n[1], n[2], a, NULL);
  group_normal(c, g, n);
  int k = major_axis_z(n), d = -1;
  for (int e = 0; e < 3; e++) {
    if (e == k) continue;
    if (d < 0 || mpz_cmpabs(n[e], n[d]) > 0) d = e;
  }
  mpz_mul_2exp(a, n[d], 1);
  int ok = mpz_sgn(n[d]) != 0 && mpz_cmpabs(a, n[k]) >= 0;
  if (ok) {
    *ax = (d + 1) % 3;
    *ay = (d + 2) % 3;
  }
  mpz_clears(n[0], n[1], n[2], a, NULL);
  return ok ? d : -1;
}

int vf_fg_segments(const vf_fctx *c, uint32_t g, vf_u32v *out) {
  out->n = 0;
  for (uint32_t k = c->goff[g]; k < c->goff[g + 1]; k++) {
    uint32_t f = c->gfac[k];
    for (uint32_t i = c->fsoff[f]; i < c->fsoff[f + 1]; i++) {
      uint32_t s = c->fseg[i];
      if (c->joined[s]) continue;
      if (vf_u32v_push(out, s)) return -1;
    }
  }
  if (c->gxoff) /* the in-facet constraints, once found */
    for (uint32_t i = c->gxoff[g]; i < c->gxoff[g + 1]; i++)
      if (vf_u32v_push(out, c->gxs[i])) return -1;
  if (out->n > 1) vf_sort_u32(out->v, out->n); /* v may be NULL when empty */
  size_t w = 0;
  for (size_t i = 0; i < out->n; i++)
    if (i == 0 || out->v[i] != out->v[w - 1]) out->v[w++] = out->v[i];
  out->n = w;
  return 0;
}

/* The one polygon (its vertices, *n of them) of facet f when f is a simple
 * polygon facet: one polygon of >= 3 vertices, no holes, no other
 * polygon; else NULL. */
static const uint32_t *poly_verts(const vf_plc *p, uint32_t f, uint32_t *n) {
  if (p->fpoly[f + 1] - p->fpoly[f] != 1 || p->fhole[f + 1] != p->fhole[f]) return NULL;
  uint32_t q = p->fpoly[f];
  *n = p->pvert[q + 1] - p->pvert[q];
  return *n >= 3 ? p->vert + p->pvert[q] : NULL;
}

/* Sign of the signed area of polygon v[0..n) (PLC ids) in projection (ax, ay),
 * exactly. */
static int poly_sign(const vf_fctx *c, const uint32_t *v, uint32_t n, int ax, int ay) {
  const vf_state *st = c->st;
  if (st->num.filter_ok) {
    /* in doubles first: each of the 2n exact products is rounded at most
     * n + 2 times on its way into the sum, so the sum errs by at most
     * gamma_(n+2) (sum of |products|) (Higham, 2002, 3.1) < (n + 3) 2^-52
     * times the computed sum of |products| (no underflow in the filter's
     * range) */
    double sum = 0, S = 0;
    for (uint32_t i = 0; i < n; i++) {
      const double *x = st->mesh->xyz + 3 * (size_t)st->plc2mesh[v[i]];
      const double *y = st->mesh->xyz + 3 * (size_t)st->plc2mesh[v[(i + 1) % n]];
      double p1 = x[ax] * y[ay], p2 = y[ax] * x[ay];
      sum += p1 - p2;
      S += fabs(p1) + fabs(p2);
    }
    if (S == 0) return 0; /* every product is 0 */
    double E = ((double)n + 3) * 0x1p-52 * S;
    if (sum > E) return 1;
    if (sum < -E) return -1;
  }
  mpq_t s, t, u;
  mpq_inits(s, t, u, NULL);
  for (uint32_t i = 0; i < n; i++) {
    const double *x = st->mesh->xyz + 3 * (size_t)st->plc2mesh[v[i]];
    const double *y = st->mesh->xyz + 3 * (size_t)st->plc2mesh[v[(i + 1) % n]];
    mpq_set_d(t, x[ax]);
    mpq_set_d(u, y[ay]);
    mpq_mul(t, t, u);
    mpq_add(s, s, t);
    mpq_set_d(t, y[ax]);
    mpq_set_d(u, x[ay]);
    mpq_mul(t, t, u);
    mpq_sub(s, s, t);
  }
  int r = mpq_sgn(s);
  mpq_clears(s, t, u, NULL);
  return r;
}

/* The side of segment a -> b (PLC ids) that simple polygon member f lies on
 * next to it, in projection: +1 left, -1 right, 0 unknown (f is no simple
 * polygon facet, ab is not one of its edges, or it has no area). */
static int member_side(const vf_fctx *c, uint32_t f, uint32_t a, uint32_t b, int ax, int ay) {
  uint32_t n;
  const uint32_t *v = poly_verts(c->p, f, &n);
  if (!v) return 0;
  int dir = 0;
  for (uint32_t i = 0; i < n && !dir; i++) {
    if (v[i] == a && v[(i + 1) % n] == b) dir = 1;
    if (v[i] == b && v[(i + 1) % n] == a) dir = -1;
  }
  return dir * poly_sign(c, v, n, ax, ay);
}

/* A triangle inside simple polygon member f (3 mesh ids into tri), found by
 * exact ear clipping. 1 found, 0 not (no simple polygon facet), -1 oom. */
static int member_inner_tri(vf_fctx *c, uint32_t f, int ax, int ay, uint32_t tri[3]) {
  const vf_state *st = c->st;
  uint32_t n;
  const uint32_t *v = poly_verts(c->p, f, &n);
  if (!v) return 0;
  int sg = poly_sign(c, v, n, ax, ay);
  if (!sg) return 0;
  uint32_t *e = vf_alloc(2 * (size_t)n, sizeof(uint32_t));
  vf_u32v out = {0};
  if (!e) return -1;
  for (uint32_t i = 0; i < n; i++) { /* counterclockwise: the polygon on the left */
    uint32_t x = st->plc2mesh[v[i]], y = st->plc2mesh[v[(i + 1) % n]];
    e[2 * i] = sg > 0 ? x : y;
    e[2 * i + 1] = sg > 0 ? y : x;
  }
  int rc = vf_tri2d(&c->st->num, st->mesh->xyz, ax, ay, n, e, &out);
  int found = 0;
  for (size_t k = 0; rc == 0 && k + 2 < out.n && !found; k += 3)
    if (vf_orient2d(&c->st->num, st->mesh->xyz + 3 * (size_t)out.v[k],
                    st->mesh->xyz + 3 * (size_t)out.v[k + 1], st->mesh->xyz + 3 * (size_t)out.v[k + 2],
                    ax, ay) > 0) {
      memcpy(tri, out.v + k, 3 * sizeof(uint32_t));
      found = 1;
    }
  free(e);
  vf_u32v_free(&out);
  return rc < 0 ? -1 : found;
}

/* 1 when a cycle of rg is in the region and its cell is not marked. */
static int any_open(const vf_region *rg, const uint8_t *mark) {
  for (uint32_t k = 0; k < rg->ncyc; k++)
    if (rg->cin[k] && !mark[rg->ccell[k]]) return 1;
  return 0;
}

/* A group of several facets covers the union of its facets' regions: a cell
 * of the arrangement of its segments that no member facet covers is not part
 * of it, though the segments enclose it (a ring of coplanar triangles around
 * the footprint of a post). Cells are kept in the region unless this is
 * certain, exactly: every side of a group segment next to a cell that a member
 * may cover marks the cell (the side of a simple polygon member that holds it,
 * by the polygon's exact orientation; both sides for any other member, a
 * polygon of no area or a segment of no member: an in-facet constraint); a
 * cell no side marks is still kept when the centroid of a triangle inside a
 * member (the member, or an ear of it) lies in it, or when the group has a
 * member that is no simple polygon. The rest leave the region (rg->cin, inl, inr).
 * Returns the number of cells removed, -1 out of memory. */
static int64_t union_cells(vf_fctx *c, uint32_t g, const vf_u32v *gs, int ax, int ay,
                           vf_region *rg, uint8_t *inl, uint8_t *inr) {
  const vf_plc *p = c->p;
  vf_state *st = c->st;
  if (c->goff[g + 1] - c->goff[g] < 2 || !rg->ncyc) return 0;
  uint32_t ncell = rg->ncyc + 1;
  uint8_t *mark = vf_zalloc(ncell, 1);
  if (!mark) return -1;
  for (size_t i = 0; i < gs->n; i++) {
    uint32_t s = gs->v[i], a = p->seg[2 * s], b = p->seg[2 * s + 1];
    uint32_t cl = rg->ccell[rg->hcyc[2 * i]], cr = rg->ccell[rg->hcyc[2 * i + 1]];
    int members = 0;
    for (uint32_t k = p->sfoff[s]; k < p->sfoff[s + 1]; k++) {
      uint32_t f = p->sf[k];
      if (c->gid[f] != g) continue;
      members++;
      int o = member_side(c, f, a, b, ax, ay);
      if (o >= 0) mark[cl] = 1;
      if (o <= 0) mark[cr] = 1;
    }
    if (!members) mark[cl] = mark[cr] = 1;
  }
  int open = any_open(rg, mark);
  /* the open cells' boxes in the projection (of their bounded cycles): a
   * member triangle's centroid lies in its own vertices' box, so a triangle
   * whose box meets none of them has its centroid in no open cell (exact:
   * comparisons of input doubles) */
  double *box = NULL;
  uint32_t *openc = NULL, nopen = 0;
  if (open) {
    openc = vf_alloc(ncell, sizeof(uint32_t));
    box = vf_alloc(4 * (size_t)ncell, sizeof(double));
    if (!openc || !box) {
      free(openc);
      free(box);
      free(mark);
      return -1;
    }
    for (uint32_t k = 0; k < ncell; k++) openc[k] = VF_NONE;
    for (uint32_t h = 0; h < 2 * rg->ns; h++) {
      uint32_t k = rg->hcyc[h], cell = rg->ccell[k];
      if (!rg->cin[k] || mark[cell] || rg->csign[k] <= 0) continue;
      const double *x = rg->xyz + 3 * (size_t)rg->vid[rg->sv[h]];
      if (openc[cell] == VF_NONE) {
        openc[cell] = nopen++;
        double *b = box + 4 * (size_t)openc[cell];
        b[0] = b[1] = x[ax];
        b[2] = b[3] = x[ay];
      }
      double *b = box + 4 * (size_t)openc[cell];
      if (x[ax] < b[0]) b[0] = x[ax];
      if (x[ax] > b[1]) b[1] = x[ax];
      if (x[ay] < b[2]) b[2] = x[ay];
      if (x[ay] > b[3]) b[3] = x[ay];
    }
  }
  for (uint32_t j = c->goff[g]; j < c->goff[g + 1] && open; j++) {
    const uint32_t *v = tri_verts(p, c->gfac[j]);
    uint32_t inner[3], pv[3];
    if (!v) { /* a simple polygon: a triangle inside it */
      int it = member_inner_tri(c, c->gfac[j], ax, ay, inner);
      if (it < 0) {
        free(openc);
        free(box);
        free(mark);
        return -1;
      }
      if (!it) { /* another member polygon: keep the region */
        open = 0;
        break;
      }
      for (int t = 0; t < 3; t++) pv[t] = st->mesh2plc[inner[t]];
      v = pv;
    }
    const double *x[3];
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int t = 0; t < 3; t++) {
      x[t] = st->mesh->xyz + 3 * (size_t)st->plc2mesh[v[t]];
      for (int d = 0; d < 2; d++) {
        double u = x[t][d ? ay : ax];
        if (u < lo[d]) lo[d] = u;
        if (u > hi[d]) hi[d] = u;
      }
    }
    int near = 0;
    for (uint32_t k = 0; k < nopen && !near; k++) {
      const double *b = box + 4 * (size_t)k;
      near = lo[0] <= b[1] && b[0] <= hi[0] && lo[1] <= b[3] && b[2] <= hi[1];
    }
    if (!near) continue;
    if (vf_orient2d(&st->num, x[0], x[1], x[2], ax, ay) == 0) continue; /* no area */
    int in;
    uint32_t cell = vf_region_cell(rg, x[0], x[1], x[2], &in);
    if (in && !mark[cell]) {
      mark[cell] = 1;
      open = any_open(rg, mark);
    }
  }
  int64_t removed = 0;
  if (open) {
    for (uint32_t k = 0; k < rg->ncyc; k++)
      if (rg->cin[k] && !mark[rg->ccell[k]]) {
        rg->cin[k] = 0;
        if (rg->ccell[k] == k) removed++;
      }
    for (size_t i = 0; i < gs->n; i++) {
      inl[i] = rg->cin[rg->hcyc[2 * i]];
      inr[i] = rg->cin[rg->hcyc[2 * i + 1]];
    }
  }
  free(openc);
  free(box);
  free(mark);
  return removed;
}

int vf_fg_region(vf_fctx *c, uint32_t g, const vf_u32v *gs, int ax, int ay, vf_region *rg,
                 uint8_t *inl, uint8_t *inr, char *err, size_t errlen) {
  const vf_plc *p = c->p;
  vf_state *st = c->st;
  uint32_t *sg = vf_alloc(2 * gs->n + 1, sizeof(uint32_t));
  uint32_t nh = 0;
  for (uint32_t k = c->goff[g]; k < c->goff[g + 1]; k++)
    nh += p->fhole[c->gfac[k] + 1] - p->fhole[c->gfac[k]];
  double *holes = vf_alloc(3 * (size_t)nh + 1, sizeof(double));
  if (!sg || !holes) {
    free(sg);
    free(holes);
    return -1;
  }
  for (size_t i = 0; i < gs->n; i++) {
    uint32_t s = gs->v[i];
    sg[2 * i] = st->plc2mesh[p->seg[2 * s]];
    sg[2 * i + 1] = st->plc2mesh[p->seg[2 * s + 1]];
  }
  nh = 0;
  for (uint32_t k = c->goff[g]; k < c->goff[g + 1]; k++) {
    uint32_t f = c->gfac[k];
    for (uint32_t h = p->fhole[f]; h < p->fhole[f + 1]; h++, nh++)
      memcpy(holes + 3 * (size_t)nh, p->fhole_xyz + 3 * (size_t)h, 3 * sizeof(double));
  }
  int rc = vf_region_build(rg, &st->num, c->m, ax, ay, (uint32_t)gs->n, sg, nh, holes, inl,
                           inr, err, errlen);
  free(sg);
  free(holes);
  if (rc == 0) {
    int64_t nu = union_cells(c, g, gs, ax, ay, rg, inl, inr);
    if (nu < 0) return -1;
    c->nuncovered += (uint64_t)nu;
  }
  return rc;
}

int vf_facet_holds(vf_fctx *c, uint32_t f, int ax, int ay, const double *a, const double *b,
                   const double *cc) {
  const vf_plc *p = c->p;
  vf_state *st = c->st;
  uint32_t ns = c->fsoff[f + 1] - c->fsoff[f], nh = p->fhole[f + 1] - p->fhole[f];
  uint32_t *sg = vf_alloc(2 * (size_t)ns + 1, sizeof(uint32_t));
  uint8_t *l = vf_alloc((size_t)ns + 1, 1), *r = vf_alloc((size_t)ns + 1, 1);
  if (!sg || !l || !r) {
    free(sg);
    free(l);
    free(r);
    return -1;
  }
  for (uint32_t i = 0; i < ns; i++) {
    uint32_t s = c->fseg[c->fsoff[f] + i];
    sg[2 * i] = st->plc2mesh[p->seg[2 * s]];
    sg[2 * i + 1] = st->plc2mesh[p->seg[2 * s + 1]];
  }
  vf_region rg;
  char err[160];
  int rc = vf_region_build(&rg, &st->num, c->m, ax, ay, ns, sg, nh, p->fhole_xyz + 3 * (size_t)p->fhole[f],
                           l, r, err, sizeof err);
  int in = rc == 0 && vf_region_locate(&rg, a, b, cc);
  vf_region_free(&rg);
  free(sg);
  free(l);
  free(r);
  return rc < 0 ? -1 : in;
}

/* c->joined: merged-away segments, and the mergeable chains merge_present asks for. */
static int mark_joined(vf_fctx *c) {
  const vf_state *st = c->st;
  const vf_plc *p = c->p;
  const vf_mesh *m = c->m;
  c->joined = vf_zalloc((size_t)p->nsegs + 1, 1);
  if (!c->joined) return -1;
  uint64_t *ek = NULL;
  size_t ne = 0;
  if (c->merge_present == 1) { /* the .face rows' edges, sorted */
    ek = vf_alloc(3 * (size_t)m->nfaces + 1, sizeof(uint64_t));
    if (!ek) return -1;
    for (uint32_t f = 0; f < m->nfaces; f++)
      for (int k = 0; k < 3; k++) {
        uint32_t a = m->face[3 * (size_t)f + (size_t)k], b = m->face[3 * (size_t)f + (size_t)(k + 1) % 3];
        if (a == VF_BADID || b == VF_BADID) continue;
        ek[ne++] = a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
      }
    if (vf_sort_u64(ek, ne, NULL)) {
      free(ek);
      return -1;
    }
  }
  for (uint32_t s = 0; s < p->nsegs; s++) {
    if (st->seg_state[s] == 1) c->joined[s] = 1;
    if (st->seg_state[s] != 3 || c->merge_present == 0) continue;
    int join = c->merge_present == 2;
    for (uint32_t i = st->chain_off[s]; i + 1 < st->chain_off[s + 1] && !join; i++) {
      uint32_t a = st->chain[i], b = st->chain[i + 1];
      uint64_t key = a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
      size_t l = 0, h = ne;
      while (l < h) {
        size_t mid = (l + h) / 2;
        if (ek[mid] < key)
          l = mid + 1;
        else
          h = mid;
      }
      join = !(l + 1 < ne && ek[l] == key && ek[l + 1] == key);
    }
    c->joined[s] = (uint8_t)join;
  }
  free(ek);
  /* without claims, in the retry with the merge audit: a mergeable chain of
   * a member whose group would be no planar region (vf_maudit.h) stays a
   * constraint (the mesh has its edges, and the literal PLC is a reading of
   * itself); repeated on the groups left */
  if (st->claims || !st->merge_audit || c->merge_present == 0) return 0;
  uint8_t *unsafe = vf_zalloc((size_t)p->nfacets + 1, 1);
  if (!unsafe) return -1;
  for (;;) {
    long k = vf_merge_audit(c->st, c->joined, unsafe);
    if (k < 0) {
      free(unsafe);
      return -1;
    }
    int changed = 0;
    for (uint32_t s = 0; k && s < p->nsegs; s++)
      if (st->seg_state[s] == 3 && c->joined[s] &&
          (unsafe[p->sf[p->sfoff[s]]] || unsafe[p->sf[p->sfoff[s] + 1]])) {
        c->joined[s] = 0;
        c->nkept_unsafe++;
        changed = 1;
      }
    if (!changed) break;
  }
  free(unsafe);
  return 0;
}

int vf_fctx_build(vf_fctx *c, vf_state *st, int merge_present) {
  const vf_plc *p = st->plc;
  memset(c, 0, sizeof *c);
  c->st = st;
  c->merge_present = merge_present;
  c->m = st->mesh;
  c->p = p;
  uint32_t nf = p->nfacets;
  vf_uf uf = {0};
  int rc = -1;
  if (mark_joined(c)) goto out;
  /* groups: facets joined across merged-away segments */
  if (vf_uf_init(&uf, nf ? nf : 1)) goto out;
  for (uint32_t s = 0; s < p->nsegs; s++)
    if (c->joined[s]) vf_uf_union(&uf, p->sf[p->sfoff[s]], p->sf[p->sfoff[s] + 1]);
  c->gid = vf_alloc(nf ? nf : 1, sizeof(uint32_t));
  st->fgroup = vf_alloc(nf ? nf : 1, sizeof(uint32_t));
  uint32_t *rootg = vf_alloc(nf ? nf : 1, sizeof(uint32_t));
  if (!c->gid || !st->fgroup || !rootg) {
    free(rootg);
    goto out;
  }
  for (uint32_t f = 0; f < nf; f++) rootg[f] = VF_NONE;
  for (uint32_t f = 0; f < nf; f++) { /* dense ids in order of smallest facet */
    uint32_t rt = vf_uf_find(&uf, f);
    if (rootg[rt] == VF_NONE) rootg[rt] = c->ngroups++;
    c->gid[f] = rootg[rt];
  }
  free(rootg);
  c->goff = vf_zalloc((size_t)c->ngroups + 1, sizeof(uint32_t));
  c->gfac = vf_alloc(nf ? nf : 1, sizeof(uint32_t));
  c->gaxis = vf_zalloc((size_t)c->ngroups + 1, 1);
  if (!c->goff || !c->gfac || !c->gaxis) goto out;
  for (uint32_t f = 0; f < nf; f++) c->goff[c->gid[f] + 1]++;
  for (uint32_t g = 0; g < c->ngroups; g++) c->goff[g + 1] += c->goff[g];
  {
    uint32_t *fill = vf_alloc((size_t)c->ngroups + 1, sizeof(uint32_t));
    if (!fill) goto out;
    memcpy(fill, c->goff, ((size_t)c->ngroups + 1) * sizeof(uint32_t));
    for (uint32_t f = 0; f < nf; f++) c->gfac[fill[c->gid[f]]++] = f;
    free(fill);
  }
  for (uint32_t f = 0; f < nf; f++) st->fgroup[f] = c->gfac[c->goff[c->gid[f]]];
  for (uint32_t g = 0; g < c->ngroups; g++)
    if (c->goff[g + 1] - c->goff[g] > 1) st->nmerged_groups++;
  /* point -> facets, facet -> segments */
  c->pfoff = vf_zalloc((size_t)p->npoints + 1, sizeof(uint32_t));
  c->pfac = vf_alloc(p->fvoff[nf] + 1, sizeof(uint32_t));
  c->fsoff = vf_zalloc((size_t)nf + 1, sizeof(uint32_t));
  c->fseg = vf_alloc(p->sfoff[p->nsegs] + 1, sizeof(uint32_t));
  if (!c->pfoff || !c->pfac || !c->fsoff || !c->fseg) goto out;
  for (uint32_t f = 0; f < nf; f++)
    for (uint32_t k = p->fvoff[f]; k < p->fvoff[f + 1]; k++) c->pfoff[p->fv[k] + 1]++;
  for (uint32_t i = 0; i < p->npoints; i++) c->pfoff[i + 1] += c->pfoff[i];
  for (uint32_t s = 0; s < p->nsegs; s++)
    for (uint32_t k = p->sfoff[s]; k < p->sfoff[s + 1]; k++) c->fsoff[p->sf[k] + 1]++;
  for (uint32_t f = 0; f < nf; f++) c->fsoff[f + 1] += c->fsoff[f];
  {
    uint32_t *fill = vf_alloc((size_t)(p->npoints > nf ? p->npoints : nf) + 1, sizeof(uint32_t));
    if (!fill) goto out;
    memcpy(fill, c->pfoff, ((size_t)p->npoints + 1) * sizeof(uint32_t));
    for (uint32_t f = 0; f < nf; f++)
      for (uint32_t k = p->fvoff[f]; k < p->fvoff[f + 1]; k++) c->pfac[fill[p->fv[k]]++] = f;
    memcpy(fill, c->fsoff, ((size_t)nf + 1) * sizeof(uint32_t));
    for (uint32_t s = 0; s < p->nsegs; s++)
      for (uint32_t k = p->sfoff[s]; k < p->sfoff[s + 1]; k++) c->fseg[fill[p->sf[k]]++] = s;
    free(fill);
  }

  rc = vf_facet_extra(c);
out:
  vf_uf_free(&uf);
  return rc;
}

void vf_fctx_free(vf_fctx *c) {
  free(c->gid);
  free(c->goff);
  free(c->gfac);
  free(c->pfoff);
  free(c->pfac);
  free(c->fsoff);
  free(c->fseg);
  free(c->xoff);
  free(c->xg);
  free(c->gxoff);
  free(c->gxs);
  free(c->joined);
  free(c->gaxis);
  memset(c, 0, sizeof *c);
}
