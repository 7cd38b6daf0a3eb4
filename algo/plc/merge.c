/* merge.c -- the facet-merging decision (definition in prep.h): which
 * segments between two nearly coplanar input facets are removed, and the
 * resulting groups of input facets. Floating-point on purpose: this is the
 * one place a tolerance belongs. */
#include "prep.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Newell normal of polygon v[0..n), on coordinates relative to v[0]. */
static void newell(const cdt3_plc *plc, const uint32_t *rep, const uint32_t *v, uint32_t n,
                   double out[3]) {
  out[0] = out[1] = out[2] = 0;
  if (n < 3) return;
  const double *o = plc->xyz + 3 * (size_t)rep[v[0]];
  for (uint32_t i = 0; i < n; i++) {
    const double *p = plc->xyz + 3 * (size_t)rep[v[i]];
    const double *q = plc->xyz + 3 * (size_t)rep[v[(i + 1) % n]];
    double a[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    double b[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]};
    out[0] += a[1] * b[2] - a[2] * b[1];
    out[1] += a[2] * b[0] - a[0] * b[2];
    out[2] += a[0] * b[1] - a[1] * b[0];
  }
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static int one_poly(const cdt3_plc *plc, uint32_t f) { return plc->facet_poly[f + 1] - plc->facet_poly[f] == 1; }

/* Facet normal: sum of its polygons' Newell normals, each signed to agree
 * with the first polygon of largest norm. poly: the Newell normal of f's
 * polygon when f has exactly one (what edge_side needs), else untouched. */
static void facet_normal(const cdt3_plc *plc, const uint32_t *rep, uint32_t f, double out[3],
                         double poly[3]) {
  if (one_poly(plc, f)) {
    /* the sum below for one polygon: its normal n with the sign s = 1 */
    uint32_t p = plc->facet_poly[f];
    newell(plc, rep, plc_poly_verts(plc, p), plc_poly_nverts(plc, p), poly);
    for (int d = 0; d < 3; d++) out[d] = 0.0 + poly[d];
    return;
  }
  double best = -1, ref[3] = {0, 0, 0};
  for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++) {
    double n[3];
    newell(plc, rep, plc_poly_verts(plc, p), plc_poly_nverts(plc, p), n);
    double l = dot3(n, n);
    if (l > best) best = l, memcpy(ref, n, sizeof ref);
  }
  out[0] = out[1] = out[2] = 0;
  for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++) {
    double n[3];
    newell(plc, rep, plc_poly_verts(plc, p), plc_poly_nverts(plc, p), n);
    double s = dot3(n, ref) < 0 ? -1 : 1;
    for (int d = 0; d < 3; d++) out[d] += s * n[d];
  }
}

#define MERGE_MARGIN 1e-3

/* The side of facet f at its edge {a, b} (representatives): n x d for the
 * first polygon of f holding the edge, n its Newell normal and d the edge as
 * the polygon runs. Zero when no polygon of >= 3 vertices holds it. poly:
 * the Newell normal of f's polygon when f has exactly one (facet_normal),
 * else NULL. */
static void edge_side(const cdt3_plc *plc, const uint32_t *rep, uint32_t f, uint32_t a, uint32_t b,
                      const double *poly, double out[3]) {
  out[0] = out[1] = out[2] = 0;
  for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++) {
    uint32_t n = plc_poly_nverts(plc, p);
    const uint32_t *v = plc_poly_verts(plc, p);
    if (n < 3) continue;
    for (uint32_t i = 0; i < n; i++) {
      uint32_t x = rep[v[i]], y = rep[v[(i + 1) % n]];
      if (!((x == a && y == b) || (x == b && y == a))) continue;
      double nn[3];
      if (poly)
        memcpy(nn, poly, sizeof nn);
      else
        newell(plc, rep, v, n, nn);
      const double *px = plc->xyz + 3 * (size_t)x, *py = plc->xyz + 3 * (size_t)y;
      double d[3] = {py[0] - px[0], py[1] - px[1], py[2] - px[2]};
      out[0] = nn[1] * d[2] - nn[2] * d[1];
      out[1] = nn[2] * d[0] - nn[0] * d[2];
      out[2] = nn[0] * d[1] - nn[1] * d[0];
      return;
    }
  }
}

typedef struct cand {
  uint32_t f, g, s;
} cand;

static uint32_t uf_find(uint32_t *parent, uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/* Appends the distinct vertices of facet f to vs (stamp marks those seen). */
static void facet_verts(const cdt3_plc *plc, const uint32_t *rep, uint32_t f, uint32_t *stamp,
                        uint32_t mark, uint32_t *vs, uint32_t *nvs) {
  for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++)
    for (uint32_t i = 0; i < plc_poly_nverts(plc, p); i++) {
      uint32_t v = rep[plc_poly_verts(plc, p)[i]];
      if (stamp[v] != mark) stamp[v] = mark, vs[(*nvs)++] = v;
    }
}

/* How far facet f's vertices are from one line: the largest distance to
 * the line through v0's farthest vertex p and p's farthest vertex q (a
 * diameter within a factor 2). A facet that is thin at the scale of a merge
 * test -- within twice that test's tolerance of a line -- is a nearly
 * zero-area sliver within the tolerance of every plane through that line,
 * so the coplanarity test says nothing about it: merged, it can fold onto its
 * group or pinch the group's polygon to a width below the tolerance, and the
 * later exact steps then see a region that is not what the members tile.
 * Never merged. Rounding only moves the threshold a little, and either answer
 * is safe: not merging is always allowed. */
static double line_dev(const cdt3_plc *plc, const uint32_t *rep, uint32_t f) {
  const uint32_t *v = plc->vert + plc->poly_vert[plc->facet_poly[f]];
  uint32_t n = plc->poly_vert[plc->facet_poly[f + 1]] - plc->poly_vert[plc->facet_poly[f]];
  if (n < 3) return INFINITY;
#define X(i) (plc->xyz + 3 * (size_t)rep[v[i]])
  uint32_t ip = 0, iq = 0;
  double best = -1;
  for (uint32_t i = 0; i < n; i++) {
    const double *x = X(i);
    double e[3] = {x[0] - X(0)[0], x[1] - X(0)[1], x[2] - X(0)[2]};
    if (dot3(e, e) > best) best = dot3(e, e), ip = i;
  }
  best = -1;
  for (uint32_t i = 0; i < n; i++) {
    const double *x = X(i), *p = X(ip);
    double e[3] = {x[0] - p[0], x[1] - p[1], x[2] - p[2]};
    if (dot3(e, e) > best) best = dot3(e, e), iq = i;
  }
  const double *p = X(ip), *q = X(iq);
  double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
  double lu = sqrt(dot3(u, u));
  if (!(lu > 0)) return 0;
  double dev = 0;
  for (uint32_t i = 0; i < n; i++) {
    const double *x = X(i);
    double e[3] = {x[0] - p[0], x[1] - p[1], x[2] - p[2]};
    double c[3] = {e[1] * u[2] - e[2] * u[1], e[2] * u[0] - e[0] * u[2], e[0] * u[1] - e[1] * u[0]};
    double dl = sqrt(dot3(c, c)) / lu;
    if (dl > dev) dev = dl;
  }
#undef X
  return dev;
}

/* The coplanarity test of F u G; returns 1 to merge and the relative
 * deviation (*rel, also when 0 is returned, unless thin); *thin: bit 0 (1)
 * when F, bit 1 (2) when G is thin at the scale of this test (line
 * deviations lf, lg; then 0 is returned). */
static int coplanar_pair(const cdt3_plc *plc, const uint32_t *rep, const double *normals, uint32_t f,
                         uint32_t g, double lf, double lg, double tol, uint32_t *stamp, uint32_t mark,
                         uint32_t *vs, double *rel, int *thin) {
  uint32_t nv = 0;
  facet_verts(plc, rep, f, stamp, mark, vs, &nv);
  facet_verts(plc, rep, g, stamp, mark, vs, &nv);
  const double *nf = normals + 3 * (size_t)f, *ng = normals + 3 * (size_t)g;
  double s = dot3(nf, ng) < 0 ? -1 : 1;
  double n[3] = {nf[0] + s * ng[0], nf[1] + s * ng[1], nf[2] + s * ng[2]};
  double len = sqrt(dot3(n, n));
  *rel = INFINITY;
  if (!(len > 0) || !isfinite(len)) return 0;
  double c[3] = {0, 0, 0}, lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (uint32_t i = 0; i < nv; i++) {
    const double *p = plc->xyz + 3 * (size_t)vs[i];
    for (int d = 0; d < 3; d++) {
      c[d] += p[d];
      if (i == 0 || p[d] < lo[d]) lo[d] = p[d];
      if (i == 0 || p[d] > hi[d]) hi[d] = p[d];
    }
  }
  for (int d = 0; d < 3; d++) c[d] /= nv;
  double diag[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  double L = sqrt(dot3(diag, diag));
  *thin = (lf <= 2 * tol * L) | (lg <= 2 * tol * L) << 1;
  if (*thin) return 0;
  double dev = 0;
  for (uint32_t i = 0; i < nv; i++) {
    const double *p = plc->xyz + 3 * (size_t)vs[i];
    double q[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    double e = fabs(dot3(q, n)) / len;
    if (e > dev) dev = e;
  }
  *rel = L > 0 ? dev / L : 0;
  /* Within MERGE_MARGIN of the threshold the rounding of this computation
   * could disagree with the exact criterion (cdt3-verify decides it in
   * rationals): such pairs are not merged, which is always safe. */
  return dev <= tol * L * (1 - MERGE_MARGIN);
}

/* A facet of one polygon of 3 vertices (the angle rule's facets: their side
 * of a segment is their polygon's, as cdt3-verify takes it, and the exact
 * merge audit checks every triangle member for folds). */
static int triangle_facet(const cdt3_plc *plc, uint32_t f) {
  return plc->facet_poly[f + 1] - plc->facet_poly[f] == 1 && plc_poly_nverts(plc, plc->facet_poly[f]) == 3;
}

/* The dihedral angle's deviation from flat, in radians, of two facets at
 * their common segment, from their sides sf, sg there (edge_side: the
 * directions into the facets); INFINITY when undefined, and when y / x
 * exceeds lim (see far_tan: then the angle fails the caller's bound). */
static double flat_dev(const double *sf, const double *sg, double lim) {
  double c[3] = {sf[1] * sg[2] - sf[2] * sg[1], sf[2] * sg[0] - sf[0] * sg[2], sf[0] * sg[1] - sf[1] * sg[0]};
  double x = -dot3(sf, sg), y = sqrt(dot3(c, c));
  if (!(x > 0) || !isfinite(y)) return INFINITY;
  if (y / x > lim) return INFINITY;
  return atan2(y, x);
}

/* A ratio y / x above which atan2(y, x) exceeds the bound b (the angle
 * rule's theta (1 - MERGE_MARGIN)) by far more than any rounding: tan(b)
 * with 0.1 % to spare, for 0 < b < 1.5 (else INFINITY: no such shortcut).
 * fl(y / x) > lim gives y / x > tan(b) (1 + 9e-4), so atan(y / x) > b +
 * 4.4e-4 sin(2 b) > b + 4e-5 b, while atan2 errs by about an ulp on the
 * same x and y: the rule refuses such a pair. */
static double far_tan(double b) { return b > 0 && b < 1.5 ? tan(b) * 1.001 : INFINITY; }

/* TetGen 1.4.2's coplanarity measure of triangles abc and abd (facets f, g at
 * segment {a, b}, representatives): |det(b - a, c - a, d - a)| / l^3, l the
 * mean of the six edge lengths; INFINITY when undefined. */
static double tg142_coplanarity(const cdt3_plc *plc, const uint32_t *rep, uint32_t f, uint32_t g, uint32_t a,
                                uint32_t b) {
  const uint32_t *vf = plc_poly_verts(plc, plc->facet_poly[f]), *vg = plc_poly_verts(plc, plc->facet_poly[g]);
  uint32_t c = PLC_NONE, d = PLC_NONE;
  for (int i = 0; i < 3; i++) {
    if (rep[vf[i]] != a && rep[vf[i]] != b) c = rep[vf[i]];
    if (rep[vg[i]] != a && rep[vg[i]] != b) d = rep[vg[i]];
  }
  if (c == PLC_NONE || d == PLC_NONE) return INFINITY;
  const double *P[4] = {plc->xyz + 3 * (size_t)a, plc->xyz + 3 * (size_t)b, plc->xyz + 3 * (size_t)c,
                        plc->xyz + 3 * (size_t)d};
  double e[3][3], l = 0;
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++) e[i][k] = P[i + 1][k] - P[0][k];
  for (int i = 0; i < 4; i++)
    for (int j = i + 1; j < 4; j++) {
      double x[3] = {P[j][0] - P[i][0], P[j][1] - P[i][1], P[j][2] - P[i][2]};
      l += sqrt(dot3(x, x));
    }
  l /= 6;
  double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
               e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  double q = fabs(det) / (l * l * l);
  return l > 0 && isfinite(q) ? q : INFINITY;
}

/* ------------------------------------------------------------ groups */

/* A merged group while the decision runs (stored at its root): the sum N of
 * its members' normals (each signed to agree with N), the sum S of its
 * members' vertices (a vertex counted once per member holding it) over k
 * such vertices, its bounding box, its members as a list (next), and a
 * bound dev on the distance of its vertices from the plane through S / k
 * with normal N / |N| (plane_c, plane_n: that plane when dev was found). */
typedef struct grp {
  double N[3], S[3], lo[3], hi[3], plane_c[3], plane_n[3], dev;
  uint32_t k, next, last;
} grp;

static double box_diag(const double *lo, const double *hi) {
  double d[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  return sqrt(dot3(d, d));
}

/* Largest distance of group r's vertices (its members' polygons) from the
 * plane (c, unit n). */
static double group_dev(const cdt3_plc *plc, const uint32_t *rep, const grp *G, uint32_t r, const double *c,
                        const double *n) {
  double dev = 0;
  for (uint32_t f = r; f != PLC_NONE; f = G[f].next)
    for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++)
      for (uint32_t i = 0; i < plc_poly_nverts(plc, p); i++) {
        const double *x = plc->xyz + 3 * (size_t)rep[plc_poly_verts(plc, p)[i]];
        double q[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
        double e = fabs(dot3(q, n));
        if (e > dev) dev = e;
      }
  return dev;
}

/* Joins groups a and b (roots) when their union keeps every vertex within
 * D * L of its plane (L the union's bounding-box diagonal); returns 1 when
 * joined. The larger group's vertices are re-measured only when the bound
 * carried from its old plane (dev + L_a |n - n_a| + |(c_a - c) . n|) does not
 * already show it; the smaller one's always are. */
static int group_join(const cdt3_plc *plc, const uint32_t *rep, grp *G, uint32_t *parent, uint32_t a,
                      uint32_t b, double D) {
  if (G[a].k < G[b].k) {
    uint32_t t = a;
    a = b, b = t;
  }
  grp *A = &G[a], *B = &G[b];
  double s = dot3(A->N, B->N) < 0 ? -1 : 1, N[3], S[3], lo[3], hi[3], c[3], n[3];
  uint32_t k = A->k + B->k;
  for (int d = 0; d < 3; d++) {
    N[d] = A->N[d] + s * B->N[d];
    S[d] = A->S[d] + B->S[d];
    lo[d] = A->lo[d] < B->lo[d] ? A->lo[d] : B->lo[d];
    hi[d] = A->hi[d] > B->hi[d] ? A->hi[d] : B->hi[d];
    c[d] = S[d] / k;
  }
  double len = sqrt(dot3(N, N));
  if (!(len > 0) || !isfinite(len)) return 0;
  for (int d = 0; d < 3; d++) n[d] = N[d] / len;
  double lim = D * box_diag(lo, hi) * (1 - MERGE_MARGIN);
  double dn[3] = {n[0] - A->plane_n[0], n[1] - A->plane_n[1], n[2] - A->plane_n[2]};
  double dc[3] = {A->plane_c[0] - c[0], A->plane_c[1] - c[1], A->plane_c[2] - c[2]};
  double da = A->dev + box_diag(A->lo, A->hi) * sqrt(dot3(dn, dn)) + fabs(dot3(dc, n));
  if (!(da <= lim)) da = group_dev(plc, rep, G, a, c, n);
  if (!(da <= lim)) return 0;
  double db = group_dev(plc, rep, G, b, c, n);
  if (!(db <= lim)) return 0;
  memcpy(A->N, N, sizeof N);
  memcpy(A->S, S, sizeof S);
  memcpy(A->lo, lo, sizeof lo);
  memcpy(A->hi, hi, sizeof hi);
  memcpy(A->plane_c, c, sizeof c);
  memcpy(A->plane_n, n, sizeof n);
  A->dev = da > db ? da : db;
  A->k = k;
  G[A->last].next = b; /* b's members follow a's */
  A->last = B->last;
  parent[b] = a;
  return 1;
}

/* A merge candidate: segment s between input facets f < g, with the pair's
 * relative deviation rel and dihedral deviation from flat ang (radians). */
typedef struct mpair {
  uint32_t f, g, s0, s1; /* candidates c[s0..s1) */
  double rel, ang;
  int by_angle; /* passes only by the angle rule */
} mpair;

/* sin (the decision's parameter list names the segment-facet lists sin). */
static double sine(double x) { return sin(x); }

static int merge_candidate(const cdt3_plc *plc, uint32_t s, const uint8_t *flags, const uint32_t *sin_start,
                           const uint32_t *sin, const uint8_t *keep) {
  if (sin_start[s + 1] - sin_start[s] != 2 || (flags[s] & (PLC_SEG_EXPLICIT | PLC_SEG_LINE))) return 0;
  uint32_t f = sin[sin_start[s]], g = sin[sin_start[s] + 1];
  if (plc->facet_marker[f] != plc->facet_marker[g]) return 0;
  if (plc->facet_hole[f + 1] != plc->facet_hole[f] || plc->facet_hole[g + 1] != plc->facet_hole[g]) return 0;
  return !(keep && (keep[f] || keep[g]));
}

cdt3_status plc_merge_decide(plc_prep *pp, const cdt3_options *opt, uint32_t nseg,
                             const uint32_t *ab, const uint8_t *flags, const uint32_t *sin_start,
                             const uint32_t *sin, const uint8_t *keep, uint8_t *removed,
                             uint32_t *group) {
  cdt3_ctx *ctx = pp->ctx;
  const cdt3_plc *plc = pp->plc;
  uint32_t nf = plc->nfacets;
  for (uint32_t f = 0; f < nf; f++) group[f] = f;
  pp->segs_removed = pp->segs_removed_angle = pp->merge_refused = 0;
  pp->merge_max_dev = pp->merge_max_angle = 0;
  pp->merge_thin = 0;
  if (!opt->merge) return CDT3_OK;
  double theta = opt->merge_angle > 0 ? opt->merge_angle * (3.14159265358979323846 / 180) : 0;
  /* The group bound: D * L (see prep.h). */
  double D = opt->merge_tol > sine(theta) ? opt->merge_tol : sine(theta);
  double far_lim = far_tan(theta * (1 - MERGE_MARGIN));
  size_t nc = 0;
  for (uint32_t s = 0; s < nseg; s++) nc += merge_candidate(plc, s, flags, sin_start, sin, keep);
  if (!nc) return CDT3_OK;
  cand *c = core_malloc(ctx, nc * sizeof *c);
  mpair *mp = core_malloc(ctx, nc * sizeof *mp);
  double *normals = core_malloc(ctx, (size_t)nf * 3 * sizeof(double));
  double *pnormals = core_malloc(ctx, (size_t)nf * 3 * sizeof(double)); /* facet_normal's poly */
  uint32_t *stamp = core_calloc(ctx, pp->npoints ? pp->npoints : 1, sizeof(uint32_t));
  uint8_t *have_normal = core_calloc(ctx, nf, 1); /* bit 0 normal, bit 1 line deviation known, bit 2 thin */
  double *ldev = core_malloc(ctx, (size_t)nf * sizeof(double));
  grp *G = core_malloc(ctx, (size_t)nf * sizeof *G);
  uint32_t maxv = 0;
  for (uint32_t f = 0; f < nf; f++) {
    uint32_t k = plc->poly_vert[plc->facet_poly[f + 1]] - plc->poly_vert[plc->facet_poly[f]];
    if (k > maxv) maxv = k;
  }
  uint32_t *vs = core_malloc(ctx, (2 * (size_t)maxv + 1) * sizeof(uint32_t));
  cdt3_status st = CDT3_OK;
  if (!c || !mp || !normals || !pnormals || !stamp || !have_normal || !ldev || !G || !vs) {
    st = CDT3_ELIMIT;
    goto done;
  }
  nc = 0;
  for (uint32_t s = 0; s < nseg; s++) {
    if (!merge_candidate(plc, s, flags, sin_start, sin, keep)) continue;
    c[nc].f = sin[sin_start[s]], c[nc].g = sin[sin_start[s] + 1], c[nc].s = s;
    nc++;
  }
  /* by (f, g), ties in s order (built ascending; the sort is stable) */
  {
    uint64_t *key = core_malloc(ctx, nc * sizeof(uint64_t));
    if (!key) {
      st = CDT3_ELIMIT;
      goto done;
    }
    for (size_t i = 0; i < nc; i++) key[i] = (uint64_t)c[i].f << 32 | c[i].g;
    st = core_sort_records(ctx, c, sizeof *c, nc, key, NULL);
    core_free(ctx, key);
    if (st) goto done;
  }
  /* The pairs that pass a pair rule: the coplanarity test, or (both facets
   * triangles) the dihedral angle within merge_angle of flat. */
  size_t np = 0;
  uint32_t mark = 0;
  for (size_t i = 0; i < nc;) {
    size_t e = i + 1;
    while (e < nc && c[e].f == c[i].f && c[e].g == c[i].g) e++;
    uint32_t f = c[i].f, g = c[i].g;
    uint32_t fg[2] = {f, g};
    for (int k = 0; k < 2; k++) {
      uint32_t h = fg[k];
      if (!(have_normal[h] & 1)) {
        facet_normal(plc, pp->rep, h, normals + 3 * (size_t)h, pnormals + 3 * (size_t)h);
        have_normal[h] |= 1;
      }
      if (!(have_normal[h] & 2)) ldev[h] = line_dev(plc, pp->rep, h), have_normal[h] |= 2;
    }
    double rel = INFINITY, sf[3], sg[3];
    int thin = 0;
    /* Merged facets must meet from opposite sides of their common segment:
     * two on the same side overlap (a doubled or folded-back triangle), and
     * left apart, the facet checks report them. */
    const uint32_t *sab = ab + 2 * (size_t)c[i].s;
    edge_side(plc, pp->rep, f, sab[0], sab[1], one_poly(plc, f) ? pnormals + 3 * (size_t)f : NULL, sf);
    edge_side(plc, pp->rep, g, sab[0], sab[1], one_poly(plc, g) ? pnormals + 3 * (size_t)g : NULL, sg);
    int opposite = dot3(sf, sg) < 0;
    int by_tol = opposite && coplanar_pair(plc, pp->rep, normals, f, g, ldev[f], ldev[g], opt->merge_tol,
                                           stamp, ++mark, vs, &rel, &thin);
    for (int k = 0; k < 2; k++)
      if (thin >> k & 1) have_normal[fg[k]] |= 4;
    double ang = INFINITY;
    const int tg142 = opt->merge == PLC_MERGE_TG142;
    if (theta > 0 && opposite && !thin && triangle_facet(plc, f) && triangle_facet(plc, g)) {
      /* Within MERGE_MARGIN of the bound (and 1e-9 radians: the rounding
       * of the sides) the exact criterion of cdt3-verify could disagree:
       * not merged by this rule. */
      ang = flat_dev(sf, sg, far_lim);
      if (!(ang + 1e-9 <= theta * (1 - MERGE_MARGIN))) ang = INFINITY;
      /* 1.4.2's test, within the angle bound; then no angle-only merges */
      if (tg142 && !by_tol && ang < INFINITY) {
        double q = tg142_coplanarity(plc, pp->rep, f, g, sab[0], sab[1]);
        if (q <= opt->merge_tol * (1 - MERGE_MARGIN)) by_tol = 1, rel = q;
      }
      if (tg142) ang = INFINITY;
    }
    if (by_tol || ang < INFINITY) {
      mp[np].f = f, mp[np].g = g, mp[np].s0 = (uint32_t)i, mp[np].s1 = (uint32_t)e;
      mp[np].rel = by_tol ? rel : INFINITY, mp[np].ang = ang, mp[np].by_angle = !by_tol;
      np++;
    }
    i = e;
  }
  /* Groups, flattest pairs first; a pair whose union would leave the group
   * bound is not merged (group_join). */
  for (uint32_t f = 0; f < nf; f++) {
    grp *q = &G[f];
    memset(q, 0, sizeof *q);
    q->next = PLC_NONE, q->last = f;
    if (!(have_normal[f] & 1)) continue; /* never a candidate: never joined */
    memcpy(q->N, normals + 3 * (size_t)f, sizeof q->N);
    double len = sqrt(dot3(q->N, q->N));
    int first = 1;
    for (uint32_t p = plc->facet_poly[f]; p < plc->facet_poly[f + 1]; p++)
      for (uint32_t k = 0; k < plc_poly_nverts(plc, p); k++) {
        const double *x = plc->xyz + 3 * (size_t)pp->rep[plc_poly_verts(plc, p)[k]];
        for (int d = 0; d < 3; d++) {
          q->S[d] += x[d];
          if (first || x[d] < q->lo[d]) q->lo[d] = x[d];
          if (first || x[d] > q->hi[d]) q->hi[d] = x[d];
        }
        q->k++, first = 0;
      }
    for (int d = 0; d < 3; d++) {
      q->plane_c[d] = q->k ? q->S[d] / q->k : 0;
      q->plane_n[d] = len > 0 ? q->N[d] / len : 0;
    }
    /* dev: from the facet's own plane (exact for a triangle up to rounding) */
    q->dev = len > 0 ? group_dev(plc, pp->rep, G, f, q->plane_c, q->plane_n) : INFINITY;
  }
  /* flattest first, then by facets (deterministic): the bits of a
   * non-negative double order like its value */
  if (np > 1) {
    uint64_t *key = core_malloc(ctx, 2 * np * sizeof(uint64_t));
    if (!key) {
      st = CDT3_ELIMIT;
      goto done;
    }
    for (size_t i = 0; i < np; i++) {
      double k = (mp[i].rel < mp[i].ang ? mp[i].rel : mp[i].ang) + 0.0; /* -0 -> +0 */
      memcpy(key + i, &k, sizeof k);
      key[np + i] = (uint64_t)mp[i].f << 32 | mp[i].g;
    }
    st = core_sort_records(ctx, mp, sizeof *mp, np, key, key + np);
    core_free(ctx, key);
    if (st) goto done;
  }
  for (size_t i = 0; i < np; i++) {
    uint32_t rf = uf_find(group, mp[i].f), rg = uf_find(group, mp[i].g);
    if (rf != rg && !group_join(plc, pp->rep, G, group, rf, rg, D)) {
      pp->merge_refused++;
      continue;
    }
    for (uint32_t k = mp[i].s0; k < mp[i].s1; k++) removed[c[k].s] = 1;
    pp->segs_removed += mp[i].s1 - mp[i].s0;
    if (mp[i].by_angle) {
      pp->segs_removed_angle += mp[i].s1 - mp[i].s0;
      if (mp[i].ang > pp->merge_max_angle) pp->merge_max_angle = mp[i].ang;
    } else if (mp[i].rel > pp->merge_max_dev) {
      pp->merge_max_dev = mp[i].rel;
    }
  }
  pp->merge_max_angle *= 180 / 3.14159265358979323846;
  /* Groups are numbered by their lowest input facet. */
  for (uint32_t f = 0; f < nf; f++) G[f].last = uf_find(group, f);
  for (uint32_t f = 0; f < nf; f++) G[f].next = PLC_NONE;
  for (uint32_t f = 0; f < nf; f++) {
    uint32_t r = G[f].last;
    if (G[r].next == PLC_NONE || f < G[r].next) G[r].next = f;
  }
  for (uint32_t f = 0; f < nf; f++) group[f] = G[G[f].last].next;
  for (uint32_t f = 0; f < nf; f++) pp->merge_thin += (have_normal[f] & 4) != 0;
done:
  core_free(ctx, vs);
  core_free(ctx, G);
  core_free(ctx, ldev);
  core_free(ctx, have_normal);
  core_free(ctx, stamp);
  core_free(ctx, normals);
  core_free(ctx, pnormals);
  core_free(ctx, mp);
  core_free(ctx, c);
  return st;
}
