/* mesh.h -- the output mesh: plain arrays, no adjacency (internal layout of
 * cdt3_mesh). Input points come first and keep their order and coordinates;
 * Steiner points follow in insertion order. */
#ifndef CDT3_MESH_H
#define CDT3_MESH_H

#include "core.h"

struct cdt3_mesh {
  cdt3_ctx *ctx;
  uint32_t npoints;
  double *xyz;          /* 3 per point */
  uint8_t *kind;        /* cdt3_point_kind per point */
  uint32_t *carrier;    /* 2 per point: what a Steiner point was put on (cdt3.h,
                           cdt3_mesh_point_carriers); CDT3_NONE when unknown */
  int has_carriers;     /* the mesher filled carrier, face_facet and facet_rep */
  uint32_t nfacets_in;  /* input facets */
  uint32_t *facet_rep;  /* per input facet: the lowest input facet of the merged facet it is
                           part of (itself when not merged), CDT3_NONE for a line facet */
  int32_t *point_marker;
  uint32_t ntets;
  uint32_t *tet;        /* 4 per tet, orient3d > 0 */
  double *tet_region;   /* per tet, NULL when the PLC has no regions */
  uint32_t nfaces;
  uint32_t *face;       /* 3 per face */
  int32_t *face_facet;  /* input facet id, -1 on the convex hull of a hull mesh */
  int32_t *face_marker;
  uint32_t nedges;
  uint32_t *edge;       /* 2 per edge */
  int32_t *edge_marker;
};

/* An empty mesh of the given sizes, arrays allocated (tet_region only when
 * with_regions); contents uninitialised. NULL and ctx error on failure. */
cdt3_mesh *mesh_new(cdt3_ctx *ctx, uint32_t npoints, uint32_t ntets, uint32_t nfaces,
                    uint32_t nedges, int with_regions);

#endif
