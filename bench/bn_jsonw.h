/* bn_jsonw.h -- a streaming JSON writer: objects and arrays nest, commas and
 * string escapes are handled here. Every value call takes a key, which must be
 * NULL inside arrays and at the top, non-NULL inside objects. */
#ifndef BN_JSONW_H
#define BN_JSONW_H

#include <stdint.h>
#include <stdio.h>

#define BN_JW_MAXDEPTH 32

typedef struct bn_jw {
  FILE *f;
  int depth;
  int oneline; /* no newlines: one JSON value per line (JSON lines) */
  unsigned char nonempty[BN_JW_MAXDEPTH]; /* a value was written at this level */
} bn_jw;

void bn_jw_init(bn_jw *w, FILE *f);
/* As bn_jw_init, the whole value on one line (no newline written). */
void bn_jw_init_oneline(bn_jw *w, FILE *f);
void bn_jw_obj(bn_jw *w, const char *key); /* opens '{' */
void bn_jw_arr(bn_jw *w, const char *key); /* opens '[' */
void bn_jw_end(bn_jw *w);                  /* closes the innermost '{' or '[' */
/* A number; NAN and infinities are written as null (JSON has no such numbers). */
void bn_jw_num(bn_jw *w, const char *key, double v);
void bn_jw_u64(bn_jw *w, const char *key, uint64_t v);
void bn_jw_i64(bn_jw *w, const char *key, int64_t v);
void bn_jw_str(bn_jw *w, const char *key, const char *s); /* NULL writes null */
void bn_jw_bool(bn_jw *w, const char *key, int v);
void bn_jw_null(bn_jw *w, const char *key);

/* Writes the JSON string literal of s (quotes and escapes) to f. */
void bn_json_quote(FILE *f, const char *s);

#endif
