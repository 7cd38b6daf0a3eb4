/* io_write_mesh.c -- mesh writers (docs/formats.md): TetGen .node/.ele/.face/
 * .edge/.neigh (1-based, or 0-based as TetGen's -z) and the claims .claims
 * (always 1-based), VTK XML .vtu (io_vtu.c), Medit .mesh (ASCII, double
 * precision). All files of one call form one fileio group: they appear
 * together or not at all. Coordinates use %.17g (bit-exact). */
#include "fileio.h"
#include "mesh.h"
#include "io.h"
#include "io_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* What the TetGen bodies read: the mesh, the first index, the neighbours. */
typedef struct wr_arg {
  const cdt3_mesh *m;
  unsigned base;       /* 1, or 0 with CDT3_WRITE_ZERO_BASED */
  const uint32_t *nb;  /* io_tet_neighbours, for .neigh */
} wr_arg;

/* Rows are formatted into a line buffer without printf for the integers
 * (a mesh has millions of them); coordinates keep %.17g. */
static char *put_u(char *p, uint64_t v) {
  /* the digit pairs 00..99 */
  static const char d2[] =
      "0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546474849"
      "5051525354555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";
  int len = 1; /* decimal digits of v */
  for (uint64_t t = 10; v >= t; t *= 10)
    if (++len == 20) break; /* 10^19 <= v: t would overflow */
  char *e = p + len, *q = e;
  while (v >= 100) { /* two digits at a time, from the last */
    unsigned r = (unsigned)(v % 100);
    v /= 100;
    q -= 2, q[0] = d2[2 * r], q[1] = d2[2 * r + 1];
  }
  if (v >= 10)
    q -= 2, q[0] = d2[2 * v], q[1] = d2[2 * v + 1];
  else
    *--q = (char)('0' + v);
  return e;
}
static char *put_i(char *p, int64_t v) {
  if (v < 0) {
    *p++ = '-';
    return put_u(p, (uint64_t)0 - (uint64_t)v);
  }
  return put_u(p, (uint64_t)v);
}
/* " %u" for each of the n values v[k] + b */
static char *put_row(char *p, const uint32_t *v, int n, unsigned b) {
  for (int k = 0; k < n; k++) *p++ = ' ', p = put_u(p, (uint64_t)v[k] + b);
  return p;
}
/* Rows go through one buffer per file: ob_line gives room for a row of up
 * to OB_ROW bytes, ob_end closes it with its newline. */
#define OB_ROW 256
typedef struct obuf {
  FILE *f;
  size_t n;
  char b[1 << 15];
} obuf;
static char *ob_line(obuf *o) {
  if (o->n > sizeof o->b - OB_ROW) fwrite(o->b, 1, o->n, o->f), o->n = 0;
  return o->b + o->n;
}
static void ob_end(obuf *o, char *p) {
  *p++ = '\n';
  o->n = (size_t)(p - o->b);
}
static void ob_flush(obuf *o) { fwrite(o->b, 1, o->n, o->f), o->n = 0; }

static int body_node(FILE *f, void *arg) {
  const wr_arg *w = arg;
  const cdt3_mesh *m = w->m;
  unsigned b = w->base;
  /* "with claims": PREFIX.claims belongs to this mesh (a reader ignores a
   * .claims file beside a .node that does not say so: a stale one) */
  fprintf(f, "# cdt3 mesh points%s; attribute: point kind (0 input, 1 segment, 2 facet, 3 volume)\n",
          m->has_carriers ? " with claims" : "");
  fprintf(f, "%u 3 1 1\n", m->npoints);
  obuf o;
  o.f = f, o.n = 0;
  for (uint32_t i = 0; i < m->npoints; i++) {
    const double *x = m->xyz + 3 * (size_t)i;
    char *p = ob_line(&o);
    p = put_u(p, (uint64_t)i + b);
    for (int d = 0; d < 3; d++) *p++ = ' ', p = io_put_g17(p, x[d]);
    *p++ = ' ', p = put_u(p, m->kind[i]);
    *p++ = ' ', p = put_i(p, m->point_marker[i]);
    ob_end(&o, p);
  }
  ob_flush(&o);
  return 0;
}

static int body_ele(FILE *f, void *arg) {
  const wr_arg *w = arg;
  const cdt3_mesh *m = w->m;
  unsigned b = w->base;
  fprintf(f, "%u 4 %d\n", m->ntets, m->tet_region ? 1 : 0);
  obuf o;
  o.f = f, o.n = 0;
  for (uint32_t i = 0; i < m->ntets; i++) {
    char *p = ob_line(&o);
    p = put_row(put_u(p, (uint64_t)i + b), m->tet + 4 * (size_t)i, 4, b);
    if (m->tet_region) *p++ = ' ', p = io_put_g17(p, m->tet_region[i]);
    ob_end(&o, p);
  }
  ob_flush(&o);
  return 0;
}

static int body_face(FILE *f, void *arg) {
  const wr_arg *w = arg;
  const cdt3_mesh *m = w->m;
  unsigned b = w->base;
  fprintf(f, "%u 1\n", m->nfaces);
  obuf o;
  o.f = f, o.n = 0;
  for (uint32_t i = 0; i < m->nfaces; i++) {
    char *p = ob_line(&o);
    p = put_row(put_u(p, (uint64_t)i + b), m->face + 3 * (size_t)i, 3, b);
    *p++ = ' ', p = put_i(p, m->face_marker[i]);
    ob_end(&o, p);
  }
  ob_flush(&o);
  return 0;
}

static int body_edge(FILE *f, void *arg) {
  const wr_arg *w = arg;
  const cdt3_mesh *m = w->m;
  unsigned b = w->base;
  fprintf(f, "%u 1\n", m->nedges);
  obuf o;
  o.f = f, o.n = 0;
  for (uint32_t i = 0; i < m->nedges; i++) {
    char *p = ob_line(&o);
    p = put_row(put_u(p, (uint64_t)i + b), m->edge + 2 * (size_t)i, 2, b);
    *p++ = ' ', p = put_i(p, m->edge_marker[i]);
    ob_end(&o, p);
  }
  ob_flush(&o);
  return 0;
}

/* The mesher's claims (docs/formats.md): per Steiner point its kind and
 * carrier (segment: its two input endpoints; facet: the input facet, 1-based),
 * per .face row its input facet (0: a convex hull face), then the input
 * facets merged into a lower one (facet, the merged facet's lowest). 0 = none.
 * Always 1-based: row k of .node is point k, whatever the .node's first index. */
static int body_claims(FILE *f, void *arg) {
  const wr_arg *w = arg;
  const cdt3_mesh *m = w->m;
  uint32_t ns = 0;
  obuf o;
  o.f = f, o.n = 0;
  for (uint32_t i = 0; i < m->npoints; i++) ns += m->kind[i] != CDT3_POINT_INPUT;
  fprintf(f, "# cdt3 claims: carrier of every Steiner point, input facet of every .face row\n");
  fprintf(f, "%u %u\n", ns, m->nfaces);
  for (uint32_t i = 0; i < m->npoints; i++) {
    if (m->kind[i] == CDT3_POINT_INPUT) continue;
    const uint32_t *c = m->carrier + 2 * (size_t)i;
    char *p = ob_line(&o);
    p = put_u(p, (uint64_t)i + 1);
    *p++ = ' ', p = put_u(p, m->kind[i]);
    for (int k = 0; k < 2; k++) *p++ = ' ', p = put_u(p, c[k] == CDT3_NONE ? 0 : (uint64_t)c[k] + 1);
    ob_end(&o, p);
  }
  for (uint32_t i = 0; i < m->nfaces; i++) {
    char *p = ob_line(&o);
    p = put_u(p, (uint64_t)i + 1);
    *p++ = ' ', p = put_i(p, m->face_facet[i] < 0 ? 0 : (int64_t)m->face_facet[i] + 1);
    ob_end(&o, p);
  }
  ob_flush(&o);
  uint32_t nm = 0;
  for (uint32_t i = 0; m->facet_rep && i < m->nfacets_in; i++)
    nm += m->facet_rep[i] != i && m->facet_rep[i] != CDT3_NONE;
  fprintf(f, "%u\n", nm);
  for (uint32_t i = 0; m->facet_rep && i < m->nfacets_in; i++)
    if (m->facet_rep[i] != i && m->facet_rep[i] != CDT3_NONE)
      fprintf(f, "%u %u\n", i + 1, m->facet_rep[i] + 1);
  return 0;
}

/* TetGen's .neigh: per tet, the neighbour opposite each of its 4 vertices,
 * -1 where that face is on the boundary. */
static int body_neigh(FILE *f, void *arg) {
  const wr_arg *w = arg;
  const cdt3_mesh *m = w->m;
  unsigned b = w->base;
  fprintf(f, "%u 4\n", m->ntets);
  obuf o;
  o.f = f, o.n = 0;
  for (uint32_t i = 0; i < m->ntets; i++) {
    char *p = ob_line(&o);
    p = put_u(p, (uint64_t)i + b);
    for (int j = 0; j < 4; j++) {
      uint32_t n = w->nb[4 * (size_t)i + (size_t)j];
      *p++ = ' ';
      p = n == UINT32_MAX ? put_i(p, -1) : put_u(p, (uint64_t)n + b);
    }
    ob_end(&o, p);
  }
  ob_flush(&o);
  return 0;
}

/* Medit references are integers: a region attribute that is not one is 0. */
static int region_ref(double a) {
  return (a == floor(a) && a >= INT32_MIN && a <= INT32_MAX) ? (int)a : 0;
}

static int body_medit(FILE *f, void *arg) {
  const wr_arg *w = arg;
  const cdt3_mesh *m = w->m;
  fprintf(f, "MeshVersionFormatted 2\nDimension 3\nVertices\n%u\n", m->npoints);
  for (uint32_t i = 0; i < m->npoints; i++) {
    const double *x = m->xyz + 3 * (size_t)i;
    fprintf(f, "%.17g %.17g %.17g %d\n", x[0], x[1], x[2], (int)m->point_marker[i]);
  }
  fprintf(f, "Tetrahedra\n%u\n", m->ntets);
  for (uint32_t i = 0; i < m->ntets; i++) {
    const uint32_t *t = m->tet + 4 * (size_t)i;
    fprintf(f, "%u %u %u %u %d\n", t[0] + 1, t[1] + 1, t[2] + 1, t[3] + 1,
            m->tet_region ? region_ref(m->tet_region[i]) : 0);
  }
  fprintf(f, "Triangles\n%u\n", m->nfaces);
  for (uint32_t i = 0; i < m->nfaces; i++) {
    const uint32_t *t = m->face + 3 * (size_t)i;
    fprintf(f, "%u %u %u %d\n", t[0] + 1, t[1] + 1, t[2] + 1, (int)m->face_marker[i]);
  }
  fprintf(f, "Edges\n%u\n", m->nedges);
  for (uint32_t i = 0; i < m->nedges; i++) {
    const uint32_t *e = m->edge + 2 * (size_t)i;
    fprintf(f, "%u %u %d\n", e[0] + 1, e[1] + 1, (int)m->edge_marker[i]);
  }
  fputs("End\n", f);
  return 0;
}

/* PREFIX + ext, from the context allocator (NULL: out of memory). */
static char *join(cdt3_ctx *ctx, const char *prefix, const char *ext) {
  size_t n = strlen(prefix), e = strlen(ext);
  char *path = core_malloc(ctx, n + e + 1);
  if (path) {
    memcpy(path, prefix, n);
    memcpy(path + n, ext, e + 1);
  }
  return path;
}

/* Adds PREFIX.ext to the group. */
static cdt3_status add(fileio_group *g, const char *prefix, const char *ext, fileio_body_fn body,
                       wr_arg *w) {
  char *path = join(g->ctx, prefix, ext);
  if (!path) {
    fileio_group_abort(g);
    return CDT3_ELIMIT;
  }
  cdt3_status st = fileio_group_add(g, path, body, w);
  core_free(g->ctx, path);
  return st;
}

static cdt3_status add_vtu(fileio_group *g, const cdt3_mesh *m, const char *prefix, int ascii) {
  char *tets = join(g->ctx, prefix, ".vtu"), *faces = join(g->ctx, prefix, ".face.vtu");
  cdt3_status st = CDT3_ELIMIT;
  if (tets && faces)
    st = io_vtu_add(g, m, tets, faces, ascii);
  else
    fileio_group_abort(g);
  core_free(g->ctx, tets);
  core_free(g->ctx, faces);
  return st;
}

cdt3_status cdt3_mesh_write(cdt3_ctx *ctx, const cdt3_mesh *m, const char *prefix,
                            unsigned formats) {
  const unsigned known = CDT3_FMT_TETGEN | CDT3_FMT_VTU | CDT3_FMT_MEDIT | CDT3_FMT_NEIGH |
                         CDT3_FMT_VTU_ASCII | CDT3_WRITE_ZERO_BASED;
  if (!(formats & ~(unsigned)CDT3_WRITE_ZERO_BASED) || (formats & ~known))
    return core_error(ctx, CDT3_EUSAGE, "%s: no or unknown mesh output formats (0x%x)", prefix,
                      formats);
  if ((formats & CDT3_FMT_VTU) && (formats & CDT3_FMT_VTU_ASCII))
    return core_error(ctx, CDT3_EUSAGE, "%s: the .vtu is binary or ASCII, not both", prefix);
  wr_arg w = {m, (formats & CDT3_WRITE_ZERO_BASED) ? 0u : 1u, NULL};
  uint32_t *nb = NULL;
  if (formats & CDT3_FMT_NEIGH) {
    cdt3_status s = io_tet_neighbours(ctx, m, &nb);
    if (s) return s;
    w.nb = nb;
  }
  fileio_group g;
  fileio_group_init(&g, ctx);
  cdt3_status st = CDT3_OK;
  if (formats & CDT3_FMT_TETGEN) {
    st = add(&g, prefix, ".node", body_node, &w);
    if (!st) st = add(&g, prefix, ".ele", body_ele, &w);
    if (!st) st = add(&g, prefix, ".face", body_face, &w);
    if (!st) st = add(&g, prefix, ".edge", body_edge, &w);
    if (!st && m->has_carriers) st = add(&g, prefix, ".claims", body_claims, &w);
  }
  if (!st && (formats & CDT3_FMT_NEIGH)) st = add(&g, prefix, ".neigh", body_neigh, &w);
  if (!st && (formats & (CDT3_FMT_VTU | CDT3_FMT_VTU_ASCII)))
    st = add_vtu(&g, m, prefix, (formats & CDT3_FMT_VTU_ASCII) != 0);
  if (!st && (formats & CDT3_FMT_MEDIT)) st = add(&g, prefix, ".mesh", body_medit, &w);
  core_free(ctx, nb);
  if (st) return st; /* fileio_group_add aborted the group */
  return fileio_group_commit(&g);
}
