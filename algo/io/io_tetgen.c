/* io_tetgen.c -- point, hole and region sections of TetGen files. */
#include "io_tetgen.h"

#include <stdarg.h>
#include <stdio.h>

cdt3_status io_tg_record(io_text *t, const char *fmt, ...) {
  if (io_text_skip_blank(t)) return CDT3_OK;
  char what[256];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  return io_text_error(t, "unexpected end of file: expected %s", what);
}

/* Reads an optional 0/1 flag: absent means 0. */
static cdt3_status flag(io_text *t, const char *what, int *out) {
  int32_t v = 0;
  if (io_text_inline(t)) {
    cdt3_status st = io_get_i32(t, what, &v);
    if (st) return st;
    if (v != 0 && v != 1) return io_text_error(t, "%s must be 0 or 1, not %d", what, (int)v);
  }
  *out = v;
  return CDT3_OK;
}

cdt3_status io_tg_point_header(io_text *t, uint32_t *n, uint32_t *nattr, int *markers) {
  cdt3_status st = io_get_count(t, "the number of points", n);
  int32_t dim = 3;
  *nattr = 0;
  *markers = 0;
  if (!st && io_text_inline(t)) {
    st = io_get_i32(t, "the dimension", &dim);
    if (!st && dim != 3) return io_text_error(t, "dimension is %d; only 3 is supported", (int)dim);
  }
  if (!st && io_text_inline(t)) st = io_get_count(t, "the number of point attributes", nattr);
  if (!st) st = flag(t, "the point boundary marker flag", markers);
  return st;
}

cdt3_status io_tg_points(io_text *t, cdt3_plc *plc, uint32_t n, uint32_t nattr, int markers) {
  for (uint32_t i = 0; i < n; i++) {
    cdt3_status st = io_tg_record(t, "point %u of %u", i + 1, n);
    if (st) return st;
    uint32_t line = t->line;
    int64_t idx;
    if ((st = io_get_int(t, "a point index", &idx))) return st;
    if (i == 0) {
      if (idx != 0 && idx != 1)
        return io_text_error(t, "the first point index is %lld; it must be 0 or 1", (long long)idx);
      plc->firstnumber = (int)idx;
    } /* later indices are not checked: points are positional, as in TetGen
       * (corpus files such as L.smesh restart their numbering) */
    double xyz[3];
    static const char *const coord[3] = {"an x coordinate", "a y coordinate", "a z coordinate"};
    for (int k = 0; k < 3; k++)
      if ((st = io_get_double(t, coord[k], &xyz[k]))) return st;
    /* Attributes are checked but not kept: cdt3_plc has no place for them. */
    for (uint32_t a = 0; a < nattr && io_text_inline(t); a++) {
      double attr;
      if ((st = io_get_double(t, "a point attribute", &attr))) return st;
    }
    int32_t marker = 0;
    if (markers && io_text_inline(t) && (st = io_get_i32(t, "a point boundary marker", &marker)))
      return st;
    if ((st = plc_add_point_line(plc, xyz, marker, line, NULL))) return st;
    io_text_next_line(t);
  }
  return CDT3_OK;
}

cdt3_status io_tg_load_node(io_text *t, const char *node_path, cdt3_plc *plc) {
  if (!node_path)
    return io_text_error(t, "the point count is 0, so this file needs the .node file, which "
                            "is not available here");
  char *data;
  size_t size;
  cdt3_status st = io_load_file(t->ctx, node_path, &data, &size);
  if (st) {
    char why[CORE_ERRLEN];
    snprintf(why, sizeof why, "%s", cdt3_ctx_error(t->ctx));
    return io_text_error(t, "the point count is 0, so the points come from the .node file: %s",
                         why);
  }
  io_text nt;
  io_text_init(&nt, t->ctx, node_path, data, size, '#');
  uint32_t n, nattr;
  int markers;
  st = io_tg_record(&nt, "the point list header");
  if (!st) st = io_tg_point_header(&nt, &n, &nattr, &markers);
  if (!st) {
    io_text_next_line(&nt);
    st = io_tg_points(&nt, plc, n, nattr, markers);
  }
  if (!st) st = io_tg_end(&nt, "the point list");
  if (!st) st = plc_set_points_file(plc, node_path);
  core_free(t->ctx, data);
  return st;
}

cdt3_status io_tg_point_section(io_text *t, cdt3_plc *plc, const char *node_path) {
  uint32_t n, nattr;
  int markers;
  cdt3_status st = io_tg_record(t, "the point list header");
  if (!st) st = io_tg_point_header(t, &n, &nattr, &markers);
  if (st) return st;
  if (n == 0) {
    st = io_tg_load_node(t, node_path, plc);
    io_text_next_line(t);
    return st;
  }
  io_text_next_line(t);
  return io_tg_points(t, plc, n, nattr, markers);
}

cdt3_status io_tg_vertex(io_text *t, const cdt3_plc *plc, const char *what, uint32_t *v) {
  int64_t idx;
  cdt3_status st = io_get_int(t, what, &idx);
  if (st) return st;
  int64_t lo = plc->firstnumber, hi = lo + (int64_t)plc->npoints - 1;
  if (idx < lo || idx > hi) {
    if (plc->npoints == 0) return io_text_error(t, "vertex %lld does not exist: there are no points", (long long)idx);
    return io_text_error(t, "vertex %lld does not exist (points are numbered %lld to %lld)",
                         (long long)idx, (long long)lo, (long long)hi);
  }
  *v = (uint32_t)(idx - lo);
  return CDT3_OK;
}

cdt3_status io_tg_check_polygon(io_text *t, const cdt3_plc *plc, const uint32_t *v, uint32_t n,
                                uint32_t line) {
  for (uint32_t k = 0; n >= 2 && k < n; k++)
    if (v[k] == v[(k + 1) % n])
      return io_text_error_at(t, line, "polygon repeats vertex %lld on consecutive corners",
                              (long long)v[k] + plc->firstnumber);
  return CDT3_OK;
}

/* "<index> x y z" (hole) and the same plus attribute and maximum volume. */
static cdt3_status point_record(io_text *t, const char *what, double xyz[3]) {
  int64_t idx;
  cdt3_status st = io_get_int(t, what, &idx);
  for (int k = 0; !st && k < 3; k++) st = io_get_double(t, "a coordinate", &xyz[k]);
  return st;
}

cdt3_status io_tg_holes(io_text *t, cdt3_plc *plc) {
  if (!io_text_skip_blank(t)) return CDT3_OK;
  uint32_t n;
  cdt3_status st = io_get_count(t, "the number of holes", &n);
  if (st) return st;
  io_text_next_line(t);
  for (uint32_t i = 0; i < n; i++) {
    double xyz[3];
    if ((st = io_tg_record(t, "hole %u of %u", i + 1, n))) return st;
    if ((st = point_record(t, "a hole index", xyz))) return st;
    if ((st = cdt3_plc_add_hole(plc, xyz))) return st;
    io_text_next_line(t);
  }
  return CDT3_OK;
}

cdt3_status io_tg_regions(io_text *t, cdt3_plc *plc) {
  if (!io_text_skip_blank(t)) return CDT3_OK;
  uint32_t n;
  cdt3_status st = io_get_count(t, "the number of regions", &n);
  if (st) return st;
  io_text_next_line(t);
  for (uint32_t i = 0; i < n; i++) {
    double xyz[3], attr = 0, maxvol = 0;
    if ((st = io_tg_record(t, "region %u of %u", i + 1, n))) return st;
    if ((st = point_record(t, "a region index", xyz))) return st;
    if (io_text_inline(t) && (st = io_get_double(t, "a region attribute", &attr))) return st;
    if (io_text_inline(t) && (st = io_get_double(t, "a region volume constraint", &maxvol)))
      return st;
    if ((st = cdt3_plc_add_region(plc, xyz, attr, maxvol))) return st;
    io_text_next_line(t);
  }
  return CDT3_OK;
}

cdt3_status io_tg_end(io_text *t, const char *after) {
  if (!io_text_skip_blank(t)) return CDT3_OK;
  const char *s;
  size_t n;
  char show[48];
  io_text_token(t, &s, &n);
  io_show(s, n, show, sizeof show);
  return io_text_error(t, "unexpected '%s' after %s (wrong counts?)", show, after);
}
