/* io_write_mesh.c -- mesh writers (docs/formats.md): TetGen .node/.ele/.face/
 * .edge (1-based) and the claims .claims, VTK XML .vtu (ASCII UnstructuredGrid of the tetrahedra,
 * point data "kind" and "marker", cell data "region"), Medit .mesh (ASCII,
 * double precision). All files of one call form one fileio group: they
 * appear together or not at all. Coordinates use %.17g (bit-exact). */
#include "../core/fileio.h"
#include "../core/mesh.h"
#include "io.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static int body_node(FILE *f, void *arg) {
  const cdt3_mesh *m = arg;
  /* "with claims": PREFIX.claims belongs to this mesh (a reader ignores a
   * .claims file beside a .node that does not say so: a stale one) */
  fprintf(f, "# cdt3 mesh points%s; attribute: point kind (0 input, 1 segment, 2 facet, 3 volume)\n",
          m->has_carriers ? " with claims" : "");
  fprintf(f, "%u 3 1 1\n", m->npoints);
  for (uint32_t i = 0; i < m->npoints; i++) {
    const double *x = m->xyz + 3 * (size_t)i;
    fprintf(f, "%u %.17g %.17g %.17g %u %d\n", i + 1, x[0], x[1], x[2], (unsigned)m->kind[i],
            (int)m->point_marker[i]);
  }
  return 0;
}

static int body_ele(FILE *f, void *arg) {
  const cdt3_mesh *m = arg;
  fprintf(f, "%u 4 %d\n", m->ntets, m->tet_region ? 1 : 0);
  for (uint32_t i = 0; i < m->ntets; i++) {
    const uint32_t *t = m->tet + 4 * (size_t)i;
    fprintf(f, "%u %u %u %u %u", i + 1, t[0] + 1, t[1] + 1, t[2] + 1, t[3] + 1);
    if (m->tet_region) fprintf(f, " %.17g", m->tet_region[i]);
    fputc('\n', f);
  }
  return 0;
}

static int body_face(FILE *f, void *arg) {
  const cdt3_mesh *m = arg;
  fprintf(f, "%u 1\n", m->nfaces);
  for (uint32_t i = 0; i < m->nfaces; i++) {
    const uint32_t *t = m->face + 3 * (size_t)i;
    fprintf(f, "%u %u %u %u %d\n", i + 1, t[0] + 1, t[1] + 1, t[2] + 1, (int)m->face_marker[i]);
  }
  return 0;
}

static int body_edge(FILE *f, void *arg) {
  const cdt3_mesh *m = arg;
  fprintf(f, "%u 1\n", m->nedges);
  for (uint32_t i = 0; i < m->nedges; i++) {
    const uint32_t *e = m->edge + 2 * (size_t)i;
    fprintf(f, "%u %u %u %d\n", i + 1, e[0] + 1, e[1] + 1, (int)m->edge_marker[i]);
  }
  return 0;
}

/* The mesher's claims (docs/formats.md): per Steiner point its kind and
 * carrier (segment: its two input endpoints; facet: the input facet, 1-based),
 * per .face row its input facet (0: a convex hull face). 0 = none. */
static int body_claims(FILE *f, void *arg) {
  const cdt3_mesh *m = arg;
  uint32_t ns = 0;
  for (uint32_t i = 0; i < m->npoints; i++) ns += m->kind[i] != CDT3_POINT_INPUT;
  fprintf(f, "# cdt3 claims: carrier of every Steiner point, input facet of every .face row\n");
  fprintf(f, "%u %u\n", ns, m->nfaces);
  for (uint32_t i = 0; i < m->npoints; i++) {
    if (m->kind[i] == CDT3_POINT_INPUT) continue;
    const uint32_t *c = m->carrier + 2 * (size_t)i;
    fprintf(f, "%u %u %llu %llu\n", i + 1, (unsigned)m->kind[i],
            c[0] == CDT3_NONE ? 0ull : (unsigned long long)c[0] + 1,
            c[1] == CDT3_NONE ? 0ull : (unsigned long long)c[1] + 1);
  }
  for (uint32_t i = 0; i < m->nfaces; i++)
    fprintf(f, "%u %lld\n", i + 1, m->face_facet[i] < 0 ? 0ll : (long long)m->face_facet[i] + 1);
  return 0;
}

static int body_vtu(FILE *f, void *arg) {
  const cdt3_mesh *m = arg;
  fprintf(f, "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             "  <UnstructuredGrid>\n"
             "    <Piece NumberOfPoints=\"%u\" NumberOfCells=\"%u\">\n",
          m->npoints, m->ntets);
  fprintf(f, "      <PointData Scalars=\"kind\">\n"
             "        <DataArray type=\"UInt8\" Name=\"kind\" format=\"ascii\">\n");
  for (uint32_t i = 0; i < m->npoints; i++) fprintf(f, "%u\n", (unsigned)m->kind[i]);
  fprintf(f, "        </DataArray>\n"
             "        <DataArray type=\"Int32\" Name=\"marker\" format=\"ascii\">\n");
  for (uint32_t i = 0; i < m->npoints; i++) fprintf(f, "%d\n", (int)m->point_marker[i]);
  fprintf(f, "        </DataArray>\n      </PointData>\n");
  if (m->tet_region) {
    fprintf(f, "      <CellData Scalars=\"region\">\n"
               "        <DataArray type=\"Float64\" Name=\"region\" format=\"ascii\">\n");
    for (uint32_t i = 0; i < m->ntets; i++) fprintf(f, "%.17g\n", m->tet_region[i]);
    fprintf(f, "        </DataArray>\n      </CellData>\n");
  }
  fprintf(f, "      <Points>\n"
             "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (uint32_t i = 0; i < m->npoints; i++) {
    const double *x = m->xyz + 3 * (size_t)i;
    fprintf(f, "%.17g %.17g %.17g\n", x[0], x[1], x[2]);
  }
  fprintf(f, "        </DataArray>\n      </Points>\n      <Cells>\n"
             "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (uint32_t i = 0; i < m->ntets; i++) {
    const uint32_t *t = m->tet + 4 * (size_t)i;
    fprintf(f, "%u %u %u %u\n", t[0], t[1], t[2], t[3]);
  }
  fprintf(f, "        </DataArray>\n"
             "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (uint32_t i = 0; i < m->ntets; i++) fprintf(f, "%llu\n", 4ULL * (i + 1));
  fprintf(f, "        </DataArray>\n"
             "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (uint32_t i = 0; i < m->ntets; i++) fputs("10\n", f); /* VTK_TETRA */
  fprintf(f, "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
             "</VTKFile>\n");
  return 0;
}

/* Medit references are integers: a region attribute that is not one is 0. */
static int region_ref(double a) {
  return (a == floor(a) && a >= INT32_MIN && a <= INT32_MAX) ? (int)a : 0;
}

static int body_medit(FILE *f, void *arg) {
  const cdt3_mesh *m = arg;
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

/* Adds PREFIX.ext to the group. */
static cdt3_status add(fileio_group *g, const char *prefix, const char *ext, fileio_body_fn body,
                       const cdt3_mesh *m) {
  size_t n = strlen(prefix), e = strlen(ext);
  char *path = core_malloc(g->ctx, n + e + 1);
  if (!path) {
    fileio_group_abort(g);
    return CDT3_ELIMIT;
  }
  memcpy(path, prefix, n);
  memcpy(path + n, ext, e + 1);
  /* The bodies only read the mesh; fileio's callback type is not const. */
  union {
    const cdt3_mesh *c;
    void *v;
  } arg = {m};
  cdt3_status st = fileio_group_add(g, path, body, arg.v);
  core_free(g->ctx, path);
  return st;
}

cdt3_status cdt3_mesh_write(cdt3_ctx *ctx, const cdt3_mesh *m, const char *prefix,
                            unsigned formats) {
  if (!formats || (formats & ~(unsigned)(CDT3_FMT_TETGEN | CDT3_FMT_VTU | CDT3_FMT_MEDIT)))
    return core_error(ctx, CDT3_EUSAGE, "%s: no or unknown mesh output formats (0x%x)", prefix,
                      formats);
  fileio_group g;
  fileio_group_init(&g, ctx);
  cdt3_status st = CDT3_OK;
  if (formats & CDT3_FMT_TETGEN) {
    st = add(&g, prefix, ".node", body_node, m);
    if (!st) st = add(&g, prefix, ".ele", body_ele, m);
    if (!st) st = add(&g, prefix, ".face", body_face, m);
    if (!st) st = add(&g, prefix, ".edge", body_edge, m);
    if (!st && m->has_carriers) st = add(&g, prefix, ".claims", body_claims, m);
  }
  if (!st && (formats & CDT3_FMT_VTU)) st = add(&g, prefix, ".vtu", body_vtu, m);
  if (!st && (formats & CDT3_FMT_MEDIT)) st = add(&g, prefix, ".mesh", body_medit, m);
  if (st) return st; /* fileio_group_add aborted the group */
  return fileio_group_commit(&g);
}
