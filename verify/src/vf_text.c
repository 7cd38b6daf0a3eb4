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
/* Zero bytes kept after the data's NUL: 8-byte loads at any data position
 * stay inside the buffer and read defined bytes. */
#define VF_TEXT_PAD 8
#define VF_HASH_WIN 4096

static int fill(vf_text *t) {
  t->hash_ok = 0; /* the data move and grow */
  if (t->pos > 0) {
    memmove(t->buf, t->buf + t->pos, t->len - t->pos);
    t->len -= t->pos;
    t->pos = 0;
  }
  if (t->len == t->cap) {
    size_t nc = t->cap * 2;
    char *nb = nc > t->cap ? realloc(t->buf, nc + 1 + VF_TEXT_PAD) : NULL;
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
  memset(t->buf + t->len, 0, 1 + VF_TEXT_PAD);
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
  t->buf = malloc(t->cap + 1 + VF_TEXT_PAD);
  if (!t->buf) {
    snprintf(err, errlen, "%s: cannot read (out of memory)", path);
    vf_text_close(t);
    return -1;
  }
  memset(t->buf, 0, 1 + VF_TEXT_PAD);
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

/* The separators: ' ', '\t', '\r', '\v', '\f' and ','. */
static const unsigned char SEP[256] = {[' '] = 1, ['\t'] = 1, ['\r'] = 1,
                                       ['\v'] = 1, ['\f'] = 1, [','] = 1};

static int is_sep(char c) { return SEP[(unsigned char)c]; }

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
    /* '#' looked for in windows of VF_HASH_WIN bytes (at least the line), not
     * per line: no '#' lies in [s, hash) while the lines stay at or before
     * hash, which is a '#' when hash_real */
    size_t s0 = (size_t)(s - t->buf), e0 = (size_t)(e - t->buf);
    if (!t->hash_ok || t->hash < s0 || (!t->hash_real && t->hash < e0)) {
      size_t w = e0 - s0 > VF_HASH_WIN ? e0 - s0 : VF_HASH_WIN;
      if (w > t->len - s0) w = t->len - s0;
      char *h = memchr(s, '#', w);
      t->hash = h ? (size_t)(h - t->buf) : s0 + w;
      t->hash_real = h != NULL;
      t->hash_ok = 1;
    }
    if (t->hash_real && t->hash < e0) e = t->buf + t->hash;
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
  /* The line's end (le) holds '\n', '#' or the NUL after the data: no digit,
   * so the digit loops stop at le by themselves. The first 18 digits keep v
   * below 10^17 before each step: the bound is only looked at after them. */
  unsigned long long v = 0;
  const char *d0 = e;
  unsigned d;
  while ((d = (unsigned)(unsigned char)*e - '0') <= 9 && e - d0 < 18) {
    v = v * 10 + d;
    e++;
  }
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

/* The leading decimal digits of the 8 bytes at s (readable): how many
 * (0 .. 8), and their value in *v. Byte k of x is s[k]; a = x - '0' per byte
 * is exact below the first non-digit (no borrow reaches it), and a byte is a
 * non-digit exactly when its a is >= 10 (a + 0x76 sets bit 7, no carry out
 * for a < 0x80) or >= 0x80 (its own bit 7). */
static unsigned digits8(const char *s, uint64_t *v) {
  uint64_t x;
  memcpy(&x, s, 8);
  uint64_t a = x - 0x3030303030303030ULL;
  uint64_t bad = (a | (a + 0x7676767676767676ULL)) & 0x8080808080808080ULL;
  unsigned nd = bad ? (unsigned)__builtin_ctzll(bad) / 8 : 8;
  if (nd == 0) {
    *v = 0;
    return 0;
  }
  /* the nd digits to the top bytes, zeros below: an 8-digit number with
   * leading zeros, first character most significant */
  a <<= 8 * (8 - nd);
  a = (a * 10 + (a >> 8)) & 0x00FF00FF00FF00FFULL;
  a = (a * 100 + (a >> 16)) & 0x0000FFFF0000FFFFULL;
  a = (a * 10000 + (a >> 32)) & 0xFFFFFFFFULL;
  *v = a;
  return nd;
}

/* n plain unsigned decimals (up to 15 digits each) from s, each followed by
 * a separator or a stop ('\n', '#' or the buffer's NUL: neither a digit nor
 * a separator, so the scans stop there by themselves; the buffer's padding
 * makes the 8-byte loads safe): their values in out[0..n) and the position
 * after them and the separators that follow, or NULL (a longer number, or
 * another token: the general getters then decide). */
static const char *plain_uints(const char *s, long long *out, int n) {
  static const uint64_t p10[8] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000};
  for (int i = 0; i < n; i++) {
    while (is_sep(*s)) s++;
    uint64_t v, w;
    unsigned nd = digits8(s, &v);
    if (nd == 0) return NULL;
    s += nd;
    if (nd == 8) { /* up to 7 more digits; longer numbers go the general way */
      unsigned nw = digits8(s, &w);
      if (nw == 8) return NULL;
      v = v * p10[nw] + w;
      s += nw;
    }
    if (!is_sep(*s) && *s != '\n' && *s != '#' && *s != '\0') return NULL;
    out[i] = (long long)v;
  }
  while (is_sep(*s)) s++;
  return s;
}

int vf_text_uints(vf_text *t, long long *out, int n) {
  /* le holds '\n', '#' or the NUL after the data, and [p, le) none of them
   * but a NUL in the data, which stops the scan before le: refused */
  const char *s = plain_uints(t->p, out, n);
  if (!s || s < t->le) return 0;
  t->p = (char *)(uintptr_t)s;
  return 1;
}

int vf_text_uints_row(vf_text *t, long long *out, int n) {
  /* a line not complete in the buffer ends at the NUL after the data: no
   * '\n', refused */
  const char *s = plain_uints(t->buf + t->pos, out, n);
  if (!s || *s != '\n') return 0;
  /* digits and separators only up to its '\n': no '#', not blank, so
   * vf_text_next would stop at this line, and vf_text_uints read it so */
  t->pos = (size_t)(s - t->buf) + 1;
  t->line++;
  t->p = t->le = (char *)(uintptr_t)s;
  return 1;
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
