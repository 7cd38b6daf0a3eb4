/* vf_text.h -- line-oriented reading of TetGen-style text files, streamed
 * through one small buffer (a file is never held whole: big files would cost
 * their size in fresh memory). '#' starts a comment, blank lines are skipped,
 * CRLF accepted. Errors are formatted "FILE:LINE: what is wrong" into the
 * caller's buffer. */
#ifndef VF_TEXT_H
#define VF_TEXT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct vf_text {
  const char *path;
  FILE *f;
  char *buf;      /* data in [0, len), buf[len] = '\0'; lines are not modified */
  size_t cap, len, pos;
  size_t hash;    /* hash_ok: no '#' from the current line's start to hash, */
  int hash_ok, hash_real; /* a '#' when hash_real (vf_text_next) */
  int eof;
  char *p, *le;   /* the current line's unread tokens are in [p, le) */
  uint64_t line;  /* 1-based number of the current line */
  char head[40];  /* the file's first bytes, NUL-terminated */
  char *err;
  size_t errlen;
} vf_text;

/* Opens path for reading. 0 ok; -1 (message "PATH: cannot open: ..." in err)
 * when it cannot be read. err/errlen are kept for later messages. */
int vf_text_open(vf_text *t, const char *path, char *err, size_t errlen);
void vf_text_close(vf_text *t);
/* Moves to the next line that holds data; 0 at end of file, -1 on a read
 * error or out of memory (message set). */
int vf_text_next(vf_text *t);
/* Next token of the current line as an integer / a double (strtod, correctly
 * rounded). 0 ok, 1 no more tokens on the line, -1 malformed (message set). */
int vf_text_int(vf_text *t, long long *out, const char *what);
int vf_text_double(vf_text *t, double *out, const char *what);
/* The whole rest of the current line as exactly n plain unsigned decimals of
 * at most 15 digits each (no sign, no '.'), separated and followed by
 * separators only: then 1, the values in out[0..n) and the line consumed --
 * what n calls of vf_text_int and vf_text_row_end would give. Otherwise 0
 * and nothing consumed (the general getters then decide). */
int vf_text_uints(vf_text *t, long long *out, int n);
/* The next line, when it is exactly n plain unsigned decimals as
 * vf_text_uints reads them, ended by a '\n' in the data already read: then 1,
 * the values in out[0..n) and the line counted and consumed -- what
 * vf_text_next and vf_text_uints would give. Otherwise 0 and nothing
 * consumed (vf_text_next then goes on). */
int vf_text_uints_row(vf_text *t, long long *out, int n);
/* 0 when the current line has no token left; else -1 with "PATH:LINE: what:
 * unexpected data after ..." (a row longer than its header declares). */
int vf_text_row_end(vf_text *t, const char *what);
/* 0 when no data line follows (comments and blank lines may); else -1 with
 * "PATH:LINE: data beyond the n rows the header declares". */
int vf_text_no_more(vf_text *t, uint64_t n);
/* Sets "PATH:LINE: msg" and returns -1. */
int vf_text_fail(vf_text *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Reads a whole (small) file into *buf (malloc'd, NUL-terminated; the caller
 * frees it). 0 ok; -1 with "PATH: cannot open/read ..." in err. */
int vf_text_slurp(const char *path, char **buf, size_t *len, char *err, size_t errlen);

#endif
