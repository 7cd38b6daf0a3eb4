/* segout.c -- the phase-2 result as a mesh (for checks and debugging): the
 * whole tetrahedralization of the convex hull, its hull triangles as faces
 * (facet -1), the subsegments as edges. */
#include "segrec.h"
#include "mesh.h"

cdt3_status seg_hull_mesh(const ct *c, cdt3_mesh **out) {
  const segdt *d = &c->T;
  cdt3_ctx *ctx = c->ctx;
  const ct_segs *G = &c->segs;
  uint32_t inf = segdt_inf(d), nv = segdt_nverts(d), nslots = segdt_ntet_slots(d);
  uint32_t ntet = 0, nhull = 0, nedge = 0;
  *out = NULL;
  for (uint32_t t = 0; t < nslots; t++) {
    if (!segdt_tet_live(d, t)) continue;
    const uint32_t *v = segdt_tet(d, t);
    if (v[0] == inf || v[1] == inf || v[2] == inf || v[3] == inf)
      nhull++;
    else
      ntet++;
  }
  for (uint32_t i = 0; i < G->n; i++) nedge += !(G->flags[i] & CT_SEG_DEAD);
  cdt3_mesh *m = mesh_new(ctx, nv, ntet, nhull, nedge, 0);
  if (!m) return CDT3_ELIMIT;
  const plc_prep *pp = c->pp;
  for (uint32_t v = 0; v < nv; v++) {
    const double *x = segdt_xyz(d, v);
    for (int k = 0; k < 3; k++) m->xyz[3 * (size_t)v + k] = x[k];
    m->kind[v] = ct_kind(c, v);
    m->point_marker[v] = v < pp->npoints ? plc_point_marker(pp->plc, v) : 0;
  }
  uint32_t a = 0, b = 0;
  for (uint32_t t = 0; t < nslots; t++) {
    if (!segdt_tet_live(d, t)) continue;
    const uint32_t *v = segdt_tet(d, t);
    int g = v[0] == inf ? 0 : v[1] == inf ? 1 : v[2] == inf ? 2 : v[3] == inf ? 3 : -1;
    if (g < 0) {
      for (int k = 0; k < 4; k++) m->tet[4 * (size_t)a + k] = v[k];
      a++;
    } else {
      /* The hull triangle, listed as the real tet behind it sees it from
       * outside: the ghost's own order. */
      int k2 = 0;
      for (int k = 0; k < 4; k++)
        if (k != g) m->face[3 * (size_t)b + k2++] = v[k];
      m->face_facet[b] = -1;
      m->face_marker[b] = 0;
      b++;
    }
  }
  uint32_t e = 0;
  for (uint32_t i = 0; i < G->n; i++) {
    if (G->flags[i] & CT_SEG_DEAD) continue;
    m->edge[2 * (size_t)e] = G->ab[2 * (size_t)i];
    m->edge[2 * (size_t)e + 1] = G->ab[2 * (size_t)i + 1];
    m->edge_marker[e] = pp->seg_marker[G->seg[i]];
    e++;
  }
  *out = m;
  return CDT3_OK;
}
