/* dt_check.h -- exact checks of the phase-2 result (test code, header-only):
 * every real tet positively oriented; adjacency symmetric with matching
 * faces; every interior face locally Delaunay under the symbolic
 * perturbation (the apex across is not in conflict); the hull convex (no
 * vertex in conflict with a ghost tet); every representative point a vertex;
 * every live subsegment an edge. Returns the number of violations. */
#ifndef CDT3_DT_CHECK_H
#define CDT3_DT_CHECK_H

#include "predicates/predicates.h"
#include "segments/segdt_build.h"
#include "segments/segrec.h"

#include <stdio.h>
#include <stdlib.h>

static inline int dtc_has(const uint32_t *t, uint32_t v) { return t[0] == v || t[1] == v || t[2] == v || t[3] == v; }

static inline int dt_check(const segdt *d, const seg_state *st, const char *what) {
  int bad = 0;
#define BAD(...)                                   \
  do {                                             \
    if (bad++ < 5) {                               \
      fprintf(stderr, "%s: ", what);               \
      fprintf(stderr, __VA_ARGS__);                \
      fputc('\n', stderr);                         \
    }                                              \
  } while (0)
  uint32_t inf = segdt_inf(d), nt = segdt_ntet_slots(d);
  /* vertex -> is in some live tet */
  uint32_t nv = segdt_nverts(d);
  char *seen = calloc(nv ? nv : 1, 1);
  uint32_t *nb = malloc((size_t)(nt ? nt : 1) * sizeof(uint32_t));
  for (uint32_t t = 0; t < nt; t++) {
    if (!segdt_tet_live(d, t)) continue;
    const uint32_t *v = segdt_tet(d, t);
    int ghost = dtc_has(v, inf);
    for (int i = 0; i < 4; i++)
      if (v[i] != inf) seen[v[i]] = 1;
    if (ghost && v[3] != inf) BAD("ghost tet %u has the infinite vertex at corner %d", t, v[0] == inf ? 0 : 1);
    if (!ghost && pred_orient3d(segdt_xyz(d, v[0]), segdt_xyz(d, v[1]), segdt_xyz(d, v[2]), segdt_xyz(d, v[3])) <= 0)
      BAD("tet %u (%u %u %u %u) is not positively oriented", t, v[0], v[1], v[2], v[3]);
    for (int i = 0; i < 4; i++) {
      uint32_t c = segdt_adj_corner(d, t, i), n = c / 4;
      int j = (int)(c % 4);
      if (!segdt_tet_live(d, n)) {
        BAD("tet %u has a dead neighbour", t);
        continue;
      }
      if (segdt_adj_corner(d, n, j) != 4 * t + (uint32_t)i) BAD("adjacency %u/%d not symmetric", t, i);
      const uint32_t *w = segdt_tet(d, n);
      for (int k = 0; k < 4; k++)
        if (k != i && !dtc_has(w, v[k])) BAD("tets %u and %u do not share their face", t, n);
      if (dtc_has(v, w[j])) BAD("tets %u and %u: apex across is in the tet", t, n);
      if (ghost || dtc_has(w, inf)) continue;
      if (pred_insphere_sos(segdt_xyz(d, v[0]), segdt_xyz(d, v[1]), segdt_xyz(d, v[2]), segdt_xyz(d, v[3]),
                            segdt_xyz(d, w[j]), v[0], v[1], v[2], v[3], w[j]) > 0)
        BAD("face of tets %u, %u is not locally Delaunay", t, n);
    }
    if (ghost) { /* convex hull: the apexes of the neighbouring ghosts are not in conflict */
      for (int i = 0; i < 3; i++) {
        const uint32_t *w = segdt_tet(d, segdt_adj(d, t, i));
        for (int k = 0; k < 3; k++)
          if (!dtc_has(v, w[k]) &&
              pred_ghost_conflict_sos(NULL, segdt_xyz(d, v[0]), segdt_xyz(d, v[1]), segdt_xyz(d, v[2]),
                                      segdt_xyz(d, w[k]), v[0], v[1], v[2], w[k]) > 0)
            BAD("hull not convex at ghost %u", t);
      }
    }
  }
  const plc_prep *pp = st->pp;
  for (uint32_t p = 0; p < pp->npoints; p++)
    if (pp->rep[p] == p && !seen[p]) BAD("point %u is not a vertex", p);
  /* Every live subsegment is an edge: search the star of one end. */
  for (uint32_t i = 0; i < st->sub->n; i++) {
    if (st->sub->flags[i] & CT_SEG_DEAD) continue;
    uint32_t a = st->sub->ab[2 * i], b = st->sub->ab[2 * i + 1];
    size_t n = 0, found = 0;
    nb[n++] = segdt_vertex_tet(d, a);
    for (size_t k = 0; k < n && !found; k++) {
      const uint32_t *v = segdt_tet(d, nb[k]);
      if (!dtc_has(v, a)) {
        BAD("vertex_tet of %u does not contain it", a);
        break;
      }
      if (dtc_has(v, b)) found = 1;
      for (int c = 0; c < 4 && !found; c++) {
        if (v[c] == a) continue;
        uint32_t m = segdt_adj(d, nb[k], c);
        int dup = 0;
        for (size_t q = 0; q < n && !dup; q++) dup = nb[q] == m;
        if (!dup && n < nt) nb[n++] = m;
      }
    }
    if (!found) BAD("subsegment %u-%u is not an edge", a, b);
  }
  /* Each segment's live subsegments chain from one end to the other. */
  for (uint32_t s = 0; s < pp->nsegs; s++) {
    uint32_t a = pp->seg[2 * s], b = pp->seg[2 * s + 1], cur = a, steps = 0, prev = PLC_NONE;
    while (cur != b && steps++ <= st->sub->n) {
      uint32_t nxt = PLC_NONE;
      for (uint32_t e = st->sub->head[cur]; e != PLC_NONE; e = ct_seg_next(st->sub, e)) {
        uint32_t j = e / 2, y = ct_seg_other(st->sub, e);
        if (!(st->sub->flags[j] & CT_SEG_DEAD) && st->sub->seg[j] == s && y != prev) nxt = y;
      }
      if (nxt == PLC_NONE) break;
      prev = cur, cur = nxt;
    }
    if (cur != b) BAD("segment %u (%u-%u) is not a chain of subsegments", s, a, b);
  }
  free(seen);
  free(nb);
#undef BAD
  return bad;
}

#endif
