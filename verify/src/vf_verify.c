/* vf_verify.c -- the run: order of the checks, prerequisites, timing, results. */
#include "vf_verify.h"

#include "vf_geom.h"

#include "vf_util.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void vf_fail(vf_result *r, const char *fmt, ...) {
  r->status = VF_FAIL;
  if (r->nfail++ == 0) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->witness, sizeof r->witness, fmt, ap);
    va_end(ap);
  }
}

void vf_result_merge(vf_result *dst, const vf_result *src) {
  if (!src->nfail) return;
  if (!dst->nfail) memcpy(dst->witness, src->witness, sizeof dst->witness);
  dst->nfail += src->nfail;
  dst->status = VF_FAIL;
}

void vf_num_fork(vf_num *dst, const vf_num *src) {
  vf_num_init(dst);
  dst->filter_ok = src->filter_ok;
}

void vf_num_merge(vf_num *dst, const vf_num *src) {
  for (int i = 0; i < VF_NPRED; i++) {
    dst->n_filter[i] += src->n_filter[i];
    dst->n_exact[i] += src->n_exact[i];
  }
}

void vf_info(vf_result *r, const char *fmt, ...) {
  size_t n = strlen(r->info);
  if (n + 2 >= sizeof r->info) return;
  if (n) r->info[n++] = ' ';
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->info + n, sizeof r->info - n, fmt, ap);
  va_end(ap);
}

int vf_facet_normal(vf_state *st, uint32_t f, mpq_t out[3]) {
  uint32_t nf = st->plc->nfacets;
  if (!st->fnorm) {
    st->fnorm = vf_alloc(3 * (size_t)nf + 1, sizeof(mpq_t));
    st->fnorm_ok = vf_zalloc((size_t)nf + 1, 1);
    if (!st->fnorm || !st->fnorm_ok) {
      free(st->fnorm);
      free(st->fnorm_ok);
      st->fnorm = NULL;
      st->fnorm_ok = NULL;
      return -1;
    }
  }
  mpq_t *n = st->fnorm + 3 * (size_t)f;
  if (!st->fnorm_ok[f]) {
    for (int k = 0; k < 3; k++) mpq_init(n[k]);
    vf_facet_newell(st->plc, f, n);
    st->fnorm_ok[f] = 1;
  }
  for (int k = 0; k < 3; k++) mpq_set(out[k], n[k]);
  return 0;
}

size_t vf_sub_lower(const vf_state *st, uint64_t key) {
  size_t l = 0, h = st->nsub;
  while (l < h) {
    size_t mid = (l + h) / 2;
    if (st->sub_key[mid] < key)
      l = mid + 1;
    else
      h = mid;
  }
  return l;
}

double vf_carrier_tol(const vf_state *st, const double lo[3], const double hi[3]) {
  double d2 = 0, mag = 0;
  for (int k = 0; k < 3; k++) {
    double e = hi[k] - lo[k];
    d2 += e * e;
    if (fabs(lo[k]) > mag) mag = fabs(lo[k]);
    if (fabs(hi[k]) > mag) mag = fabs(hi[k]);
  }
  return st->opt->tol_rel * sqrt(d2) + ldexp(mag, VF_ULPS_LOG2);
}

double vf_seg_tol(const vf_state *st, const double *a, const double *b) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; k++) {
    lo[k] = a[k] < b[k] ? a[k] : b[k];
    hi[k] = a[k] < b[k] ? b[k] : a[k];
  }
  return vf_carrier_tol(st, lo, hi);
}

const char *vf_pt(const vf_state *st, uint32_t v, char *buf, size_t n) {
  if (v >= st->mesh->npoints) {
    snprintf(buf, n, "(no point)");
    return buf;
  }
  const double *p = st->mesh->xyz + 3 * (size_t)v;
  snprintf(buf, n, "%lld (%.17g, %.17g, %.17g)", vf_mesh_id(st->mesh, v), p[0], p[1],
           p[2]);
  return buf;
}

/* What S and F leave in st, moved aside while the other walk is tried. */
typedef struct sf_saved {
  uint32_t *chain_off, *chain, *vseg, *sub_seg, *fgroup;
  uint8_t *seg_state, *vfacet;
  uint64_t *sub_key;
  size_t nsub;
  uint32_t nmerged, nmerged_present, nmerged_angle, nwalk_choices, nmerged_groups;
  double seg_dev_abs, merge_dev_rel, merge_angle_dev, facet_dev_abs;
  uint32_t nunmerged_unsafe;
  int joined_mode, walk_finest, merge_audit;
  vf_result rs, rf;
} sf_saved;

/* Moves S's and F's results from st into sv (st's pointers NULL), or back. */
static void sf_move(vf_state *st, sf_saved *sv, int to_st) {
#define SF_MV(field)        \
  do {                      \
    if (to_st) {            \
      st->field = sv->field; \
    } else {                \
      sv->field = st->field; \
    }                       \
  } while (0)
  if (to_st) { /* what the retry left goes */
    free(st->chain_off);
    free(st->chain);
    free(st->vseg);
    free(st->sub_seg);
    free(st->fgroup);
    free(st->seg_state);
    free(st->vfacet);
    free(st->sub_key);
  }
  SF_MV(chain_off);
  SF_MV(chain);
  SF_MV(vseg);
  SF_MV(sub_seg);
  SF_MV(fgroup);
  SF_MV(seg_state);
  SF_MV(vfacet);
  SF_MV(sub_key);
  SF_MV(nsub);
  SF_MV(nmerged);
  SF_MV(nmerged_present);
  SF_MV(nmerged_angle);
  SF_MV(nwalk_choices);
  SF_MV(nmerged_groups);
  SF_MV(seg_dev_abs);
  SF_MV(merge_dev_rel);
  SF_MV(merge_angle_dev);
  SF_MV(facet_dev_abs);
  SF_MV(joined_mode);
  SF_MV(walk_finest);
  SF_MV(merge_audit);
  SF_MV(nunmerged_unsafe);
#undef SF_MV
  if (to_st) {
    st->res[VF_CS] = sv->rs;
    st->res[VF_CF] = sv->rf;
  } else {
    sv->rs = st->res[VF_CS];
    sv->rf = st->res[VF_CF];
    st->chain_off = st->chain = st->vseg = st->sub_seg = st->fgroup = NULL;
    st->seg_state = st->vfacet = NULL;
    st->sub_key = NULL;
    st->nsub = 0;
    st->nmerged = st->nmerged_present = st->nmerged_angle = st->nwalk_choices = 0;
    st->nmerged_groups = 0;
    st->seg_dev_abs = st->merge_dev_rel = st->merge_angle_dev = st->facet_dev_abs = 0;
    st->joined_mode = 0;
    st->nunmerged_unsafe = 0;
  }
}

/* F failed: S and F again another way, kept when both pass (each way
 * certifies the mesh), else the first results are restored. finest: after
 * a walk that took a segment's far endpoint beside Steiner candidates, the
 * walk through every such point (walk_finest); else, without claims, with
 * the unsafe members of merged groups kept apart (merge_audit). 0 ok, -1
 * out of memory. */
static int retry_sf(vf_state *st, int finest) {
  sf_saved sv;
  memset(&sv, 0, sizeof sv);
  int walk = st->walk_finest;
  sf_move(st, &sv, 0);
  if (finest)
    st->walk_finest = 1;
  else
    st->walk_finest = walk, st->merge_audit = 1;
  memset(&st->res[VF_CS], 0, sizeof st->res[VF_CS]);
  memset(&st->res[VF_CF], 0, sizeof st->res[VF_CF]);
  double t0 = vf_seconds();
  if (vf_check_s(st)) return -1;
  st->res[VF_CS].seconds = vf_seconds() - t0;
  if (st->res[VF_CS].status == VF_PASS) {
    t0 = vf_seconds();
    if (vf_check_f(st)) return -1;
    st->res[VF_CF].seconds = vf_seconds() - t0;
  }
  if (st->res[VF_CS].status == VF_PASS && st->res[VF_CF].status == VF_PASS) {
    st->res[VF_CS].seconds += sv.rs.seconds;
    st->res[VF_CF].seconds += sv.rf.seconds;
    free(sv.chain_off);
    free(sv.chain);
    free(sv.vseg);
    free(sv.sub_seg);
    free(sv.fgroup);
    free(sv.seg_state);
    free(sv.vfacet);
    free(sv.sub_key);
    return 0;
  }
  sf_move(st, &sv, 1);
  return 0;
}

static const char *NAMES = VF_CHECK_NAMES;

/* needs[c]: bit mask of the checks that must pass before check c means anything */
#define NP (1u << VF_CP)
static const unsigned NEEDS[VF_NCHECKS] = {
    0,                                                       /* P */
    NP,                                                      /* V */
    NP | (1u << VF_CV),                                      /* T */
    NP | (1u << VF_CV) | (1u << VF_CT),                      /* S */
    NP | (1u << VF_CV) | (1u << VF_CT) | (1u << VF_CS),      /* F */
    NP | (1u << VF_CV) | (1u << VF_CT),                      /* D */
    NP | (1u << VF_CV) | (1u << VF_CT) | (1u << VF_CS) | (1u << VF_CF), /* N */
    NP | (1u << VF_CV) | (1u << VF_CT) | (1u << VF_CS) | (1u << VF_CF) | (1u << VF_CN), /* R */
};
#undef NP

int vf_run(vf_state *st, const vf_opts *opt, const vf_plc *plc, const vf_mesh *mesh,
           char *err, size_t errlen) {
  memset(st, 0, sizeof *st);
  st->opt = opt;
  st->plc = plc;
  st->mesh = mesh;
  vf_num_init(&st->num);
  vf_num_range(&st->num, mesh->xyz, 3 * (size_t)mesh->npoints);
  vf_num_range(&st->num, plc->xyz, 3 * (size_t)plc->npoints);
  vf_num_range(&st->num, plc->fhole_xyz, 3 * (size_t)plc->fhole[plc->nfacets]);
  vf_num_range(&st->num, plc->vhole_xyz, 3 * (size_t)plc->nvholes);
  vf_num_range(&st->num, plc->region_xyz, 3 * (size_t)plc->nregions);
  if (opt->no_filter) st->num.filter_ok = 0;
  st->diag = plc->diag;
  if (!(st->diag > 0) && mesh->npoints) {
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) lo[k] = hi[k] = mesh->xyz[k];
    for (uint32_t v = 0; v < mesh->npoints; v++)
      for (int k = 0; k < 3; k++) {
        double x = mesh->xyz[3 * (size_t)v + k];
        if (x < lo[k]) lo[k] = x;
        if (x > hi[k]) hi[k] = x;
      }
    st->diag = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  }
  st->tol_abs = opt->tol_rel * st->diag;
  st->claims = mesh->has_claims && !opt->ignore_claims;
  int (*fn[VF_NCHECKS])(vf_state *) = {vf_check_p, vf_check_v, vf_check_t, vf_check_s, vf_check_f,
                                       vf_check_d, vf_check_n, vf_check_r};
  for (int c = 0; c < VF_NCHECKS; c++) {
    vf_result *r = &st->res[c];
    unsigned bad = 0;
    for (int p = 0; p < c; p++)
      if ((NEEDS[c] >> p & 1) && st->res[p].status != VF_PASS) bad |= 1u << p;
    if (opt->skip_p && c == VF_CP) {
      r->status = VF_PASS;
      snprintf(r->info, sizeof r->info, "not_run=skip_p");
      continue;
    }
    if (opt->plc_only && c != VF_CP) {
      r->status = VF_SKIP;
      snprintf(r->skip, sizeof r->skip, "--plc-only");
      continue;
    }
    if (bad) {
      r->status = VF_SKIP;
      size_t n = 0;
      for (int p = 0; p < c; p++)
        if (bad >> p & 1) {
          n += (size_t)snprintf(r->skip + n, sizeof r->skip - n, "%s%c", n ? "," : "", NAMES[p]);
          if (n >= sizeof r->skip) break;
        }
      if (n < sizeof r->skip) snprintf(r->skip + n, sizeof r->skip - n, " %s", "failed");
      continue;
    }
    double t0 = vf_seconds();
    r->status = VF_PASS;
    if (fn[c](st)) {
      snprintf(err, errlen, "check %c: out of memory", NAMES[c]);
      return -1;
    }
    r->seconds = vf_seconds() - t0;
    if (c == VF_CF && r->status != VF_PASS && st->nwalk_choices && !st->walk_finest &&
        retry_sf(st, 1)) {
      snprintf(err, errlen, "check F: out of memory");
      return -1;
    }
    if (c == VF_CF && r->status != VF_PASS && !st->claims && st->audit_unsafe && !st->merge_audit &&
        retry_sf(st, 0)) {
      snprintf(err, errlen, "check F: out of memory");
      return -1;
    }
  }
  return 0;
}

int vf_all_pass(const vf_state *st) {
  for (int c = 0; c < VF_NCHECKS; c++)
    if (st->res[c].status != VF_PASS) return 0;
  return 1;
}

void vf_free(vf_state *st) {
  vf_num_clear(&st->num);
  for (uint32_t f = 0; st->fnorm && f < st->plc->nfacets; f++)
    if (st->fnorm_ok[f])
      for (int k = 0; k < 3; k++) mpq_clear(st->fnorm[3 * (size_t)f + k]);
  free(st->fnorm);
  free(st->fnorm_ok);
  free(st->plc2mesh);
  free(st->mesh2plc);
  free(st->used);
  vf_topo_free(&st->topo);
  free(st->chain_off);
  free(st->chain);
  free(st->seg_state);
  free(st->vseg);
  free(st->sub_key);
  free(st->sub_seg);
  free(st->fgroup);
  free(st->vfacet);
  free(st->kind);
  memset(st, 0, sizeof *st);
}
