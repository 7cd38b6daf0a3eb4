/* test_io_read.c -- every reader on small valid files (contents checked
 * exactly), then every kind of malformed input: the status, the
 * "NAME:LINE:" (binary: "NAME:offset N:") prefix and a word of the message;
 * no PLC returned, no byte left allocated; huge declared counts allocate
 * nothing big; out-of-memory at every allocation is reported and leak-free. */
#include "core/core.h"
#include "test_io_util.h"
#include "io/io_text.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static cdt3_ctx *ctx;

static cdt3_plc *good(io_format fmt, const char *name, const void *data, size_t n) {
  cdt3_plc *p = NULL;
  cdt3_status st = io_read_mem(ctx, name, fmt, data, n, &p);
  CHECKF(st == CDT3_OK, "%s: status %d: %s", name, (int)st, cdt3_ctx_error(ctx));
  return st ? NULL : p;
}
static cdt3_plc *goods(io_format fmt, const char *name, const char *text) {
  return good(fmt, name, text, strlen(text));
}

/* Malformed input: status st, message starting "NAME:WHERE: " and holding word. */
static void bad_n(io_format fmt, const char *name, const void *data, size_t n, cdt3_status want,
                  const char *where, const char *word, int src_line) {
  cdt3_plc *p = (cdt3_plc *)&p; /* must become NULL */
  size_t before = cdt3_ctx_bytes(ctx);
  cdt3_status st = io_read_mem(ctx, name, fmt, data, n, &p);
  const char *err = cdt3_ctx_error(ctx);
  char prefix[128];
  snprintf(prefix, sizeof prefix, "%s:%s: ", name, where);
  CHECKF(st == want, "case at line %d: status %d, want %d (%s)", src_line, (int)st, (int)want, err);
  CHECKF(p == NULL, "case at line %d: PLC returned on error", src_line);
  CHECKF(!strncmp(err, prefix, strlen(prefix)), "case at line %d: message '%s', want prefix '%s'",
         src_line, err, prefix);
  CHECKF(strstr(err, word) != NULL, "case at line %d: message '%s' lacks '%s'", src_line, err,
         word);
  CHECKF(!strchr(err, '\n'), "case at line %d: message has a newline", src_line);
  if (st == CDT3_OK) cdt3_plc_free(p);
  CHECKF(cdt3_ctx_bytes(ctx) == before, "case at line %d: %zu bytes leaked", src_line,
         cdt3_ctx_bytes(ctx) - before);
}
#define BAD(fmt, name, text, line, word)                                                     \
  bad_n(fmt, name, text, strlen(text), CDT3_EINPUT, #line, word, __LINE__)
#define BADST(fmt, name, text, st, line, word)                                               \
  bad_n(fmt, name, text, strlen(text), st, #line, word, __LINE__)

/* ------------------------------------------------------------ TetGen */

static void test_tetgen(void) {
  /* .node: 0-based, markers, an attribute column, comments, CRLF. */
  cdt3_plc *p = goods(IO_FMT_NODE, "a.node",
                      "# comment\r\n3 3 1 1\r\n0 1.5 -2 3e-3 7.25 4 # first\r\n\r\n"
                      "1 0.1 0.2 0.3 0 -1\r\n2 -0 1e300 5\r\n");
  if (p) {
    CHECK(p->npoints == 3 && p->firstnumber == 0 && p->nfacets == 0);
    CHECK(p->xyz[0] == 1.5 && p->xyz[1] == -2 && p->xyz[2] == 3e-3);
    CHECK(p->xyz[3] == 0.1 && p->xyz[5] == 0.3 && p->xyz[7] == 1e300);
    CHECK(plc_point_marker(p, 0) == 4 && plc_point_marker(p, 1) == -1);
    CHECK(plc_point_marker(p, 2) == 0); /* the missing marker defaults to 0, as in TetGen */
    CHECK(plc_point_line(p, 0) == 3 && plc_point_line(p, 1) == 5);
    cdt3_plc_free(p);
  }
  /* .poly: facets with polygons of 1, 2 and 4 corners, a corner list that goes
   * on over a line, facet holes, volume holes, regions. */
  const char *poly = "8 3 0 1\n"
                     "1 0 0 0 5\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n"
                     "3 1\n"
                     "1 1 -3\n4 1 2 3 4\n1 0.5 0.5 0\n" /* square + hole point, marker -3 */
                     "3 0 9\n4 5 6\n 7 8\n2 5 7\n1 6\n"   /* continued corners, segment, point */
                     "1\n4 1 2 6 5\n"                     /* no hole count, no marker */
                     "1\n1 0.5 0.5 0.5\n"
                     "2\n1 0.1 0.2 0.3 10 0.5\n2 0.4 0.5 0.6\n";
  p = goods(IO_FMT_POLY, "b.poly", poly);
  if (p) {
    CHECK(p->firstnumber == 1 && p->npoints == 8 && plc_point_marker(p, 0) == 5);
    CHECK(p->nfacets == 3 && p->npolys == 5);
    CHECK(plc_facet_npolys(p, 0) == 1 && plc_facet_npolys(p, 1) == 3);
    CHECK(p->facet_marker[0] == -3 && p->facet_marker[1] == 9 && p->facet_marker[2] == 0);
    const uint32_t *v = plc_poly_verts(p, 1);
    CHECK(plc_poly_nverts(p, 1) == 4 && v[0] == 4 && v[3] == 7);
    CHECK(plc_poly_nverts(p, 2) == 2 && plc_poly_nverts(p, 3) == 1);
    CHECK(p->facet_hole[1] == 1 && p->fhole_xyz[0] == 0.5 && p->facet_hole[3] == 1);
    CHECK(p->nholes == 1 && p->hole_xyz[2] == 0.5);
    CHECK(p->nregions == 2 && p->region_attr[0] == 10 && p->region_maxvol[0] == 0.5);
    CHECK(p->region_attr[1] == 0 && p->region_maxvol[1] == 0); /* absent: 0 */
    CHECK(p->facet_line[0] == 11 && p->facet_line[1] == 14);
    cdt3_plc_free(p);
  }
  /* the region list is optional, so is the hole list at the very end */
  p = goods(IO_FMT_POLY, "c.poly", "3 3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n1\n1\n3 1 2 3\n");
  if (p) {
    CHECK(p->nfacets == 1 && p->nholes == 0 && p->nregions == 0);
    cdt3_plc_free(p);
  }
  /* .smesh, 0-based, markers, holes and regions */
  p = goods(IO_FMT_SMESH, "d.smesh",
            "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n"
            "4 1\n3 0 1 2 -1\n3 0 1 3\n3 1 2\n 3 2\n3 0 2 3 4\n0\n1\n1 .1 .1 .1 3 -1\n");
  if (p) {
    CHECK(p->firstnumber == 0 && p->nfacets == 4 && p->npolys == 4);
    CHECK(p->facet_marker[0] == -1 && p->facet_marker[1] == 0 && p->facet_marker[2] == 2);
    CHECK(p->facet_marker[3] == 4 && p->vert[0] == 0 && p->vert[8] == 3);
    CHECK(p->nregions == 1 && p->region_maxvol[0] == -1);
    cdt3_plc_free(p);
  }

  const io_format N = IO_FMT_NODE, P = IO_FMT_POLY, S = IO_FMT_SMESH;
  BAD(N, "e.node", "", 1, "end of file");
  BAD(N, "e.node", "# only a comment\n\n", 2, "end of file");
  BAD(N, "e.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n", 3, "end of file");
  BAD(N, "e.node", "2 3 0 0\n1 0 0 0\n2 x 0 0\n", 3, "not a number");
  BAD(N, "e.node", "2 3 0 0\n1 0 0 0\n2 1.0.0 0 0\n", 3, "not a number");
  BAD(N, "e.node", "1 3 0 0\n1 nan 0 0\n", 2, "not a finite");
  BAD(N, "e.node", "1 3 0 0\n1 0 -inf 0\n", 2, "not a finite");
  BAD(N, "e.node", "1 3 0 0\n1 0 1e999 0\n", 2, "not a finite");
  BAD(N, "e.node", "1 3 0 0\n1 0 0\n", 2, "expected a z coordinate");
  BAD(N, "e.node", "1 2 0 0\n1 0 0\n", 1, "dimension");
  BAD(N, "e.node", "1 3 0 0\n5 0 0 0\n", 2, "must be 0 or 1");
  BAD(N, "e.node", "-1 3 0 0\n", 1, "negative");
  BAD(N, "e.node", "x 3 0 0\n", 1, "not an integer");
  BAD(N, "e.node", "1.5 3 0 0\n1 0 0 0\n", 1, "not an integer");
  BAD(N, "e.node", "1 3 0 2\n1 0 0 0\n", 1, "0 or 1");
  BAD(N, "e.node", "1 3 0 1\n1 0 0 0 1.5\n", 2, "not an integer");
  BAD(N, "e.node", "1 3 0 1\n1 0 0 0 99999999999\n", 2, "out of range");
  BAD(N, "e.node", "1 3 0 0\n1 0 0 0\n2 1 1 1\n", 3, "after the point list");
  bad_n(N, "e.node", "1 3 0 0\n1 0 0 0\0 1 1\n", 21, CDT3_EINPUT, "2", "not a number", __LINE__);
  BADST(N, "e.node", "99999999999 3 0 0\n1 0 0 0\n", CDT3_ELIMIT, 1, "limit");
  BADST(N, "e.node", "99999999999999999999999 3 0 0\n", CDT3_EINPUT, 1, "out of range");
  /* a huge declared count in a short file: no allocation sized from it */
  cdt3_ctx_reset_peak(ctx);
  BAD(N, "e.node", "4000000000 3 0 0\n1 0 0 0\n", 2, "end of file: expected point 2 of 4000000000");
  CHECKF(cdt3_ctx_peak_bytes(ctx) < 100000, "peak %zu bytes", cdt3_ctx_peak_bytes(ctx));

  const char *pts = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
  char buf[1024];
#define WITH(tail) (snprintf(buf, sizeof buf, "%s%s", pts, tail), buf)
  BAD(P, "f.poly", "0 3 0 0\n1 0\n1\n3 1 2 3\n", 1, "needs the .node file");
  BAD(P, "f.poly", WITH(""), 5, "end of file: expected the facet list header");
  BAD(P, "f.poly", WITH("2 0\n1\n3 1 2 3\n"), 8, "end of file: expected facet 2 of 2");
  BAD(P, "f.poly", WITH("1 0\n1\n3 1 2 5\n"), 8, "vertex 5 does not exist");
  BAD(P, "f.poly", WITH("1 0\n1\n3 1 2 0\n"), 8, "vertex 0 does not exist");
  BAD(P, "f.poly", WITH("1 0\n1\n3 1 2 -2\n"), 8, "does not exist");
  BAD(P, "f.poly", WITH("1 0\n0\n"), 7, "no polygons");
  BAD(P, "f.poly", WITH("1 0\n1\n0\n"), 8, "no corners");
  BAD(P, "f.poly", WITH("1 0\n1\n4 1 2 2 3\n"), 8, "repeats vertex 2");
  BAD(P, "f.poly", WITH("1 0\n1\n3 1 2 1\n"), 8, "repeats vertex 1");
  BAD(P, "f.poly", WITH("1 0\n1\n2 3 3\n"), 8, "repeats vertex 3");
  BAD(P, "f.poly", WITH("1 0\n1\n4 1 2\n3\n"), 9, "end of file");
  BAD(P, "f.poly", WITH("1 0\n1\n3 1 2 x\n"), 8, "not an integer");
  BAD(P, "f.poly", WITH("1 2\n"), 6, "0 or 1");
  BAD(P, "f.poly", WITH("1 1\n1 1 7\n3 1 2 3\n1 0 nan 0\n"), 9, "not a finite");
  BAD(P, "f.poly", WITH("1 1\n1 2 7\n3 1 2 3\n1 0 0 0\n"), 9, "end of file: expected hole 2 of 2");
  BAD(P, "f.poly", WITH("1 0\n1\n3 1 2 3\n2\n1 0 0 0\n"), 10, "expected hole 2 of 2");
  BAD(P, "f.poly", WITH("1 0\n1\n3 1 2 3\n0\n1\n1 0 0 0 abc\n"), 11, "not a number");
  BAD(P, "f.poly", WITH("1 0\n1\n3 1 2 3\n0\n1\n1 0 0\n"), 11, "expected a coordinate");
  BAD(P, "f.poly", WITH("1 0\n1\n3 1 2 3\n0\n0\n7\n"), 11, "after the region list");
  BAD(P, "f.poly", WITH("-1 0\n"), 6, "negative");
  cdt3_ctx_reset_peak(ctx);
  BAD(P, "f.poly", WITH("1 0\n4000000000\n3 1 2 3\n"), 8, "expected polygon 2 of 4000000000");
  BAD(P, "f.poly", WITH("1 0\n1\n4000000000 1 2 3\n"), 8, "end of file");
  BAD(P, "f.poly", WITH("1 0\n1 4000000000\n3 1 2 3\n1 0 0 0\n"), 9, "expected hole 2 of 4000000000");
  CHECKF(cdt3_ctx_peak_bytes(ctx) < 100000, "peak %zu bytes", cdt3_ctx_peak_bytes(ctx));
  BAD(S, "g.smesh", "0 3 0 0\n", 1, "needs the .node file");
  BAD(S, "g.smesh", WITH("1 0\n3 1 2 9\n"), 7, "vertex 9 does not exist");
  BAD(S, "g.smesh", WITH("1 0\n0\n"), 7, "no corners");
  BAD(S, "g.smesh", WITH("2 1\n3 1 2 3 1\n"), 7, "end of file: expected facet 2 of 2");
  BAD(S, "g.smesh", WITH("1 1\n3 1 2 3 x\n"), 7, "not an integer");
  BAD(S, "g.smesh", WITH("1 0\n3 1 3 3\n"), 7, "repeats vertex 3");
  BAD(S, "g.smesh", WITH("1 0\n3 1 2 3\n0\n0\n0\n"), 10, "after the region list");
#undef WITH
}

/* ------------------------------------------------------------ OFF, OBJ */

static void test_off_obj(void) {
  cdt3_plc *p = goods(IO_FMT_OFF, "a.off",
                      "OFF # cube corner\n# counts\n4 2 0\n0 0 0\n1 0 0\n0 1 0 1 0 0 1\n0 0 1\n"
                      "3 0 1 2 255 0 0\n4 0 1\n3 2 0.5 0.5 0.5\n");
  if (p) {
    CHECK(p->firstnumber == 0 && p->npoints == 4 && p->nfacets == 2);
    CHECK(plc_poly_nverts(p, 1) == 4 && p->vert[6] == 2 && p->xyz[7] == 1);
    cdt3_plc_free(p);
  }
  p = goods(IO_FMT_OFF, "b.off", "COFF 3 1 3\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 2 1 0\n");
  if (p) {
    CHECK(p->npoints == 3 && p->nfacets == 1 && p->vert[0] == 2);
    cdt3_plc_free(p);
  }
  const io_format O = IO_FMT_OFF, J = IO_FMT_OBJ;
  BAD(O, "c.off", "", 1, "empty file");
  BAD(O, "c.off", "\n\nPFF\n3 1 0\n", 3, "expected the OFF keyword");
  BAD(O, "c.off", "4OFF\n3 1 0\n", 1, "not supported");
  BAD(O, "c.off", "OFF BINARY\n", 1, "binary OFF");
  BAD(O, "c.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", 6, "at least 3");
  BAD(O, "c.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", 6, "vertex 3 does not exist");
  BAD(O, "c.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", 6, "does not exist");
  BAD(O, "c.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 0 2\n", 7, "repeats vertex 0");
  BAD(O, "c.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", 4, "end of file: expected vertex 3 of 3");
  BAD(O, "c.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", 5, "expected face 1 of 1");
  BAD(O, "c.off", "OFF\n3 1 0\n0 0 0\n1 NaN 0\n", 4, "not a finite");
  BAD(O, "c.off", "OFF\nthree 1 0\n", 2, "not an integer");
  BAD(O, "c.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", 7, "after the last face");
  BAD(O, "c.off", "OFF\n", 1, "end of file");

  p = goods(IO_FMT_OBJ, "a.obj",
            "# obj\nmtllib x.mtl\nv 0 0 0\nv 1 0 0 1.0\nv 0 1 0 0.5 0.5 0.5\nvt 0 0\nvn 0 0 1\n"
            "g part\nusemtl m\ns off\nf 1/1/1 2/1/1 3/1/1\nv 0 0 1\nf -4//1 -3//1 -1//1\n"
            "l 1 2\nf 1/2 3/1 4\n");
  if (p) {
    CHECK(p->firstnumber == 1 && p->npoints == 4 && p->nfacets == 3);
    CHECK(p->vert[0] == 0 && p->vert[2] == 2 && p->vert[3] == 0 && p->vert[4] == 1 &&
          p->vert[5] == 3);
    CHECK(p->facet_line[0] == 11 && plc_point_line(p, 3) == 12);
    cdt3_plc_free(p);
  }
  BAD(J, "b.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", 3, "at least 3");
  BAD(J, "b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", 4, "names no vertex");
  BAD(J, "b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\nv 1 1 1\n", 4, "names no vertex");
  BAD(J, "b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", 4, "names no vertex");
  BAD(J, "b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2 x 3\n", 4, "does not start with a vertex");
  BAD(J, "b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -3\n", 4, "repeats vertex 1");
  BAD(J, "b.obj", "v 0 0\n", 1, "expected a vertex coordinate");
  BAD(J, "b.obj", "v 0 0 0\nv 0 inf 0\n", 2, "not a finite");
}

/* ------------------------------------------------------------ Medit */

static void test_medit(void) {
  cdt3_plc *p = goods(IO_FMT_MEDIT, "a.mesh",
                      "MeshVersionFormatted 2\n# c\ndimension\n3\nVertices 4\n0 0 0 1\n1 0 0 2\n"
                      "0 1 0 0\n0 0 1 0\nTRIANGLES\n1\n1 2 3 7\nQuadrilaterals 1\n1 2 4 3 -8\n"
                      "Edges 1\n1 4 5\nCorners 1 1\nTetrahedra\n1\n1 2 3 4 0\n"
                      "Normals 1 0 0 1.0\nEnd\n");
  if (p) {
    CHECK(p->firstnumber == 1 && p->npoints == 4 && p->nfacets == 2 && p->nsegments == 1);
    CHECK(plc_point_marker(p, 0) == 1 && plc_point_marker(p, 1) == 2);
    CHECK(p->facet_marker[0] == 7 && p->facet_marker[1] == -8 && plc_poly_nverts(p, 1) == 4);
    CHECK(p->seg[0] == 0 && p->seg[1] == 3 && p->seg_marker[0] == 5);
    CHECK(p->facet_line[0] == 12 && plc_point_line(p, 0) == 6);
    cdt3_plc_free(p);
  }
  const io_format M = IO_FMT_MEDIT;
  const char *h = "MeshVersionFormatted 1\nDimension 3\n";
  char buf[1024];
#define WITH(tail) (snprintf(buf, sizeof buf, "%s%s", h, tail), buf)
  BAD(M, "b.mesh", "", 1, "empty file");
  BAD(M, "b.mesh", "Dimension 3\n", 1, "expected MeshVersionFormatted");
  BAD(M, "b.mesh", "MeshVersionFormatted 9\n", 1, "unknown mesh version");
  BAD(M, "b.mesh", "MeshVersionFormatted 1\nDimension 2\n", 2, "only 3");
  BAD(M, "b.mesh", "MeshVersionFormatted 1\nVertices 0\n", 2, "before Dimension");
  BAD(M, "b.mesh", WITH("Vertices 1\n0 0 0 0\nFoo 1\n"), 5, "unknown keyword 'Foo'");
  BAD(M, "b.mesh", WITH("Triangles 1\n1 2 3 0\n"), 3, "before Vertices");
  BAD(M, "b.mesh", WITH("Vertices 2\n0 0 0 0\n"), 4, "end of file");
  BAD(M, "b.mesh", WITH("Vertices 1\n0 0 0 0\nVertices 1\n"), 5, "second Vertices");
  BAD(M, "b.mesh", WITH("Vertices 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\nTriangles 1\n1 2 4 0\n"), 8,
      "vertex 4 does not exist");
  BAD(M, "b.mesh", WITH("Vertices 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\nTriangles 1\n1 2 1 0\n"), 8,
      "repeats vertex 1");
  BAD(M, "b.mesh", WITH("Vertices 2\n0 0 0 0\n1 0 0 0\nEdges 1\n2 2 0\n"), 7, "both ends");
  BAD(M, "b.mesh", WITH("Vertices 1\n0 0 nan 0\n"), 4, "not a finite");
  BAD(M, "b.mesh", WITH("Vertices 1\n0 0 0 0.5\n"), 4, "not an integer");
  BAD(M, "b.mesh", WITH("End\n"), 3, "missing Vertices");
  BAD(M, "b.mesh", WITH("Vertices 1\n0 0 0 0\nEnd\nVertices\n"), 6, "after End");
  BADST(M, "b.mesh", WITH("Vertices 5000000000\n"), CDT3_ELIMIT, 3, "limit");
#undef WITH
}

/* ------------------------------------------------------------ STL */

static void put_f32(unsigned char *p, float f) {
  uint32_t u;
  memcpy(&u, &f, 4);
  for (int i = 0; i < 4; i++) p[i] = (unsigned char)(u >> (8 * i));
}

/* A binary STL of n triangles given as 9 floats each; header text hdr. */
static unsigned char *binary_stl(const char *hdr, const float *v, uint32_t n, size_t *size) {
  *size = 84 + 50 * (size_t)n;
  unsigned char *d = calloc(1, *size);
  memcpy(d, hdr, strlen(hdr));
  for (int i = 0; i < 4; i++) d[80 + i] = (unsigned char)(n >> (8 * i));
  for (uint32_t t = 0; t < n; t++)
    for (int k = 0; k < 9; k++) put_f32(d + 84 + 50 * t + 12 + 4 * k, v[9 * t + k]);
  return d;
}

static void test_stl(void) {
  const char *ascii = "solid cube part\n  facet normal 0 0 -1\n    outer loop\n"
                      "      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n"
                      "    endloop\n  endfacet\n"
                      "  FACET NORMAL 0 0 1\n OUTER LOOP\n VERTEX 1 0 0\n VERTEX -0 1 0\n"
                      "VERTEX 0 0 1\n ENDLOOP\n ENDFACET\nendsolid cube part\n"
                      "solid second\nfacet normal nan nan nan\nouter loop\nvertex 0 0 1\n"
                      "vertex 0.5 0.5 0.5\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n";
  cdt3_plc *p = goods(IO_FMT_STL, "a.stl", ascii);
  if (p) {
    /* 9 corners, 5 distinct points: bit-equal coordinates merged, -0 == 0 */
    CHECK(p->npoints == 5 && p->nfacets == 3);
    CHECK(p->vert[3] == 1 && p->vert[4] == 2 && p->vert[5] == 3 && p->vert[6] == 3 &&
          p->vert[8] == 1);
    CHECK(p->xyz[6] == 0 && !signbit(p->xyz[6])); /* first occurrence kept (+0) */
    CHECK(p->facet_line[1] == 9 && plc_point_line(p, 3) == 13);
    cdt3_plc_free(p);
  }
  const float tri[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1.5f};
  size_t n;
  unsigned char *b = binary_stl("solid this header looks like ASCII", tri, 2, &n);
  p = good(IO_FMT_STL, "b.stl", b, n);
  if (p) {
    CHECK(p->npoints == 4 && p->nfacets == 2 && p->xyz[11] == 1.5 && p->vert[3] == 1 &&
          p->vert[4] == 2 && p->vert[5] == 3);
    cdt3_plc_free(p);
  }
  /* not a multiple: with "solid" it is taken as ASCII, without as bad binary */
  bad_n(IO_FMT_STL, "c.stl", b, n - 1, CDT3_EINPUT, "1", "expected 'endsolid'", __LINE__);
  memcpy(b, "bin!!", 5);
  bad_n(IO_FMT_STL, "c.stl", b, n - 1, CDT3_EINPUT, "offset 80", "declares 2 triangles", __LINE__);
  bad_n(IO_FMT_STL, "c.stl", b, 50, CDT3_EINPUT, "offset 0", "neither", __LINE__);
  put_f32(b + 84 + 50 + 12 + 4 * 4, (float)NAN);
  bad_n(IO_FMT_STL, "c.stl", b, n, CDT3_EINPUT, "offset 162", "not finite", __LINE__);
  put_f32(b + 84 + 50 + 12 + 4 * 4, 0.0f); /* second triangle: vertex 2 == vertex 1 */
  put_f32(b + 84 + 50 + 12 + 4 * 3, 0.0f);
  put_f32(b + 84 + 50 + 12 + 4 * 5, 0.0f);
  put_f32(b + 84 + 50 + 12 + 4 * 0, 0.0f);
  bad_n(IO_FMT_STL, "c.stl", b, n, CDT3_EINPUT, "offset 134", "two equal vertices", __LINE__);
  free(b);

  const io_format T = IO_FMT_STL;
  BAD(T, "d.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"
                  "endfacet\nendsolid\n", 2, "at least 3");
  BAD(T, "d.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                  "vertex 0 0 0\nendloop\nendfacet\nendsolid\n", 2, "twice");
  BAD(T, "d.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                  "vertex 0 1 0\nendloop\nendfacet\n", 8, "expected 'endsolid'");
  BAD(T, "d.stl", "solid x\nfacet normal 0 0 1\nouter lop\n", 3, "expected 'loop'");
  BAD(T, "d.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\n", 5,
      "not a finite");
  BAD(T, "d.stl", "solid x\nfacet normal 0 0\n outer loop\n", 3, "normal component");
  BAD(T, "d.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n", 5,
      "end of file");
  BAD(T, "d.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nbogus\n", 5,
      "expected 'vertex' or 'endloop'");
}

/* ------------------------------------------------------------ PLY */

static void test_ply(void) {
  const char *ascii = "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\n"
                      "element vertex 4\r\nproperty float y\r\nproperty uchar red\r\n"
                      "property double x\r\nproperty list uchar int extra\r\nproperty int z\r\n"
                      "element edge 1\r\nproperty int a\r\nproperty int b\r\n"
                      "element face 2\r\nproperty uchar flags\r\n"
                      "property list uchar uint vertex_indices\r\n"
                      "element empty 1000000000000\r\nend_header\r\n"
                      "0 255 0 0 0\r\n0 0 1 2 7 8 0\r\n1 0 0 0 0\r\n0 0 0 1 9 3\r\n"
                      "0 1\r\n5 3 0 1 2\r\n0 4 0 1 2 3\r\n";
  cdt3_plc *p = goods(IO_FMT_PLY, "a.ply", ascii);
  if (p) {
    CHECK(p->firstnumber == 0 && p->npoints == 4 && p->nfacets == 2);
    CHECK(p->xyz[3] == 1 && p->xyz[7] == 1 && p->xyz[11] == 3);
    CHECK(plc_poly_nverts(p, 1) == 4 && p->vert[6] == 3);
    cdt3_plc_free(p);
  }
  /* the same data in both byte orders: x y z doubles/floats, face list
   * with a ushort count and short indices, a skipped element of lists. */
  for (int big = 0; big < 2; big++) {
    unsigned char d[512];
    size_t k = (size_t)snprintf((char *)d, sizeof d,
                                "ply\nformat %s 1.0\nelement vertex 3\nproperty double x\n"
                                "property float y\nproperty short z\nelement face 1\n"
                                "property list ushort short vertex_index\nelement junk 2\n"
                                "property list uchar uchar stuff\nend_header\n",
                                big ? "binary_big_endian" : "binary_little_endian");
    const double xs[3] = {0.1, 1, 0};
    const float ys[3] = {0, 0, 1.25f};
    const int16_t zs[3] = {0, -7, 3};
    for (int v = 0; v < 3; v++) {
      uint64_t u;
      memcpy(&u, &xs[v], 8);
      for (int i = 0; i < 8; i++) d[k++] = (unsigned char)(u >> (8 * (big ? 7 - i : i)));
      uint32_t w;
      memcpy(&w, &ys[v], 4);
      for (int i = 0; i < 4; i++) d[k++] = (unsigned char)(w >> (8 * (big ? 3 - i : i)));
      uint16_t z = (uint16_t)zs[v];
      d[k++] = (unsigned char)(big ? z >> 8 : z);
      d[k++] = (unsigned char)(big ? z : z >> 8);
    }
    const uint16_t face[4] = {3, 2, 1, 0};
    for (int i = 0; i < 4; i++) {
      d[k++] = (unsigned char)(big ? face[i] >> 8 : face[i]);
      d[k++] = (unsigned char)(big ? face[i] : face[i] >> 8);
    }
    const unsigned char junk[] = {2, 9, 9, 0};
    memcpy(d + k, junk, sizeof junk);
    k += sizeof junk;
    p = good(IO_FMT_PLY, big ? "be.ply" : "le.ply", d, k);
    if (p) {
      CHECK(p->npoints == 3 && p->nfacets == 1 && p->xyz[0] == 0.1 && p->xyz[7] == 1.25 &&
            p->xyz[5] == -7 && p->vert[0] == 2 && p->vert[2] == 0);
      cdt3_plc_free(p);
    }
    char where[32];
    snprintf(where, sizeof where, "offset %zu", k - 1); /* the last item of the last list */
    bad_n(IO_FMT_PLY, "t.ply", d, k - 1, CDT3_EINPUT, where, "end of data", __LINE__);
  }
  const io_format Y = IO_FMT_PLY;
  const char *h = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                  "end_header\n";
  char buf[1024];
#define WITH(tail) (snprintf(buf, sizeof buf, "%s%s", h, tail), buf)
  BAD(Y, "b.ply", "", 1, "not a PLY file");
  BAD(Y, "b.ply", "plyx\n", 1, "not a PLY file");
  BAD(Y, "b.ply", "ply\nformat ebcdic 1.0\n", 2, "unknown PLY format");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty flot x\n", 4,
      "unknown property type");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", 4, "end_header");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nproperty float x\n", 3, "before any element");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nelement vertex -1\n", 3, "negative");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nbogus\n", 3, "unknown header keyword");
  BAD(Y, "b.ply", "ply\nelement vertex 0\nend_header\n", 3, "no format");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n", 4, "no vertex element");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                  "end_header\n1 2\n", 3, "no scalar property 'z'");
  /* fuzz finding: elements without any property (UBSan: NULL + 0) */
  BAD(Y, "b.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4\nelement x 2\nend_header\n",
      3, "no scalar property 'x'");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int verts\nend_header\n"
                  "1 2 3\n3 0 0 0\n", 7, "no list property vertex_indices");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                  "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                  "end_header\n", 3, "before element vertex");
  BAD(Y, "b.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\n", 4,
      "not an integer type");
  BAD(Y, "b.ply", WITH("0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), 13, "at least 3");
  BAD(Y, "b.ply", WITH("0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), 13, "vertex 3 does not exist");
  BAD(Y, "b.ply", WITH("0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n"), 13, "does not exist");
  BAD(Y, "b.ply", WITH("0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"), 13, "repeats vertex 1");
  BAD(Y, "b.ply", WITH("0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"), 11, "not finite");
  BAD(Y, "b.ply", WITH("0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n"), 13, "does not fit");
  BAD(Y, "b.ply", WITH("0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n"), 13, "not an integer");
  BAD(Y, "b.ply", WITH("0 0 0\n1 0 0\n0 1 0\n3 0 1\n"), 13, "end of file");
  BAD(Y, "b.ply", WITH("0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n7\n"), 14, "after the last element");
  BAD(Y, "b.ply", WITH("0 0 0\n1 0 x\n"), 11, "not a number");
  BADST(Y, "b.ply", "ply\nformat ascii 1.0\nelement vertex 5000000000\nproperty float x\n"
                    "property float y\nproperty float z\nend_header\n", CDT3_ELIMIT, 3, "limit");
#undef WITH
  /* binary: truncation, a bad index and a huge skipped element, by offset */
  const char *bh = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty uchar x\n"
                   "property uchar y\nproperty uchar z\nelement face 1\n"
                   "property list uchar uchar vertex_indices\nend_header\n";
  size_t hl = strlen(bh);
  unsigned char d[256];
  memcpy(d, bh, hl);
  const unsigned char body[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 3, 0, 1, 2};
  memcpy(d + hl, body, sizeof body);
  p = good(IO_FMT_PLY, "c.ply", d, hl + sizeof body);
  if (p) {
    CHECK(p->npoints == 3 && p->nfacets == 1);
    cdt3_plc_free(p);
  }
  char where[32];
  snprintf(where, sizeof where, "offset %zu", hl + sizeof body - 1);
  bad_n(Y, "c.ply", d, hl + sizeof body - 1, CDT3_EINPUT, where, "end of data", __LINE__);
  d[hl + 12] = 7;
  bad_n(Y, "c.ply", d, hl + sizeof body, CDT3_EINPUT, where, "vertex 7 does not exist", __LINE__);
  d[hl + 12] = 2;
  d[hl + sizeof body] = 0;
  snprintf(where, sizeof where, "offset %zu", hl + sizeof body);
  bad_n(Y, "c.ply", d, hl + sizeof body + 1, CDT3_EINPUT, where, "after the last element", __LINE__);
  const char *big = "ply\nformat binary_big_endian 1.0\nelement vertex 0\nproperty float x\n"
                    "property float y\nproperty float z\nelement blob 4000000000000\n"
                    "property double v\nend_header\n";
  snprintf(where, sizeof where, "offset %zu", strlen(big) + 3);
  memcpy(d, big, strlen(big));
  memset(d + strlen(big), 0, 3);
  bad_n(Y, "c.ply", d, strlen(big) + 3, CDT3_EINPUT, where, "end of data in element 'blob'",
        __LINE__);
}

/* ------------------------------------------------------------ OOM */

static void test_oom(void) {
  const char *poly = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n2 0\n1 1\n3 1 2 3\n"
                     "1 0.1 0.1 0\n2\n3 1 2 4\n1 4\n0\n1\n1 .1 .1 .1 1 1\n";
  int ok = 0, limits = 0;
  for (long k = 0; k < 200 && !ok; k++) {
    test_budget b = {k};
    cdt3_ctx *c = cdt3_ctx_new(test_budgeted, &b);
    if (!c) continue;
    cdt3_plc *p = NULL;
    cdt3_status st = io_read_mem(c, "m.poly", IO_FMT_POLY, poly, strlen(poly), &p);
    if (st == CDT3_OK) ok = 1;
    else if (st == CDT3_ELIMIT && p == NULL) limits++;
    else CHECKF(0, "budget %ld: status %d (%s)", k, (int)st, cdt3_ctx_error(c));
    cdt3_plc_free(p);
    CHECKF(cdt3_ctx_bytes(c) == 0, "budget %ld: %zu bytes leaked", k, cdt3_ctx_bytes(c));
    cdt3_ctx_free(c);
  }
  CHECK(ok && limits > 5);
}

/* io_parse_double gives strtod's value and verdict: numbers written at every
 * precision and in every style from random doubles, short decimals, both
 * ends of the fast path (2^53, 10^22), signs, zeros, and non-numbers. */
static int parse_same(const char *txt) {
  char *e;
  double want = strtod(txt, &e), got = 0;
  int want_ok = *txt && *e == 0 && txt[0] != ' ';
  int got_ok = io_parse_double(txt, strlen(txt), &got) == 0;
  if (want_ok == got_ok && (!want_ok || memcmp(&want, &got, sizeof got) == 0)) return 1;
  fprintf(stderr, "  '%s': strtod %a (%s), io_parse_double %a (%s)\n", txt, want, want_ok ? "ok" : "no",
          got, got_ok ? "ok" : "no");
  return 0;
}

static void test_parse_double(void) {
  uint64_t s = 0x243f6a8885a308d3ull;
  int bad = 0;
  char buf[512];
  for (long i = 0; i < 60000 && bad < 5; i++) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;
    double x;
    uint64_t u = (s & 0x800fffffffffffffull) | ((uint64_t)(1023 - 80 + (s >> 52) % 160) << 52);
    memcpy(&x, &u, sizeof x);
#define TRY(F) (snprintf(buf, sizeof buf, F, x), bad += !parse_same(buf))
    TRY("%.1g"), TRY("%.3g"), TRY("%.6g"), TRY("%.9g"), TRY("%.12g"), TRY("%.15g"), TRY("%.16g");
    TRY("%.17g"), TRY("%.3e"), TRY("%.10e"), TRY("%.4f"), TRY("%.8f"), TRY("%.12f"), TRY("%.20f");
    TRY("%.1f"), TRY("%a");
#undef TRY
    snprintf(buf, sizeof buf, "%lld.%03llde%d", (long long)(s % 100000) - 50000, (long long)(s >> 20) % 1000,
             (int)(s >> 40) % 50 - 25);
    bad += !parse_same(buf);
    snprintf(buf, sizeof buf, "%llu", (unsigned long long)(s >> (s % 64)));
    bad += !parse_same(buf);
  }
  static const char *sp[] = {"0", "-0", "+0", "0.", ".0", "-.5", "1.", "1e22", "1e23", "9007199254740991",
                             "9007199254740992", "9007199254740993", "900719925474099.3e1", "1e-22",
                             "1e-23", "123456789012345678e-5", "0000000000000000000000123.5",
                             "0.000000000000000000000000001", "1.5000000000000000000000000000",
                             "4.9e-324", "1.7976931348623157e308", "1e400", "-1e400", "0e999999",
                             "1E5", "1e+5", "1e-05", "inf", "nan", "0x1p3", "1e", "1e+", ".", "-", "+",
                             "e5", "1.2.3", "1,5", "1e5x", "--1", "3.14159265358979323846264338327950288"};
  for (size_t i = 0; i < sizeof sp / sizeof *sp; i++) bad += !parse_same(sp[i]);
  CHECKF(bad == 0, "%d numbers parsed unlike strtod", bad);
}

int main(void) {
  ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  test_parse_double();
  test_tetgen();
  test_off_obj();
  test_medit();
  test_stl();
  test_ply();
  test_oom();
  CHECKF(cdt3_ctx_bytes(ctx) == 0, "%zu bytes leaked", cdt3_ctx_bytes(ctx));
  cdt3_ctx_free(ctx);
  return test_done("test_io_read");
}
