/* test_vf_mutation.c -- the verifier must be shown to fail: from valid meshes
 * (a hand-made cube, TetGen -pO0 and -pq...O0 outputs of small PLCs, a TetGen
 * Delaunay tetrahedralization in hull mode, and cdt3's output when its mesher
 * works), make mutants and require each to be caught by the check meant for
 * it, with every earlier check passing; the unmutated meshes must pass. */
#define _POSIX_C_SOURCE 200809L
#include "cdt3.h"
#include "test.h"
#include "vf_mesh.h"
#include "vf_order.h"
#include "vf_plc.h"
#include "vf_test_plc.h"
#include "vf_topo.h"
#include "vf_util.h"
#include "vf_verify.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char NAMES[] = VF_CHECK_NAMES;

typedef struct base {
  char name[64];
  vf_plc plc;
  vf_mesh mesh;
  int hull;
  double merge_tol;
} base;

static int nmutants, ncaught;

/* ------------------------------------------------------------ running */

static int first_fail(const vf_state *st) {
  for (int c = 0; c < VF_NCHECKS; c++)
    if (st->res[c].status != VF_PASS) return c;
  return -1;
}

static int run(const base *b, const vf_mesh *m, vf_state *st) {
  static vf_opts opt;
  opt.tol_rel = 1e-12;
  opt.merge_tol = b->merge_tol;
  opt.hull = b->hull;
  opt.threads = 2;
  char err[256];
  REQUIRE(vf_run(st, &opt, &b->plc, m, err, sizeof err) == 0);
  return first_fail(st);
}

/* The mutant must fail check `want` first (earlier checks pass). */
static void expect(const base *b, const vf_mesh *m, int want, const char *what) {
  vf_state st;
  int got = run(b, m, &st);
  nmutants++;
  if (got == want) ncaught++;
  CHECKF(got == want, "%s: mutant '%s' caught by %c, expected %c (%s)", b->name, what,
         got < 0 ? '-' : NAMES[got], NAMES[want],
         got < 0 ? "all passed" : st.res[got].witness);
  if (got == want) printf("  %-14s %-46s caught by %c: %.110s\n", b->name, what, NAMES[want],
                          st.res[want].witness);
  vf_free(&st);
}

/* ------------------------------------------------------------ mesh helpers */

static void *dup_arr(const void *p, size_t n) {
  if (!p) return NULL;
  void *q = malloc(n ? n : 1);
  REQUIRE(q);
  memcpy(q, p, n);
  return q;
}

/* Deep copy with room for one more point and three more tets. */
static void clone(const vf_mesh *a, vf_mesh *b) {
  *b = *a;
  b->xyz = malloc(3 * sizeof(double) * (a->npoints + 1));
  b->tet = malloc(4 * sizeof(uint32_t) * (a->ntets + 3));
  REQUIRE(b->xyz && b->tet);
  memcpy(b->xyz, a->xyz, 3 * sizeof(double) * a->npoints);
  memcpy(b->tet, a->tet, 4 * sizeof(uint32_t) * a->ntets);
  b->attr = dup_arr(a->attr, sizeof(double) * a->nattr * a->npoints);
  b->face = dup_arr(a->face, 3 * sizeof(uint32_t) * a->nfaces);
  b->face_marker = dup_arr(a->face_marker, sizeof(int32_t) * a->nfaces);
  b->edge = dup_arr(a->edge, 2 * sizeof(uint32_t) * a->nedges);
  b->edge_marker = dup_arr(a->edge_marker, sizeof(int32_t) * a->nedges);
  b->tetattr = a->tetattr ? malloc(sizeof(double) * (a->ntets + 3)) : NULL;
  if (a->tetattr) memcpy(b->tetattr, a->tetattr, sizeof(double) * a->ntets);
  b->orig = b->label = NULL;
  if (a->orig) { /* room for one more point, which keeps its own id */
    b->orig = malloc(sizeof(uint32_t) * (a->npoints + 1));
    b->label = malloc(sizeof(uint32_t) * (a->npoints + 1));
    REQUIRE(b->orig && b->label);
    memcpy(b->orig, a->orig, sizeof(uint32_t) * a->npoints);
    memcpy(b->label, a->label, sizeof(uint32_t) * a->npoints);
    b->orig[a->npoints] = b->label[a->npoints] = a->npoints;
  }
}

#define P(m, v) ((m)->xyz + 3 * (size_t)(v))

static int orient(const vf_mesh *m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  vf_num nm;
  vf_num_init(&nm);
  int s = vf_orient3d(&nm, P(m, a), P(m, b), P(m, c), P(m, d));
  vf_num_clear(&nm);
  return s;
}

static int has_vertex(const uint32_t *t, int n, uint32_t v) {
  for (int k = 0; k < n; k++)
    if (t[k] == v) return 1;
  return 0;
}

/* A valid run's state gives the topology and classifications the mutations need. */
typedef struct info {
  vf_state st;
} info;

/* ------------------------------------------------------------ the mutations */

static void m_reverse(const base *b, const info *in) {
  (void)in;
  vf_mesh m;
  clone(&b->mesh, &m);
  uint32_t t = m.ntets / 2, x = m.tet[4 * t];
  m.tet[4 * t] = m.tet[4 * t + 1];
  m.tet[4 * t + 1] = x;
  expect(b, &m, VF_CT, "reverse one tet");
  vf_mesh_free(&m);
}

static void m_delete(const base *b, const info *in) {
  const vf_topo *tp = &in->st.topo;
  /* prefer a tet with no boundary face */
  uint32_t pick = 0;
  for (uint32_t t = 0; t < b->mesh.ntets; t++) {
    int inner = 1;
    for (int i = 0; i < 4; i++)
      if (tp->adj[4 * t + (uint32_t)i] == VF_NONE) inner = 0;
    if (inner) {
      pick = t;
      break;
    }
  }
  vf_mesh m;
  clone(&b->mesh, &m);
  memmove(m.tet + 4 * pick, m.tet + 4 * (pick + 1), 4 * sizeof(uint32_t) * (m.ntets - pick - 1));
  m.ntets--;
  expect(b, &m, VF_CT, "delete a tet");
  vf_mesh_free(&m);
}

/* An input vertex of a facet moved by one ulp along the facet normal's
 * largest axis: off the facet plane, no longer bit-identical to the input. */
static void m_ulp(const base *b, const info *in) {
  const vf_plc *p = &b->plc;
  if (!p->nfacets) {
    vf_mesh m;
    clone(&b->mesh, &m);
    m.xyz[0] = nextafter(m.xyz[0], INFINITY);
    expect(b, &m, VF_CV, "move an input point by one ulp");
    vf_mesh_free(&m);
    return;
  }
  uint32_t f = p->nfacets / 2, q = p->fpoly[f];
  const uint32_t *v = p->vert + p->pvert[q];
  const double *a = p->xyz + 3 * (size_t)v[0], *c1 = p->xyz + 3 * (size_t)v[1],
               *c2 = p->xyz + 3 * (size_t)v[2];
  double u[3], w[3], n[3];
  for (int k = 0; k < 3; k++) {
    u[k] = c1[k] - a[k];
    w[k] = c2[k] - a[k];
  }
  n[0] = u[1] * w[2] - u[2] * w[1];
  n[1] = u[2] * w[0] - u[0] * w[2];
  n[2] = u[0] * w[1] - u[1] * w[0];
  int ax = 0;
  for (int k = 1; k < 3; k++)
    if (fabs(n[k]) > fabs(n[ax])) ax = k;
  uint32_t mv = in->st.plc2mesh[v[0]];
  vf_mesh m;
  clone(&b->mesh, &m);
  m.xyz[3 * (size_t)mv + ax] = nextafter(m.xyz[3 * (size_t)mv + ax], INFINITY);
  expect(b, &m, VF_CV, "move a facet vertex 1 ulp off its plane");
  vf_mesh_free(&m);
}

/* 2-3 flip of two tets abcd, abce (abc not a subface, de crossing abc, e
 * strictly outside the circumsphere of abcd): valid, but not Delaunay. */
static void m_flip23(const base *b, const info *in) {
  const vf_topo *tp = &in->st.topo;
  const vf_mesh *m0 = &b->mesh;
  vf_num nm;
  vf_num_init(&nm);
  int done = 0;
  for (uint32_t tf = 0; tf < 4 * m0->ntets && !done; tf++) {
    uint32_t o = tp->adj[tf];
    if (o == VF_NONE || o == VF_MULTI || o < tf || tp->sub[tf] || tp->sub[o]) continue;
    uint32_t t1 = tf / 4, t2 = o / 4;
    const uint32_t *T = m0->tet + 4 * (size_t)t1;
    uint32_t d = T[tf % 4], e = m0->tet[4 * (size_t)t2 + o % 4], f[3], k = 0;
    for (int i = 0; i < 4; i++)
      if (i != (int)(tf % 4)) f[k++] = T[i];
    if (vf_insphere(&nm, P(m0, T[0]), P(m0, T[1]), P(m0, T[2]), P(m0, T[3]), P(m0, e)) >= 0)
      continue;
    /* de crosses the interior of abc: the three new tets are positive */
    uint32_t nt[3][4];
    int ok = 1;
    for (int i = 0; i < 3 && ok; i++) {
      uint32_t a = f[i], c = f[(i + 1) % 3];
      uint32_t q[4] = {a, c, d, e};
      int s = vf_orient3d(&nm, P(m0, q[0]), P(m0, q[1]), P(m0, q[2]), P(m0, q[3]));
      if (s == 0) ok = 0;
      if (s < 0) {
        q[0] = c;
        q[1] = a;
      }
      memcpy(nt[i], q, sizeof q);
    }
    if (!ok) continue;
    /* volumes must add up: the three are positive and on the right sides */
    int conv = 1;
    for (int i = 0; i < 3; i++) {
      uint32_t a = f[i], c = f[(i + 1) % 3], x = f[(i + 2) % 3];
      /* x and the edge de on opposite sides of plane (a, c, d) and (a, c, e)? use: the
       * segment de crosses triangle abc iff d, e on opposite sides of abc (true) and
       * orient(d, e, a, c) signs agree around the triangle */
      int s1 = vf_orient3d(&nm, P(m0, d), P(m0, e), P(m0, a), P(m0, c));
      int s2 = vf_orient3d(&nm, P(m0, d), P(m0, e), P(m0, c), P(m0, x));
      if (s1 == 0 || s1 != s2) conv = 0;
    }
    if (!conv) continue;
    vf_mesh m;
    clone(m0, &m);
    memcpy(m.tet + 4 * (size_t)t1, nt[0], sizeof nt[0]);
    memcpy(m.tet + 4 * (size_t)t2, nt[1], sizeof nt[1]);
    memcpy(m.tet + 4 * (size_t)m.ntets, nt[2], sizeof nt[2]);
    m.ntets++;
    expect(b, &m, VF_CD, "2-3 flip to a non-Delaunay configuration");
    vf_mesh_free(&m);
    done = 1;
  }
  vf_num_clear(&nm);
  if (!done) printf("  %-14s (no strictly Delaunay convex face pair for a 2-3 flip)\n", b->name);
}

static void m_drop_subface(const base *b, const info *in) {
  const vf_topo *tp = &in->st.topo;
  int did_b = 0, did_i = 0;
  for (uint32_t f = 0; f < b->mesh.nfaces && (!did_b || !did_i); f++) {
    uint32_t tf = tp->face_tf[f];
    int boundary = tp->adj[tf] == VF_NONE;
    if (boundary ? did_b : did_i) continue;
    /* hull mode: hull triangles need not be listed, but one on a facet must */
    int want = boundary && !b->hull ? VF_CT : VF_CF;
    vf_mesh m;
    clone(&b->mesh, &m);
    memmove(m.face + 3 * f, m.face + 3 * (f + 1), 3 * sizeof(uint32_t) * (m.nfaces - f - 1));
    m.nfaces--;
    if (b->hull && boundary) {
      vf_state tmp;
      int got = run(b, &m, &tmp);
      vf_free(&tmp);
      if (got < 0) { /* a hull triangle on no facet: dropping it is allowed */
        vf_mesh_free(&m);
        continue;
      }
    }
    expect(b, &m, want,
           boundary ? (b->hull ? "drop a hull subface on a facet from .face"
                               : "drop a boundary subface from .face")
                    : "drop an internal subface from .face");
    vf_mesh_free(&m);
    if (boundary)
      did_b = 1;
    else
      did_i = 1;
  }
}

/* A Steiner point of a segment moved off it (perpendicular, well beyond the
 * tolerance but small enough to keep every tet positive). */
static void m_steiner_segment(const base *b, const info *in) {
  const vf_state *st = &in->st;
  for (uint32_t v = 0; v < b->mesh.npoints; v++) {
    if (st->vseg[v] == VF_NONE) continue;
    uint32_t s = st->vseg[v];
    const double *a = b->plc.xyz + 3 * (size_t)b->plc.seg[2 * s],
                 *c = b->plc.xyz + 3 * (size_t)b->plc.seg[2 * s + 1];
    double d[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    /* a direction perpendicular to the segment */
    double e[3] = {0, 0, 0};
    int k = fabs(d[0]) <= fabs(d[1]) && fabs(d[0]) <= fabs(d[2]) ? 0 : fabs(d[1]) <= fabs(d[2]) ? 1 : 2;
    e[k] = 1;
    double cr[3] = {d[1] * e[2] - d[2] * e[1], d[2] * e[0] - d[0] * e[2], d[0] * e[1] - d[1] * e[0]};
    double l = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
    for (double scale = 1e-8; scale > 1e-11; scale /= 10) {
      vf_mesh m;
      clone(&b->mesh, &m);
      for (int q = 0; q < 3; q++) m.xyz[3 * (size_t)v + q] += cr[q] / l * scale * b->plc.diag;
      vf_state tmp;
      int got = run(b, &m, &tmp);
      vf_free(&tmp);
      if (got == VF_CT) { /* moved too far for some thin tet: try closer */
        vf_mesh_free(&m);
        continue;
      }
      expect(b, &m, VF_CS, "move a segment Steiner point off its segment");
      vf_mesh_free(&m);
      return;
    }
  }
}

/* A facet Steiner point moved off its facet along the normal. */
static void m_steiner_facet(const base *b, const info *in) {
  const vf_state *st = &in->st;
  for (uint32_t v = 0; v < b->mesh.npoints; v++) {
    if (!st->vfacet[v] || st->vseg[v] != VF_NONE || st->mesh2plc[v] != VF_NONE) continue;
    /* find an attributed subface holding v for the normal */
    const vf_mesh *m0 = &b->mesh;
    for (uint32_t f = 0; f < m0->nfaces; f++) {
      const uint32_t *t = m0->face + 3 * (size_t)f;
      if (!has_vertex(t, 3, v)) continue;
      double u[3], w[3], n[3];
      for (int k = 0; k < 3; k++) {
        u[k] = P(m0, t[1])[k] - P(m0, t[0])[k];
        w[k] = P(m0, t[2])[k] - P(m0, t[0])[k];
      }
      n[0] = u[1] * w[2] - u[2] * w[1];
      n[1] = u[2] * w[0] - u[0] * w[2];
      n[2] = u[0] * w[1] - u[1] * w[0];
      double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double scale = 1e-8; scale > 1e-11; scale /= 10) {
        vf_mesh m;
        clone(m0, &m);
        for (int q = 0; q < 3; q++) m.xyz[3 * (size_t)v + q] += n[q] / l * scale * b->plc.diag;
        vf_state tmp;
        int got = run(b, &m, &tmp);
        vf_free(&tmp);
        if (got == VF_CT) {
          vf_mesh_free(&m);
          continue;
        }
        expect(b, &m, VF_CF, "move a facet Steiner point off its facet");
        vf_mesh_free(&m);
        return;
      }
      break;
    }
  }
}

static void m_duplicate(const base *b, const info *in) {
  (void)in;
  vf_mesh m;
  clone(&b->mesh, &m);
  uint32_t t = m.ntets / 3, v = m.tet[4 * t];
  memcpy(m.xyz + 3 * (size_t)m.npoints, m.xyz + 3 * (size_t)v, 3 * sizeof(double));
  m.tet[4 * t] = m.npoints;
  m.npoints++;
  free(m.attr);
  m.attr = NULL;
  m.nattr = 0;
  expect(b, &m, VF_CV, "duplicate a vertex (one tet uses the copy)");
  vf_mesh_free(&m);
}

static void m_badid(const base *b, const info *in) {
  (void)in;
  vf_mesh m;
  clone(&b->mesh, &m);
  m.tet[4 * (m.ntets / 2) + 2] = VF_BADID; /* the reader's mark for an id naming no point */
  expect(b, &m, VF_CV, "renumber a tet node to a missing vertex");
  vf_mesh_free(&m);
}

/* A .face row that lies on no facet (an interior face listed as a subface). */
static void m_bogus_subface(const base *b, const info *in) {
  const vf_topo *tp = &in->st.topo;
  if (!b->plc.nfacets) return;
  for (uint32_t tf = 0; tf < 4 * b->mesh.ntets; tf++) {
    uint32_t o = tp->adj[tf];
    if (o == VF_NONE || o == VF_MULTI || tp->sub[tf]) continue;
    const uint32_t *T = b->mesh.tet + 4 * (size_t)(tf / 4);
    /* all three vertices Steiner-free input vertices of no common facet? take any */
    vf_mesh m;
    clone(&b->mesh, &m);
    m.face = realloc(m.face, 3 * sizeof(uint32_t) * (m.nfaces + 1));
    uint32_t k = 0;
    for (int i = 0; i < 4; i++)
      if (i != (int)(tf % 4)) m.face[3 * m.nfaces + k++] = T[i];
    m.nfaces++;
    free(m.face_marker);
    m.face_marker = NULL;
    vf_state tmp;
    int got = run(b, &m, &tmp);
    vf_free(&tmp);
    if (got == VF_CF || got < 0) {
      /* some interior faces happen to lie on a facet plane region only when
       * internal facets exist; this one must be caught by F */
      expect(b, &m, VF_CF, "list an interior non-facet face in .face");
      vf_mesh_free(&m);
      return;
    }
    vf_mesh_free(&m);
  }
}

/* A tet given the attribute of the other region. */
static void m_region(const base *b, const info *in) {
  (void)in;
  if (!b->mesh.tetattr || !b->plc.nregions) return;
  vf_mesh m;
  clone(&b->mesh, &m);
  uint32_t t = m.ntets / 2;
  double other = m.tetattr[t] == 7 ? 9 : 7;
  m.tetattr[t] = other;
  expect(b, &m, VF_CR, "give a tet the other region's attribute");
  vf_mesh_free(&m);
}

/* ------------------------------------------------------------ bases */

static void boundary_faces(vf_mesh *m) {
  vf_topo tp;
  memset(&tp, 0, sizeof tp);
  REQUIRE(vf_topo_build(&tp, m, 1, NULL, NULL) == 0);
  m->face = malloc(3 * sizeof(uint32_t) * (tp.nbnd + 1));
  REQUIRE(m->face);
  for (uint32_t i = 0; i < tp.nbnd; i++)
    for (int k = 0; k < 3; k++)
      m->face[3 * i + (uint32_t)k] = m->tet[4 * (tp.bnd[i] / 4) + (uint32_t)VF_FACE_OUT[tp.bnd[i] % 4][k]];
  m->nfaces = tp.nbnd;
  m->has_face_file = 1;
  vf_topo_free(&tp);
}

static void cube_base(base *b, int hull) {
  memset(b, 0, sizeof *b);
  snprintf(b->name, sizeof b->name, hull ? "cube6-hull" : "cube6");
  b->hull = hull;
  b->merge_tol = 1e-8;
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  cdt3_plc *plc;
  REQUIRE(ctx && cdt3_plc_new(ctx, &plc) == CDT3_OK);
  static const double X[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int i = 0; i < 8; i++) REQUIRE(cdt3_plc_add_point(plc, X[i], 0, NULL) == CDT3_OK);
  static const uint32_t F[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                   {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (int f = 0; f < 6; f++) {
    uint32_t four = 4;
    REQUIRE(cdt3_plc_add_facet(plc, 1, &four, F[f], 0, NULL, 1, NULL) == CDT3_OK);
  }
  char err[256];
  REQUIRE(vf_test_plc_from_cdt3(&b->plc, plc, err, sizeof err) == 0);
  cdt3_plc_free(plc);
  cdt3_ctx_free(ctx);
  /* Kuhn triangulation around the diagonal 0-6 */
  vf_mesh *m = &b->mesh;
  m->npoints = 8;
  m->xyz = malloc(sizeof X);
  memcpy(m->xyz, X, sizeof X);
  static const uint32_t K[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                   {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  m->ntets = 6;
  m->tet = malloc(sizeof K);
  memcpy(m->tet, K, sizeof K);
  for (uint32_t t = 0; t < 6; t++)
    if (orient(m, m->tet[4 * t], m->tet[4 * t + 1], m->tet[4 * t + 2], m->tet[4 * t + 3]) < 0) {
      uint32_t x = m->tet[4 * t];
      m->tet[4 * t] = m->tet[4 * t + 1];
      m->tet[4 * t + 1] = x;
    }
  m->base = 1;
  boundary_faces(m);
  REQUIRE(vf_mesh_morton(m) == 0);
}

static char tmpdir[256];

static int file_base(base *b, const char *name, const char *plcfile, const char *prefix, int hull,
                     double merge_tol) {
  memset(b, 0, sizeof *b);
  snprintf(b->name, sizeof b->name, "%s", name);
  b->hull = hull;
  b->merge_tol = merge_tol;
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  cdt3_plc *plc;
  REQUIRE(ctx);
  if (cdt3_plc_read(ctx, plcfile, &plc) != CDT3_OK) {
    printf("  %s: cannot read %s: %s\n", name, plcfile, cdt3_ctx_error(ctx));
    cdt3_ctx_free(ctx);
    return -1;
  }
  char err[512];
  REQUIRE(vf_test_plc_from_cdt3(&b->plc, plc, err, sizeof err) == 0);
  cdt3_plc_free(plc);
  cdt3_ctx_free(ctx);
  if (vf_mesh_read(&b->mesh, prefix, err, sizeof err)) {
    printf("  %s: %s\n", name, err);
    vf_plc_free(&b->plc);
    return -1;
  }
  REQUIRE(vf_mesh_morton(&b->mesh) == 0);
  return 0;
}

static void write_text(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  REQUIRE(f);
  fputs(text, f);
  fclose(f);
}

static const char *CUBE_POLY =
    "8 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n"
    "6 0\n1\n4 1 4 3 2\n1\n4 5 6 7 8\n1\n4 1 2 6 5\n1\n4 2 3 7 6\n1\n4 3 4 8 7\n1\n4 4 1 5 8\n0\n0\n";
/* two boxes with a shared internal facet at z = 1 */
static const char *TWO_POLY =
    "12 3 0 0\n1 0 0 0\n2 2 0 0\n3 2 1 0\n4 0 1 0\n5 0 0 1\n6 2 0 1\n7 2 1 1\n8 0 1 1\n"
    "9 0 0 2.5\n10 2 0 2.5\n11 2 1 2.5\n12 0 1 2.5\n"
    "11 0\n1\n4 1 4 3 2\n1\n4 5 6 7 8\n1\n4 1 2 6 5\n1\n4 2 3 7 6\n1\n4 3 4 8 7\n1\n4 4 1 5 8\n"
    "1\n4 9 10 11 12\n1\n4 5 6 10 9\n1\n4 6 7 11 10\n1\n4 7 8 12 11\n1\n4 8 5 9 12\n0\n0\n";

/* the same two boxes with a region point in each */
static const char *TWO_POLY_REGIONS =
    "12 3 0 0\n1 0 0 0\n2 2 0 0\n3 2 1 0\n4 0 1 0\n5 0 0 1\n6 2 0 1\n7 2 1 1\n8 0 1 1\n"
    "9 0 0 2.5\n10 2 0 2.5\n11 2 1 2.5\n12 0 1 2.5\n"
    "11 0\n1\n4 1 4 3 2\n1\n4 5 6 7 8\n1\n4 1 2 6 5\n1\n4 2 3 7 6\n1\n4 3 4 8 7\n1\n4 4 1 5 8\n"
    "1\n4 9 10 11 12\n1\n4 5 6 10 9\n1\n4 6 7 11 10\n1\n4 7 8 12 11\n1\n4 8 5 9 12\n0\n"
    "2\n1 1 0.5 0.5 7 -1\n2 1 0.5 1.7 9 -1\n";

static int make_tetgen_base(base *b, const char *name, const char *text, const char *switches,
                            int hull) {
  char plc[400], cmd[1200], prefix[400];
  snprintf(plc, sizeof plc, "%s/%s.poly", tmpdir, name);
  write_text(plc, text);
  snprintf(cmd, sizeof cmd, "cd '%s' && tetgen %s %s.poly > /dev/null 2>&1", tmpdir, switches, name);
  if (system(cmd) != 0) {
    printf("  %s: tetgen %s failed\n", name, switches);
    return -1;
  }
  snprintf(prefix, sizeof prefix, "%s/%s.1", tmpdir, name);
  return file_base(b, name, plc, prefix, hull, 1e-3);
}

static int make_dt_base(base *b) {
  char path[400], cmd[800], prefix[400];
  snprintf(path, sizeof path, "%s/pts.node", tmpdir);
  FILE *f = fopen(path, "w");
  REQUIRE(f);
  fprintf(f, "60 3 0 0\n");
  uint64_t s = 12345;
  for (int i = 0; i < 60; i++) {
    double x[3];
    for (int k = 0; k < 3; k++) {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      x[k] = (double)(s >> 11) / 9007199254740992.0;
    }
    fprintf(f, "%d %.17g %.17g %.17g\n", i + 1, x[0], x[1], x[2]);
  }
  fclose(f);
  snprintf(cmd, sizeof cmd, "cd '%s' && tetgen -Q pts.node > /dev/null 2>&1", tmpdir);
  if (system(cmd) != 0) return -1;
  snprintf(prefix, sizeof prefix, "%s/pts.1", tmpdir);
  return file_base(b, "dt60-hull", path, prefix, 1, 1e-8);
}

static void mutate_all(const base *b) {
  info in;
  int got = run(b, &b->mesh, &in.st);
  CHECKF(got < 0, "%s: the unmutated mesh fails %c: %s", b->name, got < 0 ? '-' : NAMES[got],
         got < 0 ? "" : in.st.res[got].witness);
  printf("%s: unmutated %s\n", b->name, got < 0 ? "passes" : "FAILS");
  if (got >= 0) {
    vf_free(&in.st);
    return;
  }
  m_reverse(b, &in);
  m_delete(b, &in);
  m_ulp(b, &in);
  m_flip23(b, &in);
  m_drop_subface(b, &in);
  m_steiner_segment(b, &in);
  m_steiner_facet(b, &in);
  m_duplicate(b, &in);
  m_badid(b, &in);
  m_bogus_subface(b, &in);
  m_region(b, &in);
  vf_free(&in.st);
}

static void free_base(base *b) {
  vf_plc_free(&b->plc);
  vf_mesh_free(&b->mesh);
}

int main(void) {
  base b;
  cube_base(&b, 0);
  mutate_all(&b);
  free_base(&b);
  cube_base(&b, 1);
  mutate_all(&b);
  free_base(&b);

  snprintf(tmpdir, sizeof tmpdir, "/tmp/cdt3-vf-mutXXXXXX");
  REQUIRE(mkdtemp(tmpdir));
  int have_tetgen = system("tetgen -v > /dev/null 2>&1") != 127 &&
                    system("command -v tetgen > /dev/null 2>&1") == 0;
  if (!have_tetgen) {
    printf("tetgen not installed: only the hand-made bases ran\n");
  } else {
    struct {
      const char *name, *text, *sw;
    } cases[] = {{"cube_O0", CUBE_POLY, "-pO0Q"},
                 {"cube_q", CUBE_POLY, "-pq1.2a0.01O0Q"},
                 {"two_boxes_O0", TWO_POLY, "-pO0Q"},
                 {"two_boxes_q", TWO_POLY, "-pq1.4a0.05O0Q"},
                 {"two_boxes_A", TWO_POLY_REGIONS, "-pAO0Q"}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
      if (make_tetgen_base(&b, cases[i].name, cases[i].text, cases[i].sw, 0) == 0) {
        mutate_all(&b);
        free_base(&b);
      }
    if (make_dt_base(&b) == 0) {
      mutate_all(&b);
      free_base(&b);
    }
    const char *corp = getenv("CDT3_CORPORA");
    char gear[600];
    if (corp && *corp) {
      snprintf(gear, sizeof gear, "%s/A_classic_plc/tgi__gear.poly", corp);
      FILE *g = fopen(gear, "r");
      if (g) {
        fclose(g);
        char cmd[1600], prefix[400], local[400];
        snprintf(local, sizeof local, "%s/gear.poly", tmpdir);
        snprintf(cmd, sizeof cmd, "cp '%s' '%s' && cd '%s' && tetgen -pO0Q gear.poly > /dev/null 2>&1",
                 gear, local, tmpdir);
        snprintf(prefix, sizeof prefix, "%s/gear.1", tmpdir);
        if (system(cmd) == 0 && file_base(&b, "gear_O0", local, prefix, 0, 1e-3) == 0) {
          mutate_all(&b);
          free_base(&b);
        }
      }
    }
  }
  char cmd[400];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
  if (system(cmd) != 0) printf("could not remove %s\n", tmpdir);
  printf("mutants: %d, caught by the intended check: %d (%.1f%%)\n", nmutants, ncaught,
         nmutants ? 100.0 * ncaught / nmutants : 0.0);
  CHECK(nmutants >= 8);
  return test_done("test_vf_mutation");
}
