/* predicates.h -- exact geometric predicates (the only place geometric signs
 * are decided). Each predicate: a floating-point filter with a proven error
 * bound, then exact arithmetic, so the sign is the sign of the exact value for
 * any finite double input. Symbolic perturbation, where stated, breaks ties
 * deterministically by vertex index.
 *
 * Sign conventions (a, b, c, d, e point to 3 doubles; 2D versions to 2):
 *   pred_orient3d(a,b,c,d) = sign det[b-a, c-a, d-a]: > 0 when d lies on the side
 *     of plane abc that (b-a) x (c-a) points to. A tetrahedron abcd is positively
 *     oriented when it is > 0 (TetGen's .ele files use the same orientation).
 *   pred_insphere(a,b,c,d,e) for a positively oriented abcd: > 0 when e is
 *     strictly inside the circumsphere, < 0 outside, 0 on it.
 *   pred_orient2d(a,b,c) = sign det[b-a, c-a]: > 0 when abc turns counterclockwise.
 *   pred_incircle(a,b,c,d) for counterclockwise abc: > 0 when d is strictly
 *     inside the circumcircle.
 * All return -1, 0 or +1.
 *
 * Stages. pred_filter.h holds the inline filters (error bounds derived there);
 * exact.c the exact stage (expansion arithmetic on exactly rescaled inputs,
 * big integers when one call spans too many binary orders of magnitude);
 * sos.c the symbolic perturbation. Every function has a _st variant that counts
 * which stage decided in a pred_stats (owned by the caller: one per context or
 * per thread, no globals); pred_stats_report turns the counts into events.
 *
 * ---- Symbolic perturbation of insphere (Devillers & Teillaud 2011) ----
 * Each point i is lifted to w_i = |p_i|^2 + delta_i with 0 < delta_i, and
 * delta_i >> delta_j whenever gid_i > gid_j (infinitesimals: the point with the
 * larger index is perturbed "more"). Positions are not perturbed, so orient3d
 * is exact and unperturbed: no flat tetrahedron can appear. The lifted 5x5
 * determinant of rows (x, y, z, w, 1) is
 *     D5 = sum_k (-1)^k w_k O_k,   O_k = orient3d of the other four in order
 * (k = 0..4 for a..e), and insphere = -sign(D5) (raising a point's lift moves
 * it outwards: dD5/dw_e = O(a,b,c,d) > 0). Hence
 *     D5(delta) = D5 + sum_k delta_k (-1)^k O_k.
 * When D5 == 0 the sign is that of the first non-zero (-1)^k O_k, taking k in
 * decreasing order of index; insphere_sos = -that sign. The term of e is
 * O(a,b,c,d) != 0 for a proper tetrahedron, so the loop always decides. When
 * e has the largest index the answer is "outside": a later point on a common
 * sphere does not destroy the existing tets.
 * Infinite vertex: a ghost tet (a,b,c,INF) is positively oriented when
 * orient3d(a,b,c,x) > 0 for x on INF's side. p conflicts with it when
 * orient3d(a,b,c,p) > 0, or when p is coplanar and strictly inside the circle
 * of abc; cocircular ties are the limit of the rule above with INF a point far
 * on the positive side with an index larger than every real one: its own term
 * O(a,b,c,p) is 0, and for the largest index among a, b, c, p: p -> no
 * conflict; a vertex v of abc -> conflict iff the triangle with v replaced by p
 * has the orientation of abc in their plane (if collinear, the next index).
 */
#ifndef CDT3_PREDICATES_H
#define CDT3_PREDICATES_H

#include "core.h"
#include "pred_filter.h"

#include <stdint.h>

/* ---- stage counters */
enum { PRED_K_ORIENT2D, PRED_K_ORIENT3D, PRED_K_INCIRCLE, PRED_K_INSPHERE, PRED_NKINDS };
enum {
  PRED_S_FILTER,   /* the floating-point filter decided */
  PRED_S_EXACT,    /* exact expansion arithmetic decided (value non-zero or zero) */
  PRED_S_WIDE,     /* exact big-integer path (inputs span too many magnitudes) */
  PRED_S_SYMBOLIC, /* the exact value was 0 and the perturbation decided */
  PRED_S_DD,       /* the double-double stage of the exact path decided (insphere; exact_dd.c) */
  PRED_NSTAGES
};
typedef struct pred_stats {
  uint64_t n[PRED_NKINDS][PRED_NSTAGES];
} pred_stats;

/* Adds every non-zero counter of st to ctx's events as "pred.KIND_STAGE"
 * (e.g. pred.insphere_exact). */
void pred_stats_report(cdt3_ctx *ctx, const pred_stats *st);
/* dst += src (merging per-thread counters). */
void pred_stats_merge(pred_stats *dst, const pred_stats *src);

/* ---- the four basic predicates (exact; no perturbation) */
int pred_orient3d(const double *a, const double *b, const double *c, const double *d);
int pred_insphere(const double *a, const double *b, const double *c, const double *d,
                  const double *e);
int pred_orient2d(const double *a, const double *b, const double *c);
int pred_incircle(const double *a, const double *b, const double *c, const double *d);

/* Counted variants; st may be NULL. */
int pred_orient3d_st(pred_stats *st, const double *a, const double *b, const double *c,
                     const double *d);
int pred_insphere_st(pred_stats *st, const double *a, const double *b, const double *c,
                     const double *d, const double *e);
int pred_orient2d_st(pred_stats *st, const double *a, const double *b, const double *c);
int pred_incircle_st(pred_stats *st, const double *a, const double *b, const double *c,
                     const double *d);

/* Exact stage only (for callers that ran the inline filter of pred_filter.h
 * themselves and got 0). Counts PRED_S_EXACT or PRED_S_WIDE; st may be NULL. */
int pred_orient2d_exact(pred_stats *st, const double *a, const double *b, const double *c);
int pred_orient3d_exact(pred_stats *st, const double *a, const double *b, const double *c,
                        const double *d);
int pred_incircle_exact(pred_stats *st, const double *a, const double *b, const double *c,
                        const double *d);
int pred_insphere_exact(pred_stats *st, const double *a, const double *b, const double *c,
                        const double *d, const double *e);

/* ---- symbolic perturbation (scheme above) */

/* insphere with symbolic perturbation: never 0 for a positively oriented abcd.
 * ia..ie are the points' global indices (distinct); the tie-break depends only
 * on them, so every call on the same five points agrees. */
int pred_insphere_sos(const double *a, const double *b, const double *c, const double *d,
                      const double *e, uint32_t ia, uint32_t ib, uint32_t ic, uint32_t id,
                      uint32_t ie);
int pred_insphere_sos_st(pred_stats *st, const double *a, const double *b, const double *c,
                         const double *d, const double *e, uint32_t ia, uint32_t ib,
                         uint32_t ic, uint32_t id, uint32_t ie);
/* The tie-break alone, for a caller whose exact insphere returned 0. */
int pred_insphere_tiebreak(pred_stats *st, const double *const p[5], const uint32_t id[5]);

/* For p coplanar with the non-degenerate triangle abc (precondition; checked
 * by the caller): > 0 when p is strictly inside the circumcircle of abc, < 0
 * outside, 0 on it. Exact. */
int pred_incircle3d(pred_stats *st, const double *a, const double *b, const double *c,
                    const double *p);
/* Conflict of p with the ghost tet (a,b,c,INF), abc oriented so that INF is on
 * its positive side: +1 in conflict, -1 not (never 0 for p distinct from a, b,
 * c; needs abc non-degenerate). Perturbed consistently with insphere_sos. */
int pred_ghost_conflict_sos(pred_stats *st, const double *a, const double *b, const double *c,
                            const double *p, uint32_t ia, uint32_t ib, uint32_t ic,
                            uint32_t ip);

/* ---- classifications for segment and facet recovery (all exact) */

/* Three points on one line (also when two or three coincide). */
int pred_collinear3d(const double *a, const double *b, const double *c);

typedef enum pred_ps {
  PRED_PS_OFF = 0,     /* p is not on the closed segment ab */
  PRED_PS_INTERIOR,    /* p is on the open segment */
  PRED_PS_A,           /* p == a (bit-identical coordinates) */
  PRED_PS_B            /* p == b */
} pred_ps;
/* Where p lies relative to the segment ab (a != b). */
pred_ps pred_point_segment(const double *p, const double *a, const double *b);

/* 1 when some point of the open segment ab (a != b) rounds to v, coordinate
 * by coordinate round-to-nearest: the segment meets the box of the reals
 * that round to v (closed at the midpoints between v and its neighbouring
 * doubles; a zero coordinate of v stands for exactly 0). Exact. 0 as well
 * when a coordinate is nonzero and outside [2^-400, 2^400] in magnitude (the
 * expansions would underflow or overflow there). A point exactly on the open
 * segment gives 1; so does an end (points of the open segment next to it
 * round to it): callers exclude the ends. */
int pred_segment_rounds_to(const double *a, const double *b, const double *v);

/* Intersection of the closed segment pq (p != q) with the closed triangle abc
 * (non-degenerate). */
typedef enum pred_st_type {
  PRED_ST_DISJOINT = 0, /* no common point */
  PRED_ST_COPLANAR,     /* p, q, a, b, c coplanar: decide in 2D (not classified here) */
  PRED_ST_MEET          /* exactly one common point, described by seg / tri / index */
} pred_st_type;
typedef enum pred_st_seg {
  PRED_SEG_INTERIOR = 0, /* the common point is inside the open segment */
  PRED_SEG_P,            /* it is p (p lies on the triangle) */
  PRED_SEG_Q             /* it is q */
} pred_st_seg;
typedef enum pred_st_tri {
  PRED_TRI_INTERIOR = 0, /* inside the open triangle */
  PRED_TRI_EDGE,         /* on an open edge: index 0 = bc, 1 = ca, 2 = ab */
  PRED_TRI_VERTEX        /* at a vertex: index 0 = a, 1 = b, 2 = c */
} pred_st_tri;
typedef struct pred_st {
  pred_st_type type;
  pred_st_seg seg;
  pred_st_tri tri;
  int index;
  int op, oq; /* orient3d(a,b,c,p), orient3d(a,b,c,q) */
} pred_st;
/* Classifies how segment pq meets triangle abc; returns out->type. Built from
 * orientations only: op, oq against the plane, then the signs of
 * orient3d(p,q,a,b), (p,q,b,c), (p,q,c,a) for the position in the triangle. */
pred_st_type pred_segment_triangle(const double *p, const double *q, const double *a,
                                   const double *b, const double *c, pred_st *out);

#endif
