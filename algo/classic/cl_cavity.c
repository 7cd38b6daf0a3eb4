/* cl_cavity.c -- the cavity retetrahedralization of the classic algorithm.
 *
 * The cavity C (the crossing tets of the missing region R) is split by ONE
 * plane: that of the region's first subface s = (a, b, c). Region vertices
 * are on it (they belong to both halves); every other vertex of C is above
 * (orient3d(a, b, c, v) > 0) or below. A vertex exactly on the plane, a
 * boundary face of C with vertices on both sides or with only region
 * vertices, makes the classification inconsistent: CDT3_EFAIL. On a planar
 * facet this never happens; next to a warped facet it does -- the failure of
 * the old algorithm the new one removes.
 *
 * Each half H (top, bottom) is bounded by its boundary faces of C and by the
 * region's subfaces. Its vertex set V(H) is tetrahedralized (Delaunay, the
 * same symbolic perturbation as T: points in ascending id order), and every
 * bounding face must be a face of DT(V(H)). A missing boundary face of C
 * enlarges the cavity by the tet of T behind it (its fourth vertex must be
 * on H's side or a region vertex, else the classification fails); a missing
 * region subface or a missing subface of another facet is a failure. When all
 * faces are present, the tets of DT(V(H)) inside H are collected by a flood
 * from the bounding faces, both halves are checked to keep every subface,
 * subsegment and vertex that C held, and they replace C in T (dt_replace,
 * which checks that they fill C exactly), the region's subfaces marked. */
#include "classic.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CL_MAX_ROUNDS 200
#define CL_MAX_CAVITY 200000

typedef struct half {
  cl_vec face;  /* 5 per boundary face of C on this side: x y z (C on the positive side), tet behind, constraint */
  cl_vec verts; /* ascending */
  cl_vec inner; /* local tet of the half's DT inside each bounding face (faces of C first, then the region's) */
  dt_tess S;
  int have;
} half;

typedef struct work {
  half h[2];
  cl_vec icon;  /* 3 per constraint face inside C (sorted) */
  cl_vec all;   /* vertices of C */
  cl_vec grow;  /* tets to add */
  cl_vec newv;  /* 4 per new tet */
  cl_vec tstack;
  uint8_t *newflags;
  size_t cap_flags;
  cl_hash hf, hx;
} work;

static void sort3(const uint32_t *v, uint32_t o[3]) {
  uint32_t a = v[0], b = v[1], c = v[2], t;
  if (a > b) t = a, a = b, b = t;
  if (b > c) t = b, b = c, c = t;
  if (a > b) t = a, a = b, b = t;
  o[0] = a, o[1] = b, o[2] = c;
}

static int cmp_u32(const void *a, const void *b) {
  uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
  return x < y ? -1 : x > y;
}

static cdt3_status fail(cl_state *st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static cdt3_status fail(cl_state *st, const char *fmt, ...) {
  char nm[400], what[400];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  return core_error(st->ctx, CDT3_EFAIL, "%s: %s", cl_facet_name(st, st->facet, nm, sizeof nm), what);
}

#define ONEPLANE "cavity vertices cannot be classified against one plane: "
#define ID(v) ((v) + (uint32_t)st->pp->plc->firstnumber)

/* Class of vertex v: 0 region vertex, +1 above, -1 below; 2 on the plane. */
static int classify(cl_state *st, const uint32_t *pl, uint32_t v) {
  if (cl_is(&st->vmark, v)) return st->vcls[v];
  const dt_tess *T = st->T;
  int o = pred_orient3d(dt_point(T, pl[0]), dt_point(T, pl[1]), dt_point(T, pl[2]), dt_point(T, v));
  if (!o) return 2;
  cl_set(&st->vmark, v);
  st->vcls[v] = (int8_t)o;
  return o;
}

/* Boundary faces of C by side, constraint faces inside C, vertex sets. */
static cdt3_status collect(cl_state *st, const uint32_t *pl, work *w) {
  dt_tess *T = st->T;
  cdt3_ctx *ctx = st->ctx;
  cdt3_status r = CDT3_OK;
  w->h[0].face.n = w->h[1].face.n = w->icon.n = w->all.n = 0;
  for (size_t k = 0; !r && k < st->cav.n; k++) {
    uint32_t t = st->cav.a[k];
    const uint32_t *q = T->vert + 4 * (size_t)t;
    for (int c = 0; !r && c < 4; c++) {
      if (classify(st, pl, q[c]) == 2)
        return fail(st, ONEPLANE "point %u lies on the plane of subface %u-%u-%u", ID(q[c]), ID(pl[0]), ID(pl[1]),
                    ID(pl[2]));
      r = cl_push(ctx, &w->all, q[c]);
    }
    for (int i = 0; !r && i < 4; i++) {
      uint32_t u = dt_nbr(T, t, i);
      uint32_t f[3] = {q[dt_face_vert[i][0]], q[dt_face_vert[i][1]], q[dt_face_vert[i][2]]};
      if (cl_is(&st->cmark, u)) {
        if (u > t && dt_constraint(T, t, i)) {
          uint32_t s3[3];
          sort3(f, s3);
          for (int j = 0; !r && j < 3; j++) r = cl_push(ctx, &w->icon, s3[j]);
        }
        continue;
      }
      int side = 0;
      for (int j = 0; j < 3; j++) {
        int x = st->vcls[f[j]];
        if (!x) continue;
        if (side && x != side)
          return fail(st, ONEPLANE "the cavity face %u-%u-%u has vertices on both sides of the plane of subface %u-%u-%u",
                      ID(f[0]), ID(f[1]), ID(f[2]), ID(pl[0]), ID(pl[1]), ID(pl[2]));
        side = x;
      }
      if (!side)
        return fail(st, ONEPLANE "the cavity face %u-%u-%u has only vertices of the region", ID(f[0]), ID(f[1]),
                    ID(f[2]));
      cl_vec *F = &w->h[side > 0 ? 0 : 1].face;
      for (int j = 0; !r && j < 3; j++) r = cl_push(ctx, F, f[j]);
      if (!r) r = cl_push(ctx, F, u);
      if (!r) r = cl_push(ctx, F, (uint32_t)dt_constraint(T, t, i));
    }
  }
  if (r) return r;
  for (size_t k = 0; !r && k < st->rverts.n; k++) r = cl_push(ctx, &w->all, st->rverts.a[k]);
  if (r) return r;
  qsort(w->all.a, w->all.n, sizeof(uint32_t), cmp_u32);
  size_t m = 0;
  for (size_t k = 0; k < w->all.n; k++)
    if (!m || w->all.a[k] != w->all.a[m - 1]) w->all.a[m++] = w->all.a[k];
  w->all.n = m;
  for (int h = 0; h < 2; h++) {
    w->h[h].verts.n = 0;
    for (size_t k = 0; !r && k < m; k++) {
      int x = st->vcls[w->all.a[k]];
      if (x == 0 || x == (h ? -1 : 1)) r = cl_push(ctx, &w->h[h].verts, w->all.a[k]);
    }
  }
  return r;
}

static uint32_t local_of(const half *H, uint32_t g) {
  const uint32_t *p = bsearch(&g, H->verts.a, H->verts.n, sizeof(uint32_t), cmp_u32);
  return p ? (uint32_t)(p - H->verts.a) : CL_NONE;
}

/* Delaunay tetrahedralization of the half's vertices, without touching the
 * run's event counters. */
static cdt3_status build_half(cl_state *st, half *H) {
  cdt3_ctx *ctx = st->ctx;
  size_t n = H->verts.n;
  double *xyz = core_malloc(ctx, (3 * n + 1) * sizeof(double));
  if (!xyz) return CDT3_ELIMIT;
  for (size_t k = 0; k < n; k++) memcpy(xyz + 3 * k, dt_point(st->T, H->verts.a[k]), 3 * sizeof(double));
  cdt3_event *saved = core_malloc(ctx, sizeof ctx->events);
  size_t nsaved = ctx->nevents;
  if (!saved) {
    core_free(ctx, xyz);
    return CDT3_ELIMIT;
  }
  memcpy(saved, ctx->events, sizeof ctx->events);
  cdt3_status r = dt_init(&H->S, ctx, xyz, (uint32_t)n, 1);
  H->have = !r;
  if (!r) r = dt_build(&H->S, NULL);
  if (!r) r = dt_vmap_build(&H->S);
  memcpy(ctx->events, saved, sizeof ctx->events);
  ctx->nevents = nsaved;
  core_free(ctx, saved);
  core_free(ctx, xyz);
  st->n_half_dts++;
  if (r == CDT3_EINPUT) return fail(st, ONEPLANE "a half of the cavity is flat"); /* its points span no volume */
  return r;
}

/* The tet of S on the positive side of face (x, y, z) (local ids): 1 and
 * *in; 0 when the face is missing; -1 when that side is outside the hull. */
static int inner_tet(dt_tess *S, uint32_t x, uint32_t y, uint32_t z, uint32_t *in) {
  uint32_t t;
  int fi;
  if (!dt_find_face(S, x, y, z, &t, &fi)) return 0;
  const uint32_t *q = S->vert + 4 * (size_t)t;
  uint32_t p0 = q[dt_face_vert[fi][0]], p1 = q[dt_face_vert[fi][1]], p2 = q[dt_face_vert[fi][2]];
  int even = (p0 == x && p1 == y && p2 == z) || (p0 == y && p1 == z && p2 == x) || (p0 == z && p1 == x && p2 == y);
  uint32_t u = even ? t : dt_nbr(S, t, fi);
  if (dt_is_ghost(S, u)) return -1;
  *in = u;
  return 1;
}

/* Looks up every bounding face of half h: missing faces of C go to w->grow. */
static cdt3_status check_half(cl_state *st, work *w, int h) {
  half *H = &w->h[h];
  cdt3_ctx *ctx = st->ctx;
  H->inner.n = 0;
  cdt3_status r = CDT3_OK;
  for (size_t k = 0; !r && k < H->face.n; k += 5) {
    const uint32_t *f = H->face.a + k;
    uint32_t in;
    int x = inner_tet(&H->S, local_of(H, f[0]), local_of(H, f[1]), local_of(H, f[2]), &in);
    if (x < 0) return fail(st, ONEPLANE "the %s half of the cavity is not closed", h ? "bottom" : "top");
    if (x == 0) {
      if (f[4]) /* a recovered subface: the cavity may not swallow it */
        return fail(st, "the cavity would cross the recovered subface %u-%u-%u", ID(f[0]), ID(f[1]), ID(f[2]));
      r = cl_push(ctx, &w->grow, f[3]);
      continue;
    }
    r = cl_push(ctx, &H->inner, in);
  }
  for (size_t k = 0; !r && k < st->reg.n; k++) {
    const uint32_t *v = st->sv + 3 * (size_t)st->reg.a[k];
    uint32_t a = local_of(H, v[0]), b = local_of(H, v[1]), c = local_of(H, v[2]), in;
    int x = h ? inner_tet(&H->S, a, c, b, &in) : inner_tet(&H->S, a, b, c, &in);
    if (x <= 0)
      return fail(st, ONEPLANE "subface %u-%u-%u is not a face of the Delaunay tetrahedralization of the %s half",
                  ID(v[0]), ID(v[1]), ID(v[2]), h ? "bottom" : "top");
    r = cl_push(ctx, &H->inner, in);
  }
  return r;
}

/* Adds the tets of w->grow to C (each behind a missing face of half h's side). */
static cdt3_status enlarge(cl_state *st, const uint32_t *pl, work *w) {
  dt_tess *T = st->T;
  for (size_t k = 0; k < w->grow.n; k++) {
    uint32_t u = w->grow.a[k];
    if (cl_is(&st->cmark, u)) continue;
    if (dt_is_ghost(T, u)) return fail(st, "the cavity reaches the convex hull");
    const uint32_t *q = T->vert + 4 * (size_t)u;
    /* the new vertex must lie on the side of the half it enlarges: the side
     * of the face of C it is behind, i.e. that of any classified vertex of u */
    int side = 0, bad = 0;
    uint32_t nv = CL_NONE;
    for (int c = 0; c < 4; c++) {
      int x = cl_is(&st->vmark, q[c]) ? st->vcls[q[c]] : 3;
      if (x == 3) {
        nv = q[c];
        continue;
      }
      if (x && side && x != side) bad = 1;
      if (x) side = x;
    }
    if (nv != CL_NONE) {
      int x = classify(st, pl, nv);
      if (x == 2 || (x && side && x != side) || bad)
        return fail(st, ONEPLANE "cavity growth reached point %u on the other side of the plane of subface %u-%u-%u",
                    ID(nv), ID(pl[0]), ID(pl[1]), ID(pl[2]));
    } else if (bad) {
      return fail(st, ONEPLANE "cavity growth reached a tetrahedron across the plane of subface %u-%u-%u", ID(pl[0]),
                  ID(pl[1]), ID(pl[2]));
    }
    cl_set(&st->cmark, u);
    if (cl_push(st->ctx, &st->cav, u)) return CDT3_ELIMIT;
    st->n_enlarged++;
  }
  if (st->cav.n > CL_MAX_CAVITY) return fail(st, "the cavity grows beyond %d tetrahedra", CL_MAX_CAVITY);
  return CDT3_OK;
}

/* The tets of half h inside its bounding faces, appended to w->newv (global ids). */
static cdt3_status flood_half(cl_state *st, work *w, int h) {
  half *H = &w->h[h];
  dt_tess *S = &H->S;
  cdt3_ctx *ctx = st->ctx;
  cl_hash_clear(&w->hf);
  cdt3_status r = CDT3_OK;
  for (size_t k = 0; !r && k < H->face.n; k += 5) {
    uint32_t l[3] = {local_of(H, H->face.a[k]), local_of(H, H->face.a[k + 1]), local_of(H, H->face.a[k + 2])}, s3[3];
    sort3(l, s3);
    r = cl_hash_put(ctx, &w->hf, s3[0], s3[1], s3[2], 1);
  }
  for (size_t k = 0; !r && k < st->reg.n; k++) {
    const uint32_t *v = st->sv + 3 * (size_t)st->reg.a[k];
    uint32_t l[3] = {local_of(H, v[0]), local_of(H, v[1]), local_of(H, v[2])}, s3[3];
    sort3(l, s3);
    r = cl_hash_put(ctx, &w->hf, s3[0], s3[1], s3[2], 1);
  }
  uint8_t *seen = r ? NULL : core_calloc(ctx, (size_t)S->ntets + 1, 1);
  if (!r && !seen) r = CDT3_ELIMIT;
  w->tstack.n = 0;
  for (size_t k = 0; !r && k < H->inner.n; k++) {
    uint32_t t = H->inner.a[k];
    if (!seen[t]) seen[t] = 1, r = cl_push(ctx, &w->tstack, t);
  }
  while (!r && w->tstack.n) {
    uint32_t t = w->tstack.a[--w->tstack.n];
    const uint32_t *q = S->vert + 4 * (size_t)t;
    for (int c = 0; !r && c < 4; c++) r = cl_push(ctx, &w->newv, H->verts.a[q[c]]);
    for (int i = 0; !r && i < 4; i++) {
      uint32_t f[3] = {q[dt_face_vert[i][0]], q[dt_face_vert[i][1]], q[dt_face_vert[i][2]]}, s3[3];
      sort3(f, s3);
      if (cl_hash_get(&w->hf, s3[0], s3[1], s3[2]) != CL_NONE) continue;
      uint32_t u = dt_nbr(S, t, i);
      if (seen[u]) continue;
      if (dt_is_ghost(S, u)) {
        r = fail(st, ONEPLANE "the %s half of the cavity is not closed", h ? "bottom" : "top");
        break;
      }
      seen[u] = 1;
      r = cl_push(ctx, &w->tstack, u);
    }
  }
  core_free(ctx, seen);
  return r;
}

/* Constraint bits of the new tets, and the checks that they keep every
 * subface, subsegment and vertex of C. */
static cdt3_status check_and_flag(cl_state *st, work *w) {
  cdt3_ctx *ctx = st->ctx;
  dt_tess *T = st->T;
  size_t nnew = w->newv.n / 4;
  cdt3_status r = CDT3_OK;
  if (nnew > w->cap_flags && core_grow(ctx, (void **)&w->newflags, &w->cap_flags, nnew, 1)) return CDT3_ELIMIT;
  /* hf: constraint faces (value 1) ; hx: faces of the new tets (counts), then edges and vertices */
  cl_hash_clear(&w->hf);
  cl_hash_clear(&w->hx);
  for (size_t k = 0; !r && k < st->reg.n; k++) {
    uint32_t s3[3];
    sort3(st->sv + 3 * (size_t)st->reg.a[k], s3);
    r = cl_hash_put(ctx, &w->hf, s3[0], s3[1], s3[2], 1);
  }
  for (size_t k = 0; !r && k < w->icon.n; k += 3)
    r = cl_hash_put(ctx, &w->hf, w->icon.a[k], w->icon.a[k + 1], w->icon.a[k + 2], 1);
  static const int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (size_t t = 0; !r && t < nnew; t++) {
    const uint32_t *q = w->newv.a + 4 * t;
    uint8_t fl = 0;
    for (int i = 0; !r && i < 4; i++) {
      uint32_t f[3] = {q[dt_face_vert[i][0]], q[dt_face_vert[i][1]], q[dt_face_vert[i][2]]}, s3[3];
      sort3(f, s3);
      if (cl_hash_get(&w->hf, s3[0], s3[1], s3[2]) != CL_NONE) fl |= (uint8_t)(1u << i);
      uint32_t c = cl_hash_get(&w->hx, s3[0], s3[1], s3[2]);
      r = cl_hash_put(ctx, &w->hx, s3[0], s3[1], s3[2], c == CL_NONE ? 1 : c + 1);
    }
    for (int e = 0; !r && e < 6; e++) {
      uint32_t a = q[E[e][0]], b = q[E[e][1]];
      r = cl_hash_put(ctx, &w->hx, a < b ? a : b, a < b ? b : a, CL_NONE - 1, 1);
    }
    for (int c = 0; !r && c < 4; c++) r = cl_hash_put(ctx, &w->hx, q[c], CL_NONE - 1, CL_NONE - 1, 1);
    w->newflags[t] = fl;
  }
  if (r) return r;
  for (size_t k = 0; k < w->icon.n; k += 3)
    if (cl_hash_get(&w->hx, w->icon.a[k], w->icon.a[k + 1], w->icon.a[k + 2]) != 2)
      return fail(st, "the retetrahedralized cavity would lose the subface %u-%u-%u of another facet", ID(w->icon.a[k]),
                  ID(w->icon.a[k + 1]), ID(w->icon.a[k + 2]));
  for (size_t k = 0; k < w->all.n; k++)
    if (cl_hash_get(&w->hx, w->all.a[k], CL_NONE - 1, CL_NONE - 1) == CL_NONE)
      return fail(st, "the retetrahedralized cavity would lose point %u", ID(w->all.a[k]));
  const ct_segs *S = st->ss->sub;
  for (size_t k = 0; k < st->cav.n; k++) {
    const uint32_t *q = T->vert + 4 * (size_t)st->cav.a[k];
    for (int e = 0; e < 6; e++) {
      uint32_t a = q[E[e][0]], b = q[E[e][1]], i = ct_seg_find(S, a, b);
      if (i == PLC_NONE || (S->flags[i] & CT_SEG_DEAD)) continue;
      if (cl_hash_get(&w->hx, a < b ? a : b, a < b ? b : a, CL_NONE - 1) == CL_NONE)
        return fail(st, "the retetrahedralized cavity would lose the subsegment %u-%u", ID(a), ID(b));
    }
  }
  return CDT3_OK;
}

static void work_free(cdt3_ctx *ctx, work *w) {
  for (int h = 0; h < 2; h++) {
    cl_vec_free(ctx, &w->h[h].face);
    cl_vec_free(ctx, &w->h[h].verts);
    cl_vec_free(ctx, &w->h[h].inner);
    if (w->h[h].have) dt_free(&w->h[h].S);
  }
  cl_vec *v[] = {&w->icon, &w->all, &w->grow, &w->newv, &w->tstack};
  for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) cl_vec_free(ctx, v[k]);
  core_free(ctx, w->newflags);
  cl_hash_free(ctx, &w->hf);
  cl_hash_free(ctx, &w->hx);
}

cdt3_status cl_remesh_cavity(cl_state *st, uint32_t seed_sub) {
  cdt3_ctx *ctx = st->ctx;
  uint32_t pl[3];
  memcpy(pl, st->sv + 3 * (size_t)seed_sub, sizeof pl);
  work w;
  memset(&w, 0, sizeof w);
  cdt3_status r = CDT3_OK;
  for (int round = 0; !r; round++) {
    if (round == CL_MAX_ROUNDS) {
      r = fail(st, "the cavity does not close after %d enlargements", CL_MAX_ROUNDS);
      break;
    }
    if ((r = collect(st, pl, &w))) break;
    w.grow.n = 0;
    for (int h = 0; !r && h < 2; h++) {
      if (w.h[h].have) dt_free(&w.h[h].S), w.h[h].have = 0;
      r = build_half(st, &w.h[h]);
      if (!r) r = check_half(st, &w, h);
    }
    if (r) break;
    if (!w.grow.n) break;
    r = enlarge(st, pl, &w);
  }
  if (!r) {
    w.newv.n = 0;
    r = flood_half(st, &w, 0);
    if (!r) r = flood_half(st, &w, 1);
  }
  if (!r) r = check_and_flag(st, &w);
  if (!r) {
    if (st->cav.n > st->max_cavity) st->max_cavity = st->cav.n;
    r = dt_replace(st->T, st->cav.a, (uint32_t)st->cav.n, w.newv.a, (uint32_t)(w.newv.n / 4), w.newflags, NULL);
    if (r == CDT3_EFAIL) r = fail(st, ONEPLANE "the two halves do not fill the cavity (%s)", cdt3_ctx_error(ctx));
  }
  for (size_t k = 0; !r && k < st->reg.n; k++) {
    uint32_t s = st->reg.a[k], t;
    const uint32_t *v = st->sv + 3 * (size_t)s;
    int i;
    if (!dt_find_face(st->T, v[0], v[1], v[2], &t, &i) || !dt_constraint(st->T, t, i))
      r = fail(st, "subface %u-%u-%u is missing after its cavity was filled (internal error)", ID(v[0]), ID(v[1]),
               ID(v[2]));
    else
      st->sdone[s] = 1;
  }
  work_free(ctx, &w);
  return r;
}
