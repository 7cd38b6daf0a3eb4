/* plc.c -- the PLC container: building, accessors, copy, free. */
#include "plc.h"

#include <math.h>
#include <string.h>

cdt3_status cdt3_plc_new(cdt3_ctx *ctx, cdt3_plc **out) {
  *out = NULL;
  cdt3_plc *p = core_calloc(ctx, 1, sizeof *p);
  if (!p) return CDT3_ELIMIT;
  p->ctx = ctx;
  p->firstnumber = 1;
  p->facet_poly = core_calloc(ctx, 1, sizeof(uint32_t));
  p->facet_hole = core_calloc(ctx, 1, sizeof(uint32_t));
  p->poly_vert = core_calloc(ctx, 1, sizeof(uint32_t));
  p->cap_fpoly = p->cap_polys = 1; /* the leading 0 */
  if (!p->facet_poly || !p->facet_hole || !p->poly_vert || plc_set_name(p, "")) {
    cdt3_plc_free(p);
    return CDT3_ELIMIT;
  }
  *out = p;
  return CDT3_OK;
}

void cdt3_plc_free(cdt3_plc *p) {
  if (!p) return;
  cdt3_ctx *ctx = p->ctx;
  core_free(ctx, p->points_file);
  void *arrays[] = {p->name,       p->xyz,         p->point_marker, p->point_line, p->facet_poly,
                    p->facet_hole, p->facet_marker, p->facet_line,  p->poly_vert,  p->vert,
                    p->fhole_xyz,  p->seg,          p->seg_marker,  p->seg_line,   p->hole_xyz,
                    p->region_xyz, p->region_attr,  p->region_maxvol};
  for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) core_free(ctx, arrays[i]);
  core_free(ctx, p);
}

static char *copy_str(cdt3_ctx *ctx, const char *s) {
  size_t n = strlen(s) + 1;
  char *t = core_malloc(ctx, n);
  if (t) memcpy(t, s, n);
  return t;
}

cdt3_status plc_set_name(cdt3_plc *plc, const char *name) {
  char *s = copy_str(plc->ctx, name);
  if (!s) return CDT3_ELIMIT;
  core_free(plc->ctx, plc->name);
  plc->name = s;
  return CDT3_OK;
}

cdt3_status plc_set_points_file(cdt3_plc *plc, const char *path) {
  char *s = copy_str(plc->ctx, path);
  if (!s) return CDT3_ELIMIT;
  core_free(plc->ctx, plc->points_file);
  plc->points_file = s;
  return CDT3_OK;
}

const char *cdt3_plc_points_file(const cdt3_plc *plc) { return plc->points_file; }

/* Grows the per-point arrays together (the marker and line arrays only once
 * they exist). */
static cdt3_status grow_points(cdt3_plc *p, size_t need) {
  cdt3_ctx *ctx = p->ctx;
  if (need <= p->cap_points) return CDT3_OK;
  size_t cap = p->cap_points, c2 = p->cap_points, c3 = p->cap_points;
  if (core_grow(ctx, (void **)&p->xyz, &cap, need, 3 * sizeof(double)) ||
      (p->point_marker && core_grow(ctx, (void **)&p->point_marker, &c2, cap, sizeof(int32_t))) ||
      (p->point_line && core_grow(ctx, (void **)&p->point_line, &c3, cap, sizeof(uint32_t))))
    return CDT3_ELIMIT;
  p->cap_points = cap;
  return CDT3_OK;
}

/* The per-point array *a (NULL so far: every value 0) made, cap_points
 * entries, all 0. */
static cdt3_status make_point_array(cdt3_plc *p, void **a, size_t size) {
  *a = core_calloc(p->ctx, p->cap_points, size);
  return *a ? CDT3_OK : CDT3_ELIMIT;
}

cdt3_status plc_add_point_line(cdt3_plc *p, const double xyz[3], int marker, uint32_t line,
                               uint32_t *id) {
  if (!isfinite(xyz[0]) || !isfinite(xyz[1]) || !isfinite(xyz[2]))
    return core_error(p->ctx, CDT3_EINPUT, "%s:%u: point %u has a coordinate that is not finite",
                      p->name, line, p->npoints);
  if (p->npoints == UINT32_MAX - 1)
    return core_error(p->ctx, CDT3_ELIMIT, "%s: too many points", p->name);
  if (grow_points(p, (size_t)p->npoints + 1)) return CDT3_ELIMIT;
  if (marker && !p->point_marker && make_point_array(p, (void **)&p->point_marker, sizeof(int32_t)))
    return CDT3_ELIMIT;
  if (line && !p->point_line && make_point_array(p, (void **)&p->point_line, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  memcpy(p->xyz + 3 * (size_t)p->npoints, xyz, 3 * sizeof(double));
  if (p->point_marker) p->point_marker[p->npoints] = marker;
  if (p->point_line) p->point_line[p->npoints] = line;
  if (id) *id = p->npoints;
  p->npoints++;
  return CDT3_OK;
}

cdt3_status cdt3_plc_add_point(cdt3_plc *p, const double xyz[3], int marker, uint32_t *id) {
  return plc_add_point_line(p, xyz, marker, 0, id);
}

cdt3_status plc_add_facet_line(cdt3_plc *p, uint32_t npolys, const uint32_t *sizes,
                               const uint32_t *verts, uint32_t nholes, const double *holes,
                               int marker, uint32_t line, uint32_t *id) {
  cdt3_ctx *ctx = p->ctx;
  size_t nv = 0;
  for (uint32_t i = 0; i < npolys; i++) {
    if (sizes[i] == 0)
      return core_error(ctx, CDT3_EINPUT, "%s:%u: facet %u has a polygon with no vertices",
                        p->name, line, p->nfacets);
    nv += sizes[i];
  }
  for (size_t i = 0; i < nv; i++)
    if (verts[i] >= p->npoints)
      return core_error(ctx, CDT3_EINPUT, "%s:%u: facet %u uses vertex %u, but there are %u points",
                        p->name, line, p->nfacets, verts[i], p->npoints);
  for (uint32_t i = 0; i < 3 * nholes; i++)
    if (!isfinite(holes[i]))
      return core_error(ctx, CDT3_EINPUT, "%s:%u: facet %u has a hole point that is not finite",
                        p->name, line, p->nfacets);
  if ((uint64_t)p->nverts + nv >= UINT32_MAX || (uint64_t)p->npolys + npolys >= UINT32_MAX ||
      (uint64_t)p->nfholes + nholes >= UINT32_MAX || p->nfacets == UINT32_MAX - 1)
    return core_error(ctx, CDT3_ELIMIT, "%s: too many facets or facet vertices", p->name);

  size_t nf = (size_t)p->nfacets + 1, c = p->cap_fpoly, c2 = p->cap_facets;
  if (core_grow(ctx, (void **)&p->facet_poly, &c, nf + 1, sizeof(uint32_t)) ||
      core_grow(ctx, (void **)&p->facet_hole, &p->cap_fpoly, nf + 1, sizeof(uint32_t)) ||
      core_grow(ctx, (void **)&p->facet_marker, &c2, nf, sizeof(int32_t)) ||
      core_grow(ctx, (void **)&p->facet_line, &p->cap_facets, nf, sizeof(uint32_t)) ||
      core_grow(ctx, (void **)&p->poly_vert, &p->cap_polys, (size_t)p->npolys + npolys + 1,
                sizeof(uint32_t)))
    return CDT3_ELIMIT;
  if (core_grow(ctx, (void **)&p->vert, &p->cap_verts, (size_t)p->nverts + nv, sizeof(uint32_t)) ||
      core_grow(ctx, (void **)&p->fhole_xyz, &p->cap_fholes, (size_t)p->nfholes + nholes,
                3 * sizeof(double)))
    return CDT3_ELIMIT;

  if (nv) memcpy(p->vert + p->nverts, verts, nv * sizeof(uint32_t)); /* a facet may come empty */
  for (uint32_t i = 0; i < npolys; i++)
    p->poly_vert[p->npolys + i + 1] = p->poly_vert[p->npolys + i] + sizes[i];
  if (nholes) memcpy(p->fhole_xyz + 3 * (size_t)p->nfholes, holes, 3 * nholes * sizeof(double));
  p->nverts += (uint32_t)nv;
  p->npolys += npolys;
  p->nfholes += nholes;
  p->facet_poly[p->nfacets + 1] = p->npolys;
  p->facet_hole[p->nfacets + 1] = p->nfholes;
  p->facet_marker[p->nfacets] = marker;
  p->facet_line[p->nfacets] = line;
  if (id) *id = p->nfacets;
  p->nfacets++;
  return CDT3_OK;
}

cdt3_status cdt3_plc_add_facet(cdt3_plc *p, uint32_t npolys, const uint32_t *sizes,
                               const uint32_t *verts, uint32_t nholes, const double *holes,
                               int marker, uint32_t *id) {
  return plc_add_facet_line(p, npolys, sizes, verts, nholes, holes, marker, 0, id);
}

cdt3_status plc_add_segment_line(cdt3_plc *p, uint32_t a, uint32_t b, int marker, uint32_t line) {
  cdt3_ctx *ctx = p->ctx;
  if (a >= p->npoints || b >= p->npoints)
    return core_error(ctx, CDT3_EINPUT, "%s:%u: segment uses vertex %u, but there are %u points",
                      p->name, line, a >= p->npoints ? a : b, p->npoints);
  size_t need = (size_t)p->nsegments + 1, c1 = p->cap_segments, c2 = c1, c3 = c1;
  if (core_grow(ctx, (void **)&p->seg, &c1, need, 2 * sizeof(uint32_t)) ||
      core_grow(ctx, (void **)&p->seg_marker, &c2, need, sizeof(int32_t)) ||
      core_grow(ctx, (void **)&p->seg_line, &c3, need, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  p->cap_segments = c1; /* the three grow in step */
  p->seg[2 * (size_t)p->nsegments] = a;
  p->seg[2 * (size_t)p->nsegments + 1] = b;
  p->seg_marker[p->nsegments] = marker;
  p->seg_line[p->nsegments] = line;
  p->nsegments++;
  return CDT3_OK;
}

cdt3_status cdt3_plc_add_segment(cdt3_plc *p, uint32_t a, uint32_t b, int marker) {
  return plc_add_segment_line(p, a, b, marker, 0);
}

cdt3_status cdt3_plc_add_hole(cdt3_plc *p, const double xyz[3]) {
  if (!isfinite(xyz[0]) || !isfinite(xyz[1]) || !isfinite(xyz[2]))
    return core_error(p->ctx, CDT3_EINPUT, "%s: hole point is not finite", p->name);
  if (core_grow(p->ctx, (void **)&p->hole_xyz, &p->cap_holes, (size_t)p->nholes + 1,
                3 * sizeof(double)))
    return CDT3_ELIMIT;
  memcpy(p->hole_xyz + 3 * (size_t)p->nholes, xyz, 3 * sizeof(double));
  p->nholes++;
  return CDT3_OK;
}

cdt3_status cdt3_plc_add_region(cdt3_plc *p, const double xyz[3], double attribute,
                                double max_volume) {
  cdt3_ctx *ctx = p->ctx;
  if (!isfinite(xyz[0]) || !isfinite(xyz[1]) || !isfinite(xyz[2]) || !isfinite(attribute) ||
      isnan(max_volume))
    return core_error(ctx, CDT3_EINPUT, "%s: region point or attribute is not finite", p->name);
  size_t need = (size_t)p->nregions + 1, c1 = p->cap_regions, c2 = c1, c3 = c1;
  if (core_grow(ctx, (void **)&p->region_xyz, &c1, need, 3 * sizeof(double)) ||
      core_grow(ctx, (void **)&p->region_attr, &c2, need, sizeof(double)) ||
      core_grow(ctx, (void **)&p->region_maxvol, &c3, need, sizeof(double)))
    return CDT3_ELIMIT;
  p->cap_regions = c1; /* the three grow in step */
  memcpy(p->region_xyz + 3 * (size_t)p->nregions, xyz, 3 * sizeof(double));
  p->region_attr[p->nregions] = attribute;
  p->region_maxvol[p->nregions] = max_volume;
  p->nregions++;
  return CDT3_OK;
}

uint32_t cdt3_plc_npoints(const cdt3_plc *p) { return p->npoints; }
const double *cdt3_plc_points(const cdt3_plc *p) { return p->xyz; }
uint32_t cdt3_plc_nfacets(const cdt3_plc *p) { return p->nfacets; }
uint32_t cdt3_plc_nsegments(const cdt3_plc *p) { return p->nsegments; }
const int32_t *cdt3_plc_point_markers(const cdt3_plc *p) { return p->point_marker; }
uint32_t cdt3_plc_facet_npolygons(const cdt3_plc *p, uint32_t f) { return plc_facet_npolys(p, f); }
int32_t cdt3_plc_facet_marker(const cdt3_plc *p, uint32_t f) { return p->facet_marker[f]; }
uint32_t cdt3_plc_facet_nholes(const cdt3_plc *p, uint32_t f) {
  return p->facet_hole[f + 1] - p->facet_hole[f];
}
const double *cdt3_plc_facet_holes(const cdt3_plc *p, uint32_t f) {
  return p->fhole_xyz + 3 * (size_t)p->facet_hole[f];
}
const uint32_t *cdt3_plc_facet_polygon(const cdt3_plc *p, uint32_t f, uint32_t i, uint32_t *n) {
  uint32_t poly = p->facet_poly[f] + i;
  *n = plc_poly_nverts(p, poly);
  return plc_poly_verts(p, poly);
}
void cdt3_plc_segment(const cdt3_plc *p, uint32_t s, uint32_t *a, uint32_t *b, int32_t *marker) {
  *a = p->seg[2 * (size_t)s];
  *b = p->seg[2 * (size_t)s + 1];
  if (marker) *marker = p->seg_marker[s];
}
uint32_t cdt3_plc_nholes(const cdt3_plc *p) { return p->nholes; }
const double *cdt3_plc_holes(const cdt3_plc *p) { return p->hole_xyz; }
uint32_t cdt3_plc_nregions(const cdt3_plc *p) { return p->nregions; }
const double *cdt3_plc_region(const cdt3_plc *p, uint32_t r, double *attribute,
                              double *max_volume) {
  if (attribute) *attribute = p->region_attr[r];
  if (max_volume) *max_volume = p->region_maxvol[r];
  return p->region_xyz + 3 * (size_t)r;
}

cdt3_status plc_clone(const cdt3_plc *src, cdt3_plc **out) {
  cdt3_plc *p;
  cdt3_status st = cdt3_plc_new(src->ctx, &p);
  if (st) return st;
  st = plc_set_name(p, src->name);
  if (!st && src->points_file) st = plc_set_points_file(p, src->points_file);
  p->firstnumber = src->firstnumber;
  for (uint32_t i = 0; !st && i < src->npoints; i++)
    st = plc_add_point_line(p, src->xyz + 3 * (size_t)i, plc_point_marker(src, i), plc_point_line(src, i),
                            NULL);
  uint32_t *sizes = NULL;
  size_t cap = 0;
  for (uint32_t f = 0; !st && f < src->nfacets; f++) {
    uint32_t p0 = src->facet_poly[f], np = plc_facet_npolys(src, f);
    st = core_grow(src->ctx, (void **)&sizes, &cap, np ? np : 1, sizeof(uint32_t));
    for (uint32_t i = 0; !st && i < np; i++) sizes[i] = plc_poly_nverts(src, p0 + i);
    if (!st)
      st = plc_add_facet_line(p, np, sizes, src->vert + src->poly_vert[p0],
                              src->facet_hole[f + 1] - src->facet_hole[f],
                              src->fhole_xyz + 3 * (size_t)src->facet_hole[f], src->facet_marker[f],
                              src->facet_line[f], NULL);
  }
  core_free(src->ctx, sizes);
  for (uint32_t s = 0; !st && s < src->nsegments; s++)
    st = plc_add_segment_line(p, src->seg[2 * s], src->seg[2 * s + 1], src->seg_marker[s],
                              src->seg_line[s]);
  for (uint32_t h = 0; !st && h < src->nholes; h++) st = cdt3_plc_add_hole(p, src->hole_xyz + 3 * h);
  for (uint32_t r = 0; !st && r < src->nregions; r++)
    st = cdt3_plc_add_region(p, src->region_xyz + 3 * r, src->region_attr[r],
                             src->region_maxvol[r]);
  if (st) {
    cdt3_plc_free(p);
    return st;
  }
  *out = p;
  return CDT3_OK;
}
