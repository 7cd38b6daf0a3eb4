/* vf_rd.h -- internals of the verifier's PLC readers (vf_plcfile.h): a cursor
 * over a whole file held in memory (data[size] must be a NUL), the typed token
 * getters every text format uses, and the builder that appends points,
 * facets, segments, holes and regions to a vf_plcfile. Every failure writes
 * "FILE:LINE: what" (or "FILE:offset N: what") into the reader's message
 * buffer once and returns VF_RD_BAD or VF_RD_LIMIT; callers just return it. */
#ifndef VF_RD_H
#define VF_RD_H

#include "vf_plcfile.h"

#include <stddef.h>
#include <stdint.h>

typedef struct vf_rd {
  const char *name;       /* file name in messages */
  const char *s, *p, *end; /* data, cursor, end (end[0] == '\0') */
  uint64_t line;          /* 1-based line of p */
  uint64_t tline;         /* line of the last token taken, 0 before any */
  char comment;           /* comment character or 0 */
  int cross;              /* tokens may be taken from later lines */
  char *err;
  size_t errlen;
  vf_plcfile *pf;
} vf_rd;

void vf_rd_init(vf_rd *r, const char *name, const char *data, size_t size, char comment,
                vf_plcfile *pf, char *err, size_t errlen);

/* 1 when a token follows on the current line (blanks and a comment skipped). */
int vf_rd_inline(vf_rd *r);
/* 1 when a token follows anywhere (blank lines and comments skipped). */
int vf_rd_more(vf_rd *r);
/* Leaves the current line (whatever is left on it). */
void vf_rd_eol(vf_rd *r);
/* The next token (on this line; on any later one when r->cross): 0 none. */
int vf_rd_tok(vf_rd *r, const char **t, size_t *n);

#if defined(__GNUC__)
#define VF_RD_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define VF_RD_PRINTF(f, a)
#endif
/* Messages, each returning its code: at the last token's line (vf_rd_fail,
 * code VF_RD_BAD or VF_RD_LIMIT), at a given line, at a byte offset. */
int vf_rd_fail(vf_rd *r, int code, const char *fmt, ...) VF_RD_PRINTF(3, 4);
int vf_rd_fail_at(vf_rd *r, uint64_t line, const char *fmt, ...) VF_RD_PRINTF(3, 4);
int vf_rd_fail_off(vf_rd *r, size_t off, const char *fmt, ...) VF_RD_PRINTF(3, 4);

/* Whole-token parsers: 0 ok; 1 not a number; 2 out of range (integers).
 * A double token must be followed by a byte that ends tokens (the data's
 * final NUL at the latest): it is parsed in place. */
int vf_rd_parse_double(const char *t, size_t n, double *x);
int vf_rd_parse_int(const char *t, size_t n, int64_t *v);
/* A token for a message (at most 32 characters, unprintables as '?'). */
const char *vf_rd_show(const char *t, size_t n, char *buf, size_t cap);

/* Typed getters for the next token (what names it in messages). */
int vf_rd_double(vf_rd *r, const char *what, double *x); /* finite */
int vf_rd_int(vf_rd *r, const char *what, int64_t *v);
int vf_rd_i32(vf_rd *r, const char *what, int32_t *v);
int vf_rd_count(vf_rd *r, const char *what, uint32_t *v); /* 0 .. 2^32-2 (else LIMIT) */
/* A word of at most cap-1 bytes. */
int vf_rd_word(vf_rd *r, const char *what, char *buf, size_t cap);
/* 1 when token t of n bytes is w, ignoring ASCII case. */
int vf_rd_is(const char *t, size_t n, const char *w);

/* Builder (indices already checked against npoints). Return VF_RD_OK or a
 * failure (reported at location loc: a line, or an offset when binary). */
int vf_rd_point(vf_rd *r, const double xyz[3], int32_t marker, uint64_t loc, uint32_t *id);
int vf_rd_facet(vf_rd *r, uint32_t npolys, const uint32_t *sizes, const uint32_t *verts,
                uint32_t nholes, const double *holes, int32_t marker, uint64_t loc);
int vf_rd_segment(vf_rd *r, uint32_t a, uint32_t b, int32_t marker, uint64_t loc);
int vf_rd_vhole(vf_rd *r, const double xyz[3]);
int vf_rd_region(vf_rd *r, const double xyz[3], double attr, double maxvol);
/* Grows *a (element size es, capacity *cap) to hold need elements. 0 / -1. */
int vf_rd_grow(void **a, size_t *cap, size_t need, size_t es);

/* The readers, one per format (r is set up over the file's data). */
int vf_rd_node(vf_rd *r);
int vf_rd_poly(vf_rd *r, const char *path);
int vf_rd_smesh(vf_rd *r, const char *path);
int vf_rd_off(vf_rd *r);
int vf_rd_obj(vf_rd *r);
int vf_rd_medit(vf_rd *r);
int vf_rd_stl(vf_rd *r, const unsigned char *d, size_t size);
int vf_rd_ply(vf_rd *r, const unsigned char *d, size_t size);

#endif
