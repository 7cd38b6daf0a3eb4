/* bn_jsonw.c -- JSON output. Arrays of numbers stay on one line; each object
 * member starts a new indented line so the files diff well. */
#include "bn_jsonw.h"

#include <math.h>

/* Closers by level: '}' or ']' (depth is bounded by BN_JW_MAXDEPTH). */
static char closer_of(const bn_jw *w, int level);

void bn_jw_init(bn_jw *w, FILE *f) {
  w->f = f;
  w->depth = 0;
  w->oneline = 0;
  for (int i = 0; i < BN_JW_MAXDEPTH; i++) w->nonempty[i] = 0;
}

void bn_jw_init_oneline(bn_jw *w, FILE *f) {
  bn_jw_init(w, f);
  w->oneline = 1;
}

void bn_json_quote(FILE *f, const char *s) {
  fputc('"', f);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    switch (*p) {
      case '"': fputs("\\\"", f); break;
      case '\\': fputs("\\\\", f); break;
      case '\n': fputs("\\n", f); break;
      case '\r': fputs("\\r", f); break;
      case '\t': fputs("\\t", f); break;
      default:
        if (*p < 0x20)
          fprintf(f, "\\u%04x", *p);
        else
          fputc(*p, f);
    }
  }
  fputc('"', f);
}

/* Bit 7 of nonempty marks an array level, bit 0 that it holds a value. */
static char closer_of(const bn_jw *w, int level) { return (w->nonempty[level] & 0x80) ? ']' : '}'; }

static void indent(bn_jw *w) {
  if (w->oneline) {
    fputc(' ', w->f);
    return;
  }
  fputc('\n', w->f);
  for (int i = 0; i < w->depth; i++) fputs("  ", w->f);
}

/* Separator, newline and key before a value. */
static void prefix(bn_jw *w, const char *key) {
  if (w->depth > 0) {
    int lvl = w->depth <= BN_JW_MAXDEPTH ? w->depth - 1 : BN_JW_MAXDEPTH - 1;
    int in_array = (w->nonempty[lvl] & 0x80) != 0;
    if (w->nonempty[lvl] & 1) fputc(',', w->f);
    w->nonempty[lvl] |= 1;
    if (!in_array) indent(w);
    else if (w->nonempty[lvl] & 2) fputc(' ', w->f);
    w->nonempty[lvl] |= 2;
  }
  if (key) {
    bn_json_quote(w->f, key);
    fputs(": ", w->f);
  }
}

static void jw_open(bn_jw *w, const char *key, char c) {
  prefix(w, key);
  fputc(c, w->f);
  if (w->depth < BN_JW_MAXDEPTH) w->nonempty[w->depth] = c == '[' ? 0x80 : 0;
  w->depth++;
}

void bn_jw_obj(bn_jw *w, const char *key) { jw_open(w, key, '{'); }
void bn_jw_arr(bn_jw *w, const char *key) { jw_open(w, key, '['); }

void bn_jw_end(bn_jw *w) {
  if (w->depth <= 0) return;
  w->depth--;
  int lvl = w->depth < BN_JW_MAXDEPTH ? w->depth : BN_JW_MAXDEPTH - 1;
  char c = closer_of(w, lvl);
  if (c == '}' && (w->nonempty[lvl] & 1)) indent(w);
  fputc(c, w->f);
  if (w->depth == 0) fputc('\n', w->f);
}

void bn_jw_num(bn_jw *w, const char *key, double v) {
  prefix(w, key);
  if (isfinite(v))
    fprintf(w->f, "%.9g", v);
  else
    fputs("null", w->f);
}

void bn_jw_u64(bn_jw *w, const char *key, uint64_t v) {
  prefix(w, key);
  fprintf(w->f, "%llu", (unsigned long long)v);
}

void bn_jw_i64(bn_jw *w, const char *key, int64_t v) {
  prefix(w, key);
  fprintf(w->f, "%lld", (long long)v);
}

void bn_jw_str(bn_jw *w, const char *key, const char *s) {
  prefix(w, key);
  if (s)
    bn_json_quote(w->f, s);
  else
    fputs("null", w->f);
}

void bn_jw_bool(bn_jw *w, const char *key, int v) {
  prefix(w, key);
  fputs(v ? "true" : "false", w->f);
}

void bn_jw_null(bn_jw *w, const char *key) {
  prefix(w, key);
  fputs("null", w->f);
}
