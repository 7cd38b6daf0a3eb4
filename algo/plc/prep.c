/* prep.c -- builds the prepared PLC: duplicate points and what collapses
 * (clean.c), structural checks of polygons, segment derivation, and the
 * merged facets' polygons (the merging decision itself is in merge.c). */
#include "prep.h"
#include "predicates.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *plc_where(const cdt3_plc *plc, uint32_t line, char *buf, size_t n) {
  const char *name = plc->name && plc->name[0] ? plc->name : "<plc>";
  if (line)
    snprintf(buf, n, "%s:%u", name, line);
  else
    snprintf(buf, n, "%s", name);
  return buf;
}

void plc_prep_free(plc_prep *pp) {
  if (!pp) return;
  cdt3_ctx *ctx = pp->ctx;
  cdt3_plc_free(pp->own_plc);
  core_free(pp->ctx, pp->unsafe);
  core_free(pp->ctx, pp->near);
  void *a[] = {pp->rep,      pp->seg,        pp->seg_marker,    pp->seg_line,   pp->seg_flags,
               pp->seg_fct_start, pp->seg_fct, pp->fct_poly,  pp->poly_vert,  pp->vert,
               pp->fct_hole, pp->hole_xyz,   pp->fct_marker,    pp->fct_line,   pp->fct_in_start,
               pp->fct_in,   pp->in_fct,     pp->fct_seg_start, pp->fct_seg,    pp->rank};
  for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) core_free(ctx, a[i]);
  core_free(ctx, pp);
}

uint32_t plc_prep_find_segment(const plc_prep *pp, uint32_t a, uint32_t b) {
  if (a > b) {
    uint32_t t = a;
    a = b, b = t;
  }
  uint32_t lo = 0, hi = pp->nsegs;
  while (lo < hi) {
    uint32_t mid = lo + (hi - lo) / 2;
    const uint32_t *s = pp->seg + 2 * (size_t)mid;
    if (s[0] < a || (s[0] == a && s[1] < b))
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo < pp->nsegs && pp->seg[2 * (size_t)lo] == a && pp->seg[2 * (size_t)lo + 1] == b) return lo;
  return PLC_NONE;
}

/* ------------------------------------------------------------ polygons */

/* A facet is a line facet when none of its polygons has >= 3 vertices (so
 * is a facet that collapsed, which has no polygon left: it adds nothing). */
static int is_line_facet(const cdt3_plc *plc, uint32_t f) {
  for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++)
    if (plc_poly_nverts(plc, p) >= 3) return 0;
  return 1;
}

/* Before merging: a facet must have a polygon. */
static cdt3_status check_facets_in(const cdt3_plc *plc) {
  char w[300];
  for (uint32_t f = 0; f < plc->nfacets; f++)
    if (plc_facet_npolys(plc, f) == 0)
      return core_error(plc->ctx, CDT3_EINPUT, "%s: facet %u has no polygon",
                        plc_where(plc, plc->facet_line[f], w, sizeof w), f + plc->firstnumber);
  return CDT3_OK;
}

/* 1 when plc_collapse is needed: some polygon or segment uses a point
 * merged into another, or a polygon visits a point twice or an explicit
 * segment has coincident ends. stamp: npoints zeros, left as zeros. */
static int needs_collapse(const cdt3_plc *plc, const uint32_t *rep, uint32_t *stamp) {
  int need = 0;
  for (uint32_t i = 0; i < plc->nverts && !need; i++) need = rep[plc->vert[i]] != plc->vert[i];
  for (uint32_t i = 0; i < 2 * plc->nsegments && !need; i++) need = rep[plc->seg[i]] != plc->seg[i];
  for (uint32_t p = 0; p < plc->npolys && !need; p++) {
    uint32_t n = plc_poly_nverts(plc, p);
    const uint32_t *v = plc_poly_verts(plc, p);
    for (uint32_t i = 0; i < n; i++) {
      if (stamp[v[i]]) need = 1;
      stamp[v[i]] = 1;
    }
    for (uint32_t i = 0; i < n; i++) stamp[v[i]] = 0;
  }
  for (uint32_t s = 0; s < plc->nsegments && !need; s++) need = plc->seg[2 * (size_t)s] == plc->seg[2 * (size_t)s + 1];
  return need;
}

static int lex_less(const double *a, const double *b) {
  for (int d = 0; d < 3; d++)
    if (a[d] != b[d]) return a[d] < b[d];
  return 0;
}

/* After plc_collapse no polygon repeats a point; what is left to reject is
 * a polygon of >= 3 distinct points that are all collinear. */
static cdt3_status check_polygons(plc_prep *pp) {
  const cdt3_plc *plc = pp->plc;
  cdt3_ctx *ctx = pp->ctx;
  int base = plc->firstnumber;
  char w[300];
  for (uint32_t f = 0; f < plc->nfacets; f++)
    for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++) {
      uint32_t n = plc_poly_nverts(plc, p);
      const uint32_t *v = plc_poly_verts(plc, p);
      if (n < 3) continue;
      const double *x0 = plc->xyz + 3 * (size_t)v[0], *x1 = plc->xyz + 3 * (size_t)v[1];
      uint32_t i = 2;
      while (i < n && plc_collinear3(x0, x1, plc->xyz + 3 * (size_t)v[i])) i++;
      if (i < n) continue;
      /* name a vertex inside the segment between two others: the extreme
       * points in the lexicographic order of the line are its ends */
      uint32_t lo = 0, hi = 0;
      for (uint32_t k = 1; k < n; k++) {
        const double *x = plc->xyz + 3 * (size_t)v[k];
        if (lex_less(x, plc->xyz + 3 * (size_t)v[lo])) lo = k;
        if (lex_less(plc->xyz + 3 * (size_t)v[hi], x)) hi = k;
      }
      uint32_t mid = 0;
      while (mid == lo || mid == hi) mid++;
      return core_error(ctx, CDT3_EINPUT,
                        "%s: facet %u has zero area: its %u vertices are collinear (point %u lies "
                        "on segment %u-%u)",
                        plc_where(plc, plc->facet_line[f], w, sizeof w), f + base, n,
                        v[mid] + base, v[lo] + base, v[hi] + base);
    }
  return CDT3_OK;
}

/* ------------------------------------------------------------ segments */

enum { REC_EXPLICIT = 0, REC_FACET = 1 };

typedef struct seg_rec {
  uint32_t a, b;  /* representatives, a < b */
  uint32_t kind;  /* REC_* */
  uint32_t src;   /* explicit segment or input facet */
} seg_rec;

/* Segments before merging, with their input facets (area facets only). */
typedef struct raw_segs {
  uint32_t n;
  uint32_t *ab;       /* 2 per segment */
  int32_t *marker;
  uint32_t *line;
  uint8_t *flags;
  uint32_t *in_start; /* n + 1 */
  uint32_t *in;       /* input area facets, ascending */
} raw_segs;

static void raw_free(cdt3_ctx *ctx, raw_segs *r) {
  core_free(ctx, r->ab);
  core_free(ctx, r->marker);
  core_free(ctx, r->line);
  core_free(ctx, r->flags);
  core_free(ctx, r->in_start);
  core_free(ctx, r->in);
}

static cdt3_status derive_segments(plc_prep *pp, const uint8_t *line_facet, raw_segs *out) {
  const cdt3_plc *plc = pp->plc;
  cdt3_ctx *ctx = pp->ctx;
  memset(out, 0, sizeof *out);
  size_t nrec = plc->nsegments;
  for (uint32_t p = 0; p < plc->npolys; p++) {
    uint32_t n = plc_poly_nverts(plc, p);
    nrec += n >= 3 ? n : (n == 2 ? 1 : 0);
  }
  seg_rec *rec = core_malloc(ctx, (nrec ? nrec : 1) * sizeof *rec);
  if (!rec) return CDT3_ELIMIT;
  size_t k = 0;
  for (uint32_t f = 0; f < plc->nfacets; f++)
    for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++) {
      uint32_t n = plc_poly_nverts(plc, p);
      const uint32_t *v = plc_poly_verts(plc, p);
      uint32_t ne = n >= 3 ? n : (n == 2 ? 1 : 0);
      for (uint32_t i = 0; i < ne; i++) {
        uint32_t a = pp->rep[v[i]], b = pp->rep[v[(i + 1) % n]];
        rec[k].a = a < b ? a : b;
        rec[k].b = a < b ? b : a;
        rec[k].kind = REC_FACET;
        rec[k].src = f;
        k++;
      }
    }
  for (uint32_t s = 0; s < plc->nsegments; s++) {
    uint32_t a = pp->rep[plc->seg[2 * (size_t)s]], b = pp->rep[plc->seg[2 * (size_t)s + 1]];
    rec[k].a = a < b ? a : b;
    rec[k].b = a < b ? b : a;
    rec[k].kind = REC_EXPLICIT;
    rec[k].src = s;
    k++;
  }
  /* by (a, b, kind, src) */
  uint64_t *k1 = core_malloc(ctx, (2 * nrec + 1) * sizeof(uint64_t)), *k2 = k1 + nrec;
  for (size_t i = 0; k1 && i < nrec; i++)
    k1[i] = (uint64_t)rec[i].a << 32 | rec[i].b, k2[i] = (uint64_t)rec[i].kind << 32 | rec[i].src;
  cdt3_status sst = k1 ? core_sort_records(ctx, rec, sizeof *rec, nrec, k1, k2) : CDT3_ELIMIT;
  core_free(ctx, k1);
  if (sst) {
    core_free(ctx, rec);
    return sst;
  }
  uint32_t nseg = 0;
  size_t nin = 0;
  for (size_t i = 0; i < nrec; i++) {
    if (i == 0 || rec[i].a != rec[i - 1].a || rec[i].b != rec[i - 1].b) nseg++;
    if (rec[i].kind == REC_FACET && !line_facet[rec[i].src] &&
        !(i > 0 && rec[i - 1].a == rec[i].a && rec[i - 1].b == rec[i].b &&
          rec[i - 1].kind == REC_FACET && rec[i - 1].src == rec[i].src))
      nin++;
  }
  out->ab = core_malloc(ctx, 2 * (nseg ? nseg : 1) * sizeof(uint32_t));
  out->marker = core_malloc(ctx, (nseg ? nseg : 1) * sizeof(int32_t));
  out->line = core_malloc(ctx, (nseg ? nseg : 1) * sizeof(uint32_t));
  out->flags = core_calloc(ctx, nseg ? nseg : 1, 1);
  out->in_start = core_malloc(ctx, ((size_t)nseg + 1) * sizeof(uint32_t));
  out->in = core_malloc(ctx, (nin ? nin : 1) * sizeof(uint32_t));
  if (!out->ab || !out->marker || !out->line || !out->flags || !out->in_start || !out->in) {
    core_free(ctx, rec);
    raw_free(ctx, out);
    return CDT3_ELIMIT;
  }
  uint32_t s = 0;
  size_t j = 0;
  for (size_t i = 0; i < nrec;) {
    size_t e = i + 1;
    while (e < nrec && rec[e].a == rec[i].a && rec[e].b == rec[i].b) e++;
    out->ab[2 * (size_t)s] = rec[i].a;
    out->ab[2 * (size_t)s + 1] = rec[i].b;
    out->in_start[s] = (uint32_t)j;
    /* The first record is the explicit segment if there is one, else the
     * lowest facet: it gives marker and line. */
    if (rec[i].kind == REC_EXPLICIT) {
      out->marker[s] = plc->seg_marker[rec[i].src];
      out->line[s] = plc->seg_line[rec[i].src];
    } else {
      out->marker[s] = plc->facet_marker[rec[i].src];
      out->line[s] = plc->facet_line[rec[i].src];
    }
    for (size_t q = i; q < e; q++) {
      if (rec[q].kind == REC_EXPLICIT) {
        out->flags[s] |= PLC_SEG_EXPLICIT;
      } else if (line_facet[rec[q].src]) {
        out->flags[s] |= PLC_SEG_LINE;
      } else if (!(q > i && rec[q - 1].kind == REC_FACET && rec[q - 1].src == rec[q].src)) {
        out->in[j++] = rec[q].src;
      }
    }
    s++;
    i = e;
  }
  out->in_start[nseg] = (uint32_t)j;
  out->n = nseg;
  core_free(ctx, rec);
  return CDT3_OK;
}

/* ------------------------------------------------------------ merged facets */

/* Output being built: polygons of the merged facets. */
typedef struct poly_out {
  core_u32v fct_poly, poly_vert, vert;
} poly_out;

static cdt3_status out_poly(cdt3_ctx *ctx, poly_out *o, const uint32_t *v, uint32_t n) {
  for (uint32_t i = 0; i < n; i++)
    if (core_u32v_push(ctx, &o->vert, v[i])) return CDT3_ELIMIT;
  return core_u32v_push(ctx, &o->poly_vert, (uint32_t)o->vert.n);
}

/* Scratch for the loop decomposition of one group, sized by npoints. */
typedef struct loop_ws {
  uint32_t *loc;  /* global -> local vertex, PLC_NONE outside the group */
  core_u32v glob;      /* local -> global */
  core_u32v eu, ev;    /* edges, local endpoints */
  core_u32v adj_start, adj, ptr, pos, pv, pe;
  core_u32v used;
} loop_ws;

static uint32_t local_of(cdt3_ctx *ctx, loop_ws *w, uint32_t g, int *oom) {
  if (w->loc[g] == PLC_NONE) {
    w->loc[g] = (uint32_t)w->glob.n;
    if (core_u32v_push(ctx, &w->glob, g)) *oom = 1;
  }
  return w->loc[g];
}

/* Polygons of a merged group: its remaining edges (segments segs[0..nsegs))
 * chained into simple closed loops, leftover edges as 2-vertex polygons, and
 * 1-vertex polygons for the group's vertices on no remaining edge. */
static cdt3_status group_polygons(plc_prep *pp, const raw_segs *rs, const uint32_t *members,
                                  uint32_t nmem, const uint32_t *segs, uint32_t nsegs, loop_ws *w,
                                  poly_out *o) {
  cdt3_ctx *ctx = pp->ctx;
  const cdt3_plc *plc = pp->plc;
  int oom = 0;
  w->glob.n = w->eu.n = w->ev.n = 0;
  /* Vertices in member order first, so the output order is deterministic. */
  for (uint32_t m = 0; m < nmem; m++) {
    uint32_t f = members[m];
    for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++)
      for (uint32_t i = 0; i < plc_poly_nverts(plc, p); i++)
        local_of(ctx, w, pp->rep[plc_poly_verts(plc, p)[i]], &oom);
  }
  for (uint32_t k = 0; k < nsegs; k++) {
    uint32_t s = segs[k];
    if (core_u32v_push(ctx, &w->eu, local_of(ctx, w, rs->ab[2 * (size_t)s], &oom)) ||
        core_u32v_push(ctx, &w->ev, local_of(ctx, w, rs->ab[2 * (size_t)s + 1], &oom)))
      oom = 1;
  }
  size_t nv = w->glob.n, ne = w->eu.n;
  /* Adjacency CSR of edges per local vertex. */
  w->adj_start.n = w->adj.n = w->ptr.n = w->pos.n = w->used.n = 0;
  for (size_t i = 0; i <= nv && !oom; i++) oom |= core_u32v_push(ctx, &w->adj_start, 0) != 0;
  for (size_t e = 0; e < ne && !oom; e++) {
    w->adj_start.a[w->eu.a[e] + 1]++;
    w->adj_start.a[w->ev.a[e] + 1]++;
    oom |= core_u32v_push(ctx, &w->used, 0) != 0;
    oom |= core_u32v_push(ctx, &w->adj, 0) || core_u32v_push(ctx, &w->adj, 0);
  }
  for (size_t i = 0; i < nv && !oom; i++) {
    w->adj_start.a[i + 1] += w->adj_start.a[i];
    oom |= core_u32v_push(ctx, &w->ptr, w->adj_start.a[i]) || core_u32v_push(ctx, &w->pos, PLC_NONE);
  }
  if (oom) return CDT3_ELIMIT;
  for (size_t e = 0; e < ne; e++) {
    w->adj.a[w->ptr.a[w->eu.a[e]]++] = (uint32_t)e;
    w->adj.a[w->ptr.a[w->ev.a[e]]++] = (uint32_t)e;
  }
  for (size_t i = 0; i < nv; i++) w->ptr.a[i] = w->adj_start.a[i];
  uint32_t buf[2];
  for (size_t e0 = 0; e0 < ne; e0++) {
    if (w->used.a[e0]) continue;
    w->pv.n = w->pe.n = 0;
    if (core_u32v_push(ctx, &w->pv, w->eu.a[e0])) return CDT3_ELIMIT;
    w->pos.a[w->eu.a[e0]] = 0;
    while (w->pv.n) {
      uint32_t x = w->pv.a[w->pv.n - 1];
      while (w->ptr.a[x] < w->adj_start.a[x + 1] && w->used.a[w->adj.a[w->ptr.a[x]]]) w->ptr.a[x]++;
      if (w->ptr.a[x] == w->adj_start.a[x + 1]) { /* stuck: the last edge is left over */
        w->pos.a[x] = PLC_NONE;
        w->pv.n--;
        if (w->pe.n) {
          uint32_t e = w->pe.a[--w->pe.n];
          buf[0] = w->glob.a[w->eu.a[e]];
          buf[1] = w->glob.a[w->ev.a[e]];
          if (out_poly(ctx, o, buf, 2)) return CDT3_ELIMIT;
        }
        continue;
      }
      uint32_t e = w->adj.a[w->ptr.a[x]];
      w->used.a[e] = 1;
      uint32_t y = w->eu.a[e] == x ? w->ev.a[e] : w->eu.a[e];
      if (w->pos.a[y] != PLC_NONE) { /* a simple cycle pv[pos[y]..] closed by e */
        size_t k = w->pos.a[y];
        for (size_t i = k; i < w->pv.n; i++)
          if (core_u32v_push(ctx, &o->vert, w->glob.a[w->pv.a[i]])) return CDT3_ELIMIT;
        if (core_u32v_push(ctx, &o->poly_vert, (uint32_t)o->vert.n)) return CDT3_ELIMIT;
        for (size_t i = k + 1; i < w->pv.n; i++) w->pos.a[w->pv.a[i]] = PLC_NONE;
        w->pv.n = k + 1;
        w->pe.n = k;
      } else {
        w->pos.a[y] = (uint32_t)w->pv.n;
        if (core_u32v_push(ctx, &w->pv, y) || core_u32v_push(ctx, &w->pe, e)) return CDT3_ELIMIT;
      }
    }
  }
  for (size_t i = 0; i < nv; i++)
    if (w->adj_start.a[i] == w->adj_start.a[i + 1] && out_poly(ctx, o, &w->glob.a[i], 1))
      return CDT3_ELIMIT;
  for (size_t i = 0; i < nv; i++) w->loc[w->glob.a[i]] = PLC_NONE;
  return CDT3_OK;
}

static void u32v_free(cdt3_ctx *ctx, core_u32v *v) {
  core_free(ctx, v->a);
  v->a = NULL;
  v->n = v->cap = 0;
}

/* Small ascending insertion sort with duplicates removed; returns the new length. */
static uint32_t sort_unique(uint32_t *a, uint32_t n) {
  for (uint32_t i = 1; i < n; i++) {
    uint32_t x = a[i], j = i;
    while (j > 0 && a[j - 1] > x) a[j] = a[j - 1], j--;
    a[j] = x;
  }
  uint32_t m = 0;
  for (uint32_t i = 0; i < n; i++)
    if (m == 0 || a[m - 1] != a[i]) a[m++] = a[i];
  return m;
}

static cdt3_status build_facets(plc_prep *pp, const raw_segs *rs, const uint8_t *line_facet,
                                const uint8_t *removed, const uint32_t *group) {
  cdt3_ctx *ctx = pp->ctx;
  const cdt3_plc *plc = pp->plc;
  uint32_t nin = plc->nfacets;
  cdt3_status st = CDT3_OK;
  pp->in_fct = core_malloc(ctx, (nin ? nin : 1) * sizeof(uint32_t));
  if (!pp->in_fct) return CDT3_ELIMIT;
  uint32_t nf = 0;
  for (uint32_t f = 0; f < nin; f++) {
    if (line_facet[f])
      pp->in_fct[f] = PLC_NONE;
    else if (group[f] == f)
      pp->in_fct[f] = nf++;
    else
      pp->in_fct[f] = pp->in_fct[group[f]]; /* roots are the lowest members */
  }
  pp->nfacets = nf;
  size_t n1 = (size_t)nf + 1;
  pp->fct_in_start = core_calloc(ctx, n1, sizeof(uint32_t));
  pp->fct_in = core_malloc(ctx, (nin ? nin : 1) * sizeof(uint32_t));
  pp->fct_marker = core_malloc(ctx, n1 * sizeof(int32_t));
  pp->fct_line = core_malloc(ctx, n1 * sizeof(uint32_t));
  pp->fct_hole = core_calloc(ctx, n1, sizeof(uint32_t));
  pp->hole_xyz = core_malloc(ctx, (plc->nfholes ? plc->nfholes : 1) * 3 * sizeof(double));
  if (!pp->fct_in_start || !pp->fct_in || !pp->fct_marker || !pp->fct_line || !pp->fct_hole ||
      !pp->hole_xyz)
    return CDT3_ELIMIT;
  for (uint32_t f = 0; f < nin; f++)
    if (pp->in_fct[f] != PLC_NONE) pp->fct_in_start[pp->in_fct[f] + 1]++;
  for (uint32_t m = 0; m < nf; m++) pp->fct_in_start[m + 1] += pp->fct_in_start[m];
  {
    uint32_t *fill = core_malloc(ctx, n1 * sizeof(uint32_t));
    if (!fill) return CDT3_ELIMIT;
    memcpy(fill, pp->fct_in_start, n1 * sizeof(uint32_t));
    for (uint32_t f = 0; f < nin; f++)
      if (pp->in_fct[f] != PLC_NONE) pp->fct_in[fill[pp->in_fct[f]]++] = f;
    core_free(ctx, fill);
  }
  /* Remaining segments of each merged group (CSR over merged facets). */
  uint32_t *gseg_start = core_calloc(ctx, n1, sizeof(uint32_t));
  uint32_t *last = core_malloc(ctx, n1 * sizeof(uint32_t));
  core_u32v gseg = {0};
  loop_ws w;
  memset(&w, 0, sizeof w);
  w.loc = core_malloc(ctx, (pp->npoints ? pp->npoints : 1) * sizeof(uint32_t));
  poly_out o;
  memset(&o, 0, sizeof o);
  if (!gseg_start || !last || !w.loc) st = CDT3_ELIMIT;
  for (uint32_t i = 0; !st && i < pp->npoints; i++) w.loc[i] = PLC_NONE;
  for (uint32_t m = 0; !st && m < n1; m++) last[m] = PLC_NONE;
  for (int pass = 0; !st && pass < 2; pass++) {
    for (uint32_t s = 0; !st && s < rs->n; s++) {
      if (removed[s]) continue;
      for (uint32_t k = rs->in_start[s]; k < rs->in_start[s + 1]; k++) {
        uint32_t m = pp->in_fct[rs->in[k]];
        if (pp->fct_in_start[m + 1] - pp->fct_in_start[m] < 2 || last[m] == s) continue;
        last[m] = s;
        if (pass == 0)
          gseg_start[m + 1]++;
        else
          gseg.a[gseg_start[m]++] = s;
      }
    }
    if (pass == 0) {
      for (uint32_t m = 0; m < nf; m++) gseg_start[m + 1] += gseg_start[m];
      gseg.n = gseg_start[nf];
      gseg.a = core_malloc(ctx, (gseg.n ? gseg.n : 1) * sizeof(uint32_t));
      if (!gseg.a) st = CDT3_ELIMIT;
      for (uint32_t m = 0; m < n1; m++) last[m] = PLC_NONE;
    } else {
      for (uint32_t m = nf; m > 0; m--) gseg_start[m] = gseg_start[m - 1];
      gseg_start[0] = 0;
    }
  }
  if (!st && (core_u32v_push(ctx, &o.fct_poly, 0) || core_u32v_push(ctx, &o.poly_vert, 0))) st = CDT3_ELIMIT;
  uint32_t nholes = 0;
  for (uint32_t m = 0; !st && m < nf; m++) {
    const uint32_t *mem = pp->fct_in + pp->fct_in_start[m];
    uint32_t nmem = pp->fct_in_start[m + 1] - pp->fct_in_start[m];
    pp->fct_marker[m] = plc->facet_marker[mem[0]];
    pp->fct_line[m] = plc->facet_line[mem[0]];
    if (nmem == 1) {
      uint32_t f = mem[0];
      for (uint32_t p = plc->facet_poly[f]; !st && p < plc->facet_poly[f + 1]; p++) {
        for (uint32_t i = 0; !st && i < plc_poly_nverts(plc, p); i++)
          st = core_u32v_push(ctx, &o.vert, pp->rep[plc_poly_verts(plc, p)[i]]);
        if (!st) st = core_u32v_push(ctx, &o.poly_vert, (uint32_t)o.vert.n);
      }
    } else {
      st = group_polygons(pp, rs, mem, nmem, gseg.a + gseg_start[m],
                          gseg_start[m + 1] - gseg_start[m], &w, &o);
    }
    for (uint32_t k = 0; !st && k < nmem; k++) {
      uint32_t f = mem[k], h0 = plc->facet_hole[f], h1 = plc->facet_hole[f + 1];
      if (h1 == h0) continue;
      memcpy(pp->hole_xyz + 3 * (size_t)nholes, plc->fhole_xyz + 3 * (size_t)h0,
             3 * sizeof(double) * (h1 - h0));
      nholes += h1 - h0;
    }
    pp->fct_hole[m + 1] = nholes;
    if (!st) st = core_u32v_push(ctx, &o.fct_poly, (uint32_t)(o.poly_vert.n - 1));
  }
  core_free(ctx, gseg_start);
  core_free(ctx, last);
  u32v_free(ctx, &gseg);
  core_free(ctx, w.loc);
  core_u32v *wv[] = {&w.glob, &w.eu, &w.ev, &w.adj_start, &w.adj, &w.ptr, &w.pos, &w.pv, &w.pe, &w.used};
  for (size_t i = 0; i < sizeof wv / sizeof wv[0]; i++) u32v_free(ctx, wv[i]);
  if (st) {
    u32v_free(ctx, &o.fct_poly);
    u32v_free(ctx, &o.poly_vert);
    u32v_free(ctx, &o.vert);
    return st;
  }
  pp->fct_poly = o.fct_poly.a;
  pp->poly_vert = o.poly_vert.a;
  pp->vert = o.vert.a ? o.vert.a : core_malloc(ctx, sizeof(uint32_t));
  pp->npolys = (uint32_t)o.poly_vert.n - 1;
  pp->nverts = (uint32_t)o.vert.n;
  return pp->vert ? CDT3_OK : CDT3_ELIMIT;
}

/* Final segments (those not removed) with their merged facets, and the
 * segments of each merged facet. */
static cdt3_status build_segments(plc_prep *pp, const raw_segs *rs, const uint8_t *removed) {
  cdt3_ctx *ctx = pp->ctx;
  uint32_t n = 0;
  for (uint32_t s = 0; s < rs->n; s++) n += !removed[s];
  pp->nsegs = n;
  size_t n1 = (size_t)n + 1;
  pp->seg = core_malloc(ctx, 2 * n1 * sizeof(uint32_t));
  pp->seg_marker = core_malloc(ctx, n1 * sizeof(int32_t));
  pp->seg_line = core_malloc(ctx, n1 * sizeof(uint32_t));
  pp->seg_flags = core_malloc(ctx, n1);
  pp->seg_fct_start = core_malloc(ctx, n1 * sizeof(uint32_t));
  pp->seg_fct = core_malloc(ctx, ((size_t)rs->in_start[rs->n] + 1) * sizeof(uint32_t));
  pp->fct_seg_start = core_calloc(ctx, (size_t)pp->nfacets + 1, sizeof(uint32_t));
  if (!pp->seg || !pp->seg_marker || !pp->seg_line || !pp->seg_flags || !pp->seg_fct_start ||
      !pp->seg_fct || !pp->fct_seg_start)
    return CDT3_ELIMIT;
  uint32_t t = 0, j = 0;
  for (uint32_t s = 0; s < rs->n; s++) {
    if (removed[s]) continue;
    pp->seg[2 * (size_t)t] = rs->ab[2 * (size_t)s];
    pp->seg[2 * (size_t)t + 1] = rs->ab[2 * (size_t)s + 1];
    pp->seg_marker[t] = rs->marker[s];
    pp->seg_line[t] = rs->line[s];
    pp->seg_flags[t] = rs->flags[s];
    pp->seg_fct_start[t] = j;
    uint32_t j0 = j;
    for (uint32_t k = rs->in_start[s]; k < rs->in_start[s + 1]; k++)
      pp->seg_fct[j++] = pp->in_fct[rs->in[k]];
    j = j0 + sort_unique(pp->seg_fct + j0, j - j0);
    for (uint32_t k = j0; k < j; k++) pp->fct_seg_start[pp->seg_fct[k] + 1]++;
    t++;
  }
  pp->seg_fct_start[n] = j;
  for (uint32_t m = 0; m < pp->nfacets; m++) pp->fct_seg_start[m + 1] += pp->fct_seg_start[m];
  pp->fct_seg = core_malloc(ctx, ((size_t)j + 1) * sizeof(uint32_t));
  uint32_t *fill = core_malloc(ctx, ((size_t)pp->nfacets + 1) * sizeof(uint32_t));
  if (!pp->fct_seg || !fill) {
    core_free(ctx, fill);
    return CDT3_ELIMIT;
  }
  memcpy(fill, pp->fct_seg_start, ((size_t)pp->nfacets + 1) * sizeof(uint32_t));
  for (uint32_t s = 0; s < n; s++)
    for (uint32_t k = pp->seg_fct_start[s]; k < pp->seg_fct_start[s + 1]; k++)
      pp->fct_seg[fill[pp->seg_fct[k]]++] = s;
  core_free(ctx, fill);
  return CDT3_OK;
}

cdt3_status plc_prep_build(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt,
                           plc_prep **out) {
  return plc_prep_build_keep(ctx, plc, opt, NULL, out);
}

cdt3_status plc_prep_build_keep(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt,
                                const uint8_t *keep_in, plc_prep **out) {
  *out = NULL;
  cdt3_options defopt;
  if (!opt) {
    cdt3_options_default(&defopt);
    opt = &defopt;
  }
  plc_prep *pp = core_calloc(ctx, 1, sizeof *pp);
  if (!pp) return CDT3_ELIMIT;
  pp->ctx = ctx;
  pp->plc = plc;
  pp->nfacets_in = plc->nfacets;
  raw_segs rs;
  memset(&rs, 0, sizeof rs);
  uint8_t *line_facet = NULL, *removed = NULL, *keep = NULL;
  uint32_t *stamp = NULL, *group = NULL;
  cdt3_status st = plc_point_reps(plc, &pp->rep, &pp->ndup);
  pp->npoints = plc->npoints;
  pp->nunique = plc->npoints - pp->ndup;
  if (!st) st = check_facets_in(plc);
  if (!st) {
    stamp = core_calloc(ctx, pp->npoints ? pp->npoints : 1, sizeof(uint32_t));
    line_facet = core_malloc(ctx, plc->nfacets ? plc->nfacets : 1);
    group = core_malloc(ctx, (plc->nfacets ? plc->nfacets : 1) * sizeof(uint32_t));
    if (!stamp || !line_facet || !group) st = CDT3_ELIMIT;
  }
  /* From here on every phase sees the collapsed PLC: same points and ids,
   * polygons and segments over representatives only. */
  if (!st && needs_collapse(plc, pp->rep, stamp)) {
    st = plc_collapse(plc, pp->rep, &pp->own_plc);
    if (!st) pp->plc = plc = pp->own_plc;
  }
  /* A point exactly inside a segment becomes a vertex of it (same points,
   * facet ids and representatives): segments then meet only at vertices. */
  if (!st) {
    cdt3_plc *split = NULL;
    st = plc_split_segments(plc, pp->rep, &split);
    if (!st && split) {
      cdt3_plc_free(pp->own_plc);
      pp->plc = plc = pp->own_plc = split;
    }
  }
  if (!st) st = check_polygons(pp);
  for (uint32_t f = 0; !st && f < plc->nfacets; f++) {
    line_facet[f] = (uint8_t)is_line_facet(plc, f);
    int gone = plc_facet_npolys(plc, f) == 0;
    pp->nline_facets += line_facet[f] && !gone;
    pp->nfacets_dropped += gone;
  }
  if (!st) st = derive_segments(pp, line_facet, &rs);
  if (!st) {
    pp->nsegs_derived = rs.n;
    removed = core_calloc(ctx, rs.n ? rs.n : 1, 1);
    keep = core_calloc(ctx, plc->nfacets ? plc->nfacets : 1, 1);
    pp->unsafe = core_calloc(ctx, plc->nfacets ? plc->nfacets : 1, 1);
    if (!removed || !keep || !pp->unsafe) st = CDT3_ELIMIT;
    if (!st && keep_in) memcpy(keep, keep_in, plc->nfacets);
  }
  /* Merge, audit the groups exactly, and merge again without the unsafe
   * facets until the audit finds nothing new (each round keeps at least one
   * more facet apart, so this ends). */
  for (;;) {
    if (st) break;
    st = plc_merge_decide(pp, opt, rs.n, rs.ab, rs.flags, rs.in_start, rs.in, keep, removed, group);
    if (st || !pp->segs_removed) break;
    uint32_t nnew = 0;
    st = plc_merge_audit(pp, rs.n, rs.ab, removed, rs.in_start, rs.in, group, keep, &nnew);
    if (st || !nnew) break;
    pp->merge_unsafe += nnew;
    memset(removed, 0, rs.n ? rs.n : 1);
  }
  if (!st) st = build_facets(pp, &rs, line_facet, removed, group);
  if (!st) st = build_segments(pp, &rs, removed);
#if CDT3_CHECKS
  if (!st) st = plc_check_merged_unused(pp);
#endif
  core_free(ctx, stamp);
  core_free(ctx, line_facet);
  core_free(ctx, group);
  core_free(ctx, removed);
  core_free(ctx, keep);
  raw_free(ctx, &rs);
  if (st) {
    plc_prep_free(pp);
    return st;
  }
  uint32_t groups = 0;
  for (uint32_t m = 0; m < pp->nfacets; m++) {
    uint32_t k = pp->fct_in_start[m + 1] - pp->fct_in_start[m];
    if (k > 1) groups++, pp->facets_grouped += k;
  }
  core_event_add(ctx, "plc.segments", pp->nsegs);
  if (pp->segs_removed) {
    core_event_add(ctx, "plc.segments_removed", pp->segs_removed);
    core_event_add(ctx, "plc.facets_merged_groups", groups);
    core_event_set(ctx, "plc.merge_max_dev_e15", (uint64_t)llround(pp->merge_max_dev * 1e15));
  }
  if (pp->segs_removed_angle) {
    core_event_add(ctx, "plc.segments_removed_angle", pp->segs_removed_angle);
    core_event_set(ctx, "plc.merge_angle_max_dev_e9", (uint64_t)llround(pp->merge_max_angle * 1e9));
  }
  if (pp->merge_refused) core_event_add(ctx, "plc.merge_group_refused", pp->merge_refused);
  if (pp->merge_unsafe) core_event_add(ctx, "plc.merge_unsafe_facets", pp->merge_unsafe);
  if (pp->merge_thin) core_event_add(ctx, "plc.merge_thin_facets", pp->merge_thin);
  *out = pp;
  return CDT3_OK;
}
