/* dt_replace.c -- replaces a cavity's tets by a new set that fills it (phase
 * 3 retetrahedralizes cavities). Everything is checked before anything
 * changes: the new tets must be positively oriented, and their faces must
 * match the cavity's boundary faces (same orientation as seen from inside)
 * and each other (opposite orientations) one to one. */
#include "dt_internal.h"

#include <string.h>

typedef struct {
  uint32_t key[3]; /* sorted vertex triple */
  uint32_t code;   /* boundary: index in bf | 1<<31; new face: 4k + i */
  uint32_t mate;   /* matched partner code, or DT_NONE */
} face_ent;

#define BND_BIT 0x80000000u

static void sort3(const uint32_t v[3], uint32_t o[3]) {
  uint32_t a = v[0], b = v[1], c = v[2], t;
  if (a > b) { t = a; a = b; b = t; }
  if (b > c) { t = b; b = c; c = t; }
  if (a > b) { t = a; a = b; b = t; }
  o[0] = a;
  o[1] = b;
  o[2] = c;
}

static uint32_t hash3(const uint32_t k[3], uint32_t mask) {
  uint64_t h = (uint64_t)k[0] * 0x9E3779B97F4A7C15ULL ^ (uint64_t)k[1] * 0xC2B2AE3D27D4EB4FULL ^
               (uint64_t)k[2] * 0x165667B19E3779F9ULL;
  return (uint32_t)(h >> 32) & mask;
}

/* Same cyclic order (1), reversed (-1), or different sets (0). */
static int cyclic(const uint32_t a[3], const uint32_t b[3]) {
  for (int r = 0; r < 3; r++) {
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return 1;
    if (a[0] == b[r] && a[1] == b[(r + 2) % 3] && a[2] == b[(r + 1) % 3]) return -1;
  }
  return 0;
}

static cdt3_status fail(dt_tess *T, const uint32_t *old, uint32_t nold, const char *what,
                        uint32_t a) {
  for (uint32_t k = 0; k < nold; k++)
    if (old[k] < T->ntets) T->flags[old[k]] &= (uint8_t)~DT_F_CAVITY;
  return core_error(T->ctx, CDT3_EFAIL, "dt_replace: %s (%u)", what, a);
}

cdt3_status dt_replace(dt_tess *T, const uint32_t *old, uint32_t nold, const uint32_t *newv,
                       uint32_t nnew, const uint8_t *newflags, uint32_t *newids) {
  cdt3_ctx *ctx = T->ctx;
  cdt3_status st = dt_scratch_init(T);
  if (st) return st;
  dt_scratch *s = &T->w->s;
  /* 1. the old tets */
  for (uint32_t k = 0; k < nold; k++) {
    uint32_t t = old[k];
    if (t >= T->ntets || dt_is_dead(T, t)) return fail(T, old, k, "not a live tet", t);
    if (T->flags[t] & DT_F_CAVITY) return fail(T, old, k, "tet listed twice", t);
    T->flags[t] |= DT_F_CAVITY;
  }
  /* 2. the cavity boundary */
  s->nbf = 0;
  for (uint32_t k = 0; k < nold; k++) {
    uint32_t t = old[k];
    for (int i = 0; i < 4; i++) {
      if (T->flags[dt_nbr(T, t, i)] & DT_F_CAVITY) continue;
      if (s->nbf == s->cap_bf &&
          dt_grow(T, (void **)&s->bf, &s->cap_bf, s->nbf + 1, sizeof(dt_bface)))
        return fail(T, old, nold, "out of memory", 0);
      dt_bface *f = &s->bf[s->nbf++];
      for (int c = 0; c < 3; c++) f->v[c] = T->vert[4 * t + dt_face_vert[i][c]];
      f->outer = T->adj[4 * t + i];
      f->inner = 4 * t + (uint32_t)i;
      f->flag = (T->flags[t] >> i) & 1;
    }
  }
  /* 3. the new tets */
  for (uint32_t k = 0; k < nnew; k++) {
    const uint32_t *q = newv + 4 * (size_t)k;
    for (int i = 0; i < 4; i++) {
      if (q[i] == DT_INF ? i != 3 : q[i] >= T->npoints)
        return fail(T, old, nold, "bad vertex in new tet", k);
      for (int j = 0; j < i; j++)
        if (q[i] == q[j]) return fail(T, old, nold, "repeated vertex in new tet", k);
    }
    if (q[3] != DT_INF &&
        pred_orient3d_st(&T->w->pst, dt_point(T, q[0]), dt_point(T, q[1]), dt_point(T, q[2]),
                         dt_point(T, q[3])) <= 0)
      return fail(T, old, nold, "new tet not positively oriented", k);
  }
  /* 4. match faces through a hash of sorted triples */
  size_t nent = s->nbf + 4 * (size_t)nnew, cap = 64;
  while (cap < 2 * nent) cap *= 2;
  face_ent *tab = core_malloc(ctx, cap * sizeof *tab);
  uint32_t *matched = core_malloc(ctx, (4 * (size_t)nnew + 1) * sizeof(uint32_t));
  if (!tab || !matched) {
    core_free(ctx, tab);
    core_free(ctx, matched);
    return fail(T, old, nold, "out of memory", 0);
  }
  for (size_t h = 0; h < cap; h++) tab[h].code = DT_NONE;
  uint32_t mask = (uint32_t)cap - 1;
  const char *err = NULL;
  uint32_t errarg = 0;
  for (size_t k = 0; k < s->nbf && !err; k++) {
    uint32_t key[3];
    sort3(s->bf[k].v, key);
    uint32_t h = hash3(key, mask);
    while (tab[h].code != DT_NONE) {
      if (!memcmp(tab[h].key, key, sizeof key)) {
        err = "cavity boundary face listed twice";
        break;
      }
      h = (h + 1) & mask;
    }
    memcpy(tab[h].key, key, sizeof key);
    tab[h].code = (uint32_t)k | BND_BIT;
    tab[h].mate = DT_NONE;
  }
  for (uint32_t k = 0; k < nnew && !err; k++)
    for (int i = 0; i < 4 && !err; i++) {
      uint32_t fv[3], key[3];
      for (int c = 0; c < 3; c++) fv[c] = newv[4 * (size_t)k + dt_face_vert[i][c]];
      sort3(fv, key);
      uint32_t code = 4 * k + (uint32_t)i, h = hash3(key, mask);
      while (tab[h].code != DT_NONE && memcmp(tab[h].key, key, sizeof key)) h = (h + 1) & mask;
      if (tab[h].code == DT_NONE) { /* first time seen: wait for a partner */
        memcpy(tab[h].key, key, sizeof key);
        tab[h].code = code;
        tab[h].mate = DT_NONE;
        matched[code] = DT_NONE;
        continue;
      }
      if (tab[h].mate != DT_NONE) {
        err = "face shared by more than two tets";
        errarg = k;
        break;
      }
      uint32_t other = tab[h].code;
      if (other & BND_BIT) {
        /* same side as the old inner tet: same cyclic order */
        if (cyclic(fv, s->bf[other & ~BND_BIT].v) != 1) {
          err = "new tet on the wrong side of a cavity boundary face";
          errarg = k;
          break;
        }
      } else {
        uint32_t ov[3];
        for (int c = 0; c < 3; c++) ov[c] = newv[4 * (size_t)(other >> 2) + dt_face_vert[other & 3][c]];
        if (cyclic(fv, ov) != -1) {
          err = "two new tets overlap across a face";
          errarg = k;
          break;
        }
        matched[other] = code;
      }
      tab[h].mate = code;
      matched[code] = other;
    }
  for (size_t h = 0; h < cap && !err; h++) {
    if (tab[h].code == DT_NONE || tab[h].mate != DT_NONE) continue;
    err = tab[h].code & BND_BIT ? "cavity boundary face not covered by the new tets"
                                : "new face on neither the boundary nor another new tet";
    errarg = tab[h].key[0];
  }
  core_free(ctx, tab);
  if (err) {
    core_free(ctx, matched);
    return fail(T, old, nold, err, errarg);
  }
  /* 5. commit */
  if (nnew > nold && dt_reserve_tets(T, nnew - nold)) {
    core_free(ctx, matched);
    return fail(T, old, nold, "out of memory", 0);
  }
  if (dt_grow(T, (void **)&s->newt, &s->cap_newt, (size_t)nnew + 1, sizeof(uint32_t))) {
    core_free(ctx, matched);
    return fail(T, old, nold, "out of memory", 0);
  }
  for (uint32_t k = 0; k < nold; k++) {
    uint32_t t = old[k];
    if (dt_is_ghost(T, t)) T->nghost--;
    T->flags[t] &= (uint8_t)~DT_F_CAVITY;
    if (T->vtet)
      for (int i = 0; i < 4; i++)
        if (T->vert[4 * t + i] != DT_INF) T->vtet[T->vert[4 * t + i]] = DT_NONE;
  }
  for (uint32_t k = 0; k < nnew; k++) {
    uint32_t t = k < nold ? old[k] : dt_new_slot(T);
    s->newt[k] = t;
  }
  for (uint32_t k = nnew; k < nold; k++) dt_kill_slot(T, old[k]);
  uint32_t *adj = T->adj;
  for (uint32_t k = 0; k < nnew; k++) {
    uint32_t t = s->newt[k];
    memcpy(T->vert + 4 * (size_t)t, newv + 4 * (size_t)k, 4 * sizeof(uint32_t));
    T->flags[t] = newflags ? (uint8_t)(newflags[k] & DT_F_CONSTRAINTS) : 0;
    if (T->vert[4 * t + 3] == DT_INF) T->nghost++;
  }
  for (uint32_t k = 0; k < nnew; k++) {
    uint32_t t = s->newt[k];
    for (int i = 0; i < 4; i++) {
      uint32_t m = matched[4 * k + (uint32_t)i];
      if (m & BND_BIT) {
        const dt_bface *f = &s->bf[m & ~BND_BIT];
        adj[4 * t + i] = f->outer;
        adj[f->outer] = 4 * t + (uint32_t)i;
        if (f->flag) T->flags[t] |= (uint8_t)(1u << i);
      } else {
        uint32_t u = s->newt[m >> 2];
        int j = (int)(m & 3);
        adj[4 * t + i] = 4 * u + (uint32_t)j;
        if (T->flags[u] & (1u << j)) T->flags[t] |= (uint8_t)(1u << i);
        if (T->flags[t] & (1u << i)) T->flags[u] |= (uint8_t)(1u << j);
      }
    }
  }
  T->last = DT_NONE;
  for (uint32_t k = 0; k < nnew; k++) {
    uint32_t t = s->newt[k];
    int ghost = T->vert[4 * t + 3] == DT_INF;
    if (!ghost && T->last == DT_NONE) T->last = t;
    if (T->vtet)
      for (int i = 0; i < 4; i++) {
        uint32_t v = T->vert[4 * t + i];
        if (v != DT_INF && (!ghost || T->vtet[v] == DT_NONE)) T->vtet[v] = t;
      }
    if (newids) newids[k] = t;
  }
  if (T->last == DT_NONE) /* an all-ghost replacement: any finite tet will do */
    for (uint32_t t = 0; t < T->ntets && T->last == DT_NONE; t++)
      if (!dt_is_dead(T, t) && !dt_is_ghost(T, t)) T->last = t;
  core_free(ctx, matched);
  return CDT3_OK;
}
