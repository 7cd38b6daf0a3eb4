/* fr_queue.c -- FACETRECOVERY: the queue of subfaces and the choice of route
 * for each missing one (present: mark it; otherwise form its missing region;
 * crossing tets found: REMESHCAVITY; none: REMESHREGION; whatever fails:
 * REFINEREGION and back to the queue). Also the state's setup, scratch and
 * events.
 *
 * Termination: every pass through the queue either marks subfaces recovered
 * (they never return unless a split or flip replaces them), postpones a
 * subface once (none of its edges exists) or defers it once (its cavity
 * missed a segment whose other facets miss subfaces there), or inserts a
 * Steiner point; Steiner points are bounded by
 * --max-steiner and an internal bound, so the loop ends. */
#include "fr_internal.h"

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
  if (grow_stamps(ctx, &st->tstamp, &st->cap_tstamp, nt)) return CDT3_ELIMIT;
  if (nv > st->cap_vstamp) {
    size_t c1 = st->cap_vstamp, c2 = st->cap_vstamp, c3 = st->cap_vstamp;
    size_t want = nv + nv / 2;
    if (grow_stamps(ctx, &st->vstamp, &c1, want) || grow_stamps(ctx, &st->rvstamp, &c2, want) ||
        grow_stamps(ctx, &st->vloc, &c3, want))
      return CDT3_ELIMIT;
    st->cap_vstamp = c1 < c2 ? (c1 < c3 ? c1 : c3) : (c2 < c3 ? c2 : c3);
  }
  if (grow_stamps(ctx, &st->sstamp, &st->cap_sstamp, ns + ns / 2)) return CDT3_ELIMIT;
  return CDT3_OK;
}

void fr_tnew(fr_state *st) {
  if (++st->tepoch == 0) {
    memset(st->tstamp, 0, st->cap_tstamp * sizeof(uint32_t));
    st->tepoch = 1;
  }
}

void fr_vnew(fr_state *st) {
  if (++st->vepoch == 0) {
    memset(st->vstamp, 0, st->cap_vstamp * sizeof(uint32_t));
    st->vepoch = 1;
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
  st->split_t = 0.5;
  if (pol) {
    st->max_steiner = pol->max_steiner;
    st->refine_proj = pol->refine_proj;
    st->split_near_mid = pol->split_near_mid;
    st->seg_rules = pol->seg_rules;
    if (pol->split_t > 0) st->split_t = pol->split_t;
  }
  cdt3_status r = seg_acute_vertices(c->pp, &st->acute);
  if (!r && !c->T.vtet) r = dt_vmap_build(&c->T);
  if (!r) r = fr_surf_init(st);
  if (!r) r = fr_fit(st);
  st->n_subfaces = c->surf.n;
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
  ct_vec *v[] = {&st->queue, &st->missing, &st->unsafe, &st->reg, &st->bnd, &st->inner, &st->rverts,
                 &st->cav, &st->xedge, &st->xflat, &st->tmp, &st->tmp2};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) ct_vec_free(ctx, v[i]);
  core_free(ctx, st->tstamp);
  core_free(ctx, st->vstamp);
  core_free(ctx, st->rvstamp);
  core_free(ctx, st->sstamp);
  core_free(ctx, st->vloc);
  ct_hash_free(ctx, &st->h1);
  ct_hash_free(ctx, &st->h2);
  ct_hash_free(ctx, &st->h3);
  ct_hash_free(ctx, &st->hk);
  memset(st, 0, sizeof *st);
}

static void report(fr_state *st) {
  cdt3_ctx *ctx = st->ctx;
  core_event_set(ctx, "facets.subfaces_initial", st->n_subfaces);
  core_event_set(ctx, "facets.present", st->n_present);
  core_event_set(ctx, "facets.missing_regions", st->n_regions);
  core_event_set(ctx, "facets.postponed", st->n_postponed);
  core_event_set(ctx, "facets.remeshcavity", st->n_cavity);
  core_event_set(ctx, "facets.remeshcavity_ok", st->n_cavity_ok);
  core_event_set(ctx, "facets.cavity_enlarged", st->n_enlarged);
  core_event_set(ctx, "facets.cavity_made_manifold", st->n_manifold);
  core_event_set(ctx, "facets.wrong_side", st->n_wrong_side);
  core_event_set(ctx, "facets.halves_disagree", st->n_disagree);
  core_event_set(ctx, "facets.remeshcavity_failed", st->n_cavity_fail);
  core_event_set(ctx, "facets.remeshregion", st->n_region_remesh);
  core_event_set(ctx, "facets.remeshregion_ok", st->n_region_remesh_ok);
  core_event_set(ctx, "facets.refineregion", st->n_refine);
  core_event_set(ctx, "facets.encroach_splits", st->n_encroach);
  core_event_set(ctx, "facets.steiner_facet", st->n_steiner_facet);
  core_event_set(ctx, "facets.steiner_segment", st->n_steiner_segment);
  core_event_set(ctx, "facets.segments_rerecovered", st->n_seg_rerecovered);
  if (st->n_seg_unsafe) core_event_set(ctx, "facets.nondelaunay_segment_splits", st->n_seg_unsafe);
  core_event_set(ctx, "facets.split_projection", st->n_split_proj);
  core_event_set(ctx, "facets.split_sphere", st->n_split_sphere);
  core_event_set(ctx, "facets.split_midpoint", st->n_split_mid);
  core_event_set(ctx, "facets.subfaces_retriangulated", st->n_replaced_tri);
  core_event_set(ctx, "facets.remeshregion_flat_tets", st->n_flat_upper);
  core_event_set(ctx, "facets.coplanar_crossings", st->n_flat_cross);
  core_event_set(ctx, "facets.insert_shrunk", st->n_shrunk);
  core_event_set(ctx, "facets.insert_unblocked_subfaces", st->n_unblocked);
  core_event_set(ctx, "facets.flips23", st->n_flip23);
  core_event_set(ctx, "facets.flips32", st->n_flip32);
  core_event_set(ctx, "facets.flips_edge_removal", st->n_flip_er);
  core_event_set(ctx, "facets.cavity_gave_up_subfaces", st->n_cavity_unrecover);
  core_event_set(ctx, "facets.region_absorbed", st->n_absorb);
  core_event_set(ctx, "facets.region_absorbed_ok", st->n_absorb_ok);
  if (st->refine_proj) core_event_set(ctx, "facets.refine_at_projection", st->n_refine_proj);
  if (st->split_near_mid) core_event_set(ctx, "facets.split_near_end_midpoint", st->n_split_near_mid);
  if (st->seg_rules) core_event_set(ctx, "facets.deferred_behind_segment", st->n_deferred);
  if (st->seg_rules) core_event_set(ctx, "facets.cavity_grown_at_segment", st->n_sector);
  if (st->n_split_unfold) core_event_set(ctx, "facets.split_moved_unfold", st->n_split_unfold);
  core_event_set(ctx, "facets.unflippable", st->n_unflippable);
  core_event_set(ctx, "facets.flat_tet_switches", st->n_flat_switch);
  core_event_set(ctx, "facets.cavity_rounds_exhausted", st->n_rounds_out);
  if (st->n_false_ok) core_event_set(ctx, "facets.ok_without_recovery", st->n_false_ok);
  if (st->n_merge_dropped) core_event_set(ctx, "facets.merged_region_outside_dropped", st->n_merge_dropped);
}

static int any_edge(fr_state *st, uint32_t s) {
  const uint32_t *v = st->c->surf.v + 3 * (size_t)s;
  for (int i = 0; i < 3; i++)
    if (ct_has_edge(st->c, v[i], v[(i + 1) % 3])) return 1;
  return 0;
}

#ifdef FR_DEBUG_CHECKS
int fr_debug_delaunay(fr_state *st, const char *when);
#define FR_CHECK(st, when) (fr_debug_delaunay(st, when), fr_debug_edge(st, when))
#include <stdio.h>
#include <stdlib.h>
static void fr_debug_edge(fr_state *st, const char *when) {
  const char *e = getenv("FR_WATCH_EDGE");
  unsigned a, b;
  if (!e || sscanf(e, "%u,%u", &a, &b) != 2) return;
  uint32_t t;
  int ia, ib;
  if (!dt_find_edge(st->T, a, b, &t, &ia, &ib)) return;
  uint32_t ring[64], n = dt_edge_ring(st->T, t, ia, ib, ring, 64);
  fprintf(stderr, "DEBUG %s: edge %u-%u ring:", when, a, b);
  for (uint32_t k = 0; k < n && k < 64; k++) {
    const uint32_t *v = st->T->vert + 4 * (size_t)ring[k];
    fprintf(stderr, " [%u %u %u %u f%x]", v[0], v[1], v[2], v[3], st->T->flags[ring[k]] & 15);
  }
  fprintf(stderr, "\n");
}
#else
#define FR_CHECK(st, when) ((void)0)
#endif

#ifdef FR_DEBUG_CHECKS
void fr_debug_hook(fr_state *st, const char *when);
void fr_debug_hook(fr_state *st, const char *when) { FR_CHECK(st, when); }
#endif

/* The cavity of a region missed its boundary subsegment ab in some round
 * (typically every tet around ab crosses the region: the cavity wrapped
 * around it), and the cavity failed. When
 * another facet of ab still misses its subface there, that is the cause: the
 * tets reach around ab through the missing subface. A Steiner point in the
 * region (REFINEREGION) does not remove it, and on stacked jittered thin slabs
 * each one refines the facets of the neighbouring levels in turn. Instead the
 * region waits behind those subfaces (queued first); *n counts them, 0: none
 * is missing and the region refines as before. g: the subsegment ab. */
static cdt3_status defer_behind(fr_state *st, uint32_t g, int *n) {
  const plc_prep *pp = st->pp;
  uint32_t a = st->c->segs.ab[2 * (size_t)g], b = st->c->segs.ab[2 * (size_t)g + 1], sg = st->c->segs.seg[g];
  *n = 0;
  cdt3_status r = CDT3_OK;
  for (uint32_t k = pp->seg_fct_start[sg]; !r && k < pp->seg_fct_start[sg + 1]; k++) {
    uint32_t f = pp->seg_fct[k];
    if (f == st->facet) continue;
    for (int d = 0; !r && d < 2; d++) {
      uint32_t s2 = d ? ct_surf_dedge(&st->c->surf, f, b, a) : ct_surf_dedge(&st->c->surf, f, a, b);
      if (s2 == CT_NONE || (st->c->surf.fl[s2] & (CT_S_DONE | CT_S_DEAD))) continue;
      (*n)++;
      r = fr_queue_push(st, s2);
    }
  }
  return r;
}

/* One missing subface s: its region and the route that recovers it. */
static cdt3_status recover_one(fr_state *st, uint32_t s) {
  fr_res res = fr_form_region(st, s);
  if (res == FR_ERROR) return CDT3_ELIMIT;
  if (res == FR_LOST_SEGMENT) {
    cdt3_status r = fr_segs_recover(st);
    return r ? r : fr_queue_push(st, s);
  }
  st->n_regions++;
  res = fr_find_crossing(st);
  size_t ncross = st->cav.n;
  st->why = NULL;
  st->wrapped = 0;
  st->wrap_seg = CT_NONE;
  if (res == FR_OK) res = st->cav.n ? fr_remesh_cavity(st) : fr_remesh_region(st);
  if (res == FR_FAIL && st->wrapped) {
    /* the cavity wrapped around a boundary edge of the region: the facet's
     * missing subfaces beyond it are crossed too, so recover them with the
     * region in one cavity (else REFINEREGION adds points that do not
     * remove the cause: stacked jittered slabs) */
    st->n_absorb++;
    st->absorb = 1;
    res = fr_form_region(st, s);
    st->absorb = 0;
    if (res == FR_ERROR) return CDT3_ELIMIT;
    if (res == FR_LOST_SEGMENT) {
      cdt3_status r = fr_segs_recover(st);
      return r ? r : fr_queue_push(st, s);
    }
    res = fr_find_crossing(st);
    ncross = st->cav.n;
    if (res == FR_OK) res = st->cav.n ? fr_remesh_cavity(st) : fr_remesh_region(st);
    if (res == FR_OK) st->n_absorb_ok++;
  }
  if (res == FR_ERROR) return CDT3_ELIMIT;
  if (res == FR_FLAT_CROSSING) st->n_flat_cross++;
  static const char *const what[] = {"ok",         "failed",          "halves disagree", "wrong side",
                                     "lost segment", "coplanar crossing", "error"};
  core_log(st->ctx, 2, "facets: facet %u region of %zu subfaces (%zu missing edges): %s %s (%zu crossing tets)%s%s",
           st->facet, st->reg.n, st->inner.n / 2, ncross ? "remeshcavity" : "remeshregion", what[res], ncross,
           res != FR_OK && ncross ? ": " : "", res != FR_OK && ncross && st->why ? st->why : "");
  FR_CHECK(st, what[res]);
  /* A route that says OK must have recovered s (marked, or replaced by the
   * tetrahedralization's own faces). If not, believing it would form the same
   * region again and again without a Steiner point: refine instead. */
  if (res == FR_OK && !(st->c->surf.fl[s] & (CT_S_DONE | CT_S_DEAD))) {
    st->n_false_ok++;
    res = FR_FAIL;
  }
  if (res == FR_OK) return CDT3_OK;
  if (res == FR_FAIL && st->seg_rules && st->wrap_seg != CT_NONE && !(st->c->surf.fl[s] & FR_S_DEFERRED)) {
    int n = 0;
    cdt3_status r = defer_behind(st, st->wrap_seg, &n);
    if (r || n) {
      st->c->surf.fl[s] |= FR_S_DEFERRED;
      st->n_deferred++;
      return r ? r : fr_queue_push(st, s);
    }
  }
  cdt3_status r = fr_refine_region(st, s);
  FR_CHECK(st, "refineregion");
  return r ? r : fr_queue_push(st, s);
}

/* The subsegments Lawson flips could not get past (st->unsafe): each one
 * still live and still beside a face that is not locally Delaunay is split
 * at its midpoint (its facets' subfaces requeued), then lost subsegments are
 * recovered. The new insertions may queue more; Steiner bounds end it. */
static cdt3_status split_unsafe(fr_state *st) {
  cdt3_status r = CDT3_OK;
  while (!r && st->unsafe.n) {
    uint32_t g = st->unsafe.a[--st->unsafe.n];
    if ((st->c->segs.flags[g] & CT_SEG_DEAD) || !fr_edge_nondelaunay(st, st->c->segs.ab[2 * (size_t)g], st->c->segs.ab[2 * (size_t)g + 1]))
      continue;
    st->n_seg_unsafe++;
    core_log(st->ctx, 2, "facets: subsegment %u-%u beside a face that is not locally Delaunay: split",
             st->c->segs.ab[2 * (size_t)g], st->c->segs.ab[2 * (size_t)g + 1]);
    r = fr_split_subseg(st, g, NULL, NULL);
    if (!r) r = fr_segs_recover(st);
  }
  return r;
}

/* Final state: every live subface recovered, every subsegment an edge, and no
 * triangle a subface of two facets. The last happens on a valid but nearly
 * folded input: two facets sharing a segment lie on the same side of it in
 * their common projection (a dihedral angle near 0, e.g. a jittered sliver
 * folded onto its neighbour), and the segment's Steiner points, rounded off
 * its line, make a flat triangle of three consecutive ones that both facets'
 * CDTs contain. Both would then write it (once per orientation) and the mesh
 * would not be a valid surface; refuse instead. The face hash keeps the last
 * subface added per vertex triple, so a live subface that finds another live
 * one there has a twin. */
static cdt3_status check_done(fr_state *st) {
  char nm[400];
  const plc_prep *pp = st->pp;
  uint32_t base = (uint32_t)pp->plc->firstnumber;
  for (uint32_t s = 0; s < st->c->surf.n; s++) {
    if (st->c->surf.fl[s] & CT_S_DEAD) continue;
    const uint32_t *v = st->c->surf.v + 3 * (size_t)s;
    uint32_t g = ct_surf_find(&st->c->surf, v[0], v[1], v[2]);
    if (g == CT_NONE || g == s || (st->c->surf.fl[g] & CT_S_DEAD)) continue;
    uint32_t f = st->c->surf.fct[s], f2 = st->c->surf.fct[g];
    return core_error(st->ctx, CDT3_EFAIL,
                      "%s: facet recovery: subface %u-%u-%u is also one of facet %u (line %u): the two "
                      "facets fold onto each other closer than the rounding of their Steiner points",
                      ct_facet_name(st->c, f, nm, sizeof nm), v[0] + base, v[1] + base, v[2] + base,
                      pp->fct_in[pp->fct_in_start[f2]] + base, pp->fct_line[f2]);
  }
  for (uint32_t s = 0; s < st->c->surf.n; s++) {
    uint8_t fl = st->c->surf.fl[s];
    if (fl & CT_S_DEAD) continue;
    const uint32_t *v = st->c->surf.v + 3 * (size_t)s;
    uint32_t t;
    int i;
    if (!(fl & CT_S_DONE) || !dt_find_face(st->T, v[0], v[1], v[2], &t, &i) || !dt_constraint(st->T, t, i))
      return core_error(st->ctx, CDT3_EFAIL, "%s: facet recovery left subface %u-%u-%u missing",
                        ct_facet_name(st->c, st->c->surf.fct[s], nm, sizeof nm),
                        v[0] + (uint32_t)st->pp->plc->firstnumber, v[1] + (uint32_t)st->pp->plc->firstnumber,
                        v[2] + (uint32_t)st->pp->plc->firstnumber);
  }
  for (uint32_t g = 0; g < st->c->segs.n; g++) {
    if ((st->c->segs.flags[g] & CT_SEG_DEAD)) continue;
    uint32_t a = st->c->segs.ab[2 * (size_t)g], b = st->c->segs.ab[2 * (size_t)g + 1];
    if (!ct_has_edge(st->c, a, b))
      return core_error(st->ctx, CDT3_EFAIL, "facet recovery left subsegment %u-%u missing",
                        a + (uint32_t)st->pp->plc->firstnumber, b + (uint32_t)st->pp->plc->firstnumber);
  }
  return CDT3_OK;
}

/* The faces facet recovery left not locally Delaunay: Lawson flips from each,
 * up to three rounds; carving's guard then refuses what is left. */
static cdt3_status final_repair(fr_state *st) {
  uint32_t first[3];
  uint64_t bad = fr_delaunay_count(st, NULL, first);
  cdt3_status r = CDT3_OK;
  for (int round = 0; !r && bad && round < 3; round++) {
    core_event_add(st->ctx, "facets.delaunay_repair_rounds", 1);
    r = fr_delaunay_repair(st, NULL);
    bad = fr_delaunay_count(st, NULL, first);
  }
  return r;
}

static cdt3_status run(fr_state *st) {
  cdt3_status r = CDT3_OK;
  /* phase 2 leaves every subsegment an edge; make sure before relying on it */
  for (uint32_t g = 0; !r && g < st->c->segs.n; g++)
    if (!(st->c->segs.flags[g] & CT_SEG_DEAD) && !ct_has_edge(st->c, st->c->segs.ab[2 * (size_t)g], st->c->segs.ab[2 * (size_t)g + 1]))
      r = ct_push(st->ctx, &st->missing, g);
  if (!r) r = fr_segs_recover(st);
  ct_vec *q = &st->queue;
  uint64_t since_progress = 0;
  while (!r && (st->unsafe.n || st->queue_head < q->n)) {
    if (st->unsafe.n) { /* between two steps: every subface consistent */
      r = split_unsafe(st);
      continue;
    }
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
      st->n_present++;
      since_progress = 0;
      continue;
    }
    /* postpone (once) a subface none of whose edges exists: recovering its
     * neighbours usually creates one; never once the queue stalls */
    if (!(*fl & FR_S_POSTPONED) && since_progress < q->n - st->queue_head + 1 && !any_edge(st, s)) {
      *fl |= FR_S_POSTPONED;
      st->n_postponed++;
      since_progress++;
      r = fr_queue_push(st, s);
      continue;
    }
    since_progress = 0;
    r = recover_one(st, s);
  }
  if (!r) r = check_done(st);
  if (!r) r = final_repair(st);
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

#ifdef FR_DEBUG_CHECKS
/* Debug builds only (-DFR_DEBUG_CHECKS): every interior face of T that is
 * not a constraint must be locally Delaunay; prints the first offender. */
#include <stdio.h>
int fr_debug_delaunay(fr_state *st, const char *when);
int fr_debug_delaunay(fr_state *st, const char *when) {
  dt_tess *T = st->T;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (dt_is_dead(T, t) || dt_is_ghost(T, t)) continue;
    for (int i = 0; i < 4; i++) {
      if (dt_constraint(T, t, i)) continue;
      uint32_t u = dt_nbr(T, t, i);
      if (dt_is_ghost(T, u) || u < t) continue;
      uint32_t w = T->vert[4 * (size_t)u + dt_nbr_face(T, t, i)];
      const uint32_t *v = T->vert + 4 * (size_t)t;
      if (pred_insphere(dt_point(T, v[0]), dt_point(T, v[1]), dt_point(T, v[2]), dt_point(T, v[3]),
                        dt_point(T, w)) > 0) {
        fprintf(stderr, "DEBUG %s: face %u %u %u of tets %u %u not locally Delaunay (apex %u)\n", when,
                v[dt_face_vert[i][0]], v[dt_face_vert[i][1]], v[dt_face_vert[i][2]], t, u, w);
        const uint32_t *x = T->vert + 4 * (size_t)u;
        fprintf(stderr, "DEBUG   tet %u: %u %u %u %u flags %x; tet %u: %u %u %u %u flags %x\n", t, v[0], v[1], v[2],
                v[3], T->flags[t], u, x[0], x[1], x[2], x[3], T->flags[u]);
        return 1;
      }
    }
  }
  return 0;
}
#endif
