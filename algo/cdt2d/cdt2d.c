/* cdt2d.c -- constrained Delaunay triangulation of a projected facet:
 * Bowyer-Watson point insertion that never crosses a constraint, segment
 * insertion by cavity retriangulation (the two pseudo-polygons on either side
 * of the segment), region marking by flood fill. Every geometric decision is
 * an exact orient2d/incircle on projected input coordinates. */
#include "cdt2d.h"
#include "predicates.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NONE PLC_NONE

static inline uint32_t nxt(uint32_t c) { return c % 3 == 2 ? c - 2 : c + 1; }
static inline uint32_t prv(uint32_t c) { return c % 3 == 0 ? c + 2 : c - 1; }

/* ------------------------------------------------------------ scratch */

typedef struct half {
  uint32_t lo, hi, corner, flag; /* flag: 1 = on the old side (outer), 2 = constrained */
} half;

/* Per-operation scratch, kept with the CDT between calls. */
struct fct_ws {
  cdt3_ctx *ctx;
  core_u32v cav, bnd_u, bnd_v, bnd_out, bnd_flag, newt, left, right, stack;
  half *h;
  size_t nh, caph;
  uint32_t fail_u, fail_v; /* bw_insert's CDT3_EFAIL: the boundary edge q does not see strictly */
};

fct_ws *fct_ws_new(cdt3_ctx *ctx) {
  fct_ws *w = core_calloc(ctx, 1, sizeof *w);
  if (w) w->ctx = ctx;
  return w;
}

void fct_ws_free(fct_ws *w) {
  if (!w) return;
  core_u32v *v[] = {&w->cav, &w->bnd_u, &w->bnd_v, &w->bnd_out, &w->bnd_flag,
                    &w->newt, &w->left, &w->right, &w->stack};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) core_free(w->ctx, v[i]->a);
  core_free(w->ctx, w->h);
  core_free(w->ctx, w);
}

/* The scratch, allocated on first use. */
static fct_ws *ws_of(fct_cdt *c) {
  if (!c->ws) {
    c->ws = fct_ws_new(c->ctx);
    c->ws_owned = 1;
  }
  return c->ws;
}

/* ------------------------------------------------------------ naming */

const char *fct_name(const plc_prep *pp, uint32_t f, char *buf, size_t n) {
  const cdt3_plc *plc = pp->plc;
  char w[300];
  uint32_t in = pp->fct_in[pp->fct_in_start[f]];
  snprintf(buf, n, "%s: facet %u", plc_where(plc, pp->fct_line[f], w, sizeof w),
           in + (uint32_t)plc->firstnumber);
  return buf;
}

/* "point 7" for an input representative, "Steiner point 123" otherwise. */
static const char *vname(const fct_cdt *c, uint32_t lv, char *buf, size_t n) {
  uint32_t g = c->glob[lv], base = (uint32_t)c->pp->plc->firstnumber;
  if (g < c->pp->npoints)
    snprintf(buf, n, "point %u", g + base);
  else
    snprintf(buf, n, "Steiner point %u", g + base);
  return buf;
}

static cdt3_status fold(fct_cdt *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static cdt3_status fold(fct_cdt *c, const char *fmt, ...) {
  char nm[400], what[480];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  /* With input points only, the fold is the input's: the warped facet is no
   * simple polygon in its plane (an invalid PLC, exit 3). With Steiner
   * points, it may be this mesher's doing (exit 1). */
  int steiner = 0;
  for (uint32_t v = 0; v < c->nv && !steiner; v++)
    steiner = c->glob[v] != PLC_NONE && c->glob[v] >= c->pp->npoints;
  return core_error(c->ctx, steiner ? CDT3_EFAIL : CDT3_EINPUT,
                    steiner ? "%s folds when projected on its plane: %s"
                            : "%s folds when projected on its plane (no simple polygon there): %s",
                    fct_name(c->pp, c->facet, nm, sizeof nm), what);
}

/* ------------------------------------------------------------ vertices */

static size_t hslot(uint32_t g, size_t cap) { return (size_t)((g * 2654435761u) & (cap - 1)); }

static cdt3_status hash_put(fct_cdt *c, uint32_t g, uint32_t lv) {
  if (2 * (c->hn + 1) > c->hcap) {
    size_t ncap = c->hcap ? 2 * c->hcap : 16;
    uint32_t *k = core_malloc(c->ctx, ncap * sizeof(uint32_t));
    uint32_t *v = core_malloc(c->ctx, ncap * sizeof(uint32_t));
    if (!k || !v) {
      core_free(c->ctx, k);
      core_free(c->ctx, v);
      return CDT3_ELIMIT;
    }
    for (size_t i = 0; i < ncap; i++) k[i] = NONE;
    for (size_t i = 0; i < c->hcap; i++)
      if (c->hkey[i] != NONE) {
        size_t s = hslot(c->hkey[i], ncap);
        while (k[s] != NONE) s = (s + 1) & (ncap - 1);
        k[s] = c->hkey[i], v[s] = c->hval[i];
      }
    core_free(c->ctx, c->hkey);
    core_free(c->ctx, c->hval);
    c->hkey = k, c->hval = v, c->hcap = ncap;
  }
  size_t s = hslot(g, c->hcap);
  while (c->hkey[s] != NONE) s = (s + 1) & (c->hcap - 1);
  c->hkey[s] = g, c->hval[s] = lv;
  c->hn++;
  return CDT3_OK;
}

uint32_t fct_cdt_local(const fct_cdt *c, uint32_t g) {
  if (!c->hcap) return NONE;
  size_t s = hslot(g, c->hcap);
  while (c->hkey[s] != NONE) {
    if (c->hkey[s] == g) return c->hval[s];
    s = (s + 1) & (c->hcap - 1);
  }
  return NONE;
}

/* Adds a vertex with 2D coordinates (u, v) and 3D coordinates p (NULL: 0);
 * global id g (NONE for the enclosing triangle's corners). */
static cdt3_status vert_add(fct_cdt *c, uint32_t g, double u, double v, const double *p, uint32_t *lv) {
  size_t need = (size_t)c->nv + 1;
  if (need > c->cap_v) {
    size_t c1 = c->cap_v, c2 = c->cap_v, c3 = c->cap_v, c4 = c->cap_v;
    if (core_grow(c->ctx, (void **)&c->glob, &c1, need, sizeof(uint32_t)) ||
        core_grow(c->ctx, (void **)&c->uv, &c2, need, 2 * sizeof(double)) ||
        core_grow(c->ctx, (void **)&c->vcorner, &c3, need, sizeof(uint32_t)) ||
        core_grow(c->ctx, (void **)&c->xyz, &c4, need, 3 * sizeof(double)))
      return CDT3_ELIMIT;
    c->cap_v = c1;
  }
  uint32_t id = c->nv++;
  c->glob[id] = g;
  c->uv[2 * (size_t)id] = u;
  c->uv[2 * (size_t)id + 1] = v;
  for (int k = 0; k < 3; k++) c->xyz[3 * (size_t)id + k] = p ? p[k] : 0.0;
  c->vcorner[id] = NONE;
  if (g != NONE && hash_put(c, g, id)) return CDT3_ELIMIT;
  *lv = id;
  return CDT3_OK;
}

#define UV(c, v) ((c)->uv + 2 * (size_t)(v))
#define XYZ(c, v) ((c)->xyz + 3 * (size_t)(v))

/* The tie-break rank of local vertex v (see the file comment of cdt2d.h). */
static uint32_t vrank(const fct_cdt *c, uint32_t v) {
  uint32_t g = c->glob[v];
  return c->pp->rank && g < c->pp->npoints ? c->pp->rank[g] : g;
}

/* Is q inside the circumcircle of the counterclockwise triangle abc (local
 * ids)? +1 / -1, as the 3D tetrahedralization decides it (cdt2d.h): the
 * in-plane circle of the 3D points when the four are exactly coplanar, else
 * the projected one; on the circle, the symbolic perturbation of the ranks:
 * the highest-ranked of the four is lifted, so q is outside when it is q,
 * inside when it is a corner that q's side of the opposite edge favours
 * (q on that corner's side of the line through the other two). A frame
 * corner never ties: it decides by the projection alone (0: outside). */
int fct_cdt_incircle(const fct_cdt *c, uint32_t a, uint32_t b, uint32_t cc, uint32_t q) {
  const uint32_t v[3] = {a, b, cc};
  int frame = c->glob[a] == NONE || c->glob[b] == NONE || c->glob[cc] == NONE || c->glob[q] == NONE;
  int r;
  if (!frame && pred_orient3d(XYZ(c, a), XYZ(c, b), XYZ(c, cc), XYZ(c, q)) == 0)
    r = pred_incircle3d(NULL, XYZ(c, a), XYZ(c, b), XYZ(c, cc), XYZ(c, q));
  else
    r = pred_incircle(UV(c, a), UV(c, b), UV(c, cc), UV(c, q));
  if (r || frame) return r > 0 ? 1 : -1;
  int h = -1;
  uint32_t best = vrank(c, q);
  for (int i = 0; i < 3; i++)
    if (vrank(c, v[i]) > best) best = vrank(c, v[i]), h = i;
  if (h < 0) return -1;
  /* q replaces corner h: positive when q is on h's side of the other edge */
  const double *w[3] = {UV(c, a), UV(c, b), UV(c, cc)};
  w[h] = UV(c, q);
  return pred_orient2d(w[0], w[1], w[2]) > 0 ? 1 : -1;
}

/* ------------------------------------------------------------ triangles */

static cdt3_status tri_alloc(fct_cdt *c, uint32_t *t) {
  if (c->free_head != NONE) {
    *t = c->free_head;
    c->free_head = c->tn[3 * (size_t)*t];
  } else {
    size_t need = (size_t)c->nt + 1;
    if (need > c->cap_t) {
      size_t c1 = c->cap_t, c2 = c->cap_t, c3 = c->cap_t;
      if (core_grow(c->ctx, (void **)&c->tv, &c1, need, 3 * sizeof(uint32_t)) ||
          core_grow(c->ctx, (void **)&c->tn, &c2, need, 3 * sizeof(uint32_t)) ||
          core_grow(c->ctx, (void **)&c->tf, &c3, need, 1))
        return CDT3_ELIMIT;
      c->cap_t = c1;
    }
    *t = c->nt++;
  }
  c->tf[*t] = 0;
  c->nlive++;
  return CDT3_OK;
}

static void tri_free(fct_cdt *c, uint32_t t) {
  c->tf[t] = FCT_DEAD;
  c->tn[3 * (size_t)t] = c->free_head;
  c->free_head = t;
  c->nlive--;
}

static int half_cmp(const void *pa, const void *pb) {
  const half *a = pa, *b = pb;
  if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
  if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
  return (a->flag & 1) < (b->flag & 1) ? -1 : (a->flag & 1) > (b->flag & 1);
}

static cdt3_status half_push(fct_cdt *c, fct_ws *w, uint32_t u, uint32_t v, uint32_t corner,
                             uint32_t flag) {
  if (w->nh == w->caph && core_grow(c->ctx, (void **)&w->h, &w->caph, w->nh + 1, sizeof(half)))
    return CDT3_ELIMIT;
  half *h = &w->h[w->nh++];
  h->lo = u < v ? u : v;
  h->hi = u < v ? v : u;
  h->corner = corner;
  h->flag = flag;
  return CDT3_OK;
}

/* Links the new triangles w->newt with each other and with the outer side
 * of the boundary edges already in w->h (flag 1; corner NONE = no triangle
 * outside). Each edge must appear exactly twice. A constrained boundary edge
 * (flag 2) stays constrained on the new side. */
static cdt3_status glue(fct_cdt *c, fct_ws *w) {
  for (size_t k = 0; k < w->newt.n; k++) {
    uint32_t t = w->newt.a[k];
    for (uint32_t i = 0; i < 3; i++) {
      uint32_t u = c->tv[3 * t + (i + 1) % 3], v = c->tv[3 * t + (i + 2) % 3];
      if (half_push(c, w, u, v, 3 * t + i, 0)) return CDT3_ELIMIT;
    }
  }
  if (w->nh <= 48) { /* cavities are small: insertion sort */
    for (size_t i = 1; i < w->nh; i++) {
      half x = w->h[i];
      size_t j = i;
      while (j > 0 && half_cmp(&w->h[j - 1], &x) > 0) w->h[j] = w->h[j - 1], j--;
      w->h[j] = x;
    }
  } else {
    qsort(w->h, w->nh, sizeof(half), half_cmp);
  }
  for (size_t k = 0; k < w->nh; k += 2) {
    if (k + 1 >= w->nh || w->h[k].lo != w->h[k + 1].lo || w->h[k].hi != w->h[k + 1].hi ||
        (w->h[k].flag & 1 && w->h[k + 1].flag & 1))
      return core_error(c->ctx, CDT3_EFAIL, "facet triangulation: inconsistent cavity (internal error)");
    half *a = &w->h[k], *b = &w->h[k + 1]; /* a is new (flag bit 0 clear sorts first) */
    c->tn[a->corner] = b->corner;
    if (b->corner != NONE) c->tn[b->corner] = a->corner;
    if (b->flag & 2) c->tf[a->corner / 3] |= (uint8_t)(FCT_CON0 << (a->corner % 3));
  }
  w->nh = 0;
  for (size_t k = 0; k < w->newt.n; k++) {
    uint32_t t = w->newt.a[k];
    for (uint32_t i = 0; i < 3; i++) c->vcorner[c->tv[3 * t + i]] = 3 * t + i;
  }
  if (w->newt.n) c->last = w->newt.a[0];
  return CDT3_OK;
}

/* ------------------------------------------------------------ location */

/* A triangle whose closed region contains p (stochastic visibility walk:
 * terminates with probability 1 even in constrained triangulations). p must
 * lie strictly inside the enclosing triangle. */
static uint32_t locate(fct_cdt *c, const double *p, uint32_t t) {
  for (;;) {
    uint32_t r = (uint32_t)core_rng_below(&c->rng, 3);
    int moved = 0;
    for (uint32_t k = 0; k < 3; k++) {
      uint32_t i = (r + k) % 3;
      uint32_t u = c->tv[3 * t + (i + 1) % 3], v = c->tv[3 * t + (i + 2) % 3];
      if (pred_orient2d(UV(c, u), UV(c, v), p) < 0 && c->tn[3 * t + i] != NONE) {
        t = c->tn[3 * t + i] / 3;
        moved = 1;
        break;
      }
    }
    if (!moved) return t;
  }
}

/* Edge {a, b} (local ids): 1 and the corner opposite it, searching around a. */
static int find_edge_local(const fct_cdt *c, uint32_t a, uint32_t b, uint32_t *corner) {
  uint32_t start = c->vcorner[a], cur = start;
  if (start == NONE) return 0;
  do {
    uint32_t t = cur / 3;
    if (c->tv[3 * t + (cur % 3 + 1) % 3] == b) {
      *corner = 3 * t + (cur % 3 + 2) % 3; /* edge (a, b) is opposite the third corner */
      return 1;
    }
    if (c->tv[3 * t + (cur % 3 + 2) % 3] == b) {
      *corner = 3 * t + (cur % 3 + 1) % 3;
      return 1;
    }
    uint32_t nc = c->tn[3 * t + (cur % 3 + 1) % 3]; /* across edge (w, a): next around a */
    if (nc == NONE) return 0;
    cur = nxt(nc);
  } while (cur != start);
  return 0;
}

int fct_cdt_find_edge(const fct_cdt *c, uint32_t ga, uint32_t gb, uint32_t *corner) {
  uint32_t a = fct_cdt_local(c, ga), b = fct_cdt_local(c, gb);
  if (a == NONE || b == NONE) return 0;
  return find_edge_local(c, a, b, corner);
}

int fct_cdt_is_constrained(const fct_cdt *c, uint32_t ga, uint32_t gb) {
  uint32_t k;
  if (!fct_cdt_find_edge(c, ga, gb, &k)) return 0;
  return (c->tf[k / 3] & (FCT_CON0 << (k % 3))) != 0;
}

static void set_constrained(fct_cdt *c, uint32_t corner) {
  c->tf[corner / 3] |= (uint8_t)(FCT_CON0 << (corner % 3));
  uint32_t o = c->tn[corner];
  if (o != NONE) c->tf[o / 3] |= (uint8_t)(FCT_CON0 << (o % 3));
}

static void clear_constrained(fct_cdt *c, uint32_t corner) {
  c->tf[corner / 3] &= (uint8_t) ~(FCT_CON0 << (corner % 3));
  uint32_t o = c->tn[corner];
  if (o != NONE) c->tf[o / 3] &= (uint8_t) ~(FCT_CON0 << (o % 3));
}

/* ------------------------------------------------------------ Bowyer-Watson */

/* Inserts local vertex q: the cavity grows from the seed triangles (which
 * must contain q or have it strictly in their circumcircle) over
 * unconstrained edges to every triangle whose circumcircle strictly contains
 * q, and is replaced by the fan of q over its boundary. Nothing changes when
 * the fan would hold a triangle that is not counterclockwise. */
static cdt3_status bw_insert(fct_cdt *c, uint32_t q, const uint32_t *seeds, int nseeds) {
  fct_ws *w = ws_of(c);
  if (!w) return CDT3_ELIMIT;
  cdt3_ctx *ctx = c->ctx;
  const double *Q = UV(c, q);
  w->cav.n = w->bnd_u.n = w->bnd_v.n = w->bnd_out.n = w->bnd_flag.n = w->newt.n = 0;
  w->nh = 0;
  for (int k = 0; k < nseeds; k++) {
    if (c->tf[seeds[k]] & FCT_MARK) continue;
    c->tf[seeds[k]] |= FCT_MARK;
    if (core_u32v_push(ctx, &w->cav, seeds[k])) return CDT3_ELIMIT;
  }
  for (size_t k = 0; k < w->cav.n; k++) {
    uint32_t t = w->cav.a[k];
    for (uint32_t i = 0; i < 3; i++) {
      uint32_t o = c->tn[3 * t + i];
      int con = (c->tf[t] & (FCT_CON0 << i)) != 0;
      if (!con && o != NONE) {
        uint32_t n = o / 3;
        if (c->tf[n] & FCT_MARK) continue;
        const uint32_t *v = c->tv + 3 * (size_t)n;
        if (fct_cdt_incircle(c, v[0], v[1], v[2], q) > 0) {
          c->tf[n] |= FCT_MARK;
          if (core_u32v_push(ctx, &w->cav, n)) return CDT3_ELIMIT;
          continue;
        }
      }
      if (core_u32v_push(ctx, &w->bnd_u, c->tv[3 * t + (i + 1) % 3]) ||
          core_u32v_push(ctx, &w->bnd_v, c->tv[3 * t + (i + 2) % 3]) || core_u32v_push(ctx, &w->bnd_out, o) ||
          core_u32v_push(ctx, &w->bnd_flag, (uint32_t)(con ? 2 : 0) | ((c->tf[t] & FCT_IN) ? 4u : 0u)))
        return CDT3_ELIMIT;
    }
  }
  /* A boundary edge seen from inside the cavity again (both sides in it) is
   * impossible: the cavity's triangles were marked before their edges. */
  for (size_t k = 0; k < w->bnd_u.n; k++)
    if (pred_orient2d(UV(c, w->bnd_u.a[k]), UV(c, w->bnd_v.a[k]), Q) <= 0) {
      for (size_t j = 0; j < w->cav.n; j++) c->tf[w->cav.a[j]] &= (uint8_t)~FCT_MARK;
      w->fail_u = w->bnd_u.a[k], w->fail_v = w->bnd_v.a[k];
      return CDT3_EFAIL; /* the caller words the message */
    }
  for (size_t k = 0; k < w->cav.n; k++) tri_free(c, w->cav.a[k]);
  for (size_t k = 0; k < w->bnd_u.n; k++) {
    uint32_t t;
    if (tri_alloc(c, &t)) return CDT3_ELIMIT;
    c->tv[3 * t] = w->bnd_u.a[k];
    c->tv[3 * t + 1] = w->bnd_v.a[k];
    c->tv[3 * t + 2] = q;
    if (w->bnd_flag.a[k] & 4) c->tf[t] |= FCT_IN;
    if (core_u32v_push(ctx, &w->newt, t) ||
        half_push(c, w, w->bnd_u.a[k], w->bnd_v.a[k], w->bnd_out.a[k], 1 | (w->bnd_flag.a[k] & 2)))
      return CDT3_ELIMIT;
  }
  return glue(c, w);
}

/* Inserts local vertex q after locating it. */
static cdt3_status insert_local(fct_cdt *c, uint32_t q) {
  const double *Q = UV(c, q);
  uint32_t t = locate(c, Q, c->last);
  int o[3], zeros = 0;
  for (uint32_t i = 0; i < 3; i++) {
    o[i] = pred_orient2d(UV(c, c->tv[3 * t + (i + 1) % 3]), UV(c, c->tv[3 * t + (i + 2) % 3]), Q);
    zeros += o[i] == 0;
  }
  char n1[64], n2[64];
  if (zeros >= 2) {
    uint32_t i = 0;
    while (o[i] != 0 || o[(i + 1) % 3] != 0) i++; /* q is the corner between edges i, i+1 */
    uint32_t v = c->tv[3 * t + (i + 2) % 3];
    return fold(c, "%s and %s project to one point", vname(c, v, n1, sizeof n1),
                vname(c, q, n2, sizeof n2));
  }
  uint32_t seeds[2] = {t, 0};
  int nseeds = 1;
  uint32_t split = NONE, ea = NONE, eb = NONE;
  for (uint32_t i = 0; i < 3; i++)
    if (o[i] == 0 && (c->tf[t] & (FCT_CON0 << i))) { /* on a constrained edge: split it */
      split = 3 * t + i;
      ea = c->tv[3 * t + (i + 1) % 3];
      eb = c->tv[3 * t + (i + 2) % 3];
      seeds[1] = c->tn[split] / 3;
      nseeds = 2;
      clear_constrained(c, split);
    }
  cdt3_status st = bw_insert(c, q, seeds, nseeds);
  if (st == CDT3_EFAIL)
    return fold(c, "%s cannot be inserted", vname(c, q, n1, sizeof n1));
  if (st) return st;
  if (split != NONE) {
    uint32_t k;
    if (find_edge_local(c, ea, q, &k)) set_constrained(c, k);
    if (find_edge_local(c, q, eb, &k)) set_constrained(c, k);
  }
  return CDT3_OK;
}

/* ------------------------------------------------------------ segments */

/* u is on the ray from a through b (a, b, u collinear). */
static int same_dir(const double *a, const double *b, const double *u) {
  for (int d = 0; d < 2; d++)
    if (a[d] != b[d]) return (b[d] > a[d]) == (u[d] > a[d]) && u[d] != a[d];
  return 0;
}

/* Triangulates the pseudo-polygon left of a->b bounded by chain[lo..hi)
 * (vertices from a to b), appending triangles to w->newt. */
static cdt3_status pseudo_polygon(fct_cdt *c, fct_ws *w, uint32_t a, uint32_t b, const uint32_t *chain,
                                  uint32_t n) {
  cdt3_ctx *ctx = c->ctx;
  w->stack.n = 0;
  if (core_u32v_push(ctx, &w->stack, a) || core_u32v_push(ctx, &w->stack, b) || core_u32v_push(ctx, &w->stack, 0) ||
      core_u32v_push(ctx, &w->stack, n))
    return CDT3_ELIMIT;
  while (w->stack.n) {
    uint32_t hi = w->stack.a[--w->stack.n], lo = w->stack.a[--w->stack.n];
    uint32_t y = w->stack.a[--w->stack.n], x = w->stack.a[--w->stack.n];
    if (lo >= hi) continue;
    uint32_t m = lo;
    for (uint32_t i = lo + 1; i < hi; i++)
      if (fct_cdt_incircle(c, x, y, chain[m], chain[i]) > 0) m = i;
    if (pred_orient2d(UV(c, x), UV(c, y), UV(c, chain[m])) <= 0) return CDT3_EFAIL;
    uint32_t t;
    if (tri_alloc(c, &t)) return CDT3_ELIMIT;
    c->tv[3 * t] = x;
    c->tv[3 * t + 1] = y;
    c->tv[3 * t + 2] = chain[m];
    if (core_u32v_push(ctx, &w->newt, t)) return CDT3_ELIMIT;
    uint32_t cm = chain[m];
    if (core_u32v_push(ctx, &w->stack, x) || core_u32v_push(ctx, &w->stack, cm) || core_u32v_push(ctx, &w->stack, lo) ||
        core_u32v_push(ctx, &w->stack, m) || core_u32v_push(ctx, &w->stack, cm) || core_u32v_push(ctx, &w->stack, y) ||
        core_u32v_push(ctx, &w->stack, m + 1) || core_u32v_push(ctx, &w->stack, hi))
      return CDT3_ELIMIT;
  }
  return CDT3_OK;
}

/* Makes {a, b} (local ids) a constrained edge. */
static cdt3_status insert_segment(fct_cdt *c, uint32_t a, uint32_t b) {
  uint32_t k;
  char n1[64], n2[64], n3[64], n4[64], e1[140], e2[140];
  if (find_edge_local(c, a, b, &k)) {
    set_constrained(c, k);
    return CDT3_OK;
  }
  const double *A = UV(c, a), *B = UV(c, b);
  uint32_t start = c->vcorner[a], cur = start, t = NONE, ci = 0;
  do {
    uint32_t tt = cur / 3, i = cur % 3;
    uint32_t u = c->tv[3 * tt + (i + 1) % 3], wv = c->tv[3 * tt + (i + 2) % 3];
    int o1 = pred_orient2d(A, UV(c, u), B), o2 = pred_orient2d(A, UV(c, wv), B);
    if (o1 == 0 && same_dir(A, B, UV(c, u)))
      return fold(c, "%s falls on segment %s-%s", vname(c, u, n1, sizeof n1),
                  vname(c, a, n2, sizeof n2), vname(c, b, n3, sizeof n3));
    if (o1 > 0 && o2 < 0) {
      t = tt, ci = i;
      break;
    }
    uint32_t nc = c->tn[3 * tt + (i + 1) % 3];
    if (nc == NONE) break;
    cur = nxt(nc);
  } while (cur != start);
  if (t == NONE)
    return core_error(c->ctx, CDT3_EFAIL, "facet triangulation: no way out of a vertex (internal error)");
  fct_ws *w = ws_of(c);
  if (!w) return CDT3_ELIMIT;
  cdt3_ctx *ctx = c->ctx;
  w->cav.n = w->left.n = w->right.n = w->newt.n = 0;
  w->nh = 0;
  uint32_t u = c->tv[3 * t + (ci + 1) % 3], wl = c->tv[3 * t + (ci + 2) % 3];
  if (core_u32v_push(ctx, &w->left, wl) || core_u32v_push(ctx, &w->right, u)) return CDT3_ELIMIT;
  for (;;) {
    if (c->tf[t] & (FCT_CON0 << ci)) {
      for (size_t j = 0; j < w->cav.n; j++) c->tf[w->cav.a[j]] &= (uint8_t)~FCT_MARK;
      snprintf(e1, sizeof e1, "%s-%s", vname(c, a, n1, sizeof n1), vname(c, b, n2, sizeof n2));
      snprintf(e2, sizeof e2, "%s-%s", vname(c, u, n3, sizeof n3), vname(c, wl, n4, sizeof n4));
      return fold(c, "segments %s and %s cross", e1, e2);
    }
    c->tf[t] |= FCT_MARK;
    if (core_u32v_push(ctx, &w->cav, t)) return CDT3_ELIMIT;
    uint32_t nc = c->tn[3 * t + ci], t2 = nc / 3, x = c->tv[nc];
    if (x == b) {
      c->tf[t2] |= FCT_MARK;
      if (core_u32v_push(ctx, &w->cav, t2)) return CDT3_ELIMIT;
      break;
    }
    int s = pred_orient2d(A, B, UV(c, x));
    if (s == 0) {
      for (size_t j = 0; j < w->cav.n; j++) c->tf[w->cav.a[j]] &= (uint8_t)~FCT_MARK;
      return fold(c, "%s falls on segment %s-%s", vname(c, x, n1, sizeof n1),
                  vname(c, a, n2, sizeof n2), vname(c, b, n3, sizeof n3));
    }
    if (s > 0) {
      if (core_u32v_push(ctx, &w->left, x)) return CDT3_ELIMIT;
      wl = x;
      t = t2, ci = nxt(nc) % 3;
    } else {
      if (core_u32v_push(ctx, &w->right, x)) return CDT3_ELIMIT;
      u = x;
      t = t2, ci = prv(nc) % 3;
    }
  }
  /* Boundary of the crossed triangles, then replace them. */
  for (size_t k2 = 0; k2 < w->cav.n; k2++) {
    uint32_t tt = w->cav.a[k2];
    for (uint32_t i = 0; i < 3; i++) {
      uint32_t o = c->tn[3 * tt + i];
      if (o != NONE && (c->tf[o / 3] & FCT_MARK)) continue;
      uint32_t con = (c->tf[tt] & (FCT_CON0 << i)) ? 2 : 0;
      if (half_push(c, w, c->tv[3 * tt + (i + 1) % 3], c->tv[3 * tt + (i + 2) % 3], o, 1 | con))
        return CDT3_ELIMIT;
    }
  }
  for (size_t k2 = 0; k2 < w->cav.n; k2++) tri_free(c, w->cav.a[k2]);
  /* Right chain reversed: the right pseudo-polygon is left of b->a. */
  for (size_t i = 0, j = w->right.n - 1; i < j; i++, j--) {
    uint32_t tmp = w->right.a[i];
    w->right.a[i] = w->right.a[j], w->right.a[j] = tmp;
  }
  cdt3_status st = pseudo_polygon(c, w, a, b, w->left.a, (uint32_t)w->left.n);
  if (!st) st = pseudo_polygon(c, w, b, a, w->right.a, (uint32_t)w->right.n);
  if (st == CDT3_EFAIL)
    return core_error(c->ctx, CDT3_EFAIL, "facet triangulation: bad pseudo-polygon (internal error)");
  if (st || (st = glue(c, w))) return st;
  if (!find_edge_local(c, a, b, &k))
    return core_error(c->ctx, CDT3_EFAIL, "facet triangulation: segment not recovered (internal error)");
  set_constrained(c, k);
  return CDT3_OK;
}

/* ------------------------------------------------------------ region */

static cdt3_status flood(fct_cdt *c, uint32_t t0, int set_in) {
  fct_ws *w = ws_of(c);
  if (!w) return CDT3_ELIMIT;
  w->stack.n = 0;
  if (core_u32v_push(c->ctx, &w->stack, t0)) return CDT3_ELIMIT;
  c->tf[t0] |= FCT_MARK;
  while (w->stack.n) {
    uint32_t t = w->stack.a[--w->stack.n];
    if (set_in)
      c->tf[t] |= FCT_IN;
    else
      c->tf[t] &= (uint8_t)~FCT_IN;
    for (uint32_t i = 0; i < 3; i++) {
      uint32_t o = c->tn[3 * t + i];
      if (o == NONE || (c->tf[t] & (FCT_CON0 << i)) || (c->tf[o / 3] & FCT_MARK)) continue;
      c->tf[o / 3] |= FCT_MARK;
      if (core_u32v_push(c->ctx, &w->stack, o / 3)) return CDT3_ELIMIT;
    }
  }
  return CDT3_OK;
}

static void unmark_all(fct_cdt *c) {
  for (uint32_t t = 0; t < c->nt; t++) c->tf[t] &= (uint8_t)~FCT_MARK;
}

/* p strictly inside the enclosing triangle. */
static int inside_frame(const fct_cdt *c, const double *p) {
  return pred_orient2d(UV(c, 0), UV(c, 1), p) > 0 && pred_orient2d(UV(c, 1), UV(c, 2), p) > 0 &&
         pred_orient2d(UV(c, 2), UV(c, 0), p) > 0;
}

static cdt3_status mark_region(fct_cdt *c) {
  cdt3_status st = flood(c, c->vcorner[0] / 3, 0);
  for (uint32_t t = 0; !st && t < c->nt; t++)
    if (!(c->tf[t] & (FCT_DEAD | FCT_MARK))) c->tf[t] |= FCT_IN;
  unmark_all(c);
  for (uint32_t h = 0; !st && h < c->nholes; h++) {
    const double *x = c->holes + 3 * (size_t)h;
    double p[2] = {x[c->ku], x[c->kv]};
    if (!inside_frame(c, p)) continue;
    uint32_t t = locate(c, p, c->last);
    if (c->tf[t] & FCT_IN) st = flood(c, t, 0);
    unmark_all(c);
  }
  return st;
}

/* ------------------------------------------------------------ build */

void fct_cdt_free(fct_cdt *c) {
  if (!c) return;
  cdt3_ctx *ctx = c->ctx;
  if (c->ws_owned) fct_ws_free(c->ws);
  void *a[] = {c->glob, c->uv, c->xyz, c->vcorner, c->tv, c->tn, c->tf, c->hkey, c->hval};
  for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) core_free(ctx, a[i]);
  core_free(ctx, c);
}

/* Where a CDT's facet comes from: polygons (CSR offsets poff[0..npolys]
 * into verts, mapped through rep when it is not NULL), constraint edges
 * (pairs of global ids: edge k is epairs[2 eidx[k]..], or epairs[2k..] when
 * eidx is NULL), hole points. */
typedef struct fsrc {
  uint32_t npolys;
  const uint32_t *poff, *verts, *rep;
  uint32_t nedges;
  const uint32_t *eidx, *epairs;
  uint32_t nholes;
  const double *holes;
} fsrc;

static uint32_t src_v(const fsrc *s, uint32_t k) { return s->rep ? s->rep[s->verts[k]] : s->verts[k]; }

/* Facet normal: sum of the polygons' Newell normals (relative to each
 * polygon's first vertex), each signed to agree with the largest. */
static void facet_normal(const double *xyz, const fsrc *src, double out[3]) {
  double ref[3] = {0, 0, 0}, best = -1;
  out[0] = out[1] = out[2] = 0;
  for (int pass = 0; pass < 2; pass++)
    for (uint32_t p = 0; p < src->npolys; p++) {
      uint32_t k0 = src->poff[p], n = src->poff[p + 1] - k0;
      if (n < 3) continue;
      double nn[3] = {0, 0, 0};
      const double *o = xyz + 3 * (size_t)src_v(src, k0);
      for (uint32_t i = 0; i < n; i++) {
        const double *a = xyz + 3 * (size_t)src_v(src, k0 + i), *b = xyz + 3 * (size_t)src_v(src, k0 + (i + 1) % n);
        double x[3] = {a[0] - o[0], a[1] - o[1], a[2] - o[2]};
        double y[3] = {b[0] - o[0], b[1] - o[1], b[2] - o[2]};
        nn[0] += x[1] * y[2] - x[2] * y[1];
        nn[1] += x[2] * y[0] - x[0] * y[2];
        nn[2] += x[0] * y[1] - x[1] * y[0];
      }
      double l = nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2];
      if (pass == 0) {
        if (l > best) best = l, memcpy(ref, nn, sizeof ref);
      } else {
        double sg = nn[0] * ref[0] + nn[1] * ref[1] + nn[2] * ref[2] < 0 ? -1 : 1;
        for (int d = 0; d < 3; d++) out[d] += sg * nn[d];
      }
    }
}

/* Morton key of a point in [0,1)^2 quantised to 16 bits per axis. */
static uint32_t morton(double x, double y) {
  uint32_t a = (uint32_t)(x * 65535.0), b = (uint32_t)(y * 65535.0), k = 0;
  for (int i = 0; i < 16; i++) k |= ((a >> i) & 1u) << (2 * i) | ((b >> i) & 1u) << (2 * i + 1);
  return k;
}

typedef struct mkey {
  uint32_t key, v;
} mkey;

static int mkey_cmp(const void *pa, const void *pb) {
  const mkey *a = pa, *b = pb;
  if (a->key != b->key) return a->key < b->key ? -1 : 1;
  return a->v < b->v ? -1 : a->v > b->v;
}

static cdt3_status mark_union(fct_cdt *c);

/* Builds the CDT of src; f names the facet in messages; region: enclosed by
 * the polygons minus the hole areas, or (union) the union of f's members. */
static cdt3_status build_core(const plc_prep *pp, uint32_t f, const fsrc *src, int union_region,
                              uint64_t seed, fct_ws *ws, fct_cdt **out) {
  cdt3_ctx *ctx = pp->ctx;
  const double *xyz = pp->plc->xyz;
  *out = NULL;
  fct_cdt *c = core_calloc(ctx, 1, sizeof *c);
  if (!c) return CDT3_ELIMIT;
  c->ctx = ctx;
  c->pp = pp;
  c->facet = f;
  c->free_head = NONE;
  c->ws = ws;
  core_rng_seed(&c->rng, seed ^ (0x9e3779b97f4a7c15ull * (f + 1)));
  c->nholes = src->nholes;
  c->holes = src->holes;
  facet_normal(xyz, src, c->normal);
  int ax = 0;
  for (int d = 1; d < 3; d++)
    if (fabs(c->normal[d]) > fabs(c->normal[ax])) ax = d;
  c->axis = ax;
  c->ku = (ax + 1) % 3, c->kv = (ax + 2) % 3;
  if (c->normal[ax] < 0) {
    int t = c->ku;
    c->ku = c->kv, c->kv = t;
  }
  /* The facet's distinct vertices, after the three frame corners. */
  double lo[2] = {0, 0}, hi[2] = {0, 0};
  int first = 1;
  uint32_t nfv = src->poff[src->npolys] - src->poff[0];
  for (uint32_t k = src->poff[0]; k < src->poff[src->npolys]; k++) {
    const double *x = xyz + 3 * (size_t)src_v(src, k);
    double u = x[c->ku], v = x[c->kv];
    if (first || u < lo[0]) lo[0] = u;
    if (first || u > hi[0]) hi[0] = u;
    if (first || v < lo[1]) lo[1] = v;
    if (first || v > hi[1]) hi[1] = v;
    first = 0;
  }
  /* Exact room for the vertices (+2 Steiner points) and their triangles: a
   * triangulation of V vertices inside a triangle has 2V - 5 triangles, and
   * the updates free their cavities before allocating. Most facets of a
   * triangle soup are single triangles: small arrays matter. */
  size_t nvert = (size_t)nfv + 3 + 2, ntri = 2 * nvert - 5, hcap = 8;
  while (hcap < 2 * (nfv + 3)) hcap *= 2;
  c->glob = core_malloc(ctx, nvert * sizeof(uint32_t));
  c->uv = core_malloc(ctx, nvert * 2 * sizeof(double));
  c->xyz = core_malloc(ctx, nvert * 3 * sizeof(double));
  c->vcorner = core_malloc(ctx, nvert * sizeof(uint32_t));
  c->tv = core_malloc(ctx, ntri * 3 * sizeof(uint32_t));
  c->tn = core_malloc(ctx, ntri * 3 * sizeof(uint32_t));
  c->tf = core_malloc(ctx, ntri);
  c->hkey = core_malloc(ctx, hcap * sizeof(uint32_t));
  c->hval = core_malloc(ctx, hcap * sizeof(uint32_t));
  if (!c->glob || !c->uv || !c->xyz || !c->vcorner || !c->tv || !c->tn || !c->tf || !c->hkey || !c->hval) {
    fct_cdt_free(c);
    return CDT3_ELIMIT;
  }
  c->cap_v = nvert, c->cap_t = ntri, c->hcap = hcap;
  for (size_t i = 0; i < hcap; i++) c->hkey[i] = NONE;
  double span = hi[0] - lo[0] > hi[1] - lo[1] ? hi[0] - lo[0] : hi[1] - lo[1];
  if (!(span > 0)) span = 1;
  double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
  uint32_t id;
  cdt3_status st = vert_add(c, NONE, cx - 30 * span, cy - 20 * span, NULL, &id);
  if (!st) st = vert_add(c, NONE, cx + 30 * span, cy - 20 * span, NULL, &id);
  if (!st) st = vert_add(c, NONE, cx, cy + 40 * span, NULL, &id);
  for (uint32_t k = src->poff[0]; !st && k < src->poff[src->npolys]; k++) {
    uint32_t g = src_v(src, k);
    if (fct_cdt_local(c, g) != NONE) continue;
    st = vert_add(c, g, xyz[3 * (size_t)g + c->ku], xyz[3 * (size_t)g + c->kv], xyz + 3 * (size_t)g, &id);
  }
  uint32_t t0;
  if (!st) st = tri_alloc(c, &t0);
  if (st) {
    fct_cdt_free(c);
    return st;
  }
  c->tv[0] = 0, c->tv[1] = 1, c->tv[2] = 2;
  c->tn[0] = c->tn[1] = c->tn[2] = NONE;
  c->tf[0] = FCT_CON0 | FCT_CON0 << 1 | FCT_CON0 << 2; /* the frame is never crossed */
  c->vcorner[0] = 0, c->vcorner[1] = 1, c->vcorner[2] = 2;
  c->last = 0;
  /* Vertices in Morton order of their projection: short walks. */
  uint32_t nreal = c->nv - 3;
  mkey *mk = core_malloc(ctx, (nreal ? nreal : 1) * sizeof *mk);
  if (!mk) {
    fct_cdt_free(c);
    return CDT3_ELIMIT;
  }
  for (uint32_t v = 3; v < c->nv; v++) {
    double x = (UV(c, v)[0] - lo[0]) / span, y = (UV(c, v)[1] - lo[1]) / span;
    mk[v - 3].key = morton(x < 0 ? 0 : (x > 1 ? 1 : x), y < 0 ? 0 : (y > 1 ? 1 : y));
    mk[v - 3].v = v;
  }
  qsort(mk, nreal, sizeof *mk, mkey_cmp);
  for (uint32_t k = 0; !st && k < nreal; k++) st = insert_local(c, mk[k].v);
  core_free(ctx, mk);
  for (uint32_t k = 0; !st && k < src->nedges; k++) {
    const uint32_t *e = src->epairs + 2 * (size_t)(src->eidx ? src->eidx[k] : k);
    st = insert_segment(c, fct_cdt_local(c, e[0]), fct_cdt_local(c, e[1]));
  }
  if (!st) st = union_region ? mark_union(c) : mark_region(c);
  /* The region must stay inside the polygons: a region triangle on a frame
   * corner (local ids 0-2, no global vertex) means the marking leaked, e.g.
   * through a member triangle of a merged facet whose corners are collinear
   * in projection (fuzz: degtri_sliding, issue1580-back-to-back2, rotated by
   * 1e-7 and 1e-6). Refuse the facet instead of reading a vertex it lacks. */
  for (uint32_t t = 0; !st && t < c->nt; t++)
    if ((c->tf[t] & (FCT_DEAD | FCT_IN)) == FCT_IN && (c->tv[3 * t] < 3 || c->tv[3 * t + 1] < 3 || c->tv[3 * t + 2] < 3))
      st = fold(c, "its region is not closed (a polygon with collinear corners, or polygons that do not meet)");
  /* A region triangle whose 3D normal turns against the facet's normal is
   * a fold of the surface over itself in projection. */
  for (uint32_t t = 0; !st && t < c->nt; t++) {
    if ((c->tf[t] & (FCT_DEAD | FCT_IN)) != FCT_IN) continue;
    const double *a = xyz + 3 * (size_t)c->glob[c->tv[3 * t]];
    const double *b = xyz + 3 * (size_t)c->glob[c->tv[3 * t + 1]];
    const double *d = xyz + 3 * (size_t)c->glob[c->tv[3 * t + 2]];
    double x[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, y[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    double n[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
    if (n[0] * c->normal[0] + n[1] * c->normal[1] + n[2] * c->normal[2] < 0) {
      char n1[64], n2[64], n3[64];
      st = fold(c, "triangle %s, %s, %s turns over", vname(c, c->tv[3 * t], n1, sizeof n1),
                vname(c, c->tv[3 * t + 1], n2, sizeof n2), vname(c, c->tv[3 * t + 2], n3, sizeof n3));
    }
  }
  if (st) {
    fct_cdt_free(c);
    return st;
  }
  *out = c;
  return CDT3_OK;
}

cdt3_status fct_cdt_build(const plc_prep *pp, uint32_t f, uint64_t seed, fct_ws *ws, fct_cdt **out) {
  fsrc src = {plc_prep_facet_npolys(pp, f), pp->poly_vert + pp->fct_poly[f], pp->vert, NULL,
              pp->fct_seg_start[f + 1] - pp->fct_seg_start[f], pp->fct_seg + pp->fct_seg_start[f],
              pp->seg, pp->fct_hole[f + 1] - pp->fct_hole[f], pp->hole_xyz + 3 * (size_t)pp->fct_hole[f]};
  int merged = pp->fct_in_start[f + 1] - pp->fct_in_start[f] > 1;
  return build_core(pp, f, &src, merged, seed, ws, out);
}

/* ------------------------------------------------------------ merged regions */

/* The triangle around vertex a whose open angular sector meets the open
 * sector of triangle (a, b, d) (counterclockwise), or NONE. */
static uint32_t sector_at(const fct_cdt *c, uint32_t a, uint32_t b, uint32_t d) {
  uint32_t start = c->vcorner[a], cur = start;
  do {
    uint32_t t = cur / 3;
    uint32_t u = c->tv[3 * t + (cur % 3 + 1) % 3], w = c->tv[3 * t + (cur % 3 + 2) % 3];
    if (pred_orient2d(UV(c, a), UV(c, u), UV(c, d)) > 0 && pred_orient2d(UV(c, a), UV(c, b), UV(c, w)) > 0)
      return t;
    uint32_t nc = c->tn[3 * t + (cur % 3 + 1) % 3];
    if (nc == NONE) return NONE;
    cur = nxt(nc);
  } while (cur != start);
  return NONE;
}

/* Floods the region from the triangles met by member triangle (ga, gb, gd). */
static cdt3_status seed_member_tri(fct_cdt *c, uint32_t ga, uint32_t gb, uint32_t gd) {
  uint32_t a = fct_cdt_local(c, ga), b = fct_cdt_local(c, gb), d = fct_cdt_local(c, gd);
  if (a == NONE || b == NONE || d == NONE) return CDT3_OK;
  int o = pred_orient2d(UV(c, a), UV(c, b), UV(c, d));
  if (o == 0) return CDT3_OK; /* edge-on in this projection: its neighbours seed */
  if (o < 0) {
    uint32_t x = b;
    b = d, d = x;
  }
  uint32_t t = sector_at(c, a, b, d);
  if (t == NONE || (c->tf[t] & (FCT_IN | FCT_MARK))) return CDT3_OK;
  return flood(c, t, 1);
}

/* Region of a merged facet: the union of its members' regions (not what its
 * loops enclose: members around an opening enclose the opening too). Every
 * component between constraints is in or out as a whole, since removed
 * segments lie inside the union; a component is in when some member triangle
 * overlaps it, found at one of the triangle's vertices by exact sector tests. */
static cdt3_status mark_union(fct_cdt *c) {
  const plc_prep *pp = c->pp;
  const cdt3_plc *plc = pp->plc;
  cdt3_status st = CDT3_OK;
  for (uint32_t t = 0; t < c->nt; t++) c->tf[t] &= (uint8_t)~FCT_IN;
  uint32_t *tri = NULL, *edges = NULL;
  size_t ntri = 0, cap = 0, cape = 0;
  for (uint32_t k = pp->fct_in_start[c->facet]; !st && k < pp->fct_in_start[c->facet + 1]; k++) {
    uint32_t F = pp->fct_in[k];
    uint32_t p0 = plc->facet_poly[F], np = plc->facet_poly[F + 1] - p0;
    if (np == 1 && plc_poly_nverts(plc, p0) == 3) {
      const uint32_t *v = plc_poly_verts(plc, p0);
      st = seed_member_tri(c, pp->rep[v[0]], pp->rep[v[1]], pp->rep[v[2]]);
      continue;
    }
    /* A polygonal member: its own CDT gives its region triangles. */
    size_t ne = 0;
    for (uint32_t p = p0; !st && p < p0 + np; p++) {
      uint32_t n = plc_poly_nverts(plc, p), m = n >= 3 ? n : (n == 2 ? 1 : 0);
      const uint32_t *v = plc_poly_verts(plc, p);
      if (core_grow(c->ctx, (void **)&edges, &cape, ne + m + 1, 2 * sizeof(uint32_t))) st = CDT3_ELIMIT;
      for (uint32_t i = 0; !st && i < m; i++) {
        edges[2 * ne] = pp->rep[v[i]];
        edges[2 * ne + 1] = pp->rep[v[(i + 1) % n]];
        ne++;
      }
    }
    if (st) break;
    fsrc src = {np, plc->poly_vert + p0, plc->vert, pp->rep, (uint32_t)ne, NULL, edges, 0, NULL};
    fct_cdt *m;
    st = build_core(pp, c->facet, &src, 0, 1, c->ws, &m);
    ntri = 0;
    if (!st) st = fct_cdt_region(m, &tri, &ntri, &cap);
    if (!st) fct_cdt_free(m);
    for (size_t i = 0; !st && i < ntri; i++) st = seed_member_tri(c, tri[3 * i], tri[3 * i + 1], tri[3 * i + 2]);
  }
  core_free(c->ctx, tri);
  core_free(c->ctx, edges);
  unmark_all(c);
  return st;
}

/* ------------------------------------------------------------ updates */

static cdt3_status add_steiner(fct_cdt *c, uint32_t gq, const double *q, uint32_t *lv) {
  if (fct_cdt_local(c, gq) != NONE)
    return core_error(c->ctx, CDT3_EFAIL, "facet triangulation: vertex %u inserted twice (internal error)", gq);
  double p[2] = {q[c->ku], q[c->kv]};
  if (!inside_frame(c, p)) {
    char nm[400];
    return core_error(c->ctx, CDT3_EFAIL, "%s: Steiner point %u lies far outside the facet",
                      fct_name(c->pp, c->facet, nm, sizeof nm), gq + (uint32_t)c->pp->plc->firstnumber);
  }
  return vert_add(c, gq, p[0], p[1], q, lv);
}

cdt3_status fct_cdt_split_edge(fct_cdt *c, uint32_t ga, uint32_t gb, uint32_t gq, const double *q) {
  uint32_t k, a = fct_cdt_local(c, ga), b = fct_cdt_local(c, gb), lq;
  if (a == NONE || b == NONE || !find_edge_local(c, a, b, &k))
    return core_error(c->ctx, CDT3_EFAIL, "facet triangulation: edge %u-%u to split is missing (internal error)",
                      ga, gb);
  cdt3_status st = add_steiner(c, gq, q, &lq);
  if (st) return st;
  int con = (c->tf[k / 3] & (FCT_CON0 << (k % 3))) != 0;
  /* Seed the side(s) holding q. k is opposite edge (u, v) of its triangle. */
  uint32_t u = c->tv[3 * (k / 3) + (k % 3 + 1) % 3], v = c->tv[3 * (k / 3) + (k % 3 + 2) % 3];
  int s = pred_orient2d(UV(c, u), UV(c, v), UV(c, lq));
  uint32_t seeds[2];
  int ns = 0;
  if (s >= 0) seeds[ns++] = k / 3;
  if (s <= 0 && c->tn[k] != NONE) seeds[ns++] = c->tn[k] / 3;
  if (ns == 0) seeds[ns++] = k / 3;
  if (con) clear_constrained(c, k);
  st = bw_insert(c, lq, seeds, ns);
  char n1[64], n2[64], n3[64];
  if (st == CDT3_EFAIL) {
    if (con) set_constrained(c, k);
    /* how far beyond the edge it does not see q lies (core_line_ulps) */
    fct_ws *w = ws_of(c);
    double ulps = core_line_ulps(UV(c, w->fail_u), UV(c, w->fail_v), UV(c, lq), 2);
    char n4[64], n5[64], why[320];
    if (c->glob[w->fail_u] == PLC_NONE || c->glob[w->fail_v] == PLC_NONE)
      why[0] = 0; /* an edge of the frame */
    else
      snprintf(why, sizeof why, " (it lies %.2g ulp beyond edge %s-%s%s)", ulps,
               vname(c, w->fail_u, n4, sizeof n4), vname(c, w->fail_v, n5, sizeof n5),
               ulps < 1 ? ": the triangle is thinner there than the rounding of a point" : "");
    return fold(c, "%s cannot split %s-%s%s", vname(c, lq, n1, sizeof n1), vname(c, a, n2, sizeof n2),
                vname(c, b, n3, sizeof n3), why);
  }
  if (st) return st;
  if (con && find_edge_local(c, a, b, &k)) {
    /* q fell off the line on one side and the other side's triangle was not
     * in conflict: a sliver (a, b, q) keeps the old edge. It lies between
     * the old and the new constraints, so it belongs to the other side. */
    if (c->tv[k] != lq) k = c->tn[k]; /* k: the sliver's corner at q */
    uint32_t o = k != NONE ? c->tn[k] : NONE;
    if (o != NONE && c->tv[k] == lq)
      c->tf[k / 3] = (uint8_t)((c->tf[k / 3] & ~FCT_IN) | (c->tf[o / 3] & FCT_IN));
  }
  if (con) {
    if (!find_edge_local(c, a, lq, &k) || (set_constrained(c, k), !find_edge_local(c, lq, b, &k)))
      return fold(c, "%s split %s-%s but a half is missing", vname(c, lq, n1, sizeof n1),
                  vname(c, a, n2, sizeof n2), vname(c, b, n3, sizeof n3));
    set_constrained(c, k);
  }
  return CDT3_OK;
}

cdt3_status fct_cdt_insert(fct_cdt *c, uint32_t gq, const double *q) {
  uint32_t lq;
  cdt3_status st = add_steiner(c, gq, q, &lq);
  if (st) return st;
  return insert_local(c, lq);
}

cdt3_status fct_cdt_region(const fct_cdt *c, uint32_t **tri, size_t *n, size_t *cap) {
  for (uint32_t t = 0; t < c->nt; t++) {
    if ((c->tf[t] & (FCT_DEAD | FCT_IN)) != FCT_IN) continue;
    if (core_grow(c->ctx, (void **)tri, cap, *n + 1, 3 * sizeof(uint32_t))) return CDT3_ELIMIT;
    for (int i = 0; i < 3; i++) (*tri)[3 * *n + i] = c->glob[c->tv[3 * t + i]];
    (*n)++;
  }
  return CDT3_OK;
}

/* ------------------------------------------------------------ phase-3 helpers */

int fct_cdt_find_tri(const fct_cdt *c, uint32_t ga, uint32_t gb, uint32_t gc, uint32_t *t) {
  uint32_t k;
  if (!fct_cdt_find_edge(c, ga, gb, &k)) return 0;
  uint32_t lc = fct_cdt_local(c, gc);
  if (lc == NONE) return 0;
  if (c->tv[k] == lc) {
    *t = k / 3;
    return 1;
  }
  uint32_t o = c->tn[k];
  if (o != NONE && c->tv[o] == lc) {
    *t = o / 3;
    return 1;
  }
  return 0;
}

cdt3_status fct_cdt_flip(fct_cdt *c, uint32_t corner) {
  uint32_t k = corner, o = c->tn[k];
  uint32_t t1 = k / 3, t2 = o == NONE ? NONE : o / 3;
  if (o == NONE || (c->tf[t1] & (FCT_CON0 << (k % 3))))
    return core_error(c->ctx, CDT3_EFAIL, "facet triangulation: edge cannot be flipped (constrained)");
  uint32_t cv = c->tv[k], u = c->tv[3 * t1 + (k % 3 + 1) % 3], v = c->tv[3 * t1 + (k % 3 + 2) % 3];
  uint32_t d = c->tv[o];
  if (pred_orient2d(UV(c, cv), UV(c, u), UV(c, d)) <= 0 || pred_orient2d(UV(c, d), UV(c, v), UV(c, cv)) <= 0)
    return core_error(c->ctx, CDT3_EFAIL, "facet triangulation: edge cannot be flipped (quadrilateral not convex)");
  /* Outer corners and constraint bits of the four outer edges:
   * t1 = (cv, u, v): edge (v, cv) opposite u, edge (cv, u) opposite v;
   * t2 = (d, v, u):  edge (u, d) opposite v, edge (d, v) opposite u. */
  uint32_t i1 = k % 3, j1u = (i1 + 1) % 3, j1v = (i1 + 2) % 3;
  uint32_t i2 = o % 3, j2v = (i2 + 1) % 3, j2u = (i2 + 2) % 3;
  uint32_t out_vc = c->tn[3 * t1 + j1u], out_cu = c->tn[3 * t1 + j1v];
  uint32_t out_ud = c->tn[3 * t2 + j2v], out_dv = c->tn[3 * t2 + j2u];
  uint8_t con_vc = (c->tf[t1] >> j1u) & 1, con_cu = (c->tf[t1] >> j1v) & 1;
  uint8_t con_ud = (c->tf[t2] >> j2v) & 1, con_dv = (c->tf[t2] >> j2u) & 1;
  uint8_t keep1 = c->tf[t1] & (uint8_t)~7u, keep2 = c->tf[t2] & (uint8_t)~7u;
  /* New t1 = (cv, u, d): opposite cv (u, d), opposite u (d, cv) = t2, opposite d (cv, u).
   * New t2 = (d, v, cv): opposite d (v, cv), opposite v (cv, d) = t1, opposite cv (d, v). */
  uint32_t *a = c->tv + 3 * (size_t)t1, *b = c->tv + 3 * (size_t)t2;
  a[0] = cv, a[1] = u, a[2] = d;
  b[0] = d, b[1] = v, b[2] = cv;
  c->tn[3 * t1 + 0] = out_ud, c->tn[3 * t1 + 1] = 3 * t2 + 1, c->tn[3 * t1 + 2] = out_cu;
  c->tn[3 * t2 + 0] = out_vc, c->tn[3 * t2 + 1] = 3 * t1 + 1, c->tn[3 * t2 + 2] = out_dv;
  if (out_ud != NONE) c->tn[out_ud] = 3 * t1 + 0;
  if (out_cu != NONE) c->tn[out_cu] = 3 * t1 + 2;
  if (out_vc != NONE) c->tn[out_vc] = 3 * t2 + 0;
  if (out_dv != NONE) c->tn[out_dv] = 3 * t2 + 2;
  c->tf[t1] = (uint8_t)(keep1 | con_ud | con_cu << 2);
  c->tf[t2] = (uint8_t)(keep2 | con_vc | con_dv << 2);
  c->vcorner[cv] = 3 * t1, c->vcorner[u] = 3 * t1 + 1, c->vcorner[d] = 3 * t1 + 2;
  c->vcorner[v] = 3 * t2 + 1;
  c->last = t1;
  return CDT3_OK;
}
