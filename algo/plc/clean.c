/* clean.c -- the one rule for duplicates: points with identical coordinates
 * are one point (the lowest id), and whatever collapses then is dropped. */
#include "prep.h"
#include "predicates.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int same_xyz(const double *a, const double *b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; /* -0 == +0: those coincide too */
}

cdt3_status plc_point_reps(const cdt3_plc *plc, uint32_t **rep_out, uint32_t *ndup_out) {
  cdt3_ctx *ctx = plc->ctx;
  uint32_t n = plc->npoints, ndup = 0;
  *rep_out = NULL;
  *ndup_out = 0;
  /* an open hash of the points by coordinates, filled in id order: a point
   * finds the lowest id with its coordinates, or enters the table */
  size_t m = 16;
  while (m < 2 * (size_t)n) m *= 2;
  uint32_t *rep = core_malloc(ctx, (n ? n : 1) * sizeof(uint32_t));
  uint32_t *tab = core_malloc(ctx, m * sizeof(uint32_t));
  if (!rep || !tab) {
    core_free(ctx, rep);
    core_free(ctx, tab);
    return CDT3_ELIMIT;
  }
  memset(tab, 0xFF, m * sizeof(uint32_t));
  uint32_t first_dup = PLC_NONE, first_rep = 0;
  for (uint32_t i = 0; i < n; i++) {
    const double *x = plc->xyz + 3 * (size_t)i;
    size_t h = core_point_hash(x) & (m - 1);
    while (tab[h] != PLC_NONE && !same_xyz(plc->xyz + 3 * (size_t)tab[h], x)) h = (h + 1) & (m - 1);
    if (tab[h] == PLC_NONE) {
      tab[h] = rep[i] = i;
      continue;
    }
    rep[i] = tab[h];
    if (first_dup == PLC_NONE) first_dup = i, first_rep = tab[h]; /* ids increase */
    ndup++;
  }
  core_free(ctx, tab);
  if (ndup) {
    char w[300];
    int base = plc->firstnumber;
    core_log(ctx, 0, "%s: point %u has the same coordinates as point %u; merged (%u duplicate point%s in all)",
             plc_where(plc, plc_point_line(plc, first_dup), w, sizeof w), first_dup + base,
             first_rep + base, ndup, ndup == 1 ? "" : "s");
    core_event_add(ctx, "plc.points_duplicate", ndup);
  }
  *rep_out = rep;
  *ndup_out = ndup;
  return CDT3_OK;
}

/* ------------------------------------------------------------ collapsing */

/* Exact: are three points collinear? (orient2d == 0 in all three coordinate
 * projections.) */
int plc_collinear3(const double *a, const double *b, const double *c) {
  for (int d = 0; d < 3; d++) {
    int u = (d + 1) % 3, v = (d + 2) % 3;
    double pa[2] = {a[u], a[v]}, pb[2] = {b[u], b[v]}, pc[2] = {c[u], c[v]};
    if (pred_orient2d(pa, pb, pc) != 0) return 0;
  }
  return 1;
}

/* What collapsed, and the first thing that did (for the one warning). */
typedef struct cl_count {
  uint32_t facets, polys, edges, segs;
  uint32_t first_facet, first_seg; /* PLC_NONE: none */
  uint32_t fa, fb;                 /* the first facet's coincident points (file ids) */
  int first_dropped;               /* the first facet was dropped (else only an edge went) */
} cl_count;

/* The scratch of one facet: its output polygons (sizes, vertices), the
 * loop stack and each point's place on it (pos, PLC_NONE off it). */
typedef struct cl_ws {
  core_u32v sizes, verts, q, stack;
  uint32_t *pos;
} cl_ws;

/* Emits loop v[0..n) of a polygon: kept as a polygon with >= 3 points
 * (unless an edge of the polygon collapsed and the points are all
 * collinear: merging left it no area), kept as a segment in the facet with
 * 2 points when it is one of the loops of a pinched polygon (that edge has
 * length), else dropped (counted): the whole polygon collapsed. */
static cdt3_status emit_loop(const cdt3_plc *plc, cl_ws *w, const uint32_t *v, size_t n,
                             int edge_collapsed, int whole, cl_count *c, int *area) {
  cdt3_ctx *ctx = plc->ctx;
  if (n >= 3 && edge_collapsed) {
    const double *x0 = plc->xyz + 3 * (size_t)v[0], *x1 = plc->xyz + 3 * (size_t)v[1];
    size_t i = 2;
    while (i < n && plc_collinear3(x0, x1, plc->xyz + 3 * (size_t)v[i])) i++;
    if (i == n) n = 0;
  }
  if (n < 2 || (n == 2 && whole)) {
    c->polys++;
    return CDT3_OK;
  }
  for (size_t i = 0; i < n; i++)
    if (core_u32v_push(ctx, &w->verts, v[i])) return CDT3_ELIMIT;
  if (n >= 3) *area = 1;
  return core_u32v_push(ctx, &w->sizes, (uint32_t)n);
}

/* Polygon v[0..n) (n >= 3) over representatives: consecutive repeats
 * removed (each a collapsed edge), then split where it passes through a
 * point twice into simple closed loops (a loop closes each time the walk
 * comes back to a point still on the stack), each emitted by emit_loop;
 * *kept = 1 when one of them has area. */
static cdt3_status clean_polygon(const cdt3_plc *plc, const uint32_t *rep, const uint32_t *v, size_t n,
                                 cl_ws *w, cl_count *c, int *kept) {
  cdt3_ctx *ctx = plc->ctx;
  w->q.n = 0;
  for (size_t i = 0; i < n; i++) {
    uint32_t r = rep[v[i]];
    if (w->q.n && w->q.a[w->q.n - 1] == r) {
      c->edges++;
      continue;
    }
    if (core_u32v_push(ctx, &w->q, r)) return CDT3_ELIMIT;
  }
  while (w->q.n > 1 && w->q.a[w->q.n - 1] == w->q.a[0]) {
    w->q.n--;
    c->edges++;
  }
  int edge_collapsed = w->q.n != n, split = 0;
  w->stack.n = 0;
  cdt3_status st = CDT3_OK;
  for (size_t i = 0; !st && i < w->q.n; i++) {
    uint32_t x = w->q.a[i];
    if (w->pos[x] != PLC_NONE) { /* back at x: the loop stack[pos[x]..] closes */
      size_t k = w->pos[x];
      split = 1;
      st = emit_loop(plc, w, w->stack.a + k, w->stack.n - k, edge_collapsed, 0, c, kept);
      for (size_t j = k + 1; j < w->stack.n; j++) w->pos[w->stack.a[j]] = PLC_NONE;
      w->stack.n = k + 1;
      continue;
    }
    w->pos[x] = (uint32_t)w->stack.n;
    st = core_u32v_push(ctx, &w->stack, x);
  }
  if (!st) st = emit_loop(plc, w, w->stack.a, w->stack.n, edge_collapsed, !split, c, kept);
  for (size_t j = 0; j < w->stack.n; j++) w->pos[w->stack.a[j]] = PLC_NONE;
  return st;
}

/* The first two corners of a polygon of facet f that are one point (file
 * ids, in *a and *b; a == b when an id repeats). pos: npoints PLC_NONE, left so. */
static void first_repeat(const cdt3_plc *plc, const uint32_t *rep, uint32_t f, uint32_t *pos,
                         uint32_t *a, uint32_t *b) {
  *a = *b = 0;
  for (uint32_t q = plc->facet_poly[f]; q < plc->facet_poly[f + 1]; q++) {
    uint32_t n = plc_poly_nverts(plc, q), found = 0;
    const uint32_t *v = plc_poly_verts(plc, q);
    for (uint32_t i = 0; i < n && !found; i++) {
      uint32_t r = rep[v[i]];
      if (pos[r] != PLC_NONE)
        *a = v[pos[r]], *b = v[i], found = 1;
      else
        pos[r] = i;
    }
    for (uint32_t i = 0; i < n; i++) pos[rep[v[i]]] = PLC_NONE;
    if (found) return;
  }
}

static void warn_collapsed(const cdt3_plc *plc, const cl_count *c) {
  char w[300], what[200];
  int base = plc->firstnumber;
  uint32_t line;
  if (c->first_facet != PLC_NONE) {
    line = plc->facet_line[c->first_facet];
    const char *how = c->first_dropped ? "collapses and is dropped" : "loses what collapses";
    if (c->fa == c->fb)
      snprintf(what, sizeof what, "facet %u %s (it repeats point %u)", c->first_facet + base, how,
               c->fa + base);
    else
      snprintf(what, sizeof what, "facet %u %s (its points %u and %u coincide)",
               c->first_facet + base, how, c->fa + base, c->fb + base);
  } else {
    line = plc->seg_line[c->first_seg];
    snprintf(what, sizeof what, "segment %u collapses and is dropped (its ends coincide)",
             c->first_seg + base);
  }
  char all[200] = "";
  size_t n = 0;
  const uint32_t k[4] = {c->facets, c->polys, c->edges, c->segs};
  static const char *const one[4] = {"facet dropped", "polygon dropped from other facets",
                                     "polygon edge collapsed in other facets", "segment dropped"};
  static const char *const many[4] = {"facets dropped", "polygons dropped from other facets",
                                      "polygon edges collapsed in other facets", "segments dropped"};
  for (int i = 0; i < 4; i++)
    if (k[i] && n < sizeof all)
      n += (size_t)snprintf(all + n, sizeof all - n, "%s%u %s", n ? ", " : "", k[i],
                            k[i] == 1 ? one[i] : many[i]);
  core_log(plc->ctx, 0, "%s: %s; in all %s", plc_where(plc, line, w, sizeof w), what, all);
}

cdt3_status plc_collapse(const cdt3_plc *plc, const uint32_t *rep, cdt3_plc **out) {
  cdt3_ctx *ctx = plc->ctx;
  *out = NULL;
  cdt3_plc *p = NULL;
  cl_ws w;
  memset(&w, 0, sizeof w);
  cl_count c = {0, 0, 0, 0, PLC_NONE, PLC_NONE, 0, 0, 0};
  cdt3_status st = cdt3_plc_new(ctx, &p);
  if (!st) st = plc_set_name(p, plc->name);
  if (!st && plc->points_file) st = plc_set_points_file(p, plc->points_file);
  if (st) goto done;
  p->firstnumber = plc->firstnumber;
  for (uint32_t i = 0; !st && i < plc->npoints; i++)
    st = plc_add_point_line(p, plc->xyz + 3 * (size_t)i, plc_point_marker(plc, i), plc_point_line(plc, i), NULL);
  w.pos = core_malloc(ctx, (plc->npoints ? plc->npoints : 1) * sizeof(uint32_t));
  if (!w.pos) st = CDT3_ELIMIT;
  for (uint32_t i = 0; !st && i < plc->npoints; i++) w.pos[i] = PLC_NONE;
  for (uint32_t f = 0; !st && f < plc->nfacets; f++) {
    w.sizes.n = w.verts.n = 0;
    int area_in = 0, area_out = 0;
    uint32_t e0 = c.edges, p0 = c.polys;
    for (uint32_t q = plc->facet_poly[f]; !st && q < plc->facet_poly[f + 1]; q++) {
      uint32_t n = plc_poly_nverts(plc, q);
      const uint32_t *v = plc_poly_verts(plc, q);
      if (n >= 3) {
        area_in = 1;
        st = clean_polygon(plc, rep, v, n, &w, &c, &area_out);
      } else if (n == 2 && rep[v[0]] == rep[v[1]]) {
        c.edges++;
      } else {
        for (uint32_t i = 0; !st && i < n; i++) st = core_u32v_push(ctx, &w.verts, rep[v[i]]);
        if (!st) st = core_u32v_push(ctx, &w.sizes, n);
      }
    }
    if (st) break;
    int dropped = (area_in && !area_out) || w.sizes.n == 0; /* no area, or nothing, left */
    int touched = c.edges != e0 || c.polys != p0 || dropped;
    if (dropped) /* counted as a facet, not by its parts */
      w.sizes.n = w.verts.n = 0, c.facets++, c.edges = e0, c.polys = p0;
    if (touched && c.first_facet == PLC_NONE) {
      c.first_facet = f, c.first_dropped = dropped;
      first_repeat(plc, rep, f, w.pos, &c.fa, &c.fb);
    }
    uint32_t h0 = plc->facet_hole[f], nh = dropped ? 0 : plc->facet_hole[f + 1] - h0;
    st = plc_add_facet_line(p, (uint32_t)w.sizes.n, w.sizes.a, w.verts.a, nh,
                            plc->fhole_xyz + 3 * (size_t)h0, plc->facet_marker[f], plc->facet_line[f],
                            NULL);
  }
  for (uint32_t s = 0; !st && s < plc->nsegments; s++) {
    uint32_t a = rep[plc->seg[2 * (size_t)s]], b = rep[plc->seg[2 * (size_t)s + 1]];
    if (a == b) {
      c.segs++;
      if (c.first_seg == PLC_NONE) c.first_seg = s;
      continue;
    }
    st = plc_add_segment_line(p, a, b, plc->seg_marker[s], plc->seg_line[s]);
  }
  for (uint32_t h = 0; !st && h < plc->nholes; h++) st = cdt3_plc_add_hole(p, plc->hole_xyz + 3 * (size_t)h);
  for (uint32_t r = 0; !st && r < plc->nregions; r++)
    st = cdt3_plc_add_region(p, plc->region_xyz + 3 * (size_t)r, plc->region_attr[r],
                             plc->region_maxvol[r]);
  if (!st && (c.facets || c.polys || c.edges || c.segs)) {
    warn_collapsed(plc, &c);
    if (c.facets) core_event_add(ctx, "plc.facets_collapsed", c.facets);
    if (c.polys) core_event_add(ctx, "plc.polygons_collapsed", c.polys);
    if (c.edges) core_event_add(ctx, "plc.edges_collapsed", c.edges);
    if (c.segs) core_event_add(ctx, "plc.segments_collapsed", c.segs);
  }
done:
  core_free(ctx, w.pos);
  core_free(ctx, w.sizes.a);
  core_free(ctx, w.verts.a);
  core_free(ctx, w.q.a);
  core_free(ctx, w.stack.a);
  if (st) {
    cdt3_plc_free(p);
    return st;
  }
  *out = p;
  return CDT3_OK;
}

#if CDT3_CHECKS
cdt3_status plc_check_merged_unused(const plc_prep *pp) {
  const cdt3_plc *plc = pp->plc;
  const uint32_t *rep = pp->rep;
  for (uint32_t i = 0; i < plc->nverts; i++)
    if (rep[plc->vert[i]] != plc->vert[i])
      return core_error(pp->ctx, CDT3_EFAIL, "internal error: a polygon uses merged point %u", plc->vert[i]);
  for (uint32_t i = 0; i < 2 * plc->nsegments; i++)
    if (rep[plc->seg[i]] != plc->seg[i])
      return core_error(pp->ctx, CDT3_EFAIL, "internal error: a segment uses merged point %u", plc->seg[i]);
  for (uint32_t i = 0; i < pp->nverts; i++)
    if (rep[pp->vert[i]] != pp->vert[i])
      return core_error(pp->ctx, CDT3_EFAIL, "internal error: a merged facet uses merged point %u", pp->vert[i]);
  for (uint32_t i = 0; i < 2 * pp->nsegs; i++)
    if (rep[pp->seg[i]] != pp->seg[i])
      return core_error(pp->ctx, CDT3_EFAIL, "internal error: segment %u uses merged point %u", i / 2, pp->seg[i]);
  return CDT3_OK;
}
#endif
