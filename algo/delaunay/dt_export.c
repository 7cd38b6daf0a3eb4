/* dt_export.c -- hands the tetrahedralization over to an output mesh.
 *
 * Memory: the adjacency, flags, maps and scratch are freed first, then the
 * finite tets are compacted in place at the front of vert[], which becomes
 * the mesh's tet array, and xyz becomes its point array: no second copy of
 * the big arrays ever exists, so the peak stays that of the build. */
#include "dt_internal.h"

#include "mesh.h"

#include <string.h>

cdt3_status dt_export(dt_tess *T, const uint8_t *kinds, int hull_faces, const int32_t *markers,
                      cdt3_mesh **out) {
  cdt3_ctx *ctx = T->ctx;
  *out = NULL;
  core_free(ctx, T->adj);
  T->adj = NULL;
  core_free(ctx, T->flags);
  T->flags = NULL;
  core_free(ctx, T->vtet);
  T->vtet = NULL;
  if (T->scr) {
    dt_scratch *s = T->scr;
    core_free(ctx, s->stack);
    core_free(ctx, s->cav);
    core_free(ctx, s->outl);
    core_free(ctx, s->bf);
    core_free(ctx, s->newt);
    core_free(ctx, s->hash);
    core_free(ctx, s);
    T->scr = NULL;
  }
  uint32_t nf = 0, ng = 0;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (dt_is_dead(T, t)) continue;
    if (dt_is_ghost(T, t))
      ng++;
    else
      nf++;
  }
  uint32_t nfaces = hull_faces ? ng : 0;
  cdt3_mesh *m = mesh_new(ctx, 0, 0, nfaces, 0, 0);
  if (!m) return CDT3_ELIMIT;
  /* faces first (they read ghost slots that compaction may overwrite) */
  uint32_t kf = 0;
  for (uint32_t t = 0; t < T->ntets && hull_faces; t++) {
    if (dt_is_dead(T, t) || !dt_is_ghost(T, t)) continue;
    memcpy(m->face + 3 * (size_t)kf, T->vert + 4 * (size_t)t, 3 * sizeof(uint32_t));
    m->face_facet[kf] = -1;
    m->face_marker[kf] = 0;
    kf++;
  }
  uint32_t k = 0;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (dt_is_dead(T, t) || dt_is_ghost(T, t)) continue;
    if (k != t) memmove(T->vert + 4 * (size_t)k, T->vert + 4 * (size_t)t, 4 * sizeof(uint32_t));
    k++;
  }
  uint32_t *tets = core_realloc(ctx, T->vert, 4 * (size_t)nf * sizeof(uint32_t) + 1);
  if (!tets) {
    cdt3_mesh_free(m);
    return CDT3_ELIMIT;
  }
  T->vert = NULL;
  T->ntets = T->cap_tets = 0;
  core_free(ctx, m->tet);
  m->tet = tets;
  m->ntets = nf;
  /* points: xyz moves over, kinds and markers are new (small) arrays */
  uint32_t np = T->npoints;
  double *xyz = core_realloc(ctx, T->xyz, 3 * (size_t)np * sizeof(double) + 1);
  uint8_t *kind = core_malloc(ctx, (size_t)np + 1);
  int32_t *mark = core_malloc(ctx, ((size_t)np + 1) * sizeof(int32_t));
  uint32_t *car = core_malloc(ctx, (2 * (size_t)np + 1) * sizeof(uint32_t));
  if (!xyz || !kind || !mark || !car) {
    core_free(ctx, kind);
    core_free(ctx, mark);
    core_free(ctx, car);
    cdt3_mesh_free(m);
    return CDT3_ELIMIT;
  }
  T->xyz = NULL;
  T->npoints = 0;
  for (uint32_t v = 0; v < np; v++) {
    kind[v] = v < T->ninput ? CDT3_POINT_INPUT
                            : (uint8_t)(kinds ? kinds[v - T->ninput] : CDT3_POINT_INTERIOR);
    mark[v] = markers && v < T->ninput ? markers[v] : 0;
    car[2 * (size_t)v] = car[2 * (size_t)v + 1] = CDT3_NONE; /* no segment or facet points */
  }
  core_free(ctx, m->xyz);
  core_free(ctx, m->kind);
  core_free(ctx, m->point_marker);
  core_free(ctx, m->carrier);
  m->carrier = car;
  m->has_carriers = !kinds;
  m->xyz = xyz;
  m->kind = kind;
  m->point_marker = mark;
  m->npoints = np;
  *out = m;
  return CDT3_OK;
}
