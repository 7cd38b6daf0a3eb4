/* io_stl.c -- STL reader, ASCII and binary. Binary is recognised by its size,
 * 84 + 50 n bytes for the n triangles its header declares, even when the file
 * starts with "solid" (many exporters write that into binary headers); other
 * files starting with "solid" are ASCII. STL has no shared vertices, so
 * vertices with equal coordinates are merged into one point (a hash on the
 * coordinate bits, -0 taken as +0; the first occurrence is kept). Each
 * triangle (ASCII: each outer loop of 3 or more vertices) is one facet; a
 * triangle that uses a point twice after merging is an input error. */
#include "io.h"
#include "io_text.h"

#include <math.h>
#include <string.h>

/* ---- the merging table: open addressing over point ids, UINT32_MAX empty. */
typedef struct vhash {
  uint32_t *slot;
  size_t cap; /* power of two */
} vhash;

static uint64_t key_bits(double x) {
  if (x == 0) x = 0; /* -0 -> +0 */
  uint64_t b;
  memcpy(&b, &x, sizeof b);
  return b;
}

static uint64_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= UINT64_C(0xff51afd7ed558ccd);
  h ^= h >> 33;
  h *= UINT64_C(0xc4ceb9fe1a85ec53);
  h ^= h >> 33;
  return h;
}

static size_t hash_xyz(const double *x) {
  return (size_t)mix(key_bits(x[0]) ^ mix(key_bits(x[1]) ^ mix(key_bits(x[2]))));
}

static cdt3_status vhash_grow(cdt3_ctx *ctx, vhash *h, const cdt3_plc *plc) {
  size_t cap = h->cap ? 2 * h->cap : 1024;
  uint32_t *s = core_calloc(ctx, cap, sizeof *s);
  if (!s) return CDT3_ELIMIT;
  memset(s, 0xff, cap * sizeof *s);
  for (uint32_t i = 0; i < plc->npoints; i++) {
    size_t k = hash_xyz(plc->xyz + 3 * (size_t)i) & (cap - 1);
    while (s[k] != UINT32_MAX) k = (k + 1) & (cap - 1);
    s[k] = i;
  }
  core_free(ctx, h->slot);
  h->slot = s;
  h->cap = cap;
  return CDT3_OK;
}

/* The point with coordinates x, added when new. */
static cdt3_status vertex(cdt3_plc *plc, vhash *h, const double *x, uint32_t line, uint32_t *id) {
  cdt3_status st;
  if (2 * ((size_t)plc->npoints + 1) > h->cap && (st = vhash_grow(plc->ctx, h, plc))) return st;
  size_t k = hash_xyz(x) & (h->cap - 1);
  for (; h->slot[k] != UINT32_MAX; k = (k + 1) & (h->cap - 1)) {
    const double *y = plc->xyz + 3 * (size_t)h->slot[k];
    if (x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) {
      *id = h->slot[k];
      return CDT3_OK;
    }
  }
  if ((st = plc_add_point_line(plc, x, 0, line, id))) return st;
  h->slot[k] = *id;
  return CDT3_OK;
}

/* ---- ASCII */

static int lower(int c) { return (c >= 'A' && c <= 'Z') ? c - 'A' + 'a' : c; }

static int is_word(const char *s, size_t n, const char *w) {
  size_t k = strlen(w);
  if (n != k) return 0;
  for (size_t i = 0; i < n; i++)
    if (lower((unsigned char)s[i]) != w[i]) return 0;
  return 1;
}

static cdt3_status expect(io_text *t, const char *w) {
  const char *s;
  size_t n;
  char show[48];
  if (!io_text_token(t, &s, &n)) return io_text_error(t, "unexpected end of file: expected '%s'", w);
  if (is_word(s, n, w)) return CDT3_OK;
  io_show(s, n, show, sizeof show);
  return io_text_error(t, "expected '%s', found '%s'", w, show);
}

static cdt3_status read_ascii(io_text *t, cdt3_plc *plc, vhash *h) {
  cdt3_ctx *ctx = t->ctx;
  const char *s;
  size_t n;
  char show[48];
  io_u32v verts = {0}, scratch = {0};
  cdt3_status st = CDT3_OK;
  t->cross = 1;
  int in_solid = 0;
  while (!st && io_text_token(t, &s, &n)) {
    if (!in_solid) {
      if (!is_word(s, n, "solid")) {
        io_show(s, n, show, sizeof show);
        st = io_text_error(t, "expected 'solid', found '%s'", show);
        break;
      }
      in_solid = 1;
      io_text_next_line(t); /* the solid's name */
      continue;
    }
    if (is_word(s, n, "endsolid")) {
      in_solid = 0;
      io_text_next_line(t);
      continue;
    }
    if (!is_word(s, n, "facet")) {
      io_show(s, n, show, sizeof show);
      st = io_text_error(t, "expected 'facet' or 'endsolid', found '%s'", show);
      break;
    }
    uint32_t line = t->tok_line;
    double normal;
    st = expect(t, "normal");
    for (int k = 0; k < 3 && !st; k++) {
      /* normals are not used; some exporters write nan for degenerate ones */
      const char *ns;
      size_t nn;
      if (!io_text_token(t, &ns, &nn) || io_parse_double(ns, nn, &normal))
        st = io_text_error(t, "expected a normal component");
    }
    if (!st) st = expect(t, "outer");
    if (!st) st = expect(t, "loop");
    verts.n = 0;
    while (!st) {
      if (!io_text_token(t, &s, &n)) {
        st = io_text_error(t, "unexpected end of file: expected 'vertex' or 'endloop'");
        break;
      }
      if (is_word(s, n, "endloop")) break;
      if (!is_word(s, n, "vertex")) {
        io_show(s, n, show, sizeof show);
        st = io_text_error(t, "expected 'vertex' or 'endloop', found '%s'", show);
        break;
      }
      uint32_t vline = t->tok_line, id = 0;
      double x[3];
      for (int k = 0; k < 3 && !st; k++) st = io_get_double(t, "a vertex coordinate", &x[k]);
      if (!st) st = vertex(plc, h, x, vline, &id);
      if (!st) st = io_u32v_push(ctx, &verts, id);
    }
    if (!st) st = expect(t, "endfacet");
    uint32_t nc = (uint32_t)verts.n, dup;
    if (!st && nc < 3) st = io_text_error_at(t, line, "facet has %u vertices; at least 3 needed", nc);
    if (!st) {
      int r = io_has_repeat(ctx, verts.a, verts.n, &scratch, &dup);
      if (r < 0) st = CDT3_ELIMIT;
      if (r > 0)
        st = io_text_error_at(t, line, "facet uses the point at line %u twice (degenerate facet)",
                              plc_point_line(plc, dup));
    }
    if (!st) st = plc_add_facet_line(plc, 1, &nc, verts.a, 0, NULL, 0, line, NULL);
  }
  if (!st && in_solid) st = io_text_error(t, "unexpected end of file: expected 'endsolid'");
  io_u32v_free(ctx, &verts);
  io_u32v_free(ctx, &scratch);
  return st;
}

/* ---- binary */

static double load_f32(const unsigned char *p) {
  uint32_t b = io_load_u32(p, 0);
  float f;
  memcpy(&f, &b, sizeof f);
  return (double)f;
}

static cdt3_status read_binary(cdt3_ctx *ctx, const char *name, const unsigned char *d,
                               size_t size, cdt3_plc *plc, vhash *h) {
  uint32_t n = io_load_u32(d + 80, 0);
  (void)size; /* the caller checked size == 84 + 50 n */
  for (uint32_t i = 0; i < n; i++) {
    size_t off = 84 + 50 * (size_t)i;
    uint32_t v[3];
    for (int c = 0; c < 3; c++) {
      double x[3];
      for (int k = 0; k < 3; k++) {
        x[k] = load_f32(d + off + 12 + 12 * c + 4 * k);
        if (!isfinite(x[k]))
          return io_error_offset(ctx, name, off + 12 + 12 * c + 4 * k,
                                 "triangle %u has a coordinate that is not finite", i);
      }
      cdt3_status st = vertex(plc, h, x, 0, &v[c]);
      if (st) return st;
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      return io_error_offset(ctx, name, off, "triangle %u has two equal vertices (degenerate)", i);
    uint32_t three = 3;
    cdt3_status st = plc_add_facet_line(plc, 1, &three, v, 0, NULL, 0, 0, NULL);
    if (st) return st;
  }
  return CDT3_OK;
}

static int starts_with_solid(const unsigned char *d, size_t size) {
  size_t i = 0;
  while (i < size && (d[i] == ' ' || d[i] == '\t' || d[i] == '\r' || d[i] == '\n')) i++;
  if (size - i < 5) return 0;
  for (int k = 0; k < 5; k++)
    if (lower(d[i + k]) != "solid"[k]) return 0;
  return 1;
}

cdt3_status io_read_stl(cdt3_ctx *ctx, const char *name, const unsigned char *data, size_t size,
                        cdt3_plc **out) {
  *out = NULL;
  cdt3_plc *plc;
  cdt3_status st = cdt3_plc_new(ctx, &plc);
  if (st) return st;
  vhash h = {NULL, 0};
  st = plc_set_name(plc, name);
  plc->firstnumber = 1;
  int binary = size >= 84 && 84 + 50 * (uint64_t)io_load_u32(data + 80, 0) == size;
  if (st) {
  } else if (binary) {
    st = read_binary(ctx, name, data, size, plc, &h);
  } else if (starts_with_solid(data, size)) {
    io_text t;
    io_text_init(&t, ctx, name, (const char *)data, size, 0);
    st = read_ascii(&t, plc, &h);
  } else if (size < 84) {
    st = io_error_offset(ctx, name, 0,
                         "neither ASCII STL (no 'solid') nor binary STL (%zu bytes, fewer than "
                         "the 84 of a header)",
                         size);
  } else {
    st = io_error_offset(ctx, name, 80,
                         "binary STL declares %u triangles, which take %llu bytes, but the file "
                         "has %zu",
                         io_load_u32(data + 80, 0),
                         (unsigned long long)(84 + 50 * (uint64_t)io_load_u32(data + 80, 0)), size);
  }
  core_free(ctx, h.slot);
  if (st) {
    cdt3_plc_free(plc);
    return st;
  }
  *out = plc;
  return CDT3_OK;
}
