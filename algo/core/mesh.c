/* mesh.c -- the output mesh container and its accessors. */
#include "mesh.h"

#include <string.h>

cdt3_mesh *mesh_new(cdt3_ctx *ctx, uint32_t npoints, uint32_t ntets, uint32_t nfaces,
                    uint32_t nedges, int with_regions) {
  cdt3_mesh *m = core_calloc(ctx, 1, sizeof *m);
  if (!m) return NULL;
  m->ctx = ctx;
  m->npoints = npoints;
  m->ntets = ntets;
  m->nfaces = nfaces;
  m->nedges = nedges;
  /* +1 keeps every allocation non-empty, so NULL always means failure. */
  m->xyz = core_calloc(ctx, 3 * (size_t)npoints + 1, sizeof(double));
  m->kind = core_calloc(ctx, (size_t)npoints + 1, 1);
  m->carrier = core_malloc(ctx, (2 * (size_t)npoints + 1) * sizeof(uint32_t));
  m->point_marker = core_calloc(ctx, (size_t)npoints + 1, sizeof(int32_t));
  m->tet = core_calloc(ctx, 4 * (size_t)ntets + 1, sizeof(uint32_t));
  m->tet_region = with_regions ? core_calloc(ctx, (size_t)ntets + 1, sizeof(double)) : NULL;
  m->face = core_calloc(ctx, 3 * (size_t)nfaces + 1, sizeof(uint32_t));
  m->face_facet = core_calloc(ctx, (size_t)nfaces + 1, sizeof(int32_t));
  m->face_marker = core_calloc(ctx, (size_t)nfaces + 1, sizeof(int32_t));
  m->edge = core_calloc(ctx, 2 * (size_t)nedges + 1, sizeof(uint32_t));
  m->edge_marker = core_calloc(ctx, (size_t)nedges + 1, sizeof(int32_t));
  if (!m->xyz || !m->kind || !m->carrier || !m->point_marker || !m->tet || (with_regions && !m->tet_region) ||
      !m->face || !m->face_facet || !m->face_marker || !m->edge || !m->edge_marker) {
    cdt3_mesh_free(m);
    return NULL;
  }
  for (size_t i = 0; i < 2 * (size_t)npoints; i++) m->carrier[i] = CDT3_NONE;
  return m;
}

void cdt3_mesh_free(cdt3_mesh *m) {
  if (!m) return;
  cdt3_ctx *ctx = m->ctx;
  core_free(ctx, m->facet_rep);
  void *arrays[] = {m->xyz,  m->kind,       m->carrier,       m->point_marker, m->tet,  m->tet_region,
                    m->face, m->face_facet, m->face_marker,  m->edge, m->edge_marker};
  for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) core_free(ctx, arrays[i]);
  core_free(ctx, m);
}

uint32_t cdt3_mesh_npoints(const cdt3_mesh *m) { return m->npoints; }
const double *cdt3_mesh_points(const cdt3_mesh *m) { return m->xyz; }
const uint8_t *cdt3_mesh_point_kinds(const cdt3_mesh *m) { return m->kind; }
const uint32_t *cdt3_mesh_point_carriers(const cdt3_mesh *m) {
  return m->has_carriers ? m->carrier : NULL;
}
const uint32_t *cdt3_mesh_facet_groups(const cdt3_mesh *m, uint32_t *nfacets) {
  *nfacets = m->facet_rep ? m->nfacets_in : 0;
  return m->facet_rep;
}
uint32_t cdt3_mesh_ntets(const cdt3_mesh *m) { return m->ntets; }
const uint32_t *cdt3_mesh_tets(const cdt3_mesh *m) { return m->tet; }
const double *cdt3_mesh_tet_regions(const cdt3_mesh *m) { return m->tet_region; }
uint32_t cdt3_mesh_nfaces(const cdt3_mesh *m) { return m->nfaces; }
const uint32_t *cdt3_mesh_faces(const cdt3_mesh *m) { return m->face; }
const int32_t *cdt3_mesh_face_facets(const cdt3_mesh *m) { return m->face_facet; }
const int32_t *cdt3_mesh_face_markers(const cdt3_mesh *m) { return m->face_marker; }
uint32_t cdt3_mesh_nedges(const cdt3_mesh *m) { return m->nedges; }
const uint32_t *cdt3_mesh_edges(const cdt3_mesh *m) { return m->edge; }
const int32_t *cdt3_mesh_edge_markers(const cdt3_mesh *m) { return m->edge_marker; }
