/* io_text.c -- the shared tokenizer: blanks, comments, CRLF, line numbers,
 * strict number parsing. */
#include "io_text.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Longest numeric token parsed; longer ones are refused, not truncated. */
#define IO_NUMLEN 400

void io_text_init(io_text *t, cdt3_ctx *ctx, const char *name, const char *data, size_t size,
                  char comment) {
  t->ctx = ctx;
  t->name = name;
  t->p = data;
  t->end = data + size;
  t->line = 1;
  t->tok_line = 0;
  t->comment = comment;
  t->cross = 0;
}

/* Blanks inside a line. '\r' counts as one, so CRLF files read like LF ones;
 * NUL bytes are not blanks, they make the token they are in invalid. */
static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

int io_text_inline(io_text *t) {
  while (t->p < t->end && is_blank(*t->p)) t->p++;
  if (t->p < t->end && t->comment && *t->p == t->comment)
    while (t->p < t->end && *t->p != '\n') t->p++;
  return t->p < t->end && *t->p != '\n';
}

int io_text_skip_blank(io_text *t) {
  for (;;) {
    if (io_text_inline(t)) return 1;
    if (t->p >= t->end) return 0;
    t->p++; /* the '\n' */
    if (t->line < UINT32_MAX) t->line++;
  }
}

void io_text_next_line(io_text *t) {
  while (t->p < t->end && *t->p != '\n') t->p++;
  if (t->p < t->end) {
    t->p++;
    if (t->line < UINT32_MAX) t->line++;
  }
}

int io_text_token(io_text *t, const char **s, size_t *n) {
  if (!(t->cross ? io_text_skip_blank(t) : io_text_inline(t))) return 0;
  const char *b = t->p;
  while (t->p < t->end && !is_blank(*t->p) && *t->p != '\n' &&
         !(t->comment && *t->p == t->comment))
    t->p++;
  *s = b;
  *n = (size_t)(t->p - b);
  t->tok_line = t->line;
  return 1;
}

static cdt3_status verror_at(io_text *t, uint32_t line, const char *fmt, va_list ap)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 0)))
#endif
    ;
static cdt3_status verror_at(io_text *t, uint32_t line, const char *fmt, va_list ap) {
  char msg[CORE_ERRLEN];
  vsnprintf(msg, sizeof msg, fmt, ap);
  return core_error(t->ctx, CDT3_EINPUT, "%s:%u: %s", t->name, line ? line : 1, msg);
}

cdt3_status io_text_error(io_text *t, const char *fmt, ...) {
  va_list ap;
  uint32_t line = t->tok_line;
  if (!line) { /* no token yet: the current line, or at the end the last line there is */
    line = t->line;
    if (t->p >= t->end && line > 1 && t->end[-1] == '\n') line--;
  }
  va_start(ap, fmt);
  cdt3_status st = verror_at(t, line, fmt, ap);
  va_end(ap);
  return st;
}

cdt3_status io_text_error_at(io_text *t, uint32_t line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  cdt3_status st = verror_at(t, line, fmt, ap);
  va_end(ap);
  return st;
}

void io_show(const char *s, size_t n, char *buf, size_t cap) {
  size_t k = 0, lim = n > 32 ? 32 : n;
  for (size_t i = 0; i < lim && k + 1 < cap; i++) {
    unsigned char c = (unsigned char)s[i];
    buf[k++] = (c >= 32 && c < 127) ? (char)c : '?';
  }
  if (n > lim && k + 4 < cap) {
    memcpy(buf + k, "...", 3);
    k += 3;
  }
  buf[k] = '\0';
}

/* Clinger's fast path: a plain decimal [+-]digits[.digits][(e|E)[+-]digits]
 * whose significant digits w < 2^53 and whose decimal exponent e has
 * |e| <= 22 is w * 10^e or w / 10^-e, one correctly rounded operation on two
 * exact doubles: what strtod returns. 1 when it applies (*out set), else 0
 * (strtod decides, also what is no number). */
static int parse_fast(const char *s, size_t n, double *out) {
  static const double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                 1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  size_t i = 0;
  int neg = 0, nd = 0, digits = 0;
  long e = 0;
  uint64_t w = 0;
  if (i < n && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
  for (int frac = 0; frac < 2; frac++) {
    if (frac) {
      if (i >= n || s[i] != '.') break;
      i++;
    }
    for (; i < n && s[i] >= '0' && s[i] <= '9'; i++, digits++) {
      if (w == 0 && s[i] == '0') {
        e -= frac; /* a leading zero: no significant digit */
        continue;
      }
      if (++nd > 19) return 0;
      w = 10 * w + (uint64_t)(s[i] - '0');
      e -= frac;
    }
  }
  if (!digits) return 0;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    i++;
    int eneg = 0, ed = 0;
    long x = 0;
    if (i < n && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
    for (; i < n && s[i] >= '0' && s[i] <= '9'; i++, ed++)
      if (ed < 6) x = 10 * x + (s[i] - '0');
    if (!ed || ed >= 6) return 0;
    e += eneg ? -x : x;
  }
  if (i != n || w >> 53) return 0;
  double v = (double)w; /* exact */
  if (w && (e < -22 || e > 22)) return 0;
  if (w) v = e >= 0 ? v * p10[e] : v / p10[-e];
  *out = neg ? -v : v;
  return 1;
}

int io_parse_double(const char *s, size_t n, double *out) {
  char buf[IO_NUMLEN + 1];
  if (n == 0 || n > IO_NUMLEN) return 1;
  if (parse_fast(s, n, out)) return 0;
  memcpy(buf, s, n);
  buf[n] = '\0';
  /* strtod would skip leading blanks and stop at a NUL; neither may hide junk. */
  if (memchr(buf, '\0', n) || is_blank(buf[0]) || buf[0] == '\n') return 1;
  char *e;
  errno = 0;
  double v = strtod(buf, &e);
  if (e != buf + n) return 1;
  *out = v;
  return 0;
}

int io_parse_int(const char *s, size_t n, int64_t *out) {
  size_t i = 0;
  int neg = 0;
  if (n && (s[0] == '+' || s[0] == '-')) {
    neg = s[0] == '-';
    i = 1;
  }
  if (i == n) return 1;
  uint64_t v = 0;
  for (; i < n; i++) {
    if (s[i] < '0' || s[i] > '9') return 1;
    unsigned d = (unsigned)(s[i] - '0');
    if (v > (UINT64_C(9223372036854775808) - d) / 10) return 2; /* beyond int64 */
    v = 10 * v + d;
  }
  if (!neg && v > (uint64_t)INT64_MAX) return 2;
  *out = neg ? (v == UINT64_C(9223372036854775808) ? INT64_MIN : -(int64_t)v) : (int64_t)v;
  return 0;
}

/* Fetches the next token or reports "expected WHAT". */
static cdt3_status need(io_text *t, const char *what, const char **s, size_t *n) {
  if (io_text_token(t, s, n)) return CDT3_OK;
  if (t->p >= t->end)
    return io_text_error(t, "unexpected end of file: expected %s", what);
  return io_text_error_at(t, t->line, "expected %s before the end of the line", what);
}

cdt3_status io_get_double(io_text *t, const char *what, double *out) {
  const char *s;
  size_t n;
  char show[48];
  cdt3_status st = need(t, what, &s, &n);
  if (st) return st;
  if (io_parse_double(s, n, out)) {
    io_show(s, n, show, sizeof show);
    return io_text_error(t, "%s: '%s' is not a number", what, show);
  }
  if (!isfinite(*out)) {
    io_show(s, n, show, sizeof show);
    return io_text_error(t, "%s: '%s' is not a finite number", what, show);
  }
  return CDT3_OK;
}

cdt3_status io_get_int(io_text *t, const char *what, int64_t *out) {
  const char *s;
  size_t n;
  char show[48];
  cdt3_status st = need(t, what, &s, &n);
  if (st) return st;
  int rc = io_parse_int(s, n, out);
  if (rc) {
    io_show(s, n, show, sizeof show);
    return io_text_error(t, rc == 2 ? "%s: '%s' is out of range" : "%s: '%s' is not an integer",
                         what, show);
  }
  return CDT3_OK;
}

cdt3_status io_get_i32(io_text *t, const char *what, int32_t *out) {
  int64_t v;
  cdt3_status st = io_get_int(t, what, &v);
  if (st) return st;
  if (v < INT32_MIN || v > INT32_MAX)
    return io_text_error(t, "%s: %lld is out of range", what, (long long)v);
  *out = (int32_t)v;
  return CDT3_OK;
}

cdt3_status io_get_count(io_text *t, const char *what, uint32_t *out) {
  int64_t v;
  cdt3_status st = io_get_int(t, what, &v);
  if (st) return st;
  if (v < 0) return io_text_error(t, "%s: %lld is negative", what, (long long)v);
  if (v >= UINT32_MAX) {
    io_text_error(t, "%s: %lld is beyond this library's limit of %u", what, (long long)v,
                  UINT32_MAX - 1);
    return CDT3_ELIMIT;
  }
  *out = (uint32_t)v;
  return CDT3_OK;
}

cdt3_status io_get_word(io_text *t, const char *what, char *buf, size_t cap) {
  const char *s;
  size_t n;
  char show[48];
  cdt3_status st = need(t, what, &s, &n);
  if (st) return st;
  if (n + 1 > cap || memchr(s, '\0', n)) {
    io_show(s, n, show, sizeof show);
    return io_text_error(t, "%s: '%s' is not a known word", what, show);
  }
  memcpy(buf, s, n);
  buf[n] = '\0';
  return CDT3_OK;
}

/* ---------------------------------------------------------------- %.17g */

#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 g17_u128;

char *io_put_g17(char *p, double x) {
  double ax = fabs(x);
  if (!(ax >= 1e-5 && ax < 1e17)) return p + snprintf(p, IO_G17_MAX, "%.17g", x);
  /* ax = m 2^ex exactly, m < 2^53 */
  int e;
  double fr = frexp(ax, &e);
  uint64_t m = (uint64_t)ldexp(fr, 53);
  int ex = e - 53;
  /* X: the decimal exponent of the first digit; N = round(ax 10^(16 - X))
   * must have 17 digits, else X was off by one */
  int X = (int)floor(log10(ax));
  uint64_t N = 0;
  for (int round = 0; round < 3; round++) {
    int k = 16 - X;
    if (k < 0 || k > 21) return p + snprintf(p, IO_G17_MAX, "%.17g", x);
    g17_u128 v = m, five = 1;
    for (int i = 0; i < k; i++) five *= 5;
    v *= five; /* < 2^53 5^21 < 2^102 */
    int sh = ex + k; /* ax 10^k = v 2^sh */
    if (sh >= 0) {
      v <<= sh;
    } else {
      int s = -sh;
      g17_u128 q = v >> s, r = v - (q << s), half = (g17_u128)1 << (s - 1);
      if (r > half || (r == half && (q & 1))) q++;
      v = q;
    }
    N = (uint64_t)v;
    if (N >= 100000000000000000ull)
      X++;
    else if (N < 10000000000000000ull)
      X--;
    else
      break;
    N = 0;
  }
  if (!N) return p + snprintf(p, IO_G17_MAX, "%.17g", x);
  char d[17];
  for (int i = 16; i >= 0; i--) d[i] = (char)('0' + N % 10), N /= 10;
  int nd = 17; /* significant digits left after dropping trailing zeros */
  while (nd > 1 && d[nd - 1] == '0') nd--;
  if (x < 0) *p++ = '-';
  if (X < -4) { /* %e style: d.ddd e-XX */
    *p++ = d[0];
    if (nd > 1) {
      *p++ = '.';
      for (int i = 1; i < nd; i++) *p++ = d[i];
    }
    int a = -X;
    *p++ = 'e', *p++ = '-', *p++ = (char)('0' + a / 10), *p++ = (char)('0' + a % 10);
    return p;
  }
  if (X < 0) { /* 0.000ddd */
    *p++ = '0', *p++ = '.';
    for (int i = 0; i < -X - 1; i++) *p++ = '0';
    for (int i = 0; i < nd; i++) *p++ = d[i];
    return p;
  }
  for (int i = 0; i <= X; i++) *p++ = d[i];
  if (nd > X + 1) {
    *p++ = '.';
    for (int i = X + 1; i < nd; i++) *p++ = d[i];
  }
  return p;
}
#else
char *io_put_g17(char *p, double x) { return p + snprintf(p, IO_G17_MAX, "%.17g", x); }
#endif
