/* vf_rd_ply.c -- PLY (Turk's format): a text header "ply", "format ascii |
 * binary_little_endian | binary_big_endian V", "element NAME COUNT",
 * "property TYPE NAME", "property list CTYPE ITYPE NAME", "comment ...",
 * "obj_info ...", "end_header", then the elements in header order. The first
 * element "vertex" gives the points (scalar properties x, y, z of any type,
 * among any others), the first element "face" (which must come after it) one
 * facet per face from its list "vertex_indices" (or "vertex_index") of an
 * integer type, 0-based, at least 3 distinct points; everything else is
 * skipped. ASCII data is free format (no comments); binary data is read at
 * its byte offsets and must end exactly at the end of the file. */
#include "vf_rd.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { I8, U8, I16, U16, I32, U32, F32, F64 };
static const char *const TNAME[8][2] = {{"char", "int8"},   {"uchar", "uint8"},
                                         {"short", "int16"}, {"ushort", "uint16"},
                                         {"int", "int32"},   {"uint", "uint32"},
                                         {"float", "float32"}, {"double", "float64"}};
static const unsigned TSIZE[8] = {1, 1, 2, 2, 4, 4, 4, 8};

typedef struct pprop {
  char name[64];
  int type, ctype, list; /* ctype: the count type of a list */
} pprop;

typedef struct pelem {
  char name[64];
  uint64_t count, line;
  size_t p0, np; /* its properties: props[p0 .. p0+np) */
} pelem;

typedef struct ply {
  vf_rd *r;
  int ascii, big, have_format;
  const unsigned char *d;
  size_t size, pos;
  pelem *el;
  size_t nel, cel;
  pprop *pr;
  size_t npr, cpr;
} ply;

static int type_named(const char *w) {
  for (int t = 0; t < 8; t++)
    if (!strcmp(w, TNAME[t][0]) || !strcmp(w, TNAME[t][1])) return t;
  return -1;
}

static int nomem(vf_rd *r) {
  snprintf(r->err, r->errlen, "%s: out of memory while reading", r->name);
  return VF_RD_LIMIT;
}

/* "element NAME COUNT" */
static int h_element(ply *y) {
  vf_rd *r = y->r;
  if (vf_rd_grow((void **)&y->el, &y->cel, y->nel + 1, sizeof *y->el)) return nomem(r);
  pelem *e = &y->el[y->nel++];
  memset(e, 0, sizeof *e);
  e->line = r->line;
  e->p0 = y->npr;
  int64_t c;
  int rc = vf_rd_word(r, "an element name", e->name, sizeof e->name);
  if (!rc) rc = vf_rd_int(r, "an element count", &c);
  if (!rc && c < 0) rc = vf_rd_fail(r, VF_RD_BAD, "element '%s' has a negative count", e->name);
  if (!rc) e->count = (uint64_t)c;
  return rc;
}

/* "property TYPE NAME" or "property list CTYPE ITYPE NAME" */
static int h_property(ply *y) {
  vf_rd *r = y->r;
  char w[64];
  if (!y->nel) return vf_rd_fail(r, VF_RD_BAD, "property before any element");
  if (vf_rd_grow((void **)&y->pr, &y->cpr, y->npr + 1, sizeof *y->pr)) return nomem(r);
  pprop *p = &y->pr[y->npr++];
  memset(p, 0, sizeof *p);
  y->el[y->nel - 1].np++;
  int rc = vf_rd_word(r, "a property type", w, sizeof w);
  if (!rc && !strcmp(w, "list")) {
    p->list = 1;
    rc = vf_rd_word(r, "a list count type", w, sizeof w);
    if (!rc && (p->ctype = type_named(w)) < 0) rc = vf_rd_fail(r, VF_RD_BAD, "unknown property type '%s'", w);
    if (!rc && p->ctype >= F32)
      rc = vf_rd_fail(r, VF_RD_BAD, "list count type '%s' is not an integer type", w);
    if (!rc) rc = vf_rd_word(r, "a list item type", w, sizeof w);
  }
  if (!rc && (p->type = type_named(w)) < 0) rc = vf_rd_fail(r, VF_RD_BAD, "unknown property type '%s'", w);
  if (!rc) rc = vf_rd_word(r, "a property name", p->name, sizeof p->name);
  return rc;
}

/* "format ascii|binary_little_endian|binary_big_endian VERSION" */
static int h_format(ply *y) {
  static const char *const fm[3] = {"ascii", "binary_little_endian", "binary_big_endian"};
  char w[64];
  int rc = vf_rd_word(y->r, "the format", w, sizeof w), k = 0;
  if (rc) return rc;
  while (k < 3 && strcmp(w, fm[k])) k++;
  if (k == 3) return vf_rd_fail(y->r, VF_RD_BAD, "unknown PLY format '%s'", w);
  y->ascii = k == 0;
  y->big = k == 2;
  y->have_format = 1;
  return 0;
}

static int header(ply *y) {
  vf_rd *r = y->r;
  char w[64];
  if (!vf_rd_inline(r) || vf_rd_word(r, "the PLY magic", w, sizeof w) || strcmp(w, "ply"))
    return vf_rd_fail_at(r, 1, "not a PLY file: the first line must be 'ply'");
  int rc = 0, done = 0;
  while (!rc && !done) {
    vf_rd_eol(r); /* the rest of the last header line is not read */
    if (r->p >= r->end) return vf_rd_fail(r, VF_RD_BAD, "unexpected end of file: expected end_header");
    if (!vf_rd_inline(r)) continue; /* a blank line */
    if ((rc = vf_rd_word(r, "a header keyword", w, sizeof w))) break;
    if (!strcmp(w, "end_header")) done = 1;
    else if (!strcmp(w, "element")) rc = h_element(y);
    else if (!strcmp(w, "property")) rc = h_property(y);
    else if (!strcmp(w, "format")) rc = h_format(y);
    else if (strcmp(w, "comment") && strcmp(w, "obj_info"))
      rc = vf_rd_fail(r, VF_RD_BAD, "unknown header keyword '%s'", w);
  }
  if (rc) return rc;
  vf_rd_eol(r); /* the data start on the next line */
  if (!y->have_format) return vf_rd_fail(r, VF_RD_BAD, "the header has no format line");
  return 0;
}

/* "NAME:LINE:" in ascii data, "NAME:offset N:" in binary data. */
static int yfail(ply *y, size_t off, const char *fmt, ...) VF_RD_PRINTF(3, 4);
static int yfail(ply *y, size_t off, const char *fmt, ...) {
  char m[300];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(m, sizeof m, fmt, ap);
  va_end(ap);
  if (y->ascii) return vf_rd_fail(y->r, VF_RD_BAD, "%s", m);
  return vf_rd_fail_off(y->r, off, "%s", m);
}

/* One value of type ty: integers exact in *iv (and *dv), floats in *dv. */
static int value(ply *y, int ty, const char *what, double *dv, int64_t *iv) {
  if (y->ascii) {
    vf_rd *r = y->r;
    if (ty >= F32) {
      const char *t;
      size_t n;
      char sh[48];
      if (!vf_rd_tok(r, &t, &n)) return vf_rd_fail(r, VF_RD_BAD, "unexpected end of file: expected %s", what);
      if (vf_rd_parse_double(t, n, dv))
        return vf_rd_fail(r, VF_RD_BAD, "%s: '%s' is not a number", what, vf_rd_show(t, n, sh, sizeof sh));
      *iv = 0;
      return 0;
    }
    int rc = vf_rd_int(r, what, iv);
    if (rc) return rc;
    static const int64_t lo[6] = {-128, 0, -32768, 0, INT32_MIN, 0};
    static const int64_t hi[6] = {127, 255, 32767, 65535, INT32_MAX, UINT32_MAX};
    if (*iv < lo[ty] || *iv > hi[ty])
      return vf_rd_fail(r, VF_RD_BAD, "%s: %lld does not fit its type %s", what, (long long)*iv,
                        TNAME[ty][0]);
    *dv = (double)*iv;
    return 0;
  }
  unsigned sz = TSIZE[ty];
  if (y->size - y->pos < sz) return yfail(y, y->pos, "unexpected end of data: expected %s", what);
  const unsigned char *p = y->d + y->pos;
  y->pos += sz;
  uint64_t u = 0;
  for (unsigned i = 0; i < sz; i++) u |= (uint64_t)p[y->big ? sz - 1 - i : i] << (8 * i);
  switch (ty) {
  case I8: *iv = (int8_t)(uint8_t)u; break;
  case U8: case U16: case U32: *iv = (int64_t)u; break;
  case I16: *iv = (int16_t)(uint16_t)u; break;
  case I32: *iv = (int32_t)(uint32_t)u; break;
  case F32: {
    uint32_t b = (uint32_t)u;
    float f;
    memcpy(&f, &b, sizeof f);
    *dv = f;
    *iv = 0;
    return 0;
  }
  default: {
    memcpy(dv, &u, sizeof *dv);
    *iv = 0;
    return 0;
  }
  }
  *dv = (double)*iv;
  return 0;
}

static int skip_prop(ply *y, const pprop *p) {
  double dv;
  int64_t iv, n;
  if (!p->list) return value(y, p->type, "a property value", &dv, &iv);
  size_t at = y->pos;
  int rc = value(y, p->ctype, "a list count", &dv, &n);
  if (!rc && n < 0) rc = yfail(y, at, "negative list count %lld", (long long)n);
  for (int64_t i = 0; i < n && !rc; i++) rc = value(y, p->type, "a list item", &dv, &iv);
  return rc;
}

static int skip_elem(ply *y, const pelem *e) {
  const pprop *pp = e->np ? y->pr + e->p0 : NULL; /* (no properties: pr may be NULL) */
  if (!e->np) return 0;
  int fixed = !y->ascii;
  uint64_t row = 0;
  for (size_t k = 0; k < e->np; k++) {
    if (pp[k].list) fixed = 0;
    row += TSIZE[pp[k].type];
  }
  if (fixed) {
    if (e->count > (y->size - y->pos) / row)
      return vf_rd_fail_off(y->r, y->size, "unexpected end of data in element '%s'", e->name);
    y->pos += (size_t)(e->count * row);
    return 0;
  }
  int rc = 0;
  for (uint64_t i = 0; i < e->count && !rc; i++)
    for (size_t k = 0; k < e->np && !rc; k++) rc = skip_prop(y, &pp[k]);
  return rc;
}

static int vertices(ply *y, const pelem *e) {
  vf_rd *r = y->r;
  const pprop *pp = e->np ? y->pr + e->p0 : NULL; /* (no properties: pr may be NULL) */
  static const char *const axis[3] = {"x", "y", "z"};
  long ix[3] = {-1, -1, -1};
  for (size_t k = 0; k < e->np; k++)
    for (int a = 0; a < 3; a++)
      if (!pp[k].list && !strcmp(pp[k].name, axis[a])) ix[a] = (long)k;
  for (int a = 0; a < 3; a++)
    if (ix[a] < 0) return vf_rd_fail_at(r, e->line, "element vertex has no scalar property '%s'", axis[a]);
  if (e->count >= UINT32_MAX)
    return vf_rd_fail(r, VF_RD_LIMIT, "%llu vertices are beyond the limit", (unsigned long long)e->count);
  for (uint64_t i = 0; i < e->count; i++) {
    double x[3] = {0, 0, 0};
    size_t at = y->pos;
    uint64_t line = 0;
    for (size_t k = 0; k < e->np; k++) {
      int rc;
      if (pp[k].list) {
        if ((rc = skip_prop(y, &pp[k]))) return rc;
        continue;
      }
      double dv;
      int64_t iv;
      if ((rc = value(y, pp[k].type, "a vertex property", &dv, &iv))) return rc;
      if (y->ascii && k == 0) line = r->tline;
      for (int a = 0; a < 3; a++)
        if ((long)k == ix[a]) {
          if (!isfinite(dv))
            return yfail(y, at, "vertex %llu: a coordinate is not finite", (unsigned long long)i);
          x[a] = dv;
        }
    }
    int rc = vf_rd_point(r, x, 0, y->ascii ? line : at, NULL);
    if (rc) return rc;
  }
  return 0;
}

static int faces(ply *y, const pelem *e) {
  vf_rd *r = y->r;
  const pprop *pp = e->np ? y->pr + e->p0 : NULL; /* (no properties: pr may be NULL) */
  long li = -1;
  for (size_t k = 0; k < e->np; k++)
    if (pp[k].list && (!strcmp(pp[k].name, "vertex_indices") || !strcmp(pp[k].name, "vertex_index")))
      li = (long)k;
  if (li < 0) return vf_rd_fail_at(r, e->line, "element face has no list property vertex_indices");
  if (pp[li].type >= F32) return vf_rd_fail_at(r, e->line, "face vertex indices have a floating-point type");
  if (e->count >= UINT32_MAX)
    return vf_rd_fail(r, VF_RD_LIMIT, "%llu faces are beyond the limit", (unsigned long long)e->count);
  uint32_t *v = NULL;
  size_t cap = 0;
  int rc = 0;
  for (uint64_t i = 0; i < e->count && !rc; i++) {
    size_t at = y->pos;
    uint64_t line = 0;
    uint32_t nc = 0;
    for (size_t k = 0; k < e->np && !rc; k++) {
      if ((long)k != li) {
        rc = skip_prop(y, &pp[k]);
        continue;
      }
      double dv;
      int64_t n, x;
      size_t cat = y->pos;
      rc = value(y, pp[k].ctype, "a face vertex count", &dv, &n);
      if (y->ascii) line = r->tline;
      if (!rc && n < 3)
        rc = yfail(y, cat, "face %llu has %lld vertices; a face needs at least 3", (unsigned long long)i, (long long)n);
      for (int64_t c = 0; c < n && !rc; c++) {
        size_t vat = y->pos;
        rc = value(y, pp[k].type, "a face vertex index", &dv, &x);
        if (!rc && (x < 0 || x >= (int64_t)r->pf->npoints))
          rc = yfail(y, vat, "face %llu: vertex %lld does not exist", (unsigned long long)i, (long long)x);
        if (!rc && vf_rd_grow((void **)&v, &cap, (size_t)nc + 1, sizeof *v)) rc = nomem(r);
        if (!rc) v[nc++] = (uint32_t)x;
      }
    }
    for (uint32_t a = 1; !rc && a < nc; a++)
      for (uint32_t b = 0; !rc && b < a; b++)
        if (v[a] == v[b]) {
          if (y->ascii) rc = vf_rd_fail_at(r, line, "face %llu uses vertex %u twice (degenerate face)",
                                           (unsigned long long)i, v[a]);
          else rc = vf_rd_fail_off(r, at, "face %llu uses vertex %u twice (degenerate face)",
                                   (unsigned long long)i, v[a]);
        }
    if (!rc) rc = vf_rd_facet(r, 1, &nc, v, 0, NULL, 0, y->ascii ? line : at);
  }
  free(v);
  return rc;
}

int vf_rd_ply(vf_rd *r, const unsigned char *d, size_t size) {
  ply y;
  memset(&y, 0, sizeof y);
  y.r = r;
  y.d = d;
  y.size = size;
  r->pf->firstnumber = 0;
  int rc = header(&y);
  size_t vi = SIZE_MAX, fi = SIZE_MAX;
  if (!rc) {
    y.pos = (size_t)(r->p - r->s);
    r->pf->binary = !y.ascii;
    for (size_t i = 0; i < y.nel; i++) {
      if (vi == SIZE_MAX && !strcmp(y.el[i].name, "vertex")) vi = i;
      if (fi == SIZE_MAX && !strcmp(y.el[i].name, "face")) fi = i;
    }
    if (vi == SIZE_MAX) rc = vf_rd_fail(r, VF_RD_BAD, "the header declares no vertex element");
    else if (fi != SIZE_MAX && fi < vi)
      rc = vf_rd_fail_at(r, y.el[fi].line, "element face comes before element vertex (not supported)");
  }
  r->cross = 1;
  for (size_t i = 0; !rc && i < y.nel; i++)
    rc = i == vi ? vertices(&y, &y.el[i]) : i == fi ? faces(&y, &y.el[i]) : skip_elem(&y, &y.el[i]);
  if (!rc && y.ascii && vf_rd_more(r))
    rc = vf_rd_fail_at(r, r->line, "unexpected data after the last element (wrong counts?)");
  if (!rc && !y.ascii && y.pos != y.size)
    rc = vf_rd_fail_off(r, y.pos, "unexpected data after the last element (wrong counts?)");
  free(y.el);
  free(y.pr);
  return rc;
}
