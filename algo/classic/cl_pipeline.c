/* cl_pipeline.c -- sequencing of the classic mode (see classic.h): the same
 * preparation as the new pipeline but merging by TetGen 1.4.2's pair rule
 * (--no-merge: none), phase 1, then
 * co-circular breaking and segment recovery alternately until neither adds a
 * point (segment splits change the facets; facet points can break segments),
 * the final in-plane triangulation of every facet, facet recovery, and the
 * carving and output of algo/carve. */
#include "classic.h"

#include <string.h>

static void report(cl_state *st) {
  cdt3_ctx *ctx = st->ctx;
  core_event_set(ctx, "classic.seg_missing", st->n_seg_missing);
  core_event_set(ctx, "classic.seg_steiner", st->n_seg_steiner);
  core_event_set(ctx, "classic.seg_rule_sphere", st->rule[CL_RULE_SPHERE]);
  core_event_set(ctx, "classic.seg_rule_projection", st->rule[CL_RULE_PROJECTION]);
  core_event_set(ctx, "classic.seg_rule_midpoint", st->rule[CL_RULE_MIDPOINT]);
  core_event_set(ctx, "classic.cocircular_steiner", st->n_fct_steiner);
  core_event_set(ctx, "classic.cocircular_rounds", st->n_cocirc_rounds);
  core_event_set(ctx, "classic.inplane_flips", st->n_flips);
  if (st->n_flip_capped) core_event_set(ctx, "classic.inplane_flips_capped", st->n_flip_capped);
  core_event_set(ctx, "classic.subfaces", st->n_subfaces);
  core_event_set(ctx, "classic.subfaces_present", st->n_present);
  core_event_set(ctx, "classic.missing_regions", st->n_regions);
  core_event_set(ctx, "classic.cavities", st->n_cavities);
  core_event_set(ctx, "classic.cavity_enlarged", st->n_enlarged);
  core_event_set(ctx, "classic.cavity_max_tets", st->max_cavity);
  core_event_set(ctx, "classic.half_dts", st->n_half_dts);
  core_event_set(ctx, "classic.regions_rearranged", st->n_rearranged);
}

static void cl_free(cl_state *st) {
  cdt3_ctx *ctx = st->ctx;
  if (!ctx) return;
  core_free(ctx, st->acute);
  core_free(ctx, st->sv);
  core_free(ctx, st->sfct);
  core_free(ctx, st->sdone);
  core_free(ctx, st->vcls);
  cl_hash_free(ctx, &st->dedge);
  cl_hash_free(ctx, &st->hedge);
  cl_vec *v[] = {&st->reg, &st->rverts, &st->cav, &st->tmp};
  for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) cl_vec_free(ctx, v[k]);
  cl_stamp *m[] = {&st->vmark, &st->smark, &st->tmark, &st->cmark};
  for (size_t k = 0; k < sizeof m / sizeof m[0]; k++) cl_stamp_free(ctx, m[k]);
  memset(st, 0, sizeof *st);
}

/* Co-circular breaking and segment recovery until neither adds a point. */
static cdt3_status phase2(cl_state *st) {
  cdt3_status r = CDT3_OK;
  for (;;) {
    uint64_t added, before;
    if ((r = cl_break_cocircular(st, &added))) break;
    before = st->n_seg_steiner;
    if ((r = cl_seg_queue_missing(st)) || (r = cl_seg_recover(st))) break;
    if (st->n_seg_steiner == before) break;
    if ((r = core_tick(st->ctx, 0, 0))) break;
  }
  return r;
}

/* The recovered subfaces go into the ct's store (every one a constraint
 * face of T), for carving and the output. */
static cdt3_status publish_subfaces(cl_state *cs) {
  ct *c = cs->c;
  cdt3_status r = CDT3_OK;
  for (uint32_t f = 0; f < cs->fs->n; f++) {
    const fct_cdt *cd = cs->fs->cdt[f];
    ct_surf_set_proj(c, f, cd->ku, cd->kv);
  }
  for (uint32_t s = 0; !r && s < cs->nsub; s++) {
    const uint32_t *v = cs->sv + 3 * (size_t)s;
    uint32_t id;
    r = ct_surf_add(c, cs->sfct[s], v[0], v[1], v[2], &id);
    if (!r && !ct_surf_mark(c, id))
      r = core_error(cs->ctx, CDT3_EFAIL, "classic: subface %u-%u-%u is no face after facet recovery (internal error)",
                     v[0], v[1], v[2]);
  }
  return r;
}

/* Facet recovery, then carving and the output mesh. */
static cdt3_status facets_and_carve(cl_state *cs, const cdt3_options *o, cdt3_mesh **out, cdt3_stats *st) {
  double t3 = core_now();
  cdt3_status status = core_phase(cs->ctx, "facets");
  if (!status) status = fct_set_complete(cs->fs);
  for (uint32_t f = 0; !status && f < cs->fs->n; f++) status = cl_flip_inplane(cs, cs->fs->cdt[f], NULL);
  if (!status) status = cl_recover_facets(cs);
  if (!status) status = publish_subfaces(cs);
  st->time_facets = core_now() - t3;
  if (!status) status = core_phase(cs->ctx, "carve");
  if (status) return status;
  double t4 = core_now();
  cv_result cv;
  status = cv_carve(cs->c, o, &cv);
  if (!status) {
    status = cv_output(cs->c, &cv, out, st);
    cv_result_free(cs->ctx, &cv);
  }
  st->time_carve = core_now() - t4;
  return status;
}

cdt3_status cl_tetrahedralize(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt, cdt3_mesh **out,
                              cdt3_stats *st) {
  cdt3_options o = *opt;
  /* TetGen 1.4.2 merges two triangles at a segment by its own coplanarity
   * test (-T, default 1e-8) unless told -M: see PLC_MERGE_TG142 */
  if (o.merge) o.merge = PLC_MERGE_TG142;
  plc_prep *pp = NULL;
  fct_set *fs = NULL;
  ct c;
  seg_state ss;
  cl_state cs;
  memset(&c, 0, sizeof c);
  memset(&ss, 0, sizeof ss);
  memset(&cs, 0, sizeof cs);
  *out = NULL;
  cdt3_status status = core_phase(ctx, "prepare");
  double t0 = core_now();
  if (!status) status = fct_prepare(ctx, plc, &o, 0, &pp, &fs);
  st->time_prepare = core_now() - t0;
  if (pp) st->facets_merged = pp->nfacets + pp->nline_facets;
  if (!status) status = core_phase(ctx, "delaunay");
  if (!status) {
    double t1 = core_now();
    status = ct_init(&c, pp, fs, o.seed); /* c owns fs from here */
    fs = NULL;
    if (!status) status = ct_delaunay(&c, NULL, o.threads);
    st->time_delaunay = core_now() - t1;
    status = core_error_prefix(ctx, status, plc->name);
  }
  if (!status) status = core_phase(ctx, "segments");
  if (!status) {
    double t2 = core_now();
    /* the total is checked here, segment and facet points together */
    status = seg_state_init(&ss, &c, NULL);
    if (!status) {
      cs.ctx = ctx, cs.c = &c, cs.pp = pp, cs.fs = c.fs, cs.T = &c.T, cs.ss = &ss;
      core_rng_seed(&cs.rng, o.seed ^ 0xc1a551c1a551ull);
      cs.max_steiner = o.max_steiner;
      cs.bound = 100 * ((uint64_t)pp->npoints + pp->nsegs) + 100000;
      status = cl_acute_init(&cs);
    }
    if (!status) status = phase2(&cs);
    st->time_segments = core_now() - t2;
  }
  if (!status) status = facets_and_carve(&cs, &o, out, st);
  if (status || !*out) {
    st->steiner_segment = cs.n_seg_steiner;
    st->steiner_facet = cs.n_fct_steiner;
    st->steiner_total = st->steiner_segment + st->steiner_facet;
  }
  if (cs.ctx) report(&cs);
  cl_free(&cs);
  seg_state_free(&ss);
  ct_free(&c);
  fct_set_free(fs);
  plc_prep_free(pp);
  return status;
}
