/* test_core.c -- context, allocator accounting, events, rng, atomic files. */
#define _POSIX_C_SOURCE 200809L
#include "core/core.h"
#include "core/fileio.h"
#include "test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* An allocator that fails after `budget` allocations and tracks live bytes. */
typedef struct {
  int budget;
  long live;
} fail_alloc;

static void *failing(void *ud, void *p, size_t old, size_t n) {
  fail_alloc *fa = ud;
  if (n == 0) {
    fa->live -= (long)old;
    free(p);
    return NULL;
  }
  if (fa->budget-- <= 0) return NULL;
  void *q = realloc(p, n);
  if (q) fa->live += (long)n - (long)old;
  return q;
}

static int body_ok(FILE *f, void *arg) {
  (void)arg;
  return fputs("hello\n", f) < 0;
}
static int body_fail(FILE *f, void *arg) {
  (void)arg;
  fputs("partial", f);
  return 1;
}

/* core_sort_records orders like a full comparator on (major, minor, index):
 * random keys with many ties, sizes around the pass and digit boundaries;
 * out of memory leaves the records as they were. */
typedef struct rec3 {
  uint64_t hi, lo;
  uint32_t id;
} rec3;
static int rec3_cmp(const void *pa, const void *pb) {
  const rec3 *a = pa, *b = pb;
  if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
  if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
  return a->id < b->id ? -1 : a->id > b->id;
}
static void test_sort(cdt3_ctx *ctx) {
  static const size_t sizes[] = {0, 1, 2, 3, 17, 1000, 65537, 200000};
  uint64_t s = 88172645463325252ull;
  for (size_t z = 0; z < sizeof sizes / sizeof *sizes; z++) {
    size_t n = sizes[z];
    rec3 *r = malloc((n + 1) * sizeof *r), *q = malloc((n + 1) * sizeof *q);
    uint64_t *hi = malloc((n + 1) * sizeof *hi), *lo = malloc((n + 1) * sizeof *lo);
    REQUIRE(r && q && hi && lo);
    for (size_t i = 0; i < n; i++) {
      s ^= s << 13, s ^= s >> 7, s ^= s << 17;
      int shape = (int)(z % 3); /* few distinct keys, high bits only, full range */
      r[i].hi = shape == 0 ? s % 7 : shape == 1 ? (s >> 40) << 40 : s;
      r[i].lo = (s >> 3) % 5;
      r[i].id = (uint32_t)i;
      hi[i] = r[i].hi, lo[i] = r[i].lo;
    }
    memcpy(q, r, n * sizeof *r);
    qsort(q, n, sizeof *q, rec3_cmp);
    CHECK(core_sort_records(ctx, r, sizeof *r, n, hi, lo) == CDT3_OK);
    CHECKF(n == 0 || memcmp(q, r, n * sizeof *r) == 0, "core_sort_records, %zu records", n);
    free(r), free(q), free(hi), free(lo);
  }
  CHECK(cdt3_ctx_bytes(ctx) == 0);
}

/* core_line_ulps: a point 2^-53 off the unit segment is half an ulp of 1
 * away; in 3D the same; scaled by 2^10 with the offset, still half; a
 * degenerate line gives 0. */
static void test_line_ulps(void) {
  double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, p[3] = {0.5, ldexp(1, -53), 0};
  CHECKF(core_line_ulps(a, b, p, 2) == 0.5, "%g", core_line_ulps(a, b, p, 2));
  double p3[3] = {0.5, 0, ldexp(1, -53)};
  CHECKF(fabs(core_line_ulps(a, b, p3, 3) - 0.5) < 1e-12, "%g", core_line_ulps(a, b, p3, 3));
  double B[3] = {1024, 0, 0}, P[3] = {512, ldexp(1, -43), 0};
  CHECKF(fabs(core_line_ulps(a, B, P, 3) - 0.5) < 1e-12, "%g", core_line_ulps(a, B, P, 3));
  CHECK(core_line_ulps(a, a, p, 3) == 0);
}

int main(void) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  test_sort(ctx);
  test_line_ulps();
  REQUIRE(ctx);
  CHECK(cdt3_ctx_bytes(ctx) == 0);
  char *p = core_malloc(ctx, 1000);
  REQUIRE(p);
  CHECK(cdt3_ctx_bytes(ctx) >= 1000);
  p = core_realloc(ctx, p, 5000);
  REQUIRE(p);
  size_t peak = cdt3_ctx_peak_bytes(ctx);
  CHECK(peak >= 5000);
  core_free(ctx, p);
  CHECK(cdt3_ctx_bytes(ctx) == 0);
  CHECK(cdt3_ctx_peak_bytes(ctx) == peak);
  cdt3_ctx_reset_peak(ctx);
  CHECK(cdt3_ctx_peak_bytes(ctx) == 0);

  /* Overflowing sizes are refused with a message, not wrapped. */
  CHECK(core_calloc(ctx, SIZE_MAX / 2, 4) == NULL);
  CHECK(strstr(cdt3_ctx_error(ctx), "overflow") != NULL);
  CHECK(core_malloc(ctx, SIZE_MAX - 3) == NULL);

  /* core_grow doubles and keeps contents. */
  int *arr = NULL;
  size_t cap = 0;
  for (int i = 0; i < 1000; i++) {
    REQUIRE(core_grow(ctx, (void **)&arr, &cap, (size_t)i + 1, sizeof(int)) == CDT3_OK);
    arr[i] = i;
  }
  int ok = 1;
  for (int i = 0; i < 1000; i++) ok &= arr[i] == i;
  CHECK(ok && cap >= 1000);
  core_free(ctx, arr);

  /* Events stay sorted by name and accumulate. */
  core_event_add(ctx, "z.last", 2);
  core_event_add(ctx, "a.first", 1);
  core_event_add(ctx, "z.last", 3);
  core_event_set(ctx, "m.mid", 7);
  CHECK(ctx->nevents == 3);
  CHECK(!strcmp(ctx->events[0].name, "a.first") && !strcmp(ctx->events[2].name, "z.last"));
  CHECK(core_event_get(ctx, "z.last") == 5 && core_event_get(ctx, "m.mid") == 7);
  CHECK(core_event_get(ctx, "absent") == 0);

  /* The rng is deterministic and uniform enough to be useful. */
  core_rng a, b;
  core_rng_seed(&a, 42);
  core_rng_seed(&b, 42);
  int same = 1;
  for (int i = 0; i < 100; i++) same &= core_rng_next(&a) == core_rng_next(&b);
  CHECK(same);
  int hist[10] = {0};
  for (int i = 0; i < 100000; i++) hist[core_rng_below(&a, 10)]++;
  for (int i = 0; i < 10; i++) CHECKF(hist[i] > 9000 && hist[i] < 11000, "bucket %d: %d", i, hist[i]);

  /* Atomic writes: a failing body leaves neither the file nor the temporary. */
  char path[] = "/tmp/cdt3_test_core_XXXXXX";
  int fd = mkstemp(path);
  REQUIRE(fd >= 0);
  close(fd);
  remove(path);
  CHECK(fileio_write_atomic(ctx, path, body_fail, NULL) != CDT3_OK);
  CHECK(access(path, F_OK) != 0);
  char tmp[64];
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  CHECK(access(tmp, F_OK) != 0);
  CHECK(fileio_write_atomic(ctx, path, body_ok, NULL) == CDT3_OK);
  CHECK(access(path, F_OK) == 0);
  remove(path);
  CHECK(fileio_write_atomic(ctx, "/nonexistent-dir/x", body_ok, NULL) == CDT3_EIO);
  CHECK(strstr(cdt3_ctx_error(ctx), "/nonexistent-dir/x") != NULL);
  CHECK(cdt3_ctx_bytes(ctx) == 0);
  cdt3_ctx_free(ctx);

  /* A custom allocator is used for everything and failures surface as ELIMIT. */
  fail_alloc fa = {3, 0};
  ctx = cdt3_ctx_new(failing, &fa);
  REQUIRE(ctx);
  void *x = core_malloc(ctx, 10), *y = core_malloc(ctx, 10), *z = core_malloc(ctx, 10);
  CHECK(x && y && !z);
  CHECK(strstr(cdt3_ctx_error(ctx), "out of memory") != NULL);
  core_free(ctx, x);
  core_free(ctx, y);
  cdt3_ctx_free(ctx);
  CHECK(fa.live == 0);
  /* the sort out of memory: refused, records unchanged */
  for (int budget = 0; budget < 4; budget++) {
    fail_alloc fb = {budget, 0};
    ctx = cdt3_ctx_new(failing, &fb);
    if (!ctx) continue;
    uint32_t v[5] = {4, 3, 2, 1, 0}, v0[5];
    uint64_t k[5] = {4, 3, 2, 1, 0};
    memcpy(v0, v, sizeof v);
    cdt3_status st = core_sort_records(ctx, v, sizeof *v, 5, k, NULL);
    CHECK(st == CDT3_OK ? v[0] == 0 && v[4] == 4 : st == CDT3_ELIMIT && !memcmp(v, v0, sizeof v));
    cdt3_ctx_free(ctx);
    CHECK(fb.live == 0);
  }
  return test_done("test_core");
}
