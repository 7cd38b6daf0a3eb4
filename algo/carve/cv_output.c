/* cv_output.c -- the output mesh from the carved tetrahedralization: input
 * points first (bit-identical, input order), then the Steiner points that a
 * kept tet uses (unused ones -- on facets outside the domain -- are dropped),
 * kept tets, subfaces, subsegments. */
#include "carve.h"
#include "mesh.h"

#include <stdint.h>
#include <string.h>

/* 1 when some tet around subsegment e (an edge of T) is kept; 0 when none
 * is or e is no edge; -1 out of memory. Look-ups only move T's walk start
 * and the hints (see cv_carve.c). */
static int edge_kept(const ct *c, const cv_result *res, ct_vec *ring, uint32_t e) {
  uint32_t n, t;
  int ia, ib;
  if (!ct_seg_edge((ct *)(uintptr_t)c, e, &t, &ia, &ib)) return 0;
  if (res->keep[t]) return 1; /* often: no ring needed */
  int g = ct_seg_ring((ct *)(uintptr_t)c, e, ring, &n);
  if (g <= 0) return g;
  for (uint32_t k = 0; k < n; k++)
    if (res->keep[ring->a[k]]) return 1;
  return 0;
}

cdt3_status cv_output(const ct *c, const cv_result *res, cdt3_mesh **out, cdt3_stats *st) {
  cdt3_ctx *ctx = c->ctx;
  dt_tess *T = (dt_tess *)(uintptr_t)&c->T;
  const plc_prep *pp = c->pp;
  const ct_surf *S = &c->surf;
  const ct_segs *G = &c->segs;
  ct_vec ring = {0};
  *out = NULL;
  /* new ids: inputs keep theirs, used Steiner points follow in order */
  uint32_t np = T->npoints, ni = T->ninput;
  uint32_t *nid = core_malloc(ctx, ((size_t)np + 1) * sizeof(uint32_t));
  if (!nid) return CDT3_ENOMEM;
  for (uint32_t v = 0; v < np; v++) nid[v] = v < ni ? v : CT_NONE;
  uint32_t ntet = 0;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (!res->keep[t]) continue;
    ntet++;
    for (int j = 0; j < 4; j++) {
      uint32_t v = T->vert[4 * (size_t)t + j];
      if (v >= ni) nid[v] = 0; /* a used Steiner point: numbered below */
    }
  }
  uint32_t nout = ni;
  for (uint32_t v = ni; v < np; v++)
    if (nid[v] != CT_NONE) nid[v] = nout++;
  /* faces */
  uint32_t nface = 0, nedge = 0;
  uint8_t *fkeep = core_calloc(ctx, (size_t)S->n + 1, 1);
  uint8_t *ekeep = core_calloc(ctx, (size_t)G->n + 1, 1);
  cdt3_status err = fkeep && ekeep ? CDT3_OK : CDT3_ENOMEM;
  for (uint32_t s = 0; !err && s < S->n; s++) {
    if (S->fl[s] & CT_S_DEAD) continue;
    const uint32_t *v = S->v + 3 * (size_t)s;
    uint32_t t;
    int i;
    if (!ct_surf_face((ct *)(uintptr_t)c, s, &t, &i)) {
      err = core_error(ctx, CDT3_EFAIL, "output: subface %u-%u-%u is not in the mesh (internal error)", v[0], v[1], v[2]);
      break;
    }
    if (res->hull || res->keep[t] || res->keep[dt_nbr(T, t, i)]) fkeep[s] = 1, nface++;
  }
  uint32_t nhull = 0;
  if (!err && res->hull)
    for (uint32_t g = 0; g < T->ntets; g++)
      if (!dt_is_dead(T, g) && dt_is_ghost(T, g) &&
          ct_surf_find(S, T->vert[4 * (size_t)g], T->vert[4 * (size_t)g + 1], T->vert[4 * (size_t)g + 2]) == CT_NONE)
        nhull++;
  for (uint32_t e = 0; !err && e < G->n; e++) {
    if (G->flags[e] & CT_SEG_DEAD) continue;
    int k = res->hull ? 1 : edge_kept(c, res, &ring, e);
    if (k < 0) err = CDT3_ENOMEM;
    if (k > 0) ekeep[e] = 1, nedge++;
  }
  cdt3_mesh *m = err ? NULL : mesh_new(ctx, nout, ntet, nface + nhull, nedge, res->attr != NULL);
  if (!err && !m) err = CDT3_ENOMEM;
  ct_vec_free(ctx, &ring);
  if (err) {
    core_free(ctx, nid);
    core_free(ctx, fkeep);
    core_free(ctx, ekeep);
    return err;
  }
  /* carriers (the claims), from each Steiner point's provenance: a segment
   * point's prepared segment (its two input endpoints), a facet point's
   * merged facet (its lowest input facet) */
  for (uint32_t v = ni; v < np; v++) {
    uint32_t w = nid[v], car = ct_carrier(c, v);
    if (w == CT_NONE || car == CT_NONE) continue;
    uint8_t kd = ct_kind(c, v);
    if (kd == CDT3_POINT_SEGMENT) {
      m->carrier[2 * (size_t)w] = pp->seg[2 * (size_t)car];
      m->carrier[2 * (size_t)w + 1] = pp->seg[2 * (size_t)car + 1];
    } else if (kd == CDT3_POINT_FACET) {
      m->carrier[2 * (size_t)w] = pp->fct_in[pp->fct_in_start[car]];
    }
  }
  m->facet_rep = core_malloc(ctx, ((size_t)pp->nfacets_in + 1) * sizeof(uint32_t));
  if (!m->facet_rep) {
    core_free(ctx, nid);
    core_free(ctx, fkeep);
    core_free(ctx, ekeep);
    cdt3_mesh_free(m);
    return CDT3_ELIMIT;
  }
  m->nfacets_in = pp->nfacets_in;
  for (uint32_t f = 0; f < pp->nfacets_in; f++) {
    uint32_t g = pp->in_fct[f];
    m->facet_rep[f] = g == PLC_NONE ? CDT3_NONE : pp->fct_in[pp->fct_in_start[g]];
  }
  m->has_carriers = 1;
  uint64_t kinds[4] = {0, 0, 0, 0};
  for (uint32_t v = 0; v < np; v++) {
    uint32_t w = nid[v];
    if (w == CT_NONE) continue;
    memcpy(m->xyz + 3 * (size_t)w, dt_point(T, v), 3 * sizeof(double));
    uint8_t kd = ct_kind(c, v);
    m->kind[w] = kd;
    m->point_marker[w] = v < ni ? plc_point_marker(pp->plc, v) : 0;
    if (v >= ni) kinds[kd & 3]++;
  }
  uint32_t k = 0;
  for (uint32_t t = 0; t < T->ntets; t++) {
    if (!res->keep[t]) continue;
    for (int j = 0; j < 4; j++) m->tet[4 * (size_t)k + j] = nid[T->vert[4 * (size_t)t + j]];
    if (m->tet_region) m->tet_region[k] = res->attr[t];
    k++;
  }
  k = 0;
  for (uint32_t s = 0; s < S->n; s++) {
    if (!fkeep[s]) continue;
    uint32_t f = S->fct[s];
    for (int j = 0; j < 3; j++) m->face[3 * (size_t)k + j] = nid[S->v[3 * (size_t)s + j]];
    m->face_facet[k] = (int32_t)pp->fct_in[pp->fct_in_start[f]];
    m->face_marker[k] = pp->fct_marker[f];
    k++;
  }
  if (res->hull)
    for (uint32_t g = 0; g < T->ntets; g++) {
      if (dt_is_dead(T, g) || !dt_is_ghost(T, g)) continue;
      const uint32_t *v = T->vert + 4 * (size_t)g;
      if (ct_surf_find(S, v[0], v[1], v[2]) != CT_NONE) continue;
      for (int j = 0; j < 3; j++) m->face[3 * (size_t)k + j] = nid[v[j]];
      m->face_facet[k] = -1;
      m->face_marker[k] = 0;
      k++;
    }
  k = 0;
  for (uint32_t e = 0; e < G->n; e++) {
    if (!ekeep[e]) continue;
    m->edge[2 * (size_t)k] = nid[G->ab[2 * (size_t)e]];
    m->edge[2 * (size_t)k + 1] = nid[G->ab[2 * (size_t)e + 1]];
    m->edge_marker[k] = pp->seg_marker[G->seg[e]];
    k++;
  }
  core_free(ctx, nid);
  core_free(ctx, fkeep);
  core_free(ctx, ekeep);
  if (st) {
    st->tets = m->ntets;
    st->points_out = m->npoints;
    st->steiner_segment = kinds[CDT3_POINT_SEGMENT];
    st->steiner_facet = kinds[CDT3_POINT_FACET];
    st->steiner_interior = kinds[CDT3_POINT_INTERIOR];
    st->steiner_total = st->steiner_segment + st->steiner_facet + st->steiner_interior;
  }
  *out = m;
  return CDT3_OK;
}
