/* vf_rd_surf.c -- OFF (Geomview: "[ST][C][N]OFF", "nv nf [ne]", vertices
 * "x y z [more columns]", faces "n v0 .. v(n-1) [colour]", 0-based), Wavefront
 * OBJ ("v x y z [w | r g b]", "f" corners "i", "i/t", "i/t/n", "i//n", 1-based
 * or negative = relative to the vertices defined so far; every other
 * statement ignored) and Medit .mesh ("MeshVersionFormatted v", "Dimension 3",
 * free-format sections "Keyword count" + records; Vertices, Triangles,
 * Quadrilaterals and Edges read, volume elements and tags skipped, "End"
 * optional). Each face is one facet of one polygon. */
#include "vf_rd.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* 1 when v[0..n) names a point twice; *dup = it. */
static int repeats(const uint32_t *v, uint32_t n, uint32_t *dup) {
  for (uint32_t i = 1; i < n; i++)
    for (uint32_t j = 0; j < i && j < 64; j++) /* short faces: pairwise */
      if (v[i] == v[j]) {
        *dup = v[i];
        return 1;
      }
  if (n <= 64) return 0;
  /* long faces: sort a copy */
  uint32_t *c = malloc((size_t)n * sizeof *c);
  if (!c) return -1;
  memcpy(c, v, (size_t)n * sizeof *c);
  for (uint32_t gap = n / 2; gap > 0; gap /= 2) /* shell sort: no comparator callbacks */
    for (uint32_t i = gap; i < n; i++)
      for (uint32_t j = i; j >= gap && c[j - gap] > c[j]; j -= gap) {
        uint32_t t = c[j];
        c[j] = c[j - gap];
        c[j - gap] = t;
      }
  int found = 0;
  for (uint32_t i = 1; i < n && !found; i++)
    if (c[i] == c[i - 1]) {
      *dup = c[i];
      found = 1;
    }
  free(c);
  return found;
}

static int push(vf_rd *r, uint32_t **a, size_t *cap, size_t at, uint32_t x) {
  if (vf_rd_grow((void **)a, cap, at + 1, sizeof(uint32_t))) {
    snprintf(r->err, r->errlen, "%s: out of memory while reading", r->name);
    return VF_RD_LIMIT;
  }
  (*a)[at] = x;
  return 0;
}

/* ------------------------------------------------------------ OFF */

static int off_word(const char *t, size_t n) {
  size_t i = 0;
  if (n >= 2 && t[0] == 'S' && t[1] == 'T') i = 2;
  if (i < n && t[i] == 'C') i++;
  if (i < n && t[i] == 'N') i++;
  return n == i + 3 && memcmp(t + i, "OFF", 3) == 0;
}

int vf_rd_off(vf_rd *r) {
  const char *t;
  size_t n;
  char sh[48];
  r->pf->firstnumber = 0;
  if (!vf_rd_more(r)) return vf_rd_fail(r, VF_RD_BAD, "empty file: expected the OFF keyword");
  vf_rd_tok(r, &t, &n);
  if (!off_word(t, n)) {
    if (n >= 3 && memcmp(t + n - 3, "OFF", 3) == 0)
      return vf_rd_fail(r, VF_RD_BAD, "'%s' files are not supported (only 3D OFF)",
                        vf_rd_show(t, n, sh, sizeof sh));
    return vf_rd_fail(r, VF_RD_BAD, "expected the OFF keyword, found '%s'",
                      vf_rd_show(t, n, sh, sizeof sh));
  }
  if (vf_rd_inline(r)) {
    const char *save = r->p;
    vf_rd_tok(r, &t, &n);
    if (n == 6 && memcmp(t, "BINARY", 6) == 0)
      return vf_rd_fail(r, VF_RD_BAD, "binary OFF is not supported");
    r->p = save;
  } else if (!vf_rd_more(r)) {
    return vf_rd_fail(r, VF_RD_BAD, "unexpected end of file: expected the vertex and face counts");
  }
  uint32_t nv, nf;
  int rc;
  if ((rc = vf_rd_count(r, "the number of vertices", &nv)) ||
      (rc = vf_rd_count(r, "the number of faces", &nf)))
    return rc;
  vf_rd_eol(r);
  for (uint32_t i = 0; i < nv; i++) {
    if (!vf_rd_more(r))
      return vf_rd_fail(r, VF_RD_BAD, "unexpected end of file: expected vertex %u of %u", i + 1, nv);
    uint64_t line = r->line;
    double x[3];
    for (int k = 0; k < 3; k++)
      if ((rc = vf_rd_double(r, "a vertex coordinate", &x[k]))) return rc;
    if ((rc = vf_rd_point(r, x, 0, line, NULL))) return rc;
    vf_rd_eol(r);
  }
  uint32_t *v = NULL;
  size_t cap = 0;
  for (uint32_t f = 0; f < nf && !rc; f++) {
    if (!vf_rd_more(r)) {
      rc = vf_rd_fail(r, VF_RD_BAD, "unexpected end of file: expected face %u of %u", f + 1, nf);
      break;
    }
    uint64_t line = r->line;
    uint32_t nc, dup;
    rc = vf_rd_count(r, "the number of face vertices", &nc);
    if (!rc && nc < 3)
      rc = vf_rd_fail(r, VF_RD_BAD, "face %u has %u vertices; a face needs at least 3", f, nc);
    r->cross = 1;
    for (uint32_t c = 0; c < nc && !rc; c++) {
      int64_t x;
      rc = vf_rd_int(r, "a face vertex index", &x);
      if (!rc && (x < 0 || x >= (int64_t)nv))
        rc = vf_rd_fail(r, VF_RD_BAD, "face %u: vertex %lld does not exist (vertices are 0 to %lld)",
                        f, (long long)x, (long long)nv - 1);
      if (!rc) rc = push(r, &v, &cap, c, (uint32_t)x);
    }
    r->cross = 0;
    if (!rc) {
      int rp = repeats(v, nc, &dup);
      if (rp < 0) rc = VF_RD_LIMIT;
      if (rp > 0) rc = vf_rd_fail_at(r, line, "face %u uses vertex %u twice (degenerate face)", f, dup);
    }
    if (!rc) rc = vf_rd_facet(r, 1, &nc, v, 0, NULL, 0, line);
    vf_rd_eol(r);
  }
  free(v);
  if (rc) return rc;
  if (vf_rd_more(r)) {
    vf_rd_tok(r, &t, &n);
    return vf_rd_fail(r, VF_RD_BAD, "unexpected '%s' after the last face (wrong counts?)",
                      vf_rd_show(t, n, sh, sizeof sh));
  }
  return 0;
}

/* ------------------------------------------------------------ OBJ */

int vf_rd_obj(vf_rd *r) {
  uint32_t *v = NULL;
  size_t cap = 0;
  int rc = 0;
  r->pf->firstnumber = 1;
  while (!rc && vf_rd_more(r)) {
    const char *t;
    size_t n;
    char sh[48];
    uint64_t line = r->line;
    vf_rd_tok(r, &t, &n);
    if (n == 1 && t[0] == 'v') {
      double x[3];
      for (int k = 0; k < 3 && !rc; k++) rc = vf_rd_double(r, "a vertex coordinate", &x[k]);
      if (!rc) rc = vf_rd_point(r, x, 0, line, NULL);
    } else if (n == 1 && t[0] == 'f') {
      uint32_t nc = 0, dup;
      while (!rc && vf_rd_tok(r, &t, &n)) {
        const char *slash = memchr(t, '/', n);
        int64_t x;
        uint32_t np = r->pf->npoints;
        if (vf_rd_parse_int(t, slash ? (size_t)(slash - t) : n, &x)) {
          rc = vf_rd_fail(r, VF_RD_BAD, "face corner '%s' does not start with a vertex index",
                          vf_rd_show(t, n, sh, sizeof sh));
          break;
        }
        if (x < 0) x += (int64_t)np + 1; /* -1: the last vertex so far */
        if (x < 1 || x > (int64_t)np)
          rc = vf_rd_fail(r, VF_RD_BAD, "face corner '%s' names no vertex defined so far (%u)",
                          vf_rd_show(t, n, sh, sizeof sh), np);
        if (!rc) rc = push(r, &v, &cap, nc++, (uint32_t)(x - 1));
      }
      if (!rc && nc < 3)
        rc = vf_rd_fail_at(r, line, "face has %u corners; a face needs at least 3", nc);
      if (!rc) {
        int rp = repeats(v, nc, &dup);
        if (rp < 0) rc = VF_RD_LIMIT;
        if (rp > 0) rc = vf_rd_fail_at(r, line, "face uses vertex %u twice (degenerate face)", dup + 1);
      }
      if (!rc) rc = vf_rd_facet(r, 1, &nc, v, 0, NULL, 0, line);
    }
    vf_rd_eol(r);
  }
  free(v);
  return rc;
}

/* ------------------------------------------------------------ Medit */

/* The sections: what a record holds (integers, reals), and what is kept. */
enum { SEC_SKIP, SEC_POINTS, SEC_FACETS, SEC_EDGES };
static const struct {
  const char *kw;
  int kind, ni, nr; /* kept sections: ni = vertex references per record */
} medit_sec[] = {{"Vertices", SEC_POINTS, 0, 3},  {"Triangles", SEC_FACETS, 3, 0},
                 {"Quadrilaterals", SEC_FACETS, 4, 0}, {"Edges", SEC_EDGES, 2, 0},
                 {"Tetrahedra", SEC_SKIP, 5, 0},  {"Hexahedra", SEC_SKIP, 9, 0},
                 {"Prisms", SEC_SKIP, 7, 0},      {"Pyramids", SEC_SKIP, 6, 0},
                 {"Corners", SEC_SKIP, 1, 0},     {"Ridges", SEC_SKIP, 1, 0},
                 {"RequiredVertices", SEC_SKIP, 1, 0}, {"RequiredEdges", SEC_SKIP, 1, 0},
                 {"RequiredTriangles", SEC_SKIP, 1, 0}, {"Normals", SEC_SKIP, 0, 3},
                 {"NormalAtVertices", SEC_SKIP, 2, 0}, {"Tangents", SEC_SKIP, 0, 3},
                 {"TangentAtVertices", SEC_SKIP, 2, 0}};

/* One record of a kept section: k vertex references then a reference number;
 * ids 0-based into v, *line the line of the first. */
static int medit_refs(vf_rd *r, uint32_t k, uint32_t *v, int32_t *ref, uint64_t *line) {
  for (uint32_t c = 0; c < k; c++) {
    int64_t x;
    int rc = vf_rd_int(r, "a vertex index", &x);
    if (rc) return rc;
    if (c == 0) *line = r->tline;
    if (x < 1 || x > (int64_t)r->pf->npoints)
      return vf_rd_fail(r, VF_RD_BAD, "vertex %lld does not exist (vertices are 1 to %u)",
                        (long long)x, r->pf->npoints);
    v[c] = (uint32_t)(x - 1);
  }
  return vf_rd_i32(r, "a reference", ref);
}

/* count records of section j (keyword on line kline). */
static int medit_section(vf_rd *r, size_t j, uint32_t count, uint64_t kline, int *have_v) {
  int kind = medit_sec[j].kind, rc = 0;
  if (kind == SEC_POINTS) {
    if (*have_v) return vf_rd_fail_at(r, kline, "a second Vertices section");
    *have_v = 1;
  } else if (kind != SEC_SKIP && !*have_v) {
    return vf_rd_fail_at(r, kline, "'%s' before Vertices", medit_sec[j].kw);
  }
  for (uint32_t i = 0; i < count && !rc; i++) {
    double x[3];
    int64_t z;
    int32_t ref;
    uint32_t v[4];
    uint64_t line = 0;
    uint32_t k = (uint32_t)medit_sec[j].ni;
    switch (kind) {
    case SEC_POINTS:
      for (int c = 0; c < 3 && !rc; c++) {
        rc = vf_rd_double(r, "a vertex coordinate", &x[c]);
        if (c == 0) line = r->tline;
      }
      if (!rc) rc = vf_rd_i32(r, "a vertex reference", &ref);
      if (!rc) rc = vf_rd_point(r, x, ref, line, NULL);
      break;
    case SEC_FACETS:
    case SEC_EDGES:
      rc = medit_refs(r, k, v, &ref, &line);
      for (uint32_t a = 0; !rc && a < k; a++)
        for (uint32_t b = a + 1; !rc && b < k; b++)
          if (v[a] == v[b])
            rc = vf_rd_fail_at(r, line, "%s record %u uses vertex %u twice (degenerate)",
                               medit_sec[j].kw, i + 1, v[a] + 1);
      if (!rc) rc = kind == SEC_EDGES ? vf_rd_segment(r, v[0], v[1], ref, line)
                                      : vf_rd_facet(r, 1, &k, v, 0, NULL, ref, line);
      break;
    default:
      for (int q = 0; q < medit_sec[j].ni && !rc; q++) rc = vf_rd_int(r, "an integer", &z);
      for (int q = 0; q < medit_sec[j].nr && !rc; q++) rc = vf_rd_double(r, "a number", &x[0]);
      break;
    }
  }
  return rc;
}

int vf_rd_medit(vf_rd *r) {
  const char *t;
  size_t n;
  char sh[48];
  int64_t x;
  int rc, dim = 0, have_v = 0;
  r->pf->firstnumber = 1;
  r->cross = 1; /* free format */
  if (!vf_rd_tok(r, &t, &n)) return vf_rd_fail(r, VF_RD_BAD, "empty file: expected MeshVersionFormatted");
  if (!vf_rd_is(t, n, "MeshVersionFormatted"))
    return vf_rd_fail(r, VF_RD_BAD, "expected MeshVersionFormatted, found '%s'",
                      vf_rd_show(t, n, sh, sizeof sh));
  if ((rc = vf_rd_int(r, "the mesh version", &x))) return rc;
  if (x < 1 || x > 4) return vf_rd_fail(r, VF_RD_BAD, "unknown mesh version %lld", (long long)x);
  for (;;) {
    if (!vf_rd_tok(r, &t, &n)) break;
    vf_rd_show(t, n, sh, sizeof sh);
    if (vf_rd_is(t, n, "End")) {
      if (!dim) return vf_rd_fail(r, VF_RD_BAD, "End before Dimension");
      if (!vf_rd_tok(r, &t, &n)) break;
      return vf_rd_fail(r, VF_RD_BAD, "unexpected '%s' after End", vf_rd_show(t, n, sh, sizeof sh));
    }
    if (vf_rd_is(t, n, "Dimension")) {
      if ((rc = vf_rd_int(r, "the dimension", &x))) return rc;
      if (x != 3) return vf_rd_fail(r, VF_RD_BAD, "dimension %lld is not supported (only 3)", (long long)x);
      dim = 3;
      continue;
    }
    if (!dim) return vf_rd_fail(r, VF_RD_BAD, "'%s' before Dimension", sh);
    uint64_t kline = r->tline;
    size_t j = 0, ns = sizeof medit_sec / sizeof medit_sec[0];
    while (j < ns && !vf_rd_is(t, n, medit_sec[j].kw)) j++;
    uint32_t count;
    if ((rc = vf_rd_count(r, "a section count", &count))) return rc;
    if (j == ns) return vf_rd_fail_at(r, kline, "unknown keyword '%s'", sh);
    if ((rc = medit_section(r, j, count, kline, &have_v))) return rc;
  }
  if (!dim) return vf_rd_fail(r, VF_RD_BAD, "missing Dimension");
  if (!have_v) return vf_rd_fail(r, VF_RD_BAD, "missing Vertices section");
  return 0;
}
