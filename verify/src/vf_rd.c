/* vf_rd.c -- the readers' cursor, token getters, builder and the entry point
 * vf_plcfile_read (see vf_rd.h, vf_plcfile.h). */
#include "vf_rd.h"

#include "vf_text.h"
#include "vf_util.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Longest numeric token read as a double; longer ones are refused. */
#define RD_NUMLEN 400
#define RD_MAXCOUNT (UINT32_MAX - 1u)

void vf_rd_init(vf_rd *r, const char *name, const char *data, size_t size, char comment,
                vf_plcfile *pf, char *err, size_t errlen) {
  memset(r, 0, sizeof *r);
  r->name = name;
  r->s = r->p = data;
  r->end = data + size;
  r->line = 1;
  r->comment = comment;
  r->pf = pf;
  r->err = err;
  r->errlen = errlen;
}

/* 1: a blank (' ', '\t', '\r', '\v', '\f'); 2: the line end '\n'. */
static const unsigned char CLS[256] = {[' '] = 1,  ['\t'] = 1, ['\r'] = 1,
                                       ['\v'] = 1, ['\f'] = 1, ['\n'] = 2};

static int blank(char c) { return CLS[(unsigned char)c] == 1; }

int vf_rd_inline(vf_rd *r) {
  const char *p = r->p, *e = r->end;
  while (p < e && blank(*p)) p++;
  if (p < e && r->comment && *p == r->comment) {
    const char *nl = memchr(p, '\n', (size_t)(e - p));
    p = nl ? nl : e;
  }
  r->p = p;
  return p < e && *p != '\n';
}

int vf_rd_more(vf_rd *r) {
  while (!vf_rd_inline(r)) {
    if (r->p >= r->end) return 0;
    r->p++;
    r->line++;
  }
  return 1;
}

void vf_rd_eol(vf_rd *r) {
  const char *nl = memchr(r->p, '\n', (size_t)(r->end - r->p));
  if (nl) {
    r->p = nl + 1;
    r->line++;
  } else {
    r->p = r->end;
  }
}

int vf_rd_tok(vf_rd *r, const char **t, size_t *n) {
  if (!(r->cross ? vf_rd_more(r) : vf_rd_inline(r))) return 0;
  const char *b = r->p, *p = b, *e = r->end;
  /* a token ends at a blank, a line end or the comment character (none: no
   * byte value matches cm) */
  const int cm = r->comment ? (unsigned char)r->comment : 256;
  while (p < e && !CLS[(unsigned char)*p] && (unsigned char)*p != cm) p++;
  r->p = p;
  *t = b;
  *n = (size_t)(p - b);
  r->tline = r->line;
  return 1;
}

static int vfail(vf_rd *r, int code, const char *where, const char *fmt, va_list ap) {
  char msg[600];
  vsnprintf(msg, sizeof msg, fmt, ap);
  snprintf(r->err, r->errlen, "%s:%s: %s", r->name, where, msg);
  return code;
}

int vf_rd_fail(vf_rd *r, int code, const char *fmt, ...) {
  uint64_t line = r->tline;
  if (!line) { /* nothing read yet: the current line (the last one at the end) */
    line = r->line;
    if (r->p >= r->end && line > 1 && r->end > r->s && r->end[-1] == '\n') line--;
  }
  char where[32];
  snprintf(where, sizeof where, "%llu", (unsigned long long)line);
  va_list ap;
  va_start(ap, fmt);
  int rc = vfail(r, code, where, fmt, ap);
  va_end(ap);
  return rc;
}

int vf_rd_fail_at(vf_rd *r, uint64_t line, const char *fmt, ...) {
  char where[32];
  snprintf(where, sizeof where, "%llu", (unsigned long long)(line ? line : 1));
  va_list ap;
  va_start(ap, fmt);
  int rc = vfail(r, VF_RD_BAD, where, fmt, ap);
  va_end(ap);
  return rc;
}

int vf_rd_fail_off(vf_rd *r, size_t off, const char *fmt, ...) {
  char where[40];
  snprintf(where, sizeof where, "offset %zu", off);
  va_list ap;
  va_start(ap, fmt);
  int rc = vfail(r, VF_RD_BAD, where, fmt, ap);
  va_end(ap);
  return rc;
}

const char *vf_rd_show(const char *t, size_t n, char *buf, size_t cap) {
  size_t k = 0;
  for (size_t i = 0; i < n && i < 32 && k + 1 < cap; i++)
    buf[k++] = (t[i] >= 32 && t[i] < 127) ? t[i] : '?';
  if (n > 32 && k + 4 < cap) {
    memcpy(buf + k, "...", 3);
    k += 3;
  }
  buf[k] = '\0';
  return buf;
}

int vf_rd_parse_double(const char *t, size_t n, double *x) {
  /* The data end with a NUL, and a token ends at a blank, a line end, a
   * comment character or that NUL: none of them can continue a number, so
   * strtod reads the token in place and must stop exactly at its end. */
  if (n == 0 || n > RD_NUMLEN) return 1;
  char *stop;
  double v = vf_strtod(t, &stop);
  if (stop != t + n) return 1;
  *x = v;
  return 0;
}

int vf_rd_parse_int(const char *t, size_t n, int64_t *v) {
  const char *p = t, *e = t + n;
  int negative = 0;
  if (p < e && (*p == '+' || *p == '-')) negative = *p++ == '-';
  if (p == e) return 1;
  int64_t acc = 0; /* kept <= 0, so that INT64_MIN fits */
  int too_big = 0;
  for (; p < e; p++) {
    if (*p < '0' || *p > '9') return 1;
    int d = *p - '0';
    if (acc < (INT64_MIN + d) / 10) too_big = 1; /* acc * 10 - d would pass INT64_MIN */
    else acc = acc * 10 - d;
  }
  if (too_big || (!negative && acc == INT64_MIN)) return 2;
  *v = negative ? acc : -acc;
  return 0;
}

enum { NUM_REAL, NUM_INT, NUM_I32, NUM_COUNT };

/* The token a getter reads, or the failure "expected WHAT". */
static int token_for(vf_rd *r, const char *what, const char **t, size_t *n) {
  if (vf_rd_tok(r, t, n)) return 0;
  if (r->p >= r->end) return vf_rd_fail(r, VF_RD_BAD, "unexpected end of file: expected %s", what);
  return vf_rd_fail_at(r, r->line, "expected %s before the end of the line", what);
}

/* The next token as a number of the given kind: a finite double, an int64,
 * an int32, or a count (0 .. 2^32-2; above: VF_RD_LIMIT). */
static int number(vf_rd *r, int kind, const char *what, double *x, int64_t *v) {
  /* A real read in place: strtod only takes signs, digits, letters, '.',
   * '(', ')' and '_', never a blank, a line end or the comment character
   * ('#' or none), so when it stops at one of those (or at the data's end)
   * the token is exactly what it read, as vf_rd_parse_double requires. */
  if (kind == NUM_REAL && (r->comment == 0 || r->comment == '#') &&
      (r->cross ? vf_rd_more(r) : vf_rd_inline(r))) {
    const char *b = r->p;
    char *stop;
    double y = vf_strtod(b, &stop);
    const int cm = r->comment ? (unsigned char)r->comment : 256;
    if (stop > b && stop - b <= RD_NUMLEN &&
        (stop == r->end || CLS[(unsigned char)*stop] || (unsigned char)*stop == cm) &&
        isfinite(y)) {
      r->p = stop;
      r->tline = r->line;
      *x = y;
      return 0;
    }
  }
  const char *t;
  size_t n;
  int missing = token_for(r, what, &t, &n);
  if (missing) return missing;
  const char *why = NULL;
  int code = VF_RD_BAD, pr;
  if (kind == NUM_REAL) {
    if (vf_rd_parse_double(t, n, x)) why = "is not a number";
    else if (!isfinite(*x)) why = "is not a finite number";
  } else if ((pr = vf_rd_parse_int(t, n, v)) != 0) {
    why = pr == 1 ? "is not an integer" : "is out of range";
  } else if (kind == NUM_I32 && (*v < INT32_MIN || *v > INT32_MAX)) {
    why = "is out of range";
  } else if (kind == NUM_COUNT && *v < 0) {
    why = "is negative";
  } else if (kind == NUM_COUNT && *v > (int64_t)RD_MAXCOUNT) {
    why = "is beyond the limit of 4294967294";
    code = VF_RD_LIMIT;
  }
  if (!why) return 0;
  char sh[48];
  return vf_rd_fail(r, code, "%s: '%s' %s", what, vf_rd_show(t, n, sh, sizeof sh), why);
}

int vf_rd_double(vf_rd *r, const char *what, double *x) {
  int64_t unused;
  return number(r, NUM_REAL, what, x, &unused);
}

int vf_rd_int(vf_rd *r, const char *what, int64_t *v) {
  double unused;
  return number(r, NUM_INT, what, &unused, v);
}

int vf_rd_i32(vf_rd *r, const char *what, int32_t *v) {
  double unused;
  int64_t x = 0;
  int rc = number(r, NUM_I32, what, &unused, &x);
  if (!rc) *v = (int32_t)x;
  return rc;
}

int vf_rd_count(vf_rd *r, const char *what, uint32_t *v) {
  double unused;
  int64_t x = 0;
  int rc = number(r, NUM_COUNT, what, &unused, &x);
  if (!rc) *v = (uint32_t)x;
  return rc;
}

int vf_rd_word(vf_rd *r, const char *what, char *buf, size_t cap) {
  const char *t;
  size_t n;
  int missing = token_for(r, what, &t, &n);
  if (missing) return missing;
  if (n < cap && !memchr(t, '\0', n)) {
    memcpy(buf, t, n);
    buf[n] = '\0';
    return 0;
  }
  char sh[48];
  return vf_rd_fail(r, VF_RD_BAD, "%s: '%s' is not a known word", what, vf_rd_show(t, n, sh, sizeof sh));
}

int vf_rd_is(const char *t, size_t n, const char *w) {
  size_t k = strlen(w);
  if (n != k) return 0;
  for (size_t i = 0; i < n; i++) {
    char a = t[i], b = w[i];
    if (a >= 'A' && a <= 'Z') a = (char)(a - 'A' + 'a');
    if (b >= 'A' && b <= 'Z') b = (char)(b - 'A' + 'a');
    if (a != b) return 0;
  }
  return 1;
}

/* ------------------------------------------------------------ builder */

int vf_rd_grow(void **a, size_t *cap, size_t need, size_t es) {
  if (need <= *cap) return 0;
  size_t c = *cap ? *cap : 16;
  while (c < need) {
    if (c > SIZE_MAX / 2 / es) return -1;
    c *= 2;
  }
  void *q = realloc(*a, c * es);
  if (!q) return -1;
  *a = q;
  *cap = c;
  return 0;
}

static int oom(vf_rd *r) {
  snprintf(r->err, r->errlen, "%s: out of memory while reading", r->name);
  return VF_RD_LIMIT;
}

/* "WHAT ID ..." at location loc (a line, or an offset in binary data). */
static int loc_fail(vf_rd *r, uint64_t loc, const char *what, uint32_t id, const char *why) {
  if (r->pf->binary) return vf_rd_fail_off(r, (size_t)loc, "%s %u %s", what, id, why);
  return vf_rd_fail_at(r, loc, "%s %u %s", what, id, why);
}

int vf_rd_point(vf_rd *r, const double xyz[3], int32_t marker, uint64_t loc, uint32_t *id) {
  vf_plcfile *pf = r->pf;
  if (!isfinite(xyz[0]) || !isfinite(xyz[1]) || !isfinite(xyz[2]))
    return loc_fail(r, loc, "point", pf->npoints, "has a coordinate that is not finite");
  if (pf->npoints >= RD_MAXCOUNT) {
    snprintf(r->err, r->errlen, "%s: more points than the limit of %u", r->name, RD_MAXCOUNT);
    return VF_RD_LIMIT;
  }
  /* the three arrays grow in step (the same doubling from the same capacity) */
  size_t need = (size_t)pf->npoints + 1, c1 = pf->cap_pt, c2 = pf->cap_pt, c3 = pf->cap_pt;
  if (vf_rd_grow((void **)&pf->xyz, &c1, need, 3 * sizeof(double)) ||
      vf_rd_grow((void **)&pf->pmarker, &c2, need, sizeof(int32_t)) ||
      vf_rd_grow((void **)&pf->ploc, &c3, need, sizeof(uint64_t)))
    return oom(r);
  pf->cap_pt = c1;
  memcpy(pf->xyz + 3 * (size_t)pf->npoints, xyz, 3 * sizeof(double));
  pf->pmarker[pf->npoints] = marker;
  pf->ploc[pf->npoints] = loc;
  if (id) *id = pf->npoints;
  pf->npoints++;
  return 0;
}

int vf_rd_facet(vf_rd *r, uint32_t npolys, const uint32_t *sizes, const uint32_t *verts,
                uint32_t nholes, const double *holes, int32_t marker, uint64_t loc) {
  vf_plcfile *pf = r->pf;
  uint64_t nv = 0;
  for (uint32_t i = 0; i < npolys; i++) nv += sizes[i];
  for (uint64_t i = 0; i < nv; i++)
    if (verts[i] >= pf->npoints) return loc_fail(r, loc, "facet", pf->nfacets, "names a point that does not exist");
  for (uint64_t i = 0; i < 3 * (uint64_t)nholes; i++)
    if (!isfinite(holes[i])) return loc_fail(r, loc, "facet", pf->nfacets, "has a hole point that is not finite");
  if (pf->nfacets >= RD_MAXCOUNT || pf->nverts + nv >= UINT32_MAX ||
      (uint64_t)pf->npolys + npolys >= UINT32_MAX || (uint64_t)pf->nfholes + nholes >= UINT32_MAX) {
    snprintf(r->err, r->errlen, "%s: more facets or facet vertices than the limit", r->name);
    return VF_RD_LIMIT;
  }
  size_t nf = (size_t)pf->nfacets + 1, c1 = pf->cap_f, c2 = pf->cap_f, c3 = pf->cap_f;
  size_t c4 = pf->cap_f;
  if (vf_rd_grow((void **)&pf->fpoly, &c1, nf + 1, sizeof(uint32_t)) ||
      vf_rd_grow((void **)&pf->fhole, &c2, nf + 1, sizeof(uint32_t)) ||
      vf_rd_grow((void **)&pf->fmarker, &c3, nf + 1, sizeof(int32_t)) ||
      vf_rd_grow((void **)&pf->floc, &c4, nf + 1, sizeof(uint64_t)) ||
      vf_rd_grow((void **)&pf->pvert, &pf->cap_pv, (size_t)pf->npolys + npolys + 1, sizeof(uint32_t)) ||
      vf_rd_grow((void **)&pf->vert, &pf->cap_v, (size_t)(pf->nverts + nv) + 1, sizeof(uint32_t)) ||
      vf_rd_grow((void **)&pf->fhole_xyz, &pf->cap_fh, (size_t)pf->nfholes + nholes + 1,
                 3 * sizeof(double)))
    return oom(r);
  pf->cap_f = c1; /* the four per-facet arrays grow in step */
  if (pf->nfacets == 0) {
    pf->fpoly[0] = pf->fhole[0] = pf->pvert[0] = 0;
  }
  memcpy(pf->vert + pf->nverts, verts, (size_t)nv * sizeof(uint32_t));
  for (uint32_t i = 0; i < npolys; i++)
    pf->pvert[pf->npolys + i + 1] = pf->pvert[pf->npolys + i] + sizes[i];
  if (nholes) memcpy(pf->fhole_xyz + 3 * (size_t)pf->nfholes, holes, 3 * (size_t)nholes * sizeof(double));
  pf->nverts += (uint32_t)nv;
  pf->npolys += npolys;
  pf->nfholes += nholes;
  pf->fmarker[pf->nfacets] = marker;
  pf->floc[pf->nfacets] = loc;
  pf->nfacets++;
  pf->fpoly[pf->nfacets] = pf->npolys;
  pf->fhole[pf->nfacets] = pf->nfholes;
  return 0;
}

int vf_rd_segment(vf_rd *r, uint32_t a, uint32_t b, int32_t marker, uint64_t loc) {
  vf_plcfile *pf = r->pf;
  if (a >= pf->npoints || b >= pf->npoints)
    return loc_fail(r, loc, "segment", pf->nsegs, "names a point that does not exist");
  if (pf->nsegs >= RD_MAXCOUNT) {
    snprintf(r->err, r->errlen, "%s: more segments than the limit", r->name);
    return VF_RD_LIMIT;
  }
  size_t need = (size_t)pf->nsegs + 1, c1 = pf->cap_s, c2 = pf->cap_s, c3 = pf->cap_s;
  if (vf_rd_grow((void **)&pf->seg, &c1, need, 2 * sizeof(uint32_t)) ||
      vf_rd_grow((void **)&pf->smarker, &c2, need, sizeof(int32_t)) ||
      vf_rd_grow((void **)&pf->sloc, &c3, need, sizeof(uint64_t)))
    return oom(r);
  pf->cap_s = c1;
  pf->seg[2 * (size_t)pf->nsegs] = a;
  pf->seg[2 * (size_t)pf->nsegs + 1] = b;
  pf->smarker[pf->nsegs] = marker;
  pf->sloc[pf->nsegs] = loc;
  pf->nsegs++;
  return 0;
}

int vf_rd_vhole(vf_rd *r, const double xyz[3]) {
  vf_plcfile *pf = r->pf;
  if (!isfinite(xyz[0]) || !isfinite(xyz[1]) || !isfinite(xyz[2]))
    return vf_rd_fail(r, VF_RD_BAD, "hole point is not finite");
  if (vf_rd_grow((void **)&pf->vhole_xyz, &pf->cap_vh, (size_t)pf->nvholes + 1, 3 * sizeof(double)))
    return oom(r);
  memcpy(pf->vhole_xyz + 3 * (size_t)pf->nvholes++, xyz, 3 * sizeof(double));
  return 0;
}

int vf_rd_region(vf_rd *r, const double xyz[3], double attr, double maxvol) {
  vf_plcfile *pf = r->pf;
  if (!isfinite(xyz[0]) || !isfinite(xyz[1]) || !isfinite(xyz[2]) || !isfinite(attr) ||
      isnan(maxvol))
    return vf_rd_fail(r, VF_RD_BAD, "region point or attribute is not finite");
  size_t need = (size_t)pf->nregions + 1, c1 = pf->cap_r, c2 = pf->cap_r, c3 = pf->cap_r;
  if (vf_rd_grow((void **)&pf->region_xyz, &c1, need, 3 * sizeof(double)) ||
      vf_rd_grow((void **)&pf->region_attr, &c2, need, sizeof(double)) ||
      vf_rd_grow((void **)&pf->region_maxvol, &c3, need, sizeof(double)))
    return oom(r);
  pf->cap_r = c1;
  memcpy(pf->region_xyz + 3 * (size_t)pf->nregions, xyz, 3 * sizeof(double));
  pf->region_attr[pf->nregions] = attr;
  pf->region_maxvol[pf->nregions] = maxvol;
  pf->nregions++;
  return 0;
}

/* ------------------------------------------------------------ entry */

void vf_plcfile_free(vf_plcfile *pf) {
  void *a[] = {pf->xyz,     pf->pmarker, pf->ploc,      pf->fpoly,     pf->pvert,
               pf->vert,    pf->fmarker, pf->floc,      pf->fhole,     pf->fhole_xyz,
               pf->seg,     pf->smarker, pf->sloc,      pf->vhole_xyz, pf->region_xyz,
               pf->region_attr, pf->region_maxvol};
  for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) free(a[i]);
  memset(pf, 0, sizeof *pf);
}

/* The format of an extension (or, with names, also "medit"), -1 when unknown. */
static int format_of(const char *ext, int names) {
  static const char *const exts[] = {"node", "poly", "smesh", "off", "stl", "ply", "obj", "mesh"};
  for (int i = 0; i < 8; i++)
    if (vf_rd_is(ext, strlen(ext), exts[i])) return i;
  return names && vf_rd_is(ext, strlen(ext), "medit") ? 7 : -1;
}

/* Parses data[0..size) (data[size] == 0) as format fmt. */
static int parse(vf_plcfile *pf, const char *name, int fmt, const char *data, size_t size,
                 const char *path_for_node, char *err, size_t errlen) {
  vf_rd r;
  vf_rd_init(&r, name, data, size, (fmt == 4 || fmt == 5) ? 0 : '#', pf, err, errlen);
  switch (fmt) {
  case 0: return vf_rd_node(&r);
  case 1: return vf_rd_poly(&r, path_for_node);
  case 2: return vf_rd_smesh(&r, path_for_node);
  case 3: return vf_rd_off(&r);
  case 4: return vf_rd_stl(&r, (const unsigned char *)data, size);
  case 5: return vf_rd_ply(&r, (const unsigned char *)data, size);
  case 6: return vf_rd_obj(&r);
  default: return vf_rd_medit(&r);
  }
}

int vf_plcfile_read(vf_plcfile *pf, const char *path, char *err, size_t errlen) {
  memset(pf, 0, sizeof *pf);
  pf->firstnumber = 1;
  const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
  int fmt = dot && !(slash && dot < slash) ? format_of(dot + 1, 0) : -1;
  if (fmt < 0) {
    snprintf(err, errlen, "%s: unknown PLC format (expected .node .poly .smesh .off .stl .ply "
                          ".obj .mesh)", path);
    return VF_RD_BAD;
  }
  char *data;
  size_t size;
  if (vf_text_slurp(path, &data, &size, err, errlen)) return VF_RD_BAD;
  int rc = parse(pf, path, fmt, data, size, path, err, errlen);
  free(data);
  if (rc) vf_plcfile_free(pf);
  return rc;
}

int vf_plcfile_read_mem(vf_plcfile *pf, const char *name, const char *format, const void *data,
                        size_t size, char *err, size_t errlen) {
  memset(pf, 0, sizeof *pf);
  pf->firstnumber = 1;
  int fmt = format_of(format, 1);
  if (fmt < 0) {
    snprintf(err, errlen, "%s: unknown PLC format '%s'", name, format);
    return VF_RD_BAD;
  }
  char *copy = malloc(size + 1); /* the parsers want a NUL after the data */
  if (!copy) {
    snprintf(err, errlen, "%s: out of memory while reading", name);
    return VF_RD_LIMIT;
  }
  if (size) memcpy(copy, data, size);
  copy[size] = '\0';
  int rc = parse(pf, name, fmt, copy, size, NULL, err, errlen);
  free(copy);
  if (rc) vf_plcfile_free(pf);
  return rc;
}

const char *vf_plcfile_where(const vf_plcfile *pf, const char *plc_path, char kind, uint32_t i,
                             char *buf, size_t n) {
  const char *file = plc_path;
  uint64_t loc = 0;
  if (kind == 'p' && i < pf->npoints) {
    loc = pf->ploc[i];
    if (pf->points_from_node) file = pf->node_path;
  } else if (kind == 'f' && i < pf->nfacets) {
    loc = pf->floc[i];
  } else if (kind == 's' && i < pf->nsegs) {
    loc = pf->sloc[i];
  }
  if (pf->binary)
    snprintf(buf, n, "%s:offset %llu", file, (unsigned long long)loc);
  else
    snprintf(buf, n, "%s:%llu", file, (unsigned long long)loc);
  return buf;
}
