/* pipeline.c -- cdt3_tetrahedralize: runs the phases in order and fills the
 * stats. Each phase lives in its own module; this file only sequences them. */
#include <stdio.h>
#include "core.h"
#include "mesh.h"
#include "carve.h"
#include "classic.h"
#include "recover.h"
#include "segrec.h"

#include <string.h>

void cdt3_options_default(cdt3_options *opt) {
  memset(opt, 0, sizeof *opt);
  opt->algo = CDT3_ALGO_NEW;
  opt->merge = 1;
  opt->merge_tol = 1e-8;
  opt->seed = 1;
  opt->max_steiner = 0;
  opt->keep_hull = 0;
  opt->threads = 1;
  opt->merge_angle = 0.1;
}

static void stats_finish(cdt3_ctx *ctx, cdt3_stats *st, double t0) {
  st->time_total = core_now() - t0;
  st->peak_bytes = cdt3_ctx_peak_bytes(ctx);
  st->nevents = ctx->nevents;
  st->events = ctx->events;
}

/* A PLC of points only: its Delaunay tetrahedralization, hull triangles as
 * faces. Peak bytes per tet (x100) as event dt.peak_bytes_per_tet_x100,
 * counting everything the context holds (the PLC included). */
static cdt3_status points_only(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt,
                               cdt3_mesh **out, cdt3_stats *st) {
  dt_tess T;
  double t1 = core_now();
  uint32_t *rep = NULL, ndup = 0;
  cdt3_status status = core_phase(ctx, "delaunay");
  if (status) return status;
  status = dt_init(&T, ctx, plc->xyz, plc->npoints, opt->seed);
  if (!status) status = plc_point_reps(plc, &rep, &ndup); /* the one rule for duplicates */
  if (!status && ndup) status = dt_set_skip(&T, rep);
  core_free(ctx, rep);
  /* the mesh is all that is kept: dt_export orders the tets itself */
  dt_build_opt bo = {opt->threads > 0 ? opt->threads : 1, DT_LAYOUT_ANY, 1};
  if (!status) status = dt_build(&T, &bo);
  if (!status) {
    uint64_t ntets = dt_nfinite(&T);
    status = dt_export(&T, NULL, 1, plc->point_marker, out);
    size_t peak = cdt3_ctx_peak_bytes(ctx);
    if (!status) {
      st->points_out = (*out)->npoints;
      st->tets = (*out)->ntets;
      if (ntets) core_event_set(ctx, "dt.peak_bytes_per_tet_x100", (uint64_t)(100.0 * (double)peak / (double)ntets));
    }
  }
  dt_free(&T);
  st->time_delaunay = core_now() - t1;
  status = core_error_prefix(ctx, status, plc->name);
  return status;
}

/* Steiner points of c by kind into st (for runs that end before the output
 * mesh counts them). */
static void count_steiner(const ct *c, cdt3_stats *st) {
  uint64_t k[4] = {0, 0, 0, 0};
  for (uint32_t v = c->T.ninput; v < c->T.npoints; v++) k[ct_kind(c, v) & 3]++;
  st->steiner_segment = k[CDT3_POINT_SEGMENT];
  st->steiner_facet = k[CDT3_POINT_FACET];
  st->steiner_interior = k[CDT3_POINT_INTERIOR];
  st->steiner_total = st->steiner_segment + st->steiner_facet + st->steiner_interior;
}

/* Phase 3 (facet recovery), carving and the output mesh, on the phase-2
 * result in c. Times and Steiner counts go to st. */
static cdt3_status facets_and_carve(cdt3_ctx *ctx, ct *c, const cdt3_options *opt, cdt3_mesh **out,
                                    cdt3_stats *st) {
  double t3 = core_now();
  fr_policy pol = {opt->max_steiner, 0};
  cdt3_status status = core_phase(ctx, "facets");
  if (!status) status = fr_recover(c, &pol);
  if (!status) ct_surf_seal(c); /* carving and the output only read the subfaces */
  st->time_facets = core_now() - t3;
  count_steiner(c, st);
  if (!status) status = core_phase(ctx, "carve");
  if (!status) {
    double t4 = core_now();
    cv_result cv;
    status = cv_carve(c, opt, &cv);
    if (!status) {
      status = cv_output(c, &cv, out, st);
      cv_result_free(ctx, &cv);
    }
    st->time_carve = core_now() - t4;
  }
  return status;
}

#if CDT3_CHECKS
/* Self-check: no tetrahedron, face or edge of the output uses a point merged
 * into another (it is never a vertex of any phase). */
static cdt3_status check_merged_unused(cdt3_ctx *ctx, const plc_prep *pp, const cdt3_mesh *m) {
  const uint32_t *lists[3] = {m->tet, m->face, m->edge};
  const size_t lens[3] = {4 * (size_t)m->ntets, 3 * (size_t)m->nfaces, 2 * (size_t)m->nedges};
  for (int k = 0; k < 3; k++)
    for (size_t i = 0; i < lens[k]; i++) {
      uint32_t v = lists[k][i];
      if (v < pp->npoints && pp->rep[v] != v)
        return core_error(ctx, CDT3_EFAIL, "internal error: the mesh uses merged point %u", v);
    }
  return CDT3_OK;
}
#endif

/* A PLC with facets or segments: preparation (validity checks, facet
 * merging, facet CDTs), phase 1, phase 2 (segment recovery), then phase 3,
 * carving and the output (facets_and_carve). */
static cdt3_status plc_path(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt,
                            cdt3_mesh **out, cdt3_stats *st) {
  plc_prep *pp = NULL;
  fct_set *fs = NULL;
  ct c;
  memset(&c, 0, sizeof c);
  *out = NULL;
  cdt3_status status = core_phase(ctx, "prepare");
  /* segment-aware tie-break: cocircular quads of triangular facets resolve
   * to their segment diagonal where possible (fewer phase-2 Steiner points);
   * the facet CDTs and phase 1 break ties by it alike */
  double t0 = core_now();
  if (!status) status = fct_prepare(ctx, plc, opt, 1, &pp, &fs);
  st->time_prepare = core_now() - t0;
  if (pp) st->facets_merged = pp->nfacets + pp->nline_facets; /* line facets stay (as segments) */
  if (!status) status = core_phase(ctx, "delaunay");
  if (!status) {
    double t1 = core_now();
    status = ct_init(&c, pp, fs, opt->seed); /* c owns fs from here */
    fs = NULL;
    if (!status) status = ct_delaunay(&c, pp->rank, opt->threads);
    st->time_delaunay = core_now() - t1;
    status = core_error_prefix(ctx, status, plc->name);
  }
  if (!status) status = core_phase(ctx, "segments");
  if (!status) {
    double t2 = core_now();
    seg_policy sp = {opt->max_steiner};
    status = seg_recover(&c, &sp);
    st->time_segments = core_now() - t2;
    count_steiner(&c, st);
  }
  if (!status) status = facets_and_carve(ctx, &c, opt, out, st);
#if CDT3_CHECKS
  if (!status && pp->ndup && (status = check_merged_unused(ctx, pp, *out))) {
    cdt3_mesh_free(*out);
    *out = NULL;
  }
#endif
  ct_free(&c);
  fct_set_free(fs);
  plc_prep_free(pp);
  return status;
}

/* A region's maximum volume asks for quality refinement, which cdt3 does not
 * do: a warning (never silence) and event plc.region_max_volume_ignored. */
static void warn_region_volumes(cdt3_ctx *ctx, const cdt3_plc *plc) {
  uint32_t n = 0, first = 0;
  for (uint32_t r = plc->nregions; r-- > 0;)
    if (plc->region_maxvol[r] > 0) n++, first = r;
  if (!n) return;
  core_event_set(ctx, "plc.region_max_volume_ignored", n);
  core_log(ctx, 0,
           "%s%s%u region%s ask%s for a maximum tetrahedron volume (region %u: %g), ignored: cdt3 does "
           "no quality refinement; use tetgen -rq on the output (see README, \"Quality meshes\")",
           plc->name && plc->name[0] ? plc->name : "", plc->name && plc->name[0] ? ": " : "", n,
           n == 1 ? "" : "s", n == 1 ? "s" : "", first + 1, plc->region_maxvol[first]);
}

cdt3_status cdt3_tetrahedralize(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt,
                                cdt3_mesh **out, cdt3_stats *stats) {
  cdt3_stats local;
  cdt3_stats *st = stats ? stats : &local;
  memset(st, 0, sizeof *st);
  *out = NULL;
  core_events_clear(ctx);
  core_oom_clear(ctx);
  double t0 = core_now();
  ctx->progress = opt ? opt->progress : NULL;
  ctx->progress_ud = opt ? opt->progress_ud : NULL;
  ctx->phase = NULL;
  ctx->cancelled = 0;
  ctx->ticks = 0;
  ctx->progress_t = 0;
  st->points_in = plc->npoints;
  st->facets_in = st->facets_merged = plc->nfacets;
  cdt3_options dflt;
  if (!opt) {
    cdt3_options_default(&dflt);
    opt = &dflt;
  }
  warn_region_volumes(ctx, plc);
  cdt3_status status;
  if (plc->npoints == 0) /* nothing to mesh: bad input, not a failure of the algorithm */
    status = core_error(ctx, CDT3_EINPUT, "%s: no points (an empty PLC)",
                        plc->name && plc->name[0] ? plc->name : "<plc>");
  else if (plc->nfacets == 0 && plc->nsegments == 0)
    status = points_only(ctx, plc, opt, out, st);
  else if (opt->algo == CDT3_ALGO_CLASSIC)
    status = cl_tetrahedralize(ctx, plc, opt, out, st); /* the TetGen 1.4.2 baseline */
  else
    status = plc_path(ctx, plc, opt, out, st);
  if (!status) status = core_phase(ctx, NULL); /* the last phase's line */
  if (ctx->cancelled) { /* whatever a phase made of it: cancelled, no mesh */
    cdt3_mesh_free(*out);
    *out = NULL;
    if (status != CDT3_ECANCEL) status = core_phase(ctx, NULL);
  }
  ctx->phase = NULL;
  ctx->progress = NULL;
  ctx->progress_ud = NULL;
  stats_finish(ctx, st, t0);
  return core_status(ctx, status);
}
