/* dt_cavity.c -- the Bowyer-Watson cavity: conflict tests (perturbed
 * insphere, ghost rule), the growth of the later phases' insertions (with
 * blocking; phase 1 has its own fast search in dt_insert.c), and the
 * shrinking that keeps a blocked cavity star-shaped. */
#include "dt_internal.h"

#include <math.h>
#include <string.h>

/* ---------------------------------------------------------------- conflict */

static int ghost_conflict(const dt_tess *T, pred_stats *pst, const uint32_t *tv, const double *p,
                          uint32_t pid) {
  const double *a = dt_point(T, tv[0]), *b = dt_point(T, tv[1]), *c = dt_point(T, tv[2]);
  int s = pred_orient3d_filter_s(a, b, c, p, T->seps3);
  if (s == 1 || s == -1) return s > 0;
  return pred_ghost_conflict_sos(pst, a, b, c, p, dt_gid(T, tv[0]), dt_gid(T, tv[1]),
                                 dt_gid(T, tv[2]), dt_gid(T, pid)) > 0;
}

/* zero: the filter already knows the exact value is 0 (PRED_ZERO) */
static int insphere_slow(const dt_tess *T, pred_stats *pst, const uint32_t *tv, const double *p,
                         uint32_t pid, int zero) {
  const double *q[5] = {dt_point(T, tv[0]), dt_point(T, tv[1]), dt_point(T, tv[2]),
                        dt_point(T, tv[3]), p};
  int s = zero ? 0 : pred_insphere_exact(pst, q[0], q[1], q[2], q[3], q[4]);
  if (s) return s > 0;
  uint32_t id[5] = {dt_gid(T, tv[0]), dt_gid(T, tv[1]), dt_gid(T, tv[2]), dt_gid(T, tv[3]),
                    dt_gid(T, pid)};
  return pred_insphere_tiebreak(pst, q, id) > 0;
}

int dt_conflict(const dt_tess *T, pred_stats *pst, const uint32_t *tv, const double *p, uint32_t pid) {
  if (tv[3] == DT_INF) return ghost_conflict(T, pst, tv, p, pid);
  const double *xyz = T->xyz;
  int sg = pred_insphere_filter_s(xyz + 3 * (size_t)tv[0], xyz + 3 * (size_t)tv[1],
                                  xyz + 3 * (size_t)tv[2], xyz + 3 * (size_t)tv[3], p, T->seps5);
  if (sg == 1 || sg == -1) {
    pst->n[PRED_K_INSPHERE][PRED_S_FILTER]++;
    return sg > 0;
  }
  return insphere_slow(T, pst, tv, p, pid, sg == PRED_ZERO);
}

/* ---------------------------------------------------------------- cavity */

typedef struct {
  int blocking;
  int respect_flags;
  dt_block_fn block;
  void *ud;
} block_t;

static inline int blocked(const block_t *b, const dt_tess *T, uint32_t t, int i) {
  if (b->respect_flags && ((T->flags[t] >> i) & 1)) return 1;
  return b->block && b->block(b->ud, T, t, i);
}

/* Records the boundary face (t, i). */
static inline cdt3_status add_bface(dt_tess *T, uint32_t t, int i) {
  dt_scratch *s = &T->w->s;
  if (s->nbf == s->cap_bf && dt_grow(T, (void **)&s->bf, &s->cap_bf, s->nbf + 1, sizeof(dt_bface)))
    return CDT3_ELIMIT;
  dt_bface *f = &s->bf[s->nbf++];
  const uint32_t *tv = T->vert + 4 * t;
  const uint8_t *fv = dt_face_vert[i];
  f->v[0] = tv[fv[0]];
  f->v[1] = tv[fv[1]];
  f->v[2] = tv[fv[2]];
  f->outer = T->adj[4 * t + i];
  f->inner = 4 * t + (uint32_t)i;
  f->flag = (T->flags[t] >> i) & 1;
  return CDT3_OK;
}

/* Depth-first growth of the cavity from start. */
static cdt3_status grow_cavity(dt_tess *T, uint32_t start, const double *p, uint32_t pid,
                               const block_t *b) {
  dt_scratch *s = &T->w->s;
  pred_stats *pst = &T->w->pst;
  uint32_t *vert = T->vert, *adj = T->adj;
  uint8_t *flags = T->flags;
  size_t top = 0;
  s->ncav = s->nout = s->nbf = 0;
  s->stack[top++] = start;
  s->cav[s->ncav++] = start;
  flags[start] |= DT_F_CAVITY;
  while (top) {
    uint32_t t = s->stack[--top];
    uint32_t nb[4];
    for (int i = 0; i < 4; i++) {
      nb[i] = adj[4 * t + i] >> 2;
      DT_PREFETCH(vert + 4 * (size_t)nb[i]);
      DT_PREFETCH(flags + nb[i]);
    }
    for (int i = 0; i < 4; i++) {
      uint32_t n = nb[i];
      uint8_t fn = flags[n];
      if (fn & DT_F_CAVITY) {
        /* a blocked face between two cavity tets: shrink_cavity separates them */
        if (b->blocking && blocked(b, T, t, i) && add_bface(T, t, i)) return CDT3_ELIMIT;
        continue;
      }
      if (!(fn & DT_F_OUTSIDE) && !(b->blocking && blocked(b, T, t, i))) {
        if (dt_conflict(T, pst, vert + 4 * n, p, pid)) {
          /* grow the lists first: a mark is never left unlisted */
          if (s->ncav == s->cap_cav &&
              dt_grow(T, (void **)&s->cav, &s->cap_cav, s->ncav + 1, sizeof(uint32_t)))
            return CDT3_ELIMIT;
          flags[n] = fn | DT_F_CAVITY;
          s->cav[s->ncav++] = n;
          if (top == s->cap_stack &&
              dt_grow(T, (void **)&s->stack, &s->cap_stack, top + 1, sizeof(uint32_t)))
            return CDT3_ELIMIT;
          s->stack[top++] = n;
          continue;
        }
        if (s->nout == s->cap_outl &&
            dt_grow(T, (void **)&s->outl, &s->cap_outl, s->nout + 1, sizeof(uint32_t)))
          return CDT3_ELIMIT;
        flags[n] = fn | DT_F_OUTSIDE;
        s->outl[s->nout++] = n;
      }
      if (add_bface(T, t, i)) return CDT3_ELIMIT;
    }
  }
  return CDT3_OK;
}

/* Recomputes the boundary of the marked cavity (after shrinking): faces to a
 * tet outside the cavity, and blocked faces even between two cavity tets
 * (shrink_cavity then separates them). */
static cdt3_status rebuild_boundary(dt_tess *T, const block_t *b) {
  dt_scratch *s = &T->w->s;
  s->nbf = 0;
  for (size_t k = 0; k < s->ncav; k++) {
    uint32_t t = s->cav[k];
    for (int i = 0; i < 4; i++)
      if ((!(T->flags[dt_nbr(T, t, i)] & DT_F_CAVITY) || blocked(b, T, t, i)) && add_bface(T, t, i))
        return CDT3_ELIMIT;
  }
  return CDT3_OK;
}

/* Makes the cavity star-shaped from p and closed under blocking: a blocked
 * face with both sides in the cavity loses its outer side (the later one);
 * a tet behind a finite boundary face that does not see p strictly on its
 * inner side leaves the cavity; then only the part connected to start
 * through unblocked faces is kept; repeat until stable. Returns 1 when start
 * itself would have to go (p on a blocked or invisible face): the insertion
 * must fail. The stack must have room for the whole cavity. */
static int shrink_cavity(dt_tess *T, uint32_t start, const double *p, const block_t *b,
                         int *shrunk, cdt3_status *st) {
  dt_scratch *s = &T->w->s;
  *st = CDT3_OK;
  for (;;) {
    int changed = 0;
    for (size_t k = 0; k < s->nbf; k++) {
      dt_bface *f = &s->bf[k];
      uint32_t t = f->inner >> 2, n = f->outer >> 2;
      if (!(T->flags[t] & DT_F_CAVITY)) continue;
      if (T->flags[n] & DT_F_CAVITY) { /* a blocked face inside the cavity */
        uint32_t out = n == start ? t : n;
        if (out == start) return 1;
        T->flags[out] &= (uint8_t)~DT_F_CAVITY;
        changed = 1;
        continue;
      }
      if (f->v[0] == DT_INF || f->v[1] == DT_INF || f->v[2] == DT_INF) continue;
      if (dt_orient_pt(&T->w->pst, dt_point(T, f->v[0]), dt_point(T, f->v[1]), dt_point(T, f->v[2]), p,
                    T->seps3) > 0)
        continue;
      if (t == start) return 1;
      T->flags[t] &= (uint8_t)~DT_F_CAVITY;
      changed = 1;
    }
    if (!changed) return 0;
    *shrunk = 1;
    /* keep the component of start: flood fill over unblocked internal faces,
     * collecting the kept tets in newt */
    if (dt_grow(T, (void **)&s->newt, &s->cap_newt, s->ncav, sizeof(uint32_t))) {
      *st = CDT3_ELIMIT;
      return 0;
    }
    for (size_t k = 0; k < s->ncav; k++)
      if (T->flags[s->cav[k]] & DT_F_CAVITY) T->flags[s->cav[k]] |= DT_F_SEEN;
    size_t top = 0, keep = 0;
    T->flags[start] &= (uint8_t)~DT_F_SEEN;
    s->stack[top++] = start;
    while (top) {
      uint32_t t = s->stack[--top];
      s->newt[keep++] = t;
      for (int i = 0; i < 4; i++) {
        uint32_t n = dt_nbr(T, t, i);
        if ((T->flags[n] & DT_F_SEEN) && !blocked(b, T, t, i)) {
          T->flags[n] &= (uint8_t)~DT_F_SEEN;
          s->stack[top++] = n;
        }
      }
    }
    /* tets still SEEN were cut off from start */
    for (size_t k = 0; k < s->ncav; k++)
      if (T->flags[s->cav[k]] & DT_F_SEEN)
        T->flags[s->cav[k]] &= (uint8_t)~(DT_F_SEEN | DT_F_CAVITY);
    /* tets dropped earlier in this round lost DT_F_CAVITY already */
    memcpy(s->cav, s->newt, keep * sizeof(uint32_t));
    s->ncav = keep;
    if ((*st = rebuild_boundary(T, b))) return 0;
  }
}


cdt3_status dt_cavity_grow(dt_tess *T, uint32_t start, uint32_t pid, const dt_insert_opt *opt) {
  const double *p = dt_point(T, pid);
  block_t b = {0, opt->respect_flags, opt->block, opt->block_ud};
  b.blocking = b.respect_flags || b.block;
  return grow_cavity(T, start, p, pid, &b);
}

int dt_cavity_shrink(dt_tess *T, uint32_t start, uint32_t pid, const dt_insert_opt *opt,
                     int *shrunk, cdt3_status *st) {
  block_t b = {0, opt->respect_flags, opt->block, opt->block_ud};
  b.blocking = b.respect_flags || b.block;
  return shrink_cavity(T, start, dt_point(T, pid), &b, shrunk, st);
}

void dt_cavity_clear(dt_tess *T, int cavity) {
  dt_scratch *s = &T->w->s;
  for (size_t k = 0; k < s->nout; k++) T->flags[s->outl[k]] &= (uint8_t)~DT_F_OUTSIDE;
  s->nout = 0;
  if (cavity)
    for (size_t k = 0; k < s->ncav; k++) T->flags[s->cav[k]] &= (uint8_t)~DT_F_CAVITY;
}
