/* ctx.c -- context, accounted memory, errors, logging, events. */
#define _POSIX_C_SOURCE 200809L
#include "core.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Every block starts with a header holding its user size; 16 bytes keep the
 * user pointer aligned for any scalar type. */
#define CORE_HDR 16

static void *default_alloc(void *ud, void *ptr, size_t old_size, size_t new_size) {
  (void)ud;
  (void)old_size;
  if (new_size == 0) {
    free(ptr);
    return NULL;
  }
  return realloc(ptr, new_size);
}

cdt3_ctx *cdt3_ctx_new(cdt3_alloc_fn alloc, void *ud) {
  if (!alloc) alloc = default_alloc;
  cdt3_ctx *ctx = alloc(ud, NULL, 0, sizeof *ctx);
  if (!ctx) return NULL;
  memset(ctx, 0, sizeof *ctx);
  ctx->alloc = alloc;
  ctx->alloc_ud = ud;
  return ctx;
}

void cdt3_ctx_free(cdt3_ctx *ctx) {
  if (!ctx) return;
  ctx->alloc(ctx->alloc_ud, ctx, sizeof *ctx, 0);
}

const char *cdt3_ctx_error(const cdt3_ctx *ctx) { return ctx ? ctx->err : "no context"; }
int cdt3_exit_code(cdt3_status s) { return s == CDT3_ENOMEM ? 4 : (int)s; }

size_t cdt3_ctx_bytes(const cdt3_ctx *ctx) { return ctx->bytes; }
size_t cdt3_ctx_peak_bytes(const cdt3_ctx *ctx) { return ctx->peak; }
void cdt3_ctx_reset_peak(cdt3_ctx *ctx) { ctx->peak = ctx->bytes; }

void cdt3_ctx_set_log(cdt3_ctx *ctx, cdt3_log_fn fn, void *ud) {
  ctx->log = fn;
  ctx->log_ud = ud;
}

void cdt3_ctx_set_tmpfile_hook(cdt3_ctx *ctx, cdt3_tmpfile_fn fn, void *ud) {
  ctx->tmp_hook = fn;
  ctx->tmp_ud = ud;
}

/* ------------------------------------------------------------------ memory */

static size_t blk_size(const void *user) {
  size_t n;
  memcpy(&n, (const char *)user - CORE_HDR, sizeof n);
  return n;
}

void *core_realloc(cdt3_ctx *ctx, void *p, size_t n) {
  if (n > SIZE_MAX - CORE_HDR) {
    core_error(ctx, CDT3_ELIMIT, "allocation of %zu bytes is too large", n);
    return NULL;
  }
  size_t old = p ? blk_size(p) : 0;
  char *raw = p ? (char *)p - CORE_HDR : NULL;
  char *q = ctx->alloc(ctx->alloc_ud, raw, p ? old + CORE_HDR : 0, n + CORE_HDR);
  if (!q) {
    ctx->oom = 1;
    core_error(ctx, CDT3_ENOMEM, "out of memory (allocating %zu bytes)", n);
    return NULL;
  }
  memcpy(q, &n, sizeof n);
  ctx->bytes = ctx->bytes - (p ? old + CORE_HDR : 0) + n + CORE_HDR;
  if (ctx->bytes > ctx->peak) ctx->peak = ctx->bytes;
  return q + CORE_HDR;
}

void *core_malloc(cdt3_ctx *ctx, size_t n) { return core_realloc(ctx, NULL, n); }

void *core_calloc(cdt3_ctx *ctx, size_t count, size_t size) {
  size_t n;
  if (core_mul_size(ctx, count, size, &n)) return NULL;
  void *p = core_malloc(ctx, n);
  if (p) memset(p, 0, n);
  return p;
}

void *core_memdup(cdt3_ctx *ctx, const void *src, size_t n) {
  void *d = core_malloc(ctx, n ? n : 1);
  if (d && n) memcpy(d, src, n);
  return d;
}

void core_free(cdt3_ctx *ctx, void *p) {
  if (!p) return;
  size_t old = blk_size(p);
  ctx->alloc(ctx->alloc_ud, (char *)p - CORE_HDR, old + CORE_HDR, 0);
  ctx->bytes -= old + CORE_HDR;
}

cdt3_status core_mul_size(cdt3_ctx *ctx, size_t count, size_t size, size_t *out) {
  if (size && count > SIZE_MAX / size)
    return core_error(ctx, CDT3_ELIMIT, "size overflow: %zu elements of %zu bytes", count, size);
  *out = count * size;
  return CDT3_OK;
}

cdt3_status core_grow(cdt3_ctx *ctx, void **p, size_t *cap, size_t need, size_t elt) {
  if (need <= *cap) return CDT3_OK;
  size_t ncap = *cap ? *cap : 16;
  while (ncap < need) {
    if (ncap > SIZE_MAX / 2) return core_error(ctx, CDT3_ELIMIT, "size overflow growing an array");
    ncap *= 2;
  }
  size_t bytes;
  if (core_mul_size(ctx, ncap, elt, &bytes)) return CDT3_ELIMIT;
  void *q = core_realloc(ctx, *p, bytes);
  if (!q) return CDT3_ELIMIT;
  *p = q;
  *cap = ncap;
  return CDT3_OK;
}

/* ------------------------------------------------------------------ errors */

cdt3_status core_verror(cdt3_ctx *ctx, cdt3_status status, const char *fmt, va_list ap) {
  vsnprintf(ctx->err, sizeof ctx->err, fmt, ap);
  return status;
}

cdt3_status core_error(cdt3_ctx *ctx, cdt3_status status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  core_verror(ctx, status, fmt, ap);
  va_end(ap);
  return status;
}

cdt3_status core_error_prefix(cdt3_ctx *ctx, cdt3_status status, const char *name) {
  if (!status || !name || !name[0] || strncmp(ctx->err, name, strlen(name)) == 0) return status;
  char msg[CORE_ERRLEN];
  snprintf(msg, sizeof msg, "%s", ctx->err);
  return core_error(ctx, status, "%s: %s", name, msg);
}

void core_log(cdt3_ctx *ctx, int level, const char *fmt, ...) {
  if (!ctx->log || (level == 0 && ctx->mute_warnings)) return;
  char line[CORE_ERRLEN];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  ctx->log(ctx->log_ud, level, line);
}

/* ------------------------------------------------------------------ phases */

static cdt3_status cancelled(cdt3_ctx *ctx) {
  return core_error(ctx, CDT3_ECANCEL, "cancelled by the progress callback (in phase %s)",
                    ctx->phase ? ctx->phase : "-");
}

/* Calls the callback; a nonzero answer cancels for good. */
static cdt3_status report(cdt3_ctx *ctx, double fraction) {
  if (ctx->cancelled) return cancelled(ctx);
  ctx->progress_t = core_now();
  if (fraction < ctx->fraction) fraction = ctx->fraction; /* never backwards in a phase */
  ctx->fraction = fraction;
  if (ctx->progress && ctx->phase && ctx->progress(ctx->progress_ud, ctx->phase, fraction)) {
    ctx->cancelled = 1;
    return cancelled(ctx);
  }
  return CDT3_OK;
}

cdt3_status core_phase(cdt3_ctx *ctx, const char *name) {
  if (ctx->cancelled) return cancelled(ctx);
  double now = core_now();
  if (ctx->phase) {
    cdt3_status st = report(ctx, 1.0);
    core_log(ctx, 1, "%s: %.3f s", ctx->phase, now - ctx->phase_t0);
    if (st) return st;
  }
  ctx->phase = name;
  ctx->phase_t0 = now;
  ctx->fraction = 0;
  return name ? report(ctx, 0.0) : CDT3_OK;
}

cdt3_status core_progress(cdt3_ctx *ctx, uint64_t done, uint64_t total) {
  if (ctx->cancelled) return cancelled(ctx);
  if (core_now() - ctx->progress_t < 0.1) return CDT3_OK;
  double f = total ? (double)done / (double)total : 0.0;
  return report(ctx, f < 0 ? 0 : f < 1 ? f : 0.999);
}

/* ------------------------------------------------------------------ events */

/* Binary search; returns the index where name is or would be inserted. */
static size_t event_find(const cdt3_ctx *ctx, const char *name, int *found) {
  size_t lo = 0, hi = ctx->nevents;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    int c = strcmp(ctx->events[mid].name, name);
    if (c == 0) {
      *found = 1;
      return mid;
    }
    if (c < 0)
      lo = mid + 1;
    else
      hi = mid;
  }
  *found = 0;
  return lo;
}

static cdt3_event *event_slot(cdt3_ctx *ctx, const char *name) {
  int found;
  size_t i = event_find(ctx, name, &found);
  if (found) return &ctx->events[i];
  if (ctx->nevents == CORE_MAXEVENTS) return NULL; /* full: counters are best effort */
  memmove(&ctx->events[i + 1], &ctx->events[i], (ctx->nevents - i) * sizeof ctx->events[0]);
  ctx->nevents++;
  ctx->events[i].name = name;
  ctx->events[i].value = 0;
  return &ctx->events[i];
}

void core_event_add(cdt3_ctx *ctx, const char *name, uint64_t delta) {
  cdt3_event *e = event_slot(ctx, name);
  if (e) e->value += delta;
}

void core_event_set(cdt3_ctx *ctx, const char *name, uint64_t value) {
  cdt3_event *e = event_slot(ctx, name);
  if (e) e->value = value;
}

uint64_t core_event_get(const cdt3_ctx *ctx, const char *name) {
  int found;
  size_t i = event_find(ctx, name, &found);
  return found ? ctx->events[i].value : 0;
}

void core_events_clear(cdt3_ctx *ctx) { ctx->nevents = 0; }

/* ------------------------------------------------------------------ time, rng */

double cdt3_seconds(void) { return core_now(); }

double core_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void core_rng_seed(core_rng *r, uint64_t seed) {
  for (int i = 0; i < 4; i++) r->s[i] = splitmix64(&seed);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t core_rng_next(core_rng *r) {
  uint64_t *s = r->s;
  uint64_t result = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double core_rng_unit(core_rng *r) { return (double)(core_rng_next(r) >> 11) * 0x1.0p-53; }

uint64_t core_rng_below(core_rng *r, uint64_t n) {
  /* Rejection keeps the distribution exactly uniform. */
  uint64_t lim = UINT64_MAX - UINT64_MAX % n;
  uint64_t x;
  do x = core_rng_next(r);
  while (x >= lim);
  return x % n;
}

double core_line_ulps(const double *a, const double *b, const double *p, int dim) {
  double e[3] = {0, 0, 0}, r[3] = {0, 0, 0}, mag = 0;
  for (int k = 0; k < dim; k++) {
    e[k] = b[k] - a[k], r[k] = p[k] - a[k];
    mag = fmax(mag, fmax(fmax(fabs(a[k]), fabs(b[k])), fabs(p[k])));
  }
  double c[3] = {r[1] * e[2] - r[2] * e[1], r[2] * e[0] - r[0] * e[2], r[0] * e[1] - r[1] * e[0]};
  double len = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  if (!(len > 0) || !(mag > 0)) return 0;
  return sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / len / ldexp(mag, -52);
}
