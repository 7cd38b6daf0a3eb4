/* vf_text.c -- TetGen-style text lines, streamed (see vf_text.h).
 *
 * The buffer holds whole lines only when they are consumed: a line cut by the
 * end of the data read so far is moved to the front and completed by the next
 * read; a line longer than the buffer doubles it. Tokens are parsed in place
 * without writing into the buffer: a line ends at '\n', at '#' or at the
 * sentinel '\0' after the data, and none of these can continue a number, so
 * strtod stops at the line's end by itself. */
#include "vf_text.h"

#include "vf_util.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#define VF_TEXT_CHUNK (1u << 20)

static int fill(vf_text *t) {
  if (t->pos > 0) {
    memmove(t->buf, t->buf + t->pos, t->len - t->pos);
    t->len -= t->pos;
    t->pos = 0;
  }
  if (t->len == t->cap) {
    size_t nc = t->cap * 2;
    char *nb = nc > t->cap ? realloc(t->buf, nc + 1) : NULL;
    if (!nb) {
      snprintf(t->err, t->errlen, "%s:%llu: out of memory for a line", t->path,
               (unsigned long long)t->line + 1);
      return -1;
    }
    t->buf = nb;
    t->cap = nc;
  }
  size_t r = fread(t->buf + t->len, 1, t->cap - t->len, t->f);
  t->len += r;
  t->buf[t->len] = '\0';
  if (r == 0) {
    if (ferror(t->f)) {
      snprintf(t->err, t->errlen, "%s: read error", t->path);
      return -1;
    }
    t->eof = 1;
  }
  return 0;
}

int vf_text_open(vf_text *t, const char *path, char *err, size_t errlen) {
  memset(t, 0, sizeof *t);
  t->path = path;
  t->err = err;
  t->errlen = errlen;
  if (errlen) err[0] = '\0';
  t->f = fopen(path, "rb");
  if (!t->f) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  t->cap = VF_TEXT_CHUNK;
  t->buf = malloc(t->cap + 1);
  if (!t->buf) {
    snprintf(err, errlen, "%s: cannot read (out of memory)", path);
    vf_text_close(t);
    return -1;
  }
  t->buf[0] = '\0';
  if (fill(t)) {
    vf_text_close(t);
    return -1;
  }
  size_t h = t->len < sizeof t->head - 1 ? t->len : sizeof t->head - 1;
  memcpy(t->head, t->buf, h);
  t->head[h] = '\0';
  return 0;
}

void vf_text_close(vf_text *t) {
  if (t->f) fclose(t->f);
  free(t->buf);
  t->f = NULL;
  t->buf = NULL;
}

static int is_sep(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == ',';
}

int vf_text_next(vf_text *t) {
  for (;;) {
    char *s = t->buf + t->pos, *end = t->buf + t->len;
    char *e = memchr(s, '\n', (size_t)(end - s));
    if (!e) {
      if (!t->eof) {
        if (fill(t)) return -1;
        continue;
      }
      if (s == end) {
        t->p = t->le = NULL;
        return 0;
      }
      e = end; /* last line without a newline: the sentinel ends it */
      t->pos = t->len;
    } else {
      t->pos = (size_t)(e - t->buf) + 1;
    }
    t->line++;
    char *hash = memchr(s, '#', (size_t)(e - s));
    if (hash) e = hash;
    while (s < e && is_sep(*s)) s++;
    if (s < e) {
      t->p = s;
      t->le = e;
      return 1;
    }
  }
}

int vf_text_fail(vf_text *t, const char *fmt, ...) {
  char msg[400];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  snprintf(t->err, t->errlen, "%s:%llu: %s", t->path, (unsigned long long)t->line, msg);
  return -1;
}

int vf_text_int(vf_text *t, long long *out, const char *what) {
  char *s = t->p, *le = t->le;
  while (s < le && is_sep(*s)) s++;
  t->p = s;
  if (s >= le) return 1;
  char *e = s;
  int neg = 0;
  if (*e == '-' || *e == '+') neg = *e++ == '-';
  if (e >= le || *e < '0' || *e > '9') return vf_text_fail(t, "%s: expected an integer", what);
  unsigned long long v = 0;
  while (e < le && *e >= '0' && *e <= '9') {
    if (v > 900000000000000000ULL) return vf_text_fail(t, "%s: integer too large", what);
    v = v * 10 + (unsigned long long)(*e++ - '0');
  }
  /* TetGen writes integers, but some tools write "3.0": accept an integral
   * decimal, reject anything else. */
  if (e < le && *e == '.') {
    e++;
    while (e < le && *e == '0') e++;
  }
  if (e < le && !is_sep(*e)) return vf_text_fail(t, "%s: expected an integer", what);
  *out = neg ? -(long long)v : (long long)v;
  t->p = e;
  return 0;
}

int vf_text_row_end(vf_text *t, const char *what) {
  const char *s = t->p;
  while (s < t->le && is_sep(*s)) s++;
  if (s < t->le) return vf_text_fail(t, "%s: unexpected data after the row's last column", what);
  return 0;
}

int vf_text_no_more(vf_text *t, uint64_t n) {
  int r = vf_text_next(t);
  if (r < 0) return -1;
  if (r > 0)
    return vf_text_fail(t, "data beyond the %llu rows the header declares", (unsigned long long)n);
  return 0;
}

int vf_text_double(vf_text *t, double *out, const char *what) {
  char *s = t->p, *le = t->le;
  while (s < le && is_sep(*s)) s++;
  t->p = s;
  if (s >= le) return 1;
  char *e;
  double v = vf_strtod(s, &e);
  /* strtod cannot pass the line's end ('\n', '#', '\0' end no number) */
  if (e == s || e > le || (e < le && !is_sep(*e)))
    return vf_text_fail(t, "%s: expected a number", what);
  if (v != v || v - v != 0) return vf_text_fail(t, "%s: not a finite number", what);
  /* ERANGE on underflow still gives the correctly rounded (subnormal) value. */
  *out = v;
  t->p = e;
  return 0;
}

int vf_text_slurp(const char *path, char **out, size_t *outlen, char *err, size_t errlen) {
  FILE *f = fopen(path, "rb");
  if (!f) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc(cap);
  while (buf) {
    if (n + 1 >= cap) {
      char *nb = cap < SIZE_MAX / 2 ? realloc(buf, cap * 2) : NULL;
      if (!nb) {
        free(buf);
        buf = NULL;
        break;
      }
      buf = nb;
      cap *= 2;
    }
    size_t r = fread(buf + n, 1, cap - 1 - n, f);
    n += r;
    if (r == 0) break;
  }
  int bad = !buf || ferror(f);
  fclose(f);
  if (bad) {
    snprintf(err, errlen, "%s: cannot read (%s)", path, buf ? "read error" : "out of memory");
    free(buf);
    return -1;
  }
  buf[n] = '\0';
  *out = buf;
  *outlen = n;
  return 0;
}
