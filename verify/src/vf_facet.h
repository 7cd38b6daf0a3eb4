/* vf_facet.h -- the facet groups of check F (internal to F): facets joined
 * across merged-away segments, the segments that constrain each group (its
 * own polygon edges, and any other segment lying inside it: vf_facet_extra.c),
 * the groups of a mesh vertex, projection planes and regions. */
#ifndef VF_FACET_H
#define VF_FACET_H

#include "vf_region.h"
#include "vf_util.h"
#include "vf_verify.h"

#include <stddef.h>
#include <stdint.h>

#define VF_MAXG 2048 /* a vertex on more groups than this does not restrict attribution */

typedef struct vf_fctx {
  vf_state *st;
  const vf_mesh *m;
  const vf_plc *p;
  uint32_t *gid;          /* per facet: group id (dense, by smallest facet) */
  uint32_t ngroups;
  uint32_t *goff, *gfac;  /* facets of group g */
  uint32_t *pfoff, *pfac; /* per PLC point: facets holding it */
  uint32_t *fsoff, *fseg; /* per facet: its segments */
  /* in-facet constraints: segments inside a group that are not its own */
  uint32_t *xoff, *xg;    /* per segment: the groups it lies inside */
  uint32_t *gxoff, *gxs;  /* per group: those segments, ascending */
  uint64_t nextra, nextra_tested;
  uint64_t nuncovered;     /* enclosed cells no member facet covers (vf_fg_region) */
  int merge_present;      /* which of S's mergeable chains (state 3) are joined:
                             0 none, 1 those the tiling ignores, 2 all */
  uint8_t *joined;        /* per segment: its facets are joined across it */
  uint32_t nkept_unsafe;  /* mergeable chains not joined: a member of their group
                             would make it no planar region (vf_maudit.h) */
  uint8_t *gaxis;         /* per group: 1 + the axis its projection drops, 0 not yet
                             known (vf_fg_axes fills it; one thread) */
} vf_fctx;

/* Groups, incidences and in-facet constraints of st (S passed); facets are
 * joined across merged-away segments and, by merge_present, across mergeable
 * chains: 1 those with an edge that fewer than two .face rows hold (the tiling
 * ignores it), 2 all. Fills st->fgroup and st->nmerged_groups. 0 ok, -1 out of
 * memory (free c anyway). */
int vf_fctx_build(vf_fctx *c, vf_state *st, int merge_present);
void vf_fctx_free(vf_fctx *c);
/* Groups mesh vertex v belongs to (sorted, distinct) into out (VF_MAXG
 * room); -1 = any (facet Steiner point or interior), else the count. */
int vf_fg_vertex_groups(const vf_fctx *c, uint32_t v, uint32_t *out);
/* Projection plane of group g (largest component of its exact Newell normal;
 * remembered in c->gaxis). */
void vf_fg_axes(const vf_fctx *c, uint32_t g, int *ax, int *ay);
/* F's second choice for group g: the plane of the second largest component of
 * the same normal when that component is nonzero and at least half the
 * largest (exact), so that the projection stays a bijection of the group's
 * plane at most 65.9 degrees from the normal (the
 * largest component's: 54.7); returns the axis it drops, or -1
 * (no such plane; ax, ay untouched). */
int vf_fg_axes_alt(const vf_fctx *c, uint32_t g, int *ax, int *ay);
/* The segments constraining group g, ascending, into out: its own (not
 * merged away, nor mergeable chains with merge_present) and its in-facet
 * constraints. 0 ok, -1 out of memory. */
int vf_fg_segments(const vf_fctx *c, uint32_t g, vf_u32v *out);
/* The region of group g with segments gs (see vf_region_build); for a group
 * of several facets, without the enclosed cells that none of its facets
 * covers (the region is the union of its facets' regions). */
int vf_fg_region(vf_fctx *c, uint32_t g, const vf_u32v *gs, int ax, int ay, vf_region *rg,
                 uint8_t *inl, uint8_t *inr, char *err, size_t errlen);
/* 1 when the centroid of a, b, cc lies in facet f's own region (its polygons
 * and holes alone, in projection (ax, ay)), 0 when not or the region is
 * ill-defined, -1 out of memory. */
int vf_facet_holds(vf_fctx *c, uint32_t f, int ax, int ay, const double *a, const double *b,
                   const double *cc);
/* Finds the in-facet constraints (called by vf_fctx_build). 0 ok, -1 oom. */
int vf_facet_extra(vf_fctx *c);

#endif
