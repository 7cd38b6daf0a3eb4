/* fr_internal.h -- shared internals of facet recovery (fr_*.c); other modules
 * use recover.h. */
#ifndef CDT3_FR_INTERNAL_H
#define CDT3_FR_INTERNAL_H

#include "recover.h"

#define FR_TOMB (FR_NONE - 1)

/* Region and cavity step outcomes. */
typedef enum fr_res {
  FR_OK = 0,       /* done */
  FR_FAIL,         /* this route failed; nothing changed: try another */
  FR_DISAGREE,     /* the two halves triangulate the region differently */
  FR_WRONG_SIDE,   /* cavity growth pulled in a vertex on the wrong side */
  FR_LOST_SEGMENT, /* a subsegment is missing: recover it first (queued) */
  FR_FLAT_CROSSING, /* an edge in the facet's plane crosses the region (st->xflat) */
  FR_ERROR         /* a hard error (out of memory ...): status in the context */
} fr_res;

/* ---- fr_hash.c */
cdt3_status frh_put(cdt3_ctx *ctx, fr_hash *h, uint32_t a, uint32_t b, uint32_t c, uint32_t val);
/* The value of key (a, b, c), or FR_NONE. */
uint32_t frh_get(const fr_hash *h, uint32_t a, uint32_t b, uint32_t c);
void frh_del(fr_hash *h, uint32_t a, uint32_t b, uint32_t c);
void frh_free(cdt3_ctx *ctx, fr_hash *h);
/* Empties h (frees a large table, so that clearing stays cheap). */
void frh_clear(cdt3_ctx *ctx, fr_hash *h);

/* ---- vectors (fr_push, fr_vec_free: recover.h) */
static inline cdt3_status fr_push2(cdt3_ctx *ctx, fr_vec *v, uint32_t x, uint32_t y) {
  cdt3_status s = fr_push(ctx, v, x);
  return s ? s : fr_push(ctx, v, y);
}

/* ---- stamps (fr_queue.c). fr_fit makes every stamp array cover T's tets and
 * points; the *_new calls start a new epoch (all marks cleared). */
cdt3_status fr_fit(fr_state *st);
void fr_tnew(fr_state *st);
void fr_vnew(fr_state *st);
static inline int fr_tis(const fr_state *st, uint32_t t) { return st->tstamp[t] == st->tepoch; }
static inline void fr_tset(fr_state *st, uint32_t t) { st->tstamp[t] = st->tepoch; }
static inline int fr_vis(const fr_state *st, uint32_t v) { return st->vstamp[v] == st->vepoch; }
static inline void fr_vset(fr_state *st, uint32_t v) { st->vstamp[v] = st->vepoch; }
/* region membership (set by fr_form_region) */
static inline int fr_in_region_v(const fr_state *st, uint32_t v) {
  return v < st->cap_vstamp && st->rvstamp[v] == st->vreg_epoch;
}
static inline int fr_in_region_s(const fr_state *st, uint32_t s) {
  return s < st->cap_sstamp && st->sstamp[s] == st->sreg_epoch;
}

/* ---- fr_surf.c: subfaces */
/* Subfaces from the region triangles of every facet CDT of fs; projections
 * from the CDTs; facet membership of every CDT vertex. */
cdt3_status fr_surf_init(fr_state *st, const fct_set *fs);
void fr_surf_free(cdt3_ctx *ctx, fr_surf *S);
/* Appends subface (a, b, c) of facet f (counterclockwise in f's projection),
 * queued. *id may be NULL. */
cdt3_status fr_surf_add(fr_state *st, uint32_t f, uint32_t a, uint32_t b, uint32_t c, uint32_t *id);
/* Removes subface s (dead); when it was recovered, its constraint bit in T
 * is cleared. */
void fr_surf_kill(fr_state *st, uint32_t s);
/* The live subface of the same facet across the edge opposite corner i of
 * s, or FR_NONE. */
uint32_t fr_surf_across(const fr_surf *S, uint32_t s, int i);
/* The live subface of facet f holding the directed edge a -> b, or FR_NONE. */
static inline uint32_t fr_surf_dedge(const fr_surf *S, uint32_t f, uint32_t a, uint32_t b) {
  return frh_get(&S->edge, f, a, b);
}
/* Vertex v belongs to facet f (combinatorially: co-facet). */
static inline int fr_cofacet(const fr_surf *S, uint32_t f, uint32_t v) {
  return v != DT_INF && frh_get(&S->cof, f, v, 0) != FR_NONE;
}
/* Records v as a vertex of facet f (for fr_cofacet). */
cdt3_status fr_surf_add_vertex(fr_state *st, uint32_t f, uint32_t v);
/* orient2d of points a, b, c of T in facet f's projection. */
int fr_orient2d(const fr_state *st, uint32_t f, uint32_t a, uint32_t b, uint32_t c);
/* A Steiner point p on facet f, in two steps around its insertion into T.
 * fr_surf_cavity: the 2D Bowyer-Watson cavity K of p in f's subfaces (the
 * seeds, then neighbours across non-subsegment edges whose circumcircle holds
 * p strictly, in projection); its recovered subfaces are unmarked, so that the
 * 3D cavity can cross them (on the plane, p in a circumsphere of a tet on a
 * subface means p in the subface's circumcircle). fr_surf_fill: after the
 * insertion (q = p's vertex) replaces K by the fan from q over K's boundary,
 * without the edge {a, b} when q splits that subsegment (a = b = FR_NONE
 * otherwise); non-seed triangles whose outer edge would not face q are left
 * out of K first. The first *kseeds entries of K are the seeds (the valid,
 * distinct ones of seeds[]), nseeds of fr_surf_fill. CDT3_EFAIL when
 * a seed cannot be kept (q turns a subface over). Uses st->hk and st->tmp2. */
cdt3_status fr_surf_cavity(fr_state *st, uint32_t f, const uint32_t *seeds, int nseeds, const double *p,
                           fr_vec *K, int *kseeds);
cdt3_status fr_surf_fill(fr_state *st, uint32_t f, fr_vec *K, int nseeds, uint32_t q, uint32_t a, uint32_t b);
/* The ring of tets around the edge ab of T into st->tmp (grown as needed),
 * *n of them: 1; 0 when ab is no edge of T; -1 when out of memory. */
int fr_ring(fr_state *st, uint32_t a, uint32_t b, uint32_t *n);
/* Would point p, splitting the edge {a, b} of subface s of facet f, turn s's
 * halves over in projection (p not strictly left of s's other two edges)?
 * Exact on p as rounded; 0 when s is FR_NONE. */
int fr_surf_folds(const fr_state *st, uint32_t f, uint32_t s, uint32_t a, uint32_t b, const double p[3]);
/* Queues subface s (live, not recovered, not queued). */
cdt3_status fr_queue_push(fr_state *st, uint32_t s);
/* Clears the recovered state of s (and its constraint bit in T) and queues it. */
cdt3_status fr_surf_unrecover(fr_state *st, uint32_t s);
/* Marks s recovered: finds its face in T and sets the constraint bit. 0 when
 * the face is not in T. */
int fr_surf_mark(fr_state *st, uint32_t s);

/* ---- fr_segs.c: subsegments */
cdt3_status fr_segs_init(fr_state *st, const seg_state *ss);
void fr_segs_free(cdt3_ctx *ctx, fr_segs *G);
static inline uint32_t fr_segs_find(const fr_segs *G, uint32_t a, uint32_t b) {
  return a < b ? frh_get(&G->h, a, b, 0) : frh_get(&G->h, b, a, 0);
}
/* Splits live subsegment i at the point phase 2's rules take from reference
 * point ref (its projection, or the sphere rule at an acute end; ref NULL or
 * a point too near an end: the midpoint): the point goes into T (Bowyer-
 * Watson blocked at subfaces, after unmarking the subfaces it splits) and into
 * every facet of its segment; the halves replace i. *q the new vertex. */
cdt3_status fr_split_subseg(fr_state *st, uint32_t i, const double *ref, uint32_t *q);
/* After the insertion of q: queues (st->missing) every subsegment between two
 * neighbours of q that is no edge of T any more. */
cdt3_status fr_check_lost(fr_state *st, uint32_t q);
/* Splits queued missing subsegments until every one is an edge of T. */
cdt3_status fr_segs_recover(fr_state *st);

/* ---- fr_insert.c: Steiner points */
/* Checks the Steiner bounds before adding one; CDT3_ELIMIT naming facet f. */
cdt3_status fr_steiner_check(fr_state *st, uint32_t f);
/* Inserts p into T by Bowyer-Watson blocked at constraint faces; kind is the
 * new point's cdt3_point_kind. *q the new vertex. */
cdt3_status fr_insert_point(fr_state *st, const double p[3], uint32_t hint, uint8_t kind, uint32_t *q);
/* 1 when {a, b} is an edge of T. */
int fr_has_edge(fr_state *st, uint32_t a, uint32_t b);

/* ---- fr_flip.c */
/* Lawson flips (2-3, 3-2) of non-constraint faces that are not locally
 * Delaunay, from the faces of the tets around q, never removing a subsegment
 * or a constraint face. Faces that no such flip can repair stay (counted);
 * when the one flip would remove a subsegment, it goes to st->unsafe (split
 * by the queue after the current step). */
cdt3_status fr_lawson(fr_state *st, uint32_t q);
/* 1 when a face of T through the edge ab (between two finite tets, not a
 * constraint) is not locally Delaunay. */
int fr_edge_nondelaunay(fr_state *st, uint32_t a, uint32_t b);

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

/* Message prefix "NAME:LINE: facet F" of merged facet f. */
const char *fr_facet_name(const fr_state *st, uint32_t f, char *buf, size_t n);

#endif
