/* vf_rd_stl.c -- STL, ASCII and binary. A file of exactly 84 + 50 n bytes, n
 * the count at offset 80, is binary (whatever its header says); otherwise a
 * file starting with "solid" is ASCII (keywords in any case, free format, no
 * comments; normals are not used and may be any number, nan included). STL
 * repeats every corner: corners with equal coordinates (-0 = +0) are one
 * point, the first occurrence kept; a facet naming a point twice then is an
 * error, as is one of fewer than 3 corners. */
#include "vf_rd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Points by coordinates: open addressing over point ids (UINT32_MAX empty). */
typedef struct ptab {
  uint32_t *slot;
  size_t mask; /* capacity - 1, a power of two minus one; 0 before the first */
} ptab;

static uint64_t bits0(double x) {
  if (x == 0) x = 0.0; /* one key for -0 and +0 */
  uint64_t b;
  memcpy(&b, &x, sizeof b);
  return b;
}

static size_t slot_of(const double *x, size_t mask) {
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int k = 0; k < 3; k++) {
    h ^= bits0(x[k]);
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
  }
  return (size_t)h & mask;
}

static int rehash(vf_rd *r, ptab *t) {
  size_t cap = t->mask ? 2 * (t->mask + 1) : 4096;
  uint32_t *s = malloc(cap * sizeof *s);
  if (!s) {
    snprintf(r->err, r->errlen, "%s: out of memory while reading", r->name);
    return VF_RD_LIMIT;
  }
  memset(s, 0xff, cap * sizeof *s);
  const vf_plcfile *pf = r->pf;
  for (uint32_t i = 0; i < pf->npoints; i++) {
    size_t k = slot_of(pf->xyz + 3 * (size_t)i, cap - 1);
    while (s[k] != UINT32_MAX) k = (k + 1) & (cap - 1);
    s[k] = i;
  }
  free(t->slot);
  t->slot = s;
  t->mask = cap - 1;
  return 0;
}

static int corner(vf_rd *r, ptab *t, const double *x, uint64_t loc, uint32_t *id) {
  int rc;
  if (2 * ((size_t)r->pf->npoints + 1) > t->mask && (rc = rehash(r, t))) return rc;
  size_t k = slot_of(x, t->mask);
  for (; t->slot[k] != UINT32_MAX; k = (k + 1) & t->mask) {
    const double *y = r->pf->xyz + 3 * (size_t)t->slot[k];
    if (x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) {
      *id = t->slot[k];
      return 0;
    }
  }
  if ((rc = vf_rd_point(r, x, 0, loc, id))) return rc;
  t->slot[k] = *id;
  return 0;
}

/* ASCII STL as a sequence of keywords: each state names the keyword(s) it
 * accepts next; numbers are read where the grammar has them. */
enum { S_SOLID, S_FACET, S_NORMAL, S_OUTER, S_LOOP, S_VERTEX, S_ENDFACET };
static const char *const WANT[] = {"'solid'", "'facet' or 'endsolid'", "'normal'", "'outer'",
                                   "'loop'", "'vertex' or 'endloop'", "'endfacet'"};

/* The facet just closed: at least 3 corners, no point twice. */
static int close_facet(vf_rd *r, const uint32_t *v, uint32_t nc, uint64_t line) {
  if (nc < 3) return vf_rd_fail_at(r, line, "facet has %u vertices; at least 3 needed", nc);
  for (uint32_t i = 1; i < nc; i++)
    for (uint32_t j = 0; j < i; j++)
      if (v[i] == v[j])
        return vf_rd_fail_at(r, line, "facet uses the point of line %llu twice (degenerate facet)",
                             (unsigned long long)r->pf->ploc[v[i]]);
  return vf_rd_facet(r, 1, &nc, v, 0, NULL, 0, line);
}

static int ascii(vf_rd *r, ptab *tab) {
  const char *t;
  size_t n;
  char sh[48];
  uint32_t *v = NULL, nc = 0;
  size_t cap = 0;
  uint64_t fline = 0;
  int rc = 0, state = S_SOLID;
  r->cross = 1;
  while (!rc) {
    if (!vf_rd_tok(r, &t, &n)) {
      if (state != S_SOLID)
        rc = vf_rd_fail(r, VF_RD_BAD, "unexpected end of file: expected %s",
                        state == S_FACET ? "'endsolid'" : WANT[state]);
      break;
    }
    int next = -1;
    switch (state) {
    case S_SOLID:
      if (vf_rd_is(t, n, "solid")) {
        vf_rd_eol(r); /* the solid's name */
        next = S_FACET;
      }
      break;
    case S_FACET:
      if (vf_rd_is(t, n, "endsolid")) {
        vf_rd_eol(r);
        next = S_SOLID;
      } else if (vf_rd_is(t, n, "facet")) {
        fline = r->tline;
        next = S_NORMAL;
      }
      break;
    case S_NORMAL:
      if (vf_rd_is(t, n, "normal")) {
        for (int k = 0; k < 3 && !rc; k++) { /* not used: any number, nan too */
          double c;
          if (!vf_rd_tok(r, &t, &n) || vf_rd_parse_double(t, n, &c))
            rc = vf_rd_fail(r, VF_RD_BAD, "expected a normal component");
        }
        next = S_OUTER;
      }
      break;
    case S_OUTER:
      if (vf_rd_is(t, n, "outer")) next = S_LOOP;
      break;
    case S_LOOP:
      if (vf_rd_is(t, n, "loop")) {
        nc = 0;
        next = S_VERTEX;
      }
      break;
    case S_VERTEX:
      if (vf_rd_is(t, n, "endloop")) {
        next = S_ENDFACET;
      } else if (vf_rd_is(t, n, "vertex")) {
        uint64_t vline = r->tline;
        double x[3];
        uint32_t id = 0;
        for (int k = 0; k < 3 && !rc; k++) rc = vf_rd_double(r, "a vertex coordinate", &x[k]);
        if (!rc) rc = corner(r, tab, x, vline, &id);
        if (!rc && vf_rd_grow((void **)&v, &cap, (size_t)nc + 1, sizeof *v)) {
          snprintf(r->err, r->errlen, "%s: out of memory while reading", r->name);
          rc = VF_RD_LIMIT;
        }
        if (!rc) v[nc++] = id;
        next = S_VERTEX;
      }
      break;
    default: /* S_ENDFACET */
      if (vf_rd_is(t, n, "endfacet")) {
        rc = close_facet(r, v, nc, fline);
        next = S_FACET;
      }
      break;
    }
    if (!rc && next < 0)
      rc = vf_rd_fail(r, VF_RD_BAD, "expected %s, found '%s'", WANT[state], vf_rd_show(t, n, sh, sizeof sh));
    if (!rc) state = next;
  }
  free(v);
  return rc;
}

static uint32_t le32(const unsigned char *p) {
  return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static int binary(vf_rd *r, ptab *tab, const unsigned char *d, uint32_t nt) {
  r->pf->binary = 1;
  for (uint32_t i = 0; i < nt; i++) {
    size_t at = 84 + 50 * (size_t)i;
    uint32_t v[3];
    for (int c = 0; c < 3; c++) {
      double x[3];
      for (int k = 0; k < 3; k++) {
        size_t o = at + 12 + 12 * (size_t)c + 4 * (size_t)k;
        uint32_t b = le32(d + o);
        float f;
        memcpy(&f, &b, sizeof f);
        x[k] = (double)f;
        if (!isfinite(x[k]))
          return vf_rd_fail_off(r, o, "triangle %u has a coordinate that is not finite", i);
      }
      int rc = corner(r, tab, x, at, &v[c]);
      if (rc) return rc;
    }
    if (v[0] == v[1] || v[0] == v[2] || v[1] == v[2])
      return vf_rd_fail_off(r, at, "triangle %u uses a point twice (degenerate)", i);
    uint32_t three = 3;
    int rc = vf_rd_facet(r, 1, &three, v, 0, NULL, 0, at);
    if (rc) return rc;
  }
  return 0;
}

int vf_rd_stl(vf_rd *r, const unsigned char *d, size_t size) {
  ptab tab = {NULL, 0};
  int rc;
  r->pf->firstnumber = 1;
  uint32_t nt = size >= 84 ? le32(d + 80) : 0;
  size_t i = 0;
  while (i < size && (d[i] == ' ' || d[i] == '\t' || d[i] == '\r' || d[i] == '\n')) i++;
  int solid = size - i >= 5 && vf_rd_is((const char *)d + i, 5, "solid");
  if (size >= 84 && 84 + 50 * (uint64_t)nt == size)
    rc = binary(r, &tab, d, nt);
  else if (solid)
    rc = ascii(r, &tab);
  else if (size < 84)
    rc = vf_rd_fail_off(r, 0, "neither ASCII STL (no 'solid') nor binary STL (%zu bytes, fewer "
                              "than a binary header's 84)", size);
  else
    rc = vf_rd_fail_off(r, 80, "binary STL of %u triangles should have %llu bytes, not %zu", nt,
                        (unsigned long long)(84 + 50 * (uint64_t)nt), size);
  free(tab.slot);
  return rc;
}
