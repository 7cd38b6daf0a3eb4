/* test.h -- a minimal test harness: CHECK records failures and goes on,
 * REQUIRE stops the test; test_done() prints a summary and returns the exit
 * code (0 pass, 1 fail). TEST_SKIP(reason) exits 77, which ctest reports as
 * skipped. Header-only so every module's test can use it. */
#ifndef CDT3_TEST_H
#define CDT3_TEST_H

#include <stdio.h>
#include <stdlib.h>

static int test_failures_, test_checks_;

#define CHECK(cond)                                                                   \
  do {                                                                                \
    test_checks_++;                                                                   \
    if (!(cond)) {                                                                    \
      test_failures_++;                                                               \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond);       \
    }                                                                                 \
  } while (0)

#define CHECKF(cond, ...)                                                             \
  do {                                                                                \
    test_checks_++;                                                                   \
    if (!(cond)) {                                                                    \
      test_failures_++;                                                               \
      fprintf(stderr, "%s:%d: CHECK failed: %s: ", __FILE__, __LINE__, #cond);       \
      fprintf(stderr, __VA_ARGS__);                                                   \
      fputc('\n', stderr);                                                            \
    }                                                                                 \
  } while (0)

#define REQUIRE(cond)                                                                 \
  do {                                                                                \
    test_checks_++;                                                                   \
    if (!(cond)) {                                                                    \
      fprintf(stderr, "%s:%d: REQUIRE failed: %s\n", __FILE__, __LINE__, #cond);     \
      exit(1);                                                                        \
    }                                                                                 \
  } while (0)

#define TEST_SKIP(reason)                                                             \
  do {                                                                                \
    printf("SKIP: %s\n", reason);                                                     \
    exit(77);                                                                         \
  } while (0)

/* An allocator (cdt3_alloc_fn) that refuses every allocation after the
 * first `budget` ones, for out-of-memory sweeps: ud is a test_budget. */
typedef struct test_budget {
  long budget;
} test_budget;

static inline void *test_budgeted(void *ud, void *p, size_t old, size_t n) {
  test_budget *b = (test_budget *)ud;
  (void)old;
  if (n == 0) {
    free(p);
    return NULL;
  }
  if (b->budget-- <= 0) return NULL;
  return realloc(p, n);
}

static inline int test_done(const char *name) {
  printf("%s: %d checks, %d failed\n", name, test_checks_, test_failures_);
  return test_failures_ ? 1 : 0;
}

#endif
