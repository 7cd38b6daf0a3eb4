/* vf_topo.h -- combinatorial structure of a tetrahedral mesh, built from the
 * tet list alone (no geometry): vertex stars, the tets around every edge,
 * face matching with the listed subfaces, tet adjacency, vertex degrees.
 *
 * Local numbering: face i of tet t is the face opposite its vertex i; its
 * outward orientation for a positive tet is VF_FACE_OUT[i] (see vf_topo.c).
 * A tet face is named tf = 4*t + i.
 *
 * Only tets with 4 valid, distinct ids take part (others are in no star and
 * match nothing); .face rows likewise. Everything is computed per vertex u
 * from its star: every edge uw (u < w) from the tets of u's star holding w,
 * every face uwa (u < w < a) at its smallest edge uw. Vertices go in order,
 * split into contiguous ranges run on threads and merged in order, so the
 * result and the first example of every anomaly (lexicographic in the sorted
 * vertex triple) do not depend on the thread count. It is fast when vertex ids
 * follow space (vf_order.h): stars of consecutive vertices share tets. */
#ifndef VF_TOPO_H
#define VF_TOPO_H

#include "vf_mesh.h"
#include "vf_util.h"

#include <stdint.h>

#define VF_MULTI (UINT32_MAX - 1) /* adj value: the face is in 3 or more tets */

extern const int VF_FACE_OUT[4][3];

typedef struct vf_topo {
  uint32_t ntets, npoints;
  uint32_t *adj;        /* 4 per tet: tf of the tet across face i, VF_NONE, or VF_MULTI */
  uint8_t *sub;         /* 4 per tet: 1 when face i is listed in .face */
  uint32_t *face_tf;    /* per .face row: the smallest tet face equal to it, or VF_NONE */
  uint32_t *vnf;        /* per point: mesh triangles (in >= 1 tet) holding it */
  uint32_t *deg;        /* per point: its neighbours (mesh edges at it) */
  uint64_t nedges;      /* unique mesh edges */
  uint32_t nbnd;        /* boundary faces (in exactly one tet), as tf, ascending */
  uint32_t *bnd;
  /* anomalies met while matching, with the first example of each */
  uint64_t n_multi, n_sameorient, n_dupsub;
  uint32_t ex_multi[3], ex_same[2], ex_dupsub;

  uint32_t *vtoff;      /* npoints+1: the tets holding v are vtet[vtoff[v] .. vtoff[v+1]-1], ascending */
  uint32_t *vtet;
  uint8_t *vtl;          /* per vtet entry: the local index of its vertex v in its tet */
} vf_topo;

/* The k tets around an edge uv (u < v), ascending: tet[j], its apex pair
 * (x[j], y[j]) -- its other two vertices, ordered so that (u, v, x, y) is an
 * even permutation of the tet's row (orient(u,v,x,y) > 0 for a positive tet)
 * -- and, across its faces uvx and uvy, the index of the one other tet holding
 * that face, VF_NONE (no other: a boundary face) or VF_MULTI (two or more). */
typedef struct vf_edge_ring {
  uint32_t k;
  const uint32_t *tet, *x, *y, *ox, *oy;
} vf_edge_ring;

/* Called once per edge uv (u < v) during the build, on the thread of u's
 * range `chunk` (ranges contiguous, in order; edges of a range in order of u,
 * then v). It must not read tp->adj (not complete yet). */
typedef void (*vf_edge_visit)(void *arg, int chunk, uint32_t u, uint32_t v, const vf_edge_ring *e);

/* Builds everything above for mesh m with up to `threads` threads, calling
 * visit (when not NULL) for every edge; tp must be zeroed or freed before.
 * 0 ok, -1 out of memory (tp then partly filled: free it). */
int vf_topo_build(vf_topo *tp, const vf_mesh *m, int threads, vf_edge_visit visit, void *arg);
void vf_topo_free(vf_topo *tp);
/* The smallest tet holding both a and b (so: whether ab is a mesh edge), or VF_NONE. */
uint32_t vf_topo_edge_tet(const vf_topo *tp, const vf_mesh *m, uint32_t a, uint32_t b);
/* The distinct neighbours of v, ascending, into out (emptied first). 0 ok, -1 out of memory. */
int vf_topo_neighbours(const vf_topo *tp, const vf_mesh *m, uint32_t v, vf_u32v *out);
/* Parity (0 even, 1 odd) of the permutation that sorts v[0..2]. */
int vf_parity3(const uint32_t v[3]);
/* Local index (0..3) of vertex v in tet t of m, or -1. */
int vf_local_index(const uint32_t *t, uint32_t v);

#endif
