/* fr_queue.c -- FACETRECOVERY: the queue of subfaces and, for each missing
 * one, the escalation of its region within the run: present: mark it;
 * otherwise form its missing region; crossing tets found: REMESHCAVITY
 * (whose cavity grows while a half lacks a boundary face or a face of the
 * cavity's boundary would not be locally Delaunay); none: REMESHREGION; a
 * cavity that wrapped around a boundary edge: the region grown by the missing
 * subfaces beyond it, once; whatever fails: REFINEREGION and back to the
 * queue. Also the state's setup, scratch, events and the invariant check.
 *
 * Invariant after every step (fr_step_check): every non-constraint face of T
 * is locally Delaunay, recovered subfaces are exactly the constraint faces,
 * and every subsegment is an edge.
 * Termination: every pass through the queue either marks subfaces recovered
 * (they return only when a Steiner point's cavity or a recovered cavity
 * takes them in), postpones a subface once (none of its edges exists), or
 * inserts a Steiner point; Steiner points are bounded by --max-steiner and
 * an internal bound (an error naming the facet), so the loop ends. */
#include "fr_internal.h"

#include <stdlib.h>
#include <string.h>

static cdt3_status grow_stamps(cdt3_ctx *ctx, uint32_t **a, size_t *cap, size_t need) {
  if (need <= *cap) return CDT3_OK;
  size_t old = *cap, c = *cap;
  if (core_grow(ctx, (void **)a, &c, need, sizeof(uint32_t))) return CDT3_ELIMIT;
  memset(*a + old, 0, (c - old) * sizeof(uint32_t));
  *cap = c;
  return CDT3_OK;
}

cdt3_status fr_fit(fr_state *st) {
  cdt3_ctx *ctx = st->ctx;
  size_t nt = (size_t)st->T->ntets + 1, nv = (size_t)st->T->npoints + 1, ns = (size_t)st->c->surf.n + 1;
  if (grow_stamps(ctx, &st->sc.tstamp, &st->sc.cap_tstamp, nt)) return CDT3_ELIMIT;
  if (nv > st->sc.cap_vstamp) {
    size_t c1 = st->sc.cap_vstamp, c2 = st->sc.cap_vstamp, c3 = st->sc.cap_vstamp;
    size_t want = nv + nv / 2;
    if (grow_stamps(ctx, &st->sc.vstamp, &c1, want) || grow_stamps(ctx, &st->sc.rvstamp, &c2, want) ||
        grow_stamps(ctx, &st->sc.vloc, &c3, want))
      return CDT3_ELIMIT;
    st->sc.cap_vstamp = c1 < c2 ? (c1 < c3 ? c1 : c3) : (c2 < c3 ? c2 : c3);
  }
  if (grow_stamps(ctx, &st->sc.sstamp, &st->sc.cap_sstamp, ns + ns / 2)) return CDT3_ELIMIT;
  return CDT3_OK;
}

void fr_tnew(fr_state *st) {
  if (++st->sc.tepoch == 0) {
    memset(st->sc.tstamp, 0, st->sc.cap_tstamp * sizeof(uint32_t));
    st->sc.tepoch = 1;
  }
}

void fr_vnew(fr_state *st) {
  if (++st->sc.vepoch == 0) {
    memset(st->sc.vstamp, 0, st->sc.cap_vstamp * sizeof(uint32_t));
    st->sc.vepoch = 1;
  }
}

/* Sets up phase 3 on c after phase 2: subfaces from the facet CDTs'
 * regions, every subface queued (facet by facet). */
static cdt3_status fr_init(fr_state *st, ct *c, const fr_policy *pol) {
  memset(st, 0, sizeof *st);
  st->ctx = c->ctx;
  st->c = c;
  st->pp = c->pp;
  st->T = &c->T;
  st->seed = c->seed;
  st->steiner_before = c->T.npoints - c->T.ninput;
  if (pol) st->max_steiner = pol->max_steiner;
  cdt3_status r = seg_acute_vertices(c->pp, &st->acute);
  if (!r && !c->T.vtet) r = dt_vmap_build(&c->T);
  if (!r) r = fr_surf_init(st);
  if (!r) r = fr_fit(st);
  st->n.subfaces = c->surf.n;
  /* Five phase-3 Steiner points per point and subface (at least 2000): a
   * generous bound for a refinement that converges, reached in seconds
   * rather than hours when it does not. An error at the bound is exit 4,
   * never a mesh. */
  uint64_t b = 5 * ((uint64_t)c->T.npoints + c->surf.n);
  st->bound = b > 2000 ? b : 2000;
  if (pol && pol->bound) st->bound = pol->bound;
  return r;
}

static void fr_free(fr_state *st) {
  cdt3_ctx *ctx = st->ctx;
  if (!ctx) return;
  core_free(ctx, st->acute);
  ct_vec *v[] = {&st->queue, &st->missing, &st->unmarked, &st->rg.reg, &st->rg.bnd, &st->rg.inner, &st->rg.rverts,
                 &st->cv.cav, &st->cv.xedge, &st->cv.xflat, &st->sc.tmp, &st->sc.tmp2};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) ct_vec_free(ctx, v[i]);
  core_free(ctx, st->sc.tstamp);
  core_free(ctx, st->sc.vstamp);
  core_free(ctx, st->sc.rvstamp);
  core_free(ctx, st->sc.sstamp);
  core_free(ctx, st->sc.vloc);
  ct_hash_free(ctx, &st->sc.h1);
  ct_hash_free(ctx, &st->sc.h2);
  ct_hash_free(ctx, &st->sc.h3);
  ct_hash_free(ctx, &st->sc.hk);
  memset(st, 0, sizeof *st);
}

static void report(fr_state *st) {
  cdt3_ctx *ctx = st->ctx;
  core_log(ctx, 2, "facets: %llu subfaces at the start, %llu found present, %llu missing regions, %llu Steiner points "
           "(%llu on facets, %llu on segments)", (unsigned long long)st->n.subfaces,
           (unsigned long long)st->n.present, (unsigned long long)st->n.regions,
           (unsigned long long)(st->n.steiner_facet + st->n.steiner_segment),
           (unsigned long long)st->n.steiner_facet, (unsigned long long)st->n.steiner_segment);
  core_event_set(ctx, "facets.subfaces_initial", st->n.subfaces);
  core_event_set(ctx, "facets.present", st->n.present);
  core_event_set(ctx, "facets.missing_regions", st->n.regions);
  core_event_set(ctx, "facets.postponed", st->n.postponed);
  core_event_set(ctx, "facets.remeshcavity", st->n.cavity);
  core_event_set(ctx, "facets.remeshcavity_ok", st->n.cavity_ok);
  core_event_set(ctx, "facets.cavity_enlarged", st->n.enlarged);
  core_event_set(ctx, "facets.cavity_made_manifold", st->n.manifold);
  core_event_set(ctx, "facets.wrong_side", st->n.wrong_side);
  core_event_set(ctx, "facets.halves_disagree", st->n.disagree);
  core_event_set(ctx, "facets.remeshcavity_failed", st->n.cavity_fail);
  core_event_set(ctx, "facets.remeshregion", st->n.region_remesh);
  core_event_set(ctx, "facets.remeshregion_ok", st->n.region_remesh_ok);
  core_event_set(ctx, "facets.refineregion", st->n.refine);
  core_event_set(ctx, "facets.encroach_splits", st->n.encroach);
  core_event_set(ctx, "facets.steiner_facet", st->n.steiner_facet);
  core_event_set(ctx, "facets.steiner_segment", st->n.steiner_segment);
  core_event_set(ctx, "facets.segments_rerecovered", st->n.seg_rerecovered);
  core_event_set(ctx, "facets.split_projection", st->n.split_proj);
  core_event_set(ctx, "facets.split_sphere", st->n.split_sphere);
  core_event_set(ctx, "facets.split_midpoint", st->n.split_mid);
  core_event_set(ctx, "facets.subfaces_retriangulated", st->n.replaced_tri);
  core_event_set(ctx, "facets.remeshregion_flat_tets", st->n.flat_upper);
  core_event_set(ctx, "facets.coplanar_crossings", st->n.flat_cross);
  core_event_set(ctx, "facets.insert_swallowed_subfaces", st->n.swallowed);
  core_event_set(ctx, "facets.cavity_grown_delaunay", st->n.grown_delaunay);
  core_event_set(ctx, "facets.insert_fill_grown", st->n.fill_grown);
  if (st->n.glue_lost) core_event_set(ctx, "facets.remeshcavity_lost_subsegments", st->n.glue_lost);
  if (st->n.inv_checks) core_event_set(ctx, "facets.invariant_checks", st->n.inv_checks);
  core_event_set(ctx, "facets.cavity_gave_up_subfaces", st->n.cavity_unrecover);
  core_event_set(ctx, "facets.region_absorbed", st->n.absorb);
  core_event_set(ctx, "facets.region_absorbed_ok", st->n.absorb_ok);
  if (st->n.split_unfold) core_event_set(ctx, "facets.split_moved_unfold", st->n.split_unfold);
  core_event_set(ctx, "facets.cavity_rounds_exhausted", st->n.rounds_out);
  if (st->n.false_ok) core_event_set(ctx, "facets.ok_without_recovery", st->n.false_ok);
  if (st->n.merge_dropped) core_event_set(ctx, "facets.merged_region_outside_dropped", st->n.merge_dropped);
}

static int any_edge(fr_state *st, uint32_t s) {
  const uint32_t *v = st->c->surf.v + 3 * (size_t)s;
  for (int i = 0; i < 3; i++)
    if (ct_has_edge(st->c, v[i], v[(i + 1) % 3])) return 1;
  return 0;
}

/* One missing subface s: its region and the step that recovers it. */
static cdt3_status recover_one(fr_state *st, uint32_t s) {
  fr_res res = fr_form_region(st, s);
  if (res == FR_ERROR) return st->err ? st->err : CDT3_ELIMIT;
  if (res == FR_LOST_SEGMENT) {
    cdt3_status r = fr_segs_recover(st);
    return r ? r : fr_queue_push(st, s);
  }
  st->n.regions++;
  res = fr_find_crossing(st);
  size_t ncross = st->cv.cav.n;
  st->cv.why = NULL;
  st->cv.wrapped = 0;
  if (res == FR_OK) res = st->cv.cav.n ? fr_remesh_cavity(st) : fr_remesh_region(st);
  if (res == FR_FAIL && st->cv.wrapped) {
    /* the cavity wrapped around a boundary edge of the region: the facet's
     * missing subfaces beyond it are crossed too, so recover them with the
     * region in one cavity (a Steiner point in the region would not remove
     * the cause) */
    st->n.absorb++;
    st->rg.absorb = 1;
    res = fr_form_region(st, s);
    st->rg.absorb = 0;
    if (res == FR_ERROR) return st->err ? st->err : CDT3_ELIMIT;
    if (res == FR_LOST_SEGMENT) {
      cdt3_status r = fr_segs_recover(st);
      return r ? r : fr_queue_push(st, s);
    }
    res = fr_find_crossing(st);
    ncross = st->cv.cav.n;
    if (res == FR_OK) res = st->cv.cav.n ? fr_remesh_cavity(st) : fr_remesh_region(st);
    if (res == FR_OK) st->n.absorb_ok++;
  }
  if (res == FR_ERROR) return st->err ? st->err : CDT3_ELIMIT;
  if (res == FR_FLAT_CROSSING) st->n.flat_cross++;
  static const char *const what[] = {"ok",         "failed",          "halves disagree", "wrong side",
                                     "lost segment", "coplanar crossing", "error"};
  core_log(st->ctx, 2, "facets: facet %u region of %zu subfaces (%zu missing edges): %s %s (%zu crossing tets)%s%s",
           st->rg.facet, st->rg.reg.n, st->rg.inner.n / 2, ncross ? "remeshcavity" : "remeshregion", what[res], ncross,
           res != FR_OK && ncross ? ": " : "", res != FR_OK && ncross && st->cv.why ? st->cv.why : "");
  /* A step that says OK must have recovered s (marked, or replaced by the
   * tetrahedralization's own faces). If not, believing it would form the same
   * region again and again without a Steiner point: refine instead. */
  if (res == FR_OK && !(st->c->surf.fl[s] & (CT_S_DONE | CT_S_DEAD))) {
    st->n.false_ok++;
    res = FR_FAIL;
  }
  if (res == FR_OK) return fr_segs_recover(st); /* the glue may have lost subsegments */
  cdt3_status r = fr_refine_region(st, s);
  return r ? r : fr_queue_push(st, s);
}

/* Final state: every live subface recovered and every subsegment an edge (no
 * triangle is a subface of two facets: ct_surf_add refuses the second). */
static cdt3_status check_done(fr_state *st) {
  char nm[400];
  for (uint32_t s = 0; s < st->c->surf.n; s++) {
    uint8_t fl = st->c->surf.fl[s];
    if (fl & CT_S_DEAD) continue;
    const uint32_t *v = st->c->surf.v + 3 * (size_t)s;
    uint32_t t;
    int i;
    if (!(fl & CT_S_DONE) || !ct_surf_face(st->c, s, &t, &i) || !dt_constraint(st->T, t, i))
      return core_error(st->ctx, CDT3_EFAIL, "%s: facet recovery left subface %u-%u-%u missing",
                        ct_facet_name(st->c, st->c->surf.fct[s], nm, sizeof nm),
                        v[0] + (uint32_t)st->pp->plc->firstnumber, v[1] + (uint32_t)st->pp->plc->firstnumber,
                        v[2] + (uint32_t)st->pp->plc->firstnumber);
  }
  for (uint32_t g = 0; g < st->c->segs.n; g++) {
    if ((st->c->segs.flags[g] & CT_SEG_DEAD)) continue;
    uint32_t a = st->c->segs.ab[2 * (size_t)g], b = st->c->segs.ab[2 * (size_t)g + 1], t;
    int ia, ib;
    if (!ct_seg_edge(st->c, g, &t, &ia, &ib))
      return core_error(st->ctx, CDT3_EFAIL, "facet recovery left subsegment %u-%u missing",
                        a + (uint32_t)st->pp->plc->firstnumber, b + (uint32_t)st->pp->plc->firstnumber);
  }
  return CDT3_OK;
}

cdt3_status fr_step_check(fr_state *st, const char *step) {
#if CDT3_CHECKS
  ct_witness w;
  st->n.inv_checks++;
  if (ct_check(st->c, CT_CHECK_DELAUNAY, &w) == 0) return CDT3_OK;
  uint32_t one = (uint32_t)st->pp->plc->firstnumber;
  return core_error(st->ctx, CDT3_EFAIL,
                    "facet recovery: invariant broken after %s: %s (tet %u face %d, points %u %u %u %u)", step,
                    w.what, w.tet, w.face, w.v[0] == CT_NONE ? 0 : w.v[0] + one, w.v[1] == CT_NONE ? 0 : w.v[1] + one,
                    w.v[2] == CT_NONE ? 0 : w.v[2] + one, w.v[3] == CT_NONE ? 0 : w.v[3] + one);
#else
  (void)st, (void)step;
  return CDT3_OK;
#endif
}

static cdt3_status run(fr_state *st) {
  cdt3_status r = CDT3_OK;
  /* phase 2 leaves every subsegment an edge; make sure before relying on it */
  for (uint32_t g = 0; !r && g < st->c->segs.n; g++) {
    uint32_t t;
    int ia, ib;
    if (!(st->c->segs.flags[g] & CT_SEG_DEAD) && !ct_seg_edge(st->c, g, &t, &ia, &ib))
      r = ct_push(st->ctx, &st->missing, g);
  }
  if (!r) r = fr_segs_recover(st);
  if (!r) r = fr_step_check(st, "the start of facet recovery");
  ct_vec *q = &st->queue;
  uint64_t since_progress = 0;
  while (!r && st->queue_head < q->n) {
    if ((r = core_tick(st->ctx, st->queue_head, q->n))) break;
    uint32_t s = q->a[st->queue_head++];
    if (st->queue_head > 4096 && 2 * st->queue_head > q->n) {
      memmove(q->a, q->a + st->queue_head, (q->n - st->queue_head) * sizeof(uint32_t));
      q->n -= st->queue_head;
      st->queue_head = 0;
    }
    uint8_t *fl = &st->c->surf.fl[s];
    if (*fl & (CT_S_DEAD | CT_S_DONE)) continue;
    *fl &= (uint8_t)~FR_S_QUEUED;
    if (fr_surf_mark(st, s)) {
      st->n.present++;
      since_progress = 0;
      continue;
    }
    /* postpone (once) a subface none of whose edges exists: recovering its
     * neighbours usually creates one; never once the queue stalls */
    if (!(*fl & FR_S_POSTPONED) && since_progress < q->n - st->queue_head + 1 && !any_edge(st, s)) {
      *fl |= FR_S_POSTPONED;
      st->n.postponed++;
      since_progress++;
      r = fr_queue_push(st, s);
      continue;
    }
    since_progress = 0;
    r = recover_one(st, s);
    if (!r) r = fr_step_check(st, "a missing region");
  }
  if (!r) r = check_done(st);
  report(st);
  return r;
}

cdt3_status fr_recover(ct *c, const fr_policy *pol) {
  fr_state st;
  cdt3_status r = fr_init(&st, c, pol);
  if (!r) r = run(&st);
  fr_free(&st);
  return r;
}
