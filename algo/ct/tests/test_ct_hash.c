/* test_ct_hash.c -- ct_hash against a plain map: random puts, updates and
 * deletions over a small key space (long probe runs, wrap-around at the
 * table's end, many deletions inside runs), every key looked up after each
 * round; the table never holds more slots than twice its peak keys plus
 * the minimum. */
#include "ct.h"
#include "test.h"

#include <string.h>

#define NKEY 3000

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static uint32_t below(uint32_t n) {
  rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
  return (uint32_t)(rng % n);
}

int main(void) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  static uint32_t ref[NKEY];
  for (int round = 0; round < 40; round++) {
    ct_hash h;
    memset(&h, 0, sizeof h);
    for (uint32_t k = 0; k < NKEY; k++) ref[k] = CT_NONE;
    /* rounds differ in how many keys live at once: some stay small */
    uint32_t span = 8 + below(NKEY - 8), live = 0, peak = 0;
    for (int op = 0; op < 20000; op++) {
      uint32_t k = below(span);
      if (below(3) == 0) {
        ct_hash_del(&h, k, k * 7 + 1, k % 5);
        if (ref[k] != CT_NONE) live--;
        ref[k] = CT_NONE;
      } else {
        uint32_t v = below(CT_NONE);
        REQUIRE(ct_hash_put(ctx, &h, k, k * 7 + 1, k % 5, v) == CDT3_OK);
        if (ref[k] == CT_NONE) live++;
        ref[k] = v;
      }
      if (live > peak) peak = live;
      if (op % 997 == 0)
        for (uint32_t q = 0; q < span; q++) CHECK(ct_hash_get(&h, q, q * 7 + 1, q % 5) == ref[q]);
    }
    for (uint32_t q = 0; q < span; q++) CHECK(ct_hash_get(&h, q, q * 7 + 1, q % 5) == ref[q]);
    CHECK(ct_hash_get(&h, span, span * 7 + 1, span % 5) == CT_NONE);
    CHECK(h.n == live);
    CHECK(h.cap <= 2 * (size_t)peak + 64);
    ct_hash_free(ctx, &h);
  }
  cdt3_ctx_free(ctx);
  return test_done("test_ct_hash");
}
