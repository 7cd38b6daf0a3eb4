/* dt_walk.c -- point location: the visibility walk and dt_locate. */
#include "dt_internal.h"

#include <math.h>

/* ---------------------------------------------------------------- walk */

uint32_t dt_walk_w(dt_tess *T, dt_worker *W, const double *p, uint32_t t, double seps) {
  return dt_walk_in(T, W, p, t, seps, 0);
}

uint32_t dt_walk(dt_tess *T, const double *p, uint32_t t, double seps) {
  return dt_walk_w(T, T->w, p, t, seps);
}

dt_loc dt_locate(dt_tess *T, const double p[3], uint32_t hint, uint32_t *tet, int *index,
                 int *index2) {
  uint32_t t = hint != DT_NONE ? hint : T->last;
  if (t == DT_NONE || t >= T->ntets || dt_is_dead(T, t)) {
    for (t = 0; t < T->ntets && (dt_is_dead(T, t) || dt_is_ghost(T, t)); t++) {
    }
  }
  double seps = dt_in_box(T, p) ? T->seps3 : INFINITY;
  t = dt_walk(T, p, t, seps);
  *tet = t;
  *index = *index2 = -1;
  if (dt_is_ghost(T, t)) return DT_LOC_OUTSIDE;
  const uint32_t *tv = T->vert + 4 * t;
  for (int i = 0; i < 4; i++) {
    const double *q = dt_point(T, tv[i]);
    if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2]) {
      *index = i;
      return DT_LOC_VERTEX;
    }
  }
  int zero[4], nz = 0;
  for (int i = 0; i < 4; i++) {
    const uint8_t *f = dt_face_vert[i];
    if (dt_orient_pt(&T->w->pst, dt_point(T, tv[f[0]]), dt_point(T, tv[f[1]]), dt_point(T, tv[f[2]]), p, seps) == 0)
      zero[nz++] = i;
  }
  if (nz == 0) return DT_LOC_INSIDE;
  if (nz == 1) {
    *index = zero[0];
    return DT_LOC_FACE;
  }
  /* on two face planes: the edge shared by those faces joins the other two
   * vertices (three zeros would make p a vertex, handled above) */
  int a = -1, b = -1;
  for (int i = 0; i < 4; i++)
    if (i != zero[0] && i != zero[1]) {
      if (a < 0)
        a = i;
      else
        b = i;
    }
  *index = a;
  *index2 = b;
  return DT_LOC_EDGE;
}

