/* vf_geom.h -- exact rational geometry (GMP mpq) for the tolerance measures:
 * distance of a point from a segment, Newell normals, best planes, the facet
 * merge criterion. Used on the few Steiner points and merge candidates, where
 * speed does not matter and rationals keep everything exact. */
#ifndef VF_GEOM_H
#define VF_GEOM_H

#include "vf_plc.h"

#include <gmp.h>
#include <stdint.h>

/* Position of w against segment ab (a != b): num = (w-a).(b-a) (the parameter
 * times |b-a|^2) and the test |(w-a) x (b-a)|^2 <= tol^2 |b-a|^2. Sets *dist to
 * the distance of w from line ab (rounded). Returns 1 when w is within tol of
 * the line, 0 otherwise. num must be initialized. */
int vf_seg_locate(const double *a, const double *b, const double *w, double tol, mpq_t num,
                  double *dist);
/* Exact |b-a|^2 into out (initialized). */
void vf_seg_len2(const double *a, const double *b, mpq_t out);

/* Rational 3-vectors: out = x - y (doubles, exactly), out = a . b, out = a x b
 * (out distinct from a and b), init, clear. */
void vf_q3_sub(mpq_t out[3], const double *x, const double *y);
void vf_q3_cross(mpq_t out[3], mpq_t a[3], mpq_t b[3]);
void vf_q3_dot(mpq_t out, mpq_t a[3], mpq_t b[3]);
void vf_q3_init(mpq_t v[3]);
void vf_q3_clear(mpq_t v[3]);

/* Newell normal of facet f of p: sum of its polygons' Newell vectors (polygons
 * of >= 3 vertices), each signed to agree with the one of largest norm.
 * out[3] initialized. */
void vf_facet_newell(const vf_plc *p, uint32_t f, mpq_t out[3]);
/* The sum of facets fac[0..nfac-1]'s Newell normals, each turned to agree
 * with the sum so far (+ when orthogonal), times a positive power of two
 * (one exponent for all the facets' coordinates, so the sum is an integer
 * vector): its signs, its largest component and every sign of a product with
 * it are those of the rational sum. out[3] initialized. */
void vf_group_newell_z(const vf_plc *p, const uint32_t *fac, uint32_t nfac, mpz_t out[3]);
/* The coordinate axis of n's largest |component| (exact; the first on ties). */
int vf_major_axis(mpq_t n[3]);
/* n = (b - a) x (c - a) in doubles, the exact Newell normal of triangle abc
 * rounded, and per component the bound e of its error: 2^-51 (|t1| + |t2|)
 * for its two products t1, t2 (Shewchuk's ccwerrboundA, (3 + 16 eps) eps,
 * the differences' rounding included). Only for coordinates in vf_num's
 * filter range, where nothing here underflows or overflows. */
void vf_tri_cross_d(const double *a, const double *b, const double *c, double n[3], double e[3]);
/* vf_major_axis of the Newell normal (b - a) x (c - a) of triangle abc,
 * decided in doubles with a forward error bound, or -1 when the bound cannot
 * decide a comparison (then the caller takes the exact path). Only for
 * coordinates in vf_num's filter range (vf_num.filter_ok): 0 or magnitude in
 * [2^-100, 2^100], where no product here underflows or overflows. */
int vf_tri_major_axis(const double *a, const double *b, const double *c);

/* A plane measure over a vertex set: normal n (exact), centroid c (exact) and
 * the largest |n.(v-c)| over the set ("slab"), all in mpq. */
typedef struct vf_plane {
  mpq_t n[3], c[3], slab, n2; /* n2 = |n|^2 */
  double tol;                 /* the tolerance of points on it (vf_carrier_tol), set by the caller */
} vf_plane;
void vf_plane_init(vf_plane *pl);
void vf_plane_clear(vf_plane *pl);
/* Fits pl to the nv points ids[] of p (coordinates p->xyz) with normal n. */
void vf_plane_fit(vf_plane *pl, const vf_plc *p, const uint32_t *ids, uint32_t nv,
                  mpq_t n[3]);
/* Excess distance of x beyond the slab, |n.(x-c)|/|n| - slab/|n| (0 when
 * inside): returns 1 when the excess is <= tol (exactly decided), and sets
 * *excess (rounded). */
int vf_plane_excess(const vf_plane *pl, const double *x, double tol, double *excess);

/* The merge criterion of the project: facets F and G may be merged when every
 * vertex of F u G lies within tol * L of the plane through the vertex centroid
 * of F u G with normal N_F + s N_G (s = sign of N_F . N_G, + when 0), L = the
 * bounding-box diagonal of F u G. nF, nG: the facets' Newell normals
 * (vf_facet_newell). Returns 1 when it holds; *dev = the largest distance / L
 * (rounded). */
int vf_merge_ok(const vf_plc *p, uint32_t F, uint32_t G, mpq_t nF[3], mpq_t nG[3], double tol,
                double *dev);
/* The same measure in doubles, its rounding bounded (coordinates in vf_num's
 * filter range): 0 when F u G is beyond the tolerance by more than the
 * rounding can explain (then vf_merge_ok fails too), 2 when within it by more
 * (then vf_merge_ok holds), 1 when vf_merge_ok must decide. *dev as there,
 * rough. */
int vf_merge_maybe(const vf_plc *p, uint32_t F, uint32_t G, double tol, double *dev);

#endif
