/* segdt.h -- what segment recovery needs from the tetrahedralization: a thin
 * adapter over algo/delaunay's dt_tess, so the recovery code reads the mesh
 * through a handful of calls.
 *
 * Conventions (those of delaunay.h): vertex ids are the input point ids for
 * input points and consecutive ids >= the number of input points for Steiner
 * points; tets are slot ids; tet t has 4 vertex ids, positively oriented
 * (orient3d > 0) unless it is a ghost tet (SEGDT_INF at corner 3); the
 * neighbour across the face opposite corner i is segdt_adj(d, t, i), never
 * missing (ghost tets close the hull). The vertex map must be built.
 */
#ifndef CDT3_SEGDT_H
#define CDT3_SEGDT_H

#include "delaunay.h"

typedef dt_tess segdt;

/* The infinite vertex's id as segdt_tet reports it. */
static inline uint32_t segdt_inf(const segdt *d) {
  (void)d;
  return DT_INF;
}
/* Coordinates of vertex v (3 doubles). */
static inline const double *segdt_xyz(const segdt *d, uint32_t v) { return dt_point(d, v); }
/* Number of vertex ids in use (input points + Steiner points). */
static inline uint32_t segdt_nverts(const segdt *d) { return d->npoints; }
/* Tet slots (some may be free) and whether slot t holds a live tet. */
static inline uint32_t segdt_ntet_slots(const segdt *d) { return d->ntets; }
static inline int segdt_tet_live(const segdt *d, uint32_t t) { return !dt_is_dead(d, t); }
/* The 4 vertices of live tet t. */
static inline const uint32_t *segdt_tet(const segdt *d, uint32_t t) { return d->vert + 4 * (size_t)t; }
/* The tet across the face of t opposite its corner i. */
static inline uint32_t segdt_adj(const segdt *d, uint32_t t, int i) { return dt_nbr(d, t, i); }
/* Corner 4t'+j facing corner i of tet t. */
static inline uint32_t segdt_adj_corner(const segdt *d, uint32_t t, int i) { return d->adj[4 * (size_t)t + i]; }
/* A live tet incident to vertex v (v inserted). */
static inline uint32_t segdt_vertex_tet(const segdt *d, uint32_t v) { return d->vtet[v]; }
/* Inserts a new vertex at p (Bowyer-Watson, Delaunay with the symbolic
 * perturbation), starting the search at tet hint; *v = its id. CDT3_EFAIL
 * when p coincides with a vertex, *v = that vertex (the caller names it). */
cdt3_status segdt_insert(segdt *d, const double p[3], uint32_t hint, uint32_t *v);

#endif
