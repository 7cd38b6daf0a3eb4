/* vf_rd_tetgen.c -- TetGen's .node, .poly and .smesh (TetGen manual, section
 * "File formats"): one record per line; the point list "<#points> [3 [#attr
 * [0|1]]]" then "<index> x y z [attributes] [marker]"; .poly facets
 * "<#polygons> [#holes [marker]]" with polygons "<#corners> v1 .. vn" (1
 * corner: a point in the facet, 2: a segment in it) and hole points; .smesh
 * facets "<#corners> v1 .. vn [marker]"; then volume holes and, optionally,
 * regions "<index> x y z [attribute [max volume]]". A point count of 0 in a
 * .poly/.smesh means: the points are those of the .node file of the same stem. */
#include "vf_rd.h"

#include "vf_text.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Skips to the next record; at the end of the file fails with "expected ...". */
static int record(vf_rd *r, const char *what, uint32_t i, uint32_t n) {
  if (vf_rd_more(r)) return 0;
  if (n) return vf_rd_fail(r, VF_RD_BAD, "unexpected end of file: expected %s %u of %u", what, i, n);
  return vf_rd_fail(r, VF_RD_BAD, "unexpected end of file: expected %s", what);
}

/* An optional 0/1 flag on the current line (absent: 0). */
static int flag01(vf_rd *r, const char *what, int *out) {
  int32_t v = 0;
  if (vf_rd_inline(r)) {
    int rc = vf_rd_i32(r, what, &v);
    if (rc) return rc;
    if (v != 0 && v != 1) return vf_rd_fail(r, VF_RD_BAD, "%s must be 0 or 1, not %d", what, (int)v);
  }
  *out = v;
  return 0;
}

/* The point list: header on the current record, then n point records. */
static int points(vf_rd *r, uint32_t *count) {
  uint32_t n, nattr = 0;
  int markers = 0, rc;
  if ((rc = record(r, "the point list header", 0, 0))) return rc;
  if ((rc = vf_rd_count(r, "the number of points", &n))) return rc;
  if (vf_rd_inline(r)) {
    int32_t dim;
    if ((rc = vf_rd_i32(r, "the dimension", &dim))) return rc;
    if (dim != 3) return vf_rd_fail(r, VF_RD_BAD, "dimension %d is not supported (only 3)", (int)dim);
  }
  if (vf_rd_inline(r) && (rc = vf_rd_count(r, "the number of point attributes", &nattr))) return rc;
  if ((rc = flag01(r, "the point marker flag", &markers))) return rc;
  *count = n; /* 0: the caller decides what that means */
  vf_rd_eol(r);
  for (uint32_t i = 0; i < n; i++) {
    if ((rc = record(r, "point", i + 1, n))) return rc;
    uint64_t line = r->line;
    int64_t idx;
    if ((rc = vf_rd_int(r, "a point index", &idx))) return rc;
    if (i == 0) {
      if (idx != 0 && idx != 1)
        return vf_rd_fail(r, VF_RD_BAD, "the first point index is %lld; it must be 0 or 1",
                          (long long)idx);
      r->pf->firstnumber = (int)idx;
    }
    double x[3], a;
    if ((rc = vf_rd_double(r, "an x coordinate", &x[0])) ||
        (rc = vf_rd_double(r, "a y coordinate", &x[1])) ||
        (rc = vf_rd_double(r, "a z coordinate", &x[2])))
      return rc;
    for (uint32_t k = 0; k < nattr && vf_rd_inline(r); k++)
      if ((rc = vf_rd_double(r, "a point attribute", &a))) return rc;
    int32_t mk = 0;
    if (markers && vf_rd_inline(r) && (rc = vf_rd_i32(r, "a point marker", &mk))) return rc;
    if ((rc = vf_rd_point(r, x, mk, line, NULL))) return rc;
    vf_rd_eol(r);
  }
  return 0;
}

/* Nothing but blanks and comments may follow. */
static int at_end(vf_rd *r, const char *after) {
  if (!vf_rd_more(r)) return 0;
  const char *t;
  size_t n;
  char sh[48];
  vf_rd_tok(r, &t, &n);
  return vf_rd_fail(r, VF_RD_BAD, "unexpected '%s' after %s (wrong counts?)",
                    vf_rd_show(t, n, sh, sizeof sh), after);
}

int vf_rd_node(vf_rd *r) {
  uint32_t n;
  int rc = points(r, &n);
  if (!rc) rc = at_end(r, "the point list");
  return rc;
}

/* The points of a .poly/.smesh: its own list, or that of STEM.node. */
static int point_section(vf_rd *r, const char *path) {
  uint32_t n;
  int rc = points(r, &n);
  if (rc || n) return rc;
  vf_plcfile *pf = r->pf;
  if (!path)
    return vf_rd_fail(r, VF_RD_BAD, "the point count is 0, so this file needs its .node file, which "
                                    "is not available here");
  const char *dot = strrchr(path, '.');
  size_t stem = dot ? (size_t)(dot - path) : strlen(path);
  if (stem + 6 > sizeof pf->node_path)
    return vf_rd_fail(r, VF_RD_BAD, "the point count is 0 and the .node file's name is too long");
  memcpy(pf->node_path, path, stem);
  memcpy(pf->node_path + stem, ".node", 6);
  char *data, why[600];
  size_t size;
  if (vf_text_slurp(pf->node_path, &data, &size, why, sizeof why))
    return vf_rd_fail(r, VF_RD_BAD, "the point count is 0, so the points come from the .node "
                                    "file: %s", why);
  vf_rd nr;
  vf_rd_init(&nr, pf->node_path, data, size, '#', pf, r->err, r->errlen);
  rc = vf_rd_node(&nr);
  free(data);
  pf->points_from_node = 1;
  return rc;
}

/* A vertex reference in the file's numbering, returned 0-based. */
static int vertex(vf_rd *r, const char *what, uint32_t *v) {
  int64_t x;
  int rc = vf_rd_int(r, what, &x);
  if (rc) return rc;
  const vf_plcfile *pf = r->pf;
  int64_t lo = pf->firstnumber, hi = lo + (int64_t)pf->npoints - 1;
  if (pf->npoints == 0)
    return vf_rd_fail(r, VF_RD_BAD, "vertex %lld does not exist: there are no points", (long long)x);
  if (x < lo || x > hi)
    return vf_rd_fail(r, VF_RD_BAD, "vertex %lld does not exist (points are numbered %lld to %lld)",
                      (long long)x, (long long)lo, (long long)hi);
  *v = (uint32_t)(x - lo);
  return 0;
}

/* Scratch of one facet, reused. */
typedef struct fbuf {
  uint32_t *v, *sz;
  double *h;
  size_t cv, csz, ch;
} fbuf;

/* n corners (the list may go on over lines), then a check that no corner
 * repeats on the next one (cyclically). Appends to b->v from index at. */
static int corners(vf_rd *r, fbuf *b, size_t at, uint32_t n, uint64_t line, const char *what) {
  int rc = 0;
  r->cross = 1;
  for (uint32_t c = 0; c < n && !rc; c++) {
    uint32_t v = 0;
    rc = vertex(r, what, &v);
    if (!rc && vf_rd_grow((void **)&b->v, &b->cv, at + c + 1, sizeof(uint32_t))) {
      snprintf(r->err, r->errlen, "%s: out of memory while reading", r->name);
      rc = VF_RD_LIMIT;
    }
    if (!rc) b->v[at + c] = v;
  }
  r->cross = 0;
  for (uint32_t c = 0; !rc && n >= 2 && c < n; c++)
    if (b->v[at + c] == b->v[at + (c + 1) % n])
      rc = vf_rd_fail_at(r, line, "the polygon repeats vertex %lld on consecutive corners",
                         (long long)b->v[at + c] + r->pf->firstnumber);
  return rc;
}

static int poly_facet(vf_rd *r, fbuf *b, int markers, uint32_t f, uint32_t nf) {
  int rc;
  if ((rc = record(r, "facet", f + 1, nf))) return rc;
  uint64_t line = r->line;
  uint32_t np, nh = 0;
  int32_t mk = 0;
  if ((rc = vf_rd_count(r, "the number of polygons", &np))) return rc;
  if (np == 0) return vf_rd_fail(r, VF_RD_BAD, "facet %u has no polygons", f + 1);
  if (vf_rd_inline(r) && (rc = vf_rd_count(r, "the number of facet holes", &nh))) return rc;
  if (markers && vf_rd_inline(r) && (rc = vf_rd_i32(r, "a facet marker", &mk))) return rc;
  vf_rd_eol(r);
  size_t nv = 0;
  for (uint32_t k = 0; k < np; k++) {
    char what[80];
    snprintf(what, sizeof what, "polygon %u of %u of facet", k + 1, np);
    if ((rc = record(r, what, f + 1, 0))) return rc;
    uint64_t pline = r->line;
    uint32_t nc;
    if ((rc = vf_rd_count(r, "the number of polygon corners", &nc))) return rc;
    if (nc == 0) return vf_rd_fail(r, VF_RD_BAD, "a polygon of facet %u has no corners", f + 1);
    if ((rc = corners(r, b, nv, nc, pline, "a polygon corner"))) return rc;
    nv += nc;
    if (vf_rd_grow((void **)&b->sz, &b->csz, (size_t)k + 1, sizeof(uint32_t))) {
      snprintf(r->err, r->errlen, "%s: out of memory while reading", r->name);
      return VF_RD_LIMIT;
    }
    b->sz[k] = nc;
    vf_rd_eol(r);
  }
  for (uint32_t h = 0; h < nh; h++) {
    int64_t idx;
    char what[64];
    snprintf(what, sizeof what, "hole %u of %u of facet", h + 1, nh);
    if ((rc = record(r, what, f + 1, 0))) return rc;
    if (vf_rd_grow((void **)&b->h, &b->ch, (size_t)h + 1, 3 * sizeof(double))) {
      snprintf(r->err, r->errlen, "%s: out of memory while reading", r->name);
      return VF_RD_LIMIT;
    }
    if ((rc = vf_rd_int(r, "a facet hole index", &idx))) return rc;
    for (int k = 0; k < 3; k++)
      if ((rc = vf_rd_double(r, "a facet hole coordinate", &b->h[3 * (size_t)h + k]))) return rc;
    vf_rd_eol(r);
  }
  return vf_rd_facet(r, np, b->sz, b->v, nh, b->h, mk, line);
}

static int smesh_facet(vf_rd *r, fbuf *b, int markers, uint32_t f, uint32_t nf) {
  int rc;
  if ((rc = record(r, "facet", f + 1, nf))) return rc;
  uint64_t line = r->line;
  uint32_t nc;
  if ((rc = vf_rd_count(r, "the number of facet corners", &nc))) return rc;
  if (nc == 0) return vf_rd_fail(r, VF_RD_BAD, "facet %u has no corners", f + 1);
  r->cross = 1;
  for (uint32_t c = 0; c < nc && !rc; c++) {
    uint32_t v = 0;
    rc = vertex(r, "a facet corner", &v);
    if (!rc && vf_rd_grow((void **)&b->v, &b->cv, (size_t)c + 1, sizeof(uint32_t))) {
      snprintf(r->err, r->errlen, "%s: out of memory while reading", r->name);
      rc = VF_RD_LIMIT;
    }
    if (!rc) b->v[c] = v;
  }
  r->cross = 0;
  if (rc) return rc;
  int32_t mk = 0;
  if (markers && vf_rd_inline(r) && (rc = vf_rd_i32(r, "a facet marker", &mk))) return rc;
  for (uint32_t c = 0; nc >= 2 && c < nc; c++)
    if (b->v[c] == b->v[(c + 1) % nc])
      return vf_rd_fail_at(r, line, "the facet repeats vertex %lld on consecutive corners",
                           (long long)b->v[c] + r->pf->firstnumber);
  rc = vf_rd_facet(r, 1, &nc, b->v, 0, NULL, mk, line);
  vf_rd_eol(r);
  return rc;
}

/* "<#items>" then records "<index> x y z [attribute [max volume]]"; absent
 * at the end of the file means none. */
static int point_list(vf_rd *r, int regions) {
  if (!vf_rd_more(r)) return 0;
  uint32_t n;
  int rc = vf_rd_count(r, regions ? "the number of regions" : "the number of holes", &n);
  if (rc) return rc;
  vf_rd_eol(r);
  for (uint32_t i = 0; i < n; i++) {
    if ((rc = record(r, regions ? "region" : "hole", i + 1, n))) return rc;
    int64_t idx;
    double x[3], attr = 0, maxvol = 0;
    if ((rc = vf_rd_int(r, regions ? "a region index" : "a hole index", &idx))) return rc;
    for (int k = 0; k < 3; k++)
      if ((rc = vf_rd_double(r, "a coordinate", &x[k]))) return rc;
    if (regions) {
      if (vf_rd_inline(r) && (rc = vf_rd_double(r, "a region attribute", &attr))) return rc;
      if (vf_rd_inline(r) && (rc = vf_rd_double(r, "a region volume bound", &maxvol))) return rc;
      rc = vf_rd_region(r, x, attr, maxvol);
    } else {
      rc = vf_rd_vhole(r, x);
    }
    if (rc) return rc;
    vf_rd_eol(r);
  }
  return 0;
}

static int tetgen_plc(vf_rd *r, const char *path, int smesh) {
  int rc = point_section(r, path);
  uint32_t nf = 0;
  int markers = 0;
  if (!rc) rc = record(r, "the facet list header", 0, 0);
  if (!rc) rc = vf_rd_count(r, "the number of facets", &nf);
  if (!rc) rc = flag01(r, "the facet marker flag", &markers);
  fbuf b;
  memset(&b, 0, sizeof b);
  if (!rc) vf_rd_eol(r);
  for (uint32_t f = 0; !rc && f < nf; f++)
    rc = smesh ? smesh_facet(r, &b, markers, f, nf) : poly_facet(r, &b, markers, f, nf);
  free(b.v);
  free(b.sz);
  free(b.h);
  if (!rc) rc = point_list(r, 0);
  if (!rc) rc = point_list(r, 1);
  if (!rc) rc = at_end(r, "the region list");
  return rc;
}

int vf_rd_poly(vf_rd *r, const char *path) { return tetgen_plc(r, path, 0); }
int vf_rd_smesh(vf_rd *r, const char *path) { return tetgen_plc(r, path, 1); }
