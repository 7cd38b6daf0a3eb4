/* io_read_mesh.c -- cdt3_mesh_read: a TetGen mesh PREFIX.node and PREFIX.ele,
 * with PREFIX.face and PREFIX.edge when present, back into a cdt3_mesh (for
 * tests and tools). 0- or 1-based as the .node file's first index says; the
 * other files use the same base. The first point attribute, when there is
 * one, is the point kind (0..3; as cdt3 writes it); the first tet attribute
 * the region. Face and edge markers are read; the input facet of a face is not
 * in the files, so face_facet is -1 for every face. Declared counts are
 * bounded by the file size before anything is allocated from them. */
#include "mesh.h"
#include "io_tetgen.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

typedef struct part {
  char *path, *data;
  size_t size;
  io_text t;
  uint32_t count, nattr;
  int markers, present;
} part;

static cdt3_status open_part(cdt3_ctx *ctx, const char *prefix, const char *ext, int optional,
                             part *p) {
  size_t n = strlen(prefix), e = strlen(ext);
  p->path = core_malloc(ctx, n + e + 1);
  if (!p->path) return CDT3_ELIMIT;
  memcpy(p->path, prefix, n);
  memcpy(p->path + n, ext, e + 1);
  if (optional) {
    FILE *f = fopen(p->path, "rb");
    if (!f && errno == ENOENT) return CDT3_OK;
    if (f) fclose(f);
  }
  cdt3_status st = io_load_file(ctx, p->path, &p->data, &p->size);
  if (st) return st;
  p->present = 1;
  io_text_init(&p->t, ctx, p->path, p->data, p->size, '#');
  return CDT3_OK;
}

/* Header "<count> [f0 [f1 [f2]]]" (absent fields keep the caller's defaults
 * in f); then the count must fit the file: each record has at least `tokens`
 * tokens, so at least 2 bytes per token. */
static cdt3_status header(part *p, const char *what, int tokens, int32_t f[3]) {
  io_text *t = &p->t;
  cdt3_status st = io_tg_record(t, "the %s header", what);
  if (!st) st = io_get_count(t, "a count", &p->count);
  for (int k = 0; k < 3 && !st && io_text_inline(t); k++) st = io_get_i32(t, "a header field", &f[k]);
  if (!st && p->count > p->size / (2 * (size_t)tokens))
    st = io_text_error(t, "declares %u %s but the file has only %zu bytes", p->count, what, p->size);
  if (!st) io_text_next_line(t);
  return st;
}

static cdt3_status flag01(part *p, int32_t v, int *out) {
  if (v != 0 && v != 1)
    return io_text_error(&p->t, "the boundary marker flag must be 0 or 1, not %d", (int)v);
  *out = v;
  return CDT3_OK;
}

/* The record's leading index (value ignored, as TetGen does after the first). */
static cdt3_status index_field(io_text *t, int64_t *idx) { return io_get_int(t, "an index", idx); }

static cdt3_status vref(io_text *t, int base, uint32_t n, uint32_t *v) {
  int64_t x;
  cdt3_status st = io_get_int(t, "a vertex index", &x);
  if (st) return st;
  if (x < base || x - base >= n)
    return io_text_error(t, "vertex %lld does not exist (points are %d to %lld)", (long long)x,
                         base, (long long)n - 1 + base);
  *v = (uint32_t)(x - base);
  return CDT3_OK;
}

static cdt3_status read_nodes(part *p, cdt3_mesh *m, int *base) {
  io_text *t = &p->t;
  cdt3_status st = CDT3_OK;
  for (uint32_t i = 0; i < m->npoints && !st; i++) {
    int64_t idx;
    double a;
    if ((st = io_tg_record(t, "point %u of %u", i + 1, m->npoints))) break;
    if ((st = index_field(t, &idx))) break;
    if (i == 0) {
      if (idx != 0 && idx != 1)
        return io_text_error(t, "the first point index is %lld; it must be 0 or 1", (long long)idx);
      *base = (int)idx;
    }
    for (int k = 0; k < 3 && !st; k++) st = io_get_double(t, "a coordinate", &m->xyz[3 * (size_t)i + k]);
    m->kind[i] = 0;
    for (uint32_t k = 0; k < p->nattr && !st; k++) {
      if ((st = io_get_double(t, "a point attribute", &a))) break;
      if (k == 0) {
        if (a != 0 && a != 1 && a != 2 && a != 3)
          st = io_text_error(t, "point kind %g is not 0, 1, 2 or 3", a);
        m->kind[i] = (uint8_t)a;
      }
    }
    m->point_marker[i] = 0;
    if (!st && p->markers) st = io_get_i32(t, "a point boundary marker", &m->point_marker[i]);
    io_text_next_line(t);
  }
  return st;
}

static cdt3_status read_elems(part *p, cdt3_mesh *m, int base) {
  io_text *t = &p->t;
  cdt3_status st = CDT3_OK;
  for (uint32_t i = 0; i < m->ntets && !st; i++) {
    int64_t idx;
    if ((st = io_tg_record(t, "tetrahedron %u of %u", i + 1, m->ntets))) break;
    st = index_field(t, &idx);
    for (int k = 0; k < 4 && !st; k++) st = vref(t, base, m->npoints, &m->tet[4 * (size_t)i + k]);
    for (uint32_t k = 0; k < p->nattr && !st; k++) {
      double a;
      st = io_get_double(t, "a tetrahedron attribute", &a);
      if (k == 0 && m->tet_region) m->tet_region[i] = a;
    }
    io_text_next_line(t);
  }
  return st;
}

/* .face (k = 3) and .edge (k = 2) records: vertices and an optional marker. */
static cdt3_status read_simplices(part *p, uint32_t n, int k, uint32_t *v, int32_t *marker,
                                  int base, uint32_t npoints, const char *what) {
  io_text *t = &p->t;
  cdt3_status st = CDT3_OK;
  for (uint32_t i = 0; i < n && !st; i++) {
    int64_t idx;
    if ((st = io_tg_record(t, "%s %u of %u", what, i + 1, n))) break;
    st = index_field(t, &idx);
    for (int c = 0; c < k && !st; c++) st = vref(t, base, npoints, &v[(size_t)k * i + c]);
    marker[i] = 0;
    if (!st && p->markers) st = io_get_i32(t, "a boundary marker", &marker[i]);
    io_text_next_line(t);
  }
  return st;
}

cdt3_status cdt3_mesh_read(cdt3_ctx *ctx, const char *prefix, cdt3_mesh **out) {
  *out = NULL;
  part node, ele, face, edge;
  memset(&node, 0, sizeof node);
  ele = face = edge = node;
  cdt3_mesh *m = NULL;
  int base = 1;
  cdt3_status st = open_part(ctx, prefix, ".node", 0, &node);
  if (!st) st = open_part(ctx, prefix, ".ele", 0, &ele);
  if (!st) st = open_part(ctx, prefix, ".face", 1, &face);
  if (!st) st = open_part(ctx, prefix, ".edge", 1, &edge);
  int32_t fn[3] = {3, 0, 0}, fe[3] = {4, 0, 0}, ff[3] = {0, 0, 0}, fd[3] = {0, 0, 0};
  if (!st) st = header(&node, "points", 4, fn);
  if (!st && fn[0] != 3) st = io_text_error(&node.t, "dimension is %d; only 3 is supported", (int)fn[0]);
  if (!st && fn[1] < 0) st = io_text_error(&node.t, "negative number of attributes");
  if (!st) st = flag01(&node, fn[2], &node.markers);
  node.nattr = (uint32_t)fn[1];
  if (!st) st = header(&ele, "tetrahedra", 5, fe);
  if (!st && fe[0] != 4)
    st = io_text_error(&ele.t, "%d nodes per tetrahedron; only 4 is supported", (int)fe[0]);
  if (!st && fe[1] < 0) st = io_text_error(&ele.t, "negative number of attributes");
  ele.nattr = (uint32_t)fe[1];
  if (!st && face.present) st = header(&face, "faces", 4, ff);
  if (!st && face.present) st = flag01(&face, ff[0], &face.markers);
  if (!st && edge.present) st = header(&edge, "edges", 3, fd);
  if (!st && edge.present) st = flag01(&edge, fd[0], &edge.markers);
  if (!st) {
    m = mesh_new(ctx, node.count, ele.count, face.present ? face.count : 0,
                 edge.present ? edge.count : 0, ele.nattr > 0);
    if (!m) st = CDT3_ELIMIT;
  }
  if (!st) st = read_nodes(&node, m, &base);
  if (!st) st = io_tg_end(&node.t, "the points");
  if (!st) st = read_elems(&ele, m, base);
  if (!st) st = io_tg_end(&ele.t, "the tetrahedra");
  if (!st && face.present) {
    st = read_simplices(&face, m->nfaces, 3, m->face, m->face_marker, base, m->npoints, "face");
    for (uint32_t i = 0; !st && i < m->nfaces; i++) m->face_facet[i] = -1;
    if (!st) st = io_tg_end(&face.t, "the faces");
  }
  if (!st && edge.present) {
    st = read_simplices(&edge, m->nedges, 2, m->edge, m->edge_marker, base, m->npoints, "edge");
    if (!st) st = io_tg_end(&edge.t, "the edges");
  }
  part *parts[] = {&node, &ele, &face, &edge};
  for (int i = 0; i < 4; i++) {
    core_free(ctx, parts[i]->path);
    core_free(ctx, parts[i]->data);
  }
  if (st) {
    cdt3_mesh_free(m);
    return st;
  }
  *out = m;
  return CDT3_OK;
}
