/* vf_region.h -- the region of a facet (or of a group of merged facets) in
 * its projection plane, as TetGen defines it for .poly: the part of the plane
 * enclosed by the segments, minus the areas that hold a hole point. Built as
 * the planar arrangement of the segments (they must not cross or touch except
 * at shared endpoints in the projection): faces of each connected component by
 * angular order around vertices, nesting of components by exact winding
 * numbers (the innermost containing face has the smallest exact area), then
 * cells = faces merged with the outer faces of the components they hold.
 * Result: for every segment, whether its left and right sides are in the
 * region. Everything is exact (filtered orient2d, GMP areas). */
#ifndef VF_REGION_H
#define VF_REGION_H

#include "vf_mesh.h"
#include "vf_num.h"

#include <gmp.h>
#include <stddef.h>
#include <stdint.h>

typedef struct vf_region {
  vf_num *nm;
  const vf_mesh *m;    /* ids in messages are the mesh's file ids */
  const double *xyz;   /* mesh coordinates */
  int ax, ay;          /* projection: coordinates ax, ay of each point */
  uint32_t nv, ns;
  uint32_t *vid;       /* local vertex -> mesh id */
  uint32_t *sv;        /* 2 per segment: local vertex ids (as given: a -> b) */
  uint32_t *hoff, *hout; /* per local vertex: outgoing half-edges in CCW order */
  uint32_t *hpos;      /* per half-edge: its index in its origin's list */
  uint32_t *hcyc;      /* per half-edge: its face cycle */
  uint32_t ncyc;
  int *csign;          /* per cycle: sign of its exact area (> 0 bounded face) */
  mpz_t *carea;        /* per cycle: twice its area, scaled; all 0 when at most one
                          cycle is bounded (areas are compared only between those) */
  uint32_t *cfirst;    /* per cycle: one of its half-edges */
  double *cbox;        /* per cycle: x min, x max, y min, y max of its vertices */
  uint32_t *ccell;     /* per cycle: its cell (cycle id of the cell's face, or ncyc = unbounded) */
  uint8_t *cin;        /* per cycle: 1 when its cell is in the region */
} vf_region;

/* Builds the region of ns segments seg[2k], seg[2k+1] (mesh ids) with nh hole
 * points holes[3h..] (3D, projected). in_left[k] / in_right[k] receive whether
 * the left / right side of segment k (from seg[2k] to seg[2k+1], in the (ax,ay)
 * plane) is in the region. 0 ok; 1 when the region is ill-defined (message in
 * err: crossing or overlapping segments in the projection, a hole point on a
 * segment); -1 out of memory. The region stays usable for vf_region_locate. */
int vf_region_build(vf_region *rg, vf_num *nm, const vf_mesh *m, int ax, int ay, uint32_t ns,
                    const uint32_t *seg, uint32_t nh, const double *holes, uint8_t *in_left,
                    uint8_t *in_right, char *err, size_t errlen);
/* 1 when the centroid of a, b, c (3D points, projected) is in the region. */
int vf_region_locate(const vf_region *rg, const double *a, const double *b, const double *c);
/* The cell holding that centroid (an id of rg->ccell's range; rg->ncyc for the
 * unbounded cell); *in: whether the cell is in the region. */
uint32_t vf_region_cell(const vf_region *rg, const double *a, const double *b, const double *c,
                        int *in);
void vf_region_free(vf_region *rg);

#endif
