/* vf_check_n.c -- check N: Steiner accounting. Every mesh point is classified
 * by the verifier itself: input, on a segment (interior vertex of a segment
 * chain, from S), on a facet (vertex of an attributed subface and on no
 * segment, from F), interior (any other point used by a tet). A Steiner point
 * used by no tet fails. When the mesher's stats JSON is given its steiner
 * counts must match; when the .node file has cdt3's point-kind column (one
 * attribute, integers 0..3, 0 on the input points) it must match per point.
 * A Steiner point on a chain between two facets that may be merged (S's
 * state 3) is a segment point if the mesher kept that segment and a facet
 * point if it merged the facets: either is accepted (and counted). Likewise
 * a facet point that lies within --tol of a segment, strictly between the
 * ends of one of its subsegments, both its mesh neighbours (the mesher split
 * the segment there, the rounded point is a few ulps off the line and the
 * mesh kept the edge beside it: the chain does not pass through it, the
 * thin triangle lies in the facet): segment or facet point, both are true
 * within the tolerance (beside_subsegment). */
#include "vf_verify.h"

#include "vf_geom.h"
#include "vf_json.h"
#include "vf_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* 1 when facet point v (found in a facet's tiling, on no chain) lies within
 * the tolerance of a segment s, strictly between the two ends x, y of one of
 * s's subsegments that are both mesh neighbours of v: a Steiner point the
 * mesher put on s, a few ulps off its line, beside which the mesh kept the
 * edge xy (the thin triangle x v y then lies in the facet). Its kind is
 * segment or facet point within --tol; either is true. 0 not, -1 oom. */
static int beside_subsegment(vf_state *st, uint32_t v, vf_u32v *nbr) {
  const vf_mesh *m = st->mesh;
  const vf_plc *p = st->plc;
  if (vf_topo_neighbours(&st->topo, m, v, nbr)) return -1;
  int hit = 0;
  mpq_t tv, tx, ty;
  mpq_inits(tv, tx, ty, NULL);
  for (size_t i = 0; i < nbr->n && !hit; i++)
    for (size_t j = i + 1; j < nbr->n && !hit; j++) {
      uint64_t key = (uint64_t)nbr->v[i] << 32 | nbr->v[j]; /* nbr is ascending */
      size_t l = vf_sub_lower(st, key);
      for (; l < st->nsub && st->sub_key[l] == key && !hit; l++) {
        uint32_t s = st->sub_seg[l];
        const double *A = m->xyz + 3 * (size_t)st->plc2mesh[p->seg[2 * s]];
        const double *B = m->xyz + 3 * (size_t)st->plc2mesh[p->seg[2 * s + 1]];
        double dist, tol = vf_seg_tol(st, A, B);
        if (!vf_seg_locate(A, B, m->xyz + 3 * (size_t)v, tol, tv, &dist)) continue;
        (void)vf_seg_locate(A, B, m->xyz + 3 * (size_t)nbr->v[i], tol, tx, &dist);
        (void)vf_seg_locate(A, B, m->xyz + 3 * (size_t)nbr->v[j], tol, ty, &dist);
        int cx = mpq_cmp(tx, tv), cy = mpq_cmp(tv, ty);
        hit = (cx < 0 && cy < 0) || (cx > 0 && cy > 0);
      }
    }
  mpq_clears(tv, tx, ty, NULL);
  return hit;
}

int vf_check_n(vf_state *st) {
  const vf_mesh *m = st->mesh;
  vf_result *r = &st->res[VF_CN];
  char b1[128];
  st->kind = vf_alloc(m->npoints ? m->npoints : 1, 1);
  if (!st->kind) return -1;
  for (uint32_t v = 0; v < m->npoints; v++) {
    uint8_t k;
    if (st->mesh2plc[v] != VF_NONE)
      k = VF_K_INPUT;
    else if (!st->used[v])
      k = VF_K_UNUSED;
    else if (st->vseg[v] != VF_NONE)
      k = VF_K_SEGMENT;
    else if (st->vfacet[v])
      k = VF_K_FACET;
    else
      k = VF_K_INTERIOR;
    st->kind[v] = k;
    st->nkind[k]++;
    if (k == VF_K_UNUSED)
      vf_fail(r, "Steiner point %s is in no tetrahedron", vf_pt(st, v, b1, sizeof b1));
  }
  /* the mesher's claims: every Steiner point claimed, each claim the class
   * the checks found (S built the chains from the segment claims, F checked
   * every subface's vertices against its claimed facet) */
  uint64_t claim_bad = 0;
  if (st->claims)
    for (uint32_t v = 0; v < m->npoints; v++) {
      static const uint8_t want[4] = {VF_K_INPUT, VF_K_SEGMENT, VF_K_FACET, VF_K_INTERIOR};
      uint8_t c = m->claim_kind[v], k = st->kind[v];
      if (k == VF_K_UNUSED || (c == 0 && k == VF_K_INPUT) || (c && want[c] == k)) continue;
      claim_bad++;
      vf_fail(r, "claims: point %s is claimed %s, the verifier finds it %s", vf_pt(st, v, b1, sizeof b1),
              c == 0 ? "nothing" : c == 1 ? "on a segment" : c == 2 ? "on a facet" : "in a volume",
              k == VF_K_INPUT ? "an input point" : k == VF_K_SEGMENT ? "on a segment"
                                                  : k == VF_K_FACET  ? "on a facet" : "in a volume");
    }
  if (st->claims) vf_info(r, "claims=checked claim_mismatches=%llu", (unsigned long long)claim_bad);
  /* hull mode: the domain is the convex hull of the input points. It holds
   * that hull (every input point is a vertex: V), and it is convex (T), so
   * it is the hull exactly when no boundary vertex lies outside it: every
   * boundary vertex is an input point, or a Steiner point on a segment or
   * facet (within its carrier's tolerance; carriers lie in the hull). */
  uint64_t hull_out = 0;
  if (st->opt->hull)
    for (uint32_t i = 0; i < st->topo.nbnd; i++) {
      uint32_t tf = st->topo.bnd[i];
      const uint32_t *T = m->tet + 4 * (size_t)(tf / 4);
      for (int q = 0; q < 4; q++) {
        uint32_t v = T[q];
        if (q == (int)(tf % 4) || st->kind[v] != VF_K_INTERIOR) continue;
        st->kind[v] = VF_K_INTERIOR | 0x80; /* reported once */
        hull_out++;
        vf_fail(r, "hull mode: boundary vertex %s is a Steiner point on no segment or facet "
                   "(the domain is not the convex hull of the input points)",
                vf_pt(st, v, b1, sizeof b1));
      }
    }
  for (uint32_t v = 0; v < m->npoints && hull_out; v++) st->kind[v] &= 0x7f;
  if (st->opt->hull) vf_info(r, "hull_vertices_off_the_input_hull=%llu", (unsigned long long)hull_out);
  uint64_t total = st->nkind[1] + st->nkind[2] + st->nkind[3] + st->nkind[4], amb = 0, near = 0;
  for (uint32_t v = 0; v < m->npoints; v++)
    if (st->kind[v] == VF_K_SEGMENT && st->seg_state[st->vseg[v]] == 3) amb++;
  /* facet points beside a subsegment, within --tol of its segment */
  uint8_t *beside = vf_zalloc(m->npoints ? m->npoints : 1, 1);
  vf_u32v nbr = {0};
  if (!beside) return -1;
  for (uint32_t v = 0; v < m->npoints; v++) {
    if (st->kind[v] != VF_K_FACET) continue;
    int b = beside_subsegment(st, v, &nbr);
    if (b < 0) {
      free(beside);
      vf_u32v_free(&nbr);
      return -1;
    }
    beside[v] = (uint8_t)b;
    near += (uint64_t)b;
  }
  vf_u32v_free(&nbr);
  vf_info(r, "steiner=%llu segment=%llu facet=%llu interior=%llu unused=%llu",
          (unsigned long long)total, (unsigned long long)st->nkind[1],
          (unsigned long long)st->nkind[2], (unsigned long long)st->nkind[3],
          (unsigned long long)st->nkind[4]);
  if (amb) vf_info(r, "on_mergeable_chains=%llu", (unsigned long long)amb);
  if (near) vf_info(r, "facet_points_within_tol_beside_subsegments=%llu", (unsigned long long)near);
  /* cdt3's kind column: declared by its header comment, or recognised (one
   * attribute, integers 0..3, 0 on every input point) */
  int kinds = m->nattr >= 1 && m->kinds_declared;
  if (!kinds && m->nattr == 1) {
    kinds = 1;
    for (uint32_t v = 0; v < m->npoints && kinds; v++) {
      double a = m->attr[v];
      if (!(a == 0 || a == 1 || a == 2 || a == 3)) kinds = 0;
      if (st->mesh2plc[v] != VF_NONE && a != 0) kinds = 0;
    }
  }
  if (kinds) {
    uint64_t diff = 0;
    for (uint32_t v = 0; v < m->npoints; v++) {
      int mine = st->kind[v] == VF_K_UNUSED ? -1 : st->kind[v];
      double a = m->attr[(size_t)v * m->nattr];
      int either = (mine == VF_K_SEGMENT && st->seg_state[st->vseg[v]] == 3 && a == VF_K_FACET) ||
                   (mine == VF_K_FACET && beside[v] && a == VF_K_SEGMENT);
      if (a != (double)mine && !either) {
        diff++;
        vf_fail(r, "point %s: the .node kind column says %.17g, the verifier finds %d",
                vf_pt(st, v, b1, sizeof b1), a, mine);
      }
    }
    vf_info(r, "kind_column=compared mismatches=%llu", (unsigned long long)diff);
  } else {
    vf_info(r, "kind_column=absent");
  }
  if (st->opt->stats) {
    static const char *keys[4] = {"steiner.total", "steiner.segment", "steiner.facet",
                                  "steiner.interior"};
    uint64_t mine[4] = {total, st->nkind[1], st->nkind[2], st->nkind[3]};
    double got[4];
    int all = 1;
    for (int i = 0; i < 4; i++) {
      int found;
      got[i] = vf_json_get(st->opt->stats, keys[i], &found);
      if (!found) {
        vf_fail(r, "stats: %s missing", keys[i]);
        all = 0;
      }
    }
    /* the points on mergeable chains may be counted as segment or facet points */
    uint64_t moved = all && got[1] <= (double)mine[1] && got[1] >= (double)(mine[1] - amb)
                         ? mine[1] - (uint64_t)got[1]
                         : 0;
    mine[1] -= moved;
    mine[2] += moved;
    /* and the facet points beside subsegments as segment points */
    uint64_t back = all && got[1] >= (double)mine[1] && got[1] <= (double)(mine[1] + near)
                        ? (uint64_t)got[1] - mine[1]
                        : 0;
    mine[1] += back;
    mine[2] -= back;
    for (int i = 0; i < 4 && all; i++)
      if (got[i] != (double)mine[i])
        vf_fail(r, "stats: %s = %.17g, the verifier counts %llu", keys[i], got[i],
                (unsigned long long)mine[i]);
    int found;
    double tets = vf_json_get(st->opt->stats, "tets", &found);
    if (found && tets != (double)m->ntets)
      vf_fail(r, "stats: tets = %.17g, the mesh has %u", tets, m->ntets);
    double pts = vf_json_get(st->opt->stats, "points_out", &found);
    if (found && pts != (double)m->npoints)
      vf_fail(r, "stats: points_out = %.17g, the mesh has %u", pts, m->npoints);
    vf_info(r, "stats=compared");
  }
  free(beside);
  return 0;
}
