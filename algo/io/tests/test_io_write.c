/* test_io_write.c -- writers: PLC read -> write -> read round trips for every
 * reader and writer (arrays compared exactly, coordinates bit for bit,
 * including values that %.6g would lose), refusals of PLCs a format cannot
 * hold, mesh write -> cdt3_mesh_read round trips, that a failed write leaves
 * no file (single files and groups), and, when python3-meshio is installed,
 * that meshio loads the .vtu and Medit .mesh files with the right sizes. */
#define _POSIX_C_SOURCE 200809L
#include "core/core.h"
#include "core/mesh.h"
#include "io/io_text.h"
#include "test_io_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

static cdt3_ctx *ctx;
static char dir[64];

static const char *in_dir(const char *name) {
  static char buf[8][256];
  static int k;
  k = (k + 1) % 8;
  snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
  return buf[k];
}

static int exists(const char *path) {
  struct stat sb;
  return stat(path, &sb) == 0;
}

static int is_dir(const char *path) {
  struct stat sb;
  return stat(path, &sb) == 0 && S_ISDIR(sb.st_mode);
}

/* Files of the test folder whose name holds ".tmp-" (the writers' temporaries). */
static int temporaries_left(void) {
  DIR *d = opendir(dir);
  int n = 0;
  if (!d) return -1;
  for (struct dirent *e; (e = readdir(d));) n += strstr(e->d_name, ".tmp-") != NULL;
  closedir(d);
  return n;
}

static cdt3_plc *from_text(io_format fmt, const char *text) {
  cdt3_plc *p = NULL;
  cdt3_status st = io_read_mem(ctx, "src", fmt, text, strlen(text), &p);
  CHECKF(st == CDT3_OK, "%s", cdt3_ctx_error(ctx));
  return p;
}

/* Writes p to name, reads it back, compares; returns the copy read. */
static cdt3_plc *round_trip(const cdt3_plc *p, const char *name, int what) {
  const char *path = in_dir(name);
  cdt3_status st = cdt3_plc_write(ctx, p, path);
  CHECKF(st == CDT3_OK, "write %s: %s", name, cdt3_ctx_error(ctx));
  if (st) return NULL;
  CHECK(temporaries_left() == 0);
  cdt3_plc *q = NULL;
  st = cdt3_plc_read(ctx, path, &q);
  CHECKF(st == CDT3_OK, "read back %s: %s", name, cdt3_ctx_error(ctx));
  if (st) return NULL;
  CHECKF(!plc_diff(p, q, what), "%s differs after the round trip", name);
  CHECK(q->firstnumber == (io_format_from_path(name) == IO_FMT_OFF ? 0 : p->firstnumber));
  return q;
}

/* Coordinates that need all 17 digits, -0, tiny and huge values. */
static const char *tricky_poly =
    "# tricky\n6 3 0 1\n"
    "0 0.1 0.2 0.30000000000000004 -1\n1 -0 1e-310 2.2250738585072014e-308 0\n"
    "2 1.7976931348623157e308 -3.141592653589793 2.718281828459045 2147483647\n"
    "3 123456789.123456789 1e-5 -1e22 -2147483648\n4 0 0 1 3\n5 1 1 1 4\n"
    "3 1\n1 1 7\n4 0 1 2 3\n0 0.25 0.5 0.125\n3 0 -2\n3 0 1 4\n2 4 5\n1 5\n1 0\n3 3 4 5\n"
    "1\n0 0.5 0.5 0.5\n2\n0 0.1 0.1 0.1 1.5 0.001\n1 0.9 0.9 0.9 -2 -1\n";

static void test_plc_round_trips(void) {
  cdt3_plc *p = from_text(IO_FMT_POLY, tricky_poly);
  REQUIRE(p);
  CHECK(p->firstnumber == 0);
  CHECK(signbit(p->xyz[3]) && p->xyz[4] == 1e-310);
  cdt3_plc *q = round_trip(p, "t.poly", CMP_ALL);
  cdt3_plc_free(q);
  q = round_trip(p, "t.node", CMP_POINTS | CMP_PMARK);
  if (q) CHECK(q->nfacets == 0);
  cdt3_plc_free(q);
  /* multi-polygon facets and facet holes do not fit .smesh or .off: refused, no file */
  CHECK(cdt3_plc_write(ctx, p, in_dir("t.smesh")) == CDT3_EUSAGE);
  CHECK(strstr(cdt3_ctx_error(ctx), "facet 0") && strstr(cdt3_ctx_error(ctx), ".poly"));
  CHECK(cdt3_plc_write(ctx, p, in_dir("t.off")) == CDT3_EUSAGE);
  CHECK(!exists(in_dir("t.smesh")) && !exists(in_dir("t.off")));
  CHECK(cdt3_plc_write(ctx, p, in_dir("t.stl")) == CDT3_EUSAGE);
  CHECK(cdt3_plc_write(ctx, p, in_dir("noext")) == CDT3_EUSAGE);
  cdt3_plc_free(p);

  /* .smesh and .off: every reader's PLC through every writer that holds it */
  static const struct {
    io_format fmt;
    const char *text;
    int what;
  } src[] = {
      {IO_FMT_SMESH, "5 3 0 1\n1 0 0 0 1\n2 1 0 0 2\n3 0 1 0 3\n4 0 0 1 4\n5 .3 .3 .3 5\n"
                     "5 1\n3 1 2 3 -1\n3 1 2 4 -2\n3 2 3 4 7\n4 3 1 4 2\n1 5\n1\n1 .1 .1 .1\n"
                     "1\n1 .2 .2 .2 4 0.5\n", CMP_ALL},
      {IO_FMT_OFF, "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0.1 0.2 0.7\n3 0 2 1\n3 0 1 3\n3 1 2 3\n"
                   "3 2 0 3\n", CMP_ALL},
      {IO_FMT_OBJ, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n", CMP_ALL},
      {IO_FMT_STL, "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                   "vertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\n"
                   "vertex 0 0 0\nvertex 1 0 0\nvertex 0.5 0.5 1\nendloop\nendfacet\nendsolid\n",
       CMP_ALL},
      {IO_FMT_PLY, "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\n"
                   "property double y\nproperty double z\nelement face 2\n"
                   "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n"
                   "0.1 1 0\n0 0 1\n4 0 1 2 3\n3 0 2 3\n", CMP_ALL},
      {IO_FMT_MEDIT, "MeshVersionFormatted 2\nDimension 3\nVertices 4\n0 0 0 1\n1 0 0 2\n"
                     "0 1 0 3\n0 0 1 4\nTriangles 2\n1 2 3 5\n1 2 4 6\nQuadrilaterals 1\n"
                     "1 2 3 4 9\nEnd\n", CMP_ALL},
  };
  for (size_t i = 0; i < sizeof src / sizeof src[0]; i++) {
    p = from_text(src[i].fmt, src[i].text);
    if (!p) continue;
    char name[32];
    snprintf(name, sizeof name, "r%zu.poly", i);
    cdt3_plc_free(round_trip(p, name, src[i].what));
    snprintf(name, sizeof name, "r%zu.smesh", i);
    cdt3_plc_free(round_trip(p, name, src[i].what));
    snprintf(name, sizeof name, "r%zu.off", i);
    int off_ok = !p->nholes && !p->nregions;
    for (uint32_t f = 0; f < p->nfacets; f++)
      if (plc_poly_nverts(p, p->facet_poly[f]) < 3) off_ok = 0;
    if (off_ok) cdt3_plc_free(round_trip(p, name, CMP_POINTS | CMP_FACETS));
    else CHECK(cdt3_plc_write(ctx, p, in_dir(name)) == CDT3_EUSAGE);
    cdt3_plc_free(p);
  }

  /* explicit segments (Medit Edges) become 2-corner facets in .poly and .smesh */
  p = from_text(IO_FMT_MEDIT, "MeshVersionFormatted 2\nDimension 3\nVertices 3\n0 0 0 0\n"
                              "1 0 0 0\n0 1 0 0\nTriangles 1\n1 2 3 1\nEdges 1\n1 3 8\nEnd\n");
  REQUIRE(p);
  CHECK(cdt3_plc_write(ctx, p, in_dir("e.off")) == CDT3_EUSAGE);
  CHECK(strstr(cdt3_ctx_error(ctx), "segments") != NULL);
  for (int k = 0; k < 2; k++) {
    const char *name = k ? "e.smesh" : "e.poly";
    CHECK(cdt3_plc_write(ctx, p, in_dir(name)) == CDT3_OK);
    q = NULL;
    CHECK(cdt3_plc_read(ctx, in_dir(name), &q) == CDT3_OK);
    if (q) {
      CHECK(q->nfacets == 2 && q->nsegments == 0 && plc_poly_nverts(q, 1) == 2);
      CHECK(q->vert[3] == 0 && q->vert[4] == 2 && q->facet_marker[1] == 8);
      CHECK(!plc_diff(p, q, CMP_POINTS | CMP_PMARK));
    }
    cdt3_plc_free(q);
  }
  cdt3_plc_free(p);

  /* .poly whose points are in a separate .node file */
  FILE *f = fopen(in_dir("sep.node"), "w");
  REQUIRE(f);
  fputs("3 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n", f);
  fclose(f);
  f = fopen(in_dir("sep.poly"), "w");
  REQUIRE(f);
  fputs("0 3 0 0\n1 0\n1\n3 1 2 3\n", f);
  fclose(f);
  p = NULL;
  CHECK(cdt3_plc_read(ctx, in_dir("sep.poly"), &p) == CDT3_OK);
  if (p) CHECK(p->npoints == 3 && p->nfacets == 1 && p->vert[2] == 2);
  cdt3_plc_free(p);
  remove(in_dir("sep.node"));
  p = (cdt3_plc *)&p;
  CHECK(cdt3_plc_read(ctx, in_dir("sep.poly"), &p) == CDT3_EINPUT && p == NULL);
  CHECK(strstr(cdt3_ctx_error(ctx), "sep.poly:1: ") && strstr(cdt3_ctx_error(ctx), "sep.node"));
  CHECK(cdt3_plc_read(ctx, in_dir("missing.off"), &p) == CDT3_EINPUT);
  CHECK(strstr(cdt3_ctx_error(ctx), "cannot open") != NULL);
  CHECK(cdt3_plc_read(ctx, in_dir("x.unknown"), &p) == CDT3_EINPUT);

  /* a write that fails leaves nothing: missing folder, and a file in a folder
   * that cannot be created */
  p = from_text(IO_FMT_OFF, src[1].text);
  REQUIRE(p);
  CHECK(cdt3_plc_write(ctx, p, in_dir("no/such/dir/x.poly")) == CDT3_EIO);
  CHECK(strstr(cdt3_ctx_error(ctx), "no/such/dir/x.poly") != NULL);
  CHECK(mkdir(in_dir("blocked.poly"), 0700) == 0); /* a folder is never replaced */
  CHECK(cdt3_plc_write(ctx, p, in_dir("blocked.poly")) == CDT3_EIO);
  CHECK(is_dir(in_dir("blocked.poly")) && temporaries_left() == 0);
  rmdir(in_dir("blocked.poly"));
  cdt3_plc_free(p);
}

/* Two positively oriented tets sharing a face, one Steiner point of each kind. */
static cdt3_mesh *small_mesh(int regions) {
  cdt3_mesh *m = mesh_new(ctx, 5, 2, 2, 1, regions);
  REQUIRE(m);
  const double xyz[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.1, 0.2, 1.0000000000000002, 0.3, 0.3, -1};
  memcpy(m->xyz, xyz, sizeof xyz);
  for (int i = 0; i < 5; i++) {
    m->kind[i] = (uint8_t)(i % 4);
    m->point_marker[i] = 10 * i - 20;
  }
  const uint32_t tet[8] = {0, 1, 2, 3, 0, 2, 1, 4};
  memcpy(m->tet, tet, sizeof tet);
  if (regions) {
    m->tet_region[0] = 1;
    m->tet_region[1] = -2.5;
  }
  const uint32_t face[6] = {0, 1, 2, 0, 1, 3};
  memcpy(m->face, face, sizeof face);
  m->face_facet[0] = 0;
  m->face_facet[1] = 3;
  m->face_marker[0] = 7;
  m->face_marker[1] = -1;
  m->edge[0] = 0;
  m->edge[1] = 1;
  m->edge_marker[0] = 42;
  return m;
}

static void check_mesh_equal(const cdt3_mesh *a, const cdt3_mesh *b) {
  CHECK(a->npoints == b->npoints && a->ntets == b->ntets && a->nfaces == b->nfaces &&
        a->nedges == b->nedges);
  if (a->npoints != b->npoints || a->ntets != b->ntets || a->nfaces != b->nfaces ||
      a->nedges != b->nedges)
    return;
  CHECK(!memcmp(a->xyz, b->xyz, 3 * sizeof(double) * a->npoints));
  CHECK(!memcmp(a->kind, b->kind, a->npoints));
  CHECK(!memcmp(a->point_marker, b->point_marker, sizeof(int32_t) * a->npoints));
  CHECK(!memcmp(a->tet, b->tet, 4 * sizeof(uint32_t) * a->ntets));
  CHECK(!a->tet_region == !b->tet_region);
  if (a->tet_region && b->tet_region)
    CHECK(!memcmp(a->tet_region, b->tet_region, sizeof(double) * a->ntets));
  CHECK(!memcmp(a->face, b->face, 3 * sizeof(uint32_t) * a->nfaces));
  CHECK(!memcmp(a->face_marker, b->face_marker, sizeof(int32_t) * a->nfaces));
  for (uint32_t i = 0; i < b->nfaces; i++) CHECK(b->face_facet[i] == -1);
  CHECK(!memcmp(a->edge, b->edge, 2 * sizeof(uint32_t) * a->nedges));
  CHECK(!memcmp(a->edge_marker, b->edge_marker, sizeof(int32_t) * a->nedges));
}

static int have_meshio(void) {
  return system("/usr/bin/python3 -c 'import meshio' >/dev/null 2>&1") == 0;
}

static void test_mesh(void) {
  for (int regions = 0; regions < 2; regions++) {
    cdt3_mesh *m = small_mesh(regions);
    const char *prefix = in_dir(regions ? "mr" : "m");
    cdt3_status st = cdt3_mesh_write(ctx, m, prefix, CDT3_FMT_TETGEN | CDT3_FMT_VTU | CDT3_FMT_MEDIT |
                                                         CDT3_FMT_NEIGH);
    CHECKF(st == CDT3_OK, "%s", cdt3_ctx_error(ctx));
    static const char *const ext[] = {".node", ".ele", ".face", ".edge", ".vtu", ".mesh", ".neigh", ".face.vtu"};
    char path[300];
    for (int i = 0; i < 8; i++) {
      snprintf(path, sizeof path, "%s%s", prefix, ext[i]);
      CHECKF(exists(path), "%s missing", path);
    }
    CHECK(temporaries_left() == 0);
    cdt3_mesh *r = NULL;
    st = cdt3_mesh_read(ctx, prefix, &r);
    CHECKF(st == CDT3_OK, "%s", cdt3_ctx_error(ctx));
    if (r) check_mesh_equal(m, r);
    cdt3_mesh_free(r);
    /* the Medit file is a PLC input too: its triangles come back as facets */
    snprintf(path, sizeof path, "%s.mesh", prefix);
    cdt3_plc *p = NULL;
    CHECKF(cdt3_plc_read(ctx, path, &p) == CDT3_OK, "%s", cdt3_ctx_error(ctx));
    if (p) {
      CHECK(p->npoints == 5 && !memcmp(p->xyz, m->xyz, 15 * sizeof(double)));
      CHECK(p->nfacets == 2 && p->facet_marker[0] == 7 && p->nsegments == 1 && p->seg_marker[0] == 42);
    }
    cdt3_plc_free(p);
    if (have_meshio()) {
      char cmd[1024];
      snprintf(cmd, sizeof cmd,
               "/usr/bin/python3 -c \"import meshio, sys\n"
               "m = meshio.read('%s.vtu')\n"
               "assert m.points.shape == (5, 3), m.points.shape\n"
               "assert abs(m.points[3][2] - 1.0000000000000002) == 0\n"
               "assert m.cells[0].type == 'tetra' and m.cells[0].data.shape == (2, 4)\n"
               "assert list(m.cells[0].data[1]) == [0, 2, 1, 4]\n"
               "assert list(m.point_data['kind']) == [0, 1, 2, 3, 0]\n"
               "assert %d == ('region' in m.cell_data)\n"
               "e = meshio.read('%s.mesh')\n"
               "assert e.points.shape == (5, 3)\n"
               "d = {c.type: c.data.shape for c in e.cells}\n"
               "assert d['tetra'] == (2, 4) and d['triangle'] == (2, 3) and d['line'] == (1, 2), d\n"
               "\"",
               prefix, regions, prefix);
      CHECKF(system(cmd) == 0, "meshio failed to load %s.vtu / .mesh", prefix);
    } else {
      printf("python3-meshio not installed: meshio load check skipped\n");
    }
    cdt3_mesh_free(m);
  }

  /* claims: written only for a mesh that has them, with the .node saying so */
  {
    cdt3_mesh *m = small_mesh(0);
    char path[300], line[200];
    CHECK(cdt3_mesh_point_carriers(m) == NULL);
    CHECK(cdt3_mesh_write(ctx, m, in_dir("nc"), CDT3_FMT_TETGEN) == CDT3_OK);
    snprintf(path, sizeof path, "%s.claims", in_dir("nc"));
    CHECK(!exists(path));
    m->has_carriers = 1;
    m->carrier[2] = 0, m->carrier[3] = 2; /* point 1: on segment 1-3 */
    m->carrier[4] = 3;                    /* point 2: on facet 4 */
    m->nfacets_in = 4;                    /* facets 1 and 2 merged, 3 and 4 merged */
    m->facet_rep = core_malloc(ctx, 4 * sizeof(uint32_t));
    REQUIRE(m->facet_rep);
    m->facet_rep[0] = m->facet_rep[1] = 0;
    m->facet_rep[2] = m->facet_rep[3] = 2;
    CHECK(cdt3_mesh_point_carriers(m) == m->carrier);
    CHECK(cdt3_mesh_write(ctx, m, in_dir("wc"), CDT3_FMT_TETGEN) == CDT3_OK);
    snprintf(path, sizeof path, "%s.claims", in_dir("wc"));
    FILE *f = fopen(path, "r");
    CHECKF(f != NULL, "%s missing", path);
    if (f) {
      static const char *const want[] = {
          "# cdt3 claims: carrier of every Steiner point, input facet of every .face row\n",
          "3 2\n", "2 1 1 3\n", "3 2 4 0\n", "4 3 0 0\n", "1 1\n", "2 4\n",
          "2\n", "2 1\n", "4 3\n"};
      for (int i = 0; i < 10; i++)
        CHECKF(fgets(line, sizeof line, f) && !strcmp(line, want[i]), "claims line %d: %s", i + 1, line);
      CHECK(!fgets(line, sizeof line, f));
      fclose(f);
    }
    snprintf(path, sizeof path, "%s.node", in_dir("wc"));
    f = fopen(path, "r");
    CHECK(f && fgets(line, sizeof line, f) && !strncmp(line, "# cdt3 mesh points with claims", 30));
    if (f) fclose(f);
    cdt3_mesh_free(m);
  }

  /* a group member that cannot be written: no file of the group is left */
  cdt3_mesh *m = small_mesh(0);
  CHECK(mkdir(in_dir("g.vtu"), 0700) == 0); /* a folder is never replaced */
  CHECK(cdt3_mesh_write(ctx, m, in_dir("g"), CDT3_FMT_TETGEN | CDT3_FMT_VTU) == CDT3_EIO);
  static const char *const names[] = {"g.node", "g.ele", "g.face", "g.edge"};
  for (int i = 0; i < 4; i++) CHECKF(!exists(in_dir(names[i])), "%s left behind", names[i]);
  CHECK(is_dir(in_dir("g.vtu")) && temporaries_left() == 0);
  rmdir(in_dir("g.vtu"));
  CHECK(cdt3_mesh_write(ctx, m, in_dir("no/dir/g"), CDT3_FMT_TETGEN) == CDT3_EIO);
  CHECK(cdt3_mesh_write(ctx, m, in_dir("g"), 0) == CDT3_EUSAGE);
  CHECK(cdt3_mesh_write(ctx, m, in_dir("g"), CDT3_WRITE_ZERO_BASED) == CDT3_EUSAGE);
  CHECK(cdt3_mesh_write(ctx, m, in_dir("g"), CDT3_FMT_VTU | CDT3_FMT_VTU_ASCII) == CDT3_EUSAGE);
  CHECK(cdt3_mesh_write(ctx, m, in_dir("g"), 1u << 20) == CDT3_EUSAGE);
  cdt3_mesh_free(m);

  /* bad mesh files: message with FILE:LINE:, nothing returned */
  static const struct {
    const char *node, *ele, *where, *word;
  } bad[] = {
      {"2 3 0 0\n1 0 0 0\n", "0 4 0\n", "b.node:2:", "end of file"},
      {"1 3 0 0\n1 0 0 0\n", "1 4 0\n1 1 1 1 2\n", "b.ele:2:", "vertex 2 does not exist"},
      {"1 3 1 0\n1 0 0 0 7\n", "0 4 0\n", "b.node:2:", "point kind"},
      {"1 3 0 0\n1 0 0 0\n", "1 10 0\n1 1 1 1 1 1 1 1 1 1 1\n", "b.ele:1:", "only 4"},
      {"4000000000 3 0 0\n1 0 0 0\n", "0 4 0\n", "b.node:1:", "file has only"},
      {"1 3 0 0\n1 0 0 x\n", "0 4 0\n", "b.node:2:", "not a number"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    FILE *f = fopen(in_dir("b.node"), "w");
    fputs(bad[i].node, f);
    fclose(f);
    f = fopen(in_dir("b.ele"), "w");
    fputs(bad[i].ele, f);
    fclose(f);
    cdt3_mesh *r = (cdt3_mesh *)&r;
    cdt3_ctx_reset_peak(ctx);
    CHECK(cdt3_mesh_read(ctx, in_dir("b"), &r) == CDT3_EINPUT && r == NULL);
    CHECKF(strstr(cdt3_ctx_error(ctx), bad[i].where) && strstr(cdt3_ctx_error(ctx), bad[i].word),
           "case %zu: %s", i, cdt3_ctx_error(ctx));
    CHECK(cdt3_ctx_peak_bytes(ctx) < 1000000);
  }
  remove(in_dir("b.node"));
  cdt3_mesh *r = NULL;
  CHECK(cdt3_mesh_read(ctx, in_dir("b"), &r) == CDT3_EINPUT && strstr(cdt3_ctx_error(ctx), "cannot open"));
}

/* Out of memory anywhere in cdt3_mesh_write (the neighbours, the zlib
 * blocks, the subfaces' point map, the paths): CDT3_ELIMIT, no file left,
 * nothing leaked; with enough memory every file. */
static void test_write_oom(void) {
  static const char *const ext[] = {".node", ".ele", ".face", ".edge", ".neigh", ".vtu", ".face.vtu", ".mesh"};
  const unsigned all = CDT3_FMT_TETGEN | CDT3_FMT_NEIGH | CDT3_FMT_VTU | CDT3_FMT_MEDIT;
  cdt3_mesh *m = small_mesh(1);
  int ok = 0, limits = 0;
  for (long k = 0; k < 400 && !ok; k++) {
    test_budget b = {k};
    cdt3_ctx *c = cdt3_ctx_new(test_budgeted, &b);
    if (!c) continue;
    cdt3_status st = cdt3_mesh_write(c, m, in_dir("oom"), all);
    char path[300];
    if (st == CDT3_OK) {
      ok = 1;
    } else {
      CHECKF(st == CDT3_ELIMIT, "budget %ld: status %d (%s)", k, (int)st, cdt3_ctx_error(c));
      limits++;
      for (int i = 0; i < 8; i++) {
        snprintf(path, sizeof path, "%s%s", in_dir("oom"), ext[i]);
        CHECKF(!exists(path), "budget %ld: %s left behind", k, path);
      }
      CHECKF(temporaries_left() == 0, "budget %ld: temporaries left behind", k);
    }
    CHECKF(cdt3_ctx_bytes(c) == 0, "budget %ld: %zu bytes leaked", k, cdt3_ctx_bytes(c));
    cdt3_ctx_free(c);
  }
  CHECK(ok && limits > 10);
  cdt3_mesh_free(m);
}

/* io_put_g17 writes exactly what snprintf's %.17g writes: random bit
 * patterns (every exponent), decimal-looking values, powers of ten and their
 * neighbours, the ends of the exact path, ties of the 18th digit, specials. */
static int g17_same(double x) {
  char a[64], b[64];
  int n = snprintf(a, sizeof a, "%.17g", x);
  char *e = io_put_g17(b, x);
  *e = 0;
  if ((int)(e - b) == n && !strcmp(a, b)) return 1;
  fprintf(stderr, "  %%.17g of %a: snprintf '%s', io_put_g17 '%s'\n", x, a, b);
  return 0;
}

static void test_g17(void) {
  uint64_t s = 0x9e3779b97f4a7c15ull;
  int bad = 0;
  for (long i = 0; i < 400000 && bad < 5; i++) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;
    double x;
    memcpy(&x, &s, sizeof x);
    if (isfinite(x)) bad += !g17_same(x);
    /* in the exact path's range: mantissa bits random, exponent 2^-17..2^57 */
    uint64_t u = (s & 0x800fffffffffffffull) | ((uint64_t)(1023 - 17 + (s >> 52) % 74) << 52);
    memcpy(&x, &u, sizeof x);
    bad += !g17_same(x);
    bad += !g17_same((double)(int64_t)(s % 2000001) / 1000.0 - 1000.0);
    bad += !g17_same((double)(s % 1000000007) * 1e-9);
  }
  for (int k = -8; k <= 18 && bad < 5; k++) {
    double t = pow(10, k);
    bad += !g17_same(t) + !g17_same(-t) + !g17_same(nextafter(t, 0)) + !g17_same(nextafter(t, 1e300));
  }
  /* ties at the 18th significant digit: n + 1/2 for n of 17 digits is exact
   * below 2^53 only when scaled down: use k / 2^j with short expansions */
  for (int j = 1; j <= 40 && bad < 5; j++)
    for (uint64_t n = 1; n < 2000 && bad < 5; n += 7) bad += !g17_same(ldexp((double)(n * 2 + 1), -j));
  const double sp[] = {0.0, -0.0, 1e-5, -1e-5, 9.9999999999999991e-06, 1e17, 99999999999999984.0,
                       5e-324, 1.7976931348623157e308, INFINITY, -INFINITY, 0.1, 1.0 / 3, 123456789.0};
  for (size_t i = 0; i < sizeof sp / sizeof *sp; i++) bad += !g17_same(sp[i]);
  bad += !g17_same(NAN);
  CHECKF(bad == 0, "%d values written unlike %%.17g", bad);
}

int main(void) {
  ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  snprintf(dir, sizeof dir, "/tmp/cdt3_test_io_XXXXXX");
  REQUIRE(mkdtemp(dir));
  test_g17();
  test_plc_round_trips();
  test_mesh();
  test_write_oom();
  CHECKF(cdt3_ctx_bytes(ctx) == 0, "%zu bytes leaked", cdt3_ctx_bytes(ctx));
  cdt3_ctx_free(ctx);
  char cmd[128];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  return test_done("test_io_write");
}
