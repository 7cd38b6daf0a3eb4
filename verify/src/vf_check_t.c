/* vf_check_t.c -- check T: the tets form a tetrahedralization of a domain.
 *
 * What is checked, and why it is enough (with V, and with F for the boundary):
 *  1. every tet has orient3d > 0;
 *  2. every triangle is in at most two tets, with opposite induced orientations
 *     (so the tets glue into a pseudo-manifold, locally on both sides of faces);
 *  3. around every edge, the tets form one ring (interior edge) or fans between
 *     boundary faces; a ring winds exactly once around the edge, every fan turns
 *     by less than a full turn and fans around one edge do not overlap (exact
 *     orientation signs, vf_tedge.c): the map is locally injective across edges;
 *  4. around every interior vertex the star is connected: with 3, its link is a
 *     connected surface covering the sphere of directions once, i.e. locally
 *     injective at vertices;
 *  5. the boundary triangles form a closed surface (every directed boundary
 *     edge is matched by its reverse); carved mode: every boundary triangle is
 *     a subface listed in .face (F then shows these tile the facets, so the
 *     boundary is embedded); hull mode: the boundary is a connected 2-manifold,
 *     locally convex, and the mesh is connected;
 *  6. global overlap is excluded by locating, for one boundary triangle of
 *     each boundary patch (faces glued outer side to outer side across the
 *     boundary's edges, vf_domain.h), the point just outside its centroid
 *     (symbolic perturbation off the face: along its outward normal N, then
 *     along an edge e of it, then along N x e -- three orthogonal directions,
 *     so every side test is decided): it must be in no tet. The covering
 *     number is the boundary's winding number, constant outside every face
 *     of a patch: 0 outside every boundary face and 1 inside, so nothing is
 *     covered twice, whatever the order of the rows;
 *  7. carved mode: no volume hole point and no unused input point lies in a tet;
 *  8. carved mode: every region of space outside the mesh is the unbounded
 *     one or holds a hole point (vf_domain.h): a region the PLC encloses
 *     without a hole point is never left out.
 * Every subface row must also be a triangle of some tet. Point location is one
 * pass over the tets with a grid of the query points (vf_locate.h): no cap. */
#include "vf_verify.h"

#include "vf_domain.h"
#include "vf_locate.h"
#include "vf_par.h"
#include "vf_tedge.h"
#include "vf_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define P(v) (m->xyz + 3 * (size_t)(v))

typedef struct bedge {
  uint64_t key;  /* min << 32 | max */
  uint32_t apex; /* third vertex of the boundary face */
  uint32_t face; /* index into tp->bnd */
  uint32_t fwd;  /* 1 when the face runs min -> max */
} bedge;

/* Outward face triple of tf. */
static void out_face(const vf_mesh *m, uint32_t tf, uint32_t f[3]) {
  const uint32_t *t = m->tet + 4 * (size_t)(tf / 4);
  for (int k = 0; k < 3; k++) f[k] = t[VF_FACE_OUT[tf % 4][k]];
}

/* Is the point just outside the centroid of outward face f = (a, b, c) inside
 * tet t? The point is q + e N + e^2 (b - a) + e^3 (N x (b - a)), q the
 * centroid, N = (b-a) x (c-a), e > 0 infinitesimal: the same point for every
 * tet, and never on a face plane of a (nondegenerate) tet. */
static int covers_outside(vf_state *st, uint32_t t, const uint32_t f[3]) {
  const vf_mesh *m = st->mesh;
  const uint32_t *tv = m->tet + 4 * (size_t)t;
  for (int i = 0; i < 4; i++) {
    uint32_t g[3];
    for (int k = 0; k < 3; k++) g[k] = tv[VF_FACE_OUT[i][k]];
    const double *g0 = P(g[0]), *g1 = P(g[1]), *g2 = P(g[2]);
    int s = vf_orient3d_centroid(&st->num, g0, g1, g2, P(f[0]), P(f[1]), P(f[2]));
    if (s == 0) s = vf_normals_dot(&st->num, g0, g1, g2, P(f[0]), P(f[1]), P(f[2]));
    if (s == 0) s = vf_normal_dot_vec(&st->num, g0, g1, g2, P(f[0]), P(f[1]));
    if (s == 0) s = vf_normal_dot_cross(&st->num, g0, g1, g2, P(f[0]), P(f[1]), P(f[2]));
    if (s >= 0) return 0; /* outside this face's half-space (s == 0 only for a flat tet) */
  }
  return 1;
}

/* ------------------------------------------------------------ 1. orientation */

typedef struct ochunk {
  vf_result r;
  vf_num num;
  uint64_t nneg;
} ochunk;

typedef struct octx {
  vf_state *st;
  ochunk ch[VF_MAXTHREADS];
} octx;

static void orient_range(void *arg, size_t lo, size_t hi, int k) {
  octx *ox = arg;
  vf_state *st = ox->st;
  const vf_mesh *m = st->mesh;
  ochunk *c = &ox->ch[k];
  char b1[128], b2[128], b3[128], b4[128];
  for (size_t t = lo; t < hi; t++) {
    const uint32_t *v = m->tet + 4 * t;
    int s = vf_orient3d(&c->num, P(v[0]), P(v[1]), P(v[2]), P(v[3]));
    if (s <= 0) {
      c->nneg++;
      vf_fail(&c->r, "tet %llu: orient3d %s 0: %s %s %s %s", (unsigned long long)t + (unsigned)m->base,
              s < 0 ? "<" : "=", vf_pt(st, v[0], b1, sizeof b1), vf_pt(st, v[1], b2, sizeof b2),
              vf_pt(st, v[2], b3, sizeof b3), vf_pt(st, v[3], b4, sizeof b4));
    }
  }
}

static uint64_t check_orientation(vf_state *st, vf_result *r) {
  octx ox;
  memset(&ox, 0, sizeof ox);
  ox.st = st;
  int nch = vf_par_chunks(st->opt->threads, st->mesh->ntets, 16384);
  for (int k = 0; k < nch; k++) vf_num_fork(&ox.ch[k].num, &st->num);
  vf_par_for(nch, st->mesh->ntets, orient_range, &ox);
  uint64_t nneg = 0;
  for (int k = 0; k < nch; k++) {
    vf_result_merge(r, &ox.ch[k].r);
    vf_num_merge(&st->num, &ox.ch[k].num);
    vf_num_clear(&ox.ch[k].num);
    nneg += ox.ch[k].nneg;
  }
  return nneg;
}

/* ------------------------------------------------------------ 6, 7. location */

typedef struct locres {
  uint64_t overlaps, in_hole, in_unused;
} locres;

static double fabs_(double x) { return x < 0 ? -x : x; }

/* Queries: the point just outside one boundary face per boundary patch
 * (patch[i] the patch of boundary face i, vf_domain.h), then volume holes,
 * then unused input points (carved). */
static int locate(vf_state *st, vf_uf *patch, vf_result *r, locres *lr) {
  const vf_mesh *m = st->mesh;
  const vf_plc *pl = st->plc;
  const vf_topo *tp = &st->topo;
  const int hull = st->opt->hull;
  char b1[128], b2[128], b3[128];
  int rc = -1;
  uint8_t *seen = NULL; /* per patch root: its first boundary face is queried */
  vf_u32v qf = {0}, qp = {0}; /* face queries (tf), point queries (PLC ids / holes) */
  double *qbox = NULL;
  vf_cand cd = {0};
  seen = vf_zalloc(tp->nbnd ? tp->nbnd : 1, 1);
  if (!seen) goto out;
  for (uint32_t i = 0; i < tp->nbnd; i++) {
    uint32_t rt = vf_uf_find(patch, i);
    if (!seen[rt] && vf_u32v_push(&qf, tp->bnd[i])) goto out;
    seen[rt] = 1;
  }
  uint32_t nholes = hull ? 0 : pl->nvholes;
  if (!hull)
    for (uint32_t i = 0; i < pl->npoints; i++)
      if (pl->canon[i] == i && st->plc2mesh[i] != VF_NONE && !st->used[st->plc2mesh[i]] &&
          vf_u32v_push(&qp, i))
        goto out;
  size_t nq = qf.n + nholes + qp.n;
  qbox = vf_alloc(6 * nq + 1, sizeof(double));
  if (!qbox) goto out;
  for (size_t i = 0; i < qf.n; i++) {
    uint32_t f[3];
    out_face(m, qf.v[i], f);
    double *b = qbox + 6 * i, mg = 1e-300;
    for (int k = 0; k < 3; k++) {
      double q = (P(f[0])[k] + P(f[1])[k] + P(f[2])[k]) / 3;
      mg += 1e-12 * (fabs_(P(f[0])[k]) + fabs_(P(f[1])[k]) + fabs_(P(f[2])[k]));
      b[k] = q;
      b[3 + k] = q;
    }
    /* the margin is far above the rounding of q: every tet holding the exact
     * centroid has it inside its box widened by mg */
    for (int k = 0; k < 3; k++) {
      b[k] -= mg;
      b[3 + k] += mg;
    }
  }
  for (uint32_t h = 0; h < nholes; h++)
    for (int k = 0; k < 3; k++)
      qbox[6 * (qf.n + h) + (size_t)k] = qbox[6 * (qf.n + h) + 3 + (size_t)k] =
          pl->vhole_xyz[3 * (size_t)h + (size_t)k];
  for (size_t i = 0; i < qp.n; i++)
    for (int k = 0; k < 3; k++)
      qbox[6 * (qf.n + nholes + i) + (size_t)k] = qbox[6 * (qf.n + nholes + i) + 3 + (size_t)k] =
          pl->xyz[3 * (size_t)qp.v[i] + (size_t)k];
  if (vf_locate_candidates(m, (uint32_t)nq, qbox, st->opt->threads, &cd)) goto out;
  for (size_t q = 0; q < nq; q++) {
    for (uint32_t j = cd.off[q]; j < cd.off[q + 1]; j++) {
      uint32_t s = cd.tet[j];
      if (q < qf.n) {
        uint32_t f[3];
        out_face(m, qf.v[q], f);
        if (!covers_outside(st, s, f)) continue;
        lr->overlaps++;
        vf_fail(r, "tet %u covers the outside of boundary face %s %s %s (overlapping parts)",
                s + m->base, vf_pt(st, f[0], b1, sizeof b1), vf_pt(st, f[1], b2, sizeof b2),
                vf_pt(st, f[2], b3, sizeof b3));
        break;
      }
      if (q < qf.n + nholes) {
        uint32_t h = (uint32_t)(q - qf.n);
        const double *x = pl->vhole_xyz + 3 * (size_t)h;
        if (!vf_tet_contains(&st->num, m, s, x)) continue;
        lr->in_hole++;
        vf_fail(r, "volume hole point %u (%.17g, %.17g, %.17g) lies in tet %u", h, x[0], x[1], x[2],
                s + m->base);
        break;
      }
      uint32_t i = qp.v[q - qf.n - nholes];
      const double *x = pl->xyz + 3 * (size_t)i;
      if (!vf_tet_contains(&st->num, m, s, x)) continue;
      lr->in_unused++;
      vf_fail(r, "input point %u (%.17g, %.17g, %.17g) lies in tet %u but is not a vertex of any tet",
              i, x[0], x[1], x[2], s + m->base);
      break;
    }
  }
  rc = 0;
out:
  free(seen);
  free(qbox);
  vf_u32v_free(&qf);
  vf_u32v_free(&qp);
  vf_cand_free(&cd);
  return rc;
}

/* ------------------------------------------------------------ the check */

int vf_check_t(vf_state *st) {
  const vf_mesh *m = st->mesh;
  vf_result *r = &st->res[VF_CT];
  vf_topo *tp = &st->topo;
  const int hull = st->opt->hull;
  char b1[128], b2[128], b3[128], b4[128];
  int rc = -1;
  bedge *be = NULL;
  uint32_t *bt = NULL, *bpos = NULL, *bneg = NULL; /* the boundary faces (vf_surf) */
  vf_uf uf = {0};
  uint8_t *vb = NULL;
  uint32_t *comp = NULL;

  /* 1. orientation */
  uint64_t nneg = check_orientation(st, r);

  /* 2. faces */
  vf_tedge te;
  vf_tedge_init(&te, st);
  int brc = vf_topo_build(tp, m, st->opt->threads, vf_tedge_visit, &te);
  vf_tedge_counts ec;
  vf_result er;
  memset(&er, 0, sizeof er);
  if (vf_tedge_finish(&te, &er, &ec) || brc) goto out;
  if (tp->n_multi)
    vf_fail(r, "triangle %s %s %s is in 3 or more tets (%llu such triangles)",
            vf_pt(st, tp->ex_multi[0], b1, sizeof b1), vf_pt(st, tp->ex_multi[1], b2, sizeof b2),
            vf_pt(st, tp->ex_multi[2], b3, sizeof b3), (unsigned long long)tp->n_multi);
  if (tp->n_sameorient)
    vf_fail(r, "tets %u and %u share a face with the same orientation (%llu such faces)",
            tp->ex_same[0] / 4 + m->base, tp->ex_same[1] / 4 + m->base,
            (unsigned long long)tp->n_sameorient);
  if (tp->n_dupsub)
    vf_fail(r, ".face row %u repeats a listed triangle (%llu repeats)", tp->ex_dupsub + m->base,
            (unsigned long long)tp->n_dupsub);
  uint64_t orphan = 0;
  for (uint32_t f = 0; f < m->nfaces; f++)
    if (tp->face_tf[f] == VF_NONE) {
      orphan++;
      vf_fail(r, ".face row %u (%s, %s, %s) is not a triangle of any tet", f + m->base,
              vf_pt(st, m->face[3 * f], b1, sizeof b1), vf_pt(st, m->face[3 * f + 1], b2, sizeof b2),
              vf_pt(st, m->face[3 * f + 2], b3, sizeof b3));
    }

  /* 5. boundary: subfaces, closedness, manifoldness, convexity (hull) */
  uint64_t bnd_unlisted = 0, open_edges = 0, nm_edges = 0, concave = 0, folds = 0;
  for (uint32_t i = 0; i < tp->nbnd; i++) {
    uint32_t tf = tp->bnd[i];
    if (!hull && !tp->sub[tf]) {
      uint32_t f[3];
      out_face(m, tf, f);
      bnd_unlisted++;
      vf_fail(r, "boundary triangle %s %s %s of tet %u is not a subface in .face",
              vf_pt(st, f[0], b1, sizeof b1), vf_pt(st, f[1], b2, sizeof b2),
              vf_pt(st, f[2], b3, sizeof b3), tf / 4 + m->base);
    }
  }
  be = vf_alloc((size_t)tp->nbnd * 3 + 1, sizeof *be);
  if (!be) goto out;
  for (uint32_t i = 0; i < tp->nbnd; i++) {
    uint32_t f[3];
    out_face(m, tp->bnd[i], f);
    for (int k = 0; k < 3; k++) {
      uint32_t a = f[k], b = f[(k + 1) % 3];
      bedge *x = &be[3 * (size_t)i + k];
      x->key = a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
      x->fwd = a < b;
      x->apex = f[(k + 2) % 3];
      x->face = i;
    }
  }
  size_t nbe = (size_t)tp->nbnd * 3;
  if (nbe) { /* by (key, fwd, face): the rows are made in order of face, so
               * stably by fwd, then stably by key */
    uint64_t *k = vf_alloc(nbe + 1, sizeof(uint64_t)), kmax = 0;
    uint32_t *p1 = vf_alloc(nbe + 1, sizeof(uint32_t)), *p2 = vf_alloc(nbe + 1, sizeof(uint32_t));
    bedge *so = vf_alloc(nbe + 1, sizeof *so);
    int bad = !k || !p1 || !p2 || !so;
    for (size_t i = 0; i < nbe && !bad; i++) k[i] = be[i].fwd;
    if (!bad) bad = vf_sort_order(k, nbe, 1, p1) != 0;
    for (size_t i = 0; i < nbe && !bad; i++) {
      k[i] = be[p1[i]].key;
      if (k[i] > kmax) kmax = k[i];
    }
    if (!bad) bad = vf_sort_order(k, nbe, kmax, p2) != 0;
    for (size_t i = 0; i < nbe && !bad; i++) so[i] = be[p1[p2[i]]];
    free(k);
    free(p1);
    free(p2);
    if (bad) {
      free(so);
      goto out;
    }
    free(be);
    be = so;
  }
  if (vf_uf_init(&uf, tp->nbnd ? tp->nbnd : 1)) goto out;
  bt = vf_alloc(3 * (size_t)tp->nbnd + 1, sizeof(uint32_t));
  if (!bt) goto out;
  for (uint32_t i = 0; i < tp->nbnd; i++) out_face(m, tp->bnd[i], bt + 3 * (size_t)i);
  for (size_t i = 0; i < nbe;) {
    size_t j = i, nf = 0, nb = 0;
    while (j < nbe && be[j].key == be[i].key) {
      if (be[j].fwd)
        nf++;
      else
        nb++;
      j++;
    }
    uint32_t a = (uint32_t)(be[i].key >> 32), b = (uint32_t)be[i].key;
    if (nf != nb) {
      open_edges++;
      vf_fail(r, "boundary not closed at edge %s %s (%zu faces one way, %zu the other)",
              vf_pt(st, a, b1, sizeof b1), vf_pt(st, b, b2, sizeof b2), nf, nb);
    } else if (nf + nb > 2) {
      nm_edges++;
      if (hull)
        vf_fail(r, "hull mode: boundary edge %s %s is in %zu boundary faces",
                vf_pt(st, a, b1, sizeof b1), vf_pt(st, b, b2, sizeof b2), nf + nb);
    }
    if (hull && nf == 1 && nb == 1) {
      /* faces (b, a, apex0) [fwd=0] and (a, b, apex1) [fwd=1]: apex1 must not be
       * outside the plane of the other face */
      const bedge *e0 = &be[i], *e1 = &be[i + 1];
      if (vf_orient3d(&st->num, P(b), P(a), P(e0->apex), P(e1->apex)) > 0) {
        concave++;
        vf_fail(r, "hull mode: boundary not convex at edge %s %s (apexes %s, %s)",
                vf_pt(st, a, b1, sizeof b1), vf_pt(st, b, b2, sizeof b2),
                vf_pt(st, e0->apex, b3, sizeof b3), vf_pt(st, e1->apex, b4, sizeof b4));
      }
    }
    i = j;
  }
  /* patches: outer sides glued across the boundary's edges (vf_domain.h) */
  bpos = vf_alloc((size_t)tp->nbnd + 1, sizeof(uint32_t));
  bneg = vf_alloc((size_t)tp->nbnd + 1, sizeof(uint32_t));
  if (!bpos || !bneg) goto out;
  for (uint32_t i = 0; i < tp->nbnd; i++) {
    bpos[i] = i;
    bneg[i] = VF_NONE;
  }
  vf_surf bs = {tp->nbnd, tp->nbnd, tp->nbnd, bt, bpos, bneg};
  if (!open_edges && vf_surf_glue(st, &bs, &uf, &folds, r)) goto out;
  uint64_t bcomp = 0;
  for (uint32_t i = 0; i < tp->nbnd; i++)
    if (vf_uf_find(&uf, i) == i) bcomp++;
  if (hull && bcomp != 1)
    vf_fail(r, "hull mode: the boundary has %llu connected components, expected 1",
            (unsigned long long)bcomp);

  /* 3. edge rings and fans (found during the build, reported here) */
  vf_result_merge(r, &er);

  /* 4. vertex stars. With 2 and 3, the link of an interior vertex is a closed
   * surface mapped locally homeomorphically onto the sphere of directions, so
   * each of its components is a sphere covering it once; the link is connected
   * exactly when its Euler characteristic (edges - triangles + tets at the
   * vertex) is 2. At a boundary vertex a disk link has characteristic 1. */
  vb = vf_zalloc(m->npoints ? m->npoints : 1, 1);
  if (!vb) goto out;
  for (uint32_t i = 0; i < tp->nbnd; i++) {
    uint32_t f[3];
    out_face(m, tp->bnd[i], f);
    for (int k = 0; k < 3; k++) vb[f[k]] = 1;
  }
  uint64_t vsplit = 0, nm_verts = 0;
  for (uint32_t v = 0; v < m->npoints; v++) {
    uint32_t ntv = tp->vtoff[v + 1] - tp->vtoff[v];
    if (!ntv) continue;
    long long chi = (long long)tp->deg[v] - tp->vnf[v] + ntv;
    if (!vb[v] && chi != 2) {
      vsplit++;
      vf_fail(r, "interior vertex %s: its link has Euler characteristic %lld, not 2 (its tets "
                 "form more than one star)",
              vf_pt(st, v, b1, sizeof b1), chi);
    } else if (vb[v] && chi != 1) {
      nm_verts++;
      if (hull)
        vf_fail(r, "hull mode: boundary vertex %s: its link has Euler characteristic %lld, not 1",
                vf_pt(st, v, b1, sizeof b1), chi);
    }
  }

  /* mesh components (tets joined across faces): comp[t] = a representative.
   * In hull mode with one boundary component whose edges all have two faces
   * there is one component (every component has boundary faces, closed
   * surfaces of distinct components could only meet at edges with four or
   * more faces), so the labelling is skipped. */
  uint64_t ncomp = 0;
  if (hull && bcomp == 1 && nm_edges == 0 && open_edges == 0 && m->ntets) {
    ncomp = 1; /* comp stays NULL: all in component 0 */
  } else {
    comp = vf_alloc((size_t)m->ntets + 1, sizeof(uint32_t));
    if (!comp) goto out;
    vf_uf cuf = {0};
    if (vf_uf_init(&cuf, m->ntets ? m->ntets : 1)) goto out;
    for (size_t tf = 0; tf < 4 * (size_t)m->ntets; tf++) {
      uint32_t o = tp->adj[tf];
      if (o != VF_NONE && o != VF_MULTI && o > tf) vf_uf_union(&cuf, (uint32_t)(tf / 4), o / 4);
    }
    for (uint32_t t = 0; t < m->ntets; t++) {
      comp[t] = vf_uf_find(&cuf, t);
      if (comp[t] == t) ncomp++;
    }
    vf_uf_free(&cuf);
  }
  if (hull && ncomp != 1)
    vf_fail(r, "hull mode: the mesh has %llu components, expected 1", (unsigned long long)ncomp);
  if (m->ntets == 0) vf_fail(r, "the mesh has no tetrahedra");
  /* 6, 7. point location */
  locres lr = {0, 0, 0};
  if (locate(st, &uf, r, &lr)) goto out;
  /* 8. carved mode: the regions outside the mesh */
  vf_domain_counts dc;
  memset(&dc, 0, sizeof dc);
  if (!hull && r->status == VF_PASS && vf_domain_check(st, &bs, &uf, r, &dc)) goto out;

  vf_info(r, "tets=%u negative=%llu boundary_faces=%u unlisted_boundary=%llu subfaces_not_in_mesh=%llu",
          m->ntets, (unsigned long long)nneg, tp->nbnd, (unsigned long long)bnd_unlisted,
          (unsigned long long)orphan);
  vf_info(r, "open_edges=%llu nonmanifold_edges=%llu nonmanifold_fans=%llu nonmanifold_vertices=%llu",
          (unsigned long long)open_edges, (unsigned long long)nm_edges,
          (unsigned long long)ec.nm_fans, (unsigned long long)nm_verts);
  vf_info(r, "edges=%llu winding_bad=%llu fan_overlaps=%llu split_stars=%llu components=%llu "
             "boundary_components=%llu",
          (unsigned long long)tp->nedges, (unsigned long long)(ec.wind_bad + ec.star_split),
          (unsigned long long)ec.fan_overlap, (unsigned long long)vsplit,
          (unsigned long long)ncomp, (unsigned long long)bcomp);
  if (hull) vf_info(r, "concave_edges=%llu", (unsigned long long)concave);
  vf_info(r, "overlaps=%llu hole_points_in_mesh=%llu unused_input_in_mesh=%llu",
          (unsigned long long)lr.overlaps, (unsigned long long)lr.in_hole,
          (unsigned long long)lr.in_unused);
  if (folds) vf_info(r, "boundary_folds=%llu", (unsigned long long)folds);
  if (!hull)
    vf_info(r, "patches=%llu cavities=%llu holes_located=%llu unmeshed_enclosed=%llu undecided=%llu",
            (unsigned long long)dc.patches, (unsigned long long)dc.cavities,
            (unsigned long long)dc.holes_located, (unsigned long long)dc.unjustified,
            (unsigned long long)dc.unresolved);
  st->topo_ok = r->status == VF_PASS;
  rc = 0;
out:
  free(be);
  free(bt);
  free(bpos);
  free(bneg);
  free(vb);
  vf_uf_free(&uf);
  free(comp);
  return rc;
}
