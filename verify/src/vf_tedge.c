/* vf_tedge.c -- rings and fans around edges (see vf_tedge.h).
 *
 * The tets around edge uv and their local adjacency come from the topology
 * build (vf_edge_ring): the walk needs no global adjacency, only the few tets
 * around the edge, already in cache.
 *
 * Angles around edge uv: the half-plane through line uv holding a point p is
 * p's direction; orient3d(u, v, p, q) > 0 says q's direction follows p's
 * counterclockwise by less than half a turn, and depends on the directions
 * only. A positive tet uvxy spans the wedge from x to y. Walking across the
 * face uvy goes on counterclockwise.
 *
 * Winding: for apexes c0, c1, .., ck in walking order, the signs of
 * orient(u, v, c0, cj) (j >= 2) go + .. + (0) - .. -; a sign >= 0 after a
 * negative one means the walk passed c0's direction again: a full turn or
 * more. A closed ring must close after exactly one turn (its repeated c0 is
 * not tested); a fan must stay below one turn.
 *
 * Fans A = (a0 .. ak) and B = (b0 .. bm) around one edge overlap exactly when
 * b0 lies strictly inside A's wedge, a0 strictly inside B's, or a0 and b0 have
 * one direction: of two arcs of a circle with a common interior point, going
 * clockwise from that point one meets the first arc's start inside the other
 * arc, or both starts at once. p is strictly inside A when for some j,
 * orient(u,v,aj,p) > 0 and orient(u,v,p,a(j+1)) >= 0, except p on ak's
 * direction (the second sign can only be 0 there at a(j+1)'s direction, never
 * the opposite one, since the first is > 0). b0 has a0's direction when
 * orient(u,v,a0,b0) = 0 and orient(u,v,b0,a1) > 0. */
#include "vf_tedge.h"

#include "vf_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define P(v) (m->xyz + 3 * (size_t)(v))

/* For local indices iu != iv of the edge: the other two, p < q, and the parity
 * of the permutation (iu, iv, p, q) of (0, 1, 2, 3). Built once. */
typedef struct apex_tab {
  unsigned char p[16], q[16], par[16];
} apex_tab;

struct vf_tedge_chunk {
  vf_result r;
  vf_num num;
  vf_tedge_counts c;
  const vf_edge_ring *e; /* the current edge */
  uint8_t *seen;
  size_t scap;
  vf_u32v apex, tets, fapex, foff, ftet;
  int oom;
};

void vf_tedge_init(vf_tedge *te, vf_state *st) {
  memset(te, 0, sizeof *te);
  te->st = st;
}

/* Index of the tet across face (u, v, a) from edge tet j (a an apex of j). */
static uint32_t across(const vf_tedge_chunk *c, uint32_t j, uint32_t a) {
  return a == c->e->x[j] ? c->e->ox[j] : c->e->oy[j];
}

/* The apex of edge tet j other than a. */
static uint32_t other_apex(const vf_tedge_chunk *c, uint32_t j, uint32_t a) {
  return a == c->e->x[j] ? c->e->y[j] : c->e->x[j];
}

/* Room for n elements in a (its contents kept). 0 ok, -1 out of memory. */
static int room(vf_u32v *a, size_t n) {
  if (n <= a->cap) return 0;
  uint32_t *v = vf_realloc(a->v, 2 * n, sizeof *v);
  if (!v) return -1;
  a->v = v;
  a->cap = 2 * n;
  return 0;
}

/* Forward from edge tet j (apexes x, y): pushes x, y, then one apex per
 * further tet, and every edge tet visited. 1 when it came back to j (the first
 * apex is then pushed again), 0 at a boundary or after lim tets, -1 oom.
 * Inline: it runs once or twice per mesh edge, over about five tets, and its
 * call costs about as much as its loop. */
static inline int walk_fwd(vf_tedge_chunk *c, uint32_t j, uint32_t x, uint32_t y, uint32_t lim) {
  /* at most lim + 1 tets and lim + 3 apexes */
  if (room(&c->apex, (size_t)lim + 3) || room(&c->tets, (size_t)lim + 1)) return -1;
  uint32_t js = j, *av = c->apex.v, *tv = c->tets.v;
  size_t na = 2, nt = 0;
  int rc = 0;
  av[0] = x;
  av[1] = y;
  for (uint32_t steps = 0; steps <= lim; steps++) {
    tv[nt++] = j;
    uint32_t j2 = across(c, j, y);
    if (j2 == VF_NONE || j2 == VF_MULTI) break;
    if (j2 == js) {
      rc = 1;
      break;
    }
    uint32_t w = other_apex(c, j2, y);
    y = w;
    j = j2;
    av[na++] = w;
  }
  c->apex.n = na;
  c->tets.n = nt;
  return rc;
}

/* Backward from edge tet j (apexes *x, *y) to the first tet of its fan. */
static uint32_t walk_back(const vf_tedge_chunk *c, uint32_t j, uint32_t *x, uint32_t *y,
                          uint32_t lim) {
  for (uint32_t steps = 0; steps <= lim; steps++) {
    uint32_t j2 = across(c, j, *x);
    if (j2 == VF_NONE || j2 == VF_MULTI) break;
    uint32_t w = other_apex(c, j2, *x);
    *y = *x;
    *x = w;
    j = j2;
  }
  return j;
}

/* 1 when the apex sequence a[0..n) passes a[0]'s direction again. */
static int wound(vf_num *nm, const vf_mesh *m, uint32_t u, uint32_t v, const uint32_t *a, size_t n) {
  int prev = 1;
  vf_o3d_fix fx;
  if (n > 2) vf_o3d_fix_init(&fx, P(u), P(v), P(a[0]));
  for (size_t j = 2; j < n; j++) {
    int s = vf_o3d_fixed(nm, &fx, P(a[j]));
    if (prev < 0 && s >= 0) return 1;
    prev = s;
  }
  return 0;
}

static int strictly_inside(vf_num *nm, const vf_mesh *m, uint32_t u, uint32_t v, uint32_t p,
                           const uint32_t *a, size_t n) {
  for (size_t j = 0; j + 1 < n; j++) {
    if (vf_orient3d(nm, P(u), P(v), P(a[j]), P(p)) <= 0) continue;
    int s2 = vf_orient3d(nm, P(u), P(v), P(p), P(a[j + 1]));
    if (s2 > 0 || (s2 == 0 && j + 2 < n)) return 1;
  }
  return 0;
}

static int fans_overlap(vf_num *nm, const vf_mesh *m, uint32_t u, uint32_t v, const uint32_t *a,
                        size_t na, const uint32_t *b, size_t nb) {
  if (strictly_inside(nm, m, u, v, b[0], a, na) || strictly_inside(nm, m, u, v, a[0], b, nb))
    return 1;
  return vf_orient3d(nm, P(u), P(v), P(a[0]), P(b[0])) == 0 &&
         vf_orient3d(nm, P(u), P(v), P(b[0]), P(a[1])) > 0;
}

/* Every fan around edge uv (k tets, the first fan already walked into
 * c->apex / c->tets): each must turn less than once, none may overlap another. */
static int check_fans(vf_state *st, vf_tedge_chunk *c, uint32_t u, uint32_t v, uint32_t k) {
  const vf_mesh *m = st->mesh;
  char b1[128], b2[128];
  memset(c->seen, 0, k);
  c->fapex.n = c->foff.n = c->ftet.n = 0;
  if (vf_u32v_push(&c->foff, 0)) return -1;
  int ring_too = 0;
  for (size_t pick = 0;; pick++) {
    if (pick > 0) {
      /* the next tet of no fan yet: walk to its fan's start, then along it */
      uint32_t j = 0;
      while (j < k && c->seen[j]) j++;
      if (j == k) break;
      uint32_t x = c->e->x[j], y = c->e->y[j], lim = k + 2;
      int closed = walk_fwd(c, j, x, y, lim);
      if (closed < 0) return -1;
      if (!closed) {
        j = walk_back(c, j, &x, &y, lim);
        if (walk_fwd(c, j, x, y, lim) < 0) return -1;
        if (c->tets.n > 2 && wound(&c->num, m, u, v, c->apex.v, c->apex.n)) {
          c->c.wind_bad++;
          vf_fail(&c->r, "a fan of tets around edge %s %s turns a full turn or more",
                  vf_pt(st, u, b1, sizeof b1), vf_pt(st, v, b2, sizeof b2));
        }
      } else {
        ring_too = 1;
      }
    }
    for (size_t q = 0; q < c->tets.n; q++) c->seen[c->tets.v[q]] = 1;
    for (size_t q = 0; q < c->apex.n; q++)
      if (vf_u32v_push(&c->fapex, c->apex.v[q])) return -1;
    if (vf_u32v_push(&c->foff, (uint32_t)c->fapex.n) ||
        vf_u32v_push(&c->ftet, c->e->tet[c->tets.v[0]]))
      return -1;
    if (ring_too) break;
  }
  if (ring_too) {
    c->c.star_split++;
    vf_fail(&c->r, "edge %s %s: a closed ring of tets and further tets around it",
            vf_pt(st, u, b1, sizeof b1), vf_pt(st, v, b2, sizeof b2));
    return 0;
  }
  if (st->opt->hull) return 0; /* several fans already fail in hull mode */
  size_t nfan = c->foff.n - 1;
  for (size_t i = 0; i < nfan; i++)
    for (size_t j = i + 1; j < nfan; j++) {
      const uint32_t *a = c->fapex.v + c->foff.v[i], *b = c->fapex.v + c->foff.v[j];
      size_t na = c->foff.v[i + 1] - c->foff.v[i], nb = c->foff.v[j + 1] - c->foff.v[j];
      if (fans_overlap(&c->num, m, u, v, a, na, b, nb)) {
        c->c.fan_overlap++;
        vf_fail(&c->r, "two fans of tets around edge %s %s overlap (through tets %u and %u)",
                vf_pt(st, u, b1, sizeof b1), vf_pt(st, v, b2, sizeof b2), c->ftet.v[i] + m->base,
                c->ftet.v[j] + m->base);
        return 0;
      }
    }
  return 0;
}

/* The failure of a ring of ntets tets around uv winding more than once. Not
 * inlined, nor is what follows: check_edge's common path then keeps no
 * message buffers and saves few registers. */
__attribute__((noinline)) static void wound_fail(vf_state *st, vf_tedge_chunk *c, uint32_t u,
                                                 uint32_t v, uint32_t ntets) {
  char b1[128], b2[128];
  c->c.wind_bad++;
  vf_fail(&c->r, "the tets around edge %s %s wind around it more than once (%u tets)",
          vf_pt(st, u, b1, sizeof b1), vf_pt(st, v, b2, sizeof b2), ntets);
}

/* Edge uv (k tets) when the walk from its first tet did not meet all k. */
__attribute__((noinline)) static int more_tets(vf_state *st, vf_tedge_chunk *c, uint32_t u,
                                               uint32_t v, uint32_t k, int closed) {
  char b1[128], b2[128];
  if (closed) {
    c->c.star_split++;
    vf_fail(&c->r, "edge %s %s: its %u tets form more than one ring", vf_pt(st, u, b1, sizeof b1),
            vf_pt(st, v, b2, sizeof b2), k);
    return 0;
  }
  c->c.nm_fans++;
  if (st->opt->hull)
    vf_fail(&c->r, "hull mode: the tets around edge %s %s form several fans",
            vf_pt(st, u, b1, sizeof b1), vf_pt(st, v, b2, sizeof b2));
  return check_fans(st, c, u, v, k);
}

/* Edge uv with its ring c->e. */
static inline int check_edge(vf_state *st, vf_tedge_chunk *c, uint32_t u, uint32_t v) {
  const vf_mesh *m = st->mesh;
  uint32_t k = c->e->k;
  if (k > c->scap) {
    uint8_t *s = vf_realloc(c->seen, 2 * (size_t)k, 1);
    if (!s) return -1;
    c->seen = s;
    c->scap = 2 * (size_t)k;
  }
  uint32_t lim = k + 2;
  int closed = walk_fwd(c, 0, c->e->x[0], c->e->y[0], lim);
  if (closed < 0) return -1;
  if (!closed) {
    uint32_t x = c->e->x[0], y = c->e->y[0], j = walk_back(c, 0, &x, &y, lim);
    if (walk_fwd(c, j, x, y, lim) < 0) return -1;
  }
  size_t n = c->apex.n;
  if (closed && n > 2 && c->apex.v[n - 1] == c->apex.v[0]) n--;
  uint32_t ntets = (uint32_t)c->tets.n;
  /* each tet turns by less than half a turn: k <= 4 tets cannot close two
   * turns, k <= 2 cannot make one (the test is only needed above that) */
  if (ntets > (closed ? 4u : 2u) && wound(&c->num, m, u, v, c->apex.v, n))
    wound_fail(st, c, u, v, ntets);
  if (ntets == k) return 0;
  return more_tets(st, c, u, v, k, closed);
}

void vf_tedge_visit(void *arg, int chunk, uint32_t u, uint32_t v, const vf_edge_ring *e) {
  vf_tedge *te = arg;
  vf_tedge_chunk *c = te->ch[chunk];
  if (!c) {
    c = te->ch[chunk] = calloc(1, sizeof *c);
    if (!c) {
      te->nomem = 1; /* reported by vf_tedge_finish */
      return;
    }
    vf_num_fork(&c->num, &te->st->num);
  }
  c->e = e;
  if (!c->oom && check_edge(te->st, c, u, v)) c->oom = 1;
}

int vf_tedge_finish(vf_tedge *te, vf_result *r, vf_tedge_counts *out) {
  int rc = te->nomem ? -1 : 0;
  memset(out, 0, sizeof *out);
  for (int k = 0; k < VF_MAXTHREADS; k++) {
    vf_tedge_chunk *c = te->ch[k];
    if (!c) continue;
    if (c->oom) rc = -1;
    vf_result_merge(r, &c->r);
    vf_num_merge(&te->st->num, &c->num);
    vf_num_clear(&c->num);
    out->wind_bad += c->c.wind_bad;
    out->star_split += c->c.star_split;
    out->nm_fans += c->c.nm_fans;
    out->fan_overlap += c->c.fan_overlap;
    free(c->seen);
    vf_u32v_free(&c->apex);
    vf_u32v_free(&c->tets);
    vf_u32v_free(&c->fapex);
    vf_u32v_free(&c->foff);
    vf_u32v_free(&c->ftet);
    free(c);
    te->ch[k] = NULL;
  }
  return rc;
}
