/* fr_internal.h -- shared internals of facet recovery (fr_*.c); other modules
 * use recover.h. */
#ifndef CDT3_FR_INTERNAL_H
#define CDT3_FR_INTERNAL_H

#include "recover.h"
#include "segrec.h"

/* Phase 3's subface flags (above ct's CT_S_DEAD and CT_S_DONE). */
enum {
  FR_S_QUEUED = CT_S_WORK,        /* in the queue */
  FR_S_POSTPONED = CT_S_WORK << 1 /* requeued once because none of its edges existed */
};

/* What the run counts, reported as events facets.* (fr_queue.c). */
typedef struct fr_counts {
  uint64_t subfaces, present, regions, postponed, cavity, cavity_ok, enlarged, grown_delaunay,
      wrong_side, disagree, cavity_fail, rounds_out, manifold, region_remesh, region_remesh_ok,
      flat_upper, flat_cross, replaced_tri, refine, encroach, steiner_facet, steiner_segment,
      seg_rerecovered, split_proj, split_sphere, split_mid, split_unfold, merge_dropped, false_ok,
      cavity_unrecover, glue_lost, absorb, absorb_ok, swallowed, fill_grown, inv_checks;
} fr_counts;

/* The missing region being recovered (fr_region.c). */
typedef struct fr_region {
  uint32_t facet;
  ct_vec reg;      /* subfaces of the region */
  ct_vec bnd;      /* 2 per directed boundary edge (region on its left) */
  ct_vec inner;    /* 2 per missing interior edge */
  ct_vec rverts;   /* the region's vertices */
  uint32_t vepoch; /* rvstamp == vepoch: vertex of the region */
  uint32_t sepoch; /* sstamp == sepoch: subface of the region */
  double box[6];
  int absorb;      /* fr_form_region also crosses existing edges (no
                      subsegment) to missing subfaces */
} fr_region;

/* The crossing tets of the region and the outcome of the last attempt on
 * them (fr_cross.c, fr_cavity.c, fr_remesh.c). */
typedef struct fr_cavity {
  ct_vec cav;      /* tets */
  ct_vec xedge;    /* 2 per crossing edge: top end, bottom end */
  ct_vec xflat;    /* 2 per edge crossing the region in its plane */
  const char *why; /* why the last REMESHCAVITY / REMESHREGION attempt stopped */
  int wrapped;     /* the last REMESHCAVITY found a region boundary edge (no
                      subsegment) inside the cavity */
} fr_cavity;

/* Scratch of single calls, never kept across them: stamps (marked = equal to
 * the epoch) of tets, vertices, region vertices and region subfaces; vloc[v]
 * a local id, valid while v is marked in vstamp; vectors and hashes. */
typedef struct fr_scratch {
  uint32_t *tstamp, *vstamp, *rvstamp, *sstamp, *vloc;
  size_t cap_tstamp, cap_vstamp, cap_sstamp;
  uint32_t tepoch, vepoch;
  ct_vec tmp, tmp2;
  ct_hash h1, h2, h3; /* of the region and cavity steps */
  ct_hash hk;         /* of the facet cavities of Steiner points */
} fr_scratch;

/* Phase 3 at work on a ct (private to fr_*.c): the queue, the policy's
 * bounds, the current region and cavity, counters and scratch. */
typedef struct fr_state {
  cdt3_ctx *ctx;
  ct *c;           /* not owned */
  const plc_prep *pp;
  dt_tess *T;      /* &c->T */
  uint8_t *acute;  /* per input point: phase 2's acute vertices */
  ct_vec queue;    /* FIFO of subfaces from queue_head */
  size_t queue_head;
  ct_vec missing;  /* subsegments to re-recover */
  ct_vec unmarked; /* subfaces fr_surf_cavity unmarked for the next insertion */
  uint64_t max_steiner;    /* on the total (phases 2 and 3); 0: the bound only */
  uint64_t steiner_before; /* Steiner points made before phase 3 */
  uint64_t bound;          /* on phase-3 Steiner points */
  uint64_t seed;
  fr_region rg;
  fr_cavity cv;
  fr_counts n;
  fr_scratch sc;
  cdt3_status err; /* the status behind an FR_ERROR that is no resource
                      limit (a refused subface, fr_surf_add); 0: CDT3_ELIMIT */
} fr_state;

/* qsort order of uint64_t keys (rank << 32 | id in the cavity fills). */
static inline int fr_cmp_u64(const void *a, const void *b) {
  uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return x < y ? -1 : x > y;
}

/* o = v's three ids in increasing order (the key of a face in a ct_hash). */
static inline void fr_sort3(const uint32_t v[3], uint32_t o[3]) {
  uint32_t a = v[0], b = v[1], c = v[2], t;
  if (a > b) t = a, a = b, b = t;
  if (b > c) t = b, b = c, c = t;
  if (a > b) t = a, a = b, b = t;
  o[0] = a, o[1] = b, o[2] = c;
}

/* Region and cavity step outcomes. */
typedef enum fr_res {
  FR_OK = 0,       /* done */
  FR_FAIL,         /* this step failed; nothing changed: escalate */
  FR_DISAGREE,     /* the two halves triangulate the region differently */
  FR_WRONG_SIDE,   /* a vertex of C on both sides: in both halves of dC, or interior and on no side */
  FR_LOST_SEGMENT, /* a subsegment is missing: recover it first (queued) */
  FR_FLAT_CROSSING, /* an edge in the facet's plane crosses the region (st->xflat) */
  FR_ERROR         /* a hard error (out of memory ...): message in the
                      context, status st->err or CDT3_ELIMIT */
} fr_res;

/* Where an edge {a, b} that no rule steers is split: at fr_split_param of the
 * way from its lower-id end, a parameter in [0.4, 0.6] hashed from the two
 * ids -- deterministic, the same from either side, and off the midpoint,
 * since the midpoints of a square's edges and its centre are cocircular
 * (refining squares at midpoints makes cocircular quadrilaterals, whose
 * diagonal the perturbation then chooses against the neighbouring level). */
static inline double fr_split_param(uint32_t a, uint32_t b) {
  uint64_t x = (uint64_t)(a < b ? a : b) << 32 | (a < b ? b : a);
  x ^= x >> 33, x *= 0xff51afd7ed558ccdull, x ^= x >> 33, x *= 0xc4ceb9fe1a85ec53ull, x ^= x >> 33;
  return 0.4 + 0.2 * (double)(x >> 11) * 0x1.0p-53;
}
/* The point at fr_split_param along the edge {a, b} of T, into p. */
void fr_split_point_of(const fr_state *st, uint32_t a, uint32_t b, double p[3]);

/* ---- stamps (fr_queue.c). fr_fit makes every stamp array cover T's tets and
 * points; the *_new calls start a new epoch (all marks cleared). */
cdt3_status fr_fit(fr_state *st);
void fr_tnew(fr_state *st);
void fr_vnew(fr_state *st);
static inline int fr_tis(const fr_state *st, uint32_t t) { return st->sc.tstamp[t] == st->sc.tepoch; }
static inline void fr_tset(fr_state *st, uint32_t t) { st->sc.tstamp[t] = st->sc.tepoch; }
static inline int fr_vis(const fr_state *st, uint32_t v) { return st->sc.vstamp[v] == st->sc.vepoch; }
static inline void fr_vset(fr_state *st, uint32_t v) { st->sc.vstamp[v] = st->sc.vepoch; }
/* region membership (set by fr_form_region) */
static inline int fr_in_region_v(const fr_state *st, uint32_t v) {
  return v < st->sc.cap_vstamp && st->sc.rvstamp[v] == st->rg.vepoch;
}
static inline int fr_in_region_s(const fr_state *st, uint32_t s) {
  return s < st->sc.cap_sstamp && st->sc.sstamp[s] == st->rg.sepoch;
}

/* ---- fr_surf.c: subfaces */
/* Subfaces from the region triangles of every facet CDT of c->fs (a
 * deferred one with recorded splits built on the spot, one without taken as
 * its own triangle; each freed once its subfaces exist, c->fs freed at the
 * end); projections from the CDTs; facet membership of every CDT vertex;
 * every subface queued. */
cdt3_status fr_surf_init(fr_state *st);
/* Appends subface (a, b, c) of facet f (counterclockwise in f's projection),
 * queued. *id may be NULL. */
cdt3_status fr_surf_add(fr_state *st, uint32_t f, uint32_t a, uint32_t b, uint32_t c, uint32_t *id);
/* A Steiner point p on facet f, in two steps around its insertion into T.
 * fr_surf_cavity: the 2D Bowyer-Watson cavity K of p in f's subfaces (the
 * seeds, then neighbours across non-subsegment edges whose circumcircle holds
 * p strictly, in projection); its recovered subfaces are unmarked, so that the
 * 3D cavity can cross them (on the plane, p in a circumsphere of a tet on a
 * subface means p in the subface's circumcircle). fr_surf_fill: after the
 * insertion (q = p's vertex) replaces K by the fan from q over K's boundary,
 * without the edge {a, b} when q splits that subsegment (a = b = CT_NONE
 * otherwise); non-seed triangles whose outer edge would not face q are left
 * out of K first. The first *kseeds entries of K are the seeds (the valid,
 * distinct ones of seeds[]), nseeds of fr_surf_fill. CDT3_EFAIL when
 * a seed cannot be kept (q turns a subface over). Uses st->hk and st->tmp2. */
cdt3_status fr_surf_cavity(fr_state *st, uint32_t f, const uint32_t *seeds, int nseeds, const double *p,
                           ct_vec *K, int *kseeds);
cdt3_status fr_surf_fill(fr_state *st, uint32_t f, ct_vec *K, int nseeds, uint32_t q, uint32_t a, uint32_t b);
/* The ring of tets around the edge ab of T into st->tmp (grown as needed),
 * *n of them: 1; 0 when ab is no edge of T; -1 when out of memory. */
int fr_ring(fr_state *st, uint32_t a, uint32_t b, uint32_t *n);
/* Would point p, splitting the edge {a, b} of subface s of facet f, turn s's
 * halves over in projection (p not strictly left of s's other two edges)?
 * Exact on p as rounded; 0 when s is CT_NONE. */
int fr_surf_folds(const fr_state *st, uint32_t f, uint32_t s, uint32_t a, uint32_t b, const double p[3]);
/* Queues subface s (live, not recovered, not queued). */
cdt3_status fr_queue_push(fr_state *st, uint32_t s);
/* Clears the recovered state of s (and its constraint bit in T) and queues it. */
cdt3_status fr_surf_unrecover(fr_state *st, uint32_t s);
/* Marks s recovered: finds its face in T and sets the constraint bit. 0 when
 * the face is not in T. */
int fr_surf_mark(fr_state *st, uint32_t s);

/* ---- fr_segs.c: subsegments */
/* Splits live subsegment i at the point phase 2's rules take from reference
 * point ref (its projection, or the sphere rule at an acute end; ref NULL or
 * a point too near an end: fr_split_param): the point goes into T
 * (fr_insert_point, after unmarking the subfaces it splits) and into every
 * facet of its segment; the halves replace i (queued in st->missing when
 * they are no edges). *q the new vertex. */
cdt3_status fr_split_subseg(fr_state *st, uint32_t i, const double *ref, uint32_t *q);
/* After the insertion of q: queues (st->missing) every subsegment between two
 * neighbours of q that is no edge of T any more. */
cdt3_status fr_check_lost(fr_state *st, uint32_t q);
/* Splits queued missing subsegments until every one is an edge of T. */
cdt3_status fr_segs_recover(fr_state *st);

/* ---- fr_insert.c: Steiner points */
/* Checks the Steiner bounds before adding one; CDT3_ELIMIT naming facet f. */
cdt3_status fr_steiner_check(fr_state *st, uint32_t f);
/* Inserts p into T, keeping T constrained Delaunay: the Bowyer-Watson
 * cavity of p (conflicts under T's perturbation) bounded by the recovered
 * subfaces p sees from inside; one it sees from behind or holds on both
 * sides is swallowed (unmarked, queued again), and so are the subfaces the
 * facet cavities of p unmarked (st->unmarked); the cavity is then filled by
 * the Delaunay tetrahedralization of its vertices and p, grown until every
 * face of its boundary is in that tetrahedralization and locally Delaunay
 * with the tet outside. Subsegments the fill drops go to st->missing. kind
 * and carrier are the new point's provenance (ct_set_prov). *q the new
 * vertex. CDT3_EFAIL when p coincides with a vertex. */
cdt3_status fr_insert_point(fr_state *st, const double p[3], uint32_t hint, uint8_t kind, uint32_t carrier,
                            uint32_t *q);

/* ---- fr_region.c */
/* Forms the missing region of subface s (st->reg, bnd, inner, rverts, the
 * region marks). FR_LOST_SEGMENT when a subsegment on the way is missing
 * (queued in st->missing). */
fr_res fr_form_region(fr_state *st, uint32_t s);
/* Side of point v of T against the region: +1 strictly above every region
 * subface, -1 below, 0 a region vertex or on every plane, 2 ambiguous. */
int fr_region_side(fr_state *st, uint32_t v);

/* ---- fr_cross.c */
/* The crossing tetrahedra of the region (st->cav, st->xedge).
 * FR_FLAT_CROSSING when an edge in the facet's plane crosses it (st->xflat). */
fr_res fr_find_crossing(fr_state *st);
/* Does the edge pq (two finite vertices off the facet) cross the open
 * region? 1 with *ptop = 1 when p is on the upper side (where
 * counterclockwise subfaces face); 2 when pq lies in the plane of a region
 * subface and crosses it there; 0 otherwise. */
int fr_edge_crosses(fr_state *st, uint32_t p, uint32_t q, int *ptop);

/* ---- fr_cavity.c */
/* REMESHCAVITY on st->cav. FR_OK: the region is recovered (T and the
 * subfaces updated). Otherwise nothing changed. */
fr_res fr_remesh_cavity(fr_state *st);

/* ---- fr_remesh.c */
/* REMESHREGION (no crossing tets): replaces the region's subfaces by the
 * faces of T that cover it. FR_FAIL when T's faces do not tile the region. */
fr_res fr_remesh_region(fr_state *st);

/* ---- fr_refine.c */
/* REFINEREGION: a Steiner point on the region (or on a subsegment it
 * encroaches), subfaces requeued, lost subsegments recovered. */
cdt3_status fr_refine_region(fr_state *st, uint32_t s);

/* ---- fr_queue.c: the invariant after every step */
/* With CDT3_CHECKS (Debug and sanitizer builds, -DCDT3_CHECKS=ON): ct_check up to the
 * constrained-Delaunay layer; CDT3_EFAIL naming the step and the witness when
 * it fails. Elsewhere CDT3_OK at no cost. */
cdt3_status fr_step_check(fr_state *st, const char *step);

#endif
