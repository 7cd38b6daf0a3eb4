/* io_text.h -- a tokenizer over an in-memory text buffer with line tracking,
 * shared by every text reader. Never reads past the buffer (it need not be
 * NUL-terminated); every error is "NAME:LINE: what is wrong" with the 1-based
 * line of the offending token. Internal to algo/io. */
#ifndef CDT3_IO_TEXT_H
#define CDT3_IO_TEXT_H

#include "core.h"

#include <stddef.h>
#include <stdint.h>

typedef struct io_text {
  cdt3_ctx *ctx;
  const char *name;     /* file name for messages, as the caller gave it */
  const char *p, *end;  /* cursor and end of the buffer */
  uint32_t line;        /* 1-based line of p */
  uint32_t tok_line;    /* line of the last token read (0 before the first) */
  char comment;         /* comment character ('#'), 0 when the format has none */
  int cross;            /* nonzero: typed getters may continue on later lines */
} io_text;

/* Reads a text-format PLC: a new PLC named name, a cursor over data ('#'
 * comments), body fills the PLC. *out on success; on failure nothing is kept. */
typedef cdt3_status (*io_text_body)(io_text *t, cdt3_plc *plc);
cdt3_status io_read_text_plc(cdt3_ctx *ctx, const char *name, const char *data, size_t size,
                             io_text_body body, cdt3_plc **out);

/* Starts a cursor at the beginning of data[0..size). */
void io_text_init(io_text *t, cdt3_ctx *ctx, const char *name, const char *data, size_t size,
                  char comment);

/* Skips blanks and a comment on the current line; 1 if a token follows on
 * this line, 0 at the end of the line or of the buffer. */
int io_text_inline(io_text *t);
/* Skips blanks, comments and line ends; 1 if a token follows, 0 at the end. */
int io_text_skip_blank(io_text *t);
/* Drops the rest of the current line (extra tokens included) and moves to
 * the start of the next line. */
void io_text_next_line(io_text *t);
/* The next token (on this line, or on a later one when t->cross): its start
 * and length; 0 when there is none. Records its line in t->tok_line. */
int io_text_token(io_text *t, const char **s, size_t *n);

/* Error at the last token's line: sets the context message to
 * "NAME:LINE: <fmt>" and returns CDT3_EINPUT. */
cdt3_status io_text_error(io_text *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Same at an explicit line. */
cdt3_status io_text_error_at(io_text *t, uint32_t line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Typed getters: read the next token as WHAT (used in messages: "expected
 * WHAT", "WHAT: 'x' is not a number"). Missing token, junk, out-of-range or
 * non-finite values are CDT3_EINPUT with the token's line. */
cdt3_status io_get_double(io_text *t, const char *what, double *out);     /* finite only */
cdt3_status io_get_int(io_text *t, const char *what, int64_t *out);       /* decimal integer */
cdt3_status io_get_i32(io_text *t, const char *what, int32_t *out);       /* fits int32 */
cdt3_status io_get_count(io_text *t, const char *what, uint32_t *out);    /* 0 .. UINT32_MAX-1 */
/* A word token copied into buf (cap bytes, NUL-terminated); CDT3_EINPUT when
 * missing or longer than cap-1. */
cdt3_status io_get_word(io_text *t, const char *what, char *buf, size_t cap);

/* Parses s[0..n) as a whole double / decimal integer; 0 on success. */
int io_parse_double(const char *s, size_t n, double *out);
int io_parse_int(const char *s, size_t n, int64_t *out);
/* Copies a token for a message: at most 32 characters, unprintables as '?'. */
void io_show(const char *s, size_t n, char *buf, size_t cap);

/* Writes x at p exactly as snprintf's "%.17g" (C locale) would, NUL not
 * included; returns the end. At most IO_G17_MAX bytes. Coordinates in
 * [1e-5, 1e17) in magnitude take an exact integer path (the 17 digits are
 * the correctly rounded x * 10^k, ties to even, in 128-bit arithmetic),
 * others snprintf. */
#define IO_G17_MAX 32
char *io_put_g17(char *p, double x);

#endif
