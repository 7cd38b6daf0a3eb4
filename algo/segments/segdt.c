/* segdt.c -- the adapter's non-inline part: insertion and, for tests and
 * tools, building a tetrahedralization with algo/delaunay's phase 1. */
#include "segdt_build.h"

cdt3_status segdt_insert(segdt *d, const double p[3], uint32_t hint, uint32_t *v) {
  dt_insert_opt o = {hint, 0, NULL, NULL};
  dt_insert_res r;
  cdt3_status s = dt_insert(d, p, &o, &r);
  if (s) return s;
  if (r.vid == DT_NONE) {
    *v = r.duplicate_of;
    return core_error(d->ctx, CDT3_EFAIL, "segment recovery: a split point coincides with vertex %u",
                      r.duplicate_of);
  }
  *v = r.vid;
  return CDT3_OK;
}

cdt3_status segdt_build(cdt3_ctx *ctx, const double *xyz, uint32_t n, uint64_t seed, segdt **out) {
  *out = NULL;
  segdt *d = core_calloc(ctx, 1, sizeof *d);
  if (!d) return CDT3_ELIMIT;
  cdt3_status s = dt_init(d, ctx, xyz, n, seed);
  if (!s) s = dt_build(d, NULL);
  if (!s) s = dt_vmap_build(d);
  if (s) {
    segdt_free(d);
    return s;
  }
  *out = d;
  return CDT3_OK;
}

void segdt_free(segdt *d) {
  if (!d) return;
  cdt3_ctx *ctx = d->ctx;
  dt_free(d);
  core_free(ctx, d);
}
