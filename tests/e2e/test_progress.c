/* test_progress.c -- cdt3_options.progress and the info lines, through the
 * public API: every phase reported in order from 0 to 1, fractions never
 * going back, intermediate calls on a long phase; a cancel at any call ends
 * the run with CDT3_ECANCEL, no mesh, nothing leaked, and the context works
 * again afterwards; the log callback gets one info line per phase. */
#include "cdt3.h"
#include "test.h"

#include <stdint.h>
#include <string.h>

typedef struct rec {
  int ncalls, cancel_at; /* cancel at call number cancel_at (0: never) */
  char phases[16][16];
  int nphases, inner; /* phases seen; calls with 0 < fraction < 1 */
  double last;
  int bad;            /* order or range violations */
  int info_lines, phase_lines;
} rec;

static int on_progress(void *ud, const char *phase, double f) {
  rec *r = ud;
  r->ncalls++;
  if (f < 0 || f > 1) r->bad++;
  if (!r->nphases || strcmp(r->phases[r->nphases - 1], phase)) {
    if (f != 0) r->bad++; /* a phase starts at 0 */
    if (r->nphases < 16) snprintf(r->phases[r->nphases++], 16, "%s", phase);
  } else if (f < r->last) {
    r->bad++;
  }
  if (f > 0 && f < 1) r->inner++;
  r->last = f;
  return r->cancel_at && r->ncalls == r->cancel_at;
}

static void on_log(void *ud, int level, const char *line) {
  rec *r = ud;
  if (level == 1) {
    r->info_lines++;
    /* "PHASE: T s": a phase's name, then its time (other info lines, e.g.
     * the validity checks' times, name no phase) */
    static const char *const names[] = {"prepare", "delaunay", "segments", "facets", "carve"};
    const char *s = strstr(line, ": ");
    int phase = 0;
    for (int k = 0; s && k < 5; k++)
      phase |= (size_t)(s - line) == strlen(names[k]) && !strncmp(line, names[k], (size_t)(s - line));
    if (phase && strstr(s, " s") && strspn(s + 2, "0123456789.") > 0) r->phase_lines++;
  }
}

/* The unit cube with every facet split into a 3x3 grid of quads: all phases. */
static cdt3_plc *cube(cdt3_ctx *ctx) {
  cdt3_plc *p = NULL;
  REQUIRE(cdt3_plc_new(ctx, &p) == CDT3_OK);
  for (int i = 0; i < 8; i++) {
    double x[3] = {i & 1, (i >> 1) & 1, (i >> 2) & 1};
    REQUIRE(cdt3_plc_add_point(p, x, 0, NULL) == CDT3_OK);
  }
  static const uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                   {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int f = 0; f < 6; f++) {
    uint32_t n = 4;
    REQUIRE(cdt3_plc_add_facet(p, 1, &n, q[f], 0, NULL, f + 1, NULL) == CDT3_OK);
  }
  return p;
}

/* n pseudo-random points in the unit cube: a points-only PLC. */
static cdt3_plc *cloud(cdt3_ctx *ctx, uint32_t n) {
  cdt3_plc *p = NULL;
  REQUIRE(cdt3_plc_new(ctx, &p) == CDT3_OK);
  uint64_t s = 88172645463325252ull;
  for (uint32_t i = 0; i < n; i++) {
    double x[3];
    for (int k = 0; k < 3; k++) {
      s ^= s << 13, s ^= s >> 7, s ^= s << 17;
      x[k] = (double)(s >> 11) * 0x1.0p-53;
    }
    REQUIRE(cdt3_plc_add_point(p, x, 0, NULL) == CDT3_OK);
  }
  return p;
}

static cdt3_status run(cdt3_ctx *ctx, const cdt3_plc *p, cdt3_algo algo, rec *r, cdt3_mesh **m) {
  cdt3_options o;
  cdt3_options_default(&o);
  o.algo = algo;
  o.progress = on_progress;
  o.progress_ud = r;
  cdt3_ctx_set_log(ctx, on_log, r);
  return cdt3_tetrahedralize(ctx, p, &o, m, NULL);
}

static void test_phases(cdt3_algo algo) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  cdt3_plc *p = cube(ctx);
  rec r;
  memset(&r, 0, sizeof r);
  cdt3_mesh *m = NULL;
  CHECK(run(ctx, p, algo, &r, &m) == CDT3_OK && m);
  static const char *const want[] = {"prepare", "delaunay", "segments", "facets", "carve"};
  CHECKF(r.nphases == 5, "%d phases", r.nphases);
  for (int i = 0; i < 5 && i < r.nphases; i++) CHECKF(!strcmp(r.phases[i], want[i]), "phase %d: %s", i, r.phases[i]);
  CHECK(r.bad == 0 && r.last == 1.0);
  CHECKF(r.phase_lines == 5, "%d phase info lines", r.phase_lines);
  int total = r.ncalls;
  cdt3_mesh_free(m);
  size_t base = cdt3_ctx_bytes(ctx);
  /* cancel at every call in turn */
  for (int k = 1; k <= total; k++) {
    rec c;
    memset(&c, 0, sizeof c);
    c.cancel_at = k;
    m = (cdt3_mesh *)&c;
    cdt3_status st = run(ctx, p, algo, &c, &m);
    CHECKF(st == CDT3_ECANCEL && m == NULL, "cancel at call %d: status %d", k, (int)st);
    CHECKF(strstr(cdt3_ctx_error(ctx), "cancelled"), "message: %s", cdt3_ctx_error(ctx));
    CHECKF(c.ncalls == k, "cancel at call %d: %d calls", k, c.ncalls);
    CHECKF(cdt3_ctx_bytes(ctx) == base, "cancel at call %d: %zu bytes left", k, cdt3_ctx_bytes(ctx) - base);
  }
  /* and the context meshes again */
  memset(&r, 0, sizeof r);
  CHECK(run(ctx, p, algo, &r, &m) == CDT3_OK && m && cdt3_mesh_ntets(m) > 0);
  cdt3_mesh_free(m);
  cdt3_plc_free(p);
  cdt3_ctx_free(ctx);
}

static void test_long_phase(void) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  cdt3_plc *p = cloud(ctx, 100000);
  rec r;
  memset(&r, 0, sizeof r);
  cdt3_mesh *m = NULL;
  double t0 = cdt3_seconds();
  CHECK(run(ctx, p, CDT3_ALGO_NEW, &r, &m) == CDT3_OK && m);
  double t = cdt3_seconds() - t0;
  CHECK(r.nphases == 1 && !strcmp(r.phases[0], "delaunay") && r.bad == 0);
  /* calls come about every 0.1 s: a run of t seconds has about 10 t */
  printf("points only, 100000 points: %.2f s, %d progress calls (%d within the phase)\n", t, r.ncalls, r.inner);
  CHECKF(t < 0.3 || r.inner >= 1, "%.2f s without an intermediate call", t);
  cdt3_mesh_free(m);
  size_t base = cdt3_ctx_bytes(ctx);
  if (r.inner) { /* a cancel in the middle of the insertions */
    rec c;
    memset(&c, 0, sizeof c);
    c.cancel_at = 2;
    CHECK(run(ctx, p, CDT3_ALGO_NEW, &c, &m) == CDT3_ECANCEL && m == NULL && c.ncalls == 2);
    CHECK(cdt3_ctx_bytes(ctx) == base);
  }
  cdt3_plc_free(p);
  cdt3_ctx_free(ctx);
}

int main(void) {
  test_phases(CDT3_ALGO_NEW);
  test_phases(CDT3_ALGO_CLASSIC);
  test_long_phase();
  return test_done("test_progress");
}
