/* core.h -- the context every module works in: allocator with byte accounting,
 * the error message, event counters, logging and timing. Internal to libcdt3. */
#ifndef CDT3_CORE_H
#define CDT3_CORE_H

#include "cdt3.h"

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#define CORE_ERRLEN 512
#define CORE_MAXEVENTS 256

struct cdt3_ctx {
  cdt3_alloc_fn alloc;
  void *alloc_ud;
  size_t bytes, peak;          /* through core_malloc & co, headers included */
  char err[CORE_ERRLEN];
  cdt3_log_fn log;
  void *log_ud;
  int mute_warnings;           /* drop level-0 lines */
  int oom;                     /* an allocation failed since the last core_oom_clear */
  cdt3_tmpfile_fn tmp_hook;    /* observer of temporary output files (fileio.c) */
  void *tmp_ud;
  cdt3_progress_fn progress;   /* cdt3_options.progress during cdt3_tetrahedralize, else NULL */
  void *progress_ud;
  const char *phase;           /* the phase running (a string literal), NULL between runs */
  double phase_t0, progress_t; /* when it started; the last progress call */
  double fraction;             /* the last fraction reported in this phase */
  unsigned ticks;              /* core_tick calls since the last clock read */
  int cancelled;               /* the callback asked to stop: every later check says so */
  size_t nevents;              /* counters, kept sorted by name */
  cdt3_event events[CORE_MAXEVENTS];
};

/* ---- memory. Blocks carry a small header with their size, so callers free
 * without sizes and the context knows its peak exactly. All return NULL on
 * failure (and set the context error to "out of memory"). */
void *core_malloc(cdt3_ctx *ctx, size_t n);
void *core_calloc(cdt3_ctx *ctx, size_t count, size_t size); /* overflow-checked */
/* Resizes p (NULL allocates); on failure p is untouched and still owned by the caller. */
void *core_realloc(cdt3_ctx *ctx, void *p, size_t n);
void core_free(cdt3_ctx *ctx, void *p);
/* A copy of the n bytes at src (at least one byte is allocated), or NULL. */
void *core_memdup(cdt3_ctx *ctx, const void *src, size_t n);
/* Out of memory: every allocation failure sets ctx->oom (and the message);
 * core_status turns any failure status into CDT3_ENOMEM while it is set, so
 * that callers report it as such whatever status the failing path returned. */
static inline void core_oom_clear(cdt3_ctx *ctx) { ctx->oom = 0; }
static inline cdt3_status core_status(const cdt3_ctx *ctx, cdt3_status s) {
  return s && ctx->oom ? CDT3_ENOMEM : s;
}
/* count*size with overflow check: returns 0 and sets *out, or CDT3_ELIMIT. */
cdt3_status core_mul_size(cdt3_ctx *ctx, size_t count, size_t size, size_t *out);
/* Grows a dynamic array *p of *cap elements of size elt so that it holds at
 * least need elements (doubling). CDT3_ELIMIT on overflow or out of memory. */
cdt3_status core_grow(cdt3_ctx *ctx, void **p, size_t *cap, size_t need, size_t elt);
/* A growable array of uint32 ({0} is empty; free a with core_free). */
typedef struct core_u32v {
  uint32_t *a;
  size_t n, cap;
} core_u32v;
/* Appends x. CDT3_ELIMIT when the array cannot grow. */
static inline cdt3_status core_u32v_push(cdt3_ctx *ctx, core_u32v *v, uint32_t x) {
  if (v->n == v->cap && core_grow(ctx, (void **)&v->a, &v->cap, v->n + 1, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  v->a[v->n++] = x;
  return CDT3_OK;
}

/* Stable sort of perm[0..n) (indices into key) by key[perm[i]] ascending:
 * equal keys keep their order in perm, so sorting by a minor key and then by
 * a major one orders by both. n < 2^32. CDT3_ELIMIT when out of memory (perm
 * unchanged). */
cdt3_status core_sort_perm(cdt3_ctx *ctx, const uint64_t *key, uint32_t *perm, size_t n);
/* The same with the caller's scratch buf (8-byte aligned, core_sort_perm_scratch(n)
 * bytes; NULL: allocated), so a large sort need not leave freed memory behind. */
cdt3_status core_sort_perm_buf(cdt3_ctx *ctx, const uint64_t *key, uint32_t *perm, size_t n, void *buf);
size_t core_sort_perm_scratch(size_t n);
/* Sorts the n records of elt bytes at a by (major[i], minor[i]) ascending
 * (minor NULL: major only; ties keep their order), the keys given per record
 * in a's current order. CDT3_ELIMIT when out of memory (a unchanged). */
cdt3_status core_sort_records(cdt3_ctx *ctx, void *a, size_t elt, size_t n, const uint64_t *major,
                              const uint64_t *minor);

/* ---- errors. Sets the message (printf style) and returns status, so that
 * code reads `return core_error(ctx, CDT3_EINPUT, "%s:%lu: bad count", f, line);` */
cdt3_status core_error(cdt3_ctx *ctx, cdt3_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Prefixes the context's error message with "NAME: " unless it already starts
 * with NAME (a reader's FILE:LINE message does); no-op for status 0 or an
 * empty NAME. Returns status. */
cdt3_status core_error_prefix(cdt3_ctx *ctx, cdt3_status status, const char *name);
cdt3_status core_verror(cdt3_ctx *ctx, cdt3_status status, const char *fmt, va_list ap);

/* ---- logging (level 0 warning, 1 info, 2 debug); no-op without a sink. */
void core_log(cdt3_ctx *ctx, int level, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* ---- event counters "module.what". Names must be string literals (stored by
 * pointer). Adding is O(number of events): call it per phase, not per predicate. */
void core_event_add(cdt3_ctx *ctx, const char *name, uint64_t delta);
void core_event_set(cdt3_ctx *ctx, const char *name, uint64_t value);
uint64_t core_event_get(const cdt3_ctx *ctx, const char *name);
void core_events_clear(cdt3_ctx *ctx);

/* ---- phases and progress (cdt3_options.progress). core_phase(ctx, NAME)
 * ends the running phase (progress 1, info line "PHASE: T s") and starts
 * NAME (a string literal; progress 0); NULL only ends it. core_tick, called
 * in a phase's loops, passes done/total to the callback at most about every
 * 0.1 s (reading the clock every 256 calls). All return CDT3_ECANCEL, with
 * the message set, once the callback asked to stop; else CDT3_OK. Without a
 * callback core_tick costs a test. */
cdt3_status core_phase(cdt3_ctx *ctx, const char *name);
cdt3_status core_progress(cdt3_ctx *ctx, uint64_t done, uint64_t total);
static inline cdt3_status core_tick(cdt3_ctx *ctx, uint64_t done, uint64_t total) {
  if (!ctx->progress || (++ctx->ticks & 255u)) return CDT3_OK;
  return core_progress(ctx, done, total);
}

/* ---- a hash of a point's three coordinates that agrees with == on each:
 * -0 and +0 hash alike (NaN, never equal, may hash anywhere). */
static inline uint32_t core_point_hash(const double *p) {
  uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (int k = 0; k < 3; k++) {
    union {
      double d;
      uint64_t u;
    } b;
    b.d = p[k] + 0.0; /* -0 -> +0 */
    h = (h ^ b.u) * 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 31;
  }
  return (uint32_t)(h >> 32);
}

/* ---- time: monotonic seconds. */
double core_now(void);

/* ---- for error messages only (decisions are exact elsewhere): the distance
 * of point p from the line through a and b, in dim (2 or 3) coordinates, in
 * units of one ulp of the largest |coordinate| of the three (2^-52 of it);
 * below one, the three are collinear within the rounding of a point. 0 when
 * a = b or all coordinates are 0. */
double core_line_ulps(const double *a, const double *b, const double *p, int dim);

/* ---- deterministic random numbers (splitmix64 seeded, xoshiro256**). */
typedef struct core_rng {
  uint64_t s[4];
} core_rng;
void core_rng_seed(core_rng *r, uint64_t seed);
uint64_t core_rng_next(core_rng *r);
double core_rng_unit(core_rng *r);                  /* uniform in [0,1) */
uint64_t core_rng_below(core_rng *r, uint64_t n);   /* uniform in [0,n), n > 0 */

#endif
