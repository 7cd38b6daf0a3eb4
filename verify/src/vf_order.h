/* vf_order.h -- renumbers a mesh's points in place by the Morton code of their
 * coordinates. Every large pass of the checks walks per-point arrays in point
 * order; with file ids (often random in space) each step is a cache miss, in
 * Morton order neighbours have nearby ids. The checks do not depend on the
 * numbering (only which violation is met first may change); the file ids stay
 * in m->orig / m->label and every message prints them (vf_mesh_id). */
#ifndef VF_ORDER_H
#define VF_ORDER_H

#include "vf_mesh.h"

/* Relabels points, tet/face/edge rows (ids naming no point stay VF_BADID) and
 * point attributes; fills m->orig and m->label. Row order is kept. Equal keys
 * keep file order. 0 ok, -1 out of memory (m unchanged). */
int vf_mesh_morton(vf_mesh *m);
/* The low 21 bits of x spread to every third bit (one axis of a Morton key). */
uint64_t vf_spread3(uint64_t x);

#endif
