/* dt_export.c -- hands the tetrahedralization over to an output mesh.
 *
 * The tets and hull faces go out in canonical order (dt_canon.c; faces: each
 * rotated to start with its smallest id, then sorted), so the mesh does not
 * depend on T's slots: a T built with any number of threads exports the same
 * arrays. Memory: flags, maps and scratch are freed first, the finite tets
 * are compacted in place at the front of vert[] and sorted into adj's memory
 * (already touched: no fresh pages to fault in), which is then shrunk to
 * their size; vert's memory then takes the points back in input order, and
 * xyz becomes the mesh's point array: the peak stays that of the build (vert
 * and adj). After a DT_LAYOUT_ANY build the tets are sorted by insertion
 * slots (the order they were made in, so the sort moves memory nearly in
 * order) and renamed to point ids on the way. */
#include "dt_internal.h"

#include "mesh.h"

#include <stdlib.h>
#include <string.h>

static int cmp_face(const void *pa, const void *pb) {
  const uint32_t *a = pa, *b = pb;
  for (int k = 0; k < 3; k++)
    if (a[k] != b[k]) return a[k] < b[k] ? -1 : 1;
  return 0;
}

cdt3_status dt_export(dt_tess *T, const uint8_t *kinds, int hull_faces, const int32_t *markers,
                      cdt3_mesh **out) {
  cdt3_ctx *ctx = T->ctx;
  *out = NULL;
  core_free(ctx, T->flags);
  T->flags = NULL;
  core_free(ctx, T->vtet);
  T->vtet = NULL;
  if (T->w) dt_worker_free(ctx, T->w);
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
    const uint32_t *tv = T->vert + 4 * (size_t)t;
    uint32_t q[3] = {tv[0], tv[1], tv[2]};
    if (T->relabel)
      for (int j = 0; j < 3; j++) q[j] = T->relabel[q[j]];
    int r = q[1] < q[0] ? (q[2] < q[1] ? 2 : 1) : (q[2] < q[0] ? 2 : 0); /* smallest first */
    for (int k = 0; k < 3; k++) m->face[3 * (size_t)kf + (size_t)k] = q[(r + k) % 3];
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
  if (kf > 1) qsort(m->face, kf, 3 * sizeof(uint32_t), cmp_face);
  uint32_t *comp = core_realloc(ctx, T->vert, 4 * (size_t)nf * sizeof(uint32_t) + 1);
  if (!comp) {
    cdt3_mesh_free(m);
    return CDT3_ELIMIT;
  }
  T->vert = comp;
  T->cap_tets = nf;
  /* the sorted tets go to adj's memory (touched already, at least as large),
   * then shrunk to size */
  uint32_t *tets;
  if (dt_canonical_tets(ctx, comp, nf, T->npoints, T->relabel, T->adj, T->threads, &tets)) {
    cdt3_mesh_free(m);
    return CDT3_ELIMIT;
  }
  T->adj = NULL;
  uint32_t *shrunk = core_realloc(ctx, tets, 4 * (size_t)nf * sizeof(uint32_t) + 1);
  if (shrunk) tets = shrunk;
  T->vert = NULL;
  if (T->relabel) { /* points from build slots back to input order */
    /* the tets are sorted: comp is free, and holds the points when there
     * are at least 1.5 tets per point (16 bytes each against 24) */
    int fits = 4 * (size_t)nf * sizeof(uint32_t) >= 3 * (size_t)T->npoints * sizeof(double);
    double *buf = fits ? (double *)(void *)comp : NULL;
    if (!fits) core_free(ctx, comp);
    cdt3_status st = dt_unpermute(T, T->relabel, 1, buf);
    if (st && fits) core_free(ctx, comp);
    core_free(ctx, T->relabel);
    T->relabel = NULL;
    if (st) {
      core_free(ctx, tets);
      cdt3_mesh_free(m);
      return st;
    }
  } else {
    core_free(ctx, comp);
  }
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
