/* io_write_plc.c -- PLC writers: TetGen .poly/.smesh/.node and OFF. Every
 * coordinate is printed with %.17g, which strtod reads back bit-identically;
 * files are written atomically (fileio_write_atomic). */
#include "fileio.h"
#include "io.h"

#include <stdio.h>

typedef struct plc_job {
  const cdt3_plc *plc;
  int base; /* index base of the written file */
} plc_job;

static int base_of(const cdt3_plc *plc) { return plc->firstnumber == 0 ? 0 : 1; }

static int any_nonzero(const int32_t *a, uint32_t n) { /* a NULL: all 0 */
  if (!a) return 0;
  for (uint32_t i = 0; i < n; i++)
    if (a[i]) return 1;
  return 0;
}

static void put_xyz(FILE *f, const double *x) { fprintf(f, "%.17g %.17g %.17g", x[0], x[1], x[2]); }

static void put_points(FILE *f, const cdt3_plc *plc, int base) {
  int markers = any_nonzero(plc->point_marker, plc->npoints);
  fprintf(f, "# points\n%u 3 0 %d\n", plc->npoints, markers);
  for (uint32_t i = 0; i < plc->npoints; i++) {
    fprintf(f, "%lld ", (long long)i + base);
    put_xyz(f, plc->xyz + 3 * (size_t)i);
    if (markers) fprintf(f, " %d", (int)plc->point_marker[i]);
    fputc('\n', f);
  }
}

static int facet_markers(const cdt3_plc *plc) {
  return any_nonzero(plc->facet_marker, plc->nfacets) ||
         any_nonzero(plc->seg_marker, plc->nsegments);
}

static void put_polygon(FILE *f, const cdt3_plc *plc, uint32_t p, int base) {
  uint32_t n = plc_poly_nverts(plc, p);
  const uint32_t *v = plc_poly_verts(plc, p);
  fprintf(f, "%u", n);
  for (uint32_t k = 0; k < n; k++) fprintf(f, " %lld", (long long)v[k] + base);
}

static void put_holes_regions(FILE *f, const cdt3_plc *plc, int base) {
  fprintf(f, "# volume holes\n%u\n", plc->nholes);
  for (uint32_t h = 0; h < plc->nholes; h++) {
    fprintf(f, "%lld ", (long long)h + base);
    put_xyz(f, plc->hole_xyz + 3 * (size_t)h);
    fputc('\n', f);
  }
  fprintf(f, "# regions\n%u\n", plc->nregions);
  for (uint32_t r = 0; r < plc->nregions; r++) {
    fprintf(f, "%lld ", (long long)r + base);
    put_xyz(f, plc->region_xyz + 3 * (size_t)r);
    fprintf(f, " %.17g %.17g\n", plc->region_attr[r], plc->region_maxvol[r]);
  }
}

static int body_poly(FILE *f, void *arg) {
  const plc_job *j = arg;
  const cdt3_plc *plc = j->plc;
  fprintf(f, "# cdt3 .poly: %u points, %u facets, %u segments\n", plc->npoints, plc->nfacets,
          plc->nsegments);
  put_points(f, plc, j->base);
  int markers = facet_markers(plc);
  fprintf(f, "# facets\n%u %d\n", plc->nfacets + plc->nsegments, markers);
  for (uint32_t fi = 0; fi < plc->nfacets; fi++) {
    uint32_t h0 = plc->facet_hole[fi], nh = plc->facet_hole[fi + 1] - h0;
    fprintf(f, "%u %u", plc_facet_npolys(plc, fi), nh);
    if (markers) fprintf(f, " %d", (int)plc->facet_marker[fi]);
    fputc('\n', f);
    for (uint32_t p = plc->facet_poly[fi]; p < plc->facet_poly[fi + 1]; p++) {
      put_polygon(f, plc, p, j->base);
      fputc('\n', f);
    }
    for (uint32_t h = 0; h < nh; h++) {
      fprintf(f, "%lld ", (long long)h + j->base);
      put_xyz(f, plc->fhole_xyz + 3 * (size_t)(h0 + h));
      fputc('\n', f);
    }
  }
  /* An explicit segment is a facet made of one 2-corner polygon. */
  for (uint32_t s = 0; s < plc->nsegments; s++) {
    fprintf(f, markers ? "1 0 %d\n" : "1 0\n", (int)plc->seg_marker[s]);
    fprintf(f, "2 %lld %lld\n", (long long)plc->seg[2 * (size_t)s] + j->base,
            (long long)plc->seg[2 * (size_t)s + 1] + j->base);
  }
  put_holes_regions(f, plc, j->base);
  return 0;
}

static int body_smesh(FILE *f, void *arg) {
  const plc_job *j = arg;
  const cdt3_plc *plc = j->plc;
  fprintf(f, "# cdt3 .smesh: %u points, %u facets, %u segments\n", plc->npoints, plc->nfacets,
          plc->nsegments);
  put_points(f, plc, j->base);
  int markers = facet_markers(plc);
  fprintf(f, "# facets\n%u %d\n", plc->nfacets + plc->nsegments, markers);
  for (uint32_t fi = 0; fi < plc->nfacets; fi++) {
    put_polygon(f, plc, plc->facet_poly[fi], j->base);
    if (markers) fprintf(f, " %d", (int)plc->facet_marker[fi]);
    fputc('\n', f);
  }
  for (uint32_t s = 0; s < plc->nsegments; s++) {
    fprintf(f, "2 %lld %lld", (long long)plc->seg[2 * (size_t)s] + j->base,
            (long long)plc->seg[2 * (size_t)s + 1] + j->base);
    if (markers) fprintf(f, " %d", (int)plc->seg_marker[s]);
    fputc('\n', f);
  }
  put_holes_regions(f, plc, j->base);
  return 0;
}

static int body_off(FILE *f, void *arg) {
  const plc_job *j = arg;
  const cdt3_plc *plc = j->plc;
  fprintf(f, "OFF\n%u %u 0\n", plc->npoints, plc->nfacets);
  for (uint32_t i = 0; i < plc->npoints; i++) {
    put_xyz(f, plc->xyz + 3 * (size_t)i);
    fputc('\n', f);
  }
  for (uint32_t fi = 0; fi < plc->nfacets; fi++) {
    put_polygon(f, plc, plc->facet_poly[fi], 0);
    fputc('\n', f);
  }
  return 0;
}

static int body_node(FILE *f, void *arg) {
  const plc_job *j = arg;
  put_points(f, j->plc, j->base);
  return 0;
}

/* The first facet that is not one polygon without hole points, and with at
 * least min_corners corners; UINT32_MAX when every facet is. */
static uint32_t first_misfit(const cdt3_plc *plc, uint32_t min_corners) {
  for (uint32_t fi = 0; fi < plc->nfacets; fi++)
    if (plc_facet_npolys(plc, fi) != 1 || plc->facet_hole[fi + 1] != plc->facet_hole[fi] ||
        plc_poly_nverts(plc, plc->facet_poly[fi]) < min_corners)
      return fi;
  return UINT32_MAX;
}

static cdt3_status misfit(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path, uint32_t fi,
                          const char *fmt) {
  return core_error(ctx, CDT3_EUSAGE,
                    "%s: cannot write as %s: facet %u has %u polygons, %u hole points and %u "
                    "corners in its first polygon (%s holds one polygon of %s corners per "
                    "facet and no hole points; write .poly)",
                    path, fmt, fi, plc_facet_npolys(plc, fi),
                    plc->facet_hole[fi + 1] - plc->facet_hole[fi],
                    plc_facet_npolys(plc, fi) ? plc_poly_nverts(plc, plc->facet_poly[fi]) : 0, fmt,
                    fmt[1] == 'o' ? "3 or more" : "1 or more");
}

cdt3_status io_write_poly(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path) {
  plc_job j = {plc, base_of(plc)};
  return fileio_write_atomic(ctx, path, body_poly, &j);
}

cdt3_status io_write_smesh(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path) {
  uint32_t fi = first_misfit(plc, 1);
  if (fi != UINT32_MAX) return misfit(ctx, plc, path, fi, ".smesh");
  plc_job j = {plc, base_of(plc)};
  return fileio_write_atomic(ctx, path, body_smesh, &j);
}

cdt3_status io_write_off(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path) {
  uint32_t fi = first_misfit(plc, 3);
  if (fi != UINT32_MAX) return misfit(ctx, plc, path, fi, ".off");
  if (plc->nsegments)
    return core_error(ctx, CDT3_EUSAGE,
                      "%s: cannot write as .off: the PLC has %u explicit segments (write .poly)",
                      path, plc->nsegments);
  if (plc->nholes || plc->nregions || any_nonzero(plc->point_marker, plc->npoints) ||
      any_nonzero(plc->facet_marker, plc->nfacets))
    core_log(ctx, 0, "%s: .off keeps no markers, volume holes or regions; they are dropped",
             path);
  plc_job j = {plc, 0};
  return fileio_write_atomic(ctx, path, body_off, &j);
}

cdt3_status io_write_node(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path) {
  if (plc->nfacets || plc->nsegments || plc->nholes || plc->nregions)
    core_log(ctx, 1, "%s: .node holds the points only; facets, segments, holes and regions "
                     "are not written", path);
  plc_job j = {plc, base_of(plc)};
  return fileio_write_atomic(ctx, path, body_node, &j);
}
