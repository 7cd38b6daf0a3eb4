/* cv_carve.c -- the domain: flood fills over the tetrahedralization that
 * never cross a subface (a face whose constraint bit is set). */
#include "carve.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Floods from tet t0 across non-constraint faces over finite tets whose mark
 * is `from`, setting them to `to`; returns how many changed. */
static uint64_t flood(cdt3_ctx *ctx, const dt_tess *T, uint8_t *mark, uint32_t t0, uint8_t from,
                      uint8_t to, ct_vec *stack, cdt3_status *err) {
  uint64_t n = 0;
  if (dt_is_ghost(T, t0) || mark[t0] != from) return 0;
  stack->n = 0;
  mark[t0] = to;
  if (ct_push(ctx, stack, t0)) {
    *err = CDT3_ELIMIT;
    return 0;
  }
  while (stack->n) {
    uint32_t t = stack->a[--stack->n];
    n++;
    for (int i = 0; i < 4; i++) {
      if (dt_constraint(T, t, i)) continue;
      uint32_t u = dt_nbr(T, t, i);
      if (dt_is_ghost(T, u) || mark[u] != from) continue;
      mark[u] = to;
      if (ct_push(ctx, stack, u)) {
        *err = CDT3_ENOMEM;
        return n;
      }
    }
  }
  return n;
}

/* Point location and edge look-ups only move T's walk start and its random
 * walk state; they do not change the tetrahedralization. */
static dt_tess *lookup_T(const ct *c) { return (dt_tess *)(uintptr_t)&c->T; }

void cv_result_free(cdt3_ctx *ctx, cv_result *res) {
  core_free(ctx, res->keep);
  core_free(ctx, res->attr);
  memset(res, 0, sizeof *res);
}

static int cmp_u64(const void *pa, const void *pb) {
  uint64_t a = *(const uint64_t *)pa, b = *(const uint64_t *)pb;
  return (a > b) - (a < b);
}

/* *closed = 1 when the input facets form a surface without boundary: every
 * edge of a polygon of >= 3 vertices (over representatives) is an edge of
 * at least two such polygons. A valid PLC's closed surface encloses a
 * volume, so when then nothing is enclosed a subface went missing. */
static cdt3_status closed_surface(cdt3_ctx *ctx, const plc_prep *pp, int *closed) {
  const cdt3_plc *plc = pp->plc;
  *closed = 0;
  size_t n = 0;
  for (uint32_t p = 0; p < plc->npolys; p++)
    if (plc_poly_nverts(plc, p) >= 3) n += plc_poly_nverts(plc, p);
  if (!n) return CDT3_OK;
  uint64_t *e = core_malloc(ctx, n * sizeof *e);
  if (!e) return CDT3_ELIMIT;
  n = 0;
  for (uint32_t p = 0; p < plc->npolys; p++) {
    uint32_t k = plc_poly_nverts(plc, p);
    const uint32_t *v = plc_poly_verts(plc, p);
    for (uint32_t i = 0; k >= 3 && i < k; i++) {
      uint32_t a = pp->rep[v[i]], b = pp->rep[v[(i + 1) % k]];
      e[n++] = a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
    }
  }
  qsort(e, n, sizeof *e, cmp_u64);
  int ok = 1;
  for (size_t i = 0; i < n && ok;) {
    size_t j = i + 1;
    while (j < n && e[j] == e[i]) j++;
    ok = j - i >= 2;
    i = j;
  }
  core_free(ctx, e);
  *closed = ok;
  return CDT3_OK;
}

/* res->keep (allocated here), res->hull and the removal counts: the domain
 * floods of the file comment. */
static cdt3_status domain(const ct *c, const cdt3_options *opt, cv_result *res, ct_vec *stack) {
  cdt3_ctx *ctx = c->ctx;
  dt_tess *T = lookup_T(c);
  const cdt3_plc *plc = c->pp->plc;
  core_free(ctx, res->keep);
  res->hull = 0;
  res->removed_exterior = res->removed_holes = 0;
  size_t nt = (size_t)T->ntets + 1;
  res->keep = core_calloc(ctx, nt, 1);
  if (!res->keep) return CDT3_ELIMIT;
  uint8_t *keep = res->keep;
  uint64_t nfinite = 0;
  for (uint32_t t = 0; t < T->ntets; t++)
    if (!dt_is_dead(T, t) && !dt_is_ghost(T, t)) keep[t] = 1, nfinite++;
  cdt3_status err = CDT3_OK;
  if (!opt->keep_hull) {
    for (uint32_t g = 0; !err && g < T->ntets; g++) {
      if (dt_is_dead(T, g) || !dt_is_ghost(T, g) || dt_constraint(T, g, 3)) continue;
      res->removed_exterior += flood(ctx, T, keep, dt_nbr(T, g, 3), 1, 0, stack, &err);
    }
    for (uint32_t h = 0; !err && h < plc->nholes; h++) {
      uint32_t t;
      int i1, i2;
      if (dt_locate(T, plc->hole_xyz + 3 * (size_t)h, DT_NONE, &t, &i1, &i2) == DT_LOC_OUTSIDE) continue;
      res->removed_holes += flood(ctx, T, keep, t, 1, 0, stack, &err);
    }
    int closed = 0;
    if (!err && res->removed_exterior + res->removed_holes == nfinite)
      err = closed_surface(ctx, c->pp, &closed);
    if (!err && closed && res->removed_exterior + res->removed_holes == nfinite)
      /* the hull would be a mesh of some other PLC: refuse */
      return core_error(ctx, CDT3_EFAIL,
                        "%s: the facets form a closed surface, but the recovered subfaces enclose "
                        "no volume (a subface is missing); no mesh written",
                        plc->name[0] ? plc->name : "<plc>");
    if (!err && res->removed_exterior + res->removed_holes == nfinite) {
      /* nothing enclosed: keep the hull rather than return no tets */
      for (uint32_t t = 0; t < T->ntets; t++)
        if (!dt_is_dead(T, t) && !dt_is_ghost(T, t)) keep[t] = 1;
      res->hull = 1;
      core_event_set(ctx, "carve.no_volume", 1);
      core_log(ctx, 0,
               "%s: the facets enclose no volume; keeping the convex hull's tetrahedralization "
               "with the facets as internal constraints",
               plc->name[0] ? plc->name : "<plc>");
    }
  } else {
    res->hull = 1;
  }
  return err;
}

/* The guard: the kept tets must form a CDT (every face between two kept tets
 * that is no subface locally Delaunay). Facet recovery keeps every such face
 * locally Delaunay at each step; a mesh that is no CDT is refused, never
 * written as if it were one. */
static cdt3_status check_cdt(const ct *c, const cv_result *res) {
  cdt3_ctx *ctx = c->ctx;
  ct_witness w;
  uint64_t bad = ct_count_nondelaunay(c, res->keep, &w);
  if (!bad) return CDT3_OK;
  core_event_set(ctx, "carve.non_delaunay_faces", bad);
  uint32_t one = (uint32_t)c->pp->plc->firstnumber;
  return core_error(ctx, CDT3_EFAIL,
                    "%s: facet recovery left %llu interior faces that are not locally Delaunay "
                    "(first: %u-%u-%u); the mesh would not be a constrained Delaunay tetrahedralization",
                    c->pp->plc->name[0] ? c->pp->plc->name : "<plc>", (unsigned long long)bad,
                    w.v[0] + one, w.v[1] + one, w.v[2] + one);
}

cdt3_status cv_carve(const ct *c, const cdt3_options *opt, cv_result *res) {
  cdt3_ctx *ctx = c->ctx;
  dt_tess *T = lookup_T(c);
  const cdt3_plc *plc = c->pp->plc;
  memset(res, 0, sizeof *res);
  ct_vec stack = {0};
  cdt3_status err = domain(c, opt, res, &stack);
  if (!err) err = check_cdt(c, res);
  size_t nt = (size_t)T->ntets + 1;
  uint8_t *keep = res->keep;
  if (!err && plc->nregions) {
    res->attr = core_calloc(ctx, nt, sizeof(double));
    uint8_t *seen = core_calloc(ctx, nt, 1);
    if (!res->attr || !seen) err = CDT3_ENOMEM;
    for (uint32_t t = 0; !err && t < T->ntets; t++) seen[t] = keep[t];
    for (uint32_t r = 0; !err && r < plc->nregions; r++) {
      uint32_t t;
      int i1, i2;
      if (dt_locate(T, plc->region_xyz + 3 * (size_t)r, DT_NONE, &t, &i1, &i2) == DT_LOC_OUTSIDE) continue;
      if (dt_is_ghost(T, t) || seen[t] != 1) continue;
      flood(ctx, T, seen, t, 1, 2, &stack, &err);
      /* the flood leaves its tets marked 2; give them the attribute */
      for (uint32_t u = 0; !err && u < T->ntets; u++)
        if (seen[u] == 2) res->attr[u] = plc->region_attr[r], seen[u] = 3;
    }
    core_free(ctx, seen);
  }
  ct_vec_free(ctx, &stack);
  if (err) {
    cv_result_free(ctx, res);
    return err;
  }
  core_event_set(ctx, "carve.removed_exterior", res->removed_exterior);
  core_event_set(ctx, "carve.removed_holes", res->removed_holes);
  return CDT3_OK;
}
