/* fuzz_plcdiff.c -- libFuzzer target, one per format (FUZZ_FORMAT "poly",
 * "stl", ...): the input is read by the verifier's own reader
 * (vf_plcfile_read_mem) and by libcdt3's (io_read_mem); a finding (abort) is
 * a disagreement -- one accepts and the other refuses, a different error class
 * (bad input / beyond a limit), different PLCs -- or a message of the
 * verifier's reader that does not start with "fuzz.FMT:" or spans lines.
 * Out-of-bounds reads, leaks and undefined behaviour: ASan and UBSan. */
#include "io/io.h"
#include "plc/plc.h"
#include "vf_plccmp.h"
#include "vf_plcfile.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef FUZZ_FORMAT
#error "define FUZZ_FORMAT"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void fail(const char *why, const char *a, const char *b) {
  fprintf(stderr, "fuzz_plcdiff_%s: %s\n  libcdt3:  %s\n  verifier: %s\n", FUZZ_FORMAT, why, a, b);
  abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const char *name = "fuzz." FUZZ_FORMAT;
  io_format fmt = io_format_from_name(FUZZ_FORMAT);
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  if (!ctx) return 0;
  uint8_t *copy = malloc(size ? size : 1); /* exactly size bytes: ASan sees overreads */
  if (!copy) {
    cdt3_ctx_free(ctx);
    return 0;
  }
  if (size) memcpy(copy, data, size);
  cdt3_plc *c = NULL;
  cdt3_status st = io_read_mem(ctx, name, fmt, copy, size, &c);
  vf_plcfile f;
  char err[1400];
  int rc = vf_plcfile_read_mem(&f, name, FUZZ_FORMAT, copy, size, err, sizeof err);
  int kc = st == CDT3_OK ? 0 : st == CDT3_ELIMIT ? 2 : 1, kv = rc == VF_RD_OK ? 0 : rc == VF_RD_LIMIT ? 2 : 1;
  const char *cm = st ? cdt3_ctx_error(ctx) : "accepted", *vm = rc ? err : "accepted";
  if (kc != kv) fail("the readers disagree", cm, vm);
  if (!kc) {
    const char *why = diff_raw(&f, c);
    if (why) fail(why, cm, vm);
    vf_plcfile_free(&f);
  } else {
    size_t n = strlen(name);
    if (strncmp(err, name, n) || err[n] != ':') fail("message prefix", cm, vm);
    if (strchr(err, '\n')) fail("message spans lines", cm, vm);
  }
  cdt3_plc_free(c);
  cdt3_ctx_free(ctx);
  free(copy);
  return 0;
}
