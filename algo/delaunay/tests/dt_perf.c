/* dt_perf.c -- a profiling driver for phase 1 (not a test: no assertions,
 * prints times and events). Generates points like cdt3-bench dt (uniform in
 * the unit cube, on the unit sphere, integer grid, clusters) with its own
 * generator, runs dt_init + dt_build REPEAT times and prints the fastest time
 * and the events of the last run.
 *
 * Usage: dt_perf N [uniform|sphere|grid|clustered] [THREADS] [REPEAT] [SEED] [LAYOUT]
 * (LAYOUT: DT_LAYOUT_*, default 2 = DT_LAYOUT_ANY as for a points-only PLC) */
#include "delaunay/delaunay.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rs = 0x9E3779B97F4A7C15ULL;
static double runit(void) {
  rs ^= rs << 13;
  rs ^= rs >> 7;
  rs ^= rs << 17;
  return (double)(rs >> 11) * 0x1.0p-53;
}

int main(int argc, char **argv) {
  uint32_t n = argc > 1 ? (uint32_t)strtoul(argv[1], NULL, 10) : 100000;
  const char *dist = argc > 2 ? argv[2] : "uniform";
  int threads = argc > 3 ? atoi(argv[3]) : 1;
  int repeat = argc > 4 ? atoi(argv[4]) : 1;
  uint64_t seed = argc > 5 ? strtoull(argv[5], NULL, 10) : 1;
  int layout = argc > 6 ? atoi(argv[6]) : DT_LAYOUT_ANY;
  double *p = malloc(3 * (size_t)n * sizeof *p);
  if (!p) return 1;
  if (!strcmp(dist, "sphere")) {
    for (uint32_t i = 0; i < n; i++) {
      double u, v, s;
      do {
        u = 2 * runit() - 1;
        v = 2 * runit() - 1;
        s = u * u + v * v;
      } while (s >= 1 || s == 0);
      double f = 2 * sqrt(1 - s);
      p[3 * i] = u * f;
      p[3 * i + 1] = v * f;
      p[3 * i + 2] = 1 - 2 * s;
    }
  } else if (!strcmp(dist, "grid")) {
    uint32_t k = 1;
    while ((uint64_t)k * k * k < n) k++;
    for (uint32_t i = 0; i < n; i++) {
      p[3 * i] = (double)(i % k);
      p[3 * i + 1] = (double)(i / k % k);
      p[3 * i + 2] = (double)(i / (k * k));
    }
  } else if (!strcmp(dist, "clustered")) {
    double c[60];
    for (int i = 0; i < 60; i++) c[i] = runit();
    for (uint32_t i = 0; i < n; i++) {
      const double *q = c + 3 * (int)(runit() * 20);
      for (int j = 0; j < 3; j++) {
        double s = runit() + runit() + runit() + runit() - 2;
        p[3 * i + j] = q[j] + 0.01 * 1.7320508075688772 * s;
      }
    }
  } else {
    for (size_t i = 0; i < 3 * (size_t)n; i++) p[i] = runit();
  }
  double best = 1e30;
  for (int r = 0; r < repeat; r++) {
    cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
    dt_tess T;
    double t0 = cdt3_seconds();
    cdt3_status st = dt_init(&T, ctx, p, n, seed);
    dt_build_opt bo = {threads, layout, 0};
    if (!st) st = dt_build(&T, &bo);
    double t = cdt3_seconds() - t0;
    if (st) {
      fprintf(stderr, "dt_perf: %s\n", cdt3_ctx_error(ctx));
      return 1;
    }
    if (t < best) best = t;
    printf("run %d: %.3f s, %u tets, peak %.1f bytes/tet\n", r, t, dt_nfinite(&T),
           (double)cdt3_ctx_peak_bytes(ctx) / dt_nfinite(&T));
    if (r == repeat - 1)
      for (size_t k = 0; k < ctx->nevents; k++)
        printf("  %-28s %llu\n", ctx->events[k].name, (unsigned long long)ctx->events[k].value);
    dt_free(&T);
    cdt3_ctx_free(ctx);
  }
  printf("best %.3f s\n", best);
  free(p);
  return 0;
}
