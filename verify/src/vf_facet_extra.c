/* vf_facet_extra.c -- in-facet constraints (see vf_facet.h): a segment that
 * is not a polygon edge of a facet group but lies inside it -- an explicit
 * segment drawn on a facet, or an edge of another facet ending on it -- must
 * be respected by the group's triangulation like its own segments: its
 * subsegments are edges of the tiling with subfaces on both sides.
 *
 * "Inside" is decided as the rest of F, combinatorially then exactly: both
 * endpoints are vertices of the group (input vertices of its facets), and the
 * point (a + 2b) / 3 of the open segment lies in the group's region in its
 * projection plane (exact winding numbers, vf_region). A segment that leaves
 * the region on the way crosses the group's boundary, which the region build
 * then reports (an invalid PLC). Merged-away segments are never constraints. */
#include "vf_facet.h"

#include <stdlib.h>
#include <string.h>

#define P(v) (c->m->xyz + 3 * (size_t)(v))

static int cmp_pair(const void *a, const void *b) {
  const uint64_t *x = a, *y = b;
  return (*x > *y) - (*x < *y);
}

/* The groups of PLC point q, sorted and distinct, into out (room VF_MAXG). */
static uint32_t point_groups(const vf_fctx *c, uint32_t q, uint32_t *out) {
  uint32_t n = 0;
  for (uint32_t k = c->pfoff[q]; k < c->pfoff[q + 1] && n < VF_MAXG; k++) out[n++] = c->gid[c->pfac[k]];
  vf_sort_u32(out, n);
  uint32_t w = 0;
  for (uint32_t i = 0; i < n; i++)
    if (i == 0 || out[i] != out[w - 1]) out[w++] = out[i];
  return w;
}

int vf_facet_extra(vf_fctx *c) {
  const vf_plc *p = c->p;
  vf_state *st = c->st;
  int rc = -1;
  uint32_t *ga = vf_alloc(VF_MAXG, sizeof(uint32_t)), *gb = vf_alloc(VF_MAXG, sizeof(uint32_t));
  vf_u32v cand = {0}, gs = {0};
  uint64_t *key = NULL;
  uint8_t *ok = NULL, *inl = NULL, *inr = NULL;
  c->xoff = vf_zalloc((size_t)p->nsegs + 2, sizeof(uint32_t));
  if (!ga || !gb || !c->xoff) goto out;
  /* candidates (group, segment): endpoints on the group, not its own segment */
  for (uint32_t s = 0; s < p->nsegs; s++) {
    if (st->seg_state[s] != 0) continue;
    uint32_t na = point_groups(c, p->seg[2 * s], ga), nb = point_groups(c, p->seg[2 * s + 1], gb);
    for (uint32_t i = 0, j = 0; i < na && j < nb;) {
      if (ga[i] < gb[j]) {
        i++;
      } else if (gb[j] < ga[i]) {
        j++;
      } else {
        uint32_t g = ga[i], own = 0;
        for (uint32_t k = p->sfoff[s]; k < p->sfoff[s + 1] && !own; k++) own = c->gid[p->sf[k]] == g;
        if (!own && (vf_u32v_push(&cand, g) || vf_u32v_push(&cand, s))) goto out;
        i++;
        j++;
      }
    }
  }
  size_t nc = cand.n / 2;
  c->nextra_tested = nc;
  key = vf_alloc(nc + 1, sizeof(uint64_t));
  ok = vf_zalloc(nc + 1, 1);
  if (!key || !ok) goto out;
  for (size_t i = 0; i < nc; i++) key[i] = (uint64_t)cand.v[2 * i] << 32 | cand.v[2 * i + 1];
  qsort(key, nc, sizeof *key, cmp_pair);
  /* per candidate group: its own region, each candidate's point located */
  for (size_t i = 0; i < nc;) {
    uint32_t g = (uint32_t)(key[i] >> 32);
    size_t j = i;
    while (j < nc && (uint32_t)(key[j] >> 32) == g) j++;
    int ax, ay;
    vf_fg_axes(c, g, &ax, &ay);
    if (vf_fg_segments(c, g, &gs)) goto out;
    free(inl);
    free(inr);
    inl = vf_alloc(gs.n + 1, 1);
    inr = vf_alloc(gs.n + 1, 1);
    if (!inl || !inr) goto out;
    vf_region rg;
    char msg[400];
    int brc = vf_fg_region(c, g, &gs, ax, ay, &rg, inl, inr, msg, sizeof msg);
    if (brc < 0) {
      vf_region_free(&rg);
      goto out;
    }
    if (brc == 0) /* an ill-defined region is reported by F itself */
      for (size_t q = i; q < j; q++) {
        uint32_t s = (uint32_t)key[q];
        uint32_t a = st->plc2mesh[p->seg[2 * s]], b = st->plc2mesh[p->seg[2 * s + 1]];
        ok[q] = (uint8_t)vf_region_locate(&rg, P(a), P(b), P(b));
      }
    vf_region_free(&rg);
    i = j;
  }
  /* CSR both ways: per group its segments (keys are sorted by group, then
   * segment), per segment its groups (counting sort keeps group order) */
  c->gxoff = vf_zalloc((size_t)c->ngroups + 1, sizeof(uint32_t));
  size_t nx = 0;
  for (size_t i = 0; i < nc; i++) nx += ok[i];
  c->gxs = vf_alloc(nx + 1, sizeof(uint32_t));
  c->xg = vf_alloc(nx + 1, sizeof(uint32_t));
  if (!c->gxoff || !c->gxs || !c->xg) goto out;
  nx = 0;
  for (size_t i = 0; i < nc; i++) {
    if (!ok[i]) continue;
    uint32_t g = (uint32_t)(key[i] >> 32), s = (uint32_t)key[i];
    c->gxs[nx++] = s;
    c->gxoff[g + 1]++;
    c->xoff[s + 2]++;
  }
  for (uint32_t g = 0; g < c->ngroups; g++) c->gxoff[g + 1] += c->gxoff[g];
  for (uint32_t s = 0; s < p->nsegs; s++) c->xoff[s + 2] += c->xoff[s + 1];
  for (size_t i = 0; i < nc; i++)
    if (ok[i]) c->xg[c->xoff[(uint32_t)key[i] + 1]++] = (uint32_t)(key[i] >> 32);
  c->nextra = nx;
  rc = 0;
out:
  free(ga);
  free(gb);
  free(key);
  free(ok);
  free(inl);
  free(inr);
  vf_u32v_free(&cand);
  vf_u32v_free(&gs);
  return rc;
}
