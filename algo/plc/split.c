/* split.c -- segments through input vertices: a point that lies on a
 * polygon edge or explicit segment strictly between its ends -- exactly, or
 * within the rounding of its coordinates (some point of the open segment
 * rounds to it: a T-junction whose point was written rounded) -- becomes a
 * vertex of it. No split point of such a segment
 * could be told apart from the point in double precision. Every decision is
 * exact (orient2d in the three coordinate projections, the segment against
 * the point's rounding box, comparisons of coordinates); the grid only
 * prunes. */
#include "prep.h"
#include "predicates.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* An edge {a < b} of the PLC (a polygon edge or an explicit segment) and
 * the source line of its first occurrence (facets first, then segments). */
typedef struct sp_edge {
  uint32_t a, b, line;
} sp_edge;

/* A point p in the open interior of edge e, with its place along the edge
 * (the coordinate d where the edge's ends differ first, oriented a -> b). */
typedef struct sp_hit {
  uint32_t e, p;
  double key;
} sp_hit;

static int hit_cmp(const void *pa, const void *pb) {
  const sp_hit *x = pa, *y = pb;
  if (x->e != y->e) return x->e < y->e ? -1 : 1;
  if (x->key != y->key) return x->key < y->key ? -1 : 1;
  return x->p < y->p ? -1 : (x->p > y->p);
}

/* The first coordinate where a and b differ (a != b), and its direction. */
static int edge_axis(const double *a, const double *b, double *sign) {
  for (int d = 0; d < 3; d++)
    if (a[d] != b[d]) {
      *sign = a[d] < b[d] ? 1.0 : -1.0;
      return d;
    }
  *sign = 1;
  return 0;
}

/* p strictly between a and b on every coordinate where they differ and
 * equal to them on the others: what a point on the open segment satisfies,
 * and what orders the points of an edge by any one such coordinate. */
static int between_all(const double *a, const double *b, const double *p) {
  for (int d = 0; d < 3; d++) {
    if (a[d] == b[d] ? p[d] != a[d] : !((a[d] < p[d] && p[d] < b[d]) || (b[d] < p[d] && p[d] < a[d])))
      return 0;
  }
  return 1;
}

typedef struct sp_ws {
  cdt3_ctx *ctx;
  sp_edge *edge;
  size_t nedge, cap_edge;
  sp_hit *hit;
  size_t nhit, cap_hit;
} sp_ws;

static cdt3_status add_edge(sp_ws *w, uint32_t a, uint32_t b, uint32_t line) {
  if (a == b) return CDT3_OK;
  if (w->nedge == w->cap_edge &&
      core_grow(w->ctx, (void **)&w->edge, &w->cap_edge, w->nedge + 1, sizeof(sp_edge)))
    return CDT3_ELIMIT;
  sp_edge e = {a < b ? a : b, a < b ? b : a, line};
  w->edge[w->nedge++] = e;
  return CDT3_OK;
}

/* Index of edge {a, b} in the sorted unique edges, or PLC_NONE. */
static uint32_t find_edge(const sp_ws *w, uint32_t a, uint32_t b) {
  if (a > b) {
    uint32_t t = a;
    a = b, b = t;
  }
  size_t lo = 0, hi = w->nedge;
  while (lo < hi) {
    size_t mid = (lo + hi) / 2;
    const sp_edge *e = &w->edge[mid];
    if (e->a < a || (e->a == a && e->b < b))
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < w->nedge && w->edge[lo].a == a && w->edge[lo].b == b ? (uint32_t)lo : PLC_NONE;
}

/* The hits of edge e: hit[*first .. *first + return). hstart: per edge. */
static uint32_t edge_hits(const uint32_t *hstart, uint32_t e, uint32_t *first) {
  *first = hstart[e];
  return hstart[e + 1] - hstart[e];
}

/* Appends to out the points of edge u -> v strictly between its ends, in
 * order from u to v. */
static cdt3_status push_between(cdt3_ctx *ctx, const sp_ws *w, const uint32_t *hstart, uint32_t u,
                                uint32_t v, core_u32v *out) {
  uint32_t e = find_edge(w, u, v), h0;
  if (e == PLC_NONE) return CDT3_OK;
  uint32_t k = edge_hits(hstart, e, &h0);
  int forward = u < v; /* hits run from the edge's lower id to its higher */
  for (uint32_t i = 0; i < k; i++)
    if (core_u32v_push(ctx, out, w->hit[forward ? h0 + i : h0 + k - 1 - i].p)) return CDT3_ELIMIT;
  return CDT3_OK;
}

cdt3_status plc_split_segments(const cdt3_plc *plc, const uint32_t *rep, cdt3_plc **out) {
  cdt3_ctx *ctx = plc->ctx;
  const double *xyz = plc->xyz;
  *out = NULL;
  sp_ws w;
  memset(&w, 0, sizeof w);
  w.ctx = ctx;
  cdt3_status st = CDT3_OK;
  /* every edge, once */
  for (uint32_t f = 0; !st && f < plc->nfacets; f++)
    for (uint32_t q = plc->facet_poly[f]; !st && q < plc->facet_poly[f + 1]; q++) {
      uint32_t n = plc_poly_nverts(plc, q);
      const uint32_t *v = plc_poly_verts(plc, q);
      if (n == 2) st = add_edge(&w, v[0], v[1], plc->facet_line[f]);
      for (uint32_t i = 0; !st && n >= 3 && i < n; i++)
        st = add_edge(&w, v[i], v[(i + 1) % n], plc->facet_line[f]);
    }
  for (uint32_t s = 0; !st && s < plc->nsegments; s++)
    st = add_edge(&w, plc->seg[2 * (size_t)s], plc->seg[2 * (size_t)s + 1], plc->seg_line[s]);
  if (st || !w.nedge) {
    core_free(ctx, w.edge);
    return st;
  }
  /* by (a, b), the first line first: the one kept of a repeated edge */
  uint64_t *k1 = core_malloc(ctx, 2 * w.nedge * sizeof(uint64_t)), *k2 = k1 + w.nedge;
  for (size_t i = 0; k1 && i < w.nedge; i++)
    k1[i] = (uint64_t)w.edge[i].a << 32 | w.edge[i].b, k2[i] = w.edge[i].line;
  st = k1 ? core_sort_records(ctx, w.edge, sizeof(sp_edge), w.nedge, k1, k2) : CDT3_ELIMIT;
  core_free(ctx, k1);
  if (st) {
    core_free(ctx, w.edge);
    return st;
  }
  size_t m = 0;
  for (size_t i = 0; i < w.nedge; i++)
    if (!m || w.edge[i].a != w.edge[m - 1].a || w.edge[i].b != w.edge[m - 1].b) w.edge[m++] = w.edge[i];
  w.nedge = m;
  /* the points in the open interior of an edge: each point meets the edges
   * of its own grid cell (every box holding the point lists that cell) */
  double *box = core_malloc(ctx, w.nedge * 6 * sizeof(double));
  if (!box) st = CDT3_ELIMIT;
  for (size_t i = 0; !st && i < w.nedge; i++) {
    const double *a = xyz + 3 * (size_t)w.edge[i].a, *b = xyz + 3 * (size_t)w.edge[i].b;
    for (int d = 0; d < 3; d++) {
      box[6 * i + d] = a[d] < b[d] ? a[d] : b[d];
      box[6 * i + 3 + d] = a[d] < b[d] ? b[d] : a[d];
    }
  }
  plc_grid g;
  memset(&g, 0, sizeof g);
  if (!st) st = plc_grid_build(ctx, box, (uint32_t)w.nedge, 8.0, &g);
  for (uint32_t p = 0; !st && p < plc->npoints; p++) {
    if (rep[p] != p) continue;
    const double *x = xyz + 3 * (size_t)p;
    double pb[6] = {x[0], x[1], x[2], x[0], x[1], x[2]};
    uint32_t lo[3], hi[3];
    plc_grid_range(&g, pb, lo, hi);
    uint32_t c = plc_grid_cell(&g, lo[0], lo[1], lo[2]);
    for (uint32_t k = g.cell_start[c]; !st && k < g.cell_start[c + 1]; k++) {
      uint32_t e = g.item[k], a = w.edge[e].a, b = w.edge[e].b;
      const double *be = box + 6 * (size_t)e;
      if (a == p || b == p || x[0] < be[0] || x[0] > be[3] || x[1] < be[1] || x[1] > be[4] ||
          x[2] < be[2] || x[2] > be[5])
        continue;
      const double *xa = xyz + 3 * (size_t)a, *xb = xyz + 3 * (size_t)b;
      if (!between_all(xa, xb, x) || (!plc_collinear3(xa, xb, x) && !pred_segment_rounds_to(xa, xb, x)))
        continue;
      if (w.nhit == w.cap_hit && core_grow(ctx, (void **)&w.hit, &w.cap_hit, w.nhit + 1, sizeof(sp_hit))) {
        st = CDT3_ELIMIT;
        break;
      }
      double s;
      int d = edge_axis(xa, xb, &s);
      sp_hit h = {e, p, s * x[d]}; /* exact: negation only */
      w.hit[w.nhit++] = h;
    }
  }
  plc_grid_free(&g);
  core_free(ctx, box);
  if (st || !w.nhit) {
    core_free(ctx, w.edge);
    core_free(ctx, w.hit);
    return st;
  }
  qsort(w.hit, w.nhit, sizeof(sp_hit), hit_cmp);
  uint32_t *hstart = core_calloc(ctx, w.nedge + 1, sizeof(uint32_t));
  uint32_t *mark = core_calloc(ctx, plc->npoints, sizeof(uint32_t)); /* polygon stamp + 1 */
  core_u32v verts = {0}, sizes = {0}, tmp = {0};
  cdt3_plc *p = NULL;
  if (!hstart || !mark) st = CDT3_ELIMIT;
  for (size_t i = 0; !st && i < w.nhit; i++) hstart[w.hit[i].e + 1]++;
  for (size_t e = 0; !st && e < w.nedge; e++) hstart[e + 1] += hstart[e];
  if (!st) st = cdt3_plc_new(ctx, &p);
  if (!st) st = plc_set_name(p, plc->name);
  if (!st && plc->points_file) st = plc_set_points_file(p, plc->points_file);
  if (!st) p->firstnumber = plc->firstnumber;
  for (uint32_t i = 0; !st && i < plc->npoints; i++)
    st = plc_add_point_line(p, xyz + 3 * (size_t)i, plc_point_marker(plc, i), plc_point_line(plc, i), NULL);
  uint32_t split_edges = 0;
  for (size_t e = 0; e < w.nedge; e++) split_edges += hstart[e + 1] > hstart[e];
  /* Polygons: each edge gets its interior points, in order. A polygon one of
   * whose corners is the rounding of a point of another of its edges (a
   * sliver triangle whose apex rounds onto its base) would pass through that
   * corner twice: bad input, exit 3. A corner exactly on another edge leaves
   * that edge whole: validity then reports the collinear corners. */
  for (uint32_t f = 0; !st && f < plc->nfacets; f++) {
    verts.n = sizes.n = 0;
    for (uint32_t q = plc->facet_poly[f]; !st && q < plc->facet_poly[f + 1]; q++) {
      uint32_t n = plc_poly_nverts(plc, q);
      const uint32_t *v = plc_poly_verts(plc, q);
      for (uint32_t i = 0; i < n; i++) mark[v[i]] = q + 1;
      if (n == 2) { /* a segment in the facet: one 2-vertex polygon per piece */
        tmp.n = 0;
        st = core_u32v_push(ctx, &tmp, v[0]);
        if (!st) st = push_between(ctx, &w, hstart, v[0], v[1], &tmp);
        if (!st) st = core_u32v_push(ctx, &tmp, v[1]);
        for (size_t i = 0; !st && i + 1 < tmp.n; i++) {
          st = core_u32v_push(ctx, &verts, tmp.a[i]);
          if (!st) st = core_u32v_push(ctx, &verts, tmp.a[i + 1]);
          if (!st) st = core_u32v_push(ctx, &sizes, 2);
        }
        continue;
      }
      size_t n0 = verts.n;
      for (uint32_t i = 0; !st && i < n; i++) {
        st = core_u32v_push(ctx, &verts, v[i]);
        if (st || n < 3) continue;
        tmp.n = 0;
        st = push_between(ctx, &w, hstart, v[i], v[(i + 1) % n], &tmp);
        uint32_t own = PLC_NONE;
        for (size_t j = 0; j < tmp.n && own == PLC_NONE; j++)
          if (mark[tmp.a[j]] == q + 1) own = tmp.a[j];
        /* exactly on it: its corners are collinear, which validity reports
         * as a zero-area facet; the edge stays whole for it */
        if (own != PLC_NONE && plc_collinear3(xyz + 3 * (size_t)v[i], xyz + 3 * (size_t)v[(i + 1) % n],
                                              xyz + 3 * (size_t)own))
          tmp.n = 0, own = PLC_NONE;
        if (!st && own != PLC_NONE) {
          char wh[300];
          st = core_error(ctx, CDT3_EINPUT,
                          "%s: facet %u passes through point %u twice: the point is a corner of it and, within "
                          "the rounding of its coordinates, lies on its edge %u-%u",
                          plc_where(plc, plc->facet_line[f], wh, sizeof wh), f + (uint32_t)plc->firstnumber,
                          own + (uint32_t)plc->firstnumber, v[i] + (uint32_t)plc->firstnumber,
                          v[(i + 1) % n] + (uint32_t)plc->firstnumber);
        }
        for (size_t j = 0; !st && j < tmp.n; j++) st = core_u32v_push(ctx, &verts, tmp.a[j]);
      }
      if (!st) st = core_u32v_push(ctx, &sizes, (uint32_t)(verts.n - n0));
    }
    if (st) break;
    uint32_t h0 = plc->facet_hole[f];
    st = plc_add_facet_line(p, (uint32_t)sizes.n, sizes.a, verts.a, plc->facet_hole[f + 1] - h0,
                            plc->fhole_xyz + 3 * (size_t)h0, plc->facet_marker[f], plc->facet_line[f],
                            NULL);
  }
  for (uint32_t s = 0; !st && s < plc->nsegments; s++) {
    uint32_t a = plc->seg[2 * (size_t)s], b = plc->seg[2 * (size_t)s + 1];
    tmp.n = 0;
    st = core_u32v_push(ctx, &tmp, a);
    if (!st) st = push_between(ctx, &w, hstart, a, b, &tmp);
    if (!st) st = core_u32v_push(ctx, &tmp, b);
    for (size_t i = 0; !st && i + 1 < tmp.n; i++)
      st = plc_add_segment_line(p, tmp.a[i], tmp.a[i + 1], plc->seg_marker[s], plc->seg_line[s]);
  }
  for (uint32_t h = 0; !st && h < plc->nholes; h++) st = cdt3_plc_add_hole(p, plc->hole_xyz + 3 * (size_t)h);
  for (uint32_t r = 0; !st && r < plc->nregions; r++)
    st = cdt3_plc_add_region(p, plc->region_xyz + 3 * (size_t)r, plc->region_attr[r],
                             plc->region_maxvol[r]);
  if (!st) {
    char wh[300], ln[32] = "";
    int base = plc->firstnumber;
    const sp_hit *h = &w.hit[0];
    const sp_edge *e = &w.edge[h->e];
    if (e->line) snprintf(ln, sizeof ln, " (line %u)", e->line);
    core_log(ctx, 0,
             "%s: point %u lies on segment %u-%u%s, strictly between its ends; the segment is split "
             "there (%u segment%s split at %zu point%s in all)",
             plc_where(plc, plc_point_line(plc, h->p), wh, sizeof wh), h->p + base, e->a + base,
             e->b + base, ln, split_edges, split_edges == 1 ? "" : "s", w.nhit, w.nhit == 1 ? "" : "s");
    core_event_add(ctx, "plc.segments_split", split_edges);
  }
  core_free(ctx, hstart);
  core_free(ctx, mark);
  core_free(ctx, verts.a);
  core_free(ctx, sizes.a);
  core_free(ctx, tmp.a);
  core_free(ctx, w.edge);
  core_free(ctx, w.hit);
  if (st) {
    cdt3_plc_free(p);
    return st;
  }
  *out = p;
  return CDT3_OK;
}
