/* fctset.c -- the CDTs of all facets of a prepared PLC, and the exact
 * facet validity checks that need a triangulation of every facet. */
#include "cdt2d.h"
#include "predicates.h"

#include <string.h>

void fct_set_free(fct_set *s) {
  if (!s) return;
  for (uint32_t f = 0; s->cdt && f < s->n; f++) fct_cdt_free(s->cdt[f]);
  core_free(s->ctx, s->cdt);
  core_free(s->ctx, s->pend);
  core_free(s->ctx, s->pend_head);
  core_free(s->ctx, s->pend_tail);
  fct_ws_free(s->ws);
  core_free(s->ctx, s);
}

static void *dup(cdt3_ctx *ctx, const void *src, size_t n, cdt3_status *st) {
  if (*st) return NULL;
  void *d = src ? core_memdup(ctx, src, n) : core_calloc(ctx, n ? n : 1, 1);
  if (!d) *st = CDT3_ENOMEM;
  return d;
}

static cdt3_status cdt_copy(const fct_cdt *c, fct_ws *ws, fct_cdt **out) {
  cdt3_ctx *ctx = c->ctx;
  cdt3_status st = CDT3_OK;
  fct_cdt *d = core_malloc(ctx, sizeof *d);
  if (!d) return CDT3_ELIMIT;
  *d = *c;
  d->ws = ws;
  d->ws_owned = 0;
  d->glob = dup(ctx, c->glob, c->cap_v * sizeof(uint32_t), &st);
  d->uv = dup(ctx, c->uv, 2 * c->cap_v * sizeof(double), &st);
  d->xyz = dup(ctx, c->xyz, 3 * c->cap_v * sizeof(double), &st);
  d->vcorner = dup(ctx, c->vcorner, c->cap_v * sizeof(uint32_t), &st);
  d->tv = dup(ctx, c->tv, 3 * c->cap_t * sizeof(uint32_t), &st);
  d->tn = dup(ctx, c->tn, 3 * c->cap_t * sizeof(uint32_t), &st);
  d->tf = dup(ctx, c->tf, c->cap_t, &st);
  d->hkey = dup(ctx, c->hkey, c->hcap * sizeof(uint32_t), &st);
  d->hval = dup(ctx, c->hval, c->hcap * sizeof(uint32_t), &st);
  if (st) {
    void *a[] = {d->glob, d->uv, d->xyz, d->vcorner, d->tv, d->tn, d->tf, d->hkey, d->hval};
    for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) core_free(ctx, a[i]);
    core_free(ctx, d);
    return st;
  }
  *out = d;
  return CDT3_OK;
}

cdt3_status fct_set_copy(const fct_set *s, fct_set **out) {
  cdt3_ctx *ctx = s->ctx;
  *out = NULL;
  fct_set *d = core_calloc(ctx, 1, sizeof *d);
  if (!d) return CDT3_ELIMIT;
  *d = *s;
  d->pend = NULL, d->pend_head = d->pend_tail = NULL, d->npend = d->cap_pend = 0;
  d->cdt = core_calloc(ctx, s->n ? s->n : 1, sizeof(fct_cdt *));
  d->ws = fct_ws_new(ctx);
  cdt3_status st = d->cdt && d->ws ? CDT3_OK : CDT3_ELIMIT;
  if (!d->cdt) d->n = 0;
  if (!st && s->pend_head) {
    d->pend = core_memdup(ctx, s->pend, (s->npend ? s->npend : 1) * sizeof(fct_pend));
    d->pend_head = core_memdup(ctx, s->pend_head, (size_t)s->n * sizeof(uint32_t));
    d->pend_tail = core_memdup(ctx, s->pend_tail, (size_t)s->n * sizeof(uint32_t));
    if (d->pend && d->pend_head && d->pend_tail) d->npend = d->cap_pend = s->npend;
    else st = CDT3_ELIMIT;
  }
  for (uint32_t f = 0; !st && f < s->n; f++)
    if (s->cdt[f]) st = cdt_copy(s->cdt[f], d->ws, &d->cdt[f]);
  if (st) {
    fct_set_free(d);
    return st;
  }
  *out = d;
  return CDT3_OK;
}

/* 1 when some vertex of the facet is off the plane of its first region
 * triangle (exact). */
static int nonplanar(const fct_cdt *c, const uint32_t *t0) {
  const double *xyz = c->pp->plc->xyz;
  const double *a = xyz + 3 * (size_t)t0[0], *b = xyz + 3 * (size_t)t0[1], *d = xyz + 3 * (size_t)t0[2];
  if (c->nv <= 6) return 0; /* a triangle */
  for (uint32_t v = 3; v < c->nv; v++)
    if (pred_orient3d(a, b, d, xyz + 3 * (size_t)c->glob[v]) != 0) return 1;
  return 0;
}

/* A facet whose CDT can wait: one triangle, no hole point. */
static int plain_triangle(const plc_prep *pp, uint32_t f) {
  return plc_prep_facet_npolys(pp, f) == 1 && plc_prep_poly_nverts(pp, pp->fct_poly[f]) == 3 &&
         pp->fct_hole[f + 1] == pp->fct_hole[f];
}

cdt3_status fct_set_get(fct_set *s, uint32_t f, fct_cdt **out) {
  if (!s->cdt[f]) {
    cdt3_status st = fct_cdt_build(s->pp, f, s->seed, s->ws, &s->cdt[f]);
    if (st) return st;
    for (uint32_t k = s->pend_head ? s->pend_head[f] : PLC_NONE; k != PLC_NONE; k = s->pend[k].next) {
      const fct_pend *e = s->pend + k;
      if ((st = fct_cdt_split_edge(s->cdt[f], e->ga, e->gb, e->gq, e->q))) return st;
    }
    if (s->pend_head) s->pend_head[f] = s->pend_tail[f] = PLC_NONE;
  }
  *out = s->cdt[f];
  return CDT3_OK;
}

cdt3_status fct_set_split_edge(fct_set *s, uint32_t f, uint32_t ga, uint32_t gb, uint32_t gq, const double *q) {
  if (s->cdt[f]) return fct_cdt_split_edge(s->cdt[f], ga, gb, gq, q);
  cdt3_ctx *ctx = s->ctx;
  if (!s->pend_head) {
    s->pend_head = core_malloc(ctx, ((size_t)s->n + 1) * sizeof(uint32_t));
    s->pend_tail = core_malloc(ctx, ((size_t)s->n + 1) * sizeof(uint32_t));
    if (!s->pend_head || !s->pend_tail) {
      core_free(ctx, s->pend_head);
      core_free(ctx, s->pend_tail);
      s->pend_head = s->pend_tail = NULL;
      return CDT3_ELIMIT;
    }
    for (uint32_t g = 0; g < s->n; g++) s->pend_head[g] = s->pend_tail[g] = PLC_NONE;
  }
  if (s->npend >= PLC_NONE) return core_error(ctx, CDT3_ELIMIT, "too many facet edge splits");
  if (core_grow(ctx, (void **)&s->pend, &s->cap_pend, s->npend + 1, sizeof(fct_pend))) return CDT3_ELIMIT;
  uint32_t k = (uint32_t)s->npend++;
  fct_pend *e = s->pend + k;
  e->ga = ga, e->gb = gb, e->gq = gq, e->next = PLC_NONE;
  memcpy(e->q, q, sizeof e->q);
  if (s->pend_tail[f] == PLC_NONE) s->pend_head[f] = k;
  else s->pend[s->pend_tail[f]].next = k;
  s->pend_tail[f] = k;
  return CDT3_OK;
}

cdt3_status fct_set_complete(fct_set *s) {
  for (uint32_t f = 0; f < s->n; f++) {
    fct_cdt *c;
    cdt3_status st = fct_set_get(s, f, &c);
    if (st) return st;
  }
  return CDT3_OK;
}

cdt3_status fct_set_build(const plc_prep *pp, uint64_t seed, fct_set **out) {
  cdt3_ctx *ctx = pp->ctx;
  *out = NULL;
  fct_set *s = core_calloc(ctx, 1, sizeof *s);
  if (!s) return CDT3_ELIMIT;
  s->ctx = ctx;
  s->pp = pp;
  s->seed = seed;
  s->n = pp->nfacets;
  s->cdt = core_calloc(ctx, s->n ? s->n : 1, sizeof(fct_cdt *));
  s->ws = fct_ws_new(ctx);
  if (!s->cdt || !s->ws) {
    fct_set_free(s);
    return CDT3_ELIMIT;
  }
  cdt3_status st = CDT3_OK;
  uint32_t *tri = NULL, *tri_fct = NULL;
  size_t ntri = 0, cap = 0, capf = 0;
  uint64_t nonflat = 0;
  uint32_t folded = 0;
  for (uint32_t f = 0; !st && f < s->n; f++) {
    size_t n0 = ntri;
    if (plain_triangle(pp, f)) { /* its region is itself */
      if (core_grow(ctx, (void **)&tri, &cap, ntri + 1, 3 * sizeof(uint32_t))) {
        st = CDT3_ELIMIT;
        break;
      }
      for (int i = 0; i < 3; i++) tri[3 * ntri + i] = plc_prep_poly_verts(pp, pp->fct_poly[f])[i];
      ntri++;
    } else {
      st = fct_cdt_build(pp, f, seed, s->ws, &s->cdt[f]);
      if (st == CDT3_EINPUT && pp->fct_in_start[f + 1] - pp->fct_in_start[f] >= 2) {
        /* a merged facet that folds in projection: the members' validity is
         * checked apart from it, the merge is unsafe */
        for (uint32_t k = pp->fct_in_start[f]; k < pp->fct_in_start[f + 1]; k++) pp->unsafe[pp->fct_in[k]] = 1;
        folded++;
        st = CDT3_OK;
        continue;
      }
      if (!st) st = fct_cdt_region(s->cdt[f], &tri, &ntri, &cap);
    }
    if (!st && core_grow(ctx, (void **)&tri_fct, &capf, ntri ? ntri : 1, sizeof(uint32_t)))
      st = CDT3_ELIMIT;
    for (size_t k = n0; !st && k < ntri; k++) tri_fct[k] = f;
    if (!st && ntri > n0 && s->cdt[f]) nonflat += (uint64_t)nonplanar(s->cdt[f], tri + 3 * n0);
  }
  if (!st && ntri > UINT32_MAX)
    st = core_error(ctx, CDT3_ELIMIT, "too many facet triangles (%zu)", ntri);
  if (!st && folded) st = PLC_MERGE_UNSAFE;
  if (!st) st = plc_check_facets(pp, (uint32_t)ntri, tri, tri_fct);
  core_free(ctx, tri);
  core_free(ctx, tri_fct);
  if (st) {
    fct_set_free(s);
    return st;
  }
  core_event_add(ctx, "facets.cdt_triangles", ntri);
  if (nonflat) core_event_add(ctx, "facets.nonplanar", nonflat);
  *out = s;
  return CDT3_OK;
}

cdt3_status fct_prepare(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt, int tiebreak,
                        plc_prep **pp_out, fct_set **fs_out) {
  *pp_out = NULL;
  *fs_out = NULL;
  uint8_t *keep = NULL;
  uint32_t kept = 0, first = 0;
  int mute = ctx->mute_warnings;
  cdt3_status st;
  for (;;) {
    plc_prep *pp = NULL;
    fct_set *fs = NULL;
    st = plc_prep_build_keep(ctx, plc, opt, keep, &pp);
    if (!st) st = plc_check_segments(pp);
    if (!st && tiebreak) st = plc_tiebreak_rank(pp, &pp->rank, NULL);
    if (!st) st = fct_set_build(pp, opt->seed, &fs);
    if (st != PLC_MERGE_UNSAFE) {
      *pp_out = pp; /* also on failure: the caller reads its counts */
      *fs_out = fs;
      break;
    }
    /* merge again with the unsafe groups' facets kept apart; each round keeps
     * at least one more facet apart, so this ends */
    uint32_t n = pp->plc->nfacets, nnew = 0;
    st = CDT3_OK;
    if (!keep && !(keep = core_calloc(ctx, n ? n : 1, 1))) st = CDT3_ELIMIT;
    for (uint32_t f = 0; keep && f < n; f++)
      if (pp->unsafe[f] && !keep[f]) {
        if (!kept++ || f < first) first = f;
        keep[f] = 1, nnew++;
      }
    plc_prep_free(pp);
    if (st) break;
    if (!nnew) {
      st = core_error(ctx, CDT3_EFAIL, "%s: internal error: an unsafe merge kept nothing apart", plc->name);
      break;
    }
    ctx->mute_warnings = 1; /* the next round repeats the same warnings */
  }
  ctx->mute_warnings = mute;
  if (!st && kept) {
    char w[300];
    core_log(ctx, 0,
             "%s: facet %u and %u other%s not merged: merged with their nearly coplanar neighbours "
             "they would fold or meet another facet",
             plc_where((*pp_out)->plc, (*pp_out)->plc->facet_line[first], w, sizeof w),
             first + (uint32_t)plc->firstnumber, kept - 1, kept == 2 ? "" : "s");
    core_event_add(ctx, "plc.merge_unsafe_facets", kept);
  }
  core_free(ctx, keep);
  return st;
}
